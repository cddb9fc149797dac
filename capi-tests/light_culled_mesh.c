/* A lit closed mesh (a bumpy sphere of shared vertices, GL_TRIANGLES from
 * glDrawElements) under face culling: culling decides which triangles are
 * drawn, and every vertex of a drawn triangle is lit exactly as without
 * culling, also where a drawn triangle shares vertices with culled ones and
 * where triangles are clipped. Four 64x64 panels (bottom left, bottom
 * right, top left, top right):
 *  0: GL_BACK culled, smooth, two lights (one positional with specular);
 *  1: GL_FRONT culled (the inside of the far half shows), flat shading,
 *     two-sided lighting;
 *  2: GL_BACK culled, the sphere cut by the near plane (clipped
 *     triangles), from a display list compiled from the glDrawElements;
 *  3: GL_FRONT_AND_BACK culled (nothing), then the sphere drawn with
 *     culling off and GL_CW as front face over it with depth test GL_LESS. */

#include "common.h"
#include <math.h>

#define SLICES 14
#define STACKS 9
#define NVERT ((SLICES + 1) * (STACKS + 1))
#define NIDX (SLICES * STACKS * 6)

static GLfloat pos[NVERT][3], nrm[NVERT][3];
static GLuint idx[NIDX];

static void build(void)
{
    int i, j, k = 0;
    for (j = 0; j <= STACKS; j++) {
        double v = 3.14159265358979 * j / STACKS;
        for (i = 0; i <= SLICES; i++) {
            double u = 2.0 * 3.14159265358979 * i / SLICES;
            double r = 1.0 + 0.08 * sin(3.0 * u) * sin(2.0 * v);
            GLfloat *p = pos[j * (SLICES + 1) + i], *n = nrm[j * (SLICES + 1) + i];
            n[0] = (GLfloat)(sin(v) * cos(u));
            n[1] = (GLfloat)cos(v);
            n[2] = (GLfloat)(sin(v) * sin(u));
            p[0] = (GLfloat)(r * n[0]);
            p[1] = (GLfloat)(r * n[1]);
            p[2] = (GLfloat)(r * n[2]);
        }
    }
    for (j = 0; j < STACKS; j++)
        for (i = 0; i < SLICES; i++) {
            GLuint a = j * (SLICES + 1) + i, b = a + 1, c = a + SLICES + 1, d = c + 1;
            /* Counter-clockwise seen from outside. */
            idx[k++] = a, idx[k++] = b, idx[k++] = d;
            idx[k++] = a, idx[k++] = d, idx[k++] = c;
        }
}

static void panel(int px, int py, double z)
{
    glViewport(px * 64, py * 64, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.55, 0.55, -0.55, 0.55, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0371f, -0.0213f, (GLfloat)z);
    glRotatef(27.0f, 1.0f, 0.2f, 0.0f);
    glRotatef(-33.0f, 0.0f, 1.0f, 0.0f);
}

int main(int argc, char **argv)
{
    GLfloat l0[4] = {1.5f, 2.0f, 3.0f, 1.0f}, l1[4] = {-1.0f, 0.3f, 0.6f, 0.0f};
    GLfloat d0[4] = {0.9f, 0.8f, 0.6f, 1.0f}, d1[4] = {0.3f, 0.4f, 0.8f, 1.0f};
    GLfloat spec[4] = {1, 1, 1, 1}, back_dif[4] = {0.2f, 0.8f, 0.3f, 1.0f};
    GLuint list;
    test_init(argc, argv, 128, 128);
    build();
    glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glLightfv(GL_LIGHT0, GL_POSITION, l0);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, d0);
    glLightfv(GL_LIGHT0, GL_SPECULAR, spec);
    glLightfv(GL_LIGHT1, GL_POSITION, l1);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, d1);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0f);
    glMaterialfv(GL_BACK, GL_DIFFUSE, back_dif);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glVertexPointer(3, GL_FLOAT, 0, pos);
    glNormalPointer(GL_FLOAT, 0, nrm);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnable(GL_CULL_FACE);

    /* 0: back faces culled, smooth. */
    panel(0, 0, -3.2);
    glCullFace(GL_BACK);
    glDrawElements(GL_TRIANGLES, NIDX, GL_UNSIGNED_INT, idx);
    log_printf("panel 0: error 0x%x\n", glGetError());

    /* 1: front faces culled, flat, two-sided lighting. */
    panel(1, 0, -3.2);
    glCullFace(GL_FRONT);
    glShadeModel(GL_FLAT);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glDrawElements(GL_TRIANGLES, NIDX, GL_UNSIGNED_INT, idx);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    glShadeModel(GL_SMOOTH);
    log_printf("panel 1: error 0x%x\n", glGetError());

    /* 2: back faces culled, cut by the near plane, from a display list. */
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glDrawElements(GL_TRIANGLES, NIDX, GL_UNSIGNED_INT, idx);
    glEndList();
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    panel(0, 1, -1.83);
    glCullFace(GL_BACK);
    glCallList(list);
    log_printf("panel 2: error 0x%x\n", glGetError());

    /* 3: everything culled, then drawn unculled with the other winding. */
    panel(1, 1, -3.2);
    glCullFace(GL_FRONT_AND_BACK);
    glCallList(list);
    glDisable(GL_CULL_FACE);
    glFrontFace(GL_CW);
    glCallList(list);
    glFrontFace(GL_CCW);
    log_printf("panel 3: error 0x%x\n", glGetError());
    {
        GLint mode = 0;
        glGetIntegerv(GL_CULL_FACE_MODE, &mode);
        log_printf("cull face mode: 0x%x, culling %d\n", (unsigned)mode, (int)glIsEnabled(GL_CULL_FACE));
    }
    finish_frame();
    return test_finish();
}
