//! GLUT's bitmap and stroke fonts: metrics measured from freeglut 3.4, glyphs
//! of swgl's own (see `font_data.rs` and `stroke_data.rs`).
//!
//! Measured (freeglut 3.4.0 + Mesa, its GL calls logged by an LD_PRELOAD
//! shim): glutBitmapCharacter draws characters 1..255 (nothing, and width 0,
//! for the others) as one full cell each, inside glPushClientAttrib
//! (GL_CLIENT_PIXEL_STORE_BIT) with GL_UNPACK_SWAP_BYTES, LSB_FIRST,
//! ROW_LENGTH, SKIP_ROWS, SKIP_PIXELS = 0 and GL_UNPACK_ALIGNMENT = 1, then
//! glPopClientAttrib. glutBitmapString does the same once around the string;
//! a '\n' is glBitmap(0, 0, 0, 0, -x, -height, NULL), x the width drawn since
//! the line began. glutBitmapLength is the longest line's width. Stroke
//! fonts: characters 32..127; each is GL_LINE_STRIPs of glVertex2f, then
//! glTranslatef(width, 0, 0); in glutStrokeString a '\n' is
//! glTranslatef(-x, -height, 0). The integer widths and lengths are the
//! float ones rounded ((int)(w + 0.5)).

/// A bitmap font: per character an `advance`-wide, `glyph_height`-high cell
/// drawn with glBitmap(advance, glyph_height, 0, yorig, advance, 0, bits).
pub struct BitmapFont {
    /// glutBitmapHeight, and the line step of '\n' in glutBitmapString.
    pub height: i32,
    /// The glyphs' glBitmap height.
    pub glyph_height: i32,
    /// The glyphs' glBitmap yorig (the descent below the baseline).
    pub yorig: i32,
    /// Per character: the glBitmap width and xmove, and glutBitmapWidth (0 for 0).
    pub advance: [u8; 256],
    /// The glyphs' rows, bottom row first, ceil(advance/8) bytes a row, the
    /// leftmost pixel in the high bit (GL_UNPACK_ALIGNMENT 1, LSB_FIRST off).
    pub bits: &'static [u8],
    /// Where each character's rows start in `bits`.
    pub offset: [u32; 256],
}

/// One glyph's glBitmap arguments.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Glyph {
    /// Width (= xmove) and height.
    pub w: i32,
    /// Height.
    pub h: i32,
    /// yorig.
    pub yorig: f32,
    /// The rows.
    pub bits: &'static [u8],
}

impl BitmapFont {
    /// The glyph of character `c` (1..255), or `None` (freeglut draws nothing).
    pub fn glyph(&self, c: i32) -> Option<Glyph> {
        let c = usize::try_from(c).ok().filter(|&c| (1..256).contains(&c))?;
        let w = i32::from(self.advance[c]);
        let len = (w as usize).div_ceil(8) * self.glyph_height as usize;
        let start = self.offset[c] as usize;
        Some(Glyph { w, h: self.glyph_height, yorig: self.yorig as f32, bits: self.bits.get(start..start + len)? })
    }

    /// glutBitmapWidth.
    pub fn width(&self, c: i32) -> i32 {
        usize::try_from(c).ok().filter(|&c| (1..256).contains(&c)).map_or(0, |c| i32::from(self.advance[c]))
    }

    /// glutBitmapLength: the widest line of `s` (lines end at '\n').
    pub fn length(&self, s: &[u8]) -> i32 {
        let (mut best, mut line) = (0, 0);
        for &b in s {
            if b == b'\n' {
                line = 0;
            } else {
                line += self.width(i32::from(b));
                best = best.max(line);
            }
        }
        best
    }
}

/// A stroke font: characters 32..127.
pub struct StrokeFont {
    /// glutStrokeHeight, and the line step of '\n' in glutStrokeString.
    pub height: f32,
    /// glutStrokeWidthf of characters 32..127.
    pub widths: [f32; 96],
    /// The polylines of characters 32..127, in the font's units (see
    /// `stroke_data.rs`).
    pub glyphs: &'static [&'static str; 96],
}

/// A polyline of a stroke glyph.
pub type Strip = Vec<[f32; 2]>;

impl StrokeFont {
    fn index(c: i32) -> Option<usize> {
        usize::try_from(c).ok().filter(|&c| (32..128).contains(&c)).map(|c| c - 32)
    }

    /// glutStrokeWidthf: 0 outside 32..127.
    pub fn width(&self, c: i32) -> f32 {
        Self::index(c).map_or(0.0, |i| self.widths[i])
    }

    /// glutStrokeLengthf: the widest line of `s`, summed in float.
    pub fn length(&self, s: &[u8]) -> f32 {
        let (mut best, mut line) = (0.0f32, 0.0f32);
        for &b in s {
            if b == b'\n' {
                line = 0.0;
            } else {
                line += self.width(i32::from(b));
                best = best.max(line);
            }
        }
        best
    }

    /// The polylines of character `c` in font units, or `None` outside
    /// 32..127 (freeglut then draws nothing and does not move).
    ///
    /// The glyph data is on a grid: x from 0 to 4 across the glyph's body,
    /// y in eighths of the cap height (0 the baseline, 8 = 100 units, down
    /// to -2.5 for descenders); the body spans the advance less a margin on
    /// each side, so both fonts share the design.
    pub fn strips(&self, c: i32) -> Option<Vec<Strip>> {
        let i = Self::index(c)?;
        let w = self.widths[i];
        let margin = (0.15 * w).min(10.0);
        let body = w - 2.0 * margin;
        let mut out = Vec::new();
        for stroke in self.glyphs[i].split(';') {
            let nums: Vec<f32> = stroke.split_whitespace().filter_map(|t| t.parse().ok()).collect();
            if nums.len() < 4 {
                continue;
            }
            out.push(nums.chunks_exact(2).map(|p| [margin + p[0] / 4.0 * body, p[1] * 12.5]).collect());
        }
        Some(out)
    }
}

/// (int)(x + 0.5), as freeglut rounds the stroke widths and lengths.
pub fn round_width(x: f32) -> i32 {
    (x + 0.5) as i32
}

/// The bitmap font of a freeglut font id (the `FontSymbol` value).
pub fn bitmap_font(id: u64) -> Option<&'static BitmapFont> {
    super::font_data::by_id(id)
}

/// The stroke font of a freeglut font id: 0 Roman, 1 Mono Roman.
pub fn stroke_font(id: u64) -> Option<&'static StrokeFont> {
    match id {
        0 => Some(&super::stroke_data::ROMAN),
        1 => Some(&super::stroke_data::MONO_ROMAN),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const BITMAP_IDS: [u64; 7] = [2, 3, 4, 5, 6, 7, 8];

    #[test]
    fn bitmap_tables_are_consistent() {
        for id in BITMAP_IDS {
            let f = bitmap_font(id).unwrap();
            assert_eq!(f.height, f.glyph_height);
            assert_eq!(f.advance[0], 0);
            let mut end = 0;
            for c in 1..256usize {
                let len = usize::from(f.advance[c]).div_ceil(8) * f.glyph_height as usize;
                assert_eq!(f.offset[c] as usize, end, "font {id} char {c}");
                end += len;
                let g = f.glyph(c as i32).unwrap();
                assert_eq!((g.w, g.h, g.bits.len()), (i32::from(f.advance[c]), f.glyph_height, len));
                // No bit set past the glyph's width in a row's last byte.
                let stride = len / f.glyph_height as usize;
                let spare = stride * 8 - g.w as usize;
                if spare > 0 {
                    for row in g.bits.chunks(stride) {
                        assert_eq!(row[stride - 1] & ((1u8 << spare) - 1), 0, "font {id} char {c}");
                    }
                }
                let lit = g.bits.iter().any(|&b| b != 0);
                let printable = (33..127).contains(&c) || (161..256).contains(&c) && c != 173;
                if printable {
                    assert!(lit, "font {id}: glyph {c} is empty");
                }
                if c == 32 || c < 32 || (127..161).contains(&c) {
                    assert!(!lit, "font {id}: {c} should be blank");
                }
            }
            assert_eq!(f.bits.len(), end);
            assert!(f.glyph(0).is_none() && f.glyph(256).is_none() && f.glyph(-1).is_none());
            assert_eq!((f.width(0), f.width(256)), (0, 0));
        }
    }

    #[test]
    fn bitmap_metrics_are_freeglut_s() {
        let f = bitmap_font(3).unwrap(); // GLUT_BITMAP_8_BY_13
        assert_eq!((f.height, f.yorig, f.width(65)), (14, 3, 8));
        assert_eq!(f.length(b"Ab\ncd\n\nx"), 16);
        assert_eq!(f.length(b"xyzzy\nAb"), 40);
        let f = bitmap_font(5).unwrap(); // GLUT_BITMAP_TIMES_ROMAN_24
        assert_eq!((f.height, f.yorig, f.width(65), f.width(103)), (29, 7, 17, 12));
        assert_eq!(bitmap_font(8).unwrap().height, 23);
    }

    #[test]
    fn stroke_fonts() {
        for id in [0, 1] {
            let f = stroke_font(id).unwrap();
            for c in 33..127 {
                let s = f.strips(c).unwrap();
                assert!(!s.is_empty() && s.iter().all(|p| p.len() >= 2), "font {id}: glyph {c}");
                for p in s.iter().flatten() {
                    assert!(p[0] >= 0.0 && p[0] <= f.width(c) + 1e-3, "font {id}: glyph {c} leaves its advance");
                    assert!((-33.4..=112.5).contains(&p[1]), "font {id}: glyph {c} y {}", p[1]);
                }
            }
            assert!(f.strips(32).unwrap().is_empty());
            assert!(f.strips(31).is_none() && f.strips(128).is_none());
            assert_eq!(f.height, 152.380_997);
        }
        let r = stroke_font(0).unwrap();
        assert_eq!(r.width(65), 80.490_501_4);
        assert_eq!(round_width(r.width(65)), 80);
        assert_eq!(round_width(r.length(b"Ab\ncd\n\nx")), 151);
        let m = stroke_font(1).unwrap();
        assert!((32..128).all(|c| m.width(c) == 104.762_001));
        assert_eq!(round_width(m.length(b"Ab\ncd\n\nx")), 210);
    }
}
