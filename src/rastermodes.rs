//! The rasterization modes of points, lines and polygons beyond their size
//! and width (OpenGL 1.5 §3.3–§3.5): glPointParameter (with point sprites'
//! GL_POINT_SPRITE_COORD_ORIGIN), glLineStipple, glPolygonStipple and
//! glGetPolygonStipple.
//!
//! Measured in Mesa 22 (softpipe and llvmpipe agree): the derived point size
//! is clamped to [GL_POINT_SIZE_MIN, GL_POINT_SIZE_MAX] also without
//! attenuation; GL_POINT_FADE_THRESHOLD_SIZE changes nothing without
//! multisampling (no fade, no enlargement, as the spec says); a negative
//! attenuation coefficient is accepted; GL_POINT_SPRITE_COORD_ORIGIN with
//! another value is GL_INVALID_VALUE; glLineStipple clamps its factor to
//! [1, 256].

use crate::context::Context;
use crate::dlist::Cmd;
use crate::enums::*;
use crate::error::GlError;
use crate::pixels::StoreModes;
use crate::state::Dirty;
use std::sync::Arc;

/// Where the bytes of a 32x32 bitmap lie under `modes` (§3.6.4 for GL_BITMAP):
/// the byte offset of the first row, the row stride and the first bit.
fn bitmap_layout(modes: &StoreModes) -> (usize, usize, usize) {
    let width = if modes.row_length > 0 { modes.row_length as usize } else { 32 };
    let align = modes.alignment.max(1) as usize;
    let stride = width.div_ceil(8).div_ceil(align) * align;
    let skip_bits = modes.skip_pixels.max(0) as usize;
    (modes.skip_rows.max(0) as usize * stride + skip_bits / 8, stride, skip_bits % 8)
}

/// The bytes a 32x32 bitmap occupies under `modes` (from the pointer).
pub(crate) fn stipple_bytes(modes: &StoreModes) -> usize {
    let (off, stride, bit) = bitmap_layout(modes);
    off + 31 * stride + (bit + 32).div_ceil(8)
}

/// Bit `b` (0: the first pixel) of a row's bytes in the bit order of `lsb_first`.
fn bit_mask(b: usize, lsb_first: bool) -> u8 {
    if lsb_first {
        1 << (b % 8)
    } else {
        0x80 >> (b % 8)
    }
}

/// Unpacks a 32x32 bitmap (GL_UNPACK_* modes; GL_UNPACK_SWAP_BYTES has no
/// effect on bitmaps) into rows of bits, bit x for pixel x.
pub(crate) fn unpack_stipple(modes: &StoreModes, src: &[u8]) -> [u32; 32] {
    let (off, stride, bit) = bitmap_layout(modes);
    std::array::from_fn(|y| {
        let mut row = 0u32;
        for x in 0..32 {
            let b = bit + x;
            if src.get(off + y * stride + b / 8).is_some_and(|&v| v & bit_mask(b, modes.lsb_first) != 0) {
                row |= 1 << x;
            }
        }
        row
    })
}

/// Packs the rows of bits into `dst` under the pack modes, leaving the bits
/// of other pixels in shared bytes as they were.
pub(crate) fn pack_stipple(modes: &StoreModes, rows: &[u32; 32], dst: &mut [u8]) {
    let (off, stride, bit) = bitmap_layout(modes);
    for (y, r) in rows.iter().enumerate() {
        for x in 0..32 {
            let b = bit + x;
            if let Some(v) = dst.get_mut(off + y * stride + b / 8) {
                let m = bit_mask(b, modes.lsb_first);
                if r & (1 << x) != 0 {
                    *v |= m;
                } else {
                    *v &= !m;
                }
            }
        }
    }
}

impl Context {
    /// A derived point size clamped to [GL_POINT_SIZE_MIN, GL_POINT_SIZE_MAX]
    /// (max first, so that min wins when min > max).
    #[inline]
    pub(crate) fn point_size_at(&self, size: f32) -> f32 {
        let p = &self.st.point;
        let s = if size.is_nan() { p.size } else { size };
        s.min(p.size_max).max(p.size_min)
    }

    /// How points are rasterized now.
    #[inline]
    pub(crate) fn point_mode(&self) -> crate::raster::point::PointMode {
        let sprite = self.st.caps.has(crate::state::Cap::PointSprite);
        crate::raster::point::PointMode {
            sprite,
            replace: if sprite { self.st.point.coord_replace } else { 0 },
            lower_left: self.st.point.sprite_lower_left,
            smooth: !sprite && self.st.caps.has(crate::state::Cap::PointSmooth),
        }
    }

    /// The stipple of the next line segment from `a` to `b` (window
    /// coordinates), advancing the counter past it; `None` without GL_LINE_STIPPLE.
    #[inline]
    pub(crate) fn line_stipple_next(&mut self, a: &crate::raster::WinVertex, b: &crate::raster::WinVertex) -> Option<crate::raster::line::Stipple> {
        if !self.st.caps.has(crate::state::Cap::LineStipple) {
            return None;
        }
        let l = &self.st.line;
        let factor = l.stipple_factor.clamp(1, 256) as u16;
        // The pattern repeats every 16 * factor units: the start within one period.
        let start = (self.stipple_count % (16.0 * factor as f64)) as u32;
        let st = crate::raster::line::Stipple { pattern: l.stipple_pattern, factor, start };
        // An antialiased segment advances the counter by its length (the
        // units its dashes are measured in) rounded up, as Mesa's drivers
        // do (measured on a strip), an aliased one by its fragments.
        self.stipple_count += if self.st.caps.has(crate::state::Cap::LineSmooth) {
            ((b.x - a.x) as f64).hypot((b.y - a.y) as f64).min(1e9).ceil()
        } else {
            crate::raster::line::fragment_count(a, b) as f64
        };
        Some(st)
    }

    /// glPointParameter{f,i}[v]: `v` holds the parameter's values (3 for
    /// GL_POINT_DISTANCE_ATTENUATION, which only the vector forms take:
    /// `vector` is false for glPointParameterf/i).
    pub fn point_parameter(&mut self, pname: u32, v: &[f32], vector: bool) {
        let Some(&x) = v.first() else {
            self.record_error(GlError::InvalidValue);
            return;
        };
        let mut vals = [x, 0.0, 0.0];
        if pname == GL_POINT_DISTANCE_ATTENUATION && vector && v.len() >= 3 {
            vals.copy_from_slice(&v[..3]);
        }
        let vector = vector && v.len() >= 3;
        if self.save(|| Cmd::PointParameter(pname, vals, vector)) {
            return;
        }
        if !self.outside() {
            return;
        }
        match pname {
            GL_POINT_SIZE_MIN | GL_POINT_SIZE_MAX | GL_POINT_FADE_THRESHOLD_SIZE => {
                if !(x >= 0.0) {
                    self.record_error_why(GlError::InvalidValue, || format!("glPointParameter: 0x{pname:04x} must not be negative ({x})"));
                    return;
                }
                match pname {
                    GL_POINT_SIZE_MIN => self.set(Dirty::POINT, |g| &mut g.point.size_min, x),
                    GL_POINT_SIZE_MAX => self.set(Dirty::POINT, |g| &mut g.point.size_max, x),
                    _ => self.set(Dirty::POINT, |g| &mut g.point.fade_threshold, x),
                }
            }
            GL_POINT_DISTANCE_ATTENUATION if vector => {
                if !vals.iter().all(|c| c.is_finite()) {
                    self.record_error_why(GlError::InvalidValue, || "glPointParameter: attenuation must be finite".into());
                    return;
                }
                self.set(Dirty::POINT, |g| &mut g.point.attenuation, vals)
            }
            GL_POINT_SPRITE_COORD_ORIGIN => match x as i64 {
                v if v == GL_LOWER_LEFT as i64 => self.set(Dirty::POINT, |g| &mut g.point.sprite_lower_left, true),
                v if v == GL_UPPER_LEFT as i64 => self.set(Dirty::POINT, |g| &mut g.point.sprite_lower_left, false),
                _ => self.record_error_why(GlError::InvalidValue, || format!("glPointParameter: {x} is not a sprite origin")),
            },
            _ => self.record_error_why(GlError::InvalidEnum, || format!("glPointParameter: 0x{pname:04x} is not a point parameter of this form")),
        }
    }

    /// glTexEnv(GL_POINT_SPRITE, GL_COORD_REPLACE, on) for the active unit.
    pub(crate) fn coord_replace(&mut self, v: f32) -> Result<(), GlError> {
        let on = if v == 0.0 {
            false
        } else if v == 1.0 {
            true
        } else {
            return Err(GlError::InvalidValue);
        };
        let bit = 1u8 << self.st.texture.active;
        let m = self.st.point.coord_replace;
        self.set(Dirty::POINT, |g| &mut g.point.coord_replace, if on { m | bit } else { m & !bit });
        Ok(())
    }

    /// glLineStipple: the factor clamped to [1, 256] (§3.4.2).
    pub fn line_stipple(&mut self, factor: i32, pattern: u16) {
        if self.save(|| Cmd::LineStipple(factor, pattern)) {
            return;
        }
        if !self.outside() {
            return;
        }
        self.set(Dirty::LINE, |g| &mut g.line.stipple_factor, factor.clamp(1, 256));
        self.set(Dirty::LINE, |g| &mut g.line.stipple_pattern, pattern);
    }

    /// glPolygonStipple from client bytes laid out by the unpack modes (the
    /// caller bounds them by [`stipple_bytes`]); a list stores the pattern unpacked.
    pub fn polygon_stipple(&mut self, src: &[u8]) {
        let rows = unpack_stipple(&self.pixel_store.unpack, src);
        self.polygon_stipple_rows(rows);
    }

    /// glPolygonStipple with the pattern unpacked (bit x of row y: pixel x).
    pub fn polygon_stipple_rows(&mut self, rows: [u32; 32]) {
        if self.save(|| Cmd::PolygonStipple(Box::new(rows))) {
            return;
        }
        if !self.outside() {
            return;
        }
        if *self.st.polygon_stipple.rows != rows {
            self.set(Dirty::POLYGON_STIPPLE, |g| &mut g.polygon_stipple.rows, Arc::new(rows));
        }
    }

    /// The bytes glPolygonStipple reads under the current unpack modes.
    pub fn polygon_stipple_len(&self) -> usize {
        stipple_bytes(&self.pixel_store.unpack)
    }

    /// glGetPolygonStipple: writes the pattern into `dst` under the pack
    /// modes (`dst` holds the bytes [`stipple_bytes`] gives for them); false
    /// between glBegin and glEnd.
    pub fn get_polygon_stipple(&mut self, dst: &mut [u8]) -> bool {
        if !self.outside() {
            return false;
        }
        let rows = *self.st.polygon_stipple.rows;
        pack_stipple(&self.pixel_store.pack, &rows, dst);
        true
    }

    /// The bytes glGetPolygonStipple writes under the current pack modes.
    pub fn polygon_stipple_pack_len(&self) -> usize {
        stipple_bytes(&self.pixel_store.pack)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stipple_unpack_pack_round_trip_under_store_modes() {
        let rows: [u32; 32] = std::array::from_fn(|y| (0x9e37_79b9u32).rotate_left(y as u32) ^ (y as u32 * 0x0101));
        for (row_length, skip_rows, skip_pixels, alignment, lsb) in [(0, 0, 0, 4, false), (40, 2, 3, 1, true), (33, 1, 9, 8, false), (0, 0, 5, 2, true)] {
            let m = StoreModes { row_length, skip_rows, skip_pixels, alignment, lsb_first: lsb, ..Default::default() };
            let mut buf = vec![0u8; stipple_bytes(&m)];
            pack_stipple(&m, &rows, &mut buf);
            assert_eq!(unpack_stipple(&m, &buf), rows, "{row_length} {skip_rows} {skip_pixels} {alignment} {lsb}");
        }
        // The default modes: 4 bytes a row, the first pixel in the MSB of the first byte.
        let m = StoreModes::default();
        let mut src = [0u8; 128];
        src[0] = 0x80;
        src[7] = 0x01;
        let r = unpack_stipple(&m, &src);
        assert_eq!(r[0], 1);
        assert_eq!(r[1], 1 << 31);
    }
}
