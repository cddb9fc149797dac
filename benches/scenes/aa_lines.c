/*
 * aa_lines - antialiased lines: 50,000 GL_LINE_SMOOTH lines of 10-40
 * pixels in random directions, widths 1 to 3, blended with GL_SRC_ALPHA,
 * GL_ONE_MINUS_SRC_ALPHA (no depth test), glBegin/glColor4f/glVertex2f,
 * orthographic pixel-space projection. Measures the coverage rasterizer
 * of smooth lines and the blend stage.
 */
#define SCENE_NAME "aa_lines"
#define SCENE_DEFAULT_FRAMES 20
#include "bench_common.h"

#define NLINES 50000
#define NWIDTHS 3

static float *pos; /* NLINES * 2 vertices * xy */
static float *col; /* NLINES * 2 vertices * rgba */

static void scene_init(int width, int height)
{
    int l, v;
    pos = malloc(sizeof(float) * 4 * NLINES);
    col = malloc(sizeof(float) * 8 * NLINES);
    if (!pos || !col) {
        fprintf(stderr, "aa_lines: out of memory\n");
        exit(1);
    }
    for (l = 0; l < NLINES; l++) {
        float x0 = bench_randf(0.0f, (float)width);
        float y0 = bench_randf(0.0f, (float)height);
        float len = bench_randf(10.0f, 40.0f);
        float a = bench_randf(0.0f, 6.2831853f);
        float *p = pos + (size_t)l * 4;
        p[0] = x0;
        p[1] = y0;
        p[2] = x0 + len * cosf(a);
        p[3] = y0 + len * sinf(a);
        for (v = 0; v < 8; v++)
            col[(size_t)l * 8 + v] = bench_randf(0.3f, 1.0f);
    }
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, (double)width, 0.0, (double)height, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_LINE_SMOOTH);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glShadeModel(GL_SMOOTH);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
}

static void scene_frame(int frame)
{
    int w, i;
    (void)frame;
    glClear(GL_COLOR_BUFFER_BIT);
    for (w = 0; w < NWIDTHS; w++) {
        glLineWidth(1.0f + w);
        glBegin(GL_LINES);
        for (i = w; i < NLINES * 2; i += 2 * NWIDTHS) {
            const float *c = col + (size_t)i * 4;
            const float *p = pos + (size_t)i * 2;
            glColor4f(c[0], c[1], c[2], c[3]);
            glVertex2f(p[0], p[1]);
            glColor4f(c[4], c[5], c[6], c[7]);
            glVertex2f(p[2], p[3]);
        }
        glEnd();
    }
}
