/*
 * smalltris - per-vertex and per-triangle-setup throughput: 200,000 small
 * (about 10-20 pixel) smooth-shaded, depth-tested triangles per frame sent
 * through glBegin(GL_TRIANGLES)/glColor3f/glVertex3f/glEnd, with a
 * perspective projection and a modelview rotation that changes each frame.
 */
#define SCENE_NAME "smalltris"
#define SCENE_DEFAULT_FRAMES 10
#include "bench_common.h"

#define NTRIS 200000

static float *pos; /* NTRIS * 3 vertices * xyz */
static float *col; /* NTRIS * 3 vertices * rgb */
static float aspect = 1.0f;

static void scene_init(int width, int height)
{
    int t, v;
    pos = malloc(sizeof(float) * 9 * NTRIS);
    col = malloc(sizeof(float) * 9 * NTRIS);
    if (!pos || !col) {
        fprintf(stderr, "smalltris: out of memory\n");
        exit(1);
    }
    for (t = 0; t < NTRIS; t++) {
        /* Triangle centres fill a cube of side 2 around the origin; the
         * vertices are within +-0.03 of the centre (a few pixels on screen). */
        float cx = bench_randf(-1.0f, 1.0f);
        float cy = bench_randf(-1.0f, 1.0f);
        float cz = bench_randf(-1.0f, 1.0f);
        for (v = 0; v < 3; v++) {
            float *p = pos + (size_t)t * 9 + v * 3;
            float *c = col + (size_t)t * 9 + v * 3;
            p[0] = cx + bench_randf(-0.03f, 0.03f);
            p[1] = cy + bench_randf(-0.03f, 0.03f);
            p[2] = cz + bench_randf(-0.03f, 0.03f);
            c[0] = bench_randf(0.2f, 1.0f);
            c[1] = bench_randf(0.2f, 1.0f);
            c[2] = bench_randf(0.2f, 1.0f);
        }
    }
    aspect = (float)width / (float)height;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5 * aspect, 0.5 * aspect, -0.5, 0.5, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
}

static void scene_frame(int frame)
{
    int i;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -3.5f);
    glRotatef(20.0f + 3.0f * (float)frame, 0.3f, 1.0f, 0.2f);
    glBegin(GL_TRIANGLES);
    for (i = 0; i < NTRIS * 3; i++) {
        const float *c = col + (size_t)i * 3;
        const float *p = pos + (size_t)i * 3;
        glColor3f(c[0], c[1], c[2]);
        glVertex3f(p[0], p[1], p[2]);
    }
    glEnd();
}
