/* Positional lights (GL_POSITION w != 0) with distance attenuation, and
 * the local viewer. Six 64x64 panels (bottom row left to right, then the top
 * row), each a finely tessellated floor (triangle strips, normal +y) seen
 * from above at an angle, lit by a white positional light hanging over it,
 * with a small sphere beside the light:
 *  0: no attenuation (the defaults 1, 0, 0);
 *  1: constant 0.3 + linear 0.6 attenuation;
 *  2: constant 0.2 + quadratic 0.9 attenuation, position given with w = 2
 *     (a homogeneous point: the light is at position / w);
 *  3: a specular floor (shininess 20) with the infinite viewer;
 *  4: the same with GL_LIGHT_MODEL_LOCAL_VIEWER;
 *  5: two coloured positional lights with all three attenuation terms,
 *     local viewer, specular sphere and floor.
 * The log has the attenuation factors and positions glGetLightfv returns. */
#include "common.h"

static void light4(GLenum l, GLenum pname, float a, float b, float c, float d)
{
    GLfloat v[4];
    v[0] = a;
    v[1] = b;
    v[2] = c;
    v[3] = d;
    glLightfv(l, pname, v);
}

static void mat4(GLenum pname, float a, float b, float c, float d)
{
    GLfloat v[4];
    v[0] = a;
    v[1] = b;
    v[2] = c;
    v[3] = d;
    glMaterialfv(GL_FRONT, pname, v);
}

/* Viewport of panel i; the projection and a camera looking down at the
 * floor; lights are then positioned in these world coordinates. */
static void panel(int i)
{
    glViewport((i % 3) * 64, (i / 3) * 64, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, 1.0, 0.5, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.07, 2.3, 1.1, 0.0, -1.0, -3.9, 0.0, 1.0, 0.0);
}

/* The floor y = -1, x in [-3, 3], z in [-8, 0], as 40 x 40 cells. */
static void floor_grid(void)
{
    const int n = 40;
    int i, j;
    glNormal3f(0.0f, 1.0f, 0.0f);
    for (j = 0; j < n; j++) {
        float z0 = -8.0f * j / n, z1 = -8.0f * (j + 1) / n;
        glBegin(GL_TRIANGLE_STRIP);
        for (i = 0; i <= n; i++) {
            float x = -3.0f + 6.0f * i / n;
            glVertex3f(x, -1.0f, z0);
            glVertex3f(x, -1.0f, z1);
        }
        glEnd();
    }
}

static void small_sphere(GLUquadric *q)
{
    glPushMatrix();
    glTranslatef(1.13f, -0.52f, -3.6f);
    gluSphere(q, 0.47, 24, 16);
    glPopMatrix();
}

static void reset_light(GLenum l)
{
    light4(l, GL_AMBIENT, 0, 0, 0, 1);
    light4(l, GL_DIFFUSE, 1, 1, 1, 1);
    light4(l, GL_SPECULAR, 1, 1, 1, 1);
    glLightf(l, GL_CONSTANT_ATTENUATION, 1.0f);
    glLightf(l, GL_LINEAR_ATTENUATION, 0.0f);
    glLightf(l, GL_QUADRATIC_ATTENUATION, 0.0f);
}

int main(int argc, char **argv)
{
    GLUquadric *q;
    GLfloat v[4];
    test_init(argc, argv, 192, 128);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    q = gluNewQuadric();
    mat4(GL_AMBIENT, 0.2f, 0.2f, 0.2f, 1);
    mat4(GL_DIFFUSE, 0.85f, 0.75f, 0.55f, 1);
    mat4(GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1);

    /* 0: no attenuation. */
    panel(0);
    reset_light(GL_LIGHT0);
    light4(GL_LIGHT0, GL_POSITION, 0.11f, -0.37f, -3.3f, 1.0f);
    floor_grid();
    small_sphere(q);

    /* 1: linear attenuation. */
    panel(1);
    light4(GL_LIGHT0, GL_POSITION, 0.11f, -0.37f, -3.3f, 1.0f);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.3f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.6f);
    floor_grid();
    small_sphere(q);
    glGetLightfv(GL_LIGHT0, GL_CONSTANT_ATTENUATION, v);
    glGetLightfv(GL_LIGHT0, GL_LINEAR_ATTENUATION, v + 1);
    glGetLightfv(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, v + 2);
    log_floats("panel 1 attenuation", v, 3);

    /* 2: quadratic attenuation, w = 2. */
    panel(2);
    reset_light(GL_LIGHT0);
    light4(GL_LIGHT0, GL_POSITION, 0.22f, -0.74f, -6.6f, 2.0f);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.2f);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.9f);
    floor_grid();
    small_sphere(q);
    glPushMatrix();
    glLoadIdentity();
    glGetLightfv(GL_LIGHT0, GL_POSITION, v);
    glPopMatrix();
    log_floats("panel 2 GL_POSITION (eye space, w kept)", v, 4);

    /* 3: specular floor, infinite viewer. */
    panel(3);
    reset_light(GL_LIGHT0);
    light4(GL_LIGHT0, GL_POSITION, -0.9f, -0.1f, -4.4f, 1.0f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.2f);
    mat4(GL_DIFFUSE, 0.3f, 0.35f, 0.5f, 1);
    mat4(GL_SPECULAR, 0.9f, 0.9f, 0.8f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    floor_grid();
    small_sphere(q);

    /* 4: the same, local viewer. */
    panel(4);
    light4(GL_LIGHT0, GL_POSITION, -0.9f, -0.1f, -4.4f, 1.0f);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    floor_grid();
    small_sphere(q);

    /* 5: two coloured lights, all attenuation terms, local viewer. */
    panel(5);
    reset_light(GL_LIGHT0);
    light4(GL_LIGHT0, GL_DIFFUSE, 1.0f, 0.4f, 0.2f, 1);
    light4(GL_LIGHT0, GL_SPECULAR, 1.0f, 0.6f, 0.4f, 1);
    light4(GL_LIGHT0, GL_POSITION, -1.3f, -0.45f, -2.6f, 1.0f);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.5f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.3f);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.2f);
    reset_light(GL_LIGHT2);
    light4(GL_LIGHT2, GL_DIFFUSE, 0.2f, 0.5f, 1.0f, 1);
    light4(GL_LIGHT2, GL_SPECULAR, 0.5f, 0.7f, 1.0f, 1);
    light4(GL_LIGHT2, GL_POSITION, 1.6f, 0.2f, -5.1f, 1.0f);
    glLightf(GL_LIGHT2, GL_CONSTANT_ATTENUATION, 0.1f);
    glLightf(GL_LIGHT2, GL_LINEAR_ATTENUATION, 0.2f);
    glLightf(GL_LIGHT2, GL_QUADRATIC_ATTENUATION, 0.1f);
    glEnable(GL_LIGHT2);
    mat4(GL_DIFFUSE, 0.8f, 0.8f, 0.8f, 1);
    mat4(GL_SPECULAR, 0.7f, 0.7f, 0.7f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 35.0f);
    floor_grid();
    small_sphere(q);

    glGetLightfv(GL_LIGHT2, GL_QUADRATIC_ATTENUATION, v);
    log_floats("GL_LIGHT2 GL_QUADRATIC_ATTENUATION", v, 1);
    {
        GLint lv = -1;
        glGetIntegerv(GL_LIGHT_MODEL_LOCAL_VIEWER, &lv);
        log_printf("GL_LIGHT_MODEL_LOCAL_VIEWER: %d\n", (int)lv);
    }
    log_error("error");
    gluDeleteQuadric(q);
    finish_frame();
    return test_finish();
}
