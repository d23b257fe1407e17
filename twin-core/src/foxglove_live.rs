//! `--foxglove <addr>`: the recordings' derived Foxglove channels ([`recorder::derived`]),
//! live, over the Foxglove WebSocket protocol (the Foxglove SDK's server), so the Foxglove
//! app connects to a running twin (`ws://<addr>`).
//!
//! * The telemetry comes from the intake (every checked sample, in order); the twin's alarms
//!   (`twin/*/alarms`) and published plans (`twin/*/plans`) from two subscribers of their own.
//! * Zenoh callbacks and the intake only `try_send` into a bounded queue ([`QUEUE`]); a full
//!   queue drops the sample and counts it. One thread derives and logs.
//! * A client that subscribes to a `scene` or `paths` channel gets the scenes and executed
//!   paths again (they are sent once per robot, and when they change, otherwise: like once
//!   per recording file).
//! * Off by default; `twin-core` binds it to loopback unless an address says otherwise.
//! * The SDK's server listens on an ephemeral loopback port; the address asked for is a
//!   [`crate::limits::Front`] that caps and times out the clients and relays them to it
//!   (their messages at most [`crate::limits::ListenerLimits::max_client_message`] bytes,
//!   answered with a close frame, 1009 and its reason, otherwise).

use std::collections::HashMap;
use std::net::SocketAddr;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::mpsc::{Receiver, SyncSender, TrySendError};
use std::sync::Arc;

use foxglove::websocket::{ChannelView, Client, ServerListener};
use protocol::keys;
use zenoh::Session;

use crate::TwinError;

/// Messages the live feed holds before it drops.
pub const QUEUE: usize = 4096;

enum Item {
    /// A message to derive from.
    Sample {
        key: String,
        payload: Vec<u8>,
        ns: u64,
    },
    /// The robot left the mirror: its channels close.
    Forget(String),
}

/// The bounded queue into the deriving thread.
struct Queue {
    tx: SyncSender<Item>,
    dropped: AtomicU64,
}

impl Queue {
    fn offer(&self, key: &str, payload: Vec<u8>, ns: u64) -> bool {
        self.send(Item::Sample {
            key: key.to_owned(),
            payload,
            ns,
        })
    }

    fn send(&self, item: Item) -> bool {
        match self.tx.try_send(item) {
            Ok(()) => true,
            Err(TrySendError::Full(_) | TrySendError::Disconnected(_)) => {
                self.dropped.fetch_add(1, Ordering::Relaxed);
                false
            }
        }
    }
}

/// The live Foxglove server and its feed.
pub struct FoxgloveLive {
    queue: Arc<Queue>,
    server: parking_lot::Mutex<Option<foxglove::WebSocketServerHandle>>,
    /// The front's task (the relayed connections with it).
    relay: tokio::task::JoinHandle<()>,
    port: u16,
    _subscribers: Vec<zenoh::pubsub::Subscriber<()>>,
}

impl std::fmt::Debug for FoxgloveLive {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FoxgloveLive")
            .field("port", &self.port)
            .field("dropped", &self.dropped())
            .finish_non_exhaustive()
    }
}

/// Re-sends the scenes and paths when a client subscribes to them.
struct Resend(Arc<AtomicBool>);

impl ServerListener for Resend {
    fn on_subscribe(&self, _client: Client, channel: ChannelView) {
        let topic = channel.topic();
        if topic.ends_with("/scene") || topic.ends_with("/paths") {
            self.0.store(true, Ordering::Relaxed);
        }
    }
}

/// The SDK channel of `topic`, created on first use.
fn channel<'a>(
    channels: &'a mut HashMap<String, Arc<foxglove::RawChannel>>,
    ctx: &Arc<foxglove::Context>,
    topic: &str,
    schema: &foxglove::Schema,
    encoding: &str,
) -> Option<&'a Arc<foxglove::RawChannel>> {
    if !channels.contains_key(topic) {
        match ctx
            .channel_builder(topic)
            .message_encoding(encoding)
            .schema(schema.clone())
            .build_raw()
        {
            Ok(c) => {
                channels.insert(topic.to_owned(), c);
            }
            Err(e) => {
                tracing::warn!(topic, "Foxglove channel: {e}");
                return None;
            }
        }
    }
    channels.get(topic)
}

/// The thread that derives and logs: one SDK channel per derived topic, created on first use;
/// a robot's log channel as soon as the robot appears, so that a client subscribes to it
/// before its first entry (a live client gets only what comes after it subscribed).
fn derive_loop(rx: &Receiver<Item>, ctx: &Arc<foxglove::Context>, resend: &AtomicBool) {
    use foxglove::Encode;
    let mut deriver = recorder::derived::Deriver::default();
    let mut channels: HashMap<String, Arc<foxglove::RawChannel>> = HashMap::new();
    let log_schema = foxglove::messages::Log::get_schema();
    let log_encoding = foxglove::messages::Log::get_message_encoding();
    while let Ok(item) = rx.recv() {
        let (key, payload, ns) = match item {
            Item::Sample { key, payload, ns } => (key, payload, ns),
            Item::Forget(robot) => {
                let prefix = format!("derived/{robot}/");
                channels.retain(|topic, c| {
                    let keep = !topic.starts_with(&prefix);
                    if !keep {
                        c.close();
                    }
                    keep
                });
                deriver.forget(&robot);
                continue;
            }
        };
        if resend.swap(false, Ordering::Relaxed) {
            deriver.new_file();
        }
        for d in deriver.derive(&key, &payload, ns) {
            if let (Some(robot), Some(schema)) = (
                d.topic
                    .strip_prefix("derived/")
                    .and_then(|t| t.split('/').next()),
                &log_schema,
            ) {
                let log = format!("derived/{robot}/log");
                channel(&mut channels, ctx, &log, schema, &log_encoding);
            }
            if let Some(c) = channel(&mut channels, ctx, &d.topic, &d.schema, &d.message_encoding) {
                c.log_with_meta(&d.payload, foxglove::PartialMetadata { log_time: Some(ns) });
            }
        }
    }
}

impl FoxgloveLive {
    /// Starts the server on `addr` and the subscribers of the twin's alarms and plans.
    ///
    /// # Errors
    /// [`TwinError::Config`] when the server cannot bind; Zenoh errors of the subscribers.
    pub async fn start(
        session: &Session,
        addr: SocketAddr,
        mirror: &Arc<crate::mirror::Mirror>,
    ) -> Result<Arc<Self>, TwinError> {
        let err = |e: String| TwinError::Config(format!("--foxglove {addr}: {e}"));
        // The SDK's server listens on loopback only, behind the front that caps, times out and
        // relays the clients (crate::limits): the SDK has no caps or timeouts of its own.
        let front = crate::limits::Front::bind("Foxglove", addr, 3)
            .await
            .map_err(|e| err(e.to_string()))?;
        let public = front.local_addr().map_err(|e| err(e.to_string()))?;
        let ctx = foxglove::Context::new();
        let resend = Arc::new(AtomicBool::new(false));
        let server = foxglove::WebSocketServer::new()
            .name("twinmesh twin-core")
            .context(&ctx)
            .bind("127.0.0.1", 0)
            .listener(Arc::new(Resend(Arc::clone(&resend))))
            .start()
            .await
            .map_err(|e| err(e.to_string()))?;
        let backend = SocketAddr::from(([127, 0, 0, 1], server.port()));
        let relay = tokio::spawn(crate::limits::relay::serve(
            front,
            backend,
            crate::limits::relay::Carried::WebSocket,
            "Foxglove",
        ));
        let port = public.port();
        let (tx, rx) = std::sync::mpsc::sync_channel(QUEUE);
        std::thread::Builder::new()
            .name("foxglove-live".into())
            .spawn(move || derive_loop(&rx, &ctx, &resend))
            .map_err(|e| TwinError::Config(format!("--foxglove: starting its thread: {e}")))?;
        let queue = Arc::new(Queue {
            tx,
            dropped: AtomicU64::new(0),
        });
        let mut subscribers = Vec::new();
        for expr in [keys::TWIN_ALARMS_ALL, keys::TWIN_PLANS_ALL] {
            let queue = Arc::clone(&queue);
            let mirror = Arc::clone(mirror);
            subscribers.push(
                session
                    .declare_subscriber(expr)
                    .callback(move |sample| {
                        // Only the mirrored robots have channels: anyone can put on a key
                        // of a robot that does not exist.
                        let key = sample.key_expr().as_str();
                        let robot = keys::parse(key).and_then(|k| k.robot());
                        if robot.is_none_or(|r| mirror.kind(r).is_none()) {
                            return;
                        }
                        queue.offer(
                            key,
                            sample.payload().to_bytes().into_owned(),
                            protocol::time::now_ns(),
                        );
                    })
                    .await
                    .map_err(|e| {
                        meshlink::LinkError::zenoh(format!("declare subscriber {expr}"), &e)
                    })?,
            );
        }
        let live = Arc::new(Self {
            queue,
            server: parking_lot::Mutex::new(Some(server)),
            relay,
            port,
            _subscribers: subscribers,
        });
        tracing::info!(
            "Foxglove WebSocket server on ws://{}:{port} (relayed to the SDK's server on {backend})",
            addr.ip()
        );
        Ok(live)
    }

    /// The port the server listens on (the one asked for, or the one the system chose for 0).
    #[must_use]
    pub fn port(&self) -> u16 {
        self.port
    }

    /// Samples dropped because the feed's queue was full.
    #[must_use]
    pub fn dropped(&self) -> u64 {
        self.queue.dropped.load(Ordering::Relaxed)
    }

    /// Queues one message for the live channels; `false` when the queue is full (counted).
    pub fn offer(&self, key: &str, payload: Vec<u8>, ns: u64) -> bool {
        self.queue.offer(key, payload, ns)
    }

    /// Stops the server: its listener closes, its clients are disconnected.
    pub fn stop(&self) {
        self.relay.abort();
        if let Some(s) = self.server.lock().take() {
            // Dropping the shutdown handle aborts the client tasks at once.
            drop(s.stop());
        }
    }
}

impl Drop for FoxgloveLive {
    fn drop(&mut self) {
        self.stop();
    }
}

/// The live feed as a consumer of the intake: every checked live sample.
#[derive(Debug)]
pub struct FoxgloveFeed(pub Arc<FoxgloveLive>);

impl crate::intake::Consumer for FoxgloveFeed {
    fn name(&self) -> &'static str {
        "foxglove"
    }

    fn offer(&self, s: &Arc<crate::intake::Arrived>) -> bool {
        self.0.offer(&s.key, s.bytes.clone(), s.received_ns)
    }

    fn forget(&self, robot: &str) {
        self.0.queue.send(Item::Forget(robot.to_owned()));
    }
}
