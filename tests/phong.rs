//! Per-fragment (Phong) shading, GL_WIN_phong_shading: no Mesa reference
//! exists, so it is checked against what it must agree with.
//!
//! * On a finely tessellated sphere, Gouraud shading (the lighting equation
//!   per vertex, interpolated) and Phong shading (the same equation per
//!   fragment) must give nearly the same image.
//! * On a coarse sphere whose highlight falls between vertices, Phong
//!   shading must resolve the highlight (as bright as on the fine sphere)
//!   where Gouraud shading misses it.
//! * Two-sided lighting, colour material, a spot light and separate
//!   specular go through the per-fragment path too (agreement with Gouraud
//!   on the fine mesh).

use swgl::enums::*;
use swgl::{Capability, ClearMask, Context, MatrixMode, PrimitiveMode, ShadeModel};

const W: i32 = 96;

/// A lat-long unit sphere of `slices` x `stacks` quads as triangle strips
/// with per-vertex normals, at the origin.
fn sphere(ctx: &mut Context, slices: usize, stacks: usize) {
    use std::f32::consts::PI;
    for i in 0..stacks {
        let mut p = ctx.begin(PrimitiveMode::TriangleStrip);
        for j in 0..=slices {
            for k in [i + 1, i] {
                let phi = PI * k as f32 / stacks as f32 - PI / 2.0;
                let th = 2.0 * PI * j as f32 / slices as f32;
                let (x, y, z) = (phi.cos() * th.cos(), phi.sin(), phi.cos() * th.sin());
                p.normal3f(x, y, z);
                p.vertex3f(x, y, z);
            }
        }
        p.end();
    }
}

/// Renders a lit sphere; `setup` sets the extra state. Returns RGBA rows.
fn render(shade: ShadeModel, slices: usize, stacks: usize, setup: impl Fn(&mut Context)) -> Vec<u8> {
    let mut ctx = Context::new(W, W);
    ctx.clear_color(0.0, 0.0, 0.0, 1.0);
    ctx.clear(ClearMask::COLOR | ClearMask::DEPTH);
    ctx.enable(Capability::DepthTest);
    ctx.matrix_mode(MatrixMode::Projection);
    ctx.load_identity();
    ctx.frustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0).unwrap();
    ctx.matrix_mode(MatrixMode::Modelview);
    ctx.load_identity();
    ctx.enable(Capability::Lighting);
    ctx.enable(Capability::Light0);
    ctx.light_fv(GL_LIGHT0, GL_POSITION, &[2.0, 2.5, 4.0, 1.0]);
    ctx.material_fv(GL_FRONT, GL_DIFFUSE, &[0.7, 0.1, 0.1, 1.0]);
    ctx.material_fv(GL_FRONT, GL_SPECULAR, &[1.0, 1.0, 1.0, 1.0]);
    ctx.material_fv(GL_FRONT, GL_SHININESS, &[60.0]);
    ctx.translate(0.0, 0.0, -3.2);
    setup(&mut ctx);
    ctx.shade_model(shade);
    sphere(&mut ctx, slices, stacks);
    assert_eq!(ctx.get_error(), None);
    ctx.read_rgba8()
}

/// Mean and largest channel difference of two images.
fn diff(a: &[u8], b: &[u8]) -> (f64, u8) {
    let mut sum = 0u64;
    let mut max = 0u8;
    for (x, y) in a.iter().zip(b) {
        let d = x.abs_diff(*y);
        sum += d as u64;
        max = max.max(d);
    }
    (sum as f64 / a.len() as f64, max)
}

/// The brightest green channel (the highlight: the material's diffuse green is small).
fn peak_green(img: &[u8]) -> u32 {
    img.chunks(4).map(|p| p[1] as u32).max().unwrap_or(0)
}

#[test]
fn phong_is_listed_and_accepted() {
    let mut ctx = Context::new(4, 4);
    assert!(ctx.get_string(swgl::StringName::Extensions).split(' ').any(|e| e == "GL_WIN_phong_shading"));
    ctx.shade_model(ShadeModel::Phong);
    assert_eq!(ctx.get(GL_SHADE_MODEL).map(|v| v.as_int().next()), Some(Some(GL_PHONG_WIN as i32)));
    assert_eq!(ctx.get_error(), None);
}

#[test]
fn phong_agrees_with_gouraud_on_a_fine_sphere() {
    let g = render(ShadeModel::Smooth, 160, 80, |_| {});
    let p = render(ShadeModel::Phong, 160, 80, |_| {});
    let (mean, max) = diff(&g, &p);
    assert!(mean < 0.5 && max <= 24, "fine sphere: Gouraud and Phong differ by {mean:.3} on average, {max} at most");
    assert!(peak_green(&p) > 200, "the highlight is there");
}

#[test]
fn phong_resolves_a_highlight_gouraud_misses() {
    let fine = peak_green(&render(ShadeModel::Phong, 160, 80, |_| {}));
    let coarse_phong = peak_green(&render(ShadeModel::Phong, 7, 5, |_| {}));
    let coarse_gouraud = peak_green(&render(ShadeModel::Smooth, 7, 5, |_| {}));
    assert!(coarse_phong + 8 >= fine, "Phong on the coarse sphere reaches the highlight: {coarse_phong} vs {fine}");
    assert!(coarse_gouraud + 60 < coarse_phong, "Gouraud on the coarse sphere misses it: {coarse_gouraud} vs {coarse_phong}");
}

#[test]
fn phong_with_spot_two_sided_colour_material_and_separate_specular() {
    let extra = |ctx: &mut Context| {
        ctx.light_fv(GL_LIGHT0, GL_SPOT_DIRECTION, &[-2.0, -2.5, -7.2]);
        ctx.light_fv(GL_LIGHT0, GL_SPOT_CUTOFF, &[25.0]);
        ctx.light_fv(GL_LIGHT0, GL_SPOT_EXPONENT, &[4.0]);
        ctx.light_fv(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, &[0.02]);
        ctx.enable(Capability::Light1);
        ctx.light_fv(GL_LIGHT1, GL_POSITION, &[-1.0, 0.0, 0.5, 0.0]);
        ctx.light_fv(GL_LIGHT1, GL_DIFFUSE, &[0.2, 0.3, 0.8, 1.0]);
        ctx.light_model_fv(GL_LIGHT_MODEL_TWO_SIDE, &[1.0]);
        ctx.light_model_fv(GL_LIGHT_MODEL_LOCAL_VIEWER, &[1.0]);
        ctx.light_model_fv(GL_LIGHT_MODEL_COLOR_CONTROL, &[GL_SEPARATE_SPECULAR_COLOR as f32]);
        ctx.color_material(swgl::Face::Front, swgl::ColorMaterialMode::Diffuse);
        ctx.enable(Capability::ColorMaterial);
        ctx.color3f(0.2, 0.6, 0.3);
    };
    let g = render(ShadeModel::Smooth, 160, 80, extra);
    let p = render(ShadeModel::Phong, 160, 80, extra);
    let (mean, max) = diff(&g, &p);
    assert!(mean < 0.5 && max <= 32, "Gouraud and Phong differ by {mean:.3} on average, {max} at most");
    assert!(p.chunks(4).filter(|px| px[1] > 30 && px[1] > px[0]).count() > 100, "colour material's green shows");
}

/// The reflection-vector form (GL_SWGL_specular_vector) is a different,
/// smaller highlight for the same shininess: r·v = cos 2θ where n·h = cos θ.
#[test]
fn reflection_vector_gives_a_tighter_highlight() {
    let bright = |img: &[u8]| img.chunks(4).filter(|p| p[1] > 128).count();
    let half = render(ShadeModel::Phong, 64, 32, |_| {});
    let refl = render(ShadeModel::Phong, 64, 32, |c| c.light_model_fv(GL_LIGHT_MODEL_SPECULAR_VECTOR_SWGL, &[GL_REFLECTION_VECTOR_SWGL as f32]));
    assert!(bright(&refl) * 2 < bright(&half), "{} vs {} bright pixels", bright(&refl), bright(&half));
    assert!(peak_green(&refl) > 200);
}
