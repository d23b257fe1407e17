//! The mapping file of a ROS 2 robot (`edge-agent --source ros2 --mapping <file>`): TOML that
//! names the robot, its kind and its ROS 2 topics; every error names its line and field.
//!
//! ```toml
//! robot = "rosbot-1"          # the Twinmesh robot id
//! kind = "jackal"             # its kind: the twin's model of it
//! source = "ros2"
//! domain = 0                  # ROS_DOMAIN_ID (default 0)
//! networks = ["127.0.0.1"]    # the interfaces DDS uses (default: every interface)
//! stale_s = 1.0               # topics silent this long: the robot is offline (default 1)
//!
//! [topics]
//! joint_states = "/rosbot_1/joint_states"   # sensor_msgs/JointState, always
//! odom = "/rosbot_1/odom"                   # nav_msgs/Odometry, a mobile robot
//! cmd_vel = "/rosbot_1/cmd_vel"             # geometry_msgs/Twist, a mobile robot
//! joint_trajectory = "/arm/joint_trajectory" # trajectory_msgs/JointTrajectory, an arm
//! ```

use std::net::IpAddr;

use protocol::toml_text::line_of;
use protocol::RobotKind;
use serde::Deserialize;
use toml::Spanned;

use crate::bridge::mapping::MappingError;

/// A checked ROS 2 mapping.
#[derive(Debug, Clone, PartialEq)]
pub struct Ros2Mapping {
    /// Robot id.
    pub robot: String,
    /// Kind.
    pub kind: RobotKind,
    /// Domain and interfaces.
    pub dds: ros2_gateway::DdsConfig,
    /// Silence after which the robot is offline, s.
    pub stale_s: f64,
    /// The robot's topics.
    pub topics: Topics,
}

/// The robot's topics, each as (namespace, name): `/rosbot_1/odom` is `("/rosbot_1", "odom")`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Topics {
    /// `sensor_msgs/JointState` in.
    pub joint_states: (String, String),
    /// `nav_msgs/Odometry` in (mobile robots).
    pub odom: Option<(String, String)>,
    /// `geometry_msgs/Twist` out (mobile robots).
    pub cmd_vel: Option<(String, String)>,
    /// `trajectory_msgs/JointTrajectory` out (arms).
    pub joint_trajectory: Option<(String, String)>,
}

// The user guide's reference page (`docs/src/reference/mapping.md`) is generated from these
// structs' fields and doc comments (`file_schema`).
/// A ROS 2 mapping file (TOML): the robot, its DDS domain and its topics.
#[derive(Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
struct RawFile {
    /// The Twinmesh robot id the bridge publishes as.
    #[schemars(with = "String")]
    robot: Spanned<String>,
    /// Its kind (`wiring7`, `jackal`, `jetcobot`, `ur5`): the twin's model of it; its joints
    /// are matched by name in `joint_states`.
    #[schemars(with = "String")]
    kind: Spanned<String>,
    /// `ros2`; must match `--source`.
    #[schemars(with = "String")]
    source: Spanned<String>,
    /// The ROS 2 domain (`ROS_DOMAIN_ID`), 0-232. Default 0.
    #[schemars(with = "Option<i64>")]
    domain: Option<Spanned<i64>>,
    /// The interfaces' addresses DDS uses, e.g. `["127.0.0.1"]`. Default: every interface.
    #[schemars(with = "Option<Vec<String>>")]
    networks: Option<Spanned<Vec<String>>>,
    /// The robot is offline when its topics are silent this long, s. Default 1.
    #[schemars(with = "Option<f64>")]
    stale_s: Option<Spanned<f64>>,
    /// The robot's topics.
    #[schemars(with = "RawTopics")]
    topics: Spanned<RawTopics>,
}

/// The `[topics]` table: absolute ROS 2 topic names.
#[derive(Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
struct RawTopics {
    /// `sensor_msgs/JointState` in: the robot's joints (required).
    #[schemars(with = "Option<String>")]
    joint_states: Option<Spanned<String>>,
    /// `nav_msgs/Odometry` in: a mobile robot's pose and twist (required for one, refused
    /// for an arm).
    #[schemars(with = "Option<String>")]
    odom: Option<Spanned<String>>,
    /// `geometry_msgs/Twist` out: a mobile robot's velocity commands (required for one,
    /// refused for an arm).
    #[schemars(with = "Option<String>")]
    cmd_vel: Option<Spanned<String>>,
    /// `trajectory_msgs/JointTrajectory` out: an arm's trajectories (required for one,
    /// refused for a mobile robot).
    #[schemars(with = "Option<String>")]
    joint_trajectory: Option<Spanned<String>>,
}

/// The JSON Schema of a ROS 2 mapping file's fields, as the parser takes them.
#[must_use]
pub fn file_schema() -> schemars::Schema {
    schemars::schema_for!(RawFile)
}

fn err<T>(
    text: &str,
    at: std::ops::Range<usize>,
    field: &str,
    message: impl Into<String>,
) -> Result<T, MappingError> {
    Err(MappingError {
        line: line_of(text, at.start),
        field: field.to_owned(),
        message: message.into(),
    })
}

/// A ROS 2 topic name, split into namespace and name: absolute, tokens of letters, digits
/// and `_`, none starting with a digit or holding `__`.
///
/// # Errors
/// What is wrong with it.
pub fn topic_name(name: &str) -> Result<(String, String), String> {
    let Some(rest) = name.strip_prefix('/') else {
        return Err(format!(
            "`{name}` is not an absolute ROS 2 name (start it with /)"
        ));
    };
    let tokens: Vec<&str> = rest.split('/').collect();
    for t in &tokens {
        if t.is_empty()
            || !t.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
            || t.starts_with(|c: char| c.is_ascii_digit())
            || t.contains("__")
        {
            return Err(format!(
                "`{name}`: `{t}` is not a ROS 2 name token (letters, digits and _, not \
                 starting with a digit, no __)"
            ));
        }
    }
    let (ns, base) = tokens.split_at(tokens.len() - 1);
    Ok((format!("/{}", ns.join("/")), base[0].to_owned()))
}

/// Parses and checks a ROS 2 mapping file.
///
/// # Errors
/// The first problem, with its line and field.
pub fn parse(text: &str) -> Result<Ros2Mapping, MappingError> {
    let raw: RawFile =
        toml::from_str(text).map_err(|e| crate::bridge::mapping::parse::toml_error(text, &e))?;
    if let Err(e) = protocol::keys::validate_robot_id(raw.robot.get_ref()) {
        return err(text, raw.robot.span(), "robot", e.to_string());
    }
    let kind: RobotKind = match raw.kind.get_ref().parse() {
        Ok(k) => k,
        Err(e) => return err(text, raw.kind.span(), "kind", format!("{e}")),
    };
    if raw.source.get_ref() != "ros2" {
        return err(
            text,
            raw.source.span(),
            "source",
            format!(
                "`{}`: a ROS 2 mapping's source is ros2 (Modbus and OPC UA mappings go with \
                 --source modbus|opcua)",
                raw.source.get_ref()
            ),
        );
    }
    let (dds, stale_s) = dds_part(text, &raw)?;
    let topics = topics_part(text, &raw, kind)?;
    Ok(Ros2Mapping {
        robot: raw.robot.into_inner(),
        kind,
        dds,
        stale_s,
        topics,
    })
}

/// The file's DDS part: domain, interfaces, staleness.
fn dds_part(text: &str, raw: &RawFile) -> Result<(ros2_gateway::DdsConfig, f64), MappingError> {
    let domain = match &raw.domain {
        None => 0,
        Some(d) => match u16::try_from(*d.get_ref()) {
            Ok(v) if v <= ros2_gateway::dds::MAX_DOMAIN => v,
            _ => {
                return err(
                    text,
                    d.span(),
                    "domain",
                    format!(
                        "{} is out of range 0-{}",
                        d.get_ref(),
                        ros2_gateway::dds::MAX_DOMAIN
                    ),
                )
            }
        },
    };
    let mut networks = Vec::new();
    if let Some(n) = &raw.networks {
        for (i, a) in n.get_ref().iter().enumerate() {
            match a.parse::<IpAddr>() {
                Ok(ip) => networks.push(ip),
                Err(e) => {
                    return err(
                        text,
                        n.span(),
                        &format!("networks[{i}]"),
                        format!("`{a}` is not an IP address: {e}"),
                    )
                }
            }
        }
    }
    let stale_s = match &raw.stale_s {
        None => 1.0,
        Some(s) if s.get_ref().is_finite() && *s.get_ref() > 0.0 => *s.get_ref(),
        Some(s) => {
            return err(
                text,
                s.span(),
                "stale_s",
                "must be a positive number of seconds",
            )
        }
    };
    Ok((ros2_gateway::DdsConfig { domain, networks }, stale_s))
}

/// The file's topics, checked against what a robot of `kind` has.
fn topics_part(text: &str, raw: &RawFile, kind: RobotKind) -> Result<Topics, MappingError> {
    let t = raw.topics.get_ref();
    let name = |field: &str,
                v: &Option<Spanned<String>>|
     -> Result<Option<(String, String)>, MappingError> {
        match v {
            None => Ok(None),
            Some(s) => match topic_name(s.get_ref()) {
                Ok(n) => Ok(Some(n)),
                Err(m) => err(text, s.span(), &format!("topics.{field}"), m),
            },
        }
    };
    let Some(joint_states) = name("joint_states", &t.joint_states)? else {
        return err(
            text,
            raw.topics.span(),
            "topics.joint_states",
            "missing: every robot publishes its joint states (sensor_msgs/JointState)",
        );
    };
    let topics = Topics {
        joint_states,
        odom: name("odom", &t.odom)?,
        cmd_vel: name("cmd_vel", &t.cmd_vel)?,
        joint_trajectory: name("joint_trajectory", &t.joint_trajectory)?,
    };
    let mobile = kind.description().is_mobile();
    let want = |field: &str, present: bool, needed: bool, what: &str| -> Result<(), MappingError> {
        match (present, needed) {
            (false, true) => err(
                text,
                raw.topics.span(),
                &format!("topics.{field}"),
                format!("missing: a {kind} needs its {what}"),
            ),
            (true, false) => err(
                text,
                raw.topics.span(),
                &format!("topics.{field}"),
                format!(
                    "a {kind} has no {what} ({})",
                    if mobile {
                        "a mobile robot takes cmd_vel"
                    } else {
                        "an arm takes joint_trajectory"
                    }
                ),
            ),
            _ => Ok(()),
        }
    };
    want(
        "odom",
        topics.odom.is_some(),
        mobile,
        "odometry (nav_msgs/Odometry)",
    )?;
    want(
        "cmd_vel",
        topics.cmd_vel.is_some(),
        mobile,
        "cmd_vel (geometry_msgs/Twist)",
    )?;
    want(
        "joint_trajectory",
        topics.joint_trajectory.is_some(),
        !mobile,
        "joint_trajectory (trajectory_msgs/JointTrajectory)",
    )?;
    Ok(topics)
}

#[cfg(test)]
mod tests {
    use super::*;

    const JACKAL: &str = r#"robot = "rosbot-1"
kind = "jackal"
source = "ros2"
networks = ["127.0.0.1"]

[topics]
joint_states = "/rosbot_1/joint_states"
odom = "/rosbot_1/odom"
cmd_vel = "/rosbot_1/cmd_vel"
"#;

    #[test]
    fn a_mobile_robots_file_parses() {
        let m = parse(JACKAL).unwrap();
        assert_eq!(m.robot, "rosbot-1");
        assert_eq!(m.kind, RobotKind::Jackal);
        assert_eq!(m.topics.odom, Some(("/rosbot_1".into(), "odom".into())));
        assert_eq!(m.dds.networks, vec![IpAddr::from([127, 0, 0, 1])]);
        assert!((m.stale_s - 1.0).abs() < 1e-12);
        assert_eq!(topic_name("/tf"), Ok(("/".into(), "tf".into())));
    }

    #[test]
    fn broken_files_are_refused_by_line_and_field() {
        let cases = [
            (JACKAL.replace("\"jackal\"", "\"rover\""), 2, "kind"),
            (JACKAL.replace("\"ros2\"", "\"dds\""), 3, "source"),
            (
                JACKAL.replace("/rosbot_1/odom", "rosbot_1/odom"),
                8,
                "topics.odom",
            ),
            (
                JACKAL.replace("/rosbot_1/cmd_vel", "/rosbot_1/2cmd"),
                9,
                "topics.cmd_vel",
            ),
            (JACKAL.replace("127.0.0.1", "localhost"), 4, "networks[0]"),
            (
                JACKAL.replace("cmd_vel = \"/rosbot_1/cmd_vel\"\n", ""),
                6,
                "topics.cmd_vel",
            ),
            (
                JACKAL.replace("cmd_vel =", "joint_trajectory = \"/a/b\"\ncmd_vel ="),
                6,
                "topics.joint_trajectory",
            ),
            (
                JACKAL.replace("networks", "stale_s = -1\nnetworks"),
                4,
                "stale_s",
            ),
            (
                JACKAL.replace("networks", "colour = 1\nnetworks"),
                4,
                "colour",
            ),
        ];
        for (text, line, field) in cases {
            let e = parse(&text).unwrap_err();
            assert_eq!((e.line, e.field.as_str()), (line, field), "{e}\n{text}");
        }
    }
}
