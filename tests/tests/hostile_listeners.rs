//! (Integration tests unwrap freely: a panic is the failure report.)
// Each test is one scenario over real processes, read top to bottom: long by design.
#![allow(clippy::unwrap_used, clippy::too_many_lines)]
//! Hostile clients against twin-core's listeners, through the real binaries: twin-core runs
//! under an open-file limit of [`NOFILE`] (soft and hard), and a local process holds more idle
//! connections than that to the web HMI, the Foxglove server or the OPC UA server; the
//! listeners' caps keep files for Zenoh, so `twinctl estop` still confirms, the silent
//! connections are closed after the header timeout, a well-behaved client is served again,
//! and the refusals are logged a few times, not once each. The HMI's login limiter never
//! refuses a valid token (the e-stop answers under lockout), its errors are JSON documents,
//! and a Foxglove client's flood of unknown channels or an oversized frame is contained.

use std::net::SocketAddr;
use std::path::Path;
use std::time::Duration;

use tokio::io::{AsyncBufReadExt, AsyncReadExt, AsyncWriteExt, BufReader};
use tokio::net::{TcpSocket, TcpStream};
use twinmesh_tests::{serial, session, wait_for, wait_mirrored, Mesh};

/// twin-core's open-file limit, soft and hard.
const NOFILE: u64 = 512;
/// The idle connections held: more than the open-file limit.
const HELD: usize = 600;
/// Their source addresses, `127.0.0.2` on (so the per-address cap is not what binds).
const SOURCES: usize = 40;
/// The header timeout the twins run with, s.
const HEADER_TIMEOUT_S: &str = "2";
/// A bound on every wait of these tests (not a threshold: they end as soon as it holds).
const T: Duration = Duration::from_secs(60);

const TOKEN: &str = "hostile-listeners-token-0123";

/// Up to `HELD` idle TCP connections to `addr` from `SOURCES` loopback addresses (a connect
/// completes in the kernel's backlog whether the twin accepts it or not; one refused is left
/// out).
async fn hold(addr: SocketAddr) -> Vec<TcpStream> {
    let mut held = Vec::with_capacity(HELD);
    for i in 0..HELD {
        let source: SocketAddr = format!("127.0.0.{}:0", 2 + i % SOURCES).parse().unwrap();
        let s = TcpSocket::new_v4().unwrap();
        s.bind(source).unwrap();
        if let Ok(c) = s.connect(addr).await {
            held.push(c);
        }
    }
    held
}

/// How many of `held` the twin has not closed within [`T`] (each read ends at the twin's
/// close or reset).
async fn still_open(held: Vec<TcpStream>) -> usize {
    let reads: Vec<_> = held
        .into_iter()
        .map(|mut c| {
            tokio::spawn(async move {
                let mut buf = [0u8; 4096];
                let closed = async {
                    loop {
                        match c.read(&mut buf).await {
                            Ok(0) | Err(_) => return,
                            Ok(_) => {}
                        }
                    }
                };
                tokio::time::timeout(T, closed).await.is_err()
            })
        })
        .collect();
    let mut open = 0;
    for r in reads {
        open += usize::from(r.await.unwrap());
    }
    open
}

/// `twinctl estop <robot>`: it must confirm.
fn estop_confirms(mesh: &Mesh, robot: &str, why: &str) {
    let out = mesh.twinctl(&["estop", robot, "--reason", why]);
    assert!(
        out.success,
        "twinctl estop {robot} ({why}) did not confirm (exit {:?}):\n{}{}",
        out.code, out.stdout, out.stderr
    );
}

/// Lines of `log` containing `needle`.
fn lines(log: &str, needle: &str) -> usize {
    log.lines().filter(|l| l.contains(needle)).count()
}

/// A twin under [`NOFILE`] with `extra` flags and `env`, and a jetcobot `jc` mirrored; the
/// port logged after `marker`.
async fn twin_and_robot(
    extra: &[&str],
    env: &[(&str, &Path)],
    marker: &str,
) -> (Mesh, SocketAddr, zenoh::Session) {
    let mut args = vec!["--listener-header-timeout-s", HEADER_TIMEOUT_S];
    args.extend_from_slice(extra);
    let mut mesh = Mesh::twin_limited(NOFILE, &args, env);
    let port = mesh.procs[0].logged_port(marker, Duration::from_secs(30));
    mesh.agent("jetcobot", "jc", &[]);
    let s = session(&mesh.endpoint()).await;
    wait_mirrored(&s, &["jc"], T).await;
    (mesh, SocketAddr::from(([127, 0, 0, 1], port)), s)
}

/// One HTTP/1.1 request over a plain socket: status, `Content-Type` and body. With
/// `declared`, the `Content-Length` sent is that (more than the body sent: the twin answers
/// from the header).
async fn http(
    addr: SocketAddr,
    method: &str,
    path: &str,
    headers: &str,
    body: &str,
    declared: Option<usize>,
) -> (u16, String, String) {
    let mut c = TcpStream::connect(addr).await.unwrap();
    let head = format!(
        "{method} {path} HTTP/1.1\r\nHost: {addr}\r\nConnection: close\r\nContent-Type: \
         application/json\r\nContent-Length: {}\r\n{headers}\r\n",
        declared.unwrap_or(body.len())
    );
    c.write_all(head.as_bytes()).await.unwrap();
    let _ = c.write_all(body.as_bytes()).await;
    let mut reply = Vec::new();
    let _ = tokio::time::timeout(T, c.read_to_end(&mut reply)).await;
    let reply = String::from_utf8_lossy(&reply).into_owned();
    let (head, body) = reply.split_once("\r\n\r\n").unwrap_or((&reply, ""));
    let status = head
        .split_whitespace()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(0);
    let content_type = head
        .lines()
        .find_map(|l| {
            l.to_ascii_lowercase()
                .strip_prefix("content-type:")
                .map(|v| v.trim().to_owned())
        })
        .unwrap_or_default();
    (status, content_type, body.to_owned())
}

/// A Foxglove WebSocket client (its upgrade done), on a plain socket.
async fn ws_connect(addr: SocketAddr) -> BufReader<TcpStream> {
    let c = TcpStream::connect(addr).await.unwrap();
    let mut c = BufReader::new(c);
    let req = format!(
        "GET / HTTP/1.1\r\nHost: {addr}\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n\
         Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\
         Sec-WebSocket-Protocol: foxglove.sdk.v1\r\n\r\n"
    );
    c.get_mut().write_all(req.as_bytes()).await.unwrap();
    let mut status = String::new();
    c.read_line(&mut status).await.unwrap();
    assert!(status.starts_with("HTTP/1.1 101"), "{status}");
    loop {
        let mut line = String::new();
        c.read_line(&mut line).await.unwrap();
        if line == "\r\n" {
            return c;
        }
    }
}

/// The next frame from the server: opcode and payload (`None` at the end of the stream).
async fn ws_read(c: &mut BufReader<TcpStream>) -> Option<(u8, Vec<u8>)> {
    let mut h = [0u8; 2];
    c.read_exact(&mut h).await.ok()?;
    let len = match h[1] & 0x7f {
        126 => u64::from(c.read_u16().await.ok()?),
        127 => c.read_u64().await.ok()?,
        n => u64::from(n),
    };
    let mut payload = vec![0u8; usize::try_from(len).ok()?];
    c.read_exact(&mut payload).await.ok()?;
    Some((h[0] & 0x0f, payload))
}

/// A client frame (masked) of `opcode` announcing `len` payload bytes, with `payload`.
fn ws_frame(opcode: u8, len: usize, payload: &[u8]) -> Vec<u8> {
    let mut f = vec![0x80 | opcode];
    match len {
        0..=125 => f.push(0x80 | len as u8),
        126..=65535 => {
            f.push(0x80 | 0x7e);
            f.extend_from_slice(&(len as u16).to_be_bytes());
        }
        _ => {
            f.push(0x80 | 0x7f);
            f.extend_from_slice(&(len as u64).to_be_bytes());
        }
    }
    let key = [0x11, 0x22, 0x33, 0x44];
    f.extend_from_slice(&key);
    f.extend(payload.iter().enumerate().map(|(i, b)| b ^ key[i % 4]));
    f
}

/// The OPC UA `Hello` of `url`: its `Acknowledge` must come back.
async fn opcua_hello_is_acknowledged(addr: SocketAddr) {
    let url = format!("opc.tcp://{addr}/");
    let mut body = Vec::new();
    for v in [0u32, 65_536, 65_536, 0, 0] {
        body.extend_from_slice(&v.to_le_bytes());
    }
    body.extend_from_slice(&(url.len() as i32).to_le_bytes());
    body.extend_from_slice(url.as_bytes());
    let mut msg = b"HELF".to_vec();
    msg.extend_from_slice(&((8 + body.len()) as u32).to_le_bytes());
    msg.extend(body);
    let mut c = TcpStream::connect(addr).await.unwrap();
    c.write_all(&msg).await.unwrap();
    let mut reply = [0u8; 8];
    tokio::time::timeout(T, c.read_exact(&mut reply))
        .await
        .unwrap()
        .unwrap();
    assert_eq!(&reply[..4], b"ACKF", "{reply:?}");
}

/// The web HMI: idle connections beyond its caps and the open-file limit; the e-stop
/// confirms, the silent ones are closed after the header timeout, a new client is served,
/// the refusals are logged a few times.
#[tokio::test(flavor = "multi_thread")]
async fn the_hmi_holds_more_idle_connections_than_its_caps_and_the_estop_confirms() {
    let _g = serial().await;
    let (mesh, addr, _s) = twin_and_robot(
        &["--http", "127.0.0.1:0"],
        &[],
        "web HMI at http://127.0.0.1:",
    )
    .await;
    let held = hold(addr).await;
    estop_confirms(&mesh, "jc", "HMI flooded");
    assert_eq!(
        still_open(held).await,
        0,
        "silent HMI connections left open"
    );
    let (status, _, body) = http(addr, "GET", "/api/info", "", "", None).await;
    assert_eq!(status, 200, "{body}");
    let log = mesh.procs[0].log();
    let refused = lines(&log, "web HMI: closed a connection");
    assert!(
        (1..HELD / 10).contains(&refused),
        "{refused} lines of refused HMI connections:\n{log}"
    );
    assert!(log.contains("open files: soft limit 512"), "{log}");
}

/// The Foxglove server: the same flood; then a well-behaved client is served, a 20 MB frame
/// is answered with a close frame (1009 and its reason), and subscribes to 100,000 unknown
/// channels write a few ERROR lines and a count of the rest.
#[tokio::test(flavor = "multi_thread")]
async fn the_foxglove_server_holds_more_idle_connections_than_its_caps_and_contains_floods() {
    let _g = serial().await;
    let (mesh, addr, _s) = twin_and_robot(
        &["--foxglove", "127.0.0.1:0"],
        &[],
        "Foxglove WebSocket server on ws://127.0.0.1:",
    )
    .await;
    let held = hold(addr).await;
    estop_confirms(&mesh, "jc", "Foxglove flooded");
    assert_eq!(
        still_open(held).await,
        0,
        "silent Foxglove connections left open"
    );

    // A well-behaved client gets the server's info.
    let mut c = ws_connect(addr).await;
    let (op, first) = ws_read(&mut c).await.unwrap();
    assert_eq!(op, 1);
    assert!(String::from_utf8_lossy(&first).contains("serverInfo"));

    // A 20 MB frame: the close frame says why.
    let mut c = ws_connect(addr).await;
    let mut frame = ws_frame(2, 20_000_000, &[]);
    frame.extend(std::iter::repeat_n(0u8, 64 << 10));
    let _ = c.get_mut().write_all(&frame).await;
    let close = loop {
        match tokio::time::timeout(T, ws_read(&mut c)).await.unwrap() {
            Some((8, payload)) => break payload,
            Some(_) => {}
            None => panic!("the connection ended without a close frame"),
        }
    };
    assert_eq!(u16::from_be_bytes([close[0], close[1]]), 1009);
    let reason = String::from_utf8_lossy(&close[2..]).into_owned();
    assert!(reason.contains("20000000 bytes"), "{reason}");

    // 100,000 unknown channels in five subscribes.
    let mut c = ws_connect(addr).await;
    for part in 0..5u32 {
        let subs: Vec<String> = (0..20_000u32)
            .map(|i| {
                let n = part * 20_000 + i;
                format!(r#"{{"id":{n},"channelId":{}}}"#, 1_000_000 + n)
            })
            .collect();
        let msg = format!(
            r#"{{"op":"subscribe","subscriptions":[{}]}}"#,
            subs.join(",")
        );
        let _ = c
            .get_mut()
            .write_all(&ws_frame(1, msg.len(), msg.as_bytes()))
            .await;
    }
    let twin = &mesh.procs[0];
    wait_for(T, "the count of the left-out Foxglove lines", || async {
        twin.log()
            .lines()
            .any(|l| l.contains("left out") && l.contains("foxglove::websocket"))
            .then_some(())
    })
    .await;
    let log = twin.log();
    let unknown = lines(&log, "subscribe to unknown channel");
    assert!(
        unknown < 1000,
        "{unknown} lines for unknown channels (100,000 asked for)"
    );
}

/// The OPC UA server: the same flood; then a client's `Hello` is acknowledged, and the accept
/// loop logged no flood of failures.
#[tokio::test(flavor = "multi_thread")]
async fn the_opcua_server_holds_more_idle_connections_than_its_caps_and_the_estop_confirms() {
    let _g = serial().await;
    let dir = twinmesh_tests::scratch_dir("hostile-listeners-opcua");
    twinmesh_tests::opcua_certs(&dir, &[("twin", "urn:twinmesh:twin-core")]);
    let p = |n: &str| dir.join(n).display().to_string();
    let (cert, key) = (p("twin.der"), p("twin.pem"));
    let (mesh, addr, _s) = twin_and_robot(
        &[
            "--opcua",
            "opc.tcp://127.0.0.1:0",
            "--opcua-cert",
            &cert,
            "--opcua-key",
            &key,
            "--opcua-anonymous",
            "--opcua-pki",
            &p("pki"),
        ],
        &[],
        "OPC UA Robotics server on opc.tcp://127.0.0.1:",
    )
    .await;
    let held = hold(addr).await;
    estop_confirms(&mesh, "jc", "OPC UA flooded");
    assert_eq!(
        still_open(held).await,
        0,
        "silent OPC UA connections left open"
    );
    opcua_hello_is_acknowledged(addr).await;
    let log = mesh.procs[0].log();
    let failures = lines(&log, "Failed to accept")
        + lines(&log, "accept failed")
        + lines(&log, "Too many open files");
    assert!(
        failures < 100,
        "{failures} lines of accept failures:\n{}",
        &log[..log.len().min(20_000)]
    );
    assert!(lines(&log, "OPC UA: closed a connection") >= 1, "{log}");
    // The DI NodeSet's type dictionaries load without a warning per value.
    assert_eq!(lines(&log, "Invalid byte string"), 0);
    let _ = std::fs::remove_dir_all(&dir);
}

/// The login limiter counts wrong tokens per address but lets a valid one through, the
/// e-stop routes included; oversized bodies get the JSON 413, unknown fields a JSON 400.
#[tokio::test(flavor = "multi_thread")]
async fn a_valid_token_passes_the_login_limiter_and_errors_are_json_documents() {
    let _g = serial().await;
    let (mesh, addr, s) = twin_and_robot(
        &["--http", "127.0.0.1:0"],
        &[("TWINMESH_HTTP_TOKEN", Path::new(TOKEN))],
        "web HMI at http://127.0.0.1:",
    )
    .await;
    let bearer = format!("Authorization: Bearer {TOKEN}\r\n");
    let wrong = "Authorization: Bearer wrong-token-000000000\r\n";
    for _ in 0..5 {
        let (status, _, body) = http(
            addr,
            "POST",
            "/api/login",
            "",
            r#"{"token":"wrong-token-000000000"}"#,
            None,
        )
        .await;
        assert_eq!(status, 401, "{body}");
    }
    // Locked out: wrong tokens get 429 ...
    let (status, _, body) = http(addr, "POST", "/api/robots/jc/estop", wrong, "{}", None).await;
    assert_eq!(status, 429, "{body}");
    // ... and the valid one logs in and e-stops, the robot and the fleet.
    let (status, _, body) = http(
        addr,
        "POST",
        "/api/login",
        "",
        &format!(r#"{{"token":"{TOKEN}"}}"#),
        None,
    )
    .await;
    assert_eq!(status, 200, "{body}");
    let (status, _, body) = http(
        addr,
        "POST",
        "/api/robots/jc/estop",
        &bearer,
        r#"{"engage":true,"reason":"under lockout"}"#,
        None,
    )
    .await;
    assert_eq!(status, 200, "{body}");
    wait_for(T, "jc e-stopped", || async {
        twinmesh_tests::twin_state(&s, "jc")
            .await
            .filter(|st| st.status.as_ref().is_some_and(|x| x.estop))
    })
    .await;
    let (status, _, body) = http(addr, "POST", "/api/estop-all", &bearer, "", None).await;
    assert_eq!(status, 200, "{body}");
    let doc: serde_json::Value = serde_json::from_str(&body).unwrap();
    assert_eq!(doc["sent"], serde_json::json!(["jc"]), "{doc}");

    // Oversized bodies: the JSON error document, the login's too.
    for (path, declared) in [("/api/robots/jc/plan", 3_000_000), ("/api/login", 100_000)] {
        let (status, content_type, body) =
            http(addr, "POST", path, &bearer, "{", Some(declared)).await;
        assert_eq!(status, 413, "{path}: {body}");
        assert_eq!(content_type, "application/json", "{path}");
        let doc: serde_json::Value = serde_json::from_str(&body).unwrap();
        assert_eq!(doc["code"], "too_large", "{path}: {doc}");
    }
    // Unknown fields: refused by name (the e-stop's too: a misspelt release is not an engage).
    let (status, _, body) = http(
        addr,
        "POST",
        "/api/robots/jc/estop",
        &bearer,
        r#"{"engaged":false}"#,
        None,
    )
    .await;
    assert_eq!(status, 400, "{body}");
    let doc: serde_json::Value = serde_json::from_str(&body).unwrap();
    assert_eq!(doc["code"], "bad_request");
    assert!(
        doc["message"].as_str().unwrap().contains("`engaged`"),
        "{doc}"
    );
    drop(mesh);
}

/// Wrong OPC UA passwords: past five for a user name, each further one is answered after a
/// delay (the twin says how long); the right password still opens a session at once.
#[tokio::test(flavor = "multi_thread")]
async fn wrong_opcua_passwords_are_answered_later_and_the_right_one_still_passes() {
    let _g = serial().await;
    let dir = twinmesh_tests::scratch_dir("hostile-listeners-opcua-login");
    twinmesh_tests::opcua_certs(
        &dir,
        &[
            ("twin", "urn:twinmesh:twin-core"),
            ("scada", "urn:twinmesh:test-client"),
        ],
    );
    let password = "integrator-password-0123";
    std::fs::write(dir.join("users"), format!("scada {password}\n")).unwrap();
    let p = |n: &str| dir.join(n).display().to_string();
    let (mesh, addr, _s) = twin_and_robot(
        &[
            "--opcua",
            "opc.tcp://127.0.0.1:0",
            "--opcua-cert",
            &p("twin.der"),
            "--opcua-key",
            &p("twin.pem"),
            "--opcua-trust",
            &p("scada.der"),
            "--opcua-users",
            &p("users"),
            "--opcua-pki",
            &p("pki"),
        ],
        &[],
        "OPC UA Robotics server on opc.tcp://127.0.0.1:",
    )
    .await;
    let client = |password: &str| {
        let out = std::process::Command::new("python3")
            .arg(twinmesh_tests::workspace_root().join("tests/python/opcua_robotics_client.py"))
            .arg(format!("opc.tcp://{addr}/"))
            .arg("browse")
            .args(["--cert", &p("scada.der"), "--key", &p("scada.pem")])
            .args(["--server-cert", &p("twin.der"), "--robot", "jc"])
            .args(["--user", "scada", "--password", password])
            .output()
            .unwrap();
        (out.status.code(), twinmesh_tests::combined(&out))
    };
    for attempt in 1..=7 {
        let (code, out) = client("not-the-password-0000");
        assert_eq!(code, Some(3), "wrong password {attempt} not refused: {out}");
    }
    let log = mesh.procs[0].log();
    let late: Vec<&str> = log
        .lines()
        .filter(|l| l.contains("OPC UA: wrong user or password"))
        .collect();
    assert_eq!(late.len(), 7, "{log}");
    assert!(
        late[..5].iter().all(|l| l.contains("answered after 0 ms")),
        "{late:?}"
    );
    assert!(late[5].contains("answered after 500 ms"), "{late:?}");
    assert!(late[6].contains("answered after 1000 ms"), "{late:?}");
    let (code, out) = client(password);
    assert_eq!(code, Some(0), "the right password refused: {out}");
    let _ = std::fs::remove_dir_all(&dir);
}
