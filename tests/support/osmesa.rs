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
