//! The ROS 2 messages of the gateway, as serde structs whose fields follow the `.msg`
//! definitions in order (CDR encodes a struct as its fields in order, so the order is the
//! wire format). Units by REP-103 (SI, radians). Each type carries its `.msg` definition
//! ([`RosType::DEFINITION`]), from which [`schema_text`] builds the `ros2msg` schema of a
//! rosbag2 MCAP channel.

use serde::de::{self, SeqAccess, Visitor};
use serde::ser::SerializeTuple;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// A message's ROS 2 type: package, name and `.msg` definition.
pub trait RosType {
    /// The package (`sensor_msgs`).
    const PACKAGE: &'static str;
    /// The type's name (`JointState`).
    const NAME: &'static str;
    /// The `.msg` definition (fields only, comments and constants left out).
    const DEFINITION: &'static str;
    /// The definitions this one refers to, as `(package/Name, definition)`, each once.
    const DEPENDENCIES: &'static [(&'static str, &'static str)] = &[];

    /// `package/msg/Name`, the type's name in rosbag2 and in `ros2 topic info`.
    #[must_use]
    fn type_name() -> String {
        format!("{}/msg/{}", Self::PACKAGE, Self::NAME)
    }
}

/// The `ros2msg` schema text of `T`: its definition, then each dependency after a line of
/// 80 `=` and `MSG: package/Name` (the format of rosbag2's MCAP storage and of `mcap`'s
/// ROS 2 decoders).
#[must_use]
pub fn schema_text<T: RosType>() -> String {
    let mut s = T::DEFINITION.to_owned();
    for (name, def) in T::DEPENDENCIES {
        s.push('\n');
        s.push_str(&"=".repeat(80));
        s.push_str("\nMSG: ");
        s.push_str(name);
        s.push('\n');
        s.push_str(def);
    }
    s
}

/// A message as CDR, little endian, with its 4-byte encapsulation header (what DDS puts on
/// the wire and rosbag2 stores).
///
/// # Errors
/// The serializer's, for a value serde cannot encode (none of this module's types).
pub fn to_cdr<T: Serialize>(msg: &T) -> Result<Vec<u8>, cdr_encoding::Error> {
    let body = cdr_encoding::to_vec::<T, byteorder::LittleEndian>(msg)?;
    let mut out = Vec::with_capacity(body.len() + 4);
    out.extend_from_slice(&[0, 1, 0, 0]);
    out.extend_from_slice(&body);
    Ok(out)
}

const TIME: &str = "int32 sec\nuint32 nanosec";
const HEADER: &str = "builtin_interfaces/Time stamp\nstring frame_id";
const VECTOR3: &str = "float64 x\nfloat64 y\nfloat64 z";
const POINT: &str = "float64 x\nfloat64 y\nfloat64 z";
const QUATERNION: &str = "float64 x\nfloat64 y\nfloat64 z\nfloat64 w";
const POSE: &str = "geometry_msgs/Point position\ngeometry_msgs/Quaternion orientation";
const TWIST: &str = "geometry_msgs/Vector3 linear\ngeometry_msgs/Vector3 angular";
const TRANSFORM: &str = "geometry_msgs/Vector3 translation\ngeometry_msgs/Quaternion rotation";
const TRANSFORM_STAMPED: &str =
    "std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/Transform transform";
const KEY_VALUE: &str = "string key\nstring value";
const DIAGNOSTIC_STATUS: &str = "byte level\nstring name\nstring message\nstring hardware_id\ndiagnostic_msgs/KeyValue[] values";
const TRAJECTORY_POINT: &str = "float64[] positions\nfloat64[] velocities\nfloat64[] accelerations\nfloat64[] effort\nbuiltin_interfaces/Duration time_from_start";

/// `builtin_interfaces/Time` (and `Duration`, the same fields).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Time {
    /// Seconds since the Unix epoch.
    pub sec: i32,
    /// Nanoseconds within the second.
    pub nanosec: u32,
}

impl Time {
    /// The time of `ns` nanoseconds since the Unix epoch (seconds saturate at `i32::MAX`,
    /// in 2038, as ROS 2's own `Time` does).
    #[must_use]
    pub fn from_ns(ns: u64) -> Self {
        Self {
            sec: i32::try_from(ns / 1_000_000_000).unwrap_or(i32::MAX),
            nanosec: (ns % 1_000_000_000) as u32,
        }
    }

    /// As seconds (a duration's `time_from_start`).
    #[must_use]
    pub fn as_secs_f64(self) -> f64 {
        f64::from(self.sec) + f64::from(self.nanosec) * 1e-9
    }
}

/// `std_msgs/Header`.
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Header {
    /// When the data was taken.
    pub stamp: Time,
    /// The frame the data is in.
    pub frame_id: String,
}

/// `std_msgs/String`.
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct StdString {
    /// The text.
    pub data: String,
}

impl RosType for StdString {
    const PACKAGE: &'static str = "std_msgs";
    const NAME: &'static str = "String";
    const DEFINITION: &'static str = "string data";
}

/// `sensor_msgs/JointState`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct JointState {
    /// Stamp and frame.
    pub header: Header,
    /// Joint names, as in the URDF.
    pub name: Vec<String>,
    /// Positions, rad or m.
    pub position: Vec<f64>,
    /// Velocities, rad/s or m/s.
    pub velocity: Vec<f64>,
    /// Efforts, N m or N.
    pub effort: Vec<f64>,
}

impl RosType for JointState {
    const PACKAGE: &'static str = "sensor_msgs";
    const NAME: &'static str = "JointState";
    const DEFINITION: &'static str = "std_msgs/Header header\nstring[] name\nfloat64[] position\nfloat64[] velocity\nfloat64[] effort";
    const DEPENDENCIES: &'static [(&'static str, &'static str)] = &[
        ("std_msgs/Header", HEADER),
        ("builtin_interfaces/Time", TIME),
    ];
}

/// `geometry_msgs/Vector3` (and `Point`, the same fields).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Vector3 {
    /// x.
    pub x: f64,
    /// y.
    pub y: f64,
    /// z.
    pub z: f64,
}

/// `geometry_msgs/Quaternion`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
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

impl Quaternion {
    /// The rotation by `yaw` rad about z.
    #[must_use]
    pub fn yaw(yaw: f64) -> Self {
        let (s, c) = (yaw / 2.0).sin_cos();
        Self {
            x: 0.0,
            y: 0.0,
            z: s,
            w: c,
        }
    }

    /// No rotation.
    pub const IDENTITY: Self = Self {
        x: 0.0,
        y: 0.0,
        z: 0.0,
        w: 1.0,
    };
}

/// `geometry_msgs/Twist`.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Twist {
    /// m/s.
    pub linear: Vector3,
    /// rad/s.
    pub angular: Vector3,
}

impl RosType for Twist {
    const PACKAGE: &'static str = "geometry_msgs";
    const NAME: &'static str = "Twist";
    const DEFINITION: &'static str = TWIST;
    const DEPENDENCIES: &'static [(&'static str, &'static str)] =
        &[("geometry_msgs/Vector3", VECTOR3)];
}

/// `geometry_msgs/Pose`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Pose {
    /// m.
    pub position: Vector3,
    /// Orientation.
    pub orientation: Quaternion,
}

/// A 6x6 row-major covariance (`float64[36]`): a fixed array, no length on the wire.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Covariance(pub [f64; 36]);

impl Covariance {
    /// The diagonal `d` (x, y, z, rot x, rot y, rot z).
    #[must_use]
    pub fn diagonal(d: [f64; 6]) -> Self {
        let mut c = [0.0; 36];
        for (i, v) in d.into_iter().enumerate() {
            c[i * 7] = v;
        }
        Self(c)
    }
}

impl Serialize for Covariance {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut t = s.serialize_tuple(36)?;
        for v in &self.0 {
            t.serialize_element(v)?;
        }
        t.end()
    }
}

impl<'de> Deserialize<'de> for Covariance {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Covariance;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("36 float64")
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Covariance, A::Error> {
                let mut c = [0.0; 36];
                for (i, v) in c.iter_mut().enumerate() {
                    *v = seq
                        .next_element()?
                        .ok_or_else(|| de::Error::invalid_length(i, &self))?;
                }
                Ok(Covariance(c))
            }
        }
        d.deserialize_tuple(36, V)
    }
}

/// `geometry_msgs/PoseWithCovariance`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PoseWithCovariance {
    /// The pose.
    pub pose: Pose,
    /// Its covariance.
    pub covariance: Covariance,
}

/// `geometry_msgs/TwistWithCovariance`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TwistWithCovariance {
    /// The twist.
    pub twist: Twist,
    /// Its covariance.
    pub covariance: Covariance,
}

/// `nav_msgs/Odometry`: the pose in `header.frame_id` (`odom`), the twist in
/// `child_frame_id` (`base_link`), REP-105.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Odometry {
    /// Stamp and the pose's frame.
    pub header: Header,
    /// The twist's frame.
    pub child_frame_id: String,
    /// Pose.
    pub pose: PoseWithCovariance,
    /// Twist.
    pub twist: TwistWithCovariance,
}

impl RosType for Odometry {
    const PACKAGE: &'static str = "nav_msgs";
    const NAME: &'static str = "Odometry";
    const DEFINITION: &'static str = "std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/PoseWithCovariance pose\ngeometry_msgs/TwistWithCovariance twist";
    const DEPENDENCIES: &'static [(&'static str, &'static str)] = &[
        ("std_msgs/Header", HEADER),
        ("builtin_interfaces/Time", TIME),
        (
            "geometry_msgs/PoseWithCovariance",
            "geometry_msgs/Pose pose\nfloat64[36] covariance",
        ),
        ("geometry_msgs/Pose", POSE),
        ("geometry_msgs/Point", POINT),
        ("geometry_msgs/Quaternion", QUATERNION),
        (
            "geometry_msgs/TwistWithCovariance",
            "geometry_msgs/Twist twist\nfloat64[36] covariance",
        ),
        ("geometry_msgs/Twist", TWIST),
        ("geometry_msgs/Vector3", VECTOR3),
    ];
}

/// `geometry_msgs/Transform`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Transform {
    /// m.
    pub translation: Vector3,
    /// Rotation.
    pub rotation: Quaternion,
}

/// `geometry_msgs/TransformStamped`: `child_frame_id` in `header.frame_id`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TransformStamped {
    /// Stamp and parent frame.
    pub header: Header,
    /// Child frame.
    pub child_frame_id: String,
    /// The child's pose in the parent.
    pub transform: Transform,
}

/// `tf2_msgs/TFMessage`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct TfMessage {
    /// The transforms.
    pub transforms: Vec<TransformStamped>,
}

impl RosType for TfMessage {
    const PACKAGE: &'static str = "tf2_msgs";
    const NAME: &'static str = "TFMessage";
    const DEFINITION: &'static str = "geometry_msgs/TransformStamped[] transforms";
    const DEPENDENCIES: &'static [(&'static str, &'static str)] = &[
        ("geometry_msgs/TransformStamped", TRANSFORM_STAMPED),
        ("std_msgs/Header", HEADER),
        ("builtin_interfaces/Time", TIME),
        ("geometry_msgs/Transform", TRANSFORM),
        ("geometry_msgs/Vector3", VECTOR3),
        ("geometry_msgs/Quaternion", QUATERNION),
    ];
}

/// `diagnostic_msgs/KeyValue`.
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct KeyValue {
    /// Key.
    pub key: String,
    /// Value.
    pub value: String,
}

/// `diagnostic_msgs/DiagnosticStatus`.
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct DiagnosticStatus {
    /// [`DiagnosticStatus::OK`], `WARN`, `ERROR` or `STALE`.
    pub level: u8,
    /// What is reported on (`twinmesh/<robot>`).
    pub name: String,
    /// The text.
    pub message: String,
    /// The robot id.
    pub hardware_id: String,
    /// Details (the event's code, tick, subject).
    pub values: Vec<KeyValue>,
}

impl DiagnosticStatus {
    /// Level OK.
    pub const OK: u8 = 0;
    /// Level WARN.
    pub const WARN: u8 = 1;
    /// Level ERROR.
    pub const ERROR: u8 = 2;
    /// Level STALE.
    pub const STALE: u8 = 3;
}

/// `diagnostic_msgs/DiagnosticArray`.
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct DiagnosticArray {
    /// Stamp.
    pub header: Header,
    /// Statuses.
    pub status: Vec<DiagnosticStatus>,
}

impl RosType for DiagnosticArray {
    const PACKAGE: &'static str = "diagnostic_msgs";
    const NAME: &'static str = "DiagnosticArray";
    const DEFINITION: &'static str =
        "std_msgs/Header header\ndiagnostic_msgs/DiagnosticStatus[] status";
    const DEPENDENCIES: &'static [(&'static str, &'static str)] = &[
        ("std_msgs/Header", HEADER),
        ("builtin_interfaces/Time", TIME),
        ("diagnostic_msgs/DiagnosticStatus", DIAGNOSTIC_STATUS),
        ("diagnostic_msgs/KeyValue", KEY_VALUE),
    ];
}

/// `trajectory_msgs/JointTrajectoryPoint`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct JointTrajectoryPoint {
    /// rad or m.
    pub positions: Vec<f64>,
    /// rad/s or m/s (empty or one per joint).
    pub velocities: Vec<f64>,
    /// rad/s² or m/s² (ignored).
    pub accelerations: Vec<f64>,
    /// N m or N (ignored).
    pub effort: Vec<f64>,
    /// After the trajectory's start.
    pub time_from_start: Time,
}

/// `trajectory_msgs/JointTrajectory`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct JointTrajectory {
    /// Stamp (the start; zero means now).
    pub header: Header,
    /// The joints the points' values are for.
    pub joint_names: Vec<String>,
    /// The points.
    pub points: Vec<JointTrajectoryPoint>,
}

impl RosType for JointTrajectory {
    const PACKAGE: &'static str = "trajectory_msgs";
    const NAME: &'static str = "JointTrajectory";
    const DEFINITION: &'static str = "std_msgs/Header header\nstring[] joint_names\ntrajectory_msgs/JointTrajectoryPoint[] points";
    const DEPENDENCIES: &'static [(&'static str, &'static str)] = &[
        ("std_msgs/Header", HEADER),
        ("builtin_interfaces/Time", TIME),
        ("trajectory_msgs/JointTrajectoryPoint", TRAJECTORY_POINT),
        ("builtin_interfaces/Duration", TIME),
    ];
}

/// `std_srvs/Trigger`'s request: an empty structure, which ROS 2's IDL gives one `uint8`
/// member so that it has a size.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct TriggerRequest {
    /// Always 0.
    pub structure_needs_at_least_one_member: u8,
}

/// `std_srvs/Trigger`'s response.
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct TriggerResponse {
    /// Whether the e-stop was sent.
    pub success: bool,
    /// What happened.
    pub message: String,
}

macro_rules! ros2_message {
    ($($t:ty),*) => {
        $(impl ros2_client::Message for $t {})*
    };
}
ros2_message!(
    StdString,
    JointState,
    Twist,
    Odometry,
    TfMessage,
    DiagnosticArray,
    JointTrajectory,
    TriggerRequest,
    TriggerResponse
);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stamps_split_into_seconds_and_nanoseconds() {
        assert_eq!(
            Time::from_ns(1_797_000_000_123_456_789),
            Time {
                sec: 1_797_000_000,
                nanosec: 123_456_789
            }
        );
        // After 2038 the seconds saturate.
        assert_eq!(Time::from_ns(3_000_000_000_000_000_000).sec, i32::MAX);
        assert_eq!(
            Time::from_ns(1_700_000_000_000_000_005),
            Time {
                sec: 1_700_000_000,
                nanosec: 5
            }
        );
    }

    #[test]
    fn cdr_of_a_joint_state_is_the_wire_layout() {
        let js = JointState {
            header: Header {
                stamp: Time { sec: 1, nanosec: 2 },
                frame_id: String::new(),
            },
            name: vec!["j1".into()],
            position: vec![0.5],
            velocity: vec![],
            effort: vec![],
        };
        let b = to_cdr(&js).unwrap();
        // Encapsulation CDR_LE, sec, nanosec, "" (length 1 with its NUL), padding to 4, one
        // name "j1\0" and its padding, one position (the float64 falls on 8 from the body's
        // start, no padding), two empty sequences.
        let mut want = vec![0, 1, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0];
        want.extend([1, 0, 0, 0, 3, 0, 0, 0, b'j', b'1', 0, 0]);
        want.extend([1, 0, 0, 0]);
        want.extend(0.5f64.to_le_bytes());
        want.extend([0, 0, 0, 0, 0, 0, 0, 0]);
        assert_eq!(b, want);
    }

    #[test]
    fn covariance_is_a_fixed_array_of_36() {
        let c = Covariance::diagonal([1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
        assert_eq!(
            (c.0[0].to_bits(), c.0[35].to_bits()),
            (1f64.to_bits(), 6f64.to_bits())
        );
        let b = cdr_encoding::to_vec::<_, byteorder::LittleEndian>(&c).unwrap();
        assert_eq!(b.len(), 36 * 8, "no length prefix");
        let (back, _) =
            cdr_encoding::from_bytes::<Covariance, byteorder::LittleEndian>(&b).unwrap();
        assert_eq!(back, c);
    }

    #[test]
    fn schemas_name_every_dependency_once() {
        let s = schema_text::<Odometry>();
        assert!(s.starts_with("std_msgs/Header header\n"));
        for dep in [
            "std_msgs/Header",
            "geometry_msgs/Pose",
            "geometry_msgs/Vector3",
        ] {
            assert_eq!(s.matches(&format!("MSG: {dep}\n")).count(), 1, "{dep}");
        }
        assert_eq!(Odometry::type_name(), "nav_msgs/msg/Odometry");
    }
}
