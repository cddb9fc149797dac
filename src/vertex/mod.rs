//! The vertex front end (OpenGL 1.5 §2.6–§2.14): every source of vertices —
//! glBegin/glEnd, client vertex arrays, display lists — fills a [`Batch`];
//! the batch is processed as a whole (transform, clamp, outcodes, window
//! coordinates; `Context::process_batch`) and its primitives are assembled by
//! index (`assemble.rs`) and sent to the sink: the raster queue.
//!
//! Long primitives are processed in batches of about [`BATCH_VERTICES`]
//! vertices; the vertices a primitive still needs (the last two of a strip,
//! the first of a fan or polygon) are carried into the next batch, so a
//! primitive of any length holds at most a batch of vertices at a time.

pub mod arrays;
mod assemble;
pub mod offset;
pub mod batch;
pub(crate) mod process;
mod rasterpos;

use crate::context::Context;
use crate::error::{GlError, GlResult};
use crate::types::*;
use arrays::ClientArrays;
use batch::Batch;

/// Vertices processed together.
pub const BATCH_VERTICES: usize = 1024;

/// How a primitive goes on from one batch into the next.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Carry {
    /// GL_TRIANGLE_STRIP: the batch's first triangle has an odd number.
    pub strip_odd: bool,
    /// GL_LINE_LOOP: vertex 0 is the loop's first vertex, vertex 1 the end of
    /// the previous segment (no segment from 0 to 1).
    pub loop_cont: bool,
    /// GL_POLYGON: vertex 0 is the polygon's first vertex, vertex 1 the last
    /// of the previous batch (the fan's first triangle is already drawn).
    pub poly_cont: bool,
}

/// The primitive being assembled between glBegin and glEnd.
#[derive(Clone, Debug)]
pub(crate) struct Immediate {
    /// The glBegin mode.
    pub mode: PrimitiveMode,
    /// Vertices received since glBegin.
    pub count: usize,
    /// State carried between batches.
    pub carry: Carry,
}

/// The positions of a batch a primitive of `mode` still needs after the
/// first `n` were assembled (not at the end), and how it goes on.
fn carried(mode: PrimitiveMode, n: usize, carry: &mut Carry) -> Vec<usize> {
    match mode {
        PrimitiveMode::Points => vec![],
        PrimitiveMode::Lines => (n - n % 2..n).collect(),
        PrimitiveMode::Triangles => (n - n % 3..n).collect(),
        PrimitiveMode::Quads => (n - n % 4..n).collect(),
        PrimitiveMode::LineStrip => (n.saturating_sub(1)..n).collect(),
        // A polygon's last triangle waits for the next batch (at the end it
        // has the closing edge): vertex 0 and the last two are kept.
        PrimitiveMode::Polygon => {
            if n >= 4 {
                carry.poly_cont = true;
                vec![0, n - 2, n - 1]
            } else {
                (0..n).collect()
            }
        }
        PrimitiveMode::LineLoop | PrimitiveMode::TriangleFan => {
            if mode == PrimitiveMode::LineLoop && n >= 2 {
                carry.loop_cont = true;
            }
            if n >= 2 {
                vec![0, n - 1]
            } else {
                (0..n).collect()
            }
        }
        PrimitiveMode::TriangleStrip => {
            if n >= 3 && (n - 2) % 2 == 1 {
                carry.strip_odd = !carry.strip_odd;
            }
            (n.saturating_sub(2)..n).collect()
        }
        PrimitiveMode::QuadStrip => {
            let q = if n >= 4 { (n - 2) / 2 } else { 0 };
            (2 * q..n).collect()
        }
    }
}

impl Context {
    /// glBegin as C calls it (Rust callers use [`Context::begin`], whose guard ends the primitive).
    pub(crate) fn begin_raw(&mut self, mode: PrimitiveMode) {
        if self.save(|| crate::dlist::Cmd::Begin(mode)) {
            return;
        }
        if self.imm.is_some() {
            self.record_error(GlError::InvalidOperation);
            return;
        }
        self.derive();
        self.batch.reset(&self.st.current);
        self.imm = Some(Immediate { mode, count: 0, carry: Carry::default() });
    }

    /// glEnd: assembles what is left (closes line loops, draws polygons).
    pub(crate) fn end_raw(&mut self) {
        if self.save(|| crate::dlist::Cmd::End) {
            return;
        }
        let Some(imm) = self.imm.take() else {
            self.record_error(GlError::InvalidOperation);
            return;
        };
        self.run_batch(imm.mode, imm.count, imm.carry, true, None);
        self.after_primitive();
    }

    /// After a primitive: materials set between glBegin and glEnd, and the
    /// colour that colour material tracks, become the lighting state.
    fn after_primitive(&mut self) {
        if !self.batch.materials.is_empty() {
            self.batch.materials.clear();
            self.mark(crate::state::Dirty::LIGHTING);
        }
        self.track_color();
    }

    /// glVertex4f: appends a vertex to the open primitive. Outside
    /// Begin/End it does nothing (the result is undefined by the spec).
    /// Rust callers give vertices to the guard of [`Context::begin`].
    #[inline]
    pub(crate) fn vertex4f(&mut self, x: f32, y: f32, z: f32, w: f32) {
        if self.save(|| crate::dlist::Cmd::Vertex([x, y, z, w])) {
            return;
        }
        let Some(imm) = self.imm.as_mut() else { return };
        imm.count += 1;
        self.batch.push([x, y, z, w]);
        if self.batch.len() >= self.batch_limit {
            self.continue_batch();
        }
    }

    /// Assembles the full batch of the open primitive and keeps what the
    /// primitive still needs.
    fn continue_batch(&mut self) {
        let Some(imm) = self.imm.as_mut() else { return };
        let (mode, count, carry_in) = (imm.mode, imm.count, imm.carry);
        let n = self.batch.len();
        let mut carry = carry_in;
        let keep = carried(mode, n, &mut carry);
        self.run_batch(mode, count, carry_in, false, None);
        self.batch.keep(&keep);
        if let Some(imm) = self.imm.as_mut() {
            imm.carry = carry;
        }
    }

    /// Processes the batch and assembles its primitives; `elts` (if any)
    /// gives the order of its vertices.
    fn run_batch(&mut self, mode: PrimitiveMode, count: usize, carry: Carry, at_end: bool, elts: Option<&[u32]>) {
        if self.batch.is_empty() {
            return;
        }
        let n = elts.map_or(self.batch.len(), |e| e.len());
        self.process_batch(mode, n, elts);
        self.assemble(mode, n, elts, carry, at_end, count);
    }

    /// Vertices of the open primitive held in the batch (at most about
    /// the batch limit, however long the primitive; for tests).
    #[doc(hidden)]
    pub fn pending_vertices(&self) -> usize {
        self.batch.len()
    }

    /// Sets the number of vertices processed together (at least 4; for tests
    /// of the split of long primitives).
    #[doc(hidden)]
    pub fn set_batch_limit(&mut self, n: usize) {
        self.batch_limit = n.max(4);
    }

    /// glVertex3f.
    pub(crate) fn vertex3f(&mut self, x: f32, y: f32, z: f32) {
        self.vertex4f(x, y, z, 1.0);
    }

    /// glVertex2f.
    pub(crate) fn vertex2f(&mut self, x: f32, y: f32) {
        self.vertex4f(x, y, 0.0, 1.0);
    }

    /// glRectf: a polygon (x1,y1) (x2,y1) (x2,y2) (x1,y2) at z = 0.
    pub fn rect(&mut self, x1: f32, y1: f32, x2: f32, y2: f32) {
        if self.save(|| crate::dlist::Cmd::Rect([x1, y1, x2, y2])) {
            return;
        }
        if !self.outside() {
            return;
        }
        self.unrecorded(|c| {
            c.begin_raw(PrimitiveMode::Polygon);
            c.vertex2f(x1, y1);
            c.vertex2f(x2, y1);
            c.vertex2f(x2, y2);
            c.vertex2f(x1, y2);
            c.end_raw();
        });
    }

    // ----- vertex arrays (§2.8) ----------------------------------------------

    /// glDrawArrays over arrays the caller has bounded to `first + count`
    /// elements (elements past the end of an array read as zeros).
    /// `Err(InvalidValue)` for a negative `first` or `count`.
    pub fn draw_arrays(&mut self, mode: PrimitiveMode, first: i32, count: i32, arrays: &ClientArrays) -> GlResult {
        if first < 0 || count < 0 {
            // Checked before Begin/End, as Mesa does.
            if !self.outside() {
                return Err(GlError::InvalidOperation);
            }
            return self.reject(GlError::InvalidValue);
        }
        if !self.outside() {
            return Err(GlError::InvalidOperation);
        }
        let (first, count) = (first as usize, count as usize);
        if arrays.vertex.is_none() || count == 0 {
            return Ok(());
        }
        if self.compiling() {
            // Dereferenced now: the list keeps the vertices.
            let mut b = Batch::default();
            b.reset(&self.st.current);
            arrays.fetch_many(&mut b, first..first + count);
            let touched = arrays.attributes();
            let executes = self.save(|| crate::dlist::Cmd::Draw(mode, std::sync::Arc::new(b), touched));
            if executes {
                return Ok(());
            }
        }
        self.draw_from(mode, count, |b, r| arrays.fetch_many(b, first + r.start..first + r.end));
        Ok(())
    }

    /// Draws `count` vertices as one primitive of `mode`, in batches;
    /// `fetch(batch, range)` appends the vertices `range` of the `count`.
    pub(crate) fn draw_from(&mut self, mode: PrimitiveMode, count: usize, mut fetch: impl FnMut(&mut Batch, std::ops::Range<usize>)) {
        self.derive();
        self.batch.reset(&self.st.current);
        self.imm = Some(Immediate { mode, count: 0, carry: Carry::default() });
        let mut k = 0;
        while k < count {
            let room = self.batch_limit.saturating_sub(self.batch.len()).max(1);
            let end = (k + room).min(count);
            fetch(&mut self.batch, k..end);
            if let Some(imm) = self.imm.as_mut() {
                imm.count += end - k;
            }
            k = end;
            if self.batch.len() >= self.batch_limit {
                self.continue_batch();
            }
        }
        let imm = self.imm.take();
        if let Some(imm) = imm {
            self.run_batch(mode, imm.count, imm.carry, true, None);
        }
    }

    /// Draws a recorded batch (a display list's glDrawArrays /
    /// glDrawElements): the attributes in `touched` came from enabled arrays;
    /// the others take the current values when the list executes.
    pub(crate) fn draw_batch(&mut self, mode: PrimitiveMode, b: &Batch, touched: u16) {
        if !self.outside() {
            return;
        }
        self.draw_compiled(mode, b, touched, false);
    }

    /// Replays a primitive compiled into a display list (glBegin, attribute
    /// and vertex calls, glEnd): the vertices are appended to the batch in
    /// bulk. `touched` says which attributes the list sets (each before its
    /// first vertex); the others take the current values, and the touched
    /// ones stay current afterwards (with `set_current`), as the calls would
    /// leave them.
    pub(crate) fn draw_compiled(&mut self, mode: PrimitiveMode, b: &Batch, touched: u16, set_current: bool) {
        use batch::attr_bits::*;
        self.begin_raw(mode);
        let n = b.len();
        let mut k = 0;
        while k < n {
            if self.imm.is_none() {
                break;
            }
            let m = self.batch.len();
            let end = (k + self.batch_limit.saturating_sub(m).max(1)).min(n);
            let dst = &mut self.batch;
            dst.obj.extend_from_slice(&b.obj[k..end]);
            macro_rules! attr {
                ($bit:expr, $f:ident) => {
                    if touched & $bit != 0 {
                        dst.$f.append(&b.$f, k..end, m);
                    } else {
                        dst.$f.extend_const(end - k);
                    }
                };
            }
            attr!(COLOR, color);
            attr!(SECONDARY, secondary);
            attr!(NORMAL, normal);
            for u in 0..crate::texture::MAX_UNITS {
                if touched & tex_unit(u) != 0 {
                    dst.tex[u].append(&b.tex[u], k..end, m);
                } else {
                    dst.tex[u].extend_const(end - k);
                }
            }
            attr!(FOG, fog);
            attr!(EDGE, edge);
            dst.material.extend_const(end - k);
            if let Some(imm) = self.imm.as_mut() {
                imm.count += end - k;
            }
            k = end;
            if self.batch.len() >= self.batch_limit {
                self.continue_batch();
            }
        }
        let cur = &mut self.st.current;
        let touched = if set_current { touched } else { 0 };
        if touched & COLOR != 0 {
            cur.color = b.color.value;
        }
        if touched & SECONDARY != 0 {
            cur.secondary_color = b.secondary.value;
        }
        if touched & NORMAL != 0 {
            cur.normal = b.normal.value;
        }
        for u in 0..crate::texture::MAX_UNITS {
            if touched & tex_unit(u) != 0 {
                cur.tex_coord[u] = b.tex[u].value;
            }
        }
        if touched & FOG != 0 {
            cur.fog_coord = b.fog.value;
        }
        if touched & EDGE != 0 {
            cur.edge_flag = b.edge.value;
        }
        self.end_raw();
    }

    /// glDrawElements / glDrawRangeElements over `indices` (already widened
    /// to u32) and arrays bounded to the largest index + 1. Each distinct
    /// vertex of a batch is fetched and transformed once.
    pub fn draw_elements(&mut self, mode: PrimitiveMode, indices: &[u32], arrays: &ClientArrays) {
        if !self.outside() {
            return;
        }
        if arrays.vertex.is_none() || indices.is_empty() {
            return;
        }
        if self.compiling() {
            // The list keeps the distinct vertices once and the indices
            // into them: it replays as this draw does, vertex for vertex.
            let (uniq, local) = distinct(indices);
            let mut b = Batch::default();
            b.reset(&self.st.current);
            arrays.fetch_many(&mut b, uniq.iter().map(|&i| i as usize));
            let touched = arrays.attributes();
            if self.save(|| crate::dlist::Cmd::DrawElements(mode, std::sync::Arc::new(b), local.into(), touched)) {
                return;
            }
        }
        self.draw_indexed(mode, indices, arrays);
    }

    /// A display list's glDrawElements: `indices` into the vertices of `b`,
    /// whose attributes in `touched` came from enabled arrays.
    pub(crate) fn draw_stored_elements(&mut self, mode: PrimitiveMode, b: &Batch, indices: &[u32], touched: u16) {
        if !self.outside() {
            return;
        }
        self.draw_indexed(mode, indices, &Stored { b, touched });
    }

    /// Draws the vertices `indices` of `src` as one primitive of `mode`, in
    /// batches of distinct vertices.
    fn draw_indexed(&mut self, mode: PrimitiveMode, indices: &[u32], src: &impl Source) {
        if indices.is_empty() {
            return;
        }
        self.derive();
        let mut carry = Carry::default();
        let mut elts: Vec<u32> = Vec::new();
        let mut local: Vec<u32> = Vec::new();
        let (mut uniq, mut map): (Vec<u32>, Vec<u32>) = (Vec::new(), Vec::new());
        let mut pos = 0;
        // Batches of positions; each keeps the positions the next one needs.
        let chunk = self.batch_limit;
        while pos < indices.len() {
            let take = chunk.min(indices.len() - pos);
            elts.extend_from_slice(&indices[pos..pos + take]);
            pos += take;
            let at_end = pos >= indices.len();
            // Distinct vertices of this batch, fetched once each.
            let lo = *elts.iter().min().unwrap_or(&0);
            let hi = *elts.iter().max().unwrap_or(&0);
            self.batch.reset(&self.st.current);
            local.clear();
            uniq.clear();
            if (hi - lo) as usize <= 2 * elts.len() {
                map.clear();
                map.resize((hi - lo) as usize + 1, u32::MAX);
                for &e in &elts {
                    let slot = &mut map[(e - lo) as usize];
                    if *slot == u32::MAX {
                        *slot = uniq.len() as u32;
                        uniq.push(e);
                    }
                    local.push(*slot);
                }
            } else {
                uniq.extend_from_slice(&elts);
                uniq.sort_unstable();
                uniq.dedup();
                local.extend(elts.iter().map(|e| uniq.binary_search(e).unwrap_or(0) as u32));
            }
            src.fetch_many(&mut self.batch, uniq.iter().map(|&e| e as usize));
            let carry_in = carry;
            let keep = if at_end { Vec::new() } else { carried(mode, elts.len(), &mut carry) };
            self.run_batch(mode, indices.len(), carry_in, at_end, Some(&local));
            let kept: Vec<u32> = keep.iter().map(|&k| elts[k]).collect();
            elts.clear();
            elts.extend_from_slice(&kept);
        }
    }

    /// glArrayElement: the attributes of element `i` of the enabled arrays,
    /// then its vertex, as the immediate-mode calls would give them (§2.8).
    pub fn array_element(&mut self, i: usize, arrays: &ClientArrays) {
        if let Some(a) = &arrays.edge_flag {
            self.edge_flag(a.flag(i));
        }
        if let Some(a) = &arrays.tex_coord {
            let t = a.get4(i, false, [0.0, 0.0, 0.0, 1.0]);
            self.tex_coord4f(t[0], t[1], t[2], t[3]);
        }
        for (u, a) in arrays.tex_units.iter().enumerate() {
            if let Some(a) = a {
                let t = a.get4(i, false, [0.0, 0.0, 0.0, 1.0]);
                self.multi_tex_coord4f(crate::enums::GL_TEXTURE0 + 1 + u as u32, t[0], t[1], t[2], t[3]);
            }
        }
        if let Some(a) = &arrays.fog_coord {
            self.fog_coord(a.get4(i, false, [0.0; 4])[0]);
        }
        if let Some(a) = &arrays.secondary_color {
            let c = a.get4(i, true, [0.0, 0.0, 0.0, 1.0]);
            self.secondary_color3f(c[0], c[1], c[2]);
        }
        if let Some(a) = &arrays.color {
            let c = a.get4(i, true, [0.0, 0.0, 0.0, 1.0]);
            self.color4f(c[0], c[1], c[2], c[3]);
        }
        if let Some(a) = &arrays.normal {
            let n = a.get4(i, true, [0.0; 4]);
            self.normal3f(n[0], n[1], n[2]);
        }
        if let Some(a) = &arrays.vertex {
            let v = a.get4(i, false, [0.0, 0.0, 0.0, 1.0]);
            self.vertex4f(v[0], v[1], v[2], v[3]);
        }
    }
}

/// The distinct values of `indices` in the order they first appear, and
/// `indices` as positions among them.
fn distinct(indices: &[u32]) -> (Vec<u32>, Vec<u32>) {
    let mut first: std::collections::HashMap<u32, u32> = std::collections::HashMap::with_capacity(indices.len() / 2);
    let mut uniq = Vec::new();
    let local = indices
        .iter()
        .map(|&i| {
            *first.entry(i).or_insert_with(|| {
                uniq.push(i);
                (uniq.len() - 1) as u32
            })
        })
        .collect();
    (uniq, local)
}

/// Where [`Context::draw_indexed`] takes vertices from.
pub(crate) trait Source {
    /// Appends elements `elems` to `b`.
    fn fetch_many(&self, b: &mut Batch, elems: impl Iterator<Item = usize> + Clone);
}

impl Source for ClientArrays<'_> {
    fn fetch_many(&self, b: &mut Batch, elems: impl Iterator<Item = usize> + Clone) {
        ClientArrays::fetch_many(self, b, elems)
    }
}

/// The vertices a display list stored; the attributes in `touched` came
/// from arrays, the others take the current values.
struct Stored<'a> {
    b: &'a Batch,
    touched: u16,
}

impl Source for Stored<'_> {
    fn fetch_many(&self, b: &mut Batch, elems: impl Iterator<Item = usize> + Clone) {
        use batch::attr_bits::*;
        let (src, n) = (self.b, b.len());
        macro_rules! attr {
            ($bit:expr, $f:ident) => {
                if self.touched & $bit != 0 {
                    b.$f.gather(&src.$f, elems.clone(), n);
                }
            };
        }
        attr!(COLOR, color);
        attr!(SECONDARY, secondary);
        attr!(NORMAL, normal);
        for u in 0..crate::texture::MAX_UNITS {
            if self.touched & tex_unit(u) != 0 {
                b.tex[u].gather(&src.tex[u], elems.clone(), n);
            }
        }
        attr!(FOG, fog);
        attr!(EDGE, edge);
        b.obj.extend(elems.map(|i| src.obj.get(i).copied().unwrap_or([0.0, 0.0, 0.0, 1.0])));
        b.fill_unset();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distinct_indices_in_first_use_order() {
        let (u, l) = distinct(&[7, 3, 7, 9, 3]);
        assert_eq!(u, vec![7, 3, 9]);
        assert_eq!(l, vec![0, 1, 0, 2, 1]);
    }

    #[test]
    fn carried_vertices_per_mode() {
        let mut c = Carry::default();
        assert_eq!(carried(PrimitiveMode::Triangles, 1024, &mut c), vec![1023]);
        assert_eq!(carried(PrimitiveMode::Lines, 1024, &mut c), Vec::<usize>::new());
        assert_eq!(carried(PrimitiveMode::QuadStrip, 1024, &mut c), vec![1022, 1023]);
        assert_eq!(carried(PrimitiveMode::QuadStrip, 1025, &mut c), vec![1022, 1023, 1024]);
        assert_eq!(carried(PrimitiveMode::TriangleFan, 1024, &mut c), vec![0, 1023]);
        let mut c = Carry::default();
        assert_eq!(carried(PrimitiveMode::TriangleStrip, 1024, &mut c), vec![1022, 1023]);
        assert!(!c.strip_odd, "1022 triangles: the next one is even");
        assert_eq!(carried(PrimitiveMode::TriangleStrip, 1025, &mut c), vec![1023, 1024]);
        assert!(c.strip_odd);
        let mut c = Carry::default();
        carried(PrimitiveMode::LineLoop, 1024, &mut c);
        assert!(c.loop_cont);
    }
}
