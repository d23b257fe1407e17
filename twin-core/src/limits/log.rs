//! Log lines a client can cause, limited: [`RateLog`] for our own repeated lines, and the
//! `tracing` layer of [`init_tracing`] for every line of the listeners' code and libraries
//! (the Foxglove SDK writes one ERROR line per unknown channel of a subscribe, async-opcua one
//! per failed accept): [`BURST`] lines per call site per [`super::LOG_INTERVAL`], then one line
//! with the count of those left out.

use std::collections::HashMap;
use std::hash::{Hash, Hasher};
use std::time::{Duration, Instant};

use parking_lot::Mutex;
use tracing::{Event, Subscriber};
use tracing_subscriber::layer::{Context, SubscriberExt};
use tracing_subscriber::util::SubscriberInitExt;
use tracing_subscriber::Layer;

use super::LOG_INTERVAL;

/// A line written at most once per interval; `log` counts the calls left out in between.
#[derive(Debug)]
pub struct RateLog {
    interval: Duration,
    state: Mutex<(Option<Instant>, u64)>,
}

impl RateLog {
    /// At most one line per `interval`.
    #[must_use]
    pub const fn new(interval: Duration) -> Self {
        Self {
            interval,
            state: Mutex::new((None, 0)),
        }
    }

    /// Calls `emit` with the number of calls left out since its last line, or counts this
    /// one as left out when the last line is younger than the interval.
    pub fn log(&self, emit: impl FnOnce(u64)) {
        let mut s = self.state.lock();
        match s.0 {
            Some(t) if t.elapsed() < self.interval => s.1 += 1,
            _ => {
                let more = s.1;
                *s = (Some(Instant::now()), 0);
                drop(s);
                emit(more);
            }
        }
    }
}

/// Lines of one call site written per interval before the rest are left out.
pub const BURST: u32 = 20;

/// The targets whose lines are limited: the listeners' code and the libraries behind them,
/// and every part of the twin a mesh client's traffic reaches (Zenoh itself, the services and
/// the intake, the models and learned state, the recorder, the ROS 2 gateway). The operators'
/// controls (`twin_core::audit`) are not.
const LIMITED: [&str; 32] = [
    "zenoh",
    "zenoh_transport",
    "zenoh_link_tcp",
    "zenoh_link_tls",
    "zenoh_ext",
    "twin_core::serving",
    "twin_core::services",
    "twin_core::intake",
    "twin_core::mirror",
    "twin_core::analytics",
    "twin_core::learned",
    "twin_core::execute",
    "recorder",
    "ros2_gateway",
    "foxglove",
    "opcua",
    "opcua_client",
    "opcua_core",
    "opcua_crypto",
    "opcua_nodes",
    "opcua_server",
    "opcua_types",
    "tungstenite",
    "tokio_tungstenite",
    "hyper",
    "axum",
    "rustls",
    "tokio_rustls",
    "twin_core::hmi",
    "twin_core::foxglove_live",
    "twin_core::opcua_robotics",
    "twin_core::limits",
];

/// The target of the summaries (never limited).
const SUMMARY: &str = "twin_core::limits::log";

fn limited(target: &str) -> bool {
    target != SUMMARY
        && LIMITED.iter().any(|t| {
            target
                .strip_prefix(t)
                .is_some_and(|rest| rest.is_empty() || rest.starts_with("::"))
        })
}

#[derive(Debug)]
struct Window {
    written: u32,
    left_out: u64,
    site: String,
}

/// The layer that leaves out a call site's lines past [`BURST`] per interval.
#[derive(Debug)]
struct Limiter {
    windows: &'static Mutex<HashMap<u64, Window>>,
}

impl<S: Subscriber> Layer<S> for Limiter {
    fn event_enabled(&self, event: &Event<'_>, _: Context<'_, S>) -> bool {
        let m = event.metadata();
        if !limited(m.target()) {
            return true;
        }
        // Lines bridged from the `log` crate share one call site per level: their file and
        // line tell them apart.
        let mut h = std::collections::hash_map::DefaultHasher::new();
        (m.target(), m.file(), m.line(), m.level().as_str()).hash(&mut h);
        let mut windows = self.windows.lock();
        let w = windows.entry(h.finish()).or_insert_with(|| Window {
            written: 0,
            left_out: 0,
            site: format!(
                "{} ({}:{})",
                m.target(),
                m.file().unwrap_or("?"),
                m.line().unwrap_or(0)
            ),
        });
        if w.written < BURST {
            w.written += 1;
            true
        } else {
            w.left_out += 1;
            false
        }
    }
}

/// Starts a new interval: the counts of the lines left out in the last one.
fn roll(windows: &Mutex<HashMap<u64, Window>>) -> Vec<(String, u64)> {
    let mut w = windows.lock();
    let out = w
        .values()
        .filter(|w| w.left_out > 0)
        .map(|w| (w.site.clone(), w.left_out))
        .collect();
    w.clear();
    out
}

/// Installs the `tracing` subscriber (stderr, the filter of `RUST_LOG` or else `default`) with
/// the limit on the listeners' lines; a thread writes the counts left out once per interval.
pub fn init_tracing(default: &str) {
    let filter = tracing_subscriber::EnvFilter::try_from_default_env()
        .unwrap_or_else(|_| tracing_subscriber::EnvFilter::new(default));
    let windows: &'static Mutex<HashMap<u64, Window>> =
        Box::leak(Box::new(Mutex::new(HashMap::new())));
    let installed = tracing_subscriber::registry()
        .with(filter)
        .with(Limiter { windows })
        .with(tracing_subscriber::fmt::layer().with_writer(std::io::stderr))
        .try_init()
        .is_ok();
    if installed {
        let spawned = std::thread::Builder::new()
            .name("log-limit".into())
            .spawn(move || loop {
                std::thread::sleep(LOG_INTERVAL);
                for (site, n) in roll(windows) {
                    tracing::warn!(
                        target: SUMMARY,
                        "left out {n} log lines of {site} in the last {} s (at most {BURST} \
                         per call site)",
                        LOG_INTERVAL.as_secs()
                    );
                }
            });
        if let Err(e) = spawned {
            tracing::warn!(target: SUMMARY, "the log limit's thread did not start: {e}");
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_rate_log_writes_once_per_interval_and_counts_the_rest() {
        let r = RateLog::new(Duration::from_secs(3600));
        let mut lines = Vec::new();
        for _ in 0..5 {
            r.log(|more| lines.push(more));
        }
        assert_eq!(lines, [0]);
        let r = RateLog::new(Duration::ZERO);
        r.log(|_| {});
        let mut more = None;
        r.log(|m| more = Some(m));
        assert_eq!(more, Some(0));
    }

    #[test]
    fn only_the_targets_a_client_reaches_are_limited() {
        for t in [
            "foxglove::websocket::connected_client",
            "opcua_server::server",
            "tungstenite",
            "twin_core::hmi::api",
            "twin_core::limits",
            "twin_core::mirror",
            "twin_core::serving",
            "zenoh",
            "zenoh_transport::unicast",
        ] {
            assert!(limited(t), "{t}");
        }
        for t in [
            "foxglovex",
            "twin_core::hmix",
            "twin_core::audit",
            "twin_core::safety",
            "twin_core::housekeeping",
            SUMMARY,
        ] {
            assert!(!limited(t), "{t}");
        }
    }
}
