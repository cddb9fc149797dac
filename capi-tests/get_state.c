/* glGet* of state (log only): initial values the spec fixes, values after
 * setting them, matrices after operations, conversions between
 * glGetBooleanv/Integerv/Floatv/Doublev, glIsEnabled, and implementation
 * limits logged as "at least the spec's minimum". */
#include "common.h"

static void yes(const char *what, int cond)
{
    log_printf("%s: %s\n", what, cond ? "yes" : "no");
}

static void at_least(const char *name, GLenum pname, int min)
{
    GLint v[2] = {-1, -1};
    glGetIntegerv(pname, v);
    log_printf("%s at least %d: %s\n", name, min, v[0] >= min ? "yes" : "no");
}

int main(int argc, char **argv)
{
    GLint iv[4];
    GLfloat fv[16];
    GLdouble dv[16];
    GLboolean bv[4];
    const char *s;
    test_init(argc, argv, 40, 30);

    log_printf("== initial state\n");
    glGetIntegerv(GL_VIEWPORT, iv);
    log_printf("GL_VIEWPORT: %d %d %d %d\n", iv[0], iv[1], iv[2], iv[3]);
    glGetIntegerv(GL_SCISSOR_BOX, iv);
    log_printf("GL_SCISSOR_BOX: %d %d %d %d\n", iv[0], iv[1], iv[2], iv[3]);
    glGetFloatv(GL_DEPTH_RANGE, fv);
    log_floats("GL_DEPTH_RANGE", fv, 2);
    glGetFloatv(GL_COLOR_CLEAR_VALUE, fv);
    log_floats("GL_COLOR_CLEAR_VALUE", fv, 4);
    glGetFloatv(GL_DEPTH_CLEAR_VALUE, fv);
    log_floats("GL_DEPTH_CLEAR_VALUE", fv, 1);
    glGetFloatv(GL_CURRENT_COLOR, fv);
    log_floats("GL_CURRENT_COLOR", fv, 4);
    glGetFloatv(GL_POINT_SIZE, fv);
    log_floats("GL_POINT_SIZE", fv, 1);
    glGetFloatv(GL_LINE_WIDTH, fv);
    log_floats("GL_LINE_WIDTH", fv, 1);
    glGetIntegerv(GL_MATRIX_MODE, iv);
    yes("GL_MATRIX_MODE is GL_MODELVIEW", iv[0] == GL_MODELVIEW);
    glGetIntegerv(GL_SHADE_MODEL, iv);
    yes("GL_SHADE_MODEL is GL_SMOOTH", iv[0] == GL_SMOOTH);
    glGetIntegerv(GL_DEPTH_FUNC, iv);
    yes("GL_DEPTH_FUNC is GL_LESS", iv[0] == GL_LESS);
    glGetIntegerv(GL_CULL_FACE_MODE, iv);
    yes("GL_CULL_FACE_MODE is GL_BACK", iv[0] == GL_BACK);
    glGetIntegerv(GL_FRONT_FACE, iv);
    yes("GL_FRONT_FACE is GL_CCW", iv[0] == GL_CCW);
    glGetIntegerv(GL_POLYGON_MODE, iv);
    yes("GL_POLYGON_MODE is GL_FILL GL_FILL", iv[0] == GL_FILL && iv[1] == GL_FILL);
    glGetBooleanv(GL_DEPTH_WRITEMASK, bv);
    log_printf("GL_DEPTH_WRITEMASK: %d\n", bv[0]);
    glGetBooleanv(GL_COLOR_WRITEMASK, bv);
    log_printf("GL_COLOR_WRITEMASK: %d %d %d %d\n", bv[0], bv[1], bv[2], bv[3]);
    log_printf("enabled: depth %d cull %d scissor %d clip0 %d dither %d\n",
               glIsEnabled(GL_DEPTH_TEST), glIsEnabled(GL_CULL_FACE), glIsEnabled(GL_SCISSOR_TEST),
               glIsEnabled(GL_CLIP_PLANE0), glIsEnabled(GL_DITHER));
    glGetIntegerv(GL_RED_BITS, iv);
    glGetIntegerv(GL_GREEN_BITS, iv + 1);
    glGetIntegerv(GL_BLUE_BITS, iv + 2);
    glGetIntegerv(GL_ALPHA_BITS, iv + 3);
    log_printf("RGBA bits: %d %d %d %d\n", iv[0], iv[1], iv[2], iv[3]);
    at_least("GL_DEPTH_BITS", GL_DEPTH_BITS, 16);
    at_least("GL_STENCIL_BITS", GL_STENCIL_BITS, 1);

    log_printf("== limits\n");
    at_least("GL_MAX_MODELVIEW_STACK_DEPTH", GL_MAX_MODELVIEW_STACK_DEPTH, 32);
    at_least("GL_MAX_PROJECTION_STACK_DEPTH", GL_MAX_PROJECTION_STACK_DEPTH, 2);
    at_least("GL_MAX_TEXTURE_STACK_DEPTH", GL_MAX_TEXTURE_STACK_DEPTH, 2);
    at_least("GL_MAX_ATTRIB_STACK_DEPTH", GL_MAX_ATTRIB_STACK_DEPTH, 16);
    at_least("GL_MAX_CLIENT_ATTRIB_STACK_DEPTH", GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, 16);
    at_least("GL_MAX_NAME_STACK_DEPTH", GL_MAX_NAME_STACK_DEPTH, 64);
    at_least("GL_MAX_LIST_NESTING", GL_MAX_LIST_NESTING, 64);
    at_least("GL_MAX_CLIP_PLANES", GL_MAX_CLIP_PLANES, 6);
    at_least("GL_MAX_LIGHTS", GL_MAX_LIGHTS, 8);
    at_least("GL_MAX_TEXTURE_SIZE", GL_MAX_TEXTURE_SIZE, 64);
    at_least("GL_MAX_EVAL_ORDER", GL_MAX_EVAL_ORDER, 8);
    at_least("GL_MAX_PIXEL_MAP_TABLE", GL_MAX_PIXEL_MAP_TABLE, 32);
    at_least("GL_SUBPIXEL_BITS", GL_SUBPIXEL_BITS, 4);
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, iv);
    yes("GL_MAX_VIEWPORT_DIMS at least the window", iv[0] >= 40 && iv[1] >= 30);
    glGetFloatv(GL_POINT_SIZE_RANGE, fv);
    yes("GL_POINT_SIZE_RANGE contains 1", fv[0] <= 1.0f && fv[1] >= 1.0f);
    glGetFloatv(GL_LINE_WIDTH_RANGE, fv);
    yes("GL_LINE_WIDTH_RANGE contains 1", fv[0] <= 1.0f && fv[1] >= 1.0f);

    log_printf("== after setting\n");
    glViewport(3, 4, 25, 17);
    glGetIntegerv(GL_VIEWPORT, iv);
    log_printf("GL_VIEWPORT: %d %d %d %d\n", iv[0], iv[1], iv[2], iv[3]);
    glDepthRange(0.25, 0.75);
    glGetDoublev(GL_DEPTH_RANGE, dv);
    log_printf("GL_DEPTH_RANGE (double): %.4f %.4f\n", dv[0], dv[1]);
    glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
    glGetFloatv(GL_COLOR_CLEAR_VALUE, fv);
    log_floats("GL_COLOR_CLEAR_VALUE", fv, 4);
    glGetIntegerv(GL_COLOR_CLEAR_VALUE, iv);
    log_printf("GL_COLOR_CLEAR_VALUE as integers: alpha 1.0 is 2147483647: %s\n",
               iv[3] == 2147483647 ? "yes" : "no");
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glGetIntegerv(GL_COLOR_CLEAR_VALUE, iv);
    log_printf("GL_COLOR_CLEAR_VALUE as integers after 0: %d %d %d %d\n", iv[0], iv[1], iv[2], iv[3]);
    glColor4f(0.25f, 0.5f, 0.75f, 0.125f);
    glGetFloatv(GL_CURRENT_COLOR, fv);
    log_floats("GL_CURRENT_COLOR after glColor4f", fv, 4);
    glColor3ub(255, 0, 51);
    glGetFloatv(GL_CURRENT_COLOR, fv);
    log_floats("GL_CURRENT_COLOR after glColor3ub(255, 0, 51)", fv, 4);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glDisable(GL_DITHER);
    glGetBooleanv(GL_DEPTH_TEST, bv);
    glGetIntegerv(GL_CULL_FACE, iv);
    glGetFloatv(GL_DITHER, fv);
    log_printf("enables via glGet: depth %d cull %d dither %s\n", bv[0], iv[0], fv[0] == 0.0f ? "0" : "1");
    glPointSize(2.75f);
    glGetIntegerv(GL_POINT_SIZE, iv);
    log_printf("GL_POINT_SIZE 2.75 via glGetIntegerv rounds to 3: %s\n", iv[0] == 3 ? "yes" : "no");
    glGetBooleanv(GL_POINT_SIZE, bv);
    log_printf("GL_POINT_SIZE via glGetBooleanv: %d\n", bv[0]);

    log_printf("== matrices\n");
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(1.0f, -2.0f, 3.0f);
    glRotatef(90.0f, 0.0f, 0.0f, 1.0f);
    glScalef(2.0f, 3.0f, 4.0f);
    glGetFloatv(GL_MODELVIEW_MATRIX, fv);
    log_matrix("modelview translate*rotate(90,z)*scale", fv);
    glGetDoublev(GL_MODELVIEW_MATRIX, dv);
    {
        int i;
        for (i = 0; i < 16; i++)
            fv[i] = (GLfloat)dv[i];
    }
    log_matrix("modelview via glGetDoublev", fv);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 3.0, -2.0, 2.0, 1.0, 5.0);
    glGetFloatv(GL_PROJECTION_MATRIX, fv);
    log_matrix("projection glOrtho(-1,3,-2,2,1,5)", fv);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 3.0);
    glGetFloatv(GL_PROJECTION_MATRIX, fv);
    log_matrix("projection glFrustum(-1,1,-1,1,1,3)", fv);
    glLoadIdentity();
    gluPerspective(90.0, 2.0, 1.0, 3.0);
    glGetFloatv(GL_PROJECTION_MATRIX, fv);
    log_matrix("projection gluPerspective(90,2,1,3)", fv);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glGetFloatv(GL_MODELVIEW_MATRIX, fv);
    log_matrix("modelview gluLookAt((0,0,5),(0,0,0),(0,1,0))", fv);

    s = (const char *)glGetString(GL_VERSION);
    yes("GL_VERSION is \"<major>.<minor>...\" with major >= 1",
        s && s[0] >= '1' && s[0] <= '9' && s[1] == '.' && s[2] >= '0' && s[2] <= '9');
    yes("GL_VENDOR, GL_RENDERER, GL_EXTENSIONS are strings",
        glGetString(GL_VENDOR) && glGetString(GL_RENDERER) && glGetString(GL_EXTENSIONS));
    yes("glGetString(bad) is NULL", glGetString(0x1234) == NULL);
    log_error("glGetString(bad)");
    log_error("error");
    return test_finish();
}
