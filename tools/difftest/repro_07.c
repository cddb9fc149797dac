/*
 * repro_07: glReadPixels(format GL_COLOR_INDEX) on an RGBA context gives
 * Status: swgl matches both Mesa drivers since commit b158d68 (verify.sh).
 * GL_INVALID_ENUM in swgl; Mesa (softpipe and llvmpipe) gives
 * GL_INVALID_OPERATION.
 *
 * Spec (GL 1.5 section 4.3.2, Reading Pixels): COLOR_INDEX is a valid
 * format for ReadPixels; reading it when the GL is in RGBA mode is
 * INVALID_OPERATION (the enum is legal, the operation is not).
 *
 * Found by capi-tests/readpixels_formats.c, which checks ~40 glReadPixels and
 * OSMesa cases (formats RED..BGRA, LUMINANCE(_ALPHA), types ubyte, byte,
 * ushort, short, uint, float, depth as float/uint/ushort, stencil, pack
 * alignment/row length/skips/swap bytes, regions partly outside the window,
 * errors, OSMesa Y_UP and a second MakeCurrent): this is the only
 * difference from Mesa apart from edge pixels/depth LSBs where softpipe and
 * llvmpipe disagree with each other too.
 *
 * Expected (Mesa): "glReadPixels(GL_COLOR_INDEX): 0x0502"
 * Actual (swgl):   "glReadPixels(GL_COLOR_INDEX): 0x0500"
 *
 * Build: cc -Iinclude repro_07.c -Ltarget/release -lswgl -Wl,-rpath,$PWD/target/release -lm
 *    or: cc repro_07.c -lOSMesa -lGLU -lm
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

int main(void)
{
    unsigned char *buf = malloc(8 * 8 * 4), out[64];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !buf || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 8, 8)) return 2;
    glClear(GL_COLOR_BUFFER_BIT);
    glReadPixels(0, 0, 1, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, out);
    printf("glReadPixels(GL_COLOR_INDEX): 0x%04x\n", glGetError());
    glFinish();
    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}
