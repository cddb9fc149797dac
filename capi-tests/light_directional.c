/* Directional lights (position w = 0) on lit spheres, infinite viewer.
 * Four 64x64 panels, each a gluSphere seen through gluPerspective:
 *  0 (bottom left): one white light from the upper left, red diffuse,
 *    white specular (shininess 30), default ambient;
 *  1 (bottom right): three lights of different colours (red from the left,
 *    green from above, blue from the right) with non-unit direction
 *    vectors, white diffuse and grey specular;
 *  2 (top left): light ambient and a specular-only light (diffuse 0),
 *    material ambient, diffuse alpha 0.6 (the fragment alpha is the diffuse
 *    alpha);
 *  3 (top right): two lights whose directions are given under a rotated
 *    modelview (GL_POSITION is transformed by the modelview current at
 *    glLightfv), a light with zero diffuse but yellow specular, and
 *    shininess 90.
 * The log has the eye-space positions glGetLightfv returns and the error
 * state. */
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

static void panel(int i)
{
    glViewport((i % 2) * 64, (i / 2) * 64, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(30.0, 1.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void reset_lights(void)
{
    int i;
    for (i = 0; i < 8; i++) {
        glDisable(GL_LIGHT0 + i);
        light4(GL_LIGHT0 + i, GL_AMBIENT, 0, 0, 0, 1);
        light4(GL_LIGHT0 + i, GL_DIFFUSE, 0, 0, 0, 1);
        light4(GL_LIGHT0 + i, GL_SPECULAR, 0, 0, 0, 1);
    }
}

static void sphere(GLUquadric *q)
{
    glPushMatrix();
    glTranslatef(0.03f, -0.02f, -5.0f);
    glRotatef(17.0f, 1.0f, 0.3f, 0.0f);
    gluSphere(q, 1.13, 40, 24);
    glPopMatrix();
}

int main(int argc, char **argv)
{
    GLUquadric *q;
    GLfloat v[4];
    test_init(argc, argv, 128, 128);
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    q = gluNewQuadric();

    /* Panel 0: one white light from the upper left. */
    panel(0);
    reset_lights();
    light4(GL_LIGHT0, GL_DIFFUSE, 1, 1, 1, 1);
    light4(GL_LIGHT0, GL_SPECULAR, 1, 1, 1, 1);
    light4(GL_LIGHT0, GL_POSITION, -1.0f, 1.0f, 1.3f, 0.0f);
    glEnable(GL_LIGHT0);
    mat4(GL_AMBIENT, 0.2f, 0.2f, 0.2f, 1);
    mat4(GL_DIFFUSE, 0.8f, 0.1f, 0.1f, 1);
    mat4(GL_SPECULAR, 0.9f, 0.9f, 0.9f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
    sphere(q);

    /* Panel 1: red, green and blue lights from three sides. */
    panel(1);
    reset_lights();
    light4(GL_LIGHT0, GL_DIFFUSE, 0.9f, 0.1f, 0.1f, 1);
    light4(GL_LIGHT0, GL_SPECULAR, 0.8f, 0.2f, 0.2f, 1);
    light4(GL_LIGHT0, GL_POSITION, -3.0f, 0.2f, 1.5f, 0.0f);
    light4(GL_LIGHT3, GL_DIFFUSE, 0.1f, 0.8f, 0.1f, 1);
    light4(GL_LIGHT3, GL_SPECULAR, 0.2f, 0.7f, 0.2f, 1);
    light4(GL_LIGHT3, GL_POSITION, 0.1f, 5.0f, 2.0f, 0.0f);
    light4(GL_LIGHT7, GL_DIFFUSE, 0.1f, 0.2f, 0.9f, 1);
    light4(GL_LIGHT7, GL_SPECULAR, 0.3f, 0.3f, 0.9f, 1);
    light4(GL_LIGHT7, GL_POSITION, 0.7f, -0.1f, 0.45f, 0.0f);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT3);
    glEnable(GL_LIGHT7);
    mat4(GL_AMBIENT, 0.1f, 0.1f, 0.1f, 1);
    mat4(GL_DIFFUSE, 0.9f, 0.9f, 0.9f, 1);
    mat4(GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 24.0f);
    sphere(q);

    /* Panel 2: light ambient, a specular-only light, diffuse alpha 0.6. */
    panel(2);
    reset_lights();
    light4(GL_LIGHT1, GL_AMBIENT, 0.3f, 0.2f, 0.1f, 1);
    light4(GL_LIGHT1, GL_DIFFUSE, 0.2f, 0.6f, 0.7f, 1);
    light4(GL_LIGHT1, GL_POSITION, 0.5f, -0.6f, 1.0f, 0.0f);
    light4(GL_LIGHT2, GL_SPECULAR, 1.0f, 0.9f, 0.6f, 1);
    light4(GL_LIGHT2, GL_POSITION, -0.4f, 0.5f, 1.0f, 0.0f);
    glEnable(GL_LIGHT1);
    glEnable(GL_LIGHT2);
    mat4(GL_AMBIENT, 0.9f, 0.7f, 0.5f, 1);
    mat4(GL_DIFFUSE, 0.7f, 0.8f, 0.6f, 0.6f);
    mat4(GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 12.0f);
    sphere(q);

    /* Panel 3: directions given under a rotated modelview. */
    panel(3);
    reset_lights();
    glPushMatrix();
    glRotatef(60.0f, 0.0f, 1.0f, 0.0f); /* (0, 0, 1) becomes (0.866, 0, 0.5) */
    light4(GL_LIGHT4, GL_DIFFUSE, 0.9f, 0.8f, 0.6f, 1);
    light4(GL_LIGHT4, GL_POSITION, 0.0f, 0.0f, 2.0f, 0.0f);
    glRotatef(-120.0f, 0.0f, 1.0f, 0.0f);
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
    light4(GL_LIGHT5, GL_DIFFUSE, 0.3f, 0.4f, 0.9f, 1);
    light4(GL_LIGHT5, GL_SPECULAR, 0.5f, 0.5f, 1.0f, 1);
    light4(GL_LIGHT5, GL_POSITION, 0.0f, 0.0f, 1.0f, 0.0f);
    glPopMatrix();
    light4(GL_LIGHT6, GL_SPECULAR, 1.0f, 1.0f, 0.2f, 1);
    light4(GL_LIGHT6, GL_POSITION, 0.2f, -0.3f, 1.0f, 0.0f);
    glEnable(GL_LIGHT4);
    glEnable(GL_LIGHT5);
    glEnable(GL_LIGHT6);
    mat4(GL_AMBIENT, 0.0f, 0.0f, 0.0f, 1);
    mat4(GL_DIFFUSE, 0.6f, 0.7f, 0.8f, 1);
    mat4(GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 90.0f);
    sphere(q);

    glGetLightfv(GL_LIGHT4, GL_POSITION, v);
    log_floats("GL_LIGHT4 GL_POSITION (eye space)", v, 4);
    glGetLightfv(GL_LIGHT5, GL_POSITION, v);
    log_floats("GL_LIGHT5 GL_POSITION (eye space)", v, 4);
    glGetLightfv(GL_LIGHT7, GL_POSITION, v);
    log_floats("GL_LIGHT7 GL_POSITION (not normalised)", v, 4);
    log_error("error");
    gluDeleteQuadric(q);
    finish_frame();
    return test_finish();
}
