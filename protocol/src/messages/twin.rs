//! What twin-core answers: the mirrored state of a robot (`twin/<robot>/state`), the twin's own
//! counters (`twin/@core/<instance>/stats`), the error document of every `reply_err` and the
//! learned state it stores. The motion services' documents (fk, ik, plan, rehearse, execute,
//! drive) are in [`super::motion`], re-exported here.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::codec::Document;
use crate::messages::telemetry::{ControllerMode, MotorState, Pose2D, TrajectoryProgress, Twist};
use crate::robots::{RobotKind, ServoModel};

pub use super::motion::*;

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
    /// Times a stream's `seq` jumped outside the plausible window (far ahead of what the
    /// elapsed time allows, or back: an agent restart): the sequence restarted there, and
    /// the jump was not counted as lost.
    #[serde(default)]
    pub seq_resets: u64,
    /// Readings refused as impossible for the robot's model (outside the joint limits plus
    /// the margin, non-finite, faster than the robot can move).
    #[serde(default)]
    pub implausible: u64,
}

/// A robot whose own readings stayed impossible (`TwinState::sensor_fault`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct SensorFault {
    /// Since when, ns since the Unix epoch (twin's clock).
    pub since_ns: u64,
    /// The stream whose readings are impossible (`joints`, `gripper`, `drive`).
    pub stream: String,
    /// What was impossible in the last refused reading.
    pub reason: String,
    /// Consecutive readings refused.
    pub refused: u64,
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
    /// The robot's own readings are impossible for its model: they are refused (the state
    /// above is the last plausible one) until a plausible reading comes.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sensor_fault: Option<SensorFault>,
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
    /// The ROS 2 side (`--ros2`: `ros2`; `--record-profile ros2`: `rosbag2`), since start:
    /// empty without one.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub ros2: Vec<Ros2Stats>,
    /// The learned per-robot state kept in the Zenoh storage (`twin/@learned/**`), since
    /// start.
    #[serde(default)]
    pub learned: LearnedCounts,
    /// Which robots the mirror takes, and what it refused or evicted.
    #[serde(default)]
    pub admission: AdmissionStats,
}

/// The mirror's admission of robots and readings (`TwinStats::admission`).
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct AdmissionStats {
    /// The most robots this instance mirrors (`--max-robots`); telemetry of a further robot
    /// is refused (`robot_limit`).
    pub max_robots: u64,
    /// Robots gone (no liveliness token) longer than `evict_after_s` are forgotten by the
    /// mirror and every view; 0: never.
    pub evict_after_s: u64,
    /// Robots evicted since start.
    pub evicted: u64,
    /// `seq` restarts (jumps outside the plausible window), all robots.
    pub seq_resets: u64,
    /// Readings whose stamp was older than the clock-skew window when they arrived live:
    /// mirrored, but kept out of the latency figures.
    pub stale_stamps: u64,
    /// Robots whose readings are impossible now (`TwinState::sensor_fault`).
    pub sensor_faults: u64,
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

/// The counters of the ROS 2 gateway or of a rosbag2 recording.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct Ros2Stats {
    /// `ros2` (the gateway) or `rosbag2` (the recording).
    pub name: String,
    /// Messages published to ROS 2 (written to the bag).
    pub published: u64,
    /// Publications DDS refused (a full send buffer), or bag writes that failed.
    pub publish_failed: u64,
    /// Updates lost because its queue was full.
    pub dropped: u64,
    /// ROS 2 messages that could not be decoded.
    pub malformed: u64,
    /// ROS 2 commands refused (bad values, offline, a failed rehearsal, ...).
    pub refused: u64,
    /// Commands passed to the twin or the robots.
    pub commands: u64,
    /// Robots not shown because their namespace was taken by another id.
    pub name_collisions: u64,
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
