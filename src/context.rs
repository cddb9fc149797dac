//! The GL context: state, framebuffer, error flag and the immediate-mode
//! primitive being assembled. Every GL command is a method here; the C entry
//! points in `capi` decode their arguments and call one of these.

use crate::clip::{ClipVertex, Planes};
use crate::dlist::{Cmd, Lists};
use crate::enums::*;
use crate::error::{GlError, GlResult};
use crate::framebuffer::Framebuffer;
use crate::raster::queue::Queue;
use crate::raster::{FragmentKey, FragmentState};
use crate::state::attrib::{AttribFrame, ClientFrame};
use crate::state::*;
use crate::types::*;
use crate::vertex::arrays::ArrayState;
use crate::vertex::batch::{Batch, Processed};
use crate::vertex::Immediate;
use glam::{DMat4, Mat4, Vec4};

/// Values derived from state, recomputed per dirty group before drawing
/// (matrices cannot change inside Begin/End).
#[derive(Clone, Debug)]
pub(crate) struct Derived {
    pub modelview: Mat4,
    pub projection: Mat4,
    pub mvp: Mat4,
    pub planes: Planes,
    /// Eye coordinates are computed (user clip planes, lighting, fog).
    pub need_eye: bool,
    /// The lighting, fog and colour-sum stages of the vertices.
    pub stages: crate::vertex::process::VertexStages,
    pub ops: std::sync::Arc<FragmentState>,
    /// The units that texture (enabled and complete), in order.
    pub tex_units: Vec<crate::texture::env::UnitStage>,
    /// Viewport transform: window = ndc * scale + offset.
    pub vp_scale: [f32; 3],
    pub vp_offset: [f32; 3],
}

/// An OpenGL context with its own framebuffer.
///
/// Methods are the GL commands. Those that can reject their arguments up
/// front (negative sizes, degenerate matrices, stack overflow and underflow,
/// display-list misuse) return a [`GlResult`]; the error is also recorded,
/// as the C API records it, for [`Context::get_error`]. While a display list
/// is compiled with [`crate::ListMode::Compile`] commands are recorded and
/// return `Ok`: their errors are raised when the list executes.
///
/// A `Context` is `Send`: it may be moved to another thread and render there.
///
/// ```
/// use swgl::{ClearMask, Context, PrimitiveMode};
/// let mut ctx = Context::new(64, 64);
/// ctx.clear_color(0.0, 0.0, 0.0, 1.0);
/// ctx.clear(ClearMask::COLOR);
/// let mut p = ctx.begin(PrimitiveMode::Triangles);
/// p.color4f(1.0, 0.0, 0.0, 1.0);
/// p.vertex2f(-1.0, -1.0);
/// p.vertex2f(1.0, -1.0);
/// p.vertex2f(0.0, 1.0);
/// p.end();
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
    pub(crate) derived: Derived,
    /// State groups changed since `derived` was computed.
    pub(crate) dirty: Dirty,
    /// The vertices of the primitive in progress.
    pub(crate) batch: Batch,
    /// Vertices processed together (see [`crate::vertex::BATCH_VERTICES`]).
    pub(crate) batch_limit: usize,
    /// The batch after the vertex stages.
    pub(crate) processed: Processed,
    /// Client vertex array state (GL_CLIENT_VERTEX_ARRAY_BIT).
    pub(crate) arrays: ArrayState,
    /// glPushAttrib's stack.
    pub(crate) attrib_stack: Vec<AttribFrame>,
    /// glPushClientAttrib's stack.
    pub(crate) client_stack: Vec<ClientFrame>,
    /// Display lists.
    pub(crate) lists: Lists,
    /// Scratch space for clipping.
    pub(crate) scratch: Vec<ClipVertex>,
    pub(crate) scratch_tmp: Vec<ClipVertex>,
    pub(crate) pixel_store: crate::pixels::PixelStore,
    /// glPixelMap's tables (in no attribute group).
    pub(crate) pixel_maps: Box<crate::pixels::PixelMaps>,
    /// Primitives waiting to be rasterized (see [`crate::raster::queue`]).
    pub(crate) queue: Queue,
    /// Texture objects.
    pub(crate) textures: crate::texture::Textures,
    /// Occlusion query objects and the active query.
    pub(crate) queries: crate::query::Queries,
    /// Buffer objects (their bindings are in `arrays`).
    pub(crate) buffers: crate::buffer::Buffers,
    /// GL_LINE_STIPPLE's counter since it was last reset: fragments
    /// (columns) of aliased lines, the lengths of antialiased ones.
    pub(crate) stipple_count: f64,
    /// The render mode, selection and feedback (see [`crate::select`]).
    pub(crate) render: crate::select::RenderState,
    /// The next polygon outline edge starts a polygon (feedback's
    /// GL_LINE_RESET_TOKEN).
    pub(crate) outline_start: bool,
    /// The evaluator maps (see [`crate::eval`]).
    pub(crate) eval: crate::eval::Evaluators,
}

impl Context {
    /// A context with an RGBA colour buffer, a 24-bit depth buffer and an 8-bit stencil buffer.
    pub fn new(width: i32, height: i32) -> Context {
        Context::with_buffers(width, height, 24, 8, 0)
    }

    /// A context with the given depth (0, 16, 24, 32), stencil (0, 8) and accumulation (0, 16) bits.
    /// The values are not checked: [`Context::builder`] checks them and returns a `Result`.
    pub fn with_buffers(width: i32, height: i32, depth_bits: u32, stencil_bits: u32, accum_bits: u32) -> Context {
        let (w, h) = (width.max(0), height.max(0));
        Context {
            st: State::new(w, h),
            fb: Framebuffer::new(w, h, depth_bits, stencil_bits, accum_bits),
            error: None,
            imm: None,
            derived: Derived {
                modelview: Mat4::IDENTITY,
                projection: Mat4::IDENTITY,
                mvp: Mat4::IDENTITY,
                planes: Planes::default(),
                need_eye: false,
                stages: Default::default(),
                ops: FragmentState::new(FragmentKey::none(), [0; 4], 0.0),
                tex_units: Vec::new(),
                vp_scale: [0.0; 3],
                vp_offset: [0.0; 3],
            },
            dirty: Dirty::ALL,
            batch: Batch::default(),
            batch_limit: crate::vertex::BATCH_VERTICES,
            processed: Processed::default(),
            arrays: ArrayState::default(),
            attrib_stack: Vec::new(),
            client_stack: Vec::new(),
            lists: Lists::default(),
            scratch: Vec::new(),
            scratch_tmp: Vec::new(),
            pixel_store: Default::default(),
            pixel_maps: Default::default(),
            queue: Queue::new(),
            textures: Default::default(),
            queries: Default::default(),
            buffers: Default::default(),
            stipple_count: 0.0,
            render: Default::default(),
            outline_start: false,
            eval: Default::default(),
        }
    }

    /// Resizes the window (the OSMesa buffer); contents are lost.
    /// The first time a context is bound, viewport and scissor take the window size.
    /// When the planes of the new size cannot be allocated, the error is
    /// GL_OUT_OF_MEMORY and the window keeps its size (see [`Context::try_resize`]).
    pub fn resize(&mut self, width: i32, height: i32) {
        if !self.try_resize(width, height) {
            self.gl_error(GlError::OutOfMemory, &format!("no memory for a {width}x{height} framebuffer"));
        }
    }

    /// [`Context::resize`]; false, with nothing changed (not even the
    /// rendering queued so far), when the new planes cannot be allocated.
    pub fn try_resize(&mut self, width: i32, height: i32) -> bool {
        let (w, h) = (width.max(0), height.max(0));
        if w != self.fb.width || h != self.fb.height {
            let Some(mut f) = Framebuffer::try_new(w, h, self.fb.depth_bits, self.fb.stencil_bits, self.fb.accum_bits) else {
                return false;
            };
            self.queue.discard(&mut self.fb);
            f.set_color_bits(self.fb.color_bits);
            self.fb = f;
        }
        self.mark(Dirty::FRAMEBUFFER);
        true
    }

    /// Sets viewport and scissor to the whole window (what a first MakeCurrent does).
    pub fn reset_viewport_to_window(&mut self) {
        let (w, h) = (self.fb.width, self.fb.height);
        self.st.viewport.x = 0;
        self.st.viewport.y = 0;
        self.st.viewport.width = w;
        self.st.viewport.height = h;
        self.st.scissor = Scissor { x: 0, y: 0, width: w, height: h };
        self.mark(Dirty::VIEWPORT | Dirty::FRAGMENT);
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
    #[track_caller]
    #[doc(hidden)]
    pub fn record_error(&mut self, e: GlError) {
        crate::error::record(&mut self.error, e, None::<fn() -> String>);
    }

    /// As [`Context::record_error`], with the reason `SWGL_DEBUG` prints (`why`
    /// is only called then).
    #[track_caller]
    #[doc(hidden)]
    pub fn record_error_why(&mut self, e: GlError, why: impl FnOnce() -> String) {
        crate::error::record(&mut self.error, e, Some(why));
    }

    /// Records `e`, raised by the entry point for the reason `why` (printed
    /// with `SWGL_DEBUG`).
    #[track_caller]
    #[doc(hidden)]
    pub fn gl_error(&mut self, e: GlError, why: &str) {
        self.record_error_why(e, || why.to_string());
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

    /// Records `e` and returns it as the `Err` of a method that returns a [`GlResult`].
    #[track_caller]
    pub(crate) fn reject(&mut self, e: GlError) -> GlResult {
        self.record_error(e);
        Err(e)
    }

    /// For commands not allowed between Begin and End: records
    /// GL_INVALID_OPERATION and returns false there.
    #[inline]
    pub(crate) fn outside(&mut self) -> bool {
        if self.imm.is_some() {
            self.record_error_why(GlError::InvalidOperation, || "not allowed between glBegin and glEnd".into());
            false
        } else {
            true
        }
    }

    /// Decodes a raw enum argument of a command that is not allowed between Begin
    /// and End: checks Begin/End first (as Mesa does), then the value. While a
    /// display list is compiled, a bad value is recorded and raised when the
    /// list executes.
    #[doc(hidden)]
    pub fn enum_arg<T: TryFrom<u32, Error = GlError>>(&mut self, v: u32) -> Option<T> {
        match T::try_from(v) {
            Ok(t) => Some(t),
            Err(e) => {
                if !self.deferred_error(e) && self.outside() {
                    self.record_error_why(e, || format!("0x{v:04x} is not a valid {}", crate::error::short_type_name::<T>()));
                }
                None
            }
        }
    }

    /// While a list is compiled (and not executed), records `e` into it to be
    /// raised when the list runs, and returns true.
    pub(crate) fn deferred_error(&mut self, e: GlError) -> bool {
        self.save(|| Cmd::Error(e))
    }

    /// Marks state groups changed: derived state is recomputed where needed.
    #[inline]
    pub(crate) fn mark(&mut self, d: Dirty) {
        self.dirty |= d;
    }

    /// Marks all derived state stale.
    #[inline]
    pub(crate) fn dirty(&mut self) {
        self.dirty = Dirty::ALL;
    }

    /// The one setter helper: assigns `v` to the field `f` selects, and marks
    /// `d` when the value changes (nothing happens when it does not).
    #[inline]
    pub(crate) fn set<T: PartialEq>(&mut self, d: Dirty, f: impl Fn(&mut Groups) -> &mut T, v: T) {
        let slot = f(&mut self.st.g);
        if *slot != v {
            *slot = v;
            self.dirty |= d;
        }
    }

    // ----- current attributes (allowed inside Begin/End) ------------------

    /// glColor4f.
    #[inline]
    pub fn color4f(&mut self, r: f32, g: f32, b: f32, a: f32) {
        if self.save(|| Cmd::Color([r, g, b, a])) {
            return;
        }
        let c = [r, g, b, a];
        self.st.current.color = c;
        if self.imm.is_some() {
            let n = self.batch.len();
            self.batch.color.set(c, n);
        } else {
            self.track_color();
        }
    }

    /// glSecondaryColor3f (stored; colour sum comes with lighting).
    pub fn secondary_color3f(&mut self, r: f32, g: f32, b: f32) {
        if self.save(|| Cmd::SecondaryColor([r, g, b, 1.0])) {
            return;
        }
        let c = [r, g, b, 1.0];
        self.st.current.secondary_color = c;
        if self.imm.is_some() {
            let n = self.batch.len();
            self.batch.secondary.set(c, n);
        }
    }

    /// glNormal3f.
    #[inline]
    pub fn normal3f(&mut self, x: f32, y: f32, z: f32) {
        if self.save(|| Cmd::Normal([x, y, z])) {
            return;
        }
        self.st.current.normal = [x, y, z];
        if self.imm.is_some() {
            let n = self.batch.len();
            self.batch.normal.set([x, y, z], n);
        }
    }

    /// glEdgeFlag: whether the edges that start at the following vertices are
    /// boundary edges (drawn in polygon modes GL_LINE and GL_POINT).
    pub fn edge_flag(&mut self, flag: bool) {
        if self.save(|| Cmd::EdgeFlag(flag)) {
            return;
        }
        self.st.current.edge_flag = flag;
        if self.imm.is_some() {
            let n = self.batch.len();
            self.batch.edge.set(flag, n);
        }
    }

    /// glTexCoord4f: the coordinates of unit 0.
    #[inline]
    pub fn tex_coord4f(&mut self, s: f32, t: f32, r: f32, q: f32) {
        if self.save(|| Cmd::TexCoord([s, t, r, q])) {
            return;
        }
        self.st.current.tex_coord[0] = [s, t, r, q];
        if self.imm.is_some() {
            let n = self.batch.len();
            self.batch.tex[0].set([s, t, r, q], n);
        }
    }

    /// glMultiTexCoord4f: the coordinates of unit `target` (GL_TEXTUREi).
    pub fn multi_tex_coord4f(&mut self, target: u32, s: f32, t: f32, r: f32, q: f32) {
        let u = target.wrapping_sub(GL_TEXTURE0) as usize;
        if u == 0 {
            return self.tex_coord4f(s, t, r, q);
        }
        if self.save(|| Cmd::MultiTexCoord(target, [s, t, r, q])) {
            return;
        }
        if u >= crate::texture::MAX_UNITS {
            self.record_error_why(GlError::InvalidEnum, || format!("glMultiTexCoord: 0x{target:04x} is not a texture unit"));
            return;
        }
        self.st.current.tex_coord[u] = [s, t, r, q];
        if self.imm.is_some() {
            let n = self.batch.len();
            self.batch.tex[u].set([s, t, r, q], n);
        }
    }

    /// glFogCoordf (stored; fog comes with its issue).
    pub fn fog_coord(&mut self, f: f32) {
        if self.save(|| Cmd::FogCoord(f)) {
            return;
        }
        self.st.current.fog_coord = f;
        if self.imm.is_some() {
            let n = self.batch.len();
            self.batch.fog.set(f, n);
        }
    }

    /// glIndexf: the current colour index (kept as state; RGBA contexts ignore it).
    pub fn index(&mut self, i: f32) {
        if self.save(|| Cmd::Index(i)) {
            return;
        }
        self.st.current.index = i;
    }

    // ----- matrices (§2.11.2) -------------------------------------------

    /// glMatrixMode.
    pub fn matrix_mode(&mut self, mode: MatrixMode) {
        if self.save(|| Cmd::MatrixMode(mode)) {
            return;
        }
        if self.outside() {
            self.set(Dirty::TRANSFORM, |g| &mut g.transform.matrix_mode, mode);
        }
    }

    fn with_matrix(&mut self, f: impl FnOnce(&mut Mat4)) {
        if self.outside() {
            f(self.st.current_stack().top_mut());
            self.mark(Dirty::MATRIX);
        }
    }

    /// glLoadIdentity.
    pub fn load_identity(&mut self) {
        if self.save(|| Cmd::LoadIdentity) {
            return;
        }
        self.with_matrix(|m| *m = Mat4::IDENTITY);
    }

    /// glLoadMatrixf: `m` is column-major.
    pub fn load_matrix(&mut self, m: &[f32; 16]) {
        if self.save(|| Cmd::LoadMatrix(Box::new(*m))) {
            return;
        }
        let m = Mat4::from_cols_array(m);
        self.with_matrix(|t| *t = m);
    }

    /// glMultMatrixf: `m` is column-major.
    pub fn mult_matrix(&mut self, m: &[f32; 16]) {
        if self.save(|| Cmd::MultMatrix(Box::new(*m))) {
            return;
        }
        let m = Mat4::from_cols_array(m);
        self.with_matrix(|t| *t *= m);
    }

    /// glLoadMatrixd (computed in double, stored in single precision).
    pub fn load_matrixd(&mut self, m: &[f64; 16]) {
        if self.save(|| Cmd::LoadMatrixd(Box::new(*m))) {
            return;
        }
        let m = DMat4::from_cols_array(m).as_mat4();
        self.with_matrix(|t| *t = m);
    }

    /// glMultMatrixd: the product is formed in double precision.
    pub fn mult_matrixd(&mut self, m: &[f64; 16]) {
        if self.save(|| Cmd::MultMatrixd(Box::new(*m))) {
            return;
        }
        let m = DMat4::from_cols_array(m);
        self.with_matrix(|t| *t = (t.as_dmat4() * m).as_mat4());
    }

    /// glLoadTransposeMatrixf: `m` is row-major.
    pub fn load_transpose_matrix(&mut self, m: &[f32; 16]) {
        self.load_matrix(&Mat4::from_cols_array(m).transpose().to_cols_array());
    }

    /// glMultTransposeMatrixf: `m` is row-major.
    pub fn mult_transpose_matrix(&mut self, m: &[f32; 16]) {
        self.mult_matrix(&Mat4::from_cols_array(m).transpose().to_cols_array());
    }

    /// glLoadTransposeMatrixd.
    pub fn load_transpose_matrixd(&mut self, m: &[f64; 16]) {
        self.load_matrixd(&DMat4::from_cols_array(m).transpose().to_cols_array());
    }

    /// glMultTransposeMatrixd.
    pub fn mult_transpose_matrixd(&mut self, m: &[f64; 16]) {
        self.mult_matrixd(&DMat4::from_cols_array(m).transpose().to_cols_array());
    }

    /// glTranslated.
    pub fn translate(&mut self, x: f64, y: f64, z: f64) {
        if self.save(|| Cmd::Translate([x, y, z])) {
            return;
        }
        let mut m = DMat4::IDENTITY;
        m.w_axis = glam::DVec4::new(x, y, z, 1.0);
        self.with_matrix(|t| *t = (t.as_dmat4() * m).as_mat4());
    }

    /// glScaled.
    pub fn scale(&mut self, x: f64, y: f64, z: f64) {
        if self.save(|| Cmd::Scale([x, y, z])) {
            return;
        }
        let m = DMat4::from_diagonal(glam::DVec4::new(x, y, z, 1.0));
        self.with_matrix(|t| *t = (t.as_dmat4() * m).as_mat4());
    }

    /// glRotated: `angle` degrees about (x, y, z); a zero axis leaves the matrix unchanged.
    pub fn rotate(&mut self, angle: f64, x: f64, y: f64, z: f64) {
        if self.save(|| Cmd::Rotate([angle, x, y, z])) {
            return;
        }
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
    pub fn frustum(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> GlResult {
        if self.save(|| Cmd::Frustum(Box::new([l, r, b, t, n, f]))) {
            return Ok(());
        }
        if !self.outside() {
            return Err(GlError::InvalidOperation);
        }
        if n <= 0.0 || f <= 0.0 || l == r || b == t || n == f {
            return self.reject(GlError::InvalidValue);
        }
        let m = DMat4::from_cols_array(&[
            2.0 * n / (r - l), 0.0, 0.0, 0.0,
            0.0, 2.0 * n / (t - b), 0.0, 0.0,
            (r + l) / (r - l), (t + b) / (t - b), -(f + n) / (f - n), -1.0,
            0.0, 0.0, -2.0 * f * n / (f - n), 0.0,
        ]);
        self.with_matrix(|tm| *tm = (tm.as_dmat4() * m).as_mat4());
        Ok(())
    }

    /// glOrtho; GL_INVALID_VALUE if left == right, bottom == top or near == far.
    pub fn ortho(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> GlResult {
        if self.save(|| Cmd::Ortho(Box::new([l, r, b, t, n, f]))) {
            return Ok(());
        }
        if !self.outside() {
            return Err(GlError::InvalidOperation);
        }
        if l == r || b == t || n == f {
            return self.reject(GlError::InvalidValue);
        }
        let m = DMat4::from_cols_array(&[
            2.0 / (r - l), 0.0, 0.0, 0.0,
            0.0, 2.0 / (t - b), 0.0, 0.0,
            0.0, 0.0, -2.0 / (f - n), 0.0,
            -(r + l) / (r - l), -(t + b) / (t - b), -(f + n) / (f - n), 1.0,
        ]);
        self.with_matrix(|tm| *tm = (tm.as_dmat4() * m).as_mat4());
        Ok(())
    }

    /// glPushMatrix; GL_STACK_OVERFLOW when the stack is full.
    pub fn push_matrix(&mut self) -> GlResult {
        if self.save(|| Cmd::PushMatrix) {
            return Ok(());
        }
        if !self.outside() {
            return Err(GlError::InvalidOperation);
        }
        let s = self.st.current_stack();
        if s.stack.len() >= s.max_depth {
            return self.reject(GlError::StackOverflow);
        }
        let top = *s.top();
        s.stack.push(top);
        Ok(())
    }

    /// glPopMatrix; GL_STACK_UNDERFLOW when only one matrix is left.
    pub fn pop_matrix(&mut self) -> GlResult {
        if self.save(|| Cmd::PopMatrix) {
            return Ok(());
        }
        if !self.outside() {
            return Err(GlError::InvalidOperation);
        }
        let s = self.st.current_stack();
        if s.stack.len() <= 1 {
            return self.reject(GlError::StackUnderflow);
        }
        s.stack.pop();
        self.mark(Dirty::MATRIX);
        Ok(())
    }

    /// The top of a matrix stack, column-major.
    pub fn matrix(&self, mode: MatrixMode) -> [f32; 16] {
        let t = &self.st.matrices;
        match mode {
            MatrixMode::Modelview => t.modelview.top(),
            MatrixMode::Projection => t.projection.top(),
            MatrixMode::Texture => t.texture[self.st.texture.active].top(),
        }
        .to_cols_array()
    }

    // ----- viewport, clip planes -----------------------------------------

    /// glViewport; GL_INVALID_VALUE for a negative size. Sizes clamp to GL_MAX_VIEWPORT_DIMS.
    pub fn viewport(&mut self, x: i32, y: i32, w: i32, h: i32) -> GlResult {
        if self.save(|| Cmd::Viewport([x, y, w, h])) {
            return Ok(());
        }
        if !self.outside() {
            return Err(GlError::InvalidOperation);
        }
        if w < 0 || h < 0 {
            return self.reject(GlError::InvalidValue);
        }
        let (w, h) = (w.min(MAX_VIEWPORT), h.min(MAX_VIEWPORT));
        self.set(Dirty::VIEWPORT, |g| &mut g.viewport.x, x);
        self.set(Dirty::VIEWPORT, |g| &mut g.viewport.y, y);
        self.set(Dirty::VIEWPORT, |g| &mut g.viewport.width, w);
        self.set(Dirty::VIEWPORT, |g| &mut g.viewport.height, h);
        Ok(())
    }

    /// glDepthRange; values clamp to [0, 1].
    pub fn depth_range(&mut self, n: f64, f: f64) {
        if self.save(|| Cmd::DepthRange(n, f)) {
            return;
        }
        if !self.outside() {
            return;
        }
        let clamp = |v: f64| if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) };
        self.set(Dirty::VIEWPORT, |g| &mut g.viewport.near, clamp(n));
        self.set(Dirty::VIEWPORT, |g| &mut g.viewport.far, clamp(f));
    }

    /// glClipPlane: `plane` is GL_CLIP_PLANE0 + i; the equation is taken to eye space
    /// by the inverse of the current modelview matrix.
    pub fn clip_plane(&mut self, plane: u32, eq: &[f64; 4]) -> GlResult {
        if self.save(|| Cmd::ClipPlane(plane, *eq)) {
            return Ok(());
        }
        if !self.outside() {
            return Err(GlError::InvalidOperation);
        }
        let i = plane.wrapping_sub(GL_CLIP_PLANE0) as usize;
        if i >= MAX_CLIP_PLANES {
            return self.reject(GlError::InvalidEnum);
        }
        let mv = self.st.matrices.modelview.top().as_dmat4();
        let inv = mv.inverse();
        // p_eye = p_obj * M^-1 (row vector times matrix) = (M^-T) p_obj.
        let p = inv.transpose() * glam::DVec4::from_array(*eq);
        self.set(Dirty::TRANSFORM, |g| &mut g.transform.clip_planes[i], p.to_array());
        Ok(())
    }

    // ----- enables ---------------------------------------------------------

    /// glEnable / glDisable with a raw GLenum (the C layer's; Rust callers use
    /// [`Context::enable`], [`Context::disable`] and [`Context::set_capability`]).
    pub(crate) fn set_enabled(&mut self, cap: u32, on: bool) {
        if self.save(|| Cmd::Enable(cap, on)) {
            return;
        }
        if !self.outside() {
            return;
        }
        if self.set_texture_enable(cap, on) {
            return;
        }
        let Some(c) = Cap::from_gl(cap) else {
            self.record_error(GlError::InvalidEnum);
            return;
        };
        if self.st.caps.has(c) == on {
            return;
        }
        self.st.caps.set(c, on);
        self.mark(Dirty::group(c.group()));
        if c == Cap::ColorMaterial && on {
            // The tracked parameters take the current colour at once.
            self.track_color();
        }
    }

    /// glIsEnabled with a raw GLenum: capabilities and client arrays.
    pub(crate) fn is_enabled_raw(&mut self, cap: u32) -> bool {
        if !self.outside() {
            return false;
        }
        if let Some(on) = self.texture_enabled(cap) {
            return on;
        }
        if let Some(c) = Cap::from_gl(cap) {
            return self.st.caps.has(c);
        }
        if let Some(k) = crate::vertex::arrays::ArrayKind::from_cap(cap) {
            return self.arrays.get(k).enabled;
        }
        self.record_error(GlError::InvalidEnum);
        false
    }

    // ----- rasterization state -------------------------------------------

    /// glPointSize; GL_INVALID_VALUE if size <= 0.
    pub fn point_size(&mut self, size: f32) -> GlResult {
        if self.save(|| Cmd::PointSize(size)) {
            return Ok(());
        }
        if !self.outside() {
            return Err(GlError::InvalidOperation);
        }
        if !(size > 0.0) {
            return self.reject(GlError::InvalidValue);
        }
        self.set(Dirty::POINT, |g| &mut g.point.size, size);
        Ok(())
    }

    /// glLineWidth; GL_INVALID_VALUE if width <= 0.
    pub fn line_width(&mut self, width: f32) -> GlResult {
        if self.save(|| Cmd::LineWidth(width)) {
            return Ok(());
        }
        if !self.outside() {
            return Err(GlError::InvalidOperation);
        }
        if !(width > 0.0) {
            return self.reject(GlError::InvalidValue);
        }
        self.set(Dirty::LINE, |g| &mut g.line.width, width);
        Ok(())
    }

    /// glPolygonMode.
    pub fn polygon_mode(&mut self, face: Face, mode: PolygonMode) {
        if self.save(|| Cmd::PolygonMode(face, mode)) {
            return;
        }
        if !self.outside() {
            return;
        }
        if face != Face::Back {
            self.set(Dirty::POLYGON, |g| &mut g.polygon.mode_front, mode);
        }
        if face != Face::Front {
            self.set(Dirty::POLYGON, |g| &mut g.polygon.mode_back, mode);
        }
    }

    /// glCullFace.
    pub fn cull_face(&mut self, face: Face) {
        if self.save(|| Cmd::CullFace(face)) {
            return;
        }
        if self.outside() {
            self.set(Dirty::POLYGON, |g| &mut g.polygon.cull_face, face);
        }
    }

    /// glFrontFace.
    pub fn front_face(&mut self, dir: FrontFace) {
        if self.save(|| Cmd::FrontFace(dir)) {
            return;
        }
        if self.outside() {
            self.set(Dirty::POLYGON, |g| &mut g.polygon.front_face, dir);
        }
    }

    /// glShadeModel.
    pub fn shade_model(&mut self, model: ShadeModel) {
        if self.save(|| Cmd::ShadeModel(model)) {
            return;
        }
        if self.outside() {
            self.set(Dirty::LIGHTING, |g| &mut g.lighting.shade_model, model);
        }
    }

    /// glHint with a raw target (the C layer's; Rust callers use [`Context::hint`]).
    pub(crate) fn hint_raw(&mut self, target: u32, mode: HintMode) {
        if self.save(|| Cmd::Hint(target, mode)) {
            return;
        }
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
            GL_GENERATE_MIPMAP_HINT => h.generate_mipmap = mode,
            GL_TEXTURE_COMPRESSION_HINT => h.texture_compression = mode,
            GL_PHONG_HINT_WIN => h.phong = mode,
            _ => return self.record_error(GlError::InvalidEnum),
        }
        self.mark(Dirty::HINT);
    }

    // ----- per-fragment state ---------------------------------------------

    /// glDepthFunc.
    pub fn depth_func(&mut self, func: CompareFunc) {
        if self.save(|| Cmd::DepthFunc(func)) {
            return;
        }
        if self.outside() {
            self.set(Dirty::DEPTH, |g| &mut g.depth.func, func);
        }
    }

    /// glDepthMask.
    pub fn depth_mask(&mut self, on: bool) {
        if self.save(|| Cmd::DepthMask(on)) {
            return;
        }
        if self.outside() {
            self.set(Dirty::DEPTH, |g| &mut g.depth.mask, on);
        }
    }

    /// glClearDepth (clamped to [0, 1]).
    pub fn clear_depth(&mut self, d: f64) {
        if self.save(|| Cmd::ClearDepth(d)) {
            return;
        }
        if self.outside() {
            let d = if d.is_nan() { 0.0 } else { d.clamp(0.0, 1.0) };
            self.set(Dirty::DEPTH, |g| &mut g.depth.clear, d);
        }
    }

    /// glClearColor (clamped to [0, 1]).
    pub fn clear_color(&mut self, r: f32, g: f32, b: f32, a: f32) {
        if self.save(|| Cmd::ClearColor([r, g, b, a])) {
            return;
        }
        if self.outside() {
            let c = |v: f32| if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) };
            self.set(Dirty::COLOR, |gr| &mut gr.color.clear, [c(r), c(g), c(b), c(a)]);
        }
    }

    /// glClearIndex (state only: the framebuffer is RGBA).
    pub fn clear_index(&mut self, c: f32) {
        if self.save(|| Cmd::ClearIndex(c)) {
            return;
        }
        if self.outside() {
            self.set(Dirty::COLOR, |g| &mut g.color.clear_index, c);
        }
    }

    /// glIndexMask (state only: the framebuffer is RGBA).
    pub fn index_mask(&mut self, m: u32) {
        if self.save(|| Cmd::IndexMask(m)) {
            return;
        }
        if self.outside() {
            self.set(Dirty::COLOR, |g| &mut g.color.index_mask, m);
        }
    }

    /// glSampleCoverage (value clamped to [0, 1]; without a multisample
    /// buffer it changes nothing drawn).
    pub fn sample_coverage(&mut self, value: f32, invert: bool) {
        if self.save(|| Cmd::SampleCoverage(value, invert)) {
            return;
        }
        if self.outside() {
            let v = if value.is_nan() { 0.0 } else { value.clamp(0.0, 1.0) };
            self.set(Dirty::group(GL_MULTISAMPLE_BIT), |g| &mut g.multisample.coverage_value, v);
            self.set(Dirty::group(GL_MULTISAMPLE_BIT), |g| &mut g.multisample.coverage_invert, invert);
        }
    }

    /// glClearStencil.
    pub fn clear_stencil(&mut self, s: i32) {
        if self.save(|| Cmd::ClearStencil(s)) {
            return;
        }
        if self.outside() {
            self.set(Dirty::STENCIL, |g| &mut g.stencil.clear, s);
        }
    }

    /// glAlphaFunc; the reference is clamped to [0, 1].
    pub fn alpha_func(&mut self, func: CompareFunc, r: f32) {
        if self.save(|| Cmd::AlphaFunc(func, r)) {
            return;
        }
        if self.outside() {
            let r = if r.is_nan() { 0.0 } else { r.clamp(0.0, 1.0) };
            self.set(Dirty::COLOR, |g| &mut g.color.alpha_func, func);
            self.set(Dirty::COLOR, |g| &mut g.color.alpha_ref, r);
        }
    }

    /// glColorMask.
    pub fn color_mask(&mut self, r: bool, g: bool, b: bool, a: bool) {
        if self.save(|| Cmd::ColorMask([r, g, b, a])) {
            return;
        }
        if self.outside() {
            self.set(Dirty::COLOR, |gr| &mut gr.color.mask, [r, g, b, a]);
        }
    }

    /// glScissor; GL_INVALID_VALUE for a negative size.
    pub fn scissor(&mut self, x: i32, y: i32, w: i32, h: i32) -> GlResult {
        if self.save(|| Cmd::Scissor([x, y, w, h])) {
            return Ok(());
        }
        if !self.outside() {
            return Err(GlError::InvalidOperation);
        }
        if w < 0 || h < 0 {
            return self.reject(GlError::InvalidValue);
        }
        self.set(Dirty::SCISSOR, |g| &mut g.scissor, Scissor { x, y, width: w, height: h });
        Ok(())
    }

    /// The window rectangle fragments may touch: window ∩ scissor.
    pub(crate) fn draw_bounds(&self) -> [i32; 4] {
        let mut b = [0, 0, self.fb.width, self.fb.height];
        let s = &self.st.scissor;
        if self.st.caps.has(Cap::ScissorTest) {
            b[0] = b[0].max(s.x);
            b[1] = b[1].max(s.y);
            b[2] = b[2].min(s.x.saturating_add(s.width));
            b[3] = b[3].min(s.y.saturating_add(s.height));
        }
        b
    }

    /// glClear with a mask of GL_COLOR_BUFFER_BIT, GL_DEPTH_BUFFER_BIT,
    /// GL_STENCIL_BUFFER_BIT, GL_ACCUM_BUFFER_BIT. Honours scissor and masks.
    /// (The C layer's; Rust callers use [`Context::clear`] with a [`crate::ClearMask`].)
    pub(crate) fn clear_raw(&mut self, mask: u32) {
        if self.save(|| Cmd::Clear(mask)) {
            return;
        }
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
        let st = &self.st.stencil;
        let stencil = (mask & GL_STENCIL_BUFFER_BIT != 0 && fb.has_stencil()).then_some((st.clear as u8, st.faces[0].write_mask as u8));
        let key = FragmentKey { color_mask: self.color_mask_bits(), ..FragmentKey::none() };
        let bounds = self.draw_bounds();
        let ops = self.queue.fragment_state(key, crate::raster::fragment::FragmentValues { bounds, ..Default::default() });
        self.queue.clear(&mut self.fb, &ops, color, depth, stencil);
        if mask & GL_ACCUM_BUFFER_BIT != 0 {
            self.clear_accum_plane();
        }
    }

    pub(crate) fn color_mask_bits(&self) -> u32 {
        if self.st.color.draw_buffer == GL_NONE {
            return 0;
        }
        let m = self.st.color.mask;
        u32::from_le_bytes([m[0] as u8 * 0xff, m[1] as u8 * 0xff, m[2] as u8 * 0xff, m[3] as u8 * 0xff]) & self.fb.format_mask()
    }

    // ----- attribute stacks (§6.1.14) ---------------------------------------

    /// glPushAttrib; GL_STACK_OVERFLOW when GL_MAX_ATTRIB_STACK_DEPTH are pushed.
    /// (The C layer's, with a raw mask; Rust callers use [`Context::push_attrib`].)
    pub(crate) fn push_attrib_raw(&mut self, mask: u32) -> GlResult {
        if self.save(|| Cmd::PushAttrib(mask)) {
            return Ok(());
        }
        if !self.outside() {
            return Err(GlError::InvalidOperation);
        }
        if self.attrib_stack.len() >= crate::state::attrib::MAX_ATTRIB_STACK_DEPTH {
            return self.reject(GlError::StackOverflow);
        }
        let mut tex_params = Vec::new();
        if mask & GL_TEXTURE_BIT != 0 {
            for u in &self.st.texture.units {
                for t in TexTarget::ALL {
                    let name = u.bound[t.index()];
                    if let Some(o) = self.textures.get(t, name) {
                        tex_params.push((t, name, o.params.clone()));
                    }
                }
            }
        }
        self.attrib_stack.push(AttribFrame { mask, saved: Box::new(self.st.g.clone()), tex_params });
        Ok(())
    }

    /// glPopAttrib; GL_STACK_UNDERFLOW when the stack is empty.
    pub fn pop_attrib(&mut self) -> GlResult {
        if self.save(|| Cmd::PopAttrib) {
            return Ok(());
        }
        if !self.outside() {
            return Err(GlError::InvalidOperation);
        }
        let Some(f) = self.attrib_stack.pop() else {
            return self.reject(GlError::StackUnderflow);
        };
        let d = crate::state::attrib::restore(&mut self.st.g, &f.saved, f.mask);
        self.mark(d);
        for (t, name, p) in f.tex_params {
            if let Some(o) = self.textures.get_mut(t, name) {
                if o.params != p {
                    o.params = p;
                    self.mark(Dirty::TEXTURE);
                }
            }
        }
        Ok(())
    }

    /// glPushClientAttrib (not compiled into display lists), with a raw mask
    /// (the C layer's; Rust callers use [`Context::push_client_attrib`]).
    pub(crate) fn push_client_attrib_raw(&mut self, mask: u32) -> GlResult {
        if !self.outside() {
            return Err(GlError::InvalidOperation);
        }
        if self.client_stack.len() >= crate::state::attrib::MAX_CLIENT_ATTRIB_STACK_DEPTH {
            return self.reject(GlError::StackOverflow);
        }
        self.client_stack.push(ClientFrame { mask, pixel_store: self.pixel_store, arrays: self.arrays });
        Ok(())
    }

    /// glPopClientAttrib.
    pub fn pop_client_attrib(&mut self) -> GlResult {
        if !self.outside() {
            return Err(GlError::InvalidOperation);
        }
        let Some(f) = self.client_stack.pop() else {
            return self.reject(GlError::StackUnderflow);
        };
        if f.mask & GL_CLIENT_PIXEL_STORE_BIT != 0 {
            self.pixel_store = f.pixel_store;
        }
        if f.mask & GL_CLIENT_VERTEX_ARRAY_BIT != 0 {
            self.arrays = f.arrays;
        }
        Ok(())
    }

    // ----- derived state -------------------------------------------------

    /// Brings derived state up to date with the groups marked dirty.
    pub(crate) fn derive(&mut self) -> &Derived {
        let dirty = std::mem::take(&mut self.dirty);
        if dirty.any(Dirty::MATRIX | Dirty::TRANSFORM) {
            let m = &self.st.matrices;
            let d = &mut self.derived;
            d.modelview = *m.modelview.top();
            d.projection = *m.projection.top();
            d.mvp = d.projection * d.modelview;
            let enabled = self.st.caps.clip_planes();
            let mut user = [Vec4::ZERO; MAX_CLIP_PLANES];
            let mut n = 0;
            for (i, p) in self.st.transform.clip_planes.iter().enumerate() {
                if enabled & (1 << i) != 0 {
                    user[n] = glam::DVec4::from_array(*p).as_vec4();
                    n += 1;
                }
            }
            d.planes = Planes::with_user(&user[..n]);
            d.planes.depth_clamp = self.st.caps.has(Cap::DepthClamp);
        }
        if dirty.any(Dirty::TEXTURE) {
            self.derive_textures();
        }
        if dirty.any(Dirty::POLYGON | Dirty::POLYGON_STIPPLE) {
            let on = self.st.caps.has(Cap::PolygonStipple) && self.st.polygon_stipple.rows.iter().any(|&r| r != u32::MAX);
            self.queue.set_polygon_stipple(on.then(|| self.st.polygon_stipple.rows.clone()));
        }
        if dirty.any(Dirty::MATRIX | Dirty::TRANSFORM | Dirty::LIGHTING | Dirty::FOG | Dirty::TEXTURE | Dirty::POINT) {
            let mut units: Vec<(usize, usize)> = self.derived.tex_units.iter().map(|u| (u.unit, u.n)).collect();
            if self.feedback_texture() {
                // Feedback reports unit 0's s, t, r, q, textured or not.
                match units.iter_mut().find(|u| u.0 == 0) {
                    Some(u) => u.1 = 4,
                    None => units.insert(0, (0, 4)),
                }
            }
            self.derived.stages = crate::vertex::process::VertexStages::new(&self.st, &self.derived.stages, dirty, &units);
            for u in self.derived.tex_units.iter_mut() {
                u.at = self.derived.stages.layout.tex_at(u.unit);
            }
            self.derived.need_eye = self.derived.planes.user_count > 0 || self.derived.stages.need_eye();
        }
        if dirty.any(Dirty::VIEWPORT | Dirty::TRANSFORM) {
            // GL_DEPTH_CLAMP: fragment depths clamped to the depth range.
            let v = &self.st.viewport;
            let range = [v.near.min(v.far) as f32, v.near.max(v.far) as f32];
            self.queue.set_depth_clamp(self.st.caps.has(Cap::DepthClamp).then_some(range));
        }
        if dirty.any(Dirty::VIEWPORT) {
            let v = &self.st.viewport;
            let half_w = v.width as f32 * 0.5;
            let half_h = v.height as f32 * 0.5;
            let (n, f) = (v.near as f32, v.far as f32);
            self.derived.vp_scale = [half_w, half_h, (f - n) * 0.5];
            self.derived.vp_offset = [v.x as f32 + half_w, v.y as f32 + half_h, (n + f) * 0.5];
        }
        if dirty.any(Dirty::LINE | Dirty::POLYGON) {
            self.queue.set_smooth(self.st.caps.has(Cap::LineSmooth), self.st.caps.has(Cap::PolygonSmooth));
        }
        if dirty.any(Dirty::FRAGMENT | Dirty::FRAMEBUFFER | Dirty::LIGHTING | Dirty::FOG | Dirty::TEXTURE | Dirty::QUERY | Dirty::LINE | Dirty::POLYGON) {
            let depth_present = self.fb.has_depth();
            let d = &self.st.depth;
            let c = &self.st.color;
            let test = self.st.caps.has(Cap::DepthTest) && depth_present;
            let vs = &self.derived.stages;
            let logic = self.st.caps.has(Cap::ColorLogicOp);
            let key = FragmentKey {
                depth_func: if test { Some(d.func) } else { None },
                depth_write: test && d.mask,
                alpha_func: self.st.caps.has(Cap::AlphaTest).then_some(c.alpha_func),
                color_mask: self.color_mask_bits(),
                layout: vs.layout,
                phong: vs.phong,
                color_sum: vs.layout.secondary,
                fog: vs.layout.fog.then_some(self.st.fog.mode),
                texture: !self.derived.tex_units.is_empty(),
                stencil: self.st.caps.has(Cap::StencilTest) && self.fb.has_stencil(),
                blend: (self.st.caps.has(Cap::Blend) && !logic).then_some(c.blend).filter(|b| *b != crate::state::Blend::default()),
                logic_op: logic.then_some(c.logic_op).filter(|&o| o != LogicOp::Copy),
                count: self.queries.active_counter().is_some(),
                coverage: self.st.caps.has(Cap::LineSmooth) || self.st.caps.has(Cap::PolygonSmooth),
            };
            let f = &self.st.fog;
            let fog = crate::raster::fragment::FogParams {
                color: [f.color[0].clamp(0.0, 1.0) * 255.0, f.color[1].clamp(0.0, 1.0) * 255.0, f.color[2].clamp(0.0, 1.0) * 255.0],
                density: f.density,
                end: f.end,
                inv_range: if f.end != f.start { 1.0 / (f.end - f.start) } else { 0.0 },
            };
            let values = crate::raster::fragment::FragmentValues { bounds: self.draw_bounds(), alpha_ref: c.alpha_ref, fog, light: vs.phong.then(|| vs.light.clone()).flatten(), units: self.derived.tex_units.clone(), quad_odd: self.fb.height & 1 != 0, stencil: self.stencil_sides(), blend_color: c.blend_color, counter: self.queries.active_counter() };
            self.derived.ops = self.queue.fragment_state(key, values);
        }
        &self.derived
    }

    /// The stencil state of front and back faces for the fragment
    /// pipeline: set 0, and set 2 (two-sided, EXT) or 1 (GL 2.0) for the back.
    fn stencil_sides(&self) -> [crate::raster::fragment::StencilSide; 2] {
        let st = &self.st.stencil;
        let back = if self.st.caps.has(Cap::StencilTestTwoSide) { 2 } else { 1 };
        [0, back].map(|i| {
            let f = &st.faces[i];
            crate::raster::fragment::StencilSide {
                pass: crate::raster::fragment::pass_bits(f.func),
                reference: (f.reference as u32 & f.value_mask) as u8,
                replace: f.reference as u8,
                value_mask: f.value_mask as u8,
                write_mask: f.write_mask as u8,
                ops: [f.fail, f.zfail, f.zpass],
            }
        })
    }

    /// The texturing units: those with an enabled target whose bound
    /// texture is complete, with their samplers (the previous `Arc` kept
    /// when nothing changed).
    fn derive_textures(&mut self) {
        use crate::texture::{env::UnitStage, sample::Sampler};
        let mut units = Vec::new();
        for (i, u) in self.st.texture.units.iter().enumerate() {
            let Some(t) = u.target() else { continue };
            let Some(obj) = self.textures.get(t, u.bound[t.index()]) else { continue };
            let Some(smp) = Sampler::new(obj, t, u.lod_bias) else { continue };
            let sampler = match self.derived.tex_units.iter().find(|p| p.unit == i) {
                Some(p) if *p.sampler == smp => p.sampler.clone(),
                _ => std::sync::Arc::new(smp),
            };
            let n = match t {
                TexTarget::D1 | TexTarget::D2 if sampler.compares() => 4,
                TexTarget::D1 => 2,
                TexTarget::D2 => 3,
                _ => 4,
            };
            let mut env = u.env.clone();
            env.color = env.color.map(|c| c.clamp(0.0, 1.0));
            units.push(UnitStage { unit: i, sampler, env, at: 0, n });
        }
        self.derived.tex_units = units;
    }

    /// Drops the derived state's references to texture levels, so that a
    /// change to a texture copies a level only when queued draws still
    /// read it (copy-on-write).
    pub(crate) fn release_texture_refs(&mut self) {
        self.derived.tex_units.clear();
        self.derived.ops = FragmentState::new(FragmentKey::none(), [0; 4], 0.0);
        self.queue.forget_state();
        self.mark(Dirty::TEXTURE);
    }
}
