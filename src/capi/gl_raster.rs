//! Entry points of the rasterization modes: glPointParameter (GL 1.4 and
//! the ARB/EXT point-parameter extensions), glLineStipple,
//! glPolygonStipple, glGetPolygonStipple.

use super::{gl, with_current};
use crate::enums::*;
use crate::error::GlError;

type GLenum = u32;
type GLint = i32;
type GLfloat = f32;

/// Values of a glPointParameter name read from a vector argument.
fn point_param_count(pname: GLenum) -> usize {
    if pname == GL_POINT_DISTANCE_ATTENUATION {
        3
    } else {
        1
    }
}

/// Reads the vector argument of glPointParameter{f,i}v.
///
/// # Safety
/// A non-null `p` points to the parameter's values.
unsafe fn point_param_v<T: Copy>(pname: GLenum, p: *const T, conv: impl Fn(T) -> f32) {
    if p.is_null() {
        gl(|c| c.gl_error(GlError::InvalidValue, "NULL parameter pointer"));
        return;
    }
    let n = point_param_count(pname);
    let mut v = [0.0f32; 3];
    for (k, slot) in v.iter_mut().enumerate().take(n) {
        // SAFETY: the caller's contract: `p` points to the parameter's `n` values.
        *slot = conv(unsafe { p.add(k).read_unaligned() });
    }
    gl(|c| c.point_parameter(pname, &v[..n], true));
}

/// glPointParameterf.
#[no_mangle]
pub extern "C" fn glPointParameterf(pname: GLenum, param: GLfloat) {
    gl(|c| c.point_parameter(pname, &[param], false));
}
/// glPointParameteri.
#[no_mangle]
pub extern "C" fn glPointParameteri(pname: GLenum, param: GLint) {
    gl(|c| c.point_parameter(pname, &[param as f32], false));
}
/// glPointParameterfv.
#[no_mangle]
pub unsafe extern "C" fn glPointParameterfv(pname: GLenum, params: *const GLfloat) {
    // SAFETY: the caller's contract for `params`.
    unsafe { point_param_v(pname, params, |x| x) }
}
/// glPointParameteriv.
#[no_mangle]
pub unsafe extern "C" fn glPointParameteriv(pname: GLenum, params: *const GLint) {
    // SAFETY: the caller's contract for `params`.
    unsafe { point_param_v(pname, params, |x| x as f32) }
}
/// glPointParameterfARB (GL_ARB_point_parameters).
#[no_mangle]
pub extern "C" fn glPointParameterfARB(pname: GLenum, param: GLfloat) {
    glPointParameterf(pname, param)
}
/// glPointParameterfvARB (GL_ARB_point_parameters).
#[no_mangle]
pub unsafe extern "C" fn glPointParameterfvARB(pname: GLenum, params: *const GLfloat) {
    // SAFETY: forwarded with the caller's contract.
    unsafe { glPointParameterfv(pname, params) }
}
/// glPointParameterfEXT (GL_EXT_point_parameters).
#[no_mangle]
pub extern "C" fn glPointParameterfEXT(pname: GLenum, param: GLfloat) {
    glPointParameterf(pname, param)
}
/// glPointParameterfvEXT (GL_EXT_point_parameters).
#[no_mangle]
pub unsafe extern "C" fn glPointParameterfvEXT(pname: GLenum, params: *const GLfloat) {
    // SAFETY: forwarded with the caller's contract.
    unsafe { glPointParameterfv(pname, params) }
}

/// glLineStipple.
#[no_mangle]
pub extern "C" fn glLineStipple(factor: GLint, pattern: u16) {
    gl(|c| c.line_stipple(factor, pattern));
}

/// glPolygonStipple: the pattern read as a 32x32 GL_BITMAP under the unpack modes.
#[no_mangle]
pub unsafe extern "C" fn glPolygonStipple(mask: *const u8) {
    gl(|c| {
        if mask.is_null() {
            if c.outside() {
                c.gl_error(GlError::InvalidValue, "NULL stipple pointer");
            }
            return;
        }
        let n = c.polygon_stipple_len();
        // SAFETY: the caller provides the bitmap as the unpack modes lay it out (`n` bytes).
        let src = unsafe { std::slice::from_raw_parts(mask, n) };
        c.polygon_stipple(src);
    });
}

/// glGetPolygonStipple: the pattern written as a 32x32 GL_BITMAP under the pack modes.
#[no_mangle]
pub unsafe extern "C" fn glGetPolygonStipple(mask: *mut u8) {
    let _ = with_current(|c| {
        if mask.is_null() {
            c.gl_error(GlError::InvalidValue, "NULL out-parameter");
            return;
        }
        let n = c.polygon_stipple_pack_len();
        // SAFETY: the caller provides room for the bitmap as the pack modes lay it out (`n` bytes).
        let dst = unsafe { std::slice::from_raw_parts_mut(mask, n) };
        c.get_polygon_stipple(dst);
    });
}
