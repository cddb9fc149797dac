//! The commands of the per-fragment operations' state (OpenGL 1.5 §4.1.5–§4.1.10,
//! GL 2.0's separate stencil, EXT_stencil_two_side): the stencil function,
//! operations and masks, the blend functions, equations and colour, and the
//! logic op. Each records itself in a display list being compiled, checks
//! Begin/End, validates and assigns through [`Context::set`]; the fragment
//! pipeline reads the state when [`Context::derive`] builds the
//! `FragmentKey`.
//!
//! Face selection follows Mesa (measured): glStencilFunc/Op/Mask set the
//! front and GL 2.0 back sets together when the active face
//! (glActiveStencilFaceEXT) is GL_FRONT, and only the EXT back set when it
//! is GL_BACK; glStencil*Separate set the front and/or GL 2.0 back set;
//! GL_STENCIL_* queries read the active face's set, GL_STENCIL_BACK_* the
//! GL 2.0 back set.

use crate::context::Context;
use crate::dlist::Cmd;
use crate::enums::*;
use crate::error::{GlError, GlResult};
use crate::state::{Dirty, StencilFace};
use crate::types::{BlendEquation, BlendFactor, CompareFunc, Face, LogicOp, StencilOp};

impl Context {
    /// The stencil sets a face argument of glStencil*Separate names.
    fn separate_faces(face: Face) -> &'static [usize] {
        match face {
            Face::Front => &[0],
            Face::Back => &[1],
            Face::FrontAndBack => &[0, 1],
        }
    }

    /// The sets glStencilFunc/Op/Mask change: front and back, or the EXT back.
    fn active_faces(&self) -> &'static [usize] {
        if self.st.stencil.active_face == 2 {
            &[2]
        } else {
            &[0, 1]
        }
    }

    fn stencil_faces(&mut self, faces: &[usize], f: impl Fn(&mut StencilFace)) {
        for &i in faces {
            let mut v = self.st.stencil.faces[i];
            f(&mut v);
            self.set(Dirty::STENCIL, |g| &mut g.stencil.faces[i], v);
        }
    }

    /// The largest stencil value of the framebuffer (0 without a stencil buffer).
    fn stencil_max(&self) -> i32 {
        ((1u32 << self.fb.stencil_bits) - 1) as i32
    }

    /// glStencilFuncSeparate (`face` None: glStencilFunc). The reference is
    /// clamped to [0, 2^bits - 1] here, as Mesa stores it.
    pub fn stencil_func(&mut self, face: Option<Face>, func: CompareFunc, reference: i32, mask: u32) {
        if self.save(|| Cmd::StencilFunc(face, func, reference, mask)) {
            return;
        }
        if !self.outside() {
            return;
        }
        let r = reference.clamp(0, self.stencil_max());
        let faces = face.map_or_else(|| self.active_faces(), Self::separate_faces);
        self.stencil_faces(faces, |s| {
            s.func = func;
            s.reference = r;
            s.value_mask = mask;
        });
    }

    /// glStencilOpSeparate (`face` None: glStencilOp).
    pub fn stencil_op(&mut self, face: Option<Face>, fail: StencilOp, zfail: StencilOp, zpass: StencilOp) {
        if self.save(|| Cmd::StencilOp(face, [fail, zfail, zpass])) {
            return;
        }
        if !self.outside() {
            return;
        }
        let faces = face.map_or_else(|| self.active_faces(), Self::separate_faces);
        self.stencil_faces(faces, |s| {
            s.fail = fail;
            s.zfail = zfail;
            s.zpass = zpass;
        });
    }

    /// glStencilMaskSeparate (`face` None: glStencilMask).
    pub fn stencil_mask(&mut self, face: Option<Face>, mask: u32) {
        if self.save(|| Cmd::StencilMask(face, mask)) {
            return;
        }
        if !self.outside() {
            return;
        }
        let faces = face.map_or_else(|| self.active_faces(), Self::separate_faces);
        self.stencil_faces(faces, |s| s.write_mask = mask);
    }

    /// glActiveStencilFaceEXT (GL_FRONT or GL_BACK; GL_INVALID_ENUM otherwise).
    pub fn active_stencil_face(&mut self, face: Face) -> GlResult {
        if self.save(|| Cmd::ActiveStencilFace(face)) {
            return Ok(());
        }
        if !self.outside() {
            return Err(GlError::InvalidOperation);
        }
        let i = match face {
            Face::Front => 0,
            Face::Back => 2,
            Face::FrontAndBack => return self.reject(GlError::InvalidEnum),
        };
        self.set(Dirty::STENCIL, |g| &mut g.stencil.active_face, i);
        Ok(())
    }

    /// glBlendFuncSeparate (glBlendFunc passes the same pair twice).
    /// GL_SRC_ALPHA_SATURATE is a source factor only (table 4.2): as a
    /// destination factor it is GL_INVALID_ENUM, as the spec says (Mesa,
    /// which offers ARB_blend_func_extended, accepts it).
    pub fn blend_func(&mut self, src_rgb: BlendFactor, dst_rgb: BlendFactor, src_alpha: BlendFactor, dst_alpha: BlendFactor) -> GlResult {
        if self.save(|| Cmd::BlendFunc([src_rgb, dst_rgb, src_alpha, dst_alpha])) {
            return Ok(());
        }
        if !self.outside() {
            return Err(GlError::InvalidOperation);
        }
        if dst_rgb == BlendFactor::SrcAlphaSaturate || dst_alpha == BlendFactor::SrcAlphaSaturate {
            self.record_error_why(GlError::InvalidEnum, || "GL_SRC_ALPHA_SATURATE is not a destination factor".into());
            return Err(GlError::InvalidEnum);
        }
        let mut b = self.st.color.blend;
        (b.src_rgb, b.dst_rgb, b.src_alpha, b.dst_alpha) = (src_rgb, dst_rgb, src_alpha, dst_alpha);
        self.set(Dirty::COLOR, |g| &mut g.color.blend, b);
        Ok(())
    }

    /// glBlendEquationSeparate (glBlendEquation passes the same equation twice).
    pub fn blend_equation(&mut self, rgb: BlendEquation, alpha: BlendEquation) {
        if self.save(|| Cmd::BlendEquation(rgb, alpha)) {
            return;
        }
        if self.outside() {
            let mut b = self.st.color.blend;
            (b.eq_rgb, b.eq_alpha) = (rgb, alpha);
            self.set(Dirty::COLOR, |g| &mut g.color.blend, b);
        }
    }

    /// glBlendColor, clamped to [0, 1] (GLclampf; NaN becomes 0).
    pub fn blend_color(&mut self, c: [f32; 4]) {
        if self.save(|| Cmd::BlendColor(c)) {
            return;
        }
        if self.outside() {
            let c = c.map(|v| if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) });
            self.set(Dirty::COLOR, |g| &mut g.color.blend_color, c);
        }
    }

    /// glLogicOp.
    pub fn logic_op(&mut self, op: LogicOp) {
        if self.save(|| Cmd::LogicOp(op)) {
            return;
        }
        if self.outside() {
            self.set(Dirty::COLOR, |g| &mut g.color.logic_op, op);
        }
    }
}

/// GL_STENCIL_FUNC … GL_STENCIL_BACK_WRITEMASK: the stencil state set a
/// query reads and its field, or None for other names.
pub(crate) fn stencil_query(st: &crate::state::Stencil, pname: u32) -> Option<i64> {
    let (set, field) = match pname {
        GL_STENCIL_FUNC | GL_STENCIL_VALUE_MASK | GL_STENCIL_REF | GL_STENCIL_FAIL | GL_STENCIL_PASS_DEPTH_FAIL | GL_STENCIL_PASS_DEPTH_PASS | GL_STENCIL_WRITEMASK => (st.active_face, pname),
        GL_STENCIL_BACK_FUNC => (1, GL_STENCIL_FUNC),
        GL_STENCIL_BACK_VALUE_MASK => (1, GL_STENCIL_VALUE_MASK),
        GL_STENCIL_BACK_REF => (1, GL_STENCIL_REF),
        GL_STENCIL_BACK_FAIL => (1, GL_STENCIL_FAIL),
        GL_STENCIL_BACK_PASS_DEPTH_FAIL => (1, GL_STENCIL_PASS_DEPTH_FAIL),
        GL_STENCIL_BACK_PASS_DEPTH_PASS => (1, GL_STENCIL_PASS_DEPTH_PASS),
        GL_STENCIL_BACK_WRITEMASK => (1, GL_STENCIL_WRITEMASK),
        _ => return None,
    };
    let f = &st.faces[set];
    Some(match field {
        GL_STENCIL_FUNC => f.func.to_gl() as i64,
        GL_STENCIL_VALUE_MASK => f.value_mask as i64,
        GL_STENCIL_REF => f.reference as i64,
        GL_STENCIL_FAIL => f.fail.to_gl() as i64,
        GL_STENCIL_PASS_DEPTH_FAIL => f.zfail.to_gl() as i64,
        GL_STENCIL_PASS_DEPTH_PASS => f.zpass.to_gl() as i64,
        _ => f.write_mask as i64,
    })
}
