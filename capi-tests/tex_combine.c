/* GL_COMBINE texture environments (ARB_texture_env_combine, _dot3 and
 * _crossbar, core in OpenGL 1.3 / 1.4). A 256x128 image of 32 panels of
 * 32x32, each a quad with a smooth primary colour and alpha, texture 0 on
 * unit 0 and texture 1 on unit 1 (4x4 RGBA textures with distinct texels,
 * GL_NEAREST; unit 1 uses the swapped coordinates (t, s)). The constant
 * colour of unit 0 is (0.3, 0.7, 0.2, 0.6), of unit 1 (0.8, 0.4, 0.55,
 * 0.25). Panels left to right, rows from the top (the table `cases` below
 * has them all):
 *  row 0: each GL_COMBINE_RGB function on unit 0: REPLACE, MODULATE, ADD,
 *         ADD_SIGNED, INTERPOLATE, SUBTRACT, DOT3_RGB, DOT3_RGBA (which also
 *         writes the dot product to alpha);
 *  row 1: the operands ONE_MINUS_SRC_COLOR, SRC_ALPHA and
 *         ONE_MINUS_SRC_ALPHA on colour arguments, CONSTANT and
 *         PRIMARY_COLOR sources, a per-component INTERPOLATE weight,
 *         GL_RGB_SCALE 2 and 4, DOT3 with scale 2 and GL_ALPHA_SCALE 2;
 *  row 2: each GL_COMBINE_ALPHA function (REPLACE with both alpha operands,
 *         MODULATE, ADD, ADD_SIGNED, INTERPOLATE, SUBTRACT, ALPHA_SCALE 4);
 *         unit 1 makes the alpha visible as grey (COMBINE_RGB REPLACE of
 *         PREVIOUS with operand SRC_ALPHA);
 *  row 3: two units: PREVIOUS, the crossbar (GL_TEXTURE0 / GL_TEXTURE1 as
 *         sources, on either unit), unit 1's own constant colour, a scale
 *         on the second unit, the previous alpha as an interpolation weight.
 * Results are clamped to [0, 1] after scaling. The log has the state of
 * unit 1 queried back and the defaults of a fresh unit. */
#include "common.h"

#define T GL_TEXTURE
#define K GL_CONSTANT
#define P GL_PRIMARY_COLOR
#define V GL_PREVIOUS
#define T0 GL_TEXTURE0
#define T1 GL_TEXTURE1
#define SC GL_SRC_COLOR
#define OSC GL_ONE_MINUS_SRC_COLOR
#define SA GL_SRC_ALPHA
#define OSA GL_ONE_MINUS_SRC_ALPHA

typedef struct {
    GLenum func;
    GLenum src[3];
    GLenum op[3];
} Fn;

typedef struct {
    Fn rgb, alpha;
    float rgb_scale, alpha_scale;
} Unit;

typedef struct {
    int units; /* 1 or 2 */
    Unit u[2];
} Case;

/* Arguments not used by a function are left 0 (kept at their defaults). */
#define F1(f, s0, o0) {f, {s0, 0, 0}, {o0, 0, 0}}
#define F2(f, s0, o0, s1, o1) {f, {s0, s1, 0}, {o0, o1, 0}}
#define F3(f, s0, o0, s1, o1, s2, o2) {f, {s0, s1, s2}, {o0, o1, o2}}
#define AMOD F2(GL_MODULATE, T, SA, P, SA)
#define NONE {F1(GL_REPLACE, V, SC), F1(GL_REPLACE, V, SA), 1, 1}
#define SHOW_ALPHA {F1(GL_REPLACE, V, SA), F1(GL_REPLACE, V, SA), 1, 1}

static const Case cases[32] = {
    /* row 0 */
    {1, {{F1(GL_REPLACE, T, SC), AMOD, 1, 1}, NONE}},
    {1, {{F2(GL_MODULATE, T, SC, P, SC), AMOD, 1, 1}, NONE}},
    {1, {{F2(GL_ADD, T, SC, P, SC), AMOD, 1, 1}, NONE}},
    {1, {{F2(GL_ADD_SIGNED, T, SC, P, SC), AMOD, 1, 1}, NONE}},
    {1, {{F3(GL_INTERPOLATE, T, SC, K, SC, P, SA), AMOD, 1, 1}, NONE}},
    {1, {{F2(GL_SUBTRACT, T, SC, P, SC), AMOD, 1, 1}, NONE}},
    {1, {{F2(GL_DOT3_RGB, T, SC, P, SC), AMOD, 1, 1}, NONE}},
    {1, {{F2(GL_DOT3_RGBA, T, SC, P, SC), AMOD, 1, 1}, NONE}},
    /* row 1 */
    {1, {{F1(GL_REPLACE, T, OSC), AMOD, 1, 1}, NONE}},
    {1, {{F1(GL_REPLACE, T, SA), AMOD, 1, 1}, NONE}},
    {1, {{F1(GL_REPLACE, T, OSA), F1(GL_REPLACE, T, OSA), 1, 1}, NONE}},
    {1, {{F2(GL_MODULATE, K, SC, P, OSA), F1(GL_REPLACE, K, SA), 1, 1}, NONE}},
    {1, {{F3(GL_INTERPOLATE, P, SC, T, SC, K, OSC), AMOD, 1, 1}, NONE}},
    {1, {{F2(GL_MODULATE, T, SC, P, SC), AMOD, 2, 1}, NONE}},
    {1, {{F2(GL_MODULATE, T, SC, P, SC), AMOD, 4, 1}, NONE}},
    {1, {{F2(GL_DOT3_RGB, T, SC, K, SC), AMOD, 2, 2}, NONE}},
    /* row 2: alpha functions, shown as grey by unit 1 */
    {2, {{F1(GL_REPLACE, P, SC), F1(GL_REPLACE, T, SA), 1, 1}, SHOW_ALPHA}},
    {2, {{F1(GL_REPLACE, P, SC), F1(GL_REPLACE, T, OSA), 1, 1}, SHOW_ALPHA}},
    {2, {{F1(GL_REPLACE, P, SC), F2(GL_MODULATE, T, SA, P, SA), 1, 1}, SHOW_ALPHA}},
    {2, {{F1(GL_REPLACE, P, SC), F2(GL_ADD, T, SA, K, SA), 1, 1}, SHOW_ALPHA}},
    {2, {{F1(GL_REPLACE, P, SC), F2(GL_ADD_SIGNED, T, SA, P, SA), 1, 1}, SHOW_ALPHA}},
    {2, {{F1(GL_REPLACE, P, SC), F3(GL_INTERPOLATE, T, SA, K, SA, P, SA), 1, 1}, SHOW_ALPHA}},
    {2, {{F1(GL_REPLACE, P, SC), F2(GL_SUBTRACT, T, SA, P, OSA), 1, 1}, SHOW_ALPHA}},
    {2, {{F1(GL_REPLACE, P, SC), F2(GL_MODULATE, T, SA, P, SA), 1, 4}, SHOW_ALPHA}},
    /* row 3: two units */
    {2, {{F1(GL_REPLACE, T, SC), F1(GL_REPLACE, T, SA), 1, 1},
         {F2(GL_MODULATE, V, SC, T, SC), F2(GL_MODULATE, V, SA, T, SA), 1, 1}}},
    {2, {{F1(GL_REPLACE, T1, SC), F1(GL_REPLACE, T1, SA), 1, 1},
         {F2(GL_ADD, V, SC, T0, SC), F2(GL_ADD, V, SA, T0, SA), 1, 1}}},
    {2, {{F2(GL_MODULATE, T, SC, P, SC), AMOD, 1, 1},
         {F3(GL_INTERPOLATE, T0, SC, T1, SC, P, SA), F1(GL_REPLACE, P, SA), 1, 1}}},
    {2, {{F2(GL_DOT3_RGB, T, SC, K, SC), AMOD, 1, 1},
         {F2(GL_SUBTRACT, T, SC, V, SC), F2(GL_SUBTRACT, V, SA, T, OSA), 1, 1}}},
    {2, {{F2(GL_ADD_SIGNED, T, SC, P, SC), AMOD, 1, 1},
         {F2(GL_MODULATE, V, SC, K, SC), F2(GL_MODULATE, V, SA, K, SA), 2, 2}}},
    {2, {{F1(GL_REPLACE, K, SC), F1(GL_REPLACE, K, SA), 1, 1},
         {F3(GL_INTERPOLATE, T, SC, V, SC, V, SA), F1(GL_REPLACE, T, SA), 1, 1}}},
    {2, {{F2(GL_SUBTRACT, P, SC, T, SC), AMOD, 1, 1},
         {F2(GL_ADD, V, SC, T1, SA), F2(GL_ADD_SIGNED, V, SA, T0, SA), 1, 1}}},
    {2, {{F2(GL_MODULATE, T, SC, T1, OSC), F1(GL_REPLACE, T1, OSA), 1, 1},
         {F1(GL_REPLACE, V, SC), F1(GL_REPLACE, T0, OSA), 1, 1}}},
};

static const GLenum src_names[2][3] = {{GL_SOURCE0_RGB, GL_SOURCE1_RGB, GL_SOURCE2_RGB},
                                       {GL_SOURCE0_ALPHA, GL_SOURCE1_ALPHA, GL_SOURCE2_ALPHA}};
static const GLenum op_names[2][3] = {{GL_OPERAND0_RGB, GL_OPERAND1_RGB, GL_OPERAND2_RGB},
                                      {GL_OPERAND0_ALPHA, GL_OPERAND1_ALPHA, GL_OPERAND2_ALPHA}};

static void set_fn(int alpha, const Fn *f)
{
    int i;
    glTexEnvi(GL_TEXTURE_ENV, alpha ? GL_COMBINE_ALPHA : GL_COMBINE_RGB, (GLint)f->func);
    for (i = 0; i < 3; i++) {
        if (f->src[i] == 0)
            continue;
        glTexEnvi(GL_TEXTURE_ENV, src_names[alpha][i], (GLint)f->src[i]);
        glTexEnvi(GL_TEXTURE_ENV, op_names[alpha][i], (GLint)f->op[i]);
    }
}

static void set_unit(int unit, const Unit *u)
{
    glActiveTexture(GL_TEXTURE0 + unit);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    set_fn(0, &u->rgb);
    set_fn(1, &u->alpha);
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, u->rgb_scale);
    glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, u->alpha_scale);
}

static void texture(GLuint name, int which)
{
    unsigned char px[16 * 4];
    int i, j;
    for (j = 0; j < 4; j++)
        for (i = 0; i < 4; i++) {
            unsigned char *p = px + (j * 4 + i) * 4;
            if (which == 0) {
                p[0] = (unsigned char)(40 + 60 * i);
                p[1] = (unsigned char)(230 - 55 * j);
                p[2] = (unsigned char)(30 + 15 * i * j + 20 * ((i + j) & 1));
                p[3] = (unsigned char)(30 + 50 * j + 12 * i);
            } else {
                p[0] = (unsigned char)(210 - 50 * i);
                p[1] = (unsigned char)(60 + 30 * (i + j));
                p[2] = (unsigned char)(40 + 55 * j);
                p[3] = (unsigned char)(250 - 45 * i - 15 * j);
            }
        }
    glBindTexture(GL_TEXTURE_2D, name);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

static void vertex(float x0, float y0, float u, float v)
{
    glColor4f(0.15f + 0.7f * u, 0.85f - 0.6f * v, 0.25f + 0.3f * u + 0.35f * v,
              0.2f + 0.5f * u + 0.25f * v);
    glMultiTexCoord2f(GL_TEXTURE0, u, v);
    glMultiTexCoord2f(GL_TEXTURE1, v, u);
    glVertex2f(x0 + 2.37f + 27.3f * u, y0 + 2.21f + 27.4f * v);
}

static void log_env_i(const char *name, GLenum pname)
{
    GLint v = -1;
    glGetTexEnviv(GL_TEXTURE_ENV, pname, &v);
    log_printf("%s: 0x%04x\n", name, v);
}

static void log_env_f(const char *name, GLenum pname)
{
    GLfloat v[4] = {-1, -1, -1, -1};
    glGetTexEnvfv(GL_TEXTURE_ENV, pname, v);
    log_floats(name, v, pname == GL_TEXTURE_ENV_COLOR ? 4 : 1);
}

static void log_unit(const char *label)
{
    log_printf("%s:\n", label);
    log_env_i("  GL_TEXTURE_ENV_MODE", GL_TEXTURE_ENV_MODE);
    log_env_i("  GL_COMBINE_RGB", GL_COMBINE_RGB);
    log_env_i("  GL_COMBINE_ALPHA", GL_COMBINE_ALPHA);
    log_env_i("  GL_SOURCE0_RGB", GL_SOURCE0_RGB);
    log_env_i("  GL_SOURCE1_RGB", GL_SOURCE1_RGB);
    log_env_i("  GL_SOURCE2_RGB", GL_SOURCE2_RGB);
    log_env_i("  GL_SOURCE0_ALPHA", GL_SOURCE0_ALPHA);
    log_env_i("  GL_SOURCE1_ALPHA", GL_SOURCE1_ALPHA);
    log_env_i("  GL_SOURCE2_ALPHA", GL_SOURCE2_ALPHA);
    log_env_i("  GL_OPERAND0_RGB", GL_OPERAND0_RGB);
    log_env_i("  GL_OPERAND1_RGB", GL_OPERAND1_RGB);
    log_env_i("  GL_OPERAND2_RGB", GL_OPERAND2_RGB);
    log_env_i("  GL_OPERAND0_ALPHA", GL_OPERAND0_ALPHA);
    log_env_i("  GL_OPERAND1_ALPHA", GL_OPERAND1_ALPHA);
    log_env_i("  GL_OPERAND2_ALPHA", GL_OPERAND2_ALPHA);
    log_env_f("  GL_RGB_SCALE", GL_RGB_SCALE);
    log_env_f("  GL_ALPHA_SCALE", GL_ALPHA_SCALE);
    log_env_f("  GL_TEXTURE_ENV_COLOR", GL_TEXTURE_ENV_COLOR);
}

int main(int argc, char **argv)
{
    static const GLfloat k0[4] = {0.3f, 0.7f, 0.2f, 0.6f};
    static const GLfloat k1[4] = {0.8f, 0.4f, 0.55f, 0.25f};
    GLuint tex[2];
    int c;
    test_init(argc, argv, 256, 128);
    ortho_pixels();
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glGenTextures(2, tex);

    glActiveTexture(GL_TEXTURE2);
    log_unit("unit 2 defaults");

    glActiveTexture(GL_TEXTURE0);
    texture(tex[0], 0);
    glEnable(GL_TEXTURE_2D);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, k0);
    glActiveTexture(GL_TEXTURE1);
    texture(tex[1], 1);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, k1);

    for (c = 0; c < 32; c++) {
        const Case *k = &cases[c];
        float x0 = (c % 8) * 32.0f, y0 = 128.0f - (c / 8 + 1) * 32.0f;
        set_unit(0, &k->u[0]);
        set_unit(1, &k->u[1]);
        glActiveTexture(GL_TEXTURE1);
        if (k->units == 2)
            glEnable(GL_TEXTURE_2D);
        else
            glDisable(GL_TEXTURE_2D);
        glBegin(GL_QUADS);
        vertex(x0, y0, 0.0f, 0.0f);
        vertex(x0, y0, 1.0f, 0.0f);
        vertex(x0, y0, 1.0f, 1.0f);
        vertex(x0, y0, 0.0f, 1.0f);
        glEnd();
    }
    glActiveTexture(GL_TEXTURE1);
    log_unit("unit 1 after the last panel");
    log_error("error");
    finish_frame();
    return test_finish();
}
