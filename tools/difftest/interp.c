/*
 * interp.c: runs one "scene" (a text list of GL calls) in an OSMesa context
 * and writes the RGBA framebuffer (glReadPixels, rows bottom to top) raw to
 * a file. Compiled once against swgl and once against Mesa, so the random
 * scenes of gen.py need no per-scene compilation.
 *
 *   ./interp SCENE.txt OUT.rgba        (stdout: "error <code>" lines)
 *
 * Scene format: first line "size W H"; then one call per line:
 *   NAME ARG ARG ...   args are numbers or GL_* / GLU_* enum names
 *                      (a|b for bitmasks). '#' starts a comment line.
 * Supported NAMEs are the entries of the table below; gen.py / to_c.py
 * know the same set. "geterror" logs glGetError(); "get NAME ENUM N" logs
 * N floats of glGetFloatv; "geti ENUM N" glGetIntegerv; "getb ENUM N"
 * glGetBooleanv; "isenabled ENUM".
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct en { const char *name; unsigned v; };
static const struct en enums[] = {
#define E(x) { #x, x }
    E(GL_POINTS), E(GL_LINES), E(GL_LINE_LOOP), E(GL_LINE_STRIP), E(GL_TRIANGLES),
    E(GL_TRIANGLE_STRIP), E(GL_TRIANGLE_FAN), E(GL_QUADS), E(GL_QUAD_STRIP), E(GL_POLYGON),
    E(GL_MODELVIEW), E(GL_PROJECTION), E(GL_TEXTURE),
    E(GL_DEPTH_TEST), E(GL_CULL_FACE), E(GL_SCISSOR_TEST), E(GL_CLIP_PLANE0), E(GL_CLIP_PLANE1),
    E(GL_CLIP_PLANE2), E(GL_CLIP_PLANE3), E(GL_CLIP_PLANE4), E(GL_CLIP_PLANE5),
    E(GL_NORMALIZE), E(GL_DITHER),
    E(GL_FLAT), E(GL_SMOOTH), E(GL_FRONT), E(GL_BACK), E(GL_FRONT_AND_BACK),
    E(GL_POINT), E(GL_LINE), E(GL_FILL), E(GL_CW), E(GL_CCW),
    E(GL_NEVER), E(GL_LESS), E(GL_EQUAL), E(GL_LEQUAL), E(GL_GREATER), E(GL_NOTEQUAL),
    E(GL_GEQUAL), E(GL_ALWAYS),
    E(GL_COLOR_BUFFER_BIT), E(GL_DEPTH_BUFFER_BIT), E(GL_STENCIL_BUFFER_BIT),
    E(GL_ACCUM_BUFFER_BIT),
    E(GL_TRUE), E(GL_FALSE),
    E(GL_VIEWPORT), E(GL_DEPTH_RANGE), E(GL_SCISSOR_BOX), E(GL_COLOR_CLEAR_VALUE),
    E(GL_DEPTH_CLEAR_VALUE), E(GL_COLOR_WRITEMASK), E(GL_DEPTH_WRITEMASK), E(GL_DEPTH_FUNC),
    E(GL_CURRENT_COLOR), E(GL_CURRENT_NORMAL), E(GL_CURRENT_TEXTURE_COORDS),
    E(GL_POINT_SIZE), E(GL_LINE_WIDTH), E(GL_POINT_SIZE_RANGE), E(GL_LINE_WIDTH_RANGE),
    E(GL_POINT_SIZE_GRANULARITY), E(GL_LINE_WIDTH_GRANULARITY),
    E(GL_POLYGON_MODE), E(GL_CULL_FACE_MODE), E(GL_FRONT_FACE), E(GL_SHADE_MODEL),
    E(GL_MATRIX_MODE), E(GL_MODELVIEW_MATRIX), E(GL_PROJECTION_MATRIX), E(GL_TEXTURE_MATRIX),
    E(GL_MODELVIEW_STACK_DEPTH), E(GL_PROJECTION_STACK_DEPTH), E(GL_TEXTURE_STACK_DEPTH),
    E(GL_MAX_MODELVIEW_STACK_DEPTH), E(GL_MAX_PROJECTION_STACK_DEPTH),
    E(GL_MAX_TEXTURE_STACK_DEPTH), E(GL_MAX_CLIP_PLANES), E(GL_MAX_VIEWPORT_DIMS),
    E(GL_EDGE_FLAG), E(GL_CURRENT_RASTER_POSITION), E(GL_DEPTH_BITS), E(GL_RED_BITS),
    E(GL_ALPHA_BITS), E(GL_STENCIL_BITS), E(GL_RGBA_MODE), E(GL_DOUBLEBUFFER),
    E(GL_SUBPIXEL_BITS), E(GL_RENDER_MODE),
    E(GL_UNSIGNED_BYTE), E(GL_FLOAT), E(GL_RGBA), E(GL_RGB), E(GL_DEPTH_COMPONENT),
    E(GL_LIGHTING), E(GL_TEXTURE_2D), E(GL_BLEND), E(GL_ALPHA_TEST),
    E(GL_INVALID_ENUM), E(GL_NO_ERROR),
    E(GLU_FILL), E(GLU_LINE), E(GLU_POINT), E(GLU_SILHOUETTE), E(GLU_FLAT), E(GLU_SMOOTH),
    E(GLU_NONE), E(GLU_OUTSIDE), E(GLU_INSIDE),
#undef E
    { 0, 0 }
};

static double parse_arg(const char *t)
{
    if ((t[0] == 'G' && t[1] == 'L') ) {
        double acc = 0;
        char buf[256];
        char *save = NULL, *p;
        strncpy(buf, t, sizeof buf - 1);
        buf[sizeof buf - 1] = 0;
        for (p = strtok_r(buf, "|", &save); p; p = strtok_r(NULL, "|", &save)) {
            int i, found = 0;
            for (i = 0; enums[i].name; i++)
                if (!strcmp(enums[i].name, p)) {
                    acc = (double)((unsigned)acc | enums[i].v);
                    found = 1;
                    break;
                }
            if (!found) {
                if (p[0] == 'G' && p[1] == 'L' && p[2] == '_' && p[3] == '0' && p[4] == 'x')
                    acc = (double)((unsigned)acc | (unsigned)strtoul(p + 3, NULL, 16));
                else {
                    fprintf(stderr, "unknown enum %s\n", p);
                    exit(3);
                }
            }
        }
        return acc;
    }
    return strtod(t, NULL);
}

static void dump_get(const char *kind, const char *ename, GLenum e, int n)
{
    GLfloat f[32];
    GLint iv[32];
    GLboolean b[32];
    int i;
    if (n > 32) n = 32;
    for (i = 0; i < 32; i++) { f[i] = -12345.0f; iv[i] = -12345; b[i] = 77; }
    printf("%s %s:", kind, ename);
    if (!strcmp(kind, "get")) {
        glGetFloatv(e, f);
        for (i = 0; i < n; i++) printf(" %.6g", f[i]);
    } else if (!strcmp(kind, "geti")) {
        glGetIntegerv(e, iv);
        for (i = 0; i < n; i++) printf(" %d", iv[i]);
    } else if (!strcmp(kind, "getb")) {
        glGetBooleanv(e, b);
        for (i = 0; i < n; i++) printf(" %d", b[i]);
    } else if (!strcmp(kind, "getd")) {
        GLdouble d[32];
        for (i = 0; i < 32; i++) d[i] = -12345.0;
        glGetDoublev(e, d);
        for (i = 0; i < n; i++) printf(" %.9g", d[i]);
    }
    printf("\n");
}

int main(int argc, char **argv)
{
    FILE *f;
    char line[4096];
    int w = 64, h = 64, lineno = 0;
    OSMesaContext ctx = NULL;
    unsigned char *buf = NULL, *px;
    GLUquadric *q = NULL;
    if (argc < 3) {
        fprintf(stderr, "usage: interp SCENE OUT.rgba\n");
        return 2;
    }
    f = fopen(argv[1], "r");
    if (!f) return 2;
    while (fgets(line, sizeof line, f)) {
        char *tok[40];
        double a[40];
        int n = 0, i;
        char *save = NULL, *p;
        lineno++;
        if (line[0] == '#' || line[0] == '\n') continue;
        for (p = strtok_r(line, " \t\r\n", &save); p && n < 40; p = strtok_r(NULL, " \t\r\n", &save))
            tok[n++] = p;
        if (n == 0) continue;
        for (i = 1; i < n; i++) a[i] = (tok[i][0] == 'G' || (tok[i][0] >= '0' && tok[i][0] <= '9') || tok[i][0] == '-' || tok[i][0] == '.' || tok[i][0] == '+') ? parse_arg(tok[i]) : 0;
        const char *c = tok[0];
#define IS(s) (!strcmp(c, s))
        if (IS("size")) {
            w = (int)a[1]; h = (int)a[2];
            ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
            if (!ctx) { fprintf(stderr, "no ctx\n"); return 2; }
            buf = malloc((size_t)w * h * 4);
            memset(buf, 0x5a, (size_t)w * h * 4);
            if (!OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, w, h)) return 2;
            glViewport(0, 0, w, h);
            q = gluNewQuadric();
        }
        else if (IS("glBegin")) glBegin((GLenum)a[1]);
        else if (IS("glEnd")) glEnd();
        else if (IS("glVertex2f")) glVertex2f(a[1], a[2]);
        else if (IS("glVertex3f")) glVertex3f(a[1], a[2], a[3]);
        else if (IS("glVertex4f")) glVertex4f(a[1], a[2], a[3], a[4]);
        else if (IS("glVertex3d")) glVertex3d(a[1], a[2], a[3]);
        else if (IS("glColor3f")) glColor3f(a[1], a[2], a[3]);
        else if (IS("glColor4f")) glColor4f(a[1], a[2], a[3], a[4]);
        else if (IS("glColor3ub")) glColor3ub((GLubyte)a[1], (GLubyte)a[2], (GLubyte)a[3]);
        else if (IS("glNormal3f")) glNormal3f(a[1], a[2], a[3]);
        else if (IS("glTexCoord2f")) glTexCoord2f(a[1], a[2]);
        else if (IS("glEdgeFlag")) glEdgeFlag((GLboolean)a[1]);
        else if (IS("glRectf")) glRectf(a[1], a[2], a[3], a[4]);
        else if (IS("glRecti")) glRecti((GLint)a[1], (GLint)a[2], (GLint)a[3], (GLint)a[4]);
        else if (IS("glMatrixMode")) glMatrixMode((GLenum)a[1]);
        else if (IS("glLoadIdentity")) glLoadIdentity();
        else if (IS("glPushMatrix")) glPushMatrix();
        else if (IS("glPopMatrix")) glPopMatrix();
        else if (IS("glTranslatef")) glTranslatef(a[1], a[2], a[3]);
        else if (IS("glRotatef")) glRotatef(a[1], a[2], a[3], a[4]);
        else if (IS("glScalef")) glScalef(a[1], a[2], a[3]);
        else if (IS("glFrustum")) glFrustum(a[1], a[2], a[3], a[4], a[5], a[6]);
        else if (IS("glOrtho")) glOrtho(a[1], a[2], a[3], a[4], a[5], a[6]);
        else if (IS("glLoadMatrixf") || IS("glMultMatrixf")) {
            GLfloat m[16];
            for (i = 0; i < 16; i++) m[i] = (GLfloat)a[i + 1];
            if (IS("glLoadMatrixf")) glLoadMatrixf(m); else glMultMatrixf(m);
        }
        else if (IS("glViewport")) glViewport((GLint)a[1], (GLint)a[2], (GLsizei)a[3], (GLsizei)a[4]);
        else if (IS("glDepthRange")) glDepthRange(a[1], a[2]);
        else if (IS("glClipPlane")) { GLdouble eq[4] = { a[2], a[3], a[4], a[5] }; glClipPlane((GLenum)a[1], eq); }
        else if (IS("glEnable")) glEnable((GLenum)a[1]);
        else if (IS("glDisable")) glDisable((GLenum)a[1]);
        else if (IS("glPointSize")) glPointSize(a[1]);
        else if (IS("glLineWidth")) glLineWidth(a[1]);
        else if (IS("glShadeModel")) glShadeModel((GLenum)a[1]);
        else if (IS("glPolygonMode")) glPolygonMode((GLenum)a[1], (GLenum)a[2]);
        else if (IS("glCullFace")) glCullFace((GLenum)a[1]);
        else if (IS("glFrontFace")) glFrontFace((GLenum)a[1]);
        else if (IS("glDepthFunc")) glDepthFunc((GLenum)a[1]);
        else if (IS("glDepthMask")) glDepthMask((GLboolean)a[1]);
        else if (IS("glClearDepth")) glClearDepth(a[1]);
        else if (IS("glClear")) glClear((GLbitfield)a[1]);
        else if (IS("glClearColor")) glClearColor(a[1], a[2], a[3], a[4]);
        else if (IS("glColorMask")) glColorMask((GLboolean)a[1], (GLboolean)a[2], (GLboolean)a[3], (GLboolean)a[4]);
        else if (IS("glScissor")) glScissor((GLint)a[1], (GLint)a[2], (GLsizei)a[3], (GLsizei)a[4]);
        else if (IS("glFlush")) glFlush();
        else if (IS("glFinish")) glFinish();
        else if (IS("gluPerspective")) gluPerspective(a[1], a[2], a[3], a[4]);
        else if (IS("gluLookAt")) gluLookAt(a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8], a[9]);
        else if (IS("gluOrtho2D")) gluOrtho2D(a[1], a[2], a[3], a[4]);
        else if (IS("gluQuadricDrawStyle")) gluQuadricDrawStyle(q, (GLenum)a[1]);
        else if (IS("gluQuadricNormals")) gluQuadricNormals(q, (GLenum)a[1]);
        else if (IS("gluQuadricOrientation")) gluQuadricOrientation(q, (GLenum)a[1]);
        else if (IS("gluSphere")) gluSphere(q, a[1], (GLint)a[2], (GLint)a[3]);
        else if (IS("gluCylinder")) gluCylinder(q, a[1], a[2], a[3], (GLint)a[4], (GLint)a[5]);
        else if (IS("gluDisk")) gluDisk(q, a[1], a[2], (GLint)a[3], (GLint)a[4]);
        else if (IS("gluPartialDisk")) gluPartialDisk(q, a[1], a[2], (GLint)a[3], (GLint)a[4], a[5], a[6]);
        else if (IS("geterror")) printf("error %d: 0x%04x\n", lineno, glGetError());
        else if (IS("get") || IS("geti") || IS("getb") || IS("getd")) dump_get(c, tok[1], (GLenum)a[1], (int)a[2]);
        else if (IS("isenabled")) printf("isenabled %s: %d\n", tok[1], glIsEnabled((GLenum)a[1]));
        else if (IS("readpixel")) {
            /* one pixel mid-scene: the implementation must flush pending drawing */
            unsigned char p4[4] = { 1, 2, 3, 4 };
            glReadPixels((GLint)a[1], (GLint)a[2], 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p4);
            printf("readpixel %d %d: %d %d %d %d\n", (int)a[1], (int)a[2], p4[0], p4[1], p4[2], p4[3]);
        }
        else if (IS("checkbuf")) {
            /* after glFinish the OSMesa buffer must hold what glReadPixels returns */
            unsigned char *rb = malloc((size_t)w * h * 4);
            size_t k, nd = 0;
            glFinish();
            glPixelStorei(GL_PACK_ALIGNMENT, 1);
            glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rb);
            for (k = 0; k < (size_t)w * h * 4; k++) nd += rb[k] != buf[k];
            printf("checkbuf: %lu bytes differ\n", (unsigned long)nd);
            free(rb);
        }
        else { fprintf(stderr, "line %d: unknown call %s\n", lineno, c); return 3; }
#undef IS
    }
    fclose(f);
    if (!ctx) return 2;
    glFinish();
    px = malloc((size_t)w * h * 4);
    memset(px, 0, (size_t)w * h * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px);
    printf("final error: 0x%04x\n", glGetError());
    {
        FILE *o = fopen(argv[2], "wb");
        GLfloat *dz = malloc((size_t)w * h * sizeof *dz);
        if (!o || !dz) return 2;
        fprintf(o, "%d %d\n", w, h);
        fwrite(px, 4, (size_t)w * h, o);
        /* then the depth buffer as floats (glReadPixels DEPTH_COMPONENT) */
        memset(dz, 0, (size_t)w * h * sizeof *dz);
        glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, dz);
        fwrite(dz, sizeof *dz, (size_t)w * h, o);
        printf("depth readback error: 0x%04x\n", glGetError());
        fclose(o);
        free(dz);
    }
    gluDeleteQuadric(q);
    OSMesaDestroyContext(ctx);
    free(px);
    free(buf);
    return 0;
}
