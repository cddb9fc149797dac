/*
 * specular.c: the two forms of the specular term, Blinn-Phong and Phong.
 *
 * With N the unit normal, L the unit vector towards the light, V the unit
 * vector towards the eye and s the material's shininess, the highlight is
 *   Blinn-Phong (what OpenGL specifies):  max(N.H, 0)^s,  H = normalize(L + V)
 *   Phong (the reflection vector form):   max(R.V, 0)^s,  R = 2(N.L)N - L
 *                                           (L mirrored about N)
 * Both peak where the mirror direction of L points at the eye, but they
 * fall off differently:
 *   - the angle between N and H is about half the angle between R and V,
 *     so for the same s the Blinn-Phong highlight is larger (roughly the
 *     Phong one with s/4);
 *   - on a flat floor lit at a grazing angle, the Blinn-Phong highlight is
 *     stretched towards the viewer into a long streak (as the sun's
 *     reflection on water), while the Phong highlight stays a rounder blob.
 * To see the shape of the highlight, the lighting is evaluated per fragment
 * (Phong *shading*, swgl's GL_WIN_phong_shading, glShadeModel(GL_PHONG_WIN));
 * the floor is also finely tessellated, so that per-vertex lighting still
 * looks reasonable where the extension is missing.
 *
 * OpenGL has only the half-vector form. swgl adds a switch for the
 * reflection-vector form, GL_SWGL_specular_vector:
 *   glLightModeli(GL_LIGHT_MODEL_SPECULAR_VECTOR_SWGL, GL_HALF_VECTOR_SWGL)
 *   glLightModeli(GL_LIGHT_MODEL_SPECULAR_VECTOR_SWGL, GL_REFLECTION_VECTOR_SWGL)
 * Both extensions are looked up at run time in GL_EXTENSIONS; without them
 * (e.g. on Mesa) the program still runs: per-vertex GL_SMOOTH lighting, and
 * both columns show the Blinn-Phong form. A note is printed on stderr.
 *
 * Six viewports: left column Blinn-Phong, right column Phong; rows from top
 * to bottom shininess 8, 32, 128. Each one shows a shiny sphere standing on
 * a floor, one white positional light low on its right and a local viewer
 * (GL_LIGHT_MODEL_LOCAL_VIEWER, so V really is the direction towards the
 * eye at every point, not a constant (0,0,1)). Note the sharp edge of the
 * broad s = 8 highlight on the sphere: GL switches the specular term off
 * where N.L <= 0, i.e. at the shadow line, however large (N.H)^s still is.
 *
 *   ./specular [out.png]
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
#ifndef GL_LIGHT_MODEL_SPECULAR_VECTOR_SWGL /* GL_SWGL_specular_vector */
#define GL_LIGHT_MODEL_SPECULAR_VECTOR_SWGL 0x19A00
#define GL_HALF_VECTOR_SWGL 0x19A01
#define GL_REFLECTION_VECTOR_SWGL 0x19A02
#endif

#define PW 320 /* one panel */
#define PH 200
#define W (2 * PW)
#define H (3 * PH)

static const float shininess[3] = {8.0f, 32.0f, 128.0f};

/* Is `name` one of the space-separated words of GL_EXTENSIONS? */
static int has_extension(const char *name)
{
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    size_t n = strlen(name);
    for (const char *p = ext; p && (p = strstr(p, name)) != NULL; p += n)
        if ((p == ext || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0'))
            return 1;
    return 0;
}

static void material(const GLfloat diffuse[4], float s)
{
    static const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, s);
}

/* The floor y = -1 as a grid of 160 x 160 quads, normal +y. */
static void floor_grid(void)
{
    const int n = 160;
    const float x0 = -8.0f, x1 = 8.0f, z0 = -20.0f, z1 = 4.0f;
    glNormal3f(0.0f, 1.0f, 0.0f);
    for (int j = 0; j < n; j++) {
        float za = z0 + (z1 - z0) * j / n, zb = z0 + (z1 - z0) * (j + 1) / n;
        glBegin(GL_QUAD_STRIP); /* counter-clockwise seen from above */
        for (int i = 0; i <= n; i++) {
            float x = x0 + (x1 - x0) * i / n;
            glVertex3f(x, -1.0f, zb);
            glVertex3f(x, -1.0f, za);
        }
        glEnd();
    }
}

static void panel(GLUquadric *q, int col, int row, int have_vector_ext)
{
    glViewport(col * PW, (2 - row) * PH, PW, PH);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)PW / PH, 0.5, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.9, 5.0, 0.0, -0.4, 0.0, 0.0, 1.0, 0.0);

    /* Given after gluLookAt, so in world coordinates: 0.55 above the floor,
     * to the right of the sphere and a little behind it. */
    static const GLfloat light_pos[4] = {3.0f, -0.45f, -1.5f, 1.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);

    if (have_vector_ext)
        glLightModeli(GL_LIGHT_MODEL_SPECULAR_VECTOR_SWGL,
                      col == 0 ? GL_HALF_VECTOR_SWGL : GL_REFLECTION_VECTOR_SWGL);

    static const GLfloat floor_colour[4] = {0.25f, 0.25f, 0.28f, 1.0f};
    material(floor_colour, shininess[row]);
    floor_grid();

    static const GLfloat sphere_colour[4] = {0.15f, 0.3f, 0.75f, 1.0f};
    material(sphere_colour, shininess[row]);
    glPushMatrix();
    glTranslatef(-0.8f, -0.2f, 0.0f);
    gluSphere(q, 0.8, 64, 40);
    glPopMatrix();
}

int main(int argc, char **argv)
{
    const char *out = argc > 1 ? argv[1] : "specular.png";
    static unsigned char framebuffer[W * H * 4];
    static unsigned char pixels[W * H * 4];

    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, framebuffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "specular: cannot create an OSMesa context\n");
        return 1;
    }

    int have_phong = has_extension("GL_WIN_phong_shading");
    int have_vector = has_extension("GL_SWGL_specular_vector");
    if (!have_phong)
        fprintf(stderr, "specular: GL_WIN_phong_shading not supported, "
                        "lighting per vertex (GL_SMOOTH)\n");
    if (!have_vector)
        fprintf(stderr, "specular: GL_SWGL_specular_vector not supported, "
                        "both columns use the half vector (Blinn-Phong)\n");

    GLUquadric *q = gluNewQuadric();
    gluQuadricDrawStyle(q, GLU_FILL);
    gluQuadricNormals(q, GLU_SMOOTH);

    static const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    static const GLfloat ambient[4] = {0.08f, 0.08f, 0.08f, 1.0f};
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHTING);
    glShadeModel(have_phong ? GL_PHONG_WIN : GL_SMOOTH);

    glClearColor(0.05f, 0.05f, 0.07f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);

    for (int row = 0; row < 3; row++)
        for (int col = 0; col < 2; col++)
            panel(q, col, row, have_vector);

    glFinish();
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    gluDeleteQuadric(q);
    OSMesaDestroyContext(ctx);
    return png_write_rgba(out, W, H, pixels, 1) == 0 ? 0 : 1;
}
