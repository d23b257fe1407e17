//! (Integration tests unwrap freely: a panic is the failure report; each test is one scenario.)
#![allow(clippy::unwrap_used, clippy::too_many_lines)]
//! The secured mesh on loopback: a cloud and an edge zenohd router (Zenoh's own, as deployed)
//! joined by mutual TLS, with the access control and size limit that `deploy/secure.py`
//! generates from certificates made by `deploy/certs.sh`. twin-core (identity `twin-core`) and
//! the operator's tools (`operator`) on the cloud router, the agent of robot `a-1` (identity
//! `edge-a`) on the edge router. Intruders are the Python eclipse-zenoh client: a `guest`
//! (authenticated, read-only), the edge's own identity misbehaving, and a session with no
//! certificate. The cloud router runs as deployed, with its storage of the twin's learned state.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

use protocol::keys;
use protocol::messages::twin::{TwinState, TwinStats};
use twinmesh_tests::{cloud_router, wait_for, workspace_root, zenohd, Proc};

fn run(program: &str, args: &[&str]) -> String {
    let out = twinmesh_tests::run_ok(
        Command::new(program)
            .args(args)
            .current_dir(workspace_root()),
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

fn router(name: &str, config: &str, role: &[&str], certs: &Path, endpoints: &[String]) -> Proc {
    let mut secure = vec!["deploy/secure.py", "router"];
    secure.extend(role);
    let certs_arg = certs.display().to_string();
    secure.extend(["--certs", &certs_arg]);
    let mut options = endpoints.to_vec();
    options.extend(run("python3", &secure).lines().map(str::to_owned));
    if config == "router-cloud.json5" {
        // The cloud router as deployed: with its storage of the twin's learned state.
        return cloud_router(name, &certs.join("storage"), &options);
    }
    let mut args = vec![
        "-c".to_owned(),
        workspace_root()
            .join("deploy/zenoh")
            .join(config)
            .display()
            .to_string(),
    ];
    args.extend(options);
    Proc::start_program(name, &zenohd(), &args)
}

/// A client configuration for `identity` connecting to `port`.
fn client(certs: &Path, identity: &str, port: u16) -> PathBuf {
    let out = certs.join(format!("{identity}.client.json5"));
    let (c, o) = (certs.display().to_string(), out.display().to_string());
    let ep = format!("tls/127.0.0.1:{port}");
    run(
        "python3",
        &[
            "deploy/secure.py",
            "client",
            "--certs",
            &c,
            "--identity",
            identity,
            "--connect",
            &ep,
            "--out",
            &o,
        ],
    );
    out
}

/// Runs the Python intruder with `config`; returns (exit code, output).
fn intruder(config: &Path, action: &str, robot: &str) -> (i32, String) {
    let script = workspace_root().join("tests/python/intruder.py");
    let out = Command::new("python3")
        .arg(script)
        .arg(config)
        .args([action, robot])
        .output()
        .unwrap();
    let text = twinmesh_tests::combined(&out);
    (out.status.code().unwrap_or(-1), text)
}

async fn state(s: &zenoh::Session, robot: &str) -> Option<TwinState> {
    meshlink::query::get_one(s, &keys::twin_state(robot), Duration::from_secs(2))
        .await
        .ok()
}

/// The twin's stats; `None` when no answer came within 2 s (the routers may be busy taking an
/// oversized payload apart: the callers poll).
async fn stats(s: &zenoh::Session) -> Option<TwinStats> {
    meshlink::query::get_one(s, &keys::twin_stats("twin-core"), Duration::from_secs(2))
        .await
        .ok()
}

fn twinctl(config: &Path, args: &[&str]) -> twinmesh_tests::Output {
    let mut a = vec!["--zenoh-config".to_owned(), config.display().to_string()];
    a.extend(args.iter().map(|s| (*s).to_owned()));
    twinmesh_tests::run("twinctl", &a, Duration::from_secs(60)).unwrap()
}

#[tokio::test(flavor = "multi_thread")]
async fn only_the_twin_commands_and_each_edge_publishes_only_its_robots() {
    let _serial = twinmesh_tests::serial().await;
    let certs = std::env::temp_dir().join(format!("twinmesh-security-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&certs);
    let c = certs.display().to_string();
    let certs_sh = workspace_root().join("deploy/certs.sh");
    run(certs_sh.to_str().unwrap(), &[&c]);
    // Each router listens on a port its listener chooses and logs it.
    let reached = "Zenoh can be reached at: tls/127.0.0.1:";
    let mut cloud = router(
        "zenohd-cloud",
        "router-cloud.json5",
        &["cloud", "--sites", "a,b"],
        &certs,
        &["--cfg=listen/endpoints:[\"tls/127.0.0.1:0\"]".to_owned()],
    );
    let pc = cloud.logged_port(reached, Duration::from_secs(30));
    let mut edge = router(
        "zenohd-edge-a",
        "router-edge.json5",
        &["edge", "--site", "a"],
        &certs,
        &[
            "--cfg=listen/endpoints:[\"tls/127.0.0.1:0\"]".to_owned(),
            format!("--cfg=connect/endpoints:[\"tls/127.0.0.1:{pc}\"]"),
        ],
    );
    // Clients give up if their router is not there yet: the logged port is a bound listener.
    let pe = edge.logged_port(reached, Duration::from_secs(30));
    let twin_conf = client(&certs, "twin-core", pc);
    let operator = client(&certs, "operator", pc);
    let edge_a = client(&certs, "edge-a", pe);
    let guest = client(&certs, "guest", pe);
    let _twin = Proc::start(
        "twin-core",
        &[
            "--zenoh-config".into(),
            twin_conf.display().to_string(),
            "--record".into(),
            certs.join("recording").display().to_string(),
        ],
    );
    let _agent = Proc::start(
        "edge-agent",
        &[
            "--kind".into(),
            "jetcobot".into(),
            "--robot".into(),
            "a-1".into(),
            "--zenoh-config".into(),
            edge_a.display().to_string(),
        ],
    );
    let s = zenoh::open(zenoh::Config::from_file(&operator).unwrap())
        .await
        .unwrap();
    let first = wait_for(
        Duration::from_secs(30),
        "a-1 mirrored through both routers",
        || async { state(&s, "a-1").await.filter(|st| st.online) },
    )
    .await;
    println!(
        "a-1 mirrored through mTLS routers, seq {:?}",
        first.counters
    );

    // A guest (read-only) and the edge's own identity cannot e-stop the robot.
    for (who, conf) in [("guest", &guest), ("edge-a", &edge_a)] {
        let (code, out) = intruder(conf, "estop", "a-1");
        assert_eq!(code, 0, "{who}: {out}");
        tokio::time::sleep(Duration::from_millis(500)).await;
        let st = state(&s, "a-1").await.unwrap();
        assert!(
            !st.status.as_ref().is_some_and(|x| x.estop),
            "{who}'s e-stop reached the robot: {st:?}"
        );
    }
    // Neither can they write what the twin learned about a robot: the cloud router's storage
    // keeps nothing of theirs (the twin has executed nothing on a-1, so it holds nothing).
    for (who, conf) in [("guest", &guest), ("edge-a", &edge_a)] {
        let (code, out) = intruder(conf, "poison", "a-1");
        assert_eq!(code, 0, "{who}: {out}");
    }
    tokio::time::sleep(Duration::from_millis(500)).await;
    let stored = s
        .get(keys::twin_learned("a-1", keys::Learned::ServoModel))
        .timeout(Duration::from_secs(2))
        .await
        .unwrap();
    let mut poisoned = Vec::new();
    while let Ok(r) = stored.recv_async().await {
        if let Ok(sample) = r.result() {
            poisoned.push(sample.payload().try_to_string().unwrap().into_owned());
        }
    }
    assert!(
        poisoned.is_empty(),
        "an intruder's servo model was stored: {poisoned:?}"
    );
    // While a commander's is (the storage works through these routers: the check above can
    // fail).
    let key = keys::twin_learned("a-99", keys::Learned::ServoModel);
    s.put(&key, "{\"schema\":\"twinmesh.learned_servo_model\"}")
        .await
        .unwrap();
    wait_for(
        Duration::from_secs(5),
        "the operator's put stored",
        || async {
            let replies = s.get(&key).await.ok()?;
            let r = replies.recv_async().await.ok()?;
            r.result().is_ok().then_some(())
        },
    )
    .await;

    // A session without a certificate is not let in at all.
    let no_cert = certs.join("nocert.client.json5");
    let mut conf: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&edge_a).unwrap()).unwrap();
    let tls = conf["transport"]["link"]["tls"].as_object_mut().unwrap();
    for k in [
        "connect_private_key",
        "connect_certificate",
        "listen_private_key",
        "listen_certificate",
    ] {
        tls.remove(k);
    }
    std::fs::write(&no_cert, conf.to_string()).unwrap();
    let (code, out) = intruder(&no_cert, "estop", "a-1");
    assert_eq!(code, 3, "a session without a certificate opened: {out}");

    // Spoofing: edge-a's identity may not publish another site's robot, a guest not even
    // its own site's.
    let (code, out) = intruder(&edge_a, "spoof", "b-1");
    assert_eq!(code, 0, "{out}");
    let (code, out) = intruder(&guest, "spoof", "a-1");
    assert_eq!(code, 0, "{out}");
    tokio::time::sleep(Duration::from_millis(500)).await;
    assert!(
        state(&s, "b-1").await.is_none(),
        "b-1 was mirrored from edge-a's spoofing"
    );
    let history = twinctl(
        &operator,
        &["--json", "history", "a-1", "joints", "--since", "30s"],
    );
    let spoofed = history
        .stdout
        .lines()
        .filter(|l| l.contains(&format!("\"seq\":{}", 1_000_000_000)))
        .count();
    assert_eq!(spoofed, 0, "spoofed a-1 samples reached the twin");

    // Malformed payloads on a robot's own key are rejected by the twin and counted; an
    // oversized one is dropped by the routers' size limit; a-1 keeps being mirrored.
    let before = wait_for(Duration::from_secs(10), "the twin's stats", || stats(&s)).await;
    let (code, out) = intruder(&edge_a, "garbage", "a-1");
    assert_eq!(code, 0, "{out}");
    let (code, out) = intruder(&edge_a, "oversized", "a-1");
    assert_eq!(code, 0, "{out}");
    let after = wait_for(
        Duration::from_secs(15),
        "the rejections counted",
        || async {
            let st = stats(&s).await?;
            let n: u64 = st.rejected.values().sum();
            (n >= before.rejected.values().sum::<u64>() + 4).then_some(st)
        },
    )
    .await;
    println!("rejected by reason: {:?}", after.rejected);
    assert!(after.rejected.get("not_json").copied().unwrap_or(0) >= 2);
    assert!(
        after
            .rejected
            .get("unsupported_version")
            .copied()
            .unwrap_or(0)
            >= 1
    );
    assert_eq!(
        after.rejected.get("too_large"),
        before.rejected.get("too_large")
    );
    // None of a-1's samples was rejected with the garbage (the rejections are the intruder's
    // alone: counted by reason above). Telemetry travels with congestion control `Drop`: while
    // the routers take the oversized payload apart on two shared cores, a router may drop a
    // sample of a-1 (it did in about one run of five); that is printed, not failed, and a-1
    // must keep being mirrored (below).
    println!(
        "a-1 samples lost in transport during the garbage: {}",
        after.lost - before.lost
    );
    let seq_before = state(&s, "a-1").await.unwrap().counters;
    tokio::time::sleep(Duration::from_millis(300)).await;
    let seq_after = state(&s, "a-1").await.unwrap().counters;
    assert_ne!(seq_before, seq_after, "a-1 is no longer mirrored");

    // The operator's e-stop and the twin's own command (execute) do reach the robot.
    // Through two TLS routers on a machine the whole test suite shares, the controller's
    // confirmation took longer than twinctl's default 2 s, and once (under the full suite,
    // right after the routers took the oversized payload apart) longer than 10 s: it is given
    // 30 s. What this test checks is who may command, not how fast (the e-stop's latency is
    // benchmarked: bench-results/multi-host.md).
    let out = twinctl(&operator, &["estop", "a-1", "--timeout-ms", "30000"]);
    assert!(out.success, "{}{}", out.stdout, out.stderr);
    wait_for(
        Duration::from_secs(15),
        "a-1 e-stopped by the operator",
        || async {
            state(&s, "a-1")
                .await
                .filter(|st| st.status.as_ref().is_some_and(|x| x.estop))
        },
    )
    .await;
    let out = twinctl(
        &operator,
        &["estop", "a-1", "--release", "--timeout-ms", "30000"],
    );
    assert!(out.success, "{}{}", out.stdout, out.stderr);
    // The controller reports the release before the next motion is sent (a trajectory that
    // reaches it while it is still e-stopped is refused).
    wait_for(Duration::from_secs(5), "a-1 released", || async {
        state(&s, "a-1")
            .await
            .filter(|st| st.status.as_ref().is_some_and(|x| !x.estop))
    })
    .await;
    let out = twinctl(
        &operator,
        &[
            "execute",
            "a-1",
            "--goal-joints",
            "0.3,0.2,-0.3,0.1,0.2,0.1",
        ],
    );
    if !out.success {
        let st = stats(&s).await;
        panic!(
            "execute through the twin failed: {}{}\nthe twin's queries answered / refused: {:?}",
            out.stdout,
            out.stderr,
            st.map(|st| (st.queries, st.query_errors))
        );
    }
    let _ = s.close().await;
    let _ = std::fs::remove_dir_all(&certs);
}
