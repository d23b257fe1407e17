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
    }
    Ok(())
}
