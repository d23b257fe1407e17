//! `twinctl bench hostile`: what floods from a hostile local client cost the twin: its
//! resident memory and the operator's e-stop (through the twin's `twin/<robot>/estop`, as
//! `twinctl estop` sends it) before, during and after each flood.
//!
//! A real `twin-core` (HMI and Foxglove on, `--max-robots 500`) and a real `edge-agent`
//! (the target, an arm of `--kind`, 50 Hz) on loopback. For each flood, in turn:
//!
//! * `ghosts`: valid joints documents of 10,000 robot ids nobody announced;
//! * `announced-ghosts`: 2,000 liveliness tokens and a document for each (the mirror's bound
//!   is 500);
//! * `forged`: impossible readings of the real target (1e308 rad, the next `seq`) from
//!   another session;
//! * `garbage`: malformed payloads on the target's key;
//! * `idle-hmi`, `idle-foxglove`: 3,000 idle TCP connections held on the web HMI's and the
//!   Foxglove server's ports;
//! * `plan-queries`: `twin/<target>/plan` queries (a joint goal each), 32 in flight at a time:
//!   work the twin must do.
//!
//! The e-stop is measured as the operator sends it (engage, confirmed by the controller, then
//! release) on the bench's session, and once per phase from a fresh session (what a locked-out
//! twin would refuse). RSS is the twin's `VmRSS` (its peak during the flood).

use std::fmt::Write as _;
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

use anyhow::{bail, Context};
use meshlink::{machine, ZenohArgs};
use protocol::keys;
use protocol::messages::command::{CommandHeader, EStop};
use protocol::messages::control::{CommandOutcome, CommandReply};
use protocol::messages::motion::{PlanGoal, PlanOptionsDoc, PlanReply, PlanRequest};
use protocol::messages::telemetry::{Header, JointState, Stream};
use protocol::messages::twin::TwinStats;
use protocol::RobotKind;

use super::telemetry::{
    announce, spawn_agent, spawn_on_port0_logging, twin_stats, Child, LISTENING,
};

/// `twinctl bench hostile`
#[derive(Debug, clap::Args)]
pub struct HostileArgs {
    /// E-stops (engage and release) per phase.
    #[arg(long, default_value_t = 30)]
    samples: usize,
    /// How long each flood runs before its e-stops are measured, s.
    #[arg(long, default_value_t = 5)]
    warm_s: u64,
    /// The target robot's kind (an arm: the plan flood plans for it).
    #[arg(long, default_value = "jetcobot", value_parser = meshlink::args::choices(
        RobotKind::ALL.map(RobotKind::as_str),
        |s| s.parse::<RobotKind>().map_err(|e| e.to_string()),
    ))]
    kind: RobotKind,
    /// Markdown results file.
    #[arg(long, default_value = "bench-results/hostile.md")]
    out: PathBuf,
}

const TARGET: &str = "bench-target";

/// The floods, in the order they run.
const FLOODS: [Flood; 7] = [
    Flood::Ghosts,
    Flood::AnnouncedGhosts,
    Flood::Forged,
    Flood::Garbage,
    Flood::IdleHmi,
    Flood::IdleFoxglove,
    Flood::PlanQueries,
];

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Flood {
    Ghosts,
    AnnouncedGhosts,
    Forged,
    Garbage,
    IdleHmi,
    IdleFoxglove,
    PlanQueries,
}

impl Flood {
    fn name(self) -> &'static str {
        match self {
            Flood::Ghosts => "ghosts (10,000 unannounced ids)",
            Flood::AnnouncedGhosts => "announced-ghosts (2,000 tokens, bound 500)",
            Flood::Forged => "forged (1e308 rad on the target, next seq)",
            Flood::Garbage => "garbage (malformed on the target's key)",
            Flood::IdleHmi => "idle-hmi (3,000 idle TCP connections)",
            Flood::IdleFoxglove => "idle-foxglove (3,000 idle TCP connections)",
            Flood::PlanQueries => "plan-queries (32 in flight)",
        }
    }
}

/// The ports of the twin's listeners.
#[derive(Debug, Clone, Copy)]
struct Ports {
    zenoh: u16,
    hmi: u16,
    foxglove: u16,
}

/// One phase's figures.
#[derive(Debug, Default)]
struct Phase {
    rss_mib: f64,
    estop_ms: Vec<f64>,
    failed: usize,
    fresh_ok: usize,
    fresh_total: usize,
}

fn rss_mib(pid: u32) -> f64 {
    std::fs::read_to_string(format!("/proc/{pid}/status"))
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("VmRSS:"))
                .and_then(|l| l.split_whitespace().nth(1))
                .and_then(|kb| kb.parse::<f64>().ok())
        })
        .map_or(f64::NAN, |kb| kb / 1024.0)
}

fn quantile(v: &[f64], p: f64) -> f64 {
    let mut v = v.to_vec();
    v.sort_by(f64::total_cmp);
    if v.is_empty() {
        return f64::NAN;
    }
    v[((v.len() - 1) as f64 * p).round() as usize]
}

/// One e-stop through the twin: engaged and confirmed by the controller; ms, or why not.
async fn estop(session: &zenoh::Session, engage: bool) -> anyhow::Result<f64> {
    let doc = EStop {
        header: CommandHeader::now("bench"),
        engage,
        reason: "bench hostile".into(),
    };
    let t0 = Instant::now();
    let reply: CommandReply = meshlink::query::call(
        session,
        &keys::twin_estop(TARGET),
        &doc,
        Duration::from_secs(5),
    )
    .await?;
    if reply.outcome != CommandOutcome::Confirmed {
        bail!("e-stop not confirmed: {}", reply.message);
    }
    Ok(t0.elapsed().as_secs_f64() * 1e3)
}

/// `samples` e-stops (each released) and one from a fresh session, the twin's RSS at the end
/// (or its peak, with `peak`).
async fn measure(
    session: &zenoh::Session,
    endpoint: &str,
    pid: u32,
    samples: usize,
    peak: f64,
) -> Phase {
    let mut p = Phase::default();
    for _ in 0..samples {
        match estop(session, true).await {
            Ok(ms) => p.estop_ms.push(ms),
            Err(e) => {
                tracing::warn!("{e}");
                p.failed += 1;
            }
        }
        if let Err(e) = estop(session, false).await {
            tracing::warn!("release: {e}");
        }
    }
    p.fresh_total = 1;
    let fresh = async {
        let s = meshlink::open_session(&ZenohArgs::connect_to(endpoint)).await?;
        meshlink::query::wait_matched(&s, &keys::twin_estop(TARGET), Duration::from_secs(5))
            .await?;
        let ok = estop(&s, true).await.is_ok() && estop(&s, false).await.is_ok();
        let _ = s.close().await;
        anyhow::Ok(ok)
    };
    if matches!(
        tokio::time::timeout(Duration::from_secs(15), fresh).await,
        Ok(Ok(true))
    ) {
        p.fresh_ok = 1;
    }
    p.rss_mib = rss_mib(pid).max(peak);
    p
}

/// A joints document of `robot` (a `kind`) with every joint at `q`.
fn joints(kind: RobotKind, robot: &str, seq: u64, q: f64) -> Vec<u8> {
    let d = kind.description();
    protocol::encode(&JointState {
        header: Header {
            robot: robot.to_owned(),
            kind,
            seq,
            tick: seq,
            stamp_ns: protocol::time::now_ns(),
        },
        names: d.joint_names(),
        position: vec![q; d.joints.len()],
        velocity: vec![0.0; d.joints.len()],
        effort: vec![0.0; d.joints.len()],
    })
    .unwrap_or_default()
}

async fn put(s: &zenoh::Session, robot: &str, bytes: Vec<u8>) -> anyhow::Result<()> {
    s.put(keys::telemetry(robot, Stream::Joints), bytes)
        .encoding(zenoh::bytes::Encoding::APPLICATION_JSON)
        .await
        .map_err(|e| anyhow::anyhow!("put: {e}"))
}

/// Holds up to 3,000 idle TCP connections to `port` until `stop`; how many.
async fn idle_connections(port: u16, stop: &AtomicBool) -> u64 {
    let mut held = Vec::new();
    for _ in 0..3000 {
        if stop.load(Ordering::Relaxed) {
            break;
        }
        if let Ok(c) = tokio::net::TcpStream::connect(("127.0.0.1", port)).await {
            held.push(c);
        }
    }
    while !stop.load(Ordering::Relaxed) {
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
    held.len() as u64
}

/// Plan queries for the target, 32 in flight, until `stop`: (sent, answered).
async fn plan_queries(s: &zenoh::Session, kind: RobotKind, stop: &AtomicBool) -> (u64, u64) {
    let d = kind.description();
    let mut inflight = tokio::task::JoinSet::new();
    let (mut sent, mut answered) = (0u64, 0u64);
    while !stop.load(Ordering::Relaxed) {
        while inflight.len() < 32 {
            let s = s.clone();
            // Home with every joint moved a little, by a step that changes with each query,
            // within the limits.
            let step = 0.1 + (sent % 100) as f64 * 0.002;
            let goal: Vec<f64> = d.joints.iter().map(|j| j.clamp(j.home + step)).collect();
            let request = PlanRequest {
                goal: PlanGoal {
                    joints: Some(goal),
                    pose: None,
                },
                start: None,
                options: PlanOptionsDoc::default(),
            };
            inflight.spawn(async move {
                meshlink::query::call::<_, PlanReply>(
                    &s,
                    &keys::twin_plan(TARGET),
                    &request,
                    Duration::from_secs(10),
                )
                .await
                .is_ok()
            });
            sent += 1;
        }
        if let Some(Ok(true)) = inflight.join_next().await {
            answered += 1;
        }
    }
    inflight.abort_all();
    (sent, answered)
}

/// Telemetry for 2,000 announced ghosts, round after round, until `stop`; what it sent.
async fn announced_ghosts(
    s: &zenoh::Session,
    kind: RobotKind,
    stop: &AtomicBool,
) -> anyhow::Result<u64> {
    let mut tokens = Vec::new();
    for i in 0..2000 {
        let id = format!("ghost-token-{i}");
        tokens.push(announce(s, &id).await?);
    }
    let (mut seq, mut sent) = (0, 0);
    while !stop.load(Ordering::Relaxed) {
        for i in 0..2000 {
            let id = format!("ghost-token-{i}");
            put(s, &id, joints(kind, &id, seq, 0.0)).await?;
            sent += 1;
        }
        seq += 1;
    }
    drop(tokens);
    Ok(sent)
}

/// Runs `flood` from its own session until `stop`: what it sent, and a note on what became of
/// it where the twin counts nothing.
async fn flood(
    flood: Flood,
    kind: RobotKind,
    endpoint: String,
    ports: Ports,
    stop: Arc<AtomicBool>,
) -> anyhow::Result<(u64, Option<String>)> {
    let s = meshlink::open_session(&ZenohArgs::connect_to(&endpoint)).await?;
    let capped = || Some("connections capped and timed out by the listener".to_owned());
    let result = match flood {
        Flood::IdleHmi => (idle_connections(ports.hmi, &stop).await, capped()),
        Flood::IdleFoxglove => (idle_connections(ports.foxglove, &stop).await, capped()),
        Flood::PlanQueries => {
            let (sent, answered) = plan_queries(&s, kind, &stop).await;
            (sent, Some(format!("{answered} plans answered")))
        }
        Flood::AnnouncedGhosts => (announced_ghosts(&s, kind, &stop).await?, None),
        Flood::Ghosts | Flood::Forged | Flood::Garbage => {
            let mut i = 0u64;
            while !stop.load(Ordering::Relaxed) {
                match flood {
                    Flood::Ghosts => {
                        let id = format!("ghost-{}", i % 10_000);
                        put(&s, &id, joints(kind, &id, i / 10_000, 0.0)).await?;
                    }
                    Flood::Forged => {
                        put(&s, TARGET, joints(kind, TARGET, 1 << 40 | i, 1e308)).await?;
                    }
                    _ => {
                        let garbage = b"{\"schema\":\"twinmesh.joint_state\",".to_vec();
                        put(&s, TARGET, garbage).await?;
                    }
                }
                i += 1;
                if i.is_multiple_of(64) {
                    tokio::task::yield_now().await;
                }
            }
            (i, None)
        }
    };
    let _ = s.close().await;
    Ok(result)
}

struct Row {
    flood: Flood,
    before: Phase,
    during: Phase,
    after: Phase,
    sent: u64,
    rejected: Vec<(String, u64)>,
    note: Option<String>,
}

fn rejected_delta(a: &TwinStats, b: &TwinStats) -> Vec<(String, u64)> {
    b.rejected
        .iter()
        .map(|(k, v)| (k.clone(), v - a.rejected.get(k).copied().unwrap_or(0)))
        .filter(|(_, v)| *v > 0)
        .collect()
}

fn report(machine: &[String], rows: &[Row], samples: usize, warm_s: u64) -> anyhow::Result<String> {
    let mut md = super::results_head("twinctl bench hostile", machine);
    writeln!(
        md,
        "| flood | phase | twin RSS MiB | e-stop p50 ms | e-stop p99 ms | e-stop max ms | failed | fresh session e-stop |"
    )?;
    writeln!(md, "|---|---|---:|---:|---:|---:|---:|---|")?;
    for r in rows {
        for (phase, p) in [
            ("before", &r.before),
            ("during", &r.during),
            ("after", &r.after),
        ] {
            writeln!(
                md,
                "| {} | {phase} | {:.0} | {:.2} | {:.2} | {:.2} | {}/{samples} | {}/{} |",
                r.flood.name(),
                p.rss_mib,
                quantile(&p.estop_ms, 0.5),
                quantile(&p.estop_ms, 0.99),
                quantile(&p.estop_ms, 1.0),
                p.failed,
                p.fresh_ok,
                p.fresh_total
            )?;
        }
    }
    writeln!(
        md,
        "\n| flood | sent by the attacker | what the twin counted |"
    )?;
    writeln!(md, "|---|---:|---|")?;
    for r in rows {
        let counted: Vec<String> = r
            .rejected
            .iter()
            .map(|(k, v)| format!("{k} {v}"))
            .chain(r.note.iter().map(|n| format!("({n})")))
            .collect();
        writeln!(
            md,
            "| {} | {} | {} |",
            r.flood.name(),
            r.sent,
            counted.join(", ")
        )?;
    }
    writeln!(
        md,
        "\nThe e-stop is the operator's: a query on `twin/{TARGET}/estop` answered when the \
         controller's status confirms it, then released the same way; \"fresh session\": one \
         engage and release from a session opened during the phase (what a twin out of file \
         descriptors refuses). \"during\": measured after the flood ran {warm_s} s, while it goes on; \
         the RSS is the peak of the phase. \"after\": 3 s after the flood stopped. One \
         machine: the attacker, the twin and the agent share its cores, so the e-stop figures \
         under a flood include the attacker's CPU. The attacker's puts use Zenoh's default \
         congestion control (drop): what it sent beyond what the twin counted was dropped on \
         the way, in the attacker's own transmit queue or the twin's."
    )?;
    Ok(md)
}

/// One flood: the e-stops and RSS before, during and after it.
async fn run_flood(
    f: Flood,
    session: &zenoh::Session,
    endpoint: &str,
    ports: Ports,
    pid: u32,
    args: &HostileArgs,
) -> anyhow::Result<Row> {
    eprintln!("{}: before", f.name());
    let stats0 = twin_stats(session, false).await?;
    let before = measure(session, endpoint, pid, args.samples, 0.0).await;
    let stop = Arc::new(AtomicBool::new(false));
    let task = tokio::spawn(flood(
        f,
        args.kind,
        endpoint.to_owned(),
        ports,
        Arc::clone(&stop),
    ));
    // The peak RSS while the flood runs.
    let peak = Arc::new(parking_lot::Mutex::new(0.0f64));
    let watch = {
        let peak = Arc::clone(&peak);
        tokio::spawn(async move {
            loop {
                let r = rss_mib(pid);
                {
                    let mut p = peak.lock();
                    *p = p.max(r);
                }
                tokio::time::sleep(Duration::from_millis(200)).await;
            }
        })
    };
    tokio::time::sleep(Duration::from_secs(args.warm_s)).await;
    eprintln!("{}: during", f.name());
    let during_peak = *peak.lock();
    let mut during = measure(session, endpoint, pid, args.samples, during_peak).await;
    during.rss_mib = during.rss_mib.max(*peak.lock());
    stop.store(true, Ordering::Relaxed);
    watch.abort();
    let (sent, note) = match task.await {
        Ok(Ok(n)) => n,
        Ok(Err(e)) => bail!("the {} flood failed: {e}", f.name()),
        Err(e) => bail!("the {} flood panicked: {e}", f.name()),
    };
    tokio::time::sleep(Duration::from_secs(3)).await;
    eprintln!("{}: after", f.name());
    let after = measure(session, endpoint, pid, args.samples, 0.0).await;
    let stats1 = twin_stats(session, false).await?;
    Ok(Row {
        flood: f,
        before,
        during,
        after,
        sent,
        rejected: rejected_delta(&stats0, &stats1),
        note,
    })
}

pub async fn run(args: &HostileArgs) -> anyhow::Result<()> {
    if args.kind.description().is_mobile() {
        bail!(
            "--kind {}: the target must be an arm (the plan flood plans for it)",
            args.kind
        );
    }
    let exe = std::env::current_exe()?;
    let dir = exe.parent().context("twinctl has no directory")?;
    let machine = machine::describe();
    println!("machine:\n{}", machine.join("\n"));
    let (twin, ports) = spawn_on_port0_logging(
        &dir.join("twin-core"),
        &[
            "--instance".into(),
            "bench-twin".into(),
            "--listen".into(),
            "tcp/127.0.0.1:0".into(),
            "--http".into(),
            "127.0.0.1:0".into(),
            "--foxglove".into(),
            "127.0.0.1:0".into(),
            "--max-robots".into(),
            "500".into(),
        ],
        &[
            LISTENING,
            "web HMI at http://127.0.0.1:",
            "Foxglove WebSocket server on ws://127.0.0.1:",
        ],
        Duration::from_secs(30),
        "warn,meshlink=info,twin_core::hmi=info,twin_core::foxglove_live=info",
    )?;
    let ports = Ports {
        zenoh: ports[0],
        hmi: ports[1],
        foxglove: ports[2],
    };
    let endpoint = format!("tcp/127.0.0.1:{}", ports.zenoh);
    let pid = twin.id();
    let _target: Child = spawn_agent(dir, args.kind, TARGET, &endpoint)?;
    let session = meshlink::open_session(&ZenohArgs::connect_to(&endpoint)).await?;
    let deadline = Instant::now() + Duration::from_secs(30);
    while estop(&session, false).await.is_err() {
        if Instant::now() > deadline {
            bail!("the twin does not command {TARGET} within 30 s");
        }
        tokio::time::sleep(Duration::from_millis(200)).await;
    }
    let mut rows = Vec::new();
    for f in FLOODS {
        rows.push(run_flood(f, &session, &endpoint, ports, pid, args).await?);
    }
    let md = report(&machine, &rows, args.samples, args.warm_s)?;
    println!("{md}");
    super::write_results(&args.out, &md)?;
    drop(twin);
    Ok(())
}
