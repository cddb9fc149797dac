/* Occlusion queries (OpenGL 1.5 §4.1.6.1, ARB_occlusion_query): the
 * GL_SAMPLES_PASSED count of quads fully visible, hidden and half hidden
 * behind a depth-tested wall, with colour and depth writes off (the usual
 * bounding-box test), with the stencil test and the alpha test removing
 * fragments, for lines and points, through a display list, and with the
 * ARB entry points; then the query state (GL_CURRENT_QUERY,
 * GL_QUERY_COUNTER_BITS, glIsQuery before and after glBeginQuery) and the
 * error codes. Quads lie on whole pixels, so the counts are exact. The
 * image shows the scene, drawn after the queries with colour on. */
#define GL_GLEXT_PROTOTYPES
#include "common.h"
#include <GL/glext.h>

static GLuint result(GLuint q)
{
    /* GL_QUERY_RESULT waits for the result; then it is available (before,
     * llvmpipe says not yet, swgl and softpipe already yes). */
    GLuint v = 12345, avail = 7;
    glGetQueryObjectuiv(q, GL_QUERY_RESULT, &v);
    glGetQueryObjectuiv(q, GL_QUERY_RESULT_AVAILABLE, &avail);
    return avail == GL_TRUE ? v : 0xffffffffu;
}

static void count(const char *label, GLuint q, void (*draw)(void))
{
    glBeginQuery(GL_SAMPLES_PASSED, q);
    draw();
    glEndQuery(GL_SAMPLES_PASSED);
    log_printf("%s: %u\n", label, result(q));
}

static void wall(void) { quad_z(20.0f, 20.0f, 60.0f, 60.0f, 0.0f); }
static void visible(void) { quad_z(70.0f, 10.0f, 110.0f, 40.0f, 0.5f); }   /* 40x30, in front */
static void hidden(void) { quad_z(25.0f, 25.0f, 45.0f, 45.0f, -0.5f); }    /* behind the wall */
static void half(void) { quad_z(40.0f, 30.0f, 80.0f, 50.0f, -0.5f); }      /* 20x20 of 40x20 hidden */
static void lines(void)
{
    glBegin(GL_LINES);
    glVertex3f(5.25f, 70.5f, 0.5f);
    glVertex3f(45.25f, 70.5f, 0.5f);
    glVertex3f(30.5f, 5.25f, -0.5f); /* its top 15 pixels are behind the wall */
    glVertex3f(30.5f, 35.25f, -0.5f);
    glEnd();
}
static void points(void)
{
    glPointSize(3.0f);
    glBegin(GL_POINTS);
    glVertex3f(100.5f, 70.5f, 0.5f);
    glVertex3f(30.5f, 30.5f, -0.5f); /* behind the wall */
    glVertex3f(90.5f, 60.5f, -0.5f);
    glEnd();
    glPointSize(1.0f);
}

int main(int argc, char **argv)
{
    GLuint q[4] = {0, 0, 0, 0};
    GLint v = -1;
    GLuint u = 77;
    test_init(argc, argv, 120, 80);
    ortho_pixels();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.5f, 0.5f, 0.5f);
    wall();

    glGenQueries(3, q);
    log_printf("names distinct and nonzero: %d\n", q[0] && q[1] && q[2] && q[0] != q[1] && q[1] != q[2] && q[0] != q[2]);
    log_printf("glIsQuery before begin: %d\n", (int)glIsQuery(q[0]));
    glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_COUNTER_BITS, &v);
    log_printf("GL_QUERY_COUNTER_BITS at least 32: %d\n", v >= 32);

    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    count("visible", q[0], visible);
    log_printf("glIsQuery after: %d\n", (int)glIsQuery(q[0]));
    count("hidden", q[1], hidden);
    count("half", q[2], half);
    count("lines", q[0], lines);
    count("points", q[1], points);
    glDisable(GL_DEPTH_TEST);
    count("half, no depth test", q[2], half);
    glEnable(GL_DEPTH_TEST);

    /* Stencil: the left half of the visible quad has stencil 1; count where it is 0. */
    glEnable(GL_SCISSOR_TEST);
    glScissor(70, 0, 20, 80);
    glClearStencil(1);
    glClear(GL_STENCIL_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 0, 0xff);
    count("stencil removes half", q[0], visible);
    glDisable(GL_STENCIL_TEST);

    /* Alpha test: a quad whose alpha is 0 on its left 10 columns. */
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.5f);
    glBeginQuery(GL_SAMPLES_PASSED, q[1]);
    glColor4f(1, 1, 1, 0);
    quad_z(70.0f, 10.0f, 80.0f, 40.0f, 0.5f);
    glColor4f(1, 1, 1, 1);
    quad_z(80.0f, 10.0f, 110.0f, 40.0f, 0.5f);
    glEndQuery(GL_SAMPLES_PASSED);
    log_printf("alpha test: %u\n", result(q[1]));
    glDisable(GL_ALPHA_TEST);

    /* Depth writes on: the second quad fails against the first. */
    glDepthMask(GL_TRUE);
    glBeginQuery(GL_SAMPLES_PASSED, q[2]);
    quad_z(0.0f, 60.0f, 10.0f, 70.0f, 0.8f);
    quad_z(0.0f, 60.0f, 10.0f, 70.0f, 0.7f);
    glEndQuery(GL_SAMPLES_PASSED);
    log_printf("self-occlusion: %u\n", result(q[2]));
    glDepthMask(GL_FALSE);

    /* A display list holding the query. */
    {
        GLuint l = glGenLists(1);
        glNewList(l, GL_COMPILE);
        glBeginQuery(GL_SAMPLES_PASSED, q[0]);
        half();
        glEndQuery(GL_SAMPLES_PASSED);
        glEndList();
        glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v);
        log_printf("current query after compile: %d\n", v);
        glCallList(l);
        log_printf("list: %u\n", result(q[0]));
    }

    /* The ARB entry points. */
    {
        PFNGLBEGINQUERYARBPROC begin_arb = (PFNGLBEGINQUERYARBPROC)OSMesaGetProcAddress("glBeginQueryARB");
        PFNGLENDQUERYARBPROC end_arb = (PFNGLENDQUERYARBPROC)OSMesaGetProcAddress("glEndQueryARB");
        PFNGLGETQUERYOBJECTUIVARBPROC get_arb = (PFNGLGETQUERYOBJECTUIVARBPROC)OSMesaGetProcAddress("glGetQueryObjectuivARB");
        PFNGLISQUERYARBPROC is_arb = (PFNGLISQUERYARBPROC)OSMesaGetProcAddress("glIsQueryARB");
        if (!begin_arb || !end_arb || !get_arb || !is_arb)
            die("missing ARB query entry points");
        begin_arb(GL_SAMPLES_PASSED_ARB, q[1]);
        visible();
        end_arb(GL_SAMPLES_PASSED_ARB);
        get_arb(q[1], GL_QUERY_RESULT_ARB, &u);
        log_printf("ARB: %u is %d\n", u, (int)is_arb(q[1]));
    }

    /* State and errors. */
    glBeginQuery(GL_SAMPLES_PASSED, q[0]);
    glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v);
    log_printf("current query is q0: %d\n", v == (GLint)q[0]);
    glBeginQuery(GL_SAMPLES_PASSED, q[1]);
    log_error("begin while active");
    u = 77;
    glGetQueryObjectuiv(q[0], GL_QUERY_RESULT, &u);
    log_error("result of the active query");
    glBegin(GL_POINTS);
    glEndQuery(GL_SAMPLES_PASSED);
    glEnd();
    log_error("glEndQuery inside glBegin");
    glEndQuery(GL_SAMPLES_PASSED);
    log_error("end");
    glEndQuery(GL_SAMPLES_PASSED);
    log_error("end without begin");
    glBeginQuery(GL_SAMPLES_PASSED, 0);
    log_error("begin of name 0");
    glBeginQuery(GL_SAMPLES_PASSED + 1, q[0]);
    log_error("begin bad target");
    glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_RESULT, &v);
    log_error("glGetQueryiv bad pname");
    glGetQueryObjectuiv(9999, GL_QUERY_RESULT, &u);
    log_error("result of a non-query");
    glGetQueryObjectuiv(q[0], GL_CURRENT_QUERY, &u);
    log_error("glGetQueryObjectuiv bad pname");
    glGenQueries(-1, q + 3);
    log_error("glGenQueries(-1)");
    glDeleteQueries(-1, q);
    log_error("glDeleteQueries(-1)");
    /* Deleting the active query ends it. */
    glBeginQuery(GL_SAMPLES_PASSED, q[2]);
    glDeleteQueries(1, q + 2);
    glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v);
    log_printf("current after deleting the active query: %d\n", v);
    log_printf("glIsQuery deleted: %d\n", (int)glIsQuery(q[2]));
    log_error("after delete");
    glDeleteQueries(2, q);

    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glColor3f(0.9f, 0.3f, 0.2f);
    visible();
    glColor3f(0.2f, 0.8f, 0.3f);
    half();
    lines();
    points();
    finish_frame();
    return test_finish();
}
