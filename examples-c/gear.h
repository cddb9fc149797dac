/* gear.h - a toothed gear as glBegin/glEnd quads, for display lists.
 *
 * Shared by examples-c/gears.c and benches/scenes/gears.c. The gear lies
 * in the z = 0 plane around the z axis, `width` thick. Each of the `teeth`
 * teeth takes one pitch angle p: a rising flank over p/4 from the root
 * circle (radius outer - depth/2) to the tip circle (outer + depth/2), the
 * tip land over p/4, a falling flank over p/4 and the root land over the
 * last p/4. Faces: the front (normal +z) and back (-z) rings with their
 * teeth, the outside band (flanks and lands, one normal per quad: meant
 * for GL_FLAT), the hole's cylinder (normals towards the axis). */
#ifndef GEAR_H
#define GEAR_H

#include <GL/gl.h>
#include <math.h>

/* The corner angles of tooth i: root start, tip start, tip end, root end. */
static void gear_tooth_angles(int i, int teeth, float a[4])
{
    float p = 2.0f * 3.14159265f / (float)teeth;
    int k;
    for (k = 0; k < 4; k++)
        a[k] = (float)i * p + (float)k * p * 0.25f;
}

/* One flat face (z = zf, normal sign s = +1 front, -1 back): the ring
 * between the hole and the root circle, then the teeth. */
static void gear_face(float inner, float root, float tip, float zf, float s, int teeth)
{
    int i;
    float a[4];
    glNormal3f(0.0f, 0.0f, s);
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= teeth; i++) {
        float t = 2.0f * 3.14159265f * (float)i / (float)teeth;
        /* Counter-clockwise seen from the side the normal points to. */
        if (s > 0) {
            glVertex3f(inner * cosf(t), inner * sinf(t), zf);
            glVertex3f(root * cosf(t), root * sinf(t), zf);
        } else {
            glVertex3f(root * cosf(t), root * sinf(t), zf);
            glVertex3f(inner * cosf(t), inner * sinf(t), zf);
        }
    }
    glEnd();
    glBegin(GL_QUADS);
    for (i = 0; i < teeth; i++) {
        float r[4] = {root, tip, tip, root};
        int k;
        gear_tooth_angles(i, teeth, a);
        for (k = 0; k < 4; k++) {
            int j = s > 0 ? k : 3 - k;
            glVertex3f(r[j] * cosf(a[j]), r[j] * sinf(a[j]), zf);
        }
    }
    glEnd();
}

/* Builds the gear. */
static void gear(float inner, float outer, float width, int teeth, float depth)
{
    float root = outer - depth * 0.5f, tip = outer + depth * 0.5f;
    float zf = width * 0.5f, zb = -width * 0.5f;
    float a[4];
    int i, k;

    gear_face(inner, root, tip, zf, 1.0f, teeth);
    gear_face(inner, root, tip, zb, -1.0f, teeth);

    /* The outside band: four quads per tooth, each with its outward normal. */
    glBegin(GL_QUADS);
    for (i = 0; i < teeth; i++) {
        float r[5] = {root, tip, tip, root, root}, ang[5];
        gear_tooth_angles(i, teeth, a);
        for (k = 0; k < 4; k++)
            ang[k] = a[k];
        ang[4] = a[0] + (a[3] - a[0]) * (4.0f / 3.0f); /* the next tooth's root start */
        for (k = 0; k < 4; k++) {
            float x0 = r[k] * cosf(ang[k]), y0 = r[k] * sinf(ang[k]);
            float x1 = r[k + 1] * cosf(ang[k + 1]), y1 = r[k + 1] * sinf(ang[k + 1]);
            /* Outward: the edge direction turned clockwise by 90 degrees. */
            glNormal3f(y1 - y0, x0 - x1, 0.0f);
            glVertex3f(x0, y0, zb);
            glVertex3f(x1, y1, zb);
            glVertex3f(x1, y1, zf);
            glVertex3f(x0, y0, zf);
        }
    }
    glEnd();

    /* The hole. */
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= teeth; i++) {
        float t = 2.0f * 3.14159265f * (float)i / (float)teeth;
        glNormal3f(-cosf(t), -sinf(t), 0.0f);
        glVertex3f(inner * cosf(t), inner * sinf(t), zb);
        glVertex3f(inner * cosf(t), inner * sinf(t), zf);
    }
    glEnd();
}

/* Three meshing gears (red, green, blue) compiled into lists[0..2]. */
static void gear_lists(GLuint lists[3])
{
    static const float colors[3][4] = {{0.8f, 0.1f, 0.0f, 1.0f}, {0.0f, 0.8f, 0.2f, 1.0f}, {0.2f, 0.2f, 1.0f, 1.0f}};
    static const float shape[3][5] = {{1.0f, 4.0f, 1.0f, 20, 0.7f}, {0.5f, 2.0f, 2.0f, 10, 0.7f}, {1.3f, 2.0f, 0.5f, 10, 0.7f}};
    int g;
    for (g = 0; g < 3; g++) {
        lists[g] = glGenLists(1);
        glNewList(lists[g], GL_COMPILE);
        glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, colors[g]);
        gear(shape[g][0], shape[g][1], shape[g][2], (int)shape[g][3], shape[g][4]);
        glEndList();
    }
}

/* The lighting, shading and projection the gears are drawn with, for a
 * viewport of aspect w / h. */
static void gear_setup(int w, int h)
{
    static const float light[4] = {5.0f, 5.0f, 10.0f, 0.0f};
    float aspect = (float)w / (float)h;
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_CULL_FACE);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
    glShadeModel(GL_FLAT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-aspect, aspect, -1.0, 1.0, 5.0, 60.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -40.0f);
}

/* Draws the three gears turned by `angle` degrees (the small ones turn
 * twice as fast the other way), the scene tilted by (view_x, view_y). */
static void gear_draw(const GLuint lists[3], float angle, float view_x, float view_y)
{
    glPushMatrix();
    glRotatef(view_x, 1.0f, 0.0f, 0.0f);
    glRotatef(view_y, 0.0f, 1.0f, 0.0f);

    glPushMatrix();
    glTranslatef(-3.0f, -2.0f, 0.0f);
    glRotatef(angle, 0.0f, 0.0f, 1.0f);
    glCallList(lists[0]);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(3.1f, -2.0f, 0.0f);
    glRotatef(-2.0f * angle - 8.0f, 0.0f, 0.0f, 1.0f);
    glCallList(lists[1]);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(-3.1f, 4.2f, 0.0f);
    glRotatef(-2.0f * angle - 24.0f, 0.0f, 0.0f, 1.0f);
    glCallList(lists[2]);
    glPopMatrix();

    glPopMatrix();
}

#endif
