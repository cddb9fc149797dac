/* Pixel transfer (§3.6.3 of the 1.5 spec), glReadPixels transfer (§4.3.2),
 * glCopyPixels (§4.3.3), in a 32x32 window
 * with depth 24 and stencil 8 (log, plus the final frame):
 *   - initial state: the eight colour scales / biases, DEPTH_SCALE / BIAS,
 *     INDEX_SHIFT / OFFSET, MAP_COLOR / MAP_STENCIL, the ten
 *     GL_PIXEL_MAP_*_SIZE values (1), GL_MAX_PIXEL_MAP_TABLE (at least 32
 *     and 256) and the one entry (0) of each initial map;
 *   - RED/GREEN/BLUE/ALPHA scale and bias on glDrawPixels of a 4x1
 *     RGBA / UNSIGNED_BYTE image (read back with the transfer reset), values
 *     pushed out of [0, 1] clamped; the same on glReadPixels as
 *     UNSIGNED_BYTE and as FLOAT (what Mesa gives: the float read of a
 *     fixed-point buffer is clamped);
 *   - GL_MAP_COLOR with R/G/B/A_TO_A maps of sizes 2, 3, 4, 8, 256 (only
 *     index-indexed maps must be powers of two) on glReadPixels and
 *     glTexImage2D, input values chosen on either side of the rounding
 *     points of index = round(v * (size - 1)); on glDrawPixels and
 *     glCopyPixels only inputs and maps where Mesa's shader path (index
 *     floor(v * size); blue and alpha driver-dependent, so only red and
 *     green are logged) agrees with the spec; scale / bias applied before the lookup
 *     (clamped to [0, 1] first); glGetPixelMapfv / uiv / usv of maps set with
 *     glPixelMapfv / uiv / usv (colour maps: integers scaled to [0, 1],
 *     float entries clamped to [0, 1]; S_TO_S keeps integers);
 *   - glCopyPixels(GL_COLOR) with scale / bias and with MAP_COLOR (applied
 *     once);
 *   - glTexImage2D with scale / bias and MAP_COLOR: glGetTexImage with the
 *     transfer reset, and a GL_REPLACE / GL_NEAREST textured quad read back;
 *   - DEPTH_SCALE / DEPTH_BIAS on glDrawPixels(DEPTH_COMPONENT, FLOAT) with
 *     GL_ALWAYS (clamped to [0, 1]) and on glReadPixels of depth as FLOAT;
 *   - glDrawPixels(STENCIL_INDEX, UNSIGNED_BYTE) without transfer (Mesa
 *     ignores the index transfer there); INDEX_SHIFT (positive, negative),
 *     INDEX_OFFSET (positive, negative) and MAP_STENCIL with an S_TO_S map
 *     of size 4 on glReadPixels(STENCIL_INDEX) as UNSIGNED_BYTE (masked to
 *     8 bits) and UNSIGNED_INT;
 *   - glPixelTransferi vs f, errors (inside glBegin/glEnd, bad pname,
 *     glPixelMap sizes 0, -1, MAX + 1, 3 on index maps, bad map names),
 *     glPush/PopAttrib(GL_PIXEL_MODE_BIT) (scales, MAP_COLOR and READ_BUFFER
 *     restored; the map tables are not part of any attribute group).
 * The final frame: the image with and without scale / bias, and zoomed 4x
 * with scale / bias. (glDrawBuffer / glReadBuffer: draw_read_buffer.c.) */
#include "common.h"

#define W 32
#define H 32

static const GLubyte img[4][4] = {
    { 0, 0, 0, 0 },
    { 64, 128, 192, 255 },
    { 255, 255, 255, 255 },
    { 10, 200, 100, 50 },
};

static const GLenum scale_pn[4] = { GL_RED_SCALE, GL_GREEN_SCALE, GL_BLUE_SCALE, GL_ALPHA_SCALE };
static const GLenum bias_pn[4] = { GL_RED_BIAS, GL_GREEN_BIAS, GL_BLUE_BIAS, GL_ALPHA_BIAS };
static const char *chan[4] = { "red", "green", "blue", "alpha" };
static const GLenum cmaps[4] = { GL_PIXEL_MAP_R_TO_R, GL_PIXEL_MAP_G_TO_G, GL_PIXEL_MAP_B_TO_B,
                                 GL_PIXEL_MAP_A_TO_A };

static void reset_transfer(void)
{
    int c;
    for (c = 0; c < 4; c++) {
        glPixelTransferf(scale_pn[c], 1.0f);
        glPixelTransferf(bias_pn[c], 0.0f);
    }
    glPixelTransferf(GL_DEPTH_SCALE, 1.0f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.0f);
    glPixelTransferi(GL_INDEX_SHIFT, 0);
    glPixelTransferi(GL_INDEX_OFFSET, 0);
    glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
    glPixelTransferi(GL_MAP_STENCIL, GL_FALSE);
}

static void clear_all(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
}

/* Log n RGBA pixels of row y from x as bytes (transfer must be reset by the
 * caller when only the buffer contents are wanted). */
static void log_ub(const char *label, int x, int y, int n)
{
    GLubyte px[64 * 4];
    int i;
    memset(px, 0xee, sizeof px);
    glReadPixels(x, y, n, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    log_printf("%s:", label);
    for (i = 0; i < n; i++)
        log_printf("%s %d %d %d %d", i ? " |" : "", px[i * 4], px[i * 4 + 1], px[i * 4 + 2],
                   px[i * 4 + 3]);
    log_printf("\n");
}

/* Red and green only: Mesa's DrawPixels / CopyPixels with MAP_COLOR give
 * driver-dependent blue and alpha (softpipe looks them up in the red and
 * green tables, llvmpipe passes other components through). */
static void log_ub_rg(const char *label, int x, int y, int n)
{
    GLubyte px[64 * 4];
    int i;
    memset(px, 0xee, sizeof px);
    glReadPixels(x, y, n, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    log_printf("%s (red green):", label);
    for (i = 0; i < n; i++)
        log_printf("%s %d %d", i ? " |" : "", px[i * 4], px[i * 4 + 1]);
    log_printf("\n");
}

static void log_rgba_f(const char *label, int x, int y, int n)
{
    GLfloat px[16 * 4];
    int i;
    char t[4][32];
    for (i = 0; i < 16 * 4; i++)
        px[i] = -7.0f;
    glReadPixels(x, y, n, 1, GL_RGBA, GL_FLOAT, px);
    log_printf("%s:", label);
    for (i = 0; i < n; i++)
        log_printf("%s %s %s %s %s", i ? " |" : "", fmt_float(t[0], 32, px[i * 4]),
                   fmt_float(t[1], 32, px[i * 4 + 1]), fmt_float(t[2], 32, px[i * 4 + 2]),
                   fmt_float(t[3], 32, px[i * 4 + 3]));
    log_printf("\n");
}

static void draw_img(int x, int y)
{
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glRasterPos2i(x, y);
    glDrawPixels(4, 1, GL_RGBA, GL_UNSIGNED_BYTE, img);
}

static void log_fv(const char *label, GLenum pn)
{
    GLfloat v = -99.0f;
    char t[32];
    glGetFloatv(pn, &v);
    log_printf("%s: %s\n", label, fmt_float(t, sizeof t, v));
}

static void log_iv(const char *label, GLenum pn)
{
    GLint v = -99;
    glGetIntegerv(pn, &v);
    log_printf("%s: %d\n", label, v);
}

static void log_bv(const char *label, GLenum pn)
{
    GLboolean v = 77;
    glGetBooleanv(pn, &v);
    log_printf("%s: %s\n", label, v == GL_TRUE ? "GL_TRUE" : v == GL_FALSE ? "GL_FALSE" : "other");
}

static const char *buf_name(GLint b)
{
    switch (b) {
    case GL_NONE: return "GL_NONE";
    case GL_FRONT_LEFT: return "GL_FRONT_LEFT";
    case GL_FRONT_RIGHT: return "GL_FRONT_RIGHT";
    case GL_BACK_LEFT: return "GL_BACK_LEFT";
    case GL_BACK_RIGHT: return "GL_BACK_RIGHT";
    case GL_FRONT: return "GL_FRONT";
    case GL_BACK: return "GL_BACK";
    case GL_LEFT: return "GL_LEFT";
    case GL_RIGHT: return "GL_RIGHT";
    case GL_FRONT_AND_BACK: return "GL_FRONT_AND_BACK";
    case GL_AUX0: return "GL_AUX0";
    default: return "other";
    }
}

static void log_floats_n(const char *label, const GLfloat *v, int n)
{
    log_floats(label, v, n);
}

/* Stencil values of row y, x 0..3 as bytes. */
static void log_stencil(const char *label, int y)
{
    GLubyte s[4] = { 0xee, 0xee, 0xee, 0xee };
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, y, 4, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
    log_printf("%s: %d %d %d %d\n", label, s[0], s[1], s[2], s[3]);
}

static void log_depth(const char *label, int y)
{
    GLfloat d[4] = { -7, -7, -7, -7 };
    glReadPixels(0, y, 4, 1, GL_DEPTH_COMPONENT, GL_FLOAT, d);
    log_floats(label, d, 4);
}

static void section_initial(void)
{
    static const struct { GLenum m, s; const char *name; } maps[10] = {
        { GL_PIXEL_MAP_I_TO_I, GL_PIXEL_MAP_I_TO_I_SIZE, "I_TO_I" },
        { GL_PIXEL_MAP_S_TO_S, GL_PIXEL_MAP_S_TO_S_SIZE, "S_TO_S" },
        { GL_PIXEL_MAP_I_TO_R, GL_PIXEL_MAP_I_TO_R_SIZE, "I_TO_R" },
        { GL_PIXEL_MAP_I_TO_G, GL_PIXEL_MAP_I_TO_G_SIZE, "I_TO_G" },
        { GL_PIXEL_MAP_I_TO_B, GL_PIXEL_MAP_I_TO_B_SIZE, "I_TO_B" },
        { GL_PIXEL_MAP_I_TO_A, GL_PIXEL_MAP_I_TO_A_SIZE, "I_TO_A" },
        { GL_PIXEL_MAP_R_TO_R, GL_PIXEL_MAP_R_TO_R_SIZE, "R_TO_R" },
        { GL_PIXEL_MAP_G_TO_G, GL_PIXEL_MAP_G_TO_G_SIZE, "G_TO_G" },
        { GL_PIXEL_MAP_B_TO_B, GL_PIXEL_MAP_B_TO_B_SIZE, "B_TO_B" },
        { GL_PIXEL_MAP_A_TO_A, GL_PIXEL_MAP_A_TO_A_SIZE, "A_TO_A" },
    };
    char label[128];
    GLint mx = 0;
    int c, i;
    for (c = 0; c < 4; c++) {
        snprintf(label, sizeof label, "initial GL_%s_SCALE", chan[c]);
        log_fv(label, scale_pn[c]);
        snprintf(label, sizeof label, "initial GL_%s_BIAS", chan[c]);
        log_fv(label, bias_pn[c]);
    }
    log_fv("initial GL_DEPTH_SCALE", GL_DEPTH_SCALE);
    log_fv("initial GL_DEPTH_BIAS", GL_DEPTH_BIAS);
    log_iv("initial GL_INDEX_SHIFT", GL_INDEX_SHIFT);
    log_iv("initial GL_INDEX_OFFSET", GL_INDEX_OFFSET);
    log_bv("initial GL_MAP_COLOR", GL_MAP_COLOR);
    log_bv("initial GL_MAP_STENCIL", GL_MAP_STENCIL);
    for (i = 0; i < 10; i++) {
        GLfloat v[4] = { -7, -7, -7, -7 };
        snprintf(label, sizeof label, "initial GL_PIXEL_MAP_%s_SIZE", maps[i].name);
        log_iv(label, maps[i].s);
        glGetPixelMapfv(maps[i].m, v);
        snprintf(label, sizeof label, "initial glGetPixelMapfv(GL_PIXEL_MAP_%s) entry 0", maps[i].name);
        log_floats(label, v, 1);
    }
    glGetIntegerv(GL_MAX_PIXEL_MAP_TABLE, &mx);
    log_printf("GL_MAX_PIXEL_MAP_TABLE at least 32: %s\n", mx >= 32 ? "yes" : "no");
    log_printf("GL_MAX_PIXEL_MAP_TABLE at least 256: %s\n", mx >= 256 ? "yes" : "no");
    log_error("initial queries error");
}

/* Scale / bias on glDrawPixels: image at row y, read back with identity. */
static void section_draw_scale_bias(void)
{
    static const float sb[3][2] = { { 0.5f, 0.25f }, { 2.0f, -0.1f }, { -1.0f, 0.75f } };
    char label[128];
    int c, k;
    clear_all();
    reset_transfer();
    draw_img(0, 0);
    log_ub("identity DrawPixels", 0, 0, 4);
    for (c = 0; c < 4; c++) {
        for (k = 0; k < 3; k++) {
            int y = 1 + c * 3 + k;
            glPixelTransferf(scale_pn[c], sb[k][0]);
            glPixelTransferf(bias_pn[c], sb[k][1]);
            draw_img(0, y);
            reset_transfer();
            snprintf(label, sizeof label, "DrawPixels %s scale %.2f bias %.2f", chan[c], sb[k][0],
                     sb[k][1]);
            log_ub(label, 0, y, 4);
        }
    }
    /* All four channels at once. */
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_GREEN_BIAS, 0.5f);
    glPixelTransferf(GL_BLUE_SCALE, 0.0f);
    glPixelTransferf(GL_BLUE_BIAS, 0.2f);
    glPixelTransferf(GL_ALPHA_SCALE, 3.0f);
    draw_img(0, 13);
    reset_transfer();
    log_ub("DrawPixels all channels (R*0.5, G+0.5, B*0+0.2, A*3)", 0, 13, 4);
    log_error("DrawPixels scale/bias error");
}

/* Scale / bias on glReadPixels. */
static void section_read_scale_bias(void)
{
    static const float sb[3][2] = { { 0.5f, 0.25f }, { 2.0f, -0.1f }, { -1.0f, 0.75f } };
    char label[128];
    int c, k;
    clear_all();
    reset_transfer();
    draw_img(0, 0);
    log_rgba_f("identity ReadPixels FLOAT", 0, 0, 4);
    for (c = 0; c < 4; c++) {
        for (k = 0; k < 3; k++) {
            glPixelTransferf(scale_pn[c], sb[k][0]);
            glPixelTransferf(bias_pn[c], sb[k][1]);
            snprintf(label, sizeof label, "ReadPixels UNSIGNED_BYTE %s scale %.2f bias %.2f", chan[c],
                     sb[k][0], sb[k][1]);
            log_ub(label, 0, 0, 4);
            snprintf(label, sizeof label, "ReadPixels FLOAT %s scale %.2f bias %.2f", chan[c],
                     sb[k][0], sb[k][1]);
            log_rgba_f(label, 0, 0, 4);
            reset_transfer();
        }
    }
    log_ub("ReadPixels after reset", 0, 0, 4);
    log_error("ReadPixels scale/bias error");
}

/* A map of size n for channel c: entry i. Distinct per entry and channel. */
static float map_entry(int c, int i, int n)
{
    float u = n > 1 ? (float)i / (float)(n - 1) : 0.0f;
    switch (c) {
    case 0: return 1.0f - u;                 /* inverted */
    case 1: return (float)((i * 37 + 11) % 64) / 63.0f; /* scrambled */
    case 2: return 0.1f + 0.8f * u * u;      /* squared */
    default: return (i % 2) ? 0.2f : 0.9f;   /* alternating */
    }
}

static void set_color_maps(int n)
{
    GLfloat m[256];
    int c, i;
    for (c = 0; c < 4; c++) {
        for (i = 0; i < n; i++)
            m[i] = map_entry(c, i, n);
        glPixelMapfv(cmaps[c], n, m);
    }
}

static void section_map_color(void)
{
    /* Inputs on either side of the rounding points for sizes 2, 3, 4, 8. */
    static const GLubyte vals[16] = { 0, 18, 19, 42, 43, 63, 64, 72, 73, 127, 128, 182, 183, 212, 213, 255 };
    static const int sizes[5] = { 2, 3, 4, 8, 256 };
    GLubyte row[16][4];
    GLint sz[4];
    char label[128];
    int s, i, c;
    for (i = 0; i < 16; i++) {
        row[i][0] = vals[i];
        row[i][1] = vals[(i + 5) % 16];
        row[i][2] = vals[(i + 10) % 16];
        row[i][3] = vals[15 - i];
    }
    log_printf("map input red: ");
    for (i = 0; i < 16; i++)
        log_printf(" %d", vals[i]);
    log_printf(" (green: red of pixel i+5, blue: of i+10, alpha: of 15-i)\n");
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (s = 0; s < 5; s++) {
        int n = sizes[s];
        clear_all();
        reset_transfer();
        set_color_maps(n);
        snprintf(label, sizeof label, "glPixelMapfv color maps size %d error", n);
        log_error(label);
        for (c = 0; c < 4; c++)
            glGetIntegerv(GL_PIXEL_MAP_R_TO_R_SIZE + c, &sz[c]);
        log_printf("map sizes R G B A after size %d: %d %d %d %d\n", n, sz[0], sz[1], sz[2], sz[3]);
        /* On DrawPixels (red and green only, see log_ub_rg). Mesa's
         * DrawPixels looks up index floor(v * size) (texture sampling):
         * the same as round(v * (size - 1)) for all bytes only with sizes 2
         * and 256, so the other sizes use the exact entry points
         * v = i / (size - 1), which both rules map to entry i. */
        glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
        glRasterPos2i(0, 0);
        if (n == 2 || n == 256) {
            glDrawPixels(16, 1, GL_RGBA, GL_UNSIGNED_BYTE, row);
        } else {
            GLubyte ep[8][4];
            for (i = 0; i < n; i++)
                for (c = 0; c < 4; c++)
                    ep[i][c] = (GLubyte)lrint(255.0 * ((i + c) % n) / (n - 1));
            glDrawPixels(n, 1, GL_RGBA, GL_UNSIGNED_BYTE, ep);
        }
        glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
        snprintf(label, sizeof label, "DrawPixels MAP_COLOR size %d (%s)", n,
                 n == 2 || n == 256 ? "the 16 inputs" : "entry points, channel c at entry (i+c)%size");
        log_ub_rg(label, 0, 0, n == 2 || n == 256 ? 16 : n);
        /* On ReadPixels. */
        glRasterPos2i(0, 1);
        glDrawPixels(16, 1, GL_RGBA, GL_UNSIGNED_BYTE, row);
        glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
        snprintf(label, sizeof label, "ReadPixels MAP_COLOR size %d", n);
        log_ub(label, 0, 1, 16);
        glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
    }
    /* Scale and bias before the lookup (size 2 maps, where Mesa's floor(2v)
     * equals round(v)): red 0.5 * v + 0.2, green + 2 (clamped to 1). */
    clear_all();
    set_color_maps(2);
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_RED_BIAS, 0.2f);
    glPixelTransferf(GL_GREEN_BIAS, 2.0f);   /* clamped to 1 before the lookup */
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
    glRasterPos2i(0, 2);
    glDrawPixels(16, 1, GL_RGBA, GL_UNSIGNED_BYTE, row);
    reset_transfer();
    log_ub_rg("DrawPixels scale/bias then MAP_COLOR size 2 (R*0.5+0.2, G+2)", 0, 2, 16);
    glRasterPos2i(0, 3);
    glDrawPixels(16, 1, GL_RGBA, GL_UNSIGNED_BYTE, row);
    set_color_maps(4);
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_RED_BIAS, 0.2f);
    glPixelTransferf(GL_GREEN_BIAS, 2.0f);
    glPixelTransferf(GL_BLUE_BIAS, -2.0f);
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
    log_ub("ReadPixels scale/bias then MAP_COLOR size 4 (R*0.5+0.2, G+2, B-2)", 0, 3, 16);
    log_rgba_f("ReadPixels FLOAT scale/bias then MAP_COLOR size 4", 0, 3, 4);
    reset_transfer();
    log_error("MAP_COLOR error");

    /* The 16 inputs through glTexImage2D with MAP_COLOR size 4 (lookup
     * index round(v * 3)), read with glGetTexImage. */
    {
        GLuint tex;
        GLubyte out[16][4];
        glGenTextures(1, &tex);
        glBindTexture(GL_TEXTURE_2D, tex);
        set_color_maps(4);
        glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 16, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, row);
        reset_transfer();
        memset(out, 0xee, sizeof out);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
        log_printf("TexImage2D MAP_COLOR size 4, GetTexImage:");
        for (i = 0; i < 16; i++)
            log_printf("%s %d %d %d %d", i ? " |" : "", out[i][0], out[i][1], out[i][2], out[i][3]);
        log_printf("\n");
        glBindTexture(GL_TEXTURE_2D, 0);
        glDeleteTextures(1, &tex);
        log_error("TexImage2D MAP_COLOR error");
    }
    /* Map values out of [0, 1] given to glPixelMapfv. */
    {
        GLfloat in[4] = { -0.5f, 0.25f, 1.5f, 0.75f }, out[4] = { -7, -7, -7, -7 };
        glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 4, in);
        glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, out);
        log_floats("R_TO_R set fv -0.5 0.25 1.5 0.75, get fv", out, 4);
    }
    /* Set fv, get fv / uiv / usv. */
    {
        GLfloat in[4] = { 0.0f, 0.25f, 0.5f, 1.0f }, out[4];
        GLuint ui[4];
        GLushort us[4];
        glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 4, in);
        glGetPixelMapfv(GL_PIXEL_MAP_G_TO_G, out);
        log_floats("G_TO_G set fv 0 0.25 0.5 1, get fv", out, 4);
        glGetPixelMapuiv(GL_PIXEL_MAP_G_TO_G, ui);
        log_printf("G_TO_G set fv, get uiv: %u %u %u %u\n", ui[0], ui[1], ui[2], ui[3]);
        glGetPixelMapusv(GL_PIXEL_MAP_G_TO_G, us);
        log_printf("G_TO_G set fv, get usv: %u %u %u %u\n", us[0], us[1], us[2], us[3]);
    }
    /* Set uiv. */
    {
        GLuint in[4] = { 0u, 0x40000000u, 0x80000000u, 0xffffffffu }, ui[4];
        GLfloat out[4];
        GLushort us[4];
        glPixelMapuiv(GL_PIXEL_MAP_B_TO_B, 4, in);
        glGetPixelMapfv(GL_PIXEL_MAP_B_TO_B, out);
        log_floats("B_TO_B set uiv 0 2^30 2^31 2^32-1, get fv", out, 4);
        glGetPixelMapuiv(GL_PIXEL_MAP_B_TO_B, ui);
        log_printf("B_TO_B set uiv, get uiv: %u %u %u %u\n", ui[0], ui[1], ui[2], ui[3]);
        glGetPixelMapusv(GL_PIXEL_MAP_B_TO_B, us);
        log_printf("B_TO_B set uiv, get usv: %u %u %u %u\n", us[0], us[1], us[2], us[3]);
    }
    /* Set usv. */
    {
        GLushort in[4] = { 0, 0x4000, 0x8000, 0xffff }, us[4];
        GLfloat out[4];
        GLuint ui[4];
        glPixelMapusv(GL_PIXEL_MAP_A_TO_A, 4, in);
        glGetPixelMapfv(GL_PIXEL_MAP_A_TO_A, out);
        log_floats("A_TO_A set usv 0 16384 32768 65535, get fv", out, 4);
        glGetPixelMapuiv(GL_PIXEL_MAP_A_TO_A, ui);
        log_printf("A_TO_A set usv, get uiv: %u %u %u %u\n", ui[0], ui[1], ui[2], ui[3]);
        glGetPixelMapusv(GL_PIXEL_MAP_A_TO_A, us);
        log_printf("A_TO_A set usv, get usv: %u %u %u %u\n", us[0], us[1], us[2], us[3]);
    }
    /* Index map S_TO_S: integers kept. */
    {
        GLuint in[4] = { 1, 2, 30, 200 }, ui[4];
        GLushort usin[4] = { 5, 6, 7, 8 }, us[4];
        GLfloat fin[4] = { 3.0f, 9.0f, 27.0f, 81.0f }, out[4];
        glPixelMapuiv(GL_PIXEL_MAP_S_TO_S, 4, in);
        glGetPixelMapfv(GL_PIXEL_MAP_S_TO_S, out);
        log_floats("S_TO_S set uiv 1 2 30 200, get fv", out, 4);
        /* glGetPixelMapuiv of S_TO_S is not logged: Mesa 22 returns the
         * bits of the stored floats (1.0 -> 1065353216), a Mesa bug. */
        glGetPixelMapusv(GL_PIXEL_MAP_S_TO_S, us);
        log_printf("S_TO_S set uiv, get usv: %u %u %u %u\n", us[0], us[1], us[2], us[3]);
        glPixelMapusv(GL_PIXEL_MAP_S_TO_S, 4, usin);
        glGetPixelMapusv(GL_PIXEL_MAP_S_TO_S, us);
        log_printf("S_TO_S set usv 5 6 7 8, get usv: %u %u %u %u\n", us[0], us[1], us[2], us[3]);
        glGetPixelMapfv(GL_PIXEL_MAP_S_TO_S, out);
        log_floats("S_TO_S set usv, get fv", out, 4);
        glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 4, fin);
        glGetPixelMapusv(GL_PIXEL_MAP_S_TO_S, us);
        log_printf("S_TO_S set fv 3 9 27 81, get usv: %u %u %u %u\n", us[0], us[1], us[2], us[3]);
        (void)ui;
    }
    log_error("PixelMap get/set error");
}

static void section_copy_pixels(void)
{
    clear_all();
    reset_transfer();
    draw_img(0, 0);
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_GREEN_BIAS, 0.25f);
    glPixelTransferf(GL_BLUE_SCALE, 2.0f);
    glPixelTransferf(GL_ALPHA_SCALE, 0.5f);
    glPixelTransferf(GL_ALPHA_BIAS, 0.1f);
    glRasterPos2i(0, 4);
    glCopyPixels(0, 0, 4, 1, GL_COLOR);
    reset_transfer();
    log_ub("CopyPixels source", 0, 0, 4);
    log_ub("CopyPixels R*0.5 G+0.25 B*2 A*0.5+0.1", 0, 4, 4);
    /* Size 2 maps (floor(2v) = round(v)); red and green only. */
    set_color_maps(2);
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
    glRasterPos2i(0, 5);
    glCopyPixels(0, 0, 4, 1, GL_COLOR);
    reset_transfer();
    log_ub_rg("CopyPixels MAP_COLOR size 2", 0, 5, 4);
    log_error("CopyPixels error");
}

static void section_tex_image(void)
{
    GLuint tex;
    GLubyte out[4][4];
    int i;
    clear_all();
    reset_transfer();
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    /* Scale / bias only. */
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_GREEN_SCALE, 2.0f);
    glPixelTransferf(GL_BLUE_BIAS, -0.25f);
    glPixelTransferf(GL_ALPHA_BIAS, 0.5f);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    reset_transfer();
    memset(out, 0xee, sizeof out);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    log_printf("TexImage2D R*0.5 G*2 B-0.25 A+0.5, GetTexImage:");
    for (i = 0; i < 4; i++)
        log_printf("%s %d %d %d %d", i ? " |" : "", out[i][0], out[i][1], out[i][2], out[i][3]);
    log_printf("\n");
    glEnable(GL_TEXTURE_2D);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex2f(0, 6);
    glTexCoord2f(1, 0); glVertex2f(4, 6);
    glTexCoord2f(1, 1); glVertex2f(4, 7);
    glTexCoord2f(0, 1); glVertex2f(0, 7);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    log_ub("TexImage2D scale/bias, textured quad", 0, 6, 4);
    /* Scale / bias and MAP_COLOR. */
    set_color_maps(8);
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    reset_transfer();
    memset(out, 0xee, sizeof out);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    log_printf("TexImage2D R*0.5 + MAP_COLOR size 8, GetTexImage:");
    for (i = 0; i < 4; i++)
        log_printf("%s %d %d %d %d", i ? " |" : "", out[i][0], out[i][1], out[i][2], out[i][3]);
    log_printf("\n");
    glEnable(GL_TEXTURE_2D);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex2f(0, 7);
    glTexCoord2f(1, 0); glVertex2f(4, 7);
    glTexCoord2f(1, 1); glVertex2f(4, 8);
    glTexCoord2f(0, 1); glVertex2f(0, 8);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    log_ub("TexImage2D MAP_COLOR, textured quad", 0, 7, 4);
    glDeleteTextures(1, &tex);
    log_error("TexImage2D transfer error");
}

static void section_depth(void)
{
    /* A separate copy of the image for each draw: Mesa caches the texture
     * of a glDrawPixels by the client pointer and reuses it after a change
     * of DEPTH_SCALE / DEPTH_BIAS (a Mesa bug), so a reused pointer would
     * show the old transfer. */
    static const GLfloat d0[4] = { 0.1f, 0.4f, 0.7f, 0.9f };
    static const GLfloat d1[4] = { 0.1f, 0.4f, 0.7f, 0.9f };
    static const GLfloat d2[4] = { 0.1f, 0.4f, 0.7f, 0.9f };
    clear_all();
    reset_transfer();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glRasterPos2i(0, 0);
    glDrawPixels(4, 1, GL_DEPTH_COMPONENT, GL_FLOAT, d0);
    log_depth("depth DrawPixels identity (0.1 0.4 0.7 0.9)", 0);
    glPixelTransferf(GL_DEPTH_SCALE, 0.5f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.25f);
    glRasterPos2i(0, 1);
    glDrawPixels(4, 1, GL_DEPTH_COMPONENT, GL_FLOAT, d1);
    reset_transfer();
    log_depth("depth DrawPixels scale 0.5 bias 0.25", 1);
    glPixelTransferf(GL_DEPTH_SCALE, 2.0f);
    glPixelTransferf(GL_DEPTH_BIAS, -0.5f);
    glRasterPos2i(0, 2);
    glDrawPixels(4, 1, GL_DEPTH_COMPONENT, GL_FLOAT, d2);
    reset_transfer();
    log_depth("depth DrawPixels scale 2 bias -0.5 (clamped)", 2);
    glPixelTransferf(GL_DEPTH_SCALE, 0.5f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.25f);
    log_depth("depth ReadPixels FLOAT scale 0.5 bias 0.25", 0);
    glPixelTransferf(GL_DEPTH_SCALE, 2.0f);
    glPixelTransferf(GL_DEPTH_BIAS, -0.5f);
    log_depth("depth ReadPixels FLOAT scale 2 bias -0.5", 0);
    reset_transfer();
    log_depth("depth ReadPixels after reset", 0);
    glDepthFunc(GL_LESS);
    glDisable(GL_DEPTH_TEST);
    log_error("depth transfer error");
}

static void draw_stencil(int y, const GLubyte *s)
{
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glRasterPos2i(0, y);
    glDrawPixels(4, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
}

static void section_stencil(void)
{
    static const GLubyte s[4] = { 1, 5, 200, 255 };
    static const GLuint smap[4] = { 7, 3, 100, 250 };
    clear_all();
    reset_transfer();
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilMask(0xff);
    draw_stencil(0, s);
    log_stencil("stencil DrawPixels identity (1 5 200 255)", 0);
    /* INDEX_SHIFT / INDEX_OFFSET / MAP_STENCIL on glDrawPixels of stencil
     * indices are not checked: Mesa 22 (softpipe and llvmpipe) ignores them
     * there (the image is written unchanged, colour mask on or off). */
    /* On ReadPixels (row 0 holds 1 5 200 255). */
    glPixelTransferi(GL_INDEX_SHIFT, 1);
    log_stencil("stencil ReadPixels INDEX_SHIFT 1", 0);
    glPixelTransferi(GL_INDEX_SHIFT, -2);
    log_stencil("stencil ReadPixels INDEX_SHIFT -2", 0);
    glPixelTransferi(GL_INDEX_SHIFT, 0);
    glPixelTransferi(GL_INDEX_OFFSET, 3);
    log_stencil("stencil ReadPixels INDEX_OFFSET 3", 0);
    glPixelTransferi(GL_INDEX_OFFSET, -10);
    log_stencil("stencil ReadPixels INDEX_OFFSET -10", 0);
    glPixelTransferi(GL_INDEX_SHIFT, 2);
    glPixelTransferi(GL_INDEX_OFFSET, 1);
    log_stencil("stencil ReadPixels INDEX_SHIFT 2 INDEX_OFFSET 1", 0);
    /* Not read as UNSIGNED_INT: Mesa applies the shift and offset to 8-bit
     * values (400 wraps to 144 even for UNSIGNED_INT), a Mesa bug. */
    glPixelTransferi(GL_INDEX_SHIFT, 0);
    glPixelTransferi(GL_INDEX_OFFSET, 0);
    glPixelMapuiv(GL_PIXEL_MAP_S_TO_S, 4, smap);
    glPixelTransferi(GL_MAP_STENCIL, GL_TRUE);
    log_stencil("stencil ReadPixels MAP_STENCIL S_TO_S 7 3 100 250", 0);
    glPixelTransferi(GL_INDEX_OFFSET, 2);
    log_stencil("stencil ReadPixels INDEX_OFFSET 2 then MAP_STENCIL", 0);
    glPixelTransferi(GL_INDEX_OFFSET, 0);
    reset_transfer();
    log_stencil("stencil ReadPixels after reset", 0);
    log_error("stencil transfer error");
}

static void section_api(void)
{
    GLfloat f;
    GLint i;
    GLfloat m1[1] = { 0.5f }, m[4];
    reset_transfer();
    glPixelTransferi(GL_RED_SCALE, 2);
    log_fv("glPixelTransferi(RED_SCALE, 2) -> RED_SCALE", GL_RED_SCALE);
    glPixelTransferi(GL_DEPTH_BIAS, 1);
    log_fv("glPixelTransferi(DEPTH_BIAS, 1) -> DEPTH_BIAS", GL_DEPTH_BIAS);
    glPixelTransferf(GL_INDEX_SHIFT, 3.0f);
    log_iv("glPixelTransferf(INDEX_SHIFT, 3.0) -> INDEX_SHIFT", GL_INDEX_SHIFT);
    glPixelTransferf(GL_INDEX_OFFSET, -4.0f);
    log_iv("glPixelTransferf(INDEX_OFFSET, -4.0) -> INDEX_OFFSET", GL_INDEX_OFFSET);
    log_fv("INDEX_OFFSET as float", GL_INDEX_OFFSET);
    glPixelTransferf(GL_MAP_COLOR, 1.0f);
    log_bv("glPixelTransferf(MAP_COLOR, 1.0) -> MAP_COLOR", GL_MAP_COLOR);
    glPixelTransferi(GL_MAP_STENCIL, 1);
    log_bv("glPixelTransferi(MAP_STENCIL, 1) -> MAP_STENCIL", GL_MAP_STENCIL);
    glPixelTransferf(GL_MAP_STENCIL, 0.0f);
    log_bv("glPixelTransferf(MAP_STENCIL, 0.0) -> MAP_STENCIL", GL_MAP_STENCIL);
    glGetIntegerv(GL_RED_SCALE, &i);
    log_printf("RED_SCALE 2 as integer: %d\n", i);
    glGetIntegerv(GL_MAP_COLOR, &i);
    log_printf("MAP_COLOR as integer: %d\n", i);
    reset_transfer();
    log_error("PixelTransferi/f error");

    glPixelTransferf(GL_RED_SCALE, 1.5f);
    glBegin(GL_POINTS);
    glPixelTransferf(GL_RED_SCALE, 3.0f);
    glEnd();
    log_error("glPixelTransferf inside Begin/End");
    log_fv("RED_SCALE after the call inside Begin/End", GL_RED_SCALE);
    glBegin(GL_POINTS);
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 1, m1);
    glEnd();
    log_error("glPixelMapfv inside Begin/End");
    reset_transfer();
    glPixelTransferf(GL_PIXEL_MAP_R_TO_R, 1.0f);
    log_error("glPixelTransferf(GL_PIXEL_MAP_R_TO_R)");
    glPixelTransferi(0x1234, 1);
    log_error("glPixelTransferi(0x1234)");
    glPixelTransferf(GL_UNPACK_ALIGNMENT, 1.0f);
    log_error("glPixelTransferf(GL_UNPACK_ALIGNMENT)");

    m[0] = 0.25f; m[1] = 0.5f; m[2] = 0.75f; m[3] = 1.0f;
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 4, m);
    glGetError();
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 0, m);
    log_error("glPixelMapfv size 0");
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, -1, m);
    log_error("glPixelMapfv size -1");
    {
        static GLfloat big[300];
        GLint mx = 256;
        glGetIntegerv(GL_MAX_PIXEL_MAP_TABLE, &mx);
        if (mx < 299) {
            glPixelMapfv(GL_PIXEL_MAP_R_TO_R, mx + 1, big);
            log_error("glPixelMapfv size MAX+1");
        } else {
            log_printf("glPixelMapfv size MAX+1: skipped\n");
        }
    }
    log_iv("R_TO_R size after the bad sizes", GL_PIXEL_MAP_R_TO_R_SIZE);
    glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 3, m);
    log_error("glPixelMapfv S_TO_S size 3");
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 3, m);
    log_error("glPixelMapfv I_TO_R size 3");
    /* Not logged: glPixelMapfv(GL_PIXEL_MAP_I_TO_I, 6, m). The spec
     * requires a power of two for every index-addressed table, I_TO_I
     * included (swgl: GL_INVALID_VALUE); Mesa 22 accepts it. */
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 3, m);
    log_error("glPixelMapfv R_TO_R size 3");
    log_iv("R_TO_R size after size 3", GL_PIXEL_MAP_R_TO_R_SIZE);
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R_SIZE, 1, m1);
    log_error("glPixelMapfv(GL_PIXEL_MAP_R_TO_R_SIZE)");
    glPixelMapfv(0x1234, 1, m1);
    log_error("glPixelMapfv(0x1234)");
    glPixelMapuiv(GL_RED_SCALE, 1, (const GLuint *)m1);
    log_error("glPixelMapuiv(GL_RED_SCALE)");
    glGetPixelMapfv(0x1234, m);
    log_error("glGetPixelMapfv(0x1234)");

    /* glPush/PopAttrib(GL_PIXEL_MODE_BIT). */
    reset_transfer();
    m[0] = 0.0f; m[1] = 1.0f;
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 2, m);
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.125f);
    glPixelTransferi(GL_INDEX_SHIFT, 2);
    glReadBuffer(GL_FRONT);
    glPushAttrib(GL_PIXEL_MODE_BIT);
    glPixelTransferf(GL_RED_SCALE, 3.0f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.5f);
    glPixelTransferi(GL_INDEX_SHIFT, -1);
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
    m[0] = 1.0f; m[1] = 0.5f; m[2] = 0.25f; m[3] = 0.0f;
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 4, m);
    glReadBuffer(GL_FRONT_LEFT);
    log_fv("inside push: RED_SCALE", GL_RED_SCALE);
    log_bv("inside push: MAP_COLOR", GL_MAP_COLOR);
    glPopAttrib();
    log_error("Push/PopAttrib(GL_PIXEL_MODE_BIT) error");
    log_fv("after pop: RED_SCALE", GL_RED_SCALE);
    log_fv("after pop: DEPTH_BIAS", GL_DEPTH_BIAS);
    log_iv("after pop: INDEX_SHIFT", GL_INDEX_SHIFT);
    log_bv("after pop: MAP_COLOR", GL_MAP_COLOR);
    glGetIntegerv(GL_READ_BUFFER, &i);
    log_printf("after pop: READ_BUFFER: %s\n", buf_name(i));
    log_iv("after pop: R_TO_R size (the table is in no attribute group)", GL_PIXEL_MAP_R_TO_R_SIZE);
    memset(m, 0, sizeof m);
    glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, m);
    log_floats_n("after pop: R_TO_R entries 0-1", m, 2);
    reset_transfer();
    f = 0;
    (void)f;
    log_error("api section error");
}

int main(int argc, char **argv)
{
    test_init(argc, argv, W, H);
    ortho_pixels();
    glDisable(GL_DITHER);
    section_initial();
    section_draw_scale_bias();
    section_read_scale_bias();
    section_map_color();
    section_copy_pixels();
    section_tex_image();
    section_depth();
    section_stencil();
    section_api();
    /* Final frame: a summary image of a few of the results above. */
    clear_all();
    reset_transfer();
    draw_img(0, 0);
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_BLUE_BIAS, 0.5f);
    draw_img(0, 1);
    reset_transfer();
    glPixelTransferf(GL_GREEN_SCALE, -1.0f);
    glPixelTransferf(GL_GREEN_BIAS, 1.0f);
    glPixelTransferf(GL_ALPHA_BIAS, 0.5f);
    glPixelZoom(4.0f, 4.0f);
    draw_img(4, 8);
    glPixelZoom(1.0f, 1.0f);
    reset_transfer();
    log_error("final frame error");
    finish_frame();
    return test_finish();
}
