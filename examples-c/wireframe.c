/*
 * wireframe.c: polygon modes and face culling on GLU quadrics.
 *
 * After primitive assembly every polygon is classified as front- or
 * back-facing from the orientation of its window-space vertices
 * (counter-clockwise = front, see glFrontFace). Then
 *   - glCullFace/GL_CULL_FACE can discard the back (or front) faces: on a
 *     closed object the back faces are hidden anyway, so culling them halves
 *     the work; on a wireframe it removes the hidden lines;
 *   - glPolygonMode chooses, separately for front and back faces, how a
 *     polygon is rasterized: filled (GL_FILL), as its edge lines (GL_LINE)
 *     or as its vertices (GL_POINT).
 * The quadrics are drawn with GLU_FILL, i.e. as polygons, so that the GL
 * polygon mode decides what is drawn. No lighting: filled shapes are flat.
 *
 * Six viewports (3 x 2), each the same scene: a sphere, an open cone
 * (gluCylinder with different radii, no caps) and a partial disk.
 *   top:    GL_FILL | GL_LINE | GL_POINT
 *   bottom: GL_LINE, back faces culled | GL_LINE, front faces culled |
 *           front faces GL_FILL, back faces GL_LINE (see inside the cone)
 *
 *   ./wireframe [out.png]
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include "png_write.h"

#define PW 240 /* one panel */
#define PH 160
#define W (3 * PW)
#define H (2 * PH)

static void scene(GLUquadric *q)
{
    /* Sphere on the left. */
    glPushMatrix();
    glTranslatef(-1.7f, 0.0f, 0.0f);
    glRotatef(-90.0f, 1.0f, 0.0f, 0.0f); /* poles on the y axis */
    glColor3f(1.0f, 0.6f, 0.2f);
    gluSphere(q, 0.75, 16, 10);
    glPopMatrix();

    /* An open cone in the middle: gluCylinder runs along +z from the base
     * radius to the top radius; turn it upright. */
    glPushMatrix();
    glTranslatef(0.0f, -0.75f, 0.0f);
    glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
    glColor3f(0.3f, 0.9f, 0.4f);
    gluCylinder(q, 0.7, 0.35, 1.5, 16, 4);
    glPopMatrix();

    /* A three-quarter disk on the right, facing +z (towards the camera). */
    glPushMatrix();
    glTranslatef(1.7f, 0.0f, 0.0f);
    glColor3f(0.5f, 0.6f, 1.0f);
    gluPartialDisk(q, 0.3, 0.75, 12, 3, 0.0, 270.0);
    glPopMatrix();
}

static void panel(GLUquadric *q, int col, int row, GLenum front_mode, GLenum back_mode, GLenum cull)
{
    glViewport(col * PW, (1 - row) * PH, PW, PH);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(35.0, (double)PW / PH, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 2.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);

    glPolygonMode(GL_FRONT, front_mode);
    glPolygonMode(GL_BACK, back_mode);
    if (cull) {
        glEnable(GL_CULL_FACE);
        glCullFace(cull);
    } else {
        glDisable(GL_CULL_FACE);
    }
    scene(q);
}

int main(int argc, char **argv)
{
    const char *out = argc > 1 ? argv[1] : "wireframe.png";
    static unsigned char framebuffer[W * H * 4];
    static unsigned char pixels[W * H * 4];

    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, framebuffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "wireframe: cannot create an OSMesa context\n");
        return 1;
    }
    GLUquadric *q = gluNewQuadric();
    gluQuadricDrawStyle(q, GLU_FILL);

    glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glPointSize(2.0f);

    panel(q, 0, 0, GL_FILL, GL_FILL, 0);
    panel(q, 1, 0, GL_LINE, GL_LINE, 0);
    panel(q, 2, 0, GL_POINT, GL_POINT, 0);
    panel(q, 0, 1, GL_LINE, GL_LINE, GL_BACK);
    panel(q, 1, 1, GL_LINE, GL_LINE, GL_FRONT);
    panel(q, 2, 1, GL_FILL, GL_LINE, 0);

    glFinish();
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    gluDeleteQuadric(q);
    OSMesaDestroyContext(ctx);
    return png_write_rgba(out, W, H, pixels, 1) == 0 ? 0 : 1;
}
