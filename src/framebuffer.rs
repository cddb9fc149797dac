//! The framebuffer: colour, depth and stencil planes owned by the context
//! (OpenGL 1.5 §4). Rows are bottom-up (row 0 is window y = 0), like GL.
//! Colour is RGBA8 packed as `u32` little-endian bytes R, G, B, A.

/// Rounds a value in [0, 255] scale to the nearest integer, ties to even
/// (adding and removing 2^23 leaves the rounded value in the mantissa);
/// clamps to [0, 255], NaN becomes 0.
#[inline(always)]
pub fn round255(v: f32) -> u8 {
    const MAGIC: f32 = 8_388_608.0;
    let v = if v > 0.0 { v.min(255.0) } else { 0.0 };
    ((v + MAGIC) - MAGIC) as u8
}

/// The planes of a window-system framebuffer.
#[derive(Clone, Debug)]
pub struct Framebuffer {
    /// Width in pixels.
    pub width: i32,
    /// Height in pixels.
    pub height: i32,
    /// Colour plane, `width * height` pixels.
    pub color: Vec<u32>,
    /// Depth plane (empty when there is no depth buffer); values in 0..=depth_max.
    pub depth: Vec<u32>,
    /// Bits of the depth buffer (0, 16, 24 or 32).
    pub depth_bits: u32,
    /// Largest depth value, `2^depth_bits - 1`.
    pub depth_max: u32,
    /// Stencil plane (empty when there is no stencil buffer).
    pub stencil: Vec<u8>,
    /// Bits of the stencil buffer (0 or 8).
    pub stencil_bits: u32,
    /// Accumulation buffer bits per component (0 or 16).
    pub accum_bits: u32,
    /// Accumulation plane (empty without one): RGBA per pixel, signed 16
    /// bits, 32767 standing for 1. Only glAccum and glClear touch it, on the
    /// calling thread (it is not one of the planes the queue takes).
    pub accum: Vec<[i16; 4]>,
    /// Bits of red, green, blue and alpha of the window's format. The plane
    /// always stores 8 bits; without alpha bits, alpha reads as 1.
    pub color_bits: [u32; 4],
}

impl Framebuffer {
    /// A framebuffer of `width` x `height` with the given depth and stencil
    /// bits. Aborts when the planes cannot be allocated: sizes a caller
    /// controls go through [`Framebuffer::try_new`].
    pub fn new(width: i32, height: i32, depth_bits: u32, stencil_bits: u32, accum_bits: u32) -> Framebuffer {
        match Framebuffer::try_new(width, height, depth_bits, stencil_bits, accum_bits) {
            Some(f) => f,
            None => std::alloc::handle_alloc_error(std::alloc::Layout::new::<u32>()),
        }
    }

    /// [`Framebuffer::new`], or `None` when the planes cannot be allocated.
    pub fn try_new(width: i32, height: i32, depth_bits: u32, stencil_bits: u32, accum_bits: u32) -> Option<Framebuffer> {
        let n = (width.max(0) as usize).checked_mul(height.max(0) as usize)?;
        let depth_max = match depth_bits {
            0 => 0,
            32 => u32::MAX,
            b => (1u32 << b) - 1,
        };
        Some(Framebuffer {
            width,
            height,
            color: try_filled(0, n)?,
            depth: if depth_bits > 0 { try_filled(depth_max, n)? } else { Vec::new() },
            depth_bits,
            depth_max,
            stencil: if stencil_bits > 0 { try_filled(0, n)? } else { Vec::new() },
            stencil_bits,
            accum_bits,
            accum: if accum_bits > 0 { try_filled([0; 4], n)? } else { Vec::new() },
            color_bits: [8; 4],
        })
    }

    /// Sets the bits of the window's colour format; a format without alpha
    /// keeps alpha at 1.
    pub fn set_color_bits(&mut self, bits: [u32; 4]) {
        self.color_bits = bits;
        if bits[3] == 0 {
            self.color.iter_mut().for_each(|p| *p |= 0xff00_0000);
        }
    }

    /// The bytes of a colour pixel the window's format stores.
    pub fn format_mask(&self) -> u32 {
        if self.color_bits[3] == 0 {
            0x00ff_ffff
        } else {
            u32::MAX
        }
    }

    /// Moves the planes out into a framebuffer of the same shape, leaving this
    /// one with empty planes (its shape and bits stay for queries).
    pub fn take_planes(&mut self) -> Framebuffer {
        let mut planes = self.clone_shape();
        std::mem::swap(&mut planes.color, &mut self.color);
        std::mem::swap(&mut planes.depth, &mut self.depth);
        std::mem::swap(&mut planes.stencil, &mut self.stencil);
        planes
    }

    /// Puts back planes taken by [`Framebuffer::take_planes`].
    pub fn put_planes(&mut self, planes: Framebuffer) {
        self.color = planes.color;
        self.depth = planes.depth;
        self.stencil = planes.stencil;
    }

    /// New, cleared planes of this framebuffer's shape (no accumulation plane:
    /// the queue never holds it).
    pub fn fresh_planes(&self) -> Framebuffer {
        let mut f = Framebuffer::new(self.width, self.height, self.depth_bits, self.stencil_bits, 0);
        f.accum_bits = self.accum_bits;
        f.set_color_bits(self.color_bits);
        f
    }

    /// This framebuffer's shape and bits with empty planes.
    fn clone_shape(&self) -> Framebuffer {
        Framebuffer { color: Vec::new(), depth: Vec::new(), stencil: Vec::new(), accum: Vec::new(), color_bits: self.color_bits, ..*self }
    }

    /// Whether there is a depth buffer.
    pub fn has_depth(&self) -> bool {
        self.depth_bits > 0
    }

    /// Whether there is an accumulation buffer.
    pub fn has_accum(&self) -> bool {
        self.accum_bits > 0
    }

    /// Whether there is a stencil buffer.
    pub fn has_stencil(&self) -> bool {
        self.stencil_bits > 0
    }

    /// Converts a window depth in [0, 1] to a depth-buffer value.
    #[inline(always)]
    pub fn depth_value(&self, z: f64) -> u32 {
        depth_value(z, self.depth_max)
    }
}

/// `n` copies of `v`, or `None` when the memory cannot be allocated.
pub fn try_filled<T: Clone>(v: T, n: usize) -> Option<Vec<T>> {
    let mut out = Vec::new();
    out.try_reserve_exact(n).ok()?;
    out.resize(n, v);
    Some(out)
}

/// Converts a window depth in [0, 1] to a value of a depth buffer whose
/// largest value is `max` (clamped, rounded to nearest).
#[inline(always)]
pub fn depth_value(z: f64, max: u32) -> u32 {
    (z.clamp(0.0, 1.0) * max as f64 + 0.5) as u32
}
