//! Line rasterization (OpenGL 1.5 §3.4). A width-1 line produces, for an
//! x-major line, one fragment in each column whose centre the segment crosses,
//! half-open so the end point's pixel belongs to the next segment (the
//! diamond-exit rule); y-major lines likewise by rows. Wide lines repeat each
//! fragment across the minor axis. Attributes are interpolated
//! perspective-correctly.

use super::fragment::{FragmentState, Gatherer};
use super::simd::{prefetch, Isolated, Simd};
use super::{iceil, ifloor, Target, WinVertex, MAX_VARYINGS};

/// The largest line width (GL_LINE_WIDTH_RANGE's upper end).
pub const MAX_LINE_WIDTH: f32 = 255.0;

/// GL_LINE_STIPPLE of one queued segment (§3.4.2): the pattern, the repeat
/// factor and the stipple counter s at the segment's first fragment. The
/// counter is reset at glBegin and before each segment of GL_LINES and runs
/// on along strips and loops: the caller adds each segment's
/// [`fragment_count`] to it, so that a segment rasterized later, in any band,
/// knows where its pattern starts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Stipple {
    /// The 16-bit pattern; bit b = floor(s / factor) mod 16 decides fragment s.
    pub pattern: u16,
    /// The repeat count, in [1, 256].
    pub factor: u16,
    /// The counter at the segment's first fragment.
    pub start: u32,
}

impl Stipple {
    /// Whether the fragments of the segment's `k`-th column (row for y-major) are produced.
    #[inline(always)]
    pub fn keeps(&self, k: u32) -> bool {
        let s = self.start.wrapping_add(k);
        (self.pattern >> ((s / self.factor.max(1) as u32) % 16)) & 1 != 0
    }
}

/// The columns (rows for a y-major line) of fragments `draw` produces for
/// the segment from `a` to `b`, in the whole window: what the stipple
/// counter advances by (once per column, whatever the width).
pub fn fragment_count(a: &WinVertex, b: &WinVertex) -> u32 {
    match span(a, b) {
        Some(sp) => ((sp.last - sp.first) * sp.step + 1).max(0) as u32 + sp.start_pixel.is_some() as u32,
        None => 0,
    }
}

/// The major-axis columns of a segment by the diamond-exit rule.
struct Span {
    x_major: bool,
    am: f32,
    an: f32,
    dm: f32,
    dn: f32,
    first: i64,
    last: i64,
    step: i64,
    /// The pixel (major, minor) produced before `first` when the segment starts inside its diamond.
    start_pixel: Option<(i64, i64)>,
}

/// The columns of the segment from `a` to `b` (clamped coordinates); `None` when it produces nothing.
fn span(a: &WinVertex, b: &WinVertex) -> Option<Span> {
    let lim = 1.0e6f32;
    let (ax, ay, bx, by) = (a.x.clamp(-lim, lim), a.y.clamp(-lim, lim), b.x.clamp(-lim, lim), b.y.clamp(-lim, lim));
    if !(ax.is_finite() && ay.is_finite() && bx.is_finite() && by.is_finite()) {
        return None;
    }
    let dx = bx - ax;
    let dy = by - ay;
    let x_major = dx.abs() >= dy.abs();
    // Major-axis coordinate m, minor-axis coordinate n.
    let (am, an, dm, dn) = if x_major { (ax, ay, dx, dy) } else { (ay, ax, dy, dx) };
    if dm == 0.0 {
        return None;
    }
    // Columns i whose centre i + 0.5 lies in [am, bm) going forward or (bm, am] going backward.
    let bm = am + dm;
    let bn = an + dn;
    let (first, mut last, step): (i64, i64, i64) = if dm > 0.0 {
        (iceil(am - 0.5), iceil(bm - 0.5) - 1, 1)
    } else {
        (ifloor(am - 0.5), ifloor(bm - 0.5) + 1, -1)
    };
    // The diamond-exit rule at the end points: a segment starting inside a
    // pixel's diamond produces that pixel even when the pixel's centre lies
    // behind the start; one ending inside a diamond does not produce that pixel.
    let in_diamond = |m: f32, n: f32| (m - ifloor(m) as f32 - 0.5).abs() + (n - ifloor(n) as f32 - 0.5).abs() < 0.5;
    let behind = |c: f32, p: f32| if step > 0 { c < p } else { c > p };
    let start_pixel = (in_diamond(am, an) && behind(ifloor(am) as f32 + 0.5, am)).then(|| (ifloor(am), ifloor(an)));
    if in_diamond(bm, bn) && behind(ifloor(bm) as f32 + 0.5, bm) && ifloor(bm) == last {
        last -= step;
    }
    Some(Span { x_major, am, an, dm, dn, first, last, step, start_pixel })
}

/// Rasterizes a line from `a` to `b` of (unrounded) `width`; `var` holds
/// the varyings of `a` then those of `b` (the layout count each); `back`
/// says it is the edge of a back-facing polygon; `zclamp` is GL_DEPTH_CLAMP's
/// depth range; `stipple` masks whole columns by GL_LINE_STIPPLE.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub fn draw<S: Simd>(fb: &mut Target, st: &FragmentState, a: &WinVertex, b: &WinVertex, width: f32, var: &[f32], back: bool, zclamp: Option<[f32; 2]>, stipple: Option<Stipple>, out: &mut Gatherer<S>) {
    let Some((b_, nv, va, vb)) = begin(fb, st, var, back, out) else {
        return;
    };
    let Some(Span { x_major, am, an, dm, dn, first, last, step, start_pixel }) = span(a, b) else {
        return;
    };
    // The stipple counter's offset of column i: the start pixel comes first.
    let first_k = start_pixel.is_some() as i64;
    let first0 = first;
    let w = (width.clamp(1.0, MAX_LINE_WIDTH).round() as i64).max(1);
    let (mlo, mhi, nlo, nhi) = if x_major { (b_[0], b_[2], b_[1], b_[3]) } else { (b_[1], b_[3], b_[0], b_[2]) };
    let slope = dn / dm;
    // The fragments of major-axis column `i`, centred on minor coordinate
    // `n`: minor range, depth value, colour and 1/w. (Scalar code: the
    // fragments are pushed into the pipeline by the caller, see `emit`.)
    let depth = st.key.depth_func.is_some();
    let depth_max = fb.depth_max;
    let column = |i: i64, n: f32| -> Option<(i64, i64, u32, [f32; 4], f32, [f32; MAX_VARYINGS])> {
        if i < mlo as i64 || i >= mhi as i64 {
            return None;
        }
        // The w fragments whose centres lie within w/2 of the line on the minor axis.
        let n0 = iceil(n - w as f32 * 0.5 - 0.5);
        let (k0, k1) = (n0.max(nlo as i64), (n0 + w).min(nhi as i64));
        if k0 >= k1 {
            return None;
        }
        let t = ((i as f32 + 0.5 - am) / dm).clamp(0.0, 1.0);
        // Perspective-correct parameter for attributes.
        let iw = a.inv_w + (b.inv_w - a.inv_w) * t;
        let tp = if iw != 0.0 { t * b.inv_w / iw } else { t };
        let mut z = a.z as f64 + (b.z as f64 - a.z as f64) * t as f64;
        if let Some([lo, hi]) = zclamp {
            z = z.max(lo as f64).min(hi as f64);
        }
        let color: [f32; 4] = std::array::from_fn(|c| a.color[c] + (b.color[c] - a.color[c]) * tp);
        let zv = if depth { crate::framebuffer::depth_value(z, depth_max) } else { 0 };
        let color = [color[0] * 255.0, color[1] * 255.0, color[2] * 255.0, color[3] * 255.0];
        let mut v = [0.0; MAX_VARYINGS];
        for k in 0..nv {
            v[k] = va[k] + (vb[k] - va[k]) * tp;
        }
        Some((k0, k1, zv, color, iw, v))
    };
    macro_rules! emit {
        ($i:expr, $c:expr) => {
            if let Some((k0, k1, zv, color, iw, v)) = $c {
                // Ask for the pixels two columns ahead (a row apart each for y-major lines).
                let (x, y) = if x_major { ($i + 2 * step, k0) } else { (k0, $i + 2 * step) };
                if x >= 0 && y >= fb.y0 as i64 && (x as usize) < fb.width {
                    let ahead = fb.index(x as i32, y as i32);
                    if let (Some(d), Some(c)) = (fb.depth.get(ahead), fb.color.get(ahead)) {
                        prefetch(d);
                        prefetch(c);
                    }
                }
                for k in k0..k1 {
                    let (x, y) = if x_major { ($i, k) } else { (k, $i) };
                    out.push(st, fb, fb.index(x as i32, y as i32), zv, color, iw, &v[..nv]);
                }
            }
        };
    }
    let kept = |k: i64| stipple.is_none_or(|st| st.keeps(k as u32));
    if let Some((pm, pn)) = start_pixel {
        if kept(0) {
            emit!(pm, column(pm, pn as f32 + 0.5));
        }
    }
    // Skip columns outside the bounds.
    let (first, last) = if step > 0 {
        (first.max(mlo as i64), last.min(mhi as i64 - 1))
    } else {
        (first.min(mhi as i64 - 1), last.max(mlo as i64))
    };
    if (last - first) * step >= 0 {
        let mut i = first;
        loop {
            let cm = i as f32 + 0.5;
            if kept(first_k + (i - first0) * step) {
                emit!(i, column(i, an + (cm - am) * slope));
            }
            if i == last {
                break;
            }
            i += step;
        }
    }
    out.flush(st, fb);
}

/// Rasterizes an antialiased line (GL_LINE_SMOOTH, §3.4.4) from `a` to `b`
/// of `width` (unrounded, at least 1); the arguments are those of [`draw`].
///
/// The fragments are the pixels whose centres lie strictly inside the
/// line's rectangle (length |b − a|, the width across) widened by half a
/// pixel on every side; a fragment's coverage is the product of three
/// ramps one pixel wide: across the line, clamp(w/2 + 1/2 − |v|), and at
/// each end, clamp(1/2 + u) and clamp(1/2 + L − u), where u and v are the
/// pixel centre's distances along and across the segment. This is the
/// coverage both Mesa drivers give (measured to within one level of 255 on
/// horizontal, diagonal and wide lines); the attributes are interpolated
/// with the parameter (u + 1/2) / (L + 1), over the widened rectangle, as
/// Mesa does. With GL_LINE_STIPPLE each dash is such a segment: see
/// [`stippled_coverage`].
///
/// A rare path kept out of the hot rasterizer loops: a function of its own
/// ([`Simd::isolate`]), compiled for the SIMD level all the same.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub fn draw_smooth<S: Simd>(s: S, fb: &mut Target, st: &FragmentState, a: &WinVertex, b: &WinVertex, width: f32, var: &[f32], back: bool, zclamp: Option<[f32; 2]>, stipple: Option<Stipple>, out: &mut Gatherer<S>) {
    s.isolate(SmoothLine { fb, st, a, b, width, var, back, zclamp, stipple, out });
}

/// The arguments of [`draw_smooth`].
struct SmoothLine<'a, 't, S: Simd> {
    fb: &'a mut Target<'t>,
    st: &'a FragmentState,
    a: &'a WinVertex,
    b: &'a WinVertex,
    width: f32,
    var: &'a [f32],
    back: bool,
    zclamp: Option<[f32; 2]>,
    stipple: Option<Stipple>,
    out: &'a mut Gatherer<S>,
}

impl<S: Simd> Isolated<S> for SmoothLine<'_, '_, S> {
    type Out = ();
    #[inline(always)]
    fn run(self, _: S) {
        let SmoothLine { fb, st, a, b, width, var, back, zclamp, stipple, out } = self;
        smooth(fb, st, a, b, width, var, back, zclamp, stipple, out);
    }
}

/// The body of [`draw_smooth`].
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn smooth<S: Simd>(fb: &mut Target, st: &FragmentState, a: &WinVertex, b: &WinVertex, width: f32, var: &[f32], back: bool, zclamp: Option<[f32; 2]>, stipple: Option<Stipple>, out: &mut Gatherer<S>) {
    let lim = 1.0e6f32;
    let (ax, ay, bx, by) = (a.x.clamp(-lim, lim), a.y.clamp(-lim, lim), b.x.clamp(-lim, lim), b.y.clamp(-lim, lim));
    if !(ax.is_finite() && ay.is_finite() && bx.is_finite() && by.is_finite()) {
        return;
    }
    let (dx, dy) = ((bx - ax) as f64, (by - ay) as f64);
    let len = (dx * dx + dy * dy).sqrt();
    if len == 0.0 {
        return;
    }
    let Some((bb, nv, va, vb)) = begin(fb, st, var, back, out) else {
        return;
    };
    let (ux, uy) = (dx / len, dy / len);
    let rad = width.clamp(1.0, MAX_LINE_WIDTH) as f64 * 0.5 + 0.5;
    // The widened rectangle's corners bound the rows.
    let (ex, ey) = (ux * 0.5, uy * 0.5);
    let (nx, ny) = (-uy * rad, ux * rad);
    let (ax, ay, bx, by) = (ax as f64, ay as f64, bx as f64, by as f64);
    let xs = [ax - ex + nx, ax - ex - nx, bx + ex + nx, bx + ex - nx];
    let ys = [ay - ey + ny, ay - ey - ny, by + ey + ny, by + ey - ny];
    let (ylo, yhi) = (ys.iter().copied().fold(f64::MAX, f64::min), ys.iter().copied().fold(f64::MIN, f64::max));
    let (xlo, xhi) = (xs.iter().copied().fold(f64::MAX, f64::min), xs.iter().copied().fold(f64::MIN, f64::max));
    let row0 = ((ylo - 0.5).floor() as i64).max(bb[1] as i64);
    let row1 = ((yhi - 0.5).ceil() as i64 + 1).min(bb[3] as i64);
    let col0 = ((xlo - 0.5).floor() as i64).max(bb[0] as i64);
    let col1 = ((xhi - 0.5).ceil() as i64 + 1).min(bb[2] as i64);
    let depth = st.key.depth_func.is_some();
    let depth_max = fb.depth_max;
    for y in row0..row1 {
        let py = y as f64 + 0.5 - ay;
        // u(x) = u0 + x ux and v(x) = v0 − x uy at this row (x the pixel centre).
        let u0 = -ax * ux + py * uy;
        let v0 = ax * uy + py * ux;
        let (mut lo, mut hi) = (col0 as f64 + 0.5, col1 as f64 - 0.5);
        // The open interval of centres where lo_b < f0 + x k < hi_b.
        let mut clip = |f0: f64, k: f64, lo_b: f64, hi_b: f64| {
            if k.abs() < 1e-12 {
                if !(f0 > lo_b && f0 < hi_b) {
                    hi = f64::MIN;
                }
            } else {
                let (p, q) = ((lo_b - f0) / k, (hi_b - f0) / k);
                lo = lo.max(p.min(q) - 1e-9);
                hi = hi.min(p.max(q) + 1e-9);
            }
        };
        clip(u0, ux, -0.5, len + 0.5);
        clip(v0, -uy, -rad, rad);
        if lo > hi {
            continue;
        }
        let (c0, c1) = (((lo - 0.5).ceil() as i64).max(col0), ((hi - 0.5).floor() as i64 + 1).min(col1));
        for x in c0..c1 {
            let cx = x as f64 + 0.5;
            let u = u0 + cx * ux;
            let v = v0 - cx * uy;
            let along = match stipple {
                None => (0.5 + u).clamp(0.0, 1.0) * (len + 0.5 - u).clamp(0.0, 1.0),
                Some(sp) => stippled_coverage(sp, u, len),
            };
            let cov = (rad - v.abs()).clamp(0.0, 1.0) * along;
            if cov <= 0.0 {
                continue;
            }
            let t = (((u + 0.5) / (len + 1.0)) as f32).clamp(0.0, 1.0);
            let iw = a.inv_w + (b.inv_w - a.inv_w) * t;
            let tp = if iw != 0.0 { t * b.inv_w / iw } else { t };
            let mut z = a.z as f64 + (b.z as f64 - a.z as f64) * t as f64;
            if let Some([lo, hi]) = zclamp {
                z = z.max(lo as f64).min(hi as f64);
            }
            let zv = if depth { crate::framebuffer::depth_value(z, depth_max) } else { 0 };
            let color: [f32; 4] = std::array::from_fn(|c| (a.color[c] + (b.color[c] - a.color[c]) * tp) * 255.0);
            let mut vv = [0.0; MAX_VARYINGS];
            for k in 0..nv {
                vv[k] = va[k] + (vb[k] - va[k]) * tp;
            }
            out.push_covered(st, fb, fb.index(x as i32, y as i32), zv, color, iw, &vv[..nv], cov as f32);
        }
    }
    out.flush(st, fb);
}

/// The start of both line rasterizers: the band's bounds (None if the
/// band is outside them), the varying count and the varyings of the two
/// ends; starts `out` on the line.
#[inline(always)]
#[allow(clippy::type_complexity)]
fn begin<'v, S: Simd>(fb: &Target, st: &FragmentState, var: &'v [f32], back: bool, out: &mut Gatherer<S>) -> Option<([i32; 4], usize, &'v [f32], &'v [f32])> {
    let b = st.band_bounds(fb);
    if b[0] >= b[2] || b[1] >= b[3] {
        return None;
    }
    let nv = (var.len() / 2).min(MAX_VARYINGS);
    out.start(nv, back);
    Some((b, nv, &var[..nv], &var[nv..2 * nv]))
}

/// The coverage along a stippled antialiased segment of length `len` at
/// distance `u` along it: the length of [u − 1/2, u + 1/2] inside the
/// segment's unit lengths whose stipple bit is set (unit k covers
/// [k, k + 1) and takes bit k counted from the segment's counter, the spec's
/// division of an antialiased line into unit pieces). A dash then gets
/// the end ramps of a segment, as Mesa's drivers draw stippled smooth lines
/// (each dash cut out as its own segment, measured), and a run of set
/// bits is one dash.
#[inline]
fn stippled_coverage(sp: Stipple, u: f64, len: f64) -> f64 {
    let (lo, hi) = ((u - 0.5).max(0.0), (u + 0.5).min(len));
    if lo >= hi {
        return 0.0;
    }
    let k0 = lo.floor();
    let mut sum = 0.0;
    let mut k = k0;
    while k < hi {
        if sp.keeps(k as u32) {
            sum += (k + 1.0).min(hi) - k.max(lo);
        }
        k += 1.0;
    }
    sum
}
