//! Arms as D-H chains and their forward kinematics.
//!
//! Two traps of the seeds, and how Twinmesh resolves them:
//!
//! * **Seed 000's rail.** Its base-translation matrix puts `d7` in the x entry, while its text
//!   says the rail translates the base "along the `Y_W`" axis. We follow the text: the wiring
//!   robot's base frame is `T_W_B(d7) = Trans(0, d7, 0)`, the rail's zero at the world origin
//!   (`robots/wiring7/model.toml` carries the axis `[0, 1, 0]`). The arm then uses standard
//!   D-H (`Rot_z(theta) Trans_z(d) Trans_x(a) Rot_x(alpha)`) as the seed prints it.
//! * **Seed 002's table.** It prints the standard D-H matrix, but its rows only make sense as
//!   modified (Craig) D-H, where each row's `alpha` and `a` belong to the previous link:
//!   read as standard D-H, row 1 (`alpha = 0`) would make joint 2 parallel to the vertical
//!   joint 1 and the arm could not lift. Read as modified D-H
//!   (`Rot_x(alpha_{i-1}) Trans_x(a_{i-1}) Rot_z(theta_i) Trans_z(d_i)`), joints 2, 3 and 4 are
//!   parallel, the geometry is UR-like (shoulder offset `d4`, wrist `d5`, `d6`), and the
//!   flange reaches about 300 mm from the base axis, like the myCobot 280's rated 280 mm.
//!   `robots/jetcobot/model.toml` records `convention = "modified"`; the tests check the
//!   reach.
//!
//! The flange frame is the last D-H frame (seed 000's {E}, seed 002's `6_link`).

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use protocol::robots::{DhConvention, JointType, RobotDescription};
use protocol::RobotKind;

/// Why a chain cannot be built or evaluated.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ChainError {
    /// The robot has no D-H table (the jackal).
    #[error("a {0} has no arm: it has no D-H chain")]
    NotAnArm(RobotKind),
    /// Wrong number of joint values.
    #[error("a {kind} has {expected} joints, got {found} values")]
    JointCount {
        /// Kind.
        kind: RobotKind,
        /// Joints of the robot.
        expected: usize,
        /// Values given.
        found: usize,
    },
}

/// One revolute D-H link.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Link {
    /// Link twist, rad.
    pub alpha: f64,
    /// Link length, m.
    pub a: f64,
    /// Link offset, m.
    pub d: f64,
    /// Constant added to the joint variable, rad.
    pub theta_offset: f64,
}

/// An arm: an optional prismatic base joint (the rail) and revolute D-H links.
#[derive(Debug, Clone, PartialEq)]
pub struct Chain {
    /// Kind.
    pub kind: RobotKind,
    /// D-H convention of `links`.
    pub convention: DhConvention,
    /// Unit direction of the rail in the world frame, if the arm rides on one (joint 0).
    pub rail_axis: Option<Vector3<f64>>,
    /// The revolute links, base to flange.
    pub links: Vec<Link>,
}

impl Chain {
    /// The chain of an arm kind.
    pub fn of(kind: RobotKind) -> Result<Self, ChainError> {
        Self::from_description(kind.description())
    }

    /// The chain of a description.
    pub fn from_description(d: &RobotDescription) -> Result<Self, ChainError> {
        let dh = d.dh.as_ref().ok_or(ChainError::NotAnArm(d.kind))?;
        let rail_axis = d
            .joints
            .first()
            .filter(|j| j.joint_type == JointType::Prismatic)
            .map(|_| {
                let a = d.rail.as_ref().map_or([0.0, 1.0, 0.0], |r| r.axis);
                Vector3::new(a[0], a[1], a[2]).normalize()
            });
        Ok(Self {
            kind: d.kind,
            convention: dh.convention,
            rail_axis,
            links: dh
                .rows
                .iter()
                .map(|r| Link {
                    alpha: r.alpha,
                    a: r.a,
                    d: r.d,
                    theta_offset: r.theta_offset,
                })
                .collect(),
        })
    }

    /// Number of joint values (rail included).
    #[must_use]
    pub fn dof(&self) -> usize {
        self.links.len() + usize::from(self.rail_axis.is_some())
    }

    /// Number of frames [`Chain::frames`] returns: the base, then one per revolute link.
    #[must_use]
    pub fn frame_count(&self) -> usize {
        self.links.len() + 1
    }

    fn check(&self, q: &[f64]) -> Result<(), ChainError> {
        if q.len() == self.dof() {
            Ok(())
        } else {
            Err(ChainError::JointCount {
                kind: self.kind,
                expected: self.dof(),
                found: q.len(),
            })
        }
    }

    /// The arm's base frame in the world: the rail carriage for the wiring robot, the world
    /// origin otherwise.
    #[must_use]
    pub fn base(&self, q: &[f64]) -> Isometry3<f64> {
        match self.rail_axis {
            Some(axis) => Isometry3::from_parts(
                Translation3::from(axis * q.first().copied().unwrap_or(0.0)),
                UnitQuaternion::identity(),
            ),
            None => Isometry3::identity(),
        }
    }

    /// The revolute joint values of `q` (the rail removed).
    #[must_use]
    pub fn arm_joints<'a>(&self, q: &'a [f64]) -> &'a [f64] {
        if self.rail_axis.is_some() && !q.is_empty() {
            &q[1..]
        } else {
            q
        }
    }

    /// The transform of one link for joint value `theta`.
    #[must_use]
    pub fn link_transform(&self, link: &Link, theta: f64) -> Isometry3<f64> {
        let th = theta + link.theta_offset;
        let rz = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), th);
        let rx = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), link.alpha);
        match self.convention {
            // Rot_z(theta) Trans_z(d) Trans_x(a) Rot_x(alpha)
            DhConvention::Standard => {
                let (s, c) = th.sin_cos();
                Isometry3::from_parts(Translation3::new(link.a * c, link.a * s, link.d), rz * rx)
            }
            // Rot_x(alpha) Trans_x(a) Rot_z(theta) Trans_z(d)
            DhConvention::Modified => {
                let (s, c) = link.alpha.sin_cos();
                Isometry3::from_parts(Translation3::new(link.a, -s * link.d, c * link.d), rx * rz)
            }
        }
    }

    /// Every frame in the world: `frames[0]` is the arm's base, `frames[i]` the frame of
    /// link `i` (after joint `i`), the last one the flange.
    pub fn frames(&self, q: &[f64]) -> Result<Vec<Isometry3<f64>>, ChainError> {
        self.check(q)?;
        let mut out = Vec::with_capacity(self.frame_count());
        let mut t = self.base(q);
        out.push(t);
        for (link, &theta) in self.links.iter().zip(self.arm_joints(q)) {
            t *= self.link_transform(link, theta);
            out.push(t);
        }
        Ok(out)
    }

    /// The flange pose in the world.
    ///
    /// # Example
    /// ```
    /// use kinematics::Chain;
    /// let arm = Chain::of(protocol::RobotKind::Wiring7).unwrap();
    /// let home = arm.fk(&[0.0; 7]).unwrap();
    /// // Stretched along x: a2 + a3 = 0.55 m out, d1 = 0.2 m up, d4 = 0.15 m to the side.
    /// assert!((home.translation.vector.x - 0.55).abs() < 1e-12);
    /// ```
    pub fn fk(&self, q: &[f64]) -> Result<Isometry3<f64>, ChainError> {
        self.check(q)?;
        let mut t = self.base(q);
        for (link, &theta) in self.links.iter().zip(self.arm_joints(q)) {
            t *= self.link_transform(link, theta);
        }
        Ok(t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wiring7_home_and_rail_along_world_y() {
        let arm = Chain::of(RobotKind::Wiring7).unwrap();
        assert_eq!(arm.dof(), 7);
        let p0 = arm.fk(&[0.0; 7]).unwrap().translation.vector;
        let mut q = [0.0; 7];
        q[0] = 2.0;
        let p1 = arm.fk(&q).unwrap().translation.vector;
        let d = p1 - p0;
        assert!((d - Vector3::new(0.0, 2.0, 0.0)).norm() < 1e-12, "{d}");
    }

    #[test]
    fn jetcobot_modified_dh_has_the_cobot_reach() {
        let arm = Chain::of(RobotKind::Jetcobot).unwrap();
        let mut max_r: f64 = 0.0;
        let n = 20;
        for i in 0..n {
            for j in 0..n {
                let q2 = -2.3 + 4.6 * f64::from(i) / f64::from(n);
                let q3 = -2.6 + 5.2 * f64::from(j) / f64::from(n);
                let f = arm.frames(&[0.0, q2, q3, 0.0, 0.0, 0.0]).unwrap();
                // Distance of the wrist (frame 4) from the shoulder (frame 1).
                let r = (f[4].translation.vector - f[1].translation.vector).norm();
                max_r = max_r.max(r);
            }
        }
        // Upper arm + forearm + the d4 offset: sqrt((110.4 + 96)^2 + 64.62^2) mm.
        assert!((max_r - 0.2163).abs() < 0.003, "{max_r}");
        // Joints 2, 3, 4 are parallel.
        let f = arm.frames(&[0.3, 0.4, -0.5, 0.6, 0.7, 0.8]).unwrap();
        let z = |i: usize| f[i] * Vector3::z();
        // Modified D-H: joint i turns about the z axis of frame i.
        assert!(z(2).cross(&z(3)).norm() < 1e-12 && z(3).cross(&z(4)).norm() < 1e-12);
        assert!(
            z(1).dot(&z(2)).abs() < 1e-12,
            "joint 2 is perpendicular to joint 1"
        );
    }

    /// The flange's horizontal reach from the base axis is about 300 mm, like the myCobot 280's
    /// rated 280 mm working radius; a standard-D-H reading of the table gives no such arm.
    #[test]
    fn jetcobot_flange_reach_is_about_300_mm() {
        let arm = Chain::of(RobotKind::Jetcobot).unwrap();
        let mut best: f64 = 0.0;
        let n = 12;
        for a in 0..n {
            for b in 0..n {
                for c in 0..n {
                    for d in 0..n {
                        let q = [
                            0.0,
                            -2.3 + 4.6 * f64::from(a) / f64::from(n),
                            -2.6 + 5.2 * f64::from(b) / f64::from(n),
                            -2.5 + 5.0 * f64::from(c) / f64::from(n),
                            -2.8 + 5.6 * f64::from(d) / f64::from(n),
                            0.0,
                        ];
                        let p = arm.fk(&q).unwrap().translation.vector;
                        best = best.max((p.x * p.x + p.y * p.y).sqrt());
                    }
                }
            }
        }
        assert!((0.28..0.34).contains(&best), "reach {best} m");
    }

    #[test]
    fn wrong_joint_count_is_a_typed_error() {
        let arm = Chain::of(RobotKind::Jetcobot).unwrap();
        assert!(matches!(
            arm.fk(&[0.0; 5]),
            Err(ChainError::JointCount {
                expected: 6,
                found: 5,
                ..
            })
        ));
        assert!(matches!(
            Chain::of(RobotKind::Jackal),
            Err(ChainError::NotAnArm(RobotKind::Jackal))
        ));
    }
}
