//! swgl's GLU against call traces recorded from Mesa's GLU.
//!
//! `tests/data/glu/trace_mesa.c` links Mesa's libGLU, interposes the gl*
//! functions it calls and logs every call; `tests/data/glu/regen.sh`
//! rebuilds the `*.trace` files. Each trace case starts with a `case` line
//! naming the call and its parameters; this test replays the same call on
//! swgl's GLU with a recording [`GlSink`] and compares call by call, floats
//! within 1e-5 relative (1e-6 absolute near zero).

#[path = "support/osmesa.rs"]
mod osmesa_shim;
use std::cell::RefCell;
use std::fmt;
use std::path::PathBuf;
use std::rc::Rc;

use swgl::glu::{self, GlSink, Quadric};

#[derive(Clone, Debug, PartialEq)]
enum Call {
    Begin(u32),
    End,
    Vertex([f32; 3]),
    Normal([f32; 3]),
    TexCoord([f32; 2]),
    /// glMultMatrixd.
    Matrix([f64; 16]),
    /// glMultMatrixf.
    MatrixF([f32; 16]),
    Ortho([f64; 6]),
    Translate([f64; 3]),
    /// The quadric error callback.
    Error(u32),
}

impl fmt::Display for Call {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Call::Begin(m) => write!(f, "Begin {m}"),
            Call::End => write!(f, "End"),
            Call::Vertex(v) => write!(f, "Vertex3f {:e} {:e} {:e}", v[0], v[1], v[2]),
            Call::Normal(v) => write!(f, "Normal3f {:e} {:e} {:e}", v[0], v[1], v[2]),
            Call::TexCoord(v) => write!(f, "TexCoord2f {:e} {:e}", v[0], v[1]),
            Call::Matrix(m) => write!(f, "MultMatrixd {m:?}"),
            Call::MatrixF(m) => write!(f, "MultMatrixf {m:?}"),
            Call::Ortho(m) => write!(f, "Ortho {m:?}"),
            Call::Translate(m) => write!(f, "Translated {m:?}"),
            Call::Error(e) => write!(f, "error {e}"),
        }
    }
}

type Log = Rc<RefCell<Vec<Call>>>;

/// A GlSink that records every call.
struct Recorder(Log);

impl GlSink for Recorder {
    fn begin(&mut self, mode: u32) {
        self.0.borrow_mut().push(Call::Begin(mode));
    }
    fn end(&mut self) {
        self.0.borrow_mut().push(Call::End);
    }
    fn vertex3f(&mut self, x: f32, y: f32, z: f32) {
        self.0.borrow_mut().push(Call::Vertex([x, y, z]));
    }
    fn normal3f(&mut self, x: f32, y: f32, z: f32) {
        self.0.borrow_mut().push(Call::Normal([x, y, z]));
    }
    fn tex_coord2f(&mut self, s: f32, t: f32) {
        self.0.borrow_mut().push(Call::TexCoord([s, t]));
    }
    fn mult_matrixd(&mut self, m: &[f64; 16]) {
        self.0.borrow_mut().push(Call::Matrix(*m));
    }
    fn mult_matrixf(&mut self, m: &[f32; 16]) {
        self.0.borrow_mut().push(Call::MatrixF(*m));
    }
    fn ortho(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) {
        self.0.borrow_mut().push(Call::Ortho([l, r, b, t, n, f]));
    }
    fn translated(&mut self, x: f64, y: f64, z: f64) {
        self.0.borrow_mut().push(Call::Translate([x, y, z]));
    }
}

fn data_path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/glu").join(name)
}

fn nums<T: std::str::FromStr>(words: &[&str]) -> Vec<T>
where
    T::Err: fmt::Debug,
{
    words.iter().map(|w| w.parse::<T>().expect("number")).collect()
}

fn parse_call(line: &str) -> Call {
    let w: Vec<&str> = line.split_whitespace().collect();
    let (name, args) = (w[0], &w[1..]);
    let f32s = || nums::<f32>(args);
    let f64s = || nums::<f64>(args);
    match name {
        "Begin" => Call::Begin(args[0].parse().unwrap()),
        "End" => Call::End,
        "Vertex3f" => Call::Vertex(f32s().try_into().unwrap()),
        "Normal3f" => Call::Normal(f32s().try_into().unwrap()),
        "TexCoord2f" => Call::TexCoord(f32s().try_into().unwrap()),
        "MultMatrixd" => Call::Matrix(f64s().try_into().unwrap()),
        "MultMatrixf" => Call::MatrixF(f32s().try_into().unwrap()),
        "Ortho" => Call::Ortho(f64s().try_into().unwrap()),
        "Translated" => Call::Translate(f64s().try_into().unwrap()),
        "error" => Call::Error(args[0].parse().unwrap()),
        _ => panic!("unknown trace line {line:?}"),
    }
}

/// One case: its header and Mesa's calls.
struct Case {
    header: String,
    calls: Vec<Call>,
}

fn load(name: &str) -> Vec<Case> {
    let text = std::fs::read_to_string(data_path(name)).expect("trace file");
    let mut cases: Vec<Case> = Vec::new();
    for line in text.lines() {
        if line.starts_with("case ") {
            cases.push(Case { header: line.to_string(), calls: Vec::new() });
        } else if !line.is_empty() {
            cases.last_mut().expect("case header first").calls.push(parse_call(line));
        }
    }
    cases
}

fn close64(a: f64, b: f64) -> bool {
    a == b || (a - b).abs() <= 1e-5 * a.abs().max(b.abs()) || (a - b).abs() <= 1e-6
}

fn close(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| close64(*x, *y))
}

fn wide(v: &[f32]) -> Vec<f64> {
    v.iter().map(|&x| f64::from(x)).collect()
}

fn calls_match(a: &Call, b: &Call) -> bool {
    use Call::*;
    match (a, b) {
        (Vertex(x), Vertex(y)) | (Normal(x), Normal(y)) => close(&wide(x), &wide(y)),
        (TexCoord(x), TexCoord(y)) => close(&wide(x), &wide(y)),
        (Matrix(x), Matrix(y)) => close(x, y),
        (MatrixF(x), MatrixF(y)) => close(&wide(x), &wide(y)),
        (Ortho(x), Ortho(y)) => close(x, y),
        (Translate(x), Translate(y)) => close(x, y),
        _ => a == b,
    }
}

/// Totals over a family, for the summary line.
#[derive(Default)]
struct Stats {
    cases: usize,
    calls: usize,
    exact: usize,
    failures: Vec<String>,
}

impl Stats {
    fn check(&mut self, case: &Case, got: &[Call]) {
        self.cases += 1;
        self.calls += case.calls.len();
        self.exact += case.calls.iter().zip(got).filter(|(a, b)| a == b).count();
        let n = case.calls.len().max(got.len());
        for k in 0..n {
            let (want, have) = (case.calls.get(k), got.get(k));
            let ok = matches!((want, have), (Some(w), Some(h)) if calls_match(w, h));
            if !ok {
                let show = |c: Option<&Call>| c.map_or("<none>".to_string(), |c| c.to_string());
                let ctx = if k > 0 { show(case.calls.get(k - 1)) } else { "-".into() };
                self.failures.push(format!(
                    "{}\n  call {k} of {} (mesa) / {} (swgl), after {ctx}\n  mesa: {}\n  swgl: {}",
                    case.header,
                    case.calls.len(),
                    got.len(),
                    show(want),
                    show(have)
                ));
                return;
            }
        }
    }

    fn finish(self, family: &str) {
        eprintln!(
            "{family}: {} cases, {} calls, {} bit-identical, {} failing cases",
            self.cases,
            self.calls,
            self.exact,
            self.failures.len()
        );
        if !self.failures.is_empty() {
            let shown: Vec<&String> = self.failures.iter().take(8).collect();
            panic!(
                "{family}: {} of {} cases differ from Mesa; first ones:\n{}",
                self.failures.len(),
                self.cases,
                shown.iter().map(|s| s.as_str()).collect::<Vec<_>>().join("\n")
            );
        }
    }
}

fn quadric_with_log(log: &Log) -> Quadric {
    let mut q = Quadric::new();
    let l = log.clone();
    q.set_callback(glu::GLU_ERROR, Some(Box::new(move |e| l.borrow_mut().push(Call::Error(e)))));
    q
}

fn replay_quadric(header: &str) -> Vec<Call> {
    let w: Vec<&str> = header.split_whitespace().collect();
    let kind = w[1];
    let state: Vec<u32> = nums(&w[2..6]);
    let p: Vec<f64> = nums(&w[6..]);
    let log: Log = Rc::default();
    let mut q = quadric_with_log(&log);
    q.set_draw_style_raw(state[0]);
    q.set_normals_raw(state[1]);
    q.set_orientation_raw(state[2]);
    q.set_texture(state[3] != 0);
    let mut gl = Recorder(log.clone());
    match kind {
        "sphere" => q.sphere(&mut gl, p[0], p[1] as i32, p[2] as i32),
        "cylinder" => q.cylinder(&mut gl, p[0], p[1], p[2], p[3] as i32, p[4] as i32),
        "disk" => q.disk(&mut gl, p[0], p[1], p[2] as i32, p[3] as i32),
        "partialdisk" => q.partial_disk(&mut gl, p[0], p[1], p[2] as i32, p[3] as i32, p[4], p[5]),
        _ => panic!("unknown quadric {kind}"),
    }
    drop(q);
    let calls = log.borrow().clone();
    calls
}

fn quadric_family(name: &str) {
    let mut stats = Stats::default();
    for case in load(&format!("{name}.trace")) {
        let got = replay_quadric(&case.header);
        stats.check(&case, &got);
    }
    stats.finish(name);
}

#[test]
fn sphere_matches_mesa() {
    quadric_family("sphere");
}

#[test]
fn cylinder_matches_mesa() {
    quadric_family("cylinder");
}

#[test]
fn disk_matches_mesa() {
    quadric_family("disk");
}

#[test]
fn partial_disk_matches_mesa() {
    quadric_family("partialdisk");
}

/// Slices and stacks above Mesa's cap of 239; loops are not capped.
#[test]
fn division_caps_match_mesa() {
    quadric_family("clamp");
}

#[test]
fn matrices_match_mesa() {
    let mut stats = Stats::default();
    for case in load("matrix.trace") {
        let w: Vec<&str> = case.header.split_whitespace().collect();
        let p: Vec<f64> = nums(&w[2..]);
        let log: Log = Rc::default();
        let mut gl = Recorder(log.clone());
        match w[1] {
            "perspective" => glu::perspective(&mut gl, p[0], p[1], p[2], p[3]),
            "lookat" => glu::look_at(&mut gl, [p[0], p[1], p[2]], [p[3], p[4], p[5]], [p[6], p[7], p[8]]),
            "ortho2d" => glu::ortho_2d(&mut gl, p[0], p[1], p[2], p[3]),
            other => panic!("unknown matrix case {other}"),
        }
        let got = log.borrow().clone();
        stats.check(&case, &got);
    }
    stats.finish("matrix");
}

#[test]
fn errors_match_mesa() {
    let mut stats = Stats::default();
    let log: Log = Rc::default();
    let mut q = Quadric::new();
    for case in load("errors.trace") {
        log.borrow_mut().clear();
        let w: Vec<&str> = case.header.split_whitespace().collect();
        let arg = || w[2].parse::<u32>().unwrap();
        let mut gl = Recorder(log.clone());
        match w[1] {
            "drawstyle" => {
                q = quadric_with_log(&log);
                q.set_draw_style_raw(arg());
                q.sphere(&mut gl, 1.0, 3, 2);
            }
            "normals" => {
                q.set_normals_raw(arg());
                q.sphere(&mut gl, 1.0, 3, 2);
            }
            "orientation" => {
                q.set_orientation_raw(arg());
                q.sphere(&mut gl, 1.0, 3, 2);
            }
            "callback" => {
                let l = log.clone();
                q.set_callback(arg(), Some(Box::new(move |e| l.borrow_mut().push(Call::Error(e)))));
                q.sphere(&mut gl, 1.0, 3, 2);
            }
            "default_sphere" => {
                q = Quadric::new();
                q.sphere(&mut gl, 1.0, 4, 2);
            }
            "default_cylinder" => q.cylinder(&mut gl, 1.0, 1.0, 1.0, 3, 1),
            "default_disk" => q.disk(&mut gl, 0.0, 1.0, 3, 1),
            "default_invalid" => {
                q.cylinder(&mut gl, -1.0, 1.0, 1.0, 3, 1);
                q.set_draw_style_raw(7);
            }
            other => panic!("unknown error case {other}"),
        }
        let got = log.borrow().clone();
        stats.check(&case, &got);
    }
    stats.finish("errors");
}

#[test]
fn project_unproject_match_mesa() {
    let text = std::fs::read_to_string(data_path("project.trace")).unwrap();
    let mut model = [0.0; 16];
    let mut proj = [0.0; 16];
    let mut vp = [0i32; 4];
    let mut checked = 0;
    for line in text.lines() {
        let w: Vec<&str> = line.split_whitespace().collect();
        match w[0] {
            "case" => {}
            "model" => model = nums::<f64>(&w[1..]).try_into().unwrap(),
            "proj" => proj = nums::<f64>(&w[1..]).try_into().unwrap(),
            "viewport" => vp = nums::<i32>(&w[1..]).try_into().unwrap(),
            "project" | "unproject" => {
                let input: [f64; 3] = nums::<f64>(&w[1..4]).try_into().unwrap();
                let want_ok: u8 = w[5].parse().unwrap();
                let want: Vec<f64> = nums(&w[6..9]);
                let mut out = [0.0; 3];
                let ok = if w[0] == "project" {
                    glu::project(input, &model, &proj, &vp, &mut out)
                } else {
                    glu::unproject(input, &model, &proj, &vp, &mut out)
                };
                assert_eq!(ok, want_ok, "{line}");
                if ok == glu::GL_TRUE {
                    for k in 0..3 {
                        let (a, b) = (out[k], want[k]);
                        assert!((a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1.0), "{line}: got {out:?}");
                    }
                }
                checked += 1;
            }
            other => panic!("unknown project line {other}"),
        }
    }
    assert!(checked > 40, "only {checked} project lines");
}

#[test]
fn strings_match_mesa() {
    let text = std::fs::read_to_string(data_path("strings.trace")).unwrap();
    let mut checked = 0;
    for line in text.lines() {
        let (key, rest) = line.split_once(' ').unwrap();
        match key {
            "errorstring" => {
                let (code, msg) = rest.split_once(' ').unwrap();
                let code: u32 = code.parse().unwrap();
                // Tessellator (100151..) and NURBS (100251..) errors: swgl
                // has neither, so it has no texts for them.
                if (100100..100900).contains(&code) {
                    assert!(glu::error_string(code).is_none());
                    continue;
                }
                let got = glu::error_string(code).unwrap_or_else(|| panic!("no string for {code}"));
                assert_eq!(got.to_str().unwrap(), msg, "code {code}");
                checked += 1;
            }
            "errorstring_null" => assert!(glu::error_string(0xffff_ffff).is_none()),
            "getstring" => {
                let (name, value) = rest.split_once(' ').unwrap();
                let name: u32 = name.parse().unwrap();
                let got = glu::get_string(name).unwrap().to_str().unwrap();
                if name == glu::GLU_VERSION {
                    assert_eq!(got, value);
                } else {
                    // swgl claims no GLU extensions (no NURBS, no tessellator).
                    assert_eq!(got, "");
                }
            }
            "getstring_null" => assert!(glu::get_string(0).is_none()),
            "checkext" => {
                let open = rest.find('[').unwrap();
                let mid = rest.find("] [").unwrap();
                let close = rest.rfind(']').unwrap();
                let name = &rest[open + 1..mid];
                let list = &rest[mid + 3..close];
                let want: u8 = rest[close + 1..].trim().parse().unwrap();
                assert_eq!(
                    glu::check_extension(name.as_bytes(), list.as_bytes()) as u8,
                    want,
                    "[{name}] in [{list}]"
                );
                checked += 1;
            }
            other => panic!("unknown strings line {other}"),
        }
    }
    assert!(checked > 40);
}

/// The C entry points, called directly: NULL safety, error callback
/// delivery without a context, string pointers, and a sphere drawn on an
/// OSMesa context.
mod c_abi {
    #![allow(unsafe_code)]
    use std::ffi::{c_uint, CStr};
    use std::sync::Mutex;
    use swgl::capi::glu::*;
    use swgl::glu;

    /// Errors seen by `record`, in order (the callback is a plain C fn).
    static SEEN: Mutex<Vec<u32>> = Mutex::new(Vec::new());

    extern "C" fn record(e: c_uint) {
        SEEN.lock().unwrap().push(e);
    }

    fn as_glu_fn(f: extern "C" fn(c_uint)) -> GLUfuncptr {
        // SAFETY: C passes GLU callbacks cast to `void (*)(void)`; this is that
        // cast, undone by gluQuadricCallback before the call.
        Some(unsafe { std::mem::transmute::<extern "C" fn(c_uint), unsafe extern "C" fn()>(f) })
    }

    #[test]
    fn quadric_errors_reach_the_c_callback() {
        SEEN.lock().unwrap().clear();
        let q = gluNewQuadric();
        assert!(!q.is_null());
        // SAFETY: `q` is a live quadric from gluNewQuadric; NULL is allowed.
        unsafe {
            gluQuadricCallback(q, glu::GLU_ERROR, as_glu_fn(record));
            gluQuadricDrawStyle(q, 12345);
            gluQuadricNormals(q, glu::GLU_FLAT);
            gluQuadricOrientation(q, 0);
            gluQuadricCallback(q, 7, None);
            gluSphere(q, -1.0, 8, 4);
            gluCylinder(q, 1.0, 1.0, 1.0, 1, 1);
            gluDisk(q, 2.0, 1.0, 8, 1);
            gluPartialDisk(q, 0.0, 1.0, 8, 0, 0.0, 90.0);
            gluSphere(q, 1.0, 8, 4);
            gluQuadricCallback(q, glu::GLU_ERROR, None);
            gluSphere(q, -1.0, 8, 4);
            gluDeleteQuadric(q);
            // NULL handles are ignored.
            gluSphere(std::ptr::null_mut(), 1.0, 8, 4);
            gluQuadricDrawStyle(std::ptr::null_mut(), glu::GLU_LINE);
            gluQuadricCallback(std::ptr::null_mut(), glu::GLU_ERROR, as_glu_fn(record));
            gluDeleteQuadric(std::ptr::null_mut());
        }
        let e = (glu::GLU_INVALID_ENUM, glu::GLU_INVALID_VALUE);
        assert_eq!(*SEEN.lock().unwrap(), vec![e.0, e.0, e.0, e.1, e.1, e.1, e.1]);
    }

    #[test]
    fn strings_and_projection() {
        let s = gluErrorString(0x0501);
        assert!(!s.is_null());
        // SAFETY: gluErrorString returned a static NUL-terminated string.
        assert_eq!(unsafe { CStr::from_ptr(s.cast()) }.to_bytes(), b"invalid value");
        assert!(gluErrorString(42).is_null());
        assert!(gluGetString(0).is_null());
        // SAFETY: static NUL-terminated string.
        assert_eq!(unsafe { CStr::from_ptr(gluGetString(glu::GLU_VERSION).cast()) }.to_bytes(), b"1.3");
        // SAFETY: NUL-terminated literals, or NULL.
        unsafe {
            assert_eq!(gluCheckExtension(c"GL_B".as_ptr().cast(), c"GL_A GL_B".as_ptr().cast()), 1);
            assert_eq!(gluCheckExtension(std::ptr::null(), c"GL_A".as_ptr().cast()), 0);
            assert_eq!(gluCheckExtension(c"GL_A".as_ptr().cast(), std::ptr::null()), 0);
        }
        let m = glu::matrix::IDENTITY;
        let vp = [0, 0, 100, 50];
        let (mut x, mut y, mut z) = (0.0, 0.0, 0.0);
        // SAFETY: valid arrays and outputs, or NULL.
        unsafe {
            assert_eq!(gluProject(0.5, 0.0, 0.0, m.as_ptr(), m.as_ptr(), vp.as_ptr(), &mut x, &mut y, &mut z), 1);
            assert_eq!((x, y, z), (75.0, 25.0, 0.5));
            assert_eq!(gluUnProject(75.0, 25.0, 0.5, m.as_ptr(), m.as_ptr(), vp.as_ptr(), &mut x, &mut y, &mut z), 1);
            assert_eq!((x, y, z), (0.5, 0.0, 0.0));
            let null = std::ptr::null_mut();
            assert_eq!(gluProject(0.0, 0.0, 0.0, std::ptr::null(), m.as_ptr(), vp.as_ptr(), &mut x, &mut y, &mut z), 0);
            assert_eq!(gluUnProject(0.0, 0.0, 0.0, m.as_ptr(), m.as_ptr(), vp.as_ptr(), null, &mut y, &mut z), 0);
        }
    }

    #[test]
    fn sphere_draws_on_a_context() {
        use swgl::capi::osmesa::*;
        use crate::osmesa_shim::{OSMesaDestroyContext, OSMesaMakeCurrent};
        const OSMESA_RGBA: u32 = 0x1908;
        const GL_UNSIGNED_BYTE: u32 = 0x1401;
        let (w, h) = (32usize, 32usize);
        let mut buf = vec![0u8; w * h * 4];
        let ctx = OSMesaCreateContext(OSMESA_RGBA, std::ptr::null_mut());
        assert!(!ctx.is_null());
        assert_eq!(OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, w as i32, h as i32), 1);
        let q = gluNewQuadric();
        // SAFETY: `q` is a live quadric.
        unsafe {
            gluSphere(q, 0.5, 12, 6);
            gluDeleteQuadric(q);
        }
        swgl::capi::gl::glFinish();
        assert_eq!(OSMesaMakeCurrent(std::ptr::null_mut(), std::ptr::null_mut(), 0, 0, 0), 1);
        OSMesaDestroyContext(ctx);
        let at = |x: usize, y: usize| &buf[(y * w + x) * 4..(y * w + x) * 4 + 4];
        assert_eq!(at(16, 16), [255, 255, 255, 255], "centre covered by the sphere");
        assert_eq!(at(1, 1), [0, 0, 0, 0], "corner outside it");
    }
}
