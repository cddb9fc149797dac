//! Selection and feedback (OpenGL 1.5 §5.2, §5.3): the render modes in
//! which primitives are not rasterized but reported.
//!
//! Both replace the raster queue as the sink of the primitive assembler
//! (`vertex/assemble.rs`): a point, line or polygon that survives
//! clipping, culling and polygon mode is handed to [`Context::sink_point`],
//! [`Context::sink_line`] or [`Context::sink_polygon`] instead of the queue.
//! In GL_SELECT mode that sets the hit flag and widens the hit's depth
//! range; in GL_FEEDBACK mode it appends tokens and vertices.
//!
//! The records are collected here, in the core, and copied to the
//! application's buffer by the C entry point when glRenderMode leaves the
//! mode (the buffer's contents are defined only then, §5.2): the core never
//! writes through a client pointer. A buffer too small keeps what fits and
//! glRenderMode returns −1.

use crate::context::Context;
use crate::dlist::Cmd;
use crate::enums::*;
use crate::error::{GlError, GlResult};
use crate::raster::{Vary, WinVertex};
use crate::state::Dirty;

/// GL_MAX_NAME_STACK_DEPTH (Mesa's value).
pub const MAX_NAME_STACK_DEPTH: usize = 64;

/// The render mode (GL_RENDER_MODE).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum RenderMode {
    /// Primitives are rasterized.
    #[default]
    Render,
    /// Hit records of the name stack.
    Select,
    /// Tokens and vertices.
    Feedback,
}

impl RenderMode {
    /// The GL enum.
    pub fn to_gl(self) -> u32 {
        match self {
            RenderMode::Render => GL_RENDER,
            RenderMode::Select => GL_SELECT,
            RenderMode::Feedback => GL_FEEDBACK,
        }
    }
}

/// What glFeedbackBuffer's type asks for per vertex.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum FeedbackType {
    /// x, y.
    #[default]
    D2,
    /// x, y, z.
    D3,
    /// x, y, z, r, g, b, a.
    D3Color,
    /// x, y, z, r, g, b, a, s, t, r, q.
    D3ColorTexture,
    /// x, y, z, w, r, g, b, a, s, t, r, q.
    D4ColorTexture,
}

impl FeedbackType {
    /// The type for a GL enum.
    pub fn from_gl(e: u32) -> Option<FeedbackType> {
        Some(match e {
            GL_2D => FeedbackType::D2,
            GL_3D => FeedbackType::D3,
            GL_3D_COLOR => FeedbackType::D3Color,
            GL_3D_COLOR_TEXTURE => FeedbackType::D3ColorTexture,
            GL_4D_COLOR_TEXTURE => FeedbackType::D4ColorTexture,
            _ => return None,
        })
    }

    /// The GL enum.
    pub fn to_gl(self) -> u32 {
        match self {
            FeedbackType::D2 => GL_2D,
            FeedbackType::D3 => GL_3D,
            FeedbackType::D3Color => GL_3D_COLOR,
            FeedbackType::D3ColorTexture => GL_3D_COLOR_TEXTURE,
            FeedbackType::D4ColorTexture => GL_4D_COLOR_TEXTURE,
        }
    }

    /// Whether vertices carry texture coordinates.
    pub fn texture(self) -> bool {
        matches!(self, FeedbackType::D3ColorTexture | FeedbackType::D4ColorTexture)
    }
}

/// Selection state: the buffer, the name stack and the hit in progress.
#[derive(Clone, Debug, Default)]
pub struct Selection {
    /// glSelectBuffer's pointer (an address; GL_SELECTION_BUFFER_POINTER).
    pub buffer: usize,
    /// glSelectBuffer's size in words (GL_SELECTION_BUFFER_SIZE).
    pub size: usize,
    /// The name stack.
    pub names: Vec<u32>,
    /// A primitive hit since the last record was written.
    hit: bool,
    /// The hit's depth range, window z in [0, 1].
    zmin: f32,
    zmax: f32,
    /// The records written (at most `size` words).
    records: Vec<u32>,
    /// Words the records needed (more than `size` on overflow).
    words: usize,
    /// Records written.
    hits: i32,
}

/// Feedback state: the buffer and the values written.
#[derive(Clone, Debug, Default)]
pub struct Feedback {
    /// glFeedbackBuffer's pointer (an address; GL_FEEDBACK_BUFFER_POINTER).
    pub buffer: usize,
    /// glFeedbackBuffer's size in values (GL_FEEDBACK_BUFFER_SIZE).
    pub size: usize,
    /// glFeedbackBuffer's type (GL_FEEDBACK_BUFFER_TYPE).
    pub kind: FeedbackType,
    /// The values written (at most `size`).
    values: Vec<f32>,
    /// Values the tokens needed (more than `size` on overflow).
    count: usize,
}

/// The render mode with the selection and feedback state.
#[derive(Clone, Debug, Default)]
pub struct RenderState {
    /// GL_RENDER_MODE.
    pub mode: RenderMode,
    /// Selection.
    pub select: Selection,
    /// Feedback.
    pub feedback: Feedback,
}

/// What glRenderMode leaves behind for the caller's buffer.
#[derive(Debug, PartialEq)]
pub enum ModeOutput {
    /// Nothing to copy.
    None,
    /// Hit records for the selection buffer at this address.
    Select(usize, Vec<u32>),
    /// Values for the feedback buffer at this address.
    Feedback(usize, Vec<f32>),
}

/// A vertex as feedback reports it.
#[derive(Clone, Copy, Debug)]
pub struct FeedbackVertex {
    /// Window x, y, z and clip w.
    pub pos: [f32; 4],
    /// RGBA.
    pub color: [f32; 4],
    /// Texture coordinates of unit 0 (s, t, r, q).
    pub tex: [f32; 4],
}

impl Selection {
    /// Widens the hit by window depth `z`.
    fn hit(&mut self, z: f32) {
        let z = if z.is_nan() { 0.0 } else { z.clamp(0.0, 1.0) };
        if !self.hit {
            self.hit = true;
            self.zmin = z;
            self.zmax = z;
        } else {
            self.zmin = self.zmin.min(z);
            self.zmax = self.zmax.max(z);
        }
    }

    fn word(&mut self, w: u32) {
        if self.records.len() < self.size {
            self.records.push(w);
        }
        self.words += 1;
    }

    /// Writes the hit record, if a primitive hit since the last one
    /// (§5.2: the number of names, the depth range scaled to 0 … 2^32 − 1,
    /// the name stack bottom first).
    fn write_record(&mut self) {
        if !self.hit {
            return;
        }
        let scale = |z: f32| (z as f64 * u32::MAX as f64).round() as u32;
        self.word(self.names.len() as u32);
        self.word(scale(self.zmin));
        self.word(scale(self.zmax));
        for k in 0..self.names.len() {
            self.word(self.names[k]);
        }
        self.hits += 1;
        self.hit = false;
    }

    /// Starts selecting: no records, no hit.
    fn start(&mut self) {
        self.records.clear();
        self.words = 0;
        self.hits = 0;
        self.hit = false;
    }
}

impl Feedback {
    fn value(&mut self, v: f32) {
        if self.values.len() < self.size {
            self.values.push(v);
        }
        self.count += 1;
    }

    fn vertex(&mut self, v: &FeedbackVertex) {
        let k = self.kind;
        self.value(v.pos[0]);
        self.value(v.pos[1]);
        if k != FeedbackType::D2 {
            self.value(v.pos[2]);
        }
        if k == FeedbackType::D4ColorTexture {
            self.value(v.pos[3]);
        }
        if k != FeedbackType::D2 && k != FeedbackType::D3 {
            v.color.iter().for_each(|&c| self.value(c));
        }
        if k.texture() {
            v.tex.iter().for_each(|&t| self.value(t));
        }
    }

    fn start(&mut self) {
        self.values.clear();
        self.count = 0;
    }
}

impl Context {
    /// glRenderMode: enters `mode` and returns what the mode left returns
    /// (the hit count or the number of feedback values, −1 on overflow, 0
    /// from GL_RENDER) with the records for the caller's buffer.
    pub fn render_mode(&mut self, mode: u32) -> (i32, ModeOutput) {
        if !self.outside() {
            return (0, ModeOutput::None);
        }
        let next = match mode {
            GL_RENDER => RenderMode::Render,
            GL_SELECT => RenderMode::Select,
            GL_FEEDBACK => RenderMode::Feedback,
            _ => {
                self.gl_error(GlError::InvalidEnum, "glRenderMode: not GL_RENDER, GL_SELECT or GL_FEEDBACK");
                return (0, ModeOutput::None);
            }
        };
        // §5.2, §5.3: selecting or feeding back needs a buffer first (Mesa
        // also refuses a buffer of size 0). (Mesa
        // enters the mode all the same; the spec's error has no effect.)
        if next == RenderMode::Select && self.render.select.size == 0 {
            self.gl_error(GlError::InvalidOperation, "glRenderMode(GL_SELECT): glSelectBuffer was not called");
            return (0, ModeOutput::None);
        }
        if next == RenderMode::Feedback && self.render.feedback.size == 0 {
            self.gl_error(GlError::InvalidOperation, "glRenderMode(GL_FEEDBACK): glFeedbackBuffer was not called");
            return (0, ModeOutput::None);
        }
        let r = &mut self.render;
        let out = match r.mode {
            RenderMode::Render => (0, ModeOutput::None),
            RenderMode::Select => {
                let s = &mut r.select;
                s.write_record();
                let n = if s.words > s.size { -1 } else { s.hits };
                s.names.clear();
                (n, ModeOutput::Select(s.buffer, std::mem::take(&mut s.records)))
            }
            RenderMode::Feedback => {
                let f = &mut r.feedback;
                let n = if f.count > f.size { -1 } else { f.count as i32 };
                (n, ModeOutput::Feedback(f.buffer, std::mem::take(&mut f.values)))
            }
        };
        match next {
            RenderMode::Select => r.select.start(),
            RenderMode::Feedback => r.feedback.start(),
            RenderMode::Render => {}
        }
        let texture_before = r.mode == RenderMode::Feedback && r.feedback.kind.texture();
        r.mode = next;
        if texture_before != (next == RenderMode::Feedback && r.feedback.kind.texture()) {
            // Feedback of texture coordinates computes unit 0's.
            self.mark(Dirty::TEXTURE);
        }
        out
    }

    /// glSelectBuffer: `size` words at address `buffer`.
    pub fn select_buffer(&mut self, size: i32, buffer: usize) -> GlResult {
        if !self.outside() {
            return Err(GlError::InvalidOperation);
        }
        if size < 0 {
            return self.reject(GlError::InvalidValue);
        }
        if self.render.mode == RenderMode::Select {
            return self.reject(GlError::InvalidOperation);
        }
        self.render.select.buffer = buffer;
        self.render.select.size = size as usize;
        Ok(())
    }

    /// glFeedbackBuffer: `size` values of `kind` at address `buffer`.
    pub fn feedback_buffer(&mut self, size: i32, kind: u32, buffer: usize) -> GlResult {
        if !self.outside() {
            return Err(GlError::InvalidOperation);
        }
        let Some(kind) = FeedbackType::from_gl(kind) else {
            return self.reject(GlError::InvalidEnum);
        };
        if size < 0 {
            return self.reject(GlError::InvalidValue);
        }
        if self.render.mode == RenderMode::Feedback {
            return self.reject(GlError::InvalidOperation);
        }
        let f = &mut self.render.feedback;
        f.buffer = buffer;
        f.size = size as usize;
        f.kind = kind;
        Ok(())
    }

    /// glInitNames.
    pub fn init_names(&mut self) {
        if self.save(|| Cmd::InitNames) || !self.outside() || self.render.mode != RenderMode::Select {
            return;
        }
        let s = &mut self.render.select;
        s.write_record();
        s.names.clear();
    }

    /// glPushName.
    pub fn push_name(&mut self, name: u32) {
        if self.save(|| Cmd::PushName(name)) || !self.outside() || self.render.mode != RenderMode::Select {
            return;
        }
        let s = &mut self.render.select;
        s.write_record();
        if s.names.len() >= MAX_NAME_STACK_DEPTH {
            self.gl_error(GlError::StackOverflow, "glPushName: the name stack is full");
        } else {
            s.names.push(name);
        }
    }

    /// glPopName.
    pub fn pop_name(&mut self) {
        if self.save(|| Cmd::PopName) || !self.outside() || self.render.mode != RenderMode::Select {
            return;
        }
        let s = &mut self.render.select;
        s.write_record();
        if s.names.pop().is_none() {
            self.gl_error(GlError::StackUnderflow, "glPopName: the name stack is empty");
        }
    }

    /// glLoadName.
    pub fn load_name(&mut self, name: u32) {
        if self.save(|| Cmd::LoadName(name)) || !self.outside() || self.render.mode != RenderMode::Select {
            return;
        }
        if self.render.select.names.is_empty() {
            self.gl_error(GlError::InvalidOperation, "glLoadName: the name stack is empty");
            return;
        }
        let s = &mut self.render.select;
        s.write_record();
        if let Some(top) = s.names.last_mut() {
            *top = name;
        }
    }

    /// glPassThrough.
    pub fn pass_through(&mut self, token: f32) {
        if self.save(|| Cmd::PassThrough(token)) || !self.outside() || self.render.mode != RenderMode::Feedback {
            return;
        }
        let f = &mut self.render.feedback;
        f.value(GL_PASS_THROUGH_TOKEN as f32);
        f.value(token);
    }

    /// Whether primitives go to selection or feedback instead of the queue.
    #[inline(always)]
    pub(crate) fn reporting(&self) -> bool {
        self.render.mode != RenderMode::Render
    }

    /// Whether feedback needs unit 0's texture coordinates from the vertex stages.
    pub(crate) fn feedback_texture(&self) -> bool {
        self.render.mode == RenderMode::Feedback && self.render.feedback.kind.texture()
    }

    /// The feedback form of window vertex `w` with varyings `v`.
    fn feedback_vertex(&self, w: &WinVertex, v: &Vary) -> FeedbackVertex {
        let layout = self.derived.stages.layout;
        let tex = if layout.tex[0] == 4 {
            let at = layout.tex_at(0);
            [v[at], v[at + 1], v[at + 2], v[at + 3]]
        } else {
            [0.0, 0.0, 0.0, 1.0]
        };
        let w_clip = if w.inv_w != 0.0 { 1.0 / w.inv_w } else { 0.0 };
        FeedbackVertex { pos: [w.x, w.y, w.z, w_clip], color: w.color, tex }
    }

    /// A raster position was set at window depth `z`: a hit in selection
    /// mode (§5.2).
    pub(crate) fn raster_hit(&mut self, z: f32) {
        if self.render.mode == RenderMode::Select {
            self.render.select.hit(z);
        }
    }

    /// glBitmap, glDrawPixels or glCopyPixels in feedback mode (§5.3):
    /// `token` and the raster position as a vertex. Nothing in selection
    /// mode (no hit, as Mesa).
    pub(crate) fn sink_pixels(&mut self, token: u32) {
        if self.render.mode != RenderMode::Feedback {
            return;
        }
        let r = &self.st.current.raster;
        let fv = FeedbackVertex { pos: r.pos, color: r.color, tex: r.tex[0] };
        let f = &mut self.render.feedback;
        f.value(token as f32);
        f.vertex(&fv);
    }

    /// A point that survived clipping, in a reporting mode.
    pub(crate) fn sink_point(&mut self, w: &WinVertex, v: &Vary) {
        match self.render.mode {
            RenderMode::Render => {}
            RenderMode::Select => self.render.select.hit(w.z),
            RenderMode::Feedback => {
                let fv = self.feedback_vertex(w, v);
                let f = &mut self.render.feedback;
                f.value(GL_POINT_TOKEN as f32);
                f.vertex(&fv);
            }
        }
    }

    /// A line segment that survived clipping, in a reporting mode; `reset`
    /// marks the first edge of a polygon's outline (GL_LINE_RESET_TOKEN, as
    /// Mesa reports them: line primitives always come as GL_LINE_TOKEN).
    pub(crate) fn sink_line(&mut self, w: [&WinVertex; 2], v: [&Vary; 2], reset: bool) {
        match self.render.mode {
            RenderMode::Render => {}
            RenderMode::Select => {
                self.render.select.hit(w[0].z);
                self.render.select.hit(w[1].z);
            }
            RenderMode::Feedback => {
                let (a, b) = (self.feedback_vertex(w[0], v[0]), self.feedback_vertex(w[1], v[1]));
                let f = &mut self.render.feedback;
                f.value(if reset { GL_LINE_RESET_TOKEN } else { GL_LINE_TOKEN } as f32);
                f.vertex(&a);
                f.vertex(&b);
            }
        }
    }

    /// A filled polygon (a triangle, or a triangle clipped into a convex
    /// polygon) that survived clipping and culling, in a reporting mode.
    /// Feedback reports triangles, as Mesa does: the triangle as given, or
    /// a clipped polygon as the fan (i − 1, i, 0).
    pub(crate) fn sink_polygon(&mut self, w: &[WinVertex], v: &[Vary], clipped: bool) {
        match self.render.mode {
            RenderMode::Render => {}
            RenderMode::Select => w.iter().for_each(|w| self.render.select.hit(w.z)),
            RenderMode::Feedback => {
                let n = w.len();
                let tri = |k: usize| -> [usize; 3] {
                    if clipped {
                        [k + 1, k + 2, 0]
                    } else {
                        [0, 1, 2]
                    }
                };
                let count = if clipped { n.saturating_sub(2) } else { (n >= 3) as usize };
                for k in 0..count {
                    let idx = tri(k);
                    let fv = idx.map(|i| self.feedback_vertex(&w[i], &v[i]));
                    let f = &mut self.render.feedback;
                    f.value(GL_POLYGON_TOKEN as f32);
                    f.value(3.0);
                    fv.iter().for_each(|x| f.vertex(x));
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::types::{Face, MatrixMode, PolygonMode, PrimitiveMode};

    /// A 100x100 context with window coordinates as object coordinates, in
    /// feedback mode of `kind`.
    fn feedback_context(kind: u32) -> Context {
        let mut c = Context::new(100, 100);
        let _ = c.ortho(0.0, 100.0, 0.0, 100.0, -1.0, 1.0);
        c.feedback_buffer(1000, kind, 1).unwrap();
        assert_eq!(c.render_mode(GL_FEEDBACK).0, 0);
        c
    }

    /// The feedback values, rounded to 1/1000 (window coordinates carry
    /// float rounding).
    fn values(c: &mut Context) -> Vec<f32> {
        match c.render_mode(GL_RENDER) {
            (n, ModeOutput::Feedback(1, v)) => {
                assert_eq!(n as usize, v.len());
                v.iter().map(|x| (x * 1000.0).round() / 1000.0).collect()
            }
            other => panic!("{other:?}"),
        }
    }

    /// The tokens of 2D feedback values (each vertex 2 values).
    fn tokens(v: &[f32]) -> Vec<u32> {
        let (mut k, mut out) = (0, vec![]);
        while k < v.len() {
            let t = v[k] as u32;
            out.push(t);
            k += 1 + match t {
                GL_POINT_TOKEN => 2,
                GL_LINE_TOKEN | GL_LINE_RESET_TOKEN => 4,
                GL_POLYGON_TOKEN => 1 + 2 * v[k + 1] as usize,
                GL_PASS_THROUGH_TOKEN => 1,
                _ => panic!("token {t}"),
            };
        }
        out
    }

    #[test]
    fn outlines_reset_once_per_polygon_and_lines_never() {
        let mut c = feedback_context(GL_2D);
        c.polygon_mode(Face::FrontAndBack, PolygonMode::Line);
        c.begin(PrimitiveMode::Quads).vertex2f(10.0, 10.0).vertex2f(20.0, 10.0).vertex2f(20.0, 20.0).vertex2f(10.0, 20.0);
        c.begin(PrimitiveMode::Triangles).vertex2f(30.0, 10.0).vertex2f(40.0, 10.0).vertex2f(40.0, 20.0).vertex2f(50.0, 10.0).vertex2f(60.0, 10.0).vertex2f(60.0, 20.0);
        c.begin(PrimitiveMode::LineStrip).vertex2f(10.0, 50.0).vertex2f(20.0, 50.0).vertex2f(20.0, 60.0);
        let v = values(&mut c);
        let (r, l) = (GL_LINE_RESET_TOKEN, GL_LINE_TOKEN);
        assert_eq!(tokens(&v), vec![r, l, l, l, r, l, l, r, l, l, l, l]);
        // The quad's outline in Mesa's order: v3→v0 first.
        assert_eq!(&v[1..5], &[10.0, 20.0, 10.0, 10.0]);
    }

    #[test]
    fn polygon_outline_and_points_in_mesa_order() {
        let mut c = feedback_context(GL_2D);
        c.polygon_mode(Face::FrontAndBack, PolygonMode::Line);
        c.begin(PrimitiveMode::Polygon).vertex2f(10.0, 10.0).vertex2f(30.0, 10.0).vertex2f(30.0, 30.0).vertex2f(10.0, 30.0);
        let v = values(&mut c);
        let starts: Vec<[f32; 2]> = v.chunks(5).map(|e| [e[1], e[2]]).collect();
        assert_eq!(starts, vec![[10.0, 10.0], [30.0, 10.0], [30.0, 30.0], [10.0, 30.0]]);
        let mut c = feedback_context(GL_2D);
        c.polygon_mode(Face::FrontAndBack, PolygonMode::Point);
        c.begin(PrimitiveMode::Polygon).vertex2f(10.0, 10.0).vertex2f(30.0, 10.0).vertex2f(30.0, 30.0).vertex2f(10.0, 30.0);
        let v = values(&mut c);
        let pts: Vec<[f32; 2]> = v.chunks(3).map(|e| [e[1], e[2]]).collect();
        assert_eq!(pts, vec![[30.0, 10.0], [10.0, 10.0], [30.0, 30.0], [10.0, 30.0]]);
    }

    /// §2.14.7: flatshading comes before feedback (Mesa 22.3's drivers report
    /// each vertex's own colour).
    #[test]
    fn feedback_colours_are_flat_shaded() {
        let mut c = feedback_context(GL_3D_COLOR);
        c.shade_model(crate::types::ShadeModel::Flat);
        c.begin(PrimitiveMode::Triangles).color3f(1.0, 0.0, 0.0).vertex2f(10.0, 10.0).color3f(0.0, 1.0, 0.0).vertex2f(30.0, 10.0).color3f(0.0, 0.0, 1.0).vertex2f(20.0, 30.0);
        let v = values(&mut c);
        assert_eq!(v.len(), 2 + 3 * 7);
        for k in 0..3 {
            assert_eq!(&v[2 + 7 * k + 3..2 + 7 * k + 7], &[0.0, 0.0, 1.0, 1.0], "vertex {k}");
        }
    }

    /// §2.10.2: texture coordinates go through the texture matrix whether
    /// or not the unit textures (Mesa skips it for disabled units).
    #[test]
    fn feedback_texture_coordinates_through_the_texture_matrix() {
        let mut c = feedback_context(GL_3D_COLOR_TEXTURE);
        c.matrix_mode(MatrixMode::Texture);
        c.translate(0.5, 0.0, 0.0);
        c.scale(2.0, 1.0, 1.0);
        c.begin(PrimitiveMode::Points).tex_coord4f(1.0, 2.0, 3.0, 2.0).vertex2f(10.0, 10.0);
        let v = values(&mut c);
        assert_eq!(v.len(), 12);
        assert_eq!(&v[8..], &[3.0, 2.0, 3.0, 2.0]);
    }

    #[test]
    fn name_stack_rules() {
        let mut c = Context::new(10, 10);
        // Ignored outside selection.
        c.push_name(1);
        assert_eq!(c.get_error(), None);
        assert_eq!(c.render_mode(GL_SELECT).0, 0);
        assert_eq!(c.get_error(), Some(GlError::InvalidOperation), "no buffer yet");
        c.select_buffer(64, 1).unwrap();
        c.render_mode(GL_SELECT);
        c.load_name(3);
        assert_eq!(c.get_error(), Some(GlError::InvalidOperation));
        c.pop_name();
        assert_eq!(c.get_error(), Some(GlError::StackUnderflow));
        for k in 0..MAX_NAME_STACK_DEPTH as u32 {
            c.push_name(k);
        }
        assert_eq!(c.get_error(), None);
        c.push_name(99);
        assert_eq!(c.get_error(), Some(GlError::StackOverflow));
        assert_eq!(c.select_buffer(64, 1), Err(GlError::InvalidOperation));
        c.get_error();
        c.init_names();
        c.push_name(7);
        c.begin(PrimitiveMode::Points).vertex3f(0.0, 0.0, 0.5);
        c.begin(PrimitiveMode::Points).vertex3f(0.0, 0.0, -0.5);
        match c.render_mode(GL_RENDER) {
            (1, ModeOutput::Select(1, r)) => {
                assert_eq!(r.len(), 4);
                assert_eq!((r[0], r[3]), (1, 7));
                // Window z 0.25 and 0.75 (the default projection is the identity).
                assert_eq!(r[1], (0.25f64 * u32::MAX as f64).round() as u32);
                assert_eq!(r[2], (0.75f64 * u32::MAX as f64).round() as u32);
            }
            other => panic!("{other:?}"),
        }
        // Leaving selection empties the name stack.
        c.render_mode(GL_SELECT);
        assert!(c.render.select.names.is_empty());
    }

    #[test]
    fn hit_records_scale_depth_and_overflow() {
        let mut s = Selection { size: 7, buffer: 1, ..Default::default() };
        s.start();
        s.names = vec![5];
        s.hit(0.25);
        s.hit(0.75);
        s.write_record();
        assert_eq!(s.records, vec![1, (0.25f64 * u32::MAX as f64).round() as u32, (0.75f64 * u32::MAX as f64).round() as u32, 5]);
        // No hit since: no record.
        s.write_record();
        assert_eq!(s.hits, 1);
        // The second record does not fit: the words that fit are kept.
        s.names = vec![5, 6];
        s.hit(1.0);
        s.write_record();
        assert_eq!(s.records.len(), 7);
        assert_eq!(s.records[6], u32::MAX);
        assert!(s.words > s.size);
    }

    #[test]
    fn feedback_vertex_layouts() {
        let v = FeedbackVertex { pos: [1.0, 2.0, 0.5, 4.0], color: [0.1, 0.2, 0.3, 0.4], tex: [5.0, 6.0, 7.0, 8.0] };
        let counts = [(FeedbackType::D2, 2), (FeedbackType::D3, 3), (FeedbackType::D3Color, 7), (FeedbackType::D3ColorTexture, 11), (FeedbackType::D4ColorTexture, 12)];
        for (kind, n) in counts {
            let mut f = Feedback { size: 100, kind, ..Default::default() };
            f.vertex(&v);
            assert_eq!(f.values.len(), n, "{kind:?}");
        }
        let mut f = Feedback { size: 100, kind: FeedbackType::D4ColorTexture, ..Default::default() };
        f.vertex(&v);
        assert_eq!(f.values, vec![1.0, 2.0, 0.5, 4.0, 0.1, 0.2, 0.3, 0.4, 5.0, 6.0, 7.0, 8.0]);
    }
}
