//! swgl: a CPU implementation of the OpenGL 1.x fixed-function pipeline.
//!
//! The safe Rust API is [`Context`]; the C ABI (`gl*`, `glu*`, `OSMesa*`) in
//! [`capi`] is a thin layer over it.
#![warn(missing_docs)]
#![deny(unsafe_code)]
// `!(x > 0.0)` is the NaN-rejecting test the GL rules need; keep it.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod capi;
pub mod clip;
pub mod context;
mod dlist;
#[allow(missing_docs)]
pub mod enums;
pub mod error;
pub mod framebuffer;
pub mod get;
pub mod glu;
#[allow(missing_docs)]
pub mod pixels;
pub mod raster;
#[allow(missing_docs)]
pub mod state;
pub mod types;
pub mod vertex;

pub use context::Context;
pub use error::GlError;
pub use types::*;
