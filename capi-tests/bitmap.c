/* glBitmap (OpenGL 1.5 §3.7): bitmaps drawn at the current raster position
 * with the raster colour, texture coordinates and distance latched by
 * glRasterPos. Regions of the 160x120 image, top to bottom:
 *  - y 100: an 8x13 font string (MSB first), xmove advancing, colours set
 *    before glRasterPos (a glColor after glRasterPos does not apply), and
 *    the same glyphs with GL_UNPACK_LSB_FIRST (mirrored in each byte);
 *  - y 76: a 10-bit-wide bitmap with GL_UNPACK_ALIGNMENT 1 and 2 (2 bytes a row),
 *    a sub-bitmap picked by GL_UNPACK_ROW_LENGTH / SKIP_PIXELS / SKIP_ROWS,
 *    fractional xorig / yorig (lower-left = floor(raster - orig)), and a
 *    display list whose bitmap was copied at compile time;
 *  - y 52: alpha test (raster alpha 0.3 killed, 0.7 kept), blending over a
 *    quad, depth test against a quad (bitmaps in front and behind), stencil
 *    test (GL_EQUAL 1 over a marked region);
 *  - y 28: nine glyphs advanced by fractional xmove / ymove (7.6, 0.45:
 *    each placed at floor of the accumulated position), texturing (the
 *    texel at the raster texture coordinate, GL_MODULATE), GL_XOR logic op;
 *  - y 4: bitmaps clipped by the window's left, bottom, right and top edges,
 *    and one at an invalid raster position (not drawn).
 * The log has the errors (negative size, inside glBegin/glEnd), the raster
 * position after the string, and feedback mode: GL_BITMAP_TOKEN,
 * GL_DRAW_PIXEL_TOKEN and GL_COPY_PIXEL_TOKEN with GL_3D_COLOR_TEXTURE
 * vertices, the raster position advanced by a feedback-mode glBitmap, and
 * the raster distances of four positions under a perspective projection.
 * Not checked, because Mesa 22.3 does not follow the spec there: fog of
 * bitmap fragments (Mesa does not fog them at all), a glTexCoord between
 * glRasterPos and glBitmap (Mesa textures with the current coordinate, not
 * the raster one), and fragment state changed while bitmaps are pending
 * (see flush_bitmaps). */
#define GL_GLEXT_PROTOTYPES
#include "common.h"
#include <GL/glext.h>

/* Glyphs, top row first; converted to bottom-to-top bytes, MSB = left. */
static const char *g_font_src[5][13] = {
    {"#######.", "#######.", "##......", "##......", "##......", "######..", "######..", "##......", "##......",
     "##......", "##......", "##......", "........"},
    {"##......", "##......", "##......", "##......", "##......", "##......", "##......", "##......", "##......",
     "##......", "#######.", "#######.", "........"},
    {"######..", "##...##.", "##...##.", "##...##.", "######..", "##......", "##......", "##......", "##......",
     "##......", "##......", "##......", "........"},
    {"....##..", "...###..", "..####..", ".##.##..", "##..##..", "#######.", "#######.", "....##..", "....##..",
     "....##..", "....##..", "....##..", "........"},
    {"######..", "##...##.", "##...##.", "##...##.", "######..", "####....", "##.##...", "##..##..", "##...##.",
     "##...##.", "##....##", "##....##", "........"},
};
static GLubyte g_font[5][13];

static void make_font(void)
{
    int g, r, c;
    for (g = 0; g < 5; g++)
        for (r = 0; r < 13; r++) {
            GLubyte b = 0;
            for (c = 0; c < 8; c++)
                if (g_font_src[g][r][c] == '#')
                    b |= (GLubyte)(0x80 >> c);
            g_font[g][12 - r] = b;
        }
}

static void glyph(int g)
{
    glBitmap(8, 13, 0.0f, 0.0f, 9.0f, 0.0f, g_font[g]);
}

/* Mesa 22.3 collects small bitmaps in a cache and draws them later with the
 * state current then (fragment tests, logic op, texture coordinate): each
 * group of bitmaps is followed by glFinish before the state changes, so the
 * reference shows what the spec requires. */
static void flush_bitmaps(void)
{
    glFinish();
}

static void rect_color(float x0, float y0, float x1, float y1, float r, float g, float b)
{
    glColor3f(r, g, b);
    quad2(x0, y0, x1, y1);
}

#define FB_SIZE 256
static GLfloat g_fb[FB_SIZE];

static void log_feedback(const char *label, GLint count)
{
    int k = 0;
    log_printf("%s: %d values\n", label, count);
    while (k < count) {
        int tok = (int)g_fb[k++];
        const char *name = tok == GL_BITMAP_TOKEN ? "GL_BITMAP_TOKEN"
                         : tok == GL_DRAW_PIXEL_TOKEN ? "GL_DRAW_PIXEL_TOKEN"
                         : tok == GL_COPY_PIXEL_TOKEN ? "GL_COPY_PIXEL_TOKEN"
                         : tok == GL_PASS_THROUGH_TOKEN ? "GL_PASS_THROUGH_TOKEN" : NULL;
        if (!name) {
            log_printf("  unknown token %d\n", tok);
            return;
        }
        log_printf("  %s\n", name);
        if (tok == GL_PASS_THROUGH_TOKEN) {
            log_floats("    value", g_fb + k, 1);
            k += 1;
        } else {
            log_floats("    x y z r g b a s t r q", g_fb + k, 11);
            k += 11;
        }
    }
}

static void log_raster(const char *label)
{
    GLfloat v[4];
    GLboolean b = GL_FALSE;
    char name[160];
    glGetFloatv(GL_CURRENT_RASTER_POSITION, v);
    glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &b);
    snprintf(name, sizeof name, "%s: raster position (valid %d)", label, (int)b);
    log_floats(name, v, 4);
}

int main(int argc, char **argv)
{
    /* 10 x 10, 2 bytes a row with alignment 1, bottom row first. */
    static const char *wide_src[10] = {"##########", "#........#", "#.#......#", "#..#.....#", "#...#....#",
                                       "#....#...#", "#.....#..#", "#......#.#", "#.......##", "##########"};
    GLubyte wide[20];
    GLubyte big[16 * 4];
    GLubyte list_bits[13];
    GLubyte texels[16] = {255, 40, 40, 255, 40, 255, 40, 255, 40, 40, 255, 255, 255, 255, 60, 255};
    GLubyte pixels[16] = {10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120, 130, 140, 150, 160};
    GLuint tex, list;
    GLint n;
    int i, x, y;

    test_init(argc, argv, 160, 120);
    make_font();
    for (y = 0; y < 10; y++) {
        int v = 0;
        for (x = 0; x < 10; x++)
            if (wide_src[9 - y][x] == '#')
                v |= 0x8000 >> x;
        wide[y * 2] = (GLubyte)(v >> 8);
        wide[y * 2 + 1] = (GLubyte)(v & 0xff);
    }
    memset(big, 0, sizeof big);
    for (y = 0; y < 16; y++)
        for (x = 0; x < 32; x++)
            if ((x * x + 3 * y * y + x * y) % 7 < 3)
                big[y * 4 + x / 8] |= (GLubyte)(0x80 >> (x % 8));

    glClearColor(0.08f, 0.08f, 0.1f, 1.0f);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    ortho_pixels();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);

    /* y 100: the font string, MSB first. */
    glColor3f(1.0f, 0.2f, 0.2f);
    glRasterPos2f(4.37f, 100.61f);
    glyph(0);
    glyph(1);
    glColor3f(0.2f, 1.0f, 0.2f);
    glRasterPos2f(24.37f, 102.61f); /* the same x as the advance, 2 px up */
    glyph(2);
    glColor3f(0.2f, 0.2f, 1.0f); /* after glRasterPos: not applied */
    glyph(3);
    glyph(4);
    log_raster("after the string");
    /* The same glyphs, LSB first. */
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glColor3f(1.0f, 0.85f, 0.2f);
    glRasterPos2f(84.37f, 100.61f);
    for (i = 0; i < 5; i++)
        glyph(i);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    log_raster("after the LSB-first string");

    /* y 76: 10-bit-wide rows, alignment 1. */
    glColor3f(0.3f, 0.9f, 1.0f);
    glRasterPos2f(4.37f, 76.61f);
    glBitmap(10, 10, 0.0f, 0.0f, 0.0f, 0.0f, wide);
    /* The same data with alignment 2 (also 2 bytes a row) next to it. */
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    glRasterPos2f(16.37f, 76.61f);
    glBitmap(10, 10, 0.0f, 0.0f, 0.0f, 0.0f, wide);
    /* The whole 32 x 16 bitmap, then the 13 x 9 piece at (5, 3). */
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glColor3f(0.9f, 0.5f, 1.0f);
    glRasterPos2f(30.37f, 74.61f);
    glBitmap(32, 16, 0.0f, 0.0f, 0.0f, 0.0f, big);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 32);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 5);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 3);
    glColor3f(1.0f, 0.6f, 0.3f);
    glRasterPos2f(66.37f, 77.61f);
    glBitmap(13, 9, 0.0f, 0.0f, 0.0f, 0.0f, big);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    /* Fractional origins: raster (90.37, 80.61) - (2.25, 1.6) -> (88, 79);
     * (100.12, 80.61) - (-3.5, 4.2) -> (103, 76). */
    glColor3f(0.8f, 0.8f, 0.8f);
    glRasterPos2f(90.37f, 80.61f);
    glBitmap(8, 13, 2.25f, 1.6f, 0.0f, 0.0f, g_font[0]);
    glColor3f(0.5f, 0.9f, 0.6f);
    glRasterPos2f(100.12f, 80.61f);
    glBitmap(8, 13, -3.5f, 4.2f, 0.0f, 0.0f, g_font[4]);
    /* A display list: the data is copied when the list is compiled. */
    memcpy(list_bits, g_font[2], 13);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glBitmap(8, 13, 0.0f, 0.0f, 10.0f, 0.0f, list_bits);
    glEndList();
    memset(list_bits, 0xff, sizeof list_bits);
    glColor3f(1.0f, 0.4f, 0.7f);
    glRasterPos2f(124.37f, 76.61f);
    glCallList(list);
    glCallList(list);
    glCallList(list);
    log_raster("after three glCallList");

    /* y 52: alpha test. */
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.5f);
    glColor4f(1.0f, 1.0f, 1.0f, 0.3f);
    glRasterPos2f(4.37f, 52.61f);
    glyph(0);
    glyph(1);
    glColor4f(1.0f, 1.0f, 0.5f, 0.7f);
    glRasterPos2f(22.37f, 52.61f);
    glyph(0);
    glyph(1);
    flush_bitmaps();
    glDisable(GL_ALPHA_TEST);
    /* Blending over a quad. */
    rect_color(43.0f, 50.0f, 77.0f, 68.0f, 0.1f, 0.3f, 0.9f);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(1.0f, 0.9f, 0.1f, 0.4f);
    glRasterPos2f(44.37f, 52.61f);
    glyph(3);
    glyph(4);
    glColor4f(1.0f, 0.9f, 0.1f, 0.8f);
    glyph(0); /* colour after glRasterPos: still alpha 0.4 */
    flush_bitmaps();
    glDisable(GL_BLEND);
    /* Depth test: a quad at z 0 (window depth 0.5). */
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glColor3f(0.4f, 0.4f, 0.4f);
    quad_z(83.0f, 50.0f, 121.0f, 68.0f, 0.0f);
    glColor3f(1.0f, 0.3f, 0.1f);
    glRasterPos3f(84.37f, 52.61f, 0.41f); /* window depth 0.295: in front */
    glyph(0);
    glyph(1);
    glColor3f(0.1f, 1.0f, 0.3f);
    glRasterPos3f(102.37f, 52.61f, -0.41f); /* window depth 0.705: behind */
    glyph(2);
    glyph(3);
    flush_bitmaps();
    glDisable(GL_DEPTH_TEST);
    /* Stencil: the left half of the region marked with 1. */
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColor3f(0.25f, 0.2f, 0.3f);
    quad2(123.0f, 50.0f, 139.0f, 68.0f);
    glStencilFunc(GL_EQUAL, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glColor3f(0.9f, 0.9f, 0.2f);
    glRasterPos2f(124.37f, 52.61f);
    for (i = 0; i < 4; i++)
        glBitmap(8, 13, 0.0f, 0.0f, 8.0f, 0.0f, g_font[i]);
    flush_bitmaps();
    glDisable(GL_STENCIL_TEST);

    /* The raster distance under fog (log only: Mesa 22.3 does not fog
     * bitmap fragments). Viewport (4, 26, 72, 20) with a perspective
     * projection; four raster positions at eye depths 2, 5, 9, 14, at window
     * x 6.37, 24.37, 42.37, 60.37, y 28.61. */
    glViewport(4, 26, 72, 20);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 1.0f);
    glFogf(GL_FOG_END, 16.0f);
    {
        GLfloat fogc[4] = {0.85f, 0.85f, 0.9f, 1.0f};
        static const float depth[4] = {2.0f, 5.0f, 9.0f, 14.0f};
        glFogfv(GL_FOG_COLOR, fogc);
        glColor3f(1.0f, 0.1f, 0.1f);
        for (i = 0; i < 4; i++) {
            float wx = 6.37f + 18.0f * i, wy = 28.61f;
            float nx = (wx - 4.0f) / 36.0f - 1.0f, ny = (wy - 26.0f) / 10.0f - 1.0f;
            GLfloat d;
            char name[64];
            glRasterPos3f(nx * depth[i], ny * depth[i], -depth[i]);
            glGetFloatv(GL_CURRENT_RASTER_DISTANCE, &d);
            snprintf(name, sizeof name, "fog bitmap %d raster distance", i);
            log_floats(name, &d, 1);
        }
    }
    glDisable(GL_FOG);
    glViewport(0, 0, 160, 120);
    ortho_pixels();
    /* Fractional advances: x 4.37 + 7.6 k, y 28.61 + 0.45 k. */
    glColor3f(1.0f, 0.45f, 0.1f);
    glRasterPos2f(4.37f, 28.61f);
    for (i = 0; i < 9; i++)
        glBitmap(8, 13, 0.0f, 0.0f, 7.6f, 0.45f, g_font[i % 5]);
    log_raster("after nine fractional advances");
    /* Texturing: the texel at the raster texture coordinate. */
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    {
        static const float tc[4][2] = {{0.27f, 0.23f}, {0.73f, 0.21f}, {0.24f, 0.77f}, {0.76f, 0.74f}};
        for (i = 0; i < 4; i++) {
            glColor3f(1.0f, 1.0f, i == 3 ? 0.5f : 1.0f);
            glTexCoord2f(tc[i][0], tc[i][1]);
            glRasterPos2f(84.37f + 9.0f * i, 28.61f);
            glyph(i);
            flush_bitmaps();
        }
    }
    glDisable(GL_TEXTURE_2D);
    /* Logic op XOR over a quad. */
    glColor3ub(40, 160, 100);
    quad2(123.0f, 26.0f, 157.0f, 44.0f);
    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_XOR);
    glColor3ub(255, 128, 0);
    glRasterPos2f(124.37f, 28.61f);
    for (i = 0; i < 2; i++)
        glBitmap(8, 13, 0.0f, 0.0f, 8.0f, 0.0f, g_font[i]);
    /* XOR twice, shifted by 3 px: the overlap cancels. */
    glRasterPos2f(142.37f, 30.61f);
    glBitmap(8, 13, 0.0f, 0.0f, 3.0f, 0.0f, g_font[4]);
    /* Mesa merges consecutive bitmaps into one cached image (overlapping
     * bits drawn once): flush between the two, as the spec draws each. */
    flush_bitmaps();
    glBitmap(8, 13, 0.0f, 0.0f, 3.0f, 0.0f, g_font[4]);
    flush_bitmaps();
    glDisable(GL_COLOR_LOGIC_OP);

    /* y 4: clipped by the window edges, and an invalid raster position. */
    glColor3f(0.6f, 1.0f, 0.9f);
    glRasterPos2f(2.37f, 4.61f);
    glBitmap(8, 13, 5.0f, 0.0f, 0.0f, 0.0f, g_font[0]); /* left edge: x -3 */
    glRasterPos2f(20.37f, 2.61f);
    glBitmap(8, 13, 0.0f, 7.0f, 0.0f, 0.0f, g_font[3]); /* bottom edge: y -5 */
    glRasterPos2f(155.37f, 4.61f);
    glBitmap(8, 13, 0.0f, 0.0f, 0.0f, 0.0f, g_font[4]); /* right edge */
    glRasterPos2f(100.37f, 114.61f);
    glBitmap(8, 13, 0.0f, 0.0f, 0.0f, 0.0f, g_font[2]); /* top edge */
    glColor3f(1.0f, 1.0f, 1.0f);
    glRasterPos2f(-4.37f, 8.61f); /* outside: invalid */
    glBitmap(8, 13, -44.0f, 0.0f, 0.0f, 0.0f, g_font[1]);
    log_raster("invalid, after glBitmap");

    /* Errors. */
    glGetError();
    glRasterPos2f(60.37f, 8.61f);
    glBitmap(-1, 13, 0.0f, 0.0f, 9.0f, 0.0f, g_font[0]);
    log_error("glBitmap(width -1)");
    glBitmap(8, -2, 0.0f, 0.0f, 9.0f, 0.0f, g_font[0]);
    log_error("glBitmap(height -2)");
    log_raster("after the failed glBitmaps (not advanced)");
    glBegin(GL_POINTS);
    glBitmap(8, 13, 0.0f, 0.0f, 9.0f, 0.0f, g_font[0]);
    glEnd();
    log_error("glBitmap inside glBegin/glEnd");
    log_raster("after the glBitmap inside glBegin/glEnd");

    /* Feedback mode: nothing drawn. */
    for (i = 0; i < FB_SIZE; i++)
        g_fb[i] = -12345.0f;
    glFeedbackBuffer(FB_SIZE, GL_3D_COLOR_TEXTURE, g_fb);
    glRenderMode(GL_FEEDBACK);
    glColor4f(0.25f, 0.5f, 0.75f, 0.625f);
    glTexCoord4f(0.125f, 0.375f, 0.625f, 2.0f);
    glRasterPos3f(60.37f, 8.61f, 0.25f);
    glBitmap(8, 13, 0.0f, 0.0f, 9.5f, 1.25f, g_font[0]);
    glPassThrough(1.0f);
    glBitmap(8, 13, 1.5f, 2.5f, 9.5f, 1.25f, g_font[1]);
    glPassThrough(2.0f);
    glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    glPassThrough(3.0f);
    glCopyPixels(10, 10, 2, 2, GL_COLOR);
    n = glRenderMode(GL_RENDER);
    log_feedback("feedback", n);
    log_raster("after the feedback-mode glBitmaps");
    log_error("end");
    finish_frame();
    return test_finish();
}
