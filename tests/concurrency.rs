//! Concurrency through the C ABI (OSMesa contexts on many threads):
//!
//! * 8 threads, each with its own context and buffer, render different scenes
//!   (depth-tested triangles, enough small triangles to hand batches to the
//!   raster thread mid-frame, a texture, blending) frame after frame, and get
//!   exactly the images (colour read back, the OSMesa buffer, depth) that the
//!   same scenes give when rendered alone on one thread first;
//! * contexts created and destroyed on 8 threads at once for hundreds of
//!   rounds, many destroyed with work still queued (drawn without glFinish),
//!   some after their buffer was freed, some on another thread than the one
//!   that created them;
//! * one context and two threads: while one thread holds it,
//!   OSMesaMakeCurrent on the other is refused (GL_FALSE) and leaves that
//!   thread's own current context alone, OSMesaGetColorBuffer and
//!   OSMesaGetDepthBuffer there return GL_FALSE, OSMesaDestroyContext there
//!   leaves it alive; after the release the other thread gets it, with its state; threads
//!   racing for one context never hold it at the same time;
//! * the rendering loop again in child processes with `SWGL_THREADS` = 1, 2 and
//!   16 (swgl reads the variable when a context is created, and a test
//!   process must not change its environment while other threads run), each
//!   within 60 s (a deadlock fails the test), all giving the same images.
//!
//! Run with `cargo test --release --test concurrency`.

#[path = "support/osmesa.rs"]
mod osmesa_shim;
use osmesa_shim::{OSMesaDestroyContext, OSMesaMakeCurrent};
use std::hash::{Hash, Hasher};
use std::ptr::null_mut;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Barrier, Mutex};
use std::time::{Duration, Instant};
use swgl::capi::gl::*;
use swgl::capi::gl_ops::*;
use swgl::capi::gl_tex::*;
use swgl::capi::osmesa::*;
use swgl::enums::*;

const TRUE: u8 = GL_TRUE as u8;
const FALSE: u8 = GL_FALSE as u8;

/// Threads (and scenes) of the rendering tests.
const THREADS: usize = 8;
/// Frames per scene.
const FRAMES: u32 = 3;

/// A small deterministic generator (xorshift32), values in [0, 1).
struct Rng(u32);

impl Rng {
    fn new(seed: u32) -> Rng {
        Rng(seed.wrapping_mul(2_654_435_761) | 1)
    }
    fn f(&mut self) -> f32 {
        let mut x = self.0;
        x ^= x << 13;
        x ^= x >> 17;
        x ^= x << 5;
        self.0 = x;
        (x % 10_000) as f32 / 10_000.0
    }
}

/// Buffer size of scene `kind` (every scene has its own).
fn size(kind: usize) -> (i32, i32) {
    (61 + 13 * kind as i32, 47 + 9 * kind as i32)
}

/// What a frame leaves: glReadPixels of colour and depth, and the OSMesa buffer.
#[derive(Clone, PartialEq, Eq, Hash)]
struct Frame {
    read: Vec<u8>,
    depth: Vec<u8>,
    buffer: Vec<u8>,
}

/// The first pixel where two images of `w`-pixel rows differ, described.
fn first_diff(what: &str, a: &[u8], b: &[u8], w: i32) -> Option<String> {
    if a.len() != b.len() {
        return Some(format!("{what}: {} bytes, expected {}", a.len(), b.len()));
    }
    let n = a.iter().zip(b).filter(|(x, y)| x != y).count();
    let i = a.iter().zip(b).position(|(x, y)| x != y)?;
    let p = i / 4;
    Some(format!(
        "{what}: {n} bytes differ, first at pixel ({}, {}): {:?}, expected {:?}",
        p as i32 % w,
        p as i32 / w,
        &a[p * 4..p * 4 + 4],
        &b[p * 4..p * 4 + 4]
    ))
}

/// An RGBA context (depth 24, stencil 8) current on this thread over its own
/// buffer, with scene `kind`'s texture; released and destroyed on drop.
struct SceneContext {
    ctx: *mut OsContext,
    buf: Vec<u8>,
    kind: usize,
}

impl SceneContext {
    fn new(kind: usize) -> SceneContext {
        let (w, h) = size(kind);
        let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, null_mut());
        assert!(!ctx.is_null(), "scene {kind}: OSMesaCreateContextExt");
        let mut buf = vec![0u8; (w * h * 4) as usize];
        assert_eq!(OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, w, h), TRUE);
        // The texture: a checkerboard of random colours, 8, 16 or 32 texels a side.
        let mut r = Rng::new(7919 * kind as u32 + 3);
        let n = 8usize << (kind % 3);
        let colors: Vec<[u8; 4]> = (0..4).map(|_| [(r.f() * 255.0) as u8, (r.f() * 255.0) as u8, (r.f() * 255.0) as u8, 255]).collect();
        let texels: Vec<u8> = (0..n * n).flat_map(|i| colors[((i % n) / 2 + (i / n) / 2) % 4]).collect();
        let mut tex = 0u32;
        // SAFETY: room for one name.
        unsafe { glGenTextures(1, &mut tex) };
        glBindTexture(GL_TEXTURE_2D, tex);
        // SAFETY: n x n RGBA bytes, rows packed (4-byte alignment holds for RGBA).
        unsafe { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA as i32, n as i32, n as i32, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.as_ptr().cast()) };
        let filter = if kind % 2 == 0 { GL_NEAREST } else { GL_LINEAR };
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter as i32);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter as i32);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT as i32);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT as i32);
        assert_eq!(glGetError(), GL_NO_ERROR, "scene {kind}: setup");
        SceneContext { ctx, buf, kind }
    }

    /// Renders frame `frame` of the scene and reads it back.
    fn render(&mut self, frame: u32) -> Frame {
        let kind = self.kind;
        assert_eq!(OSMesaGetCurrentContext(), self.ctx, "scene {kind}: the current context changed");
        draw_frame(kind, frame);
        glFinish();
        assert_eq!(glGetError(), GL_NO_ERROR, "scene {kind} frame {frame}");
        let (w, h) = size(kind);
        let mut read = vec![0u8; (w * h * 4) as usize];
        let mut depth = vec![0u8; (w * h * 4) as usize];
        // SAFETY: w x h pixels of 4 bytes each, packed rows (4-byte alignment holds).
        unsafe {
            glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, read.as_mut_ptr().cast());
            glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, depth.as_mut_ptr().cast());
        }
        Frame { read, depth, buffer: self.buf.clone() }
    }
}

impl Drop for SceneContext {
    fn drop(&mut self) {
        assert_eq!(OSMesaMakeCurrent(null_mut(), null_mut(), 0, 0, 0), TRUE);
        OSMesaDestroyContext(self.ctx);
    }
}

/// One frame of scene `kind`: opaque depth-tested triangles, a few thousand
/// small ones (more than one batch), a textured quad, blended triangles.
fn draw_frame(kind: usize, frame: u32) {
    let mut r = Rng::new(1000 * kind as u32 + frame + 1);
    glClearColor(kind as f32 / 8.0, 0.2, 0.3 + 0.1 * frame as f32, 1.0);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(if kind % 2 == 1 { GL_LEQUAL } else { GL_LESS });
    glShadeModel(if kind % 3 == 0 { GL_FLAT } else { GL_SMOOTH });
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(17.0 * frame as f32 + 5.0 * kind as f32, 0.0, 0.0, 1.0);

    glBegin(GL_TRIANGLES);
    for _ in 0..20 + 5 * kind {
        for _ in 0..3 {
            glColor3f(r.f(), r.f(), r.f());
            glVertex3f(r.f() * 2.4 - 1.2, r.f() * 2.4 - 1.2, r.f() * 2.0 - 1.0);
        }
    }
    glEnd();

    glBegin(GL_TRIANGLES);
    for _ in 0..2000 + 700 * kind {
        let (x, y, z) = (r.f() * 2.0 - 1.0, r.f() * 2.0 - 1.0, r.f() * 2.0 - 1.0);
        glColor3f(r.f(), r.f(), r.f());
        glVertex3f(x, y, z);
        glVertex3f(x + 0.08 * r.f(), y, z);
        glVertex3f(x, y + 0.08 * r.f(), z);
    }
    glEnd();

    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, if kind % 2 == 1 { GL_MODULATE } else { GL_REPLACE } as i32);
    glColor4f(1.0, 1.0, 0.8, 1.0);
    let s = 1.0 + frame as f32;
    glBegin(GL_QUADS);
    glTexCoord2f(0.0, 0.0);
    glVertex3f(-0.7, -0.6, -0.2);
    glTexCoord2f(s, 0.0);
    glVertex3f(0.65, -0.7, 0.1);
    glTexCoord2f(s, s);
    glVertex3f(0.7, 0.6, -0.3);
    glTexCoord2f(0.0, s);
    glVertex3f(-0.6, 0.7, 0.0);
    glEnd();
    glDisable(GL_TEXTURE_2D);

    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE as u8);
    glBegin(GL_TRIANGLES);
    for _ in 0..6 {
        glColor4f(r.f(), r.f(), r.f(), 0.1 + 0.8 * r.f());
        for _ in 0..3 {
            glVertex3f(r.f() * 2.0 - 1.0, r.f() * 2.0 - 1.0, r.f() * 2.0 - 1.0);
        }
    }
    glEnd();
    glDepthMask(GL_TRUE as u8);
    glDisable(GL_BLEND);
}

/// Every scene's frames, rendered one scene after another on this thread.
fn references() -> Vec<Vec<Frame>> {
    (0..THREADS)
        .map(|kind| {
            let mut c = SceneContext::new(kind);
            (0..FRAMES).map(|f| c.render(f)).collect()
        })
        .collect()
}

fn digest(refs: &[Vec<Frame>]) -> u64 {
    let mut h = std::hash::DefaultHasher::new();
    refs.hash(&mut h);
    h.finish()
}

/// Renders every scene on its own thread, all at once, `reps` times over its
/// frames, and compares each frame with `refs`.
fn render_concurrently(refs: &[Vec<Frame>], reps: usize) {
    let start = Barrier::new(THREADS);
    std::thread::scope(|s| {
        let handles: Vec<_> = (0..THREADS)
            .map(|kind| {
                let start = &start;
                s.spawn(move || {
                    let mut c = SceneContext::new(kind);
                    let (w, _) = size(kind);
                    start.wait();
                    for rep in 0..reps {
                        for f in 0..FRAMES {
                            let got = c.render(f);
                            let want = &refs[kind][f as usize];
                            let at = format!("thread {kind}, repetition {rep}, frame {f}");
                            for (what, a, b) in [("glReadPixels", &got.read, &want.read), ("OSMesa buffer", &got.buffer, &want.buffer), ("depth", &got.depth, &want.depth)] {
                                if let Some(d) = first_diff(what, a, b, w) {
                                    panic!("{at}: {d}");
                                }
                            }
                        }
                    }
                })
            })
            .collect();
        for (k, h) in handles.into_iter().enumerate() {
            h.join().unwrap_or_else(|_| panic!("rendering thread {k} failed"));
        }
    });
}

#[test]
fn eight_threads_render_what_one_thread_renders() {
    let refs = references();
    // The scenes differ from each other (no thread could pass with another's image).
    for k in 1..THREADS {
        assert_ne!(refs[k][0].read.len(), refs[k - 1][0].read.len());
    }
    for f in &refs {
        assert_ne!(f[0].read, f[1].read, "frames of a scene differ");
    }
    render_concurrently(&refs, 6);
}

// ---------------------------------------------------------------------------

/// How one round of `contexts_are_created_and_destroyed_concurrently` ends.
#[derive(Clone, Copy, Debug)]
enum Ending {
    /// glFinish, the buffer checked, released, destroyed.
    Finished,
    /// Destroyed while current with the batch still queued.
    DestroyCurrent,
    /// Released with the batch queued, the buffer freed, then destroyed.
    ReleaseFreeDestroy,
    /// The buffer freed while current and queued, then destroyed.
    FreeThenDestroy,
    /// Another context made current (which writes the first one's image), both destroyed.
    Switch,
    /// Released and handed to another thread, which destroys it.
    HandOver,
}

#[test]
fn contexts_are_created_and_destroyed_concurrently() {
    const ROUNDS: usize = 100;
    let handed: Mutex<Vec<usize>> = Mutex::new(Vec::new());
    let start = Barrier::new(THREADS);
    std::thread::scope(|s| {
        let handles: Vec<_> = (0..THREADS)
            .map(|t| {
                let (handed, start) = (&handed, &start);
                s.spawn(move || {
                    start.wait();
                    for round in 0..ROUNDS {
                        churn_round(t, round, handed);
                    }
                })
            })
            .collect();
        for (k, h) in handles.into_iter().enumerate() {
            h.join().unwrap_or_else(|_| panic!("thread {k} failed"));
        }
    });
    for c in handed.into_inner().unwrap() {
        OSMesaDestroyContext(c as *mut OsContext);
    }
}

fn churn_round(t: usize, round: usize, handed: &Mutex<Vec<usize>>) {
    let endings = [Ending::Finished, Ending::DestroyCurrent, Ending::ReleaseFreeDestroy, Ending::FreeThenDestroy, Ending::Switch, Ending::HandOver];
    let ending = endings[(round + t) % endings.len()];
    let (format, ty, bpp) = [(OSMESA_RGBA, GL_UNSIGNED_BYTE, 4), (OSMESA_BGRA, GL_UNSIGNED_BYTE, 4), (OSMESA_RGB, GL_UNSIGNED_BYTE, 3), (OSMESA_RGB_565, GL_UNSIGNED_SHORT_5_6_5, 2)][(round / 2 + t) % 4];
    let depth = [0, 16, 24][(round + 2 * t) % 3];
    let at = format!("thread {t}, round {round} ({ending:?}, format {format:#x}, depth {depth})");
    let w = 8 + ((round * 7 + t * 5) % 57) as i32;
    let h = 5 + ((round * 11 + t * 3) % 41) as i32;
    let ctx = OSMesaCreateContextExt(format, depth, 0, 0, null_mut());
    assert!(!ctx.is_null(), "{at}: create");
    let mut buf = vec![0u8; (w * h) as usize * bpp];
    assert_eq!(OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), ty, w, h), TRUE, "{at}: make current");
    glClearColor(0.0, 0.0, 1.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if depth > 0 {
        glEnable(GL_DEPTH_TEST);
    }
    // Many small triangles (more than one batch: work is handed to the raster
    // thread while this one goes on), then a white one over everything.
    let mut r = Rng::new((t * 1000 + round) as u32);
    let n = 300 + (round * 997 + t * 131) % 6000;
    glBegin(GL_TRIANGLES);
    for _ in 0..n {
        let (x, y) = (r.f() * 2.0 - 1.0, r.f() * 2.0 - 1.0);
        glColor3f(r.f(), 0.5, r.f());
        glVertex3f(x, y, 0.5);
        glVertex3f(x + 0.2, y, 0.5);
        glVertex3f(x, y + 0.2, 0.5);
    }
    glColor3f(1.0, 1.0, 1.0);
    glVertex3f(-3.0, -3.0, -0.5);
    glVertex3f(3.0, -3.0, -0.5);
    glVertex3f(0.0, 3.0, -0.5);
    glEnd();
    assert_eq!(glGetError(), GL_NO_ERROR, "{at}");
    let white_everywhere = |buf: &[u8]| buf.iter().all(|&b| b == 255);
    match ending {
        Ending::Finished => {
            glFinish();
            assert!(white_everywhere(&buf), "{at}: the buffer is not all white after glFinish");
            assert_eq!(OSMesaMakeCurrent(null_mut(), null_mut(), 0, 0, 0), TRUE);
            OSMesaDestroyContext(ctx);
        }
        Ending::DestroyCurrent => {
            OSMesaDestroyContext(ctx);
            assert!(OSMesaGetCurrentContext().is_null(), "{at}: still current after destroy");
            drop(buf);
        }
        Ending::ReleaseFreeDestroy => {
            assert_eq!(OSMesaMakeCurrent(null_mut(), null_mut(), 0, 0, 0), TRUE);
            drop(buf);
            OSMesaDestroyContext(ctx);
        }
        Ending::FreeThenDestroy => {
            drop(buf);
            OSMesaDestroyContext(ctx);
            assert!(OSMesaGetCurrentContext().is_null(), "{at}: still current after destroy");
        }
        Ending::Switch => {
            let other = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, null_mut());
            assert!(!other.is_null(), "{at}: create the second context");
            let mut obuf = vec![0u8; 4 * 4 * 4];
            assert_eq!(OSMesaMakeCurrent(other, obuf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 4, 4), TRUE);
            // Like Mesa: switching wrote the first context's image into its buffer.
            assert!(white_everywhere(&buf), "{at}: the first buffer is not all white after the switch");
            glClear(GL_COLOR_BUFFER_BIT);
            glBegin(GL_TRIANGLES);
            glVertex2f(0.0, 0.0);
            glVertex2f(1.0, 0.0);
            glVertex2f(0.0, 1.0);
            glEnd();
            OSMesaDestroyContext(ctx);
            assert_eq!(OSMesaGetCurrentContext(), other);
            OSMesaDestroyContext(other);
            assert!(OSMesaGetCurrentContext().is_null());
        }
        Ending::HandOver => {
            assert_eq!(OSMesaMakeCurrent(null_mut(), null_mut(), 0, 0, 0), TRUE);
            drop(buf);
            let mut v = handed.lock().unwrap();
            v.push(ctx as usize);
            // Destroy one handed over by some thread (often another one).
            if v.len() > 3 {
                let c = v.remove(0);
                drop(v);
                OSMesaDestroyContext(c as *mut OsContext);
            }
        }
    }
}

// ---------------------------------------------------------------------------

/// Clears the current context's colour buffer to `rgba`, draws a triangle over
/// its lower-left half in `fg`, finishes, and checks `buf` (RGBA, `w` x `w`).
fn draw_and_check(buf: &[u8], w: i32, bg: [f32; 4], fg: [u8; 4], at: &str) {
    glClearColor(bg[0], bg[1], bg[2], bg[3]);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor4ub(fg[0], fg[1], fg[2], fg[3]);
    glBegin(GL_TRIANGLES);
    glVertex2f(-1.0, -1.0);
    glVertex2f(1.0, -1.0);
    glVertex2f(-1.0, 1.0);
    glEnd();
    glFinish();
    assert_eq!(glGetError(), GL_NO_ERROR, "{at}");
    let bg8 = bg.map(|c| (c * 255.0).round() as u8);
    for y in 0..w {
        for x in 0..w {
            let t = (x as f32 + 0.5 + y as f32 + 0.5) / w as f32;
            let want = if t < 0.999 {
                fg
            } else if t > 1.001 {
                bg8
            } else {
                continue;
            };
            let i = ((y * w + x) * 4) as usize;
            assert_eq!(&buf[i..i + 4], &want, "{at}: pixel ({x}, {y})");
        }
    }
}

fn clear_color() -> [f32; 4] {
    let mut v = [0.0f32; 4];
    // SAFETY: room for the 4 values of GL_COLOR_CLEAR_VALUE.
    unsafe { glGetFloatv(GL_COLOR_CLEAR_VALUE, v.as_mut_ptr()) };
    v
}

#[test]
fn a_context_held_by_one_thread_is_refused_to_another_until_released() {
    // What swgl documents (src/capi/osmesa.rs): OSMesaMakeCurrent of a context
    // current on another thread returns GL_FALSE and leaves this thread's
    // current context current. (OSMesaDestroyContext of one current on another
    // thread frees it at that thread's release: tests/defects.rs.)
    let c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, null_mut()) as usize;
    assert_ne!(c, 0);
    let step = Barrier::new(2);
    std::thread::scope(|s| {
        let step = &step;
        let a = s.spawn(move || {
            let mut buf = vec![0u8; 16 * 16 * 4];
            assert_eq!(OSMesaMakeCurrent(c as *mut OsContext, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 16, 16), TRUE);
            draw_and_check(&buf, 16, [1.0, 0.0, 0.0, 1.0], [0, 255, 0, 255], "A before B tries");
            step.wait(); // 1: A holds it
            step.wait(); // 2: B was refused, twice
            assert_eq!(OSMesaGetCurrentContext() as usize, c, "A lost its context");
            draw_and_check(&buf, 16, [0.0, 0.0, 1.0, 1.0], [255, 255, 0, 255], "A after B's attempts");
            assert_eq!(OSMesaMakeCurrent(null_mut(), null_mut(), 0, 0, 0), TRUE);
            step.wait(); // 3: A released it
        });
        let b = s.spawn(move || {
            let own = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, null_mut());
            let mut own_buf = vec![0u8; 8 * 8 * 4];
            assert_eq!(OSMesaMakeCurrent(own, own_buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 8, 8), TRUE);
            let mut buf = vec![0u8; 16 * 16 * 4];
            step.wait(); // 1
            assert_eq!(
                OSMesaMakeCurrent(c as *mut OsContext, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 16, 16),
                FALSE,
                "B made current a context current on A"
            );
            assert_eq!(OSMesaGetCurrentContext(), own, "the refused OSMesaMakeCurrent changed B's current context");
            draw_and_check(&own_buf, 8, [0.0, 1.0, 1.0, 1.0], [255, 0, 255, 255], "B's own context after the refusal");
            // Refused again with another buffer and size.
            let mut other = vec![0u8; 4 * 4 * 4];
            assert_eq!(OSMesaMakeCurrent(c as *mut OsContext, other.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 4, 4), FALSE);
            // Its buffers are not handed out here either.
            let (mut w, mut h, mut f) = (-1, -1, -1);
            let mut p: *mut libc::c_void = null_mut();
            // SAFETY: valid out-pointers; c is a live handle.
            let got = unsafe { OSMesaGetColorBuffer(c as *mut OsContext, &mut w, &mut h, &mut f, &mut p) };
            assert_eq!(got, FALSE, "OSMesaGetColorBuffer of a context current on A");
            // SAFETY: as above.
            let got = unsafe { OSMesaGetDepthBuffer(c as *mut OsContext, &mut w, &mut h, &mut f, &mut p) };
            assert_eq!(got, FALSE, "OSMesaGetDepthBuffer of a context current on A");
            assert!(p.is_null());
            assert_eq!(OSMesaGetCurrentContext(), own);
            step.wait(); // 2
            step.wait(); // 3
            assert_eq!(OSMesaMakeCurrent(c as *mut OsContext, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 16, 16), TRUE, "B could not take the released context");
            assert_eq!(OSMesaGetCurrentContext() as usize, c);
            // The context comes with the state A left in it.
            assert_eq!(clear_color(), [0.0, 0.0, 1.0, 1.0]);
            draw_and_check(&buf, 16, [1.0, 1.0, 1.0, 1.0], [0, 0, 255, 255], "B with A's context");
            assert_eq!(OSMesaMakeCurrent(null_mut(), null_mut(), 0, 0, 0), TRUE);
            OSMesaDestroyContext(own);
        });
        a.join().expect("thread A");
        b.join().expect("thread B");
    });
    OSMesaDestroyContext(c as *mut OsContext);
}

#[test]
fn threads_racing_for_one_context_never_hold_it_together() {
    const RACERS: usize = 4;
    const TRIES: usize = 1500;
    let c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, null_mut()) as usize;
    assert_ne!(c, 0);
    let holders = AtomicUsize::new(0);
    let wins = AtomicUsize::new(0);
    let start = Barrier::new(RACERS);
    std::thread::scope(|s| {
        let handles: Vec<_> = (0..RACERS)
            .map(|t| {
                let (holders, wins, start) = (&holders, &wins, &start);
                s.spawn(move || {
                    let mut buf = vec![0u8; 8 * 8 * 4];
                    start.wait();
                    for i in 0..TRIES {
                        if OSMesaMakeCurrent(c as *mut OsContext, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 8, 8) == TRUE {
                            let n = holders.fetch_add(1, Ordering::SeqCst);
                            assert_eq!(n, 0, "thread {t}, try {i}: the context is current on another thread too");
                            wins.fetch_add(1, Ordering::Relaxed);
                            let v = (t * 60 + 10) as u8;
                            glClearColor(v as f32 / 255.0, 0.0, 1.0, 1.0);
                            glClear(GL_COLOR_BUFFER_BIT);
                            glFinish();
                            assert_eq!(&buf[..4], &[v, 0, 255, 255], "thread {t}, try {i}");
                            holders.fetch_sub(1, Ordering::SeqCst);
                            assert_eq!(OSMesaMakeCurrent(null_mut(), null_mut(), 0, 0, 0), TRUE);
                        } else {
                            assert!(OSMesaGetCurrentContext().is_null(), "thread {t}, try {i}: refused but current");
                            std::thread::yield_now();
                        }
                    }
                })
            })
            .collect();
        for (k, h) in handles.into_iter().enumerate() {
            h.join().unwrap_or_else(|_| panic!("racer {k} failed"));
        }
    });
    assert!(wins.load(Ordering::Relaxed) > 0, "nobody got the context");
    OSMesaDestroyContext(c as *mut OsContext);
}

// ---------------------------------------------------------------------------

/// Set in the environment of the child processes of
/// `the_rendering_loop_under_1_2_and_16_raster_threads`.
const CHILD_MARKER: &str = "SWGL_CONCURRENCY_CHILD";
const CHILD_TIMEOUT: Duration = Duration::from_secs(60);

/// In a child process: the references, the concurrent loop, and the digest of
/// the references on stdout. Elsewhere: nothing.
#[test]
fn child_render_loop() {
    if std::env::var_os(CHILD_MARKER).is_none() {
        return;
    }
    let refs = references();
    render_concurrently(&refs, 2);
    println!("swgl-digest {:016x}", digest(&refs));
}

#[test]
fn the_rendering_loop_under_1_2_and_16_raster_threads() {
    let here = digest(&references());
    let exe = std::env::current_exe().unwrap();
    for threads in ["1", "2", "16"] {
        let t = Instant::now();
        let mut child = std::process::Command::new(&exe)
            .args(["child_render_loop", "--exact", "--nocapture", "--test-threads=1"])
            .env(CHILD_MARKER, "1")
            .env("SWGL_THREADS", threads)
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        let mut out = child.stdout.take().unwrap();
        let mut err = child.stderr.take().unwrap();
        let out = std::thread::spawn(move || {
            let mut s = String::new();
            let _ = std::io::Read::read_to_string(&mut out, &mut s);
            s
        });
        let err = std::thread::spawn(move || {
            let mut s = String::new();
            let _ = std::io::Read::read_to_string(&mut err, &mut s);
            s
        });
        let status = loop {
            if let Some(s) = child.try_wait().unwrap() {
                break s;
            }
            if t.elapsed() > CHILD_TIMEOUT {
                let _ = child.kill();
                let _ = child.wait();
                panic!("SWGL_THREADS={threads}: the child did not finish within {CHILD_TIMEOUT:?} (deadlock?)");
            }
            std::thread::sleep(Duration::from_millis(20));
        };
        let (out, err) = (out.join().unwrap(), err.join().unwrap());
        assert!(status.success(), "SWGL_THREADS={threads}: the child failed ({status}):\n{out}\n{err}");
        let got = out.split("swgl-digest ").nth(1).and_then(|s| s.split_whitespace().next()).unwrap_or_else(|| panic!("SWGL_THREADS={threads}: no digest in\n{out}"));
        assert_eq!(got, format!("{here:016x}"), "SWGL_THREADS={threads}: the images differ from this process's");
        eprintln!("SWGL_THREADS={threads}: {:.2} s", t.elapsed().as_secs_f64());
    }
}
