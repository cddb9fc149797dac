/* OSMesa colour buffer formats with 3 bytes per pixel: the same scene
 * rendered into OSMESA_RGB and OSMESA_BGR (GL_UNSIGNED_BYTE), converted to
 * RGBA and tiled left to right (see formats.h; BGR is emulated on Mesa,
 * which lacks it). */
#include "formats.h"

int main(int argc, char **argv)
{
    static const GLenum formats[2] = {OSMESA_RGB, OSMESA_BGR};
    return run_formats(argc, argv, formats, 2);
}
