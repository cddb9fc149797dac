/*
 * glut_common.h: helpers of the GLUT C API tests (capi-tests/glut_*.c).
 *
 * A GLUT test starts with the marker comment "capi-test: glut". It is
 * compiled against swgl (-Iinclude -lswgl: GLUT is part of libswgl, run
 * headless) or, by gen-refs.sh, against freeglut and Mesa (-lglut -lGLU -lGL,
 * run under xvfb-run with Mesa's software renderer). It is run as `./X OUTDIR`
 * (glutInit removes only GLUT's own options) and writes OUTDIR/image.pam,
 * read back with glReadPixels from the window, and OUTDIR/log.txt, as the
 * other tests do (see common.h).
 */
#ifndef SWGL_CAPI_GLUT_COMMON_H
#define SWGL_CAPI_GLUT_COMMON_H

#include <GL/freeglut.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

static const char *g_outdir = ".";
static FILE *g_log = NULL;

static void glut_test_args(int argc, char **argv)
{
    if (argc > 1)
        g_outdir = argv[1];
}

static void log_printf(const char *fmt, ...)
{
    va_list ap;
    if (!g_log) {
        char path[4096];
        snprintf(path, sizeof path, "%s/log.txt", g_outdir);
        g_log = fopen(path, "w");
        if (!g_log) {
            fprintf(stderr, "capi test: cannot open log.txt\n");
            exit(2);
        }
    }
    va_start(ap, fmt);
    vfprintf(g_log, fmt, ap);
    va_end(ap);
    fflush(g_log);
}

/* Reads the current window (w x h) with glReadPixels and writes
 * OUTDIR/image.pam, top row first. */
static void write_window_image(int w, int h)
{
    char path[4096];
    unsigned char *px = malloc((size_t)w * h * 4);
    FILE *f;
    int y;
    if (!px)
        exit(2);
    glFinish();
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px);
    snprintf(path, sizeof path, "%s/image.pam", g_outdir);
    f = fopen(path, "wb");
    if (!f)
        exit(2);
    fprintf(f, "P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n", w, h);
    for (y = h - 1; y >= 0; y--)
        fwrite(px + (size_t)y * w * 4, 1, (size_t)w * 4, f);
    fclose(f);
    free(px);
}

/* The main of a one-window test: glutInit (then the output directory from
 * the remaining arguments), a window of w x h in `mode` titled `name`,
 * `display` as its display callback, glutMainLoop. The display callback
 * ends the program (exit(0)) after its checks. */
static int glut_test_main(int argc, char **argv, const char *name, int w, int h, unsigned int mode,
                          void (*display)(void))
{
    glutInit(&argc, argv);
    glut_test_args(argc, argv);
    glutInitDisplayMode(mode);
    glutInitWindowSize(w, h);
    glutCreateWindow(name);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}

#endif
