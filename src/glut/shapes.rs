#![allow(clippy::excessive_precision)]
//! GLUT's geometric shapes, with freeglut 3's vertices, normals, facet order
//! and slicing (so lit images match a freeglut program's), drawn on a
//! [`GlSink`] with glBegin/glNormal/glVertex/glEnd.
//!
//! freeglut builds the same primitives from vertex arrays; the primitives,
//! their vertex order and the per-vertex normals are what decide the pixels.
//! Polyhedra: solid = one GL_TRIANGLES batch (quads split (0,1,2)(0,2,3),
//! pentagons (0,1,2)(0,2,4)(4,2,3)) with one normal per face, wire = a
//! GL_LINE_LOOP per face. Round shapes: solid = GL_TRIANGLE_STRIPs around the
//! axis, wire = loops and strips or lines along the two subdivisions.

use crate::glu::GlSink;

const GL_LINES: u32 = 0x0001;
const GL_LINE_LOOP: u32 = 0x0002;
const GL_LINE_STRIP: u32 = 0x0003;
const GL_TRIANGLES: u32 = 0x0004;
const GL_TRIANGLE_STRIP: u32 = 0x0005;

/// Vertices with a normal each, and the primitives drawn from them by index.
struct Mesh {
    pos: Vec<[f32; 3]>,
    norm: Vec<[f32; 3]>,
}

/// The most vertices one round shape builds (400 MiB of mesh and indices):
/// beyond it, or when the memory is not there, the shape says so on stderr
/// and draws nothing (freeglut's allocation would fail and exit the program).
const MAX_VERTICES: usize = 1 << 24;

/// Whether a shape of `n` vertices (`None`: the count overflows) may be
/// built; prints why not.
fn fits(what: &str, asked: std::fmt::Arguments, n: Option<usize>) -> bool {
    if n.is_some_and(|n| n <= MAX_VERTICES) {
        return true;
    }
    eprintln!("swgl: glut{what}: {asked} need more than {MAX_VERTICES} vertices; nothing drawn");
    false
}

/// Room for `n` strip indices, or `None` (said on stderr).
fn indices(what: &str, n: usize) -> Option<Vec<usize>> {
    let mut v = Vec::new();
    if v.try_reserve_exact(n).is_err() {
        eprintln!("swgl: glut{what}: no memory for {n} indices; nothing drawn");
        return None;
    }
    Some(v)
}

impl Mesh {
    /// Room for `n` vertices, or `None` (said on stderr) when the memory is not there.
    fn with_capacity(what: &str, n: usize) -> Option<Mesh> {
        let mut m = Mesh { pos: Vec::new(), norm: Vec::new() };
        if m.pos.try_reserve_exact(n).is_err() || m.norm.try_reserve_exact(n).is_err() {
            eprintln!("swgl: glut{what}: no memory for {n} vertices; nothing drawn");
            return None;
        }
        Some(m)
    }

    fn push(&mut self, p: [f32; 3], n: [f32; 3]) {
        self.pos.push(p);
        self.norm.push(n);
    }

    /// One primitive of `mode` through the vertices `idx`.
    fn draw(&self, gl: &mut impl GlSink, mode: u32, idx: impl IntoIterator<Item = usize>) {
        gl.begin(mode);
        for i in idx {
            let [nx, ny, nz] = self.norm[i];
            let [x, y, z] = self.pos[i];
            gl.normal3f(nx, ny, nz);
            gl.vertex3f(x, y, z);
        }
        gl.end();
    }
}

/// `n` samples of a circle (half a circle with `half`), plus the first again
/// (or the half circle's end, angle π); a negative `n` runs backwards.
/// The angle step is a float, the sines are taken in double, as freeglut does.
fn circle(n: i32, half: bool) -> (Vec<f32>, Vec<f32>) {
    let size = n.unsigned_abs() as usize;
    let step = (if half { 1.0 } else { 2.0 }) * std::f32::consts::PI / (if n == 0 { 1 } else { n }) as f32;
    let mut sin = vec![0.0f32; size + 1];
    let mut cos = vec![1.0f32; size + 1];
    for i in 1..size {
        let a = f64::from(step * i as f32);
        sin[i] = a.sin() as f32;
        cos[i] = a.cos() as f32;
    }
    if half {
        sin[size] = 0.0;
        cos[size] = -1.0;
    } else {
        sin[size] = sin[0];
        cos[size] = cos[0];
    }
    (sin, cos)
}

// ---------------------------------------------------------------- polyhedra

/// A polyhedron: corner positions, faces (corner indices, counter-clockwise
/// from outside) and one normal per face.
struct Polyhedron<'a> {
    corners: &'a [[f32; 3]],
    faces: &'a [&'a [usize]],
    normals: &'a [[f32; 3]],
}

fn draw_polyhedron(gl: &mut impl GlSink, p: &Polyhedron, scale: f32, wire: bool) {
    let corner = |i: usize| p.corners[i].map(|c| scale * c);
    if wire {
        for (face, n) in p.faces.iter().zip(p.normals) {
            gl.begin(GL_LINE_LOOP);
            for &c in face.iter() {
                let [x, y, z] = corner(c);
                gl.normal3f(n[0], n[1], n[2]);
                gl.vertex3f(x, y, z);
            }
            gl.end();
        }
        return;
    }
    gl.begin(GL_TRIANGLES);
    for (face, n) in p.faces.iter().zip(p.normals) {
        let split: &[usize] = match face.len() {
            3 => &[0, 1, 2],
            4 => &[0, 1, 2, 0, 2, 3],
            _ => &[0, 1, 2, 0, 2, 4, 4, 2, 3],
        };
        for &k in split {
            let [x, y, z] = corner(face[k]);
            gl.normal3f(n[0], n[1], n[2]);
            gl.vertex3f(x, y, z);
        }
    }
    gl.end();
}

const CUBE_CORNERS: [[f32; 3]; 8] = [
    [0.5, 0.5, 0.5],
    [-0.5, 0.5, 0.5],
    [-0.5, -0.5, 0.5],
    [0.5, -0.5, 0.5],
    [0.5, -0.5, -0.5],
    [0.5, 0.5, -0.5],
    [-0.5, 0.5, -0.5],
    [-0.5, -0.5, -0.5],
];
const CUBE_FACES: [&[usize]; 6] = [&[0, 1, 2, 3], &[0, 3, 4, 5], &[0, 5, 6, 1], &[1, 6, 7, 2], &[7, 4, 3, 2], &[4, 7, 6, 5]];
const CUBE_NORMALS: [[f32; 3]; 6] =
    [[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]];

/// glutSolidCube / glutWireCube: edge `size`, centred on the origin.
pub fn cube(gl: &mut impl GlSink, size: f64, wire: bool) {
    let p = Polyhedron { corners: &CUBE_CORNERS, faces: &CUBE_FACES, normals: &CUBE_NORMALS };
    draw_polyhedron(gl, &p, size as f32, wire);
}

/// The golden ratio φ and 1/φ: the dodecahedron's coordinates.
const PHI: f32 = 1.618_033_988_75;
const IPHI: f32 = 0.618_033_988_75;

const DODECA_CORNERS: [[f32; 3]; 20] = [
    [0.0, PHI, IPHI],
    [-1.0, 1.0, 1.0],
    [-IPHI, 0.0, PHI],
    [IPHI, 0.0, PHI],
    [1.0, 1.0, 1.0],
    [0.0, PHI, -IPHI],
    [1.0, 1.0, -1.0],
    [IPHI, 0.0, -PHI],
    [-IPHI, 0.0, -PHI],
    [-1.0, 1.0, -1.0],
    [0.0, -PHI, IPHI],
    [1.0, -1.0, 1.0],
    [-1.0, -1.0, 1.0],
    [0.0, -PHI, -IPHI],
    [-1.0, -1.0, -1.0],
    [1.0, -1.0, -1.0],
    [PHI, -IPHI, 0.0],
    [PHI, IPHI, 0.0],
    [-PHI, IPHI, 0.0],
    [-PHI, -IPHI, 0.0],
];
const DODECA_FACES: [&[usize]; 12] = [
    &[0, 1, 2, 3, 4],
    &[5, 6, 7, 8, 9],
    &[10, 11, 3, 2, 12],
    &[13, 14, 8, 7, 15],
    &[3, 11, 16, 17, 4],
    &[2, 1, 18, 19, 12],
    &[7, 6, 17, 16, 15],
    &[8, 14, 19, 18, 9],
    &[17, 6, 5, 0, 4],
    &[16, 11, 10, 13, 15],
    &[18, 1, 0, 5, 9],
    &[19, 14, 13, 10, 12],
];
/// Unit face normals: (0, ±a, ±b), (±b, 0, ±a), (±a, ±b, 0), a = 1/√(φ²+1), b = φa.
const DA: f32 = 0.525_731_112_119;
const DB: f32 = 0.850_650_808_354;
const DODECA_NORMALS: [[f32; 3]; 12] = [
    [0.0, DA, DB],
    [0.0, DA, -DB],
    [0.0, -DA, DB],
    [0.0, -DA, -DB],
    [DB, 0.0, DA],
    [-DB, 0.0, DA],
    [DB, 0.0, -DA],
    [-DB, 0.0, -DA],
    [DA, DB, 0.0],
    [DA, -DB, 0.0],
    [-DA, DB, 0.0],
    [-DA, -DB, 0.0],
];

/// glutSolidDodecahedron / glutWireDodecahedron: radius √3.
pub fn dodecahedron(gl: &mut impl GlSink, wire: bool) {
    let p = Polyhedron { corners: &DODECA_CORNERS, faces: &DODECA_FACES, normals: &DODECA_NORMALS };
    draw_polyhedron(gl, &p, 1.0, wire);
}

const OCTA_CORNERS: [[f32; 3]; 6] =
    [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]];
const OCTA_FACES: [&[usize]; 8] =
    [&[0, 1, 2], &[0, 5, 1], &[0, 2, 4], &[0, 4, 5], &[3, 2, 1], &[3, 1, 5], &[3, 4, 2], &[3, 5, 4]];
const R3: f32 = 0.577_350_269_189;
const OCTA_NORMALS: [[f32; 3]; 8] = [
    [R3, R3, R3],
    [R3, R3, -R3],
    [R3, -R3, R3],
    [R3, -R3, -R3],
    [-R3, R3, R3],
    [-R3, R3, -R3],
    [-R3, -R3, R3],
    [-R3, -R3, -R3],
];

/// glutSolidOctahedron / glutWireOctahedron: radius 1.
pub fn octahedron(gl: &mut impl GlSink, wire: bool) {
    let p = Polyhedron { corners: &OCTA_CORNERS, faces: &OCTA_FACES, normals: &OCTA_NORMALS };
    draw_polyhedron(gl, &p, 1.0, wire);
}

/// Tetrahedron corners: (1,0,0), (−1/3, 2√2/3, 0), (−1/3, −√2/3, ±√6/3).
const T1: f32 = 0.333_333_333_333;
const T2: f32 = 0.942_809_041_582;
const T3: f32 = 0.471_404_520_791;
const T4: f32 = 0.816_496_580_928;
const TETRA_CORNERS: [[f32; 3]; 4] = [[1.0, 0.0, 0.0], [-T1, T2, 0.0], [-T1, -T3, T4], [-T1, -T3, -T4]];
const TETRA_FACES: [&[usize]; 4] = [&[1, 3, 2], &[0, 2, 3], &[0, 3, 1], &[0, 1, 2]];
/// Each face's normal is minus the corner not on it.
const TETRA_NORMALS: [[f32; 3]; 4] = [[-1.0, 0.0, 0.0], [T1, -T2, 0.0], [T1, T3, -T4], [T1, T3, T4]];

/// glutSolidTetrahedron / glutWireTetrahedron: radius 1.
pub fn tetrahedron(gl: &mut impl GlSink, wire: bool) {
    let p = Polyhedron { corners: &TETRA_CORNERS, faces: &TETRA_FACES, normals: &TETRA_NORMALS };
    draw_polyhedron(gl, &p, 1.0, wire);
}

/// Icosahedron corners: the poles (±1, 0, 0) and two rings at x = ±1/√5.
const I1: f32 = 0.447_213_595_5;
const I2: f32 = 0.894_427_191;
const I3: f32 = 0.276_393_202_252;
const I4: f32 = 0.850_650_808_354;
const I5: f32 = 0.723_606_797_748;
const I6: f32 = 0.525_731_112_119;
const ICOSA_CORNERS: [[f32; 3]; 12] = [
    [1.0, 0.0, 0.0],
    [I1, I2, 0.0],
    [I1, I3, I4],
    [I1, -I5, I6],
    [I1, -I5, -I6],
    [I1, I3, -I4],
    [-I1, -I2, 0.0],
    [-I1, -I3, I4],
    [-I1, I5, I6],
    [-I1, I5, -I6],
    [-I1, -I3, -I4],
    [-1.0, 0.0, 0.0],
];
const ICOSA_FACES: [&[usize]; 20] = [
    &[0, 1, 2],
    &[0, 2, 3],
    &[0, 3, 4],
    &[0, 4, 5],
    &[0, 5, 1],
    &[1, 8, 2],
    &[2, 7, 3],
    &[3, 6, 4],
    &[4, 10, 5],
    &[5, 9, 1],
    &[1, 9, 8],
    &[2, 8, 7],
    &[3, 7, 6],
    &[4, 6, 10],
    &[5, 10, 9],
    &[11, 9, 10],
    &[11, 8, 9],
    &[11, 7, 8],
    &[11, 6, 7],
    &[11, 10, 6],
];

/// The icosahedron's face normals are the (not normalized, length ≈ 0.96)
/// cross products (v1 − v0) × (v2 − v0), as freeglut's table holds them.
fn icosa_normals() -> [[f32; 3]; 20] {
    let v = |i: usize| ICOSA_CORNERS[i].map(f64::from);
    std::array::from_fn(|f| {
        let [a, b, c] = [v(ICOSA_FACES[f][0]), v(ICOSA_FACES[f][1]), v(ICOSA_FACES[f][2])];
        let e1 = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        let e2 = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
        [
            (e1[1] * e2[2] - e1[2] * e2[1]) as f32,
            (e1[2] * e2[0] - e1[0] * e2[2]) as f32,
            (e1[0] * e2[1] - e1[1] * e2[0]) as f32,
        ]
    })
}

/// glutSolidIcosahedron / glutWireIcosahedron: radius 1.
pub fn icosahedron(gl: &mut impl GlSink, wire: bool) {
    let normals = icosa_normals();
    let p = Polyhedron { corners: &ICOSA_CORNERS, faces: &ICOSA_FACES, normals: &normals };
    draw_polyhedron(gl, &p, 1.0, wire);
}

const S2: f32 = 0.707_106_781_187;
const RHOMBIC_CORNERS: [[f32; 3]; 14] = [
    [0.0, 0.0, 1.0],
    [S2, 0.0, 0.5],
    [0.0, S2, 0.5],
    [-S2, 0.0, 0.5],
    [0.0, -S2, 0.5],
    [S2, S2, 0.0],
    [-S2, S2, 0.0],
    [-S2, -S2, 0.0],
    [S2, -S2, 0.0],
    [S2, 0.0, -0.5],
    [0.0, S2, -0.5],
    [-S2, 0.0, -0.5],
    [0.0, -S2, -0.5],
    [0.0, 0.0, -1.0],
];
const RHOMBIC_FACES: [&[usize]; 12] = [
    &[0, 1, 5, 2],
    &[0, 2, 6, 3],
    &[0, 3, 7, 4],
    &[0, 4, 8, 1],
    &[5, 10, 6, 2],
    &[6, 11, 7, 3],
    &[7, 12, 8, 4],
    &[8, 9, 5, 1],
    &[5, 9, 13, 10],
    &[6, 10, 13, 11],
    &[7, 11, 13, 12],
    &[8, 12, 13, 9],
];
/// The slanted faces' normals have length √2/2, as in freeglut.
const Q: f32 = 0.353_553_390_594;
const RHOMBIC_NORMALS: [[f32; 3]; 12] = [
    [Q, Q, 0.5],
    [-Q, Q, 0.5],
    [-Q, -Q, 0.5],
    [Q, -Q, 0.5],
    [0.0, 1.0, 0.0],
    [-1.0, 0.0, 0.0],
    [0.0, -1.0, 0.0],
    [1.0, 0.0, 0.0],
    [Q, Q, -0.5],
    [-Q, Q, -0.5],
    [-Q, -Q, -0.5],
    [Q, -Q, -0.5],
];

/// glutSolidRhombicDodecahedron / glutWireRhombicDodecahedron.
pub fn rhombic_dodecahedron(gl: &mut impl GlSink, wire: bool) {
    let p = Polyhedron { corners: &RHOMBIC_CORNERS, faces: &RHOMBIC_FACES, normals: &RHOMBIC_NORMALS };
    draw_polyhedron(gl, &p, 1.0, wire);
}

// ------------------------------------------------------------ round shapes

/// Draws `strips` triangle strips of `len` indices each from `idx`.
fn strips(gl: &mut impl GlSink, m: &Mesh, idx: &[usize], len: usize) {
    for s in idx.chunks(len) {
        m.draw(gl, GL_TRIANGLE_STRIP, s.iter().copied());
    }
}

/// glutSolidSphere / glutWireSphere: the z axis through the poles; vertex 0
/// is the top (+z) pole, then `stacks − 1` rings of `slices` vertices going
/// clockwise seen from +z, then the bottom pole.
pub fn sphere(gl: &mut impl GlSink, radius: f64, slices: i32, stacks: i32, wire: bool) {
    if slices <= 0 || stacks < 2 {
        return;
    }
    let radius = radius as f32;
    let (sl, st) = (slices as usize, stacks as usize);
    let what = if wire { "WireSphere" } else { "SolidSphere" };
    // The strip indices are the most: (slices + 1) * 2 * stacks.
    if !fits(what, format_args!("{slices} x {stacks} subdivisions"), (sl + 1).checked_mul(2 * st)) {
        return;
    }
    let (sin1, cos1) = circle(-slices, false);
    let (sin2, cos2) = circle(stacks, true);
    let Some(mut m) = Mesh::with_capacity(what, sl * (st - 1) + 2) else { return };
    m.push([0.0, 0.0, radius], [0.0, 0.0, 1.0]);
    for i in 1..st {
        for j in 0..sl {
            let (x, y, z) = (cos1[j] * sin2[i], sin1[j] * sin2[i], cos2[i]);
            m.push([x * radius, y * radius, z * radius], [x, y, z]);
        }
    }
    m.push([0.0, 0.0, -radius], [0.0, 0.0, -1.0]);
    let last = m.pos.len() - 1;
    if wire {
        for i in 0..sl {
            let column = (0..st - 1).map(|j| 1 + i + j * sl);
            m.draw(gl, GL_LINE_STRIP, std::iter::once(0).chain(column).chain(std::iter::once(last)));
        }
        for i in 0..st - 1 {
            m.draw(gl, GL_LINE_LOOP, (0..sl).map(|j| 1 + i * sl + j));
        }
        return;
    }
    let Some(mut idx) = indices(what, (sl + 1) * 2 * st) else { return };
    for j in 0..=sl {
        idx.extend([1 + j % sl, 0]);
    }
    for i in 0..st - 2 {
        let o = 1 + i * sl;
        for j in 0..=sl {
            idx.extend([o + j % sl + sl, o + j % sl]);
        }
    }
    let o = 1 + (st - 2) * sl;
    for j in 0..=sl {
        idx.extend([last, o + j % sl]);
    }
    strips(gl, &m, &idx, (sl + 1) * 2);
}

/// The vertices of a cone or cylinder: centre 0 and ring 1..=slices at z = 0
/// facing −z, then `stacks + 1` rings with side normals `side(j)` stepping z
/// by `height / stacks` and the radius by `−r_step`.
fn axial_rings(
    what: &str,
    r0: f32,
    height: f32,
    slices: usize,
    stacks: usize,
    r_step: f32,
    side: impl Fn(f32, f32) -> [f32; 3],
) -> Option<(Mesh, Vec<f32>, Vec<f32>, f32)> {
    // The strip indices are the most: (slices + 1) * 2 * (stacks + 2).
    if !fits(what, format_args!("{slices} x {stacks} subdivisions"), (slices + 1).checked_mul(2 * (stacks + 2))) {
        return None;
    }
    let (sin, cos) = circle(-(slices as i32), false);
    let z_step = height / stacks as f32;
    let mut m = Mesh::with_capacity(what, slices * (stacks + 3) + 2)?;
    m.push([0.0, 0.0, 0.0], [0.0, 0.0, -1.0]);
    for j in 0..slices {
        m.push([cos[j] * r0, sin[j] * r0, 0.0], [0.0, 0.0, -1.0]);
    }
    let (mut z, mut r) = (0.0f32, r0);
    for _ in 0..=stacks {
        for j in 0..slices {
            m.push([cos[j] * r, sin[j] * r, z], side(cos[j], sin[j]));
        }
        z += z_step;
        r -= r_step;
    }
    Some((m, sin, cos, z - z_step))
}

/// The side and bottom strips shared by the cone and the cylinder.
fn axial_strips(what: &str, slices: usize, stacks: usize) -> Option<Vec<usize>> {
    let mut idx = indices(what, (slices + 1) * 2 * (stacks + 2))?;
    for j in 0..=slices {
        idx.extend([0, 1 + j % slices]);
    }
    for i in 0..stacks {
        let o = 1 + (i + 1) * slices;
        for j in 0..=slices {
            idx.extend([o + j % slices, o + j % slices + slices]);
        }
    }
    Some(idx)
}

/// The wire slices: one segment per slice from the first side ring to the last.
fn axial_slice_lines(m: &Mesh, gl: &mut impl GlSink, slices: usize, stacks: usize) {
    m.draw(gl, GL_LINES, (0..slices).flat_map(|i| [1 + i + slices, 1 + i + (stacks + 1) * slices]));
}

/// glutSolidCone / glutWireCone: base radius `base` at z = 0, apex at z = `height`.
pub fn cone(gl: &mut impl GlSink, base: f64, height: f64, slices: i32, stacks: i32, wire: bool) {
    if slices <= 0 || stacks < 1 {
        return;
    }
    let (b, h) = (base as f32, height as f32);
    let (sl, st) = (slices as usize, stacks as usize);
    let len = f64::from(h * h + b * b).sqrt();
    let cosn = (f64::from(h) / len) as f32;
    let sinn = (f64::from(b) / len) as f32;
    let what = if wire { "WireCone" } else { "SolidCone" };
    let Some((m, ..)) = axial_rings(what, b, h, sl, st, b / st as f32, |c, s| [c * cosn, s * cosn, sinn]) else { return };
    if wire {
        axial_slice_lines(&m, gl, sl, st);
        for i in 0..st {
            m.draw(gl, GL_LINE_LOOP, (0..sl).map(|j| 1 + (i + 1) * sl + j));
        }
        return;
    }
    let Some(idx) = axial_strips(what, sl, st) else { return };
    strips(gl, &m, &idx, (sl + 1) * 2);
}

/// glutSolidCylinder / glutWireCylinder: radius `radius` from z = 0 to z = `height`, capped.
pub fn cylinder(gl: &mut impl GlSink, radius: f64, height: f64, slices: i32, stacks: i32, wire: bool) {
    if slices <= 0 || stacks < 1 {
        return;
    }
    let (r, h) = (radius as f32, height as f32);
    let (sl, st) = (slices as usize, stacks as usize);
    let what = if wire { "WireCylinder" } else { "SolidCylinder" };
    let Some((mut m, sin, cos, z_top)) = axial_rings(what, r, h, sl, st, 0.0, |c, s| [c, s, 0.0]) else { return };
    for j in 0..sl {
        m.push([cos[j] * r, sin[j] * r, z_top], [0.0, 0.0, 1.0]);
    }
    m.push([0.0, 0.0, h], [0.0, 0.0, 1.0]);
    let last = m.pos.len() - 1;
    if wire {
        axial_slice_lines(&m, gl, sl, st);
        for i in 0..=st {
            m.draw(gl, GL_LINE_LOOP, (0..sl).map(|j| 1 + (i + 1) * sl + j));
        }
        return;
    }
    let Some(mut idx) = axial_strips(what, sl, st) else { return };
    let o = 1 + (st + 2) * sl;
    for j in 0..=sl {
        idx.extend([o + j % sl, last]);
    }
    strips(gl, &m, &idx, (sl + 1) * 2);
}

/// glutSolidTorus / glutWireTorus: around the z axis; `inner` is the tube's
/// radius, `outer` the distance of its centre from the axis.
pub fn torus(gl: &mut impl GlSink, inner: f64, outer: f64, sides: i32, rings: i32, wire: bool) {
    if sides < 2 || rings < 2 {
        return;
    }
    let (ir, or) = (inner as f32, outer as f32);
    let (ns, nr) = (sides as usize, rings as usize);
    let what = if wire { "WireTorus" } else { "SolidTorus" };
    // The strip indices are the most: (rings + 1) * 2 * sides.
    if !fits(what, format_args!("{sides} x {rings} subdivisions"), (nr + 1).checked_mul(2 * ns)) {
        return;
    }
    let (spsi, cpsi) = circle(rings, false);
    let (sphi, cphi) = circle(-sides, false);
    let Some(mut m) = Mesh::with_capacity(what, ns * nr) else { return };
    for j in 0..nr {
        for i in 0..ns {
            let d = or + cphi[i] * ir;
            m.push([cpsi[j] * d, spsi[j] * d, sphi[i] * ir], [cpsi[j] * cphi[i], spsi[j] * cphi[i], sphi[i]]);
        }
    }
    if wire {
        for j in 0..nr {
            m.draw(gl, GL_LINE_LOOP, (0..ns).map(|i| j * ns + i));
        }
        for i in 0..ns {
            m.draw(gl, GL_LINE_LOOP, (0..nr).map(|j| j * ns + i));
        }
        return;
    }
    let Some(mut idx) = indices(what, (nr + 1) * 2 * ns) else { return };
    for i in 0..ns {
        let next = if i == ns - 1 { 0 } else { i + 1 };
        for j in 0..=nr {
            let j = j % nr;
            idx.extend([j * ns + i, j * ns + next]);
        }
    }
    strips(gl, &m, &idx, (nr + 1) * 2);
}

/// glutSolidSierpinskiSponge / glutWireSierpinskiSponge: `levels` times, a
/// tetrahedron is replaced by the four of half its size at its corners; at
/// level 0 one tetrahedron of radius `scale` around `offset`, drawn as
/// glutSolidTetrahedron / glutWireTetrahedron draw theirs. Solid: one
/// GL_TRIANGLES batch of every face; wire: a GL_LINE_LOOP per face. The
/// sub-tetrahedra come in corner order (freeglut's vertex order).
pub fn sierpinski_sponge(gl: &mut impl GlSink, levels: i32, offset: [f64; 3], scale: f64, wire: bool) {
    if levels < 0 {
        return;
    }
    let what = if wire { "WireSierpinskiSponge" } else { "SolidSierpinskiSponge" };
    // 12 vertices per tetrahedron, 4^levels tetrahedra.
    let n = 4usize.checked_pow(levels.min(64) as u32).and_then(|t| t.checked_mul(12));
    if !fits(what, format_args!("{levels} levels"), n) {
        return;
    }
    fn visit(levels: i32, offset: [f64; 3], scale: f32, each: &mut impl FnMut([f64; 3], f32)) {
        if levels == 0 {
            each(offset, scale);
            return;
        }
        let half = scale / 2.0;
        for c in &TETRA_CORNERS {
            let o = std::array::from_fn(|k| offset[k] + f64::from(half * c[k]));
            visit(levels - 1, o, half, each);
        }
    }
    let corner = |o: [f64; 3], s: f32, c: usize| -> [f32; 3] { std::array::from_fn(|k| o[k] as f32 + s * TETRA_CORNERS[c][k]) };
    if wire {
        visit(levels, offset, scale as f32, &mut |o, s| {
            for (face, n) in TETRA_FACES.iter().zip(&TETRA_NORMALS) {
                gl.begin(GL_LINE_LOOP);
                for &c in face.iter() {
                    let [x, y, z] = corner(o, s, c);
                    gl.normal3f(n[0], n[1], n[2]);
                    gl.vertex3f(x, y, z);
                }
                gl.end();
            }
        });
        return;
    }
    gl.begin(GL_TRIANGLES);
    visit(levels, offset, scale as f32, &mut |o, s| {
        for (face, n) in TETRA_FACES.iter().zip(&TETRA_NORMALS) {
            for &c in face.iter() {
                let [x, y, z] = corner(o, s, c);
                gl.normal3f(n[0], n[1], n[2]);
                gl.vertex3f(x, y, z);
            }
        }
    });
    gl.end();
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Default)]
    struct Count {
        prims: Vec<(u32, usize)>,
    }
    impl GlSink for Count {
        fn begin(&mut self, mode: u32) {
            self.prims.push((mode, 0));
        }
        fn end(&mut self) {}
        fn vertex3f(&mut self, _: f32, _: f32, _: f32) {
            self.prims.last_mut().unwrap().1 += 1;
        }
        fn normal3f(&mut self, _: f32, _: f32, _: f32) {}
        fn tex_coord2f(&mut self, _: f32, _: f32) {}
        fn mult_matrixd(&mut self, _: &[f64; 16]) {}
    }

    #[test]
    fn primitive_counts() {
        let mut c = Count::default();
        sphere(&mut c, 1.0, 8, 4, false);
        assert_eq!(c.prims, vec![(GL_TRIANGLE_STRIP, 18); 4]);
        let mut c = Count::default();
        sphere(&mut c, 1.0, 8, 4, true);
        assert_eq!(c.prims.len(), 8 + 3);
        let mut c = Count::default();
        cylinder(&mut c, 1.0, 2.0, 6, 2, false);
        assert_eq!(c.prims, vec![(GL_TRIANGLE_STRIP, 14); 4]);
        let mut c = Count::default();
        torus(&mut c, 0.2, 1.0, 5, 7, false);
        assert_eq!(c.prims, vec![(GL_TRIANGLE_STRIP, 16); 5]);
        let mut c = Count::default();
        dodecahedron(&mut c, false);
        assert_eq!(c.prims, vec![(GL_TRIANGLES, 108)]);
        let mut c = Count::default();
        cube(&mut c, 1.0, true);
        assert_eq!(c.prims, vec![(GL_LINE_LOOP, 4); 6]);
    }

    #[test]
    fn icosahedron_normals_are_freeglut_cross_products() {
        let n = icosa_normals();
        assert!((n[0][0] - 0.760_845_2).abs() < 1e-5 && (n[0][1] - 0.470_228_2).abs() < 1e-5);
        assert!((n[2][1] + 0.581_234).abs() < 1e-5 && n[2][2].abs() < 1e-6);
    }
}
