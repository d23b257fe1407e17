//! (Integration tests unwrap freely: a panic is the failure report; each test is one scenario.)
#![allow(clippy::unwrap_used)]
//! The Modbus bridge against a third-party PLC: a `pymodbus` TCP server
//! (`tests/python/modbus_plc.py`) plays the device; `edge-agent --mapping` bridges it into a
//! real twin-core. Its registers appear in the twin's mirror, a twin command lands in its
//! command register, and when the PLC stops answering the robot goes offline until it returns.

use std::time::Duration;

use twinmesh_tests::{
    free_port, session, twin_state, wait_for, wait_listening, workspace_root, Mesh, Proc,
};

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

fn register(port: u16, reg: u16) -> u16 {
    let out = std::process::Command::new("python3")
        .args([
            "-c",
            &format!(
                "from pymodbus.client import ModbusTcpClient\n\
                 c = ModbusTcpClient('127.0.0.1', port={port}); c.connect()\n\
                 print(c.read_holding_registers({reg}, count=1).registers[0]); c.close()"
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
    let port = free_port();
    let mut device = plc(port);
    wait_listening(port, Duration::from_secs(20));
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

[[write]]
field = "cmd.estop"
register = 50
type = "bool"
"#
        ),
    )
    .unwrap();
    let mesh = Mesh::twin();
    let _bridge = Proc::start(
        "edge-agent",
        &[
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
    assert!((st.joints.position[0] - 1.2345).abs() < 1e-6, "{st:?}");

    // A twin command (twinctl's e-stop) arrives in the PLC's command register.
    let _ = mesh.twinctl(&["estop", "plc-1"]);
    wait_for(
        Duration::from_secs(10),
        "register 50 set by the e-stop",
        || async { (register(port, 50) == 1).then_some(()) },
    )
    .await;

    // The PLC stops answering: offline; it comes back: online again.
    device.kill_now();
    wait_for(Duration::from_secs(10), "plc-1 offline", || async {
        twin_state(&s, "plc-1").await.filter(|st| !st.online)
    })
    .await;
    let _device = plc(port);
    wait_for(Duration::from_secs(20), "plc-1 online again", || async {
        twin_state(&s, "plc-1").await.filter(|st| st.online)
    })
    .await;
    let _ = std::fs::remove_dir_all(&dir);
}

#[tokio::test(flavor = "multi_thread")]
async fn an_asyncua_server_is_mirrored_and_commanded_through_the_bridge() {
    let _serial = twinmesh_tests::serial().await;
    let port = free_port();
    let server = Proc::start_program(
        "opcua_server.py",
        std::path::Path::new("python3"),
        &[
            workspace_root()
                .join("tests/python/opcua_server.py")
                .display()
                .to_string(),
            port.to_string(),
        ],
    );
    wait_listening(port, Duration::from_secs(30));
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

[[read]]
field = "joints.position.rail"
node = "ns=2;s=Robot.Rail"
unit = "m"

[[write]]
field = "cmd.estop"
node = "ns=2;s=Cmd.EStop"
type = "bool"
"#
        ),
    )
    .unwrap();
    let mesh = Mesh::twin();
    let _bridge = Proc::start(
        "edge-agent",
        &[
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
