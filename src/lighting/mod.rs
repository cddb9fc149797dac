//! Lighting state commands (OpenGL 1.5 §2.14): glLight, glLightModel,
//! glMaterial, glColorMaterial and their queries. The equation itself and the
//! constants derived from this state once per change are in [`eval`].
//!
//! Every setter takes raw enums and float parameters (the C layer converts
//! integer forms first, colours mapped to [-1, 1] as §2.14.1 says), records
//! itself into a display list being compiled, validates (so a list raises
//! its errors when it executes, as Mesa's do), then sets the state through
//! [`Context::set`], which marks GL_LIGHTING_BIT's group dirty.

pub mod eval;
pub mod fog;

use crate::context::Context;
use crate::dlist::Cmd;
use crate::enums::*;
use crate::error::GlError;
use crate::state::{Dirty, Material, MAX_LIGHTS};
use crate::types::*;

/// How many values a glLight parameter has; `None` for an unknown name.
pub fn light_param_count(pname: u32) -> Option<usize> {
    match pname {
        GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_POSITION => Some(4),
        GL_SPOT_DIRECTION => Some(3),
        GL_SPOT_EXPONENT | GL_SPOT_CUTOFF | GL_CONSTANT_ATTENUATION | GL_LINEAR_ATTENUATION | GL_QUADRATIC_ATTENUATION => Some(1),
        _ => None,
    }
}

/// How many values a glMaterial parameter has; `None` for an unknown name.
pub fn material_param_count(pname: u32) -> Option<usize> {
    match pname {
        GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_EMISSION | GL_AMBIENT_AND_DIFFUSE => Some(4),
        GL_COLOR_INDEXES => Some(3),
        GL_SHININESS => Some(1),
        _ => None,
    }
}

/// How many values a glLightModel parameter has; `None` for an unknown name.
pub fn light_model_param_count(pname: u32) -> Option<usize> {
    match pname {
        GL_LIGHT_MODEL_AMBIENT => Some(4),
        GL_LIGHT_MODEL_LOCAL_VIEWER | GL_LIGHT_MODEL_TWO_SIDE | GL_LIGHT_MODEL_COLOR_CONTROL | GL_LIGHT_MODEL_SPECULAR_VECTOR_SWGL => Some(1),
        _ => None,
    }
}

/// Whether a parameter of glLight, glMaterial, glLightModel or glFog is a
/// colour (its integer form maps to [-1, 1]).
pub fn is_color_param(pname: u32) -> bool {
    matches!(pname, GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_EMISSION | GL_AMBIENT_AND_DIFFUSE | GL_LIGHT_MODEL_AMBIENT | GL_FOG_COLOR)
}

/// Widens up to four parameters into an array (missing ones are 0).
pub(crate) fn four(v: &[f32]) -> [f32; 4] {
    let mut a = [0.0; 4];
    for (d, s) in a.iter_mut().zip(v) {
        *d = *s;
    }
    a
}

/// The parameters of a glLight, glLightModel, glMaterial or glFog call as
/// a display list keeps them: the values and how many were given (so a
/// scalar call with a vector parameter is rejected when the list runs, as
/// it would be at once).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    v: [f32; 4],
    n: u8,
}

impl Params {
    /// Up to four values.
    pub fn new(v: &[f32]) -> Params {
        Params { v: four(v), n: v.len().min(4) as u8 }
    }
    /// The values as given.
    pub fn get(&self) -> &[f32] {
        &self.v[..self.n as usize]
    }
}

/// The faces (front = 0, back = 1) a face enum names.
fn faces(face: Face) -> &'static [usize] {
    match face {
        Face::Front => &[0],
        Face::Back => &[1],
        Face::FrontAndBack => &[0, 1],
    }
}

impl Context {
    /// glLight{f,i}[v] with float parameters: `v` holds the values of
    /// `pname` (4 for colours and the position, 3 for the spot direction, 1
    /// otherwise). The position is transformed by the current modelview
    /// matrix, the spot direction by its upper 3x3.
    pub fn light_fv(&mut self, light: u32, pname: u32, v: &[f32]) {
        let p = four(v);
        if self.save(|| Cmd::Light(light, pname, Params::new(v))) || !self.outside() {
            return;
        }
        let i = light.wrapping_sub(GL_LIGHT0) as usize;
        if i >= MAX_LIGHTS {
            return self.gl_error(GlError::InvalidEnum, "not a light (GL_LIGHT0..GL_LIGHT7)");
        }
        let Some(n) = light_param_count(pname) else {
            return self.gl_error(GlError::InvalidEnum, "not a light parameter");
        };
        if v.len() < n {
            return self.gl_error(GlError::InvalidEnum, "a vector parameter given to the scalar form");
        }
        let bad_value = match pname {
            GL_SPOT_EXPONENT => !(0.0..=128.0).contains(&p[0]),
            GL_SPOT_CUTOFF => !((0.0..=90.0).contains(&p[0]) || p[0] == 180.0),
            GL_CONSTANT_ATTENUATION | GL_LINEAR_ATTENUATION | GL_QUADRATIC_ATTENUATION => !(p[0] >= 0.0),
            _ => false,
        };
        if bad_value {
            return self.gl_error(GlError::InvalidValue, "light parameter out of range");
        }
        let mv = *self.st.matrices.modelview.top();
        let d = Dirty::LIGHTING;
        match pname {
            GL_AMBIENT => self.set(d, |g| &mut g.lighting.lights[i].ambient, p),
            GL_DIFFUSE => self.set(d, |g| &mut g.lighting.lights[i].diffuse, p),
            GL_SPECULAR => self.set(d, |g| &mut g.lighting.lights[i].specular, p),
            GL_POSITION => {
                let e = (mv * glam::Vec4::from_array(p)).to_array();
                self.set(d, |g| &mut g.lighting.lights[i].position, e)
            }
            GL_SPOT_DIRECTION => {
                let e = glam::Mat3::from_mat4(mv) * glam::Vec3::new(p[0], p[1], p[2]);
                self.set(d, |g| &mut g.lighting.lights[i].spot_direction, e.to_array())
            }
            GL_SPOT_EXPONENT => self.set(d, |g| &mut g.lighting.lights[i].spot_exponent, p[0]),
            GL_SPOT_CUTOFF => self.set(d, |g| &mut g.lighting.lights[i].spot_cutoff, p[0]),
            GL_CONSTANT_ATTENUATION => self.set(d, |g| &mut g.lighting.lights[i].attenuation[0], p[0]),
            GL_LINEAR_ATTENUATION => self.set(d, |g| &mut g.lighting.lights[i].attenuation[1], p[0]),
            _ => self.set(d, |g| &mut g.lighting.lights[i].attenuation[2], p[0]),
        }
    }

    /// glGetLightfv: the values of `pname` (eye coordinates for the position
    /// and spot direction), or `None` with the error recorded.
    pub fn get_light(&mut self, light: u32, pname: u32) -> Option<Vec<f32>> {
        if !self.outside() {
            return None;
        }
        let i = light.wrapping_sub(GL_LIGHT0) as usize;
        if i >= MAX_LIGHTS {
            self.gl_error(GlError::InvalidEnum, "not a light (GL_LIGHT0..GL_LIGHT7)");
            return None;
        }
        let l = &self.st.lighting.lights[i];
        Some(match pname {
            GL_AMBIENT => l.ambient.to_vec(),
            GL_DIFFUSE => l.diffuse.to_vec(),
            GL_SPECULAR => l.specular.to_vec(),
            GL_POSITION => l.position.to_vec(),
            GL_SPOT_DIRECTION => l.spot_direction.to_vec(),
            GL_SPOT_EXPONENT => vec![l.spot_exponent],
            GL_SPOT_CUTOFF => vec![l.spot_cutoff],
            GL_CONSTANT_ATTENUATION => vec![l.attenuation[0]],
            GL_LINEAR_ATTENUATION => vec![l.attenuation[1]],
            GL_QUADRATIC_ATTENUATION => vec![l.attenuation[2]],
            _ => {
                self.gl_error(GlError::InvalidEnum, "not a light parameter");
                return None;
            }
        })
    }

    /// glLightModel{f,i}[v] with float parameters.
    pub fn light_model_fv(&mut self, pname: u32, v: &[f32]) {
        let p = four(v);
        if self.save(|| Cmd::LightModel(pname, Params::new(v))) || !self.outside() {
            return;
        }
        let Some(n) = light_model_param_count(pname) else {
            return self.gl_error(GlError::InvalidEnum, "not a light model parameter");
        };
        if v.len() < n {
            return self.gl_error(GlError::InvalidEnum, "a vector parameter given to the scalar form");
        }
        let d = Dirty::LIGHTING;
        match pname {
            GL_LIGHT_MODEL_AMBIENT => self.set(d, |g| &mut g.lighting.model_ambient, p),
            GL_LIGHT_MODEL_LOCAL_VIEWER => self.set(d, |g| &mut g.lighting.local_viewer, p[0] != 0.0),
            GL_LIGHT_MODEL_TWO_SIDE => self.set(d, |g| &mut g.lighting.two_side, p[0] != 0.0),
            GL_LIGHT_MODEL_COLOR_CONTROL => match p[0] as u32 {
                GL_SINGLE_COLOR if p[0] == GL_SINGLE_COLOR as f32 => self.set(d, |g| &mut g.lighting.separate_specular, false),
                GL_SEPARATE_SPECULAR_COLOR if p[0] == GL_SEPARATE_SPECULAR_COLOR as f32 => self.set(d, |g| &mut g.lighting.separate_specular, true),
                _ => self.gl_error(GlError::InvalidEnum, "GL_LIGHT_MODEL_COLOR_CONTROL takes GL_SINGLE_COLOR or GL_SEPARATE_SPECULAR_COLOR"),
            },
            _ => match SpecularVector::try_from(p[0] as u32) {
                Ok(s) if p[0] == s.to_gl() as f32 => self.set(d, |g| &mut g.lighting.specular_vector, s),
                _ => self.gl_error(GlError::InvalidEnum, "GL_LIGHT_MODEL_SPECULAR_VECTOR_SWGL takes GL_HALF_VECTOR_SWGL or GL_REFLECTION_VECTOR_SWGL"),
            },
        }
    }

    /// glMaterial{f,i}[v] with float parameters; allowed between glBegin
    /// and glEnd, where it applies to the vertices that follow.
    pub fn material_fv(&mut self, face: u32, pname: u32, v: &[f32]) {
        let p = four(v);
        if self.save(|| Cmd::Material(face, pname, Params::new(v))) {
            return;
        }
        let Ok(face) = Face::try_from(face) else {
            return self.gl_error(GlError::InvalidEnum, "not a face (GL_FRONT, GL_BACK, GL_FRONT_AND_BACK)");
        };
        let Some(n) = material_param_count(pname) else {
            return self.gl_error(GlError::InvalidEnum, "not a material parameter");
        };
        if v.len() < n {
            return self.gl_error(GlError::InvalidEnum, "a vector parameter given to the scalar form");
        }
        if pname == GL_SHININESS && !(0.0..=128.0).contains(&p[0]) {
            return self.gl_error(GlError::InvalidValue, "GL_SHININESS outside [0, 128]");
        }
        let mut next = self.st.lighting.materials.clone();
        for &f in faces(face) {
            let m = &mut next[f];
            match pname {
                GL_AMBIENT => m.ambient = p,
                GL_DIFFUSE => m.diffuse = p,
                GL_SPECULAR => m.specular = p,
                GL_EMISSION => m.emission = p,
                GL_AMBIENT_AND_DIFFUSE => {
                    m.ambient = p;
                    m.diffuse = p;
                }
                GL_SHININESS => m.shininess = p[0],
                _ => m.indexes = [p[0], p[1], p[2]],
            }
        }
        // Parameters colour material tracks keep following the colour
        // (glMaterial does not change them, as in Mesa).
        if self.st.caps.has(crate::state::Cap::ColorMaterial) {
            track(&self.st.lighting, &mut next, self.st.current.color);
        }
        self.set_materials(next);
    }

    /// Makes `next` the materials; between glBegin and glEnd, the vertices
    /// that follow take them (the earlier ones keep theirs).
    fn set_materials(&mut self, next: [Material; 2]) {
        if next == self.st.lighting.materials {
            return;
        }
        if self.imm.is_some() {
            let old = self.st.lighting.materials.clone();
            self.batch.set_material(old, next.clone());
            // The batch holds the materials of its vertices; the derived
            // state is not recomputed inside glBegin/glEnd.
            self.st.lighting.materials = next;
        } else {
            self.set(Dirty::LIGHTING, |g| &mut g.lighting.materials, next);
        }
    }

    /// glGetMaterialfv for GL_FRONT or GL_BACK.
    pub fn get_material(&mut self, face: u32, pname: u32) -> Option<Vec<f32>> {
        if !self.outside() {
            return None;
        }
        let f = match face {
            GL_FRONT => 0,
            GL_BACK => 1,
            _ => {
                self.gl_error(GlError::InvalidEnum, "glGetMaterial takes GL_FRONT or GL_BACK");
                return None;
            }
        };
        let m = &self.st.lighting.materials[f];
        Some(match pname {
            GL_AMBIENT => m.ambient.to_vec(),
            GL_DIFFUSE => m.diffuse.to_vec(),
            GL_SPECULAR => m.specular.to_vec(),
            GL_EMISSION => m.emission.to_vec(),
            GL_SHININESS => vec![m.shininess],
            GL_COLOR_INDEXES => m.indexes.to_vec(),
            _ => {
                self.gl_error(GlError::InvalidEnum, "not a material parameter");
                return None;
            }
        })
    }

    /// glColorMaterial.
    pub fn color_material(&mut self, face: Face, mode: ColorMaterialMode) {
        if self.save(|| Cmd::ColorMaterial(face, mode)) || !self.outside() {
            return;
        }
        self.set(Dirty::LIGHTING, |g| &mut g.lighting.color_material_face, face);
        self.set(Dirty::LIGHTING, |g| &mut g.lighting.color_material_mode, mode);
        self.track_color();
    }

    /// With GL_COLOR_MATERIAL enabled, copies the current colour into the
    /// material parameters it tracks (§2.14.3: they follow the colour).
    pub(crate) fn track_color(&mut self) {
        if !self.st.caps.has(crate::state::Cap::ColorMaterial) {
            return;
        }
        let mut next = self.st.lighting.materials.clone();
        track(&self.st.lighting, &mut next, self.st.current.color);
        self.set_materials(next);
    }
}

/// Sets the parameters of `mats` that colour material tracks (by the
/// face and mode of `l`) to `c`.
fn track(l: &crate::state::Lighting, mats: &mut [Material; 2], c: [f32; 4]) {
    for &f in faces(l.color_material_face) {
        let m = &mut mats[f];
        match l.color_material_mode {
            ColorMaterialMode::Ambient => m.ambient = c,
            ColorMaterialMode::Diffuse => m.diffuse = c,
            ColorMaterialMode::Specular => m.specular = c,
            ColorMaterialMode::Emission => m.emission = c,
            ColorMaterialMode::AmbientAndDiffuse => {
                m.ambient = c;
                m.diffuse = c;
            }
        }
    }
}
