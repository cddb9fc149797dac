//! Lighting and fog entry points (OpenGL 1.5 §2.14, §3.10): glLight,
//! glLightModel, glMaterial, glColorMaterial, glFog and their queries.
//!
//! The vector forms read as many values as the parameter has (none for an
//! unknown parameter, which the context rejects with GL_INVALID_ENUM); a
//! NULL pointer records GL_INVALID_VALUE. Integer colours map to [-1, 1]
//! (table 2.9), other integers convert directly; the integer queries
//! convert back the same way (§6.1.2).

use super::{gl, with_current};
use crate::error::GlError;
use crate::lighting::fog::fog_param_count;
use crate::lighting::{is_color_param, light_model_param_count, light_param_count, material_param_count};
use crate::types::*;
use crate::Context;

type GLenum = u32;
type GLint = i32;
type GLfloat = f32;

/// An integer parameter as a float: colours mapped to [-1, 1], the rest as is.
fn int_param(pname: GLenum, v: GLint) -> f32 {
    super::int_param_value(is_color_param(pname), v)
}

/// A float state value as an integer query returns it.
fn to_int(pname: GLenum, v: f32) -> GLint {
    super::int_query_value(is_color_param(pname), v)
}

/// Reads the `count(pname)` values of a vector parameter (converted by
/// `conv`) and calls `f` with them; records GL_INVALID_VALUE for NULL.
///
/// # Safety
/// A non-null `p` must point to as many values as the parameter has.
unsafe fn with_values<T: Copy>(pname: GLenum, p: *const T, count: fn(u32) -> Option<usize>, conv: impl Fn(T) -> f32, f: impl FnOnce(&mut Context, &[f32])) {
    let n = count(pname).unwrap_or(0);
    if p.is_null() {
        gl(|c| c.gl_error(GlError::InvalidValue, "NULL parameter pointer"));
        return;
    }
    let mut v = [0.0f32; 4];
    for (k, slot) in v.iter_mut().enumerate().take(n) {
        // SAFETY: the caller's contract: `p` points to the parameter's `n` values.
        *slot = conv(unsafe { p.add(k).read_unaligned() });
    }
    // An unknown parameter still reaches the context (one value), which rejects it.
    gl(|c| f(c, &v[..n.max(1)]));
}

/// Writes `vals` (or, on an error with a known size, zeros) to an out-parameter.
///
/// # Safety
/// A non-null `out` must have room for the parameter's values.
unsafe fn write_out<T: Copy + Default>(out: *mut T, n: Option<usize>, vals: Option<Vec<f32>>, conv: impl Fn(f32) -> T) {
    if out.is_null() {
        gl(|c| c.gl_error(GlError::InvalidValue, "NULL out-parameter"));
        return;
    }
    match vals {
        Some(v) => {
            for (k, x) in v.iter().enumerate() {
                // SAFETY: room for the parameter's values, by contract.
                unsafe { out.add(k).write_unaligned(conv(*x)) };
            }
        }
        None => {
            for k in 0..n.unwrap_or(0) {
                // SAFETY: as above.
                unsafe { out.add(k).write_unaligned(T::default()) };
            }
        }
    }
}

// ----- glLight -----------------------------------------------------------

/// glLightf.
#[no_mangle]
pub extern "C" fn glLightf(light: GLenum, pname: GLenum, param: GLfloat) {
    gl(|c| c.light_fv(light, pname, &[param]));
}
/// glLighti.
#[no_mangle]
pub extern "C" fn glLighti(light: GLenum, pname: GLenum, param: GLint) {
    gl(|c| c.light_fv(light, pname, &[param as f32]));
}
/// glLightfv.
#[no_mangle]
pub unsafe extern "C" fn glLightfv(light: GLenum, pname: GLenum, params: *const GLfloat) {
    // SAFETY: the caller's contract for `params`.
    unsafe { with_values(pname, params, light_param_count, |x| x, |c, v| c.light_fv(light, pname, v)) }
}
/// glLightiv.
#[no_mangle]
pub unsafe extern "C" fn glLightiv(light: GLenum, pname: GLenum, params: *const GLint) {
    // SAFETY: the caller's contract for `params`.
    unsafe { with_values(pname, params, light_param_count, |x| int_param(pname, x), |c, v| c.light_fv(light, pname, v)) }
}
/// glGetLightfv.
#[no_mangle]
pub unsafe extern "C" fn glGetLightfv(light: GLenum, pname: GLenum, params: *mut GLfloat) {
    let vals = with_current(|c| c.get_light(light, pname)).flatten();
    // SAFETY: room for the parameter's values, by contract.
    unsafe { write_out(params, light_param_count(pname), vals, |x| x) }
}
/// glGetLightiv.
#[no_mangle]
pub unsafe extern "C" fn glGetLightiv(light: GLenum, pname: GLenum, params: *mut GLint) {
    let vals = with_current(|c| c.get_light(light, pname)).flatten();
    // SAFETY: room for the parameter's values, by contract.
    unsafe { write_out(params, light_param_count(pname), vals, |x| to_int(pname, x)) }
}

// ----- glLightModel ------------------------------------------------------

/// glLightModelf.
#[no_mangle]
pub extern "C" fn glLightModelf(pname: GLenum, param: GLfloat) {
    gl(|c| c.light_model_fv(pname, &[param]));
}
/// glLightModeli.
#[no_mangle]
pub extern "C" fn glLightModeli(pname: GLenum, param: GLint) {
    gl(|c| c.light_model_fv(pname, &[param as f32]));
}
/// glLightModelfv.
#[no_mangle]
pub unsafe extern "C" fn glLightModelfv(pname: GLenum, params: *const GLfloat) {
    // SAFETY: the caller's contract for `params`.
    unsafe { with_values(pname, params, light_model_param_count, |x| x, |c, v| c.light_model_fv(pname, v)) }
}
/// glLightModeliv.
#[no_mangle]
pub unsafe extern "C" fn glLightModeliv(pname: GLenum, params: *const GLint) {
    // SAFETY: the caller's contract for `params`.
    unsafe { with_values(pname, params, light_model_param_count, |x| int_param(pname, x), |c, v| c.light_model_fv(pname, v)) }
}

// ----- glMaterial --------------------------------------------------------

/// glMaterialf.
#[no_mangle]
pub extern "C" fn glMaterialf(face: GLenum, pname: GLenum, param: GLfloat) {
    gl(|c| c.material_fv(face, pname, &[param]));
}
/// glMateriali.
#[no_mangle]
pub extern "C" fn glMateriali(face: GLenum, pname: GLenum, param: GLint) {
    gl(|c| c.material_fv(face, pname, &[param as f32]));
}
/// glMaterialfv.
#[no_mangle]
pub unsafe extern "C" fn glMaterialfv(face: GLenum, pname: GLenum, params: *const GLfloat) {
    // SAFETY: the caller's contract for `params`.
    unsafe { with_values(pname, params, material_param_count, |x| x, |c, v| c.material_fv(face, pname, v)) }
}
/// glMaterialiv.
#[no_mangle]
pub unsafe extern "C" fn glMaterialiv(face: GLenum, pname: GLenum, params: *const GLint) {
    // SAFETY: the caller's contract for `params`.
    unsafe { with_values(pname, params, material_param_count, |x| int_param(pname, x), |c, v| c.material_fv(face, pname, v)) }
}
/// glGetMaterialfv.
#[no_mangle]
pub unsafe extern "C" fn glGetMaterialfv(face: GLenum, pname: GLenum, params: *mut GLfloat) {
    let vals = with_current(|c| c.get_material(face, pname)).flatten();
    // SAFETY: room for the parameter's values, by contract.
    unsafe { write_out(params, material_param_count(pname), vals, |x| x) }
}
/// glGetMaterialiv.
#[no_mangle]
pub unsafe extern "C" fn glGetMaterialiv(face: GLenum, pname: GLenum, params: *mut GLint) {
    let vals = with_current(|c| c.get_material(face, pname)).flatten();
    // SAFETY: room for the parameter's values, by contract.
    unsafe { write_out(params, material_param_count(pname), vals, |x| to_int(pname, x)) }
}

/// glColorMaterial.
#[no_mangle]
pub extern "C" fn glColorMaterial(face: GLenum, mode: GLenum) {
    gl(|c| {
        let f = c.enum_arg::<Face>(face);
        let m = c.enum_arg::<ColorMaterialMode>(mode);
        if let (Some(f), Some(m)) = (f, m) {
            c.color_material(f, m);
        }
    });
}

// ----- glFog ---------------------------------------------------------------

/// glFogf.
#[no_mangle]
pub extern "C" fn glFogf(pname: GLenum, param: GLfloat) {
    gl(|c| c.fog_fv(pname, &[param]));
}
/// glFogi.
#[no_mangle]
pub extern "C" fn glFogi(pname: GLenum, param: GLint) {
    gl(|c| c.fog_fv(pname, &[param as f32]));
}
/// glFogfv.
#[no_mangle]
pub unsafe extern "C" fn glFogfv(pname: GLenum, params: *const GLfloat) {
    // SAFETY: the caller's contract for `params`.
    unsafe { with_values(pname, params, fog_param_count, |x| x, |c, v| c.fog_fv(pname, v)) }
}
/// glFogiv.
#[no_mangle]
pub unsafe extern "C" fn glFogiv(pname: GLenum, params: *const GLint) {
    // SAFETY: the caller's contract for `params`.
    unsafe { with_values(pname, params, fog_param_count, |x| int_param(pname, x), |c, v| c.fog_fv(pname, v)) }
}
