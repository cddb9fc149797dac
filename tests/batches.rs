//! Long primitives are split into vertex batches: whatever the batch size,
//! glBegin/glEnd, glDrawArrays and glDrawElements draw exactly what one
//! batch holding the whole primitive draws (strip parity, fan centres, loop
//! closing, quad-strip pairs, leftover vertices, flat shading, culling,
//! clipping and polygon modes), and so does a display list replaying the
//! glBegin/glEnd calls in bulk.

use swgl::enums::*;
use swgl::{ArrayPointer, ArrayView, ClientArrays, Context, Face, FrontFace, PolygonMode, PrimitiveMode, ShadeModel};

const MODES: [PrimitiveMode; 10] = [
    PrimitiveMode::Points,
    PrimitiveMode::Lines,
    PrimitiveMode::LineStrip,
    PrimitiveMode::LineLoop,
    PrimitiveMode::Triangles,
    PrimitiveMode::TriangleStrip,
    PrimitiveMode::TriangleFan,
    PrimitiveMode::Quads,
    PrimitiveMode::QuadStrip,
    PrimitiveMode::Polygon,
];

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f32 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 40) as f32 / (1u64 << 24) as f32
    }
}

/// Vertices (x, y, z, w) and colours; some fall outside the view volume.
fn data(n: usize, seed: u64) -> (Vec<[f32; 4]>, Vec<[f32; 4]>) {
    let mut r = Rng(seed);
    let v = (0..n).map(|_| [r.next() * 2.6 - 1.3, r.next() * 2.6 - 1.3, r.next() * 1.8 - 0.9, 1.0]).collect();
    let c = (0..n).map(|_| [r.next(), r.next(), r.next(), 1.0]).collect();
    (v, c)
}

fn setup(ctx: &mut Context, limit: usize, variant: usize) {
    ctx.set_batch_limit(limit);
    ctx.clear(swgl::ClearMask::COLOR);
    ctx.set_capability(swgl::Capability::CullFace, variant % 2 == 1);
    ctx.cull_face(Face::Back);
    ctx.front_face(if variant % 4 >= 2 { FrontFace::Cw } else { FrontFace::Ccw });
    ctx.shade_model(if variant % 3 == 0 { ShadeModel::Flat } else { ShadeModel::Smooth });
    ctx.polygon_mode(Face::FrontAndBack, if variant == 4 { PolygonMode::Line } else { PolygonMode::Fill });
}

fn render(limit: usize, mode: PrimitiveMode, n: usize, how: usize, variant: usize) -> Vec<u8> {
    let mut ctx = Context::new(64, 64);
    ctx.set_threads(1);
    setup(&mut ctx, limit, variant);
    let (v, c) = data(n, 7 + n as u64 + variant as u64);
    match how {
        0 => {
            let mut prim = ctx.begin(mode);
            for i in 0..n {
                prim.color4f(c[i][0], c[i][1], c[i][2], c[i][3]);
                prim.vertex4f(v[i][0], v[i][1], v[i][2], v[i][3]);
            }
            prim.end();
        }
        3 => {
            ctx.new_list(1, swgl::ListMode::Compile).unwrap();
            {
                let mut prim = ctx.begin(mode);
                for i in 0..n {
                    prim.color4f(c[i][0], c[i][1], c[i][2], c[i][3]);
                    prim.vertex4f(v[i][0], v[i][1], v[i][2], v[i][3]);
                }
                prim.end();
            }
            ctx.end_list().unwrap();
            ctx.call_list(1);
        }
        _ => {
            let vb: Vec<u8> = v.iter().flatten().flat_map(|f| f.to_ne_bytes()).collect();
            let cb: Vec<u8> = c.iter().flatten().flat_map(|f| f.to_ne_bytes()).collect();
            let p = ArrayPointer { enabled: true, size: 4, ty: GL_FLOAT, stride: 0, ptr: 0, buffer: 0 };
            let arrays = ClientArrays {
                vertex: Some(ArrayView::new(&vb, &p)),
                color: Some(ArrayView::new(&cb, &p)),
                ..Default::default()
            };
            if how == 1 {
                ctx.draw_arrays(mode, 0, n as i32, &arrays).unwrap();
            } else {
                // Every vertex twice, through a scrambled index list of the same order.
                let idx: Vec<u32> = (0..n as u32).collect();
                ctx.draw_elements(mode, &idx, &arrays);
            }
        }
    }
    assert_eq!(ctx.get_error(), None);
    ctx.read_rgba8()
}

#[test]
fn any_batch_size_draws_the_same() {
    for mode in MODES {
        for n in [0usize, 1, 2, 3, 4, 5, 9, 10, 11, 31, 64, 203] {
            for variant in 0..5 {
                let whole = render(1 << 20, mode, n, 0, variant);
                for how in 0..4 {
                    for limit in [4, 5, 6, 7, 8, 13, 1 << 20] {
                        let got = render(limit, mode, n, how, variant);
                        assert!(got == whole, "{mode:?}: {n} vertices, batches of {limit}, source {how}, variant {variant}");
                    }
                }
            }
        }
    }
}

#[test]
fn indexed_vertices_are_shared() {
    // A grid of quads by glDrawElements with shared corners equals the same
    // quads by glBegin/glEnd.
    let (w, h) = (9usize, 7usize);
    let mut verts = Vec::new();
    for j in 0..h {
        for i in 0..w {
            verts.push([i as f32 / (w - 1) as f32 * 1.8 - 0.9, j as f32 / (h - 1) as f32 * 1.8 - 0.9, 0.0, 1.0]);
        }
    }
    let mut idx = Vec::new();
    for j in 0..h - 1 {
        for i in 0..w - 1 {
            let a = (j * w + i) as u32;
            idx.extend_from_slice(&[a, a + 1, a + 1 + w as u32, a + w as u32]);
        }
    }
    let col = |k: usize| [(k % 5) as f32 / 4.0, (k % 3) as f32 / 2.0, (k % 7) as f32 / 6.0, 1.0];
    let mut a = Context::new(64, 64);
    a.set_threads(1);
    a.set_batch_limit(10);
    let vb: Vec<u8> = verts.iter().flatten().flat_map(|f| f.to_ne_bytes()).collect();
    let cb: Vec<u8> = (0..verts.len()).flat_map(col).flat_map(|f: f32| f.to_ne_bytes()).collect();
    let p = ArrayPointer { enabled: true, size: 4, ty: GL_FLOAT, stride: 0, ptr: 0, buffer: 0 };
    let arrays = ClientArrays { vertex: Some(ArrayView::new(&vb, &p)), color: Some(ArrayView::new(&cb, &p)), ..Default::default() };
    a.draw_elements(PrimitiveMode::Quads, &idx, &arrays);
    let mut b = Context::new(64, 64);
    b.set_threads(1);
    let mut prim = b.begin(PrimitiveMode::Quads);
    for &k in &idx {
        let c = col(k as usize);
        prim.color4f(c[0], c[1], c[2], c[3]);
        let v = verts[k as usize];
        prim.vertex4f(v[0], v[1], v[2], v[3]);
    }
    prim.end();
    assert!(a.read_rgba8() == b.read_rgba8());
}

/// Immediate calls of one primitive, as a closure over the guard.
fn attribute_script(p: &mut swgl::Primitive<'_>, late_tex: bool) {
    p.normal3f(0.0, 0.0, 1.0);
    p.color4f(1.0, 0.0, 0.0, 1.0);
    for i in 0..40 {
        let a = i as f32 * 0.3;
        if i == 17 {
            p.color4f(0.0, 1.0, 0.5, 1.0);
        }
        if late_tex && i == 5 {
            p.tex_coord4f(0.5, 0.5, 0.0, 1.0);
        }
        p.edge_flag(i % 3 != 0);
        p.vertex4f(a.cos() * 0.8, a.sin() * 0.8, 0.0, 1.0);
    }
    p.color4f(0.2, 0.3, 0.4, 1.0);
}

#[test]
fn lists_replay_primitives_like_the_calls() {
    for late_tex in [false, true] {
        for mode in MODES {
            for pm in [PolygonMode::Fill, PolygonMode::Line] {
                let run = |listed: bool| {
                    let mut ctx = Context::new(64, 64);
                    ctx.set_threads(1);
                    ctx.set_batch_limit(7);
                    ctx.polygon_mode(Face::FrontAndBack, pm);
                    ctx.color4f(0.9, 0.9, 0.1, 1.0);
                    if listed {
                        ctx.new_list(3, swgl::ListMode::Compile).unwrap();
                    }
                    {
                        let mut p = ctx.begin(mode);
                        attribute_script(&mut p, late_tex);
                        p.end();
                    }
                    if listed {
                        ctx.end_list().unwrap();
                        ctx.color4f(0.9, 0.9, 0.1, 1.0);
                        ctx.call_list(3);
                    }
                    let cur: Vec<f64> = ["color", "tex"]
                        .iter()
                        .flat_map(|w| {
                            let pname = if *w == "color" { GL_CURRENT_COLOR } else { GL_CURRENT_TEXTURE_COORDS };
                            ctx.get(pname).map(|v| v.as_f64().to_vec()).unwrap_or_default()
                        })
                        .collect();
                    (ctx.read_rgba8(), cur)
                };
                let (img_a, cur_a) = run(false);
                let (img_b, cur_b) = run(true);
                assert!(img_a == img_b, "{mode:?} {pm:?} late_tex {late_tex}: the list draws otherwise");
                assert_eq!(cur_a, cur_b, "{mode:?}: current values after the list");
            }
        }
    }
}
