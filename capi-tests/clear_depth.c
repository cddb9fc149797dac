/* glClearDepth: clearing the depth buffer to 0.5 (and values outside
 * [0, 1], which are clamped) decides which quads pass GL_LESS. */
#include "common.h"

int main(int argc, char **argv)
{
    GLfloat v = -1.0f;
    char t[32];
    test_init(argc, argv, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 64.0, 0.0, 64.0, 0.0, -1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.0f, 0.0f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);

    glClearDepth(0.5);
    glClear(GL_DEPTH_BUFFER_BIT);
    glGetFloatv(GL_DEPTH_CLEAR_VALUE, &v);
    log_printf("GL_DEPTH_CLEAR_VALUE: %s\n", fmt_float(t, sizeof t, v));
    glColor3f(1, 0, 0);
    quad_z(3.3f, 3.3f, 20.7f, 28.4f, 0.3f); /* passes */
    glColor3f(0, 1, 0);
    quad_z(23.3f, 3.3f, 40.7f, 28.4f, 0.7f); /* fails */

    glClearDepth(2.0);                     /* clamped to 1 */
    glGetFloatv(GL_DEPTH_CLEAR_VALUE, &v);
    log_printf("GL_DEPTH_CLEAR_VALUE after 2.0: %s\n", fmt_float(t, sizeof t, v));
    glClear(GL_DEPTH_BUFFER_BIT);
    glColor3f(0, 0, 1);
    quad_z(43.3f, 3.3f, 60.7f, 28.4f, 0.95f); /* passes */

    glClearDepth(-1.0);                    /* clamped to 0: nothing passes LESS */
    glClear(GL_DEPTH_BUFFER_BIT);
    glColor3f(1, 1, 1);
    quad_z(3.3f, 35.3f, 60.7f, 60.4f, 0.0f);
    glDepthFunc(GL_LEQUAL);                /* depth 0 passes LEQUAL against 0 */
    glColor3f(1, 1, 0);
    quad_z(13.3f, 40.3f, 50.7f, 55.4f, 0.0f);
    log_error("error");
    finish_frame();
    return test_finish();
}
