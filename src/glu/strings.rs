//! `gluErrorString`, `gluGetString`, `gluCheckExtension`.
//!
//! The error texts are the short phrases Mesa's GLU returns for the GL and
//! GLU error codes (measured; see `tests/data/glu/strings.trace`). All
//! strings are NUL-terminated so the C layer can hand them out directly.

use std::ffi::CStr;

/// The text for a GL or GLU error code, or `None` for an unknown code.
///
/// The tessellator and NURBS error codes are not covered: swgl implements
/// neither, so they never arise.
pub fn error_string(code: u32) -> Option<&'static CStr> {
    let s: &'static CStr = match code {
        0 => c"no error",
        0x0500 => c"invalid enumerant",
        0x0501 => c"invalid value",
        0x0502 => c"invalid operation",
        0x0503 => c"stack overflow",
        0x0504 => c"stack underflow",
        0x0505 => c"out of memory",
        0x0506 => c"invalid framebuffer operation",
        super::GLU_INVALID_ENUM => c"invalid enumerant",
        super::GLU_INVALID_VALUE => c"invalid value",
        super::GLU_OUT_OF_MEMORY => c"out of memory",
        super::GLU_INCOMPATIBLE_GL_VERSION => c"incompatible gl version",
        super::GLU_INVALID_OPERATION => c"invalid operation",
        _ => return None,
    };
    Some(s)
}

/// `gluGetString`: `GLU_VERSION` is "1.3". `GLU_EXTENSIONS` is empty:
/// swgl has neither a NURBS renderer nor a tessellator, so it does not
/// claim the extensions Mesa's GLU lists. Other names give `None`.
pub fn get_string(name: u32) -> Option<&'static CStr> {
    match name {
        super::GLU_VERSION => Some(c"1.3"),
        super::GLU_EXTENSIONS => Some(c""),
        _ => None,
    }
}

/// `gluCheckExtension`: whether `name` is one of the space-separated words
/// of `list`. An empty name, or one containing a space, is never found.
pub fn check_extension(name: &[u8], list: &[u8]) -> bool {
    if name.is_empty() || name.contains(&b' ') {
        return false;
    }
    list.split(|&b| b == b' ').any(|word| word == name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn check_extension_matches_whole_words() {
        assert!(check_extension(b"GL_A", b"GL_A GL_B"));
        assert!(check_extension(b"GL_B", b"GL_A GL_B"));
        assert!(check_extension(b"GL_A", b"  GL_A  "));
        assert!(!check_extension(b"GL_A", b"GL_AB"));
        assert!(!check_extension(b"GL_", b"GL_A"));
        assert!(!check_extension(b"", b""));
        assert!(!check_extension(b"", b"GL_A"));
        assert!(!check_extension(b"GL_A GL_B", b"GL_A GL_B"));
    }

    #[test]
    fn strings() {
        assert_eq!(error_string(0x0500).unwrap().to_bytes(), b"invalid enumerant");
        assert_eq!(error_string(100902).unwrap().to_bytes(), b"out of memory");
        assert!(error_string(0xffff_ffff).is_none());
        assert_eq!(get_string(super::super::GLU_VERSION).unwrap().to_bytes(), b"1.3");
        assert!(get_string(0).is_none());
    }
}
