//! `robots`, `state`, `watch`: reading the twin.

use std::fmt::Write as _;

use std::time::Duration;

use anyhow::{bail, Context};
use meshlink::query::{self, Reply};
use protocol::keys;
use protocol::messages::twin::TwinState;

use crate::render;
use crate::Ctx;

/// `twinctl robots`
#[derive(Debug, clap::Args)]
pub struct RobotsArgs {
    /// Only robots of this kind.
    #[arg(long, value_parser = meshlink::args::choices(
        protocol::RobotKind::ALL.map(protocol::RobotKind::as_str),
        |s| s.parse::<protocol::RobotKind>().map_err(|e| e.to_string()),
    ))]
    kind: Option<protocol::RobotKind>,
    /// Only robots that are online.
    #[arg(long)]
    online: bool,
}

/// Gets the state of every robot (one reply per robot), reporting undecodable replies.
pub async fn all_states(ctx: &Ctx, parameters: &str) -> anyhow::Result<Vec<TwinState>> {
    let selector = if parameters.is_empty() {
        keys::TWIN_STATE_ALL.to_owned()
    } else {
        format!("{}?{parameters}", keys::TWIN_STATE_ALL)
    };
    let mut states = Vec::new();
    for r in query::get::<TwinState>(&ctx.session, &selector, ctx.timeout).await? {
        match r {
            Reply::Doc { doc, .. } => states.push(doc),
            Reply::Error(e) => bail!("{}: {}", e.code, e.message),
            Reply::Undecodable { key, error } => eprintln!("warning: reply on {key}: {error}"),
        }
    }
    states.sort_by(|a, b| a.robot.cmp(&b.robot));
    states.dedup_by(|a, b| a.robot == b.robot);
    Ok(states)
}

/// Gets one robot's state, with the twin's error if it does not know the robot.
pub async fn one_state(ctx: &Ctx, robot: &str) -> anyhow::Result<TwinState> {
    protocol::keys::validate_robot_id(robot)?;
    query::get_one::<TwinState>(&ctx.session, &keys::twin_state(robot), ctx.timeout)
        .await
        .with_context(|| format!("getting the state of `{robot}`"))
}

pub async fn robots(ctx: &Ctx, args: &RobotsArgs) -> anyhow::Result<()> {
    let mut params = Vec::new();
    if let Some(k) = args.kind {
        params.push(format!("kind={k}"));
    }
    if args.online {
        params.push("online=true".into());
    }
    let states = all_states(ctx, &params.join(";")).await?;
    if ctx.json {
        for s in &states {
            println!("{}", String::from_utf8_lossy(&protocol::encode(s)?));
        }
        return Ok(());
    }
    if states.is_empty() {
        println!("no robots mirrored (is an edge-agent connected to the twin?)");
        return Ok(());
    }
    let mut t = render::table(&render::ROBOT_COLUMNS);
    for s in &states {
        t.add_row(render::robot_row(s));
    }
    println!("{t}");
    println!(
        "{} robots, {} online",
        states.len(),
        states.iter().filter(|s| s.online).count()
    );
    Ok(())
}

pub async fn state(ctx: &Ctx, robot: &str) -> anyhow::Result<()> {
    let s = one_state(ctx, robot).await?;
    if ctx.json {
        println!("{}", String::from_utf8_lossy(&protocol::encode(&s)?));
    } else {
        print!("{}", render::state_text(&s));
    }
    Ok(())
}

/// `twinctl watch`
#[derive(Debug, clap::Args)]
pub struct WatchArgs {
    /// Robot id.
    robot: String,
    /// Refresh rate, Hz.
    #[arg(long, default_value_t = 5.0)]
    rate_hz: f64,
    /// Stop after this many updates (default: until Ctrl-C).
    #[arg(long)]
    count: Option<u64>,
}

pub async fn watch(ctx: &Ctx, args: &WatchArgs) -> anyhow::Result<()> {
    if !(args.rate_hz > 0.0 && args.rate_hz <= 100.0) {
        bail!("--rate-hz {} must be in (0, 100]", args.rate_hz);
    }
    let mut interval = tokio::time::interval(Duration::from_secs_f64(1.0 / args.rate_hz));
    let mut n = 0;
    let ctrl_c = tokio::signal::ctrl_c();
    tokio::pin!(ctrl_c);
    loop {
        tokio::select! {
            _ = &mut ctrl_c => return Ok(()),
            _ = interval.tick() => {}
        }
        let s = one_state(ctx, &args.robot).await?;
        if ctx.json {
            println!("{}", String::from_utf8_lossy(&protocol::encode(&s)?));
        } else {
            let joints: Vec<String> = s
                .joints
                .position
                .iter()
                .enumerate()
                .map(|(i, v)| render::joint_value(&s, i, *v))
                .collect();
            let mut line = format!(
                "{} {} online={} age={:.0}ms latency={:.2}ms joints=[{}]",
                s.robot,
                s.kind,
                s.online,
                render::age_ms(&s),
                s.latency_ms,
                joints.join(" ")
            );
            if let Some(p) = &s.pose {
                let _ = write!(
                    line,
                    " pose=({:.3}, {:.3}, {:.1}°)",
                    p.x,
                    p.y,
                    p.heading.to_degrees()
                );
            }
            if let Some(g) = &s.gripper {
                let _ = write!(line, " gripper={:.1}% {:.1}mA", g.opening_pct, g.current_ma);
            }
            if let Some(st) = &s.status {
                if st.estop {
                    line.push_str(" E-STOP");
                }
                if let Some(t) = &st.trajectory {
                    let _ = write!(
                        line,
                        " traj={} {:?} {:.0}%",
                        t.id,
                        t.phase,
                        t.progress * 100.0
                    );
                }
            }
            println!("{line}");
        }
        n += 1;
        if args.count.is_some_and(|c| n >= c) {
            return Ok(());
        }
    }
}

/// `twinctl history`
#[derive(Debug, clap::Args)]
pub struct HistoryArgs {
    /// Robot id.
    robot: String,
    /// Stream.
    #[arg(value_parser = meshlink::args::choices(
        protocol::messages::telemetry::Stream::ALL.map(protocol::messages::telemetry::Stream::as_str),
        |s| protocol::messages::telemetry::Stream::parse(s).ok_or_else(|| format!("unknown stream `{s}`")),
    ))]
    stream: protocol::messages::telemetry::Stream,
    /// How far back: a number and a unit (`ms`, `s`, `m`, `h`, `d`), e.g. `10m`.
    #[arg(long, default_value = "1m")]
    since: String,
    /// Up to how long ago (default: now), same syntax.
    #[arg(long)]
    until: Option<String>,
}

fn time_offset(s: &str) -> anyhow::Result<String> {
    let unit_at = s
        .find(|c: char| c.is_ascii_alphabetic())
        .ok_or_else(|| anyhow::anyhow!("`{s}` needs a unit: ms, s, m, h or d (e.g. 10m)"))?;
    let (n, unit) = s.split_at(unit_at);
    let n: f64 = n
        .parse()
        .map_err(|_| anyhow::anyhow!("`{s}`: `{n}` is not a number (e.g. 10m)"))?;
    if !(n.is_finite() && n >= 0.0 && matches!(unit, "ms" | "s" | "m" | "h" | "d")) {
        bail!("`{s}`: use a non-negative number and one of ms, s, m, h, d (e.g. 10m)");
    }
    Ok(format!("now(-{n}{unit})"))
}

pub async fn history(ctx: &Ctx, args: &HistoryArgs) -> anyhow::Result<()> {
    let stream = args.stream;
    let until = args.until.as_deref().map(time_offset).transpose()?;
    let selector = format!(
        "{}?_time=[{}..{}]",
        protocol::keys::twin_history(&args.robot, stream),
        time_offset(&args.since)?,
        until.unwrap_or_default()
    );
    let started = std::time::Instant::now();
    let replies = ctx
        .session
        .get(&selector)
        .consolidation(zenoh::query::ConsolidationMode::None)
        .timeout(ctx.timeout)
        .await
        .map_err(|e| anyhow::anyhow!("get {selector}: {e}"))?;
    let mut stamps = Vec::new();
    let mut any_reply = false;
    while let Ok(reply) = replies.recv_async().await {
        any_reply = true;
        match reply.result() {
            Ok(sample) => {
                let bytes = sample.payload().to_bytes();
                if ctx.json {
                    println!("{}", String::from_utf8_lossy(&bytes));
                }
                let stamp = serde_json::from_slice::<serde_json::Value>(&bytes)
                    .ok()
                    .and_then(|v| v["header"]["stamp_ns"].as_u64());
                stamps.extend(stamp);
            }
            Err(e) => {
                let text = String::from_utf8_lossy(&e.payload().to_bytes()).into_owned();
                match protocol::decode::<protocol::messages::twin::ErrorReply>(text.as_bytes()) {
                    Ok(err) => bail!("{}: {}", err.code, err.message),
                    Err(_) => bail!("error reply: {text}"),
                }
            }
        }
    }
    if !any_reply {
        bail!("no reply to {selector}: is twin-core running with --record <dir>?");
    }
    if !ctx.json {
        let span = match (stamps.first(), stamps.last()) {
            (Some(a), Some(b)) => {
                format!(", {:.1} s of telemetry", b.saturating_sub(*a) as f64 / 1e9)
            }
            _ => String::new(),
        };
        println!(
            "{} samples of {}{span} (query answered in {:.0} ms)",
            stamps.len(),
            protocol::keys::telemetry(&args.robot, stream),
            started.elapsed().as_secs_f64() * 1e3
        );
    }
    Ok(())
}
