//! Deferred, binned rendering. Primitives in window coordinates are recorded
//! with the fragment operations in force when they were drawn, and sorted
//! into bands of framebuffer rows. At a flush (glFinish, glFlush,
//! glReadPixels, the OSMesa buffer update, or a full queue) every band replays
//! its commands in order: a band's rows stay in cache while all the
//! primitives that touch it are shaded, and bands are shaded on several
//! threads at once, each band by one thread, so no locking is needed.

use super::{iceil, ifloor, line, point, triangle, FragmentOps, Target, WinVertex};
use crate::framebuffer::Framebuffer;

/// Rows of one band.
pub const BAND_ROWS: i32 = 32;
/// A queue this long is handed to the raster thread (or flushed) before it
/// takes more commands.
const MAX_QUEUED: usize = 4096;
/// Flushes with fewer (command, band) pairs than this run on the calling thread.
const MIN_PARALLEL_ENTRIES: usize = 64;

/// What a command draws.
#[derive(Clone, Debug)]
#[allow(missing_docs)]
pub enum Prim {
    /// A triangle, smooth or with a flat colour.
    Triangle {
        v: [WinVertex; 3],
        flat: Option<[f32; 4]>,
    },
    /// A line segment of a width, smooth or with a flat colour.
    Line {
        a: WinVertex,
        b: WinVertex,
        width: f32,
        flat: Option<[f32; 4]>,
    },
    /// A point of a size.
    Point { v: WinVertex, size: f32 },
    /// glClear of the bounds: the packed colour (written through the colour
    /// mask), the depth value and the stencil value, where present.
    Clear {
        color: Option<u32>,
        depth: Option<u32>,
        stencil: Option<u8>,
    },
}

/// A primitive and the fragment operations it is drawn with.
#[derive(Clone, Debug)]
pub struct Command {
    /// What to draw.
    pub prim: Prim,
    /// How its fragments are processed; `bounds` limits what it may touch.
    pub ops: FragmentOps,
}

impl Command {
    /// The window rows `[y0, y1)` the command may touch.
    fn rows(&self) -> (i32, i32) {
        let b = self.ops.bounds;
        let span = |lo: f32, hi: f32, pad: f32| {
            let lo = ifloor(lo - pad).clamp(-1 << 30, 1 << 30) as i32;
            let hi = iceil(hi + pad).clamp(-1 << 30, 1 << 30) as i32 + 1;
            (lo.max(b[1]), hi.min(b[3]))
        };
        let minmax = |ys: &[f32]| {
            let lo = ys.iter().copied().fold(f32::INFINITY, f32::min);
            let hi = ys.iter().copied().fold(f32::NEG_INFINITY, f32::max);
            (lo, hi)
        };
        match &self.prim {
            Prim::Triangle { v, .. } => {
                let (lo, hi) = minmax(&[v[0].y, v[1].y, v[2].y]);
                span(lo, hi, 1.0)
            }
            Prim::Line { a, b, width, .. } => {
                let (lo, hi) = minmax(&[a.y, b.y]);
                span(lo, hi, width.clamp(1.0, line::MAX_LINE_WIDTH) * 0.5 + 1.0)
            }
            Prim::Point { v, size } => {
                span(v.y, v.y, size.clamp(1.0, point::MAX_POINT_SIZE) * 0.5 + 1.0)
            }
            Prim::Clear { .. } => (b[1], b[3]),
        }
    }

    /// Executes the command on one band.
    fn run(&self, t: &mut Target) {
        let ops = &self.ops;
        match &self.prim {
            Prim::Triangle { v, flat } => triangle::draw(t, ops, [&v[0], &v[1], &v[2]], *flat),
            Prim::Line { a, b, width, flat } => line::draw(t, ops, a, b, *width, *flat),
            Prim::Point { v, size } => point::draw(t, ops, v, *size),
            Prim::Clear {
                color,
                depth,
                stencil,
            } => clear(t, ops, *color, *depth, *stencil),
        }
    }
}

/// Clears the part of `ops.bounds` inside the band.
fn clear(
    t: &mut Target,
    ops: &FragmentOps,
    color: Option<u32>,
    depth: Option<u32>,
    stencil: Option<u8>,
) {
    let o = t.clip(ops);
    let b = o.bounds;
    if o.is_empty() {
        return;
    }
    let (x0, x1) = (b[0] as usize, b[2] as usize);
    for y in b[1]..b[3] {
        let row = t.index(0, y);
        if let Some(c) = color {
            let m = o.color_mask;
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
        if let (Some(s), false) = (stencil, t.stencil.is_empty()) {
            t.stencil[row + x0..row + x1].fill(s);
        }
    }
}

/// The recorded commands and, for each band, the indices of those touching it.
///
/// With more than one thread, a full batch is handed to a raster thread of
/// the queue's own, together with the framebuffer's planes, while the caller
/// goes on recording the next batch: vertex processing and rasterization
/// overlap. At most one batch is in flight; the planes come back before
/// anything else touches them (the next hand-off, a flush, a discard).
#[derive(Debug)]
pub struct Queue {
    cmds: Vec<Command>,
    bins: Vec<Vec<u32>>,
    threads: usize,
    /// Set by every push: the image may have changed since `take_changed`.
    changed: bool,
    worker: Option<Worker>,
    /// A batch is being rasterized by the worker, which holds the planes.
    in_flight: bool,
    /// The emptied vectors of the last batch, recorded into next.
    spare: Option<(Vec<Command>, Vec<Vec<u32>>)>,
}

/// A batch for the raster thread: commands, bins and the planes they draw on.
struct Job {
    cmds: Vec<Command>,
    bins: Vec<Vec<u32>>,
    fb: Framebuffer,
}

/// The raster thread: it takes jobs, shades their bands (on up to the
/// queue's thread count, so that a caller waiting at a flush leaves no core
/// idle) and gives back the planes and the emptied vectors when a job is done.
#[derive(Debug)]
struct Worker {
    jobs: std::sync::mpsc::Sender<Job>,
    done: std::sync::mpsc::Receiver<Job>,
}

impl std::fmt::Debug for Job {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Job({} commands)", self.cmds.len())
    }
}

impl Worker {
    fn start(threads: usize) -> Option<Worker> {
        let (jobs, job_rx) = std::sync::mpsc::channel::<Job>();
        let (done_tx, done) = std::sync::mpsc::channel::<Job>();
        std::thread::Builder::new()
            .name("swgl-raster".into())
            .spawn(move || {
                for mut job in job_rx {
                    replay(&job.cmds, &job.bins, threads, &mut job.fb);
                    job.cmds.clear();
                    job.bins.iter_mut().for_each(Vec::clear);
                    if done_tx.send(job).is_err() {
                        break;
                    }
                }
            })
            .ok()?;
        Some(Worker { jobs, done })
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
        Queue {
            cmds: Vec::new(),
            bins: Vec::new(),
            threads: thread_count(),
            changed: false,
            worker: None,
            in_flight: false,
            spare: None,
        }
    }

    /// Sets the number of threads that rasterize (at least 1); the queue is
    /// flushed first.
    pub fn set_threads(&mut self, fb: &mut Framebuffer, n: usize) {
        self.flush(fb);
        self.threads = n.clamp(1, 64);
    }

    /// Whether anything was drawn since the last call (and resets the flag).
    pub fn take_changed(&mut self) -> bool {
        std::mem::take(&mut self.changed)
    }

    /// Records a command for `fb`, flushing first when the queue is full.
    pub fn push(&mut self, fb: &mut Framebuffer, cmd: Command) {
        self.changed = true;
        let bands = (fb.height.max(0) as u32).div_ceil(BAND_ROWS as u32) as usize;
        if self.bins.len() != bands {
            self.flush(fb);
            self.bins.resize_with(bands, Vec::new);
        }
        let (y0, y1) = cmd.rows();
        if y0 >= y1 || cmd.ops.is_empty() {
            return;
        }
        if self.cmds.len() >= MAX_QUEUED {
            self.hand_off(fb);
        }
        let idx = self.cmds.len() as u32;
        self.cmds.push(cmd);
        for band in (y0 / BAND_ROWS) as usize..=((y1 - 1) / BAND_ROWS) as usize {
            if let Some(bin) = self.bins.get_mut(band) {
                bin.push(idx);
            }
        }
    }

    /// Queues a triangle (the sink of primitive assembly).
    pub fn triangle(&mut self, fb: &mut Framebuffer, ops: &FragmentOps, v: [WinVertex; 3], flat: Option<[f32; 4]>) {
        self.push(fb, Command { prim: Prim::Triangle { v, flat }, ops: *ops });
    }

    /// Queues a line segment of `width`.
    pub fn line(&mut self, fb: &mut Framebuffer, ops: &FragmentOps, a: WinVertex, b: WinVertex, width: f32, flat: Option<[f32; 4]>) {
        self.push(fb, Command { prim: Prim::Line { a, b, width, flat }, ops: *ops });
    }

    /// Queues a point of `size`.
    pub fn point(&mut self, fb: &mut Framebuffer, ops: &FragmentOps, v: WinVertex, size: f32) {
        self.push(fb, Command { prim: Prim::Point { v, size }, ops: *ops });
    }

    /// Queues a clear of `ops.bounds` through `ops.color_mask`.
    pub fn clear(&mut self, fb: &mut Framebuffer, ops: &FragmentOps, color: Option<u32>, depth: Option<u32>, stencil: Option<u8>) {
        self.push(fb, Command { prim: Prim::Clear { color, depth, stencil }, ops: *ops });
    }

    /// Drops every waiting command (the framebuffer they were for is going
    /// away); a batch in flight is waited for first, so its planes are back.
    pub fn discard(&mut self, fb: &mut Framebuffer) {
        self.sync(fb);
        self.clear_commands();
    }

    fn clear_commands(&mut self) {
        self.cmds.clear();
        self.bins.iter_mut().for_each(Vec::clear);
    }

    /// Waits for the batch in flight and puts its planes back into `fb`. If
    /// the raster thread died, the planes are lost: `fb` gets fresh ones.
    fn sync(&mut self, fb: &mut Framebuffer) {
        if !self.in_flight {
            return;
        }
        self.in_flight = false;
        match self.worker.as_ref().map(|w| w.done.recv()) {
            Some(Ok(job)) => {
                fb.put_planes(job.fb);
                self.spare = Some((job.cmds, job.bins));
            }
            _ => {
                self.worker = None;
                fb.put_planes(fb.fresh_planes());
            }
        }
    }

    /// Hands the waiting commands to the raster thread and keeps recording;
    /// runs them here when there is no second thread.
    fn hand_off(&mut self, fb: &mut Framebuffer) {
        self.sync(fb);
        if self.threads < 2 {
            self.flush(fb);
            return;
        }
        if self.worker.is_none() {
            self.worker = Worker::start(self.threads);
        }
        let Some(worker) = &self.worker else {
            self.flush(fb);
            return;
        };
        let (cmds, mut bins) = self.spare.take().unwrap_or_default();
        bins.resize_with(self.bins.len(), Vec::new);
        let job = Job { cmds: std::mem::replace(&mut self.cmds, cmds), bins: std::mem::replace(&mut self.bins, bins), fb: fb.take_planes() };
        match worker.jobs.send(job) {
            Ok(()) => self.in_flight = true,
            Err(std::sync::mpsc::SendError(job)) => {
                // The thread is gone: run the batch here.
                self.worker = None;
                fb.put_planes(job.fb);
                self.cmds = job.cmds;
                self.bins = job.bins;
                self.flush(fb);
            }
        }
    }

    /// Executes every waiting command on `fb`, band by band.
    pub fn flush(&mut self, fb: &mut Framebuffer) {
        self.sync(fb);
        if self.cmds.is_empty() {
            return;
        }
        // The queue is emptied however the replay ends, a panic included.
        struct Discard<'q>(&'q mut Queue);
        impl Drop for Discard<'_> {
            fn drop(&mut self) {
                self.0.clear_commands();
            }
        }
        let q = Discard(self);
        q.0.replay(fb);
    }

    /// Executes every waiting command on `fb`, band by band, on the queue's threads.
    fn replay(&self, fb: &mut Framebuffer) {
        replay(&self.cmds, &self.bins, self.threads, fb);
    }
}

/// Executes `cmds` (binned by `bins`) on `fb`, band by band, on up to `threads` threads.
fn replay(cmds: &[Command], bins: &[Vec<u32>], threads: usize, fb: &mut Framebuffer) {
    let width = fb.width as usize;
    let band_len = BAND_ROWS as usize * width;
    let (height, depth_max) = (fb.height, fb.depth_max);
    let bands = bins.len();
    // Starting threads costs tens of microseconds: small flushes (a program
    // calling glFlush after every primitive) stay on this thread.
    let entries: usize = bins.iter().map(Vec::len).sum();
    let threads = if entries < MIN_PARALLEL_ENTRIES {
        1
    } else {
        threads
    };
    let mut depth = fb.depth.chunks_mut(band_len.max(1));
    let mut stencil = fb.stencil.chunks_mut(band_len.max(1));
    let mut work: Vec<Vec<(Target, &[u32])>> = (0..threads).map(|_| Vec::new()).collect();
    for (i, color) in fb.color.chunks_mut(band_len.max(1)).enumerate().take(bands) {
        let bin = bins[i].as_slice();
        let y0 = i as i32 * BAND_ROWS;
        let t = Target {
            color,
            depth: depth.next().unwrap_or_default(),
            stencil: stencil.next().unwrap_or_default(),
            y0,
            y1: (y0 + BAND_ROWS).min(height),
            width,
            depth_max,
        };
        if !bin.is_empty() {
            work[i % threads].push((t, bin));
        }
    }
    let run = |bands: Vec<(Target, &[u32])>| {
        for (mut t, bin) in bands {
            for &c in bin {
                cmds[c as usize].run(&mut t);
            }
        }
    };
    let mut work = work.into_iter().filter(|w| !w.is_empty());
    let first = work.next();
    std::thread::scope(|s| {
        let mut here = Vec::new();
        for w in work {
            // A thread the system refuses is run here instead.
            let (tx, rx) = std::sync::mpsc::channel();
            let spawned = std::thread::Builder::new().spawn_scoped(s, move || {
                if let Ok(w) = rx.recv() {
                    run(w);
                }
            });
            match spawned {
                Ok(_) => {
                    let _ = tx.send(w);
                }
                Err(_) => here.push(w),
            }
        }
        for w in first.into_iter().chain(here) {
            run(w);
        }
    });
}
