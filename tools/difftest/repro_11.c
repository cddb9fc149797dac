/*
 * repro_11: wide line whose end point lies exactly on a pixel boundary:
 * the row of fragments at that end is shifted by one pixel (low priority,
 * tie case).
 *
 * glLineWidth(3), y-major line (26, 13.5)-(25, 22.25). The start point is
 * on the vertical pixel boundary x = 26 at a pixel-centre height.
 * Expected (softpipe and llvmpipe agree): row 13 is x 25..27 ((27, 13) lit,
 * (24, 13) black).
 * Actual (swgl): row 13 is x 24..26 ((24, 13) lit, (27, 13) black). The other
 * 26 pixels agree.
 *
 * Notes: for width-1 lines with end points on such ties softpipe and llvmpipe
 * disagree with each other (unspecified), but for wide lines both use the
 * same (draw-module) wide-line code and so agree. tools/difftest/exact.py
 * lines: of 150 random wide/thin lines on 1/8-pixel coordinates, swgl equals
 * llvmpipe exactly in 125, both drivers in 11, and differs from both
 * (agreeing) drivers in 5, all of them end points exactly on a pixel
 * boundary or centre with an even/odd width offset, like this one. Spec
 * (GL 1.5 section 3.4.2): a wide line is the width-1 rasterization of the
 * segment offset by -(w-1)/2 in the minor direction, replicated w times;
 * here the offset start point (25, 13.5) is a corner shared by two diamonds,
 * which the diamond-exit rule leaves to the implementation.
 *
 * Measured output (mkrepro.py):
 *   softpipe:
 *     pixel (27, 13): 255 255 255 255
 *     pixel (24, 13): 0 0 0 0
 *     pixel (25, 13): 255 255 255 255
 *     glGetError: 0x0000
 *   llvmpipe:
 *     pixel (27, 13): 255 255 255 255
 *     pixel (24, 13): 0 0 0 0
 *     pixel (25, 13): 255 255 255 255
 *     glGetError: 0x0000
 *   swgl:
 *     pixel (27, 13): 0 0 0 0
 *     pixel (24, 13): 255 255 255 255
 *     pixel (25, 13): 255 255 255 255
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
    static const int probe[][2] = { { 27, 13 }, { 24, 13 }, { 25, 13 } };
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
    glLineWidth(3);
    glBegin(GL_LINES);
    glVertex2f(26, 13.5);
    glVertex2f(25, 22.25);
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
