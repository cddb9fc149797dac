/* The texture environment modes of OpenGL 1.5 against every base internal
 * format. A 192x160 image of 32x32 panels: columns GL_ALPHA, GL_LUMINANCE,
 * GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_RGB, GL_RGBA (left to right); rows
 * GL_MODULATE, GL_DECAL, GL_BLEND, GL_REPLACE, GL_ADD (top to bottom). Each
 * panel is a quad with a smooth primary colour and alpha (affine in
 * position, so the split into triangles does not matter) and a 4x4 texture,
 * magnified with GL_NEAREST, whose texels all differ in colour and alpha.
 * GL_TEXTURE_ENV_COLOR is (0.2, 0.6, 0.9, 0.7). DECAL is undefined for the
 * four one- and two-component formats, so those panels are left empty. The
 * framebuffer alpha (compared with the reference like the colour) holds the
 * alpha each mode computes. The log has the environment state. */
#include "common.h"

static const GLenum formats[6] = {GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY,
                                  GL_RGB, GL_RGBA};
static const GLenum modes[5] = {GL_MODULATE, GL_DECAL, GL_BLEND, GL_REPLACE, GL_ADD};

/* Texel values of the 4x4 texture (RGBA). */
static void texel(int i, int j, unsigned char *p)
{
    p[0] = (unsigned char)(40 + 60 * i);
    p[1] = (unsigned char)(230 - 55 * j);
    p[2] = (unsigned char)(30 + 15 * i * j + 20 * ((i + j) & 1));
    p[3] = (unsigned char)(30 + 50 * j + 12 * i);
}

/* Upload the texture in base internal format `fmt`, from data of the
 * matching client format (luminance data for GL_INTENSITY). */
static void upload(GLenum fmt)
{
    unsigned char rgba[16 * 4], data[16 * 4];
    int i, j, n = 0;
    GLenum client = fmt == GL_INTENSITY ? GL_LUMINANCE : fmt;
    for (j = 0; j < 4; j++)
        for (i = 0; i < 4; i++)
            texel(i, j, rgba + (j * 4 + i) * 4);
    for (i = 0; i < 16; i++) {
        const unsigned char *p = rgba + i * 4;
        switch (client) {
        case GL_ALPHA: data[n++] = p[3]; break;
        case GL_LUMINANCE: data[n++] = p[0]; break;
        case GL_LUMINANCE_ALPHA: data[n++] = p[0]; data[n++] = p[3]; break;
        case GL_RGB: data[n++] = p[0]; data[n++] = p[1]; data[n++] = p[2]; break;
        default: memcpy(data + n, p, 4); n += 4; break;
        }
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, (GLint)fmt, 4, 4, 0, client, GL_UNSIGNED_BYTE, data);
}

/* A smooth primary colour, affine in the panel-local position (u, v in
 * [0, 1]). */
static void vertex(float x0, float y0, float u, float v)
{
    glColor4f(0.15f + 0.7f * u, 0.85f - 0.6f * v, 0.25f + 0.3f * u + 0.35f * v,
              0.2f + 0.5f * u + 0.25f * v);
    glTexCoord2f(u, v);
    glVertex2f(x0 + 2.37f + 27.3f * u, y0 + 2.21f + 27.4f * v);
}

int main(int argc, char **argv)
{
    static const GLfloat env_color[4] = {0.2f, 0.6f, 0.9f, 0.7f};
    GLuint tex[6];
    GLint iv[1];
    GLfloat fv[4];
    int f, m;
    test_init(argc, argv, 192, 160);
    ortho_pixels();
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glGenTextures(6, tex);
    glEnable(GL_TEXTURE_2D);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_color);
    for (f = 0; f < 6; f++) {
        glBindTexture(GL_TEXTURE_2D, tex[f]);
        upload(formats[f]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        for (m = 0; m < 5; m++) {
            float x0 = f * 32.0f, y0 = 160.0f - (m + 1) * 32.0f;
            if (modes[m] == GL_DECAL && f < 4)
                continue;
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)modes[m]);
            glBegin(GL_QUADS);
            vertex(x0, y0, 0.0f, 0.0f);
            vertex(x0, y0, 1.0f, 0.0f);
            vertex(x0, y0, 1.0f, 1.0f);
            vertex(x0, y0, 0.0f, 1.0f);
            glEnd();
        }
    }
    glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, iv);
    log_printf("GL_TEXTURE_ENV_MODE is GL_ADD: %s\n", iv[0] == GL_ADD ? "yes" : "no");
    glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, fv);
    log_floats("GL_TEXTURE_ENV_COLOR", fv, 4);
    {
        /* The environment colour is clamped to [0, 1] when specified. */
        static const GLfloat wild[4] = {-0.5f, 1.5f, 0.25f, 2.0f};
        glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, wild);
        glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, fv);
        log_floats("GL_TEXTURE_ENV_COLOR after (-0.5, 1.5, 0.25, 2)", fv, 4);
    }
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, iv);
    log_printf("last texture GL_TEXTURE_INTERNAL_FORMAT is GL_RGBA: %s\n",
               iv[0] == GL_RGBA ? "yes" : "no");
    log_error("error");
    finish_frame();
    return test_finish();
}
