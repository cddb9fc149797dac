//! The `glu*` C entry points: thin wrappers over [`crate::glu`].
//!
//! Quadrics are `Box<GLUquadric>` handed to C as raw pointers; every pointer
//! is checked for NULL. Calls that draw or multiply matrices run on the
//! current context through [`with_current`]; `gluProject`, `gluUnProject`
//! and the string queries need none. A quadric's C error callback is never
//! run while the context is borrowed: errors raised during a call are queued
//! and delivered after it returns, so the callback may call GL itself.

use super::{read_array, with_current};
use crate::glu::{self, GlSink, Quadric};
use crate::Context;
use std::cell::RefCell;
use std::ffi::{c_double, c_int, c_uchar, c_uint, c_void, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::rc::Rc;

/// The C `GLUquadric`: the safe quadric plus its C error callback.
pub struct GLUquadric {
    quadric: Quadric,
    /// Error codes raised by the quadric and not yet delivered.
    pending: Rc<RefCell<Vec<u32>>>,
    callback: Option<extern "C" fn(c_uint)>,
}

/// `_GLUfuncptr`: how C passes every GLU callback.
pub type GLUfuncptr = Option<unsafe extern "C" fn()>;

impl GLUquadric {
    fn new() -> Self {
        let pending: Rc<RefCell<Vec<u32>>> = Rc::default();
        let mut quadric = Quadric::new();
        let queue = pending.clone();
        quadric.set_callback(glu::GLU_ERROR, Some(Box::new(move |e| queue.borrow_mut().push(e))));
        GLUquadric { quadric, pending, callback: None }
    }

    /// Takes the queued errors and the callback to deliver them to; call
    /// [`deliver`] with the result once no reference to the quadric is live
    /// (the callback may delete it).
    fn take_errors(&mut self) -> (Vec<u32>, Option<extern "C" fn(c_uint)>) {
        (std::mem::take(&mut *self.pending.borrow_mut()), self.callback)
    }
}

/// Calls the C error callback for each error (drops them without one).
fn deliver((errors, callback): (Vec<u32>, Option<extern "C" fn(c_uint)>)) {
    if let Some(cb) = callback {
        for e in errors {
            cb(e);
        }
    }
}

/// A sink that drops everything: shapes drawn with no current context
/// still validate their parameters and report errors, like Mesa's GLU.
struct NullSink;

impl GlSink for NullSink {
    fn begin(&mut self, _: u32) {}
    fn end(&mut self) {}
    fn vertex3f(&mut self, _: f32, _: f32, _: f32) {}
    fn normal3f(&mut self, _: f32, _: f32, _: f32) {}
    fn tex_coord2f(&mut self, _: f32, _: f32) {}
    fn mult_matrixd(&mut self, _: &[f64; 16]) {}
}

/// Runs `f` on the current context (a [`GlSink`]); nothing without one.
fn on_context(f: impl FnOnce(&mut Context)) {
    let _ = with_current(f);
}

/// Runs `f`, returning `default` if it panics (pure calls, no context).
fn guarded<R, F: FnOnce() -> R>(default: R, f: F) -> R {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or_else(|payload| {
        super::report_panic(std::any::type_name::<F>(), &*payload, "");
        default
    })
}

/// The quadric behind a C handle, or `None` for NULL.
///
/// # Safety
/// A non-null `q` must come from [`gluNewQuadric`], not yet deleted, and not
/// in use by another call.
unsafe fn quadric<'a>(q: *mut GLUquadric) -> Option<&'a mut GLUquadric> {
    // SAFETY: per the contract above, a non-null `q` is a live, unaliased Box.
    unsafe { q.as_mut() }
}

/// Draws a shape of quadric `q` on the current context (or, without one, on
/// a null sink so errors still reach the callback), then delivers errors.
///
/// # Safety
/// As for [`quadric`].
unsafe fn draw<F: Fn(&mut Quadric, &mut dyn GlSink)>(q: *mut GLUquadric, f: F) {
    // SAFETY: forwarded contract.
    let Some(q) = (unsafe { quadric(q) }) else { return };
    let quad = &mut q.quadric;
    if super::current_ptr().is_null() {
        if let Err(payload) = catch_unwind(AssertUnwindSafe(|| f(quad, &mut NullSink))) {
            super::report_panic(std::any::type_name::<F>(), &*payload, "");
        }
    } else {
        let _ = with_current(|ctx| f(quad, ctx));
    }
    deliver(q.take_errors());
}

// ----- quadric objects ---------------------------------------------------

/// gluNewQuadric.
#[no_mangle]
pub extern "C" fn gluNewQuadric() -> *mut GLUquadric {
    guarded(std::ptr::null_mut(), || Box::into_raw(Box::new(GLUquadric::new())))
}

/// gluDeleteQuadric; NULL is ignored.
#[no_mangle]
pub unsafe extern "C" fn gluDeleteQuadric(q: *mut GLUquadric) {
    if !q.is_null() {
        // SAFETY: a non-null `q` came from Box::into_raw in gluNewQuadric and the
        // caller no longer uses it.
        drop(unsafe { Box::from_raw(q) });
    }
}

/// gluQuadricDrawStyle.
#[no_mangle]
pub unsafe extern "C" fn gluQuadricDrawStyle(q: *mut GLUquadric, style: c_uint) {
    // SAFETY: `q` is NULL or a live quadric (C API contract).
    if let Some(q) = unsafe { quadric(q) } {
        q.quadric.set_draw_style_raw(style);
        deliver(q.take_errors());
    }
}

/// gluQuadricNormals.
#[no_mangle]
pub unsafe extern "C" fn gluQuadricNormals(q: *mut GLUquadric, normals: c_uint) {
    // SAFETY: `q` is NULL or a live quadric (C API contract).
    if let Some(q) = unsafe { quadric(q) } {
        q.quadric.set_normals_raw(normals);
        deliver(q.take_errors());
    }
}

/// gluQuadricOrientation.
#[no_mangle]
pub unsafe extern "C" fn gluQuadricOrientation(q: *mut GLUquadric, orientation: c_uint) {
    // SAFETY: `q` is NULL or a live quadric (C API contract).
    if let Some(q) = unsafe { quadric(q) } {
        q.quadric.set_orientation_raw(orientation);
        deliver(q.take_errors());
    }
}

/// gluQuadricTexture.
#[no_mangle]
pub unsafe extern "C" fn gluQuadricTexture(q: *mut GLUquadric, texture: c_uchar) {
    // SAFETY: `q` is NULL or a live quadric (C API contract).
    if let Some(q) = unsafe { quadric(q) } {
        q.quadric.set_texture(texture != 0);
    }
}

/// gluQuadricCallback: only `GLU_ERROR` is valid (else the current callback
/// gets `GLU_INVALID_ENUM`); a NULL function removes the callback.
#[no_mangle]
pub unsafe extern "C" fn gluQuadricCallback(q: *mut GLUquadric, which: c_uint, func: GLUfuncptr) {
    // SAFETY: `q` is NULL or a live quadric (C API contract).
    let Some(q) = (unsafe { quadric(q) }) else { return };
    if which != glu::GLU_ERROR {
        q.pending.borrow_mut().push(glu::GLU_INVALID_ENUM);
    } else {
        // SAFETY: for GLU_ERROR the C caller passes a `void (*)(GLenum)` cast to
        // `_GLUfuncptr`, as the GLU spec requires; casting it back restores its
        // real type (both are plain C function pointers of the same size).
        q.callback = func.map(|f| unsafe {
            std::mem::transmute::<unsafe extern "C" fn(), extern "C" fn(c_uint)>(f)
        });
    }
    deliver(q.take_errors());
}

/// gluSphere.
#[no_mangle]
pub unsafe extern "C" fn gluSphere(q: *mut GLUquadric, radius: c_double, slices: c_int, stacks: c_int) {
    // SAFETY: `q` is NULL or a live quadric (C API contract).
    unsafe { draw(q, |quad, gl| quad.sphere(gl, radius, slices, stacks)) }
}

/// gluCylinder.
#[no_mangle]
pub unsafe extern "C" fn gluCylinder(
    q: *mut GLUquadric,
    base: c_double,
    top: c_double,
    height: c_double,
    slices: c_int,
    stacks: c_int,
) {
    // SAFETY: `q` is NULL or a live quadric (C API contract).
    unsafe { draw(q, |quad, gl| quad.cylinder(gl, base, top, height, slices, stacks)) }
}

/// gluDisk.
#[no_mangle]
pub unsafe extern "C" fn gluDisk(q: *mut GLUquadric, inner: c_double, outer: c_double, slices: c_int, loops: c_int) {
    // SAFETY: `q` is NULL or a live quadric (C API contract).
    unsafe { draw(q, |quad, gl| quad.disk(gl, inner, outer, slices, loops)) }
}

/// gluPartialDisk.
#[no_mangle]
pub unsafe extern "C" fn gluPartialDisk(
    q: *mut GLUquadric,
    inner: c_double,
    outer: c_double,
    slices: c_int,
    loops: c_int,
    start: c_double,
    sweep: c_double,
) {
    // SAFETY: `q` is NULL or a live quadric (C API contract).
    unsafe { draw(q, |quad, gl| quad.partial_disk(gl, inner, outer, slices, loops, start, sweep)) }
}

// ----- matrices ----------------------------------------------------------

/// gluPerspective.
#[no_mangle]
pub extern "C" fn gluPerspective(fovy: c_double, aspect: c_double, near: c_double, far: c_double) {
    on_context(|gl| glu::perspective(gl, fovy, aspect, near, far));
}

/// gluOrtho2D.
#[no_mangle]
pub extern "C" fn gluOrtho2D(left: c_double, right: c_double, bottom: c_double, top: c_double) {
    on_context(|gl| glu::ortho_2d(gl, left, right, bottom, top));
}

/// gluLookAt.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn gluLookAt(
    eye_x: c_double,
    eye_y: c_double,
    eye_z: c_double,
    center_x: c_double,
    center_y: c_double,
    center_z: c_double,
    up_x: c_double,
    up_y: c_double,
    up_z: c_double,
) {
    on_context(|gl| {
        glu::look_at(gl, [eye_x, eye_y, eye_z], [center_x, center_y, center_z], [up_x, up_y, up_z])
    });
}

/// The matrices and viewport of gluProject/gluUnProject, or `None` if any
/// pointer is NULL.
///
/// # Safety
/// Non-null pointers must point to 16, 16 and 4 readable values.
unsafe fn read_transform(
    model: *const c_double,
    proj: *const c_double,
    view: *const c_int,
) -> Option<([f64; 16], [f64; 16], [i32; 4])> {
    // SAFETY: forwarded contract; read_array checks for NULL.
    unsafe { Some((read_array(model)?, read_array(proj)?, read_array(view)?)) }
}

/// Writes a result triple; false if any pointer is NULL.
///
/// # Safety
/// Non-null pointers must be writable `double`s.
unsafe fn write3(v: [f64; 3], x: *mut c_double, y: *mut c_double, z: *mut c_double) -> bool {
    if x.is_null() || y.is_null() || z.is_null() {
        return false;
    }
    // SAFETY: all three are non-null and, per the contract, writable.
    unsafe {
        x.write_unaligned(v[0]);
        y.write_unaligned(v[1]);
        z.write_unaligned(v[2]);
    }
    true
}

/// gluProject: GL_FALSE if w is 0 or any pointer is NULL.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn gluProject(
    obj_x: c_double,
    obj_y: c_double,
    obj_z: c_double,
    model: *const c_double,
    proj: *const c_double,
    view: *const c_int,
    win_x: *mut c_double,
    win_y: *mut c_double,
    win_z: *mut c_double,
) -> c_int {
    // SAFETY: the C caller passes 16/16/4-element arrays or NULL.
    let Some((m, p, v)) = (unsafe { read_transform(model, proj, view) }) else { return 0 };
    let mut win = [0.0; 3];
    if glu::project([obj_x, obj_y, obj_z], &m, &p, &v, &mut win) == glu::GL_FALSE {
        return 0;
    }
    // SAFETY: the C caller passes writable doubles or NULL.
    c_int::from(unsafe { write3(win, win_x, win_y, win_z) })
}

/// gluUnProject: GL_FALSE if the matrix is singular, w is 0 or any pointer
/// is NULL.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn gluUnProject(
    win_x: c_double,
    win_y: c_double,
    win_z: c_double,
    model: *const c_double,
    proj: *const c_double,
    view: *const c_int,
    obj_x: *mut c_double,
    obj_y: *mut c_double,
    obj_z: *mut c_double,
) -> c_int {
    // SAFETY: the C caller passes 16/16/4-element arrays or NULL.
    let Some((m, p, v)) = (unsafe { read_transform(model, proj, view) }) else { return 0 };
    let mut obj = [0.0; 3];
    if glu::unproject([win_x, win_y, win_z], &m, &p, &v, &mut obj) == glu::GL_FALSE {
        return 0;
    }
    // SAFETY: the C caller passes writable doubles or NULL.
    c_int::from(unsafe { write3(obj, obj_x, obj_y, obj_z) })
}

/// gluUnProject4: GL_FALSE if the matrix is singular or any pointer is NULL.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn gluUnProject4(
    win_x: c_double,
    win_y: c_double,
    win_z: c_double,
    clip_w: c_double,
    model: *const c_double,
    proj: *const c_double,
    view: *const c_int,
    near: c_double,
    far: c_double,
    obj_x: *mut c_double,
    obj_y: *mut c_double,
    obj_z: *mut c_double,
    obj_w: *mut c_double,
) -> c_int {
    // SAFETY: the C caller passes 16/16/4-element arrays or NULL.
    let Some((m, p, v)) = (unsafe { read_transform(model, proj, view) }) else { return 0 };
    let mut obj = [0.0; 4];
    if glu::unproject4([win_x, win_y, win_z, clip_w], &m, &p, &v, near, far, &mut obj) == glu::GL_FALSE {
        return 0;
    }
    if obj_w.is_null() {
        return 0;
    }
    // SAFETY: the C caller passes writable doubles or NULL (checked).
    unsafe {
        if !write3([obj[0], obj[1], obj[2]], obj_x, obj_y, obj_z) {
            return 0;
        }
        obj_w.write_unaligned(obj[3]);
    }
    1
}

/// gluPickMatrix: nothing for a NULL viewport.
#[no_mangle]
pub unsafe extern "C" fn gluPickMatrix(x: c_double, y: c_double, delta_x: c_double, delta_y: c_double, viewport: *mut c_int) {
    // SAFETY: the C caller passes a 4-element array or NULL.
    let Some(v) = (unsafe { read_array::<i32, 4>(viewport) }) else { return };
    on_context(|gl| glu::pick_matrix(gl, x, y, delta_x, delta_y, &v));
}

// ----- strings -----------------------------------------------------------

fn c_str_ptr(s: Option<&'static CStr>) -> *const c_uchar {
    s.map_or(std::ptr::null(), |s| s.as_ptr().cast())
}

/// gluErrorString: a static string, or NULL for an unknown code.
#[no_mangle]
pub extern "C" fn gluErrorString(code: c_uint) -> *const c_uchar {
    c_str_ptr(glu::error_string(code))
}

/// gluGetString: GLU_VERSION or GLU_EXTENSIONS, else NULL.
#[no_mangle]
pub extern "C" fn gluGetString(name: c_uint) -> *const c_uchar {
    c_str_ptr(glu::get_string(name))
}

/// gluCheckExtension: GL_FALSE if either pointer is NULL.
#[no_mangle]
pub unsafe extern "C" fn gluCheckExtension(name: *const c_uchar, list: *const c_uchar) -> c_uchar {
    if name.is_null() || list.is_null() {
        return 0;
    }
    // SAFETY: both are non-null and, per the C API, NUL-terminated strings.
    let (name, list) = unsafe { (CStr::from_ptr(name.cast()), CStr::from_ptr(list.cast())) };
    guarded(0, || c_uchar::from(glu::check_extension(name.to_bytes(), list.to_bytes())))
}

// ----- mipmaps -------------------------------------------------------------

/// The client image of a mipmap call as a slice (empty for NULL or an image
/// the format and type cannot describe: the GLU checks report those).
///
/// # Safety
/// A non-null `data` points to the whole image the unpack modes describe.
unsafe fn client_image<'a>(c: &Context, dims: usize, format: c_uint, ty: c_uint, size: [c_int; 3], data: *const c_void) -> &'a [u8] {
    let len = c.client_image_size(dims, format, ty, size[0], size[1], size[2]);
    match len {
        Some(n) if !data.is_null() => {
            // SAFETY: the caller's contract: the image's `n` bytes are readable.
            unsafe { std::slice::from_raw_parts(data as *const u8, n) }
        }
        _ => &[],
    }
}

/// Runs a mipmap call on the current context; without one (or after a
/// caught panic) returns GLU_INVALID_OPERATION.
///
/// # Safety
/// As for [`client_image`].
#[allow(clippy::too_many_arguments)]
unsafe fn mipmaps(dims: usize, target: c_uint, internal: c_int, size: [c_int; 3], format: c_uint, ty: c_uint, levels: Option<[c_int; 3]>, data: *const c_void) -> c_int {
    with_current(|c| {
        // SAFETY: forwarded contract.
        let img = unsafe { client_image(c, dims, format, ty, size, data) };
        match levels {
            None => glu::mipmap::build_mipmaps(c, dims, target, internal, size, format, ty, img),
            Some([level, base, max]) => glu::mipmap::build_mipmap_levels(c, dims, target, internal, size, format, ty, level, base, max, img),
        }
    })
    .unwrap_or(glu::mipmap::GLU_INVALID_OPERATION)
}

/// gluBuild1DMipmaps.
#[no_mangle]
pub unsafe extern "C" fn gluBuild1DMipmaps(target: c_uint, internal: c_int, width: c_int, format: c_uint, ty: c_uint, data: *const c_void) -> c_int {
    // SAFETY: the caller's contract for `data`.
    unsafe { mipmaps(1, target, internal, [width, 1, 1], format, ty, None, data) }
}

/// gluBuild2DMipmaps.
#[no_mangle]
pub unsafe extern "C" fn gluBuild2DMipmaps(target: c_uint, internal: c_int, width: c_int, height: c_int, format: c_uint, ty: c_uint, data: *const c_void) -> c_int {
    // SAFETY: the caller's contract for `data`.
    unsafe { mipmaps(2, target, internal, [width, height, 1], format, ty, None, data) }
}

/// gluBuild3DMipmaps.
#[no_mangle]
pub unsafe extern "C" fn gluBuild3DMipmaps(target: c_uint, internal: c_int, width: c_int, height: c_int, depth: c_int, format: c_uint, ty: c_uint, data: *const c_void) -> c_int {
    // SAFETY: the caller's contract for `data`.
    unsafe { mipmaps(3, target, internal, [width, height, depth], format, ty, None, data) }
}

/// gluBuild1DMipmapLevels.
#[no_mangle]
pub unsafe extern "C" fn gluBuild1DMipmapLevels(target: c_uint, internal: c_int, width: c_int, format: c_uint, ty: c_uint, level: c_int, base: c_int, max: c_int, data: *const c_void) -> c_int {
    // SAFETY: the caller's contract for `data`.
    unsafe { mipmaps(1, target, internal, [width, 1, 1], format, ty, Some([level, base, max]), data) }
}

/// gluBuild2DMipmapLevels.
#[no_mangle]
pub unsafe extern "C" fn gluBuild2DMipmapLevels(target: c_uint, internal: c_int, width: c_int, height: c_int, format: c_uint, ty: c_uint, level: c_int, base: c_int, max: c_int, data: *const c_void) -> c_int {
    // SAFETY: the caller's contract for `data`.
    unsafe { mipmaps(2, target, internal, [width, height, 1], format, ty, Some([level, base, max]), data) }
}

/// gluBuild3DMipmapLevels.
#[no_mangle]
pub unsafe extern "C" fn gluBuild3DMipmapLevels(target: c_uint, internal: c_int, width: c_int, height: c_int, depth: c_int, format: c_uint, ty: c_uint, level: c_int, base: c_int, max: c_int, data: *const c_void) -> c_int {
    // SAFETY: the caller's contract for `data`.
    unsafe { mipmaps(3, target, internal, [width, height, depth], format, ty, Some([level, base, max]), data) }
}

/// gluScaleImage: reads `data_in` with the unpack modes, writes `data_out`
/// with the pack modes.
#[no_mangle]
pub unsafe extern "C" fn gluScaleImage(format: c_uint, w_in: c_int, h_in: c_int, ty_in: c_uint, data_in: *const c_void, w_out: c_int, h_out: c_int, ty_out: c_uint, data_out: *mut c_void) -> c_int {
    with_current(|c| {
        // SAFETY: the caller's contract for `data_in`.
        let input = unsafe { client_image(c, 2, format, ty_in, [w_in, h_in, 1], data_in) };
        let output: &mut [u8] = match glu::mipmap::pack_size(c, format, ty_out, w_out, h_out) {
            // SAFETY: the caller's contract: `data_out` holds the whole output image.
            Some(n) if !data_out.is_null() => unsafe { std::slice::from_raw_parts_mut(data_out as *mut u8, n) },
            _ => &mut [],
        };
        glu::mipmap::scale_image(c, format, w_in, h_in, ty_in, input, w_out, h_out, ty_out, output)
    })
    .unwrap_or(glu::mipmap::GLU_INVALID_OPERATION)
}
