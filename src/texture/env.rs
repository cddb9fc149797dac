//! The texturing fragment stage: sample every enabled unit, then apply the
//! units' environments in order (OpenGL 1.5 §3.8.13, tables 3.22–3.24).
//!
//! The texture colours of all units are sampled first, so that a unit's
//! combiner can read another unit's texture (GL_TEXTUREn sources,
//! ARB_texture_env_crossbar). Colours are in [0, 1] inside the stage; the
//! group's colour is in [0, 255] scale on the way in and out.

use super::sample::Sampler;
use super::{BaseFormat, Env, MAX_UNITS};
use crate::raster::fragment::Group;
use crate::raster::simd::Simd;
use crate::types::{CombineFunc, CombineOperand, CombineSource, EnvMode};
use std::sync::Arc;

/// One unit as a draw keeps it: its sampler, environment and where its
/// coordinates are among the varyings.
#[derive(Clone, Debug, PartialEq)]
pub struct UnitStage {
    /// The unit's index (for GL_TEXTUREn sources).
    pub unit: usize,
    /// What it samples.
    pub sampler: Arc<Sampler>,
    /// Its environment (GL_TEXTURE_ENV_COLOR clamped to [0, 1]).
    pub env: Env,
    /// Index of its first coordinate among the varyings.
    pub at: usize,
    /// Its number of coordinates: 2 (s, q), 3 (s, t, q) or 4 (s, t, r, q).
    pub n: usize,
}

/// What [`texture_stage`] computes per lane, in [0, 1].
type Rgba<S> = [<S as Simd>::F; 4];

/// The texturing stage on group `g`. `quad_odd`: the window height is odd.
///
/// The derivatives of the coordinates are those of Mesa's softpipe: per
/// 2x2 quad of pixels (rows paired as in a top-down framebuffer), the
/// differences of the projected coordinates from the quad's bottom-left
/// pixel to its bottom-right and top-left ones — found here from the
/// primitive's planes, so that every pixel of a quad gets the same level
/// of detail whichever group it is in.
#[inline(always)]
pub fn texture_stage<S: Simd>(s: S, g: &mut Group<S>, units: &[UnitStage], quad_odd: bool) {
    let k = s.splat(1.0 / 255.0);
    let zero = s.splat(0.0);
    let one = s.splat(1.0);
    let mut tex: [Rgba<S>; MAX_UNITS] = [[zero; 4]; MAX_UNITS];
    // Each lane's offset from its quad's bottom-left pixel.
    let ox = s.set_f(std::array::from_fn(|j| ((g.px + j as i32) & 1) as f32));
    let oy = s.splat(((g.py + quad_odd as i32) & 1) as f32);
    for u in units {
        let v = &g.var[u.at..u.at + u.n];
        let q = v[u.n - 1];
        let inv_q = one / q;
        let mut c = [zero; 3];
        for j in 0..u.n - 1 {
            c[j] = v[j] * inv_q;
        }
        let mut d = [[zero; 2]; 3];
        // Without mipmaps (and one filter) the derivatives are not used.
        if u.sampler.needs_lod() {
            let wf = if g.persp { g.inv_w } else { one };
            // The planes' values at this pixel, then at the quad's pixels.
            let gq = g.grad[u.at + u.n - 1];
            let (qx, qy) = (s.splat(gq[0]), s.splat(gq[1]));
            let q_bl = q * wf - qx * ox - qy * oy;
            let (r_bl, r_br, r_tl) = (one / q_bl, one / (q_bl + qx), one / (q_bl + qy));
            for j in 0..u.n - 1 {
                let ga = g.grad[u.at + j];
                let (ax, ay) = (s.splat(ga[0]), s.splat(ga[1]));
                let a_bl = v[j] * wf - ax * ox - ay * oy;
                let c_bl = a_bl * r_bl;
                d[j] = [(a_bl + ax) * r_br - c_bl, (a_bl + ay) * r_tl - c_bl];
            }
        }
        let rref = if u.n == 4 { c[2] } else { zero };
        tex[u.unit] = u.sampler.sample(s, g.mask, c, d, rref);
    }
    let prim: Rgba<S> = [g.color[0] * k, g.color[1] * k, g.color[2] * k, g.color[3] * k];
    let mut cp = prim;
    for u in units {
        cp = apply(s, u, &tex, cp, prim);
    }
    let k255 = s.splat(255.0);
    g.color = [cp[0] * k255, cp[1] * k255, cp[2] * k255, cp[3] * k255];
}

/// Clamps to [0, 1].
#[inline(always)]
fn sat<S: Simd>(s: S, x: S::F) -> S::F {
    s.max(s.min(x, s.splat(1.0)), s.splat(0.0))
}

/// One unit's environment: the previous colour `cp` to the unit's result
/// (table 3.22; the texel layout has the base format's missing components
/// filled, so only which of colour and alpha it has matters, and the
/// intensity format's alpha in BLEND and ADD).
#[inline(always)]
fn apply<S: Simd>(s: S, u: &UnitStage, tex: &[Rgba<S>; MAX_UNITS], cp: Rgba<S>, prim: Rgba<S>) -> Rgba<S> {
    let t = tex[u.unit];
    let base = u.sampler.base;
    let e = &u.env;
    let one = s.splat(1.0);
    let has_color = !matches!(base, BaseFormat::Alpha);
    let has_alpha = matches!(base, BaseFormat::Alpha | BaseFormat::LuminanceAlpha | BaseFormat::Intensity | BaseFormat::Rgba);
    let mut out = cp;
    match e.mode {
        EnvMode::Replace => {
            if has_color {
                out[..3].copy_from_slice(&t[..3]);
            }
            if has_alpha {
                out[3] = t[3];
            }
        }
        EnvMode::Modulate => {
            if has_color {
                for i in 0..3 {
                    out[i] = cp[i] * t[i];
                }
            }
            if has_alpha {
                out[3] = cp[3] * t[3];
            }
        }
        EnvMode::Decal => match base {
            BaseFormat::Rgb => out[..3].copy_from_slice(&t[..3]),
            BaseFormat::Rgba => {
                for i in 0..3 {
                    out[i] = cp[i] * (one - t[3]) + t[i] * t[3];
                }
            }
            // Undefined for the other formats: the fragment passes unchanged.
            _ => {}
        },
        EnvMode::Blend => {
            if has_color {
                for i in 0..3 {
                    out[i] = cp[i] * (one - t[i]) + s.splat(e.color[i]) * t[i];
                }
            }
            if base == BaseFormat::Intensity {
                out[3] = cp[3] * (one - t[3]) + s.splat(e.color[3]) * t[3];
            } else if has_alpha {
                out[3] = cp[3] * t[3];
            }
        }
        EnvMode::Add => {
            if has_color {
                for i in 0..3 {
                    out[i] = sat(s, cp[i] + t[i]);
                }
            }
            if base == BaseFormat::Intensity {
                out[3] = sat(s, cp[3] + t[3]);
            } else if has_alpha {
                out[3] = cp[3] * t[3];
            }
        }
        EnvMode::Combine => return combine(s, u, tex, cp, prim),
    }
    out
}

/// A combiner source's colour.
#[inline(always)]
fn source<S: Simd>(s: S, src: CombineSource, u: &UnitStage, tex: &[Rgba<S>; MAX_UNITS], cp: &Rgba<S>, prim: &Rgba<S>) -> Rgba<S> {
    match src {
        CombineSource::Texture => tex[u.unit],
        CombineSource::Constant => [s.splat(u.env.color[0]), s.splat(u.env.color[1]), s.splat(u.env.color[2]), s.splat(u.env.color[3])],
        CombineSource::Primary => *prim,
        CombineSource::Previous => *cp,
        CombineSource::Unit0 => tex[0],
        CombineSource::Unit1 => tex[1],
        CombineSource::Unit2 => tex[2],
        CombineSource::Unit3 => tex[3],
    }
}

/// RGB argument `i` of a combiner.
#[inline(always)]
fn arg_rgb<S: Simd>(s: S, i: usize, u: &UnitStage, tex: &[Rgba<S>; MAX_UNITS], cp: &Rgba<S>, prim: &Rgba<S>) -> [S::F; 3] {
    let v = source(s, u.env.source_rgb[i], u, tex, cp, prim);
    let one = s.splat(1.0);
    match u.env.operand_rgb[i] {
        CombineOperand::SrcColor => [v[0], v[1], v[2]],
        CombineOperand::OneMinusSrcColor => [one - v[0], one - v[1], one - v[2]],
        CombineOperand::SrcAlpha => [v[3]; 3],
        CombineOperand::OneMinusSrcAlpha => [one - v[3]; 3],
    }
}

/// Alpha argument `i` of a combiner.
#[inline(always)]
fn arg_a<S: Simd>(s: S, i: usize, u: &UnitStage, tex: &[Rgba<S>; MAX_UNITS], cp: &Rgba<S>, prim: &Rgba<S>) -> S::F {
    let v = source(s, u.env.source_alpha[i], u, tex, cp, prim);
    match u.env.operand_alpha[i] {
        CombineOperand::OneMinusSrcAlpha | CombineOperand::OneMinusSrcColor => s.splat(1.0) - v[3],
        _ => v[3],
    }
}

/// GL_COMBINE (tables 3.20 and 3.21; ARB_texture_env_combine, _dot3, _crossbar).
#[inline(always)]
fn combine<S: Simd>(s: S, u: &UnitStage, tex: &[Rgba<S>; MAX_UNITS], cp: Rgba<S>, prim: Rgba<S>) -> Rgba<S> {
    let e = &u.env;
    let one = s.splat(1.0);
    let half = s.splat(0.5);
    let a0 = arg_rgb(s, 0, u, tex, &cp, &prim);
    let mut c = a0;
    match e.combine_rgb {
        CombineFunc::Replace => {}
        CombineFunc::Modulate => {
            let a1 = arg_rgb(s, 1, u, tex, &cp, &prim);
            for k in 0..3 {
                c[k] = a0[k] * a1[k];
            }
        }
        CombineFunc::Add => {
            let a1 = arg_rgb(s, 1, u, tex, &cp, &prim);
            for k in 0..3 {
                c[k] = a0[k] + a1[k];
            }
        }
        CombineFunc::AddSigned => {
            let a1 = arg_rgb(s, 1, u, tex, &cp, &prim);
            for k in 0..3 {
                c[k] = a0[k] + a1[k] - half;
            }
        }
        CombineFunc::Interpolate => {
            let a1 = arg_rgb(s, 1, u, tex, &cp, &prim);
            let a2 = arg_rgb(s, 2, u, tex, &cp, &prim);
            for k in 0..3 {
                c[k] = a0[k] * a2[k] + a1[k] * (one - a2[k]);
            }
        }
        CombineFunc::Subtract => {
            let a1 = arg_rgb(s, 1, u, tex, &cp, &prim);
            for k in 0..3 {
                c[k] = a0[k] - a1[k];
            }
        }
        CombineFunc::Dot3Rgb | CombineFunc::Dot3Rgba => {
            let a1 = arg_rgb(s, 1, u, tex, &cp, &prim);
            let d = s.splat(4.0) * ((a0[0] - half) * (a1[0] - half) + (a0[1] - half) * (a1[1] - half) + (a0[2] - half) * (a1[2] - half));
            c = [d; 3];
        }
    }
    let a = if e.combine_rgb == CombineFunc::Dot3Rgba {
        // DOT3_RGBA puts the dot product in alpha too; COMBINE_ALPHA is ignored.
        c[0]
    } else {
        let a0 = arg_a(s, 0, u, tex, &cp, &prim);
        match e.combine_alpha {
            CombineFunc::Replace | CombineFunc::Dot3Rgb | CombineFunc::Dot3Rgba => a0,
            CombineFunc::Modulate => a0 * arg_a(s, 1, u, tex, &cp, &prim),
            CombineFunc::Add => a0 + arg_a(s, 1, u, tex, &cp, &prim),
            CombineFunc::AddSigned => a0 + arg_a(s, 1, u, tex, &cp, &prim) - half,
            CombineFunc::Interpolate => {
                let a2 = arg_a(s, 2, u, tex, &cp, &prim);
                a0 * a2 + arg_a(s, 1, u, tex, &cp, &prim) * (one - a2)
            }
            CombineFunc::Subtract => a0 - arg_a(s, 1, u, tex, &cp, &prim),
        }
    };
    let (rs, as_) = (s.splat(e.rgb_scale), s.splat(if e.combine_rgb == CombineFunc::Dot3Rgba { e.rgb_scale } else { e.alpha_scale }));
    [sat(s, c[0] * rs), sat(s, c[1] * rs), sat(s, c[2] * rs), sat(s, a * as_)]
}
