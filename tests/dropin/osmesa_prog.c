/* tests/dropin.rs: an OSMesa + GLU program built against Mesa's headers and
 * libraries (-lOSMesa -lGLU -lGL). Run as `./prog OUT.pam`: renders a lit
 * gluSphere, a smooth triangle and a textured quad into a 96 x 96 RGBA
 * buffer, writes it as PAM and prints the GL_RENDERER string. */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <stdio.h>
#include <stdlib.h>

#define W 96
#define H 96

int main(int argc, char **argv)
{
    static unsigned char buf[W * H * 4];
    static unsigned char tex[8 * 8 * 3];
    GLfloat pos[4] = {1.0f, 2.0f, 3.0f, 0.0f};
    GLUquadric *q;
    OSMesaContext ctx;
    FILE *f;
    int i, y;
    if (argc < 2)
        return 2;
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "no context\n");
        return 1;
    }
    printf("renderer: %s\n", (const char *)glGetString(GL_RENDERER));
    glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    gluPerspective(50.0, 1.0, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    gluLookAt(0.3, 0.2, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    /* A textured quad behind. */
    for (i = 0; i < 64; i++) {
        tex[3 * i] = (unsigned char)(((i % 8) / 2 + (i / 16)) % 2 ? 230 : 40);
        tex[3 * i + 1] = 120;
        tex[3 * i + 2] = (unsigned char)(i * 3);
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glEnable(GL_TEXTURE_2D);
    glBegin(GL_QUADS);
    glTexCoord2f(0.0f, 0.0f); glVertex3f(-1.9f, -1.7f, -1.5f);
    glTexCoord2f(1.0f, 0.0f); glVertex3f(1.8f, -1.6f, -1.5f);
    glTexCoord2f(1.0f, 1.0f); glVertex3f(1.7f, 1.9f, -1.5f);
    glTexCoord2f(0.0f, 1.0f); glVertex3f(-1.6f, 1.8f, -1.5f);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    /* A smooth triangle. */
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 0.0f); glVertex3f(-1.3f, -1.2f, -0.5f);
    glColor3f(0.0f, 1.0f, 0.0f); glVertex3f(0.2f, -1.3f, -0.5f);
    glColor3f(0.0f, 0.0f, 1.0f); glVertex3f(-0.6f, 0.1f, -0.5f);
    glEnd();
    /* A lit sphere. */
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glTranslatef(0.5f, 0.4f, 0.0f);
    q = gluNewQuadric();
    gluSphere(q, 0.8, 24, 16);
    gluDeleteQuadric(q);
    glFinish();
    printf("error: 0x%x\n", glGetError());
    f = fopen(argv[1], "wb");
    if (!f)
        return 2;
    fprintf(f, "P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n", W, H);
    for (y = H - 1; y >= 0; y--)
        fwrite(buf + (size_t)y * W * 4, 1, W * 4, f);
    fclose(f);
    OSMesaDestroyContext(ctx);
    return 0;
}
