//! (Integration tests unwrap freely: a panic is the failure report.)
// Each test is one scenario over real processes, read top to bottom: long by design.
#![allow(clippy::unwrap_used, clippy::too_many_lines)]
//! The recorder role of twin-core (`--record <dir>`), checked with the Python `mcap` library.

use std::time::Duration;

use meshlink::publish::TypedPublisher;
use protocol::keys;
use protocol::messages::command::{CommandHeader, TwistCommand};
use protocol::messages::twin::TwinState;
use twinmesh_tests::foxglove::{mcap_count, mcap_files};
use twinmesh_tests::{session, wait_for, Mesh};

async fn mirrored(s: &zenoh::Session, robot: &str) {
    wait_for(Duration::from_secs(15), "the robot mirrored", || async {
        meshlink::query::get_one::<TwinState>(s, &keys::twin_state(robot), Duration::from_secs(1))
            .await
            .ok()
    })
    .await;
}

#[tokio::test(flavor = "multi_thread")]
async fn a_recording_holds_every_published_message_with_json_schema_channels() {
    let _g = twinmesh_tests::serial().await;
    let dir = std::env::temp_dir().join(format!("twinmesh-{}-record", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let mut mesh = Mesh::twin_with(&["--record", dir.to_str().unwrap()]);
    mesh.agent("jackal", "rj", &[]);
    mesh.agent("wiring7", "rw", &[]);
    let s = session(&mesh.endpoint()).await;
    mirrored(&s, "rj").await;
    mirrored(&s, "rw").await;
    // Commands published by this test: the recording must hold each of them.
    let twist = TypedPublisher::<TwistCommand>::command(&s, "rj")
        .await
        .unwrap();
    for _ in 0..20 {
        twist
            .put(&TwistCommand {
                header: CommandHeader::now("test"),
                linear: 0.3,
                angular: 0.1,
                timeout_s: 0.5,
            })
            .await
            .unwrap();
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
    // A plan: the twin publishes its answer on twin/rw/plans, and the recording holds it.
    let out = mesh.twinctl(&[
        "plan",
        "rw",
        "--goal-joints",
        "1.0,0.2,0.6,-0.8,0.1,0.3,0.2",
    ]);
    assert!(out.success, "{}{}", out.stdout, out.stderr);
    // An emergency stop engaged and released: the controller's status says so, and the
    // recording's log channel has both.
    for args in [
        &["estop", "rw", "--reason", "recording test"][..],
        &["estop", "rw", "--release"][..],
    ] {
        let out = mesh.twinctl(args);
        assert!(out.success, "{}{}", out.stdout, out.stderr);
    }
    // The arm stands still: its last recorded frames are the mirror's joints.
    tokio::time::sleep(Duration::from_millis(500)).await;
    let state: TwinState =
        meshlink::query::get_one(&s, &keys::twin_state("rw"), Duration::from_secs(2))
            .await
            .unwrap();
    // Stop the agents (nothing more is published), give the recorder time, stop the twin.
    for p in mesh.procs.iter_mut().skip(1) {
        p.kill_now();
    }
    tokio::time::sleep(Duration::from_millis(1500)).await;
    assert!(
        mesh.procs[0].terminate(Duration::from_secs(20)),
        "twin-core stops cleanly"
    );
    let files = mcap_files(&dir);
    assert!(!files.is_empty(), "no recording in {}", dir.display());
    let r = mcap_count(&files, false);
    assert!(
        r["summary"].as_array().unwrap().iter().all(|b| b == true),
        "{r}"
    );
    assert_eq!(r["json_ok"], true);
    let topics = r["topics"].as_object().unwrap();
    assert_eq!(topics["fleet/rj/cmd/twist"], 20, "{r}");
    // Every telemetry stream of both robots: the agent numbers what it publishes from 0 and
    // starts once the twin's subscriptions have reached it, so the recording holds all of it
    // when it has every number once from the start (a sample or two may still precede the
    // recorder's declaration reaching the agent: Zenoh propagates them one by one).
    for robot in ["rj", "rw"] {
        let streams: &[&str] = if robot == "rj" {
            &["joints", "drive", "status"]
        } else {
            &["joints", "gripper", "status"]
        };
        for stream in streams {
            let topic = format!("fleet/{robot}/telemetry/{stream}");
            let count = topics[&topic].as_u64().unwrap();
            let seq = &r["seq"][&topic];
            let (first, last) = (seq[0].as_u64().unwrap(), seq[1].as_u64().unwrap());
            assert!(
                first <= 2,
                "{topic}: recorded from the start, first seq {first}"
            );
            assert_eq!(
                count,
                last - first + 1,
                "{topic}: every published message once"
            );
            // 50 Hz telemetry, 10 Hz status, for the few seconds of the run.
            let least = if *stream == "status" { 5 } else { 50 };
            assert!(count > least, "{topic}: {count}");
            let schema = &r["schemas"][&topic];
            assert_eq!(
                schema[0],
                format!(
                    "twinmesh.{}",
                    match *stream {
                        "joints" => "joint_state",
                        "drive" => "drive_state",
                        "gripper" => "gripper_state",
                        _ => "controller_status",
                    }
                )
            );
            assert_eq!(schema[1], "jsonschema");
            assert_eq!(schema[2], "json");
        }
    }
    assert_eq!(topics["twin/rw/plans"], 1, "{r}");
    assert_eq!(r["schemas"]["twin/rw/plans"][0], "twinmesh.plan_reply");
    // The derived visual channels for Foxglove, decoded by mcap-protobuf-support with the
    // files' schemas, which are the Python foxglove-sdk's byte for byte.
    twinmesh_tests::foxglove::assert_sdk_channels(&r);
    let children = twinmesh_tests::foxglove::children(&r["first"]["derived/rw/frames"]);
    assert!(
        children.len() >= 8 && children.iter().all(|c| c.starts_with("rw/")),
        "{children:?}"
    );
    let cell = r["first"]["derived/rw/scene"]["entities"]
        .as_array()
        .unwrap()
        .iter()
        .find(|e| e["id"] == "rw/scene")
        .unwrap();
    assert_eq!(cell["frame_id"], "world");
    assert!(
        cell.get("cylinders").is_some() || cell.get("cubes").is_some(),
        "{cell}"
    );
    // The robot's body: one entity per drawn link, locked to that link's frame.
    let links = twinmesh_tests::foxglove::assert_robot_body(&r, "rw", 8, &children);
    // The wrist and gripper as embedded STL models (seed 000's meshes).
    let models: usize = links
        .iter()
        .filter_map(|e| e.get("models").and_then(|m| m.as_array()))
        .map(|m| {
            assert!(m.iter().all(|x| x["media_type"] == "model/stl"));
            m.len()
        })
        .sum();
    assert_eq!(models, protocol::RobotKind::Wiring7.meshes().len());
    // The last frames are the mirrored joints: the flange where FK puts it.
    let last = r["last"]["derived/rw/frames"]["transforms"]
        .as_array()
        .unwrap();
    let flange = last
        .iter()
        .find(|t| t["child_frame_id"] == "rw/flange")
        .unwrap();
    let tree = kinematics::urdf::UrdfTree::of(protocol::RobotKind::Wiring7).unwrap();
    let i = tree.links.iter().position(|l| l == "flange").unwrap();
    let want = tree.link_poses(&state.joints.position)[i]
        .translation
        .vector;
    let t = &flange["translation"];
    let got = nalgebra::Vector3::new(
        t["x"].as_f64().unwrap_or(0.0),
        t["y"].as_f64().unwrap_or(0.0),
        t["z"].as_f64().unwrap_or(0.0),
    );
    assert!(
        (got - want).norm() < 1e-3,
        "flange {got} vs mirrored {want}"
    );
    // The plan as a line of flange positions; each robot's path as it moved.
    for (topic, ids) in [
        ("derived/rw/paths", &["rw/executed", "rw/plan"][..]),
        ("derived/rj/paths", &["rj/executed"][..]),
    ] {
        assert_eq!(r["entities"][topic], serde_json::json!(ids), "{topic}");
    }
    let rj_path = twinmesh_tests::foxglove::executed_points(&r, "rj");
    assert!(rj_path >= 2, "{rj_path} points driven");
    // The e-stop in the log, as the controller reported it.
    twinmesh_tests::foxglove::assert_estop_logged(&r, "rw", "recording test");
    // At most 10 frame updates per second per robot.
    let frames_n = topics["derived/rw/frames"].as_u64().unwrap();
    let joints_n = topics["fleet/rw/telemetry/joints"].as_u64().unwrap();
    assert!(
        frames_n > 5 && frames_n * 4 < joints_n,
        "{frames_n} frames for {joints_n} joint states"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[tokio::test(flavor = "multi_thread")]
async fn a_recorder_killed_with_sigkill_leaves_a_file_the_next_start_finishes_and_indexes() {
    let _g = twinmesh_tests::serial().await;
    let dir = std::env::temp_dir().join(format!("twinmesh-{}-record-kill", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let mut mesh = Mesh::twin_with(&["--record", dir.to_str().unwrap(), "--record-sync-ms", "500"]);
    mesh.agent("jackal", "rk", &[]);
    let s = session(&mesh.endpoint()).await;
    mirrored(&s, "rk").await;
    tokio::time::sleep(Duration::from_secs(3)).await;
    mesh.procs[0].kill_now();
    let files = mcap_files(&dir);
    assert_eq!(files.len(), 1);
    let r = mcap_count(&files, true);
    assert_eq!(r["json_ok"], true);
    let topic = "fleet/rk/telemetry/drive";
    let count = r["topics"][topic].as_u64().unwrap();
    let seq = &r["seq"][topic];
    // At 50 Hz for 3 s, synced every 0.5 s: at least 2 s of drive telemetry survive, every
    // message up to the last synced chunk, none missing.
    assert!(count >= 100, "{r}");
    assert_eq!(
        count,
        seq[1].as_u64().unwrap() - seq[0].as_u64().unwrap() + 1,
        "{r}"
    );
    let killed = files[0].clone();
    let kill_ns = protocol::time::now_ns();

    // The recorder starts again on the same directory: it finishes the file the killed one
    // left (every message the stream reader read is kept) and indexes it for history.
    let mut again =
        Mesh::twin_with(&["--record", dir.to_str().unwrap(), "--record-sync-ms", "500"]);
    again.agent("jackal", "rk2", &[]);
    let s = session(&again.endpoint()).await;
    mirrored(&s, "rk2").await;
    // The Python `mcap` library's seeking reader (make_reader) now reads the killed file.
    let seeking = mcap_count(std::slice::from_ref(&killed), false);
    assert_eq!(seeking["summary"], serde_json::json!([true]), "{seeking}");
    assert_eq!(seeking["topics"][topic].as_u64(), Some(count), "{seeking}");
    assert_eq!(seeking["seq"][topic], r["seq"][topic], "{seeking}");
    // History answers for the time before the kill, from that file.
    let until: zenoh::query::TimeRange = zenoh::query::TimeRange::<std::time::SystemTime> {
        start: zenoh::query::TimeBound::Unbounded,
        end: zenoh::query::TimeBound::Inclusive(
            std::time::UNIX_EPOCH + Duration::from_nanos(kill_ns),
        ),
    }
    .into();
    let before = history(
        &s,
        &format!(
            "{}?_time={until}",
            keys::twin_history("rk", protocol::messages::telemetry::Stream::Drive)
        ),
    )
    .await;
    assert_eq!(before.len() as u64, count, "history of rk before the kill");
    assert_eq!(
        (before[0].1, before[before.len() - 1].1),
        (seq[0].as_u64().unwrap(), seq[1].as_u64().unwrap())
    );
    // twinctl repairs by hand what twin-core repairs at start: on a finished file, nothing.
    let out = again.twinctl(&["--json", "recording", "repair", killed.to_str().unwrap()]);
    assert!(out.success, "{}{}", out.stdout, out.stderr);
    assert!(
        out.stdout.contains("\"was\":\"complete\""),
        "{}",
        out.stdout
    );
    drop(again);
    let _ = std::fs::remove_dir_all(&dir);
}

/// Every reply of a history query: (recorded log time ns, header seq).
async fn history(s: &zenoh::Session, selector: &str) -> Vec<(u64, u64)> {
    let replies = s
        .get(selector)
        .consolidation(zenoh::query::ConsolidationMode::None)
        .timeout(Duration::from_secs(10))
        .await
        .unwrap();
    let mut out = Vec::new();
    while let Ok(r) = replies.recv_async().await {
        let sample = r.result().unwrap_or_else(|e| {
            panic!(
                "{selector}: {}",
                String::from_utf8_lossy(&e.payload().to_bytes())
            )
        });
        let ts = sample
            .timestamp()
            .expect("history replies carry the log time");
        let doc: serde_json::Value = serde_json::from_slice(&sample.payload().to_bytes()).unwrap();
        out.push((
            ts.get_time().to_duration().as_nanos() as u64,
            doc["header"]["seq"].as_u64().unwrap(),
        ));
    }
    out
}

#[tokio::test(flavor = "multi_thread")]
async fn a_history_query_returns_exactly_the_samples_in_its_range() {
    let _g = twinmesh_tests::serial().await;
    let dir = std::env::temp_dir().join(format!("twinmesh-{}-history", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    // One file per second: the range spans closed files and the file being written.
    let mut mesh = Mesh::twin_with(&[
        "--record",
        dir.to_str().unwrap(),
        "--record-max-file-s",
        "1",
    ]);
    mesh.agent("jackal", "rh", &[]);
    let s = session(&mesh.endpoint()).await;
    mirrored(&s, "rh").await;
    tokio::time::sleep(Duration::from_secs(5)).await;
    let key = keys::twin_history("rh", protocol::messages::telemetry::Stream::Drive);
    let all = history(&s, &key).await;
    assert!(all.len() > 150, "{} samples", all.len());
    assert!(mcap_files(&dir).len() >= 3, "rotated every second");
    // Oldest first, each sample once, no gap.
    assert!(all
        .windows(2)
        .all(|w| w[1].0 >= w[0].0 && w[1].1 == w[0].1 + 1));
    // A range in the middle (Zenoh's time-range syntax, absolute RFC 3339 bounds).
    let t0 = all[all.len() / 5].0;
    let t1 = all[all.len() * 3 / 5].0;
    let at = |ns: u64| std::time::UNIX_EPOCH + Duration::from_nanos(ns);
    let range: zenoh::query::TimeRange = zenoh::query::TimeRange::<std::time::SystemTime> {
        start: zenoh::query::TimeBound::Inclusive(at(t0)),
        end: zenoh::query::TimeBound::Inclusive(at(t1)),
    }
    .into();
    let part = history(&s, &format!("{key}?_time={range}")).await;
    // RFC 3339 in the selector keeps microseconds: compare at that resolution.
    let us = |ns: u64| ns / 1000;
    let expected: Vec<(u64, u64)> = all
        .iter()
        .filter(|(t, _)| us(*t) >= us(t0) && us(*t) <= us(t1))
        .copied()
        .collect();
    assert!(!part.is_empty());
    assert_eq!(part, expected);
    // twinctl reads it too, and names a bad request.
    let out = mesh.twinctl(&["history", "rh", "drive", "--since", "10m"]);
    assert!(
        out.success && out.stdout.contains("samples of fleet/rh/telemetry/drive"),
        "{}{}",
        out.stdout,
        out.stderr
    );
    let out = mesh.twinctl(&["history", "rh", "drive", "--since", "10 minutes"]);
    assert!(
        !out.success && out.stderr.contains("needs a unit") || out.stderr.contains("not a number"),
        "{}",
        out.stderr
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[tokio::test(flavor = "multi_thread")]
async fn a_replay_reproduces_the_mirrored_states_and_commands_nothing() {
    let _g = twinmesh_tests::serial().await;
    let dir = std::env::temp_dir().join(format!("twinmesh-{}-replay", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    // Record a wiring robot moving.
    let mut live = Mesh::twin_with(&["--record", dir.to_str().unwrap()]);
    live.agent("wiring7", "rp", &[]);
    let s = session(&live.endpoint()).await;
    mirrored(&s, "rp").await;
    let out = live.twinctl(&[
        "move",
        "rp",
        "--degrees",
        "--joints",
        "1.0,20,40,-50,10,20,30",
        "--wait",
    ]);
    assert!(out.success, "{}{}", out.stdout, out.stderr);
    tokio::time::sleep(Duration::from_millis(500)).await;
    let recorded =
        meshlink::query::get_one::<TwinState>(&s, &keys::twin_state("rp"), Duration::from_secs(1))
            .await
            .unwrap();
    live.procs[1].kill_now();
    tokio::time::sleep(Duration::from_millis(1200)).await;
    assert!(live.procs[0].terminate(Duration::from_secs(20)));
    drop(s);
    drop(live);
    let files = mcap_files(&dir);
    assert_eq!(files.len(), 1);

    // A fresh twin, no robot: the replay alone makes it mirror rp.
    let replay_twin = Mesh::twin();
    let s = session(&replay_twin.endpoint()).await;
    let commands = std::sync::Arc::new(std::sync::atomic::AtomicU64::new(0));
    let c = std::sync::Arc::clone(&commands);
    let _cmds = s
        .declare_subscriber(keys::commands_of("rp"))
        .callback(move |_| {
            c.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        })
        .await
        .unwrap();
    // This session reaches the twin (so it would see any command) before the replay starts.
    wait_for(Duration::from_secs(15), "the replay twin", || async {
        meshlink::query::get_one::<protocol::messages::twin::TwinStats>(
            &s,
            &keys::twin_stats("twin-core"),
            Duration::from_secs(1),
        )
        .await
        .ok()
    })
    .await;
    let out = replay_twin.twinctl(&["replay", files[0].to_str().unwrap(), "--speed", "4"]);
    assert!(out.success, "{}{}", out.stdout, out.stderr);
    assert!(
        out.stderr.contains("nothing replayed is sent as a command"),
        "{}",
        out.stderr
    );
    let replayed =
        meshlink::query::get_one::<TwinState>(&s, &keys::twin_state("rp"), Duration::from_secs(2))
            .await
            .unwrap();
    assert!(replayed.replayed && !recorded.replayed);
    for (a, b) in replayed
        .joints
        .position
        .iter()
        .zip(&recorded.joints.position)
    {
        assert!(
            (a - b).abs() < 1e-3,
            "{:?} vs {:?}",
            replayed.joints.position,
            recorded.joints.position
        );
    }
    // The recording held the move command: it was not replayed, and the twin refuses to
    // command the replayed robot.
    let out = replay_twin.twinctl(&["execute", "rp", "--goal-joints", "1.0,0.1,0.2,0.3,0,0,0"]);
    assert!(
        !out.success && out.stderr.contains("replay"),
        "{}{}",
        out.stdout,
        out.stderr
    );
    assert_eq!(commands.load(std::sync::atomic::Ordering::Relaxed), 0);
    let _ = std::fs::remove_dir_all(&dir);
}
