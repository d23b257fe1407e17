//! `twinctl teleop <jackal>`: physical-to-virtual control. Velocity commands from the keyboard
//! (or a script, for tests and repeatable runs) go to the robot at a fixed rate; the twin
//! measures the latency from each command's emission to the mirror holding the first drive
//! telemetry that has it in effect (the robot echoes the command stamp), and this command
//! prints those latencies at the end: seed 001's real-controls-virtual test.
//!
//! Keys: `w`/`s` (or up/down) speed up/down by 0.1 m/s, `a`/`d` (or left/right) turn rate by
//! 0.2 rad/s, space stops, `q` or Esc quits.
//!
//! The twists go through the twin's `twin/<robot>/twist` service (which checks and forwards
//! each, keeping its stamp, so the latency still counts from twinctl's emission); `--direct`
//! puts them on the robot's key instead (the `maintenance` identity on a secured mesh).

use std::io::IsTerminal;
use std::path::PathBuf;
use std::time::Duration;

use anyhow::{bail, Context};
use meshlink::publish::TwistStream;
use meshlink::query::get_one;
use protocol::keys;
use protocol::messages::command::{CommandHeader, CommandKind, TwistCommand};
use protocol::messages::control::CommandReply;
use protocol::messages::twin::TwinState;
use serde_json::json;

use crate::{render, Ctx};

/// `twinctl teleop`
#[derive(Debug, clap::Args)]
pub struct TeleopArgs {
    /// Robot id (a jackal).
    robot: String,
    /// Drive from a script instead of the keyboard: lines of `<duration_s> <linear_m_s>
    /// <angular_rad_s>`, `#` starts a comment.
    #[arg(long)]
    script: Option<PathBuf>,
    /// Command rate, Hz.
    #[arg(long, default_value_t = 20.0)]
    rate_hz: f64,
    #[command(flatten)]
    direct: crate::control::Direct,
}

/// Where the twists go: through the twin's twist service, or straight to the robot.
enum Twists {
    Twin {
        key: String,
        hold_s: f64,
        timeout: Duration,
    },
    Direct(Box<TwistStream>),
}

impl Twists {
    async fn open(ctx: &Ctx, robot: &str, hold_s: f64, direct: bool) -> anyhow::Result<Self> {
        if direct {
            let issuer = crate::control::Direct::warn_direct("teleop", robot);
            return Ok(Self::Direct(Box::new(
                TwistStream::open(&ctx.session, robot, issuer, hold_s, ctx.timeout).await?,
            )));
        }
        let key = keys::twin_command(robot, CommandKind::Twist);
        meshlink::query::wait_matched(&ctx.session, &key, ctx.timeout)
            .await
            .with_context(|| format!("no twin answers {key} (--direct sends to the robot)"))?;
        let twists = Self::Twin {
            key,
            hold_s,
            timeout: ctx.timeout,
        };
        twists.send(ctx, 0.0, 0.0).await?;
        Ok(twists)
    }

    async fn send(&self, ctx: &Ctx, linear: f64, angular: f64) -> anyhow::Result<()> {
        match self {
            Self::Direct(stream) => Ok(stream.send(linear, angular).await?),
            Self::Twin {
                key,
                hold_s,
                timeout,
            } => {
                let doc = TwistCommand {
                    header: CommandHeader::now("twinctl-teleop"),
                    linear,
                    angular,
                    timeout_s: *hold_s,
                };
                let _: CommandReply = meshlink::query::call(&ctx.session, key, &doc, *timeout)
                    .await
                    .with_context(|| format!("twist through the twin ({key})"))?;
                Ok(())
            }
        }
    }
}

/// One step of a script.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Step {
    duration_s: f64,
    linear: f64,
    angular: f64,
}

fn parse_script(text: &str, path: &str) -> anyhow::Result<Vec<Step>> {
    let mut steps = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let line = line.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let v: Vec<&str> = line.split_whitespace().collect();
        let parse = |i: usize, what: &str| -> anyhow::Result<f64> {
            let s = v.get(i).with_context(|| {
                format!("{path}:{}: missing {what} (a line is `<duration_s> <linear_m_s> <angular_rad_s>`)", n + 1)
            })?;
            let x: f64 = s
                .parse()
                .with_context(|| format!("{path}:{}: {what} `{s}` is not a number", n + 1))?;
            if !x.is_finite() {
                bail!("{path}:{}: {what} must be finite", n + 1);
            }
            Ok(x)
        };
        if v.len() > 3 {
            bail!("{path}:{}: {} values, a line has 3", n + 1, v.len());
        }
        let step = Step {
            duration_s: parse(0, "duration_s")?,
            linear: parse(1, "linear_m_s")?,
            angular: parse(2, "angular_rad_s")?,
        };
        if step.duration_s <= 0.0 {
            bail!("{path}:{}: duration_s must be positive", n + 1);
        }
        steps.push(step);
    }
    if steps.is_empty() {
        bail!("{path}: the script has no steps");
    }
    Ok(steps)
}

/// Where the keyboard or the script wants to go.
enum Input {
    Script {
        steps: Vec<Step>,
        started: tokio::time::Instant,
    },
    Keyboard {
        linear: f64,
        angular: f64,
    },
}

impl Input {
    /// The twist to send now; `None` to stop.
    fn poll(&mut self) -> anyhow::Result<Option<(f64, f64)>> {
        match self {
            Input::Script { steps, started } => {
                let mut t = started.elapsed().as_secs_f64();
                for s in steps.iter() {
                    if t < s.duration_s {
                        return Ok(Some((s.linear, s.angular)));
                    }
                    t -= s.duration_s;
                }
                Ok(None)
            }
            Input::Keyboard { linear, angular } => {
                use crossterm::event::{self, Event, KeyCode};
                while event::poll(Duration::ZERO)? {
                    if let Event::Key(k) = event::read()? {
                        match k.code {
                            KeyCode::Char('w') | KeyCode::Up => *linear += 0.1,
                            KeyCode::Char('s') | KeyCode::Down => *linear -= 0.1,
                            KeyCode::Char('a') | KeyCode::Left => *angular += 0.2,
                            KeyCode::Char('d') | KeyCode::Right => *angular -= 0.2,
                            KeyCode::Char(' ') => (*linear, *angular) = (0.0, 0.0),
                            KeyCode::Char('q') | KeyCode::Esc => return Ok(None),
                            _ => {}
                        }
                        *linear = linear.clamp(-2.0, 2.0);
                        *angular = angular.clamp(-4.0, 4.0);
                    }
                }
                Ok(Some((*linear, *angular)))
            }
        }
    }
}

pub async fn run(ctx: &Ctx, args: &TeleopArgs) -> anyhow::Result<()> {
    keys::validate_robot_id(&args.robot)?;
    if !(args.rate_hz.is_finite() && args.rate_hz > 0.0 && args.rate_hz <= 200.0) {
        bail!("--rate-hz {} must be within (0, 200]", args.rate_hz);
    }
    let state_key = keys::twin_state(&args.robot);
    let first: TwinState = get_one(&ctx.session, &state_key, ctx.timeout)
        .await
        .with_context(|| format!("state of `{}`", args.robot))?;
    if !first.kind.description().is_mobile() {
        bail!(
            "`{}` is a {}: teleop drives mobile robots",
            args.robot,
            first.kind
        );
    }
    let mut input = if let Some(path) = &args.script {
        let text =
            std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
        Input::Script {
            steps: parse_script(&text, &path.display().to_string())?,
            started: tokio::time::Instant::now(),
        }
    } else {
        if !std::io::stdin().is_terminal() {
            bail!("teleop reads the keyboard of a terminal; without one, give --script");
        }
        crossterm::terminal::enable_raw_mode()?;
        eprint!(
            "teleop {}: w/s speed, a/d turn, space stop, q quit\r\n",
            args.robot
        );
        Input::Keyboard {
            linear: 0.0,
            angular: 0.0,
        }
    };
    let period = Duration::from_secs_f64(1.0 / args.rate_hz);
    let result = drive(
        ctx,
        (&args.robot, &state_key),
        &mut input,
        (period, args.direct.direct),
        first,
    )
    .await;
    if matches!(input, Input::Keyboard { .. }) {
        crossterm::terminal::disable_raw_mode()?;
    }
    let (latencies, sent) = result?;
    report(ctx, &args.robot, &latencies, sent)
}

/// Sends the input's twists until it stops; returns the twin's command-to-mirror latencies
/// (one per period in which the mirror saw a new command take effect) and the commands sent.
async fn drive(
    ctx: &Ctx,
    (robot, state_key): (&str, &str),
    input: &mut Input,
    (period, direct): (Duration, bool),
    first: TwinState,
) -> anyhow::Result<(Vec<f64>, u64)> {
    let hold = 3.0 * period.as_secs_f64();
    let publisher = Twists::open(ctx, robot, hold, direct).await?;
    let mut seen = first.command_latency.map_or(0, |l| l.count);
    let mut latencies = Vec::new();
    let mut sent = 0u64;
    let mut next = tokio::time::Instant::now();
    while let Some((v, w)) = input.poll()? {
        publisher.send(ctx, v, w).await?;
        sent += 1;
        next += period;
        tokio::time::sleep_until(next).await;
        if let Ok(st) = get_one::<TwinState>(&ctx.session, state_key, ctx.timeout).await {
            if let Some(l) = st.command_latency {
                if l.count > seen {
                    seen = l.count;
                    latencies.push(l.last_ms);
                }
            }
        }
    }
    publisher.send(ctx, 0.0, 0.0).await?;
    Ok((latencies, sent))
}

fn report(ctx: &Ctx, robot: &str, latencies: &[f64], sent: u64) -> anyhow::Result<()> {
    let n = latencies.len();
    let mean = latencies.iter().sum::<f64>() / n.max(1) as f64;
    let min = latencies.iter().copied().fold(f64::INFINITY, f64::min);
    let max = latencies.iter().copied().fold(0.0, f64::max);
    let std = if n > 1 {
        (latencies.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt()
    } else {
        0.0
    };
    if ctx.json {
        println!(
            "{}",
            json!({"robot": robot, "commands_sent": sent, "latency_samples": n,
                "command_to_mirror_ms": {"mean": mean, "min": min, "max": max, "std": std},
                "seed": {"mean": 162.0, "min": 98.0, "source": "seed 001 Table 5, manual -> virtual"}})
        );
    } else {
        let mut t = render::table(&[
            "command -> mirror",
            "seed 001 (manual -> virtual)",
            "twinmesh",
        ]);
        t.add_row(vec!["mean ms".into(), "162".into(), format!("{mean:.1}")]);
        t.add_row(vec!["min ms".into(), "98".into(), format!("{min:.1}")]);
        t.add_row(vec!["max ms".into(), "-".into(), format!("{max:.1}")]);
        t.add_row(vec!["std ms".into(), "-".into(), format!("{std:.1}")]);
        t.add_row(vec![
            "samples".into(),
            "-".into(),
            format!("{n} of {sent} commands"),
        ]);
        println!("{t}");
    }
    if n == 0 {
        bail!("the twin saw none of the {sent} commands take effect on `{robot}`");
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scripts_parse_and_bad_lines_are_named() {
        let s = parse_script("# go\n1.0 0.5 0\n\n0.5 0 1.0 # turn\n", "s.txt").unwrap();
        assert_eq!(s.len(), 2);
        assert!((s[1].angular - 1.0).abs() < 1e-12);
        let e = parse_script("1 0.5\n", "s.txt").unwrap_err().to_string();
        assert!(e.contains("s.txt:1") && e.contains("angular_rad_s"), "{e}");
        let e = parse_script("1 x 0\n", "s.txt").unwrap_err().to_string();
        assert!(e.contains("linear_m_s `x`"), "{e}");
        assert!(parse_script("# nothing\n", "s.txt").is_err());
    }
}
