/* GL_DEPTH_CLAMP (GL_ARB_depth_clamp / GL_NV_depth_clamp): the near and far
 * planes no longer clip; fragment depths are clamped to the depth range.
 * Left: a floor from in front of the near plane to beyond the far plane,
 * without (top) and with (bottom) the clamp, depth range [0.2, 0.7], then a
 * wall at window depth 0.25 drawn with GL_LESS: it hides the floor beyond
 * 0.25 and not the clamped near part at 0.2. Right: a triangle with a
 * vertex behind the eye (clipped at w > 0 only), lines and points beyond
 * near and far, a user clip plane that still clips, and an infinite-far
 * projection with geometry at infinity (w = 0). Depths read back and the
 * state (enable, glGet, GL_TRANSFORM_BIT, GL_ENABLE_BIT, lists) are logged. */
#include "common.h"

#ifndef GL_DEPTH_CLAMP
#define GL_DEPTH_CLAMP 0x864F
#endif

static double depth_at(int x, int y)
{
    GLuint d = 0;
    glReadPixels(x, y, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &d);
    return (double)d / 4294967295.0;
}

static void floor_quad(void)
{
    glBegin(GL_QUADS);
    glColor3f(0.9f, 0.3f, 0.2f);
    glVertex3f(-5.0f, -0.5f, -0.3f);
    glVertex3f(5.0f, -0.5f, -0.3f);
    glColor3f(0.2f, 0.3f, 0.9f);
    glVertex3f(5.0f, -0.5f, -30.0f);
    glVertex3f(-5.0f, -0.5f, -30.0f);
    glEnd();
}

static void wall_at_window_depth(float zw)
{
    /* In window coordinates of the viewport, at window depth zw in range [0.2, 0.7]. */
    float ndc = ((zw - 0.2f) / 0.5f) * 2.0f - 1.0f;
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    glColor3f(0.3f, 0.8f, 0.3f);
    quad_z(-0.93f, -0.97f, 0.91f, 0.93f, ndc);
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    char tmp[64];
    GLint iv = 7;
    GLboolean bv = 7;
    GLuint list;
    int half;
    test_init(argc, argv, 128, 128);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);

    log_printf("initial enabled: %d\n", glIsEnabled(GL_DEPTH_CLAMP));
    glGetIntegerv(GL_DEPTH_CLAMP, &iv);
    log_printf("initial glGetIntegerv: %d\n", iv);
    log_error("initial error");

    /* Left column: floors. */
    glDepthRange(0.2, 0.7);
    for (half = 0; half < 2; half++) {
        glViewport(0, half == 0 ? 64 : 0, 64, 64);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        if (half == 1)
            glEnable(GL_DEPTH_CLAMP);
        floor_quad();
        glFinish();
        {
            int y;
            log_printf("%s depths:", half == 0 ? "unclamped" : "clamped");
            for (y = 2; y < 32; y += 6)
                log_printf(" %s", fmt_float(tmp, sizeof tmp, depth_at(32, (half == 0 ? 64 : 0) + y)));
            log_printf("\n");
        }
        wall_at_window_depth(0.25f);
        glDisable(GL_DEPTH_CLAMP);
    }
    glDepthRange(0.0, 1.0);

    /* Top right: a triangle reaching behind the eye. */
    glViewport(64, 64, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_CLAMP);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 1.0f, 0.0f);
    glVertex3f(-1.03f, -1.1f, -3.1f);
    glColor3f(0.0f, 1.0f, 1.0f);
    glVertex3f(1.07f, -1.02f, -3.05f);
    glColor3f(1.0f, 0.0f, 1.0f);
    glVertex3f(0.03f, 0.31f, 2.0f);
    glEnd();
    /* Lines and points in front of near and beyond far (both drawn, at the
     * clamped depths). */
    glDepthFunc(GL_LEQUAL); /* the far ones clamp to 1, the cleared depth */
    glLineWidth(2.0f);
    glBegin(GL_LINES);
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex3f(-0.3f, 0.45f, -0.5f);
    glVertex3f(0.6f, 0.2f, -0.5f);
    glColor3f(1.0f, 0.5f, 0.0f);
    glVertex3f(-12.0f, 9.3f, -20.0f);
    glVertex3f(12.0f, 8.1f, -20.0f);
    glEnd();
    glLineWidth(1.0f);
    glPointSize(4.0f);
    glBegin(GL_POINTS);
    glColor3f(0.5f, 1.0f, 0.5f);
    glVertex3f(-0.4f, 0.6f, -0.6f);
    glVertex3f(-8.3f, 12.2f, -25.0f);
    glEnd();
    glPointSize(1.0f);
    glDepthFunc(GL_LESS);
    glFinish();
    log_printf("line in front of near, depth: %s\n", fmt_float(tmp, sizeof tmp, depth_at(96, 119)));
    log_printf("line beyond far, depth: %s\n", fmt_float(tmp, sizeof tmp, depth_at(96, 110)));

    /* Bottom right: a user clip plane still clips (x < 0.2 kept), and an
     * infinite-far projection: a triangle at infinity (w = 0) and a quad far
     * away (z = -1e6), both drawn at the far end (depth 1, GL_LEQUAL against
     * a cleared 1.0). */
    glViewport(64, 0, 64, 64);
    glScissor(64, 0, 64, 64);
    glEnable(GL_SCISSOR_TEST);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    {
        static const GLfloat inf[16] = {1.5f, 0, 0, 0, 0, 1.5f, 0, 0, 0, 0, -1.0f, -1.0f, 0, 0, -2.0f, 0};
        static const GLdouble plane[4] = {-1.0, 0.0, 0.0, 0.2};
        glMatrixMode(GL_PROJECTION);
        glLoadMatrixf(inf);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glDepthFunc(GL_LEQUAL);
        glBegin(GL_TRIANGLES);
        glColor3f(0.9f, 0.9f, 0.9f);
        glVertex4f(-0.93f, -0.31f, -1.0f, 0.0f);
        glVertex4f(-0.12f, -0.87f, -1.0f, 0.0f);
        glVertex4f(-0.41f, 0.63f, -1.0f, 0.0f);
        glEnd();
        glColor3f(0.6f, 0.2f, 0.8f);
        glBegin(GL_QUADS);
        glVertex3f(0.1e6f, -0.9e6f, -1.0e6f);
        glVertex3f(0.6e6f, -0.9e6f, -1.0e6f);
        glVertex3f(0.6e6f, -0.2e6f, -1.0e6f);
        glVertex3f(0.1e6f, -0.2e6f, -1.0e6f);
        glEnd();
        glDepthFunc(GL_LESS);
        glClipPlane(GL_CLIP_PLANE0, plane);
        glEnable(GL_CLIP_PLANE0);
        glColor3f(0.2f, 0.9f, 0.4f);
        glBegin(GL_TRIANGLES);
        glVertex3f(-0.5f, 0.2f, -0.4f);
        glVertex3f(0.9f, 0.25f, -0.45f);
        glVertex3f(0.3f, 0.9f, -0.3f);
        glEnd();
        glDisable(GL_CLIP_PLANE0);
    }
    glFinish();
    log_printf("at infinity, depth: %s\n", fmt_float(tmp, sizeof tmp, depth_at(64 + 20, 28)));

    /* State. */
    glViewport(0, 0, 128, 128);
    log_printf("enabled: %d\n", glIsEnabled(GL_DEPTH_CLAMP));
    glGetBooleanv(GL_DEPTH_CLAMP, &bv);
    log_printf("glGetBooleanv: %d\n", bv);
    glPushAttrib(GL_TRANSFORM_BIT);
    glDisable(GL_DEPTH_CLAMP);
    glPopAttrib();
    log_printf("after GL_TRANSFORM_BIT pop: %d\n", glIsEnabled(GL_DEPTH_CLAMP));
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_DEPTH_CLAMP);
    glPopAttrib();
    log_printf("after GL_ENABLE_BIT pop: %d\n", glIsEnabled(GL_DEPTH_CLAMP));
    glPushAttrib(GL_DEPTH_BUFFER_BIT);
    glDisable(GL_DEPTH_CLAMP);
    glPopAttrib();
    log_printf("after GL_DEPTH_BUFFER_BIT pop (not its group): %d\n", glIsEnabled(GL_DEPTH_CLAMP));
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glEnable(GL_DEPTH_CLAMP);
    glEndList();
    log_printf("after compiling glEnable: %d\n", glIsEnabled(GL_DEPTH_CLAMP));
    glCallList(list);
    log_printf("after calling it: %d\n", glIsEnabled(GL_DEPTH_CLAMP));
    glDisable(GL_DEPTH_CLAMP);
    log_error("error");
    finish_frame();
    return test_finish();
}
