/* GL_TRIANGLE_FAN: a fan around an off-centre hub. */
#include "common.h"

int main(int argc, char **argv)
{
    int i;
    test_init(argc, argv, 64, 64);
    ortho_pixels();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1, 1, 1);
    glVertex2f(29.37f, 33.71f);
    for (i = 0; i <= 7; i++) {
        float a = 0.21f + i * 0.7854f;
        float r = (i & 1) ? 27.3f : 19.1f;
        glColor3f((i % 3) == 0, (i % 3) == 1, (i % 3) == 2);
        glVertex2f(29.37f + r * cosf(a), 33.71f + r * sinf(a));
    }
    glEnd();
    log_error("after fan");
    finish_frame();
    return test_finish();
}
