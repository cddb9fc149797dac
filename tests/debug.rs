//! `SWGL_DEBUG=1`: every GL error is printed to stderr as it is recorded, with
//! the entry point that raised it and why; without it nothing is printed but
//! the once-per-function message of the stubs.
//!
//! `SWGL_DEBUG` is read once per process, so each case runs the ignored test
//! `child_makes_errors` of this binary in a child process and reads its stderr.
//!
//! Run with `cargo test --release --test debug`.

#[path = "support/osmesa.rs"]
mod osmesa_shim;
use osmesa_shim::{OSMesaDestroyContext, OSMesaMakeCurrent};
use std::process::Command;
use std::ptr::null_mut;
use swgl::capi::gl::*;
use swgl::capi::osmesa::*;
use swgl::enums::*;

/// The calls whose messages the parent tests check.
#[test]
#[ignore = "run in a child process by the tests below"]
fn child_makes_errors() {
    let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, null_mut());
    let mut buf = vec![0u8; 4 * 4 * 4];
    assert_eq!(OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 4, 4), GL_TRUE as u8);

    glDepthFunc(0x1234);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    glViewport(0, 0, -1, 4);
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    glBegin(GL_TRIANGLES);
    glDepthFunc(GL_LESS);
    glEnd();
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    swgl::capi::pending::glResetMinmax(0x802E);
    swgl::capi::pending::glResetMinmax(0x802E);
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    glEnable(GL_DEPTH_TEST); // no error, no message

    // The Rust API has no C entry point.
    let mut c = swgl::Context::new(4, 4);
    assert_eq!(c.viewport(0, 0, 4, -4), Err(swgl::GlError::InvalidValue));
    assert_eq!(c.get_error(), Some(swgl::GlError::InvalidValue));

    OSMesaMakeCurrent(null_mut(), null_mut(), 0, 0, 0);
    OSMesaDestroyContext(ctx);
}

/// The `swgl:` lines the child prints with `SWGL_DEBUG` set to `debug` (None: unset).
fn child_lines(debug: Option<&str>) -> Vec<String> {
    let exe = std::env::current_exe().expect("current_exe");
    let mut cmd = Command::new(exe);
    cmd.args(["child_makes_errors", "--exact", "--ignored", "--nocapture", "--test-threads=1"]);
    match debug {
        Some(v) => cmd.env("SWGL_DEBUG", v),
        None => cmd.env_remove("SWGL_DEBUG"),
    };
    let out = cmd.output().expect("run the test binary");
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success() && stdout.contains("1 passed"), "the child failed:\n{stdout}\n{stderr}");
    stderr.lines().filter(|l| l.starts_with("swgl:")).map(str::to_owned).collect()
}

#[test]
fn swgl_debug_prints_each_error_with_its_entry_point_and_reason() {
    let lines = child_lines(Some("1"));
    let want_exact = [
        Some("swgl: GL_INVALID_ENUM in glDepthFunc: 0x1234 is not a valid CompareFunc"),
        None, // glViewport, at the check's source location
        Some("swgl: GL_INVALID_OPERATION in glDepthFunc: not allowed between glBegin and glEnd"),
        Some("swgl: glResetMinmax is not implemented yet"),
        Some("swgl: GL_INVALID_OPERATION in glResetMinmax: not implemented yet"),
        Some("swgl: GL_INVALID_OPERATION in glResetMinmax: not implemented yet (not recorded: GL_INVALID_OPERATION is still unread)"),
        None, // the Rust API
    ];
    assert_eq!(lines.len(), want_exact.len(), "stderr lines:\n{}", lines.join("\n"));
    for (i, want) in want_exact.iter().enumerate() {
        if let Some(w) = want {
            assert_eq!(lines[i], *w, "line {i}");
        }
    }
    assert!(lines[1].starts_with("swgl: GL_INVALID_VALUE in glViewport at src/context.rs:"), "{}", lines[1]);
    assert!(lines[6].starts_with("swgl: GL_INVALID_VALUE (Rust API) at src/context.rs:"), "{}", lines[6]);
}

#[test]
fn without_swgl_debug_only_the_stub_message_is_printed() {
    for debug in [None, Some("0"), Some("")] {
        assert_eq!(child_lines(debug), ["swgl: glResetMinmax is not implemented yet"], "SWGL_DEBUG={debug:?}");
    }
}

#[test]
fn error_lines_are_formatted() {
    use swgl::error::format_error;
    use swgl::GlError;
    assert_eq!(format_error(GlError::InvalidValue, None, None, None, None), "swgl: GL_INVALID_VALUE (Rust API)");
    assert_eq!(
        format_error(GlError::StackOverflow, Some("glPushMatrix"), Some("the stack is full"), None, Some(GlError::InvalidEnum)),
        "swgl: GL_STACK_OVERFLOW in glPushMatrix: the stack is full (not recorded: GL_INVALID_ENUM is still unread)"
    );
}
