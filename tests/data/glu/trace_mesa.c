/* Trace program for swgl's GLU tests.
 *
 * Links against Mesa's libGLU and defines every gl* function libGLU imports,
 * so that the executable's definitions interpose and each call GLU makes is
 * logged to stdout (no GL context is needed). Run with one argument naming a
 * family of cases: sphere, cylinder, disk, partialdisk, clamp, matrix,
 * project, errors, strings. See regen.sh.
 *
 * Line format: a "case ..." header naming the call and its parameters, then
 * one line per GL call (name followed by its arguments), and "error N" for
 * each GLU error callback invocation.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <GL/gl.h>
#include <GL/glu.h>

#define F "%.9g"
#define D "%.17g"

/* While set, the interposed functions log nothing (see run_states). */
static int muted;
#define printf(...) (muted ? 0 : printf(__VA_ARGS__))

/* ---- interposed GL entry points ---- */
void glBegin(GLenum m) { printf("Begin %u\n", m); }
void glEnd(void) { printf("End\n"); }
void glVertex3f(GLfloat x, GLfloat y, GLfloat z) { printf("Vertex3f " F " " F " " F "\n", x, y, z); }
void glVertex3fv(const GLfloat *v) { printf("Vertex3f " F " " F " " F "\n", v[0], v[1], v[2]); }
void glVertex2f(GLfloat x, GLfloat y) { printf("Vertex2f " F " " F "\n", x, y); }
void glVertex2fv(const GLfloat *v) { printf("Vertex2f " F " " F "\n", v[0], v[1]); }
void glNormal3f(GLfloat x, GLfloat y, GLfloat z) { printf("Normal3f " F " " F " " F "\n", x, y, z); }
void glNormal3fv(const GLfloat *v) { printf("Normal3f " F " " F " " F "\n", v[0], v[1], v[2]); }
void glTexCoord2f(GLfloat s, GLfloat t) { printf("TexCoord2f " F " " F "\n", s, t); }
void glColor3f(GLfloat r, GLfloat g, GLfloat b) { printf("Color3f " F " " F " " F "\n", r, g, b); }
void glEnable(GLenum c) { printf("Enable %u\n", c); }
void glDisable(GLenum c) { printf("Disable %u\n", c); }
void glPolygonMode(GLenum f, GLenum m) { printf("PolygonMode %u %u\n", f, m); }
void glPushAttrib(GLbitfield b) { printf("PushAttrib %u\n", b); }
void glPopAttrib(void) { printf("PopAttrib\n"); }
void glMultMatrixd(const GLdouble *m) {
    printf("MultMatrixd");
    for (int i = 0; i < 16; i++) printf(" " D, m[i]);
    printf("\n");
}
void glMultMatrixf(const GLfloat *m) {
    printf("MultMatrixf");
    for (int i = 0; i < 16; i++) printf(" " F, m[i]);
    printf("\n");
}
void glOrtho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
    printf("Ortho " D " " D " " D " " D " " D " " D "\n", l, r, b, t, n, f);
}
void glTranslated(GLdouble x, GLdouble y, GLdouble z) { printf("Translated " D " " D " " D "\n", x, y, z); }
void glTranslatef(GLfloat x, GLfloat y, GLfloat z) { printf("Translatef " F " " F " " F "\n", x, y, z); }
void glScalef(GLfloat x, GLfloat y, GLfloat z) { printf("Scalef " F " " F " " F "\n", x, y, z); }
/* Used only by NURBS, mipmaps and the tessellator: logged by name. */
void glEvalCoord1f(GLfloat u) { printf("EvalCoord1f " F "\n", u); }
void glEvalCoord2f(GLfloat u, GLfloat v) { printf("EvalCoord2f " F " " F "\n", u, v); }
void glEvalMesh1(GLenum m, GLint a, GLint b) { printf("EvalMesh1 %u %d %d\n", m, a, b); }
void glEvalMesh2(GLenum m, GLint a, GLint b, GLint c, GLint d) { printf("EvalMesh2 %u %d %d %d %d\n", m, a, b, c, d); }
void glEvalPoint1(GLint i) { printf("EvalPoint1 %d\n", i); }
void glEvalPoint2(GLint i, GLint j) { printf("EvalPoint2 %d %d\n", i, j); }
void glGetFloatv(GLenum p, GLfloat *v) { printf("GetFloatv %u\n", p); memset(v, 0, 16 * sizeof *v); }
void glGetIntegerv(GLenum p, GLint *v) { printf("GetIntegerv %u\n", p); memset(v, 0, 4 * sizeof *v); }
const GLubyte *glGetString(GLenum n) { printf("GetString %u\n", n); return (const GLubyte *)"1.4"; }
void glGetTexLevelParameteriv(GLenum t, GLint l, GLenum p, GLint *v) { printf("GetTexLevelParameteriv\n"); *v = 0; (void)t; (void)l; (void)p; }
void glMap1f(GLenum t, GLfloat a, GLfloat b, GLint s, GLint o, const GLfloat *p) { printf("Map1f\n"); (void)t; (void)a; (void)b; (void)s; (void)o; (void)p; }
void glMap2f(GLenum t, GLfloat a, GLfloat b, GLint s, GLint o, GLfloat c, GLfloat d, GLint s2, GLint o2, const GLfloat *p) { printf("Map2f\n"); (void)t; (void)a; (void)b; (void)s; (void)o; (void)c; (void)d; (void)s2; (void)o2; (void)p; }
void glMapGrid1f(GLint n, GLfloat a, GLfloat b) { printf("MapGrid1f %d " F " " F "\n", n, a, b); }
void glMapGrid2d(GLint n, GLdouble a, GLdouble b, GLint m, GLdouble c, GLdouble d) { printf("MapGrid2d %d %g %g %d %g %g\n", n, a, b, m, c, d); }
void glMapGrid2f(GLint n, GLfloat a, GLfloat b, GLint m, GLfloat c, GLfloat d) { printf("MapGrid2f %d %g %g %d %g %g\n", n, a, b, m, c, d); }
void glPixelStorei(GLenum p, GLint v) { printf("PixelStorei %u %d\n", p, v); }
void glTexImage1D(GLenum t, GLint l, GLint i, GLsizei w, GLint b, GLenum f, GLenum ty, const void *p) { printf("TexImage1D\n"); (void)t; (void)l; (void)i; (void)w; (void)b; (void)f; (void)ty; (void)p; }
void glTexImage2D(GLenum t, GLint l, GLint i, GLsizei w, GLsizei h, GLint b, GLenum f, GLenum ty, const void *p) { printf("TexImage2D\n"); (void)t; (void)l; (void)i; (void)w; (void)h; (void)b; (void)f; (void)ty; (void)p; }
void glTexImage3D(GLenum t, GLint l, GLint i, GLsizei w, GLsizei h, GLsizei d, GLint b, GLenum f, GLenum ty, const void *p) { printf("TexImage3D\n"); (void)t; (void)l; (void)i; (void)w; (void)h; (void)d; (void)b; (void)f; (void)ty; (void)p; }

/* ---- quadric cases ---- */
static void GLAPIENTRY on_error(GLenum e) { printf("error %u\n", e); }

static const GLenum styles[] = { GLU_FILL, GLU_LINE, GLU_SILHOUETTE, GLU_POINT };
static const GLenum normals[] = { GLU_SMOOTH, GLU_FLAT, GLU_NONE };
static const GLenum orients[] = { GLU_OUTSIDE, GLU_INSIDE };

/* Which state combinations to run for one geometry: all 48, or a reduced set
 * of 12 (every style; smooth+outside+tex, flat+inside, none+outside) for the
 * degenerate geometries. */
typedef void (*draw_fn)(GLUquadric *q, const double *p);

static void run_states(const char *name, const double *p, int np, draw_fn draw, int full) {
    for (int s = 0; s < 4; s++)
        for (int n = 0; n < 3; n++)
            for (int o = 0; o < 2; o++)
                for (int t = 0; t < 2; t++) {
                    if (!full) {
                        int keep = (n == 0 && o == 0 && t == 1) || (n == 1 && o == 1 && t == 0) ||
                                   (n == 2 && o == 0 && t == 1);
                        if (!keep) continue;
                    }
                    GLUquadric *q = gluNewQuadric();
                    gluQuadricCallback(q, GLU_ERROR, (void (GLAPIENTRY *)(void))on_error);
                    gluQuadricDrawStyle(q, styles[s]);
                    /* Priming: Mesa reads normal caches it did not fill in
                     * some modes (FLAT with POINT or SILHOUETTE); they hold
                     * whatever the previous call left on the stack. A muted
                     * SMOOTH call with the same parameters first makes those
                     * reads deterministic: they then see the smooth normals. */
                    gluQuadricNormals(q, GLU_SMOOTH);
                    gluQuadricOrientation(q, orients[o]);
                    gluQuadricTexture(q, t ? GL_TRUE : GL_FALSE);
                    muted = 1;
                    draw(q, p);
                    muted = 0;
                    gluQuadricNormals(q, normals[n]);
                    gluQuadricOrientation(q, orients[o]);
                    gluQuadricTexture(q, t ? GL_TRUE : GL_FALSE);
                    printf("case %s %u %u %u %d", name, styles[s], normals[n], orients[o], t);
                    for (int i = 0; i < np; i++) printf(" " D, p[i]);
                    printf("\n");
                    draw(q, p);
                    gluDeleteQuadric(q);
                }
}

static void draw_sphere(GLUquadric *q, const double *p) { gluSphere(q, p[0], (int)p[1], (int)p[2]); }
static void draw_cylinder(GLUquadric *q, const double *p) { gluCylinder(q, p[0], p[1], p[2], (int)p[3], (int)p[4]); }
static void draw_disk(GLUquadric *q, const double *p) { gluDisk(q, p[0], p[1], (int)p[2], (int)p[3]); }
static void draw_pdisk(GLUquadric *q, const double *p) { gluPartialDisk(q, p[0], p[1], (int)p[2], (int)p[3], p[4], p[5]); }

static void sphere_cases(void) {
    static const double full[][3] = { {1, 8, 4}, {1, 3, 2}, {2.5, 5, 3}, {0.75, 16, 7}, {1, 4, 1} };
    static const double edge[][3] = { {1, 2, 2}, {1, 1, 2}, {1, 0, 2}, {1, -3, 2}, {1, 4, 0},
                                      {1, 4, -1}, {0, 4, 3}, {-1, 4, 3}, {1, 2, 1} };
    for (size_t i = 0; i < sizeof full / sizeof *full; i++) run_states("sphere", full[i], 3, draw_sphere, 1);
    for (size_t i = 0; i < sizeof edge / sizeof *edge; i++) run_states("sphere", edge[i], 3, draw_sphere, 0);
}

static void cylinder_cases(void) {
    static const double full[][5] = { {1, 1, 2, 8, 3}, {1, 0.5, 1.5, 5, 2}, {0, 1, 1, 3, 1},
                                      {0.5, 0, 2, 7, 4}, {2, 2, -1, 4, 2} };
    static const double edge[][5] = { {1, 1, 1, 2, 1}, {1, 1, 1, 1, 1}, {1, 1, 1, 0, 1},
                                      {1, 1, 1, -2, 1}, {1, 1, 1, 4, 0}, {1, 1, 1, 4, -1},
                                      {-1, 1, 1, 4, 2}, {1, -1, 1, 4, 2}, {0, 0, 1, 4, 2},
                                      {1, 1, 0, 4, 2} };
    for (size_t i = 0; i < sizeof full / sizeof *full; i++) run_states("cylinder", full[i], 5, draw_cylinder, 1);
    for (size_t i = 0; i < sizeof edge / sizeof *edge; i++) run_states("cylinder", edge[i], 5, draw_cylinder, 0);
}

static void disk_cases(void) {
    static const double full[][4] = { {0, 1, 8, 1}, {0.5, 2, 6, 3}, {0, 1.5, 5, 4}, {1, 1, 4, 2},
                                      {0.25, 1, 3, 1} };
    static const double edge[][4] = { {0, 1, 2, 1}, {0, 1, 1, 1}, {0, 1, 0, 1}, {0, 1, -2, 1},
                                      {0, 1, 4, 0}, {0, 1, 4, -1}, {-0.5, 1, 4, 2}, {0.5, -1, 4, 2},
                                      {2, 1, 4, 2}, {0, 0, 4, 2} };
    for (size_t i = 0; i < sizeof full / sizeof *full; i++) run_states("disk", full[i], 4, draw_disk, 1);
    for (size_t i = 0; i < sizeof edge / sizeof *edge; i++) run_states("disk", edge[i], 4, draw_disk, 0);
}

static void pdisk_cases(void) {
    static const double full[][6] = { {0, 1, 8, 1, 0, 90}, {0.5, 2, 6, 3, 30, 180}, {0, 1.5, 5, 2, 45, -120},
                                      {0.25, 1, 7, 2, -30, 400}, {0.5, 1, 4, 2, 0, 360},
                                      {0, 1, 6, 3, 0, 360}, {1, 1, 4, 2, 10, 200} };
    static const double edge[][6] = { {0, 1, 4, 1, 0, 0}, {0, 1, 4, 1, 0, -360}, {0, 1, 4, 1, 0, -400},
                                      {0, 1, 4, 1, 370, 720}, {0.5, 1, 1, 1, 0, 90}, {0.5, 1, 0, 1, 0, 90},
                                      {0.5, 1, 3, 0, 0, 90}, {0.5, 1, 3, -1, 0, 90}, {-1, 1, 3, 1, 0, 90},
                                      {0.5, -1, 3, 1, 0, 90}, {2, 1, 3, 2, 0, 90}, {0.5, 1, 2, 1, 0, 90},
                                      {0, 1, 5, 2, 0, 359.5}, {0.5, 1, 5, 2, -90, -360}, {0, 1, 3, 2, 720, 90} };
    for (size_t i = 0; i < sizeof full / sizeof *full; i++) run_states("partialdisk", full[i], 6, draw_pdisk, 1);
    for (size_t i = 0; i < sizeof edge / sizeof *edge; i++) run_states("partialdisk", edge[i], 6, draw_pdisk, 0);
}

/* Slice/stack caps: Mesa limits slices and stacks (not loops) to 239.
 * POINT style without normals keeps these traces short. */
static void run_points(const char *name, const double *p, int np, draw_fn draw) {
    GLUquadric *q = gluNewQuadric();
    gluQuadricCallback(q, GLU_ERROR, (void (GLAPIENTRY *)(void))on_error);
    gluQuadricDrawStyle(q, GLU_POINT);
    gluQuadricNormals(q, GLU_NONE);
    printf("case %s %u %u %u %d", name, GLU_POINT, GLU_NONE, GLU_OUTSIDE, 0);
    for (int i = 0; i < np; i++) printf(" " D, p[i]);
    printf("\n");
    draw(q, p);
    gluDeleteQuadric(q);
}

static void clamp_cases(void) {
    static const double sph[][3] = { {1, 300, 1}, {1, 2, 300}, {1, 239, 1}, {1, 240, 1} };
    static const double cyl[][5] = { {1, 0.5, 2, 300, 1}, {1, 1, 1, 2, 300} };
    static const double dsk[][4] = { {0, 1, 300, 1}, {0.5, 1, 3, 300} };
    static const double pd[][6] = { {0, 1, 300, 1, 10, 100} };
    for (size_t i = 0; i < sizeof sph / sizeof *sph; i++) run_points("sphere", sph[i], 3, draw_sphere);
    for (size_t i = 0; i < sizeof cyl / sizeof *cyl; i++) run_points("cylinder", cyl[i], 5, draw_cylinder);
    for (size_t i = 0; i < sizeof dsk / sizeof *dsk; i++) run_points("disk", dsk[i], 4, draw_disk);
    for (size_t i = 0; i < sizeof pd / sizeof *pd; i++) run_points("partialdisk", pd[i], 6, draw_pdisk);
}

/* ---- matrix helpers ---- */
static void matrix_cases(void) {
    static const double persp[][4] = { {45, 1, 0.1, 100}, {60, 1.333, 1, 10}, {90, 0.5, 2, 3},
                                       {30, 2, -1, 1}, {120, 1, 5, 1}, {0, 1, 1, 2}, {45, 0, 1, 2},
                                       {45, 1, 1, 1}, {360, 1, 1, 2}, {-45, 1, 1, 2}, {179.9, 1.5, 0.01, 1000} };
    for (size_t i = 0; i < sizeof persp / sizeof *persp; i++) {
        const double *p = persp[i];
        printf("case perspective " D " " D " " D " " D "\n", p[0], p[1], p[2], p[3]);
        gluPerspective(p[0], p[1], p[2], p[3]);
    }
    static const double look[][9] = { {0, 0, 5, 0, 0, 0, 0, 1, 0}, {1, 2, 3, 4, 5, 6, 0, 0, 1},
                                       {-3, 1, 2, 0.5, -0.25, 0, 0.1, 1, 0.2}, {0, 10, 0, 0, 0, 0, 0, 1, 0},
                                       {1, 1, 1, 1, 1, 1, 0, 1, 0}, {0, 0, 0, 0, 0, -1, 0, 0, 0},
                                       {2, 3, 4, -1, 7, 0.5, 3, -2, 5} };
    for (size_t i = 0; i < sizeof look / sizeof *look; i++) {
        const double *p = look[i];
        printf("case lookat");
        for (int j = 0; j < 9; j++) printf(" " D, p[j]);
        printf("\n");
        gluLookAt(p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7], p[8]);
    }
    static const double ortho[][4] = { {0, 640, 0, 480}, {-1, 1, -1, 1}, {2, 2, 0, 1}, {5, -5, 3, -3} };
    for (size_t i = 0; i < sizeof ortho / sizeof *ortho; i++) {
        const double *p = ortho[i];
        printf("case ortho2d " D " " D " " D " " D "\n", p[0], p[1], p[2], p[3]);
        gluOrtho2D(p[0], p[1], p[2], p[3]);
    }
}

static void print_mat(const char *tag, const double *m) {
    printf("%s", tag);
    for (int i = 0; i < 16; i++) printf(" " D, m[i]);
    printf("\n");
}

static void project_cases(void) {
    /* A few model/projection/viewport triples, then points projected and
     * unprojected with Mesa's results. */
    static const double ident[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
    static const double model1[16] = { 0.8, 0.1, -0.3, 0, -0.2, 0.9, 0.1, 0, 0.3, 0, 0.95, 0, 1, -2, -7, 1 };
    static const double proj1[16] = { 1.81066, 0, 0, 0, 0, 2.41421, 0, 0, 0, 0, -1.002, -1, 0, 0, -0.2002, 0 };
    static const double proj2[16] = { 0.01, 0, 0, 0, 0, 0.02, 0, 0, 0, 0, -0.5, 0, -1, -1, -0.25, 1 };
    static const double sing[16] = { 1, 2, 3, 4, 2, 4, 6, 8, 0, 0, 1, 0, 0, 0, 0, 1 };
    static const int vp1[4] = { 0, 0, 640, 480 };
    static const int vp2[4] = { 10, 20, 300, 200 };
    static const double pts[][3] = { {0, 0, 0}, {1, 2, 3}, {-0.5, 0.25, -4}, {10, -3, 2}, {0, 0, -7} };
    const double *models[] = { ident, model1, model1, sing, ident };
    const double *projs[] = { proj1, proj1, proj2, ident, sing };
    const int *vps[] = { vp1, vp2, vp1, vp2, vp1 };
    for (int c = 0; c < 5; c++) {
        printf("case project\n");
        print_mat("model", models[c]);
        print_mat("proj", projs[c]);
        printf("viewport %d %d %d %d\n", vps[c][0], vps[c][1], vps[c][2], vps[c][3]);
        for (size_t i = 0; i < sizeof pts / sizeof *pts; i++) {
            double x, y, z;
            GLint r = gluProject(pts[i][0], pts[i][1], pts[i][2], models[c], projs[c], vps[c], &x, &y, &z);
            printf("project " D " " D " " D " -> %d " D " " D " " D "\n", pts[i][0], pts[i][1], pts[i][2], r,
                   r ? x : 0.0, r ? y : 0.0, r ? z : 0.0);
            double wx = 100 + 37 * (double)i, wy = 50 + 21 * (double)i, wz = 0.1 + 0.2 * (double)i;
            r = gluUnProject(wx, wy, wz, models[c], projs[c], vps[c], &x, &y, &z);
            printf("unproject " D " " D " " D " -> %d " D " " D " " D "\n", wx, wy, wz, r,
                   r ? x : 0.0, r ? y : 0.0, r ? z : 0.0);
        }
    }
    /* w == 0 after projection */
    static const double pw[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0 };
    printf("case project\n");
    print_mat("model", ident);
    print_mat("proj", pw);
    printf("viewport 0 0 100 100\n");
    double x, y, z;
    GLint r = gluProject(1, 2, 3, ident, pw, vp1, &x, &y, &z);
    printf("project 1 2 3 -> %d " D " " D " " D "\n", r, r ? x : 0.0, r ? y : 0.0, r ? z : 0.0);
}

static void error_cases(void) {
    /* Invalid enums to the quadric setters, then a sphere to show the state kept. */
    static const GLenum bad[] = { 0, GLU_SMOOTH, GLU_FILL, 12345 };
    for (size_t i = 0; i < sizeof bad / sizeof *bad; i++) {
        GLUquadric *q = gluNewQuadric();
        gluQuadricCallback(q, GLU_ERROR, (void (GLAPIENTRY *)(void))on_error);
        printf("case drawstyle %u\n", bad[i]);
        gluQuadricDrawStyle(q, bad[i]);
        gluSphere(q, 1, 3, 2);
        printf("case normals %u\n", bad[i]);
        gluQuadricNormals(q, bad[i]);
        gluSphere(q, 1, 3, 2);
        printf("case orientation %u\n", bad[i]);
        gluQuadricOrientation(q, bad[i]);
        gluSphere(q, 1, 3, 2);
        printf("case callback %u\n", bad[i]);
        gluQuadricCallback(q, bad[i], (void (GLAPIENTRY *)(void))on_error);
        gluSphere(q, 1, 3, 2);
        gluDeleteQuadric(q);
    }
    /* Default state of a new quadric, with no callback set. */
    GLUquadric *q = gluNewQuadric();
    printf("case default_sphere\n");
    gluSphere(q, 1, 4, 2);
    printf("case default_cylinder\n");
    gluCylinder(q, 1, 1, 1, 3, 1);
    printf("case default_disk\n");
    gluDisk(q, 0, 1, 3, 1);
    printf("case default_invalid\n");
    gluCylinder(q, -1, 1, 1, 3, 1);
    gluQuadricDrawStyle(q, 7);
    gluDeleteQuadric(q);
}

static void string_cases(void) {
    static const GLenum base[][2] = { {0, 0x0510}, {100000, 101000} };
    for (int b = 0; b < 2; b++)
        for (GLenum e = base[b][0]; e <= base[b][1]; e++) {
            const GLubyte *s = gluErrorString(e);
            if (s) printf("errorstring %u %s\n", e, (const char *)s);
        }
    {
        const GLubyte *s = gluErrorString(0xFFFFFFFFu);
        printf("errorstring_null %d\n", s == NULL);
    }
    printf("getstring %u %s\n", GLU_VERSION, (const char *)gluGetString(GLU_VERSION));
    printf("getstring %u %s\n", GLU_EXTENSIONS, (const char *)gluGetString(GLU_EXTENSIONS));
    printf("getstring_null %d\n", gluGetString(0) == NULL);
    static const char *names[] = { "GL_A", "GL_B", "GL_AB", "GL_A GL_B", "", "GL_", "GL_ABC" };
    static const char *lists[] = { "GL_A GL_B", "GL_AB", "  GL_A  ", "", "GL_ABC", "GL_ABCD GL_A" };
    for (size_t i = 0; i < sizeof names / sizeof *names; i++)
        for (size_t j = 0; j < sizeof lists / sizeof *lists; j++)
            printf("checkext [%s] [%s] %d\n", names[i], lists[j],
                   gluCheckExtension((const GLubyte *)names[i], (const GLubyte *)lists[j]));
}

int main(int argc, char **argv) {
    if (argc < 2) { fprintf(stderr, "usage: %s FAMILY\n", argv[0]); return 2; }
    const char *f = argv[1];
    if (!strcmp(f, "sphere")) sphere_cases();
    else if (!strcmp(f, "cylinder")) cylinder_cases();
    else if (!strcmp(f, "disk")) disk_cases();
    else if (!strcmp(f, "partialdisk")) pdisk_cases();
    else if (!strcmp(f, "clamp")) clamp_cases();
    else if (!strcmp(f, "matrix")) matrix_cases();
    else if (!strcmp(f, "project")) project_cases();
    else if (!strcmp(f, "errors")) error_cases();
    else if (!strcmp(f, "strings")) string_cases();
    else { fprintf(stderr, "unknown family %s\n", f); return 2; }
    return 0;
}
