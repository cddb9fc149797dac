/* The suffixed entry points of the extensions swgl names in GL_EXTENSIONS,
 * loaded with OSMesaGetProcAddress as a loader does. 10 cells of 32 x 32
 * (bottom row first, left to right), drawn from a 4 x 4 grid of vertices
 * (indices 0..15, row by row from the bottom) with colours affine in position:
 *  0 glLoadTransposeMatrixfARB (a row-major translate + scale), glDrawArraysEXT
 *  1 glMultTransposeMatrixdARB after a translate (a shear), GL_QUADS
 *  2 glVertexPointerEXT / glColorPointerEXT with a count, a GL_TRIANGLE_STRIP
 *  3 glArrayElementEXT inside glBegin/glEnd, GL_TRIANGLES
 *  4 glMultiDrawArraysEXT: two triangle strips and an empty range
 *  5 glMultiDrawElementsEXT: two index lists of GL_UNSIGNED_SHORT
 *  6 glLockArraysEXT(0, 16), glDrawElements and glDrawRangeElementsEXT, unlock
 *  7 glEdgeFlagPointerEXT with GL_POLYGON_MODE GL_LINE: hidden inner edges
 *  8 arrays locked while a display list is compiled (the lock is not compiled)
 *  9 a stride given to glVertexPointerEXT (interleaved position and colour)
 * The log: which entry points OSMesaGetProcAddress finds, the transpose
 * matrix queries, glGetPointervEXT, and the lock's state and errors. The
 * extension string itself is not logged (Mesa's is another). */
#define GL_GLEXT_PROTOTYPES
#include "common.h"
#include <GL/glext.h>

static GLfloat g_pos[32], g_col[48];

static PFNGLLOADTRANSPOSEMATRIXFARBPROC pLoadTransposeMatrixfARB;
static PFNGLMULTTRANSPOSEMATRIXDARBPROC pMultTransposeMatrixdARB;
static PFNGLVERTEXPOINTEREXTPROC pVertexPointerEXT;
static PFNGLCOLORPOINTEREXTPROC pColorPointerEXT;
static PFNGLEDGEFLAGPOINTEREXTPROC pEdgeFlagPointerEXT;
static PFNGLNORMALPOINTEREXTPROC pNormalPointerEXT;
static PFNGLTEXCOORDPOINTEREXTPROC pTexCoordPointerEXT;
static PFNGLINDEXPOINTEREXTPROC pIndexPointerEXT;
static PFNGLGETPOINTERVEXTPROC pGetPointervEXT;
static PFNGLDRAWARRAYSEXTPROC pDrawArraysEXT;
static PFNGLARRAYELEMENTEXTPROC pArrayElementEXT;
static PFNGLMULTIDRAWARRAYSEXTPROC pMultiDrawArraysEXT;
static PFNGLMULTIDRAWELEMENTSEXTPROC pMultiDrawElementsEXT;
static PFNGLDRAWRANGEELEMENTSEXTPROC pDrawRangeElementsEXT;
static PFNGLLOCKARRAYSEXTPROC pLockArraysEXT;
static PFNGLUNLOCKARRAYSEXTPROC pUnlockArraysEXT;

static void *load(const char *name)
{
    void *p = (void *)OSMesaGetProcAddress(name);
    log_printf("%s: %s\n", name, p ? "found" : "NULL");
    if (!p)
        die("an entry point is missing");
    return p;
}

static void cell(int i)
{
    glLoadIdentity();
    glTranslatef((float)((i % 5) * 32), (float)((i / 5) * 32), 0.0f);
}

static void use_grid(void)
{
    pVertexPointerEXT(2, GL_FLOAT, 0, 16, g_pos);
    pColorPointerEXT(3, GL_FLOAT, 0, 16, g_col);
}

static void log_int(const char *label, GLenum pname)
{
    GLint v = -1;
    glGetIntegerv(pname, &v);
    log_printf("%s: %d\n", label, v);
}

int main(int argc, char **argv)
{
    static const float xs[4] = {1.3f, 9.7f, 19.1f, 28.6f};
    static const float ys[4] = {1.4f, 10.2f, 18.9f, 28.3f};
    /* Row-major: x' = 0.8 x + 2.1, y' = 0.9 y + 1.7 (cell 0 at the origin). */
    static const GLfloat load_t[16] = {0.8f, 0, 0, 2.1f, 0, 0.9f, 0, 1.7f, 0, 0, 1, 0, 0, 0, 0, 1};
    /* Row-major shear: x' = x + 0.3 y, y' = 0.7 y + 3.2. */
    static const GLdouble shear_t[16] = {1, 0.3, 0, 0, 0, 0.7, 0, 3.2, 0, 0, 1, 0, 0, 0, 0, 1};
    static const GLint firsts[3] = {2, 0, 9};
    static const GLsizei counts[3] = {4, 0, 5};
    static const GLushort list_a[6] = {0, 1, 5, 5, 4, 0};
    static const GLushort list_b[3] = {10, 11, 15};
    static const GLushort lock_us[6] = {2, 3, 7, 7, 6, 2};
    static const GLubyte lock_ub[6] = {8, 9, 13, 13, 12, 8};
    static const GLsizei me_counts[2] = {6, 3};
    const GLvoid *me_lists[2];
    static const GLubyte quad_ub[4] = {0, 3, 15, 12};
    static GLboolean edges[16];
    static GLfloat inter[16 * 5];
    GLfloat m[16];
    void *p;
    int i, j;

    test_init(argc, argv, 160, 64);
    pLoadTransposeMatrixfARB = (PFNGLLOADTRANSPOSEMATRIXFARBPROC)load("glLoadTransposeMatrixfARB");
    pMultTransposeMatrixdARB = (PFNGLMULTTRANSPOSEMATRIXDARBPROC)load("glMultTransposeMatrixdARB");
    pVertexPointerEXT = (PFNGLVERTEXPOINTEREXTPROC)load("glVertexPointerEXT");
    pColorPointerEXT = (PFNGLCOLORPOINTEREXTPROC)load("glColorPointerEXT");
    pEdgeFlagPointerEXT = (PFNGLEDGEFLAGPOINTEREXTPROC)load("glEdgeFlagPointerEXT");
    pNormalPointerEXT = (PFNGLNORMALPOINTEREXTPROC)load("glNormalPointerEXT");
    pTexCoordPointerEXT = (PFNGLTEXCOORDPOINTEREXTPROC)load("glTexCoordPointerEXT");
    pIndexPointerEXT = (PFNGLINDEXPOINTEREXTPROC)load("glIndexPointerEXT");
    pGetPointervEXT = (PFNGLGETPOINTERVEXTPROC)load("glGetPointervEXT");
    pDrawArraysEXT = (PFNGLDRAWARRAYSEXTPROC)load("glDrawArraysEXT");
    pArrayElementEXT = (PFNGLARRAYELEMENTEXTPROC)load("glArrayElementEXT");
    pMultiDrawArraysEXT = (PFNGLMULTIDRAWARRAYSEXTPROC)load("glMultiDrawArraysEXT");
    pMultiDrawElementsEXT = (PFNGLMULTIDRAWELEMENTSEXTPROC)load("glMultiDrawElementsEXT");
    pDrawRangeElementsEXT = (PFNGLDRAWRANGEELEMENTSEXTPROC)load("glDrawRangeElementsEXT");
    pLockArraysEXT = (PFNGLLOCKARRAYSEXTPROC)load("glLockArraysEXT");
    pUnlockArraysEXT = (PFNGLUNLOCKARRAYSEXTPROC)load("glUnlockArraysEXT");

    for (j = 0; j < 4; j++)
        for (i = 0; i < 4; i++) {
            int k = j * 4 + i;
            g_pos[2 * k] = xs[i];
            g_pos[2 * k + 1] = ys[j];
            g_col[3 * k] = xs[i] / 32.0f;
            g_col[3 * k + 1] = ys[j] / 32.0f;
            g_col[3 * k + 2] = 1.0f - xs[i] / 64.0f;
            inter[5 * k] = xs[i];
            inter[5 * k + 1] = ys[j];
            inter[5 * k + 2] = 1.0f - ys[j] / 32.0f;
            inter[5 * k + 3] = xs[i] / 32.0f;
            inter[5 * k + 4] = 0.3f;
            edges[k] = (GLboolean)(k != 5 && k != 10);
        }

    ortho_pixels();
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    use_grid();
    log_error("EXT pointers");

    /* 0: the transpose load replaces the modelview; a strip of the grid's
     * bottom two rows, scaled and moved. */
    glMatrixMode(GL_MODELVIEW);
    pLoadTransposeMatrixfARB(load_t);
    glGetFloatv(GL_TRANSPOSE_MODELVIEW_MATRIX_ARB, m);
    log_matrix("GL_TRANSPOSE_MODELVIEW_MATRIX_ARB after glLoadTransposeMatrixfARB", m);
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    log_matrix("GL_MODELVIEW_MATRIX", m);
    pDrawArraysEXT(GL_TRIANGLE_STRIP, 0, 8);
    log_error("cell 0");

    /* 1: a shear multiplied onto the cell's translation. */
    cell(1);
    pMultTransposeMatrixdARB(shear_t);
    glGetFloatv(GL_TRANSPOSE_MODELVIEW_MATRIX_ARB, m);
    log_matrix("GL_TRANSPOSE_MODELVIEW_MATRIX_ARB after glMultTransposeMatrixdARB", m);
    glBegin(GL_QUADS);
    pArrayElementEXT(0);
    pArrayElementEXT(3);
    pArrayElementEXT(11);
    pArrayElementEXT(8);
    glEnd();
    log_error("cell 1");

    /* 2: a triangle strip over the top two rows. */
    cell(2);
    pDrawArraysEXT(GL_TRIANGLE_STRIP, 8, 8);
    log_error("cell 2");

    /* 3: glArrayElementEXT triangles. */
    cell(3);
    glBegin(GL_TRIANGLES);
    pArrayElementEXT(0);
    pArrayElementEXT(2);
    pArrayElementEXT(14);
    pArrayElementEXT(3);
    pArrayElementEXT(15);
    pArrayElementEXT(7);
    glEnd();
    log_error("cell 3");

    /* 4: glMultiDrawArraysEXT, strips of elements 2..5 and 9..13 (the second
     * range is empty). */
    cell(4);
    pMultiDrawArraysEXT(GL_TRIANGLE_STRIP, firsts, counts, 3);
    log_error("cell 4");
    pMultiDrawArraysEXT(GL_TRIANGLE_STRIP, firsts, counts, -1);
    log_error("glMultiDrawArraysEXT primcount -1");

    /* 5: glMultiDrawElementsEXT. */
    cell(5);
    me_lists[0] = list_a;
    me_lists[1] = list_b;
    pMultiDrawElementsEXT(GL_TRIANGLES, me_counts, GL_UNSIGNED_SHORT, me_lists, 2);
    log_error("cell 5");

    /* 6: drawing while the arrays are locked. */
    cell(6);
    log_int("GL_ARRAY_ELEMENT_LOCK_FIRST_EXT", GL_ARRAY_ELEMENT_LOCK_FIRST_EXT);
    log_int("GL_ARRAY_ELEMENT_LOCK_COUNT_EXT", GL_ARRAY_ELEMENT_LOCK_COUNT_EXT);
    pLockArraysEXT(0, 16);
    log_error("glLockArraysEXT(0, 16)");
    log_int("GL_ARRAY_ELEMENT_LOCK_FIRST_EXT", GL_ARRAY_ELEMENT_LOCK_FIRST_EXT);
    log_int("GL_ARRAY_ELEMENT_LOCK_COUNT_EXT", GL_ARRAY_ELEMENT_LOCK_COUNT_EXT);
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, lock_us);
    pDrawRangeElementsEXT(GL_TRIANGLES, 8, 13, 6, GL_UNSIGNED_BYTE, lock_ub);
    log_error("cell 6");
    pLockArraysEXT(2, 3);
    log_error("glLockArraysEXT while locked");
    pLockArraysEXT(-1, 3);
    log_error("glLockArraysEXT(-1, 3) while locked");
    glBegin(GL_TRIANGLES);
    pUnlockArraysEXT();
    glEnd();
    log_error("glUnlockArraysEXT inside glBegin/glEnd");
    log_int("GL_ARRAY_ELEMENT_LOCK_COUNT_EXT", GL_ARRAY_ELEMENT_LOCK_COUNT_EXT);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    pUnlockArraysEXT();
    log_error("glUnlockArraysEXT");
    log_int("GL_ARRAY_ELEMENT_LOCK_COUNT_EXT after unlock", GL_ARRAY_ELEMENT_LOCK_COUNT_EXT);
    glPopClientAttrib();
    log_int("GL_ARRAY_ELEMENT_LOCK_COUNT_EXT after glPopClientAttrib(VERTEX_ARRAY)", GL_ARRAY_ELEMENT_LOCK_COUNT_EXT);
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    pUnlockArraysEXT();
    glPopClientAttrib();
    log_int("GL_ARRAY_ELEMENT_LOCK_COUNT_EXT after glPopClientAttrib(PIXEL_STORE)", GL_ARRAY_ELEMENT_LOCK_COUNT_EXT);
    pUnlockArraysEXT();
    log_error("glUnlockArraysEXT when not locked");
    pLockArraysEXT(-1, 5);
    log_error("glLockArraysEXT(-1, 5)");
    pLockArraysEXT(0, 0);
    log_error("glLockArraysEXT(0, 0)");
    pLockArraysEXT(0, -2);
    log_error("glLockArraysEXT(0, -2)");
    glBegin(GL_TRIANGLES);
    pLockArraysEXT(0, 4);
    glEnd();
    log_error("glLockArraysEXT inside glBegin/glEnd");
    log_int("GL_ARRAY_ELEMENT_LOCK_COUNT_EXT", GL_ARRAY_ELEMENT_LOCK_COUNT_EXT);

    /* 7: edge flags from an EXT array: the outline of the grid's four corner
     * quad without the edges from vertices 5 and 10. */
    cell(7);
    pEdgeFlagPointerEXT(0, 16, edges);
    glEnableClientState(GL_EDGE_FLAG_ARRAY);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    {
        static const GLubyte tris[12] = {0, 5, 12, 12, 5, 10, 10, 15, 12, 0, 3, 10};
        glDrawElements(GL_TRIANGLES, 12, GL_UNSIGNED_BYTE, tris);
    }
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisableClientState(GL_EDGE_FLAG_ARRAY);
    log_error("cell 7");

    /* 8: a lock inside glNewList/glEndList runs at once and is not compiled. */
    cell(8);
    glNewList(1, GL_COMPILE);
    pLockArraysEXT(4, 8);
    glDrawElements(GL_QUADS, 4, GL_UNSIGNED_BYTE, quad_ub);
    glEndList();
    log_error("glLockArraysEXT in glNewList");
    log_int("GL_ARRAY_ELEMENT_LOCK_FIRST_EXT after glEndList", GL_ARRAY_ELEMENT_LOCK_FIRST_EXT);
    log_int("GL_ARRAY_ELEMENT_LOCK_COUNT_EXT after glEndList", GL_ARRAY_ELEMENT_LOCK_COUNT_EXT);
    pUnlockArraysEXT();
    glCallList(1);
    log_error("glCallList");
    log_int("GL_ARRAY_ELEMENT_LOCK_COUNT_EXT after glCallList", GL_ARRAY_ELEMENT_LOCK_COUNT_EXT);

    /* 9: interleaved through the EXT pointers' stride. */
    cell(9);
    pVertexPointerEXT(2, GL_FLOAT, 5 * sizeof(GLfloat), 16, inter);
    pColorPointerEXT(3, GL_FLOAT, 5 * sizeof(GLfloat), 16, inter + 2);
    pDrawArraysEXT(GL_TRIANGLE_STRIP, 4, 8);
    log_error("cell 9");

    /* glGetPointervEXT and the other EXT pointers. */
    p = NULL;
    pGetPointervEXT(GL_VERTEX_ARRAY_POINTER_EXT, &p);
    log_printf("glGetPointervEXT(GL_VERTEX_ARRAY_POINTER_EXT) is the array: %d\n", p == (void *)inter);
    pNormalPointerEXT(GL_FLOAT, 0, 16, g_col);
    pTexCoordPointerEXT(2, GL_FLOAT, 0, 16, g_pos);
    pIndexPointerEXT(GL_FLOAT, 0, 16, g_pos);
    log_error("glNormalPointerEXT, glTexCoordPointerEXT, glIndexPointerEXT");
    p = NULL;
    pGetPointervEXT(GL_NORMAL_ARRAY_POINTER_EXT, &p);
    log_printf("glGetPointervEXT(GL_NORMAL_ARRAY_POINTER_EXT) is the array: %d\n", p == (void *)g_col);
    log_int("GL_TEXTURE_COORD_ARRAY_SIZE_EXT", GL_TEXTURE_COORD_ARRAY_SIZE_EXT);
    log_int("GL_INDEX_ARRAY_TYPE_EXT", GL_INDEX_ARRAY_TYPE_EXT);
    pVertexPointerEXT(5, GL_FLOAT, 0, 16, g_pos);
    log_error("glVertexPointerEXT size 5");
    pColorPointerEXT(3, GL_FLOAT, -4, 16, g_col);
    log_error("glColorPointerEXT stride -4");
    pEdgeFlagPointerEXT(-1, 16, edges);
    log_error("glEdgeFlagPointerEXT stride -1");

    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    finish_frame();
    return test_finish();
}
