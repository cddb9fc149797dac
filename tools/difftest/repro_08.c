/*
 * repro_08: a Mesa bug, not a swgl one: after glColor4f, glVertex,
 * glColor3f, glColor4f(..., 0.25) inside glBegin/glEnd, a glColor3f(0, 0, 1)
 * after glEnd leaves alpha at 0.25 in Mesa (GL_CURRENT_COLOR 0 0 1 0.25, the
 * rectangle is stored with alpha 64); swgl gives alpha 1 (255).
 *
 * Spec (GL 1.5 section 2.7): Color3 sets A to 1.0, so swgl is right. Mesa's
 * immediate-mode attribute tracking (size 4 -> 3 -> 4 inside one Begin/End)
 * loses the implicit alpha. Each step alone (glColor3f after glColor4f,
 * outside or inside Begin/End) behaves correctly in Mesa; only this sequence
 * triggers it. No change wanted in swgl; listed so that references generated
 * by Mesa with this pattern are not trusted. The generator avoids the pattern
 * (glColor4f with alpha 1 instead of glColor3f once alpha varies) unless
 * DT_AVOID_KNOWN=0.
 *
 * Pixel (8, 8): Mesa 0 0 255 64, swgl 0 0 255 255.
 *
 * Measured output (mkrepro.py):
 *   softpipe:
 *     get GL_CURRENT_COLOR: 0 0 1 0.25
 *     pixel (8, 8): 0 0 255 64
 *     glGetError: 0x0000
 *   llvmpipe:
 *     get GL_CURRENT_COLOR: 0 0 1 0.25
 *     pixel (8, 8): 0 0 255 64
 *     glGetError: 0x0000
 *   swgl:
 *     get GL_CURRENT_COLOR: 0 0 1 1
 *     pixel (8, 8): 0 0 255 255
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
    static const int probe[][2] = { { 8, 8 } };
    const int w = 16, h = 16;
    unsigned char *buf = malloc((size_t)w * h * 4), *px = malloc((size_t)w * h * 4);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    GLUquadric *q;
    unsigned i;
    if (!ctx || !buf || !px || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, w, h)) return 2;
    q = gluNewQuadric();
    (void)q;
    glViewport(0, 0, w, h);
    glClearColor(0, 0, 0, 0.5);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_POINTS);
    glColor4f(1, 0, 0, 0.25);
    glVertex2f(0.5, 0.1);
    glColor3f(0, 0, 1);
    glColor4f(1, 0, 0, 0.25);
    glEnd();
    glColor3f(0, 0, 1);
    glRectf(-1, -1, 1, 1);
    { GLfloat v[32]; int k; for (k = 0; k < 32; k++) v[k] = (GLfloat)-12345; glGetFloatv(GL_CURRENT_COLOR, v); printf("get GL_CURRENT_COLOR:"); for (k = 0; k < 4; k++) printf(" %g", (double)v[k]); printf("\n"); }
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
