//! C API tests: every `capi-tests/*.c` program is compiled against swgl
//! (`-Iinclude -lswgl`), run, and its framebuffer image and log are compared
//! with the Mesa (softpipe) references in `capi-tests/ref/`.
//!
//! * `cargo test --release --test capi` runs them all against swgl.
//! * `SWGL_CAPI_AGAINST=llvmpipe` (or `softpipe`) builds the same programs
//!   against the system Mesa (`-lOSMesa -lGLU`, system headers) and runs them
//!   with that `GALLIUM_DRIVER`: this calibrates the comparison metric.
//! * `SWGL_CAPI_ONLY=name1,name2` runs only these tests.
//! * `SWGL_CAPI_VERBOSE=1` prints the image statistics of every test (use
//!   with `-- --nocapture`).
//!
//! Every test is run, every failure is reported, then the test fails. For a
//! failing image, `expected`, `actual` and `diff` PNGs are written under
//! `target/capi-out/<mode>/` and their paths printed.
//!
//! The image metric is [`compare_images`]; see `capi-tests/README.md`.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// A pixel is "off" when a channel differs by more than this many levels.
const TOLERANCE: u8 = 12;
/// An image fails when more than this many pixels are bad.
const MAX_BAD_PIXELS: usize = 8;
/// Numeric tokens of a log line match when they differ by at most this
/// (absolute, or relative for numbers larger than 1).
const LOG_FLOAT_TOLERANCE: f64 = 1e-3;
/// Per-program limit on running time.
const RUN_TIMEOUT: Duration = Duration::from_secs(60);
/// At most this many tests run at the same time.
const THREADS: usize = 2;

/// An RGBA8 image, rows top to bottom.
#[derive(Clone, Debug, PartialEq)]
struct Image {
    width: usize,
    height: usize,
    data: Vec<u8>,
}

impl Image {
    fn px(&self, x: usize, y: usize) -> [u8; 4] {
        let i = (y * self.width + x) * 4;
        [
            self.data[i],
            self.data[i + 1],
            self.data[i + 2],
            self.data[i + 3],
        ]
    }

    fn set(&mut self, x: usize, y: usize, p: [u8; 4]) {
        let i = (y * self.width + x) * 4;
        self.data[i..i + 4].copy_from_slice(&p);
    }

    fn load_png(path: &Path) -> Result<Image, String> {
        let img = image::open(path)
            .map_err(|e| format!("cannot read {}: {e}", path.display()))?
            .to_rgba8();
        Ok(Image {
            width: img.width() as usize,
            height: img.height() as usize,
            data: img.into_raw(),
        })
    }

    /// Reads the PAM (P7, RGB_ALPHA, MAXVAL 255) that `common.h` writes.
    fn load_pam(path: &Path) -> Result<Image, String> {
        let bytes =
            std::fs::read(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        let marker = b"ENDHDR\n";
        let end = bytes
            .windows(marker.len())
            .position(|w| w == marker)
            .ok_or_else(|| format!("{}: no PAM header", path.display()))?
            + marker.len();
        let header = String::from_utf8_lossy(&bytes[..end]);
        let (mut width, mut height, mut depth, mut maxval) = (0usize, 0usize, 0usize, 0usize);
        for line in header.lines() {
            let mut it = line.split_whitespace();
            let key = it.next().unwrap_or("");
            let value = it.next().and_then(|v| v.parse().ok()).unwrap_or(0);
            match key {
                "WIDTH" => width = value,
                "HEIGHT" => height = value,
                "DEPTH" => depth = value,
                "MAXVAL" => maxval = value,
                _ => {}
            }
        }
        let len = width * height * 4;
        if depth != 4 || maxval != 255 || bytes.len() < end + len {
            return Err(format!("{}: unsupported or truncated PAM", path.display()));
        }
        Ok(Image {
            width,
            height,
            data: bytes[end..end + len].to_vec(),
        })
    }

    fn save_png(&self, path: &Path) {
        if let Some(img) =
            image::RgbaImage::from_raw(self.width as u32, self.height as u32, self.data.clone())
        {
            if let Err(e) = img.save(path) {
                eprintln!("cannot write {}: {e}", path.display());
            }
        }
    }
}

fn max_channel_diff(a: [u8; 4], b: [u8; 4]) -> u8 {
    (0..4).map(|c| a[c].abs_diff(b[c])).max().unwrap_or(0)
}

/// Does some pixel of `img` in the 3x3 neighbourhood of (x, y) match `p`?
fn neighbour_matches(img: &Image, x: usize, y: usize, p: [u8; 4], tol: u8) -> bool {
    for ny in y.saturating_sub(1)..=(y + 1).min(img.height - 1) {
        for nx in x.saturating_sub(1)..=(x + 1).min(img.width - 1) {
            if max_channel_diff(img.px(nx, ny), p) <= tol {
                return true;
            }
        }
    }
    false
}

/// The result of comparing an image with its reference.
#[derive(Debug)]
struct Comparison {
    /// Pixels off by more than the tolerance with no match next to them.
    bad: usize,
    /// Pixels off by more than the tolerance (bad or not).
    off: usize,
    /// Largest channel difference anywhere.
    max_diff: u8,
    /// Largest channel difference among the pixels that are not off.
    max_within: u8,
    /// Red: bad; yellow: off but matched by a neighbour; grey: the reference.
    diff_image: Image,
}

impl Comparison {
    fn passes(&self) -> bool {
        self.bad <= MAX_BAD_PIXELS
    }
}

/// The metric: a pixel is bad when its largest channel difference exceeds
/// `TOLERANCE` and it is not explained by a one-pixel disagreement about an
/// edge, i.e. when no pixel of the other image within its 3x3 neighbourhood
/// matches it within `TOLERANCE` — checked in both directions (expected
/// pixel against the actual neighbourhood and actual pixel against the
/// expected neighbourhood). The image fails when more than `MAX_BAD_PIXELS`
/// pixels are bad. Sizes must be equal (callers check).
fn compare_images(expected: &Image, actual: &Image) -> Comparison {
    let mut diff_image = expected.clone();
    let (mut bad, mut off, mut max_diff, mut max_within) = (0, 0, 0, 0);
    for y in 0..expected.height {
        for x in 0..expected.width {
            let e = expected.px(x, y);
            let a = actual.px(x, y);
            let d = max_channel_diff(e, a);
            max_diff = max_diff.max(d);
            let grey = ((e[0] as u32 * 3 + e[1] as u32 * 6 + e[2] as u32) / 10 / 3) as u8;
            let mut out = [grey, grey, grey, 255];
            if d <= TOLERANCE {
                max_within = max_within.max(d);
            } else {
                off += 1;
                let explained = neighbour_matches(actual, x, y, e, TOLERANCE)
                    && neighbour_matches(expected, x, y, a, TOLERANCE);
                if explained {
                    out = [255, 255, 0, 255];
                } else {
                    bad += 1;
                    out = [255, 0, 0, 255];
                }
            }
            diff_image.set(x, y, out);
        }
    }
    Comparison {
        bad,
        off,
        max_diff,
        max_within,
        diff_image,
    }
}

/// Compares two logs line by line; numeric tokens with a tolerance.
fn compare_logs(expected: &str, actual: &str) -> Result<(), String> {
    let el: Vec<&str> = expected.lines().collect();
    let al: Vec<&str> = actual.lines().collect();
    let mut msgs = Vec::new();
    for i in 0..el.len().max(al.len()) {
        let e = el.get(i).copied().unwrap_or("<missing line>");
        let a = al.get(i).copied().unwrap_or("<missing line>");
        if !log_lines_match(e, a) {
            msgs.push(format!(
                "  line {}:\n    expected: {e}\n    actual:   {a}",
                i + 1
            ));
            if msgs.len() >= 10 {
                msgs.push("  ...".to_string());
                break;
            }
        }
    }
    if msgs.is_empty() {
        Ok(())
    } else {
        Err(format!("log differs from reference:\n{}", msgs.join("\n")))
    }
}

fn log_lines_match(e: &str, a: &str) -> bool {
    let et: Vec<&str> = e.split_whitespace().collect();
    let at: Vec<&str> = a.split_whitespace().collect();
    et.len() == at.len()
        && et.iter().zip(&at).all(|(x, y)| {
            if x == y {
                return true;
            }
            match (x.parse::<f64>(), y.parse::<f64>()) {
                (Ok(p), Ok(q)) => (p - q).abs() <= LOG_FLOAT_TOLERANCE * p.abs().max(1.0),
                _ => false,
            }
        })
}

/// Tests a Mesa driver itself gets wrong, so they cannot calibrate the
/// metric: (driver, test, reason). Skipped in that mode only.
const KNOWN_MESA_BUGS: &[(&str, &str, &str)] = &[
    ("llvmpipe", "osmesa_formats_rgb", "Mesa 22.3 llvmpipe renders garbage into 3-byte-per-pixel OSMESA_RGB buffers"),
    ("softpipe", "feedback", "Mesa 22.3 softpipe crashes on lit primitives in feedback mode (its reference is llvmpipe's)"),
];

/// Which implementation the programs are built against.
#[derive(Clone, Debug)]
enum Against {
    Swgl { lib_dir: PathBuf },
    Mesa { driver: String },
}

impl Against {
    fn name(&self) -> &str {
        match self {
            Against::Swgl { .. } => "swgl",
            Against::Mesa { driver } => driver,
        }
    }
}

fn manifest_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// `target/<profile>/`: the test executable is `target/<profile>/deps/capi-*`.
fn profile_dir() -> PathBuf {
    let exe = std::env::current_exe().expect("current_exe");
    let deps = exe.parent().expect("exe dir");
    let dir = if deps.file_name().is_some_and(|n| n == "deps") {
        deps.parent().expect("profile dir")
    } else {
        deps
    };
    dir.to_path_buf()
}

/// The directory holding `libswgl.so`. Cargo builds the library with all its
/// crate types (cdylib included) before an integration test into
/// `target/<profile>/deps/`; only `cargo build` also links it into
/// `target/<profile>/`, where it may be older, so `deps/` comes first.
fn swgl_lib_dir() -> Result<PathBuf, String> {
    let profile = profile_dir();
    for dir in [profile.join("deps"), profile.clone()] {
        if dir.join("libswgl.so").is_file() {
            return Ok(dir);
        }
    }
    Err(format!(
        "libswgl.so not found in {} (nor in its deps/)",
        profile.display()
    ))
}

fn against() -> Against {
    match std::env::var("SWGL_CAPI_AGAINST").ok().as_deref() {
        None | Some("") | Some("swgl") => match swgl_lib_dir() {
            Ok(lib_dir) => Against::Swgl { lib_dir },
            Err(e) => panic!("{e}"),
        },
        Some(driver @ ("llvmpipe" | "softpipe")) => Against::Mesa {
            driver: driver.to_string(),
        },
        Some(other) => panic!("SWGL_CAPI_AGAINST={other}: expected swgl, llvmpipe or softpipe"),
    }
}

fn test_names() -> Vec<String> {
    let dir = manifest_dir().join("capi-tests");
    let only: Option<Vec<String>> = std::env::var("SWGL_CAPI_ONLY")
        .ok()
        .filter(|s| !s.is_empty())
        .map(|s| {
            s.split(',')
                .map(|t| t.trim().trim_end_matches(".c").to_string())
                .collect()
        });
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .expect("capi-tests/ exists")
        .filter_map(|e| e.ok())
        .filter_map(|e| {
            let name = e.file_name().to_string_lossy().into_owned();
            name.strip_suffix(".c").map(str::to_string)
        })
        .filter(|n| only.as_ref().map_or(true, |o| o.contains(n)))
        .collect();
    names.sort();
    names
}

/// Runs `cmd` with a time limit; returns (success, stderr+stdout text).
fn run_with_timeout(mut cmd: Command, limit: Duration) -> Result<String, String> {
    let mut child = cmd
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| format!("cannot start {cmd:?}: {e}"))?;
    let start = Instant::now();
    // Drain the pipes on threads so that a chatty child cannot block.
    let mut out = child.stdout.take();
    let mut err = child.stderr.take();
    let t_out = std::thread::spawn(move || {
        let mut s = String::new();
        if let Some(o) = out.as_mut() {
            let _ = std::io::Read::read_to_string(o, &mut s);
        }
        s
    });
    let t_err = std::thread::spawn(move || {
        let mut s = String::new();
        if let Some(e) = err.as_mut() {
            let _ = std::io::Read::read_to_string(e, &mut s);
        }
        s
    });
    let status = loop {
        match child.try_wait() {
            Ok(Some(status)) => break Ok(status),
            Ok(None) if start.elapsed() > limit => {
                let _ = child.kill();
                let _ = child.wait();
                break Err(format!("timed out after {}s", limit.as_secs()));
            }
            Ok(None) => std::thread::sleep(Duration::from_millis(10)),
            Err(e) => break Err(format!("wait failed: {e}")),
        }
    };
    let text = format!(
        "{}{}",
        t_out.join().unwrap_or_default(),
        t_err.join().unwrap_or_default()
    );
    match status {
        Ok(s) if s.success() => Ok(text),
        Ok(s) => Err(format!("{s}\n{text}")),
        Err(e) => Err(format!("{e}\n{text}")),
    }
}

/// A GLUT test (marker "capi-test: glut" in its first lines): on swgl it links
/// libswgl alone (GLUT is part of it, headless); on Mesa, freeglut under Xvfb.
fn uses_glut(src: &Path) -> bool {
    std::fs::read_to_string(src).is_ok_and(|t| t.lines().take(3).any(|l| l.contains("capi-test: glut")))
}

fn verbose() -> bool {
    std::env::var("SWGL_CAPI_VERBOSE").is_ok_and(|v| !v.is_empty() && v != "0")
}

/// Compiles, runs and checks one test; returns the failure messages and,
/// if an image was compared, a line of statistics.
fn run_one(name: &str, against: &Against, out_root: &Path) -> (Vec<String>, Option<String>) {
    let mut stats = None;
    let failures = run_one_inner(name, against, out_root, &mut stats);
    (failures, stats)
}

fn run_one_inner(
    name: &str,
    against: &Against,
    out_root: &Path,
    stats: &mut Option<String>,
) -> Vec<String> {
    let root = manifest_dir();
    let work = out_root.join("build").join(name);
    let _ = std::fs::remove_dir_all(&work);
    if let Err(e) = std::fs::create_dir_all(&work) {
        return vec![format!("cannot create {}: {e}", work.display())];
    }
    let src = root.join("capi-tests").join(format!("{name}.c"));
    let exe = work.join(name);
    let mut cc = Command::new("cc");
    cc.arg("-O1");
    match against {
        Against::Swgl { lib_dir } => {
            cc.arg(format!("-I{}", root.join("include").display()))
                .arg(&src)
                .arg("-o")
                .arg(&exe)
                .arg(format!("-L{}", lib_dir.display()))
                .arg("-lswgl")
                .arg(format!("-Wl,-rpath,{}", lib_dir.display()))
                .arg("-lm");
        }
        Against::Mesa { .. } => {
            cc.arg(&src).arg("-o").arg(&exe);
            if uses_glut(&src) {
                cc.args(["-lglut", "-lGLU", "-lGL", "-lm"]);
            } else {
                cc.args(["-lOSMesa", "-lGLU", "-lm"]);
            }
        }
    }
    if let Err(e) = run_with_timeout(cc, RUN_TIMEOUT) {
        return vec![format!("compile failed: {e}")];
    }
    let out = work.join("out");
    if let Err(e) = std::fs::create_dir_all(&out) {
        return vec![format!("cannot create {}: {e}", out.display())];
    }
    let glut_on_mesa = matches!(against, Against::Mesa { .. }) && uses_glut(&src);
    let mut run = if glut_on_mesa {
        // freeglut needs an X server: Xvfb, with Mesa's software renderer.
        let mut c = Command::new("xvfb-run");
        // DRAW_USE_LLVM=0 as in gen-refs.sh (Mesa 22.3's LLVM vertex path
        // crashes in feedback mode under GLX).
        c.args(["-a", "-s", "-screen 0 1280x1024x24"]).arg(&exe).env("LIBGL_ALWAYS_SOFTWARE", "1").env("DRAW_USE_LLVM", "0");
        c
    } else {
        Command::new(&exe)
    };
    run.arg(&out).current_dir(&work);
    match against {
        Against::Mesa { driver } => {
            run.env("GALLIUM_DRIVER", driver).env("LP_NUM_THREADS", "1");
        }
        // Cargo's LD_LIBRARY_PATH for tests lists target/<profile>/, whose
        // libswgl.so may be older than deps/'s, and it outranks the rpath.
        Against::Swgl { lib_dir } => {
            run.env("LD_LIBRARY_PATH", lib_dir);
        }
    }
    let mut failures = Vec::new();
    if let Err(e) = run_with_timeout(run, RUN_TIMEOUT) {
        failures.push(format!("run failed: {e}"));
    }

    let ref_dir = root.join("capi-tests").join("ref");
    let ref_png = ref_dir.join(format!("{name}.png"));
    let ref_txt = ref_dir.join(format!("{name}.txt"));
    let out_pam = out.join("image.pam");
    let out_txt = out.join("log.txt");

    match (ref_png.is_file(), out_pam.is_file()) {
        (false, false) => {}
        (false, true) => failures.push(format!(
            "no reference image {} (run capi-tests/gen-refs.sh {name})",
            ref_png.display()
        )),
        (true, false) => failures.push("the program wrote no image".to_string()),
        (true, true) => match (Image::load_png(&ref_png), Image::load_pam(&out_pam)) {
            (Ok(expected), Ok(actual)) => {
                if (expected.width, expected.height) != (actual.width, actual.height) {
                    failures.push(format!(
                        "image is {}x{}, reference is {}x{}",
                        actual.width, actual.height, expected.width, expected.height
                    ));
                } else {
                    let cmp = compare_images(&expected, &actual);
                    *stats = Some(format!(
                        "{name}: {} bad, {} off, max diff {} (elsewhere {}), {}x{}",
                        cmp.bad,
                        cmp.off,
                        cmp.max_diff,
                        cmp.max_within,
                        expected.width,
                        expected.height
                    ));
                    if !cmp.passes() || (cmp.bad > 0 && verbose()) {
                        let e = out_root.join(format!("{name}.expected.png"));
                        let a = out_root.join(format!("{name}.actual.png"));
                        let d = out_root.join(format!("{name}.diff.png"));
                        expected.save_png(&e);
                        actual.save_png(&a);
                        cmp.diff_image.save_png(&d);
                        if cmp.passes() {
                            eprintln!(
                                "{name}: passes with {} bad pixels; see {}",
                                cmp.bad,
                                d.display()
                            );
                        } else {
                            failures.push(format!(
                            "image differs: {} bad pixels (limit {MAX_BAD_PIXELS}), {} off by more \
                             than {TOLERANCE}, max channel diff {}\n    expected: {}\n    actual:   {}\n    diff:     {}",
                            cmp.bad,
                            cmp.off,
                            cmp.max_diff,
                            e.display(),
                            a.display(),
                            d.display()
                        ));
                        }
                    }
                }
            }
            (Err(e), _) | (_, Err(e)) => failures.push(e),
        },
    }

    match (
        std::fs::read_to_string(&ref_txt),
        std::fs::read_to_string(&out_txt),
    ) {
        (Err(_), Err(_)) => {}
        (Err(_), Ok(_)) => failures.push(format!(
            "no reference log {} (run capi-tests/gen-refs.sh {name})",
            ref_txt.display()
        )),
        (Ok(_), Err(_)) => failures.push("the program wrote no log".to_string()),
        (Ok(e), Ok(a)) => {
            if let Err(msg) = compare_logs(&e, &a) {
                failures.push(msg);
            }
        }
    }
    failures
}

#[test]
fn capi_tests_match_mesa_references() {
    let against = against();
    let names = test_names();
    assert!(!names.is_empty(), "no capi-tests/*.c matched");
    let out_root = profile_dir()
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_else(profile_dir)
        .join("capi-out")
        .join(against.name());
    std::fs::create_dir_all(&out_root).expect("create target/capi-out");

    let mut names = names;
    if let Against::Mesa { driver } = &against {
        names.retain(|n| {
            match KNOWN_MESA_BUGS
                .iter()
                .find(|(d, t, _)| d == driver && t == n)
            {
                Some((_, _, why)) => {
                    eprintln!("SKIP {n} against {driver}: {why}");
                    false
                }
                None => true,
            }
        });
    }
    let verbose = verbose();
    let next = AtomicUsize::new(0);
    let results: Mutex<Vec<(String, Vec<String>)>> = Mutex::new(Vec::new());
    std::thread::scope(|s| {
        for _ in 0..THREADS.min(names.len()) {
            s.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::SeqCst);
                let Some(name) = names.get(i) else { break };
                let (failures, stats) = run_one(name, &against, &out_root);
                if let (true, Some(line)) = (verbose, stats) {
                    eprintln!("{line}");
                }
                if let Ok(mut r) = results.lock() {
                    r.push((name.clone(), failures));
                }
            });
        }
    });
    let mut results = results.into_inner().unwrap_or_default();
    results.sort();
    let failed: Vec<&(String, Vec<String>)> =
        results.iter().filter(|(_, f)| !f.is_empty()).collect();
    for (name, failures) in &failed {
        eprintln!("FAIL {name} (against {}):", against.name());
        for f in failures.iter() {
            eprintln!("  {f}");
        }
    }
    eprintln!(
        "capi: {} passed, {} failed, against {}",
        results.len() - failed.len(),
        failed.len(),
        against.name()
    );
    if !failed.is_empty() {
        let list: Vec<&str> = failed.iter().map(|(n, _)| n.as_str()).collect();
        panic!("{} C API test(s) failed: {}", failed.len(), list.join(", "));
    }
}

/// Calibration of the metric: deliberately broken versions of references
/// must fail, small noise must pass.
mod metric {
    use super::*;

    fn reference(name: &str) -> Image {
        let path = manifest_dir()
            .join("capi-tests/ref")
            .join(format!("{name}.png"));
        Image::load_png(&path).unwrap_or_else(|e| panic!("{e}"))
    }

    /// References with plenty of geometry near the centre.
    const SAMPLES: &[&str] = &[
        "prim_polygon",
        "prim_triangle_fan",
        "prim_quads",
        "cube_lookat",
        "glu_quadrics",
    ];

    fn samples() -> Vec<(&'static str, Image)> {
        SAMPLES
            .iter()
            .filter(|n| {
                manifest_dir()
                    .join("capi-tests/ref")
                    .join(format!("{n}.png"))
                    .is_file()
            })
            .map(|n| (*n, reference(n)))
            .collect()
    }

    fn shift(img: &Image, dx: isize, dy: isize) -> Image {
        let mut out = img.clone();
        for y in 0..img.height {
            for x in 0..img.width {
                let sx = (x as isize - dx).clamp(0, img.width as isize - 1) as usize;
                let sy = (y as isize - dy).clamp(0, img.height as isize - 1) as usize;
                out.set(x, y, img.px(sx, sy));
            }
        }
        out
    }

    /// Deterministic noise of at most `amp` levels per colour channel.
    fn noise(img: &Image, amp: i32) -> Image {
        let mut out = img.clone();
        let mut seed: u32 = 12345;
        for (i, v) in out.data.iter_mut().enumerate() {
            seed = seed.wrapping_mul(1_103_515_245).wrapping_add(12345);
            if i % 4 == 3 {
                continue;
            }
            let n = ((seed >> 16) % (2 * amp as u32 + 1)) as i32 - amp;
            *v = (*v as i32 + n).clamp(0, 255) as u8;
        }
        out
    }

    /// The centre of the `size`x`size` block (on a 2-pixel grid) holding the
    /// most pixels that differ from the background (pixel (0,0)).
    fn busiest_spot(img: &Image, size: usize) -> (usize, usize) {
        let bg = img.px(0, 0);
        let mut best = (0, (img.width / 2, img.height / 2));
        for cy in (size..img.height - size).step_by(2) {
            for cx in (size..img.width - size).step_by(2) {
                let mut n = 0;
                for y in cy - size / 2..cy - size / 2 + size {
                    for x in cx - size / 2..cx - size / 2 + size {
                        if max_channel_diff(img.px(x, y), bg) > TOLERANCE {
                            n += 1;
                        }
                    }
                }
                if n > best.0 {
                    best = (n, (cx, cy));
                }
            }
        }
        best.1
    }

    /// Moves every colour channel of a `size`x`size` block by `delta` levels.
    fn recolour(img: &Image, cx: usize, cy: usize, size: usize, delta: i32) -> Image {
        let mut out = img.clone();
        for y in cy - size / 2..cy - size / 2 + size {
            for x in cx - size / 2..cx - size / 2 + size {
                let mut p = img.px(x, y);
                for c in p.iter_mut().take(3) {
                    let v = *c as i32;
                    *c = if v + delta > 255 {
                        v - delta
                    } else {
                        v + delta
                    } as u8;
                }
                out.set(x, y, p);
            }
        }
        out
    }

    /// Paints a right triangle with legs `leg` around (cx, cy) with the
    /// background colour (pixel (0,0)): a missing primitive.
    fn drop_triangle(img: &Image, cx: usize, cy: usize, leg: usize) -> Image {
        let mut out = img.clone();
        let bg = img.px(0, 0);
        for j in 0..leg {
            for i in 0..leg - j {
                out.set(cx - leg / 2 + i, cy - leg / 2 + j, bg);
            }
        }
        out
    }

    fn assert_fails(name: &str, what: &str, expected: &Image, broken: &Image) {
        let cmp = compare_images(expected, broken);
        eprintln!("{name}: {what}: {} bad pixels", cmp.bad);
        assert!(
            !cmp.passes(),
            "{name}: {what} passed the metric ({} bad pixels)",
            cmp.bad
        );
    }

    #[test]
    fn identical_and_noise_pass() {
        let s = samples();
        assert!(!s.is_empty(), "no sample references");
        for (name, img) in &s {
            assert!(compare_images(img, img).bad == 0);
            let cmp = compare_images(img, &noise(img, 2));
            eprintln!("{name}: +-2 noise: {} bad, {} off", cmp.bad, cmp.off);
            assert!(
                cmp.passes() && cmp.off == 0,
                "{name}: +-2 noise fails ({} bad)",
                cmp.bad
            );
            let cmp = compare_images(img, &shift(img, 1, 0));
            eprintln!("{name}: shift by 1: {} bad, {} off", cmp.bad, cmp.off);
            assert!(
                cmp.passes(),
                "{name}: shift by 1 pixel should be tolerated ({} bad)",
                cmp.bad
            );
        }
    }

    #[test]
    fn breakages_fail() {
        let s = samples();
        assert!(!s.is_empty(), "no sample references");
        for (name, img) in &s {
            assert_fails(name, "shift right by 2", img, &shift(img, 2, 0));
            assert_fails(name, "shift up by 2", img, &shift(img, 0, -2));
            assert_fails(name, "shift diagonally by 2", img, &shift(img, 2, 2));
            let (cx, cy) = busiest_spot(img, 5);
            assert_fails(
                name,
                "recolour 5x5 by 40",
                img,
                &recolour(img, cx, cy, 5, 40),
            );
            let (cx, cy) = busiest_spot(img, 3);
            assert_fails(
                name,
                "recolour 3x3 by 64",
                img,
                &recolour(img, cx, cy, 3, 64),
            );
            let (cx, cy) = busiest_spot(img, 10);
            assert_fails(
                name,
                "drop a triangle",
                img,
                &drop_triangle(img, cx, cy, 10),
            );
        }
    }

    #[test]
    fn log_comparison() {
        assert!(compare_logs("a: 1.0000 2\nb\n", "a: 1.0004 2\nb\n").is_ok());
        assert!(compare_logs("a: 1.0000\n", "a: 1.0100\n").is_err());
        assert!(compare_logs("a: GL_NO_ERROR\n", "a: GL_INVALID_ENUM\n").is_err());
        assert!(compare_logs("a\nb\n", "a\n").is_err());
    }
}
