/*
 * tex_shadowmap.c: shadows from a depth texture (ARB_depth_texture and
 * ARB_shadow, core in OpenGL 1.4).
 *
 * A point is in shadow when something lies between it and the light. A
 * shadow map answers that with one extra rendering:
 *   pass 1  render the scene FROM THE LIGHT and keep only the depth buffer:
 *           each texel holds the distance (as window z in [0,1]) to the
 *           nearest surface the light sees in that direction. It is copied
 *           into a texture with glCopyTexImage2D(..., GL_DEPTH_COMPONENT).
 *   pass 2  render the scene from the camera, and for every fragment
 *           compute where it lies in the light's view: the texture matrix
 *           of eye-linear texgen is bias * light projection * light view,
 *           so (s, t) / q is the texel the light would have stored for
 *           this point and r / q its own depth from the light. With
 *             GL_TEXTURE_COMPARE_MODE = GL_COMPARE_R_TO_TEXTURE,
 *             GL_TEXTURE_COMPARE_FUNC = GL_LEQUAL
 *           the texture lookup returns 1 when r <= stored depth (lit) and 0
 *           when something nearer to the light was stored (in shadow).
 * Fixed-function lighting cannot use that result per light, so the lit
 * picture is made of two camera passes: first the whole scene with only
 * ambient light; then, with the light on, again with the shadow test
 * returned in alpha (GL_DEPTH_TEXTURE_MODE = GL_ALPHA) and the alpha test
 * keeping only fragments with alpha 1 -- the lit ones -- and glDepthFunc
 * GL_LEQUAL so that they replace the ambient ones at the same depth.
 * glPolygonOffset in pass 1 pushes the stored depths slightly away from
 * the light, so that a lit surface does not shadow itself ("acne").
 *
 * Left: the scene (a floor, a box, two spheres and a column under a light
 * above left). Right: the shadow map itself, drawn as a grey image
 * (white = far from the light).
 *
 *   ./tex_shadowmap [out.png]
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include "png_write.h"

#define W 960
#define H 540
#define SCENE_W 720
#define MAP 512 /* shadow map size (fits in the window for pass 1) */

static const GLfloat light_pos[4] = {-4.0f, 7.0f, 3.0f, 1.0f};

static void box(float x0, float y0, float z0, float x1, float y1, float z1)
{
    glBegin(GL_QUADS);
    glNormal3f(0, 0, 1);  glVertex3f(x0, y0, z1); glVertex3f(x1, y0, z1); glVertex3f(x1, y1, z1); glVertex3f(x0, y1, z1);
    glNormal3f(0, 0, -1); glVertex3f(x1, y0, z0); glVertex3f(x0, y0, z0); glVertex3f(x0, y1, z0); glVertex3f(x1, y1, z0);
    glNormal3f(-1, 0, 0); glVertex3f(x0, y0, z0); glVertex3f(x0, y0, z1); glVertex3f(x0, y1, z1); glVertex3f(x0, y1, z0);
    glNormal3f(1, 0, 0);  glVertex3f(x1, y0, z1); glVertex3f(x1, y0, z0); glVertex3f(x1, y1, z0); glVertex3f(x1, y1, z1);
    glNormal3f(0, 1, 0);  glVertex3f(x0, y1, z1); glVertex3f(x1, y1, z1); glVertex3f(x1, y1, z0); glVertex3f(x0, y1, z0);
    glNormal3f(0, -1, 0); glVertex3f(x0, y0, z0); glVertex3f(x1, y0, z0); glVertex3f(x1, y0, z1); glVertex3f(x0, y0, z1);
    glEnd();
}

/* The whole scene in world coordinates. */
static void scene(GLUquadric *q)
{
    /* Floor, finely divided so the (per-vertex) lighting varies smoothly. */
    glColor3f(0.8f, 0.78f, 0.7f);
    glNormal3f(0.0f, 1.0f, 0.0f);
    for (int j = 0; j < 20; j++) {
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= 20; i++) {
            glVertex3f(-6.0f + 0.6f * i, 0.0f, -6.0f + 0.6f * (j + 1));
            glVertex3f(-6.0f + 0.6f * i, 0.0f, -6.0f + 0.6f * j);
        }
        glEnd();
    }
    glColor3f(0.85f, 0.35f, 0.25f);
    box(-1.6f, 0.0f, -1.2f, -0.2f, 1.4f, 0.2f);
    glColor3f(0.3f, 0.5f, 0.9f);
    glPushMatrix();
    glTranslatef(1.2f, 0.8f, 0.6f);
    gluSphere(q, 0.8, 48, 32);
    glPopMatrix();
    glColor3f(0.4f, 0.8f, 0.4f);
    glPushMatrix();
    glTranslatef(0.3f, 1.9f, -1.8f);
    gluSphere(q, 0.5, 40, 24);
    glPopMatrix();
    glColor3f(0.9f, 0.8f, 0.3f);
    glPushMatrix();
    glTranslatef(2.4f, 0.0f, -2.0f);
    glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
    gluCylinder(q, 0.35, 0.35, 2.6, 32, 8);
    glTranslatef(0.0f, 0.0f, 2.6f);
    gluDisk(q, 0.0, 0.35, 32, 1);
    glPopMatrix();
}

static void light_view(void)
{
    gluPerspective(60.0, 1.0, 4.0, 20.0);
    gluLookAt(light_pos[0], light_pos[1], light_pos[2], 0.3, 0.0, -0.8, 0.0, 1.0, 0.0);
}

static void camera(void)
{
    glViewport(0, 0, SCENE_W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)SCENE_W / H, 1.0, 40.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(3.5, 5.0, 8.0, 0.2, 0.6, -0.6, 0.0, 1.0, 0.0);
}

int main(int argc, char **argv)
{
    const char *out = argc > 1 ? argv[1] : "tex_shadowmap.png";
    static unsigned char framebuffer[W * H * 4];
    static unsigned char pixels[W * H * 4];
    GLfloat m[16], rows[4][4];
    GLuint shadow;
    GLUquadric *q;

    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, framebuffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "tex_shadowmap: cannot create an OSMesa context\n");
        return 1;
    }
    q = gluNewQuadric();
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);

    /* ---- Pass 1: depth from the light. ---- */
    glViewport(0, 0, MAP, MAP);
    glClear(GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    light_view(); /* projection and view together on the modelview stack */
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE); /* depth only */
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(2.0f, 4.0f);
    scene(q);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);

    glGenTextures(1, &shadow);
    glBindTexture(GL_TEXTURE_2D, shadow);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 0, 0, MAP, MAP, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);

    /* The texture matrix as four eye-linear planes: the rows of
     * bias (x/2 + 1/2 in x, y and z) * light projection * light view. */
    glLoadIdentity();
    glTranslatef(0.5f, 0.5f, 0.5f);
    glScalef(0.5f, 0.5f, 0.5f);
    light_view();
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++)
            rows[r][c] = m[c * 4 + r];

    glClearColor(0.15f, 0.17f, 0.22f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    /* ---- Pass 2a: ambient light only. ---- */
    camera();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL); /* glColor sets ambient and diffuse */
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos); /* under the camera view: world */
    {
        GLfloat dim[4] = {0.25f, 0.25f, 0.3f, 1.0f}, black[4] = {0, 0, 0, 1};
        GLfloat white[4] = {1.0f, 1.0f, 0.95f, 1.0f};
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, dim);
        glLightfv(GL_LIGHT0, GL_AMBIENT, black);
        glLightfv(GL_LIGHT0, GL_DIFFUSE, black);
        scene(q);

        /* ---- Pass 2b: the light on, only where the shadow test passes. ---- */
        glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
        static const GLenum coords[4] = {GL_S, GL_T, GL_R, GL_Q};
        static const GLenum caps[4] = {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R,
                                       GL_TEXTURE_GEN_Q};
        for (int i = 0; i < 4; i++) {
            /* Given under the camera's view matrix, the planes are taken
             * back to world coordinates (multiplied by its inverse). */
            glTexGeni(coords[i], GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
            glTexGenfv(coords[i], GL_EYE_PLANE, rows[i]);
            glEnable(caps[i]);
        }
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
        glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_ALPHA);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE); /* alpha = 1 * result */
        glEnable(GL_TEXTURE_2D);
        glAlphaFunc(GL_GEQUAL, 0.99f);
        glEnable(GL_ALPHA_TEST);
        glDepthFunc(GL_LEQUAL);
        scene(q);
        glDepthFunc(GL_LESS);
        glDisable(GL_ALPHA_TEST);
        for (int i = 0; i < 4; i++)
            glDisable(caps[i]);
        glDisable(GL_LIGHTING);
    }

    /* ---- The shadow map as a picture: no comparison, depth as luminance. ---- */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_NONE);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_LUMINANCE);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glViewport(SCENE_W, 0, W - SCENE_W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, W - SCENE_W, 0.0, H, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_DEPTH_TEST);
    {
        float x0 = 10.0f, y0 = (H - 220.0f) / 2.0f, s = 220.0f;
        glBegin(GL_QUADS);
        glTexCoord2f(0.0f, 0.0f); glVertex2f(x0, y0);
        glTexCoord2f(1.0f, 0.0f); glVertex2f(x0 + s, y0);
        glTexCoord2f(1.0f, 1.0f); glVertex2f(x0 + s, y0 + s);
        glTexCoord2f(0.0f, 1.0f); glVertex2f(x0, y0 + s);
        glEnd();
    }
    glDisable(GL_TEXTURE_2D);

    glFinish();
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    gluDeleteQuadric(q);
    OSMesaDestroyContext(ctx);
    return png_write_rgba(out, W, H, pixels, 1) == 0 ? 0 : 1;
}
