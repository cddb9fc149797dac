/* Perspective-correct colour interpolation: a big floor quad receding
 * under gluPerspective, with corner colours that are affine in object space
 * (so the result does not depend on how the quad is split), and a tilted
 * triangle. Screen-linear interpolation would visibly bend the gradient. */
#include "common.h"

int main(int argc, char **argv)
{
    test_init(argc, argv, 96, 96);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60.0, 1.0, 0.5, 50.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    /* floor y = -1.3, x in [-3, 3], z from -1.1 (near) to -30 (far) */
    glBegin(GL_QUADS);
    glColor3f(1.0f, 0.0f, 0.0f); glVertex3f(-3.07f, -1.31f, -1.13f);
    glColor3f(1.0f, 1.0f, 0.0f); glVertex3f(3.07f, -1.31f, -1.13f);
    glColor3f(0.0f, 1.0f, 0.8f); glVertex3f(3.07f, -1.31f, -30.3f);
    glColor3f(0.0f, 0.0f, 0.8f); glVertex3f(-3.07f, -1.31f, -30.3f);
    glEnd();

    /* a triangle leaning away: near vertex bottom right, far vertices up */
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex3f(0.71f, 0.23f, -1.7f);
    glColor3f(1.0f, 0.0f, 1.0f); glVertex3f(-6.3f, 1.9f, -19.7f);
    glColor3f(0.0f, 0.0f, 0.0f); glVertex3f(-1.1f, 9.1f, -21.3f);
    glEnd();
    log_error("error");
    finish_frame();
    return test_finish();
}
