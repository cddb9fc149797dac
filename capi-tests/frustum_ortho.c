/* glFrustum (symmetric and off-axis) and glOrtho (asymmetric bounds, far
 * z range): three viewports, the same set of quads at several depths. */
#include "common.h"

static void scene(void)
{
    int i;
    for (i = 0; i < 4; i++) {
        float z = -2.3f - i * 1.7f;
        glColor3f(i == 0 || i == 3, i == 1 || i == 3, i == 2);
        glBegin(GL_QUADS);
        glVertex3f(-1.3f + i * 0.71f, -0.9f + i * 0.37f, z);
        glVertex3f(-0.2f + i * 0.71f, -0.9f + i * 0.37f, z);
        glVertex3f(-0.2f + i * 0.71f, 0.4f + i * 0.37f, z);
        glVertex3f(-1.3f + i * 0.71f, 0.4f + i * 0.37f, z);
        glEnd();
    }
}

int main(int argc, char **argv)
{
    test_init(argc, argv, 96, 48);
    glClearColor(0.0f, 0.0f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glViewport(0, 0, 32, 48);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.9, 0.9, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    scene();

    glViewport(32, 0, 32, 48);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.3, 0.9, -1.1, 0.7, 1.5, 12.0);
    glMatrixMode(GL_MODELVIEW);
    scene();

    glViewport(64, 0, 32, 48);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.7, 2.3, -1.4, 2.1, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    scene();

    log_error("after projections");
    finish_frame();
    return test_finish();
}
