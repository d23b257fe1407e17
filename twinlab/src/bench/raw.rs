//! The raw Zenoh baseline of a fleet: `twinctl bench raw-pub` and `twinctl bench raw-sub`.
//!
//! No Twinmesh code on the path: a plain Zenoh publisher per key and a plain subscriber, on
//! the fleet's key layout (`fleet/<site>-<n>/telemetry/{joints,drive,status}`), with the
//! payload sizes of the jackal's documents and the fleet's rates, through whatever Zenoh
//! configuration the process is given (the routers, TLS and access control of
//! `deploy/local-hosts.sh scale`). Each payload starts with the key's sequence number and the
//! publication stamp (8 bytes each, little-endian), padded to the document's size, so the
//! subscriber counts losses by sequence gaps and latency from the stamp, as the twin does.

use std::collections::HashMap;
use std::sync::Arc;
use std::time::{Duration, Instant};

use hdrhistogram::Histogram;
use meshlink::ZenohArgs;
use parking_lot::Mutex;
use serde::Serialize;

/// `twinctl bench raw-pub`
#[derive(Debug, clap::Args)]
pub struct RawPubArgs {
    /// The site: keys `fleet/<site>-1 ..`.
    #[arg(long)]
    site: String,
    /// Robots (keys per stream).
    #[arg(long, default_value_t = 1000)]
    count: usize,
    /// Joints and drive rate, Hz.
    #[arg(long, default_value_t = 50.0)]
    rate_hz: f64,
    /// Status rate, Hz.
    #[arg(long, default_value_t = 10.0)]
    status_rate_hz: f64,
    /// Payload sizes, bytes, of a joints, a drive and a status sample (the default: a 50 Hz
    /// jackal agent's JSON documents, measured in bench-results/fleet-scale.md).
    #[arg(long, value_delimiter = ',', default_value = "460,770,255")]
    sizes: Vec<usize>,
    /// Robots declared before a pause of 10 ms (the agent's pacing).
    #[arg(long, default_value_t = 50)]
    batch: usize,
}

/// `twinctl bench raw-sub`
#[derive(Debug, clap::Args)]
pub struct RawSubArgs {
    /// Key expression to subscribe to.
    #[arg(long, default_value = protocol::keys::TELEMETRY_ALL)]
    key: String,
    /// Keys to see before measuring (every publisher reached), then 2 s to settle.
    #[arg(long)]
    keys: usize,
    /// Measurement, s.
    #[arg(long, default_value_t = 10.0)]
    secs: f64,
    /// Give up waiting for the keys after this long, s.
    #[arg(long, default_value_t = 180.0)]
    timeout_s: f64,
    /// Instead of one subscriber on `--key`, one per robot (`fleet/<site>-<n>/telemetry/*`) of
    /// these sites, `--per-robot-count` each: the sharded twin's subscriptions.
    #[arg(long, value_delimiter = ',')]
    per_robot_sites: Vec<String>,
    /// Robots per site with `--per-robot-sites`.
    #[arg(long, default_value_t = 1000)]
    per_robot_count: usize,
    /// With `--per-robot-sites`: one subscriber per exact key
    /// (`fleet/<site>-<n>/telemetry/<stream>`) instead of one per robot.
    #[arg(long)]
    exact_keys: bool,
    /// Declare each key expression (`declare_keyexpr`) when its first sample arrives, as
    /// twin-core does: the routers then hold a routing resource for it.
    #[arg(long)]
    declare_keys: bool,
}

/// The streams of a jackal that publish, with the agent's congestion control (telemetry
/// drops under congestion, status blocks); `events` is declared too, silent as a calm fleet's.
const STREAMS: [(&str, zenoh::qos::CongestionControl); 4] = [
    ("joints", zenoh::qos::CongestionControl::Drop),
    ("drive", zenoh::qos::CongestionControl::Drop),
    ("status", zenoh::qos::CongestionControl::Block),
    ("events", zenoh::qos::CongestionControl::Block),
];

pub async fn publish(args: &RawPubArgs, zenoh: &ZenohArgs) -> anyhow::Result<()> {
    anyhow::ensure!(args.sizes.len() == 3, "--sizes takes joints,drive,status");
    anyhow::ensure!(
        args.sizes.iter().all(|s| *s >= 16),
        "payloads are >= 16 bytes"
    );
    let session = meshlink::open_session(zenoh).await?;
    let started = Instant::now();
    let mut pubs = Vec::with_capacity(args.count * 3);
    let mut silent = Vec::with_capacity(args.count);
    for i in 1..=args.count {
        for (s, (stream, congestion)) in STREAMS.iter().enumerate() {
            let key = format!("fleet/{}-{i}/telemetry/{stream}", args.site);
            let p = session
                .declare_publisher(key.clone())
                .encoding(zenoh::bytes::Encoding::APPLICATION_JSON)
                .congestion_control(*congestion)
                .await
                .map_err(|e| anyhow::anyhow!("declare publisher {key}: {e}"))?;
            if s < 3 {
                pubs.push((p, s, 0u64));
            } else {
                silent.push(p);
            }
        }
        if i % args.batch.max(1) == 0 {
            tokio::time::sleep(Duration::from_millis(10)).await;
        }
    }
    println!(
        "raw-pub {}: {} publishers declared in {} ms",
        args.site,
        pubs.len() + silent.len(),
        started.elapsed().as_millis()
    );
    let status_every = (args.rate_hz / args.status_rate_hz).round().max(1.0) as u64;
    let mut interval = tokio::time::interval(Duration::from_secs_f64(1.0 / args.rate_hz));
    interval.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Skip);
    let mut tick: u64 = 0;
    let mut buf = [
        vec![b' '; args.sizes[0]],
        vec![b' '; args.sizes[1]],
        vec![b' '; args.sizes[2]],
    ];
    loop {
        interval.tick().await;
        tick += 1;
        let status_due = tick.is_multiple_of(status_every);
        for (p, s, seq) in &mut pubs {
            if *s == 2 && !status_due {
                continue;
            }
            let b = &mut buf[*s];
            b[..8].copy_from_slice(&seq.to_le_bytes());
            b[8..16].copy_from_slice(&protocol::time::now_ns().to_le_bytes());
            *seq += 1;
            p.put(b.clone())
                .await
                .map_err(|e| anyhow::anyhow!("put {}: {e}", p.key_expr()))?;
        }
    }
}

/// What the raw subscriber measured.
#[derive(Debug, Serialize)]
struct RawResult {
    keys: usize,
    secs: f64,
    received: u64,
    lost: u64,
    msg_per_s: f64,
    lost_pct: f64,
    p50_ms: f64,
    p99_ms: f64,
    bytes_per_msg: f64,
}

#[derive(Default)]
struct Counts {
    last: HashMap<String, u64>,
    fresh: Vec<String>,
    received: u64,
    lost: u64,
    bytes: u64,
}

pub async fn subscribe(args: &RawSubArgs, zenoh: &ZenohArgs) -> anyhow::Result<()> {
    let session = meshlink::open_session(zenoh).await?;
    let counts = Arc::new(Mutex::new(Counts::default()));
    let hist = Arc::new(Mutex::new(
        Histogram::<u64>::new_with_bounds(1, 120_000_000, 3)
            .map_err(|e| anyhow::anyhow!("histogram: {e}"))?,
    ));
    let callback = move |c: Arc<Mutex<Counts>>, h: Arc<Mutex<Histogram<u64>>>| {
        move |sample: zenoh::sample::Sample| {
            let now = protocol::time::now_ns();
            let payload = sample.payload().to_bytes();
            let (Ok(seq), Ok(stamp)) = (
                <[u8; 8]>::try_from(payload.get(..8).unwrap_or_default()),
                <[u8; 8]>::try_from(payload.get(8..16).unwrap_or_default()),
            ) else {
                return;
            };
            let (seq, stamp) = (u64::from_le_bytes(seq), u64::from_le_bytes(stamp));
            let mut c = c.lock();
            let key = sample.key_expr().as_str();
            let gap = if let Some(last) = c.last.get_mut(key) {
                let gap = seq.saturating_sub(*last + 1);
                *last = seq;
                gap
            } else {
                c.last.insert(key.to_owned(), seq);
                c.fresh.push(key.to_owned());
                0
            };
            c.received += 1;
            c.lost += gap;
            c.bytes += payload.len() as u64;
            drop(c);
            h.lock()
                .saturating_record((now.saturating_sub(stamp) / 1000).max(1));
        }
    };
    let mut keys = Vec::new();
    for site in &args.per_robot_sites {
        for i in 1..=args.per_robot_count {
            if args.exact_keys {
                keys.extend(
                    STREAMS
                        .iter()
                        .map(|(s, _)| format!("fleet/{site}-{i}/telemetry/{s}")),
                );
            } else {
                keys.push(format!("fleet/{site}-{i}/telemetry/*"));
            }
        }
    }
    if keys.is_empty() {
        keys.push(args.key.clone());
    }
    let mut subs = Vec::with_capacity(keys.len());
    for (i, key) in keys.iter().enumerate() {
        subs.push(
            session
                .declare_subscriber(key.clone())
                .callback(callback(Arc::clone(&counts), Arc::clone(&hist)))
                .await
                .map_err(|e| anyhow::anyhow!("subscribing to {key}: {e}"))?,
        );
        if (i + 1) % 100 == 0 {
            tokio::time::sleep(Duration::from_millis(10)).await;
        }
    }
    let start = Instant::now();
    let mut declared = Vec::new();
    while counts.lock().last.len() < args.keys {
        if args.declare_keys {
            let fresh = std::mem::take(&mut counts.lock().fresh);
            for k in fresh {
                declared.push(
                    session
                        .declare_keyexpr(k.clone())
                        .await
                        .map_err(|e| anyhow::anyhow!("declare {k}: {e}"))?,
                );
            }
        }
        anyhow::ensure!(
            start.elapsed().as_secs_f64() < args.timeout_s,
            "after {} s: {} of {} keys seen",
            args.timeout_s,
            counts.lock().last.len(),
            args.keys
        );
        tokio::time::sleep(Duration::from_millis(100)).await;
    }
    if args.declare_keys {
        println!("declared {} key expressions", declared.len());
    }
    tokio::time::sleep(Duration::from_secs(2)).await;
    {
        let mut c = counts.lock();
        (c.received, c.lost, c.bytes) = (0, 0, 0);
        hist.lock().reset();
    }
    println!(
        "measuring {} keys for {} s",
        counts.lock().last.len(),
        args.secs
    );
    let t0 = Instant::now();
    tokio::time::sleep(Duration::from_secs_f64(args.secs)).await;
    let secs = t0.elapsed().as_secs_f64();
    let c = counts.lock();
    let h = hist.lock();
    let r = RawResult {
        keys: c.last.len(),
        secs,
        received: c.received,
        lost: c.lost,
        msg_per_s: c.received as f64 / secs,
        lost_pct: 100.0 * c.lost as f64 / (c.received + c.lost).max(1) as f64,
        p50_ms: h.value_at_quantile(0.5) as f64 / 1000.0,
        p99_ms: h.value_at_quantile(0.99) as f64 / 1000.0,
        bytes_per_msg: c.bytes as f64 / c.received.max(1) as f64,
    };
    println!("{}", serde_json::to_string(&r)?);
    Ok(())
}
