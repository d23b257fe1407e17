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
}

const fn published(
    pattern: &'static str,
    by: &'static str,
    payload: &'static [&'static str],
    note: &'static str,
) -> KeySpec {
    KeySpec {
        pattern,
        role: Role::Published,
        by,
        request: None,
        payload,
        errors: &[],
        note,
    }
}

const fn queryable(
    pattern: &'static str,
    by: &'static str,
    request: Option<&'static str>,
    payload: &'static [&'static str],
    errors: &'static [&'static str],
    note: &'static str,
) -> KeySpec {
    KeySpec {
        pattern,
        role: Role::Queryable,
        by,
        request,
        payload,
        errors,
        note,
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
    ),
    published(
        "fleet/<robot>/telemetry/gripper",
        "edge agent, every control tick (robots with a gripper)",
        &["twinmesh.gripper_state"],
        "",
    ),
    published(
        "fleet/<robot>/telemetry/drive",
        "edge agent, every control tick (mobile robots)",
        &["twinmesh.drive_state"],
        "",
    ),
    published(
        "fleet/<robot>/telemetry/status",
        "edge agent, on every change and at `--status-rate-hz`",
        &["twinmesh.controller_status"],
        "Never dropped (congestion control `Block`).",
    ),
    published(
        "fleet/<robot>/telemetry/events",
        "edge agent, when something happens",
        &["twinmesh.event"],
        "Never dropped.",
    ),
    published(
        "fleet/<robot>/cmd/trajectory",
        "the twin, twinctl, any client",
        &["twinmesh.joint_trajectory"],
        "Priority `InteractiveHigh`. The agent acknowledges on its events.",
    ),
    published(
        "fleet/<robot>/cmd/twist",
        "the twin, twinctl, any client (mobile robots)",
        &["twinmesh.twist"],
        "",
    ),
    published(
        "fleet/<robot>/cmd/gripper",
        "the twin, twinctl, any client",
        &["twinmesh.gripper_command"],
        "",
    ),
    published(
        "fleet/<robot>/cmd/estop",
        "the twin's interlocks, twinctl, any client",
        &["twinmesh.estop"],
        "Priority `RealTime`, express: ahead of all other traffic.",
    ),
    published(
        "fleet/<robot>/cmd/mode",
        "twinctl, any client",
        &["twinmesh.mode"],
        "",
    ),
    published(
        "fleet/<robot>/cmd/fault",
        "twinctl fault (the emulated jackal's test bench)",
        &["twinmesh.fault_command"],
        "Injects a drive fault F0-F5 into an emulated jackal.",
    ),
    KeySpec {
        pattern: "fleet/<robot>/alive",
        role: Role::Liveliness,
        by: "edge agent, while the robot is served",
        request: None,
        payload: &[],
        errors: &[],
        note: "A bridged device's agent holds it only while the device answers.",
    },
    queryable(
        "twin/<robot>/state",
        "twin-core; `twin/*/state` answers once per robot",
        None,
        &["twinmesh.twin_state"],
        &[],
        "Parameters `kind=<kind>;online=<bool>` filter the robots.",
    ),
    queryable(
        "twin/<robot>/fk",
        "twin-core",
        Some("twinmesh.fk_request"),
        &["twinmesh.fk_reply"],
        &["no_arm", "unknown_robot"],
        "Without a payload: the mirrored joints.",
    ),
    queryable(
        "twin/<robot>/ik",
        "twin-core",
        Some("twinmesh.ik_request"),
        &["twinmesh.ik_reply"],
        &["unreachable", "no_arm", "unknown_robot"],
        "",
    ),
    queryable(
        "twin/<robot>/plan",
        "twin-core",
        Some("twinmesh.plan_request"),
        &["twinmesh.plan_reply"],
        PLAN_ERRORS,
        "The start defaults to the mirrored joints.",
    ),
    queryable(
        "twin/<robot>/rehearse",
        "twin-core",
        Some("twinmesh.rehearse_request"),
        &["twinmesh.rehearse_reply"],
        PLAN_ERRORS,
        "A goal is planned first; a trajectory is rehearsed as given.",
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
    ),
    published(
        "twin/<robot>/task",
        "twin-core, every 100 ms while a wiring task runs",
        &["twinmesh.task_progress"],
        "",
    ),
    published(
        "twin/<robot>/alarms",
        "twin-core, when an interlock trips or a model sees something",
        &["twinmesh.event"],
        "",
    ),
    KeySpec {
        pattern: "twin/<robot>/diagnosis",
        role: Role::Published,
        by: "twin-core, every 16 drive samples of a moving jackal; also a queryable (the latest)",
        request: None,
        payload: &["twinmesh.diagnosis"],
        errors: &["no_diagnosis"],
        note: "",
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
    ),
    queryable(
        "twin/<robot>/clamp",
        "twin-core (the deployed gripper-current model)",
        Some("twinmesh.clamp_request"),
        &["twinmesh.clamp_reply"],
        &["no_model", "no_safe_opening", "no_gripper"],
        "Or parameters `cable_diameter_mm=2.0;margin_ma=5`.",
    ),
    queryable(
        "analytics/models/<name>/latest",
        "the model registry (`cloud-analytics registry`)",
        None,
        &["twinmesh.model"],
        &["unknown_model"],
        "Also `analytics/models/<name>/v<N>`; wildcards answer per model and version.",
    ),
    queryable(
        "analytics/models/<name>/publish",
        "the model registry",
        Some("twinmesh.model"),
        &["twinmesh.publish_reply"],
        &["bad_model", "storage"],
        "",
    ),
    published(
        "analytics/models/<name>/announce",
        "the model registry, on every publication and at its start",
        &["twinmesh.model_announcement"],
        "",
    ),
    queryable(
        "twin/@core/<instance>/stats",
        "twin-core",
        None,
        &["twinmesh.twin_stats"],
        &[],
        "Parameter `reset=true` resets the counters.",
    ),
    KeySpec {
        pattern: "twin/@core/<instance>/member",
        role: Role::Liveliness,
        by: "twin-core --shard, while the instance is a member",
        request: None,
        payload: &[],
        errors: &[],
        note: "The members share the fleet by rendezvous hashing over these tokens.",
    },
    KeySpec {
        pattern: "twin/@learned/<robot>/servo-model",
        role: Role::Stored,
        by: "twin-core, after every execution",
        request: None,
        payload: &["twinmesh.learned_servo_model"],
        errors: &[],
        note: "Read back by the robot's next owner (a take-over, a restart).",
    },
    KeySpec {
        pattern: "twin/@learned/<robot>/task",
        role: Role::Stored,
        by: "twin-core, on every wiring task's progress",
        request: None,
        payload: &["twinmesh.task_progress"],
        errors: &[],
        note: "",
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
            keys::model("<name>", None),
            keys::model_publish("<name>"),
            keys::model_announce("<name>"),
            keys::twin_stats("<instance>"),
            keys::twin_member("<instance>"),
            keys::twin_learned(r, Learned::ServoModel),
            keys::twin_learned(r, Learned::Task),
        ]);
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
