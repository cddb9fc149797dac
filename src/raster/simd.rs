//! The SIMD layer of the fragment pipeline: lanes of 8 `f32` ([`Simd::F`])
//! and 8 `u32` ([`Simd::I`], also used as lane masks: all ones or zero), with
//! three implementations that give bit-identical results:
//!
//! * [`Scalar`]: plain arrays, the reference the tests compare against;
//! * [`Sse2`]: two 4-lane SSE2 registers (the x86_64 baseline);
//! * [`Avx2`]: one 8-lane AVX2 register, chosen at run time.
//!
//! Code that uses lanes is generic over [`Simd`] and `#[inline(always)]`
//! all the way down — no closures or `array::map` in it, since a closure is
//! a function of its own that does not inherit the target features and
//! would call the intrinsics out of line (use a trait with an inline
//! method instead, like `fragment::Shade`). It is instantiated once per
//! implementation inside the entry points of [`dispatch`], which the queue
//! calls once per band of a batch (a rare path that should stay out of the
//! hot loops is made a function of its own with [`Simd::isolate`], which
//! keeps the target features). AVX2 code only runs
//! inside a `#[target_feature(enable = "avx2,fma")]` function, entered after
//! `is_x86_feature_detected!`: a value of type [`Avx2`] (a token) exists only
//! when the CPU has AVX2 and FMA, and lane values are made only through a
//! token, so every lane value proves its instructions are available.
//!
//! Semantics every implementation follows (so that they agree bit for bit):
//! `min`/`max` are SSE's `minps`/`maxps` (`a < b ? a : b`, `a > b ? a : b`;
//! with a NaN the second operand); [`Simd::round_u8`] clamps to [0, 255] that
//! way and rounds to nearest, ties to even; no operation fuses a multiply and
//! an add (FMA is enabled with AVX2 but deliberately unused, so that AVX2
//! equals the scalar path). `SWGL_SIMD=scalar|sse2|avx2` overrides the choice (a level the CPU
//! lacks falls back to the best one it has).

use std::ops::{Add, BitAnd, BitOr, Div, Mul, Sub};

/// A SIMD implementation: a zero-sized token whose methods make and combine lanes.
pub trait Simd: Copy + 'static {
    /// 8 lanes of `f32`.
    type F: Copy + Add<Output = Self::F> + Sub<Output = Self::F> + Mul<Output = Self::F> + Div<Output = Self::F>;
    /// 8 lanes of `u32`; masks are all ones (true) or zero (false).
    type I: Copy + BitAnd<Output = Self::I> + BitOr<Output = Self::I>;

    /// Runs `k` as a function of its own (not inlined into the caller)
    /// that is still compiled for this implementation's instructions: for
    /// rare paths kept out of the hot loops, whose lane code must not turn
    /// into calls of out-of-line intrinsics.
    fn isolate<K: Isolated<Self>>(self, k: K) -> K::Out;
    /// Every lane `v`.
    fn splat(self, v: f32) -> Self::F;
    /// Every lane `v`.
    fn splat_i(self, v: u32) -> Self::I;
    /// Lanes `k, k + 1, …, k + 7` as `f32` (exact for |k| < 2^24).
    fn index(self, k: i32) -> Self::F;
    /// Lane j is true when `j < n`.
    fn first(self, n: usize) -> Self::I;
    /// Lanes from an array.
    fn set_f(self, v: [f32; 8]) -> Self::F;
    /// Lanes from an array.
    fn set_i(self, v: [u32; 8]) -> Self::I;
    /// The lanes as an array.
    fn to_i(self, v: Self::I) -> [u32; 8];
    /// The lanes as an array.
    fn to_f(self, v: Self::F) -> [f32; 8];
    /// Loads 8 lanes from `s[0..8]` (`s` must hold 8).
    fn load(self, s: &[u32]) -> Self::I;
    /// Stores 8 lanes into `s[0..8]` (`s` must hold 8).
    fn store(self, s: &mut [u32], v: Self::I);

    /// `a < b ? a : b` per lane (minps).
    fn min(self, a: Self::F, b: Self::F) -> Self::F;
    /// `a > b ? a : b` per lane (maxps).
    fn max(self, a: Self::F, b: Self::F) -> Self::F;
    /// Compares lanes: `a < b`.
    fn lt(self, a: Self::F, b: Self::F) -> Self::I;
    /// Compares lanes: `a <= b`.
    fn le(self, a: Self::F, b: Self::F) -> Self::I;
    /// Compares lanes: `a == b`.
    fn eq(self, a: Self::F, b: Self::F) -> Self::I;
    /// Clamps to [0, 255] (NaN gives 0) and rounds to nearest, ties to even.
    fn round_u8(self, v: Self::F) -> Self::I;

    /// `!a & b` per bit.
    fn andnot(self, a: Self::I, b: Self::I) -> Self::I;
    /// Per lane `a == b`.
    fn eq_i(self, a: Self::I, b: Self::I) -> Self::I;
    /// Per lane `a < b` as unsigned.
    fn lt_u(self, a: Self::I, b: Self::I) -> Self::I;
    /// Shifts every lane left by `n` bits.
    fn shl(self, a: Self::I, n: u32) -> Self::I;
    /// Whether any lane has a bit set.
    fn any(self, m: Self::I) -> bool;
    /// `m ? a : b` per bit.
    #[inline(always)]
    fn select(self, m: Self::I, a: Self::I, b: Self::I) -> Self::I {
        (m & a) | self.andnot(m, b)
    }

    /// Square root per lane (IEEE, exact on every level).
    fn sqrt(self, a: Self::F) -> Self::F;
    /// The bits of each lane.
    fn bits(self, a: Self::F) -> Self::I;
    /// Lanes with these bits.
    fn from_bits(self, a: Self::I) -> Self::F;
    /// Per lane `a + b` (wrapping).
    fn add_i(self, a: Self::I, b: Self::I) -> Self::I;
    /// Per lane the low 32 bits of `a * b`.
    fn mul_lo(self, a: Self::I, b: Self::I) -> Self::I;
    /// Shifts every lane right by `n` bits (logical).
    fn shr(self, a: Self::I, n: u32) -> Self::I;
    /// Signed integer lanes as `f32`.
    fn cvt_i(self, a: Self::I) -> Self::F;
    /// Signed 32-bit lanes of float lanes, truncated toward zero; lanes
    /// must lie in (-2^31, 2^31) (callers clamp: outside, the levels differ).
    fn cvtt(self, a: Self::F) -> Self::I;
    /// `data[idx[j]]` per lane, each index first clamped to `data.len() - 1`
    /// (so any index is safe); `data` must not be empty and must hold fewer
    /// than 2^31 elements.
    fn gather(self, data: &[u32], idx: Self::I) -> Self::I;
    /// The four `u32` of `data[idx[j]]` per lane `j` (element k of every
    /// lane in lanes k of the result), each index first clamped to
    /// `data.len() - 1` (so any index is safe); all zero if `data` is empty.
    fn load4(self, data: &[[u32; 4]], idx: Self::I) -> [Self::I; 4];
    /// `floor` of each lane as a signed 32-bit integer, lanes first clamped to
    /// [-2^23, 2^23 - 1] (NaN becomes 2^23 - 1).
    #[inline(always)]
    fn floor_i(self, a: Self::F) -> Self::I {
        let c = self.max(self.min(a, self.splat(8388607.0)), self.splat(-8388608.0));
        let t = self.cvtt(c);
        // Truncation rounded a negative non-integer up: subtract one there.
        let up = self.lt(c, self.cvt_i(t));
        self.add_i(t, up)
    }
    /// `m ? a : b` per lane of floats.
    #[inline(always)]
    fn select_f(self, m: Self::I, a: Self::F, b: Self::F) -> Self::F {
        self.from_bits(self.select(m, self.bits(a), self.bits(b)))
    }

    /// Depth values of lanes `k..k + 8` of a span: lane j is
    /// `z0 + (k + j) * dz + 0.5` in `f64`, clamped to [0, zmax] (NaN: 0) and
    /// truncated.
    fn depth_ramp(self, z0: f64, dz: f64, k: i32, zmax: u32) -> Self::I;
    /// Lanes from 8 bytes, zero-extended (stencil values).
    fn load_u8(self, b: [u8; 8]) -> Self::I;
    /// The low byte of each lane (which must be at most 255).
    fn store_u8(self, v: Self::I) -> [u8; 8];
}

/// The reference value of one depth lane (see [`Simd::depth_ramp`]).
#[inline(always)]
pub fn depth_lane(z0: f64, dz: f64, i: i32, zmax: u32) -> u32 {
    let v = z0 + i as f64 * dz + 0.5;
    let v = if v > 0.0 { v } else { 0.0 };
    let m = zmax as f64;
    (if v < m { v } else { m }) as u32
}

/// Asks the CPU to bring the cache lines of `*r` closer (a hint; no effect
/// on results).
#[inline(always)]
pub fn prefetch<T>(r: &T) {
    #[cfg(target_arch = "x86_64")]
    x86::prefetch(r as *const T as *const i8, std::mem::size_of::<T>());
    #[cfg(not(target_arch = "x86_64"))]
    let _ = r;
}

/// Asks the CPU for the cache lines of the `n` unused slots of `v` past
/// its length that fit its capacity, ready to be written (a hint: the
/// queue's buffers were last used by another core, and writing a line that
/// core holds waits for it).
#[inline(always)]
pub fn prefetch_write_ahead<T>(v: &Vec<T>, n: usize) {
    #[cfg(target_arch = "x86_64")]
    {
        let (len, cap) = (v.len(), v.capacity());
        if len + n <= cap && std::mem::size_of::<T>() > 0 {
            let at = v.as_ptr().wrapping_add(len + n - 1) as *const u8;
            x86::prefetch_write(at);
            x86::prefetch_write(at.wrapping_add(std::mem::size_of::<T>() - 1));
        }
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = (v, n);
}

/// The SIMD level used for rendering.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Level {
    /// [`Scalar`].
    Scalar,
    /// [`Sse2`].
    Sse2,
    /// [`Avx2`].
    Avx2,
}

impl Level {
    /// The levels this CPU can run, best last.
    pub fn available() -> Vec<Level> {
        let mut v = vec![Level::Scalar];
        #[cfg(target_arch = "x86_64")]
        {
            v.push(Level::Sse2);
            if Avx2::detect().is_some() {
                v.push(Level::Avx2);
            }
        }
        v
    }

    /// The level in use: the best available, or `SWGL_SIMD` if the CPU has it
    /// (read once per process).
    pub fn current() -> Level {
        static LEVEL: std::sync::OnceLock<Level> = std::sync::OnceLock::new();
        *LEVEL.get_or_init(|| {
            let avail = Level::available();
            let best = *avail.last().unwrap_or(&Level::Scalar);
            let want = match std::env::var("SWGL_SIMD").ok().as_deref().map(str::trim) {
                Some("scalar") => Level::Scalar,
                Some("sse2") => Level::Sse2,
                Some("avx2") => Level::Avx2,
                _ => best,
            };
            if avail.contains(&want) {
                want
            } else {
                best
            }
        })
    }
}

/// Code generic over the SIMD implementation, run by [`dispatch`].
pub trait Kernel {
    /// What the kernel returns.
    type Out;
    /// Runs with the implementation `s`.
    fn run<S: Simd>(self, s: S) -> Self::Out;
}

/// Code for one implementation `S`, run out of line by [`Simd::isolate`].
pub trait Isolated<S: Simd> {
    /// What the code returns.
    type Out;
    /// Runs with `s` (implementations are `#[inline(always)]`).
    fn run(self, s: S) -> Self::Out;
}

/// [`Simd::isolate`] for the implementations that need no target features.
#[inline(never)]
fn isolated<S: Simd, K: Isolated<S>>(s: S, k: K) -> K::Out {
    k.run(s)
}

/// Runs `k` with the implementation of `level` (the best available if the
/// CPU lacks it), its code compiled for that level's instructions.
pub fn dispatch<K: Kernel>(level: Level, k: K) -> K::Out {
    #[cfg(target_arch = "x86_64")]
    {
        if level == Level::Avx2 {
            if let Some(t) = Avx2::detect() {
                return t.vectorize(k);
            }
        }
        if level != Level::Scalar {
            return k.run(Sse2(()));
        }
    }
    let _ = level;
    k.run(Scalar)
}

// ----- scalar -----------------------------------------------------------------

/// The reference implementation: arrays of 8.
#[derive(Clone, Copy, Debug)]
pub struct Scalar;

/// 8 `f32` lanes of [`Scalar`].
#[derive(Clone, Copy, Debug)]
pub struct SF([f32; 8]);
/// 8 `u32` lanes of [`Scalar`].
#[derive(Clone, Copy, Debug)]
pub struct SI([u32; 8]);

macro_rules! scalar_op {
    ($t:ident, $tr:ident, $f:ident, $op:tt) => {
        impl $tr for $t {
            type Output = $t;
            #[inline(always)]
            fn $f(self, o: $t) -> $t {
                $t(std::array::from_fn(|i| self.0[i] $op o.0[i]))
            }
        }
    };
}
scalar_op!(SF, Add, add, +);
scalar_op!(SF, Sub, sub, -);
scalar_op!(SF, Mul, mul, *);
scalar_op!(SF, Div, div, /);
scalar_op!(SI, BitAnd, bitand, &);
scalar_op!(SI, BitOr, bitor, |);

#[inline(always)]
fn mask(b: bool) -> u32 {
    if b {
        u32::MAX
    } else {
        0
    }
}

impl Simd for Scalar {
    type F = SF;
    type I = SI;
    #[inline(always)]
    fn isolate<K: Isolated<Self>>(self, k: K) -> K::Out {
        isolated(self, k)
    }
    #[inline(always)]
    fn splat(self, v: f32) -> SF {
        SF([v; 8])
    }
    #[inline(always)]
    fn splat_i(self, v: u32) -> SI {
        SI([v; 8])
    }
    #[inline(always)]
    fn index(self, k: i32) -> SF {
        SF(std::array::from_fn(|j| (k + j as i32) as f32))
    }
    #[inline(always)]
    fn first(self, n: usize) -> SI {
        SI(std::array::from_fn(|j| mask(j < n)))
    }
    #[inline(always)]
    fn set_f(self, v: [f32; 8]) -> SF {
        SF(v)
    }
    #[inline(always)]
    fn set_i(self, v: [u32; 8]) -> SI {
        SI(v)
    }
    #[inline(always)]
    fn to_i(self, v: SI) -> [u32; 8] {
        v.0
    }
    #[inline(always)]
    fn to_f(self, v: SF) -> [f32; 8] {
        v.0
    }
    #[inline(always)]
    fn load(self, s: &[u32]) -> SI {
        SI(std::array::from_fn(|j| s[j]))
    }
    #[inline(always)]
    fn store(self, s: &mut [u32], v: SI) {
        s[..8].copy_from_slice(&v.0);
    }
    #[inline(always)]
    fn min(self, a: SF, b: SF) -> SF {
        SF(std::array::from_fn(|i| if a.0[i] < b.0[i] { a.0[i] } else { b.0[i] }))
    }
    #[inline(always)]
    fn max(self, a: SF, b: SF) -> SF {
        SF(std::array::from_fn(|i| if a.0[i] > b.0[i] { a.0[i] } else { b.0[i] }))
    }
    #[inline(always)]
    fn lt(self, a: SF, b: SF) -> SI {
        SI(std::array::from_fn(|i| mask(a.0[i] < b.0[i])))
    }
    #[inline(always)]
    fn le(self, a: SF, b: SF) -> SI {
        SI(std::array::from_fn(|i| mask(a.0[i] <= b.0[i])))
    }
    #[inline(always)]
    fn eq(self, a: SF, b: SF) -> SI {
        SI(std::array::from_fn(|i| mask(a.0[i] == b.0[i])))
    }
    #[inline(always)]
    fn round_u8(self, v: SF) -> SI {
        // Adding and removing 2^23 leaves the value rounded to nearest, ties
        // to even (what cvtps2dq does in the default rounding mode).
        const MAGIC: f32 = 8_388_608.0;
        SI(std::array::from_fn(|i| {
            let x = v.0[i];
            let x = if x > 0.0 { x } else { 0.0 };
            let x = if x < 255.0 { x } else { 255.0 };
            ((x + MAGIC) - MAGIC) as u32
        }))
    }
    #[inline(always)]
    fn andnot(self, a: SI, b: SI) -> SI {
        SI(std::array::from_fn(|i| !a.0[i] & b.0[i]))
    }
    #[inline(always)]
    fn eq_i(self, a: SI, b: SI) -> SI {
        SI(std::array::from_fn(|i| mask(a.0[i] == b.0[i])))
    }
    #[inline(always)]
    fn lt_u(self, a: SI, b: SI) -> SI {
        SI(std::array::from_fn(|i| mask(a.0[i] < b.0[i])))
    }
    #[inline(always)]
    fn shl(self, a: SI, n: u32) -> SI {
        SI(a.0.map(|v| v << n))
    }
    #[inline(always)]
    fn any(self, m: SI) -> bool {
        m.0.iter().any(|&v| v != 0)
    }
    #[inline(always)]
    fn sqrt(self, a: SF) -> SF {
        SF(a.0.map(f32::sqrt))
    }
    #[inline(always)]
    fn bits(self, a: SF) -> SI {
        SI(a.0.map(f32::to_bits))
    }
    #[inline(always)]
    fn from_bits(self, a: SI) -> SF {
        SF(a.0.map(f32::from_bits))
    }
    #[inline(always)]
    fn add_i(self, a: SI, b: SI) -> SI {
        SI(std::array::from_fn(|i| a.0[i].wrapping_add(b.0[i])))
    }
    #[inline(always)]
    fn mul_lo(self, a: SI, b: SI) -> SI {
        SI(std::array::from_fn(|i| a.0[i].wrapping_mul(b.0[i])))
    }
    #[inline(always)]
    fn shr(self, a: SI, n: u32) -> SI {
        SI(a.0.map(|v| v >> n))
    }
    #[inline(always)]
    fn cvt_i(self, a: SI) -> SF {
        SF(a.0.map(|v| v as i32 as f32))
    }
    #[inline(always)]
    fn cvtt(self, a: SF) -> SI {
        SI(a.0.map(|v| v as i32 as u32))
    }
    #[inline(always)]
    fn gather(self, data: &[u32], idx: SI) -> SI {
        let last = data.len().saturating_sub(1);
        SI(idx.0.map(|i| data.get((i as usize).min(last)).copied().unwrap_or(0)))
    }
    #[inline(always)]
    fn load4(self, data: &[[u32; 4]], idx: SI) -> [SI; 4] {
        let last = data.len().saturating_sub(1);
        let mut o = [[0u32; 8]; 4];
        for (j, &i) in idx.0.iter().enumerate() {
            let e = data.get((i as usize).min(last)).copied().unwrap_or([0; 4]);
            for (ok, ek) in o.iter_mut().zip(e) {
                ok[j] = ek;
            }
        }
        [SI(o[0]), SI(o[1]), SI(o[2]), SI(o[3])]
    }
    #[inline(always)]
    fn depth_ramp(self, z0: f64, dz: f64, k: i32, zmax: u32) -> SI {
        SI(std::array::from_fn(|j| depth_lane(z0, dz, k + j as i32, zmax)))
    }
    #[inline(always)]
    fn load_u8(self, b: [u8; 8]) -> SI {
        SI(std::array::from_fn(|i| b[i] as u32))
    }
    #[inline(always)]
    fn store_u8(self, v: SI) -> [u8; 8] {
        std::array::from_fn(|i| v.0[i] as u8)
    }
}

// ----- SSE2 and AVX2 ----------------------------------------------------------

#[cfg(target_arch = "x86_64")]
pub use x86::{Avx2, Sse2};

#[cfg(target_arch = "x86_64")]
#[allow(unsafe_code)]
mod x86 {
    use super::{depth_lane, Isolated, Kernel, Simd};
    use std::arch::x86_64::*;
    use std::ops::{Add, BitAnd, BitOr, Div, Mul, Sub};

    /// Prefetches the cache lines of `len` bytes at `p`.
    #[inline(always)]
    pub(super) fn prefetch(p: *const i8, len: usize) {
        let mut off = 0;
        while off < len {
            // SAFETY: SSE is part of the x86_64 baseline; a prefetch is a
            // hint that never faults or reads memory architecturally, and
            // `wrapping_add` computes the address without a dereference.
            unsafe { _mm_prefetch::<_MM_HINT_T0>(p.wrapping_add(off)) };
            off += 64;
        }
    }

    /// Asks for the cache line at `p` in a state ready to be written
    /// (`prefetchw`; a no-op on CPUs without it, whose decoders treat the
    /// opcode as a NOP).
    #[inline(always)]
    pub(super) fn prefetch_write(p: *const u8) {
        // SAFETY: a prefetch is a hint that never faults or reads or writes
        // memory architecturally; it has no other effect on registers or flags.
        unsafe { std::arch::asm!("prefetchw [{0}]", in(reg) p, options(nostack, preserves_flags, readonly)) };
    }

    /// The 16 bytes of `e` (SSE2, baseline).
    #[inline(always)]
    fn load16(e: &[u32; 4]) -> __m128i {
        // SAFETY: SSE2 is baseline; `e` is a reference to 16 readable bytes
        // and the load needs no alignment.
        unsafe { _mm_loadu_si128(e.as_ptr() as *const __m128i) }
    }

    /// The 8 elements `data[min(idx[j], len - 1)]` of [`Simd::load4`], as
    /// 4-lane registers (lane j's element in register j).
    #[inline(always)]
    fn load8(data: &[[u32; 4]], i: [u32; 8]) -> [__m128i; 8] {
        let last = data.len() - 1;
        let e = |j: usize| load16(&data[(i[j] as usize).min(last)]);
        [e(0), e(1), e(2), e(3), e(4), e(5), e(6), e(7)]
    }

    /// Transposes four rows of 4 lanes (SSE2, baseline; the same in-lane
    /// operations apply to both halves of AVX2 registers).
    #[inline(always)]
    fn transpose4(r: [__m128i; 4]) -> [__m128i; 4] {
        // SAFETY: SSE2 is baseline, registers only.
        unsafe {
            let (t0, t1) = (_mm_unpacklo_epi32(r[0], r[1]), _mm_unpackhi_epi32(r[0], r[1]));
            let (t2, t3) = (_mm_unpacklo_epi32(r[2], r[3]), _mm_unpackhi_epi32(r[2], r[3]));
            [_mm_unpacklo_epi64(t0, t2), _mm_unpackhi_epi64(t0, t2), _mm_unpacklo_epi64(t1, t3), _mm_unpackhi_epi64(t1, t3)]
        }
    }

    /// SSE2, part of every x86_64 CPU: 8 lanes as two 4-lane registers.
    #[derive(Clone, Copy, Debug)]
    pub struct Sse2(pub(super) ());

    /// 8 `f32` lanes of [`Sse2`].
    #[derive(Clone, Copy, Debug)]
    pub struct XF([__m128; 2]);
    /// 8 `u32` lanes of [`Sse2`].
    #[derive(Clone, Copy, Debug)]
    pub struct XI([__m128i; 2]);

    // SAFETY (for every `unsafe` block of the SSE2 implementation): SSE2 is
    // part of the x86_64 baseline, so its intrinsics are always available;
    // they operate on registers, except loads and stores, whose bounds are
    // checked before the access.
    macro_rules! sse_op {
        ($t:ident, $tr:ident, $f:ident, $intr:ident) => {
            impl $tr for $t {
                type Output = $t;
                #[inline(always)]
                fn $f(self, o: $t) -> $t {
                    // SAFETY: see above: SSE2 is baseline, registers only.
                    unsafe { $t([$intr(self.0[0], o.0[0]), $intr(self.0[1], o.0[1])]) }
                }
            }
        };
    }
    sse_op!(XF, Add, add, _mm_add_ps);
    sse_op!(XF, Sub, sub, _mm_sub_ps);
    sse_op!(XF, Mul, mul, _mm_mul_ps);
    sse_op!(XF, Div, div, _mm_div_ps);
    sse_op!(XI, BitAnd, bitand, _mm_and_si128);
    sse_op!(XI, BitOr, bitor, _mm_or_si128);

    #[inline(always)]
    fn f2(a: XF, b: XF, f: impl Fn(__m128, __m128) -> __m128) -> XF {
        XF([f(a.0[0], b.0[0]), f(a.0[1], b.0[1])])
    }
    #[inline(always)]
    fn fi(a: XF, b: XF, f: impl Fn(__m128, __m128) -> __m128) -> XI {
        // SAFETY: SSE2 is baseline; the cast only reinterprets a register.
        unsafe { XI([_mm_castps_si128(f(a.0[0], b.0[0])), _mm_castps_si128(f(a.0[1], b.0[1]))]) }
    }
    #[inline(always)]
    fn i2(a: XI, b: XI, f: impl Fn(__m128i, __m128i) -> __m128i) -> XI {
        XI([f(a.0[0], b.0[0]), f(a.0[1], b.0[1])])
    }

    impl Simd for Sse2 {
        type F = XF;
        type I = XI;
        #[inline(always)]
        fn isolate<K: Isolated<Self>>(self, k: K) -> K::Out {
            super::isolated(self, k)
        }
        #[inline(always)]
        fn splat(self, v: f32) -> XF {
            // SAFETY: SSE2 is baseline, registers only.
            unsafe { XF([_mm_set1_ps(v); 2]) }
        }
        #[inline(always)]
        fn splat_i(self, v: u32) -> XI {
            // SAFETY: SSE2 is baseline, registers only.
            unsafe { XI([_mm_set1_epi32(v as i32); 2]) }
        }
        #[inline(always)]
        fn index(self, k: i32) -> XF {
            // SAFETY: SSE2 is baseline, registers only.
            unsafe {
                let b = _mm_add_epi32(_mm_set1_epi32(k), _mm_setr_epi32(0, 1, 2, 3));
                XF([_mm_cvtepi32_ps(b), _mm_cvtepi32_ps(_mm_add_epi32(b, _mm_set1_epi32(4)))])
            }
        }
        #[inline(always)]
        fn first(self, n: usize) -> XI {
            let n = n.min(8) as i32;
            // SAFETY: SSE2 is baseline, registers only.
            unsafe {
                let nv = _mm_set1_epi32(n);
                XI([_mm_cmpgt_epi32(nv, _mm_setr_epi32(0, 1, 2, 3)), _mm_cmpgt_epi32(nv, _mm_setr_epi32(4, 5, 6, 7))])
            }
        }
        #[inline(always)]
        fn set_f(self, v: [f32; 8]) -> XF {
            // SAFETY: SSE2 is baseline; unaligned loads of 4 floats at
            // offsets 0 and 4 of an 8-element array.
            unsafe { XF([_mm_loadu_ps(v.as_ptr()), _mm_loadu_ps(v.as_ptr().add(4))]) }
        }
        #[inline(always)]
        fn set_i(self, v: [u32; 8]) -> XI {
            self.load(&v)
        }
        #[inline(always)]
        fn to_i(self, v: XI) -> [u32; 8] {
            let mut a = [0u32; 8];
            self.store(&mut a, v);
            a
        }
        #[inline(always)]
        fn to_f(self, v: XF) -> [f32; 8] {
            let mut a = [0f32; 8];
            // SAFETY: SSE2 is baseline; unaligned stores of 4 floats at
            // offsets 0 and 4 of an 8-element array.
            unsafe {
                _mm_storeu_ps(a.as_mut_ptr(), v.0[0]);
                _mm_storeu_ps(a.as_mut_ptr().add(4), v.0[1]);
            }
            a
        }
        #[inline(always)]
        fn load(self, s: &[u32]) -> XI {
            let s = &s[..8];
            // SAFETY: SSE2 is baseline; `s` holds 8 elements (checked by the
            // slice above), the loads read elements 0..4 and 4..8.
            unsafe {
                let p = s.as_ptr() as *const __m128i;
                XI([_mm_loadu_si128(p), _mm_loadu_si128(p.add(1))])
            }
        }
        #[inline(always)]
        fn store(self, s: &mut [u32], v: XI) {
            let s = &mut s[..8];
            // SAFETY: SSE2 is baseline; `s` holds 8 elements (checked by the
            // slice above), the stores write elements 0..4 and 4..8.
            unsafe {
                let p = s.as_mut_ptr() as *mut __m128i;
                _mm_storeu_si128(p, v.0[0]);
                _mm_storeu_si128(p.add(1), v.0[1]);
            }
        }
        #[inline(always)]
        fn min(self, a: XF, b: XF) -> XF {
            // SAFETY: SSE2 is baseline, registers only.
            f2(a, b, |x, y| unsafe { _mm_min_ps(x, y) })
        }
        #[inline(always)]
        fn max(self, a: XF, b: XF) -> XF {
            // SAFETY: SSE2 is baseline, registers only.
            f2(a, b, |x, y| unsafe { _mm_max_ps(x, y) })
        }
        #[inline(always)]
        fn lt(self, a: XF, b: XF) -> XI {
            // SAFETY: SSE2 is baseline, registers only.
            fi(a, b, |x, y| unsafe { _mm_cmplt_ps(x, y) })
        }
        #[inline(always)]
        fn le(self, a: XF, b: XF) -> XI {
            // SAFETY: SSE2 is baseline, registers only.
            fi(a, b, |x, y| unsafe { _mm_cmple_ps(x, y) })
        }
        #[inline(always)]
        fn eq(self, a: XF, b: XF) -> XI {
            // SAFETY: SSE2 is baseline, registers only.
            fi(a, b, |x, y| unsafe { _mm_cmpeq_ps(x, y) })
        }
        #[inline(always)]
        fn round_u8(self, v: XF) -> XI {
            // SAFETY: SSE2 is baseline, registers only. cvtps2dq rounds to
            // nearest even in the default MXCSR mode, which Rust never changes.
            unsafe {
                let r = |x: __m128| _mm_cvtps_epi32(_mm_min_ps(_mm_max_ps(x, _mm_setzero_ps()), _mm_set1_ps(255.0)));
                XI([r(v.0[0]), r(v.0[1])])
            }
        }
        #[inline(always)]
        fn andnot(self, a: XI, b: XI) -> XI {
            // SAFETY: SSE2 is baseline, registers only.
            i2(a, b, |x, y| unsafe { _mm_andnot_si128(x, y) })
        }
        #[inline(always)]
        fn eq_i(self, a: XI, b: XI) -> XI {
            // SAFETY: SSE2 is baseline, registers only.
            i2(a, b, |x, y| unsafe { _mm_cmpeq_epi32(x, y) })
        }
        #[inline(always)]
        fn lt_u(self, a: XI, b: XI) -> XI {
            // SAFETY: SSE2 is baseline, registers only.
            i2(a, b, |x, y| unsafe {
                let bias = _mm_set1_epi32(i32::MIN);
                _mm_cmplt_epi32(_mm_xor_si128(x, bias), _mm_xor_si128(y, bias))
            })
        }
        #[inline(always)]
        fn shl(self, a: XI, n: u32) -> XI {
            // SAFETY: SSE2 is baseline, registers only.
            unsafe {
                let c = _mm_cvtsi32_si128(n as i32);
                XI([_mm_sll_epi32(a.0[0], c), _mm_sll_epi32(a.0[1], c)])
            }
        }
        #[inline(always)]
        fn any(self, m: XI) -> bool {
            // SAFETY: SSE2 is baseline, registers only.
            unsafe { _mm_movemask_epi8(_mm_or_si128(m.0[0], m.0[1])) != 0 }
        }
        #[inline(always)]
        fn sqrt(self, a: XF) -> XF {
            // SAFETY: SSE2 is baseline, registers only.
            unsafe { XF([_mm_sqrt_ps(a.0[0]), _mm_sqrt_ps(a.0[1])]) }
        }
        #[inline(always)]
        fn bits(self, a: XF) -> XI {
            // SAFETY: SSE2 is baseline; casts reinterpret registers.
            unsafe { XI([_mm_castps_si128(a.0[0]), _mm_castps_si128(a.0[1])]) }
        }
        #[inline(always)]
        fn from_bits(self, a: XI) -> XF {
            // SAFETY: SSE2 is baseline; casts reinterpret registers.
            unsafe { XF([_mm_castsi128_ps(a.0[0]), _mm_castsi128_ps(a.0[1])]) }
        }
        #[inline(always)]
        fn add_i(self, a: XI, b: XI) -> XI {
            // SAFETY: SSE2 is baseline, registers only.
            i2(a, b, |x, y| unsafe { _mm_add_epi32(x, y) })
        }
        #[inline(always)]
        fn mul_lo(self, a: XI, b: XI) -> XI {
            // SAFETY: SSE2 is baseline, registers only. SSE2 has no pmulld:
            // pmuludq multiplies lanes 0 and 2 (and, shifted, 1 and 3) to
            // 64 bits, whose low halves are put back in lane order.
            i2(a, b, |x, y| unsafe {
                let even = _mm_mul_epu32(x, y);
                let odd = _mm_mul_epu32(_mm_srli_epi64::<32>(x), _mm_srli_epi64::<32>(y));
                _mm_unpacklo_epi32(_mm_shuffle_epi32::<0b00_00_10_00>(even), _mm_shuffle_epi32::<0b00_00_10_00>(odd))
            })
        }
        #[inline(always)]
        fn shr(self, a: XI, n: u32) -> XI {
            // SAFETY: SSE2 is baseline, registers only.
            unsafe {
                let c = _mm_cvtsi32_si128(n as i32);
                XI([_mm_srl_epi32(a.0[0], c), _mm_srl_epi32(a.0[1], c)])
            }
        }
        #[inline(always)]
        fn cvt_i(self, a: XI) -> XF {
            // SAFETY: SSE2 is baseline, registers only.
            unsafe { XF([_mm_cvtepi32_ps(a.0[0]), _mm_cvtepi32_ps(a.0[1])]) }
        }
        #[inline(always)]
        fn gather(self, data: &[u32], idx: XI) -> XI {
            let last = data.len().saturating_sub(1);
            let i = self.to_i(idx);
            self.set_i(i.map(|i| data.get((i as usize).min(last)).copied().unwrap_or(0)))
        }
        #[inline(always)]
        fn load4(self, data: &[[u32; 4]], idx: XI) -> [XI; 4] {
            if data.is_empty() {
                return [self.splat_i(0); 4];
            }
            let e = load8(data, self.to_i(idx));
            let lo = transpose4([e[0], e[1], e[2], e[3]]);
            let hi = transpose4([e[4], e[5], e[6], e[7]]);
            [XI([lo[0], hi[0]]), XI([lo[1], hi[1]]), XI([lo[2], hi[2]]), XI([lo[3], hi[3]])]
        }
        #[inline(always)]
        fn cvtt(self, a: XF) -> XI {
            // SAFETY: SSE2 is baseline, registers only.
            unsafe { XI([_mm_cvttps_epi32(a.0[0]), _mm_cvttps_epi32(a.0[1])]) }
        }
        #[inline(always)]
        fn load_u8(self, b: [u8; 8]) -> XI {
            // SAFETY: SSE2 is baseline, registers only.
            unsafe {
                let z = _mm_setzero_si128();
                let w = _mm_unpacklo_epi8(_mm_cvtsi64_si128(i64::from_le_bytes(b)), z);
                XI([_mm_unpacklo_epi16(w, z), _mm_unpackhi_epi16(w, z)])
            }
        }
        #[inline(always)]
        fn store_u8(self, v: XI) -> [u8; 8] {
            // SAFETY: SSE2 is baseline, registers only. Lanes are at most 255,
            // so the signed and unsigned saturating packs keep them exact.
            unsafe {
                let w = _mm_packs_epi32(v.0[0], v.0[1]);
                (_mm_cvtsi128_si64(_mm_packus_epi16(w, w)) as u64).to_le_bytes()
            }
        }
        #[inline(always)]
        fn depth_ramp(self, z0: f64, dz: f64, k: i32, zmax: u32) -> XI {
            if zmax > i32::MAX as u32 {
                return self.set_i(std::array::from_fn(|j| depth_lane(z0, dz, k + j as i32, zmax)));
            }
            // SAFETY: SSE2 is baseline, registers only. After the clamp to
            // [0, zmax] every value fits cvttpd2dq's signed 32-bit range.
            unsafe {
                let (zv, dzv, half) = (_mm_set1_pd(z0), _mm_set1_pd(dz), _mm_set1_pd(0.5));
                let (lo, hi) = (_mm_setzero_pd(), _mm_set1_pd(zmax as f64));
                let q = |i: i32| {
                    let idx = _mm_cvtepi32_pd(_mm_setr_epi32(i, i + 1, 0, 0));
                    let v = _mm_add_pd(_mm_add_pd(zv, _mm_mul_pd(idx, dzv)), half);
                    _mm_cvttpd_epi32(_mm_min_pd(_mm_max_pd(v, lo), hi))
                };
                XI([_mm_unpacklo_epi64(q(k), q(k + 2)), _mm_unpacklo_epi64(q(k + 4), q(k + 6))])
            }
        }
    }

    /// AVX2 (with FMA): 8 lanes in one register. Only [`Avx2::detect`] makes one.
    #[derive(Clone, Copy, Debug)]
    pub struct Avx2(());

    impl Avx2 {
        /// The token, if this CPU has AVX2 and FMA.
        pub fn detect() -> Option<Avx2> {
            (is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma")).then_some(Avx2(()))
        }

        /// Runs `k` compiled for AVX2 and FMA.
        #[inline]
        pub fn vectorize<K: Kernel>(self, k: K) -> K::Out {
            #[target_feature(enable = "avx2,fma")]
            unsafe fn run<K: Kernel>(t: Avx2, k: K) -> K::Out {
                k.run(t)
            }
            // SAFETY: an `Avx2` value exists only when `detect` found AVX2 and FMA.
            unsafe { run(self, k) }
        }
    }

    /// 8 `f32` lanes of [`Avx2`].
    #[derive(Clone, Copy, Debug)]
    pub struct YF(__m256);
    /// 8 `u32` lanes of [`Avx2`].
    #[derive(Clone, Copy, Debug)]
    pub struct YI(__m256i);

    // SAFETY (for every `unsafe` block of the AVX2 implementation): lane
    // values of `Avx2` are only made by methods of an `Avx2` token, which
    // exists only on CPUs with AVX2 and FMA (see `Avx2::detect`), so the
    // intrinsics are available; they operate on registers, except loads and
    // stores, whose bounds are checked before the access.
    macro_rules! avx_op {
        ($t:ident, $tr:ident, $f:ident, $intr:ident) => {
            impl $tr for $t {
                type Output = $t;
                #[inline(always)]
                fn $f(self, o: $t) -> $t {
                    // SAFETY: see above: the lanes prove AVX2 is present.
                    unsafe { $t($intr(self.0, o.0)) }
                }
            }
        };
    }
    avx_op!(YF, Add, add, _mm256_add_ps);
    avx_op!(YF, Sub, sub, _mm256_sub_ps);
    avx_op!(YF, Mul, mul, _mm256_mul_ps);
    avx_op!(YF, Div, div, _mm256_div_ps);
    avx_op!(YI, BitAnd, bitand, _mm256_and_si256);
    avx_op!(YI, BitOr, bitor, _mm256_or_si256);

    impl Simd for Avx2 {
        type F = YF;
        type I = YI;
        #[inline(always)]
        fn isolate<K: Isolated<Self>>(self, k: K) -> K::Out {
            #[target_feature(enable = "avx2,fma")]
            #[inline(never)]
            unsafe fn run<K: Isolated<Avx2>>(t: Avx2, k: K) -> K::Out {
                k.run(t)
            }
            // SAFETY: an `Avx2` value exists only when `detect` found AVX2 and FMA.
            unsafe { run(self, k) }
        }
        #[inline(always)]
        fn splat(self, v: f32) -> YF {
            // SAFETY: the token proves AVX2; registers only.
            unsafe { YF(_mm256_set1_ps(v)) }
        }
        #[inline(always)]
        fn splat_i(self, v: u32) -> YI {
            // SAFETY: the token proves AVX2; registers only.
            unsafe { YI(_mm256_set1_epi32(v as i32)) }
        }
        #[inline(always)]
        fn index(self, k: i32) -> YF {
            // SAFETY: the token proves AVX2; registers only.
            unsafe { YF(_mm256_cvtepi32_ps(_mm256_add_epi32(_mm256_set1_epi32(k), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7)))) }
        }
        #[inline(always)]
        fn first(self, n: usize) -> YI {
            let n = n.min(8) as i32;
            // SAFETY: the token proves AVX2; registers only.
            unsafe { YI(_mm256_cmpgt_epi32(_mm256_set1_epi32(n), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7))) }
        }
        #[inline(always)]
        fn set_f(self, v: [f32; 8]) -> YF {
            // SAFETY: the token proves AVX2; an unaligned load of the 8-element array.
            unsafe { YF(_mm256_loadu_ps(v.as_ptr())) }
        }
        #[inline(always)]
        fn set_i(self, v: [u32; 8]) -> YI {
            self.load(&v)
        }
        #[inline(always)]
        fn to_i(self, v: YI) -> [u32; 8] {
            let mut a = [0u32; 8];
            self.store(&mut a, v);
            a
        }
        #[inline(always)]
        fn to_f(self, v: YF) -> [f32; 8] {
            let mut a = [0f32; 8];
            // SAFETY: the token proves AVX2; an unaligned store into the 8-element array.
            unsafe { _mm256_storeu_ps(a.as_mut_ptr(), v.0) };
            a
        }
        #[inline(always)]
        fn load(self, s: &[u32]) -> YI {
            let s = &s[..8];
            // SAFETY: the token proves AVX2; `s` holds 8 elements (checked above).
            unsafe { YI(_mm256_loadu_si256(s.as_ptr() as *const __m256i)) }
        }
        #[inline(always)]
        fn store(self, s: &mut [u32], v: YI) {
            let s = &mut s[..8];
            // SAFETY: the token proves AVX2; `s` holds 8 elements (checked above).
            unsafe { _mm256_storeu_si256(s.as_mut_ptr() as *mut __m256i, v.0) }
        }
        #[inline(always)]
        fn min(self, a: YF, b: YF) -> YF {
            // SAFETY: the token proves AVX2; registers only.
            unsafe { YF(_mm256_min_ps(a.0, b.0)) }
        }
        #[inline(always)]
        fn max(self, a: YF, b: YF) -> YF {
            // SAFETY: the token proves AVX2; registers only.
            unsafe { YF(_mm256_max_ps(a.0, b.0)) }
        }
        #[inline(always)]
        fn lt(self, a: YF, b: YF) -> YI {
            // SAFETY: the token proves AVX2; registers only.
            unsafe { YI(_mm256_castps_si256(_mm256_cmp_ps::<_CMP_LT_OQ>(a.0, b.0))) }
        }
        #[inline(always)]
        fn le(self, a: YF, b: YF) -> YI {
            // SAFETY: the token proves AVX2; registers only.
            unsafe { YI(_mm256_castps_si256(_mm256_cmp_ps::<_CMP_LE_OQ>(a.0, b.0))) }
        }
        #[inline(always)]
        fn eq(self, a: YF, b: YF) -> YI {
            // SAFETY: the token proves AVX2; registers only.
            unsafe { YI(_mm256_castps_si256(_mm256_cmp_ps::<_CMP_EQ_OQ>(a.0, b.0))) }
        }
        #[inline(always)]
        fn round_u8(self, v: YF) -> YI {
            // SAFETY: the token proves AVX2; registers only. cvtps2dq rounds
            // to nearest even in the default MXCSR mode.
            unsafe { YI(_mm256_cvtps_epi32(_mm256_min_ps(_mm256_max_ps(v.0, _mm256_setzero_ps()), _mm256_set1_ps(255.0)))) }
        }
        #[inline(always)]
        fn andnot(self, a: YI, b: YI) -> YI {
            // SAFETY: the token proves AVX2; registers only.
            unsafe { YI(_mm256_andnot_si256(a.0, b.0)) }
        }
        #[inline(always)]
        fn eq_i(self, a: YI, b: YI) -> YI {
            // SAFETY: the token proves AVX2; registers only.
            unsafe { YI(_mm256_cmpeq_epi32(a.0, b.0)) }
        }
        #[inline(always)]
        fn lt_u(self, a: YI, b: YI) -> YI {
            // SAFETY: the token proves AVX2; registers only. a < b unsigned
            // exactly when a != b and min(a, b) == a.
            unsafe {
                let ne = _mm256_xor_si256(_mm256_cmpeq_epi32(a.0, b.0), _mm256_set1_epi32(-1));
                YI(_mm256_and_si256(ne, _mm256_cmpeq_epi32(_mm256_min_epu32(a.0, b.0), a.0)))
            }
        }
        #[inline(always)]
        fn shl(self, a: YI, n: u32) -> YI {
            // SAFETY: the token proves AVX2; registers only.
            unsafe { YI(_mm256_sll_epi32(a.0, _mm_cvtsi32_si128(n as i32))) }
        }
        #[inline(always)]
        fn any(self, m: YI) -> bool {
            // SAFETY: the token proves AVX2; registers only.
            unsafe { _mm256_testz_si256(m.0, m.0) == 0 }
        }
        #[inline(always)]
        fn sqrt(self, a: YF) -> YF {
            // SAFETY: the token proves AVX2; registers only.
            unsafe { YF(_mm256_sqrt_ps(a.0)) }
        }
        #[inline(always)]
        fn bits(self, a: YF) -> YI {
            // SAFETY: the token proves AVX2; the cast reinterprets a register.
            unsafe { YI(_mm256_castps_si256(a.0)) }
        }
        #[inline(always)]
        fn from_bits(self, a: YI) -> YF {
            // SAFETY: the token proves AVX2; the cast reinterprets a register.
            unsafe { YF(_mm256_castsi256_ps(a.0)) }
        }
        #[inline(always)]
        fn add_i(self, a: YI, b: YI) -> YI {
            // SAFETY: the token proves AVX2; registers only.
            unsafe { YI(_mm256_add_epi32(a.0, b.0)) }
        }
        #[inline(always)]
        fn mul_lo(self, a: YI, b: YI) -> YI {
            // SAFETY: the token proves AVX2; registers only.
            unsafe { YI(_mm256_mullo_epi32(a.0, b.0)) }
        }
        #[inline(always)]
        fn shr(self, a: YI, n: u32) -> YI {
            // SAFETY: the token proves AVX2; registers only.
            unsafe { YI(_mm256_srl_epi32(a.0, _mm_cvtsi32_si128(n as i32))) }
        }
        #[inline(always)]
        fn cvt_i(self, a: YI) -> YF {
            // SAFETY: the token proves AVX2; registers only.
            unsafe { YF(_mm256_cvtepi32_ps(a.0)) }
        }
        #[inline(always)]
        fn gather(self, data: &[u32], idx: YI) -> YI {
            if data.is_empty() || data.len() > i32::MAX as usize {
                return self.splat_i(0);
            }
            // SAFETY: the token proves AVX2. Every index is clamped to
            // data.len() - 1 (unsigned minimum, so "negative" indices clamp
            // too), and that fits a signed 32-bit gather index: each lane
            // reads one in-bounds element of `data`.
            unsafe {
                let i = _mm256_min_epu32(idx.0, _mm256_set1_epi32((data.len() - 1) as i32));
                YI(_mm256_i32gather_epi32::<4>(data.as_ptr() as *const i32, i))
            }
        }
        #[inline(always)]
        fn load4(self, data: &[[u32; 4]], idx: YI) -> [YI; 4] {
            if data.is_empty() {
                return [self.splat_i(0); 4];
            }
            let e = load8(data, self.to_i(idx));
            // SAFETY: the token proves AVX2; registers only. Rows j and
            // j + 4 share a register (low and high half), so the in-lane
            // transpose puts lanes 0..4 low and 4..8 high.
            unsafe {
                let r0 = _mm256_inserti128_si256::<1>(_mm256_castsi128_si256(e[0]), e[4]);
                let r1 = _mm256_inserti128_si256::<1>(_mm256_castsi128_si256(e[1]), e[5]);
                let r2 = _mm256_inserti128_si256::<1>(_mm256_castsi128_si256(e[2]), e[6]);
                let r3 = _mm256_inserti128_si256::<1>(_mm256_castsi128_si256(e[3]), e[7]);
                let (t0, t1) = (_mm256_unpacklo_epi32(r0, r1), _mm256_unpackhi_epi32(r0, r1));
                let (t2, t3) = (_mm256_unpacklo_epi32(r2, r3), _mm256_unpackhi_epi32(r2, r3));
                [YI(_mm256_unpacklo_epi64(t0, t2)), YI(_mm256_unpackhi_epi64(t0, t2)), YI(_mm256_unpacklo_epi64(t1, t3)), YI(_mm256_unpackhi_epi64(t1, t3))]
            }
        }
        #[inline(always)]
        fn cvtt(self, a: YF) -> YI {
            // SAFETY: the token proves AVX2; registers only.
            unsafe { YI(_mm256_cvttps_epi32(a.0)) }
        }
        #[inline(always)]
        fn load_u8(self, b: [u8; 8]) -> YI {
            // SAFETY: the token proves AVX2; registers only.
            unsafe { YI(_mm256_cvtepu8_epi32(_mm_cvtsi64_si128(i64::from_le_bytes(b)))) }
        }
        #[inline(always)]
        fn store_u8(self, v: YI) -> [u8; 8] {
            // SAFETY: the token proves AVX2; registers only. Lanes are at most
            // 255: the packs keep them exact; each 128-bit half then holds its
            // four bytes first.
            unsafe {
                let w = _mm256_packs_epi32(v.0, v.0);
                let b = _mm256_packus_epi16(w, w);
                let lo = _mm_cvtsi128_si32(_mm256_castsi256_si128(b)) as u32 as u64;
                let hi = _mm_cvtsi128_si32(_mm256_extracti128_si256::<1>(b)) as u32 as u64;
                (lo | hi << 32).to_le_bytes()
            }
        }
        #[inline(always)]
        fn depth_ramp(self, z0: f64, dz: f64, k: i32, zmax: u32) -> YI {
            if zmax > i32::MAX as u32 {
                return self.set_i(std::array::from_fn(|j| depth_lane(z0, dz, k + j as i32, zmax)));
            }
            // SAFETY: the token proves AVX2; registers only. After the clamp
            // to [0, zmax] every value fits cvttpd2dq's signed 32-bit range.
            // Multiply and add stay separate (no FMA), as in the scalar path.
            unsafe {
                let (zv, dzv, half) = (_mm256_set1_pd(z0), _mm256_set1_pd(dz), _mm256_set1_pd(0.5));
                let (lo, hi) = (_mm256_setzero_pd(), _mm256_set1_pd(zmax as f64));
                let i0 = _mm_add_epi32(_mm_set1_epi32(k), _mm_setr_epi32(0, 1, 2, 3));
                let i1 = _mm_add_epi32(i0, _mm_set1_epi32(4));
                let v0 = _mm256_add_pd(_mm256_add_pd(zv, _mm256_mul_pd(_mm256_cvtepi32_pd(i0), dzv)), half);
                let v1 = _mm256_add_pd(_mm256_add_pd(zv, _mm256_mul_pd(_mm256_cvtepi32_pd(i1), dzv)), half);
                let q0 = _mm256_cvttpd_epi32(_mm256_min_pd(_mm256_max_pd(v0, lo), hi));
                let q1 = _mm256_cvttpd_epi32(_mm256_min_pd(_mm256_max_pd(v1, lo), hi));
                YI(_mm256_set_m128i(q1, q0))
            }
        }
    }
}
