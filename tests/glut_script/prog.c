/* tests/glut_script.rs: logs every callback headless GLUT delivers, with the
 * frame it comes in and the virtual clock, under SWGL_KEYS / SWGL_MOUSE /
 * SWGL_FRAMES / SWGL_FRAME_MS. */
#include <GL/freeglut.h>
#include <stdio.h>

static int frame;

static void display(void)
{
    printf("%d display t=%d\n", frame, glutGet(GLUT_ELAPSED_TIME));
    frame++;
    glClear(GL_COLOR_BUFFER_BIT);
    glutSwapBuffers();
}
static void reshape(int w, int h) { printf("%d reshape %d %d\n", frame, w, h); }
static void key(unsigned char k, int x, int y) { printf("%d key %d at %d,%d mod %d\n", frame, k, x, y, glutGetModifiers()); }
static void key_up(unsigned char k, int x, int y) { printf("%d key up %d at %d,%d\n", frame, k, x, y); }
static void special(int k, int x, int y) { printf("%d special %d at %d,%d mod %d\n", frame, k, x, y, glutGetModifiers()); }
static void special_up(int k, int x, int y) { printf("%d special up %d at %d,%d\n", frame, k, x, y); }
static void mouse(int b, int s, int x, int y) { printf("%d mouse %d %s at %d,%d\n", frame, b, s == GLUT_DOWN ? "down" : "up", x, y); }
static void motion(int x, int y) { printf("%d motion %d,%d\n", frame, x, y); }
static void passive(int x, int y) { printf("%d passive %d,%d\n", frame, x, y); }
static void entry(int s) { printf("%d entry %s\n", frame, s == GLUT_ENTERED ? "entered" : "left"); }
static void timer(int v)
{
    printf("%d timer %d t=%d\n", frame, v, glutGet(GLUT_ELAPSED_TIME));
    if (v == 1)
        glutTimerFunc(50, timer, 2);
}
static void idle(void) { printf("%d idle\n", frame - 1); }

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE);
    glutInitWindowSize(64, 48);
    glutCreateWindow("script");
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(key);
    glutKeyboardUpFunc(key_up);
    glutSpecialFunc(special);
    glutSpecialUpFunc(special_up);
    glutMouseFunc(mouse);
    glutMotionFunc(motion);
    glutPassiveMotionFunc(passive);
    glutEntryFunc(entry);
    glutIdleFunc(idle);
    glutTimerFunc(100, timer, 1);
    glutTimerFunc(0, timer, 0);
    glutMainLoop();
    return 0;
}
