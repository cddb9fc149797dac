//! The current raster position (OpenGL 1.5 §2.13, §2.13 of GL 1.4 for
//! glWindowPos): glRasterPos sends one vertex through the vertex stages of
//! every other vertex — the batch's transform, clipping outcodes, window
//! coordinates, lighting and colour clamping (`Context::process_batch`) —
//! and keeps what the pixel rectangles (glBitmap, glDrawPixels,
//! glCopyPixels) need: the window position, validity, colours, the
//! texture coordinates of every unit and the distance that fogs them.

use crate::context::Context;
use crate::dlist::Cmd;
use crate::error::GlError;
use crate::state::{Cap, RasterPos};
use crate::types::*;
use glam::{Vec3, Vec4};

impl Context {
    /// glRasterPos4f (every glRasterPos form): the object position `v`.
    pub fn raster_pos(&mut self, v: [f32; 4]) {
        if self.save(|| Cmd::RasterPos(v)) {
            return;
        }
        if self.in_begin_end() {
            self.record_error_why(GlError::InvalidOperation, || "glRasterPos between glBegin and glEnd".into());
            return;
        }
        self.derive();
        // Per-fragment lighting does not apply to a position: light it per vertex.
        let phong = std::mem::replace(&mut self.derived.stages.phong, false);
        self.batch.reset(&self.st.current);
        self.batch.push(v);
        self.process_batch(PrimitiveMode::Points, 1, None);
        self.derived.stages.phong = phong;
        let p = &self.processed;
        let (Some(&clip), Some(&code), Some(win)) = (p.clip.first(), p.outcode.first(), p.win.first()) else { return };
        let cur = &self.st.current;
        if code != 0 {
            // Outside the clip volume: only the validity changes (as Mesa).
            self.st.g.current.raster.valid = false;
            return;
        }
        let layout = self.derived.stages.layout;
        let lit = self.st.caps.has(Cap::Lighting);
        let clamp = |c: f32| if c > 0.0 { c.min(1.0) } else { 0.0 };
        let color = p.color.first().copied().unwrap_or(cur.color);
        let secondary = match (layout.secondary, p.var.first()) {
            (true, Some(var)) => {
                let at = layout.secondary_at();
                [var[at], var[at + 1], var[at + 2], 1.0]
            }
            _ if lit => [0.0, 0.0, 0.0, 1.0],
            _ => cur.secondary_color.map(clamp),
        };
        let eye = self.derived.modelview * Vec4::from_array(v);
        let distance = self.raster_distance(eye);
        // Every unit's coordinates: texgen, then the texture matrix (§2.13).
        let vs = &self.derived.stages;
        let nrm = vs.normal_matrix * Vec3::from_array(cur.normal);
        let nrm = if vs.normalize { nrm.normalize_or_zero() } else { nrm };
        let tex = std::array::from_fn(|u| {
            let stage = crate::texture::gen::CoordStage::new(u, &self.st.texture.units[u], self.st.matrices.texture[u].top(), 0, 4);
            let mut out = [0.0; 4];
            stage.coords(cur.tex_coord[u], v, eye, nrm, &mut out);
            out
        });
        let z = win.z;
        self.st.g.current.raster = RasterPos { pos: [win.x, win.y, win.z, clip.w], valid: true, distance, color, secondary, index: cur.index, tex };
        self.raster_hit(z);
    }

    /// glWindowPos3f (every glWindowPos form, GL 1.4 / ARB_window_pos):
    /// the window position directly, z mapped into the depth range; the
    /// current colours and texture coordinates as they are (no lighting, no
    /// texture matrix), as the spec says.
    pub fn window_pos(&mut self, v: [f32; 3]) {
        self.window_pos4([v[0], v[1], v[2], 1.0]);
    }

    /// glWindowPos4fMESA: glWindowPos3f with the clip w `v[3]` (which only
    /// feedback reports).
    pub fn window_pos4(&mut self, v: [f32; 4]) {
        if self.save(|| Cmd::WindowPos(v)) {
            return;
        }
        if self.in_begin_end() {
            self.record_error_why(GlError::InvalidOperation, || "glWindowPos between glBegin and glEnd".into());
            return;
        }
        let vp = &self.st.viewport;
        let (n, f) = (vp.near as f32, vp.far as f32);
        let z = n + v[2].clamp(0.0, 1.0) * (f - n);
        let cur = &self.st.current;
        let clamp = |c: f32| if c > 0.0 { c.min(1.0) } else { 0.0 };
        let distance = if self.st.fog.source == FogSource::FogCoordinate { cur.fog_coord } else { 0.0 };
        self.st.g.current.raster = RasterPos { pos: [v[0], v[1], z, v[3]], valid: true, distance, color: cur.color.map(clamp), secondary: cur.secondary_color.map(clamp), index: cur.index, tex: cur.tex_coord };
        self.raster_hit(z);
    }

    /// The raster distance of eye position `e` (§2.13): the fog coordinate
    /// as it is when fog takes it from GL_FOG_COORDINATE, otherwise the
    /// Euclidean distance of the eye position from the origin — of its x,
    /// y, z, not divided by w, whatever fog is enabled or its distance mode
    /// (both Mesa drivers, measured).
    fn raster_distance(&self, e: Vec4) -> f32 {
        if self.st.fog.source == FogSource::FogCoordinate {
            self.st.current.fog_coord
        } else {
            Vec3::new(e.x, e.y, e.z).length()
        }
    }

    /// Moves the raster position by (dx, dy) window pixels (glBitmap's advance).
    pub(crate) fn advance_raster(&mut self, dx: f32, dy: f32) {
        let r = &mut self.st.g.current.raster;
        r.pos[0] += dx;
        r.pos[1] += dy;
    }
}
