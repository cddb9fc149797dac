/*
 * shadow_volumes - z-pass stencil shadow volumes at 1024x768: 16 cubes
 * floating over a 48x48-quad ground grid, one positional light moving a
 * little each frame. Pass 1 draws the scene with ambient light only (depth
 * written); pass 2 draws the shadow volumes (the sides extruded from the
 * edges of every light-facing face of each cube; z-pass needs no caps)
 * with colour and depth writes off, GL_INCR on front faces and GL_DECR on
 * back faces (two culled passes); pass 3 draws the scene lit
 * (GL_LIGHTING, GL_LEQUAL) where the stencil is 0. Measures the stencil
 * test and its updates on large, overlapping volumes plus two lit passes.
 */
#define SCENE_NAME "shadow_volumes"
#define SCENE_DEFAULT_FRAMES 20
#define SCENE_STENCIL_BITS 8
#include "bench_common.h"

#define NCUBES 16
#define GRID 48

static float cube_pos[NCUBES][3];
static float cube_size[NCUBES];

static const int face_idx[6][4] = {{1, 2, 3, 0}, {7, 6, 5, 4}, {4, 5, 1, 0}, {6, 7, 3, 2}, {5, 6, 2, 1}, {3, 7, 4, 0}};
static const float face_n[6][3] = {{0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}, {1, 0, 0}, {-1, 0, 0}};

static void cube_corners(int c, float v[8][3])
{
    int k;
    for (k = 0; k < 8; k++) {
        float s = cube_size[c];
        v[k][0] = cube_pos[c][0] + ((k & 1) ^ ((k >> 1) & 1) ? s : -s);
        v[k][1] = cube_pos[c][1] + (k & 4 ? s : -s);
        v[k][2] = cube_pos[c][2] + (k & 2 ? s : -s);
    }
}

static void scene_init(int width, int height)
{
    int i;
    for (i = 0; i < NCUBES; i++) {
        cube_pos[i][0] = bench_randf(-8.0f, 8.0f);
        cube_pos[i][1] = bench_randf(1.5f, 4.0f);
        cube_pos[i][2] = bench_randf(-8.0f, 8.0f);
        cube_size[i] = bench_randf(0.5f, 1.2f);
    }
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0 * width / height * 0.5, 1.0 * width / height * 0.5, -0.5, 0.5, 1.0, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, -1.0f, -17.0f);
    glRotatef(40.0f, 1.0f, 0.0f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearStencil(0);
}

static void draw_scene(void)
{
    int i, j, f, c;
    float step = 24.0f / GRID;
    glColor3f(0.7f, 0.7f, 0.6f);
    glNormal3f(0.0f, 1.0f, 0.0f);
    for (j = 0; j < GRID; j++) {
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= GRID; i++) {
            float x = -12.0f + step * i;
            glVertex3f(x, 0.0f, -12.0f + step * j);
            glVertex3f(x, 0.0f, -12.0f + step * (j + 1));
        }
        glEnd();
    }
    glBegin(GL_QUADS);
    for (c = 0; c < NCUBES; c++) {
        float v[8][3];
        cube_corners(c, v);
        glColor3f(0.3f + 0.04f * c, 0.4f, 0.9f - 0.04f * c);
        for (f = 0; f < 6; f++) {
            glNormal3fv(face_n[f]);
            for (i = 0; i < 4; i++)
                glVertex3fv(v[face_idx[f][i]]);
        }
    }
    glEnd();
}

static void draw_volumes(const float *light)
{
    int c, f, e, k;
    glBegin(GL_QUADS);
    for (c = 0; c < NCUBES; c++) {
        float v[8][3];
        cube_corners(c, v);
        for (f = 0; f < 6; f++) {
            const float *p = v[face_idx[f][0]];
            float d = face_n[f][0] * (light[0] - p[0]) + face_n[f][1] * (light[1] - p[1]) + face_n[f][2] * (light[2] - p[2]);
            if (d <= 0.0f)
                continue;
            for (e = 0; e < 4; e++) {
                const float *a = v[face_idx[f][e]], *b = v[face_idx[f][(e + 1) % 4]];
                float ea[3], eb[3];
                for (k = 0; k < 3; k++) {
                    ea[k] = a[k] + (a[k] - light[k]) * 30.0f;
                    eb[k] = b[k] + (b[k] - light[k]) * 30.0f;
                }
                /* Outward-facing side of the volume: edge b->a, then out. */
                glVertex3fv(b);
                glVertex3fv(a);
                glVertex3fv(ea);
                glVertex3fv(eb);
            }
        }
    }
    glEnd();
}

static void scene_frame(int frame)
{
    float t = 0.05f * (float)frame;
    float light[4] = {3.0f * cosf(t), 12.0f, 3.0f * sinf(t), 1.0f};
    static const float amb[4] = {0.15f, 0.15f, 0.15f, 1.0f};
    static const float white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    static const float black[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);

    /* 1: ambient only. */
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, black);
    glDepthFunc(GL_LESS);
    draw_scene();

    /* 2: volumes into the stencil buffer. */
    glDisable(GL_LIGHTING);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    glCullFace(GL_BACK);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    draw_volumes(light);
    glCullFace(GL_FRONT);
    glStencilOp(GL_KEEP, GL_KEEP, GL_DECR);
    draw_volumes(light);
    glCullFace(GL_BACK);

    /* 3: lit where the stencil is 0. */
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glStencilFunc(GL_EQUAL, 0, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glDepthFunc(GL_LEQUAL);
    glEnable(GL_LIGHTING);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    draw_scene();
    glDisable(GL_STENCIL_TEST);
}
