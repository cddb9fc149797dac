//! The per-batch vertex stages (OpenGL 1.5 §2.10–§2.14, §3.10): one pass
//! per stage over all the vertices of a batch —
//!
//! 1. modelview (eye coordinates, when a later stage needs them) and
//!    projection (clip coordinates);
//! 2. normals: the normal matrix (inverse transpose of the modelview's
//!    upper 3x3), then GL_RESCALE_NORMAL's factor or GL_NORMALIZE;
//! 3. lighting ([`crate::lighting::eval`]), front and — with two-sided
//!    lighting — back colours, primary and secondary; or, with GL_PHONG_WIN,
//!    the eye normal and position as varyings for the fragment stage;
//! 4. the colour sum's secondary colour when lighting is off;
//! 5. the fog coordinate (the eye distance, or the vertex's fog coordinate;
//!    Mesa takes its absolute value), interpolated and turned into the fog
//!    factor per fragment whatever GL_FOG_HINT says, as both Mesa drivers do;
//! 6. colour clamping (§2.14.6), outcodes, window coordinates.
//!
//! What the fragments need besides the primary colour is a [`Layout`] of
//! varyings, derived with the stages in [`VertexStages`].

use crate::clip::ClipVertex;
use crate::context::{Context, Derived};
use crate::lighting::eval::{LightSetup, LANES};
use crate::raster::simd::{dispatch, Kernel, Simd};
use crate::raster::{Layout, Vary, WinVertex, MAX_VARYINGS};
use crate::state::{Cap, Dirty, State};
use crate::types::*;
use glam::{Mat3, Vec3, Vec4};
use std::sync::Arc;

/// How the fog coordinate of a vertex is computed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum FogFrom {
    /// |eye z| (GL_EYE_PLANE_ABSOLUTE_NV, the default).
    PlaneAbs,
    /// eye z (GL_EYE_PLANE).
    Plane,
    /// |eye| (GL_EYE_RADIAL_NV).
    Radial,
    /// |fog coordinate| (GL_FOG_COORDINATE).
    Coord,
}

/// The vertex stages in force, derived from the lighting, fog, transform
/// and matrix state.
#[derive(Clone, Debug, Default)]
pub(crate) struct VertexStages {
    /// Lighting (per vertex, or per fragment with `phong`).
    pub light: Option<Arc<LightSetup>>,
    /// Lighting runs per fragment (GL_PHONG_WIN).
    pub phong: bool,
    /// Back faces take back colours.
    pub two_side: bool,
    /// The normal matrix, including GL_RESCALE_NORMAL's factor.
    pub normal_matrix: Mat3,
    /// GL_NORMALIZE.
    pub normalize: bool,
    /// The fog coordinate, when fog is enabled.
    pub fog: Option<FogFrom>,
    /// The varyings of the fragments.
    pub layout: Layout,
    /// Texture coordinates of the texturing units.
    pub tex: Vec<crate::texture::gen::CoordStage>,
    /// GL_POINT_DISTANCE_ATTENUATION when it is not (1, 0, 0): the point
    /// size and the coefficients a, b, c.
    pub point: Option<[f32; 4]>,
}

impl VertexStages {
    /// The stages for state `st`; `prev` (with the `dirty` groups) saves
    /// recomputing the lighting constants when only matrices changed.
    /// `units` are the texturing units with their number of coordinates.
    pub fn new(st: &State, prev: &VertexStages, dirty: Dirty, units: &[(usize, usize)]) -> VertexStages {
        let caps = &st.caps;
        let lighting = caps.has(Cap::Lighting);
        let l = &st.lighting;
        let phong = lighting && l.shade_model == ShadeModel::Phong;
        let light = if !lighting {
            None
        } else if !dirty.any(Dirty::LIGHTING) && prev.light.is_some() {
            prev.light.clone()
        } else {
            let lights = [Cap::Light0, Cap::Light1, Cap::Light2, Cap::Light3, Cap::Light4, Cap::Light5, Cap::Light6, Cap::Light7];
            let enabled = lights.iter().enumerate().fold(0u8, |m, (i, &c)| if caps.has(c) { m | 1 << i } else { m });
            Some(Arc::new(LightSetup::new(l, enabled, caps.has(Cap::ColorMaterial))))
        };
        let mv = Mat3::from_mat4(*st.matrices.modelview.top());
        let inv = mv.inverse();
        let mut normal_matrix = if inv.is_finite() { inv.transpose() } else { Mat3::ZERO };
        let normalize = caps.has(Cap::Normalize);
        if caps.has(Cap::RescaleNormal) && !normalize {
            // §2.11.3: f = 1 / |third row of the inverse| (Mesa measures the same).
            let row = Vec3::new(inv.x_axis.z, inv.y_axis.z, inv.z_axis.z);
            let len = row.length();
            if len > 0.0 && len.is_finite() {
                normal_matrix *= 1.0 / len;
            }
        }
        let fog = caps.has(Cap::Fog).then(|| match (st.fog.source, st.fog.distance) {
            (FogSource::FogCoordinate, _) => FogFrom::Coord,
            (_, FogDistance::PlaneAbsolute) => FogFrom::PlaneAbs,
            (_, FogDistance::Plane) => FogFrom::Plane,
            (_, FogDistance::Radial) => FogFrom::Radial,
        });
        // The secondary colour reaches the fragments when it is added there:
        // lighting's separate specular colour, or COLOR_SUM without lighting.
        let secondary = if lighting { l.separate_specular } else { caps.has(Cap::ColorSum) };
        let mut layout = Layout { secondary, fog: fog.is_some(), phong, tex: [0; crate::texture::MAX_UNITS] };
        for &(u, n) in units {
            layout.tex[u] = n as u8;
        }
        let tex = units.iter().map(|&(u, n)| crate::texture::gen::CoordStage::new(u, &st.texture.units[u], st.matrices.texture[u].top(), layout.tex_at(u), n)).collect();
        let p = &st.point;
        let point = (p.attenuation != [1.0, 0.0, 0.0]).then(|| [p.size, p.attenuation[0], p.attenuation[1], p.attenuation[2]]);
        VertexStages { two_side: lighting && l.two_side, light, phong, normal_matrix, normalize, fog, layout, tex, point }
    }

    /// Whether eye coordinates are needed (also for point attenuation).
    pub fn need_eye(&self) -> bool {
        self.light.is_some() || matches!(self.fog, Some(f) if f != FogFrom::Coord) || self.tex.iter().any(|t| t.needs_eye()) || self.point.is_some()
    }
}

impl Context {
    /// Runs the vertex stages over the whole batch into `self.processed`;
    /// the batch will be assembled as `n` positions of `mode` (through
    /// `elts` if given), so lighting can skip the vertices of culled
    /// triangles only.
    pub(crate) fn process_batch(&mut self, mode: crate::types::PrimitiveMode, n_pos: usize, elts: Option<&[u32]>) {
        self.derive();
        let reporting = self.reporting();
        let d = &self.derived;
        let b = &self.batch;
        let p = &mut self.processed;
        let n = b.len();
        p.clip.clear();
        p.eye.clear();
        p.color.clear();
        p.back.clear();
        p.var.clear();
        p.back_sec.clear();
        p.outcode.clear();
        p.win.clear();
        p.edge.clear();
        p.size.clear();
        p.tri_keep.clear();
        if d.need_eye {
            let mv = d.modelview;
            let proj = d.projection;
            p.eye.extend(b.obj.iter().map(|o| mv * Vec4::from_array(*o)));
            p.clip.extend(p.eye.iter().map(|e| proj * *e));
        } else {
            let mvp = d.mvp;
            p.clip.extend(b.obj.iter().map(|o| mvp * Vec4::from_array(*o)));
        }
        fill_positions(d, p);
        let only = if reporting { None } else { crate::vertex::assemble::lit_vertices(&self.st, d, b, p, mode, n_pos, elts) };
        let vs = &d.stages;
        let layout = vs.layout;
        let nv = layout.count();
        if nv > 0 {
            p.var.resize(n, [0.0; MAX_VARYINGS]);
        }
        // Colours are clamped to [0, 1] before clipping and interpolation (§2.14.6).
        let clamp = |c: [f32; 4]| c.map(|c| if c > 0.0 { c.min(1.0) } else { 0.0 });
        let clamp3 = |c: [f32; 3]| c.map(|c| if c > 0.0 { c.min(1.0) } else { 0.0 });
        match &vs.light {
            Some(ls) if !vs.phong => {
                // Colours are filled by index below.
                p.color.resize(n, [0.0; 4]);
                if vs.two_side {
                    p.back.resize(n, [0.0; 4]);
                    if layout.secondary {
                        p.back_sec.resize(n, [0.0; 3]);
                    }
                }
                // Runs of vertices with the same materials, 8 at a time.
                let mut start = 0;
                while start < n {
                    let m = b.material.get(start);
                    let mut end = start + 1;
                    if b.material.varying {
                        while end < n && b.material.get(end) == m {
                            end += 1;
                        }
                    } else {
                        end = n;
                    }
                    let own;
                    let ls: &LightSetup = match b.materials.get(m as usize) {
                        None => ls,
                        Some(mats) => {
                            own = ls.with_materials(mats);
                            &own
                        }
                    };
                    let verts = match &only {
                        Some(list) => Verts::List(list),
                        None => Verts::Range(start..end),
                    };
                    dispatch(self.queue.level(), LightKernel { vs, ls, b, eye: &p.eye, verts, color: &mut p.color, back: &mut p.back, var: &mut p.var, back_sec: &mut p.back_sec, sec_at: layout.secondary.then_some(layout.secondary_at()) });
                    start = end;
                }
            }
            _ => {
                if b.color.varying {
                    p.color.extend(b.color.data.iter().map(|&c| clamp(c)));
                } else {
                    p.color.resize(n, clamp(b.color.value));
                }
                if vs.phong {
                    let at = layout.phong_at();
                    for i in 0..n {
                        let nrm = normal(vs, b.normal.get(i));
                        let e = p.eye[i];
                        let e = Vec3::new(e.x, e.y, e.z) / if e.w != 0.0 { e.w } else { 1.0 };
                        let v = &mut p.var[i][at..at + 6];
                        v[..3].copy_from_slice(&nrm.to_array());
                        v[3..].copy_from_slice(&e.to_array());
                    }
                } else if layout.secondary {
                    let at = layout.secondary_at();
                    for i in 0..n {
                        let s = b.secondary.get(i);
                        p.var[i][at..at + 3].copy_from_slice(&clamp3([s[0], s[1], s[2]]));
                    }
                }
            }
        }
        if let Some(from) = vs.fog {
            let at = layout.fog_at();
            for i in 0..n {
                p.var[i][at] = match from {
                    FogFrom::PlaneAbs => p.eye[i].z.abs(),
                    FogFrom::Plane => p.eye[i].z,
                    FogFrom::Radial => Vec3::new(p.eye[i].x, p.eye[i].y, p.eye[i].z).length(),
                    FogFrom::Coord => b.fog.get(i).abs(),
                };
            }
        }
        for ts in &vs.tex {
            let tc = &b.tex[ts.unit];
            let (need_n, need_e) = (ts.needs_normal(), ts.needs_eye());
            for i in 0..n {
                let nrm = if need_n { normal(vs, b.normal.get(i)) } else { Vec3::ZERO };
                let e = if need_e { p.eye[i] } else { Vec4::ZERO };
                ts.coords(tc.get(i), b.obj[i], e, nrm, &mut p.var[i][ts.at..ts.at + ts.n]);
            }
        }
        if let Some([size, a, b1, c]) = vs.point {
            // §3.3: size · sqrt(1 / (a + b d + c d²)), d the eye-space
            // distance to the vertex (Mesa uses |z_eye| instead; the spec's
            // distance is kept). Clamped where the point is queued.
            p.size.extend(p.eye.iter().map(|e| attenuated_size(size, [a, b1, c], *e)));
        }
        if b.edge.varying {
            p.edge.extend_from_slice(&b.edge.data);
        } else {
            p.edge.resize(n, b.edge.value);
        }
        for (w, c) in p.win.iter_mut().zip(&p.color) {
            w.color = *c;
        }
    }
}

/// The clip coordinates' outcodes and the window coordinates of every
/// vertex of the batch (colours follow once lit).
fn fill_positions(d: &Derived, p: &mut crate::vertex::batch::Processed) {
    if d.planes.user_count == 0 && !d.planes.depth_clamp {
        p.outcode.extend(p.clip.iter().map(|c| crate::clip::view_outcode(*c)));
    } else {
        for i in 0..p.clip.len() {
            // Eye coordinates exist when user planes are enabled (not for depth clamp alone).
            let v = ClipVertex { clip: p.clip[i], eye: p.eye.get(i).copied().unwrap_or(Vec4::ZERO), ..Default::default() };
            p.outcode.push(d.planes.outcode(&v));
        }
    }
    p.win.extend(p.clip.iter().map(|c| to_window(d, *c, [0.0; 4])));
}

/// The vertices a [`LightKernel`] lights.
enum Verts<'a> {
    /// A run of one material.
    Range(std::ops::Range<usize>),
    /// These (increasing) vertices, all of the state's material.
    List(&'a [u32]),
}

/// Lights a run of vertices of one material, 8 at a time (the lane loops
/// of [`LightSetup::eval8`] compile for the SIMD level it runs on).
struct LightKernel<'a> {
    vs: &'a VertexStages,
    ls: &'a LightSetup,
    b: &'a crate::vertex::batch::Batch,
    eye: &'a [Vec4],
    verts: Verts<'a>,
    color: &'a mut [[f32; 4]],
    back: &'a mut [[f32; 4]],
    var: &'a mut [Vary],
    back_sec: &'a mut [[f32; 3]],
    sec_at: Option<usize>,
}

impl Kernel for LightKernel<'_> {
    type Out = ();
    #[inline(always)]
    fn run<S: Simd>(self, s: S) {
        let clamp = |c: f32| if c > 0.0 { c.min(1.0) } else { 0.0 };
        let (list, len) = match &self.verts {
            Verts::Range(r) => (None, r.len()),
            Verts::List(l) => (Some(*l), l.len()),
        };
        let first = match &self.verts {
            Verts::Range(r) => r.start,
            Verts::List(_) => 0,
        };
        // Vertex k of the run.
        let vert = |k: usize| match list {
            Some(l) => l[k] as usize,
            None => first + k,
        };
        let mut k0 = 0;
        while k0 < len {
            let cnt = (len - k0).min(LANES);
            let mut nrm = [[0.0; LANES]; 3];
            let mut eye = [[0.0; LANES]; 3];
            let mut col = [[0.0; LANES]; 4];
            let mut at = [0usize; LANES];
            for j in 0..LANES {
                // Lanes past the end repeat the last vertex.
                let v = vert(k0 + j.min(cnt - 1));
                at[j] = v;
                let nv = normal(self.vs, self.b.normal.get(v));
                let e = self.eye[v];
                let w = if e.w != 0.0 && e.w != 1.0 { 1.0 / e.w } else { 1.0 };
                let c = self.b.color.get(v);
                for k in 0..3 {
                    nrm[k][j] = nv[k];
                    eye[k][j] = e[k] * w;
                }
                for k in 0..4 {
                    col[k][j] = c[k];
                }
            }
            let (nrm, eye, col) = (nrm.map(|l| s.set_f(l)), eye.map(|l| s.set_f(l)), col.map(|l| s.set_f(l)));
            let (c, sc) = self.ls.eval8(s, 0, &nrm, &eye, &col);
            let (c, sc) = (c.map(|l| s.to_f(l)), sc.map(|l| s.to_f(l)));
            for j in 0..cnt {
                let i = at[j];
                self.color[i] = [clamp(c[0][j]), clamp(c[1][j]), clamp(c[2][j]), clamp(c[3][j])];
                if let Some(a) = self.sec_at {
                    self.var[i][a..a + 3].copy_from_slice(&[clamp(sc[0][j]), clamp(sc[1][j]), clamp(sc[2][j])]);
                }
            }
            if self.vs.two_side {
                let neg = nrm.map(|l| s.splat(0.0) - l);
                let (c, sc) = self.ls.eval8(s, 1, &neg, &eye, &col);
                let (c, sc) = (c.map(|l| s.to_f(l)), sc.map(|l| s.to_f(l)));
                for j in 0..cnt {
                    let i = at[j];
                    self.back[i] = [clamp(c[0][j]), clamp(c[1][j]), clamp(c[2][j]), clamp(c[3][j])];
                    if self.sec_at.is_some() {
                        self.back_sec[i] = [clamp(sc[0][j]), clamp(sc[1][j]), clamp(sc[2][j])];
                    }
                }
            }
            k0 += cnt;
        }
    }
}

/// The eye-space normal of object normal `n`: the normal matrix (with
/// rescaling), then GL_NORMALIZE.
#[inline(always)]
fn normal(vs: &VertexStages, n: [f32; 3]) -> Vec3 {
    let e = vs.normal_matrix * Vec3::from_array(n);
    if vs.normalize {
        e.normalize_or_zero()
    } else {
        e
    }
}

/// Perspective division and the viewport transform (§2.11.1).
#[inline]
pub(crate) fn to_window(d: &Derived, clip: Vec4, color: [f32; 4]) -> WinVertex {
    let inv_w = 1.0 / clip.w;
    WinVertex {
        x: clip.x * inv_w * d.vp_scale[0] + d.vp_offset[0],
        y: clip.y * inv_w * d.vp_scale[1] + d.vp_offset[1],
        z: clip.z * inv_w * d.vp_scale[2] + d.vp_offset[2],
        inv_w,
        color,
    }
}

/// The attenuated point size of a vertex at eye position `e` (§3.3): `size`
/// times sqrt(1 / (a + b d + c d²)), d = |e|; the largest size where the
/// denominator is not positive.
pub(crate) fn attenuated_size(size: f32, [a, b, c]: [f32; 3], e: Vec4) -> f32 {
    let w = if e.w != 0.0 { e.w } else { 1.0 };
    let d = Vec3::new(e.x, e.y, e.z).length() / w.abs();
    let f = a + b * d + c * d * d;
    if f > 0.0 && f.is_finite() {
        size / f.sqrt()
    } else if f > 0.0 {
        0.0
    } else {
        crate::raster::point::MAX_POINT_SIZE
    }
}

/// The varyings of no vertex (for layouts of count 0).
pub(crate) const NO_VARY: Vary = [0.0; MAX_VARYINGS];
