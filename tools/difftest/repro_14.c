/*
 * repro_14: polygon mode GL_POINT on a clipped polygon: the vertex points
 * are drawn in a different order, visible where two wide points overlap
 * (low priority, order within one primitive is unspecified).
 *
 * Triangle v0 (0.5, 0.5) green, v1 (0.6, 0.55) blue, v2 (-3, -0.6) red
 * (outside the view volume, so the triangle is clipped), GL_POINT mode, point
 * size 9: the green and blue squares overlap around (50, 49).
 * Expected (softpipe and llvmpipe agree): (50, 49) green: Mesa draws the blue
 * point before the green one.
 * Actual (swgl): (50, 49) blue.
 * Without clipping (v2 inside) all three agree for every rotation of the
 * vertex order, and the set of pixels drawn is the same here; only the order
 * of the points of the clipped polygon differs: swgl draws v0 before v1
 * (input order), Mesa draws v1 before v0, i.e. its clipped polygon does not
 * start at v0 (measured: with the clipped-away vertex last in the input, Mesa
 * puts v0 last; with it first or in the middle all three agree). Seen twice in 400
 * random scenes with many state changes (DT_MANY=1). Related to repro_04
 * (edge order in GL_LINE mode). Spec: the order of the points of one polygon
 * is not specified.
 *
 * Measured output (mkrepro.py):
 *   softpipe:
 *     pixel (50, 49): 0 255 0 255
 *     pixel (47, 47): 0 255 0 255
 *     pixel (52, 51): 0 255 0 255
 *     glGetError: 0x0000
 *   llvmpipe:
 *     pixel (50, 49): 0 255 0 255
 *     pixel (47, 47): 0 255 0 255
 *     pixel (52, 51): 0 255 0 255
 *     glGetError: 0x0000
 *   swgl:
 *     pixel (50, 49): 0 0 255 255
 *     pixel (47, 47): 0 0 255 255
 *     pixel (52, 51): 0 0 255 255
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
    static const int probe[][2] = { { 50, 49 }, { 47, 47 }, { 52, 51 } };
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
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glPointSize(9);
    glBegin(GL_TRIANGLES);
    glColor3f(0, 1, 0);
    glVertex3f(0.5, 0.5, 0);
    glColor3f(0, 0, 1);
    glVertex3f(0.6, 0.55, 0);
    glColor3f(1, 0, 0);
    glVertex3f(-3, -0.6, 0);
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
