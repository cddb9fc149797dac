/* The eight depth functions. In each panel a reference quad at window
 * depth 0.5 is drawn (GL_ALWAYS), then with the function under test a
 * quad at depth 0.25 (left third), one at 0.5 (middle, the same plane as the
 * reference, so equal depths) and one at 0.75 (right third). */
#include "common.h"

int main(int argc, char **argv)
{
    static const GLenum funcs[8] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL,
                                    GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
    int i;
    test_init(argc, argv, 96, 48);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 96.0, 0.0, 48.0, 0.0, -1.0); /* z = depth in [0, 1] */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    for (i = 0; i < 8; i++) {
        float x = (i % 4) * 24.0f + 1.3f, y = (i / 4) * 24.0f + 1.3f;
        glDepthFunc(GL_ALWAYS);
        glColor3f(0.2f, 0.2f, 0.6f);
        quad_z(x, y, x + 21.4f, y + 21.4f, 0.5f);
        glDepthFunc(funcs[i]);
        glColor3f(1, 0, 0);
        quad_z(x + 0.4f, y + 3.3f, x + 7.1f, y + 18.1f, 0.25f);
        glColor3f(0, 1, 0);
        quad_z(x + 7.1f, y + 3.3f, x + 14.3f, y + 18.1f, 0.5f);
        glColor3f(1, 1, 0);
        quad_z(x + 14.3f, y + 3.3f, x + 21.1f, y + 18.1f, 0.75f);
    }
    {
        GLint f = 0;
        glGetIntegerv(GL_DEPTH_FUNC, &f);
        log_printf("GL_DEPTH_FUNC is GL_ALWAYS: %s\n", f == GL_ALWAYS ? "yes" : "no");
    }
    glDepthFunc(GL_ZERO);
    log_error("glDepthFunc(GL_ZERO)");
    finish_frame();
    return test_finish();
}
