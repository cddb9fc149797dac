/* GL_TRIANGLES: several independent smooth-shaded triangles, both windings;
 * the trailing incomplete triangle is ignored. */
#include "common.h"

int main(int argc, char **argv)
{
    test_init(argc, argv, 64, 64);
    ortho_pixels();
    glClearColor(0.0f, 0.2f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(3.21f, 4.37f);
    glColor3f(0, 1, 0); glVertex2f(40.63f, 8.19f);
    glColor3f(0, 0, 1); glVertex2f(14.77f, 36.41f);

    glColor3f(1, 1, 0); glVertex2f(60.13f, 61.29f);
    glColor3f(0, 1, 1); glVertex2f(30.71f, 57.83f);
    glColor3f(1, 0, 1); glVertex2f(50.37f, 20.93f);

    glColor3f(1, 1, 1); glVertex2f(6.11f, 60.17f);
    glColor3f(1, 1, 1); glVertex2f(2.0f, 40.0f);
    glEnd();
    log_error("after triangles");
    finish_frame();
    return test_finish();
}
