/* GL_LINE_STRIP: a zig-zag strip with a colour per vertex. */
#include "common.h"

int main(int argc, char **argv)
{
    int i;
    test_init(argc, argv, 64, 64);
    ortho_pixels();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i < 9; i++) {
        glColor3f((i % 3) == 0, (i % 3) == 1, (i % 3) == 2);
        glVertex2f(5.37f + i * 6.71f, (i & 1) ? 52.23f : 9.61f + i * 1.3f);
    }
    glEnd();
    /* A second strip of a single vertex draws nothing. */
    glBegin(GL_LINE_STRIP);
    glVertex2f(30.3f, 30.3f);
    glEnd();
    log_error("after strips");
    finish_frame();
    return test_finish();
}
