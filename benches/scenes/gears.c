/*
 * gears - the classic gears at 512x512: three gears, each a display list
 * of glBegin/glEnd quads (about 1,900 quads in all, built by
 * examples-c/gear.h), lit by one directional light, flat shaded, culled,
 * GL_NORMALIZE, replayed under a new rotation every frame. Measures
 * display-list replay and per-frame overhead more than fill.
 */
#define SCENE_NAME "gears"
#define SCENE_DEFAULT_FRAMES 200
#define SCENE_WIDTH 512
#define SCENE_HEIGHT 512
#include "bench_common.h"
#include "../../examples-c/gear.h"

static GLuint lists[3];

static void scene_init(int width, int height)
{
    gear_lists(lists);
    gear_setup(width, height);
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
}

static void scene_frame(int frame)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gear_draw(lists, 2.0f * (float)frame, 20.0f, 30.0f);
}
