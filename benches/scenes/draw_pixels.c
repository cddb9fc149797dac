/*
 * draw_pixels - pixel rectangles (glDrawPixels, glCopyPixels): every frame
 * a full-window 1024x768 RGBA8 image drawn at the window's origin (a video
 * frame or a saved background: the fast path of an untested, unblended
 * rectangle), a 256x192 RGBA image drawn twice zoomed by 2 with alpha
 * blending, and a 256x256 glCopyPixels of the window onto itself (read
 * after everything drawn before it). Measures unpacking, the rectangle's
 * fragments through the pipeline, and the copy's synchronisation.
 */
#define SCENE_NAME "draw_pixels"
#define SCENE_DEFAULT_FRAMES 30
#include "bench_common.h"

static unsigned char *g_full, *g_small;
static int g_w, g_h;

static void scene_init(int width, int height)
{
    int x, y;
    g_w = width;
    g_h = height;
    g_full = malloc((size_t)width * height * 4);
    g_small = malloc(256 * 192 * 4);
    for (y = 0; y < height; y++)
        for (x = 0; x < width; x++) {
            unsigned char *p = g_full + ((size_t)y * width + x) * 4;
            p[0] = (unsigned char)(x * 255 / width);
            p[1] = (unsigned char)(y * 255 / height);
            p[2] = (unsigned char)((x ^ y) & 0xff);
            p[3] = 255;
        }
    for (y = 0; y < 192; y++)
        for (x = 0; x < 256; x++) {
            unsigned char *p = g_small + ((size_t)y * 256 + x) * 4;
            p[0] = (unsigned char)(255 - x);
            p[1] = (unsigned char)(y + 40);
            p[2] = 90;
            p[3] = (unsigned char)((x + y) & 0xff);
        }
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, width, 0, height, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
}

static void scene_frame(int frame)
{
    (void)frame;
    glDisable(GL_BLEND);
    glPixelZoom(1.0f, 1.0f);
    glRasterPos2i(0, 0);
    glDrawPixels(g_w, g_h, GL_RGBA, GL_UNSIGNED_BYTE, g_full);
    glEnable(GL_BLEND);
    glPixelZoom(2.0f, 2.0f);
    glRasterPos2f(100.0f, 120.0f);
    glDrawPixels(256, 192, GL_RGBA, GL_UNSIGNED_BYTE, g_small);
    glRasterPos2f(500.0f, 300.0f);
    glDrawPixels(256, 192, GL_RGBA, GL_UNSIGNED_BYTE, g_small);
    glDisable(GL_BLEND);
    glPixelZoom(1.0f, 1.0f);
    glRasterPos2i(700, 450);
    glCopyPixels(150, 150, 256, 256, GL_COLOR);
}
