/* The OSMesa API (log only): OSMesaGetCurrentContext, OSMesaGetIntegerv,
 * OSMesaGetColorBuffer, OSMesaGetDepthBuffer, the default bottom-up row
 * order versus OSMesaPixelStore(OSMESA_Y_UP, 0), OSMESA_ROW_LENGTH with a
 * padded buffer, two contexts with their own buffers, and
 * OSMesaGetProcAddress. Pixel values are logged only where exact (0/255). */
#include "common.h"

#define W 24
#define H 16

static void yes(const char *what, int cond)
{
    log_printf("%s: %s\n", what, cond ? "yes" : "no");
}

/* Clear to blue, draw red over the bottom half (window y < H/2). */
static void scene(void)
{
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 0, 0);
    glRectf(-1.0f, -1.0f, W + 1.0f, H / 2.0f);
    glFinish();
}

static int is_px(const unsigned char *p, int r, int g, int b, int a)
{
    return p[0] == r && p[1] == g && p[2] == b && p[3] == a;
}

int main(int argc, char **argv)
{
    OSMesaContext ctx, ctx2;
    unsigned char *buf, *buf2, *padded;
    GLint v = -1, w = 0, h = 0, fmt = 0, bpv = 0;
    void *ptr = NULL;
    int i, ok;
    if (argc > 1)
        g_outdir = argv[1];

    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    yes("context created", ctx != NULL);
    yes("no current context before OSMesaMakeCurrent", OSMesaGetCurrentContext() == NULL);
    buf = (unsigned char *)calloc(W * H, 4);
    yes("OSMesaMakeCurrent succeeds", OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H) == GL_TRUE);
    yes("OSMesaGetCurrentContext is the context", OSMesaGetCurrentContext() == ctx);

    OSMesaGetIntegerv(OSMESA_WIDTH, &v);
    log_printf("OSMESA_WIDTH: %d\n", v);
    OSMesaGetIntegerv(OSMESA_HEIGHT, &v);
    log_printf("OSMESA_HEIGHT: %d\n", v);
    OSMesaGetIntegerv(OSMESA_FORMAT, &v);
    yes("OSMESA_FORMAT is OSMESA_RGBA", v == OSMESA_RGBA);
    OSMesaGetIntegerv(OSMESA_TYPE, &v);
    yes("OSMESA_TYPE is GL_UNSIGNED_BYTE", v == GL_UNSIGNED_BYTE);
    OSMesaGetIntegerv(OSMESA_Y_UP, &v);
    log_printf("OSMESA_Y_UP: %d\n", v);
    OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &v);
    yes("OSMESA_MAX_WIDTH at least 1024", v >= 1024);
    OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &v);
    yes("OSMESA_MAX_HEIGHT at least 1024", v >= 1024);
    {
        GLint vp[4];
        glGetIntegerv(GL_VIEWPORT, vp);
        log_printf("initial viewport: %d %d %d %d\n", vp[0], vp[1], vp[2], vp[3]);
    }

    ok = OSMesaGetColorBuffer(ctx, &w, &h, &fmt, &ptr);
    yes("OSMesaGetColorBuffer succeeds", ok == GL_TRUE);
    log_printf("color buffer: %d x %d, format is OSMESA_RGBA: %s, pointer is ours: %s\n", w, h,
               fmt == OSMESA_RGBA ? "yes" : "no", ptr == (void *)buf ? "yes" : "no");

    /* Default row order: the first row in memory is the bottom row. */
    scene();
    yes("Y_UP default: first row in memory is the bottom (red)", is_px(buf, 255, 0, 0, 255));
    yes("Y_UP default: last row in memory is the top (blue)", is_px(buf + (H - 1) * W * 4, 0, 0, 255, 255));

    /* Depth buffer: cleared to 1.0, then a quad at depth 0.25 on the left. */
    glEnable(GL_DEPTH_TEST);
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, 0, -1);
    glBegin(GL_QUADS);
    glVertex3f(-1.0f, -1.0f, 0.25f);
    glVertex3f(W / 2.0f, -1.0f, 0.25f);
    glVertex3f(W / 2.0f, H + 1.0f, 0.25f);
    glVertex3f(-1.0f, H + 1.0f, 0.25f);
    glEnd();
    glFinish();
    glDisable(GL_DEPTH_TEST);
    ptr = NULL;
    ok = OSMesaGetDepthBuffer(ctx, &w, &h, &bpv, &ptr);
    yes("OSMesaGetDepthBuffer succeeds", ok == GL_TRUE && ptr != NULL);
    log_printf("depth buffer: %d x %d, bytes per value 2 or 4: %s\n", w, h, (bpv == 2 || bpv == 4) ? "yes" : "no");
    if (ok && ptr && (bpv == 2 || bpv == 4)) {
        int row = H / 2;
        double left, right;
        if (bpv == 2) {
            const GLushort *d = (const GLushort *)ptr;
            left = d[row * W + 2];
            right = d[row * W + W - 3];
        } else {
            const GLuint *d = (const GLuint *)ptr;
            left = d[row * W + 2];
            right = d[row * W + W - 3];
        }
        yes("depth where the quad is < cleared depth", left < right);
        yes("depth where the quad is about 1/4 of the cleared depth",
            right > 0 && fabs(left / right - 0.25) < 0.01);
    }

    /* OSMESA_Y_UP = 0: the first row in memory is the top row. */
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    OSMesaGetIntegerv(OSMESA_Y_UP, &v);
    log_printf("OSMESA_Y_UP after OSMesaPixelStore(OSMESA_Y_UP, 0): %d\n", v);
    memset(buf, 0, W * H * 4);
    scene();
    yes("Y_UP 0: first row in memory is the top (blue)", is_px(buf, 0, 0, 255, 255));
    yes("Y_UP 0: last row in memory is the bottom (red)", is_px(buf + (H - 1) * W * 4, 255, 0, 0, 255));
    {
        unsigned char px[4] = {0, 0, 0, 0};
        glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
        yes("Y_UP 0: glReadPixels(0, 0) is still the bottom (red)", is_px(px, 255, 0, 0, 255));
    }
    OSMesaPixelStore(OSMESA_Y_UP, 1);

    /* OSMESA_ROW_LENGTH: rows W + 8 pixels apart; the padding is untouched. */
    padded = (unsigned char *)malloc((W + 8) * H * 4);
    memset(padded, 0x77, (W + 8) * H * 4);
    yes("OSMesaMakeCurrent with a new buffer succeeds",
        OSMesaMakeCurrent(ctx, padded, GL_UNSIGNED_BYTE, W, H) == GL_TRUE);
    OSMesaPixelStore(OSMESA_ROW_LENGTH, W + 8);
    OSMesaGetIntegerv(OSMESA_ROW_LENGTH, &v);
    log_printf("OSMESA_ROW_LENGTH: %d\n", v);
    scene();
    ok = 1;
    for (i = 0; i < H; i++) {
        const unsigned char *row = padded + i * (W + 8) * 4;
        int j;
        for (j = 0; j < W; j++)
            if (!is_px(row + j * 4, i < H / 2 ? 255 : 0, 0, i < H / 2 ? 0 : 255, 255))
                ok = 0;
        for (j = W * 4; j < (W + 8) * 4; j++)
            if (row[j] != 0x77)
                ok = 0;
    }
    yes("ROW_LENGTH W+8: every row at its stride, padding untouched", ok);
    OSMesaPixelStore(OSMESA_ROW_LENGTH, 0);

    /* A second context with its own buffer; switching back and forth. */
    ctx2 = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    buf2 = (unsigned char *)calloc(8 * 8, 4);
    yes("second context current", OSMesaMakeCurrent(ctx2, buf2, GL_UNSIGNED_BYTE, 8, 8) == GL_TRUE &&
                                      OSMesaGetCurrentContext() == ctx2);
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    OSMesaGetIntegerv(OSMESA_WIDTH, &v);
    log_printf("second context OSMESA_WIDTH: %d\n", v);
    yes("second buffer is green", is_px(buf2, 0, 255, 0, 255) && is_px(buf2 + 63 * 4, 0, 255, 0, 255));
    memset(buf, 0, W * H * 4);
    yes("back to the first context", OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H) == GL_TRUE &&
                                         OSMesaGetCurrentContext() == ctx);
    glGetIntegerv(GL_MATRIX_MODE, &v);
    yes("first context kept its state (matrix mode GL_MODELVIEW)", v == GL_MODELVIEW);
    {
        GLfloat c[4];
        glGetFloatv(GL_COLOR_CLEAR_VALUE, c);
        yes("first context kept its clear colour (blue)", c[0] == 0 && c[1] == 0 && c[2] == 1 && c[3] == 1);
    }
    scene();
    yes("first buffer drawn again", is_px(buf, 255, 0, 0, 255));
    yes("second buffer untouched", is_px(buf2, 0, 255, 0, 255));

    yes("OSMesaGetProcAddress(\"glBegin\") is not NULL", OSMesaGetProcAddress("glBegin") != NULL);
    yes("OSMesaGetProcAddress(\"OSMesaGetCurrentContext\") is not NULL",
        OSMesaGetProcAddress("OSMesaGetCurrentContext") != NULL);
    log_error("GL error");

    glFinish();
    OSMesaDestroyContext(ctx2);
    glFinish();
    OSMesaDestroyContext(ctx);
    free(buf);
    free(buf2);
    free(padded);
    return test_finish();
}
