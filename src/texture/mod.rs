//! Texturing (OpenGL 1.5 §3.8, §2.11.4): texture objects, their images and
//! parameters, the texture units' environment and coordinate generation.
//!
//! * **State**: per unit ([`Unit`], in the GL_TEXTURE_BIT group
//!   [`Texturing`]): the enables of the four targets and of coordinate
//!   generation, the bound object of each target, the environment
//!   ([`Env`]), texgen ([`TexGen`]) and the LOD bias. Texture objects
//!   ([`TexObject`]) live in the context's [`Textures`] table by name; name 0
//!   of each target is the default texture of every unit.
//! * **Images** ([`image`]): each level of each face is an `Arc<Level>` of
//!   texels in the sampling layout (RGBA8, the base format's missing
//!   components filled in, or f32 depth). Queued draws hold the `Arc`s of
//!   the levels they sample ([`sample::Sampler`]); a change after a draw
//!   replaces or copies the level (`Arc::make_mut`), so the draw still sees
//!   the old texels — copy-on-write, no flush.
//! * **Sampling** ([`sample`]): LOD from the screen-space derivatives of the
//!   coordinates, mipmap selection, wraps, filters, cube faces and depth
//!   comparison, 8 fragments at a time on the SIMD layer; the environment
//!   ([`env`]) then combines the texture colours with the fragment's.
//! * **Coordinates** ([`gen`]): texgen and the texture matrix, a vertex
//!   stage over the batch; the coordinates reach the fragments as varyings.

pub mod env;
pub mod gen;
pub mod image;
pub mod sample;

use crate::context::Context;
use crate::enums::*;
use crate::error::GlError;
use crate::state::Dirty;
use crate::types::*;
use std::collections::HashMap;
use std::sync::Arc;

/// Number of texture units (GL_MAX_TEXTURE_UNITS).
pub const MAX_UNITS: usize = 4;
/// Mipmap levels per image (GL_MAX_TEXTURE_SIZE is 2^(MAX_LEVELS-1)).
pub const MAX_LEVELS: usize = 15;
/// GL_MAX_TEXTURE_SIZE (as Mesa's softpipe and llvmpipe).
pub const MAX_TEXTURE_SIZE: usize = 1 << (MAX_LEVELS - 1);
/// GL_MAX_3D_TEXTURE_SIZE.
pub const MAX_3D_TEXTURE_SIZE: usize = 2048;
/// GL_MAX_CUBE_MAP_TEXTURE_SIZE.
pub const MAX_CUBE_MAP_TEXTURE_SIZE: usize = 8192;
/// GL_MAX_TEXTURE_LOD_BIAS.
pub const MAX_LOD_BIAS: f32 = 16.0;
/// GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT.
pub const MAX_ANISOTROPY: f32 = 16.0;

impl TexTarget {
    /// Index of the target in per-target arrays (1D, 2D, 3D, cube).
    #[inline(always)]
    pub fn index(self) -> usize {
        self as usize
    }
    /// The targets by index.
    pub const ALL: [TexTarget; 4] = [TexTarget::D1, TexTarget::D2, TexTarget::D3, TexTarget::Cube];
    /// Dimensions of the target's images (a cube face is 2D).
    pub fn dims(self) -> usize {
        match self {
            TexTarget::D1 => 1,
            TexTarget::D2 | TexTarget::Cube => 2,
            TexTarget::D3 => 3,
        }
    }
    /// GL_TEXTURE_BINDING_* of the target.
    pub fn binding_enum(self) -> u32 {
        match self {
            TexTarget::D1 => GL_TEXTURE_BINDING_1D,
            TexTarget::D2 => GL_TEXTURE_BINDING_2D,
            TexTarget::D3 => GL_TEXTURE_BINDING_3D,
            TexTarget::Cube => GL_TEXTURE_BINDING_CUBE_MAP,
        }
    }
    /// Largest width of the target's images.
    pub fn max_size(self) -> usize {
        match self {
            TexTarget::D3 => MAX_3D_TEXTURE_SIZE,
            TexTarget::Cube => MAX_CUBE_MAP_TEXTURE_SIZE,
            _ => MAX_TEXTURE_SIZE,
        }
    }
}

/// The base internal format of an image (table 3.15), which decides how the
/// environment treats its components.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BaseFormat {
    /// GL_ALPHA.
    Alpha,
    /// GL_LUMINANCE.
    Luminance,
    /// GL_LUMINANCE_ALPHA.
    LuminanceAlpha,
    /// GL_INTENSITY.
    Intensity,
    /// GL_RGB.
    Rgb,
    /// GL_RGBA.
    Rgba,
    /// GL_DEPTH_COMPONENT.
    Depth,
}

impl BaseFormat {
    /// The GLenum of the base format.
    pub fn to_gl(self) -> u32 {
        match self {
            BaseFormat::Alpha => GL_ALPHA,
            BaseFormat::Luminance => GL_LUMINANCE,
            BaseFormat::LuminanceAlpha => GL_LUMINANCE_ALPHA,
            BaseFormat::Intensity => GL_INTENSITY,
            BaseFormat::Rgb => GL_RGB,
            BaseFormat::Rgba => GL_RGBA,
            BaseFormat::Depth => GL_DEPTH_COMPONENT,
        }
    }
}

/// The parameters of a texture object (glTexParameter, table 6.16).
#[derive(Clone, Debug, PartialEq)]
pub struct TexParams {
    pub min_filter: TexFilter,
    pub mag_filter: TexFilter,
    /// S, T and R.
    pub wrap: [TexWrap; 3],
    pub border_color: [f32; 4],
    pub min_lod: f32,
    pub max_lod: f32,
    pub base_level: i32,
    pub max_level: i32,
    pub priority: f32,
    /// GL_GENERATE_MIPMAP (SGIS_generate_mipmap).
    pub generate_mipmap: bool,
    /// GL_TEXTURE_LOD_BIAS of the object (EXT_texture_lod_bias, GL 1.4).
    pub lod_bias: f32,
    /// GL_TEXTURE_COMPARE_MODE is GL_COMPARE_R_TO_TEXTURE.
    pub compare: bool,
    pub compare_func: CompareFunc,
    pub depth_mode: DepthMode,
    /// GL_TEXTURE_MAX_ANISOTROPY_EXT.
    pub max_anisotropy: f32,
}

impl Default for TexParams {
    fn default() -> TexParams {
        TexParams {
            min_filter: TexFilter::NearestMipmapLinear,
            mag_filter: TexFilter::Linear,
            wrap: [TexWrap::Repeat; 3],
            border_color: [0.0; 4],
            min_lod: -1000.0,
            max_lod: 1000.0,
            base_level: 0,
            max_level: 1000,
            priority: 1.0,
            generate_mipmap: false,
            lod_bias: 0.0,
            compare: false,
            compare_func: CompareFunc::Lequal,
            depth_mode: DepthMode::Luminance,
            max_anisotropy: 1.0,
        }
    }
}

/// One mipmap level of one face: its size and texels.
#[derive(Clone, Debug, PartialEq)]
pub struct Level {
    /// Width, height and depth without the border.
    pub size: [u32; 3],
    /// 0 or 1.
    pub border: u32,
    /// The internal format as the application gave it (GL_TEXTURE_INTERNAL_FORMAT).
    pub internal: u32,
    /// The base format.
    pub base: BaseFormat,
    /// Bits of R, G, B, A, L, I and depth (glGetTexLevelParameter).
    pub bits: [u8; 7],
    /// Dimensions of the image: 1, 2 (also cube faces) or 3.
    pub dims: u8,
    /// Bits each of R, G, B, A is stored with (8 but for the formats Mesa
    /// stores narrower or wider; texels of fewer bits are widened by bit
    /// replication, wider ones also kept in `wide`).
    pub prec: [u8; 4],
    /// The exact values of a level stored with more than 8 bits (for
    /// glGetTexImage), else empty.
    pub wide: Vec<[f32; 4]>,
    /// Texels, border included, x fastest, then y, then z: RGBA8 (bytes R, G,
    /// B, A little-endian, missing components filled per the base format)
    /// or, for depth, f32 bits in [0, 1].
    pub texels: Vec<u32>,
    /// The texels as 2x2 blocks for the sampler's integer path, built on
    /// first use; whoever changes `texels` in place clears it.
    pub quads: Quads,
}

/// A level's texels as 2x2 blocks ([`sample`]'s integer path reads one
/// block per fragment instead of gathering four texels): block `y w + x`
/// of a borderless 2D level `w` x `h` holds the texels (x, y), (x + 1, y),
/// (x, y + 1), (x + 1, y + 1), where x + 1 = w wraps to 0 and y + 1 = h to
/// 0. Four times the level's memory, so only levels of at most
/// [`Quads::MAX_TEXELS`] texels get one.
///
/// It is derived from the texels: a clone (what `Arc::make_mut` makes to
/// change a shared level) starts empty, and two caches always compare equal.
#[derive(Default)]
pub struct Quads(std::sync::OnceLock<Vec<[u32; 4]>>);

impl Quads {
    /// Levels with more texels than this get no blocks.
    pub const MAX_TEXELS: usize = 1 << 18;

    /// The blocks, if built.
    #[inline(always)]
    pub fn get(&self) -> Option<&[[u32; 4]]> {
        self.0.get().map(Vec::as_slice)
    }

    /// Builds the blocks of `lv` (whose cache this is) unless built: a
    /// borderless 2D level of at most [`Quads::MAX_TEXELS`] texels.
    pub fn build(lv: &Level) {
        let (w, h) = (lv.size[0] as usize, lv.size[1] as usize);
        if lv.border != 0 || lv.dims != 2 || w * h > Quads::MAX_TEXELS || lv.texels.len() != w * h || w * h == 0 {
            return;
        }
        lv.quads.0.get_or_init(|| {
            let t = &lv.texels;
            let mut q = Vec::with_capacity(w * h);
            for y in 0..h {
                let (r0, r1) = (y * w, if y + 1 == h { 0 } else { (y + 1) * w });
                for x in 0..w {
                    let x1 = if x + 1 == w { 0 } else { x + 1 };
                    q.push([t[r0 + x], t[r0 + x1], t[r1 + x], t[r1 + x1]]);
                }
            }
            q
        });
    }

    /// Forgets the blocks (the texels changed).
    pub fn clear(&mut self) {
        self.0 = std::sync::OnceLock::new();
    }
}

impl Clone for Quads {
    fn clone(&self) -> Quads {
        Quads::default()
    }
}

impl PartialEq for Quads {
    fn eq(&self, _: &Quads) -> bool {
        true
    }
}

impl std::fmt::Debug for Quads {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Quads({})", if self.0.get().is_some() { "built" } else { "none" })
    }
}

impl Level {
    /// The level's description without its texels.
    pub fn clone_header(l: &Level) -> Level {
        Level { size: l.size, border: l.border, internal: l.internal, base: l.base, bits: l.bits, dims: l.dims, prec: l.prec, texels: Vec::new(), wide: Vec::new(), quads: Quads::default() }
    }

    /// Stored width, height and depth (border included; 1 for unused dimensions).
    #[inline]
    pub fn stored(&self) -> [usize; 3] {
        let b = 2 * self.border as usize;
        let d = self.dims as usize;
        [self.size[0] as usize + b, if d >= 2 { self.size[1] as usize + b } else { 1 }, if d >= 3 { self.size[2] as usize + b } else { 1 }]
    }
}

/// A texture object.
#[derive(Clone, Debug, Default)]
pub struct TexObject {
    /// The target it was first bound to (`None`: named by glGenTextures only).
    pub target: Option<TexTarget>,
    pub params: TexParams,
    /// Levels of each face (only face 0 unless a cube map).
    pub faces: [[Option<Arc<Level>>; MAX_LEVELS]; 6],
}

/// The texture objects of a context, by name.
#[derive(Debug, Default)]
pub struct Textures {
    /// Named objects (name 0 is not here: the defaults are).
    pub objects: HashMap<u32, TexObject>,
    /// The default texture (name 0) of each target.
    pub defaults: [TexObject; 4],
    /// The proxy textures of each target (sizes only).
    pub proxies: [TexObject; 4],
    /// Names glGenTextures has not handed out: all above this.
    pub next_name: u32,
}

/// Coordinate generation of one coordinate (S, T, R or Q).
#[derive(Clone, Debug, PartialEq)]
pub struct TexGen {
    pub mode: TexGenMode,
    pub object_plane: [f32; 4],
    /// The eye plane, transformed by the inverse modelview at glTexGen.
    pub eye_plane: [f32; 4],
}

/// The texture environment of a unit (glTexEnv, table 6.19).
#[derive(Clone, Debug, PartialEq)]
pub struct Env {
    pub mode: EnvMode,
    pub color: [f32; 4],
    pub combine_rgb: CombineFunc,
    pub combine_alpha: CombineFunc,
    pub source_rgb: [CombineSource; 3],
    pub source_alpha: [CombineSource; 3],
    pub operand_rgb: [CombineOperand; 3],
    pub operand_alpha: [CombineOperand; 3],
    pub rgb_scale: f32,
    pub alpha_scale: f32,
}

impl Default for Env {
    fn default() -> Env {
        use CombineSource::*;
        Env {
            mode: EnvMode::Modulate,
            color: [0.0; 4],
            combine_rgb: CombineFunc::Modulate,
            combine_alpha: CombineFunc::Modulate,
            source_rgb: [Texture, Previous, Constant],
            source_alpha: [Texture, Previous, Constant],
            operand_rgb: [CombineOperand::SrcColor, CombineOperand::SrcColor, CombineOperand::SrcAlpha],
            operand_alpha: [CombineOperand::SrcAlpha; 3],
            rgb_scale: 1.0,
            alpha_scale: 1.0,
        }
    }
}

/// One texture unit's server state.
#[derive(Clone, Debug, PartialEq)]
pub struct Unit {
    /// Bit i: target i (1D, 2D, 3D, cube) enabled.
    pub enabled: u8,
    /// Bit i: generation of coordinate i (S, T, R, Q) enabled.
    pub gen_enabled: u8,
    /// The bound object of each target (0: the default texture).
    pub bound: [u32; 4],
    pub env: Env,
    /// S, T, R, Q.
    pub gen: [TexGen; 4],
    /// GL_TEXTURE_LOD_BIAS of the unit (glTexEnv GL_TEXTURE_FILTER_CONTROL).
    pub lod_bias: f32,
}

impl Default for Unit {
    fn default() -> Unit {
        let plane = |i: usize| {
            let mut p = [0.0; 4];
            if i < 2 {
                p[i] = 1.0;
            }
            TexGen { mode: TexGenMode::EyeLinear, object_plane: p, eye_plane: p }
        };
        Unit { enabled: 0, gen_enabled: 0, bound: [0; 4], env: Env::default(), gen: std::array::from_fn(plane), lod_bias: 0.0 }
    }
}

impl Unit {
    /// The target that textures with this unit: the enabled one of highest
    /// precedence (cube map, 3D, 2D, 1D; §3.8.15).
    pub fn target(&self) -> Option<TexTarget> {
        [TexTarget::Cube, TexTarget::D3, TexTarget::D2, TexTarget::D1].into_iter().find(|t| self.enabled & (1 << t.index()) != 0)
    }
}

/// GL_TEXTURE_BIT (the units' enables also belong to GL_ENABLE_BIT).
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Texturing {
    pub units: [Unit; MAX_UNITS],
    /// GL_ACTIVE_TEXTURE as an index.
    pub active: usize,
}

impl Textures {
    /// The object bound as `name` for `target` (name 0: the default).
    pub fn get(&self, target: TexTarget, name: u32) -> Option<&TexObject> {
        if name == 0 {
            Some(&self.defaults[target.index()])
        } else {
            self.objects.get(&name)
        }
    }
    /// As [`Textures::get`], mutable.
    pub fn get_mut(&mut self, target: TexTarget, name: u32) -> Option<&mut TexObject> {
        if name == 0 {
            Some(&mut self.defaults[target.index()])
        } else {
            self.objects.get_mut(&name)
        }
    }
}

/// The target of a glTexParameter-style call (no proxies, no faces).
pub(crate) fn param_target(t: u32) -> Option<TexTarget> {
    TexTarget::try_from(t).ok()
}

impl Context {
    /// The active unit's state.
    pub(crate) fn unit(&self) -> &Unit {
        &self.st.texture.units[self.st.texture.active]
    }

    /// The object bound to `target` on the active unit.
    pub(crate) fn bound_object(&mut self, target: TexTarget) -> &mut TexObject {
        let name = self.st.texture.units[self.st.texture.active].bound[target.index()];
        let t = &mut self.textures;
        if name == 0 || !t.objects.contains_key(&name) {
            return &mut t.defaults[target.index()];
        }
        t.objects.get_mut(&name).expect("checked above")
    }

    /// Marks texture state changed: the fragment and vertex stages are re-derived.
    pub(crate) fn texture_changed(&mut self) {
        self.mark(Dirty::TEXTURE);
    }

    // ----- objects (§3.8.12) ------------------------------------------------

    /// glGenTextures: `n` unused names.
    pub fn gen_textures(&mut self, n: i32) -> Vec<u32> {
        if !self.outside() {
            return Vec::new();
        }
        if n < 0 {
            self.record_error_why(GlError::InvalidValue, || format!("glGenTextures: n = {n}"));
            return Vec::new();
        }
        let mut out = Vec::with_capacity(n as usize);
        let t = &mut self.textures;
        while out.len() < n as usize {
            t.next_name = t.next_name.wrapping_add(1).max(1);
            let name = t.next_name;
            if !t.objects.contains_key(&name) {
                t.objects.insert(name, TexObject::default());
                out.push(name);
            }
        }
        out
    }

    /// glBindTexture.
    pub fn bind_texture(&mut self, target: u32, name: u32) {
        if self.save(|| crate::dlist::Cmd::BindTexture(target, name)) {
            return;
        }
        if !self.outside() {
            return;
        }
        let Some(tt) = param_target(target) else {
            self.record_error_why(GlError::InvalidEnum, || format!("glBindTexture: 0x{target:04x} is not a texture target"));
            return;
        };
        if name != 0 {
            let obj = self.textures.objects.entry(name).or_default();
            match obj.target {
                Some(t) if t != tt => {
                    self.record_error_why(GlError::InvalidOperation, || format!("glBindTexture: texture {name} is a {:?} texture", t));
                    return;
                }
                Some(_) => {}
                None => {
                    obj.target = Some(tt);
                    if tt == TexTarget::Cube || tt == TexTarget::D3 || tt == TexTarget::D1 {
                        // Nothing differs in the initial state of the targets.
                    }
                }
            }
        }
        let a = self.st.texture.active;
        if self.st.texture.units[a].bound[tt.index()] != name {
            self.st.texture.units[a].bound[tt.index()] = name;
            self.texture_changed();
        }
    }

    /// glDeleteTextures: bound names revert to 0 on every unit.
    pub fn delete_textures(&mut self, names: &[u32]) {
        if !self.outside() {
            return;
        }
        for &name in names {
            if name == 0 || self.textures.objects.remove(&name).is_none() {
                continue;
            }
            for u in self.st.texture.units.iter_mut() {
                for b in u.bound.iter_mut() {
                    if *b == name {
                        *b = 0;
                    }
                }
            }
            self.texture_changed();
        }
    }

    /// glIsTexture: a name bound at least once and not deleted.
    pub fn is_texture(&mut self, name: u32) -> bool {
        if !self.outside() {
            return false;
        }
        name != 0 && self.textures.objects.get(&name).is_some_and(|o| o.target.is_some())
    }

    /// glPrioritizeTextures (priorities clamp to [0, 1]; they change nothing else here).
    pub fn prioritize_textures(&mut self, names: &[u32], priorities: &[f32]) {
        if !self.outside() {
            return;
        }
        for (&name, &p) in names.iter().zip(priorities) {
            if name == 0 {
                continue;
            }
            if let Some(o) = self.textures.objects.get_mut(&name) {
                o.params.priority = p.clamp(0.0, 1.0);
            }
        }
    }

    /// glAreTexturesResident: every texture is resident; GL_INVALID_VALUE for
    /// 0 or a name that is not a texture (then `residences` is left as is).
    pub fn are_textures_resident(&mut self, names: &[u32], residences: &mut [bool]) -> bool {
        if !self.outside() {
            return false;
        }
        for &name in names {
            if name == 0 || !self.textures.objects.get(&name).is_some_and(|o| o.target.is_some()) {
                self.record_error_why(GlError::InvalidValue, || format!("glAreTexturesResident: {name} is not a texture"));
                return false;
            }
        }
        for r in residences.iter_mut().take(names.len()) {
            *r = true;
        }
        true
    }

    // ----- units (§2.7, §3.8.15) --------------------------------------------

    /// glActiveTexture.
    pub fn active_texture(&mut self, unit: u32) {
        if self.save(|| crate::dlist::Cmd::ActiveTexture(unit)) {
            return;
        }
        if !self.outside() {
            return;
        }
        let i = unit.wrapping_sub(GL_TEXTURE0) as usize;
        if i >= MAX_UNITS {
            self.record_error_why(GlError::InvalidEnum, || format!("glActiveTexture: 0x{unit:04x} is not a texture unit (there are {MAX_UNITS})"));
            return;
        }
        // The texture matrix stack follows the active unit.
        if self.st.texture.active != i {
            self.st.texture.active = i;
            self.mark(Dirty::TEXTURE | Dirty::MATRIX);
        }
    }

    /// glClientActiveTexture (client state: which unit's texture coordinate
    /// array the array calls address).
    pub fn client_active_texture(&mut self, unit: u32) {
        let i = unit.wrapping_sub(GL_TEXTURE0) as usize;
        if i >= MAX_UNITS {
            self.record_error_why(GlError::InvalidEnum, || format!("glClientActiveTexture: 0x{unit:04x} is not a texture unit"));
            return;
        }
        self.arrays.client_active = i;
    }

    /// glEnable/glDisable of a texture target or coordinate generation on the active unit.
    pub(crate) fn set_texture_enable(&mut self, cap: u32, on: bool) -> bool {
        let a = self.st.texture.active;
        let u = &mut self.st.texture.units[a];
        let (field, bit) = match cap {
            GL_TEXTURE_1D => (&mut u.enabled, 0),
            GL_TEXTURE_2D => (&mut u.enabled, 1),
            GL_TEXTURE_3D => (&mut u.enabled, 2),
            GL_TEXTURE_CUBE_MAP => (&mut u.enabled, 3),
            GL_TEXTURE_GEN_S => (&mut u.gen_enabled, 0),
            GL_TEXTURE_GEN_T => (&mut u.gen_enabled, 1),
            GL_TEXTURE_GEN_R => (&mut u.gen_enabled, 2),
            GL_TEXTURE_GEN_Q => (&mut u.gen_enabled, 3),
            _ => return false,
        };
        let new = if on { *field | 1 << bit } else { *field & !(1 << bit) };
        if new != *field {
            *field = new;
            self.texture_changed();
        }
        true
    }

    /// glIsEnabled of a texture capability on the active unit.
    pub(crate) fn texture_enabled(&self, cap: u32) -> Option<bool> {
        let u = self.unit();
        Some(match cap {
            GL_TEXTURE_1D => u.enabled & 1 != 0,
            GL_TEXTURE_2D => u.enabled & 2 != 0,
            GL_TEXTURE_3D => u.enabled & 4 != 0,
            GL_TEXTURE_CUBE_MAP => u.enabled & 8 != 0,
            GL_TEXTURE_GEN_S => u.gen_enabled & 1 != 0,
            GL_TEXTURE_GEN_T => u.gen_enabled & 2 != 0,
            GL_TEXTURE_GEN_R => u.gen_enabled & 4 != 0,
            GL_TEXTURE_GEN_Q => u.gen_enabled & 8 != 0,
            _ => return None,
        })
    }

    // ----- parameters (§3.8.4) ------------------------------------------------

    /// glTexParameter{i,f}[v]: `v` holds the values (4 for the border colour).
    pub fn tex_parameter(&mut self, target: u32, pname: u32, v: &[f32]) {
        if self.save(|| crate::dlist::Cmd::TexParameter(target, pname, v.to_vec().into_boxed_slice())) {
            return;
        }
        if !self.outside() {
            return;
        }
        let Some(tt) = param_target(target) else {
            self.record_error_why(GlError::InvalidEnum, || format!("glTexParameter: 0x{target:04x} is not a texture target"));
            return;
        };
        let Some(&x) = v.first() else {
            self.record_error(GlError::InvalidValue);
            return;
        };
        let e = x as i32 as u32;
        let mut p = self.bound_object(tt).params.clone();
        let r: Result<(), GlError> = (|| {
            match pname {
                GL_TEXTURE_MIN_FILTER => p.min_filter = TexFilter::try_from(e)?,
                GL_TEXTURE_MAG_FILTER => {
                    p.mag_filter = match TexFilter::try_from(e)? {
                        f @ (TexFilter::Nearest | TexFilter::Linear) => f,
                        _ => return Err(GlError::InvalidEnum),
                    }
                }
                GL_TEXTURE_WRAP_S | GL_TEXTURE_WRAP_T | GL_TEXTURE_WRAP_R => {
                    let i = match pname {
                        GL_TEXTURE_WRAP_S => 0,
                        GL_TEXTURE_WRAP_T => 1,
                        _ => 2,
                    };
                    p.wrap[i] = TexWrap::try_from(e)?;
                }
                GL_TEXTURE_BORDER_COLOR => {
                    if v.len() < 4 {
                        return Err(GlError::InvalidEnum);
                    }
                    p.border_color = [v[0], v[1], v[2], v[3]].map(|c| if c > 0.0 { c.min(1.0) } else { 0.0 });
                }
                GL_TEXTURE_PRIORITY => p.priority = x.clamp(0.0, 1.0),
                GL_TEXTURE_MIN_LOD => p.min_lod = x,
                GL_TEXTURE_MAX_LOD => p.max_lod = x,
                GL_TEXTURE_BASE_LEVEL | GL_TEXTURE_MAX_LEVEL => {
                    if x < 0.0 {
                        return Err(GlError::InvalidValue);
                    }
                    if pname == GL_TEXTURE_BASE_LEVEL {
                        p.base_level = x as i32;
                    } else {
                        p.max_level = x as i32;
                    }
                }
                GL_GENERATE_MIPMAP => p.generate_mipmap = x != 0.0,
                GL_TEXTURE_LOD_BIAS => p.lod_bias = x,
                GL_TEXTURE_COMPARE_MODE => {
                    p.compare = match e {
                        GL_NONE => false,
                        GL_COMPARE_R_TO_TEXTURE => true,
                        _ => return Err(GlError::InvalidEnum),
                    }
                }
                GL_TEXTURE_COMPARE_FUNC => p.compare_func = CompareFunc::try_from(e)?,
                GL_DEPTH_TEXTURE_MODE => p.depth_mode = DepthMode::try_from(e)?,
                GL_TEXTURE_MAX_ANISOTROPY_EXT => {
                    if x < 1.0 {
                        return Err(GlError::InvalidValue);
                    }
                    p.max_anisotropy = x.min(MAX_ANISOTROPY);
                }
                _ => return Err(GlError::InvalidEnum),
            }
            Ok(())
        })();
        if let Err(err) = r {
            self.record_error_why(err, || format!("glTexParameter(0x{pname:04x}, {x}) is not valid"));
            return;
        }
        let obj = self.bound_object(tt);
        if obj.params != p {
            obj.params = p;
            self.texture_changed();
        }
    }

    /// glGetTexParameter{i,f}v: the values of `pname` (None: an error was recorded).
    pub fn get_tex_parameter(&mut self, target: u32, pname: u32) -> Option<Vec<f32>> {
        if !self.outside() {
            return None;
        }
        let Some(tt) = param_target(target) else {
            self.record_error(GlError::InvalidEnum);
            return None;
        };
        let p = &self.bound_object(tt).params;
        let f = |e: u32| vec![e as f32];
        Some(match pname {
            GL_TEXTURE_MIN_FILTER => f(p.min_filter.to_gl()),
            GL_TEXTURE_MAG_FILTER => f(p.mag_filter.to_gl()),
            GL_TEXTURE_WRAP_S => f(p.wrap[0].to_gl()),
            GL_TEXTURE_WRAP_T => f(p.wrap[1].to_gl()),
            GL_TEXTURE_WRAP_R => f(p.wrap[2].to_gl()),
            GL_TEXTURE_BORDER_COLOR => p.border_color.to_vec(),
            GL_TEXTURE_PRIORITY => vec![p.priority],
            GL_TEXTURE_RESIDENT => vec![1.0],
            GL_TEXTURE_MIN_LOD => vec![p.min_lod],
            GL_TEXTURE_MAX_LOD => vec![p.max_lod],
            GL_TEXTURE_BASE_LEVEL => vec![p.base_level as f32],
            GL_TEXTURE_MAX_LEVEL => vec![p.max_level as f32],
            GL_GENERATE_MIPMAP => vec![p.generate_mipmap as u8 as f32],
            GL_TEXTURE_LOD_BIAS => vec![p.lod_bias],
            GL_TEXTURE_COMPARE_MODE => f(if p.compare { GL_COMPARE_R_TO_TEXTURE } else { GL_NONE }),
            GL_TEXTURE_COMPARE_FUNC => f(p.compare_func.to_gl()),
            GL_DEPTH_TEXTURE_MODE => f(p.depth_mode.to_gl()),
            GL_TEXTURE_MAX_ANISOTROPY_EXT => vec![p.max_anisotropy],
            _ => {
                self.record_error_why(GlError::InvalidEnum, || format!("glGetTexParameter: 0x{pname:04x}"));
                return None;
            }
        })
    }

    // ----- environment (§3.8.13) ---------------------------------------------

    /// glTexEnv{i,f}[v].
    pub fn tex_env(&mut self, target: u32, pname: u32, v: &[f32]) {
        if self.save(|| crate::dlist::Cmd::TexEnv(target, pname, v.to_vec().into_boxed_slice())) {
            return;
        }
        if !self.outside() {
            return;
        }
        let Some(&x) = v.first() else {
            self.record_error(GlError::InvalidValue);
            return;
        };
        if target == GL_POINT_SPRITE_ARB {
            // ARB_point_sprite: GL_COORD_REPLACE, a point attribute of the active unit.
            let r = if pname == GL_COORD_REPLACE_ARB { self.coord_replace(x) } else { Err(GlError::InvalidEnum) };
            if let Err(err) = r {
                self.record_error_why(err, || format!("glTexEnv(GL_POINT_SPRITE, 0x{pname:04x}, {x}) is not valid"));
            }
            return;
        }
        let a = self.st.texture.active;
        let mut u = self.st.texture.units[a].clone();
        let e = x as i32 as u32;
        let r: Result<(), GlError> = (|| {
            match (target, pname) {
                (GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS) => u.lod_bias = x.clamp(-MAX_LOD_BIAS, MAX_LOD_BIAS),
                (GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE) => u.env.mode = EnvMode::try_from(e)?,
                (GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR) => {
                    if v.len() < 4 {
                        return Err(GlError::InvalidEnum);
                    }
                    u.env.color = [v[0], v[1], v[2], v[3]].map(|c| if c > 0.0 { c.min(1.0) } else { 0.0 });
                }
                (GL_TEXTURE_ENV, GL_COMBINE_RGB) => {
                    u.env.combine_rgb = match e {
                        // EXT_texture_env_dot3's own token values.
                        0x8740 => CombineFunc::Dot3Rgb,
                        0x8741 => CombineFunc::Dot3Rgba,
                        _ => CombineFunc::try_from(e)?,
                    }
                }
                (GL_TEXTURE_ENV, GL_COMBINE_ALPHA) => {
                    u.env.combine_alpha = match CombineFunc::try_from(e)? {
                        CombineFunc::Dot3Rgb | CombineFunc::Dot3Rgba => return Err(GlError::InvalidEnum),
                        f => f,
                    }
                }
                (GL_TEXTURE_ENV, GL_SOURCE0_RGB..=GL_SOURCE2_RGB) => u.env.source_rgb[(pname - GL_SOURCE0_RGB) as usize] = CombineSource::try_from(e)?,
                (GL_TEXTURE_ENV, GL_SOURCE0_ALPHA..=GL_SOURCE2_ALPHA) => u.env.source_alpha[(pname - GL_SOURCE0_ALPHA) as usize] = CombineSource::try_from(e)?,
                (GL_TEXTURE_ENV, GL_OPERAND0_RGB..=GL_OPERAND2_RGB) => u.env.operand_rgb[(pname - GL_OPERAND0_RGB) as usize] = CombineOperand::try_from(e)?,
                (GL_TEXTURE_ENV, GL_OPERAND0_ALPHA..=GL_OPERAND2_ALPHA) => {
                    u.env.operand_alpha[(pname - GL_OPERAND0_ALPHA) as usize] = match CombineOperand::try_from(e)? {
                        o @ (CombineOperand::SrcAlpha | CombineOperand::OneMinusSrcAlpha) => o,
                        _ => return Err(GlError::InvalidEnum),
                    }
                }
                (GL_TEXTURE_ENV, GL_RGB_SCALE | GL_ALPHA_SCALE) => {
                    if !(x == 1.0 || x == 2.0 || x == 4.0) {
                        return Err(GlError::InvalidValue);
                    }
                    if pname == GL_RGB_SCALE {
                        u.env.rgb_scale = x;
                    } else {
                        u.env.alpha_scale = x;
                    }
                }
                _ => return Err(GlError::InvalidEnum),
            }
            Ok(())
        })();
        if let Err(err) = r {
            self.record_error_why(err, || format!("glTexEnv(0x{target:04x}, 0x{pname:04x}, {x}) is not valid"));
            return;
        }
        if self.st.texture.units[a] != u {
            self.st.texture.units[a] = u;
            self.texture_changed();
        }
    }

    /// glGetTexEnv{i,f}v.
    pub fn get_tex_env(&mut self, target: u32, pname: u32) -> Option<Vec<f32>> {
        if !self.outside() {
            return None;
        }
        let u = self.unit();
        let f = |e: u32| vec![e as f32];
        let env = &u.env;
        let replace = (self.st.point.coord_replace >> self.st.texture.active) & 1;
        let v = match (target, pname) {
            (GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB) => vec![replace as f32],
            (GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS) => vec![u.lod_bias],
            (GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE) => f(env.mode.to_gl()),
            (GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR) => env.color.to_vec(),
            (GL_TEXTURE_ENV, GL_COMBINE_RGB) => f(env.combine_rgb.to_gl()),
            (GL_TEXTURE_ENV, GL_COMBINE_ALPHA) => f(env.combine_alpha.to_gl()),
            (GL_TEXTURE_ENV, GL_SOURCE0_RGB..=GL_SOURCE2_RGB) => f(env.source_rgb[(pname - GL_SOURCE0_RGB) as usize].to_gl()),
            (GL_TEXTURE_ENV, GL_SOURCE0_ALPHA..=GL_SOURCE2_ALPHA) => f(env.source_alpha[(pname - GL_SOURCE0_ALPHA) as usize].to_gl()),
            (GL_TEXTURE_ENV, GL_OPERAND0_RGB..=GL_OPERAND2_RGB) => f(env.operand_rgb[(pname - GL_OPERAND0_RGB) as usize].to_gl()),
            (GL_TEXTURE_ENV, GL_OPERAND0_ALPHA..=GL_OPERAND2_ALPHA) => f(env.operand_alpha[(pname - GL_OPERAND0_ALPHA) as usize].to_gl()),
            (GL_TEXTURE_ENV, GL_RGB_SCALE) => vec![env.rgb_scale],
            (GL_TEXTURE_ENV, GL_ALPHA_SCALE) => vec![env.alpha_scale],
            _ => {
                self.record_error_why(GlError::InvalidEnum, || format!("glGetTexEnv(0x{target:04x}, 0x{pname:04x})"));
                return None;
            }
        };
        Some(v)
    }

    // ----- coordinate generation (§2.11.4) -------------------------------------

    /// glTexGen{i,f,d}[v].
    pub fn tex_gen(&mut self, coord: u32, pname: u32, v: &[f32]) {
        if self.save(|| crate::dlist::Cmd::TexGen(coord, pname, v.to_vec().into_boxed_slice())) {
            return;
        }
        if !self.outside() {
            return;
        }
        let c = coord.wrapping_sub(GL_S) as usize;
        if c >= 4 {
            self.record_error_why(GlError::InvalidEnum, || format!("glTexGen: 0x{coord:04x} is not a coordinate"));
            return;
        }
        let Some(&x) = v.first() else {
            self.record_error(GlError::InvalidValue);
            return;
        };
        let a = self.st.texture.active;
        let mut g = self.st.texture.units[a].gen[c].clone();
        match pname {
            GL_TEXTURE_GEN_MODE => {
                let Ok(m) = TexGenMode::try_from(x as i32 as u32) else {
                    self.record_error_why(GlError::InvalidEnum, || format!("glTexGen: {x} is not a generation mode"));
                    return;
                };
                // Sphere maps make S and T only; reflection and normal maps S, T and R.
                let ok = match m {
                    TexGenMode::SphereMap => c < 2,
                    TexGenMode::ReflectionMap | TexGenMode::NormalMap => c < 3,
                    _ => true,
                };
                if !ok {
                    self.record_error_why(GlError::InvalidEnum, || format!("glTexGen: mode {m:?} for coordinate {c}"));
                    return;
                }
                g.mode = m;
            }
            GL_OBJECT_PLANE | GL_EYE_PLANE => {
                if v.len() < 4 {
                    self.record_error(GlError::InvalidEnum);
                    return;
                }
                let p = [v[0], v[1], v[2], v[3]];
                if pname == GL_OBJECT_PLANE {
                    g.object_plane = p;
                } else {
                    // (p1 p2 p3 p4) M^-1 with the modelview at the call.
                    let inv = self.st.matrices.modelview.top().inverse();
                    let e = inv.transpose() * glam::Vec4::from_array(p);
                    g.eye_plane = if e.is_finite() { e.to_array() } else { [0.0; 4] };
                }
            }
            _ => {
                self.record_error_why(GlError::InvalidEnum, || format!("glTexGen: 0x{pname:04x}"));
                return;
            }
        }
        if self.st.texture.units[a].gen[c] != g {
            self.st.texture.units[a].gen[c] = g;
            self.texture_changed();
        }
    }

    /// glGetTexGen{i,f,d}v.
    pub fn get_tex_gen(&mut self, coord: u32, pname: u32) -> Option<Vec<f32>> {
        if !self.outside() {
            return None;
        }
        let c = coord.wrapping_sub(GL_S) as usize;
        if c >= 4 {
            self.record_error(GlError::InvalidEnum);
            return None;
        }
        let g = &self.unit().gen[c];
        Some(match pname {
            GL_TEXTURE_GEN_MODE => vec![g.mode.to_gl() as f32],
            GL_OBJECT_PLANE => g.object_plane.to_vec(),
            GL_EYE_PLANE => g.eye_plane.to_vec(),
            _ => {
                self.record_error(GlError::InvalidEnum);
                return None;
            }
        })
    }
}
