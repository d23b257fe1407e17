//! The key space as data: every key expression Twinmesh uses, who puts or answers it, and the
//! documents on it. The user guide's key-space reference is generated from [`SPACE`] (with the
//! JSON Schemas of [`crate::schemas`]), and a test checks every pattern against the key
//! builders of [`crate::keys`], so the reference cannot drift from the code.

/// How a key is used.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    /// Samples put on the key (publish / subscribe).
    Published,
    /// A queryable answers `get`s on the key.
    Queryable,
    /// A liveliness token.
    Liveliness,
    /// Put by its owner into a Zenoh storage and read back with `get`.
    Stored,
}

impl Role {
    /// How the reference names it.
    #[must_use]
    pub fn as_str(self) -> &'static str {
        match self {
            Role::Published => "published",
            Role::Queryable => "queryable",
            Role::Liveliness => "liveliness token",
            Role::Stored => "stored",
        }
    }
}

/// Who may use a key on a secured mesh: what `deploy/secure.py`'s access control grants.
/// `tests/tests/security.rs` checks the script's rules against this table and tries every
/// role on every key that acts through real routers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Access {
    /// Put only by the robot's own edge identity (`edge-<site>` for the robots `<site>-*`);
    /// every other role reads it.
    Edge,
    /// A robot command: put only by twin-core and by the `maintenance` identity
    /// (`twinctl --direct`); operators command through the twin's services.
    Command,
    /// Put, declared or stored by twin-core only; the other roles read it.
    Twin,
    /// Put by the model registry (`analytics`) only; the other roles read it.
    Registry,
    /// A queryable that only reads: every role but the edges may query it.
    Read,
    /// A queryable that acts (moves or stops a robot, changes the twin's state, writes what it
    /// records): only the roles that command, twin-core, `operator` and `maintenance`.
    Act,
    /// A queryable that publishes a model: `analytics` only.
    Publish,
}

impl Access {
    /// Who may, as the reference says it.
    #[must_use]
    pub fn as_str(self) -> &'static str {
        match self {
            Access::Edge => "put: the robot's edge (`edge-<site>`)",
            Access::Command => "put: twin-core, maintenance",
            Access::Twin => "put: twin-core",
            Access::Registry => "put: analytics",
            Access::Read => "query: every role but the edges",
            Access::Act => "query: twin-core, operator, maintenance",
            Access::Publish => "query: analytics",
        }
    }
}

/// One key expression of the key space.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct KeySpec {
    /// The key, placeholders in angle brackets (`<robot>`, `<stream>`, `<instance>`,
    /// `<name>`, `<N>`).
    pub pattern: &'static str,
    /// How it is used.
    pub role: Role,
    /// Who puts or answers it, and when.
    pub by: &'static str,
    /// The schema of a query's payload (queryables), when it takes one.
    pub request: Option<&'static str>,
    /// The schemas of the samples or replies on it.
    pub payload: &'static [&'static str],
    /// The error codes of `twinmesh.error` replies, beyond `bad_request` for a malformed
    /// payload.
    pub errors: &'static [&'static str],
    /// What else a user needs to know.
    pub note: &'static str,
    /// Who may use it on a secured mesh.
    pub access: Access,
}

const fn published(
    pattern: &'static str,
    by: &'static str,
    payload: &'static [&'static str],
    note: &'static str,
    access: Access,
) -> KeySpec {
    KeySpec {
        pattern,
        role: Role::Published,
        by,
        request: None,
        payload,
        errors: &[],
        note,
        access,
    }
}

const fn queryable(
    pattern: &'static str,
    by: &'static str,
    request: Option<&'static str>,
    payload: &'static [&'static str],
    errors: &'static [&'static str],
    note: &'static str,
    access: Access,
) -> KeySpec {
    KeySpec {
        pattern,
        role: Role::Queryable,
        by,
        request,
        payload,
        errors,
        note,
        access,
    }
}

/// A command service of the twin (`twin/<robot>/<command>`): the command document in, a
/// `twinmesh.command_reply` out.
const fn command_service(
    pattern: &'static str,
    request: &'static str,
    errors: &'static [&'static str],
    note: &'static str,
) -> KeySpec {
    KeySpec {
        pattern,
        role: Role::Queryable,
        by: "twin-core: checks the command against the mirrored robot and forwards it on \
             `fleet/<robot>/cmd/...`",
        request: Some(request),
        payload: &["twinmesh.command_reply"],
        errors,
        note,
        access: Access::Act,
    }
}

/// The errors every motion service (plan, rehearse, execute) can answer.
const PLAN_ERRORS: &[&str] = &[
    "goal_in_collision",
    "start_in_collision",
    "unreachable",
    "timeout",
    "no_arm",
    "unknown_robot",
];

/// Every key expression, in the reference's order.
pub const SPACE: &[KeySpec] = &[
    published(
        "fleet/<robot>/telemetry/joints",
        "edge agent, every control tick",
        &["twinmesh.joint_state"],
        "Priority `Data`, congestion control `Drop` (a newer sample supersedes a dropped one).",
        Access::Edge,
    ),
    published(
        "fleet/<robot>/telemetry/gripper",
        "edge agent, every control tick (robots with a gripper)",
        &["twinmesh.gripper_state"],
        "",
        Access::Edge,
    ),
    published(
        "fleet/<robot>/telemetry/drive",
        "edge agent, every control tick (mobile robots)",
        &["twinmesh.drive_state"],
        "",
        Access::Edge,
    ),
    published(
        "fleet/<robot>/telemetry/status",
        "edge agent, on every change and at `--status-rate-hz`",
        &["twinmesh.controller_status"],
        "Never dropped (congestion control `Block`).",
        Access::Edge,
    ),
    published(
        "fleet/<robot>/telemetry/events",
        "edge agent, when something happens",
        &["twinmesh.event"],
        "Never dropped.",
        Access::Edge,
    ),
    published(
        "fleet/<robot>/cmd/trajectory",
        "the twin (execute, wire); on an open mesh any client (`twinctl move --direct`)",
        &["twinmesh.joint_trajectory"],
        "Priority `InteractiveHigh`. The agent acknowledges on its events.",
        Access::Command,
    ),
    published(
        "fleet/<robot>/cmd/twist",
        "the twin (drive, `twin/<robot>/twist`); on an open mesh any client (mobile robots)",
        &["twinmesh.twist"],
        "",
        Access::Command,
    ),
    published(
        "fleet/<robot>/cmd/gripper",
        "the twin (wire, `twin/<robot>/gripper`); on an open mesh any client",
        &["twinmesh.gripper_command"],
        "",
        Access::Command,
    ),
    published(
        "fleet/<robot>/cmd/estop",
        "the twin (its interlocks, `twin/<robot>/estop`, the HMI); on an open mesh any client",
        &["twinmesh.estop"],
        "Priority `RealTime`, express: ahead of all other traffic. With the twin down, the \
         `maintenance` identity e-stops directly (`twinctl estop --direct`).",
        Access::Command,
    ),
    published(
        "fleet/<robot>/cmd/mode",
        "the twin (`twin/<robot>/mode`); on an open mesh any client",
        &["twinmesh.mode"],
        "",
        Access::Command,
    ),
    published(
        "fleet/<robot>/cmd/fault",
        "the twin (`twin/<robot>/fault`, from `twinctl fault`: the emulated jackal's test bench)",
        &["twinmesh.fault_command"],
        "Injects a drive fault F0-F5 into an emulated jackal.",
        Access::Command,
    ),
    KeySpec {
        pattern: "fleet/<robot>/alive",
        role: Role::Liveliness,
        by: "edge agent, while the robot is served",
        request: None,
        payload: &[],
        errors: &[],
        note: "A bridged device's agent holds it only while the device answers.",
        access: Access::Edge,
    },
    queryable(
        "twin/<robot>/state",
        "twin-core; `twin/*/state` answers once per robot",
        None,
        &["twinmesh.twin_state"],
        &[],
        "Parameters `kind=<kind>;online=<bool>` filter the robots.",
        Access::Read,
    ),
    queryable(
        "twin/<robot>/fk",
        "twin-core",
        Some("twinmesh.fk_request"),
        &["twinmesh.fk_reply"],
        &["no_arm", "unknown_robot"],
        "Without a payload: the mirrored joints.",
        Access::Read,
    ),
    queryable(
        "twin/<robot>/ik",
        "twin-core",
        Some("twinmesh.ik_request"),
        &["twinmesh.ik_reply"],
        &["unreachable", "no_arm", "unknown_robot"],
        "",
        Access::Read,
    ),
    queryable(
        "twin/<robot>/plan",
        "twin-core",
        Some("twinmesh.plan_request"),
        &["twinmesh.plan_reply"],
        PLAN_ERRORS,
        "The start defaults to the mirrored joints. The plan is published on \
         `twin/<robot>/plans` and recorded: an acting key.",
        Access::Act,
    ),
    queryable(
        "twin/<robot>/rehearse",
        "twin-core",
        Some("twinmesh.rehearse_request"),
        &["twinmesh.rehearse_reply"],
        PLAN_ERRORS,
        "A goal is planned first; a trajectory is rehearsed as given.",
        Access::Act,
    ),
    queryable(
        "twin/<robot>/execute",
        "twin-core, answered when the motion is over",
        Some("twinmesh.execute_request"),
        &["twinmesh.execute_reply"],
        &[
            "goal_in_collision",
            "start_in_collision",
            "unreachable",
            "timeout",
            "no_arm",
            "unknown_robot",
            "offline",
            "replayed",
            "rehearsal_failed",
            "duplicate",
            "rejected",
            "not_acknowledged",
        ],
        "Plan, rehearse, dispatch, watch, compare.",
        Access::Act,
    ),
    queryable(
        "twin/<robot>/drive",
        "twin-core, answered when the drive is over (mobile robots)",
        Some("twinmesh.drive_request"),
        &["twinmesh.drive_reply"],
        &[
            "not_mobile",
            "unreachable",
            "offline",
            "replayed",
            "link",
            "unknown_robot",
        ],
        "Plans the floor path around the obstacles and tracks it by pure pursuit.",
        Access::Act,
    ),
    queryable(
        "twin/<robot>/wire",
        "twin-core, answered when the wiring task is over",
        Some("twinmesh.wire_request"),
        &["twinmesh.wire_report"],
        &[
            "bad_blueprint",
            "unreachable",
            "not_a_wiring_robot",
            "interlocks_off",
            "offline",
            "replayed",
        ],
        "",
        Access::Act,
    ),
    command_service(
        "twin/<robot>/estop",
        "twinmesh.estop",
        &["bad_parameters", "not_sent", "not_acknowledged"],
        "Sent at priority `RealTime` whatever the twin knows of the robot; answered when the \
         controller reports the e-stop engaged (or released). Parameter `timeout_ms=<N>`: how \
         long to wait for that (default 2000, at most 60000).",
    ),
    command_service(
        "twin/<robot>/twist",
        "twinmesh.twist",
        &[
            "unknown_robot",
            "offline",
            "replayed",
            "not_mobile",
            "not_sent",
        ],
        "A mobile robot's velocity command; answered once sent.",
    ),
    command_service(
        "twin/<robot>/gripper",
        "twinmesh.gripper_command",
        &[
            "unknown_robot",
            "offline",
            "replayed",
            "no_gripper",
            "not_sent",
        ],
        "Answered once sent; the controller's refusal is on the robot's events.",
    ),
    command_service(
        "twin/<robot>/mode",
        "twinmesh.mode",
        &["unknown_robot", "offline", "replayed", "not_sent"],
        "Answered once sent; the controller's `mode.changed` is on the robot's events.",
    ),
    command_service(
        "twin/<robot>/fault",
        "twinmesh.fault_command",
        &[
            "unknown_robot",
            "offline",
            "replayed",
            "not_mobile",
            "not_sent",
        ],
        "The emulated jackal's test bench.",
    ),
    published(
        "twin/<robot>/plans",
        "twin-core, every successful plan, rehearse, execute, wire and drive answer",
        &[
            "twinmesh.plan_reply",
            "twinmesh.rehearse_reply",
            "twinmesh.execute_reply",
            "twinmesh.wire_report",
            "twinmesh.drive_reply",
        ],
        "So that recordings and viewers hold the plans.",
        Access::Twin,
    ),
    published(
        "twin/<robot>/task",
        "twin-core, every 100 ms while a wiring task runs",
        &["twinmesh.task_progress"],
        "",
        Access::Twin,
    ),
    published(
        "twin/<robot>/alarms",
        "twin-core, when an interlock trips or a model sees something",
        &["twinmesh.event"],
        "",
        Access::Twin,
    ),
    KeySpec {
        pattern: "twin/<robot>/diagnosis",
        role: Role::Published,
        by: "twin-core, every 16 drive samples of a moving jackal; also a queryable (the latest)",
        request: None,
        payload: &["twinmesh.diagnosis"],
        errors: &["no_diagnosis"],
        note: "Every role but the edges may query the latest.",
        access: Access::Twin,
    },
    queryable(
        "twin/<robot>/history/<stream>",
        "twin-core --record",
        None,
        &[
            "twinmesh.joint_state",
            "twinmesh.gripper_state",
            "twinmesh.drive_state",
            "twinmesh.controller_status",
            "twinmesh.event",
        ],
        &["bad_parameters", "storage"],
        "Parameter `_time=[..]` (Zenoh's time ranges, e.g. `[now(-10m)..]`): one reply per \
         recorded sample, oldest first.",
        Access::Read,
    ),
    queryable(
        "twin/<robot>/clamp",
        "twin-core (the deployed gripper-current model)",
        Some("twinmesh.clamp_request"),
        &["twinmesh.clamp_reply"],
        &["no_model", "no_safe_opening", "no_gripper"],
        "Or parameters `cable_diameter_mm=2.0;margin_ma=5`.",
        Access::Act,
    ),
    queryable(
        "robots/<model>/index",
        "every edge agent for the models it runs, every twin-core for the models it knows",
        None,
        &["twinmesh.robot_model_index"],
        &[],
        "The model folder's hash and files; `robots/*/index` lists every served model. A node \
         meeting a model it lacks fetches the files, checks the hash, and refuses a model whose \
         name it knows with another hash.",
        Access::Read,
    ),
    queryable(
        "robots/<model>/files/<path>",
        "as `robots/<model>/index`",
        None,
        &[],
        &[],
        "One file of the model folder, raw bytes (`application/octet-stream`), `<path>` as the \
         index lists it (several chunks: `meshes/visual/link0.dae`).",
        Access::Read,
    ),
    queryable(
        "analytics/models/<name>/latest",
        "the model registry (`cloud-analytics registry`)",
        None,
        &["twinmesh.model"],
        &["unknown_model"],
        "Also `analytics/models/<name>/v<N>`; wildcards answer per model and version.",
        Access::Read,
    ),
    queryable(
        "analytics/models/<name>/publish",
        "the model registry",
        Some("twinmesh.model"),
        &["twinmesh.publish_reply"],
        &["bad_model", "storage"],
        "",
        Access::Publish,
    ),
    published(
        "analytics/models/<name>/announce",
        "the model registry, on every publication and at its start",
        &["twinmesh.model_announcement"],
        "",
        Access::Registry,
    ),
    queryable(
        "twin/@core/<instance>/stats",
        "twin-core",
        None,
        &["twinmesh.twin_stats"],
        &[],
        "",
        Access::Read,
    ),
    queryable(
        "twin/@core/<instance>/reset",
        "twin-core",
        None,
        &["twinmesh.twin_stats"],
        &[],
        "The stats, then the counters reset (benchmarks, after a warm-up). The stats key \
         refuses `reset=true`: reading is every role's, resetting is not.",
        Access::Act,
    ),
    KeySpec {
        pattern: "twin/@core/<instance>/member",
        role: Role::Liveliness,
        by: "twin-core --shard, while the instance is a member",
        request: None,
        payload: &[],
        errors: &[],
        note: "The members share the fleet by rendezvous hashing over these tokens.",
        access: Access::Twin,
    },
    KeySpec {
        pattern: "twin/@learned/<robot>/servo-model",
        role: Role::Stored,
        by: "twin-core, after every execution",
        request: None,
        payload: &["twinmesh.learned_servo_model"],
        errors: &[],
        note: "Read back by the robot's next owner (a take-over, a restart).",
        access: Access::Twin,
    },
    KeySpec {
        pattern: "twin/@learned/<robot>/task",
        role: Role::Stored,
        by: "twin-core, on every wiring task's progress",
        request: None,
        payload: &["twinmesh.task_progress"],
        errors: &[],
        note: "",
        access: Access::Twin,
    },
];

/// An example of every document a user sends, as the services and agents accept it (the
/// envelope's `schema` and `version` included), for the demo's robots (`jetcobot-1`,
/// `jackal-1`, `wiring7-1`). The guide's reference shows them; a test decodes each, and the
/// guide's snippet tests send them to a running demo.
pub const EXAMPLES: &[(&str, &str)] = &[
    (
        "twinmesh.fk_request",
        r#"{"schema": "twinmesh.fk_request", "version": 1, "joints": [0.0, 0.3, -0.5, 0.2, 0.0, 0.0]}"#,
    ),
    (
        "twinmesh.ik_request",
        r#"{"schema": "twinmesh.ik_request", "version": 1,
  "pose": {"position_m": [0.035, -0.0646, 0.4043], "rotation": [[0, 0, 1], [-1, 0, 0], [0, -1, 0]]},
  "near": null}"#,
    ),
    (
        "twinmesh.plan_request",
        r#"{"schema": "twinmesh.plan_request", "version": 1,
  "goal": {"joints": [0.5, 0.3, -0.5, 0.2, 0.0, 0.0]}, "options": {"seed": 5}}"#,
    ),
    (
        "twinmesh.rehearse_request",
        r#"{"schema": "twinmesh.rehearse_request", "version": 1,
  "goal": {"joints": [0.5, 0.3, -0.5, 0.2, 0.0, 0.0]}}"#,
    ),
    (
        "twinmesh.execute_request",
        r#"{"schema": "twinmesh.execute_request", "version": 1,
  "goal": {"joints": [0.5, 0.3, -0.5, 0.2, 0.0, 0.0]}, "force": false, "options": {"seed": 5}}"#,
    ),
    (
        "twinmesh.drive_request",
        r#"{"schema": "twinmesh.drive_request", "version": 1, "goal_m": [1.0, 0.5], "speed_m_s": 0.4}"#,
    ),
    (
        "twinmesh.clamp_request",
        r#"{"schema": "twinmesh.clamp_request", "version": 1, "cable_diameter_mm": 2.0, "margin_ma": 5}"#,
    ),
    (
        "twinmesh.joint_trajectory",
        r#"{"schema": "twinmesh.joint_trajectory", "version": 1,
  "header": {"issuer": "my-script", "stamp_ns": 0}, "id": "my-move-1",
  "joint_names": ["joint1", "joint2", "joint3", "joint4", "joint5", "joint6"],
  "points": [{"time_from_start_s": 2.0, "positions": [0.5, 0.3, -0.5, 0.2, 0.0, 0.0]}]}"#,
    ),
    (
        "twinmesh.twist",
        r#"{"schema": "twinmesh.twist", "version": 1,
  "header": {"issuer": "my-script", "stamp_ns": 0}, "linear": 0.3, "angular": 0.2, "timeout_s": 0.5}"#,
    ),
    (
        "twinmesh.gripper_command",
        r#"{"schema": "twinmesh.gripper_command", "version": 1,
  "header": {"issuer": "my-script", "stamp_ns": 0}, "opening_pct": 40.0, "cable_diameter_mm": null}"#,
    ),
    (
        "twinmesh.estop",
        r#"{"schema": "twinmesh.estop", "version": 1,
  "header": {"issuer": "my-script", "stamp_ns": 0}, "engage": true, "reason": "operator"}"#,
    ),
    (
        "twinmesh.mode",
        r#"{"schema": "twinmesh.mode", "version": 1,
  "header": {"issuer": "my-script", "stamp_ns": 0}, "mode": "manual"}"#,
    ),
    (
        "twinmesh.fault_command",
        r#"{"schema": "twinmesh.fault_command", "version": 1,
  "header": {"issuer": "my-script", "stamp_ns": 0}, "fault": "F2", "severity": 0.8}"#,
    ),
];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::keys::{self, Learned};
    use crate::messages::command::CommandKind;
    use crate::messages::telemetry::Stream;

    /// Every key the builders make, with placeholders as arguments.
    fn built() -> Vec<String> {
        let r = "<robot>";
        let mut all: Vec<String> = Stream::ALL.iter().map(|s| keys::telemetry(r, *s)).collect();
        all.extend(CommandKind::ALL.iter().map(|c| keys::command(r, *c)));
        all.extend([
            keys::alive(r),
            keys::twin_state(r),
            keys::twin_fk(r),
            keys::twin_ik(r),
            keys::twin_plan(r),
            keys::twin_rehearse(r),
            keys::twin_execute(r),
            keys::twin_drive(r),
            keys::twin_wire(r),
            keys::twin_plans(r),
            keys::twin_task(r),
            keys::twin_alarms(r),
            keys::twin_diagnosis(r),
            keys::twin_clamp(r),
            keys::twin_stats_reset("<instance>"),
            keys::model("<name>", None),
            keys::model_publish("<name>"),
            keys::model_announce("<name>"),
            keys::twin_stats("<instance>"),
            keys::twin_member("<instance>"),
            keys::twin_learned(r, Learned::ServoModel),
            keys::twin_learned(r, Learned::Task),
            keys::robot_model_index("<model>"),
            keys::robot_model_file("<model>", "<path>"),
        ]);
        all.extend(
            keys::TWIN_COMMAND_KINDS
                .iter()
                .map(|c| keys::twin_command(r, *c)),
        );
        all
    }

    #[test]
    fn the_space_is_the_keys_the_builders_make() {
        let mut patterns: Vec<&str> = SPACE.iter().map(|k| k.pattern).collect();
        let history = "twin/<robot>/history/<stream>";
        assert!(patterns.contains(&history));
        assert_eq!(
            keys::twin_history("r", Stream::Joints),
            "twin/r/history/joints"
        );
        patterns.retain(|p| *p != history);
        let mut built = built();
        built.sort();
        patterns.sort_unstable();
        assert_eq!(patterns, built);
    }

    #[test]
    fn queryables_are_read_act_or_publish_and_the_rest_has_one_writer() {
        for k in SPACE {
            let queried = matches!(k.access, Access::Read | Access::Act | Access::Publish);
            assert_eq!(
                queried,
                k.role == Role::Queryable,
                "{}: {:?} for a {} key",
                k.pattern,
                k.access,
                k.role.as_str()
            );
            // Robot commands and telemetry have the writers the access control grants.
            if k.pattern.starts_with("fleet/<robot>/cmd/") {
                assert_eq!(k.access, Access::Command, "{}", k.pattern);
            }
            if k.pattern.starts_with("fleet/<robot>/telemetry/") {
                assert_eq!(k.access, Access::Edge, "{}", k.pattern);
            }
        }
        // Every service that moves, stops or commands a robot acts.
        for service in ["execute", "drive", "wire", "rehearse", "clamp", "plan"]
            .into_iter()
            .chain(keys::TWIN_COMMAND_KINDS.iter().map(|c| c.as_str()))
        {
            let pattern = format!("twin/<robot>/{service}");
            let k = SPACE.iter().find(|k| k.pattern == pattern).unwrap();
            assert_eq!(k.access, Access::Act, "{pattern}");
        }
    }

    #[test]
    fn every_example_decodes_as_its_document() {
        use crate::messages::{analytics, command as c, motion as m};
        use crate::Document;
        fn check<T: Document>(json: &str) {
            crate::decode::<T>(json.as_bytes()).unwrap_or_else(|e| panic!("{}: {e}", T::SCHEMA));
        }
        for (schema, json) in EXAMPLES {
            match *schema {
                "twinmesh.fk_request" => check::<m::FkRequest>(json),
                "twinmesh.ik_request" => check::<m::IkRequest>(json),
                "twinmesh.plan_request" => check::<m::PlanRequest>(json),
                "twinmesh.rehearse_request" => check::<m::RehearseRequest>(json),
                "twinmesh.execute_request" => check::<m::ExecuteRequest>(json),
                "twinmesh.drive_request" => check::<m::DriveRequest>(json),
                "twinmesh.clamp_request" => check::<analytics::ClampRequest>(json),
                "twinmesh.joint_trajectory" => check::<c::JointTrajectory>(json),
                "twinmesh.twist" => check::<c::TwistCommand>(json),
                "twinmesh.gripper_command" => check::<c::GripperCommand>(json),
                "twinmesh.estop" => check::<c::EStop>(json),
                "twinmesh.mode" => check::<c::ModeCommand>(json),
                "twinmesh.fault_command" => check::<c::FaultCommand>(json),
                other => panic!("no decoder for the example of {other}"),
            }
        }
        // Every request a queryable takes has an example.
        for k in SPACE {
            if let Some(r) = k
                .request
                .filter(|r| *r != "twinmesh.model" && *r != "twinmesh.wire_request")
            {
                assert!(
                    EXAMPLES.iter().any(|(s, _)| *s == r),
                    "{}: no example of {r}",
                    k.pattern
                );
            }
        }
    }

    #[test]
    fn every_document_and_error_named_exists() {
        let known: Vec<&str> = crate::schemas::all().iter().map(|(n, _, _)| *n).collect();
        for k in SPACE {
            for s in k.request.iter().chain(k.payload) {
                // `twinmesh.model` is the `models` crate's document.
                assert!(
                    known.contains(s) || *s == "twinmesh.model",
                    "{}: {s}",
                    k.pattern
                );
            }
            for e in k.errors {
                assert!(
                    !matches!(crate::ErrorCode::parse(e), crate::ErrorCode::Other(_)),
                    "{}: {e}",
                    k.pattern
                );
            }
        }
    }
}
