//! The OSMesa API (Mesa's osmesa.h) as swgl provides it: context creation
//! with formats and attributes, OSMesaMakeCurrent's failure cases and
//! release, the queries, the depth and colour buffers, the layout of the
//! caller's buffer under OSMESA_ROW_LENGTH and OSMESA_Y_UP, the
//! OSMesaGetProcAddress table, contexts on two threads, and destroying a
//! current context.
//!
//! Where Mesa's behaviour was measured (softpipe, Debian's libOSMesa) the test
//! says so.
//!
//! Run with `cargo test --release --test osmesa_api`.

#[path = "support/osmesa.rs"]
mod osmesa_shim;
use libc::{c_char, c_int, c_void};
use std::ffi::CString;
use std::ptr::{null, null_mut};
use swgl::capi::gl::*;
use swgl::capi::osmesa::*;
use osmesa_shim::{OSMesaDestroyContext, OSMesaMakeCurrent};
use swgl::enums::*;

const OSMESA_COLOR_INDEX: u32 = GL_COLOR_INDEX;
const OSMESA_ROW_LENGTH: c_int = 0x10;
const OSMESA_Y_UP: c_int = 0x11;
const OSMESA_WIDTH: c_int = 0x20;
const OSMESA_HEIGHT: c_int = 0x21;
const OSMESA_FORMAT: c_int = 0x22;
const OSMESA_TYPE: c_int = 0x23;
const OSMESA_MAX_WIDTH: c_int = 0x24;
const OSMESA_MAX_HEIGHT: c_int = 0x25;
const OSMESA_DEPTH_BITS: c_int = 0x30;
const OSMESA_STENCIL_BITS: c_int = 0x31;
const OSMESA_ACCUM_BITS: c_int = 0x32;
const OSMESA_PROFILE: c_int = 0x33;
const OSMESA_CORE_PROFILE: c_int = 0x34;
const OSMESA_COMPAT_PROFILE: c_int = 0x35;
const OSMESA_CONTEXT_MAJOR_VERSION: c_int = 0x36;
const OSMESA_CONTEXT_MINOR_VERSION: c_int = 0x37;

const TRUE: u8 = GL_TRUE as u8;
const FALSE: u8 = GL_FALSE as u8;

fn release() {
    assert_eq!(OSMesaMakeCurrent(null_mut(), null_mut(), 0, 0, 0), TRUE);
}

fn get(pname: c_int) -> c_int {
    let mut v = -7;
    // SAFETY: one GLint.
    unsafe { OSMesaGetIntegerv(pname, &mut v) };
    v
}

fn gl_int(pname: u32) -> Vec<i32> {
    let mut v = [i32::MIN; 16];
    // SAFETY: room for 16 values.
    unsafe { glGetIntegerv(pname, v.as_mut_ptr()) };
    v.iter().copied().take_while(|&x| x != i32::MIN).collect()
}

fn attribs(list: &[c_int]) -> *mut OsContext {
    let mut l = list.to_vec();
    l.push(0);
    // SAFETY: a zero-terminated attribute list.
    unsafe { OSMesaCreateContextAttribs(l.as_ptr(), null_mut()) }
}

/// Fills pixel (x, y) with `rgba` by a scissored clear (exact, no rasterization rules involved).
fn set_pixel(x: i32, y: i32, rgba: [f32; 4]) {
    glEnable(GL_SCISSOR_TEST);
    glScissor(x, y, 1, 1);
    glClearColor(rgba[0], rgba[1], rgba[2], rgba[3]);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
}

// ---------------------------------------------------------------------------

#[test]
fn create_contexts_with_valid_and_invalid_formats() {
    let c = OSMesaCreateContext(OSMESA_RGBA, null_mut());
    assert!(!c.is_null(), "OSMesaCreateContext(OSMESA_RGBA)");
    OSMesaDestroyContext(c);
    for f in [OSMESA_RGBA, OSMESA_BGRA, OSMESA_ARGB, OSMESA_RGB, OSMESA_BGR, OSMESA_RGB_565] {
        let c = OSMesaCreateContextExt(f, 16, 0, 0, null_mut());
        assert!(!c.is_null(), "OSMesaCreateContextExt(0x{f:x})");
        OSMesaDestroyContext(c);
        let c = OSMesaCreateContext(f, null_mut());
        assert!(!c.is_null(), "OSMesaCreateContext(0x{f:x})");
        OSMesaDestroyContext(c);
    }
    // Mesa returns NULL for 0x1234 and GL_LUMINANCE too.
    for bad in [0x1234u32, 0, GL_LUMINANCE, GL_RGBA + 100, 0x6, u32::MAX] {
        assert!(OSMesaCreateContext(bad, null_mut()).is_null(), "OSMesaCreateContext(0x{bad:x}) should fail");
        assert!(OSMesaCreateContextExt(bad, 24, 8, 0, null_mut()).is_null(), "OSMesaCreateContextExt(0x{bad:x}) should fail");
    }
    // Colour-index rendering does not exist in swgl: no context rather than a broken one.
    let ci = OSMesaCreateContext(OSMESA_COLOR_INDEX, null_mut());
    if !ci.is_null() {
        OSMesaDestroyContext(ci);
    }
    // Destroying NULL is harmless.
    OSMesaDestroyContext(null_mut());
}

#[test]
fn create_context_ext_buffer_bits() {
    let mut buf = vec![0u8; 4 * 4 * 4];
    for (depth, stencil, want_depth, want_stencil) in [(0, 0, 0, 0), (-5, -1, 0, 0), (16, 8, 16, 8), (24, 8, 24, 8), (1, 1, 16, 8)] {
        let c = OSMesaCreateContextExt(OSMESA_RGBA, depth, stencil, 0, null_mut());
        assert!(!c.is_null());
        assert_eq!(OSMesaMakeCurrent(c, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 4, 4), TRUE);
        let d = gl_int(GL_DEPTH_BITS)[0];
        let s = gl_int(GL_STENCIL_BITS)[0];
        if want_depth == 0 {
            assert_eq!(d, 0, "depth {depth}");
        } else {
            assert!(d >= want_depth, "depth {depth}: GL_DEPTH_BITS {d}");
        }
        if want_stencil == 0 {
            assert_eq!(s, 0, "stencil {stencil}");
        } else {
            assert!(s >= want_stencil, "stencil {stencil}: GL_STENCIL_BITS {s}");
        }
        release();
        OSMesaDestroyContext(c);
    }
}

#[test]
fn create_context_attribs() {
    let mut buf = vec![0u8; 4 * 4 * 4];
    let c = attribs(&[OSMESA_FORMAT, OSMESA_RGBA as c_int, OSMESA_DEPTH_BITS, 16, OSMESA_STENCIL_BITS, 0, OSMESA_ACCUM_BITS, 0]);
    assert!(!c.is_null(), "a valid attribute list");
    assert_eq!(OSMesaMakeCurrent(c, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 4, 4), TRUE);
    assert!(gl_int(GL_DEPTH_BITS)[0] >= 16);
    assert_eq!(gl_int(GL_STENCIL_BITS)[0], 0);
    release();
    OSMesaDestroyContext(c);

    let c = attribs(&[OSMESA_FORMAT, OSMESA_BGR as c_int, OSMESA_DEPTH_BITS, 0]);
    assert!(!c.is_null());
    assert_eq!(OSMesaMakeCurrent(c, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 4, 4), TRUE);
    assert_eq!(get(OSMESA_FORMAT), OSMESA_BGR as c_int);
    assert_eq!(gl_int(GL_DEPTH_BITS)[0], 0);
    release();
    OSMesaDestroyContext(c);

    for ok in [
        vec![],
        vec![OSMESA_CONTEXT_MAJOR_VERSION, 1, OSMESA_CONTEXT_MINOR_VERSION, 5],
        vec![OSMESA_PROFILE, OSMESA_COMPAT_PROFILE],
    ] {
        let c = attribs(&ok);
        assert!(!c.is_null(), "attributes {ok:?}");
        OSMesaDestroyContext(c);
    }
    // An unknown attribute or a bad format: NULL (as in Mesa).
    assert!(attribs(&[0x9999, 1]).is_null(), "unknown attribute");
    assert!(attribs(&[OSMESA_FORMAT, 0x1234]).is_null(), "bad format");
    assert!(attribs(&[OSMESA_DEPTH_BITS, 24, 0x7777, 0]).is_null(), "unknown attribute after a good one");
    // swgl is a GL 1.x compatibility implementation: no core profile to give.
    assert!(attribs(&[OSMESA_PROFILE, OSMESA_CORE_PROFILE]).is_null(), "core profile");
    // NULL attributes (Mesa crashes here) give a default context or NULL, never a crash.
    // SAFETY: NULL is what is tested.
    let c = unsafe { OSMesaCreateContextAttribs(null(), null_mut()) };
    if !c.is_null() {
        OSMesaDestroyContext(c);
    }
}

#[test]
fn make_current_failure_cases_leave_the_current_context_alone() {
    let c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, null_mut());
    let c565 = OSMesaCreateContextExt(OSMESA_RGB_565, 24, 8, 0, null_mut());
    let other = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, null_mut());
    let mut buf = vec![0u8; 64 * 64 * 4];
    let mut obuf = vec![0u8; 8 * 8 * 4];
    let b = buf.as_mut_ptr().cast::<c_void>();
    for current in [null_mut(), other] {
        if !current.is_null() {
            assert_eq!(OSMesaMakeCurrent(current, obuf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 8, 8), TRUE);
        } else {
            release();
        }
        let cases: [(&str, *mut OsContext, *mut c_void, u32, c_int, c_int); 11] = [
            ("NULL buffer", c, null_mut(), GL_UNSIGNED_BYTE, 4, 4),
            ("width 0", c, b, GL_UNSIGNED_BYTE, 0, 4),
            ("height 0", c, b, GL_UNSIGNED_BYTE, 4, 0),
            ("negative width", c, b, GL_UNSIGNED_BYTE, -4, 4),
            ("negative height", c, b, GL_UNSIGNED_BYTE, 4, -4),
            ("width beyond OSMESA_MAX_WIDTH", c, b, GL_UNSIGNED_BYTE, 1 << 20, 1),
            ("height beyond OSMESA_MAX_HEIGHT", c, b, GL_UNSIGNED_BYTE, 1, 1 << 20),
            ("RGBA with GL_UNSIGNED_SHORT_5_6_5", c, b, GL_UNSIGNED_SHORT_5_6_5, 4, 4),
            ("RGBA with type 0x1234", c, b, 0x1234, 4, 4),
            ("RGB_565 with GL_UNSIGNED_BYTE", c565, b, GL_UNSIGNED_BYTE, 4, 4),
            ("NULL context with a buffer", null_mut(), b, GL_UNSIGNED_BYTE, 4, 4),
        ];
        for (what, ctx, buffer, ty, w, h) in cases {
            assert_eq!(OSMesaMakeCurrent(ctx, buffer, ty, w, h), FALSE, "{what} should fail");
            assert_eq!(OSMesaGetCurrentContext(), current, "{what}: a failed OSMesaMakeCurrent changed the current context");
        }
    }
    // The valid combinations work.
    assert_eq!(OSMesaMakeCurrent(c, b, GL_UNSIGNED_BYTE, 64, 64), TRUE);
    assert_eq!(OSMesaGetCurrentContext(), c);
    assert_eq!(OSMesaMakeCurrent(c565, b, GL_UNSIGNED_SHORT_5_6_5, 64, 64), TRUE);
    assert_eq!(OSMesaGetCurrentContext(), c565);
    assert_eq!(get(OSMESA_TYPE), GL_UNSIGNED_SHORT_5_6_5 as c_int);
    release();
    for x in [c, c565, other] {
        OSMesaDestroyContext(x);
    }
}

#[test]
fn release_and_get_current_context() {
    assert!(OSMesaGetCurrentContext().is_null(), "a new thread has no current context");
    // Releasing with nothing current is fine, twice too.
    release();
    release();
    let c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, null_mut());
    let mut buf = vec![0u8; 4 * 4 * 4];
    assert_eq!(OSMesaMakeCurrent(c, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 4, 4), TRUE);
    assert_eq!(OSMesaGetCurrentContext(), c);
    glClearColor(0.0, 1.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    release();
    assert!(OSMesaGetCurrentContext().is_null());
    // Like Mesa, releasing does not write the buffer (the caller may have freed it).
    assert_eq!(&buf[..4], &[0, 0, 0, 0], "releasing the context wrote its buffer");
    assert_eq!(OSMesaMakeCurrent(c, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 4, 4), TRUE);
    glFinish();
    assert_eq!(&buf[..4], &[0, 255, 0, 255], "glFinish after binding again writes the image");
    release();
    // Current on this thread only.
    let seen = std::thread::spawn(|| OSMesaGetCurrentContext() as usize).join().unwrap();
    assert_eq!(seen, 0);
    OSMesaDestroyContext(c);
}

#[test]
fn get_integerv_reports_the_binding() {
    let c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, null_mut());
    // Room for rows of 20 pixels: OSMESA_ROW_LENGTH is set to 20 below.
    let mut buf = vec![0u8; 20 * 9 * 4];
    assert_eq!(OSMesaMakeCurrent(c, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 17, 9), TRUE);
    // The values Mesa reports for the same binding.
    assert_eq!(get(OSMESA_WIDTH), 17);
    assert_eq!(get(OSMESA_HEIGHT), 9);
    assert_eq!(get(OSMESA_FORMAT), OSMESA_RGBA as c_int);
    assert_eq!(get(OSMESA_TYPE), GL_UNSIGNED_BYTE as c_int);
    assert_eq!(get(OSMESA_ROW_LENGTH), 0);
    assert_eq!(get(OSMESA_Y_UP), 1);
    assert!(get(OSMESA_MAX_WIDTH) >= 4096 && get(OSMESA_MAX_HEIGHT) >= 4096);
    // An unknown name leaves the output alone.
    assert_eq!(get(0x9999), -7);
    // NULL output: no crash.
    // SAFETY: NULL is what is tested.
    unsafe { OSMesaGetIntegerv(OSMESA_WIDTH, null_mut()) };
    OSMesaPixelStore(OSMESA_ROW_LENGTH, 20);
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    assert_eq!(get(OSMESA_ROW_LENGTH), 20);
    assert_eq!(get(OSMESA_Y_UP), 0);
    // A negative row length is refused (never used to lay out the buffer).
    OSMesaPixelStore(OSMESA_ROW_LENGTH, -1);
    assert!(get(OSMESA_ROW_LENGTH) >= 0, "negative OSMESA_ROW_LENGTH stored");
    OSMesaPixelStore(0x9999, 1); // unknown: ignored, no crash
    let _ = glGetError();
    // The first bind sets the viewport to the buffer; the GL viewport is GL state.
    assert_eq!(gl_int(GL_VIEWPORT), vec![0, 0, 17, 9]);
    release();
    OSMesaDestroyContext(c);
}

#[test]
fn viewport_is_set_by_the_first_bind_only() {
    // As in Mesa: binding again, even to a bigger buffer, keeps the viewport.
    let c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, null_mut());
    let mut small = vec![0u8; 17 * 9 * 4];
    let mut big = vec![0u8; 40 * 30 * 4];
    assert_eq!(OSMesaMakeCurrent(c, small.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 17, 9), TRUE);
    assert_eq!(OSMesaMakeCurrent(c, big.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 40, 30), TRUE);
    assert_eq!(gl_int(GL_VIEWPORT), vec![0, 0, 17, 9]);
    assert_eq!((get(OSMESA_WIDTH), get(OSMESA_HEIGHT)), (40, 30));
    // glClear is not limited by the viewport: the whole new buffer is cleared.
    glClearColor(1.0, 0.0, 1.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    assert!(big.chunks(4).all(|p| p == [255, 0, 255, 255]), "the bigger buffer is not wholly cleared");
    release();
    OSMesaDestroyContext(c);
}

#[test]
fn depth_buffer_access() {
    let c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, null_mut());
    let mut buf = vec![0u8; 17 * 9 * 4];
    assert_eq!(OSMesaMakeCurrent(c, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 17, 9), TRUE);
    glClearDepth(0.5);
    glClear(GL_DEPTH_BUFFER_BIT);
    let (mut w, mut h, mut bpv) = (0, 0, 0);
    let mut p: *mut c_void = null_mut();
    // SAFETY: valid out-pointers.
    let ok = unsafe { OSMesaGetDepthBuffer(c, &mut w, &mut h, &mut bpv, &mut p) };
    assert_eq!(ok, TRUE);
    // Mesa: 17 x 9, 4 bytes per value, 0x00800000 for 0.5 in a 24-bit buffer.
    assert_eq!((w, h, bpv), (17, 9, 4));
    assert!(!p.is_null());
    // SAFETY: w * h values of bpv = 4 bytes each, as just reported.
    let depth = unsafe { std::slice::from_raw_parts(p as *const u32, (w * h) as usize) };
    assert!(depth.iter().all(|&d| d & 0x00ff_ffff == 0x0080_0000), "depth after clearing to 0.5: {:08x}", depth[0]);
    // A depth written by a triangle shows up there too: z = 0 in NDC is 0.5 - so clear to 1 and draw at z = -0.5 (window 0.25).
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glBegin(GL_TRIANGLES);
    glVertex3f(-1.0, -1.0, -0.5);
    glVertex3f(3.0, -1.0, -0.5);
    glVertex3f(-1.0, 3.0, -0.5);
    glEnd();
    // SAFETY: as above.
    unsafe { OSMesaGetDepthBuffer(c, &mut w, &mut h, &mut bpv, &mut p) };
    // SAFETY: as above.
    let depth = unsafe { std::slice::from_raw_parts(p as *const u32, (w * h) as usize) };
    let want = (0.25f64 * 16777215.0).round() as u32;
    assert!(depth.iter().all(|&d| ((d & 0x00ff_ffff) as i64 - want as i64).abs() <= 2), "depth after the triangle: {:08x}", depth[0]);
    release();

    // NULL context and a context without depth: GL_FALSE and zeroed outputs (as Mesa).
    // SAFETY: valid out-pointers.
    assert_eq!(unsafe { OSMesaGetDepthBuffer(null_mut(), &mut w, &mut h, &mut bpv, &mut p) }, FALSE);
    let nd = OSMesaCreateContextExt(OSMESA_BGRA, 0, 0, 0, null_mut());
    assert_eq!(OSMesaMakeCurrent(nd, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 4, 4), TRUE);
    w = 5;
    p = buf.as_mut_ptr().cast();
    // SAFETY: valid out-pointers.
    assert_eq!(unsafe { OSMesaGetDepthBuffer(nd, &mut w, &mut h, &mut bpv, &mut p) }, FALSE);
    assert_eq!((w, h, bpv, p), (0, 0, 0, null_mut()));
    // NULL out-pointers: no crash.
    // SAFETY: NULL is what is tested.
    unsafe { OSMesaGetDepthBuffer(c, null_mut(), null_mut(), null_mut(), null_mut()) };
    release();
    OSMesaDestroyContext(nd);
    OSMesaDestroyContext(c);
}

#[test]
fn color_buffer_access() {
    let c = OSMesaCreateContextExt(OSMESA_BGRA, 16, 0, 0, null_mut());
    let mut buf = vec![0u8; 6 * 5 * 4];
    assert_eq!(OSMesaMakeCurrent(c, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 6, 5), TRUE);
    glClearColor(1.0, 0.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    let (mut w, mut h, mut f) = (0, 0, 0);
    let mut p: *mut c_void = null_mut();
    // SAFETY: valid out-pointers.
    assert_eq!(unsafe { OSMesaGetColorBuffer(c, &mut w, &mut h, &mut f, &mut p) }, TRUE);
    assert_eq!((w, h, f), (6, 5, OSMESA_BGRA as c_int));
    assert_eq!(p, buf.as_mut_ptr().cast::<c_void>(), "OSMesaGetColorBuffer returns the caller's buffer");
    assert_eq!(&buf[..4], &[0, 0, 255, 255], "BGRA red");
    // SAFETY: NULL out-pointers and a NULL context are what is tested.
    unsafe {
        OSMesaGetColorBuffer(c, null_mut(), null_mut(), null_mut(), null_mut());
        assert_eq!(OSMesaGetColorBuffer(null_mut(), &mut w, &mut h, &mut f, &mut p), FALSE);
    }
    release();
    OSMesaDestroyContext(c);
}

#[test]
fn row_length_and_y_up_place_pixels_where_mesa_does() {
    // A 17 x 9 image in a buffer of 32-pixel rows; pixel (3, 1) red. Mesa puts
    // it at pixel offset 1 * 32 + 3 with Y_UP = 1 and 7 * 32 + 3 with Y_UP = 0,
    // and leaves the padding of each row alone.
    for y_up in [1, 0] {
        let c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, null_mut());
        let mut buf = vec![0xabu8; 32 * 9 * 4];
        assert_eq!(OSMesaMakeCurrent(c, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 17, 9), TRUE);
        OSMesaPixelStore(OSMESA_ROW_LENGTH, 32);
        OSMesaPixelStore(OSMESA_Y_UP, y_up);
        glClearColor(0.0, 0.0, 0.0, 0.0);
        glClear(GL_COLOR_BUFFER_BIT);
        set_pixel(3, 1, [1.0, 0.0, 0.0, 1.0]);
        glFinish();
        let red: Vec<usize> = (0..32 * 9).filter(|&i| buf[i * 4..i * 4 + 4] == [255, 0, 0, 255]).collect();
        let row = if y_up == 1 { 1 } else { 7 };
        assert_eq!(red, vec![row * 32 + 3], "Y_UP {y_up}: red pixel at buffer pixel offsets {red:?}");
        for r in 0..9 {
            for x in 0..32 {
                let px = &buf[(r * 32 + x) * 4..][..4];
                if x < 17 {
                    assert_ne!(px, [0xab; 4], "Y_UP {y_up}: pixel ({x}, row {r}) of the image not written");
                } else {
                    assert_eq!(px, [0xab; 4], "Y_UP {y_up}: row padding at ({x}, row {r}) was written");
                }
            }
        }
        // glReadPixels reads GL coordinates whatever the buffer layout.
        let mut px = [0u8; 4];
        // SAFETY: room for one RGBA pixel.
        unsafe { glReadPixels(3, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px.as_mut_ptr().cast()) };
        assert_eq!(px, [255, 0, 0, 255]);
        release();
        OSMesaDestroyContext(c);
    }
}

#[test]
fn every_format_lays_out_its_bytes() {
    // Clear colour (0.2, 0.4, 0.6, 0.8) = bytes 51, 102, 153, 204.
    let cases: [(u32, u32, &[u8]); 6] = [
        (OSMESA_RGBA, GL_UNSIGNED_BYTE, &[51, 102, 153, 204]),
        (OSMESA_BGRA, GL_UNSIGNED_BYTE, &[153, 102, 51, 204]),
        (OSMESA_ARGB, GL_UNSIGNED_BYTE, &[204, 51, 102, 153]),
        (OSMESA_RGB, GL_UNSIGNED_BYTE, &[51, 102, 153]),
        (OSMESA_BGR, GL_UNSIGNED_BYTE, &[153, 102, 51]),
        // 5-6-5: r 6, g 25, b 19 → 0x3333, native endian.
        (OSMESA_RGB_565, GL_UNSIGNED_SHORT_5_6_5, &0x3333u16.to_ne_bytes()),
    ];
    for (format, ty, want) in cases {
        let c = OSMesaCreateContextExt(format, 16, 0, 0, null_mut());
        let bpp = want.len();
        let mut buf = vec![0u8; 5 * 3 * bpp];
        assert_eq!(OSMesaMakeCurrent(c, buf.as_mut_ptr().cast(), ty, 5, 3), TRUE, "format 0x{format:x}");
        glClearColor(0.2, 0.4, 0.6, 0.8);
        glClear(GL_COLOR_BUFFER_BIT);
        glFinish();
        for (i, px) in buf.chunks(bpp).enumerate() {
            assert_eq!(px, want, "format 0x{format:x}: pixel {i}");
        }
        release();
        OSMesaDestroyContext(c);
    }
}

#[test]
fn the_image_replaces_what_the_buffer_held() {
    // As with Mesa's gallium OSMesa, the context renders into its own colour
    // buffer and writes the whole image into the caller's buffer: what the
    // buffer held when it was bound is not read.
    let c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, null_mut());
    let mut buf = vec![0u8; 4 * 4 * 4];
    buf[0..4].copy_from_slice(&[10, 20, 30, 40]);
    buf[(2 * 4 + 1) * 4..][..4].copy_from_slice(&[50, 60, 70, 80]);
    assert_eq!(OSMesaMakeCurrent(c, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 4, 4), TRUE);
    glClearColor(0.0, 0.0, 1.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    set_pixel(3, 3, [1.0, 1.0, 1.0, 1.0]);
    glFinish();
    assert_eq!(&buf[0..4], &[0, 0, 255, 255]);
    assert_eq!(&buf[(2 * 4 + 1) * 4..][..4], &[0, 0, 255, 255]);
    assert_eq!(&buf[(3 * 4 + 3) * 4..][..4], &[255, 255, 255, 255]);
    release();
    OSMesaDestroyContext(c);
}

// ---------------------------------------------------------------------------

fn proc_address(name: &str) -> *const c_void {
    let c = CString::new(name).unwrap();
    // SAFETY: a NUL-terminated name.
    unsafe { OSMesaGetProcAddress(c.as_ptr()) }
}

#[test]
fn get_proc_address_finds_gl_and_osmesa_functions() {
    assert!(!proc_address("glBegin").is_null(), "glBegin");
    assert!(!proc_address("OSMesaMakeCurrent").is_null(), "OSMesaMakeCurrent");
    assert!(!proc_address("OSMesaGetProcAddress").is_null(), "OSMesaGetProcAddress");
    assert!(proc_address("nonexistent").is_null(), "nonexistent");
    assert!(proc_address("").is_null(), "empty name");
    // Mesa hands out a dispatch stub for any gl* name; swgl only for real ones.
    assert!(proc_address("glNonexistentFunctionSWGL").is_null(), "glNonexistentFunctionSWGL");
    // SAFETY: NULL is what is tested.
    assert!(unsafe { OSMesaGetProcAddress(null::<c_char>()) }.is_null());
    // GLU is not part of OSMesa; if swgl answers, it must be the real gluSphere.
    let s = proc_address("gluSphere");
    assert!(s.is_null() || s == swgl::capi::glu::gluSphere as *const c_void, "gluSphere resolves to something else");

    // The pointers are the functions: draw through them.
    let c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, null_mut());
    let mut buf = vec![0u8; 4 * 4 * 4];
    assert_eq!(OSMesaMakeCurrent(c, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 4, 4), TRUE);
    type ClearColor = extern "C" fn(f32, f32, f32, f32);
    type Clear = extern "C" fn(u32);
    type Finish = extern "C" fn();
    type Current = extern "C" fn() -> *mut OsContext;
    let (cc, cl, fi, cur) = (proc_address("glClearColor"), proc_address("glClear"), proc_address("glFinish"), proc_address("OSMesaGetCurrentContext"));
    assert!(!cc.is_null() && !cl.is_null() && !fi.is_null() && !cur.is_null());
    // SAFETY: each pointer is the named function, whose C signature is the type here.
    unsafe {
        std::mem::transmute::<*const c_void, ClearColor>(cc)(0.0, 0.0, 1.0, 1.0);
        std::mem::transmute::<*const c_void, Clear>(cl)(GL_COLOR_BUFFER_BIT);
        std::mem::transmute::<*const c_void, Finish>(fi)();
        assert_eq!(std::mem::transmute::<*const c_void, Current>(cur)(), c);
    }
    assert_eq!(&buf[..4], &[0, 0, 255, 255]);
    release();
    OSMesaDestroyContext(c);
}

/// The gl*/OSMesa* functions libswgl.so exports (read with nm), or None when nm is unusable.
fn exported_gl_functions() -> Option<Vec<String>> {
    let exe = std::env::current_exe().ok()?;
    let deps = exe.parent()?;
    let lib = [deps.parent()?.join("libswgl.so"), deps.join("libswgl.so")].into_iter().find(|p| p.exists())?;
    let out = std::process::Command::new("nm").args(["-D", "--defined-only"]).arg(&lib).output().ok()?;
    if !out.status.success() {
        return None;
    }
    let mut names: Vec<String> = String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|l| {
            let f: Vec<&str> = l.split_whitespace().collect();
            (f.len() == 3 && f[1] == "T").then(|| f[2].split('@').next().unwrap_or(f[2]).to_string())
        })
        .filter(|n| (n.starts_with("gl") && !n.starts_with("glu")) || n.starts_with("OSMesa"))
        .collect();
    names.sort();
    names.dedup();
    Some(names)
}

#[test]
fn get_proc_address_knows_every_exported_gl_function() {
    // Including the ones the C layer defines through macros (vertex, colour,
    // normal, texture-coordinate, rect, matrix and glGet families).
    let names = match exported_gl_functions() {
        Some(n) => n,
        None => {
            eprintln!("note: nm or libswgl.so not available; checking a fixed list");
            [
                "glVertex2f", "glVertex3f", "glVertex3fv", "glVertex4d", "glColor3f", "glColor4ub", "glColor3fv", "glNormal3f",
                "glTexCoord2f", "glRectf", "glLoadMatrixf", "glMultMatrixd", "glLoadTransposeMatrixf", "glGetIntegerv",
                "glGetFloatv", "glGetDoublev", "glGetBooleanv", "glEdgeFlag", "glBegin", "glEnd",
            ]
            .iter()
            .map(|s| s.to_string())
            .collect()
        }
    };
    assert!(names.len() > 50, "only {} exported gl functions found", names.len());
    let missing: Vec<&String> = names.iter().filter(|n| proc_address(n).is_null()).collect();
    assert!(
        missing.is_empty(),
        "OSMesaGetProcAddress returns NULL for {} of {} exported functions, e.g. {:?}",
        missing.len(),
        names.len(),
        &missing[..missing.len().min(20)]
    );
}

// ---------------------------------------------------------------------------

/// Renders on one thread: clear to `bg`, a triangle in `fg` over the lower-left half.
fn render_and_check(w: i32, h: i32, bg: [u8; 4], fg: [u8; 4], rounds: usize, start: &std::sync::Barrier) {
    let c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, null_mut());
    assert!(!c.is_null());
    let mut buf = vec![0u8; (w * h * 4) as usize];
    assert_eq!(OSMesaMakeCurrent(c, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, w, h), TRUE);
    start.wait();
    let f = |v: u8| v as f32 / 255.0;
    for round in 0..rounds {
        glClearColor(f(bg[0]), f(bg[1]), f(bg[2]), f(bg[3]));
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glColor4ub(fg[0], fg[1], fg[2], fg[3]);
        glBegin(GL_TRIANGLES);
        glVertex2f(-1.0, -1.0);
        glVertex2f(1.0, -1.0);
        glVertex2f(-1.0, 1.0);
        glEnd();
        glFinish();
        assert_eq!(glGetError(), GL_NO_ERROR);
        assert_eq!(OSMesaGetCurrentContext(), c, "round {round}: the current context changed");
        for y in 0..h {
            for x in 0..w {
                // Pixel centres strictly below the diagonal x + y = w (w == h here) are inside.
                let (cx, cy) = (x as f32 + 0.5, y as f32 + 0.5);
                let t = cx / w as f32 + cy / h as f32;
                let want = if t < 0.999 {
                    fg
                } else if t > 1.001 {
                    bg
                } else {
                    continue;
                };
                let i = ((y * w + x) * 4) as usize;
                assert_eq!(&buf[i..i + 4], &want, "round {round}: {w}x{h} context, pixel ({x},{y})");
            }
        }
    }
    release();
    OSMesaDestroyContext(c);
}

#[test]
fn two_contexts_render_concurrently_on_two_threads() {
    let start = std::sync::Barrier::new(2);
    std::thread::scope(|s| {
        let a = s.spawn(|| render_and_check(48, 48, [255, 0, 0, 255], [0, 255, 0, 255], 150, &start));
        let b = s.spawn(|| render_and_check(37, 37, [0, 0, 255, 255], [255, 255, 0, 255], 150, &start));
        a.join().expect("thread A");
        b.join().expect("thread B");
    });
}

#[test]
fn a_context_current_on_another_thread_cannot_be_made_current() {
    let c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, null_mut()) as usize;
    let (to_b, from_a) = std::sync::mpsc::channel::<()>();
    let (to_a, from_b) = std::sync::mpsc::channel::<()>();
    std::thread::scope(|s| {
        s.spawn(move || {
            let mut buf = vec![0u8; 8 * 8 * 4];
            assert_eq!(OSMesaMakeCurrent(c as *mut OsContext, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 8, 8), TRUE);
            to_b.send(()).unwrap();
            from_b.recv().unwrap(); // B tried while A held it
            release();
            to_b.send(()).unwrap();
        });
        s.spawn(move || {
            let mut buf = vec![0u8; 8 * 8 * 4];
            from_a.recv().unwrap();
            assert_eq!(
                OSMesaMakeCurrent(c as *mut OsContext, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 8, 8),
                FALSE,
                "a context current on thread A was made current on thread B too"
            );
            assert!(OSMesaGetCurrentContext().is_null());
            to_a.send(()).unwrap();
            from_a.recv().unwrap(); // A released it
            assert_eq!(OSMesaMakeCurrent(c as *mut OsContext, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 8, 8), TRUE);
            release();
        });
    });
    OSMesaDestroyContext(c as *mut OsContext);
}

#[test]
fn destroying_the_current_context() {
    let c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, null_mut());
    let mut buf = vec![0u8; 4 * 4 * 4];
    assert_eq!(OSMesaMakeCurrent(c, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 4, 4), TRUE);
    glClearColor(1.0, 1.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    OSMesaDestroyContext(c);
    // As in Mesa: nothing is current afterwards.
    assert!(OSMesaGetCurrentContext().is_null());
    // GL calls now do nothing, and do not touch the freed context.
    glClearColor(0.0, 1.0, 1.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glVertex2f(0.0, 0.0);
    glEnd();
    assert_eq!(glGetError(), GL_NO_ERROR);
    assert_eq!(get(OSMESA_WIDTH), -7);
    release();
    // A new context works as usual.
    let d = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, null_mut());
    assert_eq!(OSMesaMakeCurrent(d, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 4, 4), TRUE);
    glClearColor(0.0, 0.0, 1.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    assert_eq!(&buf[..4], &[0, 0, 255, 255]);
    release();
    OSMesaDestroyContext(d);
}

#[test]
fn color_clamp_and_postprocess_are_harmless() {
    OSMesaColorClamp(1);
    OSMesaColorClamp(0);
    let c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, null_mut());
    let name = CString::new("pp_jimenezmlaa").unwrap();
    OSMesaPostprocess(c, name.as_ptr(), 1);
    OSMesaPostprocess(c, null(), 0);
    OSMesaPostprocess(null_mut(), null(), 0);
    OSMesaDestroyContext(c);
}
