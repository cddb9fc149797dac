/*
 * gears.c: three meshing gears from display lists.
 *
 * Each gear is built once from glBegin/glEnd quads (faces, the teeth's
 * flanks and lands, the hole; see gear.h) into a display list, with its
 * material colour; a frame replays the lists under different modelview
 * matrices. Flat shading (one lit colour per quad), back-face culling, one
 * directional light, GL_NORMALIZE (the normals of the band are not unit
 * length). Four moments of the rotation are tiled 2x2.
 *
 *   ./gears [out.png]
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include "gear.h"
#include "png_write.h"

#define W 512
#define H 512

int main(int argc, char **argv)
{
    const char *out = argc > 1 ? argv[1] : "gears.png";
    static unsigned char framebuffer[W * H * 4];
    static unsigned char pixels[W * H * 4];
    GLuint lists[3];
    int i;

    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, framebuffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "gears: cannot create an OSMesa context\n");
        return 1;
    }
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gear_lists(lists);
    for (i = 0; i < 4; i++) {
        glViewport((i % 2) * W / 2, (1 - i / 2) * H / 2, W / 2, H / 2);
        gear_setup(W / 2, H / 2);
        gear_draw(lists, 7.0f * (float)i, 20.0f + 10.0f * (float)i, 30.0f - 15.0f * (float)i);
    }
    glFinish();
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    OSMesaDestroyContext(ctx);
    return png_write_rgba(out, W, H, pixels, 1) == 0 ? 0 : 1;
}
