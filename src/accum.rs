//! The accumulation buffer (OpenGL 1.5 §4.2.4): glAccum, glClearAccum and the
//! accumulation part of glClear. The plane holds RGBA as signed 16-bit
//! values, 32767 standing for 1 (`Framebuffer::accum`); it is not one of the
//! planes the raster queue takes, so only the calling thread touches it, and
//! glAccum reads and writes the colour plane after `Context::fb_sync`.
//!
//! Arithmetic as Mesa 22.3 does it (measured with a C probe on both
//! drivers, bit for bit over every 8-bit level and LOAD, ACCUM, ADD, MULT,
//! RETURN chains): in `f32`, with `s = value * 32767`,
//! * LOAD: `acc = trunc(c * s)`, ACCUM: `acc += trunc(c * s)`, where `c` is
//!   the colour byte / 255;
//! * ADD: `acc = trunc(acc + s)`, MULT: `acc = trunc(acc * value)`;
//! * RETURN: `clamp(acc * (value / 32767), 0, 1)` rounded to 8 bits, written
//!   through the colour mask;
//! * glClear: `acc = trunc(clear * 32767)`.
//!
//! Values saturate at the 16-bit limits (the spec leaves overflow undefined).
//! Every operation and the clear apply inside the scissor box only.

use crate::context::Context;
use crate::dlist::Cmd;
use crate::enums::*;
use crate::error::GlError;
use crate::framebuffer::round255;
use crate::state::Dirty;

/// The accumulation value that stands for 1.
const ONE: f32 = 32767.0;

/// A glAccum operation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Op {
    Accum,
    Load,
    Return,
    Mult,
    Add,
}

impl Op {
    fn from_gl(v: u32) -> Option<Op> {
        Some(match v {
            GL_ACCUM => Op::Accum,
            GL_LOAD => Op::Load,
            GL_RETURN => Op::Return,
            GL_MULT => Op::Mult,
            GL_ADD => Op::Add,
            _ => return None,
        })
    }
}

/// `v` truncated toward zero to a 16-bit value (saturating; NaN is 0).
#[inline(always)]
fn to_acc(v: f32) -> i16 {
    v as i16
}

impl Context {
    /// glClearAccum: the clear value of the accumulation buffer, clamped to [-1, 1].
    pub fn clear_accum(&mut self, r: f32, g: f32, b: f32, a: f32) {
        if self.save(|| Cmd::ClearAccum([r, g, b, a])) {
            return;
        }
        if self.outside() {
            let c = |v: f32| if v.is_nan() { 0.0 } else { v.clamp(-1.0, 1.0) };
            self.set(Dirty::ACCUM, |gr| &mut gr.accum.clear, [c(r), c(g), c(b), c(a)]);
        }
    }

    /// The accumulation part of glClear: the clear value inside the scissor
    /// box (nothing without an accumulation buffer).
    pub(crate) fn clear_accum_plane(&mut self) {
        if !self.fb.has_accum() {
            return;
        }
        let v = self.st.accum.clear.map(|c| to_acc(c * ONE));
        let b = self.draw_bounds();
        let w = self.fb.width.max(0) as usize;
        for y in b[1].max(0)..b[3] {
            let row = y as usize * w;
            if let Some(px) = self.fb.accum.get_mut(row + b[0].max(0) as usize..row + b[2].max(0) as usize) {
                px.fill(v);
            }
        }
    }

    /// glAccum with a raw operation (the C layer's; Rust callers use
    /// [`Context::accum`]): GL_INVALID_ENUM for an unknown one,
    /// GL_INVALID_OPERATION without an accumulation buffer.
    pub(crate) fn accum_raw(&mut self, op: u32, value: f32) {
        if self.save(|| Cmd::Accum(op, value)) {
            return;
        }
        if !self.outside() {
            return;
        }
        let Some(op) = Op::from_gl(op) else {
            self.record_error_why(GlError::InvalidEnum, || format!("0x{op:04x} is not an accumulation operation"));
            return;
        };
        if !self.fb.has_accum() {
            self.record_error_why(GlError::InvalidOperation, || "the context has no accumulation buffer".into());
            return;
        }
        let b = self.draw_bounds();
        let mask = self.color_mask_bits();
        let fb = self.fb_sync();
        let w = fb.width.max(0) as usize;
        let (x0, x1) = (b[0].max(0) as usize, b[2].max(0) as usize);
        if x0 >= x1 {
            return;
        }
        let s = value * ONE;
        let ret = value / ONE;
        for y in b[1].max(0)..b[3] {
            let r = y as usize * w;
            let (Some(acc), Some(col)) = (fb.accum.get_mut(r + x0..r + x1), fb.color.get_mut(r + x0..r + x1)) else { continue };
            match op {
                Op::Load | Op::Accum => {
                    for (a, c) in acc.iter_mut().zip(col.iter()) {
                        let bytes = c.to_le_bytes();
                        for k in 0..4 {
                            let v = to_acc(bytes[k] as f32 / 255.0 * s);
                            a[k] = if op == Op::Load { v } else { a[k].saturating_add(v) };
                        }
                    }
                }
                Op::Add => acc.iter_mut().for_each(|a| *a = a.map(|v| to_acc(v as f32 + s))),
                Op::Mult => acc.iter_mut().for_each(|a| *a = a.map(|v| to_acc(v as f32 * value))),
                Op::Return => {
                    for (a, c) in acc.iter().zip(col.iter_mut()) {
                        let px = u32::from_le_bytes(a.map(|v| round255((v as f32 * ret).clamp(0.0, 1.0) * 255.0)));
                        *c = (*c & !mask) | (px & mask);
                    }
                }
            }
        }
        if op == Op::Return {
            // The image changed outside the queue: the OSMesa buffer must be rewritten.
            self.queue.mark_changed();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The measured Mesa results of the probe (red channel, level L of 255):
    /// LOAD 0.1 then RETURN 10 gives L back for every level; ten ACCUM 0.1
    /// then RETURN 1 too; LOAD 0.3, RETURN 3.3333 too.
    #[test]
    fn rounding_gives_every_level_back_as_in_mesa() {
        for l in 0..=255u32 {
            let c = l as f32 / 255.0;
            let load = |v: f32| to_acc(c * (v * ONE));
            let ret = |a: i16, v: f32| round255((a as f32 * (v / ONE)).clamp(0.0, 1.0) * 255.0) as u32;
            assert_eq!(ret(load(0.1), 10.0), l);
            let mut a = 0i16;
            for _ in 0..10 {
                a = a.saturating_add(load(0.1));
            }
            assert_eq!(ret(a, 1.0), l);
            assert_eq!(ret(load(0.3), 3.3333), l);
        }
        // Truncation toward zero, also for negative values, and saturation.
        assert_eq!(to_acc(-3.9), -3);
        assert_eq!(to_acc(1e9), i16::MAX);
        assert_eq!(to_acc(f32::NAN), 0);
        // The clear value 0.3 is 9830, which returns as 76 (0.3 * 255 = 76.5).
        assert_eq!(to_acc(0.3 * ONE), 9830);
    }

    #[test]
    fn scissor_mask_and_errors() {
        use crate::{AccumOp, ClearMask, Context, GlError};
        let mut ctx = Context::builder(4, 2).accum_bits(16).build().expect("a valid configuration");
        ctx.clear_color(0.2, 0.4, 0.6, 1.0);
        ctx.clear(ClearMask::COLOR);
        ctx.accum(AccumOp::Load, 1.0);
        ctx.clear_color(0.0, 0.0, 0.0, 0.0);
        ctx.clear(ClearMask::COLOR);
        // RETURN inside a scissor box of column 1 only, without green.
        ctx.enable(crate::Capability::ScissorTest);
        ctx.scissor(1, 0, 1, 2).expect("a valid box");
        ctx.color_mask(true, false, true, true);
        ctx.accum(AccumOp::Return, 1.0);
        let px = ctx.read_rgba8();
        assert_eq!(&px[0..4], &[0, 0, 0, 0], "outside the scissor box");
        assert_eq!(&px[4..8], &[51, 0, 153, 255], "inside, green masked");
        // The clear applies inside the scissor box too.
        ctx.color_mask(true, true, true, true);
        ctx.clear_accum(-1.0, 1.0, 0.5, 2.0);
        ctx.clear(ClearMask::ACCUM);
        ctx.disable(crate::Capability::ScissorTest);
        ctx.accum(AccumOp::Return, 1.0);
        let px = ctx.read_rgba8();
        assert_eq!(&px[0..4], &[51, 102, 153, 255], "column 0 kept the loaded colour");
        assert_eq!(&px[4..8], &[0, 255, 127, 255], "column 1 was cleared (clamped to [-1, 1]; 0.5 is 16383, 127)");
        assert_eq!(ctx.get_error(), None);
        ctx.accum_raw(0x1234, 1.0);
        assert_eq!(ctx.get_error(), Some(GlError::InvalidEnum));
        let mut plain = Context::new(2, 2);
        plain.accum(AccumOp::Load, 1.0);
        assert_eq!(plain.get_error(), Some(GlError::InvalidOperation));
        plain.clear(ClearMask::ACCUM);
        assert_eq!(plain.get_error(), None);
    }
}
