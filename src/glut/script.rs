//! The input scripts of headless mode: `SWGL_KEYS` and `SWGL_MOUSE`.
//!
//! Both are lists of `FRAME:WHAT` entries, separated by `;` or white space
//! (`SWGL_KEYS` also by `,`). An entry's events are delivered before frame
//! `FRAME` is displayed (frames count from 0; `0:` is before the first one).
//!
//! `SWGL_KEYS`: `WHAT` is a key, optionally with modifiers `shift+`, `ctrl+`,
//! `alt+` before it, and `+` (press only) or `-` (release only) before that;
//! without them the key is pressed and released. A key is one character
//! (`a`, `Q`, `7`, `*`) or a name in angle brackets: `<f1>`…`<f12>`, `<left>`,
//! `<up>`, `<right>`, `<down>`, `<pageup>`, `<pagedown>`, `<home>`, `<end>`,
//! `<insert>` (special keys: the special callbacks), and `<esc>`, `<enter>`,
//! `<tab>`, `<space>`, `<backspace>`, `<delete>`, `<comma>`, `<colon>`,
//! `<semicolon>`, `<lt>`, `<gt>`, `<plus>`, `<minus>` (characters: the
//! keyboard callbacks). `ctrl+` a letter delivers its control character
//! (`ctrl+c` is 3) as X does; `shift+` a lower-case letter its capital.
//! Example: `SWGL_KEYS="3:a,5:<up>,6:ctrl+<left>,7:q"`.
//!
//! `SWGL_MOUSE`: `WHAT` is `down:BUTTON:X,Y`, `up:BUTTON:X,Y`,
//! `click:BUTTON:X,Y` (down then up), `move:X,Y` (the motion callback while a
//! button is down, else the passive-motion callback), `wheel:up:X,Y` /
//! `wheel:down:X,Y` (buttons 3 and 4 pressed and released, as freeglut on X
//! reports the wheel), `enter`, `leave` (the entry callback). `BUTTON` is
//! `left`, `middle`, `right` or a number; X and Y are window coordinates
//! (top-left origin, as GLUT reports them). Example:
//! `SWGL_MOUSE="2:down:left:10,20;3:move:30,40;4:up:left:30,40"`.

/// A key as GLUT delivers it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Key {
    /// A character: glutKeyboardFunc / glutKeyboardUpFunc.
    Char(u8),
    /// A `GLUT_KEY_*` code: glutSpecialFunc / glutSpecialUpFunc.
    Special(i32),
}

/// `GLUT_ACTIVE_SHIFT`, `_CTRL`, `_ALT`.
pub const SHIFT: i32 = 1;
#[allow(missing_docs)]
pub const CTRL: i32 = 2;
#[allow(missing_docs)]
pub const ALT: i32 = 4;

/// One scripted input event.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Event {
    /// A key goes down (`down`) or up.
    Key {
        /// The key.
        key: Key,
        /// Pressed (true) or released.
        down: bool,
        /// `GLUT_ACTIVE_*` bits glutGetModifiers reports in the callback.
        modifiers: i32,
    },
    /// A mouse button goes down or up at (x, y).
    Mouse {
        /// `GLUT_LEFT_BUTTON` (0), middle (1), right (2), wheel 3/4, ...
        button: i32,
        /// Pressed (true) or released.
        down: bool,
        /// Window x.
        x: i32,
        /// Window y (top row 0).
        y: i32,
    },
    /// The pointer moves to (x, y).
    Motion {
        /// Window x.
        x: i32,
        /// Window y.
        y: i32,
    },
    /// The pointer enters (true) or leaves the window.
    Entry(bool),
}

/// An event and the frame it comes before.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Scheduled {
    /// Delivered before this frame is displayed (0 = the first).
    pub frame: u64,
    /// What happens.
    pub event: Event,
}

fn entries<'a>(s: &'a str, seps: &'a [char]) -> impl Iterator<Item = &'a str> + 'a {
    s.split(move |c: char| c.is_whitespace() || seps.contains(&c)).filter(|e| !e.is_empty())
}

fn split_frame(entry: &str) -> Result<(u64, &str), String> {
    let (f, rest) = entry.split_once(':').ok_or_else(|| format!("{entry:?}: expected FRAME:..."))?;
    let frame = f.trim().parse().map_err(|_| format!("{entry:?}: {f:?} is not a frame number"))?;
    Ok((frame, rest))
}

fn named_key(name: &str) -> Option<Key> {
    let special = |c| Some(Key::Special(c));
    let ch = |c: u8| Some(Key::Char(c));
    match name.to_ascii_lowercase().as_str() {
        "left" => special(0x64),
        "up" => special(0x65),
        "right" => special(0x66),
        "down" => special(0x67),
        "pageup" | "page_up" => special(0x68),
        "pagedown" | "page_down" => special(0x69),
        "home" => special(0x6A),
        "end" => special(0x6B),
        "insert" => special(0x6C),
        "esc" | "escape" => ch(27),
        "enter" | "return" => ch(13),
        "tab" => ch(9),
        "space" => ch(b' '),
        "backspace" => ch(8),
        "delete" | "del" => ch(127),
        "comma" => ch(b','),
        "colon" => ch(b':'),
        "semicolon" => ch(b';'),
        "lt" => ch(b'<'),
        "gt" => ch(b'>'),
        "plus" => ch(b'+'),
        "minus" => ch(b'-'),
        n => {
            let f: i32 = n.strip_prefix('f')?.parse().ok()?;
            (1..=12).contains(&f).then_some(Key::Special(f))
        }
    }
}

fn parse_key_entry(frame: u64, what: &str, out: &mut Vec<Scheduled>) -> Result<(), String> {
    let mut rest = what;
    // '+' / '-' alone are the keys themselves; before something else they select press / release.
    let (press, release) = match rest.as_bytes() {
        [b'+', _, ..] => {
            rest = &rest[1..];
            (true, false)
        }
        [b'-', _, ..] => {
            rest = &rest[1..];
            (false, true)
        }
        _ => (true, true),
    };
    let mut modifiers = 0;
    loop {
        let lower = rest.to_ascii_lowercase();
        let (bit, len) = if lower.starts_with("shift+") && rest.len() > 6 {
            (SHIFT, 6)
        } else if lower.starts_with("ctrl+") && rest.len() > 5 {
            (CTRL, 5)
        } else if lower.starts_with("alt+") && rest.len() > 4 {
            (ALT, 4)
        } else {
            break;
        };
        modifiers |= bit;
        rest = &rest[len..];
    }
    let key = if let Some(name) = rest.strip_prefix('<').and_then(|r| r.strip_suffix('>')).filter(|n| !n.is_empty()) {
        named_key(name).ok_or_else(|| format!("{what:?}: unknown key <{name}>"))?
    } else if rest.len() == 1 && rest.is_ascii() {
        Key::Char(rest.as_bytes()[0])
    } else {
        return Err(format!("{what:?}: a key is one character or <name>"));
    };
    let key = match key {
        Key::Char(c) if modifiers & CTRL != 0 && c.is_ascii_alphabetic() => Key::Char(c.to_ascii_lowercase() & 0x1f),
        Key::Char(c) if modifiers & SHIFT != 0 && c.is_ascii_lowercase() => Key::Char(c.to_ascii_uppercase()),
        k => k,
    };
    if press {
        out.push(Scheduled { frame, event: Event::Key { key, down: true, modifiers } });
    }
    if release {
        out.push(Scheduled { frame, event: Event::Key { key, down: false, modifiers } });
    }
    Ok(())
}

/// Parses `SWGL_KEYS` (see the module documentation).
pub fn parse_keys(s: &str) -> Result<Vec<Scheduled>, String> {
    let mut out = Vec::new();
    for entry in entries(s, &[',', ';']) {
        let (frame, what) = split_frame(entry)?;
        parse_key_entry(frame, what, &mut out)?;
    }
    Ok(out)
}

fn parse_xy(entry: &str, s: &str) -> Result<(i32, i32), String> {
    let (x, y) = s.split_once(',').ok_or_else(|| format!("{entry:?}: expected X,Y"))?;
    match (x.trim().parse(), y.trim().parse()) {
        (Ok(x), Ok(y)) => Ok((x, y)),
        _ => Err(format!("{entry:?}: bad coordinates {s:?}")),
    }
}

fn parse_button(entry: &str, s: &str) -> Result<i32, String> {
    match s.to_ascii_lowercase().as_str() {
        "left" => Ok(0),
        "middle" => Ok(1),
        "right" => Ok(2),
        n => n.parse().map_err(|_| format!("{entry:?}: unknown button {s:?}")),
    }
}

/// Parses `SWGL_MOUSE` (see the module documentation).
pub fn parse_mouse(s: &str) -> Result<Vec<Scheduled>, String> {
    let mut out = Vec::new();
    for entry in entries(s, &[';']) {
        let (frame, what) = split_frame(entry)?;
        let parts: Vec<&str> = what.split(':').collect();
        let mut push = |event| out.push(Scheduled { frame, event });
        match parts.as_slice() {
            [act @ ("down" | "up" | "click"), button, xy] => {
                let button = parse_button(entry, button)?;
                let (x, y) = parse_xy(entry, xy)?;
                if *act != "up" {
                    push(Event::Mouse { button, down: true, x, y });
                }
                if *act != "down" {
                    push(Event::Mouse { button, down: false, x, y });
                }
            }
            ["move" | "drag", xy] => {
                let (x, y) = parse_xy(entry, xy)?;
                push(Event::Motion { x, y });
            }
            ["wheel", dir @ ("up" | "down"), xy] => {
                let (x, y) = parse_xy(entry, xy)?;
                let button = if *dir == "up" { 3 } else { 4 };
                push(Event::Mouse { button, down: true, x, y });
                push(Event::Mouse { button, down: false, x, y });
            }
            ["enter"] => push(Event::Entry(true)),
            ["leave"] => push(Event::Entry(false)),
            _ => return Err(format!("{entry:?}: expected down|up|click:BUTTON:X,Y, move:X,Y, wheel:up|down:X,Y, enter or leave")),
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn key(frame: u64, key: Key, down: bool, modifiers: i32) -> Scheduled {
        Scheduled { frame, event: Event::Key { key, down, modifiers } }
    }

    #[test]
    fn keys() {
        let k = parse_keys("3:a,5:<up> 7:q;1:ctrl+c,2:shift+x,4:+<f5>,6:-<F5>,8:+,9:<comma>").unwrap();
        assert_eq!(
            k,
            vec![
                key(3, Key::Char(b'a'), true, 0),
                key(3, Key::Char(b'a'), false, 0),
                key(5, Key::Special(0x65), true, 0),
                key(5, Key::Special(0x65), false, 0),
                key(7, Key::Char(b'q'), true, 0),
                key(7, Key::Char(b'q'), false, 0),
                key(1, Key::Char(3), true, CTRL),
                key(1, Key::Char(3), false, CTRL),
                key(2, Key::Char(b'X'), true, SHIFT),
                key(2, Key::Char(b'X'), false, SHIFT),
                key(4, Key::Special(5), true, 0),
                key(6, Key::Special(5), false, 0),
                key(8, Key::Char(b'+'), true, 0),
                key(8, Key::Char(b'+'), false, 0),
                key(9, Key::Char(b','), true, 0),
                key(9, Key::Char(b','), false, 0),
            ]
        );
        assert!(parse_keys("x:a").is_err());
        assert!(parse_keys("1:<nope>").is_err());
        assert!(parse_keys("1:ab").is_err());
    }

    #[test]
    fn mouse() {
        let m = parse_mouse("2:down:left:10,20; 3:move:30,40 4:click:2:1,2;5:wheel:up:0,0;6:enter").unwrap();
        let ev: Vec<Event> = m.iter().map(|s| s.event).collect();
        assert_eq!(
            ev,
            vec![
                Event::Mouse { button: 0, down: true, x: 10, y: 20 },
                Event::Motion { x: 30, y: 40 },
                Event::Mouse { button: 2, down: true, x: 1, y: 2 },
                Event::Mouse { button: 2, down: false, x: 1, y: 2 },
                Event::Mouse { button: 3, down: true, x: 0, y: 0 },
                Event::Mouse { button: 3, down: false, x: 0, y: 0 },
                Event::Entry(true),
            ]
        );
        assert!(parse_mouse("1:down:left").is_err());
        assert!(parse_mouse("1:jump:1,2").is_err());
    }
}
