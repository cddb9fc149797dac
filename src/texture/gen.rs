//! Texture coordinates of the vertices (OpenGL 1.5 §2.11.4, §2.10.2):
//! per texturing unit, generation of the enabled coordinates (object and
//! eye linear, sphere, reflection and normal maps), then the unit's texture
//! matrix; the result goes to the unit's varyings — (s, q), (s, t, q) or
//! (s, t, r, q), as many as its target reads — for perspective-correct
//! interpolation and the projection by q per fragment.

use crate::types::TexGenMode;
use glam::{Mat4, Vec3, Vec4};

/// How one coordinate is generated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Gen {
    /// The plane applied to the object coordinates.
    Object([f32; 4]),
    /// The plane (already in eye space) applied to the eye coordinates.
    Eye([f32; 4]),
    /// GL_SPHERE_MAP.
    Sphere,
    /// GL_REFLECTION_MAP.
    Reflection,
    /// GL_NORMAL_MAP.
    Normal,
}

/// One texturing unit's coordinate stage.
#[derive(Clone, Debug, PartialEq)]
pub struct CoordStage {
    /// The unit.
    pub unit: usize,
    /// Generation of S, T, R, Q (`None`: the vertex's coordinate).
    pub gen: [Option<Gen>; 4],
    /// The texture matrix, `None` when it is the identity.
    pub matrix: Option<Mat4>,
    /// Where the coordinates go among the varyings, and how many.
    pub at: usize,
    /// 2 (s, q), 3 (s, t, q) or 4 (s, t, r, q).
    pub n: usize,
}

impl CoordStage {
    /// The stage of `unit` from its texgen state and texture matrix.
    pub fn new(unit: usize, u: &super::Unit, matrix: &Mat4, at: usize, n: usize) -> CoordStage {
        let gen = std::array::from_fn(|c| {
            (u.gen_enabled & (1 << c) != 0).then(|| {
                let g = &u.gen[c];
                match g.mode {
                    TexGenMode::ObjectLinear => Gen::Object(g.object_plane),
                    TexGenMode::EyeLinear => Gen::Eye(g.eye_plane),
                    TexGenMode::SphereMap => Gen::Sphere,
                    TexGenMode::ReflectionMap => Gen::Reflection,
                    TexGenMode::NormalMap => Gen::Normal,
                }
            })
        });
        let matrix = (*matrix != Mat4::IDENTITY).then_some(*matrix);
        CoordStage { unit, gen, matrix, at, n }
    }

    /// Whether generation needs eye coordinates.
    pub fn needs_eye(&self) -> bool {
        self.gen.iter().flatten().any(|g| !matches!(g, Gen::Object(_)))
    }

    /// Whether generation needs eye normals.
    pub fn needs_normal(&self) -> bool {
        self.gen.iter().flatten().any(|g| matches!(g, Gen::Sphere | Gen::Reflection | Gen::Normal))
    }

    /// The coordinates of a vertex with texture coordinates `tc`, object
    /// coordinates `obj`, eye coordinates `eye` and eye normal `n`, written
    /// to `out` (the unit's `n` varyings).
    #[inline]
    pub fn coords(&self, tc: [f32; 4], obj: [f32; 4], eye: Vec4, n: Vec3, out: &mut [f32]) {
        let mut t = tc;
        if self.gen.iter().any(Option::is_some) {
            let dot = |p: &[f32; 4], v: [f32; 4]| p[0] * v[0] + p[1] * v[1] + p[2] * v[2] + p[3] * v[3];
            // The reflection vector, shared by sphere and reflection maps.
            let refl = || {
                let u = Vec3::new(eye.x, eye.y, eye.z).normalize_or_zero();
                u - 2.0 * n * n.dot(u)
            };
            let mut r = None;
            for (c, g) in self.gen.iter().enumerate() {
                let Some(g) = g else { continue };
                t[c] = match g {
                    Gen::Object(p) => dot(p, obj),
                    Gen::Eye(p) => dot(p, eye.to_array()),
                    Gen::Sphere => {
                        let rv = *r.get_or_insert_with(refl);
                        let m = 2.0 * (rv.x * rv.x + rv.y * rv.y + (rv.z + 1.0) * (rv.z + 1.0)).sqrt();
                        let m = if m > 0.0 { 1.0 / m } else { 0.0 };
                        rv[c] * m + 0.5
                    }
                    Gen::Reflection => r.get_or_insert_with(refl)[c],
                    Gen::Normal => n[c],
                };
            }
        }
        let t = match &self.matrix {
            Some(m) => (*m * Vec4::from_array(t)).to_array(),
            None => t,
        };
        match self.n {
            2 => {
                out[0] = t[0];
                out[1] = t[3];
            }
            3 => {
                out[0] = t[0];
                out[1] = t[1];
                out[2] = t[3];
            }
            _ => out[..4].copy_from_slice(&t),
        }
    }
}
