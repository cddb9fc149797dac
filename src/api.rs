//! The idiomatic Rust surface over [`Context`]: the builder, typed
//! capabilities and clear masks, the Begin/End guard, typed string queries,
//! display-list modes and reading the image into a caller's buffer. Each
//! wraps the raw method the C layer calls, so both APIs share one code path:
//! a value the Rust API rejects is also recorded as the context's GL error.

use crate::enums::*;
use crate::error::GlResult;
use crate::state::caps::Cap as Capability;
use crate::types::{HintMode, HintTarget, PrimitiveMode};
use crate::vertex::arrays::{ArrayView, ClientArrays};
use crate::Context;
use std::fmt;

/// Largest width or height of a context (GL_MAX_VIEWPORT_DIMS; the OSMesa
/// layer's limit too).
pub const MAX_SIZE: i32 = 16384;

// ----- building a context ---------------------------------------------------

/// Chooses the buffers of a new [`Context`]; made by [`Context::builder`].
///
/// ```
/// use swgl::{BuildError, Context};
/// let ctx = Context::builder(320, 240).depth_bits(16).stencil_bits(0).threads(1).build()?;
/// assert_eq!((ctx.width(), ctx.height()), (320, 240));
/// assert_eq!(Context::builder(64, 64).depth_bits(20).build().unwrap_err(), BuildError::DepthBits(20));
/// assert!(Context::builder(-1, 64).build().is_err());
/// # Ok::<(), swgl::BuildError>(())
/// ```
#[derive(Clone, Debug)]
#[must_use = "a builder does nothing until .build()"]
pub struct ContextBuilder {
    width: i32,
    height: i32,
    depth_bits: u32,
    stencil_bits: u32,
    accum_bits: u32,
    threads: Option<usize>,
}

/// Why [`ContextBuilder::build`] refused a configuration.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum BuildError {
    /// Width or height outside `0..=16384`.
    Size {
        /// The width asked for.
        width: i32,
        /// The height asked for.
        height: i32,
    },
    /// Depth bits other than 0, 16, 24 or 32.
    DepthBits(u32),
    /// Stencil bits other than 0 or 8.
    StencilBits(u32),
    /// Accumulation bits other than 0 or 16.
    AccumBits(u32),
    /// A number of raster threads outside `1..=64`.
    Threads(usize),
}

impl fmt::Display for BuildError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            BuildError::Size { width, height } => write!(f, "a {width}x{height} context: sizes must be in 0..={MAX_SIZE}"),
            BuildError::DepthBits(b) => write!(f, "{b} depth bits: must be 0, 16, 24 or 32"),
            BuildError::StencilBits(b) => write!(f, "{b} stencil bits: must be 0 or 8"),
            BuildError::AccumBits(b) => write!(f, "{b} accumulation bits: must be 0 or 16"),
            BuildError::Threads(n) => write!(f, "{n} raster threads: must be in 1..=64"),
        }
    }
}

impl std::error::Error for BuildError {}

impl ContextBuilder {
    /// Bits of the depth buffer: 0 (none), 16, 24 (the default) or 32.
    pub fn depth_bits(mut self, bits: u32) -> Self {
        self.depth_bits = bits;
        self
    }

    /// Bits of the stencil buffer: 0 (none) or 8 (the default).
    pub fn stencil_bits(mut self, bits: u32) -> Self {
        self.stencil_bits = bits;
        self
    }

    /// Bits per component of the accumulation buffer: 0 (the default) or 16.
    pub fn accum_bits(mut self, bits: u32) -> Self {
        self.accum_bits = bits;
        self
    }

    /// Threads that rasterize, 1..=64 (default: `SWGL_THREADS`, else all
    /// cores); see [`Context::set_threads`].
    pub fn threads(mut self, n: usize) -> Self {
        self.threads = Some(n);
        self
    }

    /// The context, or why the configuration is refused.
    pub fn build(self) -> Result<Context, BuildError> {
        let ContextBuilder { width, height, depth_bits, stencil_bits, accum_bits, threads } = self;
        if !(0..=MAX_SIZE).contains(&width) || !(0..=MAX_SIZE).contains(&height) {
            return Err(BuildError::Size { width, height });
        }
        if !matches!(depth_bits, 0 | 16 | 24 | 32) {
            return Err(BuildError::DepthBits(depth_bits));
        }
        if !matches!(stencil_bits, 0 | 8) {
            return Err(BuildError::StencilBits(stencil_bits));
        }
        if !matches!(accum_bits, 0 | 16) {
            return Err(BuildError::AccumBits(accum_bits));
        }
        if let Some(n) = threads.filter(|n| !(1..=64).contains(n)) {
            return Err(BuildError::Threads(n));
        }
        let mut ctx = Context::with_buffers(width, height, depth_bits, stencil_bits, accum_bits);
        if let Some(n) = threads {
            ctx.set_threads(n);
        }
        Ok(ctx)
    }
}

// ----- bit masks -------------------------------------------------------------------

macro_rules! bitmask {
    ($(#[$m:meta])* $name:ident { $($(#[$cm:meta])* $c:ident = $v:expr;)+ } all = $all:expr) => {
        $(#[$m])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
        pub struct $name(u32);

        impl $name {
            $($(#[$cm])* pub const $c: $name = $name($v);)+
            /// Every bit GL accepts.
            pub const ALL: $name = $name($all);

            /// No bit.
            pub const fn empty() -> $name {
                $name(0)
            }

            /// The GL bitfield.
            pub const fn bits(self) -> u32 {
                self.0
            }

            /// Whether every bit of `other` is in `self`.
            pub const fn contains(self, other: $name) -> bool {
                self.0 & other.0 == other.0
            }

            /// Whether no bit is set.
            pub const fn is_empty(self) -> bool {
                self.0 == 0
            }
        }

        impl std::ops::BitOr for $name {
            type Output = $name;
            fn bitor(self, o: $name) -> $name {
                $name(self.0 | o.0)
            }
        }

        impl std::ops::BitOrAssign for $name {
            fn bitor_assign(&mut self, o: $name) {
                self.0 |= o.0;
            }
        }

        impl std::ops::BitAnd for $name {
            type Output = $name;
            fn bitand(self, o: $name) -> $name {
                $name(self.0 & o.0)
            }
        }
    };
}

bitmask!(
    /// The buffers [`Context::clear`] clears: `ClearMask::COLOR | ClearMask::DEPTH`.
    ClearMask {
        /// The colour buffer (GL_COLOR_BUFFER_BIT).
        COLOR = GL_COLOR_BUFFER_BIT;
        /// The depth buffer (GL_DEPTH_BUFFER_BIT).
        DEPTH = GL_DEPTH_BUFFER_BIT;
        /// The stencil buffer (GL_STENCIL_BUFFER_BIT).
        STENCIL = GL_STENCIL_BUFFER_BIT;
        /// The accumulation buffer (GL_ACCUM_BUFFER_BIT).
        ACCUM = GL_ACCUM_BUFFER_BIT;
    } all = GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT
);

bitmask!(
    /// The state groups [`Context::push_attrib`] saves: `AttribMask::ENABLE | AttribMask::DEPTH_BUFFER`.
    AttribMask {
        /// GL_CURRENT_BIT: current colour, normal, texture coordinates, edge flag, …
        CURRENT = GL_CURRENT_BIT;
        /// GL_POINT_BIT.
        POINT = GL_POINT_BIT;
        /// GL_LINE_BIT.
        LINE = GL_LINE_BIT;
        /// GL_POLYGON_BIT.
        POLYGON = GL_POLYGON_BIT;
        /// GL_POLYGON_STIPPLE_BIT.
        POLYGON_STIPPLE = GL_POLYGON_STIPPLE_BIT;
        /// GL_PIXEL_MODE_BIT.
        PIXEL_MODE = GL_PIXEL_MODE_BIT;
        /// GL_LIGHTING_BIT.
        LIGHTING = GL_LIGHTING_BIT;
        /// GL_FOG_BIT.
        FOG = GL_FOG_BIT;
        /// GL_DEPTH_BUFFER_BIT.
        DEPTH_BUFFER = GL_DEPTH_BUFFER_BIT;
        /// GL_ACCUM_BUFFER_BIT.
        ACCUM_BUFFER = GL_ACCUM_BUFFER_BIT;
        /// GL_STENCIL_BUFFER_BIT.
        STENCIL_BUFFER = GL_STENCIL_BUFFER_BIT;
        /// GL_VIEWPORT_BIT: viewport and depth range.
        VIEWPORT = GL_VIEWPORT_BIT;
        /// GL_TRANSFORM_BIT: matrix mode, clip planes (not the matrices).
        TRANSFORM = GL_TRANSFORM_BIT;
        /// GL_ENABLE_BIT: every capability.
        ENABLE = GL_ENABLE_BIT;
        /// GL_COLOR_BUFFER_BIT.
        COLOR_BUFFER = GL_COLOR_BUFFER_BIT;
        /// GL_HINT_BIT.
        HINT = GL_HINT_BIT;
        /// GL_EVAL_BIT.
        EVAL = GL_EVAL_BIT;
        /// GL_LIST_BIT.
        LIST = GL_LIST_BIT;
        /// GL_TEXTURE_BIT.
        TEXTURE = GL_TEXTURE_BIT;
        /// GL_SCISSOR_BIT.
        SCISSOR = GL_SCISSOR_BIT;
        /// GL_MULTISAMPLE_BIT.
        MULTISAMPLE = GL_MULTISAMPLE_BIT;
    } all = GL_ALL_ATTRIB_BITS
);

bitmask!(
    /// The client state groups [`Context::push_client_attrib`] saves.
    ClientAttribMask {
        /// GL_CLIENT_PIXEL_STORE_BIT: the pixel store modes.
        PIXEL_STORE = GL_CLIENT_PIXEL_STORE_BIT;
        /// GL_CLIENT_VERTEX_ARRAY_BIT: the vertex array state.
        VERTEX_ARRAY = GL_CLIENT_VERTEX_ARRAY_BIT;
    } all = GL_CLIENT_ALL_ATTRIB_BITS
);

// ----- typed names ---------------------------------------------------------------

/// The strings of [`Context::get_string`] (glGetString).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum StringName {
    /// GL_VENDOR
    Vendor,
    /// GL_RENDERER
    Renderer,
    /// GL_VERSION
    Version,
    /// GL_EXTENSIONS: space-separated names (empty when there are none).
    Extensions,
}

impl StringName {
    /// The raw GLenum value.
    pub fn to_gl(self) -> u32 {
        match self {
            StringName::Vendor => GL_VENDOR,
            StringName::Renderer => GL_RENDERER,
            StringName::Version => GL_VERSION,
            StringName::Extensions => GL_EXTENSIONS,
        }
    }
}

/// The operations of [`Context::accum`] (glAccum, §4.2.4).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum AccumOp {
    /// GL_ACCUM: adds the colour buffer times the value.
    Accum,
    /// GL_LOAD: replaces the accumulation buffer by the colour buffer times the value.
    Load,
    /// GL_RETURN: writes the accumulation buffer times the value, clamped, to the colour buffer.
    Return,
    /// GL_MULT: multiplies the accumulation buffer by the value.
    Mult,
    /// GL_ADD: adds the value to the accumulation buffer.
    Add,
}

impl AccumOp {
    /// The raw GLenum value.
    pub fn to_gl(self) -> u32 {
        match self {
            AccumOp::Accum => GL_ACCUM,
            AccumOp::Load => GL_LOAD,
            AccumOp::Return => GL_RETURN,
            AccumOp::Mult => GL_MULT,
            AccumOp::Add => GL_ADD,
        }
    }
}

/// How [`Context::new_list`] compiles a display list.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ListMode {
    /// GL_COMPILE: record the commands without executing them.
    Compile,
    /// GL_COMPILE_AND_EXECUTE: record them and execute them now.
    CompileAndExecute,
}

impl ListMode {
    /// The raw GLenum value.
    pub fn to_gl(self) -> u32 {
        match self {
            ListMode::Compile => GL_COMPILE,
            ListMode::CompileAndExecute => GL_COMPILE_AND_EXECUTE,
        }
    }
}

// ----- reading the image -----------------------------------------------------------

/// The order of the rows [`Context::finish_into_rows`] writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum RowOrder {
    /// Window row 0 (the bottom) first, as GL and OSMesa lay images out.
    #[default]
    BottomUp,
    /// The top row first, as most image formats do.
    TopDown,
}

/// A buffer of the wrong length for the image ([`Context::finish_into`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BufferSizeError {
    /// Bytes the image needs: width × height × 4.
    pub expected: usize,
    /// Bytes the buffer has.
    pub actual: usize,
}

impl fmt::Display for BufferSizeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "the RGBA8 image needs a buffer of {} bytes, not {}", self.expected, self.actual)
    }
}

impl std::error::Error for BufferSizeError {}

// ----- Begin/End -----------------------------------------------------------------

/// The primitive between [`Context::begin`] and its end: only the calls GL
/// allows between glBegin and glEnd are available (vertices, current
/// attributes, array elements, display-list calls), so a call that is illegal
/// there does not compile. The primitive ends with [`Primitive::end`] or when
/// the guard is dropped.
///
/// Every method returns the guard again, so calls can be chained:
///
/// ```
/// use swgl::{ClearMask, Context, PrimitiveMode};
/// let mut ctx = Context::new(64, 64);
/// ctx.clear(ClearMask::COLOR);
/// let mut tri = ctx.begin(PrimitiveMode::Triangles);
/// tri.color3f(1.0, 0.0, 0.0).vertex2f(-1.0, -1.0);
/// tri.color3f(0.0, 1.0, 0.0).vertex2f(1.0, -1.0);
/// tri.color3f(0.0, 0.0, 1.0).vertex2f(0.0, 1.0);
/// tri.end();
/// assert_eq!(ctx.get_error(), None);
/// ```
///
/// This does not compile: the context is borrowed by the guard until the end.
///
/// ```compile_fail
/// # use swgl::{Context, PrimitiveMode};
/// let mut ctx = Context::new(64, 64);
/// let mut p = ctx.begin(PrimitiveMode::Points);
/// ctx.viewport(0, 0, 8, 8); // glViewport is not allowed between glBegin and glEnd
/// p.vertex2f(0.0, 0.0);
/// ```
#[derive(Debug)]
#[must_use = "the primitive ends as soon as the guard is dropped"]
pub struct Primitive<'a> {
    ctx: &'a mut Context,
}

impl Primitive<'_> {
    /// Vertices of the primitive held so far (for tests of long primitives).
    #[doc(hidden)]
    pub fn pending_vertices(&self) -> usize {
        self.ctx.pending_vertices()
    }

    /// glVertex2f: a vertex at z = 0, w = 1.
    pub fn vertex2f(&mut self, x: f32, y: f32) -> &mut Self {
        self.ctx.vertex4f(x, y, 0.0, 1.0);
        self
    }

    /// glVertex3f.
    pub fn vertex3f(&mut self, x: f32, y: f32, z: f32) -> &mut Self {
        self.ctx.vertex4f(x, y, z, 1.0);
        self
    }

    /// glVertex4f.
    pub fn vertex4f(&mut self, x: f32, y: f32, z: f32, w: f32) -> &mut Self {
        self.ctx.vertex4f(x, y, z, w);
        self
    }

    /// glColor3f (alpha 1).
    pub fn color3f(&mut self, r: f32, g: f32, b: f32) -> &mut Self {
        self.ctx.color4f(r, g, b, 1.0);
        self
    }

    /// glColor4f.
    pub fn color4f(&mut self, r: f32, g: f32, b: f32, a: f32) -> &mut Self {
        self.ctx.color4f(r, g, b, a);
        self
    }

    /// glColor4ub: components 0..=255 map to [0, 1].
    pub fn color4ub(&mut self, r: u8, g: u8, b: u8, a: u8) -> &mut Self {
        let f = |v: u8| v as f32 / 255.0;
        self.ctx.color4f(f(r), f(g), f(b), f(a));
        self
    }

    /// glSecondaryColor3f.
    pub fn secondary_color3f(&mut self, r: f32, g: f32, b: f32) -> &mut Self {
        self.ctx.secondary_color3f(r, g, b);
        self
    }

    /// glNormal3f.
    pub fn normal3f(&mut self, x: f32, y: f32, z: f32) -> &mut Self {
        self.ctx.normal3f(x, y, z);
        self
    }

    /// glTexCoord2f.
    pub fn tex_coord2f(&mut self, s: f32, t: f32) -> &mut Self {
        self.ctx.tex_coord4f(s, t, 0.0, 1.0);
        self
    }

    /// glTexCoord4f.
    pub fn tex_coord4f(&mut self, s: f32, t: f32, r: f32, q: f32) -> &mut Self {
        self.ctx.tex_coord4f(s, t, r, q);
        self
    }

    /// glFogCoordf.
    pub fn fog_coord(&mut self, f: f32) -> &mut Self {
        self.ctx.fog_coord(f);
        self
    }

    /// glEdgeFlag: whether the edges that start at the following vertices
    /// are boundary edges.
    pub fn edge_flag(&mut self, flag: bool) -> &mut Self {
        self.ctx.edge_flag(flag);
        self
    }

    /// glIndexf.
    pub fn index(&mut self, i: f32) -> &mut Self {
        self.ctx.index(i);
        self
    }

    /// glArrayElement: element `i` of the enabled arrays of `arrays`.
    pub fn array_element(&mut self, i: usize, arrays: &ClientArrays) -> &mut Self {
        self.ctx.array_element(i, arrays);
        self
    }

    /// glCallList: executes display list `name` (which should hold only
    /// commands allowed between Begin and End).
    pub fn call_list(&mut self, name: u32) -> &mut Self {
        self.ctx.call_list(name);
        self
    }

    /// glCallLists with the names before the list base is added.
    pub fn call_lists(&mut self, names: &[u32]) -> &mut Self {
        self.ctx.call_lists(names);
        self
    }

    /// glEnd: assembles what is left of the primitive (the same as dropping the guard).
    pub fn end(self) {}
}

impl Drop for Primitive<'_> {
    fn drop(&mut self) {
        self.ctx.end_raw();
    }
}

// ----- vertex arrays from Rust slices -------------------------------------------

/// The bytes of `v` (no copy).
#[allow(unsafe_code)]
fn f32_bytes(v: &[f32]) -> &[u8] {
    // SAFETY: any initialized f32 is 4 initialized bytes, u8 has alignment 1,
    // and the byte slice covers exactly the memory of `v` for its lifetime.
    unsafe { std::slice::from_raw_parts(v.as_ptr().cast::<u8>(), std::mem::size_of_val(v)) }
}

impl<'a> ArrayView<'a> {
    /// Tightly packed `f32` elements of `size` components (1 to 4): a vertex
    /// array of `[x, y, x, y, …]` is `ArrayView::from_f32(&xy, 2)`.
    pub fn from_f32(data: &'a [f32], size: usize) -> ArrayView<'a> {
        let size = size.clamp(1, 4);
        ArrayView { data: f32_bytes(data), size, ty: GL_FLOAT, step: size * 4 }
    }

    /// Tightly packed `u8` elements of `size` components (1 to 4), normalized
    /// to [0, 1] where GL normalizes (colours): `ArrayView::from_u8(&rgba, 4)`.
    pub fn from_u8(data: &'a [u8], size: usize) -> ArrayView<'a> {
        let size = size.clamp(1, 4);
        ArrayView { data, size, ty: GL_UNSIGNED_BYTE, step: size }
    }
}

impl<'a> ClientArrays<'a> {
    /// Arrays with only `vertex` enabled.
    pub fn new(vertex: ArrayView<'a>) -> ClientArrays<'a> {
        ClientArrays { vertex: Some(vertex), ..Default::default() }
    }

    /// The arrays with a colour array.
    pub fn with_color(mut self, color: ArrayView<'a>) -> Self {
        self.color = Some(color);
        self
    }

    /// The arrays with a normal array.
    pub fn with_normal(mut self, normal: ArrayView<'a>) -> Self {
        self.normal = Some(normal);
        self
    }

    /// The arrays with a texture coordinate array.
    pub fn with_tex_coord(mut self, tex_coord: ArrayView<'a>) -> Self {
        self.tex_coord = Some(tex_coord);
        self
    }
}

// ----- the Context methods ---------------------------------------------------------

impl Context {
    /// A builder for a context of `width` x `height` with a 24-bit depth
    /// buffer, an 8-bit stencil buffer and no accumulation buffer, until told otherwise.
    pub fn builder(width: i32, height: i32) -> ContextBuilder {
        ContextBuilder { width, height, depth_bits: 24, stencil_bits: 8, accum_bits: 0, threads: None }
    }

    /// glBegin: starts a primitive of `mode`; the guard takes the vertices
    /// and ends the primitive (glEnd) when it is dropped or ended.
    pub fn begin(&mut self, mode: PrimitiveMode) -> Primitive<'_> {
        self.begin_raw(mode);
        Primitive { ctx: self }
    }

    /// glClear: clears the buffers of `mask` within the scissor box, through
    /// the colour and depth masks.
    pub fn clear(&mut self, mask: ClearMask) {
        self.clear_raw(mask.bits());
    }

    /// glAccum: `op` on the accumulation buffer within the scissor box
    /// (GL_INVALID_OPERATION recorded when the context has none: see
    /// [`ContextBuilder::accum_bits`]).
    ///
    /// ```
    /// use swgl::{AccumOp, ClearMask, Context};
    /// let mut ctx = Context::builder(8, 8).accum_bits(16).build().expect("a valid configuration");
    /// ctx.clear_color(1.0, 0.5, 0.0, 1.0);
    /// ctx.clear(ClearMask::COLOR | ClearMask::ACCUM);
    /// ctx.accum(AccumOp::Accum, 0.5);
    /// ctx.accum(AccumOp::Return, 1.0);
    /// // 1.0 * 0.5 accumulates as 16383 of 32767 and returns as 127 (truncation, as in Mesa).
/// assert_eq!(&ctx.read_rgba8()[..4], &[127, 64, 0, 127]);
    /// ```
    pub fn accum(&mut self, op: AccumOp, value: f32) {
        self.accum_raw(op.to_gl(), value);
    }

    /// glEnable.
    pub fn enable(&mut self, cap: Capability) {
        self.set_enabled(cap.to_gl(), true);
    }

    /// glDisable.
    pub fn disable(&mut self, cap: Capability) {
        self.set_enabled(cap.to_gl(), false);
    }

    /// glEnable (`on`) or glDisable.
    pub fn set_capability(&mut self, cap: Capability, on: bool) {
        self.set_enabled(cap.to_gl(), on);
    }

    /// glIsEnabled.
    pub fn is_enabled(&mut self, cap: Capability) -> bool {
        self.is_enabled_raw(cap.to_gl())
    }

    /// glPushAttrib: saves the state groups of `mask`. `Err(StackOverflow)`
    /// when GL_MAX_ATTRIB_STACK_DEPTH (16) are saved.
    pub fn push_attrib(&mut self, mask: AttribMask) -> GlResult {
        self.push_attrib_raw(mask.bits())
    }

    /// glPushClientAttrib: saves the client state groups of `mask`.
    /// `Err(StackOverflow)` when GL_MAX_CLIENT_ATTRIB_STACK_DEPTH (16) are saved.
    pub fn push_client_attrib(&mut self, mask: ClientAttribMask) -> GlResult {
        self.push_client_attrib_raw(mask.bits())
    }

    /// glHint.
    pub fn hint(&mut self, target: HintTarget, mode: HintMode) {
        self.hint_raw(target.to_gl(), mode);
    }

    /// glColor3f: the current colour, alpha 1.
    pub fn color3f(&mut self, r: f32, g: f32, b: f32) {
        self.color4f(r, g, b, 1.0);
    }

    /// glGetString, without C's trailing NUL ("" if a display list left a
    /// primitive open, with GL_INVALID_OPERATION recorded).
    pub fn get_string(&mut self, name: StringName) -> &'static str {
        self.get_string_raw(name.to_gl()).map_or("", |s| s.trim_end_matches('\0'))
    }

    /// glNewList: starts compiling list `name`. `Err(InvalidValue)` for name 0,
    /// `Err(InvalidOperation)` while another list is compiled.
    pub fn new_list(&mut self, name: u32, mode: ListMode) -> GlResult {
        self.new_list_raw(name, mode.to_gl())
    }

    /// glFinish, then the colour buffer as RGBA bytes into `buf`, bottom row
    /// first (as [`Context::read_rgba8`] returns it). `buf` must hold exactly
    /// width × height × 4 bytes.
    pub fn finish_into(&mut self, buf: &mut [u8]) -> Result<(), BufferSizeError> {
        self.finish_into_rows(buf, RowOrder::BottomUp)
    }

    /// As [`Context::finish_into`], with the rows in `order`.
    pub fn finish_into_rows(&mut self, buf: &mut [u8], order: RowOrder) -> Result<(), BufferSizeError> {
        let (w, h) = (self.fb.width.max(0) as usize, self.fb.height.max(0) as usize);
        let expected = w * h * 4;
        if buf.len() != expected {
            return Err(BufferSizeError { expected, actual: buf.len() });
        }
        if expected == 0 {
            return Ok(());
        }
        self.flush();
        for (y, src) in self.fb.color.chunks_exact(w).enumerate() {
            let row = match order {
                RowOrder::BottomUp => y,
                RowOrder::TopDown => h - 1 - y,
            };
            for (d, s) in buf[row * w * 4..][..w * 4].chunks_exact_mut(4).zip(src) {
                d.copy_from_slice(&s.to_le_bytes());
            }
        }
        Ok(())
    }
}

/// [`Context`] is `Send`: a context may move to another thread and render there.
const _: () = {
    fn assert_send<T: Send>() {}
    let _ = assert_send::<Context>;
};
