/* Non-antialiased lines of width 1 and 3 (a wide x-major line is widened
 * vertically, a y-major one horizontally) in a fan of directions, and a
 * wide line strip. Invalid widths are GL_INVALID_VALUE. */
#include "common.h"

/* One colour per line: how a colour gradient spreads across the width
 * of a wide line is left open by the spec (and differs within Mesa). */
static void fan(float cx, float cy)
{
    int i;
    glBegin(GL_LINES);
    for (i = 0; i < 8; i++) {
        float a = 0.19f + i * 0.785f;
        glColor3f((i & 1) ? 1.0f : 0.2f, (i & 2) ? 1.0f : 0.2f, (i & 4) ? 1.0f : 0.2f);
        glVertex2f(cx + 3.1f * cosf(a), cy + 3.1f * sinf(a));
        glVertex2f(cx + 13.3f * cosf(a), cy + 13.3f * sinf(a));
    }
    glEnd();
}

int main(int argc, char **argv)
{
    GLfloat w = 0.0f;
    char t[32];
    test_init(argc, argv, 96, 64);
    ortho_pixels();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glLineWidth(1.0f);
    fan(16.37f, 16.21f);
    glLineWidth(3.0f);
    fan(48.29f, 16.43f);
    glLineWidth(3.0f);
    glColor3f(1, 1, 1);
    glBegin(GL_LINE_STRIP);
    glVertex2f(66.3f, 4.2f); glVertex2f(92.7f, 9.6f); glVertex2f(70.1f, 28.3f);
    glVertex2f(88.2f, 58.7f);
    glEnd();
    glColor3f(0, 1, 0);
    glBegin(GL_LINES);
    glVertex2f(4.3f, 40.2f); glVertex2f(60.7f, 43.4f);   /* x-major, shallow */
    glVertex2f(5.2f, 50.3f); glVertex2f(58.6f, 61.1f);
    glVertex2f(66.6f, 36.3f); glVertex2f(69.2f, 62.3f);  /* y-major, steep */
    glEnd();
    glGetFloatv(GL_LINE_WIDTH, &w);
    log_printf("GL_LINE_WIDTH: %s\n", fmt_float(t, sizeof t, w));
    glLineWidth(0.0f);
    log_error("glLineWidth(0)");
    glLineWidth(-1.0f);
    log_error("glLineWidth(-1)");
    glGetFloatv(GL_LINE_WIDTH, &w);
    log_printf("GL_LINE_WIDTH unchanged: %s\n", fmt_float(t, sizeof t, w));
    finish_frame();
    return test_finish();
}
