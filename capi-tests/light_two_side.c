/* Two-sided lighting (GL_LIGHT_MODEL_TWO_SIDE) with different front and
 * back materials. Six 64x64 panels (bottom row left to right, then the top
 * row); panels 0-3 show an open gluCylinder tilted so that its inside is
 * seen through the top opening:
 *  0: two-sided lighting off: back faces (the inside) are lit with the front
 *     material and the front normal;
 *  1: two-sided lighting on: the inside uses the back material and the
 *     reversed normal;
 *  2: on, with glFrontFace(GL_CW): the outside becomes the back;
 *  3: on, glPolygonMode(GL_BACK, GL_LINE) and front faces culled: the
 *     inside as lines in the back colours (a coarser cylinder, 12 slices; the
 *     culling keeps the lines off depth ties with the front faces);
 *  4: a twisted ribbon (triangle strip, per-vertex normals) showing both of
 *     its sides, two-sided;
 *  5: the cylinder with a positional light inside it, specular back
 *     material (its own shininess), two-sided.
 * The log has the light model state and the back material glGetMaterialfv
 * returns. */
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

static void mat4(GLenum face, GLenum pname, float a, float b, float c, float d)
{
    GLfloat v[4];
    v[0] = a;
    v[1] = b;
    v[2] = c;
    v[3] = d;
    glMaterialfv(face, pname, v);
}

static void panel(int i)
{
    glViewport((i % 3) * 64, (i / 3) * 64, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, 1.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void cylinder_transform(void)
{
    glTranslatef(0.02f, -0.63f, -5.5f);
    glRotatef(-42.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(13.0f, 0.0f, 1.0f, 0.0f);
}

static void cylinder(GLUquadric *q, int slices, int stacks)
{
    glPushMatrix();
    cylinder_transform();
    gluCylinder(q, 1.05, 0.9, 1.9, slices, stacks);
    glPopMatrix();
}

/* A ribbon along x twisted by 218 degrees about the x axis. */
static void ribbon(void)
{
    const int n = 40;
    int i;
    glPushMatrix();
    glTranslatef(0.03f, 0.01f, -5.0f);
    glRotatef(25.0f, 0.0f, 1.0f, 0.0f);
    glRotatef(-20.0f, 1.0f, 0.0f, 0.0f);
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i <= n; i++) {
        float x = -1.7f + 3.4f * i / n;
        float a = (float)(3.8 * i / n);
        float c = cosf(a), s = sinf(a);
        glNormal3f(0.0f, -s, c);
        glVertex3f(x, 0.62f * c, 0.62f * s);
        glVertex3f(x, -0.62f * c, -0.62f * s);
    }
    glEnd();
    glPopMatrix();
}

int main(int argc, char **argv)
{
    GLUquadric *q;
    GLfloat v[4];
    GLint iv[1];
    test_init(argc, argv, 192, 128);
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    q = gluNewQuadric();

    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    light4(GL_LIGHT0, GL_POSITION, 0.4f, 0.9f, 1.0f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.9f, 0.9f, 0.9f, 1.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1.0f);
    light4(GL_LIGHT1, GL_POSITION, -0.6f, -0.2f, 1.0f, 0.0f);
    light4(GL_LIGHT1, GL_DIFFUSE, 0.4f, 0.4f, 0.3f, 1.0f);
    light4(GL_LIGHT1, GL_SPECULAR, 0.3f, 0.3f, 0.3f, 1.0f);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);

    mat4(GL_FRONT, GL_AMBIENT, 0.3f, 0.1f, 0.1f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.35f, 0.2f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    mat4(GL_BACK, GL_AMBIENT, 0.05f, 0.15f, 0.3f, 1.0f);
    mat4(GL_BACK, GL_DIFFUSE, 0.2f, 0.55f, 0.9f, 0.5f);
    mat4(GL_BACK, GL_SPECULAR, 0.9f, 0.9f, 0.3f, 1.0f);
    mat4(GL_BACK, GL_EMISSION, 0.0f, 0.05f, 0.0f, 1.0f);
    glMaterialf(GL_BACK, GL_SHININESS, 60.0f);

    panel(0);
    cylinder(q, 32, 6);

    panel(1);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    cylinder(q, 32, 6);

    panel(2);
    glFrontFace(GL_CW);
    cylinder(q, 32, 6);
    glFrontFace(GL_CCW);

    panel(3);
    glPolygonMode(GL_BACK, GL_LINE);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_FRONT);
    cylinder(q, 12, 2);
    glDisable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glPolygonMode(GL_BACK, GL_FILL);

    panel(4);
    ribbon();

    panel(5);
    glDisable(GL_LIGHT0);
    glDisable(GL_LIGHT1);
    glPushMatrix();
    cylinder_transform();
    light4(GL_LIGHT2, GL_POSITION, 0.1f, 0.2f, 1.2f, 1.0f);
    glPopMatrix();
    light4(GL_LIGHT2, GL_DIFFUSE, 1.0f, 1.0f, 0.9f, 1.0f);
    light4(GL_LIGHT2, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    glLightf(GL_LIGHT2, GL_QUADRATIC_ATTENUATION, 0.3f);
    glEnable(GL_LIGHT2);
    cylinder(q, 32, 6);

    glGetIntegerv(GL_LIGHT_MODEL_TWO_SIDE, iv);
    log_printf("GL_LIGHT_MODEL_TWO_SIDE: %d\n", (int)iv[0]);
    glGetMaterialfv(GL_BACK, GL_DIFFUSE, v);
    log_floats("GL_BACK GL_DIFFUSE", v, 4);
    glGetMaterialfv(GL_BACK, GL_SHININESS, v);
    log_floats("GL_BACK GL_SHININESS", v, 1);
    glGetMaterialfv(GL_FRONT, GL_SHININESS, v);
    log_floats("GL_FRONT GL_SHININESS", v, 1);
    glGetMaterialfv(GL_BACK, GL_EMISSION, v);
    log_floats("GL_BACK GL_EMISSION", v, 4);
    log_error("error");
    gluDeleteQuadric(q);
    finish_frame();
    return test_finish();
}
