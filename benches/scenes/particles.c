/*
 * particles - 100,000 particles as attenuated point sprites: GL_POINT_SPRITE
 * with GL_COORD_REPLACE over a small 16x16 RGBA texture (a soft disc),
 * additive blending (GL_SRC_ALPHA, GL_ONE), glPointParameterfv distance
 * attenuation under a perspective projection (sizes about 2 to 12 px), from
 * a client vertex array (xyz + RGBA colours) with one glDrawArrays per frame.
 */
#define SCENE_NAME "particles"
#define SCENE_DEFAULT_FRAMES 10
#define GL_GLEXT_PROTOTYPES
#include "bench_common.h"
#include <GL/glext.h>

#define NPART 100000

static float *pos; /* NPART * xyz */
static float *col; /* NPART * rgba */

static void scene_init(int width, int height)
{
    static unsigned char tex[16 * 16 * 4];
    GLfloat att[3] = {0.0f, 0.0f, 0.02f};
    GLuint t;
    int i, x, y;
    pos = malloc(sizeof(float) * 3 * NPART);
    col = malloc(sizeof(float) * 4 * NPART);
    if (!pos || !col) {
        fprintf(stderr, "particles: out of memory\n");
        exit(1);
    }
    for (i = 0; i < NPART; i++) {
        float d = bench_randf(4.0f, 20.0f);
        pos[3 * i] = bench_randf(-0.65f, 0.65f) * d;
        pos[3 * i + 1] = bench_randf(-0.5f, 0.5f) * d;
        pos[3 * i + 2] = -d;
        col[4 * i] = bench_randf(0.5f, 1.0f);
        col[4 * i + 1] = bench_randf(0.2f, 0.8f);
        col[4 * i + 2] = bench_randf(0.1f, 0.4f);
        col[4 * i + 3] = bench_randf(0.3f, 0.9f);
    }
    for (y = 0; y < 16; y++)
        for (x = 0; x < 16; x++) {
            float dx = (x + 0.5f - 8.0f) / 8.0f, dy = (y + 0.5f - 8.0f) / 8.0f;
            float a = 1.0f - sqrtf(dx * dx + dy * dy);
            unsigned char *p = tex + (y * 16 + x) * 4;
            p[0] = p[1] = p[2] = 255;
            p[3] = (unsigned char)(a > 0.0f ? a * 255.0f : 0.0f);
        }
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_POINT_SPRITE_ARB);
    glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, GL_TRUE);
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, att);
    glPointParameterf(GL_POINT_SIZE_MIN, 1.0f);
    glPointParameterf(GL_POINT_SIZE_MAX, 64.0f);
    glPointSize(6.0f);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.1 * width / height, 0.1 * width / height, -0.1, 0.1, 0.1, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.0f, 0.0f, 0.05f, 1.0f);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, pos);
    glColorPointer(4, GL_FLOAT, 0, col);
}

static void scene_frame(int frame)
{
    (void)frame;
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawArrays(GL_POINTS, 0, NPART);
}
