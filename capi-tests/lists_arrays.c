/* Display lists and vertex arrays together, and commands made of other
 * commands: a compiled glDrawArrays/glDrawElements takes the attributes of
 * disabled arrays from the current values when the list executes (also a
 * glColor compiled before it in the same list); glCallLists and glRect
 * compiled with GL_COMPILE_AND_EXECUTE are recorded once; glCallLists reads
 * GL_LIST_BASE once; value errors of array draws compiled into a list are
 * raised when it executes; a draw of 0 vertices reads no array. */
#include "common.h"

static const GLfloat tri[] = {0.1f, 0.1f, 0.9f, 0.1f, 0.5f, 0.9f};
static const GLubyte idx3[] = {0, 1, 2};

static void cell(int i, int j)
{
    glLoadIdentity();
    glTranslatef(4.0f + 20.0f * (float)i, 4.0f + 20.0f * (float)j, 0.0f);
    glScalef(16.0f, 16.0f, 1.0f);
}

int main(int argc, char **argv)
{
    GLfloat m[16];
    GLuint base;
    static GLubyte names2[2];
    test_init(argc, argv, 128, 64);
    ortho_pixels();
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    base = glGenLists(10);

    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, tri);

    /* 1: colour compiled before the draw, in the same list */
    glColor3f(0, 0, 1);
    glNewList(base, GL_COMPILE);
    glColor3f(1, 0, 0);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glEndList();
    cell(0, 0);
    glCallList(base);
    /* 2: colour set after compiling, before calling */
    glNewList(base + 1, GL_COMPILE);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glEndList();
    glColor3f(0, 1, 0);
    cell(1, 0);
    glCallList(base + 1);
    glColor3f(1, 1, 0);
    cell(2, 0);
    glCallList(base + 1);
    /* 3: the same with glDrawElements */
    glNewList(base + 2, GL_COMPILE);
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, idx3);
    glEndList();
    glColor3f(0, 1, 1);
    cell(3, 0);
    glCallList(base + 2);

    /* 4: glCallLists under GL_COMPILE_AND_EXECUTE runs each list once */
    glNewList(base + 3, GL_COMPILE);
    glTranslatef(1.0f, 0.0f, 0.0f);
    glEndList();
    names2[0] = 3;
    glListBase(base);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glNewList(base + 4, GL_COMPILE_AND_EXECUTE);
    glCallLists(1, GL_UNSIGNED_BYTE, names2);
    glEndList();
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    log_printf("translate after compile-and-execute glCallLists: %.1f\n", m[12]);
    glLoadIdentity();
    glCallList(base + 4);
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    log_printf("translate after calling that list: %.1f\n", m[12]);
    glListBase(0);

    /* 5: the list base is read once per glCallLists */
    glNewList(base + 5, GL_COMPILE);
    glListBase(100);
    glEndList();
    glNewList(base + 6, GL_COMPILE);
    glTranslatef(1.0f, 0.0f, 0.0f);
    glEndList();
    glListBase(base);
    names2[0] = 5;
    names2[1] = 6;
    glLoadIdentity();
    glCallLists(2, GL_UNSIGNED_BYTE, names2);
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    log_printf("translate after glCallLists changing the base: %.1f\n", m[12]);
    glListBase(0);

    /* 6: a glRect compiled and executed draws, and the list draws it again */
    glColor3f(1, 0.5f, 0);
    cell(4, 0);
    glNewList(base + 7, GL_COMPILE_AND_EXECUTE);
    glRectf(0.1f, 0.1f, 0.6f, 0.6f);
    glEndList();
    glColor3f(0.5f, 0, 1);
    cell(5, 0);
    glCallList(base + 7);

    /* 7: value errors of compiled draws come at execution */
    glNewList(base + 8, GL_COMPILE);
    glDrawArrays(GL_TRIANGLES, 0, -1);
    log_error("glDrawArrays(count -1) while compiling");
    glDrawElements(GL_TRIANGLES, -1, GL_UNSIGNED_BYTE, idx3);
    log_error("glDrawElements(count -1) while compiling");
    glEndList();
    glCallList(base + 8);
    log_error("calling the list");

    /* 8: nothing is read for 0 vertices, so a NULL colour array is fine */
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(4, GL_FLOAT, 0, NULL);
    glDrawArrays(GL_TRIANGLES, 0, 0);
    log_error("glDrawArrays of 0 vertices with a NULL colour array");
    glDisableClientState(GL_COLOR_ARRAY);

    /* 9: arrays drawn from element `first` on */
    glColor3f(1, 1, 1);
    cell(0, 2);
    {
        static const GLfloat more[] = {9, 9, 9, 9, 0.1f, 0.1f, 0.9f, 0.1f, 0.5f, 0.9f};
        glVertexPointer(2, GL_FLOAT, 0, more);
        glDrawArrays(GL_TRIANGLES, 2, 3);
    }
    glDisableClientState(GL_VERTEX_ARRAY);
    log_error("end");
    finish_frame();
    return test_finish();
}
