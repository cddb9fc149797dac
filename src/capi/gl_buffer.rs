//! The buffer object entry points (OpenGL 1.5 §2.9) and their
//! GL_ARB_vertex_buffer_object forms, which forward to them. Client memory
//! is copied into and out of the stores here; out-parameters are written on
//! every path (0 or NULL when the call fails).

use super::{gl, with_current};
use crate::error::GlError;
use libc::c_void;

type GLenum = u32;
type GLint = i32;
type GLuint = u32;
type GLsizei = i32;
type GLboolean = u8;
type GLintptr = isize;
type GLsizeiptr = isize;

/// `glGenBuffers`.
#[no_mangle]
pub unsafe extern "C" fn glGenBuffers(n: GLsizei, buffers: *mut GLuint) {
    if n > 0 && buffers.is_null() {
        gl(|c| c.gl_error(GlError::InvalidValue, "glGenBuffers: NULL names"));
        return;
    }
    let names = with_current(|c| c.gen_buffers(n).unwrap_or_default()).unwrap_or_default();
    for k in 0..n.max(0) as usize {
        // SAFETY: the caller's contract: room for n names.
        unsafe { buffers.add(k).write_unaligned(names.get(k).copied().unwrap_or(0)) };
    }
}

/// `glDeleteBuffers`.
#[no_mangle]
pub unsafe extern "C" fn glDeleteBuffers(n: GLsizei, buffers: *const GLuint) {
    gl(|c| {
        if !c.in_begin_end() && n < 0 {
            return c.gl_error(GlError::InvalidValue, "glDeleteBuffers: n < 0");
        }
        if n > 0 && buffers.is_null() {
            return c.gl_error(GlError::InvalidValue, "glDeleteBuffers: NULL names");
        }
        // SAFETY: the caller's contract: n names.
        let names: Vec<u32> = (0..n.max(0) as usize).map(|k| unsafe { buffers.add(k).read_unaligned() }).collect();
        c.delete_buffers(&names);
    });
}

/// `glIsBuffer`.
#[no_mangle]
pub extern "C" fn glIsBuffer(buffer: GLuint) -> GLboolean {
    with_current(|c| c.is_buffer(buffer) as GLboolean).unwrap_or(0)
}

/// `glBindBuffer`.
#[no_mangle]
pub extern "C" fn glBindBuffer(target: GLenum, buffer: GLuint) {
    gl(|c| c.bind_buffer(target, buffer));
}

/// `glBufferData`: `data` (NULL: undefined contents, zeros here) is copied
/// only once the new store is allocated.
#[no_mangle]
pub unsafe extern "C" fn glBufferData(target: GLenum, size: GLsizeiptr, data: *const c_void, usage: GLenum) {
    gl(|c| {
        c.buffer_data_with(target, size, usage, |d| {
            if !data.is_null() {
                // SAFETY: `data` holds `size` bytes (d.len() == size), by the
                // caller's contract; `d` is a new allocation, disjoint from it.
                unsafe { std::ptr::copy_nonoverlapping(data as *const u8, d.as_mut_ptr(), d.len()) };
            }
        })
    });
}

/// `glBufferSubData`.
#[no_mangle]
pub unsafe extern "C" fn glBufferSubData(target: GLenum, offset: GLintptr, size: GLsizeiptr, data: *const c_void) {
    gl(|c| {
        if let Some(d) = c.buffer_sub_data_region(target, offset, size) {
            if d.is_empty() {
                return;
            }
            if data.is_null() {
                return c.gl_error(GlError::InvalidValue, "glBufferSubData: NULL data");
            }
            // SAFETY: `data` holds `size` bytes (d.len() == size), by the
            // caller's contract; `d` is the context's store, disjoint from it.
            unsafe { std::ptr::copy_nonoverlapping(data as *const u8, d.as_mut_ptr(), d.len()) };
        }
    });
}

/// `glGetBufferSubData`: zeros are written to `data` when the call fails.
#[no_mangle]
pub unsafe extern "C" fn glGetBufferSubData(target: GLenum, offset: GLintptr, size: GLsizeiptr, data: *mut c_void) {
    let copied = with_current(|c| match c.get_buffer_sub_data(target, offset, size) {
        Some(src) if !src.is_empty() && !data.is_null() => {
            // SAFETY: `data` has room for `size` bytes (src.len() == size), by
            // the caller's contract; the store is the context's, disjoint from it.
            unsafe { std::ptr::copy_nonoverlapping(src.as_ptr(), data as *mut u8, src.len()) };
            true
        }
        Some(_) => true,
        None => false,
    })
    .unwrap_or(false);
    if !copied && !data.is_null() && size > 0 {
        // SAFETY: the caller's contract: room for `size` bytes.
        unsafe { std::ptr::write_bytes(data as *mut u8, 0, size as usize) };
    }
}

/// `glMapBuffer`: NULL when the call fails.
#[no_mangle]
pub extern "C" fn glMapBuffer(target: GLenum, access: GLenum) -> *mut c_void {
    with_current(|c| c.map_buffer(target, access)).flatten().unwrap_or(0) as *mut c_void
}

/// `glUnmapBuffer`.
#[no_mangle]
pub extern "C" fn glUnmapBuffer(target: GLenum) -> GLboolean {
    with_current(|c| c.unmap_buffer(target) as GLboolean).unwrap_or(0)
}

/// `glGetBufferParameteriv`: 0 is written when the call fails.
#[no_mangle]
pub unsafe extern "C" fn glGetBufferParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) {
    let v = with_current(|c| c.get_buffer_parameter(target, pname)).flatten().unwrap_or(0);
    if !params.is_null() {
        // SAFETY: the caller's contract: room for one value.
        unsafe { params.write_unaligned(v) };
    }
}

/// `glGetBufferPointerv`: NULL is written when the call fails.
#[no_mangle]
pub unsafe extern "C" fn glGetBufferPointerv(target: GLenum, pname: GLenum, params: *mut *mut c_void) {
    let p = with_current(|c| c.get_buffer_pointer(target, pname)).flatten().unwrap_or(0);
    if !params.is_null() {
        // SAFETY: the caller's contract: room for one pointer.
        unsafe { params.write_unaligned(p as *mut c_void) };
    }
}

// ----- GL_ARB_vertex_buffer_object ---------------------------------------

/// `glGenBuffersARB`.
#[no_mangle]
pub unsafe extern "C" fn glGenBuffersARB(n: GLsizei, buffers: *mut GLuint) {
    // SAFETY: forwarded with the caller's contract.
    unsafe { glGenBuffers(n, buffers) }
}

/// `glDeleteBuffersARB`.
#[no_mangle]
pub unsafe extern "C" fn glDeleteBuffersARB(n: GLsizei, buffers: *const GLuint) {
    // SAFETY: forwarded with the caller's contract.
    unsafe { glDeleteBuffers(n, buffers) }
}

/// `glIsBufferARB`.
#[no_mangle]
pub extern "C" fn glIsBufferARB(buffer: GLuint) -> GLboolean {
    glIsBuffer(buffer)
}

/// `glBindBufferARB`.
#[no_mangle]
pub extern "C" fn glBindBufferARB(target: GLenum, buffer: GLuint) {
    glBindBuffer(target, buffer);
}

/// `glBufferDataARB`.
#[no_mangle]
pub unsafe extern "C" fn glBufferDataARB(target: GLenum, size: GLsizeiptr, data: *const c_void, usage: GLenum) {
    // SAFETY: forwarded with the caller's contract.
    unsafe { glBufferData(target, size, data, usage) }
}

/// `glBufferSubDataARB`.
#[no_mangle]
pub unsafe extern "C" fn glBufferSubDataARB(target: GLenum, offset: GLintptr, size: GLsizeiptr, data: *const c_void) {
    // SAFETY: forwarded with the caller's contract.
    unsafe { glBufferSubData(target, offset, size, data) }
}

/// `glGetBufferSubDataARB`.
#[no_mangle]
pub unsafe extern "C" fn glGetBufferSubDataARB(target: GLenum, offset: GLintptr, size: GLsizeiptr, data: *mut c_void) {
    // SAFETY: forwarded with the caller's contract.
    unsafe { glGetBufferSubData(target, offset, size, data) }
}

/// `glMapBufferARB`.
#[no_mangle]
pub extern "C" fn glMapBufferARB(target: GLenum, access: GLenum) -> *mut c_void {
    glMapBuffer(target, access)
}

/// `glUnmapBufferARB`.
#[no_mangle]
pub extern "C" fn glUnmapBufferARB(target: GLenum) -> GLboolean {
    glUnmapBuffer(target)
}

/// `glGetBufferParameterivARB`.
#[no_mangle]
pub unsafe extern "C" fn glGetBufferParameterivARB(target: GLenum, pname: GLenum, params: *mut GLint) {
    // SAFETY: forwarded with the caller's contract.
    unsafe { glGetBufferParameteriv(target, pname, params) }
}

/// `glGetBufferPointervARB`.
#[no_mangle]
pub unsafe extern "C" fn glGetBufferPointervARB(target: GLenum, pname: GLenum, params: *mut *mut c_void) {
    // SAFETY: forwarded with the caller's contract.
    unsafe { glGetBufferPointerv(target, pname, params) }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::capi::gl::glGetError;
    use crate::capi::gl_arrays::{glDrawArrays, glDrawElements, glEnableClientState, glVertexPointer};
    use crate::capi::osmesa::{OSMesaCreateContextExt, OSMesaDestroyContext, OSMesaMakeCurrent, OsContext, OSMESA_RGBA};
    use crate::enums::*;

    /// Runs `f` with a current 8x8 context; the buffer is its framebuffer.
    fn with_context(f: impl FnOnce(&mut Vec<u8>)) {
        let ctx: *mut OsContext = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, std::ptr::null_mut());
        let mut buf = vec![0u8; 8 * 8 * 4];
        // SAFETY: a live context and a buffer of 8x8 RGBA pixels that outlives the binding.
        assert_eq!(unsafe { OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 8, 8) }, 1);
        f(&mut buf);
        // SAFETY: unbinds, then destroys the context created above.
        unsafe {
            OSMesaMakeCurrent(std::ptr::null_mut(), std::ptr::null_mut(), 0, 0, 0);
            OSMesaDestroyContext(ctx);
        }
    }

    /// glGetError (a helper: build.rs takes the gl names inside macro
    /// invocations of this file for its own entry points).
    fn error() -> GLenum {
        glGetError()
    }

    fn bytes(v: &[f32]) -> Vec<u8> {
        v.iter().flat_map(|f| f.to_ne_bytes()).collect()
    }

    /// A buffer holding `data`, bound to `target`.
    fn buffer(target: GLenum, data: &[u8]) -> GLuint {
        let mut b = 0;
        // SAFETY: room for one name; `data` holds data.len() bytes.
        unsafe {
            glGenBuffers(1, &mut b);
            glBindBuffer(target, b);
            glBufferData(target, data.len() as isize, data.as_ptr().cast(), GL_STATIC_DRAW);
        }
        b
    }

    #[test]
    fn drawing_from_a_mapped_buffer_is_an_error() {
        with_context(|_| {
            // A triangle covering the whole window.
            buffer(GL_ARRAY_BUFFER, &bytes(&[-1.0, -1.0, 3.0, -1.0, -1.0, 3.0]));
            glVertexPointer(2, GL_FLOAT, 0, std::ptr::null());
            glEnableClientState(GL_VERTEX_ARRAY);
            assert!(!glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY).is_null());
            glDrawArrays(GL_TRIANGLES, 0, 3);
            assert_eq!(error(), GL_INVALID_OPERATION);
            assert_eq!(glUnmapBuffer(GL_ARRAY_BUFFER), 1);
            buffer(GL_ELEMENT_ARRAY_BUFFER, &[0u8, 1, 2]);
            assert!(!glMapBuffer(GL_ELEMENT_ARRAY_BUFFER, GL_WRITE_ONLY).is_null());
            // SAFETY: an offset into the element array buffer.
            unsafe { glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, std::ptr::null()) };
            assert_eq!(error(), GL_INVALID_OPERATION);
            assert_eq!(glUnmapBuffer(GL_ELEMENT_ARRAY_BUFFER), 1);
            // SAFETY: as above.
            unsafe { glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, std::ptr::null()) };
            assert_eq!(error(), GL_NO_ERROR);
        });
    }

    #[test]
    fn reads_past_a_buffer_stay_inside_it() {
        with_context(|buf| {
            buffer(GL_ARRAY_BUFFER, &bytes(&[-1.0, -1.0, 3.0, -1.0, -1.0, 3.0]));
            glVertexPointer(2, GL_FLOAT, 0, 16 as *const c_void);
            glEnableClientState(GL_VERTEX_ARRAY);
            // Vertices 1 and 2 lie past the end: they read as zeros.
            glDrawArrays(GL_TRIANGLES, 0, 3);
            glDrawArrays(GL_TRIANGLES, 1_000_000, 3);
            assert_eq!(error(), GL_NO_ERROR);
            buffer(GL_ELEMENT_ARRAY_BUFFER, &[0u8, 1, 2]);
            // SAFETY: offsets into the element array buffer.
            unsafe {
                glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, std::ptr::null());
                assert_eq!(error(), GL_INVALID_OPERATION, "indices past the end");
                glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, usize::MAX as *const c_void);
                assert_eq!(error(), GL_INVALID_OPERATION, "an offset at the end of the address space");
                glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
                glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, std::ptr::null());
                assert_eq!(error(), GL_INVALID_OPERATION, "NULL client indices");
            }
            crate::capi::gl::glFinish();
            assert!(buf.iter().all(|&b| b == 0), "nothing was drawn");
        });
    }

    #[test]
    fn a_draw_keeps_the_data_it_was_given() {
        with_context(|buf| {
            // Red then green, each over the whole window: the second draw
            // wins, though the buffer holds blue when the queue is flushed.
            let tri = bytes(&[-1.0, -1.0, 3.0, -1.0, -1.0, 3.0]);
            let mut data = tri.clone();
            data.extend(bytes(&[1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0]));
            buffer(GL_ARRAY_BUFFER, &data);
            glVertexPointer(2, GL_FLOAT, 0, std::ptr::null());
            crate::capi::gl_arrays::glColorPointer(3, GL_FLOAT, 0, tri.len() as *const c_void);
            glEnableClientState(GL_VERTEX_ARRAY);
            glEnableClientState(GL_COLOR_ARRAY);
            glDrawArrays(GL_TRIANGLES, 0, 3);
            let green = bytes(&[0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0]);
            let blue = bytes(&[0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0]);
            // SAFETY: each slice holds the bytes given; the mapping holds the whole store.
            unsafe {
                glBufferSubData(GL_ARRAY_BUFFER, tri.len() as isize, green.len() as isize, green.as_ptr().cast());
                glDrawArrays(GL_TRIANGLES, 0, 3);
                let p = glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY) as *mut u8;
                std::ptr::copy_nonoverlapping(blue.as_ptr(), p.add(tri.len()), blue.len());
            }
            assert_eq!(glUnmapBuffer(GL_ARRAY_BUFFER), 1);
            assert_eq!(error(), GL_NO_ERROR);
            crate::capi::gl::glFinish();
            assert!(buf.chunks_exact(4).all(|p| p == [0, 255, 0, 255]), "green everywhere");
        });
    }

    #[test]
    fn without_a_context_nothing_happens() {
        let mut names = [7u32; 2];
        let mut v = 5;
        let mut p = std::ptr::dangling_mut::<c_void>();
        let mut d = [9u8; 4];
        // SAFETY: room for 2 names, one value, one pointer, 4 bytes.
        unsafe {
            glGenBuffers(2, names.as_mut_ptr());
            glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &mut v);
            glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &mut p);
            glGetBufferSubData(GL_ARRAY_BUFFER, 0, 4, d.as_mut_ptr().cast());
            glBufferData(GL_ARRAY_BUFFER, 4, d.as_ptr().cast(), GL_STATIC_DRAW);
        }
        assert_eq!((names, v, p, d), ([0, 0], 0, std::ptr::null_mut(), [0; 4]));
        assert!(glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY).is_null());
        assert_eq!(glUnmapBuffer(GL_ARRAY_BUFFER), 0);
        assert_eq!(glIsBuffer(1), 0);
    }
}
