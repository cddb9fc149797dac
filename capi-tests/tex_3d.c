/* 3D textures (EXT_texture3D, core in OpenGL 1.2). An 8x8x4 RGBA texture
 * whose four slices have distinct hues (red, green, blue, yellow), each with
 * a gradient in s and a checker in t, so a slice and the position in it
 * both show. A 256x128 image of 32x32 cells (rows from the top), each a
 * quad with s and t from 0 to 1:
 *  row 0, GL_NEAREST, r constant per quad: the slice centres 0.125, 0.375,
 *         0.625, 0.875, then 0.30, 0.56, 0.81 and 1.10 (GL_REPEAT in r:
 *         slice 0);
 *  row 1, the same with GL_LINEAR: centres give one slice, the others a
 *         blend of two (1.10 and the REPEAT wrap blend slices 3 and 0);
 *  row 2, r from -0.2 to 1.2 across each quad (left to right): NEAREST
 *         and LINEAR with GL_REPEAT, then with GL_CLAMP_TO_EDGE in r; then
 *         r from -0.2 to 1.2 bottom to top under NEAREST, LINEAR with
 *         CLAMP_TO_EDGE, a quad with r = 0.7 but s, t, r rotated by the
 *         texture matrix, and one with GL_CLAMP_TO_BORDER in r (the border
 *         colour beyond the first and last slice);
 *  row 3, after glTexSubImage3D replaced the box x 2..5, y 1..6 of slices
 *         1 and 2 with white (before any glFinish: the earlier quads still
 *         show the old texels): the four slice centres again (NEAREST);
 *         then a mipmapped 3D texture (levels 8x8x4, 4x4x2, 2x2x1, 1x1x1 in
 *         four solid colours) on quads with lambda 0.2, 1.3, 2.2 and 3.4
 *         (GL_NEAREST_MIPMAP_NEAREST), whose rho comes from s and t.
 * The log has the 3D texture state (sizes, wrap r, limits). */
#include "common.h"

static const float slice_rgb[4][3] = {{0.9f, 0.2f, 0.15f}, {0.2f, 0.8f, 0.25f}, {0.2f, 0.3f, 0.95f},
                                      {0.9f, 0.85f, 0.15f}};

static void make_3d(void)
{
    unsigned char px[4 * 8 * 8 * 4];
    int x, y, z;
    for (z = 0; z < 4; z++)
        for (y = 0; y < 8; y++)
            for (x = 0; x < 8; x++) {
                unsigned char *p = px + ((z * 8 + y) * 8 + x) * 4;
                float k = (0.4f + 0.075f * x) * (((y / 2) & 1) ? 0.75f : 1.0f);
                p[0] = (unsigned char)(255.0f * slice_rgb[z][0] * k + 0.5f);
                p[1] = (unsigned char)(255.0f * slice_rgb[z][1] * k + 0.5f);
                p[2] = (unsigned char)(255.0f * slice_rgb[z][2] * k + 0.5f);
                p[3] = (unsigned char)(255 - 40 * z - 5 * y);
            }
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 8, 8, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
}

static void filter(GLenum f)
{
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, (GLint)f);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, (GLint)f);
}

/* Cell (col, row), rows from the top; r at the four corners (bottom-left,
 * bottom-right, top-right, top-left), s and t spanning `span`. */
static void cell(int col, int row, float r0, float r1, float r2, float r3, float span)
{
    float x0 = col * 32 + 2.37f, y0 = 128 - (row + 1) * 32 + 2.21f, e = 27.3f;
    glBegin(GL_QUADS);
    glTexCoord3f(0.0f, 0.0f, r0);
    glVertex2f(x0, y0);
    glTexCoord3f(span, 0.0f, r1);
    glVertex2f(x0 + e, y0);
    glTexCoord3f(span, span, r2);
    glVertex2f(x0 + e, y0 + e);
    glTexCoord3f(0.0f, span, r3);
    glVertex2f(x0, y0 + e);
    glEnd();
}

static void cell_r(int col, int row, float r)
{
    cell(col, row, r, r, r, r, 1.0f);
}

int main(int argc, char **argv)
{
    static const float rs[8] = {0.125f, 0.375f, 0.625f, 0.875f, 0.30f, 0.56f, 0.81f, 1.10f};
    static const GLfloat border[4] = {1.0f, 1.0f, 1.0f, 0.5f};
    GLuint tex[2];
    GLint iv[3];
    int i, f;
    test_init(argc, argv, 256, 128);
    ortho_pixels();
    glClearColor(0.05f, 0.05f, 0.05f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    glGenTextures(2, tex);
    glBindTexture(GL_TEXTURE_3D, tex[0]);
    make_3d();
    glEnable(GL_TEXTURE_3D);

    /* Rows 0 and 1. */
    for (f = 0; f < 2; f++) {
        filter(f ? GL_LINEAR : GL_NEAREST);
        for (i = 0; i < 8; i++)
            cell_r(i, f, rs[i]);
    }

    /* Row 2. */
    for (i = 0; i < 4; i++) {
        filter(i & 1 ? GL_LINEAR : GL_NEAREST);
        glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, i < 2 ? GL_REPEAT : GL_CLAMP_TO_EDGE);
        cell(i, 2, -0.2f, 1.2f, 1.2f, -0.2f, 1.0f);
    }
    filter(GL_NEAREST);
    cell(4, 2, -0.2f, -0.2f, 1.2f, 1.2f, 1.0f);
    filter(GL_LINEAR);
    cell(5, 2, -0.2f, -0.2f, 1.2f, 1.2f, 1.0f);
    glMatrixMode(GL_TEXTURE);
    glTranslatef(0.5f, 0.5f, 0.5f);
    glRotatef(90.0f, 0.0f, 1.0f, 0.0f); /* (s, t, r) -> (r, t, -s) about the centre */
    glTranslatef(-0.5f, -0.5f, -0.5f);
    glMatrixMode(GL_MODELVIEW);
    cell_r(6, 2, 0.7f);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_BORDER);
    glTexParameterfv(GL_TEXTURE_3D, GL_TEXTURE_BORDER_COLOR, border);
    cell(7, 2, -0.2f, -0.2f, 1.2f, 1.2f, 1.0f);
    glGetTexParameteriv(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, iv);
    log_printf("GL_TEXTURE_WRAP_R is GL_CLAMP_TO_BORDER: %s\n", iv[0] == GL_CLAMP_TO_BORDER ? "yes" : "no");
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_REPEAT);

    /* Row 3: glTexSubImage3D, then the slice centres again. */
    {
        unsigned char white[2 * 6 * 4 * 4];
        memset(white, 255, sizeof white);
        glTexSubImage3D(GL_TEXTURE_3D, 0, 2, 1, 1, 4, 6, 2, GL_RGBA, GL_UNSIGNED_BYTE, white);
    }
    filter(GL_NEAREST);
    for (i = 0; i < 4; i++)
        cell_r(i, 3, rs[i]);
    glGetTexLevelParameteriv(GL_TEXTURE_3D, 0, GL_TEXTURE_WIDTH, iv);
    glGetTexLevelParameteriv(GL_TEXTURE_3D, 0, GL_TEXTURE_HEIGHT, iv + 1);
    glGetTexLevelParameteriv(GL_TEXTURE_3D, 0, GL_TEXTURE_DEPTH, iv + 2);
    log_printf("level 0: %d x %d x %d\n", iv[0], iv[1], iv[2]);

    /* The mipmapped 3D texture. */
    {
        static const unsigned char level_rgba[4][4] = {
            {230, 60, 50, 255}, {60, 210, 70, 255}, {50, 90, 230, 255}, {230, 220, 60, 255}};
        unsigned char px[8 * 8 * 4 * 4];
        int level;
        static const float lambdas[4] = {0.2f, 1.3f, 2.2f, 3.4f};
        glBindTexture(GL_TEXTURE_3D, tex[1]);
        for (level = 0; level < 4; level++) {
            int w = 8 >> level, d = 4 >> level, n;
            if (d < 1)
                d = 1;
            for (n = 0; n < w * w * d; n++)
                memcpy(px + n * 4, level_rgba[level], 4);
            glTexImage3D(GL_TEXTURE_3D, level, GL_RGBA, w, w, d, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
        }
        glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
        glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        for (i = 0; i < 4; i++) {
            /* 27.3 pixels covering span * 8 texels: rho = 2^lambda. */
            float span = 27.3f * powf(2.0f, lambdas[i]) / 8.0f;
            cell(4 + i, 3, 0.4f, 0.4f, 0.4f, 0.4f, span);
        }
        glGetTexLevelParameteriv(GL_TEXTURE_3D, 3, GL_TEXTURE_DEPTH, iv);
        log_printf("mipmap level 3 depth: %d\n", iv[0]);
    }
    glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, iv);
    log_printf("GL_MAX_3D_TEXTURE_SIZE at least 16: %s\n", iv[0] >= 16 ? "yes" : "no");
    glGetIntegerv(GL_TEXTURE_BINDING_3D, iv);
    log_printf("GL_TEXTURE_BINDING_3D is the second texture: %s\n", iv[0] == (GLint)tex[1] ? "yes" : "no");
    log_error("error");
    finish_frame();
    return test_finish();
}
