/*
 * mesh_elements - vertex arrays: a 256x256-vertex height-field grid
 * (130,050 triangles) with a colour per vertex, drawn each frame with one
 * glDrawElements(GL_TRIANGLES, GL_UNSIGNED_INT) from client arrays, depth
 * tested, perspective projection, rotating. Every vertex is shared by up to
 * six triangles, so an implementation that transforms each index once per
 * batch wins over one that transforms every index.
 */
#define SCENE_NAME "mesh_elements"
#define SCENE_DEFAULT_FRAMES 10
#include "bench_common.h"

#define G 256

static float *pos; /* G*G vertices * xyz */
static float *col; /* G*G vertices * rgb */
static GLuint *idx; /* (G-1)*(G-1)*6 indices */

static void scene_init(int width, int height)
{
    int i, j, k = 0;
    pos = malloc(sizeof(float) * 3 * G * G);
    col = malloc(sizeof(float) * 3 * G * G);
    idx = malloc(sizeof(GLuint) * 6 * (G - 1) * (G - 1));
    if (!pos || !col || !idx) {
        fprintf(stderr, "mesh_elements: out of memory\n");
        exit(1);
    }
    for (j = 0; j < G; j++)
        for (i = 0; i < G; i++) {
            float x = (float)i / (G - 1) * 2.0f - 1.0f, y = (float)j / (G - 1) * 2.0f - 1.0f;
            float *p = pos + 3 * (j * G + i), *c = col + 3 * (j * G + i);
            p[0] = x;
            p[1] = y;
            p[2] = 0.15f * sinf(6.0f * x) * cosf(5.0f * y);
            c[0] = 0.5f + 0.5f * sinf(3.0f * x);
            c[1] = 0.5f + 0.5f * cosf(4.0f * y);
            c[2] = 0.5f + p[2] * 3.0f;
        }
    for (j = 0; j < G - 1; j++)
        for (i = 0; i < G - 1; i++) {
            GLuint a = (GLuint)(j * G + i);
            idx[k++] = a; idx[k++] = a + 1; idx[k++] = a + G;
            idx[k++] = a + 1; idx[k++] = a + G + 1; idx[k++] = a + G;
        }
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5 * width / height, 0.5 * width / height, -0.5, 0.5, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, pos);
    glColorPointer(3, GL_FLOAT, 0, col);
}

static void scene_frame(int frame)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -2.6f);
    glRotatef(-55.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(10.0f + 4.0f * (float)frame, 0.0f, 0.0f, 1.0f);
    glDrawElements(GL_TRIANGLES, 6 * (G - 1) * (G - 1), GL_UNSIGNED_INT, idx);
}
