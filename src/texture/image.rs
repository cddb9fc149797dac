//! Texture images (OpenGL 1.5 §3.8.1–§3.8.3).

/// A texture image command as a display list keeps it.
#[derive(Clone, Debug)]
pub struct ImageCmd {}

impl crate::context::Context {
    /// Runs a listed image command.
    pub(crate) fn run_image_cmd(&mut self, _c: &ImageCmd) {}
}
