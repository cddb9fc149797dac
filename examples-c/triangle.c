/*
 * triangle.c: the classic smooth-shaded RGB triangle.
 *
 * The smallest complete OpenGL program without a window:
 *   1. create an off-screen (OSMesa) context and give it a colour buffer,
 *   2. set up the transformations (here: an orthographic view of [-1,1]^2),
 *   3. send three vertices, each with its own colour,
 *   4. read the framebuffer back and save it as a PNG.
 * With glShadeModel(GL_SMOOTH) the rasterizer interpolates the vertex
 * colours across the triangle (barycentric interpolation), so every pixel
 * inside gets a mix of red, green and blue.
 *
 *   ./triangle [out.png]
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include "png_write.h"

#define W 256
#define H 256

int main(int argc, char **argv)
{
    const char *out = argc > 1 ? argv[1] : "triangle.png";
    static unsigned char framebuffer[W * H * 4]; /* OSMesa renders into this */
    static unsigned char pixels[W * H * 4];      /* glReadPixels copies here */

    /* An RGBA context with a 16-bit depth buffer, no stencil/accum. */
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, framebuffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "triangle: cannot create an OSMesa context\n");
        return 1;
    }

    /* Window coordinates: the viewport maps normalized device coordinates
     * [-1,1]x[-1,1] onto the W x H pixels. */
    glViewport(0, 0, W, H);

    /* Projection: an orthographic box; the modelview stays the identity. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    /* One primitive: three vertices, a colour attribute for each. */
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 0.0f); glVertex2f(-0.8f, -0.7f);
    glColor3f(0.0f, 1.0f, 0.0f); glVertex2f( 0.8f, -0.7f);
    glColor3f(0.0f, 0.0f, 1.0f); glVertex2f( 0.0f,  0.8f);
    glEnd();

    /* Make sure rendering is finished, then fetch the pixels (rows bottom
     * to top, the GL convention) and write them to a PNG. */
    glFinish();
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    OSMesaDestroyContext(ctx);
    return png_write_rgba(out, W, H, pixels, 1) == 0 ? 0 : 1;
}
