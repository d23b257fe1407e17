//! The planning pipeline of an arm: goal (joints, or a flange pose through the IK), `RRTConnect`,
//! shortcutting, smoothing and timing, and the protocol's timed trajectory.

use std::time::Instant;

use kinematics::ik::{self, IkError};
use nalgebra::Isometry3;
use protocol::messages::command::{CommandHeader, JointTrajectory};
use protocol::messages::twin::PlanStats;
use protocol::RobotKind;

use crate::checker::Checker;
use crate::collision::Collision;
use crate::jerk::{time_parameterize_jerk, JerkError, Limits};
use crate::post::{first_collision, shortcut};
use crate::rrt::{rrt_connect, PlanError, RrtOptions};

/// A goal.
#[derive(Debug, Clone, PartialEq)]
pub enum Goal {
    /// A joint configuration.
    Joints(Vec<f64>),
    /// A flange pose in the world frame; the IK candidate nearest to the start that is not in
    /// collision is planned to.
    Pose(Isometry3<f64>),
}

/// Why a plan failed, with a machine-readable code.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PipelineError {
    /// The planner failed.
    #[error(transparent)]
    Plan(#[from] PlanError),
    /// The pose goal has no IK solution.
    #[error("goal pose has no joint solution: {0}")]
    Unreachable(#[from] IkError),
    /// Every IK solution of the pose goal is in collision.
    #[error("all {0} joint solutions of the goal pose are in collision")]
    GoalPoseInCollision(usize),
    /// The robot has no arm.
    #[error("a {0} has no arm to plan for")]
    NotAnArm(RobotKind),
    /// The path could not be timed within the limits.
    #[error("timing: {0}")]
    Timing(#[from] JerkError),
    /// The exact re-check found the timed trajectory in collision (a fault of the fast
    /// collision path: never answered).
    #[error(
        "the planned trajectory failed the exact collision re-check at segment {segment}: {} with {}",
        .collision.link,
        .collision.other
    )]
    RecheckFailed {
        /// Segment of the timed trajectory.
        segment: usize,
        /// What it collides with.
        collision: Collision,
    },
}

impl PipelineError {
    /// A stable code for error replies.
    #[must_use]
    pub fn code(&self) -> protocol::ErrorCode {
        use protocol::ErrorCode;
        match self {
            PipelineError::Plan(PlanError::StartInCollision(_)) => ErrorCode::StartInCollision,
            PipelineError::Plan(PlanError::GoalInCollision(_))
            | PipelineError::GoalPoseInCollision(_) => ErrorCode::GoalInCollision,
            PipelineError::Plan(PlanError::Timeout { .. }) => ErrorCode::Timeout,
            PipelineError::Plan(PlanError::OutOfLimits { .. } | PlanError::Dimension { .. }) => {
                ErrorCode::BadRequest
            }
            PipelineError::Unreachable(_) => ErrorCode::Unreachable,
            PipelineError::NotAnArm(_) => ErrorCode::NoArm,
            PipelineError::RecheckFailed { .. } | PipelineError::Timing(_) => ErrorCode::Internal,
        }
    }
}

/// A planned, timed trajectory and its statistics.
#[derive(Debug, Clone, PartialEq)]
pub struct Planned {
    /// The trajectory command (id and header filled by the caller).
    pub trajectory: JointTrajectory,
    /// Planning and post-processing times, waypoints, path length, duration.
    pub stats: PlanStats,
    /// The goal configuration planned to.
    pub goal: Vec<f64>,
}

fn goal_joints<C: Checker + ?Sized>(
    world: &C,
    kind: RobotKind,
    start: &[f64],
    goal: &Goal,
) -> Result<Vec<f64>, PipelineError> {
    match goal {
        Goal::Joints(q) => Ok(q.clone()),
        Goal::Pose(pose) => {
            let sol = match ik::solve(kind, pose, Some(start)) {
                Err(IkError::NotAnArm(kind)) => return Err(PipelineError::NotAnArm(kind)),
                r => r?,
            };
            let dist = |q: &[f64]| {
                q.iter()
                    .zip(start)
                    .map(|(a, b)| (a - b) * (a - b))
                    .sum::<f64>()
            };
            let mut free: Vec<&Vec<f64>> = sol
                .candidates
                .iter()
                .filter(|q| !world.collides(q))
                .collect();
            free.sort_by(|a, b| dist(a).total_cmp(&dist(b)));
            free.first()
                .map(|q| (*q).clone())
                .ok_or(PipelineError::GoalPoseInCollision(sol.candidates.len()))
        }
    }
}

/// The joint-space length of a path (sum of its segments' Euclidean lengths).
#[must_use]
pub fn path_length(path: &[Vec<f64>]) -> f64 {
    path.windows(2)
        .map(|w| {
            w[0].iter()
                .zip(&w[1])
                .map(|(a, b)| (a - b) * (a - b))
                .sum::<f64>()
                .sqrt()
        })
        .sum()
}

/// The final check samples the timed trajectory this many times finer than the edges.
pub const RECHECK_FINER: f64 = 4.0;

/// Plans from `start` to `goal` for `kind` on the collision model `world` (the exact world
/// or its sphere lanes); the timed trajectory is re-checked on the exact world before it is
/// returned.
///
/// # Example
///
/// The jetcobot in its default cell, from home to a turn of its base joint:
///
/// ```
/// use planning::collision::CollisionWorld;
/// use planning::plan::{plan, Goal};
/// use planning::rrt::RrtOptions;
/// use protocol::RobotKind;
///
/// let kind = RobotKind::Jetcobot;
/// let world = CollisionWorld::new(kind, &planning::scene::default_placed(kind)?)?;
/// let start = kind.description().home();
/// let mut goal = start.clone();
/// goal[0] += 0.5;
/// let planned = plan(&world, kind, &start, &Goal::Joints(goal.clone()), &RrtOptions::default())?;
/// let points = &planned.trajectory.points;
/// let end = &points[points.len() - 1];
/// assert!(end.positions.iter().zip(&goal).all(|(a, b)| (a - b).abs() < 1e-9));
/// assert!(planned.stats.duration_s > 0.0);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn plan<C: Checker + ?Sized>(
    world: &C,
    kind: RobotKind,
    start: &[f64],
    goal: &Goal,
    o: &RrtOptions,
) -> Result<Planned, PipelineError> {
    let d = kind.description();
    if d.is_mobile() {
        return Err(PipelineError::NotAnArm(kind));
    }
    let limits = d.limits();
    let goal_q = goal_joints(world, kind, start, goal)?;
    let (mut planning_time_ms, mut post_time_ms, mut check_time_ms) = (0.0, 0.0, 0.0);
    // A path checked every `edge_resolution` can still graze an obstacle between two
    // samples: the timed trajectory is checked on parry at that resolution and on the
    // collision model four times finer; if it fails, the whole pipeline runs again at the
    // finer resolution once.
    let mut attempt = o.clone();
    let (raw, short, timed) = loop {
        let t0 = Instant::now();
        let raw = rrt_connect(world, &limits, start, &goal_q, &attempt)?;
        planning_time_ms += t0.elapsed().as_secs_f64() * 1e3;
        let t1 = Instant::now();
        let short = shortcut(
            world,
            &raw.waypoints,
            attempt.edge_resolution,
            50,
            attempt.seed,
        );
        let timed = time_parameterize_jerk(world, &short, &Limits::of(d), attempt.edge_resolution)?;
        post_time_ms += t1.elapsed().as_secs_f64() * 1e3;
        let t2 = Instant::now();
        let hit = first_collision(world.exact(), &timed, attempt.edge_resolution)
            .or_else(|| first_collision(world, &timed, attempt.edge_resolution / RECHECK_FINER));
        check_time_ms += t2.elapsed().as_secs_f64() * 1e3;
        match hit {
            None => break (raw, short, timed),
            Some((segment, collision)) if attempt.edge_resolution < o.edge_resolution => {
                return Err(PipelineError::RecheckFailed { segment, collision });
            }
            Some(_) => attempt.edge_resolution = o.edge_resolution / RECHECK_FINER,
        }
    };
    let path_length = path_length(&short);
    let duration_s = timed.last().map_or(0.0, |p| p.time_s);
    let points = crate::post::trajectory_points(&timed);
    Ok(Planned {
        trajectory: JointTrajectory {
            header: CommandHeader::now("twin-core"),
            id: String::new(),
            joint_names: d.joint_names(),
            points,
        },
        stats: PlanStats {
            planning_time_ms,
            post_time_ms,
            check_time_ms,
            waypoints_raw: raw.waypoints.len(),
            waypoints: short.len(),
            path_length,
            duration_s,
        },
        goal: goal_q,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::collision::CollisionWorld;
    use kinematics::Chain;

    #[test]
    fn plans_to_joint_and_pose_goals() {
        let kind = RobotKind::Jetcobot;
        let world = CollisionWorld::in_default_cell(kind).unwrap();
        let start = vec![0.0, -0.3, 0.6, -0.3, 0.0, 0.0];
        let goal = vec![1.2, -0.5, 0.9, -0.4, 0.3, 0.5];
        let p = plan(
            &world,
            kind,
            &start,
            &Goal::Joints(goal.clone()),
            &RrtOptions::default(),
        )
        .unwrap();
        assert_eq!(p.trajectory.points.last().unwrap().positions, goal);
        assert!(p.stats.duration_s > 0.0 && p.stats.waypoints >= 2);
        let mut t = p.trajectory.clone();
        t.id = "t1".into();
        protocol::Document::validate(&t).unwrap();
        let pose = Chain::of(kind).unwrap().fk(&goal).unwrap();
        let p = plan(
            &world,
            kind,
            &start,
            &Goal::Pose(pose),
            &RrtOptions::default(),
        )
        .unwrap();
        let end = Chain::of(kind).unwrap().fk(&p.goal).unwrap();
        assert!((end.translation.vector - pose.translation.vector).norm() < 1e-9);
        let far = Isometry3::translation(2.0, 0.0, 0.2);
        let err = plan(
            &world,
            kind,
            &start,
            &Goal::Pose(far),
            &RrtOptions::default(),
        )
        .unwrap_err();
        assert_eq!(err.code(), protocol::ErrorCode::Unreachable);
    }
}
