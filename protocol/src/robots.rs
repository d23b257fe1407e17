//! Robot descriptions of the four robot kinds, as data.
//!
//! The descriptions live in `protocol/robots/<kind>.json` (in the units of the seed documents,
//! named in each field) and are embedded at compile time; [`RobotKind::description`] returns
//! them converted to SI. Edge agents and twin-core both read them from here and nowhere else.

use std::sync::LazyLock;

use serde::{Deserialize, Serialize};

/// The robot kinds of the interface contract.
#[derive(
    Debug,
    Clone,
    Copy,
    PartialEq,
    Eq,
    Hash,
    PartialOrd,
    Ord,
    Serialize,
    Deserialize,
    schemars::JsonSchema,
)]
#[serde(rename_all = "lowercase")]
pub enum RobotKind {
    /// Seed 000: 6-axis arm on a 4.4 m linear rail with a servo-electric gripper (7 DOF).
    Wiring7,
    /// Seed 001: Clearpath Jackal class 4-wheel differential drive.
    Jackal,
    /// Seed 002: `JetCobot` (myCobot 280 class) 6-axis cobot.
    Jetcobot,
    /// Universal Robots UR5: 6-axis industrial arm, the published standard D-H.
    Ur5,
}

impl RobotKind {
    /// Every kind.
    pub const ALL: [RobotKind; 4] = [
        RobotKind::Wiring7,
        RobotKind::Jackal,
        RobotKind::Jetcobot,
        RobotKind::Ur5,
    ];

    /// The contract name of the kind.
    #[must_use]
    pub fn as_str(self) -> &'static str {
        match self {
            RobotKind::Wiring7 => "wiring7",
            RobotKind::Jackal => "jackal",
            RobotKind::Jetcobot => "jetcobot",
            RobotKind::Ur5 => "ur5",
        }
    }

    /// The URDF description of this kind (`protocol/robots/<kind>.urdf`, generated from the
    /// JSON description by `protocol/robots/gen_urdf.py`).
    #[must_use]
    pub fn urdf(self) -> &'static str {
        match self {
            RobotKind::Wiring7 => include_str!("../robots/wiring7.urdf"),
            RobotKind::Jackal => include_str!("../robots/jackal.urdf"),
            RobotKind::Jetcobot => include_str!("../robots/jetcobot.urdf"),
            RobotKind::Ur5 => include_str!("../robots/ur5.urdf"),
        }
    }

    /// The collision meshes that this kind's URDF references, as `(path, ASCII STL)` with
    /// paths relative to `protocol/robots/meshes/`.
    #[must_use]
    pub fn meshes(self) -> &'static [(&'static str, &'static str)] {
        match self {
            RobotKind::Wiring7 => WIRING7_MESHES,
            RobotKind::Jackal | RobotKind::Jetcobot | RobotKind::Ur5 => &[],
        }
    }

    /// The ASCII STL of a mesh the URDF references (`package://twinmesh_robots/meshes/<path>`).
    #[must_use]
    pub fn mesh(self, filename: &str) -> Option<&'static str> {
        self.mesh_file(filename.strip_prefix(MESH_PACKAGE)?)
    }

    /// The STL text of the mesh at `path` inside the package's `meshes/` (e.g.
    /// `wiring7/link5_motor.stl`), if this kind has it.
    #[must_use]
    pub fn mesh_file(self, path: &str) -> Option<&'static str> {
        self.meshes()
            .iter()
            .find(|(p, _)| *p == path)
            .map(|(_, text)| *text)
    }

    /// The description of this kind.
    #[must_use]
    pub fn description(self) -> &'static RobotDescription {
        match self {
            RobotKind::Wiring7 => &WIRING7,
            RobotKind::Jackal => &JACKAL,
            RobotKind::Jetcobot => &JETCOBOT,
            RobotKind::Ur5 => &UR5,
        }
    }
}

/// The parameters of a joint servo model (`kinematics::servo` runs it): the edge emulates a
/// robot with its true values, the twin rehearses with its estimates.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct ServoModel {
    /// Time constant of the position loop, s (how fast a position error decays).
    pub lag_s: f64,
    /// Fraction of the reference velocity fed forward, 0..=1 (1: a perfect feed-forward, the
    /// joint tracks a moving reference with no steady lag; less: it trails by
    /// `(1 - ff) * v * lag`).
    pub feedforward: f64,
    /// Actuation dead time, s: the servo acts on the reference this late.
    pub dead_time_s: f64,
}

impl ServoModel {
    /// An ideal servo model: fast loop, full feed-forward, no dead time (what a twin assumes
    /// before it has seen the robot move).
    pub const NOMINAL: ServoModel = ServoModel {
        lag_s: 0.04,
        feedforward: 1.0,
        dead_time_s: 0.0,
    };

    /// Checks the parameters.
    ///
    /// # Errors
    /// A message naming the parameter out of range.
    pub fn validate(&self) -> Result<(), String> {
        if !(self.lag_s.is_finite() && self.lag_s > 0.0) {
            return Err(format!("servo lag_s {} must be positive", self.lag_s));
        }
        if !(0.0..=1.0).contains(&self.feedforward) {
            return Err(format!(
                "servo feedforward {} must be within 0..=1",
                self.feedforward
            ));
        }
        if !(self.dead_time_s.is_finite() && (0.0..=1.0).contains(&self.dead_time_s)) {
            return Err(format!(
                "servo dead_time_s {} must be within 0..=1 s",
                self.dead_time_s
            ));
        }
        Ok(())
    }
}

impl Default for ServoModel {
    fn default() -> Self {
        Self::NOMINAL
    }
}

/// How the URDFs name their mesh files: `package://twinmesh_robots/meshes/<path>`.
pub const MESH_PACKAGE: &str = "package://twinmesh_robots/meshes/";

/// The wiring robot's detailed collision parts (written by `protocol/robots/gen_urdf.py`).
const WIRING7_MESHES: &[(&str, &str)] = &[
    (
        "wiring7/link4_body.stl",
        include_str!("../robots/meshes/wiring7/link4_body.stl"),
    ),
    (
        "wiring7/link4_housing.stl",
        include_str!("../robots/meshes/wiring7/link4_housing.stl"),
    ),
    (
        "wiring7/link5_housing.stl",
        include_str!("../robots/meshes/wiring7/link5_housing.stl"),
    ),
    (
        "wiring7/link5_motor.stl",
        include_str!("../robots/meshes/wiring7/link5_motor.stl"),
    ),
    (
        "wiring7/link6_body.stl",
        include_str!("../robots/meshes/wiring7/link6_body.stl"),
    ),
    (
        "wiring7/link6_flange.stl",
        include_str!("../robots/meshes/wiring7/link6_flange.stl"),
    ),
    (
        "wiring7/gripper_palm.stl",
        include_str!("../robots/meshes/wiring7/gripper_palm.stl"),
    ),
    (
        "wiring7/gripper_finger_left.stl",
        include_str!("../robots/meshes/wiring7/gripper_finger_left.stl"),
    ),
    (
        "wiring7/gripper_finger_right.stl",
        include_str!("../robots/meshes/wiring7/gripper_finger_right.stl"),
    ),
];

impl std::fmt::Display for RobotKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// An unknown robot kind name.
#[derive(Debug, Clone, thiserror::Error)]
#[error("unknown robot kind `{0}`; known kinds: {known}", known = RobotKind::names())]
pub struct UnknownKind(pub String);

impl RobotKind {
    /// The kinds' names, comma-separated (for error messages and help).
    #[must_use]
    pub fn names() -> String {
        RobotKind::ALL.map(RobotKind::as_str).join(", ")
    }
}

impl std::str::FromStr for RobotKind {
    type Err = UnknownKind;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        RobotKind::ALL
            .into_iter()
            .find(|k| k.as_str() == s)
            .ok_or_else(|| UnknownKind(s.to_owned()))
    }
}

/// Joint type, as in URDF.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum JointType {
    /// Rotation with limits.
    Revolute,
    /// Rotation without limits (wheels).
    Continuous,
    /// Translation (the wiring robot's rail).
    Prismatic,
}

/// The jerk limit of every joint is its acceleration limit times this, 1/s: full acceleration
/// is reached in a tenth of a second.
pub const JERK_PER_ACCELERATION_PER_S: f64 = 10.0;

/// One joint, in SI units (rad or m; per second; per second squared).
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
pub struct JointSpec {
    /// Joint name.
    pub name: String,
    /// Joint type.
    pub joint_type: JointType,
    /// Lower position limit (`-inf` for continuous joints).
    pub lower: f64,
    /// Upper position limit (`+inf` for continuous joints).
    pub upper: f64,
    /// Velocity limit.
    pub max_velocity: f64,
    /// Acceleration limit.
    pub max_acceleration: f64,
    /// Jerk limit.
    pub max_jerk: f64,
    /// Home position, where the emulator starts.
    pub home: f64,
}

impl JointSpec {
    /// Clamps a position into the joint's limits.
    #[must_use]
    pub fn clamp(&self, position: f64) -> f64 {
        position.clamp(self.lower, self.upper)
    }

    /// True if `position` is within the limits.
    #[must_use]
    pub fn within_limits(&self, position: f64) -> bool {
        (self.lower..=self.upper).contains(&position)
    }
}

/// D-H convention of a table.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum DhConvention {
    /// Standard (distal) D-H: `Rot_z(theta) Trans_z(d) Trans_x(a) Rot_x(alpha)`.
    Standard,
    /// Modified (proximal, Craig) D-H: `Rot_x(alpha) Trans_x(a) Rot_z(theta) Trans_z(d)`.
    Modified,
}

/// One D-H row, in SI units.
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
pub struct DhRow {
    /// The joint this row belongs to.
    pub joint: String,
    /// Link twist, rad.
    pub alpha: f64,
    /// Link length, m.
    pub a: f64,
    /// Link offset, m.
    pub d: f64,
    /// Constant added to the joint variable, rad.
    pub theta_offset: f64,
}

/// A D-H table.
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
pub struct DhTable {
    /// Convention of the rows.
    pub convention: DhConvention,
    /// Rows, base to tip.
    pub rows: Vec<DhRow>,
}

/// The linear rail of the wiring robot: a prismatic joint that translates the arm's base.
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
pub struct RailSpec {
    /// Name of the prismatic joint.
    pub joint: String,
    /// Unit direction of travel in the world frame.
    pub axis: [f64; 3],
}

/// A gripper.
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
pub struct GripperSpec {
    /// Jaw gap at 100 % opening, mm.
    pub stroke_mm: f64,
    /// Motor current above which the gripped cable is damaged, mA (seed 000: 55 mA).
    pub damage_current_ma: f64,
    /// Stall current of the gripper motor, mA.
    pub max_current_ma: f64,
    /// The URDF joint that moves the jaws, when the model has one.
    pub joint: Option<String>,
}

/// A differential-drive mobile base.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct MobileBaseSpec {
    /// Body length, mm.
    pub length_mm: f64,
    /// Body width, mm.
    pub width_mm: f64,
    /// Body height, mm.
    pub height_mm: f64,
    /// Mass, kg.
    pub mass_kg: f64,
    /// Maximum payload, kg.
    pub max_payload_kg: f64,
    /// Number of drive motors.
    pub motor_count: u32,
    /// Rated power per motor, W.
    pub motor_power_w: f64,
    /// Planetary gearbox ratio.
    pub gear_ratio: f64,
    /// Top speed, m/s.
    pub max_speed_m_s: f64,
    /// Top yaw rate, rad/s.
    pub max_yaw_rate_rad_s: f64,
    /// Acceleration limit, m/s².
    pub max_acceleration_m_s2: f64,
    /// Wheel radius, m.
    pub wheel_radius_m: f64,
    /// Distance between the left and right wheel centres (H of seed 001 eq. 6), m.
    pub track_m: f64,
    /// Radius of the body's enclosing circle, m (seed 001: about 0.34 m).
    pub body_radius_m: f64,
    /// Motor names.
    pub motors: Vec<String>,
}

/// Everything Twinmesh knows about a robot kind, in SI units.
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
pub struct RobotDescription {
    /// The kind.
    pub kind: RobotKind,
    /// Human title.
    pub title: String,
    /// Where the numbers come from.
    pub source: String,
    /// Joints, in the order of every joint array on the wire.
    pub joints: Vec<JointSpec>,
    /// The rail, for the wiring robot.
    pub rail: Option<RailSpec>,
    /// The arm's D-H table, for arms.
    pub dh: Option<DhTable>,
    /// The gripper, for robots with one.
    pub gripper: Option<GripperSpec>,
    /// The mobile base, for the jackal.
    pub mobile_base: Option<MobileBaseSpec>,
}

impl RobotDescription {
    /// Joint names in wire order.
    #[must_use]
    pub fn joint_names(&self) -> Vec<String> {
        self.joints.iter().map(|j| j.name.clone()).collect()
    }

    /// Home positions in wire order.
    #[must_use]
    pub fn home(&self) -> Vec<f64> {
        self.joints.iter().map(|j| j.home).collect()
    }

    /// Position limits (lower, upper) in wire order.
    #[must_use]
    pub fn limits(&self) -> Vec<(f64, f64)> {
        self.joints.iter().map(|j| (j.lower, j.upper)).collect()
    }

    /// Velocity limits in wire order.
    #[must_use]
    pub fn max_velocities(&self) -> Vec<f64> {
        self.joints.iter().map(|j| j.max_velocity).collect()
    }

    /// Acceleration limits in wire order.
    #[must_use]
    pub fn max_accelerations(&self) -> Vec<f64> {
        self.joints.iter().map(|j| j.max_acceleration).collect()
    }

    /// Jerk limits in wire order (for a model whose URDF and manifest give none,
    /// [`JERK_PER_ACCELERATION_PER_S`] times each acceleration limit).
    #[must_use]
    pub fn max_jerks(&self) -> Vec<f64> {
        self.joints.iter().map(|j| j.max_jerk).collect()
    }

    /// True for robots that move on wheels.
    #[must_use]
    pub fn is_mobile(&self) -> bool {
        self.mobile_base.is_some()
    }
}

// ---- the files' own (seed-unit) layout -------------------------------------------------------

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FileJoint {
    name: String,
    #[serde(rename = "type")]
    joint_type: JointType,
    unit: String,
    #[serde(default)]
    lower: Option<f64>,
    #[serde(default)]
    upper: Option<f64>,
    max_velocity: f64,
    max_acceleration: f64,
    home: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FileDhRow {
    joint: String,
    alpha_deg: f64,
    a_mm: f64,
    d_mm: f64,
    offset_deg: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FileDh {
    convention: DhConvention,
    #[serde(default)]
    #[allow(dead_code)] // documentation inside the data file
    note: Option<String>,
    rows: Vec<FileDhRow>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FileRail {
    joint: String,
    axis: [f64; 3],
    #[serde(default)]
    #[allow(dead_code)] // documentation inside the data file
    note: Option<String>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FileGripper {
    stroke_mm: f64,
    damage_current_ma: f64,
    max_current_ma: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FileDescription {
    kind: RobotKind,
    title: String,
    source: String,
    joints: Vec<FileJoint>,
    #[serde(default)]
    rail: Option<FileRail>,
    #[serde(default)]
    dh: Option<FileDh>,
    #[serde(default)]
    gripper: Option<FileGripper>,
    #[serde(default)]
    mobile_base: Option<MobileBaseSpec>,
}

fn convert(file: FileDescription) -> Result<RobotDescription, String> {
    let mut joints = Vec::with_capacity(file.joints.len());
    for j in file.joints {
        let scale = match j.unit.as_str() {
            "deg" => std::f64::consts::PI / 180.0,
            "m" | "rad" => 1.0,
            other => return Err(format!("joint {}: unknown unit `{other}`", j.name)),
        };
        let (lower, upper) = match (j.joint_type, j.lower, j.upper) {
            (JointType::Continuous, None, None) => (f64::NEG_INFINITY, f64::INFINITY),
            (JointType::Continuous, _, _) => {
                return Err(format!("continuous joint {} must not have limits", j.name))
            }
            (_, Some(lo), Some(hi)) if lo < hi => (lo * scale, hi * scale),
            _ => return Err(format!("joint {} needs lower < upper", j.name)),
        };
        joints.push(JointSpec {
            name: j.name,
            joint_type: j.joint_type,
            lower,
            upper,
            max_velocity: j.max_velocity * scale,
            max_acceleration: j.max_acceleration * scale,
            max_jerk: j.max_acceleration * scale * JERK_PER_ACCELERATION_PER_S,
            home: j.home * scale,
        });
    }
    let deg = std::f64::consts::PI / 180.0;
    let dh = file.dh.map(|t| DhTable {
        convention: t.convention,
        rows: t
            .rows
            .into_iter()
            .map(|r| DhRow {
                joint: r.joint,
                alpha: r.alpha_deg * deg,
                a: r.a_mm / 1000.0,
                d: r.d_mm / 1000.0,
                theta_offset: r.offset_deg * deg,
            })
            .collect(),
    });
    Ok(RobotDescription {
        kind: file.kind,
        title: file.title,
        source: file.source,
        joints,
        rail: file.rail.map(|r| RailSpec {
            joint: r.joint,
            axis: r.axis,
        }),
        dh,
        gripper: file.gripper.map(|g| GripperSpec {
            stroke_mm: g.stroke_mm,
            damage_current_ma: g.damage_current_ma,
            max_current_ma: g.max_current_ma,
            joint: None,
        }),
        mobile_base: file.mobile_base,
    })
}

fn load(kind: RobotKind, text: &str) -> RobotDescription {
    let file: FileDescription = serde_json::from_str(text)
        .unwrap_or_else(|e| panic!("protocol/robots/{kind}.json is invalid: {e}"));
    assert_eq!(
        file.kind, kind,
        "protocol/robots/{kind}.json has the wrong kind"
    );
    convert(file).unwrap_or_else(|e| panic!("protocol/robots/{kind}.json: {e}"))
}

// The files are part of the build and checked by the tests below, so these never panic in a
// binary that passed its tests.
static WIRING7: LazyLock<RobotDescription> =
    LazyLock::new(|| load(RobotKind::Wiring7, include_str!("../robots/wiring7.json")));
static JACKAL: LazyLock<RobotDescription> =
    LazyLock::new(|| load(RobotKind::Jackal, include_str!("../robots/jackal.json")));
static JETCOBOT: LazyLock<RobotDescription> =
    LazyLock::new(|| load(RobotKind::Jetcobot, include_str!("../robots/jetcobot.json")));
static UR5: LazyLock<RobotDescription> =
    LazyLock::new(|| load(RobotKind::Ur5, include_str!("../robots/ur5.json")));

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_description_loads_and_is_consistent() {
        for kind in RobotKind::ALL {
            let d = kind.description();
            assert_eq!(d.kind, kind);
            assert!(!d.joints.is_empty());
            for j in &d.joints {
                assert!(
                    j.within_limits(j.home),
                    "{kind} {} home out of limits",
                    j.name
                );
                assert!(j.max_velocity > 0.0 && j.max_acceleration > 0.0);
            }
            if let Some(dh) = &d.dh {
                let revolute = d
                    .joints
                    .iter()
                    .filter(|j| j.joint_type == JointType::Revolute)
                    .count();
                assert_eq!(dh.rows.len(), revolute, "{kind}: one D-H row per arm joint");
            }
        }
    }

    #[test]
    fn every_mesh_the_urdfs_reference_is_embedded_and_no_other() {
        for kind in RobotKind::ALL {
            // Each mesh is referenced twice: by its collision and by its visual element.
            let mut referenced: Vec<&str> = kind
                .urdf()
                .split("filename=\"")
                .skip(1)
                .map(|rest| rest.split('"').next().unwrap())
                .collect();
            referenced.sort_unstable();
            referenced.dedup();
            for f in &referenced {
                let stl = kind
                    .mesh(f)
                    .unwrap_or_else(|| panic!("{kind}: {f} not embedded"));
                assert!(stl.starts_with("solid ") && stl.contains("facet normal"));
            }
            assert_eq!(referenced.len(), kind.meshes().len(), "{kind}");
        }
        assert!(RobotKind::Wiring7.mesh("package://other/x.stl").is_none());
    }

    #[test]
    fn seed_numbers() {
        let w = RobotKind::Wiring7.description();
        assert_eq!(w.joints.len(), 7);
        assert!((w.joints[0].upper - 4.4).abs() < 1e-12);
        let dh = w.dh.as_ref().unwrap();
        assert!((dh.rows[0].d - 0.2).abs() < 1e-12);
        assert!((dh.rows[2].a - 0.3).abs() < 1e-12);
        assert!((w.gripper.as_ref().unwrap().damage_current_ma - 55.0).abs() < 1e-12);
        let j = RobotKind::Jackal.description();
        let base = j.mobile_base.as_ref().unwrap();
        assert_eq!(base.motor_count, 4);
        assert!((base.mass_kg - 17.0).abs() < 1e-12);
        assert!((base.gear_ratio - 16.0).abs() < 1e-12);
        let c = RobotKind::Jetcobot.description();
        assert_eq!(c.joints.len(), 6);
        assert!((c.dh.as_ref().unwrap().rows[0].d - 0.13156).abs() < 1e-12);
        let u = RobotKind::Ur5.description();
        let dh = u.dh.as_ref().unwrap();
        assert_eq!(dh.convention, DhConvention::Standard);
        let a: Vec<f64> = dh.rows.iter().map(|r| r.a).collect();
        let d: Vec<f64> = dh.rows.iter().map(|r| r.d).collect();
        for (x, y) in a.iter().zip([0.0, -0.425, -0.39225, 0.0, 0.0, 0.0]) {
            assert!((x - y).abs() < 1e-12, "{a:?}");
        }
        for (x, y) in d
            .iter()
            .zip([0.089_159, 0.0, 0.0, 0.10915, 0.09465, 0.0823])
        {
            assert!((x - y).abs() < 1e-12, "{d:?}");
        }
    }

    #[test]
    fn kinds_parse() {
        assert_eq!("jackal".parse::<RobotKind>().unwrap(), RobotKind::Jackal);
        assert_eq!("ur5".parse::<RobotKind>().unwrap(), RobotKind::Ur5);
        let err = "ur10".parse::<RobotKind>().unwrap_err();
        assert_eq!(
            err.to_string(),
            "unknown robot kind `ur10`; known kinds: wiring7, jackal, jetcobot, ur5"
        );
    }
}
