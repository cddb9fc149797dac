/* Primitives of thousands of vertices (longer than any internal vertex
 * batch), drawn with glBegin/glEnd, glDrawArrays and glDrawElements: triangle
 * strips with back-face culling (odd triangles keep their winding across any
 * split), fans, quad strips, line strips and loops (the closing segment),
 * flat shading's provoking vertices, and lists/quads/triangles whose vertex
 * count is not a multiple of the primitive's (the leftover is dropped). */
#include "common.h"

#define N 3001

static float sv[N][2], sc[N][3];
static GLuint idx[N];

/* A zigzag strip in the box [x0, x0+w] x [y0, y0+h]: vertex i at column i/2. */
static void make_strip(float x0, float y0, float w, float h)
{
    int i;
    for (i = 0; i < N; i++) {
        sv[i][0] = x0 + w * (float)(i / 2) / (float)(N / 2) + 0.013f;
        sv[i][1] = y0 + ((i % 2) ? h : 0.0f) + 0.021f;
        sc[i][0] = (float)(i % 7) / 6.0f;
        sc[i][1] = (float)(i % 11) / 10.0f;
        sc[i][2] = (float)i / (float)N;
    }
}

/* A circle of n rim vertices around (cx, cy). */
static void make_circle(int n, float cx, float cy, float r)
{
    int i;
    for (i = 0; i < n; i++) {
        float a = 6.2831853f * (float)i / (float)n;
        sv[i][0] = cx + r * cosf(a);
        sv[i][1] = cy + r * sinf(a);
        sc[i][0] = 0.5f + 0.5f * cosf(3 * a);
        sc[i][1] = 0.5f + 0.5f * sinf(2 * a);
        sc[i][2] = (float)i / (float)n;
    }
}

/* A path of n vertices outside the window, but vertices 0, 1, 1022..1027,
 * n-3, n-2 and n-1, which lie near (cx, cy). */
static void make_path(int n, float cx, float cy)
{
    int i;
    for (i = 0; i < n; i++) {
        int near_ = i < 2 || (i >= 1022 && i <= 1027) || i >= n - 3;
        float a = 2.39996f * (float)i;
        float r = near_ ? 12.0f : 400.0f;
        sv[i][0] = cx + r * cosf(a) + (near_ ? 0.0f : 500.0f);
        sv[i][1] = cy + r * sinf(a);
        sc[i][0] = 0.3f + 0.7f * (float)(i % 5) / 4.0f;
        sc[i][1] = 0.3f + 0.7f * (float)(i % 3) / 2.0f;
        sc[i][2] = (float)i / (float)n;
    }
}

static void immediate(GLenum mode, int n)
{
    int i;
    glBegin(mode);
    for (i = 0; i < n; i++) {
        glColor3fv(sc[i]);
        glVertex2fv(sv[i]);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    int i;
    test_init(argc, argv, 160, 128);
    ortho_pixels();
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    for (i = 0; i < N; i++)
        idx[i] = (GLuint)i;

    /* Strips, culled: only front faces remain, which is all of them when the
     * alternate winding rule holds across the whole strip. */
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CW);
    make_strip(2.0f, 2.0f, 150.0f, 10.0f);
    immediate(GL_TRIANGLE_STRIP, N);
    make_strip(2.0f, 14.0f, 150.0f, 10.0f);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, sv);
    glColorPointer(3, GL_FLOAT, 0, sc);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, N);
    make_strip(2.0f, 26.0f, 150.0f, 10.0f);
    glDrawElements(GL_TRIANGLE_STRIP, N, GL_UNSIGNED_INT, idx);
    /* Starting at an odd vertex flips the first triangle: CCW is front now. */
    glFrontFace(GL_CCW);
    make_strip(2.0f, 38.0f, 150.0f, 10.0f);
    glDrawArrays(GL_TRIANGLE_STRIP, 1, N - 1);
    glDisable(GL_CULL_FACE);

    /* Flat-shaded quad strip: each quad takes the colour of its last vertex. */
    glShadeModel(GL_FLAT);
    make_strip(2.0f, 50.0f, 150.0f, 8.0f);
    glDrawArrays(GL_QUAD_STRIP, 0, N);
    glShadeModel(GL_SMOOTH);

    /* Fans and loops around circles. */
    make_circle(2100, 25.0f, 90.0f, 20.0f);
    glDrawArrays(GL_TRIANGLE_FAN, 0, 2100);
    /* Line loops and strips whose vertices lie far outside the window but
     * for a few: the segments that show are the closing one, those at the
     * ends and one in the middle of the primitive. */
    make_path(2500, 60.5f, 75.5f);
    glDisableClientState(GL_COLOR_ARRAY);
    glColor3f(1.0f, 1.0f, 0.3f);
    glDrawArrays(GL_LINE_LOOP, 0, 2500);
    make_path(2500, 95.5f, 75.5f);
    glEnableClientState(GL_COLOR_ARRAY);
    immediate(GL_LINE_LOOP, 2500);
    make_path(2400, 125.5f, 75.5f);
    glDrawElements(GL_LINE_STRIP, 2400, GL_UNSIGNED_INT, idx);

    /* Counts that are not multiples: the leftover vertices draw nothing.
     * Only the primitives around vertex 1024 and the last ones are inside. */
    make_path(2049, 60.5f, 110.5f);
    glDrawArrays(GL_TRIANGLES, 0, 2049);
    make_path(2049, 100.5f, 110.5f);
    glDrawArrays(GL_LINES, 0, 2049);
    make_path(2051, 130.5f, 110.5f);
    immediate(GL_QUADS, 2051);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    log_error("after draws");
    finish_frame();
    return test_finish();
}
