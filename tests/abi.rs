//! Checks that libswgl.so exports every function the public headers declare: all prototypes
//! of include/GL/gl.h, glu.h and osmesa.h, and the glext.h prototypes of the extensions
//! listed in tools/abi-extensions.txt.
//!
//! The library is the one cargo built next to this test: `<target>/<profile>/libswgl.so`
//! (`cargo test --release` builds the cdylib too). Exported names are read with
//! `nm -D --defined-only`, or with dlopen/dlsym when nm is not installed.

#[path = "../tools/cheader.rs"]
mod cheader;

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn read(rel: &str) -> String {
    let p = root().join(rel);
    std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("cannot read {}: {e}", p.display()))
}

/// The libswgl.so cargo built for this test: `<target>/<profile>/deps/libswgl.so`
/// (`cargo test` builds it there; `<target>/<profile>/libswgl.so` is only
/// refreshed by `cargo build` and may be older), else the latter.
fn library_path() -> PathBuf {
    let exe = std::env::current_exe().expect("current_exe");
    let deps = exe.parent().expect("test executable is in <target>/<profile>/deps");
    let built = deps.join("libswgl.so");
    if built.exists() {
        built
    } else {
        deps.parent().expect("test executable is not in <target>/<profile>/deps").join("libswgl.so")
    }
}

/// Every function name the headers promise.
fn declared_functions() -> BTreeSet<String> {
    let mut names = BTreeSet::new();
    for h in ["include/GL/gl.h", "include/GL/glu.h", "include/GL/osmesa.h"] {
        names.extend(
            cheader::parse(&read(h))
                .functions
                .into_iter()
                .map(|(n, _)| n),
        );
    }
    let glext = read("include/GL/glext.h");
    let glh = read("include/GL/gl.h");
    for line in read("tools/abi-extensions.txt").lines() {
        let ext = line.trim();
        if ext.is_empty() || ext.starts_with('#') {
            continue;
        }
        // GL_ARB_multitexture's block is in gl.h, as in Mesa's headers.
        let block = cheader::feature_block(&glext, ext)
            .or_else(|| cheader::feature_block(&glh, ext))
            .unwrap_or_else(|| panic!("tools/abi-extensions.txt: {ext} is not in glext.h or gl.h"));
        names.extend(cheader::parse(block).functions.into_iter().map(|(n, _)| n));
    }
    names
}

fn exported_by_nm(lib: &Path) -> Option<BTreeSet<String>> {
    let out = Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(lib)
        .output()
        .ok()?;
    if !out.status.success() {
        return None;
    }
    Some(
        String::from_utf8_lossy(&out.stdout)
            .lines()
            .filter_map(|l| {
                let mut f = l.split_whitespace();
                let (_addr, kind, name) = (f.next()?, f.next()?, f.next()?);
                // Code symbols only (T/t: text, i: indirect function; W: weak).
                matches!(kind, "T" | "i" | "W")
                    .then(|| name.split('@').next().unwrap_or(name).to_string())
            })
            .collect(),
    )
}

fn missing_by_dlsym(lib: &Path, names: &BTreeSet<String>) -> Vec<String> {
    use std::ffi::CString;
    let path = CString::new(lib.as_os_str().as_encoded_bytes()).expect("path without NUL");
    // SAFETY: `path` is a valid NUL-terminated string; dlopen has no other preconditions.
    let handle = unsafe { libc::dlopen(path.as_ptr(), libc::RTLD_LAZY | libc::RTLD_LOCAL) };
    assert!(!handle.is_null(), "dlopen({}) failed", lib.display());
    let missing = names
        .iter()
        .filter(|n| {
            let c = CString::new(n.as_str()).expect("symbol without NUL");
            // SAFETY: `handle` came from a successful dlopen and `c` is NUL-terminated.
            unsafe { libc::dlsym(handle, c.as_ptr()) }.is_null()
        })
        .cloned()
        .collect();
    // SAFETY: `handle` is a live handle from dlopen, closed exactly once.
    unsafe { libc::dlclose(handle) };
    missing
}

#[test]
fn every_declared_function_is_exported() {
    let lib = library_path();
    assert!(
        lib.exists(),
        "{} not found; build it with `cargo build --release` (cargo test builds it as well)",
        lib.display()
    );
    let declared = declared_functions();
    let missing: Vec<String> = match exported_by_nm(&lib) {
        Some(exported) => declared
            .iter()
            .filter(|n| !exported.contains(*n))
            .cloned()
            .collect(),
        None => {
            eprintln!("note: nm not usable; looking symbols up with dlsym");
            missing_by_dlsym(&lib, &declared)
        }
    };
    eprintln!(
        "{} functions declared, {} exported",
        declared.len(),
        declared.len() - missing.len()
    );
    assert!(
        missing.is_empty(),
        "{} of {} declared functions are not exported by {}; first {}:\n{}",
        missing.len(),
        declared.len(),
        lib.display(),
        missing.len().min(40),
        missing
            .iter()
            .take(40)
            .cloned()
            .collect::<Vec<_>>()
            .join(" ")
    );
}
