/* glLineStipple (§3.4.2): patterns and repeat factors on x- and y-major
 * lines; the counter restarts for each segment of GL_LINES and at each
 * glBegin, runs on along GL_LINE_STRIP and GL_LINE_LOOP (across many
 * segments and a glDrawArrays strip); wide stippled lines (whole columns
 * masked); GL_LINE_STIPPLE off again; state, factor clamping, GL_LINE_BIT,
 * lists (log). */
#include "common.h"

int main(int argc, char **argv)
{
    static GLfloat strip[40 * 2];
    GLint iv[2];
    GLuint list;
    int i;
    test_init(argc, argv, 128, 128);
    glGetIntegerv(GL_LINE_STIPPLE_PATTERN, iv);
    glGetIntegerv(GL_LINE_STIPPLE_REPEAT, iv + 1);
    log_printf("initial pattern 0x%04x repeat %d enabled %d\n", iv[0], iv[1], glIsEnabled(GL_LINE_STIPPLE));
    glLineStipple(0, 0x1234);
    glGetIntegerv(GL_LINE_STIPPLE_REPEAT, iv + 1);
    log_printf("factor 0 -> %d\n", iv[1]);
    glLineStipple(1000, 0x1234);
    glGetIntegerv(GL_LINE_STIPPLE_REPEAT, iv + 1);
    log_printf("factor 1000 -> %d\n", iv[1]);
    glPushAttrib(GL_LINE_BIT);
    glLineStipple(3, 0xabcd);
    glEnable(GL_LINE_STIPPLE);
    glPopAttrib();
    glGetIntegerv(GL_LINE_STIPPLE_PATTERN, iv);
    glGetIntegerv(GL_LINE_STIPPLE_REPEAT, iv + 1);
    log_printf("popped 0x%04x %d enabled %d\n", iv[0], iv[1], glIsEnabled(GL_LINE_STIPPLE));
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glLineStipple(2, 0x0f0f);
    glEndList();
    glGetIntegerv(GL_LINE_STIPPLE_PATTERN, iv);
    log_printf("after compile 0x%04x\n", iv[0]);
    glCallList(list);
    glGetIntegerv(GL_LINE_STIPPLE_PATTERN, iv);
    glGetIntegerv(GL_LINE_STIPPLE_REPEAT, iv + 1);
    log_printf("after call 0x%04x %d\n", iv[0], iv[1]);
    log_error("state");

    ortho_pixels();
    glClearColor(0.0f, 0.0f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_LINE_STIPPLE);
    /* Patterns and factors on horizontal-ish lines. */
    glLineStipple(1, 0x00ff);
    glBegin(GL_LINES);
    glColor3f(1, 0, 0);
    glVertex2f(3.3f, 124.4f); glVertex2f(120.7f, 125.1f);
    glEnd();
    glLineStipple(3, 0x5555);
    glBegin(GL_LINES);
    glColor3f(0, 1, 0);
    glVertex2f(3.3f, 120.4f); glVertex2f(120.7f, 119.6f);
    glEnd();
    glLineStipple(2, 0x1c47);
    glBegin(GL_LINES);
    glColor3f(1, 1, 0);
    glVertex2f(3.3f, 116.4f); glVertex2f(120.7f, 112.6f);
    /* Each GL_LINES segment restarts the pattern. */
    glColor3f(0, 1, 1);
    glVertex2f(3.3f, 108.4f); glVertex2f(40.7f, 108.6f);
    glVertex2f(44.3f, 108.4f); glVertex2f(81.7f, 108.6f);
    glVertex2f(85.3f, 108.4f); glVertex2f(122.7f, 108.6f);
    glEnd();
    /* A strip runs on: zig-zag of 40 short segments. */
    glLineStipple(1, 0x0f3f);
    glBegin(GL_LINE_STRIP);
    glColor3f(1, 0.5f, 0);
    for (i = 0; i < 40; i++)
        glVertex2f(3.3f + i * 3.0f, 100.4f + (i & 1) * 1.3f);
    glEnd();
    /* The same through an array, twice: each draw restarts. */
    /* (Segments of whole pixels along the major axis: Mesa's draw module
     * advances the counter by each segment's length, the spec by its
     * fragments; they agree there.) */
    for (i = 0; i < 30; i++) {
        strip[2 * i] = 3.3f + i * 2.0f;
        strip[2 * i + 1] = 94.4f + (i & 1) * 0.9f;
    }
    glColor3f(0.6f, 0.6f, 1);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, strip);
    glDrawArrays(GL_LINE_STRIP, 0, 30);
    glTranslatef(62.0f, 0.0f, 0.0f);
    glDrawArrays(GL_LINE_STRIP, 0, 30);
    glLoadIdentity();
    glDisableClientState(GL_VERTEX_ARRAY);
    /* A loop, and y-major lines. */
    glLineStipple(2, 0x3333);
    glBegin(GL_LINE_LOOP);
    glColor3f(1, 0, 1);
    glVertex2f(10.3f, 10.4f); glVertex2f(50.7f, 12.2f); glVertex2f(46.2f, 60.7f); glVertex2f(12.6f, 55.3f);
    glEnd();
    glLineStipple(1, 0xf0f0);
    glBegin(GL_LINES);
    glColor3f(1, 1, 1);
    glVertex2f(60.3f, 5.4f); glVertex2f(64.7f, 85.6f);
    glEnd();
    /* Wide stippled lines. */
    glLineWidth(3.0f);
    glLineStipple(2, 0x0ff0);
    glBegin(GL_LINE_STRIP);
    glColor3f(0.2f, 1, 0.4f);
    glVertex2f(72.3f, 10.4f); glVertex2f(120.7f, 30.2f); glVertex2f(80.2f, 80.7f);
    glEnd();
    glLineWidth(1.0f);
    /* Off again. */
    glDisable(GL_LINE_STIPPLE);
    glBegin(GL_LINES);
    glColor3f(0.5f, 0.5f, 0.5f);
    glVertex2f(3.3f, 88.4f); glVertex2f(120.7f, 88.6f);
    glEnd();
    finish_frame();
    return test_finish();
}
