/* Selection mode (OpenGL 1.5 §5.2): glRenderMode(GL_SELECT), glSelectBuffer,
 * the name stack (glInitNames, glPushName, glPopName, glLoadName), hit
 * records with the minimum and maximum window depth of the primitives that
 * hit (clipped, culled and in every polygon mode), the hit count returned
 * by glRenderMode, overflow (-1), the errors, the state queries, and that
 * nothing is drawn while selecting. Logged as text; the image shows the
 * same scene drawn afterwards in GL_RENDER mode. */
#include "common.h"

static GLuint g_sel[256];

static void log_hits(const char *label, GLint hits, const GLuint *buf, int size)
{
    int i, k = 0;
    log_printf("%s: %d hits\n", label, hits);
    for (i = 0; i < hits && k < size; i++) {
        GLuint n = buf[k], j;
        /* Depths as fractions of 2^32 - 1 (the spec's scaling), 4 decimals. */
        log_printf("  hit %d: %u names, z %.4f..%.4f, names", i, n, buf[k + 1] / 4294967295.0,
                   buf[k + 2] / 4294967295.0);
        for (j = 0; j < n && k + 3 + (int)j < size; j++)
            log_printf(" %u", buf[k + 3 + j]);
        log_printf("\n");
        k += 3 + n;
    }
}

/* The scene, with names: drawn in GL_SELECT and then in GL_RENDER mode. */
static void scene(void)
{
    glInitNames();
    glPushName(0);

    /* 1: a triangle with depths -0.5 .. 0.25 (window z 0.25 .. 0.625). */
    glLoadName(1);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex3f(10, 10, 0.5f);
    glVertex3f(50, 12, -0.25f);
    glVertex3f(20, 45, 0.0f);
    glEnd();

    /* 2: a quad entirely outside the view volume: no hit. */
    glLoadName(2);
    glBegin(GL_QUADS);
    glVertex2f(200, 200);
    glVertex2f(210, 200);
    glVertex2f(210, 210);
    glVertex2f(200, 210);
    glEnd();

    /* 3: points, one outside (no hit from it), two inside. */
    glLoadName(3);
    glBegin(GL_POINTS);
    glColor3f(0, 1, 0);
    glVertex3f(70, 20, 0.8f);
    glVertex3f(-30, 20, -0.9f);
    glVertex3f(75, 25, 0.6f);
    glEnd();

    /* 3 4 then 3 4 5: nested names; a line crossing the left edge is clipped,
     * the depth is that of the clipped end. */
    glPushName(4);
    glBegin(GL_LINES);
    glColor3f(0, 0, 1);
    glVertex3f(-50, 60, -1.0f);
    glVertex3f(50, 60, 1.0f);
    glEnd();
    glPushName(5);
    glBegin(GL_LINE_STRIP);
    glVertex3f(60, 60, 0.1f);
    glVertex3f(90, 70, 0.2f);
    glVertex3f(95, 90, 0.3f);
    glEnd();
    glPopName();
    glPopName();

    /* 6: culled back-facing triangle (no hit), 7: a front-facing one. */
    glEnable(GL_CULL_FACE);
    glLoadName(6);
    glBegin(GL_TRIANGLES);
    glVertex3f(60, 10, 0.0f);
    glVertex3f(70, 40, 0.0f);
    glVertex3f(90, 10, 0.0f);
    glEnd();
    glLoadName(7);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 0);
    glVertex3f(60, 10, -0.75f);
    glVertex3f(90, 10, -0.75f);
    glVertex3f(70, 40, -0.5f);
    glEnd();
    glDisable(GL_CULL_FACE);

    /* 8: a polygon in GL_LINE mode, clipped by the near plane. */
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glLoadName(8);
    glBegin(GL_POLYGON);
    glColor3f(1, 0, 1);
    glVertex3f(10, 70, -0.5f);
    glVertex3f(40, 70, -0.5f);
    glVertex3f(40, 95, 2.0f);
    glVertex3f(10, 95, 2.0f);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

    /* 9: the same name twice in a row with nothing drawn in between: the
     * second glLoadName writes no record. */
    glLoadName(9);
    glLoadName(9);
}

int main(int argc, char **argv)
{
    GLint v = 0, hits;
    GLvoid *p = NULL;
    int i;
    test_init(argc, argv, 100, 100);
    ortho_pixels();
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glGetIntegerv(GL_RENDER_MODE, &v);
    log_printf("render mode initially GL_RENDER: %s\n", v == GL_RENDER ? "yes" : "no");
    glGetIntegerv(GL_MAX_NAME_STACK_DEPTH, &v);
    log_printf("max name stack depth at least 64: %s\n", v >= 64 ? "yes" : "no");

    /* Errors before selecting. */
    glRenderMode(0x1234);
    log_error("glRenderMode(0x1234)");
    glSelectBuffer(-1, g_sel);
    log_error("glSelectBuffer(-1)");
    hits = glRenderMode(GL_FEEDBACK);
    log_printf("glRenderMode(GL_FEEDBACK) without a buffer returns %d\n", hits);
    log_error("glRenderMode(GL_FEEDBACK) without a buffer");
    /* (Mesa enters feedback mode all the same; the spec says a command in
     * error has no effect: back to GL_RENDER either way.) */
    glRenderMode(GL_RENDER);
    glGetError();
    /* Name stack commands in GL_RENDER mode are ignored. */
    glPushName(3);
    log_error("glPushName in GL_RENDER mode");
    glGetIntegerv(GL_NAME_STACK_DEPTH, &v);
    log_printf("name stack depth in GL_RENDER mode: %d\n", v);
    glPopName();
    log_error("glPopName in GL_RENDER mode");

    for (i = 0; i < 256; i++)
        g_sel[i] = 0xdeadbeef;
    glSelectBuffer(256, g_sel);
    log_error("glSelectBuffer(256)");
    glGetIntegerv(GL_SELECTION_BUFFER_SIZE, &v);
    log_printf("GL_SELECTION_BUFFER_SIZE: %d\n", v);
    glGetPointerv(GL_SELECTION_BUFFER_POINTER, &p);
    log_printf("GL_SELECTION_BUFFER_POINTER is the buffer: %s\n", p == (GLvoid *)g_sel ? "yes" : "no");
    hits = glRenderMode(GL_SELECT);
    log_printf("glRenderMode(GL_SELECT) from GL_RENDER returns %d\n", hits);
    glGetIntegerv(GL_RENDER_MODE, &v);
    log_printf("render mode GL_SELECT: %s\n", v == GL_SELECT ? "yes" : "no");
    glSelectBuffer(256, g_sel);
    log_error("glSelectBuffer in GL_SELECT mode");
    glLoadName(1);
    log_error("glLoadName with an empty stack");
    glPopName();
    log_error("glPopName with an empty stack");
    glBegin(GL_TRIANGLES);
    glPushName(1);
    glEnd();
    log_error("glPushName inside glBegin");
    glGetIntegerv(GL_NAME_STACK_DEPTH, &v);
    log_printf("name stack depth: %d\n", v);

    scene();
    glGetIntegerv(GL_NAME_STACK_DEPTH, &v);
    log_printf("name stack depth after the scene: %d\n", v);
    hits = glRenderMode(GL_RENDER);
    log_error("after selecting");
    log_hits("scene", hits, g_sel, 256);
    log_printf("word after the records untouched: %s\n", g_sel[hits > 0 ? 40 : 0] == 0xdeadbeef ? "yes" : "no");

    /* Name stack overflow and underflow. */
    glSelectBuffer(256, g_sel);
    glRenderMode(GL_SELECT);
    glInitNames();
    for (i = 0; i < 200; i++) {
        glPushName(i);
        if (glGetError() == GL_STACK_OVERFLOW)
            break;
    }
    glGetIntegerv(GL_MAX_NAME_STACK_DEPTH, &v);
    log_printf("glPushName overflows at the maximum depth: %s\n", i == v ? "yes" : "no");
    glGetIntegerv(GL_NAME_STACK_DEPTH, &v);
    log_printf("depth after overflow is the maximum: %s\n", i == v ? "yes" : "no");
    glInitNames();
    glPopName();
    log_error("glPopName after glInitNames");
    /* A hit with an empty name stack: a record with no names. */
    glBegin(GL_POINTS);
    glVertex3f(50, 50, 0.0f);
    glEnd();
    hits = glRenderMode(GL_RENDER);
    log_hits("empty stack", hits, g_sel, 256);

    /* Overflow of the selection buffer: glRenderMode returns -1. */
    glSelectBuffer(5, g_sel);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(1);
    glBegin(GL_POINTS);
    glVertex2f(10, 10);
    glEnd();
    glLoadName(2);
    glBegin(GL_POINTS);
    glVertex2f(20, 10);
    glEnd();
    glLoadName(3);
    hits = glRenderMode(GL_RENDER);
    log_printf("overflowing buffer of 5: glRenderMode returns %d\n", hits);
    log_printf("  first record: %u names, name %u\n", g_sel[0], g_sel[3]);

    /* glRenderMode(GL_SELECT) while selecting: returns the hits so far and
     * starts again. */
    glSelectBuffer(256, g_sel);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(11);
    glBegin(GL_POINTS);
    glVertex2f(10, 10);
    glEnd();
    hits = glRenderMode(GL_SELECT);
    log_printf("glRenderMode(GL_SELECT) while selecting returns %d\n", hits);
    glGetIntegerv(GL_NAME_STACK_DEPTH, &v);
    log_printf("name stack depth after re-entering: %d\n", v);
    hits = glRenderMode(GL_RENDER);
    log_printf("then glRenderMode(GL_RENDER) returns %d\n", hits);
    hits = glRenderMode(GL_RENDER);
    log_printf("glRenderMode(GL_RENDER) from GL_RENDER returns %d\n", hits);

    /* Display lists: the name commands are compiled and run in selection. */
    {
        GLuint list = glGenLists(1);
        glNewList(list, GL_COMPILE);
        glPushName(21);
        glBegin(GL_POINTS);
        glVertex3f(30, 30, 0.5f);
        glEnd();
        glPopName();
        glEndList();
        glSelectBuffer(256, g_sel);
        glRenderMode(GL_SELECT);
        glInitNames();
        glPushName(20);
        glCallList(list);
        hits = glRenderMode(GL_RENDER);
        log_hits("list", hits, g_sel, 256);
        glDeleteLists(list, 1);
    }

    /* Nothing was drawn while selecting: the scene now in GL_RENDER mode. */
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    scene();
    log_error("scene in GL_RENDER mode");
    finish_frame();
    return test_finish();
}
