/* glPolygonOffset: coplanar decals drawn with a negative offset win the
 * depth test everywhere (no z-fighting), a positive one loses; the offset
 * follows the polygon's slope (factor) and the depth buffer's resolution
 * (units, 24 and 16 bits); GL_POLYGON_OFFSET_LINE / _POINT offset the
 * polygon-mode outlines and vertices (hidden-line wireframe); GL_LINES are
 * not offset; offset depths clamp to [0, 1]. State, push/pop, display
 * lists and the Begin/End error are logged; depth steps are logged as
 * ranges (the exact step count of a float depth is not fixed). */
#include "common.h"

static double depth_steps(int x, int y, int bits)
{
    GLuint d = 0;
    glReadPixels(x, y, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &d);
    return (double)d / 4294967295.0 * (double)((1u << bits) - 1);
}

/* A quad on the plane z = z0 + sx * x + sy * y (window units: the
 * projection below maps object z to window z). */
static void plane_quad(float x0, float y0, float x1, float y1, float z0, float sx, float sy)
{
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z0 + sx * x0 + sy * y0);
    glVertex3f(x1, y0, z0 + sx * x1 + sy * y0);
    glVertex3f(x1, y1, z0 + sx * x1 + sy * y1);
    glVertex3f(x0, y1, z0 + sx * x0 + sy * y1);
    glEnd();
}

static void window_z_projection(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, (double)g_w, 0.0, (double)g_h, 0.0, -1.0); /* window z = object z */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* The depth moved by `units` units on a flat quad at z = 0.4, in steps of a
 * `bits`-bit buffer, logged as a range around the expected 2 * units. */
static void log_unit_steps(const char *label, float units, int bits)
{
    double d0, d1, want = 2.0 * units;
    glDisable(GL_POLYGON_OFFSET_FILL);
    glClear(GL_DEPTH_BUFFER_BIT);
    plane_quad(-500.0f, -500.0f, 500.0f, 500.0f, 0.4f, 0.0f, 0.0f);
    d0 = depth_steps(10, 10, bits);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(0.0f, units);
    glClear(GL_DEPTH_BUFFER_BIT);
    plane_quad(-500.0f, -500.0f, 500.0f, 500.0f, 0.4f, 0.0f, 0.0f);
    d1 = depth_steps(10, 10, bits);
    log_printf("%s: %g units move the depth by 2 x units (+-1.5) steps: %s\n", label, units,
               fabs((d1 - d0) - want) <= 1.5 ? "yes" : "no");
    glDisable(GL_POLYGON_OFFSET_FILL);
}

int main(int argc, char **argv)
{
    GLfloat f[2];
    GLuint list;
    OSMesaContext c16;
    unsigned char *buf16;
    int i;

    test_init(argc, argv, 128, 96);
    window_z_projection();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);

    glGetFloatv(GL_POLYGON_OFFSET_FACTOR, f);
    glGetFloatv(GL_POLYGON_OFFSET_UNITS, f + 1);
    log_floats("initial factor, units", f, 2);
    log_printf("initial fill/line/point enabled: %d %d %d\n", glIsEnabled(GL_POLYGON_OFFSET_FILL),
               glIsEnabled(GL_POLYGON_OFFSET_LINE), glIsEnabled(GL_POLYGON_OFFSET_POINT));

    /* 1. Bottom left: a sloped base (red), then coplanar decals: a blue one
     * with offset (-1, -1) wins everywhere; a yellow one with (1, 1)
     * loses everywhere (the base stays red there). */
    glColor3f(0.8f, 0.1f, 0.1f);
    plane_quad(2.3f, 2.3f, 60.7f, 44.6f, 0.3f, 0.0071f, 0.0043f);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(-1.0f, -1.0f);
    glColor3f(0.1f, 0.2f, 0.9f);
    plane_quad(8.4f, 6.2f, 30.6f, 40.3f, 0.3f, 0.0071f, 0.0043f);
    glPolygonOffset(1.0f, 1.0f);
    glColor3f(0.9f, 0.9f, 0.1f);
    plane_quad(34.2f, 6.2f, 56.6f, 40.3f, 0.3f, 0.0071f, 0.0043f);
    glDisable(GL_POLYGON_OFFSET_FILL);

    /* 2. Bottom right: the slope term. A steep base (green), then a decal
     * behind it by 0.002 in z: factor 1 (slope 0.01 per pixel) brings it in
     * front (cyan); units alone (-100: 200 steps = 1.2e-5) do not (stays
     * green). */
    glColor3f(0.1f, 0.7f, 0.2f);
    plane_quad(66.3f, 2.3f, 124.7f, 44.6f, 0.2f, 0.01f, 0.0021f);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(-1.0f, 0.0f);
    glColor3f(0.1f, 0.8f, 0.8f);
    plane_quad(70.4f, 6.2f, 94.6f, 40.3f, 0.202f, 0.01f, 0.0021f);
    glPolygonOffset(0.0f, -100.0f);
    glColor3f(0.9f, 0.3f, 0.9f);
    plane_quad(97.2f, 6.2f, 121.6f, 40.3f, 0.202f, 0.01f, 0.0021f);
    glDisable(GL_POLYGON_OFFSET_FILL);

    /* 3. Top left: hidden-line wireframe. Filled triangles pushed back by
     * offset (1, 1), then their outlines in GL_LINE mode at the same depth
     * with GL_LEQUAL; the back triangle's outline is hidden where the front
     * one covers it. Then GL_POLYGON_OFFSET_LINE pushes the outline of a
     * third triangle behind a coplanar fill (not drawn even with GL_LEQUAL),
     * and GL_POINT vertices
     * with GL_POLYGON_OFFSET_POINT pulled in front are drawn. */
    glDepthFunc(GL_LEQUAL);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
    for (i = 0; i < 2; i++) {
        float z = i == 0 ? 0.6f : 0.5f;
        glColor3f(i == 0 ? 0.3f : 0.5f, 0.3f, 0.4f);
        glBegin(GL_TRIANGLES);
        glVertex3f(4.3f + 14.0f * i, 50.2f, z);
        glVertex3f(34.6f + 14.0f * i, 52.7f, z + 0.01f);
        glVertex3f(16.1f + 14.0f * i, 91.4f, z - 0.02f);
        glEnd();
    }
    glDisable(GL_POLYGON_OFFSET_FILL);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glColor3f(1.0f, 1.0f, 1.0f);
    for (i = 0; i < 2; i++) {
        float z = i == 0 ? 0.6f : 0.5f;
        glBegin(GL_TRIANGLES);
        glVertex3f(4.3f + 14.0f * i, 50.2f, z);
        glVertex3f(34.6f + 14.0f * i, 52.7f, z + 0.01f);
        glVertex3f(16.1f + 14.0f * i, 91.4f, z - 0.02f);
        glEnd();
    }
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glColor3f(0.2f, 0.5f, 0.2f);
    plane_quad(47.3f, 47.6f, 65.4f, 94.3f, 0.5f, 0.0f, 0.0f);
    glEnable(GL_POLYGON_OFFSET_LINE);
    glPolygonOffset(0.0f, 50.0f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glColor3f(1.0f, 0.0f, 0.0f);
    glBegin(GL_TRIANGLES);
    glVertex3f(50.3f, 50.2f, 0.5f);
    glVertex3f(62.6f, 52.7f, 0.5f);
    glVertex3f(56.1f, 91.4f, 0.5f);
    glEnd();
    glDisable(GL_POLYGON_OFFSET_LINE);
    glDepthFunc(GL_LESS);
    glEnable(GL_POLYGON_OFFSET_POINT);
    glPolygonOffset(0.0f, -50.0f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glPointSize(3.0f);
    glColor3f(1.0f, 1.0f, 0.0f);
    glBegin(GL_TRIANGLES);
    glVertex3f(51.8f, 52.2f, 0.5f);
    glVertex3f(60.6f, 54.7f, 0.5f);
    glVertex3f(56.1f, 88.4f, 0.5f);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glPointSize(1.0f);

    /* 4. Top right: GL_LINES and GL_POINTS are not offset. A quad at 0.5,
     * then with every offset enabled and pushed back by 1000 units, a line
     * and a point at 0.45 in front of it: both drawn (an offset would hide
     * them), and a line at 0.55: hidden. */
    glColor3f(0.4f, 0.4f, 0.4f);
    plane_quad(68.3f, 50.3f, 124.6f, 92.7f, 0.5f, 0.0f, 0.0f);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glEnable(GL_POLYGON_OFFSET_LINE);
    glEnable(GL_POLYGON_OFFSET_POINT);
    glPolygonOffset(0.0f, 1000.0f);
    glLineWidth(3.0f);
    glColor3f(0.0f, 1.0f, 0.0f);
    glBegin(GL_LINES);
    glVertex3f(72.3f, 60.4f, 0.45f);
    glVertex3f(120.2f, 64.6f, 0.45f);
    glColor3f(1.0f, 0.0f, 0.0f);
    glVertex3f(72.3f, 80.4f, 0.55f);
    glVertex3f(120.2f, 84.6f, 0.55f);
    glEnd();
    glPointSize(5.0f);
    glColor3f(0.0f, 0.6f, 1.0f);
    glBegin(GL_POINTS);
    glVertex3f(96.3f, 72.4f, 0.45f);
    glEnd();
    glPointSize(1.0f);
    glLineWidth(1.0f);

    /* 5. Clamping: a flat quad at 0.9 pushed far beyond 1 clamps to 1 and
     * passes GL_LEQUAL against the cleared 1.0 (a second one then fails
     * GL_LESS). Drawn over a cleared strip. */
    glScissor(100, 0, 28, 48);
    glEnable(GL_SCISSOR_TEST);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glPolygonOffset(0.0f, 1.0e7f);
    glDepthFunc(GL_LEQUAL);
    glColor3f(1.0f, 0.5f, 0.0f);
    plane_quad(102.3f, 24.3f, 125.6f, 46.7f, 0.9f, 0.0f, 0.0f);
    glDepthFunc(GL_LESS);
    glColor3f(0.0f, 0.0f, 1.0f);
    plane_quad(108.3f, 30.3f, 125.6f, 46.7f, 0.9f, 0.0f, 0.0f);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_POLYGON_OFFSET_LINE);
    glDisable(GL_POLYGON_OFFSET_POINT);
    log_error("after drawing");

    /* State: values, push/pop of GL_POLYGON_BIT, display lists, errors. */
    glPolygonOffset(2.5f, -3.25f);
    glGetFloatv(GL_POLYGON_OFFSET_FACTOR, f);
    glGetFloatv(GL_POLYGON_OFFSET_UNITS, f + 1);
    log_floats("factor, units", f, 2);
    glEnable(GL_POLYGON_OFFSET_LINE);
    glPushAttrib(GL_POLYGON_BIT);
    glPolygonOffset(7.0f, 8.0f);
    glDisable(GL_POLYGON_OFFSET_LINE);
    glDepthFunc(GL_LESS);
    glEnable(GL_POLYGON_OFFSET_POINT);
    glPopAttrib();
    glGetFloatv(GL_POLYGON_OFFSET_FACTOR, f);
    glGetFloatv(GL_POLYGON_OFFSET_UNITS, f + 1);
    log_floats("after pop", f, 2);
    log_printf("after pop line/point enabled: %d %d\n", glIsEnabled(GL_POLYGON_OFFSET_LINE), glIsEnabled(GL_POLYGON_OFFSET_POINT));
    glDisable(GL_POLYGON_OFFSET_LINE);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glPolygonOffset(-4.0f, 5.0f);
    glEndList();
    glGetFloatv(GL_POLYGON_OFFSET_FACTOR, f);
    glGetFloatv(GL_POLYGON_OFFSET_UNITS, f + 1);
    log_floats("after compiling a list", f, 2);
    glCallList(list);
    glGetFloatv(GL_POLYGON_OFFSET_FACTOR, f);
    glGetFloatv(GL_POLYGON_OFFSET_UNITS, f + 1);
    log_floats("after calling it", f, 2);
    glBegin(GL_TRIANGLES);
    glPolygonOffset(1.0f, 1.0f);
    glEnd();
    log_error("glPolygonOffset inside glBegin");
    glGetFloatv(GL_POLYGON_OFFSET_FACTOR, f);
    log_floats("factor unchanged", f, 1);

    finish_frame();

    /* The unit in depth steps: 24 bits here, 16 bits in a second context. */
    window_z_projection();
    glDepthFunc(GL_ALWAYS);
    log_unit_steps("24-bit", 1.0f, 24);
    log_unit_steps("24-bit", 10.0f, 24);
    log_unit_steps("24-bit", -25.0f, 24);
    c16 = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    buf16 = (unsigned char *)malloc(32 * 32 * 4);
    if (!c16 || !buf16 || !OSMesaMakeCurrent(c16, buf16, GL_UNSIGNED_BYTE, 32, 32))
        die("16-bit context");
    {
        GLint bits = 0;
        glGetIntegerv(GL_DEPTH_BITS, &bits);
        log_printf("second context depth bits: %d\n", bits);
    }
    window_z_projection();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    log_unit_steps("16-bit", 1.0f, 16);
    log_unit_steps("16-bit", 10.0f, 16);
    log_unit_steps("16-bit", -25.0f, 16);
    glFinish();
    OSMesaDestroyContext(c16);
    free(buf16);
    OSMesaMakeCurrent(g_ctx, g_buf, GL_UNSIGNED_BYTE, g_w, g_h);
    return test_finish();
}
