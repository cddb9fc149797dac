//! Polygon rasterization (OpenGL 1.5 §3.5.1): point sampling at pixel centres
//! with edge functions in 8-bit sub-pixel fixed point. A centre exactly on an
//! edge belongs to the triangle only for left edges and bottom edges, so
//! triangles that share an edge cover each pixel once. Colours are
//! interpolated perspective-correctly, depth linearly in window space.

use super::{pack_color, rgba8, FragmentOps, Target, WinVertex};
use crate::types::CompareFunc;
use glam::Vec4;

/// Sub-pixel bits of the fixed-point vertex positions.
pub const SUBPIXEL_BITS: u32 = 8;
const ONE: i64 = 1 << SUBPIXEL_BITS;
const HALF: i64 = ONE / 2;

/// An attribute plane `a(x, y) = a0 + dx * (x - x0) + dy * (y - y0)`.
#[derive(Clone, Copy, Debug)]
struct Plane {
    a0: f32,
    dx: f32,
    dy: f32,
}

impl Plane {
    #[inline(always)]
    fn new(a: [f32; 3], e1: (f32, f32), e2: (f32, f32), inv_area: f32) -> Plane {
        let d1 = a[1] - a[0];
        let d2 = a[2] - a[0];
        Plane { a0: a[0], dx: (d1 * e2.1 - d2 * e1.1) * inv_area, dy: (d2 * e1.0 - d1 * e2.0) * inv_area }
    }
    #[inline(always)]
    fn at(&self, x: f32, y: f32) -> f32 {
        self.a0 + self.dx * x + self.dy * y
    }
}

/// Converts a window coordinate to fixed point (NaN and huge values saturate).
#[inline(always)]
fn fixed(v: f32) -> i64 {
    // Clamp to +-2^20 pixels so edge products stay far from i64 overflow.
    ((v as f64).clamp(-1048576.0, 1048576.0) * ONE as f64).round() as i64
}

/// One edge function `E(px) = e_row + px * step_x` along a row, with the tie bias applied.
#[derive(Clone, Copy, Debug)]
struct Edge {
    /// Coefficient of y (per fixed-point unit).
    a: i64,
    /// Coefficient of x.
    b: i64,
    /// Constant term, including the tie bias.
    c: i64,
}

impl Edge {
    fn new(x0: i64, y0: i64, x1: i64, y1: i64) -> Edge {
        // E(x, y) = (x1 - x0) * (y - y0) - (y1 - y0) * (x - x0); interior > 0 for CCW.
        let dx = x1 - x0;
        let dy = y1 - y0;
        // Left edges (going down) and bottom edges (horizontal, going right)
        // own their centres, as in llvmpipe; with the snapping to 1/256 this
        // also matches both Mesa drivers for edges a hair from a centre.
        let owns = dy < 0 || (dy == 0 && dx > 0);
        let bias = if owns { 0 } else { -1 };
        Edge { a: dx, b: -dy, c: -dx * y0 + dy * x0 + bias }
    }
    #[inline(always)]
    fn eval(&self, x: i64, y: i64) -> i64 {
        self.a * y + self.b * x + self.c
    }
}

/// Rasterizes a triangle with smooth (per-vertex) or flat colour.
pub fn draw(fb: &mut Target, ops: &FragmentOps, v: [&WinVertex; 3], flat: Option<[f32; 4]>) {
    let ops = &fb.clip(ops);
    if ops.is_empty() {
        return;
    }
    let mut p = [(0i64, 0i64); 3];
    for i in 0..3 {
        if !(v[i].x.is_finite() && v[i].y.is_finite()) {
            return;
        }
        p[i] = (fixed(v[i].x), fixed(v[i].y));
    }
    let area = (p[1].0 - p[0].0) * (p[2].1 - p[0].1) - (p[2].0 - p[0].0) * (p[1].1 - p[0].1);
    if area == 0 {
        return;
    }
    let (v, p) = if area < 0 { ([v[0], v[2], v[1]], [p[0], p[2], p[1]]) } else { (v, p) };
    let area = area.abs();

    // Bounding box of pixel centres, clipped to the fragment bounds.
    let minx = p.iter().map(|q| q.0).min().unwrap_or(0);
    let maxx = p.iter().map(|q| q.0).max().unwrap_or(0);
    let miny = p.iter().map(|q| q.1).min().unwrap_or(0);
    let maxy = p.iter().map(|q| q.1).max().unwrap_or(0);
    let b = ops.bounds;
    let x0 = ((minx - HALF) >> SUBPIXEL_BITS).max(b[0] as i64);
    let x1 = (((maxx - HALF) >> SUBPIXEL_BITS) + 1).min(b[2] as i64);
    let y0 = ((miny - HALF) >> SUBPIXEL_BITS).max(b[1] as i64);
    let y1 = (((maxy - HALF) >> SUBPIXEL_BITS) + 1).min(b[3] as i64);
    if x0 >= x1 || y0 >= y1 {
        return;
    }

    let edges = [
        Edge::new(p[1].0, p[1].1, p[2].0, p[2].1),
        Edge::new(p[2].0, p[2].1, p[0].0, p[0].1),
        Edge::new(p[0].0, p[0].1, p[1].0, p[1].1),
    ];

    // Attribute planes relative to vertex 0 in pixel units.
    let ox = p[0].0 as f32 / ONE as f32;
    let oy = p[0].1 as f32 / ONE as f32;
    let e1 = ((p[1].0 - p[0].0) as f32 / ONE as f32, (p[1].1 - p[0].1) as f32 / ONE as f32);
    let e2 = ((p[2].0 - p[0].0) as f32 / ONE as f32, (p[2].1 - p[0].1) as f32 / ONE as f32);
    let inv_area = (ONE * ONE) as f32 / area as f32;
    let zplane = {
        // Depth in f64: 24 and 32 bit buffers need more than f32's mantissa.
        let (z0, z1, z2) = (v[0].z as f64, v[1].z as f64, v[2].z as f64);
        let ia = (ONE * ONE) as f64 / area as f64;
        let (e1x, e1y, e2x, e2y) = (e1.0 as f64, e1.1 as f64, e2.0 as f64, e2.1 as f64);
        let dzdx = ((z1 - z0) * e2y - (z2 - z0) * e1y) * ia;
        let dzdy = ((z2 - z0) * e1x - (z1 - z0) * e2x) * ia;
        (z0, dzdx, dzdy)
    };
    let w = [v[0].inv_w, v[1].inv_w, v[2].inv_w];
    let affine = w[0] == w[1] && w[1] == w[2];
    let wplane = Plane::new(w, e1, e2, inv_area);
    // A triangle of one colour is shaded flat: exact, and cheaper.
    let flat = flat.or_else(|| (v[0].color == v[1].color && v[1].color == v[2].color).then_some(v[0].color));
    let cplanes: Option<[Plane; 4]> = match flat {
        Some(_) => None,
        None => Some(std::array::from_fn(|c| {
            let a = if affine {
                [v[0].color[c], v[1].color[c], v[2].color[c]]
            } else {
                [v[0].color[c] * w[0], v[1].color[c] * w[1], v[2].color[c] * w[2]]
            };
            Plane::new(a, e1, e2, inv_area)
        })),
    };
    let flat_rgba = flat.map(|c| rgba8(&c)).unwrap_or(0);

    let width = fb.width;
    let fb_max = fb.depth_max;
    let zscale = fb_max as f64;
    for py in y0..y1 {
        let cy = py * ONE + HALF;
        // Find the covered span [lo, hi) of this row.
        let mut lo = x0;
        let mut hi = x1;
        for e in &edges {
            let e_at_x0 = e.eval(x0 * ONE + HALF, cy);
            let step = e.b * ONE;
            if step == 0 {
                if e_at_x0 < 0 {
                    hi = lo;
                }
            } else if step > 0 {
                if e_at_x0 < 0 {
                    // first px with e_at_x0 + k*step >= 0
                    let k = (-e_at_x0 + step - 1) / step;
                    lo = lo.max(x0 + k);
                }
            } else {
                let s = -step;
                if e_at_x0 < 0 {
                    hi = lo;
                } else {
                    let k = e_at_x0 / s; // last k with e - k*s >= 0
                    hi = hi.min(x0 + k + 1);
                }
            }
        }
        if lo >= hi {
            continue;
        }
        let fy = (py as f32 + 0.5) - oy;
        let fx0 = (lo as f32 + 0.5) - ox;
        let row = (py as i32 - fb.y0) as usize * width;
        let range = row + lo as usize..row + hi as usize;
        let z = (zplane.0 + zplane.1 * fx0 as f64 + zplane.2 * fy as f64) * zscale;
        let mut s = Span {
            z,
            dz: zplane.1 * zscale,
            iw: wplane.at(fx0, fy),
            diw: wplane.dx,
            col: Vec4::ZERO,
            dcol: Vec4::ZERO,
            flat: flat_rgba,
            depth_pass: ops.depth_func.map_or(0b111, depth_pass_bits),
        };
        if let Some(cp) = &cplanes {
            s.col = Vec4::from_array(std::array::from_fn(|c| cp[c].at(fx0, fy))) * 255.0;
            s.dcol = Vec4::from_array(std::array::from_fn(|c| cp[c].dx)) * 255.0;
        }
        let color = &mut fb.color[range.clone()];
        let depth: &mut [u32] = if ops.depth_func.is_some() { &mut fb.depth[range] } else { &mut [] };
        match (ops.depth_func, cplanes.is_some(), affine) {
            (None, false, _) => span::<false, false, false>(color, depth, ops, fb_max, s),
            (None, true, true) => span::<false, true, false>(color, depth, ops, fb_max, s),
            (None, true, false) => span::<false, true, true>(color, depth, ops, fb_max, s),
            (Some(_), false, _) => span::<true, false, false>(color, depth, ops, fb_max, s),
            (Some(_), true, true) => span::<true, true, false>(color, depth, ops, fb_max, s),
            (Some(_), true, false) => span::<true, true, true>(color, depth, ops, fb_max, s),
        }
    }
}

/// Interpolants at the start of a span and their steps along x.
#[derive(Clone, Copy)]
struct Span {
    /// Depth in depth-buffer units.
    z: f64,
    dz: f64,
    /// 1/w.
    iw: f32,
    diw: f32,
    /// Colour scaled to [0, 255] (divided by w when perspective-correct).
    col: Vec4,
    dcol: Vec4,
    /// The packed colour of flat shading.
    flat: u32,
    /// The depth function as a pass bit for less (bit 0), equal (1), greater (2).
    depth_pass: u32,
}

/// The pass bits of a depth function (see `Span::depth_pass`).
fn depth_pass_bits(f: CompareFunc) -> u32 {
    match f {
        CompareFunc::Never => 0b000,
        CompareFunc::Less => 0b001,
        CompareFunc::Equal => 0b010,
        CompareFunc::Lequal => 0b011,
        CompareFunc::Greater => 0b100,
        CompareFunc::Notequal => 0b101,
        CompareFunc::Gequal => 0b110,
        CompareFunc::Always => 0b111,
    }
}

/// Shades one span: depth test, colour, masked write. `DEPTH`: a depth test
/// runs; `SMOOTH`: colours are interpolated; `PERSP`: divided by interpolated 1/w.
/// Interpolants are evaluated as `start + i * step` (no accumulated drift), so
/// the 4-pixel path and the scalar path give the same values.
#[inline(always)]
fn span<const DEPTH: bool, const SMOOTH: bool, const PERSP: bool>(
    color: &mut [u32],
    depth: &mut [u32],
    ops: &FragmentOps,
    zmax: u32,
    s: Span,
) {
    let start = span4::<DEPTH, SMOOTH, PERSP>(color, depth, ops, zmax, &s);
    let mask = ops.color_mask;
    for i in start..color.len() {
        let fi = i as f32;
        let pass = if DEPTH {
            let zv = ((s.z + i as f64 * s.dz + 0.5) as u32).min(zmax);
            let d = &mut depth[i];
            let ok = (s.depth_pass >> ((zv >= *d) as u32 + (zv > *d) as u32)) & 1 != 0;
            if ok && ops.depth_write {
                *d = zv;
            }
            ok
        } else {
            true
        };
        if pass {
            let rgba = if SMOOTH { pack_color(pixel_color::<PERSP>(&s, fi)) } else { s.flat };
            let dst = &mut color[i];
            *dst = (*dst & !mask) | (rgba & mask);
        }
    }
}

/// The colour of pixel `i` of a span, in [0, 255] scale.
#[inline(always)]
fn pixel_color<const PERSP: bool>(s: &Span, i: f32) -> Vec4 {
    let c = s.col + s.dcol * i;
    if PERSP {
        c * (1.0 / (s.iw + s.diw * i))
    } else {
        c
    }
}

/// Shades the span four pixels at a time with SSE2 (depth test, colour pack,
/// masked writes); returns how many pixels it did (a multiple of 4).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
#[allow(unsafe_code)]
fn span4<const DEPTH: bool, const SMOOTH: bool, const PERSP: bool>(
    color: &mut [u32],
    depth: &mut [u32],
    ops: &FragmentOps,
    zmax: u32,
    s: &Span,
) -> usize {
    use std::arch::x86_64::*;
    let n = color.len() & !3;
    // Depth values are compared as signed 32-bit lanes.
    if n == 0 || (DEPTH && (zmax > i32::MAX as u32 || depth.len() < n)) {
        return 0;
    }
    let bit = |b: u32| if s.depth_pass & b != 0 { -1 } else { 0 };
    // SAFETY: SSE2 is part of the x86_64 baseline. Every load and store is
    // unaligned and covers exactly one 4-element chunk of `color` or `depth`,
    // both at least `n` long (checked above), so no access leaves the slices.
    unsafe {
        let (m_lt, m_eq, m_gt) = (_mm_set1_epi32(bit(1)), _mm_set1_epi32(bit(2)), _mm_set1_epi32(bit(4)));
        let zmaxv = _mm_set1_epi32(zmax as i32);
        let cmask = _mm_set1_epi32(ops.color_mask as i32);
        let flat = _mm_set1_epi32(s.flat as i32);
        for k in (0..n).step_by(4) {
            let pass = if DEPTH {
                let z = |i: usize| s.z + i as f64 * s.dz + 0.5;
                let zk = |j: usize| _mm_set_pd(z(k + j + 1), z(k + j));
                let (z01, z23) = (zk(0), zk(2));
                let mut zi = _mm_unpacklo_epi64(_mm_cvttpd_epi32(z01), _mm_cvttpd_epi32(z23));
                // clamp to [0, zmax] (SSE2 has no 32-bit min/max)
                zi = _mm_andnot_si128(_mm_srai_epi32(zi, 31), zi);
                let over = _mm_cmpgt_epi32(zi, zmaxv);
                zi = _mm_or_si128(_mm_and_si128(over, zmaxv), _mm_andnot_si128(over, zi));
                let dp = depth.as_mut_ptr().add(k) as *mut __m128i;
                let d = _mm_loadu_si128(dp);
                let pass = _mm_or_si128(
                    _mm_or_si128(_mm_and_si128(_mm_cmplt_epi32(zi, d), m_lt), _mm_and_si128(_mm_cmpeq_epi32(zi, d), m_eq)),
                    _mm_and_si128(_mm_cmpgt_epi32(zi, d), m_gt),
                );
                if _mm_movemask_epi8(pass) == 0 {
                    continue;
                }
                if ops.depth_write {
                    _mm_storeu_si128(dp, _mm_or_si128(_mm_and_si128(pass, zi), _mm_andnot_si128(pass, d)));
                }
                pass
            } else {
                _mm_set1_epi32(-1)
            };
            let src = if SMOOTH {
                let px = |j: usize| _mm_cvtps_epi32(pixel_color::<PERSP>(s, (k + j) as f32).clamp(Vec4::ZERO, Vec4::splat(255.0)).into());
                let (p0, p1, p2, p3) = (px(0), px(1), px(2), px(3));
                _mm_packus_epi16(_mm_packs_epi32(p0, p1), _mm_packs_epi32(p2, p3))
            } else {
                flat
            };
            let m = _mm_and_si128(cmask, pass);
            let cp = color.as_mut_ptr().add(k) as *mut __m128i;
            let dst = _mm_loadu_si128(cp);
            _mm_storeu_si128(cp, _mm_or_si128(_mm_andnot_si128(m, dst), _mm_and_si128(src, m)));
        }
    }
    n
}

/// Without SSE2 every pixel takes the scalar path.
#[cfg(not(target_arch = "x86_64"))]
#[inline(always)]
fn span4<const DEPTH: bool, const SMOOTH: bool, const PERSP: bool>(
    _color: &mut [u32],
    _depth: &mut [u32],
    _ops: &FragmentOps,
    _zmax: u32,
    _s: &Span,
) -> usize {
    0
}
