/* capi-test: glut
 * glut_fonts: the metrics of every GLUT font, which swgl takes from freeglut
 * 3.4 (its glyph shapes are its own: no image is compared). Bitmap fonts:
 * glutBitmapHeight, glutBitmapWidth of -1..256, glutBitmapLength of strings
 * with and without '\n', the raster position after glutBitmapCharacter
 * (in and out of range) and after glutBitmapString with newlines (back to
 * the line's start, down by the height), and with an odd client unpack state
 * (alignment 8, row length 3, skips, LSB first): the state is restored after
 * drawing and the glyphs drawn are the same as with the default state.
 * Stroke fonts: glutStrokeHeight, glutStrokeWidth/Widthf of -1..256,
 * glutStrokeLength/Lengthf, and the modelview matrix's translation after
 * glutStrokeCharacter and glutStrokeString (a '\n' translates back to the
 * line's start and down by the height). Log only. */
#include "glut_common.h"
#include <string.h>

#define W 128
#define H 64

static const char *bnames[7] = {"8_BY_13", "9_BY_15", "TIMES_ROMAN_10", "TIMES_ROMAN_24",
                                "HELVETICA_10", "HELVETICA_12", "HELVETICA_18"};
static const char *samples[5] = {"Hello, GLUT!", "Ab\ncd\n\nx", "xyzzy\nAb", "\n", "tail\n"};

/* The sample with its newlines spelled \n. */
static const char *esc(const char *s)
{
    static char buf[64];
    size_t n = 0;
    for (; *s && n + 3 < sizeof buf; s++) {
        if (*s == '\n') {
            buf[n++] = '\\';
            buf[n++] = 'n';
        } else {
            buf[n++] = *s;
        }
    }
    buf[n] = 0;
    return buf;
}

static void log_raster(const char *what)
{
    GLfloat rp[4];
    GLboolean valid;
    glGetFloatv(GL_CURRENT_RASTER_POSITION, rp);
    glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
    log_printf("  %s: raster %.2f %.2f valid %d\n", what, rp[0], rp[1], valid);
}

static void log_unpack(const char *what)
{
    GLint a, r, sp, sr, lsb, swap;
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &a);
    glGetIntegerv(GL_UNPACK_ROW_LENGTH, &r);
    glGetIntegerv(GL_UNPACK_SKIP_PIXELS, &sp);
    glGetIntegerv(GL_UNPACK_SKIP_ROWS, &sr);
    glGetIntegerv(GL_UNPACK_LSB_FIRST, &lsb);
    glGetIntegerv(GL_UNPACK_SWAP_BYTES, &swap);
    log_printf("  %s: unpack alignment %d row length %d skip pixels %d skip rows %d lsb first %d swap %d\n", what, a,
               r, sp, sr, lsb, swap);
}

static unsigned char px_a[W * H * 4], px_b[W * H * 4];

static void draw_sample(void *font)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glRasterPos2i(3, 40);
    glutBitmapString(font, (const unsigned char *)"Ag@j\n%W|");
    glRasterPos2i(60, 10);
    glutBitmapCharacter(font, 'Q');
    glFinish();
}

static void bitmap_font(int fi, void *font)
{
    int c, i;
    log_printf("bitmap %s: height %d\n", bnames[fi], glutBitmapHeight(font));
    for (c = -1; c <= 256; c++) {
        if ((c + 1) % 32 == 0)
            log_printf("  widths %d..:", c);
        log_printf(" %d", glutBitmapWidth(font, c));
        if ((c + 2) % 32 == 0 || c == 256)
            log_printf("\n");
    }
    for (i = 0; i < 5; i++)
        log_printf("  length \"%s\" = %d\n", esc(samples[i]),
                   glutBitmapLength(font, (const unsigned char *)samples[i]));
    glRasterPos2i(10, 30);
    glutBitmapCharacter(font, 'A');
    log_raster("after 'A' from (10, 30)");
    glRasterPos2i(10, 30);
    glutBitmapCharacter(font, 0);
    glutBitmapCharacter(font, 256);
    glutBitmapCharacter(font, -3);
    log_raster("after 0, 256, -3 from (10, 30)");
    glRasterPos2i(10, 50);
    glutBitmapString(font, (const unsigned char *)"Ab\ncd\n\nx");
    log_raster("after \"Ab\\ncd\\n\\nx\" from (10, 50)");
    glRasterPos2i(20, 50);
    glutBitmapString(font, (const unsigned char *)"Hello, GLUT!");
    log_raster("after \"Hello, GLUT!\" from (20, 50)");

    /* Default unpack state, then an odd one: same pixels, state restored. */
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    draw_sample(font);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, px_a);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 3);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 2);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    draw_sample(font);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, px_b);
    log_unpack("after drawing with odd unpack state");
    {
        int lit = 0, k;
        for (k = 0; k < W * H * 4; k += 4)
            lit += px_a[k] > 128;
        log_printf("  odd unpack state draws the same glyphs: %s (%s)\n", memcmp(px_a, px_b, sizeof px_a) ? "no" : "yes",
                   lit > 20 ? "some pixels lit" : "nothing drawn");
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
}

static void log_translation(const char *what)
{
    GLfloat m[16];
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    log_printf("  %s: translation %.4f %.4f %.4f\n", what, m[12], m[13], m[14]);
}

static void stroke_font(const char *name, void *font)
{
    int c, i;
    log_printf("stroke %s: height %.4f\n", name, glutStrokeHeight(font));
    for (c = -1; c <= 256; c++) {
        if ((c + 1) % 8 == 0)
            log_printf("  widths %d..:", c);
        log_printf(" %d/%.4f", glutStrokeWidth(font, c), glutStrokeWidthf(font, c));
        if ((c + 2) % 8 == 0 || c == 256)
            log_printf("\n");
    }
    for (i = 0; i < 5; i++)
        log_printf("  length \"%s\" = %d / %.4f\n", esc(samples[i]),
                   glutStrokeLength(font, (const unsigned char *)samples[i]),
                   glutStrokeLengthf(font, (const unsigned char *)samples[i]));
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glutStrokeCharacter(font, 'A');
    log_translation("after 'A'");
    glutStrokeCharacter(font, 1);
    glutStrokeCharacter(font, 200);
    glutStrokeCharacter(font, 300);
    log_translation("after 1, 200, 300");
    glLoadIdentity();
    glutStrokeString(font, (const unsigned char *)"Ab\ncd\n\nx");
    log_translation("after \"Ab\\ncd\\n\\nx\"");
    glLoadIdentity();
    glutStrokeString(font, (const unsigned char *)"Hello, GLUT!");
    log_translation("after \"Hello, GLUT!\"");
    glLoadIdentity();
}

static void display(void)
{
    void *bfonts[7] = {GLUT_BITMAP_8_BY_13, GLUT_BITMAP_9_BY_15, GLUT_BITMAP_TIMES_ROMAN_10,
                       GLUT_BITMAP_TIMES_ROMAN_24, GLUT_BITMAP_HELVETICA_10, GLUT_BITMAP_HELVETICA_12,
                       GLUT_BITMAP_HELVETICA_18};
    int i;
    glClearColor(0, 0, 0, 1);
    glColor3f(1, 1, 1);
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (i = 0; i < 7; i++)
        bitmap_font(i, bfonts[i]);
    stroke_font("ROMAN", GLUT_STROKE_ROMAN);
    stroke_font("MONO_ROMAN", GLUT_STROKE_MONO_ROMAN);
    log_printf("error: 0x%x\n", glGetError());
    exit(0);
}

int main(int argc, char **argv)
{
    return glut_test_main(argc, argv, "glut_fonts", W, H, GLUT_RGB | GLUT_DOUBLE, display);
}
