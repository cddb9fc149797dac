//! Rules of the rasterization modes that images show poorly: the line
//! stipple counter across the binned renderer's bands and along strips,
//! and the point attenuation formula.
//!
//! Run with `cargo test --release --test raster_modes`.

use swgl::{Capability, ClearMask, Context, MatrixMode, PrimitiveMode};

const W: i32 = 64;
const H: i32 = 200;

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

fn lit(img: &[u8], x: i32, y: i32) -> bool {
    img[((y * W + x) * 4) as usize] > 128
}

/// A vertical line across six 32-row bands: fragment k (from the start) is
/// produced iff bit floor(k / 3) mod 16 of the pattern is set, whichever band draws it.
#[test]
fn stipple_counter_runs_across_bands() {
    let mut c = ctx();
    c.enable(Capability::LineStipple);
    c.line_stipple(3, 0x3c5a);
    let mut p = c.begin(PrimitiveMode::Lines);
    p.color3f(1.0, 1.0, 1.0).vertex2f(20.5, 0.3).vertex2f(20.5, 199.3);
    p.end();
    let img = c.read_rgba8();
    for y in 0..199 {
        let want = (0x3c5a >> ((y / 3) % 16)) & 1 != 0;
        assert_eq!(lit(&img, 20, y), want, "row {y}");
    }
}

/// A strip of two segments continues the counter; GL_LINES restarts it.
#[test]
fn stipple_counter_continues_along_strips_and_restarts_for_lines() {
    for strip in [true, false] {
        let mut c = ctx();
        c.enable(Capability::LineStipple);
        c.line_stipple(1, 0x0f0f);
        let mut p = c.begin(if strip { PrimitiveMode::LineStrip } else { PrimitiveMode::Lines });
        p.color3f(1.0, 1.0, 1.0);
        // 10 columns, then 10 more from x = 10.3 (the strip's second segment).
        p.vertex2f(0.3, 100.5).vertex2f(10.3, 100.5);
        if !strip {
            p.vertex2f(10.3, 100.5);
        }
        p.vertex2f(20.3, 100.5);
        p.end();
        let img = c.read_rgba8();
        for x in 0..20 {
            let k = if strip { x } else { x % 10 };
            let want = (0x0f0f >> (k % 16)) & 1 != 0;
            assert_eq!(lit(&img, x, 100), want, "strip {strip} column {x}");
        }
    }
}

/// size · sqrt(1 / (a + b d + c d²)) with d the eye distance, clamped to
/// [GL_POINT_SIZE_MIN, GL_POINT_SIZE_MAX].
#[test]
fn point_attenuation_formula() {
    for (att, d, min, max, want) in [([0.0, 0.0, 1.0], 4.0, 0.0, 255.0, 8), ([1.0, 2.0, 0.0], 4.0, 0.0, 255.0, 10), ([0.0, 0.0, 1.0], 4.0, 0.0, 6.0, 6), ([0.0, 0.0, 1.0], 8.0, 7.0, 255.0, 7)] {
        let mut c = Context::builder(64, 64).depth_bits(0).build().expect("a context");
        c.matrix_mode(MatrixMode::Projection);
        c.load_identity();
        c.frustum(-0.1, 0.1, -0.1, 0.1, 0.1, 100.0).expect("frustum");
        c.matrix_mode(MatrixMode::Modelview);
        c.load_identity();
        c.clear(ClearMask::COLOR);
        c.point_parameter(swgl::enums::GL_POINT_DISTANCE_ATTENUATION, &att, true);
        c.point_parameter(swgl::enums::GL_POINT_SIZE_MIN, &[min], false);
        c.point_parameter(swgl::enums::GL_POINT_SIZE_MAX, &[max], false);
        c.point_size(if att[1] != 0.0 { 30.0 } else { 32.0 }).expect("size");
        let mut p = c.begin(PrimitiveMode::Points);
        p.color3f(1.0, 1.0, 1.0).vertex3f(0.0013, 0.0017, -d);
        p.end();
        let img = c.read_rgba8();
        let n = img.chunks_exact(4).filter(|p| p[0] > 128).count();
        assert_eq!(n, want * want, "attenuation {att:?} at distance {d}, clamp [{min}, {max}]");
    }
}
