/* capi-test: glut
 * glut_current_state: what GLUT's shapes leave behind. freeglut draws them
 * from vertex arrays, so the current normal, texture coordinates and colour
 * set before a shape are still current after it, and so are the client
 * array enables, the matrix mode and the front face. Each shape (solid and
 * wire, the teapot too) is drawn after a glNormal / glTexCoord / glColor,
 * then the current values are logged. The shapes are drawn lit, but the
 * image is not compared (thin lit wire lines and small shapes' edges are
 * ties where Mesa's own drivers differ: glut_shapes_feedback checks the
 * geometry). Log only. */
#include "glut_common.h"

#define W 96
#define H 96

static void log_state(const char *name)
{
    GLfloat n[3], t[4], c[4];
    GLint mode, ff;
    GLboolean va, na, ta;
    glGetFloatv(GL_CURRENT_NORMAL, n);
    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, t);
    glGetFloatv(GL_CURRENT_COLOR, c);
    glGetIntegerv(GL_MATRIX_MODE, &mode);
    glGetIntegerv(GL_FRONT_FACE, &ff);
    va = glIsEnabled(GL_VERTEX_ARRAY);
    na = glIsEnabled(GL_NORMAL_ARRAY);
    ta = glIsEnabled(GL_TEXTURE_COORD_ARRAY);
    log_printf("%-22s normal %.3f %.3f %.3f  tex %.3f %.3f %.3f %.3f  color %.3f %.3f %.3f %.3f  mode 0x%x front 0x%x arrays %d%d%d  error 0x%x\n",
               name, n[0], n[1], n[2], t[0], t[1], t[2], t[3], c[0], c[1], c[2], c[3], mode, ff, va, na, ta,
               glGetError());
}

static void set_current(int k)
{
    glNormal3f(0.125f * k, -0.25f, 0.5f);
    glTexCoord4f(0.5f, 0.25f * k, -1.0f, 2.0f);
    glColor4f(0.75f, 0.5f, 0.125f * (k % 8), 1.0f);
}

typedef struct {
    const char *name;
    void (*draw)(void);
} Shape;

static void solid_cube(void) { glutSolidCube(0.5); }
static void wire_cube(void) { glutWireCube(0.5); }
static void solid_sphere(void) { glutSolidSphere(0.3, 12, 8); }
static void wire_sphere(void) { glutWireSphere(0.3, 12, 8); }
static void solid_cone(void) { glutSolidCone(0.3, 0.5, 10, 4); }
static void wire_cone(void) { glutWireCone(0.3, 0.5, 10, 4); }
static void solid_cylinder(void) { glutSolidCylinder(0.3, 0.5, 10, 3); }
static void wire_cylinder(void) { glutWireCylinder(0.3, 0.5, 10, 3); }
static void solid_torus(void) { glutSolidTorus(0.1, 0.3, 8, 12); }
static void wire_torus(void) { glutWireTorus(0.1, 0.3, 8, 12); }
static void solid_teapot(void) { glutSolidTeapot(0.3); }
static void wire_teapot(void) { glutWireTeapot(0.3); }
static void solid_icosa(void) { glutSolidIcosahedron(); }
static void wire_dodeca(void) { glutWireDodecahedron(); }

static const Shape shapes[] = {
    {"solid cube", solid_cube},       {"wire cube", wire_cube},         {"solid sphere", solid_sphere},
    {"wire sphere", wire_sphere},     {"solid cone", solid_cone},       {"wire cone", wire_cone},
    {"solid cylinder", solid_cylinder}, {"wire cylinder", wire_cylinder}, {"solid torus", solid_torus},
    {"wire torus", wire_torus},       {"solid teapot", solid_teapot},   {"wire teapot", wire_teapot},
    {"solid icosahedron", solid_icosa}, {"wire dodecahedron", wire_dodeca},
};

static void display(void)
{
    static const GLfloat pos[4] = {1.3f, 2.1f, 3.7f, 0.0f};
    int i, n = (int)(sizeof shapes / sizeof shapes[0]);
    glClearColor(0.1f, 0.15f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.0, 2.0, -2.0, 2.0, -2.0, 2.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glViewport(0, 0, W, H);
    log_state("start");
    for (i = 0; i < n; i++) {
        glPushMatrix();
        /* A 4 x 4 grid, cells 1 unit wide, shapes at the centres. */
        glTranslatef(-1.5f + (float)(i % 4), 1.5f - (float)(i / 4), 0.0f);
        glRotatef(27.0f, 1.0f, 0.4f, 0.0f);
        set_current(i + 1);
        shapes[i].draw();
        log_state(shapes[i].name);
        glPopMatrix();
    }
    exit(0);
}

int main(int argc, char **argv)
{
    return glut_test_main(argc, argv, "glut_current_state", W, H, GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH, display);
}
