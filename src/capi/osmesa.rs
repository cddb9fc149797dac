//! The OSMesa API (Mesa's osmesa.h): contexts that render into a buffer the
//! caller owns. swgl renders into the context's own planes and converts them
//! into the caller's buffer, in its format, on glFinish, glFlush, glReadPixels
//! and when the context stops being current. Like Mesa's, the image is
//! written over the whole buffer: what the caller left in it is not read.

use super::{current_ptr, set_current_ptr};
use crate::enums::*;
use crate::Context;
use libc::{c_char, c_int, c_void};
use std::sync::atomic::{AtomicU8, AtomicUsize, Ordering};

/// OSMesa colour-buffer formats (values of osmesa.h).
pub const OSMESA_RGBA: u32 = GL_RGBA;
/// BGRA bytes.
pub const OSMESA_BGRA: u32 = 0x1;
/// ARGB bytes.
pub const OSMESA_ARGB: u32 = 0x2;
/// RGB bytes.
pub const OSMESA_RGB: u32 = GL_RGB;
/// BGR bytes.
pub const OSMESA_BGR: u32 = 0x4;
/// 16-bit 5-6-5 pixels.
pub const OSMESA_RGB_565: u32 = 0x5;
const OSMESA_ROW_LENGTH: c_int = 0x10;
const OSMESA_Y_UP: c_int = 0x11;
const OSMESA_WIDTH: c_int = 0x20;
const OSMESA_HEIGHT: c_int = 0x21;
const OSMESA_FORMAT: c_int = 0x22;
const OSMESA_TYPE: c_int = 0x23;
const OSMESA_MAX_WIDTH: c_int = 0x24;
const OSMESA_MAX_HEIGHT: c_int = 0x25;
const OSMESA_DEPTH_BITS: c_int = 0x30;
const OSMESA_STENCIL_BITS: c_int = 0x31;
const OSMESA_ACCUM_BITS: c_int = 0x32;
const OSMESA_PROFILE: c_int = 0x33;
const OSMESA_CORE_PROFILE: c_int = 0x34;
const OSMESA_CONTEXT_MAJOR_VERSION: c_int = 0x36;
const OSMESA_CONTEXT_MINOR_VERSION: c_int = 0x37;

/// `OsContext::bound`: current on no thread.
const UNBOUND: u8 = 0;
/// `OsContext::bound`: current on one thread.
const BOUND: u8 = 1;
/// `OsContext::bound`: current on one thread and destroyed by another; the
/// thread that releases it frees it.
const DOOMED: u8 = 2;

/// Contexts created and not yet freed (see [`live_contexts`]).
static LIVE: AtomicUsize = AtomicUsize::new(0);

/// How many OSMesa contexts exist (created and not yet freed): for tests
/// that a destroyed context is freed, also when it was current elsewhere.
#[doc(hidden)]
pub fn live_contexts() -> usize {
    LIVE.load(Ordering::Relaxed)
}

impl Drop for OsContext {
    fn drop(&mut self) {
        LIVE.fetch_sub(1, Ordering::Relaxed);
    }
}

/// Largest buffer side OSMesaMakeCurrent accepts.
pub const MAX_SIZE: i32 = 16384;

/// What an `OSMesaContext` handle points to.
pub struct OsContext {
    pub(crate) ctx: Context,
    format: u32,
    depth_bits: u32,
    buffer: *mut u8,
    ty: u32,
    width: i32,
    height: i32,
    row_length: i32,
    y_up: bool,
    viewport_initialized: bool,
    /// The caller's buffer does not hold the latest image yet.
    stale: bool,
    /// What OSMesaGetDepthBuffer hands out: the depth buffer in Mesa's layout.
    depth_copy: Vec<u8>,
    /// [`UNBOUND`], [`BOUND`] (current on some thread) or [`DOOMED`]
    /// (current on a thread, and destroyed by another: freed when released).
    bound: AtomicU8,
}

fn bytes_per_pixel(format: u32) -> usize {
    match format {
        OSMESA_RGB | OSMESA_BGR => 3,
        OSMESA_RGB_565 => 2,
        _ => 4,
    }
}

impl OsContext {
    /// Byte offset of window row `y` in the caller's buffer, and the row stride.
    fn row_offset(&self, y: i32) -> usize {
        let stride = self.row_length.max(self.width) as usize * bytes_per_pixel(self.format);
        let row = if self.y_up { y } else { self.height - 1 - y };
        row as usize * stride
    }

    fn buffer_len(&self) -> usize {
        let stride = self.row_length.max(self.width) as usize * bytes_per_pixel(self.format);
        stride * (self.height.max(1) as usize - 1) + self.width as usize * bytes_per_pixel(self.format)
    }

    /// Converts the context's colour plane into the caller's buffer, if
    /// anything changed since the last time.
    pub(crate) fn write_out(&mut self) {
        self.ctx.fb_sync();
        self.stale |= self.ctx.queue.take_changed();
        if self.buffer.is_null() || !self.stale {
            return;
        }
        self.stale = false;
        let len = self.buffer_len();
        // SAFETY: OSMesaMakeCurrent's contract: the caller's buffer holds at least
        // `height` rows of `row_length` (or width) pixels of the format.
        let buf = unsafe { std::slice::from_raw_parts_mut(self.buffer, len) };
        // Synced by the fb_sync above; nothing was queued since.
        let fb = &self.ctx.fb;
        let w = self.width.min(fb.width) as usize;
        for y in 0..self.height.min(fb.height) {
            let src = &fb.color[y as usize * fb.width as usize..][..w];
            let off = self.row_offset(y);
            let dst = &mut buf[off..off + w * bytes_per_pixel(self.format)];
            match self.format {
                OSMESA_RGBA => {
                    for (d, s) in dst.chunks_exact_mut(4).zip(src) {
                        d.copy_from_slice(&s.to_le_bytes());
                    }
                }
                _ => {
                    for (d, s) in dst.chunks_exact_mut(bytes_per_pixel(self.format)).zip(src) {
                        let [r, g, b, a] = s.to_le_bytes();
                        match self.format {
                            OSMESA_BGRA => d.copy_from_slice(&[b, g, r, a]),
                            OSMESA_ARGB => d.copy_from_slice(&[a, r, g, b]),
                            OSMESA_RGB => d.copy_from_slice(&[r, g, b]),
                            OSMESA_BGR => d.copy_from_slice(&[b, g, r]),
                            _ => {
                                let v = ((r as u16 >> 3) << 11) | ((g as u16 >> 2) << 5) | (b as u16 >> 3);
                                d.copy_from_slice(&v.to_ne_bytes());
                            }
                        }
                    }
                }
            }
        }
    }
}

/// Writes the current context's image into its caller's buffer (glFinish, glFlush, glReadPixels).
pub(crate) fn flush_current() {
    guard((), || {
        let p = current_ptr();
        if !p.is_null() {
            // SAFETY: see `with_current`: the current context is live and used by this thread only.
            unsafe { (*p).write_out() };
        }
    })
}

/// Whether `c` is current on another thread (then this thread must not touch it).
fn bound_elsewhere(c: *mut OsContext) -> bool {
    // SAFETY: c is a live handle; `bound` is atomic.
    c != current_ptr() && unsafe { (*c).bound.load(Ordering::Acquire) } != UNBOUND
}

fn create(format: u32, depth: i32, stencil: i32, accum: i32) -> *mut OsContext {
    if !matches!(format, OSMESA_RGBA | OSMESA_BGRA | OSMESA_ARGB | OSMESA_RGB | OSMESA_BGR | OSMESA_RGB_565) {
        return std::ptr::null_mut();
    }
    // Like Mesa: 16 or 24 bits (a request for more gets 24).
    let depth_bits = match depth {
        d if d <= 0 => 0,
        1..=16 => 16,
        _ => 24,
    };
    let stencil_bits = if stencil > 0 { 8 } else { 0 };
    let accum_bits = if accum > 0 { 16 } else { 0 };
    let mut ctx = Context::with_buffers(0, 0, depth_bits, stencil_bits, accum_bits);
    ctx.fb_sync().set_color_bits(match format {
        OSMESA_RGB | OSMESA_BGR => [8, 8, 8, 0],
        OSMESA_RGB_565 => [5, 6, 5, 0],
        _ => [8; 4],
    });
    let os = OsContext {
        ctx,
        format,
        depth_bits,
        buffer: std::ptr::null_mut(),
        ty: 0,
        width: 0,
        height: 0,
        row_length: 0,
        y_up: true,
        viewport_initialized: false,
        stale: true,
        depth_copy: Vec::new(),
        bound: AtomicU8::new(UNBOUND),
    };
    LIVE.fetch_add(1, Ordering::Relaxed);
    Box::into_raw(Box::new(os))
}

/// Runs `f`, turning a panic into `default`.
fn guard<R, F: FnOnce() -> R>(default: R, f: F) -> R {
    let entry = std::any::type_name::<F>();
    let _scope = crate::error::debug_enabled().then(|| crate::error::EntryScope::enter(entry));
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)).unwrap_or_else(|payload| {
        super::report_panic(entry, &*payload, "");
        default
    })
}

/// OSMesaCreateContext: a context with 24 depth and 8 stencil bits.
#[no_mangle]
pub extern "C" fn OSMesaCreateContext(format: u32, _sharelist: *mut OsContext) -> *mut OsContext {
    guard(std::ptr::null_mut(), || create(format, 24, 8, 0))
}

/// OSMesaCreateContextExt.
#[no_mangle]
pub extern "C" fn OSMesaCreateContextExt(
    format: u32,
    depth_bits: c_int,
    stencil_bits: c_int,
    accum_bits: c_int,
    _sharelist: *mut OsContext,
) -> *mut OsContext {
    guard(std::ptr::null_mut(), || create(format, depth_bits, stencil_bits, accum_bits))
}

/// OSMesaCreateContextAttribs: a zero-terminated list of (attribute, value) pairs.
#[no_mangle]
pub unsafe extern "C" fn OSMesaCreateContextAttribs(attribs: *const c_int, _sharelist: *mut OsContext) -> *mut OsContext {
    guard(std::ptr::null_mut(), || {
        let (mut format, mut depth, mut stencil, mut accum) = (OSMESA_RGBA, 24, 8, 0);
        let (mut major, mut profile) = (1, 0);
        if !attribs.is_null() {
            let mut i = 0usize;
            loop {
                // SAFETY: the list is zero-terminated by contract; we read pairs up to the 0.
                let key = unsafe { *attribs.add(i) };
                if key == 0 {
                    break;
                }
                // SAFETY: every key is followed by its value.
                let val = unsafe { *attribs.add(i + 1) };
                match key {
                    0x22 => format = val as u32,
                    OSMESA_DEPTH_BITS => depth = val,
                    OSMESA_STENCIL_BITS => stencil = val,
                    OSMESA_ACCUM_BITS => accum = val,
                    OSMESA_PROFILE => profile = val,
                    OSMESA_CONTEXT_MAJOR_VERSION => major = val,
                    OSMESA_CONTEXT_MINOR_VERSION => {}
                    _ => return std::ptr::null_mut(),
                }
                i += 2;
                if i > 1 << 16 {
                    return std::ptr::null_mut();
                }
            }
        }
        // Only a compatibility profile of GL 1.x exists.
        if profile == OSMESA_CORE_PROFILE || major > 1 {
            return std::ptr::null_mut();
        }
        create(format, depth, stencil, accum)
    })
}

/// OSMesaDestroyContext. A context current on this thread is released first
/// (its buffer is not written: like Mesa, the image reaches the buffer at
/// glFlush/glFinish, and callers often free the buffer before destroying);
/// one still current on another thread stays alive until that thread
/// releases it (OSMesaMakeCurrent of another context or of NULL, or the
/// thread's end), which then frees it: destroying it here would free memory
/// in use there.
#[no_mangle]
pub unsafe extern "C" fn OSMesaDestroyContext(ctx: *mut OsContext) {
    guard((), || {
        if ctx.is_null() {
            return;
        }
        if current_ptr() == ctx {
            // SAFETY: ctx is the live current context of this thread.
            unsafe { (*ctx).bound.store(UNBOUND, Ordering::Release) };
            set_current_ptr(std::ptr::null_mut());
        }
        // SAFETY: ctx came from Box::into_raw in `create` and is not current here.
        let state = unsafe { &(*ctx).bound };
        match state.compare_exchange(BOUND, DOOMED, Ordering::AcqRel, Ordering::Acquire) {
            // Current elsewhere: freed when released there.
            Ok(_) => {}
            // SAFETY: bound on no thread (and not destroyed before: a second
            // destroy of a handle is the caller's error); dead after this call.
            Err(UNBOUND) => drop(unsafe { Box::from_raw(ctx) }),
            // Already doomed: destroyed twice.
            Err(_) => {}
        }
    })
}

/// OSMesaMakeCurrent: binds `ctx` to this thread and renders into `buffer`
/// (`width` x `height` pixels of the context's format, `type`
/// GL_UNSIGNED_BYTE, or GL_UNSIGNED_SHORT_5_6_5 for OSMESA_RGB_565).
/// `OSMesaMakeCurrent(NULL, NULL, 0, 0, 0)` releases the current context.
#[no_mangle]
pub unsafe extern "C" fn OSMesaMakeCurrent(ctx: *mut OsContext, buffer: *mut c_void, ty: u32, width: c_int, height: c_int) -> u8 {
    guard(GL_FALSE as u8, || {
        let old = current_ptr();
        if ctx.is_null() {
            if buffer.is_null() {
                release(old);
                return GL_TRUE as u8;
            }
            return GL_FALSE as u8;
        }
        if buffer.is_null() || width < 1 || height < 1 || width > MAX_SIZE || height > MAX_SIZE {
            return GL_FALSE as u8;
        }
        // SAFETY: ctx is a live handle from OSMesaCreateContext*.
        let os = unsafe { &mut *ctx };
        let type_ok = if os.format == OSMESA_RGB_565 { ty == GL_UNSIGNED_SHORT_5_6_5 } else { ty == GL_UNSIGNED_BYTE };
        if !type_ok {
            return GL_FALSE as u8;
        }
        let claimed = old != ctx;
        if claimed && os.bound.compare_exchange(UNBOUND, BOUND, Ordering::AcqRel, Ordering::Acquire).is_err() {
            // Current on another thread (or destroyed there).
            return GL_FALSE as u8;
        }
        // The planes of the new size first: when they cannot be allocated,
        // nothing changes (the context this thread had stays current).
        if !os.ctx.try_resize(width, height) {
            if claimed {
                os.bound.store(UNBOUND, Ordering::Release);
            }
            eprintln!("swgl: OSMesaMakeCurrent: no memory for a {width}x{height} framebuffer");
            return GL_FALSE as u8;
        }
        if claimed {
            if !old.is_null() {
                // Like Mesa: switching contexts flushes the previous one's
                // rendering into its buffer (re-binding the same one does not).
                // SAFETY: `old` is this thread's live current context.
                unsafe { (*old).write_out() };
            }
            release(old);
        }
        if os.buffer != buffer as *mut u8 {
            os.stale = true;
        }
        os.buffer = buffer as *mut u8;
        os.ty = ty;
        os.width = width;
        os.height = height;
        if !os.viewport_initialized {
            os.ctx.reset_viewport_to_window();
            os.viewport_initialized = true;
        }
        os.ctx.dirty();
        set_current_ptr(ctx);
        GL_TRUE as u8
    })
}

/// Unbinds this thread's current context. Its buffer is not written: the
/// caller may have freed it already (the image reached it at glFinish).
/// A context another thread destroyed while it was current here is freed.
pub(crate) fn release(old: *mut OsContext) {
    set_current_ptr(std::ptr::null_mut());
    if !old.is_null() {
        // SAFETY: `old` is this thread's live current context.
        if unsafe { (*old).bound.swap(UNBOUND, Ordering::AcqRel) } == DOOMED {
            // SAFETY: destroyed by its owner while current here; no thread
            // has it bound any more and no call uses it after this one.
            drop(unsafe { Box::from_raw(old) });
        }
    }
}

/// OSMesaGetCurrentContext.
#[no_mangle]
pub extern "C" fn OSMesaGetCurrentContext() -> *mut OsContext {
    current_ptr()
}

/// OSMesaPixelStore: OSMESA_ROW_LENGTH (pixels, >= 0) and OSMESA_Y_UP.
#[no_mangle]
pub extern "C" fn OSMesaPixelStore(pname: c_int, value: c_int) {
    guard((), || {
        let p = current_ptr();
        if p.is_null() {
            return;
        }
        // SAFETY: the live current context of this thread.
        let os = unsafe { &mut *p };
        match pname {
            OSMESA_ROW_LENGTH => {
                if value < 0 {
                    os.ctx.record_error(crate::GlError::InvalidValue);
                } else {
                    os.row_length = value;
                }
            }
            OSMESA_Y_UP => os.y_up = value != 0,
            _ => os.ctx.record_error(crate::GlError::InvalidEnum),
        }
    })
}

/// OSMesaGetIntegerv.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetIntegerv(pname: c_int, value: *mut c_int) {
    guard((), || {
        if value.is_null() {
            return;
        }
        let v = match pname {
            OSMESA_MAX_WIDTH | OSMESA_MAX_HEIGHT => MAX_SIZE,
            _ => {
                let p = current_ptr();
                if p.is_null() {
                    return;
                }
                // SAFETY: the live current context of this thread.
                let os = unsafe { &mut *p };
                match pname {
                    OSMESA_WIDTH => os.width,
                    OSMESA_HEIGHT => os.height,
                    OSMESA_FORMAT => os.format as c_int,
                    OSMESA_TYPE => os.ty as c_int,
                    OSMESA_ROW_LENGTH => os.row_length,
                    OSMESA_Y_UP => os.y_up as c_int,
                    _ => {
                        os.ctx.record_error(crate::GlError::InvalidEnum);
                        return;
                    }
                }
            }
        };
        // SAFETY: value is non-null and points to a GLint by contract.
        unsafe { *value = v };
    })
}

/// OSMesaGetDepthBuffer: a copy of the depth buffer in Mesa's layout (2 bytes
/// per value for 16 bits; 4 for 24 bits, with the stencil value in the top
/// byte). GL_FALSE when the context has no depth buffer.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetDepthBuffer(
    c: *mut OsContext,
    width: *mut c_int,
    height: *mut c_int,
    bytes_per_value: *mut c_int,
    buffer: *mut *mut c_void,
) -> u8 {
    guard(GL_FALSE as u8, || {
        let out = |w: c_int, h: c_int, b: c_int, p: *mut c_void| {
            // SAFETY: each out-pointer is checked for NULL before the write.
            unsafe {
                if !width.is_null() {
                    *width = w;
                }
                if !height.is_null() {
                    *height = h;
                }
                if !bytes_per_value.is_null() {
                    *bytes_per_value = b;
                }
                if !buffer.is_null() {
                    *buffer = p;
                }
            }
        };
        if c.is_null() || bound_elsewhere(c) {
            out(0, 0, 0, std::ptr::null_mut());
            return GL_FALSE as u8;
        }
        // SAFETY: c is a live handle, not in use on another thread.
        let os = unsafe { &mut *c };
        let fb = &*os.ctx.fb_sync();
        if !fb.has_depth() {
            out(0, 0, 0, std::ptr::null_mut());
            return GL_FALSE as u8;
        }
        // Mesa's layouts: 16-bit values, or 24-bit depth with the stencil value
        // in the top byte. The copy stays valid until the next call.
        os.depth_copy.clear();
        let bytes = if os.depth_bits == 16 { 2 } else { 4 };
        let need = fb.depth.len() * bytes;
        if os.depth_copy.try_reserve_exact(need).is_err() {
            eprintln!("swgl: OSMesaGetDepthBuffer: no memory for a {need} byte copy of the depth buffer");
            out(0, 0, 0, std::ptr::null_mut());
            return GL_FALSE as u8;
        }
        if bytes == 2 {
            os.depth_copy.extend(fb.depth.iter().flat_map(|&d| (d as u16).to_ne_bytes()));
        } else {
            let stencil = |i: usize| fb.stencil.get(i).copied().unwrap_or(0) as u32;
            os.depth_copy.extend(fb.depth.iter().enumerate().flat_map(|(i, &d)| (d | stencil(i) << 24).to_ne_bytes()));
        }
        out(fb.width, fb.height, bytes as c_int, os.depth_copy.as_mut_ptr() as *mut c_void);
        GL_TRUE as u8
    })
}

/// OSMesaGetColorBuffer: the caller's buffer, updated first.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetColorBuffer(
    c: *mut OsContext,
    width: *mut c_int,
    height: *mut c_int,
    format: *mut c_int,
    buffer: *mut *mut c_void,
) -> u8 {
    guard(GL_FALSE as u8, || {
        if c.is_null() || bound_elsewhere(c) {
            return GL_FALSE as u8;
        }
        // SAFETY: c is a live handle, not in use on another thread.
        let os = unsafe { &mut *c };
        os.write_out();
        // SAFETY: out-pointers checked for NULL.
        unsafe {
            if !width.is_null() {
                *width = os.width;
            }
            if !height.is_null() {
                *height = os.height;
            }
            if !format.is_null() {
                *format = os.format as c_int;
            }
            if !buffer.is_null() {
                *buffer = os.buffer as *mut c_void;
            }
        }
        (!os.buffer.is_null()) as u8
    })
}

/// OSMesaGetProcAddress: any exported gl*, glu* or OSMesa* function by name.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetProcAddress(name: *const c_char) -> *const c_void {
    guard(std::ptr::null(), || {
        if name.is_null() {
            return std::ptr::null();
        }
        // SAFETY: name is a NUL-terminated C string by contract.
        let name = unsafe { std::ffi::CStr::from_ptr(name) };
        let Ok(name) = name.to_str() else { return std::ptr::null() };
        super::procs::lookup(name)
    })
}

/// OSMesaColorClamp: colours are always clamped by this implementation.
#[no_mangle]
pub extern "C" fn OSMesaColorClamp(_enable: u8) {}

/// OSMesaPostprocess: no post-processing filters exist; does nothing.
#[no_mangle]
pub extern "C" fn OSMesaPostprocess(_osmesa: *mut OsContext, _filter: *const c_char, _enable_value: u32) {}

