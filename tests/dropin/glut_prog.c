/* tests/dropin.rs: a GLUT program built against freeglut's and Mesa's
 * headers and libraries (-lglut -lGLU -lGL), or against swgl's. Under swgl
 * (headless) it writes its first frame to SWGL_OUTPUT: a lit teapot, a
 * wire torus, bitmap text through the GLUT_BITMAP_* font handles (data
 * symbols of the GLUT library: in a program built against freeglut they are
 * copy-relocated into the executable) and stroke text; it prints the
 * renderer and the bitmap text's width. */
#include <GL/freeglut.h>
#include <stdio.h>

static void display(void)
{
    static const GLfloat pos[4] = {1.0f, 2.0f, 3.0f, 0.0f};
    const unsigned char *s = (const unsigned char *)"swgl 123";
    printf("renderer: %s\n", (const char *)glGetString(GL_RENDERER));
    printf("bitmap width: %d %d\n", glutBitmapLength(GLUT_BITMAP_9_BY_15, s),
           glutBitmapLength(GLUT_BITMAP_HELVETICA_12, s));
    printf("stroke width: %d\n", glutStrokeLength(GLUT_STROKE_ROMAN, s));
    glClearColor(0.2f, 0.2f, 0.25f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, 1.0, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.5, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glutSolidTeapot(0.8);
    glDisable(GL_LIGHTING);
    glColor3f(1.0f, 1.0f, 0.0f);
    glutWireTorus(0.1, 1.3, 6, 20);
    glDisable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, 128.0, 0.0, 128.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(1.0f, 1.0f, 1.0f);
    glRasterPos2i(4, 110);
    glutBitmapString(GLUT_BITMAP_9_BY_15, (const unsigned char *)"swgl 123");
    glRasterPos2i(4, 95);
    glutBitmapString(GLUT_BITMAP_HELVETICA_12, (const unsigned char *)"Helvetica");
    glTranslatef(4.0f, 4.0f, 0.0f);
    glScalef(0.1f, 0.1f, 0.1f);
    glutStrokeString(GLUT_STROKE_ROMAN, (const unsigned char *)"Roman");
    printf("error: 0x%x\n", glGetError());
    fflush(stdout);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(128, 128);
    glutCreateWindow("dropin");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
