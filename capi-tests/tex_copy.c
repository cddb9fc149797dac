/* Texture images from the framebuffer (glCopyTexImage1D/2D,
 * glCopyTexSubImage1D/2D/3D) and from client memory through the unpack
 * modes (glTexSubImage1D/2D with GL_UNPACK_ROW_LENGTH, SKIP_PIXELS,
 * SKIP_ROWS and ALIGNMENT). The source is a 32x32 pattern at the bottom
 * left of the 256x128 window: 4x4 flat blocks of 8x8 pixels with distinct
 * colours and alphas (rectangle edges on pixel boundaries, so every copied
 * pixel is exact). Copies are drawn with GL_REPLACE and GL_NEAREST,
 * magnified exactly 2x (texel edges fall on pixel edges), so the window
 * shows the copied texels and their alpha. From left to right:
 *  bottom row: glCopyTexImage2D (16x16 from (4, 4)) as GL_RGBA, GL_RGB
 *    (alpha 1) and GL_LUMINANCE (L = R); glCopyTexSubImage2D of 8x8 from
 *    (10, 6) into a grey 16x16 texture at offset (4, 2); the pattern
 *    overdrawn by a white bar after those copies and copied again (the new
 *    copy shows the bar, the earlier ones do not);
 *  top row: glCopyTexImage1D of row 12 (32 texels) and glCopyTexSubImage1D
 *    (8 texels from (20, 3) into a grey 16-texel texture at offset 4), as
 *    strips; glCopyTexSubImage3D into slice 1 of a grey 16x16x2 texture,
 *    slices 0 and 1 drawn; glTexSubImage2D of a 6x5 region of a 13-pixel
 *    wide RGB client image (ROW_LENGTH 13, SKIP_PIXELS 3, SKIP_ROWS 2,
 *    ALIGNMENT 8: 39-byte rows padded to 40) into an 8x8 texture at (1, 2);
 *    glTexImage2D of a 2x2 RGB image with ALIGNMENT 4 (6-byte rows padded to
 *    8) and glTexSubImage1D with SKIP_PIXELS 5.
 * The log has errors and the sizes and formats of the copies. */
#include "common.h"

static const float block_rgb[4][3] = {{0.9f, 0.2f, 0.1f}, {0.2f, 0.8f, 0.3f}, {0.2f, 0.3f, 0.9f},
                                      {0.95f, 0.9f, 0.2f}};

static void source_pattern(void)
{
    int bx, by;
    glDisable(GL_TEXTURE_2D);
    for (by = 0; by < 4; by++)
        for (bx = 0; bx < 4; bx++) {
            const float *c = block_rgb[(bx + by) % 4];
            float k = 0.55f + 0.15f * by;
            glColor4f(c[0] * k, c[1] * k, c[2] * (1.0f - 0.15f * bx), 0.25f + 0.25f * bx);
            glRectf((float)(bx * 8), (float)(by * 8), (float)(bx * 8 + 8), (float)(by * 8 + 8));
        }
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
}

static void nearest(GLenum target)
{
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

/* A 2D texture of w x h texels drawn 2x at (x, y) (integers). */
static void draw2d(int x, int y, int w, int h)
{
    glEnable(GL_TEXTURE_2D);
    glBegin(GL_QUADS);
    glTexCoord2f(0.0f, 0.0f);
    glVertex2i(x, y);
    glTexCoord2f(1.0f, 0.0f);
    glVertex2i(x + 2 * w, y);
    glTexCoord2f(1.0f, 1.0f);
    glVertex2i(x + 2 * w, y + 2 * h);
    glTexCoord2f(0.0f, 1.0f);
    glVertex2i(x, y + 2 * h);
    glEnd();
    glDisable(GL_TEXTURE_2D);
}

static void draw1d(int x, int y, int w)
{
    glEnable(GL_TEXTURE_1D);
    glBegin(GL_QUADS);
    glTexCoord1f(0.0f);
    glVertex2i(x, y);
    glTexCoord1f(1.0f);
    glVertex2i(x + 2 * w, y);
    glTexCoord1f(1.0f);
    glVertex2i(x + 2 * w, y + 10);
    glTexCoord1f(0.0f);
    glVertex2i(x, y + 10);
    glEnd();
    glDisable(GL_TEXTURE_1D);
}

static void grey(unsigned char *px, int n)
{
    int i;
    for (i = 0; i < n; i++) {
        px[i * 4 + 0] = px[i * 4 + 1] = px[i * 4 + 2] = 110;
        px[i * 4 + 3] = 200;
    }
}

static void log_level(const char *label, GLenum target)
{
    GLint w = -1, h = -1, f = -1;
    glGetTexLevelParameteriv(target, 0, GL_TEXTURE_WIDTH, &w);
    glGetTexLevelParameteriv(target, 0, GL_TEXTURE_HEIGHT, &h);
    glGetTexLevelParameteriv(target, 0, GL_TEXTURE_INTERNAL_FORMAT, &f);
    log_printf("%s: %d x %d, internal format 0x%04x\n", label, w, h, f);
}

int main(int argc, char **argv)
{
    static const GLenum formats[3] = {GL_RGBA, GL_RGB, GL_LUMINANCE};
    unsigned char px[16 * 16 * 2 * 4];
    GLuint tex[12];
    int i;
    test_init(argc, argv, 256, 128);
    ortho_pixels();
    glClearColor(0.05f, 0.05f, 0.08f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glGenTextures(12, tex);
    source_pattern();

    /* Bottom row: glCopyTexImage2D in three formats. */
    for (i = 0; i < 3; i++) {
        char label[64];
        glBindTexture(GL_TEXTURE_2D, tex[i]);
        glCopyTexImage2D(GL_TEXTURE_2D, 0, formats[i], 4, 4, 16, 16, 0);
        nearest(GL_TEXTURE_2D);
        snprintf(label, sizeof label, "glCopyTexImage2D %d", i);
        log_error(label);
        log_level(label, GL_TEXTURE_2D);
        draw2d(36 + i * 36, 2, 16, 16);
    }

    /* glCopyTexSubImage2D into a grey texture. */
    glBindTexture(GL_TEXTURE_2D, tex[3]);
    grey(px, 256);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    nearest(GL_TEXTURE_2D);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 4, 2, 10, 6, 8, 8);
    log_error("glCopyTexSubImage2D");
    draw2d(144, 2, 16, 16);

    /* Top row, left: 1D copies (before the pattern is overdrawn). */
    glBindTexture(GL_TEXTURE_1D, tex[4]);
    glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 0, 12, 32, 0);
    log_error("glCopyTexImage1D");
    log_level("glCopyTexImage1D", GL_TEXTURE_1D);
    nearest(GL_TEXTURE_1D);
    draw1d(2, 66, 32);
    glBindTexture(GL_TEXTURE_1D, tex[5]);
    grey(px, 16);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    nearest(GL_TEXTURE_1D);
    glCopyTexSubImage1D(GL_TEXTURE_1D, 0, 4, 20, 3, 8);
    log_error("glCopyTexSubImage1D");
    draw1d(2, 80, 16);

    /* glCopyTexSubImage3D into slice 1. */
    glBindTexture(GL_TEXTURE_3D, tex[6]);
    grey(px, 16 * 16 * 2);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 16, 16, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    nearest(GL_TEXTURE_3D);
    glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 2, 3, 1, 12, 16, 12, 10);
    log_error("glCopyTexSubImage3D");
    glEnable(GL_TEXTURE_3D);
    for (i = 0; i < 2; i++) {
        float r = 0.25f + 0.5f * i;
        int x = 70 + 36 * i, y = 66;
        glBegin(GL_QUADS);
        glTexCoord3f(0.0f, 0.0f, r);
        glVertex2i(x, y);
        glTexCoord3f(1.0f, 0.0f, r);
        glVertex2i(x + 32, y);
        glTexCoord3f(1.0f, 1.0f, r);
        glVertex2i(x + 32, y + 32);
        glTexCoord3f(0.0f, 1.0f, r);
        glVertex2i(x, y + 32);
        glEnd();
    }
    glDisable(GL_TEXTURE_3D);

    /* Overdraw the pattern with a bar, then copy again. */
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    glRectf(6.0f, 9.0f, 30.0f, 13.0f);
    glBindTexture(GL_TEXTURE_2D, tex[7]);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 16, 16, 0);
    nearest(GL_TEXTURE_2D);
    draw2d(180, 2, 16, 16);
    /* The first copy is unchanged. */
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    draw2d(216, 2, 16, 16);

    /* glTexSubImage2D with unpack modes. */
    {
        /* A 13-pixel wide RGB image, 9 rows, rows padded to 40 bytes. */
        unsigned char client[40 * 9];
        int x, y;
        memset(client, 0, sizeof client);
        for (y = 0; y < 9; y++)
            for (x = 0; x < 13; x++) {
                unsigned char *p = client + y * 40 + x * 3;
                p[0] = (unsigned char)(20 + 18 * x);
                p[1] = (unsigned char)(30 + 25 * y);
                p[2] = (unsigned char)(((x + y) & 1) ? 220 : 60);
            }
        glBindTexture(GL_TEXTURE_2D, tex[8]);
        grey(px, 64);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
        nearest(GL_TEXTURE_2D);
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 13);
        glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
        glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
        glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 2, 6, 5, GL_RGB, GL_UNSIGNED_BYTE, client);
        log_error("glTexSubImage2D with unpack modes");
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
        glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
        glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        glBindTexture(GL_TEXTURE_2D, tex[8]);
        glEnable(GL_TEXTURE_2D);
        glBegin(GL_QUADS);
        glTexCoord2f(0.0f, 0.0f);
        glVertex2i(142, 66);
        glTexCoord2f(1.0f, 0.0f);
        glVertex2i(174, 66);
        glTexCoord2f(1.0f, 1.0f);
        glVertex2i(174, 98);
        glTexCoord2f(0.0f, 1.0f);
        glVertex2i(142, 98);
        glEnd();
        glDisable(GL_TEXTURE_2D);
    }

    /* A 2x2 RGB image with the default alignment of 4: 6-byte rows padded
     * to 8. */
    {
        static const unsigned char rgb2x2[16] = {230, 40, 40, 40, 220, 60, 0, 0,
                                                 40, 60, 230, 230, 220, 50, 0, 0};
        glBindTexture(GL_TEXTURE_2D, tex[9]);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 2, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb2x2);
        nearest(GL_TEXTURE_2D);
        glEnable(GL_TEXTURE_2D);
        glBegin(GL_QUADS);
        glTexCoord2f(0.0f, 0.0f);
        glVertex2i(178, 66);
        glTexCoord2f(1.0f, 0.0f);
        glVertex2i(210, 66);
        glTexCoord2f(1.0f, 1.0f);
        glVertex2i(210, 98);
        glTexCoord2f(0.0f, 1.0f);
        glVertex2i(178, 98);
        glEnd();
        glDisable(GL_TEXTURE_2D);
    }

    /* glTexSubImage1D with SKIP_PIXELS 5: texels 5.. of the client row. */
    {
        unsigned char row[16 * 4];
        for (i = 0; i < 16; i++) {
            row[i * 4 + 0] = (unsigned char)(i * 15);
            row[i * 4 + 1] = (unsigned char)(240 - i * 14);
            row[i * 4 + 2] = (unsigned char)((i & 1) ? 230 : 30);
            row[i * 4 + 3] = 255;
        }
        glBindTexture(GL_TEXTURE_1D, tex[10]);
        grey(px, 16);
        glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
        nearest(GL_TEXTURE_1D);
        glPixelStorei(GL_UNPACK_SKIP_PIXELS, 5);
        glTexSubImage1D(GL_TEXTURE_1D, 0, 3, 9, GL_RGBA, GL_UNSIGNED_BYTE, row);
        glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
        log_error("glTexSubImage1D with SKIP_PIXELS");
        draw1d(214, 66, 16);
    }

    log_error("error");
    finish_frame();
    return test_finish();
}
