//! Harness for Twinmesh's integration tests: start the real binaries on 127.0.0.1 with free
//! ports and multicast scouting off, talk to them over real Zenoh links, and clean up.

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use anyhow::{bail, Context};

pub mod foxglove;
pub mod reference;
pub mod ros2;
pub mod secured;
pub mod snippets;

/// Serialises the process-heavy tests of one test binary: the machine has two cores, and
/// several meshes at once would only measure the scheduler.
pub async fn serial() -> tokio::sync::MutexGuard<'static, ()> {
    static LOCK: tokio::sync::Mutex<()> = tokio::sync::Mutex::const_new(());
    LOCK.lock().await
}

/// `tcp/127.0.0.1:<port>`
#[must_use]
pub fn endpoint(port: u16) -> String {
    format!("tcp/127.0.0.1:{port}")
}

/// The directory holding the workspace's binaries (`target/<profile>`).
pub fn bin_dir() -> PathBuf {
    // Test executables live in target/<profile>/deps.
    let exe = std::env::current_exe().unwrap_or_else(|e| panic!("current_exe: {e}"));
    exe.parent().and_then(Path::parent).map_or_else(
        || panic!("unexpected test executable path {}", exe.display()),
        Path::to_path_buf,
    )
}

/// Path of a workspace binary, with a clear message if it was not built.
#[must_use]
pub fn bin(name: &str) -> PathBuf {
    let p = bin_dir().join(name);
    assert!(
        p.exists(),
        "{} not found; build the binaries first (./test.sh does: cargo build --workspace --bins)",
        p.display()
    );
    p
}

/// A child process that is killed when dropped; its output goes to a log file.
#[derive(Debug)]
pub struct Proc {
    name: String,
    child: Child,
    log: PathBuf,
}

/// Runs `cmd` to its end; fails the test, naming the command and showing its output, unless
/// it started and exited successfully.
pub fn run_ok(cmd: &mut Command) -> std::process::Output {
    let out = cmd
        .output()
        .unwrap_or_else(|e| panic!("{cmd:?} did not start: {e}"));
    assert!(out.status.success(), "{cmd:?} failed:\n{}", combined(&out));
    out
}

/// A finished command's stdout then stderr, as a failure report shows them.
#[must_use]
pub fn combined(out: &std::process::Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    )
}

/// The `zenohd` router (Zenoh's own, `cargo install zenohd --version 1.10.2 --locked`, which
/// `./test.sh` does): `$ZENOHD`, else `zenohd` on the `PATH`, else `~/.cargo/bin/zenohd`.
#[must_use]
pub fn zenohd() -> PathBuf {
    if let Some(p) = std::env::var_os("ZENOHD") {
        return PathBuf::from(p);
    }
    let on_path = std::env::var_os("PATH").and_then(|paths| {
        std::env::split_paths(&paths)
            .map(|d| d.join("zenohd"))
            .find(|p| p.is_file())
    });
    let home = std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".cargo/bin/zenohd"));
    on_path.or(home.filter(|p| p.is_file())).unwrap_or_else(|| {
        panic!("zenohd not found: cargo install zenohd --version 1.10.2 --locked (or set ZENOHD)")
    })
}

/// zenohd's storage manager and filesystem backend (built for our zenohd by
/// `deploy/zenoh-plugins.sh`, which `./test.sh` runs): `$ZENOH_PLUGINS_DIR`, else `~/.zenoh/lib`.
#[must_use]
pub fn zenoh_plugins_dir() -> PathBuf {
    let dir = std::env::var_os("ZENOH_PLUGINS_DIR").map_or_else(
        || {
            std::env::var_os("HOME").map_or_else(
                || panic!("HOME is not set"),
                |h| PathBuf::from(h).join(".zenoh/lib"),
            )
        },
        PathBuf::from,
    );
    for lib in [
        "libzenoh_plugin_storage_manager.so",
        "libzenoh_backend_fs.so",
    ] {
        assert!(
            dir.join(lib).is_file(),
            "{} not found: build zenohd's storage plugins with deploy/zenoh-plugins.sh (or set ZENOH_PLUGINS_DIR)",
            dir.join(lib).display()
        );
    }
    dir
}

/// zenohd as the cloud router of `deploy/zenoh/router-cloud.json5` (with its storage of the
/// twin's learned state), the plugins from [`zenoh_plugins_dir`], the storage's files under
/// `storage`, and `args` (endpoints, TLS and access control).
#[must_use]
pub fn cloud_router(name: &str, storage: &Path, args: &[String]) -> Proc {
    let mut a = vec![
        "-c".to_owned(),
        workspace_root()
            .join("deploy/zenoh/router-cloud.json5")
            .display()
            .to_string(),
        format!(
            "--cfg=plugins_loading/search_dirs:[{:?}]",
            zenoh_plugins_dir().display().to_string()
        ),
    ];
    a.extend(args.iter().cloned());
    Proc::start_program_env(name, &zenohd(), &a, &[("ZENOH_BACKEND_FS_ROOT", storage)])
}

/// Waits until something listens on `127.0.0.1:port` (a Zenoh client exits when its router
/// is not there yet, so tests start clients only once the router listens).
pub fn wait_listening(port: u16, timeout: Duration) {
    let start = Instant::now();
    while std::net::TcpStream::connect(("127.0.0.1", port)).is_err() {
        assert!(
            start.elapsed() < timeout,
            "nothing listens on 127.0.0.1:{port} after {timeout:?}"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// The workspace's root directory (for `deploy/` and `tests/python/` scripts).
#[must_use]
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map_or_else(|| panic!("tests/ has no parent"), Path::to_path_buf)
}

impl Proc {
    /// Starts binary `name` of the workspace with `args`, logging to a temporary file.
    #[must_use]
    pub fn start(name: &str, args: &[String]) -> Self {
        Self::start_program(name, &bin(name), args)
    }

    /// Starts the program at `path` with `args` (named `name` in logs).
    #[must_use]
    pub fn start_program(name: &str, path: &Path, args: &[String]) -> Self {
        Self::start_program_env(name, path, args, &[])
    }

    /// [`Proc::start_program`] with extra environment variables.
    #[must_use]
    pub fn start_program_env(
        name: &str,
        path: &Path,
        args: &[String],
        env: &[(&str, &Path)],
    ) -> Self {
        static STARTED: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
        let n = STARTED.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let log = std::env::temp_dir().join(format!(
            "twinmesh-test-{}-{}-{n}.log",
            name,
            std::process::id(),
        ));
        let file = std::fs::File::create(&log).unwrap_or_else(|e| panic!("{}: {e}", log.display()));
        let err = file.try_clone().unwrap_or_else(|e| panic!("{e}"));
        let child = Command::new(path)
            .args(args)
            // Zenoh's own line `Zenoh can be reached at: <locator>` stays in (zenohd's bound
            // ports are read from it).
            .env(
                "RUST_LOG",
                "info,zenoh=warn,zenoh::net::runtime::orchestrator=info,rustdds=error,ros2_client=error",
            )
            .envs(env.iter().map(|(k, v)| (*k, *v)))
            .stdout(Stdio::from(file))
            .stderr(Stdio::from(err))
            .spawn()
            .unwrap_or_else(|e| panic!("starting {name}: {e}"));
        Self {
            name: name.to_owned(),
            child,
            log,
        }
    }

    /// The port of the process's Zenoh listener on 127.0.0.1, from its log line `listening on
    /// tcp/127.0.0.1:<port>` (started with `--listen tcp/127.0.0.1:0`: the listener chose it,
    /// no other process can hold it); fails after `timeout` naming the process.
    #[must_use]
    pub fn listening_port(&mut self, timeout: Duration) -> u16 {
        self.logged_port("listening on tcp/127.0.0.1:", timeout)
    }

    /// The port after the first `marker` in the log (e.g. `web HMI at http://127.0.0.1:`),
    /// waiting up to `timeout` for it.
    #[must_use]
    pub fn logged_port(&mut self, marker: &str, timeout: Duration) -> u16 {
        let t0 = std::time::Instant::now();
        loop {
            let log = self.log();
            if let Some(port) = log.split(marker).nth(1).and_then(|rest| {
                let digits: String = rest.chars().take_while(char::is_ascii_digit).collect();
                digits.parse().ok()
            }) {
                return port;
            }
            assert!(
                self.is_running(),
                "{} exited before logging `{marker}`:\n{log}",
                self.name
            );
            assert!(
                t0.elapsed() < timeout,
                "{} logged no `{marker}` within {timeout:?}:\n{log}",
                self.name
            );
            std::thread::sleep(Duration::from_millis(20));
        }
    }

    /// The process's log so far.
    #[must_use]
    pub fn log(&self) -> String {
        std::fs::read_to_string(&self.log).unwrap_or_default()
    }

    /// Sends SIGTERM (a clean stop) and waits up to `timeout` for the process to exit;
    /// returns whether it exited successfully.
    pub fn terminate(&mut self, timeout: Duration) -> bool {
        let _ = Command::new("kill")
            .arg("-TERM")
            .arg(self.child.id().to_string())
            .status();
        let start = Instant::now();
        while start.elapsed() < timeout {
            if let Ok(Some(status)) = self.child.try_wait() {
                return status.success();
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        false
    }

    /// Kills the process with SIGKILL at once and reaps it.
    pub fn kill_now(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }

    /// True while the process runs.
    pub fn is_running(&mut self) -> bool {
        matches!(self.child.try_wait(), Ok(None))
    }

    /// Name of the binary.
    #[must_use]
    pub fn name(&self) -> &str {
        &self.name
    }
}

impl Drop for Proc {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
        if std::thread::panicking() {
            eprintln!("---- log of {} ----\n{}", self.name, self.log());
        }
        let _ = std::fs::remove_file(&self.log);
    }
}

/// Output of a finished command.
#[derive(Debug)]
pub struct Output {
    /// Exit success.
    pub success: bool,
    /// The exit code (`None`: killed by a signal).
    pub code: Option<i32>,
    /// Stdout.
    pub stdout: String,
    /// Stderr.
    pub stderr: String,
}

/// Runs binary `name` to completion (killed after `timeout`). Its output is read while it
/// runs (a child writing more than a pipe holds would otherwise block forever).
pub fn run(name: &str, args: &[String], timeout: Duration) -> anyhow::Result<Output> {
    use std::io::Read as _;
    let mut child = Command::new(bin(name))
        .args(args)
        .env("RUST_LOG", "warn")
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .with_context(|| format!("starting {name}"))?;
    let drain = |pipe: Option<Box<dyn std::io::Read + Send>>| {
        std::thread::spawn(move || {
            let mut buf = Vec::new();
            if let Some(mut p) = pipe {
                let _ = p.read_to_end(&mut buf);
            }
            String::from_utf8_lossy(&buf).into_owned()
        })
    };
    let stdout = drain(child.stdout.take().map(|p| Box::new(p) as _));
    let stderr = drain(child.stderr.take().map(|p| Box::new(p) as _));
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait()? {
            break Some(status);
        }
        if start.elapsed() > timeout {
            let _ = child.kill();
            let _ = child.wait();
            break None;
        }
        std::thread::sleep(Duration::from_millis(10));
    };
    let (stdout, stderr) = (
        stdout.join().unwrap_or_default(),
        stderr.join().unwrap_or_default(),
    );
    let Some(status) = status else {
        bail!(
            "{name} {args:?} did not finish within {timeout:?}\nstdout: {stdout}\nstderr: {stderr}"
        );
    };
    Ok(Output {
        success: status.success(),
        code: status.code(),
        stdout,
        stderr,
    })
}

/// A twin-core and edge agents on loopback.
#[derive(Debug)]
pub struct Mesh {
    /// Port twin-core listens on.
    pub port: u16,
    /// The processes.
    pub procs: Vec<Proc>,
}

impl Mesh {
    /// Starts twin-core listening on a free port.
    #[must_use]
    pub fn twin() -> Self {
        Self::twin_with(&[])
    }

    /// Starts twin-core listening on a free port, with extra flags.
    #[must_use]
    pub fn twin_with(extra: &[&str]) -> Self {
        let mut args = vec!["--listen".into(), endpoint(0)];
        args.extend(extra.iter().map(|s| (*s).to_owned()));
        let mut twin = Proc::start("twin-core", &args);
        let port = twin.listening_port(Duration::from_secs(30));
        Self {
            port,
            procs: vec![twin],
        }
    }

    /// Starts an edge agent for `robot` of `kind` connected to the twin, with extra flags.
    pub fn agent(&mut self, kind: &str, robot: &str, extra: &[&str]) {
        let mut args = vec![
            "--kind".into(),
            kind.into(),
            "--robot".into(),
            robot.into(),
            "--connect".into(),
            endpoint(self.port),
            "--listen".into(),
            endpoint(0),
        ];
        args.extend(extra.iter().map(|s| (*s).to_owned()));
        self.procs.push(Proc::start("edge-agent", &args));
    }

    /// A twin and one robot of each seed's kind: `wiring7-1`, `jackal-1`, `jetcobot-1`.
    #[must_use]
    pub fn demo() -> Self {
        let mut m = Self::twin();
        for kind in ["wiring7", "jackal", "jetcobot"] {
            m.agent(kind, &format!("{kind}-1"), &[]);
        }
        m
    }

    /// The twin's endpoint.
    #[must_use]
    pub fn endpoint(&self) -> String {
        endpoint(self.port)
    }

    /// Runs `twinctl` connected to the twin with `args` to completion (killed after 120 s).
    #[must_use]
    pub fn twinctl(&self, args: &[&str]) -> Output {
        self.tool("twinctl", args, Duration::from_secs(120))
    }

    /// `twinctl execute <robot> --goal-joints <goal>` (planner seed 5): its reply, which must
    /// be a completed motion after a passed rehearsal.
    #[must_use]
    pub fn execute(&self, robot: &str, goal: &str) -> protocol::messages::twin::ExecuteReply {
        let out = self.twinctl(&[
            "--json",
            "execute",
            robot,
            "--goal-joints",
            goal,
            "--seed",
            "5",
        ]);
        assert!(out.success, "{}{}", out.stdout, out.stderr);
        let r: protocol::messages::twin::ExecuteReply =
            protocol::decode(out.stdout.trim().as_bytes())
                .unwrap_or_else(|e| panic!("{e}: {}", out.stdout));
        assert!(r.completed && r.rehearsal.passed && !r.forced, "{r:?}");
        r
    }

    /// Runs binary `name` connected to the twin with `args` to completion (killed after
    /// `timeout`).
    #[must_use]
    pub fn tool(&self, name: &str, args: &[&str], timeout: Duration) -> Output {
        let mut a = self.connect_args();
        a.extend(args.iter().map(|s| (*s).to_owned()));
        run(name, &a, timeout).unwrap_or_else(|e| panic!("{name}: {e}"))
    }

    /// Starts `cloud-analytics registry` on the model directory `dir`, connected to the twin.
    #[must_use]
    pub fn registry(&self, dir: &Path) -> Proc {
        Proc::start(
            "cloud-analytics",
            &[
                "--connect".into(),
                self.endpoint(),
                "--listen".into(),
                endpoint(0),
                "registry".into(),
                "--dir".into(),
                dir.to_string_lossy().into_owned(),
            ],
        )
    }

    /// `--connect <twin endpoint>` for a tool.
    #[must_use]
    pub fn connect_args(&self) -> Vec<String> {
        vec!["--connect".into(), self.endpoint()]
    }
}

/// Opens the test's own Zenoh session, connected to `endpoint`, multicast off.
pub async fn session(endpoint: &str) -> zenoh::Session {
    let mut c = zenoh::Config::default();
    let set = |c: &mut zenoh::Config, k: &str, v: &str| {
        c.insert_json5(k, v).unwrap_or_else(|e| panic!("{k}: {e}"));
    };
    set(&mut c, "scouting/multicast/enabled", "false");
    set(&mut c, "connect/endpoints", &format!("[\"{endpoint}\"]"));
    set(
        &mut c,
        "listen/endpoints",
        &format!("[\"{}\"]", self::endpoint(0)),
    );
    zenoh::open(c)
        .await
        .unwrap_or_else(|e| panic!("zenoh open: {e}"))
}

/// The twin's mirrored state of `robot` (`twin/<robot>/state`), `None` without an answer
/// within 1 s.
pub async fn twin_state(
    s: &zenoh::Session,
    robot: &str,
) -> Option<protocol::messages::twin::TwinState> {
    meshlink::query::get_one(
        s,
        &protocol::keys::twin_state(robot),
        Duration::from_secs(1),
    )
    .await
    .ok()
}

/// The counters of twin-core instance `instance` (`twin/@core/<instance>/stats`), `None`
/// without an answer within 2 s.
pub async fn twin_stats(
    s: &zenoh::Session,
    instance: &str,
) -> Option<protocol::messages::twin::TwinStats> {
    meshlink::query::get_one(
        s,
        &protocol::keys::twin_stats(instance),
        Duration::from_secs(2),
    )
    .await
    .ok()
}

/// The counters of the tests' one twin-core (instance `twin-core`); fails the test without
/// an answer within 2 s.
pub async fn core_stats(s: &zenoh::Session) -> protocol::messages::twin::TwinStats {
    twin_stats(s, "twin-core")
        .await
        .unwrap_or_else(|| panic!("no answer from twin/@core/twin-core/stats within 2 s"))
}

/// Every mirrored robot's state (`twin/*/state`), by robot id (empty on a failed get).
pub async fn states(
    s: &zenoh::Session,
) -> std::collections::BTreeMap<String, protocol::messages::twin::TwinState> {
    meshlink::query::get::<protocol::messages::twin::TwinState>(
        s,
        protocol::keys::TWIN_STATE_ALL,
        Duration::from_secs(2),
    )
    .await
    .unwrap_or_default()
    .into_iter()
    .filter_map(|r| match r {
        meshlink::query::Reply::Doc { doc, .. } => Some((doc.robot.clone(), doc)),
        _ => None,
    })
    .collect()
}

/// Waits until every one of `robots` is mirrored, online and has a status; their states.
pub async fn wait_mirrored(
    s: &zenoh::Session,
    robots: &[&str],
    timeout: Duration,
) -> std::collections::BTreeMap<String, protocol::messages::twin::TwinState> {
    wait_for(timeout, "every robot mirrored and online", || async {
        let st = states(s).await;
        robots
            .iter()
            .all(|r| st.get(*r).is_some_and(|x| x.online && x.status.is_some()))
            .then_some(st)
    })
    .await
}

/// Runs the page's browser test `tests/web/hmi.mjs` with `args` (Node.js driving Chromium)
/// for at most `timeout`: its JSON report and whether it exited successfully.
///
/// # Panics
/// When Node.js does not start, the run outlasts `timeout`, or no report is printed.
pub async fn hmi_mjs(args: &[&str], timeout: Duration) -> (serde_json::Value, bool) {
    let script = workspace_root().join("tests/web/hmi.mjs");
    let node = tokio::process::Command::new("node")
        .arg(&script)
        .args(args)
        .kill_on_drop(true)
        .output();
    let out = tokio::time::timeout(timeout, node)
        .await
        .unwrap_or_else(|_| panic!("the browser test finishes within {timeout:?}"))
        .unwrap_or_else(|e| panic!("node (Node.js) runs tests/web/hmi.mjs: {e}"));
    let (stdout, stderr) = (
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    );
    let report: serde_json::Value = serde_json::from_str(stdout.trim())
        .unwrap_or_else(|e| panic!("hmi.mjs printed no report ({e}): {stdout}\n{stderr}"));
    (report, out.status.success())
}

/// Polls `f` every 10 ms until it returns `Some`, or fails after `timeout` with `what`.
pub async fn wait_for<T, F, Fut>(timeout: Duration, what: &str, mut f: F) -> T
where
    F: FnMut() -> Fut,
    Fut: std::future::Future<Output = Option<T>>,
{
    let start = Instant::now();
    loop {
        if let Some(v) = f().await {
            return v;
        }
        assert!(
            start.elapsed() < timeout,
            "timed out after {timeout:?} waiting for {what}"
        );
        tokio::time::sleep(Duration::from_millis(10)).await;
    }
}

/// The next sample of `sub`, or a failure naming `what` after `timeout` (a test never hangs
/// on a subscriber).
pub async fn next_sample(
    sub: &zenoh::pubsub::Subscriber<zenoh::handlers::FifoChannelHandler<zenoh::sample::Sample>>,
    timeout: Duration,
    what: &str,
) -> zenoh::sample::Sample {
    match tokio::time::timeout(timeout, sub.recv_async()).await {
        Ok(Ok(s)) => s,
        Ok(Err(e)) => panic!("the subscriber waiting for {what} closed: {e}"),
        Err(tokio::time::error::Elapsed { .. }) => {
            panic!("timed out after {timeout:?} waiting for {what}")
        }
    }
}

/// A fresh, empty scratch directory `twinmesh-<tag>-<pid>` in the temporary directory (what
/// an earlier run of the same process id left there is removed).
#[must_use]
pub fn scratch_dir(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("twinmesh-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
    dir
}

/// OPC UA application certificates in `dir`, one per `(name, application URI)`, made by
/// `deploy/opcua-certs.sh` (`<name>.der` and `<name>.pem`).
pub fn opcua_certs(dir: &Path, identities: &[(&str, &str)]) {
    let script = workspace_root().join("deploy/opcua-certs.sh");
    for (name, uri) in identities {
        run_ok(Command::new(&script).args([&dir.to_string_lossy(), *name, *uri]));
    }
}

/// A copy of the committed registry (`data/models`) in a fresh directory.
#[must_use]
pub fn registry_copy(tag: &str) -> PathBuf {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("../data/models");
    let dst = std::env::temp_dir().join(format!("twinmesh-{}-{tag}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dst);
    for name in ["drive-faults", "gripper-current"] {
        std::fs::create_dir_all(dst.join(name))
            .unwrap_or_else(|e| panic!("{}: {e}", dst.display()));
        std::fs::copy(
            src.join(name).join("v1.json"),
            dst.join(name).join("v1.json"),
        )
        .unwrap_or_else(|e| panic!("{name} v1 is committed in data/models: {e}"));
    }
    dst
}

/// One HTTP/1.1 request to `addr` (a plain socket: no client library needed): the status and
/// the whole response, headers and body. A server that drops the connection (a TLS port spoken
/// to in plain HTTP) is no answer: status 0 and the error.
///
/// # Panics
/// When nothing listens on `addr`.
#[must_use]
pub fn http_request(
    addr: &str,
    method: &str,
    path: &str,
    headers: &str,
    body: &str,
) -> (u16, String) {
    use std::io::{Read, Write};
    let mut c =
        std::net::TcpStream::connect(addr).unwrap_or_else(|e| panic!("connect to {addr}: {e}"));
    let mut reply = String::new();
    if let Err(e) = write!(
        c,
        "{method} {path} HTTP/1.1\r\nHost: {addr}\r\nConnection: close\r\nContent-Type: application/json\r\nContent-Length: {}\r\n{headers}\r\n{body}",
        body.len()
    )
    .and_then(|()| c.read_to_string(&mut reply).map(drop))
    {
        return (0, e.to_string());
    }
    let status = reply
        .split_whitespace()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(0);
    (status, reply)
}

impl Mesh {
    /// Starts twin-core under an open-file limit of `nofile` (soft and hard, as a service
    /// unit may set it; `ulimit -n` in `sh`), listening on a free port, with extra flags and
    /// environment variables.
    #[must_use]
    pub fn twin_limited(nofile: u64, extra: &[&str], env: &[(&str, &Path)]) -> Self {
        let mut args = vec![
            "-c".to_owned(),
            format!("ulimit -n {nofile} && exec \"$0\" \"$@\""),
            bin("twin-core").display().to_string(),
            "--listen".into(),
            endpoint(0),
        ];
        args.extend(extra.iter().map(|s| (*s).to_owned()));
        let mut twin = Proc::start_program_env("twin-core", Path::new("/bin/sh"), &args, env);
        let port = twin.listening_port(Duration::from_secs(30));
        Self {
            port,
            procs: vec![twin],
        }
    }
}
