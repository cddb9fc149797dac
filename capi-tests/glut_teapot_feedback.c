/* capi-test: glut
 * glut_teapot_feedback: glutSolidTeapot and glutWireTeapot (then the teacup
 * and the teaspoon, solid and wire) through feedback
 * mode (GL_3D_COLOR, lit), at two sizes, the second solid one with back
 * faces culled: freeglut 3.4's triangles are clockwise seen from outside
 * (against their normals) and GL_FRONT_FACE stays GL_CCW, so the culled
 * teapot keeps its inside. The teapot is 3136 triangles or 640 strips: the log has
 * each case's value count and token counts, every token of the first four
 * patches (the rim) in full for the unculled cases, and for every run of 49
 * tokens the sums of the window coordinates and colours of its vertices and
 * of x, y weighted by the vertex's rank in the run (order-sensitive), with
 * the run's first vertex. Numbers have 3 decimals: the comparison allows
 * 1e-3, so float rounding between swgl and Mesa cannot flip a digit out of
 * tolerance. Log only. */
#include "glut_common.h"

#define W 64
#define H 64
#define FB_SIZE 200000
#define RUN 49

static GLfloat fb[FB_SIZE];

static int log_vertex(int k)
{
    log_printf(" ( %.3f %.3f %.4f  %.3f %.3f %.3f %.3f )", fb[k], fb[k + 1], fb[k + 2], fb[k + 3], fb[k + 4],
               fb[k + 5], fb[k + 6]);
    return k + 7;
}

/* Walks the buffer: full tokens for the first `full` tokens, then runs. */
static void log_feedback(int n, int full)
{
    int k = 0, tok_i = 0, npoly = 0, nline = 0, nreset = 0, i, m;
    double s[6] = {0}, wx = 0, wy = 0;
    int run_v = 0, run_t = 0, run_first = -1, run_no = 0;
    while (k < n) {
        int tok = (int)fb[k++], start, nv;
        if (tok == GL_POLYGON_TOKEN) {
            nv = (int)fb[k++];
            npoly++;
        } else if (tok == GL_LINE_TOKEN || tok == GL_LINE_RESET_TOKEN) {
            nv = 2;
            if (tok == GL_LINE_TOKEN)
                nline++;
            else
                nreset++;
        } else {
            log_printf("  token %d: stop\n", tok);
            return;
        }
        start = k;
        if (tok_i < full) {
            if (tok == GL_POLYGON_TOKEN)
                log_printf("  polygon %d", nv);
            else
                log_printf("  %s", tok == GL_LINE_TOKEN ? "line" : "line reset");
            for (i = 0; i < nv; i++)
                k = log_vertex(k);
            log_printf("\n");
        } else {
            k += 7 * nv;
        }
        if (run_first < 0)
            run_first = start;
        for (i = 0; i < nv; i++) {
            const GLfloat *v = &fb[start + 7 * i];
            for (m = 0; m < 6; m++)
                s[m] += v[m];
            run_v++;
            wx += run_v * v[0] / RUN;
            wy += run_v * v[1] / RUN;
        }
        tok_i++;
        run_t++;
        if (run_t == RUN || k >= n) {
            log_printf("  run %d: %d tokens %d vertices, sums %.3f %.3f %.3f  %.3f %.3f %.3f  weighted %.3f %.3f first",
                       run_no++, run_t, run_v, s[0], s[1], s[2], s[3], s[4], s[5], wx, wy);
            log_vertex(run_first);
            log_printf("\n");
            for (m = 0; m < 6; m++)
                s[m] = 0;
            wx = wy = 0;
            run_v = run_t = 0;
            run_first = -1;
        }
    }
    log_printf("  %d polygons, %d lines, %d line resets\n", npoly, nline, nreset);
}

static void display(void)
{
    static const GLfloat pos[4] = {1.3f, 2.1f, 3.7f, 0.0f};
    static const GLfloat diffuse[4] = {0.9f, 0.7f, 0.3f, 1.0f};
    static const GLfloat specular[4] = {0.6f, 0.6f, 0.6f, 1.0f};
    static const double sizes[2] = {0.9, 0.6};
    int i, wire, n;
    GLint ff;
    glClearColor(0.1f, 0.15f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.55, 0.55, -0.55, 0.55, 1.5, 6.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -3.2f);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20.0f);
    glViewport(0, 0, W, H);
    glRotatef(23.7f, 1.0f, 0.3f, 0.0f);
    glRotatef(31.3f, 0.0f, 1.0f, 0.2f);
    glFeedbackBuffer(FB_SIZE, GL_3D_COLOR, fb);
    for (wire = 0; wire < 2; wire++)
        for (i = 0; i < 2; i++) {
            if (!wire && i == 1) {
                glEnable(GL_CULL_FACE);
                glCullFace(GL_BACK);
            }
            glRenderMode(GL_FEEDBACK);
            if (wire)
                glutWireTeapot(sizes[i]);
            else
                glutSolidTeapot(sizes[i]);
            n = glRenderMode(GL_RENDER);
            glDisable(GL_CULL_FACE);
            glGetIntegerv(GL_FRONT_FACE, &ff);
            log_printf("%s teapot %.1f%s: %d values, front face after: 0x%x\n", wire ? "wire" : "solid", sizes[i],
                       !wire && i == 1 ? " (back faces culled)" : "", n, ff);
            log_feedback(n, i == 0 ? (wire ? 4 * 20 * 9 : 4 * 98) : 0);
        }
    /* The teacup and the teaspoon (freeglut 3.4's teaset), solid and wire, sums only. */
    for (wire = 0; wire < 2; wire++)
        for (i = 0; i < 2; i++) {
            glRenderMode(GL_FEEDBACK);
            if (i == 0)
                wire ? glutWireTeacup(1.2) : glutSolidTeacup(1.2);
            else
                wire ? glutWireTeaspoon(1.6) : glutSolidTeaspoon(1.6);
            n = glRenderMode(GL_RENDER);
            log_printf("%s %s: %d values\n", wire ? "wire" : "solid", i == 0 ? "teacup" : "teaspoon", n);
            log_feedback(n, 0);
        }
    log_printf("error: 0x%x\n", glGetError());
    exit(0);
}

int main(int argc, char **argv)
{
    return glut_test_main(argc, argv, "glut_teapot_feedback", W, H, GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH, display);
}
