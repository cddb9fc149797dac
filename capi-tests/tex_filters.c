/* Texture filtering and level-of-detail selection. Twelve 64x64 panels
 * (bottom row left to right, then the middle row, then the top row):
 *
 *  0-5  a receding floor in perspective (gluPerspective + gluLookAt) with a
 *       64x64 mipmapped checkerboard whose seven levels have distinct colours
 *       (level 0 red, 1 green, 2 blue, 3 yellow, 4 magenta, 5 cyan, 6 white,
 *       in pastel shades; checks of 8 >> level texels, at least 1, in the
 *       full shade and at 60 %: adjacent levels differ moderately, so that
 *       llvmpipe's approximate log2 of rho (exact only at powers of two, up
 *       to 0.09 off in between) changes a blend by a few levels only),
 *       under GL_TEXTURE_MIN_FILTER NEAREST, LINEAR,
 *       NEAREST_MIPMAP_NEAREST, LINEAR_MIPMAP_NEAREST, NEAREST_MIPMAP_LINEAR
 *       and LINEAR_MIPMAP_LINEAR (GL_TEXTURE_MAG_FILTER LINEAR);
 *  6-7  magnification of an 8x8 texture of per-texel colours on a slightly
 *       rotated quad, GL_TEXTURE_MAG_FILTER NEAREST then LINEAR.
 *
 * Panels 8-11 are grids of small screen-aligned quads, each with a constant
 * level of detail: a quad of P pixels whose s and t span P * 2^L / 64 has
 * rho = 2^L texels per pixel, so lambda = L before any bias or clamp. The
 * texture has solid levels in the colours above, so each quad shows which
 * level (or which blend of two levels) was selected. Every final lambda
 * stays at least 0.15 from a level switch (x.5 for *_MIPMAP_NEAREST), and no
 * lambda lies in (0, 0.5], where the switch-over point c of the spec
 * decides. GL_TEXTURE_MAG_FILTER is NEAREST, so c = 0.
 *  8  GL_TEXTURE_LOD_BIAS of the texture unit (glTexEnv with
 *     GL_TEXTURE_FILTER_CONTROL) and of the texture object (glTexParameter),
 *     summed; a bias that turns minification into magnification and back;
 *  9  GL_TEXTURE_MIN_LOD / GL_TEXTURE_MAX_LOD, including a clamp that makes
 *     a magnified quad minified (lambda is clamped before the
 *     magnification test) and one that does the opposite; blends under
 *     LINEAR_MIPMAP_LINEAR;
 * 10  GL_TEXTURE_BASE_LEVEL / GL_TEXTURE_MAX_LEVEL (lambda is measured in
 *     texels of the base level); a texture with only
 *     levels 2..6 is complete with BASE_LEVEL 2; with BASE_LEVEL 0 it is
 *     incomplete and the quad is drawn as if texturing were disabled (its
 *     grey primary colour);
 * 11  GL_GENERATE_MIPMAP: level 0 of four quadrant colours, the generated
 *     level 2 (the quadrants) and level 6 (their mean), then the same after
 *     glTexSubImage2D changed a quadrant (the levels are regenerated).
 * The log has the state queried back. */
#include "common.h"

static const float level_rgb[7][3] = {
    {0.95f, 0.2f, 0.15f}, {0.2f, 0.85f, 0.2f}, {0.2f, 0.35f, 1.0f}, {0.95f, 0.9f, 0.2f},
    {0.9f, 0.25f, 0.9f},  {0.2f, 0.9f, 0.9f},  {0.95f, 0.95f, 0.95f}};

static unsigned char to_ub(float v)
{
    return (unsigned char)(v * 255.0f + 0.5f);
}

/* Level `level` (size `size`) of a 64x64 mipmap: checks of `check` texels
 * in a pastel shade of the level colour, full and at 60 %, or (check 0) the
 * solid level colour. */
static void level_image(int level, int size, int check)
{
    unsigned char *px = (unsigned char *)malloc((size_t)size * size * 4);
    int x, y;
    for (y = 0; y < size; y++)
        for (x = 0; x < size; x++) {
            unsigned char *p = px + (y * size + x) * 4;
            float k = (check > 0 && ((x / check + y / check) & 1)) ? 0.6f : 1.0f;
            float pastel = check > 0 ? 0.5f : 1.0f, lift = check > 0 ? 0.45f : 0.0f;
            p[0] = to_ub((lift + pastel * level_rgb[level][0]) * k);
            p[1] = to_ub((lift + pastel * level_rgb[level][1]) * k);
            p[2] = to_ub((lift + pastel * level_rgb[level][2]) * k);
            p[3] = 255;
        }
    glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    free(px);
}

static void mipmap_levels(int first, int checkered)
{
    int level;
    for (level = first; level <= 6; level++) {
        int check = 8 >> level;
        level_image(level, 64 >> level, checkered ? (check < 1 ? 1 : check) : 0);
    }
}

static void panel(int i)
{
    glViewport((i % 4) * 64, (i / 4) * 64, 64, 64);
}

static void ortho_panel(int i)
{
    panel(i);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 64.0, 0.0, 64.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* A floor y = 0 from z = -0.6 to z = -22, two units of x per repetition of
 * the texture in s and in t. */
static void floor_panel(int i)
{
    panel(i);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(55.0, 1.0, 0.1, 50.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.031, 0.85, 0.0, 0.0, 0.0, -4.0, 0.0, 1.0, 0.0);
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_QUADS);
    glTexCoord2f(-0.625f + 0.013f, 0.3f);
    glVertex3f(-5.0f, 0.0f, -0.6f);
    glTexCoord2f(0.625f + 0.013f, 0.3f);
    glVertex3f(5.0f, 0.0f, -0.6f);
    glTexCoord2f(0.625f + 0.013f, 11.0f);
    glVertex3f(5.0f, 0.0f, -22.0f);
    glTexCoord2f(-0.625f + 0.013f, 11.0f);
    glVertex3f(-5.0f, 0.0f, -22.0f);
    glEnd();
}

/* A 13x13 quad in cell (cx, cy) of a 4x4 grid of 16-pixel cells, with
 * lambda = L (64-texel base level). */
static void lod_quad(int cx, int cy, float L)
{
    const float p = 13.0f;
    float x0 = cx * 16 + 1.37f, y0 = cy * 16 + 1.21f;
    float span = p * powf(2.0f, L) / 64.0f;
    float s0 = 0.0137f, t0 = 0.0213f;
    glBegin(GL_QUADS);
    glTexCoord2f(s0, t0);
    glVertex2f(x0, y0);
    glTexCoord2f(s0 + span, t0);
    glVertex2f(x0 + p, y0);
    glTexCoord2f(s0 + span, t0 + span);
    glVertex2f(x0 + p, y0 + p);
    glTexCoord2f(s0, t0 + span);
    glVertex2f(x0, y0 + p);
    glEnd();
}

static void min_filter(GLenum f)
{
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLint)f);
}

static void unit_bias(float b)
{
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, b);
}

static void log_param_f(const char *name, GLenum pname)
{
    GLfloat v[1] = {-99.0f};
    glGetTexParameterfv(GL_TEXTURE_2D, pname, v);
    log_floats(name, v, 1);
}

static void log_param_i(const char *name, GLenum pname)
{
    GLint v[1] = {-99};
    glGetTexParameteriv(GL_TEXTURE_2D, pname, v);
    log_printf("%s: %d\n", name, v[0]);
}

int main(int argc, char **argv)
{
    static const GLenum mins[6] = {GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST,
                                   GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST_MIPMAP_LINEAR,
                                   GL_LINEAR_MIPMAP_LINEAR};
    GLuint tex[6];
    GLfloat fv[4];
    GLint iv[4];
    int i;
    test_init(argc, argv, 256, 192);
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glGenTextures(6, tex);
    glEnable(GL_TEXTURE_2D);

    /* 0-5: the six minification filters on the floor. */
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    mipmap_levels(0, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    for (i = 0; i < 6; i++) {
        min_filter(mins[i]);
        floor_panel(i);
    }

    /* 6-7: magnification of an 8x8 texture. */
    {
        unsigned char px[8 * 8 * 4];
        int x, y;
        for (y = 0; y < 8; y++)
            for (x = 0; x < 8; x++) {
                unsigned char *p = px + (y * 8 + x) * 4;
                p[0] = (unsigned char)(x * 36);
                p[1] = (unsigned char)(y * 36);
                p[2] = (unsigned char)(((x + y) & 1) ? 230 : 40);
                p[3] = (unsigned char)(255 - x * 10);
            }
        glBindTexture(GL_TEXTURE_2D, tex[1]);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        for (i = 0; i < 2; i++) {
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, i ? GL_LINEAR : GL_NEAREST);
            ortho_panel(6 + i);
            glTranslatef(32.0f, 32.0f, 0.0f);
            glRotatef(7.3f, 0.0f, 0.0f, 1.0f);
            glColor3f(1.0f, 1.0f, 1.0f);
            glBegin(GL_QUADS);
            glTexCoord2f(0.0f, 0.0f);
            glVertex2f(-27.3f, -27.1f);
            glTexCoord2f(1.0f, 0.0f);
            glVertex2f(27.2f, -27.1f);
            glTexCoord2f(1.0f, 1.0f);
            glVertex2f(27.2f, 27.4f);
            glTexCoord2f(0.0f, 1.0f);
            glVertex2f(-27.3f, 27.4f);
            glEnd();
        }
    }

    /* The solid-level texture of panels 8-10. */
    glBindTexture(GL_TEXTURE_2D, tex[2]);
    mipmap_levels(0, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glColor3f(1.0f, 1.0f, 1.0f);

    /* 8: LOD bias. Row 0 (bottom): unit bias 0, +1, -1 (lambda 0.2: still
     * minified, level 0), +2.4. Row 1: object bias +1; object +1 and unit
     * +1; object -1 and unit +2; object 2 and unit 1.6. Row 2 under
     * LINEAR_MIPMAP_LINEAR with L = 1 (rho exactly 2, so the fraction comes
     * from the bias alone; llvmpipe's approximate log2 is exact there):
     * unit bias +0.7 (1.7: 30 % level 1, 70 % level 2), -0.7 (0.3), object
     * -0.4 (0.6). Row 3 (nearest mipmap): unit bias -2
     * (lambda -0.8: magnified, level 0) and a magnified quad (lambda -1.3)
     * minified by a bias of +3 (1.7: level 2). */
    ortho_panel(8);
    min_filter(GL_NEAREST_MIPMAP_NEAREST);
    unit_bias(0.0f);
    lod_quad(0, 0, 1.2f);
    unit_bias(1.0f);
    lod_quad(1, 0, 1.2f);
    unit_bias(-1.0f);
    lod_quad(2, 0, 1.2f);
    unit_bias(2.4f);
    lod_quad(3, 0, 1.2f);
    unit_bias(0.0f);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, 1.0f);
    lod_quad(0, 1, 1.2f);
    unit_bias(1.0f);
    lod_quad(1, 1, 1.2f);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, -1.0f);
    unit_bias(2.0f);
    lod_quad(2, 1, 1.2f);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, 2.0f);
    unit_bias(1.6f);
    lod_quad(3, 1, 1.2f);
    glGetTexEnvfv(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, fv);
    log_floats("unit GL_TEXTURE_LOD_BIAS", fv, 1);
    log_param_f("object GL_TEXTURE_LOD_BIAS", GL_TEXTURE_LOD_BIAS);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, 0.0f);
    min_filter(GL_LINEAR_MIPMAP_LINEAR);
    unit_bias(0.7f);
    lod_quad(0, 2, 1.0f);
    unit_bias(-0.7f);
    lod_quad(1, 2, 1.0f);
    unit_bias(0.0f);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, -0.4f);
    lod_quad(2, 2, 1.0f);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, 0.0f);
    min_filter(GL_NEAREST_MIPMAP_NEAREST);
    unit_bias(-2.0f);
    lod_quad(0, 3, 1.2f);
    unit_bias(3.0f);
    lod_quad(1, 3, -1.3f);
    unit_bias(0.0f);

    /* 9: MIN_LOD / MAX_LOD. Row 0: lambda 0.8 with MIN_LOD 2.3 (level 2);
     * 4.2 with MAX_LOD 1.2 (level 1); -1.5 (magnified) with MIN_LOD 3
     * (minified, level 3); 5.8 with MAX_LOD -0.6 (magnified, level 0).
     * Row 1 under LINEAR_MIPMAP_LINEAR: MIN_LOD = MAX_LOD = 2.6 (60 % level
     * 3); lambda 0.7 with MIN_LOD 1.35; lambda 3.7 with MAX_LOD 3.2. */
    ortho_panel(9);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, 2.3f);
    lod_quad(0, 0, 0.8f);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, -1000.0f);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 1.2f);
    lod_quad(1, 0, 4.2f);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 1000.0f);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, 3.0f);
    lod_quad(2, 0, -1.5f);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, -1000.0f);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, -0.6f);
    lod_quad(3, 0, 5.8f);
    min_filter(GL_LINEAR_MIPMAP_LINEAR);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, 2.6f);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 2.6f);
    lod_quad(0, 1, 0.9f);
    log_param_f("GL_TEXTURE_MIN_LOD", GL_TEXTURE_MIN_LOD);
    log_param_f("GL_TEXTURE_MAX_LOD", GL_TEXTURE_MAX_LOD);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 1000.0f);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, 1.35f);
    lod_quad(1, 1, 0.7f);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, -1000.0f);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 3.2f);
    lod_quad(2, 1, 3.7f);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 1000.0f);
    min_filter(GL_NEAREST_MIPMAP_NEAREST);

    /* 10: BASE_LEVEL / MAX_LEVEL. rho is measured in texels of the base
     * level, so with BASE_LEVEL 2 (16x16) lambda is L - 2. Row 0, BASE_LEVEL
     * 2: L = 2.8 (lambda 0.8: level 3), 1.0 (lambda -1, magnified: level 2),
     * 4.7 (lambda 2.7: level 5), 8.2 (lambda 6.2, beyond the last level: 6).
     * Row 1, MAX_LEVEL 1: L = 4.2 (level 1), 0.8 (level 1), -0.7 (level 0);
     * BASE_LEVEL 1 with MAX_LEVEL 3 and L = 5 (lambda 4: level 3). Row 2:
     * levels 2..6 only, BASE_LEVEL 2, L = 3.2 (level 3), L = 0.8 (magnified:
     * level 2); the same texture with BASE_LEVEL 0 is incomplete: the grey
     * primary colour. */
    ortho_panel(10);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 2);
    lod_quad(0, 0, 2.8f);
    lod_quad(1, 0, 1.0f);
    lod_quad(2, 0, 4.7f);
    lod_quad(3, 0, 8.2f);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 1);
    lod_quad(0, 1, 4.2f);
    lod_quad(1, 1, 0.8f);
    lod_quad(2, 1, -0.7f);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 3);
    lod_quad(3, 1, 5.0f);
    log_param_i("GL_TEXTURE_BASE_LEVEL", GL_TEXTURE_BASE_LEVEL);
    log_param_i("GL_TEXTURE_MAX_LEVEL", GL_TEXTURE_MAX_LEVEL);
    glBindTexture(GL_TEXTURE_2D, tex[3]);
    mipmap_levels(2, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 2);
    lod_quad(0, 2, 3.2f);
    lod_quad(1, 2, 0.8f);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
    glColor3f(0.5f, 0.5f, 0.5f);
    lod_quad(2, 2, 3.2f);
    glColor3f(1.0f, 1.0f, 1.0f);

    /* 11: GL_GENERATE_MIPMAP. Level 0: bottom-left red, bottom-right green,
     * top-left blue, top-right yellow. Row 0: level 2 (lambda 2.2, the whole
     * texture on one quad) and level 6 (lambda 6.3, the mean); row 1: the
     * same after the top-left quadrant became white. */
    ortho_panel(11);
    glBindTexture(GL_TEXTURE_2D, tex[4]);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    {
        unsigned char *px = (unsigned char *)malloc(64 * 64 * 4);
        int x, y;
        for (y = 0; y < 64; y++)
            for (x = 0; x < 64; x++) {
                unsigned char *p = px + (y * 64 + x) * 4;
                int right = x >= 32, top = y >= 32;
                p[0] = (unsigned char)((!top && !right) || (top && right) ? 255 : 0);
                p[1] = (unsigned char)(right ? 255 : 0);
                p[2] = (unsigned char)(top && !right ? 255 : 0);
                p[3] = 255;
            }
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
        glGetTexLevelParameteriv(GL_TEXTURE_2D, 6, GL_TEXTURE_WIDTH, iv);
        log_printf("generated level 6 width: %d\n", iv[0]);
        log_param_i("GL_GENERATE_MIPMAP", GL_GENERATE_MIPMAP);
        {
            /* Span 1 at lambda 2.2: the whole texture. */
            float p = 64.0f / powf(2.0f, 2.2f);
            float x0 = 2.37f, y0 = 1.21f;
            for (i = 0; i < 2; i++) {
                float yy = y0 + 32.0f * i;
                glBegin(GL_QUADS);
                glTexCoord2f(0.0f, 0.0f);
                glVertex2f(x0, yy);
                glTexCoord2f(1.0f, 0.0f);
                glVertex2f(x0 + p, yy);
                glTexCoord2f(1.0f, 1.0f);
                glVertex2f(x0 + p, yy + p);
                glTexCoord2f(0.0f, 1.0f);
                glVertex2f(x0, yy + p);
                glEnd();
                lod_quad(2, 2 * i, 6.3f);
                if (i == 0) {
                    for (y = 0; y < 32; y++)
                        for (x = 0; x < 32; x++) {
                            unsigned char *q = px + (y * 32 + x) * 4;
                            q[0] = q[1] = q[2] = q[3] = 255;
                        }
                    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 32, 32, 32, GL_RGBA, GL_UNSIGNED_BYTE, px);
                }
            }
        }
        free(px);
    }

    glGetFloatv(GL_MAX_TEXTURE_LOD_BIAS, fv);
    log_printf("GL_MAX_TEXTURE_LOD_BIAS at least 2: %s\n", fv[0] >= 2.0f ? "yes" : "no");
    log_error("error");
    finish_frame();
    return test_finish();
}
