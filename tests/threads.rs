//! Deferred, banded and threaded rasterization must give exactly the image
//! of rasterizing on one thread: many batches (more than one hand-off to the
//! raster thread), state changes, clears and read-backs between them.

use swgl::*;

/// A deterministic scene of `n` triangles with state changes every so often.
fn scene(c: &mut Context, n: usize, seed: u32) -> Vec<Vec<u8>> {
    let mut x = seed;
    let mut rnd = move || {
        x ^= x << 13;
        x ^= x >> 17;
        x ^= x << 5;
        (x % 10_000) as f32 / 10_000.0
    };
    let mut snapshots = Vec::new();
    c.set_capability(swgl::Capability::DepthTest, true);
    c.clear(swgl::ClearMask::COLOR | swgl::ClearMask::DEPTH);
    for i in 0..n {
        if i % 997 == 0 {
            c.depth_func(if i % 2 == 0 { CompareFunc::Less } else { CompareFunc::Gequal });
            c.shade_model(if i % 3 == 0 { ShadeModel::Flat } else { ShadeModel::Smooth });
            c.color_mask(true, i % 5 != 0, true, true);
        }
        if i % 4001 == 4000 {
            c.set_capability(swgl::Capability::ScissorTest, true);
            c.scissor(10, 20, 60, 50).unwrap();
            c.clear_color(0.1, 0.2, 0.3, 1.0);
            c.clear(swgl::ClearMask::COLOR);
            c.set_capability(swgl::Capability::ScissorTest, false);
        }
        if i % 6007 == 6006 {
            snapshots.push(c.read_rgba8());
        }
        let mode = if i % 7 == 0 { PrimitiveMode::LineLoop } else { PrimitiveMode::Triangles };
        let mut prim = c.begin(mode);
        for _ in 0..3 {
            prim.color4f(rnd(), rnd(), rnd(), 1.0);
            prim.vertex3f(rnd() * 2.2 - 1.1, rnd() * 2.2 - 1.1, rnd() * 2.0 - 1.0);
        }
        prim.end();
    }
    snapshots.push(c.read_rgba8());
    snapshots
}

#[test]
fn threaded_rendering_equals_single_threaded() {
    for (w, h) in [(97, 83), (256, 200)] {
        let mut one = Context::new(w, h);
        one.set_threads(1);
        let mut two = Context::new(w, h);
        two.set_threads(2);
        let a = scene(&mut one, 30_000, 7);
        let b = scene(&mut two, 30_000, 7);
        assert_eq!(a.len(), b.len());
        for (k, (x, y)) in a.iter().zip(&b).enumerate() {
            let diff = x.iter().zip(y).filter(|(p, q)| p != q).count();
            assert_eq!(diff, 0, "{w}x{h}: snapshot {k} differs in {diff} bytes");
        }
    }
}

#[test]
fn resizing_while_a_batch_is_in_flight_keeps_the_planes_consistent() {
    let mut c = Context::new(64, 64);
    c.set_threads(2);
    for round in 0..3 {
        for _ in 0..5000 {
            let mut prim = c.begin(PrimitiveMode::Triangles);
            prim.vertex2f(-1.0, -1.0);
            prim.vertex2f(1.0, -1.0);
            prim.vertex2f(0.0, 1.0);
            prim.end();
        }
        let s = 32 + round * 16;
        c.resize(s, s);
        c.reset_viewport_to_window();
        c.clear(swgl::ClearMask::COLOR);
        let px = c.read_rgba8();
        assert_eq!(px.len(), (s * s * 4) as usize);
    }
}
