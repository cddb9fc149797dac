/* Colours outside [0, 1] are clamped per vertex before they are interpolated
 * (§2.14.6), so a gradient from (2, 0, 0) to black is half red in the middle,
 * not saturated; alpha is clamped too. */
#include "common.h"

int main(int argc, char **argv)
{
    test_init(argc, argv, 96, 64);
    ortho_pixels();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(-3.0f, 1.0f, 0.0f); glVertex2f(2.3f, 2.2f);
    glColor3f(-3.0f, 1.0f, 0.0f); glVertex2f(44.6f, 3.1f);
    glColor3f(1.0f, 0.0f, 4.0f);  glVertex2f(22.4f, 30.3f);
    glEnd();
    glBegin(GL_LINES);
    glColor3f(2.0f, 0.0f, 0.0f); glVertex2f(2.3f, 40.4f);
    glColor3f(0.0f, 0.0f, 0.0f); glVertex2f(44.7f, 40.4f);
    glColor4f(0.0f, 3.0f, -1.0f, 2.0f); glVertex2f(2.3f, 50.4f);
    glColor4f(0.0f, -1.0f, 2.0f, -5.0f); glVertex2f(44.7f, 50.4f);
    glEnd();
    glGetError();
    log_error("after clamped colours");
    finish_frame();
    return test_finish();
}
