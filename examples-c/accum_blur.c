/*
 * accum_blur.c: the accumulation buffer - motion blur, antialiasing and
 * depth of field by rendering a scene several times and averaging.
 *
 * The accumulation buffer is an extra RGBA buffer of higher precision (16
 * signed bits per channel here: OSMesaCreateContextExt's accumBits). Each
 * glAccum(GL_ACCUM, w) adds the colour buffer times w to it; glAccum(
 * GL_RETURN, 1) writes the sum back, clamped to [0, 1]. Three panels:
 *   left    motion blur: a spinning, moving propeller drawn at 10 instants
 *           of one "shutter time", each added with weight 1/10 - the blades
 *           smear along their paths, the hub stays sharp;
 *   middle  antialiasing: thin lines and a triangle fan drawn 8 times,
 *           each with the projection shifted by a sub-pixel offset, weight
 *           1/8 - the staircases become smooth ramps (left half: one pass);
 *   right   depth of field: a row of lit spheres from 6 eye positions on a
 *           small circle (the lens), each frustum sheared so that the plane
 *           of the middle sphere stays put - it is sharp, the others blur.
 *
 *   ./accum_blur [out.png]
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include "png_write.h"

#define PW 240 /* one panel */
#define PH 240
#define W (3 * PW)
#define H PH

static void panel(int i)
{
    glViewport(i * PW, 0, PW, PH);
    glScissor(i * PW, 0, PW, PH);
    glEnable(GL_SCISSOR_TEST);
}

/* A propeller of 3 blades at angle a (degrees), centred at (x, 0). */
static void propeller(float x, float a)
{
    int b;
    glPushMatrix();
    glTranslatef(x, 0.0f, 0.0f);
    glRotatef(a, 0.0f, 0.0f, 1.0f);
    for (b = 0; b < 3; b++) {
        glRotatef(120.0f, 0.0f, 0.0f, 1.0f);
        glBegin(GL_TRIANGLES);
        glColor3f(1.0f, 0.85f, 0.2f);
        glVertex2f(0.0f, 0.0f);
        glColor3f(0.9f, 0.2f, 0.1f);
        glVertex2f(0.75f, -0.12f);
        glVertex2f(0.75f, 0.12f);
        glEnd();
    }
    glColor3f(0.2f, 0.6f, 1.0f);
    glBegin(GL_TRIANGLE_FAN);
    glVertex2f(0.0f, 0.0f);
    for (b = 0; b <= 16; b++)
        glVertex2f(0.12f * cosf(b * 0.3927f), 0.12f * sinf(b * 0.3927f));
    glEnd();
    glPopMatrix();
}

static void motion_blur(void)
{
    int i;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(-1.2, 1.2, -1.2, 1.2);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClear(GL_ACCUM_BUFFER_BIT);
    for (i = 0; i < 10; i++) {
        float t = i / 10.0f; /* time within the shutter interval */
        glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        propeller(-0.25f + 0.4f * t, 70.0f * t);
        glAccum(GL_ACCUM, 0.1f);
    }
    glAccum(GL_RETURN, 1.0f);
}

static void aa_scene(void)
{
    int i;
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0.3f, 0.8f, 1.0f);
    glBegin(GL_TRIANGLE_FAN);
    glVertex2f(0.0f, -0.55f);
    for (i = 0; i <= 6; i++)
        glVertex2f(0.95f * cosf(0.4f + i * 0.39f), -0.55f + 0.95f * sinf(0.4f + i * 0.39f));
    glEnd();
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_LINES);
    for (i = 0; i < 9; i++) {
        glVertex2f(-0.95f, 0.95f - 0.06f * i);
        glVertex2f(0.95f, 0.75f - 0.11f * i);
    }
    glEnd();
}

static void antialiasing(void)
{
    static const float jitter[8][2] = {{-0.334f, 0.127f}, {0.159f, -0.347f}, {0.372f, 0.231f}, {-0.118f, -0.409f},
                                        {0.053f, 0.412f}, {-0.421f, -0.192f}, {0.268f, -0.046f}, {-0.205f, 0.318f}};
    int i;
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (i = 0; i < 8; i++) {
        /* Shift the image by a fraction of a pixel (a pixel is 2 / PW in NDC). */
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glTranslatef(jitter[i][0] * 2.0f / PW, jitter[i][1] * 2.0f / PH, 0.0f);
        aa_scene();
        glAccum(i == 0 ? GL_LOAD : GL_ACCUM, 0.125f);
    }
    glAccum(GL_RETURN, 1.0f);
    /* The left half once, without jitter, for comparison. */
    glScissor(PW, 0, PW / 2, PH);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    aa_scene();
}

static void depth_of_field(void)
{
    static const GLfloat light[4] = {0.4f, 0.8f, 1.0f, 0.0f};
    const float focus = 6.0f, lens = 0.18f;
    GLUquadric *q = gluNewQuadric();
    int i, s;
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glClear(GL_ACCUM_BUFFER_BIT);
    for (i = 0; i < 6; i++) {
        float ex = lens * cosf(i * 1.0472f), ey = lens * sinf(i * 1.0472f);
        const double n = 1.0, half = 0.45;
        glClearColor(0.15f, 0.12f, 0.1f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        /* Eye at (ex, ey): shear the frustum so that the plane at distance
         * `focus` projects to the same place from every eye position. */
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glFrustum(-half - ex * n / focus, half - ex * n / focus, -half - ey * n / focus, half - ey * n / focus, n, 30.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glLightfv(GL_LIGHT0, GL_POSITION, light);
        glTranslatef(-ex, -ey, 0.0f);
        for (s = 0; s < 5; s++) {
            glPushMatrix();
            glTranslatef(-1.6f + 0.9f * s, -0.3f + 0.15f * s, -3.0f - 1.5f * s);
            glColor3f(s == 2 ? 1.0f : 0.4f, 0.5f + 0.1f * s, s == 2 ? 0.3f : 0.9f);
            gluSphere(q, 0.45, 24, 16);
            glPopMatrix();
        }
        glAccum(GL_ACCUM, 1.0f / 6.0f);
    }
    glAccum(GL_RETURN, 1.0f);
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    gluDeleteQuadric(q);
}

int main(int argc, char **argv)
{
    const char *out = argc > 1 ? argv[1] : "accum_blur.png";
    static unsigned char framebuffer[W * H * 4];
    static unsigned char pixels[W * H * 4];
    /* 24 depth bits, no stencil, a 16-bit accumulation buffer. */
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 16, NULL);
    GLint bits = 0;
    if (!ctx || !OSMesaMakeCurrent(ctx, framebuffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "accum_blur: cannot create an OSMesa context\n");
        return 1;
    }
    glGetIntegerv(GL_ACCUM_RED_BITS, &bits);
    if (bits == 0) {
        fprintf(stderr, "accum_blur: no accumulation buffer\n");
        return 1;
    }
    panel(0);
    motion_blur();
    panel(1);
    antialiasing();
    panel(2);
    depth_of_field();
    glDisable(GL_SCISSOR_TEST);

    glFinish();
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    OSMesaDestroyContext(ctx);
    return png_write_rgba(out, W, H, pixels, 1) == 0 ? 0 : 1;
}
