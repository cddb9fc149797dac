/* Modelview stack: glPushMatrix/glPopMatrix with nested glTranslate,
 * glRotate and glScale (float and double), drawing an asymmetric "flag" so
 * that rotations and mirrorings are visible. Logs the stack depth. */
#include "common.h"

static void flag(float r, float g, float b)
{
    glColor3f(r, g, b);
    glBegin(GL_TRIANGLES);
    glVertex2f(0.0f, 0.0f); glVertex2f(1.0f, 0.0f); glVertex2f(0.0f, 2.0f);
    glVertex2f(0.0f, 2.0f); glVertex2f(1.0f, 0.0f); glVertex2f(0.6f, 1.7f);
    glEnd();
    glColor3f(1, 1, 1);
    glBegin(GL_TRIANGLES);
    glVertex2f(0.0f, 2.0f); glVertex2f(0.0f, 1.4f); glVertex2f(-0.7f, 1.7f);
    glEnd();
}

static void log_depth(const char *label)
{
    GLint d = -1;
    glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &d);
    log_printf("%s: modelview stack depth %d\n", label, d);
}

int main(int argc, char **argv)
{
    test_init(argc, argv, 80, 80);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-10.0, 10.0, -10.0, 10.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.2f, 0.2f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    log_depth("start");

    glTranslatef(0.137f, 0.213f, 0.0f);
    glPushMatrix();
    glTranslatef(-8.0f, -8.0f, 0.0f);
    glScalef(2.0f, 2.0f, 1.0f);
    flag(1, 0, 0);
    glPushMatrix();
    log_depth("nested");
    glTranslatef(3.0f, 0.0f, 0.0f);
    glRotatef(-30.0f, 0.0f, 0.0f, 1.0f);
    flag(0, 1, 0);
    glPopMatrix();
    glTranslated(6.0, 0.0, 0.0);
    glScaled(-1.0, 1.0, 1.0);           /* mirrored */
    flag(0, 0, 1);
    glPopMatrix();
    log_depth("after pops");

    glPushMatrix();
    glTranslatef(2.0f, 2.0f, 0.0f);
    glRotated(135.0, 0.0, 0.0, 1.0);
    glScalef(2.5f, 1.5f, 1.0f);
    flag(1, 1, 0);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(6.0f, 1.0f, 0.0f);
    glRotatef(180.0f, 1.0f, 0.0f, 0.0f); /* flip about x: upside down */
    glScalef(2.0f, 2.0f, 2.0f);
    flag(1, 0, 1);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(-5.0f, 3.0f, 0.0f);
    glRotatef(60.0f, 1.0f, 1.0f, 1.0f);  /* axis is normalised */
    glScalef(2.0f, 2.0f, 2.0f);
    flag(0, 1, 1);
    glPopMatrix();

    /* Back at the base transform: a flag at the top right. */
    glTranslatef(6.0f, 5.0f, 0.0f);
    flag(1, 0.6f, 0.2f);

    log_depth("end");
    log_error("after drawing");
    finish_frame();
    return test_finish();
}
