/* glDrawPixels (§3.6.4, §4.3.1 of the 1.5 spec) into a 200x160 window with
 * depth 24 and stencil 8. Small procedural images (12x10, every pixel a
 * distinct colour and alpha) are drawn at raster positions x.37 / y.37 (no
 * ties of pixel centres against the rectangle edges):
 *   rows 1-2  every colour format / type pair: RGBA, RGB (odd width with
 *             UNPACK_ALIGNMENT 4 and 1), BGRA, BGR, LUMINANCE (alpha 1),
 *             LUMINANCE_ALPHA, ALPHA (RGB 0), RED, GREEN, BLUE (the others
 *             0, alpha 1) as UNSIGNED_BYTE; RGBA FLOAT, UNSIGNED_SHORT,
 *             4_4_4_4, 5_5_5_1, 2_10_10_10_REV, BYTE (signed, clamped);
 *             RGB 5_6_5, 3_3_2; BGRA 8_8_8_8_REV; the unpack modes
 *             ROW_LENGTH, SKIP_PIXELS, SKIP_ROWS and SWAP_BYTES (USHORT);
 *   row 3     glPixelZoom (2, 2), (3, 1.4), (-1, 1), (1, -1), (-2, -2),
 *             (0.6, 0.6). Mesa rounds the raster position to whole pixels
 *             before zooming, so the fractional zooms use positions x.06
 *             and zooms (1.4, 0.6) whose pixel edges fall on no pixel centre
 *             whether the raster position is rounded or not (0.5 and 1.5
 *             would put Mesa's edges on pixel centres);
 *   row 4     per-fragment operations on the image's fragments over
 *             background quads: blending, alpha test, depth test (raster z
 *             in front of / behind a quad), texturing (modulated by the
 *             texel of the raster texture coordinate, which here is also the
 *             current one: Mesa takes the current texture coordinate), fog
 *             (GL_FOG_COORDINATE source, fog coordinate 0 at the raster
 *             position: Mesa fogs DrawPixels fragments with coordinate 0
 *             whatever the raster distance), stencil test, colour mask,
 *             logic op;
 *   row 5     GL_DEPTH_COMPONENT images (FLOAT, UNSIGNED_SHORT, UNSIGNED_INT)
 *             drawn with DepthFunc ALWAYS and the colour mask off, revealed
 *             by a flat quad at z = 0.5069 with GL_LESS; a depth image drawn
 *             with the depth test disabled (the depth buffer is not
 *             written: the quad covers the whole cell); one with the colour
 *             mask on (the raster colour is written); GL_STENCIL_INDEX
 *             images revealed by GL_EQUAL quads, with a partial stencil
 *             write mask, and with stencil and depth tests GL_NEVER enabled
 *             (they do not apply: the image is written);
 *   row 6     glDrawPixels in a display list (pixels taken at compile time),
 *             an invalid raster position (nothing drawn), images partly
 *             outside the window on all four sides (glWindowPos, and a
 *             raster position moved out by glBitmap).
 * The log has which tests apply to depth and stencil images (stencil
 * images: only scissor, write mask and zoom; depth images: depth test,
 * depth mask, stencil test and operations), depth and stencil values read
 * back, the raster distance under a perspective projection, the zoom state, the
 * errors (negative size, bad format / type, 5_6_5 with RGBA, GL_BITMAP with
 * RGBA, inside glBegin/glEnd) and what a depth image drawn with the depth
 * test disabled does to the depth buffer. */
#define GL_GLEXT_PROTOTYPES
#include "common.h"
#include <GL/glext.h>

#define IW 12
#define IH 10

/* Logical colour of image pixel (i, j) in a w x h domain: distinct per pixel. */
static void logical(int i, int j, int w, int h, float c[4])
{
    c[0] = (i + 0.5f) / w;
    c[1] = (j + 0.5f) / h;
    c[2] = (((i * 3 + j * 5) % 16) + 0.5f) / 16.0f;
    c[3] = 0.27f + 0.1f * ((i + 2 * j) % 8);
}

static int ncomp(GLenum f)
{
    switch (f) {
    case GL_RGB: case GL_BGR: return 3;
    case GL_RGBA: case GL_BGRA: return 4;
    case GL_LUMINANCE_ALPHA: return 2;
    default: return 1;
    }
}

/* Components of format f taken from the logical RGBA colour c. */
static void components(GLenum f, const float c[4], float out[4])
{
    float l = 0.3f * c[0] + 0.3f * c[1] + 0.4f * c[2];
    switch (f) {
    case GL_RGBA: out[0] = c[0]; out[1] = c[1]; out[2] = c[2]; out[3] = c[3]; break;
    case GL_RGB: out[0] = c[0]; out[1] = c[1]; out[2] = c[2]; break;
    case GL_BGRA: out[0] = c[2]; out[1] = c[1]; out[2] = c[0]; out[3] = c[3]; break;
    case GL_BGR: out[0] = c[2]; out[1] = c[1]; out[2] = c[0]; break;
    case GL_LUMINANCE: out[0] = l; break;
    case GL_LUMINANCE_ALPHA: out[0] = l; out[1] = c[3]; break;
    case GL_ALPHA: out[0] = c[3]; break;
    case GL_RED: out[0] = c[0]; break;
    case GL_GREEN: out[0] = c[1]; break;
    case GL_BLUE: out[0] = c[2]; break;
    }
}

struct packed { GLenum t; int size, bits[4], rev; };
static const struct packed packs[] = {
    { GL_UNSIGNED_BYTE_3_3_2, 1, { 3, 3, 2 }, 0 },
    { GL_UNSIGNED_SHORT_5_6_5, 2, { 5, 6, 5 }, 0 },
    { GL_UNSIGNED_SHORT_4_4_4_4, 2, { 4, 4, 4, 4 }, 0 },
    { GL_UNSIGNED_SHORT_5_5_5_1, 2, { 5, 5, 5, 1 }, 0 },
    { GL_UNSIGNED_INT_8_8_8_8_REV, 4, { 8, 8, 8, 8 }, 1 },
    { GL_UNSIGNED_INT_2_10_10_10_REV, 4, { 10, 10, 10, 2 }, 1 },
};

static const struct packed *packed_of(GLenum t)
{
    unsigned i;
    for (i = 0; i < sizeof packs / sizeof *packs; i++)
        if (packs[i].t == t)
            return &packs[i];
    return NULL;
}

/* Bytes per pixel of format/type. */
static int pixel_bytes(GLenum f, GLenum t)
{
    const struct packed *p = packed_of(t);
    if (p)
        return p->size;
    switch (t) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: return ncomp(f);
    case GL_UNSIGNED_SHORT: case GL_SHORT: return 2 * ncomp(f);
    default: return 4 * ncomp(f);
    }
}

static void put_pixel(unsigned char *dst, GLenum f, GLenum t, const float c[4])
{
    float v[4];
    int n = ncomp(f), k;
    const struct packed *p = packed_of(t);
    components(f, c, v);
    if (p) {
        unsigned int word = 0;
        int shift = 0;
        if (p->rev) {
            for (k = 0; k < n; k++) {
                unsigned int m = (1u << p->bits[k]) - 1;
                word |= ((unsigned int)lrintf(v[k] * m) & m) << shift;
                shift += p->bits[k];
            }
        } else {
            int total = 0;
            for (k = 0; k < n; k++)
                total += p->bits[k];
            shift = total;
            for (k = 0; k < n; k++) {
                unsigned int m = (1u << p->bits[k]) - 1;
                shift -= p->bits[k];
                word |= ((unsigned int)lrintf(v[k] * m) & m) << shift;
            }
        }
        if (p->size == 1)
            *dst = (unsigned char)word;
        else if (p->size == 2) {
            unsigned short s = (unsigned short)word;
            memcpy(dst, &s, 2);
        } else
            memcpy(dst, &word, 4);
        return;
    }
    for (k = 0; k < n; k++) {
        switch (t) {
        case GL_UNSIGNED_BYTE: dst[k] = (unsigned char)lrintf(v[k] * 255.0f); break;
        case GL_BYTE: {
            /* signed: one component of a few pixels negative (clamped to 0) */
            float s = v[k];
            if (k == 1 && s < 0.25f)
                s = -s;
            ((signed char *)dst)[k] = (signed char)lrintf(s * 127.0f);
            break;
        }
        case GL_UNSIGNED_SHORT: {
            unsigned short s = (unsigned short)lrintf(v[k] * 65535.0f);
            memcpy(dst + 2 * k, &s, 2);
            break;
        }
        case GL_FLOAT: {
            float s = v[k];
            /* one component above 1 for some pixels: clamped */
            if (k == 0 && s > 0.8f)
                s = 1.7f;
            memcpy(dst + 4 * k, &s, 4);
            break;
        }
        }
    }
}

static unsigned char img[64 * 64 * 16];

/* Fill img with a w x h image of format/type, rows padded to align, whose
 * pixels show the logical colours of a dw x dh domain. */
static void make_image(GLenum f, GLenum t, int w, int h, int align, int dw, int dh)
{
    int bpp = pixel_bytes(f, t), stride = w * bpp, i, j;
    float c[4];
    stride = (stride + align - 1) / align * align;
    memset(img, 0x99, sizeof img);
    for (j = 0; j < h; j++)
        for (i = 0; i < w; i++) {
            logical(i, j, dw, dh, c);
            put_pixel(img + j * stride + i * bpp, f, t, c);
        }
}

static void raster(float x, float y)
{
    glRasterPos2f(x + 0.37f, y + 0.37f);
}

/* Draws the standard image of format/type at cell origin (x, y). */
static void draw_fmt(float x, float y, GLenum f, GLenum t, int w, int align)
{
    make_image(f, t, w, IH, align, IW, IH);
    glPixelStorei(GL_UNPACK_ALIGNMENT, align);
    raster(x, y);
    glDrawPixels(w, IH, f, t, img);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
}

static float depth_at(int x, int y)
{
    GLfloat d = -1.0f;
    glReadPixels(x, y, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &d);
    return d;
}

static int stencil_at(int x, int y)
{
    GLubyte v = 0x77;
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(x, y, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &v);
    return v;
}

/* Background quad with affine colours (window coordinates). */
static void background(float x0, float y0, float x1, float y1)
{
    glBegin(GL_QUADS);
    affine_vertex(x0, y0);
    affine_vertex(x1, y0);
    affine_vertex(x1, y1);
    affine_vertex(x0, y1);
    glEnd();
}

/* Depth image: distinct value per pixel, the threshold 0.5069 along a diagonal. */
static unsigned char dimg[IW * IH * 4];
static void make_depth(GLenum t)
{
    int i, j;
    for (j = 0; j < IH; j++)
        for (i = 0; i < IW; i++) {
            double d = (i * 10 + j * 9 + 0.5) / 200.0;
            int k = j * IW + i;
            if (t == GL_FLOAT) {
                float f = (float)d;
                memcpy(dimg + 4 * k, &f, 4);
            } else if (t == GL_UNSIGNED_SHORT) {
                unsigned short s = (unsigned short)lrint(d * 65535.0);
                memcpy(dimg + 2 * k, &s, 2);
            } else {
                unsigned int u = (unsigned int)llrint(d * 4294967295.0);
                memcpy(dimg + 4 * k, &u, 4);
            }
        }
}

/* Stencil image: values 0..7 in blocks. */
static unsigned char simg[IW * IH];
static void make_stencil(void)
{
    int i, j;
    for (j = 0; j < IH; j++)
        for (i = 0; i < IW; i++)
            simg[j * IW + i] = (unsigned char)(i / 3 + 4 * (j / 5));
}

/* Reveal the stencil values 0..7 inside a box with GL_EQUAL quads. */
static void reveal_stencil(float x0, float y0, float x1, float y1, int base)
{
    int k;
    glEnable(GL_STENCIL_TEST);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    for (k = 0; k < 8; k++) {
        glStencilFunc(GL_EQUAL, base + k, 0xff);
        glColor3f((k & 1) ? 0.9f : 0.2f, (k & 2) ? 0.85f : 0.15f, (k & 4) ? 0.95f : 0.3f);
        quad2(x0, y0, x1, y1);
    }
    glDisable(GL_STENCIL_TEST);
}

/* Which tests apply to depth and stencil images (log only; the buffers are
 * cleared afterwards). Region at (150, 130), depth 0.25 and stencil 9 before
 * each case. */
static void interactions(void)
{
    static float d75[16];
    static unsigned char s5[16], c128[64];
    int i;
    const float x = 150.37f, y = 130.37f;
    for (i = 0; i < 16; i++)
        d75[i] = 0.75f;
    memset(s5, 5, sizeof s5);
    memset(c128, 128, sizeof c128);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
#define RESET() do { glDisable(GL_STENCIL_TEST); glDisable(GL_DEPTH_TEST); glDepthMask(GL_TRUE); \
        glStencilMask(0xff); glClearStencil(9); glClearDepth(0.25); \
        glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT); glRasterPos2f(x, y); } while (0)
    RESET();
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_NEVER, 0, 0xff);
    glStencilOp(GL_INCR, GL_INCR, GL_INCR);
    glDrawPixels(4, 4, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s5);
    log_printf("stencil image 5 over 9, stencil test NEVER / INCR: stencil %d\n", stencil_at(151, 131));
    RESET();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_NEVER);
    glDrawPixels(4, 4, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s5);
    log_printf("stencil image 5 over 9, depth test NEVER: stencil %d\n", stencil_at(151, 131));
    RESET();
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 152, 160);
    glDrawPixels(4, 4, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s5);
    glDisable(GL_SCISSOR_TEST);
    log_printf("stencil image 5 over 9, scissor x < 152: stencil %d %d\n", stencil_at(151, 131), stencil_at(152, 131));
    RESET();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDrawPixels(4, 4, GL_DEPTH_COMPONENT, GL_FLOAT, d75);
    log_printf("depth image 0.75 over 0.25, GL_LESS: depth %.4f\n", depth_at(151, 131));
    RESET();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GREATER);
    glDrawPixels(4, 4, GL_DEPTH_COMPONENT, GL_FLOAT, d75);
    log_printf("depth image 0.75 over 0.25, GL_GREATER: depth %.4f\n", depth_at(151, 131));
    RESET();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glDepthMask(GL_FALSE);
    glDrawPixels(4, 4, GL_DEPTH_COMPONENT, GL_FLOAT, d75);
    log_printf("depth image 0.75 over 0.25, GL_ALWAYS, depth mask off: depth %.4f\n", depth_at(151, 131));
    RESET();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_NEVER, 0, 0xff);
    glStencilOp(GL_INCR, GL_KEEP, GL_KEEP);
    glDrawPixels(4, 4, GL_DEPTH_COMPONENT, GL_FLOAT, d75);
    log_printf("depth image, stencil test NEVER, fail op INCR: depth %.4f stencil %d\n", depth_at(151, 131),
               stencil_at(151, 131));
    RESET();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    glDrawPixels(4, 4, GL_DEPTH_COMPONENT, GL_FLOAT, d75);
    log_printf("depth image, stencil test ALWAYS, pass op INCR: depth %.4f stencil %d\n", depth_at(151, 131),
               stencil_at(151, 131));
    RESET();
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, c128);
    log_printf("colour image, stencil test ALWAYS, pass op INCR: stencil %d\n", stencil_at(151, 131));
    RESET();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glRasterPos3f(x, y, 0.2f);
    glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, c128);
    log_printf("colour image at raster z 0.4, GL_ALWAYS: depth %.4f\n", depth_at(151, 131));
    RESET();
    glPixelZoom(2.0f, 2.0f);
    glDrawPixels(4, 4, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s5);
    glPixelZoom(1.0f, 1.0f);
    log_printf("stencil image 4x4 zoomed 2x from x.37: stencil at +7 %d, +8 %d\n", stencil_at(157, 137),
               stencil_at(158, 138));
#undef RESET
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    log_error("depth and stencil interactions");
}

int main(int argc, char **argv)
{
    int k;
    char label[128];
    test_init(argc, argv, 200, 160);
    ortho_pixels();
    interactions();
    glClearColor(0.12f, 0.1f, 0.16f, 0.5f);
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glColor4f(1, 1, 1, 1);

    /* rows 1-2: formats and types */
    {
        static const struct { GLenum f, t; int w, align; } fmts[] = {
            { GL_RGBA, GL_UNSIGNED_BYTE, IW, 4 },
            { GL_RGB, GL_UNSIGNED_BYTE, 11, 4 },
            { GL_RGB, GL_UNSIGNED_BYTE, 11, 1 },
            { GL_BGRA, GL_UNSIGNED_BYTE, IW, 4 },
            { GL_BGR, GL_UNSIGNED_BYTE, 11, 4 },
            { GL_LUMINANCE, GL_UNSIGNED_BYTE, 11, 4 },
            { GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, 11, 4 },
            { GL_ALPHA, GL_UNSIGNED_BYTE, 11, 1 },
            { GL_RED, GL_UNSIGNED_BYTE, IW, 4 },
            { GL_GREEN, GL_UNSIGNED_BYTE, IW, 4 },
            { GL_BLUE, GL_UNSIGNED_BYTE, IW, 4 },
            { GL_RGBA, GL_FLOAT, IW, 4 },
            { GL_RGBA, GL_UNSIGNED_SHORT, IW, 4 },
            { GL_RGB, GL_UNSIGNED_SHORT_5_6_5, 11, 4 },
            { GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, 11, 4 },
            { GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1, 11, 2 },
            { GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, IW, 4 },
            { GL_RGBA, GL_UNSIGNED_INT_2_10_10_10_REV, IW, 4 },
            { GL_RGB, GL_UNSIGNED_BYTE_3_3_2, 11, 4 },
            { GL_RGBA, GL_BYTE, IW, 4 },
        };
        for (k = 0; k < (int)(sizeof fmts / sizeof *fmts); k++) {
            float x = 4.0f + 16.0f * (k % 12), y = 8.0f + 13.0f * (k / 12);
            draw_fmt(x, y, fmts[k].f, fmts[k].t, fmts[k].w, fmts[k].align);
        }
        log_error("formats drawn");
    }
    /* unpack modes: a 20x16 RGBA source */
    {
        float y = 21.0f;
        make_image(GL_RGBA, GL_UNSIGNED_BYTE, 20, 16, 4, 20, 16);
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 20);
        raster(4 + 16 * 8, y);
        glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glPixelStorei(GL_UNPACK_SKIP_PIXELS, 7);
        raster(4 + 16 * 9, y);
        glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
        glPixelStorei(GL_UNPACK_SKIP_ROWS, 5);
        raster(4 + 16 * 10, y);
        glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
        /* SWAP_BYTES: the image in big-endian order */
        make_image(GL_RGBA, GL_UNSIGNED_SHORT, IW, IH, 4, IW, IH);
        for (k = 0; k < IW * IH * 4; k++) {
            unsigned char t = img[2 * k];
            img[2 * k] = img[2 * k + 1];
            img[2 * k + 1] = t;
        }
        glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
        raster(4 + 16 * 11, y);
        glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_SHORT, img);
        glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
        log_error("unpack modes");
    }

    /* row 3: zoom (y 36..56) */
    {
        GLfloat zx = 0, zy = 0;
        make_image(GL_RGBA, GL_UNSIGNED_BYTE, IW, IH, 4, IW, IH);
        glPixelZoom(2.0f, 2.0f);
        raster(4, 36);
        glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glPixelZoom(3.0f, 1.4f);
        glRasterPos2f(32.37f, 36.06f);
        glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glPixelZoom(-1.0f, 1.0f);
        raster(84, 36);
        glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glPixelZoom(1.0f, -1.0f);
        raster(88, 46);
        glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glPixelZoom(-2.0f, -2.0f);
        raster(128, 56);
        glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glPixelZoom(0.6f, 0.6f);
        glRasterPos2f(132.06f, 36.06f);
        glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glGetFloatv(GL_ZOOM_X, &zx);
        glGetFloatv(GL_ZOOM_Y, &zy);
        log_printf("zoom after glPixelZoom(0.6, 0.6): %.4f %.4f\n", zx, zy);
        glPixelZoom(1.0f, 1.0f);
        glGetFloatv(GL_ZOOM_X, &zx);
        glGetFloatv(GL_ZOOM_Y, &zy);
        log_printf("zoom reset: %.4f %.4f\n", zx, zy);
        log_error("zoom");
    }

    /* row 4: fragment operations (y 60..76), cells 24 wide */
    {
        float y = 60.0f;
        make_image(GL_RGBA, GL_UNSIGNED_BYTE, IW, IH, 4, IW, IH);
        for (k = 0; k < 8; k++) {
            float x = 4.0f + 24.0f * k;
            if (k == 2)
                continue; /* the depth cell draws its own quad */
            background(x + 0.37f, y - 2.63f, x + 20.37f, y + 13.37f);
        }
        /* blending */
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        raster(8, y);
        glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glDisable(GL_BLEND);
        /* alpha test */
        glEnable(GL_ALPHA_TEST);
        glAlphaFunc(GL_GREATER, 0.6f);
        raster(32, y);
        glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glDisable(GL_ALPHA_TEST);
        /* depth test: a quad at window z 0.5069 over the middle; the image at
         * raster z 0.25 on the left (in front), 0.75 on the right (behind) */
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        glColor3f(0.2f, 0.7f, 0.9f);
        quad_z(56.37f, y - 2.63f, 76.37f, y + 13.37f, -0.0137f);
        glColor4f(1, 1, 1, 1);
        glRasterPos3f(52.37f, y + 0.37f, 0.5f);
        glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glRasterPos3f(66.37f, y + 3.37f, -0.5f);
        glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glDisable(GL_DEPTH_TEST);
        /* texturing: 2x2 NEAREST texture, raster texcoord in texel (1, 0) */
        {
            static const GLubyte tex[16] = { 255, 60, 60, 255, 230, 230, 90, 200,
                                             60, 255, 60, 255, 60, 60, 255, 255 };
            GLuint tobj;
            glGenTextures(1, &tobj);
            glBindTexture(GL_TEXTURE_2D, tobj);
            glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
            glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
            glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
            glTexCoord2f(0.75f, 0.25f);
            raster(80, y);
            glEnable(GL_TEXTURE_2D);
            glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
            glDisable(GL_TEXTURE_2D);
            glDeleteTextures(1, &tobj);
        }
        /* fog: the raster distance under a perspective projection is logged;
         * the fog cell uses GL_FOG_COORDINATE with fog coordinate 0 at the
         * raster position (linear fog from -2 to 6: f = 0.75) */
        {
            float f = 1.0f / (float)tan(30.0 * 3.14159265358979 / 180.0);
            float ex = 0.37f / 50.0f * 4.0f / f, ey = 0.37f / 50.0f * 4.0f / f;
            static const GLfloat fogc[4] = { 0.9f, 0.2f, 0.6f, 1.0f };
            GLfloat rd = -1, rp[4];
            glViewport(104 - 50, (int)y - 50, 100, 100);
            glMatrixMode(GL_PROJECTION);
            glLoadIdentity();
            gluPerspective(60.0, 1.0, 1.0, 20.0);
            glMatrixMode(GL_MODELVIEW);
            glLoadIdentity();
            glRasterPos3f(ex, ey, -4.0f);
            glGetFloatv(GL_CURRENT_RASTER_DISTANCE, &rd);
            glGetFloatv(GL_CURRENT_RASTER_POSITION, rp);
            log_printf("perspective raster distance: %.4f\n", rd);
            log_floats("perspective raster position", rp, 4);
            glViewport(0, 0, g_w, g_h);
            ortho_pixels();
            glFogi(GL_FOG_MODE, GL_LINEAR);
            glFogf(GL_FOG_START, -2.0f);
            glFogf(GL_FOG_END, 6.0f);
            glFogfv(GL_FOG_COLOR, fogc);
            glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
            glFogCoordf(0.0f);
            raster(104, y);
            glGetFloatv(GL_CURRENT_RASTER_DISTANCE, &rd);
            log_printf("raster distance with GL_FOG_COORDINATE 0: %.4f\n", rd);
            glEnable(GL_FOG);
            glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
            glDisable(GL_FOG);
            glFogi(GL_FOG_COORDINATE_SOURCE, GL_FRAGMENT_DEPTH);
        }
        /* stencil test: stencil 1 in the lower-left 7x6 of the image area */
        glEnable(GL_SCISSOR_TEST);
        glScissor(128, (int)y, 7, 6);
        glClearStencil(1);
        glClear(GL_STENCIL_BUFFER_BIT);
        glClearStencil(0);
        glDisable(GL_SCISSOR_TEST);
        glEnable(GL_STENCIL_TEST);
        glStencilFunc(GL_EQUAL, 1, 0xff);
        glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
        raster(128, y);
        glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glDisable(GL_STENCIL_TEST);
        /* colour mask: green and alpha kept */
        glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
        raster(152, y);
        glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        /* logic op XOR */
        glEnable(GL_COLOR_LOGIC_OP);
        glLogicOp(GL_XOR);
        raster(176, y);
        glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glDisable(GL_COLOR_LOGIC_OP);
        glLogicOp(GL_COPY);
        log_error("fragment operations");
    }

    /* row 5: depth and stencil images (y 84..96), cells 24 wide */
    {
        static const GLenum dtypes[3] = { GL_FLOAT, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT };
        static const char *dnames[3] = { "FLOAT", "UNSIGNED_SHORT", "UNSIGNED_INT" };
        float y = 84.0f;
        glEnable(GL_DEPTH_TEST);
        for (k = 0; k < 3; k++) {
            float x = 4.0f + 24.0f * k;
            make_depth(dtypes[k]);
            glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
            glDepthFunc(GL_ALWAYS);
            raster(x, y);
            glDrawPixels(IW, IH, GL_DEPTH_COMPONENT, dtypes[k], dimg);
            glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
            snprintf(label, sizeof label, "depth %s drawn at (0,0) (11,0) (0,9) (5,5) (11,9)", dnames[k]);
            {
                GLfloat d[5];
                int xi = (int)x, yi = (int)y;
                d[0] = depth_at(xi, yi);
                d[1] = depth_at(xi + 11, yi);
                d[2] = depth_at(xi, yi + 9);
                d[3] = depth_at(xi + 5, yi + 5);
                d[4] = depth_at(xi + 11, yi + 9);
                log_floats(label, d, 5);
            }
            glDepthFunc(GL_LESS);
            glColor3f(0.95f, 0.75f, 0.2f);
            quad_z(x - 1.63f, y - 1.63f, x + 15.37f, y + 12.37f, -0.0137f);
            log_error("depth image");
        }
        /* the depth test disabled while drawing the depth image */
        {
            float x = 76.0f;
            GLfloat d[2];
            make_depth(GL_FLOAT);
            glDisable(GL_DEPTH_TEST);
            glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
            raster(x, y);
            glDrawPixels(IW, IH, GL_DEPTH_COMPONENT, GL_FLOAT, dimg);
            glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
            d[0] = depth_at((int)x, (int)y);
            d[1] = depth_at((int)x + 5, (int)y + 5);
            log_floats("depth image with the depth test disabled: depth at (0,0) (5,5)", d, 2);
            glEnable(GL_DEPTH_TEST);
            glDepthFunc(GL_LESS);
            glColor3f(0.95f, 0.75f, 0.2f);
            quad_z(x - 1.63f, y - 1.63f, x + 15.37f, y + 12.37f, -0.0137f);
        }
        /* depth image with the colour mask on: raster colour written */
        {
            float x = 100.0f;
            glColor4f(0.3f, 0.9f, 0.5f, 0.8f);
            glDepthFunc(GL_ALWAYS);
            raster(x, y);
            glColor4f(1, 1, 1, 1);
            glDrawPixels(IW, IH, GL_DEPTH_COMPONENT, GL_FLOAT, dimg);
            glDepthFunc(GL_LESS);
        }
        glDisable(GL_DEPTH_TEST);
        /* stencil index images */
        make_stencil();
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        {
            float x = 124.0f;
            int s[4];
            raster(x, y);
            glDrawPixels(IW, IH, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, simg);
            s[0] = stencil_at((int)x, (int)y);
            s[1] = stencil_at((int)x + 11, (int)y);
            s[2] = stencil_at((int)x + 4, (int)y + 6);
            s[3] = stencil_at((int)x + 11, (int)y + 9);
            log_printf("stencil drawn at (0,0) (11,0) (4,6) (11,9): %d %d %d %d\n", s[0], s[1], s[2], s[3]);
            reveal_stencil(x - 1.63f, y - 1.63f, x + 15.37f, y + 12.37f, 0);
        }
        {
            float x = 148.0f;
            int s[4];
            glEnable(GL_SCISSOR_TEST);
            glScissor((int)x - 2, (int)y - 2, 18, 15);
            glClearStencil(0x34);
            glClear(GL_STENCIL_BUFFER_BIT);
            glClearStencil(0);
            glDisable(GL_SCISSOR_TEST);
            glStencilMask(0x03);
            raster(x, y);
            glDrawPixels(IW, IH, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, simg);
            glStencilMask(0xff);
            s[0] = stencil_at((int)x, (int)y);
            s[1] = stencil_at((int)x + 11, (int)y);
            s[2] = stencil_at((int)x + 4, (int)y + 6);
            s[3] = stencil_at((int)x + 11, (int)y + 9);
            log_printf("stencil drawn with mask 0x03 over 0x34: %d %d %d %d\n", s[0], s[1], s[2], s[3]);
            reveal_stencil(x - 1.63f, y - 1.63f, x + 15.37f, y + 12.37f, 0x30);
        }
        {
            /* the stencil and depth tests do not apply to stencil images */
            float x = 172.0f;
            glEnable(GL_STENCIL_TEST);
            glStencilFunc(GL_NEVER, 0, 0xff);
            glStencilOp(GL_ZERO, GL_ZERO, GL_ZERO);
            glEnable(GL_DEPTH_TEST);
            glDepthFunc(GL_NEVER);
            raster(x, y);
            glDrawPixels(IW, IH, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, simg);
            glDisable(GL_DEPTH_TEST);
            glDepthFunc(GL_LESS);
            reveal_stencil(x - 1.63f, y - 1.63f, x + 15.37f, y + 12.37f, 0);
        }
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        log_error("stencil image");
    }

    /* row 6: display list, invalid raster position, clipping (y 104..) */
    {
        GLuint list = glGenLists(1);
        GLboolean valid = GL_TRUE;
        float y = 104.0f;
        glColor4f(1, 1, 1, 1);
        make_image(GL_RGBA, GL_UNSIGNED_BYTE, IW, IH, 4, IW, IH);
        glNewList(list, GL_COMPILE);
        glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glEndList();
        memset(img, 0, sizeof img); /* the list keeps the original pixels */
        raster(4, y);
        glCallList(list);
        glDeleteLists(list, 1);
        log_error("display list");
        make_image(GL_RGBA, GL_UNSIGNED_BYTE, IW, IH, 4, IW, IH);
        glRasterPos2f(-30.0f, y + 0.37f);
        glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
        log_printf("raster position (-30, y) valid: %d\n", valid);
        glBitmap(0, 0, 0, 0, 40.0f, 0.0f, NULL); /* no move while invalid */
        glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
        log_error("draw at invalid raster position");
        /* partly outside the window */
        glWindowPos2f(-5.63f, 120.37f);
        glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glWindowPos2f(200.0f - 6.63f, 120.37f);
        glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glWindowPos2f(60.37f, -4.63f);
        glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glWindowPos2f(100.37f, 160.0f - 4.63f);
        glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
        /* a valid raster position moved outside by glBitmap */
        glRasterPos2f(10.37f, 136.37f);
        glBitmap(0, 0, 0, 0, -17.0f, 0.0f, NULL);
        glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
        log_printf("raster position moved to x -6.63 by glBitmap valid: %d\n", valid);
        glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
        /* zoomed past the right edge */
        glPixelZoom(2.0f, 2.0f);
        glWindowPos2f(186.37f, 136.37f);
        glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glPixelZoom(1.0f, 1.0f);
        log_error("clipped images");
    }

    /* errors */
    raster(30, 104);
    glDrawPixels(-1, 4, GL_RGBA, GL_UNSIGNED_BYTE, img);
    log_error("negative width");
    glDrawPixels(4, -1, GL_RGBA, GL_UNSIGNED_BYTE, img);
    log_error("negative height");
    glDrawPixels(4, 4, GL_RGBA8, GL_UNSIGNED_BYTE, img);
    log_error("bad format GL_RGBA8");
    glDrawPixels(4, 4, GL_RGBA, GL_RGBA, img);
    log_error("bad type GL_RGBA");
    glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, img);
    log_error("RGBA with UNSIGNED_SHORT_5_6_5");
    glDrawPixels(4, 4, GL_RGBA, GL_BITMAP, img);
    log_error("RGBA with GL_BITMAP");
    glBegin(GL_POINTS);
    glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glEnd();
    log_error("inside glBegin/glEnd");
    glDrawPixels(0, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    log_error("zero size");

    finish_frame();
    return test_finish();
}
