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
//! Texel fetches are scalar per lane (a gather); the rest is SIMD.

use super::{BaseFormat, Level, TexObject, TexParams, MAX_LEVELS, MAX_LOD_BIAS};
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
        })
    }

    /// Whether the sampler compares depths (it reads r).
    pub fn compares(&self) -> bool {
        self.compare.is_some()
    }

    /// Whether sampling needs the level of detail (the filters differ, or mipmaps).
    #[inline(always)]
    fn needs_lod(&self) -> bool {
        self.min.is_mipmap() || self.min.is_linear() != self.mag.is_linear()
    }

    /// The texture colours (RGBA in [0, 255] scale, the base format's
    /// missing components filled in: L as (L, L, L, 255), I as (I, I, I, I),
    /// A as (0, 0, 0, A)) of the lanes of `mask` at the projected
    /// coordinates `c` (s, t, r; the direction for cube maps) with their
    /// derivatives `d[k] = (∂c_k/∂x, ∂c_k/∂y)`. `rref` is the reference of
    /// a depth comparison (r / q).
    #[inline(always)]
    pub fn sample<S: Simd>(&self, s: S, mask: S::I, c: [S::F; 3], d: [[S::F; 2]; 3], rref: S::F) -> [S::F; 4] {
        let dims = self.target.dims();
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
        let one = s.splat(1.0);
        // Per lane: level (index into `levels`), second level and its weight, LINEAR.
        let (l0, l1, frac, lin) = if !self.needs_lod() {
            (s.splat_i(0), None, zero, if self.mag.is_linear() { s.splat_i(u32::MAX) } else { s.splat_i(0) })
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
                    (s.cvtt(lv), None, zero, lin)
                }
                TexFilter::NearestMipmapLinear | TexFilter::LinearMipmapLinear => {
                    let fl = s.cvt_i(s.floor_i(lambda));
                    let lv0 = s.max(s.min(fl, top), zero);
                    let f = s.select_f(s.lt(fl, top), lambda - fl, zero);
                    let f = s.select_f(minify, s.max(f, zero), zero);
                    let lv0 = s.select_f(minify, lv0, zero);
                    let lv1 = s.min(lv0 + one, top);
                    (s.cvtt(lv0), Some(s.cvtt(lv1)), f, lin)
                }
                _ => (s.splat_i(0), None, zero, lin),
            }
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
