/* Perspective-correct texture coordinates and the q coordinate. A 32x32
 * texture of 4x4-texel checks in two colours with thin dark grid lines,
 * GL_LINEAR for both minification and magnification (no mipmaps, so no
 * level of detail is involved), GL_REPEAT. A 256x128 image:
 *  left (128x128): a large quad receding steeply (rotated 62 degrees about
 *    x, gluPerspective), s and t from 0 to 6: the grid lines stay straight
 *    and the checks shrink with distance (interpolating s/w, t/w and 1/w);
 *  top middle (64x64): a screen-aligned trapezoid (orthographic) with
 *    glTexCoord4f(s q, t q, 0, q), q proportional to the width at each
 *    vertex: the projective mapping makes the unit square fill the
 *    trapezoid with foreshortened rows (s/q and t/q per fragment); the
 *    homogeneous coordinates are affine over the trapezoid, so the split
 *    into triangles does not matter;
 *  bottom middle: the same trapezoid with q = 1 at all four vertices but
 *    the coordinates drawn as a triangle fan around its centre (affine per
 *    triangle, for comparison);
 *  top right: q from the texture matrix: object coordinates through a
 *    glFrustum texture matrix (a slide projector) onto a quad seen in
 *    perspective;
 *  bottom right: glTexCoord4f with q != 1 on a quad in perspective, the
 *    two divisions (by w and by q) combined.
 * The log has the current texture coordinates set with glTexCoord4f. */
#include "common.h"

static void make_texture(void)
{
    unsigned char px[32 * 32 * 4];
    int x, y;
    for (y = 0; y < 32; y++)
        for (x = 0; x < 32; x++) {
            unsigned char *p = px + (y * 32 + x) * 4;
            int on = (x / 4 + y / 4) & 1;
            int line = (x % 8 == 0) || (y % 8 == 0);
            p[0] = (unsigned char)(line ? 30 : on ? 235 : 60);
            p[1] = (unsigned char)(line ? 30 : on ? 200 : 120);
            p[2] = (unsigned char)(line ? 40 : on ? 70 : 210);
            p[3] = 255;
        }
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
}

static void ortho_viewport(int x, int y, int w, int h)
{
    glViewport(x, y, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, w, 0.0, h, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void persp_viewport(int x, int y, int w, int h)
{
    glViewport(x, y, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)w / h, 0.5, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    GLfloat v[4];
    test_init(argc, argv, 256, 128);
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0f, 1.0f, 1.0f);
    make_texture();
    glEnable(GL_TEXTURE_2D);

    /* Left: the receding quad. */
    persp_viewport(0, 0, 128, 128);
    glTranslatef(0.03f, -0.45f, -3.0f);
    glRotatef(-62.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(8.0f, 0.0f, 0.0f, 1.0f);
    glBegin(GL_QUADS);
    glTexCoord2f(0.0f, 0.0f);
    glVertex3f(-1.6f, -1.2f, 0.0f);
    glTexCoord2f(3.0f, 0.0f);
    glVertex3f(1.6f, -1.2f, 0.0f);
    glTexCoord2f(3.0f, 6.0f);
    glVertex3f(1.6f, 5.2f, 0.0f);
    glTexCoord2f(0.0f, 6.0f);
    glVertex3f(-1.6f, 5.2f, 0.0f);
    glEnd();

    /* Top middle: the trapezoid with projective coordinates. Bottom width
     * 56, top width 22, height 52 (pixels); q = width. */
    ortho_viewport(128, 64, 64, 64);
    {
        const float wb = 56.0f, wt = 22.0f, h = 52.0f, cx = 32.13f, y0 = 6.21f;
        glBegin(GL_QUADS);
        glTexCoord4f(0.0f, 0.0f, 0.0f, wb);
        glVertex2f(cx - wb / 2, y0);
        glTexCoord4f(wb, 0.0f, 0.0f, wb);
        glVertex2f(cx + wb / 2, y0);
        glTexCoord4f(wt, wt, 0.0f, wt);
        glVertex2f(cx + wt / 2, y0 + h);
        glTexCoord4f(0.0f, wt, 0.0f, wt);
        glVertex2f(cx - wt / 2, y0 + h);
        glEnd();
        glGetFloatv(GL_CURRENT_TEXTURE_COORDS, v);
        log_floats("GL_CURRENT_TEXTURE_COORDS after glTexCoord4f", v, 4);

        /* Bottom middle: q = 1, a fan around the centre (s, t affine in
         * each of the four triangles). */
        ortho_viewport(128, 0, 64, 64);
        glBegin(GL_TRIANGLE_FAN);
        glTexCoord2f(0.5f, 0.5f);
        glVertex2f(cx, y0 + h * 0.5f);
        glTexCoord2f(0.0f, 0.0f);
        glVertex2f(cx - wb / 2, y0);
        glTexCoord2f(1.0f, 0.0f);
        glVertex2f(cx + wb / 2, y0);
        glTexCoord2f(1.0f, 1.0f);
        glVertex2f(cx + wt / 2, y0 + h);
        glTexCoord2f(0.0f, 1.0f);
        glVertex2f(cx - wt / 2, y0 + h);
        glTexCoord2f(0.0f, 0.0f);
        glVertex2f(cx - wb / 2, y0);
        glEnd();
    }

    /* Top right: a projector in the texture matrix. */
    persp_viewport(192, 64, 64, 64);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glTranslatef(0.5f, 0.5f, 0.0f);
    glScalef(0.5f, 0.5f, 1.0f);
    glFrustum(-0.3, 0.3, -0.3, 0.3, 1.0, 10.0);
    gluLookAt(1.5, 0.8, 2.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(0.0f, 0.0f, -3.2f);
    glRotatef(-25.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(20.0f, 0.0f, 1.0f, 0.0f);
    glBegin(GL_TRIANGLE_STRIP);
    glTexCoord3f(-1.1f, -1.1f, 0.0f);
    glVertex3f(-1.1f, -1.1f, 0.0f);
    glTexCoord3f(1.1f, -1.1f, 0.0f);
    glVertex3f(1.1f, -1.1f, 0.0f);
    glTexCoord3f(-1.1f, 1.1f, 0.0f);
    glVertex3f(-1.1f, 1.1f, 0.0f);
    glTexCoord3f(1.1f, 1.1f, 0.0f);
    glVertex3f(1.1f, 1.1f, 0.0f);
    glEnd();
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);

    /* Bottom right: q != 1 on a quad in perspective. */
    persp_viewport(192, 0, 64, 64);
    glTranslatef(0.02f, 0.0f, -3.0f);
    glRotatef(-50.0f, 1.0f, 0.0f, 0.0f);
    glBegin(GL_TRIANGLE_STRIP);
    glTexCoord4f(0.0f, 0.0f, 0.0f, 2.0f);
    glVertex3f(-1.0f, -1.0f, 0.0f);
    glTexCoord4f(2.0f, 0.0f, 0.0f, 2.0f);
    glVertex3f(1.0f, -1.0f, 0.0f);
    glTexCoord4f(0.0f, 0.5f, 0.0f, 0.5f);
    glVertex3f(-1.0f, 1.0f, 0.0f);
    glTexCoord4f(0.5f, 0.5f, 0.0f, 0.5f);
    glVertex3f(1.0f, 1.0f, 0.0f);
    glEnd();

    log_error("error");
    finish_frame();
    return test_finish();
}
