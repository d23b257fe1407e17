//! `twinctl wire`: the harness wiring task of seed 000 on a wiring robot (the twin's
//! `twin/<robot>/wire`), with the task's progress while it runs and a per-segment table.

use std::path::PathBuf;
use std::time::Duration;

use anyhow::{bail, Context};
use protocol::keys;
use protocol::messages::wiring::{TaskProgress, WireReport, WireRequest};

use crate::{render, Ctx};

/// `twinctl wire`
#[derive(Debug, clap::Args)]
pub struct WireArgs {
    /// The wiring robot.
    robot: String,
    /// The harness blueprint (TOML; e.g. deploy/blueprints/harness-a.toml).
    #[arg(long)]
    blueprint: PathBuf,
    /// Plan and rehearse only: nothing moves.
    #[arg(long)]
    rehearse_only: bool,
    /// Clamping margin below the gripper's damage current, mA.
    #[arg(long)]
    margin_ma: Option<f64>,
    /// Longest the task may take, s.
    #[arg(long, default_value_t = 600.0)]
    max_s: f64,
}

use twinlab::opt;

/// The per-segment table.
fn table(report: &WireReport) -> comfy_table::Table {
    let mut t = render::table(&[
        "segment",
        "pillars",
        "length m",
        "interruptions",
        "joint displacement rad / rail m",
        "naive: fixed rail",
        "naive: per point",
        "planning ms",
        "min clearance mm",
        "opening %",
        "max current mA",
        "duration s",
        "path deviation max / rms mm",
        "completed",
    ]);
    for s in &report.segments {
        let p = |i: usize| {
            s.policies.get(i).map_or_else(
                || "-".to_owned(),
                |f| {
                    format!(
                        "{} int., {:.2} rad / {:.3} m",
                        f.interruptions, f.arm_displacement_rad, f.rail_displacement_m
                    )
                },
            )
        };
        let ours = &s.policies[0];
        t.add_row(vec![
            s.id.clone(),
            s.pillars.to_string(),
            format!("{:.3}", s.length_m),
            format!(
                "{} ({:.1} %)",
                ours.interruptions,
                100.0 * ours.interruption_rate
            ),
            format!(
                "{:.2} / {:.3}",
                ours.arm_displacement_rad, ours.rail_displacement_m
            ),
            p(1),
            p(2),
            format!("{:.0}", s.planning_ms),
            opt(s.min_clearance_mm, 1),
            opt(s.opening_pct, 1),
            opt(s.max_current_ma, 1),
            opt(s.duration_s, 1),
            match (s.deviation_max_mm, s.deviation_rms_mm) {
                (Some(m), Some(r)) => format!("{m:.2} / {r:.2}"),
                _ => "-".into(),
            },
            if let Some(v) = &s.rehearsal_violation {
                format!("rehearsal failed: {v}")
            } else if report.rehearse_only {
                "rehearsed".into()
            } else {
                s.aborted.clone().unwrap_or_else(|| s.completed.to_string())
            },
        ]);
    }
    t
}

pub async fn wire(ctx: &Ctx, args: &WireArgs) -> anyhow::Result<()> {
    let text = std::fs::read_to_string(&args.blueprint)
        .with_context(|| format!("reading the blueprint {}", args.blueprint.display()))?;
    let request = WireRequest {
        blueprint_toml: text,
        rehearse_only: args.rehearse_only,
        margin_ma: args.margin_ma,
    };
    // Progress on stderr while the twin works (the answer comes when the task is over).
    let progress = if ctx.json {
        None
    } else {
        let sub = ctx
            .session
            .declare_subscriber(keys::twin_task(&args.robot))
            .callback(|s| {
                if let Ok(p) = protocol::decode::<TaskProgress>(&s.payload().to_bytes()) {
                    eprint!(
                        "\r{:>5.1} %  {} {} {}/{}  {:<8} {:<9} pillar {:<5} {:>6.1} s   ",
                        p.percent,
                        p.state,
                        p.segment,
                        p.segment_index + 1,
                        p.segments,
                        p.phase.as_deref().unwrap_or("-"),
                        p.rail
                            .map_or_else(|| "-".into(), |r| format!("{:.3} m", r.position_m)),
                        p.pillar.as_deref().unwrap_or("-"),
                        p.elapsed_s
                    );
                }
            })
            .await
            .map_err(|e| anyhow::anyhow!("subscribing to the task's progress: {e}"))?;
        Some(sub)
    };
    let report: Result<WireReport, _> = crate::service(
        ctx,
        &keys::twin_wire(&args.robot),
        &request,
        ctx.timeout + Duration::from_secs_f64(args.max_s),
    )
    .await;
    drop(progress);
    if !ctx.json {
        eprintln!();
    }
    let report = report.with_context(|| format!("wiring on `{}`", args.robot))?;
    if ctx.json {
        println!("{}", String::from_utf8_lossy(&protocol::encode(&report)?));
    } else {
        let t = table(&report);
        println!(
            "blueprint {} on {}: {} in {:.1} s",
            report.blueprint,
            report.robot,
            if report.completed {
                "done"
            } else {
                "not completed"
            },
            report.duration_s
        );
        println!("{t}");
    }
    if !report.completed {
        bail!("the wiring task did not complete");
    }
    Ok(())
}
