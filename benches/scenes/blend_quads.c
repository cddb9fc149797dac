/*
 * blend_quads - alpha blending throughput: 12 smooth quads, each covering
 * about three quarters of the screen, drawn back to front with
 * GL_SRC_ALPHA / GL_ONE_MINUS_SRC_ALPHA and no depth test, over a colour
 * clear: about 7 million blended fragments per frame at 1024x768 (every
 * pixel covered ~9 times). Measures the destination read, the blend
 * arithmetic and the store.
 */
#define SCENE_NAME "blend_quads"
#define SCENE_DEFAULT_FRAMES 30
#include "bench_common.h"

#define NQUADS 12

static float quad_xy[NQUADS][4];
static float quad_col[NQUADS][4][4];

static void scene_init(int width, int height)
{
    int i, k;
    (void)width;
    (void)height;
    for (i = 0; i < NQUADS; i++) {
        float dx = 0.05f * (float)(i % 4), dy = 0.05f * (float)(i / 4);
        quad_xy[i][0] = -0.95f + dx;
        quad_xy[i][1] = -0.95f + dy;
        quad_xy[i][2] = 0.80f + dx;
        quad_xy[i][3] = 0.80f + dy;
        /* Affine colours and alphas (c2 = c1 + c3 - c0). */
        for (k = 0; k < 4; k++) {
            float base = bench_randf(0.1f, 0.4f);
            float ddx = bench_randf(0.0f, 0.3f);
            float ddy = bench_randf(0.0f, 0.3f);
            quad_col[i][0][k] = base;
            quad_col[i][1][k] = base + ddx;
            quad_col[i][2][k] = base + ddx + ddy;
            quad_col[i][3][k] = base + ddy;
        }
    }
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
}

static void scene_frame(int frame)
{
    int i;
    (void)frame;
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    for (i = 0; i < NQUADS; i++) {
        const float *r = quad_xy[i];
        glColor4fv(quad_col[i][0]);
        glVertex2f(r[0], r[1]);
        glColor4fv(quad_col[i][1]);
        glVertex2f(r[2], r[1]);
        glColor4fv(quad_col[i][2]);
        glVertex2f(r[2], r[3]);
        glColor4fv(quad_col[i][3]);
        glVertex2f(r[0], r[3]);
    }
    glEnd();
}
