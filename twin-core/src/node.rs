//! twin-core's Zenoh side: the intake and its consumers, the telemetry and liveliness
//! subscribers that feed the mirror (one on the whole fleet, or with `--shard` one per owned
//! robot, see `owned`), the sharded twin's membership; the queryables are declared by
//! `serving`.

use std::future::Future;
use std::sync::Arc;

use meshlink::LinkError;
use protocol::keys::{self, ParsedKey};
use zenoh::sample::SampleKind;
use zenoh::Session;

use crate::config::TwinConfig;
use crate::execute::Executor;
use crate::intake::Intake;
use crate::mirror::Mirror;
use crate::safety::Changed;
use crate::services::rehearse::ServoModels;
use crate::shard::Shard;
use crate::taps::Taps;
use protocol::messages::telemetry::{Severity, Stream};

/// Errors of a twin-core process.
#[derive(Debug, thiserror::Error)]
pub enum TwinError {
    /// Bad configuration.
    #[error("invalid configuration: {0}")]
    Config(String),
    /// Zenoh failed.
    #[error(transparent)]
    Link(#[from] LinkError),
}

/// A running twin: its mirror and its Zenoh declarations. Dropping it undeclares everything.
#[derive(Debug)]
pub struct TwinCore {
    mirror: Arc<Mirror>,
    models: Arc<ServoModels>,
    instance: String,
    shard: Arc<Shard>,
    _membership: Option<(
        zenoh::liveliness::LivelinessToken,
        zenoh::pubsub::Subscriber<()>,
    )>,
    /// The one subscriber on the whole fleet's telemetry (`None` for a shard member: its
    /// per-robot subscribers live in the task that follows ownership).
    _telemetry: Option<meshlink::recovery::TelemetrySubscriber>,
    _liveliness: zenoh::pubsub::Subscriber<()>,
    analytics: crate::analytics::Analytics,
    recorder: Option<recorder::Recorder>,
    hmi: Option<crate::hmi::Hmi>,
    ros2: Option<Arc<ros2_gateway::Gateway>>,
    /// The rosbag2 recording (`--record-profile ros2`), closed when the twin stops.
    bag: Option<Arc<dyn ros2_gateway::UpdateSink>>,
    /// The live Foxglove server (`--foxglove`).
    foxglove: Option<Arc<crate::foxglove_live::FoxgloveLive>>,
    /// The OPC UA Robotics server (`--opcua`).
    opcua: Option<Arc<crate::opcua_robotics::OpcuaRobotics>>,
    tasks: Vec<tokio::task::JoinHandle<()>>,
}

impl TwinCore {
    /// Declares the twin's subscribers and queryables on `session`.
    pub async fn start(session: &Session, config: &TwinConfig) -> Result<Self, TwinError> {
        config.validate().map_err(TwinError::Config)?;
        let mirror = Arc::new(Mirror::with_admission(config.admission.clone()));
        let taps = Arc::new(Taps::default());
        let models = Arc::new(ServoModels::default());

        let mut tasks = Vec::new();
        let (learned, restorer) = crate::learned::Learned::start(
            session,
            &config.instance,
            Arc::clone(&models),
            Arc::clone(&mirror),
        );
        tasks.push(restorer);
        let owned = config
            .shard
            .then(|| Arc::new(crate::owned::Owned::default()));
        let (shard, membership) = if let Some(owned) = &owned {
            let shard = Arc::new(Shard::member(&config.instance));
            let membership = join_shard(session, &shard, &config.instance, owned).await?;
            (shard, Some(membership))
        } else {
            (Arc::new(Shard::whole(&config.instance)), None)
        };

        let Consumers {
            intake,
            analytics,
            recorder,
            hmi_events,
            ros2,
            bag,
            foxglove,
            opcua,
        } = consumers(session, config, (&mirror, &shard, &taps), &mut tasks).await?;
        let intake = Arc::new(intake);
        tasks.extend(crate::housekeeping::spawn(session, &mirror, &intake));
        let liveliness = follow_robots(
            session,
            Arc::clone(&mirror),
            owned.clone(),
            Arc::clone(&learned),
        )
        .await?;
        let telemetry = telemetry_subscriptions(
            session,
            config,
            owned,
            (&intake, &shard, &taps, &mirror, &learned),
            &mut tasks,
        )
        .await?;

        let executor = Executor {
            session: session.clone(),
            mirror: Arc::clone(&mirror),
            taps,
            models: Arc::clone(&models),
            learned,
            issuer: format!("twin-core/{}", config.instance),
        };
        tasks.extend(
            crate::serving::declare_services(
                session,
                executor,
                Arc::clone(&shard),
                (&analytics, &intake),
                config,
                ros2.iter()
                    .map(|g| ("ros2", Arc::clone(g.stats())))
                    .chain(bag.iter().map(|b| ("rosbag2", Arc::clone(b.stats()))))
                    .collect(),
            )
            .await?,
        );
        let hmi = start_hmi(session, config, &mirror, &analytics, hmi_events).await?;

        tracing::info!(instance = %config.instance, "twin-core serving {} and {}", keys::TWIN_STATE_ALL, keys::twin_stats(&config.instance));
        Ok(Self {
            mirror,
            models,
            instance: config.instance.clone(),
            shard,
            _membership: membership,
            _telemetry: telemetry,
            _liveliness: liveliness,
            analytics,
            recorder,
            hmi,
            ros2,
            bag,
            foxglove,
            opcua,
            tasks,
        })
    }

    /// The ROS 2 gateway's counters, when it runs (`--ros2`).
    #[must_use]
    pub fn ros2_stats(&self) -> Option<&Arc<ros2_gateway::GatewayStats>> {
        self.ros2.as_ref().map(|g| g.stats())
    }

    /// The recorder's counters, when recording.
    #[must_use]
    pub fn recorder_stats(&self) -> Option<&recorder::RecorderStats> {
        self.recorder.as_ref().map(|r| &*r.stats)
    }

    /// The web HMI's address, when serving it.
    #[must_use]
    pub fn http_addr(&self) -> Option<std::net::SocketAddr> {
        self.hmi.as_ref().map(|h| h.addr)
    }

    /// The live Foxglove server, when serving it (`--foxglove`).
    #[must_use]
    pub fn foxglove(&self) -> Option<&Arc<crate::foxglove_live::FoxgloveLive>> {
        self.foxglove.as_ref()
    }

    /// The OPC UA Robotics server, when serving it (`--opcua`).
    #[must_use]
    pub fn opcua(&self) -> Option<&Arc<crate::opcua_robotics::OpcuaRobotics>> {
        self.opcua.as_ref()
    }

    /// The models in use.
    #[must_use]
    pub fn deployed(&self) -> &crate::analytics::Deployed {
        &self.analytics.deployed
    }

    /// The mirror.
    #[must_use]
    pub fn mirror(&self) -> &Arc<Mirror> {
        &self.mirror
    }

    /// The servo models the twin rehearses with, per robot.
    #[must_use]
    pub fn models(&self) -> &Arc<ServoModels> {
        &self.models
    }

    /// Instance id.
    #[must_use]
    pub fn instance(&self) -> &str {
        &self.instance
    }

    /// Which robots this instance owns.
    #[must_use]
    pub fn shard(&self) -> &Arc<Shard> {
        &self.shard
    }
}

/// The web HMI, when serving it (`--http`).
async fn start_hmi(
    session: &Session,
    config: &TwinConfig,
    mirror: &Arc<Mirror>,
    analytics: &crate::analytics::Analytics,
    hmi_events: Option<tokio::sync::mpsc::Receiver<Arc<crate::intake::Arrived>>>,
) -> Result<Option<crate::hmi::Hmi>, TwinError> {
    Ok(match (config.http, hmi_events) {
        (Some(addr), Some(events)) => Some(
            crate::hmi::start(
                session,
                Arc::clone(mirror),
                Arc::clone(&analytics.deployed),
                events,
                crate::hmi::HmiConfig {
                    addr,
                    users: config.http_users.clone(),
                    tls: config.http_tls.clone(),
                },
                &config.instance,
                // History (the HMI's charts of the past) comes from the twinmesh recording.
                config.record.is_some()
                    && config.record_profile == crate::config::RecordProfile::Twinmesh,
            )
            .await?,
        ),
        _ => None,
    })
}

/// What the task that follows ownership shares with the rest of the twin.
type FollowParts<'a> = (
    &'a Arc<Intake>,
    &'a Arc<Shard>,
    &'a Arc<Taps>,
    &'a Arc<Mirror>,
    &'a Arc<crate::learned::Learned>,
);

/// The telemetry subscriptions: one on the whole fleet for an instance that owns it all
/// (returned), or for a shard member the task that follows ownership (pushed to `tasks`).
async fn telemetry_subscriptions(
    session: &Session,
    config: &TwinConfig,
    owned: Option<Arc<crate::owned::Owned>>,
    (intake, shard, taps, mirror, learned): FollowParts<'_>,
    tasks: &mut Vec<tokio::task::JoinHandle<()>>,
) -> Result<Option<meshlink::recovery::TelemetrySubscriber>, TwinError> {
    Ok(match owned {
        None => Some(declare_telemetry(session, config.recover, Arc::clone(intake)).await?),
        Some(owned) => {
            // The robots alive now, before the first pass: it subscribes to them without
            // history (nothing was handed over yet).
            let alive = alive_tokens(session, keys::ALIVE_ALL)
                .await
                .unwrap_or_else(|e| {
                    tracing::warn!("{e}");
                    Vec::new()
                });
            for key in alive {
                if let Some(ParsedKey::Alive { robot }) = keys::parse(&key) {
                    owned.robot_seen(robot);
                }
            }
            tasks.push(tokio::spawn(crate::owned::follow(crate::owned::Follow {
                session: session.clone(),
                recover: config.recover,
                intake: Arc::clone(intake),
                shard: Arc::clone(shard),
                taps: Arc::clone(taps),
                mirror: Arc::clone(mirror),
                owned,
                learned: Arc::clone(learned),
            })));
            None
        }
    })
}

/// A liveliness subscriber on `key` with history (the tokens alive now come first), calling
/// `callback` with each token's key and whether it appeared (`true`) or went away.
async fn liveliness_subscriber(
    session: &Session,
    key: &'static str,
    callback: impl Fn(&str, bool) + Send + Sync + 'static,
) -> Result<zenoh::pubsub::Subscriber<()>, TwinError> {
    Ok(session
        .liveliness()
        .declare_subscriber(key)
        .history(true)
        .callback(move |sample| {
            callback(sample.key_expr().as_str(), sample.kind() == SampleKind::Put);
        })
        .await
        .map_err(|e| LinkError::zenoh(format!("declare liveliness subscriber {key}"), &e))?)
}

/// Follows the robots' liveliness tokens: the mirror's online flags, and for a shard member
/// the robots there are to own. An instance that owns the whole fleet takes each robot on
/// (restores its learned state) when it first sees it; a shard member does when it acquires
/// it (`owned`).
async fn follow_robots(
    session: &Session,
    m: Arc<Mirror>,
    owned: Option<Arc<crate::owned::Owned>>,
    learned: Arc<crate::learned::Learned>,
) -> Result<zenoh::pubsub::Subscriber<()>, TwinError> {
    liveliness_subscriber(session, keys::ALIVE_ALL, move |key, online| {
        if let Some(ParsedKey::Alive { robot }) = keys::parse(key) {
            tracing::debug!(robot, online, "liveliness");
            m.set_online(robot, online);
            match (&owned, online) {
                (Some(o), true) => o.robot_seen(robot),
                (None, true) => learned.taken_on(robot),
                (_, false) => {}
            }
        }
    })
    .await
}

/// The keys of the liveliness tokens on `key` alive now (a liveliness query, up to 2 s).
async fn alive_tokens(session: &Session, key: &str) -> Result<Vec<String>, TwinError> {
    let replies = session
        .liveliness()
        .get(key)
        .timeout(std::time::Duration::from_secs(2))
        .await
        .map_err(|e| LinkError::zenoh(format!("get {key}"), &e))?;
    let mut tokens = Vec::new();
    while let Ok(reply) = replies.recv_async().await {
        if let Ok(sample) = reply.result() {
            tokens.push(sample.key_expr().as_str().to_owned());
        }
    }
    Ok(tokens)
}

/// Zenoh caches the route of a key only once a resource exists for it in the routing tables;
/// otherwise every sample is matched against every resource, which costs O(fleet size) per
/// sample (the robots' liveliness tokens and command subscribers are all resources).
/// Declaring each telemetry key once, when the mirror first sees it (or a sharded instance
/// first drops it: another member owns the robot), keeps routing O(1) per
/// sample for any fleet size.
async fn declare_new_keys(session: Session, mut new_keys: tokio::sync::mpsc::Receiver<String>) {
    let mut declared = Vec::new();
    while let Some(key) = new_keys.recv().await {
        match session.declare_keyexpr(key.clone()).await {
            Ok(k) => declared.push(k),
            Err(e) => tracing::warn!(key, "declaring key expression: {e}"),
        }
    }
}

/// Joins the sharded twin: declares this instance's member token and follows every
/// member's (the current ones are in hand before this returns, so the instance does not start
/// out claiming the whole fleet); every change wakes the task that follows ownership.
async fn join_shard(
    session: &Session,
    shard: &Arc<Shard>,
    instance: &str,
    owned: &Arc<crate::owned::Owned>,
) -> Result<
    (
        zenoh::liveliness::LivelinessToken,
        zenoh::pubsub::Subscriber<()>,
    ),
    TwinError,
> {
    let own = keys::twin_member(instance);
    let token = session
        .liveliness()
        .declare_token(own.as_str())
        .await
        .map_err(|e| LinkError::zenoh(format!("declare liveliness token {own}"), &e))?;
    let (s, o) = (Arc::clone(shard), Arc::clone(owned));
    let subscriber = liveliness_subscriber(session, keys::TWIN_MEMBER_ALL, move |key, alive| {
        if let Some(ParsedKey::Member { instance: member }) = keys::parse(key) {
            if s.set_member(member, alive) {
                tracing::info!(member, alive, members = ?s.members(), "shard members changed");
                o.members_changed();
            }
        }
    })
    .await?;
    for key in alive_tokens(session, keys::TWIN_MEMBER_ALL).await? {
        if let Some(ParsedKey::Member { instance: member }) = keys::parse(&key) {
            shard.set_member(member, true);
        }
    }
    tracing::info!(members = ?shard.members(), "joined the sharded twin as {instance}");
    Ok((token, subscriber))
}

impl Drop for TwinCore {
    fn drop(&mut self) {
        for t in &self.tasks {
            t.abort();
        }
        if let Some(b) = &self.bag {
            b.close();
        }
        if let Some(f) = &self.foxglove {
            f.stop();
        }
    }
}

/// The intake with its consumers, and the parts that own them.
struct Consumers {
    intake: Intake,
    analytics: crate::analytics::Analytics,
    recorder: Option<recorder::Recorder>,
    hmi_events: Option<tokio::sync::mpsc::Receiver<Arc<crate::intake::Arrived>>>,
    ros2: Option<Arc<ros2_gateway::Gateway>>,
    bag: Option<Arc<dyn ros2_gateway::UpdateSink>>,
    foxglove: Option<Arc<crate::foxglove_live::FoxgloveLive>>,
    opcua: Option<Arc<crate::opcua_robotics::OpcuaRobotics>>,
}

/// The one telemetry intake: after the mirror, every consumer of checked samples (taps,
/// interlocks when on, analytics, the HMI's events when serving it, the recorder when
/// recording, the live Foxglove server, the OPC UA Robotics server, the ROS 2 gateway).
///
/// Starts the tasks behind them: the interlocks' monitor, and the declaration of every new
/// telemetry key.
async fn consumers(
    session: &Session,
    config: &TwinConfig,
    (mirror, shard, taps): (&Arc<Mirror>, &Arc<Shard>, &Arc<Taps>),
    tasks: &mut Vec<tokio::task::JoinHandle<()>>,
) -> Result<Consumers, TwinError> {
    let (new_keys, new_keys_rx) = tokio::sync::mpsc::channel(crate::intake::NEW_KEYS_QUEUE);
    tasks.push(tokio::spawn(declare_new_keys(session.clone(), new_keys_rx)));
    let mut intake = Intake::new(
        Arc::clone(mirror),
        Arc::clone(shard),
        Arc::clone(taps),
        new_keys,
    );
    intake.add(crate::taps::TapFeed(Arc::clone(taps)));
    if config.safety.enabled {
        let changed = Arc::new(Changed::default());
        intake.add(crate::safety::InterlockFeed(Arc::clone(&changed)));
        tasks.push(tokio::spawn(crate::safety::monitor(
            session.clone(),
            Arc::clone(mirror),
            changed,
            config.safety,
            format!("twin-core/{}/safety", config.instance),
        )));
    }
    let analytics = crate::analytics::start(session, &mut intake).await?;
    let hmi_events = config.http.map(|_| {
        let (feed, rx) = crate::intake::Queue::new("hmi", &[Stream::Events], HMI_QUEUE);
        intake.add(feed.gated(
            |s| matches!(s.doc, protocol::Telemetry::Events(e) if e.severity != Severity::Info),
        ));
        rx
    });
    let mut bag = None;
    let recorder = match &config.record {
        Some(r) if config.record_profile == crate::config::RecordProfile::Ros2 => {
            let sink = crate::ros2::start_bag(session, r, mirror).await?;
            intake.add(crate::ros2::Ros2Feed("rosbag2", Arc::clone(&sink)));
            bag = Some(sink);
            None
        }
        Some(r) => {
            let mut r = r.clone();
            r.telemetry_feed = true;
            let recorder = recorder::Recorder::start(session, r)
                .await
                .map_err(|e| TwinError::Config(format!("--record: {e}")))?;
            if let Some(feed) = recorder.feed() {
                intake.add(RecorderFeed(feed));
            }
            Some(recorder)
        }
        None => None,
    };
    let foxglove = match config.foxglove {
        Some(addr) => {
            let live = crate::foxglove_live::FoxgloveLive::start(session, addr, mirror).await?;
            intake.add(crate::foxglove_live::FoxgloveFeed(Arc::clone(&live)));
            Some(live)
        }
        None => None,
    };
    let opcua = match &config.opcua {
        Some(o) => {
            let server = crate::opcua_robotics::OpcuaRobotics::start(
                o,
                &config.instance,
                mirror,
                config.safety.enabled,
            )
            .await?;
            intake.add(crate::opcua_robotics::OpcuaFeed(Arc::clone(&server)));
            Some(server)
        }
        None => None,
    };
    let ros2 = match &config.ros2 {
        Some(r) => {
            let gateway = crate::ros2::start(session, r, &config.instance, mirror).await?;
            intake.add(crate::ros2::Ros2Feed("ros2", Arc::clone(&gateway) as _));
            Some(gateway)
        }
        None => None,
    };
    Ok(Consumers {
        intake,
        analytics,
        recorder,
        hmi_events,
        ros2,
        bag,
        foxglove,
        opcua,
    })
}

/// Samples the web HMI's event queue holds (controller warnings and alarms).
const HMI_QUEUE: usize = 1024;

/// The recorder as a consumer of the intake: every checked sample, late ones included (a
/// recording keeps what a partition held back).
#[derive(Debug)]
struct RecorderFeed(recorder::Feed);

impl crate::intake::Consumer for RecorderFeed {
    fn name(&self) -> &'static str {
        "recorder"
    }

    fn wants(&self, _: &crate::intake::Probe<'_>) -> bool {
        true
    }

    fn offer(&self, s: &Arc<crate::intake::Arrived>) -> bool {
        self.0.offer(&s.key, s.bytes.clone(), s.source_ns)
    }
}

/// The one telemetry subscriber of an instance that owns the whole fleet: every sample goes
/// to the intake.
async fn declare_telemetry(
    session: &Session,
    recover: bool,
    intake: Arc<Intake>,
) -> Result<meshlink::recovery::TelemetrySubscriber, TwinError> {
    meshlink::recovery::subscribe_telemetry(
        session,
        keys::TELEMETRY_ALL,
        recover,
        into_intake(intake),
    )
    .await
    .map_err(TwinError::from)
}

/// The callback of a telemetry subscriber: every put goes to the intake.
pub(crate) fn into_intake(
    intake: Arc<Intake>,
) -> impl Fn(zenoh::sample::Sample, meshlink::recovery::Arrival) + Send + Sync + 'static {
    move |sample, arrival| {
        if sample.kind() != SampleKind::Put {
            return;
        }
        let replayed = sample
            .attachment()
            .is_some_and(|a| a.to_bytes().as_ref() == keys::REPLAY_ATTACHMENT);
        let stamp = sample.timestamp();
        intake.receive(
            sample.key_expr().as_str(),
            &sample.payload().to_bytes(),
            stamp.map(|ts| ts.get_time().as_nanos()),
            stamp.map(|ts| u128::from_le_bytes(ts.get_id().to_le_bytes())),
            replayed,
            arrival == meshlink::recovery::Arrival::Late,
        );
    }
}

/// Runs a twin-core process until `shutdown` resolves.
pub async fn run(config: TwinConfig, shutdown: impl Future<Output = ()>) -> Result<(), TwinError> {
    config.validate().map_err(TwinError::Config)?;
    let session = meshlink::open_session(&config.zenoh).await?;
    let twin = TwinCore::start(&session, &config).await;
    let result = match twin {
        Ok(twin) => {
            shutdown.await;
            tracing::info!("twin-core stopping");
            drop(twin);
            Ok(())
        }
        Err(e) => Err(e),
    };
    if let Err(e) = session.close().await {
        tracing::warn!("closing the zenoh session: {e}");
    }
    result
}
