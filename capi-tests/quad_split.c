/* How quad strips and polygons are split into triangles, visible through
 * smooth colours that are not affine in position (the spec leaves the split
 * open; Mesa's split is the reference): a GL_QUAD_STRIP quad along
 * v(2i)-v(2i+3), a 4-vertex GL_POLYGON as a fan from v0; the strip is drawn
 * once convex, once as a bow-tie. (GL_QUADS is left out: softpipe splits it
 * along v1-v3, llvmpipe along v0-v2.) */
#include "common.h"

static void corner(int i)
{
    static const float c[4][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, 0}};
    glColor3fv(c[i]);
}

int main(int argc, char **argv)
{
    test_init(argc, argv, 96, 64);
    ortho_pixels();
    glClearColor(0.3f, 0.3f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    /* convex, bottom row */
    glBegin(GL_QUAD_STRIP);
    corner(0); glVertex2f(34.3f, 2.2f);
    corner(1); glVertex2f(61.6f, 2.7f);
    corner(2); glVertex2f(34.8f, 29.4f);
    corner(3); glVertex2f(61.2f, 29.9f);
    glEnd();
    glBegin(GL_POLYGON);
    corner(0); glVertex2f(66.3f, 2.2f);
    corner(1); glVertex2f(93.6f, 2.7f);
    corner(2); glVertex2f(93.2f, 29.9f);
    corner(3); glVertex2f(66.8f, 29.4f);
    glEnd();

    /* bow-tie, top row: which wedge is filled depends on the diagonal */
    glBegin(GL_QUAD_STRIP);
    corner(0); glVertex2f(34.3f, 34.2f);
    corner(1); glVertex2f(61.6f, 34.7f);
    corner(2); glVertex2f(61.2f, 61.9f);
    corner(3); glVertex2f(34.8f, 61.4f);
    glEnd();
    log_error("after quads");
    finish_frame();
    return test_finish();
}
