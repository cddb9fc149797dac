//! The fragment pipeline (OpenGL 1.5 §3.8–§4.1): the one place where
//! fragments become framebuffer writes.
//!
//! Rasterizers (triangles, lines, points; later bitmaps and DrawPixels) emit
//! [`Group`]s of up to 8 fragments — a coverage mask, the window depth (in
//! depth-buffer units), 1/w and the attributes (the primary colour in
//! [0, 255] scale, and the varyings of the key's [`Layout`]: secondary
//! colour, fog coordinate, eye normal and position; texture coordinates
//! will join them) — and hand each to [`FragmentState::run`]. The
//! attributes are computed lazily: the rasterizer passes a [`Shade`] that
//! fills them, which the pipeline calls at its place in the stage list, so
//! fragments killed by an early depth test are never shaded.
//!
//! # Stage order
//!
//! The stages run in the order of the spec; those marked *(later)* do not
//! exist yet and this is where they will go:
//!
//! 1. **shade**: interpolate the attributes (perspective-correct colour
//!    and varyings); then **light** for GL_PHONG_WIN: the lighting
//!    equation per fragment ([`LightSetup::eval8`]);
//! 2. texturing *(later)* — may kill fragments (alpha from textures), so it
//!    forbids early depth;
//! 3. **colour sum** (§3.9): the secondary colour's RGB added, unclamped
//!    (as Mesa); 4. **fog** (§3.10): the factor per fragment from the
//!    interpolated fog coordinate (LINEAR in SIMD, EXP/EXP2 lane by lane),
//!    blended in on RGB;
//! 5. **coverage** and **scissor**: the rasterizers clip to
//!    [`FragmentState::bounds`] (window ∩ scissor) and set the coverage
//!    mask; for antialiasing (§3.12, GL_LINE_SMOOTH or GL_POLYGON_SMOOTH in
//!    the key) the `Coverage` stage multiplies alpha by the rasterizer's
//!    per-fragment coverage [`Group::cov`];
//! 6. **alpha test** (§4.1.4): the fragment's alpha, as a float, against the
//!    reference, which glAlphaFunc clamps to [0, 1]. Mesa's two drivers
//!    each deviate from that once (measured with a C probe): softpipe
//!    compares in float but against the unclamped reference, llvmpipe
//!    clamps but rounds alpha and reference to 8 bits first (reference 0.5
//!    and alpha 128/255: GREATER in softpipe and here, EQUAL in llvmpipe);
//! 7. **stencil test** (§4.1.5) and 8. **depth test** (§4.1.6), one stage
//!    when the stencil test runs (`StencilDepth`: each outcome's stencil
//!    operation — stencil fail, depth fail, depth pass — through the write
//!    mask, with the stencil state of the primitive's facing), else the
//!    depth test alone, with the depth write of passing fragments;
//!    then the **occlusion count** (`Count`) of the fragments left;
//! 9. **blending** (`BlendStore`, §4.1.7), 10. dithering *(a no-op at 8
//!    bits per channel, as in Mesa)*, 11. **logic op** (`LogicStore`, §4.1.10,
//!    instead of blending);
//! 12. **masks and store**: pack to RGBA8 (clamp, round to nearest even) and
//!     write through the colour mask (fused with blending or the logic op).
//!
//! Stencil and depth run *early*, before shading, when the key allows it:
//! no alpha test, since only then the tests see exactly the fragments that
//! would reach them. A pipeline that writes no colour and has no alpha test
//! does not shade at all (stencil volumes, depth-only passes).
//!
//! # Keys, state and pipelines
//!
//! [`FragmentKey`] (small, `Copy + Eq + Hash`) holds what changes code paths;
//! it is derived once per state change, with strength reduction (a disabled
//! or `ALWAYS` alpha test is no stage; a depth test that always passes and
//! writes nothing is no stage). [`Pipeline::compile`] turns a key into the
//! list of stages, once per state change: the context keeps the
//! `Arc<FragmentState>` in its derived state until a setter marks it stale,
//! and the queue hands out the previous `Arc` again when the new state is
//! equal (`Queue::fragment_state`), so every primitive drawn until the
//! fragment state really changes shares one (compiling is a few dozen
//! instructions, cheaper than a lookup in a cache by key).
//!
//! Keys whose pipeline has a common shape run it as straight-line code
//! instead of interpreting the list (see [`Fast`]). Measured on this
//! project's 2-core VM, one thread: the interpreted list takes ~40% more CPU
//! time on `benches/scenes/fillrate.c`, ~8% more on `midtris.c`, ~20% more
//! on `foliage.c`. The interpreted list is the general path and the
//! reference for new stages; a fast path must give its results (the tests
//! run both).
//!
//! The values the stages read (alpha reference; later fog colour, blend
//! colour, stencil references, and texture images as `Arc`s) live in
//! [`FragmentState`], shared as an `Arc` by every queued command drawn with
//! it and immutable once made.
//!
//! **Adding a fragment operation** means: one [`Stage`] variant and its
//! function here (in the order above), one field of [`FragmentKey`] that
//! [`Pipeline::compile`] reads, one value in [`FragmentState`] if it needs
//! one, and one setter in the context that sets them (plus, if measurement
//! says it pays, a [`Fast`] shape that includes it).
//!
//! All stage code is generic over [`Simd`] and compiled for each SIMD level
//! (see [`super::simd`]); the levels give bit-identical results.

use super::simd::Simd;
use super::{Layout, Target, MAX_VARYINGS};
use crate::lighting::eval::LightSetup;
use crate::state::Blend;
use crate::texture::env::UnitStage;
use crate::types::{BlendEquation, BlendFactor, CompareFunc, FogMode, LogicOp, StencilOp};
use std::sync::Arc;

/// What changes the code path of the fragment operations.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct FragmentKey {
    /// The depth comparison, `None` when no depth test runs (disabled, or no depth buffer).
    pub depth_func: Option<CompareFunc>,
    /// Whether passing fragments write the depth buffer.
    pub depth_write: bool,
    /// The alpha comparison, `None` when the alpha test is disabled.
    pub alpha_func: Option<CompareFunc>,
    /// Bytes of the colour pixel that are written (glColorMask ∩ the format).
    pub color_mask: u32,
    /// The varyings the rasterizers interpolate.
    pub layout: Layout,
    /// Per-fragment lighting (GL_PHONG_WIN) from the interpolated normal and
    /// eye position, with [`FragmentState::light`].
    pub phong: bool,
    /// Colour sum: the secondary colour is added to the primary (§3.9).
    pub color_sum: bool,
    /// Fog with this equation (§3.10), from the interpolated fog coordinate.
    pub fog: Option<FogMode>,
    /// Texturing (§3.8) with [`FragmentState::units`].
    pub texture: bool,
    /// The stencil test (§4.1.5) runs, with [`FragmentState::stencil`]
    /// (enabled, and the framebuffer has a stencil buffer).
    pub stencil: bool,
    /// Blending (§4.1.7) with these functions, with
    /// [`FragmentState::blend_color`]; `None` when disabled, replaced by a
    /// logic op, or the identity (ONE, ZERO, FUNC_ADD on both).
    pub blend: Option<Blend>,
    /// The logic op (§4.1.10), `None` when disabled or GL_COPY.
    pub logic_op: Option<LogicOp>,
    /// An occlusion query counts the fragments that pass the tests, into
    /// [`FragmentState::counter`].
    pub count: bool,
    /// Antialiasing (GL_LINE_SMOOTH or GL_POLYGON_SMOOTH, §3.12): the
    /// fragments' alpha is multiplied by the coverage the rasterizer puts in
    /// [`Group::cov`] (1 for the primitives that are not antialiased).
    pub coverage: bool,
}

impl FragmentKey {
    /// A key with no test, no fragment operation and nothing written.
    pub fn none() -> FragmentKey {
        FragmentKey {
            depth_func: None,
            depth_write: false,
            alpha_func: None,
            color_mask: 0,
            layout: Layout::default(),
            phong: false,
            color_sum: false,
            fog: None,
            texture: false,
            stencil: false,
            blend: None,
            logic_op: None,
            count: false,
            coverage: false,
        }
    }
}

/// One operation of a compiled pipeline.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stage {
    /// Compute the attributes (the rasterizer's shade function).
    Shade,
    /// Per-fragment lighting: primary (and secondary) colour from the
    /// interpolated eye-space normal and position.
    Light,
    /// Texturing: sample every unit, apply their environments.
    Texture,
    /// Colour sum: add the secondary colour's RGB.
    ColorSum,
    /// Blend the fog colour in by the fog factor of this equation.
    Fog(FogMode),
    /// Multiply alpha by the coverage of an antialiased primitive.
    Coverage,
    /// The alpha test with this function against [`FragmentState::alpha_ref`].
    AlphaTest(CompareFunc),
    /// The depth test with these pass bits (less, equal, greater) and write flag.
    DepthTest {
        /// Bit 0: pass when less, bit 1: when equal, bit 2: when greater.
        pass: u8,
        /// Write the depth of passing fragments.
        write: bool,
    },
    /// The stencil test with its updates, then the depth test (if `depth`)
    /// with these pass bits and write flag; the stencil operation of each
    /// outcome (stencil fail, depth fail, depth pass) is applied.
    StencilDepth {
        /// The depth test runs.
        depth: bool,
        /// The depth test's pass bits (see `DepthTest`).
        pass: u8,
        /// Write the depth of passing fragments.
        write: bool,
    },
    /// Count the fragments left (occlusion query).
    Count,
    /// Pack and store the colour through the colour mask.
    Store,
    /// Blend with the destination, then pack and store.
    BlendStore(Blend),
    /// Pack, combine with the destination by the logic op, store.
    LogicStore(LogicOp),
}

/// The fixed stage sequences compiled as straight-line code (the general
/// path interprets the stage list).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fast {
    /// Shade and store.
    Plain,
    /// Early depth test (writing or not), shade, store (if the colour mask writes).
    Depth,
    /// Shade, alpha test, late depth test (if any), store (if the colour mask writes).
    Alpha {
        /// A depth test runs.
        depth: bool,
    },
}

/// The stages of a key, in order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Pipeline {
    stages: [Stage; 12],
    len: u8,
    /// The fast path that does exactly these stages, if there is one.
    pub fast: Option<Fast>,
    /// The stage list kills every fragment (a NEVER test) or writes nothing.
    pub nothing: bool,
    /// The stage list is one `StencilDepth` (no colour written, no alpha
    /// test, no count): triangles draw it with [`stencil_only`], without
    /// groups or shading (stencil volumes).
    pub stencil_only: bool,
    alpha_func: CompareFunc,
    depth_pass: u8,
    depth_write: bool,
}

/// The pass bits of a comparison: bit 0 less, bit 1 equal, bit 2 greater.
pub fn pass_bits(f: CompareFunc) -> u8 {
    match f {
        CompareFunc::Never => 0b000,
        CompareFunc::Less => 0b001,
        CompareFunc::Equal => 0b010,
        CompareFunc::Lequal => 0b011,
        CompareFunc::Greater => 0b100,
        CompareFunc::Notequal => 0b101,
        CompareFunc::Gequal => 0b110,
        CompareFunc::Always => 0b111,
    }
}

impl Pipeline {
    /// Compiles the stage list of `key` (strength-reduced).
    pub fn compile(key: &FragmentKey) -> Pipeline {
        let mut stages = [Stage::Store; 12];
        let mut len = 0;
        let mut push = |s: Stage| {
            stages[len] = s;
            len += 1;
        };
        let alpha = key.alpha_func.filter(|&f| f != CompareFunc::Always);
        let depth = key.depth_func.map(pass_bits).filter(|&p| p != 0b111 || key.depth_write);
        // A failing depth test still updates the stencil buffer.
        let never = alpha == Some(CompareFunc::Never) || (depth == Some(0) && !key.stencil);
        let depth_stage = if key.stencil {
            Some(Stage::StencilDepth { depth: depth.is_some(), pass: depth.unwrap_or(0b111), write: depth.is_some() && key.depth_write })
        } else {
            depth.map(|pass| Stage::DepthTest { pass, write: key.depth_write })
        };
        // Early depth when nothing before it can kill a fragment.
        let early = alpha.is_none();
        if early {
            depth_stage.into_iter().for_each(&mut push);
        }
        // The colour is computed only when something reads it: the alpha
        // test or the store (a stencil or depth-only pass shades nothing).
        let writes_color = key.color_mask != 0;
        let shades = writes_color || alpha.is_some();
        if shades {
            push(Stage::Shade);
        }
        if key.phong && shades {
            push(Stage::Light);
        }
        let texture = key.texture && key.layout.tex.iter().any(|&n| n > 0);
        if texture && shades {
            push(Stage::Texture);
        }
        if key.color_sum && key.layout.secondary && shades {
            push(Stage::ColorSum);
        }
        if let Some(m) = key.fog.filter(|_| key.layout.fog && shades) {
            push(Stage::Fog(m));
        }
        if key.coverage && shades {
            push(Stage::Coverage);
        }
        let colour_stages = key.phong || key.color_sum || key.fog.is_some() || texture || key.coverage;
        if let Some(f) = alpha {
            push(Stage::AlphaTest(f));
        }
        if !early {
            depth_stage.into_iter().for_each(&mut push);
        }
        // The occlusion count: fragments that passed every test.
        if key.count {
            push(Stage::Count);
        }
        if writes_color {
            push(match (key.logic_op, key.blend) {
                (Some(op), _) => Stage::LogicStore(op),
                (None, Some(b)) => Stage::BlendStore(b),
                (None, None) => Stage::Store,
            });
        }
        let fast = match (alpha, depth) {
            _ if colour_stages || key.stencil || key.blend.is_some() || key.logic_op.is_some() || key.count => None,
            (None, None) => Some(Fast::Plain),
            (None, Some(_)) => Some(Fast::Depth),
            (Some(_), d) => Some(Fast::Alpha { depth: d.is_some() }),
        };
        // Without a colour write or a depth write, nothing is written.
        let depth_write = depth.is_some() && key.depth_write;
        let nothing = never || (!writes_color && !depth_write && !key.stencil && !key.count);
        let stencil_only = key.stencil && !writes_color && alpha.is_none() && !key.count && len == 1;
        Pipeline { stages, len: len as u8, fast, nothing, stencil_only, alpha_func: alpha.unwrap_or(CompareFunc::Always), depth_pass: depth.unwrap_or(0b111), depth_write }
    }

    /// The stages, in order.
    pub fn stages(&self) -> &[Stage] {
        &self.stages[..self.len as usize]
    }
}

/// The fragment state of queued commands: the key, its compiled pipeline and
/// the values the stages read. Immutable once made and shared as an `Arc`
/// (later texture images will be `Arc`s in here, copy-on-write in the context).
#[derive(Clone, Debug, PartialEq)]
pub struct FragmentState {
    /// The key the pipeline was compiled from.
    pub key: FragmentKey,
    /// Half-open window rectangle `[x0, y0, x1, y1)`: window ∩ scissor.
    pub bounds: [i32; 4],
    /// The alpha test reference, in [0, 255] scale (the [0, 1] value times 255).
    pub alpha_ref: f32,
    /// Fog: the colour RGB in [0, 255] scale and the equation's constants.
    pub fog: FogParams,
    /// The lights and materials of per-fragment lighting (with `key.phong`).
    pub light: Option<Arc<LightSetup>>,
    /// The texturing units (with `key.texture`).
    pub units: Vec<UnitStage>,
    /// The window height is odd (the 2x2 quads of the level of detail
    /// pair rows as Mesa's top-down framebuffer does).
    pub quad_odd: bool,
    /// The stencil state of front- and back-facing fragments (with `key.stencil`).
    pub stencil: [StencilSide; 2],
    /// The blend colour in [0, 1] (with `key.blend`).
    pub blend_color: [f32; 4],
    /// The active occlusion query's counter (with `key.count`).
    pub counter: Option<crate::query::Counter>,
    /// The compiled stages.
    pub pipeline: Pipeline,
}

/// The stencil test and operations of one facing, for an 8-bit buffer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StencilSide {
    /// The comparison's pass bits of `reference FUNC stored` (see [`pass_bits`]).
    pub pass: u8,
    /// The reference, masked by `value_mask`.
    pub reference: u8,
    /// The unmasked reference (what GL_REPLACE writes).
    pub replace: u8,
    /// The value mask.
    pub value_mask: u8,
    /// The write mask.
    pub write_mask: u8,
    /// Operations on stencil fail, depth fail, depth pass.
    pub ops: [StencilOp; 3],
}

impl Default for StencilSide {
    fn default() -> StencilSide {
        StencilSide { pass: 0b111, reference: 0, replace: 0, value_mask: 0xff, write_mask: 0xff, ops: [StencilOp::Keep; 3] }
    }
}

/// The values of the fog stage.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FogParams {
    /// The fog colour's RGB, in [0, 255] scale.
    pub color: [f32; 3],
    /// GL_FOG_DENSITY.
    pub density: f32,
    /// GL_FOG_END.
    pub end: f32,
    /// 1 / (end - start) of the linear equation.
    pub inv_range: f32,
}

/// The values a fragment state is made of besides its key.
#[derive(Clone, Debug, Default)]
pub struct FragmentValues {
    /// Window ∩ scissor, `[x0, y0, x1, y1)`.
    pub bounds: [i32; 4],
    /// The alpha reference in [0, 1].
    pub alpha_ref: f32,
    /// Fog values.
    pub fog: FogParams,
    /// Per-fragment lighting's lights and materials.
    pub light: Option<Arc<LightSetup>>,
    /// The texturing units.
    pub units: Vec<UnitStage>,
    /// The window height is odd.
    pub quad_odd: bool,
    /// Front and back stencil state.
    pub stencil: [StencilSide; 2],
    /// The blend colour in [0, 1].
    pub blend_color: [f32; 4],
    /// The active occlusion query's counter.
    pub counter: Option<crate::query::Counter>,
}

impl FragmentState {
    /// The state for `key` with these values.
    pub fn new(key: FragmentKey, bounds: [i32; 4], alpha_ref: f32) -> Arc<FragmentState> {
        FragmentState::with(key, FragmentValues { bounds, alpha_ref, ..Default::default() })
    }

    /// The state for `key` with the values `v`.
    pub fn with(key: FragmentKey, v: FragmentValues) -> Arc<FragmentState> {
        let light = if key.phong { v.light } else { None };
        let fog = if key.fog.is_some() { v.fog } else { FogParams::default() };
        let units = if key.texture { v.units } else { Vec::new() };
        // Without the stencil test only the write mask is read (stencil pixel rectangles).
        let stencil = if key.stencil { v.stencil } else { v.stencil.map(|s| StencilSide { write_mask: s.write_mask, ..Default::default() }) };
        let blend_color = if key.blend.is_some() { v.blend_color } else { [0.0; 4] };
        let counter = if key.count { v.counter } else { None };
        let pipeline = Pipeline::compile(&key);
        Arc::new(FragmentState { key, bounds: v.bounds, alpha_ref: v.alpha_ref * 255.0, fog, light, units, quad_odd: v.quad_odd, stencil, blend_color, counter, pipeline })
    }

    /// Whether no fragment can change the framebuffer (empty bounds, or a
    /// pipeline that writes nothing).
    pub fn is_empty(&self) -> bool {
        self.bounds[0] >= self.bounds[2] || self.bounds[1] >= self.bounds[3] || self.pipeline.nothing
    }

    /// `bounds` limited to the rows of band `t`.
    pub fn band_bounds(&self, t: &Target) -> [i32; 4] {
        let b = self.bounds;
        [b[0].max(0), b[1].max(t.y0), b[2].min(t.width as i32), b[3].min(t.y1)]
    }

    /// Runs the pipeline on group `g` at `at` of band `t`; `shade` fills the
    /// group's attributes when the pipeline reaches its Shade stage.
    #[inline(always)]
    pub fn run<S: Simd>(&self, s: S, t: &mut Target, at: &Addr, g: &mut Group<S>, shade: &impl Shade<S>) {
        let p = &self.pipeline;
        match p.fast {
            Some(Fast::Plain) => {
                shade.shade(s, g);
                store(s, t, at, g, self.key.color_mask);
            }
            Some(Fast::Depth) => {
                if !depth_test(s, t, at, g, p.depth_pass, p.depth_write) {
                    return;
                }
                if self.key.color_mask != 0 {
                    shade.shade(s, g);
                    store(s, t, at, g, self.key.color_mask);
                }
            }
            Some(Fast::Alpha { depth }) => {
                shade.shade(s, g);
                if !alpha_test(s, g, p.alpha_func, self.alpha_ref) {
                    return;
                }
                if depth && !depth_test(s, t, at, g, p.depth_pass, p.depth_write) {
                    return;
                }
                if self.key.color_mask != 0 {
                    store(s, t, at, g, self.key.color_mask);
                }
            }
            None => self.run_stages(s, t, at, g, shade),
        }
    }

    /// The general path: the stage list, interpreted.
    #[inline(always)]
    fn run_stages<S: Simd>(&self, s: S, t: &mut Target, at: &Addr, g: &mut Group<S>, shade: &impl Shade<S>) {
        for st in self.pipeline.stages() {
            match *st {
                Stage::Shade => shade.shade(s, g),
                Stage::Light => {
                    if let Some(l) = &self.light {
                        light_stage(s, g, l, self.key.layout, self.key.color_sum);
                    }
                }
                Stage::Texture => crate::texture::env::texture_stage(s, g, &self.units, self.quad_odd),
                Stage::ColorSum => color_sum(s, g, self.key.layout.secondary_at()),
                Stage::Fog(m) => fog_stage(s, g, m, &self.fog, self.key.layout.fog_at()),
                Stage::Coverage => g.color[3] = g.color[3] * g.cov,
                Stage::AlphaTest(f) => {
                    if !alpha_test(s, g, f, self.alpha_ref) {
                        return;
                    }
                }
                Stage::DepthTest { pass, write } => {
                    if !depth_test(s, t, at, g, pass, write) {
                        return;
                    }
                }
                Stage::StencilDepth { depth, pass, write } => {
                    if !stencil_depth(s, t, at, g, &self.stencil[g.back as usize], depth, pass, write) {
                        return;
                    }
                }
                Stage::Count => {
                    if let Some(c) = &self.counter {
                        let m = s.to_i(g.mask);
                        c.add(m.iter().filter(|&&v| v != 0).count() as u64);
                    }
                }
                Stage::Store => store(s, t, at, g, self.key.color_mask),
                Stage::BlendStore(b) => blend_store(s, t, at, g, &b, &self.blend_color, self.key.color_mask),
                Stage::LogicStore(op) => logic_store(s, t, at, g, op, self.key.color_mask),
            }
        }
    }
}

/// Fills the attributes of a group: what a rasterizer gives the pipeline
/// to call at its Shade stage (a trait, not a closure, so that it inlines
/// into the SIMD entry point; see [`super::simd`]).
pub trait Shade<S: Simd> {
    /// Fills `g`'s attributes.
    fn shade(&self, s: S, g: &mut Group<S>);
}

/// Up to 8 fragments of one primitive.
#[derive(Clone, Copy, Debug)]
pub struct Group<S: Simd> {
    /// Coverage: lanes that hold a live fragment.
    pub mask: S::I,
    /// Window depth in depth-buffer units (set when the key has a depth test).
    pub z: S::I,
    /// 1/w (for texturing, later).
    pub inv_w: S::F,
    /// Primary colour R, G, B, A in [0, 255] scale.
    pub color: [S::F; 4],
    /// The varyings of the key's layout (the secondary colour in [0, 1]).
    pub var: [S::F; MAX_VARYINGS],
    /// The fragments belong to a back-facing polygon.
    pub back: bool,
    /// The varyings' derivatives along x and y as their primitive's planes
    /// give them (of the values divided by w when `persp`); set for the
    /// texture coordinates, zero for points.
    pub grad: [[f32; 2]; MAX_VARYINGS],
    /// The planes are of the varyings divided by w (perspective-correct).
    pub persp: bool,
    /// Window x of lane 0 (the lanes are consecutive pixels of row `py`)
    /// when `grad` is set.
    pub px: i32,
    /// Window y of the lanes.
    pub py: i32,
    /// The lanes' coverage in [0, 1] when the key has [`Stage::Coverage`]
    /// (set by every rasterizer before it runs the pipeline).
    pub cov: S::F,
}

impl<S: Simd> Group<S> {
    /// A group with coverage `mask` and depths `z`.
    #[inline(always)]
    pub fn new(s: S, mask: S::I, z: S::I) -> Group<S> {
        let zero = s.splat(0.0);
        Group { mask, z, inv_w: zero, color: [zero; 4], var: [zero; MAX_VARYINGS], back: false, grad: [[0.0; 2]; MAX_VARYINGS], persp: false, px: 0, py: 0, cov: s.splat(1.0) }
    }
}

/// The colour sum (§3.9): the secondary colour's RGB (in [0, 1], at `at`
/// of the varyings) added to the primary's. The sum is not clamped here:
/// both Mesa drivers fog the unclamped sum and clamp only when the colour
/// is stored (measured: primary red 1 + specular 0.3, fogged by half with a
/// fog red of 0.75, stores 255, not 223).
#[inline(always)]
fn color_sum<S: Simd>(s: S, g: &mut Group<S>, at: usize) {
    let k = s.splat(255.0);
    for c in 0..3 {
        g.color[c] = g.color[c] + g.var[at + c] * k;
    }
}

/// The fog factor of each lane for distance `c` (§3.10), clamped to [0, 1].
/// Lane by lane in scalar code, so every SIMD level gives the same bits.
#[inline(always)]
pub fn fog_factor(mode: FogMode, p: &FogParams, c: f32) -> f32 {
    let f = match mode {
        FogMode::Linear => (p.end - c) * p.inv_range,
        FogMode::Exp => (-(p.density * c)).exp(),
        FogMode::Exp2 => {
            let d = p.density * c;
            (-(d * d)).exp()
        }
    };
    if f > 0.0 {
        f.min(1.0)
    } else {
        0.0
    }
}

/// Fog (§3.10): C = f C + (1 - f) C_fog on RGB, with f from the fog
/// coordinate at `at` of the varyings.
#[inline(always)]
fn fog_stage<S: Simd>(s: S, g: &mut Group<S>, mode: FogMode, p: &FogParams, at: usize) {
    let f = match mode {
        FogMode::Linear => {
            // Straight SIMD: the same operations on every level.
            let f = (s.splat(p.end) - g.var[at]) * s.splat(p.inv_range);
            s.max(s.min(f, s.splat(1.0)), s.splat(0.0))
        }
        _ => {
            let c = s.to_f(g.var[at]);
            s.set_f(c.map(|c| fog_factor(mode, p, c)))
        }
    };
    let one = s.splat(1.0);
    for c in 0..3 {
        g.color[c] = g.color[c] * f + s.splat(p.color[c]) * (one - f);
    }
}

/// Per-fragment lighting (GL_PHONG_WIN): the lighting equation of the
/// vertex stage, evaluated per lane from the interpolated normal and eye
/// position (normalized here), and for colour material the interpolated
/// colour. With a separate specular colour (and colour sum) the specular
/// part goes to the secondary colour.
#[inline(always)]
fn light_stage<S: Simd>(s: S, g: &mut Group<S>, l: &LightSetup, layout: Layout, color_sum: bool) {
    let at = layout.phong_at();
    let v = &g.var;
    // The interpolated normal, renormalized (and negated for a back face).
    let (nx, ny, nz) = (v[at], v[at + 1], v[at + 2]);
    let zero = s.splat(0.0);
    let len = s.sqrt(nx * nx + ny * ny + nz * nz);
    // Only two-sided lighting lights back faces differently.
    let back = g.back && l.two_side;
    let r = s.select_f(s.lt(zero, len), s.splat(if back { -1.0 } else { 1.0 }) / len, zero);
    let n = [nx * r, ny * r, nz * r];
    let eye = [v[at + 3], v[at + 4], v[at + 5]];
    let inv = s.splat(1.0 / 255.0);
    let col = [g.color[0] * inv, g.color[1] * inv, g.color[2] * inv, g.color[3] * inv];
    let (p, sp) = l.eval8(s, back as usize, &n, &eye, &col);
    let (one, k255) = (s.splat(1.0), s.splat(255.0));
    let clamp = |x: S::F| s.max(s.min(x, one), zero);
    for k in 0..4 {
        g.color[k] = clamp(p[k]) * k255;
    }
    if color_sum && layout.secondary {
        for k in 0..3 {
            g.var[layout.secondary_at() + k] = clamp(sp[k]);
        }
    }
}

/// Where a group's lanes are in the band: `n` consecutive pixels from
/// `base`, or `n` pixels at `idx`. Lanes `n..8` must be outside the mask.
#[derive(Clone, Copy, Debug)]
pub enum Addr {
    /// Pixels `base..base + n` of the band's planes.
    Span {
        /// Index of the first pixel.
        base: usize,
        /// Number of lanes used (1..=8).
        n: usize,
    },
    /// Pixels `idx[0..n]` (distinct) of the band's planes.
    Gather {
        /// Pixel indices.
        idx: [u32; 8],
        /// Number of lanes used (1..=8).
        n: usize,
    },
}

// Lane-by-lane copies of at most 8 elements, not memcpy calls.
#[allow(clippy::manual_memcpy)]
#[inline(always)]
fn load<S: Simd>(s: S, plane: &[u32], at: &Addr) -> S::I {
    match *at {
        // A short span inside the band still loads 8 lanes (the lanes past
        // the span are outside the mask and are stored back unchanged).
        Addr::Span { base, .. } if base + 8 <= plane.len() => s.load(&plane[base..base + 8]),
        Addr::Span { base, n } => {
            let mut a = [0u32; 8];
            for j in 0..n {
                a[j] = plane[base + j];
            }
            s.set_i(a)
        }
        Addr::Gather { idx, n } => {
            let mut a = [0u32; 8];
            for j in 0..n {
                a[j] = plane[idx[j] as usize];
            }
            s.set_i(a)
        }
    }
}

/// Stores lanes loaded by [`load`] and changed only inside the group's mask.
#[allow(clippy::manual_memcpy)]
#[inline(always)]
fn store_lanes<S: Simd>(s: S, plane: &mut [u32], at: &Addr, v: S::I) {
    match *at {
        Addr::Span { base, .. } if base + 8 <= plane.len() => s.store(&mut plane[base..base + 8], v),
        Addr::Span { base, n } => {
            let a = s.to_i(v);
            for j in 0..n {
                plane[base + j] = a[j];
            }
        }
        Addr::Gather { idx, n } => {
            let a = s.to_i(v);
            for j in 0..n {
                plane[idx[j] as usize] = a[j];
            }
        }
    }
}

/// The alpha test (§4.1.4); false when no fragment is left.
#[inline(always)]
fn alpha_test<S: Simd>(s: S, g: &mut Group<S>, f: CompareFunc, reference: f32) -> bool {
    let (a, r) = (g.color[3], s.splat(reference));
    let all = s.splat_i(u32::MAX);
    let pass = match f {
        CompareFunc::Never => s.splat_i(0),
        CompareFunc::Less => s.lt(a, r),
        CompareFunc::Equal => s.eq(a, r),
        CompareFunc::Lequal => s.le(a, r),
        CompareFunc::Greater => s.lt(r, a),
        CompareFunc::Notequal => s.andnot(s.eq(a, r), all),
        CompareFunc::Gequal => s.le(r, a),
        CompareFunc::Always => all,
    };
    g.mask = g.mask & pass;
    s.any(g.mask)
}

/// The depth test (§4.1.6) with its write; false when no fragment is left.
#[inline(always)]
fn depth_test<S: Simd>(s: S, t: &mut Target, at: &Addr, g: &mut Group<S>, pass: u8, write: bool) -> bool {
    let d = load(s, t.depth, at);
    let bit = |b: u8| s.splat_i(if pass & b != 0 { u32::MAX } else { 0 });
    let p = (s.lt_u(g.z, d) & bit(1)) | (s.eq_i(g.z, d) & bit(2)) | (s.lt_u(d, g.z) & bit(4));
    g.mask = g.mask & p;
    if !s.any(g.mask) {
        return false;
    }
    if write {
        store_lanes(s, t.depth, at, s.select(g.mask, g.z, d));
    }
    true
}

/// A colour in [0, 255] scale packed to RGBA8 (clamped, rounded to nearest even).
#[inline(always)]
fn pack<S: Simd>(s: S, c: &[S::F; 4]) -> S::I {
    let (r, gr, b, a) = (s.round_u8(c[0]), s.round_u8(c[1]), s.round_u8(c[2]), s.round_u8(c[3]));
    r | s.shl(gr, 8) | s.shl(b, 16) | s.shl(a, 24)
}

/// Packs the colour to RGBA8 and writes it through `color_mask`.
#[inline(always)]
fn store<S: Simd>(s: S, t: &mut Target, at: &Addr, g: &Group<S>, color_mask: u32) {
    let px = pack(s, &g.color);
    let m = g.mask & s.splat_i(color_mask);
    let dst = load(s, t.color, at);
    store_lanes(s, t.color, at, s.select(m, px, dst));
}

/// Loads the stencil values of the group's pixels (lanes past the group read 0).
#[allow(clippy::manual_memcpy)]
#[inline(always)]
fn load_stencil<S: Simd>(s: S, plane: &[u8], at: &Addr) -> S::I {
    let mut a = [0u8; 8];
    match *at {
        Addr::Span { base, .. } if base + 8 <= plane.len() => a.copy_from_slice(&plane[base..base + 8]),
        Addr::Span { base, n } => {
            for j in 0..n {
                a[j] = plane[base + j];
            }
        }
        Addr::Gather { idx, n } => {
            for j in 0..n {
                a[j] = plane[idx[j] as usize];
            }
        }
    }
    s.load_u8(a)
}

/// Stores stencil values loaded by [`load_stencil`] (changed only inside the mask).
#[allow(clippy::manual_memcpy)]
#[inline(always)]
fn store_stencil<S: Simd>(s: S, plane: &mut [u8], at: &Addr, v: S::I) {
    let a = s.store_u8(v);
    match *at {
        Addr::Span { base, .. } if base + 8 <= plane.len() => plane[base..base + 8].copy_from_slice(&a),
        Addr::Span { base, n } => {
            for j in 0..n {
                plane[base + j] = a[j];
            }
        }
        Addr::Gather { idx, n } => {
            for j in 0..n {
                plane[idx[j] as usize] = a[j];
            }
        }
    }
}

/// Lanes where `a FUNC b` holds for the pass bits of a comparison.
#[inline(always)]
fn compare_u<S: Simd>(s: S, a: S::I, b: S::I, pass: u8) -> S::I {
    let bit = |k: u8| if pass & k != 0 { u32::MAX } else { 0 };
    (s.lt_u(a, b) & s.splat_i(bit(1))) | (s.eq_i(a, b) & s.splat_i(bit(2))) | (s.lt_u(b, a) & s.splat_i(bit(4)))
}

/// A stencil operation on 8-bit values `v` (§4.1.5).
#[inline(always)]
fn stencil_op<S: Simd>(s: S, op: StencilOp, v: S::I, replace: u8) -> S::I {
    let (one, ff, all) = (s.splat_i(1), s.splat_i(0xff), s.splat_i(u32::MAX));
    match op {
        StencilOp::Keep => v,
        StencilOp::Zero => s.splat_i(0),
        StencilOp::Replace => s.splat_i(replace as u32),
        // Saturating: add 1 unless 255, add -1 unless 0.
        StencilOp::Incr => s.add_i(v, s.andnot(s.eq_i(v, ff), one)),
        StencilOp::Decr => s.add_i(v, s.andnot(s.eq_i(v, s.splat_i(0)), all)),
        StencilOp::Invert => s.andnot(v, ff),
        StencilOp::IncrWrap => s.add_i(v, one) & ff,
        StencilOp::DecrWrap => s.add_i(v, all) & ff,
    }
}

/// The stencil test (§4.1.5) and, for the fragments that pass it, the depth
/// test (§4.1.6, when `depth`) with its write; each outcome's stencil
/// operation is written through the write mask. False when no fragment is left.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn stencil_depth<S: Simd>(s: S, t: &mut Target, at: &Addr, g: &mut Group<S>, st: &StencilSide, depth: bool, pass: u8, write: bool) -> bool {
    let old = load_stencil(s, t.stencil, at);
    let masked = old & s.splat_i(st.value_mask as u32);
    let spass = g.mask & compare_u(s, s.splat_i(st.reference as u32), masked, st.pass);
    let sfail = s.andnot(spass, g.mask);
    let (zpass, zfail) = if depth {
        let d = load(s, t.depth, at);
        let dp = spass & compare_u(s, g.z, d, pass);
        if write && s.any(dp) {
            store_lanes(s, t.depth, at, s.select(dp, g.z, d));
        }
        (dp, s.andnot(dp, spass))
    } else {
        (spass, s.splat_i(0))
    };
    if st.write_mask != 0 {
        let (mut new, mut changed) = (old, false);
        // Unrolled: an array of (mask, op) pairs would go through memory.
        if st.ops[0] != StencilOp::Keep && s.any(sfail) {
            new = s.select(sfail, stencil_op(s, st.ops[0], old, st.replace), new);
            changed = true;
        }
        if st.ops[1] != StencilOp::Keep && s.any(zfail) {
            new = s.select(zfail, stencil_op(s, st.ops[1], old, st.replace), new);
            changed = true;
        }
        if st.ops[2] != StencilOp::Keep && s.any(zpass) {
            new = s.select(zpass, stencil_op(s, st.ops[2], old, st.replace), new);
            changed = true;
        }
        if changed {
            let wm = s.splat_i(st.write_mask as u32);
            store_stencil(s, t.stencil, at, s.andnot(wm, old) | (new & wm));
        }
    }
    g.mask = zpass;
    s.any(zpass)
}

/// The pipeline of a stencil-only key ([`Pipeline::stencil_only`]: the
/// stage `StencilDepth { depth, pass, write }`) on the `n` pixels from `base`
/// with coverage `mask` and depths `z`, with the stencil state `st` of their
/// facing. `P` is the depth test's pass bits when known at compile time, or
/// 0xff to use `pass`. When the stencil test always passes and fragments
/// that fail the depth test keep their stencil value (z-pass volumes), the
/// depth test runs first and groups it rejects never touch the stencil
/// buffer; otherwise this is [`stencil_depth`] (through `g`). The results
/// are those of the stage either way.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub fn stencil_only<S: Simd, const P: u8>(s: S, t: &mut Target, base: usize, n: usize, mask: S::I, z: S::I, st: &StencilSide, depth: bool, pass: u8, write: bool, g: &mut Group<S>) {
    let at = Addr::Span { base, n };
    let pass = if P == 0xff { pass } else { P };
    if st.pass != 0b111 || st.ops[1] != StencilOp::Keep {
        g.mask = mask;
        g.z = z;
        stencil_depth(s, t, &at, g, st, depth, pass, write);
        return;
    }
    let dp = if depth {
        let d = load(s, t.depth, &at);
        let dp = mask & compare_u(s, z, d, pass);
        if !s.any(dp) {
            return;
        }
        if write {
            store_lanes(s, t.depth, &at, s.select(dp, z, d));
        }
        dp
    } else {
        mask
    };
    if st.write_mask != 0 && st.ops[2] != StencilOp::Keep {
        let old = load_stencil(s, t.stencil, &at);
        let new = s.select(dp, stencil_op(s, st.ops[2], old, st.replace), old);
        let wm = s.splat_i(st.write_mask as u32);
        store_stencil(s, t.stencil, &at, s.andnot(wm, old) | (new & wm));
    }
}

/// The destination colour of the group's pixels, R, G, B, A in [0, 1].
#[inline(always)]
fn load_dst<S: Simd>(s: S, dst: S::I) -> [S::F; 4] {
    let (ff, k) = (s.splat_i(0xff), s.splat(1.0 / 255.0));
    [s.cvt_i(dst & ff) * k, s.cvt_i(s.shr(dst, 8) & ff) * k, s.cvt_i(s.shr(dst, 16) & ff) * k, s.cvt_i(s.shr(dst, 24)) * k]
}

/// One blend factor for channel `c` (3: alpha) from table 4.2.
#[inline(always)]
fn blend_factor<S: Simd>(s: S, f: BlendFactor, c: usize, src: &[S::F; 4], dst: &[S::F; 4], constant: &[f32; 4]) -> S::F {
    let one = s.splat(1.0);
    match f {
        BlendFactor::Zero => s.splat(0.0),
        BlendFactor::One => one,
        BlendFactor::SrcColor => src[c],
        BlendFactor::OneMinusSrcColor => one - src[c],
        BlendFactor::DstColor => dst[c],
        BlendFactor::OneMinusDstColor => one - dst[c],
        BlendFactor::SrcAlpha => src[3],
        BlendFactor::OneMinusSrcAlpha => one - src[3],
        BlendFactor::DstAlpha => dst[3],
        BlendFactor::OneMinusDstAlpha => one - dst[3],
        BlendFactor::ConstantColor => s.splat(constant[c]),
        BlendFactor::OneMinusConstantColor => s.splat(1.0 - constant[c]),
        BlendFactor::ConstantAlpha => s.splat(constant[3]),
        BlendFactor::OneMinusConstantAlpha => s.splat(1.0 - constant[3]),
        BlendFactor::SrcAlphaSaturate if c == 3 => one,
        BlendFactor::SrcAlphaSaturate => s.min(src[3], one - dst[3]),
    }
}

/// Blending (§4.1.7) of the group's colour with the destination, then the
/// store through `color_mask`. In floating point on [0, 1] values as
/// softpipe does: the source clamped to [0, 1] (the colour sum and fog
/// leave it unclamped), the destination's bytes divided by 255, the result
/// clamped and rounded when packed.
#[inline(always)]
fn blend_store<S: Simd>(s: S, t: &mut Target, at: &Addr, g: &Group<S>, b: &Blend, constant: &[f32; 4], color_mask: u32) {
    let dst_px = load(s, t.color, at);
    let (zero, one, inv) = (s.splat(0.0), s.splat(1.0), s.splat(1.0 / 255.0));
    let mut src = g.color;
    for c in &mut src {
        *c = s.max(s.min(*c * inv, one), zero);
    }
    let dst = load_dst(s, dst_px);
    let k = s.splat(255.0);
    let mut out = g.color;
    for c in 0..4 {
        let (sf, df, eq) = if c < 3 { (b.src_rgb, b.dst_rgb, b.eq_rgb) } else { (b.src_alpha, b.dst_alpha, b.eq_alpha) };
        let v = match eq {
            BlendEquation::Min => s.min(src[c], dst[c]),
            BlendEquation::Max => s.max(src[c], dst[c]),
            _ => {
                let sv = src[c] * blend_factor(s, sf, c, &src, &dst, constant);
                let dv = dst[c] * blend_factor(s, df, c, &src, &dst, constant);
                match eq {
                    BlendEquation::Subtract => sv - dv,
                    BlendEquation::ReverseSubtract => dv - sv,
                    _ => sv + dv,
                }
            }
        };
        out[c] = v * k;
    }
    let px = pack(s, &out);
    let m = g.mask & s.splat_i(color_mask);
    store_lanes(s, t.color, at, s.select(m, px, dst_px));
}

/// The logic op (§4.1.10) of the packed colour with the destination, then
/// the store through `color_mask`.
#[inline(always)]
fn logic_store<S: Simd>(s: S, t: &mut Target, at: &Addr, g: &Group<S>, op: LogicOp, color_mask: u32) {
    let src = pack(s, &g.color);
    let dst = load(s, t.color, at);
    let all = s.splat_i(u32::MAX);
    let xor = s.andnot(src & dst, src | dst);
    let v = match op {
        LogicOp::Clear => s.splat_i(0),
        LogicOp::And => src & dst,
        LogicOp::AndReverse => s.andnot(dst, src),
        LogicOp::Copy => src,
        LogicOp::AndInverted => s.andnot(src, dst),
        LogicOp::Noop => dst,
        LogicOp::Xor => xor,
        LogicOp::Or => src | dst,
        LogicOp::Nor => s.andnot(src | dst, all),
        LogicOp::Equiv => s.andnot(xor, all),
        LogicOp::Invert => s.andnot(dst, all),
        LogicOp::OrReverse => src | s.andnot(dst, all),
        LogicOp::CopyInverted => s.andnot(src, all),
        LogicOp::OrInverted => s.andnot(src, all) | dst,
        LogicOp::Nand => s.andnot(src & dst, all),
        LogicOp::Set => all,
    };
    let m = g.mask & s.splat_i(color_mask);
    store_lanes(s, t.color, at, s.select(m, v, dst));
}

/// What the rasterizers of one band job reuse from primitive to primitive:
/// the group they fill (its varyings are many vectors, zeroed once per job
/// rather than per primitive) and the collector of single fragments.
pub struct Scratch<S: Simd> {
    /// The group of a triangle span.
    pub g: Group<S>,
    /// The collector of line and point fragments.
    pub gather: Gatherer<S>,
    /// The varyings' planes of the triangle being drawn (a0, dx, dy each).
    pub planes: [f32; 3 * super::MAX_VARYINGS],
}

impl<S: Simd> Scratch<S> {
    /// Fresh scratch space.
    #[inline(always)]
    pub fn new(s: S) -> Scratch<S> {
        let zero = s.splat_i(0);
        Scratch { g: Group::new(s, zero, zero), gather: Gatherer::new(s), planes: [0.0; 3 * super::MAX_VARYINGS] }
    }
}

/// Collects single fragments (of lines and points) into gathered groups.
pub struct Gatherer<S: Simd> {
    s: S,
    n: usize,
    idx: [u32; 8],
    z: [u32; 8],
    lanes: GatherLanes,
    g: Group<S>,
}

/// The attributes of the fragments a [`Gatherer`] collected.
struct GatherLanes {
    color: [[f32; 8]; 4],
    inv_w: [f32; 8],
    /// Varyings collected (the first `nv`).
    nv: usize,
    var: [[f32; 8]; MAX_VARYINGS],
    back: bool,
    /// Coverage of antialiased fragments.
    cov: [f32; 8],
}

impl<S: Simd> Gatherer<S> {
    /// An empty collection (see [`Gatherer::start`]).
    #[inline(always)]
    pub fn new(s: S) -> Gatherer<S> {
        let zero = s.splat_i(0);
        let lanes = GatherLanes { color: [[0.0; 8]; 4], inv_w: [0.0; 8], nv: 0, var: [[0.0; 8]; MAX_VARYINGS], back: false, cov: [1.0; 8] };
        Gatherer { s, n: 0, idx: [0; 8], z: [0; 8], lanes, g: Group::new(s, zero, zero) }
    }

    /// Starts collecting the fragments of a primitive with `nv` varyings,
    /// facing back or not (what was collected before must be flushed).
    #[inline(always)]
    pub fn start(&mut self, nv: usize, back: bool) {
        self.n = 0;
        self.lanes.nv = nv.min(MAX_VARYINGS);
        self.lanes.back = back;
    }

    /// Adds the fragment at pixel `idx` of the band (distinct from those
    /// collected since the last flush) with depth value `z`, colour
    /// `color` in [0, 255] scale, 1/w `inv_w` and varyings `var`.
    #[inline(always)]
    pub fn push(&mut self, st: &FragmentState, t: &mut Target, idx: usize, z: u32, color: [f32; 4], inv_w: f32, var: &[f32]) {
        self.push_covered(st, t, idx, z, color, inv_w, var, 1.0);
    }

    /// [`Gatherer::push`] of an antialiased fragment with coverage `cov`.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    pub fn push_covered(&mut self, st: &FragmentState, t: &mut Target, idx: usize, z: u32, color: [f32; 4], inv_w: f32, var: &[f32], cov: f32) {
        let j = self.n;
        self.lanes.cov[j] = cov;
        self.idx[j] = idx as u32;
        self.z[j] = z;
        let l = &mut self.lanes;
        for (lanes, c) in l.color.iter_mut().zip(color) {
            lanes[j] = c;
        }
        for (lanes, v) in l.var[..l.nv].iter_mut().zip(var) {
            lanes[j] = *v;
        }
        l.inv_w[j] = inv_w;
        self.n += 1;
        if self.n == 8 {
            self.flush(st, t);
        }
    }

    /// Runs the collected fragments through the pipeline.
    #[inline(always)]
    pub fn flush(&mut self, st: &FragmentState, t: &mut Target) {
        if self.n == 0 {
            return;
        }
        let s = self.s;
        self.g.mask = s.first(self.n);
        self.g.z = s.set_i(self.z);
        self.g.back = self.lanes.back;
        let at = Addr::Gather { idx: self.idx, n: self.n };
        st.run(s, t, &at, &mut self.g, &Lanes(&self.lanes));
        self.n = 0;
    }
}

/// [`GatherLanes`] as a [`Shade`].
struct Lanes<'a>(&'a GatherLanes);

impl<S: Simd> Shade<S> for Lanes<'_> {
    #[inline(always)]
    fn shade(&self, s: S, g: &mut Group<S>) {
        let l = self.0;
        let c = &l.color;
        g.color = [s.set_f(c[0]), s.set_f(c[1]), s.set_f(c[2]), s.set_f(c[3])];
        g.inv_w = s.set_f(l.inv_w);
        for k in 0..l.nv {
            g.var[k] = s.set_f(l.var[k]);
        }
        g.back = l.back;
        g.cov = s.set_f(l.cov);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::simd::{dispatch, Kernel, Level};

    /// xorshift, for reproducible random groups.
    struct Rng(u32);
    impl Rng {
        fn next(&mut self) -> u32 {
            let mut x = self.0;
            x ^= x << 13;
            x ^= x >> 17;
            x ^= x << 5;
            self.0 = x;
            x
        }
        fn below(&mut self, n: u32) -> u32 {
            self.next() % n
        }
        fn f(&mut self, lo: f32, hi: f32) -> f32 {
            lo + (hi - lo) * (self.next() >> 8) as f32 / 16777216.0
        }
    }

    const FUNCS: [CompareFunc; 8] = [
        CompareFunc::Never,
        CompareFunc::Less,
        CompareFunc::Equal,
        CompareFunc::Lequal,
        CompareFunc::Greater,
        CompareFunc::Notequal,
        CompareFunc::Gequal,
        CompareFunc::Always,
    ];

    /// One random case: a state, a group (span or gathered) and the planes.
    struct Case {
        st: Arc<FragmentState>,
        color: Vec<u32>,
        depth: Vec<u32>,
        zmax: u32,
        at: Addr,
        cover: [bool; 8],
        z0: f64,
        dz: f64,
        lanes_z: Option<[u32; 8]>,
        col: [[f32; 8]; 4],
        persp: Option<(f32, f32)>,
    }

    /// A case run by the fast path of its key (false) or the interpreted stage list (true).
    struct RunCase<'a>(&'a Case, bool);
    impl Kernel for RunCase<'_> {
        type Out = (Vec<u32>, Vec<u32>);
        fn run<S: Simd>(self, s: S) -> Self::Out {
            let c = self.0;
            let (mut color, mut depth) = (c.color.clone(), c.depth.clone());
            let mut t = Target { color: &mut color, depth: &mut depth, stencil: &mut [], y0: 0, y1: 4, width: 16, depth_max: c.zmax };
            let cover: [u32; 8] = c.cover.map(|b| if b { u32::MAX } else { 0 });
            let z = match c.lanes_z {
                Some(z) => s.set_i(z),
                None => s.depth_ramp(c.z0, c.dz, 3, c.zmax),
            };
            let mut g = Group::new(s, s.set_i(cover), z);
            if self.1 {
                c.st.run_stages(s, &mut t, &c.at, &mut g, &TestShade(c.col, c.persp));
            } else {
                c.st.run(s, &mut t, &c.at, &mut g, &TestShade(c.col, c.persp));
            }
            (color, depth)
        }
    }

    struct TestShade([[f32; 8]; 4], Option<(f32, f32)>);
    impl<S: Simd> Shade<S> for TestShade {
        fn shade(&self, s: S, g: &mut Group<S>) {
            let i = s.index(2);
            for k in 0..4 {
                let v = s.set_f(self.0[k]) + s.splat(1.5) * i;
                g.color[k] = match self.1 {
                    Some((iw, diw)) => v * (s.splat(1.0) / (s.splat(iw) + s.splat(diw) * i)),
                    None => v,
                };
            }
        }
    }

    fn random_case(r: &mut Rng) -> Case {
        let zmax = [0xffff, 0xff_ffff, u32::MAX][r.below(3) as usize];
        let key = FragmentKey {
            depth_func: (r.below(4) != 0).then(|| FUNCS[r.below(8) as usize]),
            depth_write: r.below(3) != 0,
            alpha_func: (r.below(2) != 0).then(|| FUNCS[r.below(8) as usize]),
            color_mask: [u32::MAX, 0, 0x00ff_ffff, 0xff00_ff00, r.next()][r.below(5) as usize],
            ..FragmentKey::none()
        };
        let aref = [0.5, 0.0, 1.0, 128.0 / 255.0, r.f(0.0, 1.0)][r.below(5) as usize];
        let st = FragmentState::new(key, [0, 0, 16, 4], aref);
        let color: Vec<u32> = (0..64).map(|_| r.next()).collect();
        // Depths near each other so that equal values occur.
        let base = r.next() % zmax.max(1);
        let depth: Vec<u32> = (0..64).map(|_| if r.below(4) == 0 { base } else { r.next() % (zmax / 2 + 1) + (zmax / 4) }).collect();
        let n = 1 + r.below(8) as usize;
        let at = if r.below(2) == 0 {
            Addr::Span { base: r.below((64 - n) as u32 + 1) as usize, n }
        } else {
            let mut idx = [0u32; 8];
            let mut used = [false; 64];
            for slot in idx.iter_mut().take(n) {
                let mut i = r.below(64) as usize;
                while used[i] {
                    i = (i + 1) % 64;
                }
                used[i] = true;
                *slot = i as u32;
            }
            Addr::Gather { idx, n }
        };
        let mut cover = [false; 8];
        for (j, c) in cover.iter_mut().enumerate().take(n) {
            *c = r.below(5) != 0 || j == 0;
        }
        let lanes_z = (r.below(2) == 0).then(|| std::array::from_fn(|j| if r.below(3) == 0 { depth[j * 7 % 64] } else { base.wrapping_add(r.below(3)).wrapping_sub(1) }));
        // Colours around the [0, 255] edges and the alpha reference, NaN sometimes.
        let col = std::array::from_fn(|_| {
            std::array::from_fn(|_| match r.below(8) {
                0 => aref * 255.0,
                1 => f32::NAN,
                2 => r.f(-20.0, 0.0),
                3 => r.f(250.0, 280.0),
                4 => r.below(256) as f32 + 0.5,
                _ => r.f(0.0, 255.0),
            })
        });
        let persp = (r.below(2) == 0).then(|| (r.f(0.2, 2.0), r.f(-0.05, 0.05)));
        Case { st, color, depth, zmax, at, cover, z0: r.f(-0.1, 1.1) as f64 * zmax as f64, dz: r.f(-1e5, 1e5) as f64, lanes_z, col, persp }
    }

    /// Random fragment groups (coverage, depths, colours, depth functions and
    /// writes, alpha functions and references, colour masks, span and
    /// gathered addressing) through every SIMD level, by the fast paths and
    /// the stage list: all must give the scalar stage list's result bit for bit.
    #[test]
    fn every_simd_level_matches_scalar() {
        let levels = Level::available();
        assert!(levels.contains(&Level::Scalar));
        let mut r = Rng(0x9e37_79b9);
        for _ in 0..20000 {
            let case = random_case(&mut r);
            let want = dispatch(Level::Scalar, RunCase(&case, true));
            for &l in &levels {
                for general in [false, true] {
                    let got = dispatch(l, RunCase(&case, general));
                    assert_eq!(got, want, "{l:?} (general: {general}) differs from the scalar stage list for {:?} at {:?}", case.st.key, case.at);
                }
            }
        }
    }

    #[test]
    fn strength_reduction() {
        let k = FragmentKey { depth_func: Some(CompareFunc::Always), depth_write: false, alpha_func: Some(CompareFunc::Always), color_mask: u32::MAX, ..FragmentKey::none() };
        let p = Pipeline::compile(&k);
        assert_eq!(p.stages(), &[Stage::Shade, Stage::Store]);
        assert_eq!(p.fast, Some(Fast::Plain));
        let k = FragmentKey { depth_func: Some(CompareFunc::Less), depth_write: true, alpha_func: Some(CompareFunc::Greater), color_mask: u32::MAX, ..FragmentKey::none() };
        assert_eq!(
            Pipeline::compile(&k).stages(),
            &[Stage::Shade, Stage::AlphaTest(CompareFunc::Greater), Stage::DepthTest { pass: 1, write: true }, Stage::Store]
        );
        let k = FragmentKey { alpha_func: None, ..k };
        assert_eq!(Pipeline::compile(&k).stages(), &[Stage::DepthTest { pass: 1, write: true }, Stage::Shade, Stage::Store]);
        let k = FragmentKey { alpha_func: Some(CompareFunc::Never), ..k };
        assert!(Pipeline::compile(&k).nothing);
    }
}
