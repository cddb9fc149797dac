/* A lit height-field mesh from vertex arrays: glVertexPointer +
 * glNormalPointer + glColorPointer with GL_COLOR_MATERIAL. Four 64x64
 * panels (bottom row left to right, then the top row):
 *  0: glDrawElements(GL_TRIANGLES, GL_UNSIGNED_SHORT), float arrays,
 *     GL_AMBIENT_AND_DIFFUSE tracking RGBA float colours;
 *  1: glDrawArrays(GL_TRIANGLE_STRIP) per row from a strip-ordered copy,
 *     GL_UNSIGNED_BYTE colours tracking GL_DIFFUSE, white specular;
 *  2: one interleaved struct array (stride), GL_SHORT normals of length 1/2
 *     with GL_NORMALIZE, byte colours tracking GL_DIFFUSE, glDrawElements
 *     with GL_UNSIGNED_INT indices, two-sided lighting (the mesh is seen from
 *     below);
 *  3: glArrayElement between glBegin and glEnd with the normal array
 *     disabled (the current normal applies to every vertex), then
 *     glDrawElements of the upper half with a positional light.
 * The log has the current normal after glArrayElement (the current values
 * of enabled arrays are undefined after glDrawArrays/glDrawElements). */
#include "common.h"

#define N 16
#define NV ((N + 1) * (N + 1))

static GLfloat pos[NV][3], nrm[NV][3], col[NV][4];
static GLubyte colb[NV][4];
static GLushort idx16[N * N * 6];
static GLuint idx32[N * N * 6];
static GLfloat strip_pos[N][2 * (N + 1)][3], strip_nrm[N][2 * (N + 1)][3];
static GLubyte strip_col[N][2 * (N + 1)][4];

struct vtx {
    GLfloat p[3];
    GLshort n[3];
    GLubyte c[4];
};
static struct vtx inter[NV];

static void setv(GLfloat *v, float a, float b, float c, float d)
{
    v[0] = a;
    v[1] = b;
    v[2] = c;
    v[3] = d;
}

static void build(void)
{
    int i, j, m, k = 0;
    for (j = 0; j <= N; j++) {
        for (i = 0; i <= N; i++) {
            int v = j * (N + 1) + i;
            float x = -1.0f + 2.0f * i / N + 0.003f, y = -1.0f + 2.0f * j / N + 0.002f;
            float z = 0.3f * sinf(2.3f * x) * cosf(1.9f * y);
            float dzdx = 0.3f * 2.3f * cosf(2.3f * x) * cosf(1.9f * y);
            float dzdy = -0.3f * 1.9f * sinf(2.3f * x) * sinf(1.9f * y);
            float s = 1.0f / sqrtf(dzdx * dzdx + dzdy * dzdy + 1.0f);
            pos[v][0] = x;
            pos[v][1] = y;
            pos[v][2] = z;
            nrm[v][0] = -dzdx * s;
            nrm[v][1] = -dzdy * s;
            nrm[v][2] = s;
            setv(col[v], 0.5f + 0.45f * x, 0.5f + 0.45f * y, 0.6f - 0.3f * x * y, 0.7f + 0.25f * x);
            colb[v][0] = (GLubyte)(255.0f * (0.9f - 0.4f * (x + 1.0f)));
            colb[v][1] = (GLubyte)(255.0f * (0.3f + 0.3f * (y + 1.0f)));
            colb[v][2] = (GLubyte)(255.0f * 0.4f);
            colb[v][3] = 255;
            memcpy(inter[v].p, pos[v], sizeof pos[v]);
            inter[v].n[0] = (GLshort)(16383.0f * nrm[v][0]);
            inter[v].n[1] = (GLshort)(16383.0f * nrm[v][1]);
            inter[v].n[2] = (GLshort)(16383.0f * nrm[v][2]);
            memcpy(inter[v].c, colb[v], 4);
        }
    }
    for (j = 0; j < N; j++) {
        for (i = 0; i < N; i++) {
            int a = j * (N + 1) + i, b = a + 1, c = a + N + 1, d = c + 1;
            int t[6];
            t[0] = a;
            t[1] = b;
            t[2] = d;
            t[3] = a;
            t[4] = d;
            t[5] = c;
            for (m = 0; m < 6; m++) {
                idx16[k + m] = (GLushort)t[m];
                idx32[k + m] = (GLuint)t[m];
            }
            k += 6;
        }
    }
    for (j = 0; j < N; j++) {
        for (i = 0; i <= N; i++) {
            int top = (j + 1) * (N + 1) + i, bot = j * (N + 1) + i;
            memcpy(strip_pos[j][2 * i], pos[top], sizeof pos[top]);
            memcpy(strip_nrm[j][2 * i], nrm[top], sizeof nrm[top]);
            memcpy(strip_col[j][2 * i], colb[top], 4);
            memcpy(strip_pos[j][2 * i + 1], pos[bot], sizeof pos[bot]);
            memcpy(strip_nrm[j][2 * i + 1], nrm[bot], sizeof nrm[bot]);
            memcpy(strip_col[j][2 * i + 1], colb[bot], 4);
        }
    }
}

static void panel(int p, int from_below)
{
    glViewport((p % 2) * 64, (p / 2) * 64, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, 1.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    if (from_below)
        gluLookAt(0.1, -3.2, -2.3, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0);
    else
        gluLookAt(0.1, -3.2, 2.3, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0);
}

int main(int argc, char **argv)
{
    GLfloat v[4];
    int j, k;
    test_init(argc, argv, 128, 128);
    build();
    glClearColor(0.05f, 0.05f, 0.05f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    setv(v, -0.3f, 0.5f, 1.0f, 0.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, v);
    setv(v, 0.9f, 0.9f, 0.9f, 1.0f);
    glLightfv(GL_LIGHT0, GL_SPECULAR, v);
    glEnable(GL_COLOR_MATERIAL);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);

    /* 0: glDrawElements, float arrays, ambient and diffuse. */
    panel(0, 0);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glVertexPointer(3, GL_FLOAT, 0, pos);
    glNormalPointer(GL_FLOAT, 0, nrm);
    glColorPointer(4, GL_FLOAT, 0, col);
    glDrawElements(GL_TRIANGLES, N * N * 6, GL_UNSIGNED_SHORT, idx16);

    /* 1: glDrawArrays per strip, byte colours, diffuse, specular. */
    panel(1, 0);
    glColorMaterial(GL_FRONT_AND_BACK, GL_DIFFUSE);
    setv(v, 0.8f, 0.8f, 0.8f, 1.0f);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, v);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20.0f);
    for (j = 0; j < N; j++) {
        glVertexPointer(3, GL_FLOAT, 0, strip_pos[j]);
        glNormalPointer(GL_FLOAT, 0, strip_nrm[j]);
        glColorPointer(4, GL_UNSIGNED_BYTE, 0, strip_col[j]);
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 2 * (N + 1));
    }

    /* 2: interleaved struct, short normals of length 1/2 normalised,
     * unsigned int indices, seen from below with two-sided lighting. */
    panel(2, 1);
    glColorMaterial(GL_FRONT_AND_BACK, GL_DIFFUSE);
    glEnable(GL_NORMALIZE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glVertexPointer(3, GL_FLOAT, sizeof(struct vtx), inter[0].p);
    glNormalPointer(GL_SHORT, sizeof(struct vtx), inter[0].n);
    glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(struct vtx), inter[0].c);
    glDrawElements(GL_TRIANGLES, N * N * 6, GL_UNSIGNED_INT, idx32);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    glDisable(GL_NORMALIZE);

    /* 3: glArrayElement without the normal array, then the upper half
     * with a positional light. */
    panel(3, 0);
    glDisableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, pos);
    glColorPointer(4, GL_FLOAT, 0, col);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glBegin(GL_TRIANGLES);
    for (k = 0; k < N * N * 3; k++)
        glArrayElement(idx16[k]);
    glEnd();
    glGetFloatv(GL_CURRENT_NORMAL, v);
    log_floats("GL_CURRENT_NORMAL after glArrayElement without a normal array", v, 3);
    glEnableClientState(GL_NORMAL_ARRAY);
    glNormalPointer(GL_FLOAT, 0, nrm);
    glDisable(GL_LIGHT0);
    setv(v, 0.4f, 0.6f, 0.5f, 1.0f);
    glLightfv(GL_LIGHT3, GL_POSITION, v);
    setv(v, 1.0f, 1.0f, 1.0f, 1.0f);
    glLightfv(GL_LIGHT3, GL_DIFFUSE, v);
    glLightfv(GL_LIGHT3, GL_SPECULAR, v);
    glLightf(GL_LIGHT3, GL_LINEAR_ATTENUATION, 0.8f);
    glEnable(GL_LIGHT3);
    glDrawElements(GL_TRIANGLES, N * N * 3, GL_UNSIGNED_SHORT, idx16 + N * N * 3);

    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisable(GL_COLOR_MATERIAL);
    log_error("error");
    finish_frame();
    return test_finish();
}
