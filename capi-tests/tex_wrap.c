/* Texture wrap modes. Each 48x48 panel holds a quad whose s and t run from
 * -1.5 to 2.5 (four periods of the texture), so every mode shows its
 * behaviour left of 0, inside [0, 1] and right of 1. The 2D texture is 4x4
 * with distinct texel colours and alphas (an asymmetric pattern, so mirrored
 * and clamped periods are told apart); the border colour is (1, 1, 1,
 * 0.35). Rows of the 240x256 image, from the top:
 *  row 0: GL_NEAREST with GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE,
 *         GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT (the same mode in s and t);
 *  row 1: the same with GL_LINEAR (GL_CLAMP blends the edge texels with the
 *         border colour; GL_CLAMP_TO_BORDER fades to it);
 *  row 2: different modes in s and t: REPEAT / CLAMP_TO_BORDER (NEAREST),
 *         MIRRORED_REPEAT / CLAMP, CLAMP_TO_EDGE / MIRRORED_REPEAT,
 *         CLAMP_TO_BORDER / REPEAT, CLAMP / CLAMP_TO_EDGE (LINEAR);
 *  row 3: a 4x4 texture with a one-texel border (6x6 texels given, the
 *         border texels magenta) under modes that never sample the border:
 *         REPEAT NEAREST, REPEAT LINEAR, CLAMP_TO_EDGE LINEAR,
 *         MIRRORED_REPEAT LINEAR, CLAMP NEAREST -- it must look like the
 *         borderless texture (the border texels are skipped when the image
 *         is unpacked);
 *  bottom: ten strips with an 8-texel 1D texture, s from -1.5 to 2.5: the
 *         five modes with NEAREST (top five strips) and LINEAR.
 * (Mesa drops texture borders, so the cases that would sample border texels
 * -- CLAMP with LINEAR, CLAMP_TO_BORDER on a bordered texture -- are not
 * drawn, and its GL_TEXTURE_WIDTH and GL_TEXTURE_BORDER, which Mesa reports
 * as 4 and 0 instead of 6 and 1, are not logged.) The log has the wrap state queried back. */
#include "common.h"

static const GLenum modes[5] = {GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER,
                                GL_MIRRORED_REPEAT};

static void texel(unsigned char *p, int i, int j)
{
    p[0] = (unsigned char)(30 + 65 * i);
    p[1] = (unsigned char)(30 + 65 * j);
    p[2] = (unsigned char)(((i + j) & 1) ? 230 : 50);
    p[3] = (unsigned char)(255 - 40 * i - 10 * j);
}

static void wrap(GLenum target, GLenum s, GLenum t)
{
    glTexParameteri(target, GL_TEXTURE_WRAP_S, (GLint)s);
    glTexParameteri(target, GL_TEXTURE_WRAP_T, (GLint)t);
}

static void filter(GLenum target, GLenum f)
{
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, (GLint)f);
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, (GLint)f);
}

/* The quad of panel (col, row), rows counted from the top of the image. */
static void panel_quad(int col, int row)
{
    float x0 = col * 48 + 2.37f, x1 = col * 48 + 45.71f;
    float y1 = 256 - row * 48 - 2.29f, y0 = 256 - row * 48 - 45.63f;
    glBegin(GL_QUADS);
    glTexCoord2f(-1.5f, -1.5f);
    glVertex2f(x0, y0);
    glTexCoord2f(2.5f, -1.5f);
    glVertex2f(x1, y0);
    glTexCoord2f(2.5f, 2.5f);
    glVertex2f(x1, y1);
    glTexCoord2f(-1.5f, 2.5f);
    glVertex2f(x0, y1);
    glEnd();
}

int main(int argc, char **argv)
{
    static const GLfloat border_color[4] = {1.0f, 1.0f, 1.0f, 0.35f};
    unsigned char img[6 * 6 * 4];
    GLuint tex[3];
    GLint iv[4];
    GLfloat fv[4];
    int i, j, f;
    test_init(argc, argv, 240, 256);
    ortho_pixels();
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    glGenTextures(3, tex);

    /* The 4x4 texture. */
    for (j = 0; j < 4; j++)
        for (i = 0; i < 4; i++)
            texel(img + (j * 4 + i) * 4, i, j);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border_color);
    glEnable(GL_TEXTURE_2D);
    for (f = 0; f < 2; f++) {
        filter(GL_TEXTURE_2D, f ? GL_LINEAR : GL_NEAREST);
        for (i = 0; i < 5; i++) {
            wrap(GL_TEXTURE_2D, modes[i], modes[i]);
            panel_quad(i, f);
        }
    }
    wrap(GL_TEXTURE_2D, GL_REPEAT, GL_CLAMP_TO_BORDER);
    filter(GL_TEXTURE_2D, GL_NEAREST);
    panel_quad(0, 2);
    filter(GL_TEXTURE_2D, GL_LINEAR);
    wrap(GL_TEXTURE_2D, GL_MIRRORED_REPEAT, GL_CLAMP);
    panel_quad(1, 2);
    wrap(GL_TEXTURE_2D, GL_CLAMP_TO_EDGE, GL_MIRRORED_REPEAT);
    panel_quad(2, 2);
    wrap(GL_TEXTURE_2D, GL_CLAMP_TO_BORDER, GL_REPEAT);
    panel_quad(3, 2);
    wrap(GL_TEXTURE_2D, GL_CLAMP, GL_CLAMP_TO_EDGE);
    panel_quad(4, 2);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, iv);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, iv + 1);
    log_printf("2D wrap s 0x%04x t 0x%04x\n", iv[0], iv[1]);
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, fv);
    log_floats("GL_TEXTURE_BORDER_COLOR", fv, 4);

    /* The same texels with a magenta border. */
    for (j = 0; j < 6; j++)
        for (i = 0; i < 6; i++) {
            unsigned char *p = img + (j * 6 + i) * 4;
            if (i == 0 || j == 0 || i == 5 || j == 5) {
                p[0] = 255;
                p[1] = 0;
                p[2] = 255;
                p[3] = 255;
            } else {
                texel(p, i - 1, j - 1);
            }
        }
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 6, 6, 1, GL_RGBA, GL_UNSIGNED_BYTE, img);
    filter(GL_TEXTURE_2D, GL_NEAREST);
    wrap(GL_TEXTURE_2D, GL_REPEAT, GL_REPEAT);
    panel_quad(0, 3);
    filter(GL_TEXTURE_2D, GL_LINEAR);
    panel_quad(1, 3);
    wrap(GL_TEXTURE_2D, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
    panel_quad(2, 3);
    wrap(GL_TEXTURE_2D, GL_MIRRORED_REPEAT, GL_MIRRORED_REPEAT);
    panel_quad(3, 3);
    filter(GL_TEXTURE_2D, GL_NEAREST);
    wrap(GL_TEXTURE_2D, GL_CLAMP, GL_CLAMP);
    panel_quad(4, 3);
    glDisable(GL_TEXTURE_2D);

    /* The 1D texture: eight texels. */
    for (i = 0; i < 8; i++) {
        unsigned char *p = img + i * 4;
        p[0] = (unsigned char)(20 + 33 * i);
        p[1] = (unsigned char)((i & 1) ? 200 : 60);
        p[2] = (unsigned char)(235 - 30 * i);
        p[3] = (unsigned char)(120 + 19 * i);
    }
    glBindTexture(GL_TEXTURE_1D, tex[2]);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexParameterfv(GL_TEXTURE_1D, GL_TEXTURE_BORDER_COLOR, border_color);
    glEnable(GL_TEXTURE_1D);
    for (f = 0; f < 2; f++) {
        filter(GL_TEXTURE_1D, f ? GL_LINEAR : GL_NEAREST);
        for (i = 0; i < 5; i++) {
            float y0 = 60.0f - (f * 5 + i) * 6.1f - 0.23f, y1 = y0 - 4.7f;
            glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, (GLint)modes[i]);
            glBegin(GL_QUADS);
            glTexCoord1f(-1.5f);
            glVertex2f(4.37f, y1);
            glTexCoord1f(2.5f);
            glVertex2f(235.63f, y1);
            glTexCoord1f(2.5f);
            glVertex2f(235.63f, y0);
            glTexCoord1f(-1.5f);
            glVertex2f(4.37f, y0);
            glEnd();
        }
    }
    glGetTexParameteriv(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, iv);
    glGetTexParameteriv(GL_TEXTURE_1D, GL_TEXTURE_WRAP_T, iv + 1);
    log_printf("1D wrap s 0x%04x t 0x%04x (default GL_REPEAT)\n", iv[0], iv[1]);
    log_error("error");
    finish_frame();
    return test_finish();
}
