/*
 * tex_minification.c: nearest vs bilinear vs mipmapped texture filtering on
 * a checkerboard floor receding to the horizon.
 *
 * A texture is an image indexed by (s, t) in [0,1]^2. When a pixel of the
 * floor covers less than one texel (close to the eye) the texture is
 * MAGNIFIED; far away one pixel covers many texels and the texture is
 * MINIFIED. OpenGL measures this with the level of detail
 *   lambda = log2(rho),  rho = how many texels one pixel step spans
 * (lambda <= 0: magnification, lambda > 0: minification).
 *
 * Three viewports, left to right, same floor, same 64x64 checkerboard:
 *   - GL_NEAREST: each pixel takes the one texel its centre falls into.
 *     Far away, neighbouring pixels jump over many checks and the pattern
 *     breaks up into noise and moire (aliasing);
 *   - GL_LINEAR: bilinear filtering, a weighted average of the 2x2 texels
 *     around the sample point. It smooths magnified texels but, for
 *     minification, 4 texels are still far too few: the far field still
 *     aliases;
 *   - GL_LINEAR_MIPMAP_LINEAR ("trilinear"): the texture is stored as a
 *     pyramid of prefiltered images (mipmaps: 64x64, 32x32, ..., 1x1, each
 *     the 2x2 box-filtered average of the previous one, built below by
 *     hand). The level whose texels are about one pixel in size is chosen
 *     from lambda, bilinear filtering is done in the two nearest levels
 *     and the two results are blended. Far away the checks fade smoothly
 *     to their average grey instead of shimmering.
 *
 *   ./tex_minification [out.png]
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include "png_write.h"

#define PW 320 /* one panel */
#define PH 240
#define W (3 * PW)
#define H PH
#define TEX 64

/* Level 0: 8x8-texel checks, warm white and dark blue. */
static void checkerboard(unsigned char *img)
{
    for (int y = 0; y < TEX; y++)
        for (int x = 0; x < TEX; x++) {
            unsigned char *p = img + (y * TEX + x) * 4;
            int on = ((x / 8) + (y / 8)) & 1;
            p[0] = on ? 240 : 30;
            p[1] = on ? 230 : 50;
            p[2] = on ? 210 : 110;
            p[3] = 255;
        }
}

/* Upload level 0 and every smaller level, each the average of 2x2 texels
 * of the level above (a box filter), down to 1x1. */
static void upload_mipmaps(unsigned char *img)
{
    int size = TEX, level = 0;
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    while (size > 1) {
        int half = size / 2;
        for (int y = 0; y < half; y++)
            for (int x = 0; x < half; x++)
                for (int c = 0; c < 4; c++) {
                    int sum = img[((2 * y) * size + 2 * x) * 4 + c] +
                              img[((2 * y) * size + 2 * x + 1) * 4 + c] +
                              img[((2 * y + 1) * size + 2 * x) * 4 + c] +
                              img[((2 * y + 1) * size + 2 * x + 1) * 4 + c];
                    /* In place: row y of the new level is written after
                     * rows 2y and 2y+1 of the old one have been read. */
                    img[(y * half + x) * 4 + c] = (unsigned char)((sum + 2) / 4);
                }
        size = half;
        level++;
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    }
}

/* The floor y = 0, 80 x 80 units, one copy of the texture (8 checks)
 * every 4 units. */
static void floor_quad(void)
{
    glBegin(GL_QUADS);
    glTexCoord2f(-10.0f, 0.0f);  glVertex3f(-40.0f, 0.0f, 2.0f);
    glTexCoord2f(10.0f, 0.0f);   glVertex3f(40.0f, 0.0f, 2.0f);
    glTexCoord2f(10.0f, 20.0f);  glVertex3f(40.0f, 0.0f, -78.0f);
    glTexCoord2f(-10.0f, 20.0f); glVertex3f(-40.0f, 0.0f, -78.0f);
    glEnd();
}

int main(int argc, char **argv)
{
    const char *out = argc > 1 ? argv[1] : "tex_minification.png";
    static unsigned char framebuffer[W * H * 4];
    static unsigned char pixels[W * H * 4];
    static unsigned char img[TEX * TEX * 4];
    static const GLenum min_filters[3] = {GL_NEAREST, GL_LINEAR, GL_LINEAR_MIPMAP_LINEAR};
    GLuint tex[3];

    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, framebuffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "tex_minification: cannot create an OSMesa context\n");
        return 1;
    }

    /* Three texture objects with the same image; only the filters differ.
     * (The mipmapped one needs all its levels: a texture whose
     * minification filter uses mipmaps but lacks levels is "incomplete"
     * and texturing behaves as if it were disabled.) */
    glGenTextures(3, tex);
    for (int i = 0; i < 3; i++) {
        glBindTexture(GL_TEXTURE_2D, tex[i]);
        checkerboard(img);
        if (min_filters[i] == GL_LINEAR_MIPMAP_LINEAR)
            upload_mipmaps(img);
        else
            glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, TEX, TEX, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLint)min_filters[i]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER,
                        min_filters[i] == GL_NEAREST ? GL_NEAREST : GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    }

    /* GL_REPLACE: the fragment colour is the texture colour (no lighting). */
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
    glClearColor(0.55f, 0.7f, 0.9f, 1.0f); /* sky */
    glClear(GL_COLOR_BUFFER_BIT);

    for (int i = 0; i < 3; i++) {
        glViewport(i * PW, 0, PW, PH);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        gluPerspective(50.0, (double)PW / PH, 0.1, 100.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        gluLookAt(0.0, 1.5, 2.0, 0.0, 0.2, -6.0, 0.0, 1.0, 0.0);
        glBindTexture(GL_TEXTURE_2D, tex[i]);
        floor_quad();
    }

    glFinish();
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    OSMesaDestroyContext(ctx);
    return png_write_rgba(out, W, H, pixels, 1) == 0 ? 0 : 1;
}
