/* capi-test: glut
 * glut_shapes_feedback: the geometry of every GLUT shape but the teapot,
 * solid and wire (the Sierpinski sponge at levels 0 and 2, offset and scaled), through feedback mode (GL_3D_COLOR, lit): each shape's
 * feedback tokens in order (points, lines with LINE_RESET at each new strip
 * or loop, polygons with their vertex counts), window coordinates and lit
 * colours logged with 2 decimals. Exact geometry without rasterisation: an
 * image of thin crossing lines differs at ties even between Mesa's own
 * drivers (softpipe and llvmpipe disagree on ~100 pixels of
 * tests/glut/shapes_wire.c), the feedback buffer does not. Log only. */
#include "glut_common.h"

#define W 64
#define H 64
#define FB_SIZE 400000

static GLfloat fb[FB_SIZE];

static void shape(int i, int wire)
{
    glPushMatrix();
    glRotatef(23.7f, 1.0f, 0.3f, 0.0f);
    glRotatef(31.3f, 0.0f, 1.0f, 0.2f);
    switch (i) {
    case 0: if (wire) glutWireCube(1.3); else glutSolidCube(1.3); break;
    case 1: if (wire) glutWireSphere(0.9, 7, 5); else glutSolidSphere(0.9, 7, 5); break;
    case 2: glTranslatef(0, 0, -0.6f); if (wire) glutWireCone(0.8, 1.4, 6, 2); else glutSolidCone(0.8, 1.4, 6, 2); break;
    case 3: if (wire) glutWireTorus(0.25, 0.65, 5, 7); else glutSolidTorus(0.25, 0.65, 5, 7); break;
    case 4: glTranslatef(0, 0, -0.6f); if (wire) glutWireCylinder(0.6, 1.2, 6, 2); else glutSolidCylinder(0.6, 1.2, 6, 2); break;
    case 5: if (wire) glutWireTetrahedron(); else glutSolidTetrahedron(); break;
    case 6: if (wire) glutWireOctahedron(); else glutSolidOctahedron(); break;
    case 7: glScalef(0.55f, 0.55f, 0.55f); if (wire) glutWireDodecahedron(); else glutSolidDodecahedron(); break;
    case 8: if (wire) glutWireIcosahedron(); else glutSolidIcosahedron(); break;
    case 9: if (wire) glutWireRhombicDodecahedron(); else glutSolidRhombicDodecahedron(); break;
    case 10:
    case 11: {
        double off[3] = {0.1, -0.2, 0.15};
        int levels = i == 10 ? 0 : 2;
        if (wire) glutWireSierpinskiSponge(levels, off, 0.9); else glutSolidSierpinskiSponge(levels, off, 0.9);
        break;
    }
    }
    glPopMatrix();
}

static const char *names[12] = {"cube", "sphere", "cone", "torus", "cylinder", "tetrahedron",
                                "octahedron", "dodecahedron", "icosahedron", "rhombic dodecahedron",
                                "sponge 0", "sponge 2"};

/* One GL_3D_COLOR vertex: x y z r g b a. */
static int log_vertex(int k)
{
    log_printf(" (%.2f %.2f %.3f  %.2f %.2f %.2f %.2f)", fb[k], fb[k + 1], fb[k + 2], fb[k + 3],
               fb[k + 4], fb[k + 5], fb[k + 6]);
    return k + 7;
}

static void log_feedback(int n)
{
    int k = 0, i, m;
    while (k < n) {
        int tok = (int)fb[k++];
        if (tok == GL_POINT_TOKEN) {
            log_printf("  point");
            k = log_vertex(k);
        } else if (tok == GL_LINE_TOKEN || tok == GL_LINE_RESET_TOKEN) {
            log_printf("  %s", tok == GL_LINE_TOKEN ? "line" : "line reset");
            k = log_vertex(log_vertex(k));
        } else if (tok == GL_POLYGON_TOKEN) {
            m = (int)fb[k++];
            log_printf("  polygon %d", m);
            for (i = 0; i < m; i++)
                k = log_vertex(k);
        } else {
            log_printf("  token %d: stop\n", tok);
            return;
        }
        log_printf("\n");
    }
}

static void display(void)
{
    static const GLfloat pos[4] = {1.3f, 2.1f, 3.7f, 0.0f};
    static const GLfloat diffuse[4] = {0.9f, 0.7f, 0.3f, 1.0f};
    static const GLfloat specular[4] = {0.6f, 0.6f, 0.6f, 1.0f};
    int i, wire, n;
    glClearColor(0.1f, 0.15f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.55, 0.55, -0.55, 0.55, 1.5, 6.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -3.2f);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20.0f);
    glViewport(0, 0, W, H);
    glFeedbackBuffer(FB_SIZE, GL_3D_COLOR, fb);
    for (wire = 0; wire < 2; wire++)
        for (i = 0; i < 12; i++) {
            glRenderMode(GL_FEEDBACK);
            shape(i, wire);
            n = glRenderMode(GL_RENDER);
            log_printf("%s %s: %d values\n", wire ? "wire" : "solid", names[i], n);
            log_feedback(n);
        }
    log_printf("error: 0x%x\n", glGetError());
    exit(0);
}

int main(int argc, char **argv)
{
    return glut_test_main(argc, argv, "glut_shapes_feedback", W, H, GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH, display);
}
