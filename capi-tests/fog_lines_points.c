/* Fog on lines and points, and on lit spheres. Four 64x64 panels through
 * gluPerspective, fog colour (0.75, 0.8, 0.7):
 *  0 (bottom left): line strips receding from z = -2 to z = -20 (width 1 and
 *     3, one colour each, segments one unit long so that fog computed per
 *     vertex or per fragment agrees) and lines at constant depths, GL_LINEAR
 *     fog from 3 to 14;
 *  1 (bottom right): points of size 1 and 4 at depths 2.5 to 19, GL_EXP fog
 *     (density 0.12);
 *  2 (top left): three lit spheres (diffuse + specular) at depths 4, 8 and
 *     13, GL_EXP2 fog (density 0.11): fog applies to the lit colour;
 *  3 (top right): lit lines and points (normals, two lights) with GL_LINEAR
 *     fog and separate specular colour (fog after the colour sum).
 * The log has the fog state. */
#include "common.h"

#ifndef GL_LIGHT_MODEL_COLOR_CONTROL
#define GL_LIGHT_MODEL_COLOR_CONTROL 0x81F8
#define GL_SEPARATE_SPECULAR_COLOR 0x81FA
#endif

static void panel(int i)
{
    glViewport((i % 2) * 64, (i / 2) * 64, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, 1.0, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* A point at normalised device coordinates (u, v) and eye depth d
 * (gluPerspective(40, 1, ...): the half height at depth d is d tan 20). */
static void vertex_ndc(float u, float v, float d)
{
    glVertex3f(u * 0.36397f * d, v * 0.36397f * d, -d);
}

/* A line strip from depth 2 to 20 in unit steps, from (u0, v0) to (u1, v1)
 * on the screen. */
static void receding_strip(float u0, float v0, float u1, float v1)
{
    int k;
    glBegin(GL_LINE_STRIP);
    for (k = 2; k <= 20; k++) {
        float t = (k - 2) / 18.0f;
        vertex_ndc(u0 + (u1 - u0) * t, v0 + (v1 - v0) * t, (float)k);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    GLfloat fc[4] = {0.75f, 0.8f, 0.7f, 1.0f};
    GLfloat v[4];
    GLUquadric *q;
    int i;
    test_init(argc, argv, 128, 128);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_FOG);
    glFogfv(GL_FOG_COLOR, fc);
    q = gluNewQuadric();

    /* 0: receding lines, linear fog. */
    panel(0);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 3.0f);
    glFogf(GL_FOG_END, 14.0f);
    for (i = 0; i < 5; i++) {
        glColor3f(i == 0 || i == 3 ? 0.9f : 0.1f, i == 1 || i == 3 ? 0.9f : 0.1f, i >= 2 ? 0.9f : 0.1f);
        receding_strip(-0.93f + 0.17f * i, -0.91f, -0.83f + 0.17f * i, 0.89f);
    }
    glBegin(GL_LINES);
    for (i = 0; i < 6; i++) {
        float d = 2.5f + 3.1f * i;
        glColor3f(0.9f, 0.9f - 0.1f * i, 0.2f);
        vertex_ndc(0.17f, 0.63f - 0.29f * i, d);
        vertex_ndc(0.91f, 0.63f - 0.29f * i, d);
    }
    glEnd();
    glLineWidth(3.0f);
    glColor3f(0.9f, 0.2f, 0.6f);
    receding_strip(-0.05f, -0.87f, 0.01f, 0.91f);
    glLineWidth(1.0f);

    /* 1: points, exp fog. */
    panel(1);
    glFogi(GL_FOG_MODE, GL_EXP);
    glFogf(GL_FOG_DENSITY, 0.12f);
    glBegin(GL_POINTS);
    for (i = 0; i < 12; i++) {
        glColor3f(0.9f, 0.1f + 0.07f * i, 0.1f);
        vertex_ndc(-0.87f + 0.15f * i, 0.81f - 0.03f * i, 2.5f + 1.5f * i);
    }
    glEnd();
    glPointSize(4.0f);
    glBegin(GL_POINTS);
    for (i = 0; i < 12; i++) {
        glColor3f(0.1f, 0.2f, 0.9f - 0.05f * i);
        vertex_ndc(-0.84f + 0.3f * (i % 6), -0.66f + 0.55f * (i / 6), 2.5f + 1.5f * i);
    }
    glEnd();
    glPointSize(1.0f);

    /* 2: lit spheres, exp2 fog. */
    panel(2);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    v[0] = -0.4f;
    v[1] = 0.6f;
    v[2] = 1.0f;
    v[3] = 0.0f;
    glLightfv(GL_LIGHT0, GL_POSITION, v);
    v[0] = 0.9f;
    v[1] = 0.3f;
    v[2] = 0.2f;
    v[3] = 1.0f;
    glMaterialfv(GL_FRONT, GL_DIFFUSE, v);
    v[0] = v[1] = v[2] = 0.8f;
    glMaterialfv(GL_FRONT, GL_SPECULAR, v);
    glMaterialf(GL_FRONT, GL_SHININESS, 25.0f);
    glFogi(GL_FOG_MODE, GL_EXP2);
    glFogf(GL_FOG_DENSITY, 0.11f);
    for (i = 0; i < 3; i++) {
        static const float pos[3][3] = {{-0.9f, -0.6f, -4.0f}, {0.6f, 0.2f, -8.0f}, {-0.7f, 1.4f, -13.0f}};
        glPushMatrix();
        glTranslatef(pos[i][0], pos[i][1], pos[i][2]);
        gluSphere(q, 0.9, 24, 16);
        glPopMatrix();
    }

    /* 3: lit lines and points, separate specular, linear fog. */
    panel(3);
    glEnable(GL_LIGHT1);
    v[0] = 0.8f;
    v[1] = -0.2f;
    v[2] = 0.5f;
    v[3] = 0.0f;
    glLightfv(GL_LIGHT1, GL_POSITION, v);
    v[0] = 0.2f;
    v[1] = 0.5f;
    v[2] = 0.9f;
    v[3] = 1.0f;
    glLightfv(GL_LIGHT1, GL_DIFFUSE, v);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 2.0f);
    glFogf(GL_FOG_END, 16.0f);
    for (i = 0; i < 4; i++) {
        int k;
        glBegin(GL_LINE_STRIP);
        for (k = 2; k <= 16; k++) {
            float a = 0.45f * k + 1.1f * i;
            glNormal3f(0.6f * cosf(a), 0.6f * sinf(a), 0.5f + 0.1f * i);
            vertex_ndc(-0.91f + 0.45f * i + 0.02f * k, -0.93f + 0.06f * k, (float)k);
        }
        glEnd();
    }
    glPointSize(3.0f);
    glBegin(GL_POINTS);
    for (i = 0; i < 10; i++) {
        glNormal3f(0.3f * cosf(1.3f * i), 0.3f * sinf(1.3f * i), 0.95f);
        vertex_ndc(-0.83f + 0.18f * i, 0.62f + 0.023f * i, 2.3f + 1.4f * i);
    }
    glEnd();
    glPointSize(1.0f);
    glDisable(GL_LIGHTING);

    glGetFloatv(GL_FOG_COLOR, v);
    log_floats("GL_FOG_COLOR", v, 4);
    glGetFloatv(GL_FOG_START, v);
    glGetFloatv(GL_FOG_END, v + 1);
    log_floats("GL_FOG_START, GL_FOG_END", v, 2);
    log_printf("GL_FOG enabled: %d\n", (int)glIsEnabled(GL_FOG));
    log_error("error");
    gluDeleteQuadric(q);
    finish_frame();
    return test_finish();
}
