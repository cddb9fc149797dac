//! The lighting equation of OpenGL 1.5 §2.14.1, with the constants derived
//! from the lighting state once per state change ([`LightSetup::new`]).
//!
//! For a vertex (or, with GL_PHONG_WIN, a fragment) with eye-space unit
//! normal n and eye position V, on the front (f = 0) or back (f = 1) face:
//!
//! ```text
//! c = e_cm + a_cm a_cs
//!   + Σ_i att_i spot_i [ a_cm a_cli + max(n·VP_i, 0) d_cm d_cli + f_i (n·ĥ_i)^s s_cm s_cli ]
//! ```
//!
//! with VP_i the unit vector from V to the light (the light's unit direction
//! for w = 0), ĥ_i the unit half vector VP_i + (0, 0, 1) (infinite viewer) or
//! VP_i + unit(−V) (local viewer), att_i = 1 / (k0 + k1 d + k2 d²) for
//! positional lights (1 for directional ones), spot_i = (−VP_i · ŝ_i)^e
//! inside the cone (0 outside, 1 for a cutoff of 180, for directional lights
//! too), and the alpha the material's diffuse alpha. As Mesa measures: the
//! specular term is 0 unless n·VP > 0 (0⁰ = 1), the spot direction is
//! normalized, and with GL_SEPARATE_SPECULAR_COLOR the specular sum is the
//! secondary colour (else it is added to the primary and the secondary is 0).
//!
//! What does not change per vertex is folded here: each light's unit
//! direction and half vector (directional lights, infinite viewer), the
//! cosine of its cutoff, whether it attenuates, and the products of
//! material and light colours of each face — unless colour material makes a
//! material colour follow the vertex colour, which [`LightSetup::eval`]
//! then multiplies in per vertex.

use crate::state::{Lighting, Material, MAX_LIGHTS};
use crate::types::*;
use crate::raster::simd::{Scalar, Simd};
use glam::Vec3;

/// One enabled light, prepared.
#[derive(Clone, Debug, PartialEq)]
struct Prepared {
    /// Eye position (positional), or unit direction to the light.
    pos: Vec3,
    positional: bool,
    /// Unit half vector of a directional light and an infinite viewer.
    half: Vec3,
    /// Unit spot direction, cosine of the cutoff and exponent; `None` for 180.
    spot: Option<(Vec3, f32, f32)>,
    /// Attenuation coefficients, `None` for (1, 0, 0) or a directional light.
    atten: Option<[f32; 3]>,
    /// Light colours (RGB): ambient, diffuse, specular.
    colors: [Vec3; 3],
}

/// The constants of one face.
#[derive(Clone, Debug, PartialEq)]
struct FaceConsts {
    /// e_cm + a_cm a_cs.
    scene: Vec3,
    /// The diffuse alpha (clamped).
    alpha: f32,
    shininess: f32,
    /// Per enabled light: a_cm a_cl, d_cm d_cl, s_cm s_cl.
    products: [[Vec3; 3]; MAX_LIGHTS],
    /// The material (for colour material).
    material: Material,
}

/// The lighting state ready for evaluation.
#[derive(Clone, Debug, PartialEq)]
pub struct LightSetup {
    lights: Vec<Prepared>,
    faces: [FaceConsts; 2],
    model_ambient: Vec3,
    local_viewer: bool,
    /// Two-sided lighting: back faces use the back material and −n.
    pub two_side: bool,
    /// GL_SEPARATE_SPECULAR_COLOR.
    pub separate: bool,
    /// The reflection-vector (Phong) specular form, per fragment only.
    reflection: bool,
    /// Colour material: faces it applies to (bit 0 front, bit 1 back) and the parameter.
    color_material: Option<(u8, ColorMaterialMode)>,
}

fn rgb(c: [f32; 4]) -> Vec3 {
    Vec3::new(c[0], c[1], c[2])
}

impl FaceConsts {
    fn new(m: &Material, lights: &[Prepared], model_ambient: Vec3) -> FaceConsts {
        let mut products = [[Vec3::ZERO; 3]; MAX_LIGHTS];
        let (a, d, s) = (rgb(m.ambient), rgb(m.diffuse), rgb(m.specular));
        for (p, l) in products.iter_mut().zip(lights) {
            *p = [a * l.colors[0], d * l.colors[1], s * l.colors[2]];
        }
        FaceConsts { scene: rgb(m.emission) + a * model_ambient, alpha: m.diffuse[3].clamp(0.0, 1.0), shininess: m.shininess, products, material: m.clone() }
    }
}

/// `x^e` for the specular and spot terms (0⁰ = 1), for x in [0, 1] and e
/// in [0, 128]: 2^(e log2 x) from short polynomials, within about 2e-5
/// relative of `powf` (far below what 8-bit colour shows), on 8 lanes.
#[inline(always)]
pub fn power8<S: Simd>(s: S, x: S::F, e: f32) -> S::F {
    let (zero, one) = (s.splat(0.0), s.splat(1.0));
    if e == 0.0 {
        return one;
    }
    let pos = s.lt(zero, x);
    let r = exp2(s, log2(s, s.select_f(pos, x, one)) * s.splat(e));
    s.select_f(pos, r, zero)
}

/// One lane of [`power8`].
pub fn power(x: f32, e: f32) -> f32 {
    let s = Scalar;
    s.to_f(power8(s, s.splat(x), e))[0]
}

/// log2 of positive, finite, normal lanes (the lighting terms' range).
#[inline(always)]
pub(crate) fn log2<S: Simd>(s: S, x: S::F) -> S::F {
    let bits = s.bits(x);
    // x = m 2^k with m in [√½, √2).
    let k = s.cvt_i(s.add_i(s.shr(bits, 23) & s.splat_i(0xff), s.splat_i((-127i32) as u32)));
    let m = s.from_bits((bits & s.splat_i(0x007f_ffff)) | s.splat_i(0x3f80_0000));
    let big = s.lt(s.splat(std::f32::consts::SQRT_2), m);
    let m = s.select_f(big, m * s.splat(0.5), m);
    let k = k + s.select_f(big, s.splat(1.0), s.splat(0.0));
    // ln m = 2 atanh(t), t = (m − 1)/(m + 1), |t| < 0.172.
    let one = s.splat(1.0);
    let t = (m - one) / (m + one);
    let t2 = t * t;
    let c = |v: f32| s.splat(v);
    let ln = c(2.0) * t * (one + t2 * (c(1.0 / 3.0) + t2 * (c(1.0 / 5.0) + t2 * (c(1.0 / 7.0) + t2 * c(1.0 / 9.0)))));
    k + ln * c(std::f32::consts::LOG2_E)
}

/// 2^y per lane; 0 below 2^-126 (the terms only shrink).
#[inline(always)]
fn exp2<S: Simd>(s: S, y: S::F) -> S::F {
    let c = |v: f32| s.splat(v);
    let under = s.lt(y, c(-126.0));
    let y = s.max(s.min(y, c(127.0)), c(-126.0));
    // n = round(y): adding 1.5·2^23 leaves it in the low mantissa bits.
    const MAGIC: f32 = 12582912.0;
    let t = y + c(MAGIC);
    let n = s.add_i(s.bits(t), s.splat_i(MAGIC.to_bits().wrapping_neg()));
    let f = (y - (t - c(MAGIC))) * c(std::f32::consts::LN_2); // |f| <= ln2 / 2
    // e^f, degree 6 (error < 2e-8 on the interval).
    let one = c(1.0);
    let p = one + f * (one + f * (c(0.5) + f * (c(1.0 / 6.0) + f * (c(1.0 / 24.0) + f * (c(1.0 / 120.0) + f * c(1.0 / 720.0))))));
    let scale = s.from_bits(s.shl(s.add_i(n, s.splat_i(127)), 23));
    s.select_f(under, c(0.0), p * scale)
}

impl LightSetup {
    /// Prepares the lighting state `l` with the lights `enabled` (bit i: GL_LIGHTi).
    pub fn new(l: &Lighting, enabled: u8, color_material: bool) -> LightSetup {
        let mut lights = Vec::new();
        for (i, li) in l.lights.iter().enumerate() {
            if enabled & (1 << i) == 0 {
                continue;
            }
            let p = li.position;
            let positional = p[3] != 0.0;
            let pos = if positional { Vec3::new(p[0], p[1], p[2]) / p[3] } else { Vec3::new(p[0], p[1], p[2]).normalize_or_zero() };
            let half = (pos + Vec3::Z).normalize_or_zero();
            let spot = (li.spot_cutoff != 180.0).then(|| {
                let d = Vec3::from_array(li.spot_direction).normalize_or_zero();
                (d, li.spot_cutoff.to_radians().cos(), li.spot_exponent)
            });
            let atten = (positional && li.attenuation != [1.0, 0.0, 0.0]).then_some(li.attenuation);
            lights.push(Prepared { pos, positional, half, spot, atten, colors: [rgb(li.ambient), rgb(li.diffuse), rgb(li.specular)] });
        }
        let model_ambient = rgb(l.model_ambient);
        let faces = [FaceConsts::new(&l.materials[0], &lights, model_ambient), FaceConsts::new(&l.materials[1], &lights, model_ambient)];
        let cm_faces = match l.color_material_face {
            Face::Front => 1,
            Face::Back => 2,
            Face::FrontAndBack => 3,
        };
        LightSetup {
            lights,
            faces,
            model_ambient,
            local_viewer: l.local_viewer,
            two_side: l.two_side,
            separate: l.separate_specular,
            reflection: l.specular_vector == SpecularVector::Reflection,
            color_material: color_material.then_some((cm_faces, l.color_material_mode)),
        }
    }

    /// The same setup with other materials (glMaterial between glBegin and glEnd).
    pub fn with_materials(&self, m: &[Material; 2]) -> LightSetup {
        let mut s = self.clone();
        for f in 0..2 {
            s.faces[f] = FaceConsts::new(&m[f], &self.lights, self.model_ambient);
        }
        s
    }

    /// Whether the vertex colour feeds the lighting of face `f`.
    #[inline]
    pub fn tracks(&self, f: usize) -> bool {
        matches!(self.color_material, Some((faces, _)) if faces & (1 << f) != 0)
    }

    /// Whether colour material is on for any face.
    #[inline]
    pub fn uses_color(&self) -> bool {
        self.color_material.is_some()
    }

    /// Whether any vertex needs its eye position (positional lights, local viewer).
    pub fn needs_position(&self) -> bool {
        self.local_viewer || self.lights.iter().any(|l| l.positional)
    }

    /// The primary colour (RGBA, unclamped) and the secondary colour (RGB)
    /// of face `f` (0 front, 1 back) at a vertex with eye-space normal `n`
    /// (unit for the equation; negated by the caller for the back face) and
    /// eye position `eye`, whose colour `color` the tracked material
    /// parameter takes under colour material. (One lane of [`Self::eval8`].)
    pub fn eval(&self, f: usize, n: Vec3, eye: Vec3, color: [f32; 4]) -> ([f32; 4], [f32; 3]) {
        let s = Scalar;
        let lanes = |v: [f32; 3]| v.map(|x| s.splat(x));
        let (c, sc) = self.eval8(s, f, &lanes(n.to_array()), &lanes(eye.to_array()), &color.map(|x| s.splat(x)));
        (c.map(|l| s.to_f(l)[0]), sc.map(|l| s.to_f(l)[0]))
    }

    /// [`Self::eval`] for 8 vertices (or fragments) at once, in
    /// structure-of-arrays form on the SIMD level `s`: `n[k]` holds
    /// component k of the 8 normals. Every level gives the same bits.
    #[inline(always)]
    pub fn eval8<S: Simd>(&self, s: S, f: usize, n: &[S::F; 3], eye: &[S::F; 3], color: &[S::F; 4]) -> ([S::F; 4], [S::F; 3]) {
        let fc = &self.faces[f];
        let tracked = match self.color_material {
            Some((faces, mode)) if faces & (1 << f) != 0 => Some(mode),
            _ => None,
        };
        let (zero, one) = (s.splat(0.0), s.splat(1.0));
        // The scene colour and alpha (per lane under colour material).
        let mut sum: [S::F; 3] = [s.splat(fc.scene[0]), s.splat(fc.scene[1]), s.splat(fc.scene[2])];
        let mut alpha = s.splat(fc.alpha);
        // Which of ambient, diffuse, specular follow the vertex colour.
        let mut track = [false; 3];
        if let Some(mode) = tracked {
            use ColorMaterialMode as M;
            let m = &fc.material;
            let (amb, emi) = (rgb(m.ambient), rgb(m.emission));
            track = [matches!(mode, M::Ambient | M::AmbientAndDiffuse), matches!(mode, M::Diffuse | M::AmbientAndDiffuse), mode == M::Specular];
            let te = mode == M::Emission;
            for k in 0..3 {
                let a = if track[0] { color[k] } else { s.splat(amb[k]) };
                let e = if te { color[k] } else { s.splat(emi[k]) };
                sum[k] = e + a * s.splat(self.model_ambient[k]);
            }
            if track[1] {
                alpha = s.max(s.min(color[3], one), zero);
            }
        }
        // (Free functions, not closures: a closure would not inherit the
        // SIMD level's target features and its intrinsics would become calls.)
        let dot = dot3::<S>;
        // The unit vector to the eye.
        let view: [S::F; 3] = if self.local_viewer {
            let r = zero - inv_len3(s, eye);
            [eye[0] * r, eye[1] * r, eye[2] * r]
        } else {
            [zero, zero, one]
        };
        let mut spec = [zero; 3];
        let shin = fc.shininess;
        for (i, l) in self.lights.iter().enumerate() {
            // Unit vector to the light and attenuation (with the spot factor).
            let (vp, mut att) = if l.positional {
                let d = [s.splat(l.pos.x) - eye[0], s.splat(l.pos.y) - eye[1], s.splat(l.pos.z) - eye[2]];
                let dist2 = dot(&d, &d);
                let dist = s.sqrt(dist2);
                let r = s.select_f(s.lt(zero, dist), one / dist, zero);
                let att = match l.atten {
                    Some(k) => one / (s.splat(k[0]) + s.splat(k[1]) * dist + s.splat(k[2]) * dist2),
                    None => one,
                };
                ([d[0] * r, d[1] * r, d[2] * r], att)
            } else {
                ([s.splat(l.pos.x), s.splat(l.pos.y), s.splat(l.pos.z)], one)
            };
            if let Some((sd, cos_cut, e)) = l.spot {
                let sdot = zero - dot(&vp, &[s.splat(sd.x), s.splat(sd.y), s.splat(sd.z)]);
                let inside = s.le(s.splat(cos_cut), sdot);
                if !s.any(inside) {
                    continue;
                }
                att = s.select_f(inside, att * power8(s, sdot, e), zero);
            }
            let ndotl = dot(n, &vp);
            let lit = s.lt(zero, ndotl);
            let dif = s.select_f(lit, ndotl, zero);
            let x = if self.reflection {
                // r = 2 (n·VP) n − VP against the unit vector to the eye.
                let t = ndotl + ndotl;
                let r = [n[0] * t - vp[0], n[1] * t - vp[1], n[2] * t - vp[2]];
                dot(&r, &view)
            } else if !l.positional && !self.local_viewer {
                dot(n, &[s.splat(l.half.x), s.splat(l.half.y), s.splat(l.half.z)])
            } else {
                let h = [vp[0] + view[0], vp[1] + view[1], vp[2] + view[2]];
                dot(n, &h) * inv_len3(s, &h)
            };
            let sf = s.select_f(lit, power8(s, x, shin), zero) * att;
            let p = &fc.products[i];
            for c in 0..3 {
                let mut pk = [s.splat(p[0][c]), s.splat(p[1][c]), s.splat(p[2][c])];
                for k in 0..3 {
                    if track[k] {
                        pk[k] = color[c] * s.splat(l.colors[k][c]);
                    }
                }
                let [p0, p1, p2] = pk;
                sum[c] = sum[c] + (p0 + p1 * dif) * att;
                spec[c] = spec[c] + p2 * sf;
            }
        }
        if self.separate {
            ([sum[0], sum[1], sum[2], alpha], spec)
        } else {
            ([sum[0] + spec[0], sum[1] + spec[1], sum[2] + spec[2], alpha], [zero; 3])
        }
    }
}

/// The dot products of 8 pairs of 3-vectors.
#[inline(always)]
fn dot3<S: Simd>(a: &[S::F; 3], b: &[S::F; 3]) -> S::F {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// 1/|v| of 8 vectors (0 for a zero vector).
#[inline(always)]
fn inv_len3<S: Simd>(s: S, v: &[S::F; 3]) -> S::F {
    let (zero, one) = (s.splat(0.0), s.splat(1.0));
    let len = s.sqrt(dot3::<S>(v, v));
    s.select_f(s.lt(zero, len), one / len, zero)
}

/// Lanes of [`LightSetup::eval8`].
pub const LANES: usize = 8;
/// One value per lane.
pub type L = [f32; LANES];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::State;

    #[test]
    fn fast_power_matches_powf() {
        let mut worst = 0.0f32;
        for i in 1..=2000 {
            let x = i as f32 / 2000.0;
            for e in [0.5f32, 2.0, 3.7, 10.0, 30.0, 64.0, 128.0] {
                let (a, b) = (power(x, e), x.powf(e));
                if b > 1e-30 {
                    worst = worst.max((a - b).abs() / b);
                }
            }
        }
        assert!(worst < 2e-5, "relative error {worst}");
        assert_eq!(power(0.0, 0.0), 1.0);
        assert_eq!(power(0.0, 5.0), 0.0);
        assert_eq!(power(1.0, 128.0), 1.0);
    }

    fn close(a: &[f32], b: &[f32]) -> bool {
        a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-5)
    }

    /// LIGHT0 defaults (white, directional along +z), the default material:
    /// a normal facing the light gets 0.2·0.2 (scene) + 0.8 (diffuse).
    #[test]
    fn default_light_and_material() {
        let st = State::new(1, 1);
        let s = LightSetup::new(&st.lighting, 1, false);
        let (c, sec) = s.eval(0, Vec3::Z, Vec3::new(0.0, 0.0, -5.0), [1.0; 4]);
        assert!(close(&c, &[0.04 + 0.8, 0.04 + 0.8, 0.04 + 0.8, 1.0]), "{c:?}");
        assert_eq!(sec, [0.0; 3]);
        // Facing away: only the scene ambient (no light ambient, no specular).
        let (c, _) = s.eval(0, -Vec3::Z, Vec3::ZERO, [1.0; 4]);
        assert!(close(&c, &[0.04, 0.04, 0.04, 1.0]), "{c:?}");
    }

    /// A positional light with attenuation and a spot, by hand.
    #[test]
    fn positional_spot_attenuated() {
        let mut st = State::new(1, 1);
        let l = &mut st.g.lighting;
        l.model_ambient = [0.0, 0.0, 0.0, 1.0];
        l.lights[0].position = [0.0, 0.0, 2.0, 1.0];
        l.lights[0].attenuation = [1.0, 0.5, 0.25];
        l.lights[0].spot_cutoff = 45.0;
        l.lights[0].spot_exponent = 2.0;
        l.lights[0].spot_direction = [0.0, 0.0, -1.0];
        l.lights[0].specular = [0.0; 4];
        l.materials[0].diffuse = [1.0, 0.5, 0.25, 0.5];
        let s = LightSetup::new(&st.lighting, 1, false);
        // Vertex at (1, 0, 0), normal +z: d = √5, VP = (−1, 0, 2)/√5.
        let d = 5f32.sqrt();
        let ndotl = 2.0 / d;
        let spot = (2.0 / d).powf(2.0); // −VP·(0,0,−1) = 2/√5 ≥ cos 45°
        let att = 1.0 / (1.0 + 0.5 * d + 0.25 * 5.0);
        let k = att * spot * ndotl;
        let (c, _) = s.eval(0, Vec3::Z, Vec3::new(1.0, 0.0, 0.0), [1.0; 4]);
        assert!(close(&c, &[k, 0.5 * k, 0.25 * k, 0.5]), "{c:?} vs {k}");
        // Outside the cone (−VP·s = 0.447 < cos 45°): nothing.
        let (c, _) = s.eval(0, Vec3::Z, Vec3::new(4.0, 0.0, 0.0), [1.0; 4]);
        assert!(close(&c, &[0.0, 0.0, 0.0, 0.5]), "{c:?}");
    }

    /// Specular with the half vector, shininess, separate specular colour.
    #[test]
    fn specular_half_vector_and_separate() {
        let mut st = State::new(1, 1);
        let l = &mut st.g.lighting;
        l.model_ambient = [0.0, 0.0, 0.0, 1.0];
        let a = 0.6f32;
        l.lights[0].position = [a.sin(), 0.0, a.cos(), 0.0];
        l.materials[0].diffuse = [0.0, 0.0, 0.0, 1.0];
        l.materials[0].specular = [1.0, 1.0, 1.0, 1.0];
        l.materials[0].shininess = 10.0;
        l.separate_specular = true;
        let s = LightSetup::new(&st.lighting, 1, false);
        let (c, sec) = s.eval(0, Vec3::Z, Vec3::ZERO, [1.0; 4]);
        // h = unit(VP + z) makes angle a/2 with n.
        let want = (a / 2.0).cos().powf(10.0);
        assert!(close(&c, &[0.0, 0.0, 0.0, 1.0]), "{c:?}");
        assert!(close(&sec, &[want; 3]), "{sec:?} vs {want}");
        // Light behind the surface: no specular even though n·h > 0.
        st.g.lighting.lights[0].position = [0.99, 0.0, -0.1, 0.0];
        let s = LightSetup::new(&st.lighting, 1, false);
        let (_, sec) = s.eval(0, Vec3::Z, Vec3::ZERO, [1.0; 4]);
        assert_eq!(sec, [0.0; 3]);
    }

    /// Colour material AMBIENT_AND_DIFFUSE takes the vertex colour and its alpha.
    #[test]
    fn color_material_tracks_the_vertex_colour() {
        let mut st = State::new(1, 1);
        st.g.lighting.model_ambient = [0.0, 0.0, 0.0, 1.0];
        let s = LightSetup::new(&st.lighting, 1, true);
        let (c, _) = s.eval(0, Vec3::Z, Vec3::ZERO, [0.5, 0.25, 0.0, 0.3]);
        assert!(close(&c, &[0.5, 0.25, 0.0, 0.3]), "{c:?}");
        assert!(s.tracks(0) && s.tracks(1));
    }
}

#[cfg(test)]
mod speed {
    use super::*;
    use crate::raster::simd::{dispatch, Kernel, Level, Simd};
    use crate::state::State;

    struct K<'a>(&'a LightSetup, usize);
    impl Kernel for K<'_> {
        type Out = f32;
        #[inline(always)]
        fn run<S: Simd>(self, _s: S) -> f32 {
            let mut acc = 0.0;
            let mut n = [[0.0; LANES], [0.0; LANES], [1.0; LANES]];
            let eye = [_s.splat(0.1), _s.splat(0.2), _s.splat(-5.0)];
            let col = [_s.splat(1.0); 4];
            for i in 0..self.1 {
                n[0][i % 8] = (i % 13) as f32 * 0.05;
                let nn = [_s.set_f(n[0]), _s.set_f(n[1]), _s.set_f(n[2])];
                let (c, _) = self.0.eval8(_s, 0, &nn, &eye, &col);
                let c0 = _s.to_f(c[0]);
                acc += c0[3] + c0[5];
            }
            acc
        }
    }

    /// `cargo test --release --lib eval8_speed -- --ignored --nocapture`
    #[test]
    #[ignore]
    fn eval8_speed() {
        let mut st = State::new(1, 1);
        let l = &mut st.g.lighting;
        l.lights[0].position = [1.0, 2.0, 3.0, 1.0];
        l.lights[0].attenuation = [1.0, 0.1, 0.01];
        l.lights[0].spot_cutoff = 16.0;
        l.lights[0].spot_exponent = 40.0;
        l.lights[1].position = [0.0, 1.0, 1.0, 0.0];
        l.lights[1].diffuse = [0.5; 4];
        l.lights[1].specular = [0.5; 4];
        l.materials[0].specular = [1.0; 4];
        l.materials[0].shininess = 30.0;
        let s = LightSetup::new(&st.lighting, 3, false);
        for level in Level::available() {
            let t = std::time::Instant::now();
            let n = 100_000;
            let r = dispatch(level, K(&s, n));
            let ns = t.elapsed().as_nanos() as f64 / (n * LANES) as f64;
            println!("{level:?}: {ns:.2} ns per vertex ({r})");
        }
    }
}
