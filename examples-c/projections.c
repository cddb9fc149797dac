/*
 * projections.c: orthographic vs perspective projection of one scene.
 *
 * The projection matrix maps the view volume to the canonical cube
 * [-1,1]^3 of normalized device coordinates (after the division by w):
 *   glOrtho(l, r, b, t, n, f)    a box; parallel lines stay parallel and an
 *                                object's size does not depend on its
 *                                distance (w stays 1);
 *   glFrustum(l, r, b, t, n, f)  a truncated pyramid with its apex at the
 *                                eye; w = -z_eye, so the divide by w makes
 *                                far objects smaller and parallel lines
 *                                meet at vanishing points.
 * The same modelview (camera) and the same scene are rendered twice, in
 * two viewports side by side: left glOrtho, right glFrustum. The two
 * volumes are chosen to have the same size at distance 10.3 from the eye,
 * where the middle cube stands, so that cube looks alike in both.
 *
 *   ./projections [out.png]
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include "png_write.h"

#define PW 320 /* one panel */
#define PH 240
#define W (2 * PW)
#define H PH

/* A unit cube [-0.5,0.5]^3 with one colour per face. */
static void cube(void)
{
    static const GLfloat v[8][3] = {
        {-0.5f, -0.5f, -0.5f}, {0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, -0.5f}, {-0.5f, 0.5f, -0.5f},
        {-0.5f, -0.5f, 0.5f},  {0.5f, -0.5f, 0.5f},  {0.5f, 0.5f, 0.5f},  {-0.5f, 0.5f, 0.5f},
    };
    static const int f[6][4] = {
        {4, 5, 6, 7}, {1, 0, 3, 2}, {5, 1, 2, 6}, {0, 4, 7, 3}, {7, 6, 2, 3}, {0, 1, 5, 4},
    };
    static const GLfloat c[6][3] = {
        {0.9f, 0.2f, 0.2f}, {0.2f, 0.8f, 0.8f}, {0.2f, 0.8f, 0.2f},
        {0.8f, 0.2f, 0.8f}, {0.2f, 0.3f, 0.9f}, {0.9f, 0.8f, 0.2f},
    };
    glBegin(GL_QUADS);
    for (int i = 0; i < 6; i++) {
        glColor3fv(c[i]);
        for (int k = 0; k < 4; k++)
            glVertex3fv(v[f[i][k]]);
    }
    glEnd();
}

static void scene(void)
{
    /* A floor grid at y = -0.75: lines along z and along x. */
    glColor3f(0.5f, 0.5f, 0.55f);
    glBegin(GL_LINES);
    for (int i = -4; i <= 4; i++) {
        glVertex3f((float)i, -0.75f, 0.0f);
        glVertex3f((float)i, -0.75f, -16.0f);
    }
    for (int k = 0; k <= 16; k += 2) {
        glVertex3f(-4.0f, -0.75f, (float)-k);
        glVertex3f(4.0f, -0.75f, (float)-k);
    }
    glEnd();

    /* Three equal cubes at increasing distance. */
    static const GLfloat pos[3][3] = {{-2.0f, 0.0f, -3.0f}, {0.0f, 0.0f, -7.0f}, {2.0f, 0.0f, -11.0f}};
    for (int i = 0; i < 3; i++) {
        glPushMatrix();
        glTranslatef(pos[i][0], pos[i][1], pos[i][2]);
        glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
        glScalef(1.5f, 1.5f, 1.5f);
        cube();
        glPopMatrix();
    }
}

static void view(int panel, int perspective)
{
    const double aspect = (double)PW / PH;
    const double n = 1.0, f = 30.0, half_h_near = 0.4;
    const double d = 10.3; /* eye to middle cube: both volumes equal there */

    glViewport(panel * PW, 0, PW, PH);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (perspective)
        glFrustum(-half_h_near * aspect, half_h_near * aspect, -half_h_near, half_h_near, n, f);
    else
        glOrtho(-half_h_near * d * aspect, half_h_near * d * aspect, -half_h_near * d, half_h_near * d, n, f);

    /* The camera: slightly above the floor, looking down the -z axis. */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 2.5, 3.0, 0.0, 0.0, -7.0, 0.0, 1.0, 0.0);
    scene();
}

int main(int argc, char **argv)
{
    const char *out = argc > 1 ? argv[1] : "projections.png";
    static unsigned char framebuffer[W * H * 4];
    static unsigned char pixels[W * H * 4];

    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, framebuffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "projections: cannot create an OSMesa context\n");
        return 1;
    }
    glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);

    view(0, 0); /* left: orthographic */
    view(1, 1); /* right: perspective */

    /* A thin separator between the two viewports: the scissor test limits
     * glClear to a rectangle. */
    glEnable(GL_SCISSOR_TEST);
    glScissor(PW - 1, 0, 2, PH);
    glClearColor(0.8f, 0.8f, 0.8f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);

    glFinish();
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    OSMesaDestroyContext(ctx);
    return png_write_rgba(out, W, H, pixels, 1) == 0 ? 0 : 1;
}
