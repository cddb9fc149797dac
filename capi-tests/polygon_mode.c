/* glPolygonMode: GL_FILL, GL_LINE and GL_POINT, and different modes for
 * front and back faces (front = CCW). Each panel draws one CCW and one CW
 * triangle plus a quad. */
#include "common.h"

static void panel(float ox, float oy)
{
    glLoadIdentity();
    glTranslatef(ox, oy, 0.0f);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(2.3f, 2.2f);      /* CCW */
    glColor3f(0, 1, 0); glVertex2f(27.6f, 3.1f);
    glColor3f(0, 0, 1); glVertex2f(4.1f, 14.7f);
    glColor3f(1, 1, 0); glVertex2f(29.3f, 5.4f);     /* CW */
    glColor3f(0, 1, 1); glVertex2f(8.6f, 16.9f);
    glColor3f(1, 0, 1); glVertex2f(28.7f, 17.2f);
    glEnd();
    glColor3f(1, 1, 1);
    glBegin(GL_QUADS);                                /* CCW */
    glVertex2f(5.3f, 20.4f); glVertex2f(26.7f, 19.6f);
    glVertex2f(25.4f, 29.3f); glVertex2f(6.2f, 28.7f);
    glEnd();
}

int main(int argc, char **argv)
{
    GLint modes[2];
    test_init(argc, argv, 64, 64);
    ortho_pixels();
    glClearColor(0.0f, 0.0f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    panel(0.0f, 0.0f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glPointSize(2.0f);
    panel(32.0f, 0.0f);
    glPointSize(1.0f);
    glPolygonMode(GL_FRONT, GL_FILL);
    glPolygonMode(GL_BACK, GL_LINE);
    panel(0.0f, 32.0f);
    glPolygonMode(GL_FRONT, GL_LINE);
    glPolygonMode(GL_BACK, GL_FILL);
    panel(32.0f, 32.0f);

    glGetIntegerv(GL_POLYGON_MODE, modes);
    log_printf("polygon mode front is GL_LINE: %s, back is GL_FILL: %s\n",
               modes[0] == GL_LINE ? "yes" : "no", modes[1] == GL_FILL ? "yes" : "no");
    glPolygonMode(GL_FRONT, GL_TRIANGLES);
    log_error("bad mode");
    log_error("then");
    finish_frame();
    return test_finish();
}
