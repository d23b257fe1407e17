//! `cloud-analytics`: data sets from the mesh.

use anyhow::Context;
use clap::{Parser, Subcommand};
use cloud_analytics::collect::{self, CollectConfig};
use meshlink::ZenohArgs;
use protocol::messages::telemetry::Stream;

/// Collect data sets from the Twinmesh.
#[derive(Debug, Parser)]
#[command(name = "cloud-analytics", version, about)]
struct Cli {
    #[command(flatten)]
    zenoh: ZenohArgs,
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Record one telemetry stream of one robot (or `*` for all) as JSON lines.
    Collect {
        /// Robot id or `*`.
        #[arg(long)]
        robot: String,
        /// Stream: joints, gripper, drive, status or events.
        #[arg(long, value_parser = parse_stream)]
        stream: Stream,
        /// Number of documents to collect.
        #[arg(long, default_value_t = 1000)]
        count: u64,
        /// Output file.
        #[arg(long)]
        out: std::path::PathBuf,
    },
    /// Data sets collected through the mesh, saved with their parameters and content hash.
    #[command(subcommand)]
    Dataset(DatasetCommand),
}

#[derive(Debug, Subcommand)]
enum DatasetCommand {
    /// Run a data-collection experiment on a robot and save the data set in `--dir`.
    Collect {
        /// Data set: `gripper` (seed 000's full-factorial experiment on a wiring7 robot).
        name: String,
        /// The robot to run it on.
        #[arg(long)]
        robot: String,
        /// Directory of the data sets.
        #[arg(long, default_value = "data")]
        dir: std::path::PathBuf,
        /// Cable diameters, mm (default: 0.5 to 3.5 step 0.3).
        #[arg(long, value_delimiter = ',')]
        diameters_mm: Option<Vec<f64>>,
        /// Openings, % (default: 10 to 100 step 10).
        #[arg(long, value_delimiter = ',')]
        openings_pct: Option<Vec<f64>>,
        /// Telemetry samples averaged per run.
        #[arg(long, default_value_t = 10)]
        samples: usize,
    },
    /// Export a saved data set for training: features plus a `label` column.
    Export {
        /// Data set: `gripper` (`diameter_mm`, `opening_pct`, `label` = current in mA; damage runs
        /// left out).
        name: String,
        /// Directory of the data sets.
        #[arg(long, default_value = "data")]
        dir: std::path::PathBuf,
        /// Output CSV.
        #[arg(long)]
        out: std::path::PathBuf,
    },
}

async fn dataset(cmd: DatasetCommand, zenoh: &ZenohArgs) -> anyhow::Result<()> {
    use cloud_analytics::dataset::{self, gripper};
    match cmd {
        DatasetCommand::Collect {
            name,
            robot,
            dir,
            diameters_mm,
            openings_pct,
            samples,
        } => {
            if name != "gripper" {
                anyhow::bail!("unknown data set `{name}`; known: gripper");
            }
            protocol::keys::validate_robot_id(&robot)?;
            let mut plan = gripper::GripperPlan {
                samples: samples.max(1),
                ..gripper::GripperPlan::default()
            };
            if let Some(d) = diameters_mm {
                plan.diameters_mm = d;
            }
            if let Some(o) = openings_pct {
                plan.openings_pct = o;
            }
            let damage = protocol::RobotKind::Wiring7
                .description()
                .gripper
                .as_ref()
                .map_or(55.0, |g| g.damage_current_ma);
            let session = meshlink::open_session(zenoh).await?;
            let total = plan.diameters_mm.len() * plan.openings_pct.len();
            let bar = indicatif::ProgressBar::new(total as u64).with_style(
                indicatif::ProgressStyle::with_template(
                    "{msg} [{bar:40}] {pos}/{len} runs, {eta} left",
                )?,
            );
            bar.set_message(format!("gripper experiment on {robot}"));
            let runs = gripper::collect(&session, &robot, &plan, damage, |_, _| bar.inc(1)).await?;
            bar.finish();
            let rows: Vec<Vec<String>> = runs
                .iter()
                .map(|r| {
                    vec![
                        format!("{}", r.diameter_mm),
                        format!("{}", r.opening_pct),
                        format!("{:.4}", r.current_ma),
                        r.damaged.to_string(),
                    ]
                })
                .collect();
            let meta = dataset::save(
                &dir,
                "gripper",
                &format!("robot {robot} through the mesh"),
                serde_json::json!({"plan": plan, "damage_current_ma": damage}),
                &["diameter_mm", "opening_pct", "current_ma", "damaged"],
                &rows,
            )?;
            let damaged = runs.iter().filter(|r| r.damaged).count();
            println!(
                "gripper: {} runs, {damaged} above {damage} mA (cable damage), saved to {} (sha256 {})",
                runs.len(),
                dir.display(),
                meta.sha256
            );
            let _ = session.close().await;
        }
        DatasetCommand::Export { name, dir, out } => {
            if name != "gripper" {
                anyhow::bail!("unknown data set `{name}`; known: gripper");
            }
            let n = dataset::export_gripper(&dir, &out)?;
            println!("exported {n} rows to {}", out.display());
        }
    }
    Ok(())
}

fn parse_stream(s: &str) -> Result<Stream, String> {
    Stream::parse(s).ok_or_else(|| {
        format!("unknown stream `{s}`; known: joints, gripper, drive, status, events")
    })
}

fn main() -> anyhow::Result<()> {
    meshlink::init_tracing();
    let cli = Cli::parse();
    let runtime = meshlink::runtime().context("starting the tokio runtime")?;
    match cli.command {
        Command::Collect {
            robot,
            stream,
            count,
            out,
        } => {
            let config = CollectConfig {
                robot,
                stream,
                count,
                out,
                zenoh: cli.zenoh,
            };
            let summary = runtime
                .block_on(collect::run(config, meshlink::shutdown::signal()))
                .context("cloud-analytics collect failed")?;
            println!(
                "collected {} documents ({} rejected)",
                summary.written, summary.rejected
            );
        }
        Command::Dataset(cmd) => runtime.block_on(dataset(cmd, &cli.zenoh))?,
    }
    Ok(())
}
