/* glMaterial between glBegin and glEnd: the material changes per vertex
 * and applies to the vertices that follow. Six 64x64 panels (bottom row left
 * to right, then the top row), orthographic, one white directional light:
 *  0: triangle strips with glMaterialfv(GL_FRONT, GL_DIFFUSE) at every vertex
 *     (unit normals bulging like a dome);
 *  1: separate triangles, every other one back-facing, with
 *     glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE) per vertex
 *     under two-sided lighting;
 *  2: per-vertex GL_EMISSION and GL_SPECULAR, and GL_SHININESS per strip;
 *  3: materials set at a few vertices only (the rest inherit them);
 *  4: glColor per vertex with GL_COLOR_MATERIAL (GL_FRONT, GL_DIFFUSE) and a
 *     per-vertex glMaterialfv(GL_FRONT, GL_SPECULAR) in the same glBegin;
 *  5: GL_QUADS and a GL_POLYGON with a per-vertex diffuse colour affine in
 *     the position and one normal (the lit colour is affine, so the split
 *     into triangles does not matter).
 * The log has the material glGetMaterialfv returns after the glEnds.
 *
 * Per-vertex glMaterial(GL_BACK, ...) of the ambient, diffuse or specular
 * colour is wrong in Mesa 22 (only the red channel is used), so the
 * two-sided panel changes GL_FRONT_AND_BACK. */
#include "common.h"

static void setv(GLfloat *v, float a, float b, float c, float d)
{
    v[0] = a;
    v[1] = b;
    v[2] = c;
    v[3] = d;
}

static void mat(GLenum face, GLenum pname, float a, float b, float c, float d)
{
    GLfloat v[4];
    setv(v, a, b, c, d);
    glMaterialfv(face, pname, v);
}

static void panel(int i)
{
    glViewport((i % 3) * 64, (i / 3) * 64, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void reset_materials(void)
{
    mat(GL_FRONT_AND_BACK, GL_AMBIENT, 0.2f, 0.2f, 0.2f, 1.0f);
    mat(GL_FRONT_AND_BACK, GL_DIFFUSE, 0.8f, 0.8f, 0.8f, 1.0f);
    mat(GL_FRONT_AND_BACK, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
    mat(GL_FRONT_AND_BACK, GL_EMISSION, 0.0f, 0.0f, 0.0f, 1.0f);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 0.0f);
}

static void dome_normal(float x, float y)
{
    float nx = 0.7f * x, ny = 0.7f * y, s = 1.0f / sqrtf(nx * nx + ny * ny + 1.0f);
    glNormal3f(nx * s, ny * s, s);
}

int main(int argc, char **argv)
{
    const int n = 10;
    GLfloat v[4];
    int i, j, k;
    test_init(argc, argv, 192, 128);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    setv(v, 0.3f, 0.35f, 1.0f, 0.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, v);
    setv(v, 0.2f, 0.2f, 0.2f, 1.0f);
    glLightfv(GL_LIGHT0, GL_AMBIENT, v);

    /* 0: per-vertex diffuse on triangle strips. */
    panel(0);
    reset_materials();
    for (j = 0; j < n; j++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (i = 0; i <= n; i++) {
            for (k = 1; k >= 0; k--) {
                float x = -0.93f + 1.86f * i / n + 0.003f, y = -0.93f + 1.86f * (j + k) / n + 0.002f;
                mat(GL_FRONT, GL_DIFFUSE, 0.5f + 0.45f * x, 0.5f - 0.4f * x * y, 0.5f + 0.45f * y,
                    0.6f + 0.3f * x);
                dome_normal(x, y);
                glVertex2f(x, y);
            }
        }
        glEnd();
    }
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, v);
    log_floats("panel 0: GL_FRONT GL_DIFFUSE after glEnd", v, 4);
    glGetMaterialfv(GL_BACK, GL_DIFFUSE, v);
    log_floats("panel 0: GL_BACK GL_DIFFUSE after glEnd", v, 4);

    /* 1: separate triangles, two-sided, FRONT_AND_BACK ambient and diffuse. */
    panel(1);
    reset_materials();
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glBegin(GL_TRIANGLES);
    for (j = 0; j < 4; j++) {
        for (i = 0; i < 4; i++) {
            float x0 = -0.95f + 0.475f * i + 0.004f, y0 = -0.95f + 0.475f * j + 0.003f;
            float x1 = x0 + 0.45f, y1 = y0 + 0.45f;
            int back = (i + j) & 1;
            glNormal3f(0.0f, 0.0f, back ? -1.0f : 1.0f);
            mat(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, 0.9f, 0.2f + 0.2f * i, 0.1f, 1.0f);
            glVertex2f(x0, y0);
            mat(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, 0.1f, 0.9f, 0.2f + 0.2f * j, 0.8f);
            glVertex2f(back ? x0 : x1, back ? y1 : y0);
            mat(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, 0.2f, 0.3f, 0.95f, 0.6f);
            glVertex2f(back ? x1 : x0, back ? y0 : y1);
        }
    }
    glEnd();
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    glGetMaterialfv(GL_BACK, GL_AMBIENT, v);
    log_floats("panel 1: GL_BACK GL_AMBIENT after glEnd", v, 4);
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, v);
    log_floats("panel 1: GL_FRONT GL_DIFFUSE after glEnd", v, 4);

    /* 2: per-vertex emission and specular, shininess per strip. */
    panel(2);
    reset_materials();
    mat(GL_FRONT, GL_DIFFUSE, 0.3f, 0.3f, 0.35f, 1.0f);
    for (j = 0; j < n; j++) {
        glBegin(GL_TRIANGLE_STRIP);
        glMaterialf(GL_FRONT, GL_SHININESS, 4.0f + 6.0f * j);
        for (i = 0; i <= n; i++) {
            for (k = 1; k >= 0; k--) {
                float x = -0.93f + 1.86f * i / n + 0.003f, y = -0.93f + 1.86f * (j + k) / n + 0.002f;
                mat(GL_FRONT, GL_EMISSION, 0.25f + 0.2f * x, 0.0f, 0.2f - 0.15f * x, 1.0f);
                mat(GL_FRONT, GL_SPECULAR, 0.4f + 0.3f * y, 0.7f, 0.4f - 0.3f * y, 1.0f);
                dome_normal(x, y);
                glVertex2f(x, y);
            }
        }
        glEnd();
    }
    glGetMaterialfv(GL_FRONT, GL_SHININESS, v);
    log_floats("panel 2: GL_FRONT GL_SHININESS after glEnd", v, 1);
    glGetMaterialfv(GL_FRONT, GL_EMISSION, v);
    log_floats("panel 2: GL_FRONT GL_EMISSION after glEnd", v, 4);

    /* 3: materials set at a few vertices only. */
    panel(3);
    reset_materials();
    glNormal3f(0.0f, 0.0f, 1.0f);
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i <= 12; i++) {
        float x = -0.94f + 1.88f * i / 12 + 0.004f;
        if (i == 0)
            mat(GL_FRONT, GL_DIFFUSE, 0.9f, 0.1f, 0.1f, 1.0f);
        if (i == 5)
            mat(GL_FRONT, GL_DIFFUSE, 0.1f, 0.9f, 0.1f, 1.0f);
        if (i == 9)
            mat(GL_FRONT, GL_AMBIENT, 0.1f, 0.1f, 2.5f, 1.0f);
        glVertex2f(x, -0.61f);
        glVertex2f(x, 0.63f);
    }
    glEnd();
    glGetMaterialfv(GL_FRONT, GL_AMBIENT, v);
    log_floats("panel 3: GL_FRONT GL_AMBIENT after glEnd", v, 4);

    /* 4: glColor with GL_COLOR_MATERIAL and glMaterial in one glBegin. */
    panel(4);
    reset_materials();
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    for (j = 0; j < n; j++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (i = 0; i <= n; i++) {
            for (k = 1; k >= 0; k--) {
                float x = -0.93f + 1.86f * i / n + 0.003f, y = -0.93f + 1.86f * (j + k) / n + 0.002f;
                glColor4f(0.5f - 0.45f * y, 0.45f + 0.4f * x, 0.6f, 0.9f);
                mat(GL_FRONT, GL_SPECULAR, 0.5f + 0.5f * x, 0.5f + 0.5f * x, 0.2f, 1.0f);
                dome_normal(x, y);
                glVertex2f(x, y);
            }
        }
        glEnd();
    }
    glDisable(GL_COLOR_MATERIAL);
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, v);
    log_floats("panel 4: GL_FRONT GL_DIFFUSE (tracked colour)", v, 4);
    glGetMaterialfv(GL_FRONT, GL_SPECULAR, v);
    log_floats("panel 4: GL_FRONT GL_SPECULAR", v, 4);

    /* 5: quads and a polygon with affine lit colours. */
    panel(5);
    reset_materials();
    mat(GL_FRONT, GL_AMBIENT, 0.0f, 0.0f, 0.0f, 1.0f);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glBegin(GL_QUADS);
    for (i = 0; i < 3; i++) {
        float y0 = -0.93f + 0.4f * i + 0.003f, y1 = y0 + 0.36f;
        const float xs[4] = {-0.91f, 0.87f, 0.87f, -0.91f};
        const float ys[4] = {y0, y0, y1, y1};
        for (k = 0; k < 4; k++) {
            float x = xs[k] + 0.05f * i * (k == 1 ? 1.0f : 0.0f), y = ys[k];
            mat(GL_FRONT, GL_DIFFUSE, 0.5f + 0.4f * x, 0.4f + 0.3f * y, 0.5f - 0.3f * x, 1.0f);
            glVertex2f(x, y);
        }
    }
    glEnd();
    glBegin(GL_POLYGON);
    for (k = 0; k < 6; k++) {
        float a = 0.3f + 6.2831853f * k / 6.0f;
        float x = 0.02f + 0.6f * cosf(a), y = 0.55f + 0.38f * sinf(a);
        mat(GL_FRONT, GL_DIFFUSE, 0.2f + 0.5f * (x + 0.6f), 0.9f - 0.6f * (y - 0.17f), 0.3f, 1.0f);
        glVertex2f(x, y);
    }
    glEnd();

    log_error("error");
    finish_frame();
    return test_finish();
}
