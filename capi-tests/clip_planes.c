/* glClipPlane: three user planes (given in object space, transformed by
 * the modelview at the time of the call) cut a smooth-shaded quad and a
 * fan; a plane disabled again stops clipping. The planes are logged back
 * in eye space. */
#include "common.h"

int main(int argc, char **argv)
{
    GLdouble p0[4] = {1.0, 0.0, 0.0, 0.23};     /* keep x >= -0.23 */
    GLdouble p1[4] = {-1.0, -1.0, 0.0, 1.17};   /* keep x + y <= 1.17 */
    GLdouble p2[4] = {0.3, 1.0, 0.0, 0.61};     /* keep 0.3x + y >= -0.61 */
    GLdouble q[4];
    char a[32], b[32], c[32], d[32];
    test_init(argc, argv, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    glClipPlane(GL_CLIP_PLANE0, p0);
    glClipPlane(GL_CLIP_PLANE1, p1);
    glClipPlane(GL_CLIP_PLANE2, p2);
    glEnable(GL_CLIP_PLANE0);
    glEnable(GL_CLIP_PLANE1);
    glEnable(GL_CLIP_PLANE2);

    glBegin(GL_QUADS);
    glColor3f(1, 0, 0); glVertex2f(-0.93f, -0.91f);
    glColor3f(0, 1, 0); glVertex2f(0.91f, -0.93f);
    glColor3f(0, 0, 1); glVertex2f(0.93f, 0.89f);
    glColor3f(0, 1, 0); glVertex2f(-0.89f, 0.93f);
    glEnd();

    /* A plane defined under a translation: it moves with the object. */
    glPushMatrix();
    glTranslatef(-0.5f, 0.5f, 0.0f);
    {
        GLdouble p3[4] = {0.0, -1.0, 0.0, 0.17}; /* keep y <= 0.17 (object) */
        glClipPlane(GL_CLIP_PLANE3, p3);
    }
    glEnable(GL_CLIP_PLANE3);
    glDisable(GL_CLIP_PLANE0);
    glDisable(GL_CLIP_PLANE1);
    glDisable(GL_CLIP_PLANE2);
    glColor3f(1, 1, 0);
    glBegin(GL_TRIANGLES);
    glVertex2f(-0.37f, -0.41f);
    glColor3f(1, 0, 1);
    glVertex2f(0.29f, -0.43f);
    glVertex2f(-0.03f, 0.43f);
    glEnd();
    glPopMatrix();
    glDisable(GL_CLIP_PLANE3);

    glGetClipPlane(GL_CLIP_PLANE1, q);
    log_printf("plane 1: %s %s %s %s\n", fmt_float(a, 32, q[0]), fmt_float(b, 32, q[1]),
               fmt_float(c, 32, q[2]), fmt_float(d, 32, q[3]));
    glGetClipPlane(GL_CLIP_PLANE3, q);
    log_printf("plane 3 (eye space): %s %s %s %s\n", fmt_float(a, 32, q[0]), fmt_float(b, 32, q[1]),
               fmt_float(c, 32, q[2]), fmt_float(d, 32, q[3]));
    log_printf("GL_CLIP_PLANE2 enabled: %d\n", glIsEnabled(GL_CLIP_PLANE2));
    log_error("error");
    finish_frame();
    return test_finish();
}
