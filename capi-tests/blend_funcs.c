/* Blending (§4.1.7): every source factor (columns, 15) against every
 * destination factor (rows, 14) of glBlendFunc, over a destination with
 * alpha, with a blend colour for the CONSTANT factors; then every equation
 * of glBlendEquation (FUNC_ADD, FUNC_SUBTRACT, FUNC_REVERSE_SUBTRACT, MIN,
 * MAX), glBlendEquationSeparate and glBlendFuncSeparate combinations;
 * blending of a source above 1 (colour sum, which is not clamped before
 * blending: the source is clamped when blending starts), of a smooth
 * gradient, and the logic op with all 16 operations (which takes precedence
 * over blending, and with GL_COPY leaves the colour as it is). The log has
 * the queried state, the blend colour's clamping and the errors. */
#define GL_GLEXT_PROTOTYPES
#include "common.h"
#include <GL/glext.h>

static void cell(float x, float y, float w, float h, const float *c)
{
    glColor4fv(c);
    quad2(x, y, x + w, y + h);
}

static void log_blend_state(const char *label)
{
    static const GLenum names[] = {GL_BLEND_SRC, GL_BLEND_DST, GL_BLEND_SRC_RGB, GL_BLEND_DST_RGB, GL_BLEND_SRC_ALPHA,
                                   GL_BLEND_DST_ALPHA, GL_BLEND_EQUATION, GL_BLEND_EQUATION_ALPHA, GL_LOGIC_OP_MODE};
    unsigned i;
    GLfloat c[4] = {-1, -1, -1, -1};
    char t[4][32];
    log_printf("%s:", label);
    for (i = 0; i < sizeof names / sizeof names[0]; i++) {
        GLint v = -7;
        glGetIntegerv(names[i], &v);
        log_printf(" 0x%x", (unsigned)v);
    }
    glGetFloatv(GL_BLEND_COLOR, c);
    log_printf(" color %s %s %s %s blend %d logic %d index-logic %d dither %d\n", fmt_float(t[0], 32, c[0]), fmt_float(t[1], 32, c[1]),
               fmt_float(t[2], 32, c[2]), fmt_float(t[3], 32, c[3]), (int)glIsEnabled(GL_BLEND), (int)glIsEnabled(GL_COLOR_LOGIC_OP),
               (int)glIsEnabled(GL_INDEX_LOGIC_OP), (int)glIsEnabled(GL_DITHER));
}

int main(int argc, char **argv)
{
    static const GLenum factors[15] = {GL_ZERO, GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_DST_COLOR,
                                       GL_ONE_MINUS_DST_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA,
                                       GL_ONE_MINUS_DST_ALPHA, GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_COLOR,
                                       GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA, GL_SRC_ALPHA_SATURATE};
    static const GLenum eqs[5] = {GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN, GL_MAX};
    static const GLenum logic[16] = {GL_CLEAR, GL_AND, GL_AND_REVERSE, GL_COPY, GL_AND_INVERTED, GL_NOOP, GL_XOR, GL_OR,
                                     GL_NOR, GL_EQUIV, GL_INVERT, GL_OR_REVERSE, GL_COPY_INVERTED, GL_OR_INVERTED,
                                     GL_NAND, GL_SET};
    static const float dst[4] = {0.2f, 0.6f, 0.8f, 0.4f};
    static const float src[4] = {0.9f, 0.3f, 0.5f, 0.7f};
    static const float dst2[4] = {0.7f, 0.25f, 0.1f, 0.9f};
    int i, j;
    test_init(argc, argv, 160, 176);
    ortho_pixels();
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    log_blend_state("initial");

    /* Factor grid: 15 x 14 cells of 8x8 from (0, 0). */
    glBlendColor(0.3f, 0.5f, 0.7f, 0.6f);
    for (j = 0; j < 14; j++)
        for (i = 0; i < 15; i++)
            cell(8.0f * i, 8.0f * j, 8.0f, 8.0f, (i + j) & 1 ? dst : dst2);
    glEnable(GL_BLEND);
    for (j = 0; j < 14; j++) {
        for (i = 0; i < 15; i++) {
            glBlendFunc(factors[i], factors[j]);
            cell(8.0f * i + 1.0f, 8.0f * j + 1.0f, 6.0f, 6.0f, src);
        }
    }
    log_error("factor grid");
    log_blend_state("after grid");

    /* Equations (row at y 116): each with SRC_ALPHA, ONE_MINUS_SRC_ALPHA,
     * then separate equations and separate functions. */
    glDisable(GL_BLEND);
    for (i = 0; i < 20; i++)
        cell(8.0f * i, 116.0f, 8.0f, 8.0f, (i & 1) ? dst : dst2);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    for (i = 0; i < 5; i++) {
        glBlendEquation(eqs[i]);
        cell(8.0f * i + 1.0f, 117.0f, 6.0f, 6.0f, src);
    }
    for (i = 0; i < 5; i++) {
        glBlendEquationSeparate(eqs[i], eqs[4 - i]);
        cell(40.0f + 8.0f * i + 1.0f, 117.0f, 6.0f, 6.0f, src);
    }
    glBlendEquation(GL_FUNC_ADD);
    glBlendFuncSeparate(GL_SRC_COLOR, GL_ONE, GL_ZERO, GL_DST_ALPHA);
    cell(81.0f, 117.0f, 6.0f, 6.0f, src);
    glBlendFuncSeparate(GL_ONE_MINUS_DST_ALPHA, GL_SRC_ALPHA, GL_ONE, GL_ONE);
    cell(89.0f, 117.0f, 6.0f, 6.0f, src);
    glBlendFuncSeparate(GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_COLOR, GL_SRC_ALPHA_SATURATE, GL_ZERO);
    cell(97.0f, 117.0f, 6.0f, 6.0f, src);
    glBlendEquationSeparate(GL_FUNC_REVERSE_SUBTRACT, GL_MAX);
    glBlendFuncSeparate(GL_DST_COLOR, GL_SRC_ALPHA, GL_ZERO, GL_ONE);
    cell(105.0f, 117.0f, 6.0f, 6.0f, src);
    log_blend_state("separate");
    glBlendEquation(GL_FUNC_ADD);
    /* The EXT forms, through OSMesaGetProcAddress. */
    {
        PFNGLBLENDEQUATIONEXTPROC eq_ext = (PFNGLBLENDEQUATIONEXTPROC)OSMesaGetProcAddress("glBlendEquationEXT");
        PFNGLBLENDCOLOREXTPROC color_ext = (PFNGLBLENDCOLOREXTPROC)OSMesaGetProcAddress("glBlendColorEXT");
        PFNGLBLENDFUNCSEPARATEEXTPROC sep_ext = (PFNGLBLENDFUNCSEPARATEEXTPROC)OSMesaGetProcAddress("glBlendFuncSeparateEXT");
        PFNGLBLENDEQUATIONSEPARATEEXTPROC eqsep_ext =
            (PFNGLBLENDEQUATIONSEPARATEEXTPROC)OSMesaGetProcAddress("glBlendEquationSeparateEXT");
        if (!eq_ext || !color_ext || !sep_ext || !eqsep_ext)
            die("missing EXT blend entry points");
        color_ext(0.9f, 0.1f, 0.4f, 0.25f);
        sep_ext(GL_CONSTANT_COLOR, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ZERO);
        eq_ext(GL_FUNC_SUBTRACT);
        cell(113.0f, 117.0f, 6.0f, 6.0f, src);
        eqsep_ext(GL_FUNC_ADD, GL_MIN);
        cell(121.0f, 117.0f, 6.0f, 6.0f, src);
        log_blend_state("EXT forms");
    }

    /* A source above 1: the colour sum (secondary colour) with GL_ONE, GL_ONE
     * adds the clamped source: red 0.8 + 0.6 clamps to 1 before blending. */
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glEnable(GL_COLOR_SUM);
    glSecondaryColor3f(0.6f, 0.0f, 0.0f);
    {
        static const float c[4] = {0.8f, 0.1f, 0.1f, 0.5f};
        cell(136.0f, 116.0f, 8.0f, 8.0f, c);
    }
    glDisable(GL_COLOR_SUM);

    /* A smooth gradient blended over a smooth gradient (row at y 128); the
     * colours are affine in x and y, so the quad's diagonal does not matter. */
    glDisable(GL_BLEND);
    glBegin(GL_QUADS);
    glColor4f(0.1f, 0.1f, 0.1f, 0.2f); glVertex2f(0.0f, 128.0f);
    glColor4f(0.8f, 0.2f, 0.1f, 0.9f); glVertex2f(160.0f, 128.0f);
    glColor4f(0.8f, 0.8f, 0.8f, 1.0f); glVertex2f(160.0f, 144.0f);
    glColor4f(0.1f, 0.7f, 0.8f, 0.3f); glVertex2f(0.0f, 144.0f);
    glEnd();
    glEnable(GL_BLEND);
    glBlendFunc(GL_DST_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glBegin(GL_QUADS);
    glColor4f(0.2f, 0.1f, 0.2f, 0.1f); glVertex2f(0.0f, 128.0f);
    glColor4f(0.6f, 0.8f, 0.1f, 0.5f); glVertex2f(160.0f, 128.0f);
    glColor4f(0.7f, 0.9f, 0.8f, 1.0f); glVertex2f(160.0f, 144.0f);
    glColor4f(0.3f, 0.2f, 0.9f, 0.6f); glVertex2f(0.0f, 144.0f);
    glEnd();

    /* Logic ops (row at y 152): a source of bytes 0x5a/0xc3/0x96/0xf0
     * over a destination of 0x33/0x0f/0xcc/0x55, with blending still enabled. */
    glDisable(GL_BLEND);
    for (i = 0; i < 16; i++) {
        static const float d[4] = {0x33 / 255.0f, 0x0f / 255.0f, 0xcc / 255.0f, 0x55 / 255.0f};
        cell(10.0f * i, 152.0f, 10.0f, 10.0f, d);
    }
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glEnable(GL_COLOR_LOGIC_OP);
    for (i = 0; i < 16; i++) {
        static const float s[4] = {0x5a / 255.0f, 0xc3 / 255.0f, 0x96 / 255.0f, 0xf0 / 255.0f};
        glLogicOp(logic[i]);
        cell(10.0f * i + 2.0f, 154.0f, 6.0f, 6.0f, s);
    }
    log_blend_state("logic");
    {
        unsigned char px[4 * 16];
        int k;
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        for (i = 0; i < 16; i++)
            glReadPixels(10 * i + 5, 157, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px + 4 * i);
        for (i = 0; i < 16; i++) {
            log_printf("logic op 0x%x:", logic[i]);
            for (k = 0; k < 4; k++)
                log_printf(" %02x", px[4 * i + k]);
            log_printf("\n");
        }
    }
    /* Index logic op has no effect in RGBA mode. */
    glDisable(GL_COLOR_LOGIC_OP);
    glEnable(GL_INDEX_LOGIC_OP);
    glLogicOp(GL_XOR);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    cell(2.0f, 166.0f, 6.0f, 6.0f, src);
    glDisable(GL_INDEX_LOGIC_OP);
    glDisable(GL_BLEND);
    /* Dithering is accepted (and changes nothing at 8 bits). */
    glDisable(GL_DITHER);
    cell(12.0f, 166.0f, 6.0f, 6.0f, src);
    glEnable(GL_DITHER);
    finish_frame();

    /* State and errors. */
    glBlendColor(2.0f, -1.0f, 0.5f, 0.25f);
    log_blend_state("clamped colour");
    glBlendFunc(GL_ONE, GL_SRC_ALPHA_SATURATE + 1);
    log_error("glBlendFunc bad factor");
    glBlendFunc(GL_SRC_ALPHA + 100, GL_ONE);
    log_error("glBlendFunc bad source");
    glBlendEquation(GL_LOGIC_OP);
    log_error("glBlendEquation GL_LOGIC_OP");
    glBlendEquationSeparate(GL_FUNC_ADD, GL_ADD);
    log_error("glBlendEquationSeparate bad alpha");
    glBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ALPHA);
    log_error("glBlendFuncSeparate bad");
    glLogicOp(GL_COPY + 16);
    log_error("glLogicOp bad");
    glBegin(GL_POINTS);
    glBlendFunc(GL_ONE, GL_ONE);
    glEnd();
    log_error("glBlendFunc in glBegin");
    glBegin(GL_POINTS);
    glLogicOp(GL_XOR);
    glEnd();
    log_error("glLogicOp in glBegin");
    log_blend_state("after errors");
    {
        GLuint l = glGenLists(1);
        glNewList(l, GL_COMPILE);
        glBlendFunc(GL_DST_COLOR, GL_ONE_MINUS_SRC_COLOR);
        glBlendEquation(GL_MAX);
        glBlendColor(0.125f, 0.25f, 0.5f, 1.0f);
        glLogicOp(GL_NAND);
        glEndList();
        log_blend_state("after compile");
        glCallList(l);
        log_blend_state("after call");
    }
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glBlendFunc(GL_ZERO, GL_ZERO);
    glBlendEquation(GL_FUNC_SUBTRACT);
    glBlendColor(0, 0, 0, 0);
    glLogicOp(GL_SET);
    glEnable(GL_BLEND);
    glEnable(GL_COLOR_LOGIC_OP);
    glPopAttrib();
    log_blend_state("after push/pop");
    log_error("end");
    return test_finish();
}
