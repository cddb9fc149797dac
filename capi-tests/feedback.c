/* Feedback mode (OpenGL 1.5 §5.3): glRenderMode(GL_FEEDBACK),
 * glFeedbackBuffer with each type (2D, 3D, 3D_COLOR, 3D_COLOR_TEXTURE,
 * 4D_COLOR_TEXTURE), glPassThrough, the tokens of points, lines and
 * polygons (filled, in GL_LINE mode with GL_LINE_RESET_TOKEN first, in
 * GL_POINT mode, clipped, culled), smooth and lit colours, texture
 * coordinates through the texture matrix, overflow, the errors and the
 * state queries. Logged as text (tokens by name, values with 4
 * decimals). The reference is llvmpipe's: Mesa 22.3's softpipe crashes on
 * the lit primitives in feedback mode. */
#include "common.h"

#define FB_SIZE 1024
static GLfloat g_fb[FB_SIZE];

static int per_vertex(GLenum type)
{
    switch (type) {
    case GL_2D: return 2;
    case GL_3D: return 3;
    case GL_3D_COLOR: return 7;
    case GL_3D_COLOR_TEXTURE: return 11;
    case GL_4D_COLOR_TEXTURE: return 12;
    }
    return 0;
}

static void log_vertices(const GLfloat *v, int n, int nv)
{
    int i;
    for (i = 0; i < n; i++) {
        char name[32];
        snprintf(name, sizeof name, "    v%d", i);
        log_floats(name, v + i * nv, nv);
    }
}

/* Logs `count` values of the feedback buffer as tokens and vertices. */
static void log_feedback(const char *label, GLint count, GLenum type)
{
    int k = 0, nv = per_vertex(type);
    log_printf("%s: %d values\n", label, count);
    while (k < count) {
        int tok = (int)g_fb[k++];
        switch (tok) {
        case GL_POINT_TOKEN:
            log_printf("  POINT\n");
            log_vertices(g_fb + k, 1, nv);
            k += nv;
            break;
        case GL_LINE_TOKEN:
        case GL_LINE_RESET_TOKEN:
            log_printf("  %s\n", tok == GL_LINE_TOKEN ? "LINE" : "LINE_RESET");
            log_vertices(g_fb + k, 2, nv);
            k += 2 * nv;
            break;
        case GL_POLYGON_TOKEN: {
            int n = (int)g_fb[k++];
            log_printf("  POLYGON %d\n", n);
            log_vertices(g_fb + k, n, nv);
            k += n * nv;
            break;
        }
        case GL_PASS_THROUGH_TOKEN:
            log_printf("  PASS_THROUGH\n");
            log_floats("    value", g_fb + k, 1);
            k += 1;
            break;
        case GL_BITMAP_TOKEN:
        case GL_DRAW_PIXEL_TOKEN:
        case GL_COPY_PIXEL_TOKEN:
            log_printf("  %s\n", tok == GL_BITMAP_TOKEN ? "BITMAP" : tok == GL_DRAW_PIXEL_TOKEN ? "DRAW_PIXEL" : "COPY_PIXEL");
            log_vertices(g_fb + k, 1, nv);
            k += nv;
            break;
        default:
            log_printf("  unknown token %d\n", tok);
            return;
        }
    }
}

static void start(GLenum type)
{
    int i;
    for (i = 0; i < FB_SIZE; i++)
        g_fb[i] = -12345.0f;
    glFeedbackBuffer(FB_SIZE, type, g_fb);
    glRenderMode(GL_FEEDBACK);
}

/* Some primitives of every kind, with colours. */
static void primitives(void)
{
    glShadeModel(GL_SMOOTH);
    glBegin(GL_POINTS);
    glColor4f(1, 0, 0, 1);
    glTexCoord2f(0.25f, 0.5f);
    glVertex3f(10, 20, 0.5f);
    glVertex3f(-10, 20, 0.5f); /* outside: nothing */
    glEnd();
    glPassThrough(7.5f);
    glBegin(GL_LINE_STRIP);
    glColor4f(0, 1, 0, 0.5f);
    glTexCoord4f(1, 2, 3, 2);
    glVertex2f(10, 10);
    glColor4f(0, 0, 1, 0.25f);
    glVertex2f(30, 15);
    glVertex2f(40, 40);
    glEnd();
    glBegin(GL_LINE_LOOP);
    glColor3f(1, 1, 0);
    glVertex2f(50, 50);
    glVertex2f(60, 50);
    glVertex2f(60, 60);
    glEnd();
    glBegin(GL_LINES);
    glVertex2f(70, 10);
    glVertex2f(80, 12);
    glVertex2f(70, 20);
    glVertex2f(80, 22);
    glEnd();
    /* A line clipped by the right edge. */
    glBegin(GL_LINES);
    glColor3f(1, 0, 0);
    glVertex3f(90, 90, 0.0f);
    glColor3f(0, 0, 1);
    glVertex3f(110, 90, 1.0f);
    glEnd();
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glTexCoord2f(0, 0);
    glVertex3f(10, 60, -0.5f);
    glColor3f(0, 1, 0);
    glTexCoord2f(1, 0);
    glVertex3f(40, 60, 0.0f);
    glColor3f(0, 0, 1);
    glTexCoord2f(0, 1);
    glVertex3f(20, 90, 0.5f);
    glEnd();
    /* (Flat shading is left out: Mesa 22.3 reports each vertex's own
     * colour, where the spec's flatshading (§2.14.7) comes before feedback
     * and gives every vertex the provoking vertex's; a unit test in
     * src/select.rs checks that.) */
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex2f(50, 70);
    glColor3f(0, 1, 0);
    glVertex2f(70, 70);
    glColor3f(0, 0, 1);
    glVertex2f(60, 85);
    glEnd();
    /* A quad clipped by the left edge: one polygon of its clipped shape. */
    glBegin(GL_QUADS);
    glColor3f(0.5f, 0.5f, 0.5f);
    glVertex2f(-10, 30);
    glVertex2f(5, 30);
    glVertex2f(5, 45);
    glVertex2f(-10, 45);
    glEnd();
}

int main(int argc, char **argv)
{
    GLint v = 0, n;
    GLvoid *p = NULL;
    GLenum types[5] = {GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE, GL_4D_COLOR_TEXTURE};
    const char *names[5] = {"GL_2D", "GL_3D", "GL_3D_COLOR", "GL_3D_COLOR_TEXTURE", "GL_4D_COLOR_TEXTURE"};
    int t;
    test_init(argc, argv, 100, 100);
    ortho_pixels();

    /* Errors. */
    glFeedbackBuffer(16, 0x1234, g_fb);
    log_error("glFeedbackBuffer(bad type)");
    glFeedbackBuffer(-1, GL_3D, g_fb);
    log_error("glFeedbackBuffer(-1)");
    glFeedbackBuffer(FB_SIZE, GL_3D, g_fb);
    log_error("glFeedbackBuffer");
    glGetIntegerv(GL_FEEDBACK_BUFFER_SIZE, &v);
    log_printf("GL_FEEDBACK_BUFFER_SIZE: %d\n", v);
    glGetIntegerv(GL_FEEDBACK_BUFFER_TYPE, &v);
    log_printf("GL_FEEDBACK_BUFFER_TYPE is GL_3D: %s\n", v == GL_3D ? "yes" : "no");
    glGetPointerv(GL_FEEDBACK_BUFFER_POINTER, &p);
    log_printf("GL_FEEDBACK_BUFFER_POINTER is the buffer: %s\n", p == (GLvoid *)g_fb ? "yes" : "no");
    n = glRenderMode(GL_FEEDBACK);
    log_printf("glRenderMode(GL_FEEDBACK) returns %d\n", n);
    glGetIntegerv(GL_RENDER_MODE, &v);
    log_printf("render mode GL_FEEDBACK: %s\n", v == GL_FEEDBACK ? "yes" : "no");
    glFeedbackBuffer(FB_SIZE, GL_3D, g_fb);
    log_error("glFeedbackBuffer in GL_FEEDBACK mode");
    glPassThrough(1.0f);
    n = glRenderMode(GL_RENDER);
    log_feedback("pass-through only", n, GL_3D);
    glPassThrough(2.0f);
    log_error("glPassThrough in GL_RENDER mode");

    /* Every type over the same primitives. */
    for (t = 0; t < 5; t++) {
        start(types[t]);
        primitives();
        n = glRenderMode(GL_RENDER);
        log_feedback(names[t], n, types[t]);
    }

    /* Texture coordinates through the texture matrix, texturing enabled
     * (Mesa returns the untransformed coordinates when it is disabled). */
    {
        GLubyte texel[4] = {255, 255, 255, 255};
        GLuint tex;
        glGenTextures(1, &tex);
        glBindTexture(GL_TEXTURE_2D, tex);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
        glEnable(GL_TEXTURE_2D);
        glMatrixMode(GL_TEXTURE);
        glLoadIdentity();
        glTranslatef(0.5f, 0, 0);
        glScalef(2, 1, 1);
        glMatrixMode(GL_MODELVIEW);
        start(GL_3D_COLOR_TEXTURE);
        glBegin(GL_POINTS);
        glColor3f(1, 1, 1);
        glTexCoord2f(0.25f, 0.5f);
        glVertex2f(10, 10);
        glTexCoord4f(1, 2, 3, 2);
        glVertex2f(20, 10);
        glEnd();
        n = glRenderMode(GL_RENDER);
        log_feedback("texture matrix", n, GL_3D_COLOR_TEXTURE);
        glMatrixMode(GL_TEXTURE);
        glLoadIdentity();
        glMatrixMode(GL_MODELVIEW);
        glDisable(GL_TEXTURE_2D);
        glDeleteTextures(1, &tex);
    }

    /* Polygon modes and culling. (Mesa 22.3 drops the primitives drawn
     * after a glEdgeFlag in feedback mode: edge flags are tested in
     * polygon_mode.c, by their image.) */
    start(GL_3D);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glBegin(GL_POLYGON);
    glVertex2f(10, 10);
    glVertex2f(30, 10);
    glVertex2f(35, 20);
    glVertex2f(30, 30);
    glVertex2f(10, 30);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glBegin(GL_POLYGON);
    glVertex2f(50, 50);
    glVertex2f(70, 50);
    glVertex2f(70, 70);
    glVertex2f(50, 70);
    glEnd();
    glPolygonMode(GL_FRONT, GL_FILL);
    glPolygonMode(GL_BACK, GL_LINE);
    glBegin(GL_TRIANGLES);
    glVertex2f(10, 50);
    glVertex2f(20, 70);
    glVertex2f(30, 50);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glEnable(GL_CULL_FACE);
    glBegin(GL_TRIANGLES);
    glVertex2f(10, 80); /* back-facing: culled */
    glVertex2f(20, 95);
    glVertex2f(30, 80);
    glVertex2f(40, 80); /* front-facing */
    glVertex2f(60, 80);
    glVertex2f(50, 95);
    glEnd();
    glDisable(GL_CULL_FACE);
    n = glRenderMode(GL_RENDER);
    log_feedback("polygon modes", n, GL_3D);

    /* Lit colours: the colour after lighting. */
    start(GL_3D_COLOR);
    {
        GLfloat amb[4] = {0.2f, 0.2f, 0.2f, 1}, dif[4] = {0.8f, 0.4f, 0.2f, 1}, pos[4] = {0, 0, 1, 0};
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glLightfv(GL_LIGHT0, GL_POSITION, pos);
        glMaterialfv(GL_FRONT, GL_AMBIENT, amb);
        glMaterialfv(GL_FRONT, GL_DIFFUSE, dif);
        glBegin(GL_TRIANGLES);
        glNormal3f(0, 0, 1);
        glVertex2f(10, 10);
        glNormal3f(0.6f, 0, 0.8f);
        glVertex2f(30, 10);
        glNormal3f(0, 0.8f, 0.6f);
        glVertex2f(20, 30);
        glEnd();
        glDisable(GL_LIGHTING);
    }
    n = glRenderMode(GL_RENDER);
    log_feedback("lit", n, GL_3D_COLOR);

    /* A perspective projection: 4D gives the clip w. */
    start(GL_4D_COLOR_TEXTURE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(1, 1, 1);
    glTexCoord2f(0.5f, 0.5f);
    glBegin(GL_TRIANGLES);
    glVertex3f(-1, -1, -2);
    glVertex3f(1, -1, -4);
    glVertex3f(0, 1, -3);
    glEnd();
    n = glRenderMode(GL_RENDER);
    log_feedback("perspective", n, GL_4D_COLOR_TEXTURE);
    ortho_pixels();

    /* Overflow: glRenderMode returns -1, the values that fit are written. */
    glFeedbackBuffer(10, GL_2D, g_fb);
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_POINTS);
    glVertex2f(10, 10);
    glVertex2f(20, 20);
    glVertex2f(30, 30);
    glVertex2f(40, 40);
    glEnd();
    n = glRenderMode(GL_RENDER);
    log_printf("overflowing buffer of 10: glRenderMode returns %d\n", n);
    log_feedback("what fits", 9, GL_2D);

    /* Nothing is drawn in feedback mode. */
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    start(GL_2D);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 1);
    glVertex2f(0, 0);
    glVertex2f(100, 0);
    glVertex2f(0, 100);
    glEnd();
    glRenderMode(GL_RENDER);
    log_error("end");
    finish_frame();
    return test_finish();
}
