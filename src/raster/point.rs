//! Point rasterization (OpenGL 1.5 §3.3, ARB_point_sprite): a
//! non-antialiased point of integer size `s` covers the `s` x `s` pixels
//! whose centres lie in the square of side `s` centred on the point (the
//! centre snapped as the spec describes). A point sprite is the square of
//! the unrounded size (as llvmpipe draws it; softpipe draws plain points
//! unrounded too, llvmpipe rounds them as the spec says), with the texture
//! coordinates of its GL_COORD_REPLACE units replaced by
//! s = 1/2 + (x + 1/2 - x_w) / size and t = 1/2 ∓ (y + 1/2 - y_w) / size
//! (minus for GL_UPPER_LEFT, the default: t = 0 at the top), r = 0, q = 1,
//! and their derivatives 1/size per pixel for the level of detail (what
//! Mesa's drivers give a mipmapped sprite texture, measured).
//!
//! Points are drawn as rows of span groups (8 consecutive pixels), not
//! gathered pixel by pixel: the attributes are constant but for the
//! sprite coordinates, which step along the row.

use super::fragment::{Addr, FragmentState, Group, Shade};
use super::simd::Simd;
use super::{iceil, ifloor, Target, WinVertex, MAX_VARYINGS};

/// How points are rasterized (the point state of a draw).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PointMode {
    /// GL_POINT_SPRITE: unrounded squares.
    pub sprite: bool,
    /// Units (bit u) whose coordinates the sprite replaces.
    pub replace: u8,
    /// GL_POINT_SPRITE_COORD_ORIGIN is GL_LOWER_LEFT.
    pub lower_left: bool,
    /// GL_POINT_SMOOTH (and no sprite): a disc, see [`disc_row`].
    pub smooth: bool,
}

/// The radius of an antialiased point of (clamped) size `size`.
///
/// Both Mesa drivers draw a GL_POINT_SMOOTH point as the pixels whose
/// centres lie strictly inside the circle of diameter max(size, 2) around
/// the point, each with the fragment's alpha (measured: no partial
/// coverage at the rim, and sizes below 2 give the size-2 disc). swgl
/// draws the same disc with coverage 1, a 0/1 approximation of the
/// spec's area coverage (§3.3.2). Mesa 22.3 also raises the alpha of the
/// disc's interior above the fragment's (by (r² − d²) / (2r − 1) where
/// that exceeds 1); a coverage above 1 is not the spec's, swgl leaves
/// alpha unchanged there.
#[inline(always)]
pub fn smooth_radius(size: f32) -> f32 {
    size.clamp(2.0, MAX_POINT_SIZE) * 0.5
}

/// The pixels `[lo, hi)` of the row whose centre is `dy` from the centre
/// of a disc of radius `r` around x = `cx`: centres strictly inside.
#[inline(always)]
pub fn disc_row(cx: f32, dy: f32, r: f32) -> (i64, i64) {
    let r2 = r * r - dy * dy;
    if r2 <= 0.0 {
        return (0, 0);
    }
    let inside = |x: i64| {
        let dx = x as f32 + 0.5 - cx;
        dx * dx < r2
    };
    let h = r2.sqrt();
    // The square root's rounding may put an end one pixel off: fix it by the exact test.
    let (mut lo, mut hi) = (iceil(cx - h - 0.5), ifloor(cx + h - 0.5) + 1);
    while lo < hi && !inside(lo) {
        lo += 1;
    }
    while inside(lo - 1) {
        lo -= 1;
    }
    while hi > lo && !inside(hi - 1) {
        hi -= 1;
    }
    while inside(hi) {
        hi += 1;
    }
    (lo, hi)
}

/// The first covered pixel index along one axis for a point at `c` of size `size`.
fn first_pixel(c: f32, size: i32) -> i64 {
    if size % 2 == 1 {
        ifloor(c) - (size as i64 - 1) / 2
    } else {
        ifloor(c + 0.5) - size as i64 / 2
    }
}

/// The pixel range `[lo, hi)` along one axis whose centres lie in the
/// half-open interval `[c - size/2, c + size/2)`, and the point's side.
#[inline(always)]
pub fn extent(c: f32, size: f32, sprite: bool) -> (i64, i64) {
    if sprite {
        let h = size.clamp(1.0, MAX_POINT_SIZE) * 0.5;
        (iceil(c - h - 0.5), iceil(c + h - 0.5))
    } else {
        // Nearest integer, n + 0.5 rounding down as both Mesa drivers do.
        let s = iceil(size.clamp(1.0, MAX_POINT_SIZE) - 0.5).max(1) as i32;
        let lo = first_pixel(c, s);
        (lo, lo + s as i64)
    }
}

/// Rasterizes one point of (unrounded) `size` with varyings `var`; `back`
/// says it is a vertex of a back-facing polygon. `g` is the band's span group.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub fn draw<S: Simd>(s: S, fb: &mut Target, st: &FragmentState, v: &WinVertex, size: f32, var: &[f32], back: bool, mode: PointMode, g: &mut Group<S>) {
    let b = st.band_bounds(fb);
    if b[0] >= b[2] || b[1] >= b[3] || !(v.x.is_finite() && v.y.is_finite()) {
        return;
    }
    // Window coordinates snapped to the 1/256 sub-pixel grid first, as Mesa does.
    let snap = |c: f32| (c.clamp(-1e7, 1e7) * 256.0).round() / 256.0;
    let (cx, cy) = (snap(v.x), snap(v.y));
    let disc = (mode.smooth && !mode.sprite).then(|| smooth_radius(size));
    let ((x0, x1), (y0, y1)) = match disc {
        Some(r) => ((iceil(cx - r - 0.5), ifloor(cx + r - 0.5) + 2), (iceil(cy - r - 0.5), ifloor(cy + r - 0.5) + 2)),
        None => (extent(cx, size, mode.sprite), extent(cy, size, mode.sprite)),
    };
    let xa = x0.max(b[0] as i64);
    let xb = x1.min(b[2] as i64);
    let ya = y0.max(b[1] as i64);
    let yb = y1.min(b[3] as i64);
    if xa >= xb || ya >= yb {
        return;
    }
    let z = if st.key.depth_func.is_some() { fb.depth_value(v.z as f64) } else { 0 };
    let nv = var.len().min(MAX_VARYINGS);
    let mut sh = PointShade { color: v.color.map(|c| c * 255.0), inv_w: v.inv_w, var: [0.0; MAX_VARYINGS], nv, sprite: [(0, 0); crate::texture::MAX_UNITS], n_sprite: 0, s0: 0.0, ds: 0.0, t: 0.0 };
    sh.var[..nv].copy_from_slice(&var[..nv]);
    g.back = back;
    g.persp = false;
    g.cov = s.splat(1.0);
    g.grad = [[0.0; 2]; MAX_VARYINGS];
    let layout = st.key.layout;
    let sz = size.clamp(1.0, MAX_POINT_SIZE);
    let inv = 1.0 / sz;
    if mode.sprite && mode.replace != 0 {
        for u in 0..crate::texture::MAX_UNITS {
            let n = layout.tex[u] as usize;
            if mode.replace & (1 << u) != 0 && n > 0 {
                let at = layout.tex_at(u);
                sh.sprite[sh.n_sprite] = (at, n);
                sh.n_sprite += 1;
                g.grad[at] = [inv, 0.0];
                if n >= 3 {
                    g.grad[at + 1] = [0.0, if mode.lower_left { inv } else { -inv }];
                }
                // r = 0, q = 1 where present.
                if n == 4 {
                    sh.var[at + 2] = 0.0;
                }
                sh.var[at + n - 1] = 1.0;
            }
        }
        sh.ds = inv;
    }
    g.z = s.splat_i(z);
    for y in ya..yb {
        if sh.n_sprite > 0 {
            let dy = (y as f32 + 0.5 - cy) * inv;
            sh.t = if mode.lower_left { 0.5 + dy } else { 0.5 - dy };
        }
        let row = fb.index(0, y as i32);
        g.py = y as i32;
        let (xa, xb) = match disc {
            Some(r) => {
                let (lo, hi) = disc_row(cx, y as f32 + 0.5 - cy, r);
                (lo.max(xa), hi.min(xb))
            }
            None => (xa, xb),
        };
        let mut x = xa;
        while x < xb {
            let cnt = ((xb - x) as usize).min(8);
            g.mask = s.first(cnt);
            g.px = x as i32;
            sh.s0 = 0.5 + (x as f32 + 0.5 - cx) * inv;
            let at = Addr::Span { base: row + x as usize, n: cnt };
            st.run(s, fb, &at, g, &sh);
            x += 8;
        }
    }
}

/// The attributes of a point's span group.
struct PointShade {
    /// Colour in [0, 255] scale.
    color: [f32; 4],
    inv_w: f32,
    var: [f32; MAX_VARYINGS],
    nv: usize,
    /// The replaced units' first coordinate and count.
    sprite: [(usize, usize); crate::texture::MAX_UNITS],
    n_sprite: usize,
    /// s at the group's first pixel and its step; t of the row.
    s0: f32,
    ds: f32,
    t: f32,
}

impl<S: Simd> Shade<S> for PointShade {
    #[inline(always)]
    fn shade(&self, s: S, g: &mut Group<S>) {
        let c = &self.color;
        g.color = [s.splat(c[0]), s.splat(c[1]), s.splat(c[2]), s.splat(c[3])];
        g.inv_w = s.splat(self.inv_w);
        for k in 0..self.nv {
            g.var[k] = s.splat(self.var[k]);
        }
        if self.n_sprite > 0 {
            let sv = s.splat(self.s0) + s.index(0) * s.splat(self.ds);
            for &(at, n) in &self.sprite[..self.n_sprite] {
                g.var[at] = sv;
                if n >= 3 {
                    g.var[at + 1] = s.splat(self.t);
                }
            }
        }
    }
}

/// The largest point size (GL_POINT_SIZE_RANGE's upper end).
pub const MAX_POINT_SIZE: f32 = 255.0;

#[cfg(test)]
mod tests {
    use super::extent;

    #[test]
    fn point_extents() {
        // Odd sizes centre on the pixel, even ones on the nearest corner.
        assert_eq!(extent(20.3, 3.0, false), (19, 22));
        assert_eq!(extent(20.3, 4.0, false), (18, 22));
        assert_eq!(extent(20.7, 4.0, false), (19, 23));
        // n + 0.5 rounds down; 3.6 rounds to 4.
        assert_eq!(extent(20.3, 3.5, false), (19, 22));
        assert_eq!(extent(20.3, 3.6, false), (18, 22));
        // Sprites are unrounded: centres in [18.5, 22.1) and [18.6, 22.2).
        assert_eq!(extent(20.3, 3.6, true), (18, 22));
        assert_eq!(extent(20.4, 3.6, true), (19, 22));
        assert_eq!(extent(20.3, 0.2, true), (20, 21));
    }
}
