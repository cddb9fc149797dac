//! The `glut*` C entry points: GLUT without a window system (headless).
//!
//! A window is an OSMesa context over an RGBA buffer of the window's size,
//! made current whenever GLUT calls one of the window's callbacks or the
//! program selects it with glutSetWindow. The main loop runs frames on a
//! virtual clock and writes each finished frame as a PNG (README.md, "GLUT
//! (headless)"); the pure parts (options, scripts, shapes) are in
//! [`crate::glut`].
//!
//! All state is in one thread-local [`RefCell`], borrowed only for short
//! stretches that never call the program: callbacks are copied out and called
//! after the borrow ends, so they may call any glut* function. Every entry
//! point runs under [`guard`]: a panic is reported on stderr and never
//! unwinds into C.

use super::osmesa::{self, OsContext};
use crate::glut::script::{Event, Key};
use crate::glut::{self as core, mode, Buffers, Headless, InitArgs};
use std::cell::RefCell;
use std::collections::HashSet;
use std::ffi::{c_char, c_double, c_float, c_int, c_uchar, c_uint, c_void, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};

type VoidCb = Option<extern "C" fn()>;
type IntCb = Option<extern "C" fn(c_int)>;
type Int2Cb = Option<extern "C" fn(c_int, c_int)>;
type Int3Cb = Option<extern "C" fn(c_int, c_int, c_int)>;
type Int4Cb = Option<extern "C" fn(c_int, c_int, c_int, c_int)>;
type KeyCb = Option<extern "C" fn(c_uchar, c_int, c_int)>;

const OSMESA_RGBA: u32 = 0x1908;
const OSMESA_RGB: u32 = 0x1907;
const GL_UNSIGNED_BYTE: u32 = 0x1401;

const GLUT_ACTION_EXIT: c_int = 0;
const GLUT_VISIBLE: c_int = 1;
const GLUT_FULLY_RETAINED: c_int = 1;

/// The callbacks of one window.
#[derive(Clone, Copy, Default)]
struct Callbacks {
    display: VoidCb,
    reshape: Int2Cb,
    keyboard: KeyCb,
    keyboard_up: KeyCb,
    special: Int3Cb,
    special_up: Int3Cb,
    mouse: Int4Cb,
    motion: Int2Cb,
    passive: Int2Cb,
    visibility: IntCb,
    window_status: IntCb,
    entry: IntCb,
    wheel: Int4Cb,
    position: Int2Cb,
    close: VoidCb,
}

struct Window {
    id: c_int,
    os: *mut OsContext,
    /// The OSMesa colour buffer (RGBA with GLUT_ALPHA, else RGB; bottom row
    /// first); never resized while bound.
    buf: Vec<u8>,
    /// The size `buf` holds (the window's size once a reshape is delivered).
    buf_size: (c_int, c_int),
    w: c_int,
    h: c_int,
    x: c_int,
    y: c_int,
    buffers: Buffers,
    title: String,
    cb: Callbacks,
    /// Reshape and visibility not yet delivered (a new or resized window).
    needs_reshape: bool,
    shown: bool,
    redisplay: bool,
    fullscreen: bool,
    /// The frame of this display was written (by glutSwapBuffers).
    frame_written: bool,
    data: *mut c_void,
    cursor: c_int,
    ignore_key_repeat: bool,
    menus: [c_int; 3],
}

struct Menu {
    id: c_int,
    callback: IntCb,
    entries: Vec<(String, c_int, bool)>,
    data: *mut c_void,
}

struct Timer {
    due: u64,
    seq: u64,
    callback: extern "C" fn(c_int),
    value: c_int,
}

#[derive(Default)]
struct Glut {
    initialized: bool,
    args: InitArgs,
    headless: Option<Headless>,
    init_size: (c_int, c_int),
    init_pos: (c_int, c_int),
    init_mode: u32,
    context_version: (c_int, c_int),
    context_flags: c_int,
    context_profile: c_int,
    windows: Vec<Window>,
    current: c_int,
    next_window: c_int,
    menus: Vec<Menu>,
    current_menu: c_int,
    next_menu: c_int,
    idle: VoidCb,
    menu_state: IntCb,
    timers: Vec<Timer>,
    timer_seq: u64,
    clock_ms: u64,
    /// The number of the next frame to display (0 = the first).
    frame: u64,
    script_pos: usize,
    /// `Some(bits)` while an input callback runs (glutGetModifiers).
    modifiers: Option<c_int>,
    mouse: (c_int, c_int),
    buttons_down: u32,
    leave: bool,
    in_main_loop: bool,
    action_on_close: c_int,
    options: Vec<(u32, c_int)>,
    key_repeat: c_int,
    warned: HashSet<&'static str>,
    output_note: bool,
}

thread_local! {
    static GLUT: RefCell<Glut> = RefCell::new(Glut {
        init_size: (300, 300),
        init_pos: (-1, -1),
        init_mode: mode::DEPTH,
        next_window: 1,
        next_menu: 1,
        context_version: (1, 0),
        key_repeat: 2,
        ..Glut::default()
    });
}

/// Runs `f` on the GLUT state. Never call the program from `f`.
fn with<R>(f: impl FnOnce(&mut Glut) -> R) -> R {
    GLUT.with(|g| f(&mut g.borrow_mut()))
}

/// Runs an entry point's body; a panic is reported and `default` returned.
fn guard<R, F: FnOnce() -> R>(default: R, f: F) -> R {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or_else(|payload| {
        super::report_panic(std::any::type_name::<F>(), &*payload, "");
        default
    })
}

fn warn(msg: &str) {
    eprintln!("swgl glut: {msg}");
}

/// freeglut's fatal error: a message and exit(1).
fn fatal(msg: &str) -> ! {
    eprintln!("swgl glut: ERROR: {msg}");
    std::process::exit(1);
}

/// Prints once per function that `name` is not implemented in swgl.
fn not_implemented(name: &'static str) {
    if with(|g| g.warned.insert(name)) {
        warn(&format!("{name} is not implemented (headless GLUT); the call does nothing"));
    }
}

fn require_init(name: &str) {
    if !with(|g| g.initialized) {
        fatal(&format!("function <{name}> called without first calling 'glutInit'."));
    }
}

fn cstr(p: *const c_char) -> String {
    if p.is_null() {
        return String::new();
    }
    // SAFETY: a non-null string argument of the GLUT API is NUL-terminated.
    unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
}

impl Glut {
    fn win(&mut self, id: c_int) -> Option<&mut Window> {
        self.windows.iter_mut().find(|w| w.id == id)
    }
    fn cur(&mut self) -> Option<&mut Window> {
        let id = self.current;
        self.win(id)
    }
}

/// Makes window `id` current (its OSMesa context and buffer); false if it does not exist.
fn make_current(id: c_int) -> bool {
    let target = with(|g| {
        g.win(id).map(|w| (w.os, w.buf.as_mut_ptr(), w.buf_size.0, w.buf_size.1))
    });
    let Some((os, buf, w, h)) = target else { return false };
    with(|g| g.current = id);
    if osmesa::OSMesaGetCurrentContext() != os {
        // SAFETY: `os` is a live context owned by the window and `buf` holds
        // w x h RGBA pixels; the window keeps both until it unbinds them.
        unsafe { osmesa::OSMesaMakeCurrent(os, buf.cast(), GL_UNSIGNED_BYTE, w, h) };
    }
    true
}

fn destroy_window(id: c_int) {
    let win = with(|g| {
        let i = g.windows.iter().position(|w| w.id == id)?;
        if g.current == id {
            g.current = 0;
        }
        Some(g.windows.remove(i))
    });
    if let Some(w) = win {
        if osmesa::OSMesaGetCurrentContext() == w.os {
            super::gl::glFinish();
            // SAFETY: unbinding (NULL context and buffer) is always valid.
            unsafe { osmesa::OSMesaMakeCurrent(std::ptr::null_mut(), std::ptr::null_mut(), 0, 0, 0) };
        }
        // SAFETY: `w.os` came from OSMesaCreateContextExt and is destroyed once.
        unsafe { osmesa::OSMesaDestroyContext(w.os) };
        drop(w.buf);
    }
}

fn destroy_all() {
    let ids: Vec<c_int> = with(|g| g.windows.iter().map(|w| w.id).collect());
    for id in ids {
        destroy_window(id);
    }
}

/// The end of the program's frames: contexts destroyed, then exit(0) — or,
/// inside glutMainLoop with GLUT_ACTION_ON_WINDOW_CLOSE set to return, back
/// to the program.
fn finish() {
    destroy_all();
    let (in_loop, action) = with(|g| (g.in_main_loop, g.action_on_close));
    if in_loop && action != GLUT_ACTION_EXIT {
        with(|g| g.leave = true);
        return;
    }
    std::process::exit(0);
}

/// Writes the current window's image as the frame being displayed.
fn write_frame(id: c_int) {
    let info = with(|g| {
        let frame = g.frame;
        let out = g.headless.as_ref().and_then(|h| h.output.clone());
        if out.is_none() && !g.output_note {
            g.output_note = true;
            warn("SWGL_OUTPUT is not set: frames are not written");
        }
        let w = g.win(id)?;
        if w.frame_written {
            return None;
        }
        w.frame_written = true;
        Some((out?, frame))
    });
    let Some((pattern, frame)) = info else { return };
    super::gl::glFinish();
    let (data, w, h, alpha) = match with(|g| g.win(id).map(|w| (w.buf.clone(), w.w as usize, w.h as usize, w.buffers.alpha))) {
        Some(v) => v,
        None => return,
    };
    let channels = if alpha { 4 } else { 3 };
    let mut img = Vec::with_capacity(w * h * channels);
    for row in data.chunks_exact(w * channels).rev() {
        img.extend_from_slice(row);
    }
    let path = core::frame_path(&pattern, frame, id);
    let color = if alpha { image::ExtendedColorType::Rgba8 } else { image::ExtendedColorType::Rgb8 };
    if let Err(e) = image::save_buffer(&path, &img, w as u32, h as u32, color) {
        warn(&format!("cannot write {path}: {e}"));
    }
}

// ------------------------------------------------------------------ init

/// glutInit: parses and removes GLUT's options from argc/argv, reads the headless settings.
#[no_mangle]
pub unsafe extern "C" fn glutInit(pargc: *mut c_int, argv: *mut *mut c_char) {
    guard((), || {
        if with(|g| g.initialized) {
            fatal("illegal glutInit() reinitialization attempt");
        }
        let argc = if pargc.is_null() {
            0
        } else {
            // SAFETY: a non-null pargc points to the program's argc.
            unsafe { *pargc }.max(0) as usize
        };
        let mut args = Vec::with_capacity(argc);
        if !argv.is_null() {
            for i in 0..argc {
                // SAFETY: argv holds argc entries (C's main contract).
                args.push(cstr(unsafe { *argv.add(i) }));
            }
        }
        let parsed = core::parse_args(&args);
        if !argv.is_null() && !pargc.is_null() && argc > 0 {
            // SAFETY: as above; only the argc entries are touched. As freeglut
            // does (measured), removed entries become NULL and the kept ones
            // move forward; the slots after the new argc keep what they held.
            unsafe {
                let kept: Vec<*mut c_char> = parsed.kept.iter().map(|&i| *argv.add(i)).collect();
                for i in 0..argc {
                    if !parsed.kept.contains(&i) {
                        *argv.add(i) = std::ptr::null_mut();
                    }
                }
                for (k, p) in kept.iter().enumerate() {
                    *argv.add(k) = *p;
                }
                *pargc = kept.len() as c_int;
            }
        }
        for w in &parsed.warnings {
            warn(w);
        }
        let headless = Headless::from_vars(|k| std::env::var(k).ok());
        for w in &headless.warnings {
            warn(w);
        }
        with(|g| {
            if let Some(geo) = parsed.geometry {
                if let Some(s) = geo.size {
                    g.init_size = s;
                }
                if let Some(p) = geo.pos {
                    g.init_pos = p;
                }
            }
            g.args = parsed;
            g.headless = Some(headless);
            g.initialized = true;
        });
    })
}

/// glutInitWindowSize.
#[no_mangle]
pub extern "C" fn glutInitWindowSize(width: c_int, height: c_int) {
    guard((), || with(|g| g.init_size = (width, height)))
}

/// glutInitWindowPosition.
#[no_mangle]
pub extern "C" fn glutInitWindowPosition(x: c_int, y: c_int) {
    guard((), || with(|g| g.init_pos = (x, y)))
}

/// glutInitDisplayMode.
#[no_mangle]
pub extern "C" fn glutInitDisplayMode(display_mode: c_uint) {
    guard((), || with(|g| g.init_mode = display_mode))
}

/// glutInitContextVersion (stored; contexts are OpenGL 1.5).
#[no_mangle]
pub extern "C" fn glutInitContextVersion(major: c_int, minor: c_int) {
    guard((), || with(|g| g.context_version = (major, minor)))
}

/// glutInitContextFlags (stored).
#[no_mangle]
pub extern "C" fn glutInitContextFlags(flags: c_int) {
    guard((), || with(|g| g.context_flags = flags))
}

/// glutInitContextProfile (stored).
#[no_mangle]
pub extern "C" fn glutInitContextProfile(profile: c_int) {
    guard((), || with(|g| g.context_profile = profile))
}

// ---------------------------------------------------------------- windows

/// glutCreateWindow: an OSMesa context and buffer of the initial size, made current.
#[no_mangle]
pub extern "C" fn glutCreateWindow(title: *const c_char) -> c_int {
    guard(0, || {
        require_init("glutCreateWindow");
        let (size, pos, m) = with(|g| (g.init_size, g.init_pos, g.init_mode));
        if !core::mode_possible(m) {
            fatal("visual with necessary capabilities not found (colour index, stereo and luminance windows are not supported)");
        }
        let b = Buffers::for_mode(m);
        let (w, h) = (size.0.clamp(1, osmesa::MAX_SIZE), size.1.clamp(1, osmesa::MAX_SIZE));
        // Without GLUT_ALPHA the window has no alpha bits (alpha reads as 1), as on X.
        let format = if b.alpha { OSMESA_RGBA } else { OSMESA_RGB };
        let os = osmesa::OSMesaCreateContextExt(format, b.depth as c_int, b.stencil as c_int, b.accum as c_int, std::ptr::null_mut());
        if os.is_null() {
            fatal("cannot create an OSMesa context for the window");
        }
        let id = with(|g| {
            let id = g.next_window;
            g.next_window += 1;
            g.windows.push(Window {
                id,
                os,
                buf: match crate::framebuffer::try_filled(0, w as usize * h as usize * b.bytes_per_pixel()) {
                    Some(v) => v,
                    None => fatal(&format!("no memory for a {w}x{h} window")),
                },
                buf_size: (w, h),
                w,
                h,
                x: pos.0.max(0),
                y: pos.1.max(0),
                buffers: b,
                title: cstr(title),
                cb: Callbacks::default(),
                needs_reshape: true,
                shown: false,
                redisplay: true,
                fullscreen: false,
                frame_written: false,
                data: std::ptr::null_mut(),
                cursor: 0,
                ignore_key_repeat: false,
                menus: [0; 3],
            });
            id
        });
        make_current(id);
        id
    })
}

/// glutCreateSubWindow (not implemented: returns 0).
#[no_mangle]
pub extern "C" fn glutCreateSubWindow(_window: c_int, _x: c_int, _y: c_int, _w: c_int, _h: c_int) -> c_int {
    guard(0, || {
        not_implemented("glutCreateSubWindow");
        0
    })
}

/// glutDestroyWindow.
#[no_mangle]
pub extern "C" fn glutDestroyWindow(window: c_int) {
    guard((), || destroy_window(window))
}

/// glutSetWindow: makes the window current (its context too).
#[no_mangle]
pub extern "C" fn glutSetWindow(window: c_int) {
    guard((), || {
        if !make_current(window) {
            warn(&format!("glutSetWindow: window ID {window} not found"));
        }
    })
}

/// glutGetWindow: the current window's id, 0 if none.
#[no_mangle]
pub extern "C" fn glutGetWindow() -> c_int {
    guard(0, || with(|g| g.current))
}

/// glutSetWindowTitle (stored).
#[no_mangle]
pub extern "C" fn glutSetWindowTitle(title: *const c_char) {
    guard((), || {
        let t = cstr(title);
        with(|g| {
            if let Some(w) = g.cur() {
                w.title = t;
            }
        })
    })
}

/// glutSetIconTitle (accepted; there is no icon).
#[no_mangle]
pub extern "C" fn glutSetIconTitle(_title: *const c_char) {}

/// glutReshapeWindow: the new size takes effect before the next frame (reshape, then display).
#[no_mangle]
pub extern "C" fn glutReshapeWindow(width: c_int, height: c_int) {
    guard((), || {
        with(|g| {
            if let Some(w) = g.cur() {
                w.fullscreen = false;
                resize(w, width, height);
            }
        })
    })
}

/// Changes a window's size (the buffer is reallocated at the next frame).
fn resize(w: &mut Window, width: c_int, height: c_int) {
    let (width, height) = (width.clamp(1, osmesa::MAX_SIZE), height.clamp(1, osmesa::MAX_SIZE));
    if (width, height) != (w.w, w.h) {
        w.w = width;
        w.h = height;
        w.needs_reshape = true;
        w.redisplay = true;
    }
}

/// glutPositionWindow (stored; glutGet reports it).
#[no_mangle]
pub extern "C" fn glutPositionWindow(x: c_int, y: c_int) {
    guard((), || {
        with(|g| {
            if let Some(w) = g.cur() {
                w.fullscreen = false;
                w.x = x;
                w.y = y;
            }
        })
    })
}

/// glutFullScreen: the window takes the screen's size (1920 x 1080) at the next frame.
#[no_mangle]
pub extern "C" fn glutFullScreen() {
    guard((), || {
        with(|g| {
            if let Some(w) = g.cur() {
                w.fullscreen = true;
                w.x = 0;
                w.y = 0;
                resize(w, SCREEN.0, SCREEN.1);
            }
        })
    })
}

/// glutFullScreenToggle.
#[no_mangle]
pub extern "C" fn glutFullScreenToggle() {
    guard((), || {
        if with(|g| g.cur().map(|w| w.fullscreen)) == Some(true) {
            glutLeaveFullScreen();
        } else {
            glutFullScreen();
        }
    })
}

/// glutLeaveFullScreen: back to the initial window size.
#[no_mangle]
pub extern "C" fn glutLeaveFullScreen() {
    guard((), || {
        with(|g| {
            let size = g.init_size;
            if let Some(w) = g.cur().filter(|w| w.fullscreen) {
                w.fullscreen = false;
                resize(w, size.0, size.1);
            }
        })
    })
}

/// The screen headless windows live on.
const SCREEN: (c_int, c_int) = (1920, 1080);

macro_rules! accepted {
    ($($(#[$m:meta])* fn $name:ident($($a:ident: $t:ty),*);)*) => {$(
        $(#[$m])*
        #[no_mangle]
        pub extern "C" fn $name($($a: $t),*) {}
    )*};
}

accepted! {
    /// glutShowWindow (headless windows are always shown).
    fn glutShowWindow();
    /// glutHideWindow (accepted).
    fn glutHideWindow();
    /// glutIconifyWindow (accepted).
    fn glutIconifyWindow();
    /// glutPushWindow (accepted).
    fn glutPushWindow();
    /// glutPopWindow (accepted).
    fn glutPopWindow();
    /// glutWarpPointer (accepted; the pointer is scripted by SWGL_MOUSE).
    fn glutWarpPointer(_x: c_int, _y: c_int);
    /// glutSetMenuFont (accepted; menus are never shown).
    fn glutSetMenuFont(_menu: c_int, _font: *mut c_void);
    /// glutSetKeyRepeat (accepted; scripted keys do not repeat).
    fn glutSetKeyRepeat(_mode: c_int);
}

/// glutSetCursor (stored: GLUT_WINDOW_CURSOR).
#[no_mangle]
pub extern "C" fn glutSetCursor(cursor: c_int) {
    guard((), || {
        with(|g| {
            if let Some(w) = g.cur() {
                w.cursor = cursor;
            }
        })
    })
}

/// glutIgnoreKeyRepeat (stored: GLUT_DEVICE_IGNORE_KEY_REPEAT).
#[no_mangle]
pub extern "C" fn glutIgnoreKeyRepeat(ignore: c_int) {
    guard((), || {
        with(|g| {
            if let Some(w) = g.cur() {
                w.ignore_key_repeat = ignore != 0;
            }
        })
    })
}

/// glutPostRedisplay: the current window is displayed in the next frame.
#[no_mangle]
pub extern "C" fn glutPostRedisplay() {
    guard((), || {
        with(|g| {
            if let Some(w) = g.cur() {
                w.redisplay = true;
            }
        })
    })
}

/// glutPostWindowRedisplay.
#[no_mangle]
pub extern "C" fn glutPostWindowRedisplay(window: c_int) {
    guard((), || {
        with(|g| {
            if let Some(w) = g.win(window) {
                w.redisplay = true;
            }
        })
    })
}

/// glutSwapBuffers: finishes the frame; in headless mode it is written as PNG.
#[no_mangle]
pub extern "C" fn glutSwapBuffers() {
    guard((), || {
        let id = with(|g| g.current);
        if id == 0 {
            return;
        }
        super::gl::glFlush();
        write_frame(id);
    })
}

/// glutSetWindowData.
#[no_mangle]
pub extern "C" fn glutSetWindowData(data: *mut c_void) {
    guard((), || {
        with(|g| {
            if let Some(w) = g.cur() {
                w.data = data;
            }
        })
    })
}

/// glutGetWindowData.
#[no_mangle]
pub extern "C" fn glutGetWindowData() -> *mut c_void {
    guard(std::ptr::null_mut(), || with(|g| g.cur().map_or(std::ptr::null_mut(), |w| w.data)))
}

// -------------------------------------------------------------- callbacks

macro_rules! window_callbacks {
    ($($(#[$m:meta])* fn $name:ident($field:ident: $t:ty);)*) => {$(
        $(#[$m])*
        #[no_mangle]
        pub extern "C" fn $name(callback: $t) {
            guard((), || with(|g| {
                if let Some(w) = g.cur() {
                    w.cb.$field = callback;
                }
            }))
        }
    )*};
}

window_callbacks! {
    /// glutDisplayFunc.
    fn glutDisplayFunc(display: VoidCb);
    /// glutReshapeFunc (none: glViewport(0, 0, w, h)).
    fn glutReshapeFunc(reshape: Int2Cb);
    /// glutKeyboardFunc.
    fn glutKeyboardFunc(keyboard: KeyCb);
    /// glutKeyboardUpFunc.
    fn glutKeyboardUpFunc(keyboard_up: KeyCb);
    /// glutSpecialFunc.
    fn glutSpecialFunc(special: Int3Cb);
    /// glutSpecialUpFunc.
    fn glutSpecialUpFunc(special_up: Int3Cb);
    /// glutMouseFunc.
    fn glutMouseFunc(mouse: Int4Cb);
    /// glutMotionFunc.
    fn glutMotionFunc(motion: Int2Cb);
    /// glutPassiveMotionFunc.
    fn glutPassiveMotionFunc(passive: Int2Cb);
    /// glutVisibilityFunc.
    fn glutVisibilityFunc(visibility: IntCb);
    /// glutWindowStatusFunc.
    fn glutWindowStatusFunc(window_status: IntCb);
    /// glutEntryFunc.
    fn glutEntryFunc(entry: IntCb);
    /// glutMouseWheelFunc.
    fn glutMouseWheelFunc(wheel: Int4Cb);
    /// glutPositionFunc.
    fn glutPositionFunc(position: Int2Cb);
    /// glutCloseFunc.
    fn glutCloseFunc(close: VoidCb);
    /// glutWMCloseFunc (freeglut's older name of glutCloseFunc).
    fn glutWMCloseFunc(close: VoidCb);
}

accepted! {
    /// glutMenuDestroyFunc (accepted).
    fn glutMenuDestroyFunc(_cb: VoidCb);
    /// glutOverlayDisplayFunc (accepted; there are no overlays).
    fn glutOverlayDisplayFunc(_cb: VoidCb);
    /// glutJoystickFunc (accepted; there is no joystick).
    fn glutJoystickFunc(_cb: Option<extern "C" fn(c_uint, c_int, c_int, c_int)>, _poll: c_int);
    /// glutSpaceballMotionFunc (accepted; there is no spaceball).
    fn glutSpaceballMotionFunc(_cb: Int3Cb);
    /// glutSpaceballRotateFunc (accepted).
    fn glutSpaceballRotateFunc(_cb: Int3Cb);
    /// glutSpaceballButtonFunc (accepted).
    fn glutSpaceballButtonFunc(_cb: Int2Cb);
    /// glutButtonBoxFunc (accepted; there is no button box).
    fn glutButtonBoxFunc(_cb: Int2Cb);
    /// glutDialsFunc (accepted; there are no dials).
    fn glutDialsFunc(_cb: Int2Cb);
    /// glutTabletMotionFunc (accepted; there is no tablet).
    fn glutTabletMotionFunc(_cb: Int2Cb);
    /// glutTabletButtonFunc (accepted).
    fn glutTabletButtonFunc(_cb: Int4Cb);
    /// glutMenuStatusFunc (accepted; menus are never shown).
    fn glutMenuStatusFunc(_cb: Int3Cb);
}

/// glutMenuStateFunc (stored; menus are never shown, so it is never called).
#[no_mangle]
pub extern "C" fn glutMenuStateFunc(callback: IntCb) {
    guard((), || with(|g| g.menu_state = callback))
}

/// glutIdleFunc.
#[no_mangle]
pub extern "C" fn glutIdleFunc(callback: VoidCb) {
    guard((), || with(|g| g.idle = callback))
}

/// glutTimerFunc: `callback(value)` once the virtual clock has advanced `time` ms.
#[no_mangle]
pub extern "C" fn glutTimerFunc(time: c_uint, callback: IntCb, value: c_int) {
    guard((), || {
        let Some(callback) = callback else { return };
        with(|g| {
            g.timer_seq += 1;
            let t = Timer { due: g.clock_ms + u64::from(time), seq: g.timer_seq, callback, value };
            g.timers.push(t);
        })
    })
}

// -------------------------------------------------------------- main loop

/// Runs `f` with window `id` current (skipped if it no longer exists).
fn on_window(id: c_int, f: impl FnOnce()) {
    if make_current(id) {
        f();
    }
}

fn callbacks(id: c_int) -> Option<Callbacks> {
    with(|g| g.win(id).map(|w| w.cb))
}

/// Delivers a pending reshape (buffer reallocated) and the first visibility.
fn deliver_reshape(id: c_int) {
    let pending = with(|g| {
        let w = g.win(id)?;
        if !w.needs_reshape {
            return None;
        }
        w.needs_reshape = false;
        let first = !w.shown;
        w.shown = true;
        if (w.w, w.h) != w.buf_size {
            let len = w.w as usize * w.h as usize * w.buffers.bytes_per_pixel();
            let Some(mut buf) = crate::framebuffer::try_filled(0, len) else {
                warn(&format!("no memory for a {}x{} window: the window keeps its size", w.w, w.h));
                (w.w, w.h) = w.buf_size;
                return None;
            };
            if osmesa::OSMesaGetCurrentContext() == w.os {
                // SAFETY: `w.os` is live and `buf` holds w x h pixels of the window's format.
                if unsafe { osmesa::OSMesaMakeCurrent(w.os, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, w.w, w.h) } == 0 {
                    // No memory for the context's planes: it stays bound to the old buffer.
                    warn(&format!("no memory for a {}x{} window: the window keeps its size", w.w, w.h));
                    (w.w, w.h) = w.buf_size;
                    return None;
                }
            }
            // The old buffer is no longer bound (or never was).
            w.buf = buf;
            w.buf_size = (w.w, w.h);
        }
        Some((w.w, w.h, first, w.cb))
    });
    let Some((w, h, first, cb)) = pending else { return };
    on_window(id, || {
        match cb.reshape {
            Some(f) => f(w, h),
            None => super::gl::glViewport(0, 0, w, h),
        }
        if first {
            if let Some(f) = cb.window_status {
                f(GLUT_FULLY_RETAINED);
            } else if let Some(f) = cb.visibility {
                f(GLUT_VISIBLE);
            }
        }
    });
}

/// The window input goes to: the current one, or the first.
fn input_window() -> Option<c_int> {
    with(|g| {
        let cur = g.current;
        if g.win(cur).is_some() {
            Some(cur)
        } else {
            g.windows.first().map(|w| w.id)
        }
    })
}

fn deliver_event(ev: Event) {
    let Some(id) = input_window() else { return };
    let Some(cb) = callbacks(id) else { return };
    let (mx, my) = with(|g| g.mouse);
    let set_mods = |m: Option<c_int>| with(|g| g.modifiers = m);
    on_window(id, || match ev {
        Event::Key { key, down, modifiers } => {
            set_mods(Some(modifiers));
            match key {
                Key::Char(c) => {
                    if let Some(f) = if down { cb.keyboard } else { cb.keyboard_up } {
                        f(c, mx, my);
                    }
                }
                Key::Special(k) => {
                    if let Some(f) = if down { cb.special } else { cb.special_up } {
                        f(k, mx, my);
                    }
                }
            }
            set_mods(None);
        }
        Event::Mouse { button, down, x, y } => {
            with(|g| {
                g.mouse = (x, y);
                let bit = 1u32.checked_shl(button as u32).unwrap_or(0);
                if down {
                    g.buttons_down |= bit;
                } else {
                    g.buttons_down &= !bit;
                }
            });
            set_mods(Some(0));
            if (button == 3 || button == 4) && cb.wheel.is_some() {
                if down {
                    if let Some(f) = cb.wheel {
                        f(0, if button == 3 { 1 } else { -1 }, x, y);
                    }
                }
            } else if let Some(f) = cb.mouse {
                f(button, if down { 0 } else { 1 }, x, y);
            }
            set_mods(None);
        }
        Event::Motion { x, y } => {
            let held = with(|g| {
                g.mouse = (x, y);
                g.buttons_down != 0
            });
            if let Some(f) = if held { cb.motion } else { cb.passive } {
                f(x, y);
            }
        }
        Event::Entry(entered) => {
            if let Some(f) = cb.entry {
                f(entered as c_int);
            }
        }
    });
}

/// One turn of the loop, in freeglut's order (measured): pending reshapes and
/// visibility, input scripted for this frame, due timers, the display of every
/// window (each frame counts as posted), then the frame count.
fn iteration() {
    // Pending reshapes (and a new window's visibility) come first, as freeglut
    // delivers them before timers and display.
    let ids: Vec<c_int> = with(|g| g.windows.iter().map(|w| w.id).collect());
    for &id in &ids {
        deliver_reshape(id);
    }
    // Scripted input for this frame.
    loop {
        let ev = with(|g| {
            let frame = g.frame;
            let pos = g.script_pos;
            let h = g.headless.as_ref()?;
            let s = h.script.get(pos).filter(|s| s.frame <= frame)?;
            let ev = s.event;
            g.script_pos += 1;
            Some(ev)
        });
        match ev {
            Some(ev) => deliver_event(ev),
            None => break,
        }
    }
    // Timers due on the virtual clock, earliest first (those added now wait).
    let last_seq = with(|g| g.timer_seq);
    loop {
        let t = with(|g| {
            let now = g.clock_ms;
            let i = g
                .timers
                .iter()
                .enumerate()
                .filter(|(_, t)| t.due <= now && t.seq <= last_seq)
                .min_by_key(|(_, t)| (t.due, t.seq))
                .map(|(i, _)| i)?;
            Some(g.timers.remove(i))
        });
        match t {
            Some(t) => (t.callback)(t.value),
            None => break,
        }
    }
    // Reshapes asked for by input or timer callbacks.
    let ids: Vec<c_int> = with(|g| g.windows.iter().map(|w| w.id).collect());
    for &id in &ids {
        deliver_reshape(id);
    }
    // Display.
    let mut displayed = false;
    for &id in &ids {
        let cb = with(|g| {
            let w = g.win(id)?;
            w.redisplay = false;
            w.frame_written = false;
            Some(w.cb.display)
        });
        let Some(display) = cb else { continue };
        let Some(display) = display else {
            fatal(&format!("no display callback registered for window {id}"));
        };
        on_window(id, || {
            display();
            // A single-buffered window's frame ends with its display callback;
            // a double-buffered one that never swapped is written here too.
            write_frame(id);
        });
        displayed = true;
    }
    if displayed {
        let done = with(|g| {
            g.frame += 1;
            g.frame >= g.headless.as_ref().map_or(1, |h| h.frames)
        });
        if done {
            finish();
        }
    }
}

fn advance_clock() {
    with(|g| g.clock_ms += g.headless.as_ref().map_or(40, |h| h.frame_ms));
}

/// glutMainLoop: frames until SWGL_FRAMES are written or glutLeaveMainLoop;
/// then the windows are destroyed and the program exits (exit(0)), unless
/// GLUT_ACTION_ON_WINDOW_CLOSE says to return.
#[no_mangle]
pub extern "C" fn glutMainLoop() {
    guard((), || {
        require_init("glutMainLoop");
        if with(|g| g.windows.is_empty()) {
            fatal("glutMainLoop called with no window created");
        }
        with(|g| {
            g.in_main_loop = true;
            g.leave = false;
        });
        loop {
            iteration();
            if with(|g| g.leave) {
                break;
            }
            if with(|g| g.windows.is_empty()) {
                break;
            }
            if let Some(idle) = with(|g| g.idle) {
                if let Some(id) = input_window() {
                    make_current(id);
                }
                idle();
            }
            advance_clock();
            if with(|g| g.leave) {
                break;
            }
        }
        with(|g| g.in_main_loop = false);
        let action = with(|g| g.action_on_close);
        destroy_all();
        if action == GLUT_ACTION_EXIT {
            std::process::exit(0);
        }
    })
}

/// glutMainLoopEvent: one frame's turn of the loop (no idle callback).
#[no_mangle]
pub extern "C" fn glutMainLoopEvent() {
    guard((), || {
        require_init("glutMainLoopEvent");
        iteration();
        advance_clock();
    })
}

/// glutLeaveMainLoop: glutMainLoop ends after this turn.
#[no_mangle]
pub extern "C" fn glutLeaveMainLoop() {
    guard((), || with(|g| g.leave = true))
}

/// glutExit: destroys every window and forgets glutInit.
#[no_mangle]
pub extern "C" fn glutExit() {
    guard((), || {
        destroy_all();
        with(|g| {
            g.initialized = false;
            g.leave = true;
        })
    })
}

// ------------------------------------------------------------------ state

const GLUT_VERSION_VALUE: c_int = 30400;

/// glutGet.
#[no_mangle]
pub extern "C" fn glutGet(query: c_uint) -> c_int {
    guard(-1, || {
        let r = with(|g| {
            let init_mode = g.init_mode;
            let clock = g.clock_ms as c_int;
            let initialized = g.initialized as c_int;
            let (isz, ipos, action) = (g.init_size, g.init_pos, g.action_on_close);
            let opt = |g: &Glut, o: u32, d: c_int| g.options.iter().rev().find(|(k, _)| *k == o).map_or(d, |(_, v)| *v);
            let v = match query {
                0x01F4 => ipos.0,
                0x01F5 => ipos.1,
                0x01F6 => isz.0,
                0x01F7 => isz.1,
                0x01F8 => init_mode as c_int,
                0x02BC => clock,
                0x007C => initialized,
                0x00C8 => SCREEN.0,
                0x00C9 => SCREEN.1,
                0x00CA => 508,
                0x00CB => 286,
                0x0190 => core::mode_possible(init_mode) as c_int,
                0x01F9 => action,
                0x01FC => GLUT_VERSION_VALUE,
                0x01FD => opt(g, 0x01FD, 0),
                0x01FE => opt(g, 0x01FE, 2),
                0x0200 => g.context_version.0,
                0x0201 => g.context_version.1,
                0x0202 => g.context_flags,
                0x0203 => g.context_profile,
                0x0204..=0x0207 => opt(g, query, 0),
                0x012C => {
                    let m = g.current_menu;
                    g.menus.iter().find(|x| x.id == m).map_or(0, |x| x.entries.len() as c_int)
                }
                0x01FA | 0x01FB => 0,
                0x0064..=0x007D => {
                    let Some(w) = g.cur() else { return Some(0) };
                    let b = w.buffers;
                    match query {
                        0x0064 => w.x,
                        0x0065 => w.y,
                        0x0066 => w.w,
                        0x0067 => w.h,
                        0x0068 => if b.alpha { 32 } else { 24 },
                        0x0069 => b.stencil as c_int,
                        0x006A => b.depth as c_int,
                        0x006B..=0x006D => 8,
                        0x006E => if b.alpha { 8 } else { 0 },
                        0x006F..=0x0071 => b.accum as c_int,
                        0x0072 => if b.alpha { b.accum as c_int } else { 0 },
                        0x0073 => b.double as c_int,
                        0x0074 => 1,
                        0x007A => w.cursor,
                        0x007C => initialized,
                        0x007B => 0,
                        _ => 0, // parent, children, colormap, samples, stereo, sRGB
                    }
                }
                _ => return None,
            };
            Some(v)
        });
        r.unwrap_or_else(|| {
            warn(&format!("glutGet(): missing enum handle {query}"));
            -1
        })
    })
}

/// glutDeviceGet: a keyboard and a three-button mouse, nothing else.
#[no_mangle]
pub extern "C" fn glutDeviceGet(query: c_uint) -> c_int {
    guard(-1, || {
        let v = match query {
            0x0258 | 0x0259 => 1,
            0x025D => 3,
            0x025A..=0x025C | 0x025E..=0x0261 | 0x0264..=0x0268 => 0,
            0x0262 => with(|g| g.cur().is_some_and(|w| w.ignore_key_repeat) as c_int),
            0x0263 => with(|g| g.key_repeat),
            _ => {
                warn(&format!("glutDeviceGet(): missing enum handle {query}"));
                -1
            }
        };
        v
    })
}

/// glutGetModifiers: GLUT_ACTIVE_* of the event being delivered.
#[no_mangle]
pub extern "C" fn glutGetModifiers() -> c_int {
    guard(0, || {
        with(|g| g.modifiers).unwrap_or_else(|| {
            warn("glutGetModifiers() called outside an input callback");
            0
        })
    })
}

/// glutLayerGet: no overlays (GLUT_NORMAL layer in use, nothing damaged).
#[no_mangle]
pub extern "C" fn glutLayerGet(query: c_uint) -> c_int {
    guard(-1, || match query {
        0x0320 | 0x0322 | 0x0325 => 0,
        0x0321 => 0,
        0x0323 => -1,
        0x0324 => 0,
        _ => {
            warn(&format!("glutLayerGet(): missing enum handle {query}"));
            -1
        }
    })
}

/// glutSetOption.
#[no_mangle]
pub extern "C" fn glutSetOption(option: c_uint, value: c_int) {
    guard((), || {
        with(|g| match option {
            0x01F6 => g.init_size.0 = value,
            0x01F7 => g.init_size.1 = value,
            0x01F4 => g.init_pos.0 = value,
            0x01F5 => g.init_pos.1 = value,
            0x01F8 => g.init_mode = value as u32,
            0x01F9 => g.action_on_close = value,
            0x0200 => g.context_version.0 = value,
            0x0201 => g.context_version.1 = value,
            0x0202 => g.context_flags = value,
            0x0203 => g.context_profile = value,
            _ => g.options.push((option, value)),
        })
    })
}

/// glutExtensionSupported: whether the current context lists the extension.
#[no_mangle]
pub extern "C" fn glutExtensionSupported(extension: *const c_char) -> c_int {
    guard(0, || {
        let want = cstr(extension);
        if want.is_empty() || want.contains(' ') {
            return 0;
        }
        let p = super::gl::glGetString(0x1F03);
        if p.is_null() {
            return 0;
        }
        // SAFETY: glGetString returns a NUL-terminated static string.
        let list = unsafe { CStr::from_ptr(p.cast()) }.to_string_lossy().into_owned();
        list.split_ascii_whitespace().any(|e| e == want) as c_int
    })
}

/// glutReportErrors: prints every pending GL error on stderr.
#[no_mangle]
pub extern "C" fn glutReportErrors() {
    guard((), || {
        for _ in 0..32 {
            let e = super::gl::glGetError();
            if e == 0 {
                break;
            }
            warn(&format!("GL error: 0x{e:04X}"));
        }
    })
}

/// glutGetProcAddress: any exported gl*, glu*, glut* or OSMesa* function.
#[no_mangle]
pub unsafe extern "C" fn glutGetProcAddress(name: *const c_char) -> *const c_void {
    guard(std::ptr::null(), || {
        if name.is_null() {
            return std::ptr::null();
        }
        // SAFETY: dlsym with RTLD_DEFAULT and a NUL-terminated name is always valid.
        unsafe { libc::dlsym(libc::RTLD_DEFAULT, name) }.cast_const()
    })
}

// ------------------------------------------------------------------ menus

/// glutCreateMenu: a menu (stored; never shown, its callback never called).
#[no_mangle]
pub extern "C" fn glutCreateMenu(callback: IntCb) -> c_int {
    guard(0, || {
        with(|g| {
            let id = g.next_menu;
            g.next_menu += 1;
            g.menus.push(Menu { id, callback, entries: Vec::new(), data: std::ptr::null_mut() });
            g.current_menu = id;
            id
        })
    })
}

/// glutDestroyMenu.
#[no_mangle]
pub extern "C" fn glutDestroyMenu(menu: c_int) {
    guard((), || {
        with(|g| {
            g.menus.retain(|m| m.id != menu);
            if g.current_menu == menu {
                g.current_menu = 0;
            }
        })
    })
}

/// glutGetMenu.
#[no_mangle]
pub extern "C" fn glutGetMenu() -> c_int {
    guard(0, || with(|g| g.current_menu))
}

/// glutSetMenu.
#[no_mangle]
pub extern "C" fn glutSetMenu(menu: c_int) {
    guard((), || {
        with(|g| {
            if g.menus.iter().any(|m| m.id == menu) {
                g.current_menu = menu;
            }
        })
    })
}

fn with_menu(f: impl FnOnce(&mut Menu)) {
    with(|g| {
        let id = g.current_menu;
        if let Some(m) = g.menus.iter_mut().find(|m| m.id == id) {
            let _ = m.callback;
            f(m);
        }
    })
}

/// glutAddMenuEntry.
#[no_mangle]
pub extern "C" fn glutAddMenuEntry(label: *const c_char, value: c_int) {
    guard((), || {
        let l = cstr(label);
        with_menu(|m| m.entries.push((l, value, false)))
    })
}

/// glutAddSubMenu.
#[no_mangle]
pub extern "C" fn glutAddSubMenu(label: *const c_char, submenu: c_int) {
    guard((), || {
        let l = cstr(label);
        with_menu(|m| m.entries.push((l, submenu, true)))
    })
}

/// glutChangeToMenuEntry (items count from 1).
#[no_mangle]
pub extern "C" fn glutChangeToMenuEntry(item: c_int, label: *const c_char, value: c_int) {
    guard((), || {
        let l = cstr(label);
        with_menu(|m| {
            if let Some(e) = m.entries.get_mut((item as usize).wrapping_sub(1)) {
                *e = (l, value, false);
            }
        })
    })
}

/// glutChangeToSubMenu.
#[no_mangle]
pub extern "C" fn glutChangeToSubMenu(item: c_int, label: *const c_char, submenu: c_int) {
    guard((), || {
        let l = cstr(label);
        with_menu(|m| {
            if let Some(e) = m.entries.get_mut((item as usize).wrapping_sub(1)) {
                *e = (l, submenu, true);
            }
        })
    })
}

/// glutRemoveMenuItem.
#[no_mangle]
pub extern "C" fn glutRemoveMenuItem(item: c_int) {
    guard((), || {
        with_menu(|m| {
            let i = (item as usize).wrapping_sub(1);
            if i < m.entries.len() {
                m.entries.remove(i);
            }
        })
    })
}

/// glutAttachMenu: the current menu on a button of the current window (stored).
#[no_mangle]
pub extern "C" fn glutAttachMenu(button: c_int) {
    guard((), || {
        with(|g| {
            let menu = g.current_menu;
            if let Some(slot) = g.cur().and_then(|w| w.menus.get_mut(button as usize)) {
                *slot = menu;
            }
        })
    })
}

/// glutDetachMenu.
#[no_mangle]
pub extern "C" fn glutDetachMenu(button: c_int) {
    guard((), || {
        with(|g| {
            if let Some(slot) = g.cur().and_then(|w| w.menus.get_mut(button as usize)) {
                *slot = 0;
            }
        })
    })
}

/// glutSetMenuData.
#[no_mangle]
pub extern "C" fn glutSetMenuData(data: *mut c_void) {
    guard((), || with_menu(|m| m.data = data))
}

/// glutGetMenuData.
#[no_mangle]
pub extern "C" fn glutGetMenuData() -> *mut c_void {
    guard(std::ptr::null_mut(), || {
        let mut d = std::ptr::null_mut();
        with_menu(|m| d = m.data);
        d
    })
}

// ----------------------------------------------------------------- shapes

fn draw(f: impl FnOnce(&mut crate::Context)) {
    let _ = super::with_current(f);
}

/// Draws a shape: like freeglut, which draws them from vertex arrays, the
/// current normal and texture coordinates are left as they were (the
/// glNormal / glTexCoord calls here only feed the vertices; a display list
/// being compiled records them all the same).
fn shape(f: impl FnOnce(&mut crate::Context)) {
    draw(|c| {
        let (normal, tex) = (c.st.current.normal, c.st.current.tex_coord);
        f(c);
        if c.imm.is_none() {
            c.st.current.normal = normal;
            c.st.current.tex_coord = tex;
        }
    })
}

/// glutSolidCube.
#[no_mangle]
pub extern "C" fn glutSolidCube(size: c_double) {
    shape(|c| core::shapes::cube(c, size, false))
}
/// glutWireCube.
#[no_mangle]
pub extern "C" fn glutWireCube(size: c_double) {
    shape(|c| core::shapes::cube(c, size, true))
}
/// glutSolidSphere.
#[no_mangle]
pub extern "C" fn glutSolidSphere(radius: c_double, slices: c_int, stacks: c_int) {
    shape(|c| core::shapes::sphere(c, radius, slices, stacks, false))
}
/// glutWireSphere.
#[no_mangle]
pub extern "C" fn glutWireSphere(radius: c_double, slices: c_int, stacks: c_int) {
    shape(|c| core::shapes::sphere(c, radius, slices, stacks, true))
}
/// glutSolidCone.
#[no_mangle]
pub extern "C" fn glutSolidCone(base: c_double, height: c_double, slices: c_int, stacks: c_int) {
    shape(|c| core::shapes::cone(c, base, height, slices, stacks, false))
}
/// glutWireCone.
#[no_mangle]
pub extern "C" fn glutWireCone(base: c_double, height: c_double, slices: c_int, stacks: c_int) {
    shape(|c| core::shapes::cone(c, base, height, slices, stacks, true))
}
/// glutSolidCylinder.
#[no_mangle]
pub extern "C" fn glutSolidCylinder(radius: c_double, height: c_double, slices: c_int, stacks: c_int) {
    shape(|c| core::shapes::cylinder(c, radius, height, slices, stacks, false))
}
/// glutWireCylinder.
#[no_mangle]
pub extern "C" fn glutWireCylinder(radius: c_double, height: c_double, slices: c_int, stacks: c_int) {
    shape(|c| core::shapes::cylinder(c, radius, height, slices, stacks, true))
}
/// glutSolidTorus.
#[no_mangle]
pub extern "C" fn glutSolidTorus(inner: c_double, outer: c_double, sides: c_int, rings: c_int) {
    shape(|c| core::shapes::torus(c, inner, outer, sides, rings, false))
}
/// glutWireTorus.
#[no_mangle]
pub extern "C" fn glutWireTorus(inner: c_double, outer: c_double, sides: c_int, rings: c_int) {
    shape(|c| core::shapes::torus(c, inner, outer, sides, rings, true))
}

/// The offset of a Sierpinski sponge (`NULL`: the origin).
///
/// # Safety
/// `offset` is NULL or points to 3 doubles.
unsafe fn sponge_offset(offset: *const c_double) -> [f64; 3] {
    if offset.is_null() {
        return [0.0; 3];
    }
    // SAFETY: the caller passes 3 doubles (freeglut's `double offset[3]`).
    unsafe { [*offset, *offset.add(1), *offset.add(2)] }
}

/// glutSolidSierpinskiSponge.
///
/// # Safety
/// `offset` is NULL or points to 3 doubles.
#[no_mangle]
pub unsafe extern "C" fn glutSolidSierpinskiSponge(levels: c_int, offset: *mut c_double, scale: c_double) {
    // SAFETY: as this function's contract.
    let o = unsafe { sponge_offset(offset) };
    shape(|c| core::shapes::sierpinski_sponge(c, levels, o, scale, false))
}
/// glutWireSierpinskiSponge.
///
/// # Safety
/// `offset` is NULL or points to 3 doubles.
#[no_mangle]
pub unsafe extern "C" fn glutWireSierpinskiSponge(levels: c_int, offset: *mut c_double, scale: c_double) {
    // SAFETY: as this function's contract.
    let o = unsafe { sponge_offset(offset) };
    shape(|c| core::shapes::sierpinski_sponge(c, levels, o, scale, true))
}

macro_rules! polyhedra {
    ($($solid:ident $wire:ident => $f:path;)*) => {$(
        /// A freeglut polyhedron, solid.
        #[no_mangle]
        pub extern "C" fn $solid() {
            shape(|c| $f(c, false))
        }
        /// A freeglut polyhedron, wire.
        #[no_mangle]
        pub extern "C" fn $wire() {
            shape(|c| $f(c, true))
        }
    )*};
}

polyhedra! {
    glutSolidTetrahedron glutWireTetrahedron => core::shapes::tetrahedron;
    glutSolidOctahedron glutWireOctahedron => core::shapes::octahedron;
    glutSolidDodecahedron glutWireDodecahedron => core::shapes::dodecahedron;
    glutSolidIcosahedron glutWireIcosahedron => core::shapes::icosahedron;
    glutSolidRhombicDodecahedron glutWireRhombicDodecahedron => core::shapes::rhombic_dodecahedron;
}

/// glutSolidTeapot.
#[no_mangle]
pub extern "C" fn glutSolidTeapot(size: c_double) {
    shape(|c| core::teapot::teapot(c, size, false))
}
/// glutWireTeapot.
#[no_mangle]
pub extern "C" fn glutWireTeapot(size: c_double) {
    shape(|c| core::teapot::teapot(c, size, true))
}
/// glutSolidTeacup.
#[no_mangle]
pub extern "C" fn glutSolidTeacup(size: c_double) {
    shape(|c| core::teapot::teacup(c, size, false))
}
/// glutWireTeacup.
#[no_mangle]
pub extern "C" fn glutWireTeacup(size: c_double) {
    shape(|c| core::teapot::teacup(c, size, true))
}
/// glutSolidTeaspoon.
#[no_mangle]
pub extern "C" fn glutSolidTeaspoon(size: c_double) {
    shape(|c| core::teapot::teaspoon(c, size, false))
}
/// glutWireTeaspoon.
#[no_mangle]
pub extern "C" fn glutWireTeaspoon(size: c_double) {
    shape(|c| core::teapot::teaspoon(c, size, true))
}

// ------------------------------------------------------------ font calls

/// The freeglut font id of a font handle: the address of one of the
/// `glutBitmap*`/`glutStroke*` symbols below (or, as freeglut on Windows
/// spells them, the small id itself).
fn font_id(font: *mut c_void) -> Option<u64> {
    let addr = font as usize;
    if addr <= 8 {
        return Some(addr as u64);
    }
    let all: [&FontSymbol; 9] = [
        &glutStrokeRoman,
        &glutStrokeMonoRoman,
        &glutBitmap9By15,
        &glutBitmap8By13,
        &glutBitmapTimesRoman10,
        &glutBitmapTimesRoman24,
        &glutBitmapHelvetica10,
        &glutBitmapHelvetica12,
        &glutBitmapHelvetica18,
    ];
    all.iter().find(|f| std::ptr::eq(**f as *const FontSymbol as *const c_void, font)).map(|f| f.0)
}

fn bitmap_font(font: *mut c_void) -> Option<&'static core::fonts::BitmapFont> {
    let f = font_id(font).and_then(core::fonts::bitmap_font);
    if f.is_none() {
        // As freeglut: a warning, and the call does nothing.
        warn(&format!("font {font:p} not found (not a GLUT bitmap font)"));
    }
    f
}

fn stroke_font(font: *mut c_void) -> Option<&'static core::fonts::StrokeFont> {
    let f = font_id(font).and_then(core::fonts::stroke_font);
    if f.is_none() {
        warn(&format!("font {font:p} not found (not a GLUT stroke font)"));
    }
    f
}

/// The bytes of a C string, without its NUL; empty for NULL.
///
/// # Safety
/// A non-null `s` must point to a NUL-terminated string.
unsafe fn c_bytes<'a>(s: *const c_uchar) -> &'a [u8] {
    if s.is_null() {
        return &[];
    }
    // SAFETY: the caller's contract: a NUL-terminated string.
    unsafe { CStr::from_ptr(s.cast::<c_char>()) }.to_bytes()
}

const GL_CLIENT_PIXEL_STORE_BIT: u32 = 0x0000_0001;

/// Runs `f` with the unpack state freeglut sets for its glyphs, inside
/// glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT) / glPopClientAttrib.
fn with_glyph_unpack(c: &mut crate::Context, f: impl FnOnce(&mut crate::Context)) {
    let _ = c.push_client_attrib_raw(GL_CLIENT_PIXEL_STORE_BIT);
    // GL_UNPACK_SWAP_BYTES, LSB_FIRST, ROW_LENGTH, SKIP_ROWS, SKIP_PIXELS = 0,
    // GL_UNPACK_ALIGNMENT = 1, in freeglut's order.
    for pname in [0x0CF0, 0x0CF1, 0x0CF2, 0x0CF3, 0x0CF4] {
        c.pixel_store(pname, 0);
    }
    c.pixel_store(0x0CF5, 1);
    f(c);
    let _ = c.pop_client_attrib();
}

fn draw_glyph(c: &mut crate::Context, g: &core::fonts::Glyph) {
    c.bitmap(g.w, g.h, [0.0, g.yorig], [g.w as f32, 0.0], Some(g.bits));
}

/// glutBitmapCharacter: characters 1..255.
#[no_mangle]
pub extern "C" fn glutBitmapCharacter(font: *mut c_void, ch: c_int) {
    let Some(f) = bitmap_font(font) else { return };
    let Some(g) = f.glyph(ch) else { return };
    draw(|c| with_glyph_unpack(c, |c| draw_glyph(c, &g)))
}

/// glutBitmapString: '\n' moves the raster position back to the line's
/// start and down by the font's height.
#[no_mangle]
pub unsafe extern "C" fn glutBitmapString(font: *mut c_void, s: *const c_uchar) {
    let Some(f) = bitmap_font(font) else { return };
    // SAFETY: the caller's contract: NULL or a NUL-terminated string.
    let s = unsafe { c_bytes(s) };
    if s.is_empty() {
        return;
    }
    draw(|c| {
        with_glyph_unpack(c, |c| {
            let mut x = 0i32;
            for &b in s {
                if b == b'\n' {
                    c.bitmap(0, 0, [0.0, 0.0], [-(x as f32), -(f.height as f32)], None);
                    x = 0;
                } else if let Some(g) = f.glyph(i32::from(b)) {
                    draw_glyph(c, &g);
                    x += g.w;
                }
            }
        })
    })
}

/// glutBitmapWidth.
#[no_mangle]
pub extern "C" fn glutBitmapWidth(font: *mut c_void, ch: c_int) -> c_int {
    bitmap_font(font).map_or(0, |f| f.width(ch))
}

/// glutBitmapLength: the widest line.
#[no_mangle]
pub unsafe extern "C" fn glutBitmapLength(font: *mut c_void, s: *const c_uchar) -> c_int {
    let Some(f) = bitmap_font(font) else { return 0 };
    // SAFETY: the caller's contract: NULL or a NUL-terminated string.
    f.length(unsafe { c_bytes(s) })
}

/// glutBitmapHeight.
#[no_mangle]
pub extern "C" fn glutBitmapHeight(font: *mut c_void) -> c_int {
    bitmap_font(font).map_or(0, |f| f.height)
}

/// Draws stroke character `ch` (GL_LINE_STRIPs) and moves past it; false
/// (nothing drawn) outside 32..127.
fn stroke_char(c: &mut crate::Context, f: &core::fonts::StrokeFont, ch: i32) -> bool {
    use crate::glu::GlSink;
    let Some(strips) = f.strips(ch) else { return false };
    for strip in strips {
        GlSink::begin(c, 0x0003);
        for [x, y] in strip {
            GlSink::vertex3f(c, x, y, 0.0);
        }
        GlSink::end(c);
    }
    c.translate(f64::from(f.width(ch)), 0.0, 0.0);
    true
}

/// glutStrokeCharacter.
#[no_mangle]
pub extern "C" fn glutStrokeCharacter(font: *mut c_void, ch: c_int) {
    let Some(f) = stroke_font(font) else { return };
    draw(|c| {
        stroke_char(c, f, ch);
    })
}

/// glutStrokeString: '\n' translates back to the line's start and down by
/// the font's height.
#[no_mangle]
pub unsafe extern "C" fn glutStrokeString(font: *mut c_void, s: *const c_uchar) {
    let Some(f) = stroke_font(font) else { return };
    // SAFETY: the caller's contract: NULL or a NUL-terminated string.
    let s = unsafe { c_bytes(s) };
    if s.is_empty() {
        return;
    }
    draw(|c| {
        let mut x = 0.0f32;
        for &b in s {
            if b == b'\n' {
                c.translate(f64::from(-x), f64::from(-f.height), 0.0);
                x = 0.0;
            } else if stroke_char(c, f, i32::from(b)) {
                x += f.width(i32::from(b));
            }
        }
    })
}

/// glutStrokeWidth: glutStrokeWidthf rounded.
#[no_mangle]
pub extern "C" fn glutStrokeWidth(font: *mut c_void, ch: c_int) -> c_int {
    stroke_font(font).map_or(0, |f| core::fonts::round_width(f.width(ch)))
}

/// glutStrokeWidthf.
#[no_mangle]
pub extern "C" fn glutStrokeWidthf(font: *mut c_void, ch: c_int) -> c_float {
    stroke_font(font).map_or(0.0, |f| f.width(ch))
}

/// glutStrokeLength: glutStrokeLengthf rounded.
#[no_mangle]
pub unsafe extern "C" fn glutStrokeLength(font: *mut c_void, s: *const c_uchar) -> c_int {
    // SAFETY: forwarded contract.
    core::fonts::round_width(unsafe { glutStrokeLengthf(font, s) })
}

/// glutStrokeLengthf: the widest line.
#[no_mangle]
pub unsafe extern "C" fn glutStrokeLengthf(font: *mut c_void, s: *const c_uchar) -> c_float {
    let Some(f) = stroke_font(font) else { return 0.0 };
    // SAFETY: the caller's contract: NULL or a NUL-terminated string.
    f.length(unsafe { c_bytes(s) })
}

/// glutStrokeHeight.
#[no_mangle]
pub extern "C" fn glutStrokeHeight(font: *mut c_void) -> c_float {
    stroke_font(font).map_or(0.0, |f| f.height)
}

// ------------------------------------------------------ not implemented

macro_rules! missing {
    ($($name:ident($($a:ident: $t:ty),*) $(-> $r:ty = $d:expr)?;)*) => {$(
        /// Not implemented: prints a message on stderr (once) and does nothing.
        #[no_mangle]
        pub extern "C" fn $name($($a: $t),*) $(-> $r)? {
            $(let _ = $a;)*
            not_implemented(stringify!($name));
            $($d)?
        }
    )*};
}

missing! {
    glutInitDisplayString(_s: *const c_char);
    glutEstablishOverlay();
    glutRemoveOverlay();
    glutUseLayer(_layer: c_uint);
    glutPostOverlayRedisplay();
    glutPostWindowOverlayRedisplay(_w: c_int);
    glutShowOverlay();
    glutHideOverlay();
    glutGameModeString(_s: *const c_char);
    glutEnterGameMode() -> c_int = 0;
    glutLeaveGameMode();
    glutGameModeGet(_q: c_uint) -> c_int = 0;
    glutVideoResizeGet(_q: c_uint) -> c_int = 0;
    glutSetupVideoResizing();
    glutStopVideoResizing();
    glutVideoResize(_x: c_int, _y: c_int, _w: c_int, _h: c_int);
    glutVideoPan(_x: c_int, _y: c_int, _w: c_int, _h: c_int);
    glutSetColor(_c: c_int, _r: c_float, _g: c_float, _b: c_float);
    glutGetColor(_c: c_int, _comp: c_int) -> c_float = -1.0;
    glutCopyColormap(_w: c_int);
    glutForceJoystickFunc();
    glutGetModeValues(_mode: c_uint, _size: *mut c_int) -> *mut c_int = std::ptr::null_mut();
}

// ------------------------------------------------------------------ fonts

/// A font handle: GLUT_BITMAP_8_BY_13 and the others are the addresses of
/// these data symbols (8 bytes each, as in freeglut on Linux).
#[repr(C)]
pub struct FontSymbol(u64);

macro_rules! fonts {
    ($($name:ident = $v:expr;)*) => {$(
        #[allow(non_upper_case_globals, missing_docs)]
        #[no_mangle]
        pub static $name: FontSymbol = FontSymbol($v);
    )*};
}

fonts! {
    glutStrokeRoman = 0;
    glutStrokeMonoRoman = 1;
    glutBitmap9By15 = 2;
    glutBitmap8By13 = 3;
    glutBitmapTimesRoman10 = 4;
    glutBitmapTimesRoman24 = 5;
    glutBitmapHelvetica10 = 6;
    glutBitmapHelvetica12 = 7;
    glutBitmapHelvetica18 = 8;
}
