/* The accumulation buffer (16 bits per channel, OSMesaCreateContextExt with
 * accumBits 16). Top left: motion blur, ten frames of a moving triangle
 * accumulated with GL_ACCUM 0.1, then GL_RETURN 1.0. Top right: jittered
 * antialiasing, eight sub-pixel offsets of a triangle and a thin quad with
 * GL_ACCUM 1/8. Bottom left: depth of field, six renders of three quads at
 * different depths with the eye moved around a focal plane. Bottom right:
 * GL_LOAD, GL_MULT, GL_ADD, a negative GL_ACCUM, GL_RETURN 2.0 clamping,
 * GL_RETURN through the colour mask, glAccum and glClear(GL_ACCUM_BUFFER_BIT)
 * inside the scissor box only. Errors, GL_ACCUM_CLEAR_VALUE, the bits,
 * GL_ACCUM_BUFFER_BIT and display lists are logged, and a context without
 * an accumulation buffer. */
#include "common.h"

static void box(int x, int y, int w, int h)
{
    glScissor(x, y, w, h);
    glViewport(x, y, w, h);
}

static void motion_frame(float t)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.8f, 0.2f);
    glVertex2f(-0.83f + t, -0.61f);
    glColor3f(0.2f, 0.9f, 1.0f);
    glVertex2f(-0.31f + t, -0.47f);
    glColor3f(1.0f, 0.3f, 0.7f);
    glVertex2f(-0.62f + t, 0.71f);
    glEnd();
}

static void aa_frame(float dx, float dy, float px)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glTranslatef(dx * px, dy * px, 0.0f);
    glMatrixMode(GL_MODELVIEW);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_TRIANGLES);
    glVertex2f(-0.91f, -0.87f);
    glVertex2f(0.83f, -0.52f);
    glVertex2f(-0.44f, 0.89f);
    glEnd();
    glColor3f(0.2f, 1.0f, 0.3f);
    glBegin(GL_QUADS);
    glVertex2f(0.41f, 0.13f);
    glVertex2f(0.93f, 0.71f);
    glVertex2f(0.9f, 0.74f);
    glVertex2f(0.38f, 0.16f);
    glEnd();
}

static void dof_frame(float ex, float ey)
{
    int i;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 20.0);
    /* The eye moves by (ex, ey); the frustum is sheared so that the plane at
     * distance 4 stays put (the focal plane). */
    glLoadIdentity();
    glFrustum(-0.5 - ex / 4.0, 0.5 - ex / 4.0, -0.5 - ey / 4.0, 0.5 - ey / 4.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(-ex, -ey, 0.0f);
    for (i = 0; i < 3; i++) {
        float z = -2.5f - 1.5f * i, x = -0.9f + 0.9f * i;
        glColor3f(i == 0 ? 1.0f : 0.2f, i == 1 ? 1.0f : 0.3f, i == 2 ? 1.0f : 0.2f);
        glBegin(GL_QUADS);
        glVertex3f(x - 0.43f, -0.61f, z);
        glVertex3f(x + 0.47f, -0.61f, z);
        glVertex3f(x + 0.47f, 0.63f, z);
        glVertex3f(x - 0.43f, 0.63f, z);
        glEnd();
    }
}

static void ramp(void)
{
    glBegin(GL_QUADS);
    glColor3f(0.0f, 0.3f, 1.0f);
    glVertex2f(-1.0f, -1.0f);
    glColor3f(1.0f, 0.3f, 0.5f);
    glVertex2f(1.0f, -1.0f);
    glVertex2f(1.0f, 1.0f);
    glColor3f(0.0f, 0.3f, 1.0f);
    glVertex2f(-1.0f, 1.0f);
    glEnd();
}

int main(int argc, char **argv)
{
    static const float jitter[8][2] = {{-0.334f, 0.127f}, {0.159f, -0.347f}, {0.372f, 0.231f}, {-0.118f, -0.409f},
                                        {0.053f, 0.412f}, {-0.421f, -0.192f}, {0.268f, -0.046f}, {-0.205f, 0.318f}};
    static const float eye[6][2] = {{0.06f, 0.0f}, {0.03f, 0.052f}, {-0.03f, 0.052f}, {-0.06f, 0.0f}, {-0.03f, -0.052f}, {0.03f, -0.052f}};
    GLint bits[4];
    GLfloat cv[4];
    GLuint list;
    int i;
    OSMesaContext plain;
    unsigned char *pbuf;

    test_init_buffers(argc, argv, 128, 128, 24, 8, 16);
    glGetIntegerv(GL_ACCUM_RED_BITS, bits);
    glGetIntegerv(GL_ACCUM_GREEN_BITS, bits + 1);
    glGetIntegerv(GL_ACCUM_BLUE_BITS, bits + 2);
    glGetIntegerv(GL_ACCUM_ALPHA_BITS, bits + 3);
    log_printf("accumulation bits: %d %d %d %d\n", bits[0], bits[1], bits[2], bits[3]);
    glGetFloatv(GL_ACCUM_CLEAR_VALUE, cv);
    log_floats("initial clear value", cv, 4);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);

    /* Motion blur. */
    box(0, 64, 64, 64);
    glClear(GL_ACCUM_BUFFER_BIT);
    for (i = 0; i < 10; i++) {
        motion_frame(0.113f * i);
        glAccum(GL_ACCUM, 0.1f);
    }
    glAccum(GL_RETURN, 1.0f);

    /* Jittered antialiasing. */
    box(64, 64, 64, 64);
    for (i = 0; i < 8; i++) {
        aa_frame(jitter[i][0], jitter[i][1], 2.0f / 64.0f);
        glAccum(i == 0 ? GL_LOAD : GL_ACCUM, 0.125f);
    }
    glAccum(GL_RETURN, 1.0f);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);

    /* Depth of field. */
    glEnable(GL_DEPTH_TEST);
    box(0, 0, 64, 64);
    glClearAccum(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_ACCUM_BUFFER_BIT);
    for (i = 0; i < 6; i++) {
        dof_frame(eye[i][0], eye[i][1]);
        glAccum(GL_ACCUM, 1.0f / 6.0f);
    }
    glAccum(GL_RETURN, 1.0f);
    glDisable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* Operations, each in a band of the bottom right quarter. */
    box(64, 0, 64, 64);
    glClear(GL_COLOR_BUFFER_BIT);
    ramp();
    /* Band 1 (rows 0-9): LOAD 0.5, MULT 0.5, RETURN 4 (= the ramp). */
    glScissor(64, 0, 64, 10);
    glAccum(GL_LOAD, 0.5f);
    glAccum(GL_MULT, 0.5f);
    glAccum(GL_RETURN, 4.0f);
    /* Band 2 (10-19): LOAD 0.25, ADD 0.1, RETURN 1.0 (0.25 c + 0.1). */
    glScissor(64, 10, 64, 10);
    glAccum(GL_LOAD, 0.25f);
    glAccum(GL_ADD, 0.1f);
    glAccum(GL_RETURN, 1.0f);
    /* Band 3 (20-29): LOAD 1, ACCUM -0.5, RETURN 2.0 (the ramp again). */
    glScissor(64, 20, 64, 10);
    glAccum(GL_LOAD, 1.0f);
    glAccum(GL_ACCUM, -0.5f);
    glAccum(GL_RETURN, 2.0f);
    /* Band 4 (30-39): LOAD 1, RETURN 2.0: clamps at 1. */
    glScissor(64, 30, 64, 10);
    glAccum(GL_LOAD, 1.0f);
    glAccum(GL_RETURN, 2.0f);
    /* Band 5 (40-49): the accumulation buffer cleared to a colour inside a
     * smaller scissor box (x 80..111), returned over the whole band through a
     * colour mask without green: red and blue from the accumulation buffer,
     * green as it was. */
    glScissor(64, 40, 64, 10);
    glAccum(GL_LOAD, 1.0f);
    glClearAccum(0.9f, 0.1f, -0.4f, 0.7f);
    glScissor(80, 40, 32, 10);
    glClear(GL_ACCUM_BUFFER_BIT);
    glScissor(64, 40, 64, 10);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
    glAccum(GL_RETURN, 1.0f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    /* Band 6 (50-63): glAccum from a display list, with a drawing between
     * LOAD and RETURN that the RETURN overwrites. */
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glAccum(GL_LOAD, 0.7f);
    glAccum(GL_MULT, 1.3f);
    glEndList();
    glScissor(64, 50, 64, 14);
    glCallList(list);
    glColor3f(1.0f, 1.0f, 1.0f);
    glRectf(-0.5f, 0.6f, 0.5f, 1.0f);
    glAccum(GL_RETURN, 1.1f);
    glDisable(GL_SCISSOR_TEST);
    glViewport(0, 0, 128, 128);
    log_error("after the scenes");

    /* State and errors. */
    glGetFloatv(GL_ACCUM_CLEAR_VALUE, cv);
    log_floats("clear value", cv, 4);
    glClearAccum(2.0f, -3.0f, 0.25f, -0.5f);
    glGetFloatv(GL_ACCUM_CLEAR_VALUE, cv);
    log_floats("clamped clear value", cv, 4);
    glPushAttrib(GL_ACCUM_BUFFER_BIT);
    glClearAccum(0.5f, 0.5f, 0.5f, 0.5f);
    glPopAttrib();
    glGetFloatv(GL_ACCUM_CLEAR_VALUE, cv);
    log_floats("after GL_ACCUM_BUFFER_BIT pop", cv, 4);
    glNewList(list, GL_COMPILE);
    glClearAccum(0.125f, 0.25f, 0.375f, 0.5f);
    glEndList();
    glGetFloatv(GL_ACCUM_CLEAR_VALUE, cv);
    log_floats("after compiling glClearAccum", cv, 4);
    glCallList(list);
    glGetFloatv(GL_ACCUM_CLEAR_VALUE, cv);
    log_floats("after calling it", cv, 4);
    log_error("no error so far");
    glAccum(0x1234, 1.0f);
    log_error("bad operation");
    glAccum(GL_ACCUM_BUFFER_BIT, 1.0f);
    log_error("GL_ACCUM_BUFFER_BIT as operation");
    glBegin(GL_POINTS);
    glAccum(GL_LOAD, 1.0f);
    glEnd();
    log_error("glAccum inside glBegin");
    glBegin(GL_POINTS);
    glClearAccum(0.0f, 0.0f, 0.0f, 0.0f);
    glEnd();
    log_error("glClearAccum inside glBegin");
    finish_frame();

    /* Without an accumulation buffer. */
    plain = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    pbuf = (unsigned char *)malloc(16 * 16 * 4);
    if (!plain || !pbuf || !OSMesaMakeCurrent(plain, pbuf, GL_UNSIGNED_BYTE, 16, 16))
        die("second context");
    glGetIntegerv(GL_ACCUM_RED_BITS, bits);
    log_printf("no accumulation buffer: bits %d\n", bits[0]);
    glAccum(GL_LOAD, 1.0f);
    log_error("glAccum");
    glAccum(0x1234, 1.0f);
    log_error("glAccum with a bad operation");
    glClearAccum(0.5f, 0.5f, 0.5f, 0.5f);
    log_error("glClearAccum");
    glClear(GL_ACCUM_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
    log_error("glClear(GL_ACCUM_BUFFER_BIT)");
    glFinish();
    OSMesaDestroyContext(plain);
    free(pbuf);
    OSMesaMakeCurrent(g_ctx, g_buf, GL_UNSIGNED_BYTE, g_w, g_h);
    return test_finish();
}
