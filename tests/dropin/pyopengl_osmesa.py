"""tests/dropin.rs: PyOpenGL on its OSMesa platform (PYOPENGL_PLATFORM=osmesa),
which loads libOSMesa by name. Renders a smooth triangle and a cleared
background into a 32 x 32 buffer through OSMesa, reads pixels back with
glReadPixels and prints the renderer and a few pixels."""
import sys

from OpenGL import GL, osmesa, arrays  # noqa: F401  (arrays: numpy-free buffers)
import ctypes

W = H = 32
ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 0, 0, None)
if not ctx:
    sys.exit("no context")
buf = (ctypes.c_ubyte * (W * H * 4))()
if not osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, W, H):
    sys.exit("OSMesaMakeCurrent failed")
print("renderer:", GL.glGetString(GL.GL_RENDERER).decode())
GL.glClearColor(0.0, 0.0, 1.0, 1.0)
GL.glClear(GL.GL_COLOR_BUFFER_BIT)
GL.glBegin(GL.GL_TRIANGLES)
GL.glColor3f(1.0, 0.0, 0.0)
GL.glVertex2f(-1.0, -1.0)
GL.glVertex2f(1.0, -1.0)
GL.glVertex2f(-1.0, 1.0)
GL.glEnd()
GL.glFinish()
px = bytes(buf)
print("corner (0,0):", list(px[0:4]))
print("corner (31,31):", list(px[(31 * W + 31) * 4:(31 * W + 31) * 4 + 4]))
print("error:", GL.glGetError())
osmesa.OSMesaDestroyContext(ctx)
