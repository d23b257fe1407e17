//! The twin's alarm events on `twin/<robot>/alarms` (interlock trips, diagnosed faults,
//! current mismatches), numbered per robot.

use std::collections::HashMap;

use protocol::keys;
use protocol::messages::telemetry::{Event, Header, Severity};
use protocol::{EventCode, RobotKind};
use zenoh::Session;

/// An alarm publisher: one sequence number per robot.
#[derive(Debug)]
pub struct Alarms {
    session: Session,
    seq: HashMap<String, u64>,
}

impl Alarms {
    /// Publishes on `session`.
    #[must_use]
    pub fn new(session: Session) -> Self {
        Self {
            session,
            seq: HashMap::new(),
        }
    }

    /// Publishes an event about `robot` (reliable, blocking congestion control: alarms are
    /// never dropped).
    pub async fn raise(
        &mut self,
        robot: &str,
        kind: RobotKind,
        tick: u64,
        severity: Severity,
        code: EventCode,
        message: String,
    ) {
        let seq = self.seq.entry(robot.to_owned()).or_insert(0);
        let alarm = Event {
            header: Header {
                robot: robot.to_owned(),
                kind,
                seq: *seq,
                tick,
                stamp_ns: protocol::time::now_ns(),
            },
            severity,
            code,
            message,
            tick,
            subject: None,
        };
        *seq += 1;
        match protocol::encode(&alarm) {
            Ok(bytes) => {
                if let Err(e) = self
                    .session
                    .put(keys::twin_alarms(robot), bytes)
                    .encoding(zenoh::bytes::Encoding::APPLICATION_JSON)
                    .congestion_control(zenoh::qos::CongestionControl::Block)
                    .await
                {
                    tracing::warn!(robot, "publishing the alarm: {e}");
                }
            }
            Err(e) => tracing::warn!(robot, "encoding the alarm: {e}"),
        }
    }
}
