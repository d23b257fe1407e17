//! The harness wiring task (seed 000): a blueprint laid by a wiring robot, the report per
//! segment, and the task's progress while it runs.

use serde::{Deserialize, Serialize};

use crate::codec::Document;

/// Largest blueprint a request may carry, bytes.
pub const MAX_BLUEPRINT_BYTES: usize = 256 * 1024;

/// Request of `twin/<robot>/wire`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct WireRequest {
    /// The blueprint file's text (TOML, `planning::wiring::blueprint`).
    pub blueprint_toml: String,
    /// Plan and rehearse only: nothing moves.
    #[serde(default)]
    pub rehearse_only: bool,
    /// Clamping margin below the gripper's damage current, mA (default: the clamp service's).
    #[serde(default)]
    pub margin_ma: Option<f64>,
}

impl Document for WireRequest {
    const SCHEMA: &'static str = "twinmesh.wire_request";
    const VERSION: u32 = 1;

    fn validate(&self) -> Result<(), String> {
        if self.blueprint_toml.len() > MAX_BLUEPRINT_BYTES {
            return Err(format!(
                "the blueprint is {} bytes; at most {MAX_BLUEPRINT_BYTES}",
                self.blueprint_toml.len()
            ));
        }
        if let Some(m) = self.margin_ma {
            if !(m.is_finite() && m >= 0.0) {
                return Err(format!("margin_ma {m} must be a non-negative number"));
            }
        }
        Ok(())
    }
}

/// One rail policy's figures on a segment's path.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct PolicyFigures {
    /// `coordinated`, `fixed_rail` or `per_point`.
    pub policy: String,
    /// Path points.
    pub points: usize,
    /// Points without a continuous solution.
    pub interruptions: usize,
    /// `interruptions / points`.
    pub interruption_rate: f64,
    /// Sum of the arm joints' absolute motion, rad.
    pub arm_displacement_rad: f64,
    /// Sum of the rail's absolute motion, m.
    pub rail_displacement_m: f64,
    /// Time to solve the path, ms.
    pub solve_ms: f64,
}

/// What happened to one segment.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct SegmentReport {
    /// Segment id.
    pub id: String,
    /// Cable diameter, mm.
    pub cable_diameter_mm: f64,
    /// Pillars wrapped.
    pub pillars: usize,
    /// Length of the laid cable, m.
    pub length_m: f64,
    /// The coordinated rail (executed), then the naive policies.
    pub policies: Vec<PolicyFigures>,
    /// Planning time (path and coordinated IK), ms.
    pub planning_ms: f64,
    /// The rehearsal of every phase passed.
    pub rehearsal_passed: bool,
    /// The first violation, when it did not.
    pub rehearsal_violation: Option<String>,
    /// Smallest clearance between the robot and the bench or a pillar in the rehearsal, mm.
    pub min_clearance_mm: Option<f64>,
    /// Gripper opening chosen by the deployed current model, %.
    pub opening_pct: Option<f64>,
    /// The model's predicted current at that opening, mA.
    pub predicted_current_ma: Option<f64>,
    /// Largest gripper current measured while laying, mA.
    pub max_current_ma: Option<f64>,
    /// Time from the first phase's dispatch to the last phase's completion, s.
    pub duration_s: Option<f64>,
    /// Largest distance of the executed cable position from the planned path, mm.
    pub deviation_max_mm: Option<f64>,
    /// RMS of that distance, mm.
    pub deviation_rms_mm: Option<f64>,
    /// Laid to the end.
    pub completed: bool,
    /// Why not, when it was executed and did not complete.
    pub aborted: Option<String>,
}

/// Answer of `twin/<robot>/wire`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct WireReport {
    /// Robot id.
    pub robot: String,
    /// The blueprint's name.
    pub blueprint: String,
    /// Planned and rehearsed only.
    pub rehearse_only: bool,
    /// Per segment, in laying order (up to the first that failed).
    pub segments: Vec<SegmentReport>,
    /// Every segment laid (or, rehearsing only, passed).
    pub completed: bool,
    /// Time from the request to the answer, s (the cycle time when executed).
    pub duration_s: f64,
}

impl Document for WireReport {
    const SCHEMA: &'static str = "twinmesh.wire_report";
    const VERSION: u32 = 1;
}

/// The rail's motion as the twin sees it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct RailMotion {
    /// Position, m.
    pub position_m: f64,
    /// Velocity, m/s.
    pub velocity_m_s: f64,
    /// Acceleration (from the mirrored velocities), m/s^2.
    pub acceleration_m_s2: f64,
}

/// Progress of a wiring task, published on `twin/<robot>/task` and kept in the twin's state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct TaskProgress {
    /// The blueprint's name.
    pub blueprint: String,
    /// `planning`, `rehearsing`, `executing`, `done` or `failed`.
    pub state: String,
    /// Current segment id.
    pub segment: String,
    /// Its index, from 0.
    pub segment_index: usize,
    /// Segments in the blueprint.
    pub segments: usize,
    /// `approach`, `route` or `retreat` while executing.
    pub phase: Option<String>,
    /// The pillar being routed around next, while laying.
    pub pillar: Option<String>,
    /// Pillars of the segment wrapped so far.
    pub pillars_done: usize,
    /// Pillars of the segment.
    pub pillars: usize,
    /// Progress of the whole task, percent.
    pub percent: f64,
    /// Time since the task started, s.
    pub elapsed_s: f64,
    /// Gripper opening, %, and current, mA, when mirrored.
    pub gripper_opening_pct: Option<f64>,
    /// See `gripper_opening_pct`.
    pub gripper_current_ma: Option<f64>,
    /// The rail's motion.
    pub rail: Option<RailMotion>,
}

impl Document for TaskProgress {
    const SCHEMA: &'static str = "twinmesh.task_progress";
    const VERSION: u32 = 1;
}
