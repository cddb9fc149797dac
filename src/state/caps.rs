//! The capabilities of glEnable/glDisable/glIsEnabled (OpenGL 1.5 §2.6–§4,
//! tables 6.6–6.30) as a typed set. Each capability also belongs to the
//! glPushAttrib group that holds it (GL_DEPTH_TEST to GL_DEPTH_BUFFER_BIT, …);
//! every one belongs to GL_ENABLE_BIT.

use crate::enums::*;

macro_rules! caps {
    ($($var:ident = $val:expr, $group:expr, $default:expr;)+) => {
        /// A capability of glEnable, glDisable and glIsEnabled (`swgl::Capability`):
        /// see `Context::enable`.
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        #[repr(u8)]
        pub enum Cap { $(#[doc = concat!("`", stringify!($val), "`")] $var),+ }

        /// Every capability, in declaration order.
        pub const ALL_CAPS: &[Cap] = &[$(Cap::$var),+];

        impl Cap {
            /// The capability named by a GLenum, if glEnable accepts it.
            pub fn from_gl(v: u32) -> Option<Cap> {
                match v { $(x if x == $val => Some(Cap::$var),)+ _ => None }
            }
            /// The GLenum of the capability.
            pub fn to_gl(self) -> u32 {
                match self { $(Cap::$var => $val),+ }
            }
            /// The glPushAttrib group bit (besides GL_ENABLE_BIT) the flag belongs to.
            pub fn group(self) -> u32 {
                match self { $(Cap::$var => $group),+ }
            }
            fn default_on(self) -> bool {
                match self { $(Cap::$var => $default),+ }
            }
        }
    };
}

caps! {
    AlphaTest = GL_ALPHA_TEST, GL_COLOR_BUFFER_BIT, false;
    AutoNormal = GL_AUTO_NORMAL, GL_EVAL_BIT, false;
    Blend = GL_BLEND, GL_COLOR_BUFFER_BIT, false;
    ClipPlane0 = GL_CLIP_PLANE0, GL_TRANSFORM_BIT, false;
    ClipPlane1 = GL_CLIP_PLANE0 + 1, GL_TRANSFORM_BIT, false;
    ClipPlane2 = GL_CLIP_PLANE0 + 2, GL_TRANSFORM_BIT, false;
    ClipPlane3 = GL_CLIP_PLANE0 + 3, GL_TRANSFORM_BIT, false;
    ClipPlane4 = GL_CLIP_PLANE0 + 4, GL_TRANSFORM_BIT, false;
    ClipPlane5 = GL_CLIP_PLANE0 + 5, GL_TRANSFORM_BIT, false;
    ClipPlane6 = GL_CLIP_PLANE0 + 6, GL_TRANSFORM_BIT, false;
    ClipPlane7 = GL_CLIP_PLANE0 + 7, GL_TRANSFORM_BIT, false;
    ColorLogicOp = GL_COLOR_LOGIC_OP, GL_COLOR_BUFFER_BIT, false;
    IndexLogicOp = GL_INDEX_LOGIC_OP, GL_COLOR_BUFFER_BIT, false;
    ColorMaterial = GL_COLOR_MATERIAL, GL_LIGHTING_BIT, false;
    ColorSum = GL_COLOR_SUM, GL_FOG_BIT, false;
    ColorTable = GL_COLOR_TABLE, GL_PIXEL_MODE_BIT, false;
    Convolution1D = GL_CONVOLUTION_1D, GL_PIXEL_MODE_BIT, false;
    Convolution2D = GL_CONVOLUTION_2D, GL_PIXEL_MODE_BIT, false;
    Separable2D = GL_SEPARABLE_2D, GL_PIXEL_MODE_BIT, false;
    Histogram = GL_HISTOGRAM, GL_PIXEL_MODE_BIT, false;
    Minmax = GL_MINMAX, GL_PIXEL_MODE_BIT, false;
    PostConvolutionColorTable = GL_POST_CONVOLUTION_COLOR_TABLE, GL_PIXEL_MODE_BIT, false;
    PostColorMatrixColorTable = GL_POST_COLOR_MATRIX_COLOR_TABLE, GL_PIXEL_MODE_BIT, false;
    CullFace = GL_CULL_FACE, GL_POLYGON_BIT, false;
    DepthClamp = GL_DEPTH_CLAMP, GL_TRANSFORM_BIT, false;
    DepthTest = GL_DEPTH_TEST, GL_DEPTH_BUFFER_BIT, false;
    Dither = GL_DITHER, GL_COLOR_BUFFER_BIT, true;
    Fog = GL_FOG, GL_FOG_BIT, false;
    Lighting = GL_LIGHTING, GL_LIGHTING_BIT, false;
    Light0 = GL_LIGHT0, GL_LIGHTING_BIT, false;
    Light1 = GL_LIGHT0 + 1, GL_LIGHTING_BIT, false;
    Light2 = GL_LIGHT0 + 2, GL_LIGHTING_BIT, false;
    Light3 = GL_LIGHT0 + 3, GL_LIGHTING_BIT, false;
    Light4 = GL_LIGHT0 + 4, GL_LIGHTING_BIT, false;
    Light5 = GL_LIGHT0 + 5, GL_LIGHTING_BIT, false;
    Light6 = GL_LIGHT0 + 6, GL_LIGHTING_BIT, false;
    Light7 = GL_LIGHT0 + 7, GL_LIGHTING_BIT, false;
    LineSmooth = GL_LINE_SMOOTH, GL_LINE_BIT, false;
    LineStipple = GL_LINE_STIPPLE, GL_LINE_BIT, false;
    Map1Color4 = GL_MAP1_COLOR_4, GL_EVAL_BIT, false;
    Map1Index = GL_MAP1_INDEX, GL_EVAL_BIT, false;
    Map1Normal = GL_MAP1_NORMAL, GL_EVAL_BIT, false;
    Map1TextureCoord1 = GL_MAP1_TEXTURE_COORD_1, GL_EVAL_BIT, false;
    Map1TextureCoord2 = GL_MAP1_TEXTURE_COORD_2, GL_EVAL_BIT, false;
    Map1TextureCoord3 = GL_MAP1_TEXTURE_COORD_3, GL_EVAL_BIT, false;
    Map1TextureCoord4 = GL_MAP1_TEXTURE_COORD_4, GL_EVAL_BIT, false;
    Map1Vertex3 = GL_MAP1_VERTEX_3, GL_EVAL_BIT, false;
    Map1Vertex4 = GL_MAP1_VERTEX_4, GL_EVAL_BIT, false;
    Map2Color4 = GL_MAP2_COLOR_4, GL_EVAL_BIT, false;
    Map2Index = GL_MAP2_INDEX, GL_EVAL_BIT, false;
    Map2Normal = GL_MAP2_NORMAL, GL_EVAL_BIT, false;
    Map2TextureCoord1 = GL_MAP2_TEXTURE_COORD_1, GL_EVAL_BIT, false;
    Map2TextureCoord2 = GL_MAP2_TEXTURE_COORD_2, GL_EVAL_BIT, false;
    Map2TextureCoord3 = GL_MAP2_TEXTURE_COORD_3, GL_EVAL_BIT, false;
    Map2TextureCoord4 = GL_MAP2_TEXTURE_COORD_4, GL_EVAL_BIT, false;
    Map2Vertex3 = GL_MAP2_VERTEX_3, GL_EVAL_BIT, false;
    Map2Vertex4 = GL_MAP2_VERTEX_4, GL_EVAL_BIT, false;
    Multisample = GL_MULTISAMPLE, GL_MULTISAMPLE_BIT, true;
    SampleAlphaToCoverage = GL_SAMPLE_ALPHA_TO_COVERAGE, GL_MULTISAMPLE_BIT, false;
    SampleAlphaToOne = GL_SAMPLE_ALPHA_TO_ONE, GL_MULTISAMPLE_BIT, false;
    SampleCoverage = GL_SAMPLE_COVERAGE, GL_MULTISAMPLE_BIT, false;
    Normalize = GL_NORMALIZE, GL_TRANSFORM_BIT, false;
    RescaleNormal = GL_RESCALE_NORMAL, GL_TRANSFORM_BIT, false;
    PointSmooth = GL_POINT_SMOOTH, GL_POINT_BIT, false;
    PointSprite = GL_POINT_SPRITE_ARB, GL_POINT_BIT, false;
    PolygonOffsetFill = GL_POLYGON_OFFSET_FILL, GL_POLYGON_BIT, false;
    PolygonOffsetLine = GL_POLYGON_OFFSET_LINE, GL_POLYGON_BIT, false;
    PolygonOffsetPoint = GL_POLYGON_OFFSET_POINT, GL_POLYGON_BIT, false;
    PolygonSmooth = GL_POLYGON_SMOOTH, GL_POLYGON_BIT, false;
    PolygonStipple = GL_POLYGON_STIPPLE, GL_POLYGON_BIT, false;
    ScissorTest = GL_SCISSOR_TEST, GL_SCISSOR_BIT, false;
    StencilTest = GL_STENCIL_TEST, GL_STENCIL_BUFFER_BIT, false;
    StencilTestTwoSide = GL_STENCIL_TEST_TWO_SIDE_EXT, GL_STENCIL_BUFFER_BIT, false;
    Texture1D = GL_TEXTURE_1D, GL_TEXTURE_BIT, false;
    Texture2D = GL_TEXTURE_2D, GL_TEXTURE_BIT, false;
    Texture3D = GL_TEXTURE_3D, GL_TEXTURE_BIT, false;
    TextureCubeMap = GL_TEXTURE_CUBE_MAP, GL_TEXTURE_BIT, false;
    TextureGenS = GL_TEXTURE_GEN_S, GL_TEXTURE_BIT, false;
    TextureGenT = GL_TEXTURE_GEN_T, GL_TEXTURE_BIT, false;
    TextureGenR = GL_TEXTURE_GEN_R, GL_TEXTURE_BIT, false;
    TextureGenQ = GL_TEXTURE_GEN_Q, GL_TEXTURE_BIT, false;
}

impl Cap {
    /// GL_CLIP_PLANEi.
    pub fn clip_plane(i: usize) -> Cap {
        [Cap::ClipPlane0, Cap::ClipPlane1, Cap::ClipPlane2, Cap::ClipPlane3, Cap::ClipPlane4, Cap::ClipPlane5, Cap::ClipPlane6, Cap::ClipPlane7][i & 7]
    }
    /// GL_LIGHTi.
    pub fn light(i: usize) -> Cap {
        [Cap::Light0, Cap::Light1, Cap::Light2, Cap::Light3, Cap::Light4, Cap::Light5, Cap::Light6, Cap::Light7][i & 7]
    }
    #[inline(always)]
    fn bit(self) -> u128 {
        1u128 << (self as u8)
    }
}

/// A set of enabled capabilities.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Caps(u128);

impl Default for Caps {
    /// The initial state: GL_DITHER and GL_MULTISAMPLE on, everything else off.
    fn default() -> Caps {
        Caps(ALL_CAPS.iter().filter(|c| c.default_on()).fold(0, |m, c| m | c.bit()))
    }
}

impl Caps {
    /// Whether `c` is enabled.
    #[inline(always)]
    pub fn has(&self, c: Cap) -> bool {
        self.0 & c.bit() != 0
    }
    /// Enables or disables `c`.
    #[inline]
    pub fn set(&mut self, c: Cap, on: bool) {
        if on {
            self.0 |= c.bit();
        } else {
            self.0 &= !c.bit();
        }
    }
    /// The capabilities saved by glPushAttrib(`mask`): all of them with
    /// GL_ENABLE_BIT, else those of the groups in `mask`.
    pub fn mask_for(mask: u32) -> Caps {
        if mask & GL_ENABLE_BIT != 0 {
            return Caps(u128::MAX);
        }
        Caps(ALL_CAPS.iter().filter(|c| c.group() & mask != 0).fold(0, |m, c| m | c.bit()))
    }
    /// Takes the capabilities in `mask` from `saved`, keeps the others.
    pub fn restore(&mut self, saved: Caps, mask: Caps) {
        self.0 = (self.0 & !mask.0) | (saved.0 & mask.0);
    }
    /// Bit i set: GL_CLIP_PLANEi enabled.
    pub fn clip_planes(&self) -> u32 {
        ((self.0 >> (Cap::ClipPlane0 as u8)) & 0xff) as u32
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_cap_round_trips_and_fits() {
        assert!(ALL_CAPS.len() <= 128);
        for &c in ALL_CAPS {
            assert_eq!(Cap::from_gl(c.to_gl()), Some(c));
        }
        assert_eq!(Cap::from_gl(GL_TEXTURE_ENV), None);
    }

    #[test]
    fn defaults_and_groups() {
        let c = Caps::default();
        assert!(c.has(Cap::Dither) && c.has(Cap::Multisample) && !c.has(Cap::DepthTest));
        let m = Caps::mask_for(GL_DEPTH_BUFFER_BIT);
        assert!(m.has(Cap::DepthTest) && !m.has(Cap::ScissorTest));
        let mut now = Caps::default();
        now.set(Cap::DepthTest, true);
        now.set(Cap::ScissorTest, true);
        now.restore(Caps::default(), m);
        assert!(!now.has(Cap::DepthTest) && now.has(Cap::ScissorTest));
    }
}
