/* Lighting, material, light model, shading, fog and current-value state
 * (log only): the defaults of GL_LIGHT0 (diffuse and specular 1) and
 * GL_LIGHT1 (0) for every parameter with glGetLightfv and glGetLightiv;
 * GL_POSITION and GL_SPOT_DIRECTION stored in eye coordinates (transformed
 * by the modelview current at glLightfv; the direction by its upper 3x3,
 * not normalised); material defaults and set values with glGetMaterialfv/iv;
 * light model, shade model, colour material and fog state; glIsEnabled of
 * the enables; every error of glLight, glMaterial, glGetMaterial,
 * glColorMaterial, glLightModel, glFog and glHint(GL_FOG_HINT), with the
 * state left unchanged; which of them are allowed between glBegin and glEnd;
 * glPushAttrib(GL_LIGHTING_BIT | GL_FOG_BIT) / glPopAttrib; the current
 * normal, secondary colour and fog coordinate.
 *
 * Mesa 22 accepts glLightf, glMaterialf, glLightModelf and glFogf with
 * vector parameters (GL_AMBIENT, GL_POSITION, GL_FOG_COLOR, ...), where the
 * spec has GL_INVALID_ENUM, and glGetLightiv truncates GL_POSITION and
 * GL_SPOT_EXPONENT where the spec rounds, so the test does not log those
 * cases (integer queries use values whose fraction is below one half, and
 * colours in [-1, 1]: Mesa turns larger ones into INT_MIN). Mesa's
 * glPopAttrib does not restore GL_FOG_COORDINATE_SOURCE (in the fog group
 * since GL 1.4), so it is left unchanged between the push and the pop. */
#define GL_GLEXT_PROTOTYPES
#include "common.h"
#include <GL/glext.h>

#ifndef GL_RESCALE_NORMAL
#define GL_RESCALE_NORMAL 0x803A
#endif
#ifndef GL_COLOR_SUM
#define GL_COLOR_SUM 0x8458
#endif
#ifndef GL_LIGHT_MODEL_COLOR_CONTROL
#define GL_LIGHT_MODEL_COLOR_CONTROL 0x81F8
#define GL_SINGLE_COLOR 0x81F9
#define GL_SEPARATE_SPECULAR_COLOR 0x81FA
#endif
#ifndef GL_FOG_COORDINATE_SOURCE
#define GL_FOG_COORDINATE_SOURCE 0x8450
#define GL_FOG_COORDINATE 0x8451
#define GL_FRAGMENT_DEPTH 0x8452
#define GL_CURRENT_FOG_COORDINATE 0x8453
#endif
#ifndef GL_CURRENT_SECONDARY_COLOR
#define GL_CURRENT_SECONDARY_COLOR 0x8459
#endif

struct pname {
    GLenum e;
    const char *name;
    int n;
};

static const struct pname light_pnames[] = {
    {GL_AMBIENT, "GL_AMBIENT", 4},
    {GL_DIFFUSE, "GL_DIFFUSE", 4},
    {GL_SPECULAR, "GL_SPECULAR", 4},
    {GL_POSITION, "GL_POSITION", 4},
    {GL_SPOT_DIRECTION, "GL_SPOT_DIRECTION", 3},
    {GL_SPOT_EXPONENT, "GL_SPOT_EXPONENT", 1},
    {GL_SPOT_CUTOFF, "GL_SPOT_CUTOFF", 1},
    {GL_CONSTANT_ATTENUATION, "GL_CONSTANT_ATTENUATION", 1},
    {GL_LINEAR_ATTENUATION, "GL_LINEAR_ATTENUATION", 1},
    {GL_QUADRATIC_ATTENUATION, "GL_QUADRATIC_ATTENUATION", 1},
};

static const struct pname material_pnames[] = {
    {GL_AMBIENT, "GL_AMBIENT", 4},
    {GL_DIFFUSE, "GL_DIFFUSE", 4},
    {GL_SPECULAR, "GL_SPECULAR", 4},
    {GL_EMISSION, "GL_EMISSION", 4},
    {GL_SHININESS, "GL_SHININESS", 1},
    {GL_COLOR_INDEXES, "GL_COLOR_INDEXES", 3},
};

static void setv(GLfloat *v, float a, float b, float c, float d)
{
    v[0] = a;
    v[1] = b;
    v[2] = c;
    v[3] = d;
}

static void log_ints(const char *name, const GLint *v, int n)
{
    int i;
    log_printf("%s:", name);
    for (i = 0; i < n; i++)
        log_printf(" %d", (int)v[i]);
    log_printf("\n");
}

static void log_light(GLenum light, const char *lname, int ints)
{
    char label[128];
    GLfloat v[4];
    GLint iv[4];
    size_t i;
    for (i = 0; i < sizeof light_pnames / sizeof light_pnames[0]; i++) {
        const struct pname *p = &light_pnames[i];
        setv(v, -9, -9, -9, -9);
        glGetLightfv(light, p->e, v);
        snprintf(label, sizeof label, "%s %s", lname, p->name);
        log_floats(label, v, p->n);
        if (ints) {
            iv[0] = iv[1] = iv[2] = iv[3] = -9;
            glGetLightiv(light, p->e, iv);
            snprintf(label, sizeof label, "%s %s (iv)", lname, p->name);
            log_ints(label, iv, p->n);
        }
    }
}

static void log_material(GLenum face, const char *fname, int ints)
{
    char label[128];
    GLfloat v[4];
    GLint iv[4];
    size_t i;
    for (i = 0; i < sizeof material_pnames / sizeof material_pnames[0]; i++) {
        const struct pname *p = &material_pnames[i];
        setv(v, -9, -9, -9, -9);
        glGetMaterialfv(face, p->e, v);
        snprintf(label, sizeof label, "%s %s", fname, p->name);
        log_floats(label, v, p->n);
        if (ints) {
            iv[0] = iv[1] = iv[2] = iv[3] = -9;
            glGetMaterialiv(face, p->e, iv);
            snprintf(label, sizeof label, "%s %s (iv)", fname, p->name);
            log_ints(label, iv, p->n);
        }
    }
}

static const char *enum_name(GLint e)
{
    switch (e) {
    case GL_FRONT: return "GL_FRONT";
    case GL_BACK: return "GL_BACK";
    case GL_FRONT_AND_BACK: return "GL_FRONT_AND_BACK";
    case GL_AMBIENT: return "GL_AMBIENT";
    case GL_DIFFUSE: return "GL_DIFFUSE";
    case GL_SPECULAR: return "GL_SPECULAR";
    case GL_EMISSION: return "GL_EMISSION";
    case GL_AMBIENT_AND_DIFFUSE: return "GL_AMBIENT_AND_DIFFUSE";
    case GL_SMOOTH: return "GL_SMOOTH";
    case GL_FLAT: return "GL_FLAT";
    case GL_SINGLE_COLOR: return "GL_SINGLE_COLOR";
    case GL_SEPARATE_SPECULAR_COLOR: return "GL_SEPARATE_SPECULAR_COLOR";
    case GL_LINEAR: return "GL_LINEAR";
    case GL_EXP: return "GL_EXP";
    case GL_EXP2: return "GL_EXP2";
    case GL_FOG_COORDINATE: return "GL_FOG_COORDINATE";
    case GL_FRAGMENT_DEPTH: return "GL_FRAGMENT_DEPTH";
    case GL_DONT_CARE: return "GL_DONT_CARE";
    case GL_FASTEST: return "GL_FASTEST";
    case GL_NICEST: return "GL_NICEST";
    default: return "other";
    }
}

static void log_enum(const char *name, GLenum pname)
{
    GLint v = -1;
    glGetIntegerv(pname, &v);
    log_printf("%s: %s\n", name, enum_name(v));
}

static void log_int(const char *name, GLenum pname)
{
    GLint v = -1;
    glGetIntegerv(pname, &v);
    log_printf("%s: %d\n", name, (int)v);
}

static void log_float1(const char *name, GLenum pname)
{
    GLfloat v[4];
    setv(v, -9, -9, -9, -9);
    glGetFloatv(pname, v);
    log_floats(name, v, 1);
}

static void log_model_and_fog(const char *when)
{
    GLfloat v[4];
    GLint iv[4];
    GLboolean b[4];
    char label[128];
    log_printf("-- light model, shading, colour material, fog: %s\n", when);
    glGetFloatv(GL_LIGHT_MODEL_AMBIENT, v);
    log_floats("GL_LIGHT_MODEL_AMBIENT", v, 4);
    glGetIntegerv(GL_LIGHT_MODEL_AMBIENT, iv);
    log_ints("GL_LIGHT_MODEL_AMBIENT (glGetIntegerv)", iv, 4);
    log_int("GL_LIGHT_MODEL_TWO_SIDE", GL_LIGHT_MODEL_TWO_SIDE);
    b[0] = 7;
    glGetBooleanv(GL_LIGHT_MODEL_TWO_SIDE, b);
    log_printf("GL_LIGHT_MODEL_TWO_SIDE (glGetBooleanv): %d\n", (int)b[0]);
    log_int("GL_LIGHT_MODEL_LOCAL_VIEWER", GL_LIGHT_MODEL_LOCAL_VIEWER);
    log_enum("GL_LIGHT_MODEL_COLOR_CONTROL", GL_LIGHT_MODEL_COLOR_CONTROL);
    log_enum("GL_SHADE_MODEL", GL_SHADE_MODEL);
    log_enum("GL_COLOR_MATERIAL_FACE", GL_COLOR_MATERIAL_FACE);
    log_enum("GL_COLOR_MATERIAL_PARAMETER", GL_COLOR_MATERIAL_PARAMETER);
    log_enum("GL_FOG_MODE", GL_FOG_MODE);
    log_float1("GL_FOG_DENSITY", GL_FOG_DENSITY);
    log_float1("GL_FOG_START", GL_FOG_START);
    log_float1("GL_FOG_END", GL_FOG_END);
    log_float1("GL_FOG_INDEX", GL_FOG_INDEX);
    glGetFloatv(GL_FOG_COLOR, v);
    log_floats("GL_FOG_COLOR", v, 4);
    log_enum("GL_FOG_COORDINATE_SOURCE", GL_FOG_COORDINATE_SOURCE);
    log_enum("GL_FOG_HINT", GL_FOG_HINT);
    snprintf(label, sizeof label, "enabled: lighting %d color_material %d normalize %d rescale_normal %d fog %d color_sum %d",
             (int)glIsEnabled(GL_LIGHTING), (int)glIsEnabled(GL_COLOR_MATERIAL),
             (int)glIsEnabled(GL_NORMALIZE), (int)glIsEnabled(GL_RESCALE_NORMAL),
             (int)glIsEnabled(GL_FOG), (int)glIsEnabled(GL_COLOR_SUM));
    log_printf("%s\n", label);
    log_printf("enabled lights: %d %d %d %d %d %d %d %d\n", (int)glIsEnabled(GL_LIGHT0),
               (int)glIsEnabled(GL_LIGHT1), (int)glIsEnabled(GL_LIGHT2), (int)glIsEnabled(GL_LIGHT3),
               (int)glIsEnabled(GL_LIGHT4), (int)glIsEnabled(GL_LIGHT5), (int)glIsEnabled(GL_LIGHT6),
               (int)glIsEnabled(GL_LIGHT7));
}

int main(int argc, char **argv)
{
    GLfloat v[4], w[4];
    GLint iv[4], max_lights = 0;
    GLenum bad_light;
    test_init(argc, argv, 16, 16);
    log_error("initial error");

    log_printf("== defaults\n");
    glGetIntegerv(GL_MAX_LIGHTS, &max_lights);
    log_printf("GL_MAX_LIGHTS at least 8: %s\n", max_lights >= 8 ? "yes" : "no");
    bad_light = GL_LIGHT0 + (GLenum)max_lights;
    log_light(GL_LIGHT0, "GL_LIGHT0", 1);
    log_light(GL_LIGHT1, "GL_LIGHT1", 1);
    log_light(GL_LIGHT7, "GL_LIGHT7", 0);
    log_material(GL_FRONT, "GL_FRONT", 1);
    log_material(GL_BACK, "GL_BACK", 0);
    log_model_and_fog("defaults");
    glGetFloatv(GL_CURRENT_NORMAL, v);
    log_floats("GL_CURRENT_NORMAL", v, 3);
    glGetFloatv(GL_CURRENT_SECONDARY_COLOR, v);
    log_floats("GL_CURRENT_SECONDARY_COLOR", v, 4);
    log_float1("GL_CURRENT_FOG_COORDINATE", GL_CURRENT_FOG_COORDINATE);
    log_error("error after defaults");

    log_printf("== set values\n");
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(1.0f, 2.0f, 3.0f);
    glRotatef(90.0f, 0.0f, 0.0f, 1.0f); /* (x, y, z) -> (-y, x, z) */
    glScalef(2.0f, 2.0f, 2.0f);
    setv(v, 0.125f, -0.125f, 1.5f, 1.0f);
    glLightfv(GL_LIGHT1, GL_POSITION, v);  /* eye: (1.25, 2.25, 6, 1) */
    setv(v, 0.5f, 0.25f, -1.0f, 0.0f);
    glLightfv(GL_LIGHT2, GL_POSITION, v);  /* directional: (-0.5, 1, -2, 0) */
    setv(v, 1.0f, 0.0f, -1.0f, 0.0f);
    glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, v); /* (0, 2, -2), not normalised */
    setv(v, 1.0f, 2.0f, 4.0f, 2.0f);
    glLightfv(GL_LIGHT3, GL_POSITION, v);  /* w = 2 kept: (-2, 6, 14, 2) */
    glLoadIdentity();
    iv[0] = 3;
    iv[1] = -4;
    iv[2] = 5;
    iv[3] = 1;
    glLightiv(GL_LIGHT4, GL_POSITION, iv);
    setv(v, 0.1f, 0.2f, 0.3f, 0.4f);
    glLightfv(GL_LIGHT1, GL_AMBIENT, v);
    setv(v, 0.5f, 0.6f, 0.7f, 0.8f);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, v);
    setv(v, 0.75f, -0.5f, 0.25f, 1.0f);
    glLightfv(GL_LIGHT1, GL_SPECULAR, v); /* not clamped */
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 12.25f);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 45.0f);
    glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 0.375f);
    glLighti(GL_LIGHT1, GL_LINEAR_ATTENUATION, 2);
    setv(v, 0.125f, 0, 0, 0);
    glLightfv(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, v);
    log_light(GL_LIGHT1, "GL_LIGHT1", 1);
    glGetLightfv(GL_LIGHT2, GL_POSITION, v);
    log_floats("GL_LIGHT2 GL_POSITION", v, 4);
    glGetLightfv(GL_LIGHT3, GL_POSITION, v);
    log_floats("GL_LIGHT3 GL_POSITION", v, 4);
    glGetLightfv(GL_LIGHT4, GL_POSITION, v);
    log_floats("GL_LIGHT4 GL_POSITION (from glLightiv)", v, 4);
    iv[0] = 0x7fffffff;
    iv[1] = 0;
    iv[2] = 0x7fffffff / 2;
    iv[3] = 0x7fffffff;
    glLightiv(GL_LIGHT4, GL_DIFFUSE, iv);
    glGetLightfv(GL_LIGHT4, GL_DIFFUSE, v);
    log_floats("GL_LIGHT4 GL_DIFFUSE (from glLightiv)", v, 4);
    glLightf(GL_LIGHT4, GL_SPOT_CUTOFF, 0.0f);
    glLightf(GL_LIGHT4, GL_SPOT_EXPONENT, 128.0f);
    glGetLightfv(GL_LIGHT4, GL_SPOT_CUTOFF, v);
    glGetLightfv(GL_LIGHT4, GL_SPOT_EXPONENT, v + 1);
    log_floats("GL_LIGHT4 cutoff 0 and exponent 128 accepted", v, 2);
    log_error("error after glLight");

    setv(v, 0.1f, 0.2f, 0.3f, 0.4f);
    glMaterialfv(GL_FRONT, GL_AMBIENT, v);
    setv(v, 0.9f, 0.8f, 0.7f, 0.6f);
    glMaterialfv(GL_BACK, GL_DIFFUSE, v);
    setv(v, 0.3f, 0.3f, 0.1f, 0.9f);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, v);
    setv(v, -0.25f, 0.5f, 0.875f, 0.5f);
    glMaterialfv(GL_FRONT, GL_EMISSION, v); /* not clamped */
    glMaterialf(GL_FRONT, GL_SHININESS, 32.25f);
    glMateriali(GL_BACK, GL_SHININESS, 128);
    setv(v, 1.0f, 5.0f, 9.0f, 0.0f);
    glMaterialfv(GL_FRONT, GL_COLOR_INDEXES, v);
    setv(v, 0.5f, 0.25f, 0.75f, 1.0f);
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, v);
    log_material(GL_FRONT, "GL_FRONT", 1);
    log_material(GL_BACK, "GL_BACK", 0);
    log_error("error after glMaterial");

    setv(v, 0.3f, -0.2f, 0.875f, 0.5f);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, v); /* not clamped */
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 5);
    glLightModelf(GL_LIGHT_MODEL_LOCAL_VIEWER, 0.5f);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glShadeModel(GL_FLAT);
    glColorMaterial(GL_BACK, GL_SPECULAR);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_DENSITY, 0.375f);
    glFogf(GL_FOG_START, -2.5f);
    glFogi(GL_FOG_END, 40);
    glFogf(GL_FOG_INDEX, 3.0f);
    setv(v, 1.5f, -0.5f, 0.25f, 0.75f);
    glFogfv(GL_FOG_COLOR, v); /* clamped to [0, 1] */
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
    glHint(GL_FOG_HINT, GL_NICEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_NORMALIZE);
    glEnable(GL_RESCALE_NORMAL);
    glEnable(GL_FOG);
    glEnable(GL_COLOR_SUM);
    glEnable(GL_LIGHT2);
    glEnable(GL_LIGHT5);
    glEnable(GL_LIGHT7);
    log_model_and_fog("set");
    glFogf(GL_FOG_MODE, (GLfloat)GL_EXP2);
    log_enum("GL_FOG_MODE from glFogf", GL_FOG_MODE);
    iv[0] = GL_EXP;
    glFogiv(GL_FOG_MODE, iv);
    log_enum("GL_FOG_MODE from glFogiv", GL_FOG_MODE);
    glGetIntegerv(GL_FOG_COLOR, iv);
    log_ints("GL_FOG_COLOR (glGetIntegerv)", iv, 4);
    glGetIntegerv(GL_FOG_END, iv);
    log_ints("GL_FOG_END (glGetIntegerv)", iv, 1);
    log_error("error after set");

    log_printf("== errors (state unchanged)\n");
    glLightf(bad_light, GL_SPOT_EXPONENT, 1.0f);
    log_error("glLightf(GL_LIGHT0 + GL_MAX_LIGHTS)");
    glLightfv(bad_light, GL_AMBIENT, v);
    log_error("glLightfv(GL_LIGHT0 + GL_MAX_LIGHTS)");
    glGetLightfv(bad_light, GL_AMBIENT, w);
    log_error("glGetLightfv(GL_LIGHT0 + GL_MAX_LIGHTS)");
    glLightf(GL_LIGHT1, GL_SHININESS, 1.0f);
    log_error("glLightf(GL_SHININESS)");
    glLightfv(GL_LIGHT1, GL_EMISSION, v);
    log_error("glLightfv(GL_EMISSION)");
    glGetLightfv(GL_LIGHT1, GL_SHININESS, w);
    log_error("glGetLightfv(GL_SHININESS)");
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, -0.5f);
    log_error("GL_SPOT_EXPONENT -0.5");
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 128.5f);
    log_error("GL_SPOT_EXPONENT 128.5");
    glLighti(GL_LIGHT1, GL_SPOT_EXPONENT, 129);
    log_error("GL_SPOT_EXPONENT 129 (glLighti)");
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, -1.0f);
    log_error("GL_SPOT_CUTOFF -1");
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 90.5f);
    log_error("GL_SPOT_CUTOFF 90.5");
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 179.0f);
    log_error("GL_SPOT_CUTOFF 179");
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 181.0f);
    log_error("GL_SPOT_CUTOFF 181");
    glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, -0.5f);
    log_error("GL_CONSTANT_ATTENUATION -0.5");
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, -1.0f);
    log_error("GL_LINEAR_ATTENUATION -1");
    glLighti(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, -2);
    log_error("GL_QUADRATIC_ATTENUATION -2");
    glGetLightfv(GL_LIGHT1, GL_SPOT_EXPONENT, w);
    glGetLightfv(GL_LIGHT1, GL_SPOT_CUTOFF, w + 1);
    glGetLightfv(GL_LIGHT1, GL_CONSTANT_ATTENUATION, w + 2);
    glGetLightfv(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, w + 3);
    log_floats("GL_LIGHT1 exponent, cutoff, constant, quadratic unchanged", w, 4);

    glMaterialf(GL_FRONT, GL_SHININESS, -1.0f);
    log_error("GL_SHININESS -1");
    glMaterialf(GL_FRONT, GL_SHININESS, 128.5f);
    log_error("GL_SHININESS 128.5");
    glMateriali(GL_BACK, GL_SHININESS, 200);
    log_error("GL_SHININESS 200 (glMateriali)");
    glGetMaterialfv(GL_FRONT, GL_SHININESS, w);
    glGetMaterialfv(GL_BACK, GL_SHININESS, w + 1);
    log_floats("shininess unchanged", w, 2);
    glMaterialfv(GL_LEFT, GL_AMBIENT, v);
    log_error("glMaterialfv(GL_LEFT)");
    glMaterialfv(GL_FRONT, GL_POSITION, v);
    log_error("glMaterialfv(GL_POSITION)");
    glMaterialfv(GL_FRONT, GL_SPOT_CUTOFF, v);
    log_error("glMaterialfv(GL_SPOT_CUTOFF)");
    glGetMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, w);
    log_error("glGetMaterialfv(GL_FRONT_AND_BACK)");
    glGetMaterialiv(GL_FRONT_AND_BACK, GL_DIFFUSE, iv);
    log_error("glGetMaterialiv(GL_FRONT_AND_BACK)");
    glGetMaterialfv(GL_FRONT, GL_POSITION, w);
    log_error("glGetMaterialfv(GL_POSITION)");
    glGetMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, w);
    log_error("glGetMaterialfv(GL_AMBIENT_AND_DIFFUSE)");
    glColorMaterial(GL_LEFT, GL_DIFFUSE);
    log_error("glColorMaterial(GL_LEFT)");
    glColorMaterial(GL_FRONT, GL_SHININESS);
    log_error("glColorMaterial(GL_SHININESS)");
    glColorMaterial(GL_FRONT, GL_POSITION);
    log_error("glColorMaterial(GL_POSITION)");
    glLightModeli(GL_LIGHT0, 1);
    log_error("glLightModeli(GL_LIGHT0)");
    glLightModelf(GL_SHININESS, 1.0f);
    log_error("glLightModelf(GL_SHININESS)");
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_FLAT);
    log_error("glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_FLAT)");
    glShadeModel(GL_LINE);
    log_error("glShadeModel(GL_LINE)");
    glFogi(GL_FOG_MODE, GL_LINE);
    log_error("glFogi(GL_FOG_MODE, GL_LINE)");
    glFogf(GL_FOG_MODE, 1.0f);
    log_error("glFogf(GL_FOG_MODE, 1)");
    glFogf(GL_FOG_DENSITY, -0.25f);
    log_error("glFogf(GL_FOG_DENSITY, -0.25)");
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_LINEAR);
    log_error("glFogi(GL_FOG_COORDINATE_SOURCE, GL_LINEAR)");
    glFogf(GL_LIGHT0, 1.0f);
    log_error("glFogf(GL_LIGHT0)");
    glHint(GL_FOG_HINT, GL_LINE);
    log_error("glHint(GL_FOG_HINT, GL_LINE)");
    log_model_and_fog("after the errors");

    log_printf("== inside glBegin/glEnd\n");
    glBegin(GL_POINTS);
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 3.0f);
    glEnd();
    log_error("glLightf");
    glBegin(GL_POINTS);
    glGetLightfv(GL_LIGHT1, GL_AMBIENT, w);
    glEnd();
    log_error("glGetLightfv");
    glBegin(GL_POINTS);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 0);
    glEnd();
    log_error("glLightModeli");
    glBegin(GL_POINTS);
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnd();
    log_error("glColorMaterial");
    glBegin(GL_POINTS);
    glShadeModel(GL_SMOOTH);
    glEnd();
    log_error("glShadeModel");
    glBegin(GL_POINTS);
    glFogf(GL_FOG_DENSITY, 2.0f);
    glEnd();
    log_error("glFogf");
    glBegin(GL_POINTS);
    glGetMaterialfv(GL_FRONT, GL_AMBIENT, w);
    glEnd();
    log_error("glGetMaterialfv");
    glBegin(GL_POINTS);
    glMaterialf(GL_FRONT, GL_SHININESS, 3.25f);
    glEnd();
    log_error("glMaterialf (allowed)");
    glGetMaterialfv(GL_FRONT, GL_SHININESS, w);
    log_floats("GL_FRONT GL_SHININESS set inside glBegin", w, 1);
    glBegin(GL_POINTS);
    glNormal3f(0.0f, 1.0f, 0.0f);
    glSecondaryColor3f(0.5f, 0.5f, 0.5f);
    glFogCoordf(1.0f);
    glEnd();
    log_error("glNormal, glSecondaryColor, glFogCoord (allowed)");
    log_model_and_fog("after glBegin/glEnd");

    log_printf("== glPushAttrib(GL_LIGHTING_BIT | GL_FOG_BIT)\n");
    glPushAttrib(GL_LIGHTING_BIT | GL_FOG_BIT);
    setv(w, 7.0f, 8.0f, 9.0f, 1.0f);
    glLightfv(GL_LIGHT1, GL_POSITION, w);
    setv(v, 0.9f, 0.9f, 0.1f, 1.0f);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, v);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 180.0f);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.0f);
    glMaterialfv(GL_FRONT, GL_AMBIENT, v);
    glMaterialf(GL_BACK, GL_SHININESS, 1.0f);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, v);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 0);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 0);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    glShadeModel(GL_SMOOTH);
    glColorMaterial(GL_FRONT_AND_BACK, GL_EMISSION);
    glFogi(GL_FOG_MODE, GL_EXP2);
    glFogf(GL_FOG_DENSITY, 2.0f);
    glFogf(GL_FOG_START, 1.0f);
    glFogf(GL_FOG_END, 2.0f);
    glFogfv(GL_FOG_COLOR, v);
    glDisable(GL_LIGHTING);
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_FOG);
    glDisable(GL_LIGHT2);
    glEnable(GL_LIGHT3);
    log_model_and_fog("changed after the push");
    glPopAttrib();
    log_error("glPopAttrib");
    log_model_and_fog("after the pop");
    log_light(GL_LIGHT1, "GL_LIGHT1 after the pop", 0);
    glGetMaterialfv(GL_FRONT, GL_AMBIENT, w);
    log_floats("GL_FRONT GL_AMBIENT after the pop", w, 4);
    glGetMaterialfv(GL_BACK, GL_SHININESS, w);
    log_floats("GL_BACK GL_SHININESS after the pop", w, 1);

    log_printf("== current values\n");
    glGetFloatv(GL_CURRENT_NORMAL, v);
    log_floats("GL_CURRENT_NORMAL after glNormal3f(0, 1, 0)", v, 3);
    glNormal3f(0.25f, -2.0f, 3.5f);
    glGetFloatv(GL_CURRENT_NORMAL, v);
    log_floats("GL_CURRENT_NORMAL after glNormal3f(0.25, -2, 3.5) (not normalised)", v, 3);
    glNormal3d(1.5, 0.0, -0.5);
    glGetFloatv(GL_CURRENT_NORMAL, v);
    log_floats("GL_CURRENT_NORMAL after glNormal3d", v, 3);
    glNormal3b(127, 64, -128);
    glGetFloatv(GL_CURRENT_NORMAL, v);
    log_floats("GL_CURRENT_NORMAL after glNormal3b(127, 64, -128)", v, 3);
    glNormal3s(32767, 0, -32768);
    glGetFloatv(GL_CURRENT_NORMAL, v);
    log_floats("GL_CURRENT_NORMAL after glNormal3s(32767, 0, -32768)", v, 3);
    glGetFloatv(GL_CURRENT_SECONDARY_COLOR, v);
    log_floats("GL_CURRENT_SECONDARY_COLOR after glSecondaryColor3f(0.5, 0.5, 0.5)", v, 4);
    glSecondaryColor3f(0.25f, 1.5f, -0.5f);
    glGetFloatv(GL_CURRENT_SECONDARY_COLOR, v);
    log_floats("GL_CURRENT_SECONDARY_COLOR after glSecondaryColor3f(0.25, 1.5, -0.5)", v, 4);
    glSecondaryColor3ub(255, 51, 0);
    glGetFloatv(GL_CURRENT_SECONDARY_COLOR, v);
    log_floats("GL_CURRENT_SECONDARY_COLOR after glSecondaryColor3ub(255, 51, 0)", v, 4);
    glGetFloatv(GL_CURRENT_FOG_COORDINATE, v);
    log_floats("GL_CURRENT_FOG_COORDINATE after glFogCoordf(1)", v, 1);
    glFogCoordf(-2.75f);
    glGetFloatv(GL_CURRENT_FOG_COORDINATE, v);
    log_floats("GL_CURRENT_FOG_COORDINATE after glFogCoordf(-2.75)", v, 1);
    glFogCoordd(12.5);
    glGetFloatv(GL_CURRENT_FOG_COORDINATE, v);
    log_floats("GL_CURRENT_FOG_COORDINATE after glFogCoordd(12.5)", v, 1);
    log_error("final error");
    return test_finish();
}
