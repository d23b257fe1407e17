//! (Integration tests unwrap freely: a panic is the failure report; each test is one scenario.)
#![allow(clippy::unwrap_used, clippy::too_many_lines)]
//! A partition on loopback: an edge agent (a Zenoh client, `--cache-s`) reaches the twin
//! (`--recover --record`) only through a TCP forwarder that the test cuts for 10 s while the
//! robot keeps publishing. The twin marks the robot offline, refuses commands to it, and once
//! the link returns the telemetry published during the cut reaches the recording and the
//! history: no sequence number is missing.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

use protocol::keys;
use protocol::messages::telemetry::{JointState, Stream};
use twinmesh_tests::{endpoint, session, twin_state, wait_for, Mesh, Proc};

/// A TCP forwarder from `port` to `upstream` that can be cut: cutting closes every open
/// connection and refuses new ones until it is restored.
struct Forwarder {
    port: u16,
    cut: Arc<AtomicBool>,
    epoch: tokio::sync::watch::Sender<u64>,
}

impl Forwarder {
    async fn start(upstream: u16) -> Self {
        let listener = tokio::net::TcpListener::bind(("127.0.0.1", 0))
            .await
            .unwrap();
        let port = listener.local_addr().unwrap().port();
        let cut = Arc::new(AtomicBool::new(false));
        let (epoch, _) = tokio::sync::watch::channel(0u64);
        let (c, e) = (Arc::clone(&cut), epoch.clone());
        tokio::spawn(async move {
            loop {
                let Ok((mut inbound, _)) = listener.accept().await else {
                    return;
                };
                if c.load(Ordering::SeqCst) {
                    drop(inbound);
                    continue;
                }
                let mut cut_seen = e.subscribe();
                tokio::spawn(async move {
                    let Ok(mut outbound) =
                        tokio::net::TcpStream::connect(("127.0.0.1", upstream)).await
                    else {
                        return;
                    };
                    tokio::select! {
                        _ = tokio::io::copy_bidirectional(&mut inbound, &mut outbound) => {}
                        _ = cut_seen.changed() => {}
                    }
                });
            }
        });
        Self { port, cut, epoch }
    }

    fn cut(&self) {
        self.cut.store(true, Ordering::SeqCst);
        self.epoch.send_modify(|e| *e += 1);
    }

    fn restore(&self) {
        self.cut.store(false, Ordering::SeqCst);
    }
}

#[tokio::test(flavor = "multi_thread")]
async fn telemetry_published_during_a_partition_reaches_the_history() {
    let _serial = twinmesh_tests::serial().await;
    let dir = std::env::temp_dir().join(format!("twinmesh-partition-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let mesh = Mesh::twin_with(&[
        "--recover",
        "--record",
        dir.to_str().unwrap(),
        "--record-window-s",
        "600",
    ]);
    // The agent is a Zenoh client: it gives up if the twin is not there when it starts.
    twinmesh_tests::wait_listening(mesh.port, Duration::from_secs(30));
    let forwarder = Forwarder::start(mesh.port).await;
    let _agent = Proc::start(
        "edge-agent",
        &[
            "--kind".into(),
            "jetcobot".into(),
            "--robot".into(),
            "cut-1".into(),
            "--cache-s".into(),
            "15".into(),
            "--zenoh-mode".into(),
            "client".into(),
            "--connect".into(),
            endpoint(forwarder.port),
        ],
    );
    let s = session(&mesh.endpoint()).await;
    wait_for(Duration::from_secs(15), "cut-1 mirrored online", || async {
        twin_state(&s, "cut-1").await.filter(|st| st.online)
    })
    .await;
    tokio::time::sleep(Duration::from_secs(1)).await;
    let before = twin_state(&s, "cut-1").await.unwrap();

    // The cut: 10 s while the agent keeps publishing at 50 Hz.
    forwarder.cut();
    let cut_at = Instant::now();
    let offline = wait_for(Duration::from_secs(5), "cut-1 marked offline", || async {
        twin_state(&s, "cut-1").await.filter(|st| !st.online)
    })
    .await;
    let offline_after = cut_at.elapsed();
    // A command to it is refused by the twin with a clear error.
    let refused = mesh.twinctl(&["execute", "cut-1", "--goal-joints", "0.3,0,0,0,0,0"]);
    assert!(
        !refused.success,
        "execute on a cut-off robot must fail: {}",
        refused.stdout
    );
    let refusal = format!("{}{}", refused.stdout, refused.stderr);
    assert!(refusal.contains("offline"), "{refusal}");
    tokio::time::sleep(Duration::from_secs(10).saturating_sub(cut_at.elapsed())).await;
    forwarder.restore();
    let restored_at = Instant::now();
    wait_for(Duration::from_secs(20), "cut-1 back online", || async {
        twin_state(&s, "cut-1").await.filter(|st| st.online)
    })
    .await;
    let reconnect = restored_at.elapsed();
    // Let the recovery queries and the recorder's next chunk complete.
    tokio::time::sleep(Duration::from_secs(3)).await;
    let after = twin_state(&s, "cut-1").await.unwrap();

    // The history of the whole run: every joints sample from before the cut to after it.
    let replies = s
        .get(format!(
            "{}?_time=[now(-120s)..]",
            keys::twin_history("cut-1", Stream::Joints)
        ))
        .consolidation(zenoh::query::ConsolidationMode::None)
        .timeout(Duration::from_secs(10))
        .await
        .unwrap();
    let mut seqs = Vec::new();
    while let Ok(r) = replies.recv_async().await {
        let sample = r.result().unwrap();
        let doc: JointState = protocol::decode(&sample.payload().to_bytes()).unwrap();
        seqs.push(doc.header.seq);
    }
    seqs.sort_unstable();
    seqs.dedup();
    let first = *seqs.first().unwrap();
    let last = *seqs.last().unwrap();
    let missing = (last - first + 1) as usize - seqs.len();
    println!(
        "partition: offline after {offline_after:?}, reconnected after {reconnect:?}, history seq {first}..={last}: {} samples, {missing} missing; mirror lost counter {} -> {}",
        seqs.len(),
        before.counters.lost,
        after.counters.lost
    );
    assert!(!offline.online);
    assert!(
        last - first > 50 * 12,
        "the history spans the cut: seq {first}..={last}"
    );
    assert_eq!(
        missing, 0,
        "samples published during the 10 s cut are missing from the history"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
