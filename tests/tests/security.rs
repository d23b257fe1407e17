//! (Integration tests unwrap freely: a panic is the failure report; each test is one scenario.)
#![allow(clippy::unwrap_used, clippy::too_many_lines)]
//! The secured mesh on loopback (`twinmesh_tests::secured`): a cloud and an edge zenohd router
//! (Zenoh's own, as deployed) joined by mutual TLS, with the access control and size limit
//! that `deploy/secure.py` generates from certificates made by `deploy/certs.sh`. twin-core
//! (identity `twin-core`) and the operator's tools (`operator`) on the cloud router, the agent
//! of robot `a-1` (identity `edge-a`) on the edge router. Intruders are the Python
//! eclipse-zenoh client: a `guest` (authenticated, read-only), the edge's own identity
//! misbehaving, and a session with no certificate. The cloud router runs as deployed, with its
//! storage of the twin's learned state. Who may use which key is `access_control.rs`'s.

use std::time::Duration;

use protocol::keys;

use twinmesh_tests::secured::{client, intruder, state, stats, twinctl, Secured};
use twinmesh_tests::wait_for;

#[tokio::test(flavor = "multi_thread")]
async fn only_the_twin_commands_and_each_edge_publishes_only_its_robots() {
    let _serial = twinmesh_tests::serial().await;
    let mesh = Secured::start("security");
    let certs = mesh.certs.clone();
    let (pc, pe) = (mesh.pc, mesh.pe);
    let operator = client(&certs, "operator", pc);
    let edge_a = client(&certs, "edge-a", pe);
    let guest = client(&certs, "guest", pe);
    let _twin = mesh.twin();
    let _agent = mesh.agent();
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
    // While the twin's identity's is (the storage works through these routers: the check
    // above can fail), and the operator reads it back.
    let twin_id = zenoh::open(zenoh::Config::from_file(client(&certs, "twin-core", pc)).unwrap())
        .await
        .unwrap();
    let key = keys::twin_learned("a-99", keys::Learned::ServoModel);
    twin_id
        .put(&key, "{\"schema\":\"twinmesh.learned_servo_model\"}")
        .await
        .unwrap();
    wait_for(Duration::from_secs(5), "the twin's put stored", || async {
        let replies = s.get(&key).await.ok()?;
        let r = replies.recv_async().await.ok()?;
        r.result().is_ok().then_some(())
    })
    .await;
    let _ = twin_id.close().await;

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

    // The operator's e-stop (through the twin's e-stop service) and the twin's own command
    // (execute) do reach the robot. Through two TLS routers on a machine the whole test
    // suite shares, the controller's confirmation took longer than twinctl's default 2 s,
    // and once (under the full suite, right after the routers took the oversized payload
    // apart) longer than 10 s: it is given 30 s. What this test checks is who may command,
    // not how fast (the e-stop's latency is benchmarked: bench-results/multi-host.md).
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
