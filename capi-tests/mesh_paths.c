/* One lit, textured mesh through every geometry path. A 10 x 10-quad height
 * field (121 vertices, 200 triangles; positions, unit normals, texture
 * coordinates, RGBA colours with alpha from 0.47 to 0.98) under two lights
 * (directional; positional with specular), GL_COLOR_MATERIAL
 * (GL_AMBIENT_AND_DIFFUSE), an 8x8 RGBA checker (GL_LINEAR, no mipmaps,
 * GL_MODULATE), depth test, smooth shading, seen in perspective. Sixteen
 * 40x40 panels (bottom row left to right, then the rows above); panels 0-11
 * must all show the same image:
 *  0: immediate mode, glBegin(GL_TRIANGLES) with glNormal3f, glTexCoord2f,
 *     glColor4f, glVertex3f;
 *  1: glDrawArrays(GL_TRIANGLES) of the expanded triangle list from tightly
 *     packed GL_FLOAT arrays;
 *  2: glDrawElements, GL_UNSIGNED_SHORT indices;
 *  3: glDrawElements, GL_UNSIGNED_INT indices;
 *  4: one struct array with a stride: GL_DOUBLE positions, GL_SHORT normals
 *     of length 0.61 (GL_NORMALIZE), GL_SHORT texture coordinates 20 times
 *     too large scaled back by the texture matrix, GL_UNSIGNED_BYTE colours;
 *  5: glInterleavedArrays(GL_T2F_C4F_N3F_V3F) and glDrawArrays;
 *  6: buffer objects: the four arrays at offsets in one GL_ARRAY_BUFFER, the
 *     indices at an offset in a GL_ELEMENT_ARRAY_BUFFER, then both unbound;
 *  7: a display list compiled (GL_COMPILE) from glDrawElements with
 *     GL_UNSIGNED_BYTE indices, called after the arrays are disabled;
 *  8: a display list compiled from the immediate-mode calls;
 *  9: glArrayElement between glBegin and glEnd;
 * 10: glMultiDrawElements, one draw per row of quads (GL_UNSIGNED_INT);
 * 11: glMultiDrawArrays for the lower five rows, glDrawRangeElements
 *     (GL_UNSIGNED_SHORT) per row for the upper five;
 * 12: a second texture (4x4 RGB, GL_MODULATE) on unit 1 with its own
 *     coordinates and linear fog from fog coordinates
 *     (GL_FOG_COORDINATE_SOURCE = GL_FOG_COORDINATE): arrays, unit 1's through
 *     glClientActiveTexture(GL_TEXTURE1), glDrawElements;
 * 13: the same in immediate mode (glMultiTexCoord2fv, glFogCoordf);
 * 14: unlit: primary colours times the checker plus a secondary colour
 *     (glSecondaryColorPointer, GL_COLOR_SUM), fog from a fog coordinate
 *     array, glDrawElements;
 * 15: the same in immediate mode (glSecondaryColor3fv, glFogCoordf).
 * Every vertex is off pixel centres (a perspective view of a mesh with
 * irrational-looking offsets). Fog coordinates stay inside [start, end], so
 * fog computed per vertex or per fragment agrees. The log has the error after
 * every panel, the client states glInterleavedArrays sets, the buffer
 * bindings after unbinding, and the per-unit texture coordinate array
 * enables. */
#define GL_GLEXT_PROTOTYPES
#include "common.h"
#include <GL/glext.h>

#ifndef GL_FOG_COORDINATE_SOURCE
#define GL_FOG_COORDINATE_SOURCE 0x8450
#define GL_FOG_COORDINATE 0x8451
#define GL_FOG_COORDINATE_ARRAY 0x8457
#endif
#ifndef GL_COLOR_SUM
#define GL_COLOR_SUM 0x8458
#endif
#ifndef GL_SECONDARY_COLOR_ARRAY
#define GL_SECONDARY_COLOR_ARRAY 0x845E
#endif

#define N 10
#define NV ((N + 1) * (N + 1))
#define NI (N * N * 6)
#define ROW (N * 6)

static GLfloat pos[NV][3], nrm[NV][3], tex[NV][2], tex1[NV][2], col[NV][4];
static GLfloat sec[NV][3], fogc[NV];
static GLubyte colb[NV][4];
static GLubyte idx8[NI];
static GLushort idx16[NI];
static GLuint idx32[NI];

/* the expanded triangle list (vertex k of the list is vertex idx16[k]) */
static GLfloat xpos[NI][3], xnrm[NI][3], xtex[NI][2], xcol[NI][4];
static GLfloat xinter[NI][12]; /* GL_T2F_C4F_N3F_V3F */

struct mixed {
    GLdouble p[3];
    GLshort n[3];
    GLshort t[2];
    GLubyte c[4];
};
static struct mixed mixed[NV];

static GLuint textures[2];

static void build(void)
{
    int i, j, k, m;
    for (j = 0; j <= N; j++) {
        for (i = 0; i <= N; i++) {
            int v = j * (N + 1) + i;
            float x = -1.0f + 2.0f * i / N + 0.0137f, y = -1.0f + 2.0f * j / N + 0.0071f;
            float z = 0.3f * sinf(2.1f * x + 0.3f) * cosf(1.7f * y);
            float dzdx = 0.3f * 2.1f * cosf(2.1f * x + 0.3f) * cosf(1.7f * y);
            float dzdy = -0.3f * 1.7f * sinf(2.1f * x + 0.3f) * sinf(1.7f * y);
            float s = 1.0f / sqrtf(dzdx * dzdx + dzdy * dzdy + 1.0f);
            pos[v][0] = x;
            pos[v][1] = y;
            pos[v][2] = z;
            nrm[v][0] = -dzdx * s;
            nrm[v][1] = -dzdy * s;
            nrm[v][2] = s;
            tex[v][0] = 0.15f * (float)i;
            tex[v][1] = 0.15f * (float)j;
            tex1[v][0] = 0.05f + 0.45f * (x + 1.0f) + 0.2f * y;
            tex1[v][1] = 0.1f + 0.35f * (y + 1.0f);
            colb[v][0] = (GLubyte)(60 + 19 * i);
            colb[v][1] = (GLubyte)(230 - 12 * j);
            colb[v][2] = (GLubyte)(90 + 8 * i + 7 * j);
            colb[v][3] = (GLubyte)(160 + 9 * j - 4 * i);
            for (m = 0; m < 4; m++)
                col[v][m] = (float)colb[v][m] / 255.0f;
            sec[v][0] = 0.15f * (x + 1.0f);
            sec[v][1] = 0.08f;
            sec[v][2] = 0.2f * (y + 1.0f);
            fogc[v] = 0.6f + 0.8f * (x + 1.0f) + 0.1f * (y + 1.0f);
            mixed[v].p[0] = x;
            mixed[v].p[1] = y;
            mixed[v].p[2] = z;
            for (m = 0; m < 3; m++)
                mixed[v].n[m] = (GLshort)(20000.0f * nrm[v][m]);
            mixed[v].t[0] = (GLshort)(3 * i);
            mixed[v].t[1] = (GLshort)(3 * j);
            memcpy(mixed[v].c, colb[v], 4);
        }
    }
    k = 0;
    for (j = 0; j < N; j++) {
        for (i = 0; i < N; i++) {
            int a = j * (N + 1) + i, b = a + 1, c = a + N + 1, d = c + 1;
            int t[6];
            t[0] = a;
            t[1] = b;
            t[2] = d;
            t[3] = a;
            t[4] = d;
            t[5] = c;
            for (m = 0; m < 6; m++) {
                idx8[k + m] = (GLubyte)t[m];
                idx16[k + m] = (GLushort)t[m];
                idx32[k + m] = (GLuint)t[m];
            }
            k += 6;
        }
    }
    for (k = 0; k < NI; k++) {
        int v = idx16[k];
        memcpy(xpos[k], pos[v], sizeof pos[v]);
        memcpy(xnrm[k], nrm[v], sizeof nrm[v]);
        memcpy(xtex[k], tex[v], sizeof tex[v]);
        memcpy(xcol[k], col[v], sizeof col[v]);
        memcpy(xinter[k], tex[v], 2 * sizeof(GLfloat));
        memcpy(xinter[k] + 2, col[v], 4 * sizeof(GLfloat));
        memcpy(xinter[k] + 6, nrm[v], 3 * sizeof(GLfloat));
        memcpy(xinter[k] + 9, pos[v], 3 * sizeof(GLfloat));
    }
}

static void make_textures(void)
{
    GLubyte px[8 * 8 * 4];
    int x, y;
    glGenTextures(2, textures);
    /* 0: a checker of 2x2-texel cells, cream and blue-grey (alpha 230) */
    for (y = 0; y < 8; y++)
        for (x = 0; x < 8; x++) {
            GLubyte *p = px + (y * 8 + x) * 4;
            int dark = ((x / 2) + (y / 2)) & 1;
            p[0] = (GLubyte)(dark ? 140 : 255);
            p[1] = (GLubyte)(dark ? 165 : 245);
            p[2] = (GLubyte)(dark ? 205 : 225);
            p[3] = (GLubyte)(dark ? 230 : 255);
        }
    glBindTexture(GL_TEXTURE_2D, textures[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    /* 1: soft stripes, RGB */
    for (y = 0; y < 4; y++)
        for (x = 0; x < 4; x++) {
            GLubyte *p = px + (y * 4 + x) * 3;
            int b = (x + y) & 3;
            p[0] = (GLubyte)(255 - 45 * b);
            p[1] = (GLubyte)(150 + 35 * b);
            p[2] = (GLubyte)(120 + 45 * ((x + 2 * y) & 3));
        }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glBindTexture(GL_TEXTURE_2D, textures[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, px);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glBindTexture(GL_TEXTURE_2D, textures[0]);
}

static void panel(int p)
{
    glViewport((p % 4) * 40, (p / 4) * 40, 40, 40);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(38.0, 1.0, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(-0.1237f, 0.1613f, -4.05f);
    glRotatef(-35.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(17.0f, 0.0f, 0.0f, 1.0f);
}

static void panel_done(int p)
{
    char label[64];
    snprintf(label, sizeof label, "panel %d", p);
    log_error(label);
}

/* float arrays of the 121 vertices on unit 0 */
static void float_arrays(void)
{
    glVertexPointer(3, GL_FLOAT, 0, pos);
    glNormalPointer(GL_FLOAT, 0, nrm);
    glTexCoordPointer(2, GL_FLOAT, 0, tex);
    glColorPointer(4, GL_FLOAT, 0, col);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
}

static void arrays_off(void)
{
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_SECONDARY_COLOR_ARRAY);
    glDisableClientState(GL_FOG_COORDINATE_ARRAY);
    glClientActiveTexture(GL_TEXTURE1);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glClientActiveTexture(GL_TEXTURE0);
}

static void immediate(void)
{
    int k;
    glBegin(GL_TRIANGLES);
    for (k = 0; k < NI; k++) {
        int v = idx16[k];
        glNormal3f(nrm[v][0], nrm[v][1], nrm[v][2]);
        glTexCoord2f(tex[v][0], tex[v][1]);
        glColor4f(col[v][0], col[v][1], col[v][2], col[v][3]);
        glVertex3f(pos[v][0], pos[v][1], pos[v][2]);
    }
    glEnd();
}

/* units: also unit 1's coordinates; lit: normals, else secondary colours;
 * fog coordinates always */
static void immediate_extra(int units, int lit)
{
    int k;
    glBegin(GL_TRIANGLES);
    for (k = 0; k < NI; k++) {
        int v = idx16[k];
        if (lit)
            glNormal3fv(nrm[v]);
        else
            glSecondaryColor3fv(sec[v]);
        glMultiTexCoord2fv(GL_TEXTURE0, tex[v]);
        if (units > 1)
            glMultiTexCoord2fv(GL_TEXTURE1, tex1[v]);
        glFogCoordf(fogc[v]);
        glColor4fv(col[v]);
        glVertex3fv(pos[v]);
    }
    glEnd();
}

static void log_enabled(const char *label, GLenum cap)
{
    log_printf("%s: %d\n", label, glIsEnabled(cap));
}

int main(int argc, char **argv)
{
    GLfloat v[4];
    GLuint list_elements, list_immediate, buffers[2];
    GLint first[N], got;
    GLsizei count[N];
    const GLvoid *offsets[N];
    int j;

    test_init(argc, argv, 160, 160);
    build();
    make_textures();
    glClearColor(0.08f, 0.08f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);

    /* the lights, in eye coordinates */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    v[0] = -0.4f; v[1] = 0.5f; v[2] = 1.0f; v[3] = 0.0f;
    glLightfv(GL_LIGHT0, GL_POSITION, v);
    v[0] = 0.65f; v[1] = 0.65f; v[2] = 0.65f; v[3] = 1.0f;
    glLightfv(GL_LIGHT0, GL_DIFFUSE, v);
    v[0] = 0.0f; v[1] = 0.0f; v[2] = 0.0f; v[3] = 1.0f;
    glLightfv(GL_LIGHT0, GL_SPECULAR, v);
    v[0] = 1.1f; v[1] = 1.3f; v[2] = -1.6f; v[3] = 1.0f;
    glLightfv(GL_LIGHT1, GL_POSITION, v);
    v[0] = 0.45f; v[1] = 0.4f; v[2] = 0.3f; v[3] = 1.0f;
    glLightfv(GL_LIGHT1, GL_DIFFUSE, v);
    v[0] = 0.9f; v[1] = 0.9f; v[2] = 0.8f; v[3] = 1.0f;
    glLightfv(GL_LIGHT1, GL_SPECULAR, v);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.15f);
    v[0] = 0.6f; v[1] = 0.6f; v[2] = 0.6f; v[3] = 1.0f;
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, v);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 24.0f);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);

    /* 0: immediate mode */
    panel(0);
    immediate();
    panel_done(0);

    /* 1: glDrawArrays of the expanded list, float arrays */
    panel(1);
    glVertexPointer(3, GL_FLOAT, 0, xpos);
    glNormalPointer(GL_FLOAT, 0, xnrm);
    glTexCoordPointer(2, GL_FLOAT, 0, xtex);
    glColorPointer(4, GL_FLOAT, 0, xcol);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glDrawArrays(GL_TRIANGLES, 0, NI);
    panel_done(1);

    /* 2, 3: glDrawElements with unsigned short and unsigned int indices */
    panel(2);
    float_arrays();
    glDrawElements(GL_TRIANGLES, NI, GL_UNSIGNED_SHORT, idx16);
    panel_done(2);
    panel(3);
    glDrawElements(GL_TRIANGLES, NI, GL_UNSIGNED_INT, idx32);
    panel_done(3);

    /* 4: doubles, shorts and bytes in one struct array */
    panel(4);
    glEnable(GL_NORMALIZE);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glScalef(0.05f, 0.05f, 1.0f);
    glMatrixMode(GL_MODELVIEW);
    glVertexPointer(3, GL_DOUBLE, sizeof(struct mixed), mixed[0].p);
    glNormalPointer(GL_SHORT, sizeof(struct mixed), mixed[0].n);
    glTexCoordPointer(2, GL_SHORT, sizeof(struct mixed), mixed[0].t);
    glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(struct mixed), mixed[0].c);
    glDrawElements(GL_TRIANGLES, NI, GL_UNSIGNED_SHORT, idx16);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glDisable(GL_NORMALIZE);
    panel_done(4);

    /* 5: glInterleavedArrays */
    panel(5);
    arrays_off();
    glInterleavedArrays(GL_T2F_C4F_N3F_V3F, 0, xinter);
    log_enabled("after glInterleavedArrays(GL_T2F_C4F_N3F_V3F): GL_VERTEX_ARRAY", GL_VERTEX_ARRAY);
    log_enabled("after glInterleavedArrays(GL_T2F_C4F_N3F_V3F): GL_NORMAL_ARRAY", GL_NORMAL_ARRAY);
    log_enabled("after glInterleavedArrays(GL_T2F_C4F_N3F_V3F): GL_COLOR_ARRAY", GL_COLOR_ARRAY);
    log_enabled("after glInterleavedArrays(GL_T2F_C4F_N3F_V3F): GL_TEXTURE_COORD_ARRAY", GL_TEXTURE_COORD_ARRAY);
    log_enabled("after glInterleavedArrays(GL_T2F_C4F_N3F_V3F): GL_EDGE_FLAG_ARRAY", GL_EDGE_FLAG_ARRAY);
    log_enabled("after glInterleavedArrays(GL_T2F_C4F_N3F_V3F): GL_INDEX_ARRAY", GL_INDEX_ARRAY);
    glGetIntegerv(GL_VERTEX_ARRAY_STRIDE, &got);
    log_printf("GL_VERTEX_ARRAY_STRIDE: %d\n", got);
    glDrawArrays(GL_TRIANGLES, 0, NI);
    panel_done(5);

    /* 6: buffer objects */
    panel(6);
    arrays_off();
    glGenBuffers(2, buffers);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    glBufferData(GL_ARRAY_BUFFER, 64 + sizeof pos + sizeof nrm + sizeof tex + sizeof col, NULL, GL_STATIC_DRAW);
    glBufferSubData(GL_ARRAY_BUFFER, 64, sizeof pos, pos);
    glBufferSubData(GL_ARRAY_BUFFER, 64 + sizeof pos, sizeof nrm, nrm);
    glBufferSubData(GL_ARRAY_BUFFER, 64 + sizeof pos + sizeof nrm, sizeof tex, tex);
    glBufferSubData(GL_ARRAY_BUFFER, 64 + sizeof pos + sizeof nrm + sizeof tex, sizeof col, col);
    glVertexPointer(3, GL_FLOAT, 0, (const GLvoid *)(size_t)64);
    glNormalPointer(GL_FLOAT, 0, (const GLvoid *)(size_t)(64 + sizeof pos));
    glTexCoordPointer(2, GL_FLOAT, 0, (const GLvoid *)(size_t)(64 + sizeof pos + sizeof nrm));
    glColorPointer(4, GL_FLOAT, 0, (const GLvoid *)(size_t)(64 + sizeof pos + sizeof nrm + sizeof tex));
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, 8 + sizeof idx16, NULL, GL_STATIC_DRAW);
    glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 8, sizeof idx16, idx16);
    glDrawElements(GL_TRIANGLES, NI, GL_UNSIGNED_SHORT, (const GLvoid *)(size_t)8);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &got);
    log_printf("GL_ARRAY_BUFFER_BINDING after unbinding: %d\n", got);
    glGetIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, &got);
    log_printf("GL_ELEMENT_ARRAY_BUFFER_BINDING after unbinding: %d\n", got);
    glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &got);
    log_printf("GL_VERTEX_ARRAY_BUFFER_BINDING after unbinding is the buffer: %d\n", (GLuint)got == buffers[0]);
    glGetIntegerv(GL_COLOR_ARRAY_BUFFER_BINDING, &got);
    log_printf("GL_COLOR_ARRAY_BUFFER_BINDING after unbinding is the buffer: %d\n", (GLuint)got == buffers[0]);
    panel_done(6);

    /* 7: a display list of glDrawElements (unsigned byte indices), called
     * with the arrays disabled: the list holds the vertices */
    panel(7);
    float_arrays();
    list_elements = glGenLists(2);
    list_immediate = list_elements + 1;
    glNewList(list_elements, GL_COMPILE);
    glDrawElements(GL_TRIANGLES, NI, GL_UNSIGNED_BYTE, idx8);
    glEndList();
    arrays_off();
    log_enabled("GL_VERTEX_ARRAY when the list is called", GL_VERTEX_ARRAY);
    glCallList(list_elements);
    panel_done(7);

    /* 8: a display list of the immediate-mode calls */
    panel(8);
    glNewList(list_immediate, GL_COMPILE);
    immediate();
    glEndList();
    glCallList(list_immediate);
    panel_done(8);

    /* 9: glArrayElement */
    panel(9);
    float_arrays();
    glBegin(GL_TRIANGLES);
    for (j = 0; j < NI; j++)
        glArrayElement(idx16[j]);
    glEnd();
    panel_done(9);

    /* 10: glMultiDrawElements, one row per draw */
    panel(10);
    for (j = 0; j < N; j++) {
        count[j] = ROW;
        offsets[j] = idx32 + j * ROW;
    }
    glMultiDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, offsets, N);
    panel_done(10);

    /* 11: glMultiDrawArrays of the lower rows (expanded list),
     * glDrawRangeElements of each upper row */
    panel(11);
    glVertexPointer(3, GL_FLOAT, 0, xpos);
    glNormalPointer(GL_FLOAT, 0, xnrm);
    glTexCoordPointer(2, GL_FLOAT, 0, xtex);
    glColorPointer(4, GL_FLOAT, 0, xcol);
    for (j = 0; j < N / 2; j++) {
        first[j] = j * ROW;
        count[j] = ROW;
    }
    glMultiDrawArrays(GL_TRIANGLES, first, count, N / 2);
    float_arrays();
    for (j = N / 2; j < N; j++)
        glDrawRangeElements(GL_TRIANGLES, (GLuint)(j * (N + 1)), (GLuint)((j + 2) * (N + 1) - 1), ROW,
                            GL_UNSIGNED_SHORT, idx16 + j * ROW);
    panel_done(11);

    /* 12, 13: a second texture unit and fog coordinates */
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0.0f);
    glFogf(GL_FOG_END, 4.0f);
    v[0] = 0.55f; v[1] = 0.6f; v[2] = 0.75f; v[3] = 1.0f;
    glFogfv(GL_FOG_COLOR, v);
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, textures[1]);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glActiveTexture(GL_TEXTURE0);

    panel(12);
    float_arrays();
    glClientActiveTexture(GL_TEXTURE1);
    glTexCoordPointer(2, GL_FLOAT, 0, tex1);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glClientActiveTexture(GL_TEXTURE0);
    glFogCoordPointer(GL_FLOAT, 0, fogc);
    glEnableClientState(GL_FOG_COORDINATE_ARRAY);
    glDrawElements(GL_TRIANGLES, NI, GL_UNSIGNED_SHORT, idx16);
    glClientActiveTexture(GL_TEXTURE1);
    log_enabled("unit 1 GL_TEXTURE_COORD_ARRAY", GL_TEXTURE_COORD_ARRAY);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glClientActiveTexture(GL_TEXTURE0);
    log_enabled("unit 0 GL_TEXTURE_COORD_ARRAY", GL_TEXTURE_COORD_ARRAY);
    log_enabled("GL_FOG_COORDINATE_ARRAY", GL_FOG_COORDINATE_ARRAY);
    glGetIntegerv(GL_CLIENT_ACTIVE_TEXTURE, &got);
    log_printf("GL_CLIENT_ACTIVE_TEXTURE: 0x%x\n", (unsigned)got);
    panel_done(12);

    panel(13);
    arrays_off();
    immediate_extra(2, 1);
    panel_done(13);

    glActiveTexture(GL_TEXTURE1);
    glDisable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);

    /* 14, 15: unlit, secondary colour and fog coordinates */
    glDisable(GL_LIGHTING);
    glEnable(GL_COLOR_SUM);
    panel(14);
    float_arrays();
    glDisableClientState(GL_NORMAL_ARRAY);
    glSecondaryColorPointer(3, GL_FLOAT, 0, sec);
    glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
    glFogCoordPointer(GL_FLOAT, 0, fogc);
    glEnableClientState(GL_FOG_COORDINATE_ARRAY);
    glDrawElements(GL_TRIANGLES, NI, GL_UNSIGNED_SHORT, idx16);
    log_enabled("GL_SECONDARY_COLOR_ARRAY", GL_SECONDARY_COLOR_ARRAY);
    panel_done(14);

    panel(15);
    arrays_off();
    immediate_extra(1, 0);
    panel_done(15);

    glDisable(GL_COLOR_SUM);
    glDisable(GL_FOG);
    log_enabled("GL_VERTEX_ARRAY at the end", GL_VERTEX_ARRAY);
    log_error("end");
    finish_frame();
    return test_finish();
}
