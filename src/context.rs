//! The GL context: state, framebuffer, error flag and the immediate-mode
//! primitive being assembled. Every GL command is a method here; the C entry
//! points in `capi` decode their arguments and call one of these.

use crate::clip::{ClipVertex, Planes};
use crate::enums::*;
use crate::error::GlError;
use crate::framebuffer::Framebuffer;
use crate::raster::queue::Queue;
use crate::raster::{FragmentKey, FragmentState};
use crate::state::*;
use crate::types::*;
use glam::{DMat4, Mat4, Vec4};

/// Values derived from state once per glBegin (matrices cannot change inside Begin/End).
#[derive(Clone, Debug)]
pub(crate) struct Derived {
    pub modelview: Mat4,
    pub mvp: Mat4,
    pub planes: Planes,
    pub need_eye: bool,
    pub ops: std::sync::Arc<FragmentState>,
    /// Viewport transform: window = ndc * scale + offset.
    pub vp_scale: [f32; 3],
    pub vp_offset: [f32; 3],
}

/// The primitive being assembled between glBegin and glEnd.
#[derive(Clone, Debug)]
pub(crate) struct Immediate {
    pub mode: PrimitiveMode,
    /// Vertices kept for the primitive in progress (at most what the mode needs,
    /// except for GL_POLYGON, which keeps them all).
    pub verts: Vec<ClipVertex>,
    /// Number of vertices received since glBegin.
    pub count: usize,
    /// First vertex (line loops and triangle fans).
    pub first: Option<ClipVertex>,
}

/// An OpenGL context with its own framebuffer.
///
/// ```
/// use swgl::{Context, PrimitiveMode};
/// let mut ctx = Context::new(64, 64);
/// ctx.clear_color(0.0, 0.0, 0.0, 1.0);
/// ctx.clear(swgl::enums::GL_COLOR_BUFFER_BIT);
/// ctx.begin(PrimitiveMode::Triangles);
/// ctx.color4f(1.0, 0.0, 0.0, 1.0);
/// ctx.vertex2f(-1.0, -1.0);
/// ctx.vertex2f(1.0, -1.0);
/// ctx.vertex2f(0.0, 1.0);
/// ctx.end();
/// assert_eq!(ctx.get_error(), None);
/// let px = ctx.read_rgba8();
/// assert_eq!(px[(32 * 64 + 32) * 4], 255); // the centre is red
/// ```
#[derive(Debug)]
pub struct Context {
    pub(crate) st: State,
    pub(crate) fb: Framebuffer,
    pub(crate) error: Option<GlError>,
    pub(crate) imm: Option<Immediate>,
    pub(crate) derived: Option<Derived>,
    /// Scratch space for clipping.
    pub(crate) scratch: Vec<ClipVertex>,
    pub(crate) scratch_tmp: Vec<ClipVertex>,
    pub(crate) pixel_store: crate::pixels::PixelStore,
    /// Primitives waiting to be rasterized (see [`crate::raster::queue`]).
    pub(crate) queue: Queue,
}

impl Context {
    /// A context with an RGBA colour buffer, a 24-bit depth buffer and an 8-bit stencil buffer.
    pub fn new(width: i32, height: i32) -> Context {
        Context::with_buffers(width, height, 24, 8, 0)
    }

    /// A context with the given depth (0, 16, 24, 32), stencil (0, 8) and accumulation (0, 16) bits.
    pub fn with_buffers(width: i32, height: i32, depth_bits: u32, stencil_bits: u32, accum_bits: u32) -> Context {
        let (w, h) = (width.max(0), height.max(0));
        Context {
            st: State::new(w, h),
            fb: Framebuffer::new(w, h, depth_bits, stencil_bits, accum_bits),
            error: None,
            imm: None,
            derived: None,
            scratch: Vec::new(),
            scratch_tmp: Vec::new(),
            pixel_store: Default::default(),
            queue: Queue::new(),
        }
    }

    /// Resizes the window (the OSMesa buffer); contents are lost.
    /// The first time a context is bound, viewport and scissor take the window size.
    pub fn resize(&mut self, width: i32, height: i32) {
        if width != self.fb.width || height != self.fb.height {
            self.queue.discard(&mut self.fb);
        }
        self.fb.resize(width.max(0), height.max(0));
        self.dirty();
    }

    /// Sets viewport and scissor to the whole window (what a first MakeCurrent does).
    pub fn reset_viewport_to_window(&mut self) {
        let (w, h) = (self.fb.width, self.fb.height);
        self.st.viewport.x = 0;
        self.st.viewport.y = 0;
        self.st.viewport.width = w;
        self.st.viewport.height = h;
        self.st.scissor = Scissor { enabled: self.st.scissor.enabled, x: 0, y: 0, width: w, height: h };
        self.dirty();
    }

    /// Sets how many threads rasterize (default: `SWGL_THREADS`, else all
    /// cores). With more than one, rasterization also overlaps the caller's
    /// vertex processing.
    pub fn set_threads(&mut self, n: usize) {
        self.queue.set_threads(&mut self.fb, n);
    }

    /// Rasterizes every primitive drawn so far (glFinish without the OSMesa buffer update).
    pub fn flush(&mut self) {
        self.queue.flush(&mut self.fb);
    }

    /// The framebuffer, with every primitive drawn so far rasterized.
    pub fn framebuffer(&mut self) -> &Framebuffer {
        self.flush();
        &self.fb
    }

    /// Width of the window in pixels.
    pub fn width(&self) -> i32 {
        self.fb.width
    }

    /// Height of the window in pixels.
    pub fn height(&self) -> i32 {
        self.fb.height
    }

    /// The colour buffer as RGBA bytes, bottom row first.
    pub fn read_rgba8(&mut self) -> Vec<u8> {
        self.flush();
        self.fb.color.iter().flat_map(|p| p.to_le_bytes()).collect()
    }

    // ----- errors -------------------------------------------------------

    /// Records `e` unless an earlier error is still unread (§2.5).
    pub fn record_error(&mut self, e: GlError) {
        if self.error.is_none() {
            self.error = Some(e);
        }
    }

    /// glGetError: returns and clears the recorded error.
    pub fn get_error(&mut self) -> Option<GlError> {
        if self.imm.is_some() {
            // glGetError is not allowed between Begin and End; it returns 0 then.
            self.record_error(GlError::InvalidOperation);
            return None;
        }
        self.error.take()
    }

    /// Whether the context is between glBegin and glEnd.
    pub fn in_begin_end(&self) -> bool {
        self.imm.is_some()
    }

    /// For commands not allowed between Begin and End: records
    /// GL_INVALID_OPERATION and returns false there.
    #[inline]
    pub(crate) fn outside(&mut self) -> bool {
        if self.imm.is_some() {
            self.record_error(GlError::InvalidOperation);
            false
        } else {
            true
        }
    }

    /// Decodes a raw enum argument of a command that is not allowed between Begin
    /// and End: checks Begin/End first (as Mesa does), then the value.
    pub fn enum_arg<T: TryFrom<u32, Error = GlError>>(&mut self, v: u32) -> Option<T> {
        if !self.outside() {
            return None;
        }
        match T::try_from(v) {
            Ok(t) => Some(t),
            Err(e) => {
                self.record_error(e);
                None
            }
        }
    }

    /// Marks derived state stale.
    #[inline]
    pub(crate) fn dirty(&mut self) {
        self.derived = None;
    }

    // ----- current attributes (allowed inside Begin/End) ------------------

    /// glColor4f.
    pub fn color4f(&mut self, r: f32, g: f32, b: f32, a: f32) {
        self.st.current.color = [r, g, b, a];
    }

    /// glNormal3f.
    pub fn normal3f(&mut self, x: f32, y: f32, z: f32) {
        self.st.current.normal = [x, y, z];
    }

    /// glEdgeFlag: whether the edges that start at the following vertices are
    /// boundary edges (drawn in polygon modes GL_LINE and GL_POINT).
    pub fn edge_flag(&mut self, flag: bool) {
        self.st.current.edge_flag = flag;
    }

    /// glTexCoord4f.
    pub fn tex_coord4f(&mut self, s: f32, t: f32, r: f32, q: f32) {
        self.st.current.tex_coord = [s, t, r, q];
    }

    // ----- matrices (§2.11.2) -------------------------------------------

    /// glMatrixMode.
    pub fn matrix_mode(&mut self, mode: MatrixMode) {
        if self.outside() {
            self.st.transform.matrix_mode = mode;
        }
    }

    fn with_matrix(&mut self, f: impl FnOnce(&mut Mat4)) {
        if self.outside() {
            f(self.st.current_stack().top_mut());
            self.dirty();
        }
    }

    /// glLoadIdentity.
    pub fn load_identity(&mut self) {
        self.with_matrix(|m| *m = Mat4::IDENTITY);
    }

    /// glLoadMatrixf: `m` is column-major.
    pub fn load_matrix(&mut self, m: &[f32; 16]) {
        let m = Mat4::from_cols_array(m);
        self.with_matrix(|t| *t = m);
    }

    /// glMultMatrixf: `m` is column-major.
    pub fn mult_matrix(&mut self, m: &[f32; 16]) {
        let m = Mat4::from_cols_array(m);
        self.with_matrix(|t| *t *= m);
    }

    /// glLoadMatrixd (computed in double, stored in single precision).
    pub fn load_matrixd(&mut self, m: &[f64; 16]) {
        let m = DMat4::from_cols_array(m).as_mat4();
        self.with_matrix(|t| *t = m);
    }

    /// glMultMatrixd: the product is formed in double precision.
    pub fn mult_matrixd(&mut self, m: &[f64; 16]) {
        let m = DMat4::from_cols_array(m);
        self.with_matrix(|t| *t = (t.as_dmat4() * m).as_mat4());
    }

    /// glLoadTransposeMatrixf: `m` is row-major.
    pub fn load_transpose_matrix(&mut self, m: &[f32; 16]) {
        let m = Mat4::from_cols_array(m).transpose();
        self.with_matrix(|t| *t = m);
    }

    /// glMultTransposeMatrixf: `m` is row-major.
    pub fn mult_transpose_matrix(&mut self, m: &[f32; 16]) {
        let m = Mat4::from_cols_array(m).transpose();
        self.with_matrix(|t| *t *= m);
    }

    /// glLoadTransposeMatrixd.
    pub fn load_transpose_matrixd(&mut self, m: &[f64; 16]) {
        let m = DMat4::from_cols_array(m).transpose().as_mat4();
        self.with_matrix(|t| *t = m);
    }

    /// glMultTransposeMatrixd.
    pub fn mult_transpose_matrixd(&mut self, m: &[f64; 16]) {
        let m = DMat4::from_cols_array(m).transpose();
        self.with_matrix(|t| *t = (t.as_dmat4() * m).as_mat4());
    }

    /// glTranslated.
    pub fn translate(&mut self, x: f64, y: f64, z: f64) {
        let mut m = DMat4::IDENTITY;
        m.w_axis = glam::DVec4::new(x, y, z, 1.0);
        self.with_matrix(|t| *t = (t.as_dmat4() * m).as_mat4());
    }

    /// glScaled.
    pub fn scale(&mut self, x: f64, y: f64, z: f64) {
        let m = DMat4::from_diagonal(glam::DVec4::new(x, y, z, 1.0));
        self.with_matrix(|t| *t = (t.as_dmat4() * m).as_mat4());
    }

    /// glRotated: `angle` degrees about (x, y, z); a zero axis leaves the matrix unchanged.
    pub fn rotate(&mut self, angle: f64, x: f64, y: f64, z: f64) {
        let len = (x * x + y * y + z * z).sqrt();
        if !(len > 0.0) || !len.is_finite() {
            // Nothing to rotate about; still an (ignored) matrix command.
            let _ = self.outside();
            return;
        }
        let (x, y, z) = (x / len, y / len, z / len);
        let (s, c) = angle.to_radians().sin_cos();
        let ic = 1.0 - c;
        let m = DMat4::from_cols_array(&[
            x * x * ic + c, y * x * ic + z * s, x * z * ic - y * s, 0.0,
            x * y * ic - z * s, y * y * ic + c, y * z * ic + x * s, 0.0,
            x * z * ic + y * s, y * z * ic - x * s, z * z * ic + c, 0.0,
            0.0, 0.0, 0.0, 1.0,
        ]);
        self.with_matrix(|t| *t = (t.as_dmat4() * m).as_mat4());
    }

    /// glFrustum; GL_INVALID_VALUE if near or far <= 0, left == right, bottom == top or near == far.
    pub fn frustum(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) {
        if !self.outside() {
            return;
        }
        if n <= 0.0 || f <= 0.0 || l == r || b == t || n == f {
            self.record_error(GlError::InvalidValue);
            return;
        }
        let m = DMat4::from_cols_array(&[
            2.0 * n / (r - l), 0.0, 0.0, 0.0,
            0.0, 2.0 * n / (t - b), 0.0, 0.0,
            (r + l) / (r - l), (t + b) / (t - b), -(f + n) / (f - n), -1.0,
            0.0, 0.0, -2.0 * f * n / (f - n), 0.0,
        ]);
        self.with_matrix(|tm| *tm = (tm.as_dmat4() * m).as_mat4());
    }

    /// glOrtho; GL_INVALID_VALUE if left == right, bottom == top or near == far.
    pub fn ortho(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) {
        if !self.outside() {
            return;
        }
        if l == r || b == t || n == f {
            self.record_error(GlError::InvalidValue);
            return;
        }
        let m = DMat4::from_cols_array(&[
            2.0 / (r - l), 0.0, 0.0, 0.0,
            0.0, 2.0 / (t - b), 0.0, 0.0,
            0.0, 0.0, -2.0 / (f - n), 0.0,
            -(r + l) / (r - l), -(t + b) / (t - b), -(f + n) / (f - n), 1.0,
        ]);
        self.with_matrix(|tm| *tm = (tm.as_dmat4() * m).as_mat4());
    }

    /// glPushMatrix; GL_STACK_OVERFLOW when the stack is full.
    pub fn push_matrix(&mut self) {
        if !self.outside() {
            return;
        }
        let s = self.st.current_stack();
        if s.stack.len() >= s.max_depth {
            self.record_error(GlError::StackOverflow);
            return;
        }
        let top = *s.top();
        s.stack.push(top);
    }

    /// glPopMatrix; GL_STACK_UNDERFLOW when only one matrix is left.
    pub fn pop_matrix(&mut self) {
        if !self.outside() {
            return;
        }
        let s = self.st.current_stack();
        if s.stack.len() <= 1 {
            self.record_error(GlError::StackUnderflow);
            return;
        }
        s.stack.pop();
        self.dirty();
    }

    /// The top of a matrix stack, column-major.
    pub fn matrix(&self, mode: MatrixMode) -> [f32; 16] {
        let t = &self.st.transform;
        match mode {
            MatrixMode::Modelview => t.modelview.top(),
            MatrixMode::Projection => t.projection.top(),
            MatrixMode::Texture => t.texture.top(),
        }
        .to_cols_array()
    }

    // ----- viewport, clip planes -----------------------------------------

    /// glViewport; GL_INVALID_VALUE for a negative size. Sizes clamp to GL_MAX_VIEWPORT_DIMS.
    pub fn viewport(&mut self, x: i32, y: i32, w: i32, h: i32) {
        if !self.outside() {
            return;
        }
        if w < 0 || h < 0 {
            self.record_error(GlError::InvalidValue);
            return;
        }
        let v = &mut self.st.viewport;
        v.x = x;
        v.y = y;
        v.width = w.min(MAX_VIEWPORT);
        v.height = h.min(MAX_VIEWPORT);
        self.dirty();
    }

    /// glDepthRange; values clamp to [0, 1].
    pub fn depth_range(&mut self, n: f64, f: f64) {
        if !self.outside() {
            return;
        }
        let clamp = |v: f64| if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) };
        self.st.viewport.near = clamp(n);
        self.st.viewport.far = clamp(f);
        self.dirty();
    }

    /// glClipPlane: `plane` is GL_CLIP_PLANE0 + i; the equation is taken to eye space
    /// by the inverse of the current modelview matrix.
    pub fn clip_plane(&mut self, plane: u32, eq: &[f64; 4]) {
        if !self.outside() {
            return;
        }
        let i = plane.wrapping_sub(GL_CLIP_PLANE0) as usize;
        if i >= MAX_CLIP_PLANES {
            self.record_error(GlError::InvalidEnum);
            return;
        }
        let mv = self.st.transform.modelview.top().as_dmat4();
        let inv = mv.inverse();
        // p_eye = p_obj * M^-1 (row vector times matrix) = (M^-T) p_obj.
        let p = inv.transpose() * glam::DVec4::from_array(*eq);
        self.st.transform.clip_planes[i] = p.to_array();
        self.dirty();
    }

    // ----- enables ---------------------------------------------------------

    /// glEnable / glDisable.
    pub fn set_enabled(&mut self, cap: u32, on: bool) {
        if !self.outside() {
            return;
        }
        let st = &mut self.st;
        match cap {
            GL_DEPTH_TEST => st.depth.test = on,
            GL_SCISSOR_TEST => st.scissor.enabled = on,
            GL_CULL_FACE => st.raster.cull_enabled = on,
            GL_DITHER => st.color.dither = on,
            GL_ALPHA_TEST => st.color.alpha_test = on,
            GL_NORMALIZE => st.transform.normalize = on,
            GL_RESCALE_NORMAL => st.transform.rescale_normal = on,
            GL_POINT_SMOOTH => st.raster.point_smooth = on,
            GL_LINE_SMOOTH => st.raster.line_smooth = on,
            GL_POLYGON_SMOOTH => st.raster.polygon_smooth = on,
            c if (GL_CLIP_PLANE0..GL_CLIP_PLANE0 + MAX_CLIP_PLANES as u32).contains(&c) => {
                let bit = 1 << (c - GL_CLIP_PLANE0);
                if on {
                    st.transform.clip_enabled |= bit;
                } else {
                    st.transform.clip_enabled &= !bit;
                }
            }
            c => match st.pending_caps.get_mut(&c) {
                Some(v) => *v = on,
                None => {
                    self.record_error(GlError::InvalidEnum);
                    return;
                }
            },
        }
        self.dirty();
    }

    /// glIsEnabled.
    pub fn is_enabled(&mut self, cap: u32) -> bool {
        if !self.outside() {
            return false;
        }
        let st = &self.st;
        match cap {
            GL_DEPTH_TEST => st.depth.test,
            GL_SCISSOR_TEST => st.scissor.enabled,
            GL_CULL_FACE => st.raster.cull_enabled,
            GL_DITHER => st.color.dither,
            GL_ALPHA_TEST => st.color.alpha_test,
            GL_NORMALIZE => st.transform.normalize,
            GL_RESCALE_NORMAL => st.transform.rescale_normal,
            GL_POINT_SMOOTH => st.raster.point_smooth,
            GL_LINE_SMOOTH => st.raster.line_smooth,
            GL_POLYGON_SMOOTH => st.raster.polygon_smooth,
            c if (GL_CLIP_PLANE0..GL_CLIP_PLANE0 + MAX_CLIP_PLANES as u32).contains(&c) => {
                st.transform.clip_enabled & (1 << (c - GL_CLIP_PLANE0)) != 0
            }
            c => match st.pending_caps.get(&c) {
                Some(&v) => v,
                None => {
                    self.record_error(GlError::InvalidEnum);
                    false
                }
            },
        }
    }

    // ----- rasterization state -------------------------------------------

    /// glPointSize; GL_INVALID_VALUE if size <= 0.
    pub fn point_size(&mut self, size: f32) {
        if !self.outside() {
            return;
        }
        if !(size > 0.0) {
            self.record_error(GlError::InvalidValue);
            return;
        }
        self.st.raster.point_size = size;
    }

    /// glLineWidth; GL_INVALID_VALUE if width <= 0.
    pub fn line_width(&mut self, width: f32) {
        if !self.outside() {
            return;
        }
        if !(width > 0.0) {
            self.record_error(GlError::InvalidValue);
            return;
        }
        self.st.raster.line_width = width;
    }

    /// glPolygonMode.
    pub fn polygon_mode(&mut self, face: Face, mode: PolygonMode) {
        if !self.outside() {
            return;
        }
        let r = &mut self.st.raster;
        match face {
            Face::Front => r.polygon_mode_front = mode,
            Face::Back => r.polygon_mode_back = mode,
            Face::FrontAndBack => {
                r.polygon_mode_front = mode;
                r.polygon_mode_back = mode;
            }
        }
    }

    /// glCullFace.
    pub fn cull_face(&mut self, face: Face) {
        if self.outside() {
            self.st.raster.cull_face = face;
        }
    }

    /// glFrontFace.
    pub fn front_face(&mut self, dir: FrontFace) {
        if self.outside() {
            self.st.raster.front_face = dir;
        }
    }

    /// glShadeModel.
    pub fn shade_model(&mut self, model: ShadeModel) {
        if self.outside() {
            self.st.raster.shade_model = model;
        }
    }

    /// glHint.
    pub fn hint(&mut self, target: u32, mode: HintMode) {
        if !self.outside() {
            return;
        }
        let h = &mut self.st.hints;
        match target {
            GL_PERSPECTIVE_CORRECTION_HINT => h.perspective_correction = mode,
            GL_POINT_SMOOTH_HINT => h.point_smooth = mode,
            GL_LINE_SMOOTH_HINT => h.line_smooth = mode,
            GL_POLYGON_SMOOTH_HINT => h.polygon_smooth = mode,
            GL_FOG_HINT => h.fog = mode,
            _ => self.record_error(GlError::InvalidEnum),
        }
    }

    // ----- per-fragment state ---------------------------------------------

    /// glDepthFunc.
    pub fn depth_func(&mut self, func: CompareFunc) {
        if self.outside() {
            self.st.depth.func = func;
            self.dirty();
        }
    }

    /// glDepthMask.
    pub fn depth_mask(&mut self, on: bool) {
        if self.outside() {
            self.st.depth.mask = on;
            self.dirty();
        }
    }

    /// glClearDepth (clamped to [0, 1]).
    pub fn clear_depth(&mut self, d: f64) {
        if self.outside() {
            self.st.depth.clear = if d.is_nan() { 0.0 } else { d.clamp(0.0, 1.0) };
        }
    }

    /// glClearColor (clamped to [0, 1]).
    pub fn clear_color(&mut self, r: f32, g: f32, b: f32, a: f32) {
        if self.outside() {
            let c = |v: f32| if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) };
            self.st.color.clear = [c(r), c(g), c(b), c(a)];
        }
    }

    /// glClearStencil.
    pub fn clear_stencil(&mut self, s: i32) {
        if self.outside() {
            self.st.stencil.clear = s;
        }
    }

    /// glAlphaFunc; the reference is clamped to [0, 1].
    pub fn alpha_func(&mut self, func: CompareFunc, r: f32) {
        if self.outside() {
            self.st.color.alpha_func = func;
            self.st.color.alpha_ref = if r.is_nan() { 0.0 } else { r.clamp(0.0, 1.0) };
            self.dirty();
        }
    }

    /// glColorMask.
    pub fn color_mask(&mut self, r: bool, g: bool, b: bool, a: bool) {
        if self.outside() {
            self.st.color.mask = [r, g, b, a];
            self.dirty();
        }
    }

    /// glScissor; GL_INVALID_VALUE for a negative size.
    pub fn scissor(&mut self, x: i32, y: i32, w: i32, h: i32) {
        if !self.outside() {
            return;
        }
        if w < 0 || h < 0 {
            self.record_error(GlError::InvalidValue);
            return;
        }
        self.st.scissor = Scissor { enabled: self.st.scissor.enabled, x, y, width: w, height: h };
        self.dirty();
    }

    /// The window rectangle fragments may touch: window ∩ scissor.
    pub(crate) fn draw_bounds(&self) -> [i32; 4] {
        let mut b = [0, 0, self.fb.width, self.fb.height];
        let s = &self.st.scissor;
        if s.enabled {
            b[0] = b[0].max(s.x);
            b[1] = b[1].max(s.y);
            b[2] = b[2].min(s.x.saturating_add(s.width));
            b[3] = b[3].min(s.y.saturating_add(s.height));
        }
        b
    }

    /// glClear with a mask of GL_COLOR_BUFFER_BIT, GL_DEPTH_BUFFER_BIT,
    /// GL_STENCIL_BUFFER_BIT, GL_ACCUM_BUFFER_BIT. Honours scissor and masks.
    pub fn clear(&mut self, mask: u32) {
        if !self.outside() {
            return;
        }
        let all = GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT;
        if mask & !all != 0 {
            self.record_error(GlError::InvalidValue);
            return;
        }
        let fb = &self.fb;
        let color = (mask & GL_COLOR_BUFFER_BIT != 0).then(|| crate::raster::rgba8(&self.st.color.clear) | !fb.format_mask());
        let depth = (mask & GL_DEPTH_BUFFER_BIT != 0 && self.st.depth.mask && fb.has_depth())
            .then(|| fb.depth_value(self.st.depth.clear));
        let stencil = (mask & GL_STENCIL_BUFFER_BIT != 0 && fb.has_stencil()).then_some((self.st.stencil.clear & 0xff) as u8);
        let key = FragmentKey { depth_func: None, depth_write: false, alpha_func: None, color_mask: self.color_mask_bits() };
        let bounds = self.draw_bounds();
        let ops = self.queue.fragment_state(key, bounds, 0.0);
        self.queue.clear(&mut self.fb, &ops, color, depth, stencil);
    }

    pub(crate) fn color_mask_bits(&self) -> u32 {
        let m = self.st.color.mask;
        u32::from_le_bytes([m[0] as u8 * 0xff, m[1] as u8 * 0xff, m[2] as u8 * 0xff, m[3] as u8 * 0xff]) & self.fb.format_mask()
    }

    // ----- derived state -------------------------------------------------

    pub(crate) fn derive(&mut self) -> &Derived {
        if self.derived.is_none() {
            let t = &self.st.transform;
            let mv = *t.modelview.top();
            let mvp = *t.projection.top() * mv;
            let user: Vec<Vec4> = (0..MAX_CLIP_PLANES)
                .filter(|i| t.clip_enabled & (1 << i) != 0)
                .map(|i| glam::DVec4::from_array(t.clip_planes[i]).as_vec4())
                .collect();
            let need_eye = !user.is_empty();
            let v = &self.st.viewport;
            let depth_present = self.fb.has_depth();
            let d = &self.st.depth;
            let c = &self.st.color;
            let key = FragmentKey {
                depth_func: if d.test && depth_present { Some(d.func) } else { None },
                depth_write: d.test && depth_present && d.mask,
                alpha_func: c.alpha_test.then_some(c.alpha_func),
                color_mask: self.color_mask_bits(),
            };
            let bounds = self.draw_bounds();
            let ops = self.queue.fragment_state(key, bounds, c.alpha_ref);
            let half_w = v.width as f32 * 0.5;
            let half_h = v.height as f32 * 0.5;
            let (n, f) = (v.near as f32, v.far as f32);
            self.derived = Some(Derived {
                modelview: mv,
                mvp,
                planes: Planes { user },
                need_eye,
                ops,
                vp_scale: [half_w, half_h, (f - n) * 0.5],
                vp_offset: [v.x as f32 + half_w, v.y as f32 + half_h, (n + f) * 0.5],
            });
        }
        self.derived.as_ref().expect("derived state was just computed")
    }
}
