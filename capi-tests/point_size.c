/* Non-antialiased points of size 1, 3, 4 and 7 at several sub-pixel
 * positions (an odd size centres the square on the pixel centre, an even
 * size on the nearest pixel corner), set up with gluOrtho2D. Invalid sizes
 * are GL_INVALID_VALUE and leave the size unchanged. */
#include "common.h"

int main(int argc, char **argv)
{
    static const float sizes[4] = {1.0f, 3.0f, 4.0f, 7.0f};
    static const float fx[4] = {0.3f, 0.7f, 0.2f, 0.6f};
    static const float fy[4] = {0.4f, 0.8f, 0.65f, 0.15f};
    int i, j;
    GLfloat s = 0.0f;
    char t[32];
    test_init(argc, argv, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, 64.0, 0.0, 64.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.0f, 0.0f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    for (j = 0; j < 4; j++) {
        glPointSize(sizes[j]);
        glBegin(GL_POINTS);
        for (i = 0; i < 4; i++) {
            glColor3f(j == 0 || j == 3, j == 1 || j == 3, j == 2 || i == 3);
            glVertex2f(6.0f + i * 15.0f + fx[i], 6.0f + j * 15.0f + fy[(i + j) % 4]);
        }
        glEnd();
    }
    glGetFloatv(GL_POINT_SIZE, &s);
    log_printf("GL_POINT_SIZE: %s\n", fmt_float(t, sizeof t, s));
    glPointSize(0.0f);
    log_error("glPointSize(0)");
    glPointSize(-2.0f);
    log_error("glPointSize(-2)");
    glGetFloatv(GL_POINT_SIZE, &s);
    log_printf("GL_POINT_SIZE unchanged: %s\n", fmt_float(t, sizeof t, s));
    finish_frame();
    return test_finish();
}
