//! Telemetry documents, published by edge agents on `fleet/<robot>/telemetry/<stream>`.

use serde::{Deserialize, Serialize};

use crate::codec::{check_finite, Document};
use crate::robots::RobotKind;

/// The telemetry streams of a robot; the last chunk of its telemetry key.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Stream {
    /// [`JointState`].
    Joints,
    /// [`GripperState`].
    Gripper,
    /// [`DriveState`].
    Drive,
    /// [`ControllerStatus`].
    Status,
    /// [`Event`].
    Events,
}

impl Stream {
    /// Every stream, in key order.
    pub const ALL: [Stream; Stream::COUNT] = [
        Stream::Joints,
        Stream::Gripper,
        Stream::Drive,
        Stream::Status,
        Stream::Events,
    ];

    /// The key chunk of this stream.
    #[must_use]
    pub fn as_str(self) -> &'static str {
        match self {
            Stream::Joints => "joints",
            Stream::Gripper => "gripper",
            Stream::Drive => "drive",
            Stream::Status => "status",
            Stream::Events => "events",
        }
    }

    /// Parses a key chunk.
    #[must_use]
    pub fn parse(chunk: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|s| s.as_str() == chunk)
    }
}

impl std::fmt::Display for Stream {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// Who sent a telemetry document, and when.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct Header {
    /// Robot id, the `<robot>` chunk of the key.
    pub robot: String,
    /// Robot kind.
    pub kind: RobotKind,
    /// Per robot and stream, starts at 0 and increases by one per published document, so a
    /// receiver can count what it missed.
    pub seq: u64,
    /// Control tick of the controller loop that produced the document (the status's `tick`).
    pub tick: u64,
    /// Emission time, nanoseconds since the Unix epoch.
    pub stamp_ns: u64,
}

/// Joint positions, velocities and efforts, like ROS `sensor_msgs/JointState`.
///
/// Positions are radians for revolute and continuous joints and metres for prismatic ones (the
/// wiring robot's rail); velocities rad/s or m/s; efforts N·m or N.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct JointState {
    /// Sender and emission time.
    pub header: Header,
    /// Joint names, in the robot description's order.
    pub names: Vec<String>,
    /// Measured positions.
    pub position: Vec<f64>,
    /// Measured velocities.
    pub velocity: Vec<f64>,
    /// Measured efforts.
    pub effort: Vec<f64>,
}

impl Document for JointState {
    const SCHEMA: &'static str = "twinmesh.joint_state";
    const VERSION: u32 = 1;

    fn validate(&self) -> Result<(), String> {
        let n = self.names.len();
        for (field, values) in [
            ("position", &self.position),
            ("velocity", &self.velocity),
            ("effort", &self.effort),
        ] {
            if values.len() != n {
                return Err(format!(
                    "{field} has {} values for {n} joint names",
                    values.len()
                ));
            }
            check_finite(field, values)?;
        }
        Ok(())
    }
}

/// The gripper: commanded opening, motor current, and whether it holds something.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct GripperState {
    /// Sender and emission time.
    pub header: Header,
    /// Measured jaw opening, percent of the full stroke (0 closed, 100 fully open).
    pub opening_pct: f64,
    /// Gripper motor current, mA (filtered as the controller reports it).
    pub current_ma: f64,
    /// True when the jaws are in contact with an object.
    pub gripping: bool,
    /// Diameter of the cable between the jaws, when the controller knows it.
    pub cable_diameter_mm: Option<f64>,
    /// The commanded opening, % (on a cable the jaws stop at the cable, so `opening_pct` is
    /// what they reached, not what was asked), when the controller reports it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub commanded_pct: Option<f64>,
}

impl Document for GripperState {
    const SCHEMA: &'static str = "twinmesh.gripper_state";
    const VERSION: u32 = 1;

    fn validate(&self) -> Result<(), String> {
        check_finite(
            "opening_pct/current_ma",
            &[self.opening_pct, self.current_ma],
        )?;
        if !(0.0..=100.0).contains(&self.opening_pct) {
            return Err(format!(
                "opening_pct {} is outside 0..=100",
                self.opening_pct
            ));
        }
        Ok(())
    }
}

/// One drive motor of a wheeled robot.
#[derive(Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct MotorState {
    /// Motor name, e.g. `front_left`.
    pub name: String,
    /// Motor current, A.
    pub current_a: f64,
    /// Motor terminal voltage, V.
    pub voltage_v: f64,
    /// Wheel speed after the gearbox, rad/s.
    pub wheel_speed_rad_s: f64,
    /// Incremental encoder count on the motor shaft.
    pub encoder_count: i64,
}

impl Clone for MotorState {
    fn clone(&self) -> Self {
        Self {
            name: self.name.clone(),
            ..*self
        }
    }

    /// Reuses the name's allocation (the twin's mirror copies every drive sample's motors).
    fn clone_from(&mut self, source: &Self) {
        self.name.clone_from(&source.name);
        self.current_a = source.current_a;
        self.voltage_v = source.voltage_v;
        self.wheel_speed_rad_s = source.wheel_speed_rad_s;
        self.encoder_count = source.encoder_count;
    }
}

/// A planar pose: position in metres, heading in radians (counter-clockwise from +x).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize, schemars::JsonSchema)]
pub struct Pose2D {
    /// x, m.
    pub x: f64,
    /// y, m.
    pub y: f64,
    /// Heading, rad, in (-pi, pi].
    pub heading: f64,
}

/// An absolute pose measurement from the robot's own localisation (an AMCL-like or
/// motion-capture fix, a few per second), with the standard deviations it states.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct PoseFix {
    /// The measured pose.
    pub pose: Pose2D,
    /// Position standard deviation, m (each axis).
    pub sigma_xy_m: f64,
    /// Heading standard deviation, rad.
    pub sigma_heading_rad: f64,
}

/// A planar body twist: forward speed m/s, yaw rate rad/s.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize, schemars::JsonSchema)]
pub struct Twist {
    /// Forward speed, m/s.
    pub linear: f64,
    /// Yaw rate, rad/s (counter-clockwise positive).
    pub angular: f64,
}

/// The drive system of a 4-wheel differential-drive robot (the jackal).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct DriveState {
    /// Sender and emission time.
    pub header: Header,
    /// Four motors: `front_left`, `rear_left`, `front_right`, `rear_right`.
    pub motors: Vec<MotorState>,
    /// The reference pose of the base in the world frame: on the emulator its ground truth
    /// (what a motion-capture system would track), by which the twin's estimate is evaluated;
    /// the twin steers on its own estimate (`TwinState::twin_pose`), never on this.
    pub pose: Pose2D,
    /// Measured body twist.
    pub twist: Twist,
    /// A localisation fix taken at this tick (only in the sample of the tick it was taken);
    /// the twin re-anchors its estimate with it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fix: Option<PoseFix>,
    /// Emission stamp (`header.stamp_ns`) of the twist command in effect, echoed so that
    /// receivers can measure command-to-telemetry latency.
    #[serde(default)]
    pub command_stamp_ns: Option<u64>,
    /// On the test bench: the episode this sample belongs to and its tick in it (emulated
    /// robots running a `FaultCommand::episode`); a data-set collector assigns windows by
    /// these, not by arrival.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bench: Option<BenchTick>,
}

/// Where a drive sample sits in a test-bench episode.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct BenchTick {
    /// The episode (`BenchEpisode::id`).
    pub episode: u64,
    /// Control ticks since the episode started (0: its first sample).
    pub tick: u64,
}

impl Document for DriveState {
    const SCHEMA: &'static str = "twinmesh.drive_state";
    const VERSION: u32 = 1;

    fn validate(&self) -> Result<(), String> {
        for m in &self.motors {
            check_finite(
                &format!("motor {}", m.name),
                &[m.current_a, m.voltage_v, m.wheel_speed_rad_s],
            )?;
        }
        if let Some(f) = &self.fix {
            check_finite(
                "fix",
                &[
                    f.pose.x,
                    f.pose.y,
                    f.pose.heading,
                    f.sigma_xy_m,
                    f.sigma_heading_rad,
                ],
            )?;
            if f.sigma_xy_m <= 0.0 || f.sigma_heading_rad <= 0.0 {
                return Err("fix: its standard deviations must be positive".into());
            }
        }
        check_finite(
            "pose/twist",
            &[
                self.pose.x,
                self.pose.y,
                self.pose.heading,
                self.twist.linear,
                self.twist.angular,
            ],
        )
    }
}

/// Operating mode of a robot controller.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum ControllerMode {
    /// Program execution: the controller executes trajectories sent by the twin.
    Auto,
    /// Manual: jogging and teleoperation (velocity commands); trajectories are refused.
    Manual,
}

impl std::fmt::Display for ControllerMode {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            ControllerMode::Auto => "auto",
            ControllerMode::Manual => "manual",
        })
    }
}

/// Where a trajectory is in its life.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum TrajectoryPhase {
    /// Being executed.
    Executing,
    /// Reached its last point.
    Completed,
    /// Stopped before its end (e-stop, a newer trajectory, a mode change).
    Aborted,
}

/// Progress of the controller's current or most recent trajectory.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct TrajectoryProgress {
    /// The trajectory's id.
    pub id: String,
    /// Phase.
    pub phase: TrajectoryPhase,
    /// Fraction of the trajectory's duration elapsed, 0..=1.
    pub progress: f64,
    /// Why it was aborted, when it was.
    pub abort_reason: Option<String>,
}

/// Controller status: mode, e-stop, trajectory progress, active faults.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct ControllerStatus {
    /// Sender and emission time.
    pub header: Header,
    /// Operating mode.
    pub mode: ControllerMode,
    /// True while the emergency stop is engaged.
    pub estop: bool,
    /// Why the e-stop was engaged.
    pub estop_reason: Option<String>,
    /// Control tick counter of the controller loop (increases by one per control period).
    pub tick: u64,
    /// Control loop rate, Hz.
    pub control_rate_hz: f64,
    /// Current or most recent trajectory.
    pub trajectory: Option<TrajectoryProgress>,
    /// Active fault codes (e.g. `F3` for a drive fault, `gripper.overcurrent`).
    pub faults: Vec<String>,
}

impl Document for ControllerStatus {
    const SCHEMA: &'static str = "twinmesh.controller_status";
    const VERSION: u32 = 1;
}

/// Severity of an [`Event`].
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize, schemars::JsonSchema,
)]
#[serde(rename_all = "snake_case")]
pub enum Severity {
    /// Informational.
    Info,
    /// Something unexpected that did not stop the robot.
    Warning,
    /// An alarm: the robot stopped or refused something.
    Alarm,
}

/// An event or alarm raised by a controller.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct Event {
    /// Sender and emission time.
    pub header: Header,
    /// Severity.
    pub severity: Severity,
    /// Stable dotted code, e.g. `estop.engaged`, `command.rejected`, `trajectory.completed`
    /// (a string on the wire).
    pub code: crate::codes::EventCode,
    /// Human-readable text.
    pub message: String,
    /// Control tick at which the event happened (commands are handled between ticks: an
    /// event at tick `k` precedes the physics step of tick `k + 1`).
    pub tick: u64,
    /// The command or trajectory id the event is about, if any.
    pub subject: Option<String>,
}

impl Document for Event {
    const SCHEMA: &'static str = "twinmesh.event";
    const VERSION: u32 = 1;
}
