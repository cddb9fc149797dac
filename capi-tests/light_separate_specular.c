/* GL_LIGHT_MODEL_COLOR_CONTROL: GL_SINGLE_COLOR adds the specular term to
 * the primary colour before the per-vertex clamp; GL_SEPARATE_SPECULAR_COLOR
 * puts it in the secondary colour, clamped and interpolated on its own and
 * added per fragment (the colour sum is applied whenever lighting is on).
 * Without textures the difference comes from the clamps, so the materials
 * are bright: where diffuse + specular passes 1 at a vertex the two modes
 * interpolate different colours. Six 64x64 panels (bottom row left to right,
 * then the top row):
 *  0 / 1: a coarse lit sphere, SINGLE / SEPARATE;
 *  2 / 3: a coarse grid of triangle strips with varying normals, SINGLE /
 *     SEPARATE;
 *  4: SINGLE with GL_COLOR_SUM enabled and a current secondary colour (the
 *     lit secondary colour is 0, the current one is not used);
 *  5: SEPARATE with flat shading (both colours from the provoking vertex).
 * The log has GL_LIGHT_MODEL_COLOR_CONTROL and the errors. */
#define GL_GLEXT_PROTOTYPES
#include "common.h"
#include <GL/glext.h>

#ifndef GL_LIGHT_MODEL_COLOR_CONTROL
#define GL_LIGHT_MODEL_COLOR_CONTROL 0x81F8
#define GL_SINGLE_COLOR 0x81F9
#define GL_SEPARATE_SPECULAR_COLOR 0x81FA
#endif
#ifndef GL_COLOR_SUM
#define GL_COLOR_SUM 0x8458
#endif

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
    gluPerspective(36.0, 1.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void sphere(GLUquadric *q)
{
    glPushMatrix();
    glTranslatef(0.02f, 0.03f, -5.0f);
    glRotatef(23.0f, 0.4f, 1.0f, 0.1f);
    gluSphere(q, 1.3, 12, 8);
    glPopMatrix();
}

/* A 6 x 6 grid in z = -5 with normals tilted by a bump function. */
static void grid(void)
{
    const int n = 6;
    int i, j, k;
    for (j = 0; j < n; j++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (i = 0; i <= n; i++) {
            for (k = 1; k >= 0; k--) {
                float u = (float)i / n, v = (float)(j + k) / n;
                float x = -1.45f + 2.9f * u + 0.011f, y = -1.45f + 2.9f * v + 0.007f;
                float nx = 0.9f * sinf(5.0f * u - 2.1f), ny = 0.7f * cosf(4.0f * v + 0.4f);
                float s = 1.0f / sqrtf(nx * nx + ny * ny + 1.0f);
                glNormal3f(nx * s, ny * s, s);
                glVertex3f(x, y, -5.0f);
            }
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    GLUquadric *q;
    GLfloat v[4];
    GLint iv[1];
    test_init(argc, argv, 128, 192);
    glClearColor(0.0f, 0.0f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    q = gluNewQuadric();

    glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, iv);
    log_printf("GL_LIGHT_MODEL_COLOR_CONTROL initially GL_SINGLE_COLOR: %s\n",
               iv[0] == GL_SINGLE_COLOR ? "yes" : "no");

    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    setv(v, -0.5f, 0.6f, 1.0f, 0.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, v);
    setv(v, 1.0f, 1.0f, 1.0f, 1.0f);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, v);
    glLightfv(GL_LIGHT0, GL_SPECULAR, v);
    glEnable(GL_LIGHT0);
    setv(v, 0.2f, 0.1f, 0.1f, 1.0f);
    glMaterialfv(GL_FRONT, GL_AMBIENT, v);
    setv(v, 0.9f, 0.55f, 0.25f, 1.0f);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, v);
    setv(v, 0.7f, 0.75f, 0.9f, 1.0f);
    glMaterialfv(GL_FRONT, GL_SPECULAR, v);
    glMaterialf(GL_FRONT, GL_SHININESS, 6.0f);

    panel(0);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    sphere(q);
    panel(1);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    sphere(q);
    glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, iv);
    log_printf("GL_LIGHT_MODEL_COLOR_CONTROL GL_SEPARATE_SPECULAR_COLOR: %s\n",
               iv[0] == GL_SEPARATE_SPECULAR_COLOR ? "yes" : "no");

    panel(2);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    grid();
    panel(3);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    grid();

    panel(4);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    glEnable(GL_COLOR_SUM);
    glSecondaryColor3f(0.0f, 0.6f, 0.9f);
    sphere(q);
    glDisable(GL_COLOR_SUM);

    panel(5);
    glLightModelf(GL_LIGHT_MODEL_COLOR_CONTROL, (GLfloat)GL_SEPARATE_SPECULAR_COLOR);
    glShadeModel(GL_FLAT);
    sphere(q);
    glShadeModel(GL_SMOOTH);
    glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, iv);
    log_printf("GL_LIGHT_MODEL_COLOR_CONTROL from glLightModelf: %s\n",
               iv[0] == GL_SEPARATE_SPECULAR_COLOR ? "GL_SEPARATE_SPECULAR_COLOR" : "other");

    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_FRONT);
    log_error("glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_FRONT)");
    glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, iv);
    log_printf("unchanged: %s\n", iv[0] == GL_SEPARATE_SPECULAR_COLOR ? "yes" : "no");
    log_error("error");
    gluDeleteQuadric(q);
    finish_frame();
    return test_finish();
}
