/* gluPickMatrix (the picked region mapped onto the viewport, sizes <= 0 do
 * nothing, an offset viewport) and gluUnProject4 (homogeneous results, the
 * depth range, a singular matrix): matrices and results logged, and a scene
 * drawn through a pick matrix. */
#include "common.h"

static void log_proj(const char *name)
{
    GLfloat m[16];
    glGetFloatv(GL_PROJECTION_MATRIX, m);
    log_matrix(name, m);
}

int main(int argc, char **argv)
{
    GLint vp[4] = {0, 0, 64, 48}, vp2[4] = {10, 20, 100, 80};
    GLdouble model[16], proj[16], o[4], zero[16];
    char b[4][32];
    int i, r;
    test_init(argc, argv, 64, 48);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPickMatrix(20.5, 30.25, 5.0, 7.0, vp);
    log_proj("pick 20.5,30.25 5x7");
    glLoadIdentity();
    gluPickMatrix(60.0, 50.0, 3.0, 3.0, vp2);
    log_proj("pick offset viewport");
    glLoadIdentity();
    gluPickMatrix(20.0, 20.0, 0.0, 5.0, vp);
    gluPickMatrix(20.0, 20.0, 5.0, -1.0, vp);
    log_proj("pick with a size <= 0 (unchanged)");
    log_error("gluPickMatrix");

    glLoadIdentity();
    gluPerspective(50.0, 64.0 / 48.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(1.0, 2.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glGetDoublev(GL_MODELVIEW_MATRIX, model);
    glGetDoublev(GL_PROJECTION_MATRIX, proj);
    {
        static const double cases[][6] = {
            {32.0, 24.0, 0.5, 1.0, 0.0, 1.0}, {10.25, 40.5, 0.1, 2.0, 0.0, 1.0},
            {60.0, 3.0, 0.9, 0.5, 0.2, 0.8}, {0.0, 0.0, 0.0, 1.0, 0.0, 1.0},
        };
        for (i = 0; i < 4; i++) {
            const double *c = cases[i];
            r = gluUnProject4(c[0], c[1], c[2], c[3], model, proj, vp, c[4], c[5], &o[0], &o[1], &o[2], &o[3]);
            log_printf("unproject4 %d: %d %s %s %s %s\n", i, r, fmt_float(b[0], 32, o[0]), fmt_float(b[1], 32, o[1]),
                       fmt_float(b[2], 32, o[2]), fmt_float(b[3], 32, o[3]));
        }
    }
    memset(zero, 0, sizeof zero);
    r = gluUnProject4(1, 1, 0.5, 1, zero, proj, vp, 0, 1, &o[0], &o[1], &o[2], &o[3]);
    log_printf("unproject4 singular: %d\n", r);

    /* A scene seen through the pick matrix of its upper-left quarter. */
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPickMatrix(16.0, 36.0, 32.0, 24.0, vp);
    glOrtho(0.0, 64.0, 0.0, 48.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(2.3f, 26.1f);
    glColor3f(0, 1, 0); glVertex2f(29.7f, 27.4f);
    glColor3f(0, 0, 1); glVertex2f(12.2f, 46.6f);
    glEnd();
    glColor3f(1, 1, 0);
    glRectf(40.3f, 2.2f, 60.6f, 20.7f); /* outside the picked region */
    log_error("end");
    finish_frame();
    return test_finish();
}
