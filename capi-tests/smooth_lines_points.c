/* GL_LINE_SMOOTH and GL_POINT_SMOOTH (§3.3.2, §3.4.4, §3.12): antialiased
 * lines of several widths and slopes with their coverage in alpha,
 * blended (SRC_ALPHA, ONE_MINUS_SRC_ALPHA) over a background and written
 * unblended (the alpha channel holds the coverage); coverage before the
 * alpha test; line strips and polygon-mode lines; stippled smooth lines
 * and strips; smooth points (Mesa
 * draws discs of diameter max(size, 2) at full alpha); state queries,
 * GL_LINE_BIT / GL_POINT_BIT and hints (log). Point colours keep alpha 1
 * or sizes up to 2: Mesa 22.3 raises the alpha inside larger discs above
 * the fragment's, which swgl does not copy. */
#include "common.h"

static void fan_of_lines(float cx, float cy, float len, float width)
{
    int i;
    glLineWidth(width);
    glBegin(GL_LINES);
    for (i = 0; i < 7; i++) {
        float a = 0.13f + i * 0.47f;
        glColor4f(1.0f, 0.3f + 0.1f * i, 0.2f, 1.0f);
        glVertex2f(cx + 2.1f * cosf(a), cy + 2.1f * sinf(a));
        glColor4f(0.2f, 0.9f, 1.0f - 0.1f * i, 1.0f);
        glVertex2f(cx + len * cosf(a), cy + len * sinf(a));
    }
    glEnd();
}

int main(int argc, char **argv)
{
    GLfloat f[2];
    GLint hint;
    test_init(argc, argv, 160, 160);
    glGetFloatv(GL_SMOOTH_LINE_WIDTH_RANGE, f);
    log_printf("smooth line width range %g %g\n", f[0], f[1]);
    glGetFloatv(GL_SMOOTH_POINT_SIZE_RANGE, f);
    log_printf("smooth point size range %g %g\n", f[0], f[1]);
    log_printf("enabled line %d point %d polygon %d\n", glIsEnabled(GL_LINE_SMOOTH), glIsEnabled(GL_POINT_SMOOTH), glIsEnabled(GL_POLYGON_SMOOTH));
    glPushAttrib(GL_LINE_BIT | GL_POINT_BIT | GL_POLYGON_BIT);
    glEnable(GL_LINE_SMOOTH);
    glEnable(GL_POINT_SMOOTH);
    glEnable(GL_POLYGON_SMOOTH);
    log_printf("set line %d point %d polygon %d\n", glIsEnabled(GL_LINE_SMOOTH), glIsEnabled(GL_POINT_SMOOTH), glIsEnabled(GL_POLYGON_SMOOTH));
    glPopAttrib();
    log_printf("popped line %d point %d polygon %d\n", glIsEnabled(GL_LINE_SMOOTH), glIsEnabled(GL_POINT_SMOOTH), glIsEnabled(GL_POLYGON_SMOOTH));
    glHint(GL_LINE_SMOOTH_HINT, GL_NICEST);
    glGetIntegerv(GL_LINE_SMOOTH_HINT, &hint);
    log_printf("line hint nicest %d\n", hint == GL_NICEST);
    glHint(GL_POINT_SMOOTH_HINT, GL_FASTEST);
    glGetIntegerv(GL_POINT_SMOOTH_HINT, &hint);
    log_printf("point hint fastest %d\n", hint == GL_FASTEST);
    log_error("state");

    ortho_pixels();
    glClearColor(0.1f, 0.1f, 0.25f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    /* Blended smooth lines: fans of widths 1, 1.6, 2.5, 4.3. */
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glEnable(GL_LINE_SMOOTH);
    fan_of_lines(4.3f, 66.2f, 30.7f, 1.0f);
    fan_of_lines(40.3f, 66.2f, 30.7f, 1.6f);
    fan_of_lines(76.3f, 66.2f, 30.7f, 2.5f);
    fan_of_lines(112.3f, 66.2f, 30.7f, 4.3f);
    /* A strip with a steep and a shallow segment, alpha 0.6. */
    glLineWidth(1.3f);
    glBegin(GL_LINE_STRIP);
    glColor4f(1, 1, 1, 0.6f);
    glVertex2f(150.2f, 4.3f);
    glVertex2f(154.7f, 60.6f);
    glColor4f(1, 1, 0, 0.6f);
    glVertex2f(120.4f, 63.1f);
    glEnd();
    /* A triangle drawn as smooth lines. */
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glLineWidth(1.0f);
    glBegin(GL_TRIANGLES);
    glColor4f(1, 0.5f, 0, 1);
    glVertex2f(6.2f, 100.3f); glVertex2f(40.6f, 104.1f); glVertex2f(20.3f, 125.6f);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisable(GL_LINE_SMOOTH);

    /* Smooth points of sizes 1 to 9, blended. */
    glEnable(GL_POINT_SMOOTH);
    {
        static const float sizes[] = {1.0f, 2.0f, 3.3f, 5.6f, 9.0f, 12.4f};
        int i;
        for (i = 0; i < 6; i++) {
            glPointSize(sizes[i]);
            glBegin(GL_POINTS);
            glColor4f(1, 1 - 0.15f * i, 0.3f, 1);
            glVertex2f(50.3f + i * 16.0f, 104.2f);
            glColor4f(0.3f, 1, 1, i < 2 ? 0.5f : 1.0f);
            glVertex2f(50.7f + i * 16.0f, 118.6f);
            glEnd();
        }
    }
    glDisable(GL_POINT_SMOOTH);
    glDisable(GL_BLEND);

    /* Unblended: the coverage lands in the alpha channel. */
    glEnable(GL_LINE_SMOOTH);
    glLineWidth(2.2f);
    glBegin(GL_LINES);
    glColor4f(0.9f, 0.9f, 0.9f, 1);
    glVertex2f(4.4f, 20.2f); glVertex2f(60.6f, 31.7f);
    glVertex2f(4.4f, 12.2f); glVertex2f(60.6f, 12.7f);
    glVertex2f(70.3f, 4.4f); glVertex2f(74.1f, 28.7f);
    glEnd();
    /* The alpha test sees the coverage: only the line's core passes. */
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.5f);
    glLineWidth(3.4f);
    glBegin(GL_LINES);
    glColor4f(0.2f, 1, 0.2f, 1);
    glVertex2f(80.4f, 6.2f); glVertex2f(140.6f, 37.3f);
    glEnd();
    glDisable(GL_ALPHA_TEST);

    /* Stippled smooth lines: each dash gets the end ramps of a segment;
     * along a strip the counter runs on by each segment's length. */
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(2, 0x0f0f);
    glLineWidth(1.0f);
    glBegin(GL_LINES);
    glColor4f(1, 1, 1, 1);
    glVertex2f(3.3f, 132.2f); glVertex2f(90.6f, 134.7f);
    glEnd();
    glLineStipple(1, 0x3c3f);
    glLineWidth(2.6f);
    glBegin(GL_LINE_STRIP);
    glColor4f(1, 0.6f, 0.2f, 1);
    glVertex2f(3.3f, 140.2f); glVertex2f(40.6f, 157.7f); glVertex2f(90.6f, 142.3f); glVertex2f(150.2f, 155.6f);
    glEnd();
    glDisable(GL_LINE_STIPPLE);
    glDisable(GL_LINE_SMOOTH);
    finish_frame();
    return test_finish();
}
