/*
 * mesh_viewer.c: a generated mesh drawn from buffer objects.
 *
 * A trefoil-knot tube (a circle swept along the knot, 360 x 24 vertices)
 * is generated once: positions and normals interleaved in one array, and
 * the triangles' indices. Both go into buffer objects (glBufferData,
 * GL_STATIC_DRAW): the vertex data into a GL_ARRAY_BUFFER, whose offsets
 * glVertexPointer / glNormalPointer take instead of addresses, the indices
 * into a GL_ELEMENT_ARRAY_BUFFER, which glDrawElements reads from offset 0.
 * The mesh is then drawn from three viewpoints: smooth lit, flat lit, and
 * close up as a wireframe (glPolygonMode GL_LINE) from the same buffers.
 *
 *   ./mesh_viewer [out.png]
 */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "png_write.h"

#define W 600
#define H 220
#define NU 360 /* along the knot */
#define NV 24  /* around the tube */

/* The trefoil knot and its derivative at t. */
static void knot(float t, float p[3], float d[3])
{
    p[0] = sinf(t) + 2.0f * sinf(2.0f * t);
    p[1] = cosf(t) - 2.0f * cosf(2.0f * t);
    p[2] = -sinf(3.0f * t);
    d[0] = cosf(t) + 4.0f * cosf(2.0f * t);
    d[1] = -sinf(t) + 4.0f * sinf(2.0f * t);
    d[2] = -3.0f * cosf(3.0f * t);
}

static void normalize(float v[3])
{
    float l = sqrtf(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (l > 0) {
        v[0] /= l;
        v[1] /= l;
        v[2] /= l;
    }
}

static void cross(const float a[3], const float b[3], float c[3])
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

/* Fills vtx (NU * NV * 6 floats: normal, position) and idx (NU * NV * 6). */
static void build(float *vtx, GLuint *idx)
{
    const float pi2 = 6.2831853f, r = 0.45f;
    int i, j, k = 0;
    for (i = 0; i < NU; i++) {
        float t = pi2 * (float)i / NU, p[3], d[3], n[3], b[3], up[3] = {0, 0, 1};
        knot(t, p, d);
        normalize(d);
        cross(d, up, b); /* a frame around the tangent */
        normalize(b);
        cross(b, d, n);
        for (j = 0; j < NV; j++) {
            float a = pi2 * (float)j / NV, *v = vtx + 6 * (i * NV + j);
            int c;
            for (c = 0; c < 3; c++) {
                v[c] = cosf(a) * n[c] + sinf(a) * b[c];
                v[3 + c] = p[c] + r * v[c];
            }
        }
    }
    for (i = 0; i < NU; i++)
        for (j = 0; j < NV; j++) {
            GLuint a = i * NV + j, bq = ((i + 1) % NU) * NV + j;
            GLuint c = ((i + 1) % NU) * NV + (j + 1) % NV, d = i * NV + (j + 1) % NV;
            idx[k++] = a, idx[k++] = d, idx[k++] = c;
            idx[k++] = a, idx[k++] = c, idx[k++] = bq;
        }
}

static void view(int x, float spin, float dist)
{
    glViewport(x, 0, W / 3, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)(W / 3) / H, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0, 0, dist, 0, 0, 0, 0, 1, 0);
    glRotatef(spin, 0.3f, 1, 0);
}

int main(int argc, char **argv)
{
    const char *out = argc > 1 ? argv[1] : "mesh_viewer.png";
    static unsigned char framebuffer[W * H * 4];
    static unsigned char pixels[W * H * 4];
    const float light[4] = {1, 2, 3, 0}, mat[4] = {0.3f, 0.7f, 0.6f, 1}, white[4] = {1, 1, 1, 1};
    float *vtx = malloc(sizeof(float) * 6 * NU * NV);
    GLuint *idx = malloc(sizeof(GLuint) * 6 * NU * NV);
    GLuint bufs[2];

    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!vtx || !idx || !ctx || !OSMesaMakeCurrent(ctx, framebuffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "mesh_viewer: cannot create an OSMesa context\n");
        return 1;
    }
    build(vtx, idx);

    /* The mesh goes into two buffer objects; the client copies can go. */
    glGenBuffers(2, bufs);
    glBindBuffer(GL_ARRAY_BUFFER, bufs[0]);
    glBufferData(GL_ARRAY_BUFFER, sizeof(float) * 6 * NU * NV, vtx, GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, bufs[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof(GLuint) * 6 * NU * NV, idx, GL_STATIC_DRAW);
    free(vtx);
    free(idx);
    /* Offsets into the bound GL_ARRAY_BUFFER: normal at 0, position at 12 bytes. */
    glNormalPointer(GL_FLOAT, 6 * sizeof(float), (const GLvoid *)0);
    glVertexPointer(3, GL_FLOAT, 6 * sizeof(float), (const GLvoid *)(3 * sizeof(float)));
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_VERTEX_ARRAY);

    glClearColor(0.1f, 0.1f, 0.13f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, mat);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 50);

    view(0, 0, 10);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glDrawElements(GL_TRIANGLES, 6 * NU * NV, GL_UNSIGNED_INT, (const GLvoid *)0);

    view(W / 3, 60, 10);
    glShadeModel(GL_FLAT);
    glDrawElements(GL_TRIANGLES, 6 * NU * NV, GL_UNSIGNED_INT, (const GLvoid *)0);
    glShadeModel(GL_SMOOTH);

    view(2 * W / 3, 120, 5.5f); /* closer: a piece of the tube */
    glDisable(GL_LIGHTING);
    glDisable(GL_CULL_FACE);
    glColor3f(0.5f, 0.8f, 0.75f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glDrawElements(GL_TRIANGLES, 6 * NU * NV, GL_UNSIGNED_INT, (const GLvoid *)0);

    glFinish();
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    glDeleteBuffers(2, bufs);
    OSMesaDestroyContext(ctx);
    return png_write_rgba(out, W, H, pixels, 1) == 0 ? 0 : 1;
}
