/* Cube-map textures (ARB_texture_cube_map, core in OpenGL 1.3). The six
 * faces are 4x4 images of six colours (+X red, -X cyan, +Y green, -Y
 * magenta, +Z blue, -Z yellow) whose texels get brighter with s and bluer
 * with t, so the orientation of every face (the sc / tc / ma table of the
 * spec) shows; GL_CLAMP_TO_EDGE in s and t. A 256x128 image:
 *  bottom row, four 64x64 panels of a sphere (triangle strips, unit
 *  normals): GL_REFLECTION_MAP in s, t and r with GL_LINEAR; the same with
 *  GL_NEAREST and the sphere seen from another side (the view rotated);
 *  GL_NORMAL_MAP; GL_REFLECTION_MAP with the texture matrix rotating the
 *  environment;
 *  top left (128x64): explicit coordinates, glTexCoord3f constant per small
 *  quad: for each face (columns +X, -X, +Y, -Y, +Z, -Z) four directions
 *  into its four quadrants (rows), GL_NEAREST -- each quad one texel;
 *  top right (128x64): quads whose (s, t, r) are interpolated across face
 *  edges (+X to +Z, +Z to -X, +Y to +Z, -Y to -Z, and a quad spanning three
 *  faces), the face chosen per fragment, GL_LINEAR. The corner coordinates
 *  of each quad are affine (c0 + c2 = c1 + c3), so the split of the quad
 *  into triangles does not change them.
 * The log has the cube-map state (binding, level sizes). */
#include "common.h"

#define PI_F 3.14159265f

static const float face_rgb[6][3] = {{0.9f, 0.15f, 0.1f}, {0.1f, 0.8f, 0.85f}, {0.15f, 0.85f, 0.1f},
                                     {0.85f, 0.1f, 0.8f}, {0.15f, 0.25f, 0.95f}, {0.9f, 0.85f, 0.1f}};

static void make_cube(GLuint name)
{
    unsigned char px[4 * 4 * 4];
    int f, i, j;
    glBindTexture(GL_TEXTURE_CUBE_MAP, name);
    for (f = 0; f < 6; f++) {
        for (j = 0; j < 4; j++)
            for (i = 0; i < 4; i++) {
                unsigned char *p = px + (j * 4 + i) * 4;
                float k = 0.35f + 0.2f * i;
                float b = face_rgb[f][2] * k + 0.08f * j;
                p[0] = (unsigned char)(255.0f * face_rgb[f][0] * k + 0.5f);
                p[1] = (unsigned char)(255.0f * face_rgb[f][1] * k + 0.5f);
                p[2] = (unsigned char)(255.0f * (b > 1.0f ? 1.0f : b) + 0.5f);
                p[3] = (unsigned char)(255 - 30 * f);
            }
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGBA, 4, 4, 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, px);
    }
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

static void filter(GLenum f)
{
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, (GLint)f);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, (GLint)f);
}

static void sphere(float r)
{
    const int slices = 40, stacks = 30;
    int i, j;
    for (j = 0; j < stacks; j++) {
        float a0 = PI_F * j / stacks - PI_F / 2, a1 = PI_F * (j + 1) / stacks - PI_F / 2;
        glBegin(GL_TRIANGLE_STRIP);
        for (i = 0; i <= slices; i++) {
            float b = 2.0f * PI_F * i / slices;
            float x0 = cosf(a0) * cosf(b), y0 = sinf(a0), z0 = cosf(a0) * sinf(b);
            float x1 = cosf(a1) * cosf(b), y1 = sinf(a1), z1 = cosf(a1) * sinf(b);
            glNormal3f(x1, y1, z1);
            glVertex3f(r * x1, r * y1, r * z1);
            glNormal3f(x0, y0, z0);
            glVertex3f(r * x0, r * y0, r * z0);
        }
        glEnd();
    }
}

static void sphere_panel(int i)
{
    glViewport(i * 64, 0, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, 1.0, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.02f, -0.03f, -4.0f);
}

static void gen(GLenum mode)
{
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, (GLint)mode);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, (GLint)mode);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, (GLint)mode);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_R);
}

/* A direction into face f at face coordinates (a, b) in [-1, 1]: the
 * inverse of the spec's table (s = (sc/|ma| + 1)/2, t = (tc/|ma| + 1)/2). */
static void face_dir(int f, float a, float b, float *d)
{
    switch (f) {
    case 0: d[0] = 1; d[1] = -b; d[2] = -a; break;  /* +X: sc = -rz, tc = -ry */
    case 1: d[0] = -1; d[1] = -b; d[2] = a; break;  /* -X: sc = +rz, tc = -ry */
    case 2: d[0] = a; d[1] = 1; d[2] = b; break;    /* +Y: sc = +rx, tc = +rz */
    case 3: d[0] = a; d[1] = -1; d[2] = -b; break;  /* -Y: sc = +rx, tc = -rz */
    case 4: d[0] = a; d[1] = -b; d[2] = 1; break;   /* +Z: sc = +rx, tc = -ry */
    default: d[0] = -a; d[1] = -b; d[2] = -1; break; /* -Z: sc = -rx, tc = -ry */
    }
}

static void rect_coords(float x0, float y0, float x1, float y1, const float c[4][3])
{
    glBegin(GL_QUADS);
    glTexCoord3fv(c[0]);
    glVertex2f(x0, y0);
    glTexCoord3fv(c[1]);
    glVertex2f(x1, y0);
    glTexCoord3fv(c[2]);
    glVertex2f(x1, y1);
    glTexCoord3fv(c[3]);
    glVertex2f(x0, y1);
    glEnd();
}

int main(int argc, char **argv)
{
    GLuint tex;
    GLint iv[2];
    int f, q;
    test_init(argc, argv, 256, 128);
    glClearColor(0.05f, 0.05f, 0.05f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glColor3f(1.0f, 1.0f, 1.0f);
    glGenTextures(1, &tex);
    make_cube(tex);
    glEnable(GL_TEXTURE_CUBE_MAP);

    /* Bottom row: spheres. */
    filter(GL_LINEAR);
    gen(GL_REFLECTION_MAP);
    sphere_panel(0);
    sphere(1.2f);

    filter(GL_NEAREST);
    sphere_panel(1);
    glRotatef(125.0f, 0.0f, 1.0f, 0.0f);
    glRotatef(35.0f, 1.0f, 0.0f, 0.0f);
    sphere(1.2f);

    filter(GL_LINEAR);
    gen(GL_NORMAL_MAP);
    sphere_panel(2);
    glRotatef(-40.0f, 0.0f, 1.0f, 0.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    sphere(1.2f);

    gen(GL_REFLECTION_MAP);
    sphere_panel(3);
    glMatrixMode(GL_TEXTURE);
    glRotatef(70.0f, 0.0f, 1.0f, 0.0f);
    glRotatef(-25.0f, 0.0f, 0.0f, 1.0f);
    glMatrixMode(GL_MODELVIEW);
    sphere(1.2f);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_TEXTURE_GEN_R);
    glDisable(GL_DEPTH_TEST);

    /* Top left: one direction per quad into each quadrant of each face. */
    glViewport(0, 0, 256, 128);
    ortho_pixels();
    filter(GL_NEAREST);
    for (f = 0; f < 6; f++)
        for (q = 0; q < 4; q++) {
            float d[3];
            /* Quadrant centres at face coordinates +-0.37 / +-0.61 (texel
             * centres are at +-0.25 and +-0.75, edges at 0 and +-0.5). */
            float a = (q & 1) ? 0.61f : -0.37f, b = (q & 2) ? 0.37f : -0.61f;
            float x0 = 2.37f + f * 20.5f, y0 = 66.21f + q * 15.4f;
            face_dir(f, a, b, d);
            glTexCoord3f(d[0] * 2.5f, d[1] * 2.5f, d[2] * 2.5f); /* length does not matter */
            glBegin(GL_QUADS);
            glVertex2f(x0, y0);
            glVertex2f(x0 + 17.3f, y0);
            glVertex2f(x0 + 17.3f, y0 + 12.6f);
            glVertex2f(x0, y0 + 12.6f);
            glEnd();
        }

    /* Top right: interpolated coordinates crossing face edges. */
    filter(GL_LINEAR);
    {
        const float px_z[4][3] = {{1, -0.6f, -0.8f}, {0.8f, -0.6f, 1}, {0.8f, 0.6f, 1}, {1, 0.6f, -0.8f}};
        const float pz_nx[4][3] = {{0.7f, -0.5f, 1}, {-1, -0.5f, 0.7f}, {-1, 0.5f, 0.7f}, {0.7f, 0.5f, 1}};
        const float py_z[4][3] = {{-0.5f, 1, -0.8f}, {0.5f, 1, -0.8f}, {0.5f, 0.8f, 1}, {-0.5f, 0.8f, 1}};
        const float ny_nz[4][3] = {{-0.5f, -1, 0.6f}, {0.5f, -1, 0.6f}, {0.5f, -0.6f, -1}, {-0.5f, -0.6f, -1}};
        const float three[4][3] = {{1, -0.5f, 0.6f}, {0.6f, -0.5f, 1}, {0.2f, 1, 0.9f}, {0.6f, 1, 0.5f}};
        rect_coords(131.37f, 66.21f, 191.3f, 95.6f, px_z);
        rect_coords(195.37f, 66.21f, 253.6f, 95.6f, pz_nx);
        rect_coords(131.37f, 97.21f, 171.3f, 125.6f, py_z);
        rect_coords(173.37f, 97.21f, 213.3f, 125.6f, ny_nz);
        rect_coords(215.37f, 97.21f, 253.6f, 125.6f, three);
    }

    glGetIntegerv(GL_TEXTURE_BINDING_CUBE_MAP, iv);
    log_printf("GL_TEXTURE_BINDING_CUBE_MAP is the texture: %s\n", iv[0] == (GLint)tex ? "yes" : "no");
    glGetTexLevelParameteriv(GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, GL_TEXTURE_WIDTH, iv);
    glGetTexLevelParameteriv(GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, GL_TEXTURE_HEIGHT, iv + 1);
    log_printf("-Z face level 0: %d x %d\n", iv[0], iv[1]);
    log_printf("GL_TEXTURE_CUBE_MAP enabled: %d\n", glIsEnabled(GL_TEXTURE_CUBE_MAP));
    glGetIntegerv(GL_MAX_CUBE_MAP_TEXTURE_SIZE, iv);
    log_printf("GL_MAX_CUBE_MAP_TEXTURE_SIZE at least 16: %s\n", iv[0] >= 16 ? "yes" : "no");
    log_error("error");
    finish_frame();
    return test_finish();
}
