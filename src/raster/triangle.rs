//! Polygon rasterization (OpenGL 1.5 §3.5.1): point sampling at pixel centres
//! with edge functions in 8-bit sub-pixel fixed point. A centre exactly on an
//! edge belongs to the triangle only for left edges and bottom edges, so
//! triangles that share an edge cover each pixel once. Colours are
//! interpolated perspective-correctly, depth linearly in window space.
//!
//! [`queue`] (fixed-point positions, winding, bounding box) runs once per
//! triangle on the calling thread, when it is queued; [`Queued::setup`]
//! (edge functions, attribute planes) runs in each band that draws it, on
//! a raster thread; [`draw`] rasterizes a set-up triangle inside one band,
//! emitting groups of 8 pixels of a row into the fragment pipeline.

use super::fragment::{stencil_only, Addr, FragmentState, Group, Shade, Stage};
use super::simd::{prefetch, Isolated, Simd};
use super::{Target, Vary, WinVertex, MAX_VARYINGS};

/// Sub-pixel bits of the fixed-point vertex positions.
pub const SUBPIXEL_BITS: u32 = 8;
const ONE: i64 = 1 << SUBPIXEL_BITS;
const HALF: i64 = ONE / 2;

/// An attribute plane `a(x, y) = a0 + dx * (x - x0) + dy * (y - y0)`.
#[derive(Clone, Copy, Debug, Default)]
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
    // Round half away from zero without a libm call: |x| < 2^29 and x has
    // at most 24 significant bits, so x ± 0.5 is exact and truncation rounds.
    let x = (v as f64).clamp(-1048576.0, 1048576.0) * ONE as f64;
    (x + 0.5f64.copysign(x)) as i64
}

/// One edge function `E(px) = e_row + px * step_x` along a row, with the tie bias applied.
#[derive(Clone, Copy, Debug, Default)]
struct Edge {
    /// Coefficient of y (per fixed-point unit; |a| < 2^30 as positions are clamped to ±2^28).
    a: i32,
    /// Coefficient of x.
    b: i32,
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
        Edge { a: dx as i32, b: -dy as i32, c: -dx * y0 + dy * x0 + bias }
    }
    #[inline(always)]
    fn eval(&self, x: i64, y: i64) -> i64 {
        self.a as i64 * y + self.b as i64 * x + self.c
    }
}

/// A triangle as queued ([`queue`], on the calling thread): what binning
/// needs and what the bands set it up from ([`Queued::setup`], on the
/// raster threads). Kept small: the calling thread writes one per
/// triangle and a raster thread reads it from another core's cache.
#[derive(Clone, Debug)]
pub struct Queued {
    /// Fixed-point window positions, counter-clockwise.
    p: [[i32; 2]; 3],
    /// Pixel rectangle `[x0, x1) x [y0, y1)` of the bounding box of centres, clipped to the bounds.
    x0: i32,
    x1: i32,
    y0: i32,
    y1: i32,
    /// The vertices' window depths, 1/w and colours, in the order of `p`.
    z: [f32; 3],
    w: [f32; 3],
    col: [[f32; 4]; 3],
    /// Offset of the vertices' varyings (the fragment state's layout count
    /// of each, in the order of `p`) in the queue's arena.
    var: u32,
    /// The triangle faces back (two-sided per-fragment lighting).
    back: bool,
    /// GL_POLYGON_SMOOTH: drawn by [`draw_smooth`] (the bounding box holds
    /// every pixel the triangle touches).
    pub aa: bool,
    /// GL_DEPTH_CLAMP: the window depth range fragment depths are clamped to.
    pub zclamp: Option<[f32; 2]>,
    /// GL_POLYGON_STIPPLE (§3.5.2): bit x mod 32 of row y mod 32 says
    /// whether the fragment at window (x, y) is produced.
    pub stipple: Option<std::sync::Arc<[u32; 32]>>,
}

impl Queued {
    /// Window rows `[y0, y1)` the triangle covers.
    pub fn rows(&self) -> (i32, i32) {
        (self.y0, self.y1)
    }
}

/// A triangle ready to rasterize in a band: [`Queued::setup`].
#[derive(Clone, Debug)]
pub struct Setup<'q> {
    edges: [Edge; 3],
    x0: i32,
    x1: i32,
    y0: i32,
    y1: i32,
    /// Vertex 0 in pixel units (the origin of the planes).
    ox: f32,
    oy: f32,
    /// Edge vectors v1 − v0 and v2 − v0 in pixels, and 1 / (twice the
    /// area) in fixed-point units: what the attribute planes are made of.
    e: [f32; 4],
    ia: f64,
    z: [f32; 3],
    w: [f32; 3],
    col: &'q [[f32; 4]; 3],
    affine: bool,
    /// The colour is interpolated (else flat: `col[0]`).
    smooth: bool,
    back: bool,
    zclamp: Option<[f32; 2]>,
    stipple: Option<&'q [u32; 32]>,
}

/// Prepares a triangle for the pixels of `bounds` and appends it to
/// `out`; false (and nothing appended) when it covers no pixel centre
/// there. The first `nv` values of the varyings `var` of its vertices are
/// appended to `arena`. `aa`: the triangle is antialiased (it covers every
/// pixel its area touches); `(zclamp, stipple)`: see [`Queued`].
#[allow(clippy::too_many_arguments)]
#[inline]
pub fn queue(v: [&WinVertex; 3], var: [&Vary; 3], nv: usize, back: bool, bounds: [i32; 4], aa: bool, (zclamp, stipple): (Option<[f32; 2]>, &Option<std::sync::Arc<[u32; 32]>>), arena: &mut Vec<f32>, out: &mut Vec<Queued>) -> bool {
    let mut p = [(0i64, 0i64); 3];
    for i in 0..3 {
        if !(v[i].x.is_finite() && v[i].y.is_finite()) {
            return false;
        }
        p[i] = (fixed(v[i].x), fixed(v[i].y));
    }
    let area = (p[1].0 - p[0].0) * (p[2].1 - p[0].1) - (p[2].0 - p[0].0) * (p[1].1 - p[0].1);
    if area == 0 {
        return false;
    }
    let (v, var, p) = if area < 0 { ([v[0], v[2], v[1]], [var[0], var[2], var[1]], [p[0], p[2], p[1]]) } else { (v, var, p) };

    // Bounding box of pixel centres, clipped to the fragment bounds.
    let minx = p[0].0.min(p[1].0).min(p[2].0);
    let maxx = p[0].0.max(p[1].0).max(p[2].0);
    let miny = p[0].1.min(p[1].1).min(p[2].1);
    let maxy = p[0].1.max(p[1].1).max(p[2].1);
    let b = bounds;
    // Antialiased: the pixels whose squares the box overlaps.
    let (lo, hi) = if aa { (0, 1) } else { (HALF, HALF) };
    let x0 = ((minx - lo) >> SUBPIXEL_BITS).max(b[0] as i64);
    let x1 = (((maxx - hi) >> SUBPIXEL_BITS) + 1).min(b[2] as i64);
    let y0 = ((miny - lo) >> SUBPIXEL_BITS).max(b[1] as i64);
    let y1 = (((maxy - hi) >> SUBPIXEL_BITS) + 1).min(b[3] as i64);
    if x0 >= x1 || y0 >= y1 {
        return false;
    }
    let at = arena.len() as u32;
    let nv = nv.min(MAX_VARYINGS);
    if nv > 0 {
        for vr in var {
            arena.extend_from_slice(&vr[..nv]);
        }
    }
    // |fixed| <= 2^28, so the positions fit in i32.
    let p = p.map(|(x, y)| [x as i32, y as i32]);
    let (x0, x1, y0, y1) = (x0 as i32, x1 as i32, y0 as i32, y1 as i32);
    out.push(Queued {
        p,
        x0,
        x1,
        y0,
        y1,
        z: [v[0].z, v[1].z, v[2].z],
        w: [v[0].inv_w, v[1].inv_w, v[2].inv_w],
        col: [v[0].color, v[1].color, v[2].color],
        var: at,
        back,
        aa,
        zclamp,
        stipple: stipple.clone(),
    });
    true
}

impl Queued {
    /// Sets the triangle up where it is drawn: edge functions, the
    /// geometry of its planes, and the planes of its `nv` varyings (a0, dx,
    /// dy each, divided by w when perspective-correct) into `planes`, from
    /// the values at its offset in `arena`. A triangle whose vertices have
    /// one colour is shaded flat (flat shading gives all three the
    /// provoking vertex's colour).
    #[inline(always)]
    pub fn setup<'q>(&'q self, arena: &[f32], nv: usize, planes: &mut [f32; 3 * MAX_VARYINGS]) -> Setup<'q> {
        let p = self.p.map(|[x, y]| (x as i64, y as i64));
        let area = (p[1].0 - p[0].0) * (p[2].1 - p[0].1) - (p[2].0 - p[0].0) * (p[1].1 - p[0].1);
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
        // One division (its latency is much of a small triangle's setup).
        let ia = (ONE * ONE) as f64 / area.max(1) as f64;
        let inv_area = ia as f32;
        let w = self.w;
        let affine = w[0] == w[1] && w[1] == w[2];
        // A triangle of one colour is shaded flat: exact, and cheaper.
        let v = &self.col;
        let smooth = !(v[0] == v[1] && v[1] == v[2]);
        let nv = nv.min(MAX_VARYINGS);
        let at = self.var as usize;
        if let Some(var) = arena.get(at..at + 3 * nv) {
            let (v0, rest) = var.split_at(nv);
            let (v1, v2) = rest.split_at(nv);
            for k in 0..nv {
                let a = if affine { [v0[k], v1[k], v2[k]] } else { [v0[k] * w[0], v1[k] * w[1], v2[k] * w[2]] };
                let pl = Plane::new(a, e1, e2, inv_area);
                planes[3 * k..3 * k + 3].copy_from_slice(&[pl.a0, pl.dx, pl.dy]);
            }
        }
        Setup {
            edges,
            x0: self.x0,
            x1: self.x1,
            y0: self.y0,
            y1: self.y1,
            ox,
            oy,
            e: [e1.0, e1.1, e2.0, e2.1],
            ia,
            z: self.z,
            w,
            col: &self.col,
            affine,
            smooth,
            back: self.back,
            zclamp: self.zclamp,
            stipple: self.stipple.as_deref(),
        }
    }
}

/// The attribute planes of a set-up triangle: depth (in f64), 1/w and colour.
struct Planes {
    /// Depth plane (z0, dz/dx, dz/dy) in window units, in f64.
    z: (f64, f64, f64),
    w: Plane,
    /// Colour planes (divided by w when perspective-correct); a flat
    /// colour is in their `a0`.
    color: [Plane; 4],
}

impl Setup<'_> {
    /// The planes, computed where the triangle is drawn (on a raster
    /// thread: the calling thread, which also transforms and lights the
    /// vertices, does only what binning needs).
    #[inline(always)]
    fn planes(&self) -> Planes {
        let (e1, e2) = ((self.e[0], self.e[1]), (self.e[2], self.e[3]));
        let ia = self.ia;
        let inv_area = ia as f32;
        let z = self.zplane();
        let w = self.w;
        let mut color = [Plane::default(); 4];
        let v = &self.col;
        if self.smooth {
            // A plain loop: `array::from_fn` here was left as 4 calls of a closure.
            for (c, p) in color.iter_mut().enumerate() {
                let a = if self.affine { [v[0][c], v[1][c], v[2][c]] } else { [v[0][c] * w[0], v[1][c] * w[1], v[2][c] * w[2]] };
                *p = Plane::new(a, e1, e2, inv_area);
            }
        } else {
            for (p, a0) in color.iter_mut().zip(v[0]) {
                p.a0 = a0;
            }
        }
        Planes { z, w: Plane::new(w, e1, e2, inv_area), color }
    }
}

impl Setup<'_> {
    /// The edges' reciprocal x steps: the span ends come from a multiply
    /// and an exact correction, not a 64-bit division per edge and row.
    #[inline(always)]
    fn inv_steps(&self) -> [f64; 3] {
        self.edges.each_ref().map(|e| 1.0 / (e.b as f64 * ONE as f64).abs())
    }

    /// The covered span `[lo, hi)` of row `py` within columns `[x0, x1)`
    /// (convex: one span; empty when `lo >= hi`), with `inv` from
    /// [`Setup::inv_steps`].
    #[inline(always)]
    fn span(&self, inv: &[f64; 3], x0: i64, x1: i64, py: i64) -> (i64, i64) {
        let cy = py * ONE + HALF;
        let mut lo = x0;
        let mut hi = x1;
        for (e, &inv) in self.edges.iter().zip(inv.iter()) {
            let e_at_x0 = e.eval(x0 * ONE + HALF, cy);
            let step = e.b as i64 * ONE;
            if step == 0 {
                if e_at_x0 < 0 {
                    hi = lo;
                }
            } else if step > 0 {
                if e_at_x0 < 0 {
                    // first px with e_at_x0 + k*step >= 0
                    let k = div_ceil_pos(-e_at_x0, step, inv);
                    lo = lo.max(x0 + k);
                }
            } else {
                let s = -step;
                if e_at_x0 < 0 {
                    hi = lo;
                } else {
                    let k = div_floor_pos(e_at_x0, s, inv); // last k with e - k*s >= 0
                    hi = hi.min(x0 + k + 1);
                }
            }
        }
        (lo, hi)
    }

    /// The depth plane (z0, dz/dx, dz/dy) in window units, in f64 (24 and
    /// 32 bit buffers need more than f32's mantissa).
    #[inline(always)]
    fn zplane(&self) -> (f64, f64, f64) {
        let (e1, e2) = ((self.e[0], self.e[1]), (self.e[2], self.e[3]));
        let ia = self.ia;
        let (z0, z1, z2) = (self.z[0] as f64, self.z[1] as f64, self.z[2] as f64);
        let (e1x, e1y, e2x, e2y) = (e1.0 as f64, e1.1 as f64, e2.0 as f64, e2.1 as f64);
        let dzdx = ((z1 - z0) * e2y - (z2 - z0) * e1y) * ia;
        let dzdy = ((z2 - z0) * e1x - (z1 - z0) * e2x) * ia;
        (z0, dzdx, dzdy)
    }
}

/// Rasterizes the part of set-up triangle `tri` inside band `t` through the fragment pipeline of `st`.
#[inline(always)]
pub fn draw<S: Simd>(s: S, t: &mut Target, st: &FragmentState, tri: &Setup, vplanes: &[f32], g: &mut Group<S>) {
    let grad_from = if st.key.texture { st.key.layout.tex_at(0) } else { usize::MAX };
    // The bounding box was clipped to the state's bounds at setup; the band
    // clips it again (rows, and columns in case the state is older than the window).
    let (x0, x1) = (tri.x0.max(0) as i64, tri.x1.min(t.width as i32) as i64);
    let (y0, y1) = (tri.y0.max(t.y0) as i64, tri.y1.min(t.y1) as i64);
    let width = t.width;
    let zscale = t.depth_max as f64;
    let zmax = t.depth_max;
    let depth = st.key.depth_func.is_some();
    if y0 >= y1 || x0 >= x1 {
        return;
    }
    // Facing is known before shading (the stencil test may run first).
    g.back = tri.back;
    g.cov = s.splat(1.0);
    if let (true, None, None, Some(&Stage::StencilDepth { depth, pass, write })) = (st.pipeline.stencil_only, &tri.stipple, tri.zclamp, st.pipeline.stages().first()) {
        // The common depth tests as constants, so their unused compares vanish.
        let r = (x0, x1, y0, y1);
        match (depth, pass) {
            (true, 0b001) => draw_stencil::<S, 0b001>(s, t, st, tri, r, true, pass, write, g),
            (true, 0b011) => draw_stencil::<S, 0b011>(s, t, st, tri, r, true, pass, write, g),
            _ => draw_stencil::<S, 0xff>(s, t, st, tri, r, depth, pass, write, g),
        }
        return;
    }
    let pl = tri.planes();
    let inv = tri.inv_steps();
    // Depth clamp: clamping the rounded values equals rounding the clamped
    // depths (rounding is monotonic).
    let zclamp = tri.zclamp.map(|[lo, hi]| (s.splat_i(t.depth_value(lo as f64)), s.splat_i(t.depth_value(hi as f64))));
    for py in y0..y1 {
        let (lo, hi) = tri.span(&inv, x0, x1, py);
        if lo >= hi {
            continue;
        }
        let fy = (py as f32 + 0.5) - tri.oy;
        let fx0 = (lo as f32 + 0.5) - tri.ox;
        let row = (py as i32 - t.y0) as usize * width;
        // The next row's span starts near this one's: ask for its pixels now.
        let next = row + width + lo as usize;
        if let (Some(d), Some(c)) = (t.depth.get(next), t.color.get(next)) {
            prefetch(d);
            prefetch(c);
        }
        let z = (pl.z.0 + pl.z.1 * fx0 as f64 + pl.z.2 * fy as f64) * zscale;
        let dz = pl.z.1 * zscale;
        let n = (hi - lo) as usize;
        // Interpolants at the span start and their steps; pixel i of the
        // span gets start + i * step (no accumulated drift).
        let zero = s.splat(0.0);
        let mut sh = SpanShade { k: 0, iw: s.splat(pl.w.at(fx0, fy)), diw: s.splat(pl.w.dx), col: [zero; 4], dcol: [zero; 4], smooth: false, persp: !tri.affine, vplanes, fx0, fy, back: tri.back, grad_from, x0: lo as i32, y: py as i32 };
        if tri.smooth {
            for (c, p) in pl.color.iter().enumerate() {
                sh.col[c] = s.splat(p.at(fx0, fy) * 255.0);
                sh.dcol[c] = s.splat(p.dx * 255.0);
            }
            sh.smooth = true;
        } else {
            for (c, p) in pl.color.iter().enumerate() {
                sh.col[c] = s.splat(p.a0 * 255.0);
            }
        }
        let mut k = 0;
        while k < n {
            let cnt = (n - k).min(8);
            let mut zl = if depth { s.depth_ramp(z, dz, k as i32, zmax) } else { s.splat_i(0) };
            if let (Some((lo, hi)), true) = (zclamp, depth) {
                zl = s.select(s.lt_u(zl, lo), lo, zl);
                zl = s.select(s.lt_u(hi, zl), hi, zl);
            }
            // One group per triangle, its lanes reset per 8 pixels.
            g.mask = s.first(cnt);
            if let Some(p) = &tri.stipple {
                let x = lo as usize + k;
                let bits = p[py as usize & 31].rotate_right((x & 31) as u32);
                if bits & 0xff == 0 {
                    k += 8;
                    continue;
                }
                g.mask = g.mask & s.set_i(std::array::from_fn(|j| if bits >> j & 1 != 0 { u32::MAX } else { 0 }));
            }
            g.z = zl;
            let at = Addr::Span { base: row + lo as usize + k, n: cnt };
            sh.k = k as i32;
            st.run(s, t, &at, g, &sh);
            k += 8;
        }
    }
}

/// The rows of a triangle under a stencil-only pipeline
/// ([`super::fragment::Pipeline::stencil_only`]) in the box `(x0, x1, y0,
/// y1)`: spans straight into [`stencil_only`], with no shading set up.
/// `depth`, `pass`, `write` are the stage's (`P`: see [`stencil_only`]).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn draw_stencil<S: Simd, const P: u8>(s: S, t: &mut Target, st: &FragmentState, tri: &Setup, (x0, x1, y0, y1): (i64, i64, i64, i64), depth: bool, pass: u8, write: bool, g: &mut Group<S>) {
    let side = &st.stencil[tri.back as usize];
    let z = tri.zplane();
    let (zscale, zmax, width) = (t.depth_max as f64, t.depth_max, t.width);
    let inv = tri.inv_steps();
    for py in y0..y1 {
        let (lo, hi) = tri.span(&inv, x0, x1, py);
        if lo >= hi {
            continue;
        }
        let row = (py as i32 - t.y0) as usize * width;
        let next = row + width + lo as usize;
        if let (Some(d), Some(m)) = (t.depth.get(next), t.stencil.get(next)) {
            prefetch(d);
            prefetch(m);
        }
        // As in `draw`: the same start and steps, so the same depths.
        let fy = (py as f32 + 0.5) - tri.oy;
        let fx0 = (lo as f32 + 0.5) - tri.ox;
        let zs = (z.0 + z.1 * fx0 as f64 + z.2 * fy as f64) * zscale;
        let dz = z.1 * zscale;
        let (n, base) = ((hi - lo) as usize, row + lo as usize);
        let mut k = 0;
        while k < n {
            let cnt = (n - k).min(8);
            let zl = if depth { s.depth_ramp(zs, dz, k as i32, zmax) } else { s.splat_i(0) };
            stencil_only::<S, P>(s, t, base + k, cnt, s.first(cnt), zl, side, depth, pass, write, g);
            k += 8;
        }
    }
}

/// `ceil(n / d)` for `n > 0`, `d > 0`, from `inv` ≈ 1 / d: the estimate is
/// within one of the quotient for the magnitudes of edge functions (below
/// 2^53), and the loops make it exact.
#[inline(always)]
fn div_ceil_pos(n: i64, d: i64, inv: f64) -> i64 {
    let mut k = (n as f64 * inv) as i64;
    while k * d < n {
        k += 1;
    }
    while k > 0 && (k - 1) * d >= n {
        k -= 1;
    }
    k
}

/// `floor(n / d)` for `n >= 0`, `d > 0`, as [`div_ceil_pos`].
#[inline(always)]
fn div_floor_pos(n: i64, d: i64, inv: f64) -> i64 {
    let mut k = (n as f64 * inv) as i64;
    while k > 0 && k * d > n {
        k -= 1;
    }
    while (k + 1) * d <= n {
        k += 1;
    }
    k
}

/// The interpolants of one span of a triangle at its group starting at pixel `k`.
struct SpanShade<'a, S: Simd> {
    k: i32,
    iw: S::F,
    diw: S::F,
    /// Colour in [0, 255] scale (divided by w when perspective-correct) and its step.
    col: [S::F; 4],
    dcol: [S::F; 4],
    smooth: bool,
    /// Attributes are divided by w (perspective-correct).
    persp: bool,
    /// The varyings' planes (a0, dx, dy each), evaluated per group at
    /// pixel (fx0 + k + lane, fy) relative to the planes' origin.
    vplanes: &'a [f32],
    fx0: f32,
    fy: f32,
    back: bool,
    /// The first varying whose slopes the fragments need (texture coordinates).
    grad_from: usize,
    /// Window position of the span's first pixel.
    x0: i32,
    y: i32,
}

impl<S: Simd> Shade<S> for SpanShade<'_, S> {
    #[inline(always)]
    fn shade(&self, s: S, g: &mut Group<S>) {
        let i = s.index(self.k);
        let w = self.iw + self.diw * i;
        g.inv_w = w;
        let nv = self.vplanes.len() / 3;
        let r = if self.persp && (self.smooth || nv > 0) { s.splat(1.0) / w } else { s.splat(1.0) };
        if self.smooth {
            let (col, dcol) = (&self.col, &self.dcol);
            let c = [col[0] + dcol[0] * i, col[1] + dcol[1] * i, col[2] + dcol[2] * i, col[3] + dcol[3] * i];
            g.color = if self.persp { [c[0] * r, c[1] * r, c[2] * r, c[3] * r] } else { c };
        } else {
            g.color = self.col;
        }
        if !self.vplanes.is_empty() {
            // `i` holds the lanes' pixel offsets k..k+7 from the span start.
            let x = self.fx0;
            for (v, p) in g.var.iter_mut().zip(self.vplanes.chunks_exact(3)) {
                let val = s.splat(p[0] + p[1] * x + p[2] * self.fy) + s.splat(p[1]) * i;
                *v = if self.persp { val * r } else { val };
            }
            g.back = self.back;
            // The texture stage's derivatives: the planes' slopes.
            if self.grad_from < self.vplanes.len() / 3 {
                for (d, p) in g.grad.iter_mut().zip(self.vplanes.chunks_exact(3)).skip(self.grad_from) {
                    *d = [p[1], p[2]];
                }
                g.persp = self.persp;
                g.px = self.x0 + self.k;
                g.py = self.y;
            }
        }
    }
}

/// Rasterizes an antialiased set-up triangle (GL_POLYGON_SMOOTH, §3.5.3)
/// inside band `t`: every pixel whose square the triangle overlaps is a
/// fragment, its coverage the exact area of the overlap (the square
/// clipped by the three edges) where an edge crosses the square, 1 inside;
/// the attributes are those of the pixel centre, as for aliased triangles
/// (extrapolated for centres outside). Mesa's drivers ignore
/// GL_POLYGON_SMOOTH; this follows the spec.
///
/// A rare path kept out of the hot rasterizer loops: a function of its own
/// ([`Simd::isolate`]), compiled for the SIMD level all the same.
#[inline(always)]
pub fn draw_smooth<S: Simd>(s: S, t: &mut Target, st: &FragmentState, tri: &Setup, vplanes: &[f32], g: &mut Group<S>) {
    s.isolate(SmoothTriangle { t, st, tri, vplanes, g });
}

/// The arguments of [`draw_smooth`].
struct SmoothTriangle<'a, 't, S: Simd> {
    t: &'a mut Target<'t>,
    st: &'a FragmentState,
    tri: &'a Setup<'a>,
    vplanes: &'a [f32],
    g: &'a mut Group<S>,
}

impl<S: Simd> Isolated<S> for SmoothTriangle<'_, '_, S> {
    type Out = ();
    #[inline(always)]
    fn run(self, s: S) {
        smooth(s, self.t, self.st, self.tri, self.vplanes, self.g);
    }
}

/// The body of [`draw_smooth`].
#[inline(always)]
fn smooth<S: Simd>(s: S, t: &mut Target, st: &FragmentState, tri: &Setup, vplanes: &[f32], g: &mut Group<S>) {
    let grad_from = if st.key.texture { st.key.layout.tex_at(0) } else { usize::MAX };
    let (x0, x1) = (tri.x0.max(0) as i64, tri.x1.min(t.width as i32) as i64);
    let (y0, y1) = (tri.y0.max(t.y0) as i64, tri.y1.min(t.y1) as i64);
    if y0 >= y1 || x0 >= x1 {
        return;
    }
    let width = t.width;
    let zscale = t.depth_max as f64;
    let zmax = t.depth_max;
    let depth = st.key.depth_func.is_some();
    let pl = tri.planes();
    g.back = tri.back;
    let zclamp = tri.zclamp.map(|[lo, hi]| (s.splat_i(t.depth_value(lo as f64)), s.splat_i(t.depth_value(hi as f64))));
    // Each edge's largest change over half a pixel in x and y: a square
    // whose centre is within it of the edge may be crossed by the edge.
    let reach = tri.edges.map(|e| (e.a as i64).abs() * HALF + (e.b as i64).abs() * HALF);
    // The edge functions in pixel units for the exact areas: f = A y + B x + C.
    let unit = (ONE * ONE) as f64;
    let fe = tri.edges.map(|e| (e.a as f64 / ONE as f64, e.b as f64 / ONE as f64, e.c as f64 / unit));
    for py in y0..y1 {
        let cy = py * ONE + HALF;
        // The pixels whose centre is within each edge's reach (a superset of those touched).
        let (mut lo, mut hi) = (x0, x1);
        for (e, r) in tri.edges.iter().zip(reach) {
            let at0 = e.eval(x0 * ONE + HALF, cy) + r;
            let step = e.b as i64 * ONE;
            if step == 0 {
                if at0 <= 0 {
                    hi = lo;
                }
            } else if step > 0 {
                if at0 <= 0 {
                    lo = lo.max(x0 + (-at0) / step + 1);
                }
            } else if at0 <= 0 {
                hi = lo;
            } else {
                hi = hi.min(x0 + (at0 - 1) / -step + 1);
            }
        }
        if lo >= hi {
            continue;
        }
        let fy = (py as f32 + 0.5) - tri.oy;
        let fx0 = (lo as f32 + 0.5) - tri.ox;
        let row = (py as i32 - t.y0) as usize * width;
        let z = (pl.z.0 + pl.z.1 * fx0 as f64 + pl.z.2 * fy as f64) * zscale;
        let dz = pl.z.1 * zscale;
        let zero = s.splat(0.0);
        let mut sh = SpanShade { k: 0, iw: s.splat(pl.w.at(fx0, fy)), diw: s.splat(pl.w.dx), col: [zero; 4], dcol: [zero; 4], smooth: tri.smooth, persp: !tri.affine, vplanes, fx0, fy, back: tri.back, grad_from, x0: lo as i32, y: py as i32 };
        for (c, p) in pl.color.iter().enumerate() {
            sh.col[c] = s.splat(if tri.smooth { p.at(fx0, fy) } else { p.a0 } * 255.0);
            sh.dcol[c] = s.splat(if tri.smooth { p.dx * 255.0 } else { 0.0 });
        }
        let n = (hi - lo) as usize;
        let mut k = 0;
        while k < n {
            let cnt = (n - k).min(8);
            let mut cov = [0.0f32; 8];
            let mut any = false;
            for (j, c) in cov.iter_mut().enumerate().take(cnt) {
                let px = lo + (k + j) as i64;
                let cx = px * ONE + HALF;
                let inside = tri.edges.iter().zip(reach).all(|(e, r)| e.eval(cx, cy) - r >= 0);
                *c = if inside { 1.0 } else { square_coverage(&fe, px as f64, py as f64) };
                any |= *c > 0.0;
            }
            let mut mask = s.first(cnt) & s.set_i(cov.map(|c| if c > 0.0 { u32::MAX } else { 0 }));
            if let Some(p) = &tri.stipple {
                let x = lo as usize + k;
                let bits = p[py as usize & 31].rotate_right((x & 31) as u32);
                mask = mask & s.set_i(std::array::from_fn(|j| if bits >> j & 1 != 0 { u32::MAX } else { 0 }));
            }
            if any {
                let mut zl = if depth { s.depth_ramp(z, dz, k as i32, zmax) } else { s.splat_i(0) };
                if let (Some((lo, hi)), true) = (zclamp, depth) {
                    zl = s.select(s.lt_u(zl, lo), lo, zl);
                    zl = s.select(s.lt_u(hi, zl), hi, zl);
                }
                g.mask = mask;
                g.z = zl;
                g.cov = s.set_f(cov);
                let at = Addr::Span { base: row + lo as usize + k, n: cnt };
                sh.k = k as i32;
                st.run(s, t, &at, g, &sh);
            }
            k += 8;
        }
    }
}

/// The area of pixel square (x, y) inside the three half-planes
/// A y + B x + C >= 0 of `edges` (window coordinates in pixels): the
/// square clipped by each in turn, its area by the shoelace formula.
#[inline(never)]
fn square_coverage(edges: &[(f64, f64, f64); 3], x: f64, y: f64) -> f32 {
    // Square corners relative to (x, y), counter-clockwise.
    let mut poly = [(0.0f64, 0.0f64); 8];
    poly[..4].copy_from_slice(&[(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]);
    let mut n = 4;
    for &(a, b, c) in edges {
        let f0 = a * y + b * x + c;
        let f = |p: (f64, f64)| f0 + b * p.0 + a * p.1;
        let mut out = [(0.0f64, 0.0f64); 8];
        let mut m = 0;
        for i in 0..n {
            let (p, q) = (poly[i], poly[(i + 1) % n]);
            let (fp, fq) = (f(p), f(q));
            if fp >= 0.0 && m < 8 {
                out[m] = p;
                m += 1;
            }
            if (fp >= 0.0) != (fq >= 0.0) && m < 8 {
                let t = fp / (fp - fq);
                out[m] = (p.0 + (q.0 - p.0) * t, p.1 + (q.1 - p.1) * t);
                m += 1;
            }
        }
        poly = out;
        n = m;
        if n < 3 {
            return 0.0;
        }
    }
    let mut area = 0.0;
    for i in 0..n {
        let (p, q) = (poly[i], poly[(i + 1) % n]);
        area += p.0 * q.1 - q.0 * p.1;
    }
    (area * 0.5).clamp(0.0, 1.0) as f32
}

#[cfg(test)]
mod tests {
    use super::{div_ceil_pos, div_floor_pos};

    /// The reciprocal divisions equal the integer ones, at small values,
    /// near multiples and at the edge functions' largest magnitudes.
    #[test]
    fn reciprocal_division_is_exact() {
        let mut x: u64 = 0x9e37_79b9_7f4a_7c15;
        let mut next = || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            x
        };
        for i in 0..200_000u64 {
            let d = (next() % (1 << (1 + i % 40))) as i64 + 1;
            let n = match i % 3 {
                0 => (next() % (1 << 53)) as i64 + 1,
                1 => d * (next() % 1000) as i64 + (next() % 3) as i64 - 1,
                _ => (next() % 4096) as i64 + 1,
            }
            .max(1);
            let inv = 1.0 / d as f64;
            assert_eq!(div_ceil_pos(n, d, inv), (n + d - 1) / d, "ceil {n} / {d}");
            assert_eq!(div_floor_pos(n, d, inv), n / d, "floor {n} / {d}");
        }
        assert_eq!(div_floor_pos(0, 7, 1.0 / 7.0), 0);
    }
}
