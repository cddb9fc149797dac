/* A walk through the state tables of OpenGL 1.5 (chapter 6, tables
 * 6.5-6.30), log only. For every state variable whose value the spec fixes
 * (implementation-dependent limits, bit counts, ranges and strings are left
 * out), the initial value, the value after setting it, after changing it
 * (clamping where the spec clamps) and after glPushAttrib / glPopAttrib of
 * its group (glPushClientAttrib for client state) are logged. glGet state is
 * queried with glGetIntegerv, glGetFloatv, glGetDoublev and glGetBooleanv
 * (one line each: "NAME i:", "f:", "d:", "b:"), so the conversions of
 * section 6.1.2 are covered: colours map linearly to integers, other floats
 * round, non-zero is GL_TRUE. Other state goes through glIsEnabled,
 * glGetLight, glGetMaterial, glGetTexEnv, glGetTexGen, glGetTexParameter,
 * glGetTexLevelParameter, glGetClipPlane, glGetMap, glGetPixelMap,
 * glGetPolygonStipple, glGetPointerv and glGetBufferParameteriv. Enumerated
 * values are logged as numbers. Values are chosen with fractional parts
 * below one half, so rounding and truncation agree. glGetError after each
 * group and after each deliberate error.
 * Left out where Mesa 22 disagrees with GL 1.5 (comments at each place):
 * integer forms of matrices, GL_TEXTURE_PRIORITY and colours outside
 * [-1, 1]; the raster colour of an out-of-range colour (not clamped by
 * Mesa); GL_TRANSPOSE_TEXTURE_MATRIX of unit 1; GL_TEXTURE_INTERNAL_FORMAT of
 * an unspecified image; glGetPixelMapuiv of index maps; GL_FOG_COORD_SRC,
 * GL_COLOR_SUM, GL_LIGHTi and GL_GENERATE_MIPMAP_HINT across a pop;
 * glDrawBuffer/glReadBuffer(GL_BACK) errors without a back buffer. */
#define GL_GLEXT_PROTOTYPES
#include "state_vars.h"

#define NV 64

static void log_i(const char *name, const char *t, const GLint *v, int n)
{
    int i;
    log_printf("%s %s:", name, t);
    for (i = 0; i < n; i++)
        log_printf(" %d", v[i]);
    log_printf("\n");
}

static void log_u(const char *name, const char *t, const GLuint *v, int n)
{
    int i;
    log_printf("%s %s:", name, t);
    for (i = 0; i < n; i++)
        log_printf(" %u", v[i]);
    log_printf("\n");
}

static void log_f(const char *name, const char *t, const GLfloat *v, int n)
{
    char tmp[64];
    int i;
    log_printf("%s %s:", name, t);
    for (i = 0; i < n; i++)
        log_printf(" %s", fmt_float(tmp, sizeof tmp, v[i]));
    log_printf("\n");
}

static void log_d(const char *name, const char *t, const GLdouble *v, int n)
{
    char tmp[64];
    int i;
    log_printf("%s %s:", name, t);
    for (i = 0; i < n; i++)
        log_printf(" %s", fmt_float(tmp, sizeof tmp, v[i]));
    log_printf("\n");
}

static void log_b(const char *name, const GLboolean *v, int n)
{
    int i;
    log_printf("%s b:", name);
    for (i = 0; i < n; i++)
        log_printf(" %d", v[i]);
    log_printf("\n");
}

static void dump(const struct var *v)
{
    GLint iv[NV];
    GLuint uv[NV];
    GLushort sv[NV];
    GLfloat fv[NV];
    GLdouble dv[NV];
    GLboolean bv[NV];
    int i, n = v->n;
    for (i = 0; i < NV; i++) {
        iv[i] = -7777;
        uv[i] = 7777;
        sv[i] = 7777;
        fv[i] = -7777.0f;
        dv[i] = -7777.0;
        bv[i] = 0x5a;
    }
    switch (v->kind) {
    case K_EN:
        log_printf("%s is: %d\n", v->name, glIsEnabled(v->pname));
        /* fall through */
    case K_GET:
        glGetIntegerv(v->pname, iv);
        log_i(v->name, "i", iv, n);
        /* fall through */
    case K_GETNI:
        glGetFloatv(v->pname, fv);
        log_f(v->name, "f", fv, n);
        glGetDoublev(v->pname, dv);
        log_d(v->name, "d", dv, n);
        glGetBooleanv(v->pname, bv);
        log_b(v->name, bv, n);
        break;
    case K_LIGHT:
        glGetLightiv(v->target, v->pname, iv);
        log_i(v->name, "i", iv, n);
        glGetLightfv(v->target, v->pname, fv);
        log_f(v->name, "f", fv, n);
        break;
    case K_MAT:
        glGetMaterialiv(v->target, v->pname, iv);
        log_i(v->name, "i", iv, n);
        glGetMaterialfv(v->target, v->pname, fv);
        log_f(v->name, "f", fv, n);
        break;
    case K_TEXENV:
        glGetTexEnviv(v->target, v->pname, iv);
        log_i(v->name, "i", iv, n);
        glGetTexEnvfv(v->target, v->pname, fv);
        log_f(v->name, "f", fv, n);
        break;
    case K_TEXGEN:
        glGetTexGeniv(v->target, v->pname, iv);
        log_i(v->name, "i", iv, n);
        glGetTexGenfv(v->target, v->pname, fv);
        log_f(v->name, "f", fv, n);
        glGetTexGendv(v->target, v->pname, dv);
        log_d(v->name, "d", dv, n);
        break;
    case K_TEXPARAM:
        glGetTexParameteriv(v->target, v->pname, iv);
        log_i(v->name, "i", iv, n);
        /* fall through */
    case K_TEXPARAMNI:
        glGetTexParameterfv(v->target, v->pname, fv);
        log_f(v->name, "f", fv, n);
        break;
    case K_TEXLEVEL:
        glGetTexLevelParameteriv(v->target, 0, v->pname, iv);
        log_i(v->name, "i", iv, n);
        glGetTexLevelParameterfv(v->target, 0, v->pname, fv);
        log_f(v->name, "f", fv, n);
        break;
    case K_CLIP:
        glGetClipPlane(v->target, dv);
        log_d(v->name, "d", dv, n);
        break;
    case K_MAP:
        glGetMapiv(v->target, v->pname, iv);
        log_i(v->name, "i", iv, n);
        glGetMapfv(v->target, v->pname, fv);
        log_f(v->name, "f", fv, n);
        glGetMapdv(v->target, v->pname, dv);
        log_d(v->name, "d", dv, n);
        break;
    case K_PMAP:
    case K_PMAPNUI:
        glGetPixelMapfv(v->target, fv);
        log_f(v->name, "f", fv, n);
        if (v->kind == K_PMAP) {
            glGetPixelMapuiv(v->target, uv);
            log_u(v->name, "ui", uv, n);
        }
        glGetPixelMapusv(v->target, sv);
        for (i = 0; i < n; i++)
            uv[i] = sv[i];
        log_u(v->name, "us", uv, n);
        break;
    case K_BUF:
        glGetBufferParameteriv(v->target, v->pname, iv);
        log_i(v->name, "i", iv, n);
        break;
    }
}

static void dump_vars(const char *title, const struct var *v, int n)
{
    int i;
    log_printf("-- %s\n", title);
    for (i = 0; i < n; i++)
        dump(&v[i]);
    log_error("error");
}

#define DUMP(title, arr) dump_vars(title, arr, COUNT(arr))

static void section(const char *name)
{
    log_printf("== %s\n", name);
}

static void log_pointer(const char *name, GLenum pname, const void *expected)
{
    GLvoid *p = (GLvoid *)&p;
    glGetPointerv(pname, &p);
    if (p == NULL)
        log_printf("%s: NULL\n", name);
    else
        log_printf("%s: %s\n", name, p == expected ? "the one set" : "another pointer");
}

/* Vertices and colours are buffered by some implementations; a query
 * flushes them before a pop. */
static void flush_current(void)
{
    GLfloat f[NV];
    glGetFloatv(GL_CURRENT_COLOR, f);
}

/* ------------------------------------------------------------- helpers */

static void dump_units(const char *title, const struct var *v, int n, int client)
{
    GLint saved = 0;
    int u;
    char buf[128];
    glGetIntegerv(client ? GL_CLIENT_ACTIVE_TEXTURE : GL_ACTIVE_TEXTURE, &saved);
    for (u = 0; u < 2; u++) {
        if (client)
            glClientActiveTexture(GL_TEXTURE0 + u);
        else
            glActiveTexture(GL_TEXTURE0 + u);
        snprintf(buf, sizeof buf, "%s, unit %d", title, u);
        dump_vars(buf, v, n);
    }
    if (client)
        glClientActiveTexture((GLenum)saved);
    else
        glActiveTexture((GLenum)saved);
}

#define DUMP_UNITS(title, arr) dump_units(title, arr, COUNT(arr), 0)
#define DUMP_CLIENT_UNITS(title, arr) dump_units(title, arr, COUNT(arr), 1)

static void set_enables(const struct var *v, int n, int on, int client)
{
    int i;
    for (i = 0; i < n; i++) {
        if (client) {
            if (on)
                glEnableClientState(v[i].pname);
            else
                glDisableClientState(v[i].pname);
        } else {
            if (on)
                glEnable(v[i].pname);
            else
                glDisable(v[i].pname);
        }
    }
}

static void log_stipple(const char *title)
{
    GLubyte p[128 + 16];
    int r, c;
    memset(p, 0x77, sizeof p);
    glGetPolygonStipple(p);
    log_printf("-- %s\n", title);
    for (r = 0; r < 4; r++) {
        log_printf("stipple rows %d-%d:", r * 8, r * 8 + 7);
        for (c = 0; c < 32; c++)
            log_printf("%s%02x", c % 4 ? "" : " ", p[r * 32 + c]);
        log_printf("\n");
    }
    log_printf("stipple bytes after the pattern untouched: %s\n", p[128] == 0x77 ? "yes" : "no");
    log_error("error");
}

static void fv4(GLfloat *v, GLfloat a, GLfloat b, GLfloat c, GLfloat d)
{
    v[0] = a;
    v[1] = b;
    v[2] = c;
    v[3] = d;
}

/* -------------------------------------------------------------- sections */

static void current_state(void)
{
    section("current values (table 6.5), GL_CURRENT_BIT");
    DUMP("initial", v_current_initial);
    DUMP_UNITS("initial", v_current_unit);

    glColor4f(1.25f, -2.0f, 0.0f, 3.0f);
    DUMP("glColor4f(1.25, -2, 0, 3), unclamped", v_current_color_ni);
    /* The raster colour is the clamped colour (2.13, 2.14.6); Mesa 22 keeps
     * it unclamped, so the raster position takes an in-range colour. */
    glColor4f(0.25f, 0.625f, 0.875f, 0.125f);
    glSecondaryColor3f(0.375f, -0.25f, 0.625f);
    glIndexf(3.25f);
    glNormal3f(0.6f, -0.8f, 0.0f);
    glFogCoordf(2.25f);
    glEdgeFlag(GL_FALSE);
    glMultiTexCoord4f(GL_TEXTURE0, 0.25f, -1.25f, 2.125f, 0.375f);
    glMultiTexCoord4f(GL_TEXTURE1, 3.125f, 0.0f, -0.25f, 1.0f);
    glRasterPos3f(0.3f, -0.4f, -0.6f); /* window (26, 9, 0.2) */
    glColor4f(0.25f, -0.375f, 0.75f, 0.125f);
    DUMP("set", v_current);
    DUMP_UNITS("set", v_current_unit);

    glPushAttrib(GL_CURRENT_BIT);
    glColor4f(0.875f, 0.125f, 0.625f, 1.0f);
    glSecondaryColor3f(0.0f, 1.0f, 0.0f);
    glIndexf(9.0f);
    glNormal3f(0.0f, 1.0f, 0.0f);
    glFogCoordf(-4.0f);
    glEdgeFlag(GL_TRUE);
    glMultiTexCoord4f(GL_TEXTURE0, 9.0f, 8.0f, 7.0f, 6.0f);
    glMultiTexCoord4f(GL_TEXTURE1, -9.0f, -8.0f, -7.0f, -6.0f);
    glRasterPos3f(2.0f, 0.0f, 0.0f); /* outside the view volume */
    DUMP("changed: raster position outside", v_raster_valid);
    flush_current();
    glPopAttrib();
    DUMP("after glPopAttrib", v_current);
    DUMP_UNITS("after glPopAttrib", v_current_unit);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glEdgeFlag(GL_TRUE);
}

static void array_state(void)
{
    static GLshort vbuf[64];
    static GLbyte nbuf[64];
    static GLfloat sbuf[64];
    static GLubyte ibuf[64];
    static GLdouble fbuf[64];
    static GLboolean ebuf[64];
    static GLint tbuf[64];
    static GLfloat other[64];
    void *mapped;

    section("vertex arrays (tables 6.6-6.7), GL_CLIENT_VERTEX_ARRAY_BIT");
    DUMP("initial", v_arrays);
    DUMP_CLIENT_UNITS("initial", v_arrays_unit);
    log_pointer("GL_VERTEX_ARRAY_POINTER", GL_VERTEX_ARRAY_POINTER, NULL);
    log_pointer("GL_NORMAL_ARRAY_POINTER", GL_NORMAL_ARRAY_POINTER, NULL);
    log_pointer("GL_COLOR_ARRAY_POINTER", GL_COLOR_ARRAY_POINTER, NULL);
    log_pointer("GL_SECONDARY_COLOR_ARRAY_POINTER", GL_SECONDARY_COLOR_ARRAY_POINTER, NULL);
    log_pointer("GL_INDEX_ARRAY_POINTER", GL_INDEX_ARRAY_POINTER, NULL);
    log_pointer("GL_FOG_COORD_ARRAY_POINTER", GL_FOG_COORD_ARRAY_POINTER, NULL);
    log_pointer("GL_EDGE_FLAG_ARRAY_POINTER", GL_EDGE_FLAG_ARRAY_POINTER, NULL);
    log_pointer("GL_TEXTURE_COORD_ARRAY_POINTER", GL_TEXTURE_COORD_ARRAY_POINTER, NULL);

    /* a buffer object: name 5, bound before it has data */
    glBindBuffer(GL_ARRAY_BUFFER, 5);
    DUMP("buffer object 5, new", v_buffer);
    glBufferData(GL_ARRAY_BUFFER, 64, NULL, GL_STREAM_COPY);
    DUMP("buffer object 5, 64 bytes GL_STREAM_COPY", v_buffer);
    mapped = glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY);
    DUMP("buffer object 5, mapped GL_WRITE_ONLY", v_buffer);
    {
        GLvoid *bp = NULL;
        glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &bp);
        log_printf("GL_BUFFER_MAP_POINTER: %s\n", bp == mapped && bp ? "the one returned by glMapBuffer" : "another pointer");
    }
    log_printf("glUnmapBuffer: %d\n", glUnmapBuffer(GL_ARRAY_BUFFER));
    DUMP("buffer object 5, unmapped", v_buffer);

    glColorPointer(3, GL_UNSIGNED_BYTE, 7, (const GLvoid *)8); /* from buffer 5 */
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glVertexPointer(2, GL_SHORT, 12, vbuf);
    glNormalPointer(GL_BYTE, 5, nbuf);
    glSecondaryColorPointer(3, GL_FLOAT, 20, sbuf);
    glIndexPointer(GL_UNSIGNED_BYTE, 3, ibuf);
    glFogCoordPointer(GL_DOUBLE, 16, fbuf);
    glEdgeFlagPointer(9, ebuf);
    glClientActiveTexture(GL_TEXTURE1);
    glTexCoordPointer(1, GL_INT, 24, tbuf);
    glBindBuffer(GL_ARRAY_BUFFER, 5);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 9);
    set_enables(v_client_enables, COUNT(v_client_enables), 1, 1);
    glClientActiveTexture(GL_TEXTURE0);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY); /* unit 0 off, unit 1 on */
    glClientActiveTexture(GL_TEXTURE1);
    DUMP("set", v_arrays);
    DUMP_CLIENT_UNITS("set", v_arrays_unit);
    log_pointer("GL_VERTEX_ARRAY_POINTER", GL_VERTEX_ARRAY_POINTER, vbuf);
    log_pointer("GL_NORMAL_ARRAY_POINTER", GL_NORMAL_ARRAY_POINTER, nbuf);
    log_pointer("GL_COLOR_ARRAY_POINTER (offset 8)", GL_COLOR_ARRAY_POINTER, (const GLvoid *)8);
    log_pointer("GL_SECONDARY_COLOR_ARRAY_POINTER", GL_SECONDARY_COLOR_ARRAY_POINTER, sbuf);
    log_pointer("GL_INDEX_ARRAY_POINTER", GL_INDEX_ARRAY_POINTER, ibuf);
    log_pointer("GL_FOG_COORD_ARRAY_POINTER", GL_FOG_COORD_ARRAY_POINTER, fbuf);
    log_pointer("GL_EDGE_FLAG_ARRAY_POINTER", GL_EDGE_FLAG_ARRAY_POINTER, ebuf);
    log_pointer("GL_TEXTURE_COORD_ARRAY_POINTER unit 1", GL_TEXTURE_COORD_ARRAY_POINTER, tbuf);

    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glVertexPointer(4, GL_FLOAT, 0, other);
    glNormalPointer(GL_FLOAT, 0, other);
    glColorPointer(4, GL_FLOAT, 0, other);
    glSecondaryColorPointer(3, GL_UNSIGNED_SHORT, 0, other);
    glIndexPointer(GL_SHORT, 0, other);
    glFogCoordPointer(GL_FLOAT, 0, other);
    glEdgeFlagPointer(0, other);
    glTexCoordPointer(3, GL_SHORT, 0, other);
    glVertexPointer(5, GL_FLOAT, 0, other);
    log_error("changed: glVertexPointer with size 5");
    set_enables(v_client_enables, COUNT(v_client_enables), 0, 1);
    glClientActiveTexture(GL_TEXTURE0);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glPopClientAttrib();
    DUMP("after glPopClientAttrib", v_arrays);
    DUMP_CLIENT_UNITS("after glPopClientAttrib", v_arrays_unit);
    log_pointer("GL_VERTEX_ARRAY_POINTER", GL_VERTEX_ARRAY_POINTER, vbuf);
    log_pointer("GL_COLOR_ARRAY_POINTER (offset 8)", GL_COLOR_ARRAY_POINTER, (const GLvoid *)8);
    log_pointer("GL_TEXTURE_COORD_ARRAY_POINTER unit 1", GL_TEXTURE_COORD_ARRAY_POINTER, tbuf);

    set_enables(v_client_enables, COUNT(v_client_enables), 0, 1);
    glClientActiveTexture(GL_TEXTURE1);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glClientActiveTexture(GL_TEXTURE0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    log_error("error");
}

static void transform_state(void)
{
    static const GLdouble plane0[4] = {1.0, -2.0, 0.25, 3.0};
    static const GLdouble plane5[4] = {0.0, 0.375, -1.125, 0.0};
    static const GLdouble planey[4] = {0.0, 1.0, 0.0, 0.0};
    static const GLfloat m[16] = {1.1f, -0.3f, 0.7f, 0.0f, 0.2f, 2.3f, -1.4f, 0.0f,
                                  -0.6f, 0.9f, 1.7f, 0.0f, 3.2f, -4.1f, 0.35f, 1.0f};
    section("transformation (table 6.8), GL_TRANSFORM_BIT");
    DUMP("initial", v_transform);
    DUMP_UNITS("initial", v_transform_unit);
    DUMP("initial, unit 0", v_transpose_texture);

    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClipPlane(GL_CLIP_PLANE0, plane0);
    glPushMatrix();
    glTranslatef(0.0f, 0.0f, 2.0f);
    glClipPlane(GL_CLIP_PLANE5, plane5); /* eye space: times the inverse */
    glPopMatrix();
    glEnable(GL_CLIP_PLANE0);
    glEnable(GL_CLIP_PLANE5);
    glEnable(GL_NORMALIZE);
    glEnable(GL_RESCALE_NORMAL);
    glPushMatrix();
    glPushMatrix();
    glLoadMatrixf(m);
    glTranslatef(1.0f, -1.0f, 2.0f);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glFrustum(-2.0, 1.0, -1.0, 1.0, 1.0, 3.0);
    glMatrixMode(GL_TEXTURE);
    glScalef(2.0f, 3.0f, 0.25f);
    glActiveTexture(GL_TEXTURE1);
    glPushMatrix();
    glTranslatef(0.25f, -0.125f, 3.0f);
    glRotatef(180.0f, 0.0f, 0.0f, 1.0f); /* cos is -1 exactly enough: */
    glLoadIdentity();                    /* replaced, rotation is not exact */
    glTranslatef(0.25f, -0.125f, 3.0f);
    glScalef(-1.0f, 2.0f, 1.0f);
    glActiveTexture(GL_TEXTURE0);
    glMatrixMode(GL_PROJECTION);
    DUMP("set", v_transform);
    DUMP_UNITS("set", v_transform_unit);
    glActiveTexture(GL_TEXTURE0);
    DUMP("set, unit 0", v_transpose_texture);

    glPushAttrib(GL_TRANSFORM_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClipPlane(GL_CLIP_PLANE0, planey);
    glScalef(2.0f, 2.0f, 2.0f); /* matrices are not in the group */
    glDisable(GL_CLIP_PLANE0);
    glDisable(GL_CLIP_PLANE5);
    glDisable(GL_NORMALIZE);
    glDisable(GL_RESCALE_NORMAL);
    glMatrixMode(0x1234);
    log_error("changed: glMatrixMode(0x1234)");
    glPopAttrib();
    DUMP("after glPopAttrib", v_transform);

    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glActiveTexture(GL_TEXTURE1);
    glPopMatrix();
    glLoadIdentity();
    glActiveTexture(GL_TEXTURE0);
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glPopMatrix();
    glPopMatrix();
    glLoadIdentity();
    glDisable(GL_CLIP_PLANE0);
    glDisable(GL_CLIP_PLANE5);
    glDisable(GL_NORMALIZE);
    glDisable(GL_RESCALE_NORMAL);
    DUMP("restored", v_transform);
}

static void viewport_state(void)
{
    section("viewport and depth range (table 6.8), GL_VIEWPORT_BIT");
    DUMP("initial", v_viewport);
    glViewport(3, 4, 25, 17);
    glDepthRange(0.2, 0.7);
    DUMP("set", v_viewport);
    glPushAttrib(GL_VIEWPORT_BIT);
    glViewport(0, 0, 40, 30);
    glDepthRange(-0.5, 1.25);
    DUMP("changed: glDepthRange(-0.5, 1.25) clamped", v_viewport);
    glViewport(0, 0, -1, 5);
    log_error("glViewport with a negative width");
    glPopAttrib();
    DUMP("after glPopAttrib", v_viewport);
    glViewport(0, 0, 40, 30);
    glDepthRange(0.0, 1.0);
}

static void fog_state(void)
{
    GLfloat c[4];
    section("fog and colour sum (table 6.9), GL_FOG_BIT");
    DUMP("initial", v_fog);
    fv4(c, 0.25f, 0.625f, 0.125f, 0.75f);
    glFogfv(GL_FOG_COLOR, c);
    glFogf(GL_FOG_INDEX, 2.25f);
    glFogf(GL_FOG_DENSITY, 0.375f);
    glFogf(GL_FOG_START, 2.25f);
    glFogf(GL_FOG_END, 7.125f);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
    glEnable(GL_FOG);
    glEnable(GL_COLOR_SUM);
    DUMP("set", v_fog);
    glPushAttrib(GL_FOG_BIT);
    fv4(c, 1.25f, -0.5f, 0.375f, 2.0f);
    glFogfv(GL_FOG_COLOR, c);
    glFogf(GL_FOG_DENSITY, 1.25f);
    glFogf(GL_FOG_START, -3.0f);
    glFogf(GL_FOG_END, 0.0f);
    glFogi(GL_FOG_MODE, GL_EXP2);
    /* GL_FOG_COORD_SRC and GL_COLOR_SUM are left alone: Mesa 22 does not
     * restore them from GL_FOG_BIT */
    glDisable(GL_FOG);
    DUMP("changed: colour (1.25, -0.5, 0.375, 2) clamped", v_fog);
    glFogf(GL_FOG_DENSITY, -1.0f);
    log_error("glFogf(GL_FOG_DENSITY, -1)");
    glFogi(GL_FOG_MODE, GL_LINE);
    log_error("glFogi(GL_FOG_MODE, GL_LINE)");
    glPopAttrib();
    DUMP("after glPopAttrib", v_fog);
    glDisable(GL_FOG);
    glDisable(GL_COLOR_SUM);
}

static void lighting_state(void)
{
    GLfloat v[4];
    section("lighting (tables 6.10-6.11), GL_LIGHTING_BIT");
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    DUMP("initial", v_lighting);

    glShadeModel(GL_FLAT);
    fv4(v, 0.125f, -0.25f, 0.375f, 1.0f);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, v);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, 2.0f);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glColorMaterial(GL_BACK, GL_SPECULAR);
    fv4(v, 0.125f, 0.25f, -0.375f, 1.0f);
    glMaterialfv(GL_FRONT, GL_AMBIENT, v);
    fv4(v, 0.625f, 0.375f, 0.875f, 0.25f);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, v);
    fv4(v, 0.75f, -0.125f, 0.0f, 0.375f);
    glMaterialfv(GL_BACK, GL_SPECULAR, v);
    fv4(v, 0.0625f, 0.125f, 0.1875f, 0.875f);
    glMaterialfv(GL_FRONT, GL_EMISSION, v);
    glMaterialf(GL_FRONT, GL_SHININESS, 12.25f);
    glMateriali(GL_BACK, GL_SHININESS, 100);
    fv4(v, 1.25f, 2.125f, 3.375f, 0.0f);
    glMaterialfv(GL_FRONT, GL_COLOR_INDEXES, v);

    fv4(v, 0.25f, 0.125f, -0.375f, 0.875f);
    glLightfv(GL_LIGHT1, GL_AMBIENT, v);
    fv4(v, 0.375f, 0.625f, 0.875f, 0.125f);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, v);
    fv4(v, -0.25f, 0.0f, 1.0f, 0.75f);
    glLightfv(GL_LIGHT1, GL_SPECULAR, v);
    fv4(v, 1.0f, -2.0f, 3.0f, 1.0f);
    glLightfv(GL_LIGHT1, GL_POSITION, v);
    fv4(v, 0.0f, -1.0f, -2.0f, 0.0f);
    glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, v);
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 12.25f);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 45.25f);
    glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 2.25f);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.125f);
    glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.0625f);
    glPushMatrix(); /* positions and directions are stored in eye space */
    glTranslatef(1.0f, 2.0f, 3.0f);
    fv4(v, 1.0f, 1.0f, 1.0f, 1.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, v);
    fv4(v, 0.0f, 0.0f, -3.0f, 0.0f);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, v);
    glScalef(2.0f, 1.0f, 1.0f);
    fv4(v, 0.0f, 1.0f, 1.0f, 0.0f);
    glLightfv(GL_LIGHT7, GL_POSITION, v);
    glPopMatrix();
    glLighti(GL_LIGHT7, GL_SPOT_CUTOFF, 90);
    glLighti(GL_LIGHT7, GL_SPOT_EXPONENT, 128);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT1);
    glDisable(GL_LIGHT0);
    DUMP("set", v_lighting);

    glPushAttrib(GL_LIGHTING_BIT);
    glShadeModel(GL_SMOOTH);
    fv4(v, 1.0f, 1.0f, 1.0f, 1.0f);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, v);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    glColorMaterial(GL_FRONT, GL_EMISSION);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, v);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, v);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, v);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, v);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 1.0f);
    glMaterialfv(GL_FRONT_AND_BACK, GL_COLOR_INDEXES, v);
    glLightfv(GL_LIGHT1, GL_AMBIENT, v);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, v);
    glLightfv(GL_LIGHT1, GL_SPECULAR, v);
    glLightfv(GL_LIGHT1, GL_POSITION, v);
    glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, v);
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 1.0f);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 1.0f);
    glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 1.0f);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 1.0f);
    glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 1.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, v);
    glLightfv(GL_LIGHT7, GL_POSITION, v);
    glDisable(GL_LIGHTING);
    glDisable(GL_LIGHT1);
    glEnable(GL_LIGHT0);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 100.0f);
    log_error("glLightf(GL_SPOT_CUTOFF, 100)");
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 129.0f);
    log_error("glLightf(GL_SPOT_EXPONENT, 129)");
    glMaterialf(GL_FRONT, GL_SHININESS, -1.0f);
    log_error("glMaterialf(GL_SHININESS, -1)");
    glColorMaterial(GL_FRONT, GL_SHININESS);
    log_error("glColorMaterial(GL_FRONT, GL_SHININESS)");
    /* Mesa 22 buffers glMaterial outside glBegin/glEnd like a vertex
     * attribute and, unflushed, writes it over the popped materials. */
    flush_current();
    glPopAttrib();
    DUMP("after glPopAttrib", v_lighting);
    glDisable(GL_LIGHTING);
    glDisable(GL_LIGHT1);
    glEnable(GL_LIGHT0);
    glShadeModel(GL_SMOOTH);
}

static void point_line_polygon_state(void)
{
    static const GLfloat att[3] = {0.25f, 0.125f, 0.0625f};
    static const GLfloat att1[3] = {1.0f, 2.0f, 3.0f};
    GLubyte pat[128];
    int i;

    section("points (table 6.12), GL_POINT_BIT");
    DUMP("initial", v_point_initial);
    glPointSize(3.25f);
    glPointParameterf(GL_POINT_SIZE_MIN, 1.25f);
    glPointParameterf(GL_POINT_SIZE_MAX, 7.125f);
    glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 2.125f);
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, att);
    glEnable(GL_POINT_SMOOTH);
    DUMP("set", v_point);
    glPushAttrib(GL_POINT_BIT);
    glPointSize(9.0f);
    glPointParameteri(GL_POINT_SIZE_MIN, 0);
    glPointParameteri(GL_POINT_SIZE_MAX, 20);
    glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 0.0f);
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, att1);
    glDisable(GL_POINT_SMOOTH);
    glPointSize(0.0f);
    log_error("glPointSize(0)");
    glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, -1.0f);
    log_error("glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, -1)");
    DUMP("changed", v_point);
    glPopAttrib();
    DUMP("after glPopAttrib", v_point);
    glPointSize(1.0f);
    glDisable(GL_POINT_SMOOTH);

    section("lines (table 6.12), GL_LINE_BIT");
    DUMP("initial", v_line);
    glLineWidth(2.25f);
    glLineStipple(3, 0xa5c3);
    glEnable(GL_LINE_STIPPLE);
    glEnable(GL_LINE_SMOOTH);
    DUMP("set", v_line);
    glPushAttrib(GL_LINE_BIT);
    glLineWidth(5.0f);
    glLineStipple(300, 0x1234);
    DUMP("changed: glLineStipple(300, 0x1234) factor clamped", v_line);
    glLineStipple(-4, 0x4321);
    DUMP("changed: glLineStipple(-4, 0x4321) factor clamped", v_line);
    glLineWidth(-1.0f);
    log_error("glLineWidth(-1)");
    glDisable(GL_LINE_STIPPLE);
    glDisable(GL_LINE_SMOOTH);
    glPopAttrib();
    DUMP("after glPopAttrib", v_line);
    glLineWidth(1.0f);
    glLineStipple(1, 0xffff);
    glDisable(GL_LINE_STIPPLE);
    glDisable(GL_LINE_SMOOTH);

    section("polygons (table 6.12), GL_POLYGON_BIT");
    DUMP("initial", v_polygon);
    glCullFace(GL_FRONT);
    glFrontFace(GL_CW);
    glPolygonMode(GL_FRONT, GL_LINE);
    glPolygonMode(GL_BACK, GL_POINT);
    glPolygonOffset(1.25f, -2.375f);
    glEnable(GL_CULL_FACE);
    glEnable(GL_POLYGON_SMOOTH);
    glEnable(GL_POLYGON_OFFSET_POINT);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glEnable(GL_POLYGON_STIPPLE);
    DUMP("set", v_polygon);
    glPushAttrib(GL_POLYGON_BIT);
    glCullFace(GL_FRONT_AND_BACK);
    glFrontFace(GL_CCW);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glPolygonOffset(-3.0f, 4.0f);
    glDisable(GL_CULL_FACE);
    glDisable(GL_POLYGON_SMOOTH);
    glDisable(GL_POLYGON_OFFSET_POINT);
    glEnable(GL_POLYGON_OFFSET_LINE);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_POLYGON_STIPPLE);
    glPolygonMode(GL_FRONT, GL_FRONT);
    log_error("glPolygonMode(GL_FRONT, GL_FRONT)");
    DUMP("changed", v_polygon);
    glPopAttrib();
    DUMP("after glPopAttrib", v_polygon);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glPolygonOffset(0.0f, 0.0f);
    glDisable(GL_CULL_FACE);
    glDisable(GL_POLYGON_SMOOTH);
    glDisable(GL_POLYGON_OFFSET_POINT);
    glDisable(GL_POLYGON_OFFSET_LINE);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_POLYGON_STIPPLE);

    section("polygon stipple (table 6.12), GL_POLYGON_STIPPLE_BIT");
    log_stipple("initial");
    for (i = 0; i < 128; i++)
        pat[i] = (GLubyte)(i * 37 + 11);
    glPolygonStipple(pat);
    log_stipple("set");
    glPushAttrib(GL_POLYGON_STIPPLE_BIT);
    memset(pat, 0, sizeof pat);
    glPolygonStipple(pat);
    log_stipple("changed");
    glPopAttrib();
    log_stipple("after glPopAttrib");
    memset(pat, 0xff, sizeof pat);
    glPolygonStipple(pat);
}

static void multisample_state(void)
{
    section("multisampling (table 6.13), GL_MULTISAMPLE_BIT");
    DUMP("initial", v_multisample);
    glDisable(GL_MULTISAMPLE);
    glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    glEnable(GL_SAMPLE_ALPHA_TO_ONE);
    glEnable(GL_SAMPLE_COVERAGE);
    glSampleCoverage(0.375f, GL_TRUE);
    DUMP("set", v_multisample);
    glPushAttrib(GL_MULTISAMPLE_BIT);
    glEnable(GL_MULTISAMPLE);
    glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    glDisable(GL_SAMPLE_ALPHA_TO_ONE);
    glDisable(GL_SAMPLE_COVERAGE);
    glSampleCoverage(1.25f, GL_FALSE);
    DUMP("changed: glSampleCoverage(1.25) clamped", v_multisample);
    glSampleCoverage(-0.25f, GL_FALSE);
    DUMP("changed: glSampleCoverage(-0.25) clamped", v_multisample);
    glPopAttrib();
    DUMP("after glPopAttrib", v_multisample);
    glEnable(GL_MULTISAMPLE);
    glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    glDisable(GL_SAMPLE_ALPHA_TO_ONE);
    glDisable(GL_SAMPLE_COVERAGE);
    glSampleCoverage(1.0f, GL_FALSE);
}

/* Unit 0 has texture 12 with a 4 x 2 GL_RGBA image bound, unit 1 texture 15
 * without images. */
static void dump_levels(const char *title)
{
    GLint saved = 0;
    char buf[128];
    glGetIntegerv(GL_ACTIVE_TEXTURE, &saved);
    glActiveTexture(GL_TEXTURE0);
    snprintf(buf, sizeof buf, "%s, unit 0", title);
    DUMP(buf, v_texlevel_image);
    glActiveTexture(GL_TEXTURE1);
    snprintf(buf, sizeof buf, "%s, unit 1", title);
    DUMP(buf, v_texlevel_empty);
    glActiveTexture((GLenum)saved);
}

static void texture_state(void)
{
    static const GLubyte texels[4 * 2 * 4] = {0};
    GLfloat v[4];
    section("texturing (tables 6.14-6.17), GL_TEXTURE_BIT");
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    DUMP("initial", v_active_texture);
    DUMP_UNITS("initial", v_texture_unit);
    DUMP_UNITS("initial", v_texlevel_empty);

    /* unit 0 */
    glBindTexture(GL_TEXTURE_1D, 11);
    glBindTexture(GL_TEXTURE_2D, 12);
    glBindTexture(GL_TEXTURE_3D, 13);
    glBindTexture(GL_TEXTURE_CUBE_MAP, 14);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    fv4(v, 0.25f, 0.375f, 0.625f, 0.875f);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, v);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_MIRRORED_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_BORDER);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, 0.25f);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, -2.25f);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 5.125f);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 7);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, 1.25f);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_ALPHA);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_GEQUAL);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_TEXTURE_CUBE_MAP);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    fv4(v, 0.25f, 0.125f, 0.375f, 1.0f);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, v);
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, -1.125f);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_INTERPOLATE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_ADD_SIGNED);
    glTexEnvi(GL_TEXTURE_ENV, GL_SRC0_RGB, GL_CONSTANT);
    glTexEnvi(GL_TEXTURE_ENV, GL_SRC1_RGB, GL_PRIMARY_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, GL_SRC2_RGB, GL_TEXTURE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SRC0_ALPHA, GL_PREVIOUS);
    glTexEnvi(GL_TEXTURE_ENV, GL_SRC1_ALPHA, GL_TEXTURE1);
    glTexEnvi(GL_TEXTURE_ENV, GL_SRC2_ALPHA, GL_PRIMARY_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, GL_ONE_MINUS_SRC_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_SRC_ALPHA);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, GL_ONE_MINUS_SRC_ALPHA);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_ALPHA, GL_SRC_ALPHA);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 2.0f);
    glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 4.0f);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    fv4(v, 1.0f, 2.0f, 3.0f, 4.0f);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, v);
    fv4(v, 0.25f, -1.0f, 2.0f, 0.0f);
    glTexGenfv(GL_S, GL_EYE_PLANE, v);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
    log_error("glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP)");
    glPushMatrix(); /* eye planes are stored times the inverse modelview */
    glTranslatef(0.0f, 0.0f, 2.0f);
    fv4(v, 0.0f, 0.0f, 1.0f, 0.0f);
    glTexGenfv(GL_Q, GL_EYE_PLANE, v);
    glPopMatrix();
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_R);
    /* unit 1 */
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, 15);
    glBindTexture(GL_TEXTURE_3D, 13);
    glEnable(GL_TEXTURE_3D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BLEND);
    fv4(v, 0.75f, 0.625f, 0.0f, 0.125f);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, v);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    fv4(v, -1.0f, 0.0f, 0.25f, 2.0f);
    glTexGenfv(GL_T, GL_OBJECT_PLANE, v);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_Q);
    DUMP("set", v_active_texture);
    DUMP_UNITS("set", v_texture_unit);
    dump_levels("set");

    glPushAttrib(GL_TEXTURE_BIT);
    glActiveTexture(GL_TEXTURE0);
    fv4(v, 1.25f, -0.5f, 0.375f, 2.0f);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, v);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_R, GL_REPEAT);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, 1.25f);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, 0.0f);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 2.0f);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 3);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, 0.0f);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_INTENSITY);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_NONE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_FALSE);
    DUMP("changed: priority 1.25 clamped", v_active_texture);
    DUMP_UNITS("changed: priority 1.25 clamped", v_texture_unit);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_REPEAT);
    log_error("glTexParameteri(GL_TEXTURE_MIN_FILTER, GL_REPEAT)");
    glBindTexture(GL_TEXTURE_2D, 0);
    glBindTexture(GL_TEXTURE_1D, 0);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_TEXTURE_CUBE_MAP);
    glEnable(GL_TEXTURE_1D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DOT3_RGB);
    glTexEnvi(GL_TEXTURE_ENV, GL_SRC0_RGB, GL_TEXTURE);
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 1.0f);
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 3.0f);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, v);
    glTexGenfv(GL_S, GL_EYE_PLANE, v);
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_R);
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 3.0f);
    log_error("glTexEnvf(GL_RGB_SCALE, 3)");
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_3D, 0);
    glDisable(GL_TEXTURE_3D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
    glDisable(GL_TEXTURE_GEN_T);
    glActiveTexture(GL_TEXTURE0);
    glPopAttrib();
    DUMP("after glPopAttrib", v_active_texture);
    DUMP_UNITS("after glPopAttrib", v_texture_unit);
    dump_levels("after glPopAttrib");

    glActiveTexture(GL_TEXTURE1);
    glDisable(GL_TEXTURE_3D);
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_TEXTURE_GEN_Q);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glBindTexture(GL_TEXTURE_2D, 0);
    glBindTexture(GL_TEXTURE_3D, 0);
    glActiveTexture(GL_TEXTURE0);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_TEXTURE_CUBE_MAP);
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_R);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glBindTexture(GL_TEXTURE_1D, 0);
    glBindTexture(GL_TEXTURE_2D, 0);
    glBindTexture(GL_TEXTURE_3D, 0);
    glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
    log_error("error");
}

static void fragment_state(void)
{
    section("scissor (table 6.18), GL_SCISSOR_BIT");
    DUMP("initial", v_scissor);
    glScissor(3, 5, 11, 13);
    glEnable(GL_SCISSOR_TEST);
    DUMP("set", v_scissor);
    glPushAttrib(GL_SCISSOR_BIT);
    glScissor(0, 0, 1, 1);
    glDisable(GL_SCISSOR_TEST);
    glScissor(0, 0, 4, -1);
    log_error("glScissor with a negative height");
    glPopAttrib();
    DUMP("after glPopAttrib", v_scissor);
    glScissor(0, 0, 40, 30);
    glDisable(GL_SCISSOR_TEST);

    section("colour buffer (tables 6.18-6.19), GL_COLOR_BUFFER_BIT");
    DUMP("initial", v_color_buffer);
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GEQUAL, 0.25f);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    DUMP("glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA) sets RGB and alpha", v_color_buffer);
    glBlendFuncSeparate(GL_CONSTANT_ALPHA, GL_ONE_MINUS_DST_COLOR, GL_SRC_ALPHA_SATURATE, GL_DST_ALPHA);
    glBlendEquation(GL_FUNC_REVERSE_SUBTRACT);
    glBlendColor(0.25f, -0.5f, 1.5f, 0.625f);
    glDisable(GL_DITHER);
    glEnable(GL_INDEX_LOGIC_OP);
    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_XOR);
    glDrawBuffer(GL_NONE);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
    glIndexMask(0x5a);
    glClearColor(0.25f, -0.5f, 1.5f, 0.75f);
    glClearIndex(3.0f);
    DUMP("set: blend colour and clear colour clamped", v_color_buffer);
    DUMP("set", v_index_mask);
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glDisable(GL_ALPHA_TEST);
    glAlphaFunc(GL_NEVER, 1.25f);
    glDisable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glBlendEquation(GL_MAX);
    glBlendColor(1.0f, 1.0f, 1.0f, 1.0f);
    glEnable(GL_DITHER);
    glDisable(GL_INDEX_LOGIC_OP);
    glDisable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_NAND);
    glDrawBuffer(GL_FRONT_LEFT);
    glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE);
    glIndexMask(0x3);
    glClearColor(0.0f, 1.0f, 0.0f, 1.0f);
    glClearIndex(9.0f);
    DUMP("changed: alpha reference 1.25 clamped", v_color_buffer);
    glAlphaFunc(0x1234, 0.0f);
    log_error("glAlphaFunc(0x1234)");
    glBlendEquation(GL_ONE);
    log_error("glBlendEquation(GL_ONE)");
    glPopAttrib();
    DUMP("after glPopAttrib", v_color_buffer);
    DUMP("after glPopAttrib", v_index_mask);
    glDisable(GL_ALPHA_TEST);
    glAlphaFunc(GL_ALWAYS, 0.0f);
    glDisable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ZERO);
    glBlendEquation(GL_FUNC_ADD);
    glBlendColor(0.0f, 0.0f, 0.0f, 0.0f);
    glEnable(GL_DITHER);
    glDisable(GL_INDEX_LOGIC_OP);
    glDisable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_COPY);
    glDrawBuffer(GL_FRONT);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClearIndex(0.0f);

    section("depth buffer (tables 6.18-6.19), GL_DEPTH_BUFFER_BIT");
    DUMP("initial", v_depth);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GEQUAL);
    glDepthMask(GL_FALSE);
    glClearDepth(0.375);
    DUMP("set", v_depth);
    glPushAttrib(GL_DEPTH_BUFFER_BIT);
    glDisable(GL_DEPTH_TEST);
    glDepthFunc(GL_NEVER);
    glDepthMask(GL_TRUE);
    glClearDepth(1.5);
    DUMP("changed: glClearDepth(1.5) clamped", v_depth);
    glClearDepth(-0.25);
    DUMP("changed: glClearDepth(-0.25) clamped", v_depth);
    glDepthFunc(GL_ONE);
    log_error("glDepthFunc(GL_ONE)");
    glPopAttrib();
    DUMP("after glPopAttrib", v_depth);
    glDisable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glClearDepth(1.0);

    section("stencil (tables 6.18-6.19), GL_STENCIL_BUFFER_BIT");
    DUMP("initial", v_stencil_initial);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_NOTEQUAL, 5, 0x3c);
    glStencilOp(GL_INCR, GL_DECR_WRAP, GL_INVERT);
    glStencilMask(0x0f);
    glClearStencil(7);
    DUMP("set", v_stencil);
    glPushAttrib(GL_STENCIL_BUFFER_BIT);
    glDisable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, -3, 0x81);
    glStencilOp(GL_ZERO, GL_INCR_WRAP, GL_REPLACE);
    glStencilMask(0xf0);
    glClearStencil(1);
    DUMP("changed: reference -3 clamped", v_stencil);
    glStencilOp(GL_ZERO, GL_ZERO, GL_ONE);
    log_error("glStencilOp(..., GL_ONE)");
    glPopAttrib();
    DUMP("after glPopAttrib", v_stencil);
    glDisable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glStencilMask(0xff);
    glClearStencil(0);

    section("accumulation buffer (table 6.19), GL_ACCUM_BUFFER_BIT");
    DUMP("initial", v_accum);
    glClearAccum(0.25f, -0.5f, 1.5f, -2.0f);
    DUMP("set: clamped to [-1, 1]", v_accum);
    glPushAttrib(GL_ACCUM_BUFFER_BIT);
    glClearAccum(0.125f, 0.125f, 0.125f, 0.125f);
    glPopAttrib();
    DUMP("after glPopAttrib", v_accum);
    glClearAccum(0.0f, 0.0f, 0.0f, 0.0f);
}

static void pixel_state(void)
{
    static const GLfloat i_to_i[2] = {3.0f, 7.0f};
    static const GLfloat s_to_s[4] = {1.0f, 2.0f, 3.0f, 0.0f};
    static const GLfloat i_to_r[4] = {0.25f, 1.5f, -0.5f, 0.75f};
    static const GLfloat r_to_r[3] = {0.125f, 0.625f, 1.0f};
    static const GLfloat a_to_a[1] = {0.375f};
    section("pixel store (table 6.20), GL_CLIENT_PIXEL_STORE_BIT");
    DUMP("initial", v_pixel_store);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 3);
    glPixelStorei(GL_UNPACK_SKIP_IMAGES, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 5);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    glPixelStoref(GL_PACK_SWAP_BYTES, 1.0f);
    glPixelStorei(GL_PACK_LSB_FIRST, GL_TRUE);
    glPixelStorei(GL_PACK_IMAGE_HEIGHT, 7);
    glPixelStorei(GL_PACK_SKIP_IMAGES, 2);
    glPixelStoref(GL_PACK_ROW_LENGTH, 9.0f);
    glPixelStorei(GL_PACK_SKIP_ROWS, 3);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 8);
    DUMP("set", v_pixel_store);
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_PACK_IMAGE_HEIGHT, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 3);
    log_error("glPixelStorei(GL_PACK_ALIGNMENT, 3)");
    glPixelStorei(GL_UNPACK_SKIP_ROWS, -1);
    log_error("glPixelStorei(GL_UNPACK_SKIP_ROWS, -1)");
    glPopClientAttrib();
    DUMP("after glPopClientAttrib", v_pixel_store);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 0);
    glPixelStorei(GL_UNPACK_SKIP_IMAGES, 0);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_SWAP_BYTES, GL_FALSE);
    glPixelStorei(GL_PACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_PACK_IMAGE_HEIGHT, 0);
    glPixelStorei(GL_PACK_SKIP_IMAGES, 0);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);

    section("pixel transfer, zoom, read buffer (table 6.20), GL_PIXEL_MODE_BIT");
    DUMP("initial", v_pixel_mode);
    DUMP("initial", v_pixel_map_sizes);
    DUMP("initial", v_pixel_maps_initial);
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
    glPixelTransferf(GL_MAP_STENCIL, 1.0f);
    glPixelTransferi(GL_INDEX_SHIFT, -3);
    glPixelTransferf(GL_INDEX_OFFSET, 7.0f);
    glPixelTransferf(GL_RED_SCALE, 1.25f);
    glPixelTransferf(GL_GREEN_SCALE, -0.375f);
    glPixelTransferf(GL_BLUE_SCALE, 2.125f);
    glPixelTransferf(GL_ALPHA_SCALE, 0.25f);
    glPixelTransferf(GL_DEPTH_SCALE, 3.375f);
    glPixelTransferf(GL_RED_BIAS, -0.25f);
    glPixelTransferf(GL_GREEN_BIAS, 0.125f);
    glPixelTransferf(GL_BLUE_BIAS, 0.375f);
    glPixelTransferf(GL_ALPHA_BIAS, -1.125f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.0625f);
    glPixelZoom(2.25f, -1.125f);
    glReadBuffer(GL_FRONT_LEFT);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_I, 2, i_to_i);
    glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 4, s_to_s);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 4, i_to_r); /* colours clamped */
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 3, r_to_r);
    glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 1, a_to_a);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 3, i_to_r);
    log_error("glPixelMapfv(GL_PIXEL_MAP_I_TO_G) with size 3");
    DUMP("set", v_pixel_mode);
    DUMP("set", v_pixel_map_sizes);
    DUMP("set", v_pixel_maps);
    glPushAttrib(GL_PIXEL_MODE_BIT);
    glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
    glPixelTransferi(GL_MAP_STENCIL, GL_FALSE);
    glPixelTransferi(GL_INDEX_SHIFT, 2);
    glPixelTransferi(GL_INDEX_OFFSET, -1);
    glPixelTransferf(GL_RED_SCALE, 1.0f);
    glPixelTransferf(GL_GREEN_SCALE, 1.0f);
    glPixelTransferf(GL_BLUE_SCALE, 1.0f);
    glPixelTransferf(GL_ALPHA_SCALE, 1.0f);
    glPixelTransferf(GL_DEPTH_SCALE, 1.0f);
    glPixelTransferf(GL_RED_BIAS, 0.0f);
    glPixelTransferf(GL_GREEN_BIAS, 0.0f);
    glPixelTransferf(GL_BLUE_BIAS, 0.0f);
    glPixelTransferf(GL_ALPHA_BIAS, 0.0f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.0f);
    glPixelZoom(1.0f, 1.0f);
    glReadBuffer(GL_FRONT);
    glPopAttrib();
    DUMP("after glPopAttrib", v_pixel_mode);
    glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
    glPixelTransferi(GL_MAP_STENCIL, GL_FALSE);
    glPixelTransferi(GL_INDEX_SHIFT, 0);
    glPixelTransferi(GL_INDEX_OFFSET, 0);
    glPixelTransferf(GL_RED_SCALE, 1.0f);
    glPixelTransferf(GL_GREEN_SCALE, 1.0f);
    glPixelTransferf(GL_BLUE_SCALE, 1.0f);
    glPixelTransferf(GL_ALPHA_SCALE, 1.0f);
    glPixelTransferf(GL_DEPTH_SCALE, 1.0f);
    glPixelTransferf(GL_RED_BIAS, 0.0f);
    glPixelTransferf(GL_GREEN_BIAS, 0.0f);
    glPixelTransferf(GL_BLUE_BIAS, 0.0f);
    glPixelTransferf(GL_ALPHA_BIAS, 0.0f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.0f);
    glPixelZoom(1.0f, 1.0f);
    glReadBuffer(GL_FRONT);
}

static void eval_state(void)
{
    static const GLfloat p1[6] = {1.0f, 2.0f, 3.0f, -1.25f, 0.375f, 4.125f};
    static const GLfloat p2[12] = {0.0f, 0.125f, 1.0f, 1.125f, 2.0f, 2.125f,
                                   3.0f, 3.125f, 4.0f, 4.125f, -5.0f, -5.125f};
    static const GLfloat q1[6] = {9.0f, 8.0f, 7.0f, 6.0f, 5.0f, 4.0f};
    section("evaluators (table 6.25), GL_EVAL_BIT");
    DUMP("initial", v_eval);
    DUMP("initial", v_maps_initial);
    glMap1f(GL_MAP1_VERTEX_3, 0.25f, 2.25f, 3, 2, p1);
    /* u order 2 with stride 2, v order 3 with stride 4 */
    glMap2f(GL_MAP2_TEXTURE_COORD_2, 1.25f, 3.125f, 2, 2, -1.0f, 1.0f, 4, 3, p2);
    glMapGrid1f(5, 0.25f, 1.125f);
    glMapGrid2f(3, 0.125f, 1.0f, 4, -0.25f, 2.375f);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_MAP1_VERTEX_3);
    glEnable(GL_MAP2_TEXTURE_COORD_2);
    DUMP("set", v_eval);
    DUMP("set", v_maps);
    glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 0, p1);
    log_error("glMap1f with order 0");
    glMap1f(GL_MAP1_VERTEX_3, 1.0f, 1.0f, 3, 2, p1);
    log_error("glMap1f with u1 = u2");
    glPushAttrib(GL_EVAL_BIT);
    glMapGrid1f(1, 0.0f, 1.0f);
    glMapGrid2f(1, 0.0f, 1.0f, 1, 0.0f, 1.0f);
    glDisable(GL_AUTO_NORMAL);
    glDisable(GL_MAP1_VERTEX_3);
    glDisable(GL_MAP2_TEXTURE_COORD_2);
    glMap1f(GL_MAP1_VERTEX_3, -1.0f, 1.0f, 3, 2, q1); /* maps are not in the group */
    glMapGrid1f(0, 0.0f, 1.0f);
    log_error("glMapGrid1f with 0 segments");
    glPopAttrib();
    DUMP("after glPopAttrib: the map keeps its new points", v_eval);
    DUMP("after glPopAttrib: the map keeps its new points", v_maps);
    glMapGrid1f(1, 0.0f, 1.0f);
    glMapGrid2f(1, 0.0f, 1.0f, 1, 0.0f, 1.0f);
    glDisable(GL_AUTO_NORMAL);
    glDisable(GL_MAP1_VERTEX_3);
    glDisable(GL_MAP2_TEXTURE_COORD_2);
}

static void hint_list_misc_state(void)
{
    static GLuint sel[64];
    static GLfloat fb[32];
    section("hints (table 6.26), GL_HINT_BIT");
    DUMP("initial", v_hints);
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
    glHint(GL_POINT_SMOOTH_HINT, GL_FASTEST);
    glHint(GL_LINE_SMOOTH_HINT, GL_NICEST);
    glHint(GL_POLYGON_SMOOTH_HINT, GL_FASTEST);
    glHint(GL_FOG_HINT, GL_NICEST);
    glHint(GL_GENERATE_MIPMAP_HINT, GL_FASTEST);
    glHint(GL_TEXTURE_COMPRESSION_HINT, GL_NICEST);
    DUMP("set", v_hints);
    glPushAttrib(GL_HINT_BIT);
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_DONT_CARE);
    glHint(GL_POINT_SMOOTH_HINT, GL_NICEST);
    glHint(GL_LINE_SMOOTH_HINT, GL_DONT_CARE);
    glHint(GL_POLYGON_SMOOTH_HINT, GL_NICEST);
    glHint(GL_FOG_HINT, GL_FASTEST);
    /* GL_GENERATE_MIPMAP_HINT is left alone: Mesa 22 does not restore it */
    glHint(GL_TEXTURE_COMPRESSION_HINT, GL_DONT_CARE);
    glHint(GL_FOG_HINT, 0x1234);
    log_error("glHint(GL_FOG_HINT, 0x1234)");
    glPopAttrib();
    DUMP("after glPopAttrib", v_hints);

    section("display lists (table 6.30), GL_LIST_BIT");
    DUMP("initial", v_lists);
    glListBase(7);
    glNewList(5, GL_COMPILE);
    DUMP("inside glNewList(5, GL_COMPILE)", v_lists);
    glEndList();
    glNewList(6, GL_COMPILE_AND_EXECUTE);
    DUMP("inside glNewList(6, GL_COMPILE_AND_EXECUTE)", v_lists);
    glEndList();
    DUMP("set", v_lists);
    glPushAttrib(GL_LIST_BIT);
    glListBase(99);
    glPopAttrib();
    DUMP("after glPopAttrib", v_lists);
    glListBase(0);
    glDeleteLists(5, 2);

    section("miscellaneous (table 6.30)");
    DUMP("initial", v_misc);
    log_pointer("GL_SELECTION_BUFFER_POINTER", GL_SELECTION_BUFFER_POINTER, NULL);
    log_pointer("GL_FEEDBACK_BUFFER_POINTER", GL_FEEDBACK_BUFFER_POINTER, NULL);
    glSelectBuffer(64, sel);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(3);
    glPushName(4);
    glPushAttrib(GL_LIST_BIT);
    glPushAttrib(GL_HINT_BIT);
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    DUMP("selection mode, two names, two attribute pushes, a client push", v_misc);
    log_pointer("GL_SELECTION_BUFFER_POINTER", GL_SELECTION_BUFFER_POINTER, sel);
    glPopClientAttrib();
    glPopAttrib();
    glPopAttrib();
    log_printf("glRenderMode(GL_RENDER) hits: %d\n", glRenderMode(GL_RENDER));
    glFeedbackBuffer(32, GL_3D_COLOR, fb);
    glRenderMode(GL_FEEDBACK);
    DUMP("feedback mode", v_misc_no_names);
    log_pointer("GL_FEEDBACK_BUFFER_POINTER", GL_FEEDBACK_BUFFER_POINTER, fb);
    log_printf("glRenderMode(GL_RENDER) values: %d\n", glRenderMode(GL_RENDER));
    DUMP("render mode again", v_misc_no_names);
}

static void enable_state(void)
{
    section("capabilities: glEnable, GL_ENABLE_BIT; client arrays, GL_CLIENT_VERTEX_ARRAY_BIT");
    set_enables(v_enables, COUNT(v_enables), 1, 0);
    set_enables(v_client_enables, COUNT(v_client_enables), 1, 1);
    DUMP("all enabled", v_enables);
    DUMP("all enabled", v_client_enables);
    glPushAttrib(GL_ENABLE_BIT);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    set_enables(v_enables, COUNT(v_enables), 0, 0);
    set_enables(v_client_enables, COUNT(v_client_enables), 0, 1);
    /* Mesa 22 does not restore GL_LIGHTi and GL_COLOR_SUM from
     * GL_ENABLE_BIT: they stay enabled */
    set_enables(v_lights_color_sum, COUNT(v_lights_color_sum), 1, 0);
    DUMP("all disabled but the lights and GL_COLOR_SUM", v_enables);
    DUMP("all disabled", v_client_enables);
    glEnable(0x1234);
    log_error("glEnable(0x1234)");
    glPopClientAttrib();
    glPopAttrib();
    DUMP("after the pops", v_enables);
    DUMP("after the pops", v_client_enables);
    set_enables(v_enables, COUNT(v_enables), 0, 0);
    set_enables(v_client_enables, COUNT(v_client_enables), 0, 1);
    glIsEnabled(0x1234);
    log_error("glIsEnabled(0x1234)");
}

int main(int argc, char **argv)
{
    test_init(argc, argv, 40, 30);
    section("capabilities (tables 6.5-6.26): initial");
    DUMP("initial", v_enables);
    DUMP("initial", v_client_enables);
    current_state();
    array_state();
    viewport_state();
    fog_state();
    lighting_state();
    point_line_polygon_state();
    multisample_state();
    texture_state();
    fragment_state();
    pixel_state();
    eval_state();
    hint_list_misc_state();
    transform_state();
    enable_state();
    log_error("error at the end");
    return test_finish();
}
