//! Drop-in use in place of Mesa: programs built against Mesa's and freeglut's
//! headers and libraries (`-lOSMesa -lGLU -lGL`, `-lglut -lGLU -lGL`) run on
//! swgl without a rebuild, through the library names `tools/dropin.sh` makes
//! (`LD_LIBRARY_PATH=DIR`), and a build through its pkg-config files links
//! swgl.
//!
//! * The OSMesa program runs once on Mesa (softpipe) and once on swgl: the
//!   renderer strings tell which library ran, and the images agree (a lit
//!   sphere, a smooth triangle, a textured quad; edge pixels may differ).
//!   Not llvmpipe: its bilinear magnification differs from softpipe's (and
//!   swgl's) by up to 36 levels on 5% of this image.
//! * The GLUT program (headless under swgl) built against freeglut and the
//!   same source built against swgl's headers give the same frame and the
//!   same printed metrics: the font handles of a freeglut-built program
//!   (copy-relocated data symbols) work.
//!
//! Needs a C compiler and Mesa's and freeglut's development packages
//! (libosmesa6-dev, libglu1-mesa-dev, libglut-dev), as `.ci/run` installs.
//! Run with `cargo test --release --test dropin`.

#[path = "support/cprog.rs"]
mod cprog;
use cprog::{root, run, swgl_lib};
use std::path::{Path, PathBuf};
use std::process::Command;

/// Makes the drop-in directory with tools/dropin.sh, for this build's library.
fn dropin_dir(work: &Path) -> PathBuf {
    let dir = work.join("lib");
    run(Command::new(root().join("tools/dropin.sh")).arg(&dir).arg(swgl_lib()), "tools/dropin.sh");
    for name in ["libGL.so.1", "libGLU.so.1", "libglut.so.3", "libglut.so.3.12", "libOSMesa.so.8", "libOpenGL.so.0"] {
        assert!(dir.join(name).exists(), "{name} missing from {}", dir.display());
    }
    dir
}

fn work_dir(name: &str) -> PathBuf {
    cprog::work_dir(&format!("dropin-test/{name}"))
}

/// Reads the P7 RGBA image the OSMesa program writes.
fn read_pam(path: &Path) -> (usize, usize, Vec<u8>) {
    let data = std::fs::read(path).unwrap();
    let end = data.windows(7).position(|w| w == b"ENDHDR\n").expect("PAM header") + 7;
    let head = String::from_utf8_lossy(&data[..end]);
    let field = |k: &str| -> usize { head.lines().find_map(|l| l.strip_prefix(k)).unwrap().trim().parse().unwrap() };
    (field("WIDTH "), field("HEIGHT "), data[end..].to_vec())
}

#[test]
fn an_osmesa_program_built_against_mesa_runs_on_swgl() {
    let work = work_dir("osmesa");
    let lib = dropin_dir(&work);
    let exe = work.join("osmesa_prog");
    // Mesa's headers and libraries only: no -I of swgl's.
    run(
        Command::new("cc").arg(root().join("tests/dropin/osmesa_prog.c")).arg("-o").arg(&exe).args(["-lOSMesa", "-lGLU", "-lGL", "-lm"]),
        "cc against Mesa (apt-get install libosmesa6-dev libglu1-mesa-dev)",
    );
    let mesa_out = run(
        Command::new(&exe).arg(work.join("mesa.pam")).env("LD_LIBRARY_PATH", "").env("GALLIUM_DRIVER", "softpipe"),
        "the program on Mesa",
    );
    let swgl_out = run(Command::new(&exe).arg(work.join("swgl.pam")).env("LD_LIBRARY_PATH", &lib), "the program on swgl");
    assert!(!mesa_out.contains("swgl") && mesa_out.contains("renderer:"), "Mesa run: {mesa_out}");
    assert!(swgl_out.contains("renderer: swgl"), "the drop-in run did not use swgl:\n{swgl_out}");
    assert!(swgl_out.contains("error: 0x0"), "{swgl_out}");
    let (w, h, mesa) = read_pam(&work.join("mesa.pam"));
    let (w2, h2, swgl) = read_pam(&work.join("swgl.pam"));
    assert_eq!((w, h, w * h * 4), (w2, h2, swgl.len()));
    let off = mesa.chunks(4).zip(swgl.chunks(4)).filter(|(a, b)| a.iter().zip(b.iter()).any(|(x, y)| x.abs_diff(*y) > 12)).count();
    eprintln!("dropin osmesa: {off} of {} pixels differ by more than 12", w * h);
    assert!(off <= w * h / 100, "{off} pixels differ from Mesa's by more than 12 (images in {})", work.display());
}

#[test]
fn a_glut_program_built_against_freeglut_runs_on_swgl_as_if_built_against_it() {
    let work = work_dir("glut");
    let lib = dropin_dir(&work);
    let src = root().join("tests/dropin/glut_prog.c");
    let built_mesa = work.join("glut_mesa");
    let built_swgl = work.join("glut_swgl");
    run(
        Command::new("cc").arg(&src).arg("-o").arg(&built_mesa).args(["-lglut", "-lGLU", "-lGL", "-lm"]),
        "cc against freeglut and Mesa (apt-get install libglut-dev libglu1-mesa-dev)",
    );
    let swgl_dir = swgl_lib().parent().unwrap().to_path_buf();
    cprog::build_against_swgl("tests/dropin/glut_prog.c", &built_swgl);
    let a = run(Command::new(&built_mesa).env("LD_LIBRARY_PATH", &lib).env("SWGL_OUTPUT", work.join("mesa-built.png")), "the freeglut-built program on swgl");
    let b = run(Command::new(&built_swgl).env("LD_LIBRARY_PATH", &swgl_dir).env("SWGL_OUTPUT", work.join("swgl-built.png")), "the swgl-built program");
    assert!(a.contains("renderer: swgl"), "the drop-in run did not use swgl:\n{a}");
    assert_eq!(a, b, "the two builds print different things");
    assert!(a.contains("error: 0x0"), "{a}");
    let ia = image::open(work.join("mesa-built.png")).expect("frame of the freeglut-built program").to_rgba8();
    let ib = image::open(work.join("swgl-built.png")).expect("frame of the swgl-built program").to_rgba8();
    assert_eq!(ia.dimensions(), (128, 128));
    assert!(ia == ib, "the two builds' frames differ ({})", work.display());
    // The text is there: white pixels in the top rows.
    let white = ia.pixels().take(128 * 24).filter(|p| p.0[..3] == [255, 255, 255]).count();
    assert!(white > 20, "no bitmap text drawn ({white} white pixels)");
}

#[test]
fn pkg_config_files_link_swgl() {
    let work = work_dir("pkgconfig");
    let lib = dropin_dir(&work);
    let pc = lib.join("pkgconfig");
    for name in ["swgl", "gl", "glu", "glut", "osmesa"] {
        let text = std::fs::read_to_string(pc.join(format!("{name}.pc"))).unwrap();
        assert!(text.contains(&format!("-I${{includedir}}")) && text.contains(&format!("libdir={}", lib.display())), "{name}.pc:\n{text}");
    }
    // Build the OSMesa program with the flags gl.pc, glu.pc and osmesa.pc
    // give (as `pkg-config --cflags --libs osmesa glu gl` would): it then
    // runs on swgl with no LD_LIBRARY_PATH (the rpath).
    let flags: Vec<String> = ["osmesa", "glu", "gl"]
        .iter()
        .flat_map(|n| {
            let text = std::fs::read_to_string(pc.join(format!("{n}.pc"))).unwrap();
            let var = |k: &str| text.lines().find_map(|l| l.strip_prefix(&format!("{k}="))).unwrap().to_string();
            let (prefix, libdir) = (var("prefix"), var("libdir"));
            let expand = |s: &str| s.replace("${includedir}", &format!("{prefix}/include")).replace("${prefix}", &prefix).replace("${libdir}", &libdir);
            let mut v = Vec::new();
            for key in ["Cflags: ", "Libs: "] {
                let line = text.lines().find_map(|l| l.strip_prefix(key)).unwrap();
                v.extend(line.split_whitespace().map(|w| expand(w)));
            }
            v
        })
        .collect();
    let exe = work.join("osmesa_pc");
    run(Command::new("cc").arg(root().join("tests/dropin/osmesa_prog.c")).arg("-o").arg(&exe).args(&flags).arg("-lm"), "cc with the pkg-config flags");
    let out = run(Command::new(&exe).arg(work.join("pc.pam")).env("LD_LIBRARY_PATH", ""), "the pkg-config-built program");
    assert!(out.contains("renderer: swgl"), "{out}");
}
