//! Checks of the derived Foxglove channels as the Python readers report them: a recording
//! (`python/mcap_count.py`) and a live client (`python/foxglove_ws_client.py`) print the same
//! document (`schemas`, `sdk_schemas`, `first`, `last`, `entities`, `logs`).

use std::path::{Path, PathBuf};

use serde_json::Value;

/// The MCAP files in `dir`, in name order.
///
/// # Panics
/// When `dir` cannot be read.
#[must_use]
pub fn mcap_files(dir: &Path) -> Vec<PathBuf> {
    let mut f: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "mcap"))
        .collect();
    f.sort();
    f
}

/// The Python `mcap` reader's view of `files` (`python/mcap_count.py`; `stream`: read as a
/// stream, as for a file whose writer was killed).
///
/// # Panics
/// When the script fails or prints no JSON document.
#[must_use]
pub fn mcap_count(files: &[PathBuf], stream: bool) -> Value {
    let mut cmd = std::process::Command::new("python3");
    cmd.arg(crate::workspace_root().join("tests/python/mcap_count.py"));
    if stream {
        cmd.arg("--stream");
    }
    let out = crate::run_ok(cmd.args(files));
    serde_json::from_slice(&out.stdout).unwrap_or_else(|e| {
        panic!(
            "mcap_count.py: {e}: {}",
            String::from_utf8_lossy(&out.stdout)
        )
    })
}

/// Starts the Python client of the Foxglove WebSocket protocol
/// (`python/foxglove_ws_client.py`) on the live server at `ws://127.0.0.1:<port>`: it subscribes
/// to every derived channel for `seconds` and then prints its report.
///
/// # Panics
/// When `python3` does not start.
#[must_use]
pub fn start_client(port: u16, seconds: u32) -> std::process::Child {
    std::process::Command::new("python3")
        .arg(crate::workspace_root().join("tests/python/foxglove_ws_client.py"))
        .arg(format!("ws://127.0.0.1:{port}"))
        .args(["--seconds", &seconds.to_string()])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| panic!("python3 foxglove_ws_client.py: {e}"))
}

/// Waits for a client of [`start_client`]: its report (`server`, `schemas`, `counts`, ...).
///
/// # Panics
/// When the client failed or printed no JSON document.
#[must_use]
pub fn client_report(client: std::process::Child) -> Value {
    let out = client
        .wait_with_output()
        .unwrap_or_else(|e| panic!("foxglove_ws_client.py: {e}"));
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap_or_else(|e| panic!("its report: {e}"))
}

/// The channels of a wiring robot `rw` and a jackal `rj`, and their Foxglove schemas.
pub const CHANNELS: [(&str, &str); 8] = [
    ("derived/rw/frames", "foxglove.FrameTransforms"),
    ("derived/rw/scene", "foxglove.SceneUpdate"),
    ("derived/rw/paths", "foxglove.SceneUpdate"),
    ("derived/rw/log", "foxglove.Log"),
    ("derived/rj/frames", "foxglove.FrameTransforms"),
    ("derived/rj/scene", "foxglove.SceneUpdate"),
    ("derived/rj/paths", "foxglove.SceneUpdate"),
    ("derived/rj/pose", "foxglove.PoseInFrame"),
];

/// Every channel of [`CHANNELS`] is protobuf with the Python foxglove-sdk's schema, byte for
/// byte.
///
/// # Panics
/// When one is not.
pub fn assert_sdk_channels(r: &Value) {
    for (topic, name) in CHANNELS {
        assert_eq!(
            r["schemas"][topic],
            serde_json::json!([name, "protobuf", "protobuf"]),
            "{topic}: {}",
            r["schemas"]
        );
        assert_eq!(
            r["sdk_schemas"][topic], true,
            "{topic}: not the SDK's schema"
        );
    }
}

/// The robot's body in the first scene message of `robot`: one entity per drawn link (at
/// least `links`), frame-locked to that link's frame, every such frame among `frames`; the
/// link entities, returned.
///
/// # Panics
/// When it is not so.
#[must_use = "the link entities, for further checks"]
pub fn assert_robot_body<'a>(
    r: &'a Value,
    robot: &str,
    links: usize,
    frames: &[&str],
) -> Vec<&'a Value> {
    let entities = r["first"][format!("derived/{robot}/scene")]["entities"]
        .as_array()
        .unwrap_or_else(|| panic!("no scene of {robot}"));
    let body: Vec<&Value> = entities
        .iter()
        .filter(|e| e["id"] != format!("{robot}/scene").as_str())
        .collect();
    assert!(body.len() >= links, "{} link entities", body.len());
    for e in &body {
        let frame = e["frame_id"].as_str().unwrap_or_default();
        assert_eq!(e["id"].as_str(), Some(frame), "{e}");
        assert_eq!(e["frame_locked"], true, "{e}");
        assert!(frames.contains(&frame), "{frame} has no transform");
    }
    body
}

/// The child frames of a frames message.
#[must_use]
pub fn children(frames: &Value) -> Vec<&str> {
    frames["transforms"]
        .as_array()
        .map(|t| {
            t.iter()
                .filter_map(|x| x["child_frame_id"].as_str())
                .collect()
        })
        .unwrap_or_default()
}

/// The e-stop engaged with `reason`, then released, in `robot`'s log channel.
///
/// # Panics
/// When the log does not say so in that order.
pub fn assert_estop_logged(r: &Value, robot: &str, reason: &str) {
    let logs: Vec<&str> = r["logs"][format!("derived/{robot}/log")]
        .as_array()
        .map(|l| l.iter().filter_map(Value::as_str).collect())
        .unwrap_or_default();
    let engaged = logs
        .iter()
        .position(|m| m.starts_with("emergency stop engaged") && m.contains(reason));
    let released = logs.iter().position(|m| *m == "emergency stop released");
    assert!(
        matches!((engaged, released), (Some(a), Some(b)) if a < b),
        "{logs:?}"
    );
}

/// The number of points of the last executed path of `robot`.
#[must_use]
pub fn executed_points(r: &Value, robot: &str) -> usize {
    r["last"][format!("derived/{robot}/paths")]["entities"][0]["lines"][0]["points"]
        .as_array()
        .map_or(0, Vec::len)
}
