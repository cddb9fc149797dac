/* Vertex arrays with glDrawArrays.
 *
 * Bottom row: glVertexPointer of sizes 2, 3, 4 x GL_SHORT, GL_INT, GL_FLOAT,
 * GL_DOUBLE, one 4-vertex triangle strip per cell (integer coordinates under
 * a translation). The modelview matrix also adds z to x, and the size-3 data
 * stores x - z and z, the size-4 data (2(x - z), 2y, 2z, 2): each strip lands
 * in its cell only if z and w are read.
 * Rows 2 and 3: glColorPointer of size 3 and 4 x the eight types (BYTE,
 * UNSIGNED_BYTE, SHORT, UNSIGNED_SHORT, INT, UNSIGNED_INT, FLOAT, DOUBLE),
 * with full-scale, half-scale, zero and (signed types) negative values
 * (clamped to 0). Right of them: interleaved data in a struct (non-zero
 * strides), an explicit stride equal to the element size, a stride skipping
 * every other element, the colour array disabled (current colour used), the
 * vertex array disabled (nothing drawn), normal and texture coordinate arrays
 * enabled (no effect without lighting and texturing).
 * Middle block: the ten primitive modes with first = 2 (the two skipped
 * vertices would make visible shapes), incomplete trailing primitives.
 * Right of it: edge flags from glEdgeFlagPointer (stride 0 and in a struct)
 * under glPolygonMode(GL_LINE): the diagonals of split quads are not drawn;
 * with the edge flag array disabled they are.
 * The log: the current normal, texture coordinates and colour set by
 * glArrayElement inside glBegin/glEnd for every type (signed normalised
 * values with 2 decimals: GL 1.5's (2c + 1) / (2^b - 1) and the later c /
 * (2^(b-1) - 1) agree to that precision for the values used), the current
 * colour unchanged by glDrawArrays with the colour array disabled, and the
 * errors of glDrawArrays. */
#include "common.h"

#include <limits.h>

static void yes(const char *what, int cond)
{
    log_printf("%s: %s\n", what, cond ? "yes" : "no");
}

static unsigned char g_store[8][4096];

/* Converts n doubles to an array of `type` in g_store[slot]. */
static const void *fill(int slot, GLenum type, const double *v, int n)
{
    void *p = g_store[slot];
    int i;
    for (i = 0; i < n; i++) {
        switch (type) {
        case GL_BYTE: ((GLbyte *)p)[i] = (GLbyte)v[i]; break;
        case GL_UNSIGNED_BYTE: ((GLubyte *)p)[i] = (GLubyte)v[i]; break;
        case GL_SHORT: ((GLshort *)p)[i] = (GLshort)v[i]; break;
        case GL_UNSIGNED_SHORT: ((GLushort *)p)[i] = (GLushort)v[i]; break;
        case GL_INT: ((GLint *)p)[i] = (GLint)v[i]; break;
        case GL_UNSIGNED_INT: ((GLuint *)p)[i] = (GLuint)v[i]; break;
        case GL_FLOAT: ((GLfloat *)p)[i] = (GLfloat)v[i]; break;
        case GL_DOUBLE: ((GLdouble *)p)[i] = v[i]; break;
        }
    }
    return p;
}

/* Full scale, half scale and the most negative value of a colour type. */
static double type_max(GLenum type)
{
    switch (type) {
    case GL_BYTE: return 127.0;
    case GL_UNSIGNED_BYTE: return 255.0;
    case GL_SHORT: return 32767.0;
    case GL_UNSIGNED_SHORT: return 65535.0;
    case GL_INT: return 2147483647.0;
    case GL_UNSIGNED_INT: return 4294967295.0;
    default: return 1.0;
    }
}

static double type_half(GLenum type)
{
    switch (type) {
    case GL_BYTE: return 63.0;
    case GL_UNSIGNED_BYTE: return 128.0;
    case GL_SHORT: return 16384.0;
    case GL_UNSIGNED_SHORT: return 32768.0;
    case GL_INT: return 1073741824.0;
    case GL_UNSIGNED_INT: return 2147483648.0;
    default: return 0.5;
    }
}

static double type_neg(GLenum type)
{
    switch (type) {
    case GL_BYTE: return -128.0;
    case GL_SHORT: return -32768.0;
    case GL_INT: return -2147483648.0;
    case GL_FLOAT: case GL_DOUBLE: return -1.0;
    default: return 0.0;
    }
}

/* A colour fraction (1, 0.5, 0 or -1) in a type. */
static double scale(GLenum type, double f)
{
    if (f == 1.0) return type_max(type);
    if (f == 0.5) return type_half(type);
    if (f < 0.0) return type_neg(type);
    return 0.0;
}

static const char *type_name(GLenum t)
{
    switch (t) {
    case GL_BYTE: return "GL_BYTE";
    case GL_UNSIGNED_BYTE: return "GL_UNSIGNED_BYTE";
    case GL_SHORT: return "GL_SHORT";
    case GL_UNSIGNED_SHORT: return "GL_UNSIGNED_SHORT";
    case GL_INT: return "GL_INT";
    case GL_UNSIGNED_INT: return "GL_UNSIGNED_INT";
    case GL_FLOAT: return "GL_FLOAT";
    case GL_DOUBLE: return "GL_DOUBLE";
    default: return "?";
    }
}

static void cell(float x, float y)
{
    glLoadIdentity();
    glTranslatef(x + 0.37f, y + 0.29f, 0.0f);
}

/* The strip used in the small cells, in integer coordinates. */
static const double strip_xy[8] = {1, 1, 13, 2, 2, 13, 13, 12};
static const double strip_z[4] = {3, -2, 5, 1};
static const float strip_rgb[12] = {1, 0.2f, 0.2f, 0.2f, 1, 0.2f, 0.2f, 0.3f, 1, 1, 1, 0.3f};

static void vertex_cells(void)
{
    static const GLenum types[4] = {GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE};
    /* x' = x + z */
    static const GLfloat shear[16] = {1, 0, 0, 0, 0, 1, 0, 0, 1, 0, 1, 0, 0, 0, 0, 1};
    int size, t, i;
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(3, GL_FLOAT, 0, strip_rgb);
    for (size = 2; size <= 4; size++) {
        for (t = 0; t < 4; t++) {
            double v[16];
            for (i = 0; i < 4; i++) {
                double x = strip_xy[2 * i], y = strip_xy[2 * i + 1], z = strip_z[i];
                if (size == 2) {
                    v[2 * i] = x;
                    v[2 * i + 1] = y;
                } else if (size == 3) {
                    v[3 * i] = x - z;
                    v[3 * i + 1] = y;
                    v[3 * i + 2] = z;
                } else {
                    v[4 * i] = 2 * (x - z);
                    v[4 * i + 1] = 2 * y;
                    v[4 * i + 2] = 2 * z;
                    v[4 * i + 3] = 2;
                }
            }
            cell(((size - 2) * 4 + t) * 16.0f, 0.0f);
            glMultMatrixf(shear);
            glVertexPointer(size, types[t], 0, fill(0, types[t], v, 4 * size));
            glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
        }
    }
    glDisableClientState(GL_COLOR_ARRAY);
    glLoadIdentity();
}

static void color_cells(void)
{
    static const GLenum types[8] = {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT,
                                    GL_INT, GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE};
    static const double frac[16] = {1, -1, 0.5, 1, 0, 1, 1, 0.5, 0.5, 0, 1, 1, 1, 1, -1, 0};
    int size, t, i, c;
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    for (size = 3; size <= 4; size++) {
        for (t = 0; t < 8; t++) {
            double v[16];
            for (i = 0; i < 4; i++)
                for (c = 0; c < size; c++)
                    v[i * size + c] = scale(types[t], frac[i * 4 + c]);
            cell(t * 16.0f, 16.0f * (size - 2));
            glVertexPointer(2, GL_DOUBLE, 0, strip_xy);
            glColorPointer(size, types[t], 0, fill(1, types[t], v, 4 * size));
            glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
        }
    }
    glDisableClientState(GL_COLOR_ARRAY);
    glLoadIdentity();
}

struct vtx {
    GLfloat pos[3];
    GLubyte col[4];
    GLshort pad;
    GLboolean edge;
    GLdouble other;
};

static void stride_cells(void)
{
    static struct vtx sv[4];
    static GLfloat tight[8], wide[16], widecol[24];
    static const GLfloat normals[12] = {0, 0, 1, 0, 1, 0, 1, 0, 0, 0.6f, 0.8f, 0};
    static const GLshort tex[16] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15};
    GLfloat before[4], after[4];
    int i;
    for (i = 0; i < 4; i++) {
        sv[i].pos[0] = (GLfloat)strip_xy[2 * i];
        sv[i].pos[1] = (GLfloat)strip_xy[2 * i + 1];
        sv[i].pos[2] = 0.25f;
        sv[i].col[0] = (GLubyte)(255 * strip_rgb[3 * i + 2]);
        sv[i].col[1] = (GLubyte)(255 * strip_rgb[3 * i]);
        sv[i].col[2] = (GLubyte)(255 * strip_rgb[3 * i + 1]);
        sv[i].col[3] = 200;
        sv[i].pad = 12345;
        sv[i].edge = GL_TRUE;
        sv[i].other = -1000.0;
        tight[2 * i] = (GLfloat)strip_xy[2 * i];
        tight[2 * i + 1] = (GLfloat)strip_xy[2 * i + 1];
        wide[4 * i] = (GLfloat)strip_xy[2 * i];
        wide[4 * i + 1] = (GLfloat)strip_xy[2 * i + 1];
        wide[4 * i + 2] = 1000.0f; /* skipped by the stride */
        wide[4 * i + 3] = -1000.0f;
        widecol[6 * i] = strip_rgb[3 * i + 1];
        widecol[6 * i + 1] = strip_rgb[3 * i + 2];
        widecol[6 * i + 2] = strip_rgb[3 * i];
        widecol[6 * i + 3] = 0.0f;
        widecol[6 * i + 4] = 0.0f;
        widecol[6 * i + 5] = 0.0f;
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    /* interleaved struct */
    cell(128.0f, 16.0f);
    glVertexPointer(3, GL_FLOAT, sizeof(struct vtx), sv[0].pos);
    glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(struct vtx), sv[0].col);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    /* explicit tight stride, colours from the wide array with stride 6 floats */
    cell(144.0f, 16.0f);
    glVertexPointer(2, GL_FLOAT, 2 * sizeof(GLfloat), tight);
    glColorPointer(3, GL_FLOAT, 6 * sizeof(GLfloat), widecol);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    /* a stride skipping every other pair of floats */
    cell(160.0f, 16.0f);
    glVertexPointer(2, GL_FLOAT, 4 * sizeof(GLfloat), wide);
    glColorPointer(3, GL_FLOAT, 0, strip_rgb);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    /* normal and texture coordinate arrays enabled too: no visible effect */
    cell(176.0f, 16.0f);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glNormalPointer(GL_FLOAT, 0, normals);
    glTexCoordPointer(4, GL_SHORT, 0, tex);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    /* colour array disabled: the current colour */
    glDisableClientState(GL_COLOR_ARRAY);
    glColor4f(0.9f, 0.5f, 0.1f, 0.75f);
    glGetFloatv(GL_CURRENT_COLOR, before);
    cell(128.0f, 32.0f);
    glVertexPointer(2, GL_FLOAT, 0, tight);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glGetFloatv(GL_CURRENT_COLOR, after);
    yes("glDrawArrays with the colour array disabled leaves the current colour",
        memcmp(before, after, sizeof before) == 0);
    /* enabled again: array colours */
    glEnableClientState(GL_COLOR_ARRAY);
    cell(144.0f, 32.0f);
    glColorPointer(3, GL_FLOAT, 0, strip_rgb);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    /* vertex array disabled: nothing is drawn */
    glDisableClientState(GL_VERTEX_ARRAY);
    cell(160.0f, 32.0f);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    log_error("glDrawArrays with the vertex array disabled");
    glEnableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    /* the struct again, colour from glColor, with first = 1, count = 3 */
    cell(176.0f, 32.0f);
    glColor3f(0.3f, 0.9f, 0.9f);
    glVertexPointer(3, GL_FLOAT, sizeof(struct vtx), sv[0].pos);
    glDrawArrays(GL_TRIANGLES, 1, 3);
    glLoadIdentity();
}

/* The ten modes with first = 2, each in a 24 x 24 cell of the block at
 * (0, 48): two rows of five. */
static void mode_cells(void)
{
    struct mode {
        GLenum mode;
        int n; /* vertices after the two skipped ones */
        float xy[20];
    };
    static const struct mode modes[10] = {
        {GL_POINTS, 6, {3.37f, 4.37f, 10.37f, 6.37f, 18.37f, 3.37f, 5.37f, 14.37f, 14.37f, 12.37f, 19.37f, 19.37f}},
        {GL_LINES, 7, {2.3f, 3.6f, 21.2f, 7.9f, 3.1f, 12.2f, 20.6f, 17.3f, 5.4f, 20.1f, 18.8f, 21.7f, 12.2f, 9.1f}},
        {GL_LINE_STRIP, 5, {2.3f, 2.6f, 20.2f, 5.9f, 4.1f, 11.2f, 19.6f, 15.3f, 6.4f, 21.1f}},
        {GL_LINE_LOOP, 4, {12.3f, 2.2f, 21.6f, 12.7f, 11.4f, 21.3f, 2.8f, 11.9f}},
        {GL_TRIANGLES, 7, {1.3f, 1.6f, 11.2f, 2.1f, 4.1f, 11.2f, 21.6f, 5.3f, 20.4f, 21.1f, 9.8f, 16.7f, 2.2f, 21.1f}},
        {GL_TRIANGLE_STRIP, 5, {1.3f, 3.6f, 4.2f, 20.1f, 11.1f, 1.2f, 13.6f, 19.3f, 21.4f, 6.1f}},
        {GL_TRIANGLE_FAN, 5, {2.3f, 2.6f, 21.2f, 4.1f, 18.1f, 13.2f, 12.6f, 20.3f, 4.4f, 17.1f}},
        {GL_QUADS, 10, {1.3f, 1.6f, 10.2f, 2.1f, 9.1f, 10.2f, 2.6f, 9.3f, 12.4f, 11.1f, 21.6f, 12.2f, 20.4f, 21.1f, 13.1f, 20.3f, 2.2f, 20.1f, 5.3f, 14.2f}},
        {GL_QUAD_STRIP, 7, {1.3f, 2.6f, 2.2f, 20.1f, 8.1f, 4.2f, 9.6f, 18.3f, 20.4f, 1.1f, 21.3f, 21.6f, 15.2f, 11.1f}},
        {GL_POLYGON, 6, {6.3f, 1.6f, 17.2f, 2.1f, 21.6f, 11.2f, 16.6f, 20.3f, 5.4f, 21.1f, 1.6f, 10.7f}},
    };
    static GLfloat pos[24];
    static GLfloat col[36];
    int m, i;
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, pos);
    glColorPointer(3, GL_FLOAT, 0, col);
    glPointSize(3.0f);
    for (m = 0; m < 10; m++) {
        float ox = (m % 5) * 24.0f, oy = 48.0f + (m / 5) * 24.0f;
        /* the two skipped vertices, white, in the cell's corners */
        pos[0] = ox + 22.6f; pos[1] = oy + 1.4f;
        pos[2] = ox + 1.2f; pos[3] = oy + 22.7f;
        for (i = 0; i < 6; i++)
            col[i] = 1.0f;
        for (i = 0; i < modes[m].n; i++) {
            float x = ox + modes[m].xy[2 * i], y = oy + modes[m].xy[2 * i + 1];
            float u = x / (float)g_w, v = y / (float)g_h;
            pos[4 + 2 * i] = x;
            pos[5 + 2 * i] = y;
            col[6 + 3 * i] = 0.1f + 0.8f * u;
            col[7 + 3 * i] = 0.9f - 0.8f * v;
            col[8 + 3 * i] = 0.2f + 0.3f * u + 0.3f * v;
        }
        glDrawArrays(modes[m].mode, 2, modes[m].n);
    }
    glPointSize(1.0f);
    glDisableClientState(GL_COLOR_ARRAY);
}

/* Edge flags, block at (120, 48), 72 x 48: cells of 24 x 24. */
static void edge_cells(void)
{
    /* a quad as two triangles; the diagonal edges are flagged false */
    static const GLfloat tri[12] = {2.3f, 2.4f, 21.2f, 2.4f, 21.2f, 20.7f,
                                    21.2f, 20.7f, 2.3f, 20.7f, 2.3f, 2.4f};
    static const GLboolean flags[6] = {GL_TRUE, GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE, GL_FALSE};
    static struct vtx sv[6];
    static const GLfloat poly[10] = {3.3f, 2.4f, 20.2f, 4.4f, 21.2f, 18.7f, 12.3f, 21.7f, 2.3f, 14.6f};
    static const GLboolean pflags[5] = {GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE};
    int i;
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, tri);
    /* edge flag array, stride 0 */
    cell(120.0f, 48.0f);
    glColor3f(1.0f, 1.0f, 0.2f);
    glEdgeFlagPointer(0, flags);
    glEnableClientState(GL_EDGE_FLAG_ARRAY);
    glDrawArrays(GL_TRIANGLES, 0, 6);
    /* disabled: the diagonal is drawn */
    cell(144.0f, 48.0f);
    glDisableClientState(GL_EDGE_FLAG_ARRAY);
    glColor3f(0.2f, 1.0f, 1.0f);
    glDrawArrays(GL_TRIANGLES, 0, 6);
    /* edge flags in a struct: only the bottom and top edges */
    for (i = 0; i < 6; i++) {
        sv[i].pos[0] = tri[2 * i];
        sv[i].pos[1] = tri[2 * i + 1];
        sv[i].pos[2] = 0.0f;
        sv[i].edge = (i == 0 || i == 3) ? GL_TRUE : GL_FALSE;
    }
    cell(168.0f, 48.0f);
    glColor3f(1.0f, 0.3f, 1.0f);
    glVertexPointer(3, GL_FLOAT, sizeof(struct vtx), sv[0].pos);
    glEdgeFlagPointer(sizeof(struct vtx), &sv[0].edge);
    glEnableClientState(GL_EDGE_FLAG_ARRAY);
    glDrawArrays(GL_TRIANGLES, 0, 6);
    /* a polygon with every other edge flagged off */
    cell(120.0f, 72.0f);
    glColor3f(1.0f, 0.6f, 0.2f);
    glVertexPointer(2, GL_FLOAT, 0, poly);
    glEdgeFlagPointer(0, pflags);
    glDrawArrays(GL_POLYGON, 0, 5);
    /* with the edge flag array disabled the current edge flag is used: set
     * false, no edge is drawn */
    glDisableClientState(GL_EDGE_FLAG_ARRAY);
    glEdgeFlag(GL_FALSE);
    cell(144.0f, 72.0f);
    glColor3f(1.0f, 1.0f, 1.0f);
    glDrawArrays(GL_POLYGON, 0, 5);
    glEdgeFlag(GL_TRUE);
    /* filled polygons ignore edge flags */
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glEnableClientState(GL_EDGE_FLAG_ARRAY);
    cell(168.0f, 72.0f);
    glColor3f(0.4f, 0.5f, 1.0f);
    glDrawArrays(GL_POLYGON, 0, 5);
    glDisableClientState(GL_EDGE_FLAG_ARRAY);
    glLoadIdentity();
}

static void log_current(const char *label, GLenum pname, int n, int decimals)
{
    GLfloat v[4];
    int i;
    glGetFloatv(pname, v);
    log_printf("%s:", label);
    for (i = 0; i < n; i++) {
        double x = v[i];
        if (fabs(x) < 0.00005)
            x = 0.0;
        log_printf(" %.*f", decimals, x);
    }
    log_printf("\n");
}

static void array_element_log(void)
{
    static const GLenum ntypes[5] = {GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE};
    static const double nval[5][6] = {
        {0, 0, 0, 100, -50, 127},
        {0, 0, 0, 16384, -8192, 32767},
        {0, 0, 0, 1073741824.0, -536870912.0, 2147483647.0},
        {0, 0, 0, 0.25, -0.5, 0.75},
        {0, 0, 0, 0.25, -0.5, 0.75},
    };
    static const GLenum ttypes[4] = {GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE};
    static const GLenum ctypes[8] = {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT,
                                     GL_INT, GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE};
    static const double cfrac[4] = {1, 0, 0.5, 1};
    char label[128];
    int t, size, i;
    log_printf("== glArrayElement(1) inside glBegin/glEnd (no vertex array)\n");
    glDisableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    for (t = 0; t < 5; t++) {
        glNormalPointer(ntypes[t], 0, fill(2, ntypes[t], nval[t], 6));
        glBegin(GL_POINTS);
        glArrayElement(1);
        glEnd();
        snprintf(label, sizeof label, "normal %s", type_name(ntypes[t]));
        log_current(label, GL_CURRENT_NORMAL, 3, ntypes[t] == GL_BYTE ? 2 : 4);
    }
    glDisableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    for (size = 1; size <= 4; size++) {
        for (t = 0; t < 4; t++) {
            double v[8];
            for (i = 0; i < size; i++) {
                v[i] = 0;
                v[size + i] = (i + 1) * (ttypes[t] == GL_FLOAT || ttypes[t] == GL_DOUBLE ? 1.5 : 3) - 2;
            }
            glTexCoord4f(9, 9, 9, 9);
            glTexCoordPointer(size, ttypes[t], 0, fill(3, ttypes[t], v, 2 * size));
            glBegin(GL_POINTS);
            glArrayElement(1);
            glEnd();
            snprintf(label, sizeof label, "texcoord size %d %s", size, type_name(ttypes[t]));
            log_current(label, GL_CURRENT_TEXTURE_COORDS, 4, 4);
        }
    }
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    for (size = 3; size <= 4; size++) {
        for (t = 0; t < 8; t++) {
            double v[8];
            for (i = 0; i < size; i++) {
                v[i] = 0;
                v[size + i] = scale(ctypes[t], cfrac[i]);
            }
            glColor4f(0.3f, 0.3f, 0.3f, 0.3f);
            glColorPointer(size, ctypes[t], 0, fill(4, ctypes[t], v, 2 * size));
            glBegin(GL_POINTS);
            glArrayElement(1);
            glEnd();
            snprintf(label, sizeof label, "colour size %d %s", size, type_name(ctypes[t]));
            log_current(label, GL_CURRENT_COLOR, 4, 2);
        }
    }
    glDisableClientState(GL_COLOR_ARRAY);
    log_error("glArrayElement");
}

int main(int argc, char **argv)
{
    static const GLfloat pts[4] = {1.3f, 1.4f, 2.3f, 2.4f};
    test_init(argc, argv, 192, 96);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 192.0, 0.0, 96.0, -100.0, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    vertex_cells();
    color_cells();
    stride_cells();
    mode_cells();
    edge_cells();
    log_error("drawing");

    log_printf("== glDrawArrays errors\n");
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, pts);
    glDrawArrays(GL_POINTS, 0, 0);
    log_error("glDrawArrays count 0");
    glDrawArrays(GL_POINTS, 0, -1);
    log_error("glDrawArrays count -1");
    glDrawArrays(GL_FLOAT, 0, 2);
    log_error("glDrawArrays bad mode (GL_FLOAT)");
    glBegin(GL_POINTS);
    glDrawArrays(GL_POINTS, 0, 2);
    glEnd();
    log_error("glDrawArrays inside glBegin/glEnd");
    glDisableClientState(GL_VERTEX_ARRAY);

    array_element_log();
    log_printf("client states enabled at the end: %d %d %d %d %d\n", glIsEnabled(GL_VERTEX_ARRAY),
               glIsEnabled(GL_COLOR_ARRAY), glIsEnabled(GL_NORMAL_ARRAY),
               glIsEnabled(GL_TEXTURE_COORD_ARRAY), glIsEnabled(GL_EDGE_FLAG_ARRAY));
    finish_frame();
    return test_finish();
}
