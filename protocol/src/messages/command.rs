//! Commands, sent to a robot on `fleet/<robot>/cmd/<command>`.
//!
//! Commands are published at a higher Zenoh priority than telemetry (e-stop at the highest)
//! with congestion control `Block`, so they are neither dropped nor queued behind monitoring
//! data.

use serde::{Deserialize, Serialize};

use crate::codec::{check_finite, Document};
use crate::messages::telemetry::ControllerMode;
use crate::time::now_ns;

/// The command kinds; the last chunk of a command key.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum CommandKind {
    /// [`JointTrajectory`].
    Trajectory,
    /// [`TwistCommand`].
    Twist,
    /// [`GripperCommand`].
    Gripper,
    /// [`EStop`].
    Estop,
    /// [`ModeCommand`].
    Mode,
    /// [`FaultCommand`] (emulated robots only: the test bench's fault injection).
    Fault,
}

impl CommandKind {
    /// Every command kind.
    pub const ALL: [CommandKind; 6] = [
        CommandKind::Trajectory,
        CommandKind::Twist,
        CommandKind::Gripper,
        CommandKind::Estop,
        CommandKind::Mode,
        CommandKind::Fault,
    ];

    /// The key chunk of this command.
    #[must_use]
    pub fn as_str(self) -> &'static str {
        match self {
            CommandKind::Trajectory => "trajectory",
            CommandKind::Twist => "twist",
            CommandKind::Gripper => "gripper",
            CommandKind::Estop => "estop",
            CommandKind::Mode => "mode",
            CommandKind::Fault => "fault",
        }
    }

    /// Parses a key chunk.
    #[must_use]
    pub fn parse(chunk: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|c| c.as_str() == chunk)
    }
}

impl std::fmt::Display for CommandKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// Who issued a command, and when.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct CommandHeader {
    /// Issuer, e.g. `twin-core` or `twinctl`.
    pub issuer: String,
    /// Emission time, nanoseconds since the Unix epoch.
    pub stamp_ns: u64,
}

impl CommandHeader {
    /// A header stamped now.
    #[must_use]
    pub fn now(issuer: &str) -> Self {
        Self {
            issuer: issuer.to_owned(),
            stamp_ns: now_ns(),
        }
    }
}

/// One point of a [`JointTrajectory`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct TrajectoryPoint {
    /// Time of this point after the trajectory starts, s.
    pub time_from_start_s: f64,
    /// Joint positions (rad or m), in the trajectory's `joint_names` order.
    pub positions: Vec<f64>,
    /// Joint velocities at this point (rad/s or m/s); empty when not specified.
    #[serde(default)]
    pub velocities: Vec<f64>,
}

/// A timed joint trajectory, like ROS `trajectory_msgs/JointTrajectory`, with an id that makes
/// dispatch idempotent.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct JointTrajectory {
    /// Issuer and emission time.
    pub header: CommandHeader,
    /// Unique id; a controller never executes the same id twice.
    pub id: String,
    /// Joint names, in the robot description's order.
    pub joint_names: Vec<String>,
    /// At least one point, with strictly increasing `time_from_start_s`.
    pub points: Vec<TrajectoryPoint>,
}

impl Document for JointTrajectory {
    const SCHEMA: &'static str = "twinmesh.joint_trajectory";
    const VERSION: u32 = 1;

    fn validate(&self) -> Result<(), String> {
        if self.id.is_empty() {
            return Err("id is empty".into());
        }
        if self.points.is_empty() {
            return Err("trajectory has no points".into());
        }
        let n = self.joint_names.len();
        let mut last_t = f64::NEG_INFINITY;
        for (i, p) in self.points.iter().enumerate() {
            if p.positions.len() != n {
                return Err(format!(
                    "point {i} has {} positions for {n} joints",
                    p.positions.len()
                ));
            }
            if !p.velocities.is_empty() && p.velocities.len() != n {
                return Err(format!(
                    "point {i} has {} velocities for {n} joints",
                    p.velocities.len()
                ));
            }
            check_finite(&format!("points[{i}].positions"), &p.positions)?;
            check_finite(&format!("points[{i}].velocities"), &p.velocities)?;
            if !p.time_from_start_s.is_finite() || p.time_from_start_s < 0.0 {
                return Err(format!(
                    "point {i} has time_from_start_s {}",
                    p.time_from_start_s
                ));
            }
            if p.time_from_start_s <= last_t {
                return Err(format!(
                    "point {i}: time_from_start_s {} does not increase",
                    p.time_from_start_s
                ));
            }
            last_t = p.time_from_start_s;
        }
        Ok(())
    }
}

/// How long an operator's twist (the web HMI's teleoperation, a ROS 2 `cmd_vel` through the
/// gateway) holds unless the next one arrives, s: a dead man's handle.
pub const TELEOP_TWIST_HOLD_S: f64 = 0.4;

/// A velocity command for a mobile base (teleoperation, path tracking).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct TwistCommand {
    /// Issuer and emission time.
    pub header: CommandHeader,
    /// Forward speed, m/s.
    pub linear: f64,
    /// Yaw rate, rad/s.
    pub angular: f64,
    /// The controller stops the base if no newer twist arrives within this time, s.
    pub timeout_s: f64,
}

impl Document for TwistCommand {
    const SCHEMA: &'static str = "twinmesh.twist";
    const VERSION: u32 = 1;

    fn validate(&self) -> Result<(), String> {
        check_finite(
            "linear/angular/timeout_s",
            &[self.linear, self.angular, self.timeout_s],
        )?;
        if self.timeout_s <= 0.0 {
            return Err(format!("timeout_s {} must be positive", self.timeout_s));
        }
        Ok(())
    }
}

/// Gripper command: the opening to move the jaws to.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct GripperCommand {
    /// Issuer and emission time.
    pub header: CommandHeader,
    /// Target opening, percent of the stroke, 0..=100.
    pub opening_pct: f64,
    /// Diameter of the cable presented to the jaws, when known (the emulator's physics uses it;
    /// `None` means nothing between the jaws).
    pub cable_diameter_mm: Option<f64>,
}

impl Document for GripperCommand {
    const SCHEMA: &'static str = "twinmesh.gripper_command";
    const VERSION: u32 = 1;

    fn validate(&self) -> Result<(), String> {
        if !(0.0..=100.0).contains(&self.opening_pct) {
            return Err(format!(
                "opening_pct {} is outside 0..=100",
                self.opening_pct
            ));
        }
        if let Some(d) = self.cable_diameter_mm {
            if !(d.is_finite() && d > 0.0) {
                return Err(format!("cable_diameter_mm {d} must be positive"));
            }
        }
        Ok(())
    }
}

/// Emergency stop: engage halts the robot on the next control tick, whatever it is doing;
/// release lets it accept motion commands again.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct EStop {
    /// Issuer and emission time.
    pub header: CommandHeader,
    /// True to engage, false to release.
    pub engage: bool,
    /// Why.
    pub reason: String,
}

impl Document for EStop {
    const SCHEMA: &'static str = "twinmesh.estop";
    const VERSION: u32 = 1;
}

/// Switch the controller's operating mode.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct ModeCommand {
    /// Issuer and emission time.
    pub header: CommandHeader,
    /// The mode to switch to.
    pub mode: ControllerMode,
}

impl Document for ModeCommand {
    const SCHEMA: &'static str = "twinmesh.mode";
    const VERSION: u32 = 1;
}

/// A fault of one joint of an emulated arm.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct JointFault {
    /// The joint, by its name in the robot's description.
    pub joint: String,
    /// What happens to it.
    pub kind: JointFaultKind,
}

/// What a joint fault does.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum JointFaultKind {
    /// The joint's drive cannot move it (a jammed gear, a seized brake): the joint holds where
    /// it is under full torque, and a motion that needs it is aborted.
    Stall,
    /// The joint's encoder signal is lost: its reported position freezes at the last reading
    /// and its velocity reads zero, while the joint itself still moves.
    EncoderLoss,
    /// The joint is healthy again.
    Clear,
}

impl JointFaultKind {
    /// Every kind.
    pub const ALL: [JointFaultKind; 3] = [Self::Stall, Self::EncoderLoss, Self::Clear];

    /// The kind's name, as on the wire.
    #[must_use]
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Stall => "stall",
            Self::EncoderLoss => "encoder_loss",
            Self::Clear => "clear",
        }
    }
}

/// The drive faults of seed 001's Table 1.
#[derive(
    Debug,
    Clone,
    Copy,
    Default,
    PartialEq,
    Eq,
    Hash,
    PartialOrd,
    Ord,
    Serialize,
    Deserialize,
    schemars::JsonSchema,
)]
pub enum DriveFault {
    /// Normal.
    #[default]
    F0,
    /// Early motor-bearing wear (front-left motor).
    F1,
    /// Partial tooth breakage of a reducer gear (front-right gearbox).
    F2,
    /// Motor-driver single-phase open circuit (rear-right motor).
    F3,
    /// One-sided tyre pressure loss (left side).
    F4,
    /// Intermittent encoder signal loss (rear-left encoder).
    F5,
}

impl DriveFault {
    /// Every fault class, F0 first.
    pub const ALL: [DriveFault; 6] = [
        DriveFault::F0,
        DriveFault::F1,
        DriveFault::F2,
        DriveFault::F3,
        DriveFault::F4,
        DriveFault::F5,
    ];

    /// The class index, 0..=5.
    #[must_use]
    pub fn index(self) -> usize {
        self as usize
    }
}

/// Injects a fault into an emulated robot (the test bench; a controller bridging real
/// hardware refuses it): a drive fault of a mobile robot (`F0` clears it), or with `joint` a
/// fault of one arm joint.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct FaultCommand {
    /// Issuer and emission time.
    pub header: CommandHeader,
    /// The drive fault (a mobile robot's; `F0` with `joint`).
    #[serde(default)]
    pub fault: DriveFault,
    /// A fault of one arm joint instead of a drive fault.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub joint: Option<JointFault>,
    /// Severity, 0..=1: 0.1 is incipient, 1 fully developed.
    pub severity: f64,
    /// The test bench's operating condition from now on (payload, slope); absent: unchanged.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub condition: Option<BenchCondition>,
    /// A test-bench episode: the fault's motor, onset and intermittency, the motion the robot
    /// drives by itself, and the seed of everything random in it, so that the same episode
    /// gives the same samples; absent: the fault hits its Table 1 motor at once and the robot
    /// keeps following twist commands.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub episode: Option<BenchEpisode>,
}

/// One test-bench episode of an emulated drive (seed 001's data collection). The emulator
/// restarts its physics from the episode's seed when it receives one (the robot's run-to-run
/// variation, its heading, sensor biases and noise are drawn from it), drives `motion` by
/// itself and stamps every drive sample with the episode and its tick (`DriveState::bench`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct BenchEpisode {
    /// The episode's number, echoed in `DriveState::bench`.
    pub id: u64,
    /// Seed of everything random in the episode.
    pub seed: u64,
    /// The motor the fault hits: 0 `front_left`, 1 `rear_left`, 2 `front_right`,
    /// 3 `rear_right`.
    pub motor: u8,
    /// The fault starts this long after the episode, s (0..=60).
    pub onset_s: f64,
    /// Intermittent faults (F3's loose phase, F5's encoder signal): the fraction of the time
    /// the fault is present, in bursts (0 < duty <= 1); the others are present throughout.
    pub duty: f64,
    /// Forward speed, m/s (-2..=2).
    pub speed_m_s: f64,
    /// Amplitude of a sinusoidal speed sweep around `speed_m_s`, m/s (0: constant).
    pub sweep_m_s: f64,
    /// Period of the sweep, s (> 0).
    pub sweep_period_s: f64,
    /// Yaw rate, rad/s (-2..=2).
    pub angular_rad_s: f64,
}

impl BenchEpisode {
    /// Why the episode is out of range, if it is.
    ///
    /// # Errors
    /// The first field out of its range, named.
    pub fn check(&self) -> Result<(), String> {
        let finite = [
            self.onset_s,
            self.duty,
            self.speed_m_s,
            self.sweep_m_s,
            self.sweep_period_s,
            self.angular_rad_s,
        ]
        .iter()
        .all(|v| v.is_finite());
        if !finite {
            return Err("episode: every number must be finite".into());
        }
        if self.motor > 3 {
            return Err(format!("episode motor {} must be 0..=3", self.motor));
        }
        if !(0.0..=60.0).contains(&self.onset_s) {
            return Err(format!(
                "episode onset_s {} must be within 0..=60",
                self.onset_s
            ));
        }
        if !(self.duty > 0.0 && self.duty <= 1.0) {
            return Err(format!("episode duty {} must be within (0, 1]", self.duty));
        }
        if self.speed_m_s.abs() > 2.0 || self.angular_rad_s.abs() > 2.0 {
            return Err("episode speed_m_s and angular_rad_s must be within -2..=2".into());
        }
        if !(0.0..=2.0).contains(&self.sweep_m_s) || self.sweep_period_s <= 0.0 {
            return Err(
                "episode sweep_m_s must be within 0..=2 and sweep_period_s positive".into(),
            );
        }
        Ok(())
    }
}

/// The operating condition of an emulated drive on the test bench (seed 001's extra
/// conditions: extra load, driving on a slope).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize, schemars::JsonSchema)]
pub struct BenchCondition {
    /// Payload carried, kg (0..=50).
    pub payload_kg: f64,
    /// Slope of the ground, degrees (-20..=20): the ground rises along the world x axis, so
    /// the grade the robot climbs is `slope_deg * cos(heading)`.
    pub slope_deg: f64,
}

impl Document for FaultCommand {
    const SCHEMA: &'static str = "twinmesh.fault_command";
    const VERSION: u32 = 1;

    fn validate(&self) -> Result<(), String> {
        if !(0.0..=1.0).contains(&self.severity) {
            return Err(format!("severity {} must be within 0..=1", self.severity));
        }
        if self.joint.is_some()
            && (self.fault != DriveFault::F0 || self.condition.is_some() || self.episode.is_some())
        {
            return Err(
                "a joint fault or a drive fault (with its condition and episode), not both".into(),
            );
        }
        if let Some(c) = &self.condition {
            if !(0.0..=50.0).contains(&c.payload_kg) {
                return Err(format!("payload_kg {} must be within 0..=50", c.payload_kg));
            }
            if !(-20.0..=20.0).contains(&c.slope_deg) {
                return Err(format!("slope_deg {} must be within -20..=20", c.slope_deg));
            }
        }
        if let Some(e) = &self.episode {
            e.check()?;
        }
        Ok(())
    }
}
