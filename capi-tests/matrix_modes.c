/* glMatrixMode with the modelview, projection and texture stacks: each
 * stack is separate, operations go to the current one, and glGet returns
 * the current mode, the stack depths and the matrices. Log only. */
#include "common.h"

static void log_state(const char *label)
{
    GLint mode = 0, mv = 0, pr = 0, tx = 0;
    GLfloat m[16];
    glGetIntegerv(GL_MATRIX_MODE, &mode);
    glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &mv);
    glGetIntegerv(GL_PROJECTION_STACK_DEPTH, &pr);
    glGetIntegerv(GL_TEXTURE_STACK_DEPTH, &tx);
    log_printf("== %s: mode %s, depths modelview %d projection %d texture %d\n", label,
               mode == GL_MODELVIEW ? "GL_MODELVIEW"
               : mode == GL_PROJECTION ? "GL_PROJECTION"
               : mode == GL_TEXTURE ? "GL_TEXTURE" : "other",
               mv, pr, tx);
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    log_matrix("modelview", m);
    glGetFloatv(GL_PROJECTION_MATRIX, m);
    log_matrix("projection", m);
    glGetFloatv(GL_TEXTURE_MATRIX, m);
    log_matrix("texture", m);
}

int main(int argc, char **argv)
{
    test_init(argc, argv, 16, 16);
    log_state("initial");

    glMatrixMode(GL_MODELVIEW);
    glTranslatef(1.0f, 2.0f, 3.0f);
    glMatrixMode(GL_PROJECTION);
    glOrtho(-2.0, 2.0, -1.0, 1.0, 1.0, 3.0);
    glMatrixMode(GL_TEXTURE);
    glScalef(2.0f, 4.0f, 0.5f);
    glTranslatef(0.25f, 0.5f, 0.0f);
    log_state("after one operation per stack");

    glPushMatrix();
    glRotatef(90.0f, 0.0f, 0.0f, 1.0f);
    log_state("texture pushed and rotated");
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 3.0);
    log_state("projection pushed, frustum loaded");
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glPushMatrix();
    glScalef(3.0f, 3.0f, 3.0f);
    log_state("modelview pushed twice and scaled");
    glPopMatrix();
    glPopMatrix();
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    log_state("all popped, texture reset");
    log_error("error");
    return test_finish();
}
