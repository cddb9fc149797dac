/*
 * repro_09: a Mesa bug, not a swgl one: Mesa does not draw the closing
 * segment of a GL_LINE_LOOP when two attribute calls (here glNormal3f and
 * glColor4f; glEdgeFlag + glColor4f does it too) come after the last vertex.
 *
 * Line loop (4.5,4.5) (28.5,4.5) (4.5,28.5), white. Expected by the spec
 * (GL 1.5 section 2.6.1: the loop ends with a segment from the last vertex
 * to the first; attributes given after the last vertex only change the
 * current values): the closing segment x = 4.5 is drawn, pixel (4, 16) white.
 * swgl: (4, 16) = 255 255 255 255 (right).
 * Mesa softpipe and llvmpipe: (4, 16) = 0 0 0 0, the segment is missing;
 * with only one attribute call after the last vertex Mesa draws it.
 * No change wanted in swgl. The generator never puts attributes after the
 * last vertex; the minimiser produced this by deleting vertices (seen while
 * minimising random scene s14_00261).
 *
 * Measured output (mkrepro.py):
 *   softpipe:
 *     pixel (4, 16): 0 0 0 0
 *     pixel (16, 4): 255 255 255 255
 *     pixel (16, 16): 255 255 255 255
 *     glGetError: 0x0000
 *   llvmpipe:
 *     pixel (4, 16): 0 0 0 0
 *     pixel (16, 4): 255 255 255 255
 *     pixel (16, 16): 255 255 255 255
 *     glGetError: 0x0000
 *   swgl:
 *     pixel (4, 16): 255 255 255 255
 *     pixel (16, 4): 255 255 255 255
 *     pixel (16, 16): 255 255 255 255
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
    static const int probe[][2] = { { 4, 16 }, { 16, 4 }, { 16, 16 } };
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
    glBegin(GL_LINE_LOOP);
    glVertex2f(4.5, 4.5);
    glVertex2f(28.5, 4.5);
    glVertex2f(4.5, 28.5);
    glNormal3f(0, 0, 1);
    glColor4f(0, 0, 1, 0.5);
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
