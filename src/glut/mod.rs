//! GLUT without a window system: the parts that need no C pointers.
//!
//! The C entry points (`src/capi/glut.rs`) keep windows, callbacks and the
//! main loop; this module holds what they decide with: the display-mode bits,
//! the command-line options glutInit removes, the input scripts of headless
//! mode (`SWGL_KEYS`, `SWGL_MOUSE`), the virtual clock's settings and the
//! geometric shapes (drawn on any [`crate::glu::GlSink`], so on a
//! [`crate::Context`]).

pub mod script;
pub mod shapes;
pub mod teapot;
mod teaset_data;
pub mod fonts;
mod font_data;
mod stroke_data;

/// `GLUT_RGB`/`GLUT_RGBA`/`GLUT_SINGLE` are 0; the other display-mode bits.
pub mod mode {
    #![allow(missing_docs)]
    pub const INDEX: u32 = 0x0001;
    pub const DOUBLE: u32 = 0x0002;
    pub const ACCUM: u32 = 0x0004;
    pub const ALPHA: u32 = 0x0008;
    pub const DEPTH: u32 = 0x0010;
    pub const STENCIL: u32 = 0x0020;
    pub const MULTISAMPLE: u32 = 0x0080;
    pub const STEREO: u32 = 0x0100;
    pub const LUMINANCE: u32 = 0x0200;
}

/// The buffers of a window made for a display mode (what its OSMesa context gets).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Buffers {
    /// Depth bits: 24 with `GLUT_DEPTH`, else 0.
    pub depth: u32,
    /// Stencil bits: 8 with `GLUT_STENCIL`, else 0.
    pub stencil: u32,
    /// Accumulation bits per channel: 16 with `GLUT_ACCUM`, else 0.
    pub accum: u32,
    /// Destination alpha requested (`GLUT_ALPHA`): frames are written as RGBA.
    pub alpha: bool,
    /// `GLUT_DOUBLE`: frames are written at glutSwapBuffers.
    pub double: bool,
}

impl Buffers {
    /// Bytes per pixel of the window's colour buffer: RGBA with alpha, else RGB.
    pub fn bytes_per_pixel(&self) -> usize {
        if self.alpha {
            4
        } else {
            3
        }
    }

    /// The buffers for `GLUT_*` display-mode bits.
    pub fn for_mode(m: u32) -> Buffers {
        Buffers {
            depth: if m & mode::DEPTH != 0 { 24 } else { 0 },
            stencil: if m & mode::STENCIL != 0 { 8 } else { 0 },
            accum: if m & mode::ACCUM != 0 { 16 } else { 0 },
            alpha: m & mode::ALPHA != 0,
            double: m & mode::DOUBLE != 0,
        }
    }
}

/// Whether a window of this display mode can be made (colour index, stereo
/// and luminance cannot; multisampling is accepted and ignored).
pub fn mode_possible(m: u32) -> bool {
    m & (mode::INDEX | mode::STEREO | mode::LUMINANCE) == 0
}

/// The window geometry of `-geometry WxH+X+Y` (each part optional, as in X:
/// `640x480`, `+10+20`, `-0+0`). Negative positions count from the right or
/// bottom screen edge in X; they are kept negative here.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Geometry {
    /// Width and height, if given.
    pub size: Option<(i32, i32)>,
    /// X and Y, if given.
    pub pos: Option<(i32, i32)>,
}

/// Parses an X geometry string; `None` when it is malformed.
pub fn parse_geometry(s: &str) -> Option<Geometry> {
    fn number(s: &str) -> (Option<i32>, &str) {
        let end = s.find(|c: char| !c.is_ascii_digit()).unwrap_or(s.len());
        (s[..end].parse().ok(), &s[end..])
    }
    let mut g = Geometry::default();
    let mut rest = s.strip_prefix('=').unwrap_or(s);
    if rest.starts_with(|c: char| c.is_ascii_digit()) {
        let (w, r) = number(rest);
        let r = r.strip_prefix(['x', 'X'])?;
        let (h, r) = number(r);
        g.size = Some((w?, h?));
        rest = r;
    }
    if !rest.is_empty() {
        let mut xy = [0i32; 2];
        for v in &mut xy {
            let sign = match rest.chars().next()? {
                '+' => 1,
                '-' => -1,
                _ => return None,
            };
            let (n, r) = number(&rest[1..]);
            *v = sign * n?;
            rest = r;
        }
        if !rest.is_empty() {
            return None;
        }
        g.pos = Some((xy[0], xy[1]));
    }
    Some(g)
}

/// What glutInit found on the command line.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct InitArgs {
    /// `-geometry WxH+X+Y`.
    pub geometry: Option<Geometry>,
    /// `-iconic`.
    pub iconic: bool,
    /// `-gldebug`: glGetError is checked after each display callback.
    pub gldebug: bool,
    /// `-direct` (Some(true)) or `-indirect` (Some(false)).
    pub direct: Option<bool>,
    /// `-sync`.
    pub sync: bool,
    /// `-display NAME` (accepted, unused).
    pub display: Option<String>,
    /// Indices (into argv) of the arguments that stay, in order; argv\[0\] first.
    pub kept: Vec<usize>,
    /// Problems to report on stderr (an option without its value, a bad geometry).
    pub warnings: Vec<String>,
}

/// Separates GLUT's own options from a program's arguments, as glutInit does
/// (the options are removed from argc/argv; everything else stays in order).
pub fn parse_args(args: &[String]) -> InitArgs {
    let mut out = InitArgs::default();
    if args.is_empty() {
        return out;
    }
    out.kept.push(0);
    let mut i = 1;
    while i < args.len() {
        let a = args[i].as_str();
        match a {
            "-display" | "-geometry" => {
                let Some(v) = args.get(i + 1) else {
                    out.warnings.push(format!("{a} needs a value; ignored"));
                    i += 1;
                    continue;
                };
                if a == "-display" {
                    out.display = Some(v.clone());
                } else {
                    match parse_geometry(v) {
                        Some(g) => out.geometry = Some(g),
                        None => out.warnings.push(format!("bad -geometry value {v:?}; ignored")),
                    }
                }
                i += 2;
            }
            "-direct" => {
                out.direct = Some(true);
                i += 1;
            }
            "-indirect" => {
                out.direct = Some(false);
                i += 1;
            }
            "-iconic" => {
                out.iconic = true;
                i += 1;
            }
            "-gldebug" => {
                out.gldebug = true;
                i += 1;
            }
            "-sync" => {
                out.sync = true;
                i += 1;
            }
            _ => {
                out.kept.push(i);
                i += 1;
            }
        }
    }
    out
}

/// Headless settings from the environment (read once, at glutInit).
#[derive(Clone, Debug, PartialEq)]
pub struct Headless {
    /// `SWGL_OUTPUT`: a file name, or a pattern with `%d` (the frame number,
    /// optionally `%0Nd`); `None` writes no files.
    pub output: Option<String>,
    /// `SWGL_FRAMES`: frames to render before the program exits (default 1).
    pub frames: u64,
    /// `SWGL_FRAME_MS`: virtual milliseconds per frame (default 40).
    pub frame_ms: u64,
    /// `SWGL_KEYS` and `SWGL_MOUSE`, merged in frame order (mouse first within a frame).
    pub script: Vec<script::Scheduled>,
    /// Problems to report on stderr.
    pub warnings: Vec<String>,
}

impl Headless {
    /// Reads the settings through `var` (the environment, or a map in tests).
    pub fn from_vars(var: impl Fn(&str) -> Option<String>) -> Headless {
        let mut warnings = Vec::new();
        let mut number = |name: &str, default: u64| match var(name) {
            None => default,
            Some(v) if v.trim().is_empty() => default,
            Some(v) => v.trim().parse().unwrap_or_else(|_| {
                warnings.push(format!("{name}={v:?} is not a number; using {default}"));
                default
            }),
        };
        let frames = number("SWGL_FRAMES", 1).max(1);
        let frame_ms = number("SWGL_FRAME_MS", 40);
        let mut script = Vec::new();
        if let Some(m) = var("SWGL_MOUSE") {
            match script::parse_mouse(&m) {
                Ok(ev) => script.extend(ev),
                Err(e) => warnings.push(format!("SWGL_MOUSE: {e}")),
            }
        }
        if let Some(k) = var("SWGL_KEYS") {
            match script::parse_keys(&k) {
                Ok(ev) => script.extend(ev),
                Err(e) => warnings.push(format!("SWGL_KEYS: {e}")),
            }
        }
        // Stable: mouse events before keys within a frame, each in written order.
        script.sort_by_key(|s| s.frame);
        Headless {
            output: var("SWGL_OUTPUT").filter(|s| !s.is_empty()),
            frames,
            frame_ms,
            script,
            warnings,
        }
    }
}

/// The file name of frame `frame` for the output pattern: `%d` / `%0Nd` take
/// the frame number, `%%` is a percent sign; a window other than the first
/// gets `-wN` before the extension.
pub fn frame_path(pattern: &str, frame: u64, window: i32) -> String {
    let mut out = String::new();
    let mut chars = pattern.chars().peekable();
    while let Some(c) = chars.next() {
        if c != '%' {
            out.push(c);
            continue;
        }
        let mut width = String::new();
        while let Some(&d) = chars.peek() {
            if d.is_ascii_digit() {
                width.push(d);
                chars.next();
            } else {
                break;
            }
        }
        match chars.next() {
            Some('d') => {
                let w: usize = width.parse().unwrap_or(0);
                out.push_str(&format!("{frame:0w$}"));
            }
            Some('%') => out.push('%'),
            Some(o) => {
                out.push('%');
                out.push_str(&width);
                out.push(o);
            }
            None => {
                out.push('%');
                out.push_str(&width);
            }
        }
    }
    if window > 1 {
        let slash = out.rfind('/').map_or(0, |i| i + 1);
        match out[slash..].rfind('.') {
            Some(dot) if dot > 0 => out.insert_str(slash + dot, &format!("-w{window}")),
            _ => out.push_str(&format!("-w{window}")),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn strings(v: &[&str]) -> Vec<String> {
        v.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn geometry_strings() {
        assert_eq!(parse_geometry("640x480+10+20"), Some(Geometry { size: Some((640, 480)), pos: Some((10, 20)) }));
        assert_eq!(parse_geometry("300x200"), Some(Geometry { size: Some((300, 200)), pos: None }));
        assert_eq!(parse_geometry("+5-7"), Some(Geometry { size: None, pos: Some((5, -7)) }));
        assert_eq!(parse_geometry("640x"), None);
        assert_eq!(parse_geometry("abc"), None);
    }

    #[test]
    fn glut_options_are_removed() {
        let a = parse_args(&strings(&["prog", "in.obj", "-geometry", "64x32+1+2", "-iconic", "-sync", "-display", ":0", "-v", "-direct", "-gldebug"]));
        assert_eq!(a.kept, vec![0, 1, 8]);
        assert_eq!(a.geometry, Some(Geometry { size: Some((64, 32)), pos: Some((1, 2)) }));
        assert!(a.iconic && a.sync && a.gldebug);
        assert_eq!(a.direct, Some(true));
        assert_eq!(a.display.as_deref(), Some(":0"));
        let b = parse_args(&strings(&["prog", "-geometry"]));
        assert_eq!(b.kept, vec![0]);
        assert_eq!(b.warnings.len(), 1);
    }

    #[test]
    fn frame_paths() {
        assert_eq!(frame_path("out.png", 3, 1), "out.png");
        assert_eq!(frame_path("f%d.png", 3, 1), "f3.png");
        assert_eq!(frame_path("f%04d.png", 3, 1), "f0003.png");
        assert_eq!(frame_path("dir.x/f%d.png", 12, 2), "dir.x/f12-w2.png");
        assert_eq!(frame_path("dir.x/frame", 1, 3), "dir.x/frame-w3");
    }

    #[test]
    fn headless_settings() {
        let h = Headless::from_vars(|k| match k {
            "SWGL_FRAMES" => Some("5".into()),
            "SWGL_KEYS" => Some("2:a,0:<up>".into()),
            "SWGL_MOUSE" => Some("2:click:left:3,4".into()),
            _ => None,
        });
        assert_eq!((h.frames, h.frame_ms, h.output), (5, 40, None));
        // Each key and each click is a press and a release; within a frame
        // mouse events come before keys.
        let frames: Vec<u64> = h.script.iter().map(|s| s.frame).collect();
        assert_eq!(frames, vec![0, 0, 2, 2, 2, 2]);
        assert!(matches!(h.script[0].event, script::Event::Key { down: true, .. }));
        assert!(matches!(h.script[1].event, script::Event::Key { down: false, .. }));
        assert!(matches!(h.script[2].event, script::Event::Mouse { .. }));
        assert!(matches!(h.script[3].event, script::Event::Mouse { .. }));
        assert!(matches!(h.script[4].event, script::Event::Key { down: true, .. }));
        assert!(matches!(h.script[5].event, script::Event::Key { down: false, .. }));
    }

    #[test]
    fn display_modes() {
        let b = Buffers::for_mode(mode::DOUBLE | mode::DEPTH | mode::STENCIL);
        assert_eq!((b.depth, b.stencil, b.accum, b.alpha, b.double), (24, 8, 0, false, true));
        assert!(mode_possible(mode::DOUBLE | mode::MULTISAMPLE));
        assert!(!mode_possible(mode::INDEX));
    }
}
