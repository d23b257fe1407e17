//! Eight configurations at once: forward kinematics compiled per robot from its URDF tree and
//! the distance tests of the sphere check, in `f32x8` lanes (stable Rust, the `wide` crate:
//! AVX where the build enables it, two SSE halves otherwise).

use kinematics::urdf::{Motion, UrdfTree};
use nalgebra::{Isometry3, Matrix3, Point3, Vector3};
use wide::{f32x8, CmpLe, CmpLt};

/// Lanes per batch.
pub const LANES: usize = 8;

/// Eight values.
pub type F = f32x8;

fn splat(v: f64) -> F {
    F::splat(v as f32)
}

/// Eight points.
#[derive(Debug, Clone, Copy)]
pub struct P3 {
    pub x: F,
    pub y: F,
    pub z: F,
}

impl P3 {
    pub fn splat(p: &Point3<f64>) -> Self {
        Self {
            x: splat(p.x),
            y: splat(p.y),
            z: splat(p.z),
        }
    }

    fn sub(&self, o: &Self) -> Self {
        Self {
            x: self.x - o.x,
            y: self.y - o.y,
            z: self.z - o.z,
        }
    }

    fn dot(&self, o: &Self) -> F {
        self.x.mul_add(o.x, self.y.mul_add(o.y, self.z * o.z))
    }

    fn norm2(&self) -> F {
        self.dot(self)
    }
}

/// Eight rigid poses: rotation (row-major) and translation.
#[derive(Debug, Clone, Copy)]
pub struct Pose8 {
    pub r: [[F; 3]; 3],
    pub t: [F; 3],
}

impl Pose8 {
    pub fn constant(iso: &Isometry3<f64>) -> Self {
        let m = iso.rotation.to_rotation_matrix();
        let m = m.matrix();
        let mut r = [[F::ZERO; 3]; 3];
        for (i, row) in r.iter_mut().enumerate() {
            for (j, v) in row.iter_mut().enumerate() {
                *v = splat(m[(i, j)]);
            }
        }
        let t = iso.translation.vector;
        Self {
            r,
            t: [splat(t.x), splat(t.y), splat(t.z)],
        }
    }

    /// A point given in the posed frame, in the parent frame.
    #[inline]
    pub fn apply(&self, p: &[f32; 3]) -> P3 {
        let (x, y, z) = (F::splat(p[0]), F::splat(p[1]), F::splat(p[2]));
        let row = |i: usize| {
            self.r[i][0].mul_add(
                x,
                self.r[i][1].mul_add(y, self.r[i][2].mul_add(z, self.t[i])),
            )
        };
        P3 {
            x: row(0),
            y: row(1),
            z: row(2),
        }
    }
}

/// How a compiled joint moves its child.
#[derive(Debug, Clone, Copy)]
enum Op {
    Fixed,
    /// Rotation about the joint frame's x, y or z axis (index), the sign of the axis.
    RevoluteAxis(usize, f32),
    /// Rotation about a unit axis.
    Revolute([f32; 3]),
    /// Translation along a unit axis of the joint frame, pre-rotated by the origin.
    Prismatic([f32; 3]),
}

#[derive(Debug, Clone, Copy)]
struct Step {
    parent: usize,
    child: usize,
    /// The origin's rotation (row-major) and translation.
    r: [[f32; 3]; 3],
    t: [f32; 3],
    /// When the origin's rotation is a signed permutation (the URDFs' right angles): column
    /// `j` is `sign * e[axis]`, so the parent's rotation times it is a signed pick of the
    /// parent's columns, no multiplication.
    perm: Option<[(usize, f32); 3]>,
    op: Op,
    index: usize,
}

/// The signed permutation `m` is, if it is one.
fn signed_permutation(m: &Matrix3<f64>) -> Option<[(usize, f32); 3]> {
    let mut out = [(0, 0.0f32); 3];
    for (j, o) in out.iter_mut().enumerate() {
        let col = m.column(j);
        let i = (0..3).find(|&i| (col[i].abs() - 1.0).abs() < 1e-12)?;
        if (0..3).any(|k| k != i && col[k].abs() > 1e-12) {
            return None;
        }
        *o = (i, col[i].signum() as f32);
    }
    Some(out)
}

/// Forward kinematics of one robot compiled for lanes: the joints that lead to a link with
/// spheres, in topological order, each specialised to its axis.
#[derive(Debug, Clone)]
pub struct Fk8 {
    steps: Vec<Step>,
    links: usize,
}

fn rot(m: &Matrix3<f64>) -> [[f32; 3]; 3] {
    let mut r = [[0.0f32; 3]; 3];
    for (i, row) in r.iter_mut().enumerate() {
        for (j, v) in row.iter_mut().enumerate() {
            *v = m[(i, j)] as f32;
        }
    }
    r
}

impl Fk8 {
    /// The steps of `tree` needed to pose the links flagged in `needed` (their ancestors too).
    pub fn new(tree: &UrdfTree, needed: &[bool]) -> Self {
        let mut keep = needed.to_vec();
        // Children come after parents: walking back marks every ancestor of a needed link.
        for j in tree.joints.iter().rev() {
            if keep[j.child] {
                keep[j.parent] = true;
            }
        }
        let steps = tree
            .joints
            .iter()
            .filter(|j| keep[j.child])
            .map(|j| {
                let m = j.origin.rotation.to_rotation_matrix().into_inner();
                let t = j.origin.translation.vector;
                let op = match j.motion {
                    None => Op::Fixed,
                    Some(Motion::Revolute(axis)) => {
                        let a = axis.into_inner();
                        match (0..3).find(|&i| (a[i].abs() - 1.0).abs() < 1e-12) {
                            Some(i) => Op::RevoluteAxis(i, a[i].signum() as f32),
                            None => Op::Revolute([a.x as f32, a.y as f32, a.z as f32]),
                        }
                    }
                    Some(Motion::Prismatic(axis)) => {
                        let a: Vector3<f64> = m * axis.into_inner();
                        Op::Prismatic([a.x as f32, a.y as f32, a.z as f32])
                    }
                };
                Step {
                    parent: j.parent,
                    child: j.child,
                    perm: signed_permutation(&m),
                    r: rot(&m),
                    t: [t.x as f32, t.y as f32, t.z as f32],
                    op,
                    index: j.index.unwrap_or(usize::MAX),
                }
            })
            .collect();
        Self {
            steps,
            links: tree.links.len(),
        }
    }

    /// Number of links of the tree (the length of `poses` in [`Fk8::run`]).
    pub fn links(&self) -> usize {
        self.links
    }

    /// Poses every needed link for the configurations `q[joint]` (one lane each, robot joint
    /// order); `poses[0]`, the root, must hold the identity.
    pub fn run(&self, q: &[F], poses: &mut [Pose8]) {
        for s in &self.steps {
            let p = &poses[s.parent];
            // Columns of the parent's rotation times the origin's: P = R_parent * R_origin.
            let mut cols = [[F::ZERO; 3]; 3];
            match s.perm {
                Some(perm) => {
                    for (col, &(k, sign)) in cols.iter_mut().zip(&perm) {
                        for (v, row) in col.iter_mut().zip(&p.r) {
                            *v = if sign > 0.0 { row[k] } else { -row[k] };
                        }
                    }
                }
                None => {
                    for (j, col) in cols.iter_mut().enumerate() {
                        for (i, v) in col.iter_mut().enumerate() {
                            *v = p.r[i][0].mul_add(
                                F::splat(s.r[0][j]),
                                p.r[i][1]
                                    .mul_add(F::splat(s.r[1][j]), p.r[i][2] * F::splat(s.r[2][j])),
                            );
                        }
                    }
                }
            }
            // Translation: t_parent + R_parent * t_origin (zero components skipped).
            let mut t = p.t;
            for (k, &tk) in s.t.iter().enumerate() {
                if tk != 0.0 {
                    for (i, ti) in t.iter_mut().enumerate() {
                        *ti = p.r[i][k].mul_add(F::splat(tk), *ti);
                    }
                }
            }
            match s.op {
                Op::Fixed => {}
                Op::RevoluteAxis(axis, sign) => {
                    let (sin, cos) = q[s.index].sin_cos();
                    let sin = if sign > 0.0 { sin } else { -sin };
                    // Rotating about one axis mixes the other two columns.
                    let (ia, ib) = match axis {
                        0 => (1, 2),
                        1 => (2, 0),
                        _ => (0, 1),
                    };
                    let (mut a, mut b) = (cols[ia], cols[ib]);
                    for (x, y) in a.iter_mut().zip(b.iter_mut()) {
                        let (x0, y0) = (*x, *y);
                        *x = x0.mul_add(cos, y0 * sin);
                        *y = y0.mul_add(cos, -(x0 * sin));
                    }
                    cols[ia] = a;
                    cols[ib] = b;
                }
                Op::Revolute(k) => {
                    // Rodrigues: R = I cos + sin [k]x + (1 - cos) k kᵀ; then P * R.
                    let (sin, cos) = q[s.index].sin_cos();
                    let v = F::ONE - cos;
                    let kk = |i: usize, j: usize| F::splat(k[i] * k[j]) * v;
                    let kx = [F::splat(k[0]), F::splat(k[1]), F::splat(k[2])];
                    let rm = [
                        [
                            cos + kk(0, 0),
                            kk(0, 1) - kx[2] * sin,
                            kk(0, 2) + kx[1] * sin,
                        ],
                        [
                            kk(1, 0) + kx[2] * sin,
                            cos + kk(1, 1),
                            kk(1, 2) - kx[0] * sin,
                        ],
                        [
                            kk(2, 0) - kx[1] * sin,
                            kk(2, 1) + kx[0] * sin,
                            cos + kk(2, 2),
                        ],
                    ];
                    let o = cols;
                    for (j, col) in cols.iter_mut().enumerate() {
                        for (i, v) in col.iter_mut().enumerate() {
                            *v = o[0][i]
                                .mul_add(rm[0][j], o[1][i].mul_add(rm[1][j], o[2][i] * rm[2][j]));
                        }
                    }
                }
                Op::Prismatic(a) => {
                    // Along the origin-rotated axis, in the parent frame.
                    let d = q[s.index];
                    for (k, &ak) in a.iter().enumerate() {
                        if ak != 0.0 {
                            for (i, ti) in t.iter_mut().enumerate() {
                                *ti = (p.r[i][k] * F::splat(ak)).mul_add(d, *ti);
                            }
                        }
                    }
                }
            }
            let out = &mut poses[s.child];
            for (i, row) in out.r.iter_mut().enumerate() {
                *row = [cols[0][i], cols[1][i], cols[2][i]];
            }
            out.t = t;
        }
    }
}

/// A fixed obstacle in the world frame, single precision.
#[derive(Debug, Clone, Copy)]
pub enum Shape8 {
    /// An oriented box: centre, world-to-box rotation (row-major), half extents.
    Box {
        c: [f32; 3],
        inv: [[f32; 3]; 3],
        h: [f32; 3],
    },
    /// A cylinder: centre, unit axis, half length, radius.
    Cylinder {
        c: [f32; 3],
        u: [f32; 3],
        half: f32,
        r: f32,
    },
    /// A ball.
    Ball { c: [f32; 3], r: f32 },
    /// A capsule: segment start, segment vector, its squared length, radius.
    Capsule {
        a: [f32; 3],
        e: [f32; 3],
        e2: f32,
        r: f32,
    },
}

fn s3(v: &[f32; 3]) -> P3 {
    P3 {
        x: F::splat(v[0]),
        y: F::splat(v[1]),
        z: F::splat(v[2]),
    }
}

impl Shape8 {
    /// Per lane: true where a ball at `p` of radius `r` (> 0) comes closer than `margin` to
    /// the obstacle (distance `< r + margin`).
    #[inline]
    pub fn reached(&self, p: &P3, r: f32, margin: f32) -> F {
        let reach = F::splat(r + margin);
        match *self {
            Shape8::Box { c, inv, h } => {
                let v = p.sub(&s3(&c));
                let mut d2 = F::ZERO;
                for i in 0..3 {
                    let local = F::splat(inv[i][0]).mul_add(
                        v.x,
                        F::splat(inv[i][1]).mul_add(v.y, F::splat(inv[i][2]) * v.z),
                    );
                    let out = (local.abs() - F::splat(h[i])).max(F::ZERO);
                    d2 = out.mul_add(out, d2);
                }
                d2.cmp_lt(reach * reach)
            }
            Shape8::Cylinder { c, u, half, r: rc } => {
                let v = p.sub(&s3(&c));
                let a = v.dot(&s3(&u));
                let radial = (v.norm2() - a * a).max(F::ZERO).sqrt();
                let dr = (radial - F::splat(rc)).max(F::ZERO);
                let da = (a.abs() - F::splat(half)).max(F::ZERO);
                let d2 = dr.mul_add(dr, da * da);
                d2.cmp_lt(reach * reach)
            }
            Shape8::Ball { c, r: rb } => {
                let d = F::splat(rb) + reach;
                p.sub(&s3(&c)).norm2().cmp_lt(d * d)
            }
            Shape8::Capsule { a, e, e2, r: rc } => {
                let v = p.sub(&s3(&a));
                let ev = s3(&e);
                let t = (v.dot(&ev) * F::splat(1.0 / e2)).max(F::ZERO).min(F::ONE);
                let w = P3 {
                    x: v.x - ev.x * t,
                    y: v.y - ev.y * t,
                    z: v.z - ev.z * t,
                };
                let d = F::splat(rc) + reach;
                w.norm2().cmp_lt(d * d)
            }
        }
    }

    /// The world bounding box.
    pub fn aabb(&self) -> ([f32; 3], [f32; 3]) {
        match *self {
            Shape8::Box { c, inv, h } => {
                // Rows of `inv` are the box axes in the world frame.
                let mut lo = c;
                let mut hi = c;
                for i in 0..3 {
                    let ext: f32 = (0..3).map(|k| inv[k][i].abs() * h[k]).sum();
                    lo[i] -= ext;
                    hi[i] += ext;
                }
                (lo, hi)
            }
            Shape8::Cylinder { c, u, half, r } => {
                let mut lo = c;
                let mut hi = c;
                for i in 0..3 {
                    let ext = u[i].abs() * half + r * (1.0 - u[i] * u[i]).max(0.0).sqrt();
                    lo[i] -= ext;
                    hi[i] += ext;
                }
                (lo, hi)
            }
            Shape8::Ball { c, r } => (c.map(|v| v - r), c.map(|v| v + r)),
            Shape8::Capsule { a, e, r, .. } => {
                let mut lo = [0.0; 3];
                let mut hi = [0.0; 3];
                for i in 0..3 {
                    lo[i] = a[i].min(a[i] + e[i]) - r;
                    hi[i] = a[i].max(a[i] + e[i]) + r;
                }
                (lo, hi)
            }
        }
    }
}

/// Per lane: true where a ball at `p` of radius `r` reaches the axis-aligned box `lo..hi`
/// grown by `margin`.
#[inline]
pub fn reaches_aabb(p: &P3, r: f32, margin: f32, lo: &[f32; 3], hi: &[f32; 3]) -> F {
    let axis = |v: F, l: f32, h: f32| (F::splat(l) - v).max(v - F::splat(h)).max(F::ZERO);
    let (dx, dy, dz) = (
        axis(p.x, lo[0], hi[0]),
        axis(p.y, lo[1], hi[1]),
        axis(p.z, lo[2], hi[2]),
    );
    let d2 = dx.mul_add(dx, dy.mul_add(dy, dz * dz));
    let reach = F::splat(r + margin);
    d2.cmp_le(reach * reach)
}

/// Per lane: true where balls at `a` and `b` of radii summing to `r` overlap.
#[inline]
pub fn balls_overlap(a: &P3, b: &P3, r: f32) -> F {
    let rr = F::splat(r);
    a.sub(b).norm2().cmp_lt(rr * rr)
}

#[cfg(test)]
mod tests {
    use super::*;
    use protocol::RobotKind;
    use rand::{Rng, SeedableRng};

    /// The compiled lanes pose every link as the URDF tree does, to single precision.
    #[test]
    fn compiled_fk_equals_the_tree_fk() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(88);
        for kind in [RobotKind::Jetcobot, RobotKind::Wiring7, RobotKind::Ur5] {
            let tree = UrdfTree::of(kind).unwrap();
            let fk = Fk8::new(&tree, &vec![true; tree.links.len()]);
            let joints = &kind.description().joints;
            let qs: Vec<Vec<f64>> = (0..LANES)
                .map(|_| {
                    joints
                        .iter()
                        .map(|j| rng.random_range(j.lower.max(-3.2)..j.upper.min(3.2)))
                        .collect()
                })
                .collect();
            let lanes: Vec<F> = (0..joints.len())
                .map(|j| {
                    let v: [f32; LANES] = std::array::from_fn(|k| qs[k][j] as f32);
                    F::from(v)
                })
                .collect();
            let mut poses = vec![Pose8::constant(&Isometry3::identity()); fk.links()];
            fk.run(&lanes, &mut poses);
            let mut worst = 0.0f64;
            for (k, q) in qs.iter().enumerate() {
                let exact = tree.link_poses(q);
                for (l, e) in exact.iter().enumerate() {
                    let p = poses[l].apply(&[0.1, -0.2, 0.3]);
                    let want = e * Point3::new(0.1, -0.2, 0.3);
                    let got = Vector3::new(
                        f64::from(p.x.to_array()[k]),
                        f64::from(p.y.to_array()[k]),
                        f64::from(p.z.to_array()[k]),
                    );
                    worst = worst.max((got - want.coords).norm());
                }
            }
            assert!(worst < 1e-5, "{kind}: {worst} m");
        }
    }
}
