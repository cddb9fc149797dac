/*
 * blend_transparency.c: translucent objects by colour blending - why the
 * order matters, and an order-independent alternative.
 *
 * Blending combines the incoming fragment colour C_in with the colour
 * C_old already in the framebuffer. For transparency, alpha is the
 * opacity of the fragment and the "over" operator is
 *     C_new = alpha_in * C_in + (1 - alpha_in) * C_old
 *     glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
 * It is not commutative (A over B != B over A), so translucent surfaces
 * must reach the framebuffer sorted from back to front, after all opaque
 * ones. The depth test does not sort: it only keeps the nearest fragment.
 *
 * The scene: an opaque checkerboard floor and wall and a white box, three
 * translucent spheres (red nearest, green, blue farthest, alpha 0.55).
 * Four panels:
 *   1  sorted: opaque geometry first, then the spheres from the farthest
 *      to the nearest; each sphere (convex) in two passes, its back faces
 *      (glCullFace(GL_FRONT)) and then its front faces (glCullFace
 *      (GL_BACK)), so that even its own two layers are in order. Correct.
 *   2  unsorted, depth writes on: the spheres in the order they happen to
 *      be stored (nearest first), no culling. The red sphere, drawn first,
 *      writes its depth, so the parts of green and blue behind it fail the
 *      depth test and are missing - red looks opaque over them; within a
 *      sphere, back triangles drawn after front ones are lost too.
 *   3  unsorted, depth writes off (glDepthMask(GL_FALSE)): nothing is lost,
 *      but the colours are composited in the wrong order - where spheres
 *      overlap, the farther one is laid over the nearer one.
 *   4  additive blending, glBlendFunc(GL_ONE, GL_ONE) (C_new = C_in +
 *      C_old), depth writes off: a sum does not depend on the order, so
 *      the unsorted order gives the same image as any other (up to
 *      rounding) - no sorting needed, but it only adds light (glows, fire,
 *      light beams), it cannot darken what lies behind.
 *
 *   ./blend_transparency [out.png]
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include "png_write.h"

#define PW 256 /* one panel */
#define PH 256
#define W (4 * PW)
#define H PH

static const double eye[3] = {1.2, 1.6, 6.0};

/* The translucent spheres, in the order they are stored (not sorted). */
static const struct { float x, y, z, r, g, b; } ball[3] = {
    {-0.55f, 1.0f, 1.4f, 0.95f, 0.15f, 0.1f},  /* red, nearest */
    {0.2f, 1.2f, 0.0f, 0.15f, 0.9f, 0.2f},     /* green */
    {0.85f, 1.0f, -1.4f, 0.15f, 0.3f, 1.0f},   /* blue, farthest */
};

static void checker_quad(float x0, float y0, float z0, float ux, float uz, float vy, float vz, float nx, float ny, float nz)
{
    /* An 8 x 8 checkerboard from (x0, y0, z0) along u = (ux, 0, uz) and v = (0, vy, vz). */
    glNormal3f(nx, ny, nz);
    glBegin(GL_QUADS);
    for (int j = 0; j < 8; j++)
        for (int i = 0; i < 8; i++) {
            float c = ((i + j) & 1) ? 0.7f : 0.25f;
            glColor4f(c, c, c, 1.0f);
            glVertex3f(x0 + ux * i / 8, y0 + vy * j / 8, z0 + uz * i / 8 + vz * j / 8);
            glVertex3f(x0 + ux * (i + 1) / 8, y0 + vy * j / 8, z0 + uz * (i + 1) / 8 + vz * j / 8);
            glVertex3f(x0 + ux * (i + 1) / 8, y0 + vy * (j + 1) / 8, z0 + uz * (i + 1) / 8 + vz * (j + 1) / 8);
            glVertex3f(x0 + ux * i / 8, y0 + vy * (j + 1) / 8, z0 + uz * i / 8 + vz * (j + 1) / 8);
        }
    glEnd();
}

static void opaque_scene(GLUquadric *q)
{
    checker_quad(-4.0f, 0.0f, 3.0f, 8.0f, 0.0f, 0.0f, -6.0f, 0.0f, 1.0f, 0.0f); /* floor y = 0 */
    checker_quad(-4.0f, 0.0f, -3.0f, 8.0f, 0.0f, 5.0f, 0.0f, 0.0f, 0.0f, 1.0f); /* wall z = -3 */
    glColor4f(0.95f, 0.95f, 0.9f, 1.0f);
    glPushMatrix();
    glTranslatef(-0.9f, 0.0f, -1.6f); /* a white column behind the spheres */
    glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
    gluCylinder(q, 0.45, 0.45, 2.6, 32, 4);
    glPopMatrix();
}

/* Sphere i with its colour times k and opacity alpha. */
static void sphere(GLUquadric *q, int i, float k, float alpha)
{
    glColor4f(k * ball[i].r, k * ball[i].g, k * ball[i].b, alpha);
    glPushMatrix();
    glTranslatef(ball[i].x, ball[i].y, ball[i].z);
    gluSphere(q, 0.8, 40, 20);
    glPopMatrix();
}

static float dist2(int i)
{
    float dx = ball[i].x - (float)eye[0], dy = ball[i].y - (float)eye[1], dz = ball[i].z - (float)eye[2];
    return dx * dx + dy * dy + dz * dz;
}

static void draw_panel(int p, GLUquadric *q)
{
    int order[3] = {0, 1, 2};
    glViewport(p * PW, 0, PW, PH);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)PW / PH, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(eye[0], eye[1], eye[2], 0.0, 1.0, 0.0, 0.0, 1.0, 0.0);
    {
        GLfloat dir[4] = {0.4f, 0.8f, 0.6f, 0.0f};
        glLightfv(GL_LIGHT0, GL_POSITION, dir);
    }

    /* Opaque geometry first, with depth writes, not blended. */
    opaque_scene(q);

    glEnable(GL_BLEND);
    switch (p) {
    case 0: /* sorted back to front (by distance of the centres from the eye) */
        for (int a = 0; a < 3; a++)
            for (int b = a + 1; b < 3; b++)
                if (dist2(order[b]) > dist2(order[a])) {
                    int t = order[a];
                    order[a] = order[b], order[b] = t;
                }
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glEnable(GL_CULL_FACE);
        for (int k = 0; k < 3; k++) {
            glCullFace(GL_FRONT); /* inner (back) half first */
            sphere(q, order[k], 1.0f, 0.55f);
            glCullFace(GL_BACK); /* then the outer (front) half */
            sphere(q, order[k], 1.0f, 0.55f);
        }
        glDisable(GL_CULL_FACE);
        break;
    case 1: /* stored order, depth writes on */
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        for (int k = 0; k < 3; k++)
            sphere(q, k, 1.0f, 0.55f);
        break;
    case 2: /* stored order, depth writes off */
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glDepthMask(GL_FALSE);
        for (int k = 0; k < 3; k++)
            sphere(q, k, 1.0f, 0.55f);
        break;
    case 3: /* additive: any order gives the same sum */
        glBlendFunc(GL_ONE, GL_ONE);
        glDepthMask(GL_FALSE);
        for (int k = 0; k < 3; k++)
            sphere(q, k, 0.45f, 1.0f); /* dimmer: the sums saturate */
        break;
    }
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
}

int main(int argc, char **argv)
{
    const char *out = argc > 1 ? argv[1] : "blend_transparency.png";
    static unsigned char framebuffer[W * H * 4];
    GLUquadric *q;

    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, framebuffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "blend_transparency: cannot create an OSMesa context\n");
        return 1;
    }
    q = gluNewQuadric();
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    /* glColor sets ambient and diffuse, alpha included: the lit colour's
     * alpha is the diffuse alpha, the opacity used by blending. */
    glEnable(GL_COLOR_MATERIAL);
    /* The inner side of a sphere is lit with the reversed normal. */
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    {
        GLfloat amb[4] = {0.35f, 0.35f, 0.35f, 1.0f}, spec[4] = {0.6f, 0.6f, 0.6f, 1.0f};
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
        glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
        glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.0f);
    }
    glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (int p = 0; p < 4; p++)
        draw_panel(p, q);

    glFinish();
    gluDeleteQuadric(q);
    OSMesaDestroyContext(ctx);
    return png_write_rgba(out, W, H, framebuffer, 1) == 0 ? 0 : 1;
}
