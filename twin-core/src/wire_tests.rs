//! The wiring service against a fake mesh: the twin's `Wiring` on a Zenoh session of its own
//! and a mirror fed directly. Everything before dispatch: the robot's kind, the blueprint's
//! errors, the interlock requirement, and a rehearsed task's report (nothing moves).

use std::sync::Arc;

use protocol::messages::twin::ErrorReply;
use protocol::messages::wiring::{WireReport, WireRequest};
use protocol::{ErrorCode, RobotKind};
use zenoh::key_expr::KeyExpr;

use super::Wiring;
use crate::mirror::Mirror;
use crate::taps::Taps;
use crate::testing::{arm_joints, gripper, status};

const BLUEPRINT: &str = include_str!("../../deploy/blueprints/harness-a.toml");

async fn wiring(interlocks: bool) -> Wiring {
    let session = crate::testing::lone_session().await;
    let mirror = Arc::new(Mirror::new());
    let now = protocol::time::now_ns();
    for (robot, kind) in [("w-1", RobotKind::Wiring7), ("c-1", RobotKind::Jetcobot)] {
        let home = kind.description().home();
        let mut docs = vec![
            arm_joints(robot, kind, 0, &home),
            status(robot, kind, 1, false),
        ];
        if kind == RobotKind::Wiring7 {
            docs.push(gripper(robot, kind, 2, 0.0));
        }
        for (k, b) in docs {
            assert!(mirror.ingest(&k, &b, now).is_ok(), "{k}");
        }
        mirror.set_online(robot, true);
    }
    Wiring {
        exec: crate::testing::executor(session, mirror, Arc::new(Taps::default())),
        interlocks,
    }
}

fn request(blueprint: &str, rehearse_only: bool) -> Vec<u8> {
    protocol::encode(&WireRequest {
        blueprint_toml: blueprint.to_owned(),
        rehearse_only,
        margin_ma: None,
    })
    .unwrap_or_default()
}

async fn wire(w: &Wiring, robot: &str, payload: &[u8]) -> Result<WireReport, ErrorReply> {
    let key = KeyExpr::new(format!("twin/{robot}/wire")).unwrap_or_else(|e| unreachable!("{e}"));
    crate::testing::decoded(w.answer(&key, Some(payload)).await)
}

#[tokio::test(flavor = "multi_thread")]
async fn the_task_is_refused_before_anything_moves_with_its_reason() {
    let w = wiring(false).await;
    let e = wire(&w, "c-1", &request(BLUEPRINT, true))
        .await
        .unwrap_err();
    assert_eq!(e.code, ErrorCode::NotAWiringRobot, "{e:?}");
    let broken = BLUEPRINT.replacen("pillar = \"", "pillar = \"Z99", 1);
    let e = wire(&w, "w-1", &request(&broken, true)).await.unwrap_err();
    assert_eq!(e.code, ErrorCode::BadBlueprint, "{e:?}");
    assert!(e.message.contains("Z99"), "names the pillar: {}", e.message);
    // Clamping cables needs the over-current interlock: with it off, only rehearsals run.
    let e = wire(&w, "w-1", &request(BLUEPRINT, false))
        .await
        .unwrap_err();
    assert_eq!(e.code, ErrorCode::InterlocksOff, "{e:?}");
    w.exec.mirror.set_online("w-1", false);
    let w = wiring(true).await;
    w.exec.mirror.set_online("w-1", false);
    let e = wire(&w, "w-1", &request(BLUEPRINT, false))
        .await
        .unwrap_err();
    assert_eq!(e.code, ErrorCode::Offline, "{e:?}");
}

#[tokio::test(flavor = "multi_thread")]
async fn a_rehearsed_task_reports_every_segment_and_moves_nothing() {
    let w = wiring(false).await;
    let r = wire(&w, "w-1", &request(BLUEPRINT, true))
        .await
        .unwrap_or_else(|e| panic!("{e:?}"));
    assert!(r.rehearse_only && r.completed, "{r:?}");
    assert_eq!(r.segments.len(), 3, "the example's three segments");
    for s in &r.segments {
        assert!(s.rehearsal_passed, "{}: {:?}", s.id, s.rehearsal_violation);
    }
    // Nothing was dispatched: the mirrored robot is where it was.
    let st = w
        .exec
        .mirror
        .state("w-1")
        .unwrap_or_else(|| unreachable!("mirrored"));
    assert_eq!(st.joints.position, RobotKind::Wiring7.description().home());
}
