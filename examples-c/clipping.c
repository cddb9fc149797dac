/*
 * clipping.c: user clip planes cutting objects.
 *
 * Besides the six planes of the view volume, OpenGL clips against up to
 * GL_MAX_CLIP_PLANES (at least 6) user planes. A plane is (a, b, c, d); a
 * point p is kept when  a*px + b*py + c*pz + d >= 0.  glClipPlane transforms
 * the plane by the inverse of the modelview matrix current at the call, so
 * the plane lives in the coordinate system in force at that moment (here:
 * world coordinates, right after gluLookAt). Clipping happens per primitive
 * in eye space: a triangle or line crossing the plane is cut, and new
 * vertices are created where it crosses.
 *
 * Three viewports side by side:
 *   left   a wireframe sphere, no user planes;
 *   middle the same sphere with two planes: y >= 0.1 and x >= 0 (about a
 *          quarter is left; note how the lines now end exactly on the planes);
 *   right  a solid cube with per-face colours, cut by the oblique plane
 *          x + y + z <= 0.9: the cut opens the cube and its inner faces
 *          become visible.
 * The sphere is turned by 10 degrees so that none of its grid lines lies
 * exactly in a clip plane: a line lying in the plane is on the border
 * between kept and clipped, and float rounding (sin(pi) is not exactly 0 in
 * floating point) would decide, differently from one implementation to the
 * next.
 *
 *   ./clipping [out.png]
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include "png_write.h"

#define PW 220 /* one panel */
#define PH 220
#define W (3 * PW)
#define H PH

static void camera(int panel)
{
    glViewport(panel * PW, 0, PW, PH);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)PW / PH, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(3.0, 2.5, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

/* gluSphere's poles lie on the z axis; rotate them onto y. */
static void wire_sphere(GLUquadric *q)
{
    glPushMatrix();
    glRotatef(10.0f, 0.0f, 1.0f, 0.0f);
    glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
    glColor3f(0.55f, 0.8f, 1.0f);
    gluSphere(q, 1.3, 24, 16);
    glPopMatrix();
}

static void solid_cube(void)
{
    static const GLfloat v[8][3] = {
        {-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
        {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1},
    };
    static const int f[6][4] = {
        {4, 5, 6, 7}, {1, 0, 3, 2}, {5, 1, 2, 6}, {0, 4, 7, 3}, {7, 6, 2, 3}, {0, 1, 5, 4},
    };
    static const GLfloat c[6][3] = {
        {0.9f, 0.2f, 0.2f}, {0.2f, 0.8f, 0.8f}, {0.2f, 0.8f, 0.2f},
        {0.8f, 0.2f, 0.8f}, {0.2f, 0.3f, 0.9f}, {0.9f, 0.8f, 0.2f},
    };
    glBegin(GL_QUADS);
    for (int i = 0; i < 6; i++) {
        glColor3fv(c[i]);
        for (int k = 0; k < 4; k++)
            glVertex3fv(v[f[i][k]]);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    const char *out = argc > 1 ? argv[1] : "clipping.png";
    static unsigned char framebuffer[W * H * 4];
    static unsigned char pixels[W * H * 4];
    /* The planes, as (a, b, c, d): keep a*x + b*y + c*z + d >= 0. */
    static const GLdouble keep_upper[4] = {0.0, 1.0, 0.0, -0.1};   /* y >= 0.1 */
    static const GLdouble keep_right[4] = {1.0, 0.0, 0.0, 0.0};    /* x >= 0 */
    static const GLdouble cut_corner[4] = {-1.0, -1.0, -1.0, 0.9}; /* x+y+z <= 0.9 */

    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, framebuffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "clipping: cannot create an OSMesa context\n");
        return 1;
    }
    GLUquadric *q = gluNewQuadric();
    gluQuadricDrawStyle(q, GLU_LINE); /* the sphere as wireframe */

    glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    /* Left: no user planes. */
    camera(0);
    wire_sphere(q);

    /* Middle: two planes given in world coordinates (after gluLookAt). */
    camera(1);
    glClipPlane(GL_CLIP_PLANE0, keep_upper);
    glClipPlane(GL_CLIP_PLANE1, keep_right);
    glEnable(GL_CLIP_PLANE0);
    glEnable(GL_CLIP_PLANE1);
    wire_sphere(q);
    glDisable(GL_CLIP_PLANE0);
    glDisable(GL_CLIP_PLANE1);

    /* Right: a depth-tested solid cube cut by one oblique plane. */
    camera(2);
    glEnable(GL_DEPTH_TEST);
    glClipPlane(GL_CLIP_PLANE2, cut_corner);
    glEnable(GL_CLIP_PLANE2);
    solid_cube();
    glDisable(GL_CLIP_PLANE2);
    glDisable(GL_DEPTH_TEST);

    glFinish();
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    gluDeleteQuadric(q);
    OSMesaDestroyContext(ctx);
    return png_write_rgba(out, W, H, pixels, 1) == 0 ? 0 : 1;
}
