//! `twinctl bench commands`: command latency through the real mesh, idle and while a fleet
//! floods telemetry.
//!
//! The bench plays the twin's dispatch side (a session connected to a real `twin-core`
//! process, on the same loopback mesh). A real `edge-agent` process runs the target robot
//! (`jetcobot`, 50 Hz control). For each sample it sends
//!
//! * an e-stop (safety class: `RealTime`, `Block`, express) and waits for the controller's
//!   `estop.engaged` event: the controller halts the servos when it handles the command and
//!   then publishes the event, so the event's Zenoh timestamp (the edge's clock, the same
//!   clock on one machine) minus the send time is command-to-halted, and the event's arrival
//!   minus the send time is the round trip; then it releases the e-stop;
//! * a trajectory (commands class: `InteractiveHigh`, `Block`, express) and waits for
//!   `trajectory.accepted`: the twin -> edge -> twin command round trip.
//!
//! The same is measured with no other traffic, then with a fleet agent process of
//! `--fleet` jackals at 50 Hz flooding telemetry into the same twin.

use std::fmt::Write as _;
use std::path::PathBuf;
use std::time::{Duration, Instant};

use anyhow::{bail, Context};
use meshlink::{machine, TypedPublisher};
use protocol::codes::EventCode;
use protocol::keys;
use protocol::messages::command::{CommandHeader, EStop, JointTrajectory, TrajectoryPoint};
use protocol::messages::telemetry::{Event, Stream};
use protocol::RobotKind;
use tokio::sync::mpsc;

use super::telemetry::{spawn, spawn_agent, FreshTwin};

/// `twinctl bench commands`
#[derive(Debug, clap::Args)]
pub struct CommandsArgs {
    /// Samples per command and condition.
    #[arg(long, default_value_t = 200)]
    samples: usize,
    /// Robots of the flooding fleet (jackals at 50 Hz).
    #[arg(long, default_value_t = 1000)]
    fleet: usize,
    /// Markdown results file.
    #[arg(long, default_value = "bench-results/commands.md")]
    out: PathBuf,
}

const TARGET: &str = "bench-target";

fn now_hlc_ns(session: &zenoh::Session) -> u64 {
    session.new_timestamp().get_time().as_nanos()
}

/// Latencies of one command kind and condition, ms.
#[derive(Default)]
struct Series {
    one_way: Vec<f64>,
    round_trip: Vec<f64>,
}

fn quantile(v: &mut [f64], p: f64) -> f64 {
    v.sort_by(f64::total_cmp);
    if v.is_empty() {
        return f64::NAN;
    }
    v[((v.len() - 1) as f64 * p).round() as usize]
}

/// Waits for the target's event `code` (about `subject`, if given).
async fn wait_event(
    rx: &mut mpsc::UnboundedReceiver<(Event, u64, u64)>,
    code: EventCode,
    subject: Option<&str>,
) -> anyhow::Result<(u64, u64)> {
    let deadline = tokio::time::Instant::now() + Duration::from_secs(5);
    loop {
        let Ok(Some((e, source_ns, received_ns))) =
            tokio::time::timeout_at(deadline, rx.recv()).await
        else {
            bail!("no `{code}` event from {TARGET} within 5 s");
        };
        if e.code == code && (subject.is_none() || e.subject.as_deref() == subject) {
            return Ok((source_ns, received_ns));
        }
    }
}

async fn measure(
    session: &zenoh::Session,
    rx: &mut mpsc::UnboundedReceiver<(Event, u64, u64)>,
    samples: usize,
    label: &str,
) -> anyhow::Result<(Series, Series)> {
    let estop = TypedPublisher::<EStop>::command(session, TARGET).await?;
    let traj = TypedPublisher::<JointTrajectory>::command(session, TARGET).await?;
    let d = RobotKind::Jetcobot.description();
    let (mut e, mut t) = (Series::default(), Series::default());
    for i in 0..samples {
        // E-stop and release.
        let t0 = now_hlc_ns(session);
        estop
            .put(&EStop {
                header: CommandHeader::now("bench"),
                engage: true,
                reason: "bench".into(),
            })
            .await?;
        let (src, rcv) = wait_event(rx, EventCode::EstopEngaged, None).await?;
        e.one_way.push(src.saturating_sub(t0) as f64 * 1e-6);
        e.round_trip.push(rcv.saturating_sub(t0) as f64 * 1e-6);
        estop
            .put(&EStop {
                header: CommandHeader::now("bench"),
                engage: false,
                reason: "bench".into(),
            })
            .await?;
        wait_event(rx, EventCode::EstopReleased, None).await?;
        // A short trajectory to home.
        let id = format!("bench-{label}-{i}");
        let t0 = now_hlc_ns(session);
        traj.put(&JointTrajectory {
            header: CommandHeader::now("bench"),
            id: id.clone(),
            joint_names: d.joint_names(),
            points: vec![TrajectoryPoint {
                time_from_start_s: 0.05,
                positions: d.home(),
                velocities: vec![],
            }],
        })
        .await?;
        let (src, rcv) = wait_event(rx, EventCode::TrajectoryAccepted, Some(&id)).await?;
        t.one_way.push(src.saturating_sub(t0) as f64 * 1e-6);
        t.round_trip.push(rcv.saturating_sub(t0) as f64 * 1e-6);
        wait_event(rx, EventCode::TrajectoryCompleted, Some(&id)).await?;
        if (i + 1) % 50 == 0 {
            eprintln!("{label}: {}/{samples}", i + 1);
        }
    }
    Ok((e, t))
}

fn rows(md: &mut String, condition: &str, command: &str, s: &mut Series) -> anyhow::Result<()> {
    let n = s.round_trip.len();
    writeln!(
        md,
        "| {condition} | {command} | {n} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} |",
        quantile(&mut s.one_way, 0.5),
        quantile(&mut s.one_way, 0.99),
        quantile(&mut s.round_trip, 0.5),
        quantile(&mut s.round_trip, 0.99),
        quantile(&mut s.round_trip, 1.0),
    )?;
    Ok(())
}

/// The results as markdown.
fn report(
    machine: &[String],
    conditions: &mut [(&str, &mut Series, &mut Series)],
) -> anyhow::Result<String> {
    let mut md = super::results_head("twinctl bench commands", machine);
    writeln!(md, "| condition | command | n | to edge p50 ms | to edge p99 ms | round trip p50 ms | round trip p99 ms | round trip max ms |")?;
    writeln!(md, "|---|---|---:|---:|---:|---:|---:|---:|")?;
    for (condition, e, t) in conditions.iter_mut() {
        rows(&mut md, condition, "e-stop -> halted (`estop.engaged`)", e)?;
        rows(&mut md, condition, "trajectory -> `trajectory.accepted`", t)?;
    }
    writeln!(
        md,
        "\n\"to edge\": send time (the bench session's HLC) to the Zenoh timestamp of the \
         controller's event (published right after it handled the command: for the e-stop, the \
         servos are halted then); \"round trip\": send time to the event's arrival back at the \
         bench. One machine, one clock. The target robot is a real `edge-agent` process (a \
         JetCobot at 50 Hz) connected to a real `twin-core` process; the flood is a second \
         `edge-agent` process with the fleet, into the same twin. All processes share the \
         machine's cores."
    )?;
    Ok(md)
}

pub async fn run(args: &CommandsArgs) -> anyhow::Result<()> {
    let exe = std::env::current_exe()?;
    let dir = exe.parent().context("twinctl has no directory")?;
    let machine = machine::describe();
    println!("machine:\n{}", machine.join("\n"));
    let twin = FreshTwin::start(dir).await?;
    let _target = spawn_agent(dir, RobotKind::Jetcobot, TARGET, &twin.endpoint)?;
    let (tx, mut rx) = mpsc::unbounded_channel();
    let _sub = twin
        .session
        .declare_subscriber(keys::telemetry(TARGET, Stream::Events))
        .callback(move |sample| {
            if let Ok(e) = protocol::decode::<Event>(&sample.payload().to_bytes()) {
                let src = sample.timestamp().map_or(0, |t| t.get_time().as_nanos());
                let _ = tx.send((e, src, protocol::time::now_ns()));
            }
        })
        .await
        .map_err(|e| anyhow::anyhow!("subscribing to the target's events: {e}"))?;
    tokio::time::sleep(Duration::from_secs(2)).await;
    let (mut e_idle, mut t_idle) = measure(&twin.session, &mut rx, args.samples, "idle").await?;

    let _fleet = spawn(
        &dir.join("edge-agent"),
        &[
            "--kind".into(),
            "jackal".into(),
            "--robot".into(),
            "flood".into(),
            "--count".into(),
            args.fleet.to_string(),
            "--rate-hz".into(),
            "50".into(),
            "--connect".into(),
            twin.endpoint.clone(),
        ],
    )?;
    // Let the fleet come up and flood (every robot declared and publishing).
    let start = Instant::now();
    loop {
        let stats = super::telemetry::twin_stats(&twin.session, false).await?;
        if stats.robots as usize > args.fleet || start.elapsed() > Duration::from_secs(60) {
            break;
        }
        tokio::time::sleep(Duration::from_millis(200)).await;
    }
    tokio::time::sleep(Duration::from_secs(2)).await;
    super::telemetry::twin_stats(&twin.session, true).await?;
    let t_flood = Instant::now();
    let (mut e_flood, mut t_flood_s) =
        measure(&twin.session, &mut rx, args.samples, "flood").await?;
    let stats = super::telemetry::twin_stats(&twin.session, false).await?;
    let rate = stats.received as f64 / t_flood.elapsed().as_secs_f64();

    let flood = format!(
        "{} jackals flooding ({rate:.0} docs/s mirrored)",
        args.fleet
    );
    let md = report(
        &machine,
        &mut [
            ("idle", &mut e_idle, &mut t_idle),
            (&flood, &mut e_flood, &mut t_flood_s),
        ],
    )?;
    println!("\n{md}");
    super::write_results(&args.out, &md)?;
    twin.close().await;
    Ok(())
}
