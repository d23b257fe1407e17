//! The analytics side's documents: the model registry's announcements
//! (`analytics/models/<name>/announce`), and the twin's online results built on the deployed
//! models: the drive diagnosis (`twin/<robot>/diagnosis`) and adaptive clamping
//! (`twin/<robot>/clamp`). The model document itself (weights, scalers) is
//! `models::ModelDocument`.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::codec::Document;
use crate::messages::command::DriveFault;

/// A model version published in the registry.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct ModelAnnouncement {
    /// Model name (`drive-faults`, `gripper-current`).
    pub name: String,
    /// Version assigned by the registry, from 1.
    pub model_version: u32,
    /// Training algorithm (`ga-bp`, `pso-bp`, ...).
    pub algorithm: String,
    /// Test metrics of the training run.
    pub metrics: BTreeMap<String, f64>,
    /// SHA-256 of the data set it was trained on.
    pub dataset_sha256: String,
    /// Publication time, ns since the Unix epoch.
    pub published_ns: u64,
}

impl Document for ModelAnnouncement {
    const SCHEMA: &'static str = "twinmesh.model_announcement";
    const VERSION: u32 = 1;
}

/// The registry's answer to a publish request.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct PublishReply {
    /// The announcement it sent.
    pub announcement: ModelAnnouncement,
}

impl Document for PublishReply {
    const SCHEMA: &'static str = "twinmesh.publish_reply";
    const VERSION: u32 = 1;
}

/// One online diagnosis of a jackal's drive: the deployed classifier on the latest window of
/// mirrored drive telemetry.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct Diagnosis {
    /// Robot id.
    pub robot: String,
    /// Twin time of the diagnosis, ns since the Unix epoch.
    pub stamp_ns: u64,
    /// Model name and version used.
    pub model: String,
    /// Model version.
    pub model_version: u32,
    /// The most probable class of this window.
    pub window_class: DriveFault,
    /// Class probabilities F0..F5 of this window.
    pub probabilities: Vec<f64>,
    /// The reported state: the majority class of the last windows (debounced), what alarms
    /// are raised on.
    pub fault: DriveFault,
    /// Windows diagnosed for this robot so far.
    pub windows: u64,
}

impl Document for Diagnosis {
    const SCHEMA: &'static str = "twinmesh.diagnosis";
    const VERSION: u32 = 1;

    fn validate(&self) -> Result<(), String> {
        if self.probabilities.len() != DriveFault::ALL.len() {
            return Err(format!(
                "{} probabilities, expected {}",
                self.probabilities.len(),
                DriveFault::ALL.len()
            ));
        }
        Ok(())
    }
}

/// A request for an adaptive clamping opening.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct ClampRequest {
    /// Cable diameter, mm.
    pub cable_diameter_mm: f64,
    /// Safety margin below the damage current, mA (default 5).
    #[serde(default)]
    pub margin_ma: Option<f64>,
}

impl Document for ClampRequest {
    const SCHEMA: &'static str = "twinmesh.clamp_request";
    const VERSION: u32 = 1;

    fn validate(&self) -> Result<(), String> {
        if !(self.cable_diameter_mm.is_finite() && self.cable_diameter_mm > 0.0) {
            return Err(format!(
                "cable_diameter_mm {} must be positive",
                self.cable_diameter_mm
            ));
        }
        if let Some(m) = self.margin_ma {
            if !(m.is_finite() && m >= 0.0) {
                return Err(format!("margin_ma {m} must be non-negative"));
            }
        }
        Ok(())
    }
}

/// The opening the twin chose for a cable.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct ClampReply {
    /// Gripper opening to command, % (the tightest grip whose predicted current stays at or
    /// below `damage_current_ma - margin_ma`).
    pub opening_pct: f64,
    /// The model's predicted current at that opening, mA.
    pub predicted_current_ma: f64,
    /// The robot's damage current, mA.
    pub damage_current_ma: f64,
    /// The margin used, mA.
    pub margin_ma: f64,
    /// Model version used.
    pub model_version: u32,
}

impl Document for ClampReply {
    const SCHEMA: &'static str = "twinmesh.clamp_reply";
    const VERSION: u32 = 1;
}
