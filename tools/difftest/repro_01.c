/*
 * repro_01: GL_QUAD_STRIP is split into triangles along the other diagonal.
 * Status: swgl matches both Mesa drivers since commit d006318 (verify.sh).
 *
 * One smooth-shaded quad strip quad (convex square), strip vertices
 * v0 (8,8) red, v1 (56,8) green, v2 (8,56) blue, v3 (56,56) black; as a quad
 * it is v0 v1 v3 v2.
 *
 * Expected (softpipe and llvmpipe agree): Mesa splits the quad along the
 * diagonal v0-v3, i.e. triangles (v0, v1, v3) and (v0, v3, v2). Pixel
 * (40, 20) lies in (v0, v1, v3) and so has blue 0; pixel (20, 40) lies in
 * (v0, v3, v2) and has green 0; the centre (32, 32) is on the v0-v3 diagonal
 * (half red, no green or blue).
 * Actual (swgl): split along v1-v2 like a triangle strip, triangles
 * (v0, v1, v2) and (v1, v3, v2): (40, 20) gets blue, (20, 40) gets green and
 * red 0, the centre is half green, half blue.
 * The same swgl split also shows for a non-convex ("bow-tie") strip quad,
 * where Mesa fills the wedge on the v0-v3 side and swgl the other one.
 *
 * Spec: GL 1.5 section 2.6.1 defines quad i of a strip as vertices 2i+1, 2i+2,
 * 2i+4, 2i+3 (1-based) and leaves the split of a quad into triangles to the
 * implementation (smooth colour over a quad depends on it, section 3.5.1), so
 * this is not a conformance bug, only a difference from the reference. GL_QUADS
 * (a, b, c, d) is split along b-d by both Mesa and swgl (they agree), and
 * GL_POLYGON is a fan from the first vertex in both. For GL_QUAD_STRIP Mesa
 * uses the diagonal from v(2i) to v(2i+3), i.e. triangles (v2i, v2i+1, v2i+3)
 * and (v2i, v2i+3, v2i+2); matching it would make every smooth-shaded quad
 * strip (a GLU cylinder or sphere may be drawn with quad strips) agree with
 * Mesa.
 *
 * Measured output (mkrepro.py):
 *   softpipe:
 *     pixel (40, 20): 82 106 0 255
 *     pixel (20, 40): 82 0 106 255
 *     pixel (32, 32): 125 0 0 255
 *     glGetError: 0x0000
 *   llvmpipe:
 *     pixel (40, 20): 82 106 0 255
 *     pixel (20, 40): 82 0 106 255
 *     pixel (32, 32): 125 0 0 255
 *     glGetError: 0x0000
 *   swgl:
 *     pixel (40, 20): 16 173 66 255
 *     pixel (20, 40): 16 66 173 255
 *     pixel (32, 32): 0 125 125 255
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
    static const int probe[][2] = { { 40, 20 }, { 20, 40 }, { 32, 32 } };
    const int w = 64, h = 64;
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
    gluOrtho2D(0, 64, 0, 64);
    glBegin(GL_QUAD_STRIP);
    glColor3f(1, 0, 0);
    glVertex2f(8, 8);
    glColor3f(0, 1, 0);
    glVertex2f(56, 8);
    glColor3f(0, 0, 1);
    glVertex2f(8, 56);
    glColor3f(0, 0, 0);
    glVertex2f(56, 56);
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
