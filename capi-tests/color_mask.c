/* glColorMask: per-channel write masks apply to drawing and to glClear;
 * masked channels keep their previous values. Logged back with glGet. */
#include "common.h"

int main(int argc, char **argv)
{
    GLboolean m[4];
    test_init(argc, argv, 64, 64);
    ortho_pixels();
    glClearColor(0.4f, 0.4f, 0.4f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    glColor4f(1.0f, 1.0f, 1.0f, 0.2f);
    glColorMask(GL_TRUE, GL_FALSE, GL_FALSE, GL_FALSE);
    glRectf(2.3f, 2.3f, 14.7f, 30.6f);
    glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_FALSE);
    glRectf(17.3f, 2.3f, 29.7f, 30.6f);
    glColorMask(GL_FALSE, GL_FALSE, GL_TRUE, GL_FALSE);
    glRectf(32.3f, 2.3f, 44.7f, 30.6f);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
    glRectf(47.3f, 2.3f, 59.7f, 30.6f);
    glGetBooleanv(GL_COLOR_WRITEMASK, m);
    log_printf("GL_COLOR_WRITEMASK: %d %d %d %d\n", m[0], m[1], m[2], m[3]);

    /* Clears honour the mask too. */
    glEnable(GL_SCISSOR_TEST);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glScissor(0, 34, 32, 28);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
    glClear(GL_COLOR_BUFFER_BIT);                    /* green stays 0.4 */
    glScissor(32, 34, 32, 28);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glClear(GL_COLOR_BUFFER_BIT);                    /* nothing changes */
    glDisable(GL_SCISSOR_TEST);

    glColorMask(GL_TRUE, GL_TRUE, GL_FALSE, GL_TRUE);
    glColor4f(1.0f, 0.8f, 1.0f, 1.0f);
    glRectf(20.3f, 44.3f, 44.7f, 52.6f);            /* blue kept underneath */
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glGetBooleanv(GL_COLOR_WRITEMASK, m);
    log_printf("GL_COLOR_WRITEMASK: %d %d %d %d\n", m[0], m[1], m[2], m[3]);
    log_error("error");
    finish_frame();
    return test_finish();
}
