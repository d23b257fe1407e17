//! Hierarchical IK of the 7-axis wiring robot (seed 000): rail, wrist centre, closed-form
//! joints 1-3, ZYZ wrist, choice by conditioning and continuity.
//!
//! 1. **Rail.** `d7` minimises
//!    `c(d7) = ||J_a^+(theta(d7)) (p_y - d7) e_y||^2 + lambda ||theta(d7) - theta_mid||^2`,
//!    `lambda = 0.1`, over `[0, 4.4 m]`, where `theta(d7)` is the arm solution at that rail
//!    position with the lowest cost and `J_a` its translational Jacobian: the joint motion the
//!    arm would need to cover the target's offset from the carriage, plus the distance from
//!    mid-range. The rail positions from which the wrist centre is in reach are found in
//!    closed form (up to two intervals, [`RAIL_SCAN_STEP_M`] scans each); Brent's search
//!    refines every local minimum of the scan ([`RAIL_TOLERANCE_M`]), and each singular end of
//!    an interval (the elbow stretched or folded), where the cost can dip within a millimetre,
//!    gets a fine scan of its own; where the joint limits end the solutions inside an
//!    interval the edge is bisected. `||J_a^+ b||^2` is `b^T (J_a J_a^T)^-1 b` by a 3 x 3
//!    Cholesky, computed once per arm posture (both wrists share it) without allocation.
//!    [`brute_force_rail`] scans at 1 mm for comparison; [`solve_reference`] is the optimiser
//!    as first written, the benchmarks' baseline.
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

use nalgebra::{Isometry3, Vector3};
use protocol::RobotKind;

use super::{choose, planar_2r, shoulder_branches, wrap, IkError, IkSolution};
use crate::chain::Chain;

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
    /// Links 1-5 as `[cos alpha, sin alpha, a, d, theta offset]` (standard D-H).
    dh: [[f64; 5]; 5],
    /// Joints 4-6 meet in one point (`a4 = d5 = a5 = 0`).
    spherical_wrist: bool,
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
    if chain.convention != protocol::robots::DhConvention::Standard || l.len() != 6 {
        return Err(IkError::Unreachable(
            "the wiring robot's closed form needs six standard D-H rows".into(),
        ));
    }
    let mut dh = [[0.0; 5]; 5];
    for (row, link) in dh.iter_mut().zip(l) {
        let (sa, ca) = link.alpha.sin_cos();
        *row = [ca, sa, link.a, link.d, link.theta_offset];
    }
    Ok(Arm {
        dh,
        axis: chain.rail_axis.unwrap_or_else(Vector3::y),
        rail: (d.joints[0].lower, d.joints[0].upper),
        d1: l[0].d,
        a2: l[1].a,
        a3: l[2].a,
        d4: l[3].d,
        d6: l[5].d,
        spherical_wrist: l[3].a == 0.0 && l[4].a == 0.0 && l[4].d == 0.0,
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

/// The closed-form solutions at one rail position before the limit check, rail first: at most
/// two shoulders x two elbows x two wrists.
struct Raw {
    q: [[f64; 7]; 8],
    /// Which shoulder and elbow (the arm posture) each solution has: its two wrists share it.
    posture: [u8; 8],
    n: usize,
    /// Why a branch gave nothing (the last reason).
    last_err: Option<IkError>,
}

impl Raw {
    fn solutions(&self) -> &[[f64; 7]] {
        &self.q[..self.n]
    }
}

fn raw_at(a: &Arm, target: &Isometry3<f64>, rail: f64, near: Option<&[f64]>) -> Raw {
    // The carriage only translates: in its frame the target keeps its rotation.
    let r = target.rotation.to_rotation_matrix().into_inner();
    let w = target.translation.vector - a.axis * rail + a.d6 * r.column(1);
    // R_E Rx(pi/2), whose columns are R_E's x, z and -y.
    let r_x = nalgebra::Matrix3::from_columns(&[
        r.column(0).into_owned(),
        r.column(2).into_owned(),
        -r.column(1),
    ]);
    let mut out = Raw {
        q: [[0.0; 7]; 8],
        posture: [0; 8],
        n: 0,
        last_err: None,
    };
    let mut posture = 0;
    let shoulders = match shoulder_branches(&w, a.d4) {
        Ok(s) => s,
        Err(e) => {
            out.last_err = Some(e);
            return out;
        }
    };
    for t1 in shoulders {
        let (s1, c1) = t1.sin_cos();
        // The wrist centre in frame 1: (Trans_z(d1) Rz(t1) Rx(pi/2))^-1 w.
        let (x1, y1) = (c1 * w.x + s1 * w.y, w.z - a.d1);
        let elbows = match planar_2r(x1, y1, a.a2, a.a3) {
            Ok(e) => e,
            Err(e) => {
                out.last_err = Some(e);
                continue;
            }
        };
        for (t2, t3) in elbows {
            // R_03 = Rz(t1) Rx(pi/2) Rz(t2 + t3).
            let (s23, c23) = (t2 + t3).sin_cos();
            let r03 = nalgebra::Matrix3::new(
                c1 * c23,
                -c1 * s23,
                s1,
                s1 * c23,
                -s1 * s23,
                -c1,
                s23,
                c23,
                0.0,
            );
            let m = r03.transpose() * r_x;
            let sb = m[(0, 2)].hypot(m[(1, 2)]);
            posture += 1;
            let mut push = |t4: f64, t5: f64, t6: f64| {
                out.q[out.n] = [rail, t1, t2, t3, t4, t5, t6];
                out.posture[out.n] = posture;
                out.n += 1;
            };
            if sb < 1e-7 {
                // theta5 = 0: only theta4 + theta6 is defined; theta4 keeps its previous value.
                let Some(n) = near else {
                    out.last_err = Some(IkError::Singular(
                        "wrist singularity: joints 4 and 6 are aligned (joint 5 at 0); give the previous configuration to resolve them".into(),
                    ));
                    continue;
                };
                let sum = m[(1, 0)].atan2(m[(0, 0)]);
                let t4 = n[4];
                push(t4, 0.0, wrap(sum - t4));
            } else {
                let b = sb.atan2(m[(2, 2)]);
                let a4 = m[(1, 2)].atan2(m[(0, 2)]);
                let c6 = m[(2, 1)].atan2(-m[(2, 0)]);
                push(a4, b, c6);
                push(
                    wrap(a4 + std::f64::consts::PI),
                    -b,
                    wrap(c6 + std::f64::consts::PI),
                );
            }
        }
    }
    out
}

fn solve_at(
    a: &Arm,
    target: &Isometry3<f64>,
    rail: f64,
    near: Option<&[f64]>,
) -> Result<Vec<Vec<f64>>, IkError> {
    let description = RobotKind::Wiring7.description();
    let raw = raw_at(a, target, rail, near);
    let solutions: Vec<Vec<f64>> = raw.solutions().iter().map(|q| q.to_vec()).collect();
    super::candidates(
        &a.chain,
        &description.joints,
        target,
        &solutions,
        raw.last_err,
    )
}

/// `||J_a^+ b||^2` for the translational Jacobian `J_a` of the arm joints at `q`.
fn reach_term(a: &Arm, q: &[f64; 7], p_e: &Vector3<f64>, b: &Vector3<f64>) -> Option<f64> {
    // Frames 0-5 by standard D-H, one sine and cosine per joint: joint i+1 turns about the
    // z axis of frame i, through its origin (as in `jacobian::jacobian`).
    let mut r = nalgebra::Matrix3::identity();
    let mut o = a.axis * q[0];
    let mut j = nalgebra::Matrix3x6::zeros();
    for (i, &[ca, sa, len, d, offset]) in a.dh.iter().enumerate() {
        j.set_column(i, &r.column(2).cross(&(p_e - o)));
        let (s, c) = (q[i + 1] + offset).sin_cos();
        o += r * Vector3::new(len * c, len * s, d);
        r *= nalgebra::Matrix3::new(c, -s * ca, s * sa, s, c * ca, -c * sa, 0.0, sa, ca);
    }
    j.set_column(5, &r.column(2).cross(&(p_e - o)));
    // ||J+ b||^2 = b^T (J J^T)^-1 b for a full-rank J (3 x 3 Cholesky, no SVD); the
    // pseudo-inverse only where J J^T is singular.
    if let Some(ch) = (j * j.transpose()).cholesky() {
        Some(b.dot(&ch.solve(b)))
    } else {
        j.pseudo_inverse(1e-12).ok().map(|p| (p * b).norm_squared())
    }
}

/// The rail cost of seed 000 at `rail`: the lowest cost over the arm solutions there within
/// the limits. Variants of a joint 360 degrees apart share the Jacobian, so the mid-range term
/// takes each joint's in-limit variant nearest to mid-range; no allocation, no FK round trip
/// (the solution finally returned is verified by [`solve_at`]).
fn rail_cost(a: &Arm, target: &Isometry3<f64>, rail: f64, near: Option<&[f64]>) -> Option<f64> {
    let joints = &RobotKind::Wiring7.description().joints;
    if !joints[0].within_limits(rail) {
        return None;
    }
    let raw = raw_at(a, target, rail, near);
    let b = a.axis * (target.translation.vector.dot(&a.axis) - rail);
    let p_e = target.translation.vector;
    // With a spherical wrist the two wrist solutions of one arm posture differ in the sign of
    // joint 5's axis only: one J_a J_a^T, one reach term.
    let mut last: Option<(u8, f64)> = None;
    let mut best: Option<f64> = None;
    'solutions: for (q, &posture) in raw.solutions().iter().zip(&raw.posture) {
        let mut mid = 0.0;
        for ((&v, spec), m) in q[1..].iter().zip(&joints[1..]).zip(&a.mid) {
            // The variant nearest to mid-range is the only candidate: every other one is at
            // least pi farther, outside a range narrower than 2 pi, and farther in a wider one.
            let tau = std::f64::consts::TAU;
            let x = v + tau * ((m - v) / tau).round();
            if x < spec.lower - 1e-12 || x > spec.upper + 1e-12 {
                continue 'solutions;
            }
            let d = x.clamp(spec.lower, spec.upper) - m;
            mid += d * d;
        }
        let reach = match last {
            Some((p, r)) if a.spherical_wrist && p == posture => r,
            _ => {
                let Some(r) = reach_term(a, q, &p_e, &b) else {
                    continue;
                };
                last = Some((posture, r));
                r
            }
        };
        let c = reach + LAMBDA * mid;
        if best.is_none_or(|bc| c < bc) {
            best = Some(c);
        }
    }
    best
}

/// The rail positions from which the wrist centre of `target` is within the arm's reach
/// (outside the shoulder offset, inside the elbow's annulus), in closed form: up to two
/// intervals, clipped to the travel. `None` for a rail axis with a vertical component (then
/// the caller scans the whole reach).
fn reachable_rail(a: &Arm, target: &Isometry3<f64>) -> Option<Vec<(f64, f64)>> {
    if a.axis.z.abs() > 1e-12 {
        return None;
    }
    let w =
        target.translation.vector + a.d6 * target.rotation.to_rotation_matrix().matrix().column(1);
    let along = w.dot(&a.axis);
    // With t = rail - along: the wrist's squared distance from the base axis is t^2 + m_s, and
    // from the shoulder t^2 + m_p (the axis is horizontal).
    let m_s = w.norm_squared() - w.z * w.z - along * along;
    let m_p = (w - Vector3::z() * a.d1).norm_squared() - along * along;
    let d4 = a.d4 * a.d4;
    let (a2, a3) = (a.a2.abs(), a.a3.abs());
    let lo2 = (d4 - m_s).max((a2 - a3).powi(2) + d4 - m_p).max(0.0);
    let hi2 = (a2 + a3).powi(2) + d4 - m_p;
    // The ends are singular (the elbow stretched or folded, the wrist on the shoulder offset):
    // a hair inside, the closed form solves them.
    let (tl, th) = if lo2 > 0.0 {
        (
            lo2.sqrt() + EDGE_MARGIN_M,
            hi2.max(0.0).sqrt() - EDGE_MARGIN_M,
        )
    } else {
        (0.0, hi2.max(0.0).sqrt() - EDGE_MARGIN_M)
    };
    if hi2 < lo2 || th < tl {
        return Some(Vec::new());
    }
    let mut out = Vec::with_capacity(2);
    for (l, h) in [(along - th, along - tl), (along + tl, along + th)] {
        let (l, h) = (l.max(a.rail.0), h.min(a.rail.1));
        if l <= h {
            out.push((l, h));
        }
    }
    // Touching halves (no hole in the middle) are one interval.
    if out.len() == 2 && out[1].0 - out[0].1 < 1e-12 {
        out = vec![(out[0].0, out[1].1)];
    }
    Some(out)
}

/// The rail travel within the arm's whole reach of `target` (empty when `lo > hi`).
fn reach_span(a: &Arm, target: &Isometry3<f64>) -> (f64, f64) {
    let reach = a.a2.abs() + a.a3.abs() + a.d4.abs() + a.d6.abs();
    let py = target.translation.vector.dot(&a.axis);
    ((py - reach).max(a.rail.0), (py + reach).min(a.rail.1))
}

/// Rail position minimising the seed's cost: a scan at [`RAIL_SCAN_STEP_M`] (finer where
/// that finds no solution) over the rail positions that can reach the target, then Brent's
/// search from every local minimum of the scan (the cost has one per arm posture family) and
/// near each singular end; returns (rail, cost).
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
    let intervals = reachable_rail(a, target).unwrap_or_else(|| vec![reach_span(a, target)]);
    let f = |x: f64| rail_cost(a, target, x, near).unwrap_or(f64::INFINITY);
    let mut best: Option<(f64, f64)> = None;
    let mut keep = |x: f64, c: f64| {
        if c.is_finite() && best.is_none_or(|(_, bc)| c < bc) {
            best = Some((x, c));
        }
    };
    for (lo, hi) in intervals {
        if lo > hi {
            continue;
        }
        let steps = ((hi - lo) / scan_step).ceil().max(2.0) as usize;
        let step = (hi - lo) / steps as f64;
        let scan: Vec<(f64, f64)> = (0..=steps)
            .map(|k| {
                let x = lo + step * k as f64;
                (x, f(x))
            })
            .collect();
        for (k, &(x0, c0)) in scan.iter().enumerate() {
            let left = k.checked_sub(1).map_or(f64::INFINITY, |i| scan[i].1);
            let right = scan.get(k + 1).map_or(f64::INFINITY, |s| s.1);
            if !c0.is_finite() || c0 > left || c0 > right {
                continue;
            }
            let (l, h) = ((x0 - step).max(lo), (x0 + step).min(hi));
            let (xr, cr) = crate::optimize::brent(f, l, h, RAIL_TOLERANCE_M);
            if cr <= c0 {
                keep(xr, cr);
            } else {
                keep(x0, c0);
            }
        }
        // The edges of the feasible rail: the interval's ends (the elbow stretched or folded,
        // the wrist over the shoulder offset) and where the joint limits end the solutions
        // inside it (bisected). Next to the singular ends the cost can dip within a
        // millimetre, between the scan's samples: a fine scan inwards from each of them,
        // Brent's search around its best. At a limit's edge the cost is smooth: the edge
        // itself is the candidate.
        let mut edges: Vec<(f64, f64, f64)> = Vec::new();
        if let (Some(&(x, c)), Some(&(y, d))) = (scan.first(), scan.last()) {
            if c.is_finite() {
                edges.push((x, c, 1.0));
            }
            if d.is_finite() {
                edges.push((y, d, -1.0));
            }
        }
        for pair in scan.windows(2) {
            let ((x0, c0), (x1, c1)) = (pair[0], pair[1]);
            if c0.is_finite() == c1.is_finite() {
                continue;
            }
            let (mut inside, mut outside, mut c) = if c0.is_finite() {
                (x0, x1, c0)
            } else {
                (x1, x0, c1)
            };
            while (outside - inside).abs() > RAIL_TOLERANCE_M {
                let m = 0.5 * (inside + outside);
                let cm = f(m);
                if cm.is_finite() {
                    (inside, c) = (m, cm);
                } else {
                    outside = m;
                }
            }
            // An end sample just outside the closed form's tolerance is a singular end too.
            if (inside - lo).min(hi - inside) < 2.0 * RAIL_TOLERANCE_M {
                edges.push((inside, c, (inside - outside).signum()));
            } else {
                keep(inside, c);
            }
        }
        for (x, c, dir) in edges {
            let fine: Vec<(f64, f64)> = std::iter::once((x, c))
                .chain(EDGE_OFFSETS_M.iter().map(|d| {
                    let y = (x + dir * d).clamp(lo, hi);
                    (y, f(y))
                }))
                .collect();
            let (k, &(xb, cb)) = fine
                .iter()
                .enumerate()
                .min_by(|p, q| p.1 .1.total_cmp(&q.1 .1))?;
            keep(xb, cb);
            if k > 0 && k + 1 < fine.len() {
                let (xr, cr) =
                    crate::optimize::brent(f, fine[k - 1].0, fine[k + 1].0, RAIL_TOLERANCE_M);
                keep(xr, cr);
            }
        }
    }
    best
}

/// How far inside the singular ends of the reachable rail the scan starts, m.
const EDGE_MARGIN_M: f64 = 1e-7;

/// The fine scan inwards from each edge of the feasible rail, m: denser near the edge, where
/// the singular postures make the cost change fastest.
const EDGE_OFFSETS_M: [f64; 4] = [1e-4, 4e-4, 1.5e-3, 5e-3];

/// The rail position and cost found by scanning the whole travel at 1 mm (for comparison with
/// the optimiser).
#[must_use]
pub fn brute_force_rail(target: &Isometry3<f64>, near: Option<&[f64]>) -> Option<(f64, f64)> {
    let a = arm().ok()?;
    let n = ((a.rail.1 - a.rail.0) / 0.001).round() as usize;
    let mut best: Option<(f64, f64)> = None;
    for k in 0..=n {
        let x = a.rail.0 + (a.rail.1 - a.rail.0) * k as f64 / n as f64;
        if let Some(c) = rail_cost(a, target, x, near) {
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
    solve_with(target, near, optimise_rail)
}

/// A rail optimiser: (rail, cost) for a target and the previous configuration.
type RailOptimiser = fn(&Arm, &Isometry3<f64>, Option<&[f64]>) -> Option<(f64, f64)>;

/// The hierarchical IK with the rail optimiser `optimiser`.
fn solve_with(
    target: &Isometry3<f64>,
    near: Option<&[f64]>,
    optimiser: RailOptimiser,
) -> Result<IkSolution, IkError> {
    let a = arm()?;
    if let Some(n) = near {
        if n.len() != 7 {
            return Err(IkError::NearLength {
                expected: 7,
                found: n.len(),
            });
        }
    }
    let Some((rail, _)) = optimiser(a, target, near) else {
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

/// The hierarchical IK as first written (commit 9418d29, 2.26 ms per pose on 2026-12-12):
/// the rail by a 20 mm scan of the target's reach and a golden-section search around the best
/// sample, each rail cost from every in-limit candidate's generic Jacobian and SVD
/// pseudo-inverse. Kept as the baseline the benchmarks measure [`solve`] against in the same
/// run, and as the tests' oracle of the rail cost.
///
/// # Errors
/// As [`solve`].
pub fn solve_reference(
    target: &Isometry3<f64>,
    near: Option<&[f64]>,
) -> Result<IkSolution, IkError> {
    solve_with(target, near, reference_optimise_rail)
}

/// The rail cost as first written: over every in-limit candidate of [`solve_at`], the
/// Jacobian from the generic chain, the pseudo-inverse by SVD.
fn reference_rail_cost(
    a: &Arm,
    target: &Isometry3<f64>,
    rail: f64,
    near: Option<&[f64]>,
) -> Option<f64> {
    let b = a.axis * (target.translation.vector.dot(&a.axis) - rail);
    let mut best: Option<f64> = None;
    // Candidates 360 degrees apart share their Jacobian: one pseudo-inverse per arm posture.
    let mut postures = super::Postures::new(&a.chain);
    for q in solve_at(a, target, rail, near).ok()? {
        let Some(reach) = postures.get_or_insert_with(&q, || {
            let j = crate::jacobian::jacobian(&a.chain, &q).ok()?;
            let pinv = j
                .fixed_view::<3, 6>(0, 1)
                .into_owned()
                .pseudo_inverse(1e-12)
                .ok()?;
            Some((pinv * b).norm_squared())
        }) else {
            continue;
        };
        let mid: f64 = q[1..]
            .iter()
            .zip(&a.mid)
            .map(|(x, m)| (x - m) * (x - m))
            .sum();
        let c = reach + LAMBDA * mid;
        if best.is_none_or(|bc| c < bc) {
            best = Some(c);
        }
    }
    best
}

fn reference_optimise_rail(
    a: &Arm,
    target: &Isometry3<f64>,
    near: Option<&[f64]>,
) -> Option<(f64, f64)> {
    const STEP_M: f64 = 0.02;
    let (lo, hi) = reach_span(a, target);
    if lo > hi {
        return None;
    }
    let steps = ((hi - lo) / STEP_M).ceil().max(1.0) as usize;
    let mut best: Option<(f64, f64)> = None;
    for k in 0..=steps {
        let x = lo + (hi - lo) * k as f64 / steps as f64;
        if let Some(c) = reference_rail_cost(a, target, x, near) {
            if best.is_none_or(|(_, bc)| c < bc) {
                best = Some((x, c));
            }
        }
    }
    let (x0, c0) = best?;
    let (l, h) = ((x0 - STEP_M).max(lo), (x0 + STEP_M).min(hi));
    let f = |x: f64| reference_rail_cost(a, target, x, near).unwrap_or(f64::INFINITY);
    let (xr, cr) = crate::optimize::golden_section(f, l, h, RAIL_TOLERANCE_M);
    Some(if cr <= c0 { (xr, cr) } else { (x0, c0) })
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
    fn the_fast_rail_cost_and_the_reachable_rail_agree_with_the_reference() {
        let chain = Chain::of(RobotKind::Wiring7).unwrap();
        let a = arm().unwrap();
        let mut rng = rand::rngs::StdRng::seed_from_u64(11);
        let (mut compared, mut inside) = (0, 0);
        for _ in 0..30 {
            let q = random_q(&mut rng);
            let pose = chain.fk(&q).unwrap();
            let intervals = reachable_rail(a, &pose).unwrap();
            for k in 0..=880 {
                let rail = 4.4 * f64::from(k) / 880.0;
                let fast = rail_cost(a, &pose, rail, Some(&q));
                let slow = reference_rail_cost(a, &pose, rail, Some(&q));
                match (fast, slow) {
                    (Some(f), Some(s)) => {
                        assert!(
                            (f - s).abs() <= 1e-9 * s.abs().max(1.0),
                            "{rail}: {f} vs {s}"
                        );
                        compared += 1;
                    }
                    (None, None) => {}
                    other => panic!("{q:?} at {rail}: {other:?}"),
                }
                let within = intervals.iter().any(|(l, h)| {
                    rail >= l - 2.0 * EDGE_MARGIN_M && rail <= h + 2.0 * EDGE_MARGIN_M
                });
                if slow.is_some() {
                    assert!(within, "{rail} reaches but is outside {intervals:?}");
                }
                // Strictly inside an interval the closed form has solutions (limits aside).
                if intervals
                    .iter()
                    .any(|(l, h)| rail > l + 1e-6 && rail < h - 1e-6)
                {
                    assert!(
                        raw_at(a, &pose, rail, Some(&q)).n > 0,
                        "{rail} in {intervals:?}"
                    );
                    inside += 1;
                }
            }
        }
        assert!(
            compared > 3000 && inside > compared,
            "{compared} compared, {inside} inside"
        );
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
        for i in 0..100 {
            let q = random_q(&mut rng);
            let pose = chain.fk(&q).unwrap();
            let sol = solve(&pose, None).unwrap_or_else(|e| panic!("{q:?}: {e}"));
            let t = chain.fk(&sol.joints).unwrap();
            assert!((t.translation.vector - pose.translation.vector).norm() < 1e-9);
            assert!(t.rotation.angle_to(&pose.rotation) < 1e-9);
            if i < 60 {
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
            worst < 1e-3,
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
