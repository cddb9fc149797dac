/*
 * lines - line rasterization: 100,000 one-pixel-wide smooth-shaded,
 * depth-tested GL_LINES of 10-40 pixels in random directions per frame,
 * orthographic pixel-space projection, glBegin/glColor3f/glVertex3f.
 */
#define SCENE_NAME "lines"
#define SCENE_DEFAULT_FRAMES 20
#include "bench_common.h"

#define NLINES 100000

static float *pos; /* NLINES * 2 vertices * xyz */
static float *col;

static void scene_init(int width, int height)
{
    int l, v;
    pos = malloc(sizeof(float) * 6 * NLINES);
    col = malloc(sizeof(float) * 6 * NLINES);
    if (!pos || !col) {
        fprintf(stderr, "lines: out of memory\n");
        exit(1);
    }
    for (l = 0; l < NLINES; l++) {
        float x0 = bench_randf(0.0f, (float)width);
        float y0 = bench_randf(0.0f, (float)height);
        float len = bench_randf(10.0f, 40.0f);
        float a = bench_randf(0.0f, 6.2831853f);
        float *p = pos + (size_t)l * 6;
        p[0] = x0;
        p[1] = y0;
        p[2] = bench_randf(-0.99f, 0.99f);
        p[3] = x0 + len * cosf(a);
        p[4] = y0 + len * sinf(a);
        p[5] = bench_randf(-0.99f, 0.99f);
        for (v = 0; v < 6; v++)
            col[(size_t)l * 6 + v] = bench_randf(0.2f, 1.0f);
    }
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, (double)width, 0.0, (double)height, 1.0, -1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);
    glLineWidth(1.0f);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
}

static void scene_frame(int frame)
{
    int i;
    (void)frame;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_LINES);
    for (i = 0; i < NLINES * 2; i++) {
        const float *c = col + (size_t)i * 3;
        const float *p = pos + (size_t)i * 3;
        glColor3f(c[0], c[1], c[2]);
        glVertex3f(p[0], p[1], p[2]);
    }
    glEnd();
}
