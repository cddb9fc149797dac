/*
 * midtris - the balanced middle: 20,000 smooth-shaded, depth-tested
 * triangles of about 200 pixels each (roughly 5x overdraw at 1024x768),
 * untextured, glBegin(GL_TRIANGLES) with per-vertex glColor3f/glVertex3f,
 * orthographic pixel-space projection. Both setup and fill matter here.
 */
#define SCENE_NAME "midtris"
#define SCENE_DEFAULT_FRAMES 20
#include "bench_common.h"

#define NTRIS 20000

static float *pos; /* NTRIS * 3 vertices * xyz (pixels, z in [-1,1]) */
static float *col;

static void scene_init(int width, int height)
{
    int t, v;
    pos = malloc(sizeof(float) * 9 * NTRIS);
    col = malloc(sizeof(float) * 9 * NTRIS);
    if (!pos || !col) {
        fprintf(stderr, "midtris: out of memory\n");
        exit(1);
    }
    for (t = 0; t < NTRIS; t++) {
        /* Two legs of length 20 px at a random angle: area = 200 px. */
        float cx = bench_randf(10.0f, (float)width - 10.0f);
        float cy = bench_randf(10.0f, (float)height - 10.0f);
        float z = bench_randf(-0.99f, 0.99f);
        float a = bench_randf(0.0f, 6.2831853f);
        float ux = 20.0f * cosf(a), uy = 20.0f * sinf(a);
        float vx = -uy, vy = ux;
        float xs[3], ys[3];
        xs[0] = cx - (ux + vx) / 3.0f;
        ys[0] = cy - (uy + vy) / 3.0f;
        xs[1] = xs[0] + ux;
        ys[1] = ys[0] + uy;
        xs[2] = xs[0] + vx;
        ys[2] = ys[0] + vy;
        for (v = 0; v < 3; v++) {
            float *p = pos + (size_t)t * 9 + v * 3;
            float *c = col + (size_t)t * 9 + v * 3;
            p[0] = xs[v];
            p[1] = ys[v];
            p[2] = z;
            c[0] = bench_randf(0.2f, 1.0f);
            c[1] = bench_randf(0.2f, 1.0f);
            c[2] = bench_randf(0.2f, 1.0f);
        }
    }
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, (double)width, 0.0, (double)height, 1.0, -1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
}

static void scene_frame(int frame)
{
    int i;
    (void)frame;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    for (i = 0; i < NTRIS * 3; i++) {
        const float *c = col + (size_t)i * 3;
        const float *p = pos + (size_t)i * 3;
        glColor3f(c[0], c[1], c[2]);
        glVertex3f(p[0], p[1], p[2]);
    }
    glEnd();
}
