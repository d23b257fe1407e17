//! Counting and logging rejected telemetry.

use std::collections::BTreeMap;

use parking_lot::Mutex;
use protocol::DecodeError;

/// Why a telemetry sample was not applied.
#[derive(Debug, thiserror::Error)]
pub enum Rejection {
    /// The key is not `fleet/<robot>/telemetry/<stream>`.
    #[error("key `{0}` is not a telemetry key fleet/<robot>/telemetry/<stream>")]
    BadKey(String),
    /// The stream is not one of Twinmesh's.
    #[error("unknown telemetry stream `{0}`; known: {known}", known = protocol::messages::telemetry::Stream::known())]
    UnknownStream(String),
    /// The document did not decode.
    #[error(transparent)]
    Decode(#[from] DecodeError),
    /// The header names another robot than the key.
    #[error("document is from robot `{header}` but was published on the key of `{key}`")]
    RobotMismatch {
        /// Robot of the key.
        key: String,
        /// Robot of the header.
        header: String,
    },
    /// The robot's kind changed.
    #[error("robot `{robot}` is mirrored as a {known}, the document says {found}")]
    KindMismatch {
        /// Robot id.
        robot: String,
        /// Kind mirrored.
        known: String,
        /// Kind of the document.
        found: String,
    },
    /// Joint names do not match the robot description.
    #[error(
        "robot `{robot}`: joint names {found:?} do not match the {kind} description {expected:?}"
    )]
    JointMismatch {
        /// Robot id.
        robot: String,
        /// Kind.
        kind: String,
        /// Expected names.
        expected: Vec<String>,
        /// Names found.
        found: Vec<String>,
    },
    /// A robot that is not mirrored yet and has no liveliness token.
    #[error("robot `{0}` is not announced (no liveliness token fleet/{0}/alive): its telemetry does not create it")]
    Unannounced(String),
    /// A robot the configuration does not name.
    #[error("robot `{0}` is not one of this twin's robots (--robot-id)")]
    NotConfigured(String),
    /// The mirror holds its most robots.
    #[error("robot `{robot}` not mirrored: this twin already mirrors its most robots ({max}, --max-robots)")]
    RobotLimit {
        /// Robot id.
        robot: String,
        /// The bound.
        max: usize,
    },
    /// A sample of a mirrored robot from another source than the robot's own agent.
    #[error("robot `{robot}`: sample from session {found} while the robot's agent is {bound}")]
    ForeignSource {
        /// Robot id.
        robot: String,
        /// The bound source.
        bound: String,
        /// The sample's source.
        found: String,
    },
    /// A reading impossible for the robot's model.
    #[error("robot `{robot}`: impossible {stream} reading: {why}")]
    Implausible {
        /// Robot id.
        robot: String,
        /// The stream.
        stream: protocol::messages::telemetry::Stream,
        /// What is impossible.
        why: String,
    },
    /// A stamp further ahead of the twin's clock than the skew window.
    #[error(
        "robot `{robot}`: stamp {ahead_ms} ms ahead of the twin's clock (window {window_ms} ms)"
    )]
    FutureStamp {
        /// Robot id.
        robot: String,
        /// How far ahead, ms.
        ahead_ms: u64,
        /// The window, ms.
        window_ms: u64,
    },
}

impl Rejection {
    /// A short stable label for counting.
    #[must_use]
    pub fn reason(&self) -> &'static str {
        match self {
            Rejection::BadKey(_) => "bad_key",
            Rejection::UnknownStream(_) => "unknown_stream",
            Rejection::Decode(e) => e.reason(),
            Rejection::RobotMismatch { .. } => "robot_mismatch",
            Rejection::KindMismatch { .. } => "kind_mismatch",
            Rejection::JointMismatch { .. } => "joint_mismatch",
            Rejection::Unannounced(_) => "unannounced",
            Rejection::NotConfigured(_) => "not_configured",
            Rejection::RobotLimit { .. } => "robot_limit",
            Rejection::ForeignSource { .. } => "foreign_source",
            Rejection::Implausible { .. } => "implausible",
            Rejection::FutureStamp { .. } => "future_stamp",
        }
    }
}

/// Rejection counters by reason; logs the first rejections of each reason and then every
/// 1000th, so a flood of bad input cannot flood the log.
#[derive(Debug, Default)]
pub struct Rejections {
    counts: Mutex<BTreeMap<&'static str, u64>>,
}

impl Rejections {
    pub(crate) fn record(&self, key: &str, r: &Rejection) {
        let n = {
            let mut c = self.counts.lock();
            let n = c.entry(r.reason()).or_insert(0);
            *n += 1;
            *n
        };
        if n <= 10 || n % 1000 == 0 {
            tracing::warn!(
                key,
                reason = r.reason(),
                count = n,
                "telemetry rejected: {r}"
            );
        }
    }

    /// Counts by reason.
    #[must_use]
    pub fn counts(&self) -> BTreeMap<String, u64> {
        self.counts
            .lock()
            .iter()
            .map(|(k, v)| ((*k).to_owned(), *v))
            .collect()
    }

    pub(crate) fn reset(&self) {
        self.counts.lock().clear();
    }
}
