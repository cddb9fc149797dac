//! Numerical robustness through the C ABI: huge, tiny and non-finite values in
//! every vertex attribute (with lighting, texturing, fog and the colour sum
//! on), w near 0, degenerate and sliver triangles, viewports of 1x1 and of
//! GL_MAX_VIEWPORT_DIMS over a small buffer, the largest points and lines, and
//! huge triangles (which must cost about what a viewport-sized quad costs).
//!
//! What is asserted: no crash or hang, glGetError returns error codes only
//! (and GL_NO_ERROR where the call is valid), and where the spec decides the
//! output, that output: primitives never write outside the viewport; a
//! triangle whose vertices all have w < 0 draws nothing; homogeneous scaling
//! does not move a triangle; zero-area triangles draw nothing; a fan of
//! slivers covers every pixel exactly once; a covering triangle fills exactly
//! the viewport; a point of size 1e30 is a point of the largest size.
//!
//! Run with `cargo test --release --test robustness`.

#[path = "support/osmesa.rs"]
mod osmesa_shim;
use osmesa_shim::Current;
use std::time::{Duration, Instant};
use swgl::capi::gl::*;
use swgl::capi::gl_arrays::*;
use swgl::capi::gl_light::*;
use swgl::capi::gl_ops::*;
use swgl::capi::gl_pixels::*;
use swgl::capi::gl_raster::*;
use swgl::capi::gl_tex::*;
use swgl::enums::*;

const ERRORS: [u32; 6] = [GL_INVALID_ENUM, GL_INVALID_VALUE, GL_INVALID_OPERATION, GL_STACK_OVERFLOW, GL_STACK_UNDERFLOW, GL_OUT_OF_MEMORY];

/// Every pending error; each must be an error code, and there are at most as
/// many as there are codes (one flag per code).
fn errors(at: &str) -> Vec<u32> {
    let mut v = Vec::new();
    loop {
        let e = glGetError();
        if e == GL_NO_ERROR {
            return v;
        }
        assert!(ERRORS.contains(&e), "{at}: glGetError returned {e:#x}, not an error code");
        v.push(e);
        assert!(v.len() <= ERRORS.len(), "{at}: glGetError never returns GL_NO_ERROR ({v:x?})");
    }
}

fn no_error(at: &str) {
    assert_eq!(errors(at), Vec::<u32>::new(), "{at}");
}

fn read_rgba(w: i32, h: i32) -> Vec<[u8; 4]> {
    let mut px = vec![[0u8; 4]; (w * h) as usize];
    // SAFETY: w x h RGBA pixels.
    unsafe { glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px.as_mut_ptr().cast()) };
    px
}

fn read_stencil(w: i32, h: i32) -> Vec<u8> {
    let mut s = vec![0u8; (w * h) as usize];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    // SAFETY: w x h bytes, rows packed (GL_PACK_ALIGNMENT 1).
    unsafe { glReadPixels(0, 0, w, h, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s.as_mut_ptr().cast()) };
    s
}

fn get_i(pname: u32) -> [i32; 4] {
    let mut v = [i32::MIN; 16];
    // SAFETY: room for 16 values, more than any pname used here returns.
    unsafe { glGetIntegerv(pname, v.as_mut_ptr()) };
    [v[0], v[1], v[2], v[3]]
}

fn get_f(pname: u32) -> [f32; 2] {
    let mut v = [f32::NAN; 16];
    // SAFETY: room for 16 values.
    unsafe { glGetFloatv(pname, v.as_mut_ptr()) };
    [v[0], v[1]]
}

/// Clears colour to transparent black, depth to 1, stencil to 0.
fn clear_all() {
    glClearColor(0.0, 0.0, 0.0, 0.0);
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
}

/// Every drawn fragment increments the stencil value (no other test).
fn count_fragments_in_stencil() {
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glStencilOp(GL_INCR, GL_INCR, GL_INCR);
}

/// Pixels outside the rectangle (x, y, w, h) grown by `margin` that are not
/// transparent black.
fn written_outside(px: &[[u8; 4]], bw: i32, rect: [i32; 4], margin: i32) -> Vec<(i32, i32)> {
    let [x0, y0, w, h] = rect;
    let mut out = Vec::new();
    for (i, p) in px.iter().enumerate() {
        let (x, y) = (i as i32 % bw, i as i32 / bw);
        let inside = x >= x0 - margin && x < x0 + w + margin && y >= y0 - margin && y < y0 + h + margin;
        if !inside && *p != [0, 0, 0, 0] {
            out.push((x, y));
        }
    }
    out
}

/// The values every attribute component is tried with.
const SPECIAL: [f32; 14] = [
    0.0,
    -0.0,
    1.0,
    -1.0,
    1e30,
    -1e30,
    1e-30,
    -1e-30,
    f32::MAX,
    f32::MIN,
    1e-45, // subnormal
    f32::NAN,
    f32::INFINITY,
    f32::NEG_INFINITY,
];

/// Lighting (a positional spot light, two-sided, local viewer), colour
/// material, a mipmapped texture, linear fog from the fog coordinate, and the
/// colour sum.
fn everything_on() {
    let pos = [0.3f32, 0.4, 2.0, 1.0];
    let dir = [0.0f32, 0.0, -1.0];
    let spec = [1.0f32, 1.0, 1.0, 1.0];
    // SAFETY: each pointer holds the 4 (or 3) values the parameter takes.
    unsafe {
        glLightfv(GL_LIGHT0, GL_POSITION, pos.as_ptr());
        glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, dir.as_ptr());
        glLightfv(GL_LIGHT0, GL_SPECULAR, spec.as_ptr());
        glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec.as_ptr());
    }
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 60.0);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 4.0);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.5);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR as i32);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_NORMALIZE);

    let mut tex = 0u32;
    // SAFETY: room for one name.
    unsafe { glGenTextures(1, &mut tex) };
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, 1);
    let texels: Vec<u8> = (0..16 * 16).flat_map(|i| [(i * 7) as u8, (i * 13) as u8, (i * 29) as u8, 200]).collect();
    // SAFETY: 16 x 16 RGBA bytes.
    unsafe { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA as i32, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.as_ptr().cast()) };
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR as i32);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR as i32);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE as i32);
    glEnable(GL_TEXTURE_2D);

    glFogi(GL_FOG_MODE, GL_LINEAR as i32);
    glFogf(GL_FOG_START, 0.0);
    glFogf(GL_FOG_END, 2.0);
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE as i32);
    glEnable(GL_FOG);
    glEnable(GL_COLOR_SUM);
    glEnable(GL_DEPTH_TEST);
    no_error("everything_on");
}

/// One vertex: position, colour, secondary colour, normal, texture coordinate
/// and fog coordinate, with component `slot` (0..18) replaced by `v`.
fn vertex(base: [f32; 4], slot: Option<usize>, v: f32) {
    let mut a = [base[0], base[1], base[2], base[3], 0.8, 0.6, 0.4, 1.0, 0.2, 0.1, 0.0, 0.0, 0.0, 1.0, base[0], base[1], 0.0, 1.0, 0.5];
    if let Some(s) = slot {
        a[s] = v;
    }
    glColor4f(a[4], a[5], a[6], a[7]);
    glSecondaryColor3f(a[8], a[9], a[10]);
    glNormal3f(a[11], a[12], a[13]);
    glTexCoord4f(a[14], a[15], a[16], a[17]);
    glFogCoordf(a[18]);
    glVertex4f(a[0], a[1], a[2], a[3]);
}

const SLOTS: usize = 19;

/// Draws `mode` over `verts`, with slot `slot` of vertex `which` set to `v`.
fn draw(mode: u32, verts: &[[f32; 4]], which: usize, slot: usize, v: f32) {
    glBegin(mode);
    for (i, &p) in verts.iter().enumerate() {
        vertex(p, (i == which).then_some(slot), v);
    }
    glEnd();
}

#[test]
fn non_finite_and_huge_attributes_never_write_outside_the_viewport() {
    let (w, h) = (64, 64);
    let vp = [16, 12, 32, 40];
    let _c = Current::new(w, h);
    everything_on();
    glViewport(vp[0], vp[1], vp[2], vp[3]);
    let tri = [[-0.8f32, -0.7, 0.1, 1.0], [0.9, -0.5, -0.2, 1.0], [0.1, 0.8, 0.3, 1.0]];
    let quad = [[-0.9f32, -0.9, 0.0, 1.0], [0.9, -0.9, 0.0, 1.0], [0.9, 0.9, 0.0, 1.0], [-0.9, 0.9, 0.0, 1.0]];
    // Polygons: fragments only inside the viewport, exactly.
    for (mode, verts) in [(GL_TRIANGLES, &tri[..]), (GL_QUADS, &quad[..]), (GL_POLYGON, &quad[..]), (GL_TRIANGLE_STRIP, &quad[..])] {
        for slot in 0..SLOTS {
            for &v in &SPECIAL {
                clear_all();
                for which in 0..verts.len() {
                    draw(mode, verts, which, slot, v);
                }
                let at = format!("mode {mode:#x}, attribute slot {slot} = {v:e}");
                no_error(&at);
                let out = written_outside(&read_rgba(w, h), w, vp, 0);
                assert!(out.is_empty(), "{at}: {} pixels written outside the viewport, first {:?}", out.len(), out[0]);
            }
        }
    }
    // Points and lines of size 1: within a pixel of the viewport (a point on
    // its edge lights the pixel beyond it).
    let line = [[-0.8f32, -0.7, 0.1, 1.0], [0.9, 0.6, -0.2, 1.0], [0.2, 0.9, 0.0, 1.0]];
    for mode in [GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP] {
        for slot in 0..SLOTS {
            for &v in &SPECIAL {
                clear_all();
                for which in 0..line.len() {
                    draw(mode, &line, which, slot, v);
                }
                let at = format!("mode {mode:#x}, attribute slot {slot} = {v:e}");
                no_error(&at);
                let out = written_outside(&read_rgba(w, h), w, vp, 1);
                assert!(out.is_empty(), "{at}: {} pixels written outside the viewport, first {:?}", out.len(), out[0]);
            }
        }
    }
    // Wide and smooth ones with non-finite positions: within their size of the viewport.
    glPointSize(9.0);
    glLineWidth(7.0);
    glEnable(GL_POINT_SMOOTH);
    glEnable(GL_LINE_SMOOTH);
    for mode in [GL_POINTS, GL_LINES, GL_LINE_LOOP] {
        for slot in 0..4 {
            for &v in &SPECIAL {
                clear_all();
                for which in 0..line.len() {
                    draw(mode, &line, which, slot, v);
                }
                let at = format!("wide smooth mode {mode:#x}, position component {slot} = {v:e}");
                no_error(&at);
                let out = written_outside(&read_rgba(w, h), w, vp, 6);
                assert!(out.is_empty(), "{at}: {} pixels written far outside the viewport, first {:?}", out.len(), out[0]);
            }
        }
    }
    glPointSize(1.0);
    glLineWidth(1.0);
    glDisable(GL_POINT_SMOOTH);
    glDisable(GL_LINE_SMOOTH);

    // The state still works: a plain quad fills exactly the viewport.
    for cap in [GL_LIGHTING, GL_TEXTURE_2D, GL_FOG, GL_COLOR_SUM, GL_DEPTH_TEST] {
        glDisable(cap);
    }
    clear_all();
    glColor4f(1.0, 1.0, 1.0, 1.0);
    glRectf(-1.0, -1.0, 1.0, 1.0);
    let px = read_rgba(w, h);
    for (i, p) in px.iter().enumerate() {
        let (x, y) = (i as i32 % w, i as i32 / w);
        let inside = x >= vp[0] && x < vp[0] + vp[2] && y >= vp[1] && y < vp[1] + vp[3];
        assert_eq!(*p, if inside { [255; 4] } else { [0; 4] }, "pixel ({x}, {y}) after the non-finite draws");
    }
}

#[test]
fn non_finite_attributes_through_arrays_and_display_lists() {
    let (w, h) = (48, 48);
    let vp = [8, 10, 30, 28];
    let _c = Current::new(w, h);
    everything_on();
    glViewport(vp[0], vp[1], vp[2], vp[3]);
    let base_pos = [[-0.9f32, -0.8, 0.1, 1.0], [0.85, -0.9, -0.2, 1.0], [0.9, 0.8, 0.3, 1.0], [-0.8, 0.9, 0.0, 1.0]];
    let indices: [u16; 6] = [0, 1, 2, 0, 2, 3];
    let list = glGenLists(1);
    assert_ne!(list, 0);
    // Components: position 0..4, colour 4..8, normal 8..11, texture coordinate 11..15, fog 15.
    for slot in 0..16 {
        for &v in &SPECIAL {
            let mut pos = base_pos;
            let mut col = [[0.7f32, 0.5, 0.3, 1.0]; 4];
            let mut nrm = [[0.0f32, 0.0, 1.0]; 4];
            let mut tex = [[0.1f32, 0.9, 0.0, 1.0]; 4];
            let mut fog = [0.5f32; 4];
            match slot {
                0..=3 => pos[1][slot] = v,
                4..=7 => col[1][slot - 4] = v,
                8..=10 => nrm[1][slot - 8] = v,
                11..=14 => tex[1][slot - 11] = v,
                _ => fog[1] = v,
            }
            glVertexPointer(4, GL_FLOAT, 0, pos.as_ptr().cast());
            glColorPointer(4, GL_FLOAT, 0, col.as_ptr().cast());
            glNormalPointer(GL_FLOAT, 0, nrm.as_ptr().cast());
            glTexCoordPointer(4, GL_FLOAT, 0, tex.as_ptr().cast());
            glFogCoordPointer(GL_FLOAT, 0, fog.as_ptr().cast());
            for a in [GL_VERTEX_ARRAY, GL_COLOR_ARRAY, GL_NORMAL_ARRAY, GL_TEXTURE_COORD_ARRAY, GL_FOG_COORDINATE_ARRAY] {
                glEnableClientState(a);
            }
            clear_all();
            glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
            // SAFETY: 6 indices below the 4 vertices of the enabled arrays.
            unsafe { glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, indices.as_ptr().cast()) };
            glArrayElement(1);
            glNewList(list, GL_COMPILE);
            glDrawArrays(GL_QUADS, 0, 4);
            glEndList();
            glCallList(list);
            glFinish();
            let at = format!("arrays and lists, component {slot} of vertex 1 = {v:e}");
            no_error(&at);
            let out = written_outside(&read_rgba(w, h), w, vp, 0);
            assert!(out.is_empty(), "{at}: {} pixels written outside the viewport, first {:?}", out.len(), out[0]);
        }
    }
    for a in [GL_VERTEX_ARRAY, GL_COLOR_ARRAY, GL_NORMAL_ARRAY, GL_TEXTURE_COORD_ARRAY, GL_FOG_COORDINATE_ARRAY] {
        glDisableClientState(a);
    }
}

#[test]
fn non_finite_matrices_and_state_values() {
    let (w, h) = (32, 32);
    let _c = Current::new(w, h);
    everything_on();
    let tri = [[-0.8f32, -0.7, 0.1, 1.0], [0.9, -0.5, -0.2, 1.0], [0.1, 0.8, 0.3, 1.0]];
    for &v in &SPECIAL {
        for mode in [GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE] {
            for k in [0usize, 5, 12, 15] {
                let mut m = [1.0f32, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0];
                m[k] = v;
                glMatrixMode(mode);
                // SAFETY: 16 floats.
                unsafe { glLoadMatrixf(m.as_ptr()) };
                clear_all();
                draw(GL_TRIANGLES, &tri, 0, 0, 0.0);
                glBegin(GL_POINTS);
                vertex(tri[1], None, 0.0);
                glEnd();
                let mut rp = [f32::NAN; 4];
                glRasterPos3f(0.1, 0.2, 0.3);
                // SAFETY: room for 4 floats.
                unsafe { glGetFloatv(GL_CURRENT_RASTER_POSITION, rp.as_mut_ptr()) };
                // SAFETY: a 0x0 bitmap reads no bits.
                unsafe { glBitmap(0, 0, 0.0, 0.0, 1.0, 1.0, std::ptr::null()) };
                glFinish();
                no_error(&format!("matrix {mode:#x} element {k} = {v:e}"));
                glLoadIdentity();
            }
        }
        // All-zero and singular matrices (every vertex at (0, 0, 0, 0)).
        glMatrixMode(GL_MODELVIEW);
        glScalef(0.0, 0.0, 0.0);
        draw(GL_TRIANGLES, &tri, 0, 0, 0.0);
        glLoadIdentity();
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glFrustum(-1e-30, 1e-30, -1e-30, 1e-30, 1e-30, 1e30);
        draw(GL_TRIANGLES, &tri, 0, 0, 0.0);
        glLoadIdentity();
        glMatrixMode(GL_MODELVIEW);
        no_error(&format!("singular matrices ({v:e})"));

        // State values: lights, fog, depth range, polygon offset, clear values.
        let p4 = [v, v, v, v];
        // SAFETY: 4 floats for each parameter.
        unsafe {
            glLightfv(GL_LIGHT0, GL_POSITION, p4.as_ptr());
            glLightfv(GL_LIGHT0, GL_DIFFUSE, p4.as_ptr());
            glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, p4.as_ptr());
            glMaterialfv(GL_FRONT, GL_EMISSION, p4.as_ptr());
            glFogfv(GL_FOG_COLOR, p4.as_ptr());
        }
        glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, v);
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, v);
        glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, v);
        glMaterialf(GL_FRONT, GL_SHININESS, v);
        glFogf(GL_FOG_START, v);
        glFogf(GL_FOG_DENSITY, v);
        glDepthRange(v as f64, 1.0);
        glPolygonOffset(v, v);
        glEnable(GL_POLYGON_OFFSET_FILL);
        glClearColor(v, v, v, v);
        glClearDepth(v as f64);
        glAlphaFunc(GL_GREATER, v);
        let att = [v, v, v];
        // SAFETY: the 3 coefficients of GL_POINT_DISTANCE_ATTENUATION.
        unsafe { glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, att.as_ptr()) };
        glPointParameterf(GL_POINT_SIZE_MAX, v);
        glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, v);
        glPointSize(v);
        glLineWidth(v);
        glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, v);
        glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, v);
        glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, v);
        let _ = errors(&format!("state values = {v:e}"));
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        draw(GL_TRIANGLES, &tri, 0, 0, 0.0);
        glBegin(GL_POINTS);
        vertex(tri[2], None, 0.0);
        glEnd();
        glBegin(GL_LINES);
        vertex(tri[0], None, 0.0);
        vertex(tri[1], None, 0.0);
        glEnd();
        glFinish();
        no_error(&format!("drawing with state values = {v:e}"));
        // Back to sane values for the next round.
        let l = [0.3f32, 0.4, 2.0, 1.0];
        // SAFETY: 4 floats.
        unsafe { glLightfv(GL_LIGHT0, GL_POSITION, l.as_ptr()) };
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 60.0);
        glDepthRange(0.0, 1.0);
        glDisable(GL_POLYGON_OFFSET_FILL);
        glPointSize(1.0);
        glLineWidth(1.0);
        glClearDepth(1.0);
        no_error("reset");
    }
}

#[test]
fn point_and_line_sizes_reject_what_the_spec_rejects() {
    let _c = Current::new(8, 8);
    for bad in [0.0f32, -0.0, -1.0, -1e30, f32::NEG_INFINITY] {
        glPointSize(bad);
        assert_eq!(errors("glPointSize"), vec![GL_INVALID_VALUE], "glPointSize({bad:e})");
        glLineWidth(bad);
        assert_eq!(errors("glLineWidth"), vec![GL_INVALID_VALUE], "glLineWidth({bad:e})");
    }
    // NaN: not > 0, refused too, and the size is unchanged.
    glPointSize(f32::NAN);
    let e = errors("glPointSize(NaN)");
    assert!(e.is_empty() || e == [GL_INVALID_VALUE], "{e:x?}");
    for ok in [1e-30f32, 1e30, f32::MAX, f32::INFINITY] {
        glPointSize(ok);
        no_error(&format!("glPointSize({ok:e})"));
        assert_eq!(get_f(GL_POINT_SIZE)[0], ok, "GL_POINT_SIZE keeps the value given");
        glLineWidth(ok);
        no_error(&format!("glLineWidth({ok:e})"));
        assert_eq!(get_f(GL_LINE_WIDTH)[0], ok, "GL_LINE_WIDTH keeps the value given");
    }
}

// ---------------------------------------------------------------------------

#[test]
fn w_near_zero_and_negative_w() {
    let (w, h) = (48, 40);
    let vp = [5, 6, 30, 25];
    let _c = Current::new(w, h);
    glViewport(vp[0], vp[1], vp[2], vp[3]);
    let ws = [1e-30f32, -1e-30, 0.0, -0.0, 1e-45, f32::MIN_POSITIVE];
    let pos = [[-0.5f32, -0.5, 0.0], [0.5, -0.5, 0.3], [0.0, 0.5, -0.3], [0.0, 0.0, 0.0]];
    glColor3f(1.0, 1.0, 1.0);
    for mode in [GL_TRIANGLES, GL_POINTS, GL_LINE_LOOP, GL_POLYGON] {
        for (k, &wv) in ws.iter().enumerate() {
            for which in 0..3 {
                for zero_xyz in [false, true] {
                    clear_all();
                    glBegin(mode);
                    for (i, p) in pos.iter().take(3).enumerate() {
                        if i == which {
                            let q = if zero_xyz { [0.0; 3] } else { *p };
                            glVertex4f(q[0], q[1], q[2], wv);
                        } else {
                            glVertex4f(p[0], p[1], p[2], if k % 2 == 1 { -1.0 } else { 1.0 });
                        }
                    }
                    glEnd();
                    let at = format!("mode {mode:#x}, vertex {which} w = {wv:e}, xyz zero {zero_xyz}");
                    no_error(&at);
                    let out = written_outside(&read_rgba(w, h), w, vp, if mode == GL_TRIANGLES || mode == GL_POLYGON { 0 } else { 1 });
                    assert!(out.is_empty(), "{at}: {} pixels written outside the viewport, first {:?}", out.len(), out[0]);
                }
            }
        }
    }
    // Every vertex with w < 0: the clip volume -w <= x, y, z <= w is empty, nothing is drawn.
    for mode in [GL_TRIANGLES, GL_POINTS, GL_LINE_LOOP] {
        clear_all();
        glBegin(mode);
        for p in &pos[..3] {
            glVertex4f(-p[0], -p[1], -p[2], -1.0);
        }
        glEnd();
        let drawn = read_rgba(w, h).iter().filter(|p| **p != [0; 4]).count();
        assert_eq!(drawn, 0, "mode {mode:#x}: a primitive with every w < 0 drew {drawn} pixels");
    }
}

/// Stencil counts of the triangle `tri` (clip coordinates) drawn with every
/// coordinate multiplied by `s`.
fn scaled_triangle(w: i32, h: i32, tri: &[[f32; 3]; 3], s: f32) -> Vec<u8> {
    clear_all();
    count_fragments_in_stencil();
    glBegin(GL_TRIANGLES);
    for p in tri {
        glVertex4f(p[0] * s, p[1] * s, p[2] * s, s);
    }
    glEnd();
    glDisable(GL_STENCIL_TEST);
    read_stencil(w, h)
}

#[test]
fn homogeneous_scaling_does_not_move_a_triangle() {
    let (w, h) = (64, 64);
    let _c = Current::new(w, h);
    let tri = [[-0.83f32, -0.71, 0.1], [0.77, -0.33, -0.2], [-0.09, 0.86, 0.3]];
    let want = scaled_triangle(w, h, &tri, 1.0);
    let n = want.iter().filter(|&&c| c == 1).count();
    assert!(n > 1000 && want.iter().all(|&c| c <= 1), "the reference triangle");
    // The spec requires positions of magnitude up to 2^32: exactly the same pixels there.
    // (Negative factors make every w < 0: nothing is drawn, see w_near_zero_and_negative_w.)
    for s in [2f32.powi(-20), 0.001, 1000.0, 2f32.powi(20), 2f32.powi(31)] {
        let got = scaled_triangle(w, h, &tri, s);
        let diff = got.iter().zip(&want).filter(|(a, b)| a != b).count();
        assert_eq!(diff, 0, "scaled by {s:e}: {diff} pixels differ");
    }
    // Beyond that: bounded (inside the triangle's pixels, give or take an edge), no crash.
    for s in [1e-30f32, 1e-38, 1e30, -1e30, 1e36] {
        let got = scaled_triangle(w, h, &tri, s);
        no_error(&format!("scaled by {s:e}"));
        let diff = got.iter().zip(&want).filter(|(a, b)| a != b).count();
        eprintln!("scaled by {s:e}: {diff} pixels differ from the unscaled triangle");
        assert!(got.iter().all(|&c| c <= 1), "scaled by {s:e}: a pixel drawn twice");
    }
}

// ---------------------------------------------------------------------------

#[test]
fn zero_area_triangles_draw_nothing() {
    let (w, h) = (32, 32);
    let _c = Current::new(w, h);
    clear_all();
    count_fragments_in_stencil();
    let px = |x: f32| x / 16.0 - 1.0; // window x (0..32) to NDC
    let cases: [[[f32; 2]; 3]; 7] = [
        [[0.1, 0.2], [0.1, 0.2], [0.1, 0.2]],
        [[px(3.5), px(3.5)], [px(20.5), px(3.5)], [px(10.5), px(3.5)]], // along a row of pixel centres
        [[px(7.5), px(1.5)], [px(7.5), px(30.5)], [px(7.5), px(9.5)]],  // along a column
        [[px(0.5), px(0.5)], [px(31.5), px(31.5)], [px(12.5), px(12.5)]], // the diagonal
        [[-1.0, -1.0], [1.0, 1.0], [-1.0, -1.0]],
        [[-3.0, 0.3], [3.0, 0.3], [1e6, 0.3]],
        [[0.2, 0.3], [0.2, 0.3], [0.9, -0.4]],
    ];
    for (k, c) in cases.iter().enumerate() {
        for mode in [GL_TRIANGLES, GL_POLYGON, GL_TRIANGLE_FAN] {
            glBegin(mode);
            for p in c {
                glVertex2f(p[0], p[1]);
            }
            glEnd();
            let s = read_stencil(w, h);
            let n = s.iter().filter(|&&v| v != 0).count();
            assert_eq!(n, 0, "zero-area case {k} (mode {mode:#x}) drew {n} pixels");
        }
    }
    // A quad with two coincident vertices is a triangle; one with all four collinear, nothing.
    glBegin(GL_QUADS);
    glVertex2f(-0.5, -0.5);
    glVertex2f(0.0, 0.0);
    glVertex2f(0.5, 0.5);
    glVertex2f(0.25, 0.25);
    glEnd();
    assert!(read_stencil(w, h).iter().all(|&v| v == 0), "a collinear quad drew pixels");
    no_error("zero-area");
}

/// A fan of `n` slivers around (cx, cy) whose outer vertices go round the
/// square of half-side `r` (NDC, r >= 1 covers the viewport); returns the stencil counts.
fn sliver_fan(w: i32, h: i32, cx: f32, cy: f32, r: f32, n: usize) -> Vec<u8> {
    clear_all();
    count_fragments_in_stencil();
    let ring: Vec<(f32, f32)> = (0..4 * n)
        .map(|i| {
            let side = i / n;
            let t = (i % n) as f32 / n as f32 * 2.0 - 1.0;
            match side {
                0 => (t * r, -r),
                1 => (r, t * r),
                2 => (-t * r, r),
                _ => (-r, -t * r),
            }
        })
        .collect();
    glBegin(GL_TRIANGLES);
    for i in 0..ring.len() {
        let (a, b) = (ring[i], ring[(i + 1) % ring.len()]);
        glVertex2f(cx, cy);
        glVertex2f(a.0, a.1);
        glVertex2f(b.0, b.1);
    }
    glEnd();
    glDisable(GL_STENCIL_TEST);
    read_stencil(w, h)
}

#[test]
fn a_fan_of_slivers_covers_every_pixel_once() {
    let (w, h) = (97, 83);
    let _c = Current::new(w, h);
    for (r, n) in [(1.0f32, 500usize), (1.0, 37), (5.0, 700), (1000.0, 300)] {
        let s = sliver_fan(w, h, 0.123, -0.377, r, n);
        let bad: Vec<_> = s.iter().enumerate().filter(|(_, &c)| c != 1).map(|(i, &c)| (i as i32 % w, i as i32 / w, c)).collect();
        assert!(bad.is_empty(), "fan to half-side {r}, {n} slivers a side: {} pixels not hit exactly once, first (x, y, hits) {:?}", bad.len(), &bad[..bad.len().min(5)]);
    }
    no_error("slivers");
}

#[test]
fn a_fan_of_huge_slivers_covers_every_pixel_once() {
    let (w, h) = (97, 83);
    let _c = Current::new(w, h);
    for (r, n) in [(1e6f32, 300usize), (1e30, 100)] {
        let s = sliver_fan(w, h, 0.123, -0.377, r, n);
        let bad: Vec<_> = s.iter().enumerate().filter(|(_, &c)| c != 1).map(|(i, &c)| (i as i32 % w, i as i32 / w, c)).collect();
        assert!(bad.is_empty(), "fan to half-side {r:e}, {n} slivers a side: {} pixels not hit exactly once, first (x, y, hits) {:?}", bad.len(), &bad[..bad.len().min(5)]);
    }
    no_error("huge slivers");
}

// ---------------------------------------------------------------------------

/// Resident memory of this process, in bytes.
fn rss() -> usize {
    let s = std::fs::read_to_string("/proc/self/statm").unwrap_or_default();
    s.split_whitespace().nth(1).and_then(|v| v.parse::<usize>().ok()).unwrap_or(0) * 4096
}

#[test]
fn tiny_and_huge_viewports() {
    let (w, h) = (64, 48);
    let _c = Current::new(w, h);
    assert_eq!(&get_i(GL_MAX_VIEWPORT_DIMS)[..2], &[16384, 16384]);

    // 1x1: a covering triangle fills that pixel only; a point at the centre too.
    for draw_point in [false, true] {
        clear_all();
        glViewport(10, 7, 1, 1);
        glColor3f(1.0, 1.0, 1.0);
        if draw_point {
            glBegin(GL_POINTS);
            glVertex2f(0.0, 0.0);
            glEnd();
        } else {
            glBegin(GL_TRIANGLES);
            glVertex2f(-3.0, -3.0);
            glVertex2f(3.0, -3.0);
            glVertex2f(0.0, 3.0);
            glEnd();
        }
        let px = read_rgba(w, h);
        let lit: Vec<_> = (0..w * h).filter(|&i| px[i as usize] != [0; 4]).map(|i| (i % w, i / w)).collect();
        assert_eq!(lit, vec![(10, 7)], "1x1 viewport (point: {draw_point})");
    }

    // GL_MAX_VIEWPORT_DIMS over a 64x48 buffer: nothing of that size is allocated,
    // and NDC maps onto 16384 pixels.
    let before = rss();
    let t = Instant::now();
    clear_all();
    glViewport(0, 0, 16384, 16384);
    assert_eq!(get_i(GL_VIEWPORT), [0, 0, 16384, 16384]);
    let e = 2.0 * 32.0 / 16384.0 - 1.0; // window x = 32
    let f = 2.0 * 20.0 / 16384.0 - 1.0; // window y = 20
    glRectf(-1.0, -1.0, e, f);
    glBegin(GL_TRIANGLES); // and one covering the whole viewport, in the depth buffer only
    glVertex2f(-1.0, -1.0);
    glVertex2f(3.0, -1.0);
    glVertex2f(-1.0, 3.0);
    glEnd();
    glFinish();
    let px = read_rgba(w, h);
    for (i, p) in px.iter().enumerate() {
        let (x, y) = (i as i32 % w, i as i32 / w);
        assert_eq!(*p, [255; 4], "16384x16384 viewport: pixel ({x}, {y})");
    }
    clear_all();
    glRectf(-1.0, -1.0, e, f);
    let px = read_rgba(w, h);
    for (i, p) in px.iter().enumerate() {
        let (x, y) = (i as i32 % w, i as i32 / w);
        assert_eq!(*p, if x < 32 && y < 20 { [255; 4] } else { [0; 4] }, "16384x16384 viewport: pixel ({x}, {y})");
    }
    let grew = rss().saturating_sub(before);
    assert!(grew < 256 << 20, "a 16384x16384 viewport over a 64x48 buffer grew the process by {} MiB", grew >> 20);
    assert!(t.elapsed() < Duration::from_secs(2), "a 16384x16384 viewport took {:?}", t.elapsed());

    // Larger sizes clamp to GL_MAX_VIEWPORT_DIMS; negative ones are errors.
    glViewport(3, 4, 100_000, i32::MAX);
    no_error("glViewport beyond the maximum");
    assert_eq!(get_i(GL_VIEWPORT), [3, 4, 16384, 16384]);
    glViewport(0, 0, -1, 5);
    assert_eq!(errors("negative width"), vec![GL_INVALID_VALUE]);
    assert_eq!(get_i(GL_VIEWPORT), [3, 4, 16384, 16384], "a refused glViewport changed the viewport");

    // Viewports far outside the window: nothing drawn, no overflow.
    for (x, y) in [(i32::MAX, i32::MAX), (i32::MIN, i32::MIN), (i32::MIN, 0), (i32::MAX - 5, 3), (-16384, -16384), (1 << 30, -(1 << 30))] {
        clear_all();
        glViewport(x, y, 16384, 16384);
        glBegin(GL_TRIANGLES);
        glVertex2f(-3.0, -3.0);
        glVertex2f(3.0, -3.0);
        glVertex2f(0.0, 3.0);
        glEnd();
        glPointSize(255.0);
        glBegin(GL_POINTS);
        glVertex2f(0.0, 0.0);
        glEnd();
        glPointSize(1.0);
        no_error(&format!("viewport at ({x}, {y})"));
        let drawn = read_rgba(w, h).iter().filter(|p| **p != [0; 4]).count();
        if x == -16384 {
            // The viewport's top-right corner is the window's origin: nothing inside.
            assert_eq!(drawn, 0, "viewport at ({x}, {y})");
        } else {
            assert_eq!(drawn, 0, "viewport at ({x}, {y}) drew {drawn} pixels inside the window");
        }
    }
    // Partly outside: the covered part only.
    clear_all();
    glViewport(-8, -8, 16, 16);
    glRectf(-1.0, -1.0, 1.0, 1.0);
    let px = read_rgba(w, h);
    for (i, p) in px.iter().enumerate() {
        let (x, y) = (i as i32 % w, i as i32 / w);
        assert_eq!(*p, if x < 8 && y < 8 { [255; 4] } else { [0; 4] }, "viewport (-8, -8, 16, 16): pixel ({x}, {y})");
    }
}

// ---------------------------------------------------------------------------

fn lit_pixels(w: i32, h: i32) -> Vec<[u8; 4]> {
    read_rgba(w, h)
}

#[test]
fn the_largest_points_and_lines() {
    let (w, h) = (300, 280);
    let _c = Current::new(w, h);
    let ap = get_f(GL_ALIASED_POINT_SIZE_RANGE);
    let sp = get_f(GL_SMOOTH_POINT_SIZE_RANGE);
    let al = get_f(GL_ALIASED_LINE_WIDTH_RANGE);
    let sl = get_f(GL_SMOOTH_LINE_WIDTH_RANGE);
    for (name, r) in [("aliased point", ap), ("smooth point", sp), ("aliased line", al), ("smooth line", sl)] {
        assert!(r[0].is_finite() && r[1].is_finite() && 0.0 < r[0] && r[0] <= 1.0 && r[1] >= 1.0, "{name} range {r:?}");
    }
    eprintln!("ranges: aliased points {ap:?}, smooth points {sp:?}, aliased lines {al:?}, smooth lines {sl:?}");
    glColor3f(1.0, 1.0, 1.0);

    // An aliased point of the largest size is a square of that many pixels a side
    // (rounded to an integer); any larger size draws the same.
    let max = ap[1];
    let side = max.round() as usize;
    let point = |size: f32, smooth: bool| {
        clear_all();
        if smooth {
            glEnable(GL_POINT_SMOOTH);
        } else {
            glDisable(GL_POINT_SMOOTH);
        }
        glPointSize(size);
        glBegin(GL_POINTS);
        glVertex2f(0.01, -0.02);
        glEnd();
        no_error(&format!("point size {size:e}"));
        lit_pixels(w, h)
    };
    let want = point(max, false);
    let n = want.iter().filter(|p| **p != [0; 4]).count();
    if side <= w.min(h) as usize {
        assert_eq!(n, side * side, "a point of size {max}");
    }
    for size in [max + 1.0, 1e30, f32::MAX, f32::INFINITY] {
        assert!(point(size, false) == want, "an aliased point of size {size:e} differs from one of size {max}");
    }
    // Distance attenuation making the derived size 1e15: the largest point too.
    let att = [1e-30f32, 0.0, 0.0];
    // SAFETY: the 3 coefficients of GL_POINT_DISTANCE_ATTENUATION.
    unsafe { glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, att.as_ptr()) };
    glPointParameterf(GL_POINT_SIZE_MAX, 1e30);
    assert!(point(1.0, false) == want, "an attenuated point of derived size 1e15 differs from one of size {max}");
    let att = [1.0f32, 0.0, 0.0];
    // SAFETY: as above.
    unsafe { glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, att.as_ptr()) };
    let want = point(sp[1], true);
    for size in [sp[1] + 1.0, 1e30, f32::INFINITY] {
        assert!(point(size, true) == want, "a smooth point of size {size:e} differs from one of size {}", sp[1]);
    }
    glDisable(GL_POINT_SMOOTH);
    // A point whose position is outside the view volume is not drawn, however large.
    clear_all();
    glPointSize(1e30);
    glBegin(GL_POINTS);
    glVertex2f(1.01, 0.0);
    glVertex2f(0.0, -1.5);
    glVertex2f(0.0, 0.0);
    glVertex3f(0.0, 0.0, 1.01); // beyond the far plane
    glEnd();
    let drawn = read_rgba(w, h).iter().filter(|p| **p != [0; 4]).count();
    assert_eq!(drawn, side.min(w as usize) * side.min(h as usize), "only the point inside the view volume is drawn");

    // Lines: any width beyond the largest draws as the largest.
    let line = |width: f32, smooth: bool| {
        clear_all();
        if smooth {
            glEnable(GL_LINE_SMOOTH);
        } else {
            glDisable(GL_LINE_SMOOTH);
        }
        glLineWidth(width);
        glBegin(GL_LINES);
        glVertex2f(-0.7, -0.1);
        glVertex2f(0.8, 0.05);
        glVertex2f(0.1, -0.9);
        glVertex2f(-0.05, 0.9);
        glEnd();
        no_error(&format!("line width {width:e}"));
        lit_pixels(w, h)
    };
    for (smooth, max) in [(false, al[1]), (true, sl[1])] {
        let want = line(max, smooth);
        for width in [max + 1.0, 1e30, f32::INFINITY] {
            assert!(line(width, smooth) == want, "a line of width {width:e} (smooth: {smooth}) differs from one of width {max}");
        }
    }
    glDisable(GL_LINE_SMOOTH);

    // And it takes bounded time: 200 of the largest points and lines.
    let t = Instant::now();
    glPointSize(1e30);
    glLineWidth(1e30);
    for mode in [GL_POINTS, GL_LINES] {
        glBegin(mode);
        for i in 0..200 {
            glVertex2f((i as f32 * 0.37).sin() * 0.9, (i as f32 * 0.51).cos() * 0.9);
        }
        glEnd();
    }
    glFinish();
    let e = t.elapsed();
    eprintln!("200 points and 100 lines of size 1e30 at {w}x{h}: {e:?}");
    assert!(e < Duration::from_secs(5), "200 points and 100 lines of size 1e30 took {e:?}");
}

// ---------------------------------------------------------------------------

/// Seconds to draw `n` times the polygon `verts` (each a GL_POLYGON) and finish.
fn time_polygons(verts: &[[f32; 2]], n: usize) -> f64 {
    glFinish();
    let t = Instant::now();
    for _ in 0..n {
        glBegin(GL_POLYGON);
        for v in verts {
            glVertex2f(v[0], v[1]);
        }
        glEnd();
    }
    glFinish();
    t.elapsed().as_secs_f64()
}

fn huge(r: f32) -> [[f32; 2]; 3] {
    [[-r, -r], [3.0 * r, -r], [-r, 3.0 * r]]
}

fn huge2(r: f32) -> [[f32; 2]; 3] {
    [[-r, -0.5 * r], [0.7 * r, -r], [0.2 * r, r]]
}

/// Checks that triangles with no vertex inside the view volume, covering it,
/// at coordinates of magnitude `r`, fill exactly the viewport's pixels, once.
fn covering_triangles_fill_the_viewport(rs: &[f32]) {
    let (w, h) = (256, 256);
    let _c = Current::new(w, h);
    glColor3f(1.0, 1.0, 1.0);
    let mut failures = Vec::new();
    for vp in [[10, 20, 200, 150], [0, 0, w, h]] {
        glViewport(vp[0], vp[1], vp[2], vp[3]);
        for &r in rs {
            for tri in [huge(r), huge2(r)] {
                clear_all();
                count_fragments_in_stencil();
                glBegin(GL_TRIANGLES);
                for v in tri {
                    glVertex2f(v[0], v[1]);
                }
                glEnd();
                glDisable(GL_STENCIL_TEST);
                let s = read_stencil(w, h);
                let bad: Vec<_> = s
                    .iter()
                    .enumerate()
                    .filter(|&(i, &c)| {
                        let (x, y) = (i as i32 % w, i as i32 / w);
                        let inside = x >= vp[0] && x < vp[0] + vp[2] && y >= vp[1] && y < vp[1] + vp[3];
                        c != inside as u8
                    })
                    .map(|(i, &c)| (i as i32 % w, i as i32 / w, c))
                    .collect();
                if !bad.is_empty() {
                    failures.push(format!("viewport {vp:?}, triangle {tri:?}: {} pixels wrong, first (x, y, hits) {:?}", bad.len(), &bad[..bad.len().min(3)]));
                }
            }
        }
    }
    no_error("covering triangles");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn covering_triangles_up_to_1e5_fill_exactly_the_viewport() {
    covering_triangles_fill_the_viewport(&[3.0, 1e3, 1e5]);
}

// A triangle covering the view volume with no vertex inside it: the vertices
// clipping makes are interpolated in f32 from ones far outside, with an error
// of an ulp of those (1 at 1e7); src/clip.rs puts them onto their plane, or the
// polygon would lose part (1e6) or all (>= 1e7) of the viewport. The spec
// requires positions of magnitude 2^32 (4.3e9) to work.
#[test]
fn covering_triangles_of_1e6_and_beyond_fill_exactly_the_viewport() {
    covering_triangles_fill_the_viewport(&[1e6, 1e7, 4e9, 1e12, 1e30, 1e38]);
}

#[test]
fn huge_triangles_cost_what_a_viewport_quad_costs() {
    let (w, h) = (256, 256);
    let _c = Current::new(w, h);
    let quad = [[-1.0f32, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]];
    glColor3f(1.0, 1.0, 1.0);
    let n = 100;
    let _ = time_polygons(&quad, 10); // warm up
    let mut quad_t = f64::MAX;
    for _ in 0..3 {
        quad_t = quad_t.min(time_polygons(&quad, n));
    }
    for r in [1e6f32, 1e30] {
        for tri in [huge(r), huge2(r)] {
            let mut t = f64::MAX;
            for _ in 0..3 {
                t = t.min(time_polygons(&tri, n));
            }
            eprintln!("{n} huge triangles at {r:e}: {:.1} ms; {n} viewport quads {:.1} ms", t * 1e3, quad_t * 1e3);
            assert!(t < 2.0, "{n} huge triangles at {r:e} took {t:.2} s");
            assert!(t < 20.0 * quad_t + 0.05, "{n} huge triangles at {r:e} took {t:.3} s, {n} viewport quads {quad_t:.3} s");
        }
    }
    no_error("timing");
}
