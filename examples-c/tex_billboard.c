/*
 * tex_billboard.c: billboard trees, a texture with an alpha channel cut out
 * by the alpha test.
 *
 * A billboard is a flat quad that always faces the viewer, textured with a
 * picture of an object (here a tree) -- the classic cheap stand-in for
 * geometry that would need thousands of triangles. The tree texture is
 * RGBA: alpha = 1 where the tree is, 0 around it. The quad itself is a
 * rectangle, so something must throw away the fragments where alpha is
 * small; without blending, that is the ALPHA TEST:
 *   glAlphaFunc(GL_GREATER, 0.5); glEnable(GL_ALPHA_TEST);
 * keeps a fragment only if its alpha (after texturing: with GL_MODULATE
 * and a white colour, the texture's alpha) passes. A rejected fragment
 * writes neither colour nor depth, so a tree behind the empty corner of a
 * nearer quad stays visible, whatever order the quads are drawn in.
 *
 * Two viewports of the same grove of 15 trees on a meadow:
 *   left:  no alpha test -- every billboard is an opaque rectangle, the
 *          transparent texels show as dark boxes and hide what is behind;
 *   right: alpha test GL_GREATER 0.5 -- the outline follows the alpha
 *          channel (GL_LINEAR filtering gives a smooth alpha ramp at the
 *          border, and the test cuts it at 0.5).
 * Each quad is turned about the vertical axis towards the eye (a
 * "cylindrical" billboard: trees stay upright).
 *
 *   ./tex_billboard [out.png]
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include "png_write.h"

#define PW 400
#define PH 300
#define W (2 * PW)
#define H PH
#define TW 64  /* tree texture width */
#define TH 128 /* and height */

static const float eye[3] = {0.0f, 1.6f, 6.0f};

/* A deterministic pseudo-random number in [0, 1). */
static float hash01(int x, int y)
{
    unsigned int h = (unsigned int)x * 374761393u + (unsigned int)y * 668265263u;
    h = (h ^ (h >> 13)) * 1274126177u;
    return (float)((h ^ (h >> 16)) & 0xffff) / 65536.0f;
}

/* The tree: a trunk and a crown made of three overlapping discs. */
static void tree_texture(unsigned char *img)
{
    static const float discs[3][3] = {{32, 70, 26}, {22, 90, 18}, {40, 100, 20}}; /* x, y, r */
    for (int y = 0; y < TH; y++)
        for (int x = 0; x < TW; x++) {
            unsigned char *p = img + (y * TW + x) * 4;
            float n = hash01(x, y);
            int crown = 0;
            for (int d = 0; d < 3; d++) {
                float dx = x + 0.5f - discs[d][0], dy = y + 0.5f - discs[d][1];
                if (dx * dx + dy * dy < discs[d][2] * discs[d][2] * (0.85f + 0.3f * n))
                    crown = 1;
            }
            int trunk = x >= 28 && x < 36 && y < 60;
            if (crown) {
                float shade = 0.55f + 0.35f * (y / (float)TH) + 0.2f * (n - 0.5f);
                p[0] = (unsigned char)(40 * shade);
                p[1] = (unsigned char)(190 * shade);
                p[2] = (unsigned char)(50 * shade);
                p[3] = 255;
            } else if (trunk) {
                p[0] = (unsigned char)(100 + 30 * n);
                p[1] = (unsigned char)(65 + 20 * n);
                p[2] = 35;
                p[3] = 255;
            } else {
                p[0] = p[1] = p[2] = 0; /* colour of the transparent texels */
                p[3] = 0;
            }
        }
}

static void meadow(void)
{
    glDisable(GL_TEXTURE_2D);
    glBegin(GL_QUADS);
    glColor3f(0.35f, 0.6f, 0.25f); glVertex3f(-30.0f, 0.0f, 8.0f);
    glColor3f(0.35f, 0.6f, 0.25f); glVertex3f(30.0f, 0.0f, 8.0f);
    glColor3f(0.55f, 0.7f, 0.45f); glVertex3f(30.0f, 0.0f, -40.0f);
    glColor3f(0.55f, 0.7f, 0.45f); glVertex3f(-30.0f, 0.0f, -40.0f);
    glEnd();
}

/* One billboard of height h standing at (x, 0, z), turned to face the eye. */
static void billboard(float x, float z, float h)
{
    float angle = atan2f(eye[0] - x, eye[2] - z) * 180.0f / 3.14159265f;
    float w = h * TW / TH;
    glPushMatrix();
    glTranslatef(x, 0.0f, z);
    glRotatef(angle, 0.0f, 1.0f, 0.0f); /* the quad's normal (+z) points at the eye */
    glBegin(GL_QUADS);
    glTexCoord2f(0.0f, 0.0f); glVertex3f(-w / 2, 0.0f, 0.0f);
    glTexCoord2f(1.0f, 0.0f); glVertex3f(w / 2, 0.0f, 0.0f);
    glTexCoord2f(1.0f, 1.0f); glVertex3f(w / 2, h, 0.0f);
    glTexCoord2f(0.0f, 1.0f); glVertex3f(-w / 2, h, 0.0f);
    glEnd();
    glPopMatrix();
}

static void grove(void)
{
    glEnable(GL_TEXTURE_2D);
    glColor3f(1.0f, 1.0f, 1.0f); /* GL_MODULATE by white: the texture as it is */
    /* Front to back on purpose: without the alpha test the near quads'
     * depth hides the trees drawn after them. */
    for (int i = 0; i < 15; i++) {
        float x = -5.0f + 10.0f * hash01(i, 7);
        float z = 2.0f - 1.3f * i;
        billboard(x, z, 2.2f + 1.2f * hash01(i, 3));
    }
}

int main(int argc, char **argv)
{
    const char *out = argc > 1 ? argv[1] : "tex_billboard.png";
    static unsigned char framebuffer[W * H * 4];
    static unsigned char pixels[W * H * 4];
    static unsigned char img[TW * TH * 4];
    GLuint tex;

    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, framebuffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "tex_billboard: cannot create an OSMesa context\n");
        return 1;
    }

    tree_texture(img);
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, TW, TH, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);

    glEnable(GL_DEPTH_TEST);
    glClearColor(0.6f, 0.75f, 0.95f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glAlphaFunc(GL_GREATER, 0.5f);

    for (int i = 0; i < 2; i++) {
        glViewport(i * PW, 0, PW, PH);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        gluPerspective(50.0, (double)PW / PH, 0.1, 100.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        gluLookAt(eye[0], eye[1], eye[2], 0.0, 1.2, -4.0, 0.0, 1.0, 0.0);
        meadow();
        if (i == 1)
            glEnable(GL_ALPHA_TEST);
        grove();
        glDisable(GL_ALPHA_TEST);
    }

    glFinish();
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    OSMesaDestroyContext(ctx);
    return png_write_rgba(out, W, H, pixels, 1) == 0 ? 0 : 1;
}
