//! Deferred, binned rendering.
//!
//! Primitives in window coordinates are recorded with the fragment state in
//! force when they were drawn, and sorted into bands of [`BAND_ROWS`]
//! framebuffer rows. At a flush every band replays its commands in order: a
//! band's rows stay in cache while all the primitives that touch it are
//! shaded, and bands are shaded on several threads at once (a persistent,
//! process-wide pool, see `pool.rs`), each band by one thread, so no locking
//! is needed and the result does not depend on the thread count.
//!
//! # Rules
//!
//! * **State by index.** A batch holds a table of [`FragmentState`]s
//!   (`Arc`s); each command refers to its state by a small index. The table
//!   grows only when the fragment state changes (a new `Arc`; the context
//!   gets its states from [`Queue::fragment_state`], which returns the
//!   previous `Arc` for an equal state), never per primitive.
//! * **Binning on the calling thread, setup in the bands.** A triangle's
//!   fixed-point positions, winding and bounding box ([`triangle::queue`])
//!   are computed once, when it is queued (binning needs them); its edge
//!   functions and attribute planes (depth, 1/w, colour, the varyings) are
//!   made from the stored vertex values by each band that draws it
//!   ([`triangle::Queued::setup`]), on a raster thread, which takes that
//!   work off the calling thread (which also transforms and lights). The
//!   varyings of the vertices are stored in the batch's arena.
//! * **The framebuffer belongs to the queue until synced.** While a batch
//!   is on the raster thread, the framebuffer's planes are *taken* (moved
//!   into the job, leaving empty planes). Anything that reads or writes the
//!   framebuffer outside the queue — glReadPixels, the OSMesa buffer
//!   write-out and depth-buffer copy today; later glCopyPixels,
//!   glCopyTexImage, glAccum, glDrawPixels — must go through
//!   [`Context::fb_sync`] (or [`Queue::sync`]), which waits for the queue,
//!   rasterizes what is left and returns the framebuffer. Shape queries
//!   (width, bits) need no sync. (The rule is not enforced by the types:
//!   the planes are public fields that tests read after `Context::framebuffer`,
//!   which syncs. Reading them unsynced sees empty planes while a batch is
//!   in flight, and indexing them panics, which the C layer catches.)
//! * **What queued commands read is immutable.** A [`FragmentState`] is
//!   never changed once made; a state change makes a new one. Data that
//!   commands will read later (texture images, stipple patterns) must be
//!   shared the same way — an `Arc` inside the state, replaced (copy on
//!   write) when the application changes it — or the context must sync
//!   before changing it.
//!
//! With more than one thread, a full batch is handed to the context's raster
//! thread together with the framebuffer's planes, while the caller goes on
//! recording the next batch: vertex processing and rasterization overlap. At
//! most one batch is in flight. A batch handed off is shaded on all threads
//! but one, left to the caller who keeps recording (on this project's 2-core
//! machine that took the 200,000-triangle `lit_mesh` scene from behind
//! llvmpipe to level with it), unless the caller last had to wait for the
//! raster thread: then shading is the bottleneck and gets every thread
//! (`midtris`, `fillrate`). The flush the caller waits for uses them all.

use super::fragment::{FragmentKey, FragmentState, FragmentValues, Scratch};
use super::simd::{dispatch, prefetch, prefetch_write_ahead, Kernel, Level, Simd};
use super::{iceil, ifloor, line, point, pool, rect, triangle, Target, Vary, WinVertex};
use crate::context::Context;
use crate::framebuffer::Framebuffer;
use std::sync::Arc;

/// Rows of one band.
pub const BAND_ROWS: i32 = 32;
/// A queue this long is handed to the raster thread (or flushed) before it
/// takes more commands.
const MAX_QUEUED: usize = 4096;
/// Nor more varying values than this.
const MAX_ARENA: usize = 1 << 20;
/// Flushes with fewer (command, band) pairs than this run on the calling
/// thread, unless their pixel rectangles cover this many pixels.
const MIN_PARALLEL_ENTRIES: usize = 64;
const MIN_PARALLEL_PIXELS: usize = 1 << 16;

/// A line segment of a width; its varyings (a's, then b's) are at `var`
/// in the batch's arena.
#[derive(Clone, Debug)]
#[allow(missing_docs)]
pub struct LineCmd {
    pub a: WinVertex,
    pub b: WinVertex,
    pub width: f32,
    pub var: u32,
    pub back: bool,
    /// GL_DEPTH_CLAMP's window depth range.
    pub zclamp: Option<[f32; 2]>,
    /// GL_LINE_STIPPLE's pattern, factor and the counter at the segment's start.
    pub stipple: Option<line::Stipple>,
    /// GL_LINE_SMOOTH: drawn by [`line::draw_smooth`].
    pub smooth: bool,
}

/// A point of a size; its varyings are at `var` in the arena.
#[derive(Clone, Debug)]
#[allow(missing_docs)]
pub struct PointCmd {
    pub v: WinVertex,
    pub size: f32,
    pub var: u32,
    pub back: bool,
    pub mode: point::PointMode,
}

/// What a command draws. The primitives live in tables of their own in
/// the batch, so a command is small (the calling thread writes it and a
/// raster thread reads it from another core's cache).
#[derive(Clone, Debug)]
#[allow(missing_docs)]
pub enum Prim {
    /// A set-up triangle: its index in the batch's triangles.
    Triangle(u32),
    /// A line segment: its index in the batch's lines.
    Line(u32),
    /// A point of a size; its varyings are at `var` in the arena.
    /// A point: its index in the batch's points.
    Point(u32),
    /// A pixel rectangle (glDrawPixels, glCopyPixels, glBitmap): its index
    /// in the batch's rectangles.
    Rect(u32),
    /// glClear of the bounds: the packed colour (written through the colour
    /// mask), the depth value and the stencil value with its write mask, where present.
    Clear {
        color: Option<u32>,
        depth: Option<u32>,
        stencil: Option<(u8, u8)>,
    },
}

/// A primitive and the index of its fragment state in the batch's table.
#[derive(Clone, Debug)]
pub struct Command {
    /// What to draw.
    pub prim: Prim,
    /// Index into the batch's table of states.
    pub state: u32,
}

impl Command {
    /// The window rows `[y0, y1)` the command may touch.
    fn rows(&self, st: &FragmentState, batch: &Batch) -> (i32, i32) {
        let b = st.bounds;
        let span = |lo: f32, hi: f32, pad: f32| {
            let lo = ifloor(lo - pad).clamp(-1 << 30, 1 << 30) as i32;
            let hi = iceil(hi + pad).clamp(-1 << 30, 1 << 30) as i32 + 1;
            (lo.max(b[1]), hi.min(b[3]))
        };
        match &self.prim {
            Prim::Triangle(t) => batch.tris.get(*t as usize).map_or((0, 0), triangle::Queued::rows),
            Prim::Line(l) => {
                let Some(LineCmd { a, b, width, .. }) = batch.lines.get(*l as usize) else { return (0, 0) };
                let (lo, hi) = (a.y.min(b.y), a.y.max(b.y));
                span(lo, hi, width.clamp(1.0, line::MAX_LINE_WIDTH) * 0.5 + 1.0)
            }
            Prim::Point(i) => {
                let Some(PointCmd { v, size, .. }) = batch.points.get(*i as usize) else { return (0, 0) };
                span(v.y, v.y, size.clamp(1.0, point::MAX_POINT_SIZE) * 0.5 + 1.0)
            }
            Prim::Rect(i) => {
                let Some(r) = batch.rects.get(*i as usize) else { return (0, 0) };
                let (lo, hi) = r.rows();
                (lo.clamp(-1 << 30, 1 << 30).max(b[1] as i64) as i32, hi.clamp(-1 << 30, 1 << 30).min(b[3] as i64) as i32)
            }
            Prim::Clear { .. } => (b[1], b[3]),
        }
    }

    /// Executes the command on one band; `arena` holds the varyings.
    #[inline(always)]
    fn run<S: Simd>(&self, s: S, t: &mut Target, st: &FragmentState, batch: &Batch, scratch: &mut Scratch<S>) {
        let nv = st.key.layout.count();
        let arena = &batch.arena[..];
        let vars = |at: u32, n: usize| arena.get(at as usize..at as usize + n).unwrap_or(&[]);
        match &self.prim {
            Prim::Triangle(i) => {
                let Some(q) = batch.tris.get(*i as usize) else { return };
                let tri = q.setup(arena, nv, &mut scratch.planes);
                let vplanes = &scratch.planes[..3 * nv.min(super::MAX_VARYINGS)];
                if q.aa {
                    triangle::draw_smooth(s, t, st, &tri, vplanes, &mut scratch.g)
                } else {
                    triangle::draw(s, t, st, &tri, vplanes, &mut scratch.g)
                }
            }
            Prim::Line(i) => {
                let Some(LineCmd { a, b, width, var, back, zclamp, stipple, smooth }) = batch.lines.get(*i as usize) else { return };
                if *smooth {
                    line::draw_smooth(s, t, st, a, b, *width, vars(*var, 2 * nv), *back, *zclamp, *stipple, &mut scratch.gather)
                } else {
                    line::draw(t, st, a, b, *width, vars(*var, 2 * nv), *back, *zclamp, *stipple, &mut scratch.gather)
                }
            }
            Prim::Point(i) => {
                let Some(PointCmd { v, size, var, back, mode }) = batch.points.get(*i as usize) else { return };
                point::draw(s, t, st, v, *size, vars(*var, nv), *back, *mode, &mut scratch.g)
            }
            Prim::Rect(i) => {
                let Some(r) = batch.rects.get(*i as usize) else { return };
                rect::draw(s, t, st, r, vars(r.var, nv), &mut scratch.g)
            }
            Prim::Clear { color, depth, stencil } => clear(t, st, *color, *depth, *stencil),
        }
    }
}

/// Clears the part of `ops.bounds` inside the band.
///
/// glClear is not a fragment operation (§4.2.3): only the scissor (in the
/// bounds) and the write masks apply, so it fills the planes directly.
fn clear(t: &mut Target, st: &FragmentState, color: Option<u32>, depth: Option<u32>, stencil: Option<(u8, u8)>) {
    let b = st.band_bounds(t);
    if b[0] >= b[2] || b[1] >= b[3] {
        return;
    }
    let (x0, x1) = (b[0] as usize, b[2] as usize);
    for y in b[1]..b[3] {
        let row = t.index(0, y);
        if let Some(c) = color {
            let m = st.key.color_mask;
            let px = &mut t.color[row + x0..row + x1];
            if m == u32::MAX {
                px.fill(c);
            } else {
                px.iter_mut().for_each(|d| *d = (*d & !m) | (c & m));
            }
        }
        if let (Some(z), false) = (depth, t.depth.is_empty()) {
            t.depth[row + x0..row + x1].fill(z);
        }
        if let (Some((s, m)), false) = (stencil, t.stencil.is_empty()) {
            let px = &mut t.stencil[row + x0..row + x1];
            if m == 0xff {
                px.fill(s);
            } else {
                px.iter_mut().for_each(|d| *d = (*d & !m) | (s & m));
            }
        }
    }
}

/// One batch of recorded work: the commands, the table of states they
/// refer to, and for each band the indices of the commands touching it.
#[derive(Debug, Default)]
pub struct Batch {
    cmds: Vec<Command>,
    /// The set-up triangles ([`Prim::Triangle`]).
    tris: Vec<triangle::Queued>,
    /// The line segments ([`Prim::Line`]).
    lines: Vec<LineCmd>,
    /// The points ([`Prim::Point`]).
    points: Vec<PointCmd>,
    /// The pixel rectangles ([`Prim::Rect`]).
    rects: Vec<rect::RectCmd>,
    /// The window pixels the rectangles cover (few commands can still be
    /// much work: a full-window glDrawPixels).
    rect_pixels: usize,
    /// The fragment states of the batch; grows only when the state changes.
    states: Vec<Arc<FragmentState>>,
    bins: Vec<Vec<u32>>,
    /// The commands' varyings: triangle planes (a0, dx, dy per value),
    /// line end point and point values.
    arena: Vec<f32>,
}

impl Batch {
    fn clear(&mut self) {
        self.cmds.clear();
        self.tris.clear();
        self.lines.clear();
        self.points.clear();
        self.rects.clear();
        self.rect_pixels = 0;
        self.states.clear();
        self.arena.clear();
        self.bins.iter_mut().for_each(Vec::clear);
    }

    fn is_empty(&self) -> bool {
        self.cmds.is_empty()
    }

    /// The index of `st` in the table, adding it if it is not the last one.
    fn state_index(&mut self, st: &Arc<FragmentState>) -> u32 {
        match self.states.last() {
            Some(last) if Arc::ptr_eq(last, st) => {}
            _ => self.states.push(st.clone()),
        }
        (self.states.len() - 1) as u32
    }
}

/// The recorded batch, and the raster thread that takes full ones.
///
/// With more than one thread, a full batch is handed to a raster thread of
/// the queue's own, together with the framebuffer's planes, while the caller
/// goes on recording the next batch: vertex processing and rasterization
/// overlap. At most one batch is in flight; the planes come back before
/// anything else touches them (the next hand-off, a sync, a discard).
#[derive(Debug)]
pub struct Queue {
    batch: Batch,
    threads: usize,
    /// The SIMD implementation bands are shaded with.
    level: Level,
    /// The last state made by [`Queue::fragment_state`].
    last_state: Option<Arc<FragmentState>>,
    /// Set by every push: the image may have changed since `take_changed`.
    changed: bool,
    worker: Option<Worker>,
    /// A batch is being rasterized by the worker, which holds the planes.
    in_flight: bool,
    /// The emptied batch last rasterized by the worker, recorded into next.
    spare: Option<Batch>,
    /// The last wait for the worker blocked: shading, not recording, is
    /// the bottleneck, so the next job gets every thread.
    shading_waits: bool,
    /// GL_DEPTH_CLAMP: the window depth range the fragments of the
    /// primitives queued from now on are clamped to.
    zclamp: Option<[f32; 2]>,
    /// GL_POLYGON_STIPPLE: the pattern of the triangles queued from now on.
    stipple: Option<Arc<[u32; 32]>>,
    /// GL_LINE_SMOOTH and GL_POLYGON_SMOOTH for the lines and the
    /// triangles queued from now on.
    smooth_lines: bool,
    smooth_polygons: bool,
}

/// A batch for the raster thread and the planes it draws on.
struct Job {
    batch: Batch,
    fb: Framebuffer,
    /// Threads to shade it on.
    threads: usize,
}

/// The raster thread: it takes jobs, shades their bands (on up to the
/// queue's thread count, with the worker pool, so that a caller waiting at a
/// flush leaves no core idle) and gives back the planes and the emptied
/// batch when a job is done.
#[derive(Debug)]
struct Worker {
    jobs: std::sync::mpsc::Sender<Job>,
    done: std::sync::mpsc::Receiver<Job>,
    /// The process that started the thread: after a fork(), the child has
    /// the queue but not the thread.
    pid: u32,
}

impl Worker {
    /// Whether the thread exists in this process (not a fork's child).
    fn alive_here(&self) -> bool {
        self.pid == std::process::id()
    }
}

impl std::fmt::Debug for Job {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Job({} commands)", self.batch.cmds.len())
    }
}

impl Worker {
    fn start(level: Level) -> Option<Worker> {
        let (jobs, job_rx) = std::sync::mpsc::channel::<Job>();
        let (done_tx, done) = std::sync::mpsc::channel::<Job>();
        std::thread::Builder::new()
            .name("swgl-raster".into())
            .spawn(move || {
                for mut job in job_rx {
                    replay(&job.batch, job.threads, level, &mut job.fb);
                    job.batch.clear();
                    if done_tx.send(job).is_err() {
                        break;
                    }
                }
            })
            .ok()?;
        Some(Worker { jobs, done, pid: std::process::id() })
    }
}

impl Default for Queue {
    fn default() -> Self {
        Queue::new()
    }
}

/// Threads that shade bands: `SWGL_THREADS` if set, else the available cores.
fn thread_count() -> usize {
    let n = std::env::var("SWGL_THREADS")
        .ok()
        .and_then(|v| v.trim().parse::<usize>().ok())
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    n.clamp(1, 64)
}

impl Queue {
    /// An empty queue.
    pub fn new() -> Queue {
        Queue { batch: Batch::default(), threads: thread_count(), level: Level::current(), last_state: None, changed: false, worker: None, in_flight: false, spare: None, shading_waits: false, zclamp: None, stipple: None, smooth_lines: false, smooth_polygons: false }
    }

    /// Sets the number of threads that rasterize (at least 1); the queue is
    /// flushed first.
    pub fn set_threads(&mut self, fb: &mut Framebuffer, n: usize) {
        self.flush(fb);
        self.threads = n.clamp(1, 64);
    }

    /// The SIMD level the queue's bands (and the vertex stages) run on.
    pub fn level(&self) -> Level {
        self.level
    }

    /// The fragment state for these values: the previous one if it is
    /// equal (a matrix change re-derives the context's state but leaves the
    /// fragment state as it was, so the batch's table does not grow).
    pub fn fragment_state(&mut self, key: FragmentKey, values: FragmentValues) -> Arc<FragmentState> {
        let st = FragmentState::with(key, values);
        match &self.last_state {
            Some(last) if **last == *st => last.clone(),
            _ => {
                self.last_state = Some(st.clone());
                st
            }
        }
    }

    /// Sets the depth range the primitives queued from now on clamp their
    /// fragments' depths to (GL_DEPTH_CLAMP), or none.
    pub fn set_depth_clamp(&mut self, range: Option<[f32; 2]>) {
        self.zclamp = range;
    }

    /// Sets the polygon stipple of the triangles queued from now on, or none.
    pub fn set_polygon_stipple(&mut self, rows: Option<Arc<[u32; 32]>>) {
        self.stipple = rows;
    }

    /// Sets whether the lines and the filled polygons queued from now on
    /// are antialiased (their fragment states must have the coverage stage).
    pub fn set_smooth(&mut self, lines: bool, polygons: bool) {
        self.smooth_lines = lines;
        self.smooth_polygons = polygons;
    }

    /// Forgets the last fragment state handed out (it may hold texture
    /// levels the context is about to change).
    pub fn forget_state(&mut self) {
        self.last_state = None;
    }

    /// Notes that the image changed outside the queue (glAccum's GL_RETURN).
    pub fn mark_changed(&mut self) {
        self.changed = true;
    }

    /// Whether anything was drawn since the last call (and resets the flag).
    pub fn take_changed(&mut self) -> bool {
        std::mem::take(&mut self.changed)
    }

    /// Records a command for `fb`, handing the batch off first when it is full.
    /// The caller has made room first ([`Queue::make_room`]), before
    /// putting the command's varyings into the arena.
    fn push(&mut self, _fb: &mut Framebuffer, st: &Arc<FragmentState>, prim: Prim) {
        self.changed = true;
        let state = self.batch.state_index(st);
        let cmd = Command { prim, state };
        let (y0, y1) = cmd.rows(st, &self.batch);
        if y0 >= y1 {
            // (A triangle or line of no rows stays in its table unused.)
            return;
        }
        let idx = self.batch.cmds.len() as u32;
        self.batch.cmds.push(cmd);
        for band in (y0 / BAND_ROWS) as usize..=((y1 - 1) / BAND_ROWS) as usize {
            if let Some(bin) = self.batch.bins.get_mut(band) {
                bin.push(idx);
            }
        }
    }

    /// Queues a triangle (the sink of primitive assembly) with the
    /// varyings `var` of its vertices; it is set up here, once. `back`: it
    /// faces back.
    pub fn triangle(&mut self, fb: &mut Framebuffer, ops: &Arc<FragmentState>, v: [&WinVertex; 3], var: [&Vary; 3], back: bool) {
        if ops.is_empty() {
            return;
        }
        self.make_room(fb);
        let nv = ops.key.layout.count();
        let aa = self.smooth_polygons && ops.key.coverage;
        prefetch_write_ahead(&self.batch.tris, 6);
        prefetch_write_ahead(&self.batch.cmds, 12);
        let i = self.batch.tris.len() as u32;
        if triangle::queue(v, var, nv, back, ops.bounds, aa, (self.zclamp, &self.stipple), &mut self.batch.arena, &mut self.batch.tris) {
            self.push(fb, ops, Prim::Triangle(i))
        }
    }

    /// Queues a line segment of `width` with the varyings of its ends.
    #[allow(clippy::too_many_arguments)]
    pub fn line(&mut self, fb: &mut Framebuffer, ops: &Arc<FragmentState>, a: WinVertex, b: WinVertex, var: [&Vary; 2], width: f32, back: bool, stipple: Option<line::Stipple>) {
        if !ops.is_empty() {
            self.make_room(fb);
            let nv = ops.key.layout.count();
            let at = self.batch.arena.len() as u32;
            self.batch.arena.extend_from_slice(&var[0][..nv]);
            self.batch.arena.extend_from_slice(&var[1][..nv]);
            let zclamp = self.zclamp;
            let smooth = self.smooth_lines && ops.key.coverage;
            let i = self.batch.lines.len() as u32;
            self.batch.lines.push(LineCmd { a, b, width, var: at, back, zclamp, stipple, smooth });
            self.push(fb, ops, Prim::Line(i));
        }
    }

    /// Queues a point of `size` with its varyings, rasterized by `mode`.
    #[allow(clippy::too_many_arguments)]
    pub fn point(&mut self, fb: &mut Framebuffer, ops: &Arc<FragmentState>, mut v: WinVertex, var: &Vary, size: f32, back: bool, mode: point::PointMode) {
        if !ops.is_empty() {
            if let Some([lo, hi]) = self.zclamp {
                // A point has one depth: clamping it here is exact.
                v.z = v.z.max(lo).min(hi);
            }
            self.make_room(fb);
            let nv = ops.key.layout.count();
            let at = self.batch.arena.len() as u32;
            self.batch.arena.extend_from_slice(&var[..nv]);
            let i = self.batch.points.len() as u32;
            self.batch.points.push(PointCmd { v, size, var: at, back, mode });
            self.push(fb, ops, Prim::Point(i));
        }
    }

    /// Queues a pixel rectangle; `var` are the raster position's varyings.
    /// A stencil rectangle is written whatever the pipeline (only the
    /// bounds and the stencil write mask apply).
    pub fn rect(&mut self, fb: &mut Framebuffer, ops: &Arc<FragmentState>, mut r: rect::RectCmd, var: &Vary) {
        let b = ops.bounds;
        let stencil = matches!(r.data, rect::RectData::Stencil(_));
        if b[0] >= b[2] || b[1] >= b[3] || (ops.pipeline.nothing && !stencil) {
            return;
        }
        if let Some([lo, hi]) = self.zclamp {
            r.z = r.z.max(lo).min(hi);
        }
        self.make_room(fb);
        let nv = ops.key.layout.count();
        r.var = self.batch.arena.len() as u32;
        self.batch.arena.extend_from_slice(&var[..nv]);
        let ((x0, x1), (y0, y1)) = (r.columns(), r.rows());
        let area = (x1 - x0).clamp(0, 1 << 20) as usize * (y1 - y0).clamp(0, 1 << 20) as usize;
        self.batch.rect_pixels = self.batch.rect_pixels.saturating_add(area);
        let i = self.batch.rects.len() as u32;
        self.batch.rects.push(r);
        self.push(fb, ops, Prim::Rect(i));
    }

    /// Makes the batch ready for one more command: bins for the
    /// framebuffer's height (flushing what was recorded for another size)
    /// and room (handing a full batch off). Before a command's varyings go
    /// into the arena.
    fn make_room(&mut self, fb: &mut Framebuffer) {
        let bands = (fb.height.max(0) as u32).div_ceil(BAND_ROWS as u32) as usize;
        if self.batch.bins.len() != bands {
            self.flush(fb);
            self.batch.bins.resize_with(bands, Vec::new);
        }
        if self.batch.cmds.len() >= MAX_QUEUED || self.batch.arena.len() >= MAX_ARENA {
            self.hand_off(fb);
        }
    }

    /// Queues a clear of `ops.bounds` through the colour mask of `ops`.
    pub fn clear(&mut self, fb: &mut Framebuffer, ops: &Arc<FragmentState>, color: Option<u32>, depth: Option<u32>, stencil: Option<(u8, u8)>) {
        let b = ops.bounds;
        if b[0] < b[2] && b[1] < b[3] {
            self.make_room(fb);
            self.push(fb, ops, Prim::Clear { color, depth, stencil });
        }
    }

    /// Drops every waiting command (the framebuffer they were for is going
    /// away); a batch in flight is waited for first, so its planes are back.
    pub fn discard(&mut self, fb: &mut Framebuffer) {
        self.wait(fb);
        self.batch.clear();
    }

    /// Waits for the batch in flight and puts its planes back into `fb`. If
    /// the raster thread died, the planes are lost: `fb` gets fresh ones.
    fn wait(&mut self, fb: &mut Framebuffer) {
        if !self.in_flight {
            return;
        }
        self.in_flight = false;
        self.forget_forked_worker();
        // Whether the caller had to wait: then shading is the bottleneck.
        let ready = self.worker.as_ref().map(|w| w.done.try_recv());
        let got = match ready {
            Some(Ok(job)) => {
                self.shading_waits = false;
                Some(Ok(job))
            }
            Some(Err(std::sync::mpsc::TryRecvError::Empty)) => {
                self.shading_waits = true;
                self.worker.as_ref().map(|w| w.done.recv())
            }
            _ => None,
        };
        match got {
            Some(Ok(job)) => {
                fb.put_planes(job.fb);
                self.spare = Some(job.batch);
            }
            _ => {
                self.worker = None;
                fb.put_planes(fb.fresh_planes());
            }
        }
    }

    /// In the child of a fork(), the raster thread of the parent does not
    /// exist: the queue forgets it (without touching its channels, whose
    /// locks the parent's thread may have held at the fork) and starts
    /// another when it needs one. A batch in flight at the fork is lost
    /// with the planes it held ([`Queue::wait`] gives fresh ones).
    fn forget_forked_worker(&mut self) {
        if self.worker.as_ref().is_some_and(|w| !w.alive_here()) {
            std::mem::forget(self.worker.take());
        }
    }

    /// Hands the waiting commands to the raster thread and keeps recording;
    /// runs them here when there is no second thread.
    fn hand_off(&mut self, fb: &mut Framebuffer) {
        self.wait(fb);
        self.forget_forked_worker();
        if self.threads < 2 {
            self.flush(fb);
            return;
        }
        if self.worker.is_none() {
            self.worker = Worker::start(self.level);
        }
        let Some(worker) = &self.worker else {
            self.flush(fb);
            return;
        };
        let mut next = self.spare.take().unwrap_or_default();
        next.bins.resize_with(self.batch.bins.len(), Vec::new);
        // While the caller records the next batch, shade on all cores but one
        // (left to the caller) unless the caller last had to wait for shading.
        let threads = if self.shading_waits { self.threads } else { self.threads.saturating_sub(1).max(1) };
        let job = Job { batch: std::mem::replace(&mut self.batch, next), fb: fb.take_planes(), threads };
        match worker.jobs.send(job) {
            Ok(()) => self.in_flight = true,
            Err(std::sync::mpsc::SendError(job)) => {
                // The thread is gone: run the batch here.
                self.worker = None;
                fb.put_planes(job.fb);
                let next = std::mem::replace(&mut self.batch, job.batch);
                self.spare = Some(next);
                self.flush(fb);
            }
        }
    }

    /// Executes every waiting command on `fb`, band by band.
    pub fn flush(&mut self, fb: &mut Framebuffer) {
        self.wait(fb);
        if self.batch.is_empty() {
            return;
        }
        // The queue is emptied however the replay ends, a panic included.
        struct Discard<'q>(&'q mut Batch);
        impl Drop for Discard<'_> {
            fn drop(&mut self) {
                self.0.clear();
            }
        }
        let (threads, level) = (self.threads, self.level);
        let b = Discard(&mut self.batch);
        replay(b.0, threads, level, fb);
    }

    /// Waits for the queue, rasterizes everything recorded and returns the
    /// framebuffer: the one way to read or write the planes outside the queue.
    pub fn sync<'f>(&mut self, fb: &'f mut Framebuffer) -> &'f mut Framebuffer {
        self.flush(fb);
        fb
    }
}

impl Context {
    /// The framebuffer with every command drawn so far rasterized: what
    /// anything that reads or writes the planes outside the queue must use
    /// (see the rules in [`crate::raster::queue`]).
    pub fn fb_sync(&mut self) -> &mut Framebuffer {
        self.queue.sync(&mut self.fb)
    }
}

/// Shades the commands of one band with the SIMD implementation it runs on.
struct BandKernel<'a, 'b> {
    batch: &'a Batch,
    bin: &'a [u32],
    t: &'a mut Target<'b>,
}

impl Kernel for BandKernel<'_, '_> {
    type Out = ();
    #[inline(always)]
    fn run<S: Simd>(self, s: S) {
        let b = self.batch;
        let mut scratch = Scratch::new(s);
        for (i, &c) in self.bin.iter().enumerate() {
            // The commands of a band are scattered over the batch: fetch the
            // one after next while this one is shaded.
            if let Some(&n) = self.bin.get(i + 2) {
                match b.cmds.get(n as usize).map(|c| &c.prim) {
                    Some(Prim::Triangle(t)) => b.tris.get(*t as usize).map_or((), |t| prefetch(t)),
                    Some(Prim::Line(l)) => b.lines.get(*l as usize).map_or((), |l| prefetch(l)),
                    Some(_) | None => {}
                }
            }
            let cmd = &b.cmds[c as usize];
            cmd.run(s, self.t, &b.states[cmd.state as usize], b, &mut scratch);
        }
    }
}

/// Executes `batch` on `fb`, band by band, on up to `threads` threads, with
/// the SIMD implementation of `level`.
fn replay(batch: &Batch, threads: usize, level: Level, fb: &mut Framebuffer) {
    let width = fb.width as usize;
    let band_len = BAND_ROWS as usize * width;
    let (height, depth_max) = (fb.height, fb.depth_max);
    let bins = &batch.bins;
    // Small flushes (a program calling glFlush after every primitive) stay on
    // this thread: waking workers costs more than they save.
    let entries: usize = bins.iter().map(Vec::len).sum();
    let threads = if entries < MIN_PARALLEL_ENTRIES && batch.rect_pixels < MIN_PARALLEL_PIXELS { 1 } else { threads };
    let mut depth = fb.depth.chunks_mut(band_len.max(1));
    let mut stencil = fb.stencil.chunks_mut(band_len.max(1));
    let mut jobs: Vec<Box<dyn FnOnce() + Send + '_>> = Vec::new();
    for (i, color) in fb.color.chunks_mut(band_len.max(1)).enumerate().take(bins.len()) {
        let bin = bins[i].as_slice();
        let y0 = i as i32 * BAND_ROWS;
        let mut t = Target {
            color,
            depth: depth.next().unwrap_or_default(),
            stencil: stencil.next().unwrap_or_default(),
            y0,
            y1: (y0 + BAND_ROWS).min(height),
            width,
            depth_max,
        };
        if !bin.is_empty() {
            jobs.push(Box::new(move || dispatch(level, BandKernel { batch, bin, t: &mut t })));
        }
    }
    pool::run_all(threads, jobs);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::types::{CompareFunc, FogMode};

    /// A reproducible xorshift generator from `seed` (not 0).
    fn xorshift(mut seed: u32) -> impl FnMut() -> u32 {
        move || {
            seed ^= seed << 13;
            seed ^= seed >> 17;
            seed ^= seed << 5;
            seed
        }
    }

    /// The eight comparison functions.
    const ALL_FUNCS: [CompareFunc; 8] = [CompareFunc::Never, CompareFunc::Less, CompareFunc::Equal, CompareFunc::Lequal, CompareFunc::Greater, CompareFunc::Notequal, CompareFunc::Gequal, CompareFunc::Always];

    /// Random triangles, lines, points and clears under random fragment
    /// states, rendered with every SIMD level and 1 or 3 threads: every
    /// image (colour and depth) must equal the scalar single-threaded one.
    #[test]
    fn every_simd_level_renders_the_same_scene() {
        let mut rnd = xorshift(0x2545_f491u32);
        let funcs = ALL_FUNCS;
        let (w, h) = (97, 75);
        let mut states = Vec::new();
        for i in 0..24 {
            let key = FragmentKey {
                depth_func: (i % 5 != 0).then(|| funcs[rnd() as usize % 8]),
                depth_write: rnd() % 3 != 0,
                alpha_func: (i % 2 == 0).then(|| funcs[rnd() as usize % 8]),
                color_mask: [u32::MAX, 0x00ff_ffff, 0xff00_00ff][rnd() as usize % 3],
                ..FragmentKey::none()
            };
            // Some states sum a secondary colour and fog (each equation).
            let key = match i % 4 {
                1 => FragmentKey { layout: crate::raster::Layout { secondary: true, fog: true, phong: false, ..Default::default() }, color_sum: true, fog: Some([FogMode::Linear, FogMode::Exp, FogMode::Exp2][rnd() as usize % 3]), ..key },
                3 => FragmentKey { layout: crate::raster::Layout { secondary: false, fog: true, phong: false, ..Default::default() }, fog: Some(FogMode::Exp), ..key },
                _ => key,
            };
            let b = if rnd() % 3 == 0 { [5, 7, 80, 60] } else { [0, 0, w, h] };
            let fog = super::super::fragment::FogParams { color: [200.0, 100.0, 50.0], density: 1.3, end: 1.5, inv_range: 1.0 / 1.4 };
            states.push(FragmentState::with(key, FragmentValues { bounds: b, alpha_ref: (rnd() % 256) as f32 / 255.0, fog, light: None, ..Default::default() }));
        }
        let mut f = |lo: f32, hi: f32| lo + (hi - lo) * (rnd() >> 8) as f32 / 16777216.0;
        let vert = |f: &mut dyn FnMut(f32, f32) -> f32| WinVertex {
            x: f(-10.0, w as f32 + 10.0),
            y: f(-10.0, h as f32 + 10.0),
            z: f(0.0, 1.0),
            inv_w: f(0.3, 2.0),
            color: [f(0.0, 1.0), f(0.0, 1.0), f(0.0, 1.0), f(0.0, 1.0)],
        };
        enum In {
            Tri([WinVertex; 3], [Vary; 3]),
            Line(WinVertex, WinVertex, [Vary; 2], f32),
            Point(WinVertex, Vary, f32),
        }
        let mut prims = Vec::new();
        let vary = |f: &mut dyn FnMut(f32, f32) -> f32| -> Vary { std::array::from_fn(|_| f(-0.2, 1.6)) };
        // More than MAX_QUEUED commands, so that a batch goes to the raster thread.
        for i in 0..4500 {
            let st = states[i % states.len()].clone();
            let p = match i % 7 {
                0..=3 => {
                    let mut v = [vert(&mut f), vert(&mut f), vert(&mut f)];
                    if i % 11 == 0 {
                        v.iter_mut().for_each(|v| v.color = [0.25, 0.5, 0.75, 0.6]);
                    }
                    In::Tri(v, [vary(&mut f), vary(&mut f), vary(&mut f)])
                }
                4 | 5 => In::Line(vert(&mut f), vert(&mut f), [vary(&mut f), vary(&mut f)], [1.0, 2.0, 5.0][i % 3]),
                _ => In::Point(vert(&mut f), vary(&mut f), [1.0, 3.0, 4.0][i % 3]),
            };
            prims.push((st, p));
        }
        let render = |level: Level, threads: usize| {
            let mut fb = Framebuffer::new(w, h, 24, 8, 0);
            let mut q = Queue::new();
            q.level = level;
            q.threads = threads;
            let clear = FragmentState::new(FragmentKey { color_mask: u32::MAX, ..FragmentKey::none() }, [0, 0, w, h], 0.0);
            q.clear(&mut fb, &clear, Some(0x1020_3040), Some(0x80_0000), None);
            for (st, p) in &prims {
                match p {
                    In::Tri(v, var) => q.triangle(&mut fb, st, v.each_ref(), var.each_ref(), false),
                    In::Line(a, b, var, width) => q.line(&mut fb, st, *a, *b, var.each_ref(), *width, false, None),
                    In::Point(v, var, size) => q.point(&mut fb, st, *v, var, *size, false, Default::default()),
                }
            }
            q.flush(&mut fb);
            (fb.color, fb.depth)
        };
        let want = render(Level::Scalar, 1);
        let mut q = Queue::new();
        let k = FragmentKey { color_mask: u32::MAX, ..FragmentKey::none() };
        let a = q.fragment_state(k, FragmentValues { bounds: [0, 0, 4, 4], alpha_ref: 0.5, ..Default::default() });
        assert!(Arc::ptr_eq(&a, &q.fragment_state(k, FragmentValues { bounds: [0, 0, 4, 4], alpha_ref: 0.5, ..Default::default() })), "an equal state is shared");
        assert!(!Arc::ptr_eq(&a, &q.fragment_state(k, FragmentValues { bounds: [0, 0, 4, 4], alpha_ref: 0.25, ..Default::default() })));
        assert!(want.0.iter().filter(|&&c| c != 0x1020_3040).count() > 1000, "the scene draws something");
        for level in Level::available() {
            for threads in [1, 3] {
                assert!(render(level, threads) == want, "{level:?} with {threads} threads differs from scalar");
            }
        }
    }

    /// Stencil-only pipelines (stencil volumes) drawn by the triangles'
    /// stencil path give the stencil and depth buffers of the general stage
    /// list, on every SIMD level, with random stencil and depth states
    /// (z-pass volumes, which test depth first, among them).
    #[test]
    fn stencil_only_path_matches_the_stage_list() {
        use crate::raster::fragment::StencilSide;
        use crate::types::StencilOp;
        let mut rnd = xorshift(0x1234_5677u32);
        let funcs = ALL_FUNCS;
        let ops = [StencilOp::Keep, StencilOp::Zero, StencilOp::Replace, StencilOp::Incr, StencilOp::Decr, StencilOp::Invert, StencilOp::IncrWrap, StencilOp::DecrWrap];
        let (w, h) = (83, 71);
        let mut states = Vec::new();
        for i in 0..32 {
            let key = FragmentKey {
                depth_func: (i % 6 != 0).then(|| [CompareFunc::Less, CompareFunc::Lequal, funcs[rnd() as usize % 8]][i % 3]),
                depth_write: rnd() % 3 == 0,
                stencil: true,
                ..FragmentKey::none()
            };
            let mut side = || {
                let volume = rnd() % 2 == 0;
                let r = (rnd() % 4) as u8;
                let vm = [0xff, 0x03, 0x01][rnd() as usize % 3];
                StencilSide {
                    pass: if volume { 0b111 } else { crate::raster::fragment::pass_bits(funcs[rnd() as usize % 8]) },
                    reference: r & vm,
                    replace: r,
                    value_mask: vm,
                    write_mask: [0xff, 0xff, 0x0f, 0][rnd() as usize % 4],
                    ops: [ops[rnd() as usize % 8], if volume { StencilOp::Keep } else { ops[rnd() as usize % 8] }, ops[rnd() as usize % 8]],
                }
            };
            let stencil = [side(), side()];
            let b = if rnd() % 3 == 0 { [3, 4, 70, 60] } else { [0, 0, w, h] };
            states.push(FragmentState::with(key, FragmentValues { bounds: b, stencil, ..Default::default() }));
        }
        assert!(states.iter().all(|s| s.pipeline.stencil_only));
        let mut f = |lo: f32, hi: f32| lo + (hi - lo) * (rnd() >> 8) as f32 / 16777216.0;
        let mut tris = Vec::new();
        for i in 0..1500 {
            let v: [WinVertex; 3] = std::array::from_fn(|_| WinVertex { x: f(-10.0, w as f32 + 10.0), y: f(-10.0, h as f32 + 10.0), z: f(0.0, 1.0), inv_w: 1.0, color: [1.0; 4] });
            tris.push((i % states.len(), v, f(0.0, 1.0) < 0.5));
        }
        let render = |level: Level, general: bool| {
            let mut fb = Framebuffer::new(w, h, 24, 8, 0);
            let mut q = Queue::new();
            q.level = level;
            q.threads = 1;
            let clear = FragmentState::new(FragmentKey { color_mask: u32::MAX, ..FragmentKey::none() }, [0, 0, w, h], 0.0);
            q.clear(&mut fb, &clear, Some(0), Some(0x80_0000), Some((1, 0xff)));
            let states: Vec<Arc<FragmentState>> = states
                .iter()
                .map(|s| {
                    let mut s = (**s).clone();
                    s.pipeline.stencil_only = !general;
                    Arc::new(s)
                })
                .collect();
            let var = [0.0f32; crate::raster::MAX_VARYINGS];
            for (k, v, back) in &tris {
                q.triangle(&mut fb, &states[*k], v.each_ref(), [&var; 3], *back);
            }
            q.flush(&mut fb);
            (fb.stencil, fb.depth)
        };
        let want = render(Level::Scalar, true);
        assert!(want.0.iter().filter(|&&v| v != 1).count() > 1000, "the stencil buffer changes");
        for level in Level::available() {
            assert!(render(level, false) == want, "{level:?}: the stencil path differs from the stage list");
        }
    }

}
