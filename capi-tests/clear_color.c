/* glClearColor: several clears restricted by the scissor to bands,
 * including components outside [0, 1] (clamped) and alpha values; the
 * clear colour is logged back. */
#include "common.h"

int main(int argc, char **argv)
{
    GLfloat c[4];
    test_init(argc, argv, 64, 64);
    glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glGetFloatv(GL_COLOR_CLEAR_VALUE, c);
    log_floats("GL_COLOR_CLEAR_VALUE", c, 4);
    glEnable(GL_SCISSOR_TEST);

    glScissor(0, 8, 64, 8);
    glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glScissor(0, 16, 64, 8);
    glClearColor(0.0f, 1.0f, 0.0f, 0.2f);
    glClear(GL_COLOR_BUFFER_BIT);
    glScissor(0, 24, 64, 8);
    glClearColor(0.0f, 0.0f, 1.0f, 0.6f);
    glClear(GL_COLOR_BUFFER_BIT);
    glScissor(0, 32, 64, 8);
    glClearColor(2.0f, -1.0f, 0.8f, 3.0f);        /* clamped to 1, 0, 0.8, 1 */
    glClear(GL_COLOR_BUFFER_BIT);
    glGetFloatv(GL_COLOR_CLEAR_VALUE, c);
    log_floats("GL_COLOR_CLEAR_VALUE after out-of-range values", c, 4);
    glScissor(0, 40, 64, 8);
    glClearColor(1.0f, 1.0f, 1.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glScissor(0, 48, 64, 8);
    glClearColor(0.8f, 0.6f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    log_error("error");
    finish_frame();
    return test_finish();
}
