//! `twinctl experiment <name>`: the seeds' experiments through the real mesh, each printing the
//! seed's table shape next to our figures (`--json` too).
//!
//! * `jetcobot-12`: seed 002's 12 sequential trials A-L through the twin's plan service (with
//!   `--execute`: through its execute service, rehearsed and run on the robot, with the sync
//!   error and the latency decomposition per trial);
//! * `jackal-infinity`, `jackal-a-b`: seed 001's synchronisation and virtual-controls-real
//!   tests (`experiment::jackal`).

mod executed;
mod jackal;

use anyhow::{bail, Context};
use meshlink::query::{call, Reply};
use protocol::keys;
use protocol::messages::twin::{PlanGoal, PlanOptionsDoc, PlanReply, PlanRequest, TwinState};
use serde::Deserialize;

use crate::table;
use crate::Ctx;

/// `twinctl experiment`
#[derive(Debug, clap::Args)]
pub struct ExperimentArgs {
    /// Experiment: `jetcobot-12` (deploy/experiments/jetcobot-12.json), `jackal-infinity`,
    /// `jackal-a-b`.
    name: String,
    /// Robot (default: the first mirrored robot of the experiment's kind).
    #[arg(long)]
    robot: Option<String>,
    /// Planner seed.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// `jetcobot-12`: execute every trial on the robot (rehearsed first), not only plan it.
    #[arg(long)]
    execute: bool,
    /// `jackal-infinity`: how long to drive, s (seed 001: 200); `jackal-a-b`: time limit.
    #[arg(long, default_value_t = 200.0)]
    duration_s: f64,
    /// Where the PNG plots go.
    #[arg(long, default_value = "experiment-results")]
    out_dir: std::path::PathBuf,
}

#[derive(Debug, Deserialize)]
pub(crate) struct Trial {
    pub(crate) name: String,
    pub(crate) goal_joints: Vec<f64>,
}

#[derive(Debug, Deserialize)]
pub(crate) struct SeedFigures {
    pub(crate) planning_time_s: [f64; 2],
    pub(crate) waypoints: [f64; 2],
    pub(crate) robot_execution_s: f64,
    pub(crate) total_s: f64,
}

#[derive(Debug, Deserialize)]
pub(crate) struct Experiment {
    pub(crate) name: String,
    pub(crate) robot_kind: protocol::RobotKind,
    pub(crate) start: Vec<f64>,
    pub(crate) trials: Vec<Trial>,
    pub(crate) seed_figures: SeedFigures,
}

fn experiment(name: &str) -> anyhow::Result<Experiment> {
    let text = match name {
        "jetcobot-12" => include_str!("../../../deploy/experiments/jetcobot-12.json"),
        other => {
            bail!("unknown experiment `{other}`; known: jetcobot-12, jackal-infinity, jackal-a-b")
        }
    };
    serde_json::from_str(text).context("deploy/experiments/jetcobot-12.json")
}

pub(crate) fn mean_std(v: &[f64]) -> (f64, f64) {
    if v.is_empty() {
        return (f64::NAN, f64::NAN);
    }
    let n = v.len() as f64;
    let m = v.iter().sum::<f64>() / n;
    let var = if v.len() > 1 {
        v.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / (n - 1.0)
    } else {
        0.0
    };
    (m, var.sqrt())
}

pub(crate) fn pearson(x: &[f64], y: &[f64]) -> f64 {
    let (mx, _) = mean_std(x);
    let (my, _) = mean_std(y);
    let cov: f64 = x.iter().zip(y).map(|(a, b)| (a - mx) * (b - my)).sum();
    let sx: f64 = x.iter().map(|a| (a - mx) * (a - mx)).sum::<f64>().sqrt();
    let sy: f64 = y.iter().map(|b| (b - my) * (b - my)).sum::<f64>().sqrt();
    cov / (sx * sy)
}

async fn find_robot(
    ctx: &Ctx,
    kind: protocol::RobotKind,
    given: Option<&str>,
) -> anyhow::Result<String> {
    if let Some(r) = given {
        return Ok(r.to_owned());
    }
    let sel = format!("{}?kind={kind}", keys::TWIN_STATE_ALL);
    let mut ids: Vec<String> = meshlink::query::get::<TwinState>(&ctx.session, &sel, ctx.timeout)
        .await?
        .into_iter()
        .filter_map(|r| match r {
            Reply::Doc { doc, .. } => Some(doc.robot),
            _ => None,
        })
        .collect();
    ids.sort();
    ids.into_iter()
        .next()
        .with_context(|| format!("no {kind} is mirrored; start one or pass --robot"))
}

fn print_text(trials: &[serde_json::Value], sf: &SeedFigures, summary: &serde_json::Value) {
    let f = |path: &[&str]| {
        path.iter()
            .fold(summary, |v, k| &v[*k])
            .as_f64()
            .unwrap_or(f64::NAN)
    };
    let (pm, ps) = (
        f(&["planning_time_ms", "mean"]),
        f(&["planning_time_ms", "std"]),
    );
    let (wm, wsd) = (f(&["waypoints", "mean"]), f(&["waypoints", "std"]));
    let (dm, dsd) = (f(&["duration_s", "mean"]), f(&["duration_s", "std"]));
    let r = f(&["pearson_waypoints_duration"]);
    let ok = summary["succeeded"].as_u64().unwrap_or(0);
    let mut t = table(&["trial", "ok", "planning ms", "waypoints", "duration s"]);
    for tr in trials {
        t.add_row(vec![
            tr["name"].as_str().unwrap_or("?").to_owned(),
            trial_ok(tr).to_owned(),
            tr["planning_time_ms"]
                .as_f64()
                .map_or("-".into(), |v| format!("{v:.3}")),
            tr["waypoints"].to_string(),
            tr["duration_s"]
                .as_f64()
                .map_or("-".into(), |v| format!("{v:.3}")),
        ]);
    }
    println!("{t}");
    let mut s = table(&["Table 3 column", "seed 002", "twinmesh"]);
    s.add_row(vec![
        "planning time, ms (mean +- std)".into(),
        format!(
            "{:.1} +- {:.1}",
            sf.planning_time_s[0] * 1e3,
            sf.planning_time_s[1] * 1e3
        ),
        format!("{pm:.3} +- {ps:.3}"),
    ]);
    s.add_row(vec![
        "waypoints after post-processing".into(),
        format!("{:.1} +- {:.1}", sf.waypoints[0], sf.waypoints[1]),
        format!("{wm:.1} +- {wsd:.1}"),
    ]);
    s.add_row(vec![
        "nominal execution time, s".into(),
        format!("{:.2} (robot)", sf.robot_execution_s),
        format!("{dm:.2} +- {dsd:.2}"),
    ]);
    s.add_row(vec![
        "Pearson r(waypoints, time)".into(),
        "0.90 (vs T_tot)".into(),
        format!("{r:.2} (vs duration)"),
    ]);
    s.add_row(vec![
        "trials succeeded".into(),
        "12 / 12".into(),
        format!("{ok} / {}", trials.len()),
    ]);
    println!("{s}");
}

pub async fn run(ctx: &Ctx, args: &ExperimentArgs) -> anyhow::Result<()> {
    match args.name.as_str() {
        "jackal-infinity" => {
            let robot = find_robot(ctx, protocol::RobotKind::Jackal, args.robot.as_deref()).await?;
            return jackal::infinity(ctx, &robot, args.duration_s, &args.out_dir).await;
        }
        "jackal-a-b" => {
            let robot = find_robot(ctx, protocol::RobotKind::Jackal, args.robot.as_deref()).await?;
            return jackal::a_to_b(ctx, &robot, args.duration_s).await;
        }
        _ => {}
    }
    let exp = experiment(&args.name)?;
    let robot = find_robot(ctx, exp.robot_kind, args.robot.as_deref()).await?;
    if args.execute {
        return executed::run(ctx, &exp, &robot, args.seed).await;
    }
    let mut start = exp.start.clone();
    let mut trials = Vec::new();
    let (mut plan_ms, mut post_ms, mut wps, mut durs) = (vec![], vec![], vec![], vec![]);
    for t in &exp.trials {
        let request = PlanRequest {
            goal: PlanGoal {
                joints: Some(t.goal_joints.clone()),
                pose: None,
            },
            start: Some(start.clone()),
            options: PlanOptionsDoc {
                seed: Some(args.seed),
                time_budget_ms: None,
            },
        };
        let timeout = ctx.timeout + std::time::Duration::from_secs(2);
        match call::<_, PlanReply>(&ctx.session, &keys::twin_plan(&robot), &request, timeout).await
        {
            Ok(r) => {
                let s = &r.stats;
                plan_ms.push(s.planning_time_ms + s.post_time_ms);
                post_ms.push(s.post_time_ms);
                wps.push(s.waypoints as f64);
                durs.push(s.duration_s);
                trials.push(serde_json::json!({
                    "name": t.name, "success": true,
                    "planning_time_ms": s.planning_time_ms + s.post_time_ms,
                    "search_time_ms": s.planning_time_ms, "post_time_ms": s.post_time_ms,
                    "waypoints_raw": s.waypoints_raw, "waypoints": s.waypoints,
                    "path_length": s.path_length, "duration_s": s.duration_s,
                }));
                start.clone_from(&t.goal_joints);
            }
            Err(e) => trials.push(
                serde_json::json!({"name": t.name, "success": false, "error": e.to_string()}),
            ),
        }
    }
    let ok = trials.iter().filter(|t| t["success"] == true).count();
    let (pm, ps) = mean_std(&plan_ms);
    let (wm, wsd) = mean_std(&wps);
    let (dm, dsd) = mean_std(&durs);
    let r = pearson(&wps, &durs);
    let sf = &exp.seed_figures;
    let summary = serde_json::json!({
        "experiment": exp.name, "robot": robot, "trials": trials.len(), "succeeded": ok,
        "planning_time_ms": {"mean": pm, "std": ps,
            "min": plan_ms.iter().copied().fold(f64::INFINITY, f64::min),
            "max": plan_ms.iter().copied().fold(0.0, f64::max)},
        "post_time_ms": {"mean": mean_std(&post_ms).0},
        "waypoints": {"mean": wm, "std": wsd},
        "duration_s": {"mean": dm, "std": dsd},
        "pearson_waypoints_duration": r,
    });
    let seed = serde_json::json!({
        "planning_time_ms": {"mean": sf.planning_time_s[0] * 1e3, "std": sf.planning_time_s[1] * 1e3},
        "waypoints": {"mean": sf.waypoints[0], "std": sf.waypoints[1]},
        "robot_execution_s": sf.robot_execution_s, "total_s": sf.total_s,
    });
    if ctx.json {
        println!(
            "{}",
            serde_json::json!({"trials": trials, "summary": summary, "seed": seed})
        );
        return Ok(());
    }
    print_text(&trials, sf, &summary);
    println!("With --execute every trial is also rehearsed and run on the robot (sync error, latency decomposition, T_tot).");
    Ok(())
}

/// The "ok" cell of a trial row of seed 002's tables: `yes`, or `NO` for a failed trial.
fn trial_ok(trial: &serde_json::Value) -> &'static str {
    if trial["success"] == true {
        "yes"
    } else {
        "NO"
    }
}
