//! The harness wiring task of seed 000: a blueprint ([`blueprint`]) becomes, per wire segment,
//! a routed cable on the bench ([`route`]), the gripper's Cartesian path along it ([`path`]),
//! joint paths by the hierarchical IK with the rail coordinated ([`ik`], next to two naive rail
//! policies) and the controller's trajectories, one per phase ([`timing`]).

pub mod blueprint;
pub mod ik;
pub mod path;
pub mod route;
pub mod timing;

use std::time::Instant;

use blueprint::{Blueprint, BlueprintError, Segment};
use ik::{solve_path, JointPath, Policy};
use path::{segment_path, SegmentPath};
use timing::{phase_trajectories, PhaseTrajectory};

/// A segment, planned: its path, the joint path of the coordinated rail (and of the two naive
/// policies for comparison), the trajectories of its phases.
#[derive(Debug, Clone, PartialEq)]
pub struct SegmentPlan {
    /// The segment's id.
    pub id: String,
    /// The gripper path.
    pub path: SegmentPath,
    /// The coordinated joint path (what is executed).
    pub ours: JointPath,
    /// The naive policies' joint paths, same start.
    pub naive: Vec<JointPath>,
    /// The trajectories, one per phase.
    pub phases: Vec<PhaseTrajectory>,
    /// Time to plan the segment (path and coordinated IK), ms.
    pub planning_ms: f64,
}

/// Plans segment `seg` of `bp` from configuration `start`; trajectory ids start with
/// `prefix`.
///
/// # Errors
/// The route is impossible, or the coordinated IK finds no continuous solution at some point
/// (out of the arm's or the rail's reach): the error names the segment and the route entry.
pub fn plan_segment(
    bp: &Blueprint,
    seg: &Segment,
    start: &[f64],
    prefix: &str,
) -> Result<SegmentPlan, BlueprintError> {
    let t0 = Instant::now();
    let path = segment_path(bp, seg)?;
    let ours = solve_path(&path, start, Policy::Coordinated);
    let planning_ms = t0.elapsed().as_secs_f64() * 1e3;
    if let Some(k) = ours.q.iter().enumerate().position(|(k, q)| {
        q.is_none() || (k > 0 && ik::jumps(ours.q[k - 1].as_deref(), q.as_deref()))
    }) {
        let p = &path.points[k];
        let place = if p.phase == path::Phase::Route && p.wraps_done < seg.route.len() {
            format!("segment {}: route[{}]", seg.id, p.wraps_done)
        } else if p.wraps_done == 0 {
            format!("segment {}: start", seg.id)
        } else {
            format!("segment {}: end", seg.id)
        };
        return Err(BlueprintError::new(
            place,
            format!(
                "no continuous arm solution at ({:.3}, {:.3}, {:.3}) m: out of the arm's reach from the rail (0-4.4 m) with the gripper down",
                p.tcp[0], p.tcp[1], p.tcp[2]
            ),
        ));
    }
    let q: Vec<Vec<f64>> = ours.q.iter().flatten().cloned().collect();
    let d = protocol::RobotKind::Wiring7.description();
    let phases = phase_trajectories(prefix, &path, &q, seg.speed_m_s, d);
    let naive = [Policy::FixedRail, Policy::PerPoint]
        .into_iter()
        .map(|p| solve_path(&path, start, p))
        .collect();
    Ok(SegmentPlan {
        id: seg.id.clone(),
        path,
        ours,
        naive,
        phases,
        planning_ms,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_pillar_out_of_reach_is_refused_naming_the_route_entry() {
        // Row C (x = 0.65 m) is beyond the arm's reach with the gripper down.
        let text = include_str!("../../../deploy/blueprints/harness-a.toml")
            .replace(
                "{ pillar = \"A8\", side = \"right\", wrap_deg = 195.0 }",
                "{ pillar = \"C8\", side = \"right\", wrap_deg = 195.0 }",
            )
            .replace("position_m = [0.40, 1.30]", "position_m = [0.60, 1.30]")
            .replace(
                "{ pillar = \"A7\", side = \"left\", wrap_deg = 190.0 }",
                "{ pillar = \"C7\", side = \"left\", wrap_deg = 190.0 }",
            )
            .replace("position_m = [0.50, 1.50]", "position_m = [0.70, 1.50]");
        let bp = blueprint::parse(&text).unwrap();
        let home = protocol::RobotKind::Wiring7.description().home();
        let e = plan_segment(&bp, &bp.segments[1], &home, "t").unwrap_err();
        assert!(e.place.starts_with("segment W2: "), "{e}");
        assert!(e.message.contains("out of the arm's reach"), "{e}");
        let ok = plan_segment(&bp, &bp.segments[0], &home, "t").unwrap();
        assert_eq!(ok.phases.len(), 3);
        assert_eq!(ok.naive.len(), 2);
    }
}
