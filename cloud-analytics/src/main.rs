//! `cloud-analytics`: data sets from the mesh.

use anyhow::Context;
use clap::{Parser, Subcommand};
use cloud_analytics::collect::{self, CollectConfig};
use meshlink::ZenohArgs;
use protocol::messages::telemetry::Stream;

mod bench;
mod deploy;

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
    /// Train a model the twin runs: `drive-faults` (GA-BP) or `gripper-current` (PSO-BP).
    Train {
        /// Model: `drive-faults` or `gripper-current`.
        name: String,
        /// Directory of the data sets.
        #[arg(long, default_value = "data")]
        dir: std::path::PathBuf,
        /// Where to write the model document.
        #[arg(long)]
        out: std::path::PathBuf,
        /// Seed of the split and the training.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// `drive-faults`: GA generations (default: seed 001's 300).
        #[arg(long)]
        generations: Option<usize>,
        /// Also publish it in the registry.
        #[arg(long)]
        publish: bool,
    },
    /// Models in the registry: publish, get.
    #[command(subcommand)]
    Model(deploy::ModelCommand),
    /// Training and inference times, side by side with the Python peers; prints a table and
    /// writes the results file.
    Bench {
        /// Directory of the data sets.
        #[arg(long, default_value = "data")]
        dir: std::path::PathBuf,
        /// The registry directory with the deployed models (for the inference timing).
        #[arg(long, default_value = "data/models")]
        models: std::path::PathBuf,
        /// Skip the Python peers.
        #[arg(long)]
        no_peers: bool,
        /// Results file.
        #[arg(long, default_value = "bench-results/analytics.md")]
        out: std::path::PathBuf,
    },
    /// Serve the model registry from a directory (`<dir>/<name>/v<N>.json`).
    Registry {
        /// The registry's directory.
        #[arg(long, default_value = "data/models")]
        dir: std::path::PathBuf,
    },
    /// Data sets collected through the mesh, saved with their parameters and content hash.
    #[command(subcommand)]
    Dataset(DatasetCommand),
    /// The seeds' model experiments on a saved data set: `pso-bp` (seed 000 Table 2).
    Experiment {
        /// Experiment: `pso-bp`.
        name: String,
        /// Directory of the data sets.
        #[arg(long, default_value = "data")]
        dir: std::path::PathBuf,
        /// Seeds (one training run per model and seed).
        #[arg(long, value_delimiter = ',', default_value = "1,2,3,4,5")]
        seeds: Vec<u64>,
        /// Print the results as JSON.
        #[arg(long)]
        json: bool,
        /// Also write a markdown report here (and the experiment's PNG plots next to it).
        #[arg(long)]
        report: Option<std::path::PathBuf>,
        /// `ga-bp`: the models to run, comma-separated: `bpnn`, `ga_bp`, `pso_bp`, `svm`, `random_forest` (default: all).
        #[arg(long, value_delimiter = ',')]
        models: Option<Vec<String>>,
    },
}

fn experiment(
    name: &str,
    dir: &std::path::Path,
    seeds: &[u64],
    json: bool,
    report: Option<&std::path::Path>,
    models: Option<&[String]>,
) -> anyhow::Result<()> {
    use cloud_analytics::experiment::{pso_bp, ModelReport};
    if name == "drive-baseline" {
        return drive_baseline(dir, seeds.first().copied().unwrap_or(1), json);
    }
    if name == "ga-bp" {
        return ga_bp(dir, seeds, json, report, models);
    }
    if name != "pso-bp" {
        anyhow::bail!("unknown experiment `{name}`; known: pso-bp, ga-bp, drive-baseline");
    }
    let (_, rows) = cloud_analytics::dataset::load_gripper_rows(dir)?;
    if rows.len() < 10 {
        anyhow::bail!(
            "the gripper data set has {} usable rows; collect the full experiment first",
            rows.len()
        );
    }
    let bar = indicatif::ProgressBar::new(2 * seeds.len() as u64).with_style(
        indicatif::ProgressStyle::with_template("{msg} [{bar:40}] {pos}/{len} trainings")?,
    );
    bar.set_message("BPNN and PSO-BP");
    let r = pso_bp(&rows, seeds, |_, _| bar.inc(1));
    bar.finish_and_clear();
    let metrics = |m: &ModelReport| {
        serde_json::json!({
            "r2": m.r2.mean, "r2_std": m.r2.std, "rmse": m.rmse.mean, "rmse_std": m.rmse.std,
            "mae": m.mae.mean, "mae_std": m.mae.std, "mape": m.mape.mean, "mape_std": m.mape.std,
            "max_error": m.max_error.mean, "max_error_std": m.max_error.std,
            "train_ms": m.train_ms.mean, "inference_us": m.inference_us,
        })
    };
    let doc = serde_json::json!({
        "experiment": "pso-bp", "rows": r.rows, "train_rows": r.train_rows, "test_rows": r.test_rows,
        "seeds": r.seeds,
        "models": {"bpnn": metrics(&r.bpnn), "pso_bp": metrics(&r.pso_bp)},
        "seed_000_table_2": {
            "bpnn": {"r2": 0.924, "rmse": 1.42, "mae": 1.15, "mape": 8.7, "max_error": 1.7},
            "pso_bp": {"r2": 0.981, "rmse": 0.68, "mae": 0.52, "mape": 3.2, "max_error": 0.2},
        },
        "pso_curve": r.pso_curve,
    });
    let mut md = String::new();
    {
        use std::fmt::Write as _;
        let _ = writeln!(
            md,
            "| model | R2 | RMSE mA | MAE mA | MAPE % | max error mA | training ms |"
        );
        let _ = writeln!(md, "|---|---:|---:|---:|---:|---:|---:|");
        for (name, m) in [("BPNN", &r.bpnn), ("PSO-BP", &r.pso_bp)] {
            let _ = writeln!(
                md,
                "| {name} (ours, {} seeds) | {:.3} +- {:.3} | {:.2} +- {:.2} | {:.2} +- {:.2} | {:.1} +- {:.1} | {:.2} +- {:.2} | {:.1} |",
                r.seeds.len(), m.r2.mean, m.r2.std, m.rmse.mean, m.rmse.std, m.mae.mean, m.mae.std,
                m.mape.mean, m.mape.std, m.max_error.mean, m.max_error.std, m.train_ms.mean
            );
        }
        let _ = writeln!(
            md,
            "| BPNN (seed 000) | 0.924 | 1.42 | 1.15 | 8.7 | 1.7 | - |"
        );
        let _ = writeln!(
            md,
            "| PSO-BP (seed 000) | 0.981 | 0.68 | 0.52 | 3.2 | 0.2 | - |"
        );
        let _ = writeln!(
            md,
            "\n{} rows ({} train / {} test per seed, stratified by diameter); inference {:.2} us per sample (PSO-BP).",
            r.rows, r.train_rows, r.test_rows, r.pso_bp.inference_us
        );
    }
    if let Some(path) = report {
        let png = path
            .parent()
            .unwrap_or(std::path::Path::new("."))
            .join("pso-bp-convergence.png");
        let curve: Vec<(f64, f64)> = r
            .pso_curve
            .iter()
            .enumerate()
            .map(|(i, c)| ((i + 1) as f64, *c))
            .collect();
        plots::lines(
            &png,
            "PSO-BP: best training MSE (scaled) per PSO iteration (first seed)",
            "iteration",
            "MSE",
            &[("swarm best", &curve)],
        )?;
        std::fs::write(
            path,
            format!("# cloud-analytics experiment pso-bp\n\n{md}\n![pso-bp-convergence.png](pso-bp-convergence.png)\n"),
        )?;
    }
    if json {
        println!("{doc}");
    } else {
        println!("{md}");
    }
    Ok(())
}

#[derive(Debug, Subcommand)]
enum DatasetCommand {
    /// Run a data-collection experiment on a robot and save the data set in `--dir`.
    Collect {
        /// Data set: `gripper` (seed 000's full-factorial experiment on a wiring7 robot) or
        /// `drive-faults` (seed 001's fault windows from a jackal fleet: `--robot <prefix>
        /// --count N` for the agent's robots `<prefix>-1..N`).
        name: String,
        /// The robot to run it on (for `drive-faults`, the fleet's id prefix).
        #[arg(long)]
        robot: String,
        /// `drive-faults`: robots in the fleet.
        #[arg(long, default_value_t = 1)]
        count: usize,
        /// `drive-faults`: windows per class.
        #[arg(long, default_value_t = 2000)]
        windows_per_class: usize,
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

/// Seed 001's diagnosis experiment; with `--report <file.md>` the PNG plots go next to it.
fn ga_bp(
    dir: &std::path::Path,
    seeds: &[u64],
    json: bool,
    report: Option<&std::path::Path>,
    models: Option<&[String]>,
) -> anyhow::Result<()> {
    use cloud_analytics::diagnosis::{self, Settings, MODELS};
    let set = cloud_analytics::dataset::load_drive(dir)?;
    let mut settings = Settings {
        seeds: seeds.to_vec(),
        ..Settings::default()
    };
    if let Some(m) = models {
        if let Some(bad) = m.iter().find(|m| !MODELS.contains(&m.as_str())) {
            anyhow::bail!("unknown model `{bad}`; known: {}", MODELS.join(", "));
        }
        settings.models = m.to_vec();
    }
    let bars = indicatif::MultiProgress::new();
    let style =
        indicatif::ProgressStyle::with_template("{prefix:>24} [{bar:40}] {pos}/{len} {msg}")?;
    let bar = bars.add(indicatif::ProgressBar::new(0).with_style(style));
    let started = std::time::Instant::now();
    let r = diagnosis::ga_bp(&set, &settings, |seed, model, stage, done, total| {
        bar.set_prefix(format!("seed {seed} {model} {stage}"));
        bar.set_length(total as u64);
        bar.set_position(done as u64);
    })
    .map_err(anyhow::Error::msg)?;
    bar.finish_and_clear();
    tracing::info!(
        "ga-bp experiment finished in {:.0} s",
        started.elapsed().as_secs_f64()
    );
    let md = r.to_markdown();
    if let Some(path) = report {
        let dir = path.parent().unwrap_or(std::path::Path::new("."));
        let pngs = r.plots(dir)?;
        let names: Vec<String> = pngs
            .iter()
            .filter_map(|p| {
                p.file_name()
                    .map(|f| format!("![{0}]({0})", f.to_string_lossy()))
            })
            .collect();
        std::fs::write(
            path,
            format!(
                "# cloud-analytics experiment ga-bp (seed 001)\n\nData set sha256 {}.\n\n{md}\n{}\n",
                set.meta.sha256,
                names.join("\n\n")
            ),
        )?;
    }
    if json {
        println!("{}", r.to_json());
    } else {
        println!("{md}");
    }
    Ok(())
}

fn drive_baseline(dir: &std::path::Path, seed: u64, json: bool) -> anyhow::Result<()> {
    let set = cloud_analytics::dataset::load_drive(dir)?;
    let windows: Vec<_> = (0..set.features.len())
        .map(|i| (set.features[i].clone(), set.class[i], set.severity[i]))
        .collect();
    let r = cloud_analytics::experiment::drive_baseline(&windows, seed);
    if json {
        println!(
            "{}",
            serde_json::json!({"experiment": "drive-baseline", "models": {"logistic_regression": r}})
        );
        return Ok(());
    }
    println!(
        "logistic regression on {} windows ({} train / {} test): accuracy {:.1} %, macro P/R/F1 {:.1} / {:.1} / {:.1} %; incipient faults (severity < 0.3) {:.1} %, developed {:.1} %; trained in {:.0} ms",
        r.rows,
        r.train_rows,
        r.test_rows,
        100.0 * r.test.accuracy,
        100.0 * r.test.macro_precision,
        100.0 * r.test.macro_recall,
        100.0 * r.test.macro_f1,
        100.0 * r.incipient_accuracy,
        100.0 * r.developed_accuracy,
        r.train_ms
    );
    println!("confusion (rows: truth F0..F5, columns: predicted):");
    for (c, row) in r.test.confusion.iter().enumerate() {
        println!("  F{c}: {row:?}");
    }
    Ok(())
}

async fn collect_drive(
    zenoh: &ZenohArgs,
    prefix: &str,
    count: usize,
    windows_per_class: usize,
    dir: &std::path::Path,
) -> anyhow::Result<()> {
    use cloud_analytics::dataset::{self, drive};
    let robots: Vec<String> = if count <= 1 {
        vec![prefix.to_owned()]
    } else {
        (1..=count).map(|i| format!("{prefix}-{i}")).collect()
    };
    for r in &robots {
        protocol::keys::validate_robot_id(r)?;
    }
    let plan = drive::DrivePlan {
        windows_per_class,
        ..drive::DrivePlan::default()
    };
    let session = meshlink::open_session(zenoh).await?;
    let bar = indicatif::ProgressBar::new((windows_per_class * 6) as u64).with_style(
        indicatif::ProgressStyle::with_template(
            "{msg} [{bar:40}] {pos}/{len} windows, {eta} left",
        )?,
    );
    bar.set_message(format!("drive faults on {} jackals", robots.len()));
    let rows = drive::collect(&session, &robots, &plan, |n| bar.set_position(n as u64)).await?;
    bar.finish();
    let cols = drive::columns();
    let cols: Vec<&str> = cols.iter().map(String::as_str).collect();
    let meta = dataset::save(
        dir,
        "drive-faults",
        &format!("{} jackals ({prefix}) through the mesh", robots.len()),
        serde_json::json!({"plan": plan, "robots": robots.len()}),
        &cols,
        &rows,
    )?;
    println!(
        "drive-faults: {} windows, saved to {} (sha256 {})",
        rows.len(),
        dir.display(),
        meta.sha256
    );
    let _ = session.close().await;
    Ok(())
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
            count,
            windows_per_class,
        } => {
            if name == "drive-faults" {
                return collect_drive(zenoh, &robot, count, windows_per_class, &dir).await;
            }
            if name != "gripper" {
                anyhow::bail!("unknown data set `{name}`; known: gripper, drive-faults");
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
            let n = match name.as_str() {
                "gripper" => dataset::export_gripper(&dir, &out)?,
                "drive-faults" => dataset::export_drive_faults(&dir, &out)?,
                _ => anyhow::bail!("unknown data set `{name}`; known: gripper, drive-faults"),
            };
            println!("exported {n} rows to {}", out.display());
        }
    }
    Ok(())
}

fn parse_stream(s: &str) -> Result<Stream, String> {
    s.parse()
        .map_err(|e: protocol::catalogue::UnknownStream| e.to_string())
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
        Command::Train {
            name,
            dir,
            out,
            seed,
            generations,
            publish,
        } => runtime.block_on(deploy::train(
            &cli.zenoh,
            &name,
            &dir,
            &out,
            seed,
            generations,
            publish,
        ))?,
        Command::Model(cmd) => runtime.block_on(deploy::model(&cli.zenoh, cmd))?,
        Command::Bench {
            dir,
            models,
            no_peers,
            out,
        } => bench::run(&dir, &models, !no_peers, &out)?,
        Command::Registry { dir } => runtime.block_on(deploy::serve(cli.zenoh, dir))?,
        Command::Experiment {
            name,
            dir,
            seeds,
            json,
            report,
            models,
        } => experiment(
            &name,
            &dir,
            &seeds,
            json,
            report.as_deref(),
            models.as_deref(),
        )?,
    }
    Ok(())
}
