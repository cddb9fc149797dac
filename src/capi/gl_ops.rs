//! The entry points of the per-fragment operations' state: stencil (GL 1.0,
//! GL 2.0's separate forms, EXT_stencil_two_side), blending (GL 1.0, GL 1.4
//! and ARB_imaging's colour and equation, GL 2.0's separate equations, and
//! the EXT forms: EXT_blend_color, EXT_blend_minmax, EXT_blend_subtract,
//! EXT_blend_func_separate, EXT_blend_equation_separate) and the logic op.
//! Enum arguments are decoded here (GL_INVALID_ENUM); the context does the rest.

use super::gl;
use crate::types::{BlendEquation, BlendFactor, CompareFunc, Face, LogicOp, StencilOp};

type GLenum = u32;
type GLint = i32;
type GLuint = u32;
type GLfloat = f32;

// ----- stencil -----------------------------------------------------------

/// glStencilFunc.
#[no_mangle]
pub extern "C" fn glStencilFunc(func: GLenum, reference: GLint, mask: GLuint) {
    gl(|c| {
        if let Some(f) = c.enum_arg::<CompareFunc>(func) {
            c.stencil_func(None, f, reference, mask)
        }
    });
}

/// glStencilFuncSeparate (GL 2.0).
#[no_mangle]
pub extern "C" fn glStencilFuncSeparate(face: GLenum, func: GLenum, reference: GLint, mask: GLuint) {
    gl(|c| {
        if let Some(face) = c.enum_arg::<Face>(face) {
            if let Some(f) = c.enum_arg::<CompareFunc>(func) {
                c.stencil_func(Some(face), f, reference, mask)
            }
        }
    });
}

/// glStencilOp.
#[no_mangle]
pub extern "C" fn glStencilOp(fail: GLenum, zfail: GLenum, zpass: GLenum) {
    gl(|c| {
        if let Some([a, b, d]) = stencil_ops(c, [fail, zfail, zpass]) {
            c.stencil_op(None, a, b, d)
        }
    });
}

/// glStencilOpSeparate (GL 2.0).
#[no_mangle]
pub extern "C" fn glStencilOpSeparate(face: GLenum, fail: GLenum, zfail: GLenum, zpass: GLenum) {
    gl(|c| {
        if let Some(face) = c.enum_arg::<Face>(face) {
            if let Some([a, b, d]) = stencil_ops(c, [fail, zfail, zpass]) {
                c.stencil_op(Some(face), a, b, d)
            }
        }
    });
}

/// The three operations of glStencilOp, or None (GL_INVALID_ENUM recorded).
fn stencil_ops(c: &mut crate::Context, ops: [GLenum; 3]) -> Option<[StencilOp; 3]> {
    let a = c.enum_arg::<StencilOp>(ops[0])?;
    let b = c.enum_arg::<StencilOp>(ops[1])?;
    let d = c.enum_arg::<StencilOp>(ops[2])?;
    Some([a, b, d])
}

/// glStencilMask.
#[no_mangle]
pub extern "C" fn glStencilMask(mask: GLuint) {
    gl(|c| c.stencil_mask(None, mask));
}

/// glStencilMaskSeparate (GL 2.0).
#[no_mangle]
pub extern "C" fn glStencilMaskSeparate(face: GLenum, mask: GLuint) {
    gl(|c| {
        if let Some(face) = c.enum_arg::<Face>(face) {
            c.stencil_mask(Some(face), mask)
        }
    });
}

/// glActiveStencilFaceEXT (EXT_stencil_two_side).
#[no_mangle]
pub extern "C" fn glActiveStencilFaceEXT(face: GLenum) {
    gl(|c| {
        if let Some(face) = c.enum_arg::<Face>(face) {
            c.active_stencil_face(face)
        } else {
            Ok(())
        }
    });
}

// ----- blending ----------------------------------------------------------

/// glBlendFunc.
#[no_mangle]
pub extern "C" fn glBlendFunc(sfactor: GLenum, dfactor: GLenum) {
    glBlendFuncSeparate(sfactor, dfactor, sfactor, dfactor);
}

/// glBlendFuncSeparate (GL 1.4).
#[no_mangle]
pub extern "C" fn glBlendFuncSeparate(src_rgb: GLenum, dst_rgb: GLenum, src_alpha: GLenum, dst_alpha: GLenum) {
    gl(|c| {
        let f = (|| {
            Some([
                c.enum_arg::<BlendFactor>(src_rgb)?,
                c.enum_arg::<BlendFactor>(dst_rgb)?,
                c.enum_arg::<BlendFactor>(src_alpha)?,
                c.enum_arg::<BlendFactor>(dst_alpha)?,
            ])
        })();
        if let Some(f) = f {
            let _ = c.blend_func(f[0], f[1], f[2], f[3]);
        }
    });
}

/// glBlendFuncSeparateEXT (EXT_blend_func_separate).
#[no_mangle]
pub extern "C" fn glBlendFuncSeparateEXT(src_rgb: GLenum, dst_rgb: GLenum, src_alpha: GLenum, dst_alpha: GLenum) {
    glBlendFuncSeparate(src_rgb, dst_rgb, src_alpha, dst_alpha);
}

/// glBlendEquation (GL 1.4, ARB_imaging).
#[no_mangle]
pub extern "C" fn glBlendEquation(mode: GLenum) {
    gl(|c| {
        if let Some(m) = c.enum_arg::<BlendEquation>(mode) {
            c.blend_equation(m, m)
        }
    });
}

/// glBlendEquationEXT (EXT_blend_minmax, EXT_blend_subtract).
#[no_mangle]
pub extern "C" fn glBlendEquationEXT(mode: GLenum) {
    glBlendEquation(mode);
}

/// glBlendEquationSeparate (GL 2.0).
#[no_mangle]
pub extern "C" fn glBlendEquationSeparate(rgb: GLenum, alpha: GLenum) {
    gl(|c| {
        if let Some(r) = c.enum_arg::<BlendEquation>(rgb) {
            if let Some(a) = c.enum_arg::<BlendEquation>(alpha) {
                c.blend_equation(r, a)
            }
        }
    });
}

/// glBlendEquationSeparateEXT (EXT_blend_equation_separate).
#[no_mangle]
pub extern "C" fn glBlendEquationSeparateEXT(rgb: GLenum, alpha: GLenum) {
    glBlendEquationSeparate(rgb, alpha);
}

/// glBlendColor (GL 1.4, ARB_imaging).
#[no_mangle]
pub extern "C" fn glBlendColor(r: GLfloat, g: GLfloat, b: GLfloat, a: GLfloat) {
    gl(|c| c.blend_color([r, g, b, a]));
}

/// glBlendColorEXT (EXT_blend_color).
#[no_mangle]
pub extern "C" fn glBlendColorEXT(r: GLfloat, g: GLfloat, b: GLfloat, a: GLfloat) {
    glBlendColor(r, g, b, a);
}

// ----- logic op ----------------------------------------------------------

/// glLogicOp.
#[no_mangle]
pub extern "C" fn glLogicOp(op: GLenum) {
    gl(|c| {
        if let Some(o) = c.enum_arg::<LogicOp>(op) {
            c.logic_op(o)
        }
    });
}
