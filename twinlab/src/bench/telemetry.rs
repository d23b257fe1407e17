//! `twinctl bench telemetry`.
//!
//! (a) Latency: the bench publishes the same encoded `JointState` bytes, stamped just before
//! encoding, on a robot's telemetry key (mirrored by a real `twin-core` process, which records
//! emission-to-mirror latency) and on a raw key (recorded by a plain Zenoh subscriber in a
//! separate process, `twinctl bench sink`), alternating which goes first. Both receivers
//! are separate processes on the same clock.
//!
//! (b) Throughput: fleets of 100 and 1000 robots publish 7-joint `JointState` documents at
//! increasing rates through declared publishers (congestion control `Drop`, as edge agents
//! do); after each run the twin's counters say how many it mirrored. "No loss" means the twin
//! mirrored every document the bench published.

use std::fmt::Write as _;
use std::path::PathBuf;
use std::time::{Duration, Instant};

use anyhow::{bail, Context};
use meshlink::publish::Qos as _;
use meshlink::query::get_one;
use meshlink::{Traffic, TypedPublisher, ZenohArgs};
use protocol::keys;
use protocol::messages::telemetry::{Header, JointState, Stream};
use protocol::messages::twin::{LatencySummary, TwinStats};
use protocol::RobotKind;
use zenoh::bytes::Encoding;

use meshlink::machine;
use protocol::keys::{BENCH_RAW as RAW_KEY, BENCH_SINK_STATS as STATS_KEY};

/// `twinctl bench telemetry`
#[derive(Debug, clap::Args)]
pub struct TelemetryArgs {
    /// Latency phase: samples per second on each path.
    #[arg(long, default_value_t = 500.0)]
    latency_rate_hz: f64,
    /// Latency phase: duration, s (after a 1 s warm-up).
    #[arg(long, default_value_t = 5.0)]
    latency_secs: f64,
    /// Throughput phase: duration of each run, s.
    #[arg(long, default_value_t = 3.0)]
    run_secs: f64,
    /// Throughput phase: per-robot rates (Hz) for the 100-robot fleet.
    #[arg(long, value_delimiter = ',', default_value = "50,200,500,1000,2000")]
    rates_100: Vec<f64>,
    /// Throughput phase: per-robot rates (Hz) for the 1000-robot fleet.
    #[arg(long, value_delimiter = ',', default_value = "50,100,200")]
    rates_1000: Vec<f64>,
    /// Real-agent phase: duration of each run, s.
    #[arg(long, default_value_t = 5.0)]
    agent_secs: f64,
    /// Real-agent phase: robots in the fleet process.
    #[arg(long, default_value_t = 1000)]
    fleet: usize,
    /// Markdown results file.
    #[arg(long, default_value = "bench-results/telemetry.md")]
    out: PathBuf,
}

pub(super) struct Child(std::process::Child);

impl Child {
    /// The process id.
    pub(super) fn id(&self) -> u32 {
        self.0.id()
    }
}

impl Drop for Child {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

/// Fails when the workspace binary `exe` was not built.
fn built(exe: &std::path::Path) -> anyhow::Result<()> {
    if !exe.exists() {
        bail!(
            "{} not found; build every binary first: cargo build --release --workspace",
            exe.display()
        );
    }
    Ok(())
}

/// The marker of the Zenoh listener's log line (`meshlink::open_session`).
pub(super) const LISTENING: &str = "listening on tcp/127.0.0.1:";

/// Spawns `exe` with its listeners on port 0 (the listeners choose their ports, so no other
/// process can take them between a probe and the bind) and reads the port after each of
/// `markers` from its log; fails after `timeout`, or when it exits first, naming the marker.
/// Its stderr is drained for as long as it runs.
pub(super) fn spawn_on_port0(
    exe: &std::path::Path,
    args: &[String],
    markers: &[&str],
    timeout: Duration,
) -> anyhow::Result<(Child, Vec<u16>)> {
    spawn_on_port0_logging(
        exe,
        args,
        markers,
        timeout,
        "warn,meshlink=info,edge_agent::bridge::plc=info",
    )
}

/// [`spawn_on_port0`] with its own `RUST_LOG` (the markers must be logged at its levels).
pub(super) fn spawn_on_port0_logging(
    exe: &std::path::Path,
    args: &[String],
    markers: &[&str],
    timeout: Duration,
    rust_log: &str,
) -> anyhow::Result<(Child, Vec<u16>)> {
    use std::io::BufRead as _;
    built(exe)?;
    let mut child = std::process::Command::new(exe)
        .args(args)
        .env("RUST_LOG", rust_log)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .with_context(|| format!("starting {}", exe.display()))?;
    let stderr = child.stderr.take().context("no stderr")?;
    let child = Child(child);
    let (tx, rx) = std::sync::mpsc::channel::<String>();
    std::thread::spawn(move || {
        for line in std::io::BufReader::new(stderr)
            .lines()
            .map_while(Result::ok)
        {
            // After the ports are read nobody listens: the rest is drained.
            let _ = tx.send(line);
        }
    });
    let name = exe.file_name().unwrap_or_default().to_string_lossy();
    let deadline = Instant::now() + timeout;
    let mut ports: Vec<Option<u16>> = vec![None; markers.len()];
    while ports.iter().any(Option::is_none) {
        let left = deadline.saturating_duration_since(Instant::now());
        let line = match rx.recv_timeout(left) {
            Ok(line) => line,
            Err(std::sync::mpsc::RecvTimeoutError::Timeout) => {
                bail!(
                    "{name} logged no `{}` within {timeout:?}",
                    missing(markers, &ports)
                )
            }
            Err(std::sync::mpsc::RecvTimeoutError::Disconnected) => {
                bail!(
                    "{name} exited before logging `{}`",
                    missing(markers, &ports)
                )
            }
        };
        for (m, port) in markers.iter().zip(ports.iter_mut()) {
            if port.is_none() {
                *port = line.split(m).nth(1).and_then(|rest| {
                    let digits: String = rest.chars().take_while(char::is_ascii_digit).collect();
                    digits.parse().ok()
                });
            }
        }
    }
    Ok((child, ports.into_iter().flatten().collect()))
}

fn missing<'a>(markers: &[&'a str], ports: &[Option<u16>]) -> &'a str {
    markers
        .iter()
        .zip(ports)
        .find(|(_, p)| p.is_none())
        .map_or("", |(m, _)| m)
}

/// An `edge-agent` process (next to the running twinctl in `dir`) of one robot `robot` of
/// `kind`, connected to `endpoint`.
pub(super) fn spawn_agent(
    dir: &std::path::Path,
    kind: RobotKind,
    robot: &str,
    endpoint: &str,
) -> anyhow::Result<Child> {
    spawn(
        &dir.join("edge-agent"),
        &[
            "--kind".into(),
            kind.as_str().into(),
            "--robot".into(),
            robot.into(),
            "--connect".into(),
            endpoint.into(),
        ],
    )
}

pub(super) fn spawn(exe: &std::path::Path, args: &[String]) -> anyhow::Result<Child> {
    built(exe)?;
    let child = std::process::Command::new(exe)
        .args(args)
        .env("RUST_LOG", "warn")
        .stdout(std::process::Stdio::null())
        .spawn()
        .with_context(|| format!("starting {}", exe.display()))?;
    Ok(Child(child))
}

/// A twin-core process (instance `bench-twin`) and the endpoint its listener got.
fn spawn_twin(dir: &std::path::Path) -> anyhow::Result<(Child, String)> {
    let (child, ports) = spawn_on_port0(
        &dir.join("twin-core"),
        &[
            "--instance".into(),
            "bench-twin".into(),
            "--listen".into(),
            "tcp/127.0.0.1:0".into(),
        ],
        &[LISTENING],
        Duration::from_secs(20),
    )?;
    Ok((child, format!("tcp/127.0.0.1:{}", ports[0])))
}

/// A twin-core process of its own, and a session connected to it.
pub(super) struct FreshTwin {
    pub(super) session: zenoh::Session,
    pub(super) endpoint: String,
    _child: Child,
}

impl FreshTwin {
    pub(super) async fn start(dir: &std::path::Path) -> anyhow::Result<Self> {
        let (child, endpoint) = spawn_twin(dir)?;
        let session = meshlink::open_session(&ZenohArgs::connect_to(&endpoint)).await?;
        let deadline = Instant::now() + Duration::from_secs(20);
        while twin_stats(&session, false).await.is_err() {
            if Instant::now() > deadline {
                bail!("twin-core did not come up on {endpoint}");
            }
            tokio::time::sleep(Duration::from_millis(100)).await;
        }
        Ok(Self {
            session,
            endpoint,
            _child: child,
        })
    }

    pub(super) async fn close(self) {
        let _ = self.session.close().await;
    }
}

fn joint_doc(robot: &str, seq: u64) -> JointState {
    let d = RobotKind::Wiring7.description();
    let t = seq as f64 * 1e-3;
    JointState {
        header: Header {
            robot: robot.to_owned(),
            kind: RobotKind::Wiring7,
            seq,
            tick: seq,
            stamp_ns: protocol::time::now_ns(),
        },
        names: d.joint_names(),
        position: (0..7)
            .map(|i| (t + f64::from(i)).sin() * 0.5 + 1.0)
            .collect(),
        velocity: (0..7).map(|i| (t + f64::from(i)).cos() * 0.1).collect(),
        effort: (0..7).map(|i| f64::from(i) * 0.25).collect(),
    }
}

pub(super) async fn twin_stats(session: &zenoh::Session, reset: bool) -> anyhow::Result<TwinStats> {
    // Resetting is a key of its own (an acting key on a secured mesh).
    let sel = if reset {
        keys::twin_stats_reset("bench-twin")
    } else {
        keys::twin_stats("bench-twin")
    };
    Ok(get_one::<TwinStats>(session, &sel, Duration::from_secs(5)).await?)
}

async fn sink_stats(session: &zenoh::Session, reset: bool) -> anyhow::Result<LatencySummary> {
    let sel = format!("{STATS_KEY}?reset={reset}");
    Ok(get_one::<LatencySummary>(session, &sel, Duration::from_secs(5)).await?)
}

/// The liveliness token of an emulated robot (`fleet/<robot>/alive`).
pub(super) async fn announce(
    session: &zenoh::Session,
    robot: &str,
) -> anyhow::Result<zenoh::liveliness::LivelinessToken> {
    session
        .liveliness()
        .declare_token(keys::alive(robot))
        .await
        .map_err(|e| anyhow::anyhow!("declare liveliness token of {robot}: {e}"))
}

struct Run {
    robots: usize,
    rate_hz: f64,
    target: f64,
    published: u64,
    achieved: f64,
    received: u64,
    lost: u64,
}

async fn throughput_run(
    session: &zenoh::Session,
    robots: usize,
    rate_hz: f64,
    secs: f64,
    tag: &str,
) -> anyhow::Result<Run> {
    let mut pubs = Vec::with_capacity(robots);
    let ids: Vec<String> = (0..robots).map(|i| format!("bench-{tag}-{i}")).collect();
    // The twin mirrors only announced robots: each emulated one has its token, as an agent's.
    let mut tokens = Vec::with_capacity(robots);
    for id in &ids {
        tokens.push(announce(session, id).await?);
    }
    for id in &ids {
        pubs.push(
            TypedPublisher::<JointState>::declare(
                session,
                keys::telemetry(id, Stream::Joints),
                Traffic::Telemetry,
            )
            .await?,
        );
    }
    tokio::time::sleep(Duration::from_millis(300)).await; // declarations reach the twin
    let period = Duration::from_secs_f64(1.0 / rate_hz);
    // Warm-up: one second at the target rate, so the twin has seen every key once (and
    // declared it), then a pause to drain; only then are the counters reset and measured.
    let warmup = rate_hz.round() as u64;
    let ticks = (secs * rate_hz).round() as u64;
    let mut interval = tokio::time::interval(period);
    interval.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Burst);
    for seq in 0..warmup {
        interval.tick().await;
        for (id, p) in ids.iter().zip(&pubs) {
            p.put(&joint_doc(id, seq)).await?;
        }
    }
    tokio::time::sleep(Duration::from_secs(1)).await;
    twin_stats(session, true).await?;
    interval.reset();
    let start = Instant::now();
    let mut published = 0u64;
    for seq in warmup..warmup + ticks {
        interval.tick().await;
        for (id, p) in ids.iter().zip(&pubs) {
            p.put(&joint_doc(id, seq)).await?;
            published += 1;
        }
    }
    let elapsed = start.elapsed().as_secs_f64();
    // Let the twin drain what is in flight.
    let mut stats = twin_stats(session, false).await?;
    for _ in 0..20 {
        if stats.received >= published {
            break;
        }
        tokio::time::sleep(Duration::from_millis(100)).await;
        stats = twin_stats(session, false).await?;
    }
    Ok(Run {
        robots,
        rate_hz,
        target: robots as f64 * rate_hz,
        published,
        achieved: published as f64 / elapsed,
        received: stats.received,
        lost: published.saturating_sub(stats.received),
    })
}

/// Runs a real edge-agent process for `secs` and returns (documents published, documents
/// mirrored, seconds measured), from the twin's counters.
async fn agent_run(
    session: &zenoh::Session,
    exe: &std::path::Path,
    twin_endpoint: &str,
    kind: &str,
    robots: usize,
    rate_hz: f64,
    secs: f64,
) -> anyhow::Result<(u64, u64, f64)> {
    use protocol::messages::twin::TwinState;
    let prefix = format!("agent-{kind}-{robots}");
    let args = vec![
        "--kind".to_owned(),
        kind.to_owned(),
        "--robot".to_owned(),
        prefix.clone(),
        "--count".to_owned(),
        robots.to_string(),
        "--rate-hz".to_owned(),
        rate_hz.to_string(),
        "--connect".to_owned(),
        twin_endpoint.to_owned(),
    ];
    let agent = spawn(exe, &args)?;
    // Wait until every robot is mirrored, then measure over `secs`.
    let sel = format!("{}?kind={kind}", keys::TWIN_STATE_ALL);
    let deadline = Instant::now() + Duration::from_secs(60);
    loop {
        let n = meshlink::query::get::<TwinState>(session, &sel, Duration::from_secs(5))
            .await?
            .iter()
            .filter(|r| matches!(r, meshlink::query::Reply::Doc { doc, .. } if doc.robot.starts_with(&prefix)))
            .count();
        if n >= robots {
            break;
        }
        if Instant::now() > deadline {
            bail!("only {n} of {robots} agent robots were mirrored after 60 s");
        }
        tokio::time::sleep(Duration::from_millis(200)).await;
    }
    // Let the start-up burst (declarations, first samples) settle before measuring.
    tokio::time::sleep(Duration::from_secs(2)).await;
    twin_stats(session, true).await?;
    let start = Instant::now();
    tokio::time::sleep(Duration::from_secs_f64(secs)).await;
    let stats = twin_stats(session, false).await?;
    let elapsed = start.elapsed().as_secs_f64();
    drop(agent);
    // After the reset the twin counts what it mirrored (received) and what it missed (seq
    // gaps, lost); what was published is their sum (a tail lost after the last sample the
    // twin saw is not observable; it is at most one document per stream).
    Ok((stats.received + stats.lost, stats.received, elapsed))
}

pub async fn run(args: &TelemetryArgs) -> anyhow::Result<()> {
    let exe = std::env::current_exe()?;
    let dir = exe.parent().context("twinctl has no directory")?;
    let machine = machine::describe();
    println!("machine:\n{}", machine.join("\n"));
    let lat = latency_phase(&exe, dir, args).await?;
    let thr = throughput_phase(dir, args).await?;
    let agents = agents_phase(dir, args).await?;
    write_results(args, &machine, &lat, &thr, &agents)
}

/// (a): latency of the mirror path next to the raw path; returns the markdown table.
async fn latency_phase(
    exe: &std::path::Path,
    dir: &std::path::Path,
    args: &TelemetryArgs,
) -> anyhow::Result<String> {
    let (_twin, twin_ep) = spawn_twin(dir)?;
    let (_sink, sink_port) = spawn_on_port0(
        exe,
        &[
            "--listen".into(),
            "tcp/127.0.0.1:0".into(),
            "bench".into(),
            "sink".into(),
        ],
        &[LISTENING],
        Duration::from_secs(20),
    )?;
    let sink_ep = format!("tcp/127.0.0.1:{}", sink_port[0]);
    let session = meshlink::open_session(&ZenohArgs {
        connect: vec![twin_ep, sink_ep],
        ..ZenohArgs::default()
    })
    .await?;
    // Wait for both receivers.
    let deadline = Instant::now() + Duration::from_secs(20);
    while twin_stats(&session, false).await.is_err() || sink_stats(&session, false).await.is_err() {
        if Instant::now() > deadline {
            bail!("twin-core or the raw sink did not come up");
        }
        tokio::time::sleep(Duration::from_millis(100)).await;
    }
    // (a) Latency.
    eprintln!(
        "latency: {} samples/s on each path for {} s ...",
        args.latency_rate_hz, args.latency_secs
    );
    let _token = announce(&session, "bench-latency").await?;
    let mirror_pub = session
        .declare_publisher(keys::telemetry("bench-latency", Stream::Joints))
        .encoding(Encoding::APPLICATION_JSON)
        .priority(Traffic::Telemetry.priority())
        .congestion_control(Traffic::Telemetry.congestion_control())
        .await
        .map_err(|e| anyhow::anyhow!("{e}"))?;
    let raw_pub = session
        .declare_publisher(RAW_KEY)
        .encoding(Encoding::APPLICATION_JSON)
        .priority(Traffic::Telemetry.priority())
        .congestion_control(Traffic::Telemetry.congestion_control())
        .await
        .map_err(|e| anyhow::anyhow!("{e}"))?;
    let mut interval = tokio::time::interval(Duration::from_secs_f64(1.0 / args.latency_rate_hz));
    let warmup = (args.latency_rate_hz).round() as u64;
    let total = warmup + (args.latency_rate_hz * args.latency_secs).round() as u64;
    for seq in 0..total {
        if seq == warmup {
            tokio::time::sleep(Duration::from_millis(200)).await;
            twin_stats(&session, true).await?;
            sink_stats(&session, true).await?;
        }
        interval.tick().await;
        let doc = joint_doc("bench-latency", seq);
        let stamp = doc.header.stamp_ns;
        let bytes = protocol::encode(&doc)?;
        let raw = async {
            raw_pub
                .put(bytes.clone())
                .attachment(stamp.to_le_bytes().to_vec())
                .await
                .map_err(|e| anyhow::anyhow!("{e}"))
        };
        let mirror = async {
            mirror_pub
                .put(bytes.clone())
                .await
                .map_err(|e| anyhow::anyhow!("{e}"))
        };
        if seq % 2 == 0 {
            mirror.await?;
            raw.await?;
        } else {
            raw.await?;
            mirror.await?;
        }
    }
    tokio::time::sleep(Duration::from_millis(300)).await;
    let twin = twin_stats(&session, true).await?;
    let raw = sink_stats(&session, true).await?;
    drop((mirror_pub, raw_pub));
    let _ = session.close().await;
    let lat = latency_table(&twin, &raw)?;
    Ok(lat)
}

/// (b): the highest no-loss rate for fleets of 100 and 1000 robots; returns the markdown.
async fn throughput_phase(dir: &std::path::Path, args: &TelemetryArgs) -> anyhow::Result<String> {
    // (b) Throughput.
    let mut runs = Vec::new();
    for (robots, rates) in [(100usize, &args.rates_100), (1000usize, &args.rates_1000)] {
        for (i, &rate) in rates.iter().enumerate() {
            eprintln!(
                "throughput: {robots} robots x {rate} Hz for {} s ...",
                args.run_secs
            );
            let twin = FreshTwin::start(dir).await?;
            let r = throughput_run(
                &twin.session,
                robots,
                rate,
                args.run_secs,
                &format!("{robots}x{i}"),
            )
            .await?;
            twin.close().await;
            eprintln!(
                "  published {} ({:.0}/s), mirrored {}, lost {}",
                r.published, r.achieved, r.received, r.lost
            );
            runs.push(r);
        }
    }
    let mut thr = String::new();
    writeln!(thr, "| robots | rate Hz | target msg/s | published msg/s | published | mirrored | lost | no loss |")?;
    writeln!(thr, "|---:|---:|---:|---:|---:|---:|---:|:---:|")?;
    for r in &runs {
        writeln!(
            thr,
            "| {} | {} | {:.0} | {:.0} | {} | {} | {} | {} |",
            r.robots,
            r.rate_hz,
            r.target,
            r.achieved,
            r.published,
            r.received,
            r.lost,
            if r.lost == 0 { "yes" } else { "no" }
        )?;
    }
    let best = |n: usize| {
        runs.iter()
            .filter(|r| r.robots == n && r.lost == 0)
            .map(|r| r.achieved)
            .fold(0.0, f64::max)
    };
    writeln!(
        thr,
        "\nHighest rate mirrored with no loss: {:.0} msg/s (100 robots), {:.0} msg/s (1000 robots).",
        best(100),
        best(1000)
    )?;
    println!("(b) throughput, one twin-core\n{thr}");

    Ok(thr)
}

/// (c): real edge-agent processes; returns the markdown table.
async fn agents_phase(dir: &std::path::Path, args: &TelemetryArgs) -> anyhow::Result<String> {
    // (c) Real edge-agent processes: one robot at 1 kHz, and a fleet at 50 Hz.
    let mut agents = String::new();
    writeln!(agents, "| edge-agent | robots | rate Hz | documents published | mirrored | lost | mirrored msg/s |")?;
    writeln!(agents, "|---|---:|---:|---:|---:|---:|---:|")?;
    for (kind, robots, rate) in [("jetcobot", 1usize, 1000.0), ("jackal", args.fleet, 50.0)] {
        eprintln!(
            "agents: {robots} {kind} at {rate} Hz for {} s ...",
            args.agent_secs
        );
        let twin = FreshTwin::start(dir).await?;
        let a = agent_run(
            &twin.session,
            &dir.join("edge-agent"),
            &twin.endpoint,
            kind,
            robots,
            rate,
            args.agent_secs,
        )
        .await?;
        twin.close().await;
        eprintln!(
            "  published {}, mirrored {}, lost {}",
            a.0,
            a.1,
            a.0.saturating_sub(a.1)
        );
        writeln!(
            agents,
            "| `--kind {kind} --count {robots} --rate-hz {rate}` | {robots} | {rate} | {} | {} | {} | {:.0} |",
            a.0,
            a.1,
            a.0.saturating_sub(a.1),
            a.1 as f64 / a.2
        )?;
    }
    println!("(c) real edge-agent processes\n{agents}");

    Ok(agents)
}

fn latency_table(twin: &TwinStats, raw: &LatencySummary) -> anyhow::Result<String> {
    let (raw_p50, raw_p99) = (raw.p50_ms, raw.p99_ms);
    let mut lat = String::new();
    writeln!(lat, "| path | samples | p50 ms | p99 ms | max ms |")?;
    writeln!(lat, "|---|---:|---:|---:|---:|")?;
    writeln!(
        lat,
        "| raw Zenoh pub/sub (`bench sink` process) | {} | {raw_p50:.3} | {raw_p99:.3} | {:.3} |",
        raw.count, raw.max_ms
    )?;
    writeln!(
        lat,
        "| edge publish -> twin-core mirror | {} | {:.3} | {:.3} | {:.3} |",
        twin.latency.count, twin.latency.p50_ms, twin.latency.p99_ms, twin.latency.max_ms
    )?;
    writeln!(
        lat,
        "| ratio mirror / raw | | {:.2} | {:.2} | |",
        twin.latency.p50_ms / raw_p50,
        twin.latency.p99_ms / raw_p99
    )?;
    println!(
        "\n(a) latency, same payload ({} bytes), same run\n{lat}",
        protocol::encode(&joint_doc("bench-latency", 0))?.len()
    );

    Ok(lat)
}

fn write_results(
    args: &TelemetryArgs,
    machine: &[String],
    lat: &str,
    thr: &str,
    agents: &str,
) -> anyhow::Result<()> {
    let mut md = super::results_head("twinctl bench telemetry", machine);
    writeln!(
        md,
        "## (a) Latency: edge publish to twin mirror next to raw Zenoh\n"
    )?;
    writeln!(md, "{lat}")?;
    writeln!(
        md,
        "## (b) Throughput: telemetry mirrored by one twin-core\n"
    )?;
    writeln!(
        md,
        "Each run starts a fresh twin-core, publishes one second of warm-up at the target rate \
         (so the twin has seen and declared every key), pauses, resets the twin's counters, then \
         measures. The bench publisher and the twin share the machine's cores.\n"
    )?;
    writeln!(md, "{thr}")?;
    writeln!(
        md,
        "## (c) Real edge-agent processes mirrored by the same twin-core\n"
    )?;
    writeln!(
        md,
        "Every stream counts (joints and gripper or drive on every tick, status at 10 Hz and on change). \
         Each run starts a fresh twin-core, waits until every robot is mirrored plus 2 s, resets the \
         twin's counters and measures; published = mirrored + the gaps in the agents' per-stream \
         `seq` counters. The agent process and the twin share the machine's cores.\n"
    )?;
    writeln!(md, "{agents}")?;
    super::write_results(&args.out, &md)?;
    Ok(())
}
