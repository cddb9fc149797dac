/*
 * bezier.c: a vase from bicubic Bézier patches drawn by evaluators.
 *
 * The vase is a surface of revolution: a profile curve (4 control points
 * of radius and height) swept around the axis by four bicubic patches,
 * each covering a quarter turn with the usual cubic approximation of a
 * circular arc (handles 0.5523 of the radius long). glMap2f loads a
 * patch's 4 x 4 control points, glMapGrid2f / glEvalMesh2 evaluate it on a
 * grid, GL_AUTO_NORMAL computes the normals from the surface derivatives.
 * Left: the lit surface (GL_FILL, 16 x 16 per patch); middle: the same
 * patches as GL_LINE on a 6 x 6 grid with the control net; right: the
 * profile curve from a one-dimensional map (glEvalMesh1) beside its
 * control polygon.
 *
 *   ./bezier [out.png]
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include "png_write.h"

#define W 600
#define H 260

/* The profile: (radius, height) from the foot to the rim. */
static const float profile[4][2] = {{0.9f, -1.2f}, {2.2f, -0.6f}, {0.2f, 0.5f}, {1.1f, 1.3f}};

/* The control points of quarter q (q = 0..3): u along the profile, v around. */
static void quarter(int q, float pts[4][4][3])
{
    const float k = 0.5523f;
    /* The arc from angle q*90 to (q+1)*90 degrees as a cubic: the unit-circle
     * points and handles, rotated into the quarter. */
    const float arc[4][2] = {{1, 0}, {1, k}, {k, 1}, {0, 1}};
    int i, j;
    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++) {
            float c = arc[j][0], s = arc[j][1], x = c, y = s;
            int r;
            for (r = 0; r < q; r++) { /* rotate by 90 degrees q times */
                float t = x;
                x = -y;
                y = t;
            }
            pts[i][j][0] = profile[i][0] * x;
            pts[i][j][1] = profile[i][1];
            pts[i][j][2] = profile[i][0] * y;
        }
}

static void view(int x, float tilt)
{
    glViewport(x, 0, 200, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(35.0, 200.0 / H, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0, 1.5, 7, 0, 0, 0, 0, 1, 0);
    glRotatef(tilt, 0, 1, 0);
}

int main(int argc, char **argv)
{
    const char *out = argc > 1 ? argv[1] : "bezier.png";
    static unsigned char framebuffer[W * H * 4];
    static unsigned char pixels[W * H * 4];
    float pts[4][4][3], curve[4][3];
    const float light[4] = {2, 3, 4, 0}, gold[4] = {0.85f, 0.6f, 0.25f, 1}, white[4] = {1, 1, 1, 1};
    int q, i, j;

    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, framebuffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "bezier: cannot create an OSMesa context\n");
        return 1;
    }
    glClearColor(0.12f, 0.12f, 0.16f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);

    /* Left: lit, both sides (the inside shows through the rim). */
    view(0, 20);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, gold);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_MAP2_VERTEX_3);
    /* Grid rows are strips of (u, v), (u, v + dv): with u up the profile and
     * v around the axis, du x dv points outward and the strips wind clockwise
     * seen from outside. */
    glFrontFace(GL_CW);
    glMapGrid2f(16, 0, 1, 16, 0, 1);
    for (q = 0; q < 4; q++) {
        quarter(q, pts);
        glMap2f(GL_MAP2_VERTEX_3, 0, 1, 12, 4, 0, 1, 3, 4, &pts[0][0][0]);
        glEvalMesh2(GL_FILL, 0, 16, 0, 16);
    }
    glFrontFace(GL_CCW);
    glDisable(GL_LIGHTING);

    /* Middle: the same patches as lines, and their control nets. */
    view(200, 20);
    glMapGrid2f(6, 0, 1, 6, 0, 1);
    for (q = 0; q < 4; q++) {
        quarter(q, pts);
        glMap2f(GL_MAP2_VERTEX_3, 0, 1, 12, 4, 0, 1, 3, 4, &pts[0][0][0]);
        glColor3f(0.9f, 0.75f, 0.4f);
        glEvalMesh2(GL_LINE, 0, 6, 0, 6);
        glColor3f(0.4f, 0.6f, 1.0f);
        for (i = 0; i < 4; i++) {
            glBegin(GL_LINE_STRIP);
            for (j = 0; j < 4; j++)
                glVertex3fv(pts[i][j]);
            glEnd();
        }
        glPointSize(4);
        glBegin(GL_POINTS);
        for (i = 0; i < 4; i++)
            for (j = 0; j < 4; j++)
                glVertex3fv(pts[i][j]);
        glEnd();
    }
    glDisable(GL_MAP2_VERTEX_3);
    glDisable(GL_AUTO_NORMAL);

    /* Right: the profile curve from a one-dimensional map. */
    glViewport(400, 0, 200, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-0.5, 2.7, -1.6, 1.7, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (i = 0; i < 4; i++) {
        curve[i][0] = profile[i][0];
        curve[i][1] = profile[i][1];
        curve[i][2] = 0;
    }
    glColor3f(0.4f, 0.6f, 1.0f);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i < 4; i++)
        glVertex3fv(curve[i]);
    glEnd();
    glBegin(GL_POINTS);
    for (i = 0; i < 4; i++)
        glVertex3fv(curve[i]);
    glEnd();
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 4, &curve[0][0]);
    glEnable(GL_MAP1_VERTEX_3);
    glMapGrid1f(40, 0, 1);
    glColor3f(0.9f, 0.75f, 0.4f);
    glLineWidth(2);
    glEvalMesh1(GL_LINE, 0, 40);

    glFinish();
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    OSMesaDestroyContext(ctx);
    return png_write_rgba(out, W, H, pixels, 1) == 0 ? 0 : 1;
}
