//! Closed-form IK of a six-joint arm with the Universal Robots structure, up to 8 solutions:
//! the standard chain `alpha = [pi/2, 0, 0, pi/2, -pi/2, 0]`, `a = [0, a2, a3, 0, 0, 0]`,
//! `d = [d1, 0, 0, d4, d5, d6]`. The UR5 has it directly ([`super::ur5`]); the `JetCobot`'s
//! modified chain is its equivalent ([`super::jetcobot`]). Solved in closed form:
//!
//! 1. `p5 = p - d6 z6`; `p5` lies at the signed distance `d4` from the arm plane:
//!    two shoulder branches for `theta1`.
//! 2. `z1 . p = d4 + d6 cos(theta5)`: two wrist branches for `theta5`.
//! 3. `theta6` from the flange axes projected on `z1` (undetermined when `sin(theta5) = 0`:
//!    the wrist singularity; `theta6` is then taken from the previous configuration).
//! 4. `T14 = T01^-1 T T56^-1 T45^-1` is planar: two elbows for `theta2, theta3`; `theta4`
//!    from the remaining rotation.

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use protocol::robots::DhConvention;
use protocol::RobotKind;

use super::{candidates, choose, planar_2r, shoulder_branches, wrap, IkError, IkSolution};
use crate::chain::{Chain, ChainError};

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

/// The UR parameters of `chain`: a standard chain carries `a2`, `a3` on rows 2 and 3; the
/// equivalent modified chain one row later.
fn params(chain: &Chain) -> Ur {
    let m = &chain.links;
    let (a2, a3) = match chain.convention {
        DhConvention::Standard => (m[1].a, m[2].a),
        DhConvention::Modified => (m[2].a, m[3].a),
    };
    Ur {
        d1: m[0].d,
        a2,
        a3,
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

/// The chain of a UR-structured arm kind, built once per kind.
pub(crate) fn chain(
    cell: &'static std::sync::OnceLock<Result<Chain, ChainError>>,
    kind: RobotKind,
) -> Result<&'static Chain, IkError> {
    cell.get_or_init(|| Chain::of(kind))
        .as_ref()
        .map_err(|e| IkError::Chain(e.clone()))
}

/// Every closed-form solution for the flange pose `target` (world frame) of the UR-structured
/// `chain` within the joint limits of `kind`, and the one nearest to `near` (or the
/// best-conditioned one without `near`).
pub(crate) fn solve(
    kind: RobotKind,
    chain: &Chain,
    target: &Isometry3<f64>,
    near: Option<&[f64]>,
) -> Result<IkSolution, IkError> {
    let description = kind.description();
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

fn finish(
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

/// A closed-form solver of one arm kind.
#[cfg(test)]
pub(crate) type Solver = fn(&Isometry3<f64>, Option<&[f64]>) -> Result<IkSolution, IkError>;

/// The round trip both UR-structured arms are tested with: `n` seeded random configurations
/// within the limits, FK, then `solve` with the configuration as `near`. Asserts that the
/// generating configuration is among the candidates; returns the largest FK(IK) position
/// error (m), the largest rotation error (rad), and how many poses had 0..=8 candidates.
#[cfg(test)]
pub(crate) fn round_trip(
    kind: RobotKind,
    solve: Solver,
    seed: u64,
    n: usize,
) -> (f64, f64, [usize; 9]) {
    use rand::{Rng, SeedableRng};
    let chain = Chain::of(kind).unwrap_or_else(|e| panic!("{e}"));
    let d = kind.description();
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    let (mut position, mut rotation) = (0.0_f64, 0.0_f64);
    let mut counts = [0usize; 9];
    for _ in 0..n {
        let q: Vec<f64> = d
            .joints
            .iter()
            .map(|j| rng.random_range(j.lower..j.upper))
            .collect();
        let pose = chain.fk(&q).unwrap_or_else(|e| panic!("{e}"));
        let sol = solve(&pose, Some(&q)).unwrap_or_else(|e| panic!("{kind} {q:?}: {e}"));
        counts[sol.candidates.len().min(8)] += 1;
        for c in &sol.candidates {
            let t = chain.fk(c).unwrap_or_else(|e| panic!("{e}"));
            position = position.max((t.translation.vector - pose.translation.vector).norm());
            rotation = rotation.max(t.rotation.angle_to(&pose.rotation));
        }
        assert!(
            sol.candidates
                .iter()
                .any(|c| c.iter().zip(&q).all(|(a, b)| (a - b).abs() < 1e-6)),
            "{kind} {q:?} not found among {:?}",
            sol.candidates
        );
    }
    (position, rotation, counts)
}
