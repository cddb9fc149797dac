/*
 * bitmap_text - text drawn the way course programs print it: glRasterPos
 * then one glBitmap per character (8x13 glyphs, advancing the raster
 * position), 60 lines of 120 characters (7200 bitmaps) in four colours
 * over a cleared 1024x768 window, every frame.
 */
#define SCENE_NAME "bitmap_text"
#define SCENE_DEFAULT_FRAMES 30
#include "bench_common.h"

static unsigned char g_font[64][13];

static void scene_init(int width, int height)
{
    int c, r;
    (void)width;
    (void)height;
    for (c = 0; c < 64; c++)
        for (r = 0; r < 13; r++)
            g_font[c][r] = (unsigned char)(bench_rand_u32() & (r == 0 || r == 12 ? 0x00 : 0x7e));
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, width, 0, height, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
}

static void scene_frame(int frame)
{
    static const float colors[4][3] = {{1, 1, 1}, {1, 0.8f, 0.2f}, {0.4f, 1, 0.5f}, {0.5f, 0.7f, 1}};
    int line, k;
    glClear(GL_COLOR_BUFFER_BIT);
    for (line = 0; line < 60; line++) {
        glColor3fv(colors[line & 3]);
        glRasterPos2f(4.0f, 760.0f - 12.6f * (float)line);
        for (k = 0; k < 120; k++)
            glBitmap(8, 13, 0.0f, 2.0f, 8.4f, 0.0f, g_font[(k * 7 + line + frame) & 63]);
    }
}
