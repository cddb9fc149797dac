/* Flat vs smooth shading of lit geometry: the left column is GL_FLAT, the
 * right GL_SMOOTH, with the same geometry in each row (64x64 panels, rows
 * bottom to top):
 *  0: a coarse gluSphere (quad strips and triangle fans) with a specular
 *     highlight;
 *  1: separate triangles and a triangle strip whose vertices have very
 *     different normals (flat: the lit colour of the last vertex of each
 *     triangle);
 *  2: a GL_POLYGON (flat: its first vertex), a GL_QUAD_STRIP and GL_QUADS
 *     (flat: the last vertex of each quad; the quad has one normal and a
 *     per-vertex diffuse material affine in the position and no
 *     specular, staying below 1, as softpipe and
 *     llvmpipe split GL_QUADS differently) and lit GL_LINE_STRIPs (flat: the
 *     last vertex of each segment).
 * Two white directional lights, diffuse + specular. */
#include "common.h"

static void setv(GLfloat *v, float a, float b, float c, float d)
{
    v[0] = a;
    v[1] = b;
    v[2] = c;
    v[3] = d;
}

static void unit_normal(float x, float y, float z)
{
    float s = 1.0f / sqrtf(x * x + y * y + z * z);
    glNormal3f(x * s, y * s, z * s);
}

static void panel(int col, int row, int perspective)
{
    glViewport(col * 64, row * 64, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (perspective)
        gluPerspective(36.0, 1.0, 1.0, 20.0);
    else
        glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    GLUquadric *q;
    GLfloat v[4];
    GLint iv[1];
    int col, i;
    test_init(argc, argv, 128, 192);
    glClearColor(0.05f, 0.05f, 0.05f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    setv(v, -0.5f, 0.7f, 1.0f, 0.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, v);
    setv(v, 0.8f, 0.8f, 0.8f, 1.0f);
    glLightfv(GL_LIGHT0, GL_SPECULAR, v);
    setv(v, 0.9f, -0.2f, 0.6f, 0.0f);
    glLightfv(GL_LIGHT1, GL_POSITION, v);
    setv(v, 0.3f, 0.3f, 0.6f, 1.0f);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, v);
    setv(v, 0.7f, 0.45f, 0.2f, 1.0f);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, v);
    setv(v, 0.7f, 0.7f, 0.7f, 1.0f);
    glMaterialfv(GL_FRONT, GL_SPECULAR, v);
    glMaterialf(GL_FRONT, GL_SHININESS, 15.0f);
    q = gluNewQuadric();

    for (col = 0; col < 2; col++) {
        glShadeModel(col == 0 ? GL_FLAT : GL_SMOOTH);

        /* Row 0: a coarse sphere. */
        panel(col, 0, 1);
        glEnable(GL_DEPTH_TEST);
        glTranslatef(0.02f, 0.01f, -5.0f);
        glRotatef(-70.0f, 1.0f, 0.0f, 0.0f);
        glRotatef(11.0f, 0.0f, 0.0f, 1.0f);
        gluSphere(q, 1.35, 14, 9);
        glDisable(GL_DEPTH_TEST);

        /* Row 1: triangles and a strip with very different normals. */
        panel(col, 1, 0);
        glBegin(GL_TRIANGLES);
        unit_normal(-0.8f, 0.1f, 1.0f);
        glVertex2f(-0.93f, 0.07f);
        unit_normal(0.1f, -0.9f, 1.0f);
        glVertex2f(-0.07f, 0.11f);
        unit_normal(0.7f, 0.8f, 0.6f);
        glVertex2f(-0.51f, 0.91f);
        unit_normal(0.9f, 0.9f, 1.0f);
        glVertex2f(0.08f, 0.09f);
        unit_normal(-0.2f, 0.3f, 1.0f);
        glVertex2f(0.94f, 0.13f);
        unit_normal(0.1f, -0.8f, 0.3f);
        glVertex2f(0.49f, 0.93f);
        glEnd();
        glBegin(GL_TRIANGLE_STRIP);
        for (i = 0; i < 8; i++) {
            float x = -0.92f + 1.84f * (i / 2) / 3.0f + 0.013f * i, y = (i & 1) ? -0.08f : -0.91f;
            unit_normal(0.9f * sinf(1.7f * i), 0.8f * cosf(2.3f * i), 1.0f);
            glVertex2f(x, y);
        }
        glEnd();

        /* Row 2: polygon, quads, quad strip, line strip. */
        panel(col, 2, 0);
        glBegin(GL_POLYGON);
        for (i = 0; i < 5; i++) {
            float a = 0.4f + 6.2831853f * i / 5.0f;
            unit_normal(0.5f * cosf(1.3f * i), 0.5f * sinf(2.1f * i), 1.0f);
            glVertex2f(-0.5f + 0.42f * cosf(a), 0.5f + 0.42f * sinf(a));
        }
        glEnd();
        /* GL_QUADS: one normal, a per-vertex diffuse colour affine in the
         * position (softpipe and llvmpipe split GL_QUADS along different
         * diagonals, so smooth quads need affine colours). */
        unit_normal(-0.2f, 0.3f, 1.0f);
        setv(v, 0.0f, 0.0f, 0.0f, 1.0f);
        glMaterialfv(GL_FRONT, GL_SPECULAR, v);
        glBegin(GL_QUADS);
        for (i = 0; i < 4; i++) {
            static const float qx[4] = {0.07f, 0.91f, 0.93f, 0.09f}, qy[4] = {0.11f, 0.09f, 0.89f, 0.92f};
            setv(v, 0.1f + 0.5f * qx[i], 0.6f - 0.5f * qy[i], 0.15f + 0.2f * qx[i] + 0.3f * qy[i], 1.0f);
            glMaterialfv(GL_FRONT, GL_DIFFUSE, v);
            glVertex2f(qx[i], qy[i]);
        }
        glEnd();
        setv(v, 0.7f, 0.45f, 0.2f, 1.0f);
        glMaterialfv(GL_FRONT, GL_DIFFUSE, v);
        setv(v, 0.7f, 0.7f, 0.7f, 1.0f);
        glMaterialfv(GL_FRONT, GL_SPECULAR, v);
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i < 6; i++) {
            float x = -0.93f + 0.37f * (i / 2) + 0.011f * i, y = (i & 1) ? -0.09f : -0.52f;
            unit_normal(0.6f * cosf(1.9f * i), 0.6f * sinf(1.1f * i), 1.0f);
            glVertex2f(x, y);
        }
        glEnd();
        glBegin(GL_LINE_STRIP);
        for (i = 0; i < 6; i++) {
            unit_normal(0.8f * sinf(2.0f * i), 0.3f, 1.0f - 0.1f * i);
            glVertex2f(0.11f + 0.16f * i, (i & 1) ? -0.23f : -0.81f);
        }
        glEnd();
        glBegin(GL_LINE_STRIP);
        for (i = 0; i < 4; i++) {
            unit_normal(-0.8f * sinf(2.0f * i), 0.5f, 0.5f + 0.1f * i);
            glVertex2f(-0.91f + 0.29f * i, -0.73f + 0.07f * i);
        }
        glEnd();
    }
    glGetIntegerv(GL_SHADE_MODEL, iv);
    log_printf("GL_SHADE_MODEL is GL_SMOOTH: %s\n", iv[0] == GL_SMOOTH ? "yes" : "no");
    log_error("error");
    gluDeleteQuadric(q);
    finish_frame();
    return test_finish();
}
