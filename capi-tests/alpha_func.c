/* The alpha test (glAlphaFunc, GL_ALPHA_TEST). Rows 0-7 (bottom up): one
 * per function (NEVER, LESS, EQUAL, LEQUAL, GREATER, NOTEQUAL, GEQUAL,
 * ALWAYS) with reference 0.5, each a row of flat quads of alpha 0, 0.25,
 * 127/255, 0.5, 129/255, 0.75, 1 and a quad whose alpha goes smoothly from 0
 * to 1 (the threshold falls inside it). Row 8: out-of-range references
 * (GL_LESS 1.5 and GL_LEQUAL 1.5 clamp to 1, GL_GREATER -0.5 and GL_GEQUAL
 * -0.5 to 0; glGet shows the clamped values), then an
 * alpha-rejected quad in front, which writes no depth (a depth-tested quad
 * behind it shows through), and one that passes, which does. Row 9: lines
 * (width 1 and 3) and points, flat and smooth, under GL_GREATER 0.5. The log has the queried state, the clamped
 * references as glGet returns them, and the errors. The compared alpha is
 * the fragment's float alpha, as the spec and softpipe do.
 *
 * The two Mesa drivers disagree with each other (and with the spec) on two
 * points, so this test draws only cases where they agree: llvmpipe rounds
 * alpha and reference to 8 bits before comparing (a fragment of alpha
 * 128/255 is EQUAL to 0.5 there, GREATER in float), and softpipe compares
 * against the unclamped reference (alpha 1 passes GL_LESS 1.5 there; the spec
 * and llvmpipe clamp the reference to 1 first). swgl follows the spec. */
#include "common.h"

static void quad_a(float x0, float y0, float x1, float y1, float a0, float a1)
{
    glBegin(GL_QUADS);
    glColor4f(0.9f, 0.6f, 0.2f, a0);
    glVertex2f(x0, y0);
    glColor4f(0.2f, 0.6f, 0.9f, a1);
    glVertex2f(x1, y0);
    glVertex2f(x1, y1);
    glColor4f(0.9f, 0.6f, 0.2f, a0);
    glVertex2f(x0, y1);
    glEnd();
}

static void log_ref(const char *label)
{
    GLint i = 0;
    GLfloat f = 0;
    GLboolean b = 0;
    char t[32];
    glGetIntegerv(GL_ALPHA_TEST_REF, &i);
    glGetFloatv(GL_ALPHA_TEST_REF, &f);
    glGetBooleanv(GL_ALPHA_TEST_REF, &b);
    log_printf("%s: GL_ALPHA_TEST_REF float %s int %d bool %d\n", label, fmt_float(t, sizeof t, f), (int)i, (int)b);
}

int main(int argc, char **argv)
{
    static const GLenum funcs[8] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL,
                                    GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
    static const float alphas[7] = {0.0f, 0.25f, 127.0f / 255.0f, 0.5f, 129.0f / 255.0f, 0.75f, 1.0f};
    GLint v = 0;
    int i, j;
    test_init(argc, argv, 120, 110);
    ortho_pixels();
    glClearColor(0.0f, 0.0f, 0.3f, 0.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    log_printf("GL_ALPHA_TEST initially: %d\n", (int)glIsEnabled(GL_ALPHA_TEST));
    glGetIntegerv(GL_ALPHA_TEST_FUNC, &v);
    log_printf("GL_ALPHA_TEST_FUNC initially GL_ALWAYS: %s\n", v == GL_ALWAYS ? "yes" : "no");
    log_ref("initial");

    glEnable(GL_ALPHA_TEST);
    log_printf("GL_ALPHA_TEST enabled: %d\n", (int)glIsEnabled(GL_ALPHA_TEST));
    for (i = 0; i < 8; i++) {
        float y = 2.0f + i * 10.0f;
        glAlphaFunc(funcs[i], 0.5f);
        for (j = 0; j < 7; j++) {
            float x = 2.0f + j * 10.0f;
            quad_a(x, y, x + 8.0f, y + 8.0f, alphas[j], alphas[j]);
        }
        quad_a(72.3f, y, 118.0f, y + 8.0f, 0.0f, 1.0f);
    }
    glGetIntegerv(GL_ALPHA_TEST_FUNC, &v);
    log_printf("GL_ALPHA_TEST_FUNC is GL_ALWAYS: %s\n", v == GL_ALWAYS ? "yes" : "no");
    log_ref("0.5");

    /* Row 8: references out of range. */
    glAlphaFunc(GL_LESS, 1.5f);
    log_ref("1.5");
    quad_a(2.0f, 82.0f, 10.0f, 90.0f, 0.9f, 0.9f);   /* passes */
    glAlphaFunc(GL_LEQUAL, 1.5f);
    quad_a(12.0f, 82.0f, 20.0f, 90.0f, 1.0f, 1.0f);  /* passes: 1 <= 1 */
    glAlphaFunc(GL_GREATER, -0.5f);
    log_ref("-0.5");
    quad_a(22.0f, 82.0f, 30.0f, 90.0f, 0.1f, 0.1f);  /* passes */
    glAlphaFunc(GL_GEQUAL, -0.5f);
    quad_a(32.0f, 82.0f, 40.0f, 90.0f, 0.0f, 0.0f);  /* passes: 0 >= 0 */
    glAlphaFunc(GL_GEQUAL, 0.25f);
    log_ref("0.25");
    glAlphaFunc(GL_LEQUAL, 1.0f / 3.0f);
    log_ref("1/3");

    /* Row 8, right: the alpha test with the depth test. A near quad (z = 0.5
     * window) whose fragments are alpha-rejected must leave the depth buffer
     * alone, so a far quad (z = 0.75) drawn after it with GL_LESS shows; a
     * near quad that passes keeps the far one out. */
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glAlphaFunc(GL_GREATER, 0.5f);
    glColor4f(1, 0, 0, 0.25f); /* rejected */
    glBegin(GL_QUADS);
    glVertex3f(44.0f, 82.0f, 0.0f);
    glVertex3f(60.0f, 82.0f, 0.0f);
    glVertex3f(60.0f, 90.0f, 0.0f);
    glVertex3f(44.0f, 90.0f, 0.0f);
    glColor4f(1, 0, 0, 0.75f); /* passes */
    glVertex3f(64.0f, 82.0f, 0.0f);
    glVertex3f(80.0f, 82.0f, 0.0f);
    glVertex3f(80.0f, 90.0f, 0.0f);
    glVertex3f(64.0f, 90.0f, 0.0f);
    glEnd();
    glAlphaFunc(GL_ALWAYS, 0.0f);
    glColor4f(0, 1, 0, 1);
    glBegin(GL_QUADS);
    glVertex3f(40.0f, 84.0f, -0.5f);
    glVertex3f(84.0f, 84.0f, -0.5f);
    glVertex3f(84.0f, 88.0f, -0.5f);
    glVertex3f(40.0f, 88.0f, -0.5f);
    glEnd();
    glDisable(GL_DEPTH_TEST);

    /* Row 9: lines and points. */
    glAlphaFunc(GL_GREATER, 0.5f);
    glBegin(GL_LINES);
    glColor4f(1, 1, 0, 0.25f); /* rejected */
    glVertex2f(2.0f, 93.5f);
    glVertex2f(30.0f, 93.5f);
    glColor4f(1, 1, 0, 0.75f); /* passes */
    glVertex2f(2.0f, 96.5f);
    glVertex2f(30.0f, 96.5f);
    glColor4f(0, 1, 1, 0.0f); /* smooth: the right half passes */
    glVertex2f(2.0f, 99.5f);
    glColor4f(0, 1, 1, 1.0f);
    glVertex2f(42.0f, 99.5f);
    glEnd();
    glPointSize(3.0f);
    glBegin(GL_POINTS);
    for (i = 0; i < 8; i++) {
        glColor4f(1, 0.5f, 1, i / 7.0f);
        glVertex2f(50.5f + i * 5.0f, 96.5f);
    }
    glEnd();
    glLineWidth(3.0f);
    glBegin(GL_LINES);
    glColor4f(0.5f, 1, 0.5f, 1.0f);
    glVertex2f(50.0f, 104.5f);
    glColor4f(0.5f, 1, 0.5f, 0.0f);
    glVertex2f(110.0f, 104.5f);
    glEnd();
    glLineWidth(1.0f);

    /* Errors: a bad function, and the call inside glBegin/glEnd. */
    glAlphaFunc(GL_ZERO, 0.5f);
    log_error("glAlphaFunc(GL_ZERO)");
    glGetIntegerv(GL_ALPHA_TEST_FUNC, &v);
    log_printf("GL_ALPHA_TEST_FUNC still GL_GREATER: %s\n", v == GL_GREATER ? "yes" : "no");
    glBegin(GL_POINTS);
    glAlphaFunc(GL_LESS, 0.1f);
    glEnd();
    log_error("glAlphaFunc inside glBegin");
    log_ref("after errors");
    glDisable(GL_ALPHA_TEST);
    log_printf("GL_ALPHA_TEST disabled: %d\n", (int)glIsEnabled(GL_ALPHA_TEST));
    finish_frame();
    return test_finish();
}
