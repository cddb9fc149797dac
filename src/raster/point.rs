//! Point rasterization (OpenGL 1.5 §3.3): a non-antialiased point of integer
//! size `s` covers the `s` x `s` pixels whose centres lie in the square of side
//! `s` centred on the point (the centre snapped as the spec describes).

use super::fragment::{FragmentState, Gatherer};
use super::simd::Simd;
use super::{iceil, ifloor, Target, WinVertex};

/// The first covered pixel index along one axis for a point at `c` of size `size`.
fn first_pixel(c: f32, size: i32) -> i64 {
    if size % 2 == 1 {
        ifloor(c) - (size as i64 - 1) / 2
    } else {
        ifloor(c + 0.5) - size as i64 / 2
    }
}

/// Rasterizes one point of (unrounded) `size` with varyings `var`; `back`
/// says it is a vertex of a back-facing polygon.
#[inline(always)]
pub fn draw<S: Simd>(fb: &mut Target, st: &FragmentState, v: &WinVertex, size: f32, var: &[f32], back: bool, out: &mut Gatherer<S>) {
    let b = st.band_bounds(fb);
    if b[0] >= b[2] || b[1] >= b[3] || !(v.x.is_finite() && v.y.is_finite()) {
        return;
    }
    // Nearest integer, n + 0.5 rounding down as both Mesa drivers do.
    let s = iceil(size.clamp(1.0, MAX_POINT_SIZE) - 0.5).max(1) as i32;
    // Window coordinates snapped to the 1/256 sub-pixel grid first, as Mesa does.
    let snap = |c: f32| (c.clamp(-1e7, 1e7) * 256.0).round() / 256.0;
    let x0 = first_pixel(snap(v.x), s);
    let y0 = first_pixel(snap(v.y), s);
    let xa = x0.max(b[0] as i64);
    let xb = (x0 + s as i64).min(b[2] as i64);
    let ya = y0.max(b[1] as i64);
    let yb = (y0 + s as i64).min(b[3] as i64);
    let z = if st.key.depth_func.is_some() { fb.depth_value(v.z as f64) } else { 0 };
    let color = v.color.map(|c| c * 255.0);
    out.start(var.len(), back);
    for y in ya..yb {
        for x in xa..xb {
            out.push(st, fb, fb.index(x as i32, y as i32), z, color, v.inv_w, var);
        }
    }
    out.flush(st, fb);
}

/// The largest point size (GL_POINT_SIZE_RANGE's upper end).
pub const MAX_POINT_SIZE: f32 = 255.0;
