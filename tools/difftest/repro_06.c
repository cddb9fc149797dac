/*
 * repro_06: glGet* / glGetError edge cases, swgl against Mesa (log only).
 *
 * Every call below was logged against softpipe (llvmpipe prints the same) and
 * swgl. Agreeing: all errors inside glBegin/glEnd (glClear, glRectf,
 * glPushMatrix, glDepthRange, glEnable, glLoadIdentity, glIsEnabled, glGet*,
 * glEnd twice -> GL_INVALID_OPERATION, state unchanged), glViewport(0,0,0,0),
 * glScissor with negative width (GL_INVALID_VALUE, box unchanged),
 * glLineWidth(0.3) / glPointSize(0.1) stored as given, GL_COLOR_WRITEMASK
 * normalised to 0/1, stack depths of modelview/texture, GL_MAX_VIEWPORT_DIMS.
 *
 * Differences (see "Measured output" at the end):
 *  1. glGetIntegerv of colours and depth values (GL_CURRENT_COLOR,
 *     GL_COLOR_CLEAR_VALUE, GL_DEPTH_RANGE, GL_DEPTH_CLEAR_VALUE,
 *     GL_CURRENT_NORMAL). GL 1.5 section 6.1.2 maps these linearly to the integer
 *     range, the inverse of table 2.9 (c = (2i + 1) / (2^32 - 1)), i.e.
 *     i = ((2^32 - 1) c - 1) / 2 rounded: 0.5 -> 1073741823,
 *     0.25 -> 536870911, -0.5 -> -1073741824, -1 -> -2147483648.
 *     swgl gives 1073741824 and 536870912 for 0.5 and 0.25 (off by one, as if
 *     the product were computed in single precision); it is right for -0.5,
 *     -1 and clamps out-of-range values. Mesa (2147483647 * c, truncated) is
 *     off by one the other way for negative values and overflows for |c| > 1:
 *     swgl is the better of the two; only the positive rounding is a bug.
 *  2. glGetIntegerv(GL_RENDER_MODE) and glGetIntegerv(GL_CURRENT_RASTER_POSITION):
 *     swgl GL_INVALID_ENUM, nothing written; Mesa GL_RENDER (7168) and
 *     0 0 0 1. (Missing queries; raster position may simply not exist yet.)
 *  3. Implementation limits: GL_MAX_CLIP_PLANES 6 (Mesa 8),
 *     GL_MAX_PROJECTION_STACK_DEPTH 4 (Mesa 32, so a 4th glPushMatrix on the
 *     projection stack overflows in swgl only), GL_SUBPIXEL_BITS 8 (Mesa 4),
 *     GL_POINT_SIZE_RANGE and GL_LINE_WIDTH_RANGE 1..64 (Mesa 1..255),
 *     granularity 1 (Mesa 0.1). All within what the spec allows; listed
 *     because programs written against Mesa may rely on them (8 clip planes,
 *     deep projection stacks). glClipPlane(GL_CLIP_PLANE0 + 6) is
 *     GL_INVALID_ENUM in swgl and accepted by Mesa, consistent with the limit.
 *  4. Mesa quirks where swgl follows the spec (no change wanted):
 *     glDepthMask(2) then glGetBooleanv(GL_DEPTH_WRITEMASK): Mesa 2, swgl 1;
 *     glEdgeFlag(5) then GL_EDGE_FLAG: Mesa 0 (!), swgl 1;
 *     glGetIntegerv(GL_MODELVIEW_MATRIX): Mesa converts matrix entries like
 *     colours (2.0 -> -2147483648), swgl rounds them (2 0 0 0 ...), as the
 *     spec says for non-colour state.
 * Also measured separately: Mesa accepts glBegin(0x000A) (GL_PATCHES) and
 * then stays inside Begin/End; swgl gives GL_INVALID_ENUM, which is what
 * GL 1.x requires.
 *
 * Measured output (mkrepro.py):
 *   softpipe:
 *     glGetError after glEnd:                                   0x0502
 *     glGetError after glEnd:                                   0x0502
 *     glGetError after glEnd:                                   0x0502
 *     glGetError after glEnd:                                   0x0502
 *     get GL_DEPTH_RANGE: 0 1
 *     glGetError after glEnd:                                   0x0502
 *     isenabled GL_DEPTH_TEST: 0
 *     glGetError after glEnd:                                   0x0502
 *     glGetError after glEnd:                                   0x0502
 *     isenabled GL_DEPTH_TEST: 0
 *     glGetError after glEnd:                                   0x0502
 *     get GL_CURRENT_COLOR: -12345 -12345 -12345 -12345
 *     glGetError after glEnd:                                   0x0502
 *     glGetError after glViewport 0 0 0 0:                      0x0000
 *     geti GL_VIEWPORT: 0 0 0 0
 *     glGetError after glScissor 1 2 -3 4:                      0x0501
 *     geti GL_SCISSOR_BOX: 0 0 16 16
 *     glGetError after glLineWidth 0.3:                         0x0000
 *     get GL_LINE_WIDTH: 0.3
 *     glGetError after glPointSize 0.1:                         0x0000
 *     get GL_POINT_SIZE: 0.1
 *     get GL_POINT_SIZE: 1.7
 *     geti GL_POINT_SIZE: 2
 *     get GL_CURRENT_COLOR: 1 0.5 -0.5 -1
 *     geti GL_CURRENT_COLOR: 2147483647 1073741823 -1073741823 -2147483647
 *     geti GL_CURRENT_COLOR: 536870911 1610612735 -2147483648 -2147483648
 *     geti GL_CURRENT_NORMAL: 1073741823 -2147483647 2147483647
 *     geti GL_DEPTH_RANGE: 536870911 1610612735
 *     geti GL_DEPTH_CLEAR_VALUE: 1073741823
 *     geti GL_COLOR_CLEAR_VALUE: 1073741823 536870911 2147483647 0
 *     getb GL_DEPTH_WRITEMASK: 2
 *     geti GL_DEPTH_WRITEMASK: 2
 *     getb GL_COLOR_WRITEMASK: 1 0 1 1
 *     getb GL_EDGE_FLAG: 0
 *     geti GL_MODELVIEW_MATRIX: -2147483648 0 0 0 0 1073741823 0 0 0 0 -2147483648 0 -2147483648 -2147483648 1052267007 2147483647
 *     geti GL_RENDER_MODE: 7168
 *     glGetError after geti GL_RENDER_MODE 1:                   0x0000
 *     geti GL_CURRENT_RASTER_POSITION: 0 0 0 1
 *     glGetError after geti GL_CURRENT_RASTER_POSITION 4:       0x0000
 *     geti GL_MAX_CLIP_PLANES: 8
 *     geti GL_MAX_PROJECTION_STACK_DEPTH: 32
 *     geti GL_MAX_MODELVIEW_STACK_DEPTH: 32
 *     geti GL_MAX_TEXTURE_STACK_DEPTH: 10
 *     geti GL_SUBPIXEL_BITS: 4
 *     get GL_POINT_SIZE_RANGE: 1 255
 *     get GL_POINT_SIZE_GRANULARITY: 0.1
 *     get GL_LINE_WIDTH_RANGE: 1 255
 *     get GL_LINE_WIDTH_GRANULARITY: 0.1
 *     geti GL_MAX_VIEWPORT_DIMS: 16384 16384
 *     glGetError after glPushMatrix:                            0x0000
 *     glGetError after glPushMatrix:                            0x0000
 *     geti GL_PROJECTION_STACK_DEPTH: 5
 *     glGetError after glClipPlane GL_0x3006 1 0 0 0:           0x0000
 *     pixel (0, 0): 0 0 0 0
 *     glGetError: 0x0000
 *   llvmpipe:
 *     glGetError after glEnd:                                   0x0502
 *     glGetError after glEnd:                                   0x0502
 *     glGetError after glEnd:                                   0x0502
 *     glGetError after glEnd:                                   0x0502
 *     get GL_DEPTH_RANGE: 0 1
 *     glGetError after glEnd:                                   0x0502
 *     isenabled GL_DEPTH_TEST: 0
 *     glGetError after glEnd:                                   0x0502
 *     glGetError after glEnd:                                   0x0502
 *     isenabled GL_DEPTH_TEST: 0
 *     glGetError after glEnd:                                   0x0502
 *     get GL_CURRENT_COLOR: -12345 -12345 -12345 -12345
 *     glGetError after glEnd:                                   0x0502
 *     glGetError after glViewport 0 0 0 0:                      0x0000
 *     geti GL_VIEWPORT: 0 0 0 0
 *     glGetError after glScissor 1 2 -3 4:                      0x0501
 *     geti GL_SCISSOR_BOX: 0 0 16 16
 *     glGetError after glLineWidth 0.3:                         0x0000
 *     get GL_LINE_WIDTH: 0.3
 *     glGetError after glPointSize 0.1:                         0x0000
 *     get GL_POINT_SIZE: 0.1
 *     get GL_POINT_SIZE: 1.7
 *     geti GL_POINT_SIZE: 2
 *     get GL_CURRENT_COLOR: 1 0.5 -0.5 -1
 *     geti GL_CURRENT_COLOR: 2147483647 1073741823 -1073741823 -2147483647
 *     geti GL_CURRENT_COLOR: 536870911 1610612735 -2147483648 -2147483648
 *     geti GL_CURRENT_NORMAL: 1073741823 -2147483647 2147483647
 *     geti GL_DEPTH_RANGE: 536870911 1610612735
 *     geti GL_DEPTH_CLEAR_VALUE: 1073741823
 *     geti GL_COLOR_CLEAR_VALUE: 1073741823 536870911 2147483647 0
 *     getb GL_DEPTH_WRITEMASK: 2
 *     geti GL_DEPTH_WRITEMASK: 2
 *     getb GL_COLOR_WRITEMASK: 1 0 1 1
 *     getb GL_EDGE_FLAG: 0
 *     geti GL_MODELVIEW_MATRIX: -2147483648 0 0 0 0 1073741823 0 0 0 0 -2147483648 0 -2147483648 -2147483648 1052267007 2147483647
 *     geti GL_RENDER_MODE: 7168
 *     glGetError after geti GL_RENDER_MODE 1:                   0x0000
 *     geti GL_CURRENT_RASTER_POSITION: 0 0 0 1
 *     glGetError after geti GL_CURRENT_RASTER_POSITION 4:       0x0000
 *     geti GL_MAX_CLIP_PLANES: 8
 *     geti GL_MAX_PROJECTION_STACK_DEPTH: 32
 *     geti GL_MAX_MODELVIEW_STACK_DEPTH: 32
 *     geti GL_MAX_TEXTURE_STACK_DEPTH: 10
 *     geti GL_SUBPIXEL_BITS: 8
 *     get GL_POINT_SIZE_RANGE: 1 255
 *     get GL_POINT_SIZE_GRANULARITY: 0.1
 *     get GL_LINE_WIDTH_RANGE: 1 255
 *     get GL_LINE_WIDTH_GRANULARITY: 0.1
 *     geti GL_MAX_VIEWPORT_DIMS: 16384 16384
 *     glGetError after glPushMatrix:                            0x0000
 *     glGetError after glPushMatrix:                            0x0000
 *     geti GL_PROJECTION_STACK_DEPTH: 5
 *     glGetError after glClipPlane GL_0x3006 1 0 0 0:           0x0000
 *     pixel (0, 0): 0 0 0 0
 *     glGetError: 0x0000
 *   swgl:
 *     glGetError after glEnd:                                   0x0502
 *     glGetError after glEnd:                                   0x0502
 *     glGetError after glEnd:                                   0x0502
 *     glGetError after glEnd:                                   0x0502
 *     get GL_DEPTH_RANGE: 0 1
 *     glGetError after glEnd:                                   0x0502
 *     isenabled GL_DEPTH_TEST: 0
 *     glGetError after glEnd:                                   0x0502
 *     glGetError after glEnd:                                   0x0502
 *     isenabled GL_DEPTH_TEST: 0
 *     glGetError after glEnd:                                   0x0502
 *     get GL_CURRENT_COLOR: -12345 -12345 -12345 -12345
 *     glGetError after glEnd:                                   0x0502
 *     glGetError after glViewport 0 0 0 0:                      0x0000
 *     geti GL_VIEWPORT: 0 0 0 0
 *     glGetError after glScissor 1 2 -3 4:                      0x0501
 *     geti GL_SCISSOR_BOX: 0 0 16 16
 *     glGetError after glLineWidth 0.3:                         0x0000
 *     get GL_LINE_WIDTH: 0.3
 *     glGetError after glPointSize 0.1:                         0x0000
 *     get GL_POINT_SIZE: 0.1
 *     get GL_POINT_SIZE: 1.7
 *     geti GL_POINT_SIZE: 2
 *     get GL_CURRENT_COLOR: 1 0.5 -0.5 -1
 *     geti GL_CURRENT_COLOR: 2147483647 1073741824 -1073741824 -2147483648
 *     geti GL_CURRENT_COLOR: 536870912 1610612735 2147483647 -2147483648
 *     geti GL_CURRENT_NORMAL: 1073741824 -2147483648 2147483647
 *     geti GL_DEPTH_RANGE: 536870912 1610612735
 *     geti GL_DEPTH_CLEAR_VALUE: 1073741824
 *     geti GL_COLOR_CLEAR_VALUE: 1073741824 536870912 2147483647 0
 *     getb GL_DEPTH_WRITEMASK: 1
 *     geti GL_DEPTH_WRITEMASK: 1
 *     getb GL_COLOR_WRITEMASK: 1 0 1 1
 *     getb GL_EDGE_FLAG: 1
 *     geti GL_MODELVIEW_MATRIX: 2 0 0 0 0 1 0 0 0 0 3 0 2 -3 0 1
 *     geti GL_RENDER_MODE: -12345
 *     glGetError after geti GL_RENDER_MODE 1:                   0x0500
 *     geti GL_CURRENT_RASTER_POSITION: -12345 -12345 -12345 -12345
 *     glGetError after geti GL_CURRENT_RASTER_POSITION 4:       0x0500
 *     geti GL_MAX_CLIP_PLANES: 6
 *     geti GL_MAX_PROJECTION_STACK_DEPTH: 4
 *     geti GL_MAX_MODELVIEW_STACK_DEPTH: 32
 *     geti GL_MAX_TEXTURE_STACK_DEPTH: 10
 *     geti GL_SUBPIXEL_BITS: 8
 *     get GL_POINT_SIZE_RANGE: 1 64
 *     get GL_POINT_SIZE_GRANULARITY: 1
 *     get GL_LINE_WIDTH_RANGE: 1 64
 *     get GL_LINE_WIDTH_GRANULARITY: 1
 *     geti GL_MAX_VIEWPORT_DIMS: 16384 16384
 *     glGetError after glPushMatrix:                            0x0000
 *     glGetError after glPushMatrix:                            0x0503
 *     geti GL_PROJECTION_STACK_DEPTH: 4
 *     glGetError after glClipPlane GL_0x3006 1 0 0 0:           0x0500
 *     pixel (0, 0): 0 0 0 0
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
    static const int probe[][2] = { { 0, 0 } };
    const int w = 16, h = 16;
    unsigned char *buf = malloc((size_t)w * h * 4), *px = malloc((size_t)w * h * 4);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    GLUquadric *q;
    unsigned i;
    if (!ctx || !buf || !px || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, w, h)) return 2;
    q = gluNewQuadric();
    (void)q;
    glViewport(0, 0, w, h);
    glBegin(GL_POINTS);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnd();
    printf("glGetError after glEnd:                                   0x%04x\n", glGetError());
    glBegin(GL_POINTS);
    glRectf(0, 0, 1, 1);
    glEnd();
    printf("glGetError after glEnd:                                   0x%04x\n", glGetError());
    glBegin(GL_POINTS);
    glPushMatrix();
    glEnd();
    printf("glGetError after glEnd:                                   0x%04x\n", glGetError());
    glBegin(GL_POINTS);
    glDepthRange(0, 0.5);
    glEnd();
    printf("glGetError after glEnd:                                   0x%04x\n", glGetError());
    { GLfloat v[32]; int k; for (k = 0; k < 32; k++) v[k] = (GLfloat)-12345; glGetFloatv(GL_DEPTH_RANGE, v); printf("get GL_DEPTH_RANGE:"); for (k = 0; k < 2; k++) printf(" %g", (double)v[k]); printf("\n"); }
    glBegin(GL_POINTS);
    glEnable(GL_DEPTH_TEST);
    glEnd();
    printf("glGetError after glEnd:                                   0x%04x\n", glGetError());
    printf("isenabled GL_DEPTH_TEST: %d\n", glIsEnabled(GL_DEPTH_TEST));
    glBegin(GL_POINTS);
    glLoadIdentity();
    glEnd();
    printf("glGetError after glEnd:                                   0x%04x\n", glGetError());
    glBegin(GL_POINTS);
    glEnd();
    glEnd();
    printf("glGetError after glEnd:                                   0x%04x\n", glGetError());
    glBegin(GL_POINTS);
    printf("isenabled GL_DEPTH_TEST: %d\n", glIsEnabled(GL_DEPTH_TEST));
    glEnd();
    printf("glGetError after glEnd:                                   0x%04x\n", glGetError());
    glBegin(GL_POINTS);
    glColor3f(1, 0, 0);
    { GLfloat v[32]; int k; for (k = 0; k < 32; k++) v[k] = (GLfloat)-12345; glGetFloatv(GL_CURRENT_COLOR, v); printf("get GL_CURRENT_COLOR:"); for (k = 0; k < 4; k++) printf(" %g", (double)v[k]); printf("\n"); }
    glEnd();
    printf("glGetError after glEnd:                                   0x%04x\n", glGetError());
    glViewport(0, 0, 0, 0);
    printf("glGetError after glViewport 0 0 0 0:                      0x%04x\n", glGetError());
    { GLint v[32]; int k; for (k = 0; k < 32; k++) v[k] = (GLint)-12345; glGetIntegerv(GL_VIEWPORT, v); printf("geti GL_VIEWPORT:"); for (k = 0; k < 4; k++) printf(" %d", (int)v[k]); printf("\n"); }
    glScissor(1, 2, -3, 4);
    printf("glGetError after glScissor 1 2 -3 4:                      0x%04x\n", glGetError());
    { GLint v[32]; int k; for (k = 0; k < 32; k++) v[k] = (GLint)-12345; glGetIntegerv(GL_SCISSOR_BOX, v); printf("geti GL_SCISSOR_BOX:"); for (k = 0; k < 4; k++) printf(" %d", (int)v[k]); printf("\n"); }
    glLineWidth(0.3);
    printf("glGetError after glLineWidth 0.3:                         0x%04x\n", glGetError());
    { GLfloat v[32]; int k; for (k = 0; k < 32; k++) v[k] = (GLfloat)-12345; glGetFloatv(GL_LINE_WIDTH, v); printf("get GL_LINE_WIDTH:"); for (k = 0; k < 1; k++) printf(" %g", (double)v[k]); printf("\n"); }
    glPointSize(0.1);
    printf("glGetError after glPointSize 0.1:                         0x%04x\n", glGetError());
    { GLfloat v[32]; int k; for (k = 0; k < 32; k++) v[k] = (GLfloat)-12345; glGetFloatv(GL_POINT_SIZE, v); printf("get GL_POINT_SIZE:"); for (k = 0; k < 1; k++) printf(" %g", (double)v[k]); printf("\n"); }
    glPointSize(1.7);
    { GLfloat v[32]; int k; for (k = 0; k < 32; k++) v[k] = (GLfloat)-12345; glGetFloatv(GL_POINT_SIZE, v); printf("get GL_POINT_SIZE:"); for (k = 0; k < 1; k++) printf(" %g", (double)v[k]); printf("\n"); }
    { GLint v[32]; int k; for (k = 0; k < 32; k++) v[k] = (GLint)-12345; glGetIntegerv(GL_POINT_SIZE, v); printf("geti GL_POINT_SIZE:"); for (k = 0; k < 1; k++) printf(" %d", (int)v[k]); printf("\n"); }
    glColor4f(1, 0.5, -0.5, -1);
    { GLfloat v[32]; int k; for (k = 0; k < 32; k++) v[k] = (GLfloat)-12345; glGetFloatv(GL_CURRENT_COLOR, v); printf("get GL_CURRENT_COLOR:"); for (k = 0; k < 4; k++) printf(" %g", (double)v[k]); printf("\n"); }
    { GLint v[32]; int k; for (k = 0; k < 32; k++) v[k] = (GLint)-12345; glGetIntegerv(GL_CURRENT_COLOR, v); printf("geti GL_CURRENT_COLOR:"); for (k = 0; k < 4; k++) printf(" %d", (int)v[k]); printf("\n"); }
    glColor4f(0.25, 0.75, 2, -2);
    { GLint v[32]; int k; for (k = 0; k < 32; k++) v[k] = (GLint)-12345; glGetIntegerv(GL_CURRENT_COLOR, v); printf("geti GL_CURRENT_COLOR:"); for (k = 0; k < 4; k++) printf(" %d", (int)v[k]); printf("\n"); }
    glNormal3f(0.5, -1, 1);
    { GLint v[32]; int k; for (k = 0; k < 32; k++) v[k] = (GLint)-12345; glGetIntegerv(GL_CURRENT_NORMAL, v); printf("geti GL_CURRENT_NORMAL:"); for (k = 0; k < 3; k++) printf(" %d", (int)v[k]); printf("\n"); }
    glDepthRange(0.25, 0.75);
    { GLint v[32]; int k; for (k = 0; k < 32; k++) v[k] = (GLint)-12345; glGetIntegerv(GL_DEPTH_RANGE, v); printf("geti GL_DEPTH_RANGE:"); for (k = 0; k < 2; k++) printf(" %d", (int)v[k]); printf("\n"); }
    glClearDepth(0.5);
    { GLint v[32]; int k; for (k = 0; k < 32; k++) v[k] = (GLint)-12345; glGetIntegerv(GL_DEPTH_CLEAR_VALUE, v); printf("geti GL_DEPTH_CLEAR_VALUE:"); for (k = 0; k < 1; k++) printf(" %d", (int)v[k]); printf("\n"); }
    glClearColor(0.5, 0.25, 1, 0);
    { GLint v[32]; int k; for (k = 0; k < 32; k++) v[k] = (GLint)-12345; glGetIntegerv(GL_COLOR_CLEAR_VALUE, v); printf("geti GL_COLOR_CLEAR_VALUE:"); for (k = 0; k < 4; k++) printf(" %d", (int)v[k]); printf("\n"); }
    glDepthMask(2);
    { GLboolean v[32]; int k; for (k = 0; k < 32; k++) v[k] = (GLboolean)-12345; glGetBooleanv(GL_DEPTH_WRITEMASK, v); printf("getb GL_DEPTH_WRITEMASK:"); for (k = 0; k < 1; k++) printf(" %d", (int)v[k]); printf("\n"); }
    { GLint v[32]; int k; for (k = 0; k < 32; k++) v[k] = (GLint)-12345; glGetIntegerv(GL_DEPTH_WRITEMASK, v); printf("geti GL_DEPTH_WRITEMASK:"); for (k = 0; k < 1; k++) printf(" %d", (int)v[k]); printf("\n"); }
    glColorMask(2, 0, 1, 3);
    { GLboolean v[32]; int k; for (k = 0; k < 32; k++) v[k] = (GLboolean)-12345; glGetBooleanv(GL_COLOR_WRITEMASK, v); printf("getb GL_COLOR_WRITEMASK:"); for (k = 0; k < 4; k++) printf(" %d", (int)v[k]); printf("\n"); }
    glEdgeFlag(5);
    { GLboolean v[32]; int k; for (k = 0; k < 32; k++) v[k] = (GLboolean)-12345; glGetBooleanv(GL_EDGE_FLAG, v); printf("getb GL_EDGE_FLAG:"); for (k = 0; k < 1; k++) printf(" %d", (int)v[k]); printf("\n"); }
    glLoadIdentity();
    glTranslatef(1.5, -2.5, 0.49);
    glScalef(2, 0.5, 3);
    { GLint v[32]; int k; for (k = 0; k < 32; k++) v[k] = (GLint)-12345; glGetIntegerv(GL_MODELVIEW_MATRIX, v); printf("geti GL_MODELVIEW_MATRIX:"); for (k = 0; k < 16; k++) printf(" %d", (int)v[k]); printf("\n"); }
    { GLint v[32]; int k; for (k = 0; k < 32; k++) v[k] = (GLint)-12345; glGetIntegerv(GL_RENDER_MODE, v); printf("geti GL_RENDER_MODE:"); for (k = 0; k < 1; k++) printf(" %d", (int)v[k]); printf("\n"); }
    printf("glGetError after geti GL_RENDER_MODE 1:                   0x%04x\n", glGetError());
    { GLint v[32]; int k; for (k = 0; k < 32; k++) v[k] = (GLint)-12345; glGetIntegerv(GL_CURRENT_RASTER_POSITION, v); printf("geti GL_CURRENT_RASTER_POSITION:"); for (k = 0; k < 4; k++) printf(" %d", (int)v[k]); printf("\n"); }
    printf("glGetError after geti GL_CURRENT_RASTER_POSITION 4:       0x%04x\n", glGetError());
    { GLint v[32]; int k; for (k = 0; k < 32; k++) v[k] = (GLint)-12345; glGetIntegerv(GL_MAX_CLIP_PLANES, v); printf("geti GL_MAX_CLIP_PLANES:"); for (k = 0; k < 1; k++) printf(" %d", (int)v[k]); printf("\n"); }
    { GLint v[32]; int k; for (k = 0; k < 32; k++) v[k] = (GLint)-12345; glGetIntegerv(GL_MAX_PROJECTION_STACK_DEPTH, v); printf("geti GL_MAX_PROJECTION_STACK_DEPTH:"); for (k = 0; k < 1; k++) printf(" %d", (int)v[k]); printf("\n"); }
    { GLint v[32]; int k; for (k = 0; k < 32; k++) v[k] = (GLint)-12345; glGetIntegerv(GL_MAX_MODELVIEW_STACK_DEPTH, v); printf("geti GL_MAX_MODELVIEW_STACK_DEPTH:"); for (k = 0; k < 1; k++) printf(" %d", (int)v[k]); printf("\n"); }
    { GLint v[32]; int k; for (k = 0; k < 32; k++) v[k] = (GLint)-12345; glGetIntegerv(GL_MAX_TEXTURE_STACK_DEPTH, v); printf("geti GL_MAX_TEXTURE_STACK_DEPTH:"); for (k = 0; k < 1; k++) printf(" %d", (int)v[k]); printf("\n"); }
    { GLint v[32]; int k; for (k = 0; k < 32; k++) v[k] = (GLint)-12345; glGetIntegerv(GL_SUBPIXEL_BITS, v); printf("geti GL_SUBPIXEL_BITS:"); for (k = 0; k < 1; k++) printf(" %d", (int)v[k]); printf("\n"); }
    { GLfloat v[32]; int k; for (k = 0; k < 32; k++) v[k] = (GLfloat)-12345; glGetFloatv(GL_POINT_SIZE_RANGE, v); printf("get GL_POINT_SIZE_RANGE:"); for (k = 0; k < 2; k++) printf(" %g", (double)v[k]); printf("\n"); }
    { GLfloat v[32]; int k; for (k = 0; k < 32; k++) v[k] = (GLfloat)-12345; glGetFloatv(GL_POINT_SIZE_GRANULARITY, v); printf("get GL_POINT_SIZE_GRANULARITY:"); for (k = 0; k < 1; k++) printf(" %g", (double)v[k]); printf("\n"); }
    { GLfloat v[32]; int k; for (k = 0; k < 32; k++) v[k] = (GLfloat)-12345; glGetFloatv(GL_LINE_WIDTH_RANGE, v); printf("get GL_LINE_WIDTH_RANGE:"); for (k = 0; k < 2; k++) printf(" %g", (double)v[k]); printf("\n"); }
    { GLfloat v[32]; int k; for (k = 0; k < 32; k++) v[k] = (GLfloat)-12345; glGetFloatv(GL_LINE_WIDTH_GRANULARITY, v); printf("get GL_LINE_WIDTH_GRANULARITY:"); for (k = 0; k < 1; k++) printf(" %g", (double)v[k]); printf("\n"); }
    { GLint v[32]; int k; for (k = 0; k < 32; k++) v[k] = (GLint)-12345; glGetIntegerv(GL_MAX_VIEWPORT_DIMS, v); printf("geti GL_MAX_VIEWPORT_DIMS:"); for (k = 0; k < 2; k++) printf(" %d", (int)v[k]); printf("\n"); }
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glPushMatrix();
    glPushMatrix();
    printf("glGetError after glPushMatrix:                            0x%04x\n", glGetError());
    glPushMatrix();
    printf("glGetError after glPushMatrix:                            0x%04x\n", glGetError());
    { GLint v[32]; int k; for (k = 0; k < 32; k++) v[k] = (GLint)-12345; glGetIntegerv(GL_PROJECTION_STACK_DEPTH, v); printf("geti GL_PROJECTION_STACK_DEPTH:"); for (k = 0; k < 1; k++) printf(" %d", (int)v[k]); printf("\n"); }
    { GLdouble eq[4] = { 1, 0, 0, 0 }; glClipPlane(0x3006, eq); }
    printf("glGetError after glClipPlane GL_0x3006 1 0 0 0:           0x%04x\n", glGetError());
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
