//! Typed GL enums. Each converts from a raw GLenum with `TryFrom<u32>`; a value
//! outside the set becomes `GlError::InvalidEnum`, so the check lives in one place.

use crate::enums::*;
use crate::error::GlError;

macro_rules! gl_enum {
    ($(#[$m:meta])* $name:ident { $($(#[$vm:meta])* $var:ident = $val:expr),+ $(,)? }) => {
        $(#[$m])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub enum $name { $($(#[$vm])* $var),+ }
        impl TryFrom<u32> for $name {
            type Error = GlError;
            fn try_from(v: u32) -> Result<Self, GlError> {
                match v { $(x if x == $val => Ok($name::$var),)+ _ => Err(GlError::InvalidEnum) }
            }
        }
        impl $name {
            /// The raw GLenum value.
            pub fn to_gl(self) -> u32 { match self { $($name::$var => $val),+ } }
        }
    };
}

gl_enum!(
    /// Primitive types of glBegin (§2.6.1).
    PrimitiveMode {
        /// GL_POINTS
        Points = GL_POINTS,
        /// GL_LINES
        Lines = GL_LINES,
        /// GL_LINE_LOOP
        LineLoop = GL_LINE_LOOP,
        /// GL_LINE_STRIP
        LineStrip = GL_LINE_STRIP,
        /// GL_TRIANGLES
        Triangles = GL_TRIANGLES,
        /// GL_TRIANGLE_STRIP
        TriangleStrip = GL_TRIANGLE_STRIP,
        /// GL_TRIANGLE_FAN
        TriangleFan = GL_TRIANGLE_FAN,
        /// GL_QUADS
        Quads = GL_QUADS,
        /// GL_QUAD_STRIP
        QuadStrip = GL_QUAD_STRIP,
        /// GL_POLYGON
        Polygon = GL_POLYGON,
    }
);

gl_enum!(
    /// The matrix stack selected by glMatrixMode.
    MatrixMode {
        /// GL_MODELVIEW
        Modelview = GL_MODELVIEW,
        /// GL_PROJECTION
        Projection = GL_PROJECTION,
        /// GL_TEXTURE
        Texture = GL_TEXTURE,
    }
);

gl_enum!(
    /// Comparison functions of the depth, alpha and stencil tests.
    CompareFunc {
        /// GL_NEVER
        Never = GL_NEVER,
        /// GL_LESS
        Less = GL_LESS,
        /// GL_EQUAL
        Equal = GL_EQUAL,
        /// GL_LEQUAL
        Lequal = GL_LEQUAL,
        /// GL_GREATER
        Greater = GL_GREATER,
        /// GL_NOTEQUAL
        Notequal = GL_NOTEQUAL,
        /// GL_GEQUAL
        Gequal = GL_GEQUAL,
        /// GL_ALWAYS
        Always = GL_ALWAYS,
    }
);

impl CompareFunc {
    /// Evaluates `incoming FUNC stored`.
    #[inline(always)]
    pub fn test<T: PartialOrd>(self, incoming: T, stored: T) -> bool {
        match self {
            CompareFunc::Never => false,
            CompareFunc::Less => incoming < stored,
            CompareFunc::Equal => incoming == stored,
            CompareFunc::Lequal => incoming <= stored,
            CompareFunc::Greater => incoming > stored,
            CompareFunc::Notequal => incoming != stored,
            CompareFunc::Gequal => incoming >= stored,
            CompareFunc::Always => true,
        }
    }
}

gl_enum!(
    /// Polygon faces for glCullFace and glPolygonMode.
    Face {
        /// GL_FRONT
        Front = GL_FRONT,
        /// GL_BACK
        Back = GL_BACK,
        /// GL_FRONT_AND_BACK
        FrontAndBack = GL_FRONT_AND_BACK,
    }
);

gl_enum!(
    /// Polygon rasterization modes of glPolygonMode.
    PolygonMode {
        /// GL_POINT
        Point = GL_POINT,
        /// GL_LINE
        Line = GL_LINE,
        /// GL_FILL
        Fill = GL_FILL,
    }
);

gl_enum!(
    /// Front-face winding of glFrontFace.
    FrontFace {
        /// GL_CW
        Cw = GL_CW,
        /// GL_CCW
        Ccw = GL_CCW,
    }
);

gl_enum!(
    /// Shading models of glShadeModel.
    ShadeModel {
        /// GL_FLAT
        Flat = GL_FLAT,
        /// GL_SMOOTH
        Smooth = GL_SMOOTH,
        /// GL_PHONG_WIN (GL_WIN_phong_shading): lighting evaluated per fragment.
        Phong = GL_PHONG_WIN,
    }
);

gl_enum!(
    /// The material parameter glColorMaterial makes track the current colour.
    ColorMaterialMode {
        /// GL_AMBIENT
        Ambient = GL_AMBIENT,
        /// GL_DIFFUSE
        Diffuse = GL_DIFFUSE,
        /// GL_SPECULAR
        Specular = GL_SPECULAR,
        /// GL_EMISSION
        Emission = GL_EMISSION,
        /// GL_AMBIENT_AND_DIFFUSE
        AmbientAndDiffuse = GL_AMBIENT_AND_DIFFUSE,
    }
);

gl_enum!(
    /// Fog equations of GL_FOG_MODE (§3.10).
    FogMode {
        /// GL_LINEAR
        Linear = GL_LINEAR,
        /// GL_EXP
        Exp = GL_EXP,
        /// GL_EXP2
        Exp2 = GL_EXP2,
    }
);

gl_enum!(
    /// Where the fog distance comes from (GL_FOG_COORDINATE_SOURCE).
    FogSource {
        /// GL_FRAGMENT_DEPTH: the eye distance of GL_FOG_DISTANCE_MODE_NV.
        FragmentDepth = GL_FRAGMENT_DEPTH,
        /// GL_FOG_COORDINATE: the vertices' fog coordinates.
        FogCoordinate = GL_FOG_COORDINATE,
    }
);

gl_enum!(
    /// How the eye distance of fog is measured (GL_NV_fog_distance).
    FogDistance {
        /// GL_EYE_RADIAL_NV: the distance to the eye.
        Radial = GL_EYE_RADIAL_NV,
        /// GL_EYE_PLANE: the signed eye z.
        Plane = GL_EYE_PLANE,
        /// GL_EYE_PLANE_ABSOLUTE_NV: |eye z| (the default).
        PlaneAbsolute = GL_EYE_PLANE_ABSOLUTE_NV,
    }
);

gl_enum!(
    /// The specular term of per-fragment (GL_PHONG_WIN) lighting
    /// (GL_SWGL_specular_vector).
    SpecularVector {
        /// GL_HALF_VECTOR_SWGL: Blinn-Phong, (n·h)^s, as GL's vertex lighting.
        Half = GL_HALF_VECTOR_SWGL,
        /// GL_REFLECTION_VECTOR_SWGL: Phong, (r·v)^s with r the reflected light direction.
        Reflection = GL_REFLECTION_VECTOR_SWGL,
    }
);

gl_enum!(
    /// Targets of glHint.
    HintTarget {
        /// GL_PERSPECTIVE_CORRECTION_HINT
        PerspectiveCorrection = GL_PERSPECTIVE_CORRECTION_HINT,
        /// GL_POINT_SMOOTH_HINT
        PointSmooth = GL_POINT_SMOOTH_HINT,
        /// GL_LINE_SMOOTH_HINT
        LineSmooth = GL_LINE_SMOOTH_HINT,
        /// GL_POLYGON_SMOOTH_HINT
        PolygonSmooth = GL_POLYGON_SMOOTH_HINT,
        /// GL_FOG_HINT
        Fog = GL_FOG_HINT,
        /// GL_GENERATE_MIPMAP_HINT
        GenerateMipmap = GL_GENERATE_MIPMAP_HINT,
        /// GL_TEXTURE_COMPRESSION_HINT
        TextureCompression = GL_TEXTURE_COMPRESSION_HINT,
    }
);

gl_enum!(
    /// Hint modes of glHint.
    HintMode {
        /// GL_DONT_CARE
        DontCare = GL_DONT_CARE,
        /// GL_FASTEST
        Fastest = GL_FASTEST,
        /// GL_NICEST
        Nicest = GL_NICEST,
    }
);

gl_enum!(
    /// A texture target of glBindTexture and glEnable (§3.8).
    TexTarget {
        /// GL_TEXTURE_1D
        D1 = GL_TEXTURE_1D,
        /// GL_TEXTURE_2D
        D2 = GL_TEXTURE_2D,
        /// GL_TEXTURE_3D
        D3 = GL_TEXTURE_3D,
        /// GL_TEXTURE_CUBE_MAP
        Cube = GL_TEXTURE_CUBE_MAP,
    }
);

gl_enum!(
    /// GL_TEXTURE_MIN_FILTER and GL_TEXTURE_MAG_FILTER values (§3.8.8).
    TexFilter {
        /// GL_NEAREST
        Nearest = GL_NEAREST,
        /// GL_LINEAR
        Linear = GL_LINEAR,
        /// GL_NEAREST_MIPMAP_NEAREST
        NearestMipmapNearest = GL_NEAREST_MIPMAP_NEAREST,
        /// GL_LINEAR_MIPMAP_NEAREST
        LinearMipmapNearest = GL_LINEAR_MIPMAP_NEAREST,
        /// GL_NEAREST_MIPMAP_LINEAR
        NearestMipmapLinear = GL_NEAREST_MIPMAP_LINEAR,
        /// GL_LINEAR_MIPMAP_LINEAR
        LinearMipmapLinear = GL_LINEAR_MIPMAP_LINEAR,
    }
);

impl TexFilter {
    /// Whether the filter reads more than one mipmap level.
    pub fn is_mipmap(self) -> bool {
        !matches!(self, TexFilter::Nearest | TexFilter::Linear)
    }
    /// Whether texels of one level are blended (LINEAR within a level).
    pub fn is_linear(self) -> bool {
        matches!(self, TexFilter::Linear | TexFilter::LinearMipmapNearest | TexFilter::LinearMipmapLinear)
    }
}

gl_enum!(
    /// Wrap modes of GL_TEXTURE_WRAP_S/T/R (§3.8.7).
    TexWrap {
        /// GL_REPEAT
        Repeat = GL_REPEAT,
        /// GL_CLAMP
        Clamp = GL_CLAMP,
        /// GL_CLAMP_TO_EDGE
        ClampToEdge = GL_CLAMP_TO_EDGE,
        /// GL_CLAMP_TO_BORDER
        ClampToBorder = GL_CLAMP_TO_BORDER,
        /// GL_MIRRORED_REPEAT
        MirroredRepeat = GL_MIRRORED_REPEAT,
    }
);

gl_enum!(
    /// GL_TEXTURE_ENV_MODE (§3.8.13).
    EnvMode {
        /// GL_MODULATE
        Modulate = GL_MODULATE,
        /// GL_DECAL
        Decal = GL_DECAL,
        /// GL_BLEND
        Blend = GL_BLEND,
        /// GL_REPLACE
        Replace = GL_REPLACE,
        /// GL_ADD
        Add = GL_ADD,
        /// GL_COMBINE
        Combine = GL_COMBINE,
    }
);

gl_enum!(
    /// GL_COMBINE_RGB and GL_COMBINE_ALPHA functions (table 3.20).
    CombineFunc {
        /// GL_REPLACE
        Replace = GL_REPLACE,
        /// GL_MODULATE
        Modulate = GL_MODULATE,
        /// GL_ADD
        Add = GL_ADD,
        /// GL_ADD_SIGNED
        AddSigned = GL_ADD_SIGNED,
        /// GL_INTERPOLATE
        Interpolate = GL_INTERPOLATE,
        /// GL_SUBTRACT
        Subtract = GL_SUBTRACT,
        /// GL_DOT3_RGB
        Dot3Rgb = GL_DOT3_RGB,
        /// GL_DOT3_RGBA
        Dot3Rgba = GL_DOT3_RGBA,
    }
);

gl_enum!(
    /// GL_SOURCEn_RGB / GL_SOURCEn_ALPHA (GL_TEXTUREn sources are [`CombineSource::Unit`]).
    CombineSource {
        /// GL_TEXTURE: this unit's texture.
        Texture = GL_TEXTURE,
        /// GL_CONSTANT: GL_TEXTURE_ENV_COLOR.
        Constant = GL_CONSTANT,
        /// GL_PRIMARY_COLOR: the fragment's colour before texturing.
        Primary = GL_PRIMARY_COLOR,
        /// GL_PREVIOUS: the previous unit's result.
        Previous = GL_PREVIOUS,
        /// GL_TEXTURE0 (crossbar, ARB_texture_env_crossbar).
        Unit0 = GL_TEXTURE0,
        /// GL_TEXTURE1.
        Unit1 = GL_TEXTURE0 + 1,
        /// GL_TEXTURE2.
        Unit2 = GL_TEXTURE0 + 2,
        /// GL_TEXTURE3.
        Unit3 = GL_TEXTURE0 + 3,
    }
);

gl_enum!(
    /// GL_OPERANDn_RGB / GL_OPERANDn_ALPHA.
    CombineOperand {
        /// GL_SRC_COLOR
        SrcColor = GL_SRC_COLOR,
        /// GL_ONE_MINUS_SRC_COLOR
        OneMinusSrcColor = GL_ONE_MINUS_SRC_COLOR,
        /// GL_SRC_ALPHA
        SrcAlpha = GL_SRC_ALPHA,
        /// GL_ONE_MINUS_SRC_ALPHA
        OneMinusSrcAlpha = GL_ONE_MINUS_SRC_ALPHA,
    }
);

gl_enum!(
    /// GL_TEXTURE_GEN_MODE (§2.11.4).
    TexGenMode {
        /// GL_OBJECT_LINEAR
        ObjectLinear = GL_OBJECT_LINEAR,
        /// GL_EYE_LINEAR
        EyeLinear = GL_EYE_LINEAR,
        /// GL_SPHERE_MAP
        SphereMap = GL_SPHERE_MAP,
        /// GL_REFLECTION_MAP
        ReflectionMap = GL_REFLECTION_MAP,
        /// GL_NORMAL_MAP
        NormalMap = GL_NORMAL_MAP,
    }
);

gl_enum!(
    /// GL_DEPTH_TEXTURE_MODE (ARB_depth_texture).
    DepthMode {
        /// GL_LUMINANCE
        Luminance = GL_LUMINANCE,
        /// GL_INTENSITY
        Intensity = GL_INTENSITY,
        /// GL_ALPHA
        Alpha = GL_ALPHA,
    }
);

gl_enum!(
    /// The stencil operations of glStencilOp (§4.1.5).
    StencilOp {
        /// GL_KEEP
        Keep = GL_KEEP,
        /// GL_ZERO
        Zero = GL_ZERO,
        /// GL_REPLACE
        Replace = GL_REPLACE,
        /// GL_INCR (saturating)
        Incr = GL_INCR,
        /// GL_DECR (saturating)
        Decr = GL_DECR,
        /// GL_INVERT
        Invert = GL_INVERT,
        /// GL_INCR_WRAP (GL 1.4, EXT_stencil_wrap)
        IncrWrap = GL_INCR_WRAP,
        /// GL_DECR_WRAP
        DecrWrap = GL_DECR_WRAP,
    }
);

impl StencilOp {
    /// The new stencil value from `s` (an 8-bit buffer), `reference` for REPLACE.
    #[inline(always)]
    pub fn apply(self, s: u8, reference: u8) -> u8 {
        match self {
            StencilOp::Keep => s,
            StencilOp::Zero => 0,
            StencilOp::Replace => reference,
            StencilOp::Incr => s.saturating_add(1),
            StencilOp::Decr => s.saturating_sub(1),
            StencilOp::Invert => !s,
            StencilOp::IncrWrap => s.wrapping_add(1),
            StencilOp::DecrWrap => s.wrapping_sub(1),
        }
    }
}

gl_enum!(
    /// The blend factors of glBlendFunc and glBlendFuncSeparate (table 4.2).
    BlendFactor {
        /// GL_ZERO
        Zero = GL_ZERO,
        /// GL_ONE
        One = GL_ONE,
        /// GL_SRC_COLOR
        SrcColor = GL_SRC_COLOR,
        /// GL_ONE_MINUS_SRC_COLOR
        OneMinusSrcColor = GL_ONE_MINUS_SRC_COLOR,
        /// GL_DST_COLOR
        DstColor = GL_DST_COLOR,
        /// GL_ONE_MINUS_DST_COLOR
        OneMinusDstColor = GL_ONE_MINUS_DST_COLOR,
        /// GL_SRC_ALPHA
        SrcAlpha = GL_SRC_ALPHA,
        /// GL_ONE_MINUS_SRC_ALPHA
        OneMinusSrcAlpha = GL_ONE_MINUS_SRC_ALPHA,
        /// GL_DST_ALPHA
        DstAlpha = GL_DST_ALPHA,
        /// GL_ONE_MINUS_DST_ALPHA
        OneMinusDstAlpha = GL_ONE_MINUS_DST_ALPHA,
        /// GL_CONSTANT_COLOR
        ConstantColor = GL_CONSTANT_COLOR,
        /// GL_ONE_MINUS_CONSTANT_COLOR
        OneMinusConstantColor = GL_ONE_MINUS_CONSTANT_COLOR,
        /// GL_CONSTANT_ALPHA
        ConstantAlpha = GL_CONSTANT_ALPHA,
        /// GL_ONE_MINUS_CONSTANT_ALPHA
        OneMinusConstantAlpha = GL_ONE_MINUS_CONSTANT_ALPHA,
        /// GL_SRC_ALPHA_SATURATE (a source factor only)
        SrcAlphaSaturate = GL_SRC_ALPHA_SATURATE,
    }
);

gl_enum!(
    /// The blend equations of glBlendEquation (§4.1.7, GL 1.4 / ARB_imaging).
    BlendEquation {
        /// GL_FUNC_ADD
        Add = GL_FUNC_ADD,
        /// GL_FUNC_SUBTRACT
        Subtract = GL_FUNC_SUBTRACT,
        /// GL_FUNC_REVERSE_SUBTRACT
        ReverseSubtract = GL_FUNC_REVERSE_SUBTRACT,
        /// GL_MIN
        Min = GL_MIN,
        /// GL_MAX
        Max = GL_MAX,
    }
);

gl_enum!(
    /// The logic operations of glLogicOp (table 4.5).
    LogicOp {
        /// GL_CLEAR
        Clear = GL_CLEAR,
        /// GL_AND
        And = GL_AND,
        /// GL_AND_REVERSE
        AndReverse = GL_AND_REVERSE,
        /// GL_COPY
        Copy = GL_COPY,
        /// GL_AND_INVERTED
        AndInverted = GL_AND_INVERTED,
        /// GL_NOOP
        Noop = GL_NOOP,
        /// GL_XOR
        Xor = GL_XOR,
        /// GL_OR
        Or = GL_OR,
        /// GL_NOR
        Nor = GL_NOR,
        /// GL_EQUIV
        Equiv = GL_EQUIV,
        /// GL_INVERT
        Invert = GL_INVERT,
        /// GL_OR_REVERSE
        OrReverse = GL_OR_REVERSE,
        /// GL_COPY_INVERTED
        CopyInverted = GL_COPY_INVERTED,
        /// GL_OR_INVERTED
        OrInverted = GL_OR_INVERTED,
        /// GL_NAND
        Nand = GL_NAND,
        /// GL_SET
        Set = GL_SET,
    }
);

impl LogicOp {
    /// The operation on source `s` and destination `d` bits (table 4.5).
    #[inline(always)]
    pub fn apply(self, s: u32, d: u32) -> u32 {
        match self {
            LogicOp::Clear => 0,
            LogicOp::And => s & d,
            LogicOp::AndReverse => s & !d,
            LogicOp::Copy => s,
            LogicOp::AndInverted => !s & d,
            LogicOp::Noop => d,
            LogicOp::Xor => s ^ d,
            LogicOp::Or => s | d,
            LogicOp::Nor => !(s | d),
            LogicOp::Equiv => !(s ^ d),
            LogicOp::Invert => !d,
            LogicOp::OrReverse => s | !d,
            LogicOp::CopyInverted => !s,
            LogicOp::OrInverted => !s | d,
            LogicOp::Nand => !(s & d),
            LogicOp::Set => u32::MAX,
        }
    }
}
