/* swgl: freeglut_std.h is <GL/glut.h>. */
#include <GL/glut.h>
