/* glInterleavedArrays with the 14 formats. Each format draws a 4-vertex
 * triangle strip in its own 20 x 20 cell: rows 1-2 (from the bottom) with
 * stride 0, rows 3-4 with a padded stride (the padding holds junk). Formats
 * with a colour give every vertex its own colour (alpha too, for C4UB and
 * C4F); formats without one disable the colour array, so the cell takes the
 * current colour set just before. Texture coordinates and normals hold junk:
 * lighting and texturing are off. The modelview matrix adds z to x and the
 * data stores x - z (for V4F: all times w = 2), so z and w must be read.
 * The log: after each call, which client arrays are enabled (edge flag and
 * colour index arrays are disabled by the call), the sizes, types and strides
 * of the vertex, colour, normal and texture coordinate arrays (a zero stride
 * becomes the format's natural stride), whether the pointers are the
 * expected offsets into the data; bad format and negative stride errors. */
#include "common.h"

struct format {
    GLenum fmt;
    const char *name;
    int t, c, n, v; /* component counts; c < 0: 4 unsigned bytes */
};

static const struct format formats[14] = {
    {GL_V2F, "GL_V2F", 0, 0, 0, 2},
    {GL_V3F, "GL_V3F", 0, 0, 0, 3},
    {GL_C4UB_V2F, "GL_C4UB_V2F", 0, -4, 0, 2},
    {GL_C4UB_V3F, "GL_C4UB_V3F", 0, -4, 0, 3},
    {GL_C3F_V3F, "GL_C3F_V3F", 0, 3, 0, 3},
    {GL_N3F_V3F, "GL_N3F_V3F", 0, 0, 3, 3},
    {GL_C4F_N3F_V3F, "GL_C4F_N3F_V3F", 0, 4, 3, 3},
    {GL_T2F_V3F, "GL_T2F_V3F", 2, 0, 0, 3},
    {GL_T4F_V4F, "GL_T4F_V4F", 4, 0, 0, 4},
    {GL_T2F_C4UB_V3F, "GL_T2F_C4UB_V3F", 2, -4, 0, 3},
    {GL_T2F_C3F_V3F, "GL_T2F_C3F_V3F", 2, 3, 0, 3},
    {GL_T2F_N3F_V3F, "GL_T2F_N3F_V3F", 2, 0, 3, 3},
    {GL_T2F_C4F_N3F_V3F, "GL_T2F_C4F_N3F_V3F", 2, 4, 3, 3},
    {GL_T4F_C4F_N3F_V4F, "GL_T4F_C4F_N3F_V4F", 4, 4, 3, 4},
};

static const float strip_xy[8] = {1, 1, 17, 2, 2, 17, 17, 16};
static const float strip_z[4] = {3, -2, 5, 1};
static const float strip_rgba[16] = {1, 0.2f, 0.2f, 1, 0.2f, 1, 0.2f, 0.5f,
                                     0.2f, 0.3f, 1, 0.8f, 1, 1, 1, 0.25f};

static unsigned char g_data[4096];

static void put_f(int off, float v)
{
    memcpy(g_data + off, &v, sizeof v);
}

static const char *type_name(GLint t)
{
    switch (t) {
    case GL_UNSIGNED_BYTE: return "GL_UNSIGNED_BYTE";
    case GL_FLOAT: return "GL_FLOAT";
    default: return "?";
    }
}

static void log_state(const struct format *f, int natural, int stride)
{
    GLint vs = 0, vt = 0, vst = -1, cs = 0, ct = 0, cst = -1, nt = 0, nst = -1, ts = 0, tt = 0, tst = -1;
    GLvoid *vp = NULL, *cp = NULL, *np = NULL, *tp = NULL;
    int c_bytes = f->c < 0 ? 4 : f->c * 4;
    int toff = 0, coff = f->t * 4, noff = coff + c_bytes, voff = noff + f->n * 4;
    int expect = stride ? stride : natural;
    glGetIntegerv(GL_VERTEX_ARRAY_SIZE, &vs);
    glGetIntegerv(GL_VERTEX_ARRAY_TYPE, &vt);
    glGetIntegerv(GL_VERTEX_ARRAY_STRIDE, &vst);
    glGetIntegerv(GL_COLOR_ARRAY_SIZE, &cs);
    glGetIntegerv(GL_COLOR_ARRAY_TYPE, &ct);
    glGetIntegerv(GL_COLOR_ARRAY_STRIDE, &cst);
    glGetIntegerv(GL_NORMAL_ARRAY_TYPE, &nt);
    glGetIntegerv(GL_NORMAL_ARRAY_STRIDE, &nst);
    glGetIntegerv(GL_TEXTURE_COORD_ARRAY_SIZE, &ts);
    glGetIntegerv(GL_TEXTURE_COORD_ARRAY_TYPE, &tt);
    glGetIntegerv(GL_TEXTURE_COORD_ARRAY_STRIDE, &tst);
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &vp);
    glGetPointerv(GL_COLOR_ARRAY_POINTER, &cp);
    glGetPointerv(GL_NORMAL_ARRAY_POINTER, &np);
    glGetPointerv(GL_TEXTURE_COORD_ARRAY_POINTER, &tp);
    log_printf("%s stride %d: enabled vertex %d colour %d normal %d texcoord %d edge %d index %d\n",
               f->name, stride, glIsEnabled(GL_VERTEX_ARRAY), glIsEnabled(GL_COLOR_ARRAY),
               glIsEnabled(GL_NORMAL_ARRAY), glIsEnabled(GL_TEXTURE_COORD_ARRAY),
               glIsEnabled(GL_EDGE_FLAG_ARRAY), glIsEnabled(GL_INDEX_ARRAY));
    log_printf("  vertex size %d %s stride %d%s pointer %s\n", vs, type_name(vt), vst,
               vst == expect ? " (expected)" : " (unexpected)",
               vp == (GLvoid *)(g_data + voff) ? "same" : "different");
    if (f->c)
        log_printf("  colour size %d %s stride %d%s pointer %s\n", cs, type_name(ct), cst,
                   cst == expect ? " (expected)" : " (unexpected)",
                   cp == (GLvoid *)(g_data + coff) ? "same" : "different");
    if (f->n)
        log_printf("  normal %s stride %d%s pointer %s\n", type_name(nt), nst,
                   nst == expect ? " (expected)" : " (unexpected)",
                   np == (GLvoid *)(g_data + noff) ? "same" : "different");
    if (f->t)
        log_printf("  texcoord size %d %s stride %d%s pointer %s\n", ts, type_name(tt), tst,
                   tst == expect ? " (expected)" : " (unexpected)",
                   tp == (GLvoid *)(g_data + toff) ? "same" : "different");
}

/* Builds the data of format f with the given stride (0: natural) and draws
 * the strip in cell (col, row). */
static void draw_format(int i, int padded, int col, int row)
{
    static const GLfloat shear[16] = {1, 0, 0, 0, 0, 1, 0, 0, 1, 0, 1, 0, 0, 0, 0, 1};
    const struct format *f = &formats[i];
    int c_bytes = f->c < 0 ? 4 : f->c * 4;
    int natural = f->t * 4 + c_bytes + f->n * 4 + f->v * 4;
    int stride = padded ? natural + 12 : 0;
    int step = stride ? stride : natural;
    int k, j;
    memset(g_data, 0xcd, sizeof g_data); /* junk in the padding */
    for (k = 0; k < 4; k++) {
        int off = k * step;
        float x = strip_xy[2 * k], y = strip_xy[2 * k + 1], z = strip_z[k];
        float w = f->v == 4 ? 2.0f : 1.0f;
        for (j = 0; j < f->t; j++)
            put_f(off + 4 * j, 7.25f + j); /* texture coordinates: junk */
        off += f->t * 4;
        if (f->c < 0) {
            for (j = 0; j < 4; j++)
                g_data[off + j] = (unsigned char)(255.0f * strip_rgba[4 * k + j] + 0.5f);
            off += 4;
        } else {
            for (j = 0; j < f->c; j++)
                put_f(off + 4 * j, strip_rgba[4 * k + j]);
            off += f->c * 4;
        }
        for (j = 0; j < f->n; j++)
            put_f(off + 4 * j, j == 0 ? -3.0f : 0.5f); /* normals: junk */
        off += f->n * 4;
        if (f->v == 2) {
            put_f(off, x);
            put_f(off + 4, y);
        } else {
            put_f(off, w * (x - z));
            put_f(off + 4, w * y);
            put_f(off + 8, w * z);
            if (f->v == 4)
                put_f(off + 12, w);
        }
    }
    /* the current colour, for the formats without one */
    glColor4f(0.25f + 0.05f * i, 0.9f - 0.05f * i, padded ? 0.9f : 0.3f, 0.6f);
    glEnableClientState(GL_EDGE_FLAG_ARRAY); /* disabled by glInterleavedArrays */
    glEnableClientState(GL_INDEX_ARRAY);
    glInterleavedArrays(f->fmt, stride, g_data);
    log_state(f, natural, stride);
    glLoadIdentity();
    glTranslatef(col * 20.0f + 0.37f, row * 20.0f + 0.29f, 0.0f);
    if (f->v != 2)
        glMultMatrixf(shear);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
}

int main(int argc, char **argv)
{
    int i;
    GLint vs = 0;
    test_init(argc, argv, 140, 80);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 140.0, 0.0, 80.0, -100.0, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_LIGHTING);
    glDisable(GL_TEXTURE_2D);

    for (i = 0; i < 14; i++)
        draw_format(i, 0, i % 7, i / 7);
    for (i = 0; i < 14; i++)
        draw_format(i, 1, i % 7, 2 + i / 7);
    log_error("glInterleavedArrays");

    log_printf("== errors\n");
    glGetIntegerv(GL_VERTEX_ARRAY_SIZE, &vs);
    glInterleavedArrays(GL_FLOAT, 0, g_data);
    log_error("glInterleavedArrays(GL_FLOAT)");
    glInterleavedArrays(GL_V2F, -4, g_data);
    log_error("glInterleavedArrays(GL_V2F, -4)");
    {
        GLint now = 0;
        glGetIntegerv(GL_VERTEX_ARRAY_SIZE, &now);
        log_printf("vertex array size unchanged by the errors: %s\n", now == vs ? "yes" : "no");
    }
    glBegin(GL_TRIANGLES);
    glInterleavedArrays(GL_V2F, 0, g_data);
    glEnd();
    log_error("glInterleavedArrays inside glBegin/glEnd");
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    finish_frame();
    return test_finish();
}
