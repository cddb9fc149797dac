//! Vertex processing and primitive assembly (OpenGL 1.5 §2.6, §2.10–2.14):
//! glBegin/glVertex/glEnd, the transform to clip coordinates, the split of
//! each primitive type into points, lines and polygons, flat-shading's
//! provoking vertex, clipping, the viewport transform, facing, culling and
//! polygon mode; then the rasterizers.

use crate::clip::ClipVertex;
use crate::context::{Context, Derived, Immediate};
use crate::error::GlError;
use crate::raster::WinVertex;
use crate::types::*;
use glam::Vec4;

impl Context {
    /// glBegin.
    pub fn begin(&mut self, mode: PrimitiveMode) {
        if self.imm.is_some() {
            self.record_error(GlError::InvalidOperation);
            return;
        }
        self.derive();
        self.imm = Some(Immediate { mode, verts: Vec::with_capacity(8), count: 0, first: None });
    }

    /// glEnd: finishes the primitive (closes line loops, draws polygons).
    pub fn end(&mut self) {
        let Some(mut imm) = self.imm.take() else {
            self.record_error(GlError::InvalidOperation);
            return;
        };
        match imm.mode {
            PrimitiveMode::LineLoop => {
                if let (Some(first), Some(last)) = (imm.first, imm.verts.last().copied()) {
                    if imm.count >= 2 {
                        self.line_prim(&last, &first);
                    }
                }
            }
            PrimitiveMode::Polygon => {
                if imm.verts.len() >= 3 {
                    let verts = std::mem::take(&mut imm.verts);
                    self.polygon_prim(&verts, 0);
                }
            }
            _ => {}
        }
    }

    /// glVertex4f: transforms the vertex and assembles primitives. Outside
    /// Begin/End it does nothing (the result is undefined by the spec).
    pub fn vertex4f(&mut self, x: f32, y: f32, z: f32, w: f32) {
        let Some(imm) = self.imm.as_mut() else { return };
        let Some(d) = self.derived.as_ref() else { return };
        let obj = Vec4::new(x, y, z, w);
        let (eye, clip) = if d.need_eye {
            let eye = d.modelview * obj;
            (eye, self.st.transform.projection.top().mul_vec4(eye))
        } else {
            (Vec4::ZERO, d.mvp * obj)
        };
        // Colours are clamped to [0, 1] before clipping and interpolation (§2.14.6).
        let color = self.st.current.color.map(|c| if c > 0.0 { c.min(1.0) } else { 0.0 });
        let v = ClipVertex { clip, eye, color, edge: self.st.current.edge_flag };
        imm.count += 1;
        let n = imm.count;
        match imm.mode {
            PrimitiveMode::Points => self.point_prim(&v),
            PrimitiveMode::Lines => {
                if n % 2 == 0 {
                    let a = imm.verts[0];
                    imm.verts.clear();
                    self.line_prim(&a, &v);
                } else {
                    imm.verts.clear();
                    imm.verts.push(v);
                }
            }
            PrimitiveMode::LineStrip | PrimitiveMode::LineLoop => {
                if n == 1 {
                    imm.first = Some(v);
                    imm.verts.push(v);
                } else {
                    let a = imm.verts[0];
                    imm.verts[0] = v;
                    self.line_prim(&a, &v);
                }
            }
            PrimitiveMode::Triangles => {
                imm.verts.push(v);
                if imm.verts.len() == 3 {
                    let t = [imm.verts[0], imm.verts[1], imm.verts[2]];
                    imm.verts.clear();
                    self.polygon_prim(&t, 2);
                }
            }
            PrimitiveMode::TriangleStrip => {
                imm.verts.push(v);
                if imm.verts.len() == 3 {
                    let (a, b) = (imm.verts[0], imm.verts[1]);
                    imm.verts.remove(0);
                    // Odd triangles swap their first two vertices to keep the winding.
                    let t = if n % 2 == 1 { [a, b, v] } else { [b, a, v] };
                    self.polygon_prim(&t, 2);
                }
            }
            PrimitiveMode::TriangleFan => {
                if n == 1 {
                    imm.first = Some(v);
                } else if n == 2 {
                    imm.verts.push(v);
                } else {
                    let f = imm.first.unwrap_or(v);
                    let b = imm.verts[0];
                    imm.verts[0] = v;
                    self.polygon_prim(&[f, b, v], 2);
                }
            }
            PrimitiveMode::Quads => {
                imm.verts.push(v);
                if imm.verts.len() == 4 {
                    let q = [imm.verts[0], imm.verts[1], imm.verts[2], imm.verts[3]];
                    imm.verts.clear();
                    self.quad_prim(&q, 3, false);
                }
            }
            PrimitiveMode::QuadStrip => {
                imm.verts.push(v);
                if imm.verts.len() == 4 {
                    let q = [imm.verts[0], imm.verts[1], imm.verts[3], imm.verts[2]];
                    imm.verts.drain(0..2);
                    self.quad_prim(&q, 2, true);
                }
            }
            PrimitiveMode::Polygon => imm.verts.push(v),
        }
    }

    /// glVertex3f.
    pub fn vertex3f(&mut self, x: f32, y: f32, z: f32) {
        self.vertex4f(x, y, z, 1.0);
    }

    /// glVertex2f.
    pub fn vertex2f(&mut self, x: f32, y: f32) {
        self.vertex4f(x, y, 0.0, 1.0);
    }

    /// glRectf: a polygon (x1,y1) (x2,y1) (x2,y2) (x1,y2) at z = 0.
    pub fn rect(&mut self, x1: f32, y1: f32, x2: f32, y2: f32) {
        if !self.outside() {
            return;
        }
        self.begin(PrimitiveMode::Polygon);
        self.vertex2f(x1, y1);
        self.vertex2f(x2, y1);
        self.vertex2f(x2, y2);
        self.vertex2f(x1, y2);
        self.end();
    }

    fn flat(&self) -> bool {
        self.st.raster.shade_model == ShadeModel::Flat
    }

    fn point_prim(&mut self, v: &ClipVertex) {
        let Some(d) = self.derived.as_ref() else { return };
        if d.planes.outcode(v) != 0 {
            return;
        }
        let w = to_window(d, v);
        self.queue.point(&mut self.fb, &d.ops, w, self.st.raster.point_size);
    }

    fn line_prim(&mut self, a: &ClipVertex, b: &ClipVertex) {
        let Some(d) = self.derived.as_ref() else { return };
        let codes = (d.planes.outcode(a), d.planes.outcode(b));
        if codes.0 & codes.1 != 0 {
            return;
        }
        let flat = self.flat().then_some(b.color);
        let (ca, cb) = if codes.0 | codes.1 == 0 {
            (*a, *b)
        } else {
            match d.planes.clip_line(a, b, codes.0 | codes.1) {
                Some(p) => p,
                None => return,
            }
        };
        let (wa, wb) = (to_window(d, &ca), to_window(d, &cb));
        self.queue.line(&mut self.fb, &d.ops, wa, wb, self.st.raster.line_width, flat);
    }

    /// Edge flags of a triangle cut from a larger polygon: `ea`, `eb`, `ec` say
    /// whether the edges starting at a, b, c lie on the polygon's outline, so
    /// polygon mode GL_LINE draws only the outline.
    fn sub_triangle(a: &ClipVertex, b: &ClipVertex, c: &ClipVertex, ea: bool, eb: bool, ec: bool) -> [ClipVertex; 3] {
        [ClipVertex { edge: a.edge && ea, ..*a }, ClipVertex { edge: b.edge && eb, ..*b }, ClipVertex { edge: c.edge && ec, ..*c }]
    }

    /// A quad `v` (in boundary order), split before clipping as Mesa does:
    /// GL_QUADS along the diagonal v1–v3, (0, 1, 3) and (1, 2, 3); a quad of a
    /// GL_QUAD_STRIP along v0–v2 (the strip's vertices 2i and 2i+3), (0, 1, 2)
    /// and (0, 2, 3). `provoking` is the vertex whose colour flat shading uses.
    fn quad_prim(&mut self, v: &[ClipVertex; 4], provoking: usize, strip: bool) {
        let flat = self.flat().then(|| v[provoking].color);
        if strip {
            self.triangle_prim(&Self::sub_triangle(&v[0], &v[1], &v[2], true, true, false), flat);
            self.triangle_prim(&Self::sub_triangle(&v[0], &v[2], &v[3], false, true, true), flat);
        } else {
            self.triangle_prim(&Self::sub_triangle(&v[0], &v[1], &v[3], true, false, true), flat);
            self.triangle_prim(&Self::sub_triangle(&v[1], &v[2], &v[3], true, true, false), flat);
        }
    }

    /// A triangle or a GL_POLYGON, split before clipping into a fan around
    /// vertex 0. `provoking` is the vertex whose colour flat shading uses.
    fn polygon_prim(&mut self, verts: &[ClipVertex], provoking: usize) {
        let flat = self.flat().then(|| verts[provoking].color);
        let n = verts.len();
        for i in 1..n - 1 {
            let t = Self::sub_triangle(&verts[0], &verts[i], &verts[i + 1], i == 1, true, i + 1 == n - 1);
            self.triangle_prim(&t, flat);
        }
    }

    /// Clips, culls and rasterizes one triangle; `flat` is the flat-shading colour.
    fn triangle_prim(&mut self, verts: &[ClipVertex; 3], flat: Option<[f32; 4]>) {
        let Some(d) = self.derived.as_ref() else { return };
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
            win[i] = to_window(d, v);
            edges[i] = v.edge;
        }
        let win = &win[..n];

        // Facing from the signed area in window coordinates (§2.14.1).
        let mut area = 0.0f64;
        for i in 0..win.len() {
            let (p, q) = (&win[i], &win[(i + 1) % win.len()]);
            area += p.x as f64 * q.y as f64 - q.x as f64 * p.y as f64;
        }
        let r = &self.st.raster;
        let ccw_front = r.front_face == FrontFace::Ccw;
        // Zero area is back-facing for either winding.
        let front = if ccw_front { area > 0.0 } else { area < 0.0 };
        if r.cull_enabled {
            let culled = match r.cull_face {
                Face::Front => front,
                Face::Back => !front,
                Face::FrontAndBack => true,
            };
            if culled {
                return;
            }
        }
        let mode = if front { r.polygon_mode_front } else { r.polygon_mode_back };
        let (fb, queue, ops) = (&mut self.fb, &mut self.queue, &d.ops);
        match mode {
            PolygonMode::Fill => {
                for i in 1..win.len() - 1 {
                    queue.triangle(fb, ops, [win[0], win[i], win[i + 1]], flat);
                }
            }
            PolygonMode::Line => {
                // Edges in Mesa's order, visible where edges of degenerate
                // polygons overlap: a triangle's as v2→v0, v0→v1, v1→v2; a
                // clipped polygon's (emitted by Mesa as the fan (i-1, i, 0))
                // in turn from vertex 0.
                let wl = r.line_width;
                let n = win.len();
                let order: &[usize] = if was_clipped { &SEQ[..n] } else { &[2, 0, 1] };
                for &k in order {
                    if edges[k] {
                        let (a, b) = (win[k], win[(k + 1) % n]);
                        queue.line(fb, ops, a, b, wl, flat);
                    }
                }
            }
            PolygonMode::Point => {
                // Points in Mesa's order: a triangle's v0, v1, v2; a clipped
                // polygon's, from its fan (i-1, i, 0): vertex 1, vertex 0, then
                // the rest in turn (1, 2, 0 when it is a triangle).
                let ps = r.point_size;
                let n = win.len();
                let order: &[usize] = match (was_clipped, n) {
                    (false, _) => &SEQ[..n],
                    (true, 3) => &[1, 2, 0],
                    (true, _) => &CLIPPED_POINT_ORDER[..n],
                };
                for &k in order {
                    if edges[k] {
                        let mut p = win[k];
                        if let Some(c) = flat {
                            p.color = c;
                        }
                        queue.point(fb, ops, p, ps);
                    }
                }
            }
        }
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

/// Perspective division and the viewport transform (§2.11.1).
#[inline]
fn to_window(d: &Derived, v: &ClipVertex) -> WinVertex {
    let inv_w = 1.0 / v.clip.w;
    WinVertex {
        x: v.clip.x * inv_w * d.vp_scale[0] + d.vp_offset[0],
        y: v.clip.y * inv_w * d.vp_scale[1] + d.vp_offset[1],
        z: v.clip.z * inv_w * d.vp_scale[2] + d.vp_offset[2],
        inv_w,
        color: v.color,
    }
}
