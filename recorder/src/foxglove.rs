//! Derived visual channels, so that a recording opens in Foxglove's 3D panel:
//!
//! * `derived/<robot>/frames` (`foxglove.FrameTransforms`): `<robot>/<link>` for every link
//!   of the robot's URDF, posed by FK of the recorded joint positions, at most
//!   [`FRAME_RATE_HZ`] per robot and stream: an arm's links from `world`; a mobile robot's
//!   links from its root link (the wheels by their recorded angles), and the root link from
//!   `world` by the recorded pose of the drive;
//! * `derived/<robot>/scene` (`foxglove.SceneUpdate`): the robot kind's scene objects
//!   (`deploy/scenes/`: boxes, cylinders, spheres) in `world`, written once per file when the
//!   robot first appears in it, so every file stands alone.
//!
//! The message shapes follow Foxglove's documented schemas (field names, `sec`/`nsec` times,
//! quaternions `x, y, z, w`); their JSON Schemas come from these types.

use std::collections::{HashMap, HashSet};

use protocol::messages::telemetry::{DriveState, JointState, Stream};
use protocol::RobotKind;
use schemars::JsonSchema;
use serde::Serialize;

/// Most frame updates per robot and second.
pub const FRAME_RATE_HZ: u64 = 10;

/// `time`.
#[derive(Debug, Clone, Copy, Serialize, JsonSchema)]
pub struct Time {
    /// Seconds.
    pub sec: u64,
    /// Nanoseconds, 0..1e9.
    pub nsec: u32,
}

impl Time {
    fn of(ns: u64) -> Self {
        Self {
            sec: ns / 1_000_000_000,
            nsec: (ns % 1_000_000_000) as u32,
        }
    }
}

/// `foxglove.Vector3`.
#[derive(Debug, Clone, Copy, Serialize, JsonSchema)]
pub struct Vector3 {
    /// x.
    pub x: f64,
    /// y.
    pub y: f64,
    /// z.
    pub z: f64,
}

/// `foxglove.Quaternion`.
#[derive(Debug, Clone, Copy, Serialize, JsonSchema)]
pub struct Quaternion {
    /// x.
    pub x: f64,
    /// y.
    pub y: f64,
    /// z.
    pub z: f64,
    /// w.
    pub w: f64,
}

/// `foxglove.FrameTransform`.
#[derive(Debug, Clone, Serialize, JsonSchema)]
pub struct FrameTransform {
    /// Timestamp.
    pub timestamp: Time,
    /// Parent frame.
    pub parent_frame_id: String,
    /// Child frame.
    pub child_frame_id: String,
    /// Translation, m.
    pub translation: Vector3,
    /// Rotation.
    pub rotation: Quaternion,
}

/// `foxglove.FrameTransforms`.
#[derive(Debug, Clone, Serialize, JsonSchema)]
pub struct FrameTransforms {
    /// The transforms.
    pub transforms: Vec<FrameTransform>,
}

/// `foxglove.Pose`.
#[derive(Debug, Clone, Copy, Serialize, JsonSchema)]
pub struct Pose {
    /// Position, m.
    pub position: Vector3,
    /// Orientation.
    pub orientation: Quaternion,
}

/// `foxglove.Color`.
#[derive(Debug, Clone, Copy, Serialize, JsonSchema)]
pub struct Color {
    /// Red 0..1.
    pub r: f64,
    /// Green 0..1.
    pub g: f64,
    /// Blue 0..1.
    pub b: f64,
    /// Alpha 0..1.
    pub a: f64,
}

/// `foxglove.CubePrimitive` and `foxglove.SpherePrimitive` (same fields).
#[derive(Debug, Clone, Serialize, JsonSchema)]
pub struct Solid {
    /// Pose of the centre.
    pub pose: Pose,
    /// Size along each axis, m.
    pub size: Vector3,
    /// Colour.
    pub color: Color,
}

/// `foxglove.CylinderPrimitive`.
#[derive(Debug, Clone, Serialize, JsonSchema)]
pub struct Cylinder {
    /// Pose of the centre (axis along z).
    pub pose: Pose,
    /// Bounding size, m.
    pub size: Vector3,
    /// Bottom radius scale.
    pub bottom_scale: f64,
    /// Top radius scale.
    pub top_scale: f64,
    /// Colour.
    pub color: Color,
}

/// `foxglove.KeyValuePair`.
#[derive(Debug, Clone, Serialize, JsonSchema)]
pub struct KeyValuePair {
    /// Key.
    pub key: String,
    /// Value.
    pub value: String,
}

/// `foxglove.SceneEntity` (the primitives used here; the other lists stay empty).
#[derive(Debug, Clone, Serialize, JsonSchema)]
pub struct SceneEntity {
    /// Timestamp.
    pub timestamp: Time,
    /// Frame of reference.
    pub frame_id: String,
    /// Identifier.
    pub id: String,
    /// Zero: until replaced.
    pub lifetime: Time,
    /// Follow `frame_id`.
    pub frame_locked: bool,
    /// Metadata.
    pub metadata: Vec<KeyValuePair>,
    /// Arrows (none).
    pub arrows: Vec<serde_json::Value>,
    /// Cubes.
    pub cubes: Vec<Solid>,
    /// Spheres.
    pub spheres: Vec<Solid>,
    /// Cylinders.
    pub cylinders: Vec<Cylinder>,
    /// Lines (none).
    pub lines: Vec<serde_json::Value>,
    /// Triangles (none).
    pub triangles: Vec<serde_json::Value>,
    /// Texts (none).
    pub texts: Vec<serde_json::Value>,
    /// Models (none).
    pub models: Vec<serde_json::Value>,
}

/// `foxglove.SceneUpdate`.
#[derive(Debug, Clone, Serialize, JsonSchema)]
pub struct SceneUpdate {
    /// Deletions (none).
    pub deletions: Vec<serde_json::Value>,
    /// Entities.
    pub entities: Vec<SceneEntity>,
}

/// The JSON Schema of a Foxglove message type, titled with its Foxglove name.
#[must_use]
pub fn schema<T: JsonSchema>(name: &str) -> Vec<u8> {
    let mut v = schemars::schema_for!(T).to_value();
    if let Some(o) = v.as_object_mut() {
        o.insert("title".into(), serde_json::json!(name));
    }
    v.to_string().into_bytes()
}

fn pose(p: &nalgebra::Isometry3<f64>) -> Pose {
    let t = p.translation.vector;
    let q = p.rotation;
    Pose {
        position: Vector3 {
            x: t.x,
            y: t.y,
            z: t.z,
        },
        orientation: Quaternion {
            x: q.i,
            y: q.j,
            z: q.k,
            w: q.w,
        },
    }
}

/// One derived message: topic, Foxglove schema name, payload.
pub type Derived = (String, &'static str, Vec<u8>);

/// Derives the visual channels from recorded telemetry.
#[derive(Debug, Default)]
pub struct Deriver {
    trees: HashMap<RobotKind, Option<kinematics::urdf::UrdfTree>>,
    last_frame_ns: HashMap<String, u64>,
    scene_written: HashSet<String>,
}

impl Deriver {
    /// A new file starts: every robot's scene is written again.
    pub fn new_file(&mut self) {
        self.scene_written.clear();
    }

    /// The derived messages of one recorded sample on `key` at `log_ns`.
    pub fn derive(&mut self, key: &str, payload: &[u8], log_ns: u64) -> Vec<Derived> {
        let Some(protocol::keys::ParsedKey::Telemetry {
            robot,
            stream: Ok(stream),
        }) = protocol::keys::parse(key)
        else {
            return Vec::new();
        };
        let (kind, joints, base) = match stream {
            Stream::Joints => {
                let Ok(j) = protocol::decode::<JointState>(payload) else {
                    return Vec::new();
                };
                (j.header.kind, Some(j.position), None)
            }
            Stream::Drive => {
                let Ok(d) = protocol::decode::<DriveState>(payload) else {
                    return Vec::new();
                };
                let p = d.pose;
                let iso = nalgebra::Isometry3::new(
                    nalgebra::Vector3::new(p.x, p.y, 0.0),
                    nalgebra::Vector3::new(0.0, 0.0, p.heading),
                );
                (d.header.kind, None, Some(iso))
            }
            _ => return Vec::new(),
        };
        let mut out = Vec::new();
        if self.scene_written.insert(robot.to_owned()) {
            if let Some(s) = scene(robot, kind, log_ns) {
                out.push((format!("derived/{robot}/scene"), "foxglove.SceneUpdate", s));
            }
        }
        let last = self
            .last_frame_ns
            .entry(format!("{robot}/{}", stream.as_str()))
            .or_insert(0);
        if log_ns.saturating_sub(*last) < 1_000_000_000 / FRAME_RATE_HZ {
            return out;
        }
        *last = log_ns;
        let tree = self
            .trees
            .entry(kind)
            .or_insert_with(|| kinematics::urdf::UrdfTree::of(kind).ok());
        let Some(tree) = tree else {
            return out;
        };
        let root = format!("{robot}/{}", tree.links[0]);
        let transforms: Vec<FrameTransform> = match (joints, base) {
            (Some(q), _) => {
                let parent = if kind.description().is_mobile() {
                    root.as_str()
                } else {
                    "world"
                };
                tree.link_poses(&q)
                    .iter()
                    .zip(&tree.links)
                    .skip(usize::from(parent != "world"))
                    .map(|(p, link)| frame(log_ns, parent, &format!("{robot}/{link}"), p))
                    .collect()
            }
            (None, Some(iso)) => vec![frame(log_ns, "world", &root, &iso)],
            (None, None) => return out,
        };
        if let Ok(bytes) = serde_json::to_vec(&FrameTransforms { transforms }) {
            out.push((
                format!("derived/{robot}/frames"),
                "foxglove.FrameTransforms",
                bytes,
            ));
        }
        out
    }
}

fn frame(ns: u64, parent: &str, child: &str, p: &nalgebra::Isometry3<f64>) -> FrameTransform {
    let q = pose(p);
    FrameTransform {
        timestamp: Time::of(ns),
        parent_frame_id: parent.into(),
        child_frame_id: child.into(),
        translation: q.position,
        rotation: q.orientation,
    }
}

fn scene(robot: &str, kind: RobotKind, ns: u64) -> Option<Vec<u8>> {
    let placed = planning::scene::default_placed(kind).ok()?;
    let color = Color {
        r: 0.6,
        g: 0.6,
        b: 0.65,
        a: 0.8,
    };
    let (mut cubes, mut spheres, mut cylinders) = (Vec::new(), Vec::new(), Vec::new());
    for p in &placed {
        let at = pose(&p.pose);
        match p.shape {
            planning::scene::ShapeDoc::Box { size_m } => cubes.push(Solid {
                pose: at,
                size: Vector3 {
                    x: size_m[0],
                    y: size_m[1],
                    z: size_m[2],
                },
                color,
            }),
            planning::scene::ShapeDoc::Sphere { radius_m } => spheres.push(Solid {
                pose: at,
                size: Vector3 {
                    x: 2.0 * radius_m,
                    y: 2.0 * radius_m,
                    z: 2.0 * radius_m,
                },
                color,
            }),
            planning::scene::ShapeDoc::Cylinder { radius_m, length_m } => {
                cylinders.push(Cylinder {
                    pose: at,
                    size: Vector3 {
                        x: 2.0 * radius_m,
                        y: 2.0 * radius_m,
                        z: length_m,
                    },
                    bottom_scale: 1.0,
                    top_scale: 1.0,
                    color,
                });
            }
        }
    }
    let entity = SceneEntity {
        timestamp: Time::of(ns),
        frame_id: "world".into(),
        id: format!("{robot}/scene"),
        lifetime: Time { sec: 0, nsec: 0 },
        frame_locked: false,
        metadata: vec![KeyValuePair {
            key: "kind".into(),
            value: kind.to_string(),
        }],
        arrows: Vec::new(),
        cubes,
        spheres,
        cylinders,
        lines: Vec::new(),
        triangles: Vec::new(),
        texts: Vec::new(),
        models: Vec::new(),
    };
    serde_json::to_vec(&SceneUpdate {
        deletions: Vec::new(),
        entities: vec![entity],
    })
    .ok()
}
