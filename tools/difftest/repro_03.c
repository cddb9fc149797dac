/*
 * repro_03: edges introduced by a user clip plane are not drawn in polygon
 * Status: swgl matches both Mesa drivers since commit d006318 (verify.sh).
 * mode GL_LINE (and their start vertex is not drawn in GL_POINT mode).
 *
 * A triangle (8,8) (56,8) (32,56) in window coordinates, polygon mode
 * GL_LINE, clipped by user plane 0: keep y <= 32.5 (plane 0 -1 0 32.5).
 *
 * Expected (softpipe and llvmpipe agree): the clipped polygon's outline is
 * drawn including the new edge along the clip plane: row y = 32 is white from
 * x = 21 to x = 43 (e.g. pixels (24, 32), (32, 32), (40, 32) white).
 * Actual (swgl): the new edge is missing; (24, 32), (32, 32), (40, 32) are
 * black (21 pixels differ). The two cut original edges are drawn by both.
 *
 * Same class in GL_POINT mode (glPointSize 3): Mesa draws a point at the clip
 * vertex (43.75, 32.5) that starts the clip edge, swgl does not; the other
 * clip vertex (20.25, 32.5), which starts the remainder of the original edge
 * v2->v0, is drawn by both.
 *
 * Mesa draws clip-introduced edges for user clip planes only; for the view
 * volume (frustum) planes neither Mesa nor swgl draws them (random scenes with
 * near/far/side clipping in GL_LINE mode match). Mesa's change log
 * ("draw: fix edge flag handling in clipper", mesa commit f6572017) states this
 * choice and that it matches NVIDIA. The GL 1.x spec (section 2.11 Clipping,
 * 2.6.2 edge flags) only says that clipped polygons get new edges along the
 * clip boundary and that edge flags are assigned to new vertices; which flag a
 * clip edge gets is not spelled out, so this is a difference from the
 * reference, not a clear conformance bug. Fix: when clipping a polygon against
 * a user plane, give the new vertex that starts the edge along the plane a
 * boundary edge flag (view-volume planes: keep it non-boundary).
 *
 * Measured output (mkrepro.py):
 *   softpipe:
 *     pixel (24, 32): 255 255 255 255
 *     pixel (32, 32): 255 255 255 255
 *     pixel (40, 32): 255 255 255 255
 *     pixel (20, 20): 0 0 0 255
 *     glGetError: 0x0000
 *   llvmpipe:
 *     pixel (24, 32): 255 255 255 255
 *     pixel (32, 32): 255 255 255 255
 *     pixel (40, 32): 255 255 255 255
 *     pixel (20, 20): 0 0 0 255
 *     glGetError: 0x0000
 *   swgl:
 *     pixel (24, 32): 0 0 0 255
 *     pixel (32, 32): 0 0 0 255
 *     pixel (40, 32): 0 0 0 255
 *     pixel (20, 20): 0 0 0 255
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
    static const int probe[][2] = { { 24, 32 }, { 32, 32 }, { 40, 32 }, { 20, 20 } };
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
    { GLdouble eq[4] = { 0, -1, 0, 32.5 }; glClipPlane(GL_CLIP_PLANE0, eq); }
    glEnable(GL_CLIP_PLANE0);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glBegin(GL_TRIANGLES);
    glVertex2f(8, 8);
    glVertex2f(56, 8);
    glVertex2f(32, 56);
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
