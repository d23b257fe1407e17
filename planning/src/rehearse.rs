//! Simulation mode: a trajectory stepped on the virtual robot before it is dispatched.
//!
//! The virtual robot is the same trajectory sampler and servo model the edge agent executes
//! with (`kinematics::trajectory`, `kinematics::servo`), run with the twin's estimate of the
//! robot's servo parameters at the robot's control rate. Every step checks the reference
//! against the joint position and velocity limits and the virtual robot's configuration
//! against the collision world; between two steps the configuration is also checked at the
//! planner's edge resolution, so a fast joint cannot jump through a thin pillar between two
//! control periods. A link closer to a scene object than the collision radius is a violation
//! too (the safety rule's distance). The first violation ends the rehearsal.

use std::time::Instant;

use kinematics::servo::{ServoArm, ServoModel};
use kinematics::trajectory::{TimedTrajectory, TrajectoryError};
use protocol::messages::command::JointTrajectory;
use protocol::messages::twin::{Rehearsal, Violation, ViolationKind};
use protocol::robots::RobotDescription;

use crate::collision::CollisionWorld;

/// How a rehearsal runs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RehearsalOptions {
    /// The robot's control rate, Hz.
    pub control_rate_hz: f64,
    /// The twin's servo model of the robot.
    pub model: ServoModel,
    /// A link closer than this to a scene object is a violation, m.
    pub collision_radius_m: f64,
    /// Configurations between control steps are checked at this joint-space resolution.
    pub edge_resolution: f64,
    /// Clearances up to this distance are reported, m.
    pub report_clearance_m: f64,
    /// How long after the trajectory's end the virtual robot may take to settle, s.
    pub settle_s: f64,
}

impl Default for RehearsalOptions {
    fn default() -> Self {
        Self {
            control_rate_hz: 50.0,
            model: ServoModel::NOMINAL,
            collision_radius_m: 0.005,
            edge_resolution: 0.02,
            report_clearance_m: 0.25,
            settle_s: 2.0,
        }
    }
}

/// The rehearsal's report and the virtual robot's motion.
#[derive(Debug, Clone, PartialEq)]
pub struct Rehearsed {
    /// The report (the wire document).
    pub report: Rehearsal,
    /// The virtual robot's positions after each control step: `(t, q)`, `t` in s after the
    /// trajectory starts, in the robot's joint order.
    pub motion: Vec<(f64, Vec<f64>)>,
}

/// The virtual robot: the trajectory sampled `dead_time_s` late and the servo model stepped
/// at the control rate, until it settles (within `1e-4` of the goal) or `settle_s` after the
/// trajectory's end.
struct VirtualRobot {
    timed: TimedTrajectory,
    servo: ServoArm,
    dt: f64,
    settle_s: f64,
    k: u64,
}

/// Relative tolerance of the reference velocity check ([`rehearse`]'s velocity limit).
pub const VELOCITY_TOLERANCE: f64 = 1e-4;

/// One control step of the virtual robot.
struct Step {
    /// Index, 1-based.
    k: u64,
    /// Time after the start, s.
    t: f64,
    /// The reference velocity the servo was given.
    reference_velocity: Vec<f64>,
    /// Positions after the step.
    q: Vec<f64>,
    /// The virtual robot settled, or ran out of time: this is the last step.
    last: bool,
}

impl VirtualRobot {
    fn new(
        description: &RobotDescription,
        trajectory: &JointTrajectory,
        start: &[f64],
        model: ServoModel,
        control_rate_hz: f64,
        settle_s: f64,
    ) -> Result<Self, TrajectoryError> {
        Ok(Self {
            timed: TimedTrajectory::accept(trajectory, description, start)?,
            servo: ServoArm::new(&description.joints, start, model),
            dt: 1.0 / control_rate_hz,
            settle_s,
            k: 0,
        })
    }

    fn step(&mut self) -> Step {
        self.k += 1;
        let t = self.k as f64 * self.dt;
        let (r, v) = self.timed.sample(self.servo.reference_time(t));
        self.servo.step(&r, &v, self.dt);
        let q = self.servo.positions();
        let end = self.timed.duration_s();
        let settled = t >= end
            && q.iter()
                .zip(self.timed.goal())
                .all(|(a, b)| (a - b).abs() < 1e-4);
        Step {
            k: self.k,
            t,
            reference_velocity: v,
            q,
            last: settled || t > end + self.settle_s,
        }
    }
}

/// Simulates the servo model along `trajectory` from `start`, without any checks: the
/// predicted motion `(t, q)` at the control rate until it settles (within `1e-4` of the goal)
/// or `settle_s` after the end.
///
/// # Errors
/// The trajectory does not fit the robot (unknown or missing joints, positions out of limits).
pub fn simulate(
    description: &RobotDescription,
    trajectory: &JointTrajectory,
    start: &[f64],
    model: ServoModel,
    control_rate_hz: f64,
    settle_s: f64,
) -> Result<Vec<(f64, Vec<f64>)>, TrajectoryError> {
    let mut robot = VirtualRobot::new(
        description,
        trajectory,
        start,
        model,
        control_rate_hz,
        settle_s,
    )?;
    let mut out = Vec::new();
    loop {
        let step = robot.step();
        out.push((step.t, step.q));
        if step.last {
            return Ok(out);
        }
    }
}

/// The violation of a trajectory that does not fit the robot.
fn limit_violation(trajectory: &JointTrajectory, e: &TrajectoryError) -> Violation {
    let (time_s, joint, value, limit) = match e {
        TrajectoryError::OutOfLimits {
            point,
            joint,
            value,
            lower,
            upper,
        } => (
            trajectory.points[*point].time_from_start_s,
            Some(joint.clone()),
            Some(*value),
            Some(if value < lower { *lower } else { *upper }),
        ),
        _ => (0.0, None, None, None),
    };
    Violation {
        kind: ViolationKind::JointLimit,
        time_s,
        joint,
        link: None,
        other: None,
        distance_m: None,
        value,
        limit,
        message: e.to_string(),
    }
}

/// Checks one configuration of the virtual robot at time `ts`: contact, then proximity.
fn check_configuration(
    world: &CollisionWorld,
    qs: &[f64],
    ts: f64,
    o: &RehearsalOptions,
    min_clearance: &mut Option<f64>,
) -> Option<Violation> {
    if let Some(c) = world.check(qs) {
        *min_clearance = Some(0.0);
        return Some(Violation {
            kind: ViolationKind::Collision,
            time_s: ts,
            joint: None,
            link: Some(c.link.clone()),
            other: Some(c.other.clone()),
            distance_m: Some(0.0),
            value: None,
            limit: None,
            message: format!(
                "link `{}` collides with {} `{}` at t = {ts:.3} s",
                c.link,
                if c.with_scene { "scene object" } else { "link" },
                c.other
            ),
        });
    }
    let c = world.clearance_within(qs, o.report_clearance_m)?;
    *min_clearance = Some(min_clearance.map_or(c.distance_m, |m| m.min(c.distance_m)));
    (c.distance_m < o.collision_radius_m).then(|| Violation {
        kind: ViolationKind::Proximity,
        time_s: ts,
        joint: None,
        link: Some(c.link.clone()),
        other: Some(c.object.clone()),
        distance_m: Some(c.distance_m),
        value: None,
        limit: Some(o.collision_radius_m),
        message: format!(
            "link `{}` comes within {:.1} mm of `{}` (collision radius {:.1} mm) at t = {ts:.3} s",
            c.link,
            c.distance_m * 1e3,
            c.object,
            o.collision_radius_m * 1e3
        ),
    })
}

/// Rehearses `trajectory` from `start` in `world`.
#[must_use]
pub fn rehearse(
    world: &CollisionWorld,
    description: &RobotDescription,
    trajectory: &JointTrajectory,
    start: &[f64],
    o: &RehearsalOptions,
) -> Rehearsed {
    let t0 = Instant::now();
    let finish = |violation: Option<Violation>,
                  steps: u64,
                  simulated_s: f64,
                  min_clearance_m: Option<f64>,
                  motion: Vec<(f64, Vec<f64>)>| Rehearsed {
        report: Rehearsal {
            passed: violation.is_none(),
            violation,
            steps,
            control_rate_hz: o.control_rate_hz,
            simulated_s,
            min_clearance_m,
            model: o.model,
            rehearsal_time_ms: t0.elapsed().as_secs_f64() * 1e3,
        },
        motion,
    };
    let mut robot = match VirtualRobot::new(
        description,
        trajectory,
        start,
        o.model,
        o.control_rate_hz,
        o.settle_s,
    ) {
        Ok(r) => r,
        Err(e) => {
            let v = limit_violation(trajectory, &e);
            return finish(Some(v), 0, 0.0, None, Vec::new());
        }
    };
    let mut motion = Vec::new();
    let mut prev = robot.servo.positions();
    let mut min_clearance: Option<f64> = None;
    loop {
        let Step {
            k,
            t,
            reference_velocity: v,
            q,
            last,
        } = robot.step();
        for (j, spec) in description.joints.iter().enumerate() {
            // The sampled spline's cubic between two 20 ms samples of a profile cruising at the
            // limit bulges above it by up to ~1e-5 of the limit where a sample's velocity is
            // still below it (the chord steeper than the mean of the end velocities): that is
            // interpolation, not a plan over the limit, hence the tolerance.
            if v[j].abs() > spec.max_velocity * (1.0 + VELOCITY_TOLERANCE) + 1e-9 {
                let vio = Violation {
                    kind: ViolationKind::VelocityLimit,
                    time_s: t,
                    joint: Some(spec.name.clone()),
                    link: None,
                    other: None,
                    distance_m: None,
                    value: Some(v[j]),
                    limit: Some(spec.max_velocity),
                    message: format!(
                        "joint `{}` reference velocity {:.4} above its limit {:.4} at t = {t:.3} s",
                        spec.name, v[j], spec.max_velocity
                    ),
                };
                return finish(Some(vio), k, t, min_clearance, motion);
            }
        }
        // The step and the configurations between it and the previous one.
        let span = q
            .iter()
            .zip(&prev)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        let subs = ((span / o.edge_resolution).ceil() as usize).max(1);
        for s in 1..=subs {
            let f = s as f64 / subs as f64;
            let qs: Vec<f64> = prev.iter().zip(&q).map(|(a, b)| a + f * (b - a)).collect();
            let ts = t - robot.dt + f * robot.dt;
            if let Some(vio) = check_configuration(world, &qs, ts, o, &mut min_clearance) {
                return finish(Some(vio), k, t, min_clearance, motion);
            }
        }
        motion.push((t, q.clone()));
        prev = q;
        if last {
            return finish(None, k, t, min_clearance, motion);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use protocol::messages::command::{CommandHeader, TrajectoryPoint};
    use protocol::RobotKind;
    use rand::{Rng, SeedableRng};

    fn traj(kind: RobotKind, points: Vec<(f64, Vec<f64>)>) -> JointTrajectory {
        JointTrajectory {
            header: CommandHeader::now("test"),
            id: "r1".into(),
            joint_names: kind.description().joint_names(),
            points: points
                .into_iter()
                .map(|(t, p)| TrajectoryPoint {
                    time_from_start_s: t,
                    positions: p,
                    velocities: vec![],
                })
                .collect(),
        }
    }

    #[test]
    fn a_free_move_passes_and_settles_at_the_goal() {
        let kind = RobotKind::Jetcobot;
        let d = kind.description();
        let w = CollisionWorld::new(kind, &[]).unwrap();
        let home = d.home();
        let mut goal = home.clone();
        goal[0] += 0.5;
        let r = rehearse(
            &w,
            d,
            &traj(kind, vec![(1.0, goal.clone())]),
            &home,
            &RehearsalOptions::default(),
        );
        assert!(r.report.passed, "{:?}", r.report.violation);
        let (t, q) = r.motion.last().unwrap();
        assert!(*t >= 1.0);
        assert!((q[0] - goal[0]).abs() < 1e-4);
    }

    #[test]
    fn limits_and_collisions_are_the_first_violation_named() {
        let kind = RobotKind::Jetcobot;
        let d = kind.description();
        let w = CollisionWorld::in_default_cell(kind).unwrap();
        let home = d.home();
        // Too fast: half a turn of joint 1 in 0.1 s.
        let mut goal = home.clone();
        goal[0] += 1.5;
        let r = rehearse(
            &w,
            d,
            &traj(kind, vec![(0.1, goal)]),
            &home,
            &RehearsalOptions::default(),
        );
        let v = r.report.violation.unwrap();
        assert_eq!(v.kind, ViolationKind::VelocityLimit);
        assert_eq!(v.joint.as_deref(), Some("joint1"));
        // Out of limits.
        let mut goal = home.clone();
        goal[1] = 9.0;
        let r = rehearse(
            &w,
            d,
            &traj(kind, vec![(3.0, goal)]),
            &home,
            &RehearsalOptions::default(),
        );
        let v = r.report.violation.unwrap();
        assert_eq!(v.kind, ViolationKind::JointLimit);
        assert_eq!(v.joint.as_deref(), Some("joint2"));
        // Straight through the cell: find a joint-space straight line that the planner would
        // refuse, and check that the rehearsal refuses it too, naming a link.
        let mut rng = rand::rngs::StdRng::seed_from_u64(3);
        let mut rng_goal = None;
        for _ in 0..10_000 {
            let g: Vec<f64> = d
                .joints
                .iter()
                .map(|j| rng.random_range(j.lower..j.upper))
                .collect();
            if w.check(&g).is_none() && !crate::rrt::edge_free(&w, &home, &g, 0.02) {
                rng_goal = Some(g);
                break;
            }
        }
        let goal = rng_goal.expect("a blocked straight line");
        let r = rehearse(
            &w,
            d,
            &traj(kind, vec![(8.0, goal)]),
            &home,
            &RehearsalOptions::default(),
        );
        let v = r.report.violation.expect("blocked");
        assert!(
            matches!(v.kind, ViolationKind::Collision | ViolationKind::Proximity),
            "{v:?}"
        );
        assert!(
            v.link.is_some() && v.other.is_some() && v.time_s > 0.0,
            "{v:?}"
        );
    }

    #[test]
    fn simulate_follows_the_model() {
        let kind = RobotKind::Jetcobot;
        let d = kind.description();
        let home = d.home();
        let mut goal = home.clone();
        goal[0] += 1.0;
        let t = traj(kind, vec![(1.0, goal)]);
        let ideal = simulate(d, &t, &home, ServoModel::NOMINAL, 100.0, 2.0).unwrap();
        let slow = ServoModel {
            lag_s: 0.1,
            feedforward: 0.5,
            dead_time_s: 0.02,
        };
        let lagging = simulate(d, &t, &home, slow, 100.0, 2.0).unwrap();
        // At mid-move the slow servo trails the ideal one.
        assert!(lagging[49].1[0] < ideal[49].1[0] - 0.02);
    }
}
