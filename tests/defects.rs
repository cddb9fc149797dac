//! Regression tests of the defects issue 12 lists under "found when tried as
//! a new user would": an address-space limit during OSMesaMakeCurrent and
//! OSMesaGetDepthBuffer, a GL_POLYGON of millions of vertices, a context
//! still current when its thread ends, a context destroyed while current on
//! another thread, fork(), and glReadPixels(GL_STENCIL_INDEX, GL_BITMAP).
//!
//! The tests that need a process of their own (a resource limit, a fork, a
//! count of live contexts) run this test binary again as a child with
//! `SWGL_DEFECTS_CHILD` naming the part to run.
//!
//! Run with `cargo test --release --test defects`.

#[path = "support/osmesa.rs"]
mod osmesa_shim;
use libc::c_void;
use osmesa_shim::{OSMesaDestroyContext, OSMesaMakeCurrent};
use std::process::Command;
use std::ptr::null_mut;
use std::time::{Duration, Instant};
use swgl::capi::gl::*;
use swgl::capi::gl_tex::{glBindTexture, glGenTextures, glTexImage2D};
use swgl::capi::osmesa::*;
use swgl::enums::*;
use swgl::{Face, PolygonMode, PrimitiveMode, ShadeModel};

const TRUE: u8 = GL_TRUE as u8;
const FALSE: u8 = GL_FALSE as u8;

/// Runs the part `name` of this binary in a child process with `env`, and
/// returns its exit status, stdout and stderr (fails after 60 s).
fn child(name: &str, env: &[(&str, &str)]) -> (i32, String) {
    let exe = std::env::current_exe().unwrap();
    let mut cmd = Command::new(exe);
    cmd.args(["--exact", "child_entry", "--nocapture", "--test-threads=1"]).env("SWGL_DEFECTS_CHILD", name);
    for (k, v) in env {
        cmd.env(k, v);
    }
    let mut p = cmd.stdout(std::process::Stdio::piped()).stderr(std::process::Stdio::piped()).spawn().unwrap();
    let start = Instant::now();
    loop {
        if let Some(status) = p.try_wait().unwrap() {
            let out = p.wait_with_output().unwrap();
            let text = format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
            return (status.code().unwrap_or(-1), text);
        }
        if start.elapsed() > Duration::from_secs(60) {
            let _ = p.kill();
            panic!("child {name} hung (more than 60 s)");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// The entry point of the child processes (does nothing in the parent).
#[test]
fn child_entry() {
    let Ok(part) = std::env::var("SWGL_DEFECTS_CHILD") else { return };
    match part.as_str() {
        "oom" => child_oom(),
        "lifetimes" => child_lifetimes(),
        "fork" => child_fork(),
        other => panic!("unknown child part {other}"),
    }
    println!("CHILD OK {part}");
}

fn run_child(name: &str, env: &[(&str, &str)]) {
    let (code, text) = child(name, env);
    assert!(code == 0 && text.contains(&format!("CHILD OK {name}")), "child {name} failed (status {code}):\n{text}");
}

// ----- address-space limit ---------------------------------------------------

#[test]
fn an_address_space_limit_gives_failures_not_aborts() {
    run_child("oom", &[("SWGL_THREADS", "1")]);
}

/// This process's virtual size in bytes.
fn vm_size() -> u64 {
    let statm = std::fs::read_to_string("/proc/self/statm").unwrap();
    let pages: u64 = statm.split_whitespace().next().unwrap().parse().unwrap();
    pages * 4096
}

fn child_oom() {
    // 480 MB more address space than the process uses now.
    let limit = vm_size() + (480 << 20);
    let r = libc::rlimit { rlim_cur: limit, rlim_max: limit };
    // SAFETY: setrlimit with a valid struct.
    assert_eq!(unsafe { libc::setrlimit(libc::RLIMIT_AS, &r) }, 0);

    let c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, null_mut());
    assert!(!c.is_null());
    let mut small = vec![0u8; 16 * 16 * 4];
    assert_eq!(OSMesaMakeCurrent(c, small.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 16, 16), TRUE);
    glClearColor(0.0, 1.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);

    // 8192 x 8192: the caller's 256 MB buffer fits, the context's planes
    // (colour, depth, stencil: 576 MB) do not.
    let n = 8192usize;
    let mut big: Vec<u8> = Vec::new();
    big.try_reserve_exact(n * n * 4).expect("the caller's buffer fits the limit");
    // SAFETY: capacity reserved above; the bytes are written by swgl before any read.
    unsafe { big.set_len(n * n * 4) };
    assert_eq!(OSMesaMakeCurrent(c, big.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, n as i32, n as i32), FALSE, "an 8192x8192 framebuffer under the limit must be refused");
    // Nothing changed: the small binding is still current and works.
    assert_eq!(OSMesaGetCurrentContext(), c);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    assert_eq!(&small[..4], &[0, 255, 0, 255]);
    assert_eq!(glGetError(), GL_NO_ERROR);
    drop(big);

    // 5600 x 5600: the planes fit (282 MB with the caller's 125 MB), the
    // 125 MB copy OSMesaGetDepthBuffer makes does not.
    let n = 5600usize;
    let mut mid = vec![0u8; n * n * 4];
    assert_eq!(OSMesaMakeCurrent(c, mid.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, n as i32, n as i32), TRUE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    let (mut w, mut h, mut b, mut p) = (-1, -1, -1, 1usize as *mut c_void);
    // SAFETY: every out-pointer is a live local.
    let ok = unsafe { OSMesaGetDepthBuffer(c, &mut w, &mut h, &mut b, &mut p) };
    assert_eq!(ok, FALSE, "the depth copy does not fit the limit");
    assert_eq!((w, h, b, p), (0, 0, 0, null_mut()));
    glFinish();
    assert_eq!(&mid[..4], &[0, 255, 0, 255]);

    // A texture or a buffer object too large for the limit: GL_OUT_OF_MEMORY.
    let mut tex = 0;
    // SAFETY: one name.
    unsafe { glGenTextures(1, &mut tex) };
    glBindTexture(GL_TEXTURE_2D, tex);
    // SAFETY: NULL data: no client memory is read.
    unsafe { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA as i32, 16384, 16384, 0, GL_RGBA, GL_UNSIGNED_BYTE, std::ptr::null()) };
    assert_eq!(glGetError(), GL_OUT_OF_MEMORY);

    // GLU's mipmap builder works on 8 bytes per component: for a 4096 x 4096
    // RGBA image (64 MB) that is 512 MB, beyond the limit: GLU_OUT_OF_MEMORY.
    drop(mid);
    assert_eq!(OSMesaMakeCurrent(c, small.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 16, 16), TRUE);
    let n = 4096usize;
    let image = vec![7u8; n * n * 4];
    // SAFETY: n x n RGBA bytes (rows of 16384 bytes: alignment 4 holds).
    let rc = unsafe { swgl::capi::glu::gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA as i32, n as i32, n as i32, GL_RGBA, GL_UNSIGNED_BYTE, image.as_ptr().cast()) };
    assert_eq!(rc, 100902, "gluBuild2DMipmaps under the limit: GLU_OUT_OF_MEMORY");
    // gluScaleImage into the same size, then a small one that fits: it works.
    let mut out = vec![0u8; n * n * 4];
    // SAFETY: both images n x n RGBA bytes.
    let rc = unsafe { swgl::capi::glu::gluScaleImage(GL_RGBA, n as i32, n as i32, GL_UNSIGNED_BYTE, image.as_ptr().cast(), n as i32, n as i32, GL_UNSIGNED_BYTE, out.as_mut_ptr().cast()) };
    assert_eq!(rc, 100902, "gluScaleImage under the limit: GLU_OUT_OF_MEMORY");
    drop((image, out));
    let image = vec![200u8; 64 * 64 * 4];
    // SAFETY: 64 x 64 RGBA bytes.
    let rc = unsafe { swgl::capi::glu::gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA as i32, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, image.as_ptr().cast()) };
    assert_eq!(rc, 0, "a small gluBuild2DMipmaps after the failures");
    assert_eq!(glGetError(), GL_NO_ERROR);

    // GLUT's round shapes with absurd subdivisions draw nothing, and say so.
    use swgl::capi::glut::{glutSolidCone, glutSolidCylinder, glutSolidSphere, glutSolidTorus, glutWireSphere, glutWireTorus};
    for big in [i32::MAX, 1 << 16, 5000] {
        glutSolidSphere(1.0, big, big);
        glutWireSphere(1.0, big, 3);
        glutSolidTorus(0.2, 1.0, big, big);
        glutWireTorus(0.2, 1.0, 3, big);
        glutSolidCone(1.0, 1.0, big, big);
        glutSolidCylinder(1.0, 1.0, big, big);
        assert_eq!(glGetError(), GL_NO_ERROR);
    }
    glutSolidSphere(1.0, 32, 16);
    glFinish();
    assert_eq!(glGetError(), GL_NO_ERROR);
    release();
    OSMesaDestroyContext(c);
}

fn release() {
    assert_eq!(OSMesaMakeCurrent(null_mut(), null_mut(), 0, 0, 0), TRUE);
}

// ----- context lifetimes across threads ----------------------------------------

#[test]
fn contexts_current_on_ended_or_other_threads() {
    run_child("lifetimes", &[]);
}

fn child_lifetimes() {
    let base = live_contexts();
    // A context still current when its thread ends is released: another
    // thread can make it current, and destroying it frees it.
    let c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, null_mut()) as usize;
    assert_eq!(live_contexts(), base + 1);
    std::thread::spawn(move || {
        let mut buf = vec![0u8; 8 * 8 * 4];
        assert_eq!(OSMesaMakeCurrent(c as *mut OsContext, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 8, 8), TRUE);
        glClear(GL_COLOR_BUFFER_BIT);
        glFinish();
        // Ends with the context current (and its buffer freed just after).
    })
    .join()
    .unwrap();
    let mut buf = vec![0u8; 8 * 8 * 4];
    assert_eq!(OSMesaMakeCurrent(c as *mut OsContext, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 8, 8), TRUE, "a context left current by an ended thread must be bindable");
    glClearColor(1.0, 0.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    assert_eq!(&buf[..4], &[255, 0, 0, 255]);
    OSMesaDestroyContext(c as *mut OsContext);
    assert_eq!(live_contexts(), base, "destroying it must free it");

    // Destroyed by this thread while current on another: freed when that
    // thread releases it, or when it ends.
    for release_first in [true, false] {
        let c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, null_mut()) as usize;
        let (bound_tx, bound_rx) = std::sync::mpsc::channel::<()>();
        let (go_tx, go_rx) = std::sync::mpsc::channel::<()>();
        let t = std::thread::spawn(move || {
            let mut buf = vec![0u8; 8 * 8 * 4];
            assert_eq!(OSMesaMakeCurrent(c as *mut OsContext, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 8, 8), TRUE);
            bound_tx.send(()).unwrap();
            go_rx.recv().unwrap();
            // Still usable here after the other thread destroyed it.
            glClearColor(0.0, 0.0, 1.0, 1.0);
            glClear(GL_COLOR_BUFFER_BIT);
            glFinish();
            assert_eq!(&buf[..4], &[0, 0, 255, 255]);
            if release_first {
                release();
            }
        });
        bound_rx.recv().unwrap();
        OSMesaDestroyContext(c as *mut OsContext);
        assert_eq!(live_contexts(), base + 1, "not freed while current elsewhere");
        // Destroyed: it can no longer be made current here.
        let mut buf = vec![0u8; 8 * 8 * 4];
        assert_eq!(OSMesaMakeCurrent(c as *mut OsContext, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 8, 8), FALSE);
        go_tx.send(()).unwrap();
        t.join().unwrap();
        assert_eq!(live_contexts(), base, "freed at the release (release first: {release_first})");
    }
}

// ----- fork ---------------------------------------------------------------------

#[test]
fn rendering_goes_on_in_a_forked_child() {
    run_child("fork", &[("SWGL_THREADS", "2")]);
}

/// Draws a full-window quad of `rgb` in many small triangles (more than one
/// hand-off to the raster thread) and returns pixel (4, 4).
fn draw_frame(buf: &[u8], rgb: [f32; 3]) -> [u8; 4] {
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(rgb[0], rgb[1], rgb[2]);
    glBegin(GL_TRIANGLES);
    for i in 0..20_000 {
        let y = -1.0 + (i % 100) as f32 * 0.02;
        glVertex2f(-1.0, y);
        glVertex2f(1.0, y);
        glVertex2f(1.0, y + 0.02);
        glVertex2f(-1.0, y);
        glVertex2f(1.0, y + 0.02);
        glVertex2f(-1.0, y + 0.02);
    }
    glEnd();
    glFinish();
    let i = (4 * 32 + 4) * 4;
    [buf[i], buf[i + 1], buf[i + 2], buf[i + 3]]
}

fn child_fork() {
    let c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, null_mut());
    let mut buf = vec![0u8; 32 * 32 * 4];
    assert_eq!(OSMesaMakeCurrent(c, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 32, 32), TRUE);
    assert_eq!(draw_frame(&buf, [1.0, 0.0, 0.0]), [255, 0, 0, 255]);
    // Work queued (and perhaps in flight on the raster thread) at the fork.
    glColor3f(0.0, 1.0, 0.0);
    glBegin(GL_TRIANGLES);
    for _ in 0..5000 {
        glVertex2f(-1.0, -1.0);
        glVertex2f(1.0, -1.0);
        glVertex2f(1.0, 1.0);
    }
    glEnd();
    // SAFETY: fork; the child only renders, then leaves with _exit.
    let pid = unsafe { libc::fork() };
    assert!(pid >= 0);
    if pid == 0 {
        let ok = draw_frame(&buf, [0.0, 0.0, 1.0]) == [0, 0, 255, 255] && draw_frame(&buf, [1.0, 1.0, 0.0]) == [255, 255, 0, 255];
        // SAFETY: leaves the child at once (no destructors, no test harness).
        unsafe { libc::_exit(if ok { 0 } else { 3 }) };
    }
    // The parent waits (the test's own time limit catches a hang).
    let mut status = 0;
    let start = Instant::now();
    loop {
        // SAFETY: waits for the child just forked.
        let r = unsafe { libc::waitpid(pid, &mut status, libc::WNOHANG) };
        if r == pid {
            break;
        }
        if start.elapsed() > Duration::from_secs(30) {
            // SAFETY: kills the hung child.
            unsafe { libc::kill(pid, libc::SIGKILL) };
            panic!("the forked child hung");
        }
        std::thread::sleep(Duration::from_millis(10));
    }
    assert!(libc::WIFEXITED(status) && libc::WEXITSTATUS(status) == 0, "the forked child rendered wrong (status {status:#x})");
    // The parent goes on as before.
    assert_eq!(draw_frame(&buf, [0.0, 1.0, 1.0]), [0, 255, 255, 255]);
    release();
    OSMesaDestroyContext(c);
}

// ----- a long GL_POLYGON ------------------------------------------------------------

/// A polygon of `n` vertices on an ellipse reaching outside the window
/// (clipped), in polygon mode `mode`, with every edge flag of a stretch
/// off; returns the image.
fn long_polygon(batch_limit: Option<usize>, n: usize, mode: PolygonMode, shade: ShadeModel) -> Vec<u8> {
    let mut c = swgl::Context::new(64, 64);
    if let Some(l) = batch_limit {
        c.set_batch_limit(l);
    }
    c.polygon_mode(Face::FrontAndBack, mode);
    c.shade_model(shade);
    c.point_size(2.0).unwrap();
    {
        let mut p = c.begin(PrimitiveMode::Polygon);
        for i in 0..n {
            let a = i as f32 / n as f32 * std::f32::consts::TAU;
            p.color4f(0.5 + 0.5 * a.cos(), 0.5 + 0.5 * a.sin(), (i % 7) as f32 / 7.0, 1.0);
            p.edge_flag(!(n / 3..n / 2).contains(&i));
            p.vertex2f(1.3 * a.cos(), 0.8 * a.sin());
        }
    }
    c.read_rgba8()
}

#[test]
fn a_long_polygon_is_drawn_as_it_arrives() {
    // The batch holds about a batch of vertices, however long the polygon.
    let mut c = swgl::Context::new(16, 16);
    let mut most = 0;
    {
        let mut p = c.begin(PrimitiveMode::Polygon);
        for i in 0..200_000 {
            let a = i as f32 / 200_000.0 * std::f32::consts::TAU;
            p.vertex2f(a.cos(), a.sin());
            if i % 997 == 0 {
                most = most.max(p.pending_vertices());
            }
        }
    }
    assert!(most <= swgl::vertex::BATCH_VERTICES + 2, "a GL_POLYGON kept {most} vertices");
    // Split into batches of 4 or of 1024 vertices, the polygon draws the same
    // image in every mode and shading (fill, outline with edge flags, points).
    for mode in [PolygonMode::Fill, PolygonMode::Line, PolygonMode::Point] {
        for shade in [ShadeModel::Smooth, ShadeModel::Flat] {
            let whole = long_polygon(Some(1 << 20), 3000, mode, shade);
            for limit in [Some(4), None] {
                assert!(long_polygon(limit, 3000, mode, shade) == whole, "{mode:?} {shade:?} with batch limit {limit:?} differs from the polygon in one batch");
            }
        }
    }
}

// ----- glReadPixels(GL_STENCIL_INDEX, GL_BITMAP) ------------------------------------

#[test]
fn stencil_indices_read_as_bitmaps() {
    let _cur = osmesa_shim::Current::new(64, 64);
    glClearStencil(0x55);
    glClear(GL_STENCIL_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 3, 64);
    glClearStencil(0x56);
    glClear(GL_STENCIL_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    // Bit 0 of each index (§4.3.2): columns 0–2 hold 0, the others 1; rows
    // padded to GL_PACK_ALIGNMENT (4); the first pixel in the most
    // significant bit unless GL_PACK_LSB_FIRST.
    let mut out = [0xEEu8; 16];
    // SAFETY: 16 x 2 bits in rows of 4 bytes: 8 bytes, inside `out`.
    unsafe { glReadPixels(0, 0, 16, 2, GL_STENCIL_INDEX, GL_BITMAP, out.as_mut_ptr().cast()) };
    assert_eq!(glGetError(), GL_NO_ERROR);
    assert_eq!(&out[..6], &[0x1F, 0xFF, 0xEE, 0xEE, 0x1F, 0xFF]);
    glPixelStorei(GL_PACK_LSB_FIRST, 1);
    // SAFETY: as above.
    unsafe { glReadPixels(0, 0, 16, 2, GL_STENCIL_INDEX, GL_BITMAP, out.as_mut_ptr().cast()) };
    assert_eq!(&out[..6], &[0xF8, 0xFF, 0xEE, 0xEE, 0xF8, 0xFF]);
    glPixelStorei(GL_PACK_LSB_FIRST, 0);
    // The errors, in Mesa's order where the spec sets none (measured:
    // Mesa 22.3): a negative size first, then the type, then whether a
    // packed type fits the format (an invalid format too), then the format.
    let mut px = [0u8; 64];
    let p = px.as_mut_ptr().cast();
    let cases: [(i32, u32, u32, u32); 8] = [
        (-1, 0x1234, GL_UNSIGNED_BYTE, GL_INVALID_VALUE),
        (-1, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, GL_INVALID_VALUE),
        (1, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, GL_INVALID_OPERATION),
        (1, 0x1234, GL_UNSIGNED_SHORT_4_4_4_4, GL_INVALID_OPERATION),
        (1, GL_RGB, 0x1234, GL_INVALID_ENUM),
        (1, 0x1234, 0x1234, GL_INVALID_ENUM),
        (1, GL_RGBA, GL_BITMAP, GL_INVALID_ENUM),
        (1, GL_COLOR_INDEX, GL_BITMAP, GL_INVALID_OPERATION),
    ];
    for (w, format, ty, e) in cases {
        // SAFETY: 1 x 2 pixels of at most 16 bytes fit `px`; failing calls write nothing.
        unsafe { glReadPixels(0, 0, w, 2, format, ty, p) };
        assert_eq!(glGetError(), e, "glReadPixels(w {w}, format {format:#x}, type {ty:#x})");
    }
}
