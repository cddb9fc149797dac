/* GL_TRIANGLE_STRIP: a wavy strip, colour per vertex. */
#include "common.h"

int main(int argc, char **argv)
{
    int i;
    test_init(argc, argv, 64, 64);
    ortho_pixels();
    glClearColor(0.2f, 0.2f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i < 10; i++) {
        float x = 3.37f + i * 6.29f;
        float y = (i & 1) ? 44.13f + 6.0f * sinf(i * 0.7f) : 12.71f + 5.0f * cosf(i * 0.9f);
        glColor3f(i / 9.0f, (i & 1) ? 1.0f : 0.2f, 1.0f - i / 9.0f);
        glVertex2f(x, y);
    }
    glEnd();
    log_error("after strip");
    finish_frame();
    return test_finish();
}
