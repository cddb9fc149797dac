/* glCopyPixels (§4.3.3 of the 1.5 spec) in a 160x120 window with depth 24
 * and stencil 8. A 24x20 source pattern (four flat rectangles with
 * distinct colours and alphas on whole-pixel edges, and a smooth-shaded
 * triangle over them) is copied to raster positions x.37 / y.37:
 *   row 1  a plain copy; a 12x10 part zoomed (2, 2); the whole pattern
 *          zoomed (-1, 1) (mirrored leftwards from the raster position);
 *          a copy blended (SRC_ALPHA, ONE_MINUS_SRC_ALPHA: the copied
 *          alpha) over a background quad; a copy whose destination runs
 *          off the right edge of the window;
 *   row 2  overlapping copies, shifted by (+3, +2) and by (-4, -3): the
 *          result is the original source, as if it was read first; a copy
 *          after an invalid raster position (nothing drawn: the frame is
 *          read back before and after and the changed pixels counted);
 *   row 3  GL_DEPTH: quads at depths 0.2, 0.55 and 0.85 drawn with the
 *          colour mask off, the depth copied elsewhere with the depth test
 *          on and GL_ALWAYS, both revealed by flat quads at 0.4 and 0.7
 *          with GL_LESS and the depth mask off (three bands); GL_STENCIL:
 *          a pattern of 1, 2 and 3 made with GL_REPLACE, copied (also with
 *          zoom (-1, 1) and through a partial stencil write mask) and
 *          revealed by GL_EQUAL quads;
 *   row 4  the stencil pattern copied through the write mask 0x01 over
 *          0x12; sources partly outside the window (left, right and top,
 *          bottom) copied over a background quad: Mesa (softpipe and
 *          llvmpipe alike) clips the source rectangle to the window and
 *          leaves the matching destination pixels unwritten.
 * The log has depth and stencil values read back at the sources and the
 * destinations, which tests apply to depth and stencil copies (as for
 * glDrawPixels: a depth copy is depth-tested and not written with the depth
 * test disabled; a stencil copy ignores the stencil and depth tests), and
 * the errors: a bad type, negative sizes, inside
 * glBegin/glEnd. */
#define GL_GLEXT_PROTOTYPES
#include "common.h"
#include <GL/glext.h>

#define PW 24
#define PH 20

/* The source pattern with its lower-left corner at (x, y). */
static void pattern(float x, float y)
{
    glColor4f(0.85f, 0.2f, 0.15f, 0.9f);
    glRectf(x, y, x + 12, y + 10);
    glColor4f(0.2f, 0.75f, 0.25f, 0.7f);
    glRectf(x + 12, y, x + 24, y + 10);
    glColor4f(0.15f, 0.3f, 0.9f, 0.5f);
    glRectf(x, y + 10, x + 12, y + 20);
    glColor4f(0.9f, 0.85f, 0.2f, 0.3f);
    glRectf(x + 12, y + 10, x + 24, y + 20);
    glBegin(GL_TRIANGLES);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    glVertex2f(x + 3.37f, y + 2.37f);
    glColor4f(0.1f, 0.1f, 0.1f, 0.6f);
    glVertex2f(x + 21.37f, y + 6.37f);
    glColor4f(0.6f, 0.1f, 0.7f, 0.8f);
    glVertex2f(x + 9.37f, y + 17.37f);
    glEnd();
}

static float depth_at(int x, int y)
{
    GLfloat d = -1.0f;
    glReadPixels(x, y, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &d);
    return d;
}

static int stencil_at(int x, int y)
{
    GLubyte v = 0x77;
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(x, y, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &v);
    return v;
}

/* Reveal the stencil values 0..3 and 0x10..0x13 in a box with GL_EQUAL quads. */
static void reveal_stencil(float x0, float y0, float x1, float y1)
{
    static const float col[8][3] = { { 0.2f, 0.2f, 0.25f }, { 0.9f, 0.3f, 0.2f }, { 0.3f, 0.85f, 0.3f },
                                     { 0.3f, 0.4f, 0.95f }, { 0.5f, 0.5f, 0.5f }, { 0.95f, 0.6f, 0.2f },
                                     { 0.2f, 0.9f, 0.8f }, { 0.8f, 0.3f, 0.9f } };
    int k;
    glEnable(GL_STENCIL_TEST);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    for (k = 0; k < 8; k++) {
        glStencilFunc(GL_EQUAL, (k & 3) | ((k & 4) << 2), 0xff);
        glColor3fv(col[k]);
        quad2(x0, y0, x1, y1);
    }
    glDisable(GL_STENCIL_TEST);
}

int main(int argc, char **argv)
{
    GLboolean valid = GL_FALSE;
    test_init(argc, argv, 160, 120);
    ortho_pixels();
    glClearColor(0.12f, 0.1f, 0.16f, 0.5f);
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

    /* row 1 (y 4..24) */
    pattern(4, 4);
    glRasterPos2f(32.37f, 4.37f);
    glCopyPixels(4, 4, PW, PH, GL_COLOR);
    log_error("plain copy");
    glPixelZoom(2.0f, 2.0f);
    glRasterPos2f(60.37f, 4.37f);
    glCopyPixels(10, 8, 12, 10, GL_COLOR);
    glPixelZoom(-1.0f, 1.0f);
    glRasterPos2f(112.37f, 4.37f);
    glCopyPixels(4, 4, PW, PH, GL_COLOR);
    glPixelZoom(1.0f, 1.0f);
    log_error("zoomed copies");
    glBegin(GL_QUADS);
    affine_vertex(114.37f, 2.37f);
    affine_vertex(140.37f, 2.37f);
    affine_vertex(140.37f, 26.37f);
    affine_vertex(114.37f, 26.37f);
    glEnd();
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glRasterPos2f(115.37f, 4.37f);
    glCopyPixels(4, 4, PW, PH, GL_COLOR);
    glDisable(GL_BLEND);
    log_error("blended copy");
    glRasterPos2f(144.37f, 4.37f);
    glCopyPixels(4, 4, PW, PH, GL_COLOR);
    log_error("copy off the right edge");

    /* row 2 (y 30..56): overlapping copies */
    pattern(4, 32);
    glRasterPos2f(7.37f, 34.37f);
    glCopyPixels(4, 32, PW, PH, GL_COLOR);
    pattern(48, 34);
    glRasterPos2f(44.37f, 31.37f);
    glCopyPixels(48, 34, PW, PH, GL_COLOR);
    log_error("overlapping copies");
    /* invalid raster position: nothing is drawn */
    {
        unsigned char *before, *after;
        size_t i, n = (size_t)g_w * g_h * 4, changed = 0;
        before = read_rgba(g_w, g_h);
        glRasterPos2f(-20.0f, 40.0f);
        glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
        log_printf("raster position (-20, 40) valid: %d\n", valid);
        glCopyPixels(4, 4, PW, PH, GL_COLOR);
        log_error("copy at an invalid raster position");
        after = read_rgba(g_w, g_h);
        for (i = 0; i < n; i += 4)
            if (memcmp(before + i, after + i, 4) != 0)
                changed++;
        log_printf("pixels changed by the copy at an invalid raster position: %lu\n", (unsigned long)changed);
        free(before);
        free(after);
    }

    /* row 3 (y 62..86): depth */
    {
        GLfloat d[6];
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_ALWAYS);
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        quad_z(4.0f, 62.0f, 16.0f, 72.0f, 0.6f);   /* window depth 0.2 */
        quad_z(16.0f, 62.0f, 28.0f, 82.0f, -0.1f); /* 0.55 */
        quad_z(4.0f, 72.0f, 16.0f, 82.0f, -0.7f);  /* 0.85 */
        /* the corner (20..28, 74..82) keeps the cleared 1.0 */
        glEnable(GL_SCISSOR_TEST);
        glScissor(20, 74, 8, 8);
        glClear(GL_DEPTH_BUFFER_BIT);
        glDisable(GL_SCISSOR_TEST);
        glRasterPos2f(36.37f, 62.37f);
        glCopyPixels(4, 62, PW, PH, GL_DEPTH);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        log_error("depth copy");
        d[0] = depth_at(6, 64);
        d[1] = depth_at(26, 64);
        d[2] = depth_at(6, 80);
        d[3] = depth_at(38, 64);
        d[4] = depth_at(58, 64);
        d[5] = depth_at(38, 80);
        log_floats("depth source (2,2) (22,2) (2,18), destination the same", d, 6);
        d[0] = depth_at(58, 80);
        log_floats("depth destination (22,18) (cleared corner)", d, 1);
        glDepthFunc(GL_LESS);
        glDepthMask(GL_FALSE);
        glColor3f(0.3f, 0.8f, 0.4f);
        quad_z(2.37f, 60.37f, 62.37f, 84.37f, 0.2f);  /* 0.4 */
        glColor3f(0.9f, 0.4f, 0.2f);
        quad_z(2.37f, 60.37f, 62.37f, 84.37f, -0.4f); /* 0.7 */
        glDepthMask(GL_TRUE);
        glDisable(GL_DEPTH_TEST);
    }
    /* row 3: stencil */
    {
        int s[6];
        glEnable(GL_STENCIL_TEST);
        glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
        glStencilFunc(GL_ALWAYS, 1, 0xff);
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        glRectf(70, 62, 82, 72);
        glStencilFunc(GL_ALWAYS, 2, 0xff);
        glRectf(82, 62, 94, 82);
        glStencilFunc(GL_ALWAYS, 3, 0xff);
        glBegin(GL_TRIANGLES);
        glVertex2f(72.37f, 70.37f);
        glVertex2f(86.37f, 74.37f);
        glVertex2f(74.37f, 81.37f);
        glEnd();
        glDisable(GL_STENCIL_TEST);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glRasterPos2f(98.37f, 62.37f);
        glCopyPixels(70, 62, PW, PH, GL_STENCIL);
        glPixelZoom(-1.0f, 1.0f);
        glRasterPos2f(156.37f, 62.37f);
        glCopyPixels(70, 62, PW, PH, GL_STENCIL);
        glPixelZoom(1.0f, 1.0f);
        log_error("stencil copy");
        s[0] = stencil_at(72, 64);
        s[1] = stencil_at(92, 64);
        s[2] = stencil_at(76, 75);
        s[3] = stencil_at(100, 64);
        s[4] = stencil_at(120, 64);
        s[5] = stencil_at(104, 75);
        log_printf("stencil source (2,2) (22,2) (6,13), destination the same: %d %d %d %d %d %d\n", s[0], s[1],
                   s[2], s[3], s[4], s[5]);
        s[0] = stencil_at(154, 64);
        s[1] = stencil_at(134, 64);
        log_printf("stencil mirrored copy at (-2,2) (-22,2): %d %d\n", s[0], s[1]);
        reveal_stencil(68.37f, 60.37f, 158.37f, 84.37f);
    }
    /* row 4 (y 92..116): stencil through a partial write mask */
    {
        int s[3];
        glEnable(GL_SCISSOR_TEST);
        glScissor(2, 90, 28, 26);
        glClearStencil(0x12);
        glClear(GL_STENCIL_BUFFER_BIT);
        glClearStencil(0);
        glDisable(GL_SCISSOR_TEST);
        glStencilMask(0x01);
        glRasterPos2f(4.37f, 92.37f);
        glCopyPixels(70, 62, PW, PH, GL_STENCIL);
        glStencilMask(0xff);
        s[0] = stencil_at(6, 94);
        s[1] = stencil_at(26, 94);
        s[2] = stencil_at(10, 105);
        log_printf("stencil copy with mask 0x01 over 0x12: %d %d %d\n", s[0], s[1], s[2]);
        reveal_stencil(2.37f, 90.37f, 30.37f, 115.37f);
        log_error("masked stencil copy");
    }

    /* which tests apply to depth and stencil copies (log only, colour
     * mask off; source: the depth / stencil pattern of row 3, destination
     * (100, 30), depth 0.25 and stencil 9 before each case) */
    {
        const char *what[4] = { "depth copy with the depth test disabled",
                                "depth copy with GL_LESS over 0.25",
                                "stencil copy with the stencil test GL_NEVER / GL_INCR",
                                "stencil copy with the depth test GL_NEVER" };
        int k;
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        for (k = 0; k < 4; k++) {
            glEnable(GL_SCISSOR_TEST);
            glScissor(100, 30, PW, PH);
            glClearDepth(0.25);
            glClearStencil(9);
            glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
            glClearDepth(1.0);
            glClearStencil(0);
            glDisable(GL_SCISSOR_TEST);
            glRasterPos2f(100.37f, 30.37f);
            if (k == 1) {
                glEnable(GL_DEPTH_TEST);
                glDepthFunc(GL_LESS);
            } else if (k == 2) {
                glEnable(GL_STENCIL_TEST);
                glStencilFunc(GL_NEVER, 0, 0xff);
                glStencilOp(GL_INCR, GL_INCR, GL_INCR);
            } else if (k == 3) {
                glEnable(GL_DEPTH_TEST);
                glDepthFunc(GL_NEVER);
            }
            glCopyPixels(k < 2 ? 4 : 70, 62, PW, PH, k < 2 ? GL_DEPTH : GL_STENCIL);
            glDisable(GL_DEPTH_TEST);
            glDisable(GL_STENCIL_TEST);
            glDepthFunc(GL_LESS);
            glStencilFunc(GL_ALWAYS, 0, 0xff);
            glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
            if (k < 2)
                log_printf("%s: depth at (2,2) (22,2) (2,18): %.4f %.4f %.4f\n", what[k], depth_at(102, 32),
                           depth_at(122, 32), depth_at(102, 48));
            else
                log_printf("%s: stencil at (2,2) (22,2) (6,13): %d %d %d\n", what[k], stencil_at(102, 32),
                           stencil_at(122, 32), stencil_at(106, 43));
        }
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        log_error("depth and stencil copy tests");
    }

    /* row 4: sources partly outside the window */
    pattern(132, 96);
    glBegin(GL_QUADS);
    affine_vertex(38.37f, 90.37f);
    affine_vertex(122.37f, 90.37f);
    affine_vertex(122.37f, 114.37f);
    affine_vertex(38.37f, 114.37f);
    glEnd();
    glRasterPos2f(40.37f, 92.37f);
    glCopyPixels(-8, 32, 20, 16, GL_COLOR);
    glRasterPos2f(70.37f, 92.37f);
    glCopyPixels(140, 106, 24, 20, GL_COLOR);
    glRasterPos2f(100.37f, 92.37f);
    glCopyPixels(50, -6, 20, 16, GL_COLOR);
    log_error("sources partly outside");

    /* errors */
    glRasterPos2f(120.37f, 100.37f);
    glCopyPixels(0, 0, 4, 4, GL_RGBA);
    log_error("bad type GL_RGBA");
    glCopyPixels(0, 0, 4, 4, GL_STENCIL_INDEX);
    log_error("bad type GL_STENCIL_INDEX");
    glCopyPixels(0, 0, -1, 4, GL_COLOR);
    log_error("negative width");
    glCopyPixels(0, 0, 4, -1, GL_COLOR);
    log_error("negative height");
    glBegin(GL_POINTS);
    glCopyPixels(0, 0, 4, 4, GL_COLOR);
    glEnd();
    log_error("inside glBegin/glEnd");
    glCopyPixels(0, 0, 0, 0, GL_COLOR);
    log_error("zero size");

    finish_frame();
    return test_finish();
}
