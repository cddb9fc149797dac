/* glVertex2/3/4 in all types and vector forms, including w != 1 (w = 2,
 * w = 0.5, and w < 0 on every vertex, which is clipped away entirely). */
#include "common.h"

static void next_cell(int i)
{
    glLoadIdentity();
    /* A sub-pixel offset keeps integer vertices off pixel centres' ties. */
    glTranslatef(2.137f + (i % 4) * 16.0f, 2.271f + (i / 4) * 16.0f, 0.0f);
}

int main(int argc, char **argv)
{
    static const GLshort sv[3][4] = {{0, 0, 0, 1}, {11, 1, 0, 1}, {3, 12, 0, 1}};
    static const GLint iv[3][4] = {{0, 0, 0, 1}, {11, 1, 0, 1}, {3, 12, 0, 1}};
    static const GLfloat fv[3][4] = {{0.3f, 0.2f, 0, 1}, {11.6f, 1.3f, 0, 1}, {3.1f, 12.4f, 0, 1}};
    static const GLdouble dv[3][4] = {{0.3, 0.2, 0, 1}, {11.6, 1.3, 0, 1}, {3.1, 12.4, 0, 1}};
    int k, c = 0;
    test_init(argc, argv, 64, 64);
    ortho_pixels();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    /* Row 0: glVertex2{s,i,f,d} */
    next_cell(c++); glColor3f(1, 0, 0);
    glBegin(GL_TRIANGLES); for (k = 0; k < 3; k++) glVertex2s(sv[k][0], sv[k][1]); glEnd();
    next_cell(c++); glColor3f(0, 1, 0);
    glBegin(GL_TRIANGLES); for (k = 0; k < 3; k++) glVertex2i(iv[k][0], iv[k][1]); glEnd();
    next_cell(c++); glColor3f(0, 0, 1);
    glBegin(GL_TRIANGLES); for (k = 0; k < 3; k++) glVertex2f(fv[k][0], fv[k][1]); glEnd();
    next_cell(c++); glColor3f(1, 1, 0);
    glBegin(GL_TRIANGLES); for (k = 0; k < 3; k++) glVertex2d(dv[k][0], dv[k][1]); glEnd();

    /* Row 1: vector forms glVertex2sv, 3iv, 3fv, 4dv */
    next_cell(c++); glColor3f(1, 0, 1);
    glBegin(GL_TRIANGLES); for (k = 0; k < 3; k++) glVertex2sv(sv[k]); glEnd();
    next_cell(c++); glColor3f(0, 1, 1);
    glBegin(GL_TRIANGLES); for (k = 0; k < 3; k++) glVertex3iv(iv[k]); glEnd();
    next_cell(c++); glColor3f(1, 1, 1);
    glBegin(GL_TRIANGLES); for (k = 0; k < 3; k++) glVertex3fv(fv[k]); glEnd();
    next_cell(c++); glColor3f(1, 0.25f, 0);
    glBegin(GL_TRIANGLES); for (k = 0; k < 3; k++) glVertex4dv(dv[k]); glEnd();

    /* Row 2: glVertex3{s,d} with z inside the clip volume, glVertex4{f,s} */
    next_cell(c++); glColor3f(0.25f, 1, 0);
    glBegin(GL_TRIANGLES); for (k = 0; k < 3; k++) glVertex3s(sv[k][0], sv[k][1], 0); glEnd();
    next_cell(c++); glColor3f(0, 0.25f, 1);
    glBegin(GL_TRIANGLES); for (k = 0; k < 3; k++) glVertex3d(dv[k][0], dv[k][1], 0.5); glEnd();
    next_cell(c++); glColor3f(1, 0, 0.25f);
    glBegin(GL_TRIANGLES); for (k = 0; k < 3; k++) glVertex4f(fv[k][0], fv[k][1], 0.0f, 1.0f); glEnd();
    next_cell(c++); glColor3f(0.75f, 0.75f, 0.25f);
    glBegin(GL_TRIANGLES); for (k = 0; k < 3; k++) glVertex4s(sv[k][0], sv[k][1], 0, 1); glEnd();

    /* Row 3: homogeneous w. The cell translation is applied in object
     * space, so with w != 1 it is scaled by w as well: draw without it. */
    glLoadIdentity();
    glColor3f(1, 0.75f, 0.75f);
    glBegin(GL_TRIANGLES); /* w = 2, same place as the first cell moved up */
    for (k = 0; k < 3; k++)
        glVertex4f(2.0f * (fv[k][0] + 2.137f), 2.0f * (fv[k][1] + 50.271f), 0.0f, 2.0f);
    glEnd();
    glColor3f(0.75f, 1, 0.75f);
    glBegin(GL_TRIANGLES); /* w = 0.5 */
    for (k = 0; k < 3; k++)
        glVertex4f(0.5f * (fv[k][0] + 18.137f), 0.5f * (fv[k][1] + 50.271f), 0.0f, 0.5f);
    glEnd();
    glColor3f(0.75f, 0.75f, 1);
    glBegin(GL_TRIANGLES); /* w = 4 with a perspective-like shrink: x/w */
    glVertex4d(4.0 * 34.3, 4.0 * 50.2, 0.0, 4.0);
    glVertex4d(4.0 * 45.6, 4.0 * 51.3, 0.0, 4.0);
    glVertex4d(4.0 * 37.1, 4.0 * 62.4, 0.0, 4.0);
    glEnd();
    glColor3f(1, 1, 1);
    glBegin(GL_TRIANGLES); /* w < 0 on every vertex: outside the clip volume */
    glVertex4f(-50.3f, -50.2f, 0.0f, -1.0f);
    glVertex4f(-61.6f, -51.3f, 0.0f, -1.0f);
    glVertex4f(-53.1f, -62.4f, 0.0f, -1.0f);
    glEnd();

    log_error("after vertices");
    finish_frame();
    return test_finish();
}
