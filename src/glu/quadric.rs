//! Quadric state (`gluNewQuadric`, `gluQuadricDrawStyle`,
//! `gluQuadricNormals`, `gluQuadricOrientation`, `gluQuadricTexture`,
//! `gluQuadricCallback`) and the helpers the shapes share.
//!
//! Errors are reported only through the `GLU_ERROR` callback, as in
//! Mesa's GLU: an invalid enum gives `GLU_INVALID_ENUM` and leaves the state
//! unchanged, invalid shape parameters give `GLU_INVALID_VALUE` and draw
//! nothing.

use super::{GlSink, GLU_ERROR, GLU_INVALID_ENUM};

/// How a quadric is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DrawStyle {
    /// `GLU_FILL`: filled polygons.
    Fill,
    /// `GLU_LINE`: a wireframe of all edges.
    Line,
    /// `GLU_SILHOUETTE`: only the edges that separate non-coplanar faces.
    Silhouette,
    /// `GLU_POINT`: the vertices as points.
    Point,
}

/// Which normals a quadric emits.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Normals {
    /// `GLU_SMOOTH`: one normal per vertex.
    Smooth,
    /// `GLU_FLAT`: one normal per face.
    Flat,
    /// `GLU_NONE`: no normals.
    None,
}

/// Which way a quadric's normals point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Orientation {
    /// `GLU_OUTSIDE`.
    Outside,
    /// `GLU_INSIDE`.
    Inside,
}

/// The `GLU_ERROR` callback: receives a GLU error code.
pub type ErrorCallback = Box<dyn FnMut(u32)>;

/// A GLU quadric object.
pub struct Quadric {
    pub(super) style: DrawStyle,
    pub(super) normals: Normals,
    pub(super) orientation: Orientation,
    pub(super) texture: bool,
    error_callback: Option<ErrorCallback>,
}

impl Default for Quadric {
    fn default() -> Self {
        Self::new()
    }
}

impl std::fmt::Debug for Quadric {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Quadric")
            .field("style", &self.style)
            .field("normals", &self.normals)
            .field("orientation", &self.orientation)
            .field("texture", &self.texture)
            .field("error_callback", &self.error_callback.is_some())
            .finish()
    }
}

impl Quadric {
    /// A quadric with GLU's defaults: filled, smooth normals, outside, no
    /// texture coordinates, no error callback.
    pub fn new() -> Self {
        Quadric {
            style: DrawStyle::Fill,
            normals: Normals::Smooth,
            orientation: Orientation::Outside,
            texture: false,
            error_callback: None,
        }
    }

    /// Reports `code` to the error callback, if any.
    pub(super) fn error(&mut self, code: u32) {
        if let Some(cb) = self.error_callback.as_mut() {
            cb(code);
        }
    }

    /// `gluQuadricDrawStyle`.
    pub fn set_draw_style(&mut self, style: DrawStyle) {
        self.style = style;
    }

    /// `gluQuadricNormals`.
    pub fn set_normals(&mut self, normals: Normals) {
        self.normals = normals;
    }

    /// `gluQuadricOrientation`.
    pub fn set_orientation(&mut self, orientation: Orientation) {
        self.orientation = orientation;
    }

    /// The quadric with draw style `style` (see [`Quadric::set_draw_style`]).
    pub fn with_draw_style(mut self, style: DrawStyle) -> Self {
        self.style = style;
        self
    }

    /// The quadric with normals `normals` (see [`Quadric::set_normals`]).
    pub fn with_normals(mut self, normals: Normals) -> Self {
        self.normals = normals;
        self
    }

    /// The quadric with orientation `orientation` (see [`Quadric::set_orientation`]).
    pub fn with_orientation(mut self, orientation: Orientation) -> Self {
        self.orientation = orientation;
        self
    }

    /// The quadric with texture coordinates on or off (see [`Quadric::set_texture`]).
    pub fn with_texture(mut self, on: bool) -> Self {
        self.texture = on;
        self
    }

    /// The quadric with `callback` receiving its GLU error codes
    /// (`GLU_INVALID_VALUE` for bad shape parameters).
    pub fn with_error_callback(mut self, callback: impl FnMut(u32) + 'static) -> Self {
        self.error_callback = Some(Box::new(callback));
        self
    }

    /// `gluQuadricDrawStyle` with a raw enum (the C layer's).
    #[doc(hidden)]
    pub fn set_draw_style_raw(&mut self, style: u32) {
        self.style = match style {
            super::GLU_FILL => DrawStyle::Fill,
            super::GLU_LINE => DrawStyle::Line,
            super::GLU_SILHOUETTE => DrawStyle::Silhouette,
            super::GLU_POINT => DrawStyle::Point,
            _ => return self.error(GLU_INVALID_ENUM),
        };
    }

    /// `gluQuadricNormals` with a raw enum (the C layer's).
    #[doc(hidden)]
    pub fn set_normals_raw(&mut self, normals: u32) {
        self.normals = match normals {
            super::GLU_SMOOTH => Normals::Smooth,
            super::GLU_FLAT => Normals::Flat,
            super::GLU_NONE => Normals::None,
            _ => return self.error(GLU_INVALID_ENUM),
        };
    }

    /// `gluQuadricOrientation` with a raw enum (the C layer's).
    #[doc(hidden)]
    pub fn set_orientation_raw(&mut self, orientation: u32) {
        self.orientation = match orientation {
            super::GLU_OUTSIDE => Orientation::Outside,
            super::GLU_INSIDE => Orientation::Inside,
            _ => return self.error(GLU_INVALID_ENUM),
        };
    }

    /// `gluQuadricTexture`.
    pub fn set_texture(&mut self, on: bool) {
        self.texture = on;
    }

    /// `gluQuadricCallback`: `which` must be `GLU_ERROR` (else the current
    /// callback gets `GLU_INVALID_ENUM`); `None` removes the callback.
    pub fn set_callback(&mut self, which: u32, callback: Option<ErrorCallback>) {
        if which != GLU_ERROR {
            return self.error(GLU_INVALID_ENUM);
        }
        self.error_callback = callback;
    }

    /// The current draw style.
    pub fn draw_style(&self) -> DrawStyle {
        self.style
    }

    /// The current normal mode.
    pub fn normals(&self) -> Normals {
        self.normals
    }

    /// The current orientation.
    pub fn orientation(&self) -> Orientation {
        self.orientation
    }

    /// Whether texture coordinates are generated.
    pub fn texture(&self) -> bool {
        self.texture
    }
}

/// Mesa's GLU caps slices, stacks and loops at this many (measured).
pub(super) const MAX_DIVISIONS: i32 = 239;

/// Emits normals and texture coordinates only when the quadric asks for
/// them; everything else goes straight to the sink.
pub(super) struct Out<'a, S: GlSink + ?Sized> {
    pub gl: &'a mut S,
    pub normals: bool,
    pub texture: bool,
}

impl<S: GlSink + ?Sized> Out<'_, S> {
    #[inline]
    pub fn normal(&mut self, x: f32, y: f32, z: f32) {
        if self.normals {
            self.gl.normal3f(x, y, z);
        }
    }
    #[inline]
    pub fn tex(&mut self, s: f32, t: f32) {
        if self.texture {
            self.gl.tex_coord2f(s, t);
        }
    }
    #[inline]
    pub fn vertex(&mut self, x: f32, y: f32, z: f32) {
        self.gl.vertex3f(x, y, z);
    }
    #[inline]
    pub fn begin(&mut self, mode: u32) {
        self.gl.begin(mode);
    }
    #[inline]
    pub fn end(&mut self) {
        self.gl.end();
    }
}

/// `sin` and `cos` of an angle that Mesa keeps in single precision,
/// evaluated in double precision and stored as `f32`.
#[inline]
pub(super) fn sin_cos(angle: f32) -> (f32, f32) {
    let a = f64::from(angle);
    (a.sin() as f32, a.cos() as f32)
}
