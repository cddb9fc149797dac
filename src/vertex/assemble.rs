//! Batch processing and primitive assembly (OpenGL 1.5 §2.6.1, §2.11–§2.14):
//! the per-batch stages (transform to clip coordinates, colour clamping,
//! outcodes, perspective division and the viewport transform), then the split
//! of each primitive type into points, lines and triangles by vertex index,
//! flat shading's provoking vertex, clipping, facing, culling and polygon
//! mode; primitives go to the raster queue. A primitive whose vertices are all
//! inside every clip plane takes the window coordinates computed for the
//! batch; one that needs clipping is clipped as [`ClipVertex`]es.
//!
//! Where later stages plug in: lighting, texture coordinate generation, the
//! texture matrices and fog coordinates are further passes of
//! `process_batch` over the whole batch. Two-sided lighting computes a front
//! and a back colour per vertex there; the choice between them is made in
//! `tri` / `triangle_prim`, which know the facing of each polygon before it
//! goes to the sink (also for polygons drawn as lines or points). Feedback
//! and selection replace the sink: `point_prim`, `line_prim` and the two
//! triangle paths are the only places that hand primitives to the queue.

use super::process::{to_window, NO_VARY};
use super::Carry;
use crate::clip::ClipVertex;
use crate::context::Context;
use crate::raster::{Vary, WinVertex};
use crate::types::*;

impl Context {
    fn flat(&self) -> bool {
        self.st.lighting.shade_model == ShadeModel::Flat
    }

    /// Assembles the primitives of the processed batch: `n` positions, in
    /// order or through `elts`; `count` is the number of vertices since
    /// glBegin (for line loops); `at_end` closes loops and draws polygons.
    pub(crate) fn assemble(&mut self, mode: PrimitiveMode, n: usize, elts: Option<&[u32]>, carry: Carry, at_end: bool, count: usize) {
        let at = |k: usize| elts.map_or(k, |e| e[k] as usize);
        match mode {
            PrimitiveMode::Points => {
                for k in 0..n {
                    self.point_prim(at(k));
                }
            }
            PrimitiveMode::Lines => {
                for k in 0..n / 2 {
                    // The stipple counter restarts with each segment.
                    self.stipple_count = 0.0;
                    self.line_prim(at(2 * k), at(2 * k + 1));
                }
            }
            PrimitiveMode::LineStrip | PrimitiveMode::LineLoop => {
                let start = if carry.loop_cont { 1 } else { 0 };
                if !carry.loop_cont {
                    // A new strip or loop (glBegin): the stipple counter restarts.
                    self.stipple_count = 0.0;
                }
                for k in start..n.saturating_sub(1) {
                    self.line_prim(at(k), at(k + 1));
                }
                if mode == PrimitiveMode::LineLoop && at_end && count >= 2 && n >= 2 {
                    self.line_prim(at(n - 1), at(0));
                }
            }
            PrimitiveMode::Triangles => {
                // Triangles already found culled or outside (before lighting) are skipped.
                let keep = std::mem::take(&mut self.processed.tri_keep);
                for k in 0..n / 3 {
                    if keep.get(k) == Some(&false) {
                        continue;
                    }
                    let (a, b, c) = (at(3 * k), at(3 * k + 1), at(3 * k + 2));
                    self.outline_start = true;
                    self.tri(a, b, c, [true; 3], self.flat_color(c));
                }
                self.processed.tri_keep = keep;
            }
            PrimitiveMode::TriangleStrip => {
                for k in 0..n.saturating_sub(2) {
                    let (a, b, c) = (at(k), at(k + 1), at(k + 2));
                    // Odd triangles swap their first two vertices to keep the winding.
                    let odd = (k % 2 == 1) != carry.strip_odd;
                    let flat = self.flat_color(c);
                    self.outline_start = true;
                    if odd {
                        self.tri(b, a, c, [true; 3], flat);
                    } else {
                        self.tri(a, b, c, [true; 3], flat);
                    }
                }
            }
            PrimitiveMode::TriangleFan => {
                for k in 1..n.saturating_sub(1) {
                    let c = at(k + 1);
                    self.outline_start = true;
                    self.tri(at(0), at(k), c, [true; 3], self.flat_color(c));
                }
            }
            PrimitiveMode::Quads => {
                for k in 0..n / 4 {
                    let q = [at(4 * k), at(4 * k + 1), at(4 * k + 2), at(4 * k + 3)];
                    self.quad_prim(q, q[3], false);
                }
            }
            PrimitiveMode::QuadStrip => {
                for k in 0..if n >= 4 { (n - 2) / 2 } else { 0 } {
                    let q = [at(2 * k), at(2 * k + 1), at(2 * k + 3), at(2 * k + 2)];
                    self.quad_prim(q, q[2], true);
                }
            }
            PrimitiveMode::Polygon => {
                if n >= 3 {
                    // The fan (i, i + 1, 0), as Mesa splits a polygon: its
                    // outline edges in order 0→1, 1→2, … in GL_LINE mode,
                    // its points 1, 0, 2, 3, … in GL_POINT mode. Drawn as the
                    // vertices arrive: a batch that is not the polygon's last
                    // draws all but its last triangle and keeps vertex 0 and
                    // its last two (`carried`); only the whole polygon's first
                    // and last triangles have the edges from and to vertex 0.
                    let flat = self.flat_color(at(0));
                    if !carry.poly_cont {
                        self.outline_start = true;
                    }
                    let last = if at_end { n - 1 } else { n - 2 };
                    for i in 1..last {
                        let first = i == 1 && !carry.poly_cont;
                        self.tri(at(i), at(i + 1), at(0), [true, at_end && i + 1 == n - 1, first], flat);
                    }
                }
            }
        }
    }

    /// The provoking vertex `i`, when shading is flat.
    #[inline]
    fn flat_color(&self, i: usize) -> Option<usize> {
        self.flat().then_some(i)
    }

    /// The varyings of processed vertex `i`.
    #[inline(always)]
    fn vary(&self, i: usize) -> Vary {
        self.processed.var.get(i).copied().unwrap_or(NO_VARY)
    }

    /// Gives the window vertices `w` (processed vertices `idx`) and their
    /// varyings `v` the colours of their face: the back colours when `back`
    /// (two-sided lighting), and the provoking vertex's when flat.
    #[inline]
    fn face_colors<const N: usize>(&self, idx: [usize; N], w: &mut [WinVertex; N], v: &mut [Vary; N], back: bool, provoking: Option<usize>) {
        let p = &self.processed;
        let layout = self.derived.stages.layout;
        let at = layout.secondary_at();
        let col = |i: usize| if back && !p.back.is_empty() { p.back[i] } else { p.color[i] };
        let sec = |i: usize| -> [f32; 3] {
            if back && !p.back_sec.is_empty() {
                p.back_sec[i]
            } else {
                let v = self.vary(i);
                [v[at], v[at + 1], v[at + 2]]
            }
        };
        match provoking {
            Some(k) => {
                let c = col(k);
                w.iter_mut().for_each(|w| w.color = c);
                if layout.secondary {
                    let s = sec(k);
                    v.iter_mut().for_each(|v| v[at..at + 3].copy_from_slice(&s));
                }
            }
            None if back => {
                for j in 0..N {
                    w[j].color = col(idx[j]);
                    if layout.secondary {
                        v[j][at..at + 3].copy_from_slice(&sec(idx[j]));
                    }
                }
            }
            None => {}
        }
    }

    /// Vertex `i` as the clipper takes it, with all its attributes.
    fn clip_vertex(&self, i: usize) -> ClipVertex {
        let p = &self.processed;
        ClipVertex {
            clip: p.clip[i],
            eye: p.eye.get(i).copied().unwrap_or(glam::Vec4::ZERO),
            color: p.color[i],
            back: p.back.get(i).copied().unwrap_or(p.color[i]),
            var: self.vary(i),
            back_sec: p.back_sec.get(i).copied().unwrap_or([0.0; 3]),
            edge: p.edge[i],
        }
    }

    fn point_prim(&mut self, i: usize) {
        if self.processed.outcode[i] != 0 {
            return;
        }
        let w = self.processed.win[i];
        let v = self.vary(i);
        if self.reporting() {
            return self.sink_point(&w, &v);
        }
        let size = self.point_size_at(self.processed.size.get(i).copied().unwrap_or(self.st.point.size));
        let mode = self.point_mode();
        self.queue.point(&mut self.fb, &self.derived.ops, w, &v, size, false, mode);
    }

    fn line_prim(&mut self, a: usize, b: usize) {
        let p = &self.processed;
        let codes = (p.outcode[a], p.outcode[b]);
        if codes.0 & codes.1 != 0 {
            return;
        }
        let flat = self.flat().then_some(b);
        let (mut w, mut v) = if codes.0 | codes.1 == 0 {
            ([p.win[a], p.win[b]], [self.vary(a), self.vary(b)])
        } else {
            let d = &self.derived;
            match d.planes.clip_line(&self.clip_vertex(a), &self.clip_vertex(b), codes.0 | codes.1) {
                Some((ca, cb)) => ([to_window(d, ca.clip, ca.color), to_window(d, cb.clip, cb.color)], [ca.var, cb.var]),
                None => return,
            }
        };
        self.face_colors([a, b], &mut w, &mut v, false, flat);
        if self.reporting() {
            return self.sink_line([&w[0], &w[1]], [&v[0], &v[1]], false);
        }
        let stipple = self.line_stipple_next(&w[0], &w[1]);
        let d = &self.derived;
        self.queue.line(&mut self.fb, &d.ops, w[0], w[1], [&v[0], &v[1]], self.st.line.width, false, stipple);
    }

    /// A quad `q` (vertex indices in boundary order), split before clipping as
    /// Mesa does: GL_QUADS along the diagonal v1–v3, (0, 1, 3) and (1, 2, 3);
    /// a quad of a GL_QUAD_STRIP along v0–v2 (the strip's vertices 2i and
    /// 2i+3), (0, 1, 2) and (0, 2, 3). `provoking` is the vertex whose colour
    /// flat shading uses.
    fn quad_prim(&mut self, q: [usize; 4], provoking: usize, strip: bool) {
        let flat = self.flat_color(provoking);
        self.outline_start = true;
        if strip {
            self.tri(q[0], q[1], q[2], [true, true, false], flat);
            self.tri(q[0], q[2], q[3], [false, true, true], flat);
        } else {
            self.tri(q[0], q[1], q[3], [true, false, true], flat);
            self.tri(q[1], q[2], q[3], [true, true, false], flat);
        }
    }

    /// Whether a polygon of signed window area `area` faces front (§2.14.1);
    /// zero area is back-facing for either winding.
    #[inline]
    fn front_facing(&self, area: f64) -> bool {
        front_facing(&self.st, area)
    }

    /// Whether face culling discards a polygon of signed window area `area`.
    #[inline]
    fn culled(&self, area: f64) -> bool {
        culled(&self.st, area)
    }

    /// One triangle of the batch; `outline[k]` says whether the edge that
    /// starts at its k-th vertex lies on the outline of the primitive it was
    /// cut from (polygon mode GL_LINE draws only the outline).
    #[inline]
    fn tri(&mut self, a: usize, b: usize, c: usize, outline: [bool; 3], flat: Option<usize>) {
        let p = &self.processed;
        if p.outcode[a] | p.outcode[b] | p.outcode[c] == 0 && !self.reporting() {
            let r = &self.st.polygon;
            if r.mode_front == PolygonMode::Fill && r.mode_back == PolygonMode::Fill {
                let [wa, wb, wc] = [&p.win[a], &p.win[b], &p.win[c]];
                let area = window_area(wa, wb, wc);
                if self.culled(area) {
                    return;
                }
                let vs = &self.derived.stages;
                // Facing goes to the fragments (two-sided stencil, lighting);
                // the back colours are chosen only with two-sided lighting.
                let facing_back = !self.front_facing(area);
                let back = vs.two_side && facing_back;
                let offset = self.st.caps.has(crate::state::Cap::PolygonOffsetFill);
                if vs.layout.count() == 0 && !back && flat.is_none() && !offset {
                    // The common case: the processed vertices as they are.
                    self.queue.triangle(&mut self.fb, &self.derived.ops, [wa, wb, wc], [&NO_VARY; 3], facing_back);
                    return;
                }
                let mut w = [*wa, *wb, *wc];
                if offset {
                    self.offset_polygon(&mut w);
                }
                let mut v = [self.vary(a), self.vary(b), self.vary(c)];
                self.face_colors([a, b, c], &mut w, &mut v, back, flat);
                self.queue.triangle(&mut self.fb, &self.derived.ops, w.each_ref(), v.each_ref(), facing_back);
                return;
            }
        }
        let v = [self.clip_vertex(a), self.clip_vertex(b), self.clip_vertex(c)];
        let v = [0, 1, 2].map(|k| ClipVertex { edge: v[k].edge && outline[k], ..v[k] });
        let flat = flat.map(|k| self.clip_vertex(k));
        self.triangle_prim(&v, flat);
    }

    /// Clips, culls and rasterizes one triangle; `flat` is the provoking
    /// vertex when shading is flat.
    fn triangle_prim(&mut self, verts: &[ClipVertex; 3], flat: Option<ClipVertex>) {
        let d = &self.derived;
        let mut and = u32::MAX;
        let mut or = 0;
        for v in verts {
            let c = d.planes.outcode(v);
            and &= c;
            or |= c;
        }
        if and != 0 {
            return;
        }
        let was_clipped = or != 0;
        let clipped: &[ClipVertex] = if or == 0 {
            verts.as_slice()
        } else {
            d.planes.clip_polygon(verts, or, &mut self.scratch, &mut self.scratch_tmp);
            if self.scratch.is_empty() {
                return;
            }
            &self.scratch
        };
        let n = clipped.len().min(MAX_CLIPPED);
        let mut win = [WinVertex::default(); MAX_CLIPPED];
        let mut edges = [false; MAX_CLIPPED];
        for (i, v) in clipped[..n].iter().enumerate() {
            win[i] = to_window(d, v.clip, v.color);
            edges[i] = v.edge;
        }

        // Facing from the signed area in window coordinates (§2.14.1).
        let mut area = 0.0f64;
        for i in 0..n {
            let (p, q) = (&win[i], &win[(i + 1) % n]);
            area += p.x as f64 * q.y as f64 - q.x as f64 * p.y as f64;
        }
        if self.culled(area) {
            return;
        }
        let r = &self.st.polygon;
        let front = self.front_facing(area);
        let mode = if front { r.mode_front } else { r.mode_back };
        // The colours of the face (two-sided lighting), flat or not.
        let back = d.stages.two_side && !front;
        let layout = d.stages.layout;
        let at = layout.secondary_at();
        let mut var = [NO_VARY; MAX_CLIPPED];
        let src = |v: &ClipVertex| -> ([f32; 4], [f32; 3]) {
            if back {
                (v.back, v.back_sec)
            } else {
                (v.color, [v.var[at], v.var[at + 1], v.var[at + 2]])
            }
        };
        let flat = flat.as_ref().map(src);
        for (i, v) in clipped[..n].iter().enumerate() {
            var[i] = v.var;
            let (c, s) = flat.unwrap_or_else(|| src(v));
            win[i].color = c;
            if layout.secondary && (back || flat.is_some()) && !d.stages.phong {
                var[i][at..at + 3].copy_from_slice(&s);
            }
        }
        // Polygon offset, from the plane of the whole (clipped) polygon, for
        // the mode it is drawn in.
        let offset = match mode {
            PolygonMode::Fill => crate::state::Cap::PolygonOffsetFill,
            PolygonMode::Line => crate::state::Cap::PolygonOffsetLine,
            PolygonMode::Point => crate::state::Cap::PolygonOffsetPoint,
        };
        if self.st.caps.has(offset) {
            self.offset_polygon(&mut win[..n]);
        }
        let outline_start = std::mem::take(&mut self.outline_start);
        if self.reporting() {
            let (win, var) = (&win[..n], &var[..n]);
            match mode {
                PolygonMode::Fill => self.sink_polygon(win, var, was_clipped),
                PolygonMode::Line => {
                    let mut reset = outline_start;
                    for &k in outline_order(was_clipped, n) {
                        if edges[k] {
                            let k1 = (k + 1) % n;
                            self.sink_line([&win[k], &win[k1]], [&var[k], &var[k1]], std::mem::take(&mut reset));
                        }
                    }
                }
                PolygonMode::Point => {
                    for &k in point_order(was_clipped, n) {
                        if edges[k] {
                            self.sink_point(&win[k], &var[k]);
                        }
                    }
                }
            }
            return;
        }
        let (ps, pmode) = (self.point_size_at(self.st.point.size), self.point_mode());
        let d = &self.derived;
        let win = &win[..n];
        let (fb, queue, ops) = (&mut self.fb, &mut self.queue, &d.ops);
        match mode {
            PolygonMode::Fill => {
                for i in 1..n - 1 {
                    queue.triangle(fb, ops, [&win[0], &win[i], &win[i + 1]], [&var[0], &var[i], &var[i + 1]], !front);
                }
            }
            PolygonMode::Line => {
                let wl = self.st.line.width;
                let n = win.len();
                // The stipple counter runs on around each polygon's outline.
                let stipple_on = self.st.caps.has(crate::state::Cap::LineStipple);
                let (factor, pattern) = (self.st.line.stipple_factor.clamp(1, 256) as u16, self.st.line.stipple_pattern);
                let mut count = 0u32;
                for &k in outline_order(was_clipped, n) {
                    if edges[k] {
                        let k1 = (k + 1) % n;
                        let stipple = stipple_on.then_some(crate::raster::line::Stipple { pattern, factor, start: count });
                        count = count.wrapping_add(crate::raster::line::fragment_count(&win[k], &win[k1]));
                        queue.line(fb, ops, win[k], win[k1], [&var[k], &var[k1]], wl, !front, stipple);
                    }
                }
            }
            PolygonMode::Point => {
                for &k in point_order(was_clipped, win.len()) {
                    if edges[k] {
                        queue.point(fb, ops, win[k], &var[k], ps, !front, pmode);
                    }
                }
            }
        }
    }
}

/// The order of the edges of a polygon drawn in GL_LINE mode (edge k runs
/// from vertex k to k + 1), as Mesa draws them (visible where edges of
/// degenerate polygons overlap, in stipples and in feedback): a triangle's
/// as v2→v0, v0→v1, v1→v2; a clipped polygon's (emitted by Mesa as the fan
/// (i-1, i, 0)) in turn from vertex 0.
/// Twice the signed window area of triangle (a, b, c), in f64.
#[inline]
fn window_area(a: &WinVertex, b: &WinVertex, c: &WinVertex) -> f64 {
    (a.x as f64 * b.y as f64 - b.x as f64 * a.y as f64) + (b.x as f64 * c.y as f64 - c.x as f64 * b.y as f64) + (c.x as f64 * a.y as f64 - a.x as f64 * c.y as f64)
}

/// Whether a polygon of signed window area `area` faces front (§2.14.1);
/// zero area is back-facing for either winding.
#[inline]
fn front_facing(st: &crate::state::State, area: f64) -> bool {
    if st.polygon.front_face == FrontFace::Ccw {
        area > 0.0
    } else {
        area < 0.0
    }
}

/// Whether face culling discards a polygon of signed window area `area`.
#[inline]
fn culled(st: &crate::state::State, area: f64) -> bool {
    if !st.caps.has(crate::state::Cap::CullFace) {
        return false;
    }
    let front = front_facing(st, area);
    match st.polygon.cull_face {
        Face::Front => front,
        Face::Back => !front,
        Face::FrontAndBack => true,
    }
}

/// The vertices that lighting needs when culling will discard some of the
/// batch's triangles (GL_TRIANGLES, filled, lit per vertex, one material):
/// those of the triangles that are not culled, in increasing order; `None`
/// to light them all. The test is [`Context::assemble`]'s own: a triangle
/// inside the view volume is culled by the sign of its window area; one
/// that needs clipping keeps its vertices.
pub(crate) fn lit_vertices(st: &crate::state::State, d: &crate::context::Derived, b: &crate::vertex::batch::Batch, p: &mut crate::vertex::batch::Processed, mode: PrimitiveMode, n: usize, elts: Option<&[u32]>) -> Option<Vec<u32>> {
    let lit = d.stages.light.is_some() && !d.stages.phong;
    let fill = st.polygon.mode_front == PolygonMode::Fill && st.polygon.mode_back == PolygonMode::Fill;
    if !(lit && fill && mode == PrimitiveMode::Triangles && st.caps.has(crate::state::Cap::CullFace) && !b.material.varying) {
        return None;
    }
    let nv = p.win.len();
    if elts.is_some_and(|e| e.iter().any(|&i| i as usize >= nv)) || elts.is_none() && n > nv {
        return None;
    }
    let mut need = vec![false; nv];
    let (win, outcode) = (&p.win[..], &p.outcode[..]);
    let keep = &mut p.tri_keep;
    keep.clear();
    keep.extend((0..n / 3).map(|t| {
        let [a, bb, c] = match elts {
            Some(e) => [e[3 * t] as usize, e[3 * t + 1] as usize, e[3 * t + 2] as usize],
            None => [3 * t, 3 * t + 1, 3 * t + 2],
        };
        let (oa, ob, oc) = (outcode[a], outcode[bb], outcode[c]);
        let gone = oa & ob & oc != 0 || oa | ob | oc == 0 && culled(st, window_area(&win[a], &win[bb], &win[c]));
        if !gone {
            need[a] = true;
            need[bb] = true;
            need[c] = true;
        }
        !gone
    }));
    Some((0..nv as u32).filter(|&i| need[i as usize]).collect())
}

fn outline_order(was_clipped: bool, n: usize) -> &'static [usize] {
    if was_clipped {
        &SEQ[..n.min(MAX_CLIPPED)]
    } else {
        &[2, 0, 1]
    }
}

/// The order of the vertices of a polygon drawn in GL_POINT mode, as Mesa
/// draws them: a triangle's v0, v1, v2; a clipped polygon's, from its fan
/// (i-1, i, 0): vertex 1, vertex 0, then the rest in turn (1, 2, 0 when it
/// is a triangle).
fn point_order(was_clipped: bool, n: usize) -> &'static [usize] {
    match (was_clipped, n.min(MAX_CLIPPED)) {
        (false, n) => &SEQ[..n],
        (true, 3) => &[1, 2, 0],
        (true, n) => &CLIPPED_POINT_ORDER[..n],
    }
}

/// 1, 0, 2, 3, …: the order Mesa draws the vertex points of a clipped polygon.
const CLIPPED_POINT_ORDER: [usize; MAX_CLIPPED] = {
    let mut s = SEQ;
    s[0] = 1;
    s[1] = 0;
    s
};

/// 0, 1, 2, … for indexing the vertices of a clipped polygon in turn.
const SEQ: [usize; MAX_CLIPPED] = {
    let mut s = [0; MAX_CLIPPED];
    let mut i = 0;
    while i < MAX_CLIPPED {
        s[i] = i;
        i += 1;
    }
    s
};

/// Most vertices a clipped triangle can have (3 plus one per clip plane).
const MAX_CLIPPED: usize = 3 + 6 + crate::state::MAX_CLIP_PLANES;
