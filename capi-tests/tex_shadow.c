/* Shadow mapping with depth textures (ARB_depth_texture and ARB_shadow,
 * core in OpenGL 1.4). Pass 1 renders the occluders (a floating box and a
 * floating triangle) from the light (gluPerspective + gluLookAt) into a
 * 128x128 corner of the depth buffer, cleared to 1, and copies it with
 * glCopyTexImage2D(GL_DEPTH_COMPONENT). Pass 2 draws a floor from the
 * camera with s, t, r, q from GL_EYE_LINEAR texgen whose planes are the rows
 * of bias * light projection * light view, given under the camera's
 * modelview (so they apply to world coordinates); the occluders are drawn
 * untextured. Only the occluders are in the shadow map and they float well
 * above the floor, so the comparison of the floor's r with the stored depth
 * is never close (no self-shadowing). Eight 64x64 panels (bottom row left to
 * right, then the top row):
 *  0: GL_COMPARE_R_TO_TEXTURE, GL_LEQUAL, GL_NEAREST, GL_DEPTH_TEXTURE_MODE
 *     GL_LUMINANCE, GL_MODULATE: the floor colour, black in the shadows;
 *  1: GL_LINEAR, GL_DEPTH_TEXTURE_MODE GL_ALPHA and the alpha test
 *     (GL_GREATER 0.5): the shadowed floor is discarded. With LINEAR the
 *     spec leaves the details to the implementation (a value in [0, 1]
 *     proportional to the passes), and Mesa's drivers differ: llvmpipe
 *     compares each of the four texels and weights the results bilinearly
 *     (ramps one texel wide), softpipe filters the depths and compares once
 *     (hard edges). So LINEAR results are only shown through the alpha
 *     test, and the shadow map is minified (about two texels per pixel):
 *     where the two approaches cross 0.5 differs by less than a pixel
 *     (alpha is not written: the kept fragments' alpha would differ);
 *  2: GL_GEQUAL: the floor lit only inside the shadows;
 *  3: GL_INTENSITY with GL_REPLACE: white / black, alpha 1 / 0;
 *  4: GL_ALPHA with GL_MODULATE and the alpha test (GL_GREATER 0.5): the
 *     shadowed floor is discarded and the background shows;
 *  5: GL_TEXTURE_COMPARE_MODE GL_NONE: the stored depths, as luminance,
 *     projected onto the floor;
 *  6: the depth texture (GL_NONE, GL_LUMINANCE) on a screen-aligned quad;
 *  7: two units: a checkerboard on unit 0, the shadow map on unit 1
 *     (GL_LINEAR, GL_GEQUAL, GL_ALPHA, GL_MODULATE) and the alpha test: the
 *     checkerboard only inside the shadows.
 * The log has the default and set depth-texture state. */
#include "common.h"

static GLfloat light_rows[4][4];

static void box(float x0, float y0, float z0, float x1, float y1, float z1)
{
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z1); glVertex3f(x1, y0, z1); glVertex3f(x1, y1, z1); glVertex3f(x0, y1, z1);
    glVertex3f(x1, y0, z0); glVertex3f(x0, y0, z0); glVertex3f(x0, y1, z0); glVertex3f(x1, y1, z0);
    glVertex3f(x0, y0, z0); glVertex3f(x0, y0, z1); glVertex3f(x0, y1, z1); glVertex3f(x0, y1, z0);
    glVertex3f(x1, y0, z1); glVertex3f(x1, y0, z0); glVertex3f(x1, y1, z0); glVertex3f(x1, y1, z1);
    glVertex3f(x0, y1, z1); glVertex3f(x1, y1, z1); glVertex3f(x1, y1, z0); glVertex3f(x0, y1, z0);
    glVertex3f(x0, y0, z0); glVertex3f(x1, y0, z0); glVertex3f(x1, y0, z1); glVertex3f(x0, y0, z1);
    glEnd();
}

static void occluders(int coloured)
{
    if (coloured)
        glColor3f(0.85f, 0.3f, 0.2f);
    box(-0.83f, 1.0f, -0.57f, 0.11f, 1.45f, 0.29f);
    if (coloured)
        glColor3f(0.2f, 0.5f, 0.9f);
    glBegin(GL_TRIANGLES);
    glVertex3f(0.55f, 1.3f, 0.4f);
    glVertex3f(1.45f, 1.1f, 0.9f);
    glVertex3f(1.05f, 1.5f, -0.6f);
    glEnd();
}

static void floor_quad(void)
{
    glColor3f(0.9f, 0.85f, 0.6f);
    glBegin(GL_QUADS);
    glMultiTexCoord2f(GL_TEXTURE0, 0.0f, 0.0f);
    glVertex3f(-2.2f, 0.0f, 2.2f);
    glMultiTexCoord2f(GL_TEXTURE0, 4.0f, 0.0f);
    glVertex3f(2.2f, 0.0f, 2.2f);
    glMultiTexCoord2f(GL_TEXTURE0, 4.0f, 4.0f);
    glVertex3f(2.2f, 0.0f, -2.2f);
    glMultiTexCoord2f(GL_TEXTURE0, 0.0f, 4.0f);
    glVertex3f(-2.2f, 0.0f, -2.2f);
    glEnd();
}

static void light_view(void)
{
    gluPerspective(55.0, 1.0, 2.0, 9.0);
    gluLookAt(1.6, 4.6, 2.1, 0.1, 0.0, -0.2, 0.0, 1.0, 0.0);
}

static void camera(int i)
{
    glViewport((i % 4) * 64, (i / 4) * 64, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, 1.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(-0.4, 3.6, 4.6, 0.07, 0.0, -0.05, 0.0, 1.0, 0.0);
}

/* Eye-linear planes from the light matrix, given under the camera's
 * modelview (which is current). */
static void shadow_texgen(int on)
{
    static const GLenum coords[4] = {GL_S, GL_T, GL_R, GL_Q};
    static const GLenum caps[4] = {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R,
                                   GL_TEXTURE_GEN_Q};
    int i;
    for (i = 0; i < 4; i++) {
        if (on) {
            glTexGeni(coords[i], GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
            glTexGenfv(coords[i], GL_EYE_PLANE, light_rows[i]);
            glEnable(caps[i]);
        } else {
            glDisable(caps[i]);
        }
    }
}

static void shadow_params(GLenum mode, GLenum func, GLenum depth_mode, GLenum filter)
{
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, (GLint)mode);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, (GLint)func);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, (GLint)depth_mode);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLint)filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, (GLint)filter);
}

static void log_depth_state(const char *label)
{
    GLint mode = -1, func = -1, dmode = -1;
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, &mode);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, &func);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, &dmode);
    log_printf("%s: compare mode 0x%04x func 0x%04x depth mode 0x%04x\n", label, mode, func, dmode);
}

/* One camera panel: floor with the shadow map, occluders untextured. */
static void shadow_panel(int i)
{
    camera(i);
    shadow_texgen(1);
    glEnable(GL_TEXTURE_2D);
    floor_quad();
    glDisable(GL_TEXTURE_2D);
    shadow_texgen(0);
    occluders(1);
}

int main(int argc, char **argv)
{
    GLuint tex[2];
    GLfloat m[16];
    int r, c;
    test_init(argc, argv, 256, 128);
    glEnable(GL_DEPTH_TEST);
    glGenTextures(2, tex);

    /* The light matrix: bias * projection * view, built on the modelview
     * stack and read back. */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.5f, 0.5f, 0.5f);
    glScalef(0.5f, 0.5f, 0.5f);
    light_view();
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    for (r = 0; r < 4; r++)
        for (c = 0; c < 4; c++)
            light_rows[r][c] = m[c * 4 + r];

    /* Pass 1: depth from the light. */
    glViewport(0, 0, 128, 128);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    light_view();
    occluders(0);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    log_depth_state("defaults");
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 0, 0, 128, 128, 0);
    log_error("glCopyTexImage2D(GL_DEPTH_COMPONENT)");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);

    /* Pass 2. */
    glViewport(0, 0, 256, 128);
    glClearColor(0.15f, 0.2f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);

    shadow_params(GL_COMPARE_R_TO_TEXTURE, GL_LEQUAL, GL_LUMINANCE, GL_NEAREST);
    shadow_panel(0);
    shadow_params(GL_COMPARE_R_TO_TEXTURE, GL_LEQUAL, GL_ALPHA, GL_LINEAR);
    glAlphaFunc(GL_GREATER, 0.5f);
    glEnable(GL_ALPHA_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE); /* the alpha of the ramps is not kept */
    shadow_panel(1);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_ALPHA_TEST);
    shadow_params(GL_COMPARE_R_TO_TEXTURE, GL_GEQUAL, GL_LUMINANCE, GL_NEAREST);
    shadow_panel(2);
    shadow_params(GL_COMPARE_R_TO_TEXTURE, GL_LEQUAL, GL_INTENSITY, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    shadow_panel(3);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    log_depth_state("panel 3");
    shadow_params(GL_COMPARE_R_TO_TEXTURE, GL_LEQUAL, GL_ALPHA, GL_NEAREST);
    glAlphaFunc(GL_GREATER, 0.5f);
    glEnable(GL_ALPHA_TEST);
    shadow_panel(4);
    glDisable(GL_ALPHA_TEST);
    log_depth_state("panel 4");
    shadow_params(GL_NONE, GL_LEQUAL, GL_LUMINANCE, GL_NEAREST);
    shadow_panel(5);

    /* 6: the depth texture itself. */
    glViewport(128, 64, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_TEXTURE_2D);
    glDisable(GL_DEPTH_TEST);
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_QUADS);
    glTexCoord2f(0.0f, 0.0f);
    glVertex2f(-0.97f, -0.97f);
    glTexCoord2f(1.0f, 0.0f);
    glVertex2f(0.97f, -0.97f);
    glTexCoord2f(1.0f, 1.0f);
    glVertex2f(0.97f, 0.97f);
    glTexCoord2f(0.0f, 1.0f);
    glVertex2f(-0.97f, 0.97f);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    glEnable(GL_DEPTH_TEST);

    /* 7: checkerboard on unit 0, shadow on unit 1. */
    {
        unsigned char px[4 * 4 * 3];
        int i;
        for (i = 0; i < 16; i++) {
            int on = ((i % 4) + (i / 4)) & 1;
            px[i * 3 + 0] = (unsigned char)(on ? 240 : 120);
            px[i * 3 + 1] = (unsigned char)(on ? 240 : 160);
            px[i * 3 + 2] = (unsigned char)(on ? 230 : 90);
        }
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_2D, tex[0]);
        shadow_params(GL_COMPARE_R_TO_TEXTURE, GL_GEQUAL, GL_ALPHA, GL_LINEAR);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, tex[1]);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, px);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        camera(7);
        glEnable(GL_TEXTURE_2D);
        glActiveTexture(GL_TEXTURE1);
        shadow_texgen(1);
        glEnable(GL_TEXTURE_2D);
        glEnable(GL_ALPHA_TEST);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
        floor_quad();
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glDisable(GL_ALPHA_TEST);
        glDisable(GL_TEXTURE_2D);
        shadow_texgen(0);
        glActiveTexture(GL_TEXTURE0);
        glDisable(GL_TEXTURE_2D);
        occluders(1);
    }
    log_error("error");
    finish_frame();
    return test_finish();
}
