/* Many primitives in one frame: 9,000 depth-tested rectangles (several
 * batches of the deferred renderer), with a read-back and state changes in
 * the middle of the scene; the image must be what drawing them one by one
 * gives. Edges sit at x.3 / y.7 so that no pixel centre is near a tie. */
#include "common.h"

static unsigned int seed = 12345u;
static unsigned int rnd(unsigned int n)
{
    seed ^= seed << 13;
    seed ^= seed >> 17;
    seed ^= seed << 5;
    return seed % n;
}

static void rects(int n)
{
    int i;
    for (i = 0; i < n; i++) {
        float x = (float)rnd(120) + 0.3f, y = (float)rnd(88) + 0.7f;
        float w = (float)(1 + rnd(12)), h = (float)(1 + rnd(12));
        float z = (float)rnd(100000) / 50000.0f - 1.0f;
        glColor3ub((GLubyte)rnd(256), (GLubyte)rnd(256), (GLubyte)rnd(256));
        glBegin(GL_QUADS);
        glVertex3f(x, y, z);
        glVertex3f(x + w, y, z);
        glVertex3f(x + w, y + h, z);
        glVertex3f(x, y + h, z);
        glEnd();
    }
}

int main(int argc, char **argv)
{
    unsigned char px[4];
    test_init(argc, argv, 128, 96);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 128, 0, 96, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    rects(6000);
    /* A read-back in the middle: everything drawn so far is in it. */
    glReadPixels(64, 48, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    log_printf("middle pixel: %d %d %d %d\n", px[0], px[1], px[2], px[3]);
    glDepthFunc(GL_GREATER);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
    rects(3000);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    log_error("after many primitives");
    finish_frame();
    return test_finish();
}
