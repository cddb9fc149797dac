/* glGetError semantics (log only): invalid enums, invalid values,
 * commands inside glBegin/glEnd, glEnd without glBegin, stack overflow and
 * underflow on all three matrix stacks; the first error is sticky until
 * read (later errors are dropped), then GL_NO_ERROR; a failing command has
 * no effect. */
#include "common.h"

static int push_until_overflow(GLenum mode)
{
    int n = 0;
    glMatrixMode(mode);
    while (n < 100000) {
        glPushMatrix();
        if (glGetError() != GL_NO_ERROR)
            break;
        n++;
    }
    return n;
}

static void pop_all(GLenum mode, int n)
{
    int i;
    glMatrixMode(mode);
    for (i = 0; i < n; i++)
        glPopMatrix();
}

int main(int argc, char **argv)
{
    GLint v = 0, depth = 0;
    int n;
    test_init(argc, argv, 16, 16);
    log_error("initial");

    glEnable(GL_TRIANGLES);
    log_error("glEnable(GL_TRIANGLES)");
    glMatrixMode(0x1234);
    log_error("glMatrixMode(0x1234)");
    glGetIntegerv(GL_MATRIX_MODE, &v);
    log_printf("matrix mode still GL_MODELVIEW: %s\n", v == GL_MODELVIEW ? "yes" : "no");
    glBegin(0x7777);
    log_error("glBegin(0x7777)");
    glShadeModel(GL_LINE);
    log_error("glShadeModel(GL_LINE)");
    glGetIntegerv(0x0001, &v);
    log_error("glGetIntegerv(0x0001)");
    glDepthFunc(GL_ADD);
    log_error("glDepthFunc(GL_ADD)");
    {
        static const GLdouble eq[4] = {1, 0, 0, 0};
        glClipPlane(GL_CLIP_PLANE0 + 1000, eq);
    }
    log_error("glClipPlane(bad plane)");

    glViewport(0, 0, -4, 4);
    log_error("glViewport negative width");
    glScissor(0, 0, 4, -4);
    log_error("glScissor negative height");
    glPointSize(-1.0f);
    log_error("glPointSize(-1)");
    glLineWidth(0.0f);
    log_error("glLineWidth(0)");
    glClear(0x80000000u);
    log_error("glClear(bad bit)");

    glBegin(GL_TRIANGLES);
    glMatrixMode(GL_PROJECTION);
    glEnd();
    log_error("glMatrixMode inside glBegin/glEnd");
    glGetIntegerv(GL_MATRIX_MODE, &v);
    log_printf("matrix mode still GL_MODELVIEW: %s\n", v == GL_MODELVIEW ? "yes" : "no");
    glBegin(GL_LINES);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnd();
    log_error("glClear inside glBegin/glEnd");
    glBegin(GL_POINTS);
    glBegin(GL_POINTS);
    glEnd();
    log_error("glBegin inside glBegin/glEnd");
    glBegin(GL_POINTS);
    glPushMatrix();
    glEnd();
    log_error("glPushMatrix inside glBegin/glEnd");
    glBegin(GL_QUADS);
    glViewport(0, 0, 8, 8);
    glEnd();
    log_error("glViewport inside glBegin/glEnd");
    glEnd();
    log_error("glEnd without glBegin");
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex2f(0.1f, 0.1f);
    glVertex2f(0.7f, 0.2f);
    glVertex2f(0.3f, 0.8f);
    glEnd();
    log_error("glColor/glVertex inside glBegin/glEnd");

    n = push_until_overflow(GL_MODELVIEW);
    log_printf("modelview: at least 31 pushes before GL_STACK_OVERFLOW: %s\n", n >= 31 ? "yes" : "no");
    glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &depth);
    glGetIntegerv(GL_MAX_MODELVIEW_STACK_DEPTH, &v);
    log_printf("modelview: depth after overflow equals the maximum: %s\n", depth == v ? "yes" : "no");
    pop_all(GL_MODELVIEW, n);
    log_error("popping back");
    glPopMatrix();
    log_error("modelview pop at depth 1");
    glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &depth);
    log_printf("modelview depth: %d\n", depth);

    n = push_until_overflow(GL_PROJECTION);
    log_printf("projection: at least 1 push before GL_STACK_OVERFLOW: %s\n", n >= 1 ? "yes" : "no");
    pop_all(GL_PROJECTION, n);
    glPopMatrix();
    log_error("projection pop at depth 1");

    n = push_until_overflow(GL_TEXTURE);
    log_printf("texture: at least 1 push before GL_STACK_OVERFLOW: %s\n", n >= 1 ? "yes" : "no");
    pop_all(GL_TEXTURE, n);
    glPopMatrix();
    log_error("texture pop at depth 1");
    glMatrixMode(GL_MODELVIEW);

    /* Sticky: only the first error is kept until glGetError reads it. */
    glEnable(0x9999);        /* GL_INVALID_ENUM */
    glPointSize(-5.0f);      /* GL_INVALID_VALUE: dropped */
    glEnd();                 /* GL_INVALID_OPERATION: dropped */
    log_error("first of three errors");
    log_error("then");
    glPopMatrix();           /* GL_STACK_UNDERFLOW */
    glMatrixMode(0);         /* GL_INVALID_ENUM: dropped */
    log_error("first of two errors");
    log_error("then");
    log_error("and again");
    return test_finish();
}
