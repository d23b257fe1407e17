//! Closed-form IK of the `JetCobot`: UR-like geometry, up to 8 solutions.
//!
//! Seed 002's modified D-H chain is rewritten as the equivalent standard chain
//! (`alpha = [pi/2, 0, 0, pi/2, -pi/2, 0]`, `a = [0, a2, a3, 0, 0, 0]`,
//! `d = [d1, 0, 0, d4, d5, d6]`, the UR structure), then solved in closed form:
//!
//! 1. `p5 = p - d6 z6`; `p5` lies at the signed distance `d4` from the arm plane:
//!    two shoulder branches for `theta1`.
//! 2. `z1 . p = d4 + d6 cos(theta5)`: two wrist branches for `theta5`.
//! 3. `theta6` from the flange axes projected on `z1` (undetermined when `sin(theta5) = 0`:
//!    the wrist singularity; `theta6` is then taken from the previous configuration).
//! 4. `T14 = T01^-1 T T56^-1 T45^-1` is planar: two elbows for `theta2, theta3`; `theta4`
//!    from the remaining rotation.

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use protocol::RobotKind;

use super::{candidates, choose, planar_2r, shoulder_branches, wrap, IkError, IkSolution};
use crate::chain::Chain;

/// Parameters of the standard-equivalent chain.
#[derive(Debug, Clone, Copy)]
struct Ur {
    d1: f64,
    a2: f64,
    a3: f64,
    d4: f64,
    d5: f64,
    d6: f64,
    /// D-H angle = joint value + offset.
    offsets: [f64; 6],
}

fn params(chain: &Chain) -> Ur {
    let m = &chain.links;
    Ur {
        d1: m[0].d,
        a2: m[2].a,
        a3: m[3].a,
        d4: m[3].d,
        d5: m[4].d,
        d6: m[5].d,
        offsets: [
            m[0].theta_offset,
            m[1].theta_offset,
            m[2].theta_offset,
            m[3].theta_offset,
            m[4].theta_offset,
            m[5].theta_offset,
        ],
    }
}

fn std_link(theta: f64, d: f64, a: f64, alpha: f64) -> Isometry3<f64> {
    let (s, c) = theta.sin_cos();
    Isometry3::from_parts(
        Translation3::new(a * c, a * s, d),
        UnitQuaternion::from_axis_angle(&Vector3::z_axis(), theta)
            * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), alpha),
    )
}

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
    static CHAIN: std::sync::OnceLock<Result<Chain, crate::chain::ChainError>> =
        std::sync::OnceLock::new();
    let chain = CHAIN
        .get_or_init(|| Chain::of(RobotKind::Jetcobot))
        .as_ref()
        .map_err(|e| IkError::Chain(e.clone()))?;
    let description = RobotKind::Jetcobot.description();
    if let Some(n) = near {
        if n.len() != 6 {
            return Err(IkError::NearLength {
                expected: 6,
                found: n.len(),
            });
        }
    }
    let u = params(chain);
    let half_pi = std::f64::consts::FRAC_PI_2;
    let p = target.translation.vector;
    let r = target.rotation.to_rotation_matrix();
    let (x6, y6, z6) = (
        r.matrix().column(0).into_owned(),
        r.matrix().column(1).into_owned(),
        r.matrix().column(2).into_owned(),
    );
    let p5 = p - u.d6 * z6;
    let mut raw = Vec::new();
    let mut last_err = None;
    for t1 in shoulder_branches(&p5, u.d4)? {
        let z1 = Vector3::new(t1.sin(), -t1.cos(), 0.0);
        let c5 = (p.dot(&z1) - u.d4) / u.d6;
        if c5.abs() > 1.0 + 1e-9 {
            last_err = Some(IkError::Unreachable(format!(
                "the flange cannot be placed: cos(theta5) = {c5:.4}"
            )));
            continue;
        }
        let a5 = c5.clamp(-1.0, 1.0).acos();
        for t5 in [a5, -a5] {
            let s5 = t5.sin();
            // acos amplifies round-off near +-1: treat |sin(theta5)| < 1e-7 as singular.
            let t6 = if s5.abs() < 1e-7 {
                // Wrist singularity: joints 2, 3, 4 and 6 are parallel; joint 6 keeps its
                // previous value.
                let Some(n) = near else {
                    last_err = Some(IkError::Singular(
                        "wrist singularity: joint 6 is parallel to joints 2-4 (joint 5 at 0 or 180 degrees); give the previous configuration to resolve it".into(),
                    ));
                    continue;
                };
                n[5] + u.offsets[5]
            } else {
                (-(y6.dot(&z1)) / s5).atan2(x6.dot(&z1) / s5)
            };
            let t01 = std_link(t1, u.d1, 0.0, half_pi);
            let t45 = std_link(t5, u.d5, 0.0, -half_pi);
            let t56 = std_link(t6, u.d6, 0.0, 0.0);
            let t14 = t01.inverse() * target * t56.inverse() * t45.inverse();
            let (x, y) = (t14.translation.vector.x, t14.translation.vector.y);
            let elbows = match planar_2r(x, y, u.a2, u.a3) {
                Ok(e) => e,
                Err(e) => {
                    last_err = Some(e);
                    continue;
                }
            };
            // R14 = Rz(t2 + t3 + t4) Rx(pi/2).
            let m = (t14.rotation * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), -half_pi))
                .to_rotation_matrix();
            let t234 = m[(1, 0)].atan2(m[(0, 0)]);
            for (t2, t3) in elbows {
                let t4 = wrap(t234 - t2 - t3);
                let t = [t1, t2, t3, t4, t5, t6];
                let q: Vec<f64> = t.iter().zip(u.offsets).map(|(t, o)| wrap(t - o)).collect();
                raw.push(q);
            }
        }
    }
    finish(chain, description, target, &raw, near, last_err)
}

pub(crate) fn finish(
    chain: &Chain,
    description: &protocol::robots::RobotDescription,
    target: &Isometry3<f64>,
    raw: &[Vec<f64>],
    near: Option<&[f64]>,
    last_err: Option<IkError>,
) -> Result<IkSolution, IkError> {
    let candidates = candidates(chain, &description.joints, target, raw, last_err)?;
    let pick = match near {
        // The nearest to the previous configuration.
        Some(n) => candidates
            .iter()
            .enumerate()
            .map(|(i, c)| {
                (
                    i,
                    c.iter().zip(n).map(|(a, b)| (a - b) * (a - b)).sum::<f64>(),
                )
            })
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .map_or(0, |(i, _)| i),
        None => choose(chain, &candidates, None, 0.0).unwrap_or(0),
    };
    Ok(IkSolution {
        joints: candidates[pick].clone(),
        candidates,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    #[test]
    fn round_trips_random_reachable_poses() {
        let chain = Chain::of(RobotKind::Jetcobot).unwrap();
        let d = RobotKind::Jetcobot.description();
        let mut rng = rand::rngs::StdRng::seed_from_u64(2);
        let mut max_err: f64 = 0.0;
        let mut counts = [0usize; 9];
        for _ in 0..10_000 {
            let q: Vec<f64> = d
                .joints
                .iter()
                .map(|j| rng.random_range(j.lower..j.upper))
                .collect();
            let pose = chain.fk(&q).unwrap();
            let sol = match solve(&pose, Some(&q)) {
                Ok(s) => s,
                Err(e) => panic!("{q:?}: {e}"),
            };
            counts[sol.candidates.len().min(8)] += 1;
            for c in &sol.candidates {
                let t = chain.fk(c).unwrap();
                max_err = max_err.max((t.translation.vector - pose.translation.vector).norm());
            }
            // The generating configuration is among the candidates.
            assert!(
                sol.candidates
                    .iter()
                    .any(|c| c.iter().zip(&q).all(|(a, b)| (a - b).abs() < 1e-6)),
                "{q:?} not found among {:?}",
                sol.candidates
            );
        }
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
