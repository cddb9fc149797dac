/* glShadeModel: the same triangle, line and quad drawn smooth (left) and
 * flat (right), switching the model between primitives; points take their
 * own colour either way. */
#include "common.h"

static void scene(void)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(2.3f, 30.2f);
    glColor3f(0, 1, 0); glVertex2f(29.6f, 33.1f);
    glColor3f(0, 0, 1); glVertex2f(12.7f, 61.4f);
    glEnd();
    glBegin(GL_LINES);
    glColor3f(1, 1, 0); glVertex2f(3.2f, 25.3f);
    glColor3f(0, 0, 1); glVertex2f(29.1f, 22.6f);
    glEnd();
    glBegin(GL_QUADS);
    glColor3f(0.2f, 0.2f, 0.2f); glVertex2f(3.3f, 3.3f);
    glColor3f(0.6f, 0.2f, 0.2f); glVertex2f(28.3f, 3.3f);
    glColor3f(0.6f, 1.0f, 0.2f); glVertex2f(28.3f, 18.3f);
    glColor3f(0.2f, 1.0f, 0.2f); glVertex2f(3.3f, 18.3f);
    glEnd();
    glPointSize(3.0f);
    glBegin(GL_POINTS);
    glColor3f(1, 0, 1); glVertex2f(26.3f, 57.3f);
    glColor3f(0, 1, 1); glVertex2f(26.3f, 51.3f);
    glEnd();
}

int main(int argc, char **argv)
{
    test_init(argc, argv, 64, 64);
    ortho_pixels();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    scene();
    glTranslatef(32.0f, 0.0f, 0.0f);
    glShadeModel(GL_FLAT);
    scene();
    log_error("after shading");
    {
        GLint m = 0;
        glGetIntegerv(GL_SHADE_MODEL, &m);
        log_printf("GL_SHADE_MODEL is GL_FLAT: %s\n", m == GL_FLAT ? "yes" : "no");
    }
    finish_frame();
    return test_finish();
}
