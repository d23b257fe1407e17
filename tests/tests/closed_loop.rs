//! (Integration tests unwrap freely: a panic is the failure report.)
#![allow(clippy::unwrap_used)]
//! The virtual-physical loop end to end: real `twin-core`, `edge-agent` and `twinctl`
//! processes on 127.0.0.1 with free ports and multicast scouting off.

use std::time::Duration;

use meshlink::query;
use planning::collision::CollisionWorld;
use protocol::keys;
use protocol::messages::command::{CommandHeader, JointTrajectory, TrajectoryPoint};
use protocol::messages::telemetry::Event;
use protocol::messages::twin::{ExecuteReply, RehearseReply, TwinState};
use protocol::RobotKind;
use rand::{Rng, SeedableRng};
use twinmesh_tests::{serial, session, wait_for, Mesh};

const T: Duration = Duration::from_secs(2);

async fn state(s: &zenoh::Session, robot: &str) -> Option<TwinState> {
    query::get_one::<TwinState>(s, &keys::twin_state(robot), T)
        .await
        .ok()
}

async fn ready(s: &zenoh::Session, robot: &str) -> TwinState {
    wait_for(
        Duration::from_secs(10),
        "robot mirrored with status",
        || async {
            state(s, robot)
                .await
                .filter(|st| st.online && st.status.is_some())
        },
    )
    .await
}

/// A twin and one robot (`kind`, id `robot`, extra agent flags), the test's session, and the
/// robot's first mirrored state.
async fn one_robot(kind: &str, robot: &str, extra: &[&str]) -> (Mesh, zenoh::Session, TwinState) {
    let mut mesh = Mesh::twin();
    mesh.agent(kind, robot, extra);
    let s = session(&mesh.endpoint()).await;
    let st = ready(&s, robot).await;
    (mesh, s, st)
}

fn trajectory(kind: RobotKind, id: &str, goal: Vec<f64>, duration_s: f64) -> JointTrajectory {
    JointTrajectory {
        header: CommandHeader::now("test"),
        id: id.into(),
        joint_names: kind.description().joint_names(),
        points: vec![TrajectoryPoint {
            time_from_start_s: duration_s,
            positions: goal,
            velocities: vec![],
        }],
    }
}

/// A goal whose straight joint-space line from `start` runs into the `JetCobot` cell's fixed
/// obstacle (seeded search with the planner's own collision world).
fn blocked_goal(start: &[f64]) -> Vec<f64> {
    let kind = RobotKind::Jetcobot;
    let w = CollisionWorld::in_default_cell(kind).unwrap();
    let mut rng = rand::rngs::StdRng::seed_from_u64(11);
    for _ in 0..100_000 {
        let g: Vec<f64> = kind
            .description()
            .joints
            .iter()
            .map(|j| rng.random_range(j.lower * 0.6..j.upper * 0.6))
            .collect();
        if w.check(&g).is_some() {
            continue;
        }
        let hit = (1..100).find_map(|k| {
            let f = f64::from(k) / 100.0;
            let q: Vec<f64> = start.iter().zip(&g).map(|(a, b)| a + f * (b - a)).collect();
            w.check(&q)
        });
        if hit.is_some_and(|c| c.with_scene && c.other == "obstacle") {
            return g;
        }
    }
    panic!("no blocked goal found");
}

fn write_json(name: &str, doc: &JointTrajectory) -> std::path::PathBuf {
    let path = std::env::temp_dir().join(format!("twinmesh-{}-{name}.json", std::process::id()));
    std::fs::write(&path, protocol::encode(doc).unwrap()).unwrap();
    path
}

fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

#[tokio::test(flavor = "multi_thread")]
async fn an_executed_plan_reaches_its_goal_the_mirror_agrees_and_the_twin_learns_the_servo() {
    let _g = serial().await;
    let (mesh, s, _) = one_robot("jetcobot", "jc-1", &["--seed", "3"]).await;
    let mut replies = Vec::new();
    for goal in ["0.5,-0.3,0.4,0.2,0.1,0.3", "-0.4,0.2,0.5,-0.2,0.3,-0.3"] {
        let r = mesh.execute("jc-1", goal);
        let want: Vec<f64> = goal.split(',').map(|v| v.parse().unwrap()).collect();
        assert!(r.final_error_rad < 0.01, "{r:?}");
        let st = state(&s, "jc-1").await.unwrap();
        assert!(
            max_diff(&st.joints.position, &want) < 0.01,
            "{:?}",
            st.joints
        );
        let l = &r.latency_ms;
        assert!(l.twin_to_edge_ms > 0.0 && l.edge_execution_ms > 0.0 && l.edge_to_twin_ms > 0.0);
        assert!(l.total_ms >= l.edge_execution_ms, "{l:?}");
        assert!(r.deviation.samples > 10, "{r:?}");
        replies.push(r);
    }
    // The first rehearsal ran the nominal servo model; the agent's servos trail (70 % feed-
    // forward, 8 ms dead time), so the twin re-estimated them and the second rehearsal
    // predicted the motion better.
    assert!(
        replies[0].deviation_after.rms < replies[0].deviation.rms,
        "{:?}",
        replies[0]
    );
    assert!(
        replies[1].deviation.rms < replies[0].deviation.rms,
        "{} then {}",
        replies[0].deviation.rms,
        replies[1].deviation.rms
    );
    assert!(replies[1].sync_error_deg < replies[0].sync_error_deg);
}

#[tokio::test(flavor = "multi_thread")]
async fn the_rehearsal_refuses_a_colliding_trajectory_and_nothing_moves() {
    let _g = serial().await;
    let (mesh, s, before) = one_robot("jetcobot", "jc-1", &[]).await;
    let goal = blocked_goal(&before.joints.position);
    let path = write_json(
        "blocked",
        &trajectory(RobotKind::Jetcobot, "blocked-1", goal, 6.0),
    );
    let file = path.to_str().unwrap();

    let out = mesh.twinctl(&["--json", "rehearse", "jc-1", "--trajectory", file]);
    assert!(!out.success);
    // Refused by the twin: twinctl's exit code 4.
    assert_eq!(out.code, Some(4), "{}", out.stderr);
    let r: RehearseReply = protocol::decode(out.stdout.trim().as_bytes()).unwrap();
    let v = r.rehearsal.violation.expect("a violation");
    assert!(
        v.other.as_deref() == Some("obstacle") && v.link.is_some(),
        "{v:?}"
    );

    let out = mesh.twinctl(&["execute", "jc-1", "--trajectory", file]);
    assert!(!out.success);
    assert_eq!(out.code, Some(4), "{}", out.stderr);
    assert!(out.stderr.contains("rehearsal failed"), "{}", out.stderr);
    assert!(out.stderr.contains("obstacle"), "{}", out.stderr);
    tokio::time::sleep(Duration::from_millis(300)).await;
    let after = state(&s, "jc-1").await.unwrap();
    assert!(max_diff(&after.joints.position, &before.joints.position) < 1e-3);
    assert!(after.status.unwrap().trajectory.is_none());
    let _ = std::fs::remove_file(path);
}

#[tokio::test(flavor = "multi_thread")]
async fn a_forced_colliding_motion_is_stopped_by_the_proximity_interlock() {
    let _g = serial().await;
    let (mesh, s, before) = one_robot("jetcobot", "jc-1", &[]).await;
    let goal = blocked_goal(&before.joints.position);
    let path = write_json(
        "forced",
        &trajectory(RobotKind::Jetcobot, "forced-1", goal, 6.0),
    );
    let out = mesh.twinctl(&[
        "--json",
        "execute",
        "jc-1",
        "--force",
        "--trajectory",
        path.to_str().unwrap(),
    ]);
    assert!(!out.success, "{}", out.stdout);
    let r: ExecuteReply = protocol::decode(out.stdout.trim().as_bytes()).unwrap();
    assert!(r.forced && !r.completed, "{r:?}");
    assert!(
        r.aborted.as_deref().unwrap_or("").contains("proximity"),
        "{r:?}"
    );
    let st = state(&s, "jc-1").await.unwrap();
    let status = st.status.unwrap();
    assert!(status.estop, "{status:?}");
    let _ = std::fs::remove_file(path);
}

#[tokio::test(flavor = "multi_thread")]
async fn a_duplicate_trajectory_id_is_never_executed_twice() {
    let _g = serial().await;
    let (mesh, s, before) = one_robot("jetcobot", "jc-1", &[]).await;
    let mut goal = before.joints.position.clone();
    goal[0] += 0.4;
    let path = write_json(
        "dup",
        &trajectory(RobotKind::Jetcobot, "dup-1", goal.clone(), 1.0),
    );
    let file = path.to_str().unwrap();
    let out = mesh.twinctl(&["execute", "jc-1", "--trajectory", file]);
    assert!(out.success, "{}{}", out.stdout, out.stderr);
    // Move away, then resend the same id: it must not bring the robot back.
    let mut other = goal.clone();
    other[0] -= 0.8;
    let away = write_json(
        "away",
        &trajectory(RobotKind::Jetcobot, "away-1", other.clone(), 1.5),
    );
    let out = mesh.twinctl(&["execute", "jc-1", "--trajectory", away.to_str().unwrap()]);
    assert!(out.success, "{}{}", out.stdout, out.stderr);
    let out = mesh.twinctl(&["execute", "jc-1", "--trajectory", file]);
    assert!(!out.success);
    assert_eq!(out.code, Some(4), "{}", out.stderr);
    assert!(out.stderr.contains("already executed"), "{}", out.stderr);
    tokio::time::sleep(Duration::from_millis(300)).await;
    let st = state(&s, "jc-1").await.unwrap();
    assert!(
        max_diff(&st.joints.position, &other) < 0.01,
        "{:?}",
        st.joints.position
    );
    let _ = std::fs::remove_file(path);
    let _ = std::fs::remove_file(away);
}

#[tokio::test(flavor = "multi_thread")]
async fn gripper_over_current_trips_the_twins_interlock_with_an_alarm() {
    let _g = serial().await;
    let (mesh, s, _) = one_robot("wiring7", "w-1", &[]).await;
    let (tx, mut rx) = tokio::sync::mpsc::unbounded_channel::<Event>();
    let _sub = s
        .declare_subscriber(keys::TWIN_ALARMS_ALL)
        .callback(move |sample| {
            if let Ok(e) = protocol::decode::<Event>(&sample.payload().to_bytes()) {
                let _ = tx.send(e);
            }
        })
        .await
        .unwrap();
    // 3.5 mm of cable squeezed to 10 % of the 4 mm stroke: far above the 55 mA damage level.
    let out = mesh.twinctl(&["gripper", "w-1", "--opening-pct", "10", "--cable-mm", "3.5"]);
    assert!(out.success, "{}{}", out.stdout, out.stderr);
    let alarm = tokio::time::timeout(Duration::from_secs(10), rx.recv())
        .await
        .expect("an alarm within 10 s")
        .unwrap();
    assert_eq!(alarm.code, "interlock.gripper.overcurrent");
    assert_eq!(alarm.header.robot, "w-1");
    let st = wait_for(Duration::from_secs(5), "e-stop mirrored", || async {
        state(&s, "w-1")
            .await
            .filter(|st| st.status.as_ref().is_some_and(|x| x.estop))
    })
    .await;
    let reason = st.status.unwrap().estop_reason.unwrap_or_default();
    assert!(reason.contains("gripper.overcurrent"), "{reason}");
}

#[tokio::test(flavor = "multi_thread")]
async fn teleop_from_a_script_drives_the_jackal_and_reports_the_twins_latency() {
    let _g = serial().await;
    let (mesh, s, first) = one_robot("jackal", "jk-1", &[]).await;
    let before = first.pose.unwrap();
    let script = std::env::temp_dir().join(format!("twinmesh-{}-teleop.txt", std::process::id()));
    std::fs::write(&script, "# forward, then a turn\n1.0 0.5 0\n1.0 0.3 0.8\n").unwrap();
    let out = mesh.twinctl(&[
        "--json",
        "teleop",
        "jk-1",
        "--script",
        script.to_str().unwrap(),
    ]);
    assert!(out.success, "{}{}", out.stdout, out.stderr);
    let v: serde_json::Value = serde_json::from_str(out.stdout.trim()).unwrap();
    assert!(v["latency_samples"].as_u64().unwrap() > 10, "{v}");
    let l = &v["command_to_mirror_ms"];
    assert!(
        l["min"].as_f64().unwrap() > 0.0
            && l["max"].as_f64().unwrap() >= l["mean"].as_f64().unwrap()
    );
    let after = state(&s, "jk-1").await.unwrap().pose.unwrap();
    let moved = (after.x - before.x).hypot(after.y - before.y);
    assert!(moved > 0.4, "moved {moved} m");
    assert!((after.heading - before.heading).abs() > 0.3, "{after:?}");
    // A bad script line is named.
    std::fs::write(&script, "1.0 fast 0\n").unwrap();
    let out = mesh.twinctl(&["teleop", "jk-1", "--script", script.to_str().unwrap()]);
    assert!(
        !out.success && out.stderr.contains(":1: linear_m_s `fast`"),
        "{}",
        out.stderr
    );
    let _ = std::fs::remove_file(script);
}

#[tokio::test(flavor = "multi_thread")]
async fn the_jackal_experiments_run_through_the_mesh() {
    let _g = serial().await;
    let (mesh, s, _) = one_robot("jackal", "jk-1", &[]).await;
    // The twin's drive service (jackal-a-b's planner and tracker) refuses a goal off its floor.
    let refused = query::call::<_, protocol::messages::twin::DriveReply>(
        &s,
        &keys::twin_drive("jk-1"),
        &protocol::messages::twin::DriveRequest {
            goal_m: [50.0, 50.0],
            speed_m_s: None,
            timeout_s: Some(5.0),
        },
        Duration::from_secs(10),
    )
    .await;
    match refused {
        Err(query::QueryError::Service(e)) => assert_eq!(e.code, "unreachable", "{}", e.message),
        other => panic!("a goal off the floor: {other:?}"),
    }
    let out = mesh.twinctl(&["--json", "experiment", "jackal-a-b", "--duration-s", "60"]);
    assert!(out.success, "{}{}", out.stdout, out.stderr);
    let v: serde_json::Value = serde_json::from_str(out.stdout.trim()).unwrap();
    let sm = &v["summary"];
    assert_eq!(sm["completed"], true, "{sm}");
    assert_eq!(sm["obstacles_avoided"], true, "{sm}");
    assert!(sm["final_distance_to_b_m"].as_f64().unwrap() < 0.1, "{sm}");
    // It steered on the twin's own estimate (odometry re-anchored by the robot's fixes), which
    // stayed near the robot's reference pose it is measured on.
    let estimate_error = sm["max_localisation_error_m"].as_f64().unwrap();
    assert!(estimate_error > 0.0 && estimate_error < 0.3, "{sm}");
    let dir = std::env::temp_dir().join(format!("twinmesh-{}-exp", std::process::id()));
    let out = mesh.twinctl(&[
        "--json",
        "experiment",
        "jackal-infinity",
        "--duration-s",
        "14",
        "--out-dir",
        dir.to_str().unwrap(),
    ]);
    assert!(out.success, "{}{}", out.stdout, out.stderr);
    let v: serde_json::Value = serde_json::from_str(out.stdout.trim()).unwrap();
    let sm = &v["summary"];
    assert!(sm["samples"].as_u64().unwrap() > 100, "{sm}");
    assert_eq!(
        sm["localised"], true,
        "the twin fuses the jackal's fixes: {sm}"
    );
    // The twin's eq. 6 pose slips away from the robot's in the turn, not on the straight run.
    let straight = sm["initial_straight"]["heading_mae_deg"].as_f64().unwrap();
    let turning = sm["turning"]["heading_mae_deg"].as_f64().unwrap();
    assert!(turning > straight, "{sm}");
    for p in sm["plots"].as_array().unwrap() {
        let bytes = std::fs::read(p.as_str().unwrap()).unwrap();
        assert_eq!(&bytes[1..4], b"PNG");
    }
    let _ = std::fs::remove_dir_all(dir);
}
