/*
 * repro_10: a point size of exactly n + 0.5 is rounded up by swgl, down by
 * Status: swgl matches both Mesa drivers since commit b158d68 (verify.sh).
 * Mesa (softpipe and llvmpipe agree).
 *
 * glPointSize(2.5) point at (10.3, 10.6) and glPointSize(4.5) point at
 * (20.3, 20.6), no antialiasing.
 * Expected (Mesa): a 2x2 square, pixels x 9..10, y 10..11 (even size: centred
 * on the nearest pixel corner (10, 11)), and a 4x4 square x 18..21,
 * y 19..22; (11, 9), (9, 9), (22, 20) and (20, 18) stay black.
 * Actual (swgl): 3x3 (x 9..11, y 9..11) and 5x5 (x 18..22, y 18..22):
 * 9 + 25 pixels instead of 4 + 16.
 *
 * Measured point sizes (pixels lit for a point at (10.3, 10.6)):
 *   size       1.4 1.5 1.6 2.2 2.5 2.6 3.4 3.5 3.6 4.5
 *   softpipe     1   1   1   4   4   4   9   9   9  16   (truncates)
 *   llvmpipe     1   1   4   4   4   9   9   9  16  16   (nearest, .5 down)
 *   swgl         1   4   4   4   9   9   9  16  16  25   (nearest, .5 up)
 * Spec (GL 1.5 section 3.3): the non-antialiased width is the size "rounded
 * to the nearest integer"; the direction of a .5 tie is not specified, so
 * this is not a conformance bug, but both Mesa drivers round n + 0.5 down.
 * (Where the rounded-down square goes for odd results (1.5, 3.5) the two
 * drivers do not always agree, so only even results are shown here; the
 * size itself is rounded down by both at every n + 0.5 tried.)
 * Rounding with ceil(size - 0.5) (i.e. .5 down) would match llvmpipe exactly
 * and softpipe at every .5. The random scenes did not flag it (the metric
 * accepts a one-pixel ring); tools/difftest/exact.py points does. Wide lines
 * (glLineWidth 1.5, 2.5, 3.5) already match llvmpipe exactly (softpipe draws
 * wide lines differently, so lines are a tie).
 *
 * Measured output (mkrepro.py):
 *   softpipe:
 *     pixel (9, 10): 255 255 255 255
 *     pixel (10, 11): 255 255 255 255
 *     pixel (11, 9): 0 0 0 0
 *     pixel (9, 9): 0 0 0 0
 *     pixel (22, 20): 0 0 0 0
 *     pixel (20, 18): 0 0 0 0
 *     pixel (21, 22): 255 255 255 255
 *     glGetError: 0x0000
 *   llvmpipe:
 *     pixel (9, 10): 255 255 255 255
 *     pixel (10, 11): 255 255 255 255
 *     pixel (11, 9): 0 0 0 0
 *     pixel (9, 9): 0 0 0 0
 *     pixel (22, 20): 0 0 0 0
 *     pixel (20, 18): 0 0 0 0
 *     pixel (21, 22): 255 255 255 255
 *     glGetError: 0x0000
 *   swgl:
 *     pixel (9, 10): 255 255 255 255
 *     pixel (10, 11): 255 255 255 255
 *     pixel (11, 9): 255 255 255 255
 *     pixel (9, 9): 255 255 255 255
 *     pixel (22, 20): 255 255 255 255
 *     pixel (20, 18): 255 255 255 255
 *     pixel (21, 22): 255 255 255 255
 *     glGetError: 0x0000
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Build: cc -Iinclude X.c -Ltarget/release -lswgl -Wl,-rpath,$PWD/target/release -lm
 *    or: cc X.c -lOSMesa -lGLU -lm   (GALLIUM_DRIVER=softpipe or llvmpipe)
 * Run:   ./X [OUT.pam]  prints the pixels listed in probe[] (x, y from the
 *        bottom-left, as glReadPixels counts) and the GL error. */
static void write_pam(const char *path, const unsigned char *px, int w, int h)
{
    FILE *f = fopen(path, "wb");
    int y;
    if (!f) return;
    fprintf(f, "P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n", w, h);
    for (y = h - 1; y >= 0; y--) fwrite(px + (size_t)y * w * 4, 4, (size_t)w, f);
    fclose(f);
}

int main(int argc, char **argv)
{
    static const int probe[][2] = { { 9, 10 }, { 10, 11 }, { 11, 9 }, { 9, 9 }, { 22, 20 }, { 20, 18 }, { 21, 22 } };
    const int w = 32, h = 32;
    unsigned char *buf = malloc((size_t)w * h * 4), *px = malloc((size_t)w * h * 4);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    GLUquadric *q;
    unsigned i;
    if (!ctx || !buf || !px || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, w, h)) return 2;
    q = gluNewQuadric();
    (void)q;
    glViewport(0, 0, w, h);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    gluOrtho2D(0, 32, 0, 32);
    glPointSize(2.5);
    glBegin(GL_POINTS);
    glVertex2f(10.3, 10.6);
    glEnd();
    glPointSize(4.5);
    glBegin(GL_POINTS);
    glVertex2f(20.3, 20.6);
    glEnd();
    glFinish();
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px);
    for (i = 0; i < sizeof probe / sizeof probe[0]; i++) {
        const unsigned char *p = px + ((size_t)probe[i][1] * w + probe[i][0]) * 4;
        printf("pixel (%d, %d): %d %d %d %d\n", probe[i][0], probe[i][1], p[0], p[1], p[2], p[3]);
    }
    printf("glGetError: 0x%04x\n", glGetError());
    if (argc > 1) write_pam(argv[1], px, w, h);
    gluDeleteQuadric(q);
    OSMesaDestroyContext(ctx);
    free(px);
    free(buf);
    return 0;
}
