/*
 * lit_mesh - per-vertex lighting: a deformed sphere of 200,000 triangles
 * (250 stacks x 400 slices, one GL_TRIANGLE_STRIP per stack, ~200,000
 * glNormal3f + glVertex3f calls per frame), smooth shaded, depth tested,
 * perspective, rotating. Two lights, both with a specular term (material
 * shininess 30): light 0 positional with constant + linear + quadratic
 * attenuation and a spot cone (cutoff 16 degrees, exponent 40) that covers
 * part of the mesh; light 1 directional. Measures the lighting equation
 * per vertex on top of the immediate-mode path of smalltris.
 */
#define SCENE_NAME "lit_mesh"
#define SCENE_DEFAULT_FRAMES 10
#include "bench_common.h"

#define STACKS 250
#define SLICES 400
#define NV ((STACKS + 1) * (SLICES + 1))

static float *pos; /* NV * xyz, unit-ish sphere */
static float *nrm; /* NV * xyz, unit normals */

/* The surface: a sphere with radial bumps that vanish at the poles. */
static void surface(float th, float ph, float p[3])
{
    float st = sinf(th);
    float r = 1.0f + 0.06f * st * st * sinf(7.0f * ph) * cosf(5.0f * th)
              + 0.03f * sinf(13.0f * th + 3.0f * ph);
    p[0] = r * st * cosf(ph);
    p[1] = r * cosf(th);
    p[2] = r * st * sinf(ph);
}

static void scene_init(int width, int height)
{
    int i, j;
    pos = malloc(sizeof(float) * 3 * NV);
    nrm = malloc(sizeof(float) * 3 * NV);
    if (!pos || !nrm) {
        fprintf(stderr, "lit_mesh: out of memory\n");
        exit(1);
    }
    for (j = 0; j <= STACKS; j++)
        for (i = 0; i <= SLICES; i++) {
            const float e = 1e-3f;
            float th = 3.14159265f * j / STACKS, ph = 6.2831853f * i / SLICES;
            float *p = pos + 3 * (j * (SLICES + 1) + i), *n = nrm + 3 * (j * (SLICES + 1) + i);
            float a[3], b[3], c[3], d[3], du[3], dv[3], len;
            surface(th, ph, p);
            /* Normal = d/dphi x d/dtheta by central differences (outward). */
            surface(th, ph - e, a);
            surface(th, ph + e, b);
            surface(th - e, ph, c);
            surface(th + e, ph, d);
            du[0] = b[0] - a[0]; du[1] = b[1] - a[1]; du[2] = b[2] - a[2];
            dv[0] = d[0] - c[0]; dv[1] = d[1] - c[1]; dv[2] = d[2] - c[2];
            n[0] = du[1] * dv[2] - du[2] * dv[1];
            n[1] = du[2] * dv[0] - du[0] * dv[2];
            n[2] = du[0] * dv[1] - du[1] * dv[0];
            len = sqrtf(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
            if (len < 1e-12f || j == 0 || j == STACKS) { /* poles: radial */
                n[0] = 0.0f; n[1] = j == 0 ? 1.0f : -1.0f; n[2] = 0.0f;
            } else {
                n[0] /= len; n[1] /= len; n[2] /= len;
            }
        }

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5 * width / height, 0.5 * width / height, -0.5, 0.5, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);

    /* Lights in eye coordinates (identity modelview). */
    {
        static const GLfloat l0_pos[4] = {1.6f, 1.4f, 0.0f, 1.0f};
        static const GLfloat l0_dir[3] = {-1.6f, -1.4f, -3.0f}; /* at the centre */
        static const GLfloat l0_col[4] = {1.0f, 0.9f, 0.75f, 1.0f};
        static const GLfloat l1_dir[4] = {-1.0f, 0.6f, 0.8f, 0.0f};
        static const GLfloat l1_dif[4] = {0.25f, 0.3f, 0.5f, 1.0f};
        static const GLfloat l1_spec[4] = {0.4f, 0.4f, 0.5f, 1.0f};
        static const GLfloat ambient[4] = {0.08f, 0.08f, 0.08f, 1.0f};
        static const GLfloat mat_dif[4] = {0.75f, 0.6f, 0.45f, 1.0f};
        static const GLfloat mat_spec[4] = {0.7f, 0.7f, 0.7f, 1.0f};
        glLightfv(GL_LIGHT0, GL_POSITION, l0_pos);
        glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, l0_dir);
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 16.0f);
        glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 40.0f);
        glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.6f);
        glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.08f);
        glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.02f);
        glLightfv(GL_LIGHT0, GL_DIFFUSE, l0_col);
        glLightfv(GL_LIGHT0, GL_SPECULAR, l0_col);
        glLightfv(GL_LIGHT1, GL_POSITION, l1_dir);
        glLightfv(GL_LIGHT1, GL_DIFFUSE, l1_dif);
        glLightfv(GL_LIGHT1, GL_SPECULAR, l1_spec);
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
        glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, mat_dif);
        glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, mat_spec);
        glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0f);
        glEnable(GL_LIGHT0);
        glEnable(GL_LIGHT1);
        glEnable(GL_LIGHTING);
    }
}

static void scene_frame(int frame)
{
    int i, j;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -3.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(15.0f + 3.0f * (float)frame, 0.0f, 1.0f, 0.0f);
    for (j = 0; j < STACKS; j++) {
        const float *p0 = pos + 3 * (j * (SLICES + 1)), *n0 = nrm + 3 * (j * (SLICES + 1));
        const float *p1 = p0 + 3 * (SLICES + 1), *n1 = n0 + 3 * (SLICES + 1);
        glBegin(GL_TRIANGLE_STRIP);
        for (i = 0; i <= SLICES; i++) {
            glNormal3f(n1[3 * i], n1[3 * i + 1], n1[3 * i + 2]);
            glVertex3f(p1[3 * i], p1[3 * i + 1], p1[3 * i + 2]);
            glNormal3f(n0[3 * i], n0[3 * i + 1], n0[3 * i + 2]);
            glVertex3f(p0[3 * i], p0[3 * i + 1], p0[3 * i + 2]);
        }
        glEnd();
    }
}
