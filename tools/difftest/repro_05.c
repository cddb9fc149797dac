/*
 * repro_05: a line with a vertex far outside the view volume (|x| >= ~2e7
 * in clip coordinates) is dropped by Mesa, drawn by swgl.
 *
 * One line, identity matrices, from (-0.102, -0.302, -0.915) to
 * (-3e7, 0.699, -1.299). Inside the view volume (x in [-1, -0.102]) the line
 * is at y = -0.30188 + O(1e-8) and z ~ -0.915, i.e. window row 16, x 0..28.
 *
 * Mesa (softpipe and llvmpipe agree): nothing drawn ((10, 16) black).
 * swgl: the 29 pixels of row 16 from x = 0 to 28 are drawn ((10, 16) white).
 *
 * Diagnosis: this is Mesa losing the primitive (float precision in its
 * clipper), not a swgl bug: by the spec (GL 1.5 section 2.11) the visible part
 * of the segment must be drawn, and swgl does. With x1 = -1e7 Mesa draws it
 * too (28 pixels); from -3e7 on (tried up to -1e12) it draws nothing. A
 * triangle with a vertex at (-1e10, 1e10) is drawn the same by all three
 * (768 pixels), so it is a Mesa line-clipping precision issue. The random scenes hit this only with coordinates scaled by
 * 1e8; the generator no longer makes them unless DT_AVOID_KNOWN=0. No change
 * suggested; listed so that a future Mesa-referenced test with huge
 * coordinates is not mistaken for a swgl regression.
 *
 * Measured output (mkrepro.py):
 *   softpipe:
 *     pixel (10, 16): 0 0 0 255
 *     pixel (27, 16): 0 0 0 255
 *     glGetError: 0x0000
 *   llvmpipe:
 *     pixel (10, 16): 0 0 0 255
 *     pixel (27, 16): 0 0 0 255
 *     glGetError: 0x0000
 *   swgl:
 *     pixel (10, 16): 255 255 255 255
 *     pixel (27, 16): 255 255 255 255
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
    static const int probe[][2] = { { 10, 16 }, { 27, 16 } };
    const int w = 64, h = 48;
    unsigned char *buf = malloc((size_t)w * h * 4), *px = malloc((size_t)w * h * 4);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    GLUquadric *q;
    unsigned i;
    if (!ctx || !buf || !px || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, w, h)) return 2;
    q = gluNewQuadric();
    (void)q;
    glViewport(0, 0, w, h);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT|GL_DEPTH_BUFFER_BIT);
    glBegin(GL_LINES);
    glVertex3f(-0.102473, -0.30188, -0.915043);
    glVertex3f(-3e+07, 0.699112, -1.29949);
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
