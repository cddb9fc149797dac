//! Texture images (OpenGL 1.5 §3.8.1–§3.8.3, §6.1.4): glTexImage{1,2,3}D,
//! glTexSubImage*, glCopyTexImage*, glCopyTexSubImage*, glGetTexImage,
//! glGetTexLevelParameter, proxy textures and GL_GENERATE_MIPMAP.
//!
//! Client images are unpacked by the shared pixel module
//! ([`crate::pixels`]) into the sampling layout of [`Level`]:
//! RGBA8 with the base format's components (table 3.15: luminance and
//! intensity from R), or f32 depth quantized to the internal format's bits.
//! A new image is a new `Arc<Level>`; a sub-image or copy into an existing
//! level changes it through `Arc::make_mut`, which copies the texels only
//! while a queued draw still holds the old ones.

use super::{BaseFormat, Level, Quads, TexObject, MAX_LEVELS};
use crate::context::Context;
use crate::enums::*;
use crate::error::GlError;
use crate::pixels::{self as cv, ClientImage, Luminance, Target};
use crate::pixels::StoreModes;
use crate::types::TexTarget;
use std::sync::Arc;

/// What an image call addresses: a target (maybe a proxy) and a face.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ImageTarget {
    /// The texture target.
    pub target: TexTarget,
    /// A proxy target (only sizes are checked and recorded).
    pub proxy: bool,
    /// The cube face (0 for the other targets).
    pub face: usize,
}

/// The image target of a glTexImage/glCopyTexImage/glGetTexImage call with
/// `dims` dimensions.
pub fn image_target(t: u32, dims: usize, proxy_ok: bool) -> Option<ImageTarget> {
    let it = |target, proxy, face| Some(ImageTarget { target, proxy, face });
    match (dims, t) {
        (1, GL_TEXTURE_1D) => it(TexTarget::D1, false, 0),
        (1, GL_PROXY_TEXTURE_1D) if proxy_ok => it(TexTarget::D1, true, 0),
        (2, GL_TEXTURE_2D) => it(TexTarget::D2, false, 0),
        (2, GL_PROXY_TEXTURE_2D) if proxy_ok => it(TexTarget::D2, true, 0),
        (2, GL_TEXTURE_CUBE_MAP_POSITIVE_X..=GL_TEXTURE_CUBE_MAP_NEGATIVE_Z) => it(TexTarget::Cube, false, (t - GL_TEXTURE_CUBE_MAP_POSITIVE_X) as usize),
        (2, GL_PROXY_TEXTURE_CUBE_MAP) if proxy_ok => it(TexTarget::Cube, true, 0),
        (3, GL_TEXTURE_3D) => it(TexTarget::D3, false, 0),
        (3, GL_PROXY_TEXTURE_3D) if proxy_ok => it(TexTarget::D3, true, 0),
        _ => None,
    }
}

/// The base format and component bits of an internal format (table 3.16;
/// the legacy 1–4 component counts; generic compressed formats are stored
/// uncompressed, as the spec allows).
pub fn internal_format(f: i32) -> Option<(BaseFormat, [u8; 7])> {
    use BaseFormat::*;
    // Bits: R, G, B, A, L, I, depth.
    let rgb = |r, g, b| (Rgb, [r, g, b, 0, 0, 0, 0]);
    let rgba = |r, g, b, a| (Rgba, [r, g, b, a, 0, 0, 0]);
    Some(match f as u32 {
        1 | GL_LUMINANCE | GL_COMPRESSED_LUMINANCE | GL_LUMINANCE8 => (Luminance, [0, 0, 0, 0, 8, 0, 0]),
        GL_LUMINANCE4 => (Luminance, [0, 0, 0, 0, 4, 0, 0]),
        GL_LUMINANCE12 | GL_LUMINANCE16 => (Luminance, [0, 0, 0, 0, 16, 0, 0]),
        2 | GL_LUMINANCE_ALPHA | GL_COMPRESSED_LUMINANCE_ALPHA | GL_LUMINANCE8_ALPHA8 => (LuminanceAlpha, [0, 0, 0, 8, 8, 0, 0]),
        GL_LUMINANCE4_ALPHA4 => (LuminanceAlpha, [0, 0, 0, 4, 4, 0, 0]),
        GL_LUMINANCE6_ALPHA2 => (LuminanceAlpha, [0, 0, 0, 2, 6, 0, 0]),
        GL_LUMINANCE12_ALPHA4 | GL_LUMINANCE12_ALPHA12 | GL_LUMINANCE16_ALPHA16 => (LuminanceAlpha, [0, 0, 0, 16, 16, 0, 0]),
        GL_ALPHA | GL_COMPRESSED_ALPHA | GL_ALPHA8 => (Alpha, [0, 0, 0, 8, 0, 0, 0]),
        GL_ALPHA4 => (Alpha, [0, 0, 0, 4, 0, 0, 0]),
        GL_ALPHA12 | GL_ALPHA16 => (Alpha, [0, 0, 0, 16, 0, 0, 0]),
        GL_INTENSITY | GL_COMPRESSED_INTENSITY | GL_INTENSITY8 => (Intensity, [0, 0, 0, 0, 0, 8, 0]),
        GL_INTENSITY4 => (Intensity, [0, 0, 0, 0, 0, 4, 0]),
        GL_INTENSITY12 | GL_INTENSITY16 => (Intensity, [0, 0, 0, 0, 0, 16, 0]),
        3 | GL_RGB | GL_COMPRESSED_RGB | GL_RGB8 => rgb(8, 8, 8),
        GL_R3_G3_B2 => rgb(3, 3, 2),
        GL_RGB4 => rgb(4, 4, 4),
        GL_RGB5 => rgb(5, 5, 5),
        GL_RGB10 => rgb(10, 10, 10),
        GL_RGB12 | GL_RGB16 => rgb(16, 16, 16),
        4 | GL_RGBA | GL_COMPRESSED_RGBA | GL_RGBA8 => rgba(8, 8, 8, 8),
        GL_RGBA2 => rgba(2, 2, 2, 2),
        GL_RGBA4 => rgba(4, 4, 4, 4),
        GL_RGB5_A1 => rgba(5, 5, 5, 1),
        GL_RGB10_A2 => rgba(10, 10, 10, 2),
        GL_RGBA12 | GL_RGBA16 => rgba(16, 16, 16, 16),
        GL_DEPTH_COMPONENT | GL_DEPTH_COMPONENT24 => (Depth, [0, 0, 0, 0, 0, 0, 24]),
        GL_DEPTH_COMPONENT16 => (Depth, [0, 0, 0, 0, 0, 0, 16]),
        GL_DEPTH_COMPONENT32 => (Depth, [0, 0, 0, 0, 0, 0, 32]),
        _ => return None,
    })
}

/// RGBA8 texels (from the unpacker: R, G, B, A with luminance in R) to the
/// sampling layout of `base`.
#[inline]
fn to_base(base: BaseFormat, px: u32) -> u32 {
    let [r, g, b, a] = px.to_le_bytes();
    u32::from_le_bytes(match base {
        BaseFormat::Alpha => [0, 0, 0, a],
        BaseFormat::Luminance => [r, r, r, 255],
        BaseFormat::LuminanceAlpha => [r, r, r, a],
        BaseFormat::Intensity => [r, r, r, r],
        BaseFormat::Rgb => [r, g, b, 255],
        BaseFormat::Rgba | BaseFormat::Depth => [r, g, b, a],
    })
}

/// A depth in [0, 1] stored with `bits` bits (as f32 bits).
#[inline]
fn quantize_depth(d: f32, bits: u8) -> u32 {
    // Mesa stores floats into DEPTH16 and DEPTH24 by truncation (measured).
    let d = if d > 0.0 { d.min(1.0) } else { 0.0 };
    match bits {
        16 => (d * 65535.0).floor() / 65535.0,
        24 => ((d as f64 * 16777215.0).floor() / 16777215.0) as f32,
        _ => d,
    }
    .to_bits()
}

/// Which image command a display list holds.
#[derive(Clone, Debug)]
pub enum ImageOp {
    /// glTexImage{1,2,3}D: internal format, border.
    Image { internal: i32, border: i32 },
    /// glTexSubImage{1,2,3}D: offsets.
    SubImage { offset: [i32; 3] },
    /// glCopyTexImage{1,2}D: internal format, window x, y, border.
    Copy { internal: i32, x: i32, y: i32, border: i32 },
    /// glCopyTexSubImage{1,2,3}D: offsets, window x, y.
    CopySub { offset: [i32; 3], x: i32, y: i32 },
}

/// A texture image command as a display list keeps it: client data is
/// copied at compile time, tightly packed (§5.4: unpacked when compiled).
#[derive(Clone, Debug)]
pub struct ImageCmd {
    /// The operation.
    pub op: ImageOp,
    /// Dimensions (1, 2 or 3).
    pub dims: usize,
    /// Target, level.
    pub target: u32,
    /// Mipmap level.
    pub level: i32,
    /// Width, height, depth.
    pub size: [i32; 3],
    /// Client format and type.
    pub format: u32,
    /// Client type.
    pub ty: u32,
    /// The client bytes under `modes` (None: a NULL pointer).
    pub data: Option<Arc<[u8]>>,
    /// The storage modes `data` is packed with.
    pub modes: StoreModes,
}

impl Context {
    /// The bytes a client image of this format, type and size needs under
    /// the unpack modes (`None`: the call is invalid and will say why).
    pub fn client_image_size(&self, dims: usize, format: u32, ty: u32, w: i32, h: i32, d: i32) -> Option<usize> {
        if w < 0 || h < 0 || d < 0 {
            return None;
        }
        cv::describe(Target::Any, &self.unpack_modes(dims), format, ty, w as usize, h as usize, d as usize).ok().map(|i| i.needed())
    }

    /// The bytes a client image written by glGetTexImage needs under the
    /// pack modes (`None`: invalid level or format; the call reports it).
    pub fn tex_image_pack_size(&mut self, target: u32, level: i32, format: u32, ty: u32) -> Option<usize> {
        let it = image_target(target, 1, false).or_else(|| image_target(target, 2, false)).or_else(|| image_target(target, 3, false))?;
        let lv = self.level_of(it, level)?;
        let [w, h, d] = lv.stored();
        let modes = if it.target == TexTarget::D3 { self.pixel_store.pack } else { self.pixel_store.pack.planar() };
        cv::describe(Target::Any, &modes, format, ty, w, h, d).ok().map(|i| i.needed())
    }

    /// The unpack modes of an image of `dims` dimensions (IMAGE_HEIGHT and
    /// SKIP_IMAGES apply to 3D images only).
    fn unpack_modes(&self, dims: usize) -> StoreModes {
        if dims == 3 {
            self.pixel_store.unpack
        } else {
            self.pixel_store.unpack.planar()
        }
    }

    /// The level `level` of the bound texture of `it`.
    fn level_of(&mut self, it: ImageTarget, level: i32) -> Option<Arc<Level>> {
        if !(0..MAX_LEVELS as i32).contains(&level) {
            return None;
        }
        if it.proxy {
            return self.textures.proxies[it.target.index()].faces[0][level as usize].clone();
        }
        self.bound_object(it.target).faces[it.face][level as usize].clone()
    }

    /// Records a texture image command in the list being compiled (copying
    /// the client data); true when it must not execute now.
    fn save_image(&mut self, op: ImageOp, dims: usize, target: u32, level: i32, size: [i32; 3], format: u32, ty: u32, data: Option<&[u8]>) -> bool {
        if self.lists.compiling.is_none() || self.lists.depth > 0 || self.lists.quiet > 0 {
            return false;
        }
        // Proxies are not compiled: they execute at once (§5.4).
        if matches!(target, GL_PROXY_TEXTURE_1D | GL_PROXY_TEXTURE_2D | GL_PROXY_TEXTURE_3D | GL_PROXY_TEXTURE_CUBE_MAP) {
            return false;
        }
        let modes = self.pixel_store.unpack;
        // The client's image is copied into the list: an allocation that fails
        // (a size no texture can have, say) is GL_OUT_OF_MEMORY, not an abort.
        if let Some(d) = data {
            if Vec::<u8>::new().try_reserve_exact(d.len()).is_err() {
                self.gl_error(GlError::OutOfMemory, &format!("glNewList: no memory for a {} byte image", d.len()));
                return true;
            }
        }
        let data = data.map(Arc::from);
        self.save(|| crate::dlist::Cmd::TexImage(Box::new(ImageCmd { op, dims, target, level, size, format, ty, data, modes })))
    }

    /// Runs a listed image command.
    pub(crate) fn run_image_cmd(&mut self, c: &ImageCmd) {
        let saved = std::mem::replace(&mut self.pixel_store.unpack, c.modes);
        let [w, h, d] = c.size;
        match c.op {
            ImageOp::Image { internal, border } => self.tex_image(c.dims, c.target, c.level, internal, w, h, d, border, c.format, c.ty, c.data.as_deref()),
            ImageOp::SubImage { offset } => self.tex_sub_image(c.dims, c.target, c.level, offset, w, h, d, c.format, c.ty, c.data.as_deref()),
            ImageOp::Copy { internal, x, y, border } => self.copy_tex_image(c.dims, c.target, c.level, internal, x, y, w, h, border),
            ImageOp::CopySub { offset, x, y } => self.copy_tex_sub_image(c.dims, c.target, c.level, offset, x, y, w, h),
        }
        self.pixel_store.unpack = saved;
    }

    /// The checks shared by glTexImage and glCopyTexImage: target, level,
    /// internal format, sizes and border. Returns the target, base format
    /// and bits, or records the error; `Ok(None)` for a proxy that fails.
    /// For glCopyTexImage (`copy`) the legacy component counts 1-4 are not
    /// internal formats (GL 1.5 section 3.8.2) and, as in Mesa, a bad one is
    /// GL_INVALID_ENUM, checked after the border.
    #[allow(clippy::type_complexity, clippy::too_many_arguments)]
    fn check_image(&mut self, dims: usize, target: u32, level: i32, internal: i32, size: [i32; 3], border: i32, name: &str, copy: bool) -> Result<(ImageTarget, BaseFormat, [u8; 7], bool), ()> {
        let Some(it) = image_target(target, dims, true) else {
            self.record_error_why(GlError::InvalidEnum, || format!("{name}: 0x{target:04x} is not a {dims}D texture target"));
            return Err(());
        };
        let max_levels = (it.target.max_size().trailing_zeros() + 1) as i32;
        if level < 0 || level >= max_levels {
            self.record_error_why(GlError::InvalidValue, || format!("{name}: level {level}"));
            return Err(());
        }
        if copy && !(0..=1).contains(&border) {
            self.record_error_why(GlError::InvalidValue, || format!("{name}: border {border}"));
            return Err(());
        }
        let format = if copy && (1..=4).contains(&internal) { None } else { internal_format(internal) };
        let Some((base, bits)) = format else {
            let e = if copy { GlError::InvalidEnum } else { GlError::InvalidValue };
            self.record_error_why(e, || format!("{name}: 0x{internal:04x} is not an internal format"));
            return Err(());
        };
        if base == BaseFormat::Depth && matches!(it.target, TexTarget::D3) {
            self.record_error_why(GlError::InvalidOperation, || format!("{name}: depth textures are 1D, 2D or cube maps"));
            return Err(());
        }
        if !(0..=1).contains(&border) {
            self.record_error_why(GlError::InvalidValue, || format!("{name}: border {border}"));
            return Err(());
        }
        let max = (it.target.max_size() >> level) as i64 + 2 * border as i64;
        let mut fits = true;
        for (k, &s) in size.iter().enumerate().take(dims) {
            if s < 0 || (s as i64) < 2 * border as i64 {
                self.record_error_why(GlError::InvalidValue, || format!("{name}: size {s} in dimension {k} with border {border}"));
                return Err(());
            }
            if s as i64 > max.max(1 + 2 * border as i64) {
                fits = false;
            }
        }
        if it.target == TexTarget::Cube && size[0] != size[1] {
            self.record_error_why(GlError::InvalidValue, || format!("{name}: cube map faces are square ({}x{})", size[0], size[1]));
            return Err(());
        }
        if !fits && !it.proxy {
            self.record_error_why(GlError::InvalidValue, || format!("{name}: {size:?} is larger than GL_MAX_TEXTURE_SIZE allows at level {level}"));
            return Err(());
        }
        Ok((it, base, bits, fits))
    }

    /// Installs a level (or for a proxy, its sizes) and regenerates mipmaps.
    fn install_level(&mut self, it: ImageTarget, level: i32, lv: Level) {
        if it.proxy {
            let mut lv = lv;
            lv.texels = Vec::new();
            self.textures.proxies[it.target.index()].faces[0][level as usize] = Some(Arc::new(lv));
            return;
        }
        self.release_texture_refs();
        let obj = self.bound_object(it.target);
        obj.faces[it.face][level as usize] = Some(Arc::new(lv));
        if obj.params.generate_mipmap && level == obj.params.base_level {
            generate_mipmaps(obj, it.face, level as usize);
        }
    }

    /// glTexImage1D/2D/3D (`dims`), with `data` the client bytes (None: NULL).
    #[allow(clippy::too_many_arguments)]
    pub fn tex_image(&mut self, dims: usize, target: u32, level: i32, internal: i32, w: i32, h: i32, d: i32, border: i32, format: u32, ty: u32, data: Option<&[u8]>) {
        let size = [w, if dims >= 2 { h } else { 1 }, if dims >= 3 { d } else { 1 }];
        if self.save_image(ImageOp::Image { internal, border }, dims, target, level, size, format, ty, data) {
            return;
        }
        if !self.outside() {
            return;
        }
        let name = ["glTexImage1D", "glTexImage2D", "glTexImage3D"][dims - 1];
        let Ok((it, base, bits, fits)) = self.check_image(dims, target, level, internal, size, border, name, false) else { return };
        let target = if base == BaseFormat::Depth { Target::Depth } else { Target::Color };
        let img = match cv::describe(target, &self.unpack_modes(dims), format, ty, size[0] as usize, size[1] as usize, size[2] as usize) {
            Ok(i) => i,
            Err((e, why)) => {
                self.record_error_why(e, || format!("{name}: {why}"));
                return;
            }
        };
        let b = border as u32;
        let inner = |s: i32| (s as u32).saturating_sub(2 * b);
        let mut lv = Level { size: [inner(size[0]), if dims >= 2 { inner(size[1]) } else { 1 }, if dims >= 3 { inner(size[2]) } else { 1 }], border: b, internal: internal as u32, base, bits, dims: dims as u8, texels: Vec::new(), prec: [8; 4], wide: Vec::new(), quads: Quads::default() };
        if it.proxy {
            if !fits {
                lv = Level { size: [0; 3], border: 0, internal: 0, base, bits: [0; 7], dims: dims as u8, texels: Vec::new(), prec: [8; 4], wide: Vec::new(), quads: Quads::default() };
            }
            self.install_level(it, level, lv);
            return;
        }
        let n = size.iter().take(dims).map(|&s| s as usize).product::<usize>();
        if let Some(src) = data {
            if src.len() < img.needed() {
                self.record_error_why(GlError::InvalidOperation, || format!("{name}: the data holds {} bytes, the image needs {}", src.len(), img.needed()));
                return;
            }
        }
        // The replaced level's storage when no queued draw reads it any more
        // (re-uploading a texture of one size then costs no allocation, page
        // faults or zeroing); else new storage.
        self.release_texture_refs();
        let old = self.bound_object(it.target).faces[it.face][level as usize].take();
        let mut texels = match old.map(Arc::try_unwrap) {
            Some(Ok(l)) if l.texels.len() == n => l.texels,
            _ => Vec::new(),
        };
        if texels.len() != n {
            if texels.try_reserve_exact(n).is_err() {
                self.record_error_why(GlError::OutOfMemory, || format!("{name}: {n} texels"));
                return;
            }
            texels.resize(n, 0u32);
        } else if data.is_none() {
            texels.fill(0);
        }
        if let Some(src) = data {
            lv.prec = storage_bits(internal, ty);
            lv.wide = unpack_into(&img, &self.pixel_store.unpack, &self.transfer(), src, base, bits, lv.prec, &mut texels);
        }
        lv.texels = texels;
        self.install_level(it, level, lv);
    }

    /// glTexSubImage1D/2D/3D.
    #[allow(clippy::too_many_arguments)]
    pub fn tex_sub_image(&mut self, dims: usize, target: u32, level: i32, offset: [i32; 3], w: i32, h: i32, d: i32, format: u32, ty: u32, data: Option<&[u8]>) {
        let size = [w, if dims >= 2 { h } else { 1 }, if dims >= 3 { d } else { 1 }];
        if self.save_image(ImageOp::SubImage { offset }, dims, target, level, size, format, ty, data) {
            return;
        }
        if !self.outside() {
            return;
        }
        let name = ["glTexSubImage1D", "glTexSubImage2D", "glTexSubImage3D"][dims - 1];
        let Some(it) = image_target(target, dims, false) else {
            self.record_error_why(GlError::InvalidEnum, || format!("{name}: 0x{target:04x} is not a {dims}D texture target"));
            return;
        };
        let Some(lv) = self.sub_region(it, level, offset, size, dims, name) else { return };
        let target = if lv.base == BaseFormat::Depth { Target::Depth } else { Target::Color };
        let img = match cv::describe(target, &self.unpack_modes(dims), format, ty, size[0] as usize, size[1] as usize, size[2] as usize) {
            Ok(i) => i,
            Err((e, why)) => {
                self.record_error_why(e, || format!("{name}: {why}"));
                return;
            }
        };
        let Some(src) = data else { return };
        if src.len() < img.needed() {
            self.record_error(GlError::InvalidOperation);
            return;
        }
        let n = size.iter().map(|&s| s as usize).product::<usize>();
        let mut block = vec![0u32; n];
        let wide = unpack_into(&img, &self.pixel_store.unpack, &self.transfer(), src, lv.base, lv.bits, lv.prec, &mut block);
        self.write_region(it, level, offset, size, block, &wide);
    }

    /// Checks a sub-image region of level `level` of `it` (§3.8.2) and returns the level.
    fn sub_region(&mut self, it: ImageTarget, level: i32, offset: [i32; 3], size: [i32; 3], dims: usize, name: &str) -> Option<Arc<Level>> {
        if !(0..MAX_LEVELS as i32).contains(&level) {
            self.record_error_why(GlError::InvalidValue, || format!("{name}: level {level}"));
            return None;
        }
        let Some(lv) = self.level_of(it, level) else {
            self.record_error_why(GlError::InvalidOperation, || format!("{name}: level {level} has no image"));
            return None;
        };
        let b = lv.border as i64;
        for k in 0..dims {
            let (o, s, full) = (offset[k] as i64, size[k] as i64, lv.size[k] as i64);
            if s < 0 || o < -b || o + s > full + b {
                self.record_error_why(GlError::InvalidValue, || format!("{name}: region {offset:?}+{size:?} outside the {:?} image", lv.size));
                return None;
            }
        }
        Some(lv)
    }

    /// Writes texels (already in the level's layout) into a region of a level.
    fn write_region(&mut self, it: ImageTarget, level: i32, offset: [i32; 3], size: [i32; 3], block: Vec<u32>, wide: &[[f32; 4]]) {
        self.release_texture_refs();
        let obj = self.bound_object(it.target);
        let Some(slot) = obj.faces[it.face][level as usize].as_mut() else { return };
        // A region that is the whole (borderless) image replaces the texels:
        // no copy of the old ones even while a queued draw still reads them.
        let whole = slot.border == 0 && offset == [0, 0, 0] && (0..3).all(|k| size[k] as usize == slot.stored()[k]) && block.len() == slot.texels.len();
        if whole && Arc::strong_count(slot) > 1 {
            let mut lv = Level::clone_header(slot);
            if !slot.wide.is_empty() {
                lv.wide = if wide.len() == block.len() { wide.to_vec() } else { block.iter().map(|t| t.to_le_bytes().map(|c| c as f32 / 255.0)).collect() };
            }
            lv.texels = block;
            *slot = Arc::new(lv);
            if obj.params.generate_mipmap && level == obj.params.base_level {
                generate_mipmaps(obj, it.face, level as usize);
            }
            return;
        }
        let lv = Arc::make_mut(slot);
        lv.quads.clear();
        let st = lv.stored();
        let b = lv.border as i32;
        let (w, h, d) = (size[0] as usize, size[1] as usize, size[2] as usize);
        for z in 0..d {
            for y in 0..h {
                let dst = ((offset[2] + b * (lv.dims >= 3) as i32) as usize + z) * st[0] * st[1] + ((offset[1] + b * (lv.dims >= 2) as i32) as usize + y) * st[0] + (offset[0] + b) as usize;
                let src = (z * h + y) * w;
                if let (Some(d), Some(s)) = (lv.texels.get_mut(dst..dst + w), block.get(src..src + w)) {
                    d.copy_from_slice(s);
                }
                if !lv.wide.is_empty() {
                    for x in 0..w {
                        let v = wide.get(src + x).copied().unwrap_or_else(|| block.get(src + x).map_or([0.0; 4], |t| t.to_le_bytes().map(|c| c as f32 / 255.0)));
                        if let Some(d) = lv.wide.get_mut(dst + x) {
                            *d = v;
                        }
                    }
                }
            }
        }
        if obj.params.generate_mipmap && level == obj.params.base_level {
            generate_mipmaps(obj, it.face, level as usize);
        }
    }

    /// The framebuffer rectangle (x, y, w, h) as texels of `base` (colour,
    /// or depth for depth formats); outside the window texels are 0.
    fn read_framebuffer(&mut self, x: i32, y: i32, w: usize, h: usize, base: BaseFormat, bits: u8) -> Option<Vec<u32>> {
        let mut out = Vec::new();
        out.try_reserve_exact(w * h).ok()?;
        out.resize(w * h, 0);
        self.fb_sync();
        // The pixel transfer applies as to glCopyPixels (§3.8.2).
        let tr = cv::Transfer::new(&self.st.g.pixel.transfer, &self.pixel_maps);
        let fb = &self.fb;
        for row in 0..h {
            let wy = y as i64 + row as i64;
            if wy < 0 || wy >= fb.height as i64 {
                continue;
            }
            for col in 0..w {
                let wx = x as i64 + col as i64;
                if wx < 0 || wx >= fb.width as i64 {
                    continue;
                }
                let i = wy as usize * fb.width as usize + wx as usize;
                out[row * w + col] = if base == BaseFormat::Depth {
                    let d = fb.depth.get(i).map_or(0.0, |&d| (d as f64 / fb.depth_max.max(1) as f64) as f32);
                    quantize_depth(if tr.depth_identity() { d } else { tr.depth(d) }, bits)
                } else {
                    let c = fb.color[i] | !fb.format_mask() & 0xff00_0000;
                    to_base(base, if tr.is_identity() { c } else { tr.rgba8(c) })
                };
            }
        }
        Some(out)
    }

    /// glCopyTexImage1D/2D.
    #[allow(clippy::too_many_arguments)]
    pub fn copy_tex_image(&mut self, dims: usize, target: u32, level: i32, internal: i32, x: i32, y: i32, w: i32, h: i32, border: i32) {
        let h = if dims >= 2 { h } else { 1 };
        if self.save(|| crate::dlist::Cmd::TexImage(Box::new(ImageCmd { op: ImageOp::Copy { internal, x, y, border }, dims, target, level, size: [w, h, 1], format: 0, ty: 0, data: None, modes: StoreModes::default() }))) {
            return;
        }
        if !self.outside() {
            return;
        }
        let name = ["glCopyTexImage1D", "glCopyTexImage2D"][dims - 1];
        if matches!(target, GL_PROXY_TEXTURE_1D | GL_PROXY_TEXTURE_2D | GL_PROXY_TEXTURE_CUBE_MAP) {
            self.record_error(GlError::InvalidEnum);
            return;
        }
        let Ok((it, base, bits, _)) = self.check_image(dims, target, level, internal, [w, h, 1], border, name, true) else { return };
        if base == BaseFormat::Depth && !self.fb.has_depth() {
            self.record_error_why(GlError::InvalidOperation, || format!("{name}: no depth buffer"));
            return;
        }
        let Some(texels) = self.read_framebuffer(x, y, w as usize, h as usize, base, bits[6]) else {
            self.record_error(GlError::OutOfMemory);
            return;
        };
        let b = border as u32;
        let inner = |s: i32| (s as u32).saturating_sub(2 * b);
        let lv = Level { size: [inner(w), if dims >= 2 { inner(h) } else { 1 }, 1], border: b, internal: internal as u32, base, bits, dims: dims as u8, texels, prec: [8; 4], wide: Vec::new(), quads: Quads::default() };
        self.install_level(it, level, lv);
    }

    /// glCopyTexSubImage1D/2D/3D.
    #[allow(clippy::too_many_arguments)]
    pub fn copy_tex_sub_image(&mut self, dims: usize, target: u32, level: i32, offset: [i32; 3], x: i32, y: i32, w: i32, h: i32) {
        let h = if dims >= 2 { h } else { 1 };
        if self.save(|| crate::dlist::Cmd::TexImage(Box::new(ImageCmd { op: ImageOp::CopySub { offset, x, y }, dims, target, level, size: [w, h, 1], format: 0, ty: 0, data: None, modes: StoreModes::default() }))) {
            return;
        }
        if !self.outside() {
            return;
        }
        let name = ["glCopyTexSubImage1D", "glCopyTexSubImage2D", "glCopyTexSubImage3D"][dims - 1];
        let Some(it) = image_target(target, dims, false) else {
            self.record_error_why(GlError::InvalidEnum, || format!("{name}: 0x{target:04x}"));
            return;
        };
        // The region is w x h x 1 at the offsets (one slice of a 3D texture).
        let Some(lv) = self.sub_region(it, level, offset, [w, h, 1], dims.min(2), name) else { return };
        if dims == 3 {
            let b = lv.border as i32;
            if offset[2] < -b || offset[2] >= lv.size[2] as i32 + b {
                self.record_error(GlError::InvalidValue);
                return;
            }
        }
        if lv.base == BaseFormat::Depth && !self.fb.has_depth() {
            self.record_error(GlError::InvalidOperation);
            return;
        }
        let Some(texels) = self.read_framebuffer(x, y, w as usize, h as usize, lv.base, lv.bits[6]) else {
            self.record_error(GlError::OutOfMemory);
            return;
        };
        self.write_region(it, level, offset, [w, h, 1], texels, &[]);
    }

    /// glGetTexImage into `out` (which holds [`Context::tex_image_pack_size`] bytes).
    pub fn get_tex_image(&mut self, target: u32, level: i32, format: u32, ty: u32, out: &mut [u8]) {
        if !self.outside() {
            return;
        }
        let Some(it) = image_target(target, 1, false).or_else(|| image_target(target, 2, false)).or_else(|| image_target(target, 3, false)) else {
            self.record_error_why(GlError::InvalidEnum, || format!("glGetTexImage: 0x{target:04x}"));
            return;
        };
        if !(0..MAX_LEVELS as i32).contains(&level) {
            self.record_error(GlError::InvalidValue);
            return;
        }
        let Some(lv) = self.level_of(it, level) else {
            // No image to return, but the format and type are checked all the same (as Mesa).
            if let Err((e, why)) = cv::describe(Target::Any, &self.pixel_store.pack, format, ty, 0, 0, 0) {
                self.record_error_why(e, || format!("glGetTexImage: {why}"));
            }
            return;
        };
        let [w, h, d] = lv.stored();
        let target = if lv.base == BaseFormat::Depth { Target::Depth } else { Target::Color };
        let modes = if it.target == TexTarget::D3 { self.pixel_store.pack } else { self.pixel_store.pack.planar() };
        let img = match cv::describe(target, &modes, format, ty, w, h, d) {
            Ok(i) => i,
            Err((e, why)) => {
                self.record_error_why(e, || format!("glGetTexImage: {why}"));
                return;
            }
        };
        if format == GL_COLOR_INDEX {
            self.record_error(GlError::InvalidOperation);
            return;
        }
        if out.len() < img.needed() {
            self.record_error(GlError::InvalidOperation);
            return;
        }
        if lv.base == BaseFormat::Depth {
            let v: Vec<f32> = lv.texels.iter().map(|&t| f32::from_bits(t)).collect();
            cv::pack_depth(&img, &self.pixel_store.pack, &v, out);
            return;
        }
        // Components of the base format (table 6.1): L and I as R, the rest 0 and A 1.
        let prec = lv.prec;
        let v: Vec<[f32; 4]> = lv
            .texels
            .iter()
            .enumerate()
            .map(|(i, &t)| {
                let bytes = t.to_le_bytes();
                let [r, g, b, a] = match lv.wide.get(i) {
                    Some(w) => *w,
                    // Into 8 bits, narrow channels widen by bit replication (Mesa).
                    None if ty == GL_UNSIGNED_BYTE => bytes.map(|c| c as f32 / 255.0),
                    // Narrow channels hold their bits at the top (bit replication).
                    None => std::array::from_fn(|k| {
                        let p = prec[k].min(8) as u32;
                        (bytes[k] >> (8 - p)) as f32 / ((1u32 << p) - 1) as f32
                    }),
                };
                match lv.base {
                    BaseFormat::Alpha => [0.0, 0.0, 0.0, a],
                    BaseFormat::Luminance => [r, 0.0, 0.0, 1.0],
                    BaseFormat::LuminanceAlpha => [r, 0.0, 0.0, a],
                    BaseFormat::Intensity => [r, 0.0, 0.0, 1.0],
                    BaseFormat::Rgb => [r, g, b, 1.0],
                    _ => [r, g, b, a],
                }
            })
            .collect();
        cv::pack_rgba(&img, &self.pixel_store.pack, &v, Luminance::Red, out);
    }

    /// glGetTexLevelParameter{i,f}v.
    pub fn get_tex_level_parameter(&mut self, target: u32, level: i32, pname: u32) -> Option<f32> {
        if !self.outside() {
            return None;
        }
        let Some(it) = image_target(target, 1, true).or_else(|| image_target(target, 2, true)).or_else(|| image_target(target, 3, true)) else {
            self.record_error_why(GlError::InvalidEnum, || format!("glGetTexLevelParameter: 0x{target:04x}"));
            return None;
        };
        let max_levels = (it.target.max_size().trailing_zeros() + 1) as i32;
        if level < 0 || level >= max_levels {
            self.record_error_why(GlError::InvalidValue, || format!("glGetTexLevelParameter: level {level}"));
            return None;
        }
        let lv = self.level_of(it, level);
        let bits = |i: usize| lv.as_ref().map_or(0.0, |l| l.bits[i] as f32);
        Some(match pname {
            GL_TEXTURE_WIDTH => lv.as_ref().map_or(0.0, |l| (l.size[0] + 2 * l.border) as f32),
            GL_TEXTURE_HEIGHT => lv.as_ref().map_or(0.0, |l| if l.dims >= 2 { (l.size[1] + 2 * l.border) as f32 } else { 1.0 }),
            GL_TEXTURE_DEPTH => lv.as_ref().map_or(0.0, |l| if l.dims >= 3 { (l.size[2] + 2 * l.border) as f32 } else { 1.0 }),
            GL_TEXTURE_BORDER => lv.as_ref().map_or(0.0, |l| l.border as f32),
            // The initial internal format is 1 (a level without an image).
            GL_TEXTURE_INTERNAL_FORMAT => lv.as_ref().map_or(1.0, |l| l.internal as f32),
            GL_TEXTURE_RED_SIZE => bits(0),
            GL_TEXTURE_GREEN_SIZE => bits(1),
            GL_TEXTURE_BLUE_SIZE => bits(2),
            GL_TEXTURE_ALPHA_SIZE => bits(3),
            GL_TEXTURE_LUMINANCE_SIZE => bits(4),
            GL_TEXTURE_INTENSITY_SIZE => bits(5),
            GL_TEXTURE_DEPTH_SIZE => bits(6),
            GL_TEXTURE_COMPRESSED => 0.0,
            GL_TEXTURE_COMPRESSED_IMAGE_SIZE => {
                self.record_error_why(GlError::InvalidOperation, || "glGetTexLevelParameter: the image is not compressed".into());
                return None;
            }
            _ => {
                self.record_error_why(GlError::InvalidEnum, || format!("glGetTexLevelParameter: 0x{pname:04x}"));
                return None;
            }
        })
    }
}

/// The bits Mesa stores R, G, B and A with for internal format `internal`
/// and client type `ty` (measured with glGetTexImage as GL_FLOAT: the
/// narrow sized formats keep their bits, and the unsized RGB/RGBA formats
/// take the precision of a packed or 16-bit source).
fn storage_bits(internal: i32, ty: u32) -> [u8; 4] {
    // The legacy counts 3 and 4 store 8 bits whatever the source (measured).
    let unsized_rgb = matches!(internal as u32, GL_RGB | GL_RGBA);
    match internal as u32 {
        GL_R3_G3_B2 => [3, 3, 2, 8],
        GL_RGBA4 => [4, 4, 4, 4],
        GL_RGB5_A1 => [5, 5, 5, 1],
        GL_RGB10_A2 => [10, 10, 10, 2],
        GL_RGBA16 => [16; 4],
        _ if unsized_rgb => match ty {
            GL_UNSIGNED_BYTE_3_3_2 if internal as u32 == GL_RGB => [3, 3, 2, 8],
            GL_UNSIGNED_SHORT_5_5_5_1 => [5, 5, 5, 1],
            GL_UNSIGNED_INT_2_10_10_10_REV => [10, 10, 10, 2],
            GL_UNSIGNED_SHORT if internal as u32 == GL_RGBA => [16; 4],
            _ => [8; 4],
        },
        _ => [8; 4],
    }
}

/// Unpacks a client image into texels of `base` (depth quantized to
/// `bits[6]`; colour to the storage bits `prec`). Returns the exact values
/// when a channel is stored with more than 8 bits, else nothing.
fn unpack_into(img: &ClientImage, modes: &StoreModes, tr: &cv::Transfer, src: &[u8], base: BaseFormat, bits: [u8; 7], prec: [u8; 4], out: &mut [u32]) -> Vec<[f32; 4]> {
    if base == BaseFormat::Depth {
        let mut d = vec![0f32; out.len()];
        cv::unpack_depth_with(img, modes, tr, src, &mut d);
        for (o, v) in out.iter_mut().zip(d) {
            *o = quantize_depth(v, bits[6]);
        }
        return Vec::new();
    }
    if prec == [8; 4] {
        cv::unpack_rgba8_with(img, modes, tr, src, out);
        if base != BaseFormat::Rgba {
            for t in out.iter_mut() {
                *t = to_base(base, *t);
            }
        }
        return Vec::new();
    }
    // Quantize from floats to the storage bits, as Mesa converts.
    let mut f = vec![[0f32; 4]; out.len()];
    cv::unpack_rgba_with(img, modes, tr, src, &mut f);
    for v in f.iter_mut() {
        for k in 0..4 {
            let max = ((1u32 << prec[k]) - 1) as f32;
            v[k] = (v[k].clamp(0.0, 1.0) * max).round() / max;
        }
    }
    for (o, v) in out.iter_mut().zip(&f) {
        let q: [u8; 4] = std::array::from_fn(|k| if prec[k] < 8 { widen((v[k] * ((1u32 << prec[k]) - 1) as f32).round() as u32, prec[k] as u32) } else { crate::framebuffer::round255(v[k] * 255.0) });
        *o = to_base(base, u32::from_le_bytes(q));
    }
    if prec.iter().any(|&p| p > 8) {
        f
    } else {
        Vec::new()
    }
}

/// A `bits`-bit value widened to 8 bits by bit replication.
fn widen(q: u32, bits: u32) -> u8 {
    let mut out = 0u32;
    let mut shift = 8i32 - bits as i32;
    while shift > -(bits as i32) {
        out |= if shift >= 0 { q << shift } else { q >> -shift };
        shift -= bits as i32;
    }
    (out & 0xff) as u8
}


/// GL_GENERATE_MIPMAP: levels below `base` of face `face` by 2x2 (2x2x2)
/// box filtering, down to 1x1 (SGIS_generate_mipmap; borders are dropped).
fn generate_mipmaps(obj: &mut TexObject, face: usize, base: usize) {
    let Some(b) = obj.faces[face][base].clone() else { return };
    let mut prev = b;
    let dims = prev.dims as usize;
    let mut l = base + 1;
    while l < MAX_LEVELS && prev.size.iter().take(dims).any(|&s| s > 1) {
        let ps = prev.stored();
        let pb = prev.border as usize;
        let size: [u32; 3] = std::array::from_fn(|k| if k < dims { (prev.size[k] / 2).max(1) } else { 1 });
        let (w, h, d) = (size[0] as usize, size[1] as usize, size[2] as usize);
        let mut texels = Vec::with_capacity(w * h * d);
        let depth = prev.base == BaseFormat::Depth;
        for z in 0..d {
            for y in 0..h {
                for x in 0..w {
                    let mut acc = [0f32; 4];
                    let mut n = 0.0;
                    for dz in 0..(if dims >= 3 && prev.size[2] > 1 { 2 } else { 1 }) {
                        for dy in 0..(if dims >= 2 && prev.size[1] > 1 { 2 } else { 1 }) {
                            for dx in 0..(if prev.size[0] > 1 { 2 } else { 1 }) {
                                let (sx, sy, sz) = (x * 2 + dx + pb, y * 2 + dy + if dims >= 2 { pb } else { 0 }, z * 2 + dz + if dims >= 3 { pb } else { 0 });
                                let t = prev.texels.get(sz * ps[0] * ps[1] + sy * ps[0] + sx).copied().unwrap_or(0);
                                if depth {
                                    acc[0] += f32::from_bits(t);
                                } else {
                                    for (a, c) in acc.iter_mut().zip(t.to_le_bytes()) {
                                        *a += c as f32;
                                    }
                                }
                                n += 1.0;
                            }
                        }
                    }
                    texels.push(if depth { (acc[0] / n).to_bits() } else { u32::from_le_bytes(acc.map(|a| crate::framebuffer::round255(a / n))) });
                }
            }
        }
        let lv = Arc::new(Level { size, border: 0, internal: prev.internal, base: prev.base, bits: prev.bits, dims: prev.dims, texels, prec: [8; 4], wide: Vec::new(), quads: Quads::default() });
        obj.faces[face][l] = Some(lv.clone());
        prev = lv;
        l += 1;
    }
}
