//! Between the twin's documents and ROS 2 messages, both ways, with no I/O.
//!
//! Frames (REP-105, one tf tree for the fleet): every robot's frames are its URDF links
//! prefixed by its namespace (`jetcobot_1/base_link`, what `robot_state_publisher` makes with
//! `frame_prefix: jetcobot_1/`); an arm's `base_link` is fixed in `world` (each robot's cell
//! is its own world, so an arm's base sits at the origin); a mobile robot's `odom` is fixed in
//! `world` at the origin of its floor and its `base_link` moves in `odom` by the twin's own
//! pose estimate.

use protocol::messages::command::{CommandHeader, TrajectoryPoint};
use protocol::messages::telemetry::{Event, Severity};
use protocol::messages::twin::TwinState;
use protocol::RobotKind;

use crate::msgs::{
    Covariance, DiagnosticArray, DiagnosticStatus, Header, JointState, JointTrajectory, KeyValue,
    Odometry, Pose, PoseWithCovariance, Quaternion, Time, Transform, TransformStamped, Twist,
    TwistWithCovariance, Vector3,
};

/// The tf frame of `link` of the robot in namespace `ns` (`/jetcobot_1`, `base_link` ->
/// `jetcobot_1/base_link`).
#[must_use]
pub fn frame(ns: &str, link: &str) -> String {
    format!("{}/{link}", ns.trim_start_matches('/'))
}

/// The fixed frame every robot hangs from.
pub const WORLD: &str = "world";

/// The mirrored joints as `sensor_msgs/JointState`, stamped with the telemetry's emission.
#[must_use]
pub fn joint_state(state: &TwinState) -> JointState {
    JointState {
        header: Header {
            stamp: Time::from_ns(state.last_stamp_ns),
            frame_id: String::new(),
        },
        name: state.joints.names.clone(),
        position: state.joints.position.clone(),
        velocity: state.joints.velocity.clone(),
        effort: state.joints.effort.clone(),
    }
}

/// A mobile robot's odometry: the twin's pose estimate (the reported pose until it has one)
/// in `<ns>/odom`, the mirrored body twist in `<ns>/base_link`; `None` for an arm or a base
/// not yet mirrored. The covariance is the twin's localisation uncertainty when it states
/// one (position; heading), else unknown (-1 on the diagonal's first element, ROS's mark).
#[must_use]
pub fn odometry(ns: &str, state: &TwinState) -> Option<Odometry> {
    let pose = state.twin_pose.or(state.pose)?;
    let twist = state.twist.unwrap_or_default();
    let mut cov = Covariance::diagonal([0.0; 6]);
    if let Some(l) = &state.localisation {
        let sp = l.sigma_xy_m;
        let sh = l.sigma_heading_rad;
        cov = Covariance::diagonal([sp * sp, sp * sp, 0.0, 0.0, 0.0, sh * sh]);
    } else {
        cov.0[0] = -1.0;
    }
    Some(Odometry {
        header: Header {
            stamp: Time::from_ns(state.last_stamp_ns),
            frame_id: frame(ns, "odom"),
        },
        child_frame_id: frame(ns, "base_link"),
        pose: PoseWithCovariance {
            pose: Pose {
                position: Vector3 {
                    x: pose.x,
                    y: pose.y,
                    z: 0.0,
                },
                orientation: Quaternion::yaw(pose.heading),
            },
            covariance: cov,
        },
        twist: TwistWithCovariance {
            twist: Twist {
                linear: Vector3 {
                    x: twist.linear,
                    ..Vector3::default()
                },
                angular: Vector3 {
                    z: twist.angular,
                    ..Vector3::default()
                },
            },
            covariance: Covariance::diagonal([0.0; 6]),
        },
    })
}

/// What a robot's mirrored state is in ROS 2 at one instant.
#[derive(Debug, Clone, PartialEq)]
pub struct Snapshot {
    /// `/<ns>/joint_states`.
    pub joint_state: JointState,
    /// `/<ns>/odom` and its `/tf` transform (mobile robots with a pose).
    pub odom: Option<(Odometry, TransformStamped)>,
}

/// The ROS 2 messages of `state` for the robot in namespace `ns`.
#[must_use]
pub fn snapshot(ns: &str, state: &TwinState) -> Snapshot {
    Snapshot {
        joint_state: joint_state(state),
        odom: odometry(ns, state).map(|o| {
            let tf = odom_transform(&o);
            (o, tf)
        }),
    }
}

/// The odometry's pose as the dynamic `odom` -> `base_link` transform.
#[must_use]
pub fn odom_transform(odom: &Odometry) -> TransformStamped {
    TransformStamped {
        header: odom.header.clone(),
        child_frame_id: odom.child_frame_id.clone(),
        transform: Transform {
            translation: odom.pose.pose.position,
            rotation: odom.pose.pose.orientation,
        },
    }
}

/// The static transform that hangs a robot of `kind` in `world`: an arm's `base_link`, a
/// mobile robot's `odom`, both at the origin.
#[must_use]
pub fn static_transform(ns: &str, kind: RobotKind, stamp_ns: u64) -> TransformStamped {
    let child = if kind.description().is_mobile() {
        "odom"
    } else {
        "base_link"
    };
    TransformStamped {
        header: Header {
            stamp: Time::from_ns(stamp_ns),
            frame_id: WORLD.into(),
        },
        child_frame_id: frame(ns, child),
        transform: Transform {
            translation: Vector3::default(),
            rotation: Quaternion::IDENTITY,
        },
    }
}

/// Where a diagnostic came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Source {
    /// The robot's controller (its events stream).
    Controller,
    /// The twin (its alarms: interlocks, diagnosed faults).
    Twin,
    /// The gateway itself (a refused command).
    Gateway,
}

impl Source {
    fn as_str(self) -> &'static str {
        match self {
            Source::Controller => "controller",
            Source::Twin => "twin",
            Source::Gateway => "ros2-gateway",
        }
    }
}

/// A diagnostic status about `robot`.
#[must_use]
pub fn status(
    robot: &str,
    level: u8,
    message: String,
    source: Source,
    values: Vec<KeyValue>,
) -> DiagnosticStatus {
    let mut all = vec![KeyValue {
        key: "source".into(),
        value: source.as_str().into(),
    }];
    all.extend(values);
    DiagnosticStatus {
        level,
        name: format!("twinmesh/{robot}"),
        message,
        hardware_id: robot.into(),
        values: all,
    }
}

/// One status as the `/diagnostics` message, stamped `now_ns`.
#[must_use]
pub fn diagnostics(status: DiagnosticStatus, now_ns: u64) -> DiagnosticArray {
    DiagnosticArray {
        header: Header {
            stamp: Time::from_ns(now_ns),
            frame_id: String::new(),
        },
        status: vec![status],
    }
}

/// A controller event or twin alarm as a diagnostic status: info is OK, a warning WARN, an
/// alarm ERROR; the code, tick and subject are its values.
#[must_use]
pub fn event_status(event: &Event, source: Source) -> DiagnosticStatus {
    let level = match event.severity {
        Severity::Info => DiagnosticStatus::OK,
        Severity::Warning => DiagnosticStatus::WARN,
        Severity::Alarm => DiagnosticStatus::ERROR,
    };
    let mut values = vec![
        KeyValue {
            key: "code".into(),
            value: event.code.to_string(),
        },
        KeyValue {
            key: "tick".into(),
            value: event.tick.to_string(),
        },
    ];
    if let Some(s) = &event.subject {
        values.push(KeyValue {
            key: "subject".into(),
            value: s.clone(),
        });
    }
    status(
        &event.header.robot,
        level,
        format!("{}: {}", event.code, event.message),
        source,
        values,
    )
}

/// A `cmd_vel` as the twist a differential drive takes (forward speed, yaw rate); the other
/// four components must be zero, the two taken finite.
///
/// # Errors
/// Which component is wrong.
pub fn drive_twist(t: &Twist) -> Result<(f64, f64), String> {
    let (v, w) = (t.linear.x, t.angular.z);
    if !(v.is_finite() && w.is_finite()) {
        return Err(format!(
            "linear.x {v} and angular.z {w} must be finite numbers"
        ));
    }
    for (name, c) in [
        ("linear.y", t.linear.y),
        ("linear.z", t.linear.z),
        ("angular.x", t.angular.x),
        ("angular.y", t.angular.y),
    ] {
        if c != 0.0 {
            return Err(format!(
                "{name} is {c}: a differential drive takes only linear.x and angular.z"
            ));
        }
    }
    Ok((v, w))
}

/// A ROS joint trajectory as the twin's, for a robot of `kind`: every joint of the robot
/// named once (any order; reordered to the description's), positions (and velocities, when
/// given) one per joint, times from start increasing. Accelerations and efforts are ignored.
///
/// # Errors
/// What is wrong, naming the joint or point.
pub fn trajectory(
    kind: RobotKind,
    msg: &JointTrajectory,
    id: String,
    issuer: &str,
) -> Result<protocol::messages::command::JointTrajectory, String> {
    let names = kind.description().joint_names();
    let mut order = Vec::with_capacity(names.len());
    for n in &names {
        let i = msg
            .joint_names
            .iter()
            .position(|m| m == n)
            .ok_or_else(|| format!("joint `{n}` of the {kind} is missing from joint_names"))?;
        order.push(i);
    }
    if let Some(extra) = msg.joint_names.iter().find(|m| !names.contains(m)) {
        return Err(format!(
            "joint `{extra}` is not a joint of the {kind} (its joints: {})",
            names.join(", ")
        ));
    }
    if msg.joint_names.len() != names.len() {
        return Err("joint_names names a joint twice".into());
    }
    if msg.points.is_empty() {
        return Err("the trajectory has no points".into());
    }
    let n = msg.joint_names.len();
    let mut points = Vec::with_capacity(msg.points.len());
    for (k, p) in msg.points.iter().enumerate() {
        if p.positions.len() != n {
            return Err(format!(
                "point {k} has {} positions for {n} joints",
                p.positions.len()
            ));
        }
        if !(p.velocities.is_empty() || p.velocities.len() == n) {
            return Err(format!(
                "point {k} has {} velocities for {n} joints",
                p.velocities.len()
            ));
        }
        if p.positions
            .iter()
            .chain(&p.velocities)
            .any(|v| !v.is_finite())
        {
            return Err(format!("point {k} has a value that is not a finite number"));
        }
        points.push(TrajectoryPoint {
            time_from_start_s: p.time_from_start.as_secs_f64(),
            positions: order.iter().map(|&i| p.positions[i]).collect(),
            velocities: if p.velocities.is_empty() {
                Vec::new()
            } else {
                order.iter().map(|&i| p.velocities[i]).collect()
            },
        });
    }
    let doc = protocol::messages::command::JointTrajectory {
        header: CommandHeader::now(issuer),
        id,
        joint_names: names,
        points,
    };
    protocol::Document::validate(&doc)?;
    Ok(doc)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::msgs::JointTrajectoryPoint;

    fn point(t: f64, q: Vec<f64>) -> JointTrajectoryPoint {
        JointTrajectoryPoint {
            positions: q,
            time_from_start: Time {
                sec: t.trunc() as i32,
                nanosec: (t.fract() * 1e9) as u32,
            },
            ..JointTrajectoryPoint::default()
        }
    }

    #[test]
    fn a_trajectory_in_any_joint_order_is_reordered_to_the_description() {
        let names = RobotKind::Jetcobot.description().joint_names();
        let mut shuffled = names.clone();
        shuffled.reverse();
        let msg = JointTrajectory {
            joint_names: shuffled,
            points: vec![
                point(0.0, vec![0.0; 6]),
                point(1.5, vec![6.0, 5.0, 4.0, 3.0, 2.0, 1.0]),
            ],
            ..JointTrajectory::default()
        };
        let t = trajectory(RobotKind::Jetcobot, &msg, "t1".into(), "test").unwrap();
        assert_eq!(t.joint_names, names);
        assert_eq!(t.points[1].positions, vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
        assert!((t.points[1].time_from_start_s - 1.5).abs() < 1e-9);
    }

    #[test]
    fn a_bad_trajectory_is_refused_by_name() {
        let names = RobotKind::Jetcobot.description().joint_names();
        let ok = JointTrajectory {
            joint_names: names.clone(),
            points: vec![point(1.0, vec![0.0; 6])],
            ..JointTrajectory::default()
        };
        let mut missing = ok.clone();
        missing.joint_names[2] = "elbow".into();
        let e = trajectory(RobotKind::Jetcobot, &missing, "x".into(), "t").unwrap_err();
        assert!(e.contains(&format!("joint `{}`", names[2])), "{e}");
        let mut short = ok.clone();
        short.points[0].positions.pop();
        let e = trajectory(RobotKind::Jetcobot, &short, "x".into(), "t").unwrap_err();
        assert!(e.contains("point 0 has 5 positions"), "{e}");
        let mut nan = ok.clone();
        nan.points[0].positions[0] = f64::NAN;
        assert!(trajectory(RobotKind::Jetcobot, &nan, "x".into(), "t").is_err());
        let mut back = ok;
        back.points.push(point(0.5, vec![0.0; 6]));
        assert!(trajectory(RobotKind::Jetcobot, &back, "x".into(), "t").is_err());
    }

    #[test]
    fn cmd_vel_takes_forward_speed_and_yaw_rate_only() {
        let mut t = Twist::default();
        t.linear.x = 0.3;
        t.angular.z = -0.2;
        assert_eq!(drive_twist(&t), Ok((0.3, -0.2)));
        t.linear.y = 0.1;
        assert!(drive_twist(&t).unwrap_err().contains("linear.y"));
        t.linear.y = 0.0;
        t.angular.z = f64::INFINITY;
        assert!(drive_twist(&t).is_err());
    }

    #[test]
    fn frames_are_prefixed_by_namespace() {
        assert_eq!(frame("/jackal_1", "odom"), "jackal_1/odom");
        let s = static_transform("/jackal_1", RobotKind::Jackal, 0);
        assert_eq!(
            (s.header.frame_id.as_str(), s.child_frame_id.as_str()),
            ("world", "jackal_1/odom")
        );
        let s = static_transform("/jetcobot_1", RobotKind::Jetcobot, 0);
        assert_eq!(s.child_frame_id, "jetcobot_1/base_link");
    }
}
