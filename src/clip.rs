//! Clipping in homogeneous clip coordinates (OpenGL 1.5 §2.12): the six planes
//! of the view volume `-w <= x, y, z <= w` and the user clip planes, which are
//! tested against eye coordinates. Polygons are clipped plane by plane
//! (Sutherland–Hodgman), lines parametrically; attributes are interpolated
//! linearly in clip space, which perspective division makes correct.

use glam::Vec4;

/// A vertex after transformation, before clipping.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ClipVertex {
    /// Clip coordinates.
    pub clip: Vec4,
    /// Eye coordinates (only used by user clip planes).
    pub eye: Vec4,
    /// Primary colour (the front colour with two-sided lighting).
    pub color: [f32; 4],
    /// The back colour of two-sided lighting.
    pub back: [f32; 4],
    /// Varyings (secondary colour, fog coordinate, eye normal and position).
    pub var: crate::raster::Vary,
    /// The back secondary colour of two-sided lighting.
    pub back_sec: [f32; 3],
    /// Edge flag of the edge that starts at this vertex.
    pub edge: bool,
}

impl ClipVertex {
    /// Linear interpolation `a + t (b - a)` of every attribute.
    pub fn lerp(&self, b: &ClipVertex, t: f32) -> ClipVertex {
        let mut clip = self.clip + (b.clip - self.clip) * t;
        if !clip.is_finite() && self.clip.is_finite() && b.clip.is_finite() {
            // b − a overflowed (coordinates beyond 1.7e38): in double.
            clip = Vec4::from_array(std::array::from_fn(|i| {
                let (a, b) = (f64::from(self.clip[i]), f64::from(b.clip[i]));
                (a + (b - a) * f64::from(t)) as f32
            }));
        }
        ClipVertex {
            clip,
            eye: self.eye + (b.eye - self.eye) * t,
            color: std::array::from_fn(|i| self.color[i] + (b.color[i] - self.color[i]) * t),
            back: std::array::from_fn(|i| self.back[i] + (b.back[i] - self.back[i]) * t),
            var: std::array::from_fn(|i| self.var[i] + (b.var[i] - self.var[i]) * t),
            back_sec: std::array::from_fn(|i| self.back_sec[i] + (b.back_sec[i] - self.back_sec[i]) * t),
            edge: self.edge,
        }
    }
}

/// The clip planes in force: view volume always, user planes where enabled.
#[derive(Clone, Copy, Debug, Default)]
pub struct Planes {
    /// Enabled user planes in eye coordinates; the first `user_count` count.
    pub user: [Vec4; crate::state::MAX_CLIP_PLANES],
    /// Number of enabled user planes.
    pub user_count: usize,
    /// GL_DEPTH_CLAMP: the near and far planes do not clip; plane 4 is
    /// `w >= W_EPSILON` instead (nothing reaches the perspective division
    /// with w near 0 or behind the eye), plane 5 clips nothing.
    pub depth_clamp: bool,
}

/// The smallest clip w that a vertex keeps when the near plane does not clip
/// (GL_DEPTH_CLAMP).
pub const W_EPSILON: f32 = 1e-6;

impl Planes {
    /// The view volume and the given user planes (at most 8).
    pub fn with_user(user: &[Vec4]) -> Planes {
        let mut p = Planes::default();
        for (d, s) in p.user.iter_mut().zip(user) {
            *d = *s;
        }
        p.user_count = user.len().min(p.user.len());
        p
    }
}

/// Outcode of clip coordinates against the view volume only (bit i: outside
/// plane i, in the order of [`Planes::distance`]); NaN counts as outside.
#[inline(always)]
pub fn view_outcode(c: Vec4) -> u32 {
    (!(c.w + c.x >= 0.0)) as u32
        | ((!(c.w - c.x >= 0.0)) as u32) << 1
        | ((!(c.w + c.y >= 0.0)) as u32) << 2
        | ((!(c.w - c.y >= 0.0)) as u32) << 3
        | ((!(c.w + c.z >= 0.0)) as u32) << 4
        | ((!(c.w - c.z >= 0.0)) as u32) << 5
}

/// Number of view-volume planes.
const VIEW_PLANES: usize = 6;

/// Where the segment from distance `da` (inside) to `db` crosses the plane:
/// `da / (da − db)`, in double when the difference overflows.
#[inline(always)]
fn crossing(da: f32, db: f32) -> f32 {
    let d = da - db;
    if d.is_finite() {
        da / d
    } else {
        (f64::from(da) / (f64::from(da) - f64::from(db))) as f32
    }
}

impl Planes {
    /// Signed distance of `v` to plane `i` (inside when >= 0).
    #[inline(always)]
    pub fn distance(&self, v: &ClipVertex, i: usize) -> f32 {
        let c = v.clip;
        match i {
            0 => c.w + c.x,
            1 => c.w - c.x,
            2 => c.w + c.y,
            3 => c.w - c.y,
            4 if self.depth_clamp => c.w - W_EPSILON,
            5 if self.depth_clamp => 1.0,
            4 => c.w + c.z,
            5 => c.w - c.z,
            _ => self.user[i - VIEW_PLANES].dot(v.eye),
        }
    }

    /// Total number of planes.
    pub fn count(&self) -> usize {
        VIEW_PLANES + self.user_count
    }

    /// Bit i set: `v` is outside plane i. NaN coordinates count as outside.
    #[inline(always)]
    pub fn outcode(&self, v: &ClipVertex) -> u32 {
        let mut code = 0;
        for i in 0..self.count() {
            let d = self.distance(v, i);
            if !(d >= 0.0) {
                code |= 1 << i;
            }
        }
        code
    }

    /// Clips a convex polygon; `codes` is the union of the vertices' outcodes.
    /// The result is left in `out` (empty when nothing remains); `tmp` is
    /// scratch space, passed in so that clipping does not allocate.
    pub fn clip_polygon(&self, input: &[ClipVertex], codes: u32, out: &mut Vec<ClipVertex>, tmp: &mut Vec<ClipVertex>) {
        out.clear();
        out.extend_from_slice(input);
        for plane in 0..self.count() {
            if codes & (1 << plane) == 0 {
                continue;
            }
            tmp.clear();
            let n = out.len();
            for k in 0..n {
                let cur = &out[k];
                let next = &out[(k + 1) % n];
                let dc = self.distance(cur, plane);
                let dn = self.distance(next, plane);
                let cin = dc >= 0.0;
                let nin = dn >= 0.0;
                if cin {
                    tmp.push(*cur);
                }
                if cin != nin {
                    // Interpolate from the inside vertex towards the outside one, so
                    // that both sides of a shared edge compute the same point.
                    let mut p = if cin { cur.lerp(next, crossing(dc, dn)) } else { next.lerp(cur, crossing(dn, dc)) };
                    // Leaving: the edge that follows lies on the clip plane and is new;
                    // like Mesa, it is a boundary edge for user planes only.
                    // Entering: the rest of the original edge keeps its flag.
                    p.edge = if cin { plane >= VIEW_PLANES } else { cur.edge };
                    self.snap(&mut p, plane);
                    tmp.push(p);
                }
            }
            std::mem::swap(out, tmp);
            if out.len() < 3 {
                out.clear();
                return;
            }
        }
    }

    /// Puts a vertex made on view plane `plane` exactly onto it. Interpolated
    /// from vertices far outside (1e7 and beyond), its coordinate carries an
    /// error of an ulp of theirs, which can exceed the whole view volume and
    /// move a polygon that covers the viewport off part of it. Only where
    /// `w > 0`: a vertex with `w <= 0` on a side plane lies outside the view
    /// volume anyway (a later plane removes it), and snapping it would move it
    /// across the planes already clipped.
    #[inline(always)]
    fn snap(&self, p: &mut ClipVertex, plane: usize) {
        let w = p.clip.w;
        if !(w > 0.0 && w.is_finite()) {
            return;
        }
        match plane {
            0 => p.clip.x = -w,
            1 => p.clip.x = w,
            2 => p.clip.y = -w,
            3 => p.clip.y = w,
            4 if !self.depth_clamp => p.clip.z = -w,
            5 if !self.depth_clamp => p.clip.z = w,
            _ => {}
        }
    }

    /// Clips the segment `a`–`b`; `codes` is the union of their outcodes.
    pub fn clip_line(&self, a: &ClipVertex, b: &ClipVertex, codes: u32) -> Option<(ClipVertex, ClipVertex)> {
        let mut t0 = 0.0f32;
        let mut t1 = 1.0f32;
        for plane in 0..self.count() {
            if codes & (1 << plane) == 0 {
                continue;
            }
            let da = self.distance(a, plane);
            let db = self.distance(b, plane);
            if da < 0.0 && db < 0.0 {
                return None;
            }
            if da < 0.0 {
                t0 = t0.max(crossing(da, db));
            } else if db < 0.0 {
                t1 = t1.min(crossing(da, db));
            }
            if !(t0 <= t1) {
                return None;
            }
        }
        let na = if t0 > 0.0 { a.lerp(b, t0) } else { *a };
        let nb = if t1 < 1.0 { a.lerp(b, t1) } else { *b };
        Some((na, nb))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: f32, y: f32, z: f32, w: f32) -> ClipVertex {
        ClipVertex { clip: Vec4::new(x, y, z, w), eye: Vec4::new(x, y, z, w), color: [x, y, z, 1.0], edge: true, ..Default::default() }
    }

    #[test]
    fn triangle_clipped_by_each_view_plane_stays_inside() {
        let planes = Planes::default();
        for plane in 0..6 {
            // A triangle that pokes out through plane `plane` only.
            let axis = plane / 2;
            let sign = if plane % 2 == 0 { -1.0 } else { 1.0 };
            let mut p = [[0.0f32; 3]; 3];
            p[0][axis] = 2.0 * sign;
            p[1][(axis + 1) % 3] = 0.5;
            p[2][(axis + 2) % 3] = 0.5;
            let tri: Vec<ClipVertex> = p.iter().map(|q| v(q[0], q[1], q[2], 1.0)).collect();
            let codes = tri.iter().fold(0, |c, x| c | planes.outcode(x));
            assert_eq!(codes, 1 << plane, "plane {plane}");
            let mut out = Vec::new();
            planes.clip_polygon(&tri, codes, &mut out, &mut Vec::new());
            assert_eq!(out.len(), 4, "plane {plane}: one vertex cut off makes a quad");
            for q in &out {
                assert!(planes.distance(q, plane) >= -1e-6);
                assert!((q.clip[axis] * sign - 1.0).abs() < 1e-6 || q.clip[axis].abs() < 1.0);
                // colour follows position
                assert!((q.color[axis] - q.clip[axis]).abs() < 1e-6);
            }
            // the new edge on the plane is not an original edge
            assert_eq!(out.iter().filter(|q| !q.edge).count(), 1);
        }
    }

    #[test]
    fn a_huge_covering_triangle_clips_to_the_exact_view_square() {
        let planes = Planes::default();
        for r in [1e6f32, 1e7, 4e9, 1e30, 1e38] {
            let tri = [v(-r, -r, 0.0, 1.0), v(3.0 * r, -r, 0.0, 1.0), v(-r, 3.0 * r, 0.0, 1.0)];
            let codes = tri.iter().fold(0, |c, x| c | planes.outcode(x));
            let mut out = Vec::new();
            planes.clip_polygon(&tri, codes, &mut out, &mut Vec::new());
            let mut corners: Vec<(f32, f32)> = out.iter().map(|q| (q.clip.x, q.clip.y)).collect();
            corners.sort_by(|a, b| a.partial_cmp(b).unwrap());
            corners.dedup();
            assert_eq!(corners, [(-1.0, -1.0), (-1.0, 1.0), (1.0, -1.0), (1.0, 1.0)], "r = {r:e}");
        }
    }

    #[test]
    fn user_plane_clips_in_eye_space() {
        let planes = Planes::with_user(&[Vec4::new(1.0, 0.0, 0.0, 0.0)]); // keep x >= 0
        let a = v(-0.5, 0.0, 0.0, 1.0);
        let b = v(0.5, 0.0, 0.0, 1.0);
        let codes = planes.outcode(&a) | planes.outcode(&b);
        assert_eq!(codes, 1 << 6);
        let (na, nb) = planes.clip_line(&a, &b, codes).unwrap();
        assert!(na.clip.x.abs() < 1e-6);
        assert_eq!(nb, b);
        assert!(planes.clip_line(&a, &v(-0.1, 0.0, 0.0, 1.0), codes).is_none());
    }

    #[test]
    fn line_clipped_against_near_and_far_with_w() {
        let planes = Planes::default();
        let a = v(0.0, 0.0, -3.0, 2.0);
        let b = v(0.0, 0.0, 3.0, 2.0);
        let codes = planes.outcode(&a) | planes.outcode(&b);
        let (na, nb) = planes.clip_line(&a, &b, codes).unwrap();
        assert!((na.clip.z + 2.0).abs() < 1e-5);
        assert!((nb.clip.z - 2.0).abs() < 1e-5);
    }

    #[test]
    fn view_outcode_matches_planes() {
        let planes = Planes::default();
        for c in [v(2.0, 0.0, 0.0, 1.0), v(0.0, -3.0, 0.5, 1.0), v(0.0, 0.0, 1.5, 1.0), v(f32::NAN, 0.0, 0.0, 1.0), v(0.1, 0.2, 0.3, 1.0)] {
            assert_eq!(view_outcode(c.clip), planes.outcode(&c));
        }
    }

    #[test]
    fn depth_clamp_clips_at_positive_w_only() {
        let planes = Planes { depth_clamp: true, ..Planes::default() };
        // In front of the near plane and beyond the far plane: inside.
        assert_eq!(planes.outcode(&v(0.0, 0.0, -5.0, 1.0)), 0);
        assert_eq!(planes.outcode(&v(0.0, 0.0, 5.0, 1.0)), 0);
        // w = 0 and behind the eye: outside plane 4 only.
        assert_eq!(planes.outcode(&v(0.0, 0.0, 0.0, 0.0)), 1 << 4);
        assert_eq!(planes.outcode(&v(0.0, 0.0, 1.0, -1.0)) & (1 << 4), 1 << 4);
        // A segment from behind the eye to the front is cut at w = W_EPSILON:
        // finite window coordinates.
        let a = v(0.0, 0.0, 2.0, -1.0);
        let b = v(0.5, 0.5, -3.0, 2.0);
        let codes = planes.outcode(&a) | planes.outcode(&b);
        let (na, nb) = planes.clip_line(&a, &b, codes).unwrap();
        assert!(na.clip.w >= W_EPSILON * 0.99 && (na.clip.z / na.clip.w).is_finite());
        assert_eq!(nb, b);
        let tri = [a, b, v(-0.5, 0.5, -3.0, 2.0)];
        let mut out = Vec::new();
        planes.clip_polygon(&tri, codes, &mut out, &mut Vec::new());
        assert!(out.len() >= 3);
        for q in &out {
            assert!(q.clip.w > 0.0 && (q.clip.x / q.clip.w).is_finite() && (q.clip.z / q.clip.w).is_finite());
        }
    }

    #[test]
    fn nan_vertex_is_outside() {
        let planes = Planes::default();
        assert_ne!(planes.outcode(&v(f32::NAN, 0.0, 0.0, 1.0)), 0);
    }
}
