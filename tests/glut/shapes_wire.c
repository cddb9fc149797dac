/* Not a capi test (run by hand; see README.md, "GLUT (headless)"): thin
 * crossing lines are at ties, Mesa's softpipe and llvmpipe differ on ~105
 * pixels; glut_shapes_feedback.c compares the geometry instead.
 * glut_shapes: every GLUT solid and wire shape (but the teapot), lit, in a
 * 5 x 4 grid: solids in rows 1 and 3, the same shapes as wire frames below
 * them (drawn without the depth test). */
#include "../../capi-tests/glut_common.h"

#define W 160
#define H 128

static void cell(int i, int row)
{
    glViewport((i % 5) * 32, H - 32 - row * 32, 32, 32);
}

static void shape(int i, int wire)
{
    glPushMatrix();
    glRotatef(23.7f, 1.0f, 0.3f, 0.0f);
    glRotatef(31.3f, 0.0f, 1.0f, 0.2f);
    switch (i) {
    case 0: if (wire) glutWireCube(1.3); else glutSolidCube(1.3); break;
    case 1: if (wire) glutWireSphere(0.9, 11, 7); else glutSolidSphere(0.9, 11, 7); break;
    case 2: glTranslatef(0, 0, -0.6f); if (wire) glutWireCone(0.8, 1.4, 9, 3); else glutSolidCone(0.8, 1.4, 9, 3); break;
    case 3: if (wire) glutWireTorus(0.25, 0.65, 7, 13); else glutSolidTorus(0.25, 0.65, 7, 13); break;
    case 4: glTranslatef(0, 0, -0.6f); if (wire) glutWireCylinder(0.6, 1.2, 10, 2); else glutSolidCylinder(0.6, 1.2, 10, 2); break;
    case 5: if (wire) glutWireTetrahedron(); else glutSolidTetrahedron(); break;
    case 6: if (wire) glutWireOctahedron(); else glutSolidOctahedron(); break;
    case 7: glScalef(0.55f, 0.55f, 0.55f); if (wire) glutWireDodecahedron(); else glutSolidDodecahedron(); break;
    case 8: if (wire) glutWireIcosahedron(); else glutSolidIcosahedron(); break;
    case 9: if (wire) glutWireRhombicDodecahedron(); else glutSolidRhombicDodecahedron(); break;
    }
    glPopMatrix();
}

static void display(void)
{
    static const GLfloat pos[4] = {1.3f, 2.1f, 3.7f, 0.0f};
    static const GLfloat diffuse[4] = {0.9f, 0.7f, 0.3f, 1.0f};
    static const GLfloat specular[4] = {0.6f, 0.6f, 0.6f, 1.0f};
    int i;
    glClearColor(0.1f, 0.15f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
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
    for (i = 0; i < 10; i++) {
        cell(i, i < 5 ? 0 : 2);
        shape(i, 0);
        /* Each edge of a wire frame is drawn once per face, in different
         * colours: without the depth test the last one wins everywhere. */
        glDisable(GL_DEPTH_TEST);
        cell(i, i < 5 ? 1 : 3);
        shape(i, 1);
        glEnable(GL_DEPTH_TEST);
    }
    write_window_image(W, H);
    log_printf("glutGet(GLUT_WINDOW_WIDTH/HEIGHT): %d %d\n", glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT));
    exit(0);
}

int main(int argc, char **argv)
{
    return glut_test_main(argc, argv, "glut_shapes", W, H, GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH, display);
}
