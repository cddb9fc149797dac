/*
 * tex_upload - texture upload bandwidth: every frame specifies a 1024x1024
 * RGBA8 image with glTexImage2D (GL_RGBA8 from GL_RGBA / GL_UNSIGNED_BYTE
 * client memory, 4 MiB), draws a small quad with it, replaces the whole
 * image with glTexSubImage2D from a second client buffer and draws a second
 * quad -- each draw depends on the upload before it, so neither upload can
 * be skipped or merged. The texture is not mipmapped (GL_LINEAR both ways,
 * so it is complete with level 0 alone); the quads are 128x128 pixels, so
 * drawing costs little next to the 8 MiB copied per frame. The two client
 * images differ and alternate between frames. Measures glTexImage2D /
 * glTexSubImage2D: format conversion (none needed here), allocation, and
 * any copy the implementation makes to keep a draw that is still queued
 * seeing the old image.
 */
#define SCENE_NAME "tex_upload"
#define SCENE_DEFAULT_FRAMES 20
#include "bench_common.h"

#define TEX 1024

static unsigned char *images[2];
static GLuint tex;
static int win_w, win_h;

static void quad(float x0, float y0, float size)
{
    glBegin(GL_QUADS);
    glTexCoord2f(0.0f, 0.0f);
    glVertex2f(x0, y0);
    glTexCoord2f(1.0f, 0.0f);
    glVertex2f(x0 + size, y0);
    glTexCoord2f(1.0f, 1.0f);
    glVertex2f(x0 + size, y0 + size);
    glTexCoord2f(0.0f, 1.0f);
    glVertex2f(x0, y0 + size);
    glEnd();
}

static void scene_init(int width, int height)
{
    int i, x, y;
    win_w = width;
    win_h = height;
    for (i = 0; i < 2; i++) {
        images[i] = malloc((size_t)TEX * TEX * 4);
        if (!images[i]) {
            fprintf(stderr, "tex_upload: out of memory\n");
            exit(1);
        }
        for (y = 0; y < TEX; y++)
            for (x = 0; x < TEX; x++) {
                unsigned char *p = images[i] + ((size_t)y * TEX + x) * 4;
                int check = ((x / 64) + (y / 64) + i) & 1;
                p[0] = (unsigned char)(check ? 220 : x / 8);
                p[1] = (unsigned char)(check ? 60 + 100 * i : y / 8);
                p[2] = (unsigned char)(check ? 200 - 150 * i : 128);
                p[3] = 255;
            }
    }
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, (double)width, 0.0, (double)height, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
}

static void scene_frame(int frame)
{
    const unsigned char *a = images[frame & 1], *b = images[(frame + 1) & 1];
    glClear(GL_COLOR_BUFFER_BIT);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, TEX, TEX, 0, GL_RGBA, GL_UNSIGNED_BYTE, a);
    quad(0.25f * win_w, 0.5f * win_h - 64.0f, 128.0f);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, TEX, TEX, GL_RGBA, GL_UNSIGNED_BYTE, b);
    quad(0.75f * win_w - 128.0f, 0.5f * win_h - 64.0f, 128.0f);
}
