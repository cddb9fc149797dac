/* Clipping against the left/right/bottom/top planes (clip volume
 * -w <= x, y <= w) with colour interpolation: big triangles, lines and a
 * polygon crossing the window sides, points just inside and far outside.
 * The viewport is inset so clipping is visible (not hidden by the window). */
#include "common.h"

int main(int argc, char **argv)
{
    test_init(argc, argv, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.2f, 0.2f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glViewport(8, 8, 48, 48);

    glBegin(GL_TRIANGLES);               /* crosses left, bottom and top */
    glColor3f(1, 0, 0); glVertex2f(-2.3f, -1.7f);
    glColor3f(0, 1, 0); glVertex2f(0.41f, -0.37f);
    glColor3f(0, 0, 1); glVertex2f(-1.1f, 2.9f);
    glEnd();

    glBegin(GL_TRIANGLES);               /* all three vertices outside, corner inside */
    glColor3f(1, 1, 0); glVertex2f(0.23f, 1.31f);
    glColor3f(0, 1, 1); glVertex2f(1.33f, 0.21f);
    glColor3f(1, 0, 1); glVertex2f(1.7f, 1.9f);
    glEnd();

    glBegin(GL_POLYGON);                 /* crosses the right side */
    glColor3f(1, 1, 1); glVertex2f(0.53f, -0.93f);
    glColor3f(1, 1, 1); glVertex2f(1.71f, -0.89f);
    glColor3f(0, 0, 0); glVertex2f(1.63f, -0.21f);
    glColor3f(0, 0, 0); glVertex2f(0.61f, -0.29f);
    glEnd();

    glBegin(GL_LINES);
    glColor3f(1, 1, 0); glVertex2f(-1.7f, 0.63f);   /* through left and right */
    glColor3f(0, 0, 1); glVertex2f(1.9f, 0.83f);
    glColor3f(0, 1, 0); glVertex2f(0.13f, -1.9f);   /* through bottom */
    glColor3f(1, 0, 0); glVertex2f(0.27f, 0.21f);
    glColor3f(1, 1, 1); glVertex2f(-1.9f, -1.3f);   /* entirely outside */
    glColor3f(1, 1, 1); glVertex2f(-1.2f, -1.8f);
    glEnd();

    glPointSize(3.0f);
    glBegin(GL_POINTS);
    glColor3f(1, 0.25f, 0); glVertex2f(0.93f, 0.03f);  /* inside */
    glColor3f(1, 0.25f, 0); glVertex2f(-0.07f, -0.95f); /* inside */
    glColor3f(1, 1, 1); glVertex2f(1.5f, 0.5f);        /* outside */
    glColor3f(1, 1, 1); glVertex2f(-0.5f, -1.5f);      /* outside */
    glEnd();

    log_error("after clipping");
    finish_frame();
    return test_finish();
}
