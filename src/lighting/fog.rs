//! glFog (OpenGL 1.5 §3.10, GL_NV_fog_distance). The fog coordinate is made
//! per vertex (`vertex::process`), the factor and the blend per fragment
//! (`raster::fragment`).

use crate::context::Context;
use crate::dlist::Cmd;
use crate::enums::*;
use crate::error::GlError;
use crate::state::Dirty;
use crate::types::*;

/// How many values a glFog parameter has; `None` for an unknown name.
pub fn fog_param_count(pname: u32) -> Option<usize> {
    match pname {
        GL_FOG_COLOR => Some(4),
        GL_FOG_MODE | GL_FOG_DENSITY | GL_FOG_START | GL_FOG_END | GL_FOG_INDEX | GL_FOG_COORDINATE_SOURCE | GL_FOG_DISTANCE_MODE_NV => Some(1),
        _ => None,
    }
}

impl Context {
    /// glFog{f,i}[v] with float parameters (enum values as floats).
    pub fn fog_fv(&mut self, pname: u32, v: &[f32]) {
        let p = super::four(v);
        if self.save(|| Cmd::Fog(pname, super::Params::new(v))) || !self.outside() {
            return;
        }
        let Some(n) = fog_param_count(pname) else {
            return self.gl_error(GlError::InvalidEnum, "not a fog parameter");
        };
        if v.len() < n {
            return self.gl_error(GlError::InvalidEnum, "a vector parameter given to the scalar form");
        }
        // An enum parameter: the value must be exactly a valid enum.
        fn as_enum<T: TryFrom<u32, Error = GlError>>(x: f32) -> Option<T> {
            if x >= 0.0 && x <= u32::MAX as f32 && x.fract() == 0.0 {
                T::try_from(x as u32).ok()
            } else {
                None
            }
        }
        let d = Dirty::FOG;
        match pname {
            GL_FOG_MODE => match as_enum::<FogMode>(p[0]) {
                Some(m) => self.set(d, |g| &mut g.fog.mode, m),
                None => self.gl_error(GlError::InvalidEnum, "GL_FOG_MODE takes GL_LINEAR, GL_EXP or GL_EXP2"),
            },
            GL_FOG_DENSITY => {
                if p[0] >= 0.0 {
                    self.set(d, |g| &mut g.fog.density, p[0])
                } else {
                    self.gl_error(GlError::InvalidValue, "negative GL_FOG_DENSITY")
                }
            }
            GL_FOG_START => self.set(d, |g| &mut g.fog.start, p[0]),
            GL_FOG_END => self.set(d, |g| &mut g.fog.end, p[0]),
            GL_FOG_INDEX => self.set(d, |g| &mut g.fog.index, p[0]),
            GL_FOG_COLOR => self.set(d, |g| &mut g.fog.color, p.map(|c| c.clamp(0.0, 1.0))),
            GL_FOG_COORDINATE_SOURCE => match as_enum::<FogSource>(p[0]) {
                Some(s) => self.set(d, |g| &mut g.fog.source, s),
                None => self.gl_error(GlError::InvalidEnum, "GL_FOG_COORDINATE_SOURCE takes GL_FRAGMENT_DEPTH or GL_FOG_COORDINATE"),
            },
            _ => match as_enum::<FogDistance>(p[0]) {
                Some(m) => self.set(d, |g| &mut g.fog.distance, m),
                None => self.gl_error(GlError::InvalidEnum, "GL_FOG_DISTANCE_MODE_NV takes GL_EYE_RADIAL_NV, GL_EYE_PLANE or GL_EYE_PLANE_ABSOLUTE_NV"),
            },
        }
    }
}
