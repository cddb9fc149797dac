/*
 * tex_lightmap.c: a light-mapped room, two texture units (multitexturing,
 * ARB_multitexture, core in OpenGL 1.3).
 *
 * Light maps are how games of the late 1990s lit static scenes: the light
 * falling on every wall is computed once, ahead of time, and stored in a
 * small texture per surface; when drawing, the surface's own texture
 * (bricks, tiles) is multiplied by its light map. With several texture
 * units this takes one pass:
 *   unit 0: the base texture, repeated (GL_REPEAT), coordinates in metres;
 *   unit 1: the light map, stretched once over the surface
 *           (GL_CLAMP_TO_EDGE, GL_LINEAR: the coarse 32x32 map is smoothed),
 *           GL_MODULATE: colour = base * light.
 * Each unit has its own texture coordinates (glMultiTexCoord2f(GL_TEXTUREn,
 * ...)), its own enable, binding and environment, selected with
 * glActiveTexture.
 *
 * The light maps are computed here per texel: two point lights (a warm lamp
 * under the ceiling, a cool light low on the left) with Lambert's cosine
 * law and distance falloff, plus an ambient term, no shadows.
 *
 * Three viewports of the same room: base textures only | light maps only |
 * both units (the final image).
 *
 *   ./tex_lightmap [out.png]
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include "png_write.h"

#define PW 320
#define PH 240
#define W (3 * PW)
#define H PH
#define LM 32 /* light map size */

/* The room: x in [-3, 3], y in [0, 3], z in [-6, 0]; the camera near z = 0. */
typedef struct {
    float origin[3], u[3], v[3]; /* corner and the two edges */
    float normal[3];             /* pointing into the room */
    int base;                    /* which base texture */
} Surface;

static const Surface surfaces[5] = {
    {{-3, 0, 0}, {6, 0, 0}, {0, 0, -6}, {0, 1, 0}, 0},   /* floor */
    {{-3, 3, -6}, {6, 0, 0}, {0, 0, 6}, {0, -1, 0}, 2},  /* ceiling */
    {{-3, 0, -6}, {6, 0, 0}, {0, 3, 0}, {0, 0, 1}, 1},   /* back wall */
    {{-3, 0, 0}, {0, 0, -6}, {0, 3, 0}, {1, 0, 0}, 1},   /* left wall */
    {{3, 0, -6}, {0, 0, 6}, {0, 3, 0}, {-1, 0, 0}, 1},   /* right wall */
};

static const float lights[2][6] = {
    {0.6f, 2.6f, -3.2f, 1.0f, 0.85f, 0.6f},  /* position, colour */
    {-2.4f, 0.7f, -1.5f, 0.25f, 0.45f, 0.9f},
};

static unsigned char clamp255(float v)
{
    return (unsigned char)(v <= 0.0f ? 0 : v >= 1.0f ? 255 : v * 255.0f + 0.5f);
}

static void make_lightmap(const Surface *s, unsigned char *img)
{
    for (int j = 0; j < LM; j++)
        for (int i = 0; i < LM; i++) {
            float a = (i + 0.5f) / LM, b = (j + 0.5f) / LM, p[3], rgb[3] = {0.07f, 0.07f, 0.09f};
            for (int k = 0; k < 3; k++)
                p[k] = s->origin[k] + a * s->u[k] + b * s->v[k];
            for (int l = 0; l < 2; l++) {
                float d[3], dist2 = 0.0f, ndotl = 0.0f;
                for (int k = 0; k < 3; k++) {
                    d[k] = lights[l][k] - p[k];
                    dist2 += d[k] * d[k];
                }
                for (int k = 0; k < 3; k++)
                    ndotl += s->normal[k] * d[k] / sqrtf(dist2);
                if (ndotl <= 0.0f)
                    continue;
                float e = 3.2f * ndotl / (1.0f + 0.9f * dist2);
                for (int k = 0; k < 3; k++)
                    rgb[k] += e * lights[l][3 + k];
            }
            unsigned char *q = img + (j * LM + i) * 3;
            for (int k = 0; k < 3; k++)
                q[k] = clamp255(rgb[k]);
        }
}

/* Base textures, 64x64: 0 floor tiles, 1 bricks, 2 plaster. */
static void make_base(int which, unsigned char *img)
{
    for (int y = 0; y < 64; y++)
        for (int x = 0; x < 64; x++) {
            unsigned char *p = img + (y * 64 + x) * 3;
            unsigned int h = (unsigned int)x * 73856093u ^ (unsigned int)y * 19349663u;
            float n = (float)((h >> 8) & 255) / 255.0f;
            if (which == 0) {
                int grout = (x % 32) < 2 || (y % 32) < 2;
                int dark = ((x / 32) + (y / 32)) & 1;
                float g = grout ? 0.35f : dark ? 0.55f : 0.85f;
                p[0] = clamp255(g + 0.04f * n);
                p[1] = clamp255(g * 0.95f + 0.04f * n);
                p[2] = clamp255(g * 0.85f + 0.04f * n);
            } else if (which == 1) {
                int row = y / 16, off = (row & 1) ? 16 : 0;
                int mortar = (y % 16) < 2 || ((x + off) % 32) < 2;
                p[0] = clamp255(mortar ? 0.75f : 0.62f + 0.12f * n);
                p[1] = clamp255(mortar ? 0.72f : 0.28f + 0.06f * n);
                p[2] = clamp255(mortar ? 0.65f : 0.2f + 0.05f * n);
            } else {
                float g = 0.88f + 0.08f * n;
                p[0] = p[1] = p[2] = clamp255(g);
            }
        }
}

static GLuint base_tex[3], light_tex[5];

static void room(int use_base, int use_light)
{
    for (int i = 0; i < 5; i++) {
        const Surface *s = &surfaces[i];
        float lu = sqrtf(s->u[0] * s->u[0] + s->u[1] * s->u[1] + s->u[2] * s->u[2]);
        float lv = sqrtf(s->v[0] * s->v[0] + s->v[1] * s->v[1] + s->v[2] * s->v[2]);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, base_tex[s->base]);
        if (use_base)
            glEnable(GL_TEXTURE_2D);
        else
            glDisable(GL_TEXTURE_2D);
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_2D, light_tex[i]);
        if (use_light)
            glEnable(GL_TEXTURE_2D);
        else
            glDisable(GL_TEXTURE_2D);
        /* Each surface as a 4x4 grid of quads (one would do; the grid only
         * keeps the triangles small near the camera). */
        for (int j = 0; j < 4; j++) {
            glBegin(GL_QUAD_STRIP);
            for (int k = 0; k <= 4; k++) {
                for (int e = 1; e >= 0; e--) {
                    float a = k / 4.0f, b = (j + e) / 4.0f;
                    /* base: 1 repetition of the 64x64 image per metre (x 0.5
                     * for the tiles: 2 tiles a metre) */
                    glMultiTexCoord2f(GL_TEXTURE0, a * lu * 0.5f, b * lv * 0.5f);
                    glMultiTexCoord2f(GL_TEXTURE1, a, b);
                    glVertex3f(s->origin[0] + a * s->u[0] + b * s->v[0],
                               s->origin[1] + a * s->u[1] + b * s->v[1],
                               s->origin[2] + a * s->u[2] + b * s->v[2]);
                }
            }
            glEnd();
        }
    }
    glActiveTexture(GL_TEXTURE0);
}

int main(int argc, char **argv)
{
    const char *out = argc > 1 ? argv[1] : "tex_lightmap.png";
    static unsigned char framebuffer[W * H * 4];
    static unsigned char pixels[W * H * 4];
    static unsigned char img[64 * 64 * 3];

    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, framebuffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "tex_lightmap: cannot create an OSMesa context\n");
        return 1;
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1); /* RGB rows are not 4-byte multiples */

    /* Unit 0: base textures, mipmapped by GL_GENERATE_MIPMAP (OpenGL 1.4). */
    glActiveTexture(GL_TEXTURE0);
    glGenTextures(3, base_tex);
    for (int i = 0; i < 3; i++) {
        make_base(i, img);
        glBindTexture(GL_TEXTURE_2D, base_tex[i]);
        glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 64, 64, 0, GL_RGB, GL_UNSIGNED_BYTE, img);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    }
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE); /* unit 0: the base colour */

    /* Unit 1: one light map per surface. */
    glActiveTexture(GL_TEXTURE1);
    glGenTextures(5, light_tex);
    for (int i = 0; i < 5; i++) {
        make_lightmap(&surfaces[i], img);
        glBindTexture(GL_TEXTURE_2D, light_tex[i]);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, LM, LM, 0, GL_RGB, GL_UNSIGNED_BYTE, img);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    }
    /* Unit 1 modulates what unit 0 produced. In the middle panel unit 0 is
     * disabled, so the light map modulates the primary colour (white). */
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glActiveTexture(GL_TEXTURE0);

    glEnable(GL_DEPTH_TEST);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor3f(1.0f, 1.0f, 1.0f);
    for (int p = 0; p < 3; p++) {
        glViewport(p * PW, 0, PW, PH);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        gluPerspective(70.0, (double)PW / PH, 0.1, 30.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        gluLookAt(0.8, 1.6, -0.3, -0.3, 1.1, -6.0, 0.0, 1.0, 0.0);
        room(p != 1, p != 0);
    }

    glFinish();
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    OSMesaDestroyContext(ctx);
    return png_write_rgba(out, W, H, pixels, 1) == 0 ? 0 : 1;
}
