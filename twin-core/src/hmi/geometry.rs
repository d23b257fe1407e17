//! What the page draws: each robot kind's link geometry (from its URDF, the same description
//! the planner's collision model is built from) and its cell's scene objects, and every link's
//! pose for a mirrored state (FK through the URDF tree, the same as the recordings' frames).

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use protocol::messages::twin::TwinState;
use protocol::RobotKind;
use serde::Serialize;

/// A geometry with its pose: position (m) and quaternion `[x, y, z, w]`.
#[derive(Debug, Clone, Serialize)]
pub struct Shape {
    /// Name (scene objects) or empty.
    pub name: String,
    /// Geometry (a mesh's file is served at `/meshes/<path>`).
    pub geometry: kinematics::urdf::VisualShape,
    /// Position, m.
    pub position: [f64; 3],
    /// Orientation `[x, y, z, w]`.
    pub quaternion: [f64; 4],
}

/// A link and its shapes.
#[derive(Debug, Clone, Serialize)]
pub struct LinkModel {
    /// Link name.
    pub name: String,
    /// Shapes in the link frame.
    pub shapes: Vec<Shape>,
}

/// A joint of the kind, for the control form.
#[derive(Debug, Clone, Serialize)]
pub struct JointInfo {
    /// Name.
    pub name: String,
    /// Lower limit (rad or m).
    pub lower: f64,
    /// Upper limit.
    pub upper: f64,
    /// Prismatic (m) rather than revolute (rad).
    pub prismatic: bool,
}

/// Everything the page needs to draw a robot kind in its cell.
#[derive(Debug, Clone, Serialize)]
pub struct KindModel {
    /// Kind.
    pub kind: RobotKind,
    /// Mobile base (posed in the world by the drive telemetry).
    pub mobile: bool,
    /// Links in the order of the live frames' poses.
    pub links: Vec<LinkModel>,
    /// The cell's scene objects, in the world frame.
    pub scene: Vec<Shape>,
    /// Joints.
    pub joints: Vec<JointInfo>,
    /// The gripper's cable-damage current, mA, for robots with a gripper.
    pub damage_current_ma: Option<f64>,
}

/// The models of every kind and the URDF trees that pose them: the kinds known at start
/// built then, a kind registered later (a model the twin fetched from the mesh) at its first
/// use.
#[derive(Debug)]
pub struct Models {
    by_kind: Vec<std::sync::OnceLock<Option<(KindModel, kinematics::urdf::UrdfTree)>>>,
}

fn quat(q: &UnitQuaternion<f64>) -> [f64; 4] {
    [q.i, q.j, q.k, q.w]
}

fn placed(name: &str, geometry: kinematics::urdf::VisualShape, pose: &Isometry3<f64>) -> Shape {
    let t = pose.translation.vector;
    Shape {
        name: name.to_owned(),
        geometry,
        position: [t.x, t.y, t.z],
        quaternion: quat(&pose.rotation),
    }
}

fn kind_model(kind: RobotKind, tree: &kinematics::urdf::UrdfTree) -> Result<KindModel, String> {
    let visuals = kinematics::urdf::link_visuals(tree).map_err(|e| e.to_string())?;
    let links = tree
        .links
        .iter()
        .zip(&visuals)
        .map(|(name, visuals)| LinkModel {
            name: name.clone(),
            shapes: visuals
                .iter()
                .map(|v| placed("", v.shape.clone(), &v.origin))
                .collect(),
        })
        .collect();
    let scene = planning::scene::default_placed(kind)
        .map_err(|e| format!("{kind} scene: {e}"))?
        .iter()
        .map(|p| placed(&p.name, p.shape.visual(), &p.pose))
        .collect();
    let d = kind.description();
    let joints = d
        .joints
        .iter()
        .map(|j| JointInfo {
            name: j.name.clone(),
            lower: if j.lower.is_finite() {
                j.lower
            } else {
                -std::f64::consts::PI
            },
            upper: if j.upper.is_finite() {
                j.upper
            } else {
                std::f64::consts::PI
            },
            prismatic: j.joint_type == protocol::robots::JointType::Prismatic,
        })
        .collect();
    Ok(KindModel {
        kind,
        mobile: d.is_mobile(),
        links,
        scene,
        joints,
        damage_current_ma: d.gripper.as_ref().map(|g| g.damage_current_ma),
    })
}

impl Models {
    /// The models of every kind this process knows now (the others come at first use).
    pub fn new() -> Result<Self, String> {
        let by_kind = (0..protocol::robots::MAX_MODELS)
            .map(|_| std::sync::OnceLock::new())
            .collect();
        let models = Self { by_kind };
        for kind in RobotKind::registered() {
            let built = Self::build(kind)?;
            let _ = models.by_kind[kind.index()].set(Some(built));
        }
        Ok(models)
    }

    fn build(kind: RobotKind) -> Result<(KindModel, kinematics::urdf::UrdfTree), String> {
        let tree = kinematics::urdf::UrdfTree::of(kind).map_err(|e| e.to_string())?;
        Ok((kind_model(kind, &tree)?, tree))
    }

    fn entry(&self, kind: RobotKind) -> Option<&(KindModel, kinematics::urdf::UrdfTree)> {
        self.by_kind
            .get(kind.index())?
            .get_or_init(|| {
                Self::build(kind)
                    .map_err(|e| tracing::warn!(%kind, "the web page's model of {kind}: {e}"))
                    .ok()
            })
            .as_ref()
    }

    /// The model of `kind`.
    #[must_use]
    pub fn model(&self, kind: RobotKind) -> Option<&KindModel> {
        self.entry(kind).map(|(m, _)| m)
    }

    /// Every link's world pose for a mirrored state, as `[x, y, z, qx, qy, qz, qw]` rounded
    /// to 0.1 mm and 1e-5: mobile robots are placed by their tracked pose.
    #[must_use]
    pub fn link_poses(&self, state: &TwinState) -> Vec<[f64; 7]> {
        let Some((_, tree)) = self.entry(state.kind) else {
            return Vec::new();
        };
        let base = state.pose.as_ref().map_or_else(Isometry3::identity, |p| {
            Isometry3::from_parts(
                Translation3::new(p.x, p.y, 0.0),
                UnitQuaternion::from_axis_angle(&Vector3::z_axis(), p.heading),
            )
        });
        tree.link_poses(&state.joints.position)
            .iter()
            .map(|p| {
                let w = base * p;
                let t = w.translation.vector;
                let q = w.rotation;
                let r = |v: f64, s: f64| (v * s).round() / s;
                [
                    r(t.x, 1e4),
                    r(t.y, 1e4),
                    r(t.z, 1e4),
                    r(q.i, 1e5),
                    r(q.j, 1e5),
                    r(q.k, 1e5),
                    r(q.w, 1e5),
                ]
            })
            .collect()
    }
}

/// The bytes of the mesh under `/meshes/<model>/<path in its folder>`.
#[must_use]
pub fn mesh(path: &str) -> Option<&'static [u8]> {
    protocol::robots::mesh_at(path).map(|(_, bytes)| bytes)
}
