/*
 * repro_13: a point less than 1/512 pixel away from a pixel centre (odd
 * size) or pixel corner (even size) is placed from its unsnapped position by
 * swgl; both Mesa drivers first snap it to the 1/256 sub-pixel grid.
 *
 * glPointSize(2) at (8.999, 12.4985) and glPointSize(3) at (22.499, 20.999).
 * Expected (softpipe and llvmpipe agree): the size-2 square is x 8..9,
 * y 12..13 (12.4985 snaps to 12.5, so the nearest corner is (9, 13)); the
 * size-3 square is x 21..23, y 20..22 (20.999 snaps to 21.0, centre pixel
 * (22, 21)). (9, 13) and (22, 22) lit, (9, 11) and (22, 19) black.
 * Actual (swgl): size 2 -> x 8..9, y 11..12 (corner (9, 12) from
 * floor(12.4985 + 0.5) = 12); size 3 -> x 21..23, y 19..21 (floor(20.999)
 * = 20): (9, 11) and (22, 19) lit, (9, 13) and (22, 22) black.
 *
 * Spec (GL 1.5 section 3.3): the square is placed from the point's window
 * coordinates, centred on (floor(x) + 1/2, floor(y) + 1/2) for odd sizes and
 * on (floor(x + 1/2), floor(y + 1/2)) for even sizes, so swgl follows the
 * letter of the spec with unsnapped coordinates; the spec also allows window
 * coordinates to be held with a finite sub-pixel precision (GL_SUBPIXEL_BITS,
 * 8 in swgl), which is what Mesa does. Snapping the point's window x, y to
 * 1/256 (round to nearest) before the placement rule would match both
 * drivers. tools/difftest/exact.py neartie (200 random near-tie rects,
 * triangles, points, lines): 5 of the 7 cases where swgl differs from both
 * agreeing drivers are points like these, the other 2 are repro_12.
 *
 * Measured output (mkrepro.py):
 *   softpipe:
 *     pixel (9, 13): 255 255 255 255
 *     pixel (22, 22): 255 255 255 255
 *     pixel (9, 11): 0 0 0 0
 *     pixel (22, 19): 0 0 0 0
 *     glGetError: 0x0000
 *   llvmpipe:
 *     pixel (9, 13): 255 255 255 255
 *     pixel (22, 22): 255 255 255 255
 *     pixel (9, 11): 0 0 0 0
 *     pixel (22, 19): 0 0 0 0
 *     glGetError: 0x0000
 *   swgl:
 *     pixel (9, 13): 0 0 0 0
 *     pixel (22, 22): 0 0 0 0
 *     pixel (9, 11): 255 255 255 255
 *     pixel (22, 19): 255 255 255 255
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
    static const int probe[][2] = { { 9, 13 }, { 22, 22 }, { 9, 11 }, { 22, 19 } };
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
    glPointSize(2);
    glBegin(GL_POINTS);
    glVertex2f(8.999, 12.4985);
    glEnd();
    glPointSize(3);
    glBegin(GL_POINTS);
    glVertex2f(22.499, 20.999);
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
