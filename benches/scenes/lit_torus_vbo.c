/*
 * lit_torus_vbo - lit_torus with its interleaved positions and normals in
 * a GL_ARRAY_BUFFER and its indices in a GL_ELEMENT_ARRAY_BUFFER
 * (glBufferData once, GL_STATIC_DRAW): array pointers and the
 * glDrawElements indices are offsets into the bound buffers.
 */
#define GL_GLEXT_PROTOTYPES 1
#define SCENE_NAME "lit_torus_vbo"
#define TORUS_VBO 1
#include "lit_torus.c"
