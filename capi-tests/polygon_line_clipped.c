/* Polygon mode GL_LINE and GL_POINT on clipped polygons: an edge created by
 * a user clip plane is drawn as part of the outline (as Mesa does), an edge
 * created by the view volume is not (the viewport is smaller than the
 * window, so such an edge would be visible). */
#include "common.h"

int main(int argc, char **argv)
{
    GLdouble plane[4] = {0.0, -1.0, 0.0, 32.5}; /* keep y <= 32.5 */
    test_init(argc, argv, 96, 64);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    /* Left: user plane, lines then points. */
    glViewport(0, 0, 96, 64);
    ortho_pixels();
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glClipPlane(GL_CLIP_PLANE0, plane);
    glEnable(GL_CLIP_PLANE0);
    glColor3f(1, 1, 1);
    glBegin(GL_TRIANGLES);
    glVertex2f(4.3f, 8.2f); glVertex2f(40.6f, 8.7f); glVertex2f(22.4f, 56.3f);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glPointSize(3.0f);
    glColor3f(1, 0, 1);
    glBegin(GL_TRIANGLES);
    glVertex2f(4.3f, 8.2f); glVertex2f(40.6f, 8.7f); glVertex2f(22.4f, 56.3f);
    glEnd();
    glDisable(GL_CLIP_PLANE0);

    /* Right: a viewport inside the window; the triangle pokes out of its
     * right side and top, and is clipped by the view volume there. */
    glViewport(52, 10, 32, 32);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 32, 0, 32, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glColor3f(0, 1, 0);
    glBegin(GL_TRIANGLES);
    glVertex2f(4.3f, 4.2f); glVertex2f(47.6f, 6.7f); glVertex2f(12.4f, 45.3f);
    glEnd();
    log_error("after clipped outlines");
    finish_frame();
    return test_finish();
}
