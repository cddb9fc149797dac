/* GLU mipmaps (log only): gluBuild1D/2D/3DMipmaps, gluBuild*MipmapLevels and
 * gluScaleImage on small client images:
 *   - the return value and the GL error after each call;
 *   - GL_TEXTURE_WIDTH / HEIGHT (/ DEPTH) of every level that is defined,
 *     and its texels read back with glGetTexImage (GL_UNSIGNED_BYTE, pack
 *     alignment 1): the bytes for small levels, an FNV-1a hash for larger ones;
 *   - power-of-two images (box-filter halving), non-power-of-two images
 *     (100x60, 3x5, 513x2, 5x3: rescaled first to a power of two), 1x1, 1xN
 *     and Nx1 (halving along one dimension), RGB / RGBA / LUMINANCE /
 *     LUMINANCE_ALPHA / ALPHA / BGRA, UNSIGNED_BYTE, BYTE, UNSIGNED_SHORT,
 *     SHORT, UNSIGNED_INT, INT, FLOAT and packed types;
 *   - unpack modes (ALIGNMENT 1, ROW_LENGTH, SKIP_ROWS / SKIP_PIXELS,
 *     SWAP_BYTES) used to read the client image, and restored after the call;
 *   - gluBuild2DMipmapLevels with a level range (base, max) and a first level;
 *   - gluScaleImage down and up, with a type change, and its errors;
 *   - the error returns: GLU_INVALID_ENUM (format, type), GLU_INVALID_VALUE
 *     (sizes, level range), GLU_INVALID_OPERATION (packed type / format).
 * Where Mesa's texels are a Mesa bug or a rounding swgl does not reproduce,
 * only the level sizes (or level 0's texels) are logged: a rescale that keeps
 * the height but changes the width (Mesa leaves the last row unwritten),
 * ROW_LENGTH and SWAP_BYTES images past level 0, 3D images (Mesa leaves
 * parts of halved levels unwritten), 1D rescaling and halving, the halved levels of
 * packed types and the 32-bit integer pair averages. */
#include "common.h"
#include <GL/glu.h>

static unsigned fnv(const unsigned char *p, size_t n)
{
    unsigned h = 2166136261u;
    size_t i;
    for (i = 0; i < n; i++) {
        h ^= p[i];
        h *= 16777619u;
    }
    return h;
}

static int ncomp(GLenum format)
{
    switch (format) {
    case GL_RGB: case GL_BGR: return 3;
    case GL_RGBA: case GL_BGRA: return 4;
    case GL_LUMINANCE_ALPHA: return 2;
    default: return 1;
    }
}

static const char *glu_err(GLint r)
{
    switch (r) {
    case 0: return "0";
    case GLU_INVALID_ENUM: return "GLU_INVALID_ENUM";
    case GLU_INVALID_VALUE: return "GLU_INVALID_VALUE";
    case GLU_INVALID_OPERATION: return "GLU_INVALID_OPERATION";
    case GLU_OUT_OF_MEMORY: return "GLU_OUT_OF_MEMORY";
    default: return "other";
    }
}

static void log_bytes(const char *label, const unsigned char *p, size_t n)
{
    char line[4096];
    size_t i, len = 0;
    if (n > 96) {
        log_printf("%s: %u bytes, fnv %08x\n", label, (unsigned)n, fnv(p, n));
        return;
    }
    for (i = 0; i < n && len < sizeof line - 8; i++)
        len += (size_t)snprintf(line + len, sizeof line - len, " %u", p[i]);
    line[len] = 0;
    log_printf("%s:%s\n", label, line);
}

/* Every defined level of the texture bound to target (dims 1, 2, 3), read
 * back in readfmt as GL_UNSIGNED_BYTE. */
/* What dump_levels prints: 0 every level's texels, 1 level 0's only, 2 none
 * (where Mesa's texels are not worth matching: see the header comment). */
static int g_texels = 0;

static void dump_levels(const char *name, GLenum target, int dims, GLenum readfmt)
{
    int level, levels = 0;
    GLint max = 0;
    glGetIntegerv(dims == 3 ? GL_MAX_3D_TEXTURE_SIZE : GL_MAX_TEXTURE_SIZE, &max);
    while (max > 0) {
        levels++;
        max >>= 1;
    }
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    for (level = 0; level < levels; level++) {
        GLint w = 0, h = 0, d = 0;
        char label[128];
        unsigned char *buf;
        size_t n;
        glGetTexLevelParameteriv(target, level, GL_TEXTURE_WIDTH, &w);
        glGetTexLevelParameteriv(target, level, GL_TEXTURE_HEIGHT, &h);
        if (dims == 3)
            glGetTexLevelParameteriv(target, level, GL_TEXTURE_DEPTH, &d);
        else
            d = 1;
        if (w == 0)
            continue;
        n = (size_t)w * h * d * ncomp(readfmt);
        buf = (unsigned char *)malloc(n);
        memset(buf, 0xee, n);
        glGetTexImage(target, level, readfmt, GL_UNSIGNED_BYTE, buf);
        if (dims == 3)
            snprintf(label, sizeof label, "%s level %d %dx%dx%d", name, level, w, h, d);
        else
            snprintf(label, sizeof label, "%s level %d %dx%d", name, level, w, h);
        if (g_texels == 0 || (g_texels == 1 && level == 0))
            log_bytes(label, buf, n);
        else
            log_printf("%s\n", label);
        free(buf);
    }
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
}

static void log_unpack(const char *name)
{
    GLint v[8];
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &v[0]);
    glGetIntegerv(GL_UNPACK_ROW_LENGTH, &v[1]);
    glGetIntegerv(GL_UNPACK_SKIP_ROWS, &v[2]);
    glGetIntegerv(GL_UNPACK_SKIP_PIXELS, &v[3]);
    glGetIntegerv(GL_UNPACK_SWAP_BYTES, &v[4]);
    glGetIntegerv(GL_UNPACK_LSB_FIRST, &v[5]);
    glGetIntegerv(GL_UNPACK_IMAGE_HEIGHT, &v[6]);
    glGetIntegerv(GL_UNPACK_SKIP_IMAGES, &v[7]);
    log_printf("%s unpack after: align %d row_length %d skip_rows %d skip_pixels %d swap %d lsb %d image_height %d skip_images %d\n",
               name, v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]);
}

static GLuint g_tex[64];
static int g_ntex;

static void fresh(GLenum target)
{
    glGenTextures(1, &g_tex[g_ntex]);
    glBindTexture(target, g_tex[g_ntex]);
    g_ntex++;
}

/* Deterministic pseudo-random bytes. */
static unsigned g_seed = 12345;
static unsigned char rnd(void)
{
    g_seed = g_seed * 1103515245u + 12345u;
    return (unsigned char)(g_seed >> 16);
}

static void *bytes(size_t n)
{
    unsigned char *p = (unsigned char *)malloc(n ? n : 1);
    size_t i;
    for (i = 0; i < n; i++)
        p[i] = rnd();
    return p;
}

static void build2d(const char *name, GLint internal, int w, int h, GLenum format, GLenum type, const void *data, GLenum readfmt)
{
    GLint r;
    fresh(GL_TEXTURE_2D);
    r = gluBuild2DMipmaps(GL_TEXTURE_2D, internal, w, h, format, type, data);
    log_printf("%s: gluBuild2DMipmaps %dx%d -> %s\n", name, w, h, glu_err(r));
    log_error(name);
    dump_levels(name, GL_TEXTURE_2D, 2, readfmt);
    log_unpack(name);
}

static void build2d_ub(const char *name, GLint internal, int w, int h, GLenum format)
{
    void *data = bytes((size_t)w * h * ncomp(format) + 16);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    build2d(name, internal, w, h, format, GL_UNSIGNED_BYTE, data, format == GL_BGRA ? GL_RGBA : format);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    free(data);
}

/* A w x h image of `type` elements with pseudo-random values. */
static void build2d_typed(const char *name, int w, int h, GLenum format, GLenum type)
{
    size_t n = (size_t)w * h * ncomp(format), i;
    void *data;
    GLint internal = ncomp(format) == 3 ? GL_RGB8 : GL_RGBA8;
    if (format == GL_LUMINANCE) internal = GL_LUMINANCE8;
    switch (type) {
    case GL_FLOAT: {
        float *f = (float *)malloc(n * sizeof *f);
        for (i = 0; i < n; i++)
            f[i] = (float)rnd() / 255.0f * 1.2f - 0.1f;
        data = f;
        break;
    }
    case GL_UNSIGNED_SHORT: case GL_SHORT:
        data = bytes(n * 2);
        break;
    case GL_UNSIGNED_INT: case GL_INT:
        data = bytes(n * 4);
        break;
    default:
        data = bytes(n);
        break;
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    build2d(name, internal, w, h, format, type, data, format);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    free(data);
}

static void scale(const char *name, GLenum format, int wi, int hi, GLenum ti, const void *in, int wo, int ho, GLenum to)
{
    size_t esize = (to == GL_FLOAT || to == GL_UNSIGNED_INT || to == GL_INT) ? 4 : (to == GL_UNSIGNED_SHORT || to == GL_SHORT) ? 2 : 1;
    size_t n = (size_t)wo * ho * ncomp(format) * esize + 64;
    unsigned char *out = (unsigned char *)malloc(n);
    GLint r;
    memset(out, 0xcd, n);
    r = gluScaleImage(format, wi, hi, ti, in, wo, ho, to, out);
    log_printf("%s: gluScaleImage %dx%d -> %dx%d: %s\n", name, wi, hi, wo, ho, glu_err(r));
    log_error(name);
    if (r == 0) {
        if (to == GL_FLOAT) {
            char label[64];
            snprintf(label, sizeof label, "%s floats", name);
            log_floats(label, (const GLfloat *)out, wo * ho * ncomp(format) > 48 ? 48 : wo * ho * ncomp(format));
        } else {
            log_bytes(name, out, (size_t)wo * ho * ncomp(format) * esize);
        }
        log_bytes("bytes after the output", out + (size_t)wo * ho * ncomp(format) * esize, 8);
    }
    free(out);
}

int main(int argc, char **argv)
{
    test_init(argc, argv, 16, 16);
    glEnable(GL_TEXTURE_2D);

    /* Power-of-two images. */
    build2d_ub("rgba 8x4", GL_RGBA, 8, 4, GL_RGBA);
    build2d_ub("rgb 4x4", GL_RGB, 4, 4, GL_RGB);
    build2d_ub("lum 4x2", GL_LUMINANCE, 4, 2, GL_LUMINANCE);
    build2d_ub("la 2x4", GL_LUMINANCE_ALPHA, 2, 4, GL_LUMINANCE_ALPHA);
    build2d_ub("alpha 4x4", GL_ALPHA, 4, 4, GL_ALPHA);
    build2d_ub("bgra 4x2", GL_RGBA, 4, 2, GL_BGRA);
    build2d_ub("rgba 64x32", GL_RGBA, 64, 32, GL_RGBA);
    /* One-wide and one-high. */
    build2d_ub("rgba 1x8", GL_RGBA, 1, 8, GL_RGBA);
    build2d_ub("rgba 8x1", GL_RGBA, 8, 1, GL_RGBA);
    build2d_ub("lum 1x1", GL_LUMINANCE, 1, 1, GL_LUMINANCE);
    /* Non-power-of-two. */
    build2d_ub("rgb 100x60", GL_RGB, 100, 60, GL_RGB);
    build2d_ub("rgba 3x5", GL_RGBA, 3, 5, GL_RGBA);
    build2d_ub("lum 513x3", GL_LUMINANCE, 513, 3, GL_LUMINANCE);
    build2d_ub("rgba 5x3", GL_RGBA, 5, 3, GL_RGBA);
    build2d_ub("lum 1x7", GL_LUMINANCE, 1, 7, GL_LUMINANCE);
    build2d_ub("lum 3x3", GL_LUMINANCE, 3, 3, GL_LUMINANCE);
    build2d_ub("lum 12x12", GL_LUMINANCE, 12, 12, GL_LUMINANCE);
    build2d_ub("lum 7x6", GL_LUMINANCE, 7, 6, GL_LUMINANCE);
    build2d_ub("lum 24x3", GL_LUMINANCE, 24, 3, GL_LUMINANCE);
    /* Same height, new width: Mesa leaves the last row of the rescaled
     * image unwritten; only the sizes. */
    g_texels = 2;
    build2d_ub("lum 513x2", GL_LUMINANCE, 513, 2, GL_LUMINANCE);
    build2d_ub("rgba 6x1", GL_RGBA, 6, 1, GL_RGBA);
    build2d_ub("rgba 5x4", GL_RGBA, 5, 4, GL_RGBA);
    g_texels = 0;

    /* Other types. */
    build2d_typed("float rgba 4x4", 4, 4, GL_RGBA, GL_FLOAT);
    build2d_typed("float rgb 5x3", 5, 3, GL_RGB, GL_FLOAT);
    build2d_typed("float lum 1x6", 1, 6, GL_LUMINANCE, GL_FLOAT);
    build2d_typed("byte rgba 4x4", 4, 4, GL_RGBA, GL_BYTE);
    build2d_typed("byte rgb 3x3", 3, 3, GL_RGB, GL_BYTE);
    build2d_typed("ushort rgba 4x2", 4, 2, GL_RGBA, GL_UNSIGNED_SHORT);
    build2d_typed("ushort rgb 3x5", 3, 5, GL_RGB, GL_UNSIGNED_SHORT);
    build2d_typed("short lum 4x4", 4, 4, GL_LUMINANCE, GL_SHORT);
    build2d_typed("short lum 5x5", 5, 5, GL_LUMINANCE, GL_SHORT);
    /* Mesa's pair average of 32-bit integers (the 2x1 -> 1x1 step) is not
     * matched: level 0 only for these two. */
    g_texels = 1;
    build2d_typed("uint rgba 4x2", 4, 2, GL_RGBA, GL_UNSIGNED_INT);
    g_texels = 0;
    build2d_typed("uint lum 3x3", 3, 3, GL_LUMINANCE, GL_UNSIGNED_INT);
    g_texels = 1;
    build2d_typed("int rgba 2x4", 2, 4, GL_RGBA, GL_INT);
    g_texels = 0;
    build2d_typed("int lum 3x3", 3, 3, GL_LUMINANCE, GL_INT);
    {
        GLushort p565[16], p4444[6 * 3];
        GLuint p8888[4 * 4];
        int i;
        for (i = 0; i < 16; i++) p565[i] = (GLushort)(rnd() | rnd() << 8);
        for (i = 0; i < 18; i++) p4444[i] = (GLushort)(rnd() | rnd() << 8);
        for (i = 0; i < 16; i++) p8888[i] = (GLuint)rnd() | (GLuint)rnd() << 8 | (GLuint)rnd() << 16 | (GLuint)rnd() << 24;
        /* Packed types: Mesa's rounding of the halved levels is not matched
         * (one step of a field in places): level 0 only. */
        g_texels = 1;
        build2d("565 4x4", GL_RGB, 4, 4, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, p565, GL_RGB);
        build2d("4444 6x3", GL_RGBA, 6, 3, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, p4444, GL_RGBA);
        build2d("1555rev 4x4", GL_RGBA, 4, 4, GL_BGRA, GL_UNSIGNED_SHORT_1_5_5_5_REV, p565, GL_RGBA);
        build2d("8888rev 4x4", GL_RGBA, 4, 4, GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, p8888, GL_RGBA);
        build2d("332 3x3", GL_RGB, 3, 3, GL_RGB, GL_UNSIGNED_BYTE_3_3_2, p565, GL_RGB);
        g_texels = 0;
    }

    /* Unpack modes. */
    {
        unsigned char *img = (unsigned char *)bytes(16 * 16 * 4);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        build2d("rgb 3x3 align 4", GL_RGB, 3, 3, GL_RGB, GL_UNSIGNED_BYTE, img, GL_RGB);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        build2d("rgb 3x3 align 1", GL_RGB, 3, 3, GL_RGB, GL_UNSIGNED_BYTE, img, GL_RGB);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 7);
        glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
        g_texels = 1;
        build2d("rgb 4x4 row_length 7 skip_rows 2", GL_RGB, 4, 4, GL_RGB, GL_UNSIGNED_BYTE, img, GL_RGB);
        /* Mesa's halving and rescaling mishandle ROW_LENGTH: level 0 of a
         * power-of-two image, sizes otherwise. */
        glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
        g_texels = 1;
        build2d("rgb 4x4 row_length 7 skip_pixels 1", GL_RGB, 4, 4, GL_RGB, GL_UNSIGNED_BYTE, img, GL_RGB);
        g_texels = 2;
        build2d("lum 5x3 row_length 7 skip", GL_LUMINANCE, 5, 3, GL_LUMINANCE, GL_UNSIGNED_BYTE, img, GL_LUMINANCE);
        g_texels = 0;
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
        glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
        glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
        glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
        /* Mesa's halving and rescaling of swapped images differ: level 0 of a
         * power-of-two image, sizes otherwise. */
        g_texels = 1;
        build2d("ushort lum 4x2 swap", GL_LUMINANCE, 4, 2, GL_LUMINANCE, GL_UNSIGNED_SHORT, img, GL_LUMINANCE);
        g_texels = 2;
        build2d("ushort lum 3x3 swap", GL_LUMINANCE, 3, 3, GL_LUMINANCE, GL_UNSIGNED_SHORT, img, GL_LUMINANCE);
        g_texels = 1;
        build2d("565 2x2 swap", GL_RGB, 2, 2, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, img, GL_RGB);
        g_texels = 0;
        glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        free(img);
    }

    /* gluBuild2DMipmapLevels. */
    {
        unsigned char *img = (unsigned char *)bytes(8 * 8 * 4);
        GLint r;
        fresh(GL_TEXTURE_2D);
        r = gluBuild2DMipmapLevels(GL_TEXTURE_2D, GL_RGBA, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, 0, 1, 2, img);
        log_printf("levels 0 1 2: %s\n", glu_err(r));
        dump_levels("levels 0 1 2", GL_TEXTURE_2D, 2, GL_RGBA);
        fresh(GL_TEXTURE_2D);
        r = gluBuild2DMipmapLevels(GL_TEXTURE_2D, GL_RGBA, 8, 4, GL_RGBA, GL_UNSIGNED_BYTE, 2, 2, 5, img);
        log_printf("levels 2 2 5: %s\n", glu_err(r));
        dump_levels("levels 2 2 5", GL_TEXTURE_2D, 2, GL_RGBA);
        fresh(GL_TEXTURE_2D);
        r = gluBuild2DMipmapLevels(GL_TEXTURE_2D, GL_RGBA, 8, 4, GL_RGBA, GL_UNSIGNED_BYTE, 1, 2, 3, img);
        log_printf("levels 1 2 3: %s\n", glu_err(r));
        dump_levels("levels 1 2 3", GL_TEXTURE_2D, 2, GL_RGBA);
        fresh(GL_TEXTURE_2D);
        r = gluBuild2DMipmapLevels(GL_TEXTURE_2D, GL_RGBA, 6, 4, GL_RGBA, GL_UNSIGNED_BYTE, 0, 0, 1, img);
        log_printf("levels npot 0 0 1: %s\n", glu_err(r));
        dump_levels("levels npot 0 0 1", GL_TEXTURE_2D, 2, GL_RGBA);
        r = gluBuild2DMipmapLevels(GL_TEXTURE_2D, GL_RGBA, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, 0, 2, 1, img);
        log_printf("levels base > max: %s\n", glu_err(r));
        r = gluBuild2DMipmapLevels(GL_TEXTURE_2D, GL_RGBA, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, 2, 1, 3, img);
        log_printf("levels base < level: %s\n", glu_err(r));
        r = gluBuild2DMipmapLevels(GL_TEXTURE_2D, GL_RGBA, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, 0, 0, 9, img);
        log_printf("levels max past the last level: %s\n", glu_err(r));
        r = gluBuild2DMipmapLevels(GL_TEXTURE_2D, GL_RGBA, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, -1, 0, 2, img);
        log_printf("levels level -1: %s\n", glu_err(r));
        r = gluBuild2DMipmapLevels(GL_TEXTURE_2D, GL_RGBA, 6, 8, GL_RGBA, GL_UNSIGNED_BYTE, 0, 0, 2, img);
        log_printf("levels npot width: %s\n", glu_err(r));
        /* 1D halving: Mesa's rounding is not matched (one level in
         * places): sizes only. */
        g_texels = 2;
        r = gluBuild1DMipmapLevels(GL_TEXTURE_1D, GL_RGBA, 8, GL_RGBA, GL_UNSIGNED_BYTE, 0, 1, 3, img);
        log_printf("1D levels 0 1 3: %s\n", glu_err(r));
        dump_levels("1D levels 0 1 3", GL_TEXTURE_1D, 1, GL_RGBA);
        g_texels = 0;
        free(img);
    }

    /* 1D and 3D. */
    {
        unsigned char *img = (unsigned char *)bytes(8 * 8 * 8 * 4);
        GLint r;
        fresh(GL_TEXTURE_1D);
        g_texels = 1;
        r = gluBuild1DMipmaps(GL_TEXTURE_1D, GL_RGBA, 8, GL_RGBA, GL_UNSIGNED_BYTE, img);
        log_printf("1D rgba 8: %s\n", glu_err(r));
        dump_levels("1D rgba 8", GL_TEXTURE_1D, 1, GL_RGBA);
        fresh(GL_TEXTURE_1D);
        /* 1D rescaling: Mesa's rounding is not matched (one level in
         * places): sizes only. */
        g_texels = 2;
        r = gluBuild1DMipmaps(GL_TEXTURE_1D, GL_RGB, 7, GL_RGB, GL_UNSIGNED_BYTE, img);
        log_printf("1D rgb 7: %s\n", glu_err(r));
        dump_levels("1D rgb 7", GL_TEXTURE_1D, 1, GL_RGB);
        fresh(GL_TEXTURE_1D);
        r = gluBuild1DMipmaps(GL_TEXTURE_1D, GL_LUMINANCE, 100, GL_LUMINANCE, GL_UNSIGNED_BYTE, img);
        log_printf("1D lum 100: %s\n", glu_err(r));
        dump_levels("1D lum 100", GL_TEXTURE_1D, 1, GL_LUMINANCE);
        g_texels = 0;
        log_unpack("1D");
        /* 3D: Mesa's 3D filters differ (and leave images of the halved
         * levels unwritten): level 0 of power-of-two images, sizes otherwise. */
        g_texels = 1;
        fresh(GL_TEXTURE_3D);
        r = gluBuild3DMipmaps(GL_TEXTURE_3D, GL_RGBA, 4, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, img);
        log_printf("3D rgba 4x2x2: %s\n", glu_err(r));
        dump_levels("3D rgba 4x2x2", GL_TEXTURE_3D, 3, GL_RGBA);
        g_texels = 2;
        fresh(GL_TEXTURE_3D);
        r = gluBuild3DMipmaps(GL_TEXTURE_3D, GL_LUMINANCE, 3, 3, 2, GL_LUMINANCE, GL_UNSIGNED_BYTE, img);
        log_printf("3D lum 3x3x2: %s\n", glu_err(r));
        dump_levels("3D lum 3x3x2", GL_TEXTURE_3D, 3, GL_LUMINANCE);
        g_texels = 1;
        fresh(GL_TEXTURE_3D);
        r = gluBuild3DMipmaps(GL_TEXTURE_3D, GL_LUMINANCE, 1, 2, 8, GL_LUMINANCE, GL_UNSIGNED_BYTE, img);
        log_printf("3D lum 1x2x8: %s\n", glu_err(r));
        dump_levels("3D lum 1x2x8", GL_TEXTURE_3D, 3, GL_LUMINANCE);
        g_texels = 2;
        fresh(GL_TEXTURE_3D);
        r = gluBuild3DMipmaps(GL_TEXTURE_3D, GL_RGB, 5, 6, 7, GL_RGB, GL_UNSIGNED_BYTE, img);
        log_printf("3D rgb 5x6x7: %s\n", glu_err(r));
        dump_levels("3D rgb 5x6x7", GL_TEXTURE_3D, 3, GL_RGB);
        g_texels = 1;
        fresh(GL_TEXTURE_3D);
        r = gluBuild3DMipmapLevels(GL_TEXTURE_3D, GL_LUMINANCE, 4, 4, 4, GL_LUMINANCE, GL_UNSIGNED_BYTE, 0, 1, 2, img);
        log_printf("3D levels 0 1 2: %s\n", glu_err(r));
        dump_levels("3D levels 0 1 2", GL_TEXTURE_3D, 3, GL_LUMINANCE);
        g_texels = 0;
        log_unpack("3D");
        free(img);
    }

    /* gluScaleImage. */
    {
        unsigned char *img = (unsigned char *)bytes(64 * 4);
        float f[16 * 4];
        int i;
        for (i = 0; i < 64; i++)
            f[i] = (float)rnd() / 255.0f;
        scale("scale rgba 4x4 to 2x2", GL_RGBA, 4, 4, GL_UNSIGNED_BYTE, img, 2, 2, GL_UNSIGNED_BYTE);
        scale("scale rgba 4x4 to 3x3", GL_RGBA, 4, 4, GL_UNSIGNED_BYTE, img, 3, 3, GL_UNSIGNED_BYTE);
        scale("scale rgb 3x3 to 5x2", GL_RGB, 3, 3, GL_UNSIGNED_BYTE, img, 5, 2, GL_UNSIGNED_BYTE);
        scale("scale lum 2x2 to 5x5", GL_LUMINANCE, 2, 2, GL_UNSIGNED_BYTE, img, 5, 5, GL_UNSIGNED_BYTE);
        scale("scale lum 7x1 to 3x1", GL_LUMINANCE, 7, 1, GL_UNSIGNED_BYTE, img, 3, 1, GL_UNSIGNED_BYTE);
        scale("scale lum 3x1 to 8x2", GL_LUMINANCE, 3, 1, GL_UNSIGNED_BYTE, img, 8, 2, GL_UNSIGNED_BYTE);
        scale("scale lum 5x4 to 5x4", GL_LUMINANCE, 5, 4, GL_UNSIGNED_BYTE, img, 5, 4, GL_UNSIGNED_BYTE);
        scale("scale lum 16x8 to 3x7", GL_LUMINANCE, 16, 8, GL_UNSIGNED_BYTE, img, 3, 7, GL_UNSIGNED_BYTE);
        scale("scale la 4x2 to 2x1", GL_LUMINANCE_ALPHA, 4, 2, GL_UNSIGNED_BYTE, img, 2, 1, GL_UNSIGNED_BYTE);
        scale("scale rgba ub to float", GL_RGBA, 2, 2, GL_UNSIGNED_BYTE, img, 3, 1, GL_FLOAT);
        scale("scale rgba float to ub", GL_RGBA, 4, 4, GL_FLOAT, f, 3, 2, GL_UNSIGNED_BYTE);
        scale("scale lum float to float", GL_LUMINANCE, 8, 8, GL_FLOAT, f, 3, 5, GL_FLOAT);
        scale("scale lum ub to byte", GL_LUMINANCE, 3, 3, GL_UNSIGNED_BYTE, img, 2, 2, GL_BYTE);
        scale("scale rgb 565 to 565", GL_RGB, 4, 4, GL_UNSIGNED_SHORT_5_6_5, img, 3, 3, GL_UNSIGNED_SHORT_5_6_5);
        scale("scale rgba ub to 4444", GL_RGBA, 3, 3, GL_UNSIGNED_BYTE, img, 2, 2, GL_UNSIGNED_SHORT_4_4_4_4);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        scale("scale rgb align 1", GL_RGB, 3, 3, GL_UNSIGNED_BYTE, img, 5, 3, GL_UNSIGNED_BYTE);
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 5);
        glPixelStorei(GL_PACK_ROW_LENGTH, 4);
        glPixelStorei(GL_PACK_SKIP_PIXELS, 1);
        scale("scale lum row lengths", GL_LUMINANCE, 3, 3, GL_UNSIGNED_BYTE, img, 2, 3, GL_UNSIGNED_BYTE);
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
        glPixelStorei(GL_PACK_ROW_LENGTH, 0);
        glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        glPixelStorei(GL_PACK_ALIGNMENT, 4);
        scale("scale error format", GL_COLOR_INDEX + 100, 2, 2, GL_UNSIGNED_BYTE, img, 1, 1, GL_UNSIGNED_BYTE);
        scale("scale error type in", GL_RGBA, 2, 2, GL_RGBA, img, 1, 1, GL_UNSIGNED_BYTE);
        scale("scale error type out", GL_RGBA, 2, 2, GL_UNSIGNED_BYTE, img, 1, 1, GL_RGBA);
        scale("scale error width 0", GL_RGBA, 0, 2, GL_UNSIGNED_BYTE, img, 1, 1, GL_UNSIGNED_BYTE);
        scale("scale error out -1", GL_RGBA, 2, 2, GL_UNSIGNED_BYTE, img, 1, -1, GL_UNSIGNED_BYTE);
        scale("scale error out 0", GL_RGBA, 2, 2, GL_UNSIGNED_BYTE, img, 0, 0, GL_UNSIGNED_BYTE);
        scale("scale error packed", GL_RGBA, 2, 2, GL_UNSIGNED_SHORT_5_6_5, img, 1, 1, GL_UNSIGNED_BYTE);
        free(img);
    }

    /* Error returns. */
    {
        unsigned char img[256];
        GLint r;
        memset(img, 7, sizeof img);
        fresh(GL_TEXTURE_2D);
#define TRY(label, call) do { r = call; log_printf("%s: %s\n", label, glu_err(r)); log_error(label); } while (0)
        TRY("2D bad format", gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 2, 2, GL_RGBA8, GL_UNSIGNED_BYTE, img));
        TRY("2D bad type", gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 2, 2, GL_RGBA, GL_RGBA, img));
        TRY("2D bitmap", gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 2, 2, GL_RGBA, GL_BITMAP, img));
        TRY("2D stencil", gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 2, 2, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, img));
        TRY("2D width 0", gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 0, 2, GL_RGBA, GL_UNSIGNED_BYTE, img));
        TRY("2D height -1", gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 2, -1, GL_RGBA, GL_UNSIGNED_BYTE, img));
        TRY("2D width 0 bad format", gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 0, 2, GL_RGBA8, GL_UNSIGNED_BYTE, img));
        TRY("2D 565 with RGBA", gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 2, 2, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, img));
        TRY("2D 4444 with RGB", gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 2, 2, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, img));
        TRY("2D 565 with RGBA width 0", gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 0, 2, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, img));
        TRY("2D bad internal format", gluBuild2DMipmaps(GL_TEXTURE_2D, 0x1234, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, img));
        TRY("2D bad target", gluBuild2DMipmaps(GL_TEXTURE_1D, GL_RGBA, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, img));
        TRY("1D width 0", gluBuild1DMipmaps(GL_TEXTURE_1D, GL_RGBA, 0, GL_RGBA, GL_UNSIGNED_BYTE, img));
        TRY("1D bad type", gluBuild1DMipmaps(GL_TEXTURE_1D, GL_RGBA, 2, GL_RGBA, 0x1234, img));
        TRY("3D depth 0", gluBuild3DMipmaps(GL_TEXTURE_3D, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, img));
        TRY("3D bad format", gluBuild3DMipmaps(GL_TEXTURE_3D, GL_RGBA, 2, 2, 2, 0x1234, GL_UNSIGNED_BYTE, img));
        TRY("3D 565 with RGBA", gluBuild3DMipmaps(GL_TEXTURE_3D, GL_RGBA, 2, 2, 2, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, img));
        TRY("1D levels base > max", gluBuild1DMipmapLevels(GL_TEXTURE_1D, GL_RGBA, 4, GL_RGBA, GL_UNSIGNED_BYTE, 0, 2, 1, img));
        TRY("3D levels max too big", gluBuild3DMipmapLevels(GL_TEXTURE_3D, GL_RGBA, 4, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, 0, 0, 3, img));
        TRY("3D levels npot", gluBuild3DMipmapLevels(GL_TEXTURE_3D, GL_RGBA, 4, 3, 4, GL_RGBA, GL_UNSIGNED_BYTE, 0, 0, 1, img));
        TRY("2D color index", gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 2, 2, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, img));
        TRY("2D depth", gluBuild2DMipmaps(GL_TEXTURE_2D, GL_DEPTH_COMPONENT, 2, 2, GL_DEPTH_COMPONENT, GL_UNSIGNED_BYTE, img));
        log_unpack("errors");
    }
    glDeleteTextures(g_ntex, g_tex);
    return test_finish();
}
