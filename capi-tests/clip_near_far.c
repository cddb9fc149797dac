/* Clipping against the near and far planes under a perspective
 * projection, with colour interpolated at the new vertices: triangles and
 * lines that cross z = -near and z = -far, a point behind the eye and one
 * beyond far (both discarded). */
#include "common.h"

int main(int argc, char **argv)
{
    test_init(argc, argv, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -1.0, 1.0, 2.0, 6.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    /* A triangle lying along z, crossing both near (z=-2) and far (z=-6). */
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex3f(-1.3f, -0.9f, -1.0f);
    glColor3f(0, 1, 0); glVertex3f(-0.2f, -1.1f, -1.1f);
    glColor3f(0, 0, 1); glVertex3f(-0.7f, 3.7f, -8.3f);
    glEnd();

    /* A triangle crossing only the near plane: its tip is cut off. */
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 0); glVertex3f(0.3f, -1.7f, -3.1f);
    glColor3f(1, 0, 1); glVertex3f(1.9f, -1.6f, -3.3f);
    glColor3f(0, 1, 1); glVertex3f(0.6f, -0.2f, -0.7f);
    glEnd();

    /* A quad crossing the far plane. */
    glBegin(GL_QUADS);
    glColor3f(1, 1, 1); glVertex3f(0.4f, 0.3f, -3.0f);
    glColor3f(1, 1, 1); glVertex3f(1.6f, 0.4f, -3.0f);
    glColor3f(0, 0, 1); glVertex3f(3.3f, 5.5f, -9.0f);
    glColor3f(0, 0, 1); glVertex3f(0.9f, 5.3f, -9.0f);
    glEnd();

    /* Lines crossing near and far. */
    glBegin(GL_LINES);
    glColor3f(1, 0, 0); glVertex3f(-1.9f, 1.9f, -0.5f);
    glColor3f(0, 1, 0); glVertex3f(-0.3f, 1.1f, -4.3f);
    glColor3f(1, 1, 0); glVertex3f(0.2f, 0.9f, -2.7f);
    glColor3f(0, 1, 1); glVertex3f(-3.1f, 7.9f, -10.1f);
    glEnd();

    /* Points: in front of near, beyond far (both clipped), one inside. */
    glPointSize(3.0f);
    glBegin(GL_POINTS);
    glColor3f(1, 1, 1); glVertex3f(0.1f, 0.1f, -1.5f);
    glColor3f(1, 1, 1); glVertex3f(-0.4f, 0.3f, -7.0f);
    glColor3f(1, 0.25f, 0); glVertex3f(-0.31f, -0.47f, -2.9f);
    glEnd();

    log_error("after clipping");
    finish_frame();
    return test_finish();
}
