/*
 * picking.c: picking objects with selection mode.
 *
 * A 4 x 3 grid of shapes (spheres, cubes, cones from GLU) is drawn twice
 * with the same code: once in GL_SELECT mode, each shape under its own
 * name (glLoadName), with the projection narrowed by gluPickMatrix to a
 * 5 x 5 pixel region around a "mouse" position, and once in GL_RENDER
 * mode. Each hit record gives the names on the stack and the depth range
 * of what was drawn inside the pick region; the nearest hit (smallest
 * minimum depth) is the picked object. Three positions are picked: one on
 * a single shape, one where a shape in front hides a shape behind (both
 * are hit; the front one is nearest), one on the background (no hit).
 * Picked shapes are drawn highlighted, the pick regions as squares, and
 * the hit records are printed on stdout.
 *
 *   ./picking [out.png]
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include "png_write.h"

#define W 480
#define H 360
#define PICK 5

static GLUquadric *quad;
static int picked[3] = {0, 0, 0};

static void projection(void)
{
    gluPerspective(40.0, (double)W / H, 1.0, 30.0);
}

/* The shapes: names 1..12, plus name 13 for a small sphere in front of
 * shape 6. */
static void scene(int highlight)
{
    int i;
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0, 0, 12, 0, 0, 0, 0, 1, 0);
    for (i = 0; i < 13; i++) {
        int name = i + 1, k;
        float col[4] = {0.35f + 0.05f * (i % 4), 0.45f, 0.7f - 0.05f * (i / 4), 1};
        for (k = 0; k < 3; k++)
            if (picked[k] == name && highlight) {
                col[0] = 1.0f;
                col[1] = 0.75f;
                col[2] = 0.1f;
            }
        glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, col);
        glLoadName(name);
        glPushMatrix();
        if (i < 12)
            glTranslatef(-4.5f + 3.0f * (i % 4), 2.6f - 2.6f * (i / 4), 0);
        else
            glTranslatef(-1.35f, -0.05f, 3.0f); /* in front of shape 6 */
        switch (i % 3) {
        case 0:
            gluSphere(quad, i < 12 ? 1.0 : 0.45, 24, 16);
            break;
        case 1:
            glRotatef(30, 1, 1, 0);
            glBegin(GL_QUADS); /* a cube, one normal per face */
            {
                static const float n[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
                int f, c;
                for (f = 0; f < 6; f++) {
                    /* Two axes spanning the face, ordered counter-clockwise seen from outside. */
                    float a[3] = {n[f][1], n[f][2], n[f][0]}, b[3];
                    b[0] = n[f][1] * a[2] - n[f][2] * a[1];
                    b[1] = n[f][2] * a[0] - n[f][0] * a[2];
                    b[2] = n[f][0] * a[1] - n[f][1] * a[0];
                    glNormal3fv(n[f]);
                    for (c = 0; c < 4; c++) {
                        float sa = (c == 0 || c == 3) ? -0.8f : 0.8f, sb = (c < 2) ? -0.8f : 0.8f;
                        glVertex3f(0.8f * n[f][0] + sa * a[0] + sb * b[0], 0.8f * n[f][1] + sa * a[1] + sb * b[1],
                                   0.8f * n[f][2] + sa * a[2] + sb * b[2]);
                    }
                }
            }
            glEnd();
            break;
        default:
            glRotatef(-90, 1, 0, 0);
            glTranslatef(0, 0, -0.9f);
            gluCylinder(quad, 1.0, 0.0, 1.8, 24, 4);
            break;
        }
        glPopMatrix();
    }
}

/* Picks at window position (x, y): returns the nearest name (0: none). */
static int pick(int x, int y)
{
    GLuint buf[256];
    GLint viewport[4], hits, i, k = 0, best = 0;
    GLuint best_z = 0xffffffffu;
    glGetIntegerv(GL_VIEWPORT, viewport);
    glSelectBuffer(256, buf);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(0);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPickMatrix(x, y, PICK, PICK, viewport);
    projection();
    scene(0);
    hits = glRenderMode(GL_RENDER);
    printf("pick at (%d, %d): %d hit(s)\n", x, y, hits);
    for (i = 0; i < hits; i++) {
        GLuint n = buf[k], zmin = buf[k + 1], zmax = buf[k + 2], name = buf[k + 3 + n - 1];
        printf("  name %u, depth %.4f .. %.4f\n", name, zmin / 4294967295.0, zmax / 4294967295.0);
        if (zmin < best_z) {
            best_z = zmin;
            best = (int)name;
        }
        k += 3 + (int)n;
    }
    printf("  picked: %d\n", best);
    return best;
}

int main(int argc, char **argv)
{
    const char *out = argc > 1 ? argv[1] : "picking.png";
    static unsigned char framebuffer[W * H * 4];
    static unsigned char pixels[W * H * 4];
    static const int at[3][2] = {{60, 250}, {170, 180}, {240, 345}};
    const float light[4] = {1, 2, 3, 0};
    int k;

    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, framebuffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "picking: cannot create an OSMesa context\n");
        return 1;
    }
    quad = gluNewQuadric();
    glViewport(0, 0, W, H);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, light);

    for (k = 0; k < 3; k++)
        picked[k] = pick(at[k][0], at[k][1]);

    glClearColor(0.1f, 0.1f, 0.12f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    projection();
    scene(1);

    /* The pick regions, in window coordinates. */
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(1, 1, 1);
    for (k = 0; k < 3; k++) {
        float x = at[k][0], y = at[k][1], r = PICK * 0.5f + 0.5f;
        glBegin(GL_LINE_LOOP);
        glVertex2f(x - r, y - r);
        glVertex2f(x + r, y - r);
        glVertex2f(x + r, y + r);
        glVertex2f(x - r, y + r);
        glEnd();
    }
    gluDeleteQuadric(quad);
    glFinish();
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    OSMesaDestroyContext(ctx);
    return png_write_rgba(out, W, H, pixels, 1) == 0 ? 0 : 1;
}
