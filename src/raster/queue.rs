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
/// A queue this long is flushed before it takes more commands.
const MAX_QUEUED: usize = 1 << 16;
/// Flushes with fewer (command, band) pairs than this run on the calling thread.
const MIN_PARALLEL_ENTRIES: usize = 64;

/// What a command draws.
#[derive(Clone, Debug)]
#[allow(missing_docs)]
pub enum Prim {
    /// A triangle, smooth or with a flat colour.
    Triangle { v: [WinVertex; 3], flat: Option<[f32; 4]> },
    /// A line segment of a width, smooth or with a flat colour.
    Line { a: WinVertex, b: WinVertex, width: f32, flat: Option<[f32; 4]> },
    /// A point of a size.
    Point { v: WinVertex, size: f32 },
    /// glClear of the bounds: the packed colour (written through the colour
    /// mask), the depth value and the stencil value, where present.
    Clear { color: Option<u32>, depth: Option<u32>, stencil: Option<u8> },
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
            Prim::Point { v, size } => span(v.y, v.y, size.clamp(1.0, point::MAX_POINT_SIZE) * 0.5 + 1.0),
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
            Prim::Clear { color, depth, stencil } => clear(t, ops, *color, *depth, *stencil),
        }
    }
}

/// Clears the part of `ops.bounds` inside the band.
fn clear(t: &mut Target, ops: &FragmentOps, color: Option<u32>, depth: Option<u32>, stencil: Option<u8>) {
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
#[derive(Clone, Debug)]
pub struct Queue {
    cmds: Vec<Command>,
    bins: Vec<Vec<u32>>,
    threads: usize,
    /// Set by every push: the image may have changed since `take_changed`.
    changed: bool,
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
        Queue { cmds: Vec::new(), bins: Vec::new(), threads: thread_count(), changed: false }
    }

    /// Whether no command is waiting.
    pub fn is_empty(&self) -> bool {
        self.cmds.is_empty()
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
            self.flush(fb);
        }
        let idx = self.cmds.len() as u32;
        self.cmds.push(cmd);
        for band in (y0 / BAND_ROWS) as usize..=((y1 - 1) / BAND_ROWS) as usize {
            if let Some(bin) = self.bins.get_mut(band) {
                bin.push(idx);
            }
        }
    }

    /// Drops every waiting command (the framebuffer they were for is gone).
    pub fn discard(&mut self) {
        self.cmds.clear();
        self.bins.iter_mut().for_each(Vec::clear);
    }

    /// Executes every waiting command on `fb`, band by band.
    pub fn flush(&mut self, fb: &mut Framebuffer) {
        if self.cmds.is_empty() {
            return;
        }
        // The queue is emptied however the replay ends, a panic included.
        struct Discard<'q>(&'q mut Queue);
        impl Drop for Discard<'_> {
            fn drop(&mut self) {
                self.0.discard();
            }
        }
        let q = Discard(self);
        q.0.replay(fb);
    }

    /// Executes every waiting command on `fb`, band by band, on the queue's threads.
    fn replay(&self, fb: &mut Framebuffer) {
        let width = fb.width as usize;
        let band_len = BAND_ROWS as usize * width;
        let (height, depth_max) = (fb.height, fb.depth_max);
        let bands = self.bins.len();
        // Starting threads costs tens of microseconds: small flushes (a program
        // calling glFlush after every primitive) stay on this thread.
        let entries: usize = self.bins.iter().map(Vec::len).sum();
        let threads = if entries < MIN_PARALLEL_ENTRIES { 1 } else { self.threads };
        let mut depth = fb.depth.chunks_mut(band_len.max(1));
        let mut stencil = fb.stencil.chunks_mut(band_len.max(1));
        let mut work: Vec<Vec<(Target, &[u32])>> = (0..threads).map(|_| Vec::new()).collect();
        for (i, color) in fb.color.chunks_mut(band_len.max(1)).enumerate().take(bands) {
            let bin = self.bins[i].as_slice();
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
        let cmds = self.cmds.as_slice();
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
}
