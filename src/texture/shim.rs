//! TEMPORARY: a minimal stand-in for the shared pixel conversion module
//! (being written on another branch); replaced when it lands.
#![allow(dead_code, missing_docs)]
use crate::enums::*;
use crate::error::GlError;
use crate::pixels::StoreModes;

pub struct ClientImage { pub format: u32, pub ty: u32, pub w: usize, pub h: usize, pub d: usize, pub pixel: usize, pub stride: usize, pub start: usize, pub span: usize, comps: usize, csize: usize }
pub enum Luminance { Red, Sum }
impl ClientImage { pub fn needed(&self) -> usize { self.start + self.span * self.d.max(1) } }
fn comps(f: u32) -> Option<usize> { Some(match f { GL_RGBA | GL_BGRA => 4, GL_RGB | GL_BGR => 3, GL_LUMINANCE_ALPHA => 2, GL_RED | GL_GREEN | GL_BLUE | GL_ALPHA | GL_LUMINANCE | GL_DEPTH_COMPONENT => 1, _ => return None }) }
pub fn describe(m: &StoreModes, format: u32, ty: u32, w: usize, h: usize, d: usize) -> Result<ClientImage, (GlError, String)> {
    let c = comps(format).ok_or((GlError::InvalidEnum, "format".into()))?;
    let cs = match ty { GL_UNSIGNED_BYTE => 1, GL_UNSIGNED_SHORT => 2, GL_FLOAT | GL_UNSIGNED_INT => 4, _ => return Err((GlError::InvalidEnum, "type (shim)".into())) };
    let l = crate::pixels::layout(m, w, h, c * cs, cs).ok_or((GlError::InvalidValue, "size".into()))?;
    Ok(ClientImage { format, ty, w, h, d, pixel: l.pixel, stride: l.stride, start: l.start, span: if d > 1 { l.stride * h } else { l.span }, comps: c, csize: cs })
}
fn val(img: &ClientImage, src: &[u8], at: usize) -> f32 {
    match img.ty { GL_UNSIGNED_BYTE => src[at] as f32 / 255.0, GL_UNSIGNED_SHORT => u16::from_ne_bytes([src[at], src[at+1]]) as f32 / 65535.0,
        GL_UNSIGNED_INT => (u32::from_ne_bytes(src[at..at+4].try_into().unwrap()) as f64 / 4294967295.0) as f32, _ => f32::from_ne_bytes(src[at..at+4].try_into().unwrap()) }
}
pub fn unpack_rgba(img: &ClientImage, _m: &StoreModes, src: &[u8], out: &mut [[f32; 4]]) {
    let mut k = 0;
    for z in 0..img.d { for y in 0..img.h { for x in 0..img.w {
        let base = img.start + z * img.stride * img.h + y * img.stride + x * img.pixel;
        let v: Vec<f32> = (0..img.comps).map(|i| val(img, src, base + i * img.csize)).collect();
        let p = match img.format { GL_RGBA => [v[0], v[1], v[2], v[3]], GL_BGRA => [v[2], v[1], v[0], v[3]], GL_RGB => [v[0], v[1], v[2], 1.0], GL_BGR => [v[2], v[1], v[0], 1.0],
            GL_LUMINANCE_ALPHA => [v[0], v[0], v[0], v[1]], GL_LUMINANCE => [v[0], v[0], v[0], 1.0], GL_ALPHA => [0.0, 0.0, 0.0, v[0]], GL_RED => [v[0], 0.0, 0.0, 1.0], GL_GREEN => [0.0, v[0], 0.0, 1.0], GL_BLUE => [0.0, 0.0, v[0], 1.0], _ => [v[0], 0.0, 0.0, 1.0] };
        if let Some(o) = out.get_mut(k) { *o = p; }
        k += 1;
    }}}
}
pub fn unpack_rgba8(img: &ClientImage, m: &StoreModes, src: &[u8], out: &mut [u32]) {
    let mut f = vec![[0f32; 4]; out.len()];
    unpack_rgba(img, m, src, &mut f);
    for (o, p) in out.iter_mut().zip(&f) { *o = crate::raster::rgba8(p); }
}
pub fn unpack_depth(img: &ClientImage, m: &StoreModes, src: &[u8], out: &mut [f32]) {
    let mut f = vec![[0f32; 4]; out.len()];
    unpack_rgba(img, m, src, &mut f);
    for (o, p) in out.iter_mut().zip(&f) { *o = p[0]; }
}
pub fn pack_rgba(img: &ClientImage, _m: &StoreModes, v: &[[f32; 4]], _l: Luminance, out: &mut [u8]) {
    let mut k = 0;
    for z in 0..img.d { for y in 0..img.h { for x in 0..img.w {
        let base = img.start + z * img.stride * img.h + y * img.stride + x * img.pixel;
        let p = v[k]; k += 1;
        let c: Vec<f32> = match img.format { GL_RGBA => p.to_vec(), GL_BGRA => vec![p[2], p[1], p[0], p[3]], GL_RGB => p[..3].to_vec(), GL_BGR => vec![p[2], p[1], p[0]], GL_LUMINANCE_ALPHA => vec![p[0], p[3]], GL_ALPHA => vec![p[3]], GL_GREEN => vec![p[1]], GL_BLUE => vec![p[2]], _ => vec![p[0]] };
        for (i, cv) in c.iter().enumerate() { let at = base + i * img.csize; match img.ty {
            GL_UNSIGNED_BYTE => out[at] = (cv.clamp(0.0, 1.0) * 255.0).round() as u8,
            GL_UNSIGNED_SHORT => out[at..at+2].copy_from_slice(&((cv.clamp(0.0, 1.0) * 65535.0).round() as u16).to_ne_bytes()),
            GL_UNSIGNED_INT => out[at..at+4].copy_from_slice(&((cv.clamp(0.0, 1.0) as f64 * 4294967295.0).round() as u32).to_ne_bytes()),
            _ => out[at..at+4].copy_from_slice(&cv.to_ne_bytes()) } }
    }}}
}
pub fn pack_depth(img: &ClientImage, m: &StoreModes, v: &[f32], out: &mut [u8]) {
    let f: Vec<[f32; 4]> = v.iter().map(|&d| [d, 0.0, 0.0, 1.0]).collect();
    pack_rgba(img, m, &f, Luminance::Red, out);
}
