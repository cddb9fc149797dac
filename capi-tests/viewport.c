/* glViewport: the same NDC scene in a full, a small off-centre, a
 * partly-outside (negative origin) and a larger-than-window viewport;
 * geometry outside the window is discarded. The viewport is logged. */
#include "common.h"

static void scene(void)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(-0.83f, -0.79f);
    glColor3f(0, 1, 0); glVertex2f(0.87f, -0.61f);
    glColor3f(0, 0, 1); glVertex2f(-0.13f, 0.91f);
    glEnd();
    glColor3f(1, 1, 1);
    glBegin(GL_QUADS);
    glVertex2f(0.41f, 0.43f); glVertex2f(0.89f, 0.43f);
    glVertex2f(0.89f, 0.87f); glVertex2f(0.41f, 0.87f);
    glEnd();
}

int main(int argc, char **argv)
{
    GLint vp[4];
    test_init(argc, argv, 96, 96);
    glClearColor(0.2f, 0.2f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    glViewport(0, 0, 96, 96);
    glColorMask(GL_TRUE, GL_FALSE, GL_FALSE, GL_TRUE); /* full one: red only */
    scene();
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);

    glViewport(52, 8, 40, 24);      /* small, off-centre */
    scene();
    glGetIntegerv(GL_VIEWPORT, vp);
    log_printf("viewport: %d %d %d %d\n", vp[0], vp[1], vp[2], vp[3]);

    glViewport(-20, 50, 50, 50);    /* partly outside: left and top */
    scene();
    glGetIntegerv(GL_VIEWPORT, vp);
    log_printf("viewport: %d %d %d %d\n", vp[0], vp[1], vp[2], vp[3]);

    glViewport(40, 36, 120, 90);    /* larger than the rest of the window */
    scene();
    glGetIntegerv(GL_VIEWPORT, vp);
    log_printf("viewport: %d %d %d %d\n", vp[0], vp[1], vp[2], vp[3]);

    glViewport(0, 0, -1, 10);
    log_error("negative width");
    glGetIntegerv(GL_VIEWPORT, vp);
    log_printf("viewport unchanged: %d %d %d %d\n", vp[0], vp[1], vp[2], vp[3]);
    finish_frame();
    return test_finish();
}
