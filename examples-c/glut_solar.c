/* render.sh: glut SWGL_FRAMES=24 SWGL_KEYS=8:d,12:d,16:y
 *
 * glut_solar.c: transformations on the matrix stack, as a GLUT program.
 *
 * A sun, a planet with a tilted orbit and a moon around the planet. Each body
 * is placed by composing transformations on the modelview stack:
 *
 *     sun:    R(spin)
 *     planet: R(year) · T(orbit radius) · R(day)        (pushed, then popped)
 *     moon:   R(year) · T(orbit) · R(month) · T(moon radius)
 *
 * The order matters: rotating before translating moves a body along its
 * orbit; translating before rotating would spin it in place. glPushMatrix
 * saves the planet's frame so that the moon is placed relative to it.
 *
 * A timer advances the clock every 40 ms (glutTimerFunc); the keys d/D step
 * the planet's day, y/Y its year; Esc quits. Headless under swgl, frames go
 * to SWGL_OUTPUT (render.sh renders frame 23 with a few scripted keys).
 * Written for freeglut; compiles unchanged against swgl. */
#include <GL/glut.h>
#include <stdlib.h>

static int year, day, month;

static void body(double radius, float r, float g, float b)
{
    GLfloat c[4] = {r, g, b, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, c);
    glutSolidSphere(radius, 24, 16);
}

static void display(void)
{
    static const GLfloat sun_light[4] = {0.0f, 0.0f, 0.0f, 1.0f}; /* at the sun */
    static const GLfloat glow[4] = {0.9f, 0.7f, 0.2f, 1.0f}, none[4] = {0, 0, 0, 1};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    gluLookAt(0.0, 3.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, sun_light);

    /* The sun glows (emission) and spins slowly. */
    glPushMatrix();
    glRotatef((GLfloat)day / 4.0f, 0.0f, 1.0f, 0.0f);
    glMaterialfv(GL_FRONT, GL_EMISSION, glow);
    body(1.0, 1.0f, 0.8f, 0.3f);
    glMaterialfv(GL_FRONT, GL_EMISSION, none);
    glPopMatrix();

    /* The planet: around the sun on a tilted orbit, then around its own axis. */
    glPushMatrix();
    glRotatef(10.0f, 0.0f, 0.0f, 1.0f);
    glRotatef((GLfloat)year, 0.0f, 1.0f, 0.0f);
    glTranslatef(3.0f, 0.0f, 0.0f);
    glPushMatrix();
    glRotatef((GLfloat)day, 0.0f, 1.0f, 0.0f);
    body(0.35, 0.2f, 0.4f, 1.0f);
    glPopMatrix();
    /* The moon, in the planet's frame. */
    glRotatef((GLfloat)month, 0.0f, 1.0f, 0.0f);
    glTranslatef(0.7f, 0.0f, 0.0f);
    body(0.1, 0.8f, 0.8f, 0.8f);
    glPopMatrix();

    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)w / (h > 0 ? h : 1), 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

static void tick(int value)
{
    (void)value;
    year = (year + 2) % 360;
    day = (day + 10) % 360;
    month = (month + 6) % 360;
    glutPostRedisplay();
    glutTimerFunc(40, tick, 0);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case 'd': day = (day + 30) % 360; break;
    case 'D': day = (day + 330) % 360; break;
    case 'y': year = (year + 15) % 360; break;
    case 'Y': year = (year + 345) % 360; break;
    case 27: exit(0);
    }
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(480, 360);
    glutCreateWindow("glut_solar: transformations on the matrix stack");
    glClearColor(0.02f, 0.02f, 0.08f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glShadeModel(GL_SMOOTH);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutTimerFunc(40, tick, 0);
    glutMainLoop();
    return 0;
}
