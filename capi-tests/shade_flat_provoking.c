/* glShadeModel(GL_FLAT): every primitive takes the colour of its provoking
 * vertex: the last vertex of each line / triangle / quad (for line loops the
 * closing segment's last vertex is vertex 0), and the FIRST vertex of a
 * polygon. One panel per primitive type, every vertex a different colour. */
#include "common.h"

static const float pal[8][3] = {
    {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}, {1, 0.25f, 0}};

static void v(int i, float x, float y)
{
    glColor3fv(pal[i % 8]);
    glVertex2f(x, y);
}

static void panel(int i)
{
    glLoadIdentity();
    glTranslatef((i % 3) * 32.0f, (i / 3) * 32.0f, 0.0f);
}

int main(int argc, char **argv)
{
    test_init(argc, argv, 96, 96);
    ortho_pixels();
    glClearColor(0.2f, 0.2f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_FLAT);
    glLineWidth(3.0f);

    panel(0);
    glBegin(GL_LINES);
    v(0, 3.3f, 4.1f); v(1, 28.7f, 9.2f);
    v(2, 4.2f, 20.3f); v(3, 27.9f, 27.1f);
    glEnd();

    panel(1);
    glBegin(GL_LINE_STRIP);
    v(0, 3.3f, 4.1f); v(1, 28.7f, 6.2f); v(2, 5.2f, 16.3f); v(3, 27.9f, 27.1f);
    glEnd();

    panel(2);
    glBegin(GL_LINE_LOOP);
    v(0, 4.3f, 4.1f); v(1, 27.7f, 5.2f); v(2, 15.2f, 27.3f);
    glEnd();

    glLineWidth(1.0f);
    panel(3);
    glBegin(GL_TRIANGLES);
    v(0, 2.3f, 2.1f); v(1, 29.7f, 3.2f); v(2, 3.2f, 14.3f);
    v(3, 28.3f, 16.1f); v(4, 29.7f, 29.2f); v(5, 4.2f, 28.3f);
    glEnd();

    panel(4);
    glBegin(GL_TRIANGLE_STRIP);
    v(0, 2.3f, 3.1f); v(1, 3.7f, 28.2f); v(2, 11.2f, 4.3f);
    v(3, 16.3f, 27.1f); v(4, 23.7f, 2.2f); v(5, 29.2f, 28.3f);
    glEnd();

    panel(5);
    glBegin(GL_TRIANGLE_FAN);
    v(0, 3.3f, 3.1f); v(1, 29.7f, 4.2f); v(2, 28.2f, 17.3f);
    v(3, 21.3f, 28.1f); v(4, 4.7f, 29.2f);
    glEnd();

    panel(6);
    glBegin(GL_QUADS);
    v(0, 2.3f, 2.1f); v(1, 29.7f, 3.2f); v(2, 28.2f, 13.3f); v(3, 3.2f, 12.4f);
    v(4, 2.3f, 16.1f); v(5, 29.7f, 17.2f); v(6, 28.2f, 29.3f); v(7, 3.2f, 28.4f);
    glEnd();

    panel(7);
    glBegin(GL_QUAD_STRIP);
    v(0, 2.3f, 3.1f); v(1, 3.7f, 28.2f); v(2, 11.2f, 4.3f); v(3, 12.3f, 27.1f);
    v(4, 20.7f, 2.2f); v(5, 19.2f, 28.3f); v(6, 29.3f, 5.1f); v(7, 28.7f, 26.2f);
    glEnd();

    panel(8);
    glBegin(GL_POLYGON);
    v(0, 15.3f, 2.1f); v(1, 29.7f, 11.2f); v(2, 23.2f, 29.3f);
    v(3, 7.3f, 28.1f); v(4, 2.7f, 12.2f);
    glEnd();

    log_error("after flat primitives");
    finish_frame();
    return test_finish();
}
