//! GL_POLYGON_SMOOTH against an analytic coverage reference (Mesa's
//! drivers ignore the capability, so there is no Mesa image to compare
//! with): every pixel's alpha is the area of the pixel square inside the
//! triangle, estimated here independently by 128 x 128 point samples per
//! pixel; the coverage of adjacent triangles adds up to 1 along their
//! shared edge; GL_LINE_SMOOTH's rules that images show poorly.
//!
//! Run with `cargo test --release --test antialias`.

use swgl::{BlendFactor, Capability, ClearMask, Context, MatrixMode, PrimitiveMode};

const W: i32 = 48;
const H: i32 = 48;

fn ctx() -> Context {
    let mut c = Context::builder(W, H).depth_bits(0).build().expect("a context");
    c.matrix_mode(MatrixMode::Projection);
    c.load_identity();
    c.ortho(0.0, W as f64, 0.0, H as f64, -1.0, 1.0).expect("ortho");
    c.matrix_mode(MatrixMode::Modelview);
    c.load_identity();
    c.clear_color(0.0, 0.0, 0.0, 0.0);
    c.clear(ClearMask::COLOR);
    c
}

fn alpha(img: &[u8], x: i32, y: i32) -> u8 {
    img[((y * W + x) * 4 + 3) as usize]
}

/// The fraction of pixel square (x, y) inside triangle `t`, by point
/// sampling on a 128 x 128 grid (error below about 1.2% per edge crossing the pixel).
fn sampled_area(t: &[(f64, f64); 3], x: i32, y: i32) -> f64 {
    const N: i32 = 128;
    let side = |p: (f64, f64), q: (f64, f64), r: (f64, f64)| (q.0 - p.0) * (r.1 - p.1) - (q.1 - p.1) * (r.0 - p.0);
    let orient = side(t[0], t[1], t[2]).signum();
    let mut inside = 0;
    for j in 0..N {
        for i in 0..N {
            let s = (x as f64 + (i as f64 + 0.5) / N as f64, y as f64 + (j as f64 + 0.5) / N as f64);
            if (0..3).all(|k| side(t[k], t[(k + 1) % 3], s) * orient >= 0.0) {
                inside += 1;
            }
        }
    }
    inside as f64 / (N * N) as f64
}

/// Draws `t` white with GL_POLYGON_SMOOTH, unblended, and checks every
/// pixel's alpha against the sampled area; returns the largest error in 1/255.
fn check_triangle(t: [(f64, f64); 3]) -> f64 {
    let mut c = ctx();
    c.enable(Capability::PolygonSmooth);
    let mut p = c.begin(PrimitiveMode::Triangles);
    p.color4f(1.0, 1.0, 1.0, 1.0);
    for v in t {
        p.vertex2f(v.0 as f32, v.1 as f32);
    }
    p.end();
    let img = c.read_rgba8();
    let mut worst = 0.0f64;
    for y in 0..H {
        for x in 0..W {
            let want = sampled_area(&t, x, y) * 255.0;
            let got = alpha(&img, x, y) as f64;
            let err = (got - want).abs();
            assert!(err <= 4.0, "triangle {t:?}: pixel ({x}, {y}) alpha {got}, area x 255 = {want:.2}");
            // Fragments where the triangle touches the square, and only there.
            let drawn = img[((y * W + x) * 4) as usize] > 0;
            assert!(drawn || want < 0.5, "pixel ({x}, {y}) of area x 255 = {want:.2} not drawn");
            assert!(!drawn || want > 0.0 || got == 0.0, "pixel ({x}, {y}) drawn outside the triangle");
            worst = worst.max(err);
        }
    }
    worst
}

#[test]
fn polygon_smooth_coverage_is_the_area() {
    let tris = [
        // Large, both orientations.
        [(3.3, 4.1), (41.7, 9.6), (17.2, 44.8)],
        [(3.3, 4.1), (17.2, 44.8), (41.7, 9.6)],
        // Thin sliver (narrower than a pixel) and a needle.
        [(2.2, 20.3), (45.6, 22.9), (2.4, 21.1)],
        [(24.1, 1.3), (25.0, 46.2), (24.6, 1.2)],
        // Axis-aligned edges on and off the pixel grid.
        [(10.0, 10.0), (30.0, 10.0), (10.0, 30.0)],
        [(10.25, 10.5), (30.75, 10.5), (10.25, 30.125)],
        // Smaller than a pixel, inside one and across four.
        [(20.2, 20.3), (20.8, 20.4), (20.5, 20.9)],
        [(20.7, 20.6), (21.4, 20.7), (21.1, 21.5)],
    ];
    for t in tris {
        check_triangle(t);
    }
}

/// Two triangles sharing an edge, blended with (ONE, ONE): the pixels the
/// shared edge crosses (and no others) get the coverage of both, which
/// sums to the whole pixel.
#[test]
fn polygon_smooth_shared_edge_sums_to_one() {
    let mut c = ctx();
    c.enable(Capability::PolygonSmooth);
    c.enable(Capability::Blend);
    c.blend_func(BlendFactor::One, BlendFactor::One, BlendFactor::One, BlendFactor::One).expect("blend func");
    let mut p = c.begin(PrimitiveMode::Triangles);
    p.color4f(1.0, 1.0, 1.0, 1.0);
    // A quad from (4.3, 5.2) to (43.6, 41.9) split along its diagonal.
    p.vertex2f(4.3, 5.2).vertex2f(43.6, 5.2).vertex2f(43.6, 41.9);
    p.vertex2f(4.3, 5.2).vertex2f(43.6, 41.9).vertex2f(4.3, 41.9);
    p.end();
    let img = c.read_rgba8();
    // Pixels well inside the quad: full coverage, the diagonal's included.
    for y in 6..41 {
        for x in 5..43 {
            let a = alpha(&img, x, y);
            assert!(a >= 253, "pixel ({x}, {y}) inside the quad: alpha {a}");
        }
    }
}

/// Coverage never raises alpha: a smooth line's alpha is at most the
/// fragment's; a zero-length smooth line draws nothing; across a line the
/// coverage is the ramp clamp(w/2 + 1/2 − d) of the distance d (Mesa's),
/// and around each end point the ramp clamp(1/2 + u) of the distance u inside.
#[test]
fn line_smooth_coverage_rules() {
    let mut c = ctx();
    c.enable(Capability::LineSmooth);
    c.line_width(3.5).expect("width");
    let mut p = c.begin(PrimitiveMode::Lines);
    p.color4f(1.0, 1.0, 1.0, 0.4);
    p.vertex2f(4.3, 20.2).vertex2f(40.1, 20.2);
    p.vertex2f(10.3, 40.3).vertex2f(10.3, 40.3);
    p.end();
    let img = c.read_rgba8();
    for y in 0..H {
        for x in 0..W {
            assert!(alpha(&img, x, y) <= 102, "pixel ({x}, {y}) alpha {} above the fragment's", alpha(&img, x, y));
        }
    }
    for y in 35..46 {
        for x in 5..16 {
            assert_eq!(img[((y * W + x) * 4) as usize], 0, "zero-length line drew pixel ({x}, {y})");
        }
    }
    // Width 1: the rows at distances 0.3 and 0.7 from the line get 0.7 and 0.3.
    let mut c = ctx();
    c.enable(Capability::LineSmooth);
    let mut p = c.begin(PrimitiveMode::Lines);
    p.color4f(1.0, 1.0, 1.0, 1.0);
    p.vertex2f(4.3, 20.2).vertex2f(40.1, 20.2);
    p.end();
    let img = c.read_rgba8();
    // (Within one level: 20.2 is not exact in binary.)
    let near = |x: i32, y: i32, want: f32| {
        let a = alpha(&img, x, y) as f32;
        assert!((a - want * 255.0).abs() <= 1.0, "pixel ({x}, {y}): alpha {a}, want {}", want * 255.0);
    };
    near(20, 20, 0.7);
    near(20, 19, 0.3);
    near(20, 21, 0.0);
    // The ends: half a pixel's ramp around each end point.
    near(4, 20, 0.7 * 0.7);
    near(40, 20, 0.7 * 0.1);
}
