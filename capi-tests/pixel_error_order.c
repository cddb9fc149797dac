/* The error each pixel-rectangle command reports when several apply (the
 * spec names the errors, not their order; Mesa's order is followed): a
 * negative size, a bad type, a packed type that does not fit the format
 * (an invalid format included), a bad format, for glReadPixels,
 * glDrawPixels, glTexImage1D/2D/3D, glTexSubImage2D and glGetTexImage
 * (with and without a defined level). Log only. */
#include "common.h"

static unsigned char px[65536];

#define NCASES 7
static const GLenum fmts[NCASES] = {0x1234, GL_RGB, 0x1234, GL_RGB, GL_RGBA, 0x1234, GL_LUMINANCE};
static const GLenum types[NCASES] = {GL_UNSIGNED_SHORT_4_4_4_4, GL_UNSIGNED_SHORT_4_4_4_4, 0x1234, 0x1234, GL_BITMAP, GL_UNSIGNED_BYTE, GL_UNSIGNED_INT_8_8_8_8};

static void report(const char *what, int k)
{
    log_printf("%s format 0x%04x type 0x%04x: 0x%04x\n", what, fmts[k], types[k], glGetError());
}

int main(int argc, char **argv)
{
    int k, sz;
    GLuint tex[2];
    test_init(argc, argv, 16, 16);
    glClear(GL_COLOR_BUFFER_BIT);
    glGenTextures(2, tex);
    for (sz = 1; sz >= -1; sz -= 2) {
        log_printf("size %d\n", sz);
        for (k = 0; k < NCASES; k++) {
            glReadPixels(0, 0, sz, 1, fmts[k], types[k], px);
            report("glReadPixels", k);
            glDrawPixels(sz, 1, fmts[k], types[k], px);
            report("glDrawPixels", k);
            glBindTexture(GL_TEXTURE_1D, tex[0]);
            glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, sz, 0, fmts[k], types[k], px);
            report("glTexImage1D", k);
            glBindTexture(GL_TEXTURE_2D, tex[1]);
            glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, sz, 1, 0, fmts[k], types[k], px);
            report("glTexImage2D", k);
            glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, sz, 1, 1, 0, fmts[k], types[k], px);
            report("glTexImage3D", k);
        }
    }
    /* A defined level, then the sub-image and read-back commands. */
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    log_error("defined level");
    for (k = 0; k < NCASES; k++) {
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, fmts[k], types[k], px);
        report("glTexSubImage2D", k);
        glGetTexImage(GL_TEXTURE_2D, 0, fmts[k], types[k], px);
        report("glGetTexImage", k);
        glGetTexImage(GL_TEXTURE_2D, 5, fmts[k], types[k], px);
        report("glGetTexImage of an undefined level", k);
    }
    glDeleteTextures(2, tex);
    finish_frame();
    return test_finish();
}
