/*
 * fragments.c: per-fragment operations - depth test, scissor, colour mask.
 *
 * After rasterization each fragment (a candidate pixel with colour and
 * depth) passes a fixed sequence of tests before it may change the
 * framebuffer: scissor test -> ... -> depth test -> (blending) -> masks.
 * The scene is two triangles that pierce each other, a red one and a blue
 * one, drawn red first. Four viewports (2 x 2):
 *   top left      no depth test: the triangle drawn last covers the other
 *                 (painter's order), wrong where they intersect;
 *   top right     depth test GL_LESS with the buffer cleared to 1 (far):
 *                 the nearer fragment wins per pixel, so the intersection
 *                 line appears;
 *   bottom left   depth test GL_GREATER with the buffer cleared to 0: the
 *                 farther fragment wins - the view from behind, as it were;
 *   bottom right  depth test GL_LESS, plus a scissor rectangle (only
 *                 fragments inside it survive) and glColorMask(1, 0, 1, 1):
 *                 green is never written, so a white clear inside the
 *                 rectangle gives magenta and the triangles lose their green.
 *
 *   ./fragments [out.png]
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include "png_write.h"

#define PW 240 /* one panel */
#define PH 200
#define W (2 * PW)
#define H (2 * PH)

static void scene(void)
{
    glBegin(GL_TRIANGLES);
    /* Red: tilted, its left corner near, its right corner far. */
    glColor3f(0.95f, 0.3f, 0.25f);
    glVertex3f(-1.6f, -0.9f, 0.8f);
    glColor3f(0.5f, 0.1f, 0.1f);
    glVertex3f(1.6f, -0.3f, -0.8f);
    glColor3f(0.95f, 0.6f, 0.3f);
    glVertex3f(-0.2f, 1.1f, 0.0f);
    /* Blue: tilted the other way. */
    glColor3f(0.3f, 0.4f, 0.95f);
    glVertex3f(1.6f, -0.9f, 0.8f);
    glColor3f(0.3f, 0.9f, 0.95f);
    glVertex3f(0.2f, 1.1f, 0.0f);
    glColor3f(0.1f, 0.1f, 0.5f);
    glVertex3f(-1.6f, -0.3f, -0.8f);
    glEnd();
}

/* Select viewport (col, row), clear it (scissored to the viewport, since
 * glClear ignores the viewport) with the given colour and depth. */
static void panel(int col, int row, float grey, double depth)
{
    int x = col * PW, y = (1 - row) * PH;
    glViewport(x, y, PW, PH);
    glEnable(GL_SCISSOR_TEST);
    glScissor(x, y, PW, PH);
    glClearColor(grey, grey, grey, 1.0f);
    glClearDepth(depth);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)PW / PH, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.5, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

int main(int argc, char **argv)
{
    const char *out = argc > 1 ? argv[1] : "fragments.png";
    static unsigned char framebuffer[W * H * 4];
    static unsigned char pixels[W * H * 4];

    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, framebuffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "fragments: cannot create an OSMesa context\n");
        return 1;
    }

    /* Top left: no depth test. */
    panel(0, 0, 0.12f, 1.0);
    glDisable(GL_DEPTH_TEST);
    scene();

    /* Top right: the z-buffer, nearer wins. */
    panel(1, 0, 0.12f, 1.0);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    scene();

    /* Bottom left: farther wins. */
    panel(0, 1, 0.12f, 0.0);
    glDepthFunc(GL_GREATER);
    scene();

    /* Bottom right: scissor and colour mask on top of the depth test. */
    panel(1, 1, 0.12f, 1.0);
    glDepthFunc(GL_LESS);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
    glEnable(GL_SCISSOR_TEST);
    glScissor(PW + 40, 30, PW - 80, PH - 80);
    /* The mask and the scissor apply to glClear too: a white clear turns
     * the rectangle magenta, as green keeps its old (dark) value. */
    glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    scene();
    glDisable(GL_SCISSOR_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);

    glFinish();
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    OSMesaDestroyContext(ctx);
    return png_write_rgba(out, W, H, pixels, 1) == 0 ? 0 : 1;
}
