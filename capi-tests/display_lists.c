/* Display lists. Cells of 20 x 20, rows from the bottom:
 * row 0: 0 a GL_COMPILE list called; 1 a GL_COMPILE_AND_EXECUTE list drawn
 *        while compiled, 2 the same list called under a translation; 3 a
 *        GL_COMPILE list never called (empty); 4 glPushMatrix/glTranslate/
 *        glPopMatrix inside a list (the quad after the call is not moved);
 *        5, 6 a list whose glTranslate persists, called twice; 7 glShadeModel
 *        in a list (a flat triangle).
 * row 1: 0-1 glEnable(GL_DEPTH_TEST)/glDepthFunc in lists (GL_ALWAYS then
 *        GL_GREATER: the second quad only where it is behind the first);
 *        2-3 glViewport in a list; 4-5 glScissor in a list; 6 glPolygonMode in
 *        a list; 7 glPointSize and glLineWidth in a list.
 * row 2: 0 glRect in a list; 1 a list calling two lists; 2 a list calling a
 *        list defined only after it; 3 the same after the inner list is
 *        redefined; 4 glCallList inside glBegin/glEnd (glColor/glVertex);
 *        5 glDrawArrays compiled, the arrays changed after glEndList (the
 *        list draws the old data), 6 the new data drawn directly; 7
 *        glDrawElements compiled, the indices changed afterwards.
 * row 3: 0 a list calling itself (the nesting limit stops it); 1 a list with
 *        an erroneous glDepthFunc (the rest of the list runs); 2 glCallLists
 *        compiled into a list (its names copied; the list base read when the
 *        list runs); 3 a deleted list called (empty).
 * rows 4-5: glCallLists with the ten types, one line each (BYTE,
 *        UNSIGNED_BYTE, SHORT, UNSIGNED_SHORT, INT, UNSIGNED_INT, FLOAT,
 *        2_BYTES, 3_BYTES, 4_BYTES from the bottom), with glListBase, negative
 *        offsets, names of undefined lists (skipped).
 * The log: glGenLists, glIsList, GL_LIST_INDEX/MODE/BASE, GL_MAX_LIST_NESTING,
 * state set by executed lists, commands executed immediately while
 * compiling (glGet, glEnableClientState, glDeleteLists, glGenLists), errors
 * and when they are raised (an error in a compiled command is raised when
 * the list is executed, as Mesa does). */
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

static void at_cell(int col, int row)
{
    glLoadIdentity();
    glTranslatef(col * 20.0f, row * 20.0f, 0.0f);
}

static const GLfloat pal[8][3] = {{1, 0.2f, 0.2f}, {0.2f, 1, 0.2f}, {0.3f, 0.4f, 1}, {1, 1, 0.2f},
                                  {1, 0.2f, 1}, {0.2f, 1, 1}, {1, 0.6f, 0.2f}, {0.6f, 0.3f, 1}};

#define FONT 1000 /* lists FONT..FONT+7 */

static void font_lists(void)
{
    int k;
    for (k = 0; k < 8; k++) {
        glNewList(FONT + k, GL_COMPILE);
        glColor3fv(pal[k]);
        glRectf(0.37f, 0.29f, 5.6f, 3.4f);
        glTranslatef(7.0f, 0.0f, 0.0f);
        glEndList();
    }
    /* lists reached through the high bytes of GL_2/3/4_BYTES */
    glNewList(258, GL_COMPILE);
    glColor3f(1, 1, 1);
    glRectf(0.37f, 0.29f, 5.6f, 3.4f);
    glTranslatef(7.0f, 0.0f, 0.0f);
    glEndList();
    glNewList(0x010203, GL_COMPILE);
    glCallList(258);
    glEndList();
    glNewList(0x01020304, GL_COMPILE);
    glCallList(258);
    glEndList();
}

static void text_line(int line)
{
    glLoadIdentity();
    glTranslatef(2.0f, 80.0f + line * 4.0f, 0.0f);
}

static void call_lists_types(void)
{
    static const GLbyte b[5] = {-10, -9, -3, -5, -8};
    static const GLubyte ub[8] = {7, 6, 5, 4, 3, 2, 1, 0};
    static const GLshort s[4] = {-1000, -998, -996, -994};
    static const GLushort us[6] = {1, 3, 5, 7, 60000, 0};
    static const GLint i[3] = {-99997, -99999, -99996};
    static const GLuint ui[5] = {FONT + 6, FONT + 2, FONT + 4, 4000000000u, FONT};
    static const GLfloat f[5] = {0.0f, 1.0f, 2.0f, 3.0f, 4.0f};
    static const GLubyte b2[6] = {3, 0, 3, 5, 3, 7};
    static const GLubyte b2hi[2] = {1, 2};
    static const GLubyte b3[6] = {0, 3, 1, 0, 3, 6};
    static const GLubyte b3hi[3] = {1, 2, 3};
    static const GLubyte b4[8] = {0, 0, 3, 2, 0, 0, 3, 4};
    static const GLubyte b4hi[4] = {1, 2, 3, 4};
    text_line(0);
    glListBase(FONT + 10);
    glCallLists(5, GL_BYTE, b);
    text_line(1);
    glListBase(FONT);
    glCallLists(8, GL_UNSIGNED_BYTE, ub);
    text_line(2);
    glListBase(FONT + 1000);
    glCallLists(4, GL_SHORT, s);
    text_line(3);
    glListBase(FONT);
    glCallLists(6, GL_UNSIGNED_SHORT, us);
    text_line(4);
    glListBase(FONT + 100000);
    glCallLists(3, GL_INT, i);
    text_line(5);
    glListBase(0);
    glCallLists(5, GL_UNSIGNED_INT, ui);
    text_line(6);
    glListBase(FONT);
    glCallLists(5, GL_FLOAT, f);
    text_line(7);
    glListBase(FONT - 768);
    glCallLists(3, GL_2_BYTES, b2);
    glListBase(0);
    glCallLists(1, GL_2_BYTES, b2hi);
    text_line(8);
    glListBase(FONT - 768);
    glCallLists(2, GL_3_BYTES, b3);
    glListBase(0);
    glCallLists(1, GL_3_BYTES, b3hi);
    text_line(9);
    glListBase(FONT - 768);
    glCallLists(2, GL_4_BYTES, b4);
    log_printf("GL_LIST_BASE after glListBase(%d): %d\n", FONT - 768, geti(GL_LIST_BASE));
    glListBase(0);
    glCallLists(1, GL_4_BYTES, b4hi);
    log_error("glCallLists with every type");
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    GLuint base, l_red, l_green, l_never, l_push, l_move, l_flat, l_always, l_greater, l_vp, l_sc,
        l_pm, l_ps, l_rect, l_a, l_b, l_c, l_d, l_e, l_v, l_arr, l_elt, l_rec, l_err, l_cls, l_del,
        l_tmp;
    GLfloat fv[4];
    GLint n;
    test_init(argc, argv, 160, 120);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 160.0, 0.0, 120.0, 0.0, -1.0); /* z = window depth */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    log_printf("== names and state\n");
    log_printf("GL_LIST_INDEX %d GL_LIST_MODE %d GL_LIST_BASE %d initially\n", geti(GL_LIST_INDEX),
               geti(GL_LIST_MODE), geti(GL_LIST_BASE));
    log_printf("GL_MAX_LIST_NESTING at least 64: %s\n", geti(GL_MAX_LIST_NESTING) >= 64 ? "yes" : "no");
    base = glGenLists(30);
    log_printf("glGenLists(30) nonzero: %s\n", base != 0 ? "yes" : "no");
    yes("glIsList of the names glGenLists returned (empty lists)", glIsList(base) && glIsList(base + 29));
    yes("glIsList(0) is false", !glIsList(0));
    yes("glIsList of an unused name is false", !glIsList(base + 500));
    n = (GLint)glGenLists(0);
    log_printf("glGenLists(0): %d\n", n);
    log_error("glGenLists(0)");
    n = (GLint)glGenLists(-1);
    log_printf("glGenLists(-1): %d\n", n);
    log_error("glGenLists(-1)");
    l_red = base; l_green = base + 1; l_never = base + 2; l_push = base + 3; l_move = base + 4;
    l_flat = base + 5; l_always = base + 6; l_greater = base + 7; l_vp = base + 8; l_sc = base + 9;
    l_pm = base + 10; l_ps = base + 11; l_rect = base + 12; l_a = base + 13; l_b = base + 14;
    l_c = base + 15; l_d = base + 16; l_e = base + 17; l_v = base + 18; l_arr = base + 19;
    l_elt = base + 20; l_rec = base + 21; l_err = base + 22; l_cls = base + 23; l_del = base + 24;
    l_tmp = base + 25;

    /* row 0 */
    glColor4f(0.5f, 0.5f, 0.5f, 1.0f);
    glNewList(l_red, GL_COMPILE);
    log_printf("while compiling with GL_COMPILE: GL_LIST_INDEX is the list: %s, GL_LIST_MODE GL_COMPILE: %s\n",
               geti(GL_LIST_INDEX) == (GLint)l_red ? "yes" : "no", geti(GL_LIST_MODE) == GL_COMPILE ? "yes" : "no");
    glColor3f(1.0f, 0.2f, 0.2f);
    quad2(2.3f, 2.4f, 17.6f, 17.7f);
    glEndList();
    glGetFloatv(GL_CURRENT_COLOR, fv);
    log_floats("current colour after compiling a glColor3f (unchanged)", fv, 4);
    log_printf("GL_LIST_INDEX %d GL_LIST_MODE %d after glEndList\n", geti(GL_LIST_INDEX), geti(GL_LIST_MODE));
    at_cell(0, 0);
    glCallList(l_red);
    glGetFloatv(GL_CURRENT_COLOR, fv);
    log_floats("current colour after calling it", fv, 4);

    at_cell(1, 0);
    glNewList(l_green, GL_COMPILE_AND_EXECUTE);
    log_printf("while compiling with GL_COMPILE_AND_EXECUTE: GL_LIST_MODE GL_COMPILE_AND_EXECUTE: %s\n",
               geti(GL_LIST_MODE) == GL_COMPILE_AND_EXECUTE ? "yes" : "no");
    glColor3f(0.2f, 1.0f, 0.3f);
    glBegin(GL_TRIANGLES);
    glVertex2f(2.3f, 2.4f);
    glVertex2f(17.6f, 4.1f);
    glVertex2f(6.2f, 17.7f);
    glEnd();
    glEndList();
    at_cell(2, 0);
    glCallList(l_green);

    glNewList(l_never, GL_COMPILE);
    at_cell(3, 0);
    glColor3f(1, 1, 1);
    quad2(2.3f, 2.4f, 17.6f, 17.7f);
    glEndList();

    glNewList(l_push, GL_COMPILE);
    glPushMatrix();
    glTranslatef(6.0f, 7.0f, 0.0f);
    glColor3f(0.3f, 0.5f, 1.0f);
    quad2(2.3f, 2.4f, 11.6f, 10.7f);
    glPopMatrix();
    glEndList();
    at_cell(4, 0);
    glCallList(l_push);
    glColor3f(1.0f, 1.0f, 0.3f);
    quad2(2.3f, 2.4f, 6.6f, 6.7f); /* not moved by the list */

    glNewList(l_move, GL_COMPILE);
    glTranslatef(20.0f, 0.0f, 0.0f);
    glColor3f(1.0f, 0.5f, 0.2f);
    quad2(3.3f, 5.4f, 16.6f, 12.7f);
    glEndList();
    at_cell(4, 0);
    glCallList(l_move);
    glCallList(l_move);

    glNewList(l_flat, GL_COMPILE);
    glShadeModel(GL_FLAT);
    glEndList();
    glCallList(l_flat);
    log_printf("GL_SHADE_MODEL GL_FLAT after the list: %s\n", geti(GL_SHADE_MODEL) == GL_FLAT ? "yes" : "no");
    at_cell(7, 0);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(2.3f, 2.4f);
    glColor3f(0, 1, 0); glVertex2f(17.6f, 5.1f);
    glColor3f(0.2f, 0.6f, 1); glVertex2f(9.2f, 17.7f);
    glEnd();
    glShadeModel(GL_SMOOTH);

    /* row 1 */
    glNewList(l_always, GL_COMPILE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glEndList();
    glNewList(l_greater, GL_COMPILE);
    glDepthFunc(GL_GREATER);
    glEndList();
    log_printf("depth test enabled after compiling (not executed): %d\n", glIsEnabled(GL_DEPTH_TEST));
    glCallList(l_always);
    log_printf("depth test enabled after the call: %d, GL_DEPTH_FUNC GL_ALWAYS: %s\n", glIsEnabled(GL_DEPTH_TEST),
               geti(GL_DEPTH_FUNC) == GL_ALWAYS ? "yes" : "no");
    at_cell(0, 1);
    glColor3f(0.3f, 0.5f, 1.0f);
    quad_z(2.3f, 2.4f, 25.6f, 17.7f, 0.5f);
    glCallList(l_greater);
    glColor3f(1.0f, 1.0f, 0.3f);
    quad_z(12.3f, 6.4f, 37.6f, 13.7f, 0.7f); /* only over the first quad */
    glDepthFunc(GL_LESS);
    glDisable(GL_DEPTH_TEST);

    glNewList(l_vp, GL_COMPILE);
    glViewport(40, 20, 40, 20);
    glEndList();
    glCallList(l_vp);
    {
        GLint vp[4];
        glGetIntegerv(GL_VIEWPORT, vp);
        log_printf("GL_VIEWPORT after the list: %d %d %d %d\n", vp[0], vp[1], vp[2], vp[3]);
    }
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
    glViewport(0, 0, 160, 120);

    glNewList(l_sc, GL_COMPILE);
    glEnable(GL_SCISSOR_TEST);
    glScissor(83, 23, 27, 14);
    glEndList();
    glCallList(l_sc);
    at_cell(4, 1);
    glColor3f(1.0f, 0.3f, 1.0f);
    glRectf(1.3f, 1.4f, 38.6f, 18.7f);
    glDisable(GL_SCISSOR_TEST);

    glNewList(l_pm, GL_COMPILE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glEndList();
    glCallList(l_pm);
    at_cell(6, 1);
    glColor3f(1.0f, 0.6f, 0.2f);
    quad2(2.3f, 2.4f, 17.6f, 17.7f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

    glNewList(l_ps, GL_COMPILE);
    glPointSize(5.0f);
    glLineWidth(3.0f);
    glEndList();
    glCallList(l_ps);
    glGetFloatv(GL_POINT_SIZE, fv);
    glGetFloatv(GL_LINE_WIDTH, fv + 1);
    log_floats("GL_POINT_SIZE GL_LINE_WIDTH after the list", fv, 2);
    at_cell(7, 1);
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_POINTS);
    glVertex2f(5.37f, 14.37f);
    glEnd();
    glColor3f(0.3f, 1.0f, 0.3f);
    glBegin(GL_LINES);
    glVertex2f(2.3f, 4.4f);
    glVertex2f(17.6f, 7.7f);
    glEnd();
    glPointSize(1.0f);
    glLineWidth(1.0f);

    /* row 2 */
    glNewList(l_rect, GL_COMPILE);
    glColor3f(0.6f, 0.3f, 1.0f);
    glRectf(2.3f, 3.4f, 16.6f, 17.7f);
    glEndList();
    at_cell(0, 2);
    glCallList(l_rect);

    glNewList(l_b, GL_COMPILE);
    glColor3f(1.0f, 0.2f, 0.2f);
    glRectf(2.3f, 2.4f, 9.6f, 17.7f);
    glEndList();
    glNewList(l_c, GL_COMPILE);
    glColor3f(0.2f, 0.3f, 1.0f);
    glRectf(10.3f, 2.4f, 17.6f, 17.7f);
    glEndList();
    glNewList(l_a, GL_COMPILE);
    glCallList(l_b);
    glCallList(l_c);
    glEndList();
    at_cell(1, 2);
    glCallList(l_a);

    glDeleteLists(l_e, 1); /* not even an empty list now */
    glNewList(l_d, GL_COMPILE);
    glCallList(l_e);
    glEndList();
    glNewList(l_e, GL_COMPILE);
    glColor3f(1.0f, 1.0f, 0.3f);
    glRectf(2.3f, 2.4f, 17.6f, 17.7f);
    glEndList();
    at_cell(2, 2);
    glCallList(l_d);
    glNewList(l_e, GL_COMPILE);
    glColor3f(0.2f, 1.0f, 1.0f);
    glRectf(5.3f, 6.4f, 14.6f, 13.7f);
    glEndList();
    at_cell(3, 2);
    glCallList(l_d);

    glNewList(l_v, GL_COMPILE);
    glColor3f(1.0f, 0.3f, 1.0f);
    glVertex2f(2.3f, 2.2f);
    glColor3f(1.0f, 1.0f, 0.3f);
    glVertex2f(17.6f, 3.44f);
    glEndList();
    at_cell(4, 2);
    glBegin(GL_TRIANGLES);
    glCallList(l_v);
    glColor3f(0.2f, 1.0f, 1.0f);
    glVertex2f(8.2f, 17.7f);
    glEnd();
    log_error("glCallList inside glBegin/glEnd");

    {
        static GLfloat pos[8] = {2.3f, 2.2f, 17.6f, 3.44f, 3.2f, 17.7f, 16.6f, 16.1f};
        static GLfloat col[12] = {1, 0.2f, 0.2f, 0.2f, 1, 0.2f, 0.2f, 0.3f, 1, 1, 1, 0.3f};
        static GLubyte idx[3] = {0, 1, 2};
        int k;
        glVertexPointer(2, GL_FLOAT, 0, pos);
        glColorPointer(3, GL_FLOAT, 0, col);
        glNewList(l_arr, GL_COMPILE);
        glEnableClientState(GL_VERTEX_ARRAY); /* executed now, not compiled */
        glEnableClientState(GL_COLOR_ARRAY);
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
        glEndList();
        log_printf("client state set while compiling: vertex %d colour %d\n", glIsEnabled(GL_VERTEX_ARRAY),
                   glIsEnabled(GL_COLOR_ARRAY));
        for (k = 0; k < 4; k++) {
            pos[2 * k] += 20.0f;        /* moved into the next cell */
            col[3 * k] = 0.2f;
            col[3 * k + 1] = 0.2f + 0.2f * k;
            col[3 * k + 2] = 0.2f;
        }
        glDisableClientState(GL_VERTEX_ARRAY);
        glDisableClientState(GL_COLOR_ARRAY);
        at_cell(5, 2);
        glCallList(l_arr); /* the old data, arrays disabled now */
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4); /* the new data in cell 6 */
        for (k = 0; k < 4; k++)
            pos[2 * k] += 20.0f;   /* now in cell 7 */
        glNewList(l_elt, GL_COMPILE);
        glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, idx);
        glEndList();
        idx[0] = 3;
        pos[6] = 1000.0f;
        glDisableClientState(GL_VERTEX_ARRAY);
        glDisableClientState(GL_COLOR_ARRAY);
        glCallList(l_elt);
        log_error("arrays in lists");
    }

    /* row 3 */
    glNewList(l_rec, GL_COMPILE);
    glColor3f(1.0f, 0.6f, 0.2f);
    glRectf(2.3f, 2.4f, 17.6f, 17.7f);
    glCallList(l_rec);
    glEndList();
    at_cell(0, 3);
    glCallList(l_rec);
    log_error("a list calling itself");

    glNewList(l_err, GL_COMPILE);
    glDepthFunc(GL_ZERO);
    glColor3f(0.3f, 1.0f, 0.3f);
    glRectf(2.3f, 2.4f, 17.6f, 17.7f);
    glEndList();
    log_error("glDepthFunc(GL_ZERO) compiled, at glEndList");
    at_cell(1, 3);
    glCallList(l_err);
    log_error("glDepthFunc(GL_ZERO) compiled, at glCallList");
    log_printf("GL_DEPTH_FUNC still GL_LESS: %s\n", geti(GL_DEPTH_FUNC) == GL_LESS ? "yes" : "no");
    glNewList(l_tmp, GL_COMPILE_AND_EXECUTE);
    glDepthFunc(GL_ZERO);
    glEndList();
    log_error("glDepthFunc(GL_ZERO) with GL_COMPILE_AND_EXECUTE");
    glCallList(l_tmp);
    log_error("and when that list is called");

    font_lists();
    {
        static GLubyte names[3] = {0, 1, 2};
        glNewList(l_cls, GL_COMPILE);
        glCallLists(3, GL_UNSIGNED_BYTE, names);
        glEndList();
        names[0] = 7;
        names[1] = 7;
        glListBase(FONT + 3);
        at_cell(2, 3);
        glTranslatef(0.0f, 8.0f, 0.0f);
        glCallList(l_cls); /* lists FONT+3, +4, +5 */
        glListBase(0);
    }

    glNewList(l_del, GL_COMPILE);
    glColor3f(1, 1, 1);
    glRectf(2.3f, 2.4f, 17.6f, 17.7f);
    glEndList();
    glDeleteLists(l_del, 1);
    yes("glIsList after glDeleteLists is false", !glIsList(l_del));
    at_cell(3, 3);
    glCallList(l_del);
    log_error("calling a deleted list");

    /* commands executed immediately while compiling */
    glNewList(l_tmp, GL_COMPILE);
    glDeleteLists(l_never, 1);
    n = (GLint)glGenLists(1);
    glEndList();
    yes("glDeleteLists while compiling is executed at once", !glIsList(l_never));
    yes("glGenLists while compiling is executed at once", n != 0 && glIsList((GLuint)n));
    glCallList(l_tmp);
    log_error("lists");

    call_lists_types();

    log_printf("== errors\n");
    glNewList(l_tmp, GL_COMPILE);
    glNewList(l_tmp + 1, GL_COMPILE);
    log_error("glNewList while compiling");
    log_printf("still compiling the first list: %s\n", geti(GL_LIST_INDEX) == (GLint)l_tmp ? "yes" : "no");
    glEndList();
    log_error("glEndList");
    glEndList();
    log_error("glEndList without glNewList");
    glNewList(0, GL_COMPILE);
    log_error("glNewList(0)");
    glNewList(l_tmp, GL_COMPILE + 2);
    log_error("glNewList bad mode");
    log_printf("GL_LIST_INDEX after the errors: %d\n", geti(GL_LIST_INDEX));
    glBegin(GL_POINTS);
    glNewList(l_tmp, GL_COMPILE);
    glEnd();
    log_error("glNewList inside glBegin/glEnd");
    glBegin(GL_POINTS);
    glEnd();
    glDeleteLists(l_tmp, -1);
    log_error("glDeleteLists range -1");
    glDeleteLists(l_tmp, 0);
    log_error("glDeleteLists range 0");
    glCallLists(-1, GL_UNSIGNED_BYTE, "a");
    log_error("glCallLists n -1");
    glCallLists(1, GL_DOUBLE, "abcdefgh");
    log_error("glCallLists type GL_DOUBLE");
    glCallLists(0, GL_UNSIGNED_BYTE, NULL);
    log_error("glCallLists n 0");
    glDeleteLists(base, 30);
    yes("glDeleteLists of the whole range", !glIsList(base) && !glIsList(base + 29));
    log_error("error");
    finish_frame();
    return test_finish();
}
