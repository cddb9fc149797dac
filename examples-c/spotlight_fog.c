/*
 * spotlight_fog.c: coloured spotlights with attenuation, and fog.
 *
 * Spotlights. A positional light (w = 1) becomes a spotlight when its
 * GL_SPOT_CUTOFF is below 180 degrees. With d the unit GL_SPOT_DIRECTION
 * and v the unit vector from the light to the lit point,
 *   spot = 0                                 if the angle (d, v) > cutoff,
 *          max(v.d, 0)^GL_SPOT_EXPONENT      otherwise,
 * so the exponent makes the light fade from the axis to the edge of the
 * cone, and the cutoff makes a hard edge. A positional light is also
 * attenuated with the distance r to the lit point:
 *   att = 1 / (GL_CONSTANT_ATTENUATION + GL_LINEAR_ATTENUATION * r
 *              + GL_QUADRATIC_ATTENUATION * r^2).
 * Both factors multiply the light's ambient, diffuse and specular terms.
 * Lighting is evaluated per vertex (GL_SMOOTH): a pool of light smaller
 * than the triangles it falls on would be missed or drawn as a jagged
 * polygon, so the floor is a fine grid (0.1 units near the camera).
 *
 * Fog. After texturing, each fragment's colour C is blended with the fog
 * colour Cf by a factor f in [0, 1] that falls with the eye distance z:
 *   C' = f * C + (1 - f) * Cf,
 *   GL_LINEAR: f = (end - z) / (end - start)
 *   GL_EXP:    f = exp(-density * z)
 *   GL_EXP2:   f = exp(-(density * z)^2)
 * (clamped to [0, 1]). Clearing to the fog colour makes the scene vanish
 * smoothly into the "sky".
 *
 * The scene: a floor receding to z = -60, two rows of columns along it and
 * five spheres; three spotlights (red, green, blue) with different cutoffs
 * and exponents hang above the front spheres and point down, their pools
 * overlap on the floor (additive mixing: red + green = yellow, ...); a dim
 * bluish directional "moonlight" lights the rest.
 * Three viewports: no fog | GL_LINEAR fog (start 2, end 40) |
 * GL_EXP2 fog (density 0.05).
 *
 *   ./spotlight_fog [out.png]
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include "png_write.h"

#define PW 320 /* one panel */
#define PH 280
#define W (3 * PW)
#define H PH

static const GLfloat fog_colour[4] = {0.32f, 0.35f, 0.42f, 1.0f};

/* The floor y = 0, x in [-16, 16], z from 9 to -60. Rows are 0.1 apart
 * near the camera and grow by 3% each towards the distance, where no
 * spotlight reaches; every row has the same columns, so neighbouring rows
 * share their vertices exactly (no cracks). */
static void floor_grid(void)
{
    const int nx = 320;
    glNormal3f(0.0f, 1.0f, 0.0f);
    glColor3f(0.7f, 0.7f, 0.7f);
    float z = 9.0f, dz = 0.1f;
    while (z > -60.0f) {
        float z2 = z - dz;
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= nx; i++) {
            float x = -16.0f + 32.0f * i / nx;
            glVertex3f(x, 0.0f, z2); /* far, then near: counter-clockwise */
            glVertex3f(x, 0.0f, z);  /* seen from above                  */
        }
        glEnd();
        z = z2;
        if (z < -2.0f)
            dz *= 1.03f;
    }
}

static void column(GLUquadric *q, float x, float z)
{
    glPushMatrix();
    glTranslatef(x, 0.0f, z);
    glRotatef(-90.0f, 1.0f, 0.0f, 0.0f); /* GLU's +z axis becomes +y */
    gluCylinder(q, 0.3, 0.3, 3.0, 24, 12);
    glTranslatef(0.0f, 0.0f, 3.0f);
    gluDisk(q, 0.0, 0.3, 24, 1); /* the top cap, facing up */
    glPopMatrix();
}

static void sphere(GLUquadric *q, float x, float y, float z, float r)
{
    glPushMatrix();
    glTranslatef(x, y, z);
    glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
    gluSphere(q, r, 40, 24);
    glPopMatrix();
}

/* A spotlight at `pos` pointing at `target`, colour `c`, with the given
 * cutoff angle and exponent. Called with the viewing matrix on the
 * modelview stack, so pos and target are world coordinates. */
static void spotlight(GLenum light, const float pos[3], const float target[3], const GLfloat c[4],
                      float cutoff, float exponent)
{
    GLfloat p[4] = {pos[0], pos[1], pos[2], 1.0f};
    GLfloat d[3] = {target[0] - pos[0], target[1] - pos[1], target[2] - pos[2]};
    glLightfv(light, GL_POSITION, p);
    glLightfv(light, GL_SPOT_DIRECTION, d); /* need not be unit length */
    glLightf(light, GL_SPOT_CUTOFF, cutoff);
    glLightf(light, GL_SPOT_EXPONENT, exponent);
    glLightf(light, GL_CONSTANT_ATTENUATION, 1.0f);
    glLightf(light, GL_LINEAR_ATTENUATION, 0.05f);
    glLightf(light, GL_QUADRATIC_ATTENUATION, 0.02f);
    glLightfv(light, GL_DIFFUSE, c);
    glLightfv(light, GL_SPECULAR, c);
    glEnable(light);
}

static void panel(GLUquadric *q, int col, GLenum fog_mode)
{
    glViewport(col * PW, 0, PW, PH);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, (double)PW / PH, 0.3, 80.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 3.2, 9.0, 0.0, 0.3, -8.0, 0.0, 1.0, 0.0);

    /* Lights, in world coordinates (after the viewing transformation). */
    static const float spot_pos[3][3] = {{-2.8f, 4.5f, 1.5f}, {0.0f, 4.5f, -2.0f}, {2.8f, 4.5f, 1.5f}};
    static const float spot_at[3][3] = {{-2.2f, 0.0f, 0.5f}, {0.0f, 0.0f, -1.5f}, {2.2f, 0.0f, 0.5f}};
    static const GLfloat spot_colour[3][4] = {
        {1.0f, 0.15f, 0.1f, 1.0f}, {0.15f, 1.0f, 0.2f, 1.0f}, {0.2f, 0.3f, 1.0f, 1.0f}};
    /* Red: narrow, exponent 2, so still bright at its hard edge.
     * Green: wide cone but exponent 15, a soft pool with no visible edge
     * (cos(35)^15 = 0.05). Blue: in between. */
    static const float cutoff[3] = {20.0f, 35.0f, 25.0f}, exponent[3] = {2.0f, 15.0f, 8.0f};
    for (int i = 0; i < 3; i++)
        spotlight(GL_LIGHT0 + i, spot_pos[i], spot_at[i], spot_colour[i], cutoff[i], exponent[i]);

    /* Directional (w = 0): from above, behind the camera's left shoulder. */
    static const GLfloat moon_dir[4] = {-0.5f, 0.7f, 1.0f, 0.0f};
    static const GLfloat moon[4] = {0.3f, 0.32f, 0.42f, 1.0f};
    static const GLfloat black[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    glLightfv(GL_LIGHT3, GL_POSITION, moon_dir);
    glLightfv(GL_LIGHT3, GL_DIFFUSE, moon);
    glLightfv(GL_LIGHT3, GL_SPECULAR, black);
    glEnable(GL_LIGHT3);

    if (fog_mode) {
        glEnable(GL_FOG);
        glFogi(GL_FOG_MODE, fog_mode);
        glFogfv(GL_FOG_COLOR, fog_colour);
        glFogf(GL_FOG_START, 2.0f);    /* used by GL_LINEAR */
        glFogf(GL_FOG_END, 40.0f);     /* used by GL_LINEAR */
        glFogf(GL_FOG_DENSITY, 0.05f); /* used by GL_EXP, GL_EXP2 */
    } else {
        glDisable(GL_FOG);
    }

    floor_grid();

    /* Columns along both sides, every 6 units into the distance. */
    glColor3f(0.85f, 0.8f, 0.7f);
    for (int k = 0; k < 10; k++) {
        column(q, -3.8f, -2.0f - 6.0f * k);
        column(q, 3.8f, -2.0f - 6.0f * k);
    }
    /* Three white spheres, one under each spot, and two far away. */
    glColor3f(0.9f, 0.9f, 0.9f);
    sphere(q, -2.0f, 0.6f, -0.3f, 0.6f);
    sphere(q, 0.0f, 0.6f, -2.3f, 0.6f);
    sphere(q, 2.0f, 0.6f, -0.3f, 0.6f);
    sphere(q, -1.5f, 1.0f, -18.0f, 1.0f);
    sphere(q, 2.0f, 1.0f, -30.0f, 1.0f);
}

int main(int argc, char **argv)
{
    const char *out = argc > 1 ? argv[1] : "spotlight_fog.png";
    static unsigned char framebuffer[W * H * 4];
    static unsigned char pixels[W * H * 4];

    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, framebuffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "spotlight_fog: cannot create an OSMesa context\n");
        return 1;
    }
    GLUquadric *q = gluNewQuadric();
    gluQuadricDrawStyle(q, GLU_FILL);
    gluQuadricNormals(q, GLU_SMOOTH);

    glEnable(GL_LIGHTING);
    static const GLfloat ambient[4] = {0.06f, 0.06f, 0.07f, 1.0f};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    /* glColor sets the ambient and diffuse material colour of what follows. */
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    static const GLfloat spec[4] = {0.5f, 0.5f, 0.5f, 1.0f};
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);

    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glShadeModel(GL_SMOOTH);
    glClearColor(fog_colour[0], fog_colour[1], fog_colour[2], 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    panel(q, 0, 0);
    panel(q, 1, GL_LINEAR);
    panel(q, 2, GL_EXP2);

    glFinish();
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    gluDeleteQuadric(q);
    OSMesaDestroyContext(ctx);
    return png_write_rgba(out, W, H, pixels, 1) == 0 ? 0 : 1;
}
