/* The secondary colour and GL_COLOR_SUM without lighting (GL 1.4). The
 * bottom row has eight flat quads, each with the primary colour
 * (0.3, 0.2, 0.1) and a secondary colour from one glSecondaryColor3 variant
 * (f, fv, d, ub, b, s, us, i: the signed types map the most negative value
 * to -1, clamped to 0 with the colour), drawn with GL_COLOR_SUM disabled: only
 * the primary colour shows. The second row repeats them with GL_COLOR_SUM
 * enabled (the sum is clamped; the secondary alpha is not added). The third
 * row has smooth triangles with per-vertex secondary colours, the same
 * triangles flat (the provoking vertex's primary and secondary colours), and
 * a triangle strip from glSecondaryColorPointer arrays. The top row has
 * lines (width 1 and 3, one colour per wide line) and points with secondary
 * colours, and a quad whose primary alpha 0.5 stays 0.5. The log has the
 * current secondary colour after each variant and GL_COLOR_SUM. */
#define GL_GLEXT_PROTOTYPES
#include "common.h"
#include <GL/glext.h>

#ifndef GL_COLOR_SUM
#define GL_COLOR_SUM 0x8458
#endif
#ifndef GL_SECONDARY_COLOR_ARRAY
#define GL_SECONDARY_COLOR_ARRAY 0x845E
#endif
#ifndef GL_CURRENT_SECONDARY_COLOR
#define GL_CURRENT_SECONDARY_COLOR 0x8459
#endif

static void secondary_variant(int i)
{
    static const GLfloat fv[3] = {0.1f, 0.7f, 0.2f};
    switch (i) {
    case 0: glSecondaryColor3f(0.6f, 0.1f, 0.3f); break;
    case 1: glSecondaryColor3fv(fv); break;
    case 2: glSecondaryColor3d(0.2, 0.3, 0.8); break;
    case 3: glSecondaryColor3ub(255, 128, 0); break;
    case 4: glSecondaryColor3b(127, 32, -128); break;
    case 5: glSecondaryColor3s(16384, -32768, 32767); break;
    case 6: glSecondaryColor3us(0, 40000, 13107); break;
    default: glSecondaryColor3i(0x7fffffff, 0x7fffffff / 2, 0); break;
    }
}

static void quad_at(float x0, float y0, float x1, float y1)
{
    glBegin(GL_QUADS);
    glVertex2f(x0, y0);
    glVertex2f(x1, y0);
    glVertex2f(x1, y1);
    glVertex2f(x0, y1);
    glEnd();
}

static void triangles(float x0)
{
    glBegin(GL_TRIANGLES);
    glColor3f(0.2f, 0.1f, 0.4f);
    glSecondaryColor3f(0.7f, 0.0f, 0.0f);
    glVertex2f(x0 + 1.3f, 62.2f);
    glColor3f(0.1f, 0.3f, 0.1f);
    glSecondaryColor3f(0.0f, 0.6f, 0.1f);
    glVertex2f(x0 + 19.6f, 63.1f);
    glColor3f(0.3f, 0.1f, 0.2f);
    glSecondaryColor3f(0.1f, 0.2f, 0.7f);
    glVertex2f(x0 + 9.7f, 88.4f);
    glColor3f(0.5f, 0.5f, 0.0f);
    glSecondaryColor3f(0.5f, 0.0f, 0.6f);
    glVertex2f(x0 + 22.3f, 62.6f);
    glColor3f(0.0f, 0.2f, 0.3f);
    glSecondaryColor3f(0.6f, 0.7f, 0.0f);
    glVertex2f(x0 + 40.6f, 88.2f);
    glColor3f(0.1f, 0.0f, 0.1f);
    glSecondaryColor3f(0.0f, 0.9f, 0.9f);
    glVertex2f(x0 + 21.4f, 87.7f);
    glEnd();
}

int main(int argc, char **argv)
{
    static const GLfloat strip_v[8][2] = {{90.2f, 62.3f}, {91.1f, 88.6f}, {99.6f, 62.8f}, {100.3f, 88.1f},
                                          {109.4f, 62.2f}, {110.2f, 88.7f}, {124.7f, 62.9f}, {125.3f, 88.4f}};
    static const GLubyte strip_c[8][3] = {{40, 20, 20}, {40, 20, 20}, {20, 40, 20}, {20, 40, 20},
                                          {20, 20, 40}, {20, 20, 40}, {60, 60, 60}, {60, 60, 60}};
    static const GLfloat strip_s[8][3] = {{0.9f, 0, 0}, {0, 0.9f, 0}, {0, 0, 0.9f}, {0.5f, 0.5f, 0},
                                          {0, 0.5f, 0.5f}, {0.5f, 0, 0.5f}, {0.2f, 0.2f, 0.2f}, {0.7f, 0.7f, 0.7f}};
    GLfloat v[4];
    int i, pass;
    test_init(argc, argv, 128, 128);
    ortho_pixels();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    log_printf("GL_COLOR_SUM initially: %d\n", (int)glIsEnabled(GL_COLOR_SUM));

    /* Rows 0 and 1: the variants, without and with the colour sum. */
    for (pass = 0; pass < 2; pass++) {
        float y = pass == 0 ? 2.3f : 30.3f;
        if (pass)
            glEnable(GL_COLOR_SUM);
        for (i = 0; i < 8; i++) {
            float x = 1.3f + 16.0f * i;
            glColor4f(0.3f, 0.2f, 0.1f, 1.0f);
            secondary_variant(i);
            if (pass == 0) {
                glGetFloatv(GL_CURRENT_SECONDARY_COLOR, v);
                log_printf("variant %d ", i);
                log_floats("GL_CURRENT_SECONDARY_COLOR", v, 4);
            }
            quad_at(x, y, x + 13.4f, y + 24.6f);
        }
    }
    log_printf("GL_COLOR_SUM enabled: %d\n", (int)glIsEnabled(GL_COLOR_SUM));

    /* Row 2: smooth and flat triangles, then a strip from arrays. */
    triangles(1.1f);
    glShadeModel(GL_FLAT);
    triangles(44.2f);
    glShadeModel(GL_SMOOTH);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, strip_v);
    glColorPointer(3, GL_UNSIGNED_BYTE, 0, strip_c);
    glSecondaryColorPointer(3, GL_FLOAT, 0, strip_s);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 8);
    glDisableClientState(GL_SECONDARY_COLOR_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    log_printf("GL_SECONDARY_COLOR_ARRAY enabled: %d\n", (int)glIsEnabled(GL_SECONDARY_COLOR_ARRAY));

    /* Row 3: lines, points, alpha. */
    glBegin(GL_LINES);
    glColor3f(0.1f, 0.1f, 0.4f);
    glSecondaryColor3f(0.8f, 0.0f, 0.0f);
    glVertex2f(2.2f, 93.5f);
    glColor3f(0.3f, 0.1f, 0.0f);
    glSecondaryColor3f(0.0f, 0.0f, 0.6f);
    glVertex2f(40.7f, 101.5f);
    glEnd();
    glLineWidth(3.0f);
    glBegin(GL_LINES);
    glColor3f(0.2f, 0.4f, 0.1f);
    glSecondaryColor3f(0.5f, 0.0f, 0.7f);
    glVertex2f(2.2f, 110.5f);
    glVertex2f(40.6f, 119.5f);
    glEnd();
    glLineWidth(1.0f);
    glPointSize(4.0f);
    glBegin(GL_POINTS);
    for (i = 0; i < 6; i++) {
        glColor3f(0.1f * i, 0.2f, 0.1f);
        glSecondaryColor3f(0.0f, 0.15f * i, 0.9f - 0.15f * i);
        glVertex2f(50.0f + 7.0f * i, 96.0f + 3.0f * (i & 1));
    }
    glEnd();
    glPointSize(1.0f);
    glColor4f(0.4f, 0.3f, 0.2f, 0.5f);
    glSecondaryColor3f(0.3f, 0.5f, 0.7f);
    quad_at(92.3f, 93.2f, 125.6f, 125.4f);
    glDisable(GL_COLOR_SUM);
    glColor4f(0.4f, 0.3f, 0.2f, 0.5f);
    quad_at(50.3f, 107.2f, 88.6f, 125.1f);
    log_error("error");
    finish_frame();
    return test_finish();
}
