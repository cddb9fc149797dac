/* formats.h: shared by osmesa_formats.c and osmesa_formats_rgb.c. Renders
 * the same scene into OSMesa buffers of several formats, converts each
 * buffer to RGBA from its documented byte order, and tiles them left to
 * right into image.pam; the log says whether glReadPixels agrees with each
 * buffer.
 *
 * Mesa 22's gallium OSMesa (the reference) does not support OSMESA_BGR.
 * When BGR cannot be made current AND the renderer is Mesa's softpipe or
 * llvmpipe (detected from the OSMESA_RGB context rendered just before),
 * the BGR tile is emulated from an OSMESA_RGB rendering with the bytes
 * swapped, so that the reference holds what a BGR buffer must contain; any
 * other implementation must really support BGR. */
#ifndef SWGL_CAPI_FORMATS_H
#define SWGL_CAPI_FORMATS_H
#include "common.h"


#define TW 32
#define TH 32

static void scene(void)
{
    glViewport(0, 0, TW, TH);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, TW, 0, TH, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_DITHER);
    glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 0, 0); glRectf(2.3f, 2.3f, 10.7f, 14.6f);
    glColor3f(0, 1, 0); glRectf(11.3f, 2.3f, 19.7f, 14.6f);
    glColor3f(0, 0, 1); glRectf(20.3f, 2.3f, 29.7f, 14.6f);
    glColor4f(1, 1, 1, 0.4f); glRectf(2.3f, 17.3f, 10.7f, 29.6f);
    glBegin(GL_TRIANGLES);           /* white-yellow top-left to black corner */
    glColor3f(1, 1, 0); glVertex2f(12.37f, 17.21f);
    glColor3f(0, 0, 0); glVertex2f(29.63f, 18.13f);
    glColor3f(1, 0, 1); glVertex2f(21.11f, 30.43f);
    glEnd();
    glFinish();
}

/* Converts pixel i of a buffer in `format` to RGBA. */
static void to_rgba(GLenum format, const void *buf, int i, unsigned char *out)
{
    const unsigned char *b = (const unsigned char *)buf;
    switch (format) {
    case OSMESA_RGBA: memcpy(out, b + i * 4, 4); break;
    case OSMESA_BGRA:
        out[0] = b[i * 4 + 2]; out[1] = b[i * 4 + 1]; out[2] = b[i * 4 + 0]; out[3] = b[i * 4 + 3];
        break;
    case OSMESA_ARGB:
        out[0] = b[i * 4 + 1]; out[1] = b[i * 4 + 2]; out[2] = b[i * 4 + 3]; out[3] = b[i * 4 + 0];
        break;
    case OSMESA_RGB:
        out[0] = b[i * 3 + 0]; out[1] = b[i * 3 + 1]; out[2] = b[i * 3 + 2]; out[3] = 255;
        break;
    case OSMESA_BGR:
        out[0] = b[i * 3 + 2]; out[1] = b[i * 3 + 1]; out[2] = b[i * 3 + 0]; out[3] = 255;
        break;
    case OSMESA_RGB_565: {
        GLushort p = ((const GLushort *)buf)[i];
        int r = (p >> 11) & 31, g = (p >> 5) & 63, bl = p & 31;
        out[0] = (unsigned char)((r * 255 + 15) / 31);
        out[1] = (unsigned char)((g * 255 + 31) / 63);
        out[2] = (unsigned char)((bl * 255 + 15) / 31);
        out[3] = 255;
        break;
    }
    }
}

static const char *format_name(GLenum f)
{
    switch (f) {
    case OSMESA_RGBA: return "OSMESA_RGBA";
    case OSMESA_BGRA: return "OSMESA_BGRA";
    case OSMESA_ARGB: return "OSMESA_ARGB";
    case OSMESA_RGB: return "OSMESA_RGB";
    case OSMESA_BGR: return "OSMESA_BGR";
    case OSMESA_RGB_565: return "OSMESA_RGB_565";
    default: return "?";
    }
}

static int format_bpp(GLenum f)
{
    return f == OSMESA_RGB || f == OSMESA_BGR ? 3 : f == OSMESA_RGB_565 ? 2 : 4;
}

static int run_formats(int argc, char **argv, const GLenum *formats, int n)
{
    unsigned char *image = (unsigned char *)calloc((size_t)n * TW * TH, 4);
    int f, mesa = 0;
    if (argc > 1)
        g_outdir = argv[1];
    for (f = 0; f < n; f++) {
        OSMesaContext ctx = OSMesaCreateContextExt(formats[f], 24, 8, 0, NULL);
        GLenum type = formats[f] == OSMESA_RGB_565 ? GL_UNSIGNED_SHORT_5_6_5 : GL_UNSIGNED_BYTE;
        void *buf = calloc(TW * TH, format_bpp(formats[f]));
        unsigned char read[TW * TH * 4];
        GLint v = 0;
        int i, worst = 0, ox = f * TW, oy = 0, emulate = 0;
        if (!ctx || !OSMesaMakeCurrent(ctx, buf, type, TW, TH)) {
            if (formats[f] == OSMESA_BGR && mesa) {
                fprintf(stderr, "osmesa_formats: emulating OSMESA_BGR on Mesa\n");
                if (ctx)
                    OSMesaDestroyContext(ctx);
                ctx = OSMesaCreateContextExt(OSMESA_RGB, 24, 8, 0, NULL);
                if (!ctx || !OSMesaMakeCurrent(ctx, buf, type, TW, TH)) {
                    log_printf("%s: cannot create or make current\n", format_name(formats[f]));
                    continue;
                }
                emulate = 1;
            } else {
                log_printf("%s: cannot create or make current\n", format_name(formats[f]));
                continue;
            }
        }
        if (formats[f] == OSMESA_RGB) {
            const char *r = (const char *)glGetString(GL_RENDERER);
            mesa = r && (strstr(r, "softpipe") || strstr(r, "llvmpipe"));
        }
        OSMesaGetIntegerv(OSMESA_FORMAT, &v);
        log_printf("%s: OSMESA_FORMAT matches: %s\n", format_name(formats[f]),
                   emulate || v == (GLint)formats[f] ? "yes" : "no");
        scene();
        if (emulate) {
            unsigned char *b = (unsigned char *)buf, t;
            for (i = 0; i < TW * TH; i++) {
                t = b[i * 3];
                b[i * 3] = b[i * 3 + 2];
                b[i * 3 + 2] = t;
            }
        }
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(0, 0, TW, TH, GL_RGBA, GL_UNSIGNED_BYTE, read);
        for (i = 0; i < TW * TH; i++) {
            unsigned char px[4];
            int c;
            to_rgba(formats[f], buf, i, px);
            for (c = 0; c < 4; c++) {
                int d = abs(px[c] - read[i * 4 + c]);
                if (d > worst)
                    worst = d;
            }
            memcpy(image + (((oy + i / TW) * n * TW) + ox + i % TW) * 4, px, 4);
        }
        log_printf("%s: glReadPixels matches the buffer%s: %s\n", format_name(formats[f]),
                   formats[f] == OSMESA_RGB_565 ? " within 8 levels" : "",
                   worst <= (formats[f] == OSMESA_RGB_565 ? 8 : 0) ? "yes" : "no");
        log_error("GL error");
        glFinish();
        OSMesaDestroyContext(ctx);
        free(buf);
    }
    write_rgba_pam("image.pam", image, n * TW, TH);
    free(image);
    return test_finish();
}

#endif
