//! `twin-core`: mirrors every robot of the mesh and answers twin queries.

use anyhow::Context;
use clap::Parser;
use meshlink::ZenohArgs;
use twin_core::TwinConfig;

/// Mirror every robot's telemetry and serve `twin/<robot>/state` over Zenoh.
#[derive(Debug, Parser)]
#[command(name = "twin-core", version, about)]
struct Cli {
    /// Instance id (the `<instance>` of `twin/@core/<instance>/stats`).
    #[arg(long, default_value = "twin-core")]
    instance: String,
    #[command(flatten)]
    zenoh: ZenohArgs,
}

fn main() -> anyhow::Result<()> {
    meshlink::init_tracing();
    let cli = Cli::parse();
    let config = TwinConfig {
        instance: cli.instance,
        zenoh: cli.zenoh,
    };
    let runtime = meshlink::runtime().context("starting the tokio runtime")?;
    runtime
        .block_on(twin_core::run(config, meshlink::shutdown::signal()))
        .context("twin-core failed")
}
