/* glColor in every type: unsigned types map [0, max] to [0, 1]; signed
 * types map their range to [-1, 1], and negative colours clamp to 0 in the
 * framebuffer. Alpha is written to the (RGBA) framebuffer too. */
#include "common.h"
#include <limits.h>

static int cell = 0;

static void next_rect(void)
{
    float x = 1.3f + (cell % 4) * 16.0f, y = 1.3f + (cell / 4) * 16.0f;
    glRectf(x, y, x + 13.4f, y + 13.4f);
    cell++;
}

int main(int argc, char **argv)
{
    static const GLbyte bv[4] = {127, 32, -128, 127};
    static const GLubyte ubv[4] = {64, 255, 191, 255};
    static const GLshort sv[4] = {8192, -32768, 32767, 24576};
    static const GLushort usv[4] = {16384, 49152, 65535, 65535};
    static const GLint iv[4] = {INT_MAX, 0, 536870912, INT_MAX};
    static const GLuint uiv[4] = {1073741824u, 3221225472u, 0u, 3221225472u};
    static const GLfloat fv[4] = {0.8f, 0.6f, 0.2f, 0.4f};
    static const GLdouble dv[4] = {0.2, 0.4, 1.0, 1.0};
    test_init(argc, argv, 64, 64);
    ortho_pixels();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    /* Row 0: 3-component scalar forms */
    glColor3b(127, 32, -128); next_rect();
    glColor3ub(64, 255, 191); next_rect();
    glColor3s(8192, -32768, 32767); next_rect();
    glColor3us(16384, 49152, 65535); next_rect();
    /* Row 1 */
    glColor3i(INT_MAX, 0, 536870912); next_rect();
    glColor3ui(1073741824u, 3221225472u, 0u); next_rect();
    glColor3f(0.8f, 0.6f, 0.2f); next_rect();
    glColor3d(0.2, 0.4, 1.0); next_rect();
    /* Row 2: 4-component vector forms (alpha lands in the framebuffer) */
    glColor4bv(bv); next_rect();
    glColor4ubv(ubv); next_rect();
    glColor4sv(sv); next_rect();
    glColor4usv(usv); next_rect();
    /* Row 3 */
    glColor4iv(iv); next_rect();
    glColor4uiv(uiv); next_rect();
    glColor4fv(fv); next_rect();
    glColor4dv(dv); next_rect();

    log_error("after colours");
    finish_frame();
    return test_finish();
}
