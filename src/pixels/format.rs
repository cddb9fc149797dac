//! Client pixel formats and types (OpenGL 1.5 §3.6.4, tables 3.5–3.8): which
//! pairs are legal for which command, and where the pixels of a
//! `width` x `height` x `depth` image lie in client memory under a set of
//! storage modes.

use super::StoreModes;
use crate::enums::*;
use crate::error::GlError;

/// What the image may hold, which decides the legal formats.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Target {
    /// Colour: texture images and colour DrawPixels/ReadPixels. RGBA,
    /// single-component and luminance formats and COLOR_INDEX (turned into
    /// RGBA by the index maps); DEPTH_COMPONENT and STENCIL_INDEX are an
    /// INVALID_OPERATION (as Mesa's glTexImage2D of an RGBA texture).
    Color,
    /// Depth: DEPTH_COMPONENT only (depth textures); any other known format
    /// is an INVALID_OPERATION.
    Depth,
    /// Stencil: STENCIL_INDEX only.
    Stencil,
    /// Any format: glReadPixels / glDrawPixels (the caller refuses what its
    /// framebuffer cannot hold, e.g. COLOR_INDEX in RGBA mode).
    Any,
}

/// What one slot of a pixel holds, in memory order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Slot {
    /// Red, green, blue or alpha (0..=3).
    Rgba(u8),
    /// Luminance: R = G = B on unpack, R (or R+G+B) on pack.
    L,
    /// The one value of a colour index, depth or stencil image.
    Value,
}

/// The component size and signedness of a client type.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Ty {
    U8,
    I8,
    U16,
    I16,
    U32,
    I32,
    F32,
    /// One bit per pixel (§3.6.4 "bitmap"), COLOR_INDEX and STENCIL_INDEX only.
    Bitmap,
    /// A packed type: bytes per pixel, field widths from the most
    /// significant bit, and whether the fields are in reversed (_REV)
    /// component order.
    Packed { size: u8, fields: &'static [u8], rev: bool },
}

/// The kind of values a format holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Kind {
    Color,
    Index,
    Depth,
    Stencil,
}

/// A client image: its format and type, its size, and where its bytes lie
/// under the storage modes it was described with ([`describe`]).
///
/// Pixel (x, y, z) starts at byte `start + z * image_stride + y * stride +
/// x * pixel` (for BITMAP: bit `first_bit + x` counted from `start + z *
/// image_stride + y * stride`, in the order `lsb_first` says).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ClientImage {
    /// The format (GL_RGBA, GL_DEPTH_COMPONENT, ...).
    pub format: u32,
    /// The type (GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT_5_6_5, ...).
    pub ty: u32,
    /// Width in pixels.
    pub width: usize,
    /// Height in rows.
    pub height: usize,
    /// Depth in images (1 for 1D and 2D images).
    pub depth: usize,
    /// Bytes per pixel (0 for BITMAP, whose pixels are bits).
    pub pixel: usize,
    /// Bytes from one row to the next (GL_*_ROW_LENGTH, GL_*_ALIGNMENT).
    pub stride: usize,
    /// Bytes from one image to the next (GL_*_IMAGE_HEIGHT rows).
    pub image_stride: usize,
    /// Byte offset of the first pixel (the skipped images, rows and pixels).
    pub start: usize,
    /// BITMAP only: the bit of the first pixel within its byte (GL_*_SKIP_PIXELS % 8).
    pub first_bit: usize,
    /// Bytes from `start` to the end of the last pixel (0 for an empty image).
    pub span: usize,
    pub(crate) slots: &'static [Slot],
    pub(crate) kind: Kind,
    pub(crate) ty_info: Ty,
}

impl ClientImage {
    /// Bytes the client buffer must hold: `start + span` (skipped images,
    /// rows and pixels included).
    pub fn needed(&self) -> usize {
        self.start + self.span
    }

    /// Pixels in the image: `width * height * depth`.
    pub fn len(&self) -> usize {
        self.width * self.height * self.depth
    }

    /// Whether the image has no pixels.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Number of components (slots) of a pixel.
    pub fn components(&self) -> usize {
        self.slots.len()
    }

    /// Byte offset of row `y` of image `z` (its first pixel, or the byte of
    /// its first bit for BITMAP).
    #[inline]
    pub fn row_offset(&self, y: usize, z: usize) -> usize {
        self.start + z * self.image_stride + y * self.stride
    }

    /// The `w` x `h` part of every image of this one that starts at pixel
    /// (`x`, `y`): same rows in memory, fewer pixels (glReadPixels of a
    /// region partly outside the window, sub-image updates).
    pub fn sub(&self, x: usize, y: usize, w: usize, h: usize) -> ClientImage {
        assert!(x + w <= self.width && y + h <= self.height, "sub-image outside the image");
        let mut s = *self;
        s.width = w;
        s.height = h;
        if self.ty_info == Ty::Bitmap {
            let bit = self.first_bit + x;
            s.start = self.start + y * self.stride + bit / 8;
            s.first_bit = bit % 8;
        } else {
            s.start = self.start + y * self.stride + x * self.pixel;
        }
        s.span = span(&s);
        s
    }

    /// Row `y` of image `z` as an image of its own (one row, one image).
    pub(crate) fn row_image(&self, y: usize, z: usize) -> ClientImage {
        let mut r = *self;
        r.height = 1;
        r.depth = 1;
        r.start = self.row_offset(y, z);
        r.span = if self.width == 0 { 0 } else { self.row_bytes() };
        r
    }

    /// Bytes a row of `width` pixels occupies from its first byte.
    #[inline]
    pub(crate) fn row_bytes(&self) -> usize {
        if self.ty_info == Ty::Bitmap {
            (self.first_bit + self.width).div_ceil(8)
        } else {
            self.width * self.pixel
        }
    }
}

/// Bytes from `start` to the end of the last pixel.
fn span(i: &ClientImage) -> usize {
    if i.width == 0 || i.height == 0 || i.depth == 0 {
        0
    } else {
        (i.depth - 1) * i.image_stride + (i.height - 1) * i.stride + i.row_bytes()
    }
}

/// Slots and kind of a format, `None` for an unknown one.
pub(crate) fn format_info(format: u32) -> Option<(&'static [Slot], Kind)> {
    use Slot::*;
    Some(match format {
        GL_RGBA => (&[Rgba(0), Rgba(1), Rgba(2), Rgba(3)], Kind::Color),
        GL_RGB => (&[Rgba(0), Rgba(1), Rgba(2)], Kind::Color),
        GL_BGRA => (&[Rgba(2), Rgba(1), Rgba(0), Rgba(3)], Kind::Color),
        GL_BGR => (&[Rgba(2), Rgba(1), Rgba(0)], Kind::Color),
        GL_RED => (&[Rgba(0)], Kind::Color),
        GL_GREEN => (&[Rgba(1)], Kind::Color),
        GL_BLUE => (&[Rgba(2)], Kind::Color),
        GL_ALPHA => (&[Rgba(3)], Kind::Color),
        GL_LUMINANCE => (&[L], Kind::Color),
        GL_LUMINANCE_ALPHA => (&[L, Rgba(3)], Kind::Color),
        GL_COLOR_INDEX => (&[Value], Kind::Index),
        GL_DEPTH_COMPONENT => (&[Value], Kind::Depth),
        GL_STENCIL_INDEX => (&[Value], Kind::Stencil),
        _ => return None,
    })
}

/// The type's component layout, `None` for an unknown type.
pub(crate) fn type_info(ty: u32) -> Option<Ty> {
    let p = |size, fields, rev| Ty::Packed { size, fields, rev };
    Some(match ty {
        GL_UNSIGNED_BYTE => Ty::U8,
        GL_BYTE => Ty::I8,
        GL_UNSIGNED_SHORT => Ty::U16,
        GL_SHORT => Ty::I16,
        GL_UNSIGNED_INT => Ty::U32,
        GL_INT => Ty::I32,
        GL_FLOAT => Ty::F32,
        GL_BITMAP => Ty::Bitmap,
        GL_UNSIGNED_BYTE_3_3_2 => p(1, &[3, 3, 2], false),
        GL_UNSIGNED_BYTE_2_3_3_REV => p(1, &[2, 3, 3], true),
        GL_UNSIGNED_SHORT_5_6_5 => p(2, &[5, 6, 5], false),
        GL_UNSIGNED_SHORT_5_6_5_REV => p(2, &[5, 6, 5], true),
        GL_UNSIGNED_SHORT_4_4_4_4 => p(2, &[4, 4, 4, 4], false),
        GL_UNSIGNED_SHORT_4_4_4_4_REV => p(2, &[4, 4, 4, 4], true),
        GL_UNSIGNED_SHORT_5_5_5_1 => p(2, &[5, 5, 5, 1], false),
        GL_UNSIGNED_SHORT_1_5_5_5_REV => p(2, &[1, 5, 5, 5], true),
        GL_UNSIGNED_INT_8_8_8_8 => p(4, &[8, 8, 8, 8], false),
        GL_UNSIGNED_INT_8_8_8_8_REV => p(4, &[8, 8, 8, 8], true),
        GL_UNSIGNED_INT_10_10_10_2 => p(4, &[10, 10, 10, 2], false),
        GL_UNSIGNED_INT_2_10_10_10_REV => p(4, &[2, 10, 10, 10], true),
        _ => return None,
    })
}

impl Ty {
    /// Bytes of one component (of the whole pixel for packed types, 0 for BITMAP).
    pub(crate) fn component_size(self) -> usize {
        match self {
            Ty::U8 | Ty::I8 => 1,
            Ty::U16 | Ty::I16 => 2,
            Ty::U32 | Ty::I32 | Ty::F32 => 4,
            Ty::Bitmap => 0,
            Ty::Packed { size, .. } => size as usize,
        }
    }
}

/// Validates `format` and `ty` for `target` and lays out a `w` x `h` x `d`
/// image under `modes` (§3.6.4, "Unpacking"; the same layout packs, §4.3.2).
///
/// Errors, in the order they are checked: an unknown format or type is
/// GL_INVALID_ENUM, so is BITMAP with a format other than COLOR_INDEX or
/// STENCIL_INDEX; a packed type with a format it does not fit (3-field
/// types need RGB, 4-field types RGBA or BGRA) is GL_INVALID_OPERATION, and
/// so is a format `target` cannot hold; an image whose bytes would not fit
/// in the address space (absurd row lengths or skips) is GL_INVALID_VALUE.
/// (Mesa reports an unknown format with a packed type as
/// GL_INVALID_OPERATION; the spec's INVALID_ENUM is kept here.)
///
/// GL_*_IMAGE_HEIGHT and GL_*_SKIP_IMAGES apply as given: the 1D and 2D
/// commands, which ignore them, pass [`StoreModes::planar`].
pub fn describe(target: Target, modes: &StoreModes, format: u32, ty: u32, w: usize, h: usize, d: usize) -> Result<ClientImage, (GlError, String)> {
    // Mesa's order where the spec sets none: the type, then a packed type's
    // formats (a format that is no format at all included), then the format.
    let Some(t) = type_info(ty) else {
        return Err((GlError::InvalidEnum, format!("0x{ty:04x} is not a pixel type")));
    };
    if let Ty::Packed { fields, .. } = t {
        let fits = match fields.len() {
            3 => format == GL_RGB,
            _ => matches!(format, GL_RGBA | GL_BGRA),
        };
        if !fits {
            return Err((GlError::InvalidOperation, format!("packed type 0x{ty:04x} does not fit format 0x{format:04x}")));
        }
    }
    let Some((slots, kind)) = format_info(format) else {
        return Err((GlError::InvalidEnum, format!("0x{format:04x} is not a pixel format")));
    };
    match t {
        Ty::Bitmap if !matches!(kind, Kind::Index | Kind::Stencil) => {
            return Err((GlError::InvalidEnum, format!("GL_BITMAP needs GL_COLOR_INDEX or GL_STENCIL_INDEX, not 0x{format:04x}")));
        }
        _ => {}
    }
    let legal = match target {
        Target::Color => matches!(kind, Kind::Color | Kind::Index),
        Target::Depth => kind == Kind::Depth,
        Target::Stencil => kind == Kind::Stencil,
        Target::Any => true,
    };
    if !legal {
        return Err((GlError::InvalidOperation, format!("format 0x{format:04x} is not allowed for a {target:?} image")));
    }
    layout(modes, format, ty, slots, kind, t, w, h, d).ok_or_else(|| (GlError::InvalidValue, "the image is too large for the address space".into()))
}

#[allow(clippy::too_many_arguments)]
fn layout(m: &StoreModes, format: u32, ty: u32, slots: &'static [Slot], kind: Kind, t: Ty, w: usize, h: usize, d: usize) -> Option<ClientImage> {
    let row_pixels = if m.row_length > 0 { m.row_length as usize } else { w };
    let rows = if m.image_height > 0 { m.image_height as usize } else { h };
    let a = m.alignment.max(1) as usize;
    let skip_pixels = m.skip_pixels.max(0) as usize;
    let (pixel, stride, skip_bytes, first_bit) = if t == Ty::Bitmap {
        (0, row_pixels.div_ceil(8).div_ceil(a).checked_mul(a)?, skip_pixels / 8, skip_pixels % 8)
    } else {
        let size = t.component_size();
        let pixel = match t {
            Ty::Packed { .. } => size,
            _ => size * slots.len(),
        };
        let mut stride = row_pixels.checked_mul(pixel)?;
        if size < a {
            stride = stride.div_ceil(a).checked_mul(a)?;
        }
        (pixel, stride, skip_pixels.checked_mul(pixel)?, 0)
    };
    let image_stride = rows.checked_mul(stride)?;
    let start = (m.skip_images.max(0) as usize)
        .checked_mul(image_stride)?
        .checked_add((m.skip_rows.max(0) as usize).checked_mul(stride)?)?
        .checked_add(skip_bytes)?;
    let mut img = ClientImage { format, ty, width: w, height: h, depth: d, pixel, stride, image_stride, start, first_bit, span: 0, slots, kind, ty_info: t };
    if w > 0 && h > 0 && d > 0 {
        let row = if t == Ty::Bitmap { (first_bit + w).div_ceil(8) } else { w.checked_mul(pixel)? };
        img.span = (d - 1).checked_mul(image_stride)?.checked_add((h - 1).checked_mul(stride)?)?.checked_add(row)?;
    }
    if start.checked_add(img.span)? > isize::MAX as usize {
        return None;
    }
    Some(img)
}
