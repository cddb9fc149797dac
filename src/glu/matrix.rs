//! Matrix helpers: `gluPerspective`, `gluLookAt`, `gluOrtho2D`,
//! `gluProject`, `gluUnProject`. Matrices are column-major `[f64; 16]`,
//! as glLoadMatrixd takes them.
//!
//! The arithmetic follows what Mesa's GLU is measured to produce:
//! `gluPerspective` works in double precision and skips the multiply for a
//! degenerate frustum; `gluLookAt` works in single precision and issues a
//! `glMultMatrixf` rotation followed by `glTranslated(-eye)`.

use super::{GlSink, GL_FALSE, GL_TRUE};

/// The 4x4 identity, column-major.
pub const IDENTITY: [f64; 16] = [
    1.0, 0.0, 0.0, 0.0, //
    0.0, 1.0, 0.0, 0.0, //
    0.0, 0.0, 1.0, 0.0, //
    0.0, 0.0, 0.0, 1.0,
];

/// The matrix `glOrtho` multiplies by, or `None` when a range is empty
/// (`left == right`, `bottom == top` or `near == far`).
pub fn ortho_matrix(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> Option<[f64; 16]> {
    if l == r || b == t || n == f {
        return None;
    }
    let mut m = IDENTITY;
    m[0] = 2.0 / (r - l);
    m[5] = 2.0 / (t - b);
    m[10] = -2.0 / (f - n);
    m[12] = -(r + l) / (r - l);
    m[13] = -(t + b) / (t - b);
    m[14] = -(f + n) / (f - n);
    Some(m)
}

/// The matrix `gluPerspective` multiplies by, or `None` when Mesa skips the
/// call (`near == far`, `aspect == 0`, or the sine of `fovy/2` is 0).
pub fn perspective_matrix(fovy: f64, aspect: f64, near: f64, far: f64) -> Option<[f64; 16]> {
    let half = fovy / 2.0 * std::f64::consts::PI / 180.0;
    let depth = far - near;
    let sine = half.sin();
    if depth == 0.0 || sine == 0.0 || aspect == 0.0 {
        return None;
    }
    let cot = half.cos() / sine;
    let mut m = IDENTITY;
    m[0] = cot / aspect;
    m[5] = cot;
    m[10] = -(far + near) / depth;
    m[11] = -1.0;
    m[14] = -2.0 * near * far / depth;
    m[15] = 0.0;
    Some(m)
}

/// `gluPerspective`.
pub fn perspective<S: GlSink + ?Sized>(gl: &mut S, fovy: f64, aspect: f64, near: f64, far: f64) {
    if let Some(m) = perspective_matrix(fovy, aspect, near, far) {
        gl.mult_matrixd(&m);
    }
}

/// `gluOrtho2D`: `glOrtho(left, right, bottom, top, -1, 1)`.
pub fn ortho_2d<S: GlSink + ?Sized>(gl: &mut S, left: f64, right: f64, bottom: f64, top: f64) {
    gl.ortho(left, right, bottom, top, -1.0, 1.0);
}

fn normalize(v: &mut [f32; 3]) {
    let len = ((v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) as f64).sqrt() as f32;
    if len == 0.0 {
        return;
    }
    for c in v.iter_mut() {
        *c /= len;
    }
}

fn cross(a: &[f32; 3], b: &[f32; 3]) -> [f32; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// The rotation part of `gluLookAt` (single precision, as Mesa computes
/// it), column-major. A zero forward or side vector is left unnormalized.
pub fn look_at_rotation(eye: [f64; 3], center: [f64; 3], up: [f64; 3]) -> [f32; 16] {
    let mut forward = [
        (center[0] - eye[0]) as f32,
        (center[1] - eye[1]) as f32,
        (center[2] - eye[2]) as f32,
    ];
    let up_in = [up[0] as f32, up[1] as f32, up[2] as f32];
    normalize(&mut forward);
    let mut side = cross(&forward, &up_in);
    normalize(&mut side);
    let up = cross(&side, &forward);
    let mut m = [0.0f32; 16];
    for k in 0..3 {
        m[4 * k] = side[k];
        m[4 * k + 1] = up[k];
        m[4 * k + 2] = -forward[k];
    }
    m[15] = 1.0;
    m
}

/// `gluLookAt`: a rotation, then `translated(-eye)`.
pub fn look_at<S: GlSink + ?Sized>(gl: &mut S, eye: [f64; 3], center: [f64; 3], up: [f64; 3]) {
    let r = look_at_rotation(eye, center, up);
    gl.mult_matrixf(&r);
    gl.translated(-eye[0], -eye[1], -eye[2]);
}

/// `m * v` for a column-major 4x4 matrix.
fn mul_vec(m: &[f64; 16], v: [f64; 4]) -> [f64; 4] {
    let mut out = [0.0; 4];
    for (i, o) in out.iter_mut().enumerate() {
        *o = v[0] * m[i] + v[1] * m[4 + i] + v[2] * m[8 + i] + v[3] * m[12 + i];
    }
    out
}

/// `a * b` for column-major 4x4 matrices.
fn mul_mat(a: &[f64; 16], b: &[f64; 16]) -> [f64; 16] {
    let mut out = [0.0; 16];
    for c in 0..4 {
        for r in 0..4 {
            out[4 * c + r] = (0..4).map(|k| a[4 * k + r] * b[4 * c + k]).sum();
        }
    }
    out
}

/// The inverse of a 4x4 matrix by Gauss-Jordan elimination with partial
/// pivoting, or `None` when it is singular.
pub fn invert(m: &[f64; 16]) -> Option<[f64; 16]> {
    // Work on rows of [M | I] with M in row-major order.
    let mut a = [[0.0f64; 8]; 4];
    for (r, row) in a.iter_mut().enumerate() {
        for c in 0..4 {
            row[c] = m[4 * c + r];
        }
        row[4 + r] = 1.0;
    }
    for col in 0..4 {
        let pivot = (col..4)
            .max_by(|&x, &y| a[x][col].abs().total_cmp(&a[y][col].abs()))
            .unwrap_or(col);
        if a[pivot][col] == 0.0 || !a[pivot][col].is_finite() {
            return None;
        }
        a.swap(col, pivot);
        let p = a[col][col];
        for v in a[col].iter_mut() {
            *v /= p;
        }
        let pivot_row = a[col];
        for (r, row) in a.iter_mut().enumerate() {
            let f = row[col];
            if r != col && f != 0.0 {
                for (v, p) in row.iter_mut().zip(pivot_row) {
                    *v -= f * p;
                }
            }
        }
    }
    let mut inv = [0.0; 16];
    for (r, row) in a.iter().enumerate() {
        for c in 0..4 {
            inv[4 * c + r] = row[4 + c];
        }
    }
    Some(inv)
}

/// `gluProject`: object coordinates to window coordinates. Returns
/// `GL_FALSE` (and leaves `win` alone) when the clip-space w is 0.
pub fn project(
    obj: [f64; 3],
    model: &[f64; 16],
    proj: &[f64; 16],
    viewport: &[i32; 4],
    win: &mut [f64; 3],
) -> u8 {
    let eye = mul_vec(model, [obj[0], obj[1], obj[2], 1.0]);
    let clip = mul_vec(proj, eye);
    if clip[3] == 0.0 {
        return GL_FALSE;
    }
    let ndc = [clip[0] / clip[3], clip[1] / clip[3], clip[2] / clip[3]];
    let unit = ndc.map(|v| v * 0.5 + 0.5);
    win[0] = unit[0] * f64::from(viewport[2]) + f64::from(viewport[0]);
    win[1] = unit[1] * f64::from(viewport[3]) + f64::from(viewport[1]);
    win[2] = unit[2];
    GL_TRUE
}

/// `gluUnProject`: window coordinates back to object coordinates. Returns
/// `GL_FALSE` (and leaves `obj` alone) when `proj * model` is singular or
/// the resulting w is 0.
pub fn unproject(
    win: [f64; 3],
    model: &[f64; 16],
    proj: &[f64; 16],
    viewport: &[i32; 4],
    obj: &mut [f64; 3],
) -> u8 {
    let Some(inv) = invert(&mul_mat(proj, model)) else {
        return GL_FALSE;
    };
    let x = (win[0] - f64::from(viewport[0])) / f64::from(viewport[2]);
    let y = (win[1] - f64::from(viewport[1])) / f64::from(viewport[3]);
    let v = [x * 2.0 - 1.0, y * 2.0 - 1.0, win[2] * 2.0 - 1.0, 1.0];
    let out = mul_vec(&inv, v);
    if out[3] == 0.0 {
        return GL_FALSE;
    }
    obj[0] = out[0] / out[3];
    obj[1] = out[1] / out[3];
    obj[2] = out[2] / out[3];
    GL_TRUE
}

/// `gluPickMatrix`: multiplies the current matrix by the one that maps the
/// `dx` x `dy` region centred on window point (`x`, `y`) of `viewport` onto
/// the whole viewport, as a translation then a scaling with single-precision
/// arguments (glTranslatef, glScalef, as Mesa's GLU issues them). Nothing
/// happens unless both sizes are positive.
pub fn pick_matrix<S: GlSink + ?Sized>(gl: &mut S, x: f64, y: f64, dx: f64, dy: f64, viewport: &[i32; 4]) {
    if !(dx > 0.0 && dy > 0.0) {
        return;
    }
    let [vx, vy, vw, vh] = viewport.map(f64::from);
    let f = |v: f64| f64::from(v as f32);
    gl.translated(f((vw - 2.0 * (x - vx)) / dx), f((vh - 2.0 * (y - vy)) / dy), 0.0);
    gl.scaled(f(vw / dx), f(vh / dy), 1.0);
}

/// `gluUnProject4`: window coordinates and clip w back to homogeneous object
/// coordinates (not divided by w), with the depth range `near`..`far`.
/// Returns `GL_FALSE` (and leaves `obj` alone) when `proj * model` is singular.
#[allow(clippy::too_many_arguments)]
pub fn unproject4(
    win: [f64; 4],
    model: &[f64; 16],
    proj: &[f64; 16],
    viewport: &[i32; 4],
    near: f64,
    far: f64,
    obj: &mut [f64; 4],
) -> u8 {
    let Some(inv) = invert(&mul_mat(proj, model)) else {
        return GL_FALSE;
    };
    let x = (win[0] - f64::from(viewport[0])) / f64::from(viewport[2]);
    let y = (win[1] - f64::from(viewport[1])) / f64::from(viewport[3]);
    let z = (win[2] - near) / (far - near);
    let out = mul_vec(&inv, [x * 2.0 - 1.0, y * 2.0 - 1.0, z * 2.0 - 1.0, win[3]]);
    *obj = out;
    GL_TRUE
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Values printed by Mesa's GLU through an interposed glMultMatrix*.
    #[test]
    fn matrices_equal_mesa_values() {
        let m = perspective_matrix(45.0, 1.0, 0.1, 100.0).unwrap();
        assert_eq!(m[0], 2.4142135623730949);
        assert_eq!(m[5], 2.4142135623730949);
        assert_eq!(m[10], -1.002002002002002);
        assert_eq!(m[11], -1.0);
        assert_eq!(m[14], -0.20020020020020018);
        assert_eq!(m[15], 0.0);
        assert!(perspective_matrix(45.0, 1.0, 1.0, 1.0).is_none());
        assert!(perspective_matrix(0.0, 1.0, 1.0, 2.0).is_none());
        assert!(perspective_matrix(45.0, 0.0, 1.0, 2.0).is_none());
        let r = look_at_rotation([1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [0.0, 0.0, 1.0]);
        let mesa: [f32; 16] = [
            0.707106769, -0.408248305, -0.577350318, 0.0, -0.707106769, -0.408248305, -0.577350318,
            0.0, 0.0, 0.816496611, -0.577350318, 0.0, 0.0, 0.0, 0.0, 1.0,
        ];
        assert_eq!(r, mesa);
        let o = ortho_matrix(0.0, 640.0, 0.0, 480.0, -1.0, 1.0).unwrap();
        assert_eq!((o[0], o[5], o[10], o[12], o[13], o[14]), (2.0 / 640.0, 2.0 / 480.0, -1.0, -1.0, -1.0, 0.0));
    }

    #[test]
    fn invert_round_trip() {
        let m = [
            0.8, 0.1, -0.3, 0.0, -0.2, 0.9, 0.1, 0.0, 0.3, 0.0, 0.95, 0.0, 1.0, -2.0, -7.0, 1.0,
        ];
        let inv = invert(&m).unwrap();
        let p = mul_mat(&m, &inv);
        for (i, v) in p.iter().enumerate() {
            assert!((v - IDENTITY[i]).abs() < 1e-12, "{i}: {v}");
        }
        let sing = [1.0, 2.0, 3.0, 4.0, 2.0, 4.0, 6.0, 8.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0];
        assert!(invert(&sing).is_none());
    }

    #[test]
    fn project_unproject_round_trip() {
        let model = [
            0.8, 0.1, -0.3, 0.0, -0.2, 0.9, 0.1, 0.0, 0.3, 0.0, 0.95, 0.0, 1.0, -2.0, -7.0, 1.0,
        ];
        let proj = perspective_matrix(45.0, 4.0 / 3.0, 0.5, 50.0).unwrap();
        let vp = [10, 20, 640, 480];
        for p in [[0.0, 0.0, 0.0], [1.0, 2.0, 3.0], [-0.5, 0.25, -4.0]] {
            let mut w = [0.0; 3];
            assert_eq!(project(p, &model, &proj, &vp, &mut w), GL_TRUE);
            let mut back = [0.0; 3];
            assert_eq!(unproject(w, &model, &proj, &vp, &mut back), GL_TRUE);
            for k in 0..3 {
                assert!((back[k] - p[k]).abs() < 1e-9, "{p:?} -> {w:?} -> {back:?}");
            }
        }
    }
}
