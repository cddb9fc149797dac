/*
 * foliage - alpha-tested "leaves": 3,000 smooth-shaded quads of 48x48 px at
 * random positions and depths whose corner alphas are random, drawn with
 * GL_ALPHA_TEST (GL_GREATER 0.5) and the depth test (GL_LESS): about half of
 * every quad is cut away by the alpha test, and cut-away fragments must not
 * write depth, so the depth test cannot run before the colour is known
 * (~7 M fragments per frame at 1024x768). Measures the general fragment
 * pipeline (late depth) rather than the early-depth fast path.
 */
#define SCENE_NAME "foliage"
#define SCENE_DEFAULT_FRAMES 20
#include "bench_common.h"

#define NQUADS 3000
#define SIZE 48.0f

static float *pos; /* NQUADS * 4 vertices * xyz */
static float *col; /* NQUADS * 4 vertices * rgba */

static void scene_init(int width, int height)
{
    int q, v;
    pos = malloc(sizeof(float) * 12 * NQUADS);
    col = malloc(sizeof(float) * 16 * NQUADS);
    if (!pos || !col) {
        fprintf(stderr, "foliage: out of memory\n");
        exit(1);
    }
    for (q = 0; q < NQUADS; q++) {
        float x = bench_randf(-SIZE * 0.5f, (float)width - SIZE * 0.5f);
        float y = bench_randf(-SIZE * 0.5f, (float)height - SIZE * 0.5f);
        float z = bench_randf(-0.99f, 0.99f);
        float g = bench_randf(0.3f, 1.0f);
        for (v = 0; v < 4; v++) {
            float *p = pos + (size_t)q * 12 + v * 3;
            float *c = col + (size_t)q * 16 + v * 4;
            p[0] = x + ((v == 1 || v == 2) ? SIZE : 0.0f);
            p[1] = y + (v >= 2 ? SIZE : 0.0f);
            p[2] = z;
            c[0] = bench_randf(0.0f, 0.4f);
            c[1] = g;
            c[2] = bench_randf(0.0f, 0.3f);
            c[3] = bench_randf(0.0f, 1.0f);
        }
    }
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, (double)width, 0.0, (double)height, 1.0, -1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.5f);
    glShadeModel(GL_SMOOTH);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
}

static void scene_frame(int frame)
{
    int i;
    (void)frame;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_QUADS);
    for (i = 0; i < NQUADS * 4; i++) {
        glColor4fv(col + (size_t)i * 4);
        glVertex3fv(pos + (size_t)i * 3);
    }
    glEnd();
}
