/* Multitexturing: a base texture on unit 0 modulated by a light map on unit
 * 1, per-unit texture coordinates and texture matrices, four units.
 * Six 64x64 panels (bottom row left to right, then the top row):
 *  0: a wall in perspective: an 8x8 brick texture (unit 0, GL_REPEAT,
 *     GL_LINEAR, coordinates 0..3) times a 16x16 GL_LUMINANCE light map with
 *     a bright spot (unit 1, GL_CLAMP_TO_EDGE, GL_LINEAR, coordinates 0..1),
 *     both GL_MODULATE, coordinates from glMultiTexCoord2f;
 *  1: the same with texture matrices: unit 0 scaled and rotated, unit 1
 *     translated (the spot moves, the bricks turn and shrink);
 *  2: four units: bricks, light map, a GL_ADD detail texture on unit 2 with
 *     its own coordinates, and a GL_DECAL RGBA stripe texture on unit 3
 *     whose coordinates come from unit 3's texture matrix applied to a
 *     constant current coordinate set once before glBegin (the coordinate
 *     of a unit persists until it is changed);
 *  3: units 0 and 2 enabled, unit 1 disabled in between: unit 2's GL_MODULATE
 *     applies to unit 0's result; glTexCoord2f sets unit 0 only;
 *  4: the same wall from client arrays: glClientActiveTexture with
 *     glTexCoordPointer for units 0 and 1, glDrawArrays;
 *  5: a texture matrix pushed and popped on unit 1 between two quads, and
 *     GL_TEXTURE_ENV_MODE per unit (unit 0 GL_REPLACE, unit 1 GL_BLEND with
 *     its own environment colour).
 * The log has the per-unit state: active units, texture matrices, stack
 * depths, current coordinates, bindings and enables. */
#include "common.h"

static GLuint tex[4];

static void make_textures(void)
{
    unsigned char px[16 * 16 * 4];
    int x, y;
    glGenTextures(4, tex);
    /* 0: bricks. */
    for (y = 0; y < 8; y++)
        for (x = 0; x < 8; x++) {
            unsigned char *p = px + (y * 8 + x) * 4;
            int mortar = (y % 4 == 3) || ((x + (y / 4) * 4) % 8 == 7);
            p[0] = (unsigned char)(mortar ? 200 : 150 + 12 * ((x * 3 + y) % 5));
            p[1] = (unsigned char)(mortar ? 195 : 60 + 8 * ((x + y * 2) % 4));
            p[2] = (unsigned char)(mortar ? 180 : 40 + 6 * (x % 3));
            p[3] = 255;
        }
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    /* 1: light map, a spot at (0.4, 0.6). */
    for (y = 0; y < 16; y++)
        for (x = 0; x < 16; x++) {
            float dx = (x + 0.5f) / 16.0f - 0.4f, dy = (y + 0.5f) / 16.0f - 0.6f;
            float l = 0.2f + 0.8f * expf(-(dx * dx + dy * dy) * 12.0f);
            px[y * 16 + x] = (unsigned char)(l * 255.0f + 0.5f);
        }
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 16, 16, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, px);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    /* 2: detail, a small RGB noise-like pattern added. */
    for (y = 0; y < 4; y++)
        for (x = 0; x < 4; x++) {
            unsigned char *p = px + (y * 4 + x) * 3;
            p[0] = (unsigned char)(((x * 5 + y * 3) % 4) * 18);
            p[1] = (unsigned char)(((x * 2 + y * 5) % 4) * 18);
            p[2] = (unsigned char)(((x + y) % 2) * 40);
        }
    glBindTexture(GL_TEXTURE_2D, tex[2]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, px);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    /* 3: stripes with alpha, for GL_DECAL. */
    for (x = 0; x < 8; x++) {
        unsigned char *p = px + x * 4;
        p[0] = (unsigned char)(x & 1 ? 40 : 230);
        p[1] = (unsigned char)(x & 1 ? 90 : 220);
        p[2] = (unsigned char)(x & 1 ? 230 : 60);
        p[3] = (unsigned char)(x & 2 ? 200 : 60);
    }
    glBindTexture(GL_TEXTURE_2D, tex[3]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
}

static void unit(int u, int enabled, GLuint name, GLenum mode)
{
    glActiveTexture(GL_TEXTURE0 + u);
    glBindTexture(GL_TEXTURE_2D, name);
    if (enabled)
        glEnable(GL_TEXTURE_2D);
    else
        glDisable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)mode);
}

static void texture_matrix_identity(int u)
{
    glActiveTexture(GL_TEXTURE0 + u);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
}

static void panel(int i)
{
    glViewport((i % 3) * 64, (i / 3) * 64, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, 1.0, 0.5, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.03f, -0.02f, -3.2f);
    glRotatef(-32.0f, 0.0f, 1.0f, 0.0f);
    glRotatef(12.0f, 1.0f, 0.0f, 0.0f);
}

/* The wall corners (object space) and texture coordinates of the units. */
static const float wall_xy[4][2] = {{-1.3f, -1.1f}, {1.3f, -1.1f}, {1.3f, 1.15f}, {-1.3f, 1.15f}};
static const float wall_uv[4][2] = {{0.0f, 0.0f}, {1.0f, 0.0f}, {1.0f, 1.0f}, {0.0f, 1.0f}};

static void wall(int units)
{
    int i;
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_QUADS);
    for (i = 0; i < 4; i++) {
        float u = wall_uv[i][0], v = wall_uv[i][1];
        glMultiTexCoord2f(GL_TEXTURE0, 3.0f * u, 3.0f * v);
        if (units > 1)
            glMultiTexCoord2f(GL_TEXTURE1, u, v);
        if (units > 2)
            glMultiTexCoord2f(GL_TEXTURE2, 5.0f * v + 0.13f, 5.0f * u + 0.07f);
        glVertex3f(wall_xy[i][0], wall_xy[i][1], 0.0f);
    }
    glEnd();
}

static void log_unit(int u)
{
    GLfloat m[16], c[4];
    GLint depth = -1, bound = -1;
    char label[64];
    glActiveTexture(GL_TEXTURE0 + u);
    glGetFloatv(GL_TEXTURE_MATRIX, m);
    glGetIntegerv(GL_TEXTURE_STACK_DEPTH, &depth);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
    snprintf(label, sizeof label, "unit %d GL_TEXTURE_MATRIX", u);
    log_matrix(label, m);
    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, c);
    snprintf(label, sizeof label, "unit %d GL_CURRENT_TEXTURE_COORDS", u);
    log_floats(label, c, 4);
    log_printf("unit %d: stack depth %d, GL_TEXTURE_2D enabled %d, bound to texture %d of 4: %s\n",
               u, depth, glIsEnabled(GL_TEXTURE_2D), bound - (GLint)tex[0],
               bound >= (GLint)tex[0] && bound <= (GLint)tex[3] ? "yes" : "no");
}

int main(int argc, char **argv)
{
    static const GLfloat env1[4] = {0.9f, 0.2f, 0.1f, 1.0f};
    GLint iv[1];
    int i;
    test_init(argc, argv, 192, 128);
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glGetIntegerv(GL_MAX_TEXTURE_UNITS, iv);
    log_printf("GL_MAX_TEXTURE_UNITS at least 4: %s\n", iv[0] >= 4 ? "yes" : "no");
    make_textures();

    /* 0: base times light map. */
    panel(0);
    unit(0, 1, tex[0], GL_MODULATE);
    unit(1, 1, tex[1], GL_MODULATE);
    wall(2);

    /* 1: texture matrices. */
    panel(1);
    glActiveTexture(GL_TEXTURE0);
    glMatrixMode(GL_TEXTURE);
    glRotatef(20.0f, 0.0f, 0.0f, 1.0f);
    glScalef(1.7f, 1.7f, 1.0f);
    glActiveTexture(GL_TEXTURE1);
    glTranslatef(0.25f, -0.15f, 0.0f); /* still GL_TEXTURE mode: unit 1's matrix */
    glMatrixMode(GL_MODELVIEW);
    wall(2);
    texture_matrix_identity(0);
    texture_matrix_identity(1);

    /* 2: four units. */
    panel(2);
    unit(2, 1, tex[2], GL_ADD);
    unit(3, 1, tex[3], GL_DECAL);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glTranslatef(0.5f, 0.0f, 0.0f);
    glRotatef(90.0f, 0.0f, 0.0f, 1.0f); /* (s, t) -> (0.5 - t, s) */
    glMatrixMode(GL_MODELVIEW);
    /* Unit 3's coordinate is constant: s = 0.575 after the matrix, 90 %
     * of stripe texel 4 (yellow, alpha 60/255) and 10 % of texel 5, one
     * colour decaled over the whole wall. */
    glMultiTexCoord2f(GL_TEXTURE3, 0.0f, -0.075f);
    wall(3);
    texture_matrix_identity(3);
    glMultiTexCoord2f(GL_TEXTURE3, 0.0f, 0.0f);
    log_printf("after the four-unit wall:\n");
    log_unit(3);
    unit(3, 0, 0, GL_MODULATE);

    /* 3: unit 1 disabled between units 0 and 2. */
    panel(3);
    unit(1, 0, tex[1], GL_MODULATE);
    unit(2, 1, tex[1], GL_MODULATE);
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_QUADS);
    for (i = 0; i < 4; i++) {
        glTexCoord2f(2.0f * wall_uv[i][0], 2.0f * wall_uv[i][1]); /* unit 0 */
        glMultiTexCoord2f(GL_TEXTURE2, 1.0f - wall_uv[i][0], wall_uv[i][1]);
        glVertex3f(wall_xy[i][0], wall_xy[i][1], 0.0f);
    }
    glEnd();
    unit(2, 0, 0, GL_MODULATE);

    /* 4: client arrays. */
    panel(4);
    unit(1, 1, tex[1], GL_MODULATE);
    {
        GLfloat pos[4][3], tc0[4][2], tc1[4][2];
        for (i = 0; i < 4; i++) {
            pos[i][0] = wall_xy[i][0];
            pos[i][1] = wall_xy[i][1];
            pos[i][2] = 0.0f;
            tc0[i][0] = 3.0f * wall_uv[i][0];
            tc0[i][1] = 3.0f * wall_uv[i][1];
            tc1[i][0] = 1.0f - wall_uv[i][1];
            tc1[i][1] = wall_uv[i][0];
        }
        glColor3f(1.0f, 1.0f, 1.0f);
        glEnableClientState(GL_VERTEX_ARRAY);
        glVertexPointer(3, GL_FLOAT, 0, pos);
        glClientActiveTexture(GL_TEXTURE0);
        glEnableClientState(GL_TEXTURE_COORD_ARRAY);
        glTexCoordPointer(2, GL_FLOAT, 0, tc0);
        glClientActiveTexture(GL_TEXTURE1);
        glEnableClientState(GL_TEXTURE_COORD_ARRAY);
        glTexCoordPointer(2, GL_FLOAT, 0, tc1);
        glDrawArrays(GL_QUADS, 0, 4);
        glGetIntegerv(GL_CLIENT_ACTIVE_TEXTURE, iv);
        log_printf("GL_CLIENT_ACTIVE_TEXTURE is GL_TEXTURE1: %s\n", iv[0] == GL_TEXTURE1 ? "yes" : "no");
        log_printf("unit 1 GL_TEXTURE_COORD_ARRAY enabled: %d\n", glIsEnabled(GL_TEXTURE_COORD_ARRAY));
        glDisableClientState(GL_TEXTURE_COORD_ARRAY);
        glClientActiveTexture(GL_TEXTURE0);
        log_printf("unit 0 GL_TEXTURE_COORD_ARRAY enabled: %d\n", glIsEnabled(GL_TEXTURE_COORD_ARRAY));
        glDisableClientState(GL_TEXTURE_COORD_ARRAY);
        glDisableClientState(GL_VERTEX_ARRAY);
    }

    /* 5: unit 0 REPLACE, unit 1 BLEND; unit 1's texture matrix pushed,
     * changed for the left half and popped for the right half. */
    panel(5);
    unit(0, 1, tex[0], GL_REPLACE);
    unit(1, 1, tex[1], GL_BLEND);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env1);
    glMatrixMode(GL_TEXTURE);
    glPushMatrix();
    glScalef(0.5f, 1.0f, 1.0f);
    glGetIntegerv(GL_TEXTURE_STACK_DEPTH, iv);
    log_printf("unit 1 stack depth after push: %d\n", iv[0]);
    glMatrixMode(GL_MODELVIEW);
    glColor3f(1.0f, 1.0f, 1.0f);
    for (i = 0; i < 2; i++) {
        float x0 = i ? 0.0f : -1.3f, x1 = i ? 1.3f : 0.0f;
        float u0 = (x0 + 1.3f) / 2.6f, u1 = (x1 + 1.3f) / 2.6f;
        if (i == 1) {
            glMatrixMode(GL_TEXTURE);
            glPopMatrix();
            glMatrixMode(GL_MODELVIEW);
        }
        glBegin(GL_QUADS);
        glMultiTexCoord2f(GL_TEXTURE0, 3.0f * u0, 0.0f);
        glMultiTexCoord2f(GL_TEXTURE1, u0, 0.0f);
        glVertex3f(x0, -1.1f, 0.0f);
        glMultiTexCoord2f(GL_TEXTURE0, 3.0f * u1, 0.0f);
        glMultiTexCoord2f(GL_TEXTURE1, u1, 0.0f);
        glVertex3f(x1, -1.1f, 0.0f);
        glMultiTexCoord2f(GL_TEXTURE0, 3.0f * u1, 3.0f);
        glMultiTexCoord2f(GL_TEXTURE1, u1, 1.0f);
        glVertex3f(x1, 1.15f, 0.0f);
        glMultiTexCoord2f(GL_TEXTURE0, 3.0f * u0, 3.0f);
        glMultiTexCoord2f(GL_TEXTURE1, u0, 1.0f);
        glVertex3f(x0, 1.15f, 0.0f);
        glEnd();
    }

    glGetIntegerv(GL_ACTIVE_TEXTURE, iv);
    log_printf("GL_ACTIVE_TEXTURE is GL_TEXTURE1: %s\n", iv[0] == GL_TEXTURE1 ? "yes" : "no");
    for (i = 0; i < 4; i++)
        log_unit(i);
    log_error("error");
    finish_frame();
    return test_finish();
}
