/* The current raster position (OpenGL 1.5 §2.13) and glWindowPos (§2.13,
 * GL 1.4). After each step the log has GL_CURRENT_RASTER_POSITION, _VALID,
 * _DISTANCE, _COLOR, _SECONDARY_COLOR (0x845F) and _TEXTURE_COORDS of units
 * 0 and 1. Steps: the initial state; glRasterPos{2,3,4}{s,i,f,d}{,v} under an
 * ortho projection and under a glFrustum with a rotated and translated
 * modelview, a non-default viewport and depth range; the current colour and
 * secondary colour latched at glRasterPos (a later glColor does not change
 * them); lighting with one positional light (with and without
 * GL_SEPARATE_SPECULAR_COLOR, two-sided lighting with a back-facing normal:
 * the front colour); the raster distance (eye distance, or the fog
 * coordinate with GL_FOG_COORDINATE_SOURCE = GL_FOG_COORDINATE); texture
 * coordinates through each unit's texture matrix (unit 0 enabled, unit 1
 * disabled: Mesa transforms both) and OBJECT_LINEAR texgen; positions
 * outside the view volume, outside a user clip plane and at w < 0 (invalid;
 * the other values stay as they were); glWindowPos{2,3}{f,i,d}{,v} (depth
 * range mapping of z, current colour even with lighting, distance = fog
 * coordinate or 0, texture coordinates untransformed); glBitmap advancing
 * the position (and not when it is invalid); glPushAttrib(GL_CURRENT_BIT);
 * glRasterPos in a display list; selection hits from glRasterPos and
 * glWindowPos; errors inside glBegin/glEnd. Log only. */
#define GL_GLEXT_PROTOTYPES
#include "common.h"
#include <GL/glext.h>

#ifndef GL_CURRENT_RASTER_SECONDARY_COLOR
#define GL_CURRENT_RASTER_SECONDARY_COLOR 0x845F
#endif
#ifndef GL_FOG_COORDINATE_SOURCE
#define GL_FOG_COORDINATE_SOURCE 0x8450
#endif
#ifndef GL_FOG_COORDINATE
#define GL_FOG_COORDINATE 0x8451
#endif
#ifndef GL_FRAGMENT_DEPTH
#define GL_FRAGMENT_DEPTH 0x8452
#endif
#ifndef GL_LIGHT_MODEL_COLOR_CONTROL
#define GL_LIGHT_MODEL_COLOR_CONTROL 0x81F8
#endif
#ifndef GL_SEPARATE_SPECULAR_COLOR
#define GL_SEPARATE_SPECULAR_COLOR 0x81FA
#endif
#ifndef GL_SINGLE_COLOR
#define GL_SINGLE_COLOR 0x81F9
#endif

static void dump(const char *label)
{
    GLfloat v[4];
    GLboolean b = GL_FALSE;
    GLenum err;
    char name[160];
    int u;
    log_printf("%s\n", label);
    glGetFloatv(GL_CURRENT_RASTER_POSITION, v);
    log_floats("  position", v, 4);
    glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &b);
    log_printf("  valid: %d\n", (int)b);
    glGetFloatv(GL_CURRENT_RASTER_DISTANCE, v);
    log_floats("  distance", v, 1);
    glGetFloatv(GL_CURRENT_RASTER_COLOR, v);
    log_floats("  color", v, 4);
    v[0] = v[1] = v[2] = v[3] = -9.0f;
    glGetFloatv(GL_CURRENT_RASTER_SECONDARY_COLOR, v);
    err = glGetError();
    if (err != GL_NO_ERROR)
        log_printf("  secondary color query: %s\n", gl_error_name(err));
    else
        log_floats("  secondary color", v, 4);
    for (u = 0; u < 2; u++) {
        glActiveTexture(GL_TEXTURE0 + u);
        glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS, v);
        snprintf(name, sizeof name, "  texcoord unit %d", u);
        log_floats(name, v, 4);
    }
    glActiveTexture(GL_TEXTURE0);
    err = glGetError();
    if (err != GL_NO_ERROR)
        log_printf("  pending error: %s\n", gl_error_name(err));
}

static GLuint g_sel[64];

static void log_hits(const char *label, GLint hits)
{
    int i, k = 0;
    log_printf("%s: %d hits\n", label, hits);
    for (i = 0; i < hits && k < 64; i++) {
        GLuint n = g_sel[k], j;
        log_printf("  hit %d: %u names, zmin %u zmax %u (%.4f..%.4f), names", i, n, g_sel[k + 1], g_sel[k + 2],
                   g_sel[k + 1] / 4294967295.0, g_sel[k + 2] / 4294967295.0);
        for (j = 0; j < n && k + 3 + (int)j < 64; j++)
            log_printf(" %u", g_sel[k + 3 + j]);
        log_printf("\n");
        k += 3 + n;
    }
}

int main(int argc, char **argv)
{
    static const GLfloat fv2[2] = {21.37f, 13.61f}, fv3[3] = {31.37f, 23.61f, 0.37f},
                         fv4[4] = {41.37f, 33.61f, -0.41f, 1.0f};
    static const GLint iv2[2] = {17, 29};
    static const GLdouble dv3[3] = {61.37, 45.61, 0.13};
    static const GLshort sv4[4] = {44, 36, 1, 2};
    GLubyte texels[16] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
    GLuint tex;
    GLint hits;
    GLuint list;

    test_init(argc, argv, 100, 80);

    dump("initial state");
    ortho_pixels();

    /* glRasterPos variants under glOrtho(0, 100, 0, 80, -1, 1). */
    glColor4f(0.25f, 0.5f, 0.75f, 0.6f);
    glRasterPos2f(12.37f, 7.61f);
    dump("ortho glRasterPos2f(12.37, 7.61)");
    glRasterPos3f(22.37f, 17.61f, 0.43f);
    dump("ortho glRasterPos3f(22.37, 17.61, 0.43)");
    glRasterPos4f(30.74f, 20.22f, 0.5f, 2.0f);
    dump("ortho glRasterPos4f(30.74, 20.22, 0.5, 2)");
    glRasterPos2i(33, 21);
    dump("ortho glRasterPos2i(33, 21)");
    glRasterPos3d(47.37, 31.61, -0.27);
    dump("ortho glRasterPos3d(47.37, 31.61, -0.27)");
    glRasterPos4s(90, 70, 1, 2);
    dump("ortho glRasterPos4s(90, 70, 1, 2)");
    glRasterPos2fv(fv2);
    dump("ortho glRasterPos2fv(21.37, 13.61)");
    glRasterPos3fv(fv3);
    dump("ortho glRasterPos3fv(31.37, 23.61, 0.37)");
    glRasterPos4fv(fv4);
    dump("ortho glRasterPos4fv(41.37, 33.61, -0.41, 1)");
    glRasterPos2iv(iv2);
    dump("ortho glRasterPos2iv(17, 29)");
    glRasterPos3dv(dv3);
    dump("ortho glRasterPos3dv(61.37, 45.61, 0.13)");
    glRasterPos4sv(sv4);
    dump("ortho glRasterPos4sv(44, 36, 1, 2)");

    /* Perspective, rotated/translated modelview, viewport and depth range. */
    glViewport(10, 5, 60, 50);
    glDepthRange(0.1, 0.9);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.2, -0.9, 0.8, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.3f, -0.2f, -5.0f);
    glRotatef(30.0f, 0.2f, 1.0f, 0.1f);
    glRasterPos3f(0.37f, 0.61f, 0.23f);
    dump("frustum viewport(10,5,60,50) depthrange(0.1,0.9) glRasterPos3f(0.37, 0.61, 0.23)");
    glRasterPos4f(0.74f, -0.39f, 0.86f, 2.0f);
    dump("frustum glRasterPos4f(0.74, -0.39, 0.86, 2)");
    glRasterPos2i(1, -1);
    dump("frustum glRasterPos2i(1, -1)");
    glRasterPos3d(-1.13, 0.27, -2.41);
    dump("frustum glRasterPos3d(-1.13, 0.27, -2.41)");

    /* Colours latched at glRasterPos. */
    glColor4f(0.9f, 0.3f, 0.2f, 0.7f);
    glSecondaryColor3f(0.15f, 0.35f, 0.55f);
    glRasterPos3f(0.1f, 0.2f, 0.3f);
    dump("glColor4f(0.9,0.3,0.2,0.7) glSecondaryColor3f(0.15,0.35,0.55) then glRasterPos3f");
    glColor4f(0.1f, 0.8f, 0.4f, 0.2f);
    glSecondaryColor3f(0.6f, 0.1f, 0.1f);
    dump("glColor4f / glSecondaryColor3f after glRasterPos (raster colour unchanged)");

    /* Lighting: one positional light. */
    {
        GLfloat lpos[4] = {1.5f, 2.0f, 3.0f, 1.0f};
        GLfloat lamb[4] = {0.1f, 0.1f, 0.1f, 1.0f}, ldif[4] = {0.8f, 0.7f, 0.6f, 1.0f},
                lspec[4] = {0.9f, 0.9f, 0.8f, 1.0f};
        GLfloat mamb[4] = {0.3f, 0.2f, 0.1f, 0.5f}, mdif[4] = {0.5f, 0.4f, 0.3f, 0.45f},
                mspec[4] = {0.4f, 0.5f, 0.6f, 0.9f};
        GLfloat bamb[4] = {0.05f, 0.1f, 0.3f, 1.0f}, bdif[4] = {0.1f, 0.2f, 0.7f, 0.35f};
        GLfloat gamb[4] = {0.05f, 0.05f, 0.05f, 1.0f};
        glPushMatrix();
        glLoadIdentity();
        glLightfv(GL_LIGHT0, GL_POSITION, lpos);
        glPopMatrix();
        glLightfv(GL_LIGHT0, GL_AMBIENT, lamb);
        glLightfv(GL_LIGHT0, GL_DIFFUSE, ldif);
        glLightfv(GL_LIGHT0, GL_SPECULAR, lspec);
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, gamb);
        glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, mamb);
        glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, mdif);
        glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, mspec);
        glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 12.0f);
        glMaterialfv(GL_BACK, GL_AMBIENT, bamb);
        glMaterialfv(GL_BACK, GL_DIFFUSE, bdif);
        /* Mesa 22.3 lights a raster position at its object coordinates
         * (not its eye coordinates, as it lights vertices and as the spec
         * says): light it under an identity modelview, where both agree. */
        glPushMatrix();
        glLoadIdentity();
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glColor4f(0.0f, 0.0f, 1.0f, 1.0f);
        glNormal3f(0.2f, 0.3f, 0.93f);
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
        glRasterPos3f(0.21f, 0.33f, -2.47f);
        dump("lighting, GL_SINGLE_COLOR, glRasterPos3f(0.21, 0.33, -2.47)");
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
        glRasterPos3f(0.21f, 0.33f, -2.47f);
        dump("lighting, GL_SEPARATE_SPECULAR_COLOR, same position");
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
        glNormal3f(-0.1f, -0.2f, -0.97f);
        glRasterPos3f(0.21f, 0.33f, -2.47f);
        dump("two-sided lighting, normal facing away from the light and eye");
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
        glRasterPos3f(0.21f, 0.33f, -2.47f);
        dump("one-sided lighting, same normal");
        glDisable(GL_LIGHTING);
        glPopMatrix();
    }

    /* Raster distance. */
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glColor4f(0.3f, 0.6f, 0.9f, 1.0f);
    glRasterPos3f(0.37f, -0.61f, 1.13f);
    dump("fog, default fog coordinate source, glRasterPos3f(0.37, -0.61, 1.13)");
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
    glFogCoordf(3.5f);
    glRasterPos3f(0.37f, -0.61f, 1.13f);
    dump("fog, GL_FOG_COORDINATE source, glFogCoordf(3.5)");
    glFogCoordf(-1.25f);
    glRasterPos3f(0.37f, -0.61f, 1.13f);
    dump("fog, GL_FOG_COORDINATE source, glFogCoordf(-1.25)");
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FRAGMENT_DEPTH);
    glDisable(GL_FOG);
    glRasterPos3f(-0.37f, 0.61f, -1.13f);
    dump("fog disabled, fragment depth source, glRasterPos3f(-0.37, 0.61, -1.13)");

    /* Texture coordinates. */
    glGenTextures(1, &tex);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glEnable(GL_TEXTURE_2D);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glTranslatef(0.25f, -0.5f, 0.125f);
    glScalef(2.0f, 3.0f, 0.5f);
    glActiveTexture(GL_TEXTURE1);
    glDisable(GL_TEXTURE_2D);
    glLoadIdentity();
    glTranslatef(-0.75f, 0.375f, 1.0f);
    glScalef(0.5f, 4.0f, 2.0f);
    glActiveTexture(GL_TEXTURE0);
    glMatrixMode(GL_MODELVIEW);
    glTexCoord4f(0.3f, 0.4f, 0.5f, 1.5f);
    glMultiTexCoord4f(GL_TEXTURE1, 0.6f, -0.2f, 0.7f, 1.25f);
    glRasterPos3f(0.37f, 0.61f, 0.23f);
    dump("texture matrices on units 0 (enabled) and 1 (disabled), glTexCoord4f(0.3,0.4,0.5,1.5), "
         "glMultiTexCoord4f(1: 0.6,-0.2,0.7,1.25)");
    {
        GLfloat splane[4] = {0.5f, 0.25f, 0.0f, 0.125f}, tplane[4] = {0.0f, -0.75f, 0.5f, 0.3f};
        glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
        glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
        glTexGenfv(GL_S, GL_OBJECT_PLANE, splane);
        glTexGenfv(GL_T, GL_OBJECT_PLANE, tplane);
        glEnable(GL_TEXTURE_GEN_S);
        glEnable(GL_TEXTURE_GEN_T);
        glRasterPos3f(0.37f, 0.61f, 0.23f);
        dump("OBJECT_LINEAR texgen of S and T on unit 0, same position");
        glDisable(GL_TEXTURE_GEN_S);
        glDisable(GL_TEXTURE_GEN_T);
    }
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glActiveTexture(GL_TEXTURE1);
    glLoadIdentity();
    glActiveTexture(GL_TEXTURE0);
    glMatrixMode(GL_MODELVIEW);
    glDisable(GL_TEXTURE_2D);

    /* Invalid raster positions: the other values keep the last valid ones. */
    glColor4f(0.4f, 0.4f, 0.1f, 1.0f);
    glTexCoord2f(0.9f, 0.8f);
    glRasterPos3f(0.11f, 0.12f, 0.13f);
    dump("valid position before the clipping cases");
    glColor4f(0.7f, 0.1f, 0.6f, 1.0f);
    glTexCoord2f(0.1f, 0.2f);
    glRasterPos3f(30.0f, 0.12f, 0.13f);
    dump("glRasterPos3f(30, 0.12, 0.13): outside the view volume");
    glRasterPos3f(0.11f, 0.12f, 0.13f);
    dump("valid again");
    {
        GLdouble plane[4] = {1.0, 0.0, 0.0, -0.05};
        glClipPlane(GL_CLIP_PLANE0, plane);
        glEnable(GL_CLIP_PLANE0);
        glColor4f(0.2f, 0.9f, 0.9f, 1.0f);
        glRasterPos3f(0.37f, 0.05f, 0.05f);
        dump("user plane x >= 0.05 (object), glRasterPos3f(0.37, 0.05, 0.05): inside");
        glRasterPos3f(-0.37f, 0.05f, 0.05f);
        dump("user plane, glRasterPos3f(-0.37, 0.05, 0.05): outside");
        glDisable(GL_CLIP_PLANE0);
    }
    glRasterPos3f(0.11f, 0.12f, 0.13f);
    ortho_pixels();
    glRasterPos4f(20.37f, 10.61f, 0.2f, -1.0f);
    dump("ortho glRasterPos4f(20.37, 10.61, 0.2, -1): w < 0");
    glRasterPos4f(-20.37f, -10.61f, -0.2f, -1.0f);
    dump("ortho glRasterPos4f(-20.37, -10.61, -0.2, -1): w < 0, -(x, y, z) inside");

    /* glWindowPos. Viewport (10, 5, 60, 50), depth range 0.2 .. 0.6. */
    glDepthRange(0.2, 0.6);
    glColor4f(0.35f, 0.45f, 0.55f, 0.65f);
    glSecondaryColor3f(0.05f, 0.15f, 0.25f);
    glWindowPos2f(12.37f, 9.61f);
    dump("glWindowPos2f(12.37, 9.61)");
    glWindowPos3f(14.37f, 11.61f, 0.25f);
    dump("glWindowPos3f(14.37, 11.61, 0.25) depthrange(0.2,0.6)");
    glWindowPos2i(-7, 130);
    dump("glWindowPos2i(-7, 130) (outside the window: still valid)");
    {
        GLfloat wv[3] = {3.37f, 4.61f, 0.75f};
        glWindowPos3fv(wv);
        dump("glWindowPos3fv(3.37, 4.61, 0.75)");
    }
    glWindowPos3d(5.37, 6.61, 1.5);
    dump("glWindowPos3d(5.37, 6.61, 1.5) (z clamped)");
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glWindowPos3f(15.37f, 16.61f, 0.4f);
    dump("glWindowPos3f(15.37, 16.61, 0.4) with lighting on");
    glDisable(GL_LIGHTING);
    glWindowPos3f(15.37f, 16.61f, 0.4f);
    dump("glWindowPos3f(15.37, 16.61, 0.4) with lighting off");
    glEnable(GL_FOG);
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
    glFogCoordf(2.75f);
    glWindowPos2f(18.37f, 19.61f);
    dump("glWindowPos2f with GL_FOG_COORDINATE source, glFogCoordf(2.75)");
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FRAGMENT_DEPTH);
    glWindowPos2f(18.37f, 19.61f);
    dump("glWindowPos2f with fragment depth fog source");
    glDisable(GL_FOG);
    glEnable(GL_TEXTURE_2D);
    glMatrixMode(GL_TEXTURE);
    glTranslatef(0.5f, 0.25f, 0.0f);
    glScalef(2.0f, 2.0f, 2.0f);
    glMatrixMode(GL_MODELVIEW);
    glTexCoord4f(0.3f, 0.4f, 0.5f, 1.5f);
    glMultiTexCoord4f(GL_TEXTURE1, 0.6f, -0.2f, 0.7f, 1.25f);
    glWindowPos2f(20.37f, 21.61f);
    dump("glWindowPos2f with a texture matrix on unit 0");
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glDisable(GL_TEXTURE_2D);

    /* glBitmap advances a valid position, not an invalid one. */
    glWindowPos3f(20.37f, 30.61f, 0.3f);
    glBitmap(0, 0, 0.0f, 0.0f, 5.5f, -3.25f, NULL);
    dump("glWindowPos3f(20.37, 30.61, 0.3) then glBitmap(0,0,0,0,5.5,-3.25,NULL)");
    glBitmap(0, 0, 0.0f, 0.0f, 5.5f, -3.25f, NULL);
    dump("second glBitmap");
    glRasterPos4f(20.37f, 10.61f, 0.2f, -1.0f);
    glBitmap(0, 0, 0.0f, 0.0f, 5.5f, -3.25f, NULL);
    dump("invalid position then glBitmap (no advance, still invalid)");
    log_error("glBitmap errors");

    /* glPushAttrib(GL_CURRENT_BIT). */
    glColor4f(0.2f, 0.3f, 0.4f, 0.5f);
    glRasterPos3f(40.37f, 30.61f, 0.25f);
    glPushAttrib(GL_CURRENT_BIT);
    glColor4f(0.8f, 0.7f, 0.6f, 0.5f);
    glRasterPos3f(60.37f, 50.61f, -0.25f);
    dump("inside glPushAttrib(GL_CURRENT_BIT), glRasterPos3f(60.37, 50.61, -0.25)");
    glPopAttrib();
    dump("after glPopAttrib: glRasterPos3f(40.37, 30.61, 0.25) restored");
    glPushAttrib(GL_CURRENT_BIT);
    glRasterPos3f(400.0f, 30.61f, 0.25f);
    dump("inside glPushAttrib, invalid position");
    glPopAttrib();
    dump("after glPopAttrib: valid again");

    /* A display list. */
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glRasterPos3f(71.37f, 61.61f, 0.55f);
    glEndList();
    glRasterPos2f(5.37f, 5.61f);
    dump("after glNewList/glEndList (not executed), glRasterPos2f(5.37, 5.61)");
    glColor4f(0.9f, 0.1f, 0.1f, 1.0f);
    glCallList(list);
    dump("glCallList: glRasterPos3f(71.37, 61.61, 0.55)");
    glDeleteLists(list, 1);

    /* Selection. */
    glDepthRange(0.0, 1.0);
    glSelectBuffer(64, g_sel);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(5);
    glRasterPos3f(20.37f, 10.61f, 0.3f);
    hits = glRenderMode(GL_RENDER);
    log_hits("select: glRasterPos3f(20.37, 10.61, 0.3) inside", hits);
    memset(g_sel, 0, sizeof g_sel);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(6);
    glRasterPos3f(-20.37f, 10.61f, 0.3f);
    hits = glRenderMode(GL_RENDER);
    log_hits("select: glRasterPos3f(-20.37, 10.61, 0.3) outside", hits);
    memset(g_sel, 0, sizeof g_sel);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(7);
    glRasterPos3f(20.37f, 10.61f, 0.3f);
    glPushName(8);
    glRasterPos3f(30.37f, 12.61f, -0.5f);
    glRasterPos3f(31.37f, 13.61f, 0.7f);
    hits = glRenderMode(GL_RENDER);
    log_hits("select: two names, three positions", hits);
    memset(g_sel, 0, sizeof g_sel);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(9);
    glWindowPos3f(20.37f, 10.61f, 0.4f);
    hits = glRenderMode(GL_RENDER);
    log_hits("select: glWindowPos3f(20.37, 10.61, 0.4)", hits);
    dump("after selection mode");

    /* Errors inside glBegin/glEnd. */
    glGetError();
    glRasterPos2f(10.37f, 10.61f);
    glBegin(GL_POINTS);
    glRasterPos2f(50.37f, 40.61f);
    glEnd();
    log_error("glRasterPos2f inside glBegin/glEnd");
    dump("after the glRasterPos2f inside glBegin/glEnd");
    glBegin(GL_POINTS);
    glWindowPos2f(50.37f, 40.61f);
    glEnd();
    log_error("glWindowPos2f inside glBegin/glEnd");
    dump("after the glWindowPos2f inside glBegin/glEnd");
    log_error("end");
    return test_finish();
}
