//! Joint paths for a gripper path (seed 000 section 3.1.3): at every point the hierarchical
//! IK of [`kinematics::ik::wiring7`], the candidate chosen by `kappa(J) + gamma ||q - q_prev||`,
//! and the rail by one of three policies, compared side by side:
//!
//! * [`Policy::Coordinated`] (ours): the rail is searched near its previous position for the
//!   configuration closest to the previous one: the rail moves with the task and the total
//!   joint displacement is minimised point by point (the first point takes the seed's rail
//!   optimum);
//! * [`Policy::FixedRail`]: the rail held at the first point's optimum for the whole segment;
//! * [`Policy::PerPoint`]: the seed's rail optimum recomputed at every point on its own (no
//!   coordination between points).
//!
//! A point is an interruption when it has no solution, or when the chosen solution is not
//! continuous with the previous one (a joint jumps more than [`JUMP_RAD`], the rail more than
//! [`JUMP_M`], between points [`super::path::STEP_M`] apart).

use std::time::Instant;

use kinematics::ik::{choose, wiring7};
use kinematics::Chain;

use super::path::SegmentPath;

/// A revolute joint moving more than this between two path points breaks continuity, rad.
pub const JUMP_RAD: f64 = 0.35;
/// The rail moving more than this between two path points breaks continuity, m.
pub const JUMP_M: f64 = 0.05;
/// Half-width of the coordinated rail search around the previous rail position, m.
pub const RAIL_WINDOW_M: f64 = 0.03;

/// How the rail is chosen along a path.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Policy {
    /// Rail searched near its previous position for the least joint motion (ours).
    Coordinated,
    /// Rail fixed at the first point's optimum.
    FixedRail,
    /// The seed's rail optimum at every point independently.
    PerPoint,
}

impl Policy {
    /// All three, ours first.
    pub const ALL: [Self; 3] = [Self::Coordinated, Self::FixedRail, Self::PerPoint];

    /// Name in tables.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Coordinated => "coordinated rail (ours)",
            Self::FixedRail => "rail fixed per segment",
            Self::PerPoint => "rail optimum per point",
        }
    }
}

/// A joint path and its figures.
#[derive(Debug, Clone, PartialEq)]
pub struct JointPath {
    /// The policy.
    pub policy: Policy,
    /// A configuration per path point (`None`: no solution there).
    pub q: Vec<Option<Vec<f64>>>,
    /// Points without a continuous solution.
    pub interruptions: usize,
    /// Sum over the points of the arm joints' absolute motion, rad.
    pub arm_displacement_rad: f64,
    /// Sum of the rail's absolute motion, m.
    pub rail_displacement_m: f64,
    /// Time to solve the path, ms.
    pub solve_ms: f64,
}

impl JointPath {
    /// Interruptions per path point.
    #[must_use]
    pub fn interruption_rate(&self) -> f64 {
        self.interruptions as f64 / self.q.len().max(1) as f64
    }

    /// Whether every point has a continuous solution.
    #[must_use]
    pub fn complete(&self) -> bool {
        self.interruptions == 0
    }
}

/// Whether the step from `a` to `b` breaks continuity ([`JUMP_RAD`], [`JUMP_M`]); a step from
/// or to no solution does not count here.
#[must_use]
pub fn jumps(a: Option<&[f64]>, b: Option<&[f64]>) -> bool {
    let (Some(a), Some(b)) = (a, b) else {
        return false;
    };
    (a[0] - b[0]).abs() > JUMP_M
        || a[1..]
            .iter()
            .zip(&b[1..])
            .any(|(x, y)| (x - y).abs() > JUMP_RAD)
}

fn distance(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y) * (x - y))
        .sum::<f64>()
        .sqrt()
}

/// The seed's choice among the solutions with the rail at `rail`, near `prev`.
fn at_rail(
    chain: &Chain,
    target: &nalgebra::Isometry3<f64>,
    rail: f64,
    prev: &[f64],
) -> Option<Vec<f64>> {
    let c = wiring7::solve_at_rail(target, rail, Some(prev)).ok()?;
    let i = choose(chain, &c, Some(prev), wiring7::GAMMA)?;
    Some(c[i].clone())
}

/// The coordinated step: the rail in `prev[0] +- RAIL_WINDOW_M` whose chosen configuration is
/// closest to `prev` (golden-section search, after a coarse scan of the window).
fn coordinated(chain: &Chain, target: &nalgebra::Isometry3<f64>, prev: &[f64]) -> Option<Vec<f64>> {
    let (lo, hi) = (
        (prev[0] - RAIL_WINDOW_M).max(0.0),
        (prev[0] + RAIL_WINDOW_M).min(4.4),
    );
    let cost =
        |x: f64| at_rail(chain, target, x, prev).map_or(f64::INFINITY, |q| distance(&q, prev));
    let n = 12;
    let (mut bx, mut bc) = (prev[0].clamp(lo, hi), cost(prev[0].clamp(lo, hi)));
    for k in 0..=n {
        let x = lo + (hi - lo) * f64::from(k) / f64::from(n);
        let c = cost(x);
        if c < bc {
            (bx, bc) = (x, c);
        }
    }
    if !bc.is_finite() {
        return None;
    }
    let step = (hi - lo) / f64::from(n);
    let (x, c) =
        kinematics::optimize::golden_section(cost, (bx - step).max(lo), (bx + step).min(hi), 1e-5);
    at_rail(chain, target, if c < bc { x } else { bx }, prev)
}

/// The candidate at `rail` nearest to `reference` in joint space (the same branch as
/// `reference` when the rail moves a little: no Jacobian, no conditioning).
fn tracked(target: &nalgebra::Isometry3<f64>, rail: f64, reference: &[f64]) -> Option<Vec<f64>> {
    let c = wiring7::solve_at_rail(target, rail, Some(reference)).ok()?;
    c.into_iter()
        .min_by(|a, b| distance(a, reference).total_cmp(&distance(b, reference)))
}

/// The warm-started coordinated step: the rail predicted from the previous step's motion, the
/// previous configuration's branch there, then Brent's search of the rail in a
/// bracket around the prediction (widened while the minimum sits at its edge) on that branch
/// only, and the seed's choice again at the rail found. `None` when the branch changes on the
/// way or the search leaves the window: the caller falls back to [`coordinated`].
fn coordinated_warm(
    chain: &Chain,
    target: &nalgebra::Isometry3<f64>,
    prev: &[f64],
    rail_step: f64,
) -> Option<Vec<f64>> {
    let (lo, hi) = (
        (prev[0] - RAIL_WINDOW_M).max(0.0),
        (prev[0] + RAIL_WINDOW_M).min(4.4),
    );
    let predicted = (prev[0] + rail_step).clamp(lo, hi);
    // The branch of the previous configuration (continuity), found without conditioning.
    let reference = tracked(target, predicted, prev)?;
    let cost =
        |x: f64| tracked(target, x, &reference).map_or(f64::INFINITY, |q| distance(&q, prev));
    let mut half = WARM_BRACKET_M;
    let rail = loop {
        let (l, h) = ((predicted - half).max(lo), (predicted + half).min(hi));
        let (x, _) = kinematics::optimize::brent(cost, l, h, 1e-5);
        let at_edge = (x - l < 2e-5 && l > lo) || (h - x < 2e-5 && h < hi);
        if !at_edge {
            break x;
        }
        if half >= RAIL_WINDOW_M {
            return None;
        }
        half *= 4.0;
    };
    let q = at_rail(chain, target, rail, prev)?;
    // The seed's choice at the rail found must be the branch searched on.
    (distance(&q, &reference) < JUMP_RAD).then_some(q)
}

/// Half-width of the warm-started rail bracket around the predicted rail, m.
pub const WARM_BRACKET_M: f64 = 0.002;

/// Which rail searches a path is solved with.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Search {
    /// Ours (the default): the coordinated rail warm-started on the previous step's rail
    /// motion, on one branch; the seed's optimum by [`wiring7::solve`].
    Warm,
    /// As first written, the baseline the benchmarks measure against in the same run: the
    /// coordinated rail by a scan of the whole window with the seed's choice at every rail
    /// evaluated; the seed's optimum by [`wiring7::solve_reference`].
    Scan,
}

/// Solves every point of `path` from configuration `start` with `policy`.
#[must_use]
pub fn solve_path(path: &SegmentPath, start: &[f64], policy: Policy) -> JointPath {
    solve_path_with(path, start, policy, Search::Warm)
}

/// [`solve_path`] with the coordinated policy's rail search chosen.
#[must_use]
pub fn solve_path_with(
    path: &SegmentPath,
    start: &[f64],
    policy: Policy,
    search: Search,
) -> JointPath {
    let t0 = Instant::now();
    let chain = Chain::of(protocol::RobotKind::Wiring7).ok();
    let mut prev = start.to_vec();
    let mut fixed_rail = None;
    let mut q = Vec::with_capacity(path.points.len());
    let (mut interruptions, mut arm, mut rail) = (0, 0.0, 0.0);
    let mut rail_step = 0.0;
    let optimum = |target: &nalgebra::Isometry3<f64>, prev: &[f64]| {
        match search {
            Search::Warm => wiring7::solve(target, Some(prev)),
            Search::Scan => wiring7::solve_reference(target, Some(prev)),
        }
        .ok()
        .map(|s| s.joints)
    };
    for (k, p) in path.points.iter().enumerate() {
        let sol = match (policy, k, &chain) {
            (_, _, None) => None,
            (_, 0, _) | (Policy::PerPoint, _, _) => optimum(&p.flange, &prev),
            (Policy::Coordinated, _, Some(c)) => match search {
                Search::Warm => coordinated_warm(c, &p.flange, &prev, rail_step),
                Search::Scan => None,
            }
            .or_else(|| coordinated(c, &p.flange, &prev))
            .or_else(|| optimum(&p.flange, &prev)),
            (Policy::FixedRail, _, Some(c)) => {
                at_rail(c, &p.flange, fixed_rail.unwrap_or(prev[0]), &prev)
            }
        };
        if k == 0 {
            fixed_rail = sol.as_ref().map(|s| s[0]);
        }
        match &sol {
            Some(s) => {
                let jump = k > 0 && jumps(Some(&prev), Some(s));
                if jump {
                    interruptions += 1;
                }
                rail += (s[0] - prev[0]).abs();
                rail_step = if k > 0 { s[0] - prev[0] } else { 0.0 };
                arm += s[1..]
                    .iter()
                    .zip(&prev[1..])
                    .map(|(a, b)| (a - b).abs())
                    .sum::<f64>();
                prev.clone_from(s);
            }
            None => interruptions += 1,
        }
        q.push(sol);
    }
    JointPath {
        policy,
        q,
        interruptions,
        arm_displacement_rad: arm,
        rail_displacement_m: rail,
        solve_ms: t0.elapsed().as_secs_f64() * 1e3,
    }
}

#[cfg(test)]
mod tests {
    use super::super::blueprint::{parse, tests::SMALL};
    use super::super::path::segment_path;
    use super::*;

    #[test]
    fn the_coordinated_rail_follows_the_route_continuously() {
        let bp = parse(SMALL).unwrap();
        let p = segment_path(&bp, &bp.segments[0]).unwrap();
        let home = protocol::RobotKind::Wiring7.description().home();
        let chain = Chain::of(protocol::RobotKind::Wiring7).unwrap();
        let ours = solve_path(&p, &home, Policy::Coordinated);
        assert!(ours.complete(), "{} interruptions", ours.interruptions);
        // Every configuration puts the flange on the path.
        for (q, pt) in ours.q.iter().zip(&p.points) {
            let f = chain.fk(q.as_ref().unwrap()).unwrap();
            assert!((f.translation.vector - pt.flange.translation.vector).norm() < 1e-6);
        }
        for policy in [Policy::FixedRail, Policy::PerPoint] {
            let other = solve_path(&p, &home, policy);
            eprintln!(
                "{policy:?}: {} interruptions, arm {:.3} rad, rail {:.3} m",
                other.interruptions, other.arm_displacement_rad, other.rail_displacement_m
            );
        }
        eprintln!(
            "ours: arm {:.3} rad, rail {:.3} m, {:.0} ms",
            ours.arm_displacement_rad, ours.rail_displacement_m, ours.solve_ms
        );
    }
}

#[cfg(test)]
mod example {
    use super::super::blueprint::parse;
    use super::super::path::segment_path;
    use super::*;

    #[test]
    fn the_example_blueprint_is_laid_without_interruption_or_contact_by_the_coordinated_rail() {
        let bp = parse(include_str!("../../../deploy/blueprints/harness-a.toml")).unwrap();
        assert_eq!(bp.segments.len(), 3);
        let wrapped: std::collections::HashSet<usize> = bp
            .segments
            .iter()
            .flat_map(|s| s.route.iter().map(|(_, p)| *p))
            .collect();
        assert!(wrapped.len() >= 12);
        let mut q = protocol::RobotKind::Wiring7.description().home();
        let world =
            crate::collision::CollisionWorld::new(protocol::RobotKind::Wiring7, &bp.scene())
                .unwrap();
        for s in &bp.segments {
            let p = segment_path(&bp, s).unwrap();
            let ours = solve_path(&p, &q, Policy::Coordinated);
            let scan = solve_path_with(&p, &q, Policy::Coordinated, Search::Scan);
            eprintln!(
                "{}: warm search {:.0} ms, scan {:.0} ms ({:.1}x); arm {:.3} vs {:.3} rad, rail {:.4} vs {:.4} m",
                s.id,
                ours.solve_ms,
                scan.solve_ms,
                scan.solve_ms / ours.solve_ms,
                ours.arm_displacement_rad,
                scan.arm_displacement_rad,
                ours.rail_displacement_m,
                scan.rail_displacement_m
            );
            // The warm search finds what the scan finds, to a hair.
            assert!(scan.complete());
            assert!(
                (ours.arm_displacement_rad - scan.arm_displacement_rad).abs()
                    < 0.02 * scan.arm_displacement_rad,
                "{}: arm motion {} vs {}",
                s.id,
                ours.arm_displacement_rad,
                scan.arm_displacement_rad
            );
            let fixed = solve_path(&p, &q, Policy::FixedRail);
            eprintln!(
                "{}: {} points, ours {} interruptions {:.2} rad {:.3} m {:.0} ms; fixed {} interruptions {:.2} rad",
                s.id,
                p.points.len(),
                ours.interruptions,
                ours.arm_displacement_rad,
                ours.rail_displacement_m,
                ours.solve_ms,
                fixed.interruptions,
                fixed.arm_displacement_rad
            );
            assert!(
                ours.complete(),
                "{}: {} interruptions",
                s.id,
                ours.interruptions
            );
            let nearest = ours
                .q
                .iter()
                .filter_map(|q| world.clearance_within(q.as_ref().unwrap(), 0.05))
                .min_by(|a, b| a.distance_m.total_cmp(&b.distance_m));
            // The gripper keeps more than the twin's 5 mm collision radius from the pillars.
            let nearest = nearest.unwrap();
            assert!(nearest.distance_m > 0.005, "{}: {nearest:?}", s.id);
            q = ours.q.last().unwrap().clone().unwrap();
        }
    }
}
