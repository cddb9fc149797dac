/* glRect{s,i,f,d}{,v}: axis-aligned rectangles in the current transform;
 * corners may be given in either order. glRect is a CCW polygon when
 * x1 > x2 and y1 > y2 hold in neither/both axes, so with back-face culling
 * a rectangle reversed in one axis disappears. */
#include "common.h"

int main(int argc, char **argv)
{
    static const GLshort s0[2] = {2, 34}, s1[2] = {13, 45};
    static const GLint i0[2] = {18, 34}, i1[2] = {29, 45};
    static const GLfloat f0[2] = {34.3f, 34.6f}, f1[2] = {45.7f, 45.2f};
    static const GLdouble d0[2] = {50.4, 34.3}, d1[2] = {61.6, 45.8};
    test_init(argc, argv, 64, 64);
    ortho_pixels();
    glClearColor(0.0f, 0.0f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glTranslatef(0.173f, 0.219f, 0.0f);

    glColor3f(1, 0, 0); glRects(2, 2, 13, 13);
    glColor3f(0, 1, 0); glRecti(29, 2, 18, 13);          /* reversed in x */
    glColor3f(0, 0, 1); glRectf(34.3f, 45.2f, 45.7f, 18.4f); /* reversed in y, tall */
    glColor3f(1, 1, 0); glRectd(61.6, 13.8, 50.4, 2.3);   /* reversed in both */
    glColor3f(1, 0, 1); glRectsv(s0, s1);
    glColor3f(0, 1, 1); glRectiv(i0, i1);
    glColor3f(1, 1, 1); glRectfv(f0, f1);
    glColor3f(1, 0.25f, 0); glRectdv(d0, d1);

    /* Top row with back faces culled: only the unreversed and the
     * doubly-reversed rectangles survive. */
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glColor3f(0.6f, 0.6f, 1); glRectf(2.3f, 50.3f, 13.7f, 61.6f);
    glColor3f(0.6f, 1, 0.6f); glRectf(29.7f, 50.3f, 18.3f, 61.6f);
    glColor3f(1, 0.6f, 0.6f); glRectf(34.3f, 61.6f, 45.7f, 50.3f);
    glColor3f(1, 1, 0.6f); glRectf(61.7f, 61.6f, 50.3f, 50.3f);
    glDisable(GL_CULL_FACE);

    /* A rotated rectangle: glRect goes through the modelview matrix. */
    glLoadIdentity();
    glTranslatef(23.1f, 25.3f, 0.0f);
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    glColor3f(0.6f, 0.6f, 0.6f);
    glRectf(-6.3f, -1.7f, 6.3f, 1.7f);

    log_error("after rects");
    finish_frame();
    return test_finish();
}
