//! The built-in robot kinds, as model folders.
//!
//! Each kind is the model folder `robots/<kind>/` (its `model.toml`, in the units of the seed
//! documents named in each joint, its URDF and meshes), embedded at compile time and loaded
//! by [`crate::robot_model::load`], the loader of every model folder;
//! [`RobotKind::description`] returns it in SI units. Edge agents and twin-core both read them
//! from here and nowhere else.

use std::sync::LazyLock;

use serde::{Deserialize, Serialize};

use crate::robot_model::ModelFiles;

mod kind;

pub use kind::{RegisterError, RobotKind, UnknownKind, MAX_MODELS};

impl RobotKind {
    /// The URDF of this kind (`robots/<kind>/<kind>.urdf`, generated from its `model.toml` by
    /// `robots/gen_urdf.py`).
    #[must_use]
    pub fn urdf(self) -> &'static str {
        &self.model().urdf
    }

    /// The mesh files this kind's URDF references, as `(path in the model folder, bytes)`.
    #[must_use]
    pub fn meshes(self) -> Vec<(&'static str, &'static [u8])> {
        let m = self.model();
        let paths: std::collections::BTreeSet<&str> =
            m.meshes.values().map(String::as_str).collect();
        paths
            .into_iter()
            .filter_map(|p| Some((p, m.files.get(p)?)))
            .collect()
    }

    /// The bytes of the mesh a URDF `filename` of this kind names.
    #[must_use]
    pub fn mesh(self, filename: &str) -> Option<&'static [u8]> {
        self.model().mesh(filename)
    }

    /// The bytes of the mesh at `path` inside this kind's model folder (e.g.
    /// `meshes/link5_motor.stl`), if the URDF references it.
    #[must_use]
    pub fn mesh_file(self, path: &str) -> Option<&'static [u8]> {
        let m = self.model();
        m.meshes
            .values()
            .any(|p| p == path)
            .then(|| m.files.get(path))
            .flatten()
    }
}

/// The mesh at `<model>/<path in its folder>` (how the web page and the recordings name a
/// mesh, [`mesh_path`]), with the kind it belongs to.
#[must_use]
pub fn mesh_at(path: &str) -> Option<(RobotKind, &'static [u8])> {
    let (model, rest) = path.split_once('/')?;
    let kind: RobotKind = model.parse().ok()?;
    Some((kind, kind.mesh_file(rest)?))
}

/// The name of the mesh a URDF `filename` of `kind` names, as [`mesh_at`] reads it.
#[must_use]
pub fn mesh_path(kind: RobotKind, filename: &str) -> Option<String> {
    let folder = kind.model().meshes.get(filename)?;
    Some(format!("{kind}/{folder}"))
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

// ---- the built-in models' folders --------------------------------------------------------

/// One file of a built-in model folder, embedded: `(path in the folder, bytes)`.
macro_rules! model_file {
    ($kind:literal, $path:literal) => {
        (
            $path,
            include_bytes!(concat!("../../robots/", $kind, "/", $path)).as_slice(),
        )
    };
}

/// The built-in models' folders, in the order of [`RobotKind::ALL`].
const BUILT_IN_FILES: [&[(&str, &[u8])]; 4] = [
    &[
        model_file!("wiring7", "model.toml"),
        model_file!("wiring7", "wiring7.urdf"),
        model_file!("wiring7", "meshes/gripper_finger_left.stl"),
        model_file!("wiring7", "meshes/gripper_finger_right.stl"),
        model_file!("wiring7", "meshes/gripper_palm.stl"),
        model_file!("wiring7", "meshes/link4_body.stl"),
        model_file!("wiring7", "meshes/link4_housing.stl"),
        model_file!("wiring7", "meshes/link5_housing.stl"),
        model_file!("wiring7", "meshes/link5_motor.stl"),
        model_file!("wiring7", "meshes/link6_body.stl"),
        model_file!("wiring7", "meshes/link6_flange.stl"),
    ],
    &[
        model_file!("jackal", "model.toml"),
        model_file!("jackal", "jackal.urdf"),
    ],
    &[
        model_file!("jetcobot", "model.toml"),
        model_file!("jetcobot", "jetcobot.urdf"),
    ],
    &[
        model_file!("ur5", "model.toml"),
        model_file!("ur5", "ur5.urdf"),
    ],
];

/// The files of a built-in kind's model folder.
#[must_use]
pub fn built_in_files(kind: RobotKind) -> ModelFiles {
    let mut files = ModelFiles::new();
    for (path, bytes) in BUILT_IN_FILES[kind.index()] {
        // The embedded folders are small and their paths plain (the tests load them all).
        if let Err(e) = files.insert(path, bytes.to_vec()) {
            panic!("robots/{}/{path}: {e}", BUILT_IN_NAMES[kind.index()]);
        }
    }
    files
}

/// The built-in kinds' names, in the order of [`RobotKind::ALL`] (the folders' names).
const BUILT_IN_NAMES: [&str; 4] = ["wiring7", "jackal", "jetcobot", "ur5"];

fn load_built_in(kind: RobotKind) -> kind::Entry {
    let name = BUILT_IN_NAMES[kind.index()];
    let model = crate::robot_model::load(name, built_in_files(kind))
        .unwrap_or_else(|e| panic!("the built-in model {name} does not load: {e}"));
    let description = model.description(kind);
    kind::Entry { model, description }
}

// The folders are part of the build and checked by the tests below, so this never panics in a
// binary that passed its tests.
static BUILT_IN: LazyLock<[kind::Entry; 4]> = LazyLock::new(|| RobotKind::ALL.map(load_built_in));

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
                let text = std::str::from_utf8(stl).unwrap();
                assert!(text.starts_with("solid ") && text.contains("facet normal"));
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
        // (Other tests of this process may have registered models: they are listed after.)
        let err = "ur10".parse::<RobotKind>().unwrap_err();
        assert!(
            err.to_string().starts_with(
                "unknown robot kind `ur10`; known kinds: wiring7, jackal, jetcobot, ur5"
            ),
            "{err}"
        );
    }
}
