//! Hierarchical IK of the 7-axis wiring robot (seed 000): rail, wrist centre, closed-form
//! joints 1-3, ZYZ wrist, choice by conditioning and continuity.
//!
//! 1. **Rail.** `d7` minimises
//!    `c(d7) = ||J_a^+(theta(d7)) (p_y - d7) e_y||^2 + lambda ||theta(d7) - theta_mid||^2`,
//!    `lambda = 0.1`, over `[0, 4.4 m]`, where `theta(d7)` is the arm solution at that rail
//!    position with the lowest cost and `J_a` its translational Jacobian: the joint motion the
//!    arm would need to cover the target's offset from the carriage, plus the distance from
//!    mid-range. A
//!    coarse scan brackets the local minima; Brent's search refines each ([`RAIL_SCAN_STEP_M`],
//!    [`RAIL_TOLERANCE_M`]). `||J_a^+ b||^2` is `b^T (J_a J_a^T)^-1 b` by a 3 x 3 Cholesky. [`brute_force_rail`] scans at 1 mm for comparison.
//! 2. **Wrist centre.** The wrist axes meet at the origin of frame 4; frame 5's z axis is the
//!    flange's `-y`, so `p_w = p + d6 y_E` (the seed's `p - d6 R z` is for a flange whose z is
//!    the last axis; seed 000's table ends with `alpha6 = -pi/2`).
//! 3. **Joints 1-3.** The wrist centre lies at the signed distance `d4 = 150 mm` from the arm
//!    plane (the three parallel axes carry it sideways), so `theta1` has two branches
//!    (`asin(d4 / r)`); in the arm plane the 2R problem has two elbows.
//! 4. **Wrist.** `R_36 Rx(pi/2) = Rz(theta4) Ry(theta5) Rz(theta6)`: ZYZ Euler angles, two
//!    branches (wrist flip); at `theta5 = 0` only `theta4 + theta6` is defined and `theta4`
//!    keeps its previous value.
//! 5. **Choice.** Among the (up to 8, more with the +-360 degree joints) candidates within the
//!    limits: `argmin kappa(J(q)) + gamma ||q - q_prev||`, `gamma = 0.5`.

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use protocol::RobotKind;

use super::{choose, planar_2r, shoulder_branches, wrap, IkError, IkSolution};
use crate::chain::Chain;
use crate::jacobian;

/// Weight of the mid-range term of the rail cost (seed 000).
pub const LAMBDA: f64 = 0.1;
/// Weight of the continuity term of the choice (seed 000).
pub const GAMMA: f64 = 0.5;
/// Step of the rail scan that brackets the minimum, m.
pub const RAIL_SCAN_STEP_M: f64 = 0.05;
/// Width of the bracket at which the golden-section search stops, m.
pub const RAIL_TOLERANCE_M: f64 = 1e-5;

struct Arm {
    chain: Chain,
    axis: Vector3<f64>,
    rail: (f64, f64),
    d1: f64,
    a2: f64,
    a3: f64,
    d4: f64,
    d6: f64,
    mid: Vec<f64>,
}

fn arm() -> Result<&'static Arm, IkError> {
    static ARM: std::sync::OnceLock<Result<Arm, IkError>> = std::sync::OnceLock::new();
    ARM.get_or_init(build_arm).as_ref().map_err(Clone::clone)
}

fn build_arm() -> Result<Arm, IkError> {
    let chain = Chain::of(RobotKind::Wiring7)?;
    let d = RobotKind::Wiring7.description();
    let l = &chain.links;
    Ok(Arm {
        axis: chain.rail_axis.unwrap_or_else(Vector3::y),
        rail: (d.joints[0].lower, d.joints[0].upper),
        d1: l[0].d,
        a2: l[1].a,
        a3: l[2].a,
        d4: l[3].d,
        d6: l[5].d,
        mid: d.joints[1..]
            .iter()
            .map(|j| 0.5 * (j.lower + j.upper))
            .collect(),
        chain,
    })
}

/// Every solution within the limits with the rail at `rail_m` (7 values each, rail first).
pub fn solve_at_rail(
    target: &Isometry3<f64>,
    rail_m: f64,
    near: Option<&[f64]>,
) -> Result<Vec<Vec<f64>>, IkError> {
    solve_at(arm()?, target, rail_m, near)
}

fn solve_at(
    a: &Arm,
    target: &Isometry3<f64>,
    rail: f64,
    near: Option<&[f64]>,
) -> Result<Vec<Vec<f64>>, IkError> {
    let description = RobotKind::Wiring7.description();
    let base = Isometry3::from_parts(
        Translation3::from(a.axis * rail),
        UnitQuaternion::identity(),
    );
    let tb = base.inverse() * target;
    let r = tb.rotation.to_rotation_matrix();
    let y6 = r.matrix().column(1).into_owned();
    let w = tb.translation.vector + a.d6 * y6;
    let half_pi = std::f64::consts::FRAC_PI_2;
    let rx = |t: f64| UnitQuaternion::from_axis_angle(&Vector3::x_axis(), t);
    let rz = |t: f64| UnitQuaternion::from_axis_angle(&Vector3::z_axis(), t);
    let mut raw = Vec::new();
    let mut last_err = None;
    for t1 in shoulder_branches(&w, a.d4)? {
        let t01 = Isometry3::from_parts(Translation3::new(0.0, 0.0, a.d1), rz(t1) * rx(half_pi));
        let w1 = t01.inverse_transform_point(&w.into());
        let elbows = match planar_2r(w1.x, w1.y, a.a2, a.a3) {
            Ok(e) => e,
            Err(e) => {
                last_err = Some(e);
                continue;
            }
        };
        for (t2, t3) in elbows {
            let r03 = rz(t1) * rx(half_pi) * rz(t2 + t3);
            let m = (r03.inverse() * tb.rotation * rx(half_pi)).to_rotation_matrix();
            let m = m.matrix();
            let sb = m[(0, 2)].hypot(m[(1, 2)]);
            let wrists: Vec<(f64, f64, f64)> = if sb < 1e-7 {
                // theta5 = 0: only theta4 + theta6 is defined; theta4 keeps its previous value.
                let Some(n) = near else {
                    last_err = Some(IkError::Singular(
                        "wrist singularity: joints 4 and 6 are aligned (joint 5 at 0); give the previous configuration to resolve them".into(),
                    ));
                    continue;
                };
                let sum = m[(1, 0)].atan2(m[(0, 0)]);
                let t4 = n[4];
                vec![(t4, 0.0, wrap(sum - t4))]
            } else {
                let b = sb.atan2(m[(2, 2)]);
                let a4 = m[(1, 2)].atan2(m[(0, 2)]);
                let c6 = m[(2, 1)].atan2(-m[(2, 0)]);
                vec![
                    (a4, b, c6),
                    (
                        wrap(a4 + std::f64::consts::PI),
                        -b,
                        wrap(c6 + std::f64::consts::PI),
                    ),
                ]
            };
            for (t4, t5, t6) in wrists {
                raw.push(vec![rail, t1, t2, t3, t4, t5, t6]);
            }
        }
    }
    super::candidates(&a.chain, &description.joints, target, &raw, last_err)
}

/// The rail cost of seed 000 at `rail`: the lowest cost over the arm solutions there.
fn rail_cost(
    a: &Arm,
    target: &Isometry3<f64>,
    rail: f64,
    near: Option<&[f64]>,
) -> Option<(f64, Vec<f64>)> {
    let candidates = solve_at(a, target, rail, near).ok()?;
    let dy = target.translation.vector.dot(&a.axis) - rail;
    let mut best: Option<(f64, Vec<f64>)> = None;
    // Candidates 360 degrees apart share their Jacobian: one pseudo-inverse per arm posture.
    let mut postures: Vec<(Vec<f64>, f64)> = Vec::new();
    for q in candidates {
        let key: Vec<f64> = q.iter().map(|v| wrap(*v)).collect();
        let reach = if let Some((_, r)) = postures
            .iter()
            .find(|(k, _)| k.iter().zip(&key).all(|(a, b)| (a - b).abs() < 1e-9))
        {
            *r
        } else {
            let Ok(j) = jacobian::jacobian(&a.chain, &q) else {
                continue;
            };
            let ja = j.fixed_view::<3, 6>(0, 1);
            // ||J+ b||^2 = b^T (J J^T)^-1 b for a full-rank J (3 x 3 Cholesky, no SVD);
            // the pseudo-inverse only where J J^T is singular.
            let b = a.axis * dy;
            let r = if let Some(ch) = (ja * ja.transpose()).cholesky() {
                b.dot(&ch.solve(&b))
            } else {
                let Ok(pinv) = ja.into_owned().pseudo_inverse(1e-12) else {
                    continue;
                };
                (pinv * b).norm_squared()
            };
            postures.push((key, r));
            r
        };
        let mid: f64 = q[1..]
            .iter()
            .zip(&a.mid)
            .map(|(x, m)| (x - m) * (x - m))
            .sum();
        let c = reach + LAMBDA * mid;
        if best.as_ref().is_none_or(|(bc, _)| c < *bc) {
            best = Some((c, q));
        }
    }
    best
}

/// Rail position minimising the seed's cost: a scan at [`RAIL_SCAN_STEP_M`] (finer where
/// that finds no solution) over the rail positions that can reach the target, then Brent's search from every local minimum of the
/// scan (the cost has one per arm posture family); returns (rail, cost).
fn optimise_rail(a: &Arm, target: &Isometry3<f64>, near: Option<&[f64]>) -> Option<(f64, f64)> {
    // A target reachable from a short stretch of rail only can fall between the coarse
    // samples: then finer scans.
    [1.0, 0.2, 0.04]
        .iter()
        .find_map(|f| optimise_rail_at(a, target, near, RAIL_SCAN_STEP_M * f))
}

fn optimise_rail_at(
    a: &Arm,
    target: &Isometry3<f64>,
    near: Option<&[f64]>,
    scan_step: f64,
) -> Option<(f64, f64)> {
    let reach = a.a2.abs() + a.a3.abs() + a.d4.abs() + a.d6.abs();
    let py = target.translation.vector.dot(&a.axis);
    let lo = (py - reach).max(a.rail.0);
    let hi = (py + reach).min(a.rail.1);
    if lo > hi {
        return None;
    }
    let steps = ((hi - lo) / scan_step).ceil().max(1.0) as usize;
    let step = (hi - lo) / steps as f64;
    let scan: Vec<(f64, f64)> = (0..=steps)
        .map(|k| {
            let x = lo + step * k as f64;
            (
                x,
                rail_cost(a, target, x, near).map_or(f64::INFINITY, |(c, _)| c),
            )
        })
        .collect();
    let f = |x: f64| rail_cost(a, target, x, near).map_or(f64::INFINITY, |(c, _)| c);
    let mut best: Option<(f64, f64)> = None;
    for (k, &(x0, c0)) in scan.iter().enumerate() {
        let left = k.checked_sub(1).map_or(f64::INFINITY, |i| scan[i].1);
        let right = scan.get(k + 1).map_or(f64::INFINITY, |s| s.1);
        if !c0.is_finite() || c0 > left || c0 > right {
            continue;
        }
        let (l, h) = ((x0 - step).max(lo), (x0 + step).min(hi));
        let (xr, cr) = crate::optimize::brent(f, l, h, RAIL_TOLERANCE_M);
        let (x, c) = if cr <= c0 { (xr, cr) } else { (x0, c0) };
        if best.is_none_or(|(_, bc)| c < bc) {
            best = Some((x, c));
        }
    }
    best
}

/// The rail position and cost found by scanning the whole travel at 1 mm (for comparison with
/// the optimiser).
#[must_use]
pub fn brute_force_rail(target: &Isometry3<f64>, near: Option<&[f64]>) -> Option<(f64, f64)> {
    let a = arm().ok()?;
    let n = ((a.rail.1 - a.rail.0) / 0.001).round() as usize;
    let mut best: Option<(f64, f64)> = None;
    for k in 0..=n {
        let x = a.rail.0 + (a.rail.1 - a.rail.0) * k as f64 / n as f64;
        if let Some((c, _)) = rail_cost(a, target, x, near) {
            if best.is_none_or(|(_, bc)| c < bc) {
                best = Some((x, c));
            }
        }
    }
    best
}

/// The optimiser's rail position and cost (exposed for the comparison with
/// [`brute_force_rail`]).
#[must_use]
pub fn optimised_rail(target: &Isometry3<f64>, near: Option<&[f64]>) -> Option<(f64, f64)> {
    optimise_rail(arm().ok()?, target, near)
}

/// Hierarchical IK: the optimised rail position, then every arm solution there within the
/// limits, the chosen one by `kappa(J) + gamma ||q - q_prev||`.
///
/// # Example
/// ```
/// use kinematics::{ik::wiring7, Chain};
/// let arm = Chain::of(protocol::RobotKind::Wiring7).unwrap();
/// let pose = arm.fk(&[1.5, 0.4, 0.5, -0.9, 0.3, 0.7, -0.2]).unwrap();
/// let sol = wiring7::solve(&pose, None).unwrap();
/// let back = arm.fk(&sol.joints).unwrap();
/// assert!((back.translation.vector - pose.translation.vector).norm() < 1e-9);
/// ```
pub fn solve(target: &Isometry3<f64>, near: Option<&[f64]>) -> Result<IkSolution, IkError> {
    let a = arm()?;
    if let Some(n) = near {
        if n.len() != 7 {
            return Err(IkError::NearLength {
                expected: 7,
                found: n.len(),
            });
        }
    }
    let Some((rail, _)) = optimise_rail(a, target, near) else {
        // Say why, from the rail position nearest to the target.
        let py = target
            .translation
            .vector
            .dot(&a.axis)
            .clamp(a.rail.0, a.rail.1);
        return Err(solve_at(a, target, py, near).err().unwrap_or_else(|| {
            IkError::Unreachable("no rail position within 0-4.4 m reaches the pose".into())
        }));
    };
    let candidates = solve_at(a, target, rail, near)?;
    let pick = choose(&a.chain, &candidates, near, GAMMA).unwrap_or(0);
    Ok(IkSolution {
        joints: candidates[pick].clone(),
        candidates,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    fn random_q(rng: &mut impl Rng) -> Vec<f64> {
        RobotKind::Wiring7
            .description()
            .joints
            .iter()
            .map(|j| rng.random_range(j.lower..j.upper))
            .collect()
    }

    #[test]
    fn every_branch_at_a_fixed_rail_round_trips() {
        let chain = Chain::of(RobotKind::Wiring7).unwrap();
        let mut rng = rand::rngs::StdRng::seed_from_u64(7);
        let mut max_err: f64 = 0.0;
        for _ in 0..10_000 {
            let q = random_q(&mut rng);
            let pose = chain.fk(&q).unwrap();
            let c = solve_at_rail(&pose, q[0], Some(&q)).unwrap_or_else(|e| panic!("{q:?}: {e}"));
            assert!(
                c.iter()
                    .any(|s| s.iter().zip(&q).all(|(a, b)| (a - b).abs() < 1e-6)),
                "{q:?} not among {c:?}"
            );
            for s in &c {
                let t = chain.fk(s).unwrap();
                max_err = max_err.max((t.translation.vector - pose.translation.vector).norm());
            }
        }
        assert!(max_err < 1e-9, "{max_err}");
    }

    #[test]
    fn hierarchical_solution_round_trips_and_the_rail_is_near_optimal() {
        let chain = Chain::of(RobotKind::Wiring7).unwrap();
        let mut rng = rand::rngs::StdRng::seed_from_u64(8);
        let mut gaps = Vec::new();
        for i in 0..40 {
            let q = random_q(&mut rng);
            let pose = chain.fk(&q).unwrap();
            let sol = solve(&pose, None).unwrap_or_else(|e| panic!("{q:?}: {e}"));
            let t = chain.fk(&sol.joints).unwrap();
            assert!((t.translation.vector - pose.translation.vector).norm() < 1e-9);
            assert!(t.rotation.angle_to(&pose.rotation) < 1e-9);
            if i < 10 {
                let (_, opt) = optimised_rail(&pose, None).unwrap();
                let (_, brute) = brute_force_rail(&pose, None).unwrap();
                gaps.push(opt - brute);
            }
        }
        let worst = gaps.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        eprintln!(
            "rail optimiser minus 1 mm brute force, cost gap: worst {worst:.3e} over {} targets",
            gaps.len()
        );
        assert!(
            worst < 1e-2,
            "the optimiser is far from the brute force: {gaps:?}"
        );
    }

    #[test]
    fn wrist_singularity_needs_the_previous_configuration() {
        let chain = Chain::of(RobotKind::Wiring7).unwrap();
        let q = [1.0, 0.3, 0.6, -1.1, 0.5, 0.0, 0.7];
        let pose = chain.fk(&q).unwrap();
        match solve_at_rail(&pose, 1.0, None) {
            Err(IkError::Singular(_)) => {}
            Ok(c) => assert!(
                !c.iter()
                    .any(|s| s[5].abs() < 1e-6 && (s[2] - q[2]).abs() < 1e-6),
                "{c:?}"
            ),
            Err(e) => panic!("{e}"),
        }
        let c = solve_at_rail(&pose, 1.0, Some(&q)).unwrap();
        assert!(
            c.iter()
                .any(|s| s.iter().zip(&q).all(|(a, b)| (a - b).abs() < 1e-6)),
            "{c:?}"
        );
        let q = [1.0, 0.3, 0.6, -1.1, 0.5, 1e-7, 0.7];
        let pose = chain.fk(&q).unwrap();
        let c = solve_at_rail(&pose, 1.0, Some(&q)).unwrap();
        for s in &c {
            let t = chain.fk(s).unwrap();
            assert!((t.translation.vector - pose.translation.vector).norm() < 1e-9);
        }
    }

    #[test]
    fn unreachable_poses_and_rail_ends() {
        let far = Isometry3::translation(2.0, 1.0, 0.2);
        assert!(matches!(solve(&far, None), Err(IkError::Unreachable(_))));
        let beyond_rail = Isometry3::translation(0.3, 6.0, 0.2);
        assert!(solve(&beyond_rail, None).is_err());
        // Targets at both ends of the rail travel are solved with the rail inside its range.
        let chain = Chain::of(RobotKind::Wiring7).unwrap();
        for rail in [0.0, 4.4] {
            let pose = chain.fk(&[rail, 0.2, 0.6, -1.0, 0.4, 0.8, 0.1]).unwrap();
            let sol = solve(&pose, None).unwrap();
            assert!((0.0..=4.4).contains(&sol.joints[0]));
            let t = chain.fk(&sol.joints).unwrap();
            assert!((t.translation.vector - pose.translation.vector).norm() < 1e-9);
        }
    }
}
