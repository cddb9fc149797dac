/* glReadPixels with every format and type of GL 1.5 (colour, luminance,
 * depth, stencil, packed types), the pack modes (alignment, row length,
 * skips, swap bytes), regions partly outside the window, the errors, and
 * the OSMesa buffer after MakeCurrent, Y_UP and a scissored clear; logged
 * as text and compared with Mesa's log. (Grew out of the differential tester,
 * with the triangle's vertices moved off pixel-centre ties.) */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static unsigned char mem[65536];

static void dump_bytes(const char *label, const unsigned char *p, int n)
{
    int i;
    printf("%s:", label);
    for (i = 0; i < n; i++) printf(" %d", p[i]);
    printf("  err 0x%04x\n", glGetError());
}

static void scene(int w, int h)
{
    glClearColor(0.1f, 0.2f, 0.3f, 0.4f);
    glClearDepth(0.75);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0, w, 0, h);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glBegin(GL_TRIANGLES);
    glColor4f(1, 0.5f, 0.25f, 0.6f);
    glVertex3f(0, 0, 0.5f);
    glColor4f(0, 1, 0, 1);
    glVertex3f((float)w + 0.37f, 0.11f, -0.5f);
    glColor4f(0.2f, 0.4f, 1, 0.2f);
    glVertex3f(0.13f, (float)h + 0.29f, 0);
    glEnd();
    glDisable(GL_DEPTH_TEST);
}

int main(int argc, char **argv)
{
    const int w = 7, h = 5;
    unsigned char *buf = malloc(64 * 64 * 4), *buf2 = malloc(64 * 64 * 4);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    GLint v[4];
    int i;
    char path[4096];
    snprintf(path, sizeof path, "%s/log.txt", argc > 1 ? argv[1] : ".");
    if (!freopen(path, "w", stdout)) return 3;
    if (!ctx || !buf || !buf2 || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, w, h)) return 2;
    scene(w, h);
    glFinish();

    memset(mem, 0xee, sizeof mem);
    glReadPixels(0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, mem);
    dump_bytes("RGBA ubyte 2x2", mem, 20);
    memset(mem, 0xee, sizeof mem);
    glReadPixels(0, 0, 3, 2, GL_RGB, GL_UNSIGNED_BYTE, mem);
    dump_bytes("RGB ubyte 3x2 align4", mem, 24);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    memset(mem, 0xee, sizeof mem);
    glReadPixels(0, 0, 3, 2, GL_RGB, GL_UNSIGNED_BYTE, mem);
    dump_bytes("RGB ubyte 3x2 align1", mem, 24);
    glPixelStorei(GL_PACK_ALIGNMENT, 8);
    memset(mem, 0xee, sizeof mem);
    glReadPixels(1, 1, 3, 2, GL_RGB, GL_UNSIGNED_BYTE, mem);
    dump_bytes("RGB ubyte 3x2 at 1,1 align8", mem, 28);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    {
        static const GLenum fmts[] = { GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_BGRA, GL_BGR };
        static const char *names[] = { "RED", "GREEN", "BLUE", "ALPHA", "LUMINANCE", "LUMINANCE_ALPHA", "BGRA", "BGR" };
        char label[64];
        for (i = 0; i < 8; i++) {
            memset(mem, 0xee, sizeof mem);
            glReadPixels(2, 1, 2, 1, fmts[i], GL_UNSIGNED_BYTE, mem);
            snprintf(label, sizeof label, "%s ubyte 2x1 at 2,1", names[i]);
            dump_bytes(label, mem, 10);
        }
    }
    {
        GLfloat f[16];
        GLushort us[8];
        GLuint ui[4];
        GLshort s[8];
        GLbyte b[8];
        for (i = 0; i < 16; i++) f[i] = -7;
        glReadPixels(1, 0, 1, 1, GL_RGBA, GL_FLOAT, f);
        printf("RGBA float at 1,0: %.4f %.4f %.4f %.4f  err 0x%04x\n", f[0], f[1], f[2], f[3], glGetError());
        memset(us, 0xee, sizeof us);
        glReadPixels(1, 0, 1, 1, GL_RGBA, GL_UNSIGNED_SHORT, us);
        printf("RGBA ushort at 1,0: %u %u %u %u  err 0x%04x\n", us[0], us[1], us[2], us[3], glGetError());
        memset(s, 0xee, sizeof s);
        glReadPixels(1, 0, 1, 1, GL_RGBA, GL_SHORT, s);
        printf("RGBA short at 1,0: %d %d %d %d  err 0x%04x\n", s[0], s[1], s[2], s[3], glGetError());
        memset(b, 0xee, sizeof b);
        glReadPixels(1, 0, 1, 1, GL_RGBA, GL_BYTE, b);
        printf("RGBA byte at 1,0: %d %d %d %d  err 0x%04x\n", b[0], b[1], b[2], b[3], glGetError());
        memset(ui, 0xee, sizeof ui);
        glReadPixels(1, 0, 1, 1, GL_RGBA, GL_UNSIGNED_INT, ui);
        printf("RGBA uint at 1,0: %u %u %u %u  err 0x%04x\n", ui[0], ui[1], ui[2], ui[3], glGetError());
        for (i = 0; i < 16; i++) f[i] = -7;
        glReadPixels(0, 0, 4, 1, GL_DEPTH_COMPONENT, GL_FLOAT, f);
        printf("DEPTH float row0: %.6f %.6f %.6f %.6f  err 0x%04x\n", f[0], f[1], f[2], f[3], glGetError());
        glReadPixels(6, 4, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, f);
        printf("DEPTH float cleared 6,4: %.6f  err 0x%04x\n", f[0], glGetError());
        memset(ui, 0xee, sizeof ui);
        glReadPixels(0, 0, 2, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, ui);
        printf("DEPTH uint: %u %u  err 0x%04x\n", ui[0], ui[1], glGetError());
        memset(us, 0xee, sizeof us);
        glReadPixels(0, 0, 2, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, us);
        printf("DEPTH ushort: %u %u  err 0x%04x\n", us[0], us[1], glGetError());
        memset(ui, 0xee, sizeof ui);
        glReadPixels(6, 4, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, ui);
        printf("DEPTH uint cleared: %u  err 0x%04x\n", ui[0], glGetError());
        memset(ui, 0xee, sizeof ui);
        glReadPixels(6, 4, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_INT, ui);
        printf("STENCIL uint: %u  err 0x%04x\n", ui[0], glGetError());
    }
    /* pack state */
    glPixelStorei(GL_PACK_ROW_LENGTH, 5);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 1);
    glPixelStorei(GL_PACK_SKIP_ROWS, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    memset(mem, 0xee, sizeof mem);
    glReadPixels(0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, mem);
    dump_bytes("RGBA row_length 5 skip 1,1", mem, 64);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_SWAP_BYTES, 1);
    {
        GLushort us[4];
        glReadPixels(1, 0, 1, 1, GL_RGBA, GL_UNSIGNED_SHORT, us);
        printf("RGBA ushort swap bytes: %u %u %u %u  err 0x%04x\n", us[0], us[1], us[2], us[3], glGetError());
    }
    glPixelStorei(GL_PACK_SWAP_BYTES, 0);
    glPixelStorei(GL_PACK_LSB_FIRST, 0);
    /* partly outside the window: only the inside part is defined; log it */
    memset(mem, 0xee, sizeof mem);
    glReadPixels(5, 3, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, mem);
    printf("partly outside 5,3 4x4: inside (5,3) %d %d %d %d, (6,4) %d %d %d %d; outside (7,3) %d %d %d %d  err 0x%04x\n",
           mem[0], mem[1], mem[2], mem[3], mem[(1 * 4 + 1) * 4], mem[(1 * 4 + 1) * 4 + 1], mem[(1 * 4 + 1) * 4 + 2],
           mem[(1 * 4 + 1) * 4 + 3], mem[8], mem[9], mem[10], mem[11], glGetError());
    memset(mem, 0xee, sizeof mem);
    glReadPixels(-2, -1, 3, 2, GL_RGBA, GL_UNSIGNED_BYTE, mem);
    printf("negative origin -2,-1 3x2: (0,0) = %d %d %d %d  err 0x%04x\n",
           mem[(1 * 3 + 2) * 4], mem[(1 * 3 + 2) * 4 + 1], mem[(1 * 3 + 2) * 4 + 2], mem[(1 * 3 + 2) * 4 + 3], glGetError());
    /* errors */
    glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, mem);
    printf("negative width: err 0x%04x\n", glGetError());
    glReadPixels(0, 0, 1, 1, 0x1234, GL_UNSIGNED_BYTE, mem);
    printf("bad format: err 0x%04x\n", glGetError());
    glReadPixels(0, 0, 1, 1, GL_RGBA, 0x1234, mem);
    printf("bad type: err 0x%04x\n", glGetError());
    glReadPixels(0, 0, 1, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, mem);
    printf("COLOR_INDEX in RGBA mode: err 0x%04x\n", glGetError());
    glReadPixels(0, 0, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    printf("zero size NULL: err 0x%04x\n", glGetError());
    glPixelStorei(GL_PACK_ALIGNMENT, 3);
    printf("pack alignment 3: err 0x%04x\n", glGetError());
    glGetIntegerv(GL_PACK_ALIGNMENT, v);
    printf("pack alignment now %d\n", v[0]);
    glPixelStorei(GL_PACK_ROW_LENGTH, -1);
    printf("row length -1: err 0x%04x\n", glGetError());
    glBegin(GL_POINTS);
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, mem);
    glEnd();
    printf("inside Begin/End: err 0x%04x\n", glGetError());
    /* OSMesa buffer vs glReadPixels, y up */
    printf("OSMesa buffer (0,0) %d %d %d %d, (6,4) %d %d %d %d\n", buf[0], buf[1], buf[2], buf[3],
           buf[(4 * w + 6) * 4], buf[(4 * w + 6) * 4 + 1], buf[(4 * w + 6) * 4 + 2], buf[(4 * w + 6) * 4 + 3]);
    /* make current again with a bigger buffer: the viewport is not reset */
    if (!OSMesaMakeCurrent(ctx, buf2, GL_UNSIGNED_BYTE, 20, 10)) return 2;
    glGetIntegerv(GL_VIEWPORT, v);
    printf("viewport after MakeCurrent 20x10: %d %d %d %d\n", v[0], v[1], v[2], v[3]);
    glGetIntegerv(GL_SCISSOR_BOX, v);
    printf("scissor box after MakeCurrent 20x10: %d %d %d %d\n", v[0], v[1], v[2], v[3]);
    {
        GLint ww = 0, hh = 0, fmt = 0, yup = -1;
        OSMesaGetIntegerv(OSMESA_WIDTH, &ww);
        OSMesaGetIntegerv(OSMESA_HEIGHT, &hh);
        OSMesaGetIntegerv(OSMESA_FORMAT, &fmt);
        OSMesaGetIntegerv(OSMESA_Y_UP, &yup);
        printf("OSMesaGetIntegerv: %d x %d format 0x%x y_up %d\n", ww, hh, fmt, yup);
    }
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    printf("after clear of 20x10: buf2 (19,9) %d %d %d %d\n", buf2[(9 * 20 + 19) * 4], buf2[(9 * 20 + 19) * 4 + 1],
           buf2[(9 * 20 + 19) * 4 + 2], buf2[(9 * 20 + 19) * 4 + 3]);
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    glClearColor(0, 1, 0, 1);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glFinish();
    printf("Y_UP 0, scissored clear of (0,0): buf2 first px %d %d %d %d, last row first px %d %d %d %d\n",
           buf2[0], buf2[1], buf2[2], buf2[3], buf2[(9 * 20) * 4], buf2[(9 * 20) * 4 + 1], buf2[(9 * 20) * 4 + 2],
           buf2[(9 * 20) * 4 + 3]);
    OSMesaDestroyContext(ctx);
    free(buf);
    free(buf2);
    return 0;
}
