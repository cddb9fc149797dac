/*
 * transformations.c: composing transformations with the matrix stack.
 *
 * Every glTranslate/glRotate/glScale multiplies the current matrix M from
 * the right: M' = M * T. A vertex p is therefore transformed by the call
 * written LAST first: after glRotatef(R); glTranslatef(T) the vertices
 * become R(T p) = (RT) p. Since generally RT != TR, the order matters.
 * glPushMatrix/glPopMatrix save and restore M, which makes hierarchies
 * (a part moving relative to its parent) easy.
 *
 * Three 2D scenes (gluOrtho2D), side by side; the grey house is the model
 * in its own coordinates, the axes are the world axes:
 *   left    red:  glRotatef(40); glTranslatef(3, 0)   -> R T p: translated,
 *                 then rotated about the world origin;
 *           blue: glTranslatef(3, 0); glRotatef(40)   -> T R p: rotated
 *                 about its own origin, then translated;
 *   middle  rotation about the point t = (2, 2) (yellow): T(t) R T(-t),
 *           for angles 0, 45, ..., 315 (one colour per angle);
 *   right   a jointed arm: upper arm, forearm and two fingers, each placed
 *           relative to its parent with push/pop.
 *
 *   ./transformations [out.png]
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include "png_write.h"

#define PW 260 /* one panel */
#define PH 260
#define W (3 * PW)
#define H PH

/* The model: a convex house, 1 wide, 1.6 high, its origin at the lower
 * left corner. Filled in the current colour, outlined in white. */
static void house(void)
{
    static const GLfloat v[5][2] = {{0, 0}, {1, 0}, {1, 1}, {0.5f, 1.6f}, {0, 1}};
    glBegin(GL_POLYGON);
    for (int i = 0; i < 5; i++)
        glVertex2fv(v[i]);
    glEnd();
    glColor3f(1, 1, 1);
    glBegin(GL_LINE_LOOP);
    for (int i = 0; i < 5; i++)
        glVertex2fv(v[i]);
    glEnd();
}

static void axes(void)
{
    glColor3f(0.45f, 0.45f, 0.5f);
    glBegin(GL_LINES);
    glVertex2f(-6, 0); glVertex2f(6, 0);
    glVertex2f(0, -6); glVertex2f(0, 6);
    for (int i = -4; i <= 4; i++) { /* tick marks at whole units */
        glVertex2f((float)i, -0.1f); glVertex2f((float)i, 0.1f);
        glVertex2f(-0.1f, (float)i); glVertex2f(0.1f, (float)i);
    }
    glEnd();
}

/* Viewport i of the three, showing [lo, hi] x [lo, hi] of the plane. */
static void panel(int i, double lo, double hi)
{
    glViewport(i * PW, 0, PW, PH);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(lo, hi, lo, hi);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    axes();
}

/* A box from (0, -h/2) to (len, h/2): one segment of the arm. */
static void segment(float len, float h)
{
    glRectf(0.0f, -h / 2, len, h / 2);
}

int main(int argc, char **argv)
{
    const char *out = argc > 1 ? argv[1] : "transformations.png";
    static unsigned char framebuffer[W * H * 4];
    static unsigned char pixels[W * H * 4];

    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, framebuffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "transformations: cannot create an OSMesa context\n");
        return 1;
    }
    glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    /* Left: the order of two transformations. */
    panel(0, -1.0, 5.0);
    glColor3f(0.4f, 0.4f, 0.4f);
    house();
    glPushMatrix();
    glRotatef(40.0f, 0, 0, 1);
    glTranslatef(3.0f, 0.0f, 0.0f);
    glColor3f(0.85f, 0.25f, 0.25f);
    house();
    glPopMatrix();
    glPushMatrix();
    glTranslatef(3.0f, 0.0f, 0.0f);
    glRotatef(40.0f, 0, 0, 1);
    glColor3f(0.25f, 0.4f, 0.9f);
    house();
    glPopMatrix();

    /* Middle: rotation about a fixed point t, read from right to left:
     * move t to the origin, rotate, move back. */
    panel(1, -1.0, 5.0);
    for (int k = 7; k >= 0; k--) {
        glPushMatrix();
        glTranslatef(2.0f, 2.0f, 0.0f);
        glRotatef(45.0f * k, 0, 0, 1);
        glTranslatef(-2.0f, -2.0f, 0.0f);
        glColor3f(0.2f + 0.1f * k, 0.8f - 0.08f * k, 0.3f + 0.08f * k);
        house();
        glPopMatrix();
    }
    glPointSize(5.0f);
    glColor3f(1.0f, 0.9f, 0.2f);
    glBegin(GL_POINTS);
    glVertex2f(2.0f, 2.0f); /* the fixed point */
    glEnd();

    /* Right: a hierarchy. Each part's matrix = parent's matrix * own. */
    panel(2, -5.0, 5.0);
    glTranslatef(-3.5f, -2.5f, 0.0f); /* the shoulder */
    glRotatef(50.0f, 0, 0, 1);        /* shoulder joint */
    glColor3f(0.9f, 0.6f, 0.2f);
    segment(3.5f, 0.8f);              /* upper arm */
    glTranslatef(3.5f, 0.0f, 0.0f);   /* the elbow, at the end of the upper arm */
    glRotatef(-75.0f, 0, 0, 1);       /* elbow joint */
    glColor3f(0.3f, 0.8f, 0.5f);
    segment(3.0f, 0.6f);              /* forearm */
    glTranslatef(3.0f, 0.0f, 0.0f);   /* the wrist */
    for (int f = -1; f <= 1; f += 2) {
        glPushMatrix();               /* each finger starts from the wrist */
        glRotatef(35.0f * f, 0, 0, 1);
        glColor3f(0.4f, 0.6f, 1.0f);
        segment(1.2f, 0.3f);
        glPopMatrix();
    }

    glFinish();
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    OSMesaDestroyContext(ctx);
    return png_write_rgba(out, W, H, pixels, 1) == 0 ? 0 : 1;
}
