//! `cloud-analytics`: data sets from the mesh.

use anyhow::Context;
use clap::{Parser, Subcommand};
use cloud_analytics::collect::{self, CollectConfig};
use meshlink::ZenohArgs;
use protocol::messages::telemetry::Stream;

mod cli;

use cli::{bench, dataset, deploy, experiment};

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
    Dataset(dataset::DatasetCommand),
    /// The seeds' model experiments on a saved data set: `pso-bp` (seed 000 Table 2), `ga-bp`
    /// (seed 001's fault diagnosis protocol), `drive-baseline` (a logistic regression on the
    /// drive features).
    Experiment {
        /// Experiment: `pso-bp`, `ga-bp` or `drive-baseline`.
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

fn parse_stream(s: &str) -> Result<Stream, String> {
    s.parse()
        .map_err(|e: protocol::catalogue::UnknownStream| e.to_string())
}

fn main() -> anyhow::Result<()> {
    meshlink::init_tracing();
    meshlink::markdown_help::<Cli>();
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
        Command::Dataset(cmd) => runtime.block_on(dataset::run(cmd, &cli.zenoh))?,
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
        } => experiment::run(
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
