//! `twinctl bench bridge`: end-to-end latency from a device to the twin's mirror, for the
//! Modbus TCP and OPC UA bridges next to the emulator path, in one run.
//!
//! One `edge-agent` emulates a wiring robot (`bench-cell`) and serves its PLC both as Modbus
//! TCP registers and as an OPC UA address space (`--plc-listen`, the shipped mappings in
//! `deploy/mappings/`); three more `edge-agent --source modbus|opcua` processes bridge that
//! PLC as `bench-cell-mb` and `bench-cell-ua`, polling at the mappings' 50 Hz, and as
//! `bench-cell-uas`, an OPC UA subscription published at 50 Hz (`mode = "subscribe"`); one
//! fresh `twin-core` mirrors all four. The bench drives the rail back and forth so that every tick
//! has its own rail position, and:
//!
//! - subscribes to the emulated robot's joints: each rail position with its emission stamp,
//!   taken in the same tick as the PLC's registers and nodes are written (the device time);
//! - polls the twin's mirrored state of the three robots: each newly mirrored rail position
//!   with the twin's mirror time (`last_update_ns`).
//!
//! A mirrored position is matched to the emulated tick with that position (Modbus holds
//! 0.01 mm; only unambiguous matches count), and the latency is mirror time minus device time:
//! for the emulator path that is publish -> mirror, for a bridge device write -> poll ->
//! bridge -> mirror. Every process is on this machine's clock. The emulated controller cycles
//! at `--device-rate-hz` (230 Hz: a PLC cycle of about 4 ms), so the bridges' 50 Hz polls meet
//! the device at every phase of its cycle.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::PathBuf;
use std::sync::Arc;
use std::time::{Duration, Instant};

use anyhow::{bail, Context};
use std::sync::Mutex;

use protocol::keys;
use protocol::messages::command::{CommandHeader, JointTrajectory, TrajectoryPoint};
use protocol::messages::telemetry::{JointState, Stream};
use protocol::RobotKind;

use super::telemetry::{spawn, spawn_on_port0, Child, FreshTwin};

/// `twinctl bench bridge`
#[derive(Debug, clap::Args)]
pub struct BridgeArgs {
    /// Rail sweeps (0.5 m -> 2.5 m or back), each `--sweep-s` long.
    #[arg(long, default_value_t = 4)]
    sweeps: usize,
    /// Duration of one sweep, s.
    #[arg(long, default_value_t = 8.0)]
    sweep_s: f64,
    /// The emulated controller's (and so the PLC's) cycle rate, Hz. A PLC cycle shorter than
    /// the bridge's 20 ms poll period, and not a divisor of it, lets the poll's phase sweep
    /// over the device cycle; at 50 Hz on both sides the phase would stay fixed for a run.
    #[arg(long, default_value_t = 230.0)]
    device_rate_hz: f64,
    /// The directory of the shipped mapping files.
    #[arg(long, default_value = "deploy/mappings")]
    mappings: PathBuf,
    /// Markdown results file.
    #[arg(long, default_value = "bench-results/bridge.md")]
    out: PathBuf,
}

const EMU: &str = "bench-cell";
const MB: &str = "bench-cell-mb";
const UA: &str = "bench-cell-ua";
const UAS: &str = "bench-cell-uas";
const ROBOTS: [&str; 4] = [EMU, MB, UA, UAS];

/// A shipped mapping with another robot id and device address (and `mode`, when given),
/// written to `dir`.
fn mapping_for(
    src: &std::path::Path,
    dir: &std::path::Path,
    robot: &str,
    address: &str,
    mode: Option<&str>,
) -> anyhow::Result<PathBuf> {
    let text = std::fs::read_to_string(src).with_context(|| {
        format!(
            "reading {} (run from the workspace root or give --mappings)",
            src.display()
        )
    })?;
    let lines: Vec<String> = text
        .lines()
        .map(|l| {
            if l.starts_with("robot = ") {
                format!("robot = \"{robot}\"")
            } else if l.starts_with("address = ") {
                match mode {
                    Some(m) => format!("address = \"{address}\"\nmode = \"{m}\""),
                    None => format!("address = \"{address}\""),
                }
            } else {
                l.to_owned()
            }
        })
        .collect();
    let path = dir.join(format!("{robot}.toml"));
    std::fs::write(&path, lines.join("\n"))?;
    Ok(path)
}

/// Quantiles of `v` (sorted here), ms.
fn quantiles(v: &mut [f64]) -> (f64, f64, f64, f64) {
    v.sort_by(f64::total_cmp);
    let q = |p: f64| v[((v.len() - 1) as f64 * p).round() as usize];
    let mean = v.iter().sum::<f64>() / v.len() as f64;
    (q(0.5), q(0.99), v[v.len() - 1], mean)
}

/// Matched values further apart in device time than this leave the ticks between them out
/// of the change latency, ns (a bridge polls every 20 ms).
const GAP_NS: u64 = 50_000_000;

/// How far before its mirror time a device value may have been written, ns.
const WINDOW_NS: u64 = 500_000_000;

/// The emulated tick whose rail position is `rail` (within `tol`) in the `WINDOW_NS` before
/// `mirrored_ns`, when exactly one is.
fn device_time(series: &[(f64, u64)], rail: f64, tol: f64, mirrored_ns: u64) -> Option<u64> {
    let mut hits = series.iter().filter(|(p, t)| {
        (p - rail).abs() <= tol && *t <= mirrored_ns && mirrored_ns - t <= WINDOW_NS
    });
    let first = hits.next()?;
    hits.next().is_none().then_some(first.1)
}

pub async fn run(args: &BridgeArgs) -> anyhow::Result<()> {
    let exe = std::env::current_exe()?;
    let dir = exe.parent().context("twinctl has no directory")?;
    let machine = meshlink::machine::describe();
    println!("machine:\n{}", machine.join("\n"));
    let tmp = std::env::temp_dir().join(format!("twinmesh-bench-bridge-{}", std::process::id()));
    std::fs::create_dir_all(&tmp)?;
    let mb_map = args.mappings.join("wiring7-plc.toml");
    let ua_map = args.mappings.join("wiring7-opcua.toml");
    let (twin, _emu, bridges) = start(args.device_rate_hz, dir, &tmp, [&mb_map, &ua_map]).await?;
    let s = twin.session.clone();
    eprintln!(
        "all four mirrored; {} sweeps of {} s ...",
        args.sweeps, args.sweep_s
    );

    // The device time of every emulated tick.
    let series: Arc<Mutex<Vec<(f64, u64)>>> = Arc::default();
    let sink = Arc::clone(&series);
    let _sub = s
        .declare_subscriber(keys::telemetry(EMU, Stream::Joints))
        .callback(move |sample| {
            if let Ok(j) = protocol::decode::<JointState>(&sample.payload().to_bytes()) {
                if let Ok(mut v) = sink.lock() {
                    v.push((j.position[0], j.header.stamp_ns));
                }
            }
        })
        .await
        .map_err(|e| anyhow::anyhow!("subscribe: {e}"))?;

    let seen = sweeps(&s, args).await?;
    drop(bridges);
    let series = series
        .lock()
        .map_err(|_| anyhow::anyhow!("poisoned"))?
        .clone();
    let table = table(&seen, &series)?;
    println!("{table}");
    let mut md = super::results_head("twinctl bench bridge", &machine);
    writeln!(
        md,
        "A wiring robot emulated by `edge-agent --plc-listen` (Modbus TCP and OPC UA, the shipped \
         mappings), bridged back by `edge-agent --source modbus` and `--source opcua` (50 Hz \
         polling) and by `--source opcua` with `mode = \"subscribe\"` (a subscription published \
         every 20 ms, items sampled as fast as the server samples), all four mirrored by one twin-core, Zenoh peers on this machine. The emulated \
         controller and its PLC cycle at {} Hz. {} rail \
         sweeps of {} s (0.5 m <-> 2.5 m). Device time = the emulated tick's stamp (the PLC's \
         registers and nodes are written in that tick); mirror time = the twin's `last_update_ns` \
         when the bench, polling the twin's state, first saw that rail position. Positions \
         that match no single tick (rail at rest, the sweeps' ends) are left out; the bench polls \
         four robots in turn, so it sees only some of the mirrored positions. Change -> mirror: \
         for every device tick of a sweep, the time until the mirror holds that tick's value or a \
         later one (a bridge reads every 20 ms, so a change waits for the next poll: half a period \
         on average). Age of a mirrored value: mirror time minus the device time of the value \
         mirrored (a bridge reads the newest value, at most one device cycle old). Stamp -> mirror: \
         mirror time minus the document's own stamp (for a bridge: from its poll answer).\n",
        args.device_rate_hz, args.sweeps, args.sweep_s
    )?;
    writeln!(md, "{table}")?;
    let _ = std::fs::remove_dir_all(&tmp);
    twin.close().await;
    super::write_results(&args.out, &md)
}

/// Starts a fresh twin, the emulated robot with both PLC servers (on the ports their
/// listeners get), the three bridges to them (their mappings written to `tmp`), and waits
/// until the twin mirrors all four online.
async fn start(
    device_rate_hz: f64,
    dir: &std::path::Path,
    tmp: &std::path::Path,
    plc_maps: [&std::path::Path; 2],
) -> anyhow::Result<(FreshTwin, Child, Vec<Child>)> {
    let twin = FreshTwin::start(dir).await?;
    let s = &twin.session;
    let connect = |a: &mut Vec<String>| a.extend(["--connect".into(), twin.endpoint.clone()]);
    let mut emu_args: Vec<String> = vec![
        "--kind".into(),
        "wiring7".into(),
        "--robot".into(),
        EMU.into(),
        "--rate-hz".into(),
        device_rate_hz.to_string(),
        "--plc-listen".into(),
        "127.0.0.1:0".into(),
        "--plc-mapping".into(),
        plc_maps[0].display().to_string(),
        "--plc-listen".into(),
        "127.0.0.1:0".into(),
        "--plc-mapping".into(),
        plc_maps[1].display().to_string(),
    ];
    connect(&mut emu_args);
    let (emu, ports) = spawn_on_port0(
        &dir.join("edge-agent"),
        &emu_args,
        &[
            "PLC serving Modbus TCP on 127.0.0.1:",
            "PLC serving OPC UA on opc.tcp://127.0.0.1:",
        ],
        Duration::from_secs(20),
    )?;
    let mb_address = format!("127.0.0.1:{}", ports[0]);
    let ua_address = format!("opc.tcp://127.0.0.1:{}/", ports[1]);
    let mut bridges = Vec::new();
    for (source, robot, address, mode) in [
        ("modbus", MB, &mb_address, None),
        ("opcua", UA, &ua_address, None),
        ("opcua", UAS, &ua_address, Some("subscribe")),
    ] {
        let src = if source == "modbus" {
            plc_maps[0]
        } else {
            plc_maps[1]
        };
        let map = mapping_for(src, tmp, robot, address, mode)?;
        let mut a = vec![
            "--source".into(),
            source.into(),
            "--mapping".into(),
            map.display().to_string(),
        ];
        connect(&mut a);
        bridges.push(spawn(&dir.join("edge-agent"), &a)?);
    }
    let deadline = Instant::now() + Duration::from_secs(30);
    for r in ROBOTS {
        loop {
            if let Ok(st) = state(s, r).await {
                if st.online {
                    break;
                }
            }
            if Instant::now() > deadline {
                bail!("{r} not mirrored online within 30 s");
            }
            tokio::time::sleep(Duration::from_millis(100)).await;
        }
    }
    Ok((twin, emu, bridges))
}

/// Sweeps the rail back and forth, polling the twin's mirror of the three robots meanwhile:
/// each robot's newly mirrored rail positions with their mirror time.
async fn sweeps(
    s: &zenoh::Session,
    args: &BridgeArgs,
) -> anyhow::Result<BTreeMap<&'static str, Vec<Obs>>> {
    // Sweeps, and the mirror polled meanwhile.
    let mut seen: BTreeMap<&'static str, Vec<Obs>> = BTreeMap::new();
    let names = RobotKind::Wiring7.description().joint_names();
    let home = state(s, EMU).await?.joints.position;
    for k in 0..args.sweeps {
        let mut goal = home.clone();
        goal[0] = if k % 2 == 0 { 2.5 } else { 0.5 };
        let traj = JointTrajectory {
            header: CommandHeader::now("bench"),
            id: format!("bench-sweep-{k}"),
            joint_names: names.clone(),
            points: vec![TrajectoryPoint {
                time_from_start_s: args.sweep_s,
                positions: goal,
                velocities: vec![],
            }],
        };
        meshlink::publish::send_command(s, EMU, &traj.into(), Duration::from_secs(5)).await?;
        let end = Instant::now() + Duration::from_secs_f64(args.sweep_s + 1.0);
        while Instant::now() < end {
            for r in ROBOTS {
                if let Ok(st) = state(s, r).await {
                    let v = seen.entry(r).or_default();
                    let rail = st.joints.position[0];
                    if v.last().is_none_or(|o| (o.rail - rail).abs() > 1e-9) {
                        v.push(Obs {
                            rail,
                            mirrored_ns: st.last_update_ns,
                            stamp_ns: st.last_stamp_ns,
                        });
                    }
                }
            }
        }
    }
    Ok(seen)
}

/// A newly mirrored rail position: the twin's mirror time and the document's stamp (for a
/// bridge: when its poll answer arrived).
#[derive(Debug, Clone, Copy)]
struct Obs {
    rail: f64,
    mirrored_ns: u64,
    stamp_ns: u64,
}

/// The results table: latency per path, matched as the module doc says.
fn table(seen: &BTreeMap<&str, Vec<Obs>>, series: &[(f64, u64)]) -> anyhow::Result<String> {
    let mut table = String::new();
    writeln!(
        table,
        "| path | mirrored positions seen | matched to a tick | device changes | change -> mirror p50 ms | mean ms | p99 ms | max ms | age of a mirrored value p50 ms | stamp -> mirror p50 ms |"
    )?;
    writeln!(table, "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")?;
    let mut p50s = BTreeMap::new();
    for (r, label, tol) in [
        (EMU, "emulator: controller publish -> twin mirror", 1e-7),
        (
            MB,
            "Modbus TCP bridge: PLC registers -> 50 Hz poll -> twin mirror",
            1.1e-5,
        ),
        (
            UA,
            "OPC UA bridge: PLC nodes -> 50 Hz read -> twin mirror",
            1e-7,
        ),
        (
            UAS,
            "OPC UA bridge: PLC nodes -> subscription published at 50 Hz -> twin mirror",
            1e-7,
        ),
    ] {
        let obs = seen.get(r).cloned().unwrap_or_default();
        // (device time, mirror time) of every matched observation, in device time order.
        let mut matched: Vec<(u64, u64)> = obs
            .iter()
            .filter_map(|o| {
                Some((
                    device_time(series, o.rail, tol, o.mirrored_ns)?,
                    o.mirrored_ns,
                ))
            })
            .collect();
        matched.sort_unstable();
        let mut age: Vec<f64> = matched
            .iter()
            .map(|(t, m)| (*m as f64 - *t as f64) / 1e6)
            .collect();
        // A change on the device at tick t is in the mirror once a value of tick t or later is:
        // ticks between two matched values at most `GAP_NS` apart (where a value matched no
        // single tick, the next matched one would overstate the wait).
        let mut suffix_min: Vec<u64> = matched.iter().map(|x| x.1).collect();
        for i in (0..suffix_min.len().saturating_sub(1)).rev() {
            suffix_min[i] = suffix_min[i].min(suffix_min[i + 1]);
        }
        let mut lat: Vec<f64> = Vec::new();
        for (i, pair) in matched.windows(2).enumerate() {
            let (a, b) = (pair[0].0, pair[1].0);
            if b - a > GAP_NS {
                continue;
            }
            for (_, t) in series.iter().filter(|(_, t)| *t > a && *t <= b) {
                lat.push((suffix_min[i + 1] as f64 - *t as f64) / 1e6);
            }
        }
        let mut hop: Vec<f64> = obs
            .iter()
            .filter(|o| o.mirrored_ns >= o.stamp_ns)
            .map(|o| (o.mirrored_ns - o.stamp_ns) as f64 / 1e6)
            .collect();
        if lat.is_empty() {
            bail!("{label}: no mirrored position matched an emulated tick");
        }
        let n = lat.len();
        let (p50, p99, max, mean) = quantiles(&mut lat);
        let age50 = quantiles(&mut age).0;
        let hop50 = if hop.is_empty() {
            f64::NAN
        } else {
            quantiles(&mut hop).0
        };
        p50s.insert(r, p50);
        writeln!(
            table,
            "| {label} | {} | {} | {n} | {p50:.2} | {mean:.2} | {p99:.2} | {max:.2} | {age50:.2} | {hop50:.2} |",
            obs.len(),
            matched.len()
        )?;
    }
    let emu = p50s[EMU].max(1e-3);
    writeln!(
        table,
        "\nRatio of medians to the emulator path: Modbus {:.1}x, OPC UA read {:.1}x, OPC UA subscription {:.1}x.",
        p50s[MB] / emu,
        p50s[UA] / emu,
        p50s[UAS] / emu
    )?;
    Ok(table)
}

async fn state(
    s: &zenoh::Session,
    robot: &str,
) -> anyhow::Result<protocol::messages::twin::TwinState> {
    Ok(meshlink::query::get_one(s, &keys::twin_state(robot), Duration::from_secs(2)).await?)
}
