//! Line rasterization (OpenGL 1.5 §3.4). A width-1 line produces, for an
//! x-major line, one fragment in each column whose centre the segment crosses,
//! half-open so the end point's pixel belongs to the next segment (the
//! diamond-exit rule); y-major lines likewise by rows. Wide lines repeat each
//! fragment across the minor axis. Attributes are interpolated
//! perspective-correctly.

use super::{FragmentOps, WinVertex};
use crate::framebuffer::Framebuffer;

/// The largest line width (GL_LINE_WIDTH_RANGE's upper end).
pub const MAX_LINE_WIDTH: f32 = 64.0;

/// Rasterizes a line from `a` to `b` of (unrounded) `width`; `flat` gives the colour of flat shading.
pub fn draw(fb: &mut Framebuffer, ops: &FragmentOps, a: &WinVertex, b: &WinVertex, width: f32, flat: Option<[f32; 4]>) {
    if ops.is_empty() {
        return;
    }
    let lim = 1.0e6f32;
    let (ax, ay, bx, by) = (a.x.clamp(-lim, lim), a.y.clamp(-lim, lim), b.x.clamp(-lim, lim), b.y.clamp(-lim, lim));
    if !(ax.is_finite() && ay.is_finite() && bx.is_finite() && by.is_finite()) {
        return;
    }
    let dx = bx - ax;
    let dy = by - ay;
    let x_major = dx.abs() >= dy.abs();
    // Major-axis coordinate m, minor-axis coordinate n.
    let (am, an, dm, dn) = if x_major { (ax, ay, dx, dy) } else { (ay, ax, dy, dx) };
    if dm == 0.0 {
        return;
    }
    // Columns i whose centre i + 0.5 lies in [am, bm) going forward or (bm, am] going backward.
    let bm = am + dm;
    let (first, last, step): (i64, i64, i64) = if dm > 0.0 {
        ((am - 0.5).ceil() as i64, (bm - 0.5).ceil() as i64 - 1, 1)
    } else {
        ((am - 0.5).floor() as i64, (bm - 0.5).floor() as i64 + 1, -1)
    };
    let b_ = ops.bounds;
    let (mlo, mhi, nlo, nhi) = if x_major { (b_[0], b_[2], b_[1], b_[3]) } else { (b_[1], b_[3], b_[0], b_[2]) };
    // Skip columns outside the bounds.
    let (first, last) = if step > 0 {
        (first.max(mlo as i64), last.min(mhi as i64 - 1))
    } else {
        (first.min(mhi as i64 - 1), last.max(mlo as i64))
    };
    if (last - first) * step < 0 {
        return;
    }
    let w = (width.round() as i64).clamp(1, MAX_LINE_WIDTH as i64);
    let slope = dn / dm;
    let mut i = first;
    loop {
        {
            let cm = i as f32 + 0.5;
            let t = (cm - am) / dm;
            let n = an + (cm - am) * slope;
            // The w fragments whose centres lie within w/2 of the line on the minor axis.
            let n0 = (n - w as f32 * 0.5 - 0.5).ceil() as i64;
            // Perspective-correct parameter for attributes.
            let iw = a.inv_w + (b.inv_w - a.inv_w) * t;
            let tp = if iw != 0.0 { t * b.inv_w / iw } else { t };
            let z = a.z as f64 + (b.z as f64 - a.z as f64) * t as f64;
            let color = match flat {
                Some(c) => c,
                None => std::array::from_fn(|c| a.color[c] + (b.color[c] - a.color[c]) * tp),
            };
            for k in n0.max(nlo as i64)..(n0 + w).min(nhi as i64) {
                let (x, y) = if x_major { (i, k) } else { (k, i) };
                ops.fragment(fb, x as i32, y as i32, z, &color);
            }
        }
        if i == last {
            break;
        }
        i += step;
    }
}
