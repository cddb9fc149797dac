/*
 * repro_16: rendering is not flushed into the caller's buffer when
 * OSMesaMakeCurrent makes another context current.
 *
 * Context B draws into buffer c (clear to grey + a white triangle), then,
 * without glFinish, the program makes context A current and reads c
 * (case 1). Case 2 re-binds B itself to another buffer instead.
 * Expected (softpipe and llvmpipe agree):
 *   case 1: c (32,24) = 255 255 255 255, c (2,2) = 128 128 128 255
 *   case 2: c still all 0 (Mesa does not flush on re-binding the same
 *           context; the drawing lands in c at the later glFinish)
 * Actual (swgl): case 1: c is still all 0 (clear and triangle pending);
 * case 2 and the final glFinish agree with Mesa.
 *
 * GL itself only promises completed rendering after glFinish, but the
 * window-system binding calls (glXMakeCurrent, wglMakeCurrent) flush the
 * previous context, and Mesa's OSMesaMakeCurrent does too; programs that
 * render into several OSMesa buffers and read them after switching rely
 * on it. Found with tools/difftest/contexts.c (everything else there -
 * per-context state, alternating contexts, viewport kept on re-bind,
 * depth bits per context - matches). Possibly related to the new batching /
 * raster thread: when OSMesaMakeCurrent makes a different context current,
 * flush the previous context's pending work into its buffer first.
 *
 * Build: cc -Iinclude repro_16.c -Ltarget/release -lswgl -Wl,-rpath,$PWD/target/release -lm
 *    or: cc repro_16.c -lOSMesa -lGLU -lm
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

static void draw(void)
{
    glClearColor(0.5f, 0.5f, 0.5f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 1, 1);
    glBegin(GL_TRIANGLES);
    glVertex2f(-0.5f, -0.5f);
    glVertex2f(0.5f, -0.5f);
    glVertex2f(0, 0.5f);
    glEnd();
}

static void probe(const char *label, const unsigned char *c, int w)
{
    const unsigned char *p = c + (24 * w + 32) * 4, *q = c + (2 * w + 2) * 4;
    printf("%s: c (32,24) = %d %d %d %d, c (2,2) = %d %d %d %d\n", label, p[0], p[1], p[2], p[3], q[0], q[1], q[2], q[3]);
}

int main(void)
{
    const int w = 64, h = 48;
    unsigned char *a = calloc(w * h, 4), *c = calloc(w * h, 4), *d = calloc(w * h, 4);
    OSMesaContext ca = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    OSMesaContext cb = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!a || !c || !d || !ca || !cb) return 2;

    /* case 1: switch to another context */
    if (!OSMesaMakeCurrent(cb, c, GL_UNSIGNED_BYTE, w, h)) return 2;
    draw();
    if (!OSMesaMakeCurrent(ca, a, GL_UNSIGNED_BYTE, w, h)) return 2;
    probe("case 1 (other context made current)", c, w);

    /* case 2: same context, another buffer */
    if (!OSMesaMakeCurrent(cb, c, GL_UNSIGNED_BYTE, w, h)) return 2;
    glFinish();
    for (int i = 0; i < w * h * 4; i++) c[i] = 0;
    draw();
    if (!OSMesaMakeCurrent(cb, d, GL_UNSIGNED_BYTE, w, h)) return 2;
    probe("case 2 (context re-bound to another buffer)", c, w);

    if (!OSMesaMakeCurrent(cb, c, GL_UNSIGNED_BYTE, w, h)) return 2;
    glFinish();
    probe("after glFinish with c bound again", c, w);
    OSMesaDestroyContext(cb);
    OSMesaMakeCurrent(ca, a, GL_UNSIGNED_BYTE, w, h);
    glFinish();
    OSMesaDestroyContext(ca);
    free(a);
    free(c);
    free(d);
    return 0;
}
