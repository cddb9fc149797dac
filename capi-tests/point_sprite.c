/* Point sprites (ARB_point_sprite): GL_POINT_SPRITE squares of integer
 * sizes with GL_COORD_REPLACE on unit 0 over a NEAREST gradient texture
 * (s left to right; t from 0 at the top with the default
 * GL_UPPER_LEFT origin, from the bottom with GL_LOWER_LEFT), a mipmapped
 * texture whose level follows the sprite size (derivatives 1/size), unit
 * 1 without replacement (its own constant coordinate), sprites off again;
 * state, errors, GL_POINT_BIT (log). */
#define GL_GLEXT_PROTOTYPES
#include "common.h"
#include <GL/glext.h>

int main(int argc, char **argv)
{
    static unsigned char grad[16 * 16 * 4], lv[6][32 * 32 * 4], two[2 * 2 * 4];
    static const unsigned char cols[6][3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {255, 255, 0}, {0, 255, 255}, {255, 0, 255}};
    static const float sizes[8] = {40, 31, 23, 15, 11, 7, 5, 3};
    GLuint tex[3];
    GLint iv[2];
    int x, y, l, s, k;
    test_init(argc, argv, 128, 128);
    glGetIntegerv(GL_POINT_SPRITE_COORD_ORIGIN, iv);
    log_printf("origin is UPPER_LEFT: %d\n", iv[0] == GL_UPPER_LEFT);
    log_printf("sprite enabled: %d\n", glIsEnabled(GL_POINT_SPRITE_ARB));
    glGetTexEnviv(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, iv);
    log_printf("coord replace: %d\n", iv[0]);
    glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, 5);
    log_error("coord replace 5");
    glTexEnvi(GL_POINT_SPRITE_ARB, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    log_error("sprite env mode");
    glPointParameteri(GL_POINT_SPRITE_COORD_ORIGIN, GL_REPLACE);
    log_error("bad origin");
    glPushAttrib(GL_POINT_BIT);
    glEnable(GL_POINT_SPRITE_ARB);
    glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, GL_TRUE);
    glPointParameteri(GL_POINT_SPRITE_COORD_ORIGIN, GL_LOWER_LEFT);
    glPopAttrib();
    glGetTexEnviv(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, iv);
    glGetIntegerv(GL_POINT_SPRITE_COORD_ORIGIN, iv + 1);
    log_printf("after pop: sprite %d replace %d upper %d\n", glIsEnabled(GL_POINT_SPRITE_ARB), iv[0], iv[1] == GL_UPPER_LEFT);

    for (y = 0; y < 16; y++)
        for (x = 0; x < 16; x++) {
            unsigned char *p = grad + (y * 16 + x) * 4;
            p[0] = x * 16 + 8; p[1] = y * 16 + 8; p[2] = 64; p[3] = 255;
        }
    glGenTextures(3, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, grad);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    for (l = 0, s = 32; l < 6; l++, s /= 2) {
        for (k = 0; k < s * s; k++) {
            lv[l][k * 4] = cols[l][0]; lv[l][k * 4 + 1] = cols[l][1]; lv[l][k * 4 + 2] = cols[l][2]; lv[l][k * 4 + 3] = 255;
        }
        glTexImage2D(GL_TEXTURE_2D, l, GL_RGBA, s, s, 0, GL_RGBA, GL_UNSIGNED_BYTE, lv[l]);
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);

    ortho_pixels();
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_POINT_SPRITE_ARB);
    glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, GL_TRUE);
    log_error("sprite on");
    /* Gradient sprites: odd and even sizes, both origins. */
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glColor4f(1, 1, 1, 1);
    for (k = 0; k < 2; k++) {
        glPointParameteri(GL_POINT_SPRITE_COORD_ORIGIN, k ? GL_LOWER_LEFT : GL_UPPER_LEFT);
        glPointSize(16.0f);
        glBegin(GL_POINTS);
        glVertex2f(12.3f + 40 * k, 110.4f);
        glEnd();
        glPointSize(21.0f);
        glBegin(GL_POINTS);
        glTexCoord2f(0.3f, 0.7f);
        glVertex2f(32.3f + 40 * k, 86.4f);
        glEnd();
    }
    glPointParameteri(GL_POINT_SPRITE_COORD_ORIGIN, GL_UPPER_LEFT);
    /* Mipmapped sprites: the level by the size. */
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    for (k = 0; k < 8; k++) {
        glPointSize(sizes[k]);
        glBegin(GL_POINTS);
        glVertex2f(10.3f + 14.0f * k + (k < 2 ? 8.0f * k : 8.0f), k < 3 ? 50.4f : 22.4f);
        glEnd();
    }
    /* Unit 1 textured without replacement: a 2x2 texture at its constant coordinate. */
    two[0] = 255; two[1] = 255; two[2] = 255; two[3] = 255;
    two[4] = 0; two[5] = 128; two[6] = 255; two[7] = 255;
    memcpy(two + 8, two + 4, 4);
    memcpy(two + 12, two, 4);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, tex[2]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, two);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glPointSize(14.0f);
    glBegin(GL_POINTS);
    glMultiTexCoord2f(GL_TEXTURE1, 0.75f, 0.25f);
    glVertex2f(100.3f, 110.4f);
    glEnd();
    /* Sprites off: the vertex's coordinate again (one texel of the gradient). */
    glDisable(GL_POINT_SPRITE_ARB);
    glActiveTexture(GL_TEXTURE1);
    glDisable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
    glBegin(GL_POINTS);
    glTexCoord2f(0.8f, 0.2f);
    glVertex2f(104.3f, 86.4f);
    glEnd();
    finish_frame();
    return test_finish();
}
