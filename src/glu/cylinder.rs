//! `gluCylinder`: a (possibly conical) tube along +z from radius `base` at
//! z = 0 to radius `top` at z = `height`, emitted exactly as Mesa's GLU
//! does (measured). Slice `i` lies at angle `2πi/slices` from +y towards +x.

use super::quadric::{sin_cos, DrawStyle, Normals, Orientation, Out, Quadric, MAX_DIVISIONS};
use super::{GlSink, GLU_INVALID_VALUE, GL_LINE_STRIP, GL_POINTS, GL_QUAD_STRIP};
use std::f64::consts::PI;

impl Quadric {
    /// `gluCylinder`.
    pub fn cylinder<S: GlSink + ?Sized>(
        &mut self,
        gl: &mut S,
        base: f64,
        top: f64,
        height: f64,
        slices: i32,
        stacks: i32,
    ) {
        let slices = slices.min(MAX_DIVISIONS);
        if slices < 2 || stacks < 1 || base < 0.0 || top < 0.0 || height < 0.0 {
            return self.error(GLU_INVALID_VALUE);
        }
        let delta = (base - top) as f32;
        let length = (f64::from(delta * delta) + height * height).sqrt() as f32;
        if length == 0.0 {
            return self.error(GLU_INVALID_VALUE);
        }
        let (ns, nt) = (slices as usize, stacks as usize);
        let sign = if self.orientation == Orientation::Outside { 1.0 } else { -1.0 };
        let z_normal = delta / length;
        let xy_ratio = f64::from((height / f64::from(length)) as f32);

        // Vertex directions, smooth normals and flat (half a slice back)
        // normals per slice; slices + 1 entries, the last equal to the first.
        let mut dir = Vec::with_capacity(ns + 1);
        let mut smooth_n = Vec::with_capacity(ns + 1);
        let mut flat_n = Vec::with_capacity(ns + 1);
        for i in 0..ns {
            let a = (2.0 * PI * i as f64 / slices as f64) as f32;
            dir.push(sin_cos(a));
            let a = f64::from(a);
            smooth_n.push(((sign * xy_ratio * a.sin()) as f32, (sign * xy_ratio * a.cos()) as f32));
            let a = f64::from((2.0 * PI * (i as f64 - 0.5) / slices as f64) as f32);
            flat_n.push(((sign * xy_ratio * a.sin()) as f32, (sign * xy_ratio * a.cos()) as f32));
        }
        dir.push(dir[0]);
        smooth_n.push(smooth_n[0]);
        flat_n.push(flat_n[0]);

        let z_at = |j: usize| (j as f64 * height / stacks as f64) as f32;
        let radius_at = |j: usize| (base - f64::from(delta * (j as f32 / stacks as f32))) as f32;
        let tex_s = |i: usize| 1.0f32 - i as f32 / ns as f32;
        let tex_t = |j: usize| j as f32 / nt as f32;
        let flat = self.normals == Normals::Flat;
        let outside = sign > 0.0;
        let mut o = Out { gl, normals: self.normals != Normals::None, texture: self.texture };
        let vertex = |o: &mut Out<S>, i: usize, j: usize| {
            let r = radius_at(j);
            o.vertex(r * dir[i].0, r * dir[i].1, z_at(j));
        };
        // A ring at stack j, with flat normals if the mode asks for them.
        let ring = |o: &mut Out<S>, j: usize| {
            o.begin(GL_LINE_STRIP);
            for i in 0..=ns {
                let n = if flat { flat_n[i] } else { smooth_n[i] };
                o.normal(n.0, n.1, z_normal);
                o.tex(tex_s(i), tex_t(j));
                vertex(o, i, j);
            }
            o.end();
        };

        match self.style {
            DrawStyle::Fill => {
                for j in 0..nt {
                    let (first, second) = if outside { (j, j + 1) } else { (j + 1, j) };
                    o.begin(GL_QUAD_STRIP);
                    for i in 0..=ns {
                        let n = if flat { flat_n[i] } else { smooth_n[i] };
                        o.normal(n.0, n.1, z_normal);
                        o.tex(tex_s(i), tex_t(first));
                        vertex(&mut o, i, first);
                        o.tex(tex_s(i), tex_t(second));
                        vertex(&mut o, i, second);
                    }
                    o.end();
                }
            }
            DrawStyle::Point => {
                o.begin(GL_POINTS);
                for (i, n) in smooth_n.iter().take(ns).enumerate() {
                    o.normal(n.0, n.1, z_normal);
                    for j in 0..=nt {
                        o.tex(tex_s(i), tex_t(j));
                        vertex(&mut o, i, j);
                    }
                }
                o.end();
            }
            DrawStyle::Line | DrawStyle::Silhouette => {
                if self.style == DrawStyle::Line {
                    for j in 1..nt {
                        ring(&mut o, j);
                    }
                }
                ring(&mut o, 0);
                ring(&mut o, nt);
                for (i, n) in smooth_n.iter().take(ns).enumerate() {
                    o.normal(n.0, n.1, 0.0);
                    o.begin(GL_LINE_STRIP);
                    for j in 0..=nt {
                        o.tex(tex_s(i), tex_t(j));
                        vertex(&mut o, i, j);
                    }
                    o.end();
                }
            }
        }
    }
}
