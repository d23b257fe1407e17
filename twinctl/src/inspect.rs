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
    #[arg(long)]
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
