//! Serial chains read from any URDF: the movable joints from a base link to a tip link, their
//! forward kinematics, every joint frame and the geometric Jacobian.
//!
//! Unlike [`crate::urdf::UrdfChain`], which follows a compiled-in robot's description, a
//! [`SerialChain`] takes its joints, axes and limits from the URDF alone, so a vendor's URDF
//! folder is enough to compute with a robot (the numeric IK of [`crate::ik::numeric`] solves
//! any of them).
//!
//! **No heap allocation on the evaluation paths** ([`SerialChain::fk`],
//! [`SerialChain::jacobian`]): a chain has at most [`MAX_DOF`] movable joints and the Jacobian
//! is a fixed-capacity matrix. Internally every joint turns about (or slides along) the z axis
//! of its own frame: each joint frame is rotated once, at construction, so that its URDF axis
//! becomes z, and the fixed transforms between joints (a joint's origin with the fixed joints
//! before it folded in) absorb those rotations. A joint then costs one rigid product and a
//! rotation of two columns.

use std::collections::HashMap;
use std::ops::Index;

use nalgebra::{
    DMatrix, Dyn, Isometry3, Matrix3, MatrixView, Rotation3, SMatrix, Translation3, Unit,
    UnitQuaternion, Vector3, U1, U6,
};

/// The most movable joints a [`SerialChain`] has (the capacity of its fixed-size arrays).
pub const MAX_DOF: usize = 16;

/// Why a serial chain cannot be built from a URDF.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SerialError {
    /// The URDF text does not parse.
    #[error("URDF does not parse: {0}")]
    Parse(String),
    /// The base or tip link is not a link of the URDF.
    #[error("robot `{robot}` has no link `{link}`; its links: {known}")]
    NoSuchLink {
        /// The robot's name in the URDF.
        robot: String,
        /// The missing link.
        link: String,
        /// The robot's links, comma-separated.
        known: String,
    },
    /// The tip link is not below the base link in the URDF tree.
    #[error("link `{tip}` is not below `{base}` in robot `{robot}` (going up from `{tip}` reaches the root `{root}`)")]
    NotBelow {
        /// The robot's name in the URDF.
        robot: String,
        /// Base link.
        base: String,
        /// Tip link.
        tip: String,
        /// The root reached from the tip.
        root: String,
    },
    /// A joint between the base and the tip is of a type a serial chain cannot hold.
    #[error("joint `{joint}` is {kind}: a serial chain takes revolute, continuous, prismatic and fixed joints")]
    UnsupportedJoint {
        /// Joint name.
        joint: String,
        /// Its URDF type (`planar`, `floating`, `spherical`).
        kind: String,
    },
    /// A joint between the base and the tip mimics another joint.
    #[error("joint `{joint}` mimics `{mimicked}`: a serial chain's joints are independent (choose a tip above it)")]
    Mimic {
        /// Joint name.
        joint: String,
        /// The joint it follows.
        mimicked: String,
    },
    /// A joint's limits are NaN or inverted.
    #[error(
        "joint `{joint}` has limits [{lower}, {upper}]: they must be numbers with lower <= upper"
    )]
    BadLimits {
        /// Joint name.
        joint: String,
        /// Lower limit (rad or m).
        lower: f64,
        /// Upper limit (rad or m).
        upper: f64,
    },
    /// A joint's axis is zero or not finite.
    #[error("joint `{joint}` has the axis {axis:?}: it must be a finite non-zero vector")]
    BadAxis {
        /// Joint name.
        joint: String,
        /// The axis as written.
        axis: [f64; 3],
    },
    /// A joint's origin is not finite.
    #[error("joint `{joint}` has a non-finite origin")]
    BadOrigin {
        /// Joint name.
        joint: String,
    },
    /// No movable joint between the base and the tip.
    #[error("no movable joint between `{base}` and `{tip}`")]
    NoJoints {
        /// Base link.
        base: String,
        /// Tip link.
        tip: String,
    },
    /// More movable joints than [`MAX_DOF`].
    #[error(
        "{found} movable joints between `{base}` and `{tip}`; a serial chain has at most {max}"
    )]
    TooManyJoints {
        /// Base link.
        base: String,
        /// Tip link.
        tip: String,
        /// Movable joints found.
        found: usize,
        /// [`MAX_DOF`].
        max: usize,
    },
}

/// How a joint of a serial chain moves.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JointKind {
    /// Rotation within limits.
    Revolute,
    /// Rotation without limits.
    Continuous,
    /// Translation within limits.
    Prismatic,
}

/// One movable joint of a [`SerialChain`], as the URDF gives it.
#[derive(Debug, Clone, PartialEq)]
pub struct SerialJoint {
    /// Joint name.
    pub name: String,
    /// How it moves.
    pub kind: JointKind,
    /// The URDF axis (normalised), in the joint's frame.
    pub axis: Unit<Vector3<f64>>,
    /// The joint's frame in the frame of the previous movable joint (the base link for the
    /// first): its URDF origin with the fixed joints before it folded in.
    pub origin: Isometry3<f64>,
    /// Lower limit, rad or m (`-inf` for a continuous joint).
    pub lower: f64,
    /// Upper limit, rad or m (`+inf` for a continuous joint).
    pub upper: f64,
}

/// The family of closed-form solutions a chain's geometry admits (see [`SerialChain::family`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ChainFamily {
    /// Six revolute joints whose joints 2, 3 and 4 are parallel and joint 1 is not, without a
    /// spherical wrist: the Universal Robots structure (`ik::ur`'s closed form).
    UrType,
    /// Six revolute joints whose last three axes meet in one point: Pieper's spherical wrist
    /// (whatever the first three).
    SphericalWrist,
    /// Neither: numeric IK only.
    General,
}

/// A rigid transform as a rotation matrix and a translation (cheaper to compose and to apply
/// than a quaternion in the FK loop).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Rigid {
    /// Rotation.
    pub(crate) r: Matrix3<f64>,
    /// Translation.
    pub(crate) t: Vector3<f64>,
}

impl Rigid {
    pub(crate) fn identity() -> Self {
        Self {
            r: Matrix3::identity(),
            t: Vector3::zeros(),
        }
    }

    fn from_iso(iso: &Isometry3<f64>) -> Self {
        Self {
            r: iso.rotation.to_rotation_matrix().into_inner(),
            t: iso.translation.vector,
        }
    }

    pub(crate) fn to_iso(self) -> Isometry3<f64> {
        Isometry3::from_parts(
            Translation3::from(self.t),
            UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(self.r)),
        )
    }

    #[inline]
    fn mul(&self, o: &Self) -> Self {
        Self {
            r: self.r * o.r,
            t: self.r * o.t + self.t,
        }
    }

    /// `self * Rot_z(q)`.
    #[inline]
    fn rotate_z(&mut self, q: f64) {
        let (s, c) = q.sin_cos();
        let c0 = self.r.column(0).into_owned();
        let c1 = self.r.column(1).into_owned();
        self.r.set_column(0, &(c0 * c + c1 * s));
        self.r.set_column(1, &(c1 * c - c0 * s));
    }

    /// `self * Trans_z(q)`.
    #[inline]
    fn translate_z(&mut self, q: f64) {
        self.t += self.r.column(2) * q;
    }
}

/// One joint as the FK loop runs it: the fixed transform from the previous joint's aligned
/// frame, then the motion about or along z.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Step {
    fixed: Rigid,
    prismatic: bool,
}

/// The 6 x n geometric Jacobian of a [`SerialChain`]'s tip in its base frame, rows 0-2 the
/// linear velocity, rows 3-5 the angular velocity, column `i` joint `i`; a fixed-capacity
/// matrix (no heap allocation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Jacobian {
    m: SMatrix<f64, 6, MAX_DOF>,
    dof: usize,
}

impl Jacobian {
    pub(crate) fn zeros(dof: usize) -> Self {
        Self {
            m: SMatrix::zeros(),
            dof,
        }
    }

    /// Number of columns (the chain's joints).
    #[must_use]
    pub fn dof(&self) -> usize {
        self.dof
    }

    /// The 6 x [`Jacobian::dof`] matrix, a view without copy.
    #[must_use]
    pub fn matrix(&self) -> MatrixView<'_, f64, U6, Dyn, U1, U6> {
        self.m.columns(0, self.dof)
    }

    /// The matrix as a heap-allocated `DMatrix` (for `crate::jacobian::condition_number`).
    #[must_use]
    pub fn to_dmatrix(&self) -> DMatrix<f64> {
        DMatrix::from_fn(6, self.dof, |r, c| self.m[(r, c)])
    }

    /// The full fixed-capacity storage (columns past `dof` are zero).
    pub(crate) fn storage(&self) -> &SMatrix<f64, 6, MAX_DOF> {
        &self.m
    }
}

impl Index<(usize, usize)> for Jacobian {
    type Output = f64;

    fn index(&self, (row, col): (usize, usize)) -> &f64 {
        assert!(
            col < self.dof,
            "column {col} of a {}-joint Jacobian",
            self.dof
        );
        &self.m[(row, col)]
    }
}

/// The movable joints of a URDF from a base link to a tip link, with their axes, origins and
/// limits; FK, joint frames and Jacobian without heap allocation.
///
/// # Example
/// ```
/// use kinematics::serial::SerialChain;
/// let robot = urdf_rs::read_from_string(protocol::RobotKind::Ur5.urdf()).unwrap();
/// let arm = SerialChain::new(&robot, "world", "tool0").unwrap();
/// assert_eq!(arm.dof(), 6);
/// let tip = arm.fk(&[0.0; 6]);
/// assert!(tip.translation.vector.norm() > 0.5);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct SerialChain {
    base: String,
    tip: String,
    joints: Vec<SerialJoint>,
    limits: Vec<(f64, f64)>,
    steps: Vec<Step>,
    /// The rotation taking each joint's aligned frame (axis along z) to its URDF frame.
    unalign: Vec<Matrix3<f64>>,
    /// The tip in the last joint's URDF frame: the fixed joints after it.
    tip_urdf: Isometry3<f64>,
    /// The tool (TCP) offset in the tip link's frame.
    tool: Isometry3<f64>,
    /// The tip with the tool, in the last joint's aligned frame.
    tip_step: Rigid,
}

/// The rotation taking z to `axis`.
fn align_z_to(axis: &Unit<Vector3<f64>>) -> Matrix3<f64> {
    UnitQuaternion::rotation_between(&Vector3::z(), axis)
        .unwrap_or_else(|| {
            UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI)
        })
        .to_rotation_matrix()
        .into_inner()
}

impl SerialChain {
    /// The chain of `robot` from the link `base` to the link `tip`: its revolute, continuous
    /// and prismatic joints in order from the base, the fixed joints folded into the next
    /// movable joint's origin (or into the tip). Limits are the URDF `<limit>` (not the
    /// `<safety_controller>` soft limits); a continuous joint's are `+-inf`.
    ///
    /// # Errors
    /// [`SerialError`] naming the link or joint: no such link, tip not below base, a planar,
    /// floating or spherical joint or a mimic joint on the way, NaN or inverted limits, a zero
    /// axis, no movable joint, more than [`MAX_DOF`].
    pub fn new(robot: &urdf_rs::Robot, base: &str, tip: &str) -> Result<Self, SerialError> {
        let path = path(robot, base, tip)?;
        let mut joints = Vec::new();
        let mut acc = Isometry3::identity();
        for j in path {
            let origin = crate::urdf::pose(&j.origin);
            if !origin.translation.vector.iter().all(|v| v.is_finite())
                || !origin.rotation.coords.iter().all(|v| v.is_finite())
            {
                return Err(SerialError::BadOrigin {
                    joint: j.name.clone(),
                });
            }
            let kind = match j.joint_type {
                urdf_rs::JointType::Fixed => {
                    acc *= origin;
                    continue;
                }
                urdf_rs::JointType::Revolute => JointKind::Revolute,
                urdf_rs::JointType::Continuous => JointKind::Continuous,
                urdf_rs::JointType::Prismatic => JointKind::Prismatic,
                urdf_rs::JointType::Planar => return Err(unsupported(j, "planar")),
                urdf_rs::JointType::Floating => return Err(unsupported(j, "floating")),
                urdf_rs::JointType::Spherical => return Err(unsupported(j, "spherical")),
            };
            if let Some(m) = &j.mimic {
                return Err(SerialError::Mimic {
                    joint: j.name.clone(),
                    mimicked: m.joint.clone(),
                });
            }
            let (lower, upper) = match kind {
                JointKind::Continuous => (f64::NEG_INFINITY, f64::INFINITY),
                JointKind::Revolute | JointKind::Prismatic => (j.limit.lower, j.limit.upper),
            };
            if lower.is_nan() || upper.is_nan() || lower > upper {
                return Err(SerialError::BadLimits {
                    joint: j.name.clone(),
                    lower,
                    upper,
                });
            }
            let a = Vector3::new(j.axis.xyz[0], j.axis.xyz[1], j.axis.xyz[2]);
            let n = a.norm();
            if !n.is_finite() || n < 1e-12 {
                return Err(SerialError::BadAxis {
                    joint: j.name.clone(),
                    axis: [a.x, a.y, a.z],
                });
            }
            joints.push(SerialJoint {
                name: j.name.clone(),
                kind,
                axis: Unit::new_unchecked(a / n),
                origin: acc * origin,
                lower,
                upper,
            });
            acc = Isometry3::identity();
        }
        if joints.is_empty() {
            return Err(SerialError::NoJoints {
                base: base.into(),
                tip: tip.into(),
            });
        }
        if joints.len() > MAX_DOF {
            return Err(SerialError::TooManyJoints {
                base: base.into(),
                tip: tip.into(),
                found: joints.len(),
                max: MAX_DOF,
            });
        }
        let align: Vec<Matrix3<f64>> = joints.iter().map(|j| align_z_to(&j.axis)).collect();
        let mut steps = Vec::with_capacity(joints.len());
        let mut prev_unalign = Matrix3::identity();
        for (j, a) in joints.iter().zip(&align) {
            let o = Rigid::from_iso(&j.origin);
            steps.push(Step {
                fixed: Rigid {
                    r: prev_unalign * o.r * a,
                    t: prev_unalign * o.t,
                },
                prismatic: j.kind == JointKind::Prismatic,
            });
            prev_unalign = a.transpose();
        }
        let mut chain = Self {
            base: base.into(),
            tip: tip.into(),
            limits: joints.iter().map(|j| (j.lower, j.upper)).collect(),
            unalign: align.iter().map(Matrix3::transpose).collect(),
            joints,
            steps,
            tip_urdf: acc,
            tool: Isometry3::identity(),
            tip_step: Rigid::identity(),
        };
        chain.update_tip();
        Ok(chain)
    }

    /// [`SerialChain::new`] on URDF text (parsed with `urdf-rs`).
    ///
    /// # Errors
    /// [`SerialError::Parse`] if the text does not parse, otherwise as [`SerialChain::new`].
    pub fn from_urdf_str(urdf: &str, base: &str, tip: &str) -> Result<Self, SerialError> {
        let robot =
            urdf_rs::read_from_string(urdf).map_err(|e| SerialError::Parse(e.to_string()))?;
        Self::new(&robot, base, tip)
    }

    /// The same chain with a tool (TCP) offset `tool` in the tip link's frame: FK, frames and
    /// Jacobian are then the tool's.
    #[must_use]
    pub fn with_tool(mut self, tool: Isometry3<f64>) -> Self {
        self.tool = tool;
        self.update_tip();
        self
    }

    fn update_tip(&mut self) {
        let unalign = self
            .unalign
            .last()
            .copied()
            .unwrap_or_else(Matrix3::identity);
        let t = Rigid::from_iso(&(self.tip_urdf * self.tool));
        self.tip_step = Rigid {
            r: unalign * t.r,
            t: unalign * t.t,
        };
    }

    /// The tool offset in the tip link's frame (identity unless set by
    /// [`SerialChain::with_tool`]).
    #[must_use]
    pub fn tool(&self) -> &Isometry3<f64> {
        &self.tool
    }

    /// The base link's name.
    #[must_use]
    pub fn base(&self) -> &str {
        &self.base
    }

    /// The tip link's name.
    #[must_use]
    pub fn tip(&self) -> &str {
        &self.tip
    }

    /// Number of movable joints.
    #[must_use]
    pub fn dof(&self) -> usize {
        self.joints.len()
    }

    /// The movable joints, base to tip.
    #[must_use]
    pub fn joints(&self) -> &[SerialJoint] {
        &self.joints
    }

    /// The movable joints' names, base to tip.
    #[must_use]
    pub fn joint_names(&self) -> Vec<&str> {
        self.joints.iter().map(|j| j.name.as_str()).collect()
    }

    /// The joints' `(lower, upper)` limits, rad or m (`+-inf` for continuous joints).
    #[must_use]
    pub fn limits(&self) -> &[(f64, f64)] {
        &self.limits
    }

    /// Whether every value of `q` is within its joint's limits (and `q` has [`Self::dof`]
    /// values).
    #[must_use]
    pub fn within_limits(&self, q: &[f64]) -> bool {
        q.len() == self.dof()
            && q.iter()
                .zip(&self.limits)
                .all(|(v, (lo, hi))| (*lo..=*hi).contains(v))
    }

    /// Clamps every value of `q` into its joint's limits.
    pub fn clamp(&self, q: &mut [f64]) {
        for (v, (lo, hi)) in q.iter_mut().zip(&self.limits) {
            *v = v.clamp(*lo, *hi);
        }
    }

    /// The joint value `i` of `q`, 0 if `q` is short.
    #[inline]
    fn value(q: &[f64], i: usize) -> f64 {
        q.get(i).copied().unwrap_or(0.0)
    }

    /// Walks the chain for `q`: each joint's fixed part then its motion, `visit(i, step, t)`
    /// with the frame after joint `i`'s motion (its axis along z); the last joint's frame.
    #[inline]
    fn walk(&self, q: &[f64], mut visit: impl FnMut(usize, &Step, &Rigid)) -> Rigid {
        debug_assert_eq!(q.len(), self.dof(), "joint values for the chain");
        let mut t = Rigid::identity();
        for (i, s) in self.steps.iter().enumerate() {
            t = t.mul(&s.fixed);
            let v = Self::value(q, i);
            if s.prismatic {
                t.translate_z(v);
            } else {
                t.rotate_z(v);
            }
            visit(i, s, &t);
        }
        t
    }

    /// The tip in the base frame as a rotation matrix and a translation.
    #[inline]
    pub(crate) fn fk_rigid(&self, q: &[f64]) -> Rigid {
        self.walk(q, |_, _, _| {}).mul(&self.tip_step)
    }

    /// The tip pose (the tool's, if one is set) in the base link's frame for joint values `q`
    /// (rad or m, [`Self::dof`] of them, base to tip; a missing value reads as 0, debug builds
    /// assert the length). No heap allocation.
    #[must_use]
    pub fn fk(&self, q: &[f64]) -> Isometry3<f64> {
        self.fk_rigid(q).to_iso()
    }

    /// Every joint's frame in the base link's frame for `q`: `frames[i]` is joint `i`'s URDF
    /// frame after its motion (its child link's frame; the joint's axis passes through its
    /// origin along [`SerialJoint::axis`]), and the last, `frames[dof]`, the tip (tool
    /// included). Allocates the returned vector.
    #[must_use]
    pub fn frames(&self, q: &[f64]) -> Vec<Isometry3<f64>> {
        let mut out = Vec::with_capacity(self.dof() + 1);
        let t = self.walk(q, |i, _, t| {
            out.push(
                Rigid {
                    r: t.r * self.unalign[i],
                    t: t.t,
                }
                .to_iso(),
            );
        });
        out.push(t.mul(&self.tip_step).to_iso());
        out
    }

    /// The tip pose and the Jacobian in one pass, written into `jac` (whose `dof` must be the
    /// chain's).
    #[inline]
    pub(crate) fn fk_jacobian_into(&self, q: &[f64], jac: &mut Jacobian) -> Rigid {
        let t = self.walk(q, |i, s, t| {
            let z: Vector3<f64> = t.r.column(2).into_owned();
            let mut col = jac.m.column_mut(i);
            if s.prismatic {
                col.fixed_rows_mut::<3>(0).copy_from(&z);
                col.fixed_rows_mut::<3>(3).fill(0.0);
            } else {
                // v_i = z x (p_tip - p_i): the `- z x p_i` part now, `z x p_tip` below.
                col.fixed_rows_mut::<3>(0).copy_from(&(-z.cross(&t.t)));
                col.fixed_rows_mut::<3>(3).copy_from(&z);
            }
        });
        let tip = t.mul(&self.tip_step);
        for (i, s) in self.steps.iter().enumerate() {
            if !s.prismatic {
                let z: Vector3<f64> = jac.m.fixed_view::<3, 1>(3, i).into_owned();
                let mut v = jac.m.fixed_view_mut::<3, 1>(0, i);
                v += z.cross(&tip.t);
            }
        }
        tip
    }

    /// The 6 x n geometric Jacobian of the tip (the tool's, if one is set) in the base link's
    /// frame for `q`: rows 0-2 linear velocity, rows 3-5 angular velocity. No heap allocation.
    #[must_use]
    pub fn jacobian(&self, q: &[f64]) -> Jacobian {
        let mut j = Jacobian::zeros(self.dof());
        self.fk_jacobian_into(q, &mut j);
        j
    }

    /// The closed-form family the chain's geometry belongs to, from its joint axes (the
    /// relations checked hold in every configuration: they are checked at `q = 0`).
    #[must_use]
    pub fn family(&self) -> ChainFamily {
        const TOL: f64 = 1e-9;
        if self.dof() != 6 || self.joints.iter().any(|j| j.kind == JointKind::Prismatic) {
            return ChainFamily::General;
        }
        let frames = self.frames(&[0.0; 6]);
        let lines: Vec<(Vector3<f64>, Vector3<f64>)> = frames[..6]
            .iter()
            .zip(&self.joints)
            .map(|(f, j)| (f.translation.vector, f.rotation * j.axis.into_inner()))
            .collect();
        // The point of line `a` nearest to line `b`, if they meet.
        let meet = |a: usize, b: usize| -> Option<Vector3<f64>> {
            let ((pa, da), (pb, db)) = (lines[a], lines[b]);
            let n = da.cross(&db);
            if n.norm() < TOL {
                return None;
            }
            let w = pb - pa;
            if w.dot(&n).abs() / n.norm() > TOL {
                return None;
            }
            // pa + s da on line b: (pa + s da - pb) x db = 0.
            let s = w.cross(&db).dot(&n) / n.norm_squared();
            Some(pa + da * s)
        };
        if let (Some(a), Some(b)) = (meet(3, 4), meet(4, 5)) {
            if (a - b).norm() < TOL {
                return ChainFamily::SphericalWrist;
            }
        }
        let parallel = |a: usize, b: usize| lines[a].1.cross(&lines[b].1).norm() < TOL;
        if parallel(1, 2) && parallel(2, 3) && !parallel(0, 1) {
            return ChainFamily::UrType;
        }
        ChainFamily::General
    }
}

fn unsupported(j: &urdf_rs::Joint, kind: &str) -> SerialError {
    SerialError::UnsupportedJoint {
        joint: j.name.clone(),
        kind: kind.into(),
    }
}

/// The URDF joints from `base` down to `tip`, in that order.
fn path<'a>(
    robot: &'a urdf_rs::Robot,
    base: &str,
    tip: &str,
) -> Result<Vec<&'a urdf_rs::Joint>, SerialError> {
    for link in [base, tip] {
        if !robot.links.iter().any(|l| l.name == link) {
            return Err(SerialError::NoSuchLink {
                robot: robot.name.clone(),
                link: link.into(),
                known: robot
                    .links
                    .iter()
                    .map(|l| l.name.as_str())
                    .collect::<Vec<_>>()
                    .join(", "),
            });
        }
    }
    let by_child: HashMap<&str, &urdf_rs::Joint> = robot
        .joints
        .iter()
        .map(|j| (j.child.link.as_str(), j))
        .collect();
    let mut out = Vec::new();
    let mut link = tip;
    while link != base {
        let Some(j) = by_child.get(link) else {
            return Err(SerialError::NotBelow {
                robot: robot.name.clone(),
                base: base.into(),
                tip: tip.into(),
                root: link.into(),
            });
        };
        out.push(*j);
        link = j.parent.link.as_str();
        // A URDF with a cycle is malformed; stop rather than loop.
        if out.len() > robot.joints.len() {
            return Err(SerialError::NotBelow {
                robot: robot.name.clone(),
                base: base.into(),
                tip: tip.into(),
                root: link.into(),
            });
        }
    }
    out.reverse();
    Ok(out)
}
