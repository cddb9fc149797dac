//! `gluDisk` and `gluPartialDisk`: an annulus in the z = 0 plane between
//! `inner` and `outer`, slices around it and loops from the outer edge in,
//! emitted exactly as Mesa's GLU does (measured). Angles are in degrees
//! from +y towards +x; a disk is a partial disk from 0 sweeping 360.

use super::quadric::{sin_cos, DrawStyle, Normals, Orientation, Out, Quadric, MAX_DIVISIONS};
use super::{
    GlSink, GLU_INVALID_VALUE, GL_LINE_STRIP, GL_POINTS, GL_QUAD_STRIP, GL_TRIANGLE_FAN,
};
use std::f64::consts::PI;

impl Quadric {
    /// `gluDisk`.
    pub fn disk<S: GlSink + ?Sized>(&mut self, gl: &mut S, inner: f64, outer: f64, slices: i32, loops: i32) {
        self.partial_disk(gl, inner, outer, slices, loops, 0.0, 360.0);
    }

    /// `gluPartialDisk`. A sweep beyond ±360 degrees draws the full disk; a
    /// negative sweep is turned into a positive one ending at `start`.
    #[allow(clippy::too_many_arguments)]
    pub fn partial_disk<S: GlSink + ?Sized>(
        &mut self,
        gl: &mut S,
        inner: f64,
        outer: f64,
        slices: i32,
        loops: i32,
        start: f64,
        sweep: f64,
    ) {
        let slices = slices.min(MAX_DIVISIONS);
        if slices < 2 || loops < 1 || outer <= 0.0 || inner < 0.0 || inner > outer {
            return self.error(GLU_INVALID_VALUE);
        }
        let (mut start, mut sweep) = (start, sweep);
        if sweep < -360.0 || sweep > 360.0 {
            sweep = 360.0;
        }
        if sweep < 0.0 {
            start += sweep;
            sweep = -sweep;
        }
        let full = sweep == 360.0;
        let (ns, nl) = (slices as usize, loops as usize);
        // Radial lines: one per slice for a full disk, else slices + 1.
        let spokes = if full { ns } else { ns + 1 };
        let delta = (outer - inner) as f32;
        let offset = f64::from((start / 180.0 * PI) as f32);
        let mut dir: Vec<(f32, f32)> = (0..=ns)
            .map(|i| sin_cos((offset + PI * sweep / 180.0 * i as f64 / slices as f64) as f32))
            .collect();
        if full {
            dir[ns] = dir[0];
        }
        let outside = self.orientation == Orientation::Outside;
        if self.normals != Normals::None {
            gl.normal3f(0.0, 0.0, if outside { 1.0 } else { -1.0 });
        }
        let mut o = Out { gl, normals: false, texture: self.texture };
        let radius_at = |j: usize| (outer - f64::from(delta * (j as f32 / loops as f32))) as f32;
        let tex_scale = |r: f32| (f64::from(r) / outer / 2.0) as f32;
        let point = |o: &mut Out<S>, i: usize, r: f32| {
            let ts = tex_scale(r);
            let (s, c) = dir[i];
            o.tex(
                (f64::from(ts * s) + 0.5) as f32,
                (f64::from(ts * c) + 0.5) as f32,
            );
            o.vertex(r * s, r * c, 0.0);
        };
        // The arc at loop j, all slices.
        let arc = |o: &mut Out<S>, j: usize| {
            let r = radius_at(j);
            o.begin(GL_LINE_STRIP);
            for i in 0..=ns {
                point(o, i, r);
            }
            o.end();
        };
        // The radial line at slice i, all loops.
        let spoke = |o: &mut Out<S>, i: usize| {
            o.begin(GL_LINE_STRIP);
            for j in 0..=nl {
                point(o, i, radius_at(j));
            }
            o.end();
        };

        match self.style {
            DrawStyle::Fill => {
                let rings = if inner == 0.0 {
                    // The innermost loop is a fan around the centre.
                    o.begin(GL_TRIANGLE_FAN);
                    o.tex(0.5, 0.5);
                    o.vertex(0.0, 0.0, 0.0);
                    let r = radius_at(nl - 1);
                    for k in 0..=ns {
                        let i = if outside { ns - k } else { k };
                        point(&mut o, i, r);
                    }
                    o.end();
                    nl - 1
                } else {
                    nl
                };
                for j in 0..rings {
                    let (lo, hi) = (radius_at(j), radius_at(j + 1));
                    let (first, second) = if outside { (lo, hi) } else { (hi, lo) };
                    o.begin(GL_QUAD_STRIP);
                    for i in 0..=ns {
                        point(&mut o, i, first);
                        point(&mut o, i, second);
                    }
                    o.end();
                }
            }
            DrawStyle::Point => {
                o.begin(GL_POINTS);
                for i in 0..spokes {
                    for j in 0..=nl {
                        point(&mut o, i, radius_at(j));
                    }
                }
                o.end();
            }
            DrawStyle::Line => {
                if inner == outer {
                    o.begin(GL_LINE_STRIP);
                    for (s, c) in dir.iter().copied() {
                        o.tex((f64::from(s / 2.0) + 0.5) as f32, (f64::from(c / 2.0) + 0.5) as f32);
                        o.vertex((inner * f64::from(s)) as f32, (inner * f64::from(c)) as f32, 0.0);
                    }
                    o.end();
                    return;
                }
                for j in 0..=nl {
                    arc(&mut o, j);
                }
                for i in 0..spokes {
                    spoke(&mut o, i);
                }
            }
            DrawStyle::Silhouette => {
                if !full {
                    spoke(&mut o, 0);
                    spoke(&mut o, ns);
                }
                arc(&mut o, 0);
                if inner != outer {
                    arc(&mut o, nl);
                }
            }
        }
    }
}
