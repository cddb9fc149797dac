/* Facing of zero-area polygons: a degenerate triangle (two equal vertices)
 * and a collinear one are back-facing under both glFrontFace(GL_CCW) and
 * GL_CW (§3.5.1: front-facing only when the signed area has the front sign).
 * Drawn in polygon mode GL_LINE, culling back faces, then front faces. */
#include "common.h"

static void degenerate(float x, float y)
{
    glBegin(GL_TRIANGLES);
    glVertex2f(x + 0.3f, y + 0.2f); glVertex2f(x + 20.6f, y + 18.7f); glVertex2f(x + 20.6f, y + 18.7f);
    glVertex2f(x + 2.3f, y + 6.2f); glVertex2f(x + 12.4f, y + 10.2f); glVertex2f(x + 22.5f, y + 14.2f);
    glEnd();
}

int main(int argc, char **argv)
{
    static const GLenum fronts[2] = {GL_CCW, GL_CW};
    static const GLenum culls[2] = {GL_BACK, GL_FRONT};
    int f, c;
    test_init(argc, argv, 96, 48);
    ortho_pixels();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glEnable(GL_CULL_FACE);
    glColor3f(1, 1, 0);
    for (f = 0; f < 2; f++)
        for (c = 0; c < 2; c++) {
            glFrontFace(fronts[f]);
            glCullFace(culls[c]);
            degenerate(1.0f + (f * 2 + c) * 24.0f, 12.0f);
        }
    log_error("after degenerate triangles");
    finish_frame();
    return test_finish();
}
