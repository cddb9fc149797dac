/* glDrawBuffer and glReadBuffer (OpenGL 1.5 §4.2.1, §4.3.2) of a
 * single-buffered OSMesa context: GL_DOUBLEBUFFER, GL_AUX_BUFFERS,
 * GL_STEREO, the initial GL_DRAW_BUFFER / GL_READ_BUFFER, each buffer name
 * accepted or refused (GL_INVALID_OPERATION for buffers the context lacks,
 * GL_INVALID_ENUM for other values), drawing with GL_NONE (nothing
 * written), reading colours with GL_NONE (GL_INVALID_OPERATION). Mesa
 * accepts GL_BACK and GL_BACK_LEFT too (drawing lands in the one buffer).
 * Cut out of the pixel transfer test (branch pixel-transfer-test). Log only. */
#include "common.h"
#include <string.h>

#define W 32
#define H 32

static void clear_all(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
}

static void log_ub(const char *label, int x, int y, int n)
{
    GLubyte px[64 * 4];
    int i;
    memset(px, 0xee, sizeof px);
    glReadPixels(x, y, n, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    log_printf("%s:", label);
    for (i = 0; i < n; i++)
        log_printf("%s %d %d %d %d", i ? " |" : "", px[i * 4], px[i * 4 + 1], px[i * 4 + 2],
                   px[i * 4 + 3]);
    log_printf("\n");
}

static void log_iv(const char *label, GLenum pn)
{
    GLint v = -99;
    glGetIntegerv(pn, &v);
    log_printf("%s: %d\n", label, v);
}

static void log_bv(const char *label, GLenum pn)
{
    GLboolean v = 77;
    glGetBooleanv(pn, &v);
    log_printf("%s: %s\n", label, v == GL_TRUE ? "GL_TRUE" : v == GL_FALSE ? "GL_FALSE" : "other");
}

static const char *buf_name(GLint b)
{
    switch (b) {
    case GL_NONE: return "GL_NONE";
    case GL_FRONT_LEFT: return "GL_FRONT_LEFT";
    case GL_FRONT_RIGHT: return "GL_FRONT_RIGHT";
    case GL_BACK_LEFT: return "GL_BACK_LEFT";
    case GL_BACK_RIGHT: return "GL_BACK_RIGHT";
    case GL_FRONT: return "GL_FRONT";
    case GL_BACK: return "GL_BACK";
    case GL_LEFT: return "GL_LEFT";
    case GL_RIGHT: return "GL_RIGHT";
    case GL_FRONT_AND_BACK: return "GL_FRONT_AND_BACK";
    case GL_AUX0: return "GL_AUX0";
    default: return "other";
    }
}

static void quad_color(float r, float g, float b)
{
    glColor3f(r, g, b);
    quad2(10, 10, 14, 14);
}

static void section_buffers(void)
{
    static const GLenum dbufs[10] = { GL_FRONT, GL_FRONT_LEFT, GL_LEFT, GL_FRONT_AND_BACK, GL_NONE,
                                      GL_BACK, GL_BACK_LEFT, GL_RIGHT, GL_AUX0, 0x1234 };
    static const char *dnames[10] = { "GL_FRONT", "GL_FRONT_LEFT", "GL_LEFT", "GL_FRONT_AND_BACK",
                                      "GL_NONE", "GL_BACK", "GL_BACK_LEFT", "GL_RIGHT", "GL_AUX0",
                                      "0x1234" };
    char label[128];
    GLint v;
    int k;
    clear_all();
    log_bv("GL_DOUBLEBUFFER", GL_DOUBLEBUFFER);
    log_iv("GL_AUX_BUFFERS", GL_AUX_BUFFERS);
    log_bv("GL_STEREO", GL_STEREO);
    glGetIntegerv(GL_DRAW_BUFFER, &v);
    log_printf("initial GL_DRAW_BUFFER: %s\n", buf_name(v));
    glGetIntegerv(GL_READ_BUFFER, &v);
    log_printf("initial GL_READ_BUFFER: %s\n", buf_name(v));
    for (k = 0; k < 10; k++) {
        glDrawBuffer(GL_FRONT);
        glGetError();
        glDrawBuffer(dbufs[k]);
        snprintf(label, sizeof label, "glDrawBuffer(%s)", dnames[k]);
        log_error(label);
        glGetIntegerv(GL_DRAW_BUFFER, &v);
        log_printf("  GL_DRAW_BUFFER: %s\n", buf_name(v));
        if (dbufs[k] == GL_NONE) {
            quad_color(1, 0, 0);
            glFinish();
            glDrawBuffer(GL_FRONT);
            log_ub("  quad drawn with GL_NONE, read back", 11, 11, 1);
        } else if (dbufs[k] == GL_FRONT_AND_BACK || dbufs[k] == GL_LEFT || dbufs[k] == GL_BACK) {
            quad_color(k == 2 ? 0.0f : 1.0f, 1, k == 5 ? 1.0f : 0.0f);
            glFinish();
            log_ub("  quad drawn, read back", 11, 11, 1);
        }
    }
    glDrawBuffer(GL_FRONT);
    glGetError();
    for (k = 0; k < 10; k++) {
        glReadBuffer(GL_FRONT);
        glGetError();
        glReadBuffer(dbufs[k]);
        snprintf(label, sizeof label, "glReadBuffer(%s)", dnames[k]);
        log_error(label);
        glGetIntegerv(GL_READ_BUFFER, &v);
        log_printf("  GL_READ_BUFFER: %s\n", buf_name(v));
        if (dbufs[k] == GL_NONE) {
            GLubyte px[4];
            glReadPixels(11, 11, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
            log_error("  glReadPixels with GL_READ_BUFFER GL_NONE");
        }
    }
    glReadBuffer(GL_FRONT);
    log_error("glReadBuffer(GL_FRONT) at the end");
    glGetIntegerv(GL_READ_BUFFER, &v);
    log_printf("final GL_READ_BUFFER: %s\n", buf_name(v));
}

int main(int argc, char **argv)
{
    test_init(argc, argv, W, H);
    ortho_pixels();
    section_buffers();
    log_error("end");
    return test_finish();
}
