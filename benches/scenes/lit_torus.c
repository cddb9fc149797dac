/*
 * lit_torus - a 500,000-triangle lit torus (500 x 500 vertices, the grid
 * wrapped around both ways) drawn each frame by one
 * glDrawElements(GL_TRIANGLES, GL_UNSIGNED_INT) from client arrays of
 * positions and normals; two lights with specular (shininess 40): light 0
 * positional with constant + linear + quadratic attenuation, light 1
 * directional; smooth shaded, depth tested, culled, perspective, rotating.
 * With TORUS_VBO defined (lit_torus_vbo.c) the arrays and the indices come
 * from buffer objects instead; with TORUS_LIST (lit_torus_list.c) the draw
 * is compiled into a display list once and called each frame.
 */
#ifndef SCENE_NAME
#define SCENE_NAME "lit_torus"
#endif
#define SCENE_DEFAULT_FRAMES 10
#include "bench_common.h"

#define NU 500
#define NV 500
#define NTRI (2 * NU * NV)

static float *vtx; /* NU * NV * (position xyz, normal xyz), interleaved */
#ifdef TORUS_LIST
static GLuint list;
#endif
static GLuint *idx; /* NTRI * 3 */

static void scene_init(int width, int height)
{
    const float R = 1.0f, r = 0.42f, pi2 = 6.2831853f;
    float aspect = (float)width / (float)height;
    float l0[4] = {2.0f, 2.5f, 3.0f, 1.0f}, l1[4] = {-1.0f, 0.5f, 0.8f, 0.0f};
    float d0[4] = {1.0f, 0.85f, 0.6f, 1.0f}, d1[4] = {0.35f, 0.45f, 0.7f, 1.0f}, spec[4] = {1, 1, 1, 1};
    float amb[4] = {0.25f, 0.2f, 0.15f, 1.0f}, dif[4] = {0.8f, 0.55f, 0.3f, 1.0f};
    int i, j, k = 0;
    vtx = (float *)malloc(sizeof(float) * 6 * NU * NV);
    idx = (GLuint *)malloc(sizeof(GLuint) * 3 * NTRI);
    if (!vtx || !idx) {
        fprintf(stderr, "lit_torus: out of memory\n");
        exit(1);
    }
    for (i = 0; i < NU; i++) {
        float u = pi2 * (float)i / NU;
        for (j = 0; j < NV; j++) {
            float v = pi2 * (float)j / NV, *p = vtx + 6 * (i * NV + j);
            float cx = cosf(u), cy = sinf(u), cv = cosf(v), sv = sinf(v);
            p[0] = (R + r * cv) * cx;
            p[1] = (R + r * cv) * cy;
            p[2] = r * sv;
            p[3] = cv * cx;
            p[4] = cv * cy;
            p[5] = sv;
        }
    }
    for (i = 0; i < NU; i++)
        for (j = 0; j < NV; j++) {
            GLuint a = i * NV + j, b = ((i + 1) % NU) * NV + j;
            GLuint c = ((i + 1) % NU) * NV + (j + 1) % NV, d = i * NV + (j + 1) % NV;
            idx[k++] = a, idx[k++] = b, idx[k++] = c;
            idx[k++] = a, idx[k++] = c, idx[k++] = d;
        }
#ifdef TORUS_VBO
    {
        GLuint bufs[2];
        glGenBuffers(2, bufs);
        glBindBuffer(GL_ARRAY_BUFFER, bufs[0]);
        glBufferData(GL_ARRAY_BUFFER, sizeof(float) * 6 * NU * NV, vtx, GL_STATIC_DRAW);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, bufs[1]);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof(GLuint) * 3 * NTRI, idx, GL_STATIC_DRAW);
        glVertexPointer(3, GL_FLOAT, 6 * sizeof(float), (const GLvoid *)0);
        glNormalPointer(GL_FLOAT, 6 * sizeof(float), (const GLvoid *)(3 * sizeof(float)));
    }
#else
    glVertexPointer(3, GL_FLOAT, 6 * sizeof(float), vtx);
    glNormalPointer(GL_FLOAT, 6 * sizeof(float), vtx + 3);
#endif
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6 * aspect, 0.6 * aspect, -0.6, 0.6, 1.5, 12.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, l0);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, d0);
    glLightfv(GL_LIGHT0, GL_SPECULAR, spec);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.6f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.08f);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.02f);
    glLightfv(GL_LIGHT1, GL_POSITION, l1);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, d1);
    glLightfv(GL_LIGHT1, GL_SPECULAR, d1);
    glMaterialfv(GL_FRONT, GL_AMBIENT, amb);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, dif);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glClearColor(0.05f, 0.05f, 0.08f, 1.0f);
#ifdef TORUS_LIST
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glDrawElements(GL_TRIANGLES, 3 * NTRI, GL_UNSIGNED_INT, idx);
    glEndList();
#endif
}

static void scene_frame(int frame)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glTranslatef(0.0f, 0.0f, -4.2f);
    glRotatef(25.0f + 4.0f * (float)frame, 1.0f, 0.3f, 0.1f);
#if defined(TORUS_VBO)
    glDrawElements(GL_TRIANGLES, 3 * NTRI, GL_UNSIGNED_INT, (const GLvoid *)0);
#elif defined(TORUS_LIST)
    glCallList(list);
#else
    glDrawElements(GL_TRIANGLES, 3 * NTRI, GL_UNSIGNED_INT, idx);
#endif
    glPopMatrix();
}
