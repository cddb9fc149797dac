/* Spotlights: GL_SPOT_CUTOFF and GL_SPOT_EXPONENT on a finely tessellated
 * plane (48 x 48 cells of triangle strips, smooth shading) facing the
 * viewer, lit by positional spotlights in front of it. Eight 64x64 panels
 * (bottom row left to right, then the top row):
 *  0: cutoff 15, exponent 0 (a hard-edged disc, softened only by the
 *     per-vertex interpolation);
 *  1: cutoff 30, exponent 0, oblique direction (an ellipse);
 *  2: cutoff 45, exponent 8, oblique;
 *  3: cutoff 25, exponent 30;
 *  4: cutoff 180 with exponent 40: not a spotlight, the exponent is ignored;
 *  5: a red and a blue spotlight overlapping (cutoffs 20 and 35, exponents 2
 *     and 15) with linear attenuation;
 *  6: cutoff 90 with the direction nearly along the plane (half of the plane
 *     lit, the boundary a slanted line);
 *  7: position and direction given under a rotated and translated
 *     modelview (GL_SPOT_DIRECTION is transformed by its upper 3x3).
 * The log has the spotlight state glGetLightfv returns. */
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

static void spot(GLenum l, float px, float py, float pz, float dx, float dy, float dz,
                 float cutoff, float exponent)
{
    GLfloat d[3];
    light4(l, GL_POSITION, px, py, pz, 1.0f);
    d[0] = dx;
    d[1] = dy;
    d[2] = dz;
    glLightfv(l, GL_SPOT_DIRECTION, d);
    glLightf(l, GL_SPOT_CUTOFF, cutoff);
    glLightf(l, GL_SPOT_EXPONENT, exponent);
}

static void panel(int i)
{
    glViewport((i % 4) * 64, (i / 4) * 64, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60.0, 1.0, 0.5, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* The plane z = -4 (eye space), slightly larger than the view, normal +z. */
static void plane(void)
{
    const int n = 48;
    int i, j;
    glNormal3f(0.0f, 0.0f, 1.0f);
    for (j = 0; j < n; j++) {
        float y0 = -2.6f + 5.2f * j / n + 0.0137f, y1 = -2.6f + 5.2f * (j + 1) / n + 0.0137f;
        glBegin(GL_TRIANGLE_STRIP);
        for (i = 0; i <= n; i++) {
            float x = -2.6f + 5.2f * i / n + 0.0071f;
            glVertex3f(x, y0, -4.0f);
            glVertex3f(x, y1, -4.0f);
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    GLfloat v[4];
    test_init(argc, argv, 256, 128);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    {
        GLfloat amb[4] = {0.15f, 0.15f, 0.2f, 1.0f};
        GLfloat ma[4] = {0.5f, 0.5f, 0.5f, 1.0f};
        GLfloat md[4] = {0.9f, 0.9f, 0.8f, 1.0f};
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
        glMaterialfv(GL_FRONT, GL_AMBIENT, ma);
        glMaterialfv(GL_FRONT, GL_DIFFUSE, md);
    }

    panel(0);
    spot(GL_LIGHT0, 0.13f, 0.07f, -1.6f, 0.0f, 0.0f, -1.0f, 15.0f, 0.0f);
    plane();

    panel(1);
    spot(GL_LIGHT0, -0.6f, 0.3f, -1.9f, 0.35f, -0.2f, -1.0f, 30.0f, 0.0f);
    plane();

    panel(2);
    spot(GL_LIGHT0, -0.7f, -0.5f, -2.2f, 0.4f, 0.45f, -1.0f, 45.0f, 8.0f);
    plane();

    panel(3);
    spot(GL_LIGHT0, 0.2f, -0.1f, -1.2f, -0.1f, 0.15f, -1.0f, 25.0f, 30.0f);
    plane();

    panel(4);
    spot(GL_LIGHT0, 0.3f, 0.25f, -2.8f, 1.0f, 0.0f, 0.0f, 180.0f, 40.0f);
    plane();

    panel(5);
    light4(GL_LIGHT0, GL_DIFFUSE, 1.0f, 0.2f, 0.1f, 1.0f);
    spot(GL_LIGHT0, -0.5f, 0.1f, -2.1f, 0.1f, 0.0f, -1.0f, 20.0f, 2.0f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.2f);
    light4(GL_LIGHT1, GL_DIFFUSE, 0.1f, 0.4f, 1.0f, 1.0f);
    spot(GL_LIGHT1, 0.6f, -0.2f, -1.7f, 0.25f, -0.1f, -1.0f, 35.0f, 15.0f);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.1f);
    glEnable(GL_LIGHT1);
    plane();
    glDisable(GL_LIGHT1);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 1.0f, 1.0f, 1.0f, 1.0f);

    panel(6);
    spot(GL_LIGHT0, 0.1f, -0.15f, -3.3f, 0.6f, 1.0f, -0.23f, 90.0f, 0.0f);
    plane();

    panel(7);
    glPushMatrix();
    glTranslatef(0.2f, 0.1f, -2.0f);
    glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
    glRotatef(-20.0f, 1.0f, 0.0f, 0.0f);
    spot(GL_LIGHT0, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, -1.0f, 28.0f, 4.0f);
    glPopMatrix();
    plane();

    glGetLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, v);
    log_floats("GL_SPOT_DIRECTION (eye space)", v, 3);
    glGetLightfv(GL_LIGHT0, GL_POSITION, v);
    log_floats("GL_POSITION (eye space)", v, 4);
    glGetLightfv(GL_LIGHT0, GL_SPOT_CUTOFF, v);
    glGetLightfv(GL_LIGHT0, GL_SPOT_EXPONENT, v + 1);
    log_floats("GL_SPOT_CUTOFF, GL_SPOT_EXPONENT", v, 2);
    log_error("error");
    finish_frame();
    return test_finish();
}
