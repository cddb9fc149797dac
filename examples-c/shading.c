/*
 * shading.c: flat, Gouraud and Phong shading of the same lit spheres.
 *
 * The fixed-function lighting equation of OpenGL 1.x, for one light, is
 *   colour = emission + ambient_model * ambient_material
 *          + att * spot * ( ambient_light * ambient_material
 *                         + max(N.L, 0) * diffuse_light * diffuse_material
 *                         + max(N.H, 0)^shininess * specular_light * specular_material )
 * with N the unit normal, L the unit vector towards the light and H the
 * normalized half vector between L and the direction towards the eye.
 * WHERE it is evaluated is the shading model:
 *   - flat (GL_FLAT): once per polygon; the whole polygon gets the colour
 *     of one vertex (the "provoking" vertex, the last one of each triangle
 *     or quad). To light a facet with its own face normal we also ask GLU
 *     for one normal per face (gluQuadricNormals(q, GLU_FLAT));
 *   - Gouraud (GL_SMOOTH): once per vertex, with the smooth per-vertex
 *     normals, and the resulting colours are interpolated across the
 *     triangle. A highlight smaller than a triangle is missed or smeared
 *     into a star-shaped blotch that follows the mesh edges;
 *   - Phong: the normal (and L, H) is interpolated and the lighting
 *     equation is evaluated for every fragment. The highlight is round
 *     even on a coarse mesh; only the silhouette still shows the polygons.
 *     Plain OpenGL 1.x cannot do this (it needs fragment programs);
 *     swgl offers it as an extension, GL_WIN_phong_shading:
 *     glShadeModel(GL_PHONG_WIN).
 * The extension is looked up at run time in the GL_EXTENSIONS string; where
 * it is missing (e.g. on Mesa) the third panel falls back to GL_SMOOTH and
 * a note is printed on stderr.
 *
 * Three viewports, left to right: flat | Gouraud | Phong. In each one a
 * coarse sphere (12 slices x 8 stacks, top) and a fine sphere (48 x 32,
 * bottom), one positional white light above-left-front, a strong white
 * specular highlight (shininess 60).
 *
 *   ./shading [out.png]
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <string.h>
#include "png_write.h"

#ifndef GL_PHONG_WIN
#define GL_PHONG_WIN 0x80EA /* GL_WIN_phong_shading */
#endif

#define PW 256 /* one panel */
#define PH 400
#define W (3 * PW)
#define H PH

/* Is `name` one of the space-separated words of GL_EXTENSIONS? (A bare
 * strstr would also accept a longer name that starts with `name`.) */
static int has_extension(const char *name)
{
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    size_t n = strlen(name);
    for (const char *p = ext; p && (p = strstr(p, name)) != NULL; p += n)
        if ((p == ext || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0'))
            return 1;
    return 0;
}

static void lights_and_material(void)
{
    /* The light position is transformed by the modelview matrix current
     * when glLightfv(GL_POSITION) is called: here the identity, so the
     * position is given in eye coordinates (w = 1: a positional light). */
    static const GLfloat pos[4] = {-3.0f, 4.0f, 5.0f, 1.0f};
    static const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    static const GLfloat dim[4] = {0.15f, 0.15f, 0.15f, 1.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, dim);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHTING);

    /* A red plastic: red diffuse, white specular. */
    static const GLfloat amb[4] = {0.6f, 0.1f, 0.1f, 1.0f};
    static const GLfloat dif[4] = {0.8f, 0.12f, 0.1f, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT, amb);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, dif);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 60.0f);
}

static void panel(GLUquadric *q, int col, GLenum model)
{
    glViewport(col * PW, 0, PW, PH);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(30.0, (double)PW / PH, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    lights_and_material(); /* light fixed in eye space */
    glTranslatef(0.0f, 0.0f, -9.0f);

    glShadeModel(model);
    /* Flat shading with the per-vertex normals of a sphere would light each
     * facet at one of its corners; face normals light it at its "middle". */
    gluQuadricNormals(q, model == GL_FLAT ? GLU_FLAT : GLU_SMOOTH);

    glPushMatrix();
    glTranslatef(0.0f, 1.15f, 0.0f);
    glRotatef(-70.0f, 1.0f, 0.0f, 0.0f); /* poles roughly on the y axis */
    gluSphere(q, 1.0, 12, 8);            /* coarse */
    glPopMatrix();

    glPushMatrix();
    glTranslatef(0.0f, -1.15f, 0.0f);
    glRotatef(-70.0f, 1.0f, 0.0f, 0.0f);
    gluSphere(q, 1.0, 48, 32); /* fine */
    glPopMatrix();
}

int main(int argc, char **argv)
{
    const char *out = argc > 1 ? argv[1] : "shading.png";
    static unsigned char framebuffer[W * H * 4];
    static unsigned char pixels[W * H * 4];

    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, framebuffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "shading: cannot create an OSMesa context\n");
        return 1;
    }

    GLenum phong = GL_PHONG_WIN;
    if (!has_extension("GL_WIN_phong_shading")) {
        fprintf(stderr, "shading: GL_WIN_phong_shading not supported, "
                        "the Phong panel uses GL_SMOOTH (Gouraud)\n");
        phong = GL_SMOOTH;
    }

    GLUquadric *q = gluNewQuadric();
    gluQuadricDrawStyle(q, GLU_FILL);

    glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE); /* closed spheres: skip the back faces */

    panel(q, 0, GL_FLAT);
    panel(q, 1, GL_SMOOTH);
    panel(q, 2, phong);

    glFinish();
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    gluDeleteQuadric(q);
    OSMesaDestroyContext(ctx);
    return png_write_rgba(out, W, H, pixels, 1) == 0 ? 0 : 1;
}
