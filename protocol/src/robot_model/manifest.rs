//! `model.toml`: what a robot model folder says beside its URDF. Every field is optional; a
//! folder holding only a vendor's URDF and its meshes is a model (the defaults are inferred
//! from the URDF, [`super::load`]).

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::robots::{DhConvention, MobileBaseSpec, ServoModel};

/// The manifest's file name inside a model folder.
pub const MANIFEST_FILE: &str = "model.toml";

/// The JSON Schema of `model.toml` (the references render it).
#[must_use]
pub fn file_schema() -> schemars::Schema {
    schemars::schema_for!(ModelManifest)
}

/// `model.toml`, as written (defaults are not filled in here).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ModelManifest {
    /// Human title (default: the URDF's robot name).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub title: Option<String>,
    /// Where the model and its numbers come from (vendor, version, licence).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub source: Option<String>,
    /// Who makes the robot (OPC UA Robotics' `Manufacturer`; default: unknown).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub manufacturer: Option<String>,
    /// What kind of machine it is (default: from the joint types).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub family: Option<ModelFamily>,
    /// The URDF inside the folder, relative to it (default: the folder's only `*.urdf`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub urdf: Option<String>,
    /// The link the robot's kinematics start from (default: the URDF's root link).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub base: Option<String>,
    /// The link the arm's kinematics end at (default: the tip of the longest chain of moving
    /// joints, not counting a gripper's fingers, and on through a single fixed child link).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub flange: Option<String>,
    /// The tool centre point, a link at or below the flange (default: the flange).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tool: Option<String>,
    /// Telemetry rate of an emulated or bridged robot of this model, Hz (default 50).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rate_hz: Option<f64>,
    /// Per-joint limits and home, by URDF joint name: what the URDF lacks (acceleration, jerk,
    /// home) or what replaces its values.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub joints: BTreeMap<String, JointManifest>,
    /// The gripper, if the robot has one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gripper: Option<GripperManifest>,
    /// The linear axis an arm rides on (family `arm_on_rail`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rail: Option<RailManifest>,
    /// A D-H table of the arm, in the units its source gives, for the closed-form solvers and
    /// the checks against published tables.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dh: Option<DhManifest>,
    /// The differential-drive base (family `differential_drive`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mobile_base: Option<MobileBaseSpec>,
    /// How the edge agent emulates the robot.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub emulator: Option<EmulatorManifest>,
    /// Hand-made collision spheres for the planner's vectorised checker, used instead of the
    /// spheres generated from the URDF's collision geometry for the links they name.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub collision_sphere: Vec<SphereManifest>,
}

/// What kind of machine a model is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum ModelFamily {
    /// A serial arm: revolute (and prismatic) joints from base to flange (inferred when the
    /// chain has revolute joints and no prismatic joint before them).
    SerialArm,
    /// An arm on a linear axis: the chain's first moving joint is prismatic, then revolute
    /// joints (inferred so).
    ArmOnRail,
    /// A differential-drive base: continuous wheel joints and no arm chain (inferred when
    /// every moving joint is continuous and there are at least two).
    DifferentialDrive,
}

impl ModelFamily {
    /// The manifest's spelling.
    #[must_use]
    pub fn as_str(self) -> &'static str {
        match self {
            Self::SerialArm => "serial_arm",
            Self::ArmOnRail => "arm_on_rail",
            Self::DifferentialDrive => "differential_drive",
        }
    }

    /// True for the families with an arm chain.
    #[must_use]
    pub fn is_arm(self) -> bool {
        matches!(self, Self::SerialArm | Self::ArmOnRail)
    }
}

/// The unit of a joint's numbers in the manifest.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum JointUnit {
    /// Radians (revolute joints' SI unit).
    Rad,
    /// Degrees.
    Deg,
    /// Metres (prismatic joints' SI unit).
    M,
    /// Millimetres.
    Mm,
}

impl JointUnit {
    /// The factor to SI (rad or m).
    #[must_use]
    pub fn to_si(self) -> f64 {
        match self {
            Self::Rad | Self::M => 1.0,
            Self::Deg => std::f64::consts::PI / 180.0,
            Self::Mm => 1e-3,
        }
    }

    /// True for the units of a rotation.
    #[must_use]
    pub fn is_angle(self) -> bool {
        matches!(self, Self::Rad | Self::Deg)
    }
}

/// One joint's numbers in the manifest, in `unit` (positions), `unit`/s, `unit`/s² and
/// `unit`/s³. A value not given comes from the URDF's `<limit>` (lower, upper, velocity,
/// and URDF 1.2's acceleration and jerk), else from the defaults of [`super::load`].
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct JointManifest {
    /// The unit of every number of this joint (default: rad for a rotation, m for a
    /// translation).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub unit: Option<JointUnit>,
    /// Lower position limit.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lower: Option<f64>,
    /// Upper position limit.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub upper: Option<f64>,
    /// Velocity limit.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_velocity: Option<f64>,
    /// Acceleration limit.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_acceleration: Option<f64>,
    /// Jerk limit.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_jerk: Option<f64>,
    /// Home position, where an emulator starts.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub home: Option<f64>,
}

/// The gripper of a model.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct GripperManifest {
    /// The URDF joint that moves the jaws (a finger joint below the flange), if the URDF has
    /// one; its mimic joints follow it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub joint: Option<String>,
    /// Jaw gap at 100 % opening, mm (default: from the joint's travel, times two when a
    /// mimic joint moves the other jaw).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stroke_mm: Option<f64>,
    /// Motor current above which a gripped part is damaged, mA (default: the stall current).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub damage_current_ma: Option<f64>,
    /// Stall current of the gripper motor, mA (default 1000).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_current_ma: Option<f64>,
}

/// The linear axis of an arm on a rail.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RailManifest {
    /// The prismatic joint of the axis.
    pub joint: String,
    /// Unit direction of travel in the base frame.
    pub axis: [f64; 3],
    /// A note on the axis.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
}

/// A D-H table as its source prints it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct DhManifest {
    /// Convention of the rows.
    pub convention: DhConvention,
    /// A note on the table.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
    /// Rows, base to tip, one per revolute joint of the arm.
    pub rows: Vec<DhRowManifest>,
}

/// One D-H row, in degrees and millimetres.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct DhRowManifest {
    /// The joint of the row.
    pub joint: String,
    /// Link twist, degrees.
    pub alpha_deg: f64,
    /// Link length, mm.
    pub a_mm: f64,
    /// Link offset, mm.
    pub d_mm: f64,
    /// Constant added to the joint variable, degrees.
    pub offset_deg: f64,
}

/// How an edge agent emulates the model.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct EmulatorManifest {
    /// The servo response of every joint (default: [`ServoModel::default`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub servo: Option<ServoModel>,
    /// Per joint, by URDF joint name, a servo response that replaces `servo`.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub joint_servo: BTreeMap<String, ServoModel>,
}

/// A hand-made collision sphere.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SphereManifest {
    /// The link the sphere moves with.
    pub link: String,
    /// Centre in the link's frame, m.
    pub center_m: [f64; 3],
    /// Radius, m.
    pub radius_m: f64,
}
