/* glDepthMask(GL_FALSE): fragments are still depth-tested but do not
 * update the depth buffer, so a later farther quad shows through a nearer
 * one drawn with the mask off; with the mask back on it is hidden. */
#include "common.h"

int main(int argc, char **argv)
{
    GLboolean m = GL_TRUE;
    test_init(argc, argv, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 64.0, 0.0, 64.0, 0.0, -1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);

    /* left: near red with mask off, then far green: green wins. */
    glDepthMask(GL_FALSE);
    glColor3f(1, 0, 0);
    quad_z(3.3f, 3.3f, 28.7f, 60.4f, 0.2f);
    glGetBooleanv(GL_DEPTH_WRITEMASK, &m);
    log_printf("GL_DEPTH_WRITEMASK after glDepthMask(GL_FALSE): %d\n", m);
    glDepthMask(GL_TRUE);
    glColor3f(0, 1, 0);
    quad_z(10.2f, 12.1f, 24.6f, 50.3f, 0.6f);

    /* right: near red with mask on, then far green: hidden. */
    glColor3f(1, 0, 0);
    quad_z(35.3f, 3.3f, 60.7f, 60.4f, 0.2f);
    glColor3f(0, 1, 0);
    quad_z(42.2f, 12.1f, 56.6f, 50.3f, 0.6f);
    /* blue, masked, drawn in front over both: visible, writes no depth */
    glDepthMask(GL_FALSE);
    glColor3f(0, 0, 1);
    quad_z(20.1f, 27.3f, 44.2f, 36.7f, 0.1f);
    glDepthMask(GL_TRUE);
    /* yellow at 0.4: passes where only the cleared depth or the masked
     * quads are (left), fails where the right red wrote 0.2 */
    glColor3f(1, 1, 0);
    quad_z(6.3f, 30.2f, 58.4f, 33.6f, 0.4f);
    glGetBooleanv(GL_DEPTH_WRITEMASK, &m);
    log_printf("GL_DEPTH_WRITEMASK now: %d\n", m);
    log_error("error");
    finish_frame();
    return test_finish();
}
