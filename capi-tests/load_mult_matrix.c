/* glLoadMatrix{f,d}, glMultMatrix{f,d}, glLoadTransposeMatrix{f,d},
 * glMultTransposeMatrix{f,d}: the same shear+translate transform reached six
 * ways draws the same triangle in six cells; the resulting modelview
 * matrices are logged. */
#include "common.h"

/* Column-major: x' = 2x + 0.5y + tx, y' = 0.25x + 1.5y + ty */
static void make(GLfloat *m, float tx, float ty)
{
    static const GLfloat base[16] = {2.0f, 0.25f, 0, 0, 0.5f, 1.5f, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    memcpy(m, base, sizeof base);
    m[12] = tx;
    m[13] = ty;
}

static void transpose(GLfloat *t, const GLfloat *m)
{
    int r, c;
    for (r = 0; r < 4; r++)
        for (c = 0; c < 4; c++)
            t[r * 4 + c] = m[c * 4 + r];
}

static void to_double(GLdouble *d, const GLfloat *m)
{
    int i;
    for (i = 0; i < 16; i++)
        d[i] = m[i];
}

static void shape(float r, float g, float b)
{
    glColor3f(r, g, b);
    glBegin(GL_TRIANGLES);
    glVertex2f(0.3f, 0.2f);
    glVertex2f(6.1f, 0.7f);
    glVertex2f(0.9f, 9.3f);
    glEnd();
}

static void log_mv(const char *label)
{
    GLfloat m[16];
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    log_matrix(label, m);
}

int main(int argc, char **argv)
{
    GLfloat m[16], t[16], tr[16];
    GLdouble d[16];
    test_init(argc, argv, 96, 64);
    ortho_pixels();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    make(m, 3.13f, 4.27f);
    glLoadMatrixf(m);
    shape(1, 0, 0);
    log_mv("glLoadMatrixf");

    make(m, 35.13f, 4.27f);
    to_double(d, m);
    glLoadMatrixd(d);
    shape(0, 1, 0);
    log_mv("glLoadMatrixd");

    /* translate, then multiply by the linear part */
    make(m, 0.0f, 0.0f);
    glLoadIdentity();
    glTranslatef(67.13f, 4.27f, 0.0f);
    glMultMatrixf(m);
    shape(0, 0, 1);
    log_mv("glMultMatrixf");

    make(m, 0.0f, 0.0f);
    to_double(d, m);
    glLoadIdentity();
    glTranslated(3.13, 36.27, 0.0);
    glMultMatrixd(d);
    shape(1, 1, 0);
    log_mv("glMultMatrixd");

    make(m, 35.13f, 36.27f);
    transpose(t, m);
    glLoadTransposeMatrixf(t);
    shape(1, 0, 1);
    log_mv("glLoadTransposeMatrixf");

    /* a translation given as a row-major matrix, times a transposed shear */
    make(m, 0.0f, 0.0f);
    transpose(t, m);
    {
        static const GLfloat tr0[16] = {1, 0, 0, 67.13f, 0, 1, 0, 36.27f, 0, 0, 1, 0, 0, 0, 0, 1};
        memcpy(tr, tr0, sizeof tr);
    }
    {
        GLdouble td[16];
        int i;
        for (i = 0; i < 16; i++)
            td[i] = tr[i];
        glLoadIdentity();
        glMultTransposeMatrixd(td);
    }
    glMultTransposeMatrixf(t);
    shape(0, 1, 1);
    log_mv("glMultTransposeMatrixd then glMultTransposeMatrixf");

    {
        GLdouble td[16];
        int i;
        make(m, 1.0f, 2.0f);
        transpose(t, m);
        for (i = 0; i < 16; i++)
            td[i] = t[i];
        glLoadTransposeMatrixd(td);
        log_mv("glLoadTransposeMatrixd");
    }

    log_error("after matrices");
    finish_frame();
    return test_finish();
}
