//! A device poll turned into the telemetry documents an emulated controller would publish: the
//! same schemas on the same keys, so the twin cannot tell a bridged robot from an emulated one
//! except by its `faults` and its rate.

use std::collections::HashMap;

use protocol::messages::telemetry::{
    ControllerMode, ControllerStatus, GripperState, Header, JointState,
};

use super::mapping::{Mapping, ReadField};

/// Sequence numbers per stream of one bridged robot.
#[derive(Debug, Default, Clone, Copy, PartialEq, Eq)]
pub struct Seqs {
    /// Joints stream.
    pub joints: u64,
    /// Gripper stream.
    pub gripper: u64,
    /// Status stream.
    pub status: u64,
}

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
                header: header(seqs.joints),
                names: names.clone(),
                position: (0..n).map(|i| get(ReadField::JointPosition(i))).collect(),
                velocity: (0..n).map(|i| get(ReadField::JointVelocity(i))).collect(),
                effort: vec![0.0; n],
            };
            seqs.joints += 1;
            doc
        });
    let gripper =
        has(|f| matches!(f, ReadField::GripperOpening | ReadField::GripperCurrent)).then(|| {
            let doc = GripperState {
                header: header(seqs.gripper),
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
            seqs.gripper += 1;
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
            header: header(seqs.status),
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
        seqs.status += 1;
        doc
    });
    PollDocuments {
        joints,
        gripper,
        status,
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
        assert_eq!(
            seqs,
            Seqs {
                joints: 2,
                gripper: 2,
                status: 2
            }
        );
    }
}
