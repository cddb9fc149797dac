/* The scissor test restricts drawing and glClear; glScissor boxes partly
 * outside the window, an empty box, and the box logged back. A negative
 * size is GL_INVALID_VALUE. */
#include "common.h"

int main(int argc, char **argv)
{
    GLint b[4];
    test_init(argc, argv, 64, 64);
    ortho_pixels();
    glClearColor(0.2f, 0.2f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);

    glScissor(5, 7, 23, 17);
    glClearColor(0.0f, 0.0f, 0.6f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);             /* a big triangle cut by the box */
    glColor3f(1, 0, 0); glVertex2f(-10.3f, -8.7f);
    glColor3f(0, 1, 0); glVertex2f(70.3f, 12.1f);
    glColor3f(1, 1, 0); glVertex2f(10.9f, 60.2f);
    glEnd();

    glScissor(50, 40, 100, 100);       /* reaches past the window */
    glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glScissor(-10, 30, 30, 20);        /* negative origin */
    glColor3f(0, 1, 1);
    glRectf(-5.3f, 20.3f, 40.7f, 60.4f);

    glScissor(30, 30, 0, 10);          /* empty: nothing drawn */
    glColor3f(1, 0, 1);
    glRectf(0.3f, 0.3f, 63.7f, 63.7f);
    glScissor(34, 3, 26, 30);
    glLineWidth(1.0f);
    glBegin(GL_LINES);
    glColor3f(1, 1, 1);
    glVertex2f(28.3f, 10.7f); glVertex2f(63.2f, 29.1f);
    glEnd();
    glPointSize(4.0f);
    glBegin(GL_POINTS);
    glVertex2f(33.3f, 20.3f);          /* straddles the box edge */
    glVertex2f(45.3f, 30.3f);
    glEnd();
    glGetIntegerv(GL_SCISSOR_BOX, b);
    log_printf("GL_SCISSOR_BOX: %d %d %d %d\n", b[0], b[1], b[2], b[3]);
    glScissor(0, 0, -1, 5);
    log_error("glScissor negative width");
    glGetIntegerv(GL_SCISSOR_BOX, b);
    log_printf("GL_SCISSOR_BOX unchanged: %d %d %d %d\n", b[0], b[1], b[2], b[3]);
    log_printf("GL_SCISSOR_TEST enabled: %d\n", glIsEnabled(GL_SCISSOR_TEST));
    glDisable(GL_SCISSOR_TEST);
    finish_frame();
    return test_finish();
}
