/*
 * shadow_volume.c: stencil shadow volumes, z-pass and z-fail.
 *
 * The shadow volume of an occluder is the region of space it hides from
 * the light: bounded by the occluder's light-facing triangles (the near
 * cap), by its silhouette edges (edges between a light-facing and a
 * light-averted triangle) extruded away from the light (the sides), and by
 * a far cap closing it. Extruding "to infinity" is a homogeneous point
 * with w = 0: vertex v, seen from the point light L, goes to (v - L, 0).
 *
 * A point the camera sees is in shadow when it lies inside a volume. The
 * stencil buffer counts, per pixel, the volume faces along the view ray:
 *   pass 1  the scene with ambient light only (fills the depth buffer);
 *   pass 2  the volumes, with colour and depth writes off, only changing
 *           the stencil buffer (two-sided stencil: front and back faces get
 *           different operations in one pass; without it, two passes with
 *           glCullFace):
 *     z-pass  front faces INCR, back faces DECR where the depth test PASSES
 *             (faces in front of the visible point: entered - left);
 *     z-fail  back faces INCR, front faces DECR where the depth test FAILS
 *             (faces behind the visible point: "Carmack's reverse"); this
 *             needs closed volumes, so near and far caps are drawn too;
 *   pass 3  the scene again with the light on, only where stencil == 0
 *           (glDepthFunc(GL_LEQUAL) so it replaces pass 1's pixels).
 * Counting uses GL_INCR_WRAP / GL_DECR_WRAP: in one pass the faces come in
 * any order, and a count that goes below 0 for a while must come back.
 *
 * Z-pass counts what lies between the eye and the surface, so it goes
 * wrong when the camera itself is inside a volume: the entry face is
 * behind the eye (clipped by the near plane), every count is off by one
 * and the shadow of that occluder comes out inverted. Z-fail counts from
 * the other end, "infinity", and that end must be seen: the projection has
 * its far plane at infinity (the slides' matrix, f -> oo), and GL_DEPTH_CLAMP
 * keeps the far cap at w = 0 from being clipped by rounding (its depth is
 * exactly the far plane's; swgl and Mesa happen to keep it without the
 * clamp here, so the picture is the same without it, but the clamp is what
 * makes the method robust - and with it a finite far plane would do too).
 *
 * Four panels: columns z-pass | z-fail, rows: camera outside the volumes
 * (top; both correct), camera under the floating slab, inside its shadow
 * volume (bottom; z-pass inverts the slab's shadow, z-fail is right).
 * The jagged line across the sphere is the usual shadow-volume terminator:
 * the shadow starts at the silhouette edges of the mesh, while per-vertex
 * lighting with smooth normals fades out elsewhere.
 *
 *   ./shadow_volume [out.png [separate|ext|culled]]   (forces a method)
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "png_write.h"

#define PW 360 /* one panel */
#define PH 270
#define W (2 * PW)
#define H (2 * PH)

static const GLfloat light_pos[4] = {0.5f, 7.0f, -0.5f, 1.0f};

/* ---- The occluders: one closed triangle mesh with shared vertices. ---- */
#define MAXV 1024
#define MAXT 1024
static float vert[MAXV][3];
static int tri[MAXT][3];       /* counter-clockwise seen from outside */
static float nrm[MAXT][3][3];  /* a normal per triangle corner, for lighting */
static float rgb[MAXT][3];     /* a colour per triangle */
static int adj[MAXT][3];       /* the triangle across edge (tri[t][e], tri[t][e+1]) */
static int nv, nt;
static float colour[3];        /* of the triangles added next */

/* A vertex: an existing one at the same place (so that triangles share
 * their edges' vertices, which find_adjacency needs), or a new one. */
static int add_vertex(const float p[3])
{
    for (int i = 0; i < nv; i++)
        if (fabsf(vert[i][0] - p[0]) < 1e-5f && fabsf(vert[i][1] - p[1]) < 1e-5f && fabsf(vert[i][2] - p[2]) < 1e-5f)
            return i;
    memcpy(vert[nv], p, sizeof vert[nv]);
    return nv++;
}

static void add_tri(const float *a, const float *b, const float *c, const float *na, const float *nb, const float *nc)
{
    tri[nt][0] = add_vertex(a), tri[nt][1] = add_vertex(b), tri[nt][2] = add_vertex(c);
    memcpy(nrm[nt][0], na, 12), memcpy(nrm[nt][1], nb, 12), memcpy(nrm[nt][2], nc, 12);
    memcpy(rgb[nt++], colour, 12);
}

/* (b - a) x (c - a): the normal of the plane of a counter-clockwise triangle. */
static void plane_normal(const float *a, const float *b, const float *c, float n[3])
{
    float u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    n[0] = u[1] * v[2] - u[2] * v[1], n[1] = u[2] * v[0] - u[0] * v[2], n[2] = u[0] * v[1] - u[1] * v[0];
}

/* A box with half sizes (hx, hy, hz) at c, turned by `deg` about the y axis. */
static void make_box(float cx, float cy, float cz, float hx, float hy, float hz, float deg)
{
    static const int face[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
    float p[8][3], n[3], cs = cosf(deg * 0.0174533f), sn = sinf(deg * 0.0174533f);
    for (int i = 0; i < 8; i++) { /* corner i: bit 2 = +x, bit 1 = +y, bit 0 = +z */
        float x = (i & 4) ? hx : -hx, y = (i & 2) ? hy : -hy, z = (i & 1) ? hz : -hz;
        p[i][0] = cx + cs * x + sn * z, p[i][1] = cy + y, p[i][2] = cz - sn * x + cs * z;
    }
    for (int f = 0; f < 6; f++) { /* two triangles per face, flat normals (GL_NORMALIZE scales them) */
        plane_normal(p[face[f][0]], p[face[f][1]], p[face[f][2]], n);
        add_tri(p[face[f][0]], p[face[f][1]], p[face[f][2]], n, n, n);
        add_tri(p[face[f][0]], p[face[f][2]], p[face[f][3]], n, n, n);
    }
}

/* A sphere: an icosahedron's triangle subdivided `depth` times onto the sphere. */
static void sphere_tri(const float c[3], float r, const float *a, const float *b, const float *d, int depth)
{
    if (depth == 0) {
        float pa[3], pb[3], pd[3];
        for (int k = 0; k < 3; k++)
            pa[k] = c[k] + r * a[k], pb[k] = c[k] + r * b[k], pd[k] = c[k] + r * d[k];
        add_tri(pa, pb, pd, a, b, d);
        return;
    }
    float m[3][3];
    for (int k = 0; k < 3; k++)
        m[0][k] = a[k] + b[k], m[1][k] = b[k] + d[k], m[2][k] = d[k] + a[k];
    for (int i = 0; i < 3; i++) {
        float l = sqrtf(m[i][0] * m[i][0] + m[i][1] * m[i][1] + m[i][2] * m[i][2]);
        m[i][0] /= l, m[i][1] /= l, m[i][2] /= l;
    }
    sphere_tri(c, r, a, m[0], m[2], depth - 1);
    sphere_tri(c, r, m[0], b, m[1], depth - 1);
    sphere_tri(c, r, m[2], m[1], d, depth - 1);
    sphere_tri(c, r, m[0], m[1], m[2], depth - 1);
}

static void make_sphere(float cx, float cy, float cz, float r)
{
    static const int f[20][3] = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
                                 {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
    const float t = 1.618034f, s = 1.0f / sqrtf(1.0f + t * t), u = t * s, c[3] = {cx, cy, cz};
    const float v[12][3] = {{-s, u, 0}, {s, u, 0}, {-s, -u, 0}, {s, -u, 0}, {0, -s, u}, {0, s, u},
                            {0, -s, -u}, {0, s, -u}, {u, 0, -s}, {u, 0, s}, {-u, 0, -s}, {-u, 0, s}};
    for (int i = 0; i < 20; i++)
        sphere_tri(c, r, v[f[i][0]], v[f[i][1]], v[f[i][2]], 2);
}

/* Edge e of t runs from tri[t][e] to tri[t][(e+1)%3]; its neighbour runs the other way. */
static void find_adjacency(void)
{
    for (int t = 0; t < nt; t++)
        for (int e = 0; e < 3; e++) {
            int a = tri[t][e], b = tri[t][(e + 1) % 3];
            adj[t][e] = -1;
            for (int u = 0; u < nt && adj[t][e] < 0; u++)
                for (int k = 0; k < 3; k++)
                    if (tri[u][k] == b && tri[u][(k + 1) % 3] == a)
                        adj[t][e] = u;
        }
}

/* Does triangle t face the light? (its plane's normal towards L) */
static int faces_light(int t)
{
    const float *a = vert[tri[t][0]];
    float n[3];
    plane_normal(a, vert[tri[t][1]], vert[tri[t][2]], n);
    return n[0] * (light_pos[0] - a[0]) + n[1] * (light_pos[1] - a[1]) + n[2] * (light_pos[2] - a[2]) > 0.0f;
}

/* v extruded to infinity away from the light: the direction v - L, w = 0. */
static void vertex_at_infinity(int i)
{
    glVertex4f(vert[i][0] - light_pos[0], vert[i][1] - light_pos[1], vert[i][2] - light_pos[2], 0.0f);
}

/* The shadow volume: sides on the silhouette edges, and with caps the
 * light-facing triangles (near cap) and the averted ones at infinity (far cap). */
static void shadow_volumes(int caps)
{
    glBegin(GL_TRIANGLES);
    for (int t = 0; t < nt; t++) {
        int lit = faces_light(t);
        if (caps && lit)
            for (int k = 0; k < 3; k++) glVertex3fv(vert[tri[t][k]]);
        if (caps && !lit)
            for (int k = 0; k < 3; k++) vertex_at_infinity(tri[t][k]);
        if (!lit)
            continue;
        for (int e = 0; e < 3; e++) {
            int a = tri[t][e], b = tri[t][(e + 1) % 3];
            if (adj[t][e] >= 0 && faces_light(adj[t][e]))
                continue; /* not a silhouette edge */
            /* The quad b, a, a_inf, b_inf faces out of the volume. */
            glVertex3fv(vert[b]), glVertex3fv(vert[a]), vertex_at_infinity(a);
            glVertex3fv(vert[b]), vertex_at_infinity(a), vertex_at_infinity(b);
        }
    }
    glEnd();
}

static void scene(void)
{
    glNormal3f(0.0f, 1.0f, 0.0f); /* the floor, a fine grid for per-vertex lighting */
    glColor3f(0.75f, 0.75f, 0.7f);
    for (int j = 0; j < 24; j++) {
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= 24; i++) {
            glVertex3f(-6.0f + 0.5f * i, 0.0f, -6.0f + 0.5f * (j + 1));
            glVertex3f(-6.0f + 0.5f * i, 0.0f, -6.0f + 0.5f * j);
        }
        glEnd();
    }
    glBegin(GL_TRIANGLES); /* the occluders */
    for (int t = 0; t < nt; t++) {
        glColor3fv(rgb[t]);
        for (int k = 0; k < 3; k++) glNormal3fv(nrm[t][k]), glVertex3fv(vert[tri[t][k]]);
    }
    glEnd();
}

/* ---- Two-sided stencil, looked up at run time. ---- */
enum { SEPARATE, EXT, CULLED };
static int method;
static PFNGLSTENCILOPSEPARATEPROC stencil_op_separate;
static PFNGLACTIVESTENCILFACEEXTPROC active_stencil_face;

/* Draw the volumes with `front` ops for front faces and `back` ops for back faces. */
static void count_volumes(const GLenum front[3], const GLenum back[3], int caps)
{
    if (method == SEPARATE) { /* GL 2.0 */
        stencil_op_separate(GL_FRONT, front[0], front[1], front[2]);
        stencil_op_separate(GL_BACK, back[0], back[1], back[2]);
        shadow_volumes(caps);
    } else if (method == EXT) { /* EXT_stencil_two_side */
        glEnable(GL_STENCIL_TEST_TWO_SIDE_EXT);
        active_stencil_face(GL_BACK);
        glStencilFunc(GL_ALWAYS, 0, 0xff);
        glStencilOp(back[0], back[1], back[2]);
        active_stencil_face(GL_FRONT);
        glStencilFunc(GL_ALWAYS, 0, 0xff);
        glStencilOp(front[0], front[1], front[2]);
        shadow_volumes(caps);
        glDisable(GL_STENCIL_TEST_TWO_SIDE_EXT);
    } else { /* one pass per facing */
        glEnable(GL_CULL_FACE);
        glCullFace(GL_BACK);
        glStencilOp(front[0], front[1], front[2]);
        shadow_volumes(caps);
        glCullFace(GL_FRONT);
        glStencilOp(back[0], back[1], back[2]);
        shadow_volumes(caps);
        glDisable(GL_CULL_FACE);
    }
}

static void draw_panel(int col, int row, int zfail)
{
    const float n = 0.1f, r = n * 0.6f, t = r * PH / PW;
    /* glFrustum(-r, r, -t, t, n, f) with f -> infinity, column-major. */
    const GLfloat inf[16] = {n / r, 0, 0, 0, 0, n / t, 0, 0, 0, 0, -1, -1, 0, 0, -2 * n, 0};
    static const GLenum zpass_front[3] = {GL_KEEP, GL_KEEP, GL_INCR_WRAP};
    static const GLenum zpass_back[3] = {GL_KEEP, GL_KEEP, GL_DECR_WRAP};
    static const GLenum zfail_back[3] = {GL_KEEP, GL_INCR_WRAP, GL_KEEP};
    static const GLenum zfail_front[3] = {GL_KEEP, GL_DECR_WRAP, GL_KEEP};

    glViewport(col * PW, (1 - row) * PH, PW, PH);
    glScissor(col * PW, (1 - row) * PH, PW, PH);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(inf);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    if (row == 0)
        gluLookAt(7.0, 3.6, 6.0, -0.3, 0.9, 0.4, 0.0, 1.0, 0.0);
    else /* under the slab, in its shadow */
        gluLookAt(0.3, 1.1, 2.6, -2.0, 0.2, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    if (zfail)
        glEnable(GL_DEPTH_CLAMP); /* in all three passes, so their depths agree */

    /* Pass 1: ambient light only. */
    glDisable(GL_LIGHT0);
    scene();

    /* Pass 2: count the volume faces into the stencil buffer. */
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    if (zfail)
        count_volumes(zfail_front, zfail_back, 1);
    else
        count_volumes(zpass_front, zpass_back, 0); /* z-pass needs no caps */
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);

    /* Pass 3: lit where the count is 0. */
    glEnable(GL_LIGHT0);
    glStencilFunc(GL_EQUAL, 0, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glDepthFunc(GL_LEQUAL);
    scene();
    glDepthFunc(GL_LESS);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_DEPTH_CLAMP);
}

int main(int argc, char **argv)
{
    const char *out = argc > 1 ? argv[1] : "shadow_volume.png";
    static const char *names[3] = {"glStencilOpSeparate (GL 2.0)", "EXT_stencil_two_side", "two culled passes"};
    static unsigned char framebuffer[W * H * 4];

    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL); /* 8 stencil bits */
    if (!ctx || !OSMesaMakeCurrent(ctx, framebuffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "shadow_volume: cannot create an OSMesa context\n");
        return 1;
    }

    /* Prefer EXT_stencil_two_side, then GL 2.0's separate stencil, else two passes. */
    stencil_op_separate = (PFNGLSTENCILOPSEPARATEPROC)OSMesaGetProcAddress("glStencilOpSeparate");
    active_stencil_face = (PFNGLACTIVESTENCILFACEEXTPROC)OSMesaGetProcAddress("glActiveStencilFaceEXT");
    if (strstr((const char *)glGetString(GL_EXTENSIONS), "GL_EXT_stencil_two_side") && active_stencil_face)
        method = EXT;
    else if (atof((const char *)glGetString(GL_VERSION)) >= 2.0 && stencil_op_separate)
        method = SEPARATE;
    else
        method = CULLED;
    if (argc > 2)
        method = !strcmp(argv[2], "separate") && stencil_op_separate ? SEPARATE
                 : !strcmp(argv[2], "ext") && active_stencil_face ? EXT : CULLED;
    fprintf(stderr, "shadow_volume: two-sided stencil by %s\n", names[method]);

    colour[0] = 0.85f, colour[1] = 0.35f, colour[2] = 0.25f; /* the floating slab the camera hides under */
    make_box(0.0f, 2.0f, 2.2f, 1.2f, 0.1f, 0.9f, 0.0f);
    colour[0] = 0.3f, colour[1] = 0.5f, colour[2] = 0.9f;
    make_sphere(-1.8f, 1.3f, -0.8f, 0.8f);
    colour[0] = 0.9f, colour[1] = 0.8f, colour[2] = 0.3f; /* a pillar standing on the floor */
    make_box(1.9f, 0.7f, -1.3f, 0.45f, 0.7f, 0.45f, 30.0f);
    find_adjacency();

    glEnable(GL_DEPTH_TEST);
    glEnable(GL_SCISSOR_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_NORMALIZE);
    {
        GLfloat amb[4] = {0.25f, 0.25f, 0.3f, 1.0f};
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    }
    glClearColor(0.12f, 0.14f, 0.2f, 1.0f);
    glClearStencil(0);
    for (int i = 0; i < 4; i++)
        draw_panel(i % 2, i / 2, i % 2);

    glFinish();
    OSMesaDestroyContext(ctx);
    return png_write_rgba(out, W, H, framebuffer, 1) == 0 ? 0 : 1;
}
