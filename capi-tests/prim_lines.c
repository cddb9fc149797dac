/* GL_LINES: independent lines in all octants, smooth-shaded. */
#include "common.h"

int main(int argc, char **argv)
{
    int i;
    test_init(argc, argv, 64, 64);
    ortho_pixels();
    glClearColor(0.0f, 0.0f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_LINES);
    for (i = 0; i < 12; i++) {
        float a = 0.13f + i * 0.5236f;
        glColor3f(1.0f, 1.0f, 0.0f);
        glVertex2f(32.21f + 6.0f * cosf(a), 31.83f + 6.0f * sinf(a));
        glColor3f(0.0f, 1.0f, 1.0f);
        glVertex2f(32.21f + 28.0f * cosf(a), 31.83f + 28.0f * sinf(a));
    }
    glEnd();
    log_error("after lines");
    finish_frame();
    return test_finish();
}
