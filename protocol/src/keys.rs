//! Every Zenoh key expression of Twinmesh, built by one function each.
//!
//! ```text
//! fleet/<robot>/telemetry/<stream>    robot -> mesh   JointState, GripperState, DriveState,
//!                                                     ControllerStatus, Event
//! fleet/<robot>/cmd/<command>         twin -> robot   JointTrajectory, TwistCommand,
//!                                                     GripperCommand, EStop, ModeCommand
//! fleet/<robot>/alive                 liveliness token of a robot's edge agent
//! twin/<robot>/state                  queryable: TwinState (a get on twin/*/state answers
//!                                     once per robot)
//! twin/<robot>/fk                     queryable: FkRequest (query payload) -> FkReply
//! twin/<robot>/ik                     queryable: IkRequest (query payload) -> IkReply
//! twin/<robot>/plan                   queryable: PlanRequest (query payload) -> PlanReply
//! twin/<robot>/rehearse               queryable: RehearseRequest -> RehearseReply (simulation
//!                                     mode: the trajectory stepped on the virtual robot)
//! twin/<robot>/execute                queryable: ExecuteRequest -> ExecuteReply (plan,
//!                                     rehearse, dispatch, wait for completion, compare)
//! twin/<robot>/alarms                 the twin's alarm Events (interlocks: over-current,
//!                                     proximity), published
//! twin/@core/<instance>/stats         queryable: TwinStats of one twin-core instance
//! twin/@core/<instance>/member        liveliness token of a sharded twin-core instance
//!                                     (`--shard`): the members share the fleet by
//!                                     [`crate::shard::owner`]
//! bench/raw/joints                    raw Zenoh baseline of `twinctl bench telemetry`
//! bench/sink/stats                    queryable: LatencySummary of that baseline
//! ```
//!
//! `<robot>` is a robot id: ASCII letters, digits, `-` and `_` ([`validate_robot_id`]).
//! `@core` is a verbatim chunk: Zenoh wildcards never match it, so `twin/*/state` cannot
//! collide with the twin's own diagnostics.

use crate::messages::command::CommandKind;
use crate::messages::telemetry::Stream;

/// Why a robot id cannot be used in a key.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum RobotIdError {
    /// Empty id.
    #[error("robot id is empty")]
    Empty,
    /// Longer than [`MAX_ROBOT_ID_LEN`].
    #[error("robot id `{0}` is longer than {MAX_ROBOT_ID_LEN} characters")]
    TooLong(String),
    /// A character outside `[A-Za-z0-9_-]`.
    #[error("robot id `{id}` contains `{ch}`; use only ASCII letters, digits, `-` and `_`")]
    BadChar {
        /// The id.
        id: String,
        /// The first bad character.
        ch: char,
    },
}

/// Longest robot id accepted.
pub const MAX_ROBOT_ID_LEN: usize = 64;

/// Checks that `id` can be a `<robot>` chunk.
///
/// # Example
/// ```
/// assert!(protocol::keys::validate_robot_id("jackal-1").is_ok());
/// assert!(protocol::keys::validate_robot_id("a/b").is_err());
/// ```
pub fn validate_robot_id(id: &str) -> Result<(), RobotIdError> {
    if id.is_empty() {
        return Err(RobotIdError::Empty);
    }
    if id.len() > MAX_ROBOT_ID_LEN {
        return Err(RobotIdError::TooLong(id.to_owned()));
    }
    if let Some(ch) = id
        .chars()
        .find(|c| !(c.is_ascii_alphanumeric() || *c == '-' || *c == '_'))
    {
        return Err(RobotIdError::BadChar {
            id: id.to_owned(),
            ch,
        });
    }
    Ok(())
}

/// `fleet/<robot>/telemetry/<stream>`
#[must_use]
pub fn telemetry(robot: &str, stream: Stream) -> String {
    format!("fleet/{robot}/telemetry/{stream}")
}

/// `fleet/<robot>/telemetry/*`: every telemetry stream of one robot.
#[must_use]
pub fn telemetry_of(robot: &str) -> String {
    format!("fleet/{robot}/telemetry/*")
}

/// `fleet/*/telemetry/*`: every telemetry stream of every robot.
pub const TELEMETRY_ALL: &str = "fleet/*/telemetry/*";

/// `fleet/<robot>/cmd/<command>`
#[must_use]
pub fn command(robot: &str, command: CommandKind) -> String {
    format!("fleet/{robot}/cmd/{command}")
}

/// `fleet/<robot>/cmd/*`: every command of one robot.
#[must_use]
pub fn commands_of(robot: &str) -> String {
    format!("fleet/{robot}/cmd/*")
}

/// `fleet/<robot>/alive`
#[must_use]
pub fn alive(robot: &str) -> String {
    format!("fleet/{robot}/alive")
}

/// `fleet/*/alive`: the liveliness tokens of every robot.
pub const ALIVE_ALL: &str = "fleet/*/alive";

/// `twin/<robot>/state`
#[must_use]
pub fn twin_state(robot: &str) -> String {
    format!("twin/{robot}/state")
}

/// `twin/*/state`: the mirrored state of every robot, one reply per robot.
pub const TWIN_STATE_ALL: &str = "twin/*/state";

/// `twin/<robot>/fk`
#[must_use]
pub fn twin_fk(robot: &str) -> String {
    format!("twin/{robot}/fk")
}

/// `twin/*/fk`: the forward-kinematics service of every robot.
pub const TWIN_FK_ALL: &str = "twin/*/fk";

/// `twin/<robot>/ik`
#[must_use]
pub fn twin_ik(robot: &str) -> String {
    format!("twin/{robot}/ik")
}

/// `twin/*/ik`: the inverse-kinematics service of every robot.
pub const TWIN_IK_ALL: &str = "twin/*/ik";

/// `twin/<robot>/plan`
#[must_use]
pub fn twin_plan(robot: &str) -> String {
    format!("twin/{robot}/plan")
}

/// `twin/*/plan`: the planning service of every robot.
pub const TWIN_PLAN_ALL: &str = "twin/*/plan";

/// `twin/<robot>/rehearse`
#[must_use]
pub fn twin_rehearse(robot: &str) -> String {
    format!("twin/{robot}/rehearse")
}

/// `twin/*/rehearse`: the rehearsal (simulation-mode) service of every robot.
pub const TWIN_REHEARSE_ALL: &str = "twin/*/rehearse";

/// `twin/<robot>/execute`
#[must_use]
pub fn twin_execute(robot: &str) -> String {
    format!("twin/{robot}/execute")
}

/// `twin/*/execute`: the execution service of every robot.
pub const TWIN_EXECUTE_ALL: &str = "twin/*/execute";

/// `twin/<robot>/plans`: every plan, rehearsal and execution reply the twin gave about a
/// robot (so that recordings hold them).
#[must_use]
pub fn twin_plans(robot: &str) -> String {
    format!("twin/{robot}/plans")
}

/// `twin/<robot>/wire`: the harness wiring task of a wiring robot (a blueprint planned,
/// rehearsed and, unless asked not to, executed; answered when done).
#[must_use]
pub fn twin_wire(robot: &str) -> String {
    format!("twin/{robot}/wire")
}

/// `twin/*/wire`: the wiring service of every robot.
pub const TWIN_WIRE_ALL: &str = "twin/*/wire";

/// `twin/<robot>/task`: the progress of the robot's wiring task (published while it runs,
/// recorded).
#[must_use]
pub fn twin_task(robot: &str) -> String {
    format!("twin/{robot}/task")
}

/// `twin/<robot>/alarms`: the twin's alarm events about a robot (interlock trips).
#[must_use]
pub fn twin_alarms(robot: &str) -> String {
    format!("twin/{robot}/alarms")
}

/// `twin/*/alarms`: every alarm the twin raises.
pub const TWIN_ALARMS_ALL: &str = "twin/*/alarms";

/// `twin/<robot>/diagnosis`: the twin's online fault diagnosis of a jackal's drive (published
/// per window, and answered to a get with the latest).
#[must_use]
pub fn twin_diagnosis(robot: &str) -> String {
    format!("twin/{robot}/diagnosis")
}

/// `twin/*/diagnosis`: every robot's diagnosis.
pub const TWIN_DIAGNOSIS_ALL: &str = "twin/*/diagnosis";

/// `twin/<robot>/history/<stream>`: the recorded telemetry of one stream, for a `_time`
/// range (answered by the recorder role).
#[must_use]
pub fn twin_history(robot: &str, stream: Stream) -> String {
    format!("twin/{robot}/history/{}", stream.as_str())
}

/// The Zenoh attachment that marks a replayed telemetry sample (`twinctl replay`).
pub const REPLAY_ATTACHMENT: &[u8] = b"twinmesh-replay";

/// `twin/*/history/*`: the recorder's history queryable.
pub const TWIN_HISTORY_ALL: &str = "twin/*/history/*";

/// `twin/<robot>/clamp`: the twin's adaptive clamping service (gripper opening for a cable
/// diameter, from the deployed current model).
#[must_use]
pub fn twin_clamp(robot: &str) -> String {
    format!("twin/{robot}/clamp")
}

/// `analytics/models/<name>/<version>`: a model in the registry; `<version>` is `latest` or
/// `v<N>` (a get answers with the model document).
#[must_use]
pub fn model(name: &str, version: Option<u32>) -> String {
    match version {
        Some(v) => format!("analytics/models/{name}/v{v}"),
        None => format!("analytics/models/{name}/latest"),
    }
}

/// `analytics/models/**`: the registry's queryable.
pub const MODELS_ALL: &str = "analytics/models/**";

/// `analytics/models/<name>/publish`: a get with a model document as payload publishes it
/// (the registry answers with its assigned version).
#[must_use]
pub fn model_publish(name: &str) -> String {
    format!("analytics/models/{name}/publish")
}

/// `analytics/models/<name>/announce`: the registry announces every published version here.
#[must_use]
pub fn model_announce(name: &str) -> String {
    format!("analytics/models/{name}/announce")
}

/// `analytics/models/*/announce`: every model's announcements.
pub const MODEL_ANNOUNCE_ALL: &str = "analytics/models/*/announce";

/// `twin/@core/<instance>/stats`
#[must_use]
pub fn twin_stats(instance: &str) -> String {
    format!("twin/@core/{instance}/stats")
}

/// `twin/@core/*/stats`: the counters of every twin-core instance.
pub const TWIN_STATS_ALL: &str = "twin/@core/*/stats";

/// `twin/@core/<instance>/member`: the liveliness token of a sharded twin-core instance.
#[must_use]
pub fn twin_member(instance: &str) -> String {
    format!("twin/@core/{instance}/member")
}

/// `twin/@core/*/member`: every sharded twin-core instance's token.
pub const TWIN_MEMBER_ALL: &str = "twin/@core/*/member";

/// The instance of a `twin/@core/<instance>/member` key.
#[must_use]
pub fn parse_member(key: &str) -> Option<&str> {
    key.strip_prefix("twin/@core/")?
        .strip_suffix("/member")
        .filter(|i| !i.is_empty() && !i.contains('/'))
}

/// `bench/raw/joints`: the raw Zenoh baseline of the telemetry benchmark.
pub const BENCH_RAW: &str = "bench/raw/joints";

/// `bench/sink/stats`: the baseline subscriber's latency summary.
pub const BENCH_SINK_STATS: &str = "bench/sink/stats";

/// A Twinmesh key taken apart.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ParsedKey<'a> {
    /// `fleet/<robot>/telemetry/<stream>`; `stream` is `None` for an unknown stream name.
    Telemetry {
        /// Robot id.
        robot: &'a str,
        /// Stream, if known.
        stream: Option<Stream>,
    },
    /// `fleet/<robot>/cmd/<command>`; `command` is `None` for an unknown command name.
    Command {
        /// Robot id.
        robot: &'a str,
        /// Command, if known.
        command: Option<CommandKind>,
    },
    /// `fleet/<robot>/alive`
    Alive {
        /// Robot id.
        robot: &'a str,
    },
    /// `twin/<robot>/state`
    TwinState {
        /// Robot id.
        robot: &'a str,
    },
    /// `twin/<robot>/<service>` for any other service (`fk`, `ik`, ...).
    TwinService {
        /// Robot id.
        robot: &'a str,
        /// Service name.
        service: &'a str,
    },
}

/// Takes a concrete key apart; `None` if it is not a Twinmesh key of a known layout.
///
/// # Example
/// ```
/// use protocol::keys::{parse, ParsedKey};
/// use protocol::messages::telemetry::Stream;
/// assert_eq!(
///     parse("fleet/jackal-1/telemetry/drive"),
///     Some(ParsedKey::Telemetry { robot: "jackal-1", stream: Some(Stream::Drive) })
/// );
/// ```
#[must_use]
pub fn parse(key: &str) -> Option<ParsedKey<'_>> {
    let parts: Vec<&str> = key.split('/').collect();
    match parts.as_slice() {
        ["fleet", robot, "telemetry", stream] => Some(ParsedKey::Telemetry {
            robot,
            stream: Stream::parse(stream),
        }),
        ["fleet", robot, "cmd", command] => Some(ParsedKey::Command {
            robot,
            command: CommandKind::parse(command),
        }),
        ["fleet", robot, "alive"] => Some(ParsedKey::Alive { robot }),
        ["twin", robot, "state"] => Some(ParsedKey::TwinState { robot }),
        ["twin", robot, service] if !robot.starts_with('@') => {
            Some(ParsedKey::TwinService { robot, service })
        }
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn builders_and_parser_agree() {
        for s in Stream::ALL {
            let k = telemetry("wiring-1", s);
            assert_eq!(
                parse(&k),
                Some(ParsedKey::Telemetry {
                    robot: "wiring-1",
                    stream: Some(s)
                })
            );
        }
        for c in CommandKind::ALL {
            let k = command("jetcobot-1", c);
            assert_eq!(
                parse(&k),
                Some(ParsedKey::Command {
                    robot: "jetcobot-1",
                    command: Some(c)
                })
            );
        }
        assert_eq!(parse(&alive("r")), Some(ParsedKey::Alive { robot: "r" }));
        assert_eq!(
            parse(&twin_state("r")),
            Some(ParsedKey::TwinState { robot: "r" })
        );
        assert_eq!(parse("fleet/r/telemetry"), None);
        assert_eq!(
            parse("fleet/r/telemetry/bogus"),
            Some(ParsedKey::Telemetry {
                robot: "r",
                stream: None
            })
        );
    }

    #[test]
    fn robot_ids() {
        assert!(validate_robot_id("wiring_7-A").is_ok());
        assert_eq!(validate_robot_id(""), Err(RobotIdError::Empty));
        assert!(matches!(
            validate_robot_id("x*"),
            Err(RobotIdError::BadChar { ch: '*', .. })
        ));
        assert!(validate_robot_id(&"a".repeat(65)).is_err());
    }
}
