//! GL errors (OpenGL 1.5 §2.5 and each command's error rules) through the C
//! entry points on an OSMesa context: invalid enums and values, commands
//! between Begin and End, stack overflow and underflow, the sticky first
//! error; calls without a current context and NULL pointers never crash.
//!
//! The current context is thread-local and every test runs on its own thread,
//! so each test makes its own context current.
//!
//! Run with `cargo test --release --test errors`.
#![allow(clippy::missing_safety_doc)]

#[path = "support/osmesa.rs"]
mod osmesa_shim;
use std::ptr::{null, null_mut};
use swgl::capi::gl::*;
use swgl::capi::osmesa::*;
use osmesa_shim::{OSMesaDestroyContext, OSMesaMakeCurrent};
use swgl::enums::*;

const W: i32 = 16;
const H: i32 = 16;

/// An OSMesa context current on this thread for the life of the value.
struct Current {
    ctx: *mut OsContext,
    buf: Vec<u8>,
}

impl Current {
    fn new() -> Current {
        Current::with_depth(24)
    }
    fn with_depth(depth: i32) -> Current {
        let ctx = OSMesaCreateContextExt(OSMESA_RGBA, depth, 8, 0, null_mut());
        assert!(!ctx.is_null(), "OSMesaCreateContextExt failed");
        let mut buf = vec![0u8; (W * H * 4) as usize];
        assert_eq!(OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, W, H), GL_TRUE as u8);
        assert_eq!(glGetError(), GL_NO_ERROR);
        Current { ctx, buf }
    }
    /// The RGBA bytes of pixel (x, y) after a glFinish.
    fn pixel(&self, x: i32, y: i32) -> [u8; 4] {
        glFinish();
        let i = ((y * W + x) * 4) as usize;
        [self.buf[i], self.buf[i + 1], self.buf[i + 2], self.buf[i + 3]]
    }
}

impl Drop for Current {
    fn drop(&mut self) {
        OSMesaMakeCurrent(null_mut(), null_mut(), 0, 0, 0);
        OSMesaDestroyContext(self.ctx);
    }
}

fn name(e: u32) -> String {
    match e {
        GL_NO_ERROR => "GL_NO_ERROR".into(),
        GL_INVALID_ENUM => "GL_INVALID_ENUM".into(),
        GL_INVALID_VALUE => "GL_INVALID_VALUE".into(),
        GL_INVALID_OPERATION => "GL_INVALID_OPERATION".into(),
        GL_STACK_OVERFLOW => "GL_STACK_OVERFLOW".into(),
        GL_STACK_UNDERFLOW => "GL_STACK_UNDERFLOW".into(),
        GL_OUT_OF_MEMORY => "GL_OUT_OF_MEMORY".into(),
        e => format!("0x{e:04x}"),
    }
}

/// Runs `f` with no error pending and checks it records exactly `want`, which
/// glGetError then clears.
#[track_caller]
fn expect(want: u32, what: &str, f: impl FnOnce()) {
    assert_eq!(glGetError(), GL_NO_ERROR, "an error was pending before {what}");
    f();
    let got = glGetError();
    assert!(got == want, "{what}: got {}, want {}", name(got), name(want));
    assert_eq!(glGetError(), GL_NO_ERROR, "{what}: the error flag was not cleared by glGetError");
}

fn get_i(pname: u32) -> Vec<i32> {
    let mut v = [i32::MIN; 16];
    // SAFETY: room for up to 16 values, more than any query returns.
    unsafe { glGetIntegerv(pname, v.as_mut_ptr()) };
    v.iter().copied().take_while(|&x| x != i32::MIN).collect()
}

// ---------------------------------------------------------------------------

#[test]
fn invalid_enums() {
    let _c = Current::new();
    expect(GL_INVALID_ENUM, "glBegin(0x1234)", || glBegin(0x1234));
    expect(GL_INVALID_ENUM, "glBegin(GL_POLYGON + 1)", || glBegin(GL_POLYGON + 1));
    // A rejected glBegin starts no primitive: glEnd is then an error of its own.
    expect(GL_INVALID_OPERATION, "glEnd after a rejected glBegin", || glEnd());

    expect(GL_INVALID_ENUM, "glMatrixMode(0x1234)", || glMatrixMode(0x1234));
    expect(GL_INVALID_ENUM, "glMatrixMode(GL_TEXTURE + 1)", || glMatrixMode(GL_TEXTURE + 1));
    assert_eq!(get_i(GL_MATRIX_MODE), vec![GL_MODELVIEW as i32]);

    expect(GL_INVALID_ENUM, "glDepthFunc(0x1234)", || glDepthFunc(0x1234));
    expect(GL_INVALID_ENUM, "glDepthFunc(GL_NEVER - 1)", || glDepthFunc(GL_NEVER - 1));
    expect(GL_INVALID_ENUM, "glDepthFunc(GL_ALWAYS + 1)", || glDepthFunc(GL_ALWAYS + 1));
    assert_eq!(get_i(GL_DEPTH_FUNC), vec![GL_LESS as i32]);

    expect(GL_INVALID_ENUM, "glCullFace(0x1234)", || glCullFace(0x1234));
    expect(GL_INVALID_ENUM, "glCullFace(GL_FRONT_LEFT)", || glCullFace(GL_FRONT_LEFT));
    assert_eq!(get_i(GL_CULL_FACE_MODE), vec![GL_BACK as i32]);

    expect(GL_INVALID_ENUM, "glFrontFace(0x1234)", || glFrontFace(0x1234));
    expect(GL_INVALID_ENUM, "glFrontFace(GL_FRONT)", || glFrontFace(GL_FRONT));
    assert_eq!(get_i(GL_FRONT_FACE), vec![GL_CCW as i32]);

    expect(GL_INVALID_ENUM, "glPolygonMode(GL_FRONT, 0x1234)", || glPolygonMode(GL_FRONT, 0x1234));
    expect(GL_INVALID_ENUM, "glPolygonMode(0x1234, GL_LINE)", || glPolygonMode(0x1234, GL_LINE));
    expect(GL_INVALID_ENUM, "glPolygonMode(GL_FRONT_AND_BACK, GL_FRONT)", || glPolygonMode(GL_FRONT_AND_BACK, GL_FRONT));
    assert_eq!(get_i(GL_POLYGON_MODE), vec![GL_FILL as i32, GL_FILL as i32]);

    expect(GL_INVALID_ENUM, "glShadeModel(0x1234)", || glShadeModel(0x1234));
    assert_eq!(get_i(GL_SHADE_MODEL), vec![GL_SMOOTH as i32]);

    expect(GL_INVALID_ENUM, "glHint(0x1234, GL_NICEST)", || glHint(0x1234, GL_NICEST));
    expect(GL_INVALID_ENUM, "glHint(GL_FOG_HINT, 0x1234)", || glHint(GL_FOG_HINT, 0x1234));
    expect(GL_INVALID_ENUM, "glHint(GL_LINE_SMOOTH_HINT, GL_FOG_HINT)", || glHint(GL_LINE_SMOOTH_HINT, GL_FOG_HINT));
    assert_eq!(get_i(GL_FOG_HINT), vec![GL_DONT_CARE as i32]);
    assert_eq!(get_i(GL_LINE_SMOOTH_HINT), vec![GL_DONT_CARE as i32]);

    expect(GL_INVALID_ENUM, "glEnable(0x1234)", || glEnable(0x1234));
    expect(GL_INVALID_ENUM, "glDisable(0x1234)", || glDisable(0x1234));
    expect(GL_INVALID_ENUM, "glIsEnabled(0x1234)", || assert_eq!(glIsEnabled(0x1234), 0));
    expect(GL_INVALID_ENUM, "glEnable(GL_CLIP_PLANE0 + 8)", || glEnable(GL_CLIP_PLANE0 + 8));
    expect(GL_INVALID_ENUM, "glEnable(GL_VIEWPORT)", || glEnable(GL_VIEWPORT));

    expect(GL_INVALID_ENUM, "glClipPlane(GL_CLIP_PLANE0 + 8)", || {
        let eq = [1.0f64, 0.0, 0.0, 0.0];
        // SAFETY: four doubles.
        unsafe { glClipPlane(GL_CLIP_PLANE0 + 8, eq.as_ptr()) }
    });
    expect(GL_INVALID_ENUM, "glGetClipPlane(GL_CLIP_PLANE0 - 1)", || {
        let mut eq = [7.0f64; 4];
        // SAFETY: room for four doubles.
        unsafe { glGetClipPlane(GL_CLIP_PLANE0 - 1, eq.as_mut_ptr()) };
        assert_eq!(eq, [7.0; 4], "glGetClipPlane with a bad plane wrote its output");
    });

    // Unknown glGet names: an error, and the output is left alone.
    for pname in [0x1234u32, 0, 0x7fff_ffff, GL_TRIANGLES] {
        expect(GL_INVALID_ENUM, &format!("glGetIntegerv(0x{pname:x})"), || {
            let mut v = [-7i32; 4];
            // SAFETY: room for four values.
            unsafe { glGetIntegerv(pname, v.as_mut_ptr()) };
            assert_eq!(v, [-7; 4], "glGetIntegerv(0x{pname:x}) wrote its output");
        });
        expect(GL_INVALID_ENUM, &format!("glGetBooleanv(0x{pname:x})"), || {
            let mut v = [7u8; 4];
            // SAFETY: room for four values.
            unsafe { glGetBooleanv(pname, v.as_mut_ptr()) };
            assert_eq!(v, [7; 4]);
        });
        expect(GL_INVALID_ENUM, &format!("glGetFloatv(0x{pname:x})"), || {
            let mut v = [-7.0f32; 4];
            // SAFETY: room for four values.
            unsafe { glGetFloatv(pname, v.as_mut_ptr()) };
            assert_eq!(v, [-7.0; 4]);
        });
        expect(GL_INVALID_ENUM, &format!("glGetDoublev(0x{pname:x})"), || {
            let mut v = [-7.0f64; 4];
            // SAFETY: room for four values.
            unsafe { glGetDoublev(pname, v.as_mut_ptr()) };
            assert_eq!(v, [-7.0; 4]);
        });
    }

    expect(GL_INVALID_ENUM, "glGetString(0x1234)", || assert!(glGetString(0x1234).is_null()));
    expect(GL_INVALID_ENUM, "glGetString(GL_VENDOR - 1)", || assert!(glGetString(GL_VENDOR - 1).is_null()));
    for n in [GL_VENDOR, GL_RENDERER, GL_VERSION, GL_EXTENSIONS] {
        expect(GL_NO_ERROR, "glGetString of a valid name", || assert!(!glGetString(n).is_null()));
    }

    expect(GL_INVALID_ENUM, "glPixelStorei(0x1234, 1)", || glPixelStorei(0x1234, 1));
    expect(GL_INVALID_ENUM, "glPixelStoref(0x1234, 1)", || glPixelStoref(0x1234, 1.0));

    let mut px = [0u8; 64];
    let mut read = |format: u32, ty: u32| {
        // SAFETY: a 1x1 image of any format and type fits in 64 bytes.
        unsafe { glReadPixels(0, 0, 1, 1, format, ty, px.as_mut_ptr().cast()) }
    };
    expect(GL_INVALID_ENUM, "glReadPixels format 0x1234", || read(0x1234, GL_UNSIGNED_BYTE));
    expect(GL_INVALID_ENUM, "glReadPixels format GL_UNSIGNED_BYTE", || read(GL_UNSIGNED_BYTE, GL_UNSIGNED_BYTE));
    expect(GL_INVALID_ENUM, "glReadPixels type 0x1234", || read(GL_RGBA, 0x1234));
    expect(GL_INVALID_ENUM, "glReadPixels type GL_RGBA", || read(GL_RGBA, GL_RGBA));
    expect(GL_INVALID_ENUM, "glReadPixels(GL_RGBA, GL_BITMAP)", || read(GL_RGBA, GL_BITMAP));
}

#[test]
fn invalid_values() {
    let c = Current::new();
    expect(GL_INVALID_VALUE, "glViewport negative width", || glViewport(0, 0, -1, 10));
    expect(GL_INVALID_VALUE, "glViewport negative height", || glViewport(0, 0, 10, -1));
    assert_eq!(get_i(GL_VIEWPORT), vec![0, 0, W, H], "a rejected glViewport changed the viewport");
    expect(GL_NO_ERROR, "glViewport negative origin", || glViewport(-5, -5, 10, 10));
    expect(GL_NO_ERROR, "glViewport zero size", || glViewport(0, 0, 0, 0));
    // Sizes beyond GL_MAX_VIEWPORT_DIMS are clamped, not an error.
    expect(GL_NO_ERROR, "glViewport huge", || glViewport(0, 0, i32::MAX, i32::MAX));
    let max = get_i(GL_MAX_VIEWPORT_DIMS);
    assert_eq!(get_i(GL_VIEWPORT), vec![0, 0, max[0], max[1]], "a huge viewport is clamped to GL_MAX_VIEWPORT_DIMS");
    glViewport(0, 0, W, H);
    // Depth range and clear values clamp to [0, 1].
    expect(GL_NO_ERROR, "glDepthRange(-1, 2)", || glDepthRange(-1.0, 2.0));
    let mut d = [0f64; 4];
    // SAFETY: room for the two values.
    unsafe { glGetDoublev(GL_DEPTH_RANGE, d.as_mut_ptr()) };
    assert_eq!(&d[..2], &[0.0, 1.0]);
    expect(GL_NO_ERROR, "glClearColor out of range", || glClearColor(2.0, -1.0, 0.5, 1.0));
    // SAFETY: room for the four values.
    unsafe { glGetDoublev(GL_COLOR_CLEAR_VALUE, d.as_mut_ptr()) };
    assert_eq!(d, [1.0, 0.0, 0.5, 1.0]);
    expect(GL_NO_ERROR, "glClearDepth(3)", || glClearDepth(3.0));
    // SAFETY: room for the value.
    unsafe { glGetDoublev(GL_DEPTH_CLEAR_VALUE, d.as_mut_ptr()) };
    assert_eq!(d[0], 1.0);
    glClearColor(0.0, 0.0, 0.0, 0.0);

    expect(GL_INVALID_VALUE, "glScissor negative width", || glScissor(0, 0, -1, 1));
    expect(GL_INVALID_VALUE, "glScissor negative height", || glScissor(0, 0, 1, -1));
    assert_eq!(get_i(GL_SCISSOR_BOX), vec![0, 0, W, H], "a rejected glScissor changed the box");

    expect(GL_INVALID_VALUE, "glPointSize(0)", || glPointSize(0.0));
    expect(GL_INVALID_VALUE, "glPointSize(-1)", || glPointSize(-1.0));
    expect(GL_INVALID_VALUE, "glLineWidth(0)", || glLineWidth(0.0));
    expect(GL_INVALID_VALUE, "glLineWidth(-1)", || glLineWidth(-1.0));
    let mut f = [0.0f32; 1];
    // SAFETY: one float each.
    unsafe { glGetFloatv(GL_POINT_SIZE, f.as_mut_ptr()) };
    assert_eq!(f[0], 1.0);
    // SAFETY: one float.
    unsafe { glGetFloatv(GL_LINE_WIDTH, f.as_mut_ptr()) };
    assert_eq!(f[0], 1.0);

    glMatrixMode(GL_PROJECTION);
    for (args, what) in [
        ((-1.0, 1.0, -1.0, 1.0, 0.0, 10.0), "near = 0"),
        ((-1.0, 1.0, -1.0, 1.0, -1.0, 10.0), "near < 0"),
        ((-1.0, 1.0, -1.0, 1.0, 1.0, 0.0), "far = 0"),
        ((-1.0, 1.0, -1.0, 1.0, 1.0, -2.0), "far < 0"),
        ((1.0, 1.0, -1.0, 1.0, 1.0, 10.0), "left = right"),
        ((-1.0, 1.0, 2.0, 2.0, 1.0, 10.0), "bottom = top"),
        ((-1.0, 1.0, -1.0, 1.0, 3.0, 3.0), "near = far"),
    ] {
        let (l, r, b, t, n, fa) = args;
        expect(GL_INVALID_VALUE, &format!("glFrustum {what}"), || glFrustum(l, r, b, t, n, fa));
    }
    for (args, what) in [
        ((1.0, 1.0, -1.0, 1.0, -1.0, 1.0), "left = right"),
        ((-1.0, 1.0, 0.5, 0.5, -1.0, 1.0), "bottom = top"),
        ((-1.0, 1.0, -1.0, 1.0, 2.0, 2.0), "near = far"),
    ] {
        let (l, r, b, t, n, fa) = args;
        expect(GL_INVALID_VALUE, &format!("glOrtho {what}"), || glOrtho(l, r, b, t, n, fa));
    }
    expect(GL_NO_ERROR, "glOrtho with near < 0", || glOrtho(-1.0, 1.0, -1.0, 1.0, -5.0, -1.0));
    let mut m = [0.0f64; 16];
    glLoadIdentity();
    glFrustum(1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
    // SAFETY: room for a matrix.
    unsafe { glGetDoublev(GL_PROJECTION_MATRIX, m.as_mut_ptr()) };
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    assert_eq!(m, glam::DMat4::IDENTITY.to_cols_array(), "a rejected glFrustum changed the matrix");
    glMatrixMode(GL_MODELVIEW);

    // glClear with bits outside the four buffer bits: an error and nothing cleared.
    glClearColor(1.0, 0.0, 0.0, 1.0);
    expect(GL_INVALID_VALUE, "glClear(0x1)", || glClear(0x1));
    expect(GL_INVALID_VALUE, "glClear(COLOR | 0x80000000)", || glClear(GL_COLOR_BUFFER_BIT | 0x8000_0000));
    expect(GL_INVALID_VALUE, "glClear(COLOR | 0x8)", || glClear(GL_COLOR_BUFFER_BIT | 0x0008));
    assert_eq!(c.pixel(3, 3), [0, 0, 0, 0], "a rejected glClear cleared");
    expect(GL_NO_ERROR, "glClear(0)", || glClear(0));
    expect(GL_NO_ERROR, "glClear(all four bits)", || {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT)
    });
    assert_eq!(c.pixel(3, 3), [255, 0, 0, 255]);

    for pname in [GL_PACK_ALIGNMENT, GL_UNPACK_ALIGNMENT] {
        for bad in [0, 3, 5, 16, -1] {
            expect(GL_INVALID_VALUE, &format!("glPixelStorei(0x{pname:x}, {bad})"), || glPixelStorei(pname, bad));
        }
        assert_eq!(get_i(pname), vec![4], "a rejected alignment was stored");
        for good in [1, 2, 4, 8] {
            expect(GL_NO_ERROR, "valid alignment", || glPixelStorei(pname, good));
        }
    }
    for pname in [GL_PACK_ROW_LENGTH, GL_PACK_SKIP_ROWS, GL_PACK_SKIP_PIXELS, GL_UNPACK_ROW_LENGTH, GL_UNPACK_SKIP_ROWS, GL_UNPACK_SKIP_PIXELS] {
        expect(GL_INVALID_VALUE, &format!("glPixelStorei(0x{pname:x}, -1)"), || glPixelStorei(pname, -1));
    }
    glPixelStorei(GL_PACK_ALIGNMENT, 4);

    let mut px = [0u8; 64];
    let mut read = |w: i32, h: i32, format: u32, ty: u32| {
        // SAFETY: any image read here is at most 1x1 pixels of 16 bytes.
        unsafe { glReadPixels(0, 0, w, h, format, ty, px.as_mut_ptr().cast()) }
    };
    expect(GL_INVALID_VALUE, "glReadPixels width -1", || read(-1, 1, GL_RGBA, GL_UNSIGNED_BYTE));
    expect(GL_INVALID_VALUE, "glReadPixels height -1", || read(1, -1, GL_RGBA, GL_UNSIGNED_BYTE));
    expect(GL_NO_ERROR, "glReadPixels 0x0", || read(0, 0, GL_RGBA, GL_UNSIGNED_BYTE));
    // Packed types need a format with their number of components.
    expect(GL_INVALID_OPERATION, "glReadPixels(GL_RGBA, GL_UNSIGNED_SHORT_5_6_5)", || read(1, 1, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5));
    expect(GL_INVALID_OPERATION, "glReadPixels(GL_RGB, GL_UNSIGNED_INT_8_8_8_8)", || read(1, 1, GL_RGB, GL_UNSIGNED_INT_8_8_8_8));
    expect(GL_NO_ERROR, "glReadPixels(GL_RGB, GL_UNSIGNED_SHORT_5_6_5)", || read(1, 1, GL_RGB, GL_UNSIGNED_SHORT_5_6_5));
}

#[test]
fn reading_a_missing_depth_buffer_is_an_invalid_operation() {
    let _c = Current::with_depth(0);
    let mut px = [0u8; 16];
    expect(GL_INVALID_OPERATION, "glReadPixels(GL_DEPTH_COMPONENT) without a depth buffer", || {
        // SAFETY: 16 bytes for one float.
        unsafe { glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, px.as_mut_ptr().cast()) }
    });
    assert_eq!(get_i(GL_DEPTH_BITS), vec![0]);
}

// ---------------------------------------------------------------------------

/// The commands that are not allowed between glBegin and glEnd (§2.6.3).
fn outside_only_commands() -> Vec<(&'static str, Box<dyn Fn()>)> {
    let m16f = [1.0f32, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 5.0, 0.0, 0.0, 1.0];
    let m16d = m16f.map(|v| v as f64);
    // SAFETY (all closures below): every pointer points to enough values for its call.
    vec![
        ("glMatrixMode", Box::new(|| glMatrixMode(GL_PROJECTION))),
        ("glLoadIdentity", Box::new(|| glLoadIdentity())),
        ("glLoadMatrixf", Box::new(move || unsafe { glLoadMatrixf(m16f.as_ptr()) })),
        ("glLoadMatrixd", Box::new(move || unsafe { glLoadMatrixd(m16d.as_ptr()) })),
        ("glMultMatrixf", Box::new(move || unsafe { glMultMatrixf(m16f.as_ptr()) })),
        ("glMultMatrixd", Box::new(move || unsafe { glMultMatrixd(m16d.as_ptr()) })),
        ("glLoadTransposeMatrixf", Box::new(move || unsafe { glLoadTransposeMatrixf(m16f.as_ptr()) })),
        ("glLoadTransposeMatrixd", Box::new(move || unsafe { glLoadTransposeMatrixd(m16d.as_ptr()) })),
        ("glMultTransposeMatrixf", Box::new(move || unsafe { glMultTransposeMatrixf(m16f.as_ptr()) })),
        ("glMultTransposeMatrixd", Box::new(move || unsafe { glMultTransposeMatrixd(m16d.as_ptr()) })),
        ("glTranslatef", Box::new(|| glTranslatef(1.0, 2.0, 3.0))),
        ("glTranslated", Box::new(|| glTranslated(1.0, 2.0, 3.0))),
        ("glRotatef", Box::new(|| glRotatef(30.0, 0.0, 0.0, 1.0))),
        ("glRotated", Box::new(|| glRotated(30.0, 0.0, 0.0, 1.0))),
        ("glRotatef zero axis", Box::new(|| glRotatef(30.0, 0.0, 0.0, 0.0))),
        ("glScalef", Box::new(|| glScalef(2.0, 2.0, 2.0))),
        ("glScaled", Box::new(|| glScaled(2.0, 2.0, 2.0))),
        ("glFrustum", Box::new(|| glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0))),
        ("glFrustum invalid", Box::new(|| glFrustum(-1.0, 1.0, -1.0, 1.0, 0.0, 10.0))),
        ("glOrtho", Box::new(|| glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0))),
        ("glPushMatrix", Box::new(|| glPushMatrix())),
        ("glPopMatrix", Box::new(|| glPopMatrix())),
        ("glViewport", Box::new(|| glViewport(1, 1, 4, 4))),
        ("glViewport invalid", Box::new(|| glViewport(1, 1, -4, 4))),
        ("glDepthRange", Box::new(|| glDepthRange(0.2, 0.8))),
        ("glClipPlane", Box::new(|| unsafe { glClipPlane(GL_CLIP_PLANE0, [1.0f64, 0.0, 0.0, 0.0].as_ptr()) })),
        ("glGetClipPlane", Box::new(|| unsafe { glGetClipPlane(GL_CLIP_PLANE0, [0.0f64; 4].as_mut_ptr()) })),
        ("glEnable", Box::new(|| glEnable(GL_DEPTH_TEST))),
        ("glEnable invalid", Box::new(|| glEnable(0x1234))),
        ("glDisable", Box::new(|| glDisable(GL_DITHER))),
        ("glIsEnabled", Box::new(|| assert_eq!(glIsEnabled(GL_DITHER), 0, "glIsEnabled inside Begin/End answered"))),
        ("glPointSize", Box::new(|| glPointSize(3.0))),
        ("glLineWidth", Box::new(|| glLineWidth(3.0))),
        ("glPolygonMode", Box::new(|| glPolygonMode(GL_FRONT_AND_BACK, GL_LINE))),
        ("glCullFace", Box::new(|| glCullFace(GL_FRONT))),
        ("glCullFace invalid", Box::new(|| glCullFace(0x1234))),
        ("glFrontFace", Box::new(|| glFrontFace(GL_CW))),
        ("glShadeModel", Box::new(|| glShadeModel(GL_FLAT))),
        ("glHint", Box::new(|| glHint(GL_FOG_HINT, GL_NICEST))),
        ("glDepthFunc", Box::new(|| glDepthFunc(GL_ALWAYS))),
        ("glDepthMask", Box::new(|| glDepthMask(0))),
        ("glClearDepth", Box::new(|| glClearDepth(0.5))),
        ("glClearColor", Box::new(|| glClearColor(0.0, 1.0, 0.0, 1.0))),
        ("glClearStencil", Box::new(|| glClearStencil(3))),
        ("glColorMask", Box::new(|| glColorMask(0, 0, 0, 0))),
        ("glScissor", Box::new(|| glScissor(1, 1, 2, 2))),
        ("glClear", Box::new(|| glClear(GL_COLOR_BUFFER_BIT))),
        ("glClear invalid", Box::new(|| glClear(0x1))),
        ("glFlush", Box::new(|| glFlush())),
        ("glFinish", Box::new(|| glFinish())),
        ("glGetError", Box::new(|| assert_eq!(glGetError(), GL_NO_ERROR, "glGetError inside Begin/End returns 0"))),
        ("glGetIntegerv", Box::new(|| {
            let mut v = [-9i32; 4];
            unsafe { glGetIntegerv(GL_VIEWPORT, v.as_mut_ptr()) };
            assert_eq!(v, [-9; 4], "glGetIntegerv inside Begin/End wrote its output");
        })),
        ("glGetBooleanv", Box::new(|| unsafe { glGetBooleanv(GL_DEPTH_TEST, [0u8; 4].as_mut_ptr()) })),
        ("glGetFloatv", Box::new(|| unsafe { glGetFloatv(GL_LINE_WIDTH, [0f32; 4].as_mut_ptr()) })),
        ("glGetDoublev", Box::new(|| unsafe { glGetDoublev(GL_MODELVIEW_MATRIX, [0f64; 16].as_mut_ptr()) })),
        ("glGetString", Box::new(|| assert!(glGetString(GL_VENDOR).is_null(), "glGetString inside Begin/End answered"))),
        ("glPixelStorei", Box::new(|| glPixelStorei(GL_PACK_ALIGNMENT, 1))),
        ("glPixelStoref", Box::new(|| glPixelStoref(GL_PACK_ALIGNMENT, 1.0))),
        ("glReadPixels", Box::new(|| unsafe { glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, [0u8; 4].as_mut_ptr().cast()) })),
        ("glRectf", Box::new(|| glRectf(0.0, 0.0, 1.0, 1.0))),
        ("glBegin (nested)", Box::new(|| glBegin(GL_POINTS))),
        ("glBegin (nested, invalid mode)", Box::new(|| glBegin(0x1234))),
    ]
}

fn state_snapshot() -> Vec<Vec<i32>> {
    let mut s: Vec<Vec<i32>> = [
        GL_MATRIX_MODE,
        GL_VIEWPORT,
        GL_DEPTH_RANGE,
        GL_DEPTH_TEST,
        GL_DITHER,
        GL_POINT_SIZE,
        GL_LINE_WIDTH,
        GL_POLYGON_MODE,
        GL_CULL_FACE_MODE,
        GL_FRONT_FACE,
        GL_SHADE_MODEL,
        GL_FOG_HINT,
        GL_DEPTH_FUNC,
        GL_DEPTH_WRITEMASK,
        GL_DEPTH_CLEAR_VALUE,
        GL_COLOR_CLEAR_VALUE,
        GL_STENCIL_CLEAR_VALUE,
        GL_COLOR_WRITEMASK,
        GL_SCISSOR_BOX,
        GL_PACK_ALIGNMENT,
        GL_MODELVIEW_STACK_DEPTH,
        GL_PROJECTION_STACK_DEPTH,
    ]
    .iter()
    .map(|&p| get_i(p))
    .collect();
    for m in [GL_MODELVIEW_MATRIX, GL_PROJECTION_MATRIX] {
        let mut v = [0f32; 16];
        // SAFETY: room for a matrix.
        unsafe { glGetFloatv(m, v.as_mut_ptr()) };
        s.push(v.iter().map(|x| x.to_bits() as i32).collect());
    }
    let mut eq = [0f64; 4];
    // SAFETY: room for a plane.
    unsafe { glGetClipPlane(GL_CLIP_PLANE0, eq.as_mut_ptr()) };
    s.push(eq.iter().map(|x| x.to_bits() as i32).collect());
    s
}

#[test]
fn commands_between_begin_and_end_are_invalid_operations_without_effect() {
    let c = Current::new();
    glClearColor(0.0, 0.0, 1.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix(); // so that a glPopMatrix would succeed outside
    assert_eq!(glGetError(), GL_NO_ERROR);
    let before = state_snapshot();
    for (what, cmd) in outside_only_commands() {
        glBegin(GL_POINTS);
        cmd();
        glEnd();
        let got = glGetError();
        assert!(got == GL_INVALID_OPERATION, "{what} between glBegin and glEnd: got {}, want GL_INVALID_OPERATION", name(got));
        assert_eq!(glGetError(), GL_NO_ERROR, "{what}: flag not cleared");
        assert_eq!(state_snapshot(), before, "{what} between glBegin and glEnd changed state");
        assert_eq!(c.pixel(5, 5), [0, 0, 255, 255], "{what} between glBegin and glEnd changed the image");
    }
}

#[test]
fn vertex_commands_are_allowed_between_begin_and_end() {
    let c = Current::new();
    glBegin(GL_TRIANGLES);
    glColor3f(1.0, 0.0, 0.0);
    glColor4ub(255, 0, 0, 255);
    glNormal3f(0.0, 0.0, 1.0);
    glTexCoord2f(0.0, 0.0);
    glEdgeFlag(1);
    glVertex2f(-1.0, -1.0);
    glVertex3f(3.0, -1.0, 0.0);
    glVertex4f(-1.0, 3.0, 0.0, 1.0);
    glEnd();
    assert_eq!(glGetError(), GL_NO_ERROR);
    assert_eq!(c.pixel(5, 5), [255, 0, 0, 255]);
}

#[test]
fn nested_begin_keeps_the_outer_primitive_and_end_without_begin_fails() {
    let c = Current::new();
    expect(GL_INVALID_OPERATION, "glEnd without glBegin", || glEnd());
    glColor3f(0.0, 1.0, 0.0);
    glBegin(GL_TRIANGLES);
    glBegin(GL_POINTS);
    glVertex2f(-1.0, -1.0);
    glVertex2f(3.0, -1.0);
    glVertex2f(-1.0, 3.0);
    glEnd();
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    assert_eq!(c.pixel(8, 8), [0, 255, 0, 255], "the outer triangle was not drawn");
    expect(GL_INVALID_OPERATION, "a second glEnd", || glEnd());
}

#[test]
fn stack_overflow_and_underflow_on_each_stack() {
    let _c = Current::new();
    for (mode, max_enum, depth_enum, matrix_enum) in [
        (GL_MODELVIEW, GL_MAX_MODELVIEW_STACK_DEPTH, GL_MODELVIEW_STACK_DEPTH, GL_MODELVIEW_MATRIX),
        (GL_PROJECTION, GL_MAX_PROJECTION_STACK_DEPTH, GL_PROJECTION_STACK_DEPTH, GL_PROJECTION_MATRIX),
        (GL_TEXTURE, GL_MAX_TEXTURE_STACK_DEPTH, GL_TEXTURE_STACK_DEPTH, GL_TEXTURE_MATRIX),
    ] {
        glMatrixMode(mode);
        expect(GL_STACK_UNDERFLOW, "glPopMatrix at depth 1", || glPopMatrix());
        let max = get_i(max_enum)[0];
        for _ in 1..max {
            glPushMatrix();
        }
        assert_eq!(glGetError(), GL_NO_ERROR);
        glTranslatef(1.0, 2.0, 3.0);
        let mut top = [0f32; 16];
        // SAFETY: room for a matrix.
        unsafe { glGetFloatv(matrix_enum, top.as_mut_ptr()) };
        expect(GL_STACK_OVERFLOW, "glPushMatrix on a full stack", || glPushMatrix());
        assert_eq!(get_i(depth_enum), vec![max]);
        let mut after = [0f32; 16];
        // SAFETY: room for a matrix.
        unsafe { glGetFloatv(matrix_enum, after.as_mut_ptr()) };
        assert_eq!(top, after, "an overflowing push changed the top");
        // Overflow twice: still only one error to read.
        glPushMatrix();
        glPushMatrix();
        assert_eq!(glGetError(), GL_STACK_OVERFLOW);
        assert_eq!(glGetError(), GL_NO_ERROR);
        for _ in 1..max {
            glPopMatrix();
        }
        assert_eq!(glGetError(), GL_NO_ERROR);
        expect(GL_STACK_UNDERFLOW, "glPopMatrix after popping everything", || glPopMatrix());
        assert_eq!(get_i(depth_enum), vec![1]);
    }
}

#[test]
fn the_first_error_sticks_until_read() {
    let _c = Current::new();
    glMatrixMode(0x1234); // GL_INVALID_ENUM
    glViewport(0, 0, -1, -1); // GL_INVALID_VALUE
    glEnd(); // GL_INVALID_OPERATION
    glPopMatrix(); // GL_STACK_UNDERFLOW
    // Later failing commands still have no effect.
    assert_eq!(get_i(GL_VIEWPORT), vec![0, 0, W, H]);
    assert_eq!(glGetError(), GL_INVALID_ENUM, "the first error is reported");
    assert_eq!(glGetError(), GL_NO_ERROR, "and only once");
    assert_eq!(glGetError(), GL_NO_ERROR);
    // A successful command does not clear a pending error.
    glPointSize(-1.0);
    glPointSize(2.0);
    glClear(GL_COLOR_BUFFER_BIT);
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    assert_eq!(glGetError(), GL_NO_ERROR);
}

#[test]
fn errors_belong_to_their_context() {
    let a = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, null_mut());
    let b = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, null_mut());
    let mut ba = vec![0u8; 4 * 4 * 4];
    let mut bb = vec![0u8; 4 * 4 * 4];
    assert_eq!(OSMesaMakeCurrent(a, ba.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 4, 4), 1);
    glMatrixMode(0x1234);
    assert_eq!(OSMesaMakeCurrent(b, bb.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 4, 4), 1);
    assert_eq!(glGetError(), GL_NO_ERROR, "context b sees context a's error");
    glLineWidth(0.0);
    assert_eq!(OSMesaMakeCurrent(a, ba.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 4, 4), 1);
    assert_eq!(glGetError(), GL_INVALID_ENUM, "context a's error was lost by switching contexts");
    assert_eq!(OSMesaMakeCurrent(b, bb.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 4, 4), 1);
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    OSMesaMakeCurrent(null_mut(), null_mut(), 0, 0, 0);
    OSMesaDestroyContext(a);
    OSMesaDestroyContext(b);
}

// ---------------------------------------------------------------------------

/// Calls (nearly) every GL entry point once with plausible arguments.
fn call_everything() {
    let m16f = [1.0f32; 16];
    let m16d = [1.0f64; 16];
    let v4f = [0.5f32; 4];
    let v4d = [0.5f64; 4];
    let v4i = [1i32; 4];
    let v4s = [1i16; 4];
    let v4b = [1i8; 4];
    let v4ub = [1u8; 4];
    let v4us = [1u16; 4];
    let v4ui = [1u32; 4];
    let mut out_i = [-3i32; 16];
    let mut out_f = [-3.0f32; 16];
    let mut out_d = [-3.0f64; 16];
    let mut out_b = [9u8; 16];
    let mut pixels = [0xabu8; 64];
    // SAFETY: every pointer points to enough values for its call.
    unsafe {
        glBegin(GL_TRIANGLES);
        glColor3f(1.0, 0.0, 0.0);
        glColor4f(1.0, 0.0, 0.0, 1.0);
        glColor3ub(1, 2, 3);
        glColor4ub(1, 2, 3, 4);
        glColor3d(1.0, 0.0, 0.0);
        glColor3fv(v4f.as_ptr());
        glColor4fv(v4f.as_ptr());
        glColor3dv(v4d.as_ptr());
        glColor4dv(v4d.as_ptr());
        glColor3bv(v4b.as_ptr());
        glColor4ubv(v4ub.as_ptr());
        glColor3sv(v4s.as_ptr());
        glColor3iv(v4i.as_ptr());
        glColor4usv(v4us.as_ptr());
        glColor4uiv(v4ui.as_ptr());
        glNormal3f(0.0, 0.0, 1.0);
        glNormal3fv(v4f.as_ptr());
        glNormal3dv(v4d.as_ptr());
        glNormal3bv(v4b.as_ptr());
        glNormal3iv(v4i.as_ptr());
        glTexCoord2f(0.0, 1.0);
        glTexCoord4fv(v4f.as_ptr());
        glTexCoord1d(0.0);
        glTexCoord3iv(v4i.as_ptr());
        glEdgeFlag(1);
        glVertex2f(0.0, 0.0);
        glVertex3f(0.0, 0.0, 0.0);
        glVertex4f(0.0, 0.0, 0.0, 1.0);
        glVertex2i(0, 0);
        glVertex3d(0.0, 0.0, 0.0);
        glVertex2fv(v4f.as_ptr());
        glVertex3fv(v4f.as_ptr());
        glVertex4fv(v4f.as_ptr());
        glVertex2dv(v4d.as_ptr());
        glVertex3iv(v4i.as_ptr());
        glVertex4sv(v4s.as_ptr());
        glEnd();
        glRectf(0.0, 0.0, 1.0, 1.0);
        glRecti(0, 0, 1, 1);
        glRectfv(v4f.as_ptr(), v4f.as_ptr().add(2));
        glRectdv(v4d.as_ptr(), v4d.as_ptr().add(2));
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glLoadMatrixf(m16f.as_ptr());
        glLoadMatrixd(m16d.as_ptr());
        glMultMatrixf(m16f.as_ptr());
        glMultMatrixd(m16d.as_ptr());
        glLoadTransposeMatrixf(m16f.as_ptr());
        glLoadTransposeMatrixd(m16d.as_ptr());
        glMultTransposeMatrixf(m16f.as_ptr());
        glMultTransposeMatrixd(m16d.as_ptr());
        glTranslatef(1.0, 2.0, 3.0);
        glTranslated(1.0, 2.0, 3.0);
        glRotatef(1.0, 0.0, 0.0, 1.0);
        glRotated(1.0, 0.0, 0.0, 1.0);
        glScalef(1.0, 2.0, 3.0);
        glScaled(1.0, 2.0, 3.0);
        glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 2.0);
        glOrtho(-1.0, 1.0, -1.0, 1.0, 1.0, 2.0);
        glPushMatrix();
        glPopMatrix();
        glPopMatrix();
        glMatrixMode(GL_MODELVIEW);
        glViewport(0, 0, 4, 4);
        glDepthRange(0.0, 1.0);
        glClipPlane(GL_CLIP_PLANE0, v4d.as_ptr());
        glGetClipPlane(GL_CLIP_PLANE0, out_d.as_mut_ptr());
        glEnable(GL_DEPTH_TEST);
        glDisable(GL_DEPTH_TEST);
        let _ = glIsEnabled(GL_DEPTH_TEST);
        glPointSize(2.0);
        glLineWidth(2.0);
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
        glCullFace(GL_BACK);
        glFrontFace(GL_CCW);
        glShadeModel(GL_SMOOTH);
        glHint(GL_FOG_HINT, GL_NICEST);
        glDepthFunc(GL_LEQUAL);
        glDepthMask(1);
        glClearDepth(1.0);
        glClearColor(0.0, 1.0, 0.0, 1.0);
        glClearStencil(0);
        glColorMask(1, 1, 1, 1);
        glScissor(0, 0, 4, 4);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glFlush();
        glFinish();
        let _ = glGetError();
        glGetBooleanv(GL_DEPTH_TEST, out_b.as_mut_ptr());
        glGetIntegerv(GL_VIEWPORT, out_i.as_mut_ptr());
        glGetFloatv(GL_MODELVIEW_MATRIX, out_f.as_mut_ptr());
        glGetDoublev(GL_PROJECTION_MATRIX, out_d.as_mut_ptr());
        let _ = glGetString(GL_VERSION);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glPixelStoref(GL_PACK_ALIGNMENT, 4.0);
        glReadPixels(0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, pixels.as_mut_ptr().cast());
    }
}

#[test]
fn without_a_current_context_every_call_does_nothing() {
    // A fresh thread has no current context.
    std::thread::spawn(|| {
        assert!(OSMesaGetCurrentContext().is_null());
        call_everything();
        assert_eq!(glGetError(), GL_NO_ERROR);
        assert!(glGetString(GL_VENDOR).is_null());
        assert_eq!(glIsEnabled(GL_DITHER), 0);
        let mut v = [-3i32; 4];
        // SAFETY: room for four values.
        unsafe { glGetIntegerv(GL_VIEWPORT, v.as_mut_ptr()) };
        assert_eq!(v, [-3; 4], "glGetIntegerv without a context wrote its output");
        let mut px = [0xabu8; 16];
        // SAFETY: room for 2x2 RGBA bytes.
        unsafe { glReadPixels(0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, px.as_mut_ptr().cast()) };
        assert_eq!(px, [0xab; 16], "glReadPixels without a context wrote its output");
        let mut n = -3;
        // SAFETY: one GLint.
        unsafe { OSMesaGetIntegerv(0x20 /* OSMESA_WIDTH */, &mut n) };
        assert_eq!(n, -3);
        OSMesaPixelStore(0x10 /* OSMESA_ROW_LENGTH */, 5);
    })
    .join()
    .expect("a GL call without a current context panicked");
}

#[test]
fn after_release_calls_do_not_reach_the_old_context() {
    let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, null_mut());
    let mut buf = vec![0u8; 4 * 4 * 4];
    assert_eq!(OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 4, 4), 1);
    glClearColor(0.0, 0.0, 1.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    assert_eq!(OSMesaMakeCurrent(null_mut(), null_mut(), 0, 0, 0), 1);
    assert!(OSMesaGetCurrentContext().is_null());
    assert_eq!(&buf[..4], &[0, 0, 255, 255], "glFinish did not write the image out");
    call_everything();
    glMatrixMode(0x1234);
    assert_eq!(OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 4, 4), 1);
    assert_eq!(glGetError(), GL_NO_ERROR, "a call made with no current context recorded an error");
    assert_eq!(get_i(GL_VIEWPORT), vec![0, 0, 4, 4], "a call made with no current context changed state");
    let mut px = [0u8; 4];
    // SAFETY: room for one RGBA pixel.
    unsafe { glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px.as_mut_ptr().cast()) };
    assert_eq!(px, [0, 0, 255, 255], "a call made with no current context changed the image");
    OSMesaMakeCurrent(null_mut(), null_mut(), 0, 0, 0);
    OSMesaDestroyContext(ctx);
}

#[test]
fn null_pointers_never_crash() {
    let c = Current::new();
    let run = || {
        // SAFETY: NULL is what is being tested; the entry points must check for it.
        unsafe {
            glColor3fv(null());
            glColor4fv(null());
            glColor3dv(null());
            glColor4ubv(null());
            glColor3bv(null());
            glColor4iv(null());
            glColor3usv(null());
            glNormal3fv(null());
            glNormal3dv(null());
            glNormal3bv(null());
            glNormal3sv(null());
            glTexCoord1fv(null());
            glTexCoord2fv(null());
            glTexCoord3dv(null());
            glTexCoord4iv(null());
            glEdgeFlagv(null());
            glVertex2fv(null());
            glVertex3fv(null());
            glVertex4fv(null());
            glVertex2dv(null());
            glVertex3dv(null());
            glVertex4dv(null());
            glVertex2iv(null());
            glVertex3sv(null());
            glVertex4iv(null());
        }
    };
    glBegin(GL_TRIANGLES);
    run();
    glEnd();
    run();
    // SAFETY: as above.
    unsafe {
        glRectfv(null(), null());
        glRectiv([0i32, 0].as_ptr(), null());
        glRectdv(null(), [1.0f64, 1.0].as_ptr());
        glRectsv(null(), null());
        glLoadMatrixf(null());
        glLoadMatrixd(null());
        glMultMatrixf(null());
        glMultMatrixd(null());
        glLoadTransposeMatrixf(null());
        glLoadTransposeMatrixd(null());
        glMultTransposeMatrixf(null());
        glMultTransposeMatrixd(null());
        glClipPlane(GL_CLIP_PLANE0, null());
        glGetClipPlane(GL_CLIP_PLANE0, null_mut());
        glGetBooleanv(GL_VIEWPORT, null_mut());
        glGetIntegerv(GL_VIEWPORT, null_mut());
        glGetFloatv(GL_MODELVIEW_MATRIX, null_mut());
        glGetDoublev(GL_PROJECTION_MATRIX, null_mut());
        glGetIntegerv(0x1234, null_mut());
        glReadPixels(0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, null_mut());
        glReadPixels(0, 0, 4, 4, GL_DEPTH_COMPONENT, GL_FLOAT, null_mut());
        OSMesaGetIntegerv(0x20, null_mut());
    }
    assert_eq!(glGetError(), GL_INVALID_ENUM, "glGetIntegerv(0x1234, NULL)");
    // NULL data with an invalid request still reports the request's error.
    expect(GL_INVALID_VALUE, "glReadPixels(NULL) with width -1", || {
        // SAFETY: as above.
        unsafe { glReadPixels(0, 0, -1, 4, GL_RGBA, GL_UNSIGNED_BYTE, null_mut()) }
    });
    // Nothing above changed the matrices, and the context still works.
    let _ = glGetError();
    let mut m = [0f64; 16];
    // SAFETY: room for a matrix.
    unsafe { glGetDoublev(GL_MODELVIEW_MATRIX, m.as_mut_ptr()) };
    assert_eq!(m, glam::DMat4::IDENTITY.to_cols_array(), "a NULL matrix pointer changed the matrix");
    glClearColor(1.0, 1.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    assert_eq!(c.pixel(0, 0), [255, 255, 0, 255]);
    assert_eq!(glGetError(), GL_NO_ERROR);
}
