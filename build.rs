//! Generates the name → function table of OSMesaGetProcAddress from the
//! `extern "C"` functions in src/capi/.
use std::fmt::Write;

fn main() {
    let mut entries = Vec::new();
    let dir = std::path::Path::new("src/capi");
    println!("cargo:rerun-if-changed=src/capi");
    let mut files: Vec<_> = std::fs::read_dir(dir).expect("src/capi exists").flatten().map(|e| e.path()).collect();
    files.sort();
    for path in files {
        let Some(module) = path.file_stem().and_then(|s| s.to_str()).map(str::to_owned) else { continue };
        if path.extension().and_then(|e| e.to_str()) != Some("rs") || module == "mod" || module == "procs" {
            continue;
        }
        println!("cargo:rerun-if-changed={}", path.display());
        let text = std::fs::read_to_string(&path).expect("readable source");
        for line in text.lines() {
            let l = line.trim_start();
            // Entry points defined through a macro: `family!(T, glName, glNamev, ...)`.
            let is_invocation = l.split_once("!(").is_some_and(|(m, _)| !m.is_empty() && m.chars().all(|c| c.is_alphanumeric() || c == '_'));
            if is_invocation && !l.starts_with("macro_rules") {
                for word in l.split(|c: char| !(c.is_alphanumeric() || c == '_')) {
                    if word.starts_with("gl") && word[2..].starts_with(|c: char| c.is_ascii_uppercase()) {
                        entries.push((word.to_owned(), module.clone()));
                    }
                }
            }
            for prefix in ["pub extern \"C\" fn ", "pub unsafe extern \"C\" fn "] {
                if let Some(rest) = l.strip_prefix(prefix) {
                    let name: String = rest.chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect();
                    if name.starts_with("gl") || name.starts_with("OSMesa") {
                        entries.push((name, module.clone()));
                    }
                }
            }
        }
    }
    entries.sort();
    entries.dedup();
    let mut out = String::from("/// Looks up an exported entry point by name.\npub(crate) fn lookup(name: &str) -> *const libc::c_void {\n    match name {\n");
    for (name, module) in &entries {
        writeln!(out, "        {name:?} => super::{module}::{name} as *const libc::c_void,").unwrap();
    }
    out.push_str("        _ => std::ptr::null(),\n    }\n}\n");
    let dest = std::path::Path::new(&std::env::var("OUT_DIR").expect("OUT_DIR set by cargo")).join("procs.rs");
    std::fs::write(dest, out).expect("writable OUT_DIR");
}
