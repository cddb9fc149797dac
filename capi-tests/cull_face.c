/* glCullFace / glFrontFace: a CCW and a CW triangle drawn under each of
 * culling off, GL_BACK, GL_FRONT, GL_FRONT_AND_BACK (points and lines are
 * never culled), with glFrontFace(GL_CCW) on the bottom row and GL_CW on the
 * top. */
#include "common.h"

static void pair(void)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);              /* CCW in window space */
    glVertex2f(1.3f, 2.2f); glVertex2f(13.6f, 3.1f); glVertex2f(4.1f, 26.7f);
    glColor3f(0, 1, 0);              /* CW */
    glVertex2f(15.3f, 3.4f); glVertex2f(12.6f, 28.9f); glVertex2f(22.7f, 27.2f);
    glEnd();
    glColor3f(1, 1, 1);
    glBegin(GL_LINES);
    glVertex2f(2.3f, 29.6f); glVertex2f(13.7f, 30.4f);
    glEnd();
}

int main(int argc, char **argv)
{
    int row, col;
    static const GLenum faces[3] = {GL_BACK, GL_FRONT, GL_FRONT_AND_BACK};
    test_init(argc, argv, 96, 64);
    ortho_pixels();
    glClearColor(0.2f, 0.2f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    for (row = 0; row < 2; row++) {
        glFrontFace(row == 0 ? GL_CCW : GL_CW);
        for (col = 0; col < 4; col++) {
            glLoadIdentity();
            glTranslatef(col * 24.0f, row * 32.0f, 0.0f);
            if (col == 0) {
                glDisable(GL_CULL_FACE);
            } else {
                glEnable(GL_CULL_FACE);
                glCullFace(faces[col - 1]);
            }
            pair();
        }
    }
    /* A mirrored modelview flips the window-space winding. */
    glDisable(GL_CULL_FACE);
    {
        GLint v = 0;
        glGetIntegerv(GL_CULL_FACE_MODE, &v);
        log_printf("cull face mode is GL_FRONT_AND_BACK: %s\n", v == GL_FRONT_AND_BACK ? "yes" : "no");
        glGetIntegerv(GL_FRONT_FACE, &v);
        log_printf("front face is GL_CW: %s\n", v == GL_CW ? "yes" : "no");
    }
    glCullFace(GL_LEFT);
    log_error("glCullFace(GL_LEFT)");
    glFrontFace(GL_FRONT);
    log_error("glFrontFace(GL_FRONT)");
    finish_frame();
    return test_finish();
}
