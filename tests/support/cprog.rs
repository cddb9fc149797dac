//! Building and running C programs from the integration tests that do not go
//! through capi-tests/ (tests/dropin.rs, tests/glut_script.rs).
#![allow(dead_code)]

use std::path::PathBuf;
use std::process::Command;

/// The project's root.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// `target/<profile>/`: a test executable is `target/<profile>/deps/NAME-*`.
pub fn profile_dir() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let deps = exe.parent().unwrap();
    if deps.file_name().is_some_and(|n| n == "deps") {
        deps.parent().unwrap().to_path_buf()
    } else {
        deps.to_path_buf()
    }
}

/// The libswgl.so of this build (deps/ first: see tests/capi.rs).
pub fn swgl_lib() -> PathBuf {
    let p = profile_dir();
    [p.join("deps"), p.clone()].into_iter().map(|d| d.join("libswgl.so")).find(|f| f.is_file()).expect("libswgl.so of this build")
}

/// Runs `cmd`, fails the test when it fails, and returns its stdout.
pub fn run(cmd: &mut Command, what: &str) -> String {
    let out = cmd.output().unwrap_or_else(|e| panic!("{what}: {e}"));
    let text = String::from_utf8_lossy(&out.stdout).into_owned();
    assert!(out.status.success(), "{what} failed ({}):\n{text}\n{}", out.status, String::from_utf8_lossy(&out.stderr));
    text
}

/// A fresh directory `target/<profile>/NAME/`.
pub fn work_dir(name: &str) -> PathBuf {
    let d = profile_dir().join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Compiles `src` (relative to the root) against swgl's headers and library.
pub fn build_against_swgl(src: &str, exe: &std::path::Path) {
    let lib = swgl_lib();
    let dir = lib.parent().unwrap();
    run(
        Command::new("cc")
            .arg(format!("-I{}", root().join("include").display()))
            .arg(root().join(src))
            .arg("-o")
            .arg(exe)
            .arg(format!("-L{}", dir.display()))
            .args(["-lswgl", "-lm"]),
        &format!("cc {src} against swgl"),
    );
}
