//! `cloud-analytics experiment`: the seeds' model experiments on the saved data sets.

use std::path::Path;

use anyhow::Context;
use cloud_analytics::diagnosis::{self, Settings, MODELS};
use cloud_analytics::experiment::{drive_baseline, pso_bp, write_report};

/// Runs experiment `name`: `pso-bp`, `ga-bp` or `drive-baseline`.
pub fn run(
    name: &str,
    dir: &Path,
    seeds: &[u64],
    json: bool,
    report: Option<&Path>,
    models: Option<&[String]>,
) -> anyhow::Result<()> {
    match name {
        "pso-bp" => run_pso_bp(dir, seeds, json, report),
        "ga-bp" => run_ga_bp(dir, seeds, json, report, models),
        "drive-baseline" => run_drive_baseline(dir, seeds.first().copied().unwrap_or(1), json),
        _ => anyhow::bail!("unknown experiment `{name}`; known: pso-bp, ga-bp, drive-baseline"),
    }
}

/// Where an experiment's results go: the markdown report (with its plots next to it) when
/// asked, and the JSON or the markdown on stdout.
struct Output<'a> {
    report: Option<&'a Path>,
    title: &'a str,
    json: bool,
}

impl Output<'_> {
    /// Writes the report (`body`, with the plots `plots` draws into the report's folder) and
    /// prints `to_json()` or `md`.
    fn deliver(
        &self,
        body: &str,
        md: &str,
        plots: impl FnOnce(&Path) -> Result<Vec<std::path::PathBuf>, plots::PlotError>,
        to_json: impl FnOnce() -> serde_json::Value,
    ) -> anyhow::Result<()> {
        if let Some(path) = self.report {
            let pngs = plots(path.parent().unwrap_or(Path::new(".")))?;
            write_report(path, self.title, body, &pngs)
                .with_context(|| format!("writing {}", path.display()))?;
        }
        if self.json {
            println!("{}", to_json());
        } else {
            println!("{md}");
        }
        Ok(())
    }
}

/// Seed 000's Table 2 on the gripper data set.
fn run_pso_bp(dir: &Path, seeds: &[u64], json: bool, report: Option<&Path>) -> anyhow::Result<()> {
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
    let md = r.to_markdown();
    let out = Output {
        report,
        title: "cloud-analytics experiment pso-bp",
        json,
    };
    out.deliver(&md, &md, |dir| r.plots(dir), || r.to_json())
}

/// Seed 001's diagnosis experiment; with `--report <file.md>` the PNG plots go next to it.
fn run_ga_bp(
    dir: &Path,
    seeds: &[u64],
    json: bool,
    report: Option<&Path>,
    models: Option<&[String]>,
) -> anyhow::Result<()> {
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
    let style =
        indicatif::ProgressStyle::with_template("{prefix:>24} [{bar:40}] {pos}/{len} {msg}")?;
    let bar = indicatif::ProgressBar::new(0).with_style(style);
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
    let body = format!("Data set sha256 {}.\n\n{md}", set.meta.sha256);
    let out = Output {
        report,
        title: "cloud-analytics experiment ga-bp (seed 001)",
        json,
    };
    out.deliver(&body, &md, |dir| r.plots(dir), || r.to_json())
}

/// The logistic-regression baseline on the drive-fault windows.
fn run_drive_baseline(dir: &Path, seed: u64, json: bool) -> anyhow::Result<()> {
    let set = cloud_analytics::dataset::load_drive(dir)?;
    let r = drive_baseline(&set, seed);
    if json {
        println!("{}", r.to_json());
    } else {
        print!("{}", r.to_text());
    }
    Ok(())
}
