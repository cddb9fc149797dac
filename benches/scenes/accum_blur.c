/*
 * accum_blur - motion blur with the accumulation buffer: each frame draws 8
 * sub-frames of 2,000 smooth depth-tested triangles (~150 px) moving a
 * little between them, adds each with glAccum(GL_ACCUM, 0.125) and writes
 * the sum back with glAccum(GL_RETURN, 1.0). Per frame: 8 full-window
 * accumulations and a return at 1024x768 (16-bit accumulation buffer), plus
 * 16,000 triangles; measures glAccum and its synchronisation with the
 * rasterizer.
 */
#define SCENE_NAME "accum_blur"
#define SCENE_DEFAULT_FRAMES 10
#define SCENE_ACCUM_BITS 16
#include "bench_common.h"

#define NTRIS 2000
#define NSUB 8

static float tri_xy[NTRIS][3][2];
static float tri_z[NTRIS];
static float tri_col[NTRIS][3][3];
static float tri_v[NTRIS][2];

static void scene_init(int width, int height)
{
    int i, k, c;
    (void)width;
    (void)height;
    for (i = 0; i < NTRIS; i++) {
        float cx = bench_randf(-0.95f, 0.95f), cy = bench_randf(-0.95f, 0.95f);
        for (k = 0; k < 3; k++) {
            tri_xy[i][k][0] = cx + bench_randf(-0.03f, 0.03f);
            tri_xy[i][k][1] = cy + bench_randf(-0.03f, 0.03f);
            for (c = 0; c < 3; c++)
                tri_col[i][k][c] = bench_randf(0.2f, 1.0f);
        }
        tri_z[i] = bench_randf(-0.9f, 0.9f);
        tri_v[i][0] = bench_randf(-0.01f, 0.01f);
        tri_v[i][1] = bench_randf(-0.01f, 0.01f);
    }
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearAccum(0.0f, 0.0f, 0.0f, 0.0f);
}

static void scene_frame(int frame)
{
    int s, i, k;
    glClear(GL_ACCUM_BUFFER_BIT);
    for (s = 0; s < NSUB; s++) {
        float t = (float)(frame % 8) + (float)s / NSUB;
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glBegin(GL_TRIANGLES);
        for (i = 0; i < NTRIS; i++) {
            for (k = 0; k < 3; k++) {
                glColor3fv(tri_col[i][k]);
                glVertex3f(tri_xy[i][k][0] + t * tri_v[i][0], tri_xy[i][k][1] + t * tri_v[i][1], tri_z[i]);
            }
        }
        glEnd();
        glAccum(GL_ACCUM, 1.0f / NSUB);
    }
    glAccum(GL_RETURN, 1.0f);
}
