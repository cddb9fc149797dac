/* Evaluators (OpenGL 1.5 §5.1): a lit bicubic Bézier patch with
 * GL_AUTO_NORMAL drawn by glEvalMesh2(GL_FILL) (and again from a display
 * list), a rational patch with a colour map as glEvalMesh2(GL_LINE) and
 * GL_POINT, a cubic curve with a colour map by glEvalMesh1, glEvalPoint1
 * and glEvalCoord1 in glBegin/glEnd, a patch with a texture-coordinate map
 * on a texture; the maps, grids, errors and the current values after
 * evaluation are logged. */
#include "common.h"

static const GLfloat patch[4][4][3] = {
    {{-1.5f, -1.5f, 0.0f}, {-0.5f, -1.5f, 0.8f}, {0.5f, -1.5f, -0.4f}, {1.5f, -1.5f, 0.3f}},
    {{-1.5f, -0.5f, 0.6f}, {-0.5f, -0.5f, 1.6f}, {0.5f, -0.5f, 0.9f}, {1.5f, -0.5f, -0.2f}},
    {{-1.5f, 0.5f, -0.3f}, {-0.5f, 0.5f, 0.7f}, {0.5f, 0.5f, 1.4f}, {1.5f, 0.5f, 0.5f}},
    {{-1.5f, 1.5f, 0.2f}, {-0.5f, 1.5f, -0.6f}, {0.5f, 1.5f, 0.4f}, {1.5f, 1.5f, 0.0f}},
};

/* A cubic curve in window units, and its colours. */
static const GLfloat curve[4][3] = {{10, 10, 0}, {40, 70, 0}, {70, -20, 0}, {100, 40, 0}};
static const GLfloat curve_colors[4][4] = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {1, 1, 0, 1}};

static void lit_patch_setup(void)
{
    GLfloat pos[4] = {1, 1, 3, 0}, dif[4] = {0.9f, 0.6f, 0.3f, 1}, spec[4] = {0.5f, 0.5f, 0.5f, 1};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, dif);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    /* Grid rows are strips of (u, v), (u, v + dv), …: clockwise where
     * du x dv (the auto normal) faces the viewer. */
    glFrontFace(GL_CW);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_MAP2_VERTEX_3);
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, 0, 1, 12, 4, &patch[0][0][0]);
}

/* The patch in viewport (x, y, 80, 80). */
static void patch_view(int x, int y)
{
    glViewport(x, y, 80, 80);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2, 2, -2, 2, -4, 4);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(-50, 1, 0, 0);
    glRotatef(20, 0, 0, 1);
}

int main(int argc, char **argv)
{
    GLfloat f[64], cur[4];
    GLdouble d[8];
    GLint iv[4];
    GLuint list;
    int i;
    test_init(argc, argv, 240, 160);
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    /* State: initial maps and grids. */
    glGetMapfv(GL_MAP1_COLOR_4, GL_COEFF, f);
    log_floats("initial MAP1_COLOR_4 coefficients", f, 4);
    glGetMapiv(GL_MAP2_VERTEX_4, GL_ORDER, iv);
    log_printf("initial MAP2_VERTEX_4 order: %d %d\n", iv[0], iv[1]);
    glGetMapdv(GL_MAP2_NORMAL, GL_DOMAIN, d);
    log_printf("initial MAP2_NORMAL domain: %.4f %.4f %.4f %.4f\n", d[0], d[1], d[2], d[3]);
    glGetFloatv(GL_MAP2_GRID_DOMAIN, f);
    log_floats("initial GL_MAP2_GRID_DOMAIN", f, 4);
    glGetIntegerv(GL_MAP2_GRID_SEGMENTS, iv);
    log_printf("initial GL_MAP2_GRID_SEGMENTS: %d %d\n", iv[0], iv[1]);
    glGetIntegerv(GL_MAX_EVAL_ORDER, iv);
    log_printf("GL_MAX_EVAL_ORDER at least 8: %s\n", iv[0] >= 8 ? "yes" : "no");

    /* Errors. */
    glMap1f(0x1234, 0, 1, 3, 4, &curve[0][0]);
    log_error("glMap1f(bad target)");
    glMap1f(GL_MAP1_VERTEX_3, 1, 1, 3, 4, &curve[0][0]);
    log_error("glMap1f(u1 == u2)");
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 2, 4, &curve[0][0]);
    log_error("glMap1f(stride 2)");
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 0, &curve[0][0]);
    log_error("glMap1f(order 0)");
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, 0, 1, 12, 4000, &patch[0][0][0]);
    log_error("glMap2f(vorder 4000)");
    glMapGrid1f(0, 0, 1);
    log_error("glMapGrid1f(0)");
    glMapGrid2f(4, 0, 1, -1, 0, 1);
    log_error("glMapGrid2f(vn -1)");
    glEvalMesh1(GL_FILL, 0, 4);
    log_error("glEvalMesh1(GL_FILL)");
    glEvalMesh2(GL_LINE_STRIP, 0, 4, 0, 4);
    log_error("glEvalMesh2(GL_LINE_STRIP)");
    glGetMapfv(GL_MAP1_VERTEX_3, GL_POINT, f);
    log_error("glGetMapfv(GL_POINT)");
    glBegin(GL_POINTS);
    glMapGrid1f(4, 0, 1);
    glEnd();
    log_error("glMapGrid1f inside glBegin");

    /* 1. The lit patch, glEvalMesh2(GL_FILL) on an 8x6 grid. */
    lit_patch_setup();
    patch_view(0, 80);
    glMapGrid2f(8, 0, 1, 6, 0, 1);
    glEvalMesh2(GL_FILL, 0, 8, 0, 6);
    glGetMapfv(GL_MAP2_VERTEX_3, GL_COEFF, f);
    log_floats("MAP2_VERTEX_3 coefficients (first row)", f, 12);
    glGetFloatv(GL_MAP2_GRID_DOMAIN, f);
    log_floats("GL_MAP2_GRID_DOMAIN", f, 4);

    /* 2. The same from a display list, a sub-grid, and GL_EVAL_BIT. */
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glMapGrid2f(10, 0, 1, 10, 0, 1);
    glEvalMesh2(GL_FILL, 2, 8, 1, 9);
    glEndList();
    patch_view(80, 80);
    glPushAttrib(GL_EVAL_BIT);
    glCallList(list);
    glDisable(GL_AUTO_NORMAL);
    glPopAttrib();
    log_printf("GL_AUTO_NORMAL restored by glPopAttrib: %s\n", glIsEnabled(GL_AUTO_NORMAL) ? "yes" : "no");
    glGetIntegerv(GL_MAP2_GRID_SEGMENTS, iv);
    log_printf("GL_MAP2_GRID_SEGMENTS restored: %d %d\n", iv[0], iv[1]);
    glDisable(GL_LIGHTING);
    glFrontFace(GL_CCW);
    glDisable(GL_AUTO_NORMAL);
    glDisable(GL_MAP2_VERTEX_3);

    /* 3. A rational patch (GL_MAP2_VERTEX_4) with a colour map, as lines and points. */
    {
        GLfloat p4[3][3][4], col[2][2][4] = {{{1, 0, 0, 1}, {0, 1, 0, 1}}, {{0, 0, 1, 1}, {1, 1, 1, 1}}};
        int u, v;
        for (u = 0; u < 3; u++)
            for (v = 0; v < 3; v++) {
                GLfloat w = (u == 1 && v == 1) ? 2.0f : 1.0f;
                p4[u][v][0] = (-1.5f + 1.5f * u) * w;
                p4[u][v][1] = (-1.5f + 1.5f * v) * w;
                p4[u][v][2] = 0;
                p4[u][v][3] = w;
            }
        glMap2f(GL_MAP2_VERTEX_4, 0, 1, 12, 3, 0, 1, 4, 3, &p4[0][0][0]);
        glMap2f(GL_MAP2_COLOR_4, 0, 1, 8, 2, 0, 1, 4, 2, &col[0][0][0]);
        glEnable(GL_MAP2_VERTEX_4);
        glEnable(GL_MAP2_COLOR_4);
        glViewport(160, 80, 80, 80);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(-2.01, 2.01, -2.01, 2.01, -1, 1);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glColor4f(0.25f, 0.5f, 0.75f, 1);
        glMapGrid2f(6, 0, 1, 6, 0, 1);
        glEvalMesh2(GL_LINE, 0, 6, 0, 6);
        glPointSize(3);
        glTranslatef(0.02f, 0.03f, 0);
        glEvalMesh2(GL_POINT, 1, 5, 1, 5);
        glPointSize(1);
        glGetFloatv(GL_CURRENT_COLOR, cur);
        log_floats("current colour after evaluating a colour map", cur, 4);
        glDisable(GL_MAP2_VERTEX_4);
        glDisable(GL_MAP2_COLOR_4);
    }

    /* 4. A cubic curve with a colour map: glEvalMesh1(GL_LINE), points by
     * glEvalPoint1, and a strip by glEvalCoord1d. */
    glViewport(0, 0, 120, 80);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 120, 0, 80, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 4, &curve[0][0]);
    glMap1f(GL_MAP1_COLOR_4, 0, 1, 4, 4, &curve_colors[0][0]);
    glEnable(GL_MAP1_VERTEX_3);
    glEnable(GL_MAP1_COLOR_4);
    glMapGrid1f(20, 0, 1);
    glEvalMesh1(GL_LINE, 0, 20);
    glTranslatef(0.3f, 12.2f, 0);
    glPointSize(3);
    glBegin(GL_POINTS);
    for (i = 0; i <= 10; i++)
        glEvalPoint1(2 * i);
    glEnd();
    glPointSize(1);
    glTranslatef(0, 12, 0);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i <= 30; i++)
        glEvalCoord1d(i / 30.0);
    glEnd();
    glGetMapfv(GL_MAP1_VERTEX_3, GL_DOMAIN, f);
    log_floats("MAP1_VERTEX_3 domain", f, 2);
    glGetMapiv(GL_MAP1_COLOR_4, GL_COEFF, iv);
    log_printf("MAP1_COLOR_4 first point as integers: %d %d %d %d\n", iv[0], iv[1], iv[2], iv[3]);
    glDisable(GL_MAP1_VERTEX_3);
    glDisable(GL_MAP1_COLOR_4);

    /* 5. A flat patch with a texture-coordinate map over a checker texture,
     * a domain that runs backwards, and glEvalCoord2f in a quad strip. */
    {
        static GLubyte tex[8][8][4];
        GLfloat flat[2][2][3] = {{{-1.5f, -1.5f, 0}, {-1.5f, 1.5f, 0}}, {{1.5f, -1.5f, 0}, {1.5f, 1.5f, 0}}};
        GLfloat st[2][2][2] = {{{0, 0}, {0, 2}}, {{2, 0}, {2, 2}}};
        GLuint name;
        int x, y;
        for (y = 0; y < 8; y++)
            for (x = 0; x < 8; x++) {
                int on = (x ^ y) & 1;
                tex[y][x][0] = on ? 230 : 40;
                tex[y][x][1] = on ? 200 : 60;
                tex[y][x][2] = on ? 90 : 140;
                tex[y][x][3] = 255;
            }
        glGenTextures(1, &name);
        glBindTexture(GL_TEXTURE_2D, name);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
        glEnable(GL_TEXTURE_2D);
        glMap2f(GL_MAP2_VERTEX_3, 1, 0, 3, 2, 0, 1, 6, 2, &flat[0][0][0]);
        glMap2f(GL_MAP2_TEXTURE_COORD_2, 1, 0, 2, 2, 0, 1, 4, 2, &st[0][0][0]);
        glEnable(GL_MAP2_VERTEX_3);
        glEnable(GL_MAP2_TEXTURE_COORD_2);
        glViewport(120, 0, 80, 80);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(-2, 2, -2, 2, -1, 1);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glRotatef(10, 0, 0, 1);
        for (y = 0; y < 4; y++) {
            glBegin(GL_QUAD_STRIP);
            for (x = 0; x <= 4; x++) {
                glEvalCoord2f(x / 4.0f, y / 4.0f);
                glEvalCoord2f(x / 4.0f, (y + 1) / 4.0f);
            }
            glEnd();
        }
        glGetFloatv(GL_CURRENT_TEXTURE_COORDS, cur);
        log_floats("current texture coordinates after evaluation", cur, 4);
        glDisable(GL_TEXTURE_2D);
        glDisable(GL_MAP2_VERTEX_3);
        glDisable(GL_MAP2_TEXTURE_COORD_2);
        glDeleteTextures(1, &name);
    }
    log_error("end");
    finish_frame();
    return test_finish();
}
