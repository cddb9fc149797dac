//! Checks swgl's public headers (include/GL/*.h) against Mesa's, and that they compile.
//!
//! * Every token (`#define GL_…`, `GLU_…`, `OSMESA_…`) that both define has the same value,
//!   and the tokens of Mesa's gl.h, of its glext.h GL 1.2–1.5 blocks and of the glext.h
//!   extension blocks that ours also has, of Mesa's glu.h and osmesa.h, are all present.
//! * Every function of Mesa's gl.h (GL 1.0–1.3 and ARB_multitexture), of the GL 1.4/1.5 blocks
//!   of Mesa's glext.h and of Mesa's osmesa.h is declared by ours with the same signature;
//!   every function or pointer type that we declare and Mesa also declares matches Mesa's.
//! * A C file using all four headers compiles with `cc -std=c99 -Wall -Wextra -pedantic
//!   -Werror` (and as C++ when a C++ compiler is present), in normal, GL_GLEXT_PROTOTYPES
//!   and GL_GLEXT_LEGACY modes; it assigns each function to its PFN type.
//!
//! Mesa's headers are read from /usr/include/GL (or $SWGL_MESA_INCLUDE). When one is
//! missing, the comparisons with it are skipped with a note on stderr.

#[path = "../tools/cheader.rs"]
mod cheader;

use cheader::{feature_block, feature_block_names, parse, same_value, Header, Signature};
use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use std::process::Command;

/// Tokens whose value legitimately differs from the installed Mesa's.
const VALUE_EXEMPT: &[(&str, &str)] = &[(
    "GL_GLEXT_VERSION",
    "the date of the glext.h the facts were taken from; CI's Mesa may ship another",
)];

/// Mesa gl.h sections after this marker are Mesa/ATI/OES extras that swgl does not declare.
const MESA_GL_H_END: &str = "#if defined(GL_GLEXT_LEGACY)";

fn ours_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("include")
}

fn mesa_dir() -> PathBuf {
    std::env::var_os("SWGL_MESA_INCLUDE")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from("/usr/include/GL"))
}

/// One of our headers. glext.h's blocks for an older gl.h (`#ifndef
/// GL_VERSION_1_x` … `#endif /* GL_VERSION_1_x */`, which repeat what our
/// gl.h declares and are skipped after it) are left out, so that each
/// declaration is seen once; `headers_compile_after_another_loaders_gl_h`
/// compiles them.
fn read_ours(name: &str) -> String {
    let p = ours_dir().join("GL").join(name);
    let text = std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("cannot read {}: {e}", p.display()));
    if name != "glext.h" {
        return text;
    }
    let mut out = String::new();
    let mut skip: Option<String> = None;
    for line in text.lines() {
        match &skip {
            Some(end) => {
                if line == end {
                    skip = None;
                }
            }
            None => {
                if let Some(v) = line.strip_prefix("#ifndef GL_VERSION_1_") {
                    skip = Some(format!("#endif /* GL_VERSION_1_{v} */"));
                } else {
                    out.push_str(line);
                    out.push('\n');
                }
            }
        }
    }
    out
}

fn read_mesa(name: &str) -> Option<String> {
    let p = mesa_dir().join(name);
    match std::fs::read_to_string(&p) {
        Ok(t) => Some(t),
        Err(_) => {
            eprintln!(
                "note: {} is absent; skipping comparisons with it",
                p.display()
            );
            None
        }
    }
}

const HEADERS: &[&str] = &["gl.h", "glext.h", "glu.h", "osmesa.h"];

fn is_token(name: &str) -> bool {
    name.starts_with("GL_") || name.starts_with("GLU_") || name.starts_with("OSMESA_")
}

fn token_map(h: &Header) -> BTreeMap<String, Vec<String>> {
    let mut m: BTreeMap<String, Vec<String>> = BTreeMap::new();
    for (n, v) in &h.defines {
        if is_token(n) {
            m.entry(n.clone()).or_default().push(v.clone());
        }
    }
    m
}

fn report(problems: &[String], what: &str) {
    if !problems.is_empty() {
        let shown: Vec<&str> = problems.iter().take(60).map(String::as_str).collect();
        panic!(
            "{} {what}:\n  {}{}",
            problems.len(),
            shown.join("\n  "),
            if problems.len() > 60 { "\n  ..." } else { "" }
        );
    }
}

/// Our tokens from all four headers.
fn our_tokens() -> BTreeMap<String, Vec<String>> {
    let mut all: BTreeMap<String, Vec<String>> = BTreeMap::new();
    for h in HEADERS {
        for (n, v) in token_map(&parse(&read_ours(h))) {
            all.entry(n).or_default().extend(v);
        }
    }
    all
}

#[test]
fn our_tokens_are_defined_consistently() {
    let mut problems = Vec::new();
    for (n, vals) in our_tokens() {
        if vals.iter().any(|v| !same_value(v, &vals[0])) {
            problems.push(format!("{n} defined with different values: {vals:?}"));
        }
    }
    report(&problems, "tokens defined inconsistently in include/GL");
}

#[test]
fn token_values_match_mesa() {
    let ours = our_tokens();
    let mut problems = Vec::new();
    let mut compared = 0;
    for h in HEADERS {
        let Some(text) = read_mesa(h) else { continue };
        for (n, mesa_vals) in token_map(&parse(&text)) {
            let Some(our_vals) = ours.get(&n) else {
                continue;
            };
            if let Some((_, why)) = VALUE_EXEMPT.iter().find(|(e, _)| *e == n) {
                eprintln!("note: {n} not compared ({why})");
                continue;
            }
            compared += 1;
            for mv in &mesa_vals {
                if !same_value(mv, &our_vals[0]) {
                    problems.push(format!("{n}: ours {} but Mesa's {h} {mv}", our_vals[0]));
                }
            }
        }
    }
    eprintln!("compared {compared} token values with Mesa");
    report(&problems, "token values differ from Mesa's");
}

/// The parts of Mesa's headers whose tokens and functions swgl must declare.
fn mesa_required_parts() -> Vec<(String, String)> {
    let mut parts = Vec::new();
    if let Some(gl) = read_mesa("gl.h") {
        let end = gl.find(MESA_GL_H_END).unwrap_or(gl.len());
        parts.push((
            "Mesa gl.h (GL 1.0-1.3, ARB_imaging, ARB_multitexture)".into(),
            gl[..end].into(),
        ));
    }
    if let Some(ext) = read_mesa("glext.h") {
        for v in [
            "GL_VERSION_1_2",
            "GL_VERSION_1_3",
            "GL_VERSION_1_4",
            "GL_VERSION_1_5",
        ] {
            match feature_block(&ext, v) {
                Some(b) => parts.push((format!("Mesa glext.h {v}"), b.into())),
                None => panic!("Mesa's glext.h has no {v} block"),
            }
        }
        // Extension blocks: those we declare in our glext.h.
        let ours = read_ours("glext.h");
        for name in feature_block_names(&ours) {
            if let Some(b) = feature_block(&ext, &name) {
                parts.push((format!("Mesa glext.h {name}"), b.into()));
            }
        }
    }
    for h in ["glu.h", "osmesa.h"] {
        if let Some(t) = read_mesa(h) {
            parts.push((format!("Mesa {h}"), t));
        }
    }
    parts
}

#[test]
fn mesa_tokens_are_all_present() {
    let ours = our_tokens();
    let mut problems = Vec::new();
    for (label, text) in mesa_required_parts() {
        for (n, _) in token_map(&parse(&text)) {
            if !ours.contains_key(&n) {
                problems.push(format!("{n} (from {label})"));
            }
        }
    }
    report(&problems, "Mesa tokens missing from include/GL");
}

fn our_functions(names: &[&str]) -> BTreeMap<String, Vec<Signature>> {
    let mut all: BTreeMap<String, Vec<Signature>> = BTreeMap::new();
    for h in names {
        for (n, s) in parse(&read_ours(h)).function_map() {
            all.entry(n).or_default().extend(s);
        }
    }
    all
}

#[test]
fn mesa_functions_are_declared_with_the_same_signature() {
    let ours = our_functions(HEADERS);
    // Mesa declares a few functions twice with different spellings of one type (GLclampf in
    // gl.h, GLfloat in glext.h); matching any of Mesa's declarations is enough.
    let mesa_all = mesa_functions();
    let mut problems = Vec::new();
    let mut checked = 0;
    for (label, text) in mesa_required_parts() {
        if label == "Mesa glu.h" {
            continue; // swgl declares the GLU functions it exports; checked below.
        }
        // ARB_texture_compression is declared for its tokens only.
        if label.ends_with("GL_ARB_texture_compression") {
            continue;
        }
        for (n, s) in parse(&text).functions {
            checked += 1;
            match ours.get(&n) {
                None => problems.push(format!("{n} not declared (from {label})")),
                Some(sigs)
                    if !sigs
                        .iter()
                        .any(|o| *o == s || mesa_all.get(&n).is_some_and(|m| m.contains(o))) =>
                {
                    problems.push(format!(
                        "{n}: ours {} but {label} {s}",
                        sigs.iter()
                            .map(|s| s.to_string())
                            .collect::<Vec<_>>()
                            .join(" / ")
                    ))
                }
                Some(_) => {}
            }
        }
    }
    eprintln!("checked {checked} Mesa prototypes");
    report(&problems, "functions missing or different");
}

type SigMap = BTreeMap<String, Vec<Signature>>;

/// All prototypes and all pointer types of Mesa's four headers.
fn mesa_declarations() -> Option<(SigMap, SigMap)> {
    let mut fns = SigMap::new();
    let mut pfns = SigMap::new();
    let mut any = false;
    for h in HEADERS {
        let Some(t) = read_mesa(h) else { continue };
        any = true;
        let p = parse(&t);
        for (n, s) in p.functions {
            fns.entry(n).or_default().push(s);
        }
        for (n, s) in p.pointer_types {
            pfns.entry(n).or_default().push(s);
        }
    }
    any.then_some((fns, pfns))
}

fn mesa_functions() -> SigMap {
    mesa_declarations().map(|d| d.0).unwrap_or_default()
}

#[test]
fn our_declarations_match_mesa_where_mesa_has_them() {
    let Some((mesa_fns, mesa_pfns)) = mesa_declarations() else {
        return;
    };
    let mut problems = Vec::new();
    for h in HEADERS {
        let p = parse(&read_ours(h));
        for (kind, list, mesa) in [
            ("function", &p.functions, &mesa_fns),
            ("pointer type", &p.pointer_types, &mesa_pfns),
        ] {
            for (n, s) in list {
                if let Some(m) = mesa.get(n) {
                    if !m.contains(s) {
                        problems.push(format!("{h} {kind} {n}: ours {s}, Mesa's {}", m[0]));
                    }
                }
            }
        }
    }
    report(&problems, "declarations differ from Mesa's");
}

#[test]
fn glu_declares_only_mesa_functions() {
    let Some(t) = read_mesa("glu.h") else { return };
    let mesa = parse(&t).function_map();
    let ours = parse(&read_ours("glu.h"));
    let mut problems = Vec::new();
    for (n, s) in &ours.functions {
        match mesa.get(n) {
            None => problems.push(format!("{n} is not a GLU 1.3 function")),
            Some(m) if !m.contains(s) => problems.push(format!("{n}: ours {s}, Mesa's {}", m[0])),
            Some(_) => {}
        }
    }
    report(&problems, "GLU declarations wrong");
}

#[test]
fn every_pointer_type_matches_its_function() {
    // Within our own headers: PFNGLFOOPROC has the signature of glFoo.
    let fns = our_functions(HEADERS);
    let mut problems = Vec::new();
    let mut pfn_names = BTreeSet::new();
    for h in HEADERS {
        for (n, s) in parse(&read_ours(h)).pointer_types {
            if !pfn_names.insert(n.clone()) {
                problems.push(format!("{n} declared twice"));
            }
            let Some(base) = n.strip_prefix("PFN").and_then(|b| b.strip_suffix("PROC")) else {
                continue;
            };
            let matching: Vec<_> = fns
                .iter()
                .filter(|(f, _)| f.to_ascii_uppercase() == base)
                .collect();
            for (f, sigs) in matching {
                if !sigs.iter().any(|o| same_c_type(o, &s)) {
                    problems.push(format!("{n} {s} but {f} {}", sigs[0]));
                }
            }
        }
    }
    report(&problems, "pointer types inconsistent with prototypes");
}

/// Equal after spelling GLclampf/GLclampd as GLfloat/GLdouble (they are the same C types).
fn same_c_type(a: &Signature, b: &Signature) -> bool {
    let canon = |s: &Signature| {
        let f = |t: &String| {
            t.replace("GLclampf", "GLfloat")
                .replace("GLclampd", "GLdouble")
        };
        (f(&s.ret), s.params.iter().map(f).collect::<Vec<_>>())
    };
    canon(a) == canon(b)
}

/// A C translation unit using the headers: each PFN type is initialised with its function,
/// which makes the compiler check prototype and pointer type against each other.
fn c_source(mode: &str) -> String {
    let mut s = String::new();
    s.push_str(mode);
    s.push_str(
        "#include <GL/gl.h>\n#include <GL/glext.h>\n#include <GL/glu.h>\n#include <GL/osmesa.h>\n\
         /* Including twice, or Mesa-style names of the guards, must be harmless. */\n\
         #include <GL/gl.h>\n#include <GL/glu.h>\n#include <GL/osmesa.h>\n\
         #if !defined(__gl_h_) || !defined(__glu_h__) || !defined(OSMESA_H) || !defined(__gl_glext_h_)\n\
         #error include guards differ from those of Mesa\n#endif\n",
    );
    let legacy = mode.contains("GL_GLEXT_LEGACY");
    let protos = mode.contains("GL_GLEXT_PROTOTYPES");
    if protos && !legacy {
        let fns = our_functions(HEADERS);
        let ext_text = read_ours("glext.h");
        let comp_only = feature_block(&ext_text, "GL_ARB_texture_compression").unwrap_or("");
        let comp_pfns: BTreeSet<String> = parse(comp_only)
            .pointer_types
            .into_iter()
            .map(|(n, _)| n)
            .collect();
        for h in HEADERS {
            for (n, _) in parse(&read_ours(h)).pointer_types {
                if comp_pfns.contains(&n) {
                    continue;
                }
                let Some(base) = n.strip_prefix("PFN").and_then(|b| b.strip_suffix("PROC")) else {
                    continue;
                };
                if let Some(f) = fns.keys().find(|f| f.to_ascii_uppercase() == base) {
                    s.push_str(&format!("{n} swgl_check_{f} = {f};\n"));
                }
            }
        }
    }
    s.push_str(
        "int swgl_header_check(void);\n\
         int swgl_header_check(void)\n{\n\
         \x20   GLint n = 0;\n\
         \x20   GLUquadric *q = 0;\n\
         \x20   OSMesaContext c = 0;\n\
         \x20   GLintptr off = 0; GLsizeiptr size = 0; GLchar ch = 'a'; uint32_t u32 = 0;\n\
         \x20   (void)q; (void)c; (void)off; (void)size; (void)ch; (void)u32;\n\
         \x20   glGetIntegerv(GL_MAX_TEXTURE_SIZE, &n);\n\
         \x20   glActiveTextureARB(GL_TEXTURE1_ARB);\n\
         \x20   glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 1, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, 0);\n\
         \x20   gluPerspective(45.0, 1.0, 0.1, 10.0);\n\
         \x20   return n + OSMESA_RGBA + GLU_FILL + GL_ZERO;\n}\n",
    );
    s
}

fn compiler_available(cmd: &str) -> bool {
    Command::new(cmd)
        .arg("--version")
        .output()
        .map(|o| o.status.success())
        .unwrap_or(false)
}

#[test]
fn headers_compile_as_c_and_cxx() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("headers-compile");
    std::fs::create_dir_all(&dir).expect("create temp dir");
    let modes = [
        ("plain", ""),
        ("protos", "#define GL_GLEXT_PROTOTYPES 1\n"),
        ("legacy", "#define GL_GLEXT_LEGACY 1\n#include <stdint.h>\n"),
    ];
    let mut compilers = vec![("cc", vec!["-x", "c", "-std=c99"])];
    if compiler_available("c++") {
        compilers.push(("c++", vec!["-x", "c++", "-std=c++98"]));
    } else {
        eprintln!("note: no c++ compiler; headers not compiled as C++");
    }
    assert!(
        compiler_available("cc"),
        "a C compiler `cc` is needed for this test"
    );
    let mut failures = Vec::new();
    for (mode, prefix) in modes {
        let src = dir.join(format!("{mode}.c"));
        std::fs::write(&src, c_source(prefix)).expect("write C source");
        for (cc, lang) in &compilers {
            let obj = dir.join(format!("{mode}-{cc}.o"));
            let out = Command::new(cc)
                .args(lang)
                .args(["-Wall", "-Wextra", "-pedantic", "-Werror", "-c"])
                .arg("-I")
                .arg(ours_dir())
                .arg(&src)
                .arg("-o")
                .arg(&obj)
                .output()
                .expect("run compiler");
            if !out.status.success() {
                failures.push(format!(
                    "{cc} {mode} ({}):\n{}",
                    src.display(),
                    String::from_utf8_lossy(&out.stderr)
                ));
            }
        }
    }
    assert!(
        failures.is_empty(),
        "headers do not compile:\n{}",
        failures.join("\n")
    );
}

/// A loader header in the style glad generates: its own include guard
/// `__gl_h_`, the GL types, `APIENTRY`/`APIENTRYP`/`GLAPI`, but no
/// `GLAPIENTRY` / `GLAPIENTRYP`.
const GLAD_LIKE: &str = r#"
#ifndef __glad_like_h_
#define __glad_like_h_
#ifdef __gl_h_
#error OpenGL header already included
#endif
#define __gl_h_
#ifndef APIENTRY
#define APIENTRY
#endif
#ifndef APIENTRYP
#define APIENTRYP APIENTRY *
#endif
#ifndef GLAPI
#define GLAPI extern
#endif
typedef unsigned int GLenum;
typedef unsigned char GLboolean;
typedef unsigned int GLbitfield;
typedef void GLvoid;
typedef signed char GLbyte;
typedef short GLshort;
typedef int GLint;
typedef int GLsizei;
typedef unsigned char GLubyte;
typedef unsigned short GLushort;
typedef unsigned int GLuint;
typedef float GLfloat;
typedef float GLclampf;
typedef double GLdouble;
typedef double GLclampd;
#define GL_FALSE 0
#define GL_TRUE 1
#define GL_RGBA 0x1908
#define GL_UNSIGNED_BYTE 0x1401
typedef void (APIENTRYP PFNGLCLEARPROC)(GLbitfield mask);
GLAPI PFNGLCLEARPROC glad_glClear;
#define glClear glad_glClear
#endif
"#;

#[test]
fn headers_compile_after_another_loaders_gl_h() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("headers-after-loader");
    std::fs::create_dir_all(&dir).expect("create temp dir");
    std::fs::write(dir.join("glad_like.h"), GLAD_LIKE).expect("write loader header");
    // GLUT too: freeglut.h (with glut.h) after the loader's gl.h.
    let body = "#include <GL/freeglut.h>\n\
                int main(void) { GLUquadric *q = gluNewQuadric(); OSMesaContext c = OSMesaGetCurrentContext(); void (*init)(int *, char **) = glutInit; void *font = GLUT_BITMAP_8_BY_13; (void)c; (void)init; (void)font; gluDeleteQuadric(q); return GLU_TRUE + OSMESA_RGBA + GLUT_RGBA + GLUT_ACTION_CONTINUE_EXECUTION; }\n";
    let mut cases = vec![("glad", format!("#include \"glad_like.h\"\n#include <GL/glu.h>\n#include <GL/osmesa.h>\n{body}"))];
    // Each GLUT header alone (it brings gl.h and glu.h itself).
    for h in ["glut.h", "freeglut.h", "freeglut_std.h", "freeglut_ext.h"] {
        cases.push(("alone", format!("#include <GL/{h}>\nint main(void) {{ glutInitDisplayMode(GLUT_RGB | GLUT_DEPTH); glClear(GL_COLOR_BUFFER_BIT); gluOrtho2D(0, 1, 0, 1); return 0; }}\n")));
    }
    if Path::new("/usr/include/GL/gl.h").is_file() {
        cases.push((
            "mesa",
            // Mesa's gl.h (OpenGL 1.3) includes <GL/glext.h> itself, ours by
            // the -I order, which then brings the 1.4 and 1.5 declarations.
            format!(
                "#define GL_GLEXT_PROTOTYPES 1\n#include </usr/include/GL/gl.h>\n#include <GL/glu.h>\n#include <GL/glext.h>\n#include <GL/osmesa.h>\n\
                 void use15(void);\nvoid use15(void) {{ GLsizeiptr n = 4; glBufferData(GL_ARRAY_BUFFER, n, 0, GL_STATIC_DRAW); glWindowPos2i(0, 0); }}\n{body}"
            ),
        ));
    } else {
        eprintln!("note: no Mesa gl.h; headers not compiled after it");
    }
    if Path::new("/usr/include/GL/glew.h").is_file() {
        cases.push(("glew", format!("#include <GL/glew.h>\n#include <GL/glu.h>\n#include <GL/osmesa.h>\n{body}")));
    } else {
        eprintln!("note: no GLEW header (libglew-dev); headers not compiled after it");
    }
    let mut failures = Vec::new();
    for (k, (name, src_text)) in cases.into_iter().enumerate() {
        let name = format!("{name}{k}");
        let src = dir.join(format!("{name}.c"));
        std::fs::write(&src, src_text).expect("write C source");
        let out = Command::new("cc")
            .args(["-x", "c", "-std=c99", "-Wall", "-Werror", "-c"])
            .arg("-I")
            .arg(&dir)
            .arg("-I")
            .arg(ours_dir())
            .arg(&src)
            .arg("-o")
            .arg(dir.join(format!("{name}.o")))
            .output()
            .expect("run compiler");
        if !out.status.success() {
            failures.push(format!("after {name}'s gl.h:\n{}", String::from_utf8_lossy(&out.stderr)));
        }
    }
    assert!(failures.is_empty(), "headers do not stand alone:\n{}", failures.join("\n"));
}
