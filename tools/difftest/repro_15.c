/*
 * repro_15: polygon mode GL_LINE on a polygon clipped by the window
 * sides/bottom/top: swgl draws the remaining edges in another order than
 * Mesa, visible where two edges overlap (same root cause as repro_14).
 *
 * Thin triangle v0 (34.4, 26.8) white, v1 (26.0, -7.5) white, v2 (26.4, -5.8)
 * yellow (smooth); v1 and v2 are below the window, so the edges v0-v1 and
 * v2-v0 run almost on top of each other through the window.
 * Expected (softpipe and llvmpipe agree): the overlapping pixels show the
 * edge v2->v0 (yellow to white): (27, 0) = 255 255 49, (28, 2) = 255 255 65.
 * Actual (swgl): they show v0->v1 (white): (27, 0) = 255 255 255.
 *
 * Measured on a thin triangle A (apex, inside), B, C (close together) whose
 * edges AB and CA overlap, for four input orders; which edge ends on top:
 *   order   all inside          B, C below the window (clipped)
 *           Mesa    swgl        Mesa    swgl
 *   ABC     AB      AB          CA      AB   <- differs
 *   BCA     CA      CA          AB      AB
 *   CAB     AB      AB          AB      AB
 *   ACB     CA      CA          AB      CA   <- differs
 * So swgl now uses Mesa's edge order for unclipped polygons (repro_04 fix),
 * but after clipping both change the order, differently. Presumably both
 * draw the clipped polygon's vertex list in order and the two clippers start
 * their output lists at different vertices (a guess from the table, not
 * checked in either source). repro_14 is the same effect in GL_POINT mode.
 * Spec: the order of the edges of one polygon is not specified; this is a
 * reference difference only (25 pixels here), low priority.
 *
 * Measured output (mkrepro.py):
 *   softpipe:
 *     pixel (27, 0): 255 255 49 255
 *     pixel (28, 2): 255 255 65 255
 *     pixel (30, 8): 0 0 255 255
 *     glGetError: 0x0000
 *   llvmpipe:
 *     pixel (27, 0): 255 255 49 255
 *     pixel (28, 2): 255 255 65 255
 *     pixel (30, 8): 0 0 255 255
 *     glGetError: 0x0000
 *   swgl:
 *     pixel (27, 0): 255 255 255 255
 *     pixel (28, 2): 255 255 255 255
 *     pixel (30, 8): 0 0 255 255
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
    static const int probe[][2] = { { 27, 0 }, { 28, 2 }, { 30, 8 } };
    const int w = 64, h = 48;
    unsigned char *buf = malloc((size_t)w * h * 4), *px = malloc((size_t)w * h * 4);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    GLUquadric *q;
    unsigned i;
    if (!ctx || !buf || !px || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, w, h)) return 2;
    q = gluNewQuadric();
    (void)q;
    glViewport(0, 0, w, h);
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT|GL_DEPTH_BUFFER_BIT);
    gluOrtho2D(0, 64, 0, 48);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glBegin(GL_TRIANGLES);
    glVertex3f(34.395, 26.845, 0);
    glVertex3f(25.984, -7.536, 0);
    glColor3f(1, 1, 0);
    glVertex3f(26.378, -5.828, 0);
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
