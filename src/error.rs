//! GL errors: the error codes and the sticky first-error flag (OpenGL 1.5 §2.5).

use crate::enums::*;

/// An OpenGL error code.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum GlError {
    /// GL_INVALID_ENUM: an enumerated argument is out of range.
    InvalidEnum,
    /// GL_INVALID_VALUE: a numeric argument is out of range.
    InvalidValue,
    /// GL_INVALID_OPERATION: the call is not allowed in the current state.
    InvalidOperation,
    /// GL_STACK_OVERFLOW: a push would overflow a stack.
    StackOverflow,
    /// GL_STACK_UNDERFLOW: a pop would underflow a stack.
    StackUnderflow,
    /// GL_OUT_OF_MEMORY: not enough memory to execute the call.
    OutOfMemory,
}

impl GlError {
    /// The GLenum value of this error.
    pub fn to_gl(self) -> u32 {
        match self {
            GlError::InvalidEnum => GL_INVALID_ENUM,
            GlError::InvalidValue => GL_INVALID_VALUE,
            GlError::InvalidOperation => GL_INVALID_OPERATION,
            GlError::StackOverflow => GL_STACK_OVERFLOW,
            GlError::StackUnderflow => GL_STACK_UNDERFLOW,
            GlError::OutOfMemory => GL_OUT_OF_MEMORY,
        }
    }

    /// Converts a GLenum error code back to a [`GlError`].
    pub fn from_gl(e: u32) -> Option<GlError> {
        Some(match e {
            GL_INVALID_ENUM => GlError::InvalidEnum,
            GL_INVALID_VALUE => GlError::InvalidValue,
            GL_INVALID_OPERATION => GlError::InvalidOperation,
            GL_STACK_OVERFLOW => GlError::StackOverflow,
            GL_STACK_UNDERFLOW => GlError::StackUnderflow,
            GL_OUT_OF_MEMORY => GlError::OutOfMemory,
            _ => return None,
        })
    }
}

/// Result type of validated GL operations: `Err` is recorded as the context's error.
pub type GlResult<T = ()> = Result<T, GlError>;
