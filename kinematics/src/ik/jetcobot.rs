//! Closed-form IK of the `JetCobot`: seed 002's modified D-H chain is the equivalent of the
//! standard UR chain, solved by the shared UR-structure solver (`ik::ur`) (up to 8 solutions).

use nalgebra::Isometry3;
use protocol::RobotKind;

use super::{IkError, IkSolution};
use crate::chain::{Chain, ChainError};

/// Every closed-form solution for the flange pose `target` (world frame) within the joint
/// limits, and the one nearest to `near` (or the best-conditioned one without `near`).
///
/// # Example
/// ```
/// use kinematics::{ik::jetcobot, Chain};
/// let arm = Chain::of(protocol::RobotKind::Jetcobot).unwrap();
/// let q = [0.3, -0.4, 0.9, -0.2, 0.6, 1.1];
/// let pose = arm.fk(&q).unwrap();
/// let sol = jetcobot::solve(&pose, Some(&q)).unwrap();
/// assert!(sol.joints.iter().zip(q).all(|(a, b)| (a - b).abs() < 1e-9));
/// ```
pub fn solve(target: &Isometry3<f64>, near: Option<&[f64]>) -> Result<IkSolution, IkError> {
    static CHAIN: std::sync::OnceLock<Result<Chain, ChainError>> = std::sync::OnceLock::new();
    let chain = super::ur::chain(&CHAIN, RobotKind::Jetcobot)?;
    super::ur::solve(RobotKind::Jetcobot, chain, target, near)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trips_random_reachable_poses() {
        let (max_err, _, counts) =
            super::super::ur::round_trip(RobotKind::Jetcobot, solve, 2, 10_000);
        assert!(max_err < 1e-9, "max FK(IK) error {max_err} m");
        assert!(counts[8] > 0, "some poses have all 8 solutions: {counts:?}");
    }

    #[test]
    fn wrist_singularity_needs_the_previous_configuration() {
        let chain = Chain::of(RobotKind::Jetcobot).unwrap();
        // theta5 = -offset5 puts the D-H angle of joint 5 at 0.
        let q = [0.2, -0.5, 0.8, 0.3, -std::f64::consts::FRAC_PI_2, 0.4];
        let pose = chain.fk(&q).unwrap();
        // Without a previous configuration the singular posture is left out (other branches
        // of the same pose may remain); with one it is found.
        match solve(&pose, None) {
            Err(IkError::Singular(_)) => {}
            Ok(sol) => assert!(!sol
                .candidates
                .iter()
                .any(|c| (c[4] - q[4]).abs() < 1e-6 && (c[1] - q[1]).abs() < 1e-6)),
            Err(e) => panic!("{e}"),
        }
        let sol = solve(&pose, Some(&q)).unwrap();
        assert!(
            sol.joints.iter().zip(&q).all(|(a, b)| (a - b).abs() < 1e-6),
            "{:?}",
            sol.joints
        );
        let t = chain.fk(&sol.joints).unwrap();
        assert!((t.translation.vector - pose.translation.vector).norm() < 1e-9);
        assert!(t.rotation.angle_to(&pose.rotation) < 1e-9);
        // Near (not at) the singularity the closed form still round-trips.
        let q = [
            0.2,
            -0.5,
            0.8,
            0.3,
            -std::f64::consts::FRAC_PI_2 + 1e-6,
            0.4,
        ];
        let pose = chain.fk(&q).unwrap();
        let sol = solve(&pose, Some(&q)).unwrap();
        let t = chain.fk(&sol.joints).unwrap();
        assert!((t.translation.vector - pose.translation.vector).norm() < 1e-9);
    }

    #[test]
    fn unreachable_pose_is_a_typed_error() {
        let far = Isometry3::translation(1.0, 0.0, 0.2);
        assert!(matches!(solve(&far, None), Err(IkError::Unreachable(_))));
        let axis = Isometry3::translation(0.0, 0.0, 0.2);
        assert!(solve(&axis, None).is_err());
    }
}
