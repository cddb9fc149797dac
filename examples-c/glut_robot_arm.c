/* render.sh: glut SWGL_FRAMES=8 SWGL_KEYS=1:s,2:s,3:e,4:e,5:e,6:f,7:f
 *
 * glut_robot_arm.c: a hierarchy of joints on the matrix stack, driven by
 * the keyboard, as a GLUT program.
 *
 * The arm is three boxes: upper arm, forearm and a two-finger hand. Each
 * joint is "translate to the joint, rotate, translate to the middle of the
 * part, draw the part (scaled in a pushed matrix so that the scale does
 * not reach the children)". Moving the shoulder moves everything after it;
 * moving the elbow only the forearm and the hand.
 *
 * Keys: s/S shoulder, e/E elbow, f/F fingers, Esc quits. Headless under
 * swgl, SWGL_KEYS scripts the key presses (render.sh: two shoulder steps,
 * three elbow steps, the fingers opened) and the last frame is the image.
 * Written for freeglut; compiles unchanged against swgl. */
#include <GL/glut.h>
#include <stdlib.h>

static int shoulder = -20, elbow = 10, fingers = 10;

/* A box of size sx x sy x sz whose left face is at the current origin. */
static void part(float sx, float sy, float sz, float r, float g, float b)
{
    GLfloat c[4] = {r, g, b, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, c);
    glPushMatrix();
    glTranslatef(sx / 2.0f, 0.0f, 0.0f);
    glScalef(sx, sy, sz);
    glutSolidCube(1.0);
    glPopMatrix();
}

static void display(void)
{
    static const GLfloat light[4] = {-2.0f, 4.0f, 5.0f, 0.0f};
    int i;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    gluLookAt(0.5, 1.6, 7.0, 0.4, 1.0, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    /* The base. */
    glPushMatrix();
    glTranslatef(-1.0f, -0.6f, 0.0f);
    glScalef(1.2f, 0.4f, 1.2f);
    glTranslatef(-0.5f, 0.0f, 0.0f);
    part(1.0f, 1.0f, 1.0f, 0.4f, 0.4f, 0.45f);
    glPopMatrix();
    /* Shoulder -> upper arm. */
    glTranslatef(-1.0f, 0.0f, 0.0f);
    glRotatef((GLfloat)shoulder, 0.0f, 0.0f, 1.0f);
    part(2.0f, 0.4f, 0.8f, 0.9f, 0.5f, 0.1f);
    /* Elbow -> forearm. */
    glTranslatef(2.0f, 0.0f, 0.0f);
    glRotatef((GLfloat)elbow, 0.0f, 0.0f, 1.0f);
    part(1.6f, 0.3f, 0.6f, 0.2f, 0.6f, 0.9f);
    /* Wrist -> two fingers, opening symmetrically. */
    glTranslatef(1.6f, 0.0f, 0.0f);
    for (i = -1; i <= 1; i += 2) {
        glPushMatrix();
        glTranslatef(0.0f, 0.1f * (float)i, 0.0f);
        glRotatef((GLfloat)(i * fingers), 0.0f, 0.0f, 1.0f);
        part(0.6f, 0.1f, 0.3f, 0.9f, 0.9f, 0.2f);
        glPopMatrix();
    }
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, (double)w / (h > 0 ? h : 1), 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case 's': shoulder = (shoulder + 15) % 360; break;
    case 'S': shoulder = (shoulder - 15) % 360; break;
    case 'e': elbow = (elbow + 20) % 360; break;
    case 'E': elbow = (elbow - 20) % 360; break;
    case 'f': if (fingers < 60) fingers += 15; break;
    case 'F': if (fingers > 0) fingers -= 15; break;
    case 27: exit(0);
    }
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(480, 360);
    glutCreateWindow("glut_robot_arm: a hierarchy of joints");
    glClearColor(0.85f, 0.88f, 0.92f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE); /* the parts are scaled */
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
