/*
 * antialias.c: antialiased lines and polygons next to aliased ones.
 *
 * Rasterization decides per pixel whether a primitive covers the pixel's
 * centre: all or nothing. Slanted edges become staircases ("jaggies") and
 * thin lines break up into steps. Antialiasing uses the pixel's coverage -
 * the fraction of its square the primitive covers - instead:
 *   - GL_LINE_SMOOTH / GL_POLYGON_SMOOTH: the rasterizer computes the
 *     coverage of each fragment and multiplies it into the fragment's
 *     alpha; blending then mixes the colour into the pixel by that amount.
 *     For lines: glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA). For
 *     polygons the Red Book's recipe is glBlendFunc(GL_SRC_ALPHA_SATURATE,
 *     GL_ONE) on a background of alpha 0, polygons sorted front to back:
 *     each pixel takes as much of a polygon as it has coverage left.
 *     Support is optional in practice: Mesa's softpipe and llvmpipe smooth
 *     lines but ignore GL_POLYGON_SMOOTH (polygons stay aliased); swgl
 *     smooths both (a polygon's coverage is the exact area of each pixel
 *     square inside it).
 *   - the accumulation buffer: draw everything several times, each time
 *     shifted by a different sub-pixel offset ("jitter", here the Red
 *     Book's 8 offsets) through a translation in front of the projection,
 *     and average the images with glAccum(GL_ACCUM, 1/8). A pixel a
 *     primitive covers in 3 of the 8 images gets 3/8 of its colour: the
 *     coverage, estimated by 8 samples. Works for every primitive, at 8
 *     times the rendering cost.
 *
 * Three columns: aliased | GL_LINE_SMOOTH and GL_POLYGON_SMOOTH with
 * blending | accumulation buffer, 8 jittered passes. Below each, the
 * framed square magnified 5 times (a texture drawn with GL_NEAREST).
 *
 *   ./antialias [out.png]
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include "png_write.h"

#define PW 300 /* one column: the scene, and the zoom below it */
#define PH 300
#define ZH 150
#define W (3 * PW)
#define H (PH + ZH)
#define ZX 120 /* the magnified region in a panel: ZW x ZY pixels at (ZX, ZY) */
#define ZY 205
#define ZW 60
#define ZHH 30

/* Sub-pixel offsets in [0, 1) x [0, 1) (Red Book, jitter.h). */
static const float jitter8[8][2] = {{0.5625f, 0.4375f}, {0.0625f, 0.9375f}, {0.3125f, 0.6875f}, {0.6875f, 0.8125f},
                                    {0.8125f, 0.1875f}, {0.9375f, 0.5625f}, {0.4375f, 0.0625f}, {0.1875f, 0.3125f}};

/* The filled shapes: a rotated blue square in front of an orange triangle,
 * drawn back to front (painter's order) or front to back. */
static void triangle(void)
{
    glColor4f(1.0f, 0.55f, 0.15f, 1.0f);
    glBegin(GL_TRIANGLES);
    glVertex2f(-0.9f, -0.75f);
    glVertex2f(0.65f, -0.9f);
    glVertex2f(-0.25f, 0.8f);
    glEnd();
}

static void polygons(int front_to_back)
{
    if (!front_to_back)
        triangle();
    glColor4f(0.25f, 0.5f, 1.0f, 1.0f);
    glBegin(GL_QUADS);
    for (int k = 0; k < 4; k++) {
        float a = 0.35f + k * 1.5708f;
        glVertex2f(0.3f + 0.6f * cosf(a), 0.15f + 0.6f * sinf(a));
    }
    glEnd();
    if (front_to_back)
        triangle();
}

/* The lines: a pentagram and a fan of shallow lines from the top left. */
static void lines(void)
{
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    glBegin(GL_LINE_LOOP);
    for (int k = 0; k < 5; k++) {
        float a = 1.5708f + k * 2.0f * 2.51327f; /* every second point of a pentagon */
        glVertex2f(-0.05f + 0.75f * cosf(a), -0.05f + 0.75f * sinf(a));
    }
    glEnd();
    glColor4f(1.0f, 1.0f, 0.6f, 1.0f);
    glBegin(GL_LINES);
    for (int k = 0; k < 8; k++) {
        glVertex2f(-0.95f, 0.95f);
        glVertex2f(0.95f, 0.9f - 0.07f * k * k / 4.0f);
    }
    glEnd();
}

/* Projection: [-1, 1]^2 onto the panel, moved by (dx, dy) pixels. */
static void projection(float dx, float dy)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glTranslatef(dx * 2.0f / PW, dy * 2.0f / PH, 0.0f); /* a pixel is 2 / PW wide in NDC */
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
}

static void draw_panel(int p)
{
    glViewport(p * PW, ZH, PW, PH);
    glScissor(p * PW, ZH, PW, PH);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f); /* alpha 0: no coverage yet */
    glClear(GL_COLOR_BUFFER_BIT);
    if (p == 0) { /* aliased: each pixel all or nothing */
        projection(0.0f, 0.0f);
        polygons(0);
        lines();
    } else if (p == 1) { /* coverage from the rasterizer, blended */
        projection(0.0f, 0.0f);
        glEnable(GL_BLEND);
        glEnable(GL_POLYGON_SMOOTH);
        glHint(GL_POLYGON_SMOOTH_HINT, GL_NICEST);
        glBlendFunc(GL_SRC_ALPHA_SATURATE, GL_ONE);
        polygons(1);
        glDisable(GL_POLYGON_SMOOTH);
        glEnable(GL_LINE_SMOOTH);
        glHint(GL_LINE_SMOOTH_HINT, GL_NICEST);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        lines();
        glDisable(GL_LINE_SMOOTH);
        glDisable(GL_BLEND);
    } else { /* coverage from 8 jittered images, averaged */
        for (int i = 0; i < 8; i++) {
            glClear(GL_COLOR_BUFFER_BIT);
            projection(jitter8[i][0] - 0.5f, jitter8[i][1] - 0.5f);
            polygons(0);
            lines();
            glAccum(i == 0 ? GL_LOAD : GL_ACCUM, 1.0f / 8.0f); /* within the scissor box */
        }
        glAccum(GL_RETURN, 1.0f);
    }
}

/* The region (ZX, ZY) of panel p, magnified into the strip below the panel. */
static void zoom(int p, GLuint tex)
{
    static unsigned char pixels[ZW * ZHH * 4];
    glReadPixels(p * PW + ZX, ZH + ZY, ZW, ZHH, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, ZW, ZHH, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST); /* keep the pixels square */
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glViewport(p * PW, 0, PW, ZH);
    glScissor(p * PW, 0, PW, ZH);
    projection(0.0f, 0.0f);
    glEnable(GL_TEXTURE_2D);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex2f(-1, -1);
    glTexCoord2f(1, 0); glVertex2f(1, -1);
    glTexCoord2f(1, 1); glVertex2f(1, 1);
    glTexCoord2f(0, 1); glVertex2f(-1, 1);
    glEnd();
    glDisable(GL_TEXTURE_2D);

    /* A grey frame around the magnified region, in the panel above. */
    glViewport(p * PW, ZH, PW, PH);
    glScissor(p * PW, ZH, PW, PH);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, PW, 0.0, PH, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glColor3f(0.5f, 0.5f, 0.5f);
    glBegin(GL_LINE_LOOP);
    glVertex2f(ZX - 0.5f, ZY - 0.5f);
    glVertex2f(ZX + ZW + 0.5f, ZY - 0.5f);
    glVertex2f(ZX + ZW + 0.5f, ZY + ZHH + 0.5f);
    glVertex2f(ZX - 0.5f, ZY + ZHH + 0.5f);
    glEnd();
}

int main(int argc, char **argv)
{
    const char *out = argc > 1 ? argv[1] : "antialias.png";
    static unsigned char framebuffer[W * H * 4];
    GLuint tex[3];

    /* No depth or stencil buffer; a 16-bit accumulation buffer. */
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 16, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, framebuffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "antialias: cannot create an OSMesa context\n");
        return 1;
    }
    glEnable(GL_SCISSOR_TEST);
    glGenTextures(3, tex);
    for (int p = 0; p < 3; p++)
        draw_panel(p);
    for (int p = 0; p < 3; p++)
        zoom(p, tex[p]);

    glFinish();
    OSMesaDestroyContext(ctx);
    return png_write_rgba(out, W, H, framebuffer, 1) == 0 ? 0 : 1;
}
