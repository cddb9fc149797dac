/* glDepthRange: maps NDC z to window z. A quad with a larger NDC z wins
 * the depth test when its range is nearer; a reversed range (1, 0) inverts
 * the order; values are clamped to [0, 1] (logged). */
#include "common.h"

int main(int argc, char **argv)
{
    GLfloat r[2];
    test_init(argc, argv, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);

    /* Left: red at NDC z -0.8 in range [0.5, 1] (window z 0.55), then green
     * at NDC z 0.8 in range [0, 0.5] (window z 0.45): green in front. */
    glDepthRange(0.5, 1.0);
    glColor3f(1, 0, 0);
    quad_z(-0.93f, -0.91f, -0.07f, 0.13f, -0.8f);
    glDepthRange(0.0, 0.5);
    glColor3f(0, 1, 0);
    quad_z(-0.61f, -0.57f, 0.23f, 0.47f, 0.8f);

    /* Right: reversed range: larger NDC z is nearer. Blue (z -0.5 -> 0.75)
     * first, then yellow (z 0.5 -> 0.25) in front, then magenta
     * (z -0.7 -> 0.85) hidden behind both. */
    glDepthRange(1.0, 0.0);
    glColor3f(0, 0, 1);
    quad_z(0.07f, -0.91f, 0.87f, 0.11f, -0.5f);
    glColor3f(1, 1, 0);
    quad_z(0.33f, -0.63f, 0.93f, 0.39f, 0.5f);
    glColor3f(1, 0, 1);
    quad_z(0.13f, -0.97f, 0.97f, 0.93f, -0.7f);
    glGetFloatv(GL_DEPTH_RANGE, r);
    log_floats("depth range reversed", r, 2);

    glDepthRange(-1.0, 2.0);
    glGetFloatv(GL_DEPTH_RANGE, r);
    log_floats("depth range clamped", r, 2);
    glDepthRange(0.25, 0.75);
    glGetFloatv(GL_DEPTH_RANGE, r);
    log_floats("depth range", r, 2);
    /* Top band, range [0.25, 0.75]: cyan at NDC z 0.9 (window 0.725)
     * passes against the cleared 1.0; white at z 0.95 (0.7375), drawn
     * after it, is hidden where it overlaps cyan. */
    glColor3f(0, 1, 1);
    quad_z(-0.89f, 0.61f, 0.03f, 0.93f, 0.9f);
    glColor3f(1, 1, 1);
    quad_z(-0.43f, 0.53f, 0.63f, 0.97f, 0.95f);
    log_error("error");
    finish_frame();
    return test_finish();
}
