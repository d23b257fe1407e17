//! (Integration tests unwrap freely: a panic is the failure report.)
// Each test is one scenario over real processes, read top to bottom: long by design.
#![allow(clippy::unwrap_used, clippy::too_many_lines)]
//! The live Foxglove server (`twin-core --foxglove`), checked with a Python client of the
//! Foxglove WebSocket protocol.

use std::time::Duration;

use protocol::keys;
use protocol::messages::twin::TwinState;
use twinmesh_tests::{session, wait_for, Mesh};

#[tokio::test(flavor = "multi_thread")]
async fn a_foxglove_client_gets_the_robots_their_frames_paths_and_logs_live() {
    let _g = twinmesh_tests::serial().await;
    let mut mesh = Mesh::twin_with(&["--foxglove", "127.0.0.1:0"]);
    let port = mesh.procs[0].logged_port(
        "Foxglove WebSocket server on ws://127.0.0.1:",
        Duration::from_secs(30),
    );
    mesh.agent("wiring7", "rw", &[]);
    mesh.agent("jackal", "rj", &[]);
    let s = session(&mesh.endpoint()).await;
    for robot in ["rw", "rj"] {
        wait_for(Duration::from_secs(15), "the robot mirrored", || async {
            meshlink::query::get_one::<TwinState>(
                &s,
                &keys::twin_state(robot),
                Duration::from_secs(1),
            )
            .await
            .ok()
        })
        .await;
    }
    // The client subscribes for 12 s while the twin plans, the jackal drives and the arm is
    // e-stopped and released.
    let client = twinmesh_tests::foxglove::start_client(port, 12);
    tokio::time::sleep(Duration::from_secs(3)).await;
    for args in [
        &[
            "plan",
            "rw",
            "--goal-joints",
            "1.0,0.2,0.6,-0.8,0.1,0.3,0.2",
        ][..],
        &[
            "twist",
            "rj",
            "--linear",
            "0.3",
            "--angular",
            "0.2",
            "--duration-s",
            "2",
        ][..],
        &["estop", "rw", "--reason", "foxglove test"][..],
        &["estop", "rw", "--release"][..],
    ] {
        let out = mesh.twinctl(args);
        assert!(out.success, "{args:?}: {}{}", out.stdout, out.stderr);
    }
    let r = tokio::task::spawn_blocking(move || twinmesh_tests::foxglove::client_report(client))
        .await
        .unwrap();
    assert_eq!(r["server"], "twinmesh twin-core", "{r}");
    twinmesh_tests::foxglove::assert_sdk_channels(&r);
    for (topic, _) in twinmesh_tests::foxglove::CHANNELS {
        assert!(
            r["counts"][topic].as_u64().unwrap_or(0) >= 1,
            "{topic}: {}",
            r["counts"]
        );
    }
    // The scene came when the client subscribed, though the robots appeared before: every
    // link entity locked to a frame the client receives transforms for.
    let frames = twinmesh_tests::foxglove::children(&r["last"]["derived/rw/frames"]);
    let _ = twinmesh_tests::foxglove::assert_robot_body(&r, "rw", 8, &frames);
    // Frames at most 10 per second for the 12 s.
    let n = r["counts"]["derived/rw/frames"].as_u64().unwrap();
    assert!((20..=130).contains(&n), "{n} frame messages");
    assert_eq!(
        r["entities"]["derived/rw/paths"],
        serde_json::json!(["rw/executed", "rw/plan"])
    );
    let driven = twinmesh_tests::foxglove::executed_points(&r, "rj");
    assert!(driven >= 10, "{driven} points driven");
    twinmesh_tests::foxglove::assert_estop_logged(&r, "rw", "foxglove test");
}

#[test]
fn a_public_foxglove_address_needs_saying_so() {
    let mut config = twin_core::config::TwinConfig::new(meshlink::ZenohArgs::default());
    config.foxglove = Some("0.0.0.0:8765".parse().unwrap());
    let e = config.validate().unwrap_err();
    assert!(e.contains("--foxglove-public"), "{e}");
    config.foxglove_public = true;
    config.validate().unwrap();
}
