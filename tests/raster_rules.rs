//! Rasterization rules that images show poorly (OpenGL 1.5 §3.3–§3.5, §2.12):
//! shared-edge ownership (each pixel exactly once), degenerate input, the
//! diamond-exit rule of lines, point squares, and clipping against the view
//! volume and the user planes.
//!
//! Coverage is measured by drawing one primitive at a time white on black and
//! adding up the pixels it touched, so a pixel drawn by two primitives shows
//! as a count of 2.
//!
//! Run with `cargo test --release --test raster_rules`.

use swgl::enums::*;
use swgl::{Context, MatrixMode, PrimitiveMode};

const W: i32 = 64;
const H: i32 = 64;

/// A context whose object coordinates are window coordinates (ortho 0..W, 0..H).
fn ctx2d() -> Context {
    let mut c = Context::new(W, H);
    c.matrix_mode(MatrixMode::Projection);
    c.load_identity();
    c.ortho(0.0, W as f64, 0.0, H as f64, -1.0, 1.0).unwrap();
    c.matrix_mode(MatrixMode::Modelview);
    c.load_identity();
    assert_eq!(c.get_error(), None);
    c
}

/// Clears to black, runs `draw` with the colour white, returns which pixels changed.
fn coverage(c: &mut Context, draw: impl FnOnce(&mut Context)) -> Vec<bool> {
    c.clear_color(0.0, 0.0, 0.0, 0.0);
    c.clear(swgl::ClearMask::COLOR);
    c.color4f(1.0, 1.0, 1.0, 1.0);
    draw(c);
    assert_eq!(c.get_error(), None);
    c.framebuffer().color.iter().map(|&p| p != 0).collect()
}

fn add(hits: &mut [u32], cov: &[bool]) {
    for (h, &c) in hits.iter_mut().zip(cov) {
        *h += c as u32;
    }
}

fn draw_tri(c: &mut Context, t: &[(f32, f32); 3]) {
    let mut prim = c.begin(PrimitiveMode::Triangles);
    for &(x, y) in t {
        prim.vertex2f(x, y);
    }
    prim.end();
}

/// Per-pixel hit counts of drawing each triangle on its own.
fn tri_hits(c: &mut Context, tris: &[[(f32, f32); 3]]) -> Vec<u32> {
    let mut hits = vec![0u32; (W * H) as usize];
    for t in tris {
        let cov = coverage(c, |c| draw_tri(c, t));
        add(&mut hits, &cov);
    }
    hits
}

fn idx(x: i32, y: i32) -> usize {
    (y * W + x) as usize
}

/// Lists the pixels whose count is not what `want` says (None = don't care).
fn check_counts(name: &str, hits: &[u32], want: impl Fn(i32, i32) -> Option<u32>) {
    let mut bad = Vec::new();
    for y in 0..H {
        for x in 0..W {
            if let Some(w) = want(x, y) {
                let h = hits[idx(x, y)];
                if h != w {
                    bad.push(format!("({x},{y}) hit {h} want {w}"));
                }
            }
        }
    }
    assert!(bad.is_empty(), "{name}: {} pixels wrong, first: {:?}", bad.len(), &bad[..bad.len().min(12)]);
}

// ---------------------------------------------------------------------------
// Triangle fans: every pixel inside the disc exactly once.

/// A fan of `n` triangles around (cx, cy); `reverse` flips the winding.
fn fan(cx: f32, cy: f32, r: f32, n: usize, phase: f32, reverse: bool) -> (Vec<[(f32, f32); 3]>, Vec<(f32, f32)>) {
    let ring: Vec<(f32, f32)> = (0..n)
        .map(|k| {
            let a = phase + k as f32 * std::f32::consts::TAU / n as f32;
            (cx + r * a.cos(), cy + r * a.sin())
        })
        .collect();
    fan_from_ring(cx, cy, ring, reverse)
}

fn fan_from_ring(cx: f32, cy: f32, ring: Vec<(f32, f32)>, reverse: bool) -> (Vec<[(f32, f32); 3]>, Vec<(f32, f32)>) {
    let n = ring.len();
    let tris = (0..n)
        .map(|k| {
            let (a, b) = (ring[k], ring[(k + 1) % n]);
            if reverse {
                [(cx, cy), b, a]
            } else {
                [(cx, cy), a, b]
            }
        })
        .collect();
    (tris, ring)
}

/// Signed distance of (px, py) from the directed line a→b (positive on the left).
fn side(a: (f32, f32), b: (f32, f32), px: f64, py: f64) -> f64 {
    let (ax, ay, bx, by) = (a.0 as f64, a.1 as f64, b.0 as f64, b.1 as f64);
    let (dx, dy) = (bx - ax, by - ay);
    (dx * (py - ay) - dy * (px - ax)) / (dx * dx + dy * dy).sqrt()
}

/// Inside (Some(true)), outside (Some(false)) or too close to call (None) for a
/// convex CCW polygon.
fn in_convex(ring: &[(f32, f32)], px: f64, py: f64, margin: f64) -> Option<bool> {
    let mut min = f64::INFINITY;
    for k in 0..ring.len() {
        min = min.min(side(ring[k], ring[(k + 1) % ring.len()], px, py));
    }
    if min > margin {
        Some(true)
    } else if min < -margin {
        Some(false)
    } else {
        None
    }
}

fn check_fan(name: &str, cx: f32, cy: f32, ring: Vec<(f32, f32)>) {
    let mut c = ctx2d();
    for reverse in [false, true] {
        let (tris, ring) = fan_from_ring(cx, cy, ring.clone(), reverse);
        let hits = tri_hits(&mut c, &tris);
        let name = format!("{name} ({} triangles, {})", tris.len(), if reverse { "CW" } else { "CCW" });
        // Vertices snap to 1/256 pixel: centres that close to the outline are not judged.
        check_counts(&name, &hits, |x, y| {
            in_convex(&ring, x as f64 + 0.5, y as f64 + 0.5, 0.01).map(|inside| inside as u32)
        });
        assert!(hits.iter().all(|&h| h <= 1), "{name}: a pixel was hit twice");

        // The same fan drawn as one GL_TRIANGLE_FAN covers the same pixels.
        let once = coverage(&mut c, |c| {
            let mut prim = c.begin(PrimitiveMode::TriangleFan);
            prim.vertex2f(cx, cy);
            let mut order: Vec<(f32, f32)> = ring.clone();
            if reverse {
                order.reverse();
            }
            for &(x, y) in order.iter().chain(order.first()) {
                prim.vertex2f(x, y);
            }
            prim.end();
        });
        let summed: Vec<bool> = hits.iter().map(|&h| h > 0).collect();
        assert!(once == summed, "{name}: GL_TRIANGLE_FAN covers other pixels than its triangles one by one");
    }
}

#[test]
fn fans_at_non_integer_centres_cover_each_pixel_once() {
    for (n, cx, cy, phase) in [(3, 31.37, 30.81, 0.123), (7, 32.71, 31.13, 0.7), (16, 30.29, 33.9, 0.05), (33, 31.6, 32.45, 1.3)] {
        let (_, ring) = fan(cx, cy, 25.3, n, phase, false);
        check_fan(&format!("fan at ({cx},{cy})"), cx, cy, ring);
    }
}

#[test]
fn fans_at_a_pixel_centre_and_a_pixel_corner_cover_each_pixel_once() {
    for n in [3, 7, 16, 33] {
        // Phase 0: one spoke runs exactly along a row of pixel centres.
        let (_, ring) = fan(32.5, 32.5, 25.0, n, 0.0, false);
        check_fan("fan at pixel centre (32.5,32.5)", 32.5, 32.5, ring);
        let (_, ring) = fan(32.0, 32.0, 25.0, n, 0.0, false);
        check_fan("fan at pixel corner (32,32)", 32.0, 32.0, ring);
    }
}

#[test]
fn fan_with_spokes_through_pixel_centres_covers_each_pixel_once() {
    // An octagon with exact coordinates: horizontal, vertical and diagonal
    // spokes all pass through rows of pixel centres.
    let (cx, cy) = (32.5f32, 32.5f32);
    let ring: Vec<(f32, f32)> =
        [(20.0, 0.0), (14.0, 14.0), (0.0, 20.0), (-14.0, 14.0), (-20.0, 0.0), (-14.0, -14.0), (0.0, -20.0), (14.0, -14.0)]
            .iter()
            .map(|&(dx, dy)| (cx + dx, cy + dy))
            .collect();
    check_fan("octagon fan at pixel centre", cx, cy, ring);
}

// ---------------------------------------------------------------------------
// Grids of quads and strips sharing edges.

#[test]
fn quad_grid_with_edges_through_pixel_centres_covers_each_pixel_once() {
    // Grid lines at x, y = 0.5 + 3k run through pixel centres; the grid reaches
    // past the window, so every pixel is inside exactly one quad.
    let mut c = ctx2d();
    let lines: Vec<f32> = (-1..=23).map(|k| 0.5 + 3.0 * k as f32).collect();
    let mut hits = vec![0u32; (W * H) as usize];
    for j in 0..lines.len() - 1 {
        for i in 0..lines.len() - 1 {
            let (x0, x1, y0, y1) = (lines[i], lines[i + 1], lines[j], lines[j + 1]);
            let cov = coverage(&mut c, |c| {
                let mut prim = c.begin(PrimitiveMode::Quads);
                prim.vertex2f(x0, y0);
                prim.vertex2f(x1, y0);
                prim.vertex2f(x1, y1);
                prim.vertex2f(x0, y1);
                prim.end();
            });
            add(&mut hits, &cov);
        }
    }
    check_counts("quad grid", &hits, |_, _| Some(1));
}

#[test]
fn quad_grid_inside_the_window_owns_edges_once() {
    // Same grid shape but entirely inside: pixels on the outer outline are not
    // judged; everything strictly inside is hit once, outside never.
    let mut c = ctx2d();
    let lines: Vec<f32> = (0..=10).map(|k| 5.5 + 5.0 * k as f32).collect();
    let mut hits = vec![0u32; (W * H) as usize];
    for j in 0..10 {
        for i in 0..10 {
            let (x0, x1, y0, y1) = (lines[i], lines[i + 1], lines[j], lines[j + 1]);
            let cov = coverage(&mut c, |c| {
                let mut prim = c.begin(PrimitiveMode::Quads);
                prim.vertex2f(x0, y0);
                prim.vertex2f(x1, y0);
                prim.vertex2f(x1, y1);
                prim.vertex2f(x0, y1);
                prim.end();
            });
            add(&mut hits, &cov);
        }
    }
    check_counts("inner quad grid", &hits, |x, y| {
        let (px, py) = (x as f32 + 0.5, y as f32 + 0.5);
        let lo = lines[0];
        let hi = lines[10];
        if px > lo && px < hi && py > lo && py < hi {
            Some(1)
        } else if px < lo || px > hi || py < lo || py > hi {
            Some(0)
        } else {
            None
        }
    });
    // The outline follows the tie rule as a whole: the 5.5 column/row is owned
    // on one side, the 55.5 column/row on the other, never both or neither for
    // the same quad edge. Exactly one of each pair is drawn.
    let col = |x: i32| (6..55).map(|y| hits[idx(x, y)]).sum::<u32>();
    let row = |y: i32| (6..55).map(|x| hits[idx(x, y)]).sum::<u32>();
    assert_eq!(col(5) + col(55), 49, "left/right outline columns: exactly one of the two is owned");
    assert_eq!(row(5) + row(55), 49, "bottom/top outline rows: exactly one of the two is owned");
}

#[test]
fn strip_grid_with_diagonals_through_pixel_centres_covers_each_pixel_once() {
    // Cells of 4x4 pixels with corners at pixel centres, split along the
    // diagonal b0–t1, which passes through a pixel centre every pixel.
    let mut c = ctx2d();
    let xs: Vec<f32> = (-1..=17).map(|k| 0.5 + 4.0 * k as f32).collect();
    let mut tris = Vec::new();
    for j in 0..xs.len() - 1 {
        let (yb, yt) = (xs[j], xs[j + 1]);
        for i in 0..xs.len() - 1 {
            let (xl, xr) = (xs[i], xs[i + 1]);
            // The triangles a GL_TRIANGLE_STRIP t0 b0 t1 b1 makes.
            tris.push([(xl, yt), (xl, yb), (xr, yt)]);
            tris.push([(xr, yt), (xl, yb), (xr, yb)]);
        }
    }
    let hits = tri_hits(&mut c, &tris);
    check_counts("strip grid, triangle by triangle", &hits, |_, _| Some(1));

    // Each row as one GL_TRIANGLE_STRIP: rows share horizontal edges.
    let mut strip_hits = vec![0u32; (W * H) as usize];
    for j in 0..xs.len() - 1 {
        let (yb, yt) = (xs[j], xs[j + 1]);
        let cov = coverage(&mut c, |c| {
            let mut prim = c.begin(PrimitiveMode::TriangleStrip);
            for &x in &xs {
                prim.vertex2f(x, yt);
                prim.vertex2f(x, yb);
            }
            prim.end();
        });
        add(&mut strip_hits, &cov);
    }
    check_counts("strip grid, row by row", &strip_hits, |_, _| Some(1));

    // Columns as GL_QUAD_STRIP, the other diagonal direction by GL_TRIANGLES.
    let mut anti = Vec::new();
    for j in 0..xs.len() - 1 {
        for i in 0..xs.len() - 1 {
            let (xl, xr, yb, yt) = (xs[i], xs[i + 1], xs[j], xs[j + 1]);
            anti.push([(xl, yb), (xr, yb), (xl, yt)]);
            anti.push([(xr, yb), (xr, yt), (xl, yt)]);
        }
    }
    let hits = tri_hits(&mut c, &anti);
    check_counts("anti-diagonal grid", &hits, |_, _| Some(1));
    let mut qs_hits = vec![0u32; (W * H) as usize];
    for i in 0..xs.len() - 1 {
        let (xl, xr) = (xs[i], xs[i + 1]);
        let cov = coverage(&mut c, |c| {
            let mut prim = c.begin(PrimitiveMode::QuadStrip);
            for &y in &xs {
                prim.vertex2f(xl, y);
                prim.vertex2f(xr, y);
            }
            prim.end();
        });
        add(&mut qs_hits, &cov);
    }
    check_counts("quad strip columns", &qs_hits, |_, _| Some(1));
}

/// A small deterministic generator (xorshift) for jittered meshes.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f32 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 40) as f32 / (1u64 << 24) as f32
    }
}

#[test]
fn jittered_mesh_covers_each_pixel_once() {
    // An irregular mesh reaching past the window (so its triangles are also
    // clipped at the window edges): every pixel exactly once. A jitter of at
    // most one pixel per axis keeps every cell convex.
    let mut c = ctx2d();
    let mut rng = Rng(0x9e3779b97f4a7c15);
    let n = 12;
    let mut p = vec![vec![(0f32, 0f32); n + 1]; n + 1];
    for (j, row) in p.iter_mut().enumerate() {
        for (i, q) in row.iter_mut().enumerate() {
            let jx = if i == 0 || i == n { 0.0 } else { (rng.next() - 0.5) * 2.0 };
            let jy = if j == 0 || j == n { 0.0 } else { (rng.next() - 0.5) * 2.0 };
            *q = (-8.0 + 6.7 * i as f32 + jx, -8.0 + 6.7 * j as f32 + jy);
        }
    }
    let mut tris = Vec::new();
    for j in 0..n {
        for i in 0..n {
            let (a, b, cc, d) = (p[j][i], p[j][i + 1], p[j + 1][i + 1], p[j + 1][i]);
            if (i + j) % 2 == 0 {
                tris.push([a, b, cc]);
                tris.push([a, cc, d]);
            } else {
                tris.push([a, b, d]);
                tris.push([b, cc, d]);
            }
        }
    }
    let hits = tri_hits(&mut c, &tris);
    check_counts("jittered mesh", &hits, |_, _| Some(1));
}

#[test]
fn two_triangles_filling_the_viewport_cover_each_pixel_once() {
    // In NDC with identity matrices, and with a viewport at an odd offset.
    let mut c = Context::new(W, H);
    c.viewport(3, 5, 41, 37).unwrap();
    let t1 = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0)];
    let t2 = [(-1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)];
    let hits = tri_hits(&mut c, &[t1, t2]);
    check_counts("viewport-filling pair", &hits, |x, y| Some(((3..44).contains(&x) && (5..42).contains(&y)) as u32));
}

// ---------------------------------------------------------------------------
// Degenerate triangles.

fn drawn(cov: &[bool]) -> Vec<(i32, i32)> {
    cov.iter().enumerate().filter(|(_, &b)| b).map(|(i, _)| (i as i32 % W, i as i32 / W)).collect()
}

#[test]
fn zero_area_triangles_draw_nothing() {
    let mut c = ctx2d();
    let cases: [[(f32, f32); 3]; 6] = [
        [(10.5, 10.5), (20.5, 20.5), (30.5, 30.5)], // collinear through pixel centres
        [(10.5, 10.5), (30.5, 10.5), (20.5, 10.5)], // horizontal, along a row of centres
        [(10.5, 10.5), (10.5, 30.5), (10.5, 20.5)], // vertical, along a column of centres
        [(12.5, 12.5), (12.5, 12.5), (12.5, 12.5)], // one point
        [(12.5, 12.5), (40.5, 20.5), (12.5, 12.5)], // two equal vertices
        [(3.3, 7.1), (13.3, 17.1), (33.3, 37.1)],   // collinear, off-centre
    ];
    for t in &cases {
        let cov = coverage(&mut c, |c| draw_tri(c, t));
        assert!(drawn(&cov).is_empty(), "zero-area triangle {t:?} drew {:?}", drawn(&cov));
        // Also as a quad with two equal vertices pairs and as a polygon.
        let cov = coverage(&mut c, |c| {
            let mut prim = c.begin(PrimitiveMode::Polygon);
            for &(x, y) in t {
                prim.vertex2f(x, y);
            }
            prim.vertex2f(t[0].0, t[0].1);
            prim.end();
        });
        assert!(drawn(&cov).is_empty(), "zero-area polygon {t:?} drew {:?}", drawn(&cov));
    }
}

#[test]
fn nan_and_infinite_vertices_never_panic_and_stay_bounded() {
    let mut c = ctx2d();
    let nan = f32::NAN;
    let inf = f32::INFINITY;
    let good = [(10.0f32, 10.0f32, 0.0f32, 1.0f32), (30.0, 12.0, 0.0, 1.0), (20.0, 30.0, 0.0, 1.0)];
    for bad_vertex in 0..3 {
        for comp in 0..4 {
            for bad in [nan, inf, -inf] {
                let mut v = good;
                match comp {
                    0 => v[bad_vertex].0 = bad,
                    1 => v[bad_vertex].1 = bad,
                    2 => v[bad_vertex].2 = bad,
                    _ => v[bad_vertex].3 = bad,
                }
                let cov = coverage(&mut c, |c| {
                    let mut prim = c.begin(PrimitiveMode::Triangles);
                    for &(x, y, z, w) in &v {
                        prim.vertex4f(x, y, z, w);
                    }
                    prim.end();
                });
                if bad.is_nan() {
                    // Whatever is drawn stays within the box of the finite values.
                    let xs: Vec<f32> = v.iter().map(|q| q.0).filter(|x| x.is_finite()).collect();
                    let ys: Vec<f32> = v.iter().map(|q| q.1).filter(|y| y.is_finite()).collect();
                    let (x0, x1) = (xs.iter().cloned().fold(f32::MAX, f32::min), xs.iter().cloned().fold(f32::MIN, f32::max));
                    let (y0, y1) = (ys.iter().cloned().fold(f32::MAX, f32::min), ys.iter().cloned().fold(f32::MIN, f32::max));
                    for (x, y) in drawn(&cov) {
                        let (px, py) = (x as f32 + 0.5, y as f32 + 0.5);
                        assert!(
                            px >= x0 - 1.0 && px <= x1 + 1.0 && py >= y0 - 1.0 && py <= y1 + 1.0,
                            "NaN in vertex {bad_vertex} component {comp}: pixel ({x},{y}) outside the finite vertices' box"
                        );
                    }
                }
            }
        }
    }
    // The context still draws normally afterwards.
    let cov = coverage(&mut c, |c| draw_tri(c, &[(0.0, 0.0), (64.0, 0.0), (0.0, 64.0)]));
    assert!(cov[idx(5, 5)] && !cov[idx(60, 60)]);
    // w = 0 vertices (points at infinity) do not panic either.
    let _ = coverage(&mut c, |c| {
        let mut prim = c.begin(PrimitiveMode::Triangles);
        prim.vertex4f(10.0, 10.0, 0.0, 0.0);
        prim.vertex4f(30.0, 10.0, 0.0, 1.0);
        prim.vertex4f(0.0, 0.0, 0.0, 0.0);
        prim.end();
    });
}

#[test]
fn huge_coordinates_never_panic_and_large_ones_cover_the_window() {
    let mut c = ctx2d();
    for s in [1e30f32, 1e20, 1e10, -1e30, f32::MAX] {
        let _ = coverage(&mut c, |c| draw_tri(c, &[(-s, -s), (s, -s), (0.0, s)]));
        let _ = coverage(&mut c, |c| draw_tri(c, &[(10.0, 10.0), (s, 20.0), (20.0, 30.0)]));
        let _ = coverage(&mut c, |c| {
            let mut prim = c.begin(PrimitiveMode::Lines);
            prim.vertex2f(-s, 3.0);
            prim.vertex2f(s, 40.0);
            prim.end();
            let mut prim = c.begin(PrimitiveMode::Points);
            prim.vertex2f(s, s);
            prim.end();
        });
    }
    // A triangle a few thousand windows wide is clipped, not lost: it covers everything.
    for s in [1e4f32, 1e5] {
        let cov = coverage(&mut c, |c| draw_tri(c, &[(-s, -s), (s, -s), (32.0, s)]));
        let missing = cov.iter().filter(|&&b| !b).count();
        assert_eq!(missing, 0, "triangle of size {s} containing the window left {missing} pixels uncovered");
    }
}

// ---------------------------------------------------------------------------
// Lines (§3.4.1).

fn draw_lines(c: &mut Context, mode: PrimitiveMode, v: &[(f32, f32)]) {
    let mut prim = c.begin(mode);
    for &(x, y) in v {
        prim.vertex2f(x, y);
    }
    prim.end();
}

/// Hit counts of each segment of a closed loop drawn on its own.
fn segment_hits(c: &mut Context, v: &[(f32, f32)], closed: bool) -> Vec<u32> {
    let mut hits = vec![0u32; (W * H) as usize];
    let n = if closed { v.len() } else { v.len() - 1 };
    for k in 0..n {
        let (a, b) = (v[k], v[(k + 1) % v.len()]);
        let cov = coverage(c, |c| draw_lines(c, PrimitiveMode::Lines, &[a, b]));
        add(&mut hits, &cov);
    }
    hits
}

#[test]
fn square_line_loop_hits_each_corner_once() {
    let mut c = ctx2d();
    let sq = [(10.5, 10.5), (20.5, 10.5), (20.5, 20.5), (10.5, 20.5)];
    let hits = segment_hits(&mut c, &sq, true);
    // The outline of the 11x11 square from pixel 10 to 20, each pixel once.
    check_counts("square loop", &hits, |x, y| {
        let on = ((x == 10 || x == 20) && (10..=20).contains(&y)) || ((y == 10 || y == 20) && (10..=20).contains(&x));
        Some(on as u32)
    });
    let loop_cov = coverage(&mut c, |c| draw_lines(c, PrimitiveMode::LineLoop, &sq));
    let seg_cov: Vec<bool> = hits.iter().map(|&h| h > 0).collect();
    assert!(loop_cov == seg_cov, "GL_LINE_LOOP differs from its segments drawn one by one");
    let mut strip: Vec<(f32, f32)> = sq.to_vec();
    strip.push(sq[0]);
    let strip_cov = coverage(&mut c, |c| draw_lines(c, PrimitiveMode::LineStrip, &strip));
    assert!(strip_cov == seg_cov, "closed GL_LINE_STRIP differs from its segments");
}

#[test]
fn diamond_line_loop_hits_each_pixel_once() {
    let mut c = ctx2d();
    let d = [(32.5, 20.5), (44.5, 32.5), (32.5, 44.5), (20.5, 32.5)];
    let hits = segment_hits(&mut c, &d, true);
    assert!(hits.iter().all(|&h| h <= 1), "a pixel of the diamond loop was hit twice");
    assert_eq!(hits.iter().sum::<u32>(), 48, "a 12-pixel-per-side diamond has 48 pixels");
    for corner in [(32, 20), (44, 32), (32, 44), (20, 32)] {
        assert_eq!(hits[idx(corner.0, corner.1)], 1, "corner {corner:?}");
    }
    let loop_cov = coverage(&mut c, |c| draw_lines(c, PrimitiveMode::LineLoop, &d));
    assert!(loop_cov == hits.iter().map(|&h| h > 0).collect::<Vec<_>>());
}

#[test]
fn off_centre_square_loop_hits_each_corner_once() {
    // Corners inside (not on) their pixels' diamonds: by the diamond-exit rule
    // each corner pixel is produced by the segment leaving it and only by that
    // one. Mesa (softpipe and llvmpipe) draws each corner exactly once here.
    let mut c = ctx2d();
    let sq = [(10.375, 10.625), (30.375, 10.625), (30.375, 25.625), (10.375, 25.625)];
    let hits = segment_hits(&mut c, &sq, true);
    let twice: Vec<(i32, i32)> = (0..W * H).filter(|&i| hits[i as usize] > 1).map(|i| (i % W, i / W)).collect();
    let corners: Vec<((i32, i32), u32)> = [(10, 10), (30, 10), (30, 25), (10, 25)].iter().map(|&(x, y)| ((x, y), hits[idx(x, y)])).collect();
    assert!(
        twice.is_empty() && corners.iter().all(|c| c.1 == 1),
        "pixels hit twice: {twice:?}; corner hit counts: {corners:?}"
    );
}

#[test]
fn horizontal_and_vertical_lines_are_half_open() {
    let mut c = ctx2d();
    let cov = coverage(&mut c, |c| draw_lines(c, PrimitiveMode::Lines, &[(0.5, 0.5), (4.5, 0.5)]));
    assert_eq!(drawn(&cov), vec![(0, 0), (1, 0), (2, 0), (3, 0)]);
    // Drawn backwards the first pixel is the start one and the end one is left out.
    let cov = coverage(&mut c, |c| draw_lines(c, PrimitiveMode::Lines, &[(4.5, 0.5), (0.5, 0.5)]));
    assert_eq!(drawn(&cov), vec![(1, 0), (2, 0), (3, 0), (4, 0)]);
    let cov = coverage(&mut c, |c| draw_lines(c, PrimitiveMode::Lines, &[(7.5, 2.5), (7.5, 6.5)]));
    assert_eq!(drawn(&cov), vec![(7, 2), (7, 3), (7, 4), (7, 5)]);
    // A zero-length line exits no diamond.
    let cov = coverage(&mut c, |c| draw_lines(c, PrimitiveMode::Lines, &[(9.5, 9.5), (9.5, 9.5)]));
    assert!(drawn(&cov).is_empty(), "zero-length line drew {:?}", drawn(&cov));
}

/// The fragments the diamond-exit rule produces for a segment a→b (§3.4.1),
/// with the value of |x - xf| + |y - yf| at its closest point.
fn diamond_exit(a: (f64, f64), b: (f64, f64)) -> Vec<(i32, i32)> {
    let mut out = Vec::new();
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let x0 = a.0.min(b.0).floor() as i32 - 1;
    let x1 = a.0.max(b.0).ceil() as i32 + 1;
    let y0 = a.1.min(b.1).floor() as i32 - 1;
    let y1 = a.1.max(b.1).ceil() as i32 + 1;
    for y in y0..=y1 {
        for x in x0..=x1 {
            let (xf, yf) = (x as f64 + 0.5, y as f64 + 0.5);
            let f = |t: f64| (a.0 + t * dx - xf).abs() + (a.1 + t * dy - yf).abs();
            let mut ts = vec![0.0, 1.0];
            if dx != 0.0 {
                ts.push((xf - a.0) / dx);
            }
            if dy != 0.0 {
                ts.push((yf - a.1) / dy);
            }
            let min = ts.into_iter().filter(|t| (0.0..=1.0).contains(t)).map(f).fold(f64::INFINITY, f64::min);
            if min < 0.5 && f(1.0) >= 0.5 {
                out.push((x, y));
            }
        }
    }
    out
}

#[test]
fn random_lines_follow_the_diamond_exit_rules() {
    // §3.4.1 allows other algorithms within four rules: fragments within one
    // unit of the diamond-exit fragments, a count differing by at most one, one
    // fragment per column (x-major) or row (y-major), and same-direction
    // segments sharing an end point neither duplicate nor drop fragments.
    let mut c = ctx2d();
    let mut rng = Rng(0x1234_5678_9abc_def1);
    for case in 0..300 {
        let a = (4.0 + rng.next() as f64 * 56.0, 4.0 + rng.next() as f64 * 56.0);
        let b = (4.0 + rng.next() as f64 * 56.0, 4.0 + rng.next() as f64 * 56.0);
        // Coordinates are exact in f32 and in the ortho mapping (multiples of 1/1024).
        let q = |v: f64| (v * 1024.0).round() / 1024.0;
        let (a, b) = ((q(a.0), q(a.1)), (q(b.0), q(b.1)));
        let cov = coverage(&mut c, |c| draw_lines(c, PrimitiveMode::Lines, &[(a.0 as f32, a.1 as f32), (b.0 as f32, b.1 as f32)]));
        let got = drawn(&cov);
        let want = diamond_exit(a, b);
        let x_major = (b.0 - a.0).abs() >= (b.1 - a.1).abs();
        assert!(
            (got.len() as i64 - want.len() as i64).abs() <= 1,
            "case {case} {a:?}->{b:?}: {} fragments, diamond exit gives {}",
            got.len(),
            want.len()
        );
        for &(x, y) in got.iter().filter(|_| !want.is_empty()) {
            assert!(
                want.iter().any(|&(wx, wy)| (wx - x).abs() <= 1 && (wy - y).abs() <= 1),
                "case {case} {a:?}->{b:?}: fragment ({x},{y}) is more than one unit from every diamond-exit fragment"
            );
        }
        let mut majors: Vec<i32> = got.iter().map(|&(x, y)| if x_major { x } else { y }).collect();
        majors.sort();
        let n = majors.len();
        majors.dedup();
        assert_eq!(majors.len(), n, "case {case} {a:?}->{b:?}: two fragments in one {}", if x_major { "column" } else { "row" });
    }
}

#[test]
fn same_direction_segments_sharing_an_end_point_do_not_duplicate_or_gap() {
    let mut c = ctx2d();
    let mut rng = Rng(0xdead_beef_cafe_f00d);
    for case in 0..200 {
        // Two x-major left-to-right segments a→m→b, or the y-major bottom-to-top mirror.
        let q = |v: f32| (v * 1024.0).round() / 1024.0;
        // All inside the window: |slope| < 0.6, steps of at most 15.
        let ax = q(3.0 + rng.next() * 10.0);
        let mx = q(ax + 5.0 + rng.next() * 10.0);
        let bx = q(mx + 5.0 + rng.next() * 10.0);
        let ay = q(22.0 + rng.next() * 20.0);
        let my = q(ay + (mx - ax) * (rng.next() - 0.5) * 1.2);
        let by = q(my + (bx - mx) * (rng.next() - 0.5) * 1.2);
        let y_major = case % 2 == 1;
        let p = |x: f32, y: f32| if y_major { (y, x) } else { (x, y) };
        let (a, m, b) = (p(ax, ay), p(mx, my), p(bx, by));
        let h = segment_hits(&mut c, &[a, m, b], false);
        assert!(h.iter().all(|&n| n <= 1), "case {case} {a:?} {m:?} {b:?}: duplicate fragment at the shared point");
        // Continuity: the fragments fill one contiguous run of major-axis
        // steps, one each, starting and ending within a unit of a and b.
        let majors: Vec<i32> = (0..(W * H) as usize)
            .filter(|&i| h[i] > 0)
            .map(|i| if y_major { i as i32 / W } else { i as i32 % W })
            .collect();
        let (lo, hi) = (*majors.iter().min().unwrap(), *majors.iter().max().unwrap());
        for k in lo..=hi {
            let count: u32 = (0..W).map(|n| if y_major { h[idx(n, k)] } else { h[idx(k, n)] }).sum();
            assert_eq!(count, 1, "case {case} {a:?} {m:?} {b:?}: major-axis step {k} has {count} fragments");
        }
        let (sa, sb) = if y_major { (a.1, b.1) } else { (a.0, b.0) };
        assert!((lo - sa.floor() as i32).abs() <= 1 && (hi - sb.floor() as i32).abs() <= 1, "case {case}: run {lo}..={hi} for {sa}..{sb}");
        // As a GL_LINE_STRIP the same pixels.
        let cov = coverage(&mut c, |c| draw_lines(c, PrimitiveMode::LineStrip, &[a, m, b]));
        assert!(cov == h.iter().map(|&n| n > 0).collect::<Vec<_>>(), "case {case}: strip differs from its segments");
    }
}

// ---------------------------------------------------------------------------
// Points (§3.3).

/// The pixels a non-antialiased point of integer size `s` at window x covers, along one axis.
fn point_span(x: f32, s: i32) -> std::ops::Range<i32> {
    if s % 2 == 1 {
        let c = x.floor() as i32; // centre floor(x) + 1/2
        c - (s - 1) / 2..c + (s - 1) / 2 + 1
    } else {
        let c = (x + 0.5).floor() as i32; // centre floor(x + 1/2)
        c - s / 2..c + s / 2
    }
}

#[test]
fn points_cover_size_squared_pixels_where_the_spec_puts_them() {
    let mut c = ctx2d();
    for s in 1..=8 {
        for (x, y) in [(20.25f32, 30.75f32), (20.5, 30.5), (20.0, 30.0), (20.75, 30.25), (20.875, 30.125), (21.0, 29.5)] {
            c.point_size(s as f32).unwrap();
            let cov = coverage(&mut c, |c| {
                let mut prim = c.begin(PrimitiveMode::Points);
                prim.vertex2f(x, y);
                prim.end();
            });
            let (xr, yr) = (point_span(x, s), point_span(y, s));
            let mut want = Vec::new();
            for py in yr.clone() {
                for px in xr.clone() {
                    want.push((px, py));
                }
            }
            assert_eq!(drawn(&cov), want, "point of size {s} at ({x},{y})");
        }
    }
}

#[test]
fn point_sizes_round_to_integers() {
    let mut c = ctx2d();
    for (size, px) in [(0.3f32, 1), (1.4, 1), (2.4, 2), (2.6, 3), (3.9, 4)] {
        c.point_size(size).unwrap();
        let cov = coverage(&mut c, |c| {
            let mut prim = c.begin(PrimitiveMode::Points);
            prim.vertex2f(30.25, 30.25);
            prim.end();
        });
        assert_eq!(drawn(&cov).len(), px * px, "point size {size}");
    }
}

#[test]
fn points_are_clipped_by_their_centre_only() {
    let mut c = ctx2d();
    c.point_size(4.0).unwrap();
    // Centre inside, square partly outside the window: the inside part is drawn.
    let cov = coverage(&mut c, |c| {
        let mut prim = c.begin(PrimitiveMode::Points);
        prim.vertex2f(0.25, 40.25);
        prim.end();
    });
    assert_eq!(drawn(&cov), vec![(0, 38), (1, 38), (0, 39), (1, 39), (0, 40), (1, 40), (0, 41), (1, 41)]);
    // Centre outside: nothing, although the square would reach into the window.
    let cov = coverage(&mut c, |c| {
        let mut prim = c.begin(PrimitiveMode::Points);
        prim.vertex2f(-0.25, 40.25);
        prim.end();
    });
    assert!(drawn(&cov).is_empty(), "point with its centre outside drew {:?}", drawn(&cov));
}

// ---------------------------------------------------------------------------
// Clipping (§2.12).

/// A clip-space vertex with a colour.
#[derive(Clone, Copy, Debug)]
struct CV {
    clip: [f64; 4],
    color: [f64; 3],
}

/// What the triangle a, b, c should look like, drawn with identity matrices
/// into viewport `vp`: for pixel (x, y), Some(colour, window z) if it must be
/// drawn, Some(None) if it must not, None if too close to an edge to judge.
/// Needs all w > 0 (then the screen image is a plain triangle).
fn oracle(t: &[CV; 3], vp: [i32; 4], range: (f64, f64), x: i32, y: i32) -> Option<Option<([f64; 3], f64)>> {
    let win = |v: &CV| {
        let (x, y, z, w) = (v.clip[0], v.clip[1], v.clip[2], v.clip[3]);
        (vp[0] as f64 + (x / w + 1.0) * 0.5 * vp[2] as f64, vp[1] as f64 + (y / w + 1.0) * 0.5 * vp[3] as f64, z / w)
    };
    let p: Vec<(f64, f64, f64)> = t.iter().map(win).collect();
    let (px, py) = (x as f64 + 0.5, y as f64 + 0.5);
    let area = (p[1].0 - p[0].0) * (p[2].1 - p[0].1) - (p[2].0 - p[0].0) * (p[1].1 - p[0].1);
    let bary: Vec<f64> = (0..3)
        .map(|i| {
            let (a, b) = (p[(i + 1) % 3], p[(i + 2) % 3]);
            ((b.0 - a.0) * (py - a.1) - (px - a.0) * (b.1 - a.1)) / area
        })
        .collect();
    // Distances in pixels from the three edges (scaled barycentrics).
    let mut inside_margin = f64::INFINITY;
    for i in 0..3 {
        let (a, b) = (p[(i + 1) % 3], p[(i + 2) % 3]);
        let len = ((b.0 - a.0).powi(2) + (b.1 - a.1).powi(2)).sqrt();
        inside_margin = inside_margin.min(bary[i] * area.abs() / len);
    }
    let zn: f64 = (0..3).map(|i| bary[i] * p[i].2).sum();
    let m = 0.02; // pixels / NDC units too close to call
    let in_vp = px > vp[0] as f64 && px < (vp[0] + vp[2]) as f64 && py > vp[1] as f64 && py < (vp[1] + vp[3]) as f64;
    let out_of_range = inside_margin < -m || zn < -1.0 - m || zn > 1.0 + m || !in_vp;
    if out_of_range {
        return Some(None);
    }
    if inside_margin < m || zn < -1.0 + m || zn > 1.0 - m {
        return None;
    }
    // Perspective-correct colour: weights b_i / w_i.
    let ws: Vec<f64> = (0..3).map(|i| bary[i] / t[i].clip[3]).collect();
    let sum: f64 = ws.iter().sum();
    let col = std::array::from_fn(|c| (0..3).map(|i| ws[i] * t[i].color[c]).sum::<f64>() / sum);
    Some(Some((col, range.0 + (zn * 0.5 + 0.5) * (range.1 - range.0))))
}

fn check_clipped_triangle(name: &str, t: &[CV; 3]) {
    check_clipped_triangle_in(name, t, (0.0, 1.0));
}

fn check_clipped_triangle_in(name: &str, t: &[CV; 3], range: (f64, f64)) {
    let vp = [8, 12, 40, 36];
    let mut c = Context::new(W, H);
    c.viewport(vp[0], vp[1], vp[2], vp[3]).unwrap();
    c.depth_range(range.0, range.1);
    c.clear_color(0.0, 0.0, 0.0, 0.0);
    c.clear_depth(1.0);
    c.clear(swgl::ClearMask::COLOR | swgl::ClearMask::DEPTH);
    c.set_capability(swgl::Capability::DepthTest, true);
    c.depth_func(swgl::CompareFunc::Always);
    let mut prim = c.begin(PrimitiveMode::Triangles);
    for v in t {
        prim.color4f(v.color[0] as f32, v.color[1] as f32, v.color[2] as f32, 1.0);
        prim.vertex4f(v.clip[0] as f32, v.clip[1] as f32, v.clip[2] as f32, v.clip[3] as f32);
    }
    prim.end();
    assert_eq!(c.get_error(), None);
    let fb = c.framebuffer();
    let max = fb.depth_max as f64;
    let mut bad = Vec::new();
    let mut judged = 0;
    for y in 0..H {
        for x in 0..W {
            let px = fb.color[idx(x, y)];
            let rgba = px.to_le_bytes();
            match oracle(t, vp, range, x, y) {
                None => {}
                Some(None) => {
                    if px != 0 {
                        bad.push(format!("({x},{y}) drawn {rgba:?}, should be clipped"));
                    }
                }
                Some(Some((col, z))) => {
                    judged += 1;
                    if px == 0 {
                        bad.push(format!("({x},{y}) missing"));
                        continue;
                    }
                    for ch in 0..3 {
                        let want = col[ch] * 255.0;
                        if (rgba[ch] as f64 - want).abs() > 2.5 {
                            bad.push(format!("({x},{y}) channel {ch} = {} want {want:.1}", rgba[ch]));
                        }
                    }
                    let dz = fb.depth[idx(x, y)] as f64 / max;
                    if (dz - z).abs() > 1e-3 {
                        bad.push(format!("({x},{y}) depth {dz:.5} want {z:.5}"));
                    }
                }
            }
        }
    }
    assert!(judged > 50, "{name}: only {judged} pixels could be judged; the case is badly chosen");
    assert!(bad.is_empty(), "{name}: {} bad pixels, first: {:?}", bad.len(), &bad[..bad.len().min(10)]);
}

#[test]
fn triangles_crossing_each_view_volume_plane_are_clipped_and_interpolated() {
    // For each plane (-x, +x, -y, +y, -z, +z), a triangle poking out through it
    // only, once with w = 1 everywhere and once with w = 1, 2, 0.5.
    for plane in 0..6 {
        let axis = plane / 2;
        let sign = if plane % 2 == 0 { -1.0 } else { 1.0 };
        for ws in [[1.0, 1.0, 1.0], [1.0, 2.0, 0.5], [3.0, 0.7, 1.6]] {
            // NDC positions: vertex 0 is 0.8 beyond the plane; the others well inside.
            let mut ndc = [[0.0f64; 3]; 3];
            if axis < 2 {
                let b = 1 - axis;
                ndc[0][axis] = 1.8 * sign;
                ndc[0][b] = 0.1;
                ndc[1][axis] = -0.6 * sign;
                ndc[1][b] = -0.7;
                ndc[2][axis] = -0.6 * sign;
                ndc[2][b] = 0.7;
                ndc[0][2] = -0.3;
                ndc[1][2] = 0.2;
                ndc[2][2] = 0.4;
            } else {
                // z does not move the image; keep the triangle large on screen.
                ndc = [[-0.7, -0.7, 1.8 * sign], [0.7, -0.6, 0.2], [0.0, 0.7, -0.4 * sign]];
            }
            let colors = [[1.0, 0.0, 0.2], [0.0, 1.0, 0.3], [0.1, 0.2, 1.0]];
            let t: [CV; 3] = std::array::from_fn(|i| {
                let w = ws[i];
                CV { clip: [ndc[i][0] * w, ndc[i][1] * w, ndc[i][2] * w, w], color: colors[i] }
            });
            check_clipped_triangle(&format!("plane {plane}, w {ws:?}"), &t);
        }
    }
}

#[test]
fn triangle_crossing_several_planes_at_once() {
    let t = [
        CV { clip: [-3.0, -0.2, 0.0, 1.5], color: [1.0, 0.0, 0.0] },
        CV { clip: [2.5, -2.5, 1.9, 1.0], color: [0.0, 1.0, 0.0] },
        CV { clip: [0.3, 4.0, -2.0, 2.0], color: [0.0, 0.0, 1.0] },
    ];
    check_clipped_triangle("three planes", &t);
}

#[test]
fn clipped_depth_follows_the_depth_range() {
    // Crossing the near and far planes with glDepthRange(0.2, 0.6) and (0.9, 0.1).
    let t = [
        CV { clip: [-0.7, -0.7, -1.8, 1.0], color: [1.0, 0.0, 0.0] },
        CV { clip: [1.4, -1.2, 3.0, 2.0], color: [0.0, 1.0, 0.0] },
        CV { clip: [0.0, 0.35, 0.1, 0.5], color: [0.0, 0.0, 1.0] },
    ];
    check_clipped_triangle_in("depth range 0.2..0.6", &t, (0.2, 0.6));
    check_clipped_triangle_in("depth range 0.9..0.1", &t, (0.9, 0.1));
}

#[test]
fn lines_are_clipped_to_the_viewport_and_interpolate_perspective_correctly() {
    // From NDC (-0.5, 0.05) with w = 1 to NDC (3, 0.05) with w = 2: clipped at
    // NDC x = 1. Window: x from 18 to 88 (cut at 48), row 30.
    let vp = [8, 12, 40, 36];
    let mut c = Context::new(W, H);
    c.viewport(vp[0], vp[1], vp[2], vp[3]).unwrap();
    let cov = coverage(&mut c, |c| {
        let mut prim = c.begin(PrimitiveMode::Lines);
        prim.color4f(0.0, 0.0, 1.0, 1.0);
        prim.vertex4f(-0.5, 0.05, 0.0, 1.0);
        prim.color4f(1.0, 0.0, 1.0, 1.0);
        prim.vertex4f(6.0, 0.1, 0.0, 2.0);
        prim.end();
    });
    let d = drawn(&cov);
    let want: Vec<(i32, i32)> = (18..48).map(|x| (x, 30)).collect();
    assert_eq!(d, want, "clipped line pixels");
    let fb = c.framebuffer();
    for x in 18..48 {
        let s = (x as f64 + 0.5 - 18.0) / 70.0; // screen-space parameter along the unclipped line
        let t = (s / 2.0) / ((1.0 - s) / 1.0 + s / 2.0);
        let red = fb.color[idx(x, 30)].to_le_bytes()[0] as f64;
        assert!((red - t * 255.0).abs() <= 3.0, "pixel ({x},30): red {red}, want {:.1}", t * 255.0);
    }
    // A point outside the near or far plane is not drawn, inside it is.
    let cov = coverage(&mut c, |c| {
        let mut prim = c.begin(PrimitiveMode::Points);
        prim.vertex4f(0.0, 0.0, -1.5, 1.0);
        prim.vertex4f(0.5, 0.0, 2.2, 2.0);
        prim.vertex4f(0.0, 0.5, 0.9, 1.0);
        prim.end();
    });
    assert_eq!(drawn(&cov), vec![(28, 39)], "only the point inside the depth range");
}

#[test]
fn triangle_behind_the_eye_draws_nothing() {
    let mut c = Context::new(W, H);
    c.matrix_mode(MatrixMode::Projection);
    c.frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0).unwrap();
    c.matrix_mode(MatrixMode::Modelview);
    // All three vertices behind the eye (eye z > 0, so clip w < 0); a naive
    // division by w would draw them mirrored onto the screen.
    let cov = coverage(&mut c, |c| {
        let mut prim = c.begin(PrimitiveMode::Triangles);
        prim.vertex3f(-5.0, -4.0, 2.0);
        prim.vertex3f(5.0, -4.0, 2.0);
        prim.vertex3f(0.0, 5.0, 3.0);
        prim.end();
    });
    assert!(drawn(&cov).is_empty(), "triangle behind the eye drew {} pixels", drawn(&cov).len());
    // Directly in clip coordinates: all w < 0.
    let cov = coverage(&mut c, |c| {
        c.matrix_mode(MatrixMode::Projection);
        c.load_identity();
        c.matrix_mode(MatrixMode::Modelview);
        let mut prim = c.begin(PrimitiveMode::Triangles);
        prim.vertex4f(0.5, 0.5, 0.0, -1.0);
        prim.vertex4f(-0.5, 0.5, 0.0, -1.0);
        prim.vertex4f(0.0, -0.5, 0.0, -1.0);
        prim.end();
    });
    assert!(drawn(&cov).is_empty(), "triangle with w < 0 drew {} pixels", drawn(&cov).len());
}

#[test]
fn triangle_partly_behind_the_eye_draws_only_its_front_part() {
    // One vertex in front of the near plane, two behind the eye: only pixels on
    // the front vertex's side may be drawn, and the front vertex's pixel is.
    let mut c = Context::new(W, H);
    c.matrix_mode(MatrixMode::Projection);
    c.frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0).unwrap();
    c.matrix_mode(MatrixMode::Modelview);
    let cov = coverage(&mut c, |c| {
        let mut prim = c.begin(PrimitiveMode::Triangles);
        prim.vertex3f(0.0, -1.0, -2.0); // in front: NDC y = -0.5 → window y = 16
        prim.vertex3f(-3.0, -1.0, 2.0); // behind the eye
        prim.vertex3f(3.0, -1.0, 2.0);
        prim.end();
    });
    // Cut at the near plane, the triangle is (32,16), (8,0), (56,0) in window coordinates.
    let ring = [(8.0f32, 0.0f32), (56.0, 0.0), (32.0, 16.0)];
    let mut bad = Vec::new();
    for y in 0..H {
        for x in 0..W {
            if let Some(inside) = in_convex(&ring, x as f64 + 0.5, y as f64 + 0.5, 0.05) {
                if cov[idx(x, y)] != inside {
                    bad.push((x, y, cov[idx(x, y)]));
                }
            }
        }
    }
    assert!(bad.is_empty(), "{} wrong pixels (x, y, drawn), first {:?}", bad.len(), &bad[..bad.len().min(8)]);
}

#[test]
fn user_clip_planes_cut_a_full_screen_quad_at_the_expected_column() {
    // (plane equation in object space, modelview when it is given, predicate of kept pixels)
    type Keep = fn(i32, i32) -> bool;
    let cases: [([f64; 4], Option<(f64, f64)>, Keep); 6] = [
        ([1.0, 0.0, 0.0, -20.25], None, |x, _| x >= 20),  // x >= 20.25
        ([-1.0, 0.0, 0.0, 30.25], None, |x, _| x <= 29),  // x <= 30.25
        ([0.0, 1.0, 0.0, -9.75], None, |_, y| y >= 10),    // y >= 9.75
        ([0.0, -2.0, 0.0, 81.0], None, |_, y| y <= 40),   // y <= 40.5 is on a centre: half-open either way
        ([1.0, 0.0, 0.0, -5.25], Some((10.0, 0.0)), |x, _| x >= 15), // given under translate(10): eye x >= 15.25
        ([1.0, -1.0, 0.0, 0.25], None, |x, y| x - y >= 0), // x - y >= -0.25 (diagonal)
    ];
    for (i, (eq, mv, keep)) in cases.iter().enumerate() {
        for plane in 0..6u32 {
            let mut c = ctx2d();
            if let Some((tx, ty)) = mv {
                c.translate(*tx, *ty, 0.0);
            }
            c.clip_plane(GL_CLIP_PLANE0 + plane, eq).unwrap();
            c.load_identity();
            c.set_capability(swgl::Capability::clip_plane(plane as usize), true);
            let cov = coverage(&mut c, |c| {
                let mut prim = c.begin(PrimitiveMode::Quads);
                prim.vertex2f(0.0, 0.0);
                prim.vertex2f(64.0, 0.0);
                prim.vertex2f(64.0, 64.0);
                prim.vertex2f(0.0, 64.0);
                prim.end();
            });
            let mut bad = Vec::new();
            for y in 0..H {
                for x in 0..W {
                    if i == 3 && y == 40 {
                        continue; // the plane passes through this row's centres
                    }
                    if cov[idx(x, y)] != keep(x, y) {
                        bad.push((x, y, cov[idx(x, y)]));
                    }
                }
            }
            assert!(bad.is_empty(), "case {i} {eq:?} on GL_CLIP_PLANE{plane}: {} wrong pixels, first {:?}", bad.len(), &bad[..bad.len().min(8)]);
        }
    }
}

#[test]
fn user_clip_planes_combine_and_disable() {
    let mut c = ctx2d();
    c.clip_plane(GL_CLIP_PLANE1, &[1.0, 0.0, 0.0, -10.25]).unwrap();
    c.clip_plane(GL_CLIP_PLANE4, &[0.0, -1.0, 0.0, 50.25]).unwrap();
    c.set_capability(swgl::Capability::ClipPlane1, true);
    c.set_capability(swgl::Capability::ClipPlane4, true);
    let quad = |c: &mut Context| {
        let mut prim = c.begin(PrimitiveMode::Quads);
        prim.vertex2f(0.0, 0.0);
        prim.vertex2f(64.0, 0.0);
        prim.vertex2f(64.0, 64.0);
        prim.vertex2f(0.0, 64.0);
        prim.end();
    };
    let cov = coverage(&mut c, quad);
    for y in 0..H {
        for x in 0..W {
            assert_eq!(cov[idx(x, y)], x >= 10 && y <= 49, "two planes at ({x},{y})");
        }
    }
    c.set_capability(swgl::Capability::ClipPlane1, false);
    let cov = coverage(&mut c, quad);
    for y in 0..H {
        for x in 0..W {
            assert_eq!(cov[idx(x, y)], y <= 49, "plane 4 only at ({x},{y})");
        }
    }
    // Lines and points are clipped by user planes too.
    let cov = coverage(&mut c, |c| {
        let mut prim = c.begin(PrimitiveMode::Lines);
        prim.vertex2f(5.5, 0.25);
        prim.vertex2f(5.5, 63.75);
        prim.end();
        let mut prim = c.begin(PrimitiveMode::Points);
        prim.vertex2f(20.5, 55.5);
        prim.vertex2f(21.5, 45.5);
        prim.end();
    });
    let d = drawn(&cov);
    assert!(d.iter().all(|&(_, y)| y <= 49), "line/point beyond plane 4: {:?}", d.iter().filter(|p| p.1 > 49).collect::<Vec<_>>());
    assert!(cov[idx(5, 49)] && cov[idx(21, 45)] && !cov[idx(20, 55)]);
}
