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
//! * PyOpenGL (in a virtual environment, from PyPI) with
//!   `PYOPENGL_PLATFORM=osmesa` loads libOSMesa by name: on swgl it renders
//!   what it renders on Mesa.
//! * `tools/install.sh PREFIX` installs the library, the headers and
//!   `swgl.pc`; a program built with swgl.pc's flags runs on swgl.
//!
//! Needs a C compiler, Mesa's and freeglut's development packages
//! (libosmesa6-dev, libglu1-mesa-dev, libglut-dev), python3-venv and PyPI,
//! as `.ci/run` provides.
//! Run with `cargo test --release --test dropin`.

#[path = "support/cprog.rs"]
mod cprog;
use cprog::{profile_dir, root, run, swgl_lib};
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

/// The flags `pkg-config --cflags --libs NAME...` gives, from the .pc files
/// in `dir` (their variables expanded; pkg-config need not be installed).
fn pkg_flags(dir: &Path, names: &[&str]) -> Vec<String> {
    let mut flags = Vec::new();
    for n in names {
        let text = std::fs::read_to_string(dir.join(format!("{n}.pc"))).unwrap_or_else(|e| panic!("{n}.pc in {}: {e}", dir.display()));
        let mut vars: Vec<(String, String)> = Vec::new();
        let expand = |s: &str, vars: &[(String, String)]| vars.iter().fold(s.to_string(), |acc, (k, v)| acc.replace(&format!("${{{k}}}"), v));
        for line in text.lines() {
            if let Some((k, v)) = line.split_once('=').filter(|(k, _)| !k.contains(':') && !k.contains(' ')) {
                let v = expand(v, &vars);
                vars.push((k.to_string(), v));
            }
        }
        for key in ["Cflags: ", "Libs: "] {
            let line = text.lines().find_map(|l| l.strip_prefix(key)).unwrap_or_else(|| panic!("{n}.pc has no {key}"));
            flags.extend(expand(line, &vars).split_whitespace().map(String::from));
        }
    }
    flags
}

#[test]
fn pkg_config_files_link_swgl() {
    let work = work_dir("pkgconfig");
    let lib = dropin_dir(&work);
    // Build the OSMesa program with the flags of the drop-in .pc files (as
    // `pkg-config --cflags --libs osmesa glu gl` would give them): it runs on
    // swgl with no LD_LIBRARY_PATH (their rpath).
    let flags = pkg_flags(&lib.join("pkgconfig"), &["osmesa", "glu", "gl"]);
    assert!(flags.iter().any(|f| f == &format!("-I{}", root().join("include").display())), "{flags:?}");
    let exe = work.join("osmesa_pc");
    run(Command::new("cc").arg(root().join("tests/dropin/osmesa_prog.c")).arg("-o").arg(&exe).args(&flags).arg("-lm"), "cc with the drop-in pkg-config flags");
    let out = run(Command::new(&exe).arg(work.join("pc.pam")).env("LD_LIBRARY_PATH", ""), "the pkg-config-built program");
    assert!(out.contains("renderer: swgl"), "{out}");
}

#[test]
fn install_under_a_prefix_and_build_with_swgl_pc() {
    let work = work_dir("install");
    let prefix = work.join("prefix");
    run(Command::new(root().join("tools/install.sh")).arg(&prefix).arg(swgl_lib()), "tools/install.sh");
    for f in ["lib/libswgl.so", "include/GL/gl.h", "include/GL/glut.h", "lib/pkgconfig/swgl.pc", "lib/swgl/libGL.so.1", "lib/swgl/libOSMesa.so.8"] {
        assert!(prefix.join(f).exists(), "{f} not installed");
    }
    // `cc prog.c $(pkg-config --cflags --libs swgl)`: the installed headers and library.
    let flags = pkg_flags(&prefix.join("lib/pkgconfig"), &["swgl"]);
    assert!(flags.iter().any(|f| f == &format!("-I{}", prefix.join("include").display())), "{flags:?}");
    let exe = work.join("osmesa_installed");
    run(Command::new("cc").arg(root().join("tests/dropin/osmesa_prog.c")).arg("-o").arg(&exe).args(&flags), "cc with swgl.pc's flags");
    let out = run(Command::new(&exe).arg(work.join("installed.pam")).env("LD_LIBRARY_PATH", ""), "the program built against the installed swgl");
    assert!(out.contains("renderer: swgl"), "{out}");
}

/// A virtual environment with PyOpenGL (made once per target directory).
fn pyopengl_venv() -> PathBuf {
    let venv = profile_dir().join("dropin-pyvenv");
    let python = venv.join("bin/python");
    let ok = |p: &Path| Command::new(p).args(["-c", "import OpenGL"]).output().is_ok_and(|o| o.status.success());
    if !ok(&python) {
        let _ = std::fs::remove_dir_all(&venv);
        run(Command::new("python3").args(["-m", "venv"]).arg(&venv), "python3 -m venv (apt-get install python3-venv)");
        run(Command::new(venv.join("bin/pip")).args(["install", "-q", "PyOpenGL"]), "pip install PyOpenGL");
    }
    python
}

#[test]
fn pyopengl_loads_swgl_as_libosmesa() {
    let work = work_dir("pyopengl");
    let lib = dropin_dir(&work);
    let python = pyopengl_venv();
    let script = root().join("tests/dropin/pyopengl_osmesa.py");
    let mesa = run(Command::new(&python).arg(&script).env("PYOPENGL_PLATFORM", "osmesa").env("GALLIUM_DRIVER", "softpipe").env("LD_LIBRARY_PATH", ""), "PyOpenGL on Mesa");
    let swgl = run(Command::new(&python).arg(&script).env("PYOPENGL_PLATFORM", "osmesa").env("LD_LIBRARY_PATH", &lib), "PyOpenGL on swgl");
    assert!(swgl.contains("renderer: swgl"), "PyOpenGL did not load swgl:\n{swgl}");
    assert!(!mesa.contains("renderer: swgl"), "{mesa}");
    let tail = |s: &str| s.lines().skip(1).collect::<Vec<_>>().join("\n");
    assert_eq!(tail(&swgl), tail(&mesa), "PyOpenGL's pixels on swgl and on Mesa differ");
}
