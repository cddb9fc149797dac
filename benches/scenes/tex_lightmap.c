/*
 * tex_lightmap - two texture units: the 8 tilted planes of tex_planes (the
 * same geometry, the same 256x256 RGBA8 mipmapped base texture on unit 0,
 * GL_LINEAR_MIPMAP_LINEAR, GL_REPEAT, GL_MODULATE with the vertex colour)
 * times a 64x64 RGB light map on unit 1 (GL_LINEAR, GL_CLAMP_TO_EDGE,
 * GL_MODULATE), stretched once over each plane with its own coordinates
 * (glMultiTexCoord2f). About 3.9 M fragments per frame at 1024x768, 2.2 M
 * passing the depth test. Measures the cost of a second texture unit (a
 * second perspective-correct coordinate set, a bilinear lookup and a
 * combine) on top of tex_planes.
 */
#define SCENE_NAME "tex_lightmap"
#define SCENE_DEFAULT_FRAMES 20
#include "bench_common.h"

#define NPLANES 8
#define TEX 256
#define LM 64

static float plane_rot[NPLANES][3]; /* rotation about x, y, z (degrees) */
static float plane_pos[NPLANES][3];
static float plane_rep[NPLANES];
static float plane_col[NPLANES][4][3];
static GLuint tex, lightmap;

/* A 256x256 pattern: coloured checks of 32 texels with a fine grid and a
 * diagonal gradient, so every mipmap level differs. */
static void make_texture(unsigned char *img)
{
    int x, y;
    for (y = 0; y < TEX; y++)
        for (x = 0; x < TEX; x++) {
            unsigned char *p = img + ((size_t)y * TEX + x) * 4;
            int check = ((x / 32) + (y / 32)) & 1;
            int grid = (x % 16 == 0) || (y % 16 == 0);
            p[0] = (unsigned char)(grid ? 30 : check ? 230 : 60 + x / 4);
            p[1] = (unsigned char)(grid ? 30 : check ? 190 + y / 8 : 110);
            p[2] = (unsigned char)(grid ? 40 : check ? 70 : 150 + (x + y) / 8);
            p[3] = 255;
        }
}

/* Uploads level 0 and box-filtered levels 1..8 (in place). */
static void upload_mipmaps(unsigned char *img)
{
    int size = TEX, level = 0, x, y, c;
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    while (size > 1) {
        int half = size / 2;
        for (y = 0; y < half; y++)
            for (x = 0; x < half; x++)
                for (c = 0; c < 4; c++) {
                    int s = img[((size_t)(2 * y) * size + 2 * x) * 4 + c] +
                            img[((size_t)(2 * y) * size + 2 * x + 1) * 4 + c] +
                            img[((size_t)(2 * y + 1) * size + 2 * x) * 4 + c] +
                            img[((size_t)(2 * y + 1) * size + 2 * x + 1) * 4 + c];
                    img[((size_t)y * half + x) * 4 + c] = (unsigned char)((s + 2) / 4);
                }
        size = half;
        level++;
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA8, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    }
}

static void scene_init(int width, int height)
{
    int i, k;
    unsigned char *img = malloc((size_t)TEX * TEX * 4);
    if (!img) {
        fprintf(stderr, "tex_lightmap: out of memory\n");
        exit(1);
    }
    for (i = 0; i < NPLANES; i++) {
        plane_rot[i][0] = -75.0f + bench_randf(-8.0f, 8.0f) + (i & 1) * 20.0f;
        plane_rot[i][1] = bench_randf(-35.0f, 35.0f);
        plane_rot[i][2] = bench_randf(-20.0f, 20.0f);
        plane_pos[i][0] = bench_randf(-0.6f, 0.6f);
        plane_pos[i][1] = bench_randf(-1.2f, -0.4f);
        plane_pos[i][2] = -3.0f - 0.4f * (NPLANES - 1 - i); /* back to front */
        plane_rep[i] = bench_randf(6.0f, 14.0f);
        /* Affine corner colours (c2 = c1 + c3 - c0). */
        for (k = 0; k < 3; k++) {
            float base = bench_randf(0.6f, 0.8f), dx = bench_randf(0.0f, 0.2f), dy = bench_randf(0.0f, 0.2f);
            plane_col[i][0][k] = base;
            plane_col[i][1][k] = base + dx;
            plane_col[i][2][k] = base + dx + dy;
            plane_col[i][3][k] = base + dy;
        }
    }
    make_texture(img);
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    upload_mipmaps(img);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);

    /* Unit 1: a light map with two soft spots and a dim floor level. */
    {
        int x, y;
        for (y = 0; y < LM; y++)
            for (x = 0; x < LM; x++) {
                unsigned char *p = img + ((size_t)y * LM + x) * 3;
                float u = (x + 0.5f) / LM, v = (y + 0.5f) / LM;
                float a = (u - 0.3f) * (u - 0.3f) + (v - 0.35f) * (v - 0.35f);
                float b = (u - 0.72f) * (u - 0.72f) + (v - 0.7f) * (v - 0.7f);
                float l1 = 0.9f / (1.0f + 30.0f * a), l2 = 0.7f / (1.0f + 40.0f * b);
                float r = 0.15f + l1 + 0.3f * l2, g = 0.15f + 0.8f * l1 + 0.5f * l2,
                      bl = 0.2f + 0.4f * l1 + l2;
                p[0] = (unsigned char)(255.0f * (r > 1.0f ? 1.0f : r));
                p[1] = (unsigned char)(255.0f * (g > 1.0f ? 1.0f : g));
                p[2] = (unsigned char)(255.0f * (bl > 1.0f ? 1.0f : bl));
            }
        glActiveTexture(GL_TEXTURE1);
        glGenTextures(1, &lightmap);
        glBindTexture(GL_TEXTURE_2D, lightmap);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, LM, LM, 0, GL_RGB, GL_UNSIGNED_BYTE, img);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
        glEnable(GL_TEXTURE_2D);
        glActiveTexture(GL_TEXTURE0);
    }
    free(img);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    {
        double aspect = (double)width / (double)height, n = 0.5, t = n * 0.45;
        glFrustum(-t * aspect, t * aspect, -t, t, n, 40.0);
    }
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearDepth(1.0);
}

static void scene_frame(int frame)
{
    int i;
    (void)frame;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (i = 0; i < NPLANES; i++) {
        float r = plane_rep[i];
        glPushMatrix();
        glTranslatef(plane_pos[i][0], plane_pos[i][1], plane_pos[i][2]);
        glRotatef(plane_rot[i][2], 0.0f, 0.0f, 1.0f);
        glRotatef(plane_rot[i][1], 0.0f, 1.0f, 0.0f);
        glRotatef(plane_rot[i][0], 1.0f, 0.0f, 0.0f);
        glBegin(GL_QUADS);
        glColor3fv(plane_col[i][0]);
        glMultiTexCoord2f(GL_TEXTURE0, 0.0f, 0.0f);
        glMultiTexCoord2f(GL_TEXTURE1, 0.0f, 0.0f);
        glVertex3f(-4.0f, -6.0f, 0.0f);
        glColor3fv(plane_col[i][1]);
        glMultiTexCoord2f(GL_TEXTURE0, r, 0.0f);
        glMultiTexCoord2f(GL_TEXTURE1, 1.0f, 0.0f);
        glVertex3f(4.0f, -6.0f, 0.0f);
        glColor3fv(plane_col[i][2]);
        glMultiTexCoord2f(GL_TEXTURE0, r, 1.5f * r);
        glMultiTexCoord2f(GL_TEXTURE1, 1.0f, 1.0f);
        glVertex3f(4.0f, 6.0f, 0.0f);
        glColor3fv(plane_col[i][3]);
        glMultiTexCoord2f(GL_TEXTURE0, 0.0f, 1.5f * r);
        glMultiTexCoord2f(GL_TEXTURE1, 0.0f, 1.0f);
        glVertex3f(-4.0f, 6.0f, 0.0f);
        glEnd();
        glPopMatrix();
    }
}
