/* GL_POLYGONs of thousands of vertices (longer than any internal vertex
 * batch, so a polygon is drawn while its vertices arrive): filled with
 * smooth colours (affine in position), and flat shaded (the first
 * vertex's colour); from glBegin/glEnd (bottom half) and from glDrawArrays
 * (top half, where the flat one reaches outside the window: clipped). */
#include "common.h"

#define N 3001

static float v[N][2], c[N][3];
static GLboolean ef[N];

/* An ellipse of N rim vertices around (cx, cy). */
static void rim(float cx, float cy, float rx, float ry)
{
    int i;
    for (i = 0; i < N; i++) {
        float a = 6.2831853f * (float)i / (float)N + 0.0123f;
        v[i][0] = cx + rx * cosf(a);
        v[i][1] = cy + ry * sinf(a);
        /* Colours affine in position: the same inside whatever the
         * triangulation (Mesa splits long polygons where its vertex
         * buffer fills, which depends on what was drawn before). */
        c[i][0] = 0.5f + 0.5f * cosf(a);
        c[i][1] = 0.5f + 0.5f * sinf(a);
        c[i][2] = 0.25f + 0.25f * cosf(a) + 0.25f * sinf(a);
        ef[i] = (i < N / 3 || i > N / 2) ? GL_TRUE : GL_FALSE;
    }
}

static void immediate(void)
{
    int i;
    glBegin(GL_POLYGON);
    for (i = 0; i < N; i++) {
        glColor3fv(c[i]);
        glEdgeFlag(ef[i]);
        glVertex2fv(v[i]);
    }
    glEnd();
    glEdgeFlag(GL_TRUE);
}

static void arrays(void)
{
    glVertexPointer(2, GL_FLOAT, 0, v);
    glColorPointer(3, GL_FLOAT, 0, c);
    glEdgeFlagPointer(0, ef);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_EDGE_FLAG_ARRAY);
    glDrawArrays(GL_POLYGON, 0, N);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_EDGE_FLAG_ARRAY);
}

int main(int argc, char **argv)
{
    int pass;
    test_init(argc, argv, 128, 128);
    ortho_pixels();
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    for (pass = 0; pass < 2; pass++) {
        void (*draw)(void) = pass ? arrays : immediate;
        float y = pass ? 64.0f : 0.0f;
        /* Filled, smooth (bottom left / top left). */
        glShadeModel(GL_SMOOTH);
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
        rim(16.37f, y + 16.29f, 13.1f, 11.3f);
        draw();
        /* (No GL_LINE outline: its edges are 0.03 pixels long, and where
         * such segments light a pixel the two Mesa drivers and swgl each
         * decide at ties. tests/defects.rs checks that an outline, with
         * edge flags, is the same however the polygon's vertices are
         * batched.) */
        /* (Nor GL_POINT: many of its 3001 points share a pixel or fall near
         * pixel edges, where the drivers decide at ties too.) */
        /* Flat shaded; the second one clipped by the window's right edge. */
        glShadeModel(GL_FLAT);
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
        rim(60.31f + 64.0f * pass, y + 48.37f, 13.3f, 11.2f);
        draw();
    }
    log_error("after the polygons");
    finish_frame();
    return test_finish();
}
