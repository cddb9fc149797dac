/*
 * fog_scene - GL_EXP2 fog over a large scene receding into the distance:
 * a 256 x 320-vertex height-field terrain (162,690 triangles, one
 * GL_TRIANGLE_STRIP per row, glColor3f + glVertex3f per vertex) from 5 to
 * 215 units in front of the camera, plus 30,000 fogged GL_LINES ("reeds")
 * and 60,000 fogged GL_POINTS of size 2 ("fireflies") drawn from client
 * arrays (glVertexPointer/glColorPointer + glDrawArrays). Depth tested,
 * perspective, the camera moving forward a little every frame. Fog density
 * 0.012: 24% of the surface colour is left at 100 units, 0.3% at 200, so the
 * whole depth range of the fog function is used. Measures the fog factor
 * per fragment (or vertex) on triangles, lines and points.
 */
#define SCENE_NAME "fog_scene"
#define SCENE_DEFAULT_FRAMES 10
#include "bench_common.h"

#define GX 256 /* terrain vertices across */
#define GZ 320 /* terrain rows into the distance */
#define NLINES 30000
#define NPOINTS 60000

static float *tpos, *tcol; /* GX*GZ * xyz / rgb */
static float *lpos, *lcol; /* NLINES*2 * xyz / rgb */
static float *ppos, *pcol; /* NPOINTS * xyz / rgb */

static float height(float x, float z)
{
    return 3.0f * sinf(0.07f * x) * cosf(0.05f * z) + 1.5f * sinf(0.19f * x + 0.3f) * sinf(0.13f * z)
           + 0.5f * sinf(0.5f * x) * cosf(0.43f * z);
}

static void scene_init(int width, int height_px)
{
    int i, j;
    tpos = malloc(sizeof(float) * 3 * GX * GZ);
    tcol = malloc(sizeof(float) * 3 * GX * GZ);
    lpos = malloc(sizeof(float) * 6 * NLINES);
    lcol = malloc(sizeof(float) * 6 * NLINES);
    ppos = malloc(sizeof(float) * 3 * NPOINTS);
    pcol = malloc(sizeof(float) * 3 * NPOINTS);
    if (!tpos || !tcol || !lpos || !lcol || !ppos || !pcol) {
        fprintf(stderr, "fog_scene: out of memory\n");
        exit(1);
    }
    /* Terrain: x in [-80, 80], z from +5 to -215; coloured by height. */
    for (j = 0; j < GZ; j++)
        for (i = 0; i < GX; i++) {
            float x = -80.0f + 160.0f * i / (GX - 1), z = 5.0f - 220.0f * j / (GZ - 1);
            float h = height(x, z), t = (h + 5.0f) / 10.0f; /* 0 low .. 1 high */
            float *p = tpos + 3 * (j * GX + i), *c = tcol + 3 * (j * GX + i);
            float n = bench_randf(-0.05f, 0.05f);
            p[0] = x;
            p[1] = h;
            p[2] = z;
            c[0] = 0.15f + 0.45f * t + n;
            c[1] = 0.40f + 0.15f * t + n;
            c[2] = 0.10f + 0.25f * t + n;
        }
    /* Reeds: vertical segments standing on the terrain. */
    for (i = 0; i < NLINES; i++) {
        float x = bench_randf(-80.0f, 80.0f), z = bench_randf(-210.0f, 0.0f);
        float h = height(x, z), len = bench_randf(0.5f, 2.0f);
        float *p = lpos + 6 * i, *c = lcol + 6 * i;
        p[0] = x; p[1] = h; p[2] = z;
        p[3] = x + bench_randf(-0.2f, 0.2f); p[4] = h + len; p[5] = z;
        c[0] = 0.2f; c[1] = 0.3f; c[2] = 0.1f;
        c[3] = bench_randf(0.6f, 0.9f); c[4] = bench_randf(0.7f, 1.0f); c[5] = 0.3f;
    }
    /* Fireflies: warm points floating above the terrain. */
    for (i = 0; i < NPOINTS; i++) {
        float x = bench_randf(-80.0f, 80.0f), z = bench_randf(-210.0f, 0.0f);
        float *p = ppos + 3 * i, *c = pcol + 3 * i;
        p[0] = x; p[1] = height(x, z) + bench_randf(0.5f, 4.0f); p[2] = z;
        c[0] = 1.0f; c[1] = bench_randf(0.6f, 0.95f); c[2] = bench_randf(0.1f, 0.4f);
    }

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5 * width / height_px, 0.5 * width / height_px, -0.5, 0.5, 1.0, 250.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glPointSize(2.0f);
    {
        static const GLfloat fog_colour[4] = {0.45f, 0.5f, 0.58f, 1.0f};
        glEnable(GL_FOG);
        glFogi(GL_FOG_MODE, GL_EXP2);
        glFogf(GL_FOG_DENSITY, 0.012f);
        glFogfv(GL_FOG_COLOR, fog_colour);
    }
}

static void scene_frame(int frame)
{
    int i, j;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glRotatef(12.0f, 1.0f, 0.0f, 0.0f);                        /* look down a bit */
    glTranslatef(0.0f, -9.0f, 0.1f * (float)(frame % 50));     /* fly forward */

    /* Terrain, one strip per pair of rows. */
    for (j = 0; j < GZ - 1; j++) {
        const float *p0 = tpos + 3 * (j * GX), *c0 = tcol + 3 * (j * GX);
        const float *p1 = p0 + 3 * GX, *c1 = c0 + 3 * GX;
        glBegin(GL_TRIANGLE_STRIP);
        for (i = 0; i < GX; i++) {
            glColor3f(c0[3 * i], c0[3 * i + 1], c0[3 * i + 2]);
            glVertex3f(p0[3 * i], p0[3 * i + 1], p0[3 * i + 2]);
            glColor3f(c1[3 * i], c1[3 * i + 1], c1[3 * i + 2]);
            glVertex3f(p1[3 * i], p1[3 * i + 1], p1[3 * i + 2]);
        }
        glEnd();
    }

    /* Lines and points from client arrays. */
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, lpos);
    glColorPointer(3, GL_FLOAT, 0, lcol);
    glDrawArrays(GL_LINES, 0, 2 * NLINES);
    glVertexPointer(3, GL_FLOAT, 0, ppos);
    glColorPointer(3, GL_FLOAT, 0, pcol);
    glDrawArrays(GL_POINTS, 0, NPOINTS);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
}
