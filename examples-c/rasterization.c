/*
 * rasterization.c: which pixels do points and lines cover?
 *
 * Rasterization turns a primitive into fragments, one per covered pixel.
 * To make the rules visible, the scene is drawn into a tiny 64 x 40
 * framebuffer, and every pixel is then magnified to an 8 x 8 square with a
 * grid between pixels. The ideal geometry (the mathematical lines and the
 * point centres) is drawn on top in white: a second rendering of the same
 * primitives, 1 pixel wide, into a framebuffer 8 times larger.
 *
 * What to look for (OpenGL 1.5 §3.3-3.4, non-antialiased):
 *   - points (top row, glPointSize 1..6): a size x size square of pixels
 *     around the point's position;
 *   - lines of width 1 (the star on the left): exactly one pixel per
 *     column for x-major lines (|dx| > |dy|), one per row for y-major
 *     ones ("diamond exit" rule: a pixel is drawn when the segment leaves
 *     the diamond |x - xc| + |y - yc| < 1/2 around its centre), so no gaps
 *     and no thick corners; the pixel where the segment ends is left to the
 *     next segment of a strip or loop;
 *   - wide lines (width 3, middle): widened along the minor axis, so an
 *     x-major line becomes a vertical run of 3 pixels per column; the ends
 *     are cut square to the major axis, not to the line;
 *   - a line loop (right): the last vertex is joined back to the first;
 *     colours are interpolated along each line (smooth shading).
 *
 *   ./rasterization [out.png]
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "png_write.h"

#define LW 64 /* the low-resolution framebuffer */
#define LH 40
#define ZOOM 8
#define W (LW * ZOOM)
#define H (LH * ZOOM)

static const double PI = 3.14159265358979323846;

/* Draw the scene in the coordinates of the 64 x 40 framebuffer. With
 * ideal != 0 every primitive is drawn 1 pixel wide (points of size 1),
 * for the overlay that shows the exact geometry. */
static void scene(int ideal)
{
    /* Points of sizes 1..6, at pixel centres (x + 0.5, y + 0.5). */
    static const float point_x[6] = {3.5f, 8.5f, 14.5f, 21.5f, 29.5f, 38.5f};
    for (int i = 0; i < 6; i++) {
        glPointSize(ideal ? 1.0f : (float)(i + 1));
        glBegin(GL_POINTS);
        glColor3f(1.0f, 0.85f, 0.3f);
        glVertex2f(point_x[i], 35.5f);
        glEnd();
    }

    /* A star of width-1 lines: 16 directions, so both x-major and
     * y-major lines and the diagonals appear. */
    glLineWidth(1.0f);
    glBegin(GL_LINES);
    for (int k = 0; k < 16; k++) {
        double a = 2.0 * PI * (k + 0.3) / 16.0;
        glColor3f(0.4f, 0.8f, 1.0f);
        glVertex2f(11.0f, 15.0f);
        glVertex2f((float)(11.0 + 10.0 * cos(a)), (float)(15.0 + 10.0 * sin(a)));
    }
    glEnd();

    /* Wide lines: x-major, diagonal and y-major, width 3. */
    glLineWidth(ideal ? 1.0f : 3.0f);
    glBegin(GL_LINES);
    glColor3f(1.0f, 0.5f, 0.3f);
    glVertex2f(24.2f, 5.3f);  glVertex2f(40.6f, 10.1f); /* x-major */
    glVertex2f(25.0f, 14.0f); glVertex2f(35.0f, 25.0f); /* near 45 degrees */
    glVertex2f(41.3f, 13.2f); glVertex2f(44.7f, 29.8f); /* y-major */
    glEnd();

    /* A line loop (pentagon) with one colour per vertex. */
    glLineWidth(1.0f);
    glBegin(GL_LINE_LOOP);
    for (int k = 0; k < 5; k++) {
        double a = PI / 2.0 + 2.0 * PI * k / 5.0;
        glColor3f(k == 0 || k == 4 ? 1.0f : 0.2f, k == 1 || k == 2 ? 1.0f : 0.2f, k >= 3 ? 1.0f : 0.2f);
        glVertex2f((float)(54.0 + 8.5 * cos(a)), (float)(17.0 + 8.5 * sin(a)));
    }
    glEnd();
}

/* Render the scene into a w x h buffer whose pixels cover the 64 x 40 scene
 * coordinates. */
static void render(OSMesaContext ctx, unsigned char *buf, int w, int h, int ideal)
{
    if (!OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, w, h)) {
        fprintf(stderr, "rasterization: OSMesaMakeCurrent failed\n");
        return;
    }
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, LW, 0.0, LH, -1.0, 1.0); /* 1 unit = 1 low-res pixel */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(GL_SMOOTH);
    /* The overlay is cleared to black; whatever it draws becomes white. */
    if (ideal)
        glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    else
        glClearColor(0.12f, 0.12f, 0.14f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    scene(ideal);
    glFinish();
}

int main(int argc, char **argv)
{
    const char *out = argc > 1 ? argv[1] : "rasterization.png";
    static unsigned char low[LW * LH * 4], low_px[LW * LH * 4];
    static unsigned char high[W * H * 4], high_px[W * H * 4];
    static unsigned char image[W * H * 4];

    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    if (!ctx) {
        fprintf(stderr, "rasterization: cannot create an OSMesa context\n");
        return 1;
    }

    /* 1. The real rendering, small. */
    render(ctx, low, LW, LH, 0);
    glReadPixels(0, 0, LW, LH, GL_RGBA, GL_UNSIGNED_BYTE, low_px);

    /* 2. The ideal geometry, 8 times larger (same context, bigger buffer). */
    render(ctx, high, W, H, 1);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, high_px);
    OSMesaDestroyContext(ctx);

    /* 3. Magnify: each low-res pixel becomes an 8 x 8 block; the block's
     *    last row and column form a dark grid; the overlay goes on top. */
    for (int y = 0; y < H; y++) {
        for (int x = 0; x < W; x++) {
            const unsigned char *s = low_px + ((size_t)(y / ZOOM) * LW + x / ZOOM) * 4;
            const unsigned char *o = high_px + ((size_t)y * W + x) * 4;
            unsigned char *d = image + ((size_t)y * W + x) * 4;
            int grid = x % ZOOM == ZOOM - 1 || y % ZOOM == ZOOM - 1;
            memcpy(d, s, 4);
            if (grid)
                for (int c = 0; c < 3; c++)
                    d[c] = (unsigned char)(d[c] / 2);
            if (o[0] | o[1] | o[2])
                d[0] = d[1] = d[2] = 255;
        }
    }
    return png_write_rgba(out, W, H, image, 1) == 0 ? 0 : 1;
}
