//! GL state, grouped as glPushAttrib groups it (OpenGL 1.5 §6.2, tables 6.5–6.30),
//! so that a later push/pop is a clone of a group.

use crate::enums::*;
use crate::types::*;
use glam::Mat4;

/// Number of user clip planes (GL_MAX_CLIP_PLANES).
pub const MAX_CLIP_PLANES: usize = 8;
/// Depth of the modelview stack (GL_MAX_MODELVIEW_STACK_DEPTH).
pub const MAX_MODELVIEW_DEPTH: usize = 32;
/// Depth of the projection stack.
pub const MAX_PROJECTION_DEPTH: usize = 32;
/// Depth of the texture matrix stack.
pub const MAX_TEXTURE_DEPTH: usize = 32;
/// Largest viewport (GL_MAX_VIEWPORT_DIMS).
pub const MAX_VIEWPORT: i32 = 16384;

/// Current vertex attributes (GL_CURRENT_BIT).
#[derive(Clone, Debug)]
pub struct Current {
    pub color: [f32; 4],
    pub normal: [f32; 3],
    pub tex_coord: [f32; 4],
    pub edge_flag: bool,
}

/// A matrix stack; the top is the last element, never empty.
#[derive(Clone, Debug)]
pub struct MatrixStack {
    pub stack: Vec<Mat4>,
    pub max_depth: usize,
}

impl MatrixStack {
    fn new(max_depth: usize) -> Self {
        MatrixStack { stack: vec![Mat4::IDENTITY], max_depth }
    }
    /// The current (top) matrix.
    pub fn top(&self) -> &Mat4 {
        self.stack.last().expect("matrix stack is never empty")
    }
    /// The current (top) matrix, mutable.
    pub fn top_mut(&mut self) -> &mut Mat4 {
        self.stack.last_mut().expect("matrix stack is never empty")
    }
}

/// Transformation state (GL_TRANSFORM_BIT) and the matrix stacks.
#[derive(Clone, Debug)]
pub struct Transform {
    pub matrix_mode: MatrixMode,
    pub modelview: MatrixStack,
    pub projection: MatrixStack,
    pub texture: MatrixStack,
    /// User clip planes in eye coordinates.
    pub clip_planes: [[f64; 4]; MAX_CLIP_PLANES],
    /// Bit i set: GL_CLIP_PLANEi enabled.
    pub clip_enabled: u32,
    pub normalize: bool,
    pub rescale_normal: bool,
}

/// Viewport and depth range (GL_VIEWPORT_BIT).
#[derive(Clone, Debug)]
pub struct Viewport {
    pub x: i32,
    pub y: i32,
    pub width: i32,
    pub height: i32,
    pub near: f64,
    pub far: f64,
}

/// Point, line and polygon rasterization state.
#[derive(Clone, Debug)]
pub struct Raster {
    pub point_size: f32,
    pub point_smooth: bool,
    pub line_width: f32,
    pub line_smooth: bool,
    pub polygon_mode_front: PolygonMode,
    pub polygon_mode_back: PolygonMode,
    pub cull_enabled: bool,
    pub cull_face: Face,
    pub front_face: FrontFace,
    pub shade_model: ShadeModel,
    pub polygon_smooth: bool,
}

/// Depth buffer state (GL_DEPTH_BUFFER_BIT).
#[derive(Clone, Debug)]
pub struct Depth {
    pub test: bool,
    pub func: CompareFunc,
    pub mask: bool,
    pub clear: f64,
}

/// Colour buffer state (GL_COLOR_BUFFER_BIT).
#[derive(Clone, Debug)]
pub struct ColorBuffer {
    pub clear: [f32; 4],
    pub mask: [bool; 4],
    pub dither: bool,
    /// GL_ALPHA_TEST.
    pub alpha_test: bool,
    /// glAlphaFunc's function.
    pub alpha_func: CompareFunc,
    /// glAlphaFunc's reference, clamped to [0, 1].
    pub alpha_ref: f32,
}

/// Scissor state (GL_SCISSOR_BIT).
#[derive(Clone, Debug)]
pub struct Scissor {
    pub enabled: bool,
    pub x: i32,
    pub y: i32,
    pub width: i32,
    pub height: i32,
}

/// Stencil buffer state (GL_STENCIL_BUFFER_BIT): only the clear value so far.
#[derive(Clone, Debug)]
pub struct Stencil {
    pub clear: i32,
}

/// Hints (GL_HINT_BIT).
#[derive(Clone, Debug)]
pub struct Hints {
    pub perspective_correction: HintMode,
    pub point_smooth: HintMode,
    pub line_smooth: HintMode,
    pub polygon_smooth: HintMode,
    pub fog: HintMode,
}

/// All GL state of a context.
#[derive(Clone, Debug)]
pub struct State {
    pub current: Current,
    pub transform: Transform,
    pub viewport: Viewport,
    pub raster: Raster,
    pub depth: Depth,
    pub color: ColorBuffer,
    pub scissor: Scissor,
    pub stencil: Stencil,
    pub hints: Hints,
    /// Capabilities that glEnable accepts and glIsEnabled reports but whose
    /// features are not implemented yet (lighting, texturing, fog, blending, ...).
    pub pending_caps: std::collections::BTreeMap<u32, bool>,
}

impl State {
    /// The initial state of a context whose window is `width` x `height`.
    pub fn new(width: i32, height: i32) -> State {
        State {
            current: Current { color: [1.0; 4], normal: [0.0, 0.0, 1.0], tex_coord: [0.0, 0.0, 0.0, 1.0], edge_flag: true },
            transform: Transform {
                matrix_mode: MatrixMode::Modelview,
                modelview: MatrixStack::new(MAX_MODELVIEW_DEPTH),
                projection: MatrixStack::new(MAX_PROJECTION_DEPTH),
                texture: MatrixStack::new(MAX_TEXTURE_DEPTH),
                clip_planes: [[0.0; 4]; MAX_CLIP_PLANES],
                clip_enabled: 0,
                normalize: false,
                rescale_normal: false,
            },
            viewport: Viewport { x: 0, y: 0, width, height, near: 0.0, far: 1.0 },
            raster: Raster {
                point_size: 1.0,
                point_smooth: false,
                line_width: 1.0,
                line_smooth: false,
                polygon_mode_front: PolygonMode::Fill,
                polygon_mode_back: PolygonMode::Fill,
                cull_enabled: false,
                cull_face: Face::Back,
                front_face: FrontFace::Ccw,
                shade_model: ShadeModel::Smooth,
                polygon_smooth: false,
            },
            depth: Depth { test: false, func: CompareFunc::Less, mask: true, clear: 1.0 },
            color: ColorBuffer { clear: [0.0; 4], mask: [true; 4], dither: true, alpha_test: false, alpha_func: CompareFunc::Always, alpha_ref: 0.0 },
            scissor: Scissor { enabled: false, x: 0, y: 0, width, height },
            stencil: Stencil { clear: 0 },
            hints: Hints {
                perspective_correction: HintMode::DontCare,
                point_smooth: HintMode::DontCare,
                line_smooth: HintMode::DontCare,
                polygon_smooth: HintMode::DontCare,
                fog: HintMode::DontCare,
            },
            pending_caps: PENDING_CAPS.iter().map(|&c| (c, c == GL_MULTISAMPLE)).collect(),
        }
    }

    /// The matrix stack selected by glMatrixMode.
    pub fn current_stack(&mut self) -> &mut MatrixStack {
        match self.transform.matrix_mode {
            MatrixMode::Modelview => &mut self.transform.modelview,
            MatrixMode::Projection => &mut self.transform.projection,
            MatrixMode::Texture => &mut self.transform.texture,
        }
    }
}

/// GL 1.5 capabilities whose features come in later issues: their enable bit
/// is state (glEnable, glIsEnabled, glGet) but has no effect on drawing yet.
pub const PENDING_CAPS: &[u32] = &[
    GL_AUTO_NORMAL, GL_BLEND, GL_COLOR_LOGIC_OP, GL_COLOR_MATERIAL, GL_COLOR_SUM,
    GL_COLOR_TABLE, GL_CONVOLUTION_1D, GL_CONVOLUTION_2D, GL_FOG, GL_HISTOGRAM, GL_INDEX_LOGIC_OP,
    GL_LIGHTING, GL_LIGHT0, GL_LIGHT1, GL_LIGHT2, GL_LIGHT3, GL_LIGHT4, GL_LIGHT5, GL_LIGHT6, GL_LIGHT7,
    GL_LINE_STIPPLE, GL_MAP1_COLOR_4, GL_MAP1_INDEX, GL_MAP1_NORMAL, GL_MAP1_TEXTURE_COORD_1,
    GL_MAP1_TEXTURE_COORD_2, GL_MAP1_TEXTURE_COORD_3, GL_MAP1_TEXTURE_COORD_4, GL_MAP1_VERTEX_3,
    GL_MAP1_VERTEX_4, GL_MAP2_COLOR_4, GL_MAP2_INDEX, GL_MAP2_NORMAL, GL_MAP2_TEXTURE_COORD_1,
    GL_MAP2_TEXTURE_COORD_2, GL_MAP2_TEXTURE_COORD_3, GL_MAP2_TEXTURE_COORD_4, GL_MAP2_VERTEX_3,
    GL_MAP2_VERTEX_4, GL_MINMAX, GL_MULTISAMPLE, GL_POLYGON_OFFSET_FILL, GL_POLYGON_OFFSET_LINE,
    GL_POLYGON_OFFSET_POINT, GL_POLYGON_STIPPLE, GL_POST_COLOR_MATRIX_COLOR_TABLE,
    GL_POST_CONVOLUTION_COLOR_TABLE, GL_SAMPLE_ALPHA_TO_COVERAGE, GL_SAMPLE_ALPHA_TO_ONE,
    GL_SAMPLE_COVERAGE, GL_SEPARABLE_2D, GL_STENCIL_TEST, GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D,
    GL_TEXTURE_CUBE_MAP, GL_TEXTURE_GEN_Q, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T,
];
