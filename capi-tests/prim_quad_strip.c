/* GL_QUAD_STRIP: a bent ribbon of four quads (colours affine in position,
 * so the split into triangles does not matter); a trailing odd vertex is
 * ignored. */
#include "common.h"

int main(int argc, char **argv)
{
    int i;
    test_init(argc, argv, 64, 64);
    ortho_pixels();
    glClearColor(0.0f, 0.0f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i < 5; i++) {
        float x = 4.31f + i * 13.73f;
        float y = 10.17f + (i & 1) * 9.3f + i * 3.1f;
        affine_vertex(x, y);
        affine_vertex(x + 1.7f, y + 22.61f);
    }
    affine_vertex(62.0f, 2.0f);
    glEnd();
    log_error("after quad strip");
    finish_frame();
    return test_finish();
}
