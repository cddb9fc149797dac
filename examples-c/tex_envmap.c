/*
 * tex_envmap.c: environment mapping of a mirror sphere, with a sphere map
 * (OpenGL 1.0 style) and with a cube map (OpenGL 1.3).
 *
 * A mirror shows at each point what lies in the direction of the reflected
 * view ray r = u - 2 (n.u) n (u: unit vector from the eye to the point,
 * n: unit normal). If the surroundings are far away, what is seen depends
 * only on r, so the whole environment can be stored as a texture indexed
 * by a direction, and texture coordinate generation computes the index
 * per vertex from the eye-space normal and position:
 *   - GL_SPHERE_MAP: the texture is the picture of a mirror ball seen from
 *     far along -z; glTexGen(GL_SPHERE_MAP) maps r to
 *     s = rx/m + 1/2, t = ry/m + 1/2, m = 2 sqrt(rx^2 + ry^2 + (rz+1)^2).
 *     The image is tied to the viewing direction it was made for, and the
 *     directions behind the ball are squeezed into its rim;
 *   - GL_REFLECTION_MAP with a cube map: r itself is the texture
 *     coordinate (s, t, r); the largest of |rx|, |ry|, |rz| picks one of six
 *     square faces, the other two index into it. The six faces cover all
 *     directions evenly and work from any viewpoint. r is in eye space;
 *     the texture matrix (here the inverse of the camera rotation) turns it
 *     back to world space, so the environment stays put when the camera
 *     moves. The same cube map drawn on a big box around the scene (with
 *     the world direction as texture coordinate) is a "skybox".
 *
 * Both textures are computed by this program from one function env(dir):
 * a sky getting darker towards the zenith, a sun, and a checkered ground.
 *   left:  sphere map, camera looking down -z (the view the map was made
 *          for), plain background;
 *   right: cube map, the camera turned towards the sun and tilted up,
 *          skybox behind.
 *
 *   ./tex_envmap [out.png]
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include "png_write.h"

#define PW 400
#define PH 400
#define W (2 * PW)
#define H PH
#define SPHERE_MAP 256
#define FACE 128

/* The environment seen in (world) direction d. */
static void env(const float d_in[3], unsigned char *p)
{
    float len = sqrtf(d_in[0] * d_in[0] + d_in[1] * d_in[1] + d_in[2] * d_in[2]);
    float d[3] = {d_in[0] / len, d_in[1] / len, d_in[2] / len};
    static const float sun[3] = {0.48f, 0.6f, -0.64f}; /* unit length */
    float r, g, b;
    if (d[1] >= 0.0f) {
        float k = sqrtf(d[1]);
        r = 0.85f - 0.65f * k;
        g = 0.9f - 0.5f * k;
        b = 1.0f - 0.2f * k;
        float sd = d[0] * sun[0] + d[1] * sun[1] + d[2] * sun[2];
        if (sd > 0.996f) {
            r = 1.0f; g = 0.95f; b = 0.7f;
        } else if (sd > 0.96f) {
            float glow = (sd - 0.96f) / 0.036f;
            r += (1.0f - r) * glow * 0.6f;
            g += (0.95f - g) * glow * 0.6f;
            b += (0.7f - b) * glow * 0.6f;
        }
    } else {
        /* Ground: where the ray meets the plane y = -1. */
        float x = d[0] / -d[1], z = d[2] / -d[1];
        int check = ((int)floorf(x) + (int)floorf(z)) & 1;
        float fade = -d[1] < 0.25f ? -d[1] / 0.25f : 1.0f; /* towards the horizon colour */
        r = check ? 0.55f : 0.3f;
        g = check ? 0.45f : 0.5f;
        b = check ? 0.3f : 0.25f;
        r = 0.85f + (r - 0.85f) * fade;
        g = 0.9f + (g - 0.9f) * fade;
        b = 1.0f + (b - 1.0f) * fade;
    }
    p[0] = (unsigned char)(255.0f * r + 0.5f);
    p[1] = (unsigned char)(255.0f * g + 0.5f);
    p[2] = (unsigned char)(255.0f * b + 0.5f);
    p[3] = 255;
}

/* Sphere map: texel (s, t) shows the mirror ball's point with normal
 * n = (x, y, sqrt(1 - x^2 - y^2)), x = 2s - 1, y = 2t - 1, which reflects
 * the view direction (0, 0, -1) into r = (2 nz nx, 2 nz ny, 2 nz^2 - 1). */
static void make_sphere_map(unsigned char *img)
{
    for (int j = 0; j < SPHERE_MAP; j++)
        for (int i = 0; i < SPHERE_MAP; i++) {
            float x = 2.0f * (i + 0.5f) / SPHERE_MAP - 1.0f, y = 2.0f * (j + 0.5f) / SPHERE_MAP - 1.0f;
            float rr = x * x + y * y;
            if (rr > 1.0f)
                rr = 1.0f; /* outside the ball: repeat the rim */
            float nz = sqrtf(1.0f - rr);
            float d[3] = {2.0f * nz * x, 2.0f * nz * y, 2.0f * nz * nz - 1.0f};
            env(d, img + (j * SPHERE_MAP + i) * 4);
        }
}

/* Cube map faces: texel (i, j) of face f looks in the direction given by
 * the spec's table (sc, tc, ma) read backwards. */
static void make_cube_map(unsigned char *img)
{
    for (int f = 0; f < 6; f++) {
        for (int j = 0; j < FACE; j++)
            for (int i = 0; i < FACE; i++) {
                float a = 2.0f * (i + 0.5f) / FACE - 1.0f, b = 2.0f * (j + 0.5f) / FACE - 1.0f;
                float d[3];
                switch (f) {
                case 0: d[0] = 1; d[1] = -b; d[2] = -a; break;  /* +X */
                case 1: d[0] = -1; d[1] = -b; d[2] = a; break;  /* -X */
                case 2: d[0] = a; d[1] = 1; d[2] = b; break;    /* +Y */
                case 3: d[0] = a; d[1] = -1; d[2] = -b; break;  /* -Y */
                case 4: d[0] = a; d[1] = -b; d[2] = 1; break;   /* +Z */
                default: d[0] = -a; d[1] = -b; d[2] = -1; break; /* -Z */
                }
                env(d, img + (j * FACE + i) * 4);
            }
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGBA, FACE, FACE, 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, img);
    }
}

/* The skybox: a cube around the eye, each vertex's texture coordinate its
 * own (world) direction. Drawn first, without depth writes. */
static void skybox(void)
{
    static const float v[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                  {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
    static const int quads[6][4] = {{0, 1, 2, 3}, {5, 4, 7, 6}, {4, 0, 3, 7},
                                    {1, 5, 6, 2}, {3, 2, 6, 7}, {4, 5, 1, 0}};
    glBegin(GL_QUADS);
    for (int q = 0; q < 6; q++)
        for (int k = 0; k < 4; k++) {
            const float *p = v[quads[q][k]];
            glTexCoord3fv(p);
            glVertex3f(10.0f * p[0], 10.0f * p[1], 10.0f * p[2]);
        }
    glEnd();
}

static void generate(GLenum mode)
{
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, (GLint)mode);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, (GLint)mode);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    if (mode == GL_REFLECTION_MAP) {
        glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, (GLint)mode);
        glEnable(GL_TEXTURE_GEN_R);
    }
}

int main(int argc, char **argv)
{
    const char *out = argc > 1 ? argv[1] : "tex_envmap.png";
    static unsigned char framebuffer[W * H * 4];
    static unsigned char pixels[W * H * 4];
    static unsigned char img[SPHERE_MAP * SPHERE_MAP * 4];
    GLuint tex[2];
    GLUquadric *q;

    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, framebuffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "tex_envmap: cannot create an OSMesa context\n");
        return 1;
    }
    q = gluNewQuadric(); /* gluSphere sends smooth normals: texgen needs them */

    glGenTextures(2, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    make_sphere_map(img);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, SPHERE_MAP, SPHERE_MAP, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex[1]);
    make_cube_map(img);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);

    glEnable(GL_DEPTH_TEST);
    glClearColor(0.2f, 0.2f, 0.25f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    /* Left: sphere map, the eye looking down -z. */
    glViewport(0, 0, PW, PH);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)PW / PH, 0.5, 50.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -4.0f);
    glEnable(GL_TEXTURE_2D);
    generate(GL_SPHERE_MAP);
    gluSphere(q, 1.2, 64, 48);
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_TEXTURE_2D);

    /* Right: cube map from a turned camera. The view rotation R: eye =
     * R (world - eye position). Reflection vectors come out in eye space;
     * the texture matrix R^-1 = R^T turns them into world directions. */
    glViewport(PW, 0, PW, PH);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(70.0, (double)PW / PH, 0.5, 50.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(-12.0f, 1.0f, 0.0f, 0.0f); /* look a little up */
    glRotatef(30.0f, 0.0f, 1.0f, 0.0f);  /* and to the right, towards the sun */
    glEnable(GL_TEXTURE_CUBE_MAP);
    glDepthMask(GL_FALSE);
    skybox(); /* around the eye: drawn with the rotation only */
    glDepthMask(GL_TRUE);
    {
        GLfloat m[16];
        glGetFloatv(GL_MODELVIEW_MATRIX, m); /* the pure rotation R */
        glMatrixMode(GL_TEXTURE);
        glLoadTransposeMatrixf(m); /* R^T: column-major m read as rows */
        glMatrixMode(GL_MODELVIEW);
    }
    /* The sphere 4 units in front of the eye, a little below the view
     * axis. A sphere looks the same in every orientation, so it is placed
     * directly in eye space: its normals are eye-space normals either way. */
    glLoadIdentity();
    glTranslatef(0.0f, -0.5f, -4.0f);
    generate(GL_REFLECTION_MAP);
    gluSphere(q, 1.2, 64, 48);
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_TEXTURE_GEN_R);
    glDisable(GL_TEXTURE_CUBE_MAP);

    glFinish();
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    gluDeleteQuadric(q);
    OSMesaDestroyContext(ctx);
    return png_write_rgba(out, W, H, pixels, 1) == 0 ? 0 : 1;
}
