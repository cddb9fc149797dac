/*
 * repro_02: a zero-area polygon is front-facing in swgl when glFrontFace(GL_CW).
 * Status: swgl matches both Mesa drivers since commit d006318 (verify.sh).
 *
 * A degenerate triangle (two equal vertices, signed area a = 0) in polygon
 * mode GL_LINE, culling on, glCullFace(GL_BACK), glFrontFace(GL_CW).
 *
 * Expected (softpipe and llvmpipe agree): nothing drawn; pixel (20, 20) and
 * (30, 30) stay black. Mesa treats a = 0 as back-facing for both CCW and CW.
 * Actual (swgl): the edge (8.5, 8.5)-(40.5, 40.5) is drawn (33 white pixels,
 * (20, 20) and (30, 30) white).
 *
 * Measured over the 8 combinations (front face CCW/CW x cull BACK/FRONT x
 * mode LINE/POINT): with CCW swgl and Mesa agree (a = 0 is back-facing);
 * with CW swgl draws it when culling BACK and culls it when culling FRONT,
 * Mesa does the opposite. So swgl decides "front iff a <= 0" under CW.
 *
 * Spec (GL 1.5 section 3.5.1, Basic Polygon Rasterization): with FrontFace
 * CCW the polygon is front-facing when
 * a > 0; FrontFace CW reverses the sense, i.e. front-facing when
 * -a > 0 (a < 0); otherwise back-facing. A zero-area polygon is therefore
 * back-facing in both senses; swgl should flip the sign of a for CW rather
 * than negating the comparison.
 *
 * Measured output (mkrepro.py):
 *   softpipe:
 *     pixel (20, 20): 0 0 0 255
 *     pixel (30, 30): 0 0 0 255
 *     glGetError: 0x0000
 *   llvmpipe:
 *     pixel (20, 20): 0 0 0 255
 *     pixel (30, 30): 0 0 0 255
 *     glGetError: 0x0000
 *   swgl:
 *     pixel (20, 20): 255 255 255 255
 *     pixel (30, 30): 255 255 255 255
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
    static const int probe[][2] = { { 20, 20 }, { 30, 30 } };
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
    glEnable(GL_CULL_FACE);
    glFrontFace(GL_CW);
    glCullFace(GL_BACK);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glBegin(GL_TRIANGLES);
    glVertex2f(8.5, 8.5);
    glVertex2f(40.5, 40.5);
    glVertex2f(40.5, 40.5);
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
