//! The stable codes of the wire: event codes, error codes and model names.
//!
//! Each is an enum that travels as the same string it always did (`"estop.engaged"`,
//! `"bad_request"`, `"drive-faults"`), so the wire and the Python clients do not change, while
//! our own code names them by variant and the compiler finds every use. A code this build does
//! not know (a newer peer, a third-party bridge) is kept as `Other(text)`: it decodes,
//! re-encodes unchanged and is shown as it came.

use std::borrow::Cow;

/// Declares a string-coded enum: `as_str`, `parse`, `Display`, serde as the string, a JSON
/// Schema of type string, and an `Other(String)` variant for codes this build does not know.
macro_rules! string_codes {
    (
        $(#[$meta:meta])*
        pub enum $name:ident {
            $( $(#[$vmeta:meta])* $variant:ident = $text:literal, )+
        }
    ) => {
        $(#[$meta])*
        #[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub enum $name {
            $( $(#[$vmeta])* $variant, )+
            /// A code this build does not know, kept as it came.
            Other(String),
        }

        impl $name {
            /// Every code this build knows.
            pub const KNOWN: &'static [$name] = &[$($name::$variant),+];

            /// The code as it travels on the wire.
            #[must_use]
            pub fn as_str(&self) -> &str {
                match self {
                    $( $name::$variant => $text, )+
                    $name::Other(s) => s,
                }
            }

            /// The code of a wire string (`Other` for one this build does not know).
            #[must_use]
            pub fn parse(s: &str) -> Self {
                match s {
                    $( $text => $name::$variant, )+
                    other => $name::Other(other.to_owned()),
                }
            }
        }

        impl std::fmt::Display for $name {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(self.as_str())
            }
        }

        impl PartialEq<str> for $name {
            fn eq(&self, other: &str) -> bool {
                self.as_str() == other
            }
        }

        impl PartialEq<&str> for $name {
            fn eq(&self, other: &&str) -> bool {
                self.as_str() == *other
            }
        }

        impl serde::Serialize for $name {
            fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
                s.serialize_str(self.as_str())
            }
        }

        impl<'de> serde::Deserialize<'de> for $name {
            fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
                let s = <Cow<'de, str> as serde::Deserialize>::deserialize(d)?;
                Ok(Self::parse(&s))
            }
        }

        impl schemars::JsonSchema for $name {
            fn schema_name() -> Cow<'static, str> {
                Cow::Borrowed(stringify!($name))
            }

            fn json_schema(_: &mut schemars::SchemaGenerator) -> schemars::Schema {
                let known: Vec<&str> = vec![$($text),+];
                schemars::json_schema!({
                    "type": "string",
                    "description": format!("one of {known:?}, or a code a newer peer sends"),
                })
            }
        }
    };
}

string_codes! {
    /// The code of an [`Event`](crate::messages::telemetry::Event): what a controller reports
    /// on `fleet/<robot>/telemetry/events` and what the twin raises on `twin/<robot>/alarms`.
    pub enum EventCode {
        /// The emergency stop engaged (the robot halted).
        EstopEngaged = "estop.engaged",
        /// The emergency stop was released.
        EstopReleased = "estop.released",
        /// A command was refused (malformed, wrong mode, e-stop engaged, device silent).
        CommandRejected = "command.rejected",
        /// A trajectory was accepted and starts at the next tick.
        TrajectoryAccepted = "trajectory.accepted",
        /// A trajectory reached its last point.
        TrajectoryCompleted = "trajectory.completed",
        /// A trajectory stopped before its end.
        TrajectoryAborted = "trajectory.aborted",
        /// A trajectory id that was already executed (dispatch is idempotent).
        TrajectoryDuplicate = "trajectory.duplicate",
        /// The test bench injected (or cleared) a drive fault.
        FaultInjected = "fault.injected",
        /// The controller's mode changed.
        ModeChanged = "mode.changed",
        /// The gripper motor current passed its limit (controller fault, twin interlock).
        GripperOvercurrent = "gripper.overcurrent",
        /// The measured gripper current left the deployed model's prediction.
        GripperCurrentMismatch = "gripper.current_mismatch",
        /// The twin's interlock e-stopped a robot for its gripper current.
        InterlockGripperOvercurrent = "interlock.gripper.overcurrent",
        /// The twin's interlock e-stopped a robot that came closer to an obstacle than the
        /// collision radius.
        InterlockProximity = "interlock.proximity",
        /// A robot's own readings stayed impossible for its model (outside the joint limits,
        /// non-finite, faster than it can move): the twin stopped mirroring them and raised
        /// this alarm; its interlocks act on the last plausible state.
        SensorFault = "sensor.fault",
        /// A robot's readings are plausible again after a sensor fault.
        SensorFaultCleared = "sensor.fault_cleared",
        /// The online diagnosis found a drive fault.
        DiagnosisFault = "diagnosis.fault",
        /// The online diagnosis is back to normal (F0).
        DiagnosisCleared = "diagnosis.cleared",
    }
}

string_codes! {
    /// The code of an [`ErrorReply`](crate::messages::twin::ErrorReply) (and of the web
    /// HMI's error bodies): stable, so clients can act on it.
    pub enum ErrorCode {
        /// The request document is malformed or inconsistent.
        BadRequest = "bad_request",
        /// A query parameter is malformed.
        BadParameters = "bad_parameters",
        /// No robot of that id is mirrored.
        UnknownRobot = "unknown_robot",
        /// No robot kind of that name.
        UnknownKind = "unknown_kind",
        /// The robot id cannot be used in a key.
        BadRobotId = "bad_robot_id",
        /// The stream name is not a telemetry stream.
        BadStream = "bad_stream",
        /// The robot has no arm (a jackal asked for FK, IK or a plan).
        NoArm = "no_arm",
        /// The robot has no gripper.
        NoGripper = "no_gripper",
        /// The robot is not a mobile base.
        NotMobile = "not_mobile",
        /// The wiring task needs a wiring robot.
        NotAWiringRobot = "not_a_wiring_robot",
        /// The robot is offline.
        Offline = "offline",
        /// The robot's state is replayed: the twin never commands it.
        Replayed = "replayed",
        /// The start configuration collides.
        StartInCollision = "start_in_collision",
        /// The goal configuration (or every IK solution of the goal pose) collides.
        GoalInCollision = "goal_in_collision",
        /// No IK solution: the pose is out of reach.
        Unreachable = "unreachable",
        /// The pose is at a singularity the IK cannot resolve.
        Singular = "singular",
        /// Every IK solution is outside the joint limits.
        OutOfLimits = "out_of_limits",
        /// Out of time (planning, waiting for the robot).
        Timeout = "timeout",
        /// The rehearsal on the virtual robot found a violation.
        RehearsalFailed = "rehearsal_failed",
        /// The robot did not acknowledge the trajectory.
        NotAcknowledged = "not_acknowledged",
        /// The robot had executed that trajectory id already.
        Duplicate = "duplicate",
        /// The robot refused the command.
        Rejected = "rejected",
        /// The command could not be sent (no subscriber reachable).
        NotSent = "not_sent",
        /// The mesh failed (Zenoh).
        Link = "link",
        /// The service did not answer in time.
        NoReply = "no_reply",
        /// The twin runs without interlocks and refuses to dispatch what needs them.
        InterlocksOff = "interlocks_off",
        /// The blueprint is malformed.
        BadBlueprint = "bad_blueprint",
        /// The model document is malformed or does not check.
        BadModel = "bad_model",
        /// No model of that name is deployed.
        NoModel = "no_model",
        /// The registry has no model matching the key.
        UnknownModel = "unknown_model",
        /// No diagnosis yet.
        NoDiagnosis = "no_diagnosis",
        /// The clamping model has no opening that keeps the current below the damage level.
        NoSafeOpening = "no_safe_opening",
        /// Not found (a model version, a page).
        NotFound = "not_found",
        /// The recorder does not run.
        NotRecording = "not_recording",
        /// Reading the recorded history failed.
        History = "history",
        /// The registry's storage failed.
        Storage = "storage",
        /// The web HMI's API without a valid operator token or session.
        Unauthorized = "unauthorized",
        /// Too many failed logins from one address: wait and retry.
        TooManyAttempts = "too_many_attempts",
        /// The request is larger than the service takes.
        TooLarge = "too_large",
        /// Something failed inside the service.
        Internal = "internal",
    }
}

string_codes! {
    /// A model's name in the registry (`analytics/models/<name>/...`).
    pub enum ModelName {
        /// Seed 001's GA-BP drive-fault classifier.
        DriveFaults = "drive-faults",
        /// Seed 000's PSO-BP gripper current regressor.
        GripperCurrent = "gripper-current",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_travel_as_their_strings() {
        for c in EventCode::KNOWN {
            let json = serde_json::to_string(c).unwrap_or_default();
            assert_eq!(json, format!("\"{}\"", c.as_str()));
            let back: EventCode =
                serde_json::from_str(&json).unwrap_or(EventCode::Other(String::new()));
            assert_eq!(&back, c);
        }
        for c in ErrorCode::KNOWN {
            assert_eq!(ErrorCode::parse(c.as_str()), *c);
        }
        assert_eq!(ModelName::parse("drive-faults"), ModelName::DriveFaults);
    }

    #[test]
    fn unknown_codes_are_kept() {
        let e: EventCode =
            serde_json::from_str("\"vendor.custom\"").unwrap_or(EventCode::EstopEngaged);
        assert_eq!(e, EventCode::Other("vendor.custom".into()));
        assert_eq!(
            serde_json::to_string(&e).unwrap_or_default(),
            "\"vendor.custom\""
        );
    }

    #[test]
    fn known_codes_are_unique() {
        let mut seen = std::collections::HashSet::new();
        for c in EventCode::KNOWN {
            assert!(seen.insert(c.as_str()), "{c} twice");
        }
        let mut seen = std::collections::HashSet::new();
        for c in ErrorCode::KNOWN {
            assert!(seen.insert(c.as_str()), "{c} twice");
        }
    }
}
