//! (Integration tests unwrap freely: a panic is the failure report; each test is one scenario.)
#![allow(clippy::unwrap_used, clippy::too_many_lines)]
//! The twin's kinematics and planning services through `twinctl` (`fk`, `ik`, `plan`,
//! `experiment jetcobot-12`): real `twin-core`, `edge-agent` and `twinctl` processes on
//! 127.0.0.1 with free ports and multicast scouting off.

use std::time::Duration;

use twinmesh_tests::{serial, session, wait_mirrored, Mesh};

fn parse_json(out: &twinmesh_tests::Output) -> serde_json::Value {
    assert!(out.success, "{}\n{}", out.stdout, out.stderr);
    serde_json::from_str(out.stdout.trim()).unwrap_or_else(|e| panic!("{e}: {}", out.stdout))
}

fn csv(v: &serde_json::Value) -> String {
    let mut flat = Vec::new();
    match v {
        serde_json::Value::Array(items) => {
            for i in items {
                match i {
                    serde_json::Value::Array(row) => {
                        flat.extend(row.iter().map(ToString::to_string));
                    }
                    other => flat.push(other.to_string()),
                }
            }
        }
        other => flat.push(other.to_string()),
    }
    flat.join(",")
}

#[tokio::test(flavor = "multi_thread")]
async fn twinctl_fk_and_ik_round_trip_through_the_twin_services() {
    let _g = serial().await;
    let mesh = Mesh::demo();
    let s = session(&mesh.endpoint()).await;
    wait_mirrored(
        &s,
        &["wiring7-1", "jetcobot-1", "jackal-1"],
        Duration::from_secs(30),
    )
    .await;
    let ctl = |args: &[&str]| mesh.twinctl(&[&["--json"], args].concat());
    // The stretched wiring arm at rail 0: a2 + a3 = 0.55 m out along x, d4 + d6 = 0.25 m to
    // -y, d1 = 0.2 m up; flange axes aligned with the world.
    let home = parse_json(&ctl(&["fk", "wiring7-1", "--joints=0,0,0,0,0,0,0"]));
    let p: Vec<f64> = home["position_m"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert!(
        (p[0] - 0.55).abs() < 1e-12 && (p[1] + 0.25).abs() < 1e-12 && (p[2] - 0.2).abs() < 1e-12,
        "{home}"
    );
    assert_eq!(
        home.as_object().unwrap().len(),
        2,
        "exactly position_m and rotation: {home}"
    );

    for (robot, q) in [
        ("jetcobot-1", "0.3,-0.4,0.9,-0.2,0.6,1.1"),
        ("wiring7-1", "1.7,0.4,0.5,-0.9,0.3,0.7,-0.2"),
    ] {
        let pose = parse_json(&ctl(&["fk", robot, &format!("--joints={q}")]));
        let position = format!("--position={}", csv(&pose["position_m"]));
        let rotation = format!("--rotation={}", csv(&pose["rotation"]));
        let near = format!("--near={q}");
        let sol = parse_json(&ctl(&["ik", robot, &position, &rotation, &near]));
        let joints = sol["joints"].as_array().unwrap();
        // The same orientation as a quaternion and as roll-pitch-yaw: the same solution.
        let rows: Vec<f64> = pose["rotation"]
            .as_array()
            .unwrap()
            .iter()
            .flat_map(|r| r.as_array().unwrap().iter().map(|v| v.as_f64().unwrap()))
            .collect();
        let r =
            nalgebra::Rotation3::from_matrix_unchecked(nalgebra::Matrix3::from_row_slice(&rows));
        let quat = nalgebra::UnitQuaternion::from_rotation_matrix(&r);
        let (roll, pitch, yaw) = r.euler_angles();
        for orientation in [
            format!("--quaternion={},{},{},{}", quat.w, quat.i, quat.j, quat.k),
            format!("--rpy={roll},{pitch},{yaw}"),
        ] {
            let other = parse_json(&ctl(&["ik", robot, &position, &orientation, &near]));
            for (a, b) in other["joints"].as_array().unwrap().iter().zip(joints) {
                assert!(
                    (a.as_f64().unwrap() - b.as_f64().unwrap()).abs() < 1e-6,
                    "{robot} {orientation}: {other} vs {sol}"
                );
            }
        }
        assert!(!sol["candidates"].as_array().unwrap().is_empty());
        // FK of the chosen solution gives the pose back.
        let joints_csv = format!("--joints={}", csv(&sol["joints"]));
        let back = parse_json(&ctl(&["fk", robot, &joints_csv]));
        for (a, b) in back["position_m"]
            .as_array()
            .unwrap()
            .iter()
            .zip(pose["position_m"].as_array().unwrap())
        {
            assert!(
                (a.as_f64().unwrap() - b.as_f64().unwrap()).abs() < 1e-9,
                "{robot}: {back} vs {pose}"
            );
        }
        if robot == "jetcobot-1" {
            // With --near the generating configuration itself is chosen.
            for (a, b) in joints.iter().zip(q.split(',')) {
                assert!(
                    (a.as_f64().unwrap() - b.parse::<f64>().unwrap()).abs() < 1e-9,
                    "{sol}"
                );
            }
        }
    }
    // Errors: unreachable, not a rotation, no arm, unknown robot.
    let out = ctl(&[
        "ik",
        "jetcobot-1",
        "--position=1,0,0",
        "--rotation=1,0,0,0,1,0,0,0,1",
    ]);
    assert!(
        !out.success && out.stderr.contains("unreachable"),
        "{}",
        out.stderr
    );
    let out = ctl(&[
        "ik",
        "jetcobot-1",
        "--position=0.1,0,0.2",
        "--rotation=1,0,0,0,2,0,0,0,1",
    ]);
    assert!(
        !out.success && out.stderr.contains("not a rotation matrix"),
        "{}",
        out.stderr
    );
    let out = ctl(&["fk", "jackal-1"]);
    assert!(
        !out.success && out.stderr.contains("no_arm"),
        "{}",
        out.stderr
    );
    let out = ctl(&["fk", "nobody"]);
    assert!(
        !out.success && out.stderr.contains("robot `nobody` is unknown"),
        "{}",
        out.stderr
    );
    // Without --joints, fk uses the mirrored configuration.
    let mirrored = parse_json(&ctl(&["fk", "jetcobot-1"]));
    assert!(mirrored["position_m"].is_array());
}

#[tokio::test(flavor = "multi_thread")]
async fn twinctl_plan_returns_a_timed_collision_free_trajectory_or_a_coded_error() {
    let _g = serial().await;
    let mut mesh = Mesh::twin();
    mesh.agent("jetcobot", "jetcobot-1", &[]);
    mesh.agent("jackal", "jackal-1", &[]);
    let s = session(&mesh.endpoint()).await;
    wait_mirrored(&s, &["jetcobot-1", "jackal-1"], Duration::from_secs(30)).await;
    let ctl = |args: &[&str]| mesh.twinctl(&[&["--json"], args].concat());
    let goal = [1.2, -0.5, 0.9, -0.4, 0.3, 0.5];
    let reply = parse_json(&ctl(&[
        "plan",
        "jetcobot-1",
        "--goal-joints=1.2,-0.5,0.9,-0.4,0.3,0.5",
        "--seed=7",
    ]));
    assert_eq!(reply["schema"], "twinmesh.plan_reply");
    let points = reply["trajectory"]["points"].as_array().unwrap();
    let last: Vec<f64> = points.last().unwrap()["positions"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert_eq!(last, goal);
    let stats = &reply["stats"];
    for k in [
        "planning_time_ms",
        "post_time_ms",
        "path_length",
        "duration_s",
    ] {
        assert!(stats[k].as_f64().unwrap() >= 0.0, "{k}: {stats}");
    }
    assert!(stats["waypoints"].as_u64().unwrap() >= 2);
    // The trajectory is a valid protocol command.
    let traj: protocol::messages::command::JointTrajectory =
        serde_json::from_value(reply["trajectory"].clone()).unwrap();
    protocol::Document::validate(&traj).unwrap();
    // Errors come with their codes.
    let out = ctl(&["plan", "jetcobot-1", "--goal-joints=0,2.3,0,0,0,0"]);
    assert!(
        !out.success && out.stderr.contains("goal_in_collision") && out.stderr.contains("table"),
        "{}",
        out.stderr
    );
    let out = ctl(&["plan", "jetcobot-1", "--goal-pose=1,0,0,1,0,0,0,1,0,0,0,1"]);
    assert!(
        !out.success && out.stderr.contains("unreachable"),
        "{}",
        out.stderr
    );
    let out = ctl(&["plan", "jackal-1", "--goal-joints=0"]);
    assert!(
        !out.success && out.stderr.contains("no_arm"),
        "{}",
        out.stderr
    );
    let out = ctl(&[
        "plan",
        "jetcobot-1",
        "--goal-joints=0,0,0,0,0,0",
        "--start=0,2.3,0,0,0,0",
    ]);
    assert!(
        !out.success && out.stderr.contains("start_in_collision"),
        "{}",
        out.stderr
    );
}

#[tokio::test(flavor = "multi_thread")]
async fn seed_002_experiment_runs_twelve_sequential_trials_through_the_plan_service() {
    let _g = serial().await;
    let mut mesh = Mesh::twin();
    mesh.agent("jetcobot", "jetcobot-1", &[]);
    let s = session(&mesh.endpoint()).await;
    wait_mirrored(&s, &["jetcobot-1"], Duration::from_secs(30)).await;
    let out = mesh.twinctl(&["--json", "experiment", "jetcobot-12"]);
    let doc = parse_json(&out);
    let trials = doc["trials"].as_array().unwrap();
    let names: Vec<&str> = trials.iter().map(|t| t["name"].as_str().unwrap()).collect();
    assert_eq!(
        names,
        ["A", "B", "C", "D", "E", "F", "G", "H", "I", "J", "K", "L"]
    );
    for t in trials {
        assert_eq!(t["success"], true, "{t}");
        assert!(t["planning_time_ms"].as_f64().unwrap() > 0.0);
        assert!(t["waypoints"].as_u64().unwrap() >= 2);
        assert!(t["duration_s"].as_f64().unwrap() > 0.0);
    }
    assert_eq!(doc["summary"]["succeeded"], 12);
    assert!(doc["summary"]["planning_time_ms"]["mean"].as_f64().unwrap() > 0.0);
    assert_eq!(doc["seed"]["waypoints"]["mean"], 38.5);
}

/// The fourth robot kind end to end: a UR5 (Universal Robots' standard D-H) is emulated by an
/// edge agent, mirrored by the twin, solved in closed form, planned for in its cell and moved.
#[tokio::test(flavor = "multi_thread")]
async fn a_ur5_is_emulated_mirrored_solved_planned_and_executed() {
    let _g = serial().await;
    let mut mesh = Mesh::twin();
    mesh.agent("ur5", "ur5-1", &["--seed", "4"]);
    let s = session(&mesh.endpoint()).await;
    let st = wait_mirrored(&s, &["ur5-1"], Duration::from_secs(30)).await;
    let ur5 = &st["ur5-1"];
    assert_eq!(ur5.kind, protocol::RobotKind::Ur5);
    assert_eq!(ur5.joints.names.len(), 6, "{:?}", ur5.joints);
    assert_eq!(ur5.joints.names[0], "shoulder_pan");
    let ctl = |args: &[&str]| mesh.twinctl(&[&["--json"], args].concat());

    // FK at zero is Universal Robots' published pose: (a2 + a3, -(d4 + d6), d1 - d5).
    let zero = parse_json(&ctl(&["fk", "ur5-1", "--joints=0,0,0,0,0,0"]));
    let p: Vec<f64> = zero["position_m"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    for (a, b) in p.iter().zip([-0.81725, -0.19145, -0.005_491]) {
        assert!((a - b).abs() < 1e-9, "{zero}");
    }
    // IK through the twin gives the generating configuration back (with --near).
    let q = "0.4,-1.1,1.2,-1.6,-1.2,0.3";
    let pose = parse_json(&ctl(&["fk", "ur5-1", &format!("--joints={q}")]));
    let sol = parse_json(&ctl(&[
        "ik",
        "ur5-1",
        &format!("--position={}", csv(&pose["position_m"])),
        &format!("--rotation={}", csv(&pose["rotation"])),
        &format!("--near={q}"),
    ]));
    assert!(sol["candidates"].as_array().unwrap().len() >= 2, "{sol}");
    for (a, b) in sol["joints"].as_array().unwrap().iter().zip(q.split(',')) {
        assert!(
            (a.as_f64().unwrap() - b.parse::<f64>().unwrap()).abs() < 1e-9,
            "{sol}"
        );
    }

    // A plan in the UR5 cell (a table, a fixture, a guard), then the motion itself.
    let goal = "0.6,-1.3,1.0,-1.3,-1.5,0.2";
    let plan = parse_json(&ctl(&[
        "plan",
        "ur5-1",
        &format!("--goal-joints={goal}"),
        "--seed=3",
    ]));
    assert_eq!(plan["schema"], "twinmesh.plan_reply");
    assert!(plan["stats"]["waypoints"].as_u64().unwrap() >= 2, "{plan}");
    let out = ctl(&["execute", "ur5-1", "--goal-joints", goal, "--seed", "3"]);
    assert!(out.success, "{}{}", out.stdout, out.stderr);
    let r: protocol::messages::twin::ExecuteReply =
        protocol::decode(out.stdout.trim().as_bytes()).unwrap();
    assert!(r.completed && r.rehearsal.passed, "{r:?}");
    assert!(r.final_error_rad < 0.01, "{r:?}");
    let want: Vec<f64> = goal.split(',').map(|v| v.parse().unwrap()).collect();
    let now = twinmesh_tests::twin_state(&s, "ur5-1").await.unwrap();
    for (a, b) in now.joints.position.iter().zip(&want) {
        assert!((a - b).abs() < 0.01, "{:?}", now.joints.position);
    }
}
