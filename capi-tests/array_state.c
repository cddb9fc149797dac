/* Vertex array state: initial values, glGet of every array's enable flag,
 * size, type and stride, glGetPointerv against the pointer passed, errors of
 * the pointer calls (state unchanged after bad sizes and types; not checked
 * after negative strides, which Mesa 22 stores despite the error), glPushClientAttrib/glPopClientAttrib
 * with GL_CLIENT_VERTEX_ARRAY_BIT (pointers and enables restored; drawn:
 * left, the arrays set before the push, with the colour array enabled before
 * the push; right, the colour array disabled again by the pop, so the current
 * colour), GL_CLIENT_PIXEL_STORE_BIT (glPixelStore values restored) and the
 * two bits apart, the client stack depth, overflow and underflow. */
#include "common.h"

static void yes(const char *what, int cond)
{
    log_printf("%s: %s\n", what, cond ? "yes" : "no");
}

static const char *enum_name(GLint e)
{
    switch (e) {
    case GL_BYTE: return "GL_BYTE";
    case GL_UNSIGNED_BYTE: return "GL_UNSIGNED_BYTE";
    case GL_SHORT: return "GL_SHORT";
    case GL_UNSIGNED_SHORT: return "GL_UNSIGNED_SHORT";
    case GL_INT: return "GL_INT";
    case GL_UNSIGNED_INT: return "GL_UNSIGNED_INT";
    case GL_FLOAT: return "GL_FLOAT";
    case GL_DOUBLE: return "GL_DOUBLE";
    default: return "?";
    }
}

static GLint geti(GLenum pname)
{
    GLint v = -12345;
    glGetIntegerv(pname, &v);
    return v;
}

static GLvoid *getp(GLenum pname)
{
    GLvoid *p = (GLvoid *)&p; /* not NULL */
    glGetPointerv(pname, &p);
    return p;
}

static const char *same(GLvoid *a, const void *b)
{
    return a == (GLvoid *)b ? "same" : "different";
}

static void log_arrays(const char *label, const void *vp, const void *cp, const void *np,
                       const void *tp, const void *ep)
{
    log_printf("%s:\n", label);
    log_printf("  enabled: vertex %d colour %d normal %d texcoord %d edge %d index %d\n",
               glIsEnabled(GL_VERTEX_ARRAY), glIsEnabled(GL_COLOR_ARRAY), glIsEnabled(GL_NORMAL_ARRAY),
               glIsEnabled(GL_TEXTURE_COORD_ARRAY), glIsEnabled(GL_EDGE_FLAG_ARRAY),
               glIsEnabled(GL_INDEX_ARRAY));
    log_printf("  vertex size %d type %s stride %d pointer %s\n", geti(GL_VERTEX_ARRAY_SIZE),
               enum_name(geti(GL_VERTEX_ARRAY_TYPE)), geti(GL_VERTEX_ARRAY_STRIDE),
               same(getp(GL_VERTEX_ARRAY_POINTER), vp));
    log_printf("  colour size %d type %s stride %d pointer %s\n", geti(GL_COLOR_ARRAY_SIZE),
               enum_name(geti(GL_COLOR_ARRAY_TYPE)), geti(GL_COLOR_ARRAY_STRIDE),
               same(getp(GL_COLOR_ARRAY_POINTER), cp));
    log_printf("  normal type %s stride %d pointer %s\n", enum_name(geti(GL_NORMAL_ARRAY_TYPE)),
               geti(GL_NORMAL_ARRAY_STRIDE), same(getp(GL_NORMAL_ARRAY_POINTER), np));
    log_printf("  texcoord size %d type %s stride %d pointer %s\n", geti(GL_TEXTURE_COORD_ARRAY_SIZE),
               enum_name(geti(GL_TEXTURE_COORD_ARRAY_TYPE)), geti(GL_TEXTURE_COORD_ARRAY_STRIDE),
               same(getp(GL_TEXTURE_COORD_ARRAY_POINTER), tp));
    log_printf("  edge flag stride %d pointer %s\n", geti(GL_EDGE_FLAG_ARRAY_STRIDE),
               same(getp(GL_EDGE_FLAG_ARRAY_POINTER), ep));
    log_printf("  GL_VERTEX_ARRAY via glGetBooleanv: ");
    {
        GLboolean b = 7;
        glGetBooleanv(GL_VERTEX_ARRAY, &b);
        log_printf("%d\n", b);
    }
}

static const GLenum pixel_params[16] = {
    GL_UNPACK_SWAP_BYTES, GL_UNPACK_LSB_FIRST, GL_UNPACK_ROW_LENGTH, GL_UNPACK_SKIP_ROWS,
    GL_UNPACK_SKIP_PIXELS, GL_UNPACK_ALIGNMENT, GL_UNPACK_IMAGE_HEIGHT, GL_UNPACK_SKIP_IMAGES,
    GL_PACK_SWAP_BYTES, GL_PACK_LSB_FIRST, GL_PACK_ROW_LENGTH, GL_PACK_SKIP_ROWS,
    GL_PACK_SKIP_PIXELS, GL_PACK_ALIGNMENT, GL_PACK_IMAGE_HEIGHT, GL_PACK_SKIP_IMAGES,
};
static const GLint pixel_defaults[16] = {0, 0, 0, 0, 0, 4, 0, 0, 0, 0, 0, 0, 0, 4, 0, 0};

static void log_pixel_store(const char *label)
{
    int i;
    log_printf("%s:", label);
    for (i = 0; i < 16; i++)
        log_printf(" %d", geti(pixel_params[i]));
    log_printf("\n");
}

static void set_pixel_store(const GLint *v)
{
    int i;
    for (i = 0; i < 16; i++)
        glPixelStorei(pixel_params[i], v[i]);
}

int main(int argc, char **argv)
{
    static const GLshort verts[12] = {3, 3, 0, 29, 5, 0, 10, 28, 0, 27, 26, 0};
    static const GLubyte cols[16] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 0, 255};
    static const GLbyte norms[9] = {0, 0, 127, 0, 127, 0, 127, 0, 0};
    static const GLint texs[8] = {0, 1, 2, 3, 4, 5, 6, 7};
    static const GLboolean edges[4] = {1, 0, 1, 0};
    static const GLfloat other[16] = {0};
    static const GLint pixel_set[16] = {1, 1, 7, 3, 2, 1, 5, 1, 1, 1, 9, 4, 6, 2, 3, 2};
    static const GLint pixel_other[16] = {0, 0, 11, 1, 1, 8, 2, 3, 0, 0, 13, 2, 1, 8, 1, 1};
    GLint max = 0, depth, i, n;
    GLenum err;
    test_init(argc, argv, 64, 32);
    ortho_pixels();
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    log_arrays("initial", NULL, NULL, NULL, NULL, NULL);
    log_printf("GL_INDEX_ARRAY type %s stride %d\n", enum_name(geti(GL_INDEX_ARRAY_TYPE)),
               geti(GL_INDEX_ARRAY_STRIDE));
    log_printf("GL_CLIENT_ATTRIB_STACK_DEPTH initially %d\n", geti(GL_CLIENT_ATTRIB_STACK_DEPTH));
    log_pixel_store("pixel store initially");

    glVertexPointer(3, GL_SHORT, 6, verts);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, cols);
    glNormalPointer(GL_BYTE, 3, norms);
    glTexCoordPointer(2, GL_INT, 8, texs);
    glEdgeFlagPointer(1, edges);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_EDGE_FLAG_ARRAY);
    log_arrays("after setting (vertex 3 SHORT 6, colour 4 UNSIGNED_BYTE 0, normal BYTE 3, "
               "texcoord 2 INT 8, edge 1)", verts, cols, norms, texs, edges);
    glDisableClientState(GL_EDGE_FLAG_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    log_error("setting");

    log_printf("== pointer errors (state unchanged)\n");
    glVertexPointer(1, GL_FLOAT, 0, other);
    log_error("glVertexPointer size 1");
    glVertexPointer(5, GL_FLOAT, 0, other);
    log_error("glVertexPointer size 5");
    glVertexPointer(2, GL_BYTE, 0, other);
    log_error("glVertexPointer type GL_BYTE");
    glVertexPointer(2, GL_UNSIGNED_SHORT, 0, other);
    log_error("glVertexPointer type GL_UNSIGNED_SHORT");
    glColorPointer(2, GL_FLOAT, 0, other);
    log_error("glColorPointer size 2");
    glColorPointer(5, GL_FLOAT, 0, other);
    log_error("glColorPointer size 5");
    glColorPointer(4, 0x1234, 0, other);
    log_error("glColorPointer type 0x1234");
    glNormalPointer(GL_UNSIGNED_BYTE, 0, other);
    log_error("glNormalPointer type GL_UNSIGNED_BYTE");
    glTexCoordPointer(0, GL_FLOAT, 0, other);
    log_error("glTexCoordPointer size 0");
    glTexCoordPointer(5, GL_FLOAT, 0, other);
    log_error("glTexCoordPointer size 5");
    glTexCoordPointer(2, GL_BYTE, 0, other);
    log_error("glTexCoordPointer type GL_BYTE");
    glEnableClientState(GL_DEPTH_TEST);
    log_error("glEnableClientState(GL_DEPTH_TEST)");
    glDisableClientState(0x1234);
    log_error("glDisableClientState(0x1234)");
    glGetPointerv(GL_DEPTH_TEST, (GLvoid **)&n);
    log_error("glGetPointerv(GL_DEPTH_TEST)");
    glIsEnabled(0x1234);
    log_error("glIsEnabled(0x1234)");
    log_arrays("after the errors", verts, cols, norms, texs, edges);
    /* Negative strides: the state after these is not logged, as Mesa 22
     * stores the arguments despite the GL_INVALID_VALUE. */
    glVertexPointer(2, GL_FLOAT, -4, other);
    log_error("glVertexPointer stride -4");
    glColorPointer(4, GL_FLOAT, -1, other);
    log_error("glColorPointer stride -1");
    glNormalPointer(GL_FLOAT, -2, other);
    log_error("glNormalPointer stride -2");
    glTexCoordPointer(2, GL_FLOAT, -8, other);
    log_error("glTexCoordPointer stride -8");
    glEdgeFlagPointer(-1, other);
    log_error("glEdgeFlagPointer stride -1");
    glVertexPointer(2, GL_FLOAT, 0, other);
    glVertexPointer(4, GL_DOUBLE, 0, other);
    glColorPointer(3, GL_DOUBLE, 0, other);
    glColorPointer(4, GL_UNSIGNED_INT, 0, other);
    glNormalPointer(GL_DOUBLE, 0, other);
    glTexCoordPointer(1, GL_SHORT, 0, other);
    glTexCoordPointer(3, GL_DOUBLE, 0, other);
    log_error("valid sizes and types");
    glVertexPointer(3, GL_SHORT, 6, verts);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, cols);
    glNormalPointer(GL_BYTE, 3, norms);
    glTexCoordPointer(2, GL_INT, 8, texs);
    glEdgeFlagPointer(1, edges);

    log_printf("== glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT)\n");
    glEnableClientState(GL_COLOR_ARRAY);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    log_printf("GL_CLIENT_ATTRIB_STACK_DEPTH after push: %d\n", geti(GL_CLIENT_ATTRIB_STACK_DEPTH));
    log_printf("GL_ATTRIB_STACK_DEPTH (server stack) unchanged: %d\n", geti(GL_ATTRIB_STACK_DEPTH));
    glVertexPointer(2, GL_FLOAT, 16, other);
    glColorPointer(3, GL_FLOAT, 4, other);
    glNormalPointer(GL_FLOAT, 8, other);
    glTexCoordPointer(4, GL_FLOAT, 12, other);
    glEdgeFlagPointer(2, other);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glEnableClientState(GL_EDGE_FLAG_ARRAY);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2); /* not in this group */
    log_arrays("changed", other, other, other, other, other);
    glPopClientAttrib();
    log_arrays("after pop", verts, cols, norms, texs, edges);
    log_printf("GL_UNPACK_ALIGNMENT not restored: %d\n", geti(GL_UNPACK_ALIGNMENT));
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    /* draw with the restored arrays: 4 vertices of 3 shorts, stride 6 */
    glLoadIdentity();
    glTranslatef(0.37f, 0.29f, 0.0f);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glDisableClientState(GL_COLOR_ARRAY);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, other);
    glPopClientAttrib(); /* colour array disabled again, vertex pointer back */
    glColor3f(0.9f, 0.6f, 0.2f);
    glLoadIdentity();
    glTranslatef(32.37f, 0.29f, 0.0f);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glLoadIdentity();
    glPopClientAttrib();
    log_printf("colour array enabled after the last pop: %d\n", glIsEnabled(GL_COLOR_ARRAY));
    log_error("vertex array push/pop");

    log_printf("== glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT)\n");
    set_pixel_store(pixel_set);
    log_pixel_store("set");
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    set_pixel_store(pixel_other);
    glVertexPointer(2, GL_FLOAT, 0, other); /* not in this group */
    log_pixel_store("changed");
    glPopClientAttrib();
    log_pixel_store("after pop");
    log_printf("vertex pointer not restored: %s\n", same(getp(GL_VERTEX_ARRAY_POINTER), other));
    glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
    set_pixel_store(pixel_defaults);
    glVertexPointer(3, GL_SHORT, 6, verts);
    glDisableClientState(GL_VERTEX_ARRAY);
    glPopClientAttrib();
    log_pixel_store("after GL_CLIENT_ALL_ATTRIB_BITS pop");
    log_printf("vertex pointer after GL_CLIENT_ALL_ATTRIB_BITS pop: %s, enabled %d\n",
               same(getp(GL_VERTEX_ARRAY_POINTER), other), glIsEnabled(GL_VERTEX_ARRAY));
    set_pixel_store(pixel_defaults);
    log_error("pixel store push/pop");

    log_printf("== client stack limits\n");
    glGetIntegerv(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, &max);
    log_printf("GL_MAX_CLIENT_ATTRIB_STACK_DEPTH at least 16: %s\n", max >= 16 ? "yes" : "no");
    if (max < 1 || max > 1000)
        max = 16;
    err = GL_NO_ERROR;
    for (i = 0; i < max && err == GL_NO_ERROR; i++) {
        glPushClientAttrib(i & 1 ? GL_CLIENT_PIXEL_STORE_BIT : GL_CLIENT_VERTEX_ARRAY_BIT);
        err = glGetError();
    }
    log_printf("%s pushes succeed: %s\n", "GL_MAX_CLIENT_ATTRIB_STACK_DEPTH",
               i == max && err == GL_NO_ERROR ? "yes" : "no");
    depth = geti(GL_CLIENT_ATTRIB_STACK_DEPTH);
    log_printf("depth is the maximum: %s\n", depth == max ? "yes" : "no");
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    log_error("one more push");
    log_printf("depth still the maximum: %s\n", geti(GL_CLIENT_ATTRIB_STACK_DEPTH) == max ? "yes" : "no");
    for (i = 0; i < max; i++)
        glPopClientAttrib();
    log_error("popping them all");
    log_printf("depth after popping: %d\n", geti(GL_CLIENT_ATTRIB_STACK_DEPTH));
    glPopClientAttrib();
    log_error("pop on an empty stack");
    log_printf("depth: %d\n", geti(GL_CLIENT_ATTRIB_STACK_DEPTH));
    log_pixel_store("pixel store at the end");
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glDisableClientState(GL_EDGE_FLAG_ARRAY);
    log_error("error");
    finish_frame();
    return test_finish();
}
