//! A device poll turned into the telemetry documents an emulated controller would publish: the
//! same schemas on the same keys, so the twin cannot tell a bridged robot from an emulated one
//! except by its `faults` and its rate.

use std::collections::HashMap;

use protocol::messages::telemetry::{
    ControllerMode, ControllerStatus, Event, GripperState, Header, JointState, Severity, Stream,
};
use protocol::{EventCode, PerStream};

use super::mapping::{Mapping, ReadField};

/// Sequence numbers per stream of one bridged robot.
pub type Seqs = PerStream<u64>;

/// The documents of one poll (a stream is absent when the mapping maps none of its fields).
#[derive(Debug, Clone, PartialEq)]
pub struct PollDocuments {
    /// Joint positions and velocities (unmapped joints: 0, and named in `faults`).
    pub joints: Option<JointState>,
    /// Gripper opening and current.
    pub gripper: Option<GripperState>,
    /// Mode and e-stop.
    pub status: Option<ControllerStatus>,
}

/// Builds the documents of a poll from the decoded `values` (protocol units) at `tick` and
/// `stamp_ns`, advancing `seqs` for each stream produced.
#[must_use]
pub fn documents<S: std::hash::BuildHasher>(
    m: &Mapping,
    values: &HashMap<ReadField, f64, S>,
    tick: u64,
    stamp_ns: u64,
    seqs: &mut Seqs,
) -> PollDocuments {
    let header = |seq: u64| Header {
        robot: m.robot.clone(),
        kind: m.kind,
        seq,
        tick,
        stamp_ns,
    };
    let names = m.kind.description().joint_names();
    let has = |f: fn(&ReadField) -> bool| values.keys().any(f);
    let joints = has(|f| matches!(f, ReadField::JointPosition(_) | ReadField::JointVelocity(_)))
        .then(|| {
            let n = names.len();
            let get = |f: ReadField| values.get(&f).copied().unwrap_or(0.0);
            let doc = JointState {
                header: header(seqs[Stream::Joints]),
                names: names.clone(),
                position: (0..n).map(|i| get(ReadField::JointPosition(i))).collect(),
                velocity: (0..n).map(|i| get(ReadField::JointVelocity(i))).collect(),
                effort: vec![0.0; n],
            };
            seqs[Stream::Joints] += 1;
            doc
        });
    let gripper =
        has(|f| matches!(f, ReadField::GripperOpening | ReadField::GripperCurrent)).then(|| {
            let doc = GripperState {
                header: header(seqs[Stream::Gripper]),
                opening_pct: values
                    .get(&ReadField::GripperOpening)
                    .copied()
                    .unwrap_or(0.0),
                current_ma: values
                    .get(&ReadField::GripperCurrent)
                    .copied()
                    .unwrap_or(0.0),
                gripping: false,
                cable_diameter_mm: None,
                commanded_pct: None,
            };
            seqs[Stream::Gripper] += 1;
            doc
        });
    let status = has(|f| matches!(f, ReadField::Estop | ReadField::Manual)).then(|| {
        let estop = values.get(&ReadField::Estop).is_some_and(|v| *v != 0.0);
        let manual = values.get(&ReadField::Manual).is_some_and(|v| *v != 0.0);
        let unmapped: Vec<String> = names
            .iter()
            .enumerate()
            .filter(|(i, _)| !values.contains_key(&ReadField::JointPosition(*i)))
            .map(|(_, n)| format!("bridge: {n} position not mapped"))
            .collect();
        let doc = ControllerStatus {
            header: header(seqs[Stream::Status]),
            mode: if manual {
                ControllerMode::Manual
            } else {
                ControllerMode::Auto
            },
            estop,
            estop_reason: estop.then(|| "device".to_owned()),
            tick,
            control_rate_hz: m.poll_hz,
            trajectory: None,
            faults: unmapped,
        };
        seqs[Stream::Status] += 1;
        doc
    });
    PollDocuments {
        joints,
        gripper,
        status,
    }
}

/// What the bridge has to say about the device: an event's severity, code, text and subject.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Note {
    /// Severity.
    pub severity: Severity,
    /// Event code (the emulated controller's codes: `trajectory.accepted`, `estop.engaged`...).
    pub code: EventCode,
    /// Text.
    pub message: String,
    /// The trajectory id it is about.
    pub subject: Option<String>,
}

/// The event document of `note` at `tick`, advancing the events sequence.
#[must_use]
pub fn event(m: &Mapping, note: Note, tick: u64, stamp_ns: u64, seqs: &mut Seqs) -> Event {
    let doc = Event {
        header: Header {
            robot: m.robot.clone(),
            kind: m.kind,
            seq: seqs[Stream::Events],
            tick,
            stamp_ns,
        },
        severity: note.severity,
        code: note.code,
        message: note.message,
        tick,
        subject: note.subject,
    };
    seqs[Stream::Events] += 1;
    doc
}

/// How long a device may take to report `status.moving` after a move was written, s.
pub const START_TIMEOUT_S: f64 = 5.0;

/// A move written to the device and not yet over.
#[derive(Debug, Clone, PartialEq)]
struct Pending {
    id: String,
    since_s: f64,
    seen_moving: bool,
}

/// Follows the device's e-stop and moves across polls and turns them into the events an
/// emulated controller raises: `estop.engaged`/`estop.released` when the e-stop point changes,
/// `trajectory.completed` when `status.moving` went up and down again after a move was
/// written, `trajectory.aborted` on an e-stop during the move or when the device never
/// reports it moving. Without a `status.moving` point a move is accepted and never reported
/// complete.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Tracker {
    estop: Option<bool>,
    pending: Option<Pending>,
}

impl Tracker {
    /// A move `id` was written at `now_s`: the acceptance event.
    pub fn accepted(&mut self, m: &Mapping, id: &str, now_s: f64) -> Note {
        let superseded = self
            .pending
            .take()
            .map(|o| format!(" (superseding {})", o.id))
            .unwrap_or_default();
        let follows = m.reads.iter().any(|p| p.field == ReadField::Moving);
        if follows {
            self.pending = Some(Pending {
                id: id.to_owned(),
                since_s: now_s,
                seen_moving: false,
            });
        }
        Note {
            severity: Severity::Info,
            code: EventCode::TrajectoryAccepted,
            message: format!(
                "trajectory {id} accepted: its goal written to {}{}{superseded}",
                m.address,
                if follows {
                    ""
                } else {
                    "; the mapping has no status.moving, so its end is not reported"
                }
            ),
            subject: Some(id.to_owned()),
        }
    }

    /// The events of one poll's `values` at `now_s`.
    pub fn poll<S: std::hash::BuildHasher>(
        &mut self,
        values: &HashMap<ReadField, f64, S>,
        now_s: f64,
    ) -> Vec<Note> {
        let mut out = Vec::new();
        if let Some(estop) = values.get(&ReadField::Estop).map(|v| *v != 0.0) {
            if self.estop != Some(estop) && (estop || self.estop.is_some()) {
                out.push(Note {
                    severity: if estop {
                        Severity::Alarm
                    } else {
                        Severity::Info
                    },
                    code: if estop {
                        EventCode::EstopEngaged
                    } else {
                        EventCode::EstopReleased
                    },
                    message: if estop {
                        "e-stop engaged: device e-stop point set".into()
                    } else {
                        "e-stop released: device e-stop point cleared".into()
                    },
                    subject: None,
                });
            }
            self.estop = Some(estop);
            if estop {
                if let Some(p) = self.pending.take() {
                    out.push(Note {
                        severity: Severity::Warning,
                        code: EventCode::TrajectoryAborted,
                        message: format!("trajectory {} aborted: e-stop engaged", p.id),
                        subject: Some(p.id),
                    });
                }
            }
        }
        let moving = values.get(&ReadField::Moving).map(|v| *v != 0.0);
        if let (Some(p), Some(moving)) = (self.pending.as_mut(), moving) {
            if moving {
                p.seen_moving = true;
            } else if p.seen_moving {
                out.push(Note {
                    severity: Severity::Info,
                    code: EventCode::TrajectoryCompleted,
                    message: format!(
                        "trajectory {} completed in {:.3} s (device)",
                        p.id,
                        now_s - p.since_s
                    ),
                    subject: Some(p.id.clone()),
                });
                self.pending = None;
            } else if now_s - p.since_s > START_TIMEOUT_S {
                out.push(Note {
                    severity: Severity::Warning,
                    code: EventCode::TrajectoryAborted,
                    message: format!(
                        "trajectory {} aborted: the device did not report it moving within {START_TIMEOUT_S} s",
                        p.id
                    ),
                    subject: Some(p.id.clone()),
                });
                self.pending = None;
            }
        }
        out
    }

    /// The device stopped answering: a pending move is aborted.
    pub fn lost(&mut self) -> Option<Note> {
        self.estop = None;
        self.pending.take().map(|p| Note {
            severity: Severity::Warning,
            code: EventCode::TrajectoryAborted,
            message: format!("trajectory {} aborted: the device stopped answering", p.id),
            subject: Some(p.id),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::super::mapping::parse;
    use super::*;

    #[test]
    fn a_poll_becomes_valid_documents_of_the_kind() {
        let m = parse(
            r#"robot = "w-1"
kind = "wiring7"
source = "modbus"
address = "127.0.0.1:5020"
[[read]]
field = "joints.position.rail"
register = 0
[[read]]
field = "gripper.current_ma"
register = 1
[[read]]
field = "status.estop"
register = 2
"#,
        )
        .unwrap();
        let values = HashMap::from([
            (ReadField::JointPosition(0), 1.5),
            (ReadField::GripperCurrent, 42.0),
            (ReadField::Estop, 1.0),
        ]);
        let mut seqs = Seqs::default();
        let d = documents(&m, &values, 7, 1_000, &mut seqs);
        let j = d.joints.unwrap();
        assert_eq!(j.names.len(), 7);
        assert!((j.position[0] - 1.5).abs() < 1e-12);
        assert_eq!((j.header.seq, j.header.tick), (0, 7));
        let g = d.gripper.unwrap();
        assert!((g.current_ma - 42.0).abs() < 1e-12);
        let s = d.status.unwrap();
        assert!(s.estop);
        assert_eq!(s.faults.len(), 6, "{:?}", s.faults);
        // Every document passes the codec's checks, as an emulated robot's would.
        protocol::decode::<JointState>(&protocol::encode(&j).unwrap()).unwrap();
        protocol::decode::<GripperState>(&protocol::encode(&g).unwrap()).unwrap();
        protocol::decode::<ControllerStatus>(&protocol::encode(&s).unwrap()).unwrap();
        let _ = documents(&m, &values, 8, 2_000, &mut seqs);
        assert_eq!(seqs, PerStream([2, 2, 0, 2, 0]));
    }
}

#[cfg(test)]
mod tracker_tests {
    use super::super::mapping::parse;
    use super::*;

    fn mapping(moving: bool) -> Mapping {
        let mut text = String::from(
            r#"robot = "w-1"
kind = "wiring7"
source = "modbus"
address = "127.0.0.1:5020"
[[read]]
field = "status.estop"
register = 0
type = "bool"
"#,
        );
        if moving {
            text.push_str("[[read]]\nfield = \"status.moving\"\nregister = 1\ntype = \"bool\"\n");
        }
        parse(&text).unwrap()
    }

    fn poll(estop: f64, moving: f64) -> HashMap<ReadField, f64> {
        HashMap::from([(ReadField::Estop, estop), (ReadField::Moving, moving)])
    }

    fn codes(n: &[Note]) -> Vec<&str> {
        n.iter().map(|n| n.code.as_str()).collect()
    }

    #[test]
    fn a_move_completes_when_the_device_stops_moving_after_it_started() {
        let m = mapping(true);
        let mut t = Tracker::default();
        assert!(
            t.poll(&poll(0.0, 0.0), 0.0).is_empty(),
            "released at start: no event"
        );
        assert_eq!(t.accepted(&m, "a", 1.0).code, EventCode::TrajectoryAccepted);
        // Not started yet: the device has not taken the move.
        assert!(t.poll(&poll(0.0, 0.0), 1.02).is_empty());
        assert!(t.poll(&poll(0.0, 1.0), 1.04).is_empty());
        let n = t.poll(&poll(0.0, 0.0), 3.0);
        assert_eq!(codes(&n), ["trajectory.completed"]);
        assert_eq!(n[0].subject.as_deref(), Some("a"));
        assert!(t.poll(&poll(0.0, 0.0), 3.1).is_empty());
    }

    #[test]
    fn estop_changes_abort_a_move_and_silence_times_out() {
        let m = mapping(true);
        let mut t = Tracker::default();
        let _ = t.poll(&poll(0.0, 0.0), 0.0);
        let _ = t.accepted(&m, "a", 0.0);
        let _ = t.poll(&poll(0.0, 1.0), 0.1);
        assert_eq!(
            codes(&t.poll(&poll(1.0, 1.0), 0.2)),
            ["estop.engaged", "trajectory.aborted"]
        );
        assert_eq!(codes(&t.poll(&poll(0.0, 0.0), 0.3)), ["estop.released"]);
        let _ = t.accepted(&m, "b", 1.0);
        assert!(t.poll(&poll(0.0, 0.0), 5.9).is_empty());
        assert_eq!(codes(&t.poll(&poll(0.0, 0.0), 6.1)), ["trajectory.aborted"]);
        let _ = t.accepted(&m, "c", 7.0);
        assert_eq!(t.lost().map(|n| n.code), Some(EventCode::TrajectoryAborted));
    }

    #[test]
    fn without_a_moving_point_a_move_is_only_accepted() {
        let m = mapping(false);
        let mut t = Tracker::default();
        let n = t.accepted(&m, "a", 0.0);
        assert!(n.message.contains("no status.moving"), "{}", n.message);
        assert!(t
            .poll(&HashMap::from([(ReadField::Estop, 0.0)]), 10.0)
            .is_empty());
        assert_eq!(t.lost(), None);
    }
}
