//! (Integration tests unwrap freely: a panic is the failure report.)
// Each test is one scenario over real processes, read top to bottom: long by design.
#![allow(clippy::unwrap_used, clippy::too_many_lines)]
//! A recording's Foxglove 3D scene drawn to a picture: the Python `mcap` and
//! `mcap-protobuf-support` readers assemble the `derived/<robot>/scene`, `paths` and `frames`
//! channels as Foxglove's 3D panel does (`tests/python/foxglove_scene.py`), and three.js (the
//! library that panel is built on) draws them in headless Chromium (`tests/web/scene.mjs`).
//!
//! With `TWINMESH_REFRESH_PICTURES=1` the picture replaces the README's
//! (`docs/src/images/recording-3d-wiring7.png`).

use std::collections::BTreeSet;
use std::path::Path;
use std::time::Duration;

use protocol::RobotKind;
use serde_json::Value;
use twinmesh_tests::{session, workspace_root, Mesh};

/// Executed: the arm reaches over the bench.
const GOAL: &str = "1.0,0.2,0.6,-0.8,0.1,0.3,0.2";
/// Planned only (drawn as the plan): the same reach further along the rail.
const PLANNED: &str = "2.6,0.2,0.6,-0.8,0.1,0.3,0.2";

#[tokio::test(flavor = "multi_thread")]
async fn a_recording_s_foxglove_scene_draws_the_robot_its_cell_and_its_paths() {
    let _g = twinmesh_tests::serial().await;
    let dir = twinmesh_tests::scratch_dir("scene-picture");
    let record = dir.join("rec");
    std::fs::create_dir_all(&record).unwrap();
    let mut mesh = Mesh::twin_with(&["--record", record.to_str().unwrap()]);
    mesh.agent("wiring7", "rw", &[]);
    let s = session(&mesh.endpoint()).await;
    twinmesh_tests::wait_mirrored(&s, &["rw"], Duration::from_secs(20)).await;
    let _ = mesh.execute("rw", GOAL);
    let out = mesh.twinctl(&["plan", "rw", "--goal-joints", PLANNED, "--seed", "5"]);
    assert!(out.success, "{}{}", out.stdout, out.stderr);
    // A second's sync, then a clean stop: the file is finished (summary, indexes).
    tokio::time::sleep(Duration::from_millis(1500)).await;
    assert!(
        mesh.procs[0].terminate(Duration::from_secs(20)),
        "{}",
        mesh.procs[0].log()
    );
    let files = twinmesh_tests::foxglove::mcap_files(&record);
    assert!(!files.is_empty());

    // The scene as Foxglove assembles it.
    let out = std::process::Command::new("python3")
        .arg(workspace_root().join("tests/python/foxglove_scene.py"))
        .args(["--robot", "rw"])
        .args(&files)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let scene_json = dir.join("scene.json");
    std::fs::write(&scene_json, &out.stdout).unwrap();
    let scene: Value = serde_json::from_slice(&out.stdout).unwrap();
    let ids: BTreeSet<&str> = scene["entities"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| e["id"].as_str().unwrap())
        .collect();
    let tree = kinematics::urdf::UrdfTree::of(RobotKind::Wiring7).unwrap();
    let visuals = kinematics::urdf::link_visuals(&tree).unwrap();
    let mut want: BTreeSet<String> = tree
        .links
        .iter()
        .zip(&visuals)
        .filter(|(_, v)| !v.is_empty())
        .map(|(l, _)| format!("rw/{l}"))
        .collect();
    want.extend(["rw/scene", "rw/executed", "rw/plan"].map(String::from));
    assert_eq!(
        ids,
        want.iter().map(String::as_str).collect(),
        "the cell, a body entity per drawn link, the executed path and the plan"
    );
    for e in scene["entities"].as_array().unwrap() {
        let frame = e["frame_id"].as_str().unwrap();
        assert!(
            frame == "world" || scene["frames"].get(frame).is_some(),
            "{}: frame {frame} has no transform",
            e["id"]
        );
    }

    // Drawn in headless Chromium.
    let picture = dir.join("scene.png");
    let out = std::process::Command::new("node")
        .current_dir(workspace_root().join("tests/web"))
        .arg("scene.mjs")
        .arg(&scene_json)
        .arg(&picture)
        .arg("twin-core --record: derived/rw/scene, paths, frames (three.js)")
        .output()
        .expect("node (Node.js) runs tests/web/scene.mjs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    let report: Value = serde_json::from_str(stdout.trim())
        .unwrap_or_else(|e| panic!("scene.mjs printed no report ({e}): {stdout}"));
    assert!(
        out.status.success(),
        "{report}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(report["console_errors"], serde_json::json!([]), "{report}");
    let drawn = &report["drawn"];
    assert_eq!(
        drawn["entities"],
        ids.len(),
        "every entity resolved: {report}"
    );
    assert_eq!(drawn["unresolved"], serde_json::json!([]));
    assert!(
        drawn["models"].as_u64().unwrap() >= 1,
        "the STL meshes: {report}"
    );
    assert_eq!(
        drawn["lines"], 2,
        "the plan and the executed path: {report}"
    );
    let p = &report["picture"];
    assert!(
        p["non_background_fraction"].as_f64().unwrap() > 0.05
            && p["colours"].as_u64().unwrap() > 32,
        "the picture shows the scene: {report}"
    );
    if std::env::var_os("TWINMESH_REFRESH_PICTURES").is_some() {
        let to = workspace_root().join("docs/src/images/recording-3d-wiring7.png");
        std::fs::create_dir_all(to.parent().unwrap()).unwrap();
        std::fs::copy(&picture, &to).unwrap();
        println!("picture refreshed: {}", to.display());
    }
    let _ = std::fs::remove_dir_all(Path::new(&dir));
}
