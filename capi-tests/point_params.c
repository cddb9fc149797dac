/* glPointParameter (GL 1.4, ARB/EXT_point_parameters): distance
 * attenuation size * sqrt(1 / (a + b d + c d^2)) under a perspective
 * projection (points near the view axis, where the eye distance and |z_eye|
 * agree), the clamp to GL_POINT_SIZE_MIN/MAX (also without attenuation),
 * the fade threshold (no effect without multisampling), glGet, errors,
 * GL_POINT_BIT and display lists. */
#define GL_GLEXT_PROTOTYPES
#include "common.h"
#include <GL/glext.h>

static void logf1(const char *name, GLenum pname, int n)
{
    GLfloat v[3] = {0, 0, 0};
    glGetFloatv(pname, v);
    log_floats(name, v, n);
}

int main(int argc, char **argv)
{
    GLfloat att[3];
    GLint iv[3];
    GLuint list;
    int i;
    test_init(argc, argv, 96, 96);
    logf1("GL_POINT_SIZE_MIN", GL_POINT_SIZE_MIN, 1);
    logf1("GL_POINT_SIZE_MAX at least 63", GL_POINT_SIZE_MAX, 0);
    logf1("GL_POINT_FADE_THRESHOLD_SIZE", GL_POINT_FADE_THRESHOLD_SIZE, 1);
    logf1("GL_POINT_DISTANCE_ATTENUATION", GL_POINT_DISTANCE_ATTENUATION, 3);
    glGetFloatv(GL_POINT_SIZE_MAX, att);
    log_printf("max >= 63: %d\n", att[0] >= 63.0f);
    glPointParameterf(GL_POINT_SIZE_MIN, -1.0f);
    log_error("min -1");
    glPointParameterf(GL_POINT_SIZE_MAX, -0.5f);
    log_error("max -0.5");
    glPointParameteri(GL_POINT_FADE_THRESHOLD_SIZE, -2);
    log_error("fade -2");
    glPointParameterf(0x1234, 1.0f);
    log_error("bad pname");
    glPointParameteri(GL_POINT_SIZE_MIN, 2);
    glPointParameterfARB(GL_POINT_SIZE_MAX, 40.0f);
    glPointParameterfEXT(GL_POINT_FADE_THRESHOLD_SIZE, 3.5f);
    att[0] = 0.5f; att[1] = -0.25f; att[2] = 0.125f;
    glPointParameterfvEXT(GL_POINT_DISTANCE_ATTENUATION, att);
    log_error("set all");
    logf1("min", GL_POINT_SIZE_MIN, 1);
    logf1("max", GL_POINT_SIZE_MAX, 1);
    logf1("fade", GL_POINT_FADE_THRESHOLD_SIZE, 1);
    logf1("att", GL_POINT_DISTANCE_ATTENUATION, 3);
    glGetIntegerv(GL_POINT_DISTANCE_ATTENUATION, iv);
    log_printf("att as int: %d %d %d\n", iv[0], iv[1], iv[2]);
    /* GL_POINT_BIT restores them. */
    glPushAttrib(GL_POINT_BIT);
    glPointParameterf(GL_POINT_SIZE_MIN, 7.0f);
    att[0] = 1.0f; att[1] = 0.0f; att[2] = 0.0f;
    glPointParameterfvARB(GL_POINT_DISTANCE_ATTENUATION, att);
    glPopAttrib();
    logf1("popped min", GL_POINT_SIZE_MIN, 1);
    logf1("popped att", GL_POINT_DISTANCE_ATTENUATION, 3);
    /* Lists: compiled, not executed. */
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glPointParameterf(GL_POINT_SIZE_MIN, 1.0f);
    glPointParameterf(GL_POINT_SIZE_MAX, 30.0f);
    att[0] = 0.0f; att[1] = 0.0f; att[2] = 1.0f;
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, att);
    glEndList();
    logf1("min after compile", GL_POINT_SIZE_MIN, 1);
    glCallList(list);
    logf1("min after call", GL_POINT_SIZE_MIN, 1);
    logf1("att after call", GL_POINT_DISTANCE_ATTENUATION, 3);

    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    /* Perspective: points near the view axis (a narrow frustum, so that the
     * eye distance and Mesa's |z_eye| agree) at eye distances 2 .. 12, base
     * size 36: 36 / d (integer sizes: softpipe does not round sizes,
     * llvmpipe does), clamped to [1, 30]. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.001, 0.001, -0.001, 0.001, 0.1, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glPointSize(36.0f);
    glBegin(GL_POINTS);
    for (i = 0; i < 6; i++) {
        static const float ds[6] = {2.0f, 3.0f, 4.0f, 6.0f, 9.0f, 12.0f};
        float d = ds[i];
        float x = (-0.62f + 0.25f * i) * d * 0.01f;
        glColor3f(1.0f, i / 6.0f, 0.2f);
        glVertex3f(x, 0.53f * d * 0.01f, -d);
    }
    glEnd();
    /* Clamped by max 30: a near point. */
    glBegin(GL_POINTS);
    glColor3f(0.2f, 1.0f, 0.3f);
    glVertex3f(0.31f * 0.6f * 0.01f, -0.52f * 0.6f * 0.01f, -0.6f);
    glEnd();
    /* Linear attenuation (16 / sqrt(d): sizes 14, 12, 10, 8) through an array and glDrawArrays. */
    {
        static GLfloat pos[4 * 3];
        static const float dl[4] = {1.306122f, 1.777778f, 2.56f, 4.0f};
        att[0] = 0.0f; att[1] = 1.0f; att[2] = 0.0f;
        glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, att);
        glPointSize(16.0f);
        for (i = 0; i < 4; i++) {
            float d = dl[i];
            pos[3 * i] = (0.6f - 0.4f * i) * d * 0.01f;
            pos[3 * i + 1] = -0.613f * d * 0.01f;
            pos[3 * i + 2] = -d;
        }
        glEnableClientState(GL_VERTEX_ARRAY);
        glVertexPointer(3, GL_FLOAT, 0, pos);
        for (i = 0; i < 4; i++) {
            glColor3f(0.3f, 0.25f * i, 1.0f);
            glDrawArrays(GL_POINTS, i, 1);
        }
        glDisableClientState(GL_VERTEX_ARRAY);
    }
    /* No attenuation: size 1 clamped up to min 5, size 20 down to max 9;
     * a fade threshold above the size changes nothing. */
    att[0] = 1.0f; att[1] = 0.0f; att[2] = 0.0f;
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, att);
    ortho_pixels();
    glPointParameterf(GL_POINT_SIZE_MIN, 5.0f);
    glPointParameterf(GL_POINT_SIZE_MAX, 9.0f);
    glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 20.0f);
    glPointSize(1.0f);
    glBegin(GL_POINTS);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    glVertex2f(10.3f, 10.4f);
    glEnd();
    glPointSize(20.0f);
    glBegin(GL_POINTS);
    glColor4f(1.0f, 0.5f, 0.0f, 1.0f);
    glVertex2f(30.3f, 10.4f);
    glEnd();
    finish_frame();
    return test_finish();
}
