//! Regression tests for defects found in review: inputs at the edges of
//! what the API allows must neither panic nor lose the primitive.

use swgl::enums::*;
use swgl::{Context, PrimitiveMode};

fn ortho(c: &mut Context, w: f64, h: f64) {
    c.matrix_mode(swgl::MatrixMode::Projection);
    c.load_identity();
    c.ortho(0.0, w, 0.0, h, -1.0, 1.0).unwrap();
    c.matrix_mode(swgl::MatrixMode::Modelview);
}

fn lit(c: &mut Context) -> usize {
    c.read_rgba8().chunks(4).filter(|p| p[0] > 0).count()
}

#[test]
fn drawing_after_a_resize_stays_inside_the_new_window() {
    let mut c = Context::new(64, 64);
    c.begin(PrimitiveMode::Triangles).end();
    c.resize(32, 32);
    c.reset_viewport_to_window();
    c.color4f(1.0, 0.0, 0.0, 1.0);
    let mut prim = c.begin(PrimitiveMode::Triangles);
    prim.vertex2f(-1.0, -1.0);
    prim.vertex2f(3.0, -1.0);
    prim.vertex2f(-1.0, 3.0);
    prim.end();
    assert_eq!(lit(&mut c), 32 * 32);
}

#[test]
fn a_huge_point_size_draws_the_largest_point() {
    for size in [3e9f32, 1e20, f32::INFINITY] {
        let mut c = Context::new(64, 64);
        ortho(&mut c, 64.0, 64.0);
        c.point_size(size).unwrap();
        c.color4f(1.0, 0.0, 0.0, 1.0);
        let mut prim = c.begin(PrimitiveMode::Points);
        prim.vertex2f(32.3, 32.3);
        prim.end();
        assert_eq!(lit(&mut c), 64 * 64, "point size {size}");
    }
}

#[test]
fn a_huge_line_width_draws_the_widest_line() {
    for width in [1e20f32, f32::INFINITY] {
        let mut c = Context::new(64, 64);
        ortho(&mut c, 64.0, 64.0);
        c.line_width(width).unwrap();
        c.color4f(1.0, 0.0, 0.0, 1.0);
        let mut prim = c.begin(PrimitiveMode::Lines);
        prim.vertex2f(0.3, 32.3);
        prim.vertex2f(63.6, 32.3);
        prim.end();
        assert!(lit(&mut c) >= 63 * 64, "line width {width}");
    }
}

#[test]
fn black_reads_as_zero_in_signed_types() {
    let mut c = Context::new(4, 4);
    c.clear(swgl::ClearMask::COLOR);
    let mut b = [0x55u8; 4];
    c.read_pixels(0, 0, 1, 1, GL_RGBA, GL_BYTE, &mut b);
    assert_eq!(&b[..3], &[0, 0, 0]);
    let mut s = [0x55u8; 8];
    c.read_pixels(0, 0, 1, 1, GL_RGBA, GL_SHORT, &mut s);
    assert_eq!(&s[..6], &[0; 6]);
    let mut i = [0x55u8; 16];
    c.read_pixels(0, 0, 1, 1, GL_RGBA, GL_INT, &mut i);
    assert_eq!(&i[..12], &[0; 12]);
    assert_eq!(c.get_error(), None);
}

#[test]
fn absurd_pack_modes_are_an_error_not_an_overflow() {
    let mut c = Context::new(4, 4);
    c.pixel_store(GL_PACK_ROW_LENGTH, i32::MAX);
    c.pixel_store(GL_PACK_SKIP_ROWS, i32::MAX);
    assert!(c.read_pixels_layout(1, 1, GL_RGBA, GL_FLOAT).is_none());
    assert_eq!(c.get_error(), Some(swgl::GlError::InvalidValue));
}

#[test]
fn colours_are_clamped_before_interpolation() {
    let mut c = Context::new(64, 8);
    ortho(&mut c, 64.0, 8.0);
    let mut prim = c.begin(PrimitiveMode::Lines);
    prim.color4f(2.0, 0.0, 0.0, 1.0);
    prim.vertex2f(0.0, 4.5);
    prim.color4f(0.0, 0.0, 0.0, 1.0);
    prim.vertex2f(64.0, 4.5);
    prim.end();
    let px = c.read_rgba8();
    let mid = (4 * 64 + 32) * 4;
    assert!((120..=136).contains(&px[mid]), "midpoint red {}", px[mid]);
}
