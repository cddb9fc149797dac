/* glTexImage2D with every internal format class (base, sized, legacy 1-4)
 * and every external format x type pair of GL 1.5 (colour formats; the
 * plain and packed types), read back with glGetTexImage as RGBA/UNSIGNED_BYTE
 * and RGBA/FLOAT (RGBA16 also as UNSIGNED_SHORT), with the errors of illegal
 * pairs and glGetTexLevelParameteriv of the internal format and the
 * component sizes. A 4x2 image whose logical values avoid rounding ties is
 * converted into each type as the spec's table 2.9 inverse (round(v * max));
 * signed types get one negative component, FLOAT one above 1 and one below 0.
 *
 *   A  every internal format x every external format, UNSIGNED_BYTE
 *   B  internal format RGBA8 x every legal format/type pair
 *   C  every internal format x sources that show the stored precision
 *      (RGBA/FLOAT, RGBA/UNSIGNED_SHORT, 3_3_2, 4_4_4_4, 5_5_5_1,
 *      2_10_10_10_REV), read back as FLOAT
 *   D  the errors of the illegal format/type pairs
 *   E  glGetTexLevelParameteriv per internal format
 * Only what Mesa's softpipe and llvmpipe agree on is logged. */
#include "common.h"

#ifndef GL_UNSIGNED_BYTE_3_3_2
#include <GL/glext.h>
#endif

#define W 4
#define H 2
#define N (W * H)

struct named { GLenum e; const char *n; };
#define E(x) { x, #x }

static const struct named internals[] = {
    E(GL_RGB), E(GL_RGBA), E(GL_ALPHA), E(GL_LUMINANCE), E(GL_LUMINANCE_ALPHA), E(GL_INTENSITY),
    E(GL_RGB8), E(GL_RGBA8), E(GL_RGB5_A1), E(GL_RGBA4), E(GL_R3_G3_B2), E(GL_LUMINANCE8),
    E(GL_ALPHA8), E(GL_INTENSITY8), E(GL_RGBA16), { 1, "1" }, { 2, "2" }, { 3, "3" }, { 4, "4" },
};
static const struct named formats[] = {
    E(GL_RGB), E(GL_RGBA), E(GL_BGR), E(GL_BGRA), E(GL_RED), E(GL_GREEN), E(GL_BLUE), E(GL_ALPHA),
    E(GL_LUMINANCE), E(GL_LUMINANCE_ALPHA),
};
static const struct named types[] = {
    E(GL_UNSIGNED_BYTE), E(GL_BYTE), E(GL_UNSIGNED_SHORT), E(GL_SHORT), E(GL_UNSIGNED_INT), E(GL_INT),
    E(GL_FLOAT), E(GL_UNSIGNED_BYTE_3_3_2), E(GL_UNSIGNED_BYTE_2_3_3_REV), E(GL_UNSIGNED_SHORT_5_6_5),
    E(GL_UNSIGNED_SHORT_5_6_5_REV), E(GL_UNSIGNED_SHORT_4_4_4_4), E(GL_UNSIGNED_SHORT_4_4_4_4_REV),
    E(GL_UNSIGNED_SHORT_5_5_5_1), E(GL_UNSIGNED_SHORT_1_5_5_5_REV), E(GL_UNSIGNED_INT_8_8_8_8),
    E(GL_UNSIGNED_INT_8_8_8_8_REV), E(GL_UNSIGNED_INT_10_10_10_2), E(GL_UNSIGNED_INT_2_10_10_10_REV),
};
#define COUNT(a) ((int)(sizeof a / sizeof *a))

/* Components of a format. */
static int ncomp(GLenum f)
{
    switch (f) {
    case GL_RGB: case GL_BGR: return 3;
    case GL_RGBA: case GL_BGRA: return 4;
    case GL_LUMINANCE_ALPHA: return 2;
    default: return 1;
    }
}

/* Packed types: bytes, field widths from the most significant bit, reversed order. */
struct packed { GLenum t; int size, n, bits[4], rev; };
static const struct packed packs[] = {
    { GL_UNSIGNED_BYTE_3_3_2, 1, 3, { 3, 3, 2 }, 0 },
    { GL_UNSIGNED_BYTE_2_3_3_REV, 1, 3, { 2, 3, 3 }, 1 },
    { GL_UNSIGNED_SHORT_5_6_5, 2, 3, { 5, 6, 5 }, 0 },
    { GL_UNSIGNED_SHORT_5_6_5_REV, 2, 3, { 5, 6, 5 }, 1 },
    { GL_UNSIGNED_SHORT_4_4_4_4, 2, 4, { 4, 4, 4, 4 }, 0 },
    { GL_UNSIGNED_SHORT_4_4_4_4_REV, 2, 4, { 4, 4, 4, 4 }, 1 },
    { GL_UNSIGNED_SHORT_5_5_5_1, 2, 4, { 5, 5, 5, 1 }, 0 },
    { GL_UNSIGNED_SHORT_1_5_5_5_REV, 2, 4, { 1, 5, 5, 5 }, 1 },
    { GL_UNSIGNED_INT_8_8_8_8, 4, 4, { 8, 8, 8, 8 }, 0 },
    { GL_UNSIGNED_INT_8_8_8_8_REV, 4, 4, { 8, 8, 8, 8 }, 1 },
    { GL_UNSIGNED_INT_10_10_10_2, 4, 4, { 10, 10, 10, 2 }, 0 },
    { GL_UNSIGNED_INT_2_10_10_10_REV, 4, 4, { 2, 10, 10, 10 }, 1 },
};

static const struct packed *packed_of(GLenum t)
{
    int i;
    for (i = 0; i < COUNT(packs); i++)
        if (packs[i].t == t)
            return &packs[i];
    return NULL;
}

static int legal(GLenum f, GLenum t)
{
    const struct packed *p = packed_of(t);
    if (!p)
        return 1;
    return p->n == 3 ? f == GL_RGB : (f == GL_RGBA || f == GL_BGRA);
}

/* The logical value of component c of pixel p: spread over [0, 1], with 0
 * and 1 present, one negative value for the signed types and, for FLOAT,
 * one value above 1 and one below 0. */
static double value(int p, int c, GLenum t)
{
    static const double v[N][4] = {
        { 0.0, 1.0, 0.5, 1.0 },      { 0.13, 0.29, 0.71, 0.87 },
        { 0.93, 0.41, 0.07, 0.33 },  { 0.61, 0.77, 0.23, 0.05 },
        { 0.37, 0.09, 0.83, 0.59 },  { 0.19, 0.67, 0.47, 0.97 },
        { 0.79, 0.53, 0.31, 0.17 },  { 0.43, 0.89, 0.63, 0.71 },
    };
    if (p == 6 && c == 0 && (t == GL_BYTE || t == GL_SHORT || t == GL_INT))
        return -0.6;
    if (p == 6 && c == 0 && t == GL_FLOAT)
        return 1.5;
    if (p == 7 && c == 1 && t == GL_FLOAT)
        return -0.25;
    return v[p][c];
}

static double clampd(double v, double lo, double hi)
{
    return v < lo ? lo : v > hi ? hi : v;
}

/* Fills `buf` with the 4x2 image in format f and type t; returns its size. */
static size_t make_image(GLenum f, GLenum t, unsigned char *buf)
{
    int n = ncomp(f), p, c;
    const struct packed *pk = packed_of(t);
    size_t off = 0;
    for (p = 0; p < N; p++) {
        if (pk) {
            unsigned long w = 0;
            int shift = 0, i;
            for (i = 0; i < pk->n; i++)
                shift += pk->bits[i];
            for (i = 0; i < pk->n; i++) {
                int comp = pk->rev ? pk->n - 1 - i : i;
                unsigned long max = (1ul << pk->bits[i]) - 1;
                shift -= pk->bits[i];
                w |= (unsigned long)lround(clampd(value(p, comp, t), 0, 1) * max) << shift;
            }
            if (pk->size == 1) { GLubyte x = (GLubyte)w; memcpy(buf + off, &x, 1); }
            else if (pk->size == 2) { GLushort x = (GLushort)w; memcpy(buf + off, &x, 2); }
            else { GLuint x = (GLuint)w; memcpy(buf + off, &x, 4); }
            off += pk->size;
            continue;
        }
        for (c = 0; c < n; c++) {
            double v = value(p, c, t);
            switch (t) {
            case GL_UNSIGNED_BYTE: { GLubyte x = (GLubyte)lround(clampd(v, 0, 1) * 255); memcpy(buf + off, &x, 1); off += 1; break; }
            case GL_BYTE: { GLbyte x = (GLbyte)lround(clampd(v, -1, 1) * 127); memcpy(buf + off, &x, 1); off += 1; break; }
            case GL_UNSIGNED_SHORT: { GLushort x = (GLushort)lround(clampd(v, 0, 1) * 65535); memcpy(buf + off, &x, 2); off += 2; break; }
            case GL_SHORT: { GLshort x = (GLshort)lround(clampd(v, -1, 1) * 32767); memcpy(buf + off, &x, 2); off += 2; break; }
            case GL_UNSIGNED_INT: { GLuint x = (GLuint)llround(clampd(v, 0, 1) * 4294967295.0); memcpy(buf + off, &x, 4); off += 4; break; }
            case GL_INT: { GLint x = (GLint)llround(clampd(v, -1, 1) * 2147483647.0); memcpy(buf + off, &x, 4); off += 4; break; }
            default: { GLfloat x = (GLfloat)v; memcpy(buf + off, &x, 4); off += 4; break; }
            }
        }
    }
    return off;
}

static unsigned char img[N * 16];

/* Uploads the image; logs the error; returns whether it was accepted. */
static int upload(const char *label, GLint internal, GLenum f, GLenum t)
{
    GLenum e;
    memset(img, 0, sizeof img);
    make_image(f, t, img);
    glTexImage2D(GL_TEXTURE_2D, 0, internal, W, H, 0, f, t, img);
    e = glGetError();
    log_printf("%s: %s", label, gl_error_name(e));
    return e == GL_NO_ERROR;
}

static void read_ubyte(void)
{
    GLubyte out[N * 4];
    int i;
    memset(out, 0xee, sizeof out);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    log_printf(" ub");
    for (i = 0; i < N * 4; i++)
        log_printf(" %d", out[i]);
    log_printf(" (%s)", gl_error_name(glGetError()));
}

static void read_float(void)
{
    GLfloat out[N * 4];
    char tmp[32];
    int i;
    for (i = 0; i < N * 4; i++)
        out[i] = -7.0f;
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, out);
    log_printf(" f");
    for (i = 0; i < N * 4; i++)
        log_printf(" %s", fmt_float(tmp, sizeof tmp, out[i]));
    log_printf(" (%s)", gl_error_name(glGetError()));
}

static void read_ushort(void)
{
    GLushort out[N * 4];
    int i;
    memset(out, 0xee, sizeof out);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_SHORT, out);
    log_printf(" us");
    for (i = 0; i < N * 4; i++)
        log_printf(" %u", out[i]);
    log_printf(" (%s)", gl_error_name(glGetError()));
}

int main(int argc, char **argv)
{
    int i, f, t;
    char label[160];
    test_init(argc, argv, 8, 8);
    glBindTexture(GL_TEXTURE_2D, 1);

    log_printf("A: internal format x format, UNSIGNED_BYTE\n");
    for (i = 0; i < COUNT(internals); i++)
        for (f = 0; f < COUNT(formats); f++) {
            snprintf(label, sizeof label, "%s <- %s/GL_UNSIGNED_BYTE", internals[i].n, formats[f].n);
            if (upload(label, (GLint)internals[i].e, formats[f].e, GL_UNSIGNED_BYTE))
                read_ubyte();
            log_printf("\n");
        }

    log_printf("B: GL_RGBA8 x every legal format/type pair\n");
    for (f = 0; f < COUNT(formats); f++)
        for (t = 0; t < COUNT(types); t++) {
            if (!legal(formats[f].e, types[t].e))
                continue;
            snprintf(label, sizeof label, "GL_RGBA8 <- %s/%s", formats[f].n, types[t].n);
            if (upload(label, GL_RGBA8, formats[f].e, types[t].e))
                read_ubyte();
            log_printf("\n");
        }

    log_printf("C: stored precision, read back as FLOAT (RGBA16 also as UNSIGNED_SHORT)\n");
    {
        static const struct { GLenum f, t; const char *n; } srcs[] = {
            { GL_RGBA, GL_FLOAT, "GL_RGBA/GL_FLOAT" },
            { GL_RGBA, GL_UNSIGNED_SHORT, "GL_RGBA/GL_UNSIGNED_SHORT" },
            { GL_RGB, GL_UNSIGNED_BYTE_3_3_2, "GL_RGB/GL_UNSIGNED_BYTE_3_3_2" },
            { GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, "GL_RGBA/GL_UNSIGNED_SHORT_4_4_4_4" },
            { GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1, "GL_RGBA/GL_UNSIGNED_SHORT_5_5_5_1" },
            { GL_RGBA, GL_UNSIGNED_INT_2_10_10_10_REV, "GL_RGBA/GL_UNSIGNED_INT_2_10_10_10_REV" },
        };
        int s;
        for (i = 0; i < COUNT(internals); i++)
            for (s = 0; s < COUNT(srcs); s++) {
                snprintf(label, sizeof label, "%s <- %s", internals[i].n, srcs[s].n);
                if (upload(label, (GLint)internals[i].e, srcs[s].f, srcs[s].t)) {
                    read_float();
                    if (internals[i].e == GL_RGBA16)
                        read_ushort();
                }
                log_printf("\n");
            }
    }

    log_printf("D: illegal format/type pairs\n");
    for (f = 0; f < COUNT(formats); f++)
        for (t = 0; t < COUNT(types); t++) {
            if (legal(formats[f].e, types[t].e))
                continue;
            snprintf(label, sizeof label, "GL_RGBA8 <- %s/%s", formats[f].n, types[t].n);
            upload(label, GL_RGBA8, formats[f].e, types[t].e);
            log_printf("\n");
        }
    /* BITMAP is only for colour indices and stencil. */
    upload("GL_RGBA8 <- GL_RGBA/GL_BITMAP", GL_RGBA8, GL_RGBA, GL_BITMAP);
    log_printf("\n");

    log_printf("E: glGetTexLevelParameteriv\n");
    for (i = 0; i < COUNT(internals); i++) {
        static const struct named q[] = {
            E(GL_TEXTURE_INTERNAL_FORMAT), E(GL_TEXTURE_WIDTH), E(GL_TEXTURE_HEIGHT), E(GL_TEXTURE_BORDER),
            E(GL_TEXTURE_RED_SIZE), E(GL_TEXTURE_GREEN_SIZE), E(GL_TEXTURE_BLUE_SIZE), E(GL_TEXTURE_ALPHA_SIZE),
            E(GL_TEXTURE_LUMINANCE_SIZE), E(GL_TEXTURE_INTENSITY_SIZE),
        };
        int k;
        snprintf(label, sizeof label, "%s <- GL_RGBA/GL_UNSIGNED_BYTE", internals[i].n);
        upload(label, (GLint)internals[i].e, GL_RGBA, GL_UNSIGNED_BYTE);
        for (k = 0; k < COUNT(q); k++) {
            GLint v = -1;
            glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, q[k].e, &v);
            if (q[k].e == GL_TEXTURE_INTERNAL_FORMAT)
                log_printf(" %s 0x%04x", q[k].n, v);
            else
                log_printf(" %s %d", q[k].n, v);
        }
        log_printf(" (%s)\n", gl_error_name(glGetError()));
    }
    return test_finish();
}
