/* swgl: freeglut_ext.h is <GL/freeglut.h>. */
#include <GL/freeglut.h>
