/* Texture coordinate generation. Eight 64x64 panels (bottom row left to
 * right, then the top row) of a sphere of radius 1.2 tessellated into
 * triangle strips (40 slices, 30 stacks, unit normals), seen through
 * gluPerspective, unlit, white, GL_MODULATE:
 *  0: GL_OBJECT_LINEAR s and t (planes (0.4, 0, 0, 0.5) and (0, 0.35, 0.25, 0.5))
 *     with a 16x16 texture of 4x4 checks: the checks turn with the sphere;
 *  1: GL_EYE_LINEAR s and t, the planes given under a translated and
 *     rotated modelview (they are transformed by its inverse), the sphere
 *     drawn under another one: the checks stay where the planes were put;
 *  2: GL_SPHERE_MAP with a 32x32 environment texture (coloured rings and
 *     sectors);
 *  3: GL_REFLECTION_MAP in s, t and r (s and t mapped from [-1, 1] to
 *     [0, 1] by the texture matrix), the environment texture;
 *  4: GL_NORMAL_MAP in s, t and r, the same mapping;
 *  5: r from GL_OBJECT_LINEAR (plane (0, 0.4, 0, 0.5)) into a 1x1x4 3D
 *     texture: four coloured bands along the sphere's y axis;
 *  6: s, t and q from GL_OBJECT_LINEAR on a flat quad (q = 1 + 0.25 x):
 *     a projective mapping of the checkerboard (s/q and t/q per fragment);
 *  7: texgen state per texture unit: unit 0 GL_OBJECT_LINEAR checks, unit 1
 *     GL_SPHERE_MAP environment texture, GL_ADD.
 * The log has the planes and modes read back with glGetTexGen (the eye
 * plane as transformed at specification time). */
#include "common.h"

#define PI_F 3.14159265f

/* A sphere of radius r from triangle strips with unit normals (no
 * quadrilaterals, so no split ambiguity). */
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

static void panel(int i)
{
    glViewport((i % 4) * 64, (i / 4) * 64, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, 1.0, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.02f, -0.03f, -4.0f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-35.0f, 0.0f, 1.0f, 0.0f);
}

static void plane(GLenum coord, GLenum pname, float a, float b, float c, float d)
{
    GLfloat p[4];
    p[0] = a;
    p[1] = b;
    p[2] = c;
    p[3] = d;
    glTexGenfv(coord, pname, p);
}

static void gen(GLenum coord, GLenum cap, GLenum mode)
{
    glTexGeni(coord, GL_TEXTURE_GEN_MODE, (GLint)mode);
    glEnable(cap);
}

static void gen_off(void)
{
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_TEXTURE_GEN_R);
    glDisable(GL_TEXTURE_GEN_Q);
}

/* Texture matrix taking [-1, 1] to [0, 1] in s and t. */
static void half_bias(int on)
{
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    if (on) {
        glTranslatef(0.5f, 0.5f, 0.0f);
        glScalef(0.5f, 0.5f, 1.0f);
    }
    glMatrixMode(GL_MODELVIEW);
}

static GLuint tex[3];

static void make_textures(void)
{
    unsigned char px[32 * 32 * 4];
    int x, y;
    glGenTextures(3, tex);
    for (y = 0; y < 16; y++)
        for (x = 0; x < 16; x++) {
            unsigned char *p = px + (y * 16 + x) * 4;
            int on = (x / 4 + y / 4) & 1;
            p[0] = (unsigned char)(on ? 240 : 40);
            p[1] = (unsigned char)(on ? 200 : 70);
            p[2] = (unsigned char)(on ? 60 : 160);
            p[3] = 255;
        }
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    for (y = 0; y < 32; y++)
        for (x = 0; x < 32; x++) {
            unsigned char *p = px + (y * 32 + x) * 4;
            float dx = (x + 0.5f) / 16.0f - 1.0f, dy = (y + 0.5f) / 16.0f - 1.0f;
            float r = sqrtf(dx * dx + dy * dy), a = atan2f(dy, dx);
            int ring = (int)(r * 5.0f), sector = (int)((a + PI_F) / (PI_F / 3.0f));
            p[0] = (unsigned char)(60 + 35 * ring);
            p[1] = (unsigned char)(40 + 36 * (sector % 6));
            p[2] = (unsigned char)(((ring + sector) & 1) ? 220 : 70);
            p[3] = 255;
        }
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    {
        static const unsigned char bands[4][4] = {
            {230, 60, 50, 255}, {60, 210, 70, 255}, {50, 90, 230, 255}, {230, 220, 60, 255}};
        glBindTexture(GL_TEXTURE_3D, tex[2]);
        glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 1, 1, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, bands);
        glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }
}

static void log_gen(const char *label, GLenum coord)
{
    GLfloat p[4];
    GLint mode = 0;
    char name[96];
    glGetTexGeniv(coord, GL_TEXTURE_GEN_MODE, &mode);
    log_printf("%s mode 0x%04x\n", label, mode);
    glGetTexGenfv(coord, GL_OBJECT_PLANE, p);
    snprintf(name, sizeof name, "%s GL_OBJECT_PLANE", label);
    log_floats(name, p, 4);
    glGetTexGenfv(coord, GL_EYE_PLANE, p);
    snprintf(name, sizeof name, "%s GL_EYE_PLANE", label);
    log_floats(name, p, 4);
}

int main(int argc, char **argv)
{
    test_init(argc, argv, 256, 128);
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glColor3f(1.0f, 1.0f, 1.0f);
    make_textures();
    glEnable(GL_TEXTURE_2D);

    /* 0: object linear. */
    panel(0);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    plane(GL_S, GL_OBJECT_PLANE, 0.4f, 0.0f, 0.0f, 0.5f);
    plane(GL_T, GL_OBJECT_PLANE, 0.0f, 0.35f, 0.25f, 0.5f);
    gen(GL_S, GL_TEXTURE_GEN_S, GL_OBJECT_LINEAR);
    gen(GL_T, GL_TEXTURE_GEN_T, GL_OBJECT_LINEAR);
    sphere(1.2f);
    log_gen("panel 0 s", GL_S);

    /* 1: eye linear, planes under one modelview, sphere under another. */
    panel(1);
    glPushMatrix();
    glLoadIdentity();
    glTranslatef(0.3f, 0.0f, -4.0f);
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    plane(GL_S, GL_EYE_PLANE, 0.4f, 0.0f, 0.0f, 0.5f);
    plane(GL_T, GL_EYE_PLANE, 0.0f, 0.4f, 0.15f, 0.5f);
    glPopMatrix();
    gen(GL_S, GL_TEXTURE_GEN_S, GL_EYE_LINEAR);
    gen(GL_T, GL_TEXTURE_GEN_T, GL_EYE_LINEAR);
    sphere(1.2f);
    log_gen("panel 1 s", GL_S);
    log_gen("panel 1 t", GL_T);

    /* 2: sphere map. */
    panel(2);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    gen(GL_S, GL_TEXTURE_GEN_S, GL_SPHERE_MAP);
    gen(GL_T, GL_TEXTURE_GEN_T, GL_SPHERE_MAP);
    sphere(1.2f);

    /* 3: reflection map. */
    panel(3);
    half_bias(1);
    gen(GL_S, GL_TEXTURE_GEN_S, GL_REFLECTION_MAP);
    gen(GL_T, GL_TEXTURE_GEN_T, GL_REFLECTION_MAP);
    gen(GL_R, GL_TEXTURE_GEN_R, GL_REFLECTION_MAP);
    sphere(1.2f);

    /* 4: normal map. */
    panel(4);
    gen(GL_S, GL_TEXTURE_GEN_S, GL_NORMAL_MAP);
    gen(GL_T, GL_TEXTURE_GEN_T, GL_NORMAL_MAP);
    gen(GL_R, GL_TEXTURE_GEN_R, GL_NORMAL_MAP);
    sphere(1.2f);
    half_bias(0);
    gen_off();
    log_gen("panel 4 r", GL_R);

    /* 5: r into a 3D texture. */
    panel(5);
    glDisable(GL_TEXTURE_2D);
    glEnable(GL_TEXTURE_3D);
    glBindTexture(GL_TEXTURE_3D, tex[2]);
    glTexCoord2f(0.5f, 0.5f);
    plane(GL_R, GL_OBJECT_PLANE, 0.0f, 0.4f, 0.0f, 0.5f);
    gen(GL_R, GL_TEXTURE_GEN_R, GL_OBJECT_LINEAR);
    sphere(1.2f);
    gen_off();
    glDisable(GL_TEXTURE_3D);
    glEnable(GL_TEXTURE_2D);
    log_gen("panel 5 r", GL_R);

    /* 6: projective s, t, q on a flat quad. */
    panel(6);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -4.0f);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    plane(GL_S, GL_OBJECT_PLANE, 0.3f, 0.0f, 0.0f, 0.5f);
    plane(GL_T, GL_OBJECT_PLANE, 0.0f, 0.3f, 0.0f, 0.5f);
    plane(GL_Q, GL_OBJECT_PLANE, 0.25f, 0.0f, 0.0f, 1.0f);
    gen(GL_S, GL_TEXTURE_GEN_S, GL_OBJECT_LINEAR);
    gen(GL_T, GL_TEXTURE_GEN_T, GL_OBJECT_LINEAR);
    gen(GL_Q, GL_TEXTURE_GEN_Q, GL_OBJECT_LINEAR);
    glBegin(GL_TRIANGLE_STRIP);
    glVertex3f(-1.33f, -1.31f, 0.0f);
    glVertex3f(1.37f, -1.31f, 0.0f);
    glVertex3f(-1.33f, 1.36f, 0.0f);
    glVertex3f(1.37f, 1.36f, 0.0f);
    glEnd();
    log_gen("panel 6 q", GL_Q);
    gen_off();

    /* 7: per-unit texgen. */
    panel(7);
    plane(GL_S, GL_OBJECT_PLANE, 0.4f, 0.0f, 0.0f, 0.5f);
    plane(GL_T, GL_OBJECT_PLANE, 0.0f, 0.4f, 0.0f, 0.5f);
    gen(GL_S, GL_TEXTURE_GEN_S, GL_OBJECT_LINEAR);
    gen(GL_T, GL_TEXTURE_GEN_T, GL_OBJECT_LINEAR);
    glActiveTexture(GL_TEXTURE1);
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
    gen(GL_S, GL_TEXTURE_GEN_S, GL_SPHERE_MAP);
    gen(GL_T, GL_TEXTURE_GEN_T, GL_SPHERE_MAP);
    glColor3f(0.5f, 0.5f, 0.5f);
    sphere(1.2f);
    log_gen("unit 1 s", GL_S);
    log_printf("unit 1 GL_TEXTURE_GEN_S enabled: %d\n", glIsEnabled(GL_TEXTURE_GEN_S));
    glActiveTexture(GL_TEXTURE0);
    log_gen("unit 0 s", GL_S);
    log_printf("unit 0 GL_TEXTURE_GEN_S enabled: %d\n", glIsEnabled(GL_TEXTURE_GEN_S));

    log_error("error");
    finish_frame();
    return test_finish();
}
