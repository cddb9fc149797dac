//! Pixel storage modes and glReadPixels (OpenGL 1.5 §3.6.1, §4.3.2): reading
//! colour, depth and stencil values out of the framebuffer and packing them
//! into client memory by format, type and the PACK storage modes.

use crate::context::Context;
use crate::enums::*;
use crate::error::GlError;

/// Storage modes of one direction (pack or unpack), §3.6.1 table 3.1.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StoreModes {
    pub swap_bytes: bool,
    pub lsb_first: bool,
    pub row_length: i32,
    pub skip_rows: i32,
    pub skip_pixels: i32,
    pub alignment: i32,
    pub image_height: i32,
    pub skip_images: i32,
}

impl Default for StoreModes {
    fn default() -> Self {
        StoreModes {
            swap_bytes: false,
            lsb_first: false,
            row_length: 0,
            skip_rows: 0,
            skip_pixels: 0,
            alignment: 4,
            image_height: 0,
            skip_images: 0,
        }
    }
}

/// Pixel storage state (GL_CLIENT_PIXEL_STORE_BIT).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PixelStore {
    pub pack: StoreModes,
    pub unpack: StoreModes,
}

/// Components of a pixel format, in memory order; `None` for unknown formats.
fn format_components(format: u32) -> Option<&'static [u8]> {
    // 0 = R, 1 = G, 2 = B, 3 = A, 4 = luminance (R + G + B), 5 = depth, 6 = stencil
    Some(match format {
        GL_RGBA => &[0, 1, 2, 3],
        GL_RGB => &[0, 1, 2],
        GL_BGRA => &[2, 1, 0, 3],
        GL_BGR => &[2, 1, 0],
        GL_RED => &[0],
        GL_GREEN => &[1],
        GL_BLUE => &[2],
        GL_ALPHA => &[3],
        GL_LUMINANCE => &[4],
        GL_LUMINANCE_ALPHA => &[4, 3],
        GL_DEPTH_COMPONENT => &[5],
        GL_STENCIL_INDEX => &[6],
        _ => return None,
    })
}

/// Bytes per component of a (non-packed) pixel type.
fn type_size(ty: u32) -> Option<usize> {
    Some(match ty {
        GL_UNSIGNED_BYTE | GL_BYTE => 1,
        GL_UNSIGNED_SHORT | GL_SHORT => 2,
        GL_UNSIGNED_INT | GL_INT | GL_FLOAT => 4,
        _ => return None,
    })
}

/// Packed types: (bytes per pixel, number of components, bit layout from most significant).
fn packed_type(ty: u32) -> Option<(usize, &'static [u32], bool)> {
    // (size, widths of fields from the most significant bit, reversed order)
    Some(match ty {
        GL_UNSIGNED_BYTE_3_3_2 => (1, &[3, 3, 2], false),
        GL_UNSIGNED_BYTE_2_3_3_REV => (1, &[2, 3, 3], true),
        GL_UNSIGNED_SHORT_5_6_5 => (2, &[5, 6, 5], false),
        GL_UNSIGNED_SHORT_5_6_5_REV => (2, &[5, 6, 5], true),
        GL_UNSIGNED_SHORT_4_4_4_4 => (2, &[4, 4, 4, 4], false),
        GL_UNSIGNED_SHORT_4_4_4_4_REV => (2, &[4, 4, 4, 4], true),
        GL_UNSIGNED_SHORT_5_5_5_1 => (2, &[5, 5, 5, 1], false),
        GL_UNSIGNED_SHORT_1_5_5_5_REV => (2, &[1, 5, 5, 5], true),
        GL_UNSIGNED_INT_8_8_8_8 => (4, &[8, 8, 8, 8], false),
        GL_UNSIGNED_INT_8_8_8_8_REV => (4, &[8, 8, 8, 8], true),
        GL_UNSIGNED_INT_10_10_10_2 => (4, &[10, 10, 10, 2], false),
        GL_UNSIGNED_INT_2_10_10_10_REV => (4, &[2, 10, 10, 10], true),
        _ => return None,
    })
}

/// Layout of an image in client memory under the given storage modes.
#[derive(Clone, Copy, Debug)]
pub struct Layout {
    /// Bytes per pixel.
    pub pixel: usize,
    /// Bytes from one row to the next.
    pub stride: usize,
    /// Byte offset of the first pixel (skip rows and pixels).
    pub start: usize,
    /// Bytes spanned from `start` to the end of the last pixel.
    pub span: usize,
}

/// Computes where a `width` x `height` image of `pixel` bytes per pixel and
/// `component` bytes per component lives; `None` when it would not fit in
/// the address space (absurd row lengths or skips).
pub fn layout(m: &StoreModes, width: usize, height: usize, pixel: usize, component: usize) -> Option<Layout> {
    let row_pixels = if m.row_length > 0 { m.row_length as usize } else { width };
    let a = m.alignment.max(1) as usize;
    let mut stride = row_pixels.checked_mul(pixel)?;
    if component < a {
        stride = stride.div_ceil(a).checked_mul(a)?;
    }
    let start = (m.skip_rows.max(0) as usize)
        .checked_mul(stride)?
        .checked_add((m.skip_pixels.max(0) as usize).checked_mul(pixel)?)?;
    let span = if height == 0 || width == 0 {
        0
    } else {
        (height - 1).checked_mul(stride)?.checked_add(width.checked_mul(pixel)?)?
    };
    if start.checked_add(span)? > isize::MAX as usize {
        return None;
    }
    Some(Layout { pixel, stride, start, span })
}

/// Writes `bytes` at the start of `dst`, reversed when the pack mode swaps bytes.
#[inline(always)]
fn put<const N: usize>(dst: &mut [u8], mut bytes: [u8; N], swap: bool) {
    if swap {
        bytes.reverse();
    }
    dst[..N].copy_from_slice(&bytes);
}

impl Context {
    /// glPixelStore{i,f}.
    pub fn pixel_store(&mut self, pname: u32, value: i32) {
        if !self.outside() {
            return;
        }
        let (m, key) = match pname {
            GL_PACK_SWAP_BYTES..=GL_PACK_ALIGNMENT | GL_PACK_IMAGE_HEIGHT | GL_PACK_SKIP_IMAGES => {
                (&mut self.pixel_store.pack, pname)
            }
            GL_UNPACK_SWAP_BYTES..=GL_UNPACK_ALIGNMENT | GL_UNPACK_IMAGE_HEIGHT | GL_UNPACK_SKIP_IMAGES => {
                (&mut self.pixel_store.unpack, pname)
            }
            _ => {
                self.record_error_why(GlError::InvalidEnum, || format!("0x{pname:04x} is not a pixel store parameter"));
                return;
            }
        };
        // Map pack and unpack names to the same offsets.
        let k = match key {
            GL_PACK_SWAP_BYTES | GL_UNPACK_SWAP_BYTES => 0,
            GL_PACK_LSB_FIRST | GL_UNPACK_LSB_FIRST => 1,
            GL_PACK_ROW_LENGTH | GL_UNPACK_ROW_LENGTH => 2,
            GL_PACK_SKIP_ROWS | GL_UNPACK_SKIP_ROWS => 3,
            GL_PACK_SKIP_PIXELS | GL_UNPACK_SKIP_PIXELS => 4,
            GL_PACK_ALIGNMENT | GL_UNPACK_ALIGNMENT => 5,
            GL_PACK_IMAGE_HEIGHT | GL_UNPACK_IMAGE_HEIGHT => 6,
            GL_PACK_SKIP_IMAGES | GL_UNPACK_SKIP_IMAGES => 7,
            _ => {
                self.record_error(GlError::InvalidEnum);
                return;
            }
        };
        let bad = match k {
            0 | 1 => false,
            5 => !matches!(value, 1 | 2 | 4 | 8),
            _ => value < 0,
        };
        if bad {
            self.record_error_why(GlError::InvalidValue, || format!("{value} is not a valid value of 0x{pname:04x}"));
            return;
        }
        match k {
            0 => m.swap_bytes = value != 0,
            1 => m.lsb_first = value != 0,
            2 => m.row_length = value,
            3 => m.skip_rows = value,
            4 => m.skip_pixels = value,
            5 => m.alignment = value,
            6 => m.image_height = value,
            _ => m.skip_images = value,
        }
    }

    /// The value of a pixel-store parameter for glGet.
    pub(crate) fn pixel_store_value(&self, pname: u32) -> Option<i32> {
        let p = &self.pixel_store.pack;
        let u = &self.pixel_store.unpack;
        Some(match pname {
            GL_PACK_SWAP_BYTES => p.swap_bytes as i32,
            GL_PACK_LSB_FIRST => p.lsb_first as i32,
            GL_PACK_ROW_LENGTH => p.row_length,
            GL_PACK_SKIP_ROWS => p.skip_rows,
            GL_PACK_SKIP_PIXELS => p.skip_pixels,
            GL_PACK_ALIGNMENT => p.alignment,
            GL_PACK_IMAGE_HEIGHT => p.image_height,
            GL_PACK_SKIP_IMAGES => p.skip_images,
            GL_UNPACK_SWAP_BYTES => u.swap_bytes as i32,
            GL_UNPACK_LSB_FIRST => u.lsb_first as i32,
            GL_UNPACK_ROW_LENGTH => u.row_length,
            GL_UNPACK_SKIP_ROWS => u.skip_rows,
            GL_UNPACK_SKIP_PIXELS => u.skip_pixels,
            GL_UNPACK_ALIGNMENT => u.alignment,
            GL_UNPACK_IMAGE_HEIGHT => u.image_height,
            GL_UNPACK_SKIP_IMAGES => u.skip_images,
            _ => return None,
        })
    }

    /// Validates a glReadPixels request and returns the client-memory layout
    /// it writes, so the caller can bound its pointer.
    #[doc(hidden)]
    pub fn read_pixels_layout(&mut self, w: i32, h: i32, format: u32, ty: u32) -> Option<Layout> {
        if !self.outside() {
            return None;
        }
        let Some(comps) = format_components(format) else {
            // Colour indices are a valid format, but not of an RGBA framebuffer.
            let e = if format == GL_COLOR_INDEX { GlError::InvalidOperation } else { GlError::InvalidEnum };
            self.record_error_why(e, || format!("format 0x{format:04x} cannot be read from an RGBA framebuffer"));
            return None;
        };
        let (pixel, component) = if let Some(s) = type_size(ty) {
            (s * comps.len(), s)
        } else if let Some((size, fields, _)) = packed_type(ty) {
            if fields.len() != comps.len() || !matches!(format, GL_RGB | GL_RGBA | GL_BGRA) || (fields.len() == 3 && format != GL_RGB) {
                self.record_error_why(GlError::InvalidOperation, || format!("packed type 0x{ty:04x} does not fit format 0x{format:04x}"));
                return None;
            }
            (size, size)
        } else if ty == GL_BITMAP {
            self.record_error(if format == GL_STENCIL_INDEX { GlError::InvalidOperation } else { GlError::InvalidEnum });
            return None;
        } else {
            self.record_error_why(GlError::InvalidEnum, || format!("0x{ty:04x} is not a pixel type"));
            return None;
        };
        if w < 0 || h < 0 {
            self.record_error_why(GlError::InvalidValue, || format!("negative size {w}x{h}"));
            return None;
        }
        if (format == GL_DEPTH_COMPONENT && !self.fb.has_depth()) || (format == GL_STENCIL_INDEX && !self.fb.has_stencil()) {
            self.record_error_why(GlError::InvalidOperation, || "the framebuffer has no such buffer".into());
            return None;
        }
        if format != GL_STENCIL_INDEX && ty == GL_FLOAT && comps.contains(&6) {
            self.record_error(GlError::InvalidOperation);
            return None;
        }
        let l = layout(&self.pixel_store.pack, w as usize, h as usize, pixel, component);
        if l.is_none() {
            self.record_error_why(GlError::InvalidValue, || "the image is too large for the address space".into());
        }
        l
    }

    /// glReadPixels into `out`, which must hold `layout.start + layout.span` bytes
    /// (see [`Context::read_pixels_layout`]). Pixels outside the window are left untouched.
    pub fn read_pixels(&mut self, x: i32, y: i32, w: i32, h: i32, format: u32, ty: u32, out: &mut [u8]) {
        let Some(l) = self.read_pixels_layout(w, h, format, ty) else { return };
        if out.len() < l.start + l.span {
            self.record_error_why(GlError::InvalidOperation, || format!("the output slice holds {} bytes, the image needs {}", out.len(), l.start + l.span));
            return;
        }
        let comps = format_components(format).unwrap_or(&[]);
        let swap = self.pixel_store.pack.swap_bytes;
        let fb = &*self.fb_sync();
        let fast = format == GL_RGBA && ty == GL_UNSIGNED_BYTE;
        for row in 0..h {
            let wy = y as i64 + row as i64;
            if wy < 0 || wy >= fb.height as i64 {
                continue;
            }
            let base = l.start + row as usize * l.stride;
            for col in 0..w {
                let wx = x as i64 + col as i64;
                if wx < 0 || wx >= fb.width as i64 {
                    continue;
                }
                let idx = wy as usize * fb.width as usize + wx as usize;
                let dst = &mut out[base + col as usize * l.pixel..][..l.pixel];
                if fast {
                    dst.copy_from_slice(&fb.color[idx].to_le_bytes());
                    continue;
                }
                let [r, g, b, a] = fb.color[idx].to_le_bytes().map(|c| c as f64 / 255.0);
                let value = |c: u8| -> f64 {
                    match c {
                        0 => r,
                        1 => g,
                        2 => b,
                        3 => a,
                        4 => (r + g + b).min(1.0),
                        5 => fb.depth[idx] as f64 / fb.depth_max as f64,
                        _ => fb.stencil[idx] as f64,
                    }
                };
                if let Some((size, fields, rev)) = packed_type(ty) {
                    let mut word: u32 = 0;
                    let mut shift: u32 = fields.iter().sum();
                    for (i, &bits) in fields.iter().enumerate() {
                        let c = if rev { comps[comps.len() - 1 - i] } else { comps[i] };
                        shift -= bits;
                        let max = ((1u64 << bits) - 1) as f64;
                        word |= ((value(c) * max).round() as u32) << shift;
                    }
                    match size {
                        1 => dst[0] = word as u8,
                        2 => put(dst, (word as u16).to_ne_bytes(), swap),
                        _ => put(dst, word.to_ne_bytes(), swap),
                    }
                    continue;
                }
                let cs = l.pixel / comps.len();
                for (i, &c) in comps.iter().enumerate() {
                    let v = value(c);
                    let stencil = c == 6;
                    let d = &mut dst[i * cs..(i + 1) * cs];
                    match ty {
                        GL_UNSIGNED_BYTE => d[0] = if stencil { v as u8 } else { (v * 255.0).round() as u8 },
                        GL_BYTE => d[0] = if stencil { v as i8 as u8 } else { ((v * 255.0 - 1.0) / 2.0).round().max(0.0) as i8 as u8 },
                        GL_UNSIGNED_SHORT => put(d, (if stencil { v as u16 } else { (v * 65535.0).round() as u16 }).to_ne_bytes(), swap),
                        GL_SHORT => put(d, (if stencil { v as i16 } else { ((v * 65535.0 - 1.0) / 2.0).round().max(0.0) as i16 }).to_ne_bytes(), swap),
                        GL_UNSIGNED_INT => put(d, (if stencil { v as u32 } else { (v * 4294967295.0).round() as u32 }).to_ne_bytes(), swap),
                        GL_INT => put(d, (if stencil { v as i32 } else { ((v * 4294967295.0 - 1.0) / 2.0).round().max(0.0) as i32 }).to_ne_bytes(), swap),
                        _ => put(d, (v as f32).to_ne_bytes(), swap),
                    }
                }
            }
        }
    }
}
