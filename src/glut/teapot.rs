//! glutSolidTeapot / glutWireTeapot (and the teacup and teaspoon of the same
//! teaset, at the end): Newell's teapot as freeglut 3.4 draws it.
//!
//! The control points are Martin Newell's public-domain teapot data (32
//! bicubic Bézier patches over 306 vertices). How freeglut 3.4 tessellates
//! them was measured, not read: its glDrawElements calls were logged (an
//! LD_PRELOAD shim printing the vertex, normal and texture-coordinate arrays
//! it points at, freeglut 3.4.0 + Mesa 22.3 under xvfb), and every vertex,
//! normal and texture coordinate below reproduces that log within float
//! rounding (about 4e-7):
//!
//! - freeglut draws 32 patches in the order of [`FREEGLUT_PATCHES`]: the rim,
//!   the two body rings, the lid's two rings and the bottom, each as four
//!   quarter-turns (a Newell patch and its copies mirrored in x and y), then
//!   the handle, the spout (two halves each: a Newell patch and its mirror in
//!   y with the rows reversed, so it keeps its orientation).
//! - The pot stands on y: a point (x, y, z) of the data is drawn at
//!   size/2 · (x, z − 1.575, −y) (centred on its height of 3.15).
//! - The lid's top row: freeglut's first row of the lid patches is not four
//!   copies of the apex (0, 0, 3.15) but runs through the two points 0.002
//!   off it (the data's vertices 204, 205 and 215), see [`lid_top_row`].
//! - A patch is evaluated on an n × n grid (n = 8 solid, 10 wire) at
//!   u = i/(n−1) down the rows, v = j/(n−1) along them; the normal is
//!   ∂P/∂v × ∂P/∂u, normalised, except on the degenerate first row of the
//!   lid (drawn (0, 1, 0)) and of the bottom ((0, −1, 0)).
//! - Solid: one GL_TRIANGLES batch, per patch and grid cell (i, j) with
//!   a = i·n + j the triangles (a, a+n, a+n+1), (a, a+n+1, a+1); each vertex
//!   has the texture coordinate (i/7, j/7). Wire: GL_LINE_STRIPs without
//!   texture coordinates, first for every patch its n strips down the
//!   columns (fixed j), then for every patch its n strips along the rows.
//! - The teacup and teaspoon ([`teacup`], [`teaspoon`]) were measured the
//!   same way (tools/glut_array_log.c): the same 8 × 8 / 10 × 10 grids,
//!   triangles, strips, normals and texture coordinates, from Newell's data
//!   placed, mirrored and ordered as their functions say; every logged
//!   position is reproduced within 1.3e-6 and every normal within 1.4e-5
//!   (4.4e-4 at the spoon's degenerate tip).
//! - The triangles are clockwise seen from outside, against their normals
//!   (old GLUT drew the teapot under glFrontFace(GL_CW); freeglut 3.4 leaves
//!   glFrontFace alone, so culling GL_BACK keeps the inside): so are ours.

use super::teaset_data::{TEACUP_PATCHES, TEACUP_VERTICES, TEASPOON_VERTICES};
use crate::glu::GlSink;

const GL_LINE_STRIP: u32 = 0x0003;
const GL_TRIANGLES: u32 = 0x0004;

/// freeglut's 32 patches in drawing order: (Newell patch, mirror x, mirror y,
/// rows reversed).
const FREEGLUT_PATCHES: [(usize, bool, bool, bool); 32] = [
    (0, false, false, false),
    (1, true, true, false),
    (0, true, true, false),
    (1, false, false, false),
    (4, false, false, false),
    (5, true, true, false),
    (4, true, true, false),
    (5, false, false, false),
    (8, false, false, false),
    (9, true, true, false),
    (8, true, true, false),
    (9, false, false, false),
    (20, false, false, false),
    (21, true, true, false),
    (20, true, true, false),
    (21, false, false, false),
    (24, false, false, false),
    (25, true, true, false),
    (24, true, true, false),
    (25, false, false, false),
    (29, true, true, false),
    (28, false, false, false),
    (29, false, false, false),
    (28, true, true, false),
    (12, false, false, false),
    (12, false, true, true),
    (14, false, false, false),
    (14, false, true, true),
    (16, false, false, false),
    (16, false, true, true),
    (18, false, false, false),
    (18, false, true, true),
];

/// The first control-point row of the lid patches 20 and 21 as freeglut
/// draws them (measured; the data's rows are four copies of the apex).
fn lid_top_row(patch: usize) -> Option<[u16; 4]> {
    match patch {
        20 => Some([203, 204, 205, 203]),
        21 => Some([203, 215, 204, 203]),
        _ => None,
    }
}

/// The Bernstein polynomials of degree 3 at `t`, and their derivatives.
fn bernstein(t: f64) -> ([f64; 4], [f64; 4]) {
    let s = 1.0 - t;
    (
        [s * s * s, 3.0 * t * s * s, 3.0 * t * t * s, t * t * t],
        [-3.0 * s * s, 3.0 * s * s - 6.0 * t * s, 6.0 * t * s - 3.0 * t * t, 3.0 * t * t],
    )
}

/// A patch's 4 × 4 control points (rows around the pot), mirrored and
/// reordered as freeglut draws it, in the data's coordinates (z up).
fn control_points(k: usize) -> [[[f64; 3]; 4]; 4] {
    let (p, mx, my, rev) = FREEGLUT_PATCHES[k];
    let mut idx = PATCHES[p];
    if let Some(row) = lid_top_row(p) {
        idx[..4].copy_from_slice(&row);
    }
    let mut cp = [[[0.0; 3]; 4]; 4];
    for (r, row) in cp.iter_mut().enumerate() {
        let src = if rev { 3 - r } else { r };
        for (c, pt) in row.iter_mut().enumerate() {
            let [x, y, z] = VERTICES[usize::from(idx[src * 4 + c])];
            *pt = [if mx { -x } else { x }, if my { -y } else { y }, z];
        }
    }
    cp
}

/// A patch's control points in the drawing frame (y up, for size 1).
type Patch = [[[f64; 3]; 4]; 4];

/// Teapot patch `k` in the drawing frame: (x, y, z) of the data at
/// 1/2 · (x, z − 1.575, −y).
fn teapot_patch(k: usize) -> Patch {
    control_points(k).map(|row| row.map(|[x, y, z]| [x * 0.5, (z - 1.575) * 0.5, -y * 0.5]))
}

/// A patch evaluated on an `n` × `n` grid: (position, normal, texture
/// coordinate) at index i·n + j, positions scaled by `size`; `top`, the
/// normal of a degenerate first row.
fn grid(cp: &Patch, n: usize, size: f64, top: Option<[f64; 3]>) -> Vec<([f32; 3], [f32; 3], [f32; 2])> {
    let last = (n - 1) as f64;
    let mut out = Vec::with_capacity(n * n);
    for i in 0..n {
        let (bu, du) = bernstein(i as f64 / last);
        for j in 0..n {
            let (bv, dv) = bernstein(j as f64 / last);
            let mut p = [0.0f64; 3];
            let mut u = [0.0f64; 3];
            let mut v = [0.0f64; 3];
            for r in 0..4 {
                for c in 0..4 {
                    for a in 0..3 {
                        let q = cp[r][c][a];
                        p[a] += bu[r] * bv[c] * q;
                        u[a] += du[r] * bv[c] * q;
                        v[a] += bu[r] * dv[c] * q;
                    }
                }
            }
            let mut nrm = [v[1] * u[2] - v[2] * u[1], v[2] * u[0] - v[0] * u[2], v[0] * u[1] - v[1] * u[0]];
            let len = (nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]).sqrt();
            if len > 0.0 {
                nrm = nrm.map(|c| c / len);
            }
            if i == 0 {
                if let Some(d) = top {
                    nrm = d;
                }
            }
            let tex = [(i as f32) / (n - 1) as f32, (j as f32) / (n - 1) as f32];
            out.push((p.map(|c| (c * size) as f32), nrm.map(|c| c as f32), tex));
        }
    }
    out
}

/// glutSolidTeapot / glutWireTeapot.
pub fn teapot(gl: &mut impl GlSink, size: f64, wire: bool) {
    let patches: Vec<(Patch, Option<[f64; 3]>)> = (0..32)
        .map(|k| {
            let top = match k {
                12..=15 => Some([0.0, 1.0, 0.0]),
                20..=23 => Some([0.0, -1.0, 0.0]),
                _ => None,
            };
            (teapot_patch(k), top)
        })
        .collect();
    draw_patches(gl, &patches, size, wire);
}

/// A teaset object as freeglut 3.4 draws it (the module documentation):
/// solid, one GL_TRIANGLES batch of 8 × 8 grids; wire, 10 × 10 grids as
/// line strips, first down the columns of every patch, then along the rows.
fn draw_patches(gl: &mut impl GlSink, patches: &[(Patch, Option<[f64; 3]>)], size: f64, wire: bool) {
    if wire {
        const N: usize = 10;
        let grids: Vec<_> = patches.iter().map(|(cp, top)| grid(cp, N, size, *top)).collect();
        for g in &grids {
            for j in 0..N {
                gl.begin(GL_LINE_STRIP);
                for i in 0..N {
                    let (p, n, _) = g[i * N + j];
                    gl.normal3f(n[0], n[1], n[2]);
                    gl.vertex3f(p[0], p[1], p[2]);
                }
                gl.end();
            }
        }
        for g in &grids {
            for i in 0..N {
                gl.begin(GL_LINE_STRIP);
                for j in 0..N {
                    let (p, n, _) = g[i * N + j];
                    gl.normal3f(n[0], n[1], n[2]);
                    gl.vertex3f(p[0], p[1], p[2]);
                }
                gl.end();
            }
        }
        return;
    }
    const N: usize = 8;
    gl.begin(GL_TRIANGLES);
    for (cp, top) in patches {
        let g = grid(cp, N, size, *top);
        for i in 0..N - 1 {
            for j in 0..N - 1 {
                let a = i * N + j;
                for v in [a, a + N, a + N + 1, a, a + N + 1, a + 1] {
                    let (p, n, t) = g[v];
                    gl.tex_coord2f(t[0], t[1]);
                    gl.normal3f(n[0], n[1], n[2]);
                    gl.vertex3f(p[0], p[1], p[2]);
                }
            }
        }
    }
    gl.end();
}

/// The 4 × 4 control points of patch `k` of `data` (1-based vertex numbers).
fn patch_of(vertices: &[[f64; 3]], patch: &[u16; 16]) -> [[[f64; 3]; 4]; 4] {
    std::array::from_fn(|r| std::array::from_fn(|c| vertices[usize::from(patch[r * 4 + c]) - 1]))
}

/// glutSolidTeacup / glutWireTeacup: Newell's teacup (y up in the data) as
/// freeglut 3.4 draws it (measured): the rim, the body's three rings, the
/// foot and the bottom each as four quadrants — the data's quarter patch
/// (+x, +z), mirrored in z with its columns reversed, mirrored in x and z,
/// mirrored in x with its columns reversed — then the handle and its
/// mirror in z with the rows reversed; a point (x, y, z) of the data at
/// 0.705 · (x, y, −z) − (0, 0.30242, 0).
pub fn teacup(gl: &mut impl GlSink, size: f64, wire: bool) {
    let place = |p: [f64; 3]| [0.705 * p[0], 0.705 * p[1] - 0.30242, -0.705 * p[2]];
    let mut patches = Vec::with_capacity(26);
    for &g in &[0usize, 4, 8, 14, 18, 22] {
        let base = patch_of(&TEACUP_VERTICES, &TEACUP_PATCHES[g]);
        for (mx, mz, rev_cols) in [(1.0, 1.0, false), (1.0, -1.0, true), (-1.0, -1.0, false), (-1.0, 1.0, true)] {
            let cp: Patch = std::array::from_fn(|r| {
                std::array::from_fn(|c| {
                    let [x, y, z] = base[r][if rev_cols { 3 - c } else { c }];
                    place([mx * x, y, mz * z])
                })
            });
            patches.push((cp, None));
        }
    }
    let handle = patch_of(&TEACUP_VERTICES, &TEACUP_PATCHES[12]);
    patches.push((handle.map(|row| row.map(place)), None));
    patches.push((std::array::from_fn(|r| std::array::from_fn(|c| {
        let [x, y, z] = handle[3 - r][c];
        place([x, y, -z])
    })), None));
    draw_patches(gl, &patches, size, wire);
}

/// glutSolidTeaspoon / glutWireTeaspoon: Newell's teaspoon as freeglut 3.4
/// draws it (measured): its 16 patches in the data's order but for the
/// third and fourth (swapped), each with its rows reversed; a point (x, y,
/// z) of the data at 0.705 · (x, z, −y) + (0, 0.0063, 0). The bowl's top
/// points, 0.0001 off the axis in the data, are on it (x = 0), which
/// closes the gap between the first four patches.
pub fn teaspoon(gl: &mut impl GlSink, size: f64, wire: bool) {
    let place = |p: [f64; 3]| [0.705 * p[0], 0.705 * p[2] + 0.0063, -0.705 * p[1]];
    let patches: Vec<(Patch, Option<[f64; 3]>)> = [0usize, 1, 3, 2, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15]
        .iter()
        .map(|&k| {
            let idx: [u16; 16] = std::array::from_fn(|i| (16 * k + i + 1) as u16);
            let base = patch_of(&TEASPOON_VERTICES, &idx);
            let cp: Patch = std::array::from_fn(|r| {
                std::array::from_fn(|c| {
                    let [mut x, y, z] = base[3 - r][c];
                    if k < 4 && x.abs() < 2e-4 {
                        x = 0.0;
                    }
                    place([x, y, z])
                })
            });
            (cp, None)
        })
        .collect();
    draw_patches(gl, &patches, size, wire);
}

/// The 32 bicubic patches of Newell's teapot: 16 indices into [`VERTICES`]
/// each, four rows of four control points (a row runs around the pot).
pub const PATCHES: [[u16; 16]; 32] = [
    [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15],
    [3, 16, 17, 18, 7, 19, 20, 21, 11, 22, 23, 24, 15, 25, 26, 27],
    [18, 28, 29, 30, 21, 31, 32, 33, 24, 34, 35, 36, 27, 37, 38, 39],
    [30, 40, 41, 0, 33, 42, 43, 4, 36, 44, 45, 8, 39, 46, 47, 12],
    [12, 13, 14, 15, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59],
    [15, 25, 26, 27, 51, 60, 61, 62, 55, 63, 64, 65, 59, 66, 67, 68],
    [27, 37, 38, 39, 62, 69, 70, 71, 65, 72, 73, 74, 68, 75, 76, 77],
    [39, 46, 47, 12, 71, 78, 79, 48, 74, 80, 81, 52, 77, 82, 83, 56],
    [56, 57, 58, 59, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95],
    [59, 66, 67, 68, 87, 96, 97, 98, 91, 99, 100, 101, 95, 102, 103, 104],
    [68, 75, 76, 77, 98, 105, 106, 107, 101, 108, 109, 110, 104, 111, 112, 113],
    [77, 82, 83, 56, 107, 114, 115, 84, 110, 116, 117, 88, 113, 118, 119, 92],
    [120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 135],
    [123, 136, 137, 120, 127, 138, 139, 124, 131, 140, 141, 128, 135, 142, 143, 132],
    [132, 133, 134, 135, 144, 145, 146, 147, 148, 149, 150, 151, 68, 152, 153, 154],
    [135, 142, 143, 132, 147, 155, 156, 144, 151, 157, 158, 148, 154, 159, 160, 68],
    [161, 162, 163, 164, 165, 166, 167, 168, 169, 170, 171, 172, 173, 174, 175, 176],
    [164, 177, 178, 161, 168, 179, 180, 165, 172, 181, 182, 169, 176, 183, 184, 173],
    [173, 174, 175, 176, 185, 186, 187, 188, 189, 190, 191, 192, 193, 194, 195, 196],
    [176, 183, 184, 173, 188, 197, 198, 185, 192, 199, 200, 189, 196, 201, 202, 193],
    [203, 203, 203, 203, 206, 207, 208, 209, 210, 210, 210, 210, 211, 212, 213, 214],
    [203, 203, 203, 203, 209, 216, 217, 218, 210, 210, 210, 210, 214, 219, 220, 221],
    [203, 203, 203, 203, 218, 223, 224, 225, 210, 210, 210, 210, 221, 226, 227, 228],
    [203, 203, 203, 203, 225, 229, 230, 206, 210, 210, 210, 210, 228, 231, 232, 211],
    [211, 212, 213, 214, 233, 234, 235, 236, 237, 238, 239, 240, 241, 242, 243, 244],
    [214, 219, 220, 221, 236, 245, 246, 247, 240, 248, 249, 250, 244, 251, 252, 253],
    [221, 226, 227, 228, 247, 254, 255, 256, 250, 257, 258, 259, 253, 260, 261, 262],
    [228, 231, 232, 211, 256, 263, 264, 233, 259, 265, 266, 237, 262, 267, 268, 241],
    [269, 269, 269, 269, 278, 279, 280, 281, 274, 275, 276, 277, 270, 271, 272, 273],
    [269, 269, 269, 269, 281, 288, 289, 290, 277, 285, 286, 287, 273, 282, 283, 284],
    [269, 269, 269, 269, 290, 297, 298, 299, 287, 294, 295, 296, 284, 291, 292, 293],
    [269, 269, 269, 269, 299, 304, 305, 278, 296, 302, 303, 274, 293, 300, 301, 270],
];

/// The 306 control points of Newell's teapot (z up, the base at z = 0).
pub const VERTICES: [[f64; 3]; 306] = [
    [1.4, 0.0, 2.4], [1.4, -0.784, 2.4], [0.784, -1.4, 2.4],
    [0.0, -1.4, 2.4], [1.3375, 0.0, 2.53125], [1.3375, -0.749, 2.53125],
    [0.749, -1.3375, 2.53125], [0.0, -1.3375, 2.53125], [1.4375, 0.0, 2.53125],
    [1.4375, -0.805, 2.53125], [0.805, -1.4375, 2.53125], [0.0, -1.4375, 2.53125],
    [1.5, 0.0, 2.4], [1.5, -0.84, 2.4], [0.84, -1.5, 2.4],
    [0.0, -1.5, 2.4], [-0.784, -1.4, 2.4], [-1.4, -0.784, 2.4],
    [-1.4, 0.0, 2.4], [-0.749, -1.3375, 2.53125], [-1.3375, -0.749, 2.53125],
    [-1.3375, 0.0, 2.53125], [-0.805, -1.4375, 2.53125], [-1.4375, -0.805, 2.53125],
    [-1.4375, 0.0, 2.53125], [-0.84, -1.5, 2.4], [-1.5, -0.84, 2.4],
    [-1.5, 0.0, 2.4], [-1.4, 0.784, 2.4], [-0.784, 1.4, 2.4],
    [0.0, 1.4, 2.4], [-1.3375, 0.749, 2.53125], [-0.749, 1.3375, 2.53125],
    [0.0, 1.3375, 2.53125], [-1.4375, 0.805, 2.53125], [-0.805, 1.4375, 2.53125],
    [0.0, 1.4375, 2.53125], [-1.5, 0.84, 2.4], [-0.84, 1.5, 2.4],
    [0.0, 1.5, 2.4], [0.784, 1.4, 2.4], [1.4, 0.784, 2.4],
    [0.749, 1.3375, 2.53125], [1.3375, 0.749, 2.53125], [0.805, 1.4375, 2.53125],
    [1.4375, 0.805, 2.53125], [0.84, 1.5, 2.4], [1.5, 0.84, 2.4],
    [1.75, 0.0, 1.875], [1.75, -0.98, 1.875], [0.98, -1.75, 1.875],
    [0.0, -1.75, 1.875], [2.0, 0.0, 1.35], [2.0, -1.12, 1.35],
    [1.12, -2.0, 1.35], [0.0, -2.0, 1.35], [2.0, 0.0, 0.9],
    [2.0, -1.12, 0.9], [1.12, -2.0, 0.9], [0.0, -2.0, 0.9],
    [-0.98, -1.75, 1.875], [-1.75, -0.98, 1.875], [-1.75, 0.0, 1.875],
    [-1.12, -2.0, 1.35], [-2.0, -1.12, 1.35], [-2.0, 0.0, 1.35],
    [-1.12, -2.0, 0.9], [-2.0, -1.12, 0.9], [-2.0, 0.0, 0.9],
    [-1.75, 0.98, 1.875], [-0.98, 1.75, 1.875], [0.0, 1.75, 1.875],
    [-2.0, 1.12, 1.35], [-1.12, 2.0, 1.35], [0.0, 2.0, 1.35],
    [-2.0, 1.12, 0.9], [-1.12, 2.0, 0.9], [0.0, 2.0, 0.9],
    [0.98, 1.75, 1.875], [1.75, 0.98, 1.875], [1.12, 2.0, 1.35],
    [2.0, 1.12, 1.35], [1.12, 2.0, 0.9], [2.0, 1.12, 0.9],
    [2.0, 0.0, 0.45], [2.0, -1.12, 0.45], [1.12, -2.0, 0.45],
    [0.0, -2.0, 0.45], [1.5, 0.0, 0.225], [1.5, -0.84, 0.225],
    [0.84, -1.5, 0.225], [0.0, -1.5, 0.225], [1.5, 0.0, 0.15],
    [1.5, -0.84, 0.15], [0.84, -1.5, 0.15], [0.0, -1.5, 0.15],
    [-1.12, -2.0, 0.45], [-2.0, -1.12, 0.45], [-2.0, 0.0, 0.45],
    [-0.84, -1.5, 0.225], [-1.5, -0.84, 0.225], [-1.5, 0.0, 0.225],
    [-0.84, -1.5, 0.15], [-1.5, -0.84, 0.15], [-1.5, 0.0, 0.15],
    [-2.0, 1.12, 0.45], [-1.12, 2.0, 0.45], [0.0, 2.0, 0.45],
    [-1.5, 0.84, 0.225], [-0.84, 1.5, 0.225], [0.0, 1.5, 0.225],
    [-1.5, 0.84, 0.15], [-0.84, 1.5, 0.15], [0.0, 1.5, 0.15],
    [1.12, 2.0, 0.45], [2.0, 1.12, 0.45], [0.84, 1.5, 0.225],
    [1.5, 0.84, 0.225], [0.84, 1.5, 0.15], [1.5, 0.84, 0.15],
    [-1.6, 0.0, 2.025], [-1.6, -0.3, 2.025], [-1.5, -0.3, 2.25],
    [-1.5, 0.0, 2.25], [-2.3, 0.0, 2.025], [-2.3, -0.3, 2.025],
    [-2.5, -0.3, 2.25], [-2.5, 0.0, 2.25], [-2.7, 0.0, 2.025],
    [-2.7, -0.3, 2.025], [-3.0, -0.3, 2.25], [-3.0, 0.0, 2.25],
    [-2.7, 0.0, 1.8], [-2.7, -0.3, 1.8], [-3.0, -0.3, 1.8],
    [-3.0, 0.0, 1.8], [-1.5, 0.3, 2.25], [-1.6, 0.3, 2.025],
    [-2.5, 0.3, 2.25], [-2.3, 0.3, 2.025], [-3.0, 0.3, 2.25],
    [-2.7, 0.3, 2.025], [-3.0, 0.3, 1.8], [-2.7, 0.3, 1.8],
    [-2.7, 0.0, 1.575], [-2.7, -0.3, 1.575], [-3.0, -0.3, 1.35],
    [-3.0, 0.0, 1.35], [-2.5, 0.0, 1.125], [-2.5, -0.3, 1.125],
    [-2.65, -0.3, 0.9375], [-2.65, 0.0, 0.9375], [-2.0, -0.3, 0.9],
    [-1.9, -0.3, 0.6], [-1.9, 0.0, 0.6], [-3.0, 0.3, 1.35],
    [-2.7, 0.3, 1.575], [-2.65, 0.3, 0.9375], [-2.5, 0.3, 1.125],
    [-1.9, 0.3, 0.6], [-2.0, 0.3, 0.9], [1.7, 0.0, 1.425],
    [1.7, -0.66, 1.425], [1.7, -0.66, 0.6], [1.7, 0.0, 0.6],
    [2.6, 0.0, 1.425], [2.6, -0.66, 1.425], [3.1, -0.66, 0.825],
    [3.1, 0.0, 0.825], [2.3, 0.0, 2.1], [2.3, -0.25, 2.1],
    [2.4, -0.25, 2.025], [2.4, 0.0, 2.025], [2.7, 0.0, 2.4],
    [2.7, -0.25, 2.4], [3.3, -0.25, 2.4], [3.3, 0.0, 2.4],
    [1.7, 0.66, 0.6], [1.7, 0.66, 1.425], [3.1, 0.66, 0.825],
    [2.6, 0.66, 1.425], [2.4, 0.25, 2.025], [2.3, 0.25, 2.1],
    [3.3, 0.25, 2.4], [2.7, 0.25, 2.4], [2.8, 0.0, 2.475],
    [2.8, -0.25, 2.475], [3.525, -0.25, 2.49375], [3.525, 0.0, 2.49375],
    [2.9, 0.0, 2.475], [2.9, -0.15, 2.475], [3.45, -0.15, 2.5125],
    [3.45, 0.0, 2.5125], [2.8, 0.0, 2.4], [2.8, -0.15, 2.4],
    [3.2, -0.15, 2.4], [3.2, 0.0, 2.4], [3.525, 0.25, 2.49375],
    [2.8, 0.25, 2.475], [3.45, 0.15, 2.5125], [2.9, 0.15, 2.475],
    [3.2, 0.15, 2.4], [2.8, 0.15, 2.4], [0.0, 0.0, 3.15],
    [0.0, -0.002, 3.15], [0.002, 0.0, 3.15], [0.8, 0.0, 3.15],
    [0.8, -0.45, 3.15], [0.45, -0.8, 3.15], [0.0, -0.8, 3.15],
    [0.0, 0.0, 2.85], [0.2, 0.0, 2.7], [0.2, -0.112, 2.7],
    [0.112, -0.2, 2.7], [0.0, -0.2, 2.7], [-0.002, 0.0, 3.15],
    [-0.45, -0.8, 3.15], [-0.8, -0.45, 3.15], [-0.8, 0.0, 3.15],
    [-0.112, -0.2, 2.7], [-0.2, -0.112, 2.7], [-0.2, 0.0, 2.7],
    [0.0, 0.002, 3.15], [-0.8, 0.45, 3.15], [-0.45, 0.8, 3.15],
    [0.0, 0.8, 3.15], [-0.2, 0.112, 2.7], [-0.112, 0.2, 2.7],
    [0.0, 0.2, 2.7], [0.45, 0.8, 3.15], [0.8, 0.45, 3.15],
    [0.112, 0.2, 2.7], [0.2, 0.112, 2.7], [0.4, 0.0, 2.55],
    [0.4, -0.224, 2.55], [0.224, -0.4, 2.55], [0.0, -0.4, 2.55],
    [1.3, 0.0, 2.55], [1.3, -0.728, 2.55], [0.728, -1.3, 2.55],
    [0.0, -1.3, 2.55], [1.3, 0.0, 2.4], [1.3, -0.728, 2.4],
    [0.728, -1.3, 2.4], [0.0, -1.3, 2.4], [-0.224, -0.4, 2.55],
    [-0.4, -0.224, 2.55], [-0.4, 0.0, 2.55], [-0.728, -1.3, 2.55],
    [-1.3, -0.728, 2.55], [-1.3, 0.0, 2.55], [-0.728, -1.3, 2.4],
    [-1.3, -0.728, 2.4], [-1.3, 0.0, 2.4], [-0.4, 0.224, 2.55],
    [-0.224, 0.4, 2.55], [0.0, 0.4, 2.55], [-1.3, 0.728, 2.55],
    [-0.728, 1.3, 2.55], [0.0, 1.3, 2.55], [-1.3, 0.728, 2.4],
    [-0.728, 1.3, 2.4], [0.0, 1.3, 2.4], [0.224, 0.4, 2.55],
    [0.4, 0.224, 2.55], [0.728, 1.3, 2.55], [1.3, 0.728, 2.55],
    [0.728, 1.3, 2.4], [1.3, 0.728, 2.4], [0.0, 0.0, 0.0],
    [1.5, 0.0, 0.15], [1.5, 0.84, 0.15], [0.84, 1.5, 0.15],
    [0.0, 1.5, 0.15], [1.5, 0.0, 0.075], [1.5, 0.84, 0.075],
    [0.84, 1.5, 0.075], [0.0, 1.5, 0.075], [1.425, 0.0, 0.0],
    [1.425, 0.798, 0.0], [0.798, 1.425, 0.0], [0.0, 1.425, 0.0],
    [-0.84, 1.5, 0.15], [-1.5, 0.84, 0.15], [-1.5, 0.0, 0.15],
    [-0.84, 1.5, 0.075], [-1.5, 0.84, 0.075], [-1.5, 0.0, 0.075],
    [-0.798, 1.425, 0.0], [-1.425, 0.798, 0.0], [-1.425, 0.0, 0.0],
    [-1.5, -0.84, 0.15], [-0.84, -1.5, 0.15], [0.0, -1.5, 0.15],
    [-1.5, -0.84, 0.075], [-0.84, -1.5, 0.075], [0.0, -1.5, 0.075],
    [-1.425, -0.798, 0.0], [-0.798, -1.425, 0.0], [0.0, -1.425, 0.0],
    [0.84, -1.5, 0.15], [1.5, -0.84, 0.15], [0.84, -1.5, 0.075],
    [1.5, -0.84, 0.075], [0.798, -1.425, 0.0], [1.425, -0.798, 0.0],
];

#[cfg(test)]
mod tests {
    use super::*;

    /// Records primitives as (mode, [(position, normal)]).
    #[derive(Default)]
    struct Rec {
        prims: Vec<(u32, Vec<([f32; 3], [f32; 3])>)>,
        normal: [f32; 3],
    }
    impl GlSink for Rec {
        fn begin(&mut self, mode: u32) {
            self.prims.push((mode, Vec::new()));
        }
        fn end(&mut self) {}
        fn vertex3f(&mut self, x: f32, y: f32, z: f32) {
            let n = self.normal;
            self.prims.last_mut().unwrap().1.push(([x, y, z], n));
        }
        fn normal3f(&mut self, x: f32, y: f32, z: f32) {
            self.normal = [x, y, z];
        }
        fn tex_coord2f(&mut self, _: f32, _: f32) {}
        fn mult_matrixd(&mut self, _: &[f64; 16]) {}
    }

    fn close(a: [f32; 3], b: [f32; 3]) -> bool {
        a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-6)
    }

    #[test]
    fn solid_and_wire_match_freeglut_measurements() {
        let mut r = Rec::default();
        teapot(&mut r, 1.0, false);
        assert_eq!(r.prims.len(), 1);
        assert_eq!(r.prims[0].0, GL_TRIANGLES);
        let v = &r.prims[0].1;
        assert_eq!(v.len(), 32 * 49 * 6);
        // freeglut 3.4's first vertices (logged from its vertex arrays).
        assert!(close(v[0].0, [0.699_999_988, 0.412_500_024, 0.0]));
        assert!(close(v[0].1, [-0.902_860_403, -0.429_933_846, 0.0]));
        assert!(close(v[2].0, [0.673_312_545, 0.436_607_182, 0.160_185_844]));
        assert!(close(v[2].1, [-0.952_832_818, -0.210_394_561, -0.218_732_119]));
        // The lid's first vertices: the apex, normal up.
        let lid = 12 * 49 * 6;
        assert!(close(v[lid].0, [0.0, 0.787_500_024, 0.0]) && close(v[lid].1, [0.0, 1.0, 0.0]));

        let mut r = Rec::default();
        teapot(&mut r, 1.0, true);
        assert_eq!(r.prims.len(), 640);
        assert!(r.prims.iter().all(|(m, v)| *m == GL_LINE_STRIP && v.len() == 10));
        let s = &r.prims[0].1;
        assert!(close(s[1].0, [0.692_455_471, 0.431_944_489, 0.0]));
        assert!(close(s[9].0, [0.75, 0.412_500_024, 0.0]) && close(s[9].1, [0.902_860_403, 0.429_933_846, 0.0]));
        let s = &r.prims[320].1;
        assert!(close(s[0].0, [0.699_999_988, 0.412_500_024, 0.0]));
    }

    fn near(a: [f32; 3], b: [f32; 3]) -> bool {
        // freeglut's log has 6 decimals.
        a.iter().zip(b).all(|(x, y)| (x - y).abs() < 5e-6)
    }

    /// Normals: within 2e-5 (freeglut's data is rounded to 5 decimals).
    fn near_n(a: [f32; 3], b: [f32; 3]) -> bool {
        a.iter().zip(b).all(|(x, y)| (x - y).abs() < 2e-5)
    }

    #[test]
    fn teacup_and_teaspoon_match_freeglut_measurements() {
        let mut r = Rec::default();
        teacup(&mut r, 1.0, false);
        assert_eq!(r.prims.len(), 1);
        let v = &r.prims[0].1;
        assert_eq!(v.len(), 26 * 49 * 6);
        // freeglut 3.4's vertices 0, 8 and 9 (the first triangle) and the
        // first of the last patch (the handle's mirror), from its arrays.
        assert!(near(v[0].0, [0.288410, 0.242352, 0.0]) && near_n(v[0].1, [-1.0, 0.0, 0.0]));
        assert!(near(v[1].0, [0.290185, 0.271782, 0.0]) && near_n(v[1].1, [-0.990727, 0.135864, 0.0]));
        assert!(near(v[2].0, [0.282639, 0.271782, 0.067242]) && near_n(v[2].1, [-0.965591, 0.136017, -0.221660]));
        let last = 25 * 49 * 6;
        assert!(near(v[last].0, [-0.288410, -0.046056, 0.0]) && near_n(v[last].1, [0.400818, 0.916158, 0.0]));
        let mut r = Rec::default();
        teacup(&mut r, 1.0, true);
        assert_eq!(r.prims.len(), 26 * 20);
        assert!(near(r.prims[0].1[0].0, [0.288410, 0.242352, 0.0]));

        let mut r = Rec::default();
        teaspoon(&mut r, 1.0, false);
        let v = &r.prims[0].1;
        assert_eq!(v.len(), 16 * 49 * 6);
        assert!(near(v[0].0, [-0.075536, -0.006290, 0.0]) && near_n(v[0].1, [0.752573, 0.658509, 0.0]));
        assert!(near(v[1].0, [-0.073334, -0.005593, -0.029162]) && near_n(v[1].1, [0.748375, 0.648551, 0.138982]));
        assert!(near(v[2].0, [-0.053984, -0.023806, -0.028791]) && near_n(v[2].1, [0.594234, 0.795545, 0.118297]));
        let mut r = Rec::default();
        teaspoon(&mut r, 2.0, true);
        assert_eq!(r.prims.len(), 16 * 20);
        assert!(near(r.prims[0].1[0].0, [-0.151072, -0.012580, 0.0]));
    }
}
