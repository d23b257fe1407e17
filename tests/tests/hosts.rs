//! (Integration tests unwrap freely: a panic is the failure report.)
#![allow(clippy::unwrap_used)]
//! The real deployment path, end to end: `deploy/local-hosts.sh deploy` boots three systemd
//! hosts (systemd-nspawn containers in network namespaces tm-cloud, tm-edge-a and tm-edge-b,
//! each with an sshd), and `deploy/deploy.py install`, `start` and `status` install the secure
//! topology `deploy/topology.local-hosts.json` into them over ssh: zenohd routers with mutual
//! TLS and access control, twin-core, the registry and three edge agents as hardened units of
//! the user `twinmesh`. Then `deploy/local-hosts.sh test` runs its scenarios (e-stop,
//! intruders, a partition, a twin killed by SIGKILL and restarted by systemd) against what it
//! installed. Needs root (namespaces, containers); every address is inside the namespaces.

use std::fmt::Write as _;
use std::process::Command;

use twinmesh_tests::workspace_root;

fn local_hosts(action: &str, state: &std::path::Path) -> (bool, String) {
    let out = Command::new(workspace_root().join("deploy/local-hosts.sh"))
        .arg(action)
        .current_dir(workspace_root())
        .env("TWINMESH_BIN", workspace_root().join("target/debug"))
        .env("TWINMESH_HOSTS_DIR", state)
        .output()
        .unwrap_or_else(|e| panic!("deploy/local-hosts.sh {action}: {e}"));
    let text = twinmesh_tests::combined(&out);
    (out.status.success(), text)
}

/// Takes the hosts down however the test ends.
struct Down(std::path::PathBuf);

impl Drop for Down {
    fn drop(&mut self) {
        let _ = local_hosts("down", &self.0);
    }
}

fn logs(state: &std::path::Path) -> String {
    let mut out = String::new();
    for name in [
        "deploy-install.log",
        "deploy-start.log",
        "deploy-status.log",
        "host-cloud.log",
    ] {
        let text = std::fs::read_to_string(state.join("logs").join(name)).unwrap_or_default();
        let tail: Vec<&str> = text.lines().rev().take(40).collect();
        let _ = writeln!(out, "---- {name} (last lines) ----");
        for l in tail.into_iter().rev() {
            out.push_str(l);
            out.push('\n');
        }
    }
    out
}

#[test]
fn deploy_py_installs_the_secure_mesh_on_three_systemd_hosts_and_the_scenarios_pass_on_it() {
    assert!(
        Command::new("id")
            .arg("-u")
            .output()
            .is_ok_and(|o| o.stdout.trim_ascii() == b"0"),
        "this test boots systemd hosts in network namespaces: it needs root (./test.sh runs as root or through sudo)"
    );
    let state = std::env::temp_dir().join(format!("twinmesh-hosts-{}", std::process::id()));
    // A run interrupted earlier may have left its hosts up.
    let _ = local_hosts("down", &state);
    let _down = Down(state.clone());

    let (ok, out) = local_hosts("deploy", &state);
    println!("{out}");
    assert!(ok, "deploy failed:\n{out}\n{}", logs(&state));
    assert!(out.contains("installed: 8 units running"), "{out}");
    assert!(out.contains("the twin sees 7 robots online"), "{out}");
    for host in ["cloud", "edge-a", "edge-b"] {
        assert!(
            out.contains(&format!(
                "host {host}: keys 0600 of twinmesh in a 0700 directory, services run as twinmesh"
            )),
            "{out}"
        );
    }
    // Each host was given only its own identities' keys.
    let install = std::fs::read_to_string(state.join("logs/deploy-install.log")).unwrap();
    assert!(
        install.contains("root@10.77.1.2:/etc/twinmesh/certs/"),
        "{install}"
    );
    let edge_keys = install
        .lines()
        .find(|l| l.contains("scp") && l.contains("root@10.77.1.2:/etc/twinmesh/certs/"))
        .unwrap();
    assert!(
        edge_keys.contains("edge-a.key") && !edge_keys.contains("twin-core.key"),
        "{edge_keys}"
    );

    let (ok, out) = local_hosts("test", &state);
    println!("{out}");
    assert!(
        ok,
        "the scenarios failed on the installed mesh:\n{out}\n{}",
        logs(&state)
    );
    for scenario in ["estop", "security", "partition", "restart"] {
        assert!(out.contains(&format!("| {scenario}")), "{out}");
    }
    assert!(!out.contains("FAIL"), "{out}");
}
