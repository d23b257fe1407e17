//! `twinctl bench ros2`: the ROS 2 gateway next to raw Zenoh, in one run.
//!
//! One `twin-core --ros2` mirrors a fleet of emulated arms (`edge-agent --count N`, one
//! process); a probe (`twinlab/bench/ros2_probe.py`, from the ROS 2 virtual environment)
//! subscribes in one process with rclpy (Fast DDS) to every robot's `/<ns>/joint_states` from
//! the gateway and with eclipse-zenoh to the same robots' `fleet/*/telemetry/joints`. Every
//! message's latency is its receipt minus the telemetry's emission stamp (the gateway stamps
//! `joint_states` with it): edge -> Zenoh subscriber is the raw baseline, edge -> twin mirror
//! the twin's own figure (its stats), edge -> mirror -> gateway -> DDS -> rclpy the ROS 2 path.
//! The gateway's throughput is its published count over the run (twin stats).
//!
//! DDS discovery multicasts: the bench runs itself again inside a network namespace of its
//! own (`unshare --net`, loopback only) unless it is already in one.

use std::fmt::Write as _;
use std::path::PathBuf;
use std::time::{Duration, Instant};

use anyhow::{bail, Context};
use protocol::messages::twin::TwinStats;

use super::telemetry::{spawn_on_port0, twin_stats, LISTENING};

/// `twinctl bench ros2`
#[derive(Debug, clap::Args)]
pub struct Ros2Args {
    /// Robots in the fleet (`JetCobot` arms, one edge-agent process).
    #[arg(long, default_value_t = 100)]
    robots: usize,
    /// Telemetry rate of each robot, Hz.
    #[arg(long, default_value_t = 50.0)]
    rate_hz: f64,
    /// Measured seconds (after 3 s of warm-up).
    #[arg(long, default_value_t = 20.0)]
    seconds: f64,
    /// The ROS 2 virtual environment (`./test.sh` makes it).
    #[arg(long, env = "TWINMESH_ROS2_VENV", default_value = ".venv-ros2")]
    venv: PathBuf,
    /// Markdown results file.
    #[arg(long, default_value = "bench-results/ros2.md")]
    out: PathBuf,
}

/// Set in the bench's own run inside its network namespace.
const INSIDE: &str = "TWINMESH_BENCH_NETNS";

/// Runs the bench again under `unshare --net`, unless already inside.
fn in_own_netns() -> anyhow::Result<bool> {
    if std::env::var_os(INSIDE).is_some() {
        let out = std::process::Command::new("ip")
            .args(["link", "set", "lo", "up", "multicast", "on"])
            .output()
            .context("ip (iproute2)")?;
        if !out.status.success() {
            bail!(
                "ip link set lo up: {}",
                String::from_utf8_lossy(&out.stderr)
            );
        }
        return Ok(true);
    }
    let status = std::process::Command::new("unshare")
        .arg("--net")
        .arg("--")
        .arg(std::env::current_exe()?)
        .args(std::env::args().skip(1))
        .env(INSIDE, "1")
        .status()
        .context("unshare --net (util-linux; needs root)")?;
    if !status.success() {
        bail!("the bench failed in its network namespace ({status})");
    }
    Ok(false)
}

#[derive(Debug, serde::Deserialize)]
struct Side {
    count: u64,
    #[serde(default)]
    p50_ms: f64,
    #[serde(default)]
    p99_ms: f64,
    #[serde(default)]
    max_ms: f64,
    rate_per_s: f64,
}

#[derive(Debug, serde::Deserialize)]
struct Probe {
    seconds: f64,
    ros2: Side,
    zenoh: Side,
}

fn gateway(s: &TwinStats) -> (u64, u64, u64) {
    let g = s.ros2.iter().find(|r| r.name == "ros2");
    let intake = s
        .intake
        .iter()
        .find(|c| c.name == "ros2")
        .map_or(0, |c| c.dropped);
    g.map_or((0, 0, intake), |g| {
        (g.published, g.publish_failed, g.dropped + intake)
    })
}

/// twin-core with the gateway and the fleet, mirrored and online; the endpoint and a session.
async fn start_mesh(
    args: &Ros2Args,
    dir: &std::path::Path,
) -> anyhow::Result<(Vec<super::telemetry::Child>, String, zenoh::Session)> {
    let (twin, ports) = spawn_on_port0(
        &dir.join("twin-core"),
        &[
            "--instance",
            "bench-twin",
            "--listen",
            "tcp/127.0.0.1:0",
            "--ros2",
            "--ros2-networks",
            "127.0.0.1",
        ]
        .map(String::from),
        &[LISTENING],
        Duration::from_secs(20),
    )?;
    let endpoint = format!("tcp/127.0.0.1:{}", ports[0]);
    let session = meshlink::open_session(&meshlink::ZenohArgs::connect_to(&endpoint)).await?;
    let (agents, _) = spawn_on_port0(
        &dir.join("edge-agent"),
        &[
            "--kind".to_owned(),
            "jetcobot".into(),
            "--robot".into(),
            "bench-arm".into(),
            "--count".into(),
            args.robots.to_string(),
            "--rate-hz".into(),
            args.rate_hz.to_string(),
            "--connect".into(),
            endpoint.clone(),
            "--listen".into(),
            "tcp/127.0.0.1:0".into(),
        ],
        &[LISTENING],
        Duration::from_secs(30),
    )?;
    let deadline = Instant::now() + Duration::from_secs(60);
    loop {
        let s = twin_stats(&session, false).await;
        if s.as_ref().is_ok_and(|s| s.online as usize >= args.robots) {
            break;
        }
        if Instant::now() > deadline {
            bail!("the twin does not see {} robots online: {s:?}", args.robots);
        }
        tokio::time::sleep(Duration::from_millis(200)).await;
    }
    Ok((vec![twin, agents], endpoint, session))
}

/// The results file.
fn report(
    args: &Ros2Args,
    machine: &[String],
    p: &Probe,
    (before, after): (&TwinStats, &TwinStats),
    elapsed: f64,
) -> String {
    let (pub0, _, _) = gateway(before);
    let (pub1, failed, dropped) = gateway(after);
    let offered = args.robots as f64 * args.rate_hz;
    let published_rate = (pub1.saturating_sub(pub0)) as f64 / elapsed;
    let mirror = &after.latency;

    let mut md = super::results_head("ROS 2 gateway next to raw Zenoh", machine);
    let _ = writeln!(
        md,
        "{} JetCobot arms at {} Hz (one `edge-agent --count`), one `twin-core --ros2`, one probe process (rclpy on Fast DDS and eclipse-zenoh, `twinlab/bench/ros2_probe.py`), all on this machine's 2 cores, in a network namespace of the bench's own. {:.1} s measured after 3 s of warm-up. Latency: receipt minus the telemetry's emission stamp, one clock.\n",
        args.robots, args.rate_hz, p.seconds
    );
    md.push_str("| path | messages | rate /s | p50 ms | p99 ms | max ms |\n|---|---:|---:|---:|---:|---:|\n");
    let row = |md: &mut String, name: &str, s: &Side| {
        let _ = writeln!(
            md,
            "| {name} | {} | {:.0} | {:.2} | {:.2} | {:.2} |",
            s.count, s.rate_per_s, s.p50_ms, s.p99_ms, s.max_ms
        );
    };
    row(&mut md, "edge -> Zenoh subscriber (raw baseline)", &p.zenoh);
    let _ = writeln!(
        md,
        "| edge -> twin mirror (twin stats: every stream, over the probe's whole run) | {} | {:.0} | {:.2} | {:.2} | {:.2} |",
        mirror.count,
        mirror.count as f64 / elapsed,
        mirror.p50_ms,
        mirror.p99_ms,
        mirror.max_ms
    );
    row(
        &mut md,
        "edge -> mirror -> gateway -> rclpy subscriber",
        &p.ros2,
    );
    let _ = writeln!(
        md,
        "\nGateway throughput: {published_rate:.0} messages/s published (offered: {offered:.0} joint states/s, plus nothing else for arms), {failed} publications refused by DDS, {dropped} updates dropped (queue full); rclpy received {:.0}/s of them ({:.1} %).\n",
        p.ros2.rate_per_s,
        100.0 * p.ros2.rate_per_s / offered
    );
    md.push_str("What limits it: the gateway, the twin, the emulated fleet and the probe share two cores; the probe is one Python process that deserializes every ROS 2 and Zenoh message under one interpreter lock, so its own queueing is in both latency columns. The ROS 2 path adds the twin's intake, a mirror read, CDR encoding and a reliable DDS write over loopback UDP to the Zenoh path.\n");
    md
}

pub async fn run(args: &Ros2Args) -> anyhow::Result<()> {
    if !in_own_netns()? {
        return Ok(());
    }
    let exe = std::env::current_exe()?;
    let dir = exe.parent().context("twinctl has no directory")?;
    let python = args.venv.join("bin/python3");
    if !python.exists() {
        bail!(
            "{} not found: the ROS 2 virtual environment (./test.sh makes it; or --venv)",
            python.display()
        );
    }
    let probe = PathBuf::from("twinlab/bench/ros2_probe.py");
    if !probe.exists() {
        bail!("{} not found: run from the workspace root", probe.display());
    }
    let machine = meshlink::machine::describe();
    println!("machine:\n{}", machine.join("\n"));
    let (_children, endpoint, session) = start_mesh(args, dir).await?;
    eprintln!(
        "{} robots at {} Hz mirrored and shown in ROS 2; probing for {} s ...",
        args.robots, args.rate_hz, args.seconds
    );
    // Discovery of 100 topics and the probe's warm-up, then the measured window.
    let before = twin_stats(&session, true).await?;
    let t0 = Instant::now();
    let out = tokio::process::Command::new(&python)
        .arg(&probe)
        .args([
            "--prefix",
            "bench_arm",
            "--robots",
            &args.robots.to_string(),
        ])
        .args([
            "--endpoint",
            &endpoint,
            "--seconds",
            &args.seconds.to_string(),
        ])
        .env("RMW_IMPLEMENTATION", "rmw_fastrtps_cpp")
        .output()
        .await
        .context("starting the probe")?;
    let elapsed = t0.elapsed().as_secs_f64();
    let after = twin_stats(&session, false).await?;
    if !out.status.success() {
        bail!("the probe failed: {}", String::from_utf8_lossy(&out.stderr));
    }
    let p: Probe = serde_json::from_slice(&out.stdout).with_context(|| {
        format!(
            "the probe's output: {}",
            String::from_utf8_lossy(&out.stdout)
        )
    })?;
    let md = report(args, &machine, &p, (&before, &after), elapsed);
    println!("{md}");
    super::write_results(&args.out, &md)?;
    let _ = session.close().await;
    Ok(())
}
