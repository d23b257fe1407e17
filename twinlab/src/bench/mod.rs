//! `twinctl bench ...`: benchmarks that start the real binaries, print a table and write a
//! results file with the machine they ran on.

mod bridge;
mod commands;
mod hostile;
mod models;
mod raw;
mod ros2;
mod shard;
mod sink;
mod telemetry;
mod wiring;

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
    /// What floods from a hostile local client (ghost robots, forged readings, garbage, idle
    /// connections to the HMI and Foxglove) cost: the twin's RSS and the operator's e-stop
    /// latency before, during and after each.
    Hostile(hostile::HostileArgs),
    /// The sharded twin: a 2000-robot fleet on two agent processes mirrored by 1 and by 2
    /// `twin-core --shard` instances, per-instance throughput and take-over time.
    Shard(shard::ShardArgs),
    /// Device -> twin mirror latency of the Modbus TCP and OPC UA bridges (50 Hz polling of
    /// the emulated PLC) next to the emulator path.
    Bridge(bridge::BridgeArgs),
    /// Mirror -> ROS 2 subscriber (rclpy) latency through the gateway next to edge -> Zenoh
    /// subscriber in the same run, and the gateway's throughput for a fleet (100 robots at
    /// 50 Hz); in a network namespace of its own.
    Ros2(ros2::Ros2Args),
    /// Robot model folders: loading one from disk and fetching it over the mesh, next to raw
    /// Zenoh gets of the same files.
    Models(models::ModelsArgs),
    /// The harness wiring task's figures: the example blueprint laid through the twin.
    Wiring(wiring::WiringArgs),
    /// The raw Zenoh baseline of a fleet, publishing side: one site's keys at the fleet's
    /// rates and payload sizes, no Twinmesh code (`deploy/local-hosts.sh scale`).
    RawPub(raw::RawPubArgs),
    /// The raw Zenoh baseline of a fleet, subscribing side: rate, loss and latency of what
    /// arrives, one JSON line (`deploy/local-hosts.sh scale`).
    RawSub(raw::RawSubArgs),
    /// The raw Zenoh subscriber of the latency baseline (started by `bench telemetry`).
    #[command(hide = true)]
    Sink(sink::SinkArgs),
}

pub async fn run(cmd: BenchCommand, zenoh: &ZenohArgs) -> anyhow::Result<()> {
    match cmd {
        BenchCommand::Telemetry(a) => telemetry::run(&a).await,
        BenchCommand::Models(a) => models::run(&a).await,
        BenchCommand::Commands(a) => commands::run(&a).await,
        BenchCommand::Hostile(a) => hostile::run(&a).await,
        BenchCommand::Shard(a) => shard::run(&a).await,
        BenchCommand::Bridge(a) => bridge::run(&a).await,
        BenchCommand::Ros2(a) => ros2::run(&a).await,
        BenchCommand::Wiring(a) => wiring::run(&a).await,
        BenchCommand::RawPub(a) => raw::publish(&a, zenoh).await,
        BenchCommand::RawSub(a) => raw::subscribe(&a, zenoh).await,
        BenchCommand::Sink(a) => sink::run(&a, zenoh).await,
    }
}

/// The head of a results file: title, the command line, the machine.
fn results_head(title: &str, machine: &[String]) -> String {
    format!(
        "# {title}\n\nCommand: `{}`\n\nMachine:\n\n{}\n\n",
        std::env::args().collect::<Vec<_>>().join(" "),
        machine.join("\n")
    )
}

/// Writes a results file (creating its directory) and says where.
fn write_results(out: &std::path::Path, md: &str) -> anyhow::Result<()> {
    use anyhow::Context as _;
    if let Some(parent) = out.parent() {
        std::fs::create_dir_all(parent)?;
    }
    std::fs::write(out, md).with_context(|| format!("writing {}", out.display()))?;
    println!("results written to {}", out.display());
    Ok(())
}
