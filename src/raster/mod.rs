//! Rasterization (OpenGL 1.5 §3) and the per-fragment operations (§4.1).
//!
//! Primitives arrive in window coordinates as [`WinVertex`] and are queued
//! ([`queue`]); [`triangle`], [`line`](mod@line) and [`point`] turn them into groups
//! of fragments that go through the one fragment pipeline
//! ([`fragment`], compiled per [`fragment::FragmentKey`], running on the
//! SIMD layer [`simd`]) and land in the [`Framebuffer`].

pub mod fragment;
pub mod line;
pub mod point;
mod pool;
pub mod queue;
pub mod rect;
pub mod simd;
pub mod triangle;

pub use fragment::{FragmentKey, FragmentState};

use crate::framebuffer::Framebuffer;

/// A band of framebuffer rows `[y0, y1)` that one rasterizer call may write:
/// the whole window, or one band of the binned renderer (see [`queue`]).
pub struct Target<'a> {
    /// Colour pixels of the band's rows.
    pub color: &'a mut [u32],
    /// Depth values of the band's rows (empty without a depth buffer).
    pub depth: &'a mut [u32],
    /// Stencil values of the band's rows (empty without a stencil buffer).
    pub stencil: &'a mut [u8],
    /// First window row of the band.
    pub y0: i32,
    /// One past the last window row.
    pub y1: i32,
    /// Window width in pixels.
    pub width: usize,
    /// Largest depth value.
    pub depth_max: u32,
}

impl<'a> Target<'a> {
    /// The whole framebuffer as one band.
    pub fn whole(fb: &'a mut Framebuffer) -> Target<'a> {
        Target {
            y0: 0,
            y1: fb.height,
            width: fb.width as usize,
            depth_max: fb.depth_max,
            color: &mut fb.color,
            depth: &mut fb.depth,
            stencil: &mut fb.stencil,
        }
    }

    /// Index of window pixel (x, y), which must lie in the band.
    #[inline(always)]
    pub fn index(&self, x: i32, y: i32) -> usize {
        (y - self.y0) as usize * self.width + x as usize
    }

    /// Converts a window depth in [0, 1] to a depth-buffer value.
    #[inline(always)]
    pub fn depth_value(&self, z: f64) -> u32 {
        crate::framebuffer::depth_value(z, self.depth_max)
    }
}

/// A vertex in window coordinates, ready for rasterization.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WinVertex {
    /// Window x.
    pub x: f32,
    /// Window y.
    pub y: f32,
    /// Window depth in [0, 1].
    pub z: f32,
    /// 1 / clip w, for perspective-correct interpolation.
    pub inv_w: f32,
    /// Primary colour, RGBA in [0, 1].
    pub color: [f32; 4],
}

/// Most attribute values besides the primary colour that a vertex carries
/// to the fragments (see [`Layout`]).
pub const MAX_VARYINGS: usize = 10 + 4 * crate::texture::MAX_UNITS;

/// The values of a vertex's varyings, in the order of a [`Layout`].
pub type Vary = [f32; MAX_VARYINGS];

/// Which attributes besides position, 1/w and the primary colour are
/// interpolated over primitives, and where each sits in a [`Vary`]: the
/// secondary colour RGB (colour sum), the fog coordinate (fog), and the
/// eye-space normal and position (per-fragment lighting) and the texture
/// coordinates of each texturing unit, in that order, each present only
/// when a fragment stage reads it. Part of the
/// [`FragmentKey`]; the vertex stages fill exactly these.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Layout {
    /// Secondary colour RGB.
    pub secondary: bool,
    /// Fog coordinate (the distance fog is computed from).
    pub fog: bool,
    /// Eye-space normal (3) and position (3), for GL_PHONG_WIN.
    pub phong: bool,
    /// Texture coordinates of each unit: 0 (the unit does not texture), 2
    /// (s, q), 3 (s, t, q) or 4 (s, t, r, q).
    pub tex: [u8; crate::texture::MAX_UNITS],
}

impl Layout {
    /// Number of values.
    #[inline(always)]
    pub fn count(self) -> usize {
        self.tex_start() + self.tex.iter().map(|&n| n as usize).sum::<usize>()
    }
    /// Index of the first texture coordinate.
    #[inline(always)]
    fn tex_start(self) -> usize {
        3 * self.secondary as usize + self.fog as usize + 6 * self.phong as usize
    }
    /// Index of unit `u`'s first texture coordinate.
    #[inline(always)]
    pub fn tex_at(self, u: usize) -> usize {
        self.tex_start() + self.tex[..u].iter().map(|&n| n as usize).sum::<usize>()
    }
    /// Index of the secondary colour's red.
    #[inline(always)]
    pub fn secondary_at(self) -> usize {
        0
    }
    /// Index of the fog coordinate.
    #[inline(always)]
    pub fn fog_at(self) -> usize {
        3 * self.secondary as usize
    }
    /// Index of the normal's x (the eye position follows it).
    #[inline(always)]
    pub fn phong_at(self) -> usize {
        3 * self.secondary as usize + self.fog as usize
    }
}

/// `floor` as an integer without a libm call (x86_64's baseline has no
/// rounding instruction). Values beyond ±2^62 saturate; NaN gives 0.
#[inline(always)]
pub fn ifloor(v: f32) -> i64 {
    let i = v.clamp(-4.0e18, 4.0e18) as i64;
    i - ((i as f32) > v) as i64
}

/// `ceil` as an integer without a libm call; see [`ifloor`].
#[inline(always)]
pub fn iceil(v: f32) -> i64 {
    let i = v.clamp(-4.0e18, 4.0e18) as i64;
    i + ((i as f32) < v) as i64
}

/// Converts a float colour in [0, 1] to the packed 8-bit pixel: clamped,
/// rounded to nearest with ties to even (as Mesa's drivers convert, and as
/// the fragment pipeline's store stage does).
#[inline(always)]
pub fn rgba8(c: &[f32; 4]) -> u32 {
    use crate::framebuffer::round255;
    u32::from_le_bytes([round255(c[0] * 255.0), round255(c[1] * 255.0), round255(c[2] * 255.0), round255(c[3] * 255.0)])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rgba8_clamps_and_rounds_ties_to_even() {
        assert_eq!(rgba8(&[0.0, 1.0, 2.0, -1.0]), 0x00ff_ff00);
        assert_eq!(rgba8(&[f32::NAN, 0.0, 0.0, 0.0]), 0);
        assert_eq!(crate::framebuffer::round255(126.5), 126);
        assert_eq!(crate::framebuffer::round255(127.5), 128);
        assert_eq!(rgba8(&[0.5, 0.25, 0.75, 1.0]), u32::from_le_bytes([128, 64, 191, 255]));
    }

    #[test]
    fn integer_floor_and_ceil_match_std() {
        for v in [-2.5f32, -2.0, -1.5, -0.5, -0.0, 0.0, 0.25, 0.5, 1.0, 1.5, 3.999, 1e7 + 0.5, -1e7 - 0.5, 3e9, -3e9] {
            assert_eq!(ifloor(v), v.floor() as i64, "floor {v}");
            assert_eq!(iceil(v), v.ceil() as i64, "ceil {v}");
        }
        assert_eq!(ifloor(f32::NAN), 0);
    }
}
