//! Tests of the unpack/pack module: layouts under the storage modes, the
//! errors of `describe`, every format x type round trip, packed bit layouts,
//! byte swapping, bitmaps, depth and stencil, and the conversions measured
//! in Mesa (see the notes of `convert`).

use super::*;
use crate::enums::*;
use crate::error::GlError;

const COLOR_FORMATS: [u32; 10] = [GL_RGB, GL_RGBA, GL_BGR, GL_BGRA, GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA];
const PLAIN_TYPES: [u32; 7] = [GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT];
const PACKED_RGB: [u32; 4] = [GL_UNSIGNED_BYTE_3_3_2, GL_UNSIGNED_BYTE_2_3_3_REV, GL_UNSIGNED_SHORT_5_6_5, GL_UNSIGNED_SHORT_5_6_5_REV];
const PACKED_RGBA: [u32; 8] = [
    GL_UNSIGNED_SHORT_4_4_4_4,
    GL_UNSIGNED_SHORT_4_4_4_4_REV,
    GL_UNSIGNED_SHORT_5_5_5_1,
    GL_UNSIGNED_SHORT_1_5_5_5_REV,
    GL_UNSIGNED_INT_8_8_8_8,
    GL_UNSIGNED_INT_8_8_8_8_REV,
    GL_UNSIGNED_INT_10_10_10_2,
    GL_UNSIGNED_INT_2_10_10_10_REV,
];

/// Every legal (colour format, type) pair.
fn color_pairs() -> Vec<(u32, u32)> {
    let mut v = Vec::new();
    for &f in &COLOR_FORMATS {
        for &t in &PLAIN_TYPES {
            v.push((f, t));
        }
    }
    for &t in &PACKED_RGB {
        v.push((GL_RGB, t));
    }
    for &t in &PACKED_RGBA {
        v.push((GL_RGBA, t));
        v.push((GL_BGRA, t));
    }
    v
}

fn modes() -> StoreModes {
    StoreModes { alignment: 1, ..Default::default() }
}

fn img(m: &StoreModes, f: u32, t: u32, w: usize, h: usize, d: usize) -> ClientImage {
    describe(Target::Any, m, f, t, w, h, d).unwrap_or_else(|e| panic!("0x{f:04x}/0x{t:04x}: {e:?}"))
}

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u32 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 16) as u32
    }
}

/// Client bytes with random components the type holds exactly in [0, 1]
/// (signed types non-negative, floats in [0, 1]) for every pixel.
fn random_pixels(i: &ClientImage, m: &StoreModes, rng: &mut Rng) -> Vec<u8> {
    let mut b = vec![0u8; i.needed()];
    let plain = matches!(i.ty, GL_UNSIGNED_BYTE | GL_BYTE | GL_UNSIGNED_SHORT | GL_SHORT | GL_UNSIGNED_INT | GL_INT | GL_FLOAT);
    let step = if plain { i.pixel / i.components() } else { i.pixel };
    for y in 0..i.height {
        let row = i.row_offset(y, 0);
        for p in (row..row + i.width * i.pixel).step_by(step) {
            let swap = |b: &mut [u8]| {
                if m.swap_bytes {
                    b.reverse()
                }
            };
            let r = rng.next();
            match i.ty {
                GL_UNSIGNED_BYTE => b[p] = r as u8,
                GL_BYTE => b[p] = r as u8 & 0x7f,
                GL_UNSIGNED_SHORT => b[p..p + 2].copy_from_slice(&(r as u16).to_ne_bytes()),
                GL_SHORT => b[p..p + 2].copy_from_slice(&(r as u16 & 0x7fff).to_ne_bytes()),
                GL_UNSIGNED_INT => b[p..p + 4].copy_from_slice(&r.to_ne_bytes()),
                GL_INT => b[p..p + 4].copy_from_slice(&(r & 0x7fff_ffff).to_ne_bytes()),
                GL_FLOAT => b[p..p + 4].copy_from_slice(&((r % 1001) as f32 / 1000.0).to_ne_bytes()),
                _ => b[p..p + i.pixel].copy_from_slice(&r.to_ne_bytes()[..i.pixel]),
            }
            swap(&mut b[p..p + step]);
        }
    }
    b
}

/// Compares client bytes, 32-bit integer components with a tolerance of
/// the f32 precision they pass through.
fn assert_same_client(i: &ClientImage, swap: bool, a: &[u8], b: &[u8], what: &str) {
    if matches!(i.ty, GL_UNSIGNED_INT | GL_INT) {
        for (k, (x, y)) in a.chunks_exact(4).zip(b.chunks_exact(4)).enumerate() {
            let (x, y) = (u32::from_ne_bytes(x.try_into().unwrap()), u32::from_ne_bytes(y.try_into().unwrap()));
            let (x, y) = if swap { (x.swap_bytes(), y.swap_bytes()) } else { (x, y) };
            assert!(x.abs_diff(y) <= (x >> 23).max(1), "{what}: component {k}: {x} vs {y}");
        }
    } else {
        assert_eq!(a, b, "{what}");
    }
}

// ----- layouts -------------------------------------------------------------------

#[test]
fn layout_alignment_row_length_and_skips() {
    let m = StoreModes::default(); // alignment 4
    let i = img(&m, GL_RGB, GL_UNSIGNED_BYTE, 3, 2, 1);
    assert_eq!((i.pixel, i.stride, i.start, i.span, i.needed()), (3, 12, 0, 21, 21));
    let i = img(&modes(), GL_RGB, GL_UNSIGNED_BYTE, 3, 2, 1);
    assert_eq!((i.stride, i.span), (9, 18));
    let m = StoreModes { row_length: 5, skip_rows: 1, skip_pixels: 2, ..Default::default() };
    let i = img(&m, GL_RGB, GL_UNSIGNED_BYTE, 3, 2, 1);
    assert_eq!((i.stride, i.start, i.span, i.needed()), (16, 22, 25, 47));
    // The alignment pads only when it exceeds the component size.
    for (t, a, stride) in [(GL_FLOAT, 8, 16), (GL_FLOAT, 4, 12), (GL_UNSIGNED_SHORT, 4, 8), (GL_UNSIGNED_SHORT, 2, 6), (GL_UNSIGNED_SHORT_5_6_5, 4, 4), (GL_UNSIGNED_SHORT_5_6_5, 2, 2)] {
        let i = img(&StoreModes { alignment: a, ..Default::default() }, GL_RGB, t, 1, 2, 1);
        assert_eq!(i.stride, stride, "0x{t:04x} alignment {a}");
    }
    // Empty images span nothing but keep their skips.
    let i = img(&m, GL_RGBA, GL_UNSIGNED_BYTE, 0, 5, 1);
    assert_eq!((i.span, i.start), (0, 28));
}

#[test]
fn layout_3d_image_height_and_skip_images() {
    let m = StoreModes { alignment: 1, image_height: 4, skip_images: 2, skip_rows: 1, ..Default::default() };
    let i = img(&m, GL_LUMINANCE, GL_UNSIGNED_BYTE, 3, 2, 3);
    assert_eq!((i.stride, i.image_stride), (3, 12));
    assert_eq!(i.start, 2 * 12 + 3);
    assert_eq!(i.span, 2 * 12 + 3 + 3);
    // Unpacking reads pixel (x, y, z) at start + z·image_stride + y·stride + x.
    let src: Vec<u8> = (0..i.needed() as u32).map(|b| b as u8).collect();
    let mut out = vec![[0.0; 4]; i.len()];
    unpack_rgba(&i, &m, &src, &mut out);
    for z in 0..3 {
        for y in 0..2 {
            for x in 0..3 {
                let want = src[i.start + z * 12 + y * 3 + x] as f32 * (1.0 / 255.0);
                assert_eq!(out[(z * 2 + y) * 3 + x][0], want, "({x}, {y}, {z})");
            }
        }
    }
    // Without the image height the images follow each other; planar() drops both.
    let m2 = StoreModes { image_height: 0, skip_images: 1, ..m };
    assert_eq!(img(&m2, GL_LUMINANCE, GL_UNSIGNED_BYTE, 3, 2, 3).image_stride, 6);
    let p = img(&m.planar(), GL_LUMINANCE, GL_UNSIGNED_BYTE, 3, 2, 1);
    assert_eq!((p.start, p.image_stride), (3, 6));
}

#[test]
fn layout_overflow_is_invalid_value() {
    let m = StoreModes { row_length: i32::MAX, skip_rows: i32::MAX, ..Default::default() };
    assert_eq!(describe(Target::Any, &m, GL_RGBA, GL_FLOAT, 1, 1, 1).unwrap_err().0, GlError::InvalidValue);
    let m = StoreModes { image_height: i32::MAX, skip_images: i32::MAX, row_length: i32::MAX, ..Default::default() };
    assert_eq!(describe(Target::Color, &m, GL_RGBA, GL_FLOAT, 1, 1, 2).unwrap_err().0, GlError::InvalidValue);
    assert_eq!(describe(Target::Color, &StoreModes::default(), GL_RGBA, GL_FLOAT, usize::MAX / 2, 3, 1).unwrap_err().0, GlError::InvalidValue);
}

#[test]
fn sub_images_address_the_same_memory() {
    let m = StoreModes { row_length: 7, skip_pixels: 1, skip_rows: 2, ..Default::default() };
    let i = img(&m, GL_RGB, GL_UNSIGNED_SHORT, 5, 4, 1);
    let s = i.sub(2, 1, 3, 2);
    assert_eq!(s.start, i.start + i.stride + 2 * i.pixel);
    assert_eq!(s.span, i.stride + 3 * i.pixel);
    let b = img(&StoreModes { skip_pixels: 5, ..m }, GL_STENCIL_INDEX, GL_BITMAP, 12, 3, 1);
    let s = b.sub(6, 1, 4, 1);
    assert_eq!((s.start, s.first_bit, s.span), (b.start + b.stride + 1, 3, 1));
}

// ----- errors --------------------------------------------------------------------

/// glTexImage2D errors measured in Mesa (softpipe = llvmpipe): format, type,
/// error with an RGBA texture (Target::Color), error with a DEPTH_COMPONENT
/// texture (Target::Depth). Unknown formats with packed types are left out:
/// Mesa reports GL_INVALID_OPERATION, swgl the spec's GL_INVALID_ENUM.
const MESA_TEXIMAGE_ERRORS: &str = "
    0x1907 0x1401 0000 0502 | 0x1907 0x1400 0000 0502 | 0x1907 0x1403 0000 0502 | 0x1907 0x1402 0000 0502
    0x1907 0x1405 0000 0502 | 0x1907 0x1404 0000 0502 | 0x1907 0x1406 0000 0502 | 0x1907 0x1a00 0500 0500
    0x1907 0x8032 0000 0502 | 0x1907 0x8362 0000 0502 | 0x1907 0x8363 0000 0502 | 0x1907 0x8364 0000 0502
    0x1907 0x8033 0502 0502 | 0x1907 0x8365 0502 0502 | 0x1907 0x8034 0502 0502 | 0x1907 0x8366 0502 0502
    0x1907 0x8035 0502 0502 | 0x1907 0x8367 0502 0502 | 0x1907 0x8036 0502 0502 | 0x1907 0x8368 0502 0502
    0x1907 0x1234 0500 0500 | 0x1907 0x140a 0500 0500 | 0x1907 0x1407 0500 0500 | 0x1908 0x1401 0000 0502
    0x1908 0x1400 0000 0502 | 0x1908 0x1403 0000 0502 | 0x1908 0x1402 0000 0502 | 0x1908 0x1405 0000 0502
    0x1908 0x1404 0000 0502 | 0x1908 0x1406 0000 0502 | 0x1908 0x1a00 0500 0500 | 0x1908 0x8032 0502 0502
    0x1908 0x8362 0502 0502 | 0x1908 0x8363 0502 0502 | 0x1908 0x8364 0502 0502 | 0x1908 0x8033 0000 0502
    0x1908 0x8365 0000 0502 | 0x1908 0x8034 0000 0502 | 0x1908 0x8366 0000 0502 | 0x1908 0x8035 0000 0502
    0x1908 0x8367 0000 0502 | 0x1908 0x8036 0000 0502 | 0x1908 0x8368 0000 0502 | 0x1908 0x1234 0500 0500
    0x1908 0x140a 0500 0500 | 0x1908 0x1407 0500 0500 | 0x80e0 0x1401 0000 0502 | 0x80e0 0x1400 0000 0502
    0x80e0 0x1403 0000 0502 | 0x80e0 0x1402 0000 0502 | 0x80e0 0x1405 0000 0502 | 0x80e0 0x1404 0000 0502
    0x80e0 0x1406 0000 0502 | 0x80e0 0x1a00 0500 0500 | 0x80e0 0x8032 0502 0502 | 0x80e0 0x8362 0502 0502
    0x80e0 0x8363 0502 0502 | 0x80e0 0x8364 0502 0502 | 0x80e0 0x8033 0502 0502 | 0x80e0 0x8365 0502 0502
    0x80e0 0x8034 0502 0502 | 0x80e0 0x8366 0502 0502 | 0x80e0 0x8035 0502 0502 | 0x80e0 0x8367 0502 0502
    0x80e0 0x8036 0502 0502 | 0x80e0 0x8368 0502 0502 | 0x80e0 0x1234 0500 0500 | 0x80e0 0x140a 0500 0500
    0x80e0 0x1407 0500 0500 | 0x80e1 0x1401 0000 0502 | 0x80e1 0x1400 0000 0502 | 0x80e1 0x1403 0000 0502
    0x80e1 0x1402 0000 0502 | 0x80e1 0x1405 0000 0502 | 0x80e1 0x1404 0000 0502 | 0x80e1 0x1406 0000 0502
    0x80e1 0x1a00 0500 0500 | 0x80e1 0x8032 0502 0502 | 0x80e1 0x8362 0502 0502 | 0x80e1 0x8363 0502 0502
    0x80e1 0x8364 0502 0502 | 0x80e1 0x8033 0000 0502 | 0x80e1 0x8365 0000 0502 | 0x80e1 0x8034 0000 0502
    0x80e1 0x8366 0000 0502 | 0x80e1 0x8035 0000 0502 | 0x80e1 0x8367 0000 0502 | 0x80e1 0x8036 0000 0502
    0x80e1 0x8368 0000 0502 | 0x80e1 0x1234 0500 0500 | 0x80e1 0x140a 0500 0500 | 0x80e1 0x1407 0500 0500
    0x1903 0x1401 0000 0502 | 0x1903 0x1400 0000 0502 | 0x1903 0x1403 0000 0502 | 0x1903 0x1402 0000 0502
    0x1903 0x1405 0000 0502 | 0x1903 0x1404 0000 0502 | 0x1903 0x1406 0000 0502 | 0x1903 0x1a00 0500 0500
    0x1903 0x8032 0502 0502 | 0x1903 0x8362 0502 0502 | 0x1903 0x8363 0502 0502 | 0x1903 0x8364 0502 0502
    0x1903 0x8033 0502 0502 | 0x1903 0x8365 0502 0502 | 0x1903 0x8034 0502 0502 | 0x1903 0x8366 0502 0502
    0x1903 0x8035 0502 0502 | 0x1903 0x8367 0502 0502 | 0x1903 0x8036 0502 0502 | 0x1903 0x8368 0502 0502
    0x1903 0x1234 0500 0500 | 0x1903 0x140a 0500 0500 | 0x1903 0x1407 0500 0500 | 0x1904 0x1401 0000 0502
    0x1904 0x1400 0000 0502 | 0x1904 0x1403 0000 0502 | 0x1904 0x1402 0000 0502 | 0x1904 0x1405 0000 0502
    0x1904 0x1404 0000 0502 | 0x1904 0x1406 0000 0502 | 0x1904 0x1a00 0500 0500 | 0x1904 0x8032 0502 0502
    0x1904 0x8362 0502 0502 | 0x1904 0x8363 0502 0502 | 0x1904 0x8364 0502 0502 | 0x1904 0x8033 0502 0502
    0x1904 0x8365 0502 0502 | 0x1904 0x8034 0502 0502 | 0x1904 0x8366 0502 0502 | 0x1904 0x8035 0502 0502
    0x1904 0x8367 0502 0502 | 0x1904 0x8036 0502 0502 | 0x1904 0x8368 0502 0502 | 0x1904 0x1234 0500 0500
    0x1904 0x140a 0500 0500 | 0x1904 0x1407 0500 0500 | 0x1905 0x1401 0000 0502 | 0x1905 0x1400 0000 0502
    0x1905 0x1403 0000 0502 | 0x1905 0x1402 0000 0502 | 0x1905 0x1405 0000 0502 | 0x1905 0x1404 0000 0502
    0x1905 0x1406 0000 0502 | 0x1905 0x1a00 0500 0500 | 0x1905 0x8032 0502 0502 | 0x1905 0x8362 0502 0502
    0x1905 0x8363 0502 0502 | 0x1905 0x8364 0502 0502 | 0x1905 0x8033 0502 0502 | 0x1905 0x8365 0502 0502
    0x1905 0x8034 0502 0502 | 0x1905 0x8366 0502 0502 | 0x1905 0x8035 0502 0502 | 0x1905 0x8367 0502 0502
    0x1905 0x8036 0502 0502 | 0x1905 0x8368 0502 0502 | 0x1905 0x1234 0500 0500 | 0x1905 0x140a 0500 0500
    0x1905 0x1407 0500 0500 | 0x1906 0x1401 0000 0502 | 0x1906 0x1400 0000 0502 | 0x1906 0x1403 0000 0502
    0x1906 0x1402 0000 0502 | 0x1906 0x1405 0000 0502 | 0x1906 0x1404 0000 0502 | 0x1906 0x1406 0000 0502
    0x1906 0x1a00 0500 0500 | 0x1906 0x8032 0502 0502 | 0x1906 0x8362 0502 0502 | 0x1906 0x8363 0502 0502
    0x1906 0x8364 0502 0502 | 0x1906 0x8033 0502 0502 | 0x1906 0x8365 0502 0502 | 0x1906 0x8034 0502 0502
    0x1906 0x8366 0502 0502 | 0x1906 0x8035 0502 0502 | 0x1906 0x8367 0502 0502 | 0x1906 0x8036 0502 0502
    0x1906 0x8368 0502 0502 | 0x1906 0x1234 0500 0500 | 0x1906 0x140a 0500 0500 | 0x1906 0x1407 0500 0500
    0x1909 0x1401 0000 0502 | 0x1909 0x1400 0000 0502 | 0x1909 0x1403 0000 0502 | 0x1909 0x1402 0000 0502
    0x1909 0x1405 0000 0502 | 0x1909 0x1404 0000 0502 | 0x1909 0x1406 0000 0502 | 0x1909 0x1a00 0500 0500
    0x1909 0x8032 0502 0502 | 0x1909 0x8362 0502 0502 | 0x1909 0x8363 0502 0502 | 0x1909 0x8364 0502 0502
    0x1909 0x8033 0502 0502 | 0x1909 0x8365 0502 0502 | 0x1909 0x8034 0502 0502 | 0x1909 0x8366 0502 0502
    0x1909 0x8035 0502 0502 | 0x1909 0x8367 0502 0502 | 0x1909 0x8036 0502 0502 | 0x1909 0x8368 0502 0502
    0x1909 0x1234 0500 0500 | 0x1909 0x140a 0500 0500 | 0x1909 0x1407 0500 0500 | 0x190a 0x1401 0000 0502
    0x190a 0x1400 0000 0502 | 0x190a 0x1403 0000 0502 | 0x190a 0x1402 0000 0502 | 0x190a 0x1405 0000 0502
    0x190a 0x1404 0000 0502 | 0x190a 0x1406 0000 0502 | 0x190a 0x1a00 0500 0500 | 0x190a 0x8032 0502 0502
    0x190a 0x8362 0502 0502 | 0x190a 0x8363 0502 0502 | 0x190a 0x8364 0502 0502 | 0x190a 0x8033 0502 0502
    0x190a 0x8365 0502 0502 | 0x190a 0x8034 0502 0502 | 0x190a 0x8366 0502 0502 | 0x190a 0x8035 0502 0502
    0x190a 0x8367 0502 0502 | 0x190a 0x8036 0502 0502 | 0x190a 0x8368 0502 0502 | 0x190a 0x1234 0500 0500
    0x190a 0x140a 0500 0500 | 0x190a 0x1407 0500 0500 | 0x1900 0x1401 0000 0502 | 0x1900 0x1400 0000 0502
    0x1900 0x1403 0000 0502 | 0x1900 0x1402 0000 0502 | 0x1900 0x1405 0000 0502 | 0x1900 0x1404 0000 0502
    0x1900 0x1406 0000 0502 | 0x1900 0x1a00 0000 0502 | 0x1900 0x8032 0502 0502 | 0x1900 0x8362 0502 0502
    0x1900 0x8363 0502 0502 | 0x1900 0x8364 0502 0502 | 0x1900 0x8033 0502 0502 | 0x1900 0x8365 0502 0502
    0x1900 0x8034 0502 0502 | 0x1900 0x8366 0502 0502 | 0x1900 0x8035 0502 0502 | 0x1900 0x8367 0502 0502
    0x1900 0x8036 0502 0502 | 0x1900 0x8368 0502 0502 | 0x1900 0x1234 0500 0500 | 0x1900 0x140a 0500 0500
    0x1900 0x1407 0500 0500 | 0x1901 0x1401 0502 0502 | 0x1901 0x1400 0502 0502 | 0x1901 0x1403 0502 0502
    0x1901 0x1402 0502 0502 | 0x1901 0x1405 0502 0502 | 0x1901 0x1404 0502 0502 | 0x1901 0x1406 0502 0502
    0x1901 0x1a00 0502 0502 | 0x1901 0x8032 0502 0502 | 0x1901 0x8362 0502 0502 | 0x1901 0x8363 0502 0502
    0x1901 0x8364 0502 0502 | 0x1901 0x8033 0502 0502 | 0x1901 0x8365 0502 0502 | 0x1901 0x8034 0502 0502
    0x1901 0x8366 0502 0502 | 0x1901 0x8035 0502 0502 | 0x1901 0x8367 0502 0502 | 0x1901 0x8036 0502 0502
    0x1901 0x8368 0502 0502 | 0x1901 0x1234 0500 0500 | 0x1901 0x140a 0500 0500 | 0x1901 0x1407 0500 0500
    0x1902 0x1401 0502 0000 | 0x1902 0x1400 0502 0000 | 0x1902 0x1403 0502 0000 | 0x1902 0x1402 0502 0000
    0x1902 0x1405 0502 0000 | 0x1902 0x1404 0502 0000 | 0x1902 0x1406 0502 0000 | 0x1902 0x1a00 0500 0500
    0x1902 0x8032 0502 0502 | 0x1902 0x8362 0502 0502 | 0x1902 0x8363 0502 0502 | 0x1902 0x8364 0502 0502
    0x1902 0x8033 0502 0502 | 0x1902 0x8365 0502 0502 | 0x1902 0x8034 0502 0502 | 0x1902 0x8366 0502 0502
    0x1902 0x8035 0502 0502 | 0x1902 0x8367 0502 0502 | 0x1902 0x8036 0502 0502 | 0x1902 0x8368 0502 0502
    0x1902 0x1234 0500 0500 | 0x1902 0x140a 0500 0500 | 0x1902 0x1407 0500 0500 | 0x8049 0x1401 0500 0500
    0x8049 0x1400 0500 0500 | 0x8049 0x1403 0500 0500 | 0x8049 0x1402 0500 0500 | 0x8049 0x1405 0500 0500
    0x8049 0x1404 0500 0500 | 0x8049 0x1406 0500 0500 | 0x8049 0x1a00 0500 0500 | 0x8049 0x1234 0500 0500
    0x8049 0x140a 0500 0500 | 0x8049 0x1407 0500 0500 | 0x1234 0x1401 0500 0500 | 0x1234 0x1400 0500 0500
    0x1234 0x1403 0500 0500 | 0x1234 0x1402 0500 0500 | 0x1234 0x1405 0500 0500 | 0x1234 0x1404 0500 0500
    0x1234 0x1406 0500 0500 | 0x1234 0x1a00 0500 0500 | 0x1234 0x1234 0500 0500 | 0x1234 0x140a 0500 0500
    0x1234 0x1407 0500 0500 | 0x8058 0x1401 0500 0500 | 0x8058 0x1400 0500 0500 | 0x8058 0x1403 0500 0500
    0x8058 0x1402 0500 0500 | 0x8058 0x1405 0500 0500 | 0x8058 0x1404 0500 0500 | 0x8058 0x1406 0500 0500
    0x8058 0x1a00 0500 0500 | 0x8058 0x1234 0500 0500 | 0x8058 0x140a 0500 0500 | 0x8058 0x1407 0500 0500";

#[test]
fn describe_errors_match_mesa_teximage() {
    let m = StoreModes::default();
    let mut n = 0;
    for row in MESA_TEXIMAGE_ERRORS.split(['|', '\n']).map(str::trim).filter(|r| !r.is_empty()) {
        let v: Vec<u32> = row.split_whitespace().map(|x| u32::from_str_radix(x.trim_start_matches("0x"), 16).unwrap()).collect();
        let (f, t) = (v[0], v[1]);
        for (target, want) in [(Target::Color, v[2]), (Target::Depth, v[3])] {
            let got = describe(target, &m, f, t, 1, 1, 1).err().map_or(0, |e| e.0.to_gl());
            assert_eq!(got, want, "format 0x{f:04x} type 0x{t:04x} {target:?}");
        }
        n += 1;
    }
    assert!(n > 300, "{n} rows");
}

#[test]
fn describe_errors_by_rule() {
    let m = StoreModes::default();
    let err = |target, f, t| describe(target, &m, f, t, 1, 1, 1).err().map(|e| e.0);
    assert_eq!(err(Target::Color, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5), Some(GlError::InvalidOperation));
    assert_eq!(err(Target::Color, GL_BGR, GL_UNSIGNED_SHORT_5_6_5), Some(GlError::InvalidOperation));
    assert_eq!(err(Target::Color, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4), Some(GlError::InvalidOperation));
    assert_eq!(err(Target::Any, GL_LUMINANCE, GL_UNSIGNED_INT_8_8_8_8), Some(GlError::InvalidOperation));
    assert_eq!(err(Target::Any, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT_5_6_5), Some(GlError::InvalidOperation));
    assert_eq!(err(Target::Color, GL_RGBA, GL_BITMAP), Some(GlError::InvalidEnum));
    assert_eq!(err(Target::Any, GL_DEPTH_COMPONENT, GL_BITMAP), Some(GlError::InvalidEnum));
    assert_eq!(err(Target::Any, GL_STENCIL_INDEX, GL_BITMAP), None);
    assert_eq!(err(Target::Color, GL_COLOR_INDEX, GL_BITMAP), None);
    assert_eq!(err(Target::Color, 0x1234, GL_UNSIGNED_BYTE), Some(GlError::InvalidEnum));
    // A packed type with a format that fits it not (an invalid one
    // included) is GL_INVALID_OPERATION before the format is checked, as in
    // Mesa (capi-tests/pixel_error_order.c).
    assert_eq!(err(Target::Color, 0x1234, GL_UNSIGNED_SHORT_5_6_5), Some(GlError::InvalidOperation));
    assert_eq!(err(Target::Color, 0x1234, 0x1234), Some(GlError::InvalidEnum));
    assert_eq!(err(Target::Color, GL_RGBA, 0x1234), Some(GlError::InvalidEnum));
    assert_eq!(err(Target::Color, GL_INTENSITY, GL_UNSIGNED_BYTE), Some(GlError::InvalidEnum));
    assert_eq!(err(Target::Color, GL_RGBA, GL_DOUBLE), Some(GlError::InvalidEnum));
    assert_eq!(err(Target::Color, GL_DEPTH_COMPONENT, GL_FLOAT), Some(GlError::InvalidOperation));
    assert_eq!(err(Target::Color, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE), Some(GlError::InvalidOperation));
    assert_eq!(err(Target::Depth, GL_RGBA, GL_UNSIGNED_BYTE), Some(GlError::InvalidOperation));
    assert_eq!(err(Target::Stencil, GL_DEPTH_COMPONENT, GL_UNSIGNED_BYTE), Some(GlError::InvalidOperation));
    assert_eq!(err(Target::Stencil, GL_STENCIL_INDEX, GL_BITMAP), None);
    // Every format with every plain type is legal for Any; packed types only where they fit.
    let all_formats = [COLOR_FORMATS.as_slice(), &[GL_COLOR_INDEX, GL_DEPTH_COMPONENT, GL_STENCIL_INDEX]].concat();
    for &f in &all_formats {
        for &t in &PLAIN_TYPES {
            assert_eq!(err(Target::Any, f, t), None, "0x{f:04x}/0x{t:04x}");
        }
        for &t in PACKED_RGB.iter().chain(&PACKED_RGBA) {
            let fits = if PACKED_RGB.contains(&t) { f == GL_RGB } else { f == GL_RGBA || f == GL_BGRA };
            assert_eq!(err(Target::Any, f, t), if fits { None } else { Some(GlError::InvalidOperation) }, "0x{f:04x}/0x{t:04x}");
        }
    }
}

// ----- colour round trips ---------------------------------------------------

#[test]
fn every_format_and_type_round_trips() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    for (f, t) in color_pairs() {
        for swap in [false, true] {
            let m = StoreModes { swap_bytes: swap, alignment: 8, row_length: 7, skip_pixels: 1, skip_rows: 1, ..Default::default() };
            let i = img(&m, f, t, 5, 3, 1);
            let src = random_pixels(&i, &m, &mut rng);
            let mut rgba = vec![[0.0; 4]; i.len()];
            unpack_rgba(&i, &m, &src, &mut rgba);
            for v in &rgba {
                assert!(v.iter().all(|c| (0.0..=1.0).contains(c)), "0x{f:04x}/0x{t:04x}: {v:?}");
            }
            // Packing into a copy of the source with the pixels scribbled over rewrites the same bytes.
            let mut dst = src.clone();
            for y in 0..3 {
                dst[i.row_offset(y, 0)..][..i.width * i.pixel].fill(0xee);
            }
            pack_rgba(&i, &m, &rgba, Luminance::Red, &mut dst);
            assert_same_client(&i, swap, &src, &dst, &format!("0x{f:04x}/0x{t:04x} swap {swap}"));
        }
    }
}

#[test]
fn missing_components_and_luminance() {
    let m = modes();
    let one = |f: u32, bytes: &[u8]| {
        let i = img(&m, f, GL_UNSIGNED_BYTE, 1, 1, 1);
        let mut o = [[9.0; 4]];
        unpack_rgba(&i, &m, bytes, &mut o);
        o[0].map(|c| (c * 255.0).round() as u8)
    };
    assert_eq!(one(GL_RED, &[10]), [10, 0, 0, 255]);
    assert_eq!(one(GL_GREEN, &[10]), [0, 10, 0, 255]);
    assert_eq!(one(GL_BLUE, &[10]), [0, 0, 10, 255]);
    assert_eq!(one(GL_ALPHA, &[10]), [0, 0, 0, 10]);
    assert_eq!(one(GL_LUMINANCE, &[10]), [10, 10, 10, 255]);
    assert_eq!(one(GL_LUMINANCE_ALPHA, &[10, 20]), [10, 10, 10, 20]);
    assert_eq!(one(GL_RGB, &[1, 2, 3]), [1, 2, 3, 255]);
    assert_eq!(one(GL_BGR, &[1, 2, 3]), [3, 2, 1, 255]);
    assert_eq!(one(GL_BGRA, &[1, 2, 3, 4]), [3, 2, 1, 4]);
    // Colour indices under the initial maps: (0, 0, 0, 0).
    let i = img(&m, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, 2, 1, 1);
    let mut o = [[9.0; 4]; 2];
    unpack_rgba(&i, &m, &[1, 255], &mut o);
    assert_eq!(o, [[0.0; 4]; 2]);
    // Packing: R + G + B clamped (glReadPixels) or R (glGetTexImage).
    let i = img(&m, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, 2, 1, 1);
    let src = [[0.5, 0.25, 0.5, 0.2], [0.1, 0.1, 0.2, 1.0]];
    let mut d = [0u8; 4];
    pack_rgba(&i, &m, &src, Luminance::Sum, &mut d);
    assert_eq!(d, [255, 51, 102, 255]);
    pack_rgba(&i, &m, &src, Luminance::Red, &mut d);
    assert_eq!(d, [128, 51, 26, 255]);
    let tex = [u32::from_le_bytes([100, 100, 100, 7]), u32::from_le_bytes([10, 20, 30, 40])];
    pack_rgba8(&i, &m, &tex, 2, Luminance::Red, &mut d);
    assert_eq!(d, [100, 7, 10, 40]);
    pack_rgba8(&i, &m, &tex, 2, Luminance::Sum, &mut d);
    assert_eq!(d, [255, 7, 60, 40]);
}

/// Packs one pixel and returns its word (native endian).
fn pack_word(f: u32, t: u32, v: [f32; 4]) -> u32 {
    let m = modes();
    let i = img(&m, f, t, 1, 1, 1);
    let mut d = [0u8; 4];
    pack_rgba(&i, &m, &[v], Luminance::Sum, &mut d);
    match i.pixel {
        1 => d[0] as u32,
        2 => u16::from_ne_bytes([d[0], d[1]]) as u32,
        _ => u32::from_ne_bytes(d),
    }
}

#[test]
fn packed_bit_layouts() {
    let (r, g, b, a) = ([1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]);
    assert_eq!(pack_word(GL_RGB, GL_UNSIGNED_BYTE_3_3_2, r), 0xe0);
    assert_eq!(pack_word(GL_RGB, GL_UNSIGNED_BYTE_3_3_2, b), 0x03);
    assert_eq!(pack_word(GL_RGB, GL_UNSIGNED_BYTE_2_3_3_REV, r), 0x07);
    assert_eq!(pack_word(GL_RGB, GL_UNSIGNED_BYTE_2_3_3_REV, b), 0xc0);
    assert_eq!(pack_word(GL_RGB, GL_UNSIGNED_SHORT_5_6_5, r), 0xf800);
    assert_eq!(pack_word(GL_RGB, GL_UNSIGNED_SHORT_5_6_5, g), 0x07e0);
    assert_eq!(pack_word(GL_RGB, GL_UNSIGNED_SHORT_5_6_5_REV, r), 0x001f);
    assert_eq!(pack_word(GL_RGB, GL_UNSIGNED_SHORT_5_6_5_REV, b), 0xf800);
    assert_eq!(pack_word(GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, r), 0xf000);
    assert_eq!(pack_word(GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, a), 0x000f);
    assert_eq!(pack_word(GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4_REV, r), 0x000f);
    assert_eq!(pack_word(GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4_REV, a), 0xf000);
    assert_eq!(pack_word(GL_BGRA, GL_UNSIGNED_SHORT_4_4_4_4, r), 0x00f0);
    assert_eq!(pack_word(GL_BGRA, GL_UNSIGNED_SHORT_4_4_4_4, b), 0xf000);
    assert_eq!(pack_word(GL_BGRA, GL_UNSIGNED_SHORT_4_4_4_4_REV, b), 0x000f);
    assert_eq!(pack_word(GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1, r), 0xf800);
    assert_eq!(pack_word(GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1, a), 0x0001);
    assert_eq!(pack_word(GL_RGBA, GL_UNSIGNED_SHORT_1_5_5_5_REV, r), 0x001f);
    assert_eq!(pack_word(GL_RGBA, GL_UNSIGNED_SHORT_1_5_5_5_REV, a), 0x8000);
    assert_eq!(pack_word(GL_RGBA, GL_UNSIGNED_INT_10_10_10_2, r), 0xffc0_0000);
    assert_eq!(pack_word(GL_RGBA, GL_UNSIGNED_INT_10_10_10_2, a), 0x3);
    assert_eq!(pack_word(GL_RGBA, GL_UNSIGNED_INT_2_10_10_10_REV, r), 0x3ff);
    assert_eq!(pack_word(GL_RGBA, GL_UNSIGNED_INT_2_10_10_10_REV, g), 0xffc00);
    assert_eq!(pack_word(GL_RGBA, GL_UNSIGNED_INT_2_10_10_10_REV, a), 0xc000_0000);
    assert_eq!(pack_word(GL_BGRA, GL_UNSIGNED_INT_2_10_10_10_REV, b), 0x3ff);
    let v = [0x11 as f32 / 255.0, 0x22 as f32 / 255.0, 0x33 as f32 / 255.0, 0x44 as f32 / 255.0];
    assert_eq!(pack_word(GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, v), 0x1122_3344);
    assert_eq!(pack_word(GL_RGBA, GL_UNSIGNED_INT_8_8_8_8_REV, v), 0x4433_2211);
    assert_eq!(pack_word(GL_BGRA, GL_UNSIGNED_INT_8_8_8_8, v), 0x3322_1144);
    assert_eq!(pack_word(GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, v), 0x4411_2233);
    // And back: a word unpacks into the components it was packed from.
    let m = modes();
    for (f, t) in color_pairs().into_iter().filter(|p| p.1 > GL_FLOAT) {
        for c in [r, g, b, a] {
            let w = pack_word(f, t, c);
            let i = img(&m, f, t, 1, 1, 1);
            let mut o = [[0.0; 4]];
            unpack_rgba(&i, &m, &w.to_ne_bytes()[..i.pixel], &mut o);
            let want = if f == GL_RGB { [c[0], c[1], c[2], 1.0] } else { c };
            assert_eq!(o[0], want, "0x{f:04x}/0x{t:04x}");
        }
    }
}

#[test]
fn swap_bytes_reverses_each_element() {
    let mut rng = Rng(77);
    for (f, t) in color_pairs() {
        let plain = modes();
        let swapped = StoreModes { swap_bytes: true, ..plain };
        let i = img(&plain, f, t, 3, 2, 1);
        let src: Vec<[f32; 4]> = (0..i.len()).map(|_| [0; 4].map(|_: i32| (rng.next() % 256) as f32 / 255.0)).collect();
        let (mut a, mut b) = (vec![0u8; i.needed()], vec![0u8; i.needed()]);
        pack_rgba(&i, &plain, &src, Luminance::Sum, &mut a);
        pack_rgba(&i, &swapped, &src, Luminance::Sum, &mut b);
        let elem = match t {
            GL_UNSIGNED_SHORT | GL_SHORT => 2,
            GL_UNSIGNED_INT | GL_INT | GL_FLOAT => 4,
            GL_UNSIGNED_BYTE | GL_BYTE => 1,
            _ => i.pixel,
        };
        let mut a2 = a.clone();
        for c in a2.chunks_exact_mut(elem) {
            c.reverse();
        }
        assert_eq!(a2, b, "0x{f:04x}/0x{t:04x}");
        // Unpacking with the same swap gives the values back.
        let (mut x, mut y) = (vec![[0.0; 4]; i.len()], vec![[0.0; 4]; i.len()]);
        unpack_rgba(&i, &swapped, &b, &mut x);
        unpack_rgba(&i, &plain, &a, &mut y);
        assert_eq!(x, y, "0x{f:04x}/0x{t:04x}");
    }
}

#[test]
fn padding_and_skipped_bytes_are_left_alone() {
    for (f, t) in color_pairs() {
        let m = StoreModes { alignment: 8, row_length: 4, skip_pixels: 1, skip_rows: 1, ..Default::default() };
        let i = img(&m, f, t, 2, 2, 1);
        let mut d = vec![0xeeu8; i.needed() + 8];
        pack_rgba(&i, &m, &[[0.0; 4]; 4], Luminance::Sum, &mut d);
        for (k, &b) in d.iter().enumerate() {
            let inside = k >= i.start && (k - i.start) / i.stride < 2 && (k - i.start) % i.stride < 2 * i.pixel;
            if !inside {
                assert_eq!(b, 0xee, "0x{f:04x}/0x{t:04x}: byte {k}");
            }
        }
        let mut d8 = vec![0xeeu8; i.needed() + 8];
        pack_rgba8(&i, &m, &[0; 4], 2, Luminance::Sum, &mut d8);
        assert_eq!(d8, d, "0x{f:04x}/0x{t:04x}: pack_rgba8 writes what pack_rgba does");
    }
}

// ----- the 8-bit paths --------------------------------------------------------

/// Mesa's widening of a packed field to 8 bits: bit replication.
fn replicate(c: u32, bits: u32) -> u8 {
    let mut r = 0u32;
    let mut s = 8i32;
    while s > 0 {
        s -= bits as i32;
        r |= if s >= 0 { c << s } else { c >> -s };
    }
    r as u8
}

#[test]
fn unpack_rgba8_is_unpack_rgba_rounded() {
    let mut rng = Rng(12345);
    for (f, t) in color_pairs() {
        for swap in [false, true] {
            let m = StoreModes { swap_bytes: swap, alignment: 4, row_length: 9, skip_rows: 1, skip_pixels: 2, ..Default::default() };
            let i = img(&m, f, t, 7, 3, 1);
            let mut src = random_pixels(&i, &m, &mut rng);
            if t == GL_BYTE || t == GL_SHORT || t == GL_INT {
                src.iter_mut().for_each(|b| *b = rng.next() as u8); // negative values too
            }
            let mut rgba = vec![[0.0; 4]; i.len()];
            unpack_rgba(&i, &m, &src, &mut rgba);
            let mut texels = vec![0u32; i.len()];
            unpack_rgba8(&i, &m, &src, &mut texels);
            let widen = matches!(t, GL_UNSIGNED_SHORT_5_6_5 | GL_UNSIGNED_SHORT_5_6_5_REV | GL_UNSIGNED_SHORT_5_5_5_1 | GL_UNSIGNED_SHORT_1_5_5_5_REV);
            for (k, (v, &tx)) in rgba.iter().zip(&texels).enumerate() {
                let rounded = v.map(|c| (c * 255.0).round_ties_even() as u8);
                let got = tx.to_le_bytes();
                if widen {
                    // Replication of the field: differs from rounding by at most 1.
                    for c in 0..4 {
                        assert!(got[c].abs_diff(rounded[c]) <= 1, "0x{f:04x}/0x{t:04x} pixel {k}: {got:?} vs {rounded:?}");
                    }
                } else {
                    assert_eq!(got, rounded, "0x{f:04x}/0x{t:04x} swap {swap} pixel {k}");
                }
            }
        }
    }
    // The replication Mesa does: 5-bit 3 → 24 (rounding: 25), 6-bit 11 → 44 (45).
    let m = modes();
    let i = img(&m, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, 1, 1, 1);
    let mut o = [0u32];
    unpack_rgba8(&i, &m, &((3u16 << 11) | (11 << 5) | 29).to_ne_bytes(), &mut o);
    assert_eq!(o[0].to_le_bytes(), [24, 44, 239, 255]);
    for bits in [1, 2, 3, 4] {
        for c in 0..(1u32 << bits) {
            assert_eq!(replicate(c, bits) as f32, (c as f32 * 255.0 / ((1 << bits) - 1) as f32).round(), "{bits} bits");
        }
    }
    // Mesa's measured 565 → RGBA8 texels.
    let words: [u16; 4] = [(3 << 11) | (5 << 5) | 3, (1 << 11) | (33 << 5) | 29, (30 << 11) | (62 << 5) | 2, 0xffff];
    let i = img(&m, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, 4, 1, 1);
    let bytes: Vec<u8> = words.iter().flat_map(|w| w.to_ne_bytes()).collect();
    let mut o = [0u32; 4];
    unpack_rgba8(&i, &m, &bytes, &mut o);
    let got: Vec<[u8; 4]> = o.iter().map(|t| t.to_le_bytes()).collect();
    assert_eq!(got, [[24, 20, 24, 255], [8, 134, 239, 255], [247, 251, 16, 255], [255; 4]]);
}

#[test]
fn pack_rgba8_is_pack_rgba_of_the_texels() {
    let mut rng = Rng(999);
    for (f, t) in color_pairs() {
        for swap in [false, true] {
            let m = StoreModes { swap_bytes: swap, alignment: 8, row_length: 6, skip_rows: 2, skip_pixels: 1, ..Default::default() };
            let i = img(&m, f, t, 5, 3, 1);
            // Texels in rows of 8 (a wider framebuffer).
            let texels: Vec<u32> = (0..8 * 3).map(|_| rng.next()).collect();
            let floats: Vec<[f32; 4]> = (0..3).flat_map(|y| (0..5).map(move |x| (y, x))).map(|(y, x)| texels[y * 8 + x].to_le_bytes().map(|c| c as f32 * (1.0 / 255.0))).collect();
            if matches!(t, GL_UNSIGNED_INT_10_10_10_2 | GL_UNSIGNED_INT_2_10_10_10_REV) {
                continue; // 8-bit texels widen to 10 bits by replication, floats by rounding
            }
            for lum in [Luminance::Sum, Luminance::Red] {
                let (mut a, mut b) = (vec![0x5au8; i.needed()], vec![0x5au8; i.needed()]);
                pack_rgba8(&i, &m, &texels, 8, lum, &mut a);
                pack_rgba(&i, &m, &floats, lum, &mut b);
                if !swap {
                    // (The 32-bit types: within the f32 precision of the floats.)
                    assert_same_client(&i, false, &a, &b, &format!("0x{f:04x}/0x{t:04x} {lum:?}"));
                } else if !matches!(t, GL_UNSIGNED_INT | GL_INT) {
                    assert_eq!(a, b, "0x{f:04x}/0x{t:04x} swap {lum:?}");
                }
            }
        }
    }
    // 10-bit fields from texels: replication (Mesa), 0x80 → 0x202, 0xff → 0x3ff.
    let m = modes();
    let i = img(&m, GL_RGBA, GL_UNSIGNED_INT_2_10_10_10_REV, 1, 1, 1);
    let mut d = [0u8; 4];
    pack_rgba8(&i, &m, &[u32::from_le_bytes([0x80, 0xff, 0x01, 0xff])], 1, Luminance::Sum, &mut d);
    assert_eq!(u32::from_ne_bytes(d), 0x202 | 0x3ff << 10 | 0x004 << 20 | 3 << 30);
}

#[test]
fn conversions_measured_in_mesa() {
    let m = modes();
    // Floats to 8 bits: round half to even of the f32 product.
    let i = img(&m, GL_RGBA, GL_FLOAT, 2, 1, 1);
    let fl: [f32; 8] = [0.5 / 255.0, 1.5 / 255.0, 2.5 / 255.0, 127.5 / 255.0, 128.5 / 255.0, 0.4999 / 255.0, -0.1, 1.1];
    let src: Vec<u8> = fl.iter().flat_map(|v| v.to_ne_bytes()).collect();
    let mut o = [0u32; 2];
    unpack_rgba8(&i, &m, &src, &mut o);
    assert_eq!([o[0].to_le_bytes(), o[1].to_le_bytes()], [[0, 2, 2, 128], [128, 0, 0, 255]]);
    // UNSIGNED_SHORT to 8 bits rounds.
    let i = img(&m, GL_RGBA, GL_UNSIGNED_SHORT, 2, 1, 1);
    let us: [u16; 8] = [0x10a0, 0x10ff, 0xf010, 0x807f, 0x8080, 0x7f80, 0x00ff, 0xff00];
    let src: Vec<u8> = us.iter().flat_map(|v| v.to_ne_bytes()).collect();
    unpack_rgba8(&i, &m, &src, &mut o);
    assert_eq!([o[0].to_le_bytes(), o[1].to_le_bytes()], [[17, 17, 239, 128], [128, 127, 1, 254]]);
    // Signed components: c / 127 (64 → 0.50394, to 8 bits 129; 1 → 2), negatives clamp to 0.
    let i = img(&m, GL_RGBA, GL_BYTE, 2, 1, 1);
    let b: [i8; 8] = [-128, -127, -64, -1, 0, 1, 64, 127];
    let src: Vec<u8> = b.iter().map(|&v| v as u8).collect();
    let mut f = [[0.0; 4]; 2];
    unpack_rgba(&i, &m, &src, &mut f);
    assert_eq!(f[1], [0.0, 1.0 / 127.0, 64.0 / 127.0, 1.0]);
    assert_eq!(f[0], [0.0; 4]);
    unpack_rgba8(&i, &m, &src, &mut o);
    assert_eq!(o[1].to_le_bytes(), [0, 2, 129, 255]);
    let i = img(&m, GL_RGBA, GL_SHORT, 1, 1, 1);
    let src: Vec<u8> = [16384i16, 1, 32767, -5].iter().flat_map(|v| v.to_ne_bytes()).collect();
    unpack_rgba(&i, &m, &src, &mut f[..1]);
    assert_eq!(f[0], [16384.0 / 32767.0, 1.0 / 32767.0, 1.0, 0.0]);
    // Packing floats into signed and packed types.
    let pack = |t: u32, v: [f32; 4]| {
        let i = img(&m, GL_RGBA, t, 1, 1, 1);
        let mut d = [0u8; 16];
        pack_rgba(&i, &m, &[v], Luminance::Sum, &mut d);
        d
    };
    assert_eq!(pack(GL_BYTE, [0.5, 0.25, 0.75, 0.1])[..4], [64, 32, 95, 13]);
    assert_eq!(pack(GL_BYTE, [0.5 / 127.0, 1.5 / 127.0, 2.5 / 127.0, 1.0])[..4], [0, 2, 2, 127]);
    let s = pack(GL_SHORT, [0.5, 0.001, 0.5 / 127.0, 1.0]);
    let s: Vec<i16> = s.chunks_exact(2).take(4).map(|c| i16::from_ne_bytes([c[0], c[1]])).collect();
    assert_eq!(s, [16384, 33, 129, 32767]);
    let u = pack(GL_UNSIGNED_SHORT, [0.5, 0.001, 0.75, 1.0]);
    let u: Vec<u16> = u.chunks_exact(2).take(4).map(|c| u16::from_ne_bytes([c[0], c[1]])).collect();
    assert_eq!(u, [32768, 66, 49151, 65535]);
    let n = pack(GL_INT, [0.5, 0.001, 0.0, 1.0]);
    let n: Vec<i32> = n.chunks_exact(4).map(|c| i32::from_ne_bytes(c.try_into().unwrap())).collect();
    assert_eq!(n, [1073741824, 2147484, 0, 2147483647]);
    assert_eq!(pack_word(GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, [0.5, 0.0, 1.0, 0.0]), 0x80f0);
    assert_eq!(pack_word(GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, [0.25, 0.0, 0.75, 0.001]), 0x40b0);
    assert_eq!(pack_word(GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, [0.0, 0.0, 0.0, 0.1]), 0x0002);
    // glReadPixels of framebuffer bytes (readpixels_formats): 185 151 68 164.
    let tex = [u32::from_le_bytes([185, 151, 68, 164])];
    let read = |t: u32| {
        let i = img(&m, GL_RGBA, t, 1, 1, 1);
        let mut d = [0u8; 16];
        pack_rgba8(&i, &m, &tex, 1, Luminance::Sum, &mut d);
        d
    };
    let us: Vec<u16> = read(GL_UNSIGNED_SHORT).chunks_exact(2).take(4).map(|c| u16::from_ne_bytes([c[0], c[1]])).collect();
    assert_eq!(us, [47545, 38807, 17476, 42148]);
    let s: Vec<i16> = read(GL_SHORT).chunks_exact(2).take(4).map(|c| i16::from_ne_bytes([c[0], c[1]])).collect();
    assert_eq!(s, [23772, 19403, 8738, 21074]);
    assert_eq!(read(GL_BYTE)[..4], [92, 75, 34, 82]);
    let ui: Vec<u32> = read(GL_UNSIGNED_INT).chunks_exact(4).map(|c| u32::from_ne_bytes(c.try_into().unwrap())).collect();
    assert_eq!(ui, [3115956665, 2543294359, 1145324612, 2762253476]);
    let fl: Vec<f32> = read(GL_FLOAT).chunks_exact(4).map(|c| f32::from_ne_bytes(c.try_into().unwrap())).collect();
    assert_eq!(fl, [185.0 / 255.0, 151.0 / 255.0, 68.0 / 255.0, 164.0 / 255.0]);
    let tex = [u32::from_le_bytes([128, 1, 64, 255])];
    let i = img(&m, GL_RGBA, GL_INT, 1, 1, 1);
    let mut d = [0u8; 16];
    pack_rgba8(&i, &m, &tex, 1, Luminance::Sum, &mut d);
    let n: Vec<i32> = d.chunks_exact(4).map(|c| i32::from_ne_bytes(c.try_into().unwrap())).collect();
    assert_eq!(n, [1077952576, 8421504, 538976288, 2147483647]);
}

// ----- depth and stencil -------------------------------------------------------

fn depth_of(t: u32, bytes: &[u8], n: usize) -> Vec<f32> {
    let m = modes();
    let i = img(&m, GL_DEPTH_COMPONENT, t, n, 1, 1);
    let mut o = vec![0.0; n];
    unpack_depth(&i, &m, bytes, &mut o);
    o
}

#[test]
fn depth_unpacks_as_mesa() {
    let b: Vec<u8> = [-128i8, -1, 0, 1, 64, 127].iter().map(|&v| v as u8).collect();
    assert_eq!(depth_of(GL_BYTE, &b, 6), [0.0, 0.0, 0.0, 3.0 / 255.0, 129.0 / 255.0, 1.0]);
    let s: Vec<u8> = [-32768i16, 0, 1, 16384, 32767].iter().flat_map(|v| v.to_ne_bytes()).collect();
    assert_eq!(depth_of(GL_SHORT, &s, 5), [0.0, 0.0, 3.0 / 65535.0, 32769.0 / 65535.0, 1.0]);
    let n: Vec<u8> = [-5i32, 0, 1073741824, i32::MAX].iter().flat_map(|v| v.to_ne_bytes()).collect();
    assert_eq!(depth_of(GL_INT, &n, 4), [0.0, 0.0, 0.5, 1.0]);
    assert_eq!(depth_of(GL_UNSIGNED_BYTE, &[0, 1, 255], 3), [0.0, 1.0 / 255.0, 1.0]);
    let u: Vec<u8> = [0u16, 32768, 65535].iter().flat_map(|v| v.to_ne_bytes()).collect();
    assert_eq!(depth_of(GL_UNSIGNED_SHORT, &u, 3), [0.0, 32768.0 / 65535.0, 1.0]);
    let u: Vec<u8> = [0u32, 0x8000_0000, u32::MAX].iter().flat_map(|v| v.to_ne_bytes()).collect();
    assert_eq!(depth_of(GL_UNSIGNED_INT, &u, 3), [0.0, 0.5, 1.0]);
    let f: Vec<u8> = [-1.0f32, 0.25, 2.0, f32::NAN].iter().flat_map(|v| v.to_ne_bytes()).collect();
    assert_eq!(depth_of(GL_FLOAT, &f, 4), [0.0, 0.25, 1.0, 0.0]);
    let swapped = StoreModes { swap_bytes: true, ..modes() };
    let i = img(&swapped, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, 1, 1, 1);
    let mut o = [0.0];
    unpack_depth(&i, &swapped, &0xff00u16.swap_bytes().to_ne_bytes(), &mut o);
    assert_eq!(o, [0xff00 as f32 / 65535.0]);
}

#[test]
fn depth_packs_as_mesa_and_round_trips() {
    let m = modes();
    let pack = |t: u32, d: f32| {
        let i = img(&m, GL_DEPTH_COMPONENT, t, 1, 1, 1);
        let mut o = [0u8; 4];
        pack_depth(&i, &m, &[d], &mut o);
        o
    };
    assert_eq!(pack(GL_BYTE, 0.3)[0], 37);
    assert_eq!(i16::from_ne_bytes(pack(GL_SHORT, 0.3)[..2].try_into().unwrap()), 9829);
    assert_eq!(i16::from_ne_bytes(pack(GL_SHORT, 0.25)[..2].try_into().unwrap()), 8191);
    assert_eq!(i16::from_ne_bytes(pack(GL_SHORT, 1.0)[..2].try_into().unwrap()), 32767);
    assert_eq!(pack(GL_BYTE, 0.0)[0], 0);
    assert_eq!(pack(GL_UNSIGNED_BYTE, 0.3)[0], 77);
    assert_eq!(f32::from_ne_bytes(pack(GL_FLOAT, 0.3)), 0.3);
    // From a 24-bit buffer (readpixels_formats: 0.75 cleared).
    let i = img(&m, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, 2, 1, 1);
    let mut o = [0u8; 8];
    pack_depth_fixed(&i, &m, &[0xbf_ffff, 0xff_ffff], 2, 0xff_ffff, &mut o);
    assert_eq!([u32::from_ne_bytes(o[..4].try_into().unwrap()), u32::from_ne_bytes(o[4..].try_into().unwrap())], [3221225407, u32::MAX]);
    // Unsigned types round trip.
    for (t, vals) in [(GL_UNSIGNED_BYTE, vec![0u32, 1, 77, 255]), (GL_UNSIGNED_SHORT, vec![0, 1, 40000, 65535])] {
        let i = img(&m, GL_DEPTH_COMPONENT, t, 4, 1, 1);
        let src: Vec<u8> = vals.iter().flat_map(|&v| if t == GL_UNSIGNED_BYTE { vec![v as u8] } else { (v as u16).to_ne_bytes().to_vec() }).collect();
        let mut d = [0.0; 4];
        unpack_depth(&i, &m, &src, &mut d);
        let mut back = vec![0u8; src.len()];
        pack_depth(&i, &m, &d, &mut back);
        assert_eq!(back, src, "0x{t:04x}");
    }
}

#[test]
fn stencil_indices_and_bitmaps() {
    let m = modes();
    // Unpack: integers as they are, masked to 8 bits; floats truncate.
    let one = |t: u32, bytes: &[u8]| {
        let i = img(&m, GL_STENCIL_INDEX, t, 1, 1, 1);
        let mut o = [0u8];
        unpack_stencil(&i, &m, bytes, &mut o);
        o[0]
    };
    assert_eq!(one(GL_BYTE, &[0xff]), 255);
    assert_eq!(one(GL_UNSIGNED_SHORT, &0x1234u16.to_ne_bytes()), 0x34);
    assert_eq!(one(GL_INT, &(-2i32).to_ne_bytes()), 254);
    assert_eq!(one(GL_FLOAT, &3.7f32.to_ne_bytes()), 3);
    // Pack: masked by the type (table 4.7), as Mesa's glReadPixels of 0x85.
    let pack = |t: u32| {
        let i = img(&m, GL_STENCIL_INDEX, t, 1, 1, 1);
        let mut o = [0u8; 4];
        pack_stencil(&i, &m, &[0x85], 1, &mut o);
        o
    };
    assert_eq!(pack(GL_BYTE)[0], 5);
    assert_eq!(pack(GL_UNSIGNED_BYTE)[0], 0x85);
    assert_eq!(i16::from_ne_bytes(pack(GL_SHORT)[..2].try_into().unwrap()), 133);
    assert_eq!(u32::from_ne_bytes(pack(GL_UNSIGNED_INT)), 133);
    assert_eq!(f32::from_ne_bytes(pack(GL_FLOAT)), 133.0);
    // Bitmaps: 10 pixels from bit 3 (skip_pixels 3), MSB first and LSB first.
    for lsb in [false, true] {
        let bm = StoreModes { alignment: 1, skip_pixels: 3, lsb_first: lsb, ..Default::default() };
        let i = img(&bm, GL_STENCIL_INDEX, GL_BITMAP, 10, 2, 1);
        assert_eq!((i.stride, i.start, i.first_bit, i.span), (2, 0, 3, 4));
        let bits: [u8; 20] = [1, 0, 1, 1, 0, 0, 0, 1, 1, 0, 0, 1, 1, 1, 1, 0, 0, 0, 0, 1];
        let mut d = [0b1010_1010u8, 0b0101_0101, 0b1111_0000, 0b0000_1111];
        let before = d;
        pack_stencil(&i, &bm, &bits.map(|b| b | 0x10), 10, &mut d);
        // Bits outside the image keep their values (13..16 of each row: a row is 13 bits).
        for (k, (&a, &b)) in d.iter().zip(&before).enumerate() {
            for bit in 0..8 {
                let pos = if lsb { bit } else { 7 - bit }; // pixel order within the byte
                let p = (k % 2) * 8 + pos;
                if !(3..13).contains(&p) {
                    assert_eq!(a & (1 << bit), b & (1 << bit), "lsb {lsb} byte {k} bit {bit}");
                }
            }
        }
        let mut back = [9u8; 20];
        unpack_stencil(&i, &bm, &d, &mut back);
        assert_eq!(back, bits, "lsb {lsb}");
        // Pixel 0 of a row is bit 3 of its first byte from the LSB (lsb_first) or from the MSB.
        let first = if lsb { 1 << 3 } else { 1 << 4 };
        assert_eq!(d[0] & first != 0, bits[0] == 1, "lsb {lsb}");
    }
    // Colour index bitmaps unpack too (to the maps' colour).
    let i = img(&m, GL_COLOR_INDEX, GL_BITMAP, 8, 1, 1);
    let mut o = [[1.0; 4]; 8];
    unpack_rgba(&i, &m, &[0xff], &mut o);
    assert_eq!(o, [[0.0; 4]; 8]);
}

// ----- speed ----------------------------------------------------------------

/// `cargo test --release --lib pixels::tests::unpack_speed -- --ignored --nocapture`
#[test]
#[ignore]
fn unpack_speed() {
    use std::time::Instant;
    let (w, h) = (1024, 1024);
    let m = StoreModes::default();
    let src: Vec<u8> = (0..w * h * 4).map(|i| (i * 7) as u8).collect();
    let mut texels = vec![0u32; w * h];
    let mut copy = vec![0u8; w * h * 4];
    let best = |f: &mut dyn FnMut()| {
        (0..30)
            .map(|_| {
                let t = Instant::now();
                f();
                t.elapsed().as_secs_f64()
            })
            .fold(f64::MAX, f64::min)
    };
    let t_copy = best(&mut || {
        copy.copy_from_slice(&src);
        std::hint::black_box(&copy);
    });
    for (f, t, name) in [
        (GL_RGBA, GL_UNSIGNED_BYTE, "RGBA/UNSIGNED_BYTE"),
        (GL_BGRA, GL_UNSIGNED_BYTE, "BGRA/UNSIGNED_BYTE"),
        (GL_RGBA, GL_UNSIGNED_INT_8_8_8_8_REV, "RGBA/8_8_8_8_REV"),
        (GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, "RGBA/8_8_8_8"),
        (GL_RGB, GL_UNSIGNED_BYTE, "RGB/UNSIGNED_BYTE"),
        (GL_BGR, GL_UNSIGNED_BYTE, "BGR/UNSIGNED_BYTE"),
        (GL_LUMINANCE, GL_UNSIGNED_BYTE, "LUMINANCE/UNSIGNED_BYTE"),
        (GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, "LUMINANCE_ALPHA/UNSIGNED_BYTE"),
        (GL_ALPHA, GL_UNSIGNED_BYTE, "ALPHA/UNSIGNED_BYTE"),
        (GL_RGB, GL_UNSIGNED_SHORT_5_6_5, "RGB/5_6_5"),
        (GL_RGBA, GL_FLOAT, "RGBA/FLOAT (float path, 1024x256)"),
    ] {
        let i = img(&m, f, t, w, if t == GL_FLOAT { h / 4 } else { h }, 1);
        let n = i.len();
        let t_unpack = best(&mut || {
            unpack_rgba8(&i, &m, &src, &mut texels[..n]);
            std::hint::black_box(&texels);
        });
        let per_px = t_copy * n as f64 / (w * h) as f64;
        println!("unpack_rgba8 {name}: {:.3} ms, {:.2}x a memcpy of 4 bytes per pixel", t_unpack * 1e3, t_unpack / per_px);
    }
    let i = img(&m, GL_RGBA, GL_UNSIGNED_BYTE, w, h, 1);
    let t_unpack = best(&mut || {
        unpack_rgba8(&i, &m, &src, &mut texels);
        std::hint::black_box(&texels);
    });
    let t_pack = best(&mut || {
        pack_rgba8(&i, &m, &texels, w, Luminance::Sum, &mut copy);
        std::hint::black_box(&copy);
    });
    println!(
        "RGBA/UNSIGNED_BYTE 1024x1024: unpack {:.3} ms, pack {:.3} ms, memcpy {:.3} ms: unpack/memcpy = {:.2}, pack/memcpy = {:.2}",
        t_unpack * 1e3,
        t_pack * 1e3,
        t_copy * 1e3,
        t_unpack / t_copy,
        t_pack / t_copy
    );
    assert!(t_unpack < 2.0 * t_copy, "unpack {t_unpack} s vs memcpy {t_copy} s");
}

// ----- against the tex_formats reference ----------------------------------------

/// The 4x2 image of capi-tests/tex_formats.c in format `f` and type `t`.
fn tex_formats_image(f: u32, t: u32) -> Vec<u8> {
    const V: [[f64; 4]; 8] = [
        [0.0, 1.0, 0.5, 1.0],
        [0.13, 0.29, 0.71, 0.87],
        [0.93, 0.41, 0.07, 0.33],
        [0.61, 0.77, 0.23, 0.05],
        [0.37, 0.09, 0.83, 0.59],
        [0.19, 0.67, 0.47, 0.97],
        [0.79, 0.53, 0.31, 0.17],
        [0.43, 0.89, 0.63, 0.71],
    ];
    let value = |p: usize, c: usize| match (p, c, t) {
        (6, 0, GL_BYTE | GL_SHORT | GL_INT) => -0.6,
        (6, 0, GL_FLOAT) => 1.5,
        (7, 1, GL_FLOAT) => -0.25,
        _ => V[p][c],
    };
    let i = img(&StoreModes::default(), f, t, 4, 2, 1);
    let mut out = Vec::new();
    for p in 0..8 {
        if let format::Ty::Packed { size, fields, rev } = i.ty_info {
            let n = fields.len();
            let mut shift: u32 = fields.iter().map(|&b| b as u32).sum();
            let mut w = 0u32;
            for (k, &bits) in fields.iter().enumerate() {
                shift -= bits as u32;
                let comp = if rev { n - 1 - k } else { k };
                w |= ((value(p, comp).clamp(0.0, 1.0) * ((1u32 << bits) - 1) as f64).round() as u32) << shift;
            }
            out.extend_from_slice(&w.to_ne_bytes()[..size as usize]);
            continue;
        }
        for c in 0..i.components() {
            let v = value(p, c);
            match t {
                GL_UNSIGNED_BYTE => out.push((v.clamp(0.0, 1.0) * 255.0).round() as u8),
                GL_BYTE => out.push((v.clamp(-1.0, 1.0) * 127.0).round() as i8 as u8),
                GL_UNSIGNED_SHORT => out.extend_from_slice(&((v.clamp(0.0, 1.0) * 65535.0).round() as u16).to_ne_bytes()),
                GL_SHORT => out.extend_from_slice(&((v.clamp(-1.0, 1.0) * 32767.0).round() as i16).to_ne_bytes()),
                GL_UNSIGNED_INT => out.extend_from_slice(&((v.clamp(0.0, 1.0) * 4294967295.0).round() as u32).to_ne_bytes()),
                GL_INT => out.extend_from_slice(&((v.clamp(-1.0, 1.0) * 2147483647.0).round() as i32).to_ne_bytes()),
                _ => out.extend_from_slice(&(v as f32).to_ne_bytes()),
            }
        }
    }
    out
}

/// unpack_rgba8 gives Mesa's RGBA8 texels for every legal format/type pair
/// (sections A and B of capi-tests/ref/tex_formats.txt: GL_RGBA8 read back
/// as RGBA/UNSIGNED_BYTE), and unpack_rgba the GL_RGBA16 values of section
/// C within the log's 4 decimals.
#[test]
fn unpack_matches_mesa_tex_formats_reference() {
    let names: Vec<(&str, u32)> = [
        ("GL_RGB", GL_RGB), ("GL_RGBA", GL_RGBA), ("GL_BGR", GL_BGR), ("GL_BGRA", GL_BGRA), ("GL_RED", GL_RED), ("GL_GREEN", GL_GREEN),
        ("GL_BLUE", GL_BLUE), ("GL_ALPHA", GL_ALPHA), ("GL_LUMINANCE", GL_LUMINANCE), ("GL_LUMINANCE_ALPHA", GL_LUMINANCE_ALPHA),
        ("GL_UNSIGNED_BYTE", GL_UNSIGNED_BYTE), ("GL_BYTE", GL_BYTE), ("GL_UNSIGNED_SHORT", GL_UNSIGNED_SHORT), ("GL_SHORT", GL_SHORT),
        ("GL_UNSIGNED_INT", GL_UNSIGNED_INT), ("GL_INT", GL_INT), ("GL_FLOAT", GL_FLOAT),
        ("GL_UNSIGNED_BYTE_3_3_2", GL_UNSIGNED_BYTE_3_3_2), ("GL_UNSIGNED_BYTE_2_3_3_REV", GL_UNSIGNED_BYTE_2_3_3_REV),
        ("GL_UNSIGNED_SHORT_5_6_5", GL_UNSIGNED_SHORT_5_6_5), ("GL_UNSIGNED_SHORT_5_6_5_REV", GL_UNSIGNED_SHORT_5_6_5_REV),
        ("GL_UNSIGNED_SHORT_4_4_4_4", GL_UNSIGNED_SHORT_4_4_4_4), ("GL_UNSIGNED_SHORT_4_4_4_4_REV", GL_UNSIGNED_SHORT_4_4_4_4_REV),
        ("GL_UNSIGNED_SHORT_5_5_5_1", GL_UNSIGNED_SHORT_5_5_5_1), ("GL_UNSIGNED_SHORT_1_5_5_5_REV", GL_UNSIGNED_SHORT_1_5_5_5_REV),
        ("GL_UNSIGNED_INT_8_8_8_8", GL_UNSIGNED_INT_8_8_8_8), ("GL_UNSIGNED_INT_8_8_8_8_REV", GL_UNSIGNED_INT_8_8_8_8_REV),
        ("GL_UNSIGNED_INT_10_10_10_2", GL_UNSIGNED_INT_10_10_10_2), ("GL_UNSIGNED_INT_2_10_10_10_REV", GL_UNSIGNED_INT_2_10_10_10_REV),
    ]
    .into();
    let e = |n: &str| names.iter().find(|p| p.0 == n).unwrap_or_else(|| panic!("{n}")).1;
    let text = include_str!("../../capi-tests/ref/tex_formats.txt");
    let m = StoreModes::default();
    let (mut b, mut c) = (0, 0);
    for line in text.lines() {
        let Some((head, rest)) = line.split_once(": GL_NO_ERROR ") else { continue };
        let Some((internal, src)) = head.split_once(" <- ") else { continue };
        let Some((f, t)) = src.split_once('/') else { continue };
        let (f, t) = (e(f), e(t));
        let i = img(&m, f, t, 4, 2, 1);
        let bytes = tex_formats_image(f, t);
        let nums = |tag: &str| -> Vec<f64> {
            let s = rest.split(" (").find_map(|s| s.trim_start_matches(") ").strip_prefix(tag)).unwrap_or_else(|| panic!("{line}"));
            s.split_whitespace().map(|x| x.parse().unwrap()).collect()
        };
        if internal == "GL_RGBA8" && rest.starts_with("ub ") {
            let mut texels = [0u32; 8];
            unpack_rgba8(&i, &m, &bytes, &mut texels);
            let got: Vec<f64> = texels.iter().flat_map(|t| t.to_le_bytes()).map(|c| c as f64).collect();
            assert_eq!(got, nums("ub "), "{head}");
            b += 1;
        }
        if internal == "GL_RGBA16" && rest.starts_with("f ") {
            let mut v = [[0.0f32; 4]; 8];
            unpack_rgba(&i, &m, &bytes, &mut v);
            let got: Vec<f64> = v.iter().flatten().map(|&c| c as f64).collect();
            for (k, (g, w)) in got.iter().zip(nums("f ")).enumerate() {
                assert!((g - w).abs() < 1e-4 + 1e-6, "{head}: component {k}: {g} vs {w}");
            }
            c += 1;
        }
    }
    assert_eq!((b, c), (100, 6), "lines checked (sections A and B; C)");
}

// ----- glReadPixels on the module ------------------------------------------------

#[test]
fn read_pixels_stencil_bitmap_depth_and_clipping() {
    use crate::{ClearMask, Context};
    let mut c = Context::with_buffers(4, 3, 24, 8, 0);
    c.clear_stencil(0x85);
    c.clear_depth(0.3);
    c.clear_color(1.0, 0.5, 0.25, 1.0);
    c.clear(ClearMask::COLOR | ClearMask::DEPTH | ClearMask::STENCIL);
    // Stencil as BITMAP: bit 0 of each index, MSB first; the rest of the byte kept.
    c.pixel_store(GL_PACK_ALIGNMENT, 1);
    let mut b = [0x0fu8; 2];
    c.read_pixels(0, 0, 3, 1, GL_STENCIL_INDEX, GL_BITMAP, &mut b);
    assert_eq!(b, [0xef, 0x0f]);
    assert_eq!(c.get_error(), None);
    // Signed depth as Mesa; stencil masked by the type.
    let mut d = [0u8; 1];
    c.read_pixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_BYTE, &mut d);
    assert_eq!(d, [37]);
    c.read_pixels(0, 0, 1, 1, GL_STENCIL_INDEX, GL_BYTE, &mut d);
    assert_eq!(d, [5]);
    // A region partly outside the window: only the inside is written.
    let mut px = [0xeeu8; 3 * 2 * 3];
    c.read_pixels(2, 2, 3, 2, GL_RGB, GL_UNSIGNED_BYTE, &mut px);
    assert_eq!(&px[..6], &[255, 128, 64, 255, 128, 64]);
    assert!(px[6..].iter().all(|&b| b == 0xee), "{px:?}");
    // Errors: COLOR_INDEX from RGBA, BITMAP with RGBA, a packed type that does not fit.
    c.read_pixels(0, 0, 1, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, &mut px);
    assert_eq!(c.get_error(), Some(GlError::InvalidOperation));
    c.read_pixels(0, 0, 1, 1, GL_RGBA, GL_BITMAP, &mut px);
    assert_eq!(c.get_error(), Some(GlError::InvalidEnum));
    c.read_pixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, &mut px);
    assert_eq!(c.get_error(), Some(GlError::InvalidOperation));
    let mut none = Context::with_buffers(2, 2, 0, 0, 0);
    none.read_pixels(0, 0, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &mut px);
    assert_eq!(none.get_error(), Some(GlError::InvalidOperation));
}
