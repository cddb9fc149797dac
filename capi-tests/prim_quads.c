/* GL_QUADS: convex quads, one rotated, colour per vertex (an affine
 * function of position, so the split into triangles does not matter);
 * a trailing incomplete quad is ignored. */
#include "common.h"

int main(int argc, char **argv)
{
    test_init(argc, argv, 64, 64);
    ortho_pixels();
    glClearColor(0.2f, 0.0f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    affine_vertex(3.23f, 3.41f);
    affine_vertex(27.71f, 4.13f);
    affine_vertex(26.37f, 26.89f);
    affine_vertex(4.61f, 25.17f);

    affine_vertex(46.13f, 33.29f);
    affine_vertex(60.83f, 47.31f);
    affine_vertex(46.71f, 61.67f);
    affine_vertex(32.27f, 47.93f);

    affine_vertex(40.0f, 3.0f);
    affine_vertex(60.0f, 3.0f);
    affine_vertex(50.0f, 20.0f);
    glEnd();
    log_error("after quads");
    finish_frame();
    return test_finish();
}
