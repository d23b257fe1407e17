//! The documents of the twin's motion services: `twin/<robot>/fk`, `ik`, `plan`, `rehearse`,
//! `execute` and `drive` (requests and replies).

use serde::{Deserialize, Serialize};

use crate::codec::Document;
use crate::messages::command::JointTrajectory;
use crate::robots::{RobotKind, ServoModel};

/// A pose in the world frame: position in metres and a rotation matrix (rows).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct PoseDoc {
    /// Position, m.
    pub position_m: [f64; 3],
    /// Rotation matrix, row by row.
    pub rotation: [[f64; 3]; 3],
}

/// Request of `twin/<robot>/fk` (the query payload).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct FkRequest {
    /// Joint values in the robot's joint order (for wiring7 the rail in metres first); `None`
    /// for the mirrored configuration.
    pub joints: Option<Vec<f64>>,
}

impl Document for FkRequest {
    const SCHEMA: &'static str = "twinmesh.fk_request";
    const VERSION: u32 = 1;
}

/// Answer of `twin/<robot>/fk`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct FkReply {
    /// Robot id.
    pub robot: String,
    /// Robot kind.
    pub kind: RobotKind,
    /// The joint values used.
    pub joints: Vec<f64>,
    /// The flange (last D-H frame) in the world frame.
    pub flange: PoseDoc,
    /// Every frame: the arm's base, then one per link (the last is the flange).
    pub frames: Vec<PoseDoc>,
}

impl Document for FkReply {
    const SCHEMA: &'static str = "twinmesh.fk_reply";
    const VERSION: u32 = 1;
}

/// Request of `twin/<robot>/ik` (the query payload): a flange pose in the world frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct IkRequest {
    /// Target flange pose.
    pub pose: PoseDoc,
    /// The previous configuration, for the continuity choice; `None` chooses by conditioning.
    pub near: Option<Vec<f64>>,
}

impl Document for IkRequest {
    const SCHEMA: &'static str = "twinmesh.ik_request";
    const VERSION: u32 = 1;

    fn validate(&self) -> Result<(), String> {
        crate::codec::check_finite("pose.position_m", &self.pose.position_m)?;
        for row in &self.pose.rotation {
            crate::codec::check_finite("pose.rotation", row)?;
        }
        Ok(())
    }
}

/// Answer of `twin/<robot>/ik`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct IkReply {
    /// Robot id.
    pub robot: String,
    /// Robot kind.
    pub kind: RobotKind,
    /// The chosen configuration.
    pub joints: Vec<f64>,
    /// Every solution within the joint limits.
    pub candidates: Vec<Vec<f64>>,
}

impl Document for IkReply {
    const SCHEMA: &'static str = "twinmesh.ik_reply";
    const VERSION: u32 = 1;
}

/// The goal of a plan request: joints or a flange pose (exactly one).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct PlanGoal {
    /// A joint configuration.
    #[serde(default)]
    pub joints: Option<Vec<f64>>,
    /// A flange pose in the world frame.
    #[serde(default)]
    pub pose: Option<PoseDoc>,
}

/// Options of a plan request.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize, schemars::JsonSchema)]
pub struct PlanOptionsDoc {
    /// RNG seed (default 1): the same request with the same seed gives the same plan.
    #[serde(default)]
    pub seed: Option<u64>,
    /// Planning time budget, ms (default 2000).
    #[serde(default)]
    pub time_budget_ms: Option<f64>,
}

/// Request of `twin/<robot>/plan`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct PlanRequest {
    /// Goal.
    pub goal: PlanGoal,
    /// Start configuration; default: the mirrored joints.
    #[serde(default)]
    pub start: Option<Vec<f64>>,
    /// Options.
    #[serde(default)]
    pub options: PlanOptionsDoc,
}

impl Document for PlanRequest {
    const SCHEMA: &'static str = "twinmesh.plan_request";
    const VERSION: u32 = 1;

    fn validate(&self) -> Result<(), String> {
        match (&self.goal.joints, &self.goal.pose) {
            (Some(_), None) | (None, Some(_)) => Ok(()),
            _ => Err("goal needs exactly one of `joints` and `pose`".into()),
        }
    }
}

/// Statistics of a plan.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct PlanStats {
    /// Time to find a path, ms.
    pub planning_time_ms: f64,
    /// Time of shortcutting, smoothing and timing, ms.
    pub post_time_ms: f64,
    /// Time of the exact (parry) re-check of the timed trajectory before the answer, ms
    /// (0 from a twin older than the check).
    #[serde(default)]
    pub check_time_ms: f64,
    /// Waypoints of the raw path.
    pub waypoints_raw: usize,
    /// Waypoints after post-processing.
    pub waypoints: usize,
    /// Joint-space path length.
    pub path_length: f64,
    /// Duration of the timed trajectory, s.
    pub duration_s: f64,
}

/// Answer of `twin/<robot>/plan`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct PlanReply {
    /// Robot id.
    pub robot: String,
    /// Robot kind.
    pub kind: RobotKind,
    /// The timed trajectory (with a fresh id), ready to be dispatched.
    pub trajectory: JointTrajectory,
    /// Statistics.
    pub stats: PlanStats,
}

impl Document for PlanReply {
    const SCHEMA: &'static str = "twinmesh.plan_reply";
    const VERSION: u32 = 1;
}

/// What a rehearsal found first.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum ViolationKind {
    /// A position outside a joint's limits.
    JointLimit,
    /// A reference velocity above a joint's limit.
    VelocityLimit,
    /// Two links, or a link and a scene object, in contact.
    Collision,
    /// A link closer to a scene object than the collision radius.
    Proximity,
}

/// The first violation of a rehearsal.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct Violation {
    /// What.
    pub kind: ViolationKind,
    /// When, s after the trajectory starts.
    pub time_s: f64,
    /// The joint (limits).
    #[serde(default)]
    pub joint: Option<String>,
    /// The robot link (collision, proximity).
    #[serde(default)]
    pub link: Option<String>,
    /// The other link or scene object.
    #[serde(default)]
    pub other: Option<String>,
    /// Distance to the scene object, m (proximity; 0 for a collision).
    #[serde(default)]
    pub distance_m: Option<f64>,
    /// The offending value (position or velocity, SI).
    #[serde(default)]
    pub value: Option<f64>,
    /// The limit it broke.
    #[serde(default)]
    pub limit: Option<f64>,
    /// Human-readable text.
    pub message: String,
}

/// The result of stepping a trajectory on the virtual robot (simulation mode).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct Rehearsal {
    /// True when no violation was found.
    pub passed: bool,
    /// The first violation.
    pub violation: Option<Violation>,
    /// Control steps simulated.
    pub steps: u64,
    /// The control rate stepped at, Hz.
    pub control_rate_hz: f64,
    /// Simulated time until the virtual robot settled at the goal, s.
    pub simulated_s: f64,
    /// Smallest distance of any moving link to a scene object, m (within the reporting
    /// range; `None` when nothing came that close).
    pub min_clearance_m: Option<f64>,
    /// The servo model the virtual robot ran with.
    pub model: ServoModel,
    /// Wall time of the rehearsal, ms.
    pub rehearsal_time_ms: f64,
}

/// Request of `twin/<robot>/rehearse` and, with `force`, of `twin/<robot>/execute`: either a
/// goal (planned first) or a ready trajectory.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct RehearseRequest {
    /// Goal to plan to.
    #[serde(default)]
    pub goal: Option<PlanGoal>,
    /// A trajectory to rehearse as it is.
    #[serde(default)]
    pub trajectory: Option<JointTrajectory>,
    /// Planning options.
    #[serde(default)]
    pub options: PlanOptionsDoc,
}

fn one_of_goal_and_trajectory(
    goal: Option<&PlanGoal>,
    trajectory: Option<&JointTrajectory>,
) -> Result<(), String> {
    match (goal, trajectory) {
        (Some(g), None) => match (&g.joints, &g.pose) {
            (Some(_), None) | (None, Some(_)) => Ok(()),
            _ => Err("goal needs exactly one of `joints` and `pose`".into()),
        },
        (None, Some(t)) => t.validate(),
        _ => Err("give exactly one of `goal` and `trajectory`".into()),
    }
}

impl Document for RehearseRequest {
    const SCHEMA: &'static str = "twinmesh.rehearse_request";
    const VERSION: u32 = 1;

    fn validate(&self) -> Result<(), String> {
        one_of_goal_and_trajectory(self.goal.as_ref(), self.trajectory.as_ref())
    }
}

/// Answer of `twin/<robot>/rehearse`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct RehearseReply {
    /// Robot id.
    pub robot: String,
    /// Robot kind.
    pub kind: RobotKind,
    /// The trajectory rehearsed.
    pub trajectory: JointTrajectory,
    /// Its plan statistics, when the twin planned it.
    pub plan: Option<PlanStats>,
    /// The rehearsal.
    pub rehearsal: Rehearsal,
}

impl Document for RehearseReply {
    const SCHEMA: &'static str = "twinmesh.rehearse_reply";
    const VERSION: u32 = 1;
}

/// Request of `twin/<robot>/execute`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct ExecuteRequest {
    /// Goal to plan to.
    #[serde(default)]
    pub goal: Option<PlanGoal>,
    /// A trajectory to execute as it is (its id makes the dispatch idempotent).
    #[serde(default)]
    pub trajectory: Option<JointTrajectory>,
    /// Dispatch even when the rehearsal fails.
    #[serde(default)]
    pub force: bool,
    /// Planning options.
    #[serde(default)]
    pub options: PlanOptionsDoc,
}

impl Document for ExecuteRequest {
    const SCHEMA: &'static str = "twinmesh.execute_request";
    const VERSION: u32 = 1;

    fn validate(&self) -> Result<(), String> {
        one_of_goal_and_trajectory(self.goal.as_ref(), self.trajectory.as_ref())
    }
}

/// Seed 002 eq. 3 adapted to the Twinmesh pipeline: where the time of one execution goes, ms.
/// Edge times come from the Zenoh timestamps of the edge's own publications.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct LatencyBreakdown {
    /// Planning and post-processing (0 for a given trajectory).
    pub planning_ms: f64,
    /// Rehearsal on the virtual robot.
    pub rehearsal_ms: f64,
    /// Dispatch by the twin to acceptance by the edge controller.
    pub twin_to_edge_ms: f64,
    /// Acceptance to completion on the edge.
    pub edge_execution_ms: f64,
    /// Completion on the edge to the twin seeing it.
    pub edge_to_twin_ms: f64,
    /// From the request to the twin seeing completion.
    pub total_ms: f64,
}

/// How the measured motion compares with the rehearsed one.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct Deviation {
    /// RMS over joints and samples of measured minus rehearsed position, rad (m for the rail).
    pub rms: f64,
    /// Largest absolute difference.
    pub max: f64,
    /// Measured samples compared.
    pub samples: usize,
}

/// Request of `twin/<robot>/drive`: drive a mobile robot to a point of its floor, on a path
/// the twin plans around the floor's obstacles and tracks (pure pursuit on the mirrored pose,
/// twist commands at 20 Hz): seed 001's "virtual controls real".
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct DriveRequest {
    /// The goal on the floor, m.
    pub goal_m: [f64; 2],
    /// Cruise speed, m/s (default 0.5).
    #[serde(default)]
    pub speed_m_s: Option<f64>,
    /// Give up after this long, s (default 120).
    #[serde(default)]
    pub timeout_s: Option<f64>,
}

impl Document for DriveRequest {
    const SCHEMA: &'static str = "twinmesh.drive_request";
    const VERSION: u32 = 1;

    fn validate(&self) -> Result<(), String> {
        if !self.goal_m.iter().all(|v| v.is_finite()) {
            return Err("goal_m must be finite".into());
        }
        if let Some(v) = self.speed_m_s {
            if !(v.is_finite() && v > 0.0) {
                return Err(format!("speed_m_s {v} must be positive"));
            }
        }
        if let Some(t) = self.timeout_s {
            if !(t.is_finite() && t > 0.0 && t <= 3600.0) {
                return Err(format!("timeout_s {t} must be in (0, 3600]"));
            }
        }
        Ok(())
    }
}

/// Answer of `twin/<robot>/drive`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct DriveReply {
    /// Robot id.
    pub robot: String,
    /// The robot reached the goal within the timeout.
    pub completed: bool,
    /// The planned path's waypoints, m.
    pub path_m: Vec<[f64; 2]>,
    /// Time from the first command to the end, s.
    pub duration_s: f64,
    /// Distance of the robot's last reference pose (`TwinState::pose`) to the goal, m.
    pub final_distance_m: f64,
    /// Mean distance of the robot's reference pose to the planned path, m.
    pub mean_lateral_deviation_m: f64,
    /// Largest distance of the robot's reference pose to the planned path, m.
    pub max_lateral_deviation_m: f64,
    /// Smallest distance of the robot's centre to an obstacle, m.
    pub min_clearance_m: f64,
    /// The robot's body radius, m.
    pub robot_radius_m: f64,
    /// Distance travelled over the duration, m/s.
    pub mean_speed_m_s: f64,
    /// Largest distance between the twin's estimate it steered on (`TwinState::twin_pose`)
    /// and the robot's reference pose, m.
    #[serde(default)]
    pub max_localisation_error_m: f64,
}

impl Document for DriveReply {
    const SCHEMA: &'static str = "twinmesh.drive_reply";
    const VERSION: u32 = 1;
}

/// Answer of `twin/<robot>/execute`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct ExecuteReply {
    /// Robot id.
    pub robot: String,
    /// Robot kind.
    pub kind: RobotKind,
    /// The id dispatched.
    pub trajectory_id: String,
    /// Plan statistics, when the twin planned.
    pub plan: Option<PlanStats>,
    /// The rehearsal before dispatch.
    pub rehearsal: Rehearsal,
    /// True when dispatched although the rehearsal failed.
    pub forced: bool,
    /// True when the controller reported completion.
    pub completed: bool,
    /// Why not, when not (`trajectory.aborted` or `estop.engaged` text).
    pub aborted: Option<String>,
    /// Largest |goal - measured| over joints at the end, rad (m for the rail).
    pub final_error_rad: f64,
    /// Seed 002 eq. 4 over the revolute joints: max over joints and time of
    /// `|q_twin(t - dt) - q_robot(t)|`, deg, with
    /// `dt` the measured twin-to-edge latency (the virtual robot's start aligned with the
    /// physical start).
    pub sync_error_deg: f64,
    /// The same without latency compensation (the virtual robot started at dispatch).
    pub sync_error_uncompensated_deg: f64,
    /// Eq. 4 over the prismatic joints (the wiring robot's rail), m; `None` without one.
    #[serde(default)]
    pub sync_error_prismatic_m: Option<f64>,
    /// Rehearsed vs measured, with the model the rehearsal used.
    pub deviation: Deviation,
    /// The servo model re-estimated from this execution (used by the next rehearsal).
    pub model_after: ServoModel,
    /// Rehearsed vs measured again, with `model_after` (the improvement).
    pub deviation_after: Deviation,
    /// Where the time went.
    pub latency_ms: LatencyBreakdown,
}

impl Document for ExecuteReply {
    const SCHEMA: &'static str = "twinmesh.execute_reply";
    const VERSION: u32 = 1;
}
