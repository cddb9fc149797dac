/* Lighting in display lists: lights, materials, normals, glMaterial inside
 * glBegin/glEnd, the light model and enables compiled into lists and called
 * under different modelviews. glLightfv(GL_POSITION) in a list is
 * transformed by the modelview current when the list is called, not when it
 * was compiled. Four 64x64 panels (bottom row left to right, then the top
 * row):
 *  0: a light list called under the identity, then an object list (material,
 *     normals, a gluSphere compiled into it) called twice at two places;
 *  1: the same light list called under a rotation (the light moves), the
 *     object list again;
 *  2: a list with glMaterial between glBegin and glEnd (a strip whose diffuse
 *     changes per vertex) and a list that enables two-sided lighting and
 *     GL_COLOR_MATERIAL, drawn with glColor per vertex;
 *  3: one list holding a positional light placed near the object and the
 *     object, called under two modelviews: each copy is lit by the light
 *     carried with it; GL_COMPILE_AND_EXECUTE of a material change.
 * The log has the light positions and materials after the calls. */
#include "common.h"

static void setv(GLfloat *v, float a, float b, float c, float d)
{
    v[0] = a;
    v[1] = b;
    v[2] = c;
    v[3] = d;
}

static void panel(int i)
{
    glViewport((i % 2) * 64, (i / 2) * 64, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, 1.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    GLuint base;
    GLUquadric *q;
    GLfloat v[4];
    int i;
    test_init(argc, argv, 128, 128);
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    q = gluNewQuadric();
    base = glGenLists(6);

    /* base: a directional light from +x+y with lighting enabled. */
    glNewList(base, GL_COMPILE);
    glEnable(GL_LIGHTING);
    setv(v, 1.0f, 0.8f, 0.6f, 0.0f);
    glLightfv(GL_LIGHT1, GL_POSITION, v);
    setv(v, 1.0f, 0.95f, 0.8f, 1.0f);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, v);
    glLightfv(GL_LIGHT1, GL_SPECULAR, v);
    glEnable(GL_LIGHT1);
    glEndList();

    /* base + 1: a lit object. */
    glNewList(base + 1, GL_COMPILE);
    setv(v, 0.3f, 0.6f, 0.9f, 1.0f);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, v);
    setv(v, 0.7f, 0.7f, 0.7f, 1.0f);
    glMaterialfv(GL_FRONT, GL_SPECULAR, v);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
    gluSphere(q, 0.8, 24, 16);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i <= 8; i++) {
        glNormal3f(0.5f * cosf(0.8f * i), 0.5f * sinf(0.8f * i), 0.7f);
        glVertex3f(-1.1f + 0.275f * i, -1.25f, 0.0f);
        glVertex3f(-1.1f + 0.275f * i, -0.95f, 0.0f);
    }
    glEnd();
    glEndList();

    /* base + 2: glMaterial inside glBegin/glEnd. */
    glNewList(base + 2, GL_COMPILE);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i <= 10; i++) {
        setv(v, 0.1f + 0.08f * i, 0.9f - 0.08f * i, 0.3f, 1.0f);
        glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, v);
        glVertex3f(-1.3f + 0.26f * i, 1.3f + 0.02f * i, -4.0f);
        glVertex3f(-1.3f + 0.26f * i, 0.1f, -4.0f);
    }
    glEnd();
    glEndList();

    /* base + 3: two-sided lighting and colour material, enabled in a list. */
    glNewList(base + 3, GL_COMPILE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glColorMaterial(GL_FRONT_AND_BACK, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glEndList();

    /* base + 4: a positional light carried with the object. */
    glNewList(base + 4, GL_COMPILE);
    setv(v, 0.9f, 0.7f, 1.2f, 1.0f);
    glLightfv(GL_LIGHT2, GL_POSITION, v);
    setv(v, 1.0f, 0.7f, 0.4f, 1.0f);
    glLightfv(GL_LIGHT2, GL_DIFFUSE, v);
    glLightfv(GL_LIGHT2, GL_SPECULAR, v);
    glLightf(GL_LIGHT2, GL_QUADRATIC_ATTENUATION, 0.15f);
    glEnable(GL_LIGHT2);
    glCallList(base + 1);
    glEndList();

    /* Panel 0. */
    panel(0);
    glCallList(base);
    glPushMatrix();
    glTranslatef(-0.5f, 0.45f, -5.0f);
    glCallList(base + 1);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.7f, -0.2f, -7.0f);
    glRotatef(40.0f, 0.0f, 0.0f, 1.0f);
    glCallList(base + 1);
    glPopMatrix();
    glGetLightfv(GL_LIGHT1, GL_POSITION, v);
    log_floats("panel 0: GL_LIGHT1 GL_POSITION", v, 4);

    /* Panel 1: the light list under a rotation. */
    panel(1);
    glPushMatrix();
    glRotatef(150.0f, 0.0f, 0.0f, 1.0f);
    glCallList(base);
    glPopMatrix();
    glGetLightfv(GL_LIGHT1, GL_POSITION, v);
    log_floats("panel 1: GL_LIGHT1 GL_POSITION (rotated by the modelview at glCallList)", v, 4);
    glPushMatrix();
    glTranslatef(-0.5f, 0.45f, -5.0f);
    glCallList(base + 1);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.7f, -0.2f, -7.0f);
    glRotatef(40.0f, 0.0f, 0.0f, 1.0f);
    glCallList(base + 1);
    glPopMatrix();

    /* Panel 2: glMaterial inside glBegin in a list; colour material. */
    panel(2);
    glCallList(base);
    glCallList(base + 2);
    glGetMaterialfv(GL_BACK, GL_AMBIENT, v);
    log_floats("panel 2: GL_BACK GL_AMBIENT after the list", v, 4);
    glCallList(base + 3);
    {
        GLint two = -1;
        glGetIntegerv(GL_LIGHT_MODEL_TWO_SIDE, &two);
        log_printf("panel 2: GL_COLOR_MATERIAL %d, GL_LIGHT_MODEL_TWO_SIDE %d\n",
                   (int)glIsEnabled(GL_COLOR_MATERIAL), (int)two);
    }
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i <= 10; i++) {
        glColor3f(0.9f - 0.08f * i, 0.2f, 0.2f + 0.07f * i);
        glNormal3f(0.0f, 0.0f, (i & 1) ? 1.0f : 0.9f);
        glVertex3f(-1.3f + 0.26f * i, -0.1f - 0.02f * i, -4.0f);
        glVertex3f(-1.3f + 0.26f * i, -1.3f, -4.0f);
    }
    glEnd();
    /* The same strip wound the other way: back faces with two-sided light. */
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i <= 4; i++) {
        glColor3f(0.2f, 0.9f - 0.15f * i, 0.6f);
        glNormal3f(0.0f, 0.0f, -1.0f);
        glVertex3f(0.1f + 0.3f * i, -0.6f, -3.0f);
        glVertex3f(0.1f + 0.3f * i, -0.05f, -3.0f);
    }
    glEnd();
    glDisable(GL_COLOR_MATERIAL);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);

    /* Panel 3: light and object in one list, called twice. */
    panel(3);
    glDisable(GL_LIGHT1);
    setv(v, 0.0f, 0.0f, 0.0f, 1.0f);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, v);
    glNewList(base + 5, GL_COMPILE_AND_EXECUTE);
    setv(v, 0.2f, 0.2f, 0.2f, 1.0f);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, v);
    glEndList();
    glGetFloatv(GL_LIGHT_MODEL_AMBIENT, v);
    log_floats("panel 3: GL_LIGHT_MODEL_AMBIENT after GL_COMPILE_AND_EXECUTE", v, 4);
    glPushMatrix();
    glTranslatef(-0.6f, 0.5f, -5.5f);
    glCallList(base + 4);
    glPopMatrix();
    glGetLightfv(GL_LIGHT2, GL_POSITION, v);
    log_floats("panel 3: GL_LIGHT2 GL_POSITION after the first call", v, 4);
    glPushMatrix();
    glTranslatef(0.6f, -0.4f, -5.0f);
    glRotatef(180.0f, 0.0f, 0.0f, 1.0f);
    glCallList(base + 4);
    glPopMatrix();
    glGetLightfv(GL_LIGHT2, GL_POSITION, v);
    log_floats("panel 3: GL_LIGHT2 GL_POSITION after the second call", v, 4);
    glGetMaterialfv(GL_FRONT, GL_SHININESS, v);
    log_floats("GL_FRONT GL_SHININESS from the list", v, 1);

    glDeleteLists(base, 6);
    log_error("error");
    gluDeleteQuadric(q);
    finish_frame();
    return test_finish();
}
