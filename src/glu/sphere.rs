//! `gluSphere`: a sphere around the z axis, slices around it and stacks
//! from +z to -z, emitted exactly as Mesa's GLU does (measured).
//!
//! Slice `i` lies at angle `2πi/slices` measured from +y towards +x; stack
//! `j` at polar angle `πj/stacks` from +z. Angles are kept in single
//! precision and their sines and cosines taken in double precision, then
//! rounded, which is what makes the output bit-identical.

use super::quadric::{sin_cos, DrawStyle, Normals, Orientation, Out, Quadric, MAX_DIVISIONS};
use super::{GlSink, GLU_INVALID_VALUE, GL_LINE_STRIP, GL_POINTS, GL_QUAD_STRIP, GL_TRIANGLE_FAN};
use std::f64::consts::PI;

/// Per-call tables of the sphere's angles.
struct Tables {
    /// sin/cos of each slice angle, `slices + 1` entries (last = first).
    slice_sin: Vec<f32>,
    slice_cos: Vec<f32>,
    /// sin/cos of the angles half a slice before each slice (flat normals).
    face_sin: Vec<f32>,
    face_cos: Vec<f32>,
    /// Radius of each stack's ring (0 at the poles) and its height.
    ring: Vec<f32>,
    height: Vec<f32>,
    /// Polar sin/cos of each stack, negated when the orientation is inside.
    stack_sin: Vec<f32>,
    stack_cos: Vec<f32>,
    /// Polar sin/cos half a stack before each stack (flat normals), signed.
    face_stack_sin: Vec<f32>,
    face_stack_cos: Vec<f32>,
}

impl Tables {
    fn new(radius: f64, slices: usize, stacks: usize, sign: f64) -> Self {
        let slice_angle = |k: f64| (2.0 * PI * k / slices as f64) as f32;
        let stack_angle = |k: f64| (PI * k / stacks as f64) as f32;
        let mut t = Tables {
            slice_sin: Vec::with_capacity(slices + 1),
            slice_cos: Vec::with_capacity(slices + 1),
            face_sin: Vec::with_capacity(slices + 1),
            face_cos: Vec::with_capacity(slices + 1),
            ring: Vec::with_capacity(stacks + 1),
            height: Vec::with_capacity(stacks + 1),
            stack_sin: Vec::with_capacity(stacks + 1),
            stack_cos: Vec::with_capacity(stacks + 1),
            face_stack_sin: Vec::with_capacity(stacks + 1),
            face_stack_cos: Vec::with_capacity(stacks + 1),
        };
        for i in 0..slices {
            let (s, c) = sin_cos(slice_angle(i as f64));
            t.slice_sin.push(s);
            t.slice_cos.push(c);
            let (s, c) = sin_cos(slice_angle(i as f64 - 0.5));
            t.face_sin.push(s);
            t.face_cos.push(c);
        }
        for v in [&mut t.slice_sin, &mut t.slice_cos, &mut t.face_sin, &mut t.face_cos] {
            v.push(v[0]);
        }
        for j in 0..=stacks {
            let a = f64::from(stack_angle(j as f64));
            t.ring.push((radius * a.sin()) as f32);
            t.height.push((radius * a.cos()) as f32);
            t.stack_sin.push((sign * a.sin()) as f32);
            t.stack_cos.push((sign * a.cos()) as f32);
            let a = f64::from(stack_angle(j as f64 - 0.5));
            t.face_stack_sin.push((sign * a.sin()) as f32);
            t.face_stack_cos.push((sign * a.cos()) as f32);
        }
        // The poles are exact points.
        t.ring[0] = 0.0;
        t.ring[stacks] = 0.0;
        t
    }
}

impl Quadric {
    /// `gluSphere`.
    pub fn sphere<S: GlSink + ?Sized>(&mut self, gl: &mut S, radius: f64, slices: i32, stacks: i32) {
        let slices = slices.min(MAX_DIVISIONS);
        let stacks = stacks.min(MAX_DIVISIONS);
        if slices < 2 || stacks < 1 || radius < 0.0 {
            return self.error(GLU_INVALID_VALUE);
        }
        let (ns, nt) = (slices as usize, stacks as usize);
        let outside = self.orientation == Orientation::Outside;
        let t = Tables::new(radius, ns, nt, if outside { 1.0 } else { -1.0 });
        let smooth = self.normals == Normals::Smooth;
        let flat = self.normals == Normals::Flat;
        let mut o = Out { gl, normals: self.normals != Normals::None, texture: self.texture };
        let tex_s = |i: usize| 1.0f32 - i as f32 / ns as f32;
        let tex_t = |j: usize| 1.0f32 - j as f32 / nt as f32;
        let ring_vertex = |o: &mut Out<S>, i: usize, j: usize| {
            o.vertex(t.ring[j] * t.slice_sin[i], t.ring[j] * t.slice_cos[i], t.height[j]);
        };
        // The smooth normal of slice i scaled by a stack's (sin, cos).
        let slice_normal = |o: &mut Out<S>, i: usize, (s, c): (f32, f32)| {
            o.normal(t.slice_sin[i] * s, t.slice_cos[i] * s, c);
        };
        let face_normal = |o: &mut Out<S>, i: usize, (s, c): (f32, f32)| {
            o.normal(t.face_sin[i] * s, t.face_cos[i] * s, c);
        };
        let stack = |j: usize| (t.stack_sin[j], t.stack_cos[j]);
        let face_stack = |j: usize| (t.face_stack_sin[j], t.face_stack_cos[j]);

        match self.style {
            DrawStyle::Fill => {
                let strips = if self.texture {
                    0..nt
                } else {
                    // Without texture coordinates the caps are fans.
                    let cap_fan = |o: &mut Out<S>, top: bool| {
                        let (ring_j, normal_j) = if top { (1, 1) } else { (nt - 1, nt) };
                        let scale = if flat { face_stack(normal_j) } else { stack(ring_j) };
                        if smooth {
                            // Mesa indexes the slice table by the pole's stack
                            // index here; past the table the value is arbitrary.
                            let pole = if top { 0 } else { nt };
                            slice_normal(o, pole.min(ns), stack(pole));
                        }
                        o.begin(GL_TRIANGLE_FAN);
                        let z = if top { radius as f32 } else { -(radius as f32) };
                        o.vertex(0.0, 0.0, z);
                        // Outside, the top fan runs backwards and the bottom
                        // fan forwards; inside, the other way round.
                        let forward = top != outside;
                        for k in 0..=ns {
                            let i = if forward { k } else { ns - k };
                            if smooth {
                                slice_normal(o, i, scale);
                            } else if flat {
                                if forward {
                                    face_normal(o, i, scale);
                                } else if i != ns {
                                    face_normal(o, i + 1, scale);
                                }
                            }
                            ring_vertex(o, i, ring_j);
                        }
                        o.end();
                    };
                    cap_fan(&mut o, true);
                    cap_fan(&mut o, false);
                    1..nt - 1
                };
                for j in strips {
                    // First and second vertex of each pair: outside, the
                    // lower ring (j+1) comes first.
                    let (first, second) = if outside { (j + 1, j) } else { (j, j + 1) };
                    o.begin(GL_QUAD_STRIP);
                    for i in 0..=ns {
                        if smooth {
                            slice_normal(&mut o, i, stack(first));
                        }
                        o.tex(tex_s(i), tex_t(first));
                        ring_vertex(&mut o, i, first);
                        if smooth {
                            slice_normal(&mut o, i, stack(second));
                        } else if flat {
                            face_normal(&mut o, i, face_stack(j + 1));
                        }
                        o.tex(tex_s(i), tex_t(second));
                        ring_vertex(&mut o, i, second);
                    }
                    o.end();
                }
            }
            DrawStyle::Point => {
                o.begin(GL_POINTS);
                for j in 0..=nt {
                    for i in 0..ns {
                        slice_normal(&mut o, i, stack(j));
                        o.tex(tex_s(i), tex_t(j));
                        ring_vertex(&mut o, i, j);
                    }
                }
                o.end();
            }
            DrawStyle::Line | DrawStyle::Silhouette => {
                for j in 1..nt {
                    o.begin(GL_LINE_STRIP);
                    for i in 0..=ns {
                        if flat {
                            face_normal(&mut o, i, stack(j));
                        } else {
                            slice_normal(&mut o, i, stack(j));
                        }
                        o.tex(tex_s(i), tex_t(j));
                        ring_vertex(&mut o, i, j);
                    }
                    o.end();
                }
                for i in 0..ns {
                    o.begin(GL_LINE_STRIP);
                    for j in 0..=nt {
                        // Flat: Mesa takes the polar angles half a stack back.
                        slice_normal(&mut o, i, if flat { face_stack(j) } else { stack(j) });
                        o.tex(tex_s(i), tex_t(j));
                        ring_vertex(&mut o, i, j);
                    }
                    o.end();
                }
            }
        }
    }
}
