//! Pixel rectangles into the framebuffer (OpenGL 1.5 §3.6.4, §3.7, §4.3.3):
//! glDrawPixels, glCopyPixels, glBitmap and glPixelZoom. Each unpacks (or
//! reads) its source into a [`RectCmd`] at the current raster position and
//! queues it with the fragment state of the moment, so its fragments go
//! through the same fragment pipeline as primitives' (see
//! [`crate::raster::rect`]). glCopyPixels reads the framebuffer through
//! `fb_sync`, so it sees everything drawn before it, and its source is
//! captured before its fragments are written: overlapping rectangles copy
//! as if read first.

use super::format::{ClientImage, Kind, Ty};
use super::convert::{unpack_depth_with, unpack_rgba8_with, unpack_stencil_with, Transfer};
use super::{describe, StoreModes, Target};
use crate::context::Context;
use crate::dlist::Cmd;
use crate::enums::*;
use crate::error::GlError;
use crate::raster::fragment::Fast;
use crate::raster::rect::{axis, RectCmd, RectData};
use crate::raster::{FragmentState, Vary, MAX_VARYINGS};
use std::sync::Arc;

/// glBitmap's arguments, with the bitmap unpacked (one byte per pixel).
#[derive(Clone, Debug)]
pub struct BitmapCmd {
    pub size: [i32; 2],
    pub orig: [f32; 2],
    pub advance: [f32; 2],
    /// `size[0] * size[1]` bytes, non-zero for set bits; `None`: no image.
    pub bits: Option<Arc<[u8]>>,
}

/// glDrawPixels' arguments with the client bytes it reads and the unpack
/// modes they were given under (a display list keeps a copy).
#[derive(Clone, Debug)]
pub struct DrawPixelsCmd {
    pub size: [i32; 2],
    pub format: u32,
    pub ty: u32,
    pub modes: StoreModes,
    pub data: Option<Arc<[u8]>>,
}

impl Context {
    /// The bytes glBitmap reads under the unpack modes (`None`: bad size).
    #[doc(hidden)]
    pub fn bitmap_size(&self, w: i32, h: i32) -> Option<usize> {
        if w < 0 || h < 0 {
            return None;
        }
        describe(Target::Any, &self.pixel_store.unpack.planar(), GL_COLOR_INDEX, GL_BITMAP, w as usize, h as usize, 1).ok().map(|i| i.needed())
    }

    /// The bytes glDrawPixels reads under the unpack modes (`None`: bad
    /// arguments, which the call reports).
    #[doc(hidden)]
    pub fn draw_pixels_size(&self, w: i32, h: i32, format: u32, ty: u32) -> Option<usize> {
        if w < 0 || h < 0 {
            return None;
        }
        describe(Target::Any, &self.pixel_store.unpack.planar(), format, ty, w as usize, h as usize, 1).ok().map(|i| i.needed())
    }

    /// glBitmap of a `w` x `h` bitmap in `data` (the bytes
    /// [`Context::bitmap_size`] gives, under the unpack modes; `None` draws
    /// nothing but still moves the raster position).
    pub fn bitmap(&mut self, w: i32, h: i32, orig: [f32; 2], advance: [f32; 2], data: Option<&[u8]>) {
        let bits = match (w > 0 && h > 0, data) {
            (true, Some(src)) => {
                let img = describe(Target::Any, &self.pixel_store.unpack.planar(), GL_COLOR_INDEX, GL_BITMAP, w as usize, h as usize, 1);
                match img {
                    Ok(img) if src.len() >= img.needed() => {
                        let mut out = vec![0u8; img.len()];
                        super::convert::unpack_bits(&img, self.pixel_store.unpack.lsb_first, src, &mut out);
                        Some(Arc::from(out))
                    }
                    _ => None,
                }
            }
            _ => None,
        };
        self.bitmap_cmd(BitmapCmd { size: [w, h], orig, advance, bits });
    }

    /// glBitmap with its bitmap unpacked (also a display list's replay).
    pub(crate) fn bitmap_cmd(&mut self, b: BitmapCmd) {
        if self.save(|| Cmd::Bitmap(Box::new(b.clone()))) {
            return;
        }
        if self.in_begin_end() {
            self.record_error_why(GlError::InvalidOperation, || "glBitmap between glBegin and glEnd".into());
            return;
        }
        let [w, h] = b.size;
        if w < 0 || h < 0 {
            self.record_error_why(GlError::InvalidValue, || format!("negative bitmap size {w}x{h}"));
            return;
        }
        let r = &self.st.current.raster;
        if !r.valid {
            return;
        }
        if self.reporting() {
            self.sink_pixels(GL_BITMAP_TOKEN);
        } else if let Some(bits) = b.bits {
            // The lower-left corner: floor(x_r - x_o), floor(y_r - y_o) (§3.7).
            let origin = [(r.pos[0] - b.orig[0]).floor(), (r.pos[1] - b.orig[1]).floor()];
            self.queue_rect(origin, [1.0, 1.0], [w as usize, h as usize], RectData::Bits(bits));
        }
        self.advance_raster(b.advance[0], b.advance[1]);
    }

    /// glDrawPixels of a `w` x `h` image in `data` (the bytes
    /// [`Context::draw_pixels_size`] gives).
    pub fn draw_pixels(&mut self, w: i32, h: i32, format: u32, ty: u32, data: Option<&[u8]>) {
        let modes = self.pixel_store.unpack.planar();
        // A display list keeps a copy of the bytes.
        let copy = if self.compiling() { data.map(Arc::from) } else { None };
        let cmd = DrawPixelsCmd { size: [w, h], format, ty, modes, data: copy };
        if self.save(|| Cmd::DrawPixels(Box::new(cmd.clone()))) {
            return;
        }
        self.draw_pixels_from(&cmd, data);
    }

    /// glDrawPixels as a display list replays it.
    pub(crate) fn draw_pixels_cmd(&mut self, cmd: &DrawPixelsCmd) {
        self.draw_pixels_from(cmd, cmd.data.as_deref());
    }

    fn draw_pixels_from(&mut self, cmd: &DrawPixelsCmd, data: Option<&[u8]>) {
        if self.in_begin_end() {
            self.record_error_why(GlError::InvalidOperation, || "glDrawPixels between glBegin and glEnd".into());
            return;
        }
        let [w, h] = cmd.size;
        // A negative size first, then the format and type (as Mesa).
        if w < 0 || h < 0 {
            self.record_error_why(GlError::InvalidValue, || format!("negative size {w}x{h}"));
            return;
        }
        let img = match describe(Target::Any, &cmd.modes, cmd.format, cmd.ty, w as usize, h as usize, 1) {
            Ok(img) => img,
            Err((e, why)) => {
                self.record_error_why(e, || why);
                return;
            }
        };
        let missing = match img.kind {
            Kind::Depth if !self.fb.has_depth() => Some("the framebuffer has no depth buffer"),
            Kind::Stencil if !self.fb.has_stencil() => Some("the framebuffer has no stencil buffer"),
            _ => None,
        };
        if let Some(why) = missing {
            self.record_error_why(GlError::InvalidOperation, || why.into());
            return;
        }
        if !self.st.current.raster.valid {
            return;
        }
        if self.reporting() {
            self.sink_pixels(GL_DRAW_PIXEL_TOKEN);
            return;
        }
        if w == 0 || h == 0 {
            return;
        }
        let Some(src) = data.filter(|d| d.len() >= img.needed()) else {
            self.record_error_why(GlError::InvalidValue, || "glDrawPixels without pixels (a NULL pointer)".into());
            return;
        };
        if self.draw_pixels_direct(&img, src) {
            return;
        }
        let n = img.len();
        let tr = self.transfer();
        let rect = match img.kind {
            Kind::Depth => {
                let mut z = vec![0.0f32; n];
                unpack_depth_with(&img, &cmd.modes, &tr, src, &mut z);
                let max = self.fb.depth_max;
                RectData::Depth(z.iter().map(|&z| crate::framebuffer::depth_value(z as f64, max)).collect())
            }
            Kind::Stencil => {
                let mut s = zeroed::<u8>(n);
                unpack_stencil_with(&img, &cmd.modes, &tr, src, slice_mut(&mut s));
                RectData::Stencil(s)
            }
            _ => {
                let mut c = zeroed::<u32>(n);
                unpack_rgba8_with(&img, &cmd.modes, &tr, src, slice_mut(&mut c));
                RectData::Color(c)
            }
        };
        let r = &self.st.current.raster;
        self.queue_rect([r.pos[0], r.pos[1]], self.st.pixel.zoom, [w as usize, h as usize], rect);
    }

    /// The fast path of an unzoomed RGBA / UNSIGNED_BYTE image under a
    /// pipeline that only stores colours (no test, blend, texture, fog,
    /// query; full colour mask; no pixel transfer): after everything queued
    /// before it, its rows are copied from the client's bytes straight into
    /// the colour buffer, one copy instead of an unpack, a queued rectangle
    /// and its replay. Returns whether it drew.
    fn draw_pixels_direct(&mut self, img: &ClientImage, src: &[u8]) -> bool {
        if img.kind != Kind::Color || img.format != GL_RGBA || img.ty_info != Ty::U8 || self.st.pixel.zoom != [1.0, 1.0] || !self.transfer().is_identity() {
            return false;
        }
        let ops = self.pixel_ops();
        if ops.pipeline.fast != Some(Fast::Plain) || ops.key.color_mask != u32::MAX || ops.pipeline.nothing {
            return false;
        }
        let r = self.st.current.raster.pos;
        let ((x0, x1), (y0, y1)) = (axis(r[0], 1.0, img.width), axis(r[1], 1.0, img.height));
        let b = ops.bounds;
        let fb = self.fb_sync();
        let (xa, xb) = (x0.max(b[0].max(0) as i64), x1.min(b[2].min(fb.width) as i64));
        let (ya, yb) = (y0.max(b[1].max(0) as i64), y1.min(b[3].min(fb.height) as i64));
        if xa < xb && ya < yb {
            let w = fb.width as usize;
            let len = (xb - xa) as usize;
            // Source pixel of window column xa, and of window row y.
            let n0 = (xa - x0) as usize;
            for y in ya..yb {
                let row = &src[img.row_offset((y - y0) as usize, 0) + n0 * 4..][..len * 4];
                let at = y as usize * w + xa as usize;
                for (d, p) in fb.color[at..at + len].iter_mut().zip(row.chunks_exact(4)) {
                    *d = u32::from_le_bytes([p[0], p[1], p[2], p[3]]);
                }
            }
            self.queue.mark_changed();
        }
        true
    }

    /// glCopyPixels of the window rectangle at (x, y) of `w` x `h` to the
    /// raster position; `ty` is GL_COLOR, GL_DEPTH or GL_STENCIL. Source
    /// pixels outside the window make no fragments.
    pub fn copy_pixels(&mut self, x: i32, y: i32, w: i32, h: i32, ty: u32) {
        if self.save(|| Cmd::CopyPixels([x, y, w, h], ty)) {
            return;
        }
        if self.in_begin_end() {
            self.record_error_why(GlError::InvalidOperation, || "glCopyPixels between glBegin and glEnd".into());
            return;
        }
        if w < 0 || h < 0 {
            self.record_error_why(GlError::InvalidValue, || format!("negative size {w}x{h}"));
            return;
        }
        if !matches!(ty, GL_COLOR | GL_DEPTH | GL_STENCIL) {
            self.record_error_why(GlError::InvalidEnum, || format!("0x{ty:04x} is not GL_COLOR, GL_DEPTH or GL_STENCIL"));
            return;
        }
        if (ty == GL_DEPTH && !self.fb.has_depth()) || (ty == GL_STENCIL && !self.fb.has_stencil()) {
            self.record_error_why(GlError::InvalidOperation, || "the framebuffer has no such buffer".into());
            return;
        }
        if ty == GL_COLOR && !self.color_readable() {
            return;
        }
        if !self.st.current.raster.valid {
            return;
        }
        if self.reporting() {
            self.sink_pixels(GL_COPY_PIXEL_TOKEN);
            return;
        }
        // The source inside the window, read after everything queued before.
        let fb = self.fb_sync();
        let (fw, fh) = (fb.width as i64, fb.height as i64);
        let (x, y, w, h) = (x as i64, y as i64, w as i64, h as i64);
        let (x0, y0, x1, y1) = (x.max(0), y.max(0), (x + w).min(fw), (y + h).min(fh));
        if x1 <= x0 || y1 <= y0 {
            return;
        }
        let (cw, ch) = ((x1 - x0) as usize, (y1 - y0) as usize);
        let stride = fb.width as usize;
        let rows = (y0 as usize..y1 as usize).map(|r| r * stride + x0 as usize..r * stride + x0 as usize + cw);
        // The pixel transfer, once (§4.3.3).
        let tr = Transfer::new(&self.st.g.pixel.transfer, &self.pixel_maps);
        let fb = &self.fb;
        let data = match ty {
            GL_COLOR if tr.is_identity() => RectData::Color(rows.flat_map(|r| fb.color[r].iter().copied()).collect()),
            GL_COLOR => RectData::Color(rows.flat_map(|r| fb.color[r].iter().map(|&c| tr.rgba8(c))).collect()),
            GL_DEPTH if tr.depth_identity() => RectData::Depth(rows.flat_map(|r| fb.depth[r].iter().copied()).collect()),
            GL_DEPTH => {
                let max = fb.depth_max;
                let scale = |d: u32| crate::framebuffer::depth_value(tr.depth((d as f64 / max.max(1) as f64) as f32).clamp(0.0, 1.0) as f64, max);
                RectData::Depth(rows.flat_map(|r| fb.depth[r].iter().map(|&d| scale(d))).collect())
            }
            _ if tr.stencil_identity() => RectData::Stencil(rows.flat_map(|r| fb.stencil[r].iter().copied()).collect()),
            _ => RectData::Stencil(rows.flat_map(|r| fb.stencil[r].iter().map(|&s| tr.stencil(s as i64) as u8)).collect()),
        };
        let zoom = self.st.pixel.zoom;
        let r = &self.st.current.raster;
        // The clipped source's corner lands where its pixels would have.
        let origin = [r.pos[0] + zoom[0] * (x0 - x) as f32, r.pos[1] + zoom[1] * (y0 - y) as f32];
        self.queue_rect(origin, zoom, [cw, ch], data);
    }

    /// glPixelZoom.
    pub fn pixel_zoom(&mut self, zx: f32, zy: f32) {
        if self.save(|| Cmd::PixelZoom(zx, zy)) {
            return;
        }
        if self.in_begin_end() {
            self.record_error_why(GlError::InvalidOperation, || "glPixelZoom between glBegin and glEnd".into());
            return;
        }
        self.st.g.pixel.zoom = [zx, zy];
    }

    /// glDrawBuffer. The context has one colour buffer, the front left one
    /// (single-buffered, mono, no aux buffers); GL_BACK and GL_BACK_LEFT name
    /// it too (as Mesa's OSMesa contexts accept them), GL_NONE writes no
    /// colour; a buffer the context lacks is GL_INVALID_OPERATION.
    pub fn draw_buffer(&mut self, mode: u32) {
        if self.save(|| Cmd::DrawBuffer(mode)) {
            return;
        }
        if self.in_begin_end() {
            self.record_error_why(GlError::InvalidOperation, || "glDrawBuffer between glBegin and glEnd".into());
            return;
        }
        if let Some(m) = self.color_buffer_arg(mode, false) {
            self.set(crate::state::Dirty::COLOR, |g| &mut g.color.draw_buffer, m);
        }
    }

    /// glReadBuffer: as glDrawBuffer (GL_FRONT_AND_BACK and GL_NONE accepted,
    /// as Mesa; colours cannot be read or copied from GL_NONE).
    pub fn read_buffer(&mut self, mode: u32) {
        if self.save(|| Cmd::ReadBuffer(mode)) {
            return;
        }
        if self.in_begin_end() {
            self.record_error_why(GlError::InvalidOperation, || "glReadBuffer between glBegin and glEnd".into());
            return;
        }
        if let Some(m) = self.color_buffer_arg(mode, true) {
            self.st.g.pixel.read_buffer = m;
        }
    }

    /// The buffer `mode` of glDrawBuffer / glReadBuffer names, or the error.
    fn color_buffer_arg(&mut self, mode: u32, read: bool) -> Option<u32> {
        match mode {
            GL_FRONT | GL_FRONT_LEFT | GL_LEFT | GL_BACK | GL_BACK_LEFT | GL_FRONT_AND_BACK | GL_NONE => Some(mode),
            GL_RIGHT | GL_FRONT_RIGHT | GL_BACK_RIGHT | GL_AUX0..=GL_AUX3 => {
                self.record_error_why(GlError::InvalidOperation, || format!("the context has no buffer 0x{mode:04x} (single-buffered, mono, no aux buffers)"));
                None
            }
            _ => {
                let what = if read { "glReadBuffer" } else { "glDrawBuffer" };
                self.record_error_why(GlError::InvalidEnum, || format!("0x{mode:04x} is not a buffer for {what}"));
                None
            }
        }
    }

    /// GL_INVALID_OPERATION (and `false`) when colours are read with
    /// glReadBuffer(GL_NONE).
    pub(crate) fn color_readable(&mut self) -> bool {
        if self.st.pixel.read_buffer == GL_NONE {
            self.record_error_why(GlError::InvalidOperation, || "the read buffer is GL_NONE".into());
            return false;
        }
        true
    }

    /// Queues a rectangle of `data` at window position `origin` with the
    /// raster position's data and the current fragment state.
    fn queue_rect(&mut self, origin: [f32; 2], zoom: [f32; 2], size: [usize; 2], data: RectData) {
        let ops = self.pixel_ops();
        let r = &self.st.current.raster;
        let layout = ops.key.layout;
        let mut var: Vary = [0.0; MAX_VARYINGS];
        if layout.secondary {
            var[..3].copy_from_slice(&r.secondary[..3]);
        }
        if layout.fog {
            var[layout.fog_at()] = r.distance;
        }
        for (u, &n) in layout.tex.iter().enumerate() {
            let (at, t) = (layout.tex_at(u), r.tex[u]);
            match n {
                2 => var[at..at + 2].copy_from_slice(&[t[0], t[3]]),
                3 => var[at..at + 3].copy_from_slice(&[t[0], t[1], t[3]]),
                4 => var[at..at + 4].copy_from_slice(&t),
                _ => {}
            }
        }
        let cmd = RectCmd { origin, zoom, size, data, z: r.pos[2], color: r.color.map(|c| c * 255.0), var: 0 };
        self.queue.rect(&mut self.fb, &ops, cmd, &var);
    }

    /// The fragment state of pixel fragments: the current one, without
    /// per-fragment lighting (pixel fragments carry no normal; the raster
    /// colour was lit per vertex).
    fn pixel_ops(&mut self) -> Arc<FragmentState> {
        let ops = self.derive().ops.clone();
        if !ops.key.phong {
            return ops;
        }
        let mut st = (*ops).clone();
        st.key.phong = false;
        st.light = None;
        st.pipeline = crate::raster::fragment::Pipeline::compile(&st.key);
        Arc::new(st)
    }
}

/// A shared slice of `n` zeros, allocated once (unpacking writes into it
/// through [`slice_mut`] before anything else holds it).
fn zeroed<T: Copy + Default>(n: usize) -> Arc<[T]> {
    std::iter::repeat(T::default()).take(n).collect()
}

/// The contents of a slice made by [`zeroed`], not yet shared.
fn slice_mut<T>(a: &mut Arc<[T]>) -> &mut [T] {
    Arc::get_mut(a).expect("a fresh slice has one owner")
}
