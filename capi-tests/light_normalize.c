/* GL_NORMALIZE and GL_RESCALE_NORMAL (GL 1.2). Nine 48x48 panels: the
 * columns are neither / GL_NORMALIZE / GL_RESCALE_NORMAL, the rows (bottom
 * to top) a sphere of radius 0.6 under glScalef(2, 2, 2) (transformed
 * normals have length 0.5: rescaling restores unit length), a sphere of
 * radius 0.55 under glScalef(1, 3, 1) (non-uniform: only GL_NORMALIZE gives
 * unit normals; the rescale factor comes from the third row of the inverse
 * modelview, here 1), and a sphere of radius 2.4 under glScalef(0.5, 0.5,
 * 0.5) given normals of length 2 (rescaling undoes the scale but keeps the
 * length of the given normals, GL_NORMALIZE makes them unit). The spheres are
 * triangle strips with the normals given explicitly; a white directional
 * light, diffuse + specular. The log has the enables. */
#include "common.h"

#ifndef GL_RESCALE_NORMAL
#define GL_RESCALE_NORMAL 0x803A
#endif

static void sphere(float r, float nlen)
{
    const int stacks = 14, slices = 22;
    int i, j, k;
    for (j = 0; j < stacks; j++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (i = 0; i <= slices; i++) {
            for (k = 1; k >= 0; k--) {
                double th = 3.14159265358979 * (j + k) / stacks;
                double ph = 2.0 * 3.14159265358979 * i / slices + 0.05;
                float x = (float)(sin(th) * cos(ph)), y = (float)cos(th), z = (float)(sin(th) * sin(ph));
                glNormal3f(x * nlen, y * nlen, z * nlen);
                glVertex3f(x * r, y * r, z * r);
            }
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    static const GLenum modes[3] = {0, GL_NORMALIZE, GL_RESCALE_NORMAL};
    GLfloat v[4];
    int row, col;
    test_init(argc, argv, 144, 144);
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    v[0] = -0.4f;
    v[1] = 0.5f;
    v[2] = 1.0f;
    v[3] = 0.0f;
    glLightfv(GL_LIGHT0, GL_POSITION, v);
    v[0] = v[1] = v[2] = 0.9f;
    v[3] = 1.0f;
    glLightfv(GL_LIGHT0, GL_SPECULAR, v);
    v[0] = 0.2f;
    v[1] = 0.6f;
    v[2] = 0.9f;
    glMaterialfv(GL_FRONT, GL_DIFFUSE, v);
    v[0] = v[1] = v[2] = 0.6f;
    glMaterialfv(GL_FRONT, GL_SPECULAR, v);
    glMaterialf(GL_FRONT, GL_SHININESS, 16.0f);

    log_printf("initially: GL_NORMALIZE %d GL_RESCALE_NORMAL %d\n", (int)glIsEnabled(GL_NORMALIZE),
               (int)glIsEnabled(GL_RESCALE_NORMAL));
    for (row = 0; row < 3; row++) {
        for (col = 0; col < 3; col++) {
            glViewport(col * 48, row * 48, 48, 48);
            glMatrixMode(GL_PROJECTION);
            glLoadIdentity();
            gluPerspective(40.0, 1.0, 1.0, 20.0);
            glMatrixMode(GL_MODELVIEW);
            glLoadIdentity();
            glTranslatef(0.03f, 0.02f, -5.0f);
            glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
            if (modes[col])
                glEnable(modes[col]);
            if (row == 0) {
                glScalef(2.0f, 2.0f, 2.0f);
                sphere(0.6f, 1.0f);
            } else if (row == 1) {
                glTranslatef(0.0f, 0.0f, -2.0f);
                glScalef(1.0f, 3.0f, 1.0f);
                sphere(0.55f, 1.0f);
            } else {
                glScalef(0.5f, 0.5f, 0.5f);
                sphere(2.4f, 2.0f);
            }
            if (row == 2 && col == 2)
                log_printf("last panel: GL_NORMALIZE %d GL_RESCALE_NORMAL %d\n",
                           (int)glIsEnabled(GL_NORMALIZE), (int)glIsEnabled(GL_RESCALE_NORMAL));
            if (modes[col])
                glDisable(modes[col]);
        }
    }
    glEnable(GL_RESCALE_NORMAL);
    log_printf("GL_RESCALE_NORMAL enabled: %d\n", (int)glIsEnabled(GL_RESCALE_NORMAL));
    glGetBooleanv(GL_RESCALE_NORMAL, (GLboolean *)v);
    log_printf("glGetBooleanv(GL_RESCALE_NORMAL): %d\n", (int)((GLboolean *)v)[0]);
    glDisable(GL_RESCALE_NORMAL);
    log_error("error");
    finish_frame();
    return test_finish();
}
