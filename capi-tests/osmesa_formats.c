/* OSMesa colour buffer formats with 4 or 2 bytes per pixel: the same scene
 * rendered into OSMESA_RGBA, OSMESA_BGRA, OSMESA_ARGB (GL_UNSIGNED_BYTE) and
 * OSMESA_RGB_565 (GL_UNSIGNED_SHORT_5_6_5), converted to RGBA from each
 * documented byte order and tiled left to right (see formats.h). */
#include "formats.h"

int main(int argc, char **argv)
{
    static const GLenum formats[4] = {OSMESA_RGBA, OSMESA_BGRA, OSMESA_ARGB, OSMESA_RGB_565};
    return run_formats(argc, argv, formats, 4);
}
