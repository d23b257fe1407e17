//! (Integration tests unwrap freely: a panic is the failure report.)
// Each test is one scenario over real processes, read top to bottom: long by design.
#![allow(clippy::unwrap_used, clippy::too_many_lines)]
//! The twin's OPC UA Robotics server (`twin-core --opcua`), checked as an integrator would
//! with the Python `asyncua` client (`tests/python/opcua_robotics_client.py`): browse from
//! the Objects folder by the specification's browse names, read and subscribe, and be refused
//! without the right user or certificate.

use std::path::{Path, PathBuf};
use std::time::Duration;

use protocol::messages::telemetry::TrajectoryPhase;
use protocol::robots::RobotKind;
use serde_json::Value;
use twinmesh_tests::{session, wait_for, workspace_root, Mesh};

const PASSWORD: &str = "integrator-password-0123";

/// Runs the Python client (`mode`: browse or subscribe) with `args`; its exit code and its
/// stdout's JSON lines.
fn client(port: u16, mode: &str, args: &[String]) -> (Option<i32>, Vec<Value>, String) {
    let script = workspace_root().join("tests/python/opcua_robotics_client.py");
    let out = std::process::Command::new("python3")
        .arg(script)
        .arg(format!("opc.tcp://127.0.0.1:{port}/"))
        .arg(mode)
        .args(args)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    let lines = stdout
        .lines()
        .filter_map(|l| serde_json::from_str(l).ok())
        .collect();
    (
        out.status.code(),
        lines,
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// The client's certificate arguments and, when given, its user.
fn credentials(dir: &Path, cert: &str, user: Option<(&str, &str)>) -> Vec<String> {
    let p = |n: &str| dir.join(n).display().to_string();
    let mut args = vec![
        "--cert".into(),
        p(&format!("{cert}.der")),
        "--key".into(),
        p(&format!("{cert}.pem")),
        "--server-cert".into(),
        p("twin.der"),
    ];
    if let Some((u, pw)) = user {
        args.extend(["--user".into(), u.into(), "--password".into(), pw.into()]);
    }
    args
}

fn find<'a>(items: &'a Value, name: &str) -> &'a Value {
    items
        .as_array()
        .unwrap()
        .iter()
        .find(|i| i["name"] == name)
        .unwrap_or_else(|| panic!("no `{name}` in {items}"))
}

#[tokio::test(flavor = "multi_thread")]
async fn an_asyncua_client_browses_reads_and_subscribes_to_the_robots_and_bad_credentials_are_refused(
) {
    let _g = twinmesh_tests::serial().await;
    let dir: PathBuf = twinmesh_tests::scratch_dir("opcua-robotics");
    twinmesh_tests::opcua_certs(
        &dir,
        &[
            ("twin", "urn:twinmesh:twin-core"),
            ("scada", "urn:twinmesh:test-client"),
            ("stranger", "urn:twinmesh:test-client"),
        ],
    );
    let users = dir.join("users");
    std::fs::write(&users, format!("# integrators\nscada {PASSWORD}\n")).unwrap();
    let pki = dir.join("pki");
    let path = |p: &Path| p.display().to_string();
    let mut mesh = Mesh::twin_with(&[
        "--opcua",
        "opc.tcp://127.0.0.1:0",
        "--opcua-cert",
        &path(&dir.join("twin.der")),
        "--opcua-key",
        &path(&dir.join("twin.pem")),
        "--opcua-trust",
        &path(&dir.join("scada.der")),
        "--opcua-users",
        &path(&users),
        "--opcua-pki",
        &path(&pki),
    ]);
    let port = mesh.procs[0].logged_port(
        "OPC UA Robotics server on opc.tcp://127.0.0.1:",
        Duration::from_secs(30),
    );
    mesh.agent("jetcobot", "jc", &[]);
    mesh.agent("wiring7", "rw", &[]);
    mesh.agent("jackal", "rj", &[]);
    // A vendor arm the twin does not have: it fetches the model from the agent.
    let robots = twinmesh_tests::workspace_root().join("robots");
    mesh.agent("panda", "pp", &["--models", &robots.display().to_string()]);
    robot_models::register_dirs(&[robots]).unwrap();
    let panda = RobotKind::find("panda").unwrap();
    let s = session(&mesh.endpoint()).await;
    let state = |robot: &'static str| {
        let s = s.clone();
        async move { twinmesh_tests::twin_state(&s, robot).await }
    };
    twinmesh_tests::wait_mirrored(&s, &["jc", "rw", "rj", "pp"], Duration::from_secs(30)).await;

    // Browse every robot by the specification's names, at rest.
    let me = credentials(&dir, "scada", Some(("scada", PASSWORD)));
    let mut args = me.clone();
    for r in ["jc", "rw", "rj", "pp"] {
        args.extend(["--robot".into(), r.into()]);
    }
    let (code, docs, err) = client(port, "browse", &args);
    assert_eq!(code, Some(0), "browse failed: {docs:?}\n{err}");
    let doc = &docs[0];
    let mirrored = state("rj").await.unwrap();
    for (robot, kind) in [
        ("jc", RobotKind::Jetcobot),
        ("rw", RobotKind::Wiring7),
        ("rj", RobotKind::Jackal),
        ("pp", panda),
    ] {
        let r = doc["robots"]
            .as_array()
            .unwrap()
            .iter()
            .find(|r| r["robot"] == robot)
            .unwrap();
        assert_eq!(r["type"], "MotionDeviceSystemType", "{r}");
        let device = &r["devices"][0];
        assert_eq!(device["name"], kind.as_str());
        assert_eq!(device["type"], "MotionDeviceType");
        assert_eq!(device["SerialNumber"], robot);
        let description = kind.description();
        assert_eq!(device["Model"], description.title.as_str());
        assert_eq!(
            device["category"],
            i64::from(!description.is_mobile()),
            "ARTICULATED_ROBOT for arms, OTHER for the jackal"
        );
        assert_eq!(device["params"]["SpeedOverride"]["value"], 1.0);
        assert_eq!(device["params"]["InControl"]["value"], true);
        assert_eq!(
            device["axes"].as_array().unwrap().len(),
            description.joints.len()
        );
        for joint in &description.joints {
            let axis = find(&device["axes"], &joint.name);
            assert_eq!(axis["type"], "AxisType");
            let (profile, unit, speed_unit) = match joint.joint_type {
                protocol::robots::JointType::Prismatic => (3, "mm", "mm/s"),
                protocol::robots::JointType::Continuous => (2, "°", "°/s"),
                protocol::robots::JointType::Revolute => (1, "°", "°/s"),
            };
            assert_eq!(axis["profile"], profile, "{axis}");
            let position = &axis["params"]["ActualPosition"];
            assert_eq!(position["unit"]["name"], unit, "{axis}");
            assert_eq!(axis["params"]["ActualSpeed"]["unit"]["name"], speed_unit);
            // At rest at home (the emulators start there), in the specification's units.
            let home = if unit == "mm" {
                joint.home * 1000.0
            } else {
                joint.home.to_degrees()
            };
            if joint.joint_type != protocol::robots::JointType::Continuous {
                let v = position["value"].as_f64().unwrap();
                assert!(
                    (v - home).abs() < 0.5,
                    "{robot} {}: {v} vs {home}",
                    joint.name
                );
            }
            let train = find(&device["power_trains"], &joint.name);
            assert_eq!(train["type"], "PowerTrainType");
            assert_eq!(train["motor_type"], "MotorType");
            assert!(
                train["motor"]["MotorTemperature"]["value"].is_null(),
                "not measured: {train}"
            );
            assert!(train["motor"]["Effort"]["value"].is_number());
        }
        let components = device["components"].as_array().unwrap();
        if description.gripper.is_some() {
            let gripper = find(&device["components"], "Gripper");
            assert_eq!(gripper["type"], "AuxiliaryComponentType");
            assert_eq!(gripper["params"]["MotorCurrent"]["unit"]["name"], "A");
            assert!(gripper["params"]["Opening"]["value"].as_f64().unwrap() > 0.0);
        } else {
            assert!(components.is_empty(), "{components:?}");
        }
        let controller = &r["controllers"][0];
        assert_eq!(controller["type"], "ControllerType");
        assert_eq!(controller["params"]["Mode"]["value"], "auto");
        assert_eq!(controller["params"]["Online"]["value"], true);
        assert_eq!(controller["software"][0]["type"], "SoftwareType");
        assert_eq!(
            controller["software"][0]["revision"],
            env!("CARGO_PKG_VERSION")
        );
        assert_eq!(controller["tasks"][0]["type"], "TaskControlType");
        let safety = &r["safety"][0];
        assert_eq!(safety["type"], "SafetyStateType");
        assert_eq!(safety["params"]["EmergencyStop"]["value"], false);
        assert_eq!(safety["params"]["ProtectiveStop"]["value"], false);
        assert_eq!(
            safety["params"]["OperationalMode"]["value"], 4,
            "AUTOMATIC_EXTERNAL"
        );
        assert_eq!(safety["estop_functions"][0], "EmergencyStopFunctionType");
        assert_eq!(safety["pstop_functions"][0], "ProtectiveStopFunctionType");
    }
    // The jackal's drive motors report their currents.
    let rj = doc["robots"]
        .as_array()
        .unwrap()
        .iter()
        .find(|r| r["robot"] == "rj")
        .unwrap();
    let motors = mirrored.motors.unwrap();
    assert_eq!(motors.len(), 4);
    for m in &motors {
        let train = find(
            &rj["devices"][0]["power_trains"],
            &format!("{}_wheel", m.name),
        );
        let current = &train["motor"]["MotorCurrent"];
        assert_eq!(current["unit"]["name"], "A", "{train}");
        assert!(current["value"].is_number(), "{train}");
    }

    // Subscribe while the arm moves, then is e-stopped and released.
    let goal = [0.5, 0.2, 0.3, 0.1, 0.2, 0.3];
    let mut args = me.clone();
    args.extend([
        "--robot".into(),
        "jc".into(),
        "--seconds".into(),
        "14".into(),
    ]);
    let sub = tokio::task::spawn_blocking(move || client(port, "subscribe", &args));
    tokio::time::sleep(Duration::from_secs(4)).await;
    let joints = goal.map(|g: f64| g.to_string()).join(",");
    let out = mesh.twinctl(&["move", "jc", "--joints", &joints, "--duration-s", "2"]);
    assert!(out.success, "{}{}", out.stdout, out.stderr);
    wait_for(Duration::from_secs(10), "the move completed", || async {
        state("jc").await.filter(|t| {
            t.status
                .as_ref()
                .and_then(|st| st.trajectory.as_ref())
                .is_some_and(|tr| tr.phase == TrajectoryPhase::Completed)
        })
    })
    .await;
    let out = mesh.twinctl(&["estop", "jc", "--reason", "integrator test"]);
    assert!(out.success, "{}{}", out.stdout, out.stderr);
    tokio::time::sleep(Duration::from_millis(1500)).await;
    let out = mesh.twinctl(&["estop", "jc", "--release"]);
    assert!(out.success, "{}{}", out.stdout, out.stderr);
    let (code, changes, err) = sub.await.unwrap();
    assert_eq!(code, Some(0), "subscribe failed: {changes:?}\n{err}");
    assert_eq!(changes[0]["subscribed"], 8, "six axes and two stops");
    let series = |node: &str| -> Vec<&Value> {
        changes
            .iter()
            .filter(|c| c["node"] == node)
            .map(|c| &c["value"])
            .collect()
    };
    let joint1: Vec<f64> = series("joint1")
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    let target = goal[0].to_degrees();
    assert!(joint1[0].abs() < 0.5, "starts at home: {joint1:?}");
    assert!(
        (joint1.last().unwrap() - target).abs() < 0.5,
        "ends at the goal, {target:.2}°: {joint1:?}"
    );
    let between = joint1
        .iter()
        .filter(|v| **v > 0.1 * target && **v < 0.9 * target)
        .count();
    assert!(
        between >= 5,
        "the position follows the move (10 %-90 % of the way): {between} of {joint1:?}"
    );
    for (j, g) in goal.iter().enumerate() {
        let last = series(&format!("joint{}", j + 1))
            .last()
            .unwrap()
            .as_f64()
            .unwrap();
        assert!(
            (last - g.to_degrees()).abs() < 0.5,
            "joint{}: {last}",
            j + 1
        );
    }
    let estop: Vec<bool> = series("EmergencyStop")
        .iter()
        .map(|v| v.as_bool().unwrap())
        .collect();
    let mut transitions = estop.clone();
    transitions.dedup();
    assert_eq!(transitions, [false, true, false], "{estop:?}");
    assert!(
        series("ProtectiveStop").iter().all(|v| **v == false),
        "an operator's e-stop is not a protective stop"
    );

    // Refusals: no user, a wrong password, no security, an untrusted certificate.
    for (what, args, expect) in [
        (
            "anonymous",
            credentials(&dir, "scada", None),
            "BadIdentityToken",
        ),
        (
            "a wrong password",
            credentials(&dir, "scada", Some(("scada", "not-the-password-0123"))),
            "BadUserAccessDenied",
        ),
        (
            "an untrusted certificate",
            credentials(&dir, "stranger", Some(("scada", PASSWORD))),
            "BadCertificateUntrusted",
        ),
        (
            "security None",
            [
                credentials(&dir, "scada", Some(("scada", PASSWORD))),
                vec!["--insecure".into()],
            ]
            .concat(),
            "",
        ),
    ] {
        let mut args = args;
        args.extend(["--robot".into(), "jc".into()]);
        let (code, docs, err) = client(port, "browse", &args);
        assert_eq!(code, Some(3), "{what} must be refused: {docs:?}\n{err}");
        let reason = docs[0]["refused"].as_str().unwrap();
        assert!(reason.contains(expect), "{what}: {reason}");
    }
    let rejected: Vec<_> = std::fs::read_dir(pki.join("rejected"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert!(
        rejected.iter().any(|n| n.contains("stranger")),
        "the refused certificate is kept for the operator: {rejected:?}"
    );
    // The twin kept serving: the trusted client still browses.
    let mut args = me;
    args.extend(["--robot".into(), "rj".into()]);
    let (code, _, err) = client(port, "browse", &args);
    assert_eq!(code, Some(0), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}
