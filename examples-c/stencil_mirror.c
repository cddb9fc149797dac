/*
 * stencil_mirror.c: a planar mirror with the stencil buffer and a user
 * clip plane.
 *
 * What a flat mirror shows is the scene reflected in its plane, seen
 * through the mirror's outline. For the mirror y = 0 the reflection is
 *     M = diag(1, -1, 1, 1)     glScalef(1, -1, 1)
 * (the slides' M(n, p) for n = (0, 1, 0), p = 0). Drawing the scene once
 * more under M - with the light position given again under M, so that the
 * reflected scene is lit from the reflected light - makes the reflected
 * world, lying below the mirror, "behind the glass". Three things make it
 * a mirror and not a second scene:
 *   1  the stencil buffer: the mirror quad is drawn first into the stencil
 *      buffer only (colour and depth writes off, GL_REPLACE with 1), and
 *      the reflected scene is drawn only where stencil == 1 (GL_EQUAL), so
 *      it shows through the mirror's outline and nowhere else;
 *   2  a user clip plane: what lies below the mirror (the table's legs, a
 *      ball under the table) would be reflected to above it, in front of
 *      the glass. glClipPlane, given under M as y >= 0 of the objects' own
 *      coordinates, keeps only what is in front of the mirror;
 *   3  the mirror itself is then blended over the reflection (a grey-blue
 *      tint, alpha 0.25), writing its depth so that the real scene, drawn
 *      last, is hidden where it lies below the table.
 * M has determinant -1: it turns counter-clockwise polygons clockwise, so
 * glFrontFace(GL_CW) keeps front faces front while it is applied (it
 * matters for culling and two-sided lighting).
 *
 * Three panels: no stencil, no clip plane (the reflection spills out of the
 * table, the legs' reflections stick up out of it) | stencil, no clip plane
 * (confined to the mirror, but ghosts of what lies under the table stand
 * on it) | stencil and clip plane (the mirror).
 *
 *   ./stencil_mirror [out.png]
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

static const GLfloat light_pos[4] = {-2.0f, 4.0f, 3.0f, 1.0f};

static void box(float x0, float y0, float z0, float x1, float y1, float z1)
{
    glBegin(GL_QUADS);
    glNormal3f(0, 0, 1);  glVertex3f(x0, y0, z1); glVertex3f(x1, y0, z1); glVertex3f(x1, y1, z1); glVertex3f(x0, y1, z1);
    glNormal3f(0, 0, -1); glVertex3f(x1, y0, z0); glVertex3f(x0, y0, z0); glVertex3f(x0, y1, z0); glVertex3f(x1, y1, z0);
    glNormal3f(-1, 0, 0); glVertex3f(x0, y0, z0); glVertex3f(x0, y0, z1); glVertex3f(x0, y1, z1); glVertex3f(x0, y1, z0);
    glNormal3f(1, 0, 0);  glVertex3f(x1, y0, z1); glVertex3f(x1, y0, z0); glVertex3f(x1, y1, z0); glVertex3f(x1, y1, z1);
    glNormal3f(0, 1, 0);  glVertex3f(x0, y1, z1); glVertex3f(x1, y1, z1); glVertex3f(x1, y1, z0); glVertex3f(x0, y1, z0);
    glNormal3f(0, -1, 0); glVertex3f(x0, y0, z0); glVertex3f(x1, y0, z0); glVertex3f(x1, y0, z1); glVertex3f(x0, y0, z1);
    glEnd();
}

/* The mirror: the table top inside the rim, y = 0. */
static void mirror(void)
{
    glNormal3f(0.0f, 1.0f, 0.0f);
    glBegin(GL_QUADS);
    glVertex3f(-1.6f, 0.0f, 1.2f);
    glVertex3f(1.6f, 0.0f, 1.2f);
    glVertex3f(1.6f, 0.0f, -1.2f);
    glVertex3f(-1.6f, 0.0f, -1.2f);
    glEnd();
}

/* Everything but the mirror glass, in world coordinates. */
static void scene(GLUquadric *q)
{
    /* The table: a frame around the glass, four legs. */
    glColor3f(0.45f, 0.28f, 0.15f);
    box(-1.75f, -0.2f, 1.2f, 1.75f, 0.05f, 1.35f);
    box(-1.75f, -0.2f, -1.35f, 1.75f, 0.05f, -1.2f);
    box(-1.75f, -0.2f, -1.2f, -1.6f, 0.05f, 1.2f);
    box(1.6f, -0.2f, -1.2f, 1.75f, 0.05f, 1.2f);
    for (int i = 0; i < 4; i++) {
        float x = (i & 1) ? 1.35f : -1.5f, z = (i & 2) ? 0.95f : -1.1f;
        box(x, -1.7f, z, x + 0.15f, -0.2f, z + 0.15f);
    }
    /* A ball lying under the table. */
    glColor3f(0.2f, 0.75f, 0.3f);
    glPushMatrix();
    glTranslatef(-0.2f, -0.5f, 0.5f);
    gluSphere(q, 0.3, 32, 16);
    glPopMatrix();
    /* On the table: a red cube, a floating blue sphere, a yellow cone. */
    glColor3f(0.85f, 0.2f, 0.15f);
    glPushMatrix();
    glTranslatef(-0.7f, 0.0f, -0.2f);
    glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
    box(-0.35f, 0.0f, -0.35f, 0.35f, 0.7f, 0.35f);
    glPopMatrix();
    glColor3f(0.25f, 0.45f, 0.95f);
    glPushMatrix();
    glTranslatef(0.7f, 0.8f, -0.4f);
    gluSphere(q, 0.38, 32, 16);
    glPopMatrix();
    glColor3f(0.95f, 0.8f, 0.2f);
    glPushMatrix();
    glTranslatef(0.35f, 0.0f, 0.65f);
    glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
    gluCylinder(q, 0.3, 0.0, 0.9, 32, 4);
    glPopMatrix();
}

static void draw_panel(int p, int use_stencil, int use_clip, GLUquadric *q)
{
    const GLdouble above[4] = {0.0, 1.0, 0.0, 0.0}; /* keeps y >= 0 */
    glViewport(p * PW, 0, PW, PH);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(42.0, (double)PW / PH, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.9, 2.7, 5.4, 0.0, -0.25, 0.0, 0.0, 1.0, 0.0);

    /* 1. The mirror's outline into the stencil buffer: stencil = 1 there. */
    if (use_stencil) {
        glEnable(GL_STENCIL_TEST);
        glStencilFunc(GL_ALWAYS, 1, 0xff);
        glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        glDepthMask(GL_FALSE);
        mirror();
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glDepthMask(GL_TRUE);
        /* 2. ... and the reflection only where stencil == 1. */
        glStencilFunc(GL_EQUAL, 1, 0xff);
        glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    }

    /* 2. The reflected scene. */
    glPushMatrix();
    glScalef(1.0f, -1.0f, 1.0f);
    glFrontFace(GL_CW);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos); /* the reflected light */
    if (use_clip) {
        glClipPlane(GL_CLIP_PLANE0, above); /* in the objects' coordinates, under M */
        glEnable(GL_CLIP_PLANE0);
    }
    scene(q);
    glDisable(GL_CLIP_PLANE0);
    glFrontFace(GL_CCW);
    glPopMatrix();
    glDisable(GL_STENCIL_TEST);

    /* 3. The glass, blended over the reflection; it writes its depth. */
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos); /* the real light */
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(0.7f, 0.8f, 0.9f, 0.25f);
    mirror();
    glDisable(GL_BLEND);

    /* 4. The real scene. */
    scene(q);
}

int main(int argc, char **argv)
{
    const char *out = argc > 1 ? argv[1] : "stencil_mirror.png";
    static unsigned char framebuffer[W * H * 4];
    GLUquadric *q;

    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL); /* 8 stencil bits */
    if (!ctx || !OSMesaMakeCurrent(ctx, framebuffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "stencil_mirror: cannot create an OSMesa context\n");
        return 1;
    }
    q = gluNewQuadric();
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL); /* glColor sets ambient and diffuse */
    glEnable(GL_NORMALIZE);
    {
        GLfloat amb[4] = {0.3f, 0.3f, 0.35f, 1.0f};
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    }
    glClearColor(0.13f, 0.15f, 0.2f, 1.0f);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

    draw_panel(0, 0, 0, q);
    draw_panel(1, 1, 0, q);
    draw_panel(2, 1, 1, q);

    glFinish();
    gluDeleteQuadric(q);
    OSMesaDestroyContext(ctx);
    return png_write_rgba(out, W, H, framebuffer, 1) == 0 ? 0 : 1;
}
