/* The alpha test. Eight rows, one per glAlphaFunc function (NEVER, LESS,
 * EQUAL, LEQUAL, GREATER, NOTEQUAL, GEQUAL, ALWAYS from the bottom); each row
 * has five groups, one per reference value: 0, 64/255, 1, then -0.5 and 1.5
 * (clamped to 0 and 1), of six quads with constant alpha 0, 63, 64, 65, 192
 * and 255 (/255) -- in the two clamped groups 1 and 254 instead of 0 and 255
 * (Mesa compares with the unclamped reference, so an alpha equal to the
 * clamped bound would tell the two apart). A quad is drawn where its alpha
 * passes. Alpha values and references are multiples of 1/255, so comparing
 * in fixed point or in floating point gives the same answer. The top band:
 * a quad with alpha varying from 0 to 1 left to right under GL_GEQUAL 0.37
 * (left) and GL_LESS 0.37 (right, with the gradient mirrored). On the right:
 * a fragment rejected by the alpha test writes no depth (a far quad drawn
 * after a near rejected one shows), while an accepted one does (the far quad
 * is hidden). State queries and errors are logged. */
#include "common.h"

static void yes(const char *what, int cond)
{
    log_printf("%s: %s\n", what, cond ? "yes" : "no");
}

static void log_alpha_state(const char *label)
{
    GLint func = 0;
    GLfloat ref = -1.0f;
    GLboolean b = 2;
    char tmp[64];
    glGetIntegerv(GL_ALPHA_TEST_FUNC, &func);
    glGetFloatv(GL_ALPHA_TEST_REF, &ref);
    glGetBooleanv(GL_ALPHA_TEST, &b);
    log_printf("%s: func 0x%04x ref %s enabled %d (glGetBooleanv %d)\n", label, func,
               fmt_float(tmp, sizeof tmp, ref), glIsEnabled(GL_ALPHA_TEST), b);
}

int main(int argc, char **argv)
{
    static const GLenum funcs[8] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL,
                                    GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
    static const float refs[5] = {0.0f, 64.0f / 255.0f, 1.0f, -0.5f, 1.5f};
    static const int alphas[6] = {0, 63, 64, 65, 192, 255};
    static const float rgb[8][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0},
                                    {1, 0, 1}, {0, 1, 1}, {1, 0.5f, 0}, {1, 1, 1}};
    int f, r, a;
    GLdouble dref = -1.0;
    test_init(argc, argv, 224, 96);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 224.0, 0.0, 96.0, 0.0, -1.0); /* z = window depth */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.1f, 0.1f, 0.1f, 0.5f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    log_alpha_state("initial");
    glEnable(GL_ALPHA_TEST);
    log_alpha_state("enabled");

    for (f = 0; f < 8; f++) {
        for (r = 0; r < 5; r++) {
            glAlphaFunc(funcs[f], refs[r]);
            for (a = 0; a < 6; a++) {
                float x = 2.3f + r * 38.0f + a * 6.0f, y = 2.3f + f * 9.0f;
                float k = 0.45f + 0.11f * a;
                int alpha = alphas[a];
                if (r == 3 && alpha == 0)
                    alpha = 1;
                if (r == 4 && alpha == 255)
                    alpha = 254;
                glColor4f(rgb[f][0] * k, rgb[f][1] * k, rgb[f][2] * k, alpha / 255.0f);
                quad_z(x, y, x + 4.9f, y + 7.3f, 0.5f);
            }
        }
    }
    log_alpha_state("after the rows (GL_ALWAYS, 1.5)");

    /* the gradient band */
    glAlphaFunc(GL_GEQUAL, 0.37f);
    glBegin(GL_QUADS);
    glColor4f(1.0f, 0.6f, 0.2f, 0.0f); glVertex3f(2.3f, 76.3f, 0.5f);
    glColor4f(1.0f, 0.6f, 0.2f, 1.0f); glVertex3f(93.4f, 76.3f, 0.5f);
    glColor4f(1.0f, 0.6f, 0.2f, 1.0f); glVertex3f(93.4f, 93.6f, 0.5f);
    glColor4f(1.0f, 0.6f, 0.2f, 0.0f); glVertex3f(2.3f, 93.6f, 0.5f);
    glEnd();
    glAlphaFunc(GL_LESS, 0.37f);
    glBegin(GL_QUADS);
    glColor4f(0.2f, 0.6f, 1.0f, 1.0f); glVertex3f(96.3f, 76.3f, 0.5f);
    glColor4f(0.2f, 0.6f, 1.0f, 0.0f); glVertex3f(187.4f, 76.3f, 0.5f);
    glColor4f(0.2f, 0.6f, 1.0f, 0.0f); glVertex3f(187.4f, 93.6f, 0.5f);
    glColor4f(0.2f, 0.6f, 1.0f, 1.0f); glVertex3f(96.3f, 93.6f, 0.5f);
    glEnd();

    /* alpha test and depth test: x in [190, 222] */
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glAlphaFunc(GL_GREATER, 0.5f);
    /* lower box: near quad rejected (alpha 0.25), then a far quad: visible */
    glColor4f(1.0f, 0.0f, 0.0f, 0.25f);
    quad_z(190.3f, 4.3f, 221.6f, 40.2f, 0.2f);
    glColor4f(0.0f, 1.0f, 0.0f, 1.0f);
    quad_z(194.3f, 8.3f, 217.6f, 36.2f, 0.8f);
    /* upper box: near quad accepted (alpha 0.75) hides the far quad */
    glColor4f(0.0f, 0.0f, 1.0f, 0.75f);
    quad_z(190.3f, 46.3f, 221.6f, 90.2f, 0.2f);
    glColor4f(1.0f, 1.0f, 0.0f, 1.0f);
    quad_z(194.3f, 50.3f, 217.6f, 86.2f, 0.8f);
    /* the alpha test disabled: a rejected-alpha quad at the very front is drawn
     * in the middle of the upper box */
    glDisable(GL_ALPHA_TEST);
    glColor4f(1.0f, 1.0f, 1.0f, 0.1f);
    quad_z(200.3f, 62.3f, 211.6f, 74.2f, 0.1f);
    glDisable(GL_DEPTH_TEST);

    log_printf("== queries\n");
    glAlphaFunc(GL_GEQUAL, 0.25f);
    log_alpha_state("glAlphaFunc(GL_GEQUAL, 0.25)");
    glGetDoublev(GL_ALPHA_TEST_REF, &dref);
    yes("GL_ALPHA_TEST_REF via glGetDoublev is 0.25", fabs(dref - 0.25) < 1e-6);
    glAlphaFunc(GL_LESS, 1.5f);
    log_alpha_state("glAlphaFunc(GL_LESS, 1.5)");
    glAlphaFunc(GL_NOTEQUAL, -0.5f);
    log_alpha_state("glAlphaFunc(GL_NOTEQUAL, -0.5)");
    glAlphaFunc(GL_LEQUAL, 0.75f);
    log_error("valid glAlphaFunc calls");
    glAlphaFunc(GL_ZERO, 0.5f);
    log_error("glAlphaFunc(GL_ZERO, 0.5)");
    log_alpha_state("unchanged after the bad function");
    glAlphaFunc(GL_LESS + 8, 0.5f);
    log_error("glAlphaFunc(GL_LESS + 8, 0.5)");
    glBegin(GL_TRIANGLES);
    glAlphaFunc(GL_GREATER, 0.5f);
    glEnd();
    log_error("glAlphaFunc inside glBegin/glEnd");
    log_alpha_state("unchanged after glBegin/glEnd");
    glEnable(GL_ALPHA_TEST);
    glDisable(GL_ALPHA_TEST);
    log_alpha_state("disabled again");
    log_error("error");

    finish_frame();
    return test_finish();
}
