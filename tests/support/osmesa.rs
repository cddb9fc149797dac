//! Safe wrappers over the unsafe OSMesa entry points, for tests that pass
//! handles straight from `OSMesaCreateContext*` and buffers that outlive the binding.
#![allow(non_snake_case, dead_code)]

use std::ffi::c_void;
use swgl::capi::osmesa::OsContext;

/// `OSMesaMakeCurrent` on a live handle (or NULL) and a buffer of at least `w * h` pixels.
pub fn OSMesaMakeCurrent(ctx: *mut OsContext, buf: *mut c_void, ty: u32, w: i32, h: i32) -> u8 {
    // SAFETY: tests pass handles from OSMesaCreateContext* (or NULL) and buffers
    // that hold w x h pixels of the context's format and outlive the binding.
    unsafe { swgl::capi::osmesa::OSMesaMakeCurrent(ctx, buf, ty, w, h) }
}

/// `OSMesaDestroyContext` on a live handle (or NULL).
pub fn OSMesaDestroyContext(ctx: *mut OsContext) {
    // SAFETY: tests destroy each handle they created once.
    unsafe { swgl::capi::osmesa::OSMesaDestroyContext(ctx) }
}

/// An RGBA context (depth 24, stencil 8) made current over its own `w` x `h`
/// buffer for the life of the value; released and destroyed on drop.
pub struct Current {
    ctx: *mut OsContext,
    _buf: Vec<u8>,
}

impl Current {
    /// Creates the context and makes it current (panics if that fails).
    pub fn new(w: i32, h: i32) -> Current {
        let ctx = swgl::capi::osmesa::OSMesaCreateContextExt(swgl::capi::osmesa::OSMESA_RGBA, 24, 8, 0, std::ptr::null_mut());
        assert!(!ctx.is_null());
        let mut buf = vec![0u8; (w * h * 4) as usize];
        assert_eq!(OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), swgl::enums::GL_UNSIGNED_BYTE, w, h), 1);
        assert_eq!(swgl::capi::gl::glGetError(), 0);
        Current { ctx, _buf: buf }
    }
}

impl Drop for Current {
    fn drop(&mut self) {
        OSMesaMakeCurrent(std::ptr::null_mut(), std::ptr::null_mut(), 0, 0, 0);
        OSMesaDestroyContext(self.ctx);
    }
}
