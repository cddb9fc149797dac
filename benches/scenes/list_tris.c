/*
 * list_tris - display lists: the 200,000 small smooth triangles of
 * `smalltris` compiled once into a display list (glBegin/glColor3f/
 * glVertex3f/glEnd inside glNewList) and replayed with glCallList every
 * frame under a rotating modelview matrix.
 */
#define SCENE_NAME "list_tris"
#define SCENE_DEFAULT_FRAMES 10
#include "bench_common.h"

#define NTRIS 200000

static GLuint list;

static void scene_init(int width, int height)
{
    int t, v;
    float aspect = (float)width / (float)height;
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    for (t = 0; t < NTRIS; t++) {
        float cx = bench_randf(-1.0f, 1.0f);
        float cy = bench_randf(-1.0f, 1.0f);
        float cz = bench_randf(-1.0f, 1.0f);
        for (v = 0; v < 3; v++) {
            float p0 = cx + bench_randf(-0.03f, 0.03f);
            float p1 = cy + bench_randf(-0.03f, 0.03f);
            float p2 = cz + bench_randf(-0.03f, 0.03f);
            float r = bench_randf(0.2f, 1.0f), g = bench_randf(0.2f, 1.0f), b = bench_randf(0.2f, 1.0f);
            glColor3f(r, g, b);
            glVertex3f(p0, p1, p2);
        }
    }
    glEnd();
    glEndList();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5 * aspect, 0.5 * aspect, -0.5, 0.5, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
}

static void scene_frame(int frame)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -3.5f);
    glRotatef(20.0f + 3.0f * (float)frame, 0.3f, 1.0f, 0.2f);
    glCallList(list);
}
