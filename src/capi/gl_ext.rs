//! The suffixed entry points of the extensions GL_EXTENSIONS names (see
//! docs/extensions.md): thin forwards to the core entry points, except where an
//! extension has behaviour of its own (the `count` of GL_EXT_vertex_array, the
//! lock of GL_EXT_compiled_vertex_array). build.rs lists them for
//! OSMesaGetProcAddress like every other `extern "C" fn` here.
//!
//! Already defined elsewhere: glDrawArraysEXT, glArrayElementEXT and
//! glDrawRangeElementsEXT (gl_arrays.rs).

use super::{gl, gl_arrays};
use crate::enums::GL_UNSIGNED_BYTE;
use crate::vertex::arrays::ArrayKind;
use libc::c_void;

type GLenum = u32;
type GLint = i32;
type GLsizei = i32;

// ----- GL_ARB_transpose_matrix -------------------------------------------

/// `glLoadTransposeMatrixfARB`.
#[no_mangle]
pub unsafe extern "C" fn glLoadTransposeMatrixfARB(m: *const f32) {
    // SAFETY: forwarded with the caller's contract (NULL or 16 values).
    unsafe { super::gl::glLoadTransposeMatrixf(m) }
}

/// `glLoadTransposeMatrixdARB`.
#[no_mangle]
pub unsafe extern "C" fn glLoadTransposeMatrixdARB(m: *const f64) {
    // SAFETY: forwarded with the caller's contract (NULL or 16 values).
    unsafe { super::gl::glLoadTransposeMatrixd(m) }
}

/// `glMultTransposeMatrixfARB`.
#[no_mangle]
pub unsafe extern "C" fn glMultTransposeMatrixfARB(m: *const f32) {
    // SAFETY: forwarded with the caller's contract (NULL or 16 values).
    unsafe { super::gl::glMultTransposeMatrixf(m) }
}

/// `glMultTransposeMatrixdARB`.
#[no_mangle]
pub unsafe extern "C" fn glMultTransposeMatrixdARB(m: *const f64) {
    // SAFETY: forwarded with the caller's contract (NULL or 16 values).
    unsafe { super::gl::glMultTransposeMatrixd(m) }
}

// ----- GL_EXT_vertex_array -----------------------------------------------
// The pointer calls take `count`, the number of static elements: kept as the
// GL_*_ARRAY_COUNT_EXT state, otherwise the core call. Drawing reads what the
// draw asks for, as with the core arrays.

/// `glVertexPointerEXT`.
#[no_mangle]
pub extern "C" fn glVertexPointerEXT(size: GLint, ty: GLenum, stride: GLsizei, count: GLsizei, ptr: *const c_void) {
    gl(|c| c.array_pointer_ext(ArrayKind::Vertex, size, ty, stride, count, ptr as usize));
}

/// `glNormalPointerEXT`.
#[no_mangle]
pub extern "C" fn glNormalPointerEXT(ty: GLenum, stride: GLsizei, count: GLsizei, ptr: *const c_void) {
    gl(|c| c.array_pointer_ext(ArrayKind::Normal, 3, ty, stride, count, ptr as usize));
}

/// `glColorPointerEXT`.
#[no_mangle]
pub extern "C" fn glColorPointerEXT(size: GLint, ty: GLenum, stride: GLsizei, count: GLsizei, ptr: *const c_void) {
    gl(|c| c.array_pointer_ext(ArrayKind::Color, size, ty, stride, count, ptr as usize));
}

/// `glIndexPointerEXT`.
#[no_mangle]
pub extern "C" fn glIndexPointerEXT(ty: GLenum, stride: GLsizei, count: GLsizei, ptr: *const c_void) {
    gl(|c| c.array_pointer_ext(ArrayKind::Index, 1, ty, stride, count, ptr as usize));
}

/// `glTexCoordPointerEXT`.
#[no_mangle]
pub extern "C" fn glTexCoordPointerEXT(size: GLint, ty: GLenum, stride: GLsizei, count: GLsizei, ptr: *const c_void) {
    gl(|c| c.array_pointer_ext(ArrayKind::TexCoord, size, ty, stride, count, ptr as usize));
}

/// `glEdgeFlagPointerEXT`: one GLboolean per element.
#[no_mangle]
pub extern "C" fn glEdgeFlagPointerEXT(stride: GLsizei, count: GLsizei, ptr: *const u8) {
    gl(|c| c.array_pointer_ext(ArrayKind::EdgeFlag, 1, GL_UNSIGNED_BYTE, stride, count, ptr as usize));
}

/// `glGetPointervEXT`.
#[no_mangle]
pub unsafe extern "C" fn glGetPointervEXT(pname: GLenum, params: *mut *mut c_void) {
    // SAFETY: forwarded with the caller's contract (NULL or room for one pointer).
    unsafe { gl_arrays::glGetPointerv(pname, params) }
}

// ----- GL_EXT_multi_draw_arrays ------------------------------------------

/// `glMultiDrawArraysEXT`.
#[no_mangle]
pub unsafe extern "C" fn glMultiDrawArraysEXT(mode: GLenum, first: *const GLint, count: *const GLsizei, primcount: GLsizei) {
    // SAFETY: forwarded with the caller's contract (`primcount` firsts and counts).
    unsafe { gl_arrays::glMultiDrawArrays(mode, first, count, primcount) }
}

/// `glMultiDrawElementsEXT`.
#[no_mangle]
pub unsafe extern "C" fn glMultiDrawElementsEXT(
    mode: GLenum,
    count: *const GLsizei,
    ty: GLenum,
    indices: *const *const c_void,
    primcount: GLsizei,
) {
    // SAFETY: forwarded with the caller's contract (`primcount` counts and index lists).
    unsafe { gl_arrays::glMultiDrawElements(mode, count, ty, indices, primcount) }
}

// ----- GL_EXT_compiled_vertex_array --------------------------------------

/// `glLockArraysEXT`: a hint; see `Context::lock_arrays`.
#[no_mangle]
pub extern "C" fn glLockArraysEXT(first: GLint, count: GLsizei) {
    gl(|c| c.lock_arrays(first, count));
}

/// `glUnlockArraysEXT`.
#[no_mangle]
pub extern "C" fn glUnlockArraysEXT() {
    gl(|c| c.unlock_arrays());
}

// ----- GL_EXT_polygon_offset ---------------------------------------------

/// `glPolygonOffsetEXT`: `bias` is in window depth units.
#[no_mangle]
pub extern "C" fn glPolygonOffsetEXT(factor: f32, bias: f32) {
    super::gl(|c| c.polygon_offset_ext(factor, bias));
}
