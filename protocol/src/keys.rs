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
//! twin/<robot>/drive                  queryable: DriveRequest -> DriveReply (a mobile robot
//!                                     driven to a floor goal on the twin's plan)
//! twin/<robot>/estop, twist, gripper,  queryables: the command document -> CommandReply (the
//!   mode, fault                       twin checks it and forwards it on fleet/<robot>/cmd/...)
//! twin/<robot>/alarms                 the twin's alarm Events (interlocks: over-current,
//!                                     proximity), published
//! twin/@core/<instance>/stats         queryable: TwinStats of one twin-core instance
//! twin/@core/<instance>/reset         queryable: the TwinStats, then the counters reset
//! twin/@core/<instance>/member        liveliness token of a sharded twin-core instance
//!                                     (`--shard`): the members share the fleet by
//!                                     [`crate::shard::owner`]
//! twin/@learned/<robot>/<what>        what the twin learned about a robot, put by its owner
//!                                     and kept by a Zenoh storage (`servo-model`:
//!                                     LearnedServoModel, `task`: TaskProgress); the robot's
//!                                     next owner reads it back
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

/// `twin/<robot>/drive`
#[must_use]
pub fn twin_drive(robot: &str) -> String {
    format!("twin/{robot}/drive")
}

/// `twin/*/drive`: the drive service of every mobile robot.
pub const TWIN_DRIVE_ALL: &str = "twin/*/drive";

/// `twin/<robot>/plans`: every plan, rehearsal and execution reply the twin gave about a
/// robot (so that recordings hold them).
#[must_use]
pub fn twin_plans(robot: &str) -> String {
    format!("twin/{robot}/plans")
}

/// `twin/*/plans`: every plan, rehearsal and execution the twin publishes.
pub const TWIN_PLANS_ALL: &str = "twin/*/plans";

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

/// `twin/*/clamp`: the clamping service of every robot.
pub const TWIN_CLAMP_ALL: &str = "twin/*/clamp";

/// The commands the twin forwards to a robot through a service of its own,
/// `twin/<robot>/<command>` ([`twin_command`]): the e-stop, velocity, gripper, mode and
/// test-bench fault commands. A trajectory goes through `twin/<robot>/execute` (planned or
/// given, rehearsed, dispatched, watched).
pub const TWIN_COMMAND_KINDS: [CommandKind; 5] = [
    CommandKind::Estop,
    CommandKind::Twist,
    CommandKind::Gripper,
    CommandKind::Mode,
    CommandKind::Fault,
];

/// `twin/<robot>/<command>` (`estop`, `twist`, `gripper`, `mode`, `fault`: one of
/// [`TWIN_COMMAND_KINDS`]): the twin's service that checks a command against the robot it
/// mirrors and forwards it on [`command`]; the query payload is the command document.
#[must_use]
pub fn twin_command(robot: &str, command: CommandKind) -> String {
    format!("twin/{robot}/{command}")
}

/// `twin/*/<command>`: the twin's forwarding service of one command kind, every robot.
#[must_use]
pub fn twin_command_all(command: CommandKind) -> String {
    twin_command("*", command)
}

/// `twin/<robot>/estop`: the twin's e-stop service (forwarded at safety priority whatever
/// the twin knows of the robot, answered when the controller confirms).
#[must_use]
pub fn twin_estop(robot: &str) -> String {
    twin_command(robot, CommandKind::Estop)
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

/// `robots/<model>/index`: the index of a robot model folder (its hash and files), answered
/// by every node that runs or mirrors a robot of the model.
#[must_use]
pub fn robot_model_index(model: &str) -> String {
    format!("robots/{model}/index")
}

/// `robots/<model>/files/<path>`: one file of a robot model folder, raw bytes.
#[must_use]
pub fn robot_model_file(model: &str, path: &str) -> String {
    format!("robots/{model}/files/{path}")
}

/// `robots/<model>/files/**`: the queryable of a model's files.
#[must_use]
pub fn robot_model_files_all(model: &str) -> String {
    format!("robots/{model}/files/**")
}

/// `robots/*/index`: every served model's index.
pub const ROBOT_MODEL_INDEX_ALL: &str = "robots/*/index";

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

/// `twin/@core/<instance>/reset`: answers like [`twin_stats`], then resets the instance's
/// counters (benchmarks, after a warm-up). A key of its own, apart from the stats, so that the
/// access control can let every role read the stats and only the commanding roles reset them.
#[must_use]
pub fn twin_stats_reset(instance: &str) -> String {
    format!("twin/@core/{instance}/reset")
}

/// `twin/@core/*/reset`: resets the counters of every twin-core instance.
pub const TWIN_STATS_RESET_ALL: &str = "twin/@core/*/reset";

/// `twin/@core/<instance>/member`: the liveliness token of a sharded twin-core instance.
#[must_use]
pub fn twin_member(instance: &str) -> String {
    format!("twin/@core/{instance}/member")
}

/// `twin/@core/*/member`: every sharded twin-core instance's token.
pub const TWIN_MEMBER_ALL: &str = "twin/@core/*/member";

/// What the twin learns about a robot and keeps in the storage under
/// `twin/@learned/<robot>/<what>`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Learned {
    /// `servo-model`: the servo model estimated from the robot's last execution.
    ServoModel,
    /// `task`: the last progress of the robot's wiring task.
    Task,
}

impl Learned {
    /// Every kind of learned state.
    pub const ALL: [Learned; 2] = [Learned::ServoModel, Learned::Task];

    /// The key chunk.
    #[must_use]
    pub fn as_str(self) -> &'static str {
        match self {
            Learned::ServoModel => "servo-model",
            Learned::Task => "task",
        }
    }

    /// The kind named by a key chunk.
    #[must_use]
    pub fn parse(chunk: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|l| l.as_str() == chunk)
    }
}

/// `twin/@learned/<robot>/<what>`: one piece of learned state of a robot.
#[must_use]
pub fn twin_learned(robot: &str, what: Learned) -> String {
    format!("twin/@learned/{robot}/{}", what.as_str())
}

/// `twin/@learned/<robot>/*`: everything learned about one robot (what its new owner gets).
#[must_use]
pub fn twin_learned_robot(robot: &str) -> String {
    format!("twin/@learned/{robot}/*")
}

/// `twin/@learned/**`: the learned state of the whole fleet (the storage's key expression).
pub const TWIN_LEARNED_ALL: &str = "twin/@learned/**";

/// `bench/raw/joints`: the raw Zenoh baseline of the telemetry benchmark.
pub const BENCH_RAW: &str = "bench/raw/joints";

/// `bench/sink/stats`: the baseline subscriber's latency summary.
pub const BENCH_SINK_STATS: &str = "bench/sink/stats";

/// A Twinmesh key taken apart. Parsing a key expression (a query's) gives the wildcard chunk
/// where the robot would be (`*`); [`ParsedKey::robot`] gives a concrete robot only.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ParsedKey<'a> {
    /// `fleet/<robot>/telemetry/<stream>`; `Err` holds a stream name this build does not know.
    Telemetry {
        /// Robot id.
        robot: &'a str,
        /// Stream, or the unknown chunk.
        stream: Result<Stream, &'a str>,
    },
    /// `fleet/<robot>/cmd/<command>`; `Err` holds a command name this build does not know.
    Command {
        /// Robot id.
        robot: &'a str,
        /// Command, or the unknown chunk.
        command: Result<CommandKind, &'a str>,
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
    /// `twin/<robot>/<service>` for any other service (`fk`, `ik`, `plan`, `plans`, `wire`,
    /// `task`, `alarms`, `diagnosis`, `clamp`, ...).
    TwinService {
        /// Robot id.
        robot: &'a str,
        /// Service name.
        service: &'a str,
    },
    /// `twin/<robot>/history/<stream>`; `Err` holds a stream name this build does not know.
    History {
        /// Robot id.
        robot: &'a str,
        /// Stream, or the unknown chunk.
        stream: Result<Stream, &'a str>,
    },
    /// `analytics/models/<name>/latest` (`version: None`) or `analytics/models/<name>/v<N>`.
    Model {
        /// Model name.
        name: &'a str,
        /// Version, `None` for the latest.
        version: Option<u32>,
    },
    /// `analytics/models/<name>/publish`
    ModelPublish {
        /// Model name.
        name: &'a str,
    },
    /// `analytics/models/<name>/announce`
    ModelAnnounce {
        /// Model name.
        name: &'a str,
    },
    /// `twin/@core/<instance>/stats`
    Stats {
        /// Instance id.
        instance: &'a str,
    },
    /// `twin/@core/<instance>/reset`
    StatsReset {
        /// Instance id.
        instance: &'a str,
    },
    /// `twin/@core/<instance>/member`
    Member {
        /// Instance id.
        instance: &'a str,
    },
    /// `twin/@learned/<robot>/<what>`; `Err` holds a kind this build does not know.
    Learned {
        /// Robot id.
        robot: &'a str,
        /// What was learned, or the unknown chunk.
        what: Result<Learned, &'a str>,
    },
}

impl<'a> ParsedKey<'a> {
    /// The robot the key is about, when it names one robot (not a wildcard).
    #[must_use]
    pub fn robot(&self) -> Option<&'a str> {
        let (ParsedKey::Telemetry { robot, .. }
        | ParsedKey::Command { robot, .. }
        | ParsedKey::Alive { robot }
        | ParsedKey::TwinState { robot }
        | ParsedKey::TwinService { robot, .. }
        | ParsedKey::History { robot, .. }
        | ParsedKey::Learned { robot, .. }) = *self
        else {
            return None;
        };
        validate_robot_id(robot).is_ok().then_some(robot)
    }
}

/// True when a key chunk is a Zenoh wildcard (`*`, `**`, `$*`) or contains one.
fn is_wild(chunk: &str) -> bool {
    chunk.contains('*')
}

/// Takes a key (or a query's key expression) apart; `None` if it is not a Twinmesh key of a
/// known layout.
///
/// # Example
/// ```
/// use protocol::keys::{parse, ParsedKey};
/// use protocol::messages::telemetry::Stream;
/// assert_eq!(
///     parse("fleet/jackal-1/telemetry/drive"),
///     Some(ParsedKey::Telemetry { robot: "jackal-1", stream: Ok(Stream::Drive) })
/// );
/// assert_eq!(parse("analytics/models/drive-faults/v3"),
///     Some(ParsedKey::Model { name: "drive-faults", version: Some(3) }));
/// ```
#[must_use]
pub fn parse(key: &str) -> Option<ParsedKey<'_>> {
    let mut parts = key.split('/');
    let chunks: [Option<&str>; 5] = std::array::from_fn(|_| parts.next());
    if parts.next().is_some() || chunks.iter().any(|c| c.is_some_and(str::is_empty)) {
        return None;
    }
    Some(match chunks {
        [Some("fleet"), Some(robot), Some("telemetry"), Some(stream), None] => {
            ParsedKey::Telemetry {
                robot,
                stream: Stream::parse(stream).ok_or(stream),
            }
        }
        [Some("fleet"), Some(robot), Some("cmd"), Some(command), None] => ParsedKey::Command {
            robot,
            command: CommandKind::parse(command).ok_or(command),
        },
        [Some("fleet"), Some(robot), Some("alive"), None, None] => ParsedKey::Alive { robot },
        [Some("twin"), Some("@core"), Some(instance), Some("stats"), None] => {
            ParsedKey::Stats { instance }
        }
        [Some("twin"), Some("@core"), Some(instance), Some("reset"), None] => {
            ParsedKey::StatsReset { instance }
        }
        [Some("twin"), Some("@core"), Some(instance), Some("member"), None] => {
            ParsedKey::Member { instance }
        }
        [Some("twin"), Some("@learned"), Some(robot), Some(what), None] => ParsedKey::Learned {
            robot,
            what: Learned::parse(what).ok_or(what),
        },
        [Some("twin"), Some(robot), _, _, _] if robot.starts_with('@') => return None,
        [Some("twin"), Some(robot), Some("state"), None, None] => ParsedKey::TwinState { robot },
        [Some("twin"), Some(robot), Some("history"), Some(stream), None] => ParsedKey::History {
            robot,
            stream: Stream::parse(stream).ok_or(stream),
        },
        [Some("twin"), Some(robot), Some(service), None, None] => {
            ParsedKey::TwinService { robot, service }
        }
        [Some("analytics"), Some("models"), Some(name), Some(last), None] => match last {
            "publish" => ParsedKey::ModelPublish { name },
            "announce" => ParsedKey::ModelAnnounce { name },
            "latest" => ParsedKey::Model {
                name,
                version: None,
            },
            v if !is_wild(v) => ParsedKey::Model {
                name,
                version: Some(v.strip_prefix('v')?.parse().ok()?),
            },
            _ => return None,
        },
        _ => return None,
    })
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
                    stream: Ok(s)
                })
            );
        }
        for c in CommandKind::ALL {
            let k = command("jetcobot-1", c);
            assert_eq!(
                parse(&k),
                Some(ParsedKey::Command {
                    robot: "jetcobot-1",
                    command: Ok(c)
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
                stream: Err("bogus")
            })
        );
        for s in Stream::ALL {
            assert_eq!(
                parse(&twin_history("r", s)),
                Some(ParsedKey::History {
                    robot: "r",
                    stream: Ok(s)
                })
            );
        }
        assert_eq!(
            parse(&model("drive-faults", Some(7))),
            Some(ParsedKey::Model {
                name: "drive-faults",
                version: Some(7)
            })
        );
        assert_eq!(
            parse(&model("drive-faults", None)),
            Some(ParsedKey::Model {
                name: "drive-faults",
                version: None
            })
        );
        assert_eq!(
            parse(&model_publish("m")),
            Some(ParsedKey::ModelPublish { name: "m" })
        );
        assert_eq!(
            parse(&model_announce("m")),
            Some(ParsedKey::ModelAnnounce { name: "m" })
        );
        assert_eq!(parse("analytics/models/m/vx"), None);
        assert_eq!(
            parse(&twin_stats("a")),
            Some(ParsedKey::Stats { instance: "a" })
        );
        assert_eq!(
            parse(&twin_member("a")),
            Some(ParsedKey::Member { instance: "a" })
        );
        assert_eq!(
            parse(&twin_stats_reset("a")),
            Some(ParsedKey::StatsReset { instance: "a" })
        );
        assert_eq!(parse("twin/@core/a/other"), None);
        for c in TWIN_COMMAND_KINDS {
            assert_eq!(
                parse(&twin_command("r", c)),
                Some(ParsedKey::TwinService {
                    robot: "r",
                    service: c.as_str()
                })
            );
        }
        assert_eq!(twin_estop("r"), "twin/r/estop");
        assert_eq!(twin_command_all(CommandKind::Twist), "twin/*/twist");
        assert_eq!(
            parse(&twin_clamp("r")),
            Some(ParsedKey::TwinService {
                robot: "r",
                service: "clamp"
            })
        );
        assert_eq!(parse("fleet//alive"), None);
        assert_eq!(parse("fleet/r/alive/x"), None);
        // A query's key expression: the robot chunk is the wildcard, robot() gives none.
        let q = parse(TWIN_STATE_ALL);
        assert_eq!(q, Some(ParsedKey::TwinState { robot: "*" }));
        assert_eq!(q.and_then(|k| k.robot()), None);
        assert_eq!(parse(&twin_fk("r")).and_then(|k| k.robot()), Some("r"));
    }

    #[test]
    fn learned_state_keys() {
        for what in Learned::ALL {
            let k = twin_learned("jc-1", what);
            assert_eq!(
                parse(&k),
                Some(ParsedKey::Learned {
                    robot: "jc-1",
                    what: Ok(what)
                })
            );
            assert_eq!(parse(&k).and_then(|k| k.robot()), Some("jc-1"));
        }
        assert_eq!(
            parse("twin/@learned/r/bogus"),
            Some(ParsedKey::Learned {
                robot: "r",
                what: Err("bogus")
            })
        );
        assert_eq!(
            parse(&twin_learned_robot("r")).and_then(|k| k.robot()),
            Some("r")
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
