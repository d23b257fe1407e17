//! (Integration tests unwrap freely: a panic is the failure report.)
#![allow(clippy::unwrap_used)]
//! Hostile clients against the mirror, through the real binaries: a session of its own on the
//! twin's peer mesh (what any local process can open) invents robots, forges readings of a
//! real robot, poisons its counters and stamps; the twin mirrors only announced robots from
//! their own agents, refuses impossible readings, and never e-stops the real robot for them.

use std::time::Duration;

use protocol::keys;
use protocol::messages::telemetry::{JointState, Stream};
use protocol::messages::twin::{TwinState, TwinStats};
use protocol::RobotKind;
use twinmesh_tests::{
    core_stats, serial, session, states, twin_state, wait_for, wait_mirrored, Mesh,
};

/// A jetcobot joints document of `robot` at `position`, stamped now.
fn joints(robot: &str, seq: u64, position: [f64; 6]) -> Vec<u8> {
    let doc = JointState {
        header: protocol::messages::telemetry::Header {
            robot: robot.into(),
            kind: RobotKind::Jetcobot,
            seq,
            tick: seq,
            stamp_ns: protocol::time::now_ns(),
        },
        names: RobotKind::Jetcobot.description().joint_names(),
        position: position.to_vec(),
        velocity: vec![0.0; 6],
        effort: vec![0.0; 6],
    };
    protocol::encode(&doc).unwrap()
}

async fn put(s: &zenoh::Session, robot: &str, bytes: Vec<u8>) {
    s.put(keys::telemetry(robot, Stream::Joints), bytes)
        .encoding(zenoh::bytes::Encoding::APPLICATION_JSON)
        .await
        .unwrap();
}

/// The rejections counted for `reason`.
fn rejected(st: &TwinStats, reason: &str) -> u64 {
    st.rejected.get(reason).copied().unwrap_or(0)
}

/// Telemetry of robots nobody announced creates none; announced ones beyond `--max-robots`
/// are refused; a robot gone longer than `--evict-after-s` leaves the mirror and the HMI.
#[tokio::test(flavor = "multi_thread")]
async fn ghost_robots_are_refused_bounded_and_the_gone_are_evicted() {
    let _g = serial().await;
    let mut mesh = Mesh::twin_with(&[
        "--max-robots",
        "3",
        "--evict-after-s",
        "2",
        "--http",
        "127.0.0.1:0",
        "--foxglove",
        "127.0.0.1:0",
    ]);
    let http = format!(
        "127.0.0.1:{}",
        mesh.procs[0].logged_port("web HMI at http://127.0.0.1:", Duration::from_secs(30))
    );
    let foxglove = mesh.procs[0].logged_port(
        "Foxglove WebSocket server on ws://127.0.0.1:",
        Duration::from_secs(30),
    );
    mesh.agent("jetcobot", "jetcobot-1", &[]);
    let s = session(&mesh.endpoint()).await;
    wait_mirrored(&s, &["jetcobot-1"], Duration::from_secs(30)).await;

    // 200 ghosts, each a valid document, none announced.
    for i in 0..200 {
        let ghost = format!("ghost-{i}");
        put(&s, &ghost, joints(&ghost, 0, [0.0; 6])).await;
    }
    let st = wait_for(Duration::from_secs(10), "every ghost refused", || async {
        let st = core_stats(&s).await;
        (rejected(&st, "unannounced") >= 200).then_some(st)
    })
    .await;
    assert_eq!(st.robots, 1, "{st:?}");
    assert_eq!(rejected(&st, "unannounced"), 200);
    assert_eq!(states(&s).await.len(), 1);

    // Announced ghosts: the mirror takes them up to its bound (3 with jetcobot-1).
    let mut tokens = Vec::new();
    for i in 0..5 {
        let ghost = format!("token-{i}");
        tokens.push(
            s.liveliness()
                .declare_token(keys::alive(&ghost))
                .await
                .unwrap(),
        );
    }
    tokio::time::sleep(Duration::from_millis(300)).await;
    for i in 0..5 {
        let ghost = format!("token-{i}");
        put(&s, &ghost, joints(&ghost, 0, [0.0; 6])).await;
    }
    let st = wait_for(Duration::from_secs(10), "the bound reached", || async {
        let st = core_stats(&s).await;
        (rejected(&st, "robot_limit") >= 3).then_some(st)
    })
    .await;
    assert_eq!(st.robots, 3, "{st:?}");
    assert_eq!(st.admission.max_robots, 3);
    assert_eq!(rejected(&st, "robot_limit"), 3);
    let topics = foxglove_topics(foxglove);
    assert!(
        topics.iter().any(|t| t.starts_with("derived/token-")),
        "{topics:?}"
    );

    // Their tokens go: after the eviction time they leave the mirror and the HMI, the real
    // robot stays.
    drop(tokens);
    let st = wait_for(Duration::from_secs(15), "the ghosts evicted", || async {
        let st = core_stats(&s).await;
        (st.robots == 1).then_some(st)
    })
    .await;
    assert_eq!(st.admission.evicted, 2);
    let (_, listed) = twinmesh_tests::http_request(&http, "GET", "/api/robots", "", "");
    assert!(listed.contains("jetcobot-1"), "{listed}");
    assert!(!listed.contains("token-"), "{listed}");
    assert!(twin_state(&s, "jetcobot-1").await.is_some());
    let topics = foxglove_topics(foxglove);
    assert!(
        !topics.iter().any(|t| t.starts_with("derived/token-")),
        "{topics:?}"
    );
    assert!(
        topics.iter().any(|t| t.starts_with("derived/jetcobot-1/")),
        "{topics:?}"
    );
    // An alarm put on a key of a robot that does not exist makes no channel.
    s.put(keys::twin_alarms("ghost-alarm"), "{}").await.unwrap();
    let topics = foxglove_topics(foxglove);
    assert!(
        !topics.iter().any(|t| t.contains("ghost-alarm")),
        "{topics:?}"
    );
}

/// The topics the live Foxglove server on `port` advertises to a new client (the Python
/// client of the protocol, for 2 s).
fn foxglove_topics(port: u16) -> Vec<String> {
    let report =
        twinmesh_tests::foxglove::client_report(twinmesh_tests::foxglove::start_client(port, 2));
    report["schemas"]
        .as_object()
        .map(|m| m.keys().cloned().collect())
        .unwrap_or_default()
}

/// Forged readings of a real robot from another session, impossible ones (100 rad, 1e308)
/// with its next `seq` included, are refused: the robot is not e-stopped, its counters are not
/// poisoned, and its mirror keeps following its own agent.
#[tokio::test(flavor = "multi_thread")]
async fn forged_readings_of_a_real_robot_neither_reach_the_mirror_nor_e_stop_it() {
    let _g = serial().await;
    let mut mesh = Mesh::twin();
    mesh.agent("jetcobot", "jetcobot-1", &[]);
    let s = session(&mesh.endpoint()).await;
    let before = wait_mirrored(&s, &["jetcobot-1"], Duration::from_secs(30)).await;
    let seq = before["jetcobot-1"]
        .counters
        .joints_seq
        .map_or(0, |r| r.last);
    let attacker = session(&mesh.endpoint()).await;
    for (i, q) in [100.0, 1e308, 0.5, 2.0].into_iter().enumerate() {
        put(
            &attacker,
            "jetcobot-1",
            joints("jetcobot-1", seq + 1 + i as u64, [q; 6]),
        )
        .await;
    }
    // A seq of 2^63 and one far below.
    put(
        &attacker,
        "jetcobot-1",
        joints("jetcobot-1", 1 << 63, [0.0; 6]),
    )
    .await;
    put(&attacker, "jetcobot-1", joints("jetcobot-1", 1, [0.0; 6])).await;
    let st = wait_for(Duration::from_secs(10), "the forgeries refused", || async {
        let st = core_stats(&s).await;
        (rejected(&st, "foreign_source") >= 6).then_some(st)
    })
    .await;
    assert_eq!(rejected(&st, "foreign_source"), 6, "{st:?}");
    // The mirror follows the agent (the emulated arm rests at home, 0 rad).
    tokio::time::sleep(Duration::from_millis(500)).await;
    let after: TwinState = twin_state(&s, "jetcobot-1").await.unwrap();
    assert!(
        after.joints.position.iter().all(|p| p.abs() < 0.01),
        "{:?}",
        after.joints.position
    );
    let status = after.status.unwrap();
    assert!(!status.estop, "the real robot was e-stopped: {status:?}");
    assert!(after.counters.lost < 100, "{:?}", after.counters);
    assert_eq!(after.counters.seq_resets, 0, "{:?}", after.counters);
    let st = core_stats(&s).await;
    assert!(st.lost < 100, "{st:?}");
}

/// A robot whose own readings are impossible (here: a session that announces it and
/// publishes only impossible joints) is never mirrored at those readings; after
/// `--sensor-fault-after` of them the twin raises `sensor.fault` on its alarms and shows the
/// fault in its state; no interlock acts on them.
#[tokio::test(flavor = "multi_thread")]
async fn a_robot_with_impossible_readings_raises_a_sensor_fault_and_no_e_stop() {
    let _g = serial().await;
    let mesh = Mesh::twin_with(&["--sensor-fault-after", "5"]);
    let s = session(&mesh.endpoint()).await;
    let alarms = s
        .declare_subscriber(keys::twin_alarms("broken-1"))
        .await
        .unwrap();
    let commands = s
        .declare_subscriber(keys::commands_of("broken-1"))
        .await
        .unwrap();
    let robot = session(&mesh.endpoint()).await;
    let _token = robot
        .liveliness()
        .declare_token(keys::alive("broken-1"))
        .await
        .unwrap();
    tokio::time::sleep(Duration::from_millis(300)).await;
    put(&robot, "broken-1", joints("broken-1", 0, [0.1; 6])).await;
    for seq in 1..=8 {
        put(&robot, "broken-1", joints("broken-1", seq, [100.0; 6])).await;
    }
    let alarm = twinmesh_tests::next_sample(&alarms, Duration::from_secs(10), "the alarm").await;
    let event: protocol::messages::telemetry::Event =
        protocol::decode(&alarm.payload().to_bytes()).unwrap();
    assert_eq!(event.code, protocol::EventCode::SensorFault, "{event:?}");
    assert!(event.message.contains("joints"), "{}", event.message);
    let state = twin_state(&s, "broken-1").await.unwrap();
    let fault = state.sensor_fault.unwrap();
    assert_eq!(fault.stream, "joints");
    assert_eq!(state.counters.implausible, 8);
    assert!(state.joints.position.iter().all(|p| (p - 0.1).abs() < 1e-9));
    // Not a command went to the robot.
    tokio::time::sleep(Duration::from_millis(500)).await;
    assert!(commands.try_recv().ok().flatten().is_none());
    // Plausible again: cleared.
    put(&robot, "broken-1", joints("broken-1", 9, [0.2; 6])).await;
    let cleared =
        twinmesh_tests::next_sample(&alarms, Duration::from_secs(10), "the clearing").await;
    let event: protocol::messages::telemetry::Event =
        protocol::decode(&cleared.payload().to_bytes()).unwrap();
    assert_eq!(event.code, protocol::EventCode::SensorFaultCleared);
    assert!(twin_state(&s, "broken-1")
        .await
        .is_some_and(|s| s.sensor_fault.is_none()));
}

/// The robot's own session poisoning its counters: a `seq` of 2^63 restarts the sequence
/// (not 9.2e18 lost), a stamp of 2^63 ns is refused, a stale stamp stays out of the latency.
#[tokio::test(flavor = "multi_thread")]
async fn seq_jumps_and_wild_stamps_do_not_poison_the_counters() {
    let _g = serial().await;
    let mesh = Mesh::twin();
    let s = session(&mesh.endpoint()).await;
    let robot = session(&mesh.endpoint()).await;
    let _token = robot
        .liveliness()
        .declare_token(keys::alive("odd-1"))
        .await
        .unwrap();
    tokio::time::sleep(Duration::from_millis(300)).await;
    for seq in [0, 1, 2, 1 << 63, (1 << 63) + 1, 5] {
        put(&robot, "odd-1", joints("odd-1", seq, [0.0; 6])).await;
    }
    let mut future = joints("odd-1", 6, [0.0; 6]);
    let text = String::from_utf8(future.clone()).unwrap();
    let stamp = protocol::time::now_ns();
    future = text
        .replace(&stamp_text(&text), &format!("\"stamp_ns\":{}", 1u64 << 63))
        .into_bytes();
    put(&robot, "odd-1", future).await;
    let stale = text
        .replace(
            &stamp_text(&text),
            &format!("\"stamp_ns\":{}", stamp - 60_000_000_000),
        )
        .replace("\"seq\":6", "\"seq\":7");
    put(&robot, "odd-1", stale.into_bytes()).await;
    let st = wait_for(Duration::from_secs(10), "every sample counted", || async {
        let st = core_stats(&s).await;
        (st.received >= 7 && rejected(&st, "future_stamp") >= 1).then_some(st)
    })
    .await;
    let state = twin_state(&s, "odd-1").await.unwrap();
    assert_eq!(state.counters.seq_resets, 2, "{:?}", state.counters);
    assert_eq!(
        state.counters.lost, 1,
        "seq 6 never came: {:?}",
        state.counters
    );
    assert_eq!(st.lost, 1);
    assert_eq!(st.admission.stale_stamps, 1);
    assert!(st.latency.max_ms < 30_000.0, "{:?}", st.latency);
}

/// The `"stamp_ns":<n>` of an encoded document.
fn stamp_text(doc: &str) -> String {
    let start = doc.find("\"stamp_ns\":").unwrap();
    let end = doc[start + 11..]
        .find(|c: char| !c.is_ascii_digit())
        .unwrap()
        + start
        + 11;
    doc[start..end].to_owned()
}
