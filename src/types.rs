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
