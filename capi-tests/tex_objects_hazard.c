/* Texture objects and the ordering of texture changes against drawing.
 * Every change below is made between two draws with no glFinish in
 * between, so an implementation that defers rasterization must still show
 * each draw with the texture state that was current when it was issued.
 * Eight 64x64 panels (bottom row left to right, then the top row), each a
 * "before" quad on the left and an "after" quad on the right:
 *  0: glTexImage2D respecifies the bound texture (red/white checks -> a
 *     blue/yellow image of another size);
 *  1: glTexSubImage2D replaces the centre 2x2 texels with black;
 *  2: glCopyTexImage2D copies a region of a smooth-shaded square drawn just
 *     before (top of the panel) into the texture;
 *  3: glTexParameteri: GL_NEAREST -> GL_LINEAR and GL_REPEAT -> GL_CLAMP
 *     (the right quad's s, t run from -0.5 to 1.5);
 *  4: glDeleteTextures of the bound texture: the binding reverts to the
 *     default texture 0, which holds a green/black image;
 *  5: glTexEnvi GL_MODULATE -> GL_REPLACE and glBindTexture to another
 *     object, on a smooth-coloured quad;
 *  6: a display list with glBindTexture, glTexParameteri, glTexEnvi and
 *     glTexImage2D (the pixels are copied when the list is compiled: the
 *     client array is overwritten before the list is called);
 *  7: a list holding only glTexImage2D, called with two different textures
 *     bound (it replaces the image of whichever is bound), then a list
 *     that changes the image between two draws.
 * The log has the object queries: glIsTexture before and after binding and
 * after deletion, GL_TEXTURE_BINDING_2D, glAreTexturesResident,
 * glPrioritizeTextures (clamped to [0, 1]), parameters kept per object,
 * glDeleteTextures of 0 and of unused names. */
#include "common.h"

static void image(int kind, int size, unsigned char *px)
{
    int x, y;
    for (y = 0; y < size; y++)
        for (x = 0; x < size; x++) {
            unsigned char *p = px + (y * size + x) * 4;
            int c = (x + y) & 1;
            switch (kind) {
            case 0: /* red / white checks */
                p[0] = 230; p[1] = (unsigned char)(c ? 230 : 40); p[2] = (unsigned char)(c ? 230 : 30);
                break;
            case 1: /* blue / yellow, graded */
                p[0] = (unsigned char)(c ? 230 : 30 + 20 * x); p[1] = (unsigned char)(c ? 210 : 60);
                p[2] = (unsigned char)(c ? 40 : 230 - 10 * y);
                break;
            case 2: /* green / black */
                p[0] = 20; p[1] = (unsigned char)(c ? 220 : 20); p[2] = (unsigned char)(c ? 60 : 20);
                break;
            default: /* magenta / cyan */
                p[0] = (unsigned char)(c ? 220 : 40); p[1] = (unsigned char)(c ? 40 : 210);
                p[2] = (unsigned char)(c ? 200 : 220);
                break;
            }
            p[3] = (unsigned char)(255 - 20 * x);
        }
}

static void upload(int kind, int size)
{
    unsigned char px[8 * 8 * 4];
    image(kind, size, px);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
}

static void nearest(void)
{
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

/* Left (side 0) or right (side 1) quad of panel i, texture coordinates
 * from lo to hi. */
static void half(int i, int side, float lo, float hi)
{
    float x0 = (i % 4) * 64 + side * 32 + 2.37f, y0 = (i / 4) * 64 + 2.21f;
    glBegin(GL_QUADS);
    glTexCoord2f(lo, lo);
    glVertex2f(x0, y0);
    glTexCoord2f(hi, lo);
    glVertex2f(x0 + 27.3f, y0);
    glTexCoord2f(hi, hi);
    glVertex2f(x0 + 27.3f, y0 + 43.4f);
    glTexCoord2f(lo, hi);
    glVertex2f(x0, y0 + 43.4f);
    glEnd();
}

static void yes(const char *what, int cond)
{
    log_printf("%s: %s\n", what, cond ? "yes" : "no");
}

int main(int argc, char **argv)
{
    GLuint t[8], unused = 0;
    GLint iv[2];
    GLfloat fv[2];
    GLboolean res[2];
    unsigned char px[8 * 8 * 4];
    int i;
    test_init(argc, argv, 256, 128);
    ortho_pixels();
    glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    glEnable(GL_TEXTURE_2D);

    /* Object queries. */
    glGenTextures(8, t);
    {
        int ok = 1, j;
        for (i = 0; i < 8; i++) {
            if (t[i] == 0)
                ok = 0;
            for (j = 0; j < i; j++)
                if (t[i] == t[j])
                    ok = 0;
        }
        yes("glGenTextures names nonzero and distinct", ok);
        for (i = 0; i < 8; i++)
            if (t[i] > unused)
                unused = t[i];
        unused += 100;
    }
    yes("glIsTexture before the first bind", glIsTexture(t[0]));
    yes("glIsTexture(0)", glIsTexture(0));
    glGetIntegerv(GL_TEXTURE_BINDING_2D, iv);
    log_printf("initial GL_TEXTURE_BINDING_2D: %d\n", iv[0]);

    /* Texture 0 (the default object) gets an image too. */
    glBindTexture(GL_TEXTURE_2D, 0);
    upload(2, 4);
    nearest();

    /* 0: glTexImage2D between draws. */
    glBindTexture(GL_TEXTURE_2D, t[0]);
    yes("glIsTexture after glBindTexture", glIsTexture(t[0]));
    upload(0, 4);
    nearest();
    half(0, 0, 0.0f, 1.0f);
    upload(1, 8);
    half(0, 1, 0.0f, 1.0f);

    /* 1: glTexSubImage2D. */
    glBindTexture(GL_TEXTURE_2D, t[1]);
    upload(0, 4);
    nearest();
    half(1, 0, 0.0f, 1.0f);
    memset(px, 0, 16);
    for (i = 0; i < 4; i++)
        px[i * 4 + 3] = 255;
    glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, px);
    half(1, 1, 0.0f, 1.0f);

    /* 2: glCopyTexImage2D from a square drawn just before. */
    glBindTexture(GL_TEXTURE_2D, t[2]);
    upload(3, 4);
    nearest();
    half(2, 0, 0.0f, 1.0f);
    glDisable(GL_TEXTURE_2D);
    glBegin(GL_QUADS);
    glColor3f(0.8f, 0.2f, 0.1f); /* affine colours: c0 + c2 = c1 + c3 */
    glVertex2f(130.1f, 47.2f);
    glColor3f(0.2f, 0.8f, 0.2f);
    glVertex2f(190.2f, 47.2f);
    glColor3f(0.1f, 0.7f, 0.9f);
    glVertex2f(190.2f, 63.4f);
    glColor3f(0.7f, 0.1f, 0.8f);
    glVertex2f(130.1f, 63.4f);
    glEnd();
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    glEnable(GL_TEXTURE_2D);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 136, 49, 8, 8, 0);
    log_error("glCopyTexImage2D");
    half(2, 1, 0.0f, 1.0f);

    /* 3: glTexParameteri. */
    glBindTexture(GL_TEXTURE_2D, t[3]);
    upload(1, 4);
    nearest();
    half(3, 0, -0.5f, 1.5f);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    half(3, 1, -0.5f, 1.5f);

    /* 4: glDeleteTextures of the bound texture. */
    glBindTexture(GL_TEXTURE_2D, t[4]);
    upload(3, 4);
    nearest();
    half(4, 0, 0.0f, 1.0f);
    glDeleteTextures(1, &t[4]);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, iv);
    log_printf("GL_TEXTURE_BINDING_2D after deleting the bound texture: %d\n", iv[0]);
    yes("glIsTexture after glDeleteTextures", glIsTexture(t[4]));
    half(4, 1, 0.0f, 1.0f);

    /* 5: glTexEnvi and glBindTexture between draws. */
    glBindTexture(GL_TEXTURE_2D, t[5]);
    upload(0, 4);
    nearest();
    glBindTexture(GL_TEXTURE_2D, t[6]);
    upload(1, 4);
    nearest();
    glBindTexture(GL_TEXTURE_2D, t[5]);
    glColor3f(0.3f, 0.6f, 1.0f);
    half(5, 0, 0.0f, 1.0f);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glBindTexture(GL_TEXTURE_2D, t[6]);
    half(5, 1, 0.0f, 1.0f);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);

    /* 6: a display list with texture state and an image. */
    {
        GLuint list = glGenLists(3);
        image(3, 4, px);
        glNewList(list, GL_COMPILE);
        glBindTexture(GL_TEXTURE_2D, t[7]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
        glEndList();
        memset(px, 0, sizeof px); /* the list keeps its own copy */
        glGetIntegerv(GL_TEXTURE_BINDING_2D, iv);
        yes("binding unchanged by compiling the list", iv[0] == (GLint)t[6]);
        glBindTexture(GL_TEXTURE_2D, t[0]);
        half(6, 0, 0.0f, 1.0f); /* t[0] as respecified in panel 0 */
        glCallList(list);
        glColor3f(0.2f, 0.2f, 0.2f); /* REPLACE: the colour does not matter */
        half(6, 1, 0.0f, 1.0f);
        glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
        glGetIntegerv(GL_TEXTURE_BINDING_2D, iv);
        yes("binding after glCallList is the list's texture", iv[0] == (GLint)t[7]);

        /* 7: a list with only glTexImage2D; then one that changes the
         * image between two draws. */
        image(0, 4, px);
        glNewList(list + 1, GL_COMPILE);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
        glEndList();
        image(1, 2, px);
        glNewList(list + 2, GL_COMPILE);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
        glEndList();
        glBindTexture(GL_TEXTURE_2D, t[5]);
        glCallList(list + 1); /* t[5] gets the red checks (it had them already) */
        glBindTexture(GL_TEXTURE_2D, t[6]);
        glCallList(list + 1); /* t[6]: blue/yellow -> red checks */
        {
            float x0 = 192 + 2.37f, y0 = 66.21f;
            glBegin(GL_QUADS);
            glTexCoord2f(0.0f, 0.0f);
            glVertex2f(x0, y0);
            glTexCoord2f(1.0f, 0.0f);
            glVertex2f(x0 + 27.3f, y0);
            glTexCoord2f(1.0f, 1.0f);
            glVertex2f(x0 + 27.3f, y0 + 27.4f);
            glTexCoord2f(0.0f, 1.0f);
            glVertex2f(x0, y0 + 27.4f);
            glEnd();
            glCallList(list + 2); /* t[6] becomes a 2x2 blue/yellow image */
            x0 += 32.0f;
            glBegin(GL_QUADS);
            glTexCoord2f(0.0f, 0.0f);
            glVertex2f(x0, y0);
            glTexCoord2f(1.0f, 0.0f);
            glVertex2f(x0 + 27.3f, y0);
            glTexCoord2f(1.0f, 1.0f);
            glVertex2f(x0 + 27.3f, y0 + 27.4f);
            glTexCoord2f(0.0f, 1.0f);
            glVertex2f(x0, y0 + 27.4f);
            glEnd();
            glBindTexture(GL_TEXTURE_2D, t[5]);
            y0 += 30.0f;
            glBegin(GL_QUADS);
            glTexCoord2f(0.0f, 0.0f);
            glVertex2f(192 + 2.37f, y0);
            glTexCoord2f(4.0f, 0.0f);
            glVertex2f(192 + 61.6f, y0);
            glTexCoord2f(4.0f, 0.5f);
            glVertex2f(192 + 61.6f, y0 + 29.4f);
            glTexCoord2f(0.0f, 0.5f);
            glVertex2f(192 + 2.37f, y0 + 29.4f);
            glEnd();
        }
        glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, iv);
        log_printf("t5 width after the list: %d\n", iv[0]);
        glBindTexture(GL_TEXTURE_2D, t[6]);
        glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, iv);
        log_printf("t6 width after the lists: %d\n", iv[0]);
        glDeleteLists(list, 3);
    }

    /* Parameters are kept per object. */
    glBindTexture(GL_TEXTURE_2D, t[3]);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, iv);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, iv + 1);
    yes("t3 keeps MAG_FILTER LINEAR and WRAP_S CLAMP_TO_EDGE",
        iv[0] == GL_LINEAR && iv[1] == GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, t[1]);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, iv);
    yes("t1 still has WRAP_S REPEAT", iv[0] == GL_REPEAT);

    /* Residency and priorities. */
    {
        GLuint two[2];
        GLclampf pri[2] = {1.7f, -0.4f};
        two[0] = t[0];
        two[1] = t[1];
        res[0] = res[1] = 7;
        glAreTexturesResident(2, two, res);
        log_error("glAreTexturesResident of two textures");
        two[1] = unused;
        glAreTexturesResident(2, two, res);
        log_error("glAreTexturesResident with an unused name");
        glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, fv);
        log_floats("default GL_TEXTURE_PRIORITY", fv, 1);
        two[1] = t[1];
        glPrioritizeTextures(2, two, pri);
        log_error("glPrioritizeTextures");
        glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, fv);
        glBindTexture(GL_TEXTURE_2D, t[0]);
        glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, fv + 1);
        log_floats("priorities of t1 and t0 after glPrioritizeTextures(-0.4, 1.7)", fv, 2);
        glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, 0.25f);
        glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, fv);
        log_floats("t0 priority after glTexParameterf 0.25", fv, 1);
    }

    /* Deleting 0 and unused names is ignored; the default texture stays. */
    {
        GLuint names[3];
        names[0] = 0;
        names[1] = unused;
        names[2] = t[6];
        glDeleteTextures(3, names);
        log_error("glDeleteTextures of 0, an unused name and t6");
        yes("glIsTexture(t6) after deletion", glIsTexture(t[6]));
        glBindTexture(GL_TEXTURE_2D, 0);
        glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, iv);
        log_printf("default texture width: %d\n", iv[0]);
    }
    log_error("error");
    finish_frame();
    return test_finish();
}
