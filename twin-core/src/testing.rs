//! Documents for the unit tests (compiled for tests only).

use protocol::messages::telemetry::{Header, JointState, Stream};
use protocol::RobotKind;

/// A header of `robot` stamped now, tick = seq.
pub fn header(robot: &str, kind: RobotKind, seq: u64) -> Header {
    Header {
        robot: robot.into(),
        kind,
        seq,
        tick: seq,
        stamp_ns: protocol::time::now_ns(),
    }
}

/// A jetcobot's joints sample (joint 1 at `q0`, the rest at 0): its key and bytes.
pub fn joints(robot: &str, seq: u64, q0: f64) -> (String, Vec<u8>) {
    let d = RobotKind::Jetcobot.description();
    let mut position = vec![0.0; 6];
    position[0] = q0;
    let doc = JointState {
        header: header(robot, RobotKind::Jetcobot, seq),
        names: d.joint_names(),
        position,
        velocity: vec![0.0; 6],
        effort: vec![0.0; 6],
    };
    (
        protocol::keys::telemetry(robot, Stream::Joints),
        protocol::encode(&doc).unwrap_or_default(),
    )
}
