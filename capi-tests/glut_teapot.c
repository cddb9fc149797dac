/* capi-test: glut
 * glut_teapot: glutSolidTeapot, lit (a directional light with specular
 * highlights), depth tested, in 64 x 64, no face culling: freeglut 3.4's
 * teapot triangles are clockwise seen from outside (against their normals)
 * and it leaves glFrontFace alone, so culling back faces would keep the
 * inside (glut_teapot_feedback.c checks that). */
#include "glut_common.h"

#define W 64
#define H 64

static void display(void)
{
    static const GLfloat pos[4] = {1.3f, 2.1f, 3.7f, 0.0f};
    static const GLfloat diffuse[4] = {0.9f, 0.7f, 0.3f, 1.0f};
    static const GLfloat specular[4] = {0.6f, 0.6f, 0.6f, 1.0f};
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
    glViewport(0, 0, W, H);
    glRotatef(23.7f, 1.0f, 0.3f, 0.0f);
    glRotatef(-31.3f, 0.0f, 1.0f, 0.2f);
    glutSolidTeapot(0.75);
    write_window_image(W, H);
    log_printf("error: 0x%x\n", glGetError());
    exit(0);
}

int main(int argc, char **argv)
{
    return glut_test_main(argc, argv, "glut_teapot", W, H, GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH, display);
}
