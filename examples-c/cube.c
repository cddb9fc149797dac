/*
 * cube.c: a rotating, depth-tested cube seen through a perspective camera.
 *
 * Shows the vertex pipeline of the course:
 *   object coordinates --modelview--> eye coordinates --projection--> clip
 *   coordinates --perspective divide--> NDC --viewport--> window coordinates
 * - gluLookAt builds the viewing part of the modelview matrix (camera at
 *   "eye", looking at "center", with "up" pointing up);
 * - glRotatef appends the modelling transformation of the cube;
 * - gluPerspective builds the projection (field of view, aspect, near, far);
 * - the depth buffer (z-buffer) keeps, per pixel, the closest fragment, so
 *   faces are drawn in any order and still hide each other correctly.
 * Four frames of the animation (rotation angles 0, 30, 60, 90 degrees) are
 * rendered one after another and tiled 2x2 into one PNG.
 *
 *   ./cube [out.png]
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <string.h>
#include "png_write.h"

#define FW 200 /* one frame */
#define FH 200
#define FRAMES 4

/* The 8 corners of the unit cube [-1,1]^3 and its 6 faces, each listed
 * counter-clockwise when seen from outside (the GL front-face rule). */
static const GLfloat corner[8][3] = {
    {-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
    {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1},
};
static const int face[6][4] = {
    {4, 5, 6, 7}, /* +z */
    {1, 0, 3, 2}, /* -z */
    {5, 1, 2, 6}, /* +x */
    {0, 4, 7, 3}, /* -x */
    {7, 6, 2, 3}, /* +y */
    {0, 1, 5, 4}, /* -y */
};
static const GLfloat face_colour[6][3] = {
    {0.9f, 0.2f, 0.2f}, {0.2f, 0.8f, 0.8f}, {0.2f, 0.8f, 0.2f},
    {0.8f, 0.2f, 0.8f}, {0.2f, 0.3f, 0.9f}, {0.9f, 0.8f, 0.2f},
};

static void draw_cube(void)
{
    glBegin(GL_QUADS);
    for (int f = 0; f < 6; f++) {
        glColor3fv(face_colour[f]); /* one colour per face */
        for (int v = 0; v < 4; v++)
            glVertex3fv(corner[face[f][v]]);
    }
    glEnd();
}

/* The world axes as lines: x red, y green, z blue. */
static void draw_axes(void)
{
    glBegin(GL_LINES);
    glColor3f(1, 0, 0); glVertex3f(0, 0, 0); glVertex3f(2.2f, 0, 0);
    glColor3f(0, 1, 0); glVertex3f(0, 0, 0); glVertex3f(0, 2.2f, 0);
    glColor3f(0, 0, 1); glVertex3f(0, 0, 0); glVertex3f(0, 0, 2.2f);
    glEnd();
}

static void render_frame(float angle)
{
    glViewport(0, 0, FW, FH);
    glClearColor(0.12f, 0.12f, 0.12f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);

    /* Projection: 45 degree vertical field of view, near 1, far 20. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)FW / FH, 1.0, 20.0);

    /* Viewing: the camera looks at the origin from (4, 3, 5). */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(4.0, 3.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);

    draw_axes();

    /* Modelling: rotate the cube about the y axis, then tilt it about x.
     * (The transformation written last is applied to the vertices first.) */
    glPushMatrix();
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(angle, 0.0f, 1.0f, 0.0f);
    glScalef(0.8f, 0.8f, 0.8f);
    draw_cube();
    glPopMatrix();
    glFinish();
}

int main(int argc, char **argv)
{
    const char *out = argc > 1 ? argv[1] : "cube.png";
    static unsigned char framebuffer[FW * FH * 4];
    static unsigned char frame[FW * FH * 4];
    static unsigned char sheet[2 * FW * 2 * FH * 4]; /* 2x2 frames */

    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, framebuffer, GL_UNSIGNED_BYTE, FW, FH)) {
        fprintf(stderr, "cube: cannot create an OSMesa context\n");
        return 1;
    }

    for (int i = 0; i < FRAMES; i++) {
        render_frame(30.0f * i);
        glReadPixels(0, 0, FW, FH, GL_RGBA, GL_UNSIGNED_BYTE, frame);
        /* Frame i goes to column i%2, row i/2 counted from the top; the
         * sheet is stored bottom-up like the GL framebuffer. */
        int tx = (i % 2) * FW, ty = (1 - i / 2) * FH;
        for (int y = 0; y < FH; y++)
            memcpy(sheet + ((size_t)(ty + y) * 2 * FW + tx) * 4, frame + (size_t)y * FW * 4, FW * 4);
    }

    OSMesaDestroyContext(ctx);
    return png_write_rgba(out, 2 * FW, 2 * FH, sheet, 1) == 0 ? 0 : 1;
}
