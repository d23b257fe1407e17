//! What twin-core answers: the mirrored state of a robot (`twin/<robot>/state`), the twin's own
//! counters (`twin/@core/<instance>/stats`) and the error document of every `reply_err`.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::codec::Document;
use crate::messages::command::JointTrajectory;
use crate::messages::telemetry::{ControllerMode, MotorState, Pose2D, TrajectoryProgress, Twist};
use crate::robots::{RobotKind, ServoModel};

/// Mirrored joints.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize, schemars::JsonSchema)]
pub struct MirroredJoints {
    /// Joint names, in the robot description's order.
    pub names: Vec<String>,
    /// Last measured positions (rad or m).
    pub position: Vec<f64>,
    /// Last measured velocities (rad/s or m/s).
    pub velocity: Vec<f64>,
    /// Last measured efforts.
    pub effort: Vec<f64>,
}

/// Mirrored gripper.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct MirroredGripper {
    /// Jaw opening, percent.
    pub opening_pct: f64,
    /// Motor current, mA.
    pub current_ma: f64,
    /// In contact with an object.
    pub gripping: bool,
    /// Cable between the jaws, when known.
    pub cable_diameter_mm: Option<f64>,
    /// Commanded opening, percent, when the controller reports it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub commanded_pct: Option<f64>,
}

/// Running statistics of a latency, ms.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize, schemars::JsonSchema)]
pub struct RunningLatency {
    /// Samples.
    pub count: u64,
    /// Mean.
    pub mean_ms: f64,
    /// Smallest.
    pub min_ms: f64,
    /// Largest.
    pub max_ms: f64,
    /// Standard deviation.
    pub std_ms: f64,
    /// The latest.
    pub last_ms: f64,
    /// Sum of squared deviations (Welford's running variance).
    #[serde(default)]
    pub m2: f64,
}

impl RunningLatency {
    /// Adds a sample.
    pub fn add(&mut self, ms: f64) {
        self.count += 1;
        if self.count == 1 {
            self.min_ms = ms;
            self.max_ms = ms;
        }
        self.min_ms = self.min_ms.min(ms);
        self.max_ms = self.max_ms.max(ms);
        self.last_ms = ms;
        let delta = ms - self.mean_ms;
        self.mean_ms += delta / self.count as f64;
        self.m2 += delta * (ms - self.mean_ms);
        self.std_ms = if self.count > 1 {
            (self.m2 / (self.count - 1) as f64).sqrt()
        } else {
            0.0
        };
    }
}

/// Mirrored controller status.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct MirroredStatus {
    /// Operating mode.
    pub mode: ControllerMode,
    /// E-stop engaged.
    pub estop: bool,
    /// Why the e-stop was engaged.
    pub estop_reason: Option<String>,
    /// Controller tick of the last status.
    pub tick: u64,
    /// The controller's control rate, Hz.
    #[serde(default)]
    pub control_rate_hz: f64,
    /// Current or last trajectory.
    pub trajectory: Option<TrajectoryProgress>,
    /// Active faults.
    pub faults: Vec<String>,
}

/// Per-robot reception counters of the mirror.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize, schemars::JsonSchema)]
pub struct StreamCounters {
    /// Documents accepted.
    pub received: u64,
    /// Documents missing, counted from gaps in `seq`.
    pub lost: u64,
    /// Documents rejected (malformed, wrong version, wrong robot, ...).
    pub rejected: u64,
    /// The `seq` of the oldest and of the newest joints document this twin instance received
    /// for the robot (with the sharded twin: since the robot came to this instance; the
    /// oldest includes the history recovered from the agents' caches at a hand-over).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub joints_seq: Option<SeqRange>,
}

/// A range of sequence numbers, both ends included.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct SeqRange {
    /// The first.
    pub first: u64,
    /// The newest.
    pub last: u64,
}

/// The twin's localisation of a mobile robot (`TwinState::localisation`).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize, schemars::JsonSchema)]
pub struct Localisation {
    /// Localisation fixes fused so far.
    pub fixes: u64,
    /// Standard deviation of the estimate's position (larger axis), m.
    pub sigma_xy_m: f64,
    /// Standard deviation of the estimate's heading, rad.
    pub sigma_heading_rad: f64,
    /// Distance between the last fix and the estimate before it, m.
    pub last_innovation_m: f64,
}

/// The twin's mirror of one robot, the answer of `twin/<robot>/state`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct TwinState {
    /// Robot id.
    pub robot: String,
    /// Robot kind.
    pub kind: RobotKind,
    /// True while the robot's liveliness token `fleet/<robot>/alive` is present.
    pub online: bool,
    /// Emission stamp of the newest telemetry mirrored, ns since the Unix epoch.
    pub last_stamp_ns: u64,
    /// Time the newest telemetry was mirrored, ns since the Unix epoch (twin's clock).
    pub last_update_ns: u64,
    /// Joints.
    pub joints: MirroredJoints,
    /// Gripper, for robots with one.
    pub gripper: Option<MirroredGripper>,
    /// Base pose, for mobile robots: the robot's reference pose (`DriveState::pose`; on the
    /// emulator its ground truth), for evaluating the twin's estimate `twin_pose`.
    pub pose: Option<Pose2D>,
    /// Base twist, for mobile robots.
    pub twist: Option<Twist>,
    /// Mobile robots: the twin's own pose estimate of the robot, seed 001 eq. 6 (no slip)
    /// integrated from the mirrored wheel speeds and re-anchored by the robot's localisation
    /// fixes (`kinematics::localisation`), started at the first fix (or the first reported
    /// pose of a robot that sends none). Its distance to `pose` is the twin's synchronisation
    /// error; the twin's services steer on it.
    #[serde(default)]
    pub twin_pose: Option<Pose2D>,
    /// Mobile robots: how sure the twin is of `twin_pose`, and the fixes it took.
    #[serde(default)]
    pub localisation: Option<Localisation>,
    /// Mobile robots: latency from a twist command's emission to the mirror holding the first
    /// drive telemetry that reports it in effect.
    #[serde(default)]
    pub command_latency: Option<RunningLatency>,
    /// Drive motors, for mobile robots.
    pub motors: Option<Vec<MotorState>>,
    /// Controller status.
    pub status: Option<MirroredStatus>,
    /// Emission-to-mirror latency of the newest telemetry, ms.
    pub latency_ms: f64,
    /// Reception counters over all streams.
    pub counters: StreamCounters,
    /// The mirrored telemetry is a replay of a recording (`twinctl replay`), not a live
    /// robot: the twin sends it no command.
    #[serde(default)]
    pub replayed: bool,
    /// The rail's position, velocity and acceleration, for robots with a rail.
    #[serde(default)]
    pub rail: Option<crate::messages::wiring::RailMotion>,
    /// The robot's running (or last) wiring task.
    #[serde(default)]
    pub task: Option<crate::messages::wiring::TaskProgress>,
}

impl Document for TwinState {
    const SCHEMA: &'static str = "twinmesh.twin_state";
    const VERSION: u32 = 1;
}

/// Latency percentiles, ms.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize, schemars::JsonSchema)]
pub struct LatencySummary {
    /// Samples.
    pub count: u64,
    /// Median, ms.
    pub p50_ms: f64,
    /// 99th percentile, ms.
    pub p99_ms: f64,
    /// Maximum, ms.
    pub max_ms: f64,
}

impl Document for LatencySummary {
    const SCHEMA: &'static str = "twinmesh.latency_summary";
    const VERSION: u32 = 1;
}

/// Counters of one twin-core instance, the answer of `twin/@core/<instance>/stats`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct TwinStats {
    /// Instance id.
    pub instance: String,
    /// Robots mirrored.
    pub robots: u64,
    /// Robots online.
    pub online: u64,
    /// Telemetry documents accepted, all robots.
    pub received: u64,
    /// Documents missing, counted from `seq` gaps, all robots.
    pub lost: u64,
    /// Rejections by reason (`not_json`, `unsupported_version`, `bad_key`, ...).
    pub rejected: BTreeMap<String, u64>,
    /// Queries answered.
    pub queries: u64,
    /// Queries answered with an error.
    pub query_errors: u64,
    /// Emission-to-mirror latency since start (or since the last reset).
    pub latency: LatencySummary,
    /// The sharded twin (`--shard`): members and what this instance left to them. Absent
    /// for an instance that owns the whole fleet.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shard: Option<ShardStats>,
    /// The consumers of the twin's one telemetry intake (interlocks, analytics, HMI,
    /// recorder, taps): samples handed over and samples lost because a consumer's queue was
    /// full (since start, or the last reset).
    #[serde(default)]
    pub intake: Vec<ConsumerStats>,
    /// New telemetry keys the intake could not queue for declaration (they stay undeclared:
    /// their samples are routed at O(fleet) cost).
    #[serde(default)]
    pub keys_undeclared: u64,
    /// The learned per-robot state kept in the Zenoh storage (`twin/@learned/**`), since
    /// start.
    #[serde(default)]
    pub learned: LearnedCounts,
}

/// Counters of the learned per-robot state (`twin/@learned/<robot>/<what>`).
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct LearnedCounts {
    /// Documents put for the storage (servo models, task progresses).
    pub kept: u64,
    /// Puts that failed.
    pub keep_failed: u64,
    /// Robots whose learned state was asked for on taking them on.
    pub asked: u64,
    /// Servo models taken back.
    pub models_restored: u64,
    /// Wiring task progresses taken back.
    pub tasks_restored: u64,
    /// Stored documents refused (undecodable, or a model out of range).
    pub refused: u64,
}

/// One consumer of the twin's telemetry intake.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct ConsumerStats {
    /// `taps`, `interlocks`, `analytics`, `hmi`, `recorder`.
    pub name: String,
    /// Samples handed over.
    pub delivered: u64,
    /// Samples it wanted but could not take (its queue was full).
    pub dropped: u64,
}

/// A sharded twin-core instance's view of the shard.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct ShardStats {
    /// The members this instance sees (itself included), sorted.
    pub members: Vec<String>,
    /// Telemetry samples of robots another member owns that reached this instance and were
    /// dropped by key (since the last reset): each instance subscribes to its own robots
    /// only, so this is zero outside the moment of a hand-over.
    pub dropped_not_owned: u64,
    /// How often the member set changed since start.
    pub member_changes: u64,
    /// Robots this instance holds telemetry subscribers for (`fleet/<robot>/telemetry/<stream>`).
    #[serde(default)]
    pub subscribed_robots: u64,
}

impl Document for TwinStats {
    const SCHEMA: &'static str = "twinmesh.twin_stats";
    const VERSION: u32 = 1;
}

/// The payload of every error reply (`reply_err`) of a Twinmesh service.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct ErrorReply {
    /// Stable code, e.g. `unknown_robot`, `bad_parameters` (a string on the wire).
    pub code: crate::codes::ErrorCode,
    /// What was wrong, with the value, and what to do.
    pub message: String,
}

impl Document for ErrorReply {
    const SCHEMA: &'static str = "twinmesh.error";
    const VERSION: u32 = 1;
}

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

/// `twin/@learned/<robot>/servo-model`: the servo model the owner of a robot estimated from
/// its last execution, put for the Zenoh storage to keep; the robot's next owner (a take-over,
/// a restart) reads it back and rehearses with it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct LearnedServoModel {
    /// Robot id.
    pub robot: String,
    /// The estimated model.
    pub model: ServoModel,
    /// The execution it was estimated from.
    pub trajectory_id: String,
    /// When it was estimated, ns since the Unix epoch.
    pub estimated_ns: u64,
    /// The twin-core instance that estimated it.
    pub instance: String,
}

impl Document for LearnedServoModel {
    const SCHEMA: &'static str = "twinmesh.learned_servo_model";
    const VERSION: u32 = 1;
}
