/*
 * repro_12: edges less than 1/512 pixel from a row of pixel centres: swgl
 * snaps them onto the centres and then applies a "top edge in, bottom edge
 * out" tie rule; both Mesa drivers light the other row.
 *
 * White rect y 28.499..40 and red rect y 44..50.499 (gluOrtho2D window
 * coordinates, x 10..50).
 * Expected (softpipe and llvmpipe agree): row 28 is white (its centre 28.5
 * is inside the first rect by 0.001), row 50 of the red rect is black (its
 * centre 50.5 is outside by 0.001): (20, 28) = 255 255 255 255,
 * (20, 50) = 0 0 0 0.
 * Actual (swgl): (20, 28) black, (20, 50) red: 40 pixels missing on the bottom
 * edge, 40 extra on the top edge.
 *
 * Measured with tools/difftest/exact.py-style probes (edge at a centre +- eps,
 * is that row/column lit? softpipe, llvmpipe, swgl), eps < 0.002:
 *   bottom edge, centre inside by eps:   1 1 0   <- swgl differs from both
 *   top edge, centre outside by eps:     0 0 1   <- swgl differs from both
 *   top edge, centre inside by eps:      1 0 1   (drivers disagree)
 *   bottom edge, centre outside by eps:  0 1 0   (drivers disagree)
 *   left edge, centre outside by eps:    0 1 1   (drivers disagree)
 *   right edge, centre inside by eps:    1 0 0   (drivers disagree)
 *   exact ties (edge through centres):   softpipe keeps top+right edges,
 *                                        llvmpipe bottom+left, swgl top+left
 *   eps >= 0.002: all three agree.
 * Diagnosis: swgl, like llvmpipe, snaps window coordinates to 1/256 pixel
 * (GL_SUBPIXEL_BITS 8); softpipe does not snap. For horizontal edges swgl's
 * tie rule keeps the top edge and drops the bottom edge, llvmpipe the
 * opposite. Using llvmpipe's convention for horizontal edges (a pixel centre
 * exactly on a bottom edge is in, on a top edge is out; left in, right out as
 * now) would make swgl equal llvmpipe in every case above and agree with both
 * drivers where they agree. Exact ties themselves are unspecified by the spec
 * (GL 1.5 section 3.5.1 only requires that a centre on a shared edge goes to
 * exactly one of the two polygons), and softpipe - the driver of the capi
 * references - picks top+right there, so expect some exact-tie reference
 * pixels to move; the capi metric tolerates one-pixel edge moves.
 * Practical impact: a coordinate meant to be k + 0.5 but computed in float (e.g. i * h /
 * n) can land just below or above the centre, and then a whole row appears or
 * vanishes compared with Mesa.
 *
 * Measured output (mkrepro.py):
 *   softpipe:
 *     pixel (20, 28): 255 255 255 255
 *     pixel (20, 50): 0 0 0 0
 *     pixel (20, 29): 255 255 255 255
 *     pixel (20, 49): 255 0 0 255
 *     glGetError: 0x0000
 *   llvmpipe:
 *     pixel (20, 28): 255 255 255 255
 *     pixel (20, 50): 0 0 0 0
 *     pixel (20, 29): 255 255 255 255
 *     pixel (20, 49): 255 0 0 255
 *     glGetError: 0x0000
 *   swgl:
 *     pixel (20, 28): 0 0 0 0
 *     pixel (20, 50): 255 0 0 255
 *     pixel (20, 29): 255 255 255 255
 *     pixel (20, 49): 255 0 0 255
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
    static const int probe[][2] = { { 20, 28 }, { 20, 50 }, { 20, 29 }, { 20, 49 } };
    const int w = 64, h = 64;
    unsigned char *buf = malloc((size_t)w * h * 4), *px = malloc((size_t)w * h * 4);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    GLUquadric *q;
    unsigned i;
    if (!ctx || !buf || !px || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, w, h)) return 2;
    q = gluNewQuadric();
    (void)q;
    glViewport(0, 0, w, h);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT|GL_DEPTH_BUFFER_BIT);
    gluOrtho2D(0, 64, 0, 64);
    glRectf(10, 28.499, 50, 40);
    glColor3f(1, 0, 0);
    glRectf(10, 44, 50, 50.499);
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
