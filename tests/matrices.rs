//! Matrix commands (OpenGL 1.5 §2.11.2) checked against matrices computed
//! independently with glam: load and multiply (float, double, transposed),
//! translate, rotate, scale, frustum, ortho, the three stacks and their
//! depths, and the matrix queries of glGet.
//!
//! Run with `cargo test --release --test matrices`.

#[path = "support/osmesa.rs"]
mod osmesa_shim;
use glam::{DMat4, DVec3, DVec4};
use swgl::enums::*;
use swgl::{Context, GlError, MatrixMode};

const MODES: [MatrixMode; 3] = [MatrixMode::Modelview, MatrixMode::Projection, MatrixMode::Texture];

fn top(c: &Context, mode: MatrixMode) -> DMat4 {
    DMat4::from_cols_array(&c.matrix(mode).map(|v| v as f64))
}

/// Element-wise comparison within 1e-5, relative to the matrix's largest entry when that exceeds 1.
#[track_caller]
fn assert_close(what: &str, got: DMat4, want: DMat4) {
    let g = got.to_cols_array();
    let w = want.to_cols_array();
    let scale = w.iter().fold(1.0f64, |m, v| m.max(v.abs()));
    for i in 0..16 {
        assert!(
            (g[i] - w[i]).abs() <= 1e-5 * scale && g[i].is_finite(),
            "{what}: element {i} (column {}, row {}) is {} but should be {}\n got  {g:?}\n want {w:?}",
            i / 4,
            i % 4,
            g[i],
            w[i]
        );
    }
}

/// A few fixed, unrelated, well-conditioned matrices (column-major).
fn samples() -> Vec<DMat4> {
    vec![
        DMat4::from_cols_array(&[1.5, 0.25, -0.5, 0.0, -0.75, 2.0, 0.125, 0.0, 0.3, -0.2, 0.9, 0.0, 4.0, -3.0, 2.5, 1.0]),
        DMat4::from_cols_array(&[0.2, 1.1, -2.3, 0.4, 3.3, -0.7, 0.05, -1.2, -0.6, 0.8, 1.9, 0.3, 0.0, 5.5, -7.25, 2.0]),
        DMat4::from_cols_array(&[9.0, -1.0, 0.5, 0.1, 0.0, 0.333, -4.0, 0.0, 2.0, 2.0, 2.0, -1.0, -8.0, 0.75, 0.0, 1.5]),
    ]
}

fn f32_array(m: DMat4) -> [f32; 16] {
    m.to_cols_array().map(|v| v as f32)
}

/// The matrix as stored in single precision (what every load ends up as).
fn as_stored(m: DMat4) -> DMat4 {
    DMat4::from_cols_array(&f32_array(m).map(|v| v as f64))
}

#[test]
fn load_identity_and_load_matrix_on_every_stack() {
    let mut c = Context::new(8, 8);
    for mode in MODES {
        c.matrix_mode(mode);
        assert_close("initial", top(&c, mode), DMat4::IDENTITY);
        for m in samples() {
            c.load_matrix(&f32_array(m));
            assert_close("glLoadMatrixf", top(&c, mode), as_stored(m));
            c.load_identity();
            assert_close("glLoadIdentity", top(&c, mode), DMat4::IDENTITY);
            c.load_matrixd(&m.to_cols_array());
            assert_close("glLoadMatrixd", top(&c, mode), m);
            // Transposed loads take row-major arrays.
            c.load_transpose_matrix(&f32_array(m.transpose()));
            assert_close("glLoadTransposeMatrixf", top(&c, mode), as_stored(m));
            c.load_transpose_matrixd(&m.transpose().to_cols_array());
            assert_close("glLoadTransposeMatrixd", top(&c, mode), m);
        }
        c.load_identity();
    }
    // Each command acted on its own stack only.
    for mode in MODES {
        assert_close("stacks are independent", top(&c, mode), DMat4::IDENTITY);
    }
    assert_eq!(c.get_error(), None);
}

#[test]
fn mult_matrix_post_multiplies_in_every_variant() {
    let mut c = Context::new(8, 8);
    let s = samples();
    for mode in MODES {
        c.matrix_mode(mode);
        for (i, a) in s.iter().enumerate() {
            let b = s[(i + 1) % s.len()];
            let want = as_stored(*a) * as_stored(b);
            c.load_matrix(&f32_array(*a));
            c.mult_matrix(&f32_array(b));
            assert_close("glMultMatrixf", top(&c, mode), want);
            c.load_matrix(&f32_array(*a));
            c.mult_matrixd(&b.to_cols_array());
            assert_close("glMultMatrixd", top(&c, mode), as_stored(*a) * b);
            c.load_matrix(&f32_array(*a));
            c.mult_transpose_matrix(&f32_array(b.transpose()));
            assert_close("glMultTransposeMatrixf", top(&c, mode), want);
            c.load_matrix(&f32_array(*a));
            c.mult_transpose_matrixd(&b.transpose().to_cols_array());
            assert_close("glMultTransposeMatrixd", top(&c, mode), as_stored(*a) * b);
            // Three in a row: ((a b) a) b.
            c.load_matrix(&f32_array(*a));
            c.mult_matrix(&f32_array(b));
            c.mult_matrix(&f32_array(*a));
            c.mult_matrix(&f32_array(b));
            assert_close("three products", top(&c, mode), want * want);
        }
    }
    assert_eq!(c.get_error(), None);
}

#[test]
fn translate_scale_rotate_match_glam() {
    let mut c = Context::new(8, 8);
    let base = samples()[0];
    for mode in MODES {
        c.matrix_mode(mode);
        for t in [DVec3::new(1.0, 2.0, 3.0), DVec3::new(-0.5, 0.0, 1e3), DVec3::ZERO] {
            c.load_matrix(&f32_array(base));
            c.translate(t.x, t.y, t.z);
            assert_close("glTranslate", top(&c, mode), as_stored(base) * DMat4::from_translation(t));
        }
        for s in [DVec3::new(2.0, 3.0, 4.0), DVec3::new(-1.0, 0.5, 1.0), DVec3::new(0.0, 1.0, 0.0)] {
            c.load_matrix(&f32_array(base));
            c.scale(s.x, s.y, s.z);
            assert_close("glScale", top(&c, mode), as_stored(base) * DMat4::from_scale(s));
        }
        let rotations = [
            (90.0, DVec3::X),
            (90.0, DVec3::Y),
            (90.0, DVec3::Z),
            (-30.0, DVec3::new(1.0, 2.0, 3.0)), // non-unit axis
            (45.0, DVec3::new(0.0, 0.0, 5.0)),  // non-unit, along z
            (123.4, DVec3::new(-0.3, 0.1, -2.0)),
            (0.0, DVec3::new(1.0, 1.0, 0.0)),
            (360.0, DVec3::new(0.0, 1.0, 1.0)),
            (1e-3, DVec3::new(0.0, 0.0, 1e-3)), // tiny axis, tiny angle
        ];
        for (angle, axis) in rotations {
            c.load_matrix(&f32_array(base));
            c.rotate(angle, axis.x, axis.y, axis.z);
            let r = DMat4::from_axis_angle(axis.normalize(), (angle as f64).to_radians());
            assert_close(&format!("glRotate({angle}, {axis})"), top(&c, mode), as_stored(base) * r);
        }
    }
    assert_eq!(c.get_error(), None);
}

#[test]
fn rotate_is_counter_clockwise_looking_down_the_axis() {
    // §2.11.2: rotation by θ about (x, y, z) is counter-clockwise when the axis points at the viewer.
    let mut c = Context::new(8, 8);
    c.rotate(90.0, 0.0, 0.0, 1.0);
    let p = top(&c, MatrixMode::Modelview) * DVec4::new(1.0, 0.0, 0.0, 1.0);
    assert!((p - DVec4::new(0.0, 1.0, 0.0, 1.0)).length() < 1e-6, "x axis went to {p}");
    c.load_identity();
    c.rotate(90.0, 1.0, 0.0, 0.0);
    let p = top(&c, MatrixMode::Modelview) * DVec4::new(0.0, 1.0, 0.0, 1.0);
    assert!((p - DVec4::new(0.0, 0.0, 1.0, 1.0)).length() < 1e-6, "y axis went to {p}");
}

#[test]
fn rotate_about_a_zero_axis_changes_nothing() {
    // The spec leaves it undefined; Mesa leaves the matrix unchanged.
    let mut c = Context::new(8, 8);
    let base = samples()[1];
    for mode in MODES {
        c.matrix_mode(mode);
        c.load_matrix(&f32_array(base));
        c.rotate(30.0, 0.0, 0.0, 0.0);
        assert_close("zero axis", top(&c, mode), as_stored(base));
    }
    assert_eq!(c.get_error(), None);
}

#[test]
fn ortho_matches_glam() {
    let mut c = Context::new(8, 8);
    let base = samples()[2];
    let cases = [
        (-1.0, 1.0, -1.0, 1.0, -1.0, 1.0),
        (0.0, 640.0, 0.0, 480.0, -1.0, 1.0),
        (-3.5, 7.25, 2.0, -4.0, 0.5, 100.0), // bottom > top is allowed
        (10.0, -10.0, -5.0, 5.0, 20.0, -20.0), // right < left, far < near
    ];
    for mode in MODES {
        c.matrix_mode(mode);
        for (l, r, b, t, n, f) in cases {
            c.load_identity();
            c.ortho(l, r, b, t, n, f).unwrap();
            assert_close("glOrtho", top(&c, mode), DMat4::orthographic_rh_gl(l, r, b, t, n, f));
            c.load_matrix(&f32_array(base));
            c.ortho(l, r, b, t, n, f).unwrap();
            assert_close("glOrtho after a load", top(&c, mode), as_stored(base) * DMat4::orthographic_rh_gl(l, r, b, t, n, f));
        }
    }
    assert_eq!(c.get_error(), None);
}

#[test]
fn symmetric_frustum_matches_glam_perspective() {
    let mut c = Context::new(8, 8);
    c.matrix_mode(MatrixMode::Projection);
    for (fovy, aspect, n, f) in [(60.0f64, 1.0f64, 1.0f64, 100.0f64), (45.0, 4.0 / 3.0, 0.1, 1000.0), (90.0, 0.5, 2.0, 3.0)] {
        let h = n * (fovy.to_radians() * 0.5).tan();
        let w = h * aspect;
        c.load_identity();
        c.frustum(-w, w, -h, h, n, f).unwrap();
        assert_close("glFrustum (symmetric)", top(&c, MatrixMode::Projection), DMat4::perspective_rh_gl(fovy.to_radians(), aspect, n, f));
    }
    assert_eq!(c.get_error(), None);
}

#[test]
fn asymmetric_frustum_maps_its_corners_onto_the_ndc_cube() {
    // The defining property: the near rectangle maps to z = -1, the far one
    // (scaled by f/n) to z = +1, left/right/bottom/top to x, y = ±1, and w = -z_eye.
    let mut c = Context::new(8, 8);
    c.matrix_mode(MatrixMode::Projection);
    for (l, r, b, t, n, f) in [(-0.3, 0.7, -0.2, 0.5, 0.5, 50.0), (1.0, 3.0, -2.0, -1.0, 1.0, 2.0), (-2.0, 0.5, 0.25, 1.5, 3.0, 30.0)] {
        c.load_identity();
        c.frustum(l, r, b, t, n, f).unwrap();
        let m = top(&c, MatrixMode::Projection);
        for (x, nx) in [(l, -1.0), (r, 1.0)] {
            for (y, ny) in [(b, -1.0), (t, 1.0)] {
                for (d, nz) in [(n, -1.0), (f, 1.0)] {
                    let s = d / n;
                    let clip = m * DVec4::new(x * s, y * s, -d, 1.0);
                    assert!((clip.w - d).abs() < 1e-5 * d, "w = {} for depth {d}", clip.w);
                    let ndc = clip.truncate() / clip.w;
                    let want = DVec3::new(nx, ny, nz);
                    assert!((ndc - want).length() < 1e-4, "frustum {:?}: corner ({x}, {y}, {}) went to {ndc}, want {want}", (l, r, b, t, n, f), -d);
                }
            }
        }
        // Post-multiplied onto what was there.
        let base = samples()[0];
        c.load_matrix(&f32_array(base));
        c.frustum(l, r, b, t, n, f).unwrap();
        assert_close("glFrustum after a load", top(&c, MatrixMode::Projection), as_stored(base) * m);
    }
    assert_eq!(c.get_error(), None);
}

#[test]
fn composed_transforms_apply_the_last_command_first() {
    let mut c = Context::new(8, 8);
    c.translate(10.0, 0.0, 0.0);
    c.rotate(90.0, 0.0, 0.0, 1.0);
    c.scale(2.0, 1.0, 1.0);
    let p = top(&c, MatrixMode::Modelview) * DVec4::new(1.0, 0.0, 0.0, 1.0);
    // scale: (2,0,0); rotate: (0,2,0); translate: (10,2,0).
    assert!((p - DVec4::new(10.0, 2.0, 0.0, 1.0)).length() < 1e-5, "got {p}");
    let want = DMat4::from_translation(DVec3::new(10.0, 0.0, 0.0))
        * DMat4::from_rotation_z(std::f64::consts::FRAC_PI_2)
        * DMat4::from_scale(DVec3::new(2.0, 1.0, 1.0));
    assert_close("T R S", top(&c, MatrixMode::Modelview), want);
}

fn int(c: &mut Context, pname: u32) -> i32 {
    let v = c.get(pname).unwrap_or_else(|| panic!("glGet(0x{pname:04x}) unknown"));
    let first = v.as_int().next().expect("a value");
    first
}

fn stack_enums(mode: MatrixMode) -> (u32, u32) {
    match mode {
        MatrixMode::Modelview => (GL_MODELVIEW_STACK_DEPTH, GL_MAX_MODELVIEW_STACK_DEPTH),
        MatrixMode::Projection => (GL_PROJECTION_STACK_DEPTH, GL_MAX_PROJECTION_STACK_DEPTH),
        MatrixMode::Texture => (GL_TEXTURE_STACK_DEPTH, GL_MAX_TEXTURE_STACK_DEPTH),
    }
}

#[test]
fn stack_depth_limits_meet_the_minimums() {
    // Table 6.62: modelview at least 32, projection and texture at least 2.
    let mut c = Context::new(8, 8);
    assert!(int(&mut c, GL_MAX_MODELVIEW_STACK_DEPTH) >= 32);
    assert!(int(&mut c, GL_MAX_PROJECTION_STACK_DEPTH) >= 2);
    assert!(int(&mut c, GL_MAX_TEXTURE_STACK_DEPTH) >= 2);
    for mode in MODES {
        assert_eq!(int(&mut c, stack_enums(mode).0), 1, "initial depth of {mode:?}");
    }
}

#[test]
fn push_and_pop_on_each_stack_to_its_limits() {
    let mut c = Context::new(8, 8);
    for mode in MODES {
        let (depth_enum, max_enum) = stack_enums(mode);
        let max = int(&mut c, max_enum);
        c.matrix_mode(mode);
        // Fill the stack: level k holds translate(k, 2k, 3k).
        c.load_identity();
        for k in 1..max {
            c.push_matrix().unwrap();
            assert_eq!(c.get_error(), None, "{mode:?}: push {k} of {max}");
            assert_close("push copies the top", top(&c, mode), DMat4::from_translation(DVec3::new(k as f64 - 1.0, 2.0 * (k as f64 - 1.0), 3.0 * (k as f64 - 1.0))));
            c.load_identity();
            c.translate(k as f64, 2.0 * k as f64, 3.0 * k as f64);
            assert_eq!(int(&mut c, depth_enum), k + 1);
        }
        // One more overflows and changes nothing.
        let before = top(&c, mode);
        assert_eq!(c.push_matrix(), Err(GlError::StackOverflow));
        assert_eq!(c.get_error(), Some(GlError::StackOverflow), "{mode:?}: push beyond {max}");
        assert_eq!(int(&mut c, depth_enum), max);
        assert_close("overflowing push leaves the top", top(&c, mode), before);
        // The other stacks were not touched.
        for other in MODES.iter().filter(|&&m| m != mode) {
            assert_eq!(int(&mut c, stack_enums(*other).0), 1, "{other:?} while filling {mode:?}");
        }
        // Pop back down, checking each level.
        for k in (0..max - 1).rev() {
            c.pop_matrix().unwrap();
            assert_eq!(c.get_error(), None);
            assert_close("pop restores", top(&c, mode), DMat4::from_translation(DVec3::new(k as f64, 2.0 * k as f64, 3.0 * k as f64)));
            assert_eq!(int(&mut c, depth_enum), k + 1);
        }
        assert_eq!(c.pop_matrix(), Err(GlError::StackUnderflow));
        assert_eq!(c.get_error(), Some(GlError::StackUnderflow), "{mode:?}: pop at depth 1");
        assert_close("underflowing pop leaves the top", top(&c, mode), DMat4::IDENTITY);
        assert_eq!(int(&mut c, depth_enum), 1);
    }
}

#[test]
fn matrix_queries_return_the_tops_and_their_transposes() {
    let mut c = Context::new(8, 8);
    let s = samples();
    let names = [
        (MatrixMode::Modelview, GL_MODELVIEW_MATRIX, GL_TRANSPOSE_MODELVIEW_MATRIX),
        (MatrixMode::Projection, GL_PROJECTION_MATRIX, GL_TRANSPOSE_PROJECTION_MATRIX),
        (MatrixMode::Texture, GL_TEXTURE_MATRIX, GL_TRANSPOSE_TEXTURE_MATRIX),
    ];
    for (i, (mode, _, _)) in names.iter().enumerate() {
        c.matrix_mode(*mode);
        c.load_matrixd(&s[i].to_cols_array());
        c.push_matrix().unwrap();
        c.rotate(10.0 * i as f64 + 5.0, 1.0, 2.0, 3.0);
    }
    for (i, (mode, plain, transposed)) in names.iter().enumerate() {
        let want = as_stored(s[i]) * DMat4::from_axis_angle(DVec3::new(1.0, 2.0, 3.0).normalize(), (10.0 * i as f64 + 5.0).to_radians());
        let v = c.get(*plain).expect("matrix query");
        assert_eq!(v.as_f64().len(), 16);
        assert_close(&format!("glGet matrix of {mode:?}"), DMat4::from_cols_slice(v.as_f64()), want);
        let t = c.get(*transposed).expect("transposed matrix query");
        assert_close(&format!("glGet transposed matrix of {mode:?}"), DMat4::from_cols_slice(t.as_f64()), want.transpose());
        assert_close("matrix() agrees", top(&c, *mode), DMat4::from_cols_slice(v.as_f64()));
    }
    assert_eq!(int(&mut c, GL_MATRIX_MODE), GL_TEXTURE as i32);
    c.matrix_mode(MatrixMode::Projection);
    assert_eq!(int(&mut c, GL_MATRIX_MODE), GL_PROJECTION as i32);
    assert_eq!(c.get_error(), None);
}

// ----- the same through the C entry points ----------------------------------

mod capi {
    use super::*;
    use swgl::capi::gl::*;
    use swgl::capi::osmesa::*;
    use crate::osmesa_shim::{OSMesaDestroyContext, OSMesaMakeCurrent};

    /// A current OSMesa context on this thread (tests run on separate threads).
    struct Current {
        ctx: *mut OsContext,
        _buf: Vec<u8>,
    }
    impl Current {
        fn new() -> Current {
            let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, std::ptr::null_mut());
            assert!(!ctx.is_null());
            let mut buf = vec![0u8; 16 * 16 * 4];
            assert_eq!(OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 16, 16), 1);
            Current { ctx, _buf: buf }
        }
    }
    impl Drop for Current {
        fn drop(&mut self) {
            OSMesaMakeCurrent(std::ptr::null_mut(), std::ptr::null_mut(), 0, 0, 0);
            OSMesaDestroyContext(self.ctx);
        }
    }

    fn get_d(pname: u32) -> DMat4 {
        let mut v = [f64::NAN; 16];
        // SAFETY: room for the 16 values of a matrix query.
        unsafe { glGetDoublev(pname, v.as_mut_ptr()) };
        DMat4::from_cols_array(&v)
    }

    fn get_f(pname: u32) -> DMat4 {
        let mut v = [f32::NAN; 16];
        // SAFETY: room for the 16 values of a matrix query.
        unsafe { glGetFloatv(pname, v.as_mut_ptr()) };
        DMat4::from_cols_array(&v.map(|x| x as f64))
    }

    #[test]
    fn c_matrix_functions_and_queries() {
        let _cur = Current::new();
        let s = samples();
        glMatrixMode(GL_MODELVIEW);
        let a = f32_array(s[0]);
        // SAFETY: 16 floats.
        unsafe { glLoadMatrixf(a.as_ptr()) };
        let b = s[1].to_cols_array();
        // SAFETY: 16 doubles.
        unsafe { glMultMatrixd(b.as_ptr()) };
        assert_close("glLoadMatrixf + glMultMatrixd", get_d(GL_MODELVIEW_MATRIX), as_stored(s[0]) * s[1]);
        let bt = s[1].transpose().to_cols_array().map(|v| v as f32);
        // SAFETY: 16 floats.
        unsafe { glLoadTransposeMatrixf(bt.as_ptr()) };
        assert_close("glLoadTransposeMatrixf", get_f(GL_MODELVIEW_MATRIX), as_stored(s[1]));
        assert_close("GL_TRANSPOSE_MODELVIEW_MATRIX", get_f(GL_TRANSPOSE_MODELVIEW_MATRIX), as_stored(s[1]).transpose());
        let at = s[2].transpose().to_cols_array();
        // SAFETY: 16 doubles.
        unsafe { glMultTransposeMatrixd(at.as_ptr()) };
        assert_close("glMultTransposeMatrixd", get_d(GL_MODELVIEW_MATRIX), as_stored(s[1]) * s[2]);

        glLoadIdentity();
        glTranslatef(1.0, 2.0, 3.0);
        glRotated(30.0, 0.0, 1.0, 0.0);
        glScalef(2.0, 2.0, 2.0);
        let want = DMat4::from_translation(DVec3::new(1.0, 2.0, 3.0)) * DMat4::from_rotation_y(30f64.to_radians()) * DMat4::from_scale(DVec3::splat(2.0));
        assert_close("glTranslatef glRotated glScalef", get_d(GL_MODELVIEW_MATRIX), want);

        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(-2.0, 2.0, -1.0, 1.0, 0.5, 9.0);
        assert_close("glOrtho", get_d(GL_PROJECTION_MATRIX), DMat4::orthographic_rh_gl(-2.0, 2.0, -1.0, 1.0, 0.5, 9.0));
        glLoadIdentity();
        glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
        assert_close("glFrustum", get_d(GL_PROJECTION_MATRIX), DMat4::perspective_rh_gl(std::f64::consts::FRAC_PI_2, 1.0, 1.0, 10.0));

        let mut depth = [0i32; 1];
        for (mode, depth_enum, max_enum, min) in [
            (GL_MODELVIEW, GL_MODELVIEW_STACK_DEPTH, GL_MAX_MODELVIEW_STACK_DEPTH, 32),
            (GL_PROJECTION, GL_PROJECTION_STACK_DEPTH, GL_MAX_PROJECTION_STACK_DEPTH, 2),
            (GL_TEXTURE, GL_TEXTURE_STACK_DEPTH, GL_MAX_TEXTURE_STACK_DEPTH, 2),
        ] {
            glMatrixMode(mode);
            let mut max = [0i32; 1];
            // SAFETY: one GLint each.
            unsafe { glGetIntegerv(max_enum, max.as_mut_ptr()) };
            assert!(max[0] >= min, "0x{max_enum:04x} = {}", max[0]);
            for _ in 1..max[0] {
                glPushMatrix();
            }
            // SAFETY: one GLint.
            unsafe { glGetIntegerv(depth_enum, depth.as_mut_ptr()) };
            assert_eq!(depth[0], max[0]);
            assert_eq!(glGetError(), GL_NO_ERROR);
            glPushMatrix();
            assert_eq!(glGetError(), GL_STACK_OVERFLOW);
            for _ in 1..max[0] {
                glPopMatrix();
            }
            assert_eq!(glGetError(), GL_NO_ERROR);
            glPopMatrix();
            assert_eq!(glGetError(), GL_STACK_UNDERFLOW);
        }
        let mut mode = [0i32; 1];
        // SAFETY: one GLint.
        unsafe { glGetIntegerv(GL_MATRIX_MODE, mode.as_mut_ptr()) };
        assert_eq!(mode[0], GL_TEXTURE as i32);
    }
}
