//! `cargo bench -p recorder`: the recorder's write path next to a raw sequential write of the
//! same bytes, in the same run, and the latency of a 10-minute history query of one robot.
//! Prints a table and writes `bench-results/recorder.md` with the machine.
//!
//! * Write: 200,000 joint-state documents of 100 robots (real encoded `JointState`s), written
//!   by `McapSink` (per-key channels, jsonschema schemas, 1 MiB chunks, zstd or LZ4, message
//!   indexes, summary), then the same payload bytes written raw to a file with a `BufWriter`.
//!   The Zenoh subscription in front of the sink (decode-free `try_send` into a queue) is not
//!   part of this figure.
//! * History: 11 minutes of one robot's drive telemetry at 50 Hz among 20 robots' (files of
//!   one minute, as the recorder rotates by default), then `twin/<robot>/history/drive` for the
//!   last 10 minutes answered by the recorder's code (`History::plan` + `from_file`), without
//!   Zenoh.

use std::fmt::Write as _;
use std::io::Write as _;
use std::sync::Arc;
use std::time::Instant;

use protocol::messages::telemetry::{DriveState, Header, JointState, MotorState, Pose2D, Twist};
use protocol::RobotKind;
use recorder::history::{from_file, History};
use recorder::{Compression, McapSink, RecordConfig, RecorderStats, Sample};

fn joints(robot: &str, seq: u64) -> Vec<u8> {
    protocol::encode(&JointState {
        header: Header {
            robot: robot.into(),
            kind: RobotKind::Jetcobot,
            seq,
            tick: seq + 1,
            stamp_ns: 1_797_000_000_000_000_000 + seq * 20_000_000,
        },
        names: (1..=6).map(|i| format!("joint{i}")).collect(),
        position: (0..6)
            .map(|i| 0.1 * f64::from(i) + seq as f64 * 1e-4)
            .collect(),
        velocity: vec![0.01; 6],
        effort: vec![0.0; 6],
    })
    .unwrap_or_default()
}

fn drive(robot: &str, seq: u64) -> Vec<u8> {
    protocol::encode(&DriveState {
        header: Header {
            robot: robot.into(),
            kind: RobotKind::Jackal,
            seq,
            tick: seq + 1,
            stamp_ns: 1_797_000_000_000_000_000 + seq * 20_000_000,
        },
        motors: (0..4)
            .map(|m| MotorState {
                name: format!("m{m}"),
                current_a: 1.2 + 0.01 * f64::from(m),
                voltage_v: 12.0,
                wheel_speed_rad_s: 5.1,
                encoder_count: seq as i64 * 40,
            })
            .collect(),
        pose: Pose2D {
            x: seq as f64 * 0.01,
            y: 0.0,
            heading: 0.0,
        },
        twist: Twist {
            linear: 0.5,
            angular: 0.0,
        },
        command_stamp_ns: None,
        fix: None,
        bench: None,
    })
    .unwrap_or_default()
}

// One pass: write, then each reader on the same file, timed side by side and printed as one
// table; the steps share the file and the rows, read top to bottom.
#[allow(clippy::too_many_lines)]
fn main() {
    let dir = std::env::temp_dir().join(format!("twinmesh-recbench-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let n = 200_000u64;
    let samples: Vec<Sample> = (0..n)
        .map(|i| {
            let robot = format!("r{}", i % 100);
            Sample {
                key: format!("fleet/{robot}/telemetry/joints"),
                payload: joints(&robot, i / 100),
                log_ns: 1_797_000_000_000_000_000 + i * 100_000,
                publish_ns: 1_797_000_000_000_000_000 + i * 100_000,
            }
        })
        .collect();
    let bytes: u64 = samples.iter().map(|s| s.payload.len() as u64).sum();
    let mut rows = Vec::new();
    for (name, compression) in [
        ("recorder, zstd chunks", Compression::Zstd),
        ("recorder, LZ4 chunks", Compression::Lz4),
        ("recorder, uncompressed chunks", Compression::None),
    ] {
        let d = dir.join(name.replace([' ', ','], "-"));
        let mut config = RecordConfig::new(&d);
        config.compression = compression;
        let stats = Arc::new(RecorderStats::default());
        let mut sink = McapSink::new(config, Arc::clone(&stats)).unwrap_or_else(|e| panic!("{e}"));
        let t0 = Instant::now();
        for s in &samples {
            sink.write(s).unwrap_or_else(|e| panic!("{e}"));
        }
        sink.close().unwrap_or_else(|e| panic!("{e}"));
        let secs = t0.elapsed().as_secs_f64();
        let size: u64 = std::fs::read_dir(&d).map_or(0, |r| {
            r.filter_map(|e| e.ok()?.metadata().ok())
                .map(|m| m.len())
                .sum()
        });
        rows.push((name.to_owned(), secs, size));
    }
    let raw_path = dir.join("raw.bin");
    let t0 = Instant::now();
    {
        let f = std::fs::File::create(&raw_path).unwrap_or_else(|e| panic!("{e}"));
        let mut w = std::io::BufWriter::with_capacity(1 << 20, f);
        for s in &samples {
            w.write_all(&s.payload).unwrap_or_else(|e| panic!("{e}"));
        }
        w.flush().unwrap_or_else(|e| panic!("{e}"));
        w.get_ref().sync_all().unwrap_or_else(|e| panic!("{e}"));
    }
    let raw_s = t0.elapsed().as_secs_f64();
    rows.push((
        "raw sequential write of the same bytes".into(),
        raw_s,
        bytes,
    ));

    // History: 11 minutes of 20 jackals at 50 Hz, one-minute files.
    let mut history_rows = Vec::new();
    for (label, window_s) in [
        ("files (default 120 s window)", 120u64),
        ("memory (11-minute window)", 660),
    ] {
        let hd = dir.join(format!("history-{window_s}"));
        let config = RecordConfig::new(&hd);
        let history = Arc::new(parking_lot::Mutex::new(History::new(
            std::time::Duration::from_secs(window_s),
        )));
        let mut sink = McapSink::new(config, Arc::new(RecorderStats::default()))
            .unwrap_or_else(|e| panic!("{e}"))
            .with_history(Arc::clone(&history));
        let t_start = 1_797_000_000_000_000_000u64;
        let ticks = 11 * 60 * 50u64;
        for k in 0..ticks {
            let log_ns = t_start + k * 20_000_000;
            if k > 0 && k % (60 * 50) == 0 {
                sink.close().unwrap_or_else(|e| panic!("{e}"));
            }
            for r in 0..20 {
                let robot = format!("j{r}");
                sink.write(&Sample {
                    key: format!("fleet/{robot}/telemetry/drive"),
                    payload: drive(&robot, k),
                    log_ns,
                    publish_ns: log_ns,
                })
                .unwrap_or_else(|e| panic!("{e}"));
            }
        }
        let end = t_start + ticks * 20_000_000;
        let from = end - 600 * 1_000_000_000;
        let topic = "fleet/j3/telemetry/drive";
        let mut times = Vec::new();
        let mut count = 0;
        for _ in 0..5 {
            let t0 = Instant::now();
            let (files, recent, until) = history.lock().plan(topic, from, end);
            let mut all = Vec::new();
            for f in &files {
                all.extend(from_file(f, topic, from, end, until).unwrap_or_else(|e| panic!("{e}")));
            }
            all.extend(recent);
            count = all.len();
            times.push(t0.elapsed().as_secs_f64() * 1e3);
        }
        times.sort_by(f64::total_cmp);
        let _ = sink.close();
        history_rows.push((label, count, times[times.len() / 2], times[times.len() - 1]));
    }

    let mut md = String::from("# cargo bench -p recorder\n\nMachine:\n\n");
    let _ = writeln!(md, "{}\n", meshlink::machine::describe().join("\n"));
    let _ = writeln!(
        md,
        "## Write path: {n} joint-state documents of 100 robots, {:.1} MB of payload\n",
        bytes as f64 / 1e6
    );
    let _ = writeln!(
        md,
        "| writer | messages/s | payload MB/s | file MB | time vs raw |\n|---|---:|---:|---:|---:|"
    );
    for (name, secs, size) in &rows {
        let _ = writeln!(
            md,
            "| {name} | {:.0} | {:.1} | {:.1} | {:.2}x |",
            n as f64 / secs,
            bytes as f64 / 1e6 / secs,
            *size as f64 / 1e6,
            secs / raw_s
        );
    }
    let _ = writeln!(
        md,
        "\n## History: the last 10 minutes of one jackal's drive telemetry\n\n11 minutes of 20 jackals at 50 Hz in one-minute files; `History::plan` + `from_file` (the queryable's code, without Zenoh), 5 runs.\n\n| answered from | samples | median ms | max ms |\n|---|---:|---:|---:|"
    );
    for (label, count, median, max) in &history_rows {
        let _ = writeln!(md, "| {label} | {count} | {median:.1} | {max:.1} |");
    }
    println!("{md}");
    let out = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../bench-results/recorder.md");
    if let Err(e) = std::fs::write(&out, &md) {
        eprintln!("writing {}: {e}", out.display());
    }
    let _ = std::fs::remove_dir_all(&dir);
}
