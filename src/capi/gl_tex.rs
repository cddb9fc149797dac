//! Texturing entry points (OpenGL 1.5 §3.8, §2.11.4, §2.7, §6.1.4): texture
//! objects, images, parameters, environment, coordinate generation,
//! multitexture, and the suffixed forms of the extensions that became these
//! (ARB_multitexture, EXT_texture_object, EXT_texture3D, EXT_copy_texture,
//! EXT_subtexture, ARB_texture_compression).
//!
//! Pointers: client images are bounded by the size the format, type and
//! unpack (or pack) modes give; NULL image data allocates an image of
//! undefined (zero) texels as the spec says; NULL parameter pointers record
//! GL_INVALID_VALUE, and out-parameters are always written (zeros on error).

use super::{gl, with_current};
use crate::enums::*;
use crate::error::GlError;
use crate::Context;
use std::ffi::c_void;

type GLenum = u32;
type GLint = i32;
type GLuint = u32;
type GLsizei = i32;
type GLfloat = f32;
type GLdouble = f64;
type GLboolean = u8;
type GLclampf = f32;

/// Whether `pname` of glTexParameter/glTexEnv holds a colour (integers map to [-1, 1]).
fn is_color(pname: GLenum) -> bool {
    matches!(pname, GL_TEXTURE_BORDER_COLOR | GL_TEXTURE_ENV_COLOR)
}

/// Values of a texture parameter, environment or texgen name.
fn count(pname: GLenum) -> usize {
    match pname {
        GL_TEXTURE_BORDER_COLOR | GL_TEXTURE_ENV_COLOR | GL_OBJECT_PLANE | GL_EYE_PLANE => 4,
        _ => 1,
    }
}

fn int_param(pname: GLenum, v: GLint) -> f32 {
    super::int_param_value(is_color(pname), v)
}

fn to_int(pname: GLenum, v: f32) -> GLint {
    super::int_query_value(is_color(pname), v)
}

/// Reads a parameter vector and calls `f`; NULL records GL_INVALID_VALUE.
///
/// # Safety
/// A non-null `p` points to `count(pname)` values.
unsafe fn with_values<T: Copy>(pname: GLenum, p: *const T, conv: impl Fn(T) -> f32, f: impl FnOnce(&mut Context, &[f32])) {
    if p.is_null() {
        gl(|c| c.gl_error(GlError::InvalidValue, "NULL parameter pointer"));
        return;
    }
    let n = count(pname);
    let mut v = [0.0f32; 4];
    for (k, slot) in v.iter_mut().enumerate().take(n) {
        // SAFETY: the caller's contract.
        *slot = conv(unsafe { p.add(k).read_unaligned() });
    }
    gl(|c| f(c, &v[..n]));
}

/// Writes a query's values (zeros on error) to `out`.
///
/// # Safety
/// A non-null `out` has room for `count(pname)` values.
unsafe fn write_out<T: Copy + Default>(out: *mut T, pname: GLenum, vals: Option<Vec<f32>>, conv: impl Fn(f32) -> T) {
    if out.is_null() {
        gl(|c| c.gl_error(GlError::InvalidValue, "NULL out-parameter"));
        return;
    }
    match vals {
        Some(v) => {
            for (k, x) in v.iter().enumerate() {
                // SAFETY: room for the values, by contract.
                unsafe { out.add(k).write_unaligned(conv(*x)) };
            }
        }
        None => {
            for k in 0..count(pname) {
                // SAFETY: as above.
                unsafe { out.add(k).write_unaligned(T::default()) };
            }
        }
    }
}

/// The client bytes of an image argument: `len` bytes at `p`, or None.
///
/// # Safety
/// A non-null `p` points to at least `len` readable bytes (the image the
/// format, type, size and unpack modes describe).
pub(super) unsafe fn image_slice<'a>(p: *const c_void, len: Option<usize>) -> Option<&'a [u8]> {
    match (p.is_null(), len) {
        (false, Some(n)) => {
            // SAFETY: the caller's contract: the image's bytes are readable.
            Some(unsafe { std::slice::from_raw_parts(p as *const u8, n) })
        }
        _ => None,
    }
}

// ----- objects ---------------------------------------------------------------

/// glGenTextures.
#[no_mangle]
pub unsafe extern "C" fn glGenTextures(n: GLsizei, textures: *mut GLuint) {
    if n > 0 && textures.is_null() {
        gl(|c| c.gl_error(GlError::InvalidValue, "glGenTextures: NULL names"));
        return;
    }
    // Without a context (or on an error) the n names are written as 0.
    let names = with_current(|c| c.gen_textures(n)).unwrap_or_default();
    for k in 0..n.max(0) as usize {
        let name = names.get(k).copied().unwrap_or(0);
        // SAFETY: the caller's contract: room for n names.
        unsafe { textures.add(k).write_unaligned(name) };
    }
}
/// glDeleteTextures.
#[no_mangle]
pub unsafe extern "C" fn glDeleteTextures(n: GLsizei, textures: *const GLuint) {
    if n < 0 {
        gl(|c| c.gl_error(GlError::InvalidValue, "glDeleteTextures: n < 0"));
        return;
    }
    if n > 0 && textures.is_null() {
        gl(|c| c.gl_error(GlError::InvalidValue, "glDeleteTextures: NULL names"));
        return;
    }
    // SAFETY: the caller's contract: n names.
    let names: Vec<u32> = (0..n as usize).map(|k| unsafe { textures.add(k).read_unaligned() }).collect();
    gl(|c| c.delete_textures(&names));
}
/// glBindTexture.
#[no_mangle]
pub extern "C" fn glBindTexture(target: GLenum, texture: GLuint) {
    gl(|c| c.bind_texture(target, texture));
}
/// glIsTexture.
#[no_mangle]
pub extern "C" fn glIsTexture(texture: GLuint) -> GLboolean {
    with_current(|c| c.is_texture(texture)).unwrap_or(false) as GLboolean
}
/// glPrioritizeTextures.
#[no_mangle]
pub unsafe extern "C" fn glPrioritizeTextures(n: GLsizei, textures: *const GLuint, priorities: *const GLclampf) {
    if n < 0 {
        gl(|c| c.gl_error(GlError::InvalidValue, "glPrioritizeTextures: n < 0"));
        return;
    }
    if n > 0 && (textures.is_null() || priorities.is_null()) {
        gl(|c| c.gl_error(GlError::InvalidValue, "glPrioritizeTextures: NULL pointer"));
        return;
    }
    // SAFETY: the caller's contract: n names and n priorities.
    let names: Vec<u32> = (0..n as usize).map(|k| unsafe { textures.add(k).read_unaligned() }).collect();
    // SAFETY: as above.
    let pr: Vec<f32> = (0..n as usize).map(|k| unsafe { priorities.add(k).read_unaligned() }).collect();
    gl(|c| c.prioritize_textures(&names, &pr));
}
/// glAreTexturesResident.
#[no_mangle]
pub unsafe extern "C" fn glAreTexturesResident(n: GLsizei, textures: *const GLuint, residences: *mut GLboolean) -> GLboolean {
    if n < 0 {
        gl(|c| c.gl_error(GlError::InvalidValue, "glAreTexturesResident: n < 0"));
        return 0;
    }
    if n > 0 && (textures.is_null() || residences.is_null()) {
        gl(|c| c.gl_error(GlError::InvalidValue, "glAreTexturesResident: NULL pointer"));
        return 0;
    }
    // SAFETY: the caller's contract: n names.
    let names: Vec<u32> = (0..n as usize).map(|k| unsafe { textures.add(k).read_unaligned() }).collect();
    let mut res = vec![false; n as usize];
    // All resident: the spec leaves `residences` untouched then.
    let all = with_current(|c| c.are_textures_resident(&names, &mut res)).unwrap_or(false);
    all as GLboolean
}

// ----- images ----------------------------------------------------------------

/// glTexImage1D.
#[no_mangle]
pub unsafe extern "C" fn glTexImage1D(target: GLenum, level: GLint, internalformat: GLint, width: GLsizei, border: GLint, format: GLenum, ty: GLenum, pixels: *const c_void) {
    gl(|c| {
        let len = c.client_image_size(1, format, ty, width, 1, 1);
        // SAFETY: the caller's contract for `pixels`.
        let data = unsafe { image_slice(pixels, len) };
        c.tex_image(1, target, level, internalformat, width, 1, 1, border, format, ty, data)
    });
}
/// glTexImage2D.
#[no_mangle]
pub unsafe extern "C" fn glTexImage2D(target: GLenum, level: GLint, internalformat: GLint, width: GLsizei, height: GLsizei, border: GLint, format: GLenum, ty: GLenum, pixels: *const c_void) {
    gl(|c| {
        let len = c.client_image_size(2, format, ty, width, height, 1);
        // SAFETY: the caller's contract for `pixels`.
        let data = unsafe { image_slice(pixels, len) };
        c.tex_image(2, target, level, internalformat, width, height, 1, border, format, ty, data)
    });
}
/// glTexImage3D.
#[no_mangle]
pub unsafe extern "C" fn glTexImage3D(target: GLenum, level: GLint, internalformat: GLint, width: GLsizei, height: GLsizei, depth: GLsizei, border: GLint, format: GLenum, ty: GLenum, pixels: *const c_void) {
    gl(|c| {
        let len = c.client_image_size(3, format, ty, width, height, depth);
        // SAFETY: the caller's contract for `pixels`.
        let data = unsafe { image_slice(pixels, len) };
        c.tex_image(3, target, level, internalformat, width, height, depth, border, format, ty, data)
    });
}
/// glTexImage3DEXT (EXT_texture3D; internalformat is a GLenum there).
#[no_mangle]
pub unsafe extern "C" fn glTexImage3DEXT(target: GLenum, level: GLint, internalformat: GLenum, width: GLsizei, height: GLsizei, depth: GLsizei, border: GLint, format: GLenum, ty: GLenum, pixels: *const c_void) {
    // SAFETY: forwarded contract.
    unsafe { glTexImage3D(target, level, internalformat as GLint, width, height, depth, border, format, ty, pixels) }
}
/// glTexSubImage1D.
#[no_mangle]
pub unsafe extern "C" fn glTexSubImage1D(target: GLenum, level: GLint, xoffset: GLint, width: GLsizei, format: GLenum, ty: GLenum, pixels: *const c_void) {
    gl(|c| {
        let len = c.client_image_size(1, format, ty, width, 1, 1);
        // SAFETY: the caller's contract for `pixels`.
        let data = unsafe { image_slice(pixels, len) };
        c.tex_sub_image(1, target, level, [xoffset, 0, 0], width, 1, 1, format, ty, data)
    });
}
/// glTexSubImage2D.
#[no_mangle]
pub unsafe extern "C" fn glTexSubImage2D(target: GLenum, level: GLint, xoffset: GLint, yoffset: GLint, width: GLsizei, height: GLsizei, format: GLenum, ty: GLenum, pixels: *const c_void) {
    gl(|c| {
        let len = c.client_image_size(2, format, ty, width, height, 1);
        // SAFETY: the caller's contract for `pixels`.
        let data = unsafe { image_slice(pixels, len) };
        c.tex_sub_image(2, target, level, [xoffset, yoffset, 0], width, height, 1, format, ty, data)
    });
}
/// glTexSubImage3D.
#[no_mangle]
pub unsafe extern "C" fn glTexSubImage3D(target: GLenum, level: GLint, xoffset: GLint, yoffset: GLint, zoffset: GLint, width: GLsizei, height: GLsizei, depth: GLsizei, format: GLenum, ty: GLenum, pixels: *const c_void) {
    gl(|c| {
        let len = c.client_image_size(3, format, ty, width, height, depth);
        // SAFETY: the caller's contract for `pixels`.
        let data = unsafe { image_slice(pixels, len) };
        c.tex_sub_image(3, target, level, [xoffset, yoffset, zoffset], width, height, depth, format, ty, data)
    });
}
/// glTexSubImage1DEXT (EXT_subtexture).
#[no_mangle]
pub unsafe extern "C" fn glTexSubImage1DEXT(target: GLenum, level: GLint, xoffset: GLint, width: GLsizei, format: GLenum, ty: GLenum, pixels: *const c_void) {
    // SAFETY: forwarded contract.
    unsafe { glTexSubImage1D(target, level, xoffset, width, format, ty, pixels) }
}
/// glTexSubImage2DEXT (EXT_subtexture).
#[no_mangle]
pub unsafe extern "C" fn glTexSubImage2DEXT(target: GLenum, level: GLint, xoffset: GLint, yoffset: GLint, width: GLsizei, height: GLsizei, format: GLenum, ty: GLenum, pixels: *const c_void) {
    // SAFETY: forwarded contract.
    unsafe { glTexSubImage2D(target, level, xoffset, yoffset, width, height, format, ty, pixels) }
}
/// glTexSubImage3DEXT (EXT_texture3D).
#[no_mangle]
pub unsafe extern "C" fn glTexSubImage3DEXT(target: GLenum, level: GLint, xoffset: GLint, yoffset: GLint, zoffset: GLint, width: GLsizei, height: GLsizei, depth: GLsizei, format: GLenum, ty: GLenum, pixels: *const c_void) {
    // SAFETY: forwarded contract.
    unsafe { glTexSubImage3D(target, level, xoffset, yoffset, zoffset, width, height, depth, format, ty, pixels) }
}
/// glCopyTexImage1D.
#[no_mangle]
pub extern "C" fn glCopyTexImage1D(target: GLenum, level: GLint, internalformat: GLenum, x: GLint, y: GLint, width: GLsizei, border: GLint) {
    gl(|c| c.copy_tex_image(1, target, level, internalformat as GLint, x, y, width, 1, border));
}
/// glCopyTexImage2D.
#[no_mangle]
pub extern "C" fn glCopyTexImage2D(target: GLenum, level: GLint, internalformat: GLenum, x: GLint, y: GLint, width: GLsizei, height: GLsizei, border: GLint) {
    gl(|c| c.copy_tex_image(2, target, level, internalformat as GLint, x, y, width, height, border));
}
/// glCopyTexSubImage1D.
#[no_mangle]
pub extern "C" fn glCopyTexSubImage1D(target: GLenum, level: GLint, xoffset: GLint, x: GLint, y: GLint, width: GLsizei) {
    gl(|c| c.copy_tex_sub_image(1, target, level, [xoffset, 0, 0], x, y, width, 1));
}
/// glCopyTexSubImage2D.
#[no_mangle]
pub extern "C" fn glCopyTexSubImage2D(target: GLenum, level: GLint, xoffset: GLint, yoffset: GLint, x: GLint, y: GLint, width: GLsizei, height: GLsizei) {
    gl(|c| c.copy_tex_sub_image(2, target, level, [xoffset, yoffset, 0], x, y, width, height));
}
/// glCopyTexSubImage3D.
#[no_mangle]
pub extern "C" fn glCopyTexSubImage3D(target: GLenum, level: GLint, xoffset: GLint, yoffset: GLint, zoffset: GLint, x: GLint, y: GLint, width: GLsizei, height: GLsizei) {
    gl(|c| c.copy_tex_sub_image(3, target, level, [xoffset, yoffset, zoffset], x, y, width, height));
}
/// glCopyTexImage1DEXT (EXT_copy_texture).
#[no_mangle]
pub extern "C" fn glCopyTexImage1DEXT(target: GLenum, level: GLint, internalformat: GLenum, x: GLint, y: GLint, width: GLsizei, border: GLint) {
    glCopyTexImage1D(target, level, internalformat, x, y, width, border);
}
/// glCopyTexImage2DEXT (EXT_copy_texture).
#[no_mangle]
pub extern "C" fn glCopyTexImage2DEXT(target: GLenum, level: GLint, internalformat: GLenum, x: GLint, y: GLint, width: GLsizei, height: GLsizei, border: GLint) {
    glCopyTexImage2D(target, level, internalformat, x, y, width, height, border);
}
/// glCopyTexSubImage1DEXT (EXT_copy_texture).
#[no_mangle]
pub extern "C" fn glCopyTexSubImage1DEXT(target: GLenum, level: GLint, xoffset: GLint, x: GLint, y: GLint, width: GLsizei) {
    glCopyTexSubImage1D(target, level, xoffset, x, y, width);
}
/// glCopyTexSubImage2DEXT (EXT_copy_texture).
#[no_mangle]
pub extern "C" fn glCopyTexSubImage2DEXT(target: GLenum, level: GLint, xoffset: GLint, yoffset: GLint, x: GLint, y: GLint, width: GLsizei, height: GLsizei) {
    glCopyTexSubImage2D(target, level, xoffset, yoffset, x, y, width, height);
}
/// glCopyTexSubImage3DEXT (EXT_copy_texture).
#[no_mangle]
pub extern "C" fn glCopyTexSubImage3DEXT(target: GLenum, level: GLint, xoffset: GLint, yoffset: GLint, zoffset: GLint, x: GLint, y: GLint, width: GLsizei, height: GLsizei) {
    glCopyTexSubImage3D(target, level, xoffset, yoffset, zoffset, x, y, width, height);
}
/// glGetTexImage.
#[no_mangle]
pub unsafe extern "C" fn glGetTexImage(target: GLenum, level: GLint, format: GLenum, ty: GLenum, pixels: *mut c_void) {
    gl(|c| {
        let len = c.tex_image_pack_size(target, level, format, ty);
        let out: &mut [u8] = match (pixels.is_null(), len) {
            // SAFETY: the caller's contract: room for the packed image.
            (false, Some(n)) => unsafe { std::slice::from_raw_parts_mut(pixels as *mut u8, n) },
            _ => &mut [],
        };
        if pixels.is_null() && len.is_some_and(|n| n > 0) {
            c.gl_error(GlError::InvalidValue, "glGetTexImage: NULL pixels");
            return;
        }
        c.get_tex_image(target, level, format, ty, out)
    });
}
/// glGetTexLevelParameterfv.
#[no_mangle]
pub unsafe extern "C" fn glGetTexLevelParameterfv(target: GLenum, level: GLint, pname: GLenum, params: *mut GLfloat) {
    let v = with_current(|c| c.get_tex_level_parameter(target, level, pname)).flatten();
    // SAFETY: room for one value, by contract.
    unsafe { write_out(params, pname, v.map(|v| vec![v]), |x| x) }
}
/// glGetTexLevelParameteriv.
#[no_mangle]
pub unsafe extern "C" fn glGetTexLevelParameteriv(target: GLenum, level: GLint, pname: GLenum, params: *mut GLint) {
    let v = with_current(|c| c.get_tex_level_parameter(target, level, pname)).flatten();
    // SAFETY: room for one value, by contract.
    unsafe { write_out(params, pname, v.map(|v| vec![v]), |x| x as GLint) }
}

// ----- compressed images: no compressed format is offered ---------------------

fn no_compressed(name: &str) {
    let why = format!("{name}: no compressed texture format is supported (GL_NUM_COMPRESSED_TEXTURE_FORMATS is 0)");
    gl(|c| if c.outside() { c.gl_error(GlError::InvalidEnum, &why) });
}

/// glCompressedTexSubImage{2,3}D of a valid target: every image is
/// uncompressed, so `format` cannot match it (GL_INVALID_OPERATION, GL 1.5
/// section 3.8.3), except that a generic compressed format is
/// GL_INVALID_ENUM for 2D as for glCompressedTexImage. Mesa's order: a 3D
/// target is GL_INVALID_OPERATION whatever the format.
fn no_compressed_sub(name: &str, dims: usize, target: GLenum, format: GLenum) {
    let target_ok = match dims {
        2 => target == GL_TEXTURE_2D || (GL_TEXTURE_CUBE_MAP_POSITIVE_X..=GL_TEXTURE_CUBE_MAP_NEGATIVE_Z).contains(&target),
        _ => target == GL_TEXTURE_3D,
    };
    let generic = (GL_COMPRESSED_ALPHA..=GL_COMPRESSED_RGBA).contains(&format);
    let (e, why) = if !target_ok {
        (GlError::InvalidEnum, format!("{name}: 0x{target:04x} is not a {dims}D texture target"))
    } else if generic && dims == 2 {
        (GlError::InvalidEnum, format!("{name}: 0x{format:04x} is a generic compressed format"))
    } else {
        (GlError::InvalidOperation, format!("{name}: format 0x{format:04x} does not match the (uncompressed) texture image"))
    };
    gl(|c| if c.outside() { c.gl_error(e, &why) });
}
/// glCompressedTexImage1D: GL_INVALID_ENUM (no compressed format).
#[no_mangle]
pub extern "C" fn glCompressedTexImage1D(_t: GLenum, _l: GLint, _f: GLenum, _w: GLsizei, _b: GLint, _n: GLsizei, _d: *const c_void) {
    no_compressed("glCompressedTexImage1D");
}
/// glCompressedTexImage2D: GL_INVALID_ENUM (no compressed format).
#[no_mangle]
pub extern "C" fn glCompressedTexImage2D(_t: GLenum, _l: GLint, _f: GLenum, _w: GLsizei, _h: GLsizei, _b: GLint, _n: GLsizei, _d: *const c_void) {
    no_compressed("glCompressedTexImage2D");
}
/// glCompressedTexImage3D: GL_INVALID_ENUM (no compressed format).
#[no_mangle]
pub extern "C" fn glCompressedTexImage3D(_t: GLenum, _l: GLint, _f: GLenum, _w: GLsizei, _h: GLsizei, _dd: GLsizei, _b: GLint, _n: GLsizei, _d: *const c_void) {
    no_compressed("glCompressedTexImage3D");
}
/// glCompressedTexSubImage1D: GL_INVALID_ENUM (no compressed format).
#[no_mangle]
pub extern "C" fn glCompressedTexSubImage1D(_t: GLenum, _l: GLint, _x: GLint, _w: GLsizei, _f: GLenum, _n: GLsizei, _d: *const c_void) {
    no_compressed("glCompressedTexSubImage1D");
}
/// glCompressedTexSubImage2D: no image is compressed (see [`no_compressed_sub`]).
#[no_mangle]
pub extern "C" fn glCompressedTexSubImage2D(t: GLenum, _l: GLint, _x: GLint, _y: GLint, _w: GLsizei, _h: GLsizei, f: GLenum, _n: GLsizei, _d: *const c_void) {
    no_compressed_sub("glCompressedTexSubImage2D", 2, t, f);
}
/// glCompressedTexSubImage3D: no image is compressed (see [`no_compressed_sub`]).
#[no_mangle]
pub extern "C" fn glCompressedTexSubImage3D(t: GLenum, _l: GLint, _x: GLint, _y: GLint, _z: GLint, _w: GLsizei, _h: GLsizei, _dd: GLsizei, f: GLenum, _n: GLsizei, _d: *const c_void) {
    no_compressed_sub("glCompressedTexSubImage3D", 3, t, f);
}
/// glGetCompressedTexImage: GL_INVALID_OPERATION (no image is compressed).
#[no_mangle]
pub extern "C" fn glGetCompressedTexImage(t: GLenum, _l: GLint, _d: *mut c_void) {
    let target = matches!(t, GL_TEXTURE_1D | GL_TEXTURE_2D | GL_TEXTURE_3D) || (GL_TEXTURE_CUBE_MAP_POSITIVE_X..=GL_TEXTURE_CUBE_MAP_NEGATIVE_Z).contains(&t);
    gl(|c| {
        if c.outside() {
            if target {
                c.gl_error(GlError::InvalidOperation, "glGetCompressedTexImage: the image is not compressed");
            } else {
                c.gl_error(GlError::InvalidEnum, &format!("glGetCompressedTexImage: 0x{t:04x} is not a texture image target"));
            }
        }
    });
}

// ----- parameters, environment, texgen ------------------------------------------

macro_rules! param_family {
    ($f:ident, $i:ident, $fv:ident, $iv:ident, $gfv:ident, $giv:ident, $set:ident, $get:ident) => {
        #[doc = concat!("`", stringify!($f), "`.")]
        #[no_mangle]
        pub extern "C" fn $f(target: GLenum, pname: GLenum, param: GLfloat) {
            gl(|c| c.$set(target, pname, &[param]));
        }
        #[doc = concat!("`", stringify!($i), "`.")]
        #[no_mangle]
        pub extern "C" fn $i(target: GLenum, pname: GLenum, param: GLint) {
            gl(|c| c.$set(target, pname, &[param as f32]));
        }
        #[doc = concat!("`", stringify!($fv), "`.")]
        #[no_mangle]
        pub unsafe extern "C" fn $fv(target: GLenum, pname: GLenum, params: *const GLfloat) {
            // SAFETY: the caller's contract for `params`.
            unsafe { with_values(pname, params, |x| x, |c, v| c.$set(target, pname, v)) }
        }
        #[doc = concat!("`", stringify!($iv), "`.")]
        #[no_mangle]
        pub unsafe extern "C" fn $iv(target: GLenum, pname: GLenum, params: *const GLint) {
            // SAFETY: the caller's contract for `params`.
            unsafe { with_values(pname, params, |x| int_param(pname, x), |c, v| c.$set(target, pname, v)) }
        }
        #[doc = concat!("`", stringify!($gfv), "`.")]
        #[no_mangle]
        pub unsafe extern "C" fn $gfv(target: GLenum, pname: GLenum, params: *mut GLfloat) {
            let v = with_current(|c| c.$get(target, pname)).flatten();
            // SAFETY: room for the values, by contract.
            unsafe { write_out(params, pname, v, |x| x) }
        }
        #[doc = concat!("`", stringify!($giv), "`.")]
        #[no_mangle]
        pub unsafe extern "C" fn $giv(target: GLenum, pname: GLenum, params: *mut GLint) {
            let v = with_current(|c| c.$get(target, pname)).flatten();
            // SAFETY: room for the values, by contract.
            unsafe { write_out(params, pname, v, |x| to_int(pname, x)) }
        }
    };
}
param_family!(glTexParameterf, glTexParameteri, glTexParameterfv, glTexParameteriv, glGetTexParameterfv, glGetTexParameteriv, tex_parameter, get_tex_parameter);
param_family!(glTexEnvf, glTexEnvi, glTexEnvfv, glTexEnviv, glGetTexEnvfv, glGetTexEnviv, tex_env, get_tex_env);
param_family!(glTexGenf, glTexGeni, glTexGenfv, glTexGeniv, glGetTexGenfv, glGetTexGeniv, tex_gen, get_tex_gen);

/// glTexGend.
#[no_mangle]
pub extern "C" fn glTexGend(coord: GLenum, pname: GLenum, param: GLdouble) {
    gl(|c| c.tex_gen(coord, pname, &[param as f32]));
}
/// glTexGendv.
#[no_mangle]
pub unsafe extern "C" fn glTexGendv(coord: GLenum, pname: GLenum, params: *const GLdouble) {
    // SAFETY: the caller's contract for `params`.
    unsafe { with_values(pname, params, |x| x as f32, |c, v| c.tex_gen(coord, pname, v)) }
}
/// glGetTexGendv.
#[no_mangle]
pub unsafe extern "C" fn glGetTexGendv(coord: GLenum, pname: GLenum, params: *mut GLdouble) {
    let v = with_current(|c| c.get_tex_gen(coord, pname)).flatten();
    // SAFETY: room for the values, by contract.
    unsafe { write_out(params, pname, v, |x| x as f64) }
}

// ----- multitexture ------------------------------------------------------------

/// glActiveTexture.
#[no_mangle]
pub extern "C" fn glActiveTexture(texture: GLenum) {
    gl(|c| c.active_texture(texture));
}
/// glClientActiveTexture.
#[no_mangle]
pub extern "C" fn glClientActiveTexture(texture: GLenum) {
    gl(|c| if c.outside() { c.client_active_texture(texture) });
}
/// glActiveTextureARB.
#[no_mangle]
pub extern "C" fn glActiveTextureARB(texture: GLenum) {
    glActiveTexture(texture);
}
/// glClientActiveTextureARB.
#[no_mangle]
pub extern "C" fn glClientActiveTextureARB(texture: GLenum) {
    glClientActiveTexture(texture);
}

macro_rules! multi {
    ($t:ty, $n:ident, $nv:ident, $na:ident, $nva:ident, [$($a:ident),+], $k:expr) => {
        #[doc = concat!("`", stringify!($n), "`.")]
        #[no_mangle]
        pub extern "C" fn $n(target: GLenum, $($a: $t),+) {
            let v = [$($a as f32),+];
            let mut c4 = [0.0f32, 0.0, 0.0, 1.0];
            c4[..$k].copy_from_slice(&v);
            gl(|c| c.multi_tex_coord4f(target, c4[0], c4[1], c4[2], c4[3]));
        }
        #[doc = concat!("`", stringify!($nv), "`.")]
        #[no_mangle]
        pub unsafe extern "C" fn $nv(target: GLenum, v: *const $t) {
            if v.is_null() {
                gl(|c| c.gl_error(GlError::InvalidValue, "NULL coordinates"));
                return;
            }
            let mut c4 = [0.0f32, 0.0, 0.0, 1.0];
            for (k, slot) in c4.iter_mut().enumerate().take($k) {
                // SAFETY: the caller's contract: $k values.
                *slot = unsafe { v.add(k).read_unaligned() } as f32;
            }
            gl(|c| c.multi_tex_coord4f(target, c4[0], c4[1], c4[2], c4[3]));
        }
        #[doc = concat!("`", stringify!($na), "`.")]
        #[no_mangle]
        pub extern "C" fn $na(target: GLenum, $($a: $t),+) {
            $n(target, $($a),+);
        }
        #[doc = concat!("`", stringify!($nva), "`.")]
        #[no_mangle]
        pub unsafe extern "C" fn $nva(target: GLenum, v: *const $t) {
            // SAFETY: forwarded contract.
            unsafe { $nv(target, v) }
        }
    };
}
macro_rules! multi_family {
    ($t:ty, $n1:ident $n1v:ident $n1a:ident $n1va:ident, $n2:ident $n2v:ident $n2a:ident $n2va:ident, $n3:ident $n3v:ident $n3a:ident $n3va:ident, $n4:ident $n4v:ident $n4a:ident $n4va:ident) => {
        multi!($t, $n1, $n1v, $n1a, $n1va, [s], 1);
        multi!($t, $n2, $n2v, $n2a, $n2va, [s, t], 2);
        multi!($t, $n3, $n3v, $n3a, $n3va, [s, t, r], 3);
        multi!($t, $n4, $n4v, $n4a, $n4va, [s, t, r, q], 4);
    };
}
multi_family!(i16, glMultiTexCoord1s glMultiTexCoord1sv glMultiTexCoord1sARB glMultiTexCoord1svARB, glMultiTexCoord2s glMultiTexCoord2sv glMultiTexCoord2sARB glMultiTexCoord2svARB, glMultiTexCoord3s glMultiTexCoord3sv glMultiTexCoord3sARB glMultiTexCoord3svARB, glMultiTexCoord4s glMultiTexCoord4sv glMultiTexCoord4sARB glMultiTexCoord4svARB);
multi_family!(i32, glMultiTexCoord1i glMultiTexCoord1iv glMultiTexCoord1iARB glMultiTexCoord1ivARB, glMultiTexCoord2i glMultiTexCoord2iv glMultiTexCoord2iARB glMultiTexCoord2ivARB, glMultiTexCoord3i glMultiTexCoord3iv glMultiTexCoord3iARB glMultiTexCoord3ivARB, glMultiTexCoord4i glMultiTexCoord4iv glMultiTexCoord4iARB glMultiTexCoord4ivARB);
multi_family!(f32, glMultiTexCoord1f glMultiTexCoord1fv glMultiTexCoord1fARB glMultiTexCoord1fvARB, glMultiTexCoord2f glMultiTexCoord2fv glMultiTexCoord2fARB glMultiTexCoord2fvARB, glMultiTexCoord3f glMultiTexCoord3fv glMultiTexCoord3fARB glMultiTexCoord3fvARB, glMultiTexCoord4f glMultiTexCoord4fv glMultiTexCoord4fARB glMultiTexCoord4fvARB);
multi_family!(f64, glMultiTexCoord1d glMultiTexCoord1dv glMultiTexCoord1dARB glMultiTexCoord1dvARB, glMultiTexCoord2d glMultiTexCoord2dv glMultiTexCoord2dARB glMultiTexCoord2dvARB, glMultiTexCoord3d glMultiTexCoord3dv glMultiTexCoord3dARB glMultiTexCoord3dvARB, glMultiTexCoord4d glMultiTexCoord4dv glMultiTexCoord4dARB glMultiTexCoord4dvARB);

// ----- EXT_texture_object ---------------------------------------------------------

/// glGenTexturesEXT.
#[no_mangle]
pub unsafe extern "C" fn glGenTexturesEXT(n: GLsizei, textures: *mut GLuint) {
    // SAFETY: forwarded contract.
    unsafe { glGenTextures(n, textures) }
}
/// glDeleteTexturesEXT.
#[no_mangle]
pub unsafe extern "C" fn glDeleteTexturesEXT(n: GLsizei, textures: *const GLuint) {
    // SAFETY: forwarded contract.
    unsafe { glDeleteTextures(n, textures) }
}
/// glBindTextureEXT.
#[no_mangle]
pub extern "C" fn glBindTextureEXT(target: GLenum, texture: GLuint) {
    glBindTexture(target, texture);
}
/// glIsTextureEXT.
#[no_mangle]
pub extern "C" fn glIsTextureEXT(texture: GLuint) -> GLboolean {
    glIsTexture(texture)
}
/// glPrioritizeTexturesEXT.
#[no_mangle]
pub unsafe extern "C" fn glPrioritizeTexturesEXT(n: GLsizei, textures: *const GLuint, priorities: *const GLclampf) {
    // SAFETY: forwarded contract.
    unsafe { glPrioritizeTextures(n, textures, priorities) }
}
/// glAreTexturesResidentEXT.
#[no_mangle]
pub unsafe extern "C" fn glAreTexturesResidentEXT(n: GLsizei, textures: *const GLuint, residences: *mut GLboolean) -> GLboolean {
    // SAFETY: forwarded contract.
    unsafe { glAreTexturesResident(n, textures, residences) }
}
