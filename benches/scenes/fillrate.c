/*
 * fillrate - per-fragment throughput: 16 large overlapping smooth-shaded
 * quads at different depths, depth test GL_LESS, colour+depth clear every
 * frame. About 10 million fragments per frame at 1024x768; geometry cost
 * is negligible, so this measures rasterization + depth test + colour write.
 */
#define SCENE_NAME "fillrate"
#define SCENE_DEFAULT_FRAMES 30
#include "bench_common.h"

#define NQUADS 16

static float quad_xy[NQUADS][4];     /* x0 y0 x1 y1 in NDC */
static float quad_z[NQUADS];
static float quad_col[NQUADS][4][3]; /* per-corner colour */

static void scene_init(int width, int height)
{
    int i, k, rank;
    (void)width;
    (void)height;
    for (i = 0; i < NQUADS; i++) {
        /* Each quad covers most of the screen, shifted a little, so all of
         * them overlap almost everywhere. */
        float dx = 0.04f * (float)(i % 4);
        float dy = 0.04f * (float)(i / 4);
        quad_xy[i][0] = -0.98f + dx;
        quad_xy[i][1] = -0.98f + dy;
        quad_xy[i][2] = 0.98f - 0.12f + dx;
        quad_xy[i][3] = 0.98f - 0.12f + dy;
        /* Depth ranks in drawing order: 15,13,..,1 (back to front, all
         * pass) then 14,12,..,0 (behind what is there, fail, except the
         * last, which is in front): about 9 of 16 layers pass. */
        rank = i < NQUADS / 2 ? NQUADS - 1 - 2 * i : NQUADS - 2 - 2 * (i - NQUADS / 2);
        quad_z[i] = -0.9f + 1.8f * (float)rank / (float)(NQUADS - 1);
        /* Colours are affine over the quad (c2 = c1 + c3 - c0), so the
         * picture does not depend on which diagonal splits the quad. */
        for (k = 0; k < 3; k++) {
            float base = bench_randf(0.1f, 0.4f);
            float dx = bench_randf(0.0f, 0.3f);
            float dy = bench_randf(0.0f, 0.3f);
            quad_col[i][0][k] = base;
            quad_col[i][1][k] = base + dx;
            quad_col[i][2][k] = base + dx + dy;
            quad_col[i][3][k] = base + dy;
        }
    }
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearDepth(1.0);
}

static void scene_frame(int frame)
{
    int i;
    (void)frame;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_QUADS);
    for (i = 0; i < NQUADS; i++) {
        const float *r = quad_xy[i];
        float z = quad_z[i];
        glColor3fv(quad_col[i][0]);
        glVertex3f(r[0], r[1], z);
        glColor3fv(quad_col[i][1]);
        glVertex3f(r[2], r[1], z);
        glColor3fv(quad_col[i][2]);
        glVertex3f(r[2], r[3], z);
        glColor3fv(quad_col[i][3]);
        glVertex3f(r[0], r[3], z);
    }
    glEnd();
}
