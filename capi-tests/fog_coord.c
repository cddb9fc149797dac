/* GL_FOG_COORDINATE_SOURCE (GL 1.4): GL_FOG_COORDINATE takes the fog
 * distance from glFogCoord per vertex, GL_FRAGMENT_DEPTH from the eye depth
 * (the fog coordinates are then ignored). Orthographic, window coordinates;
 * fog colour (0.2, 0.5, 0.9). Rows bottom to top:
 *  0: GL_LINEAR (start 1, end 9), a strip of 16 quads whose fog coordinate
 *     goes from 0 to 12 (clamped beyond 9), and one with 0 to 6;
 *  1: GL_EXP (density 0.35), fog coordinates 0 to 8;
 *  2: GL_EXP2 (density 0.3), fog coordinates 0 to 8;
 *  3: GL_FRAGMENT_DEPTH with GL_LINEAR (start 0, end 1): the same strip with
 *     z going from 0 to -0.95 and fog coordinates that would give the
 *     opposite gradient; then the same with GL_FOG_COORDINATE;
 *  4: smooth triangles with different fog coordinates per vertex, a fog
 *     coordinate array (glFogCoordPointer) with glDrawArrays, lines and
 *     points with fog coordinates.
 * Every fog coordinate is >= 0 (Mesa takes the absolute value of the fog
 * coordinate, which the spec does not), and gradients are tessellated so
 * that fog computed per vertex or per fragment agrees. The log has the fog
 * coordinate state. */
#define GL_GLEXT_PROTOTYPES
#include "common.h"
#include <GL/glext.h>

#ifndef GL_FOG_COORDINATE_SOURCE
#define GL_FOG_COORDINATE_SOURCE 0x8450
#define GL_FOG_COORDINATE 0x8451
#define GL_FRAGMENT_DEPTH 0x8452
#define GL_CURRENT_FOG_COORDINATE 0x8453
#define GL_FOG_COORDINATE_ARRAY 0x8457
#endif

/* A strip from x0 to x1 at y0..y1, n quads, fog coordinate f0 -> f1 and z
 * z0 -> z1 along x. */
static void strip(float x0, float x1, float y0, float y1, int n, float f0, float f1, float z0, float z1)
{
    int i;
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= n; i++) {
        float t = (float)i / n;
        float x = x0 + (x1 - x0) * t, z = z0 + (z1 - z0) * t;
        glFogCoordf(f0 + (f1 - f0) * t);
        glVertex3f(x, y0, z);
        glVertex3f(x, y1, z);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    static const GLfloat tri_v[6][2] = {{66.3f, 98.2f}, {95.6f, 99.1f}, {80.4f, 125.3f},
                                        {97.2f, 98.6f}, {126.1f, 98.3f}, {111.7f, 125.6f}};
    static const GLfloat tri_f[6] = {0.0f, 3.0f, 7.0f, 6.5f, 0.5f, 2.5f};
    GLfloat fc[4] = {0.2f, 0.5f, 0.9f, 1.0f};
    GLfloat v[4];
    GLint iv[1];
    int i;
    test_init(argc, argv, 128, 128);
    ortho_pixels();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glGetIntegerv(GL_FOG_COORDINATE_SOURCE, iv);
    log_printf("GL_FOG_COORDINATE_SOURCE initially GL_FRAGMENT_DEPTH: %s\n",
               iv[0] == GL_FRAGMENT_DEPTH ? "yes" : "no");
    glEnable(GL_FOG);
    glFogfv(GL_FOG_COLOR, fc);
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
    glColor3f(0.95f, 0.25f, 0.1f);

    /* Row 0: linear. */
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 1.0f);
    glFogf(GL_FOG_END, 9.0f);
    strip(2.3f, 125.6f, 2.2f, 11.7f, 16, 0.0f, 12.0f, 0.0f, 0.0f);
    strip(2.3f, 125.6f, 13.2f, 22.6f, 16, 0.0f, 6.0f, 0.0f, 0.0f);

    /* Row 1: exp. */
    glFogi(GL_FOG_MODE, GL_EXP);
    glFogf(GL_FOG_DENSITY, 0.35f);
    strip(2.3f, 125.6f, 26.2f, 44.7f, 16, 0.0f, 8.0f, 0.0f, 0.0f);

    /* Row 2: exp2. */
    glFogi(GL_FOG_MODE, GL_EXP2);
    glFogf(GL_FOG_DENSITY, 0.3f);
    strip(2.3f, 125.6f, 48.2f, 66.6f, 16, 0.0f, 8.0f, 0.0f, 0.0f);

    /* Row 3: fragment depth vs fog coordinate. */
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0.0f);
    glFogf(GL_FOG_END, 1.0f);
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FRAGMENT_DEPTH);
    glColor3f(0.3f, 0.9f, 0.2f);
    strip(2.3f, 125.6f, 70.2f, 80.6f, 8, 1.0f, 0.0f, 0.0f, -0.95f);
    glGetIntegerv(GL_FOG_COORDINATE_SOURCE, iv);
    log_printf("GL_FOG_COORDINATE_SOURCE is GL_FRAGMENT_DEPTH: %s\n", iv[0] == GL_FRAGMENT_DEPTH ? "yes" : "no");
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
    strip(2.3f, 125.6f, 82.2f, 93.6f, 8, 1.0f, 0.0f, 0.0f, -0.95f);
    glGetIntegerv(GL_FOG_COORDINATE_SOURCE, iv);
    log_printf("GL_FOG_COORDINATE_SOURCE is GL_FOG_COORDINATE: %s\n", iv[0] == GL_FOG_COORDINATE ? "yes" : "no");

    /* Row 4: triangles, arrays, lines and points. */
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0.0f);
    glFogf(GL_FOG_END, 8.0f);
    glColor3f(1.0f, 0.9f, 0.1f);
    glBegin(GL_TRIANGLES);
    for (i = 0; i < 3; i++) {
        glFogCoordf(tri_f[i]);
        glVertex2fv(tri_v[i]);
    }
    glEnd();
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_FOG_COORDINATE_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, tri_v[3]);
    glFogCoordPointer(GL_FLOAT, 0, tri_f + 3);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    log_printf("GL_FOG_COORDINATE_ARRAY enabled: %d\n", (int)glIsEnabled(GL_FOG_COORDINATE_ARRAY));
    glDisableClientState(GL_FOG_COORDINATE_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glColor3f(1.0f, 1.0f, 1.0f);
    for (i = 0; i < 5; i++) {
        glFogCoordf(1.5f * i);
        glBegin(GL_LINES);
        glVertex2f(2.2f, 97.3f + 3.0f * i);
        glVertex2f(60.7f, 97.3f + 3.0f * i);
        glEnd();
    }
    glPointSize(3.0f);
    glBegin(GL_POINTS);
    for (i = 0; i < 8; i++) {
        glFogCoordf((float)i);
        glVertex2f(5.5f + 7.0f * i, 118.5f);
    }
    glEnd();
    glPointSize(1.0f);

    glGetFloatv(GL_CURRENT_FOG_COORDINATE, v);
    log_floats("GL_CURRENT_FOG_COORDINATE", v, 1);
    log_error("error");
    finish_frame();
    return test_finish();
}
