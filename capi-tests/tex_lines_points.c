/* Textured lines and points. A 1D texture of eight colour bands (NEAREST)
 * and a 2D texture of 8x8 distinct texels; GL_MODULATE with white. A
 * 192x128 image:
 *  left (64x64 bottom): twelve width-1 lines radiating from a centre, s from
 *    0 at the centre to 1 at the end: the eight bands along every line;
 *  left top: horizontal and vertical wide lines (widths 3 and 5; a column
 *    across the width gets the coordinate of the centre, the same for the
 *    spec's column rule and for lines drawn as rectangles when the line is
 *    axis-aligned) with the 1D texture, GL_NEAREST, and one with a gentle
 *    GL_LINEAR gradient;
 *  middle bottom: a GL_LINE_LOOP and a GL_LINE_STRIP in perspective with
 *    2D coordinates per vertex (perspective-correct along the lines), a 4x4
 *    version of the 2D texture (larger texels along 1-pixel lines);
 *  middle top: a textured triangle in glPolygonMode GL_LINE (its edges
 *    interpolate the triangle's coordinates);
 *  right bottom: an 8x8 grid of size-1 points each taking one texel of the
 *    2D texture (the texture reappears as dots);
 *  right top: size-4 points, each a constant texel colour (a point's
 *    fragments all use the vertex coordinate), some with the texture
 *    matrix moving their coordinates.
 * The log has the line width and point size state. */
#include "common.h"

#define PI_F 3.14159265f

int main(int argc, char **argv)
{
    GLuint tex[3];
    GLfloat fv[2];
    int i, j;
    test_init(argc, argv, 192, 128);
    ortho_pixels();
    glClearColor(0.05f, 0.05f, 0.08f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0f, 1.0f, 1.0f);
    glGenTextures(3, tex);
    {
        static const unsigned char bands[8][4] = {
            {230, 50, 40, 255}, {240, 150, 30, 255}, {230, 230, 40, 255}, {60, 210, 60, 255},
            {40, 200, 210, 255}, {50, 90, 240, 255}, {170, 60, 230, 255}, {240, 240, 240, 255}};
        glBindTexture(GL_TEXTURE_1D, tex[0]);
        glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, bands);
        glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    }
    {
        unsigned char px[8 * 8 * 4];
        for (j = 0; j < 8; j++)
            for (i = 0; i < 8; i++) {
                unsigned char *p = px + (j * 8 + i) * 4;
                p[0] = (unsigned char)(40 + 30 * i);
                p[1] = (unsigned char)(40 + 30 * j);
                p[2] = (unsigned char)(((i + j) & 1) ? 230 : 40);
                p[3] = (unsigned char)(255 - 12 * i);
            }
        glBindTexture(GL_TEXTURE_2D, tex[1]);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        /* A 4x4 version (every other texel) for the 1-pixel lines: larger
         * texels, fewer texel changes along a line. */
        for (j = 0; j < 4; j++)
            for (i = 0; i < 4; i++)
                memcpy(px + (j * 4 + i) * 4, px + ((2 * j) * 8 + 2 * i + 1) * 4, 4);
        glBindTexture(GL_TEXTURE_2D, tex[2]);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }

    /* Radiating width-1 lines. */
    glEnable(GL_TEXTURE_1D);
    glBegin(GL_LINES);
    for (i = 0; i < 12; i++) {
        float a = 2.0f * PI_F * (i + 0.23f) / 12.0f;
        glTexCoord1f(0.0f);
        glVertex2f(32.1f, 32.2f);
        glTexCoord1f(1.0f);
        glVertex2f(32.1f + 29.3f * cosf(a), 32.2f + 29.3f * sinf(a));
    }
    glEnd();

    /* Wide axis-aligned lines: NEAREST, except the last one, LINEAR over a
     * fifth of the texture (llvmpipe and softpipe place the coordinates of
     * wide lines half a pixel apart, so a steep LINEAR gradient along a wide
     * line would differ by more than the tolerance). */
    glLineWidth(3.0f);
    glBegin(GL_LINES);
    glTexCoord1f(0.0f);
    glVertex2f(3.3f, 70.1f);
    glTexCoord1f(1.0f);
    glVertex2f(60.7f, 70.1f);
    glTexCoord1f(1.0f);
    glVertex2f(3.3f, 78.1f);
    glTexCoord1f(0.0f);
    glVertex2f(60.7f, 78.1f);
    glEnd();
    glLineWidth(5.0f);
    glBegin(GL_LINES);
    glTexCoord1f(0.0f);
    glVertex2f(8.1f, 84.3f);
    glTexCoord1f(1.0f);
    glVertex2f(8.1f, 124.6f);
    glTexCoord1f(0.2f);
    glVertex2f(20.1f, 84.3f);
    glTexCoord1f(0.8f);
    glVertex2f(20.1f, 124.6f);
    glEnd();
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glBegin(GL_LINES);
    glTexCoord1f(0.4f);
    glVertex2f(30.3f, 90.1f);
    glTexCoord1f(0.6f);
    glVertex2f(60.7f, 90.1f);
    glEnd();
    glLineWidth(1.0f);
    glGetFloatv(GL_LINE_WIDTH, fv);
    log_floats("GL_LINE_WIDTH", fv, 1);
    glDisable(GL_TEXTURE_1D);

    /* Lines in perspective with 2D coordinates (the 4x4 texture). */
    glBindTexture(GL_TEXTURE_2D, tex[2]);
    glEnable(GL_TEXTURE_2D);
    glViewport(64, 0, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    gluPerspective(50.0, 1.0, 0.5, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    glTranslatef(0.03f, 0.1f, -3.0f);
    glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(15.0f, 0.0f, 0.0f, 1.0f);
    glBegin(GL_LINE_LOOP);
    glTexCoord2f(0.0f, 0.0f);
    glVertex3f(-1.2f, -1.2f, 0.0f);
    glTexCoord2f(1.0f, 0.0f);
    glVertex3f(1.2f, -1.2f, 0.0f);
    glTexCoord2f(1.0f, 1.0f);
    glVertex3f(1.2f, 1.2f, 0.0f);
    glTexCoord2f(0.0f, 1.0f);
    glVertex3f(-1.2f, 1.2f, 0.0f);
    glEnd();
    glBegin(GL_LINE_STRIP);
    for (i = 0; i <= 6; i++) {
        float u = i / 6.0f;
        glTexCoord2f(u, (i & 1) ? 0.9f : 0.1f);
        glVertex3f(-1.0f + 2.0f * u, (i & 1) ? 0.9f : -0.9f, 0.0f);
    }
    glEnd();
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glViewport(0, 0, 192, 128);

    /* A triangle in GL_LINE mode. */
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glBegin(GL_TRIANGLES);
    glTexCoord2f(0.0f, 0.0f);
    glVertex2f(70.3f, 70.2f);
    glTexCoord2f(1.0f, 0.0f);
    glVertex2f(122.6f, 74.1f);
    glTexCoord2f(0.5f, 1.0f);
    glVertex2f(92.4f, 123.7f);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

    /* Size-1 points, one per texel of the 8x8 texture. */
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glBegin(GL_POINTS);
    for (j = 0; j < 8; j++)
        for (i = 0; i < 8; i++) {
            glTexCoord2f((i + 0.5f) / 8.0f, (j + 0.5f) / 8.0f);
            glVertex2f(134.3f + 7.0f * i, 4.3f + 7.0f * j);
        }
    glEnd();

    /* Size-4 points: constant colour per point; the second row through a
     * texture matrix (s + 0.25). */
    glPointSize(4.0f);
    glBegin(GL_POINTS);
    for (i = 0; i < 6; i++) {
        glTexCoord2f((i + 0.5f) / 8.0f, (i + 0.5f) / 8.0f);
        glVertex2f(138.3f + 8.7f * i, 74.3f + 3.0f * i);
    }
    glEnd();
    glMatrixMode(GL_TEXTURE);
    glTranslatef(0.25f, 0.0f, 0.0f);
    glMatrixMode(GL_MODELVIEW);
    glBegin(GL_POINTS);
    for (i = 0; i < 6; i++) {
        glTexCoord2f((i + 0.5f) / 8.0f, (i + 0.5f) / 8.0f);
        glVertex2f(138.3f + 8.7f * i, 104.3f + 3.0f * i);
    }
    glEnd();
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glGetFloatv(GL_POINT_SIZE, fv);
    log_floats("GL_POINT_SIZE", fv, 1);
    glPointSize(1.0f);

    log_error("error");
    finish_frame();
    return test_finish();
}
