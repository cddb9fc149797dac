//! The occlusion query entry points (OpenGL 1.5 and their GL_ARB_occlusion_query
//! forms). Out-parameters are written on every path: 0 when the query fails.

use super::{gl, with_current};
use crate::error::GlError;

type GLenum = u32;
type GLint = i32;
type GLuint = u32;
type GLsizei = i32;
type GLboolean = u8;

/// glGenQueries.
#[no_mangle]
pub unsafe extern "C" fn glGenQueries(n: GLsizei, ids: *mut GLuint) {
    if n > 0 && ids.is_null() {
        gl(|c| c.gl_error(GlError::InvalidValue, "glGenQueries: NULL names"));
        return;
    }
    let names = with_current(|c| c.gen_queries(n).unwrap_or_default()).unwrap_or_default();
    for k in 0..n.max(0) as usize {
        // SAFETY: the caller's contract: room for n names.
        unsafe { ids.add(k).write_unaligned(names.get(k).copied().unwrap_or(0)) };
    }
}

/// glDeleteQueries.
#[no_mangle]
pub unsafe extern "C" fn glDeleteQueries(n: GLsizei, ids: *const GLuint) {
    if n < 0 {
        gl(|c| c.gl_error(GlError::InvalidValue, "glDeleteQueries: n < 0"));
        return;
    }
    if n > 0 && ids.is_null() {
        gl(|c| c.gl_error(GlError::InvalidValue, "glDeleteQueries: NULL names"));
        return;
    }
    // SAFETY: the caller's contract: n names.
    let names: Vec<u32> = (0..n as usize).map(|k| unsafe { ids.add(k).read_unaligned() }).collect();
    gl(|c| c.delete_queries(&names));
}

/// glIsQuery.
#[no_mangle]
pub extern "C" fn glIsQuery(id: GLuint) -> GLboolean {
    with_current(|c| c.is_query(id) as GLboolean).unwrap_or(0)
}

/// glBeginQuery.
#[no_mangle]
pub extern "C" fn glBeginQuery(target: GLenum, id: GLuint) {
    gl(|c| c.begin_query(target, id));
}

/// glEndQuery.
#[no_mangle]
pub extern "C" fn glEndQuery(target: GLenum) {
    gl(|c| c.end_query(target));
}

/// glGetQueryiv.
#[no_mangle]
pub unsafe extern "C" fn glGetQueryiv(target: GLenum, pname: GLenum, params: *mut GLint) {
    let v = with_current(|c| c.get_query(target, pname)).flatten().unwrap_or(0);
    if !params.is_null() {
        // SAFETY: the caller's contract: room for one value.
        unsafe { params.write_unaligned(v) };
    }
}

/// glGetQueryObjectiv (a count above GLint's range reads as its largest value).
#[no_mangle]
pub unsafe extern "C" fn glGetQueryObjectiv(id: GLuint, pname: GLenum, params: *mut GLint) {
    let v = with_current(|c| c.get_query_object(id, pname)).flatten().unwrap_or(0);
    if !params.is_null() {
        // SAFETY: the caller's contract: room for one value.
        unsafe { params.write_unaligned(v.min(i32::MAX as u64) as i32) };
    }
}

/// glGetQueryObjectuiv (a count above GLuint's range reads as its largest value).
#[no_mangle]
pub unsafe extern "C" fn glGetQueryObjectuiv(id: GLuint, pname: GLenum, params: *mut GLuint) {
    let v = with_current(|c| c.get_query_object(id, pname)).flatten().unwrap_or(0);
    if !params.is_null() {
        // SAFETY: the caller's contract: room for one value.
        unsafe { params.write_unaligned(v.min(u32::MAX as u64) as u32) };
    }
}

/// glGenQueriesARB.
#[no_mangle]
pub unsafe extern "C" fn glGenQueriesARB(n: GLsizei, ids: *mut GLuint) {
    // SAFETY: forwarded contract.
    unsafe { glGenQueries(n, ids) }
}

/// glDeleteQueriesARB.
#[no_mangle]
pub unsafe extern "C" fn glDeleteQueriesARB(n: GLsizei, ids: *const GLuint) {
    // SAFETY: forwarded contract.
    unsafe { glDeleteQueries(n, ids) }
}

/// glIsQueryARB.
#[no_mangle]
pub extern "C" fn glIsQueryARB(id: GLuint) -> GLboolean {
    glIsQuery(id)
}

/// glBeginQueryARB.
#[no_mangle]
pub extern "C" fn glBeginQueryARB(target: GLenum, id: GLuint) {
    glBeginQuery(target, id);
}

/// glEndQueryARB.
#[no_mangle]
pub extern "C" fn glEndQueryARB(target: GLenum) {
    glEndQuery(target);
}

/// glGetQueryivARB.
#[no_mangle]
pub unsafe extern "C" fn glGetQueryivARB(target: GLenum, pname: GLenum, params: *mut GLint) {
    // SAFETY: forwarded contract.
    unsafe { glGetQueryiv(target, pname, params) }
}

/// glGetQueryObjectivARB.
#[no_mangle]
pub unsafe extern "C" fn glGetQueryObjectivARB(id: GLuint, pname: GLenum, params: *mut GLint) {
    // SAFETY: forwarded contract.
    unsafe { glGetQueryObjectiv(id, pname, params) }
}

/// glGetQueryObjectuivARB.
#[no_mangle]
pub unsafe extern "C" fn glGetQueryObjectuivARB(id: GLuint, pname: GLenum, params: *mut GLuint) {
    // SAFETY: forwarded contract.
    unsafe { glGetQueryObjectuiv(id, pname, params) }
}
