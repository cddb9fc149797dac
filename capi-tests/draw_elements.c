/* glDrawElements, glDrawRangeElements and glArrayElement. 15 cells of 32 x 32
 * (bottom row first, left to right), all drawing from the same 4 x 4 grid of
 * vertices (indices 0..15, row by row from the bottom) with colours affine in
 * position:
 *  0 GL_TRIANGLES, GL_UNSIGNED_BYTE, repeated indices, a degenerate triangle
 *  1 GL_TRIANGLE_STRIP, GL_UNSIGNED_SHORT
 *  2 GL_QUADS, GL_UNSIGNED_INT (an incomplete trailing quad)
 *  3 GL_LINE_LOOP (UNSIGNED_BYTE) and GL_LINES (UNSIGNED_SHORT)
 *  4 GL_POLYGON, GL_UNSIGNED_SHORT (an octagon)
 *  5 GL_TRIANGLE_FAN, GL_UNSIGNED_INT
 *  6 GL_POINTS of size 3, GL_UNSIGNED_BYTE, and GL_LINE_STRIP, GL_UNSIGNED_INT
 *  7 GL_QUAD_STRIP, GL_UNSIGNED_INT
 *  8 glDrawRangeElements, GL_TRIANGLES with UNSIGNED_SHORT and GL_POINTS with
 *    UNSIGNED_BYTE (start == end)
 *  9 flat shading, one solid colour per vertex: each triangle takes the
 *    colour of its last index
 * 10 the colour array disabled: the current colour
 * 11 glArrayElement inside glBegin/glEnd mixed with glVertex: a glVertex after
 *    glArrayElement takes the array colour (the current colour it set), one
 *    after glColor that colour
 * 12-14 large indices into a 70,001-vertex array (all other vertices far
 *    outside the window): GL_UNSIGNED_BYTE 253..255, GL_UNSIGNED_SHORT up to
 *    65535, GL_UNSIGNED_INT above 65535
 * The log: the errors of bad modes, types, counts, ranges, calls inside
 * glBegin/glEnd. */
#include "common.h"

static GLfloat g_pos[32], g_col[48], g_solid[48];

static void cell(int i)
{
    glLoadIdentity();
    glTranslatef((float)((i % 5) * 32), (float)((i / 5) * 32), 0.0f);
}

static void use_grid(void)
{
    glVertexPointer(2, GL_FLOAT, 0, g_pos);
    glColorPointer(3, GL_FLOAT, 0, g_col);
}

int main(int argc, char **argv)
{
    static const float xs[4] = {1.3f, 9.7f, 19.1f, 28.6f};
    static const float ys[4] = {1.4f, 10.2f, 18.9f, 28.3f};
    static const GLubyte tri_ub[18] = {0, 1, 5, 5, 4, 0, 10, 11, 15, 2, 3, 7, 0, 1, 5, 6, 6, 9};
    static const GLushort strip_us[8] = {12, 8, 13, 9, 14, 10, 15, 11};
    static const GLuint quads_ui[14] = {0, 1, 5, 4, 2, 3, 7, 6, 9, 10, 14, 13, 3, 7};
    static const GLubyte loop_ub[4] = {0, 3, 15, 12};
    static const GLushort lines_us[4] = {5, 10, 6, 9};
    static const GLushort poly_us[8] = {1, 2, 7, 11, 14, 13, 8, 4};
    static const GLuint fan_ui[10] = {5, 0, 1, 2, 6, 10, 9, 8, 4, 0};
    static const GLubyte points_ub[6] = {0, 5, 10, 15, 3, 12};
    static const GLuint lstrip_ui[4] = {4, 9, 6, 11};
    static const GLuint qstrip_ui[8] = {0, 4, 1, 5, 2, 6, 3, 7};
    static const GLushort range_us[6] = {4, 5, 9, 6, 7, 11};
    static const GLubyte range_ub[1] = {14};
    static const GLubyte flat_ub[9] = {0, 1, 5, 5, 6, 2, 10, 9, 14};
    static const GLubyte big_ub[3] = {253, 254, 255};
    static const GLushort big_us[6] = {300, 65535, 1000, 1000, 65535, 40000};
    static const GLuint big_ui[6] = {65536, 70000, 66000, 66000, 70000, 69999};
    GLfloat *big;
    int i, j;
    test_init(argc, argv, 160, 96);
    ortho_pixels();
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    for (j = 0; j < 4; j++) {
        for (i = 0; i < 4; i++) {
            int k = j * 4 + i;
            float x = xs[i], y = ys[j];
            g_pos[2 * k] = x;
            g_pos[2 * k + 1] = y;
            g_col[3 * k] = 0.1f + 0.8f * x / 30.0f;
            g_col[3 * k + 1] = 0.9f - 0.8f * y / 30.0f;
            g_col[3 * k + 2] = 0.3f + 0.35f * (x + y) / 30.0f;
            g_solid[3 * k] = (k & 1) ? 1.0f : 0.2f;
            g_solid[3 * k + 1] = (k & 2) ? 1.0f : 0.2f;
            g_solid[3 * k + 2] = (k & 4) ? 1.0f : (k & 8) ? 0.6f : 0.2f;
        }
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    use_grid();

    cell(0);
    glDrawElements(GL_TRIANGLES, 18, GL_UNSIGNED_BYTE, tri_ub);
    cell(1);
    glDrawElements(GL_TRIANGLE_STRIP, 8, GL_UNSIGNED_SHORT, strip_us);
    cell(2);
    glDrawElements(GL_QUADS, 14, GL_UNSIGNED_INT, quads_ui);
    cell(3);
    glDrawElements(GL_LINE_LOOP, 4, GL_UNSIGNED_BYTE, loop_ub);
    glDrawElements(GL_LINES, 4, GL_UNSIGNED_SHORT, lines_us);
    cell(4);
    glDrawElements(GL_POLYGON, 8, GL_UNSIGNED_SHORT, poly_us);
    cell(5);
    glDrawElements(GL_TRIANGLE_FAN, 10, GL_UNSIGNED_INT, fan_ui);
    cell(6);
    glPointSize(3.0f);
    glDrawElements(GL_POINTS, 6, GL_UNSIGNED_BYTE, points_ub);
    glPointSize(1.0f);
    glDrawElements(GL_LINE_STRIP, 4, GL_UNSIGNED_INT, lstrip_ui);
    cell(7);
    glDrawElements(GL_QUAD_STRIP, 8, GL_UNSIGNED_INT, qstrip_ui);
    cell(8);
    glDrawRangeElements(GL_TRIANGLES, 4, 11, 6, GL_UNSIGNED_SHORT, range_us);
    glPointSize(4.0f);
    glDrawRangeElements(GL_POINTS, 14, 14, 1, GL_UNSIGNED_BYTE, range_ub);
    glPointSize(1.0f);
    log_error("glDrawRangeElements");
    cell(9);
    glShadeModel(GL_FLAT);
    glColorPointer(3, GL_FLOAT, 0, g_solid);
    glDrawElements(GL_TRIANGLES, 9, GL_UNSIGNED_BYTE, flat_ub);
    glShadeModel(GL_SMOOTH);
    cell(10);
    glDisableClientState(GL_COLOR_ARRAY);
    glColor3f(0.9f, 0.6f, 0.2f);
    glDrawElements(GL_TRIANGLE_STRIP, 8, GL_UNSIGNED_SHORT, strip_us);
    glEnableClientState(GL_COLOR_ARRAY);
    cell(11);
    glBegin(GL_TRIANGLES);
    glArrayElement(0);
    glArrayElement(1);
    glVertex2f(5.2f, 20.3f);  /* colour of element 1 */
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex2f(14.2f, 28.1f); /* white */
    glArrayElement(11);
    glVertex2f(29.3f, 29.6f); /* colour of element 11 */
    glEnd();
    glBegin(GL_LINES);
    glArrayElement(3);
    glVertex2f(21.3f, 3.2f);
    glEnd();
    log_error("glArrayElement with glVertex");
    glColorPointer(3, GL_FLOAT, 0, g_col);

    /* large indices */
    big = (GLfloat *)malloc(70001 * 2 * sizeof(GLfloat));
    if (!big)
        die("out of memory");
    for (i = 0; i < 70001; i++) {
        big[2 * i] = -5000.0f;
        big[2 * i + 1] = -5000.0f;
    }
    glDisableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, big);
#define PUT(k, x, y) (big[2 * (k)] = (x), big[2 * (k) + 1] = (y))
    PUT(253, 2.3f, 3.1f); PUT(254, 29.2f, 6.3f); PUT(255, 12.6f, 28.9f);
    cell(12);
    glColor3f(1.0f, 0.3f, 0.3f);
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, big_ub);
    PUT(300, 2.3f, 3.1f); PUT(65535, 29.2f, 3.3f); PUT(1000, 2.6f, 28.9f); PUT(40000, 27.4f, 27.7f);
    cell(13);
    glColor3f(0.3f, 1.0f, 0.3f);
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, big_us);
    PUT(65536, 4.3f, 2.1f); PUT(70000, 28.2f, 10.3f); PUT(66000, 2.6f, 20.9f); PUT(69999, 20.4f, 29.7f);
    cell(14);
    glColor3f(0.3f, 0.3f, 1.0f);
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_INT, big_ui);
#undef PUT
    log_error("large indices");

    log_printf("== errors\n");
    glLoadIdentity();
    glTranslatef(-100.0f, -100.0f, 0.0f); /* nothing drawn by mistake shows */
    use_grid();
    glDrawElements(GL_TRIANGLES, 0, GL_UNSIGNED_BYTE, tri_ub);
    log_error("glDrawElements count 0");
    glDrawElements(GL_TRIANGLES, -3, GL_UNSIGNED_BYTE, tri_ub);
    log_error("glDrawElements count -3");
    glDrawElements(GL_FLOAT, 3, GL_UNSIGNED_BYTE, tri_ub);
    log_error("glDrawElements mode GL_FLOAT");
    glDrawElements(GL_TRIANGLES, 3, GL_BYTE, tri_ub);
    log_error("glDrawElements type GL_BYTE");
    glDrawElements(GL_TRIANGLES, 3, GL_FLOAT, tri_ub);
    log_error("glDrawElements type GL_FLOAT");
    glDrawElements(GL_TRIANGLES, 3, GL_SHORT, tri_ub);
    log_error("glDrawElements type GL_SHORT");
    glDrawRangeElements(GL_TRIANGLES, 5, 4, 3, GL_UNSIGNED_SHORT, range_us);
    log_error("glDrawRangeElements end < start");
    glDrawRangeElements(GL_TRIANGLES, 4, 11, -1, GL_UNSIGNED_SHORT, range_us);
    log_error("glDrawRangeElements count -1");
    glDrawRangeElements(GL_TRIANGLES, 4, 11, 3, GL_INT, range_us);
    log_error("glDrawRangeElements type GL_INT");
    glDrawRangeElements(GL_FLOAT, 4, 11, 3, GL_UNSIGNED_SHORT, range_us);
    log_error("glDrawRangeElements mode GL_FLOAT");
    glDrawRangeElements(GL_TRIANGLES, 4, 4, 0, GL_UNSIGNED_SHORT, range_us);
    log_error("glDrawRangeElements count 0");
    glBegin(GL_TRIANGLES);
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, tri_ub);
    glEnd();
    log_error("glDrawElements inside glBegin/glEnd");
    glBegin(GL_TRIANGLES);
    glDrawRangeElements(GL_TRIANGLES, 4, 11, 3, GL_UNSIGNED_SHORT, range_us);
    glEnd();
    log_error("glDrawRangeElements inside glBegin/glEnd");
    log_error("error");
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    finish_frame();
    free(big);
    return test_finish();
}
