/*
 * swgl -- off-screen rendering contexts with the OSMesa interface.
 *
 * A context renders into memory the caller owns: create a context for a pixel format, bind
 * it to a buffer with OSMesaMakeCurrent, then draw with the ordinary GL calls. Names,
 * signatures and values are those of Mesa's <GL/osmesa.h>, so OSMesa programs build
 * unchanged against swgl. The include guard matches Mesa's.
 */

#ifndef OSMESA_H
#define OSMESA_H

#include <GL/gl.h>

/* The macros of the declarations below, in case another loader's gl.h (whose
 * include guard keeps ours out) did not define them. */
#ifndef GLAPIENTRY
#  if defined(_WIN32) && !defined(__CYGWIN__)
#    define GLAPIENTRY __stdcall
#  else
#    define GLAPIENTRY
#  endif
#endif
#ifndef GLAPI
#  if defined(__GNUC__) && __GNUC__ >= 4
#    define GLAPI __attribute__((visibility("default")))
#  else
#    define GLAPI extern
#  endif
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* Version of the OSMesa interface this header describes (Mesa's numbering). */
#define OSMESA_MAJOR_VERSION 11
#define OSMESA_MINOR_VERSION 2
#define OSMESA_PATCH_VERSION 0

/* Pixel formats for OSMesaCreateContext*: the byte order of a pixel in memory. */
#define OSMESA_COLOR_INDEX           GL_COLOR_INDEX
#define OSMESA_RGBA                  GL_RGBA
#define OSMESA_BGRA                  0x1
#define OSMESA_ARGB                  0x2
#define OSMESA_RGB                   GL_RGB
#define OSMESA_BGR                   0x4
#define OSMESA_RGB_565               0x5

/* OSMesaPixelStore parameters. */
#define OSMESA_ROW_LENGTH            0x10
#define OSMESA_Y_UP                  0x11

/* OSMesaGetIntegerv queries. */
#define OSMESA_WIDTH                 0x20
#define OSMESA_HEIGHT                0x21
#define OSMESA_FORMAT                0x22
#define OSMESA_TYPE                  0x23
#define OSMESA_MAX_WIDTH             0x24
#define OSMESA_MAX_HEIGHT            0x25

/* OSMesaCreateContextAttribs keys and values (list ends with 0). */
#define OSMESA_DEPTH_BITS            0x30
#define OSMESA_STENCIL_BITS          0x31
#define OSMESA_ACCUM_BITS            0x32
#define OSMESA_PROFILE               0x33
#define OSMESA_CORE_PROFILE          0x34
#define OSMESA_COMPAT_PROFILE        0x35
#define OSMESA_CONTEXT_MAJOR_VERSION 0x36
#define OSMESA_CONTEXT_MINOR_VERSION 0x37

/* An off-screen rendering context; its contents are private to the library. */
typedef struct osmesa_context *OSMesaContext;

/* What OSMesaGetProcAddress returns: cast it to the function's real type before calling. */
typedef void (*OSMESAproc)();

/* Creation and destruction. `sharelist` is a context whose display lists and texture
 * objects the new one shares, or NULL. OSMesaCreateContextExt also chooses the depth,
 * stencil and accumulation buffer sizes in bits (0 for none). */
GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContext(GLenum format, OSMesaContext sharelist);
GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContextExt(GLenum format, GLint depthBits,
                                                      GLint stencilBits, GLint accumBits,
                                                      OSMesaContext sharelist);
GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContextAttribs(const int *attribList,
                                                          OSMesaContext sharelist);
GLAPI void GLAPIENTRY OSMesaDestroyContext(OSMesaContext ctx);

/* Binding: `buffer` holds width x height pixels of `type` (GL_UNSIGNED_BYTE, ...), laid out
 * in the context's format; the context renders into it until another buffer is bound. */
GLAPI GLboolean GLAPIENTRY OSMesaMakeCurrent(OSMesaContext ctx, void *buffer, GLenum type,
                                             GLsizei width, GLsizei height);
GLAPI OSMesaContext GLAPIENTRY OSMesaGetCurrentContext(void);

/* Settings and queries of the current context. */
GLAPI void GLAPIENTRY OSMesaPixelStore(GLint pname, GLint value);
GLAPI void GLAPIENTRY OSMesaGetIntegerv(GLint pname, GLint *value);
GLAPI GLboolean GLAPIENTRY OSMesaGetDepthBuffer(OSMesaContext c, GLint *width, GLint *height,
                                                GLint *bytesPerValue, void **buffer);
GLAPI GLboolean GLAPIENTRY OSMesaGetColorBuffer(OSMesaContext c, GLint *width, GLint *height,
                                                GLint *format, void **buffer);

/* Look up a GL or OSMesa function by name; NULL if the library has none by that name. */
GLAPI OSMESAproc GLAPIENTRY OSMesaGetProcAddress(const char *funcName);

/* Whether fragment colours are clamped to [0, 1] (the default) in the current context. */
GLAPI void GLAPIENTRY OSMesaColorClamp(GLboolean enable);

/* Enable or disable a named post-processing filter on `osmesa`. */
GLAPI void GLAPIENTRY OSMesaPostprocess(OSMesaContext osmesa, const char *filter,
                                        unsigned enable_value);

#ifdef __cplusplus
}
#endif

#endif /* OSMESA_H */
