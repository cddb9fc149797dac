//! Vertex batches: the structure-of-arrays form every vertex source fills
//! (glBegin/glEnd, vertex arrays, display lists; later evaluators and
//! glRasterPos). An attribute is either constant over the batch (the current
//! value when the batch began, which no call changed) or varying, with one
//! value per vertex: glVertex stores only what varies.
//!
//! A batch is processed in one pass per stage over all its vertices
//! ([`Context::process_batch`]): modelview and projection transform, colour
//! clamping (lighting, texture coordinate generation and fog join here), the
//! outcodes of the view volume and user clip planes, and the window
//! coordinates of every vertex; primitive assembly (`assemble.rs`) then reads
//! the processed arrays by index.

use crate::raster::WinVertex;
use glam::Vec4;

/// One attribute of a batch: a constant, or a value per vertex.
#[derive(Clone, Debug, Default)]
pub struct Attr<T: Copy> {
    /// The value of every vertex while `varying` is false; otherwise the
    /// value the next vertex takes.
    pub value: T,
    /// One value per vertex once `varying`.
    pub data: Vec<T>,
    /// Whether the values differ per vertex.
    pub varying: bool,
}

impl<T: Copy + PartialEq> Attr<T> {
    /// Starts a batch whose vertices take `v` until it changes.
    pub fn reset(&mut self, v: T) {
        self.value = v;
        self.data.clear();
        self.varying = false;
    }

    /// The attribute changes to `v` after `n` vertices.
    #[inline]
    pub fn set(&mut self, v: T, n: usize) {
        if !self.varying {
            if v == self.value {
                return;
            }
            if n > 0 {
                self.data.clear();
                self.data.resize(n, self.value);
                self.varying = true;
            }
        }
        self.value = v;
    }

    /// Stores the value of a new vertex.
    #[inline(always)]
    pub fn push(&mut self) {
        if self.varying {
            self.data.push(self.value);
        }
    }

    /// The value of vertex `i`.
    #[inline(always)]
    pub fn get(&self, i: usize) -> T {
        if self.varying {
            self.data.get(i).copied().unwrap_or(self.value)
        } else {
            self.value
        }
    }

    /// Appends the values of `src`'s vertices `range` after this batch's
    /// first `n` vertices.
    pub fn append(&mut self, src: &Attr<T>, range: std::ops::Range<usize>, n: usize) {
        if !src.varying {
            self.set(src.value, n);
            self.extend_const(range.len());
            return;
        }
        if !self.varying {
            self.data.clear();
            self.data.resize(n, self.value);
            self.varying = true;
        }
        if let Some(vals) = src.data.get(range) {
            self.data.extend_from_slice(vals);
            if let Some(&last) = vals.last() {
                self.value = last;
            }
        }
    }

    /// The per-vertex values, made varying first (the first `n` vertices
    /// take the value so far), for a caller that appends its own.
    pub fn varying_from(&mut self, n: usize) -> &mut Vec<T> {
        if !self.varying {
            self.data.clear();
            self.data.resize(n, self.value);
            self.varying = true;
        }
        &mut self.data
    }

    /// Appends the values of `src`'s vertices `elems` after this batch's
    /// first `n` vertices (a constant `src` gives its value to all).
    pub fn gather(&mut self, src: &Attr<T>, elems: impl Iterator<Item = usize>, n: usize) {
        if src.varying {
            let out = self.varying_from(n);
            out.extend(elems.map(|i| src.get(i)));
        } else {
            self.set(src.value, n);
            if self.varying {
                let v = self.value;
                self.data.extend(elems.map(|_| v));
            }
        }
    }

    /// After values were appended through [`Self::varying_from`] for the
    /// vertices up to `len`: the last one is the value the next vertex takes.
    fn settle(&mut self, len: usize) {
        if self.varying {
            if let Some(&last) = self.data.get(len.wrapping_sub(1)) {
                self.value = last;
            }
        }
    }

    /// Appends `count` vertices that take the current value.
    #[inline]
    pub fn extend_const(&mut self, count: usize) {
        if self.varying {
            let v = self.value;
            self.data.extend(std::iter::repeat_n(v, count));
        }
    }

    /// Keeps only the vertices `keep` (in that order) at the start.
    pub fn keep(&mut self, keep: &[usize]) {
        if self.varying {
            let vals: Vec<T> = keep.iter().map(|&i| self.get(i)).collect();
            self.data.clear();
            self.data.extend_from_slice(&vals);
        }
    }
}

/// Bits of [`Batch::touched`]-style attribute masks.
pub mod attr_bits {
    /// Primary colour.
    pub const COLOR: u16 = 1;
    /// Secondary colour.
    pub const SECONDARY: u16 = 2;
    /// Normal.
    pub const NORMAL: u16 = 4;
    /// Texture coordinates.
    pub const TEX: u16 = 8;
    /// Fog coordinate.
    pub const FOG: u16 = 16;
    /// Edge flag.
    pub const EDGE: u16 = 32;
    /// Texture coordinates of unit `u` (unit 0 is [`TEX`]).
    pub const fn tex_unit(u: usize) -> u16 {
        if u == 0 {
            TEX
        } else {
            64 << (u - 1)
        }
    }
}

/// Vertices in object coordinates with their attributes, as sent.
#[derive(Clone, Debug, Default)]
pub struct Batch {
    /// Object coordinates.
    pub obj: Vec<[f32; 4]>,
    /// Primary colour.
    pub color: Attr<[f32; 4]>,
    /// Secondary colour (stored; used once colour sum exists).
    pub secondary: Attr<[f32; 4]>,
    /// Normal.
    pub normal: Attr<[f32; 3]>,
    /// Texture coordinates of each unit.
    pub tex: [Attr<[f32; 4]>; crate::texture::MAX_UNITS],
    /// Fog coordinate.
    pub fog: Attr<f32>,
    /// Edge flag of the edge that starts at the vertex.
    pub edge: Attr<bool>,
    /// The materials of the vertex: an index into `materials`, or
    /// [`STATE_MATERIAL`] for those of the lighting state the batch was
    /// derived with (glMaterial between glBegin and glEnd changes them).
    pub material: Attr<u32>,
    /// Front and back materials set between glBegin and glEnd.
    pub materials: Vec<[crate::state::Material; 2]>,
}

/// [`Batch::material`]'s value for the materials of the derived state.
pub const STATE_MATERIAL: u32 = u32::MAX;

impl Batch {
    /// Empties the batch; its vertices will take the current values `cur`.
    pub fn reset(&mut self, cur: &crate::state::Current) {
        self.obj.clear();
        self.color.reset(cur.color);
        self.secondary.reset(cur.secondary_color);
        self.normal.reset(cur.normal);
        for (a, &t) in self.tex.iter_mut().zip(&cur.tex_coord) {
            a.reset(t);
        }
        self.fog.reset(cur.fog_coord);
        self.edge.reset(cur.edge_flag);
        self.material.reset(STATE_MATERIAL);
        self.materials.clear();
    }

    /// glMaterial between glBegin and glEnd: the vertices from now on take
    /// `next`; those before keep `old` (the materials until now).
    pub fn set_material(&mut self, old: [crate::state::Material; 2], next: [crate::state::Material; 2]) {
        if self.materials.is_empty() {
            self.materials.push(old);
            if !self.material.varying {
                self.material.value = 0;
            }
        }
        self.materials.push(next);
        let n = self.len();
        self.material.set((self.materials.len() - 1) as u32, n);
    }

    /// Number of vertices.
    #[inline(always)]
    pub fn len(&self) -> usize {
        self.obj.len()
    }

    /// Whether the batch holds no vertex.
    #[inline(always)]
    pub fn is_empty(&self) -> bool {
        self.obj.is_empty()
    }

    /// Appends a vertex with the attributes' current values.
    #[inline(always)]
    pub fn push(&mut self, obj: [f32; 4]) {
        self.obj.push(obj);
        self.color.push();
        self.secondary.push();
        self.normal.push();
        for a in self.tex.iter_mut() {
            a.push();
        }
        self.fog.push();
        self.edge.push();
        self.material.push();
    }

    /// After vertices were appended one attribute at a time
    /// ([`Attr::varying_from`]): the varying attributes that got no values
    /// get the current one, and each varying attribute's value becomes its
    /// last.
    pub(crate) fn fill_unset(&mut self) {
        let n = self.len();
        macro_rules! each {
            ($($a:expr),*) => {$(
                if $a.varying && $a.data.len() < n {
                    $a.extend_const(n - $a.data.len());
                }
                $a.settle(n);
            )*};
        }
        each!(self.color, self.secondary, self.normal, self.fog, self.edge, self.material);
        for a in self.tex.iter_mut() {
            each!(a);
        }
    }

    /// Keeps only the vertices `keep` (in that order), for a primitive that
    /// goes on into the next batch.
    pub fn keep(&mut self, keep: &[usize]) {
        let obj: Vec<[f32; 4]> = keep.iter().map(|&i| self.obj[i]).collect();
        self.obj.clear();
        self.obj.extend_from_slice(&obj);
        self.color.keep(keep);
        self.secondary.keep(keep);
        self.normal.keep(keep);
        for a in self.tex.iter_mut() {
            a.keep(keep);
        }
        self.fog.keep(keep);
        self.edge.keep(keep);
        self.material.keep(keep);
    }
}

/// The processed vertices of a batch, indexed like it.
#[derive(Clone, Debug, Default)]
pub struct Processed {
    /// Clip coordinates.
    pub clip: Vec<Vec4>,
    /// Eye coordinates (filled only when a stage needs them).
    pub eye: Vec<Vec4>,
    /// Colours clamped to [0, 1] (lit front colours with lighting).
    pub color: Vec<[f32; 4]>,
    /// Lit back colours (two-sided lighting only).
    pub back: Vec<[f32; 4]>,
    /// Varyings of the derived layout (empty when it has none).
    pub var: Vec<crate::raster::Vary>,
    /// Lit back secondary colours (two-sided lighting with a secondary colour).
    pub back_sec: Vec<[f32; 3]>,
    /// Outcodes against the view volume and the enabled user planes.
    pub outcode: Vec<u32>,
    /// Window coordinates (meaningful where the outcode is 0).
    pub win: Vec<WinVertex>,
    /// Edge flags.
    pub edge: Vec<bool>,
    /// Derived point sizes (with GL_POINT_DISTANCE_ATTENUATION only).
    pub size: Vec<f32>,
    /// Per triangle of a GL_TRIANGLES batch whose culling was decided
    /// before lighting ([`crate::vertex::assemble::lit_vertices`]): whether
    /// it survived (empty when not decided).
    pub tri_keep: Vec<bool>,
}
