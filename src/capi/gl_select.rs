//! The selection and feedback entry points (OpenGL 1.5 §5.2, §5.3). The
//! core collects the hit records and feedback values; glRenderMode copies
//! them into the application's buffer when it leaves the mode.

use super::{gl, with_current};
use crate::error::GlError;
use crate::select::ModeOutput;

type GLenum = u32;
type GLint = i32;
type GLuint = u32;
type GLsizei = i32;
type GLfloat = f32;

/// glRenderMode.
#[no_mangle]
pub unsafe extern "C" fn glRenderMode(mode: GLenum) -> GLint {
    let (n, out) = with_current(|c| c.render_mode(mode)).unwrap_or((0, ModeOutput::None));
    match out {
        ModeOutput::None => {}
        ModeOutput::Select(at, words) => {
            let p = at as *mut GLuint;
            for (k, w) in words.iter().enumerate() {
                // SAFETY: glSelectBuffer's contract: `at` has room for its
                // size, and no more than that many words are collected.
                unsafe { p.add(k).write_unaligned(*w) };
            }
        }
        ModeOutput::Feedback(at, values) => {
            let p = at as *mut GLfloat;
            for (k, v) in values.iter().enumerate() {
                // SAFETY: glFeedbackBuffer's contract: `at` has room for its
                // size, and no more than that many values are collected.
                unsafe { p.add(k).write_unaligned(*v) };
            }
        }
    }
    n
}

/// glSelectBuffer. A NULL buffer with a positive size is GL_INVALID_VALUE
/// (nothing could be written to it).
#[no_mangle]
pub extern "C" fn glSelectBuffer(size: GLsizei, buffer: *mut GLuint) {
    if size > 0 && buffer.is_null() {
        gl(|c| c.gl_error(GlError::InvalidValue, "glSelectBuffer: NULL buffer"));
        return;
    }
    gl(|c| c.select_buffer(size, buffer as usize));
}

/// glFeedbackBuffer. A NULL buffer with a positive size is GL_INVALID_VALUE.
#[no_mangle]
pub extern "C" fn glFeedbackBuffer(size: GLsizei, type_: GLenum, buffer: *mut GLfloat) {
    if size > 0 && buffer.is_null() {
        gl(|c| c.gl_error(GlError::InvalidValue, "glFeedbackBuffer: NULL buffer"));
        return;
    }
    gl(|c| c.feedback_buffer(size, type_, buffer as usize));
}

/// glInitNames.
#[no_mangle]
pub extern "C" fn glInitNames() {
    gl(|c| c.init_names());
}

/// glPushName.
#[no_mangle]
pub extern "C" fn glPushName(name: GLuint) {
    gl(|c| c.push_name(name));
}

/// glPopName.
#[no_mangle]
pub extern "C" fn glPopName() {
    gl(|c| c.pop_name());
}

/// glLoadName.
#[no_mangle]
pub extern "C" fn glLoadName(name: GLuint) {
    gl(|c| c.load_name(name));
}

/// glPassThrough.
#[no_mangle]
pub extern "C" fn glPassThrough(token: GLfloat) {
    gl(|c| c.pass_through(token));
}
