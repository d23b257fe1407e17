//! Typed publishers: one traffic class per kind of data.

use std::marker::PhantomData;

use protocol::Document;
use zenoh::bytes::Encoding;
use zenoh::qos::{CongestionControl, Priority};
use zenoh::Session;

use crate::LinkError;

/// The traffic classes of Twinmesh and their Zenoh `QoS`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Traffic {
    /// Telemetry: `Priority::Data`, congestion control `Drop` (a newer sample supersedes a
    /// dropped one; never stall the control loop).
    Telemetry,
    /// Events and alarms: `Priority::Data`, congestion control `Block` (none may be lost).
    Event,
    /// Commands: `Priority::InteractiveHigh`, `Block`, express (ahead of all monitoring data).
    Command,
    /// Safety commands (e-stop): `Priority::RealTime`, `Block`, express: ahead of everything.
    Safety,
}

impl Traffic {
    /// Zenoh priority of the class.
    #[must_use]
    pub fn priority(self) -> Priority {
        match self {
            Traffic::Telemetry | Traffic::Event => Priority::Data,
            Traffic::Command => Priority::InteractiveHigh,
            Traffic::Safety => Priority::RealTime,
        }
    }

    /// Zenoh congestion control of the class.
    #[must_use]
    pub fn congestion_control(self) -> CongestionControl {
        match self {
            Traffic::Telemetry => CongestionControl::Drop,
            Traffic::Event | Traffic::Command | Traffic::Safety => CongestionControl::Block,
        }
    }

    /// Whether messages of the class skip batching.
    #[must_use]
    pub fn express(self) -> bool {
        matches!(self, Traffic::Command | Traffic::Safety)
    }
}

/// A publisher of one document type on one key.
#[derive(Debug)]
pub struct TypedPublisher<T> {
    inner: Inner,
    _doc: PhantomData<fn(&T)>,
}

/// A plain Zenoh publisher, or zenoh-ext's advanced publisher with a cache of the last
/// samples, sequence numbers and sporadic heartbeats, from which an advanced subscriber
/// recovers what a partition made it miss.
enum Inner {
    Plain(zenoh::pubsub::Publisher<'static>),
    Cached(zenoh_ext::AdvancedPublisher<'static>),
}

impl std::fmt::Debug for Inner {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Inner::Plain(p) => write!(f, "Plain({})", p.key_expr()),
            Inner::Cached(p) => write!(f, "Cached({})", p.key_expr()),
        }
    }
}

/// Heartbeat period of cached publishers: the last sequence number is announced this often
/// (only when it changed), so a subscriber also recovers the last samples before a silence.
pub const HEARTBEAT: std::time::Duration = std::time::Duration::from_millis(500);

impl<T: Document> TypedPublisher<T> {
    /// Declares the publisher on `key` with the `QoS` of `traffic`.
    pub async fn declare(
        session: &Session,
        key: String,
        traffic: Traffic,
    ) -> Result<Self, LinkError> {
        Self::declare_cached(session, key, traffic, 0).await
    }

    /// Declares the publisher on `key`; with `cache_samples > 0` an advanced publisher keeping
    /// that many samples for recovery by advanced subscribers (needs timestamping, which
    /// [`crate::ZenohArgs`] turns on).
    pub async fn declare_cached(
        session: &Session,
        key: String,
        traffic: Traffic,
        cache_samples: usize,
    ) -> Result<Self, LinkError> {
        use zenoh_ext::AdvancedPublisherBuilderExt;
        let op = format!("declare publisher {key}");
        let builder = session
            .declare_publisher(key)
            .encoding(Encoding::APPLICATION_JSON)
            .priority(traffic.priority())
            .congestion_control(traffic.congestion_control())
            .express(traffic.express());
        let inner = if cache_samples == 0 {
            Inner::Plain(builder.await.map_err(|e| LinkError::zenoh(op, &e))?)
        } else {
            Inner::Cached(
                builder
                    .cache(zenoh_ext::CacheConfig::default().max_samples(cache_samples))
                    .sample_miss_detection(
                        zenoh_ext::MissDetectionConfig::default().sporadic_heartbeat(HEARTBEAT),
                    )
                    .await
                    .map_err(|e| LinkError::zenoh(op, &e))?,
            )
        };
        Ok(Self {
            inner,
            _doc: PhantomData,
        })
    }

    /// Encodes and publishes a document.
    pub async fn put(&self, doc: &T) -> Result<(), LinkError> {
        let bytes = protocol::encode(doc)?;
        self.put_encoded(bytes).await
    }

    /// Publishes bytes already produced by [`protocol::encode`] for this document type.
    pub async fn put_encoded(&self, bytes: Vec<u8>) -> Result<(), LinkError> {
        match &self.inner {
            Inner::Plain(p) => p.put(bytes).await,
            Inner::Cached(p) => p.put(bytes).await,
        }
        .map_err(|e| LinkError::zenoh(format!("put {}", self.key()), &e))
    }

    async fn matching(&self) -> bool {
        match &self.inner {
            Inner::Plain(p) => p.matching_status().await.is_ok_and(|m| m.matching()),
            Inner::Cached(p) => p.matching_status().await.is_ok_and(|m| m.matching()),
        }
    }

    /// Waits until a subscriber of this key is reachable, up to `timeout`; returns whether
    /// one is.
    pub async fn wait_matched(&self, timeout: std::time::Duration) -> bool {
        let deadline = tokio::time::Instant::now() + timeout;
        loop {
            if self.matching().await {
                return true;
            }
            if tokio::time::Instant::now() >= deadline {
                return false;
            }
            tokio::time::sleep(std::time::Duration::from_millis(5)).await;
        }
    }

    /// The key this publisher writes.
    #[must_use]
    pub fn key(&self) -> &str {
        match &self.inner {
            Inner::Plain(p) => p.key_expr().as_str(),
            Inner::Cached(p) => p.key_expr().as_str(),
        }
    }
}

/// Publishes one document on `key` once a subscriber for it is reachable, waiting up to
/// `timeout` for one to appear (peers learn about each other by gossip a few milliseconds
/// after a session opens; a command sent before that would reach nobody).
///
/// # Errors
/// [`LinkError::Unmatched`] when no subscriber appeared in time: the robot is offline or
/// unreachable, and the command was not sent.
pub async fn put_matched<T: Document>(
    session: &Session,
    key: &str,
    doc: &T,
    traffic: Traffic,
    timeout: std::time::Duration,
) -> Result<(), LinkError> {
    let publisher = TypedPublisher::<T>::declare(session, key.to_owned(), traffic).await?;
    let deadline = tokio::time::Instant::now() + timeout;
    loop {
        if publisher.matching().await {
            break;
        }
        if tokio::time::Instant::now() >= deadline {
            return Err(LinkError::Unmatched {
                key: key.to_owned(),
                timeout_ms: timeout.as_millis(),
            });
        }
        tokio::time::sleep(std::time::Duration::from_millis(2)).await;
    }
    publisher.put(doc).await
}
