/* A depth-tested cube with a flat colour per face, viewed with
 * gluPerspective and gluLookAt, at four rotation angles (one per
 * viewport). The faces are drawn far-to-near in no particular order, so
 * without depth testing the picture would be wrong. */
#include "common.h"

static void cube(void)
{
    static const float v[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                  {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
    static const int f[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                {3, 7, 6, 2}, {0, 4, 7, 3}, {1, 2, 6, 5}};
    static const float c[6][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {1, 0, 1}, {0, 1, 1}};
    int i, k;
    glBegin(GL_QUADS);
    for (i = 0; i < 6; i++) {
        glColor3fv(c[i]);
        for (k = 0; k < 4; k++)
            glVertex3fv(v[f[i][k]]);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    int i;
    test_init(argc, argv, 128, 128);
    glClearColor(0.2f, 0.2f, 0.2f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    for (i = 0; i < 4; i++) {
        glViewport((i % 2) * 64, (i / 2) * 64, 64, 64);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        gluPerspective(40.0, 1.0, 1.0, 20.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        gluLookAt(3.1, 2.7, 4.3, 0.03, -0.02, 0.01, 0.0, 1.0, 0.0);
        glRotatef(17.0f + 71.3f * i, 0.3f, 1.0f, 0.2f);
        cube();
    }
    log_error("error");
    finish_frame();
    return test_finish();
}
