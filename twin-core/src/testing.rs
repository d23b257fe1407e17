//! Documents for the unit tests (compiled for tests only).

use protocol::messages::telemetry::{Header, JointState, Stream};
use protocol::RobotKind;

/// An executor on `session` with nominal servo models (its learned state has no storage to
/// go to: the puts find no subscriber).
pub fn executor(
    session: zenoh::Session,
    mirror: std::sync::Arc<crate::mirror::Mirror>,
    taps: std::sync::Arc<crate::taps::Taps>,
) -> crate::execute::Executor {
    let models = std::sync::Arc::new(crate::services::rehearse::ServoModels::default());
    let (learned, _restorer) = crate::learned::Learned::start(
        &session,
        "test",
        std::sync::Arc::clone(&models),
        std::sync::Arc::clone(&mirror),
    );
    crate::execute::Executor {
        session,
        mirror,
        taps,
        models,
        learned,
        issuer: "twin-core/test".into(),
    }
}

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

/// A joints sample of any arm kind at `position`: its key and bytes.
pub fn arm_joints(robot: &str, kind: RobotKind, seq: u64, position: &[f64]) -> (String, Vec<u8>) {
    let d = kind.description();
    let doc = JointState {
        header: header(robot, kind, seq),
        names: d.joint_names(),
        position: position.to_vec(),
        velocity: vec![0.0; position.len()],
        effort: vec![0.0; position.len()],
    };
    (
        protocol::keys::telemetry(robot, Stream::Joints),
        protocol::encode(&doc).unwrap_or_default(),
    )
}

/// A gripper sample drawing `current_ma` while gripping a 2 mm cable: its key and bytes.
pub fn gripper(robot: &str, kind: RobotKind, seq: u64, current_ma: f64) -> (String, Vec<u8>) {
    let doc = protocol::messages::telemetry::GripperState {
        header: header(robot, kind, seq),
        opening_pct: 40.0,
        current_ma,
        gripping: true,
        cable_diameter_mm: Some(2.0),
        commanded_pct: Some(40.0),
    };
    (
        protocol::keys::telemetry(robot, Stream::Gripper),
        protocol::encode(&doc).unwrap_or_default(),
    )
}

/// A status sample, e-stopped or not: its key and bytes.
pub fn status(robot: &str, kind: RobotKind, seq: u64, estop: bool) -> (String, Vec<u8>) {
    let doc = protocol::messages::telemetry::ControllerStatus {
        header: header(robot, kind, seq),
        mode: protocol::messages::telemetry::ControllerMode::Auto,
        estop,
        estop_reason: estop.then(|| "test".to_owned()),
        tick: seq,
        control_rate_hz: 50.0,
        trajectory: None,
        faults: vec![],
    };
    (
        protocol::keys::telemetry(robot, Stream::Status),
        protocol::encode(&doc).unwrap_or_default(),
    )
}

/// A service's reply decoded: its document, or the error reply.
pub fn decoded<T: protocol::Document>(
    reply: crate::services::ServiceReply,
) -> Result<T, protocol::messages::twin::ErrorReply> {
    match reply {
        crate::services::ServiceReply::Ok { payload, .. } => Ok(protocol::decode(&payload)
            .unwrap_or_else(|e| unreachable!("{e}: {}", String::from_utf8_lossy(&payload)))),
        crate::services::ServiceReply::Err(bytes) => {
            Err(protocol::decode(&bytes).unwrap_or_else(|e| unreachable!("{e}")))
        }
    }
}

/// A Zenoh session of the test's own: a peer on an ephemeral 127.0.0.1 port, no scouting,
/// connected to nothing (the fake mesh).
pub async fn lone_session() -> zenoh::Session {
    meshlink::open_session(&meshlink::ZenohArgs::default())
        .await
        .unwrap_or_else(|e| unreachable!("{e}"))
}
