//! swgl: a CPU implementation of the OpenGL 1.x fixed-function pipeline.
//!
//! The safe Rust API is [`Context`]: one OpenGL context with its own
//! framebuffer, whose methods are the GL commands with Rust names and typed
//! arguments. The C ABI (`gl*`, `glu*`, `OSMesa*`, exported by `libswgl`) is
//! a thin layer over the same methods, so both behave alike: a value the
//! Rust API rejects with `Err(GlError)` is also recorded as the context's GL
//! error, which [`Context::get_error`] returns as glGetError would.
//!
//! # Creating a context
//!
//! ```
//! use swgl::Context;
//! let ctx = Context::new(256, 256); // RGBA, 24-bit depth, 8-bit stencil
//! let ctx2 = Context::builder(640, 480).depth_bits(16).stencil_bits(0).threads(1).build()?;
//! assert_eq!(ctx2.width(), 640);
//! # Ok::<(), swgl::BuildError>(())
//! ```
//!
//! A `Context` is [`Send`]: it can be created on one thread and render on another.
//!
//! # Drawing with Begin/End
//!
//! [`Context::begin`] returns a [`Primitive`] guard that offers only what GL
//! allows between glBegin and glEnd; the primitive ends when the guard does.
//!
//! ```
//! use swgl::{ClearMask, Context, PrimitiveMode};
//! let mut ctx = Context::new(64, 64);
//! ctx.clear_color(0.0, 0.0, 0.0, 1.0);
//! ctx.clear(ClearMask::COLOR | ClearMask::DEPTH);
//! let mut p = ctx.begin(PrimitiveMode::Triangles);
//! p.color3f(1.0, 0.0, 0.0);
//! p.vertex2f(-1.0, -1.0);
//! p.vertex2f(1.0, -1.0);
//! p.vertex2f(0.0, 1.0);
//! p.end();
//! let px = ctx.read_rgba8();
//! assert_eq!(&px[(32 * 64 + 32) * 4..][..4], &[255, 0, 0, 255]);
//! ```
//!
//! # Vertex arrays
//!
//! ```
//! use swgl::{ArrayView, ClearMask, ClientArrays, Context, PrimitiveMode};
//! let mut ctx = Context::new(64, 64);
//! ctx.clear(ClearMask::COLOR);
//! let xy = [-1.0f32, -1.0, 1.0, -1.0, 1.0, 1.0, -1.0, 1.0];
//! let rgb = [0u8, 255, 0, 0, 255, 0, 0, 255, 0, 0, 255, 0];
//! let arrays = ClientArrays::new(ArrayView::from_f32(&xy, 2)).with_color(ArrayView::from_u8(&rgb, 3));
//! ctx.draw_arrays(PrimitiveMode::TriangleFan, 0, 4, &arrays)?;
//! ctx.draw_elements(PrimitiveMode::Triangles, &[0, 1, 2], &arrays);
//! assert_eq!(&ctx.read_rgba8()[..4], &[0, 255, 0, 255]);
//! # Ok::<(), swgl::GlError>(())
//! ```
//!
//! # Display lists
//!
//! ```
//! use swgl::{ClearMask, Context, ListMode, PrimitiveMode};
//! let mut ctx = Context::new(64, 64);
//! let list = ctx.gen_lists(1);
//! ctx.new_list(list, ListMode::Compile)?;
//! ctx.rect(-0.5, -0.5, 0.5, 0.5);
//! ctx.end_list()?;
//! ctx.clear(ClearMask::COLOR);
//! ctx.call_list(list);
//! assert_eq!(&ctx.read_rgba8()[(32 * 64 + 32) * 4..][..4], &[255, 255, 255, 255]);
//! assert_eq!(ctx.end_list(), Err(swgl::GlError::InvalidOperation)); // no list is being compiled
//! assert_eq!(ctx.get_error(), Some(swgl::GlError::InvalidOperation)); // ... and glGetError says so too
//! # Ok::<(), swgl::GlError>(())
//! ```
//!
//! # State and enables
//!
//! ```
//! use swgl::{AttribMask, Capability, CompareFunc, Context, GlError};
//! let mut ctx = Context::new(64, 64);
//! ctx.enable(Capability::DepthTest);
//! ctx.depth_func(CompareFunc::Lequal);
//! assert!(ctx.is_enabled(Capability::DepthTest));
//! ctx.push_attrib(AttribMask::ENABLE)?; // saves every capability
//! ctx.disable(Capability::DepthTest);
//! assert!(!ctx.is_enabled(Capability::DepthTest));
//! ctx.pop_attrib()?;
//! assert!(ctx.is_enabled(Capability::DepthTest));
//! assert_eq!(ctx.line_width(0.0), Err(GlError::InvalidValue));
//! assert_eq!(ctx.get_error(), Some(GlError::InvalidValue));
//! assert_eq!(ctx.get_string(swgl::StringName::Vendor), "swgl");
//! # Ok::<(), GlError>(())
//! ```
//!
//! # Matrices
//!
//! ```
//! use swgl::{Context, GlError, MatrixMode};
//! let mut ctx = Context::new(64, 64);
//! ctx.matrix_mode(MatrixMode::Projection);
//! ctx.frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0)?;
//! ctx.matrix_mode(MatrixMode::Modelview);
//! ctx.push_matrix()?;
//! ctx.translate(0.0, 0.0, -5.0);
//! assert_eq!(ctx.matrix(MatrixMode::Modelview)[14], -5.0);
//! ctx.pop_matrix()?;
//! assert_eq!(ctx.pop_matrix(), Err(GlError::StackUnderflow));
//! assert_eq!(ctx.ortho(0.0, 0.0, 0.0, 1.0, -1.0, 1.0), Err(GlError::InvalidValue)); // left == right
//! # let _ = ctx.get_error();
//! # Ok::<(), GlError>(())
//! ```
//!
//! # Reading pixels
//!
//! ```
//! use swgl::{ClearMask, Context, RowOrder};
//! let mut ctx = Context::new(4, 2);
//! ctx.clear_color(0.0, 0.0, 1.0, 1.0);
//! ctx.clear(ClearMask::COLOR);
//! let mut image = vec![0u8; 4 * 2 * 4];
//! ctx.finish_into_rows(&mut image, RowOrder::TopDown)?; // into the caller's buffer
//! assert_eq!(&image[..4], &[0, 0, 255, 255]);
//! assert!(ctx.finish_into(&mut image[..5]).is_err()); // a wrong length is an error, not a panic
//! assert_eq!(ctx.read_rgba8(), image); // or a new Vec, bottom row first
//! # Ok::<(), swgl::BufferSizeError>(())
//! ```
//!
//! # GLU
//!
//! [`glu`] draws on a `Context` (it implements [`glu::GlSink`]):
//!
//! ```
//! use swgl::glu::{self, DrawStyle, Quadric};
//! use swgl::{ClearMask, Context, MatrixMode};
//! let mut ctx = Context::new(64, 64);
//! ctx.matrix_mode(MatrixMode::Projection);
//! glu::perspective(&mut ctx, 45.0, 1.0, 0.5, 20.0);
//! ctx.matrix_mode(MatrixMode::Modelview);
//! glu::look_at(&mut ctx, [0.0, 0.0, 5.0], [0.0; 3], [0.0, 1.0, 0.0]);
//! ctx.clear(ClearMask::COLOR | ClearMask::DEPTH);
//! Quadric::new().with_draw_style(DrawStyle::Line).sphere(&mut ctx, 1.0, 12, 6);
//! assert_eq!(ctx.get_error(), None);
//! ```
#![warn(missing_docs)]
#![deny(unsafe_code)]
// `!(x > 0.0)` is the NaN-rejecting test the GL rules need; keep it.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

mod accum;
mod api;
pub mod buffer;
#[doc(hidden)]
pub mod capi;
pub(crate) mod clip;
mod context;
mod dlist;
mod ops;
mod names;
mod query;
pub mod select;
pub mod eval;
#[allow(missing_docs)]
pub mod enums;
pub mod error;
pub mod framebuffer;
pub mod get;
pub mod glu;
pub mod glut;
pub mod lighting;
#[doc(hidden)]
#[allow(missing_docs)]
pub mod pixels;
#[doc(hidden)]
pub mod raster;
mod rastermodes;
#[doc(hidden)]
#[allow(missing_docs)]
pub mod texture;
#[allow(missing_docs)]
pub(crate) mod state;
mod types;
#[doc(hidden)]
pub mod vertex;

pub use api::{AccumOp, AttribMask, BufferSizeError, BuildError, ClearMask, ClientAttribMask, ContextBuilder, ListMode, Primitive, RowOrder, StringName, MAX_SIZE};
pub use context::Context;
pub use error::{GlError, GlResult};
pub use state::caps::Cap as Capability;
pub use types::*;
pub use vertex::arrays::{ArrayPointer, ArrayView, ClientArrays};
