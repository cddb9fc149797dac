//! swgl: a CPU implementation of the OpenGL 1.x fixed-function pipeline.
