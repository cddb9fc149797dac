/*
 * shadow_projection.c: planar projected shadows, guarded by the stencil
 * buffer, with polygon offset.
 *
 * A point light at L = (lx, ly, lz, 1) casts the shadow of a point P onto
 * the plane n.x = 0 (n = (a, b, c, d), here the floor y = 0: (0, 1, 0, 0))
 * where the ray from L through P meets the plane. That is a projective map,
 * one 4x4 matrix
 *     S = (n.L) I - L n^T          (S P = (n.L) P - (n.P) L)
 * (the slides write P = L n^T - (n.L) I, the same map with every entry
 * negated: w comes out negative, which describes the same point in
 * homogeneous coordinates but GL clips away everything with w < 0, so the
 * sign that keeps w > 0 is used). glMultMatrixf(S) before drawing an
 * occluder flattens it onto the floor: its "shadow geometry", drawn in
 * translucent black (blending GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA).
 *
 * Two problems, and their fixes:
 *   - the flattened occluder lies exactly in the floor plane, so its depths
 *     and the floor's are equal up to rounding: the depth test passes or
 *     fails at random ("z-fighting", a speckled shadow). glPolygonOffset
 *     (-1, -1) pulls the shadow slightly towards the viewer in depth only.
 *   - several shadow polygons cover the same pixel (the top and the sides
 *     of a box, both halves of a sphere, two overlapping shadows), and each
 *     one blends again: those pixels get darker ("double blending"); and a
 *     shadow that falls beyond the edge of the floor hangs in the air.
 *     The stencil buffer fixes both: the floor writes 1 into it; shadow
 *     fragments pass only where stencil == 1 (GL_EQUAL, 1) and increment
 *     it when they are drawn (GL_INCR), so the first shadow fragment on a
 *     floor pixel sets it to 2 and every later one fails the test.
 *
 * Three panels of the same scene:
 *   left    naive: polygon offset, no stencil (darker overlaps, shadow off
 *           the floor edge),
 *   middle  stencil, no polygon offset (z-fighting),
 *   right   stencil and polygon offset: one uniform shadow on the floor.
 *
 *   ./shadow_projection [out.png]
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include "png_write.h"

#define PW 320 /* one panel */
#define PH 300
#define W (3 * PW)
#define H PH

static const GLfloat light_pos[4] = {-1.2f, 5.0f, -1.0f, 1.0f};
static const GLfloat floor_plane[4] = {0.0f, 1.0f, 0.0f, 0.0f}; /* y = 0 */

/* S = (n.L) I - L n^T, column-major for glMultMatrixf. */
static void shadow_matrix(GLfloat m[16], const GLfloat n[4], const GLfloat l[4])
{
    float dot = n[0] * l[0] + n[1] * l[1] + n[2] * l[2] + n[3] * l[3];
    for (int col = 0; col < 4; col++)
        for (int row = 0; row < 4; row++)
            m[col * 4 + row] = (row == col ? dot : 0.0f) - l[row] * n[col];
}

static void box(float s)
{
    static const float n[6][3] = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
    glBegin(GL_QUADS);
    for (int f = 0; f < 6; f++) {
        /* Two axes spanning face f, chosen so that the quad is counter-clockwise seen from outside. */
        float u[3] = {n[f][1], n[f][2], n[f][0]}, v[3];
        v[0] = n[f][1] * u[2] - n[f][2] * u[1];
        v[1] = n[f][2] * u[0] - n[f][0] * u[2];
        v[2] = n[f][0] * u[1] - n[f][1] * u[0];
        glNormal3fv(n[f]);
        for (int k = 0; k < 4; k++) {
            float a = (k == 0 || k == 3) ? -1.0f : 1.0f, b = (k < 2) ? -1.0f : 1.0f;
            glVertex3f(s * (n[f][0] + a * u[0] + b * v[0]), s * (n[f][1] + a * u[1] + b * v[1]),
                       s * (n[f][2] + a * u[2] + b * v[2]));
        }
    }
    glEnd();
}

/* The occluders, in world coordinates; the same calls draw them and their
 * shadows (coloured = 0: keep the current colour, the shadow's). */
static void occluders(GLUquadric *q, int coloured)
{
    if (coloured)
        glColor3f(0.85f, 0.3f, 0.2f);
    glPushMatrix();
    glTranslatef(-0.4f, 1.3f, 0.0f);
    glRotatef(35.0f, 0.0f, 1.0f, 0.0f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    box(0.45f);
    glPopMatrix();
    if (coloured)
        glColor3f(0.3f, 0.5f, 0.9f);
    glPushMatrix();
    glTranslatef(0.7f, 1.0f, 0.5f);
    gluSphere(q, 0.5, 32, 16);
    glPopMatrix();
    if (coloured)
        glColor3f(0.9f, 0.8f, 0.3f); /* a ring near the floor's front edge */
    glPushMatrix();
    glTranslatef(0.1f, 1.1f, 1.1f);
    glRotatef(-75.0f, 1.0f, 0.0f, 0.0f);
    gluCylinder(q, 0.4, 0.4, 0.25, 24, 1);
    glPopMatrix();
}

/* The receiver: a 4 x 4 floor at y = 0, a fine grid for smooth per-vertex lighting. */
static void ground(void)
{
    glNormal3f(0.0f, 1.0f, 0.0f);
    for (int j = 0; j < 16; j++) {
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= 16; i++) {
            glColor3f(((i + j) & 1) ? 0.8f : 0.72f, ((i + j) & 1) ? 0.78f : 0.7f, 0.62f);
            glVertex3f(-2.0f + 0.25f * i, 0.0f, -2.0f + 0.25f * (j + 1));
            glVertex3f(-2.0f + 0.25f * i, 0.0f, -2.0f + 0.25f * j);
        }
        glEnd();
    }
}

static void draw_panel(int p, int use_stencil, int use_offset, GLUquadric *q)
{
    GLfloat s[16];
    glViewport(p * PW, 0, PW, PH);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)PW / PH, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(2.2, 4.2, 6.4, 0.0, 0.4, 0.2, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos); /* under the view matrix: world coordinates */

    /* 1. The floor, lit; it also writes 1 into the stencil buffer. */
    glEnable(GL_LIGHTING);
    if (use_stencil) {
        glEnable(GL_STENCIL_TEST);
        glStencilFunc(GL_ALWAYS, 1, 0xff);
        glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    }
    ground();

    /* 2. The shadow: the occluders flattened by S, unlit translucent
     *    black; with the stencil guard only where stencil is still 1. */
    glDisable(GL_LIGHTING);
    if (use_stencil) {
        glStencilFunc(GL_EQUAL, 1, 0xff);
        glStencilOp(GL_KEEP, GL_KEEP, GL_INCR); /* the first shadow fragment makes it 2 */
    }
    if (use_offset) {
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(-1.0f, -1.0f); /* nearer than the floor it lies on */
    }
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    /* No depth writes: the shadow polygons, all in one plane, would z-fight
     * among themselves; without them every one blends (or is stopped by
     * the stencil test). */
    glDepthMask(GL_FALSE);
    glPushMatrix();
    shadow_matrix(s, floor_plane, light_pos);
    glMultMatrixf(s);
    glColor4f(0.0f, 0.0f, 0.0f, 0.5f);
    occluders(q, 0);
    glPopMatrix();
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_STENCIL_TEST);

    /* 3. The occluders themselves, lit. */
    glEnable(GL_LIGHTING);
    occluders(q, 1);
}

int main(int argc, char **argv)
{
    const char *out = argc > 1 ? argv[1] : "shadow_projection.png";
    static unsigned char framebuffer[W * H * 4];
    GLUquadric *q;

    /* 24 depth bits, 8 stencil bits. */
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, framebuffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "shadow_projection: cannot create an OSMesa context\n");
        return 1;
    }
    q = gluNewQuadric();
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL); /* glColor sets ambient and diffuse */
    {
        GLfloat amb[4] = {0.3f, 0.3f, 0.35f, 1.0f};
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    }
    glClearColor(0.12f, 0.14f, 0.2f, 1.0f);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

    draw_panel(0, 0, 1, q);
    draw_panel(1, 1, 0, q);
    draw_panel(2, 1, 1, q);

    glFinish();
    gluDeleteQuadric(q);
    OSMesaDestroyContext(ctx);
    return png_write_rgba(out, W, H, framebuffer, 1) == 0 ? 0 : 1;
}
