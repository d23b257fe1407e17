//! ROS 2 in and out, against real ROS 2 nodes (rclpy on Fast DDS from `PyPI`'s ROS 2 wheels,
//! `tests/python/ros2_node.py`). Every test runs in a network namespace of its own
//! (`twinmesh_tests::ros2::in_own_netns`): DDS discovery's multicast stays in it.

use std::time::Duration;

use protocol::RobotKind;
use twinmesh_tests::{ros2, session, twin_state, wait_for, wait_mirrored, Mesh};

fn runtime() -> tokio::runtime::Runtime {
    tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()
        .unwrap_or_else(|e| panic!("tokio runtime: {e}"))
}

const LONG: Duration = Duration::from_secs(60);

/// `edge-agent --source ros2` with the shipped mapping `deploy/mappings/<file>`, connected
/// to the mesh's twin.
fn bridge(mesh: &mut Mesh, file: &str) {
    let mapping = twinmesh_tests::workspace_root()
        .join("deploy/mappings")
        .join(file);
    let args: Vec<String> = [
        "--source",
        "ros2",
        "--mapping",
        &mapping.display().to_string(),
        "--connect",
        &mesh.endpoint(),
        "--listen",
        &twinmesh_tests::endpoint(0),
    ]
    .iter()
    .map(|s| (*s).to_owned())
    .collect();
    mesh.procs
        .push(twinmesh_tests::Proc::start("edge-agent", &args));
}

/// (a) An rclpy subscriber sees the twin: each robot's `joint_states` carry the mirrored
/// values (the one with the twin's newest stamp has its positions exactly), `robot_description`
/// is the URDF (latched: the subscriber joins after it was published), the jackal's `odom` is
/// the twin's estimate in `jackal_1/odom`, and a controller event reaches `/diagnostics`; a
/// vendor Panda the twin fetched from its agent publishes its URDF and joints the same way.
#[test]
#[allow(clippy::too_many_lines)] // one scenario: three robots seen through ROS 2
fn an_rclpy_subscriber_sees_the_mirrored_robots() {
    if !ros2::in_own_netns("an_rclpy_subscriber_sees_the_mirrored_robots") {
        return;
    }
    runtime().block_on(async {
        let mut mesh = Mesh::twin_with(&["--ros2", "--ros2-networks", "127.0.0.1"]);
        mesh.agent("jetcobot", "jetcobot-1", &[]);
        mesh.agent("jackal", "jackal-1", &[]);
        // A vendor arm the twin does not have: it fetches the model from the agent.
        let robots = twinmesh_tests::workspace_root().join("robots");
        let robots_arg = robots.display().to_string();
        mesh.agent("panda", "panda-1", &["--models", &robots_arg]);
        robot_models::register_dirs(&[robots]).unwrap();
        let s = session(&mesh.endpoint()).await;
        wait_mirrored(&s, &["jetcobot-1", "jackal-1", "panda-1"], LONG).await;
        let watch = ros2::node(
            "rclpy-watch",
            &[
                "watch",
                "--arm",
                "jetcobot_1",
                "--arm",
                "panda_1",
                "--mobile",
                "jackal_1",
            ],
        );

        // The arm moves; then its joint_states carry what the twin holds.
        let out = mesh.twinctl(&[
            "move",
            "jetcobot-1",
            "--wait",
            "--joints=0.4,-0.3,0.2,0,0.1,0",
        ]);
        assert!(out.success, "{}", out.stderr);
        let (st, js) = wait_for(LONG, "the twin's newest joints in ROS 2", || async {
            let st = twin_state(&s, "jetcobot-1").await?;
            let js = ros2::lines(&watch, "/jetcobot_1/joint_states");
            let hit = js
                .into_iter()
                .find(|m| m["stamp_ns"].as_u64() == Some(st.last_stamp_ns))?;
            Some((st, hit))
        })
        .await;
        let names: Vec<String> = serde_json::from_value(js["name"].clone()).unwrap();
        let position: Vec<f64> = serde_json::from_value(js["position"].clone()).unwrap();
        assert_eq!(names, RobotKind::Jetcobot.description().joint_names());
        assert_eq!(position, st.joints.position, "the mirrored values, exactly");
        assert!((position[0] - 0.4).abs() < 0.02, "moved: {position:?}");

        // The URDF, from the latched topic.
        let desc = wait_for(LONG, "robot_description", || async {
            ros2::lines(&watch, "/jetcobot_1/robot_description")
                .into_iter()
                .next()
        })
        .await;
        assert_eq!(desc["data"].as_str(), Some(RobotKind::Jetcobot.urdf()));
        // The vendor arm: its URDF and its joints, as the twin mirrors them.
        let panda = RobotKind::find("panda").unwrap();
        let desc = wait_for(LONG, "the Panda's robot_description", || async {
            ros2::lines(&watch, "/panda_1/robot_description")
                .into_iter()
                .next()
        })
        .await;
        assert_eq!(desc["data"].as_str(), Some(panda.urdf()));
        let js = wait_for(LONG, "the Panda's joint_states", || async {
            ros2::lines(&watch, "/panda_1/joint_states")
                .into_iter()
                .next()
        })
        .await;
        let names: Vec<String> = serde_json::from_value(js["name"].clone()).unwrap();
        assert_eq!(names, panda.description().joint_names());
        let desc = ros2::lines(&watch, "/jackal_1/robot_description");
        assert!(desc
            .first()
            .is_some_and(|d| d["data"].as_str() == Some(RobotKind::Jackal.urdf())));

        // The jackal drives; its odometry is the twin's estimate, by REP-105 frames.
        let out = mesh.twinctl(&["twist", "jackal-1", "--linear=0.4", "--duration-s=1.5"]);
        assert!(out.success, "{}", out.stderr);
        let (st, odom) = wait_for(LONG, "the twin's pose estimate as odom", || async {
            let st = twin_state(&s, "jackal-1").await?;
            let hit = ros2::lines(&watch, "/jackal_1/odom")
                .into_iter()
                .find(|m| m["stamp_ns"].as_u64() == Some(st.last_stamp_ns))?;
            Some((st, hit))
        })
        .await;
        assert_eq!(odom["frame_id"], "jackal_1/odom");
        assert_eq!(odom["child_frame_id"], "jackal_1/base_link");
        let est = st.twin_pose.expect("the twin estimates the jackal's pose");
        assert!(
            (odom["x"].as_f64().unwrap() - est.x).abs() < 1e-9,
            "{odom} vs {est:?}"
        );
        assert!((odom["yaw"].as_f64().unwrap() - est.heading).abs() < 1e-6);
        assert!(est.x.hypot(est.y) > 0.2, "the jackal moved: {est:?}");

        // A controller event reaches /diagnostics.
        let out = mesh.twinctl(&["estop", "jetcobot-1", "--reason=ros2 test"]);
        assert!(out.success, "{}", out.stderr);
        let diag = wait_for(LONG, "the e-stop event on /diagnostics", || async {
            ros2::lines(&watch, "/diagnostics").into_iter().find(|d| {
                d["status"][0]["hardware_id"] == "jetcobot-1"
                    && d["status"][0]["values"]["code"] == "estop.engaged"
            })
        })
        .await;
        let st0 = &diag["status"][0];
        assert_eq!(st0["name"], "twinmesh/jetcobot-1");
        assert_eq!(st0["values"]["source"], "controller");
        assert!(st0["level"].as_u64().unwrap() >= 1, "{st0}");
    });
}

/// (c) ROS 2 commands go through the twin's gates: an rclpy `cmd_vel` moves an emulated
/// jackal (a bad one is refused and counted, and the rest still drive it), a
/// `joint_trajectory` through the table is refused by the rehearsal with the reason on
/// `/diagnostics` (the arm stays), and the `estop` service engages the e-stop.
#[test]
fn rclpy_commands_go_through_the_twins_gates() {
    if !ros2::in_own_netns("rclpy_commands_go_through_the_twins_gates") {
        return;
    }
    runtime().block_on(async {
        let mut mesh = Mesh::twin_with(&["--ros2", "--ros2-commands"]);
        mesh.agent("jetcobot", "jetcobot-1", &[]);
        mesh.agent("jackal", "jackal-1", &[]);
        let s = session(&mesh.endpoint()).await;
        let before = wait_mirrored(&s, &["jetcobot-1", "jackal-1"], LONG).await;
        let watch = ros2::node("rclpy-watch", &["watch", "--arm", "jetcobot_1"]);
        wait_for(LONG, "the watcher up", || async {
            (!ros2::lines(&watch, "ready").is_empty()).then_some(())
        })
        .await;

        // cmd_vel from rclpy drives the jackal.
        let p0 = before["jackal-1"].twin_pose.unwrap_or_default();
        let mut drive = ros2::node(
            "rclpy-drive",
            &[
                "drive",
                "--ns",
                "jackal_1",
                "--linear",
                "0.4",
                "--seconds",
                "2",
                "--bad-first",
            ],
        );
        let moved = wait_for(LONG, "the jackal driven by cmd_vel", || async {
            let st = twin_state(&s, "jackal-1").await?;
            let p = st.twin_pose?;
            ((p.x - p0.x).hypot(p.y - p0.y) > 0.3).then_some(p)
        })
        .await;
        assert!(drive.terminate(LONG) || !drive.is_running());
        // The bad one (linear.y set) was refused, on /diagnostics.
        let refused = wait_for(LONG, "the bad cmd_vel refused", || async {
            ros2::lines(&watch, "/diagnostics").into_iter().find(|d| {
                d["status"][0]["hardware_id"] == "jackal-1"
                    && d["status"][0]["message"]
                        .as_str()
                        .is_some_and(|m| m.contains("cmd_vel refused") && m.contains("linear.y"))
            })
        })
        .await;
        assert_eq!(refused["status"][0]["values"]["source"], "ros2-gateway");
        // Without new twists the hold time stops it.
        tokio::time::sleep(Duration::from_secs(1)).await;
        let a = twin_state(&s, "jackal-1").await.unwrap().twist.unwrap();
        assert!(
            a.linear.abs() < 0.05,
            "stopped after the hold time: {a:?} (moved to {moved:?})"
        );

        // A trajectory through the table: refused by the rehearsal, nothing moves.
        let q0 = twin_state(&s, "jetcobot-1").await.unwrap().joints.position;
        let mut traj = ros2::node(
            "rclpy-trajectory",
            &["trajectory", "--ns", "jetcobot_1", "--to", "0,2.3,0,0,0,0"],
        );
        let diag = wait_for(LONG, "the trajectory refused on /diagnostics", || async {
            ros2::lines(&watch, "/diagnostics").into_iter().find(|d| {
                d["status"][0]["hardware_id"] == "jetcobot-1"
                    && d["status"][0]["message"]
                        .as_str()
                        .is_some_and(|m| m.contains("joint_trajectory refused"))
            })
        })
        .await;
        let msg = diag["status"][0]["message"].as_str().unwrap();
        assert!(msg.contains("rehearsal failed"), "{msg}");
        assert!(traj.terminate(LONG) || !traj.is_running());
        let q1 = twin_state(&s, "jetcobot-1").await.unwrap().joints.position;
        let moved = q0
            .iter()
            .zip(&q1)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(moved < 0.01, "the arm stayed: {q0:?} -> {q1:?}");
        let log = mesh.procs[0].log();
        assert!(
            log.contains("joint_trajectory refused"),
            "logged by twin-core"
        );

        // The e-stop service.
        let mut estop = ros2::node("rclpy-estop", &["estop", "--ns", "jetcobot_1"]);
        let r = wait_for(LONG, "the e-stop service's response", || async {
            ros2::lines(&estop, "estop").into_iter().next()
        })
        .await;
        assert_eq!(r["success"], true, "{r}");
        wait_for(LONG, "the e-stop engaged", || async {
            let st = twin_state(&s, "jetcobot-1").await?;
            st.status.filter(|x| x.estop).map(|_| ())
        })
        .await;
        let _ = estop.terminate(LONG);
    });
}

/// (b) An rclpy node that plays a ROS 2 mobile robot (publishes `joint_states` and `odom`,
/// obeys `cmd_vel`) joins the mesh through `edge-agent --source ros2`: the twin mirrors it,
/// `twinctl twist` reaches its `cmd_vel` and moves it, and when its topics fall silent the
/// robot goes offline.
#[test]
fn a_ros2_robot_joins_the_mesh_through_the_edge_agent() {
    if !ros2::in_own_netns("a_ros2_robot_joins_the_mesh_through_the_edge_agent") {
        return;
    }
    runtime().block_on(async {
        let mut mesh = Mesh::twin();
        bridge(&mut mesh, "rosbot-ros2.toml");
        let s = session(&mesh.endpoint()).await;
        // Offline until the robot's topics are alive.
        tokio::time::sleep(Duration::from_secs(2)).await;
        assert!(
            twin_state(&s, "rosbot-1").await.is_none_or(|st| !st.online),
            "online before its topics"
        );
        let mut robot = ros2::node("rclpy-robot", &["robot", "--ns", "rosbot_1"]);
        let st = wait_mirrored(&s, &["rosbot-1"], LONG).await;
        let st = &st["rosbot-1"];
        assert_eq!(st.kind, RobotKind::Jackal);
        assert_eq!(
            st.joints.names,
            RobotKind::Jackal.description().joint_names()
        );

        let out = mesh.twinctl(&["twist", "rosbot-1", "--linear=0.3", "--duration-s=1.5"]);
        assert!(out.success, "{}", out.stderr);
        let cmd = wait_for(LONG, "the twist on the robot's cmd_vel", || async {
            ros2::lines(&robot, "/rosbot_1/cmd_vel")
                .into_iter()
                .find(|c| c["linear"].as_f64().is_some_and(|v| (v - 0.3).abs() < 1e-9))
        })
        .await;
        assert_eq!(cmd["angular"], 0.0);
        let pose = wait_for(LONG, "the bridged robot moved", || async {
            let st = twin_state(&s, "rosbot-1").await?;
            st.pose.filter(|p| p.x > 0.2)
        })
        .await;
        // The hold time ran out: the bridge sent a zero twist.
        wait_for(LONG, "the zero twist after the hold time", || async {
            ros2::lines(&robot, "/rosbot_1/cmd_vel")
                .last()
                .filter(|c| c["linear"] == 0.0)
                .map(|_| ())
        })
        .await;
        assert!(pose.y.abs() < 0.05, "straight ahead: {pose:?}");

        // Its topics fall silent: offline.
        robot.kill_now();
        wait_for(LONG, "the silent robot offline", || async {
            twin_state(&s, "rosbot-1")
                .await
                .filter(|st| !st.online)
                .map(|_| ())
        })
        .await;
    });
}

/// Point 7: `--record-profile ros2` writes a rosbag2 bag (MCAP, `ros2` profile, `cdr`
/// messages with `ros2msg` schemas) of the gateway's topics, rotated into several files, and
/// two third-party readers decode it alike: `rosbags` (the bag directory, `metadata.yaml`)
/// and `mcap-ros2-support` (each file by its schemas). No DDS participant is started.
#[tokio::test(flavor = "multi_thread")]
async fn a_ros2_profile_recording_is_a_rosbag2_bag_that_ros2_readers_decode() {
    let dir = std::env::temp_dir().join(format!("twinmesh-rosbag2-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let d = dir.display().to_string();
    let mut mesh = Mesh::twin_with(&[
        "--record",
        &d,
        "--record-profile",
        "ros2",
        "--record-max-file-s",
        "2",
    ]);
    mesh.agent("jetcobot", "jetcobot-1", &[]);
    mesh.agent("jackal", "jackal-1", &[]);
    let s = session(&mesh.endpoint()).await;
    wait_mirrored(&s, &["jetcobot-1", "jackal-1"], LONG).await;
    let out = mesh.twinctl(&["move", "jetcobot-1", "--wait", "--joints=0.3,0,0,0,0,0"]);
    assert!(out.success, "{}", out.stderr);
    let out = mesh.twinctl(&["twist", "jackal-1", "--linear=0.4", "--duration-s=1"]);
    assert!(out.success, "{}", out.stderr);
    tokio::time::sleep(Duration::from_millis(1500)).await;
    let out = mesh.twinctl(&["estop", "jetcobot-1", "--reason=bag test"]);
    assert!(out.success, "{}", out.stderr);
    tokio::time::sleep(Duration::from_millis(500)).await;
    let last = twin_state(&s, "jetcobot-1").await.unwrap();
    assert!(mesh.procs[0].terminate(LONG), "twin-core stops on SIGTERM");

    let script = twinmesh_tests::workspace_root().join("tests/python/read_rosbag2.py");
    let mut cmd = std::process::Command::new("python3");
    let out = twinmesh_tests::run_ok(cmd.arg(script).arg(&dir));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(v["files"].as_u64().unwrap() >= 2, "rotated: {}", v["files"]);
    let types = &v["types"];
    for (topic, ty) in [
        ("/jetcobot_1/joint_states", "sensor_msgs/msg/JointState"),
        ("/jetcobot_1/robot_description", "std_msgs/msg/String"),
        ("/jackal_1/joint_states", "sensor_msgs/msg/JointState"),
        ("/jackal_1/odom", "nav_msgs/msg/Odometry"),
        ("/tf", "tf2_msgs/msg/TFMessage"),
        ("/tf_static", "tf2_msgs/msg/TFMessage"),
        ("/diagnostics", "diagnostic_msgs/msg/DiagnosticArray"),
    ] {
        assert_eq!(types[topic], ty, "{topic}: {types}");
    }
    // Both readers decode every message alike.
    for (topic, t) in v["rosbags"].as_object().unwrap() {
        assert_eq!(
            t, &v["mcap_ros2"][topic],
            "{topic}: rosbags vs mcap-ros2-support"
        );
    }
    let r = &v["rosbags"];
    assert!(r["/jetcobot_1/joint_states"]["count"].as_u64().unwrap() > 50);
    let js = &r["/jetcobot_1/joint_states"]["last"];
    let q: Vec<f64> = serde_json::from_value(js["position"].clone()).unwrap();
    assert!((q[0] - 0.3).abs() < 0.02, "the arm's last position: {q:?}");
    assert!(
        (q[0] - last.joints.position[0]).abs() < 0.01,
        "{q:?} vs {:?}",
        last.joints.position
    );
    assert_eq!(
        r["/jetcobot_1/robot_description"]["last"]["data"].as_str(),
        Some(RobotKind::Jetcobot.urdf())
    );
    let odom = &r["/jackal_1/odom"]["last"];
    assert_eq!(odom["frame_id"], "jackal_1/odom");
    assert!(
        odom["x"].as_f64().unwrap() > 0.2,
        "the jackal drove: {odom}"
    );
    assert_eq!(
        r["/tf"]["last"]["transforms"][0],
        serde_json::json!(["jackal_1/odom", "jackal_1/base_link"])
    );
    let statics = r["/tf_static"]["last"]["transforms"].to_string();
    assert!(
        statics.contains(r#"["world","jetcobot_1/base_link"]"#)
            && statics.contains(r#"["world","jackal_1/odom"]"#),
        "{statics}"
    );
    let codes = r["/diagnostics"]["codes"].to_string();
    assert!(codes.contains("estop.engaged"), "{codes}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// A ROS 2 arm (rclpy, the `JetCobot`'s joints, following `joint_trajectory`) bridged by
/// `edge-agent --source ros2`: the twin plans, rehearses and executes a motion on it, and the
/// bridge reports completion from the arm's `joint_states`.
#[test]
fn a_ros2_arm_executes_the_twins_plan_through_the_edge_agent() {
    if !ros2::in_own_netns("a_ros2_arm_executes_the_twins_plan_through_the_edge_agent") {
        return;
    }
    runtime().block_on(async {
        let mut mesh = Mesh::twin();
        bridge(&mut mesh, "rosarm-ros2.toml");
        let arm = ros2::node("rclpy-arm", &["arm", "--ns", "rosarm_1"]);
        let s = session(&mesh.endpoint()).await;
        let st = wait_mirrored(&s, &["rosarm-1"], LONG).await;
        assert_eq!(st["rosarm-1"].kind, RobotKind::Jetcobot);
        let out = mesh.twinctl(&[
            "--json",
            "execute",
            "rosarm-1",
            "--goal-joints=0.5,-0.4,0.3,0,0.2,0",
        ]);
        assert!(out.success, "{}\n{}", out.stdout, out.stderr);
        let reply: serde_json::Value = serde_json::from_str(&out.stdout).unwrap();
        assert_eq!(reply["completed"], true, "{reply}");
        assert_eq!(reply["rehearsal"]["passed"], true, "{reply}");
        let got = ros2::lines(&arm, "/rosarm_1/joint_trajectory");
        assert_eq!(got.len(), 1, "one trajectory reached the arm: {got:?}");
        let q = twin_state(&s, "rosarm-1").await.unwrap().joints.position;
        assert!(
            (q[0] - 0.5).abs() < 0.02 && (q[1] + 0.4).abs() < 0.02,
            "{q:?}"
        );
    });
}
