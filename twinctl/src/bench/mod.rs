//! `twinctl bench ...`: benchmarks that start the real binaries, print a table and write a
//! results file with the machine they ran on.

mod commands;
mod sink;
mod telemetry;

use meshlink::ZenohArgs;

/// Benchmarks.
#[derive(Debug, clap::Subcommand)]
pub enum BenchCommand {
    /// Edge publish -> twin mirror latency next to raw Zenoh pub/sub, and the highest
    /// telemetry rate one twin-core mirrors with no loss for fleets of 100 and 1000 robots.
    Telemetry(telemetry::TelemetryArgs),
    /// E-stop (command to robot halted) and trajectory command round-trip latency, idle and
    /// while a 1000-robot fleet floods telemetry.
    Commands(commands::CommandsArgs),
    /// The raw Zenoh subscriber of the latency baseline (started by `bench telemetry`).
    #[command(hide = true)]
    Sink(sink::SinkArgs),
}

pub async fn run(cmd: BenchCommand, zenoh: &ZenohArgs) -> anyhow::Result<()> {
    match cmd {
        BenchCommand::Telemetry(a) => telemetry::run(&a).await,
        BenchCommand::Commands(a) => commands::run(&a).await,
        BenchCommand::Sink(a) => sink::run(&a, zenoh).await,
    }
}
