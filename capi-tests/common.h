/*
 * common.h: helpers shared by the swgl C API tests (one .c file per test).
 *
 * Every test is one C program, compiled either against swgl
 * (cc -Iinclude X.c -lswgl) or against Mesa (cc X.c -lOSMesa -lGLU).
 * It is run as `./X OUTDIR` and writes into OUTDIR:
 *   image.pam  the framebuffer (RGBA, 8 bits, rows top to bottom), if the
 *              test renders an image;
 *   log.txt    a text log: queried values, error codes, and one line per
 *              frame saying whether glReadPixels and the OSMesa colour buffer
 *              agree.
 * The Rust harness (tests/capi.rs) compares them with capi-tests/ref/X.png
 * and capi-tests/ref/X.txt.
 *
 * Only OSMesa, GL 1.x and a few GLU calls are used.
 */
#ifndef SWGL_CAPI_COMMON_H
#define SWGL_CAPI_COMMON_H

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *g_outdir = ".";
static FILE *g_log = NULL;
static OSMesaContext g_ctx = NULL;
static unsigned char *g_buf = NULL;
static int g_w = 0, g_h = 0;

static void die(const char *msg)
{
    fprintf(stderr, "capi test: %s\n", msg);
    exit(2);
}

/* Append one formatted line (or part of one) to OUTDIR/log.txt. */
static void log_printf(const char *fmt, ...)
{
    va_list ap;
    if (!g_log) {
        char path[4096];
        snprintf(path, sizeof path, "%s/log.txt", g_outdir);
        g_log = fopen(path, "w");
        if (!g_log)
            die("cannot open log.txt");
    }
    va_start(ap, fmt);
    vfprintf(g_log, fmt, ap);
    va_end(ap);
    fflush(g_log);
}

/* A float for the log with 4 decimals; -0.0000 is printed as 0.0000 so
 * that a tiny negative rounding error does not change the text. The harness
 * also compares numeric tokens with a tolerance (see README.md). */
static const char *fmt_float(char *buf, size_t n, double v)
{
    if (fabs(v) < 0.00005)
        v = 0.0;
    snprintf(buf, n, "%.4f", v);
    return buf;
}

static void log_floats(const char *name, const GLfloat *v, int n)
{
    char tmp[64];
    int i;
    log_printf("%s:", name);
    for (i = 0; i < n; i++)
        log_printf(" %s", fmt_float(tmp, sizeof tmp, v[i]));
    log_printf("\n");
}

/* A 4x4 column-major matrix, logged row by row. */
static void log_matrix(const char *name, const GLfloat *m)
{
    char tmp[64];
    int r, c;
    log_printf("%s:\n", name);
    for (r = 0; r < 4; r++) {
        log_printf(" ");
        for (c = 0; c < 4; c++)
            log_printf(" %s", fmt_float(tmp, sizeof tmp, m[c * 4 + r]));
        log_printf("\n");
    }
}

static const char *gl_error_name(GLenum e)
{
    switch (e) {
    case GL_NO_ERROR: return "GL_NO_ERROR";
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "unknown error";
    }
}

/* Log the current GL error (one glGetError call) under a label. */
static void log_error(const char *label)
{
    log_printf("%s: %s\n", label, gl_error_name(glGetError()));
}

/* Start a test: read OUTDIR from argv[1], create an RGBA OSMesa context
 * with these depth, stencil and accumulation bits, of w x h over a
 * malloc'd buffer, make it current. The viewport is then the whole buffer. */
static void test_init_buffers(int argc, char **argv, int w, int h, int depth, int stencil, int accum)
{
    if (argc > 1)
        g_outdir = argv[1];
    g_w = w;
    g_h = h;
    g_ctx = OSMesaCreateContextExt(OSMESA_RGBA, depth, stencil, accum, NULL);
    if (!g_ctx)
        die("OSMesaCreateContextExt failed");
    g_buf = (unsigned char *)malloc((size_t)w * h * 4);
    if (!g_buf)
        die("out of memory");
    memset(g_buf, 0x5a, (size_t)w * h * 4);
    if (!OSMesaMakeCurrent(g_ctx, g_buf, GL_UNSIGNED_BYTE, w, h))
        die("OSMesaMakeCurrent failed");
    glViewport(0, 0, w, h);
}

/* test_init_buffers with 24-bit depth, 8-bit stencil, no accumulation buffer. */
static void test_init(int argc, char **argv, int w, int h)
{
    test_init_buffers(argc, argv, w, h, 24, 8, 0);
}

/* Projection = glOrtho(0, w, 0, h, -1, 1), modelview = identity: object
 * coordinates are window coordinates. */
static void ortho_pixels(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, (double)g_w, 0.0, (double)g_h, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* Write w x h RGBA pixels (rows bottom to top, as glReadPixels returns
 * them) to OUTDIR/<name> as a PAM file with rows top to bottom. */
static void write_rgba_pam(const char *name, const unsigned char *rgba, int w, int h)
{
    char path[4096];
    FILE *f;
    int y;
    snprintf(path, sizeof path, "%s/%s", g_outdir, name);
    f = fopen(path, "wb");
    if (!f)
        die("cannot write image");
    fprintf(f, "P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n", w, h);
    for (y = h - 1; y >= 0; y--)
        fwrite(rgba + (size_t)y * w * 4, 4, (size_t)w, f);
    fclose(f);
}

/* Read the current framebuffer with glReadPixels(RGBA, UNSIGNED_BYTE)
 * into a new malloc'd buffer (rows bottom to top). */
static unsigned char *read_rgba(int w, int h)
{
    unsigned char *px = (unsigned char *)malloc((size_t)w * h * 4);
    if (!px)
        die("out of memory");
    memset(px, 0, (size_t)w * h * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px);
    return px;
}

/* Finish the frame of the main context: glFinish, read it back with
 * glReadPixels, compare that exactly with the OSMesa buffer (both must hold
 * the same image), log the result and write OUTDIR/image.pam. */
static void finish_frame(void)
{
    unsigned char *px;
    size_t i, n = (size_t)g_w * g_h, diff = 0;
    GLenum err;
    glFinish();
    px = read_rgba(g_w, g_h);
    err = glGetError();
    for (i = 0; i < n; i++)
        if (memcmp(px + i * 4, g_buf + i * 4, 4) != 0)
            diff++;
    if (diff == 0)
        log_printf("frame: glReadPixels matches the OSMesa buffer\n");
    else
        log_printf("frame: %lu of %lu pixels differ between glReadPixels and the OSMesa buffer\n",
                   (unsigned long)diff, (unsigned long)n);
    if (err != GL_NO_ERROR)
        log_printf("frame: GL error pending at readback: %s\n", gl_error_name(err));
    write_rgba_pam("image.pam", px, g_w, g_h);
    free(px);
}

/* End the test: destroy the context, close the log. Returns the exit code. */
static int test_finish(void)
{
    /* Mesa 22's OSMesaDestroyContext crashes with unflushed rendering. */
    if (g_ctx) {
        glFinish();
        OSMesaDestroyContext(g_ctx);
    }
    g_ctx = NULL;
    free(g_buf);
    g_buf = NULL;
    if (!g_log)
        log_printf("done\n");
    fclose(g_log);
    g_log = NULL;
    return 0;
}

/* Sets a colour that is an affine function of the window position (x, y)
 * (in [0, g_w] x [0, g_h]). Interpolating it over any triangulation of a
 * quad or polygon gives the same result, so tests of GL_QUADS,
 * GL_QUAD_STRIP and GL_POLYGON do not depend on how the implementation
 * splits them into triangles (the spec leaves that open). */
static void affine_color(float x, float y)
{
    float u = x / (float)g_w, v = y / (float)g_h;
    glColor3f(0.1f + 0.8f * u, 0.9f - 0.8f * v, 0.2f + 0.3f * u + 0.3f * v);
}

static void affine_vertex(float x, float y)
{
    affine_color(x, y);
    glVertex2f(x, y);
}

/* Small drawing helpers (all in the current coordinates). */
static void quad2(float x0, float y0, float x1, float y1)
{
    glBegin(GL_QUADS);
    glVertex2f(x0, y0);
    glVertex2f(x1, y0);
    glVertex2f(x1, y1);
    glVertex2f(x0, y1);
    glEnd();
}

static void quad_z(float x0, float y0, float x1, float y1, float z)
{
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z);
    glVertex3f(x1, y0, z);
    glVertex3f(x1, y1, z);
    glVertex3f(x0, y1, z);
    glEnd();
}

#endif
