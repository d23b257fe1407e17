//! Closed-form IK of the Universal Robots UR5: its published standard D-H chain has the UR
//! structure directly, solved by the shared UR-structure solver (`ik::ur`) (up to 8 solutions).

use nalgebra::Isometry3;
use protocol::RobotKind;

use super::{IkError, IkSolution};
use crate::chain::{Chain, ChainError};

/// Every closed-form solution for the flange (`tool0`) pose `target` (world frame) within the
/// joint limits, and the one nearest to `near` (or the best-conditioned one without `near`).
///
/// # Example
/// ```
/// use kinematics::{ik::ur5, Chain};
/// let arm = Chain::of(protocol::RobotKind::Ur5).unwrap();
/// let q = [0.3, -1.2, 1.1, -0.8, 0.6, 1.1];
/// let pose = arm.fk(&q).unwrap();
/// let sol = ur5::solve(&pose, Some(&q)).unwrap();
/// assert!(sol.joints.iter().zip(q).all(|(a, b)| (a - b).abs() < 1e-9));
/// ```
pub fn solve(target: &Isometry3<f64>, near: Option<&[f64]>) -> Result<IkSolution, IkError> {
    static CHAIN: std::sync::OnceLock<Result<Chain, ChainError>> = std::sync::OnceLock::new();
    let chain = super::ur::chain(&CHAIN, RobotKind::Ur5)?;
    super::ur::solve(RobotKind::Ur5, chain, target, near)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_zero_configuration_is_universal_robots_published_pose() {
        // Standard D-H at q = 0: the arm stretched along -x, the flange at
        // (a2 + a3, -(d4 + d6), d1 - d5) with its z axis along -y.
        let chain = Chain::of(RobotKind::Ur5).unwrap();
        let t = chain.fk(&[0.0; 6]).unwrap();
        let p = t.translation.vector;
        let want = [-0.425 - 0.39225, -(0.10915 + 0.0823), 0.089_159 - 0.09465];
        for (a, b) in p.iter().zip(want) {
            assert!((a - b).abs() < 1e-12, "{p:?}");
        }
        let z = t.rotation * nalgebra::Vector3::z();
        assert!(
            (z - nalgebra::Vector3::new(0.0, -1.0, 0.0)).norm() < 1e-12,
            "{z:?}"
        );
    }

    #[test]
    fn round_trips_random_reachable_poses() {
        let (position, rotation, counts) =
            super::super::ur::round_trip(RobotKind::Ur5, solve, 5, 5_000);
        let max_err = position.max(rotation);
        assert!(max_err < 1e-9, "max FK(IK) error {max_err}");
        assert!(counts[8] > 0, "some poses have all 8 solutions");
    }

    #[test]
    fn out_of_reach_and_shoulder_offset_are_typed_errors() {
        let far = Isometry3::translation(1.2, 0.0, 0.3);
        assert!(matches!(solve(&far, None), Err(IkError::Unreachable(_))));
        let axis = Isometry3::translation(0.0, 0.0, 0.4);
        assert!(solve(&axis, None).is_err());
        assert!(matches!(
            solve(&far, Some(&[0.0; 5])),
            Err(IkError::NearLength {
                expected: 6,
                found: 5
            })
        ));
    }
}
