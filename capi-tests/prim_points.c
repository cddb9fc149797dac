/* GL_POINTS: a grid of size-1 points in different colours. */
#include "common.h"

int main(int argc, char **argv)
{
    int i, j;
    test_init(argc, argv, 64, 64);
    ortho_pixels();
    glClearColor(0.2f, 0.2f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_POINTS);
    for (j = 0; j < 8; j++) {
        for (i = 0; i < 8; i++) {
            glColor3f(i / 7.0f, j / 7.0f, 1.0f - i / 7.0f);
            glVertex2f(4.3f + i * 7.61f, 3.7f + j * 7.23f);
        }
    }
    glEnd();
    log_error("after points");
    finish_frame();
    return test_finish();
}
