//! swgl: a CPU implementation of the OpenGL 1.x fixed-function pipeline.
//!
//! The safe Rust API is [`Context`]; the C ABI (`gl*`, `glu*`, `OSMesa*`) in
//! [`capi`] is a thin layer over it.

pub mod glu;
pub mod capi;
