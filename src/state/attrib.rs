//! glPushAttrib / glPopAttrib and glPushClientAttrib / glPopClientAttrib
//! (OpenGL 1.5 §6.1.14). A push saves a copy of the groups; a pop copies back
//! the groups its mask named, and of the enables those of the named groups
//! (all of them for GL_ENABLE_BIT). Matrix stacks are not part of any group.

use super::{Caps, Dirty, Groups};
use crate::enums::*;

/// GL_MAX_ATTRIB_STACK_DEPTH.
pub const MAX_ATTRIB_STACK_DEPTH: usize = 16;
/// GL_MAX_CLIENT_ATTRIB_STACK_DEPTH.
pub const MAX_CLIENT_ATTRIB_STACK_DEPTH: usize = 16;

/// One glPushAttrib: the mask and the groups as they were.
#[derive(Clone, Debug)]
pub struct AttribFrame {
    /// The mask given to glPushAttrib.
    pub mask: u32,
    /// The groups at the push (only those in `mask` are restored).
    pub saved: Box<Groups>,
}

/// Copies back into `now` the groups of `mask` from `saved`; returns what changed.
pub fn restore(now: &mut Groups, saved: &Groups, mask: u32) -> Dirty {
    let mut dirty = Dirty::default();
    macro_rules! group {
        ($bit:expr, $field:ident, $d:expr) => {
            if mask & $bit != 0 && now.$field != saved.$field {
                now.$field = saved.$field.clone();
                dirty |= $d;
            }
        };
    }
    group!(GL_CURRENT_BIT, current, Dirty::default());
    group!(GL_POINT_BIT, point, Dirty::RASTER);
    group!(GL_LINE_BIT, line, Dirty::RASTER);
    group!(GL_POLYGON_BIT, polygon, Dirty::RASTER);
    group!(GL_LIGHTING_BIT, lighting, Dirty::RASTER);
    group!(GL_TRANSFORM_BIT, transform, Dirty::TRANSFORM);
    group!(GL_VIEWPORT_BIT, viewport, Dirty::VIEWPORT);
    group!(GL_DEPTH_BUFFER_BIT, depth, Dirty::FRAGMENT);
    group!(GL_COLOR_BUFFER_BIT, color, Dirty::FRAGMENT);
    group!(GL_SCISSOR_BIT, scissor, Dirty::FRAGMENT);
    group!(GL_STENCIL_BUFFER_BIT, stencil, Dirty::FRAGMENT);
    group!(GL_HINT_BIT, hints, Dirty::default());
    group!(GL_LIST_BIT, list, Dirty::default());
    let caps_mask = Caps::mask_for(mask);
    let before = now.caps;
    now.caps.restore(saved.caps, caps_mask);
    if now.caps != before {
        dirty |= Dirty::TRANSFORM | Dirty::FRAGMENT | Dirty::RASTER;
    }
    dirty
}

/// One glPushClientAttrib.
#[derive(Clone, Debug)]
pub struct ClientFrame {
    /// The mask given to glPushClientAttrib.
    pub mask: u32,
    /// GL_CLIENT_PIXEL_STORE_BIT.
    pub pixel_store: crate::pixels::PixelStore,
    /// GL_CLIENT_VERTEX_ARRAY_BIT.
    pub arrays: crate::vertex::arrays::ArrayState,
}
