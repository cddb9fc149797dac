/*
 * repro_04: order of the edges of a polygon drawn in GL_LINE mode (visible
 * Status: swgl matches both Mesa drivers since commit d006318 (verify.sh).
 * only where edges overlap, i.e. for degenerate/collinear polygons).
 *
 * A collinear (zero-area) smooth-shaded triangle in GL_LINE mode:
 * v0 (8, 32.5) red, v1 (56, 32.5) green, v2 (32, 32.5) blue. Edge v0->v1
 * covers the whole row, v1->v2 the right half, v2->v0 the left half; the
 * edge drawn last wins where they overlap.
 *
 * Expected (softpipe and llvmpipe agree): left half shows v0->v1 (red to
 * green: (10, 32) = 242 13 0, (30, 32) = 135 120 0), right half shows v1->v2
 * (green to blue). So Mesa draws v2->v0 before v0->v1 before v1->v2 (or does
 * not draw the edge that closes a zero-area triangle; either reading fits).
 * Actual (swgl): left half shows v2->v0 (blue to red: (10, 32) = 228 0 27,
 * (30, 32) = 16 0 239): swgl draws v0->v1, v1->v2, v2->v0 in that order.
 *
 * Spec: polygon mode LINE draws the boundary edges as line segments
 * (GL 1.5 section 3.5.4); the order of the segments of one polygon is not
 * specified, and only degenerate polygons make it visible. Low priority; it
 * made a random scene with a repeated vertex differ in 44 pixels.
 *
 * Measured output (mkrepro.py):
 *   softpipe:
 *     pixel (10, 32): 242 13 0 255
 *     pixel (30, 32): 135 120 0 255
 *     pixel (34, 32): 0 27 228 255
 *     pixel (54, 32): 0 239 16 255
 *     glGetError: 0x0000
 *   llvmpipe:
 *     pixel (10, 32): 242 13 0 255
 *     pixel (30, 32): 135 120 0 255
 *     pixel (34, 32): 0 27 228 255
 *     pixel (54, 32): 0 239 16 255
 *     glGetError: 0x0000
 *   swgl:
 *     pixel (10, 32): 228 0 27 255
 *     pixel (30, 32): 16 0 239 255
 *     pixel (34, 32): 0 27 228 255
 *     pixel (54, 32): 0 239 16 255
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
    static const int probe[][2] = { { 10, 32 }, { 30, 32 }, { 34, 32 }, { 54, 32 } };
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
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex2f(8, 32.5);
    glColor3f(0, 1, 0);
    glVertex2f(56, 32.5);
    glColor3f(0, 0, 1);
    glVertex2f(32, 32.5);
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
