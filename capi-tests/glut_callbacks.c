/* capi-test: glut
 * glut_callbacks: the order of the first callbacks (reshape, visibility, a
 * 0 ms timer, display, idle, a later timer), glutGet and glutDeviceGet
 * values that freeglut fixes, glutLeaveMainLoop returning from glutMainLoop
 * under GLUT_ACTION_CONTINUE_EXECUTION, argv after glutInit removed GLUT's
 * options, menus (stored, never shown). */
#include "glut_common.h"
#include <string.h>

static int n_idle, n_display, n_reshape;

static void reshape(int w, int h)
{
    if (n_reshape++ == 0)
        log_printf("reshape %d %d\n", w, h);
    glViewport(0, 0, w, h);
}

static void display(void)
{
    if (n_display++ == 0) {
        log_printf("display: window %d, size %d %d\n", glutGetWindow(),
                   glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT));
        glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        write_window_image(glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT));
    }
    glutSwapBuffers();
}

static void visibility(int v) { log_printf("visibility %d\n", v); }

static void timer(int v)
{
    log_printf("timer %d\n", v);
    if (v == 2) {
        log_printf("elapsed >= 50: %d\n", glutGet(GLUT_ELAPSED_TIME) >= 50);
        glutLeaveMainLoop();
    }
}

static void idle(void)
{
    if (n_idle++ == 0) {
        log_printf("idle\n");
        glutTimerFunc(50, timer, 2);
    }
}

static void menu(int v) { (void)v; }

int main(int argc, char **argv)
{
    char *args[] = {argv[0], "-geometry", "64x48+5+7", argc > 1 ? argv[1] : ".", "-iconic", "x", NULL};
    int n = 6, i, win, m;
    /* swgl renders headless; enough frames for the timers to fire. */
    setenv("SWGL_FRAMES", "100", 1);
    glutInit(&n, args);
    glut_test_args(argc, argv);
    log_printf("argc after glutInit: %d\n", n);
    for (i = 1; i < n; i++)
        log_printf("argv[%d] %s\n", i, strcmp(args[i], "x") == 0 ? "x" : "outdir");
    log_printf("init state %d, display mode %d, init size %d %d, init pos %d %d\n",
               glutGet(GLUT_INIT_STATE), glutGet(GLUT_INIT_DISPLAY_MODE),
               glutGet(GLUT_INIT_WINDOW_WIDTH), glutGet(GLUT_INIT_WINDOW_HEIGHT),
               glutGet(GLUT_INIT_WINDOW_X), glutGet(GLUT_INIT_WINDOW_Y));
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(96, 72);
    log_printf("display mode %d, possible %d\n", glutGet(GLUT_INIT_DISPLAY_MODE), glutGet(GLUT_DISPLAY_MODE_POSSIBLE));
    win = glutCreateWindow("glut_callbacks");
    log_printf("window %d current %d\n", win, glutGetWindow());
    log_printf("size %d %d, double %d, rgba %d, depth >= 16: %d, red %d, accum %d, version %d\n",
               glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT),
               glutGet(GLUT_WINDOW_DOUBLEBUFFER), glutGet(GLUT_WINDOW_RGBA),
               glutGet(GLUT_WINDOW_DEPTH_SIZE) >= 16, glutGet(GLUT_WINDOW_RED_SIZE),
               glutGet(GLUT_WINDOW_ACCUM_RED_SIZE), glutGet(GLUT_VERSION));
    log_printf("keyboard %d, mouse %d, spaceball %d, tablet %d\n",
               glutDeviceGet(GLUT_HAS_KEYBOARD), glutDeviceGet(GLUT_HAS_MOUSE),
               glutDeviceGet(GLUT_HAS_SPACEBALL), glutDeviceGet(GLUT_HAS_TABLET));
    m = glutCreateMenu(menu);
    glutAddMenuEntry("one", 1);
    glutAddMenuEntry("two", 2);
    glutAttachMenu(GLUT_RIGHT_BUTTON);
    log_printf("menu %d current %d, items %d\n", m, glutGetMenu(), glutGet(GLUT_MENU_NUM_ITEMS));
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutVisibilityFunc(visibility);
    glutIdleFunc(idle);
    glutTimerFunc(0, timer, 1);
    glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_CONTINUE_EXECUTION);
    glutMainLoop();
    log_printf("glutMainLoop returned\n");
    return 0;
}
