/* Ambient and emitted light only: GL_LIGHT_MODEL_AMBIENT, material
 * GL_AMBIENT and GL_EMISSION, and the ambient part of enabled lights (which
 * attenuation and the spotlight factor scale). No light has diffuse or
 * specular intensity, so the colours do not depend on the normals. Eight
 * 48x48 panels (bottom row left to right, then the top row), each a sphere
 * in front of a corner of a finely tessellated square (triangle strips):
 *  0: default light model ambient (0.2) and no light enabled;
 *  1: light model ambient (0.5, 0.3, 0.9);
 *  2: emission only (light model ambient 0);
 *  3: emission + ambient above 1 (clamped per vertex);
 *  4: a positional light with only ambient intensity and linear attenuation
 *     (a gradient with distance from the light);
 *  5: a spotlight with only ambient intensity (a disc on the square);
 *  6: negative emission (parameters are not clamped, the sum is);
 *  7: glMaterialiv / glLightModeliv integer colours (the largest integer maps
 *     to 1), diffuse alpha 0.3 (the lit alpha is the diffuse alpha whatever
 *     the ambient alpha).
 * The log has the values glGetMaterialfv/iv and glGetFloatv/Integerv
 * return. */
#include "common.h"

static void setv(GLfloat *v, float a, float b, float c, float d)
{
    v[0] = a;
    v[1] = b;
    v[2] = c;
    v[3] = d;
}

static void model_ambient(float a, float b, float c, float d)
{
    GLfloat v[4];
    setv(v, a, b, c, d);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, v);
}

static void mat4(GLenum pname, float a, float b, float c, float d)
{
    GLfloat v[4];
    setv(v, a, b, c, d);
    glMaterialfv(GL_FRONT, pname, v);
}

static void light4(GLenum l, GLenum pname, float a, float b, float c, float d)
{
    GLfloat v[4];
    setv(v, a, b, c, d);
    glLightfv(l, pname, v);
}

static void panel(int i)
{
    glViewport((i % 4) * 48, (i / 4) * 48, 48, 48);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, 1.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void scene(GLUquadric *q)
{
    const int n = 32;
    int i, j;
    glNormal3f(0.0f, 0.0f, 1.0f);
    for (j = 0; j < n; j++) {
        float y0 = -1.6f + 3.2f * j / n + 0.013f, y1 = -1.6f + 3.2f * (j + 1) / n + 0.013f;
        glBegin(GL_TRIANGLE_STRIP);
        for (i = 0; i <= n; i++) {
            float x = -1.6f + 3.2f * i / n + 0.007f;
            glVertex3f(x, y0, -6.0f);
            glVertex3f(x, y1, -6.0f);
        }
        glEnd();
    }
    glPushMatrix();
    glTranslatef(0.75f, 0.61f, -4.5f);
    gluSphere(q, 0.67, 24, 16);
    glPopMatrix();
}

int main(int argc, char **argv)
{
    GLUquadric *q;
    GLfloat v[4];
    GLint iv[4];
    test_init(argc, argv, 192, 96);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    q = gluNewQuadric();

    glGetFloatv(GL_LIGHT_MODEL_AMBIENT, v);
    log_floats("GL_LIGHT_MODEL_AMBIENT initially", v, 4);
    glGetMaterialfv(GL_FRONT, GL_AMBIENT, v);
    log_floats("GL_AMBIENT initially", v, 4);
    glGetMaterialfv(GL_FRONT, GL_EMISSION, v);
    log_floats("GL_EMISSION initially", v, 4);

    /* 0 */
    panel(0);
    mat4(GL_AMBIENT, 0.9f, 0.5f, 0.2f, 1.0f);
    scene(q);

    /* 1 */
    panel(1);
    model_ambient(0.5f, 0.3f, 0.9f, 1.0f);
    scene(q);

    /* 2 */
    panel(2);
    model_ambient(0.0f, 0.0f, 0.0f, 1.0f);
    mat4(GL_EMISSION, 0.2f, 0.6f, 0.3f, 1.0f);
    scene(q);

    /* 3 */
    panel(3);
    model_ambient(1.0f, 1.0f, 1.0f, 1.0f);
    mat4(GL_AMBIENT, 0.6f, 0.3f, 0.7f, 1.0f);
    mat4(GL_EMISSION, 0.7f, 0.2f, 0.6f, 1.0f);
    scene(q);

    /* 4: ambient-only positional light with attenuation. */
    panel(4);
    model_ambient(0.0f, 0.0f, 0.0f, 1.0f);
    mat4(GL_EMISSION, 0.0f, 0.0f, 0.0f, 1.0f);
    mat4(GL_AMBIENT, 1.0f, 0.9f, 0.7f, 1.0f);
    light4(GL_LIGHT0, GL_AMBIENT, 1.0f, 1.0f, 1.0f, 1.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.0f, 0.0f, 0.0f, 1.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
    light4(GL_LIGHT0, GL_POSITION, -1.4f, -1.1f, -4.9f, 1.0f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 1.1f);
    glEnable(GL_LIGHT0);
    scene(q);

    /* 5: ambient-only spotlight. */
    panel(5);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.0f);
    light4(GL_LIGHT0, GL_AMBIENT, 0.3f, 0.8f, 0.9f, 1.0f);
    light4(GL_LIGHT0, GL_POSITION, -0.5f, -0.3f, -2.0f, 1.0f);
    {
        GLfloat d[3] = {-0.2f, -0.15f, -1.0f};
        glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, d);
    }
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 20.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 3.0f);
    scene(q);
    glDisable(GL_LIGHT0);

    /* 6: negative emission. */
    panel(6);
    model_ambient(0.6f, 0.8f, 0.5f, 1.0f);
    mat4(GL_AMBIENT, 0.9f, 0.8f, 1.0f, 1.0f);
    mat4(GL_EMISSION, -0.3f, 0.2f, -0.25f, 1.0f);
    scene(q);
    glGetMaterialfv(GL_FRONT, GL_EMISSION, v);
    log_floats("GL_EMISSION negative", v, 4);

    /* 7: integer colours; diffuse alpha. */
    panel(7);
    iv[0] = 0x7fffffff;
    iv[1] = 0x7fffffff / 2;
    iv[2] = 0x7fffffff / 4;
    iv[3] = 0x7fffffff;
    glLightModeliv(GL_LIGHT_MODEL_AMBIENT, iv);
    iv[0] = 0x7fffffff / 5 * 4;
    iv[1] = 0x7fffffff / 10 * 7;
    iv[2] = 0x7fffffff;
    iv[3] = 0x7fffffff / 10 * 9;
    glMaterialiv(GL_FRONT, GL_AMBIENT, iv);
    iv[0] = 0;
    iv[1] = 0x7fffffff / 10;
    iv[2] = 0;
    iv[3] = 0x7fffffff;
    glMaterialiv(GL_FRONT, GL_EMISSION, iv);
    mat4(GL_DIFFUSE, 0.5f, 0.5f, 0.5f, 0.3f);
    scene(q);
    glGetFloatv(GL_LIGHT_MODEL_AMBIENT, v);
    log_floats("GL_LIGHT_MODEL_AMBIENT from integers", v, 4);
    glGetMaterialfv(GL_FRONT, GL_AMBIENT, v);
    log_floats("GL_AMBIENT from integers", v, 4);
    glGetMaterialiv(GL_FRONT, GL_AMBIENT, iv);
    log_printf("GL_AMBIENT as integers: %d %d %d %d\n", iv[0], iv[1], iv[2], iv[3]);
    glGetIntegerv(GL_LIGHT_MODEL_AMBIENT, iv);
    log_printf("GL_LIGHT_MODEL_AMBIENT as integers: %d %d %d %d\n", iv[0], iv[1], iv[2], iv[3]);
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, v);
    log_floats("GL_DIFFUSE", v, 4);

    log_error("error");
    gluDeleteQuadric(q);
    finish_frame();
    return test_finish();
}
