/*
 * contexts.c: two OSMesa contexts drawing alternately into their own
 * buffers, a context re-bound to another buffer, and state kept per
 * context; prints checksums and probe pixels for diffing swgl vs Mesa.
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static unsigned long sum(const unsigned char *p, size_t n)
{
    unsigned long s = 0;
    size_t i;
    for (i = 0; i < n; i++) s = s * 31 + p[i];
    return s;
}

static void tri(float r, float g, float b, float off)
{
    int i;
    glBegin(GL_TRIANGLES);
    for (i = 0; i < 200; i++) {
        float x = (float)((i * 37) % 60) / 30.0f - 1.0f + off, y = (float)((i * 53) % 60) / 30.0f - 1.0f;
        glColor3f(r, g, b * (float)(i % 7) / 6.0f);
        glVertex2f(x, y);
        glVertex2f(x + 0.2f, y + 0.05f);
        glVertex2f(x + 0.1f, y + 0.25f);
    }
    glEnd();
}

int main(void)
{
    const int w = 64, h = 48;
    unsigned char *a = calloc(w * h, 4), *b = calloc(w * h, 4), *c = calloc(128 * 96, 4);
    OSMesaContext ca = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    OSMesaContext cb = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    GLint v[4];
    GLfloat f[4];
    int k;
    if (!ca || !cb || !a || !b || !c) return 2;
    if (!OSMesaMakeCurrent(ca, a, GL_UNSIGNED_BYTE, w, h)) return 2;
    glClearColor(0.2f, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPointSize(3);
    if (!OSMesaMakeCurrent(cb, b, GL_UNSIGNED_BYTE, w, h)) return 2;
    glClearColor(0, 0, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glGetFloatv(GL_POINT_SIZE, f);
    printf("context B point size (A set 3): %g\n", f[0]);
    for (k = 0; k < 6; k++) {
        OSMesaMakeCurrent(k % 2 ? cb : ca, k % 2 ? b : a, GL_UNSIGNED_BYTE, w, h);
        tri(k % 2 ? 0.0f : 1.0f, 0.5f, 1.0f, (float)k * 0.05f);
    }
    OSMesaMakeCurrent(ca, a, GL_UNSIGNED_BYTE, w, h);
    glFinish();
    glGetFloatv(GL_POINT_SIZE, f);
    printf("context A point size: %g\n", f[0]);
    printf("context A current: %d\n", OSMesaGetCurrentContext() == ca);
    OSMesaMakeCurrent(cb, b, GL_UNSIGNED_BYTE, w, h);
    glFinish();
    printf("buffer A sum %lu, (10,10) %d %d %d %d\n", sum(a, (size_t)w * h * 4), a[(10 * w + 10) * 4], a[(10 * w + 10) * 4 + 1],
           a[(10 * w + 10) * 4 + 2], a[(10 * w + 10) * 4 + 3]);
    printf("buffer B sum %lu, (10,10) %d %d %d %d\n", sum(b, (size_t)w * h * 4), b[(10 * w + 10) * 4], b[(10 * w + 10) * 4 + 1],
           b[(10 * w + 10) * 4 + 2], b[(10 * w + 10) * 4 + 3]);
    /* rebind B to a bigger buffer: draw, finish, check */
    OSMesaMakeCurrent(cb, c, GL_UNSIGNED_BYTE, 128, 96);
    glGetIntegerv(GL_VIEWPORT, v);
    printf("B viewport after rebind to 128x96: %d %d %d %d\n", v[0], v[1], v[2], v[3]);
    glViewport(0, 0, 128, 96);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    tri(1, 1, 1, 0);
    /* switch away without glFinish: Mesa flushes on MakeCurrent */
    OSMesaMakeCurrent(ca, a, GL_UNSIGNED_BYTE, w, h);
    glFinish();
    printf("buffer C sum after switching away (no glFinish on B): %lu\n", sum(c, 128 * 96 * 4));
    OSMesaMakeCurrent(cb, c, GL_UNSIGNED_BYTE, 128, 96);
    glFinish();
    printf("buffer C sum after glFinish on B: %lu\n", sum(c, 128 * 96 * 4));
    {
        GLint depthbits = -1;
        glGetIntegerv(GL_DEPTH_BITS, &depthbits);
        printf("B depth bits: %d\n", depthbits);
    }
    OSMesaMakeCurrent(ca, a, GL_UNSIGNED_BYTE, w, h);
    OSMesaDestroyContext(cb);
    printf("A still current after destroying B: %d, error 0x%04x\n", OSMesaGetCurrentContext() == ca, glGetError());
    glFinish();
    OSMesaDestroyContext(ca);
    free(a);
    free(b);
    free(c);
    return 0;
}
