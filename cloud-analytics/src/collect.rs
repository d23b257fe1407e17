//! Collecting telemetry documents from the mesh into a JSON-lines file.

use std::future::Future;
use std::io::Write;
use std::path::PathBuf;

use meshlink::{LinkError, ZenohArgs};
use protocol::keys;
use protocol::messages::telemetry::Stream;
use protocol::Telemetry;

/// What to collect.
#[derive(Debug, Clone)]
pub struct CollectConfig {
    /// Robot id, or `*` for every robot.
    pub robot: String,
    /// Stream.
    pub stream: Stream,
    /// Stop after this many valid documents.
    pub count: u64,
    /// Output file (JSON lines).
    pub out: PathBuf,
    /// Zenoh flags.
    pub zenoh: ZenohArgs,
}

/// What a collection produced.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct CollectSummary {
    /// Documents written.
    pub written: u64,
    /// Documents rejected by the codec.
    pub rejected: u64,
}

/// Errors of a collection.
#[derive(Debug, thiserror::Error)]
pub enum CollectError {
    /// Bad configuration.
    #[error("invalid configuration: {0}")]
    Config(String),
    /// Zenoh failed.
    #[error(transparent)]
    Link(#[from] LinkError),
    /// Writing the output failed.
    #[error("writing {path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// Why.
        #[source]
        source: std::io::Error,
    },
}

/// Collects until `count` documents are written or `shutdown` resolves.
pub async fn run(
    config: CollectConfig,
    shutdown: impl Future<Output = ()>,
) -> Result<CollectSummary, CollectError> {
    if config.robot != "*" {
        keys::validate_robot_id(&config.robot).map_err(|e| CollectError::Config(e.to_string()))?;
    }
    let io = |source| CollectError::Io {
        path: config.out.display().to_string(),
        source,
    };
    let mut out = std::io::BufWriter::new(std::fs::File::create(&config.out).map_err(io)?);
    let session = meshlink::open_session(&config.zenoh).await?;
    let key = keys::telemetry(&config.robot, config.stream);
    let sub = session
        .declare_subscriber(key.clone())
        .await
        .map_err(|e| LinkError::zenoh(format!("declare subscriber {key}"), &e))?;
    tracing::info!(
        "collecting {} documents from {key} into {}",
        config.count,
        config.out.display()
    );
    let mut summary = CollectSummary::default();
    tokio::pin!(shutdown);
    while summary.written < config.count {
        tokio::select! {
            () = &mut shutdown => break,
            sample = sub.recv_async() => {
                let Ok(sample) = sample else { break };
                let bytes = sample.payload().to_bytes();
                match Telemetry::decode(config.stream, &bytes) {
                    Ok(_) => {
                        out.write_all(&bytes).map_err(io)?;
                        out.write_all(b"\n").map_err(io)?;
                        summary.written += 1;
                    }
                    Err(e) => {
                        summary.rejected += 1;
                        tracing::warn!(key = %sample.key_expr(), "rejected: {e}");
                    }
                }
            }
        }
    }
    out.flush().map_err(io)?;
    drop(sub);
    let _ = session.close().await;
    Ok(summary)
}
