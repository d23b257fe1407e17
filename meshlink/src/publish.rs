//! Typed publishers: one traffic class per kind of data.

use std::marker::PhantomData;

use protocol::catalogue::{CommandDocument, TelemetryDocument};
use protocol::{keys, Command, Document};
use zenoh::bytes::Encoding;
use zenoh::qos::{CongestionControl, Priority};
use zenoh::Session;

use crate::LinkError;

/// The traffic classes of Twinmesh ([`protocol::TrafficClass`]); [`Qos`] gives their Zenoh
/// `QoS`.
pub use protocol::TrafficClass as Traffic;

/// The Zenoh `QoS` of a traffic class:
///
/// | class | priority | congestion control | express |
/// |---|---|---|---|
/// | telemetry | `Data` | `Drop` (a newer sample supersedes a dropped one; never stall the control loop) | no |
/// | events and alarms | `Data` | `Block` (none may be lost) | no |
/// | commands | `InteractiveHigh` | `Block` | yes (ahead of all monitoring data) |
/// | safety (e-stop) | `RealTime` | `Block` | yes (ahead of everything) |
pub trait Qos {
    /// Zenoh priority of the class.
    fn priority(self) -> Priority;
    /// Zenoh congestion control of the class.
    fn congestion_control(self) -> CongestionControl;
    /// Whether messages of the class skip batching.
    fn express(self) -> bool;
}

impl Qos for Traffic {
    fn priority(self) -> Priority {
        match self {
            Traffic::Telemetry | Traffic::Event => Priority::Data,
            Traffic::Command => Priority::InteractiveHigh,
            Traffic::Safety => Priority::RealTime,
        }
    }

    fn congestion_control(self) -> CongestionControl {
        match self {
            Traffic::Telemetry => CongestionControl::Drop,
            Traffic::Event | Traffic::Command | Traffic::Safety => CongestionControl::Block,
        }
    }

    fn express(self) -> bool {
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

impl Inner {
    async fn declare(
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
        Ok(if cache_samples == 0 {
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
        })
    }

    async fn put(&self, bytes: Vec<u8>) -> Result<(), LinkError> {
        match self {
            Inner::Plain(p) => p.put(bytes).await,
            Inner::Cached(p) => p.put(bytes).await,
        }
        .map_err(|e| LinkError::zenoh(format!("put {}", self.key()), &e))
    }

    async fn matching(&self) -> bool {
        match self {
            Inner::Plain(p) => p.matching_status().await.is_ok_and(|m| m.matching()),
            Inner::Cached(p) => p.matching_status().await.is_ok_and(|m| m.matching()),
        }
    }

    async fn wait_matched(&self, timeout: std::time::Duration, poll: std::time::Duration) -> bool {
        let deadline = tokio::time::Instant::now() + timeout;
        loop {
            if self.matching().await {
                return true;
            }
            if tokio::time::Instant::now() >= deadline {
                return false;
            }
            tokio::time::sleep(poll).await;
        }
    }

    fn key(&self) -> &str {
        match self {
            Inner::Plain(p) => p.key_expr().as_str(),
            Inner::Cached(p) => p.key_expr().as_str(),
        }
    }
}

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
        Ok(Self {
            inner: Inner::declare(session, key, traffic, cache_samples).await?,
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
        self.inner.put(bytes).await
    }

    /// Waits until a subscriber of this key is reachable, up to `timeout`; returns whether
    /// one is.
    pub async fn wait_matched(&self, timeout: std::time::Duration) -> bool {
        self.inner
            .wait_matched(timeout, std::time::Duration::from_millis(5))
            .await
    }

    /// The key this publisher writes.
    #[must_use]
    pub fn key(&self) -> &str {
        self.inner.key()
    }
}

/// Sends a command to `robot` once its command subscriber is reachable, waiting up to
/// `timeout` for it (peers learn about each other by gossip a few milliseconds after a session
/// opens; a command sent before that would reach nobody). The key, the encoding and the
/// traffic class come from the command ([`Command::key`], [`Command::traffic`]): an e-stop
/// always goes at `RealTime`, whoever sends it.
///
/// # Errors
/// [`LinkError::Unmatched`] when no subscriber appeared in time: the robot is offline or
/// unreachable, and the command was not sent.
pub async fn send_command(
    session: &Session,
    robot: &str,
    command: &Command,
    timeout: std::time::Duration,
) -> Result<(), LinkError> {
    let key = command.key(robot);
    let bytes = command.encode()?;
    let publisher = Inner::declare(session, key.clone(), command.traffic(), 0).await?;
    if !publisher
        .wait_matched(timeout, std::time::Duration::from_millis(2))
        .await
    {
        return Err(LinkError::Unmatched {
            key,
            timeout_ms: timeout.as_millis(),
        });
    }
    publisher.put(bytes).await
}

impl<T: TelemetryDocument> TypedPublisher<T> {
    /// A publisher of `robot`'s `T` telemetry, on its stream's key with the stream's traffic
    /// class; with `cache_samples > 0` cached for recovery ([`TypedPublisher::declare_cached`]).
    pub async fn telemetry(
        session: &Session,
        robot: &str,
        cache_samples: usize,
    ) -> Result<Self, LinkError> {
        let key = keys::telemetry(robot, T::STREAM);
        Self::declare_cached(session, key, T::STREAM.traffic(), cache_samples).await
    }
}

impl<T: CommandDocument> TypedPublisher<T> {
    /// A publisher of `T` commands to `robot` (repeated twists, gripper steps), on the
    /// command's key with its traffic class.
    pub async fn command(session: &Session, robot: &str) -> Result<Self, LinkError> {
        Self::declare(session, keys::command(robot, T::KIND), T::KIND.traffic()).await
    }
}

/// A stream of twist commands for a control loop (teleoperation, the experiments' trackers, the
/// twin's drive service): opening it sends a stop and waits until the robot's command
/// subscriber is reachable (so nothing goes into the void); every command then holds for
/// `hold_s`, so a loop that dies stops the robot.
#[derive(Debug)]
pub struct TwistStream {
    publisher: TypedPublisher<protocol::messages::command::TwistCommand>,
    issuer: String,
    hold_s: f64,
}

impl TwistStream {
    /// Opens the stream to `robot`, waiting up to `timeout` for its controller.
    ///
    /// # Errors
    /// The robot's command subscriber is not reachable, or Zenoh failed.
    pub async fn open(
        session: &Session,
        robot: &str,
        issuer: impl Into<String>,
        hold_s: f64,
        timeout: std::time::Duration,
    ) -> Result<Self, LinkError> {
        let issuer = issuer.into();
        let stop = Self::twist(&issuer, 0.0, 0.0, hold_s);
        send_command(session, robot, &Command::Twist(stop), timeout).await?;
        Ok(Self {
            publisher: TypedPublisher::command(session, robot).await?,
            issuer,
            hold_s,
        })
    }

    fn twist(
        issuer: &str,
        linear: f64,
        angular: f64,
        hold_s: f64,
    ) -> protocol::messages::command::TwistCommand {
        protocol::messages::command::TwistCommand {
            header: protocol::messages::command::CommandHeader::now(issuer),
            linear,
            angular,
            timeout_s: hold_s,
        }
    }

    /// Sends one twist.
    ///
    /// # Errors
    /// Zenoh failed.
    pub async fn send(&self, linear: f64, angular: f64) -> Result<(), LinkError> {
        self.publisher
            .put(&Self::twist(&self.issuer, linear, angular, self.hold_s))
            .await
    }
}
