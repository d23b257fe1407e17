//! A segment's joint path as the trajectories the controller executes, one per phase (the
//! gripper closes between the approach and the route, and opens before the retreat): the
//! time between two points is what the laying speed needs for the cable, or what half the
//! joints' velocity limits need, whichever is longer, and at least one control period.

use protocol::messages::command::{CommandHeader, JointTrajectory, TrajectoryPoint};
use protocol::robots::RobotDescription;

use super::path::{Phase, SegmentPath};

/// Shortest time between two trajectory points, s (one control period at 50 Hz).
pub const MIN_DT_S: f64 = 0.02;
/// The fraction of each joint's velocity limit a laying move may use.
pub const VELOCITY_SHARE: f64 = 0.5;

/// One phase's trajectory and the path points it covers.
#[derive(Debug, Clone, PartialEq)]
pub struct PhaseTrajectory {
    /// The phase.
    pub phase: Phase,
    /// The trajectory (its first point is reached from where the previous phase ended).
    pub trajectory: JointTrajectory,
    /// Index of its first path point.
    pub first: usize,
    /// Times of its points from the segment's start, s.
    pub times_s: Vec<f64>,
}

/// The trajectories of a segment's phases, ids `<prefix>-<phase>`; the first point of the
/// approach is timed from the configuration `q[0]` itself (reach it first).
///
/// # Panics
/// Never for a `q` as long as `path.points` (one configuration per point).
#[must_use]
pub fn phase_trajectories(
    prefix: &str,
    path: &SegmentPath,
    q: &[Vec<f64>],
    speed_m_s: f64,
    d: &RobotDescription,
) -> Vec<PhaseTrajectory> {
    let vmax = d.max_velocities();
    let names = d.joint_names();
    // Time of each point from the segment's start.
    let mut t = vec![0.0; q.len()];
    for k in 1..q.len() {
        let a = &path.points[k - 1].tcp;
        let b = &path.points[k].tcp;
        let cable = ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
            / speed_m_s;
        let joints = q[k]
            .iter()
            .zip(&q[k - 1])
            .zip(&vmax)
            .map(|((x, y), v)| (x - y).abs() / (VELOCITY_SHARE * v))
            .fold(0.0, f64::max);
        t[k] = t[k - 1] + cable.max(joints).max(MIN_DT_S);
    }
    let mut out = Vec::new();
    let mut k = 0;
    while k < q.len() {
        let phase = path.points[k].phase;
        let first = k;
        while k < q.len() && path.points[k].phase == phase {
            k += 1;
        }
        // The phase's time origin: the previous phase's last point (or its own first point,
        // reached in one control period, for the approach).
        let origin = if first == 0 {
            t[0] - MIN_DT_S
        } else {
            t[first - 1]
        };
        let points = (first..k)
            .map(|i| {
                let velocities = if i == first || i + 1 == k {
                    vec![0.0; names.len()]
                } else {
                    let dt = t[i + 1] - t[i - 1];
                    q[i + 1]
                        .iter()
                        .zip(&q[i - 1])
                        .map(|(a, b)| (a - b) / dt)
                        .collect()
                };
                TrajectoryPoint {
                    time_from_start_s: t[i] - origin,
                    positions: q[i].clone(),
                    velocities,
                }
            })
            .collect();
        out.push(PhaseTrajectory {
            phase,
            trajectory: JointTrajectory {
                header: CommandHeader::now("twin-core"),
                id: format!("{prefix}-{}", phase.name()),
                joint_names: names.clone(),
                points,
            },
            first,
            times_s: t[first..k].to_vec(),
        });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::super::blueprint::{parse, tests::SMALL};
    use super::super::ik::{solve_path, Policy};
    use super::super::path::segment_path;
    use super::*;

    #[test]
    fn phases_are_timed_within_the_limits_and_the_laying_speed() {
        let bp = parse(SMALL).unwrap();
        let d = protocol::RobotKind::Wiring7.description();
        let p = segment_path(&bp, &bp.segments[0]).unwrap();
        let home = d.home();
        let jp = solve_path(&p, &home, Policy::Coordinated);
        let q: Vec<Vec<f64>> = jp.q.into_iter().map(Option::unwrap).collect();
        let phases = phase_trajectories("t-W1", &p, &q, bp.segments[0].speed_m_s, d);
        assert_eq!(
            phases.iter().map(|x| x.phase).collect::<Vec<_>>(),
            [Phase::Approach, Phase::Route, Phase::Retreat]
        );
        assert_eq!(
            phases
                .iter()
                .map(|x| x.trajectory.points.len())
                .sum::<usize>(),
            q.len()
        );
        let vmax = d.max_velocities();
        for ph in &phases {
            protocol::decode::<JointTrajectory>(&protocol::encode(&ph.trajectory).unwrap())
                .unwrap();
            let pts = &ph.trajectory.points;
            for w in pts.windows(2) {
                let dt = w[1].time_from_start_s - w[0].time_from_start_s;
                assert!(dt >= MIN_DT_S - 1e-12);
                for ((a, b), v) in w[1].positions.iter().zip(&w[0].positions).zip(&vmax) {
                    assert!((a - b).abs() / dt <= VELOCITY_SHARE * v + 1e-9);
                }
            }
        }
        // The route is laid no faster than the segment's speed.
        let route = &phases[1];
        let dur = route.trajectory.points.last().unwrap().time_from_start_s;
        assert!(
            dur >= p.route.length() / bp.segments[0].speed_m_s - 1e-9,
            "{dur}"
        );
    }
}
