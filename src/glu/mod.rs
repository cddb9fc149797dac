//! GLU: the OpenGL Utility Library (GLU 1.3 subset), built on a small GL
//! interface so that it does not depend on the core's internals.
//!
//! Owns: the matrix helpers (`gluPerspective`, `gluLookAt`, `gluOrtho2D`,
//! `gluProject`, `gluUnProject`), the quadrics (`gluSphere`, `gluCylinder`,
//! `gluDisk`, `gluPartialDisk` and their state), and the string queries
//! (`gluErrorString`, `gluGetString`, `gluCheckExtension`).
//!
//! The geometry emitted by the quadrics reproduces Mesa's GLU (libglu1-mesa
//! 9.0) call for call — same primitives, vertex order, normals and texture
//! coordinates — as measured by `tests/data/glu/trace_mesa.c` and checked by
//! `tests/glu_trace.rs`.

pub mod matrix;
pub mod mipmap;
pub mod quadric;
mod cylinder;
mod disk;
mod sphere;
mod strings;

pub use matrix::{look_at, ortho_2d, perspective, pick_matrix, project, unproject, unproject4};
pub use quadric::{DrawStyle, ErrorCallback, Normals, Orientation, Quadric};
pub use strings::{check_extension, error_string, get_string};

/// What GLU needs from a GL context: immediate-mode calls and matrix ops.
///
/// GLU never records GL errors itself (Mesa's GLU reports quadric errors
/// only through the quadric's error callback), so there is no error hook.
pub trait GlSink {
    /// `glBegin(mode)` with a GL primitive enum (`GL_TRIANGLE_STRIP`, ...).
    fn begin(&mut self, mode: u32);
    /// `glEnd()`.
    fn end(&mut self);
    /// `glVertex3f`.
    fn vertex3f(&mut self, x: f32, y: f32, z: f32);
    /// `glNormal3f`.
    fn normal3f(&mut self, x: f32, y: f32, z: f32);
    /// `glTexCoord2f`.
    fn tex_coord2f(&mut self, s: f32, t: f32);
    /// `glMultMatrixd`: `m` is column-major.
    fn mult_matrixd(&mut self, m: &[f64; 16]);
    /// `glMultMatrixf` (`gluLookAt` uses it, as Mesa's GLU does). The
    /// default widens to double and calls [`GlSink::mult_matrixd`].
    fn mult_matrixf(&mut self, m: &[f32; 16]) {
        self.mult_matrixd(&m.map(f64::from));
    }
    /// `glOrtho`. The default multiplies by the matrix the GL spec gives;
    /// a context with its own `glOrtho` should forward to it.
    fn ortho(&mut self, left: f64, right: f64, bottom: f64, top: f64, near: f64, far: f64) {
        if let Some(m) = matrix::ortho_matrix(left, right, bottom, top, near, far) {
            self.mult_matrixd(&m);
        }
    }
    /// `glScaled`. The default multiplies by a scaling matrix; a context
    /// with its own `glScaled` should forward to it.
    fn scaled(&mut self, x: f64, y: f64, z: f64) {
        let mut m = matrix::IDENTITY;
        m[0] = x;
        m[5] = y;
        m[10] = z;
        self.mult_matrixd(&m);
    }
    /// `glTranslated`. The default multiplies by a translation matrix; a
    /// context with its own `glTranslated` should forward to it.
    fn translated(&mut self, x: f64, y: f64, z: f64) {
        let mut m = matrix::IDENTITY;
        m[12] = x;
        m[13] = y;
        m[14] = z;
        self.mult_matrixd(&m);
    }
}

/// GLU's view of a [`Context`](crate::Context): each call maps to one
/// `Context` method, so the GLU functions draw on a context from Rust:
///
/// ```
/// use swgl::glu::{self, DrawStyle, Quadric};
/// use swgl::{ClearMask, Context, MatrixMode};
/// let mut ctx = Context::new(64, 64);
/// ctx.matrix_mode(MatrixMode::Projection);
/// glu::perspective(&mut ctx, 60.0, 1.0, 1.0, 10.0);
/// ctx.matrix_mode(MatrixMode::Modelview);
/// glu::look_at(&mut ctx, [0.0, 0.0, 3.0], [0.0, 0.0, 0.0], [0.0, 1.0, 0.0]);
/// ctx.clear(ClearMask::COLOR);
/// let mut sphere = Quadric::new().with_draw_style(DrawStyle::Fill);
/// sphere.sphere(&mut ctx, 1.0, 16, 8);
/// assert_eq!(ctx.get_error(), None);
/// let px = ctx.read_rgba8();
/// assert_eq!(&px[(32 * 64 + 32) * 4..][..4], &[255, 255, 255, 255]); // the sphere covers the centre
/// assert_eq!(&px[..4], &[0, 0, 0, 0]); // not the corner
/// ```
///
/// `begin` and `end` here are GLU's raw glBegin/glEnd (a bad mode records
/// GL_INVALID_ENUM); a Rust caller drawing by hand uses [`Context::begin`](crate::Context::begin).
impl GlSink for crate::Context {
    fn begin(&mut self, mode: u32) {
        match crate::PrimitiveMode::try_from(mode) {
            Ok(m) => self.begin_raw(m),
            Err(e) => self.record_error(e),
        }
    }
    fn end(&mut self) {
        self.end_raw();
    }
    fn vertex3f(&mut self, x: f32, y: f32, z: f32) {
        crate::Context::vertex3f(self, x, y, z);
    }
    fn normal3f(&mut self, x: f32, y: f32, z: f32) {
        crate::Context::normal3f(self, x, y, z);
    }
    fn tex_coord2f(&mut self, s: f32, t: f32) {
        self.tex_coord4f(s, t, 0.0, 1.0);
    }
    fn mult_matrixd(&mut self, m: &[f64; 16]) {
        crate::Context::mult_matrixd(self, m);
    }
    fn mult_matrixf(&mut self, m: &[f32; 16]) {
        self.mult_matrix(m);
    }
    fn ortho(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) {
        let _ = crate::Context::ortho(self, l, r, b, t, n, f);
    }
    fn translated(&mut self, x: f64, y: f64, z: f64) {
        self.translate(x, y, z);
    }
    fn scaled(&mut self, x: f64, y: f64, z: f64) {
        self.scale(x, y, z);
    }
}

/// GL boolean true, as returned by `gluProject`/`gluUnProject`.
pub const GL_TRUE: u8 = 1;
/// GL boolean false.
pub const GL_FALSE: u8 = 0;

/// GL primitive modes emitted by the quadrics.
pub const GL_POINTS: u32 = 0x0000;
/// `GL_LINE_LOOP`.
pub const GL_LINE_LOOP: u32 = 0x0002;
/// `GL_LINE_STRIP`.
pub const GL_LINE_STRIP: u32 = 0x0003;
/// `GL_TRIANGLE_FAN`.
pub const GL_TRIANGLE_FAN: u32 = 0x0006;
/// `GL_QUAD_STRIP`.
pub const GL_QUAD_STRIP: u32 = 0x0008;

/// `GLU_SMOOTH` (quadric normals).
pub const GLU_SMOOTH: u32 = 100000;
/// `GLU_FLAT` (quadric normals).
pub const GLU_FLAT: u32 = 100001;
/// `GLU_NONE` (quadric normals).
pub const GLU_NONE: u32 = 100002;
/// `GLU_POINT` (quadric draw style).
pub const GLU_POINT: u32 = 100010;
/// `GLU_LINE` (quadric draw style).
pub const GLU_LINE: u32 = 100011;
/// `GLU_FILL` (quadric draw style).
pub const GLU_FILL: u32 = 100012;
/// `GLU_SILHOUETTE` (quadric draw style).
pub const GLU_SILHOUETTE: u32 = 100013;
/// `GLU_OUTSIDE` (quadric orientation).
pub const GLU_OUTSIDE: u32 = 100020;
/// `GLU_INSIDE` (quadric orientation).
pub const GLU_INSIDE: u32 = 100021;
/// `GLU_ERROR`: the only quadric callback.
pub const GLU_ERROR: u32 = 100103;
/// `GLU_VERSION` for `gluGetString`.
pub const GLU_VERSION: u32 = 100800;
/// `GLU_EXTENSIONS` for `gluGetString`.
pub const GLU_EXTENSIONS: u32 = 100801;
/// `GLU_INVALID_ENUM`.
pub const GLU_INVALID_ENUM: u32 = 100900;
/// `GLU_INVALID_VALUE`.
pub const GLU_INVALID_VALUE: u32 = 100901;
/// `GLU_OUT_OF_MEMORY`.
pub const GLU_OUT_OF_MEMORY: u32 = 100902;
/// `GLU_INCOMPATIBLE_GL_VERSION`.
pub const GLU_INCOMPATIBLE_GL_VERSION: u32 = 100903;
/// `GLU_INVALID_OPERATION`.
pub const GLU_INVALID_OPERATION: u32 = 100904;
