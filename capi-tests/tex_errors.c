/* Errors, limits and default state of the texturing entry points (log
 * only). One glGetError after each bad call: bad targets, levels, sizes,
 * borders, internal formats, format/type pairs, sub-image ranges, bindings
 * of a name to another target, texture parameters, environment and
 * coordinate generation values, texture units; proxy textures (a size
 * beyond GL_MAX_TEXTURE_SIZE gives width 0, no error). Limits are logged
 * as "at least N"; defaults of texture objects, the environment, texgen,
 * enables and unspecified levels exactly; a glPushAttrib(GL_TEXTURE_BIT)
 * round trip. (Mesa supports non-power-of-two textures and more internal
 * formats and compare functions than OpenGL 1.5, so no case here depends on
 * those: a width "not 2^n + 2b" is only tested as one smaller than the two
 * border texels. Mesa also accepts glActiveTexture up to its 128-192
 * combined image units, so the bad unit is GL_TEXTURE0 + 1000, and it
 * accepts glTexEnvi / glTexGeni with vector parameters, not tested.) */
#include "common.h"

static unsigned char pixels[64 * 64 * 4];

static void err(const char *label)
{
    log_error(label);
}

static void yes(const char *what, int cond)
{
    log_printf("%s: %s\n", what, cond ? "yes" : "no");
}

static int log2i(int v)
{
    int k = 0;
    while ((1 << (k + 1)) <= v)
        k++;
    return k;
}

static void log_tex_param_i(const char *name, GLenum target, GLenum pname)
{
    GLint v = -7;
    glGetTexParameteriv(target, pname, &v);
    log_printf("  %s: 0x%04x\n", name, v);
}

static void log_tex_param_f(const char *name, GLenum target, GLenum pname, int n)
{
    GLfloat v[4] = {-7, -7, -7, -7};
    char label[80];
    glGetTexParameterfv(target, pname, v);
    snprintf(label, sizeof label, "  %s", name);
    log_floats(label, v, n);
}

static void log_env_i(const char *name, GLenum target, GLenum pname)
{
    GLint v = -7;
    glGetTexEnviv(target, pname, &v);
    log_printf("  %s: 0x%04x\n", name, v);
}

static void log_env_f(const char *name, GLenum target, GLenum pname, int n)
{
    GLfloat v[4] = {-7, -7, -7, -7};
    char label[80];
    glGetTexEnvfv(target, pname, v);
    snprintf(label, sizeof label, "  %s", name);
    log_floats(label, v, n);
}

static void log_gen(const char *name, GLenum coord)
{
    GLint mode = -7;
    GLfloat p[4];
    char label[80];
    glGetTexGeniv(coord, GL_TEXTURE_GEN_MODE, &mode);
    log_printf("  %s GL_TEXTURE_GEN_MODE: 0x%04x\n", name, mode);
    glGetTexGenfv(coord, GL_OBJECT_PLANE, p);
    snprintf(label, sizeof label, "  %s GL_OBJECT_PLANE", name);
    log_floats(label, p, 4);
    glGetTexGenfv(coord, GL_EYE_PLANE, p);
    snprintf(label, sizeof label, "  %s GL_EYE_PLANE", name);
    log_floats(label, p, 4);
}

static void object_defaults(const char *label, GLenum target)
{
    log_printf("%s:\n", label);
    log_tex_param_i("GL_TEXTURE_MIN_FILTER", target, GL_TEXTURE_MIN_FILTER);
    log_tex_param_i("GL_TEXTURE_MAG_FILTER", target, GL_TEXTURE_MAG_FILTER);
    log_tex_param_i("GL_TEXTURE_WRAP_S", target, GL_TEXTURE_WRAP_S);
    log_tex_param_i("GL_TEXTURE_WRAP_T", target, GL_TEXTURE_WRAP_T);
    log_tex_param_i("GL_TEXTURE_WRAP_R", target, GL_TEXTURE_WRAP_R);
    log_tex_param_f("GL_TEXTURE_BORDER_COLOR", target, GL_TEXTURE_BORDER_COLOR, 4);
    log_tex_param_f("GL_TEXTURE_PRIORITY", target, GL_TEXTURE_PRIORITY, 1);
    log_tex_param_f("GL_TEXTURE_MIN_LOD", target, GL_TEXTURE_MIN_LOD, 1);
    log_tex_param_f("GL_TEXTURE_MAX_LOD", target, GL_TEXTURE_MAX_LOD, 1);
    log_tex_param_i("GL_TEXTURE_BASE_LEVEL", target, GL_TEXTURE_BASE_LEVEL);
    log_tex_param_i("GL_TEXTURE_MAX_LEVEL", target, GL_TEXTURE_MAX_LEVEL);
    log_tex_param_f("GL_TEXTURE_LOD_BIAS", target, GL_TEXTURE_LOD_BIAS, 1);
    log_tex_param_i("GL_DEPTH_TEXTURE_MODE", target, GL_DEPTH_TEXTURE_MODE);
    log_tex_param_i("GL_TEXTURE_COMPARE_MODE", target, GL_TEXTURE_COMPARE_MODE);
    log_tex_param_i("GL_TEXTURE_COMPARE_FUNC", target, GL_TEXTURE_COMPARE_FUNC);
    log_tex_param_i("GL_GENERATE_MIPMAP", target, GL_GENERATE_MIPMAP);
}

int main(int argc, char **argv)
{
    GLint max_size = 0, units = 0, iv[4];
    GLfloat fv[4];
    GLuint tex[6];
    int i, maxlevel;
    test_init(argc, argv, 16, 16);
    memset(pixels, 128, sizeof pixels);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);

    /* Limits. */
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
    log_printf("GL_MAX_TEXTURE_SIZE at least 64: %s\n", max_size >= 64 ? "yes" : "no");
    glGetIntegerv(GL_MAX_TEXTURE_UNITS, &units);
    log_printf("GL_MAX_TEXTURE_UNITS at least 2: %s\n", units >= 2 ? "yes" : "no");
    glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, iv);
    log_printf("GL_MAX_3D_TEXTURE_SIZE at least 16: %s\n", iv[0] >= 16 ? "yes" : "no");
    glGetIntegerv(GL_MAX_CUBE_MAP_TEXTURE_SIZE, iv);
    log_printf("GL_MAX_CUBE_MAP_TEXTURE_SIZE at least 16: %s\n", iv[0] >= 16 ? "yes" : "no");
    glGetFloatv(GL_MAX_TEXTURE_LOD_BIAS, fv);
    log_printf("GL_MAX_TEXTURE_LOD_BIAS at least 2: %s\n", fv[0] >= 2.0f ? "yes" : "no");
    err("limits");
    maxlevel = log2i(max_size);

    /* Default state. */
    log_printf("defaults:\n");
    glGetIntegerv(GL_ACTIVE_TEXTURE, iv);
    glGetIntegerv(GL_CLIENT_ACTIVE_TEXTURE, iv + 1);
    log_printf("  GL_ACTIVE_TEXTURE 0x%04x GL_CLIENT_ACTIVE_TEXTURE 0x%04x\n", iv[0], iv[1]);
    for (i = 0; i < 2; i++) {
        glActiveTexture(GL_TEXTURE0 + i);
        log_printf("  unit %d enabled 1D %d 2D %d 3D %d cube %d, gen S %d T %d R %d Q %d\n", i,
                   glIsEnabled(GL_TEXTURE_1D), glIsEnabled(GL_TEXTURE_2D), glIsEnabled(GL_TEXTURE_3D),
                   glIsEnabled(GL_TEXTURE_CUBE_MAP), glIsEnabled(GL_TEXTURE_GEN_S),
                   glIsEnabled(GL_TEXTURE_GEN_T), glIsEnabled(GL_TEXTURE_GEN_R),
                   glIsEnabled(GL_TEXTURE_GEN_Q));
        glGetIntegerv(GL_TEXTURE_BINDING_1D, iv);
        glGetIntegerv(GL_TEXTURE_BINDING_2D, iv + 1);
        glGetIntegerv(GL_TEXTURE_BINDING_3D, iv + 2);
        glGetIntegerv(GL_TEXTURE_BINDING_CUBE_MAP, iv + 3);
        log_printf("  unit %d bindings %d %d %d %d\n", i, iv[0], iv[1], iv[2], iv[3]);
        glGetFloatv(GL_CURRENT_TEXTURE_COORDS, fv);
        log_floats("  GL_CURRENT_TEXTURE_COORDS", fv, 4);
    }
    glActiveTexture(GL_TEXTURE0);
    log_env_i("GL_TEXTURE_ENV_MODE", GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE);
    log_env_f("GL_TEXTURE_ENV_COLOR", GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, 4);
    log_env_i("GL_COMBINE_RGB", GL_TEXTURE_ENV, GL_COMBINE_RGB);
    log_env_i("GL_COMBINE_ALPHA", GL_TEXTURE_ENV, GL_COMBINE_ALPHA);
    log_env_f("GL_RGB_SCALE", GL_TEXTURE_ENV, GL_RGB_SCALE, 1);
    log_env_f("GL_ALPHA_SCALE", GL_TEXTURE_ENV, GL_ALPHA_SCALE, 1);
    log_env_f("unit GL_TEXTURE_LOD_BIAS", GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 1);
    log_gen("S", GL_S);
    log_gen("T", GL_T);
    log_gen("R", GL_R);
    log_gen("Q", GL_Q);
    glGenTextures(6, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    object_defaults("new 2D texture object", GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, 0);
    object_defaults("default 2D texture (name 0)", GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_3D, tex[1]);
    log_printf("new 3D texture:\n");
    log_tex_param_i("GL_TEXTURE_WRAP_R", GL_TEXTURE_3D, GL_TEXTURE_WRAP_R);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, iv);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, iv + 1);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_BORDER, iv + 2);
    log_printf("unspecified level: width %d height %d border %d\n", iv[0], iv[1], iv[2]);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_RED_SIZE, iv);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_ALPHA_SIZE, iv + 1);
    log_printf("unspecified level: red size %d alpha size %d\n", iv[0], iv[1]);
    {
        GLfloat m[16];
        glGetFloatv(GL_TEXTURE_MATRIX, m);
        log_matrix("texture matrix", m);
    }
    err("default queries");

    /* glTexImage*. */
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexImage2D(GL_TEXTURE_1D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    err("glTexImage2D target GL_TEXTURE_1D");
    glTexImage2D(GL_TEXTURE_2D, -1, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    err("glTexImage2D level -1");
    glTexImage2D(GL_TEXTURE_2D, maxlevel + 1, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    err("glTexImage2D level log2(max) + 1");
    glTexImage2D(GL_TEXTURE_2D, maxlevel, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    err("glTexImage2D level log2(max), 1x1");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, -4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    err("glTexImage2D width -4");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, -1, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    err("glTexImage2D height -1");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    err("glTexImage2D width 1 with border 1");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 6, 6, 2, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    err("glTexImage2D border 2");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2 * max_size, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    err("glTexImage2D width 2 * GL_MAX_TEXTURE_SIZE");
    glTexImage2D(GL_TEXTURE_2D, 0, 0, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    err("glTexImage2D internalformat 0");
    glTexImage2D(GL_TEXTURE_2D, 0, 5, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    err("glTexImage2D internalformat 5");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_UNSIGNED_BYTE, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    err("glTexImage2D internalformat GL_UNSIGNED_BYTE");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_FLOAT, GL_UNSIGNED_BYTE, pixels);
    err("glTexImage2D format GL_FLOAT");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_RGBA, pixels);
    err("glTexImage2D type GL_RGBA");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, pixels);
    err("glTexImage2D GL_RGBA with GL_UNSIGNED_SHORT_5_6_5");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGB, GL_UNSIGNED_INT_8_8_8_8, pixels);
    err("glTexImage2D GL_RGB with GL_UNSIGNED_INT_8_8_8_8");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_BITMAP, pixels);
    err("glTexImage2D GL_RGBA with GL_BITMAP");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_DEPTH_COMPONENT, GL_FLOAT, pixels);
    err("glTexImage2D internal GL_RGBA from GL_DEPTH_COMPONENT data");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    err("glTexImage2D internal GL_DEPTH_COMPONENT from GL_RGBA data");
    glTexImage2D(GL_TEXTURE_2D, 0, 3, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, pixels);
    err("glTexImage2D internalformat 3 (valid)");
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, iv);
    yes("  internal format after internalformat 3 is 3 or GL_RGB", iv[0] == 3 || iv[0] == GL_RGB);
    glBegin(GL_TRIANGLES);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    glEnd();
    err("glTexImage2D between glBegin and glEnd");
    glTexImage1D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    err("glTexImage1D target GL_TEXTURE_2D");
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 4, 3, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    err("glTexImage1D border 3");
    glTexImage3D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    err("glTexImage3D target GL_TEXTURE_2D");
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, -2, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    err("glTexImage3D depth -2");
    glTexImage2D(GL_TEXTURE_CUBE_MAP, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    err("glTexImage2D target GL_TEXTURE_CUBE_MAP");
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 0, GL_RGBA, 8, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    err("glTexImage2D cube face 8x4");

    /* Proxy textures. */
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    err("proxy 64x64");
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, iv);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, iv + 1);
    log_printf("  proxy 64x64: width %d height %d\n", iv[0], iv[1]);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 2 * max_size, 2 * max_size, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, NULL);
    err("proxy 2 * GL_MAX_TEXTURE_SIZE");
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, iv);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, iv + 1);
    log_printf("  proxy too large: width %d height %d\n", iv[0], iv[1]);
    glTexImage1D(GL_PROXY_TEXTURE_1D, 0, GL_RGBA, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_1D, 0, GL_TEXTURE_WIDTH, iv);
    log_printf("  proxy 1D 32: width %d\n", iv[0]);
    glTexImage3D(GL_PROXY_TEXTURE_3D, 0, GL_RGBA, 8, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_3D, 0, GL_TEXTURE_DEPTH, iv);
    log_printf("  proxy 3D 8x8x8: depth %d\n", iv[0]);
    glTexImage2D(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_WIDTH, iv);
    log_printf("  proxy cube 16: width %d\n", iv[0]);
    err("proxy queries");

    /* glTexSubImage*. */
    glBindTexture(GL_TEXTURE_2D, tex[2]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    err("8x8 image for the sub-image calls");
    glTexSubImage2D(GL_TEXTURE_2D, 0, 2, 2, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    err("glTexSubImage2D in range");
    glTexSubImage2D(GL_TEXTURE_2D, 0, 6, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    err("glTexSubImage2D xoffset + width > width");
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, -1, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    err("glTexSubImage2D yoffset -1");
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, -1, 4, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    err("glTexSubImage2D width -1");
    glTexSubImage2D(GL_TEXTURE_2D, 1, 0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    err("glTexSubImage2D of an unspecified level");
    glTexSubImage2D(GL_TEXTURE_2D, -1, 0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    err("glTexSubImage2D level -1");
    glTexSubImage2D(GL_TEXTURE_3D, 0, 0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    err("glTexSubImage2D target GL_TEXTURE_3D");
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 2, 2, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, pixels);
    err("glTexSubImage2D GL_RGB with GL_UNSIGNED_SHORT_4_4_4_4");
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 2, 2, GL_RGBA, GL_DOUBLE, pixels);
    err("glTexSubImage2D type GL_DOUBLE");
    glBindTexture(GL_TEXTURE_1D, tex[3]);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    glTexSubImage1D(GL_TEXTURE_1D, 0, 5, 4, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    err("glTexSubImage1D xoffset + width > width");
    glTexSubImage1D(GL_TEXTURE_1D, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    err("glTexSubImage1D in range");
    glBindTexture(GL_TEXTURE_3D, tex[1]);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 2, 4, 4, 3, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    err("glTexSubImage3D zoffset + depth > depth");
    glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 1, 4, 4, 3, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    err("glTexSubImage3D in range");

    /* glCopyTex*. */
    glBindTexture(GL_TEXTURE_2D, tex[2]);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 8, 8, 2);
    err("glCopyTexImage2D border 2");
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, -8, 8, 0);
    err("glCopyTexImage2D width -8");
    glCopyTexImage2D(GL_TEXTURE_2D, -1, GL_RGBA, 0, 0, 8, 8, 0);
    err("glCopyTexImage2D level -1");
    glCopyTexImage2D(GL_TEXTURE_3D, 0, GL_RGBA, 0, 0, 8, 8, 0);
    err("glCopyTexImage2D target GL_TEXTURE_3D");
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 8, 8, 0);
    err("glCopyTexImage2D valid");
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 0, 0, 8, 8);
    err("glCopyTexSubImage2D out of range");
    glCopyTexSubImage2D(GL_TEXTURE_2D, 2, 0, 0, 0, 0, 2, 2);
    err("glCopyTexSubImage2D of an unspecified level");
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, 4, 4);
    err("glCopyTexSubImage2D valid");
    glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 0, 0, 8, 3);
    err("glCopyTexImage1D border 3");
    glCopyTexSubImage1D(GL_TEXTURE_1D, 0, 6, 0, 0, 4);
    err("glCopyTexSubImage1D out of range");
    glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 4, 0, 0, 2, 2);
    err("glCopyTexSubImage3D zoffset 4 of depth 4");

    /* Binding names. */
    glBindTexture(GL_TEXTURE_2D + 1, tex[4]);
    err("glBindTexture bad target");
    glBindTexture(GL_TEXTURE_1D, tex[4]);
    glBindTexture(GL_TEXTURE_2D, tex[4]);
    err("glBindTexture(GL_TEXTURE_2D) of a 1D texture");
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex[4]);
    err("glBindTexture(GL_TEXTURE_CUBE_MAP) of a 1D texture");
    glBindTexture(GL_TEXTURE_1D, 0);
    glGenTextures(-1, tex);
    err("glGenTextures -1");
    glDeleteTextures(-1, tex);
    err("glDeleteTextures -1");
    glAreTexturesResident(-1, tex, NULL);
    err("glAreTexturesResident -1");
    glPrioritizeTextures(-1, tex, NULL);
    err("glPrioritizeTextures -1");

    /* glTexParameter. */
    glBindTexture(GL_TEXTURE_2D, tex[2]);
    glTexParameteri(GL_TEXTURE_2D + 1, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    err("glTexParameteri bad target");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_ENV_MODE, GL_NEAREST);
    err("glTexParameteri pname GL_TEXTURE_ENV_MODE");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_NEAREST);
    err("glTexParameteri GL_TEXTURE_WRAP_S GL_NEAREST");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_R, GL_LINEAR);
    err("glTexParameteri GL_TEXTURE_WRAP_R GL_LINEAR");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_REPEAT);
    err("glTexParameteri GL_TEXTURE_MIN_FILTER GL_REPEAT");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    err("glTexParameteri GL_TEXTURE_MAG_FILTER GL_LINEAR_MIPMAP_LINEAR");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, -1);
    err("glTexParameteri GL_TEXTURE_BASE_LEVEL -1");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, -1);
    err("glTexParameteri GL_TEXTURE_MAX_LEVEL -1");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_LEQUAL);
    err("glTexParameteri GL_TEXTURE_COMPARE_MODE GL_LEQUAL");
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_RGBA);
    err("glTexParameteri GL_DEPTH_TEXTURE_MODE GL_RGBA");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_NEAREST);
    err("glTexParameteri GL_TEXTURE_COMPARE_FUNC GL_NEAREST");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, 0);
    err("glTexParameteri GL_TEXTURE_BORDER_COLOR (a vector)");
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, 3.0f);
    err("glTexParameterf GL_TEXTURE_PRIORITY 3 (clamped, no error)");
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, fv);
    log_floats("  priority", fv, 1);
    {
        GLfloat bc[4] = {-1.0f, 0.5f, 2.0f, 1.0f};
        glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, bc);
        glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, fv);
        log_floats("  border colour after (-1, 0.5, 2, 1) (clamped)", fv, 4);
    }
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_ENV_MODE, iv);
    err("glGetTexParameteriv pname GL_TEXTURE_ENV_MODE");
    glGetTexParameteriv(GL_TEXTURE_2D + 1, GL_TEXTURE_MIN_FILTER, iv);
    err("glGetTexParameteriv bad target");

    /* glGetTexLevelParameter. */
    glGetTexLevelParameteriv(GL_TEXTURE_2D, -1, GL_TEXTURE_WIDTH, iv);
    err("glGetTexLevelParameteriv level -1");
    glGetTexLevelParameteriv(GL_TEXTURE_2D, maxlevel + 1, GL_TEXTURE_WIDTH, iv);
    err("glGetTexLevelParameteriv level log2(max) + 1");
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_MIN_FILTER, iv);
    err("glGetTexLevelParameteriv pname GL_TEXTURE_MIN_FILTER");
    glGetTexLevelParameteriv(GL_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_WIDTH, iv);
    err("glGetTexLevelParameteriv target GL_TEXTURE_CUBE_MAP");

    /* glTexEnv. */
    glTexEnvi(GL_TEXTURE_2D, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    err("glTexEnvi target GL_TEXTURE_2D");
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    err("glTexEnvi pname GL_TEXTURE_MIN_FILTER");
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_NEAREST);
    err("glTexEnvi GL_TEXTURE_ENV_MODE GL_NEAREST");
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_BLEND);
    err("glTexEnvi GL_COMBINE_RGB GL_BLEND");
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_DOT3_RGB);
    err("glTexEnvi GL_COMBINE_ALPHA GL_DOT3_RGB");
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_NEAREST);
    err("glTexEnvi GL_SOURCE0_RGB GL_NEAREST");
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, GL_SRC_COLOR);
    err("glTexEnvi GL_OPERAND0_ALPHA GL_SRC_COLOR");
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_ONE);
    err("glTexEnvi GL_OPERAND1_RGB GL_ONE");
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 3.0f);
    err("glTexEnvf GL_RGB_SCALE 3");
    glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 0.5f);
    err("glTexEnvf GL_ALPHA_SCALE 0.5");
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 4.0f);
    err("glTexEnvf GL_RGB_SCALE 4 (valid)");
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 1.0f);
    glTexEnvi(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    err("glTexEnvi(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_ENV_MODE)");
    glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_MIN_FILTER, iv);
    err("glGetTexEnviv pname GL_TEXTURE_MIN_FILTER");
    glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, iv);
    log_printf("  GL_TEXTURE_ENV_MODE still GL_MODULATE: %s\n", iv[0] == GL_MODULATE ? "yes" : "no");

    /* glTexGen. */
    glTexGeni(GL_TEXTURE_2D, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    err("glTexGeni coord GL_TEXTURE_2D");
    glTexGeni(GL_S, GL_TEXTURE_MIN_FILTER, GL_OBJECT_LINEAR);
    err("glTexGeni pname GL_TEXTURE_MIN_FILTER");
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_LINEAR);
    err("glTexGeni S mode GL_LINEAR");
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    err("glTexGeni R GL_SPHERE_MAP");
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    err("glTexGeni Q GL_SPHERE_MAP");
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    err("glTexGeni Q GL_REFLECTION_MAP");
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
    err("glTexGeni Q GL_NORMAL_MAP");
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    err("glTexGeni R GL_REFLECTION_MAP (valid)");
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    err("glTexGeni T GL_SPHERE_MAP (valid)");
    glGetTexGeniv(GL_S, GL_TEXTURE_ENV_MODE, iv);
    err("glGetTexGeniv pname GL_TEXTURE_ENV_MODE");
    glGetTexGeniv(GL_R, GL_TEXTURE_GEN_MODE, iv);
    log_printf("  R mode is GL_REFLECTION_MAP: %s\n", iv[0] == GL_REFLECTION_MAP ? "yes" : "no");
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);

    /* Texture units. */
    glActiveTexture(GL_TEXTURE0 + 1000);
    err("glActiveTexture(GL_TEXTURE0 + 1000)");
    glGetIntegerv(GL_ACTIVE_TEXTURE, iv);
    log_printf("  GL_ACTIVE_TEXTURE still GL_TEXTURE0: %s\n", iv[0] == GL_TEXTURE0 ? "yes" : "no");
    glClientActiveTexture(GL_TEXTURE0 + units);
    err("glClientActiveTexture(GL_TEXTURE0 + GL_MAX_TEXTURE_UNITS)");
    glActiveTexture(GL_TEXTURE0 - 1);
    err("glActiveTexture(GL_TEXTURE0 - 1)");
    glActiveTexture(GL_TEXTURE0 + units - 1);
    err("glActiveTexture(last unit)");
    glActiveTexture(GL_TEXTURE0);

    /* glPushAttrib(GL_TEXTURE_BIT) round trip. */
    {
        GLfloat color[4] = {0.25f, 0.5f, 0.75f, 1.0f}, plane[4] = {1, 2, 3, 4};
        GLint min_filter = 0, bound = 0, mode = 0, gen = 0, active = 0, bound1 = 0;
        GLfloat got[4];
        glBindTexture(GL_TEXTURE_2D, tex[2]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
        glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, color);
        glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
        glTexGenfv(GL_S, GL_OBJECT_PLANE, plane);
        glEnable(GL_TEXTURE_2D);
        glEnable(GL_TEXTURE_GEN_S);
        glPushAttrib(GL_TEXTURE_BIT);
        err("glPushAttrib(GL_TEXTURE_BIT)");
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glBindTexture(GL_TEXTURE_2D, tex[5]);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
        glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, plane);
        glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
        glTexGenfv(GL_S, GL_OBJECT_PLANE, color);
        glDisable(GL_TEXTURE_2D);
        glDisable(GL_TEXTURE_GEN_S);
        glActiveTexture(GL_TEXTURE1);
        glEnable(GL_TEXTURE_3D);
        glBindTexture(GL_TEXTURE_2D, tex[3 - 3]);
        glPopAttrib();
        err("glPopAttrib");
        glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
        log_printf("after the pop:\n  GL_ACTIVE_TEXTURE is GL_TEXTURE0: %s\n",
                   active == GL_TEXTURE0 ? "yes" : "no");
        glActiveTexture(GL_TEXTURE1);
        glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound1);
        log_printf("  unit 1: GL_TEXTURE_3D enabled %d, 2D binding %d\n", glIsEnabled(GL_TEXTURE_3D), bound1);
        glActiveTexture(GL_TEXTURE0);
        glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
        yes("  unit 0 2D binding restored", bound == (GLint)tex[2]);
        glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &min_filter);
        log_printf("  GL_TEXTURE_MIN_FILTER of the bound texture: 0x%04x\n", min_filter);
        glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &mode);
        log_printf("  GL_TEXTURE_ENV_MODE: 0x%04x\n", mode);
        glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, got);
        log_floats("  GL_TEXTURE_ENV_COLOR", got, 4);
        glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, &gen);
        log_printf("  S GL_TEXTURE_GEN_MODE: 0x%04x\n", gen);
        glGetTexGenfv(GL_S, GL_OBJECT_PLANE, got);
        log_floats("  S GL_OBJECT_PLANE", got, 4);
        log_printf("  GL_TEXTURE_2D enabled %d, GL_TEXTURE_GEN_S enabled %d\n",
                   glIsEnabled(GL_TEXTURE_2D), glIsEnabled(GL_TEXTURE_GEN_S));
    }
    err("error");
    return test_finish();
}
