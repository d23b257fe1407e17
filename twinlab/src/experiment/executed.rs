//! `twinctl experiment jetcobot-12 --execute`: seed 002's 12 sequential trials, each planned,
//! rehearsed and executed on the robot through `twin/<robot>/execute`, with the seed's Table 3
//! columns (planning, waypoints, execution, the two latencies, `T_tot`) and its sync accuracy.

use std::time::Duration;

use anyhow::Context;
use meshlink::query::call;
use protocol::keys;
use protocol::messages::twin::{ExecuteReply, ExecuteRequest, PlanGoal, PlanOptionsDoc};
use serde_json::json;

use super::{mean_std, pearson, Experiment};
use crate::{table, Ctx};

async fn execute(ctx: &Ctx, robot: &str, goal: &[f64], seed: u64) -> anyhow::Result<ExecuteReply> {
    let request = ExecuteRequest {
        goal: Some(PlanGoal {
            joints: Some(goal.to_vec()),
            pose: None,
        }),
        trajectory: None,
        force: false,
        options: PlanOptionsDoc {
            seed: Some(seed),
            time_budget_ms: None,
        },
    };
    let timeout = ctx.timeout + Duration::from_secs(60);
    Ok(
        call::<_, ExecuteReply>(&ctx.session, &keys::twin_execute(robot), &request, timeout)
            .await?,
    )
}

pub async fn run(ctx: &Ctx, exp: &Experiment, robot: &str, seed: u64) -> anyhow::Result<()> {
    // Bring the robot to the experiment's start first (not a trial).
    let setup = execute(ctx, robot, &exp.start, seed)
        .await
        .with_context(|| format!("moving `{robot}` to the experiment's start"))?;
    if !setup.completed {
        anyhow::bail!(
            "moving `{robot}` to the start did not complete: {}",
            setup.aborted.unwrap_or_default()
        );
    }
    let (trials, cols) = run_trials(ctx, exp, robot, seed).await;
    let summary = summarize(&trials, &cols);
    let sf = &exp.seed_figures;
    let seed_doc = json!({
        "planning_time_ms": {"mean": sf.planning_time_s[0] * 1e3, "std": sf.planning_time_s[1] * 1e3},
        "waypoints": {"mean": sf.waypoints[0], "std": sf.waypoints[1]},
        "robot_execution_s": sf.robot_execution_s, "twin_to_planner_ms": 34.8,
        "robot_to_planner_ms": 109.3, "total_s": sf.total_s,
        "pearson_waypoints_total": 0.90, "sync_error_deg": 2.0,
    });
    if ctx.json {
        println!(
            "{}",
            json!({"trials": trials, "summary": summary, "seed": seed_doc})
        );
        return Ok(());
    }
    print_tables(&trials, &summary, sf);
    Ok(())
}

/// Runs the trials: their documents and the Table 3 columns.
async fn run_trials(
    ctx: &Ctx,
    exp: &Experiment,
    robot: &str,
    seed: u64,
) -> (Vec<serde_json::Value>, [Vec<f64>; 8]) {
    let mut trials = Vec::new();
    let mut cols: [Vec<f64>; 8] = Default::default();
    for t in &exp.trials {
        match execute(ctx, robot, &t.goal_joints, seed).await {
            Ok(r) if r.completed => {
                let p = r.plan.clone().unwrap_or_else(missing_plan);
                let l = &r.latency_ms;
                let values = [
                    l.planning_ms,
                    p.waypoints as f64,
                    l.edge_execution_ms / 1e3,
                    l.twin_to_edge_ms,
                    l.edge_to_twin_ms,
                    l.total_ms / 1e3,
                    r.sync_error_deg,
                    r.sync_error_uncompensated_deg,
                ];
                for (c, v) in cols.iter_mut().zip(values) {
                    c.push(v);
                }
                trials.push(json!({
                    "name": t.name, "success": true, "trajectory_id": r.trajectory_id,
                    "planning_time_ms": l.planning_ms, "waypoints": p.waypoints,
                    "duration_s": p.duration_s, "rehearsal_ms": l.rehearsal_ms,
                    "twin_to_edge_ms": l.twin_to_edge_ms, "edge_execution_s": l.edge_execution_ms / 1e3,
                    "edge_to_twin_ms": l.edge_to_twin_ms, "total_s": l.total_ms / 1e3,
                    "sync_error_deg": r.sync_error_deg,
                    "sync_error_uncompensated_deg": r.sync_error_uncompensated_deg,
                    "deviation_rms_rad": r.deviation.rms, "final_error_rad": r.final_error_rad,
                }));
            }
            Ok(r) => trials.push(json!({"name": t.name, "success": false,
                "error": r.aborted.unwrap_or_else(|| "not completed".into())})),
            Err(e) => {
                trials.push(json!({"name": t.name, "success": false, "error": format!("{e:#}")}));
            }
        }
    }
    (trials, cols)
}

/// Mean, standard deviation and maximum of every column, the Pearson correlation.
fn summarize(
    trials: &[serde_json::Value],
    cols: &[Vec<f64>; 8],
) -> serde_json::Map<String, serde_json::Value> {
    let names = [
        "planning_time_ms",
        "waypoints",
        "edge_execution_s",
        "twin_to_edge_ms",
        "edge_to_twin_ms",
        "total_s",
        "sync_error_deg",
        "sync_error_uncompensated_deg",
    ];
    let mut summary = serde_json::Map::new();
    for (n, c) in names.iter().zip(cols) {
        let (m, s) = mean_std(c);
        let max = c.iter().copied().fold(f64::NAN, f64::max);
        summary.insert((*n).into(), json!({"mean": m, "std": s, "max": max}));
    }
    let ok = trials.iter().filter(|t| t["success"] == true).count();
    summary.insert("succeeded".into(), json!(ok));
    summary.insert("trials".into(), json!(trials.len()));
    summary.insert(
        "pearson_waypoints_total".into(),
        json!(pearson(&cols[1], &cols[5])),
    );
    summary
}

fn print_tables(
    trials: &[serde_json::Value],
    summary: &serde_json::Map<String, serde_json::Value>,
    sf: &super::SeedFigures,
) {
    let ok = summary["succeeded"].as_u64().unwrap_or(0);
    let mut t = table(&[
        "trial",
        "ok",
        "plan ms",
        "waypoints",
        "exec s",
        "twin->edge ms",
        "edge->twin ms",
        "T_tot s",
        "sync deg",
    ]);
    for tr in trials {
        let f = |k: &str, d: usize| {
            tr[k]
                .as_f64()
                .map_or("-".to_owned(), |v| format!("{v:.d$}"))
        };
        t.add_row(vec![
            tr["name"].as_str().unwrap_or("?").to_owned(),
            super::trial_ok(tr).to_owned(),
            f("planning_time_ms", 3),
            tr["waypoints"].to_string(),
            f("edge_execution_s", 2),
            f("twin_to_edge_ms", 2),
            f("edge_to_twin_ms", 2),
            f("total_s", 2),
            f("sync_error_deg", 3),
        ]);
    }
    println!("{t}");
    print_summary(summary, sf, ok, trials.len());
}

fn print_summary(
    summary: &serde_json::Map<String, serde_json::Value>,
    sf: &super::SeedFigures,
    ok: u64,
    n: usize,
) {
    let g = |k: &str| {
        let m = summary[k]["mean"].as_f64().unwrap_or(f64::NAN);
        let s = summary[k]["std"].as_f64().unwrap_or(f64::NAN);
        (m, s)
    };
    let mut s = table(&["Table 3 column", "seed 002", "twinmesh (mean +- std)"]);
    let row =
        |s: &mut comfy_table::Table, name: &str, seed: String, (m, sd): (f64, f64), d: usize| {
            s.add_row(vec![name.to_owned(), seed, format!("{m:.d$} +- {sd:.d$}")]);
        };
    row(
        &mut s,
        "planning time, ms",
        format!(
            "{:.1} +- {:.1}",
            sf.planning_time_s[0] * 1e3,
            sf.planning_time_s[1] * 1e3
        ),
        g("planning_time_ms"),
        3,
    );
    row(
        &mut s,
        "waypoints",
        format!("{:.1} +- {:.1}", sf.waypoints[0], sf.waypoints[1]),
        g("waypoints"),
        1,
    );
    row(
        &mut s,
        "robot execution, s",
        format!("{:.2}", sf.robot_execution_s),
        g("edge_execution_s"),
        2,
    );
    row(
        &mut s,
        "twin -> robot latency, ms",
        "34.8 (twin -> planner)".into(),
        g("twin_to_edge_ms"),
        2,
    );
    row(
        &mut s,
        "robot -> twin latency, ms",
        "109.3 (robot -> planner)".into(),
        g("edge_to_twin_ms"),
        2,
    );
    row(
        &mut s,
        "T_tot, s",
        format!("{:.2}", sf.total_s),
        g("total_s"),
        2,
    );
    row(
        &mut s,
        "sync error eq. 4 (latency-compensated), deg",
        "within +-2.0".into(),
        g("sync_error_deg"),
        3,
    );
    row(
        &mut s,
        "sync error without compensation, deg",
        "-".into(),
        g("sync_error_uncompensated_deg"),
        3,
    );
    s.add_row(vec![
        "Pearson r(waypoints, T_tot)".into(),
        "0.90".into(),
        format!(
            "{:.2}",
            summary["pearson_waypoints_total"]
                .as_f64()
                .unwrap_or(f64::NAN)
        ),
    ]);
    s.add_row(vec![
        "trials succeeded".into(),
        "12 / 12".into(),
        format!("{ok} / {n}"),
    ]);
    println!("{s}");
}

fn missing_plan() -> protocol::messages::twin::PlanStats {
    // The twin plans every goal request; a reply without plan stats means a given trajectory,
    // which this experiment never sends.
    protocol::messages::twin::PlanStats {
        planning_time_ms: f64::NAN,
        post_time_ms: f64::NAN,
        check_time_ms: f64::NAN,
        waypoints_raw: 0,
        waypoints: 0,
        path_length: f64::NAN,
        duration_s: f64::NAN,
    }
}
