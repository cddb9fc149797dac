/* gluSphere, gluCylinder and gluDisk in flat colours with depth testing:
 * a sphere pierced by a cylinder, standing on a disk (with a hole). */
#include "common.h"

int main(int argc, char **argv)
{
    GLUquadric *q;
    test_init(argc, argv, 96, 96);
    glClearColor(0.0f, 0.0f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, 1.0, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.3, 3.1, 7.9, 0.0, 0.2, 0.0, 0.0, 1.0, 0.0);
    q = gluNewQuadric();
    gluQuadricDrawStyle(q, GLU_FILL);

    glColor3f(1.0f, 0.2f, 0.2f);
    gluSphere(q, 1.3, 32, 16);

    glColor3f(0.2f, 1.0f, 0.2f);
    glPushMatrix();
    glTranslatef(-2.6f, 0.1f, 0.3f);
    glRotatef(90.0f, 0.0f, 1.0f, 0.0f);
    gluCylinder(q, 0.45, 0.35, 5.3, 24, 4);
    glPopMatrix();

    glColor3f(0.9f, 0.9f, 0.2f);
    glPushMatrix();
    glTranslatef(0.0f, -1.3f, 0.0f);
    glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
    gluDisk(q, 0.8, 2.9, 32, 3);
    glPopMatrix();

    gluDeleteQuadric(q);
    log_error("error");
    finish_frame();
    return test_finish();
}
