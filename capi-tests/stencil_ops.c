/* The stencil test (§4.1.5): every function against references around the
 * stored value and through value masks; every operation on the edge values
 * 0, 1, 254 and 255 with full and partial write masks; the three outcomes
 * (stencil fail, depth fail, depth pass) with distinct operations, with and
 * without a depth test; glClear through the stencil write mask; two-sided
 * stencil by EXT_stencil_two_side and by glStencil*Separate, each facing
 * checked. The
 * stencil values are read back with glReadPixels(GL_STENCIL_INDEX) at cell
 * centres and logged; the image shows the overlap count of a fan of
 * triangles drawn with GL_INCR and resolved by GL_EQUAL passes. The log
 * also has the queried state (GL 2.0 back state, EXT active face) and the
 * error codes. */
#define GL_GLEXT_PROTOTYPES
#include "common.h"
#include <GL/glext.h>

static PFNGLACTIVESTENCILFACEEXTPROC active_face;
static PFNGLSTENCILFUNCSEPARATEPROC func_sep;
static PFNGLSTENCILOPSEPARATEPROC op_sep;
static PFNGLSTENCILMASKSEPARATEPROC mask_sep;

static int stencil_at(int x, int y)
{
    GLubyte v = 0x77;
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(x, y, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &v);
    return v;
}

/* Sets the stencil of the 8x8 cell at (x, y) to v (scissored clear, full mask). */
static void set_cell(int x, int y, int v)
{
    glEnable(GL_SCISSOR_TEST);
    glScissor(x, y, 8, 8);
    glStencilMask(0xff);
    glClearStencil(v);
    glClear(GL_STENCIL_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
}

/* A quad over the cell at (x, y), counter-clockwise (front) or clockwise, at depth z. */
static void cell_quad(int x, int y, float z, int ccw)
{
    float x0 = x + 1.0f, y0 = y + 1.0f, x1 = x + 7.0f, y1 = y + 7.0f;
    glBegin(GL_QUADS);
    if (ccw) {
        glVertex3f(x0, y0, z); glVertex3f(x1, y0, z); glVertex3f(x1, y1, z); glVertex3f(x0, y1, z);
    } else {
        glVertex3f(x0, y0, z); glVertex3f(x0, y1, z); glVertex3f(x1, y1, z); glVertex3f(x1, y0, z);
    }
    glEnd();
}

static void log_state(const char *label)
{
    static const GLenum names[] = {GL_STENCIL_FUNC, GL_STENCIL_REF, GL_STENCIL_VALUE_MASK, GL_STENCIL_WRITEMASK,
                                   GL_STENCIL_FAIL, GL_STENCIL_PASS_DEPTH_FAIL, GL_STENCIL_PASS_DEPTH_PASS,
                                   GL_STENCIL_BACK_FUNC, GL_STENCIL_BACK_REF, GL_STENCIL_BACK_VALUE_MASK,
                                   GL_STENCIL_BACK_WRITEMASK, GL_STENCIL_BACK_FAIL,
                                   GL_STENCIL_BACK_PASS_DEPTH_FAIL, GL_STENCIL_BACK_PASS_DEPTH_PASS,
                                   GL_ACTIVE_STENCIL_FACE_EXT, GL_STENCIL_CLEAR_VALUE};
    unsigned i;
    log_printf("%s:", label);
    for (i = 0; i < sizeof names / sizeof names[0]; i++) {
        GLint v = -7;
        glGetIntegerv(names[i], &v);
        log_printf(" 0x%x", (unsigned)v);
    }
    log_printf(" test %d two-side %d\n", (int)glIsEnabled(GL_STENCIL_TEST), (int)glIsEnabled(GL_STENCIL_TEST_TWO_SIDE_EXT));
}

int main(int argc, char **argv)
{
    static const GLenum funcs[8] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
    static const GLenum ops[8] = {GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR, GL_DECR, GL_INVERT, GL_INCR_WRAP, GL_DECR_WRAP};
    static const int inits[4] = {0, 1, 254, 255};
    static const int refs[3] = {0x3f, 0x40, 0x41};
    int i, j, k, x, y;
    test_init(argc, argv, 160, 160);
    ortho_pixels();
    active_face = (PFNGLACTIVESTENCILFACEEXTPROC)OSMesaGetProcAddress("glActiveStencilFaceEXT");
    func_sep = (PFNGLSTENCILFUNCSEPARATEPROC)OSMesaGetProcAddress("glStencilFuncSeparate");
    op_sep = (PFNGLSTENCILOPSEPARATEPROC)OSMesaGetProcAddress("glStencilOpSeparate");
    mask_sep = (PFNGLSTENCILMASKSEPARATEPROC)OSMesaGetProcAddress("glStencilMaskSeparate");
    if (!active_face || !func_sep || !op_sep || !mask_sep)
        die("missing stencil entry points");
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    log_state("initial");
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glEnable(GL_STENCIL_TEST);

    /* Functions: stored 0x40 (0xc0 with mask 0x7f), references 0x3f, 0x40, 0x41;
     * a pass writes 0x11 (REPLACE of a second reference would need the func's
     * own reference, so the pass op is INVERT), a fail DECR. */
    for (i = 0; i < 8; i++) {
        for (j = 0; j < 3; j++) {
            for (k = 0; k < 2; k++) {
                x = 8 * (j + 3 * k), y = 8 * i;
                set_cell(x, y, k ? 0xc0 : 0x40);
                glStencilFunc(funcs[i], refs[j], k ? 0x7f : 0xff);
                glStencilOp(GL_DECR, GL_KEEP, GL_INVERT);
                cell_quad(x, y, 0.0f, 1);
                log_printf("func %d ref 0x%x mask 0x%x: 0x%x\n", i, refs[j], k ? 0x7f : 0xff, stencil_at(x + 4, y + 4));
            }
        }
    }
    /* Operations on the edge values, write masks 0xff and 0x0f (REPLACE writes 0x3c). */
    for (i = 0; i < 8; i++) {
        for (j = 0; j < 4; j++) {
            for (k = 0; k < 2; k++) {
                x = 56 + 8 * (j + 4 * k), y = 8 * i;
                set_cell(x, y, inits[j]);
                glStencilFunc(GL_ALWAYS, 0x3c, 0xff);
                glStencilOp(GL_KEEP, GL_KEEP, ops[i]);
                glStencilMask(k ? 0x0f : 0xff);
                cell_quad(x, y, 0.0f, 1);
                glStencilMask(0xff);
                log_printf("op %d init %d wmask 0x%x: 0x%x\n", i, inits[j], k ? 0x0f : 0xff, stencil_at(x + 4, y + 4));
            }
        }
    }
    /* Outcomes: fail INCR, depth fail INVERT, depth pass REPLACE (ref 9) from 0x20
     * (NOTEQUAL 9 passes, EQUAL 9 fails);
     * the depth buffer holds 0.5 (window) and the quad is nearer or farther. */
    glClearDepth(0.5);
    glClear(GL_DEPTH_BUFFER_BIT);
    for (i = 0; i < 2; i++) {         /* stencil passes or fails */
        for (j = 0; j < 3; j++) {     /* depth: nearer, farther, no depth test */
            x = 8 * (j + 3 * i), y = 72;
            set_cell(x, y, 0x20);
            glStencilFunc(i ? GL_EQUAL : GL_NOTEQUAL, 9, 0xff);
            glStencilOp(GL_INCR, GL_INVERT, GL_REPLACE);
            if (j < 2)
                glEnable(GL_DEPTH_TEST);
            else
                glDisable(GL_DEPTH_TEST);
            glDepthFunc(GL_LESS);
            cell_quad(x, y, j == 0 ? 0.5f : -0.5f, 1); /* glOrtho: z 0.5 -> window 0.25 (nearer) */
            log_printf("outcome stencil %s depth %s: 0x%x\n", i ? "fail" : "pass",
                       j == 0 ? "near" : j == 1 ? "far" : "off", stencil_at(x + 4, y + 4));
        }
    }
    glDisable(GL_DEPTH_TEST);
    /* The depth test with depth writes off still updates stencil on depth fail. */
    glDepthMask(GL_FALSE);
    glEnable(GL_DEPTH_TEST);
    set_cell(48, 72, 5);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    glStencilOp(GL_KEEP, GL_INCR, GL_DECR);
    cell_quad(48, 72, -0.5f, 1);
    log_printf("depth fail, depth mask off: 0x%x\n", stencil_at(52, 76));
    glDepthMask(GL_TRUE);
    glDisable(GL_DEPTH_TEST);

    /* glClear through the stencil write mask. */
    set_cell(64, 72, 0xa5);
    glEnable(GL_SCISSOR_TEST);
    glScissor(64, 72, 8, 8);
    glStencilMask(0x0f);
    glClearStencil(0x3c);
    glClear(GL_STENCIL_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glStencilMask(0xff);
    log_printf("masked clear: 0x%x\n", stencil_at(68, 76));

    /* Two-sided, EXT_stencil_two_side: front DECR, back INCR (from 0x10). */
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_DECR);
    active_face(GL_BACK);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    glStencilMask(0xff);
    active_face(GL_FRONT);
    log_state("two-sided EXT set");
    for (k = 0; k < 2; k++) {
        if (k)
            glEnable(GL_STENCIL_TEST_TWO_SIDE_EXT);
        for (j = 0; j < 2; j++) {
            x = 8 * (j + 2 * k), y = 88;
            set_cell(x, y, 0x10);
            cell_quad(x, y, 0.0f, j == 0);
            log_printf("EXT two-side %d %s: 0x%x\n", k, j == 0 ? "front" : "back", stencil_at(x + 4, y + 4));
        }
    }
    /* Not tested: a back-facing polygon drawn as lines (glPolygonMode
     * GL_LINE). By the spec its fragments are back-facing (facing is decided
     * for polygons, however they are rasterized), and swgl uses the back
     * state; Mesa's drivers rasterize those edges as lines and use the front
     * state. */
    glDisable(GL_STENCIL_TEST_TWO_SIDE_EXT);

    /* GL 2.0 separate state: back faces use it when two-side EXT is off. */
    func_sep(GL_FRONT, GL_ALWAYS, 0x22, 0xff);
    func_sep(GL_BACK, GL_ALWAYS, 0x33, 0xff);
    op_sep(GL_FRONT, GL_KEEP, GL_KEEP, GL_REPLACE);
    op_sep(GL_BACK, GL_KEEP, GL_KEEP, GL_REPLACE);
    mask_sep(GL_BACK, 0xf0);
    log_state("separate set");
    for (j = 0; j < 2; j++) {
        x = 48 + 8 * j, y = 88;
        set_cell(x, y, 0x10);
        mask_sep(GL_BACK, 0xf0);
        cell_quad(x, y, 0.0f, j == 0);
        log_printf("separate %s: 0x%x\n", j == 0 ? "front" : "back", stencil_at(x + 4, y + 4));
    }
    /* Points and lines are front-facing. */
    set_cell(64, 88, 0x10);
    glBegin(GL_POINTS);
    glVertex2f(68.5f, 92.5f);
    glEnd();
    log_printf("point: 0x%x\n", stencil_at(68, 92));

    /* The cells, made visible: colour by stencil bits 0 and 1. */
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glStencilFunc(GL_EQUAL, 1, 0x01);
    glColor3f(0.9f, 0.5f, 0.1f);
    quad2(0.0f, 0.0f, 80.0f, 100.0f);
    glStencilFunc(GL_EQUAL, 2, 0x02);
    glColor3f(0.1f, 0.5f, 0.9f);
    quad2(0.0f, 0.0f, 80.0f, 100.0f);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);

    /* The image: a fan of 6 overlapping triangles counted with INCR, then
     * resolved into colours with EQUAL passes (colour writes on). */
    glStencilMask(0xff);
    glClearStencil(0);
    glClear(GL_STENCIL_BUFFER_BIT);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    for (i = 0; i < 6; i++) {
        float a = (float)i * 1.0472f, cx = 120.0f, cy = 120.0f;
        glBegin(GL_TRIANGLES);
        glVertex2f(cx + 3.3f, cy + 2.7f);
        glVertex2f(cx + 36.0f * cosf(a), cy + 36.0f * sinf(a));
        glVertex2f(cx + 36.0f * cosf(a + 2.2f), cy + 36.0f * sinf(a + 2.2f));
        glEnd();
    }
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    for (i = 0; i <= 6; i++) {
        glStencilFunc(GL_EQUAL, i, 0xff);
        glColor3f((i & 1) ? 1.0f : 0.2f, (i & 2) ? 1.0f : 0.3f, (i & 4) ? 1.0f : 0.4f);
        quad2(80.0f, 80.0f, 160.0f, 160.0f);
    }
    glDisable(GL_STENCIL_TEST);
    finish_frame();

    /* Errors. */
    glStencilFunc(GL_LESS + 100, 0, 0xff);
    log_error("glStencilFunc bad func");
    glStencilOp(GL_KEEP, GL_KEEP, GL_ADD);
    log_error("glStencilOp bad op");
    func_sep(GL_FRONT_AND_BACK + 1, GL_LESS, 0, 0xff);
    log_error("glStencilFuncSeparate bad face");
    op_sep(GL_LEFT, GL_KEEP, GL_KEEP, GL_KEEP);
    log_error("glStencilOpSeparate bad face");
    mask_sep(GL_FRONT_AND_BACK + 1, 0);
    log_error("glStencilMaskSeparate bad face");
    active_face(GL_FRONT_AND_BACK);
    log_error("glActiveStencilFaceEXT FRONT_AND_BACK");
    glStencilFunc(GL_ALWAYS, 300, 0xffffffffu);
    log_state("ref 300 mask ~0");
    glStencilFunc(GL_ALWAYS, -4, 0x1ff);
    glStencilMask(0x1ff);
    log_state("ref -4 masks 0x1ff");
    glBegin(GL_TRIANGLES);
    glStencilFunc(GL_LESS, 1, 1);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glStencilMask(1);
    glEnd();
    log_error("stencil calls inside glBegin");
    /* Lists: the state commands are recorded. */
    {
        GLuint l = glGenLists(1);
        glNewList(l, GL_COMPILE);
        glStencilFunc(GL_GEQUAL, 3, 0x0f);
        glStencilOp(GL_ZERO, GL_INVERT, GL_INCR_WRAP);
        glStencilMask(0x3);
        active_face(GL_BACK);
        glStencilFunc(GL_NOTEQUAL, 4, 0x1f);
        active_face(GL_FRONT);
        glEndList();
        log_state("after compile");
        glCallList(l);
        log_state("after call");
    }
    glPushAttrib(GL_STENCIL_BUFFER_BIT);
    glStencilFunc(GL_NEVER, 0, 0);
    glEnable(GL_STENCIL_TEST_TWO_SIDE_EXT);
    active_face(GL_BACK);
    glPopAttrib();
    log_state("after push/pop");
    log_error("end");
    return test_finish();
}
