//! `twinctl bench shard`: the sharded twin under a large fleet.
//!
//! For each instance count `k` in `--instances` (side by side, same run): `k` fresh
//! `twin-core --shard` processes, and two `edge-agent` processes ("two edge hosts": each its
//! own Zenoh session, `--robot a` and `--robot b`) with `--fleet / 2` jackals each at
//! `--rate-hz`. Once every robot is mirrored (by exactly one instance) plus 2 s, every
//! instance's counters are reset, and after `--secs` each instance reports what it mirrored,
//! what it lost (seq gaps of its own robots) and what reached it of other members' robots
//! (each instance subscribes to its own robots only: zero outside a hand-over). Then the last instance is killed and the time until the first one mirrors the
//! whole fleet again is the take-over time.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::PathBuf;
use std::time::{Duration, Instant};

use anyhow::{bail, Context};
use meshlink::query::{get, Reply};
use meshlink::{machine, ZenohArgs};
use protocol::keys;
use protocol::messages::twin::TwinStats;

use super::telemetry::{spawn, spawn_on_port0, Child, LISTENING};

/// `twinctl bench shard`
#[derive(Debug, clap::Args)]
pub struct ShardArgs {
    /// Robots in the fleet, split over the two edge-agent processes.
    #[arg(long, default_value_t = 2000)]
    fleet: usize,
    /// Control and telemetry rate of every robot, Hz.
    #[arg(long, default_value_t = 50.0)]
    rate_hz: f64,
    /// Instance counts to compare.
    #[arg(long, value_delimiter = ',', default_value = "1,2")]
    instances: Vec<usize>,
    /// Measurement per instance count, s.
    #[arg(long, default_value_t = 10.0)]
    secs: f64,
    /// Markdown results file.
    #[arg(long, default_value = "bench-results/shard.md")]
    out: PathBuf,
}

/// Every instance's counters, by instance id.
async fn all_stats(
    session: &zenoh::Session,
    reset: bool,
) -> anyhow::Result<BTreeMap<String, TwinStats>> {
    // Resetting is a key of its own (an acting key on a secured mesh).
    let sel = if reset {
        keys::TWIN_STATS_RESET_ALL
    } else {
        keys::TWIN_STATS_ALL
    };
    let mut out = BTreeMap::new();
    for r in get::<TwinStats>(session, sel, Duration::from_secs(5)).await? {
        if let Reply::Doc { doc, .. } = r {
            out.insert(doc.instance.clone(), doc);
        }
    }
    Ok(out)
}

/// Waits until `members` all answer, see each other and mirror `fleet` robots between them;
/// returns how long it took.
async fn wait_mirrored(
    session: &zenoh::Session,
    members: usize,
    fleet: usize,
    timeout: Duration,
) -> anyhow::Result<Duration> {
    let start = Instant::now();
    loop {
        let stats = all_stats(session, false).await?;
        let robots: u64 = stats.values().map(|s| s.robots).sum();
        let agreed = stats.values().all(|s| {
            s.shard
                .as_ref()
                .is_some_and(|sh| sh.members.len() == members)
        });
        if stats.len() == members && agreed && robots == fleet as u64 {
            return Ok(start.elapsed());
        }
        if start.elapsed() > timeout {
            bail!(
                "after {timeout:?}: {} instances answering, {robots} of {fleet} robots mirrored",
                stats.len()
            );
        }
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
}

struct Row {
    instance: String,
    robots: u64,
    received: u64,
    lost: u64,
    dropped: u64,
    p50_ms: f64,
    p99_ms: f64,
}

async fn one_run(
    dir: &std::path::Path,
    args: &ShardArgs,
    k: usize,
) -> anyhow::Result<(Vec<Row>, f64, Option<Duration>)> {
    let shard = |i: usize| {
        vec![
            "--shard".to_owned(),
            "--instance".into(),
            format!("shard-{i}"),
        ]
    };
    let mut a = shard(1);
    a.extend(["--listen".into(), "tcp/127.0.0.1:0".into()]);
    let (twin, port) = spawn_on_port0(
        &dir.join("twin-core"),
        &a,
        &[LISTENING],
        Duration::from_secs(20),
    )?;
    let first = format!("tcp/127.0.0.1:{}", port[0]);
    let mut twins: Vec<Child> = vec![twin];
    for i in 2..=k {
        let mut a = shard(i);
        a.extend(["--connect".into(), first.clone()]);
        twins.push(spawn(&dir.join("twin-core"), &a)?);
    }
    let session = meshlink::open_session(&ZenohArgs::connect_to(&first)).await?;
    wait_mirrored(&session, k, 0, Duration::from_secs(20))
        .await
        .context("twin-core instances did not come up")?;
    let half = args.fleet / 2;
    let mut agents = Vec::new();
    for (prefix, n) in [("a", half), ("b", args.fleet - half)] {
        agents.push(spawn(
            &dir.join("edge-agent"),
            &[
                "--kind".into(),
                "jackal".into(),
                "--robot".into(),
                prefix.into(),
                "--count".into(),
                n.to_string(),
                "--rate-hz".into(),
                args.rate_hz.to_string(),
                "--connect".into(),
                first.clone(),
            ],
        )?);
    }
    wait_mirrored(&session, k, args.fleet, Duration::from_secs(90)).await?;
    tokio::time::sleep(Duration::from_secs(2)).await;
    all_stats(&session, true).await?;
    let start = Instant::now();
    tokio::time::sleep(Duration::from_secs_f64(args.secs)).await;
    let stats = all_stats(&session, false).await?;
    let elapsed = start.elapsed().as_secs_f64();
    let rows = stats
        .values()
        .map(|s| Row {
            instance: s.instance.clone(),
            robots: s.robots,
            received: s.received,
            lost: s.lost,
            dropped: s.shard.as_ref().map_or(0, |sh| sh.dropped_not_owned),
            p50_ms: s.latency.p50_ms,
            p99_ms: s.latency.p99_ms,
        })
        .collect();
    // Take-over: kill the last instance; the others mirror the whole fleet again.
    let takeover = if k > 1 {
        twins.pop();
        Some(wait_mirrored(&session, k - 1, args.fleet, Duration::from_secs(30)).await?)
    } else {
        None
    };
    let _ = session.close().await;
    drop(agents);
    drop(twins);
    Ok((rows, elapsed, takeover))
}

pub async fn run(args: &ShardArgs) -> anyhow::Result<()> {
    let exe = std::env::current_exe()?;
    let dir = exe.parent().context("twinctl has no directory")?;
    let machine = machine::describe();
    println!("machine:\n{}", machine.join("\n"));
    let mut table = String::new();
    writeln!(table, "| instances | instance | robots owned | mirrored msg/s | lost | lost % | others' samples received msg/s | latency p50 ms | p99 ms |")?;
    writeln!(table, "|---:|---|---:|---:|---:|---:|---:|---:|---:|")?;
    let mut totals = String::new();
    writeln!(
        totals,
        "| instances | fleet mirrored msg/s | lost % | take-over after killing one instance |"
    )?;
    writeln!(totals, "|---:|---:|---:|---|")?;
    for &k in &args.instances {
        eprintln!(
            "{k} instance(s), {} jackals at {} Hz on two agent processes, {} s ...",
            args.fleet, args.rate_hz, args.secs
        );
        let (rows, secs, takeover) = one_run(dir, args, k).await?;
        let (mut received, mut lost) = (0u64, 0u64);
        for r in &rows {
            received += r.received;
            lost += r.lost;
            let pct = 100.0 * r.lost as f64 / (r.received + r.lost).max(1) as f64;
            writeln!(
                table,
                "| {k} | {} | {} | {:.0} | {} | {pct:.2} | {:.0} | {:.2} | {:.2} |",
                r.instance,
                r.robots,
                r.received as f64 / secs,
                r.lost,
                r.dropped as f64 / secs,
                r.p50_ms,
                r.p99_ms
            )?;
        }
        writeln!(
            totals,
            "| {k} | {:.0} | {:.2} | {} |",
            received as f64 / secs,
            100.0 * lost as f64 / (received + lost).max(1) as f64,
            takeover.map_or("-".to_owned(), |t| format!(
                "{:.2} s until the rest mirror all {} robots",
                t.as_secs_f64(),
                args.fleet
            ))
        )?;
        eprintln!("{table}\n{totals}");
    }
    println!("{table}\n{totals}");
    let mut md = super::results_head("twinctl bench shard", &machine);
    writeln!(
        md,
        "{} jackals at {} Hz (joints and drive every tick, status at 10 Hz), on two edge-agent \
         processes (`--robot a`, `--robot b`, one Zenoh session each), mirrored by 1 or more \
         `twin-core --shard` instances, everything as Zenoh peers on this machine. Each row is \
         one instance over {} s after a counter reset; lost = seq gaps of the instance's own \
         robots; others' samples received = samples of other members' robots that reached the \
         instance (each instance subscribes to its own robots' keys only, `fleet/<robot>/telemetry/<stream>`, \
         so Zenoh forwards it only its share: zero outside a hand-over).\n",
        args.fleet, args.rate_hz, args.secs
    )?;
    writeln!(md, "{table}\n{totals}")?;
    super::write_results(&args.out, &md)
}
