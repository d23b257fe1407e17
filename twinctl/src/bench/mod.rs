//! `twinctl bench ...`: benchmarks that start the real binaries, print a table and write a
//! results file.

use meshlink::ZenohArgs;

/// Benchmarks.
#[derive(Debug, clap::Subcommand)]
pub enum BenchCommand {
    /// Not yet available.
    Telemetry,
}

pub async fn run(cmd: BenchCommand, _zenoh: &ZenohArgs) -> anyhow::Result<()> {
    match cmd {
        BenchCommand::Telemetry => anyhow::bail!("not built yet"),
    }
}
