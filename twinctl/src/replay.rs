//! `twinctl replay <file.mcap>`: republishes a recording's telemetry into the mesh under the
//! robots' keys, at the recorded pace (or `--speed` times it), so that twin-core and every
//! other subscriber see the recorded run as if live (seed 000's production playback).
//!
//! Every replayed sample carries the replay attachment (`protocol::keys::REPLAY_ATTACHMENT`):
//! the twin marks the robot `replayed` and sends it nothing. Only telemetry
//! (`fleet/<robot>/telemetry/<stream>`) is replayed; recorded commands, twin messages and
//! announcements are skipped, so nothing replayed ever reaches a robot as a command.

use std::collections::BTreeSet;
use std::time::{Duration, Instant};

use anyhow::{bail, Context};
use protocol::keys::{self, ParsedKey};

use crate::Ctx;

/// `twinctl replay`
#[derive(Debug, clap::Args)]
pub struct ReplayArgs {
    /// The MCAP recording (a file written by `twin-core --record`; a file cut short by a
    /// crash replays up to its last complete chunk).
    file: std::path::PathBuf,
    /// Playback speed (2: twice as fast).
    #[arg(long, default_value_t = 1.0)]
    speed: f64,
    /// Start again at the end, until Ctrl-C.
    #[arg(long = "loop")]
    repeat: bool,
}

/// A recording's telemetry (log time, key, payload) and the count of other messages.
type Telemetry = (Vec<(u64, String, Vec<u8>)>, u64);

fn read_telemetry(file: &std::path::Path) -> anyhow::Result<Telemetry> {
    let bytes = std::fs::read(file).with_context(|| format!("reading {}", file.display()))?;
    // The telemetry, in log-time order.
    let mut messages: Vec<(u64, String, Vec<u8>)> = Vec::new();
    let mut skipped = 0u64;
    let stream = mcap::MessageStream::new(&bytes)
        .with_context(|| format!("{} is not an MCAP file", file.display()))?;
    for m in stream {
        let m = match m {
            Ok(m) => m,
            // A file whose writer died ends in a partial record: replay what is complete.
            Err(e) if !messages.is_empty() => {
                eprintln!("note: the recording ends early ({e}); replaying what precedes it");
                break;
            }
            Err(e) => return Err(e).context(format!("reading {}", file.display())),
        };
        if matches!(
            keys::parse(&m.channel.topic),
            Some(ParsedKey::Telemetry { .. })
        ) {
            messages.push((m.log_time, m.channel.topic.clone(), m.data.into_owned()));
        } else {
            skipped += 1;
        }
    }
    Ok((messages, skipped))
}

pub async fn replay(ctx: &Ctx, args: &ReplayArgs) -> anyhow::Result<()> {
    if !(args.speed.is_finite() && args.speed > 0.0) {
        bail!("--speed {} must be a positive number", args.speed);
    }
    let (mut messages, skipped) = read_telemetry(&args.file)?;
    if messages.is_empty() {
        bail!("{} holds no telemetry to replay", args.file.display());
    }
    messages.sort_by_key(|m| m.0);
    let robots: BTreeSet<&str> = messages
        .iter()
        .filter_map(|m| match keys::parse(&m.1) {
            Some(ParsedKey::Telemetry { robot, .. }) => Some(robot),
            _ => None,
        })
        .collect();
    let span_s = (messages[messages.len() - 1].0 - messages[0].0) as f64 / 1e9;
    eprintln!(
        "replaying {} telemetry messages of {} ({:.1} s recorded) at {}x; {} command/twin messages skipped: nothing replayed is sent as a command",
        messages.len(),
        robots.iter().copied().collect::<Vec<_>>().join(", "),
        span_s,
        args.speed,
        skipped
    );
    // Wait until the twin (or any subscriber) is reachable: a sample put before that would
    // reach nobody.
    let probe = ctx
        .session
        .declare_publisher(messages[0].1.clone())
        .await
        .map_err(|e| anyhow::anyhow!("declare publisher: {e}"))?;
    let deadline = Instant::now() + ctx.timeout.max(Duration::from_secs(2));
    while !probe
        .matching_status()
        .await
        .map_err(|e| anyhow::anyhow!("matching status: {e}"))?
        .matching()
    {
        if Instant::now() > deadline {
            bail!(
                "nobody subscribes to {}: is twin-core running and reachable?",
                messages[0].1
            );
        }
        tokio::time::sleep(Duration::from_millis(5)).await;
    }
    drop(probe);
    // The twin mirrors only announced robots: the replay announces each replayed robot for
    // as long as it runs (a live robot of the same id keeps its own agent's telemetry: the
    // twin refuses the replay's).
    let mut tokens = Vec::with_capacity(robots.len());
    for robot in &robots {
        tokens.push(
            ctx.session
                .liveliness()
                .declare_token(keys::alive(robot))
                .await
                .map_err(|e| anyhow::anyhow!("declare liveliness token of {robot}: {e}"))?,
        );
    }
    // Declarations travel at Zenoh's control priority, ahead of the samples that follow.
    let mut rounds = 0u64;
    loop {
        let start = Instant::now();
        let t0 = messages[0].0;
        for (t, key, payload) in &messages {
            let due = Duration::from_secs_f64((t - t0) as f64 / 1e9 / args.speed);
            if let Some(wait) = due.checked_sub(start.elapsed()) {
                tokio::time::sleep(wait).await;
            }
            ctx.session
                .put(key.as_str(), payload.as_slice())
                .encoding(zenoh::bytes::Encoding::APPLICATION_JSON)
                .attachment(keys::REPLAY_ATTACHMENT)
                .congestion_control(zenoh::qos::CongestionControl::Block)
                .await
                .map_err(|e| anyhow::anyhow!("put {key}: {e}"))?;
        }
        rounds += 1;
        if !args.repeat {
            break;
        }
    }
    println!(
        "replayed {} telemetry messages of {} robot(s){}",
        messages.len(),
        robots.len(),
        if rounds > 1 {
            format!(", {rounds} times")
        } else {
            String::new()
        }
    );
    Ok(())
}
