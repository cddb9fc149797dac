/* glut_array_log: an LD_PRELOAD shim that prints the vertex arrays freeglut
 * draws its shapes from (glVertexPointer / glNormalPointer /
 * glTexCoordPointer, then every index of glDrawElements or vertex of
 * glDrawArrays with its position, normal and texture coordinate), to
 * measure how freeglut tessellates a shape (src/glut/teapot.rs was measured
 * this way; the teacup and teaspoon are next: 26 and 16 patches on 8 x 8
 * grids, triangles (a, a+8, a+9), (a, a+9, a+1) as the teapot's).
 *
 *   gcc -shared -fPIC tools/glut_array_log.c -o /tmp/shim.so -ldl
 *   cc prog.c -o prog -lglut -lGL     # a program that draws one shape and exits
 *   DRAW_USE_LLVM=0 LD_PRELOAD=/tmp/shim.so xvfb-run -a ./prog > shape.log
 */
#define _GNU_SOURCE
#include <GL/gl.h>
#include <dlfcn.h>
#include <stdio.h>
static const GLfloat *vp, *np, *tp; static int vs, ns, ts, vsz, tsz;
void glVertexPointer(GLint size, GLenum type, GLsizei stride, const void *p) { static void (*r)(GLint,GLenum,GLsizei,const void*); if(!r) r=dlsym(RTLD_NEXT,"glVertexPointer"); vp=p; vs=stride; vsz=size; r(size,type,stride,p); }
void glNormalPointer(GLenum type, GLsizei stride, const void *p) { static void (*r)(GLenum,GLsizei,const void*); if(!r) r=dlsym(RTLD_NEXT,"glNormalPointer"); np=p; ns=stride; r(type,stride,p); }
void glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const void *p) { static void (*r)(GLint,GLenum,GLsizei,const void*); if(!r) r=dlsym(RTLD_NEXT,"glTexCoordPointer"); tp=p; ts=stride; tsz=size; r(size,type,stride,p); }
static void dump(int i){ const GLfloat *v=(const GLfloat*)((const char*)vp+i*(vs?vs:vsz*4)); const GLfloat *n=(const GLfloat*)((const char*)np+i*(ns?ns:12));
  printf("  v %.6f %.6f %.6f n %.6f %.6f %.6f", v[0],v[1],v[2],n[0],n[1],n[2]);
  if(tp){const GLfloat *t=(const GLfloat*)((const char*)tp+i*(ts?ts:tsz*4)); printf(" t %.6f %.6f",t[0],t[1]);} printf("\n"); }
void glDrawElements(GLenum mode, GLsizei count, GLenum type, const void *idx) { static void (*r)(GLenum,GLsizei,GLenum,const void*); if(!r) r=dlsym(RTLD_NEXT,"glDrawElements");
  printf("drawElements mode %d count %d type 0x%x\n", mode, count, type);
  for(int k=0;k<count;k++){ unsigned i = type==GL_UNSIGNED_SHORT? ((const unsigned short*)idx)[k] : ((const unsigned*)idx)[k]; printf("  i %u", i); dump(i);} r(mode,count,type,idx); }
void glDrawArrays(GLenum mode, GLint first, GLsizei count) { static void (*r)(GLenum,GLint,GLsizei); if(!r) r=dlsym(RTLD_NEXT,"glDrawArrays");
  printf("drawArrays mode %d first %d count %d\n", mode, first, count); for(int k=first;k<first+count;k++) dump(k); r(mode,first,count); }
void glDisableClientState(GLenum a){ static void (*r)(GLenum); if(!r) r=dlsym(RTLD_NEXT,"glDisableClientState"); if(a==GL_TEXTURE_COORD_ARRAY) tp=0; r(a);}
