//! Geometric Jacobian, condition number and manipulability.

use nalgebra::{DMatrix, Vector3};

use crate::chain::{Chain, ChainError};

/// The 6 x n geometric Jacobian of the flange in the world frame: rows 0-2 linear velocity,
/// rows 3-5 angular velocity; for the wiring robot column 0 is the rail.
pub fn jacobian(chain: &Chain, q: &[f64]) -> Result<DMatrix<f64>, ChainError> {
    let frames = chain.frames(q)?;
    let n = chain.dof();
    let mut j = DMatrix::zeros(6, n);
    let p_e = frames[frames.len() - 1].translation.vector;
    let mut col = 0;
    if let Some(axis) = chain.rail_axis {
        j.fixed_view_mut::<3, 1>(0, 0).copy_from(&axis);
        col = 1;
    }
    for i in 0..chain.links.len() {
        // Joint i+1 turns about the z axis of the frame before it (standard D-H) or of its
        // own frame (modified D-H).
        let f = match chain.convention {
            protocol::robots::DhConvention::Standard => &frames[i],
            protocol::robots::DhConvention::Modified => &frames[i + 1],
        };
        let z: Vector3<f64> = f.rotation * Vector3::z();
        let p = f.translation.vector;
        j.fixed_view_mut::<3, 1>(0, col + i)
            .copy_from(&z.cross(&(p_e - p)));
        j.fixed_view_mut::<3, 1>(3, col + i).copy_from(&z);
    }
    Ok(j)
}

/// Condition number `sigma_max / sigma_min` of a Jacobian (infinite at a singularity).
#[must_use]
pub fn condition_number(j: &DMatrix<f64>) -> f64 {
    let sv = j.clone().svd(false, false).singular_values;
    let max = sv.iter().copied().fold(0.0, f64::max);
    let min = sv.iter().copied().fold(f64::INFINITY, f64::min);
    if min <= f64::EPSILON * max {
        f64::INFINITY
    } else {
        max / min
    }
}

/// Yoshikawa's manipulability `sqrt(det(J J^T))`.
#[must_use]
pub fn manipulability(j: &DMatrix<f64>) -> f64 {
    (j * j.transpose()).determinant().max(0.0).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use protocol::RobotKind;

    /// The Jacobian agrees with finite differences of the FK.
    #[test]
    fn matches_finite_differences() {
        for kind in [RobotKind::Wiring7, RobotKind::Jetcobot, RobotKind::Ur5] {
            let arm = Chain::of(kind).unwrap();
            let q: Vec<f64> = (0..arm.dof()).map(|i| 0.3 + 0.17 * i as f64).collect();
            let j = jacobian(&arm, &q).unwrap();
            let t0 = arm.fk(&q).unwrap();
            let h = 1e-7;
            for c in 0..arm.dof() {
                let mut qh = q.clone();
                qh[c] += h;
                let t1 = arm.fk(&qh).unwrap();
                let dp = (t1.translation.vector - t0.translation.vector) / h;
                let dr = (t1.rotation * t0.rotation.inverse()).scaled_axis() / h;
                for r in 0..3 {
                    assert!((j[(r, c)] - dp[r]).abs() < 1e-5, "{kind} col {c} row {r}");
                    assert!(
                        (j[(r + 3, c)] - dr[r]).abs() < 1e-5,
                        "{kind} col {c} rot {r}"
                    );
                }
            }
            assert!(condition_number(&j).is_finite());
            assert!(manipulability(&j) > 0.0);
        }
    }

    #[test]
    fn stretched_arm_is_singular() {
        let arm = Chain::of(RobotKind::Jetcobot).unwrap();
        // Joints 2 and 3 aligned (elbow straight) and the wrist at zero: a singularity.
        let j = jacobian(&arm, &[0.0; 6]).unwrap();
        assert!(condition_number(&j) > 1e6);
    }
}
