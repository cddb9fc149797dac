//! The C ABI: the only place with `extern "C"` functions and raw pointers.
//!
//! Every entry point goes through [`with_current`] (or [`gl`]): no current
//! context means the call does nothing; a panic is caught here, reported on
//! stderr and recorded as GL_OUT_OF_MEMORY, and never unwinds into C. The
//! entry points of features not implemented yet (`pending.rs`) all go through
//! `stub::not_implemented`.
#![allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]

pub mod gl;
pub mod gl_arrays;
pub mod gl_buffer;
pub mod gl_ext;
pub mod gl_light;
pub mod gl_ops;
pub mod gl_pixels;
pub mod gl_query;
pub mod gl_raster;
pub mod gl_eval;
pub mod gl_select;
pub mod gl_tex;
pub mod glu;
pub mod glut;
pub mod osmesa;
pub mod pending;
mod stub;

use crate::error::EntryScope;
use crate::Context;
use std::cell::Cell;
use std::panic::{catch_unwind, AssertUnwindSafe};

thread_local! {
    /// The context current on this thread (owned by an `OSMesaContext` handle).
    static CURRENT: Cell<*mut osmesa::OsContext> = const { Cell::new(std::ptr::null_mut()) };
}

#[inline(always)]
pub(crate) fn current_ptr() -> *mut osmesa::OsContext {
    CURRENT.with(|c| c.get())
}

pub(crate) fn set_current_ptr(p: *mut osmesa::OsContext) {
    if !p.is_null() {
        // Registers the release at this thread's end (once per thread).
        RELEASE_AT_EXIT.with(|_| ());
    }
    CURRENT.with(|c| c.set(p));
}

/// Releases the context still current on a thread when the thread ends, so
/// that another thread can make it current (and OSMesaDestroyContext free it).
struct ReleaseAtExit;

impl Drop for ReleaseAtExit {
    fn drop(&mut self) {
        // CURRENT has no destructor, so it is still readable here.
        let p = CURRENT.try_with(|c| c.get()).unwrap_or(std::ptr::null_mut());
        if !p.is_null() {
            // The rendering queued so far stays queued: it is drawn when the
            // context is next used (its buffer may be gone by now).
            osmesa::release(p);
        }
    }
}

thread_local! {
    static RELEASE_AT_EXIT: ReleaseAtExit = const { ReleaseAtExit };
}

/// Runs `f` on the current context; `None` when there is none or `f` panicked.
///
/// The entry point's name, for the messages of `SWGL_DEBUG` and of a caught
/// panic, comes from the type name of `f`, a closure defined in the entry point.
#[inline]
pub(crate) fn with_current<R, F: FnOnce(&mut Context) -> R>(f: F) -> Option<R> {
    with_current_as(std::any::type_name::<F>(), f)
}

/// As [`with_current`], naming the entry point: `entry` is its name or the type
/// name of a closure defined in it (see [`crate::error::entry_name`]).
#[inline(always)]
pub(crate) fn with_current_as<R>(entry: &'static str, f: impl FnOnce(&mut Context) -> R) -> Option<R> {
    let p = current_ptr();
    if p.is_null() {
        return None;
    }
    // SAFETY: `p` was set by OSMesaMakeCurrent from a live `Box<OsContext>` that
    // OSMesaDestroyContext unbinds before freeing; a context is current on at most
    // one thread (MakeCurrent refuses a context bound elsewhere), and entry points
    // never call user code while holding this borrow, so the `&mut` is unique.
    let os = unsafe { &mut *p };
    let _scope = crate::error::debug_enabled().then(|| EntryScope::enter(entry));
    match catch_unwind(AssertUnwindSafe(|| f(&mut os.ctx))) {
        Ok(r) => Some(r),
        Err(payload) => {
            report_panic(entry, &*payload, " (recorded as GL_OUT_OF_MEMORY)");
            os.ctx.recover_after_panic();
            os.ctx.record_error_why(crate::GlError::OutOfMemory, || "a panic was caught".into());
            None
        }
    }
}

/// Prints, always, that a panic was caught at the C boundary in `entry` (a name
/// or a closure type name), with the panic's message and `what` was done about it.
#[cold]
pub(crate) fn report_panic(entry: &str, payload: &(dyn std::any::Any + Send), what: &str) {
    let line = crate::error::format_panic(crate::error::entry_name(entry), payload);
    crate::error::eprint_line(&format!("{line}{what}"));
}

/// Runs `f` on the current context, discarding the result (a `GlResult` of
/// the Rust API: the error is recorded on the context for glGetError).
#[inline]
pub(crate) fn gl<R>(f: impl FnOnce(&mut Context) -> R) {
    let _ = with_current(f);
}

/// Runs `f` on the current context, or returns `default`.
#[inline]
pub(crate) fn gl_or<R>(default: R, f: impl FnOnce(&mut Context) -> R) -> R {
    with_current(f).unwrap_or(default)
}

/// Reads `N` values from a C pointer; `None` for NULL.
///
/// # Safety
/// A non-null `p` must point to `N` readable values of `T`.
pub(crate) unsafe fn read_array<T: Copy, const N: usize>(p: *const T) -> Option<[T; N]> {
    if p.is_null() {
        return None;
    }
    // SAFETY: the caller guarantees `p` points to N values; read_unaligned tolerates
    // any alignment the C caller used.
    Some(unsafe { std::ptr::read_unaligned(p as *const [T; N]) })
}

/// OSMesaGetProcAddress's table, generated by build.rs from the entry points here.
mod procs {
    include!(concat!(env!("OUT_DIR"), "/procs.rs"));
}

// No names of pending GL entry points in here: tools/gen_pending.py takes every
// gl name in src/capi/ for an implemented one.
#[cfg(test)]
mod tests {
    use crate::enums::*;

    /// Stands for an entry point whose implementation panics.
    fn glTestPanic() {
        super::gl(|_| panic!("boom {}", 42));
    }

    /// Run by `caught_panic_is_reported` in a child process: a panic inside an
    /// entry point is caught and recorded as GL_OUT_OF_MEMORY.
    #[test]
    #[ignore = "run in a child process by caught_panic_is_reported"]
    fn panic_child() {
        let ctx = super::osmesa::OSMesaCreateContextExt(super::osmesa::OSMESA_RGBA, 0, 0, 0, std::ptr::null_mut());
        let mut buf = vec![0u8; 4 * 4 * 4];
        // SAFETY: a live context and a buffer of 4x4 RGBA pixels that outlives the binding.
        assert_eq!(unsafe { super::osmesa::OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 4, 4) }, 1);
        glTestPanic();
        assert_eq!(super::gl::glGetError(), GL_OUT_OF_MEMORY);
        // SAFETY: unbinds, then destroys the context created above.
        unsafe {
            super::osmesa::OSMesaMakeCurrent(std::ptr::null_mut(), std::ptr::null_mut(), 0, 0, 0);
            super::osmesa::OSMesaDestroyContext(ctx);
        }
    }

    #[test]
    fn caught_panic_is_reported() {
        let exe = std::env::current_exe().expect("current_exe");
        let out = std::process::Command::new(exe)
            .args(["capi::tests::panic_child", "--exact", "--ignored", "--nocapture", "--test-threads=1"])
            .env_remove("SWGL_DEBUG")
            .output()
            .expect("run the test binary");
        let stderr = String::from_utf8_lossy(&out.stderr);
        let stdout = String::from_utf8_lossy(&out.stdout);
        assert!(out.status.success(), "the child failed:\n{stdout}\n{stderr}");
        assert!(stdout.contains("1 passed"), "the child test did not run:\n{stdout}");
        let want = "swgl: panic in glTestPanic: boom 42 (recorded as GL_OUT_OF_MEMORY)";
        assert_eq!(stderr.lines().filter(|l| *l == want).count(), 1, "want the line {want:?} once on stderr, got:\n{stderr}");
    }

    #[test]
    fn panic_payloads_are_printed() {
        let s: Box<dyn std::any::Any + Send> = Box::new(String::from("index out of bounds"));
        assert_eq!(crate::error::format_panic("glFoo", &*s), "swgl: panic in glFoo: index out of bounds");
        let s: Box<dyn std::any::Any + Send> = Box::new("static");
        assert_eq!(crate::error::format_panic("glFoo", &*s), "swgl: panic in glFoo: static");
        let s: Box<dyn std::any::Any + Send> = Box::new(7u32);
        assert!(crate::error::format_panic("glFoo", &*s).starts_with("swgl: panic in glFoo: ("));
    }

    #[test]
    fn entry_names_come_from_closure_types() {
        use crate::error::entry_name;
        assert_eq!(entry_name("swgl::capi::gl::glDepthFunc::{{closure}}"), "glDepthFunc");
        assert_eq!(entry_name("swgl::capi::glu::on_context<swgl::capi::glu::gluSphere::{{closure}}>::{{closure}}"), "gluSphere");
        assert_eq!(entry_name("swgl::capi::osmesa::OSMesaPixelStore::{{closure}}"), "OSMesaPixelStore");
        assert_eq!(entry_name("glXyzzy"), "glXyzzy");
        assert_eq!(entry_name("swgl::capi::tests::helper::{{closure}}::{{closure}}"), "helper");
    }
}

/// An integer parameter of a glLight/glMaterial/glTexParameter/glTexEnv-style
/// call as a float: colours (`color`) mapped to [-1, 1] (table 2.9), other
/// values as they are.
pub(crate) fn int_param_value(color: bool, v: i32) -> f32 {
    if color {
        ((2.0 * v as f64 + 1.0) / 4294967295.0) as f32
    } else {
        v as f32
    }
}

/// A float state value as an integer query returns it (§6.1.2): colours
/// mapped back from [-1, 1], other values rounded.
pub(crate) fn int_query_value(color: bool, v: f32) -> i32 {
    if color {
        // (2^31 - 1) · c truncated, as Mesa and as `get::Values::as_int`.
        let v = v.clamp(-1.0, 1.0) as f64;
        (2147483647.0 * v) as i32
    } else {
        (v as f64).round().clamp(i32::MIN as f64, i32::MAX as f64) as i32
    }
}
