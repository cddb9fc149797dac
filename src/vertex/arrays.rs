//! Client vertex arrays (OpenGL 1.5 §2.8): the array state
//! (GL_CLIENT_VERTEX_ARRAY_BIT), the checks of gl*Pointer and
//! glInterleavedArrays, and the fetch of array elements into a vertex batch.
//!
//! The core never dereferences a client pointer: the state keeps addresses
//! (for glGetPointerv), and a draw receives [`ClientArrays`], bounded byte
//! slices that the C boundary makes once the count or the largest index is
//! known (Rust callers make them from their own slices).

use super::batch::Batch;
use crate::enums::*;
use crate::error::GlError;

/// The kinds of array.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[allow(missing_docs)]
pub enum ArrayKind {
    Vertex,
    Normal,
    Color,
    SecondaryColor,
    FogCoord,
    Index,
    TexCoord,
    EdgeFlag,
}

impl ArrayKind {
    /// The array named by a glEnableClientState capability.
    pub fn from_cap(cap: u32) -> Option<ArrayKind> {
        Some(match cap {
            GL_VERTEX_ARRAY => ArrayKind::Vertex,
            GL_NORMAL_ARRAY => ArrayKind::Normal,
            GL_COLOR_ARRAY => ArrayKind::Color,
            GL_SECONDARY_COLOR_ARRAY => ArrayKind::SecondaryColor,
            GL_FOG_COORD_ARRAY => ArrayKind::FogCoord,
            GL_INDEX_ARRAY => ArrayKind::Index,
            GL_TEXTURE_COORD_ARRAY => ArrayKind::TexCoord,
            GL_EDGE_FLAG_ARRAY => ArrayKind::EdgeFlag,
            _ => return None,
        })
    }

    /// Whether `size` components are legal (table 2.4).
    fn size_ok(self, size: i32) -> bool {
        match self {
            ArrayKind::Vertex => (2..=4).contains(&size),
            ArrayKind::Normal | ArrayKind::SecondaryColor => size == 3,
            ArrayKind::Color => size == 3 || size == 4,
            ArrayKind::FogCoord | ArrayKind::Index | ArrayKind::EdgeFlag => size == 1,
            ArrayKind::TexCoord => (1..=4).contains(&size),
        }
    }

    /// Whether `ty` is a legal component type (table 2.4).
    fn type_ok(self, ty: u32) -> bool {
        match self {
            ArrayKind::Vertex | ArrayKind::TexCoord => matches!(ty, GL_SHORT | GL_INT | GL_FLOAT | GL_DOUBLE),
            ArrayKind::Normal => matches!(ty, GL_BYTE | GL_SHORT | GL_INT | GL_FLOAT | GL_DOUBLE),
            ArrayKind::Color | ArrayKind::SecondaryColor => matches!(
                ty,
                GL_BYTE | GL_UNSIGNED_BYTE | GL_SHORT | GL_UNSIGNED_SHORT | GL_INT | GL_UNSIGNED_INT | GL_FLOAT | GL_DOUBLE
            ),
            ArrayKind::FogCoord => matches!(ty, GL_FLOAT | GL_DOUBLE),
            ArrayKind::Index => matches!(ty, GL_UNSIGNED_BYTE | GL_SHORT | GL_INT | GL_FLOAT | GL_DOUBLE),
            ArrayKind::EdgeFlag => ty == GL_UNSIGNED_BYTE,
        }
    }
}

/// Bytes of one component of `ty`.
pub fn type_size(ty: u32) -> usize {
    match ty {
        GL_BYTE | GL_UNSIGNED_BYTE => 1,
        GL_SHORT | GL_UNSIGNED_SHORT => 2,
        GL_DOUBLE => 8,
        _ => 4,
    }
}

/// One array's state: enabled, size, type, stride, the client address or the
/// offset into a buffer object, and that buffer.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArrayPointer {
    /// glEnableClientState.
    pub enabled: bool,
    /// Components per element.
    pub size: i32,
    /// Component type.
    pub ty: u32,
    /// Stride as given (0: tightly packed).
    pub stride: i32,
    /// The client address (never dereferenced by the core), or with a
    /// nonzero `buffer` the offset into that buffer object.
    pub ptr: usize,
    /// GL_*_ARRAY_BUFFER_BINDING: the buffer bound to GL_ARRAY_BUFFER when
    /// gl*Pointer was called (0: client memory).
    pub buffer: u32,
}

impl ArrayPointer {
    fn new(size: i32, ty: u32) -> ArrayPointer {
        ArrayPointer { enabled: false, size, ty, stride: 0, ptr: 0, buffer: 0 }
    }
    /// Bytes of one element.
    pub fn elem_bytes(&self) -> usize {
        self.size.max(0) as usize * type_size(self.ty)
    }
    /// Bytes from one element to the next.
    pub fn step(&self) -> usize {
        if self.stride > 0 {
            self.stride as usize
        } else {
            self.elem_bytes()
        }
    }
    /// Bytes that elements `0..n` span, or `None` on overflow.
    pub fn span(&self, n: usize) -> Option<usize> {
        if n == 0 {
            return Some(0);
        }
        (n - 1).checked_mul(self.step())?.checked_add(self.elem_bytes())
    }
}

/// The vertex array state (GL_CLIENT_VERTEX_ARRAY_BIT).
#[derive(Clone, Copy, Debug, PartialEq)]
#[allow(missing_docs)]
pub struct ArrayState {
    pub vertex: ArrayPointer,
    pub normal: ArrayPointer,
    pub color: ArrayPointer,
    pub secondary_color: ArrayPointer,
    pub fog_coord: ArrayPointer,
    pub index: ArrayPointer,
    /// The texture coordinate array of each unit.
    pub tex_coords: [ArrayPointer; crate::texture::MAX_UNITS],
    /// GL_CLIENT_ACTIVE_TEXTURE as an index: the unit whose texture
    /// coordinate array the array calls address.
    pub client_active: usize,
    pub edge_flag: ArrayPointer,
    /// GL_EXT_vertex_array: the `count` of static elements last given to each
    /// array's gl*PointerEXT, indexed by `ArrayKind as usize` (GL_*_ARRAY_COUNT_EXT;
    /// the core gl*Pointer calls leave it alone). Only queried, never used.
    pub ext_count: [i32; 8],
    /// GL_EXT_compiled_vertex_array: GL_ARRAY_ELEMENT_LOCK_FIRST_EXT.
    pub lock_first: i32,
    /// GL_ARRAY_ELEMENT_LOCK_COUNT_EXT; 0 when the arrays are not locked.
    pub lock_count: i32,
    /// GL_ARRAY_BUFFER_BINDING (see [`crate::buffer`]).
    pub array_buffer: u32,
    /// GL_ELEMENT_ARRAY_BUFFER_BINDING.
    pub element_buffer: u32,
}

impl Default for ArrayState {
    fn default() -> Self {
        ArrayState {
            vertex: ArrayPointer::new(4, GL_FLOAT),
            normal: ArrayPointer::new(3, GL_FLOAT),
            color: ArrayPointer::new(4, GL_FLOAT),
            secondary_color: ArrayPointer::new(3, GL_FLOAT),
            fog_coord: ArrayPointer::new(1, GL_FLOAT),
            index: ArrayPointer::new(1, GL_FLOAT),
            tex_coords: [ArrayPointer::new(4, GL_FLOAT); crate::texture::MAX_UNITS],
            client_active: 0,
            edge_flag: ArrayPointer::new(1, GL_UNSIGNED_BYTE),
            ext_count: [0; 8],
            lock_first: 0,
            lock_count: 0,
            array_buffer: 0,
            element_buffer: 0,
        }
    }
}

impl ArrayState {
    /// The state of one array.
    pub fn get(&self, k: ArrayKind) -> &ArrayPointer {
        match k {
            ArrayKind::Vertex => &self.vertex,
            ArrayKind::Normal => &self.normal,
            ArrayKind::Color => &self.color,
            ArrayKind::SecondaryColor => &self.secondary_color,
            ArrayKind::FogCoord => &self.fog_coord,
            ArrayKind::Index => &self.index,
            ArrayKind::TexCoord => &self.tex_coords[self.client_active],
            ArrayKind::EdgeFlag => &self.edge_flag,
        }
    }

    /// The state of one array, mutable.
    pub fn get_mut(&mut self, k: ArrayKind) -> &mut ArrayPointer {
        match k {
            ArrayKind::Vertex => &mut self.vertex,
            ArrayKind::Normal => &mut self.normal,
            ArrayKind::Color => &mut self.color,
            ArrayKind::SecondaryColor => &mut self.secondary_color,
            ArrayKind::FogCoord => &mut self.fog_coord,
            ArrayKind::Index => &mut self.index,
            ArrayKind::TexCoord => &mut self.tex_coords[self.client_active],
            ArrayKind::EdgeFlag => &mut self.edge_flag,
        }
    }

    /// gl*Pointer: checks and stores one array's layout (§2.8: a negative
    /// stride or an illegal size is GL_INVALID_VALUE, an illegal type
    /// GL_INVALID_ENUM).
    pub fn set_pointer(&mut self, k: ArrayKind, size: i32, ty: u32, stride: i32, ptr: usize) -> Result<(), GlError> {
        if stride < 0 {
            return Err(GlError::InvalidValue);
        }
        if !k.type_ok(ty) {
            return Err(GlError::InvalidEnum);
        }
        if !k.size_ok(size) {
            return Err(GlError::InvalidValue);
        }
        let buffer = self.array_buffer;
        let a = self.get_mut(k);
        a.size = size;
        a.ty = ty;
        a.stride = stride;
        a.ptr = ptr;
        a.buffer = buffer;
        Ok(())
    }

    /// glInterleavedArrays (§2.8, table 2.5): sets the vertex, colour, normal
    /// and texture coordinate arrays for `format` at `ptr` (an offset into
    /// the buffer bound to GL_ARRAY_BUFFER, if any), enables those it uses and
    /// disables the others.
    pub fn interleaved(&mut self, format: u32, stride: i32, ptr: usize) -> Result<(), GlError> {
        if stride < 0 {
            return Err(GlError::InvalidValue);
        }
        let f = 4usize;
        let c = 4usize; // four unsigned bytes, already a multiple of f
        // (texcoord size, colour size and type, normal, vertex size, pc, pn, pv, s)
        let (st, sc, tc, en, sv, pc, pn, pv, s) = match format {
            GL_V2F => (0, 0, 0, false, 2, 0, 0, 0, 2 * f),
            GL_V3F => (0, 0, 0, false, 3, 0, 0, 0, 3 * f),
            GL_C4UB_V2F => (0, 4, GL_UNSIGNED_BYTE, false, 2, 0, 0, c, c + 2 * f),
            GL_C4UB_V3F => (0, 4, GL_UNSIGNED_BYTE, false, 3, 0, 0, c, c + 3 * f),
            GL_C3F_V3F => (0, 3, GL_FLOAT, false, 3, 0, 0, 3 * f, 6 * f),
            GL_N3F_V3F => (0, 0, 0, true, 3, 0, 0, 3 * f, 6 * f),
            GL_C4F_N3F_V3F => (0, 4, GL_FLOAT, true, 3, 0, 4 * f, 7 * f, 10 * f),
            GL_T2F_V3F => (2, 0, 0, false, 3, 0, 0, 2 * f, 5 * f),
            GL_T4F_V4F => (4, 0, 0, false, 4, 0, 0, 4 * f, 8 * f),
            GL_T2F_C4UB_V3F => (2, 4, GL_UNSIGNED_BYTE, false, 3, 2 * f, 0, c + 2 * f, c + 5 * f),
            GL_T2F_C3F_V3F => (2, 3, GL_FLOAT, false, 3, 2 * f, 0, 5 * f, 8 * f),
            GL_T2F_N3F_V3F => (2, 0, 0, true, 3, 0, 2 * f, 5 * f, 8 * f),
            GL_T2F_C4F_N3F_V3F => (2, 4, GL_FLOAT, true, 3, 2 * f, 6 * f, 9 * f, 12 * f),
            GL_T4F_C4F_N3F_V4F => (4, 4, GL_FLOAT, true, 4, 4 * f, 8 * f, 11 * f, 15 * f),
            _ => return Err(GlError::InvalidEnum),
        };
        let stride = if stride == 0 { s as i32 } else { stride };
        let buffer = self.array_buffer;
        self.edge_flag.enabled = false;
        self.index.enabled = false;
        self.secondary_color.enabled = false;
        self.fog_coord.enabled = false;
        let u = self.client_active;
        self.tex_coords[u].enabled = st > 0;
        if st > 0 {
            self.tex_coords[u] = ArrayPointer { enabled: true, size: st, ty: GL_FLOAT, stride, ptr, buffer };
        }
        self.color.enabled = sc > 0;
        if sc > 0 {
            self.color = ArrayPointer { enabled: true, size: sc, ty: tc, stride, ptr: ptr.wrapping_add(pc), buffer };
        }
        self.normal.enabled = en;
        if en {
            self.normal = ArrayPointer { enabled: true, size: 3, ty: GL_FLOAT, stride, ptr: ptr.wrapping_add(pn), buffer };
        }
        self.vertex = ArrayPointer { enabled: true, size: sv, ty: GL_FLOAT, stride, ptr: ptr.wrapping_add(pv), buffer };
        Ok(())
    }
}

/// One enabled array as bounded client memory.
#[derive(Clone, Copy, Debug)]
pub struct ArrayView<'a> {
    /// The bytes from the first element on.
    pub data: &'a [u8],
    /// Components per element.
    pub size: usize,
    /// Component type.
    pub ty: u32,
    /// Bytes from one element to the next.
    pub step: usize,
}

impl<'a> ArrayView<'a> {
    /// A view of `data` laid out as `p` says.
    pub fn new(data: &'a [u8], p: &ArrayPointer) -> ArrayView<'a> {
        ArrayView { data, size: p.size.max(0) as usize, ty: p.ty, step: p.step() }
    }

    /// Component `c` of element `i` as a float; `norm` maps integers to
    /// [-1, 1] or [0, 1] as table 2.9 says. Outside the data: 0.
    #[inline]
    fn component(&self, i: usize, c: usize, norm: bool) -> f32 {
        let ts = type_size(self.ty);
        let at = i.wrapping_mul(self.step).wrapping_add(c * ts);
        let Some(b) = self.data.get(at..at.wrapping_add(ts)) else { return 0.0 };
        macro_rules! rd {
            ($t:ty) => {
                <$t>::from_ne_bytes(b.try_into().unwrap_or_default())
            };
        }
        match (self.ty, norm) {
            (GL_BYTE, false) => rd!(i8) as f32,
            (GL_BYTE, true) => ((2.0 * rd!(i8) as f64 + 1.0) / 255.0) as f32,
            (GL_UNSIGNED_BYTE, false) => rd!(u8) as f32,
            (GL_UNSIGNED_BYTE, true) => rd!(u8) as f32 / 255.0,
            (GL_SHORT, false) => rd!(i16) as f32,
            (GL_SHORT, true) => ((2.0 * rd!(i16) as f64 + 1.0) / 65535.0) as f32,
            (GL_UNSIGNED_SHORT, false) => rd!(u16) as f32,
            (GL_UNSIGNED_SHORT, true) => (rd!(u16) as f64 / 65535.0) as f32,
            (GL_INT, false) => rd!(i32) as f32,
            (GL_INT, true) => ((2.0 * rd!(i32) as f64 + 1.0) / 4294967295.0) as f32,
            (GL_UNSIGNED_INT, false) => rd!(u32) as f32,
            (GL_UNSIGNED_INT, true) => (rd!(u32) as f64 / 4294967295.0) as f32,
            (GL_DOUBLE, _) => rd!(f64) as f32,
            _ => rd!(f32),
        }
    }

    /// Element `i` as up to four floats over `default` (missing components keep it).
    #[inline]
    pub fn get4(&self, i: usize, norm: bool, default: [f32; 4]) -> [f32; 4] {
        let mut v = default;
        // Fast path for tightly read floats.
        if self.ty == GL_FLOAT {
            let at = i.wrapping_mul(self.step);
            if let Some(b) = self.data.get(at..at.wrapping_add(4 * self.size)) {
                for (c, d) in v.iter_mut().zip(b.chunks_exact(4)) {
                    *c = f32::from_ne_bytes([d[0], d[1], d[2], d[3]]);
                }
                return v;
            }
            return [0.0; 4];
        }
        for (c, d) in v.iter_mut().enumerate().take(self.size) {
            *d = self.component(i, c, norm);
        }
        v
    }

    /// Element `i` of an edge-flag array.
    #[inline]
    pub fn flag(&self, i: usize) -> bool {
        self.data.get(i.wrapping_mul(self.step)).is_some_and(|&b| b != 0)
    }

    /// Appends elements `elems` as up to four floats over `default` to
    /// `out`, keeping the first `N` components: [`Self::get4`] for many
    /// elements, with the component type and count decided once.
    #[inline]
    fn column<const N: usize>(&self, elems: impl Iterator<Item = usize>, norm: bool, default: [f32; 4], out: &mut Vec<[f32; N]>) {
        let keep = |v: [f32; 4]| std::array::from_fn::<f32, N, _>(|k| v[k]);
        match (self.ty, self.size) {
            (GL_FLOAT, 1) => out.extend(elems.map(|i| keep(self.floats::<1>(i, default)))),
            (GL_FLOAT, 2) => out.extend(elems.map(|i| keep(self.floats::<2>(i, default)))),
            (GL_FLOAT, 3) => out.extend(elems.map(|i| keep(self.floats::<3>(i, default)))),
            (GL_FLOAT, 4) => out.extend(elems.map(|i| keep(self.floats::<4>(i, default)))),
            _ => out.extend(elems.map(|i| keep(self.get4(i, norm, default)))),
        }
    }

    /// Element `i` of a float array of `S` components over `default`
    /// (outside the data: zeros, as [`Self::get4`]).
    #[inline(always)]
    fn floats<const S: usize>(&self, i: usize, default: [f32; 4]) -> [f32; 4] {
        let at = i.wrapping_mul(self.step);
        let Some(b) = self.data.get(at..at.wrapping_add(4 * S)) else { return [0.0; 4] };
        let mut v = default;
        for (k, c) in v.iter_mut().enumerate().take(S) {
            *c = f32::from_ne_bytes([b[4 * k], b[4 * k + 1], b[4 * k + 2], b[4 * k + 3]]);
        }
        v
    }
}

/// The enabled arrays of a draw, bounded.
#[derive(Clone, Copy, Debug, Default)]
#[allow(missing_docs)]
pub struct ClientArrays<'a> {
    pub vertex: Option<ArrayView<'a>>,
    pub normal: Option<ArrayView<'a>>,
    pub color: Option<ArrayView<'a>>,
    pub secondary_color: Option<ArrayView<'a>>,
    pub fog_coord: Option<ArrayView<'a>>,
    /// Unit 0's texture coordinates.
    pub tex_coord: Option<ArrayView<'a>>,
    /// The texture coordinates of units 1, 2, ...
    pub tex_units: [Option<ArrayView<'a>>; crate::texture::MAX_UNITS - 1],
    pub edge_flag: Option<ArrayView<'a>>,
}

impl ClientArrays<'_> {
    /// The attributes these arrays give (bits of `batch::attr_bits`).
    pub fn attributes(&self) -> u16 {
        use super::batch::attr_bits::*;
        let mut m = 0;
        for (on, bit) in [
            (self.color.is_some(), COLOR),
            (self.secondary_color.is_some(), SECONDARY),
            (self.normal.is_some(), NORMAL),
            (self.tex_coord.is_some(), TEX),
            (self.tex_units[0].is_some(), tex_unit(1)),
            (self.tex_units[1].is_some(), tex_unit(2)),
            (self.tex_units[2].is_some(), tex_unit(3)),
            (self.fog_coord.is_some(), FOG),
            (self.edge_flag.is_some(), EDGE),
        ] {
            if on {
                m |= bit;
            }
        }
        m
    }

    /// Appends array elements `elems` to `b` (§2.8: the arrays enabled give
    /// the attributes, the others keep the batch's values), one array at a
    /// time; the enabled arrays' attributes become varying.
    pub fn fetch_many(&self, b: &mut Batch, elems: impl Iterator<Item = usize> + Clone) {
        let n = b.len();
        let (ones, zeros) = ([0.0, 0.0, 0.0, 1.0], [0.0; 4]);
        if let Some(a) = &self.color {
            a.column(elems.clone(), true, ones, b.color.varying_from(n));
        }
        if let Some(a) = &self.secondary_color {
            a.column(elems.clone(), true, ones, b.secondary.varying_from(n));
        }
        if let Some(a) = &self.normal {
            a.column(elems.clone(), true, zeros, b.normal.varying_from(n));
        }
        if let Some(a) = &self.tex_coord {
            a.column(elems.clone(), false, ones, b.tex[0].varying_from(n));
        }
        for (u, a) in self.tex_units.iter().enumerate() {
            if let Some(a) = a {
                a.column(elems.clone(), false, ones, b.tex[u + 1].varying_from(n));
            }
        }
        if let Some(a) = &self.fog_coord {
            let out = b.fog.varying_from(n);
            out.extend(elems.clone().map(|i| a.get4(i, false, zeros)[0]));
        }
        if let Some(a) = &self.edge_flag {
            let out = b.edge.varying_from(n);
            out.extend(elems.clone().map(|i| a.flag(i)));
        }
        match &self.vertex {
            Some(a) => a.column(elems, false, ones, &mut b.obj),
            None => b.obj.extend(elems.map(|_| ones)),
        }
        b.fill_unset();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pointer_checks() {
        let mut s = ArrayState::default();
        assert_eq!(s.set_pointer(ArrayKind::Vertex, 1, GL_FLOAT, 0, 0), Err(GlError::InvalidValue));
        assert_eq!(s.set_pointer(ArrayKind::Vertex, 3, GL_UNSIGNED_BYTE, 0, 0), Err(GlError::InvalidEnum));
        assert_eq!(s.set_pointer(ArrayKind::Vertex, 3, GL_FLOAT, -4, 0), Err(GlError::InvalidValue));
        assert_eq!(s.set_pointer(ArrayKind::Color, 4, GL_UNSIGNED_BYTE, 0, 16), Ok(()));
        assert_eq!(s.color.step(), 4);
        assert_eq!(s.color.span(3), Some(12));
    }

    #[test]
    fn views_read_every_type_and_stay_in_bounds() {
        let bytes: Vec<u8> = [1.5f32, -2.0, 3.25].iter().flat_map(|f| f.to_ne_bytes()).collect();
        let p = ArrayPointer { enabled: true, size: 3, ty: GL_FLOAT, stride: 0, ptr: 0, buffer: 0 };
        let v = ArrayView::new(&bytes, &p);
        assert_eq!(v.get4(0, false, [0.0, 0.0, 0.0, 1.0]), [1.5, -2.0, 3.25, 1.0]);
        assert_eq!(v.get4(5, false, [9.0; 4]), [0.0; 4]);
        let ub = [255u8, 0, 51, 255];
        let p = ArrayPointer { enabled: true, size: 4, ty: GL_UNSIGNED_BYTE, stride: 0, ptr: 0, buffer: 0 };
        let v = ArrayView::new(&ub, &p);
        assert_eq!(v.get4(0, true, [0.0; 4]), [1.0, 0.0, 0.2, 1.0]);
        let d: Vec<u8> = [0.5f64, 2.0].iter().flat_map(|f| f.to_ne_bytes()).collect();
        let p = ArrayPointer { enabled: true, size: 2, ty: GL_DOUBLE, stride: 0, ptr: 0, buffer: 0 };
        assert_eq!(ArrayView::new(&d, &p).get4(0, false, [0.0, 0.0, 0.0, 1.0]), [0.5, 2.0, 0.0, 1.0]);
    }

    #[test]
    fn interleaved_sets_the_table() {
        let mut s = ArrayState::default();
        s.edge_flag.enabled = true;
        s.interleaved(GL_T2F_C4UB_V3F, 0, 1000).unwrap();
        assert!(!s.edge_flag.enabled && s.tex_coords[0].enabled && s.color.enabled && !s.normal.enabled);
        assert_eq!((s.color.ptr, s.color.ty, s.color.stride), (1008, GL_UNSIGNED_BYTE, 24));
        assert_eq!((s.vertex.ptr, s.vertex.size), (1012, 3));
        assert_eq!(s.interleaved(GL_RGBA, 0, 0), Err(GlError::InvalidEnum));
    }
}

impl crate::context::Context {
    /// gl*Pointer: the layout and client address of one array.
    #[doc(hidden)]
    pub fn array_pointer(&mut self, k: ArrayKind, size: i32, ty: u32, stride: i32, ptr: usize) {
        if let Err(e) = self.arrays.set_pointer(k, size, ty, stride, ptr) {
            self.record_error(e);
        }
    }

    /// glEnableClientState / glDisableClientState.
    #[doc(hidden)]
    pub fn client_state(&mut self, cap: u32, on: bool) {
        match ArrayKind::from_cap(cap) {
            Some(k) => self.arrays.get_mut(k).enabled = on,
            None => self.record_error(GlError::InvalidEnum),
        }
    }

    /// gl*PointerEXT (GL_EXT_vertex_array): gl*Pointer plus `count`, the number
    /// of static elements, kept for GL_*_ARRAY_COUNT_EXT (a negative count is
    /// GL_INVALID_VALUE, as a negative stride is).
    #[doc(hidden)]
    pub fn array_pointer_ext(&mut self, k: ArrayKind, size: i32, ty: u32, stride: i32, count: i32, ptr: usize) {
        if count < 0 {
            self.record_error_why(GlError::InvalidValue, || format!("negative count {count}"));
            return;
        }
        match self.arrays.set_pointer(k, size, ty, stride, ptr) {
            Ok(()) => self.arrays.ext_count[k as usize] = count,
            Err(e) => self.record_error(e),
        }
    }

    /// glLockArraysEXT (GL_EXT_compiled_vertex_array): a hint that elements
    /// `first..first + count` of the enabled arrays will not change until
    /// glUnlockArraysEXT; drawing is unaffected. Executed immediately, also
    /// while a display list is compiled. Checks in Mesa's order: inside
    /// glBegin/glEnd, then `first` < 0 or `count` <= 0 (GL_INVALID_VALUE), then
    /// already locked (GL_INVALID_OPERATION).
    #[doc(hidden)]
    pub fn lock_arrays(&mut self, first: i32, count: i32) {
        if !self.outside() {
            return;
        }
        if first < 0 {
            self.record_error_why(GlError::InvalidValue, || format!("negative first {first}"));
        } else if count <= 0 {
            self.record_error_why(GlError::InvalidValue, || format!("count {count} is not positive"));
        } else if self.arrays.lock_count != 0 {
            self.record_error_why(GlError::InvalidOperation, || "the arrays are already locked".into());
        } else {
            self.arrays.lock_first = first;
            self.arrays.lock_count = count;
        }
    }

    /// glUnlockArraysEXT: GL_INVALID_OPERATION when the arrays are not locked.
    #[doc(hidden)]
    pub fn unlock_arrays(&mut self) {
        if !self.outside() {
            return;
        }
        if self.arrays.lock_count == 0 {
            self.record_error_why(GlError::InvalidOperation, || "the arrays are not locked".into());
            return;
        }
        self.arrays.lock_first = 0;
        self.arrays.lock_count = 0;
    }

    /// glInterleavedArrays.
    #[doc(hidden)]
    pub fn interleaved_arrays(&mut self, format: u32, stride: i32, ptr: usize) {
        if !self.outside() {
            return;
        }
        if let Err(e) = self.arrays.interleaved(format, stride, ptr) {
            self.record_error(e);
        }
    }

    /// The array state (for the C boundary, which bounds the client memory).
    #[doc(hidden)]
    pub fn array_state(&self) -> &ArrayState {
        &self.arrays
    }

    /// glGetPointerv: the address of an array (0 for an unknown name, with
    /// GL_INVALID_ENUM).
    #[doc(hidden)]
    pub fn get_pointer(&mut self, pname: u32) -> usize {
        let k = match pname {
            GL_VERTEX_ARRAY_POINTER => ArrayKind::Vertex,
            GL_NORMAL_ARRAY_POINTER => ArrayKind::Normal,
            GL_COLOR_ARRAY_POINTER => ArrayKind::Color,
            GL_SECONDARY_COLOR_ARRAY_POINTER => ArrayKind::SecondaryColor,
            GL_FOG_COORD_ARRAY_POINTER => ArrayKind::FogCoord,
            GL_INDEX_ARRAY_POINTER => ArrayKind::Index,
            GL_TEXTURE_COORD_ARRAY_POINTER => ArrayKind::TexCoord,
            GL_EDGE_FLAG_ARRAY_POINTER => ArrayKind::EdgeFlag,
            GL_FEEDBACK_BUFFER_POINTER => return self.render.feedback.buffer,
            GL_SELECTION_BUFFER_POINTER => return self.render.select.buffer,
            _ => {
                self.record_error(GlError::InvalidEnum);
                return 0;
            }
        };
        self.arrays.get(k).ptr
    }
}
