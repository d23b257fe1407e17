//! The secured mesh of the security tests on loopback: certificates from `deploy/certs.sh`,
//! a cloud and an edge zenohd router joined by mutual TLS with `deploy/secure.py`'s access
//! control, client configurations per identity, the Python intruder.
#![allow(
    clippy::unwrap_used,
    clippy::missing_panics_doc,
    clippy::must_use_candidate
)]

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

use protocol::keys;
use protocol::messages::twin::{TwinState, TwinStats};

use crate::{cloud_router, workspace_root, zenohd, Proc};

/// Runs `program` with `args` in the workspace root; its standard output (fails the test on
/// a failure).
pub fn run(program: &str, args: &[&str]) -> String {
    let out = crate::run_ok(
        Command::new(program)
            .args(args)
            .current_dir(workspace_root()),
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// A zenohd router with `deploy/zenoh/<config>` and `secure.py router <role>`'s options.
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
pub fn client(certs: &Path, identity: &str, port: u16) -> PathBuf {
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
pub fn intruder(config: &Path, action: &str, robot: &str) -> (i32, String) {
    let script = workspace_root().join("tests/python/intruder.py");
    let out = Command::new("python3")
        .arg(script)
        .arg(config)
        .args([action, robot])
        .output()
        .unwrap();
    let text = crate::combined(&out);
    (out.status.code().unwrap_or(-1), text)
}

/// The twin's state of `robot`; `None` without an answer within 2 s.
pub async fn state(s: &zenoh::Session, robot: &str) -> Option<TwinState> {
    meshlink::query::get_one(s, &keys::twin_state(robot), Duration::from_secs(2))
        .await
        .ok()
}

/// The twin's stats; `None` when no answer came within 2 s (the routers may be busy taking an
/// oversized payload apart: the callers poll).
pub async fn stats(s: &zenoh::Session) -> Option<TwinStats> {
    crate::twin_stats(s, "twin-core").await
}

/// `twinctl` with the client configuration `config` (killed after 60 s).
pub fn twinctl(config: &Path, args: &[&str]) -> crate::Output {
    let mut a = vec!["--zenoh-config".to_owned(), config.display().to_string()];
    a.extend(args.iter().map(|s| (*s).to_owned()));
    crate::run("twinctl", &a, Duration::from_secs(60)).unwrap()
}

/// The certificates (`deploy/certs.sh`'s default identities) and the two routers: the cloud
/// (sites a and b) and site a's edge router, connected to it.
#[derive(Debug)]
pub struct Secured {
    /// The certificates' directory.
    pub certs: PathBuf,
    _cloud: Proc,
    _edge: Proc,
    /// The cloud router's port.
    pub pc: u16,
    /// The edge router's port.
    pub pe: u16,
}

impl Secured {
    /// Makes the certificates in a fresh directory named after `tag` and starts the routers.
    #[must_use]
    pub fn start(tag: &str) -> Self {
        let certs = std::env::temp_dir().join(format!("twinmesh-{tag}-{}", std::process::id()));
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
        // Clients give up if their router is not there yet: the logged port is a bound
        // listener.
        let pe = edge.logged_port(reached, Duration::from_secs(30));
        Self {
            certs,
            _cloud: cloud,
            _edge: edge,
            pc,
            pe,
        }
    }

    /// twin-core (identity `twin-core`, recording) on the cloud router.
    #[must_use]
    pub fn twin(&self) -> Proc {
        Proc::start(
            "twin-core",
            &[
                "--zenoh-config".into(),
                client(&self.certs, "twin-core", self.pc)
                    .display()
                    .to_string(),
                "--record".into(),
                self.certs.join("recording").display().to_string(),
            ],
        )
    }

    /// The edge agent of jetcobot `a-1` (identity `edge-a`) on the edge router.
    #[must_use]
    pub fn agent(&self) -> Proc {
        Proc::start(
            "edge-agent",
            &[
                "--kind".into(),
                "jetcobot".into(),
                "--robot".into(),
                "a-1".into(),
                "--zenoh-config".into(),
                client(&self.certs, "edge-a", self.pe).display().to_string(),
            ],
        )
    }
}
