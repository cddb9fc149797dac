//! Rasterization (OpenGL 1.5 §3) and the per-fragment operations (§4.1).
//!
//! Primitives arrive in window coordinates as [`WinVertex`]; [`triangle`],
//! [`line`] and [`point`] turn them into fragments that go through the
//! fragment operations prepared in a [`FragmentOps`] (scissor, depth test,
//! masks) and land in the [`Framebuffer`].

pub mod line;
pub mod point;
pub mod triangle;

use crate::framebuffer::{pack_rgba, unorm8, Framebuffer};
use crate::types::CompareFunc;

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

/// The fragment operations for one draw, derived from state once per primitive batch.
#[derive(Clone, Copy, Debug)]
pub struct FragmentOps {
    /// Depth comparison, `None` when no test runs (disabled, or no depth buffer).
    pub depth_func: Option<CompareFunc>,
    /// Whether passing fragments write the depth buffer.
    pub depth_write: bool,
    /// Bytes of the colour pixel that are written (glColorMask).
    pub color_mask: u32,
    /// Half-open window rectangle `[x0, y0, x1, y1)`: window ∩ scissor.
    pub bounds: [i32; 4],
}

impl FragmentOps {
    /// Whether no fragment can change the framebuffer (empty bounds).
    pub fn is_empty(&self) -> bool {
        self.bounds[0] >= self.bounds[2] || self.bounds[1] >= self.bounds[3]
    }

    /// Whether fragments change nothing at all (colour fully masked, no depth write).
    pub fn writes_nothing(&self) -> bool {
        self.color_mask == 0 && !self.depth_write
    }

    /// Processes one fragment at window pixel (x, y), which must lie inside `bounds`.
    #[inline(always)]
    pub fn fragment(&self, fb: &mut Framebuffer, x: i32, y: i32, z: f64, color: &[f32; 4]) {
        let idx = y as usize * fb.width as usize + x as usize;
        if let Some(func) = self.depth_func {
            let zv = fb.depth_value(z);
            if !func.test(zv, fb.depth[idx]) {
                return;
            }
            if self.depth_write {
                fb.depth[idx] = zv;
            }
        }
        self.write_color(fb, idx, rgba8(color));
    }

    /// Writes a colour through the colour mask.
    #[inline(always)]
    pub fn write_color(&self, fb: &mut Framebuffer, idx: usize, c: u32) {
        let m = self.color_mask;
        let dst = &mut fb.color[idx];
        *dst = (*dst & !m) | (c & m);
    }
}

/// Converts a float colour to the packed 8-bit pixel.
#[inline(always)]
pub fn rgba8(c: &[f32; 4]) -> u32 {
    pack_rgba(unorm8(c[0]), unorm8(c[1]), unorm8(c[2]), unorm8(c[3]))
}
