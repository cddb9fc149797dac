/* glPushAttrib/glPopAttrib. For each group: set values, push, change them
 * (and some state of other groups), pop, log the state and draw with it.
 * Cells of 20 x 20; bottom row: 0 GL_CURRENT_BIT (a quad in the restored
 * current colour), 1 GL_ENABLE_BIT (scissor test enabled again, but the box is
 * not part of the group: the quad is cut by the box set after the push),
 * 2 GL_DEPTH_BUFFER_BIT (GL_GREATER, depth mask and clear depth 0.25
 * restored: a depth clear of the cell, then a quad at 0.5 passes, one at 0.1
 * does not, a band at 0.4 only outside the first), 3 GL_COLOR_BUFFER_BIT
 * (clear colour, colour mask without green, alpha test GL_GREATER 0.5: a
 * scissored clear, then a quad with alpha 0.8 and one with alpha 0.3),
 * 4 GL_SCISSOR_BIT, 5 GL_VIEWPORT_BIT (a quad in normalised coordinates lands
 * in the restored viewport), 6 GL_POLYGON_BIT (GL_LINE, front face GL_CW,
 * culling GL_FRONT: the counter-clockwise quad outlined, the clockwise one
 * culled), 7 GL_POINT_BIT (a point of size 5).
 * Top row: 0 GL_LINE_BIT (a line of width 3), 1 GL_LIGHTING_BIT (flat
 * shading), 2-3 GL_TRANSFORM_BIT (the matrix mode and a clip plane restored,
 * the modelview matrix not: the quad is drawn translated into cell 3 and cut
 * by the restored plane), 4-5 GL_ALL_ATTRIB_BITS (clear colour, scissor box,
 * polygon mode, point size, shade model), 6 GL_SCISSOR_BIT |
 * GL_POLYGON_BIT (the point size, another group, keeps its new value).
 * The log: the restored values of every group (current colour, normal,
 * texture coordinates, edge flag; enables; depth; colour buffer; scissor;
 * viewport and depth range; polygon; point; line; shade model; matrix mode,
 * clip planes, normalize and the unrestored matrix; hints; list base),
 * GL_ATTRIB_STACK_DEPTH, nesting to GL_MAX_ATTRIB_STACK_DEPTH with values
 * restored in order, GL_STACK_OVERFLOW and GL_STACK_UNDERFLOW, and errors
 * inside glBegin/glEnd. */
#include "common.h"

static void yes(const char *what, int cond)
{
    log_printf("%s: %s\n", what, cond ? "yes" : "no");
}

static GLint geti(GLenum pname)
{
    GLint v = -12345;
    glGetIntegerv(pname, &v);
    return v;
}

static void logf_(const char *name, GLenum pname, int n)
{
    GLfloat v[16];
    glGetFloatv(pname, v);
    log_floats(name, v, n);
}

static void at_cell(int col, int row)
{
    glLoadIdentity();
    glTranslatef(col * 20.0f, row * 20.0f, 0.0f);
}

static void log_enables(const char *label)
{
    log_printf("%s: depth %d scissor %d cull %d clip0 %d clip1 %d alpha %d normalize %d dither %d\n", label,
               glIsEnabled(GL_DEPTH_TEST), glIsEnabled(GL_SCISSOR_TEST), glIsEnabled(GL_CULL_FACE),
               glIsEnabled(GL_CLIP_PLANE0), glIsEnabled(GL_CLIP_PLANE1), glIsEnabled(GL_ALPHA_TEST),
               glIsEnabled(GL_NORMALIZE), glIsEnabled(GL_DITHER));
}

int main(int argc, char **argv)
{
    GLfloat fv[16];
    GLint iv[4], max, i;
    GLboolean bv[4];
    GLenum err;
    test_init(argc, argv, 160, 40);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 160.0, 0.0, 40.0, 0.0, -1.0); /* z = window depth */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    log_printf("GL_ATTRIB_STACK_DEPTH initially %d\n", geti(GL_ATTRIB_STACK_DEPTH));

    log_printf("== GL_CURRENT_BIT\n");
    glColor4f(0.2f, 0.6f, 0.9f, 1.0f);
    glNormal3f(0.0f, 0.6f, 0.8f);
    glTexCoord4f(1.0f, 2.0f, 3.0f, 4.0f);
    glEdgeFlag(GL_FALSE);
    glPushAttrib(GL_CURRENT_BIT);
    log_printf("GL_ATTRIB_STACK_DEPTH after a push %d\n", geti(GL_ATTRIB_STACK_DEPTH));
    glColor4f(1.0f, 0.0f, 0.0f, 0.5f);
    glNormal3f(1.0f, 0.0f, 0.0f);
    glTexCoord2f(-1.0f, -2.0f);
    glEdgeFlag(GL_TRUE);
    glPopAttrib();
    logf_("current colour", GL_CURRENT_COLOR, 4);
    logf_("current normal", GL_CURRENT_NORMAL, 3);
    logf_("current texture coordinates", GL_CURRENT_TEXTURE_COORDS, 4);
    glGetBooleanv(GL_EDGE_FLAG, bv);
    log_printf("current edge flag %d\n", bv[0]);
    glEdgeFlag(GL_TRUE);
    at_cell(0, 0);
    quad2(2.3f, 2.4f, 17.6f, 17.7f);

    log_printf("== GL_ENABLE_BIT\n");
    glScissor(23, 3, 14, 14);
    glEnable(GL_SCISSOR_TEST);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glEnable(GL_CLIP_PLANE0);
    glEnable(GL_ALPHA_TEST);
    glEnable(GL_NORMALIZE);
    glDisable(GL_DITHER);
    log_enables("before the push");
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_CLIP_PLANE0);
    glEnable(GL_CLIP_PLANE1);
    glDisable(GL_ALPHA_TEST);
    glDisable(GL_NORMALIZE);
    glEnable(GL_DITHER);
    glScissor(21, 9, 17, 5); /* the box is not in GL_ENABLE_BIT */
    log_enables("changed");
    glPopAttrib();
    log_enables("after the pop");
    glGetIntegerv(GL_SCISSOR_BOX, iv);
    log_printf("GL_SCISSOR_BOX (not restored): %d %d %d %d\n", iv[0], iv[1], iv[2], iv[3]);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_CLIP_PLANE0);
    glDisable(GL_ALPHA_TEST);
    glDisable(GL_NORMALIZE);
    glEnable(GL_DITHER);
    at_cell(1, 0);
    glColor3f(1.0f, 0.5f, 0.2f);
    quad2(0.3f, 0.4f, 19.6f, 19.7f);
    glDisable(GL_SCISSOR_TEST);

    log_printf("== GL_DEPTH_BUFFER_BIT\n");
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GREATER);
    glClearDepth(0.25);
    glDepthMask(GL_TRUE);
    glPushAttrib(GL_DEPTH_BUFFER_BIT);
    glDisable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glClearDepth(1.0);
    glDepthMask(GL_FALSE);
    glPopAttrib();
    glGetBooleanv(GL_DEPTH_WRITEMASK, bv);
    glGetFloatv(GL_DEPTH_CLEAR_VALUE, fv);
    log_printf("depth test %d, GL_DEPTH_FUNC GL_GREATER %s, depth mask %d, clear depth %.4f\n",
               glIsEnabled(GL_DEPTH_TEST), geti(GL_DEPTH_FUNC) == GL_GREATER ? "yes" : "no", bv[0], fv[0]);
    glEnable(GL_SCISSOR_TEST);
    glScissor(40, 0, 20, 20);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    at_cell(2, 0);
    glColor3f(0.3f, 1.0f, 0.3f);
    quad_z(2.3f, 2.4f, 9.6f, 17.7f, 0.5f);
    glColor3f(1.0f, 0.2f, 0.2f);
    quad_z(10.3f, 2.4f, 17.6f, 17.7f, 0.1f);
    glColor3f(0.3f, 0.4f, 1.0f);
    quad_z(1.3f, 7.4f, 18.6f, 12.7f, 0.4f);
    glDisable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);

    log_printf("== GL_COLOR_BUFFER_BIT\n");
    glClearColor(0.2f, 0.7f, 0.3f, 1.0f);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.5f);
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_ALPHA_TEST);
    glAlphaFunc(GL_ALWAYS, 0.0f);
    glPopAttrib();
    logf_("GL_COLOR_CLEAR_VALUE", GL_COLOR_CLEAR_VALUE, 4);
    glGetBooleanv(GL_COLOR_WRITEMASK, bv);
    glGetFloatv(GL_ALPHA_TEST_REF, fv);
    log_printf("GL_COLOR_WRITEMASK %d %d %d %d, alpha test %d, GL_ALPHA_TEST_FUNC GL_GREATER %s, ref %.4f\n",
               bv[0], bv[1], bv[2], bv[3], glIsEnabled(GL_ALPHA_TEST),
               geti(GL_ALPHA_TEST_FUNC) == GL_GREATER ? "yes" : "no", fv[0]);
    glEnable(GL_SCISSOR_TEST);
    glScissor(62, 2, 16, 16);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    at_cell(3, 0);
    glColor4f(1.0f, 1.0f, 1.0f, 0.8f);
    quad2(4.3f, 4.4f, 9.6f, 15.7f);
    glColor4f(1.0f, 1.0f, 1.0f, 0.3f);
    quad2(10.3f, 4.4f, 15.6f, 15.7f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_ALPHA_TEST);
    glAlphaFunc(GL_ALWAYS, 0.0f);
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);

    log_printf("== GL_SCISSOR_BIT\n");
    glScissor(83, 3, 9, 13);
    glEnable(GL_SCISSOR_TEST);
    glPushAttrib(GL_SCISSOR_BIT);
    glScissor(0, 0, 160, 40);
    glDisable(GL_SCISSOR_TEST);
    glPopAttrib();
    glGetIntegerv(GL_SCISSOR_BOX, iv);
    log_printf("GL_SCISSOR_BOX %d %d %d %d, scissor test %d\n", iv[0], iv[1], iv[2], iv[3],
               glIsEnabled(GL_SCISSOR_TEST));
    at_cell(4, 0);
    glColor3f(1.0f, 0.3f, 1.0f);
    quad2(0.3f, 0.4f, 19.6f, 19.7f);
    glDisable(GL_SCISSOR_TEST);

    log_printf("== GL_VIEWPORT_BIT\n");
    glViewport(102, 3, 15, 13);
    glDepthRange(0.2, 0.7);
    glPushAttrib(GL_VIEWPORT_BIT);
    glViewport(0, 0, 160, 40);
    glDepthRange(0.0, 1.0);
    glPopAttrib();
    glGetIntegerv(GL_VIEWPORT, iv);
    log_printf("GL_VIEWPORT %d %d %d %d\n", iv[0], iv[1], iv[2], iv[3]);
    logf_("GL_DEPTH_RANGE", GL_DEPTH_RANGE, 2);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(0.2f, 1.0f, 1.0f);
    glRectf(-0.83f, -0.77f, 0.71f, 0.89f);
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glViewport(0, 0, 160, 40);
    glDepthRange(0.0, 1.0);

    log_printf("== GL_POLYGON_BIT\n");
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glFrontFace(GL_CW);
    glCullFace(GL_FRONT);
    glEnable(GL_CULL_FACE);
    glPushAttrib(GL_POLYGON_BIT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glFrontFace(GL_CCW);
    glCullFace(GL_BACK);
    glDisable(GL_CULL_FACE);
    glPopAttrib();
    glGetIntegerv(GL_POLYGON_MODE, iv);
    log_printf("GL_POLYGON_MODE GL_LINE GL_LINE %s, GL_FRONT_FACE GL_CW %s, GL_CULL_FACE_MODE GL_FRONT %s, culling %d\n",
               iv[0] == GL_LINE && iv[1] == GL_LINE ? "yes" : "no", geti(GL_FRONT_FACE) == GL_CW ? "yes" : "no",
               geti(GL_CULL_FACE_MODE) == GL_FRONT ? "yes" : "no", glIsEnabled(GL_CULL_FACE));
    at_cell(6, 0);
    glColor3f(1.0f, 1.0f, 0.3f);
    quad2(2.3f, 2.4f, 9.6f, 17.7f);      /* counter-clockwise: back, drawn */
    glBegin(GL_QUADS);                   /* clockwise: front, culled */
    glVertex2f(10.3f, 2.4f);
    glVertex2f(10.3f, 17.7f);
    glVertex2f(17.6f, 17.7f);
    glVertex2f(17.6f, 2.4f);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glFrontFace(GL_CCW);
    glCullFace(GL_BACK);
    glDisable(GL_CULL_FACE);

    log_printf("== GL_POINT_BIT\n");
    glPointSize(5.0f);
    glPushAttrib(GL_POINT_BIT);
    glPointSize(1.0f);
    glPopAttrib();
    logf_("GL_POINT_SIZE", GL_POINT_SIZE, 1);
    at_cell(7, 0);
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_POINTS);
    glVertex2f(9.37f, 10.37f);
    glEnd();
    glPointSize(1.0f);

    log_printf("== GL_LINE_BIT\n");
    glLineWidth(3.0f);
    glPushAttrib(GL_LINE_BIT);
    glLineWidth(1.0f);
    glPopAttrib();
    logf_("GL_LINE_WIDTH", GL_LINE_WIDTH, 1);
    at_cell(0, 1);
    glColor3f(0.3f, 1.0f, 0.3f);
    glBegin(GL_LINES);
    glVertex2f(2.3f, 4.4f);
    glVertex2f(17.6f, 14.7f);
    glEnd();
    glLineWidth(1.0f);

    log_printf("== GL_LIGHTING_BIT\n");
    glShadeModel(GL_FLAT);
    glPushAttrib(GL_LIGHTING_BIT);
    glShadeModel(GL_SMOOTH);
    glPopAttrib();
    log_printf("GL_SHADE_MODEL GL_FLAT: %s\n", geti(GL_SHADE_MODEL) == GL_FLAT ? "yes" : "no");
    at_cell(1, 1);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(2.3f, 2.4f);
    glColor3f(0, 1, 0); glVertex2f(17.6f, 5.1f);
    glColor3f(0.2f, 0.6f, 1); glVertex2f(9.2f, 17.7f);
    glEnd();
    glShadeModel(GL_SMOOTH);

    log_printf("== GL_TRANSFORM_BIT\n");
    {
        static const GLdouble keep_right[4] = {1.0, 0.0, 0.0, -68.0}; /* x >= 68 in eye space */
        static const GLdouble other[4] = {0.0, 1.0, 0.0, 0.0};
        GLdouble eq[4];
        glLoadIdentity();
        glClipPlane(GL_CLIP_PLANE0, keep_right);
        glEnable(GL_CLIP_PLANE0);
        glDisable(GL_NORMALIZE);
        glMatrixMode(GL_MODELVIEW);
        at_cell(2, 1);
        glPushAttrib(GL_TRANSFORM_BIT);
        glTranslatef(20.0f, 0.0f, 0.0f); /* matrices are not restored */
        glClipPlane(GL_CLIP_PLANE0, other);
        glDisable(GL_CLIP_PLANE0);
        glEnable(GL_CLIP_PLANE1);
        glEnable(GL_NORMALIZE);
        glMatrixMode(GL_PROJECTION);
        glPopAttrib();
        log_printf("GL_MATRIX_MODE GL_MODELVIEW: %s\n", geti(GL_MATRIX_MODE) == GL_MODELVIEW ? "yes" : "no");
        glGetClipPlane(GL_CLIP_PLANE0, eq);
        log_printf("clip plane 0: %.4f %.4f %.4f %.4f, enabled %d, clip plane 1 enabled %d, normalize %d\n",
                   eq[0], eq[1], eq[2], eq[3], glIsEnabled(GL_CLIP_PLANE0), glIsEnabled(GL_CLIP_PLANE1),
                   glIsEnabled(GL_NORMALIZE));
        glGetFloatv(GL_MODELVIEW_MATRIX, fv);
        log_matrix("modelview (not restored)", fv);
        glColor3f(1.0f, 0.6f, 0.2f);
        quad2(2.3f, 2.4f, 17.6f, 17.7f); /* drawn in cell 3, cut at x = 68 */
        glDisable(GL_CLIP_PLANE0);
        glLoadIdentity();
    }

    log_printf("== GL_HINT_BIT\n");
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
    glHint(GL_POINT_SMOOTH_HINT, GL_FASTEST);
    glHint(GL_LINE_SMOOTH_HINT, GL_NICEST);
    glHint(GL_POLYGON_SMOOTH_HINT, GL_FASTEST);
    glHint(GL_FOG_HINT, GL_NICEST);
    glPushAttrib(GL_HINT_BIT);
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_FASTEST);
    glHint(GL_POINT_SMOOTH_HINT, GL_DONT_CARE);
    glHint(GL_LINE_SMOOTH_HINT, GL_FASTEST);
    glHint(GL_POLYGON_SMOOTH_HINT, GL_NICEST);
    glHint(GL_FOG_HINT, GL_DONT_CARE);
    glPopAttrib();
    yes("hints restored (NICEST, FASTEST, NICEST, FASTEST, NICEST)",
        geti(GL_PERSPECTIVE_CORRECTION_HINT) == GL_NICEST && geti(GL_POINT_SMOOTH_HINT) == GL_FASTEST &&
            geti(GL_LINE_SMOOTH_HINT) == GL_NICEST && geti(GL_POLYGON_SMOOTH_HINT) == GL_FASTEST &&
            geti(GL_FOG_HINT) == GL_NICEST);

    log_printf("== GL_LIST_BIT\n");
    glListBase(7);
    glPushAttrib(GL_LIST_BIT);
    glListBase(99);
    glPopAttrib();
    log_printf("GL_LIST_BASE %d\n", geti(GL_LIST_BASE));
    glListBase(0);

    log_printf("== GL_ALL_ATTRIB_BITS\n");
    glClearColor(0.3f, 0.3f, 0.8f, 1.0f);
    glScissor(82, 22, 36, 16);
    glEnable(GL_SCISSOR_TEST);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glPointSize(5.0f);
    glShadeModel(GL_FLAT);
    glColor3f(1.0f, 1.0f, 0.3f);
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glScissor(0, 0, 160, 40);
    glDisable(GL_SCISSOR_TEST);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glPointSize(1.0f);
    glShadeModel(GL_SMOOTH);
    glColor3f(0.0f, 0.0f, 0.0f);
    /* Mesa 22 quirk: if this glColor is still unflushed at the pop, restoring
     * a later group (shade model, point size, polygon mode, line width) flushes
     * it over the restored current colour; a glGet flushes it first. */
    logf_("GL_CURRENT_COLOR before the pop", GL_CURRENT_COLOR, 4);
    glPopAttrib();
    glGetIntegerv(GL_SCISSOR_BOX, iv);
    log_printf("GL_SCISSOR_BOX %d %d %d %d, scissor test %d, GL_SHADE_MODEL GL_FLAT %s\n", iv[0], iv[1],
               iv[2], iv[3], glIsEnabled(GL_SCISSOR_TEST), geti(GL_SHADE_MODEL) == GL_FLAT ? "yes" : "no");
    logf_("GL_COLOR_CLEAR_VALUE", GL_COLOR_CLEAR_VALUE, 4);
    logf_("GL_POINT_SIZE", GL_POINT_SIZE, 1);
    logf_("GL_CURRENT_COLOR", GL_CURRENT_COLOR, 4);
    glClear(GL_COLOR_BUFFER_BIT);
    at_cell(4, 1);
    quad2(3.3f, 4.4f, 16.6f, 15.7f); /* outline in the current colour */
    glBegin(GL_TRIANGLES);           /* flat: the last colour, white */
    glColor3f(1, 0, 0); glVertex2f(22.3f, 4.4f);
    glColor3f(0, 1, 0); glVertex2f(33.6f, 6.1f);
    glColor3f(1, 1, 1); glVertex2f(27.2f, 15.7f);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(24.3f, 6.4f);
    glColor3f(0, 1, 0); glVertex2f(31.6f, 7.1f);
    glColor3f(1, 0.3f, 1); glVertex2f(27.2f, 13.2f);
    glEnd();
    glBegin(GL_POINTS);
    glVertex2f(37.37f, 3.37f);
    glEnd();
    glDisable(GL_SCISSOR_TEST);
    glShadeModel(GL_SMOOTH);
    glPointSize(1.0f);
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);

    log_printf("== GL_SCISSOR_BIT | GL_POLYGON_BIT\n");
    glScissor(122, 22, 16, 16);
    glEnable(GL_SCISSOR_TEST);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glPushAttrib(GL_SCISSOR_BIT | GL_POLYGON_BIT);
    glDisable(GL_SCISSOR_TEST);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glPointSize(5.0f); /* not pushed: keeps the new value */
    glPopAttrib();
    glGetIntegerv(GL_POLYGON_MODE, iv);
    glGetFloatv(GL_POINT_SIZE, fv);
    log_printf("scissor test %d, GL_POLYGON_MODE GL_LINE %s, GL_POINT_SIZE %.4f\n", glIsEnabled(GL_SCISSOR_TEST),
               iv[0] == GL_LINE ? "yes" : "no", fv[0]);
    at_cell(6, 1);
    glColor3f(0.2f, 1.0f, 1.0f);
    quad2(4.3f, 4.4f, 25.6f, 15.7f); /* the right edge cut by the box */
    glBegin(GL_POINTS);
    glVertex2f(9.37f, 10.37f);
    glEnd();
    glPointSize(1.0f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisable(GL_SCISSOR_TEST);
    glLoadIdentity();
    log_error("error");

    log_printf("== the stack\n");
    glGetIntegerv(GL_MAX_ATTRIB_STACK_DEPTH, &max);
    log_printf("GL_MAX_ATTRIB_STACK_DEPTH at least 16: %s\n", max >= 16 ? "yes" : "no");
    if (max < 1 || max > 1000)
        max = 16;
    err = GL_NO_ERROR;
    for (i = 0; i < max && err == GL_NO_ERROR; i++) {
        glClearColor(i / 255.0f, 0.0f, 0.0f, 1.0f);
        glLineWidth(1.0f + 0.125f * i);
        glPushAttrib(i & 1 ? GL_LINE_BIT : GL_COLOR_BUFFER_BIT);
        err = glGetError();
    }
    yes("GL_MAX_ATTRIB_STACK_DEPTH pushes succeed", i == max && err == GL_NO_ERROR);
    yes("GL_ATTRIB_STACK_DEPTH is the maximum", geti(GL_ATTRIB_STACK_DEPTH) == max);
    yes("GL_CLIENT_ATTRIB_STACK_DEPTH is 0", geti(GL_CLIENT_ATTRIB_STACK_DEPTH) == 0);
    glClearColor(0.5f, 0.5f, 0.5f, 1.0f);
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    log_error("one more push");
    yes("GL_ATTRIB_STACK_DEPTH still the maximum", geti(GL_ATTRIB_STACK_DEPTH) == max);
    {
        int ok = 1;
        for (i = max - 1; i >= 0; i--) {
            glClearColor(0.9f, 0.9f, 0.9f, 1.0f);
            glLineWidth(7.0f);
            glPopAttrib();
            if (i & 1) {
                glGetFloatv(GL_LINE_WIDTH, fv);
                if (fabs(fv[0] - (1.0f + 0.125f * i)) > 1e-4)
                    ok = 0;
            } else {
                glGetFloatv(GL_COLOR_CLEAR_VALUE, fv);
                if (fabs(fv[0] - i / 255.0f) > 1e-4 || fv[1] != 0.0f)
                    ok = 0;
            }
        }
        yes("each pop restores the group pushed at that level", ok);
    }
    log_error("popping them all");
    log_printf("GL_ATTRIB_STACK_DEPTH %d\n", geti(GL_ATTRIB_STACK_DEPTH));
    glPopAttrib();
    log_error("pop on an empty stack");
    glBegin(GL_POINTS);
    glPushAttrib(GL_CURRENT_BIT);
    glEnd();
    log_error("glPushAttrib inside glBegin/glEnd");
    log_printf("GL_ATTRIB_STACK_DEPTH %d\n", geti(GL_ATTRIB_STACK_DEPTH));
    glPushAttrib(GL_CURRENT_BIT);
    glBegin(GL_POINTS);
    glPopAttrib();
    glEnd();
    log_error("glPopAttrib inside glBegin/glEnd");
    log_printf("GL_ATTRIB_STACK_DEPTH %d\n", geti(GL_ATTRIB_STACK_DEPTH));
    glPopAttrib();
    glLineWidth(1.0f);
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    log_error("error");
    finish_frame();
    return test_finish();
}
