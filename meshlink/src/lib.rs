//! Zenoh plumbing shared by every Twinmesh node and tool.
//!
//! * [`ZenohArgs`]: the `--connect`, `--listen`, `--zenoh-config` flags every binary takes, and
//!   the [`zenoh::Config`] they build (multicast scouting off unless asked for);
//! * [`publish`]: typed publishers that encode with [`protocol::encode`] and declare
//!   `application/json`, at the priority and congestion control of their traffic class;
//! * [`query`]: typed `get` helpers that decode replies and error replies;
//! * [`recovery`]: telemetry subscribers that recover what a partition made them miss;
//! * [`shutdown`]: the shutdown signal binaries pass into `run(config, shutdown)`.
//!
//! One Zenoh session per process: binaries open it once with [`open_session`] and hand it to
//! the node.

pub mod args;
pub mod machine;
pub mod publish;
pub mod query;
pub mod recovery;
pub mod shutdown;

pub use args::{ZenohArgs, ZenohMode};
pub use publish::{Traffic, TypedPublisher};

/// Errors of the Zenoh plumbing.
#[derive(Debug, thiserror::Error)]
pub enum LinkError {
    /// The Zenoh configuration could not be built.
    #[error("zenoh configuration: {0}")]
    Config(String),
    /// A Zenoh operation failed.
    #[error("zenoh {op}: {message}")]
    Zenoh {
        /// The operation, e.g. `open session`, `declare publisher fleet/x/telemetry/joints`.
        op: String,
        /// Zenoh's message.
        message: String,
    },
    /// Nobody subscribes to a key a command had to reach.
    #[error("nobody subscribes to `{key}` (waited {timeout_ms} ms): the robot is offline or unreachable; nothing was sent")]
    Unmatched {
        /// The key.
        key: String,
        /// How long we waited.
        timeout_ms: u128,
    },
    /// Nobody serves a key a query had to reach.
    #[error("nobody serves `{key}` (waited {timeout_ms} ms): is twin-core (or the service) running and reachable? nothing was asked")]
    NoQueryable {
        /// The key.
        key: String,
        /// How long we waited.
        timeout_ms: u128,
    },
    /// A document could not be encoded.
    #[error(transparent)]
    Encode(#[from] protocol::codec::EncodeError),
}

impl LinkError {
    /// Wraps a Zenoh error with the operation that failed.
    pub fn zenoh(op: impl Into<String>, err: &zenoh::Error) -> Self {
        Self::Zenoh {
            op: op.into(),
            message: without_location(&err.to_string()),
        }
    }
}

/// Zenoh's message without the source location its errors end with (`... at
/// /root/.cargo/registry/.../orchestrator.rs:447.`): a user reads what failed, not where in
/// Zenoh.
fn without_location(message: &str) -> String {
    let cut = message
        .rfind(" at ")
        .filter(|&i| {
            let tail = message[i + 4..].trim_end_matches('.');
            tail.rsplit_once(':').is_some_and(|(file, line)| {
                std::path::Path::new(file)
                    .extension()
                    .is_some_and(|x| x == "rs")
                    && line.chars().all(|c| c.is_ascii_digit())
            })
        })
        .map_or(message, |i| &message[..i]);
    cut.trim_end().to_owned()
}

/// Opens the process's one Zenoh session from the common flags, and logs the endpoints it
/// listens on (`listening on tcp/127.0.0.1:40123`): with port 0 in `--listen` that line is
/// where a supervisor (the integration tests' harness) learns the port the listener got.
pub async fn open_session(args: &ZenohArgs) -> Result<zenoh::Session, LinkError> {
    let config = args.to_config()?;
    let session = zenoh::open(config)
        .await
        .map_err(|e| LinkError::zenoh("open session", &e))?;
    let endpoints = listening(&session).await;
    if !endpoints.is_empty() {
        tracing::info!("listening on {}", endpoints.join(" "));
    }
    Ok(session)
}

/// The endpoints `session` listens on, as bound (a port-0 listener shows its port); a
/// listener on an unspecified address (`0.0.0.0`) shows each non-loopback interface.
pub async fn listening(session: &zenoh::Session) -> Vec<String> {
    session
        .info()
        .locators()
        .await
        .iter()
        .map(ToString::to_string)
        .collect()
}

/// The multi-thread tokio runtime every Twinmesh binary runs on (Zenoh needs one).
pub fn runtime() -> std::io::Result<tokio::runtime::Runtime> {
    tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()
}

/// `<binary> --markdown-help` (as the only argument): prints the binary's command-line
/// reference in Markdown, every subcommand and flag from its clap definition, and exits. The
/// user guide's CLI reference pages are generated from it. Call it before parsing.
pub fn markdown_help<C: clap::CommandFactory>() {
    let mut args = std::env::args().skip(1);
    if args.next().as_deref() == Some("--markdown-help") && args.next().is_none() {
        let options = clap_markdown::MarkdownOptions::new()
            .show_footer(false)
            .show_table_of_contents(true);
        print!("{}", clap_markdown::help_markdown_custom::<C>(&options));
        std::process::exit(0);
    }
}

/// Installs the `tracing` subscriber of a binary: human-readable logs on stderr, filtered by
/// `RUST_LOG` (default `info`, with Zenoh's own logs at `warn`).
pub fn init_tracing() {
    // RustDDS warns of every reader it has no locator for yet during discovery, and
    // ros2-client of every topic it creates: the gateway says what matters itself.
    init_tracing_with("info,zenoh=warn,zenoh_transport=warn,rustdds=error,ros2_client=error");
}

/// Installs the `tracing` subscriber with `default` as the filter when `RUST_LOG` is unset.
pub fn init_tracing_with(default: &str) {
    let filter = tracing_subscriber::EnvFilter::try_from_default_env()
        .unwrap_or_else(|_| tracing_subscriber::EnvFilter::new(default));
    let _ = tracing_subscriber::fmt()
        .with_env_filter(filter)
        .with_writer(std::io::stderr)
        .try_init();
}

#[cfg(test)]
mod without_location_tests {
    use super::without_location;

    #[test]
    fn zenohs_source_locations_are_cut_from_its_messages() {
        assert_eq!(
            without_location(
                "Unable to connect to any of [Single(tcp/127.0.0.1:9)]!  at /root/.cargo/registry/src/x/zenoh-1.10.2/src/net/runtime/orchestrator.rs:447."
            ),
            "Unable to connect to any of [Single(tcp/127.0.0.1:9)]!"
        );
        assert_eq!(without_location("meet me at noon"), "meet me at noon");
    }
}
