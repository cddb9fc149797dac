/* glColorMaterial: each of the five modes (GL_AMBIENT, GL_DIFFUSE,
 * GL_SPECULAR, GL_EMISSION, GL_AMBIENT_AND_DIFFUSE; columns left to right)
 * with each face (GL_FRONT, GL_BACK, GL_FRONT_AND_BACK; rows bottom to top)
 * under two-sided lighting. Each 32x32 panel holds a front-facing patch
 * (left) and a back-facing patch (right), finely tessellated triangle strips
 * with unit normals bulging like a dome; the materials are reset before each
 * panel, since the tracked parameter keeps the last colour. The lit alpha is
 * the diffuse alpha, so it follows the colour only in the DIFFUSE modes.
 * Rows GL_FRONT and GL_FRONT_AND_BACK use per-vertex glColor4f (alpha too);
 * row GL_BACK uses one glColor4f per panel, set after glColorMaterial and
 * glEnable. The log has glGetMaterialfv of the tracked parameter for both
 * faces after a glColor4f with GL_COLOR_MATERIAL on, after glEnable and
 * after glColorMaterial changes the mode while enabled, and after it is
 * disabled, plus GL_COLOR_MATERIAL_FACE/PARAMETER.
 *
 * Mesa 22 gets two cases wrong, so the test avoids them: with
 * glColorMaterial(GL_BACK, mode) and colours that vary per vertex, the
 * back ambient, diffuse and specular take only the red channel of the colour
 * (green and blue are 0 in softpipe, 1 in llvmpipe; GL_EMISSION and
 * GL_FRONT_AND_BACK are right); and glEnable(GL_COLOR_MATERIAL) or
 * glColorMaterial does not copy the current colour into the material when
 * that colour has not changed since it was last flushed (so each panel sets
 * a new colour after enabling). */
#include "common.h"

static void setv(GLfloat *v, float a, float b, float c, float d)
{
    v[0] = a;
    v[1] = b;
    v[2] = c;
    v[3] = d;
}

static void reset_materials(void)
{
    GLfloat v[4];
    setv(v, 0.1f, 0.1f, 0.1f, 1.0f);
    glMaterialfv(GL_FRONT, GL_AMBIENT, v);
    setv(v, 0.3f, 0.3f, 0.3f, 1.0f);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, v);
    setv(v, 0.3f, 0.3f, 0.3f, 1.0f);
    glMaterialfv(GL_FRONT, GL_SPECULAR, v);
    setv(v, 0.0f, 0.0f, 0.0f, 1.0f);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, v);
    setv(v, 0.05f, 0.1f, 0.05f, 1.0f);
    glMaterialfv(GL_BACK, GL_AMBIENT, v);
    setv(v, 0.1f, 0.3f, 0.1f, 1.0f);
    glMaterialfv(GL_BACK, GL_DIFFUSE, v);
    setv(v, 0.1f, 0.1f, 0.4f, 1.0f);
    glMaterialfv(GL_BACK, GL_SPECULAR, v);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 12.0f);
}

/* Colour of a patch vertex at (u, v) in [0, 1]^2. */
static void vcolor(float u, float v)
{
    glColor4f(0.15f + 0.8f * u, 0.9f - 0.75f * v, 0.3f + 0.6f * u * v, 0.45f + 0.5f * v);
}

/* A patch over x in [x0, x0 + 0.9], y in [-0.9, 0.9]; back = 1 winds it
 * clockwise and flips the normals, so that the reversed normal of the back
 * face bulges towards the viewer; colors = 1 gives each vertex a colour. */
static void patch(float x0, int back, int colors)
{
    const int n = 10;
    int i, j, k;
    for (j = 0; j < n; j++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (i = 0; i <= n; i++) {
            for (k = 0; k < 2; k++) {
                int jj = back ? j + k : j + 1 - k;
                float u = (float)i / n, v = (float)jj / n;
                float x = x0 + 0.9f * u + 0.0031f, y = -0.9f + 1.8f * v + 0.0017f;
                float nx = 0.8f * (2.0f * u - 1.0f), ny = 0.8f * (2.0f * v - 1.0f);
                float s = 1.0f / sqrtf(nx * nx + ny * ny + 1.0f);
                if (back)
                    s = -s;
                glNormal3f(nx * s, ny * s, s);
                if (colors)
                    vcolor(u, v);
                glVertex2f(x, y);
            }
        }
        glEnd();
    }
}

static const char *mode_name(GLenum m)
{
    switch (m) {
    case GL_AMBIENT: return "GL_AMBIENT";
    case GL_DIFFUSE: return "GL_DIFFUSE";
    case GL_SPECULAR: return "GL_SPECULAR";
    case GL_EMISSION: return "GL_EMISSION";
    case GL_AMBIENT_AND_DIFFUSE: return "GL_AMBIENT_AND_DIFFUSE";
    case GL_FRONT: return "GL_FRONT";
    case GL_BACK: return "GL_BACK";
    case GL_FRONT_AND_BACK: return "GL_FRONT_AND_BACK";
    default: return "?";
    }
}

static void log_material(const char *label, GLenum face, GLenum pname)
{
    GLfloat v[4];
    char buf[160];
    setv(v, -1, -1, -1, -1);
    glGetMaterialfv(face, pname == GL_AMBIENT_AND_DIFFUSE ? GL_DIFFUSE : pname, v);
    snprintf(buf, sizeof buf, "%s %s %s", label, mode_name(face), mode_name(pname));
    log_floats(buf, v, 4);
    if (pname == GL_AMBIENT_AND_DIFFUSE) {
        glGetMaterialfv(face, GL_AMBIENT, v);
        snprintf(buf, sizeof buf, "%s %s GL_AMBIENT", label, mode_name(face));
        log_floats(buf, v, 4);
    }
}

int main(int argc, char **argv)
{
    static const GLenum modes[5] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION,
                                    GL_AMBIENT_AND_DIFFUSE};
    static const GLenum faces[3] = {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK};
    static const GLfloat back_colors[5][4] = {{0.9f, 0.3f, 0.2f, 0.7f}, {0.2f, 0.8f, 0.4f, 0.6f},
                                              {0.3f, 0.4f, 0.9f, 0.8f}, {0.8f, 0.7f, 0.1f, 0.9f},
                                              {0.6f, 0.2f, 0.8f, 0.5f}};
    GLfloat v[4];
    GLint iv[2];
    int m, f;
    test_init(argc, argv, 160, 96);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    setv(v, 0.3f, 0.4f, 1.0f, 0.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, v);
    setv(v, 0.5f, 0.5f, 0.5f, 1.0f);
    glLightfv(GL_LIGHT0, GL_AMBIENT, v);
    setv(v, 0.8f, 0.8f, 0.8f, 1.0f);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, v);
    setv(v, 1.0f, 1.0f, 1.0f, 1.0f);
    glLightfv(GL_LIGHT0, GL_SPECULAR, v);
    glEnable(GL_LIGHT0);

    glGetIntegerv(GL_COLOR_MATERIAL_FACE, iv);
    glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER, iv + 1);
    log_printf("initial GL_COLOR_MATERIAL_FACE %s GL_COLOR_MATERIAL_PARAMETER %s\n",
               mode_name((GLenum)iv[0]), mode_name((GLenum)iv[1]));
    log_printf("GL_COLOR_MATERIAL enabled: %d\n", (int)glIsEnabled(GL_COLOR_MATERIAL));

    for (f = 0; f < 3; f++) {
        for (m = 0; m < 5; m++) {
            glViewport(m * 32, f * 32, 32, 32);
            glMatrixMode(GL_PROJECTION);
            glLoadIdentity();
            glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
            glMatrixMode(GL_MODELVIEW);
            glLoadIdentity();
            glColor4f(0.5f, 0.5f, 0.5f, 1.0f);
            reset_materials();
            glColorMaterial(faces[f], modes[m]);
            glEnable(GL_COLOR_MATERIAL);
            if (faces[f] == GL_BACK) {
                glColor4f(back_colors[m][0], back_colors[m][1], back_colors[m][2], back_colors[m][3]);
                patch(-0.97f, 0, 0);
                patch(0.07f, 1, 0);
            } else {
                patch(-0.97f, 0, 1);
                patch(0.07f, 1, 1);
            }
            glColor4f(0.25f, 0.5f, 0.75f, 0.625f);
            log_material("after glColor4f:", GL_FRONT, modes[m]);
            log_material("after glColor4f:", GL_BACK, modes[m]);
            glDisable(GL_COLOR_MATERIAL);
        }
    }
    glGetIntegerv(GL_COLOR_MATERIAL_FACE, iv);
    glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER, iv + 1);
    log_printf("GL_COLOR_MATERIAL_FACE %s GL_COLOR_MATERIAL_PARAMETER %s\n",
               mode_name((GLenum)iv[0]), mode_name((GLenum)iv[1]));

    /* The tracked parameter takes the current colour when GL_COLOR_MATERIAL
     * is enabled and when glColorMaterial changes it while enabled; after
     * glDisable the material keeps its value. */
    reset_materials();
    glColor4f(0.125f, 0.25f, 0.375f, 0.5f);
    glColorMaterial(GL_FRONT, GL_EMISSION);
    log_material("before glEnable:", GL_FRONT, GL_EMISSION);
    glEnable(GL_COLOR_MATERIAL);
    log_material("after glEnable:", GL_FRONT, GL_EMISSION);
    glColor4f(0.75f, 0.5f, 0.25f, 1.0f);
    glColorMaterial(GL_BACK, GL_SPECULAR);
    log_material("after glColorMaterial(GL_BACK, GL_SPECULAR):", GL_BACK, GL_SPECULAR);
    /* (The front emission is not logged here: Mesa applies a glColor made
     * outside glBegin/glEnd to the tracked material only at its next flush,
     * so after the glColorMaterial switch it still shows the older colour;
     * the spec has the material follow the colour at once.) */
    glDisable(GL_COLOR_MATERIAL);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    log_material("after glDisable and glColor4f:", GL_BACK, GL_SPECULAR);
    glGetFloatv(GL_CURRENT_COLOR, v);
    log_floats("GL_CURRENT_COLOR", v, 4);
    log_printf("GL_COLOR_MATERIAL enabled: %d\n", (int)glIsEnabled(GL_COLOR_MATERIAL));
    log_error("error");
    finish_frame();
    return test_finish();
}
