//! `cloud-analytics dataset`: collect the seeds' data sets through the mesh, export them.

use std::path::{Path, PathBuf};

use clap::Subcommand;
use cloud_analytics::dataset::{self, drive, gripper};
use meshlink::ZenohArgs;

#[derive(Debug, Subcommand)]
pub enum DatasetCommand {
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
        /// `drive-faults`: consecutive windows per bench episode.
        #[arg(long, default_value_t = 4)]
        windows_per_episode: usize,
        /// `drive-faults`: seed of the schedule (with the fleet's `--seed`, the same seed gives
        /// the same files, byte for byte).
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Directory of the data sets.
        #[arg(long, default_value = "data")]
        dir: PathBuf,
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
    /// A subset of the drive-fault data set small enough to commit: the first episodes of
    /// every class, rows and raw windows unchanged.
    Subset {
        /// Data set: `drive-faults`.
        name: String,
        /// Directory of the full data set.
        #[arg(long, default_value = "data")]
        dir: PathBuf,
        /// Episodes per class to keep.
        #[arg(long, default_value_t = 50)]
        episodes_per_class: usize,
        /// Directory to write the subset to.
        #[arg(long)]
        out: PathBuf,
    },
    /// Export a saved data set for training: features plus a `label` column.
    Export {
        /// Data set: `gripper` (`diameter_mm`, `opening_pct`, `label` = current in mA; damage runs
        /// left out).
        name: String,
        /// Directory of the data sets.
        #[arg(long, default_value = "data")]
        dir: PathBuf,
        /// Output CSV.
        #[arg(long)]
        out: PathBuf,
    },
}

pub async fn run(cmd: DatasetCommand, zenoh: &ZenohArgs) -> anyhow::Result<()> {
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
            windows_per_episode,
            seed,
        } => match name.as_str() {
            "drive-faults" => {
                let plan = drive::DrivePlan {
                    windows_per_class,
                    windows_per_episode: windows_per_episode.max(1),
                    seed,
                    ..drive::DrivePlan::default()
                };
                collect_drive(zenoh, &robot, count, &plan, &dir).await
            }
            "gripper" => {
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
                collect_gripper(zenoh, &robot, &plan, &dir).await
            }
            _ => anyhow::bail!("unknown data set `{name}`; known: gripper, drive-faults"),
        },
        DatasetCommand::Subset {
            name,
            dir,
            episodes_per_class,
            out,
        } => {
            if name != "drive-faults" {
                anyhow::bail!("a subset is made of `drive-faults` only, not `{name}`");
            }
            let meta = dataset::subset_drive(&dir, &out, episodes_per_class)?;
            println!(
                "drive-faults subset: {} windows in {} (csv sha256 {}, raw sha256 {})",
                meta.rows,
                out.display(),
                meta.sha256,
                meta.raw_sha256.as_deref().unwrap_or("-")
            );
            Ok(())
        }
        DatasetCommand::Export { name, dir, out } => {
            let n = match name.as_str() {
                "gripper" => dataset::export_gripper(&dir, &out)?,
                "drive-faults" => dataset::export_drive_faults(&dir, &out)?,
                _ => anyhow::bail!("unknown data set `{name}`; known: gripper, drive-faults"),
            };
            println!("exported {n} rows to {}", out.display());
            Ok(())
        }
    }
}

async fn collect_gripper(
    zenoh: &ZenohArgs,
    robot: &str,
    plan: &gripper::GripperPlan,
    dir: &Path,
) -> anyhow::Result<()> {
    protocol::keys::validate_robot_id(robot)?;
    let damage = protocol::RobotKind::Wiring7
        .description()
        .gripper
        .as_ref()
        .map_or(55.0, |g| g.damage_current_ma);
    let session = meshlink::open_session(zenoh).await?;
    let total = plan.diameters_mm.len() * plan.openings_pct.len();
    let bar = indicatif::ProgressBar::new(total as u64).with_style(
        indicatif::ProgressStyle::with_template("{msg} [{bar:40}] {pos}/{len} runs, {eta} left")?,
    );
    bar.set_message(format!("gripper experiment on {robot}"));
    let runs = gripper::collect(&session, robot, plan, damage, |_, _| bar.inc(1)).await?;
    bar.finish();
    let meta = gripper::save(dir, robot, plan, damage, &runs)?;
    let damaged = runs.iter().filter(|r| r.damaged).count();
    println!(
        "gripper: {} runs, {damaged} above {damage} mA (cable damage), saved to {} (sha256 {})",
        runs.len(),
        dir.display(),
        meta.sha256
    );
    let _ = session.close().await;
    Ok(())
}

async fn collect_drive(
    zenoh: &ZenohArgs,
    prefix: &str,
    count: usize,
    plan: &drive::DrivePlan,
    dir: &Path,
) -> anyhow::Result<()> {
    let robots = drive::fleet(prefix, count)?;
    let session = meshlink::open_session(zenoh).await?;
    let total = plan.episodes_per_class() * plan.windows_per_episode * 6;
    let bar = indicatif::ProgressBar::new(total as u64).with_style(
        indicatif::ProgressStyle::with_template(
            "{msg} [{bar:40}] {pos}/{len} windows, {eta} left",
        )?,
    );
    bar.set_message(format!("drive faults on {} jackals", robots.len()));
    let got = drive::collect(&session, &robots, plan, |n| bar.set_position(n as u64)).await?;
    bar.finish();
    let meta = drive::save(dir, prefix, robots.len(), plan, &got)?;
    println!(
        "drive-faults: {} windows of {} episodes ({} run again for a lost sample), saved to {} (csv sha256 {}, raw sha256 {})",
        got.rows.len(),
        got.rows.len() / plan.windows_per_episode.max(1),
        got.reruns,
        dir.display(),
        meta.sha256,
        meta.raw_sha256.as_deref().unwrap_or("-")
    );
    let _ = session.close().await;
    Ok(())
}
