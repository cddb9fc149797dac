//! Buffer objects (OpenGL 1.5 §2.9, GL_ARB_vertex_buffer_object): named data
//! stores that vertex arrays (GL_ARRAY_BUFFER) and the indices of
//! glDrawElements (GL_ELEMENT_ARRAY_BUFFER) read from.
//!
//! The bindings are client state and live in [`ArrayState`]: the two target
//! bindings and, per array, the buffer that was bound to GL_ARRAY_BUFFER when
//! its gl*Pointer was called (whose "pointer" is then an offset into that
//! buffer). None of these commands is compiled into display lists (§5.4).
//!
//! A store is an `Arc<Vec<u8>>`: a draw clones the `Arc` of every buffer it
//! reads and makes bounded slices of them, so the context stays free to
//! draw. Draws copy the vertices into batches before anything is queued, so a
//! buffer changed after a draw (glBufferSubData, glBufferData, a write through
//! glMapBuffer, glDeleteBuffers) never changes what that draw shows.
//!
//! Where the spec leaves a choice, swgl does what Mesa does: glBindBuffer
//! creates the object of a name glGenBuffers did not return, glIsBuffer is
//! false for a generated name until it is bound, glBufferData on a mapped
//! buffer unmaps it, mapping an empty buffer is GL_INVALID_OPERATION, and
//! GL_BUFFER_ACCESS reads GL_READ_WRITE again once the buffer is unmapped. Unlike
//! Mesa's gallium drivers, drawing from a mapped buffer is GL_INVALID_OPERATION
//! (the spec's rule for any command that dereferences a mapped store).

use crate::context::Context;
use crate::enums::*;
use crate::error::GlError;
use crate::vertex::arrays::{ArrayKind, ArrayState};
use std::collections::HashMap;
use std::sync::Arc;

/// The binding points of buffer objects.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BufferTarget {
    /// GL_ARRAY_BUFFER: the buffer gl*Pointer calls take offsets into.
    Array,
    /// GL_ELEMENT_ARRAY_BUFFER: the buffer glDrawElements reads indices from.
    ElementArray,
}

impl TryFrom<u32> for BufferTarget {
    type Error = GlError;
    fn try_from(v: u32) -> Result<Self, GlError> {
        match v {
            GL_ARRAY_BUFFER => Ok(BufferTarget::Array),
            GL_ELEMENT_ARRAY_BUFFER => Ok(BufferTarget::ElementArray),
            _ => Err(GlError::InvalidEnum),
        }
    }
}

/// Whether `usage` is one of the nine usage hints of glBufferData.
fn usage_ok(usage: u32) -> bool {
    matches!(
        usage,
        GL_STREAM_DRAW | GL_STREAM_READ | GL_STREAM_COPY | GL_STATIC_DRAW | GL_STATIC_READ | GL_STATIC_COPY | GL_DYNAMIC_DRAW | GL_DYNAMIC_READ | GL_DYNAMIC_COPY
    )
}

/// One buffer object (table 2.6).
#[derive(Debug)]
struct BufferObject {
    /// The data store; its length is GL_BUFFER_SIZE.
    data: Arc<Vec<u8>>,
    /// GL_BUFFER_USAGE.
    usage: u32,
    /// GL_BUFFER_ACCESS: the access of the mapping (GL_READ_WRITE when unmapped).
    access: u32,
    /// GL_BUFFER_MAP_POINTER while mapped (GL_BUFFER_MAPPED): the address of
    /// `data`'s bytes, handed to the client and never dereferenced by the core.
    map_ptr: Option<usize>,
}

impl Default for BufferObject {
    fn default() -> Self {
        BufferObject { data: Arc::new(Vec::new()), usage: GL_STATIC_DRAW, access: GL_READ_WRITE, map_ptr: None }
    }
}

/// The buffer objects of a context.
#[derive(Debug, Default)]
pub struct Buffers {
    objects: HashMap<u32, BufferObject>,
    /// Names given out by glGenBuffers, not bound yet (glIsBuffer is false for them).
    names: crate::names::Names,
}

impl Buffers {
    /// The store of buffer `name` for a draw that reads it:
    /// GL_INVALID_OPERATION when the buffer is mapped or no longer exists (an
    /// array binding restored by glPopClientAttrib after the buffer was deleted).
    pub fn for_draw(&self, name: u32) -> Result<Arc<Vec<u8>>, GlError> {
        match self.objects.get(&name) {
            Some(b) if b.map_ptr.is_none() => Ok(b.data.clone()),
            _ => Err(GlError::InvalidOperation),
        }
    }
}

/// The buffer names the enabled arrays of `a` read (0: client memory), each once.
pub fn enabled_array_buffers(a: &ArrayState) -> Vec<u32> {
    let mut v: Vec<u32> = [&a.vertex, &a.normal, &a.color, &a.secondary_color, &a.fog_coord, &a.index, &a.edge_flag]
        .into_iter()
        .chain(a.tex_coords.iter())
        .filter(|p| p.enabled && p.buffer != 0)
        .map(|p| p.buffer)
        .collect();
    v.sort_unstable();
    v.dedup();
    v
}

impl Context {
    /// The name bound to `target`.
    fn binding(&self, target: BufferTarget) -> u32 {
        match target {
            BufferTarget::Array => self.arrays.array_buffer,
            BufferTarget::ElementArray => self.arrays.element_buffer,
        }
    }

    /// The checks every command on a bound buffer starts with: not between
    /// glBegin and glEnd, a valid target (GL_INVALID_ENUM), a buffer bound to
    /// it (GL_INVALID_OPERATION). Returns the bound name.
    fn bound_buffer(&mut self, target: u32) -> Result<u32, GlError> {
        if !self.outside() {
            return Err(GlError::InvalidOperation);
        }
        let t = BufferTarget::try_from(target).inspect_err(|&e| self.record_error_why(e, || format!("0x{target:04x} is not a buffer target")))?;
        match self.binding(t) {
            0 => {
                self.record_error_why(GlError::InvalidOperation, || "no buffer is bound to the target".into());
                Err(GlError::InvalidOperation)
            }
            name => Ok(name),
        }
    }

    /// The object bound to `target` (see [`Context::bound_buffer`]).
    fn bound_buffer_object(&mut self, target: u32) -> Result<&mut BufferObject, GlError> {
        let name = self.bound_buffer(target)?;
        Ok(self.buffers.objects.entry(name).or_default())
    }

    /// glGenBuffers: `n` unused names; GL_INVALID_VALUE for `n` < 0.
    pub fn gen_buffers(&mut self, n: i32) -> Result<Vec<u32>, GlError> {
        let n = self.gen_count(n)?;
        let b = &mut self.buffers;
        Ok(b.names.generate(n, |name| b.objects.contains_key(&name)))
    }

    /// glDeleteBuffers: unused names and 0 are ignored. A deleted buffer is
    /// unbound from both targets and from every array that names it (§2.9);
    /// the arrays keep their offsets. A mapped buffer is unmapped first.
    pub fn delete_buffers(&mut self, names: &[u32]) {
        if !self.outside() {
            return;
        }
        for &name in names {
            if name == 0 {
                continue;
            }
            self.buffers.names.release(name);
            if self.buffers.objects.remove(&name).is_none() {
                continue;
            }
            let a = &mut self.arrays;
            for binding in [&mut a.array_buffer, &mut a.element_buffer] {
                if *binding == name {
                    *binding = 0;
                }
            }
            for k in [ArrayKind::Vertex, ArrayKind::Normal, ArrayKind::Color, ArrayKind::SecondaryColor, ArrayKind::FogCoord, ArrayKind::Index, ArrayKind::EdgeFlag] {
                let p = a.get_mut(k);
                if p.buffer == name {
                    p.buffer = 0;
                }
            }
            for p in a.tex_coords.iter_mut().filter(|p| p.buffer == name) {
                p.buffer = 0;
            }
        }
    }

    /// glIsBuffer: true for the name of an existing buffer object.
    pub fn is_buffer(&mut self, name: u32) -> bool {
        if !self.outside() {
            return false;
        }
        name != 0 && self.buffers.objects.contains_key(&name)
    }

    /// glBindBuffer: binds `name` to `target`, creating the object on the
    /// name's first bind (any name not in use may be bound); 0 unbinds.
    pub fn bind_buffer(&mut self, target: u32, name: u32) {
        if !self.outside() {
            return;
        }
        let Some(t) = self.enum_arg::<BufferTarget>(target) else { return };
        if name != 0 {
            self.buffers.names.release(name);
            self.buffers.objects.entry(name).or_default();
        }
        match t {
            BufferTarget::Array => self.arrays.array_buffer = name,
            BufferTarget::ElementArray => self.arrays.element_buffer = name,
        }
    }

    /// glBufferData with the new store filled by `init` (which sees `size`
    /// zeroed bytes): GL_INVALID_VALUE for a negative size, GL_INVALID_ENUM for
    /// a bad usage, GL_OUT_OF_MEMORY when `size` bytes cannot be allocated
    /// (the buffer is then left empty, as Mesa leaves it). A mapped buffer is
    /// unmapped.
    #[doc(hidden)]
    pub fn buffer_data_with(&mut self, target: u32, size: isize, usage: u32, init: impl FnOnce(&mut [u8])) {
        let Ok(name) = self.bound_buffer(target) else { return };
        if size < 0 {
            return self.record_error_why(GlError::InvalidValue, || format!("negative size {size}"));
        }
        if !usage_ok(usage) {
            return self.record_error_why(GlError::InvalidEnum, || format!("0x{usage:04x} is not a buffer usage"));
        }
        let b = self.buffers.objects.entry(name).or_default();
        // The old store goes first: it is unmapped and never in use by a draw.
        *b = BufferObject { usage, ..BufferObject::default() };
        let mut data = Vec::new();
        if data.try_reserve_exact(size as usize).is_err() {
            return self.record_error_why(GlError::OutOfMemory, || format!("cannot allocate {size} bytes"));
        }
        data.resize(size as usize, 0);
        init(&mut data);
        b.data = Arc::new(data);
    }

    /// glBufferData: a new store holding `data` (or `size` zeros for `None`).
    pub fn buffer_data(&mut self, target: u32, size: isize, data: Option<&[u8]>, usage: u32) {
        self.buffer_data_with(target, size, usage, |d| {
            if let Some(src) = data {
                let n = d.len().min(src.len());
                d[..n].copy_from_slice(&src[..n]);
            }
        });
    }

    /// Checks the range of glBufferSubData / glGetBufferSubData against the
    /// buffer bound to `target` and returns its object: GL_INVALID_VALUE for
    /// a negative offset or size or a range past the end,
    /// GL_INVALID_OPERATION while the buffer is mapped.
    fn sub_range(&mut self, target: u32, offset: isize, size: isize) -> Option<(&mut BufferObject, std::ops::Range<usize>)> {
        let name = self.bound_buffer(target).ok()?;
        let len = self.buffers.objects.get(&name).map_or(0, |b| b.data.len());
        if offset < 0 || size < 0 {
            self.record_error_why(GlError::InvalidValue, || format!("negative offset {offset} or size {size}"));
            return None;
        }
        let (o, s) = (offset as usize, size as usize);
        if o.checked_add(s).is_none_or(|end| end > len) {
            self.record_error_why(GlError::InvalidValue, || format!("{s} bytes at {o} are past the end of a buffer of {len}"));
            return None;
        }
        if self.buffers.objects.get(&name).is_some_and(|b| b.map_ptr.is_some()) {
            self.record_error_why(GlError::InvalidOperation, || "the buffer is mapped".into());
            return None;
        }
        let b = self.buffers.objects.entry(name).or_default();
        Some((b, o..o + s))
    }

    /// glBufferSubData: the bytes `offset .. offset + size` of the buffer
    /// bound to `target`, for the caller to fill; `None` after an error.
    #[doc(hidden)]
    pub fn buffer_sub_data_region(&mut self, target: u32, offset: isize, size: isize) -> Option<&mut [u8]> {
        let (b, r) = self.sub_range(target, offset, size)?;
        // Not shared in practice (draws drop their clones); copied if it is.
        Some(&mut Arc::make_mut(&mut b.data)[r])
    }

    /// glBufferSubData: replaces the bytes from `offset` on with `data`.
    pub fn buffer_sub_data(&mut self, target: u32, offset: isize, data: &[u8]) {
        let size = isize::try_from(data.len()).unwrap_or(isize::MAX);
        if let Some(d) = self.buffer_sub_data_region(target, offset, size) {
            d.copy_from_slice(data);
        }
    }

    /// glGetBufferSubData: the bytes `offset .. offset + size` of the buffer
    /// bound to `target`; `None` after an error.
    pub fn get_buffer_sub_data(&mut self, target: u32, offset: isize, size: isize) -> Option<&[u8]> {
        let (b, r) = self.sub_range(target, offset, size)?;
        Some(&b.data[r])
    }

    /// glMapBuffer: the address of the whole store of the buffer bound to
    /// `target`, which stays valid until glUnmapBuffer, glBufferData or
    /// glDeleteBuffers. GL_INVALID_ENUM for a bad access; GL_INVALID_OPERATION
    /// when the buffer is mapped already or empty (as Mesa). The address is
    /// for the C boundary, which hands it to the client.
    #[doc(hidden)]
    pub fn map_buffer(&mut self, target: u32, access: u32) -> Option<usize> {
        let name = self.bound_buffer(target).ok()?;
        if !matches!(access, GL_READ_ONLY | GL_WRITE_ONLY | GL_READ_WRITE) {
            self.record_error_why(GlError::InvalidEnum, || format!("0x{access:04x} is not a buffer access"));
            return None;
        }
        let b = self.buffers.objects.entry(name).or_default();
        if b.map_ptr.is_some() {
            self.record_error_why(GlError::InvalidOperation, || "the buffer is mapped already".into());
            return None;
        }
        if b.data.is_empty() {
            self.record_error_why(GlError::InvalidOperation, || "the buffer has no data store".into());
            return None;
        }
        let p = Arc::make_mut(&mut b.data).as_mut_ptr() as usize;
        b.map_ptr = Some(p);
        b.access = access;
        Some(p)
    }

    /// glUnmapBuffer: true (the store is never lost); false with
    /// GL_INVALID_OPERATION when the buffer is not mapped.
    pub fn unmap_buffer(&mut self, target: u32) -> bool {
        let Ok(b) = self.bound_buffer_object(target) else { return false };
        if b.map_ptr.take().is_none() {
            self.record_error_why(GlError::InvalidOperation, || "the buffer is not mapped".into());
            return false;
        }
        b.access = GL_READ_WRITE;
        true
    }

    /// glGetBufferParameteriv: GL_BUFFER_SIZE, GL_BUFFER_USAGE,
    /// GL_BUFFER_ACCESS or GL_BUFFER_MAPPED of the buffer bound to `target`.
    pub fn get_buffer_parameter(&mut self, target: u32, pname: u32) -> Option<i32> {
        let b = self.bound_buffer_object(target).ok()?;
        let v = match pname {
            // Sizes above GLint's range read as its largest value.
            GL_BUFFER_SIZE => b.data.len().min(i32::MAX as usize) as i32,
            GL_BUFFER_USAGE => b.usage as i32,
            GL_BUFFER_ACCESS => b.access as i32,
            GL_BUFFER_MAPPED => b.map_ptr.is_some() as i32,
            _ => {
                self.record_error_why(GlError::InvalidEnum, || format!("0x{pname:04x} is not a buffer parameter"));
                return None;
            }
        };
        Some(v)
    }

    /// glGetBufferPointerv(GL_BUFFER_MAP_POINTER): the mapping's address, or
    /// NULL when the buffer is not mapped (an address for the C boundary).
    #[doc(hidden)]
    pub fn get_buffer_pointer(&mut self, target: u32, pname: u32) -> Option<usize> {
        let b = self.bound_buffer_object(target).ok()?;
        if pname != GL_BUFFER_MAP_POINTER {
            self.record_error_why(GlError::InvalidEnum, || format!("0x{pname:04x} is not a buffer pointer"));
            return None;
        }
        Some(b.map_ptr.unwrap_or(0))
    }

    /// The buffer objects (for the C boundary, which bounds a draw's arrays).
    #[doc(hidden)]
    pub fn buffer_objects(&self) -> &Buffers {
        &self.buffers
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ctx() -> Context {
        Context::new(4, 4)
    }

    #[test]
    fn names_bind_and_delete() {
        let mut c = ctx();
        let n = c.gen_buffers(2).unwrap();
        assert_eq!(n.len(), 2);
        assert!(!c.is_buffer(n[0]), "a generated name is no buffer until bound");
        c.bind_buffer(GL_ARRAY_BUFFER, n[0]);
        assert!(c.is_buffer(n[0]));
        c.bind_buffer(GL_ARRAY_BUFFER, 777);
        assert!(c.is_buffer(777), "binding an unused name creates it");
        assert!(!c.gen_buffers(1).unwrap().contains(&777));
        c.bind_buffer(0x1234, n[0]);
        assert_eq!(c.get_error(), Some(GlError::InvalidEnum));
        assert_eq!(c.gen_buffers(-1), Err(GlError::InvalidValue));
        assert_eq!(c.get_error(), Some(GlError::InvalidValue));

        c.bind_buffer(GL_ARRAY_BUFFER, n[1]);
        c.bind_buffer(GL_ELEMENT_ARRAY_BUFFER, n[1]);
        c.array_pointer(ArrayKind::Vertex, 2, GL_FLOAT, 0, 8);
        c.arrays.client_active = 1;
        c.array_pointer(ArrayKind::TexCoord, 2, GL_FLOAT, 0, 0);
        c.arrays.client_active = 0;
        c.bind_buffer(GL_ARRAY_BUFFER, n[0]);
        c.array_pointer(ArrayKind::Color, 4, GL_FLOAT, 0, 0);
        assert_eq!((c.arrays.vertex.buffer, c.arrays.color.buffer, c.arrays.tex_coords[1].buffer), (n[1], n[0], n[1]));
        c.delete_buffers(&[0, 9999, n[1]]);
        assert_eq!(c.get_error(), None);
        assert!(!c.is_buffer(n[1]));
        assert_eq!((c.arrays.element_buffer, c.arrays.vertex.buffer, c.arrays.tex_coords[1].buffer), (0, 0, 0));
        assert_eq!(c.arrays.vertex.ptr, 8, "the offset stays");
        assert_eq!((c.arrays.array_buffer, c.arrays.color.buffer), (n[0], n[0]));
    }

    #[test]
    fn data_sub_data_and_errors() {
        let mut c = ctx();
        c.buffer_data(GL_ARRAY_BUFFER, 4, None, GL_STATIC_DRAW);
        assert_eq!(c.get_error(), Some(GlError::InvalidOperation), "no buffer bound");
        c.bind_buffer(GL_ARRAY_BUFFER, 1);
        assert_eq!(c.get_buffer_parameter(GL_ARRAY_BUFFER, GL_BUFFER_USAGE), Some(GL_STATIC_DRAW as i32));
        assert_eq!(c.get_buffer_parameter(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS), Some(GL_READ_WRITE as i32));
        c.buffer_data(GL_ARRAY_BUFFER, -1, None, GL_STATIC_DRAW);
        assert_eq!(c.get_error(), Some(GlError::InvalidValue));
        c.buffer_data(GL_ARRAY_BUFFER, 4, None, GL_RGBA);
        assert_eq!(c.get_error(), Some(GlError::InvalidEnum));
        for u in [GL_STREAM_DRAW, GL_STREAM_READ, GL_STREAM_COPY, GL_STATIC_DRAW, GL_STATIC_READ, GL_STATIC_COPY, GL_DYNAMIC_DRAW, GL_DYNAMIC_READ, GL_DYNAMIC_COPY] {
            c.buffer_data(GL_ARRAY_BUFFER, 8, Some(&[1, 2, 3, 4, 5, 6, 7, 8]), u);
            assert_eq!(c.get_error(), None);
            assert_eq!(c.get_buffer_parameter(GL_ARRAY_BUFFER, GL_BUFFER_USAGE), Some(u as i32));
        }
        c.buffer_data(GL_ARRAY_BUFFER, 1 << 62, None, GL_STATIC_DRAW);
        assert_eq!(c.get_error(), Some(GlError::OutOfMemory));
        assert_eq!(c.get_buffer_parameter(GL_ARRAY_BUFFER, GL_BUFFER_SIZE), Some(0), "the buffer is left empty");
        c.buffer_data(GL_ARRAY_BUFFER, 8, Some(&[1, 2, 3, 4, 5, 6, 7, 8]), GL_STATIC_DRAW);
        c.buffer_sub_data(GL_ARRAY_BUFFER, 6, &[9, 9]);
        assert_eq!(c.get_buffer_sub_data(GL_ARRAY_BUFFER, 4, 4), Some(&[5u8, 6, 9, 9][..]));
        c.buffer_sub_data(GL_ARRAY_BUFFER, 7, &[9, 9]);
        assert_eq!(c.get_error(), Some(GlError::InvalidValue));
        assert!(c.get_buffer_sub_data(GL_ARRAY_BUFFER, -1, 2).is_none());
        assert_eq!(c.get_error(), Some(GlError::InvalidValue));
        assert!(c.get_buffer_sub_data(GL_ARRAY_BUFFER, isize::MAX, isize::MAX).is_none());
        assert_eq!(c.get_error(), Some(GlError::InvalidValue));
        assert_eq!(c.get_buffer_sub_data(GL_ARRAY_BUFFER, 8, 0), Some(&[][..]));
        assert_eq!(c.get_buffer_parameter(GL_ARRAY_BUFFER, GL_RGBA), None);
        assert_eq!(c.get_error(), Some(GlError::InvalidEnum));
        assert_eq!(c.get_buffer_parameter(GL_ELEMENT_ARRAY_BUFFER, GL_BUFFER_SIZE), None);
        assert_eq!(c.get_error(), Some(GlError::InvalidOperation));
    }

    #[test]
    fn map_state() {
        let mut c = ctx();
        c.bind_buffer(GL_ARRAY_BUFFER, 3);
        assert_eq!(c.map_buffer(GL_ARRAY_BUFFER, GL_READ_ONLY), None);
        assert_eq!(c.get_error(), Some(GlError::InvalidOperation), "an empty buffer");
        c.buffer_data(GL_ARRAY_BUFFER, 4, Some(&[1, 2, 3, 4]), GL_DYNAMIC_DRAW);
        assert_eq!(c.map_buffer(GL_ARRAY_BUFFER, GL_RGBA), None);
        assert_eq!(c.get_error(), Some(GlError::InvalidEnum));
        let p = c.map_buffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY).unwrap();
        assert_eq!(c.get_buffer_pointer(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER), Some(p));
        assert_eq!(c.get_buffer_parameter(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED), Some(1));
        assert_eq!(c.get_buffer_parameter(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS), Some(GL_WRITE_ONLY as i32));
        assert_eq!(c.map_buffer(GL_ARRAY_BUFFER, GL_READ_ONLY), None);
        assert_eq!(c.get_error(), Some(GlError::InvalidOperation), "mapped twice");
        c.buffer_sub_data(GL_ARRAY_BUFFER, 0, &[0]);
        assert_eq!(c.get_error(), Some(GlError::InvalidOperation));
        assert!(c.get_buffer_sub_data(GL_ARRAY_BUFFER, 0, 1).is_none());
        assert_eq!(c.get_error(), Some(GlError::InvalidOperation));
        assert_eq!(c.buffer_objects().for_draw(3).err(), Some(GlError::InvalidOperation), "drawing from a mapped buffer");
        assert!(c.unmap_buffer(GL_ARRAY_BUFFER));
        assert_eq!(c.get_buffer_pointer(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER), Some(0));
        assert_eq!(c.get_buffer_parameter(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS), Some(GL_READ_WRITE as i32));
        assert!(!c.unmap_buffer(GL_ARRAY_BUFFER));
        assert_eq!(c.get_error(), Some(GlError::InvalidOperation));
        assert!(c.buffer_objects().for_draw(3).is_ok());
        c.map_buffer(GL_ARRAY_BUFFER, GL_READ_WRITE).unwrap();
        c.buffer_data(GL_ARRAY_BUFFER, 2, None, GL_STATIC_DRAW);
        assert_eq!(c.get_buffer_parameter(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED), Some(0), "glBufferData unmaps");
        assert_eq!(c.get_error(), None);
        assert_eq!(c.buffer_objects().for_draw(4).err(), Some(GlError::InvalidOperation), "no such buffer");
    }

    #[test]
    fn not_inside_begin_end() {
        let mut c = ctx();
        c.bind_buffer(GL_ARRAY_BUFFER, 1);
        c.begin_raw(crate::types::PrimitiveMode::Points);
        c.bind_buffer(GL_ARRAY_BUFFER, 2);
        c.end_raw();
        assert_eq!(c.get_error(), Some(GlError::InvalidOperation));
        assert_eq!(c.arrays.array_buffer, 1);
        c.begin_raw(crate::types::PrimitiveMode::Points);
        assert!(!c.is_buffer(1));
        c.end_raw();
        assert_eq!(c.get_error(), Some(GlError::InvalidOperation));
    }
}
