/* GL_POLYGON: a convex heptagon and a small pentagon (colours affine in
 * position, so the triangulation does not matter). */
#include "common.h"

int main(int argc, char **argv)
{
    int i;
    test_init(argc, argv, 64, 64);
    ortho_pixels();
    glClearColor(0.2f, 0.2f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_POLYGON);
    for (i = 0; i < 7; i++) {
        float a = 0.17f + i * 0.8976f;
        affine_vertex(31.63f + 24.3f * cosf(a), 32.29f + 22.1f * sinf(a));
    }
    glEnd();
    glColor3f(1.0f, 0.0f, 0.0f);
    glBegin(GL_POLYGON);
    for (i = 0; i < 5; i++) {
        float a = 0.41f + i * 1.2566f;
        glVertex2f(54.37f + 6.3f * cosf(a), 8.71f + 6.3f * sinf(a));
    }
    glEnd();
    log_error("after polygon");
    finish_frame();
    return test_finish();
}
