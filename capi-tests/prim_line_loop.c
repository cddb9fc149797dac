/* GL_LINE_LOOP: a pentagon and a triangle loop; the closing segment is drawn. */
#include "common.h"

int main(int argc, char **argv)
{
    int i;
    test_init(argc, argv, 64, 64);
    ortho_pixels();
    glClearColor(0.2f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_LINE_LOOP);
    for (i = 0; i < 5; i++) {
        float a = 0.31f + i * 1.2566f;
        glColor3f(1.0f, i / 4.0f, 0.0f);
        glVertex2f(22.13f + 17.0f * cosf(a), 40.27f + 17.0f * sinf(a));
    }
    glEnd();
    glColor3f(0.0f, 1.0f, 0.0f);
    glBegin(GL_LINE_LOOP);
    glVertex2f(40.37f, 4.21f);
    glVertex2f(60.71f, 10.63f);
    glVertex2f(47.19f, 27.83f);
    glEnd();
    log_error("after loops");
    finish_frame();
    return test_finish();
}
