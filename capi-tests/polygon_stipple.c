/* glPolygonStipple (§3.5.2): the 32x32 pattern at window (x mod 32,
 * y mod 32) on filled polygons only (not on GL_LINE / GL_POINT polygons or
 * lines), the pattern under the unpack modes (LSB_FIRST, SKIP_PIXELS and
 * SKIP_ROWS, ROW_LENGTH, ALIGNMENT), glGetPolygonStipple under the pack
 * modes, GL_POLYGON_STIPPLE_BIT and lists (log). */
#include "common.h"

static void quad(float x0, float y0, float x1, float y1)
{
    glBegin(GL_QUADS);
    glVertex2f(x0, y0); glVertex2f(x1, y0); glVertex2f(x1, y1); glVertex2f(x0, y1);
    glEnd();
}

int main(int argc, char **argv)
{
    static GLubyte pat[32 * 4], big[64 * 8 + 16], out[64 * 8 + 16];
    GLuint list;
    int i, y;
    test_init(argc, argv, 96, 96);
    /* A pattern that tells rows, columns and bit order apart. */
    for (y = 0; y < 32; y++)
        for (i = 0; i < 4; i++)
            pat[y * 4 + i] = (GLubyte)((y < 16 ? 0xc3 : 0x3c) ^ (i == 0 ? 0x80 : 0) ^ (y % 5 == 0 ? 0xff : 0) ^ (i * 0x11));
    glGetPolygonStipple(out);
    log_printf("initial all ones: %d\n", out[0] == 0xff && out[127] == 0xff);
    glPolygonStipple(pat);
    glGetPolygonStipple(out);
    log_printf("round trip: %d\n", memcmp(out, pat, 128) == 0);
    /* Pack with LSB_FIRST and a skip. */
    memset(out, 0xaa, sizeof out);
    glPixelStorei(GL_PACK_LSB_FIRST, GL_TRUE);
    glPixelStorei(GL_PACK_SKIP_ROWS, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 8);
    glGetPolygonStipple(out);
    log_printf("packed lsb: %02x %02x %02x %02x | %02x %02x\n", out[0], out[8], out[9], out[10], out[12], out[16]);
    glPixelStorei(GL_PACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPushAttrib(GL_POLYGON_STIPPLE_BIT);
    memset(big, 0, sizeof big);
    glPolygonStipple(big);
    glPopAttrib();
    glGetPolygonStipple(out);
    log_printf("popped: %d\n", memcmp(out, pat, 128) == 0);
    log_error("state");

    ortho_pixels();
    glClearColor(0.05f, 0.05f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_POLYGON_STIPPLE);
    glColor3f(1, 0.8f, 0.2f);
    quad(2.3f, 50.4f, 45.7f, 93.6f);
    /* A triangle crossing the pattern's period. */
    glColor3f(0.3f, 1, 0.5f);
    glBegin(GL_TRIANGLES);
    glVertex2f(50.3f, 50.4f); glVertex2f(93.7f, 60.2f); glVertex2f(60.4f, 93.1f);
    glEnd();
    /* Unpack modes: the same pattern inside a 64-pixel-wide bitmap at
     * (skip 5 pixels, skip 2 rows), LSB first, alignment 8. */
    memset(big, 0, sizeof big);
    for (y = 0; y < 32; y++)
        for (i = 0; i < 32; i++) {
            int on = (pat[y * 4 + i / 8] >> (7 - i % 8)) & 1;
            int b = 5 + i;
            if (on)
                big[(y + 2) * 8 + b / 8] |= (GLubyte)(1 << (b % 8));
        }
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 64);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 5);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glPolygonStipple(big);
    glEndList();
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    memset(big, 0, sizeof big);
    glPolygonStipple(big);
    glCallList(list);
    glGetPolygonStipple(out);
    log_printf("unpacked from list: %d\n", memcmp(out, pat, 128) == 0);
    glColor3f(1, 0.3f, 0.9f);
    quad(2.3f, 2.4f, 45.7f, 45.6f);
    /* Outlines, points and lines are not stippled. */
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glColor3f(1, 1, 1);
    quad(52.3f, 4.4f, 90.7f, 42.6f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glPointSize(3.0f);
    quad(58.3f, 10.4f, 84.7f, 36.6f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glBegin(GL_LINES);
    glVertex2f(52.3f, 23.4f); glVertex2f(90.7f, 24.1f);
    glEnd();
    glDisable(GL_POLYGON_STIPPLE);
    glColor3f(0.5f, 0.5f, 0.5f);
    quad(66.3f, 18.4f, 76.7f, 28.6f);
    finish_frame();
    return test_finish();
}
