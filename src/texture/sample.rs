//! Texture sampling (OpenGL 1.5 §3.8.6–§3.8.9), 8 fragments at a time.
//!
//! A [`Sampler`] is what a queued draw keeps of a unit's texture: the
//! parameters and the `Arc`s of the levels it may read (copy-on-write: the
//! application changing the texture later makes new levels). [`Sampler::sample`]
//! takes the projected coordinates of 8 fragments and their screen-space
//! derivatives and returns their texture colours:
//!
//! 1. cube maps: the face of the major axis and its (s, t) (table 3.19);
//! 2. the level of detail λ = log2 ρ + bias, clamped to [MIN_LOD, MAX_LOD],
//!    with ρ the largest of |∂u/∂x|, |∂u/∂y|, |∂v/∂x|, |∂v/∂y| (and w) in
//!    texels of the base level — the spec allows this maximum in place of
//!    the norm, and Mesa's softpipe and llvmpipe use it;
//! 3. magnification (λ ≤ 0) or minification, the mipmap level(s) of the
//!    filter, per lane;
//! 4. per level: the wrap mode on the coordinates (REPEAT and
//!    MIRRORED_REPEAT) and on the texel indices (the clamps), the texels
//!    (border texels or the border colour outside the image), NEAREST or
//!    LINEAR weights; then the blend of two levels for *_MIPMAP_LINEAR;
//! 5. depth textures: the depth, or with GL_COMPARE_R_TO_TEXTURE the
//!    result of comparing r with it (filtered after the comparison, as
//!    Mesa does), as luminance, intensity or alpha.
//!
//! Texel fetches are per-lane loads; the rest is SIMD. There are two ways to
//! filter, both after the same level of detail (steps 1–3):
//!
//! * the **integer path** ([`Sampler::sample_int`]), for what applications
//!   draw most: a 2D colour image with LINEAR filters (LINEAR,
//!   LINEAR_MIPMAP_NEAREST or LINEAR_MIPMAP_LINEAR; magnification LINEAR),
//!   REPEAT on power-of-two sizes or CLAMP_TO_EDGE, no border. Texel
//!   positions are fixed point with 8 fraction bits (weights quantized to
//!   1/256, as llvmpipe does), the four texels of a lane come in one load
//!   from the level's cached 2x2 blocks ([`Quads`]; gathers on AMD Zen 3
//!   are microcoded, about 2.5 times slower), they are blended
//!   exactly in integer lanes on the packed RGBA8 texels, and only the two
//!   levels of LINEAR_MIPMAP_LINEAR are blended in float. Results differ
//!   from the float path by at most about 2/255. Lanes on more than two
//!   levels (very anisotropic footprints) go to the float path;
//! * the **float path** ([`Sampler::sample_float`]): everything else —
//!   1D, 3D and cube maps, NEAREST, the other wraps, borders, depth
//!   textures — per channel in float lanes, with a gather when all lanes
//!   read one borderless level ([`Sampler::sample_fast`]) and texel by
//!   texel otherwise.

use super::{BaseFormat, Level, Quads, TexObject, TexParams, MAX_LEVELS, MAX_LOD_BIAS};
use crate::raster::simd::Simd;
use crate::types::{CompareFunc, DepthMode, TexFilter, TexTarget, TexWrap};
use std::sync::Arc;

/// A level as the sampler reads it.
#[derive(Clone, Debug)]
struct Lv {
    level: Arc<Level>,
    /// Width, height and depth without the border.
    size: [f32; 3],
    isize: [i32; 3],
    /// Stored row and slice strides (texels).
    row: usize,
    slice: usize,
    border: i32,
}

/// What a draw samples on one unit.
#[derive(Clone, Debug)]
pub struct Sampler {
    /// The target (its dimensions).
    pub target: TexTarget,
    /// The base format the environment sees (a depth texture's follows
    /// GL_DEPTH_TEXTURE_MODE).
    pub base: BaseFormat,
    min: TexFilter,
    mag: TexFilter,
    wrap: [TexWrap; 3],
    /// The border colour as an RGBA8 texel, and its depth for depth textures.
    border: u32,
    border_depth: f32,
    bias: f32,
    min_lod: f32,
    max_lod: f32,
    /// Depth texture, and its comparison.
    depth: bool,
    compare: Option<CompareFunc>,
    depth_mode: DepthMode,
    /// Levels from the base level on, per face (faces × nlev).
    levels: Vec<Lv>,
    nlev: usize,
    /// The integer path applies ([`Sampler::sample_int`]).
    int2d: bool,
}

impl PartialEq for Sampler {
    /// Equal parameters and the very same levels (texels are not compared).
    fn eq(&self, o: &Sampler) -> bool {
        self.target == o.target
            && self.base == o.base
            && self.min == o.min
            && self.mag == o.mag
            && self.wrap == o.wrap
            && self.border == o.border
            && self.border_depth == o.border_depth
            && self.bias == o.bias
            && self.min_lod == o.min_lod
            && self.max_lod == o.max_lod
            && self.depth == o.depth
            && self.compare == o.compare
            && self.depth_mode == o.depth_mode
            && self.nlev == o.nlev
            && self.levels.len() == o.levels.len()
            && self.levels.iter().zip(&o.levels).all(|(a, b)| Arc::ptr_eq(&a.level, &b.level))
    }
}

/// The levels `base..=q` of face `f` when the object is complete for its
/// filter (§3.8.10), else `None`.
pub fn complete_levels(obj: &TexObject, target: TexTarget) -> Option<usize> {
    let p = &obj.params;
    let faces = if target == TexTarget::Cube { 6 } else { 1 };
    let base = p.base_level.max(0) as usize;
    if base >= MAX_LEVELS {
        return None;
    }
    let b0 = obj.faces[0][base].as_ref()?;
    if b0.size.iter().take(target.dims()).any(|&s| s == 0) {
        return None;
    }
    if target == TexTarget::Cube {
        // Cube complete: six square faces of one size and format.
        if b0.size[0] != b0.size[1] {
            return None;
        }
        for f in 1..6 {
            let l = obj.faces[f][base].as_ref()?;
            if l.size != b0.size || l.internal != b0.internal || l.border != b0.border {
                return None;
            }
        }
    }
    if !p.min_filter.is_mipmap() {
        return Some(1);
    }
    let dims = target.dims();
    let largest = b0.size.iter().take(dims).copied().max().unwrap_or(1).max(1);
    let p_levels = base + (31 - largest.leading_zeros()) as usize; // base + log2(largest)
    let q = p_levels.min(p.max_level.max(0) as usize).min(MAX_LEVELS - 1);
    if (p.max_level as i64) < base as i64 {
        return None;
    }
    for (i, lvl) in (base..=q).enumerate() {
        let want: [u32; 3] = std::array::from_fn(|d| if d < dims { (b0.size[d] >> i).max(1) } else { b0.size[d] });
        for f in 0..faces {
            let l = obj.faces[f][lvl].as_ref()?;
            if l.size != want || l.internal != b0.internal || l.border != b0.border {
                return None;
            }
        }
    }
    Some(q - base + 1)
}

impl Sampler {
    /// The sampler of `obj` bound to `target` with the unit's LOD bias, if
    /// the object is complete.
    pub fn new(obj: &TexObject, target: TexTarget, unit_bias: f32) -> Option<Sampler> {
        let nlev = complete_levels(obj, target)?;
        let p: &TexParams = &obj.params;
        let base = p.base_level.max(0) as usize;
        let faces = if target == TexTarget::Cube { 6 } else { 1 };
        let mut levels = Vec::with_capacity(faces * nlev);
        for f in 0..faces {
            for l in 0..nlev {
                let lvl = obj.faces[f][base + l].clone()?;
                let st = lvl.stored();
                levels.push(Lv {
                    size: lvl.size.map(|s| s as f32),
                    isize: lvl.size.map(|s| s as i32),
                    row: st[0],
                    slice: st[0] * st[1],
                    border: lvl.border as i32,
                    level: lvl,
                });
            }
        }
        let b0 = &levels[0].level;
        let depth = b0.base == BaseFormat::Depth;
        let base_format = if depth {
            match p.depth_mode {
                DepthMode::Luminance => BaseFormat::Luminance,
                DepthMode::Intensity => BaseFormat::Intensity,
                DepthMode::Alpha => BaseFormat::Alpha,
            }
        } else {
            b0.base
        };
        let bc = p.border_color;
        // The integer path: a 2D colour image, LINEAR filters (mipmapped
        // or not), REPEAT on power-of-two sizes or CLAMP_TO_EDGE, no border.
        let int2d = target == TexTarget::D2
            && !depth
            && p.mag_filter == TexFilter::Linear
            && matches!(p.min_filter, TexFilter::Linear | TexFilter::LinearMipmapNearest | TexFilter::LinearMipmapLinear)
            && (0..2).all(|k| matches!(p.wrap[k], TexWrap::Repeat | TexWrap::ClampToEdge))
            && levels.iter().all(|l| {
                l.border == 0
                    && !l.level.texels.is_empty()
                    && l.level.texels.len() == l.row * l.isize[1] as usize
                    && (0..2).all(|k| p.wrap[k] != TexWrap::Repeat || (l.isize[k] as u32).is_power_of_two())
            });
        if int2d {
            for l in &levels {
                Quads::build(&l.level);
            }
        }
        Some(Sampler {
            target,
            base: base_format,
            min: p.min_filter,
            mag: p.mag_filter,
            wrap: p.wrap,
            border: crate::raster::rgba8(&bc),
            border_depth: bc[0],
            bias: (unit_bias + p.lod_bias).clamp(-MAX_LOD_BIAS, MAX_LOD_BIAS),
            min_lod: p.min_lod,
            max_lod: p.max_lod,
            depth,
            compare: (depth && p.compare).then_some(p.compare_func),
            depth_mode: p.depth_mode,
            levels,
            nlev,
            int2d,
        })
    }

    /// Whether the sampler compares depths (it reads r).
    pub fn compares(&self) -> bool {
        self.compare.is_some()
    }

    /// Whether sampling needs the level of detail (the filters differ, or
    /// mipmaps): otherwise [`Sampler::sample`] ignores the derivatives.
    #[inline(always)]
    pub fn needs_lod(&self) -> bool {
        self.min.is_mipmap() || self.min.is_linear() != self.mag.is_linear()
    }

    /// The texture colours (RGBA in [0, 1], the base format's missing
    /// components filled in: L as (L, L, L, 1), I as (I, I, I, I), A as
    /// (0, 0, 0, A)) of the lanes of `mask` at the projected coordinates `c`
    /// (s, t, r; the direction for cube maps) with their derivatives
    /// `d[k] = (∂c_k/∂x, ∂c_k/∂y)`. `rref` is the reference of a depth
    /// comparison (r / q).
    #[inline(always)]
    pub fn sample<S: Simd>(&self, s: S, mask: S::I, c: [S::F; 3], d: [[S::F; 2]; 3], rref: S::F) -> [S::F; 4] {
        if self.int2d {
            if let Some(t) = self.sample_int(s, mask, c, &d) {
                return t;
            }
        }
        let t = self.sample_float(s, mask, c, d, rref);
        let k = s.splat(1.0 / 255.0);
        [t[0] * k, t[1] * k, t[2] * k, t[3] * k]
    }

    /// [`Sampler::sample`] in float lanes, in [0, 255] scale: every target,
    /// filter, wrap mode and format.
    #[inline(always)]
    fn sample_float<S: Simd>(&self, s: S, mask: S::I, c: [S::F; 3], d: [[S::F; 2]; 3], rref: S::F) -> [S::F; 4] {
        let zero = s.splat(0.0);
        let (mut c, mut d) = (c, d);
        // Face offsets per lane (cube maps).
        let mut face = [0u32; 8];
        if self.target == TexTarget::Cube {
            let (x, y, z) = (s.to_f(c[0]), s.to_f(c[1]), s.to_f(c[2]));
            let (mut sc, mut tc, mut inv) = ([0f32; 8], [0f32; 8], [0f32; 8]);
            for j in 0..8 {
                let (ax, ay, az) = (x[j].abs(), y[j].abs(), z[j].abs());
                let (f, a, b, m) = if ax >= ay && ax >= az {
                    if x[j] >= 0.0 {
                        (0, -z[j], -y[j], ax)
                    } else {
                        (1, z[j], -y[j], ax)
                    }
                } else if ay >= az {
                    if y[j] >= 0.0 {
                        (2, x[j], z[j], ay)
                    } else {
                        (3, x[j], -z[j], ay)
                    }
                } else if z[j] >= 0.0 {
                    (4, x[j], -y[j], az)
                } else {
                    (5, -x[j], -y[j], az)
                };
                let r = if m > 0.0 { 0.5 / m } else { 0.0 };
                face[j] = (f * self.nlev) as u32;
                sc[j] = a * r + 0.5;
                tc[j] = b * r + 0.5;
                inv[j] = r;
            }
            let inv = s.set_f(inv);
            c = [s.set_f(sc), s.set_f(tc), zero];
            // The derivatives of the face coordinates, ignoring those of |ma|.
            let mut m = [zero; 2];
            for g in &d {
                for k in 0..2 {
                    m[k] = s.max(m[k], abs(s, g[k]) * inv);
                }
            }
            d = [m, m, [zero, zero]];
        }
        let (l0, l1, frac, lin) = self.levels_of(s, &d);
        let l0 = s.cvtt(l0);
        // Not `Option::map`: a closure would not inline the intrinsics.
        #[allow(clippy::manual_map)]
        let l1 = match l1 {
            Some(l) => Some(s.cvtt(l)),
            None => None,
        };
        let face_i = s.set_i(face);
        let a = self.sample_level(s, mask, s.add_i(l0, face_i), lin, c, rref);
        match l1 {
            Some(l1) if s.any(s.lt(zero, frac) & mask) => {
                let b = self.sample_level(s, mask, s.add_i(l1, face_i), lin, c, rref);
                lerp4(a, b, frac)
            }
            _ => a,
        }
    }

    /// Per lane from the derivatives `d` (of the face coordinates for cube
    /// maps): the level (an exact float index into a face's levels), the
    /// second level of *_MIPMAP_LINEAR and the weight of its texels, and
    /// whether the filter is LINEAR.
    #[inline(always)]
    fn levels_of<S: Simd>(&self, s: S, d: &[[S::F; 2]; 3]) -> (S::F, Option<S::F>, S::F, S::I) {
        let dims = self.target.dims();
        let (zero, one) = (s.splat(0.0), s.splat(1.0));
        if !self.needs_lod() {
            (zero, None, zero, if self.mag.is_linear() { s.splat_i(u32::MAX) } else { s.splat_i(0) })
        } else {
            let sz = &self.levels[0].size;
            let mut rho = zero;
            for k in 0..dims {
                let w = s.splat(sz[k]);
                rho = s.max(rho, s.max(abs(s, d[k][0]), abs(s, d[k][1])) * w);
            }
            // log2 of 0 (constant coordinates) is very negative: magnification.
            let rho = s.max(rho, s.splat(1e-30));
            let lambda = crate::lighting::eval::log2(s, rho) + s.splat(self.bias);
            let lambda = s.max(s.min(lambda, s.splat(self.max_lod)), s.splat(self.min_lod));
            let minify = s.lt(zero, lambda);
            let lin_min = if self.min.is_linear() { s.splat_i(u32::MAX) } else { s.splat_i(0) };
            let lin_mag = if self.mag.is_linear() { s.splat_i(u32::MAX) } else { s.splat_i(0) };
            let lin = s.select(minify, lin_min, lin_mag);
            let top = s.splat((self.nlev - 1) as f32);
            match self.min {
                TexFilter::NearestMipmapNearest | TexFilter::LinearMipmapNearest => {
                    // d = ⌈λ + ½⌉ − 1: the nearest level, ties to the larger image.
                    let x = lambda + s.splat(0.5);
                    let n = s.cvt_i(s.floor_i(x));
                    let lv = s.select_f(s.eq(n, x), n - one, n);
                    let lv = s.max(s.min(lv, top), zero);
                    let lv = s.select_f(minify, lv, zero);
                    (lv, None, zero, lin)
                }
                TexFilter::NearestMipmapLinear | TexFilter::LinearMipmapLinear => {
                    let fl = s.cvt_i(s.floor_i(lambda));
                    let lv0 = s.max(s.min(fl, top), zero);
                    let f = s.select_f(s.lt(fl, top), lambda - fl, zero);
                    let f = s.select_f(minify, s.max(f, zero), zero);
                    let lv0 = s.select_f(minify, lv0, zero);
                    let lv1 = s.min(lv0 + one, top);
                    (lv0, Some(lv1), f, lin)
                }
                _ => (zero, None, zero, lin),
            }
        }
    }

    /// [`Sampler::sample`] on the integer path (`int2d`: a 2D colour image,
    /// LINEAR filters, REPEAT on power-of-two sizes or CLAMP_TO_EDGE, no
    /// border), as Mesa's llvmpipe filters RGBA8: texel positions in
    /// fixed point with 8 fraction bits, so the weights are quantized to
    /// 1/256 (truncated), and the four texels of a level blended exactly
    /// in integers ([`Sampler::bilinear`]); the two levels of
    /// LINEAR_MIPMAP_LINEAR in float. The level of detail is the float
    /// path's. Every lane's level must be one of two adjacent levels (two
    /// 2x2 quads of a group may straddle a level boundary: then three
    /// levels are filtered and each lane takes its own); else `None`, and
    /// the float path samples.
    #[inline(always)]
    fn sample_int<S: Simd>(&self, s: S, mask: S::I, c: [S::F; 3], d: &[[S::F; 2]; 3]) -> Option<[S::F; 4]> {
        let zero = s.splat(0.0);
        let (l0, l1, frac, _) = self.levels_of(s, d);
        // The lanes' levels (branch-free: the masks are irregular).
        let lmin = s.to_f(s.select_f(mask, l0, s.splat(f32::MAX)));
        let lmax = s.to_f(s.select_f(mask, l0, s.splat(-1.0)));
        let (mut lo, mut hi) = (lmin[0], lmax[0]);
        for j in 1..8 {
            lo = lo.min(lmin[j]);
            hi = hi.max(lmax[j]);
        }
        if hi < 0.0 {
            return Some([zero; 4]);
        }
        if hi > lo + 1.0 {
            return None;
        }
        let (lo, hi) = (lo as usize, hi as usize);
        // REPEAT reads the fractional part of the coordinate (at every level).
        let mut u = [c[0], c[1]];
        for k in 0..2 {
            if self.wrap[k] == TexWrap::Repeat {
                u[k] = c[k] - s.cvt_i(s.floor_i(c[k]));
            }
        }
        let top = self.nlev - 1;
        let trilinear = l1.is_some() && s.any(s.lt(zero, frac) & mask);
        let at_lo = s.eq(l0, s.splat(lo as f32));
        // Lanes at `lo` read levels lo (and lo + 1), the others lo + 1 (and lo + 2).
        let n = if hi > lo {
            if trilinear && s.any(s.andnot(at_lo, mask) & s.lt(zero, frac)) {
                3
            } else {
                2
            }
        } else if trilinear {
            2
        } else {
            1
        };
        let mut r = [[zero; 4]; 3];
        for (i, t) in r.iter_mut().enumerate().take(n) {
            *t = self.bilinear(s, &self.levels[(lo + i).min(top)], &u);
        }
        let out = if n == 1 {
            r[0]
        } else {
            let first = if hi > lo { select4(s, at_lo, r[0], r[1]) } else { r[0] };
            if trilinear {
                let second = if n == 3 { select4(s, at_lo, r[1], r[2]) } else { r[1] };
                lerp4(first, second, frac)
            } else {
                first
            }
        };
        // From 16 fraction bits in [0, 255] scale to [0, 1].
        let k = s.splat(1.0 / (65536.0 * 255.0));
        Some([out[0] * k, out[1] * k, out[2] * k, out[3] * k])
    }

    /// One level of the integer path for all lanes: the texel indices and
    /// weights per axis ([`Sampler::axis`]), the four texels, then each
    /// row blended with the weights of x on the packed texels (R and B, G
    /// and A as two 16-bit fields of a lane: 8.8 fixed point, exact, no
    /// carry between the fields), the two rows per channel with those of y
    /// (16 fraction bits, exact; below 2^24, so exact as floats too).
    ///
    /// The texels come from the level's 2x2 blocks ([`Quads`], one load
    /// per lane; its wrap to 0 at the last column and row is REPEAT's, and
    /// CLAMP_TO_EDGE gives the second texel weight 0 there) or, for levels
    /// too large to have blocks, from four gathers.
    #[inline(always)]
    fn bilinear<S: Simd>(&self, s: S, lv: &Lv, u: &[S::F; 2]) -> [S::F; 4] {
        let (x0, x1, wx) = self.axis(s, 0, lv, u[0]);
        let (y0, y1, wy) = self.axis(s, 1, lv, u[1]);
        let row = s.splat_i(lv.row as u32);
        let r0 = s.mul_lo(y0, row);
        let [t00, t10, t01, t11] = match lv.level.quads.get() {
            Some(q) => s.load4(q, s.add_i(r0, x0)),
            None => {
                let r1 = s.mul_lo(y1, row);
                let data = &lv.level.texels[..];
                [s.gather(data, s.add_i(r0, x0)), s.gather(data, s.add_i(r0, x1)), s.gather(data, s.add_i(r1, x0)), s.gather(data, s.add_i(r1, x1))]
            }
        };
        let (c255, one) = (s.splat_i(255), s.splat_i(1));
        // Weights of the first texel: 256 − w (w ≤ 255).
        let wx0 = s.add_i(s.andnot(wx, c255), one);
        let wy0 = s.add_i(s.andnot(wy, c255), one);
        let m8 = s.splat_i(0x00ff_00ff);
        let e0 = blend(s, t00 & m8, wx0, t10 & m8, wx);
        let o0 = blend(s, s.shr(t00, 8) & m8, wx0, s.shr(t10, 8) & m8, wx);
        let e1 = blend(s, t01 & m8, wx0, t11 & m8, wx);
        let o1 = blend(s, s.shr(t01, 8) & m8, wx0, s.shr(t11, 8) & m8, wx);
        let m16 = s.splat_i(0xffff);
        let r = blend(s, e0 & m16, wy0, e1 & m16, wy);
        let b = blend(s, s.shr(e0, 16), wy0, s.shr(e1, 16), wy);
        let g = blend(s, o0 & m16, wy0, o1 & m16, wy);
        let a = blend(s, s.shr(o0, 16), wy0, s.shr(o1, 16), wy);
        [s.cvt_i(r), s.cvt_i(g), s.cvt_i(b), s.cvt_i(a)]
    }

    /// Axis `k` of level `lv` on the integer path for coordinate `u` (the
    /// fractional part of the coordinate for REPEAT, else the coordinate):
    /// the two texel indices and the weight of the second in 1/256. The
    /// position (u w − ½) in 1/256 texels is truncated after a clamp that
    /// also catches NaN. REPEAT adds a whole image width, so that the
    /// position is positive, and wraps the indices with the power-of-two
    /// mask; CLAMP_TO_EDGE clamps the position to [0, w − 1], so that the
    /// indices need no clamp: at w − 1 the second index is w, but its
    /// weight is 0 (and the gather clamps the index to the image).
    #[inline(always)]
    fn axis<S: Simd>(&self, s: S, k: usize, lv: &Lv, u: S::F) -> (S::I, S::I, S::I) {
        let w = lv.size[k];
        let (zero, one) = (s.splat(0.0), s.splat_i(1));
        let w256 = s.splat(256.0 * w);
        if self.wrap[k] == TexWrap::Repeat {
            let x = u * w256 + s.splat(256.0 * w - 128.0);
            let xi = s.cvtt(s.max(s.min(x, s.splat(16_777_216.0)), zero));
            let i = s.shr(xi, 8);
            let m = s.splat_i(lv.isize[k] as u32 - 1);
            (i & m, s.add_i(i, one) & m, xi & s.splat_i(255))
        } else {
            let x = u * w256 - s.splat(128.0);
            let xi = s.cvtt(s.max(s.min(x, s.splat(256.0 * (w - 1.0))), zero));
            let i = s.shr(xi, 8);
            (i, s.add_i(i, one), xi & s.splat_i(255))
        }
    }

    /// One level per lane (`lvl`: index into `levels`), NEAREST or LINEAR per lane.
    #[inline(always)]
    fn sample_level<S: Simd>(&self, s: S, mask: S::I, lvl: S::I, lin: S::I, c: [S::F; 3], rref: S::F) -> [S::F; 4] {
        let dims = self.target.dims();
        let li = s.to_i(lvl);
        let same = li.iter().all(|&l| l == li[0]);
        if same && !self.depth {
            if let Some(lv) = self.levels.get(li[0] as usize) {
                if lv.border == 0 && !lv.level.texels.is_empty() && lv.level.texels.len() < 1 << 24 {
                    return self.sample_fast(s, lv, mask, lin, c);
                }
            }
        }
        let size = |k: usize| -> S::F {
            if same {
                s.splat(self.levels[li[0] as usize].size[k])
            } else {
                s.set_f(std::array::from_fn(|j| self.levels.get(li[j] as usize).map_or(1.0, |l| l.size[k])))
            }
        };
        let zero = s.splat(0.0);
        let half = s.select_f(lin, s.splat(0.5), zero);
        // Per dimension: the two indices (as exact floats) and the weight of the second.
        let mut idx = [[s.splat_i(0); 2]; 3];
        let mut wt = [zero; 3];
        for k in 0..dims {
            let w = size(k);
            let x = self.wrap_coord(s, k, c[k], w) - half;
            let i0 = s.cvt_i(s.floor_i(x));
            wt[k] = s.select_f(lin, x - i0, zero);
            let i1 = i0 + s.splat(1.0);
            let (i0, i1) = (self.wrap_index(s, k, i0, w, lin), self.wrap_index(s, k, i1, w, lin));
            idx[k] = [s.floor_i(i0), s.floor_i(i1)];
        }
        let any_lin = s.any(lin & mask);
        let m = s.to_i(mask);
        let corners = if any_lin { 1 << dims } else { 1 };
        let ix = [s.to_i(idx[0][0]), s.to_i(idx[0][1])];
        let iy = [s.to_i(idx[1][0]), s.to_i(idx[1][1])];
        let iz = [s.to_i(idx[2][0]), s.to_i(idx[2][1])];
        let out;
        // Texels of each corner, lane by lane.
        let corner = |n: usize| -> [S::F; 4] {
            let (cx, cy, cz) = (n & 1, (n >> 1) & 1, (n >> 2) & 1);
            if self.depth {
                let mut v = [0f32; 8];
                let rr = s.to_f(rref);
                for j in 0..8 {
                    if m[j] == 0 {
                        continue;
                    }
                    let d = self.fetch(li[j], ix[cx][j], iy[cy][j], iz[cz][j]).map_or(self.border_depth, f32::from_bits);
                    v[j] = match self.compare {
                        None => d * 255.0,
                        Some(f) => {
                            let r = rr[j].clamp(0.0, 1.0);
                            if compare(f, r, d) {
                                255.0
                            } else {
                                0.0
                            }
                        }
                    };
                }
                let v = s.set_f(v);
                match self.depth_mode {
                    DepthMode::Luminance => [v, v, v, s.splat(255.0)],
                    DepthMode::Intensity => [v, v, v, v],
                    DepthMode::Alpha => [zero, zero, zero, v],
                }
            } else {
                let mut t = [0u32; 8];
                for j in 0..8 {
                    if m[j] != 0 {
                        t[j] = self.fetch(li[j], ix[cx][j], iy[cy][j], iz[cz][j]).unwrap_or(self.border);
                    }
                }
                unpack(s, s.set_i(t))
            }
        };
        if corners == 1 {
            return corner(0);
        }
        // Blend corners dimension by dimension.
        let lerp = lerp4::<S::F>;
        match dims {
            1 => {
                out = lerp(corner(0), corner(1), wt[0]);
            }
            2 => {
                let r0 = lerp(corner(0), corner(1), wt[0]);
                let r1 = lerp(corner(2), corner(3), wt[0]);
                out = lerp(r0, r1, wt[1]);
            }
            _ => {
                let r0 = lerp(corner(0), corner(1), wt[0]);
                let r1 = lerp(corner(2), corner(3), wt[0]);
                let p0 = lerp(r0, r1, wt[1]);
                let r2 = lerp(corner(4), corner(5), wt[0]);
                let r3 = lerp(corner(6), corner(7), wt[0]);
                let p1 = lerp(r2, r3, wt[1]);
                out = lerp(p0, p1, wt[2]);
            }
        }
        out
    }

    /// [`Sampler::sample_level`] when every lane reads the same level, a
    /// borderless colour image of fewer than 2^24 texels: indices computed
    /// exactly in float lanes, texels fetched by [`Simd::gather`], the
    /// border colour selected for indices outside the image.
    #[inline(always)]
    fn sample_fast<S: Simd>(&self, s: S, lv: &Lv, mask: S::I, lin: S::I, c: [S::F; 3]) -> [S::F; 4] {
        let dims = self.target.dims();
        let (zero, one) = (s.splat(0.0), s.splat(1.0));
        let all = s.splat_i(u32::MAX);
        let half = s.select_f(lin, s.splat(0.5), zero);
        let data = &lv.level.texels[..];
        let mut i0 = [zero; 3];
        let mut i1 = [zero; 3];
        let mut wt = [zero; 3];
        let mut v0 = [all; 3];
        let mut v1 = [all; 3];
        let mut border = false;
        for k in 0..dims {
            let w = s.splat(lv.size[k]);
            let x = self.wrap_coord(s, k, c[k], w) - half;
            let f = s.cvt_i(s.floor_i(x));
            wt[k] = s.select_f(lin, x - f, zero);
            i0[k] = self.wrap_index(s, k, f, w, lin);
            i1[k] = self.wrap_index(s, k, f + one, w, lin);
            if matches!(self.wrap[k], TexWrap::Clamp | TexWrap::ClampToBorder) {
                border = true;
                let top = w - one;
                v0[k] = s.le(zero, i0[k]) & s.le(i0[k], top);
                v1[k] = s.le(zero, i1[k]) & s.le(i1[k], top);
            }
        }
        let g = Fetch { data, dims, row: s.splat(lv.row as f32), slice: s.splat(lv.slice as f32), border, bc: s.splat_i(self.border) };
        if !s.any(lin & mask) {
            return g.texel(s, i0[0], i0[1], i0[2], v0[0] & v0[1] & v0[2]);
        }
        match dims {
            1 => g.row(s, &i0, &i1, &v0, &v1, wt[0], zero, all, zero, all),
            2 => {
                let r0 = g.row(s, &i0, &i1, &v0, &v1, wt[0], i0[1], v0[1], zero, all);
                let r1 = g.row(s, &i0, &i1, &v0, &v1, wt[0], i1[1], v1[1], zero, all);
                lerp4(r0, r1, wt[1])
            }
            _ => {
                let r0 = g.row(s, &i0, &i1, &v0, &v1, wt[0], i0[1], v0[1], i0[2], v0[2]);
                let r1 = g.row(s, &i0, &i1, &v0, &v1, wt[0], i1[1], v1[1], i0[2], v0[2]);
                let r2 = g.row(s, &i0, &i1, &v0, &v1, wt[0], i0[1], v0[1], i1[2], v1[2]);
                let r3 = g.row(s, &i0, &i1, &v0, &v1, wt[0], i1[1], v1[1], i1[2], v1[2]);
                lerp4(lerp4(r0, r1, wt[1]), lerp4(r2, r3, wt[1]), wt[2])
            }
        }
    }

    /// The texel at (i, j, k) of level `l` (indices without the border
    /// offset); `None` outside the stored image (the border colour applies).
    #[inline(always)]
    fn fetch(&self, l: u32, i: u32, j: u32, k: u32) -> Option<u32> {
        let lv = self.levels.get(l as usize)?;
        let b = lv.border;
        let (i, j, k) = ((i as i32).wrapping_add(b), (j as i32).wrapping_add(b), (k as i32).wrapping_add(b));
        let st = [lv.isize[0] + 2 * b, lv.isize[1] + 2 * b, lv.isize[2] + 2 * b];
        let dims = self.target.dims();
        if i < 0 || i >= st[0] {
            return None;
        }
        if dims >= 2 && (j < 0 || j >= st[1]) {
            return None;
        }
        if dims >= 3 && (k < 0 || k >= st[2]) {
            return None;
        }
        let (j, k) = (if dims >= 2 { j as usize } else { 0 }, if dims >= 3 { k as usize } else { 0 });
        lv.level.texels.get(k * lv.slice + j * lv.row + i as usize).copied()
    }

    /// Coordinate `k` in texels of a level `w` wide, after REPEAT or
    /// MIRRORED_REPEAT and GL_CLAMP's or CLAMP_TO_BORDER's coordinate clamp.
    #[inline(always)]
    fn wrap_coord<S: Simd>(&self, s: S, k: usize, c: S::F, w: S::F) -> S::F {
        let (zero, one) = (s.splat(0.0), s.splat(1.0));
        match self.wrap[k] {
            TexWrap::Repeat => (c - s.cvt_i(s.floor_i(c))) * w,
            TexWrap::MirroredRepeat => {
                let f = c - s.splat(2.0) * s.cvt_i(s.floor_i(c * s.splat(0.5)));
                let f = s.select_f(s.lt(one, f), s.splat(2.0) - f, f);
                f * w
            }
            TexWrap::Clamp => s.max(s.min(c, one), zero) * w,
            TexWrap::ClampToEdge => s.max(s.min(c, one), zero) * w,
            TexWrap::ClampToBorder => {
                let x = c * w;
                s.max(s.min(x, w + s.splat(0.5)), s.splat(-0.5))
            }
        }
    }

    /// Texel index `i` (an exact float) of a level `w` wide after the wrap
    /// mode: REPEAT wraps, the edge clamps clamp, the others keep indices
    /// just outside the image (border texels or the border colour).
    #[inline(always)]
    fn wrap_index<S: Simd>(&self, s: S, k: usize, i: S::F, w: S::F, lin: S::I) -> S::F {
        let zero = s.splat(0.0);
        let top = w - s.splat(1.0);
        match self.wrap[k] {
            TexWrap::Repeat => {
                let i = s.select_f(s.lt(i, zero), i + w, i);
                s.select_f(s.lt(top, i), i - w, i)
            }
            TexWrap::ClampToEdge | TexWrap::MirroredRepeat => s.max(s.min(i, top), zero),
            // GL_CLAMP clamps the coordinate to [0, 1]: NEAREST reads an
            // edge texel even at c = 1; LINEAR blends with the border.
            TexWrap::Clamp => s.select_f(lin, s.max(s.min(i, w), s.splat(-1.0)), s.max(s.min(i, top), zero)),
            TexWrap::ClampToBorder => s.max(s.min(i, w), s.splat(-1.0)),
        }
    }
}

/// The texels of one level for [`Sampler::sample_fast`] (methods, not
/// closures, so that they inline into the SIMD level's code).
struct Fetch<'a, S: Simd> {
    data: &'a [u32],
    dims: usize,
    row: S::F,
    slice: S::F,
    /// Some dimension clamps to the border: invalid lanes take `bc`.
    border: bool,
    bc: S::I,
}

impl<S: Simd> Fetch<'_, S> {
    /// The texel at (x, y, z) (exact float indices), the border colour where `valid` is false.
    #[inline(always)]
    fn texel(&self, s: S, x: S::F, y: S::F, z: S::F, valid: S::I) -> [S::F; 4] {
        let mut f = x;
        if self.dims >= 2 {
            f = f + y * self.row;
        }
        if self.dims >= 3 {
            f = f + z * self.slice;
        }
        let t = s.gather(self.data, s.cvtt(f));
        unpack(s, if self.border { s.select(valid, t, self.bc) } else { t })
    }

    /// The two texels of row (y, z) blended by `w`.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn row(&self, s: S, i0: &[S::F; 3], i1: &[S::F; 3], v0: &[S::I; 3], v1: &[S::I; 3], w: S::F, y: S::F, vy: S::I, z: S::F, vz: S::I) -> [S::F; 4] {
        let a = self.texel(s, i0[0], y, z, v0[0] & vy & vz);
        let b = self.texel(s, i1[0], y, z, v1[0] & vy & vz);
        lerp4(a, b, w)
    }
}

/// a + (b − a) w per channel.
#[inline(always)]
fn lerp4<F: Copy + std::ops::Add<Output = F> + std::ops::Sub<Output = F> + std::ops::Mul<Output = F>>(a: [F; 4], b: [F; 4], w: F) -> [F; 4] {
    [a[0] + (b[0] - a[0]) * w, a[1] + (b[1] - a[1]) * w, a[2] + (b[2] - a[2]) * w, a[3] + (b[3] - a[3]) * w]
}

/// `a wa + b wb` per lane (integer).
#[inline(always)]
fn blend<S: Simd>(s: S, a: S::I, wa: S::I, b: S::I, wb: S::I) -> S::I {
    s.add_i(s.mul_lo(a, wa), s.mul_lo(b, wb))
}

/// `m ? a : b` per channel.
#[inline(always)]
fn select4<S: Simd>(s: S, m: S::I, a: [S::F; 4], b: [S::F; 4]) -> [S::F; 4] {
    [s.select_f(m, a[0], b[0]), s.select_f(m, a[1], b[1]), s.select_f(m, a[2], b[2]), s.select_f(m, a[3], b[3])]
}

/// |x| per lane.
#[inline(always)]
fn abs<S: Simd>(s: S, x: S::F) -> S::F {
    s.max(x, s.splat(0.0) - x)
}

/// RGBA8 texels to four channels in [0, 255] scale.
#[inline(always)]
pub fn unpack<S: Simd>(s: S, t: S::I) -> [S::F; 4] {
    let m = s.splat_i(0xff);
    [s.cvt_i(t & m), s.cvt_i(s.shr(t, 8) & m), s.cvt_i(s.shr(t, 16) & m), s.cvt_i(s.shr(t, 24))]
}

/// The depth comparison of ARB_shadow: r against the texel's depth d.
#[inline(always)]
fn compare(f: CompareFunc, r: f32, d: f32) -> bool {
    match f {
        CompareFunc::Never => false,
        CompareFunc::Less => r < d,
        CompareFunc::Equal => r == d,
        CompareFunc::Lequal => r <= d,
        CompareFunc::Greater => r > d,
        CompareFunc::Notequal => r != d,
        CompareFunc::Gequal => r >= d,
        CompareFunc::Always => true,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::simd::{dispatch, Kernel, Level as SimdLevel};

    /// One call of [`Sampler::sample`] on 8 lanes, for [`dispatch`].
    struct Call<'a> {
        sampler: &'a Sampler,
        mask: [u32; 8],
        c: [[f32; 8]; 3],
        d: [[[f32; 8]; 2]; 3],
    }

    impl Kernel for Call<'_> {
        type Out = [[f32; 8]; 4];
        fn run<S: Simd>(self, s: S) -> [[f32; 8]; 4] {
            let c = [s.set_f(self.c[0]), s.set_f(self.c[1]), s.set_f(self.c[2])];
            let mut d = [[s.splat(0.0); 2]; 3];
            for (dk, sk) in d.iter_mut().zip(&self.d) {
                for (da, sa) in dk.iter_mut().zip(sk) {
                    *da = s.set_f(*sa);
                }
            }
            let t = self.sampler.sample(s, s.set_i(self.mask), c, d, s.splat(0.0));
            [s.to_f(t[0]), s.to_f(t[1]), s.to_f(t[2]), s.to_f(t[3])]
        }
    }

    struct Rng(u32);
    impl Rng {
        fn next(&mut self) -> u32 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 17;
            self.0 ^= self.0 << 5;
            self.0
        }
        fn f(&mut self, lo: f32, hi: f32) -> f32 {
            lo + (hi - lo) * (self.next() % 1_000_000) as f32 / 1_000_000.0
        }
    }

    /// A 2D RGBA8 object of random texels, `w` x `h`, with all its mipmaps.
    fn object(r: &mut Rng, w: u32, h: u32, params: TexParams) -> TexObject {
        let mut obj = TexObject { target: Some(TexTarget::D2), params, ..Default::default() };
        let (mut w, mut h, mut l) = (w, h, 0);
        loop {
            let texels = (0..w * h).map(|_| r.next()).collect();
            obj.faces[0][l] = Some(Arc::new(Level {
                size: [w, h, 1],
                border: 0,
                internal: crate::enums::GL_RGBA8,
                base: BaseFormat::Rgba,
                bits: [8, 8, 8, 8, 0, 0, 0],
                dims: 2,
                prec: [8; 4],
                wide: Vec::new(),
                texels,
                quads: Quads::default(),
            }));
            if w == 1 && h == 1 {
                break obj;
            }
            (w, h, l) = ((w / 2).max(1), (h / 2).max(1), l + 1);
        }
    }

    /// The integer path: bit-identical on every SIMD level, and within
    /// 2/255 of the float path, for random coordinates and derivatives
    /// (levels of detail from magnification to the smallest level, lanes
    /// of a group on different levels), filters and wrap modes.
    #[test]
    fn integer_path_matches_float_path_and_simd_levels() {
        let mut r = Rng(0x1234_5678);
        let filters = [TexFilter::Linear, TexFilter::LinearMipmapNearest, TexFilter::LinearMipmapLinear];
        let wraps = [TexWrap::Repeat, TexWrap::ClampToEdge];
        let mut int_calls = 0;
        for case in 0..48 {
            let min_filter = filters[case % 3];
            let wrap = [wraps[(case / 3) % 2], wraps[(case / 6) % 2], TexWrap::Repeat];
            let (w, h) = if case % 8 == 7 && !wrap[..2].contains(&TexWrap::Repeat) { (5, 3) } else { (1 << (r.next() % 6), 1 << (r.next() % 6)) };
            let params = TexParams { min_filter, mag_filter: TexFilter::Linear, wrap, ..Default::default() };
            let obj = object(&mut r, w, h, params);
            let Some(int) = Sampler::new(&obj, TexTarget::D2, r.f(-0.5, 0.5)) else {
                // Incomplete (a non-power-of-two chain): nothing to test.
                continue;
            };
            assert!(int.int2d, "case {case}: the integer path applies");
            let mut float = int.clone();
            float.int2d = false;
            // The same sampler on copies of the levels, which have no 2x2 blocks: gathers.
            let mut gathers = int.clone();
            for l in &mut gathers.levels {
                l.level = Arc::new((*l.level).clone());
                assert!(l.level.quads.get().is_none());
            }
            for _ in 0..200 {
                let spread = r.f(0.0, 1.0);
                let base = r.f(-8.0, 3.0);
                let (c0, c1) = (r.f(-3.0, 3.0), r.f(-3.0, 3.0));
                let call = |r: &mut Rng| {
                    let mask: [u32; 8] = std::array::from_fn(|_| if r.next() % 5 == 0 { 0 } else { u32::MAX });
                    let c = [std::array::from_fn(|_| c0 + r.f(-0.1, 0.1)), std::array::from_fn(|_| c1 + r.f(-0.1, 0.1)), [0.0; 8]];
                    let d = std::array::from_fn(|_| std::array::from_fn(|_| std::array::from_fn(|_| (base + spread * r.f(-2.0, 2.0)).exp2() * if r.next() % 2 == 0 { 1.0 } else { -1.0 })));
                    (mask, c, d)
                };
                let (mask, c, d) = call(&mut r);
                let want = dispatch(SimdLevel::Scalar, Call { sampler: &float, mask, c, d });
                let got = dispatch(SimdLevel::Scalar, Call { sampler: &int, mask, c, d });
                let via_gathers = dispatch(SimdLevel::Scalar, Call { sampler: &gathers, mask, c, d });
                assert_eq!(got.map(|ch| ch.map(f32::to_bits)), via_gathers.map(|ch| ch.map(f32::to_bits)), "case {case}: blocks and gathers differ");
                for level in SimdLevel::available() {
                    let other = dispatch(level, Call { sampler: &int, mask, c, d });
                    for ch in 0..4 {
                        for j in 0..8 {
                            assert_eq!(other[ch][j].to_bits(), got[ch][j].to_bits(), "case {case}: {level:?} differs from scalar");
                        }
                    }
                }
                for ch in 0..4 {
                    for j in 0..8 {
                        if mask[j] != 0 {
                            let e = (got[ch][j] - want[ch][j]).abs() * 255.0;
                            assert!(e <= 2.01, "case {case} ({w}x{h}, {min_filter:?}, {wrap:?}): lane {j} channel {ch}: {} against {}", got[ch][j] * 255.0, want[ch][j] * 255.0);
                        }
                    }
                }
                int_calls += 1;
            }
        }
        assert!(int_calls > 2000);
    }
}
