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

// ----- SWGL_DEBUG: printing errors as they are recorded -----------------------

use std::cell::Cell;
use std::io::Write as _;
use std::panic::Location;
use std::sync::OnceLock;

/// Whether `SWGL_DEBUG` is set to something other than empty or `0` (read once).
#[inline]
pub fn debug_enabled() -> bool {
    static ON: OnceLock<bool> = OnceLock::new();
    *ON.get_or_init(|| std::env::var_os("SWGL_DEBUG").is_some_and(|v| !v.is_empty() && v != "0"))
}

thread_local! {
    /// The C entry point running on this thread (set only with `SWGL_DEBUG`):
    /// a name, or the type name of the closure it passed to `with_current`.
    static ENTRY: Cell<&'static str> = const { Cell::new("") };
}

/// Marks a C entry point as running on this thread until dropped (for the
/// messages of `SWGL_DEBUG`); restores the previous one, so calls may nest.
pub(crate) struct EntryScope(&'static str);

impl EntryScope {
    /// `raw` is an entry point name or the type name of a closure defined in it.
    pub(crate) fn enter(raw: &'static str) -> EntryScope {
        EntryScope(ENTRY.with(|e| e.replace(raw)))
    }
}

impl Drop for EntryScope {
    fn drop(&mut self) {
        ENTRY.with(|e| e.set(self.0));
    }
}

/// The entry point named by `raw`: the name itself, or, in a closure type name
/// such as `swgl::capi::gl::glDepthFunc::{{closure}}`, the last path segment
/// that is a GL, GLU or OSMesa function name (else the last segment).
pub fn entry_name(raw: &str) -> &str {
    let is_entry = |w: &str| {
        let rest = w.strip_prefix("glu").or_else(|| w.strip_prefix("gl"));
        rest.is_some_and(|r| r.starts_with(|c: char| c.is_ascii_uppercase())) || w.starts_with("OSMesa")
    };
    if let Some(w) = raw.split(|c: char| !(c.is_alphanumeric() || c == '_')).rfind(|w| is_entry(w)) {
        return w;
    }
    let mut s = raw;
    while let Some(rest) = s.strip_suffix("::{{closure}}") {
        s = rest;
    }
    s.rsplit("::").next().unwrap_or(s)
}

/// The last path segment of a type name (`swgl::types::CompareFunc` → `CompareFunc`).
pub(crate) fn short_type_name<T>() -> &'static str {
    let n = std::any::type_name::<T>();
    n.rsplit("::").next().unwrap_or(n)
}

/// The GL name of an error code, as printed.
pub fn error_name(e: GlError) -> &'static str {
    match e {
        GlError::InvalidEnum => "GL_INVALID_ENUM",
        GlError::InvalidValue => "GL_INVALID_VALUE",
        GlError::InvalidOperation => "GL_INVALID_OPERATION",
        GlError::StackOverflow => "GL_STACK_OVERFLOW",
        GlError::StackUnderflow => "GL_STACK_UNDERFLOW",
        GlError::OutOfMemory => "GL_OUT_OF_MEMORY",
    }
}

/// The line `SWGL_DEBUG` prints for an error: `entry` is the C entry point
/// (`None` for a call through the Rust API), `why` the reason if the check
/// gave one (else `at`, the source location of the check, is shown), and
/// `pending` the earlier unread error that keeps this one from being recorded.
pub fn format_error(e: GlError, entry: Option<&str>, why: Option<&str>, at: Option<&Location<'_>>, pending: Option<GlError>) -> String {
    let mut s = format!("swgl: {}", error_name(e));
    match entry {
        Some(name) => {
            s.push_str(" in ");
            s.push_str(name);
        }
        None => s.push_str(" (Rust API)"),
    }
    match (why, at) {
        (Some(why), _) => {
            s.push_str(": ");
            s.push_str(why);
        }
        (None, Some(at)) => s.push_str(&format!(" at {}:{}", at.file(), at.line())),
        (None, None) => {}
    }
    if let Some(p) = pending {
        s.push_str(&format!(" (not recorded: {} is still unread)", error_name(p)));
    }
    s
}

/// Records `e` in `slot` unless an earlier error is still unread (§2.5); with
/// `SWGL_DEBUG`, prints it first (see [`format_error`]). `why` is only called then.
#[inline]
#[track_caller]
pub(crate) fn record(slot: &mut Option<GlError>, e: GlError, why: Option<impl FnOnce() -> String>) {
    if debug_enabled() {
        print_error(e, why.map(|f| f()), Location::caller(), *slot);
    }
    if slot.is_none() {
        *slot = Some(e);
    }
}

#[cold]
fn print_error(e: GlError, why: Option<String>, at: &Location<'_>, pending: Option<GlError>) {
    let raw = ENTRY.with(|c| c.get());
    let entry = (!raw.is_empty()).then(|| entry_name(raw));
    eprint_line(&format_error(e, entry, why.as_deref(), Some(at), pending));
}

/// Writes one line to stderr, ignoring write errors (never panics).
pub(crate) fn eprint_line(line: &str) {
    let mut err = std::io::stderr().lock();
    let _ = writeln!(err, "{line}");
}

/// The line printed when a panic is caught at the C boundary in `entry`:
/// `swgl: panic in glXxx: <message>` (the payload's `&str` or `String`).
pub fn format_panic(entry: &str, payload: &(dyn std::any::Any + Send)) -> String {
    let msg = payload
        .downcast_ref::<&str>()
        .copied()
        .or_else(|| payload.downcast_ref::<String>().map(String::as_str))
        .unwrap_or("(a panic payload that is not a string)");
    format!("swgl: panic in {entry}: {msg}")
}
