//! The fuzz harness: a byte stream (a seeded PRNG or a corpus file) decoded
//! into C ABI calls. `fuzz_calls.rs` (generated) decodes the arguments of each
//! entry point with the methods here; the entry points whose arguments depend
//! on each other or on the harness's state have a hand-written `custom_*`.
//!
//! Memory the GL may read or write (all static for the run, so pointers the GL
//! keeps stay valid):
//! - `scratch`, 16 MiB: [0, 4 MiB) random bytes, also where queries write;
//!   [4, 8) MiB f32 values in about [-1.5, 1.5]; [8, 12) MiB f64 values
//!   likewise; [12, 16) MiB select/feedback buffers and small argument arrays.
//!   Every size the harness passes keeps a correct GL inside it: image
//!   dimensions <= 64 (or above the limits, which must be refused), pixel-store
//!   values <= 32, strides <= 256, draws within 4096 vertices.
//! - `indices`, 1 MiB of u32 < 4096: element indices and buffer-object data, so
//!   that any index a draw reads stays inside the client arrays.
//! - one colour buffer of 64 x 64 RGBA8 per context slot.
#![allow(non_snake_case, clippy::missing_safety_doc, dead_code)]

use crate::fuzz_calls::{self, GL_ENUMS, NAMES};
use std::ffi::c_void;
use std::sync::atomic::{AtomicBool, AtomicU64, AtomicUsize, Ordering};
use std::sync::{Mutex, Once};
use std::time::{Duration, Instant};
use swgl::capi::glu::GLUquadric;
use swgl::capi::osmesa::{self as osm, OsContext};
use swgl::capi::{gl, gl_arrays, gl_buffer, gl_ext, gl_select, glu};

pub const SCRATCH: usize = 16 << 20;
const OUT_END: usize = 4 << 20;
const F32_AT: usize = 4 << 20;
const F64_AT: usize = 8 << 20;
const FB_AT: usize = 12 << 20;
const ARGS_AT: usize = 15 << 20;
pub const INDICES: usize = 1 << 20;
/// Vertices a draw may reach (indices are < VERTS).
const VERTS: i32 = 4096;
const SLOTS: usize = 4;
const SLOT_BUF: usize = 64 * 64 * 4;
/// Commands compiled into one display list before the harness ends it.
const LIST_CALLS: u32 = 32;

const GL_NO_ERROR: u32 = 0;
const GL_ERRORS: [u32; 8] = [0, 0x500, 0x501, 0x502, 0x503, 0x504, 0x505, 0x8031];
const GL_ARRAY_BUFFER_BINDING: u32 = 0x8894;
const GL_ELEMENT_ARRAY_BUFFER_BINDING: u32 = 0x8895;

// ----- process-wide: panic hook and hang watchdog ---------------------------

/// Calls made (the watchdog's progress counter).
static PROGRESS: AtomicU64 = AtomicU64::new(0);
/// The entry point being called.
static CUR_FN: AtomicUsize = AtomicUsize::new(usize::MAX);
/// What is running, for the watchdog's report.
static CUR_INPUT: Mutex<String> = Mutex::new(String::new());
static ACTIVE: AtomicBool = AtomicBool::new(false);
/// Panics seen by the hook (caught or not): each a finding.
pub static PANICS: Mutex<Vec<String>> = Mutex::new(Vec::new());
static INIT: Once = Once::new();

/// Seconds one call may take before the watchdog reports a hang.
fn hang_secs() -> u64 {
    std::env::var("SWGL_FUZZ_HANG_SECS").ok().and_then(|s| s.parse().ok()).unwrap_or(20)
}

fn init_process() {
    INIT.call_once(|| {
        std::panic::set_hook(Box::new(|info| {
            let f = CUR_FN.load(Ordering::Relaxed);
            let name = NAMES.get(f).copied().unwrap_or("-");
            let input = CUR_INPUT.lock().map(|s| s.clone()).unwrap_or_default();
            let bt = std::backtrace::Backtrace::force_capture();
            let msg = format!("PANIC in {name} ({input}): {info}\n{bt}");
            eprintln!("{msg}");
            if let Ok(mut v) = PANICS.lock() {
                v.push(msg);
            }
        }));
        let limit = hang_secs();
        std::thread::spawn(move || {
            let mut last = PROGRESS.load(Ordering::Relaxed);
            let mut since = Instant::now();
            loop {
                std::thread::sleep(Duration::from_millis(500));
                let now = PROGRESS.load(Ordering::Relaxed);
                if now != last || !ACTIVE.load(Ordering::Relaxed) {
                    last = now;
                    since = Instant::now();
                } else if since.elapsed() > Duration::from_secs(limit) {
                    let f = CUR_FN.load(Ordering::Relaxed);
                    let input = CUR_INPUT.lock().map(|s| s.clone()).unwrap_or_default();
                    eprintln!(
                        "HANG: {} has run for more than {limit} s ({input}, call {now}); replay with SWGL_FUZZ_TRACE=1",
                        NAMES.get(f).copied().unwrap_or("-")
                    );
                    std::process::exit(3);
                }
            }
        });
    });
}

/// Memory shared by every input: allocated once, never freed.
struct Mem {
    scratch: *mut u8,
    pristine: Vec<u8>,
    indices: *mut u32,
    slots: [*mut u8; SLOTS],
    names: Vec<Vec<u8>>,
}
// SAFETY: Mem's pointers are to leaked allocations that live for the process; the harness runs one input at a time.
unsafe impl Send for Mem {}
unsafe impl Sync for Mem {}

static MEM: std::sync::OnceLock<Mem> = std::sync::OnceLock::new();

fn mem() -> &'static Mem {
    MEM.get_or_init(|| {
        let mut x = 0x9E37_79B9_7F4A_7C15u64;
        let mut next = move || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            x
        };
        let mut p = vec![0u8; FB_AT];
        for b in p[..OUT_END].iter_mut() {
            *b = next() as u8;
        }
        const NICE: [f64; 8] = [0.0, 0.5, 1.0, -1.0, 0.25, -0.5, 0.75, -0.25];
        let nice = |r: u64| if r & 8 == 0 { NICE[(r & 7) as usize] } else { ((r >> 8) % 3000) as f64 / 1000.0 - 1.5 };
        for i in (F32_AT..F64_AT).step_by(4) {
            p[i..i + 4].copy_from_slice(&(nice(next()) as f32).to_le_bytes());
        }
        for i in (F64_AT..FB_AT).step_by(8) {
            p[i..i + 8].copy_from_slice(&nice(next()).to_le_bytes());
        }
        let scratch = Box::leak(vec![0u64; SCRATCH / 8].into_boxed_slice()).as_mut_ptr() as *mut u8;
        let idx: Vec<u32> = (0..INDICES / 4).map(|_| (next() % VERTS as u64) as u32).collect();
        let indices = Box::leak(idx.into_boxed_slice()).as_mut_ptr();
        let slots = std::array::from_fn(|_| Box::leak(vec![0u64; SLOT_BUF / 8].into_boxed_slice()).as_mut_ptr() as *mut u8);
        let mut names: Vec<Vec<u8>> = NAMES.iter().map(|n| format!("{n}\0").into_bytes()).collect();
        for s in ["\0", "glFoo\0", "gl\0", "GL_ARB_multitexture\0", "glBegin \0", "OSMesaCreateContext\0"] {
            names.push(s.as_bytes().to_vec());
        }
        Mem { scratch, pristine: p, indices, slots, names }
    })
}

// ----- the byte stream -------------------------------------------------------

enum Source {
    Prng(u64),
    Bytes(Vec<u8>, usize),
}

/// The state of one fuzz input.
pub struct Fuzz {
    src: Source,
    pub exhausted: bool,
    pub trace: bool,
    learned: Vec<Vec<u32>>,
    s: *mut u8,
    idx: *mut u32,
    ctx: [*mut OsContext; SLOTS],
    quadrics: Vec<*mut GLUquadric>,
    /// The display list being compiled (as far as the harness knows).
    compiling: Option<u32>,
    compile_calls: u32,
    nested: u32,
    in_begin: bool,
    /// Calls made in this input.
    pub calls: u64,
    /// Calls that raised no error, and steps with no current context.
    pub ok_calls: u64,
    pub no_ctx_calls: u64,
    /// Findings other than panics (bad glGetError values).
    pub findings: Vec<String>,
    vertex_ids: Vec<usize>,
}

const INTS: [i32; 14] = [0, 1, 2, 3, 4, 7, 16, 64, 255, 256, 1000, -1, i32::MIN, i32::MAX];
const COUNTS: [i32; 13] = [0, 1, 2, 3, 4, 7, 16, 64, 255, 256, 1000, -1, i32::MIN];
const DIMS: [i32; 11] = [0, 1, 2, 3, 4, 7, 16, 33, 64, -1, i32::MIN];
const FLOATS: [f64; 10] = [0.0, 1.0, -1.0, 0.5, 1e30, -1e30, f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1e-30];

impl Fuzz {
    fn new(src: Source, label: String) -> Fuzz {
        init_process();
        let m = mem();
        // SAFETY: scratch holds SCRATCH bytes; pristine is shorter.
        unsafe { std::ptr::copy_nonoverlapping(m.pristine.as_ptr(), m.scratch, m.pristine.len()) };
        // SAFETY: [FB_AT, SCRATCH) lies inside the scratch allocation.
        unsafe { std::ptr::write_bytes(m.scratch.add(FB_AT), 0, SCRATCH - FB_AT) };
        for s in m.slots {
            // SAFETY: each slot buffer was allocated with SLOT_BUF bytes.
            unsafe { std::ptr::write_bytes(s, 0, SLOT_BUF) };
        }
        *CUR_INPUT.lock().unwrap() = label;
        let vertex_ids = NAMES
            .iter()
            .enumerate()
            .filter(|(_, n)| {
                ["glVertex", "glColor", "glNormal", "glTexCoord", "glMultiTexCoord", "glEdgeFlag", "glIndex", "glEvalCoord",
                    "glEvalPoint", "glFogCoord", "glSecondaryColor", "glMaterial", "glArrayElement", "glCallList", "glRect"]
                    .iter()
                    .any(|p| n.starts_with(p) && !n.contains("Pointer") && !n.starts_with("glCallLists"))
            })
            .map(|(i, _)| i)
            .collect();
        Fuzz {
            src,
            exhausted: false,
            trace: std::env::var("SWGL_FUZZ_TRACE").map(|v| v == "1").unwrap_or(false),
            learned: fuzz_calls::HINTS.iter().map(|h| h.to_vec()).collect(),
            s: m.scratch,
            idx: m.indices,
            ctx: [std::ptr::null_mut(); SLOTS],
            quadrics: Vec::new(),
            compiling: None,
            compile_calls: 0,
            nested: 0,
            in_begin: false,
            calls: 0,
            ok_calls: 0,
            no_ctx_calls: 0,
            findings: Vec::new(),
            vertex_ids,
        }
    }

    pub fn from_seed(seed: u64) -> Fuzz {
        Fuzz::new(Source::Prng(seed.wrapping_mul(0x2545_F491_4F6C_DD1D) | 1), format!("seed {seed}"))
    }

    pub fn from_bytes(bytes: Vec<u8>, label: String) -> Fuzz {
        Fuzz::new(Source::Bytes(bytes, 0), label)
    }

    pub fn byte(&mut self) -> u8 {
        match &mut self.src {
            Source::Prng(x) => {
                *x ^= *x << 13;
                *x ^= *x >> 7;
                *x ^= *x << 17;
                (*x >> 24) as u8
            }
            Source::Bytes(b, pos) => {
                if *pos < b.len() {
                    *pos += 1;
                    b[*pos - 1]
                } else {
                    self.exhausted = true;
                    0
                }
            }
        }
    }
    fn u16(&mut self) -> u16 {
        u16::from(self.byte()) | u16::from(self.byte()) << 8
    }
    fn u32(&mut self) -> u32 {
        u32::from(self.u16()) | u32::from(self.u16()) << 16
    }
    fn pick<T: Copy>(&mut self, v: &[T]) -> T {
        v[self.byte() as usize % v.len()]
    }
    fn below(&mut self, n: u32) -> u32 {
        if n == 0 {
            0
        } else {
            self.u16() as u32 % n
        }
    }

    pub fn log(&self, s: String) {
        eprintln!("[{}] {s}", self.calls);
    }

    // ----- argument decoders (used by fuzz_calls.rs) -------------------------

    pub fn enum_(&mut self, slot: usize) -> u32 {
        let r = self.byte();
        match r {
            0..=119 if !self.learned[slot].is_empty() => {
                let k = self.byte() as usize;
                let l = &self.learned[slot];
                l[k % l.len()]
            }
            0..=199 => GL_ENUMS[self.u16() as usize % GL_ENUMS.len()],
            200..=219 => GL_ENUMS[self.u16() as usize % GL_ENUMS.len()].wrapping_add(if r & 1 == 0 { 1 } else { u32::MAX }),
            220..=233 => self.pick(&[0, 0xFFFF, 0x7FFF_FFFF, 0xFFFF_FFFF]),
            _ => self.below(16),
        }
    }
    pub fn internal_format(&mut self, slot: usize) -> i32 {
        if self.byte() < 40 {
            self.pick(&[1, 2, 3, 4, 0, 5])
        } else {
            self.enum_(slot) as i32
        }
    }
    pub fn learn(&mut self, slot: usize, v: u32) {
        let l = &mut self.learned[slot];
        if l.len() < 96 && !l.contains(&v) {
            l.push(v);
        }
    }
    pub fn bitfield(&mut self) -> u32 {
        match self.byte() % 8 {
            0 => 0,
            1 => 0xFFFF_FFFF,
            2 => 0x000F_FFFF,
            3 => self.u32(),
            _ => {
                let bits = [0x100, 0x200, 0x400, 0x4000, 0x1, 0x2, 0x4, 0x8, 0x10, 0x20, 0x40, 0x80, 0x800, 0x1000, 0x2000, 0x8000, 0x10000];
                let mut m = 0;
                for _ in 0..1 + self.byte() % 3 {
                    m |= self.pick(&bits);
                }
                m
            }
        }
    }
    pub fn boolean(&mut self) -> u8 {
        self.pick(&[0, 1, 1, 0, 2, 255])
    }
    pub fn int_full(&mut self) -> i32 {
        match self.byte() % 4 {
            0 | 1 => self.pick(&INTS),
            2 => self.u32() as i32,
            _ => self.below(72) as i32 - 8,
        }
    }
    pub fn count(&mut self) -> i32 {
        if self.byte() < 160 {
            self.pick(&COUNTS)
        } else {
            self.below(65) as i32
        }
    }
    pub fn dim(&mut self) -> i32 {
        if self.byte() < 160 {
            self.pick(&DIMS)
        } else {
            1 + self.below(64) as i32
        }
    }
    /// A texture image dimension: small, or above every limit (must be refused).
    pub fn tex_dim(&mut self) -> i32 {
        // (Not while compiling a list: the GL copies the client's image then,
        // before it checks the size against the limits.)
        if self.byte() < 16 && self.compiling.is_none() {
            self.pick(&[i32::MAX, 1 << 20, 1 << 16])
        } else {
            self.dim()
        }
    }
    /// A size the GL must clamp or clip (viewport, scissor, CopyPixels).
    pub fn huge_dim(&mut self) -> i32 {
        if self.byte() < 24 {
            self.pick(&[i32::MAX, 1 << 20, 16384, 100000])
        } else {
            self.dim()
        }
    }
    pub fn stride(&mut self) -> i32 {
        self.pick(&[0, 0, 0, 0, 1, 2, 3, 4, 7, 8, 12, 16, 24, 32, 64, 255, 256, -1, i32::MIN])
    }
    pub fn comp_size(&mut self) -> i32 {
        self.pick(&[1, 2, 3, 4, 2, 3, 4, 0, 5, -1, 0x80E1])
    }
    pub fn order(&mut self) -> i32 {
        self.pick(&[0, 1, 2, 3, 4, 7, 16, 30, 31, 32, 40, -1, i32::MIN, i32::MAX, 2, 3, 4])
    }
    pub fn grid_n(&mut self) -> i32 {
        self.pick(&[0, 1, 2, 3, 4, 7, 16, 64, -1, i32::MIN])
    }
    pub fn mesh_i(&mut self) -> i32 {
        self.below(73) as i32 - 2
    }
    pub fn slices(&mut self) -> i32 {
        self.pick(&[0, 1, 2, 3, 4, 7, 16, 64, -1, i32::MIN, 5, 8])
    }
    pub fn border(&mut self) -> i32 {
        self.pick(&[0, 0, 0, 0, 1, 2, -1])
    }
    pub fn list_name(&mut self) -> u32 {
        if self.byte() < 200 {
            1 + self.below(16)
        } else {
            self.pick(&[0, u32::MAX, 0x8000_0000, 17, 100])
        }
    }
    pub fn name_u(&mut self) -> u32 {
        if self.byte() < 200 {
            self.below(8)
        } else {
            self.pick(&[u32::MAX, 0x8000_0000, 100, 1000, 65536])
        }
    }
    pub fn float(&mut self) -> f32 {
        self.double() as f32
    }
    pub fn double(&mut self) -> f64 {
        if self.byte() < 100 {
            self.pick(&FLOATS)
        } else {
            (self.u16() as f64 / 65535.0) * 4.0 - 2.0
        }
    }
    pub fn byte_(&mut self) -> i8 {
        self.byte() as i8
    }
    pub fn ubyte(&mut self) -> u8 {
        self.byte()
    }
    pub fn short(&mut self) -> i16 {
        self.pick(&[0, 1, -1, i16::MIN, i16::MAX, 2, 100, -100])
    }
    pub fn ushort(&mut self) -> u16 {
        self.pick(&[0, 1, 2, u16::MAX, 0x8000, 100])
    }
    pub fn buf_offset(&mut self) -> isize {
        self.pick(&[0, 0, 1, 4, 16, 64, 1000, 4096, -1, isize::MAX, 1 << 40, isize::MIN])
    }
    fn small_off(&mut self) -> usize {
        match self.byte() % 4 {
            0 => 0,
            1 => 8 * self.below(16) as usize,
            2 => 4096,
            _ => 8 * self.below(8192) as usize,
        }
    }
    /// A pointer the GL reads; kind 1 = f32 data, 2 = f64 data, 0 = any.
    pub fn ptr_in(&mut self, kind: u8) -> *mut u8 {
        let base = match kind {
            1 => F32_AT,
            2 => F64_AT,
            _ => self.pick(&[0, F32_AT, F32_AT, F64_AT]),
        };
        let off = self.small_off();
        // SAFETY: base + off stays below SCRATCH (the bases are region starts, off is small).
        unsafe { self.s.add(base + off) }
    }
    /// A pointer the GL writes (or reads).
    pub fn ptr_out(&mut self) -> *mut u8 {
        let off = self.small_off();
        // SAFETY: small_off() is below OUT_END, inside scratch.
        unsafe { self.s.add(off) }
    }
    pub fn ptr_or_null(&mut self, kind: u8) -> *mut u8 {
        if self.byte() < 32 {
            std::ptr::null_mut()
        } else {
            self.ptr_in(kind)
        }
    }
    pub fn quadric(&mut self) -> *mut GLUquadric {
        if self.quadrics.is_empty() || self.byte() < 16 {
            std::ptr::null_mut()
        } else {
            let i = self.byte() as usize % self.quadrics.len();
            self.quadrics[i]
        }
    }
    /// Names a pointer for the trace.
    pub fn pn(&self, p: *const u8) -> String {
        let a = p as usize;
        let s = self.s as usize;
        let i = self.idx as usize;
        if p.is_null() {
            "NULL".into()
        } else if a >= s && a < s + SCRATCH {
            format!("S+{:#x}", a - s)
        } else if a >= i && a < i + INDICES {
            format!("IDX+{:#x}", a - i)
        } else {
            format!("{a:#x}")
        }
    }

    // ----- around every call -------------------------------------------------

    pub fn enter(&mut self, id: usize) {
        if self.trace && !self.in_begin && self.compiling.is_none() {
            let gl_list = self.get_int(0x0B33) as u32;
            if gl_list != 0 {
                self.log(format!("  model differs: GL_LIST_INDEX {gl_list}, harness {:?}", self.compiling));
            }
        }
        CUR_FN.store(id, Ordering::Relaxed);
        PROGRESS.fetch_add(1, Ordering::Relaxed);
        if self.compiling.is_some() {
            self.compile_calls += 1;
        }
    }

    /// After a call: reads glGetError (checking it is an error code); true when
    /// the call raised no error outside Begin/End and list compilation.
    pub fn after(&mut self, id: usize) -> bool {
        self.calls += 1;
        // A GLU or GLUT shape (and stroke text) draws its own glBegin/glEnd
        // pairs: inside an open primitive its glEnd ends that primitive.
        let name = NAMES[id];
        let draws_primitives = matches!(name, "gluSphere" | "gluCylinder" | "gluDisk" | "gluPartialDisk" | "glutStrokeCharacter" | "glutStrokeString")
            || name.starts_with("glutSolid")
            || name.starts_with("glutWire");
        if draws_primitives && self.compiling.is_none() {
            self.in_begin = false;
        }
        let e = gl::glGetError();
        if !GL_ERRORS.contains(&e) {
            let m = format!("glGetError returned {e:#x} after {}", NAMES[id]);
            eprintln!("FINDING: {m}");
            self.findings.push(m);
        }
        if self.compiling.is_some() && self.compile_calls >= LIST_CALLS {
            self.end_list();
        }
        if e == GL_NO_ERROR {
            self.ok_calls += 1;
        }
        e == GL_NO_ERROR && !self.in_begin && self.compiling.is_none()
    }

    fn end_list(&mut self) {
        if self.trace {
            self.log("glEndList()".into());
        }
        gl_arrays::glEndList();
        // Inside a glBegin that GL_COMPILE_AND_EXECUTE executed, glEndList is
        // refused (GL_INVALID_OPERATION): end the primitive, then the list.
        if self.list_open() {
            if self.trace {
                self.log("(refused: glEnd(), glEndList())".into());
            }
            gl::glEnd();
            gl_arrays::glEndList();
        }
        gl::glGetError();
        self.compiling = None;
        self.in_begin = false;
    }

    /// Whether the GL is still compiling a list: GL_LIST_INDEX is not 0, or
    /// the query is refused because a primitive is open (glGetError cannot
    /// tell: inside Begin/End it answers 0).
    fn list_open(&mut self) -> bool {
        let mut v = -1;
        // SAFETY: GL_LIST_INDEX is one integer, written into v.
        unsafe { gl::glGetIntegerv(0x0B33, &mut v) };
        v != 0
    }

    fn get_int(&mut self, pname: u32) -> i32 {
        let mut v = 0;
        // SAFETY: get_int is called only with single-valued pnames.
        unsafe { gl::glGetIntegerv(pname, &mut v) };
        v
    }

    /// A pointer for an array: an offset into the bound buffer object, or client memory.
    fn array_ptr(&mut self, binding: u32) -> *mut u8 {
        if !self.in_begin && self.get_int(binding) != 0 {
            self.pick(&[0usize, 0, 4, 16, 64, 1000, 1 << 20, 0xFFFF_FFFF]) as *mut u8
        } else {
            let base = self.pick(&[1 << 20, F32_AT, F32_AT, F64_AT]);
            let off = 8 * self.below(64) as usize;
            // SAFETY: base + off stays below SCRATCH (the bases are region starts, off is small).
            unsafe { self.s.add(base + off) }
        }
    }
    fn index_ptr(&mut self) -> *mut u8 {
        if !self.in_begin && self.get_int(GL_ELEMENT_ARRAY_BUFFER_BINDING) != 0 {
            self.pick(&[0usize, 0, 4, 16, 1000, 1 << 20, 0x7FFF_FFFF]) as *mut u8
        } else {
            // SAFETY: at most 1 KiB into the 1 MiB index memory.
            unsafe { (self.idx as *mut u8).add(4 * self.below(256) as usize) }
        }
    }
    fn mode(&mut self) -> u32 {
        if self.byte() < 230 {
            self.below(10)
        } else {
            self.pick(&[10, 0xFFFF_FFFF, 0x1200])
        }
    }
    fn draw_max(&self) -> i32 {
        if self.compiling.is_some() {
            64
        } else {
            VERTS
        }
    }
    fn draw_count(&mut self) -> i32 {
        let max = self.draw_max();
        let c = self.pick(&[0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 16, 64, 255, 256, 1000, 4000, -1, i32::MIN]);
        c.min(max)
    }
    fn ty_array(&mut self, slot: usize) -> u32 {
        if self.byte() < 180 {
            self.pick(&[0x1400, 0x1401, 0x1402, 0x1403, 0x1404, 0x1405, 0x1406, 0x140A, 0x1406, 0x1406])
        } else {
            self.enum_(slot)
        }
    }
    fn ty_index(&mut self) -> u32 {
        self.pick(&[0x1401, 0x1403, 0x1405, 0x1401, 0x1403, 0x1405, 0x1406, 0])
    }
    fn args_area(&mut self) -> *mut u8 {
        // SAFETY: ARGS_AT < SCRATCH.
        unsafe { self.s.add(ARGS_AT) }
    }
}

/// Traces, counts and makes one call of a custom decoder.
macro_rules! call {
    ($f:ident, $id:expr, $call:expr, $fmt:literal $(, $a:expr)*) => {{
        if $f.trace {
            $f.log(format!(concat!("{}(", $fmt, ")"), NAMES[$id] $(, $a)*));
        }
        $f.enter($id);
        #[allow(unused_unsafe)]
        // SAFETY: the decoders keep every pointer argument inside the harness's static memory, sized for the call.
        let r = unsafe { $call };
        let ok = $f.after($id);
        (r, ok)
    }};
}

// ----- custom decoders -------------------------------------------------------

impl Fuzz {
    pub fn custom_glBegin(&mut self, id: usize) {
        self.dump_arrays();
        let m = self.mode();
        let in_list = self.compiling.is_some();
        let was = self.in_begin;
        let (_, ok) = call!(self, id, gl::glBegin(m), "{:#x}", m);
        // (A glBegin can be refused with a valid mode: GL_INVALID_OPERATION
        // while a buffer object an enabled array reads is mapped.)
        if ok && !in_list && !was {
            self.in_begin = true;
        }
    }
    pub fn custom_glEnd(&mut self, id: usize) {
        let was = self.in_begin;
        self.in_begin = false;
        call!(self, id, gl::glEnd(), "");
        let _ = was;
    }
    pub fn custom_glDrawArrays(&mut self, id: usize) {
        self.dump_arrays();
        let m = self.mode();
        let first = self.pick(&[0, 0, 0, 1, 2, 3, 7, 16, 100, 4000, -1, i32::MIN]);
        let mut count = self.draw_count();
        if first >= 0 && count > 0 && first + count > VERTS {
            count = VERTS - first;
        }
        call!(self, id, gl_arrays::glDrawArrays(m, first, count), "{:#x}, {}, {}", m, first, count);
    }
    pub fn custom_glDrawElements(&mut self, id: usize) {
        self.dump_arrays();
        let m = self.mode();
        let count = self.draw_count();
        let ty = self.ty_index();
        let p = self.index_ptr();
        call!(self, id, gl_arrays::glDrawElements(m, count, ty, p as _), "{:#x}, {}, {:#x}, {}", m, count, ty, self.pn(p));
    }
    pub fn custom_glDrawRangeElements(&mut self, id: usize) {
        self.dump_arrays();
        let m = self.mode();
        let start = self.pick(&[0u32, 0, 1, 3, 16, 4095, u32::MAX, 2000]);
        let end = self.pick(&[0u32, 4095, 4095, 3, 16, 100, u32::MAX, 2000]);
        let count = self.draw_count();
        let ty = self.ty_index();
        let p = self.index_ptr();
        call!(self, id, gl_arrays::glDrawRangeElements(m, start, end, count, ty, p as _), "{:#x}, {}, {}, {}, {:#x}, {}", m, start, end, count, ty, self.pn(p));
    }
    /// Logs the enabled arrays (trace mode, before a draw).
    fn dump_arrays(&mut self) {
        if !self.trace || self.in_begin {
            return;
        }
        // (enable, pointer, size, type, stride, buffer binding)
        let arrays = [
            ("vertex", 0x8074, 0x808E, 0x807A, 0x807B, 0x807C, 0x8896),
            ("normal", 0x8075, 0x808F, 0, 0x807E, 0x807F, 0x8897),
            ("color", 0x8076, 0x8090, 0x8081, 0x8082, 0x8083, 0x8898),
            ("index", 0x8077, 0x8091, 0, 0x8085, 0x8086, 0x8899),
            ("texcoord", 0x8078, 0x8092, 0x8088, 0x8089, 0x808A, 0x889A),
            ("edge", 0x8079, 0x8093, 0, 0, 0x808C, 0x889B),
            ("fog", 0x8457, 0x8456, 0, 0x8454, 0x8455, 0x889D),
            ("secondary", 0x845E, 0x845D, 0x845A, 0x845B, 0x845C, 0x889C),
        ];
        for (name, en, ptr, size, ty, stride, buf) in arrays {
            if gl::glIsEnabled(en) == 0 {
                continue;
            }
            let mut p: *mut c_void = std::ptr::null_mut();
            // SAFETY: glGetPointerv writes one pointer into p.
            unsafe { gl_arrays::glGetPointerv(ptr, &mut p) };
            let g = |s: &mut Self, q: u32| if q == 0 { -1 } else { s.get_int(q) };
            let (sz, t, st, b) = (g(self, size), g(self, ty), g(self, stride), g(self, buf));
            self.log(format!("  array {name}: {} size {sz} type {t:#x} stride {st} buffer {b}", self.pn(p as *const u8)));
        }
        gl::glGetError();
    }

    /// After glDeleteBuffers or glPopClientAttrib: an array whose buffer was
    /// deleted keeps its pointer, now a client address (any GL would read
    /// there); point such arrays back into the scratch memory.
    pub fn sanitize_arrays(&mut self) {
        if self.in_begin {
            return;
        }
        let s0 = self.s as usize;
        let outside = |p: *mut c_void| !(p as usize >= s0 && (p as usize) < s0 + SCRATCH);
        // SAFETY: F32_AT < SCRATCH.
        let base = unsafe { self.s.add(F32_AT) } as *const c_void;
        let mut units = 0;
        let active = self.get_int(0x84E1);
        // SAFETY: GL_MAX_TEXTURE_UNITS is one integer.
        unsafe { gl::glGetIntegerv(0x84E2, &mut units) };
        for unit in 0..units.clamp(1, 8) as u32 {
            swgl::capi::gl_tex::glClientActiveTexture(0x84C0 + unit);
            let mut p: *mut c_void = std::ptr::null_mut();
            // SAFETY: glGetPointerv writes one pointer into p.
            unsafe { gl_arrays::glGetPointerv(0x8092, &mut p) };
            if self.get_int(0x889A) == 0 && outside(p) {
                let (sz, t, st) = (self.get_int(0x8088), self.get_int(0x8089) as u32, self.get_int(0x808A));
                gl_arrays::glTexCoordPointer(sz, t, st, base);
            }
        }
        swgl::capi::gl_tex::glClientActiveTexture(active as u32);
        // (pointer, size, type, stride, binding) of the other arrays.
        let arrays = [
            (0x808E, 0x807A, 0x807B, 0x807C, 0x8896),
            (0x808F, 0, 0x807E, 0x807F, 0x8897),
            (0x8090, 0x8081, 0x8082, 0x8083, 0x8898),
            (0x8091, 0, 0x8085, 0x8086, 0x8899),
            (0x8093, 0, 0, 0x808C, 0x889B),
            (0x8456, 0, 0x8454, 0x8455, 0x889D),
            (0x845D, 0x845A, 0x845B, 0x845C, 0x889C),
        ];
        for (k, (ptr, size, ty, stride, buf)) in arrays.into_iter().enumerate() {
            let mut p: *mut c_void = std::ptr::null_mut();
            // SAFETY: glGetPointerv writes one pointer into p.
            unsafe { gl_arrays::glGetPointerv(ptr, &mut p) };
            if self.get_int(buf) != 0 || !outside(p) {
                continue;
            }
            let g = |s: &mut Self, q: u32| if q == 0 { 0 } else { s.get_int(q) };
            let (sz, t, st) = (g(self, size), g(self, ty) as u32, g(self, stride));
            match k {
                0 => gl_arrays::glVertexPointer(sz, t, st, base),
                1 => gl_arrays::glNormalPointer(t, st, base),
                2 => gl_arrays::glColorPointer(sz, t, st, base),
                3 => gl_arrays::glIndexPointer(t, st, base),
                4 => gl_arrays::glEdgeFlagPointer(st, base),
                5 => gl_arrays::glFogCoordPointer(t, st, base),
                _ => gl_arrays::glSecondaryColorPointer(sz, t, st, base),
            }
        }
        gl::glGetError();
        if self.trace {
            self.log("(sanitized array pointers)".into());
        }
    }

    pub fn custom_glArrayElement(&mut self, id: usize) {
        self.dump_arrays();
        let i = if self.byte() < 200 { self.below(64) as i32 } else { self.pick(&[-1, -4, 4095, 1000]) };
        call!(self, id, gl_arrays::glArrayElement(i), "{}", i);
    }
    fn multi_arrays(&mut self) -> (u32, *mut i32, *mut i32, i32) {
        let m = self.mode();
        let n = self.pick(&[0, 1, 2, 3, 8, -1, 1, 2]);
        let a = self.args_area() as *mut i32;
        let max = self.draw_max().min(256);
        for k in 0..8 {
            let first = self.pick(&[0, 1, 2, 100, 3000, -1]);
            let c = self.pick(&[0, 1, 2, 3, 4, 6, 16, 64, 256, -1]).min(max);
            // SAFETY: k < 8: inside the args area (at most 64 + 8 pointers used).
            unsafe {
                *a.add(k) = first;
                *a.add(8 + k) = c;
            }
        }
        // SAFETY: the args area holds far more than 8 + 8 i32 values.
        (m, a, unsafe { a.add(8) }, n)
    }
    pub fn custom_glMultiDrawArrays(&mut self, id: usize) {
        let (m, first, count, n) = self.multi_arrays();
        call!(self, id, gl_arrays::glMultiDrawArrays(m, first as _, count as _, n), "{:#x}, [first], [count], {}", m, n);
    }
    pub fn custom_glMultiDrawArraysEXT(&mut self, id: usize) {
        let (m, first, count, n) = self.multi_arrays();
        call!(self, id, gl_ext::glMultiDrawArraysEXT(m, first as _, count as _, n), "{:#x}, [first], [count], {}", m, n);
    }
    fn multi_elements(&mut self) -> (u32, *mut i32, u32, *mut *const c_void, i32) {
        let m = self.mode();
        let n = self.pick(&[0, 1, 2, 3, 8, -1, 1, 2]);
        let ty = self.ty_index();
        let counts = self.args_area() as *mut i32;
        // SAFETY: 64 bytes into the 1 MiB args area.
        let ptrs = unsafe { self.args_area().add(64) } as *mut *const c_void;
        let max = self.draw_max().min(256);
        for k in 0..8 {
            let c = self.pick(&[0, 1, 2, 3, 4, 6, 16, 64, 256, -1]).min(max);
            let p = self.index_ptr();
            // SAFETY: k < 8: inside the args area (at most 64 + 8 pointers used).
            unsafe {
                *counts.add(k) = c;
                *ptrs.add(k) = p as *const c_void;
            }
        }
        (m, counts, ty, ptrs, n)
    }
    pub fn custom_glMultiDrawElements(&mut self, id: usize) {
        let (m, c, ty, p, n) = self.multi_elements();
        call!(self, id, gl_arrays::glMultiDrawElements(m, c as _, ty, p as _, n), "{:#x}, [count], {:#x}, [indices], {}", m, ty, n);
    }
    pub fn custom_glMultiDrawElementsEXT(&mut self, id: usize) {
        let (m, c, ty, p, n) = self.multi_elements();
        call!(self, id, gl_ext::glMultiDrawElementsEXT(m, c as _, ty, p as _, n), "{:#x}, [count], {:#x}, [indices], {}", m, ty, n);
    }

    // Array pointers: (size,) type, stride, pointer.
    pub fn custom_glVertexPointer(&mut self, id: usize) {
        let (s, t, st) = (self.comp_size(), self.ty_array(0), self.stride());
        let p = self.array_ptr(GL_ARRAY_BUFFER_BINDING);
        call!(self, id, gl_arrays::glVertexPointer(s, t, st, p as _), "{}, {:#x}, {}, {}", s, t, st, self.pn(p));
    }
    pub fn custom_glColorPointer(&mut self, id: usize) {
        let (s, t, st) = (self.comp_size(), self.ty_array(1), self.stride());
        let p = self.array_ptr(GL_ARRAY_BUFFER_BINDING);
        call!(self, id, gl_arrays::glColorPointer(s, t, st, p as _), "{}, {:#x}, {}, {}", s, t, st, self.pn(p));
    }
    pub fn custom_glTexCoordPointer(&mut self, id: usize) {
        let (s, t, st) = (self.comp_size(), self.ty_array(2), self.stride());
        let p = self.array_ptr(GL_ARRAY_BUFFER_BINDING);
        call!(self, id, gl_arrays::glTexCoordPointer(s, t, st, p as _), "{}, {:#x}, {}, {}", s, t, st, self.pn(p));
    }
    pub fn custom_glSecondaryColorPointer(&mut self, id: usize) {
        let (s, t, st) = (self.comp_size(), self.ty_array(3), self.stride());
        let p = self.array_ptr(GL_ARRAY_BUFFER_BINDING);
        call!(self, id, gl_arrays::glSecondaryColorPointer(s, t, st, p as _), "{}, {:#x}, {}, {}", s, t, st, self.pn(p));
    }
    pub fn custom_glNormalPointer(&mut self, id: usize) {
        let (t, st) = (self.ty_array(4), self.stride());
        let p = self.array_ptr(GL_ARRAY_BUFFER_BINDING);
        call!(self, id, gl_arrays::glNormalPointer(t, st, p as _), "{:#x}, {}, {}", t, st, self.pn(p));
    }
    pub fn custom_glIndexPointer(&mut self, id: usize) {
        let (t, st) = (self.ty_array(5), self.stride());
        let p = self.array_ptr(GL_ARRAY_BUFFER_BINDING);
        call!(self, id, gl_arrays::glIndexPointer(t, st, p as _), "{:#x}, {}, {}", t, st, self.pn(p));
    }
    pub fn custom_glFogCoordPointer(&mut self, id: usize) {
        let (t, st) = (self.ty_array(6), self.stride());
        let p = self.array_ptr(GL_ARRAY_BUFFER_BINDING);
        call!(self, id, gl_arrays::glFogCoordPointer(t, st, p as _), "{:#x}, {}, {}", t, st, self.pn(p));
    }
    pub fn custom_glEdgeFlagPointer(&mut self, id: usize) {
        let st = self.stride();
        let p = self.array_ptr(GL_ARRAY_BUFFER_BINDING);
        call!(self, id, gl_arrays::glEdgeFlagPointer(st, p as _), "{}, {}", st, self.pn(p));
    }
    pub fn custom_glInterleavedArrays(&mut self, id: usize) {
        let f = if self.byte() < 200 { 0x2A20 + self.below(14) } else { self.enum_(7) };
        let st = self.stride();
        let p = self.array_ptr(GL_ARRAY_BUFFER_BINDING);
        call!(self, id, gl_arrays::glInterleavedArrays(f, st, p as _), "{:#x}, {}, {}", f, st, self.pn(p));
    }
    pub fn custom_glVertexPointerEXT(&mut self, id: usize) {
        let (s, t, st, n) = (self.comp_size(), self.ty_array(0), self.stride(), self.count());
        let p = self.array_ptr(GL_ARRAY_BUFFER_BINDING);
        call!(self, id, gl_ext::glVertexPointerEXT(s, t, st, n, p as _), "{}, {:#x}, {}, {}, {}", s, t, st, n, self.pn(p));
    }
    pub fn custom_glColorPointerEXT(&mut self, id: usize) {
        let (s, t, st, n) = (self.comp_size(), self.ty_array(1), self.stride(), self.count());
        let p = self.array_ptr(GL_ARRAY_BUFFER_BINDING);
        call!(self, id, gl_ext::glColorPointerEXT(s, t, st, n, p as _), "{}, {:#x}, {}, {}, {}", s, t, st, n, self.pn(p));
    }
    pub fn custom_glTexCoordPointerEXT(&mut self, id: usize) {
        let (s, t, st, n) = (self.comp_size(), self.ty_array(2), self.stride(), self.count());
        let p = self.array_ptr(GL_ARRAY_BUFFER_BINDING);
        call!(self, id, gl_ext::glTexCoordPointerEXT(s, t, st, n, p as _), "{}, {:#x}, {}, {}, {}", s, t, st, n, self.pn(p));
    }
    pub fn custom_glNormalPointerEXT(&mut self, id: usize) {
        let (t, st, n) = (self.ty_array(4), self.stride(), self.count());
        let p = self.array_ptr(GL_ARRAY_BUFFER_BINDING);
        call!(self, id, gl_ext::glNormalPointerEXT(t, st, n, p as _), "{:#x}, {}, {}, {}", t, st, n, self.pn(p));
    }
    pub fn custom_glIndexPointerEXT(&mut self, id: usize) {
        let (t, st, n) = (self.ty_array(5), self.stride(), self.count());
        let p = self.array_ptr(GL_ARRAY_BUFFER_BINDING);
        call!(self, id, gl_ext::glIndexPointerEXT(t, st, n, p as _), "{:#x}, {}, {}, {}", t, st, n, self.pn(p));
    }
    pub fn custom_glEdgeFlagPointerEXT(&mut self, id: usize) {
        let (st, n) = (self.stride(), self.count());
        let p = self.array_ptr(GL_ARRAY_BUFFER_BINDING);
        call!(self, id, gl_ext::glEdgeFlagPointerEXT(st, n, p as _), "{}, {}, {}", st, n, self.pn(p));
    }

    // Display lists: names called while compiling are below the list's own, at
    // most one per list, so that replaying a list is bounded (no cycles).
    pub fn custom_glNewList(&mut self, id: usize) {
        let name = self.list_name();
        let mode = self.pick(&[0x1300, 0x1301, 0x1300, 0x1301, 0, 0x1302]);
        let (_, ok) = call!(self, id, gl_arrays::glNewList(name, mode), "{}, {:#x}", name, mode);
        if ok {
            self.compiling = Some(name);
            self.compile_calls = 0;
            self.nested = 0;
        }
    }
    pub fn custom_glEndList(&mut self, id: usize) {
        call!(self, id, gl_arrays::glEndList(), "");
        // Refused inside a glBegin that GL_COMPILE_AND_EXECUTE executed: the
        // list stays open (and is ended after LIST_CALLS calls).
        if self.compiling.is_some() && !self.list_open() {
            self.compiling = None;
        }
    }
    pub fn custom_glCallList(&mut self, id: usize) {
        let name = match self.compiling {
            Some(l) if self.nested == 0 && l > 1 => {
                self.nested += 1;
                1 + self.below(l.min(0x10000) - 1)
            }
            Some(_) => 0,
            None => self.list_name(),
        };
        call!(self, id, gl_arrays::glCallList(name), "{}", name);
    }
    pub fn custom_glCallLists(&mut self, id: usize) {
        if self.compiling.is_some() {
            return self.custom_glCallList(fuzz_calls::id("glCallList"));
        }
        let n = self.pick(&[0, 1, 2, 3, 8, -1, 4]);
        let ty = if self.byte() < 220 { 0x1400 + self.below(10) } else { self.enum_(8) };
        let p = self.args_area();
        for k in 0..32 {
            let b = self.below(20) as u8;
            // SAFETY: k < 32, inside the args area.
            unsafe { *p.add(k) = if ty >= 0x1407 && k % 2 == 0 { 0 } else { b } };
        }
        // SAFETY: the 32 name bytes just written in the args area.
        call!(self, id, gl_arrays::glCallLists(n, ty, p as _), "{}, {:#x}, [{:?}]", n, ty, unsafe { std::slice::from_raw_parts(p, 32) });
    }
    pub fn custom_glSelectBuffer(&mut self, id: usize) {
        let n = self.count();
        // SAFETY: FB_AT < SCRATCH.
        let p = unsafe { self.s.add(FB_AT) };
        call!(self, id, gl_select::glSelectBuffer(n, p as _), "{}, {}", n, self.pn(p));
    }
    pub fn custom_glFeedbackBuffer(&mut self, id: usize) {
        let n = self.count();
        let ty = if self.byte() < 200 { 0x0600 + self.below(5) } else { self.enum_(9) };
        // SAFETY: FB_AT + 1 MiB < SCRATCH.
        let p = unsafe { self.s.add(FB_AT + (1 << 20)) };
        call!(self, id, gl_select::glFeedbackBuffer(n, ty, p as _), "{}, {:#x}, {}", n, ty, self.pn(p));
    }
    fn buffer_args(&mut self, sub: bool) -> (u32, isize, isize, *mut u8, u32) {
        let target = if self.byte() < 200 { self.pick(&[0x8892, 0x8893]) } else { self.enum_(10) };
        let null = !sub && self.byte() < 64;
        let mut sizes = vec![0isize, 1, 4, 16, 64, 1000, 4096, 65536, INDICES as isize, -1];
        if null {
            sizes.extend([i32::MAX as isize, 1 << 40, isize::MAX]);
        }
        let size = self.pick(&sizes);
        let offset = self.buf_offset();
        let data = if null { std::ptr::null_mut() } else { self.idx as *mut u8 };
        let usage = if self.byte() < 200 { 0x88E0 + self.below(11) } else { self.enum_(11) };
        (target, offset, size, data, usage)
    }
    pub fn custom_glBufferData(&mut self, id: usize) {
        let (t, _, s, d, u) = self.buffer_args(false);
        call!(self, id, gl_buffer::glBufferData(t, s, d as _, u), "{:#x}, {}, {}, {:#x}", t, s, self.pn(d), u);
    }
    pub fn custom_glBufferDataARB(&mut self, id: usize) {
        let (t, _, s, d, u) = self.buffer_args(false);
        call!(self, id, gl_buffer::glBufferDataARB(t, s, d as _, u), "{:#x}, {}, {}, {:#x}", t, s, self.pn(d), u);
    }
    pub fn custom_glBufferSubData(&mut self, id: usize) {
        let (t, o, s, d, _) = self.buffer_args(true);
        call!(self, id, gl_buffer::glBufferSubData(t, o, s, d as _), "{:#x}, {}, {}, {}", t, o, s, self.pn(d));
    }
    pub fn custom_glBufferSubDataARB(&mut self, id: usize) {
        let (t, o, s, d, _) = self.buffer_args(true);
        call!(self, id, gl_buffer::glBufferSubDataARB(t, o, s, d as _), "{:#x}, {}, {}, {}", t, o, s, self.pn(d));
    }
    fn store_pname(&mut self) -> u32 {
        if self.byte() < 220 {
            self.pick(&[0x0CF0, 0x0CF1, 0x0CF2, 0x0CF3, 0x0CF4, 0x0CF5, 0x806D, 0x806E, 0x0D00, 0x0D01, 0x0D02, 0x0D03, 0x0D04, 0x0D05, 0x806B, 0x806C])
        } else {
            self.enum_(12)
        }
    }
    pub fn custom_glPixelStorei(&mut self, id: usize) {
        let p = self.store_pname();
        let v = self.pick(&[0, 1, 2, 3, 4, 5, 7, 8, 16, 32, -1, 0, 1, 4, 8]);
        call!(self, id, gl::glPixelStorei(p, v), "{:#x}, {}", p, v);
    }
    pub fn custom_glPixelStoref(&mut self, id: usize) {
        let p = self.store_pname();
        let v = self.pick(&[0.0f32, 1.0, 2.0, 4.0, 8.0, 0.5, 1.5, 3.7, -0.5, -1.0, 31.6]);
        call!(self, id, gl::glPixelStoref(p, v), "{:#x}, {}", p, v);
    }

    // GLU objects.
    pub fn custom_gluNewQuadric(&mut self, id: usize) {
        if self.quadrics.len() >= 4 {
            return self.custom_gluDeleteQuadric(fuzz_calls::id("gluDeleteQuadric"));
        }
        let (q, _) = call!(self, id, glu::gluNewQuadric(), "");
        if !q.is_null() {
            self.quadrics.push(q);
        }
    }
    pub fn custom_gluDeleteQuadric(&mut self, id: usize) {
        let q = if self.quadrics.is_empty() || self.byte() < 32 {
            std::ptr::null_mut()
        } else {
            let i = self.byte() as usize % self.quadrics.len();
            self.quadrics.swap_remove(i)
        };
        call!(self, id, glu::gluDeleteQuadric(q), "{}", if q.is_null() { "NULL" } else { "q" });
    }
    pub fn custom_gluQuadricCallback(&mut self, id: usize) {
        unsafe extern "C" fn on_error() {}
        let q = self.quadric();
        let which = self.pick(&[100103u32, 100103, 0, 100100]);
        let cb: glu::GLUfuncptr = if self.byte() < 128 { Some(on_error) } else { None };
        call!(self, id, glu::gluQuadricCallback(q, which, cb), "q, {}, cb", which);
    }
    /// A GLUT font handle: one of the nine, a small id (freeglut on Windows
    /// passes those), or an address that is no font (never dereferenced).
    pub fn font(&mut self) -> *mut u8 {
        use swgl::capi::glut as g;
        let fonts: [*const g::FontSymbol; 9] = [
            &g::glutStrokeRoman,
            &g::glutStrokeMonoRoman,
            &g::glutBitmap9By15,
            &g::glutBitmap8By13,
            &g::glutBitmapTimesRoman10,
            &g::glutBitmapTimesRoman24,
            &g::glutBitmapHelvetica10,
            &g::glutBitmapHelvetica12,
            &g::glutBitmapHelvetica18,
        ];
        match self.byte() {
            0..=199 => fonts[self.below(9) as usize] as *mut u8,
            200..=229 => self.below(12) as usize as *mut u8,
            // SAFETY: inside the scratch memory (and only compared, never read).
            _ => unsafe { self.s.add(64) },
        }
    }
    /// A NUL-terminated string for GLUT's text and name parameters, or NULL.
    pub fn glut_string(&mut self) -> *const u8 {
        const LONG: &[u8; 301] = &{
            let mut b = [b'W'; 301];
            b[150] = b'\n';
            b[300] = 0;
            b
        };
        let all: [&[u8]; 8] = [b"Hello, GLUT\0", b"\0", b"a\nb\n\nc\0", b"\x01\x7f\x80\xff \t\0", LONG, b"GL_ARB_multitexture\0", b"glutSolidTeapot\0", b"glBegin\0"];
        if self.byte() < 12 {
            return std::ptr::null();
        }
        all[self.below(all.len() as u32) as usize].as_ptr()
    }
    pub fn custom_glutSolidSierpinskiSponge(&mut self, id: usize) {
        self.sponge(id, false)
    }
    pub fn custom_glutWireSierpinskiSponge(&mut self, id: usize) {
        self.sponge(id, true)
    }
    fn sponge(&mut self, id: usize, wire: bool) {
        use swgl::capi::glut as g;
        // Levels up to 5 (1024 tetrahedra), the refused negative and huge ones.
        let levels = self.pick(&[0, 1, 2, 3, 5, -1, i32::MIN, 40, i32::MAX]);
        // The offset: NULL, or 3 doubles of the scratch memory (any bits).
        let off = if self.byte() < 32 { std::ptr::null_mut() } else { self.args_area() as *mut f64 };
        let scale = self.double();
        if wire {
            call!(self, id, g::glutWireSierpinskiSponge(levels, off, scale), "{}, off, {}", levels, scale);
        } else {
            call!(self, id, g::glutSolidSierpinskiSponge(levels, off, scale), "{}, off, {}", levels, scale);
        }
    }
    pub fn custom_gluCheckExtension(&mut self, id: usize) {
        let a = self.pick(&[&b"GL_ARB_multitexture\0"[..], b"\0", b"GLU_EXT_nurbs_tessellator\0", b"GL_ARB\0"]);
        let b = self.pick(&[&b"GL_ARB_multitexture GL_EXT_abgr\0"[..], b"\0", b"  GL_ARB  \0", b"GL_ARB_multitexture\0"]);
        call!(self, id, glu::gluCheckExtension(a.as_ptr(), b.as_ptr()), "{:?}, {:?}", a, b);
    }

    // OSMesa: contexts live in SLOTS slots, each with its own colour buffer.
    fn free_slot(&mut self) -> Option<usize> {
        self.ctx.iter().position(|c| c.is_null())
    }
    fn format(&mut self) -> u32 {
        self.pick(&[osm::OSMESA_RGBA, osm::OSMESA_RGBA, osm::OSMESA_BGRA, osm::OSMESA_ARGB, osm::OSMESA_RGB, osm::OSMESA_BGR, osm::OSMESA_RGB_565, 0x1900, 0, 3, 6, 0xFFFF, u32::MAX])
    }
    fn store_ctx(&mut self, c: *mut OsContext) {
        if c.is_null() {
            return;
        }
        match self.free_slot() {
            Some(i) => self.ctx[i] = c,
            // SAFETY: c was just created and is owned by no slot.
            None => unsafe { osm::OSMesaDestroyContext(c) },
        }
    }
    pub fn custom_OSMesaCreateContext(&mut self, id: usize) {
        if self.free_slot().is_none() {
            return;
        }
        let f = self.format();
        let (c, _) = call!(self, id, osm::OSMesaCreateContext(f, std::ptr::null_mut()), "{:#x}, NULL", f);
        self.store_ctx(c);
    }
    pub fn custom_OSMesaCreateContextExt(&mut self, id: usize) {
        if self.free_slot().is_none() {
            return;
        }
        let f = self.format();
        let d = self.pick(&[0, 16, 24, 32, 24, 33, -1, 1, 8, i32::MAX]);
        let s = self.pick(&[0, 8, 8, 1, 16, -1, 9]);
        let a = self.pick(&[0, 0, 16, 32, 64, -1, 1000]);
        let share = self.ctx[self.byte() as usize % SLOTS];
        let (c, _) = call!(self, id, osm::OSMesaCreateContextExt(f, d, s, a, share), "{:#x}, {}, {}, {}, share", f, d, s, a);
        self.store_ctx(c);
    }
    pub fn custom_OSMesaCreateContextAttribs(&mut self, id: usize) {
        if self.free_slot().is_none() {
            return;
        }
        let p = self.args_area() as *mut i32;
        let n = self.below(7) as usize;
        for k in 0..n {
            let key = self.pick(&[0x22, 0x30, 0x31, 0x32, 0x33, 0x36, 0x37, 0x23, 0x99, 0x34]);
            let v = match key {
                0x22 => self.format() as i32,
                0x33 => self.pick(&[0x34, 0x35, 0x36, 0, -1]),
                0x36 | 0x37 => self.pick(&[0, 1, 2, 3, 4, 5, -1]),
                _ => self.pick(&[0, 1, 8, 16, 24, 32, -1, 1000]),
            };
            // SAFETY: k < 32 attribute pairs: inside the args area.
            unsafe {
                *p.add(2 * k) = key;
                *p.add(2 * k + 1) = v;
            }
        }
        // SAFETY: n <= 32 attribute pairs, inside the args area.
        unsafe { *p.add(2 * n) = 0 };
        // SAFETY: the 2n + 1 values just written.
        let attribs: Vec<i32> = (0..2 * n + 1).map(|k| unsafe { *p.add(k) }).collect();
        let (c, _) = call!(self, id, osm::OSMesaCreateContextAttribs(p, std::ptr::null_mut()), "{:?}, NULL", attribs);
        self.store_ctx(c);
    }
    pub fn custom_OSMesaDestroyContext(&mut self, id: usize) {
        let i = self.byte() as usize % (SLOTS + 1);
        let c = if i == SLOTS { std::ptr::null_mut() } else { std::mem::replace(&mut self.ctx[i], std::ptr::null_mut()) };
        let current = c == osm::OSMesaGetCurrentContext();
        call!(self, id, osm::OSMesaDestroyContext(c), "slot {}", i);
        if current {
            self.in_begin = false;
            self.compiling = None;
        }
    }
    pub fn custom_OSMesaMakeCurrent(&mut self, id: usize) {
        let i = if self.byte() < 16 { SLOTS } else { self.byte() as usize % SLOTS };
        let (c, buf) = if i == SLOTS { (std::ptr::null_mut(), std::ptr::null_mut()) } else { (self.ctx[i], mem().slots[i]) };
        let buf = if self.byte() < 8 { if buf.is_null() { mem().slots[0] } else { std::ptr::null_mut() } } else { buf };
        let ty = self.pick(&[0x1401u32, 0x1401, 0x1401, 0x8363, 0x1406, 0x1403, 0]);
        let mut dim = || if self.byte() < 240 { 1 + self.below(64) as i32 } else { self.pick(&[0, -1, 16385, i32::MAX, i32::MIN]) };
        let (w, h) = (dim(), dim());
        // The harness models one list compilation: end it before switching
        // (a context left compiling would take any glCallList, cycles included).
        if self.compiling.is_some() {
            self.end_list();
        }
        let (ok, _) = call!(self, id, osm::OSMesaMakeCurrent(c, buf as _, ty, w, h), "slot {}, buf, {:#x}, {}, {}", i, ty, w, h);
        if ok != 0 {
            self.in_begin = false;
            self.compiling = None;
        }
    }
    pub fn custom_OSMesaGetCurrentContext(&mut self, id: usize) {
        call!(self, id, osm::OSMesaGetCurrentContext(), "");
    }
    pub fn custom_OSMesaPixelStore(&mut self, id: usize) {
        let p = self.pick(&[0x10, 0x11, 0x10, 0x11, 0, 0x12, -1]);
        let v = if p == 0x10 { self.pick(&[0, 0, 1, 7, 32, 64, -1]) } else { self.int_full() };
        call!(self, id, osm::OSMesaPixelStore(p, v), "{:#x}, {}", p, v);
    }
    pub fn custom_OSMesaGetIntegerv(&mut self, id: usize) {
        let p = self.pick(&[0x10, 0x11, 0x20, 0x21, 0x22, 0x23, 0x24, 0x25, 0, -1, 0x30]);
        let out = self.ptr_out();
        call!(self, id, osm::OSMesaGetIntegerv(p, out as _), "{:#x}, {}", p, self.pn(out));
    }
    fn some_ctx(&mut self) -> *mut OsContext {
        let i = self.byte() as usize % (SLOTS + 1);
        if i == SLOTS {
            osm::OSMesaGetCurrentContext()
        } else {
            self.ctx[i]
        }
    }
    pub fn custom_OSMesaGetDepthBuffer(&mut self, id: usize) {
        let c = self.some_ctx();
        let o = self.ptr_out();
        call!(self, id, osm::OSMesaGetDepthBuffer(c, o as _, o.add(8) as _, o.add(16) as _, o.add(24) as _), "ctx, {}", self.pn(o));
    }
    pub fn custom_OSMesaGetColorBuffer(&mut self, id: usize) {
        let c = self.some_ctx();
        let o = self.ptr_out();
        call!(self, id, osm::OSMesaGetColorBuffer(c, o as _, o.add(8) as _, o.add(16) as _, o.add(24) as _), "ctx, {}", self.pn(o));
    }
    pub fn custom_OSMesaGetProcAddress(&mut self, id: usize) {
        let names = &mem().names;
        let n = &names[self.u16() as usize % names.len()];
        let np = if self.byte() < 8 { std::ptr::null() } else { n.as_ptr() };
        call!(self, id, osm::OSMesaGetProcAddress(np as _), "{:?}", String::from_utf8_lossy(n));
    }
    pub fn custom_OSMesaColorClamp(&mut self, id: usize) {
        let b = self.boolean();
        call!(self, id, osm::OSMesaColorClamp(b), "{}", b);
    }
    pub fn custom_OSMesaPostprocess(&mut self, id: usize) {
        let c = self.some_ctx();
        let e = self.int_full() as u32;
        call!(self, id, osm::OSMesaPostprocess(c, b"pp_jimenezmlaa\0".as_ptr() as _, e), "ctx, \"pp_jimenezmlaa\", {}", e);
    }

    // ----- scenarios -----------------------------------------------------------

    /// One step: a random entry point, or a short scenario.
    pub fn step(&mut self) {
        if osm::OSMesaGetCurrentContext().is_null() {
            self.no_ctx_calls += 1;
            if self.byte() < 48 {
                return self.recover_context();
            }
        }
        let r = self.byte();
        match r {
            0..=219 => {
                let id = self.u16() as usize % NAMES.len();
                fuzz_calls::call(self, id);
            }
            220..=239 => self.primitive(),
            240..=245 => self.texture(),
            246..=249 => {
                let id = fuzz_calls::id(self.pick(&["glNewList", "glCallList", "glCallLists", "glEndList", "glDeleteLists", "glGenLists"]));
                fuzz_calls::call(self, id);
            }
            250..=251 => {
                let id = fuzz_calls::id(self.pick(&["glRenderMode", "glSelectBuffer", "glFeedbackBuffer", "glInitNames", "glPushName", "glLoadName", "glPassThrough"]));
                fuzz_calls::call(self, id);
            }
            _ => {
                let id = fuzz_calls::id(self.pick(&[
                    "OSMesaCreateContextExt", "OSMesaMakeCurrent", "OSMesaMakeCurrent", "OSMesaDestroyContext",
                    "OSMesaCreateContextAttribs", "OSMesaPixelStore", "OSMesaGetColorBuffer", "OSMesaCreateContext",
                ]));
                fuzz_calls::call(self, id);
            }
        }
    }

    /// glBegin, a few per-vertex calls, glEnd (sometimes left out or doubled).
    fn primitive(&mut self) {
        self.custom_glBegin(fuzz_calls::id("glBegin"));
        let n = self.below(24);
        for _ in 0..n {
            let k = self.u16() as usize;
            let id = self.vertex_ids[k % self.vertex_ids.len()];
            fuzz_calls::call(self, id);
        }
        let e = self.byte();
        if e >= 8 {
            self.custom_glEnd(fuzz_calls::id("glEnd"));
        }
        if e == 9 {
            self.custom_glEnd(fuzz_calls::id("glEnd"));
        }
    }

    /// A plausible texture upload or read: the entry points with valid-looking arguments.
    fn texture(&mut self) {
        let r = self.byte() % 8;
        let target = self.pick(&[0x0DE1u32, 0x0DE0, 0x806F, 0x8063, 0x8064, 0x8070]);
        let fmt = self.pick(&[0x1908u32, 0x1907, 0x1909, 0x190A, 0x1906, 0x80E1, 0x1900, 0x1902, 0x1901]);
        let ty = self.pick(&[0x1401u32, 0x1406, 0x1403, 0x8035, 0x8363, 0x1400, 0x1405, 0x1A00, 0x8033, 0x8367]);
        let ifmt = self.pick(&[0x1908i32, 4, 3, 0x1907, 0x8058, 0x1909, 0x190A, 0x1906, 0x81A6, 0x83F1]);
        let w = self.pick(&[1, 2, 4, 8, 16, 64, 3, 5]);
        let h = self.pick(&[1, 2, 4, 8, 16, 3]);
        let d = self.pick(&[1, 2, 4, 3]);
        let level = self.pick(&[0, 0, 0, 1, 2, 6]);
        let p = self.ptr_in(0);
        let o = self.ptr_out();
        macro_rules! t {
            ($name:literal, $call:expr, $fmt:literal $(, $a:expr)*) => {{
                let id = fuzz_calls::id($name);
                call!(self, id, $call, $fmt $(, $a)*);
            }};
        }
        use swgl::capi::gl_tex;
        match r {
            0 => t!("glTexImage2D", gl_tex::glTexImage2D(target, level, ifmt, w, h, 0, fmt, ty, p as _), "{:#x}, {}, {:#x}, {}, {}, 0, {:#x}, {:#x}, {}", target, level, ifmt, w, h, fmt, ty, self.pn(p)),
            1 => t!("glTexImage3D", gl_tex::glTexImage3D(target, level, ifmt, w, h, d, 0, fmt, ty, p as _), "{:#x}, {}, {:#x}, {}, {}, {}, 0, {:#x}, {:#x}, {}", target, level, ifmt, w, h, d, fmt, ty, self.pn(p)),
            2 => t!("glTexSubImage2D", gl_tex::glTexSubImage2D(target, level, 1, 0, w, h, fmt, ty, p as _), "{:#x}, {}, 1, 0, {}, {}, {:#x}, {:#x}, {}", target, level, w, h, fmt, ty, self.pn(p)),
            3 => t!("glGetTexImage", gl_tex::glGetTexImage(target, level, fmt, ty, o as _), "{:#x}, {}, {:#x}, {:#x}, {}", target, level, fmt, ty, self.pn(o)),
            4 => t!("glReadPixels", gl::glReadPixels(-1, 2, w, h, fmt, ty, o as _), "-1, 2, {}, {}, {:#x}, {:#x}, {}", w, h, fmt, ty, self.pn(o)),
            5 => t!("glDrawPixels", swgl::capi::gl_pixels::glDrawPixels(w, h, fmt, ty, p as _), "{}, {}, {:#x}, {:#x}, {}", w, h, fmt, ty, self.pn(p)),
            6 => t!("glCopyTexImage2D", gl_tex::glCopyTexImage2D(target, level, ifmt as u32, -2, 3, w, h, 0), "{:#x}, {}, {:#x}, -2, 3, {}, {}, 0", target, level, ifmt, w, h),
            _ => {
                let id = fuzz_calls::id(self.pick(&["glPixelStorei", "glPixelStoref", "glPixelTransferf", "glPixelZoom", "glPixelMapfv", "glBindTexture", "glTexParameteri", "glEnable"]));
                fuzz_calls::call(self, id);
            }
        }
    }

    /// No context is current: make one current (creating it if none is left).
    fn recover_context(&mut self) {
        let i = self.byte() as usize % SLOTS;
        if self.ctx[i].is_null() {
            self.ctx[i] = osm::OSMesaCreateContextExt(self.format(), 24, 8, 0, std::ptr::null_mut());
        }
        let w = 1 + self.below(64) as i32;
        let h = 1 + self.below(64) as i32;
        for ty in [0x1401u32, 0x8363] {
            if self.trace {
                self.log(format!("(recover) OSMesaMakeCurrent(slot {i}, buf, {ty:#x}, {w}, {h})"));
            }
            // SAFETY: the slot buffer holds 64 x 64 RGBA8 and w, h <= 64.
            if unsafe { osm::OSMesaMakeCurrent(self.ctx[i], mem().slots[i] as _, ty, w, h) } != 0 {
                break;
            }
        }
        self.in_begin = false;
        self.compiling = None;
    }

    /// Starts an input: one ordinary context, current.
    pub fn start(&mut self) {
        let c = osm::OSMesaCreateContextExt(osm::OSMESA_RGBA, 24, 8, 16, std::ptr::null_mut());
        self.ctx[0] = c;
        let w = 1 + self.below(64) as i32;
        let h = 1 + self.below(64) as i32;
        if self.trace {
            self.log(format!("OSMesaCreateContextExt(RGBA, 24, 8, 16) -> slot 0; OSMesaMakeCurrent(slot 0, buf, GL_UNSIGNED_BYTE, {w}, {h})"));
        }
        // SAFETY: slot 0's buffer holds 64 x 64 RGBA8 and w, h <= 64.
        unsafe { osm::OSMesaMakeCurrent(c, mem().slots[0] as _, 0x1401, w, h) };
        ACTIVE.store(true, Ordering::Relaxed);
    }

    /// Ends an input: releases and destroys every context and quadric.
    pub fn finish(&mut self) {
        ACTIVE.store(false, Ordering::Relaxed);
        // SAFETY: the contexts and quadrics were made by this harness and are released once.
        unsafe {
            osm::OSMesaMakeCurrent(std::ptr::null_mut(), std::ptr::null_mut(), 0, 0, 0);
            for c in self.ctx.iter_mut() {
                if !c.is_null() {
                    osm::OSMesaDestroyContext(std::mem::replace(c, std::ptr::null_mut()));
                }
            }
            for q in self.quadrics.drain(..) {
                glu::gluDeleteQuadric(q);
            }
        }
        CUR_FN.store(usize::MAX, Ordering::Relaxed);
    }

    /// Runs up to `max_calls` calls (or until a corpus input is used up).
    pub fn run(&mut self, max_calls: u64) {
        self.start();
        while self.calls < max_calls && !self.exhausted {
            self.step();
        }
        self.finish();
    }
}

/// Panics recorded by the hook since the last call (and clears them).
pub fn take_panics() -> Vec<String> {
    std::mem::take(&mut *PANICS.lock().unwrap())
}
