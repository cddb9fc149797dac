//! The idiomatic Rust API: the builder, the Begin/End guard, typed
//! capabilities and clear masks, `GlResult` values that are also recorded
//! as GL errors, reading into a caller's buffer, string queries, GLU on a
//! context, and `Context: Send`.

use swgl::glu::{self, DrawStyle, Normals, Orientation, Quadric};
use swgl::*;

const fn assert_send<T: Send>() {}
const _: () = assert_send::<Context>();

fn pixel(ctx: &mut Context, x: usize, y: usize) -> [u8; 4] {
    let w = ctx.width() as usize;
    let px = ctx.read_rgba8();
    px[(y * w + x) * 4..][..4].try_into().unwrap()
}

fn triangle(ctx: &mut Context) {
    let mut p = ctx.begin(PrimitiveMode::Triangles);
    p.color3f(1.0, 0.0, 0.0).vertex2f(-1.0, -1.0);
    p.vertex2f(1.0, -1.0);
    p.vertex2f(0.0, 1.0);
}

#[test]
fn a_context_moves_to_another_thread_and_renders_there() {
    let mut ctx = Context::builder(32, 32).threads(2).build().unwrap();
    ctx.clear(ClearMask::COLOR);
    let mut ctx = std::thread::spawn(move || {
        triangle(&mut ctx);
        ctx.flush();
        ctx
    })
    .join()
    .unwrap();
    assert_eq!(pixel(&mut ctx, 16, 8), [255, 0, 0, 255]);
    assert_eq!(ctx.get_error(), None);
}

#[test]
fn the_builder_accepts_what_osmesa_accepts_and_refuses_the_rest() {
    for d in [0, 16, 24, 32] {
        for s in [0, 8] {
            for a in [0, 16] {
                let mut c = Context::builder(8, 4).depth_bits(d).stencil_bits(s).accum_bits(a).build().unwrap();
                let fb = c.framebuffer();
                assert_eq!((fb.depth_bits, fb.stencil_bits, fb.accum_bits), (d, s, a));
                assert_eq!((fb.width, fb.height), (8, 4));
            }
        }
    }
    assert!(Context::builder(0, 0).build().is_ok());
    assert!(Context::builder(MAX_SIZE, 1).build().is_ok());
    assert_eq!(Context::builder(MAX_SIZE + 1, 1).build().unwrap_err(), BuildError::Size { width: MAX_SIZE + 1, height: 1 });
    assert_eq!(Context::builder(1, -1).build().unwrap_err(), BuildError::Size { width: 1, height: -1 });
    assert_eq!(Context::builder(1, 1).depth_bits(8).build().unwrap_err(), BuildError::DepthBits(8));
    assert_eq!(Context::builder(1, 1).stencil_bits(1).build().unwrap_err(), BuildError::StencilBits(1));
    assert_eq!(Context::builder(1, 1).accum_bits(32).build().unwrap_err(), BuildError::AccumBits(32));
    assert_eq!(Context::builder(1, 1).threads(0).build().unwrap_err(), BuildError::Threads(0));
    assert_eq!(Context::builder(1, 1).threads(65).build().unwrap_err(), BuildError::Threads(65));
    assert!(BuildError::DepthBits(8).to_string().contains("0, 16, 24 or 32"));
    // The defaults are Context::new's.
    let mut c = Context::builder(2, 2).build().unwrap();
    let fb = c.framebuffer();
    assert_eq!((fb.depth_bits, fb.stencil_bits, fb.accum_bits), (24, 8, 0));
}

#[test]
fn dropping_the_guard_ends_the_primitive() {
    let mut c = Context::new(16, 16);
    {
        let mut p = c.begin(PrimitiveMode::Points);
        p.vertex2f(0.0, 0.0);
    }
    assert!(!c.in_begin_end());
    assert_eq!(c.get_error(), None);
    assert_eq!(pixel(&mut c, 8, 8), [255, 255, 255, 255]);
    // end() is the same.
    let mut p = c.begin(PrimitiveMode::Lines);
    p.vertex2f(-1.0, -0.9).vertex2f(1.0, -0.9);
    p.end();
    assert!(!c.in_begin_end());
    assert_eq!(c.get_error(), None);
}

#[test]
fn the_guard_records_into_a_display_list() {
    let mut c = Context::new(16, 16);
    c.new_list(1, ListMode::Compile).unwrap();
    let mut p = c.begin(PrimitiveMode::Quads);
    p.color4ub(0, 0, 255, 255);
    for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
        p.vertex2f(x, y);
    }
    p.end();
    c.end_list().unwrap();
    assert_eq!(pixel(&mut c, 8, 8), [0, 0, 0, 0], "GL_COMPILE does not draw");
    c.call_list(1);
    assert_eq!(pixel(&mut c, 8, 8), [0, 0, 255, 255]);
    // A list of attributes and vertices called inside Begin/End.
    c.new_list(2, ListMode::CompileAndExecute).unwrap();
    c.color4f(0.0, 1.0, 0.0, 1.0);
    c.end_list().unwrap();
    let mut p = c.begin(PrimitiveMode::Points);
    p.call_list(2).vertex2f(0.0, 0.0);
    p.end();
    assert_eq!(pixel(&mut c, 8, 8), [0, 255, 0, 255]);
    assert_eq!(c.get_error(), None);
    assert_eq!(c.new_list(0, ListMode::Compile), Err(GlError::InvalidValue));
    assert_eq!(c.get_error(), Some(GlError::InvalidValue));
    c.new_list(3, ListMode::Compile).unwrap();
    assert_eq!(c.new_list(4, ListMode::Compile), Err(GlError::InvalidOperation));
    c.end_list().unwrap();
    assert_eq!(c.get_error(), Some(GlError::InvalidOperation));
    assert_eq!(c.delete_lists(1, -1), Err(GlError::InvalidValue));
    assert_eq!(c.get_error(), Some(GlError::InvalidValue));
}

#[test]
fn rejected_values_are_errs_and_recorded_errors() {
    let mut c = Context::new(8, 8);
    type Call = fn(&mut Context) -> GlResult;
    let cases: [(&str, Call, GlError); 12] = [
        ("viewport", |c| c.viewport(0, 0, -1, 4), GlError::InvalidValue),
        ("scissor", |c| c.scissor(0, 0, 4, -1), GlError::InvalidValue),
        ("point_size", |c| c.point_size(0.0), GlError::InvalidValue),
        ("point_size NaN", |c| c.point_size(f32::NAN), GlError::InvalidValue),
        ("line_width", |c| c.line_width(-1.0), GlError::InvalidValue),
        ("frustum", |c| c.frustum(-1.0, 1.0, -1.0, 1.0, 0.0, 1.0), GlError::InvalidValue),
        ("ortho", |c| c.ortho(-1.0, 1.0, 1.0, 1.0, -1.0, 1.0), GlError::InvalidValue),
        ("pop_matrix", |c| c.pop_matrix(), GlError::StackUnderflow),
        ("pop_attrib", |c| c.pop_attrib(), GlError::StackUnderflow),
        ("pop_client_attrib", |c| c.pop_client_attrib(), GlError::StackUnderflow),
        ("clip_plane", |c| c.clip_plane(enums::GL_CLIP_PLANE0 + 8, &[0.0; 4]), GlError::InvalidEnum),
        ("end_list", |c| c.end_list(), GlError::InvalidOperation),
    ];
    for (name, call, want) in cases {
        assert_eq!(call(&mut c), Err(want), "{name}");
        assert_eq!(c.get_error(), Some(want), "{name}: recorded for glGetError");
        assert_eq!(c.get_error(), None);
    }
    let ok: [Call; 6] = [
        |c| c.viewport(0, 0, 8, 8),
        |c| c.scissor(1, 1, 2, 2),
        |c| c.point_size(2.0),
        |c| c.line_width(3.0),
        |c| c.frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 2.0),
        |c| c.ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0),
    ];
    for call in ok {
        assert_eq!(call(&mut c), Ok(()));
    }
    for _ in 1..32 {
        c.push_matrix().unwrap();
    }
    assert_eq!(c.push_matrix(), Err(GlError::StackOverflow));
    for _ in 0..16 {
        c.push_attrib(AttribMask::ALL).unwrap();
        c.push_client_attrib(ClientAttribMask::PIXEL_STORE | ClientAttribMask::VERTEX_ARRAY).unwrap();
    }
    assert_eq!(c.push_attrib(AttribMask::ENABLE), Err(GlError::StackOverflow));
    assert_eq!(c.push_client_attrib(ClientAttribMask::ALL), Err(GlError::StackOverflow));
    assert_eq!(c.get_error(), Some(GlError::StackOverflow), "the first error stays recorded");
}

#[test]
fn a_primitive_left_open_by_a_list_makes_errs() {
    // Display lists are the one way to be inside Begin/End outside a guard.
    let mut c = Context::new(8, 8);
    c.new_list(1, ListMode::Compile).unwrap();
    std::mem::forget(c.begin(PrimitiveMode::Points));
    c.end_list().unwrap();
    c.call_list(1);
    assert!(c.in_begin_end());
    assert_eq!(c.viewport(0, 0, 1, 1), Err(GlError::InvalidOperation));
    assert_eq!(c.get_string(StringName::Version), "");
    c.begin(PrimitiveMode::Points).end(); // ends the list's primitive, as glBegin; glEnd would
    assert!(!c.in_begin_end());
    assert_eq!(c.get_error(), Some(GlError::InvalidOperation));
}

#[test]
fn capabilities_are_typed() {
    let mut c = Context::new(8, 8);
    assert!(c.is_enabled(Capability::Dither) && !c.is_enabled(Capability::DepthTest));
    c.enable(Capability::DepthTest);
    c.set_capability(Capability::clip_plane(3), true);
    assert!(c.is_enabled(Capability::DepthTest) && c.is_enabled(Capability::ClipPlane3));
    c.push_attrib(AttribMask::ENABLE | AttribMask::LINE).unwrap();
    c.disable(Capability::DepthTest);
    c.line_width(4.0).unwrap();
    assert!(!c.is_enabled(Capability::DepthTest));
    c.pop_attrib().unwrap();
    assert!(c.is_enabled(Capability::DepthTest), "restored by the pop");
    assert_eq!(c.get(enums::GL_LINE_WIDTH).unwrap().as_f64(), [1.0]);
    c.push_attrib(AttribMask::COLOR_BUFFER).unwrap();
    c.disable(Capability::DepthTest);
    c.pop_attrib().unwrap();
    assert!(!c.is_enabled(Capability::DepthTest), "GL_COLOR_BUFFER_BIT does not hold GL_DEPTH_TEST");
    assert_eq!(Capability::from_gl(enums::GL_SCISSOR_TEST), Some(Capability::ScissorTest));
    assert_eq!(Capability::ScissorTest.to_gl(), enums::GL_SCISSOR_TEST);
    c.hint(HintTarget::Fog, HintMode::Nicest);
    assert_eq!(c.get(enums::GL_FOG_HINT).unwrap().as_int().collect::<Vec<_>>(), [enums::GL_NICEST as i32]);
    // The same state as the raw queries see.
    let v = c.get(enums::GL_CLIP_PLANE3).unwrap();
    assert_eq!(v.as_bool().collect::<Vec<_>>(), [true]);
    assert_eq!(c.get_error(), None);
}

#[test]
fn clear_masks_combine_and_clear_what_they_name() {
    let m = ClearMask::COLOR | ClearMask::DEPTH;
    assert!(m.contains(ClearMask::COLOR) && !m.contains(ClearMask::STENCIL));
    assert_eq!(m.bits(), enums::GL_COLOR_BUFFER_BIT | enums::GL_DEPTH_BUFFER_BIT);
    assert_eq!(m & ClearMask::DEPTH, ClearMask::DEPTH);
    assert!(ClearMask::empty().is_empty() && ClearMask::ALL.contains(m | ClearMask::ACCUM | ClearMask::STENCIL));
    let mut c = Context::new(4, 4);
    c.clear_color(1.0, 0.0, 0.0, 1.0);
    c.clear_depth(0.5);
    c.clear(ClearMask::DEPTH);
    assert_eq!(pixel(&mut c, 0, 0), [0, 0, 0, 0], "only depth was cleared");
    let fb = c.framebuffer();
    assert_eq!(fb.depth[0], fb.depth_value(0.5));
    c.clear(ClearMask::ALL);
    assert_eq!(pixel(&mut c, 3, 3), [255, 0, 0, 255]);
    assert_eq!(c.get_error(), None);
}

#[test]
fn finish_into_writes_rows_in_either_order_and_refuses_wrong_lengths() {
    let mut c = Context::new(3, 2);
    c.clear(ClearMask::COLOR);
    let mut p = c.begin(PrimitiveMode::Points);
    p.color3f(0.0, 1.0, 0.0).vertex2f(-0.6, -0.4); // pixel (0, 0): the bottom left
    p.end();
    let mut up = vec![7u8; 3 * 2 * 4];
    c.finish_into(&mut up).unwrap();
    assert_eq!(up, c.read_rgba8());
    assert_eq!(&up[..4], &[0, 255, 0, 255]);
    let mut down = vec![7u8; 3 * 2 * 4];
    c.finish_into_rows(&mut down, RowOrder::TopDown).unwrap();
    assert_eq!(&down[..12], &up[12..]);
    assert_eq!(&down[12..], &up[..12]);
    for len in [0, 23, 25, 1000] {
        let mut b = vec![0u8; len];
        assert_eq!(c.finish_into(&mut b), Err(BufferSizeError { expected: 24, actual: len }));
        assert!(b.iter().all(|&v| v == 0), "nothing written on error");
    }
    let mut empty = Context::new(0, 0);
    assert_eq!(empty.finish_into(&mut []), Ok(()));
    assert_eq!(c.get_error(), None);
}

#[test]
fn strings_have_no_nul() {
    let mut c = Context::new(1, 1);
    assert_eq!(c.get_string(StringName::Vendor), "swgl");
    assert!(c.get_string(StringName::Version).starts_with("1.5 swgl "));
    assert!(!c.get_string(StringName::Renderer).contains('\0'));
    assert!(!c.get_string(StringName::Extensions).contains('\0'));
    assert_eq!(c.get_error(), None);
}

#[test]
fn vertex_arrays_from_rust_slices() {
    let mut c = Context::new(8, 8);
    let xy = [-1.0f32, -1.0, 1.0, -1.0, 1.0, 1.0, -1.0, 1.0];
    let rgba = [255u8, 0, 255, 255].repeat(4);
    let arrays = ClientArrays::new(ArrayView::from_f32(&xy, 2)).with_color(ArrayView::from_u8(&rgba, 4));
    c.draw_arrays(PrimitiveMode::Quads, 0, 4, &arrays).unwrap();
    assert_eq!(pixel(&mut c, 4, 4), [255, 0, 255, 255]);
    // Too short arrays read as zeros, never out of bounds.
    c.draw_arrays(PrimitiveMode::Triangles, 2, 30, &arrays).unwrap();
    assert_eq!(c.draw_arrays(PrimitiveMode::Triangles, -1, 3, &arrays), Err(GlError::InvalidValue));
    assert_eq!(c.get_error(), Some(GlError::InvalidValue));
    let mut p = c.begin(PrimitiveMode::Points);
    p.array_element(1000, &arrays);
    p.end();
    assert_eq!(c.get_error(), None);
}

#[test]
fn glu_draws_on_a_context_with_typed_quadric_settings() {
    let q = Quadric::new().with_draw_style(DrawStyle::Silhouette).with_normals(Normals::Flat).with_orientation(Orientation::Inside).with_texture(true);
    assert_eq!((q.draw_style(), q.normals(), q.orientation(), q.texture()), (DrawStyle::Silhouette, Normals::Flat, Orientation::Inside, true));
    let log = std::rc::Rc::new(std::cell::RefCell::new(Vec::new()));
    let l = log.clone();
    let mut bad = Quadric::new().with_error_callback(move |e| l.borrow_mut().push(e));
    let mut c = Context::new(32, 32);
    bad.sphere(&mut c, -1.0, 8, 8);
    assert_eq!(*log.borrow(), [glu::GLU_INVALID_VALUE]);
    c.matrix_mode(MatrixMode::Projection);
    glu::ortho_2d(&mut c, -2.0, 2.0, -2.0, 2.0);
    c.matrix_mode(MatrixMode::Modelview);
    let mut disk = Quadric::new();
    disk.set_draw_style(DrawStyle::Fill);
    disk.disk(&mut c, 0.0, 1.0, 16, 1);
    assert_eq!(pixel(&mut c, 16, 16), [255, 255, 255, 255]);
    assert_eq!(pixel(&mut c, 1, 1), [0, 0, 0, 0]);
    assert_eq!(c.get_error(), None);
}

/// README.md's Rust example, verbatim between the markers (checked below).
#[test]
fn the_readme_example_runs() {
    // README begin
    use swgl::{Capability, ClearMask, Context, PrimitiveMode, RowOrder};
    let mut ctx = Context::builder(256, 256).depth_bits(24).build().expect("a valid configuration");
    ctx.enable(Capability::DepthTest);
    ctx.clear(ClearMask::COLOR | ClearMask::DEPTH);
    let mut tri = ctx.begin(PrimitiveMode::Triangles); // ends when `tri` is dropped or ended
    tri.color3f(1.0, 0.0, 0.0).vertex2f(-1.0, -1.0);
    tri.color3f(0.0, 1.0, 0.0).vertex2f(1.0, -1.0);
    tri.color3f(0.0, 0.0, 1.0).vertex2f(0.0, 1.0);
    tri.end();
    let mut rgba = vec![0u8; 256 * 256 * 4];
    ctx.finish_into_rows(&mut rgba, RowOrder::TopDown).expect("a buffer of 256 x 256 x 4 bytes");
    // or ctx.read_rgba8(): a new Vec, bottom row first
    // README end
    assert_eq!(&rgba[(128 * 256 + 128) * 4 + 3], &255);
    assert_eq!(ctx.get_error(), None);
}

#[test]
fn the_readme_example_is_the_one_tested() {
    let readme = include_str!("../README.md");
    let block = readme.split("```rust\n").nth(1).and_then(|b| b.split("```").next()).expect("a Rust block in README.md");
    let me = include_str!("rust_api.rs");
    let tested = me.split("// README begin\n").nth(1).and_then(|b| b.split("    // README end").next()).unwrap();
    let tested: String = tested.lines().map(|l| format!("{}\n", l.strip_prefix("    ").unwrap_or(l))).collect();
    assert_eq!(tested, block, "README.md's Rust example differs from the_readme_example_runs");
}
