//! Mipmap building and image scaling: `gluScaleImage`,
//! `gluBuild{1,2,3}DMipmaps` and `gluBuild{1,2,3}DMipmapLevels`.
//!
//! Written from the GLU 1.3 specification and from the behaviour of Mesa's
//! GLU (libglu1-mesa 9.0) as measured by `capi-tests/glu_mipmaps.c`:
//!
//! - a dimension that is not a power of two is first rescaled to the nearest
//!   power of two (ties upwards: 3 → 4, 12 → 16, 513 → 512), and while a
//!   proxy texture of that size (at level 1, halved) is refused, every
//!   dimension above 1 is halved;
//! - the client image is read with the unpack modes; the levels are uploaded
//!   tightly packed (alignment 1), and the unpack modes are restored;
//! - levels are box-filtered halvings, computed in the client type (8- and
//!   16-bit integers: four texels round `(sum + 2) / 4`, a pair along a
//!   dimension of 1 truncates `sum / 2`; floats average exactly; packed types
//!   average their fields as fractions); a dimension of 1 stays 1;
//! - the 2D rescale is an area-weighted box filter that truncates; the 1D
//!   rescale and gluScaleImage work on 16-bit fractions (`v * 257` in,
//!   `u >> 8` out for bytes), a box as wide as the scale factor when
//!   shrinking, one texel wide (a linear interpolation) when growing;
//!
//! Not matched (see capi-tests/glu_mipmaps.c): Mesa's 3D filters, its
//! handling of SWAP_BYTES and ROW_LENGTH past level 0, the rounding of
//! packed types' halved levels and of 32-bit integer pairs, and the 1D
//! rescale's and halving's rounding (one level in places; 1D levels are
//! halved here on 16-bit fractions). Mesa bugs not reproduced: a
//! rescale that keeps the height leaves the last row unwritten.
//! - the `*MipmapLevels` calls do not rescale: a dimension that is not a
//!   power of two halves by `floor(n / 2)`, averaging the last pixel pairs
//!   that exist.
//!
//! Everything runs on the context through its own methods; the unpack
//! modes are saved and restored around the texture uploads.

use crate::enums::*;
use crate::pixels::{describe, StoreModes, Target};
use crate::Context;

/// `GLU_INVALID_ENUM`.
pub const GLU_INVALID_ENUM: i32 = 100900;
/// `GLU_INVALID_VALUE`.
pub const GLU_INVALID_VALUE: i32 = 100901;
/// `GLU_INVALID_OPERATION`.
pub const GLU_INVALID_OPERATION: i32 = 100904;
/// `GLU_OUT_OF_MEMORY`.
pub const GLU_OUT_OF_MEMORY: i32 = super::GLU_OUT_OF_MEMORY as i32;

/// Room for `n` component values, or `GLU_OUT_OF_MEMORY` (the calls return
/// it, as Mesa's GLU does when its malloc fails, instead of aborting).
fn values(n: Option<usize>) -> Result<Vec<f64>, i32> {
    let mut v = Vec::new();
    n.and_then(|n| v.try_reserve_exact(n).ok()).ok_or(GLU_OUT_OF_MEMORY)?;
    Ok(v)
}

/// Room for `n` components of `w` x `h` x `d` pixels.
fn room(w: usize, h: usize, d: usize, n: usize) -> Option<usize> {
    w.checked_mul(h)?.checked_mul(d)?.checked_mul(n)
}

/// How one component is stored in client memory.
#[derive(Clone, Copy, PartialEq, Debug)]
enum Elem {
    U8,
    I8,
    U16,
    I16,
    U32,
    I32,
    F32,
    /// A packed type: its size in bytes and, per component in format
    /// order, the (shift, bits) of its field.
    Packed(usize, &'static [(u32, u32)]),
}

impl Elem {
    fn of(ty: u32) -> Option<Elem> {
        use Elem::*;
        Some(match ty {
            GL_UNSIGNED_BYTE => U8,
            GL_BYTE => I8,
            GL_UNSIGNED_SHORT => U16,
            GL_SHORT => I16,
            GL_UNSIGNED_INT => U32,
            GL_INT => I32,
            GL_FLOAT => F32,
            GL_UNSIGNED_BYTE_3_3_2 => Packed(1, &[(5, 3), (2, 3), (0, 2)]),
            GL_UNSIGNED_BYTE_2_3_3_REV => Packed(1, &[(0, 3), (3, 3), (6, 2)]),
            GL_UNSIGNED_SHORT_5_6_5 => Packed(2, &[(11, 5), (5, 6), (0, 5)]),
            GL_UNSIGNED_SHORT_5_6_5_REV => Packed(2, &[(0, 5), (5, 6), (11, 5)]),
            GL_UNSIGNED_SHORT_4_4_4_4 => Packed(2, &[(12, 4), (8, 4), (4, 4), (0, 4)]),
            GL_UNSIGNED_SHORT_4_4_4_4_REV => Packed(2, &[(0, 4), (4, 4), (8, 4), (12, 4)]),
            GL_UNSIGNED_SHORT_5_5_5_1 => Packed(2, &[(11, 5), (6, 5), (1, 5), (0, 1)]),
            GL_UNSIGNED_SHORT_1_5_5_5_REV => Packed(2, &[(0, 5), (5, 5), (10, 5), (15, 1)]),
            GL_UNSIGNED_INT_8_8_8_8 => Packed(4, &[(24, 8), (16, 8), (8, 8), (0, 8)]),
            GL_UNSIGNED_INT_8_8_8_8_REV => Packed(4, &[(0, 8), (8, 8), (16, 8), (24, 8)]),
            GL_UNSIGNED_INT_10_10_10_2 => Packed(4, &[(22, 10), (12, 10), (2, 10), (0, 2)]),
            GL_UNSIGNED_INT_2_10_10_10_REV => Packed(4, &[(0, 10), (10, 10), (20, 10), (30, 2)]),
            _ => return None,
        })
    }

    /// Bytes of one element (of a whole pixel for packed types).
    fn size(self) -> usize {
        match self {
            Elem::U8 | Elem::I8 => 1,
            Elem::U16 | Elem::I16 => 2,
            Elem::U32 | Elem::I32 | Elem::F32 => 4,
            Elem::Packed(n, _) => n,
        }
    }
}

/// Components of a pixel of `format`, `None` for an unknown format.
fn components(format: u32) -> Option<usize> {
    Some(match format {
        GL_COLOR_INDEX | GL_STENCIL_INDEX | GL_DEPTH_COMPONENT | GL_RED | GL_GREEN | GL_BLUE | GL_ALPHA | GL_LUMINANCE => 1,
        GL_LUMINANCE_ALPHA => 2,
        GL_RGB | GL_BGR => 3,
        GL_RGBA | GL_BGRA => 4,
        _ => return None,
    })
}

/// Whether packed type `ty` (if packed) fits `format`.
fn packed_fits(format: u32, ty: u32) -> bool {
    match Elem::of(ty) {
        Some(Elem::Packed(_, f)) if f.len() == 3 => format == GL_RGB,
        Some(Elem::Packed(_, _)) => matches!(format, GL_RGBA | GL_BGRA),
        _ => true,
    }
}

fn legal_type(ty: u32) -> bool {
    ty == GL_BITMAP || Elem::of(ty).is_some()
}

/// Mesa's argument check of the mipmap calls (before the sizes).
fn check_mipmap_args(format: u32, ty: u32) -> i32 {
    if components(format).is_none() || !legal_type(ty) || format == GL_STENCIL_INDEX {
        return GLU_INVALID_ENUM;
    }
    if !packed_fits(format, ty) {
        return GLU_INVALID_OPERATION;
    }
    0
}

/// An image as component values: integers as their stored value, floats
/// as they are, packed fields as fractions of their maximum.
#[derive(Clone, Debug)]
struct Image {
    w: usize,
    h: usize,
    d: usize,
    n: usize,
    v: Vec<f64>,
}

impl Image {
    fn at(&self, x: usize, y: usize, z: usize, c: usize) -> f64 {
        self.v[((z * self.h + y) * self.w + x) * self.n + c]
    }
}

/// Reads element `i` bytes at `p` with optional byte swapping.
fn read_uint(data: &[u8], p: usize, size: usize, swap: bool) -> u32 {
    let mut b = [0u8; 4];
    b[..size].copy_from_slice(&data[p..p + size]);
    if swap {
        b[..size].reverse();
    }
    match size {
        1 => b[0] as u32,
        2 => u16::from_ne_bytes([b[0], b[1]]) as u32,
        _ => u32::from_ne_bytes(b),
    }
}

/// Reads a client image of `format` / `ty` under `modes`.
#[allow(clippy::too_many_arguments)]
fn read_image(modes: &StoreModes, format: u32, ty: u32, w: usize, h: usize, d: usize, data: &[u8]) -> Result<Image, i32> {
    let (Some(elem), Some(n)) = (Elem::of(ty), components(format)) else { return Err(GLU_INVALID_ENUM) };
    let layout = describe(Target::Any, modes, format, ty, w, h, d).map_err(|_| GLU_INVALID_VALUE)?;
    if data.len() < layout.needed() {
        return Err(GLU_INVALID_VALUE);
    }
    let swap = modes.swap_bytes;
    let mut v = values(room(w, h, d, n))?;
    for z in 0..d {
        for y in 0..h {
            let row = layout.row_offset(y, z);
            for x in 0..w {
                let p = row + x * layout.pixel;
                match elem {
                    Elem::Packed(size, fields) => {
                        let bits = read_uint(data, p, size, swap);
                        for &(shift, nb) in fields {
                            let max = (1u32 << nb) - 1;
                            v.push(((bits >> shift) & max) as f64 / max as f64);
                        }
                    }
                    _ => {
                        let s = elem.size();
                        for c in 0..n {
                            let u = read_uint(data, p + c * s, s, swap);
                            v.push(match elem {
                                Elem::U8 | Elem::U16 | Elem::U32 => u as f64,
                                Elem::I8 => u as u8 as i8 as f64,
                                Elem::I16 => u as u16 as i16 as f64,
                                Elem::I32 => u as i32 as f64,
                                _ => f32::from_bits(u) as f64,
                            });
                        }
                    }
                }
            }
        }
    }
    Ok(Image { w, h, d, n, v })
}

/// Stores a component value back as an element (tightly packed, native
/// byte order) or, for a packed type, a whole pixel.
fn write_image(img: &Image, ty: u32) -> Result<Vec<u8>, i32> {
    let elem = Elem::of(ty).expect("checked type");
    let mut out = Vec::new();
    out.try_reserve_exact(img.v.len() * 4).map_err(|_| GLU_OUT_OF_MEMORY)?;
    match elem {
        Elem::Packed(size, fields) => {
            for px in img.v.chunks(img.n) {
                let mut bits = 0u32;
                for (&(shift, nb), &f) in fields.iter().zip(px) {
                    let max = (1u32 << nb) - 1;
                    let q = (f.clamp(0.0, 1.0) * max as f64 + 0.5) as u32;
                    bits |= q.min(max) << shift;
                }
                out.extend_from_slice(&bits.to_ne_bytes()[..size]);
            }
        }
        _ => {
            for &x in &img.v {
                match elem {
                    Elem::U8 => out.push(x as u8),
                    Elem::I8 => out.push(x as i8 as u8),
                    Elem::U16 => out.extend_from_slice(&(x as u16).to_ne_bytes()),
                    Elem::I16 => out.extend_from_slice(&(x as i16).to_ne_bytes()),
                    Elem::U32 => out.extend_from_slice(&(x as u32).to_ne_bytes()),
                    Elem::I32 => out.extend_from_slice(&(x as i32).to_ne_bytes()),
                    _ => out.extend_from_slice(&(x as f32).to_ne_bytes()),
                }
            }
        }
    }
    Ok(out)
}

/// The average of `vals` as the client type stores it (as Mesa's GLU
/// computes it: pairs truncate, four round half up, 32-bit pairs wrap).
fn average(elem: Elem, vals: &[f64]) -> f64 {
    let n = vals.len();
    let k = n as f64;
    match elem {
        Elem::U8 | Elem::I8 | Elem::U16 | Elem::I16 => {
            let s: i64 = vals.iter().map(|&v| v as i64).sum();
            match n {
                4 => ((s + 2) / 4) as f64,
                _ => (s / n as i64) as f64,
            }
        }
        Elem::U32 if n == 2 => ((vals[0] as u32).wrapping_add(vals[1] as u32) / 2) as f64,
        Elem::I32 if n == 2 => ((vals[0] as i32).wrapping_add(vals[1] as i32) / 2) as f64,
        Elem::U32 | Elem::I32 => {
            let s: f64 = vals.iter().sum();
            (s / k + 0.5).floor()
        }
        Elem::F32 => {
            let s: f32 = vals.iter().map(|&v| v as f32).sum();
            (s / k as f32) as f64
        }
        Elem::Packed(..) => {
            // Fractions of the field maximum: a tie rounds up when stored.
            let s: f64 = vals.iter().sum();
            s / k + 1e-7
        }
    }
}

/// The next level: every dimension above 1 halved (rounding down), each
/// texel the average of the 2, 4 or 8 texels it covers.
fn halve(img: &Image, elem: Elem) -> Result<Image, i32> {
    let nw = (img.w / 2).max(1);
    let nh = (img.h / 2).max(1);
    let nd = (img.d / 2).max(1);
    let xs: &[usize] = if img.w > 1 { &[0, 1] } else { &[0] };
    let ys: &[usize] = if img.h > 1 { &[0, 1] } else { &[0] };
    let zs: &[usize] = if img.d > 1 { &[0, 1] } else { &[0] };
    let mut v = values(room(nw, nh, nd, img.n))?;
    let mut vals = Vec::with_capacity(8);
    for z in 0..nd {
        for y in 0..nh {
            for x in 0..nw {
                for c in 0..img.n {
                    vals.clear();
                    for &dz in zs {
                        for &dy in ys {
                            for &dx in xs {
                                let sx = if img.w > 1 { 2 * x + dx } else { 0 };
                                let sy = if img.h > 1 { 2 * y + dy } else { 0 };
                                let sz = if img.d > 1 { 2 * z + dz } else { 0 };
                                vals.push(img.at(sx, sy, sz, c));
                            }
                        }
                    }
                    v.push(average(elem, &vals));
                }
            }
        }
    }
    Ok(Image { w: nw, h: nh, d: nd, n: img.n, v })
}

/// The box filter that rescales a non-power-of-two image for the mipmap
/// calls: each output texel averages the source area it covers
/// (fractional coverage at the edges), in single precision.
fn rescale_box(img: &Image, elem: Elem, nw: usize, nh: usize, nd: usize) -> Result<Image, i32> {
    if nw * 2 == img.w && nh * 2 == img.h && nd == img.d && nd == 1 {
        return halve(img, elem);
    }
    let cx = img.w as f32 / nw as f32;
    let cy = img.h as f32 / nh as f32;
    let cz = img.d as f32 / nd as f32;
    let spans = |n_out: usize, conv: f32, n_in: usize| -> Vec<Vec<(usize, f32)>> {
        (0..n_out)
            .map(|i| {
                let lo = i as f32 * conv;
                let hi = ((i + 1) as f32 * conv).min(n_in as f32);
                let mut s = Vec::new();
                let mut p = lo.floor() as usize;
                while (p as f32) < hi && p < n_in {
                    let a = lo.max(p as f32);
                    let b = hi.min((p + 1) as f32);
                    if b > a {
                        s.push((p, b - a));
                    }
                    p += 1;
                }
                s
            })
            .collect()
    };
    let sx = spans(nw, cx, img.w);
    let sy = spans(nh, cy, img.h);
    let sz = spans(nd, cz, img.d);
    let area = cx * cy * cz;
    let mut v = values(room(nw, nh, nd, img.n))?;
    for z in &sz {
        for y in &sy {
            for x in &sx {
                for c in 0..img.n {
                    let mut t = 0f32;
                    for &(pz, wz) in z {
                        for &(py, wy) in y {
                            for &(px, wx) in x {
                                t += img.at(px, py, pz, c) as f32 * wx * wy * wz;
                            }
                        }
                    }
                    let r = t / area;
                    v.push(match elem {
                        Elem::F32 | Elem::Packed(..) => r as f64,
                        _ => r.trunc() as f64,
                    });
                }
            }
        }
    }
    Ok(Image { w: nw, h: nh, d: nd, n: img.n, v })
}

/// The power of two nearest `n` (ties upwards).
fn nearest_power(n: usize) -> usize {
    let mut p = 1;
    while p * 2 <= n {
        p *= 2;
    }
    if n * 2 >= p * 3 {
        p * 2
    } else {
        p
    }
}

/// floor(log2(n)) for n >= 1.
fn log2(n: usize) -> i32 {
    (usize::BITS - 1 - n.leading_zeros()) as i32
}

/// The proxy target of a texture target, for the size check.
fn proxy_of(dims: usize, target: u32) -> u32 {
    match (dims, target) {
        (1, _) => GL_PROXY_TEXTURE_1D,
        (3, _) => GL_PROXY_TEXTURE_3D,
        (_, GL_TEXTURE_CUBE_MAP_POSITIVE_X..=GL_TEXTURE_CUBE_MAP_NEGATIVE_Z) => GL_PROXY_TEXTURE_CUBE_MAP,
        _ => GL_PROXY_TEXTURE_2D,
    }
}

/// The size the mipmap calls rescale an image to: the nearest powers of
/// two, halved while the proxy texture refuses them.
fn closest_fit(ctx: &mut Context, dims: usize, target: u32, internal: i32, format: u32, ty: u32, size: [usize; 3]) -> [usize; 3] {
    let mut s = [nearest_power(size[0]), if dims > 1 { nearest_power(size[1]) } else { 1 }, if dims > 2 { nearest_power(size[2]) } else { 1 }];
    let proxy = proxy_of(dims, target);
    loop {
        let half = s.map(|n| if n > 1 { n / 2 } else { n });
        ctx.tex_image(dims, proxy, 1, internal, half[0] as i32, half[1] as i32, half[2] as i32, 0, format, ty, None);
        let ok = ctx.get_tex_level_parameter(proxy, 1, GL_TEXTURE_WIDTH).unwrap_or(0.0) != 0.0;
        if ok || s == [1, 1, 1] {
            return s;
        }
        s = half;
    }
}

/// Uploads every level of `img` from `level` on (numbered from the client
/// image's level `first`) within `base..=max`, halving until 1x1(x1).
#[allow(clippy::too_many_arguments)]
/// Returns 0, or `GLU_OUT_OF_MEMORY` when a level could not be computed
/// (the levels before it are defined).
fn upload_chain(ctx: &mut Context, dims: usize, target: u32, internal: i32, format: u32, ty: u32, img: Image, level: i32, base: i32, max: i32) -> i32 {
    let saved = ctx.pixel_store.unpack;
    ctx.pixel_store.unpack = StoreModes { alignment: 1, ..StoreModes::default() };
    let rc = upload_levels(ctx, dims, target, internal, format, ty, img, level, base, max);
    ctx.pixel_store.unpack = saved;
    match rc {
        Ok(()) => 0,
        Err(e) => e,
    }
}

#[allow(clippy::too_many_arguments)]
fn upload_levels(ctx: &mut Context, dims: usize, target: u32, internal: i32, format: u32, ty: u32, mut img: Image, mut level: i32, base: i32, max: i32) -> Result<(), i32> {
    let elem = Elem::of(ty).expect("checked type");
    // 1D chains are halved on 16-bit fractions, each level converted back.
    let mut unit = if dims == 1 { Some(to_unit(&img, elem)?) } else { None };
    loop {
        if level > max {
            break;
        }
        if level >= base {
            let bytes = write_image(&img, ty)?;
            ctx.tex_image(dims, target, level, internal, img.w as i32, img.h as i32, img.d as i32, 0, format, ty, Some(&bytes));
        }
        if img.w == 1 && img.h == 1 && img.d == 1 {
            break;
        }
        match unit.as_mut() {
            Some(u) => {
                *u = scale_linear(u, (u.w / 2).max(1), 1)?;
                img = from_unit(u, elem)?;
            }
            None => img = halve(&img, elem)?,
        }
        level += 1;
    }
    Ok(())
}

/// The unpack modes for an image of `dims` dimensions.
fn unpack_for(ctx: &Context, dims: usize) -> StoreModes {
    if dims == 3 {
        ctx.pixel_store.unpack
    } else {
        ctx.pixel_store.unpack.planar()
    }
}

/// `gluBuild{1,2,3}DMipmaps`: `size` holds 1 for unused dimensions;
/// `data` is the client image (as many bytes as the unpack modes need).
pub fn build_mipmaps(ctx: &mut Context, dims: usize, target: u32, internal: i32, size: [i32; 3], format: u32, ty: u32, data: &[u8]) -> i32 {
    let rc = check_mipmap_args(format, ty);
    if rc != 0 {
        return rc;
    }
    if size.iter().any(|&n| n < 1) {
        return GLU_INVALID_VALUE;
    }
    if ty == GL_BITMAP {
        // GL refuses a BITMAP colour image; let it say so.
        ctx.tex_image(dims, target, 0, internal, size[0], size[1], size[2], 0, format, ty, Some(data));
        return 0;
    }
    let size = size.map(|n| n as usize);
    let img = match read_image(&unpack_for(ctx, dims), format, ty, size[0], size[1], size[2], data) {
        Ok(img) => img,
        Err(e) => return e,
    };
    let fit = closest_fit(ctx, dims, target, internal, format, ty, size);
    let elem = Elem::of(ty).expect("checked type");
    let img = if fit == size {
        Ok(img)
    } else if dims == 1 {
        scale_1d(&img, elem, fit[0])
    } else {
        rescale_box(&img, elem, fit[0], fit[1], fit[2])
    };
    let img = match img {
        Ok(img) => img,
        Err(e) => return e,
    };
    let top = log2(fit[0].max(fit[1]).max(fit[2]));
    upload_chain(ctx, dims, target, internal, format, ty, img, 0, 0, top)
}

/// `gluBuild{1,2,3}DMipmapLevels`: the client image is level `level`;
/// levels `base..=max` are defined.
#[allow(clippy::too_many_arguments)]
pub fn build_mipmap_levels(ctx: &mut Context, dims: usize, target: u32, internal: i32, size: [i32; 3], format: u32, ty: u32, level: i32, base: i32, max: i32, data: &[u8]) -> i32 {
    let rc = check_mipmap_args(format, ty);
    if rc != 0 {
        return rc;
    }
    if size.iter().any(|&n| n < 1) {
        return GLU_INVALID_VALUE;
    }
    let levels = log2(size.iter().copied().max().unwrap_or(1) as usize) + level;
    if base < 0 || base < level || max < base || levels < max {
        return GLU_INVALID_VALUE;
    }
    if ty == GL_BITMAP {
        ctx.tex_image(dims, target, level, internal, size[0], size[1], size[2], 0, format, ty, Some(data));
        return 0;
    }
    let size = size.map(|n| n as usize);
    match read_image(&unpack_for(ctx, dims), format, ty, size[0], size[1], size[2], data) {
        Ok(img) => upload_chain(ctx, dims, target, internal, format, ty, img, level, base, max),
        Err(e) => e,
    }
}

/// `gluScaleImage`: reads `data_in` with the unpack modes, writes the
/// scaled image into `data_out` with the pack modes. `data_out` must be as
/// long as the pack modes need for `w_out` x `h_out`.
#[allow(clippy::too_many_arguments)]
pub fn scale_image(ctx: &mut Context, format: u32, w_in: i32, h_in: i32, ty_in: u32, data_in: &[u8], w_out: i32, h_out: i32, ty_out: u32, data_out: &mut [u8]) -> i32 {
    if w_in == 0 || h_in == 0 || w_out == 0 || h_out == 0 {
        return 0;
    }
    if w_in < 0 || h_in < 0 || w_out < 0 || h_out < 0 {
        return GLU_INVALID_VALUE;
    }
    if components(format).is_none() || !legal_type(ty_in) || !legal_type(ty_out) {
        return GLU_INVALID_ENUM;
    }
    if !packed_fits(format, ty_in) || !packed_fits(format, ty_out) {
        return GLU_INVALID_OPERATION;
    }
    if ty_in == GL_BITMAP || ty_out == GL_BITMAP {
        return 0;
    }
    // The output's room first: nothing is computed for a buffer too short.
    let modes = ctx.pixel_store.pack.planar();
    let Ok(layout) = describe(Target::Any, &modes, format, ty_out, w_out as usize, h_out as usize, 1) else { return GLU_INVALID_VALUE };
    if data_out.len() < layout.needed() {
        return GLU_INVALID_VALUE;
    }
    let scaled = || -> Result<Vec<u8>, i32> {
        let img = read_image(&ctx.pixel_store.unpack.planar(), format, ty_in, w_in as usize, h_in as usize, 1, data_in)?;
        let before = to_unit(&img, Elem::of(ty_in).expect("checked type"))?;
        drop(img);
        let after = scale_linear(&before, w_out as usize, h_out as usize)?;
        drop(before);
        write_image(&from_unit(&after, Elem::of(ty_out).expect("checked type"))?, ty_out)
    };
    let bytes = match scaled() {
        Ok(b) => b,
        Err(e) => return e,
    };
    let row = w_out as usize * layout.pixel;
    for y in 0..h_out as usize {
        let dst = layout.row_offset(y, 0);
        data_out[dst..dst + row].copy_from_slice(&bytes[y * row..(y + 1) * row]);
    }
    0
}

/// A non-power-of-two 1D image rescaled for the 1D calls: through
/// gluScaleImage's filter (Mesa's results differ by one level in places).
fn scale_1d(img: &Image, elem: Elem, nw: usize) -> Result<Image, i32> {
    from_unit(&scale_linear(&to_unit(img, elem)?, nw, 1)?, elem)
}

/// Component values as 16-bit fractions (0..=65535), how gluScaleImage
/// works on every type.
fn to_unit(img: &Image, elem: Elem) -> Result<Image, i32> {
    let mut v = values(Some(img.v.len()))?;
    v.extend(img.v.iter().map(|&x| match elem {
            Elem::U8 => x * 257.0,
            Elem::I8 => (x.max(0.0) * 2.0 + if x > 0.0 { 1.0 } else { 0.0 }) * 257.0,
            Elem::U16 => x,
            Elem::I16 => x.max(0.0) * 2.0,
            Elem::U32 => (x / 65537.0).floor(),
            Elem::I32 => (x.max(0.0) / 32768.0).floor(),
            Elem::F32 | Elem::Packed(..) => (x.clamp(0.0, 1.0) * 65535.0 + 0.5).floor(),
    }));
    Ok(Image { v, ..*img })
}

/// 16-bit fractions back to the client type.
fn from_unit(img: &Image, elem: Elem) -> Result<Image, i32> {
    let mut v = values(Some(img.v.len()))?;
    v.extend(img.v.iter().map(|&u| match elem {
            Elem::U8 => (u / 256.0).floor(),
            Elem::I8 => (u / 512.0).floor(),
            Elem::U16 => u,
            Elem::I16 => (u / 2.0).floor(),
            Elem::U32 => u * 65537.0,
            Elem::I32 => ((u * 65537.0) as u32 as i32) as f64,
            Elem::F32 | Elem::Packed(..) => u / 65535.0,
    }));
    Ok(Image { v, ..*img })
}

/// gluScaleImage's filter on 16-bit fractions: downscaling averages the
/// box an output pixel covers; upscaling averages a one-pixel box centred
/// on the output pixel's centre (so, a linear interpolation).
fn scale_linear(img: &Image, nw: usize, nh: usize) -> Result<Image, i32> {
    if img.w == nw * 2 && img.h == nh * 2 {
        return halve(img, Elem::U16);
    }
    let cx = img.w as f32 / nw as f32;
    let cy = img.h as f32 / nh as f32;
    let hx = if img.w > nw { cx / 2.0 } else { 0.5 };
    let hy = if img.h > nh { cy / 2.0 } else { 0.5 };
    let weights = |lo: f32, hi: f32, n: usize| -> Vec<(usize, f32)> {
        let mut s = Vec::new();
        let mut p = lo.floor();
        while p < hi {
            let a = lo.max(p);
            let b = hi.min(p + 1.0);
            if b > a {
                let idx = (p as i64).rem_euclid(n as i64) as usize;
                s.push((idx, b - a));
            }
            p += 1.0;
        }
        s
    };
    let mut v = values(room(nw, nh, 1, img.n))?;
    for i in 0..nh {
        let yc = cy * (i as f32 + 0.5);
        let wy = weights(yc - hy, yc + hy, img.h);
        for j in 0..nw {
            let xc = cx * (j as f32 + 0.5);
            let wx = weights(xc - hx, xc + hx, img.w);
            for c in 0..img.n {
                let mut t = 0f32;
                let mut area = 0f32;
                for &(py, fy) in &wy {
                    for &(px, fx) in &wx {
                        t += img.at(px, py, 0, c) as f32 * fx * fy;
                        area += fx * fy;
                    }
                }
                v.push((t / area).trunc() as f64);
            }
        }
    }
    Ok(Image { w: nw, h: nh, d: 1, n: img.n, v })
}

/// Bytes a `w` x `h` client image of `format` / `ty` needs under the pack
/// modes (`None` for an invalid image: gluScaleImage reports it).
pub fn pack_size(ctx: &Context, format: u32, ty: u32, w: i32, h: i32) -> Option<usize> {
    if w < 0 || h < 0 {
        return None;
    }
    describe(Target::Any, &ctx.pixel_store.pack.planar(), format, ty, w as usize, h as usize, 1).ok().map(|i| i.needed())
}
