//! ROS 2 in the tests: every DDS participant (the gateway's, the edge agent's ROS 2 source's,
//! rclpy's) runs in a network namespace that the test creates for itself, with nothing but
//! loopback in it, so that DDS discovery's multicast never leaves the test.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::{combined, workspace_root, Proc};

/// Set in the child that runs a test inside its own network namespace, to the test's name.
const INSIDE: &str = "TWINMESH_NETNS_TEST";

/// Runs the calling test in a network namespace of its own: outside, it starts this test
/// binary again for `test` alone under `unshare --net`, shows its output and fails if it
/// failed (or ran no test), and returns false (the caller returns); inside, it brings
/// loopback up and returns true (the caller runs its body there).
///
/// # Panics
/// When `unshare` cannot run (it needs root, or user namespaces for `--map-root-user`), or
/// the test failed inside.
#[must_use]
pub fn in_own_netns(test: &str) -> bool {
    if std::env::var(INSIDE).as_deref() == Ok(test) {
        let out = Command::new("ip")
            .args(["link", "set", "lo", "up", "multicast", "on"])
            .output()
            .unwrap_or_else(|e| panic!("ip (iproute2) did not start: {e}"));
        assert!(
            out.status.success(),
            "ip link set lo up: {}",
            combined(&out)
        );
        return true;
    }
    let exe = std::env::current_exe().unwrap_or_else(|e| panic!("current_exe: {e}"));
    let mut cmd = Command::new("unshare");
    cmd.arg("--net");
    // Root makes the namespace itself; anyone else through a user namespace.
    if !is_root() {
        cmd.arg("--map-root-user");
    }
    cmd.arg("--")
        .arg(&exe)
        .args([test, "--exact", "--nocapture", "--test-threads=1"])
        .env(INSIDE, test);
    let out = cmd
        .output()
        .unwrap_or_else(|e| panic!("unshare (util-linux) did not start: {e}"));
    let text = combined(&out);
    println!("--- {test} in its own network namespace ---\n{text}");
    assert!(
        out.status.success() && text.contains("1 passed"),
        "{test} failed in its network namespace (above)"
    );
    false
}

fn is_root() -> bool {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("Uid:"))
                .and_then(|l| l.split_whitespace().nth(2).map(|u| u == "0"))
        })
        .unwrap_or(false)
}

/// The Python of the ROS 2 virtual environment (`./test.sh` makes it from
/// `tests/python/ros2-requirements.txt`): `$TWINMESH_ROS2_VENV/bin/python3`, default
/// `.venv-ros2` in the workspace.
#[must_use]
pub fn python() -> PathBuf {
    let venv = std::env::var_os("TWINMESH_ROS2_VENV")
        .map_or_else(|| workspace_root().join(".venv-ros2"), PathBuf::from);
    let p = venv.join("bin/python3");
    assert!(
        p.exists(),
        "{} not found: ./test.sh makes the ROS 2 virtual environment (or set TWINMESH_ROS2_VENV)",
        p.display()
    );
    p
}

/// Starts `tests/python/ros2_node.py <args>`, an rclpy node on Fast DDS, logging to a file
/// (`Proc::log`): one JSON document per line for what it received.
#[must_use]
pub fn node(name: &str, args: &[&str]) -> Proc {
    let script = workspace_root().join("tests/python/ros2_node.py");
    let mut all = vec![script.display().to_string()];
    all.extend(args.iter().map(|s| (*s).to_owned()));
    Proc::start_program_env(
        name,
        &python(),
        &all,
        &[
            ("RMW_IMPLEMENTATION", Path::new("rmw_fastrtps_cpp")),
            ("PYTHONUNBUFFERED", Path::new("1")),
        ],
    )
}

/// The JSON lines of a node's log whose `topic` is `topic`.
#[must_use]
pub fn lines(p: &Proc, topic: &str) -> Vec<serde_json::Value> {
    p.log()
        .lines()
        .filter_map(|l| serde_json::from_str::<serde_json::Value>(l).ok())
        .filter(|v| v["topic"] == topic)
        .collect()
}
