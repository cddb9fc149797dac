/* glClear with different masks: only the colour, only the depth, both,
 * and an invalid bit (GL_INVALID_VALUE, nothing cleared). The depth buffer
 * content is made visible by drawing quads afterwards. */
#include "common.h"

int main(int argc, char **argv)
{
    test_init(argc, argv, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 64.0, 0.0, 64.0, 0.0, -1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);

    glClearColor(0.2f, 0.0f, 0.0f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor3f(0, 1, 0);
    quad_z(4.3f, 4.3f, 59.7f, 59.4f, 0.3f);          /* depth 0.3 in the middle */

    glClearColor(0.0f, 0.0f, 0.4f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);                   /* colour only: depth keeps 0.3 */
    glColor3f(1, 1, 0);
    quad_z(8.3f, 8.3f, 30.7f, 55.4f, 0.6f);         /* hidden except outside the green */
    glColor3f(1, 0, 1);
    quad_z(34.3f, 8.3f, 55.7f, 55.4f, 0.2f);        /* visible */

    glClear(GL_DEPTH_BUFFER_BIT);                   /* depth only: colour kept */
    glColor3f(0, 1, 1);
    quad_z(14.3f, 20.3f, 48.7f, 30.4f, 0.9f);        /* visible everywhere now */

    glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | 0x00008000);       /* invalid bit: no effect */
    log_error("glClear with an invalid bit");
    glClear(GL_STENCIL_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    log_error("glClear(stencil|depth)");
    glColor3f(1, 1, 1);
    quad_z(20.3f, 40.3f, 42.7f, 46.4f, 0.95f);
    finish_frame();
    return test_finish();
}
