//! Derived visual channels, so that a recording (or, through the same deriver, a live twin)
//! opens in Foxglove: well-known Foxglove messages from the `foxglove` crate, encoded as
//! protobuf with the SDK's own schemas.
//!
//! * `derived/<robot>/frames` (`foxglove.FrameTransforms`): `<robot>/<link>` for every link
//!   of the robot's URDF, posed by FK of the recorded joint positions, at most
//!   [`FRAME_RATE_HZ`] per robot and stream: an arm's links from `world`; a mobile robot's
//!   links from its root link (the wheels by their recorded angles), and the root link from
//!   `world` by the recorded pose of the drive.
//! * `derived/<robot>/scene` (`foxglove.SceneUpdate`), written once per file when the robot
//!   first appears in it, so every file stands alone: the robot kind's scene objects
//!   (`deploy/scenes/`) in `world`, and the robot's body, one entity per link frame-locked to
//!   `<robot>/<link>`, drawn from the URDF's visual elements
//!   ([`kinematics::urdf::link_visuals`], as the web page draws them): boxes, cylinders,
//!   spheres, capsules as a cylinder and two spheres, meshes as embedded STL models.
//! * `derived/<robot>/paths` (`foxglove.SceneUpdate`): line strips in `world`: the flange
//!   (an arm) or the base (a mobile robot) as it moved, its last [`PATH_POINTS`] points at
//!   most [`PATH_RATE_HZ`] times a second (entity `<robot>/executed`), and the flange along
//!   every plan or rehearsal the twin published on `twin/<robot>/plans` (entity
//!   `<robot>/plan`).
//! * `derived/<robot>/log` (`foxglove.Log`): the robot's events (`fleet/<robot>/telemetry/
//!   events`, by severity), the twin's alarms (`twin/<robot>/alarms`, as errors), and its
//!   controller's warnings (`fleet/<robot>/telemetry/status`: a new fault as a warning, the
//!   emergency stop engaged as an error and released as information).
//! * `derived/<robot>/pose` (`foxglove.PoseInFrame`): a mobile robot's pose in `world`, at
//!   [`FRAME_RATE_HZ`].

use std::collections::{HashMap, HashSet, VecDeque};

use foxglove::messages as fg;
use foxglove::Encode;
use kinematics::urdf::{UrdfTree, Visual, VisualShape};
use nalgebra::Isometry3;
use protocol::keys::ParsedKey;
use protocol::messages::command::JointTrajectory;
use protocol::messages::motion::{PlanReply, RehearseReply};
use protocol::messages::telemetry::{
    ControllerStatus, DriveState, Event, JointState, Severity, Stream,
};
use protocol::RobotKind;

/// Most frame (and mobile pose) updates per robot and second.
pub const FRAME_RATE_HZ: u64 = 10;
/// Most executed-path updates per robot and second.
pub const PATH_RATE_HZ: u64 = 2;
/// Points an executed path keeps.
pub const PATH_POINTS: usize = 600;
/// Smallest motion that adds a point to an executed path, m.
pub const PATH_STEP_M: f64 = 0.002;

/// One derived message: topic, the Foxglove schema and message encoding, payload.
#[derive(Debug, Clone)]
pub struct Derived {
    /// Topic (`derived/<robot>/...`).
    pub topic: String,
    /// The SDK's schema of the message type.
    pub schema: foxglove::Schema,
    /// Message encoding (`protobuf`).
    pub message_encoding: String,
    /// Encoded message.
    pub payload: Vec<u8>,
}

fn derived<T: Encode>(topic: String, msg: &T) -> Option<Derived> {
    let schema = T::get_schema()?;
    let mut payload = Vec::with_capacity(msg.encoded_len().unwrap_or(256));
    if let Err(e) = msg.encode(&mut payload) {
        tracing::warn!(topic, "encoding a derived message: {e}");
        return None;
    }
    Some(Derived {
        topic,
        schema,
        message_encoding: T::get_message_encoding(),
        payload,
    })
}

fn time(ns: u64) -> fg::Timestamp {
    fg::Timestamp::new(
        u32::try_from(ns / 1_000_000_000).unwrap_or(u32::MAX),
        (ns % 1_000_000_000) as u32,
    )
}

fn vector(x: f64, y: f64, z: f64) -> fg::Vector3 {
    fg::Vector3 { x, y, z }
}

fn pose(p: &Isometry3<f64>) -> fg::Pose {
    let t = p.translation.vector;
    let q = p.rotation;
    fg::Pose {
        position: Some(vector(t.x, t.y, t.z)),
        orientation: Some(fg::Quaternion {
            x: q.i,
            y: q.j,
            z: q.k,
            w: q.w,
        }),
    }
}

fn color([r, g, b, a]: [f64; 4]) -> fg::Color {
    fg::Color { r, g, b, a }
}

/// The grey of scene objects and of links without a colour.
const GREY: [f64; 4] = [0.6, 0.6, 0.65, 0.8];
/// The executed path's colour.
const EXECUTED: [f64; 4] = [0.1, 0.75, 0.3, 1.0];
/// The planned path's colour.
const PLANNED: [f64; 4] = [0.2, 0.45, 0.95, 1.0];

/// What a kind needs: its URDF tree, its links' visuals, its tip link.
#[derive(Debug)]
struct KindData {
    tree: UrdfTree,
    visuals: Vec<Vec<Visual>>,
    /// The flange link of an arm.
    flange: Option<usize>,
}

impl KindData {
    fn of(kind: RobotKind) -> Option<Self> {
        let tree = UrdfTree::of(kind).ok()?;
        let visuals = kinematics::urdf::link_visuals(&tree).ok()?;
        let flange = tree.links.iter().position(|l| l == "flange");
        Some(Self {
            tree,
            visuals,
            flange,
        })
    }
}

/// A robot's executed path.
#[derive(Debug, Default)]
struct Trail {
    points: VecDeque<fg::Point3>,
    last_ns: u64,
    changed: bool,
}

impl Trail {
    fn add(&mut self, p: &nalgebra::Vector3<f64>) {
        if let Some(last) = self.points.back() {
            let d = nalgebra::Vector3::new(last.x, last.y, last.z) - p;
            if d.norm() < PATH_STEP_M {
                return;
            }
        }
        if self.points.len() == PATH_POINTS {
            self.points.pop_front();
        }
        self.points.push_back(point(p));
        self.changed = true;
    }
}

/// Derives the visual channels from recorded (or live) messages.
#[derive(Debug, Default)]
pub struct Deriver {
    kinds: HashMap<RobotKind, Option<KindData>>,
    last_frame_ns: HashMap<String, u64>,
    scene_written: HashSet<String>,
    trails: HashMap<String, Trail>,
    /// The last controller status of each robot: its faults and e-stop.
    status: HashMap<String, (Vec<String>, bool)>,
}

/// Whether an update sent last at `last` (0: never) is due at `ns` at `rate_hz`; if so, `ns`
/// becomes the last.
fn due(last: &mut u64, ns: u64, rate_hz: u64) -> bool {
    if *last != 0 && ns.saturating_sub(*last) < 1_000_000_000 / rate_hz {
        return false;
    }
    *last = ns;
    true
}

fn point(p: &nalgebra::Vector3<f64>) -> fg::Point3 {
    fg::Point3 {
        x: p.x,
        y: p.y,
        z: p.z,
    }
}

/// A scene update of `entities` on `topic`.
fn scene_update(topic: String, entities: Vec<fg::SceneEntity>) -> Option<Derived> {
    derived(
        topic,
        &fg::SceneUpdate {
            deletions: Vec::new(),
            entities,
        },
    )
}

fn line(id: String, ns: u64, points: Vec<fg::Point3>, rgba: [f64; 4]) -> fg::SceneEntity {
    fg::SceneEntity {
        timestamp: Some(time(ns)),
        frame_id: "world".into(),
        id,
        lines: vec![fg::LinePrimitive {
            r#type: fg::line_primitive::Type::LineStrip as i32,
            pose: Some(pose(&Isometry3::identity())),
            thickness: 3.0,
            scale_invariant: true,
            points,
            color: Some(color(rgba)),
            ..Default::default()
        }],
        ..Default::default()
    }
}

fn log_entry(robot: &str, ns: u64, level: fg::log::Level, message: String) -> fg::Log {
    fg::Log {
        timestamp: Some(time(ns)),
        level: level as i32,
        message,
        name: robot.to_owned(),
        ..Default::default()
    }
}

impl Deriver {
    /// Forgets what is kept for `robot` (it left the twin's mirror).
    pub fn forget(&mut self, robot: &str) {
        let prefix = format!("{robot}/");
        self.last_frame_ns
            .retain(|what, _| what != robot && !what.starts_with(&prefix));
        self.scene_written.retain(|r| r != robot);
        self.trails.remove(robot);
        self.status.remove(robot);
    }

    /// A new file starts (or a live client subscribed): every robot's scene and executed path
    /// are written again, so that the file (the client) has them.
    pub fn new_file(&mut self) {
        self.scene_written.clear();
        for t in self.trails.values_mut() {
            t.changed = true;
            t.last_ns = 0;
        }
    }

    fn kind(&mut self, kind: RobotKind) -> Option<&KindData> {
        self.kinds
            .entry(kind)
            .or_insert_with(|| KindData::of(kind))
            .as_ref()
    }

    /// Whether a rate-limited update of `what` is due at `ns` (and marks it sent).
    fn due(&mut self, what: String, ns: u64, rate_hz: u64) -> bool {
        due(self.last_frame_ns.entry(what).or_insert(0), ns, rate_hz)
    }

    /// The derived messages of one message on `key` at `log_ns`.
    pub fn derive(&mut self, key: &str, payload: &[u8], log_ns: u64) -> Vec<Derived> {
        match protocol::keys::parse(key) {
            Some(ParsedKey::Telemetry {
                robot,
                stream: Ok(stream),
            }) => match stream {
                Stream::Joints | Stream::Drive => self.motion(robot, stream, payload, log_ns),
                Stream::Events => protocol::decode::<Event>(payload)
                    .ok()
                    .and_then(|e| Self::event(robot, &e, log_ns, false))
                    .into_iter()
                    .collect(),
                Stream::Status => protocol::decode::<ControllerStatus>(payload)
                    .map(|s| self.status(robot, &s, log_ns))
                    .unwrap_or_default(),
                Stream::Gripper => Vec::new(),
            },
            Some(ParsedKey::TwinService { robot, service }) => match service {
                "alarms" => protocol::decode::<Event>(payload)
                    .ok()
                    .and_then(|e| Self::event(robot, &e, log_ns, true))
                    .into_iter()
                    .collect(),
                "plans" => self.plan(robot, payload, log_ns).into_iter().collect(),
                _ => Vec::new(),
            },
            _ => Vec::new(),
        }
    }

    fn motion(&mut self, robot: &str, stream: Stream, payload: &[u8], ns: u64) -> Vec<Derived> {
        let (kind, joints, base) = if stream == Stream::Joints {
            let Ok(j) = protocol::decode::<JointState>(payload) else {
                return Vec::new();
            };
            (j.header.kind, Some(j.position), None)
        } else {
            let Ok(d) = protocol::decode::<DriveState>(payload) else {
                return Vec::new();
            };
            let p = d.pose;
            let iso = Isometry3::new(
                nalgebra::Vector3::new(p.x, p.y, 0.0),
                nalgebra::Vector3::new(0.0, 0.0, p.heading),
            );
            (d.header.kind, None, Some(iso))
        };
        let mut out = Vec::new();
        if self.scene_written.insert(robot.to_owned()) {
            if let Some(d) = self.scene(robot, kind, ns) {
                out.push(d);
            }
        }
        if !self.due(format!("{robot}/{}", stream.as_str()), ns, FRAME_RATE_HZ) {
            return out;
        }
        let mobile = kind.description().is_mobile();
        let Some(data) = self.kind(kind) else {
            return out;
        };
        let root = format!("{robot}/{}", data.tree.links[0]);
        let (transforms, tip) = match (joints, base) {
            (Some(q), _) => {
                let parent = if mobile { root.as_str() } else { "world" };
                let poses = data.tree.link_poses(&q);
                let tip = data.flange.map(|i| poses[i].translation.vector);
                let frames: Vec<fg::FrameTransform> = poses
                    .iter()
                    .zip(&data.tree.links)
                    .skip(usize::from(mobile))
                    .map(|(p, link)| frame(ns, parent, &format!("{robot}/{link}"), p))
                    .collect();
                (frames, if mobile { None } else { tip })
            }
            (None, Some(iso)) => {
                out.extend(derived(
                    format!("derived/{robot}/pose"),
                    &fg::PoseInFrame {
                        timestamp: Some(time(ns)),
                        frame_id: "world".into(),
                        pose: Some(pose(&iso)),
                    },
                ));
                (
                    vec![frame(ns, "world", &root, &iso)],
                    Some(iso.translation.vector),
                )
            }
            (None, None) => return out,
        };
        out.extend(derived(
            format!("derived/{robot}/frames"),
            &fg::FrameTransforms { transforms },
        ));
        if let Some(p) = tip {
            self.trails.entry(robot.to_owned()).or_default().add(&p);
            out.extend(self.executed(robot, ns));
        }
        out
    }

    /// The executed path, when it changed and an update is due.
    fn executed(&mut self, robot: &str, ns: u64) -> Option<Derived> {
        let trail = self.trails.get_mut(robot)?;
        if !trail.changed || !due(&mut trail.last_ns, ns, PATH_RATE_HZ) {
            return None;
        }
        trail.changed = false;
        let entity = line(
            format!("{robot}/executed"),
            ns,
            trail.points.iter().copied().collect(),
            EXECUTED,
        );
        scene_update(format!("derived/{robot}/paths"), vec![entity])
    }

    /// The flange along a published plan or rehearsal.
    fn plan(&mut self, robot: &str, payload: &[u8], ns: u64) -> Option<Derived> {
        let (schema, _) = protocol::codec::probe(payload)?;
        let (kind, trajectory): (RobotKind, JointTrajectory) = match schema.as_str() {
            "twinmesh.plan_reply" => {
                let r = protocol::decode::<PlanReply>(payload).ok()?;
                (r.kind, r.trajectory)
            }
            "twinmesh.rehearse_reply" => {
                let r = protocol::decode::<RehearseReply>(payload).ok()?;
                (r.kind, r.trajectory)
            }
            _ => return None,
        };
        let names = kind.description().joint_names();
        let data = self.kind(kind)?;
        let flange = data.flange?;
        // The trajectory's joints in the description's order.
        let order: Vec<usize> = names
            .iter()
            .map(|n| trajectory.joint_names.iter().position(|t| t == n))
            .collect::<Option<_>>()?;
        let points = trajectory
            .points
            .iter()
            .map(|p| {
                let q: Vec<f64> = order
                    .iter()
                    .map(|&i| p.positions.get(i).copied().unwrap_or(0.0))
                    .collect();
                point(&data.tree.link_poses(&q)[flange].translation.vector)
            })
            .collect();
        scene_update(
            format!("derived/{robot}/paths"),
            vec![line(format!("{robot}/plan"), ns, points, PLANNED)],
        )
    }

    fn event(robot: &str, e: &Event, ns: u64, alarm: bool) -> Option<Derived> {
        let level = match (alarm, e.severity) {
            (true, _) | (false, Severity::Alarm) => fg::log::Level::Error,
            (false, Severity::Warning) => fg::log::Level::Warning,
            (false, Severity::Info) => fg::log::Level::Info,
        };
        let code = e.code.as_str();
        let subject = e
            .subject
            .as_ref()
            .map(|s| format!(" ({s})"))
            .unwrap_or_default();
        let source = if alarm { "twin alarm" } else { "event" };
        derived(
            format!("derived/{robot}/log"),
            &log_entry(
                robot,
                ns,
                level,
                format!("{source} {code}: {}{subject}", e.message),
            ),
        )
    }

    fn status(&mut self, robot: &str, s: &ControllerStatus, ns: u64) -> Vec<Derived> {
        let (faults, estop) = self
            .status
            .insert(robot.to_owned(), (s.faults.clone(), s.estop))
            .unwrap_or_default();
        let mut out = Vec::new();
        for f in s.faults.iter().filter(|f| !faults.contains(f)) {
            out.extend(derived(
                format!("derived/{robot}/log"),
                &log_entry(
                    robot,
                    ns,
                    fg::log::Level::Warning,
                    format!("controller fault: {f}"),
                ),
            ));
        }
        if s.estop != estop {
            let (level, message) = if s.estop {
                (
                    fg::log::Level::Error,
                    format!(
                        "emergency stop engaged{}",
                        s.estop_reason
                            .as_ref()
                            .map(|r| format!(": {r}"))
                            .unwrap_or_default()
                    ),
                )
            } else {
                (fg::log::Level::Info, "emergency stop released".to_owned())
            };
            out.extend(derived(
                format!("derived/{robot}/log"),
                &log_entry(robot, ns, level, message),
            ));
        }
        out
    }

    /// The cell's scene objects and the robot's body, one entity per link.
    fn scene(&mut self, robot: &str, kind: RobotKind, ns: u64) -> Option<Derived> {
        let mut entities = Vec::new();
        if let Ok(placed) = planning::scene::default_placed(kind) {
            let mut cell = fg::SceneEntity {
                timestamp: Some(time(ns)),
                frame_id: "world".into(),
                id: format!("{robot}/scene"),
                metadata: vec![fg::KeyValuePair {
                    key: "kind".into(),
                    value: kind.to_string(),
                }],
                ..Default::default()
            };
            for p in &placed {
                add_shape(kind, &mut cell, &p.pose, &p.shape.visual(), GREY);
            }
            entities.push(cell);
        }
        let data = self.kind(kind)?;
        for (link, visuals) in data.tree.links.iter().zip(&data.visuals) {
            if visuals.is_empty() {
                continue;
            }
            let mut entity = fg::SceneEntity {
                timestamp: Some(time(ns)),
                frame_id: format!("{robot}/{link}"),
                id: format!("{robot}/{link}"),
                frame_locked: true,
                metadata: vec![
                    fg::KeyValuePair {
                        key: "kind".into(),
                        value: kind.to_string(),
                    },
                    fg::KeyValuePair {
                        key: "link".into(),
                        value: link.clone(),
                    },
                ],
                ..Default::default()
            };
            for v in visuals {
                add_shape(
                    kind,
                    &mut entity,
                    &v.origin,
                    &v.shape,
                    v.rgba.unwrap_or(GREY),
                );
            }
            entities.push(entity);
        }
        scene_update(format!("derived/{robot}/scene"), entities)
    }
}

/// Adds one shape at `at` (in the entity's frame) to `entity`.
fn add_shape(
    kind: RobotKind,
    entity: &mut fg::SceneEntity,
    at: &Isometry3<f64>,
    shape: &VisualShape,
    rgba: [f64; 4],
) {
    match shape {
        VisualShape::Box { size } => entity.cubes.push(fg::CubePrimitive {
            pose: Some(pose(at)),
            size: Some(vector(size[0], size[1], size[2])),
            color: Some(color(rgba)),
        }),
        VisualShape::Sphere { radius } => entity.spheres.push(sphere(at, *radius, rgba)),
        VisualShape::Cylinder { radius, length } => {
            entity.cylinders.push(cylinder(at, *radius, *length, rgba));
        }
        VisualShape::Capsule { radius, length } => {
            entity.cylinders.push(cylinder(at, *radius, *length, rgba));
            for end in [-0.5, 0.5] {
                let p = at * Isometry3::translation(0.0, 0.0, end * length);
                entity.spheres.push(sphere(&p, *radius, rgba));
            }
        }
        VisualShape::Mesh { path, scale } => {
            let Some((_, stl)) = protocol::robots::mesh_at(path) else {
                tracing::warn!(%kind, path, "mesh not embedded: not drawn");
                return;
            };
            entity.models.push(fg::ModelPrimitive {
                pose: Some(pose(at)),
                scale: Some(vector(scale[0], scale[1], scale[2])),
                color: Some(color(rgba)),
                override_color: true,
                url: String::new(),
                media_type: protocol::robot_model::mesh_media_type(path).into(),
                data: stl.to_vec().into(),
            });
        }
    }
}

fn sphere(at: &Isometry3<f64>, radius: f64, rgba: [f64; 4]) -> fg::SpherePrimitive {
    fg::SpherePrimitive {
        pose: Some(pose(at)),
        size: Some(vector(2.0 * radius, 2.0 * radius, 2.0 * radius)),
        color: Some(color(rgba)),
    }
}

fn cylinder(
    at: &Isometry3<f64>,
    radius: f64,
    length: f64,
    rgba: [f64; 4],
) -> fg::CylinderPrimitive {
    fg::CylinderPrimitive {
        pose: Some(pose(at)),
        size: Some(vector(2.0 * radius, 2.0 * radius, length)),
        bottom_scale: 1.0,
        top_scale: 1.0,
        color: Some(color(rgba)),
    }
}

fn frame(ns: u64, parent: &str, child: &str, p: &Isometry3<f64>) -> fg::FrameTransform {
    let q = pose(p);
    fg::FrameTransform {
        timestamp: Some(time(ns)),
        parent_frame_id: parent.into(),
        child_frame_id: child.into(),
        translation: q.position,
        rotation: q.orientation,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use foxglove::Decode;
    use protocol::messages::telemetry::Header;

    fn header(kind: RobotKind, seq: u64) -> Header {
        Header {
            robot: "r".into(),
            kind,
            seq,
            tick: seq,
            stamp_ns: seq,
        }
    }

    fn joints(kind: RobotKind, position: Vec<f64>, seq: u64) -> Vec<u8> {
        let n = position.len();
        protocol::encode(&JointState {
            header: header(kind, seq),
            names: kind.description().joint_names(),
            position,
            velocity: vec![0.0; n],
            effort: vec![0.0; n],
        })
        .unwrap()
    }

    #[test]
    fn an_arm_gets_its_body_frames_and_path_once_per_rate() {
        let mut d = Deriver::default();
        let key = protocol::keys::telemetry("r", Stream::Joints);
        let first = d.derive(
            &key,
            &joints(RobotKind::Ur5, vec![0.0; 6], 1),
            1_000_000_000,
        );
        let topics: Vec<&str> = first.iter().map(|m| m.topic.as_str()).collect();
        assert_eq!(
            topics,
            ["derived/r/scene", "derived/r/frames", "derived/r/paths"]
        );
        assert!(first
            .iter()
            .all(|m| m.message_encoding == "protobuf" && m.schema.encoding == "protobuf"));
        let scene = fg::SceneUpdate::decode(first[0].payload.as_slice()).unwrap();
        // The cell, then one entity per drawn link, locked to its frame; the URDF's cylinders
        // as cylinders with the visual's colour.
        assert_eq!(scene.entities[0].id, "r/scene");
        let links: Vec<&fg::SceneEntity> = scene.entities[1..].iter().collect();
        assert!(links.len() >= 7, "{}", links.len());
        for e in &links {
            assert!(e.frame_locked && e.frame_id == e.id && e.id.starts_with("r/"));
        }
        let link1 = links.iter().find(|e| e.id == "r/link1").unwrap();
        assert_eq!(link1.cylinders.len(), 1);
        assert!((link1.cylinders[0].color.unwrap().b - 0.82).abs() < 1e-9);
        // Within a tenth of a second: nothing new; after it, frames again but no path (the
        // arm has not moved).
        assert!(d
            .derive(
                &key,
                &joints(RobotKind::Ur5, vec![0.0; 6], 2),
                1_050_000_000
            )
            .is_empty());
        let later = d.derive(
            &key,
            &joints(RobotKind::Ur5, vec![0.0; 6], 3),
            1_600_000_000,
        );
        assert_eq!(later.len(), 1);
        let frames = fg::FrameTransforms::decode(later[0].payload.as_slice()).unwrap();
        assert!(frames
            .transforms
            .iter()
            .any(|t| t.child_frame_id == "r/flange"));
    }

    #[test]
    fn events_alarms_and_estops_become_log_entries() {
        use fg::log::Level;
        let mut d = Deriver::default();
        let status = |estop: bool, faults: Vec<String>| {
            protocol::encode(&ControllerStatus {
                header: header(RobotKind::Jetcobot, 1),
                mode: protocol::messages::telemetry::ControllerMode::Auto,
                estop,
                estop_reason: estop.then(|| "test".into()),
                tick: 1,
                control_rate_hz: 100.0,
                trajectory: None,
                faults,
            })
            .unwrap()
        };
        let key = protocol::keys::telemetry("r", Stream::Status);
        let mut messages = Vec::new();
        for (estop, faults) in [
            (false, vec![]),
            (true, vec![]),
            (true, vec!["joint 2 over temperature".to_owned()]),
            (false, vec!["joint 2 over temperature".to_owned()]),
        ] {
            for m in d.derive(&key, &status(estop, faults), 5) {
                let log = fg::Log::decode(m.payload.as_slice()).unwrap();
                messages.push((log.level, log.message));
            }
        }
        let event = |severity: Severity| {
            protocol::encode(&Event {
                header: header(RobotKind::Jetcobot, 1),
                severity,
                code: protocol::codes::EventCode::GripperOvercurrent,
                message: "gripper at 61 mA".into(),
                tick: 1,
                subject: Some("gripper".into()),
            })
            .unwrap()
        };
        for key in [
            protocol::keys::telemetry("r", Stream::Events),
            protocol::keys::twin_alarms("r"),
        ] {
            for m in d.derive(&key, &event(Severity::Warning), 6) {
                assert_eq!(m.topic, "derived/r/log");
                let log = fg::Log::decode(m.payload.as_slice()).unwrap();
                messages.push((log.level, log.message));
            }
        }
        assert_eq!(
            messages,
            [
                (
                    Level::Error as i32,
                    "emergency stop engaged: test".to_owned()
                ),
                (
                    Level::Warning as i32,
                    "controller fault: joint 2 over temperature".to_owned()
                ),
                (Level::Info as i32, "emergency stop released".to_owned()),
                (
                    Level::Warning as i32,
                    "event gripper.overcurrent: gripper at 61 mA (gripper)".to_owned()
                ),
                (
                    Level::Error as i32,
                    "twin alarm gripper.overcurrent: gripper at 61 mA (gripper)".to_owned()
                ),
            ]
        );
    }
}
