//! `twinctl bench wiring`: the figures of the harness wiring task. A fresh twin-core, a
//! `cloud-analytics registry` serving the committed models (a copy of `data/models`), and an
//! emulated wiring robot; the example blueprint laid through `twin/<robot>/wire`. Per segment:
//! the interruption rate and joint displacement of the coordinated rail next to the naive
//! policies, planning time, the rehearsal's clearance, the clamping, the cycle time and seed
//! 000's path deviation.

use std::fmt::Write as _;
use std::path::PathBuf;
use std::time::{Duration, Instant};

use anyhow::{bail, Context};
use meshlink::query::call;
use protocol::keys;
use protocol::messages::wiring::{WireReport, WireRequest};

use super::telemetry::{spawn, FreshTwin};

/// `twinctl bench wiring`
#[derive(Debug, clap::Args)]
pub struct WiringArgs {
    /// The blueprint.
    #[arg(long, default_value = "deploy/blueprints/harness-a.toml")]
    blueprint: PathBuf,
    /// The model registry copied for the run.
    #[arg(long, default_value = "data/models")]
    models: PathBuf,
    /// Markdown results file.
    #[arg(long, default_value = "bench-results/wiring.md")]
    out: PathBuf,
}

fn copy_dir(src: &std::path::Path, dst: &std::path::Path) -> anyhow::Result<()> {
    std::fs::create_dir_all(dst)?;
    for e in std::fs::read_dir(src).with_context(|| format!("reading {}", src.display()))? {
        let e = e?;
        let to = dst.join(e.file_name());
        if e.file_type()?.is_dir() {
            copy_dir(&e.path(), &to)?;
        } else {
            std::fs::copy(e.path(), &to)?;
        }
    }
    Ok(())
}

/// The results tables.
fn table(r: &WireReport) -> anyhow::Result<String> {
    let mut table = String::new();
    writeln!(table, "| segment | pillars | path points | policy | interruptions | interruption rate % | arm joint displacement rad | rail displacement m | IK time ms |")?;
    writeln!(table, "|---|---:|---:|---|---:|---:|---:|---:|---:|")?;
    for s in &r.segments {
        for p in &s.policies {
            writeln!(
                table,
                "| {} | {} | {} | {} | {} | {:.1} | {:.2} | {:.3} | {:.0} |",
                s.id,
                s.pillars,
                p.points,
                p.policy,
                p.interruptions,
                100.0 * p.interruption_rate,
                p.arm_displacement_rad,
                p.rail_displacement_m,
                p.solve_ms
            )?;
        }
    }
    let f = crate::opt;
    writeln!(table, "\n| segment | cable mm | length m | planning ms | min clearance mm | opening % | predicted mA | max measured mA | duration s | deviation max mm | deviation RMS mm | completed |")?;
    writeln!(
        table,
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|"
    )?;
    for s in &r.segments {
        writeln!(
            table,
            "| {} | {:.1} | {:.3} | {:.0} | {} | {} | {} | {} | {} | {} | {} | {} |",
            s.id,
            s.cable_diameter_mm,
            s.length_m,
            s.planning_ms,
            f(s.min_clearance_mm, 1),
            f(s.opening_pct, 1),
            f(s.predicted_current_ma, 1),
            f(s.max_current_ma, 1),
            f(s.duration_s, 1),
            f(s.deviation_max_mm, 2),
            f(s.deviation_rms_mm, 2),
            s.aborted.clone().unwrap_or_else(|| s.completed.to_string())
        )?;
    }
    writeln!(table, "\nCycle time (request to answer, planning and rehearsal included): {:.1} s; completed: {}.", r.duration_s, r.completed)?;
    Ok(table)
}

pub async fn run(args: &WiringArgs) -> anyhow::Result<()> {
    let exe = std::env::current_exe()?;
    let dir = exe.parent().context("twinctl has no directory")?;
    let machine = meshlink::machine::describe();
    println!("machine:\n{}", machine.join("\n"));
    let text = std::fs::read_to_string(&args.blueprint).with_context(|| {
        format!(
            "reading {} (run from the workspace root)",
            args.blueprint.display()
        )
    })?;
    let tmp = std::env::temp_dir().join(format!("twinmesh-bench-wiring-{}", std::process::id()));
    copy_dir(&args.models, &tmp)?;
    let twin = FreshTwin::start(dir).await?;
    let connect = vec!["--connect".to_owned(), twin.endpoint.clone()];
    let mut reg = connect.clone();
    reg.extend(["registry".into(), "--dir".into(), tmp.display().to_string()]);
    let _registry = spawn(&dir.join("cloud-analytics"), &reg)?;
    let mut agent = vec![
        "--kind".into(),
        "wiring7".into(),
        "--robot".into(),
        "bench-w".into(),
    ];
    agent.extend(connect);
    let _agent = spawn(&dir.join("edge-agent"), &agent)?;
    let deadline = Instant::now() + Duration::from_secs(30);
    loop {
        let ready = meshlink::query::get_one::<protocol::messages::analytics::ClampReply>(
            &twin.session,
            &format!("{}?cable_diameter_mm=2.0", keys::twin_clamp("bench-w")),
            Duration::from_secs(1),
        )
        .await
        .is_ok();
        if ready {
            break;
        }
        if Instant::now() > deadline {
            bail!("the wiring robot or the gripper model did not come up within 30 s");
        }
        tokio::time::sleep(Duration::from_millis(200)).await;
    }
    eprintln!("laying {} ...", args.blueprint.display());
    let r: WireReport = call(
        &twin.session,
        &keys::twin_wire("bench-w"),
        &WireRequest {
            blueprint_toml: text,
            rehearse_only: false,
            margin_ma: None,
        },
        Duration::from_secs(900),
    )
    .await?;
    let table = table(&r)?;
    println!("{table}");
    let mut md = super::results_head("twinctl bench wiring", &machine);
    writeln!(
        md,
        "The example blueprint `{}` laid by an emulated wiring robot through a fresh twin-core \
         (`twin/<robot>/wire`) with the committed PSO-BP gripper model, Zenoh peers on this \
         machine. Policies: `coordinated` (ours, executed: the rail searched near its previous \
         position for the least joint motion), `fixed_rail` (the rail held at the first point's \
         optimum), `per_point` (the seed's rail optimum at every point on its own). An \
         interruption is a point without a solution or with a joint jump over 0.35 rad (rail \
         0.05 m) between points 5 mm apart. Deviation: the executed cable position (FK of the \
         measured joints) from the planned path.\n",
        args.blueprint.display()
    )?;
    writeln!(md, "{table}")?;
    let _ = std::fs::remove_dir_all(&tmp);
    twin.close().await;
    super::write_results(&args.out, &md)?;
    if !r.completed {
        bail!("the wiring task did not complete");
    }
    Ok(())
}
