//! Polygon offset (OpenGL 1.5 §3.5.5, GL_EXT_polygon_offset): a polygon's
//! window depths move by `o = m * factor + r * units`, where `m` is the
//! largest depth slope of the polygon's plane (max(|dz/dx|, |dz/dy|), taken
//! before polygon mode turns it into lines or points) and `r` the minimum
//! resolvable difference of the depth buffer. Offset depths are clamped to
//! [0, 1] per fragment by the rasterizers (as every depth is).
//!
//! Measured in Mesa 22.3 (softpipe and llvmpipe, reading depth back with
//! glReadPixels(GL_DEPTH_COMPONENT, GL_UNSIGNED_INT)): one unit moves a
//! 16-bit and a 24-bit depth by 2 steps, so `r = 2 / (2^bits - 1)`; `m` is
//! the maximum of the two slopes (not their sum or length); GL_LINES and
//! GL_POINTS are never offset; GL_POLYGON_OFFSET_LINE / _POINT offset the
//! polygon-mode outlines and vertices, GL_POLYGON_OFFSET_FILL only filled
//! polygons. Mesa 22.3 no longer offers GL_EXT_polygon_offset
//! (glPolygonOffsetEXT records GL_INVALID_OPERATION there); swgl follows the
//! extension's specification: `bias` is in window depth units, the offset
//! is `factor * m + bias`.

use crate::context::Context;
use crate::dlist::Cmd;
use crate::raster::WinVertex;
use crate::state::Dirty;

/// The minimum resolvable difference `r` of a depth buffer whose largest
/// value is `depth_max` (Mesa's: two steps); a context without a depth
/// buffer uses the 24-bit one (the offset then changes nothing visible).
pub fn resolvable(depth_max: u32) -> f64 {
    let m = if depth_max == 0 { (1u32 << 24) - 1 } else { depth_max };
    2.0 / m as f64
}

/// The largest depth slope `max(|dz/dx|, |dz/dy|)` of the plane through the
/// window vertices `w` (a convex polygon), from Newell's normal; 0 for a
/// polygon seen edge-on.
pub fn max_slope(w: &[WinVertex]) -> f64 {
    let (mut nx, mut ny, mut nz) = (0.0f64, 0.0f64, 0.0f64);
    for i in 0..w.len() {
        let (p, q) = (&w[i], &w[(i + 1) % w.len()]);
        let (px, py, pz, qx, qy, qz) = (p.x as f64, p.y as f64, p.z as f64, q.x as f64, q.y as f64, q.z as f64);
        nx += (py - qy) * (pz + qz);
        ny += (pz - qz) * (px + qx);
        nz += (px - qx) * (py + qy);
    }
    if nz == 0.0 || !nz.is_finite() {
        return 0.0;
    }
    let m = (nx / nz).abs().max((ny / nz).abs());
    if m.is_finite() {
        m
    } else {
        0.0
    }
}

/// The offset `m * factor + r * units`.
pub fn offset(w: &[WinVertex], factor: f32, units: f32, depth_max: u32) -> f64 {
    let slope = if factor != 0.0 { max_slope(w) * factor as f64 } else { 0.0 };
    slope + resolvable(depth_max) * units as f64
}

impl Context {
    /// glPolygonOffset: `factor` scales the polygon's depth slope, `units`
    /// the depth buffer's minimum resolvable difference.
    pub fn polygon_offset(&mut self, factor: f32, units: f32) {
        if self.save(|| Cmd::PolygonOffset(factor, units)) {
            return;
        }
        if self.outside() {
            self.set(Dirty::POLYGON, |g| &mut g.polygon.offset_factor, factor);
            self.set(Dirty::POLYGON, |g| &mut g.polygon.offset_units, units);
        }
    }

    /// glPolygonOffsetEXT: as glPolygonOffset with `bias` in window depth
    /// units (GL_EXT_polygon_offset), kept as the equivalent `units`.
    pub fn polygon_offset_ext(&mut self, factor: f32, bias: f32) {
        let units = (bias as f64 / resolvable(self.fb.depth_max)) as f32;
        self.polygon_offset(factor, units);
    }

    /// GL_POLYGON_OFFSET_BIAS_EXT: the units in window depth units.
    pub(crate) fn polygon_offset_bias(&self) -> f32 {
        (self.st.polygon.offset_units as f64 * resolvable(self.fb.depth_max)) as f32
    }

    /// Moves the window depths of polygon `w` by its offset.
    pub(crate) fn offset_polygon(&self, w: &mut [WinVertex]) {
        let p = &self.st.polygon;
        let o = offset(w, p.offset_factor, p.offset_units, self.fb.depth_max) as f32;
        if o != 0.0 {
            w.iter_mut().for_each(|v| v.z += o);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: f32, y: f32, z: f32) -> WinVertex {
        WinVertex { x, y, z, inv_w: 1.0, color: [1.0; 4] }
    }

    #[test]
    fn units_are_two_steps_of_16_and_24_bit_buffers() {
        let flat = [v(0.0, 0.0, 0.3), v(10.0, 0.0, 0.3), v(0.0, 10.0, 0.3)];
        for bits in [16u32, 24] {
            let max = (1u32 << bits) - 1;
            let o = offset(&flat, 5.0, 1.0, max);
            assert!((o * max as f64 - 2.0).abs() < 1e-9, "{bits} bits: {o}");
            assert!((offset(&flat, 0.0, -100.0, max) * max as f64 + 200.0).abs() < 1e-6);
        }
        // 16 bits: one unit is 2 / 65535.
        assert!((resolvable(0xffff) - 2.0 / 65535.0).abs() < 1e-15);
        assert!((resolvable(0xff_ffff) - 2.0 / 16777215.0).abs() < 1e-18);
    }

    #[test]
    fn slope_is_the_larger_of_the_two() {
        // z = 0.2 + 0.001 x + 0.0005 y
        let z = |x: f32, y: f32| 0.2 + 0.001 * x + 0.0005 * y;
        let t = [v(1.0, 2.0, z(1.0, 2.0)), v(30.0, 5.0, z(30.0, 5.0)), v(7.0, 40.0, z(7.0, 40.0))];
        assert!((max_slope(&t) - 0.001).abs() < 1e-7);
        let rev = [t[0], t[2], t[1]];
        assert!((max_slope(&rev) - 0.001).abs() < 1e-7, "winding does not matter");
        // A clipped polygon (5 vertices of the same plane) gives the same slope.
        let p: Vec<WinVertex> = [(0.0, 0.0), (20.0, 0.0), (25.0, 10.0), (10.0, 20.0), (-3.0, 8.0)].iter().map(|&(x, y)| v(x, y, z(x, y))).collect();
        assert!((max_slope(&p) - 0.001).abs() < 1e-7);
        assert!((offset(&p, 2.0, 0.0, 0xffff) - 0.002).abs() < 1e-7);
        // Seen edge-on: no slope, no NaN.
        assert_eq!(max_slope(&[v(0.0, 0.0, 0.1), v(5.0, 5.0, 0.2), v(10.0, 10.0, 0.3)]), 0.0);
    }

    /// The extension's bias is in window depth units; the query answers it back.
    #[test]
    fn ext_bias_is_in_window_units() {
        for depth in [16u32, 24] {
            let mut ctx = Context::builder(4, 4).depth_bits(depth).build().expect("a valid configuration");
            ctx.polygon_offset_ext(1.5, 0.001);
            assert_eq!(ctx.st.polygon.offset_factor, 1.5);
            let r = resolvable(ctx.fb.depth_max);
            assert!((ctx.st.polygon.offset_units as f64 * r - 0.001).abs() < 1e-9);
            assert!((ctx.polygon_offset_bias() - 0.001).abs() < 1e-8);
        }
    }

    /// Offset depths land in the depth buffer 2 steps per unit, clamped to
    /// [0, 1]; GL_DEPTH_CLAMP clamps fragment depths to the depth range.
    #[test]
    fn offset_and_depth_clamp_in_the_depth_buffer() {
        use crate::{Capability, ClearMask, CompareFunc, PrimitiveMode};
        let mut ctx = Context::builder(8, 8).depth_bits(16).build().expect("a valid configuration");
        ctx.enable(Capability::DepthTest);
        ctx.depth_func(CompareFunc::Always);
        let draw = |ctx: &mut Context, z: f32| {
            ctx.clear(ClearMask::DEPTH);
            let mut p = ctx.begin(PrimitiveMode::Triangles);
            p.vertex3f(-3.0, -3.0, z).vertex3f(3.0, -3.0, z).vertex3f(0.0, 3.0, z);
            p.end();
            ctx.framebuffer().depth[4 * 8 + 4]
        };
        // NDC z 0.2 is window depth 0.6: 39321 (no tie).
        let base = draw(&mut ctx, 0.2);
        assert_eq!(base, 39321);
        ctx.enable(Capability::PolygonOffsetFill);
        ctx.polygon_offset(0.0, 10.0);
        assert_eq!(draw(&mut ctx, 0.2) - base, 20);
        ctx.polygon_offset(0.0, 1.0e6);
        assert_eq!(draw(&mut ctx, 0.0), 0xffff, "clamped to 1");
        ctx.polygon_offset(0.0, -1.0e6);
        assert_eq!(draw(&mut ctx, 0.0), 0, "clamped to 0");
        ctx.disable(Capability::PolygonOffsetFill);
        // Depth clamp: a triangle beyond the far plane (NDC z 1.5) is drawn at the far end of the range.
        ctx.depth_range(0.25, 0.75);
        assert_eq!(draw(&mut ctx, 1.5), 0xffff, "clipped away: the cleared depth");
        ctx.enable(Capability::DepthClamp);
        assert_eq!(draw(&mut ctx, 1.5), crate::framebuffer::depth_value(0.75, 0xffff));
        assert_eq!(draw(&mut ctx, -7.0), crate::framebuffer::depth_value(0.25, 0xffff));
        ctx.depth_range(0.75, 0.25);
        assert_eq!(draw(&mut ctx, 1.5), crate::framebuffer::depth_value(0.25, 0xffff), "reversed range: clamped to [min, max]");
    }
}
