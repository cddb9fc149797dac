/* The three fog modes on a floor receding into the distance (a
 * checkerboard of flat quads seen through gluPerspective) with four posts at
 * different depths. Six 64x64 panels: columns GL_LINEAR (start 2, end 14),
 * GL_EXP (density 0.18), GL_EXP2 (density 0.13); the bottom row with
 * glHint(GL_FOG_HINT, GL_FASTEST), the top row GL_NICEST. The fog colour is
 * (0.6, 0.7, 0.9) and its alpha 0.5 does not change the fragment alpha. The
 * floor is finely tessellated so that fog computed per vertex or per
 * fragment gives the same image, and the view is narrow (30 degrees), so
 * that the eye distance and |z_eye| (Mesa uses the latter) stay within a few
 * per cent of each other. The log has the fog state. */
#include "common.h"

static void floor_and_posts(void)
{
    int i, j;
    glBegin(GL_QUADS);
    for (j = 0; j < 24; j++) {
        float z0 = -0.9f * j + 0.013f, z1 = -0.9f * (j + 1) + 0.013f;
        for (i = 0; i < 12; i++) {
            float x0 = -6.0f + i + 0.007f, x1 = x0 + 1.0f;
            if ((i + j) & 1)
                glColor3f(0.9f, 0.3f, 0.1f);
            else
                glColor3f(0.1f, 0.35f, 0.15f);
            glVertex3f(x0, 0.0f, z0);
            glVertex3f(x1, 0.0f, z0);
            glVertex3f(x1, 0.0f, z1);
            glVertex3f(x0, 0.0f, z1);
        }
    }
    for (i = 0; i < 4; i++) {
        float z = -3.1f - 3.3f * i, x = -0.95f + 0.6f * i, wd = 0.3f + 0.25f * i;
        glColor3f(i == 0 ? 1.0f : 0.2f, i == 1 ? 1.0f : 0.1f, i >= 2 ? 1.0f : 0.0f);
        glVertex3f(x, 0.0f, z);
        glVertex3f(x + wd, 0.0f, z);
        glVertex3f(x + wd, 1.6f, z);
        glVertex3f(x, 1.6f, z);
    }
    glEnd();
}

static const char *mode_name(GLint m)
{
    return m == GL_LINEAR ? "GL_LINEAR" : m == GL_EXP ? "GL_EXP" : m == GL_EXP2 ? "GL_EXP2" : "other";
}

int main(int argc, char **argv)
{
    static const GLenum modes[3] = {GL_LINEAR, GL_EXP, GL_EXP2};
    static const GLenum hints[2] = {GL_FASTEST, GL_NICEST};
    GLfloat fog_color[4] = {0.6f, 0.7f, 0.9f, 0.5f};
    GLfloat v[4];
    GLint iv[1];
    int m, h;
    test_init(argc, argv, 192, 128);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_FOG);
    glFogfv(GL_FOG_COLOR, fog_color);
    glFogf(GL_FOG_START, 2.0f);
    glFogf(GL_FOG_END, 14.0f);
    for (h = 0; h < 2; h++) {
        glHint(GL_FOG_HINT, hints[h]);
        for (m = 0; m < 3; m++) {
            glViewport(m * 64, h * 64, 64, 64);
            glMatrixMode(GL_PROJECTION);
            glLoadIdentity();
            gluPerspective(30.0, 1.0, 0.5, 30.0);
            glMatrixMode(GL_MODELVIEW);
            glLoadIdentity();
            gluLookAt(0.03, 1.7, 0.5, 0.0, 0.0, -8.0, 0.0, 1.0, 0.0);
            glFogi(GL_FOG_MODE, modes[m]);
            glFogf(GL_FOG_DENSITY, modes[m] == GL_EXP ? 0.18f : 0.13f);
            floor_and_posts();
            glGetIntegerv(GL_FOG_MODE, iv);
            glGetFloatv(GL_FOG_DENSITY, v);
            log_printf("panel %d: GL_FOG_MODE %s ", h * 3 + m, mode_name(iv[0]));
            log_floats("GL_FOG_DENSITY", v, 1);
        }
    }
    glGetFloatv(GL_FOG_COLOR, v);
    log_floats("GL_FOG_COLOR", v, 4);
    glGetFloatv(GL_FOG_START, v);
    glGetFloatv(GL_FOG_END, v + 1);
    log_floats("GL_FOG_START, GL_FOG_END", v, 2);
    glGetIntegerv(GL_FOG_HINT, iv);
    log_printf("GL_FOG_HINT is GL_NICEST: %s\n", iv[0] == GL_NICEST ? "yes" : "no");
    log_error("error");
    finish_frame();
    return test_finish();
}
