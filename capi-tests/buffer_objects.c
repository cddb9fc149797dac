/* Buffer objects (OpenGL 1.5 §2.9, ARB_vertex_buffer_object). One coloured
 * mesh (a 4 x 4 grid of vertices, 18 triangles, colours affine in position)
 * drawn in 12 cells of 48 x 48 (bottom row first, left to right):
 *  0 client arrays and client indices (the reference look)
 *  1 positions and colours in one buffer at offsets 16 and 160, client
 *    GL_UNSIGNED_BYTE indices
 *  2 interleaved by hand in one buffer (colour, pad, position; stride 24),
 *    glDrawArrays of the triangles expanded
 *  3 glInterleavedArrays(GL_C3F_V3F) at offset 8 into a buffer, indices in an
 *    element buffer (GL_UNSIGNED_BYTE)
 *  4 glDrawRangeElements, GL_UNSIGNED_SHORT indices at offset 6 of an element
 *    buffer
 *  5 glMultiDrawElements, GL_UNSIGNED_INT indices at two offsets
 *  6 a buffer filled through glMapBuffer(GL_WRITE_ONLY)
 *  7 drawn, then the buffer's positions moved to cell 8 and its colours
 *    changed with glBufferSubData, drawn again — before any flush: both draws
 *    show what the buffer held when they were made
 *  9 drawn, then the buffer respecified with glBufferData and deleted before
 *    the flush
 * 10 a display list compiled from glDrawArrays (the lower triangle of each
 *    quad, one colour) and glDrawElements (the first 27 indices,
 *    glInterleavedArrays) over buffers; the buffers are overwritten before
 *    glCallList: the list keeps what they held at compile time
 * 11 lit (normals from a buffer at an offset), positions from a buffer,
 *    colours from client memory (bound to no buffer), glArrayElement inside
 *    glBegin/glEnd
 * The log: buffer state (bindings, sizes, usages, access, mapped, the map
 * pointer, glGetBufferSubData), glPushClientAttrib of the bindings, the
 * bindings after glDeleteBuffers, the ARB entry points through
 * OSMesaGetProcAddress, and the error codes of every entry point. */
#define GL_GLEXT_PROTOTYPES
#include "common.h"
#include <GL/glext.h>

#define N 16
static GLfloat g_pos[N * 2], g_col[N * 3];
static GLubyte g_tris[54];

static void cell(int i)
{
    glLoadIdentity();
    glTranslatef((float)((i % 4) * 48), (float)((i / 4) * 48), 0.0f);
}

static void make_mesh(void)
{
    static const float xs[4] = {2.3f, 15.7f, 29.1f, 44.6f};
    static const float ys[4] = {1.4f, 16.2f, 30.9f, 45.3f};
    int i, j, t = 0;
    for (j = 0; j < 4; j++)
        for (i = 0; i < 4; i++) {
            int k = j * 4 + i;
            float x = xs[i], y = ys[j];
            g_pos[2 * k] = x;
            g_pos[2 * k + 1] = y;
            g_col[3 * k] = 0.1f + 0.8f * x / 46.0f;
            g_col[3 * k + 1] = 0.9f - 0.8f * y / 46.0f;
            g_col[3 * k + 2] = 0.3f + 0.35f * (x + y) / 46.0f;
        }
    for (j = 0; j < 3; j++)
        for (i = 0; i < 3; i++) {
            GLubyte a = (GLubyte)(j * 4 + i), b = (GLubyte)(a + 1), c = (GLubyte)(a + 5), d = (GLubyte)(a + 4);
            g_tris[t++] = a; g_tris[t++] = b; g_tris[t++] = c;
            g_tris[t++] = c; g_tris[t++] = d; g_tris[t++] = a;
        }
}

static void log_param(const char *label, GLenum target, GLenum pname)
{
    GLint v = -1;
    glGetBufferParameteriv(target, pname, &v);
    log_printf("%s: 0x%x\n", label, (unsigned)v);
}

/* The names glGenBuffers returns are not fixed: bindings are logged as
 * which of `names` they are. */
static GLuint g_names[8];
static void log_binding(const char *label, GLenum pname)
{
    GLint v = -1, k;
    glGetIntegerv(pname, &v);
    for (k = 0; k < 8; k++)
        if (v != 0 && (GLuint)v == g_names[k]) {
            log_printf("%s: names[%d]\n", label, k);
            return;
        }
    log_printf("%s: %d\n", label, v);
}

int main(int argc, char **argv)
{
    GLfloat inter[N * 6], c3v3[2 + N * 6], buf1[4 + N * 2 + N * 3], tmp[N * 3];
    GLfloat lower[27 * 2], moved[N * 2], normals[2 + N * 3];
    GLushort tris_us[3 + 54];
    GLuint tris_ui[54];
    GLubyte junk[512];
    const GLvoid *multi_off[2];
    GLsizei multi_count[2];
    GLuint list, b;
    GLint v;
    GLvoid *p, *q;
    int i, k;

    test_init(argc, argv, 192, 144);
    ortho_pixels();
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    make_mesh();
    for (i = 0; i < 54; i++) {
        tris_us[3 + i] = g_tris[i];
        tris_ui[i] = g_tris[i];
    }
    memset(junk, 0x7f, sizeof junk);
    glGenBuffers(8, g_names);
    log_error("glGenBuffers");
    log_printf("glIsBuffer of a generated name before its bind: %d\n", glIsBuffer(g_names[0]));
    log_binding("initial GL_ARRAY_BUFFER_BINDING", GL_ARRAY_BUFFER_BINDING);
    log_binding("initial GL_ELEMENT_ARRAY_BUFFER_BINDING", GL_ELEMENT_ARRAY_BUFFER_BINDING);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);

    /* 0: client memory */
    cell(0);
    glVertexPointer(2, GL_FLOAT, 0, g_pos);
    glColorPointer(3, GL_FLOAT, 0, g_col);
    glDrawElements(GL_TRIANGLES, 54, GL_UNSIGNED_BYTE, g_tris);

    /* 1: one buffer, two arrays at offsets */
    cell(1);
    memset(buf1, 0, sizeof buf1);
    memcpy(buf1 + 4, g_pos, sizeof g_pos);
    memcpy(buf1 + 4 + N * 2, g_col, sizeof g_col);
    glBindBuffer(GL_ARRAY_BUFFER, g_names[0]);
    log_printf("glIsBuffer after its bind: %d\n", glIsBuffer(g_names[0]));
    log_param("new buffer GL_BUFFER_SIZE", GL_ARRAY_BUFFER, GL_BUFFER_SIZE);
    log_param("new buffer GL_BUFFER_USAGE", GL_ARRAY_BUFFER, GL_BUFFER_USAGE);
    log_param("new buffer GL_BUFFER_ACCESS", GL_ARRAY_BUFFER, GL_BUFFER_ACCESS);
    log_param("new buffer GL_BUFFER_MAPPED", GL_ARRAY_BUFFER, GL_BUFFER_MAPPED);
    glBufferData(GL_ARRAY_BUFFER, sizeof buf1, buf1, GL_STATIC_DRAW);
    log_error("glBufferData");
    log_param("GL_BUFFER_SIZE", GL_ARRAY_BUFFER, GL_BUFFER_SIZE);
    glVertexPointer(2, GL_FLOAT, 0, (const GLvoid *)16);
    glColorPointer(3, GL_FLOAT, 0, (const GLvoid *)(16 + sizeof g_pos));
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    log_binding("GL_VERTEX_ARRAY_BUFFER_BINDING", GL_VERTEX_ARRAY_BUFFER_BINDING);
    log_binding("GL_COLOR_ARRAY_BUFFER_BINDING", GL_COLOR_ARRAY_BUFFER_BINDING);
    log_binding("GL_ARRAY_BUFFER_BINDING after unbinding", GL_ARRAY_BUFFER_BINDING);
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
    log_printf("GL_VERTEX_ARRAY_POINTER: %lu\n", (unsigned long)(size_t)p);
    glDrawElements(GL_TRIANGLES, 54, GL_UNSIGNED_BYTE, g_tris);
    log_error("draw 1");

    /* 2: interleaved by hand, non-indexed */
    cell(2);
    {
        GLfloat flat[54 * 6];
        for (i = 0; i < 54; i++) {
            k = g_tris[i];
            flat[6 * i + 0] = g_col[3 * k];
            flat[6 * i + 1] = g_col[3 * k + 1];
            flat[6 * i + 2] = g_col[3 * k + 2];
            flat[6 * i + 3] = -5.0f;
            flat[6 * i + 4] = g_pos[2 * k];
            flat[6 * i + 5] = g_pos[2 * k + 1];
        }
        glBindBuffer(GL_ARRAY_BUFFER, g_names[1]);
        glBufferData(GL_ARRAY_BUFFER, sizeof flat, flat, GL_STREAM_DRAW);
    }
    glColorPointer(3, GL_FLOAT, 24, (const GLvoid *)0);
    glVertexPointer(2, GL_FLOAT, 24, (const GLvoid *)16);
    glDrawArrays(GL_TRIANGLES, 0, 54);
    log_error("draw 2");

    /* 3: glInterleavedArrays in a buffer, indices in an element buffer */
    cell(3);
    c3v3[0] = c3v3[1] = 9.0f;
    for (k = 0; k < N; k++) {
        GLfloat *e = c3v3 + 2 + 6 * k;
        e[0] = g_col[3 * k]; e[1] = g_col[3 * k + 1]; e[2] = g_col[3 * k + 2];
        e[3] = g_pos[2 * k]; e[4] = g_pos[2 * k + 1]; e[5] = 0.0f;
    }
    glBindBuffer(GL_ARRAY_BUFFER, g_names[2]);
    glBufferData(GL_ARRAY_BUFFER, sizeof c3v3, c3v3, GL_DYNAMIC_DRAW);
    glInterleavedArrays(GL_C3F_V3F, 0, (const GLvoid *)8);
    log_binding("glInterleavedArrays GL_COLOR_ARRAY_BUFFER_BINDING", GL_COLOR_ARRAY_BUFFER_BINDING);
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
    log_printf("glInterleavedArrays GL_VERTEX_ARRAY_POINTER: %lu\n", (unsigned long)(size_t)p);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g_names[3]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof g_tris, g_tris, GL_STATIC_DRAW);
    log_binding("GL_ELEMENT_ARRAY_BUFFER_BINDING", GL_ELEMENT_ARRAY_BUFFER_BINDING);
    glDrawElements(GL_TRIANGLES, 54, GL_UNSIGNED_BYTE, (const GLvoid *)0);
    log_error("draw 3");

    /* 4: GL_UNSIGNED_SHORT at offset 6, glDrawRangeElements */
    cell(4);
    tris_us[0] = tris_us[1] = tris_us[2] = 999;
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g_names[4]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof tris_us, tris_us, GL_STATIC_READ);
    glDrawRangeElements(GL_TRIANGLES, 0, 15, 54, GL_UNSIGNED_SHORT, (const GLvoid *)6);
    log_error("draw 4");

    /* 5: GL_UNSIGNED_INT, glMultiDrawElements over two ranges */
    cell(5);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g_names[5]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof tris_ui, tris_ui, GL_STATIC_COPY);
    multi_off[0] = (const GLvoid *)0;
    multi_count[0] = 24;
    multi_off[1] = (const GLvoid *)(24 * sizeof(GLuint));
    multi_count[1] = 30;
    glMultiDrawElements(GL_TRIANGLES, multi_count, GL_UNSIGNED_INT, multi_off, 2);
    log_error("draw 5");

    /* 6: written through glMapBuffer */
    cell(6);
    glBindBuffer(GL_ARRAY_BUFFER, g_names[6]);
    glBufferData(GL_ARRAY_BUFFER, sizeof inter, NULL, GL_DYNAMIC_COPY);
    p = glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY);
    log_printf("glMapBuffer returned %s\n", p ? "a pointer" : "NULL");
    log_error("glMapBuffer");
    glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &q);
    log_printf("GL_BUFFER_MAP_POINTER is the mapping: %d\n", p == q);
    log_param("mapped GL_BUFFER_MAPPED", GL_ARRAY_BUFFER, GL_BUFFER_MAPPED);
    log_param("mapped GL_BUFFER_ACCESS", GL_ARRAY_BUFFER, GL_BUFFER_ACCESS);
    glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY);
    log_error("glMapBuffer of a mapped buffer");
    glBufferSubData(GL_ARRAY_BUFFER, 0, 4, junk);
    log_error("glBufferSubData of a mapped buffer");
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, 4, tmp);
    log_error("glGetBufferSubData of a mapped buffer");
    if (p) {
        GLfloat *f = (GLfloat *)p;
        for (k = 0; k < N; k++) {
            f[5 * k + 0] = g_pos[2 * k];
            f[5 * k + 1] = g_pos[2 * k + 1];
            f[5 * k + 2] = g_col[3 * k + 2]; /* the colour reversed */
            f[5 * k + 3] = g_col[3 * k + 1];
            f[5 * k + 4] = g_col[3 * k];
        }
    }
    log_printf("glUnmapBuffer: %d\n", glUnmapBuffer(GL_ARRAY_BUFFER));
    log_error("glUnmapBuffer");
    log_param("unmapped GL_BUFFER_MAPPED", GL_ARRAY_BUFFER, GL_BUFFER_MAPPED);
    glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &q);
    log_printf("unmapped GL_BUFFER_MAP_POINTER is NULL: %d\n", q == NULL);
    log_printf("glUnmapBuffer again: %d\n", glUnmapBuffer(GL_ARRAY_BUFFER));
    log_error("glUnmapBuffer of an unmapped buffer");
    glVertexPointer(2, GL_FLOAT, 20, (const GLvoid *)0);
    glColorPointer(3, GL_FLOAT, 20, (const GLvoid *)8);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g_names[3]);
    glDrawElements(GL_TRIANGLES, 54, GL_UNSIGNED_BYTE, (const GLvoid *)0);
    log_error("draw 6");
    glGetBufferSubData(GL_ARRAY_BUFFER, 20, 20, tmp);
    log_floats("glGetBufferSubData of element 1", tmp, 5);

    /* 7 and 8: glBufferSubData between two draws, before the flush */
    cell(7);
    glBindBuffer(GL_ARRAY_BUFFER, g_names[7]);
    glBufferData(GL_ARRAY_BUFFER, sizeof buf1, buf1, GL_STREAM_DRAW);
    glVertexPointer(2, GL_FLOAT, 0, (const GLvoid *)16);
    glColorPointer(3, GL_FLOAT, 0, (const GLvoid *)(16 + sizeof g_pos));
    glDrawElements(GL_TRIANGLES, 54, GL_UNSIGNED_BYTE, (const GLvoid *)0);
    for (k = 0; k < N; k++) {
        moved[2 * k] = g_pos[2 * k] - 144.0f; /* from cell 7 to cell 8 */
        moved[2 * k + 1] = g_pos[2 * k + 1] + 48.0f;
        tmp[3 * k] = 1.0f - g_col[3 * k];
        tmp[3 * k + 1] = g_col[3 * k + 2];
        tmp[3 * k + 2] = 0.5f * g_col[3 * k];
    }
    glBufferSubData(GL_ARRAY_BUFFER, 16, sizeof moved, moved);
    glBufferSubData(GL_ARRAY_BUFFER, 16 + sizeof g_pos, sizeof g_col, tmp);
    log_error("glBufferSubData");
    glDrawElements(GL_TRIANGLES, 54, GL_UNSIGNED_BYTE, (const GLvoid *)0);

    /* 9: glBufferData and glDeleteBuffers after a draw, before the flush */
    cell(9);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glVertexPointer(2, GL_FLOAT, 0, g_pos);
    glGenBuffers(1, &b);
    glBindBuffer(GL_ARRAY_BUFFER, b);
    glBufferData(GL_ARRAY_BUFFER, sizeof g_col, g_col, GL_STREAM_DRAW);
    glColorPointer(3, GL_FLOAT, 0, (const GLvoid *)0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glDrawElements(GL_TRIANGLES, 54, GL_UNSIGNED_BYTE, g_tris);
    glBufferData(GL_ARRAY_BUFFER, sizeof junk, junk, GL_STREAM_DRAW);
    glDeleteBuffers(1, &b);
    log_error("glBufferData and glDeleteBuffers after a draw");
    log_binding("GL_COLOR_ARRAY_BUFFER_BINDING after glDeleteBuffers", GL_COLOR_ARRAY_BUFFER_BINDING);
    log_binding("GL_ARRAY_BUFFER_BINDING after glDeleteBuffers", GL_ARRAY_BUFFER_BINDING);
    log_printf("glIsBuffer of the deleted buffer: %d\n", glIsBuffer(b));

    /* 10: a display list of buffer draws; the buffers change before it runs */
    cell(10);
    for (i = 0; i < 27; i++) {
        lower[2 * i] = g_pos[2 * g_tris[(i / 3) * 6 + i % 3]];
        lower[2 * i + 1] = g_pos[2 * g_tris[(i / 3) * 6 + i % 3] + 1];
    }
    glBindBuffer(GL_ARRAY_BUFFER, g_names[1]);
    glBufferData(GL_ARRAY_BUFFER, sizeof lower, lower, GL_STATIC_DRAW);
    glVertexPointer(2, GL_FLOAT, 0, (const GLvoid *)0);
    glDisableClientState(GL_COLOR_ARRAY);
    glColor3f(0.9f, 0.6f, 0.2f);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glDrawArrays(GL_TRIANGLES, 0, 27);
    glBindBuffer(GL_ARRAY_BUFFER, g_names[2]);
    glInterleavedArrays(GL_C3F_V3F, 0, (const GLvoid *)8);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g_names[4]);
    glDrawElements(GL_TRIANGLES, 27, GL_UNSIGNED_SHORT, (const GLvoid *)6);
    glEndList();
    log_error("glNewList with buffer draws");
    log_binding("GL_ARRAY_BUFFER_BINDING after the list (executed, not compiled)", GL_ARRAY_BUFFER_BINDING);
    glBindBuffer(GL_ARRAY_BUFFER, g_names[1]);
    glBufferSubData(GL_ARRAY_BUFFER, 0, 64, junk);
    glBindBuffer(GL_ARRAY_BUFFER, g_names[2]);
    glBufferSubData(GL_ARRAY_BUFFER, 0, 64, junk);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g_names[4]);
    glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 6, 12, junk);
    glCallList(list);
    log_error("glCallList");

    /* 11: lit, normals from a buffer, colours from client memory */
    cell(11);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    for (k = 0; k < N; k++) {
        float x = g_pos[2 * k] / 46.0f - 0.5f, y = g_pos[2 * k + 1] / 46.0f - 0.5f;
        float len = sqrtf(x * x + y * y + 1.0f);
        normals[2 + 3 * k] = x / len;
        normals[2 + 3 * k + 1] = y / len;
        normals[2 + 3 * k + 2] = 1.0f / len;
    }
    normals[0] = normals[1] = 0.0f;
    glBindBuffer(GL_ARRAY_BUFFER, g_names[1]);
    glBufferData(GL_ARRAY_BUFFER, sizeof normals, normals, GL_STATIC_DRAW);
    glNormalPointer(GL_FLOAT, 0, (const GLvoid *)8);
    glBindBuffer(GL_ARRAY_BUFFER, g_names[0]);
    glVertexPointer(2, GL_FLOAT, 0, (const GLvoid *)16);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glColorPointer(3, GL_FLOAT, 0, g_col);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    log_binding("GL_NORMAL_ARRAY_BUFFER_BINDING", GL_NORMAL_ARRAY_BUFFER_BINDING);
    log_binding("GL_COLOR_ARRAY_BUFFER_BINDING of a client array", GL_COLOR_ARRAY_BUFFER_BINDING);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    {
        GLfloat dir[4] = {0.3f, 0.2f, 1.0f, 0.0f};
        glLightfv(GL_LIGHT0, GL_POSITION, dir);
    }
    glBegin(GL_TRIANGLES);
    for (i = 0; i < 54; i++)
        glArrayElement(g_tris[i]);
    glEnd();
    log_error("glArrayElement from buffers");
    glDisable(GL_LIGHTING);
    glDisableClientState(GL_NORMAL_ARRAY);

    finish_frame();

    /* glPushClientAttrib saves the bindings */
    glBindBuffer(GL_ARRAY_BUFFER, g_names[0]);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g_names[3]);
    glVertexPointer(2, GL_FLOAT, 0, (const GLvoid *)4);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glVertexPointer(2, GL_FLOAT, 0, g_pos);
    log_binding("pushed: GL_VERTEX_ARRAY_BUFFER_BINDING", GL_VERTEX_ARRAY_BUFFER_BINDING);
    glPopClientAttrib();
    log_binding("popped: GL_ARRAY_BUFFER_BINDING", GL_ARRAY_BUFFER_BINDING);
    log_binding("popped: GL_ELEMENT_ARRAY_BUFFER_BINDING", GL_ELEMENT_ARRAY_BUFFER_BINDING);
    log_binding("popped: GL_VERTEX_ARRAY_BUFFER_BINDING", GL_VERTEX_ARRAY_BUFFER_BINDING);

    /* per-unit texture coordinate bindings and the other arrays */
    glBindBuffer(GL_ARRAY_BUFFER, g_names[5]);
    glClientActiveTexture(GL_TEXTURE1);
    glTexCoordPointer(2, GL_FLOAT, 0, (const GLvoid *)0);
    log_binding("unit 1 GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING", GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING);
    glClientActiveTexture(GL_TEXTURE0);
    log_binding("unit 0 GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING", GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING);
    glIndexPointer(GL_FLOAT, 0, (const GLvoid *)0);
    glEdgeFlagPointer(0, (const GLvoid *)0);
    glSecondaryColorPointer(3, GL_FLOAT, 0, (const GLvoid *)0);
    glFogCoordPointer(GL_FLOAT, 0, (const GLvoid *)0);
    log_binding("GL_INDEX_ARRAY_BUFFER_BINDING", GL_INDEX_ARRAY_BUFFER_BINDING);
    log_binding("GL_EDGE_FLAG_ARRAY_BUFFER_BINDING", GL_EDGE_FLAG_ARRAY_BUFFER_BINDING);
    log_binding("GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING", GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING);
    log_binding("GL_FOG_COORD_ARRAY_BUFFER_BINDING", GL_FOG_COORD_ARRAY_BUFFER_BINDING);

    /* glDeleteBuffers unbinds from the targets and the arrays */
    glDeleteBuffers(1, &g_names[5]);
    log_error("glDeleteBuffers");
    log_binding("deleted: GL_ARRAY_BUFFER_BINDING", GL_ARRAY_BUFFER_BINDING);
    log_binding("deleted: GL_FOG_COORD_ARRAY_BUFFER_BINDING", GL_FOG_COORD_ARRAY_BUFFER_BINDING);
    glClientActiveTexture(GL_TEXTURE1);
    log_binding("deleted: unit 1 GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING", GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING);
    glClientActiveTexture(GL_TEXTURE0);
    log_binding("deleted: GL_VERTEX_ARRAY_BUFFER_BINDING (another buffer)", GL_VERTEX_ARRAY_BUFFER_BINDING);
    glDeleteBuffers(1, &g_names[5]);
    b = 0;
    glDeleteBuffers(1, &b);
    b = 54321;
    glDeleteBuffers(1, &b);
    log_error("glDeleteBuffers of deleted, 0 and unused names");

    /* the usages, glGetBufferSubData, sizes */
    glBindBuffer(GL_ARRAY_BUFFER, g_names[6]);
    {
        static const GLenum usages[9] = {GL_STREAM_DRAW, GL_STREAM_READ, GL_STREAM_COPY, GL_STATIC_DRAW, GL_STATIC_READ,
                                         GL_STATIC_COPY, GL_DYNAMIC_DRAW, GL_DYNAMIC_READ, GL_DYNAMIC_COPY};
        for (i = 0; i < 9; i++) {
            glBufferData(GL_ARRAY_BUFFER, 4 * (i + 1), g_pos, usages[i]);
            GLint size = -1;
            glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_USAGE, &v);
            glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &size);
            log_printf("usage 0x%x: 0x%x, size %d, ", usages[i], (unsigned)v, size);
            log_error("error");
        }
    }
    glGetBufferSubData(GL_ARRAY_BUFFER, 8, 12, tmp);
    log_floats("glGetBufferSubData 8..20", tmp, 3);
    glBufferData(GL_ARRAY_BUFFER, 12, NULL, GL_STATIC_DRAW);
    glBufferSubData(GL_ARRAY_BUFFER, 4, 8, g_col);
    glGetBufferSubData(GL_ARRAY_BUFFER, 4, 8, tmp);
    log_floats("glBufferSubData then glGetBufferSubData", tmp, 2);
    glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY);
    log_param("mapped GL_READ_ONLY: GL_BUFFER_ACCESS", GL_ARRAY_BUFFER, GL_BUFFER_ACCESS);
    glBufferData(GL_ARRAY_BUFFER, 8, g_pos, GL_STATIC_DRAW);
    log_error("glBufferData of a mapped buffer");
    log_param("after glBufferData: GL_BUFFER_MAPPED", GL_ARRAY_BUFFER, GL_BUFFER_MAPPED);
    log_param("after glBufferData: GL_BUFFER_ACCESS", GL_ARRAY_BUFFER, GL_BUFFER_ACCESS);
    glUnmapBuffer(GL_ARRAY_BUFFER);
    log_error("glUnmapBuffer after glBufferData");
    glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE);
    log_param("mapped GL_READ_WRITE: GL_BUFFER_ACCESS", GL_ARRAY_BUFFER, GL_BUFFER_ACCESS);
    glUnmapBuffer(GL_ARRAY_BUFFER);
    log_param("unmapped: GL_BUFFER_ACCESS", GL_ARRAY_BUFFER, GL_BUFFER_ACCESS);

    /* errors */
    glBufferData(GL_ARRAY_BUFFER, -1, NULL, GL_STATIC_DRAW);
    log_error("glBufferData negative size");
    glBufferData(GL_ARRAY_BUFFER, 4, NULL, GL_RGBA);
    log_error("glBufferData bad usage");
    glBufferData(GL_TEXTURE_2D, 4, NULL, GL_STATIC_DRAW);
    log_error("glBufferData bad target");
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)1 << 62, NULL, GL_STATIC_DRAW);
    log_error("glBufferData of 2^62 bytes");
    log_param("GL_BUFFER_SIZE after it", GL_ARRAY_BUFFER, GL_BUFFER_SIZE);
    glBufferData(GL_ARRAY_BUFFER, 16, g_pos, GL_STATIC_DRAW);
    glBufferSubData(GL_ARRAY_BUFFER, 12, 8, g_pos);
    log_error("glBufferSubData past the end");
    glBufferSubData(GL_ARRAY_BUFFER, -4, 4, g_pos);
    log_error("glBufferSubData negative offset");
    glBufferSubData(GL_ARRAY_BUFFER, 4, -4, g_pos);
    log_error("glBufferSubData negative size");
    glBufferSubData(GL_ARRAY_BUFFER, 16, 0, g_pos);
    log_error("glBufferSubData of 0 bytes at the end");
    glBufferSubData(GL_TEXTURE_2D, 0, 4, g_pos);
    log_error("glBufferSubData bad target");
    glGetBufferSubData(GL_ARRAY_BUFFER, 12, 8, tmp);
    log_error("glGetBufferSubData past the end");
    glGetBufferSubData(GL_ARRAY_BUFFER, -1, 4, tmp);
    log_error("glGetBufferSubData negative offset");
    glMapBuffer(GL_ARRAY_BUFFER, GL_RGBA);
    log_error("glMapBuffer bad access");
    glMapBuffer(GL_TEXTURE_2D, GL_READ_ONLY);
    log_error("glMapBuffer bad target");
    glUnmapBuffer(GL_TEXTURE_2D);
    log_error("glUnmapBuffer bad target");
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_RGBA, &v);
    log_error("glGetBufferParameteriv bad pname");
    glGetBufferParameteriv(GL_TEXTURE_2D, GL_BUFFER_SIZE, &v);
    log_error("glGetBufferParameteriv bad target");
    glGetBufferPointerv(GL_ARRAY_BUFFER, GL_RGBA, &p);
    log_error("glGetBufferPointerv bad pname");
    glBindBuffer(GL_TEXTURE_2D, g_names[0]);
    log_error("glBindBuffer bad target");
    glBindBuffer(GL_ARRAY_BUFFER, 4242);
    log_error("glBindBuffer of a name glGenBuffers did not return");
    log_printf("glIsBuffer of it: %d\n", glIsBuffer(4242));
    glGenBuffers(-1, &b);
    log_error("glGenBuffers negative n");
    glDeleteBuffers(-1, &b);
    log_error("glDeleteBuffers negative n");
    {
        GLubyte z[4];
        glBindBuffer(GL_ARRAY_BUFFER, g_names[7]);
        glBufferData(GL_ARRAY_BUFFER, 0, NULL, GL_STATIC_DRAW);
        log_printf("glMapBuffer of an empty buffer: %s, ", glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY) ? "a pointer" : "NULL");
        log_error("error");
        glGetBufferSubData(GL_ARRAY_BUFFER, 0, 0, z);
        log_error("glGetBufferSubData of 0 bytes of an empty buffer");
    }
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBufferData(GL_ARRAY_BUFFER, 4, g_pos, GL_STATIC_DRAW);
    log_error("glBufferData with no buffer bound");
    glBufferSubData(GL_ARRAY_BUFFER, 0, 4, g_pos);
    log_error("glBufferSubData with no buffer bound");
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, 4, tmp);
    log_error("glGetBufferSubData with no buffer bound");
    log_printf("glMapBuffer with no buffer bound: %s, ", glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY) ? "a pointer" : "NULL");
    log_error("error");
    log_printf("glUnmapBuffer with no buffer bound: %d, ", glUnmapBuffer(GL_ARRAY_BUFFER));
    log_error("error");
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &v);
    log_error("glGetBufferParameteriv with no buffer bound");
    glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &p);
    log_error("glGetBufferPointerv with no buffer bound");
    glBegin(GL_POINTS);
    glBindBuffer(GL_ARRAY_BUFFER, g_names[0]);
    glEnd();
    log_error("glBindBuffer inside glBegin/glEnd");
    log_binding("GL_ARRAY_BUFFER_BINDING after it", GL_ARRAY_BUFFER_BINDING);
    glBegin(GL_POINTS);
    glGenBuffers(1, &b);
    glEnd();
    log_error("glGenBuffers inside glBegin/glEnd");
    glBegin(GL_POINTS);
    log_printf("glIsBuffer inside glBegin/glEnd: %d, ", glIsBuffer(g_names[0]));
    glEnd();
    log_error("error");
    glBindBuffer(GL_ARRAY_BUFFER, g_names[0]);
    glBegin(GL_POINTS);
    glBufferData(GL_ARRAY_BUFFER, 4, g_pos, GL_STATIC_DRAW);
    glEnd();
    log_error("glBufferData inside glBegin/glEnd");
    glBegin(GL_POINTS);
    glBufferSubData(GL_ARRAY_BUFFER, 0, 4, g_pos);
    glEnd();
    log_error("glBufferSubData inside glBegin/glEnd");
    glBegin(GL_POINTS);
    glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY);
    glEnd();
    log_error("glMapBuffer inside glBegin/glEnd");
    glBegin(GL_POINTS);
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &v);
    glEnd();
    log_error("glGetBufferParameteriv inside glBegin/glEnd");
    glBegin(GL_POINTS);
    glDeleteBuffers(1, &g_names[0]);
    glEnd();
    log_error("glDeleteBuffers inside glBegin/glEnd");
    log_printf("glIsBuffer after it: %d\n", glIsBuffer(g_names[0]));

    /* the ARB entry points */
    {
        PFNGLGENBUFFERSARBPROC gen = (PFNGLGENBUFFERSARBPROC)OSMesaGetProcAddress("glGenBuffersARB");
        PFNGLBINDBUFFERARBPROC bind = (PFNGLBINDBUFFERARBPROC)OSMesaGetProcAddress("glBindBufferARB");
        PFNGLBUFFERDATAARBPROC data = (PFNGLBUFFERDATAARBPROC)OSMesaGetProcAddress("glBufferDataARB");
        PFNGLBUFFERSUBDATAARBPROC sub = (PFNGLBUFFERSUBDATAARBPROC)OSMesaGetProcAddress("glBufferSubDataARB");
        PFNGLGETBUFFERSUBDATAARBPROC getsub = (PFNGLGETBUFFERSUBDATAARBPROC)OSMesaGetProcAddress("glGetBufferSubDataARB");
        PFNGLMAPBUFFERARBPROC map = (PFNGLMAPBUFFERARBPROC)OSMesaGetProcAddress("glMapBufferARB");
        PFNGLUNMAPBUFFERARBPROC unmap = (PFNGLUNMAPBUFFERARBPROC)OSMesaGetProcAddress("glUnmapBufferARB");
        PFNGLGETBUFFERPARAMETERIVARBPROC param = (PFNGLGETBUFFERPARAMETERIVARBPROC)OSMesaGetProcAddress("glGetBufferParameterivARB");
        PFNGLGETBUFFERPOINTERVARBPROC ptr = (PFNGLGETBUFFERPOINTERVARBPROC)OSMesaGetProcAddress("glGetBufferPointervARB");
        PFNGLISBUFFERARBPROC is = (PFNGLISBUFFERARBPROC)OSMesaGetProcAddress("glIsBufferARB");
        PFNGLDELETEBUFFERSARBPROC del = (PFNGLDELETEBUFFERSARBPROC)OSMesaGetProcAddress("glDeleteBuffersARB");
        GLfloat back[2] = {0, 0};
        log_printf("ARB entry points found: %d\n", gen && bind && data && sub && getsub && map && unmap && param && ptr && is && del);
        if (gen && bind && data && sub && getsub && map && unmap && param && ptr && is && del) {
            GLuint ab;
            GLfloat *m;
            gen(1, &ab);
            bind(GL_ARRAY_BUFFER_ARB, ab);
            data(GL_ARRAY_BUFFER_ARB, 16, g_pos, GL_STATIC_DRAW_ARB);
            sub(GL_ARRAY_BUFFER_ARB, 0, 4, g_col);
            m = (GLfloat *)map(GL_ARRAY_BUFFER_ARB, GL_READ_WRITE_ARB);
            ptr(GL_ARRAY_BUFFER_ARB, GL_BUFFER_MAP_POINTER_ARB, &p);
            log_printf("ARB: mapped %d, map pointer matches %d\n", m != NULL, (void *)m == p);
            if (m)
                m[1] = 0.25f;
            log_printf("ARB: unmap %d\n", unmap(GL_ARRAY_BUFFER_ARB));
            getsub(GL_ARRAY_BUFFER_ARB, 0, 8, back);
            log_floats("ARB: data", back, 2);
            param(GL_ARRAY_BUFFER_ARB, GL_BUFFER_SIZE_ARB, &v);
            log_printf("ARB: size %d, is %d\n", v, is(ab));
            del(1, &ab);
            log_printf("ARB: is after delete %d\n", is(ab));
            log_error("ARB");
        }
    }
    log_printf("GL_ARB_vertex_buffer_object listed: %d\n",
               strstr((const char *)glGetString(GL_EXTENSIONS), "GL_ARB_vertex_buffer_object") != NULL);
    log_error("end");
    OSMesaDestroyContext(g_ctx);
    free(g_buf);
    return 0;
}
