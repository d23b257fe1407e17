//! The `train`, `model` and `registry` subcommands: training the models the twin runs,
//! publishing them and serving the registry.

use std::path::{Path, PathBuf};
use std::time::Duration;

use anyhow::Context;
use clap::Subcommand;
use cloud_analytics::registry::{self, RegistryConfig};
use meshlink::ZenohArgs;
use models::ModelDocument;
use protocol::keys;
use protocol::messages::analytics::PublishReply;

#[derive(Debug, Subcommand)]
pub enum ModelCommand {
    /// Publish a trained model file in the registry (it assigns the next version and
    /// announces it).
    Publish {
        /// The model document (JSON), as `train` writes it.
        file: PathBuf,
    },
    /// Fetch a model from the registry.
    Get {
        /// Model name (`drive-faults`, `gripper-current`).
        name: String,
        /// Version (default: the latest).
        #[arg(long)]
        version: Option<u32>,
        /// Write it here instead of printing a summary.
        #[arg(long)]
        out: Option<PathBuf>,
    },
}

/// `train <name>`: trains `drive-faults` (GA-BP) or `gripper-current` (PSO-BP) on the data
/// sets in `dir`, writes the document to `out`, and publishes it when asked.
pub async fn train(
    zenoh: &ZenohArgs,
    name: &str,
    dir: &Path,
    out: &Path,
    seed: u64,
    generations: Option<usize>,
    publish: bool,
) -> anyhow::Result<()> {
    let doc = match protocol::ModelName::parse(name) {
        protocol::ModelName::DriveFaults => {
            let set = cloud_analytics::dataset::load_drive(dir)?;
            let mut settings = cloud_analytics::diagnosis::Settings {
                seeds: vec![seed],
                ..Default::default()
            };
            if let Some(g) = generations {
                settings.ga.generations = g;
            }
            let bar = indicatif::ProgressBar::new(0).with_style(
                indicatif::ProgressStyle::with_template("{prefix:>10} [{bar:40}] {pos}/{len}")?,
            );
            let doc = tokio::task::block_in_place(|| {
                cloud_analytics::train::drive_faults(&set, &settings, |stage, done, total| {
                    bar.set_prefix(stage.to_owned());
                    bar.set_length(total as u64);
                    bar.set_position(done as u64);
                })
            });
            bar.finish_and_clear();
            doc
        }
        protocol::ModelName::GripperCurrent => {
            let (meta, rows) = cloud_analytics::dataset::load_gripper_rows(dir)?;
            let bar = indicatif::ProgressBar::new(200).with_style(
                indicatif::ProgressStyle::with_template("{prefix:>10} [{bar:40}] {pos}/{len}")?,
            );
            bar.set_prefix("PSO");
            let doc = cloud_analytics::train::gripper_current(&rows, &meta.sha256, seed, |i| {
                bar.set_position(i as u64);
            });
            bar.finish_and_clear();
            doc
        }
        protocol::ModelName::Other(other) => anyhow::bail!(
            "unknown model `{other}`; known: {}",
            protocol::ModelName::KNOWN
                .iter()
                .map(protocol::ModelName::as_str)
                .collect::<Vec<_>>()
                .join(", ")
        ),
    };
    doc.check()?;
    std::fs::write(out, protocol::encode(&doc)?)
        .with_context(|| format!("writing {}", out.display()))?;
    let metrics: Vec<String> = doc
        .metrics
        .iter()
        .map(|(k, v)| format!("{k} {v:.4}"))
        .collect();
    println!(
        "trained {} ({}, {}-{}-{}): {}; written to {}",
        doc.name,
        doc.algorithm,
        doc.network.n_in,
        doc.network.n_hidden,
        doc.network.n_out,
        metrics.join(", "),
        out.display()
    );
    if publish {
        publish_file(zenoh, out).await?;
    }
    Ok(())
}

async fn publish_file(zenoh: &ZenohArgs, file: &Path) -> anyhow::Result<()> {
    let bytes = std::fs::read(file).with_context(|| format!("reading {}", file.display()))?;
    let doc: ModelDocument = protocol::decode(&bytes)
        .with_context(|| format!("{} is not a model document", file.display()))?;
    let session = meshlink::open_session(zenoh).await?;
    meshlink::query::wait_matched(
        &session,
        &keys::model_publish(&doc.name),
        Duration::from_secs(10),
    )
    .await
    .context("no model registry is reachable (start `cloud-analytics registry`)")?;
    let reply: PublishReply = meshlink::query::call(
        &session,
        &keys::model_publish(&doc.name),
        &doc,
        Duration::from_secs(10),
    )
    .await
    .with_context(|| format!("publishing {} (is a registry running?)", doc.name))?;
    println!(
        "published {} v{}",
        reply.announcement.name, reply.announcement.model_version
    );
    let _ = session.close().await;
    Ok(())
}

pub async fn model(zenoh: &ZenohArgs, cmd: ModelCommand) -> anyhow::Result<()> {
    match cmd {
        ModelCommand::Publish { file } => publish_file(zenoh, &file).await,
        ModelCommand::Get { name, version, out } => {
            let session = meshlink::open_session(zenoh).await?;
            let key = keys::model(&name, version);
            meshlink::query::wait_matched(&session, &key, Duration::from_secs(10))
                .await
                .context("no model registry is reachable (start `cloud-analytics registry`)")?;
            let doc: ModelDocument =
                meshlink::query::get_one(&session, &key, Duration::from_secs(5))
                    .await
                    .with_context(|| format!("getting {key}"))?;
            match out {
                Some(path) => std::fs::write(&path, protocol::encode(&doc)?)
                    .with_context(|| format!("writing {}", path.display()))?,
                None => println!(
                    "{} v{} ({}, {}-{}-{}, data set {}): {}",
                    doc.name,
                    doc.model_version,
                    doc.algorithm,
                    doc.network.n_in,
                    doc.network.n_hidden,
                    doc.network.n_out,
                    doc.dataset_sha256,
                    serde_json::to_string(&doc.metrics)?
                ),
            }
            let _ = session.close().await;
            Ok(())
        }
    }
}

pub async fn serve(zenoh: ZenohArgs, dir: PathBuf) -> anyhow::Result<()> {
    registry::run(RegistryConfig { dir, zenoh }, meshlink::shutdown::signal())
        .await
        .context("cloud-analytics registry failed")
}
