//! (Integration tests unwrap freely: a panic is the failure report; each test is one scenario.)
#![allow(clippy::unwrap_used, clippy::too_many_lines)]
//! The device bridges against third-party peers. A `pymodbus` TCP server
//! (`tests/python/modbus_plc.py`) plays the PLC and an `asyncua` server
//! (`tests/python/opcua_server.py`) the cell's OPC UA side; `edge-agent --source modbus|opcua
//! --mapping` bridges each into a real twin-core: their values appear in the twin's mirror, a
//! twin command lands in their command register or node, and a device that stops answering
//! takes its robot offline (the Modbus one online again when it returns). The emulated PLC
//! (`edge-agent --plc-listen`) is checked the other way round: pymodbus and asyncua clients
//! (`tests/python/plc_client.py`) read its state and write its e-stop, and both bridges carry a
//! `twinctl move` and the e-stop through it.

use std::time::Duration;

use twinmesh_tests::{session, twin_state, wait_for, workspace_root, Mesh, Proc};

fn plc(port: u16) -> Proc {
    Proc::start_program(
        "modbus_plc.py",
        std::path::Path::new("python3"),
        &[
            workspace_root()
                .join("tests/python/modbus_plc.py")
                .display()
                .to_string(),
            port.to_string(),
        ],
    )
}

/// A coil of the pymodbus PLC, read with pymodbus's own client (1 on, 0 off).
fn coil(port: u16, address: u16) -> u16 {
    let out = std::process::Command::new("python3")
        .args([
            "-c",
            &format!(
                "from pymodbus.client import ModbusTcpClient\n\
                 c = ModbusTcpClient('127.0.0.1', port={port}); c.connect()\n\
                 print(int(c.read_coils({address}, count=1).bits[0])); c.close()"
            ),
        ])
        .output()
        .unwrap();
    String::from_utf8_lossy(&out.stdout)
        .trim()
        .parse()
        .unwrap_or(u16::MAX)
}

#[tokio::test(flavor = "multi_thread")]
async fn a_pymodbus_plc_is_mirrored_and_commanded_through_the_bridge() {
    let _serial = twinmesh_tests::serial().await;
    // The device listens on a port of its choosing and prints it.
    let mut device = plc(0);
    let port = device.logged_port("port=", Duration::from_secs(20));
    let dir = std::env::temp_dir().join(format!("twinmesh-bridge-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mapping = dir.join("plc.toml");
    std::fs::write(
        &mapping,
        format!(
            r#"robot = "plc-1"
kind = "wiring7"
source = "modbus"
address = "127.0.0.1:{port}"
poll_hz = 20

[[read]]
field = "joints.position.rail"
register = 0
type = "f32"
unit = "mm"

[[read]]
field = "joints.position.joint1"
register = 0
table = "input"
type = "f32"
order = "dcba"
unit = "deg"

[[read]]
field = "status.manual"
register = 3
table = "discrete"

[[write]]
field = "cmd.estop"
register = 50
table = "coil"
"#
        ),
    )
    .unwrap();
    let mesh = Mesh::twin();
    let _bridge = Proc::start(
        "edge-agent",
        &[
            "--source".into(),
            "modbus".into(),
            "--mapping".into(),
            mapping.display().to_string(),
            "--connect".into(),
            mesh.endpoint(),
        ],
    );
    let s = session(&mesh.endpoint()).await;
    let st = wait_for(Duration::from_secs(20), "plc-1 mirrored online", || async {
        twin_state(&s, "plc-1").await.filter(|st| st.online)
    })
    .await;
    // A holding register (big-endian f32), an input register pair (little-endian f32) and a
    // discrete input.
    assert!((st.joints.position[0] - 1.2345).abs() < 1e-6, "{st:?}");
    assert!(
        (st.joints.position[1] - std::f64::consts::FRAC_PI_4).abs() < 1e-6,
        "{st:?}"
    );
    assert!(
        st.status
            .as_ref()
            .is_some_and(|x| x.mode == protocol::messages::telemetry::ControllerMode::Manual),
        "{st:?}"
    );

    // A twin command (twinctl's e-stop) arrives in the PLC's command coil.
    assert_eq!(coil(port, 50), 0);
    let _ = mesh.twinctl(&["estop", "plc-1"]);
    wait_for(
        Duration::from_secs(10),
        "coil 50 set by the e-stop",
        || async { (coil(port, 50) == 1).then_some(()) },
    )
    .await;

    // The PLC stops answering: offline; it comes back: online again.
    device.kill_now();
    wait_for(Duration::from_secs(10), "plc-1 offline", || async {
        twin_state(&s, "plc-1").await.filter(|st| !st.online)
    })
    .await;
    // It comes back at its address.
    let _device = plc(port);
    wait_for(Duration::from_secs(20), "plc-1 online again", || async {
        twin_state(&s, "plc-1").await.filter(|st| st.online)
    })
    .await;
    let _ = std::fs::remove_dir_all(&dir);
}

/// The asyncua server of `tests/python/opcua_server.py` on any free port, with `extra`
/// arguments.
fn asyncua_server(extra: &[String]) -> Proc {
    let mut args = vec![
        workspace_root()
            .join("tests/python/opcua_server.py")
            .display()
            .to_string(),
        "0".to_owned(),
    ];
    args.extend_from_slice(extra);
    Proc::start_program("opcua_server.py", std::path::Path::new("python3"), &args)
}

#[tokio::test(flavor = "multi_thread")]
async fn an_asyncua_server_is_mirrored_and_commanded_through_the_bridge() {
    asyncua_server_through_the_bridge("poll").await;
}

#[tokio::test(flavor = "multi_thread")]
async fn an_asyncua_server_is_mirrored_through_a_subscription() {
    asyncua_server_through_the_bridge("subscribe").await;
}

/// An asyncua server mirrored through the OPC UA bridge in `mode` (poll or subscribe): its
/// fixed and changing values reach the twin, twinctl's e-stop lands in its node, the robot
/// goes offline when the server dies.
async fn asyncua_server_through_the_bridge(mode: &str) {
    let _serial = twinmesh_tests::serial().await;
    let mut server = asyncua_server(&[]);
    let port = server.logged_port("port=", Duration::from_secs(30));
    let dir = std::env::temp_dir().join(format!("twinmesh-bridge-ua-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mapping = dir.join("ua.toml");
    std::fs::write(
        &mapping,
        format!(
            r#"robot = "ua-1"
kind = "wiring7"
source = "opcua"
address = "opc.tcp://127.0.0.1:{port}/twin"
poll_hz = 20
mode = "{mode}"

[[read]]
field = "joints.position.rail"
node = "ns=2;s=Robot.Rail"
unit = "m"

[[read]]
field = "joints.position.joint1"
node = "ns=2;s=Robot.Joint1"
unit = "deg"

[[write]]
field = "cmd.estop"
node = "ns=2;s=Cmd.EStop"
type = "bool"
"#
        ),
    )
    .unwrap();
    let mesh = Mesh::twin();
    let bridge = Proc::start(
        "edge-agent",
        &[
            "--source".into(),
            "opcua".into(),
            "--mapping".into(),
            mapping.display().to_string(),
            "--connect".into(),
            mesh.endpoint(),
        ],
    );
    let s = session(&mesh.endpoint()).await;
    let st = wait_for(Duration::from_secs(30), "ua-1 mirrored online", || async {
        twin_state(&s, "ua-1").await.filter(|st| st.online)
    })
    .await;
    assert!((st.joints.position[0] - 1.2345).abs() < 1e-9, "{st:?}");
    // The counting node: whole degrees, and it moves on.
    let first = st.joints.position[1].to_degrees();
    assert!((first - first.round()).abs() < 1e-6, "{st:?}");
    wait_for(Duration::from_secs(5), "ua-1's joint1 changes", || async {
        twin_state(&s, "ua-1")
            .await
            .filter(|x| (x.joints.position[1].to_degrees() - first).abs() > 0.5)
    })
    .await;
    assert_eq!(
        bridge.log().contains("bridge: subscribed to 2 nodes"),
        mode == "subscribe",
        "{}",
        bridge.log()
    );
    let _ = mesh.twinctl(&["estop", "ua-1"]);
    wait_for(
        Duration::from_secs(10),
        "the server's EStop node set",
        || async { server.log().contains("estop=True").then_some(()) },
    )
    .await;
    drop(server);
    wait_for(Duration::from_secs(15), "ua-1 offline", || async {
        twin_state(&s, "ua-1").await.filter(|st| !st.online)
    })
    .await;
    let _ = std::fs::remove_dir_all(&dir);
}

/// A device at `Basic256Sha256` `SignAndEncrypt` with one user (asyncua's server in that mode):
/// the bridge with the mapping's certificates and the user's password from the environment
/// mirrors it; with a wrong password, or trusting another server certificate, it is refused
/// with the reason, and mirrors nothing.
#[tokio::test(flavor = "multi_thread")]
async fn a_secured_asyncua_server_with_a_user_is_mirrored_and_wrong_credentials_are_refused() {
    let _serial = twinmesh_tests::serial().await;
    let dir = twinmesh_tests::scratch_dir("bridge-ua-sec");
    twinmesh_tests::opcua_certs(
        &dir,
        &[
            ("edge", "urn:twinmesh:edge-agent"),
            ("plc", "urn:twinmesh:test-cell"),
            ("other", "urn:twinmesh:other"),
        ],
    );
    let cert = |n: &str| dir.join(n).display().to_string();
    let mut server = asyncua_server(&[
        "--secure".to_owned(),
        cert("plc.der"),
        cert("plc.pem"),
        "cell-operator:s3cret-pass".to_owned(),
    ]);
    let port = server.logged_port("port=", Duration::from_secs(30));
    let mapping = |robot: &str, server_cert: &str| {
        let path = dir.join(format!("{robot}.toml"));
        std::fs::write(
            &path,
            format!(
                r#"robot = "{robot}"
kind = "wiring7"
source = "opcua"
address = "opc.tcp://127.0.0.1:{port}/twin"
poll_hz = 20
security_policy = "Basic256Sha256"
security_mode = "sign_and_encrypt"
certificate = "{}"
private_key = "{}"
server_certificate = "{}"
user = "cell-operator"
password_env = "CELL_PASSWORD"

[[read]]
field = "joints.position.rail"
node = "ns=2;s=Robot.Rail"
unit = "m"
"#,
                cert("edge.der"),
                cert("edge.pem"),
                cert(server_cert)
            ),
        )
        .unwrap();
        path.display().to_string()
    };
    let mesh = Mesh::twin();
    let bridge = |robot: &str, server_cert: &str, password: &str| {
        Proc::start_program_env(
            "edge-agent",
            &twinmesh_tests::bin("edge-agent"),
            &[
                "--source".into(),
                "opcua".into(),
                "--mapping".into(),
                mapping(robot, server_cert),
                "--connect".into(),
                mesh.endpoint(),
            ],
            &[("CELL_PASSWORD", std::path::Path::new(password))],
        )
    };
    let _good = bridge("ua-sec", "plc.der", "s3cret-pass");
    let wrong_password = bridge("ua-badpw", "plc.der", "guess");
    let wrong_server = bridge("ua-badcert", "other.der", "s3cret-pass");
    let s = session(&mesh.endpoint()).await;
    let st = wait_for(
        Duration::from_secs(30),
        "ua-sec mirrored online",
        || async { twin_state(&s, "ua-sec").await.filter(|st| st.online) },
    )
    .await;
    assert!((st.joints.position[0] - 1.2345).abs() < 1e-9, "{st:?}");
    for (p, robot, why) in [
        (&wrong_password, "ua-badpw", "BadUserAccessDenied"),
        (&wrong_server, "ua-badcert", "BadCertificateUntrusted"),
    ] {
        wait_for(Duration::from_secs(20), "the refusal logged", || async {
            p.log()
                .contains(&format!("the server ended the session: {why}"))
                .then_some(())
        })
        .await;
        assert!(
            twin_state(&s, robot).await.is_none_or(|st| !st.online),
            "{robot} is mirrored online:\n{}",
            p.log()
        );
    }
    drop(server);
    let _ = std::fs::remove_dir_all(&dir);
}

/// A third-party client (`tests/python/plc_client.py`, pymodbus or asyncua) on the emulated
/// PLC: JSON of what it read, or of what it wrote.
fn plc_client(proto: &str, port: u16, args: &[&str]) -> serde_json::Value {
    let mut a = vec![
        workspace_root()
            .join("tests/python/plc_client.py")
            .display()
            .to_string(),
        proto.to_owned(),
        port.to_string(),
    ];
    a.extend(args.iter().map(|s| (*s).to_owned()));
    let out = twinmesh_tests::run_ok(std::process::Command::new("python3").args(&a));
    serde_json::from_slice(&out.stdout).unwrap()
}

/// A shipped mapping file pointed at `address` with robot id `robot`.
fn shipped_mapping(dir: &std::path::Path, file: &str, robot: &str, address: &str) -> String {
    let text =
        std::fs::read_to_string(workspace_root().join("deploy/mappings").join(file)).unwrap();
    let out: Vec<String> = text
        .lines()
        .map(|line| {
            if line.starts_with("robot = ") {
                format!("robot = \"{robot}\"")
            } else if line.starts_with("address = ") {
                format!("address = \"{address}\"")
            } else {
                line.to_owned()
            }
        })
        .collect();
    let out = out.join("\n");
    let path = dir.join(file);
    std::fs::write(&path, out).unwrap();
    path.display().to_string()
}

#[tokio::test(flavor = "multi_thread")]
async fn the_emulated_plc_serves_modbus_and_opcua_clients_and_bridges_back_into_the_twin() {
    let _serial = twinmesh_tests::serial().await;
    let mut mesh = Mesh::twin();
    let maps = workspace_root().join("deploy/mappings");
    mesh.agent(
        "wiring7",
        "cell-1",
        &[
            "--plc-listen",
            "127.0.0.1:0",
            "--plc-mapping",
            &maps.join("wiring7-plc.toml").display().to_string(),
            "--plc-listen",
            "127.0.0.1:0",
            "--plc-mapping",
            &maps.join("wiring7-opcua.toml").display().to_string(),
        ],
    );
    // The agent logs the ports its PLC listeners got.
    let agent = mesh.procs.last_mut().unwrap();
    let mb = agent.logged_port(
        "PLC serving Modbus TCP on 127.0.0.1:",
        Duration::from_secs(20),
    );
    let ua = agent.logged_port(
        "PLC serving OPC UA on opc.tcp://127.0.0.1:",
        Duration::from_secs(20),
    );
    let s = session(&mesh.endpoint()).await;
    let cell = wait_for(Duration::from_secs(20), "cell-1 mirrored", || async {
        twin_state(&s, "cell-1").await.filter(|st| st.online)
    })
    .await;

    // pymodbus and asyncua read what the twin mirrors (the robot at rest).
    let q = &cell.joints.position;
    let m = plc_client("modbus", mb, &["read"]);
    assert!(
        (m["rail_mm"].as_f64().unwrap() - q[0] * 1000.0).abs() < 0.5,
        "{m} vs {q:?}"
    );
    assert!(
        (m["joint3_deg"].as_f64().unwrap() - q[3].to_degrees()).abs() < 0.05,
        "{m}"
    );
    assert_eq!(m["estop"], 0, "{m}");
    let u = plc_client("opcua", ua, &["read"]);
    assert_eq!(u["ns"], 2, "{u}");
    assert!(u["browsed"].as_u64().unwrap() >= 12, "{u}");
    assert!(
        (u["Rail"].as_f64().unwrap() - q[0] * 1000.0).abs() < 0.5,
        "{u} vs {q:?}"
    );
    assert!(
        (u["Joint3"].as_f64().unwrap() - q[3].to_degrees()).abs() < 0.05,
        "{u}"
    );
    assert_eq!(u["Moving"], false, "{u}");

    // The Modbus bridge of the emulated PLC: a twinctl move to the bridged robot is written to
    // the goal and move registers, acknowledged, reported complete when the PLC stops moving,
    // and both the bridged and the emulated mirror reach the goal.
    let dir = std::env::temp_dir().join(format!("twinmesh-bridge-plc-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mb_map = shipped_mapping(
        &dir,
        "wiring7-plc.toml",
        "cell-1-mb",
        &format!("127.0.0.1:{mb}"),
    );
    let ua_map = shipped_mapping(
        &dir,
        "wiring7-opcua.toml",
        "cell-1-ua",
        &format!("opc.tcp://127.0.0.1:{ua}/"),
    );
    let bridge_args = |source: &str, map: &str| {
        vec![
            "--source".to_owned(),
            source.to_owned(),
            "--mapping".to_owned(),
            map.to_owned(),
            "--connect".to_owned(),
            mesh.endpoint(),
        ]
    };
    let _mb_bridge = Proc::start("edge-agent", &bridge_args("modbus", &mb_map));
    let _ua_bridge = Proc::start("edge-agent", &bridge_args("opcua", &ua_map));
    for robot in ["cell-1-mb", "cell-1-ua"] {
        wait_for(
            Duration::from_secs(30),
            &format!("{robot} online"),
            || async { twin_state(&s, robot).await.filter(|st| st.online) },
        )
        .await;
    }
    let goal = [0.6, 0.2, -0.3, 0.4, 0.1, -0.2, 0.3];
    let goal_arg = goal.map(|g| g.to_string()).join(",");
    let out = mesh.twinctl(&[
        "--json",
        "move",
        "cell-1-mb",
        "--joints",
        &goal_arg,
        "--wait",
    ]);
    assert!(
        out.success,
        "twinctl move through the bridge: {}{}",
        out.stdout, out.stderr
    );
    let done: serde_json::Value = serde_json::from_str(out.stdout.trim()).unwrap();
    assert_eq!(done["result"], "completed", "{done}");
    let cell = twin_state(&s, "cell-1").await.unwrap();
    for (g, q) in goal.iter().zip(&cell.joints.position) {
        assert!(
            (g - q).abs() < 2e-3,
            "emulated robot not at the goal: {:?}",
            cell.joints.position
        );
    }
    let ua_state = wait_for(
        Duration::from_secs(10),
        "the OPC UA bridge sees the goal",
        || async {
            twin_state(&s, "cell-1-ua")
                .await
                .filter(|st| (st.joints.position[0] - goal[0]).abs() < 2e-3)
        },
    )
    .await;
    assert!(
        (ua_state.joints.position[4] - goal[4]).abs() < 2e-3,
        "{ua_state:?}"
    );

    // asyncua writes the PLC's e-stop node: the emulated robot stops, both bridges report it.
    let w = plc_client("opcua", ua, &["estop", "1"]);
    assert_eq!(w["written"], true, "{w}");
    for robot in ["cell-1", "cell-1-mb", "cell-1-ua"] {
        wait_for(
            Duration::from_secs(10),
            &format!("{robot} e-stopped"),
            || async {
                twin_state(&s, robot)
                    .await
                    .filter(|st| st.status.as_ref().is_some_and(|x| x.estop))
            },
        )
        .await;
    }
    let m = plc_client("modbus", mb, &["read"]);
    assert_eq!(m["estop"], 1, "{m}");
    let _ = std::fs::remove_dir_all(&dir);
}
