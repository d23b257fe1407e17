//! The gateway: the twin's mirrored robots as ROS 2 topics, and (with `commands`) ROS 2
//! commands into the twin's gates.
//!
//! Out, per robot in namespace `/<ns>` ([`crate::names`]): `joint_states`,
//! `robot_description` (latched), a mobile robot's `odom`; for the fleet `/tf` (each mobile
//! robot's `odom` -> `base_link`), `/tf_static` (latched: each robot hung in `world`) and
//! `/diagnostics` (controller events, the twin's alarms, the gateway's own refusals).
//!
//! In, when commands are on: `/<ns>/cmd_vel` for a mobile robot (twists that hold for
//! [`TELEOP_TWIST_HOLD_S`], like the web HMI's teleoperation), `/<ns>/joint_trajectory` for an
//! arm (through `twin/<robot>/execute`: rehearsed, refused when the rehearsal fails), and the
//! `std_srvs/Trigger` service `/<ns>/estop`. A command for a robot that is offline or a
//! replay is refused; a message that cannot be decoded or makes no sense is counted, logged
//! and reported on `/diagnostics`, and nothing else is affected.

use std::collections::HashMap;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

use futures::StreamExt;
use meshlink::publish::{send_command, TwistStream};
use meshlink::query::QueryError;
use protocol::codes::ErrorCode;
use protocol::keys;
use protocol::messages::command::{CommandHeader, EStop, TELEOP_TWIST_HOLD_S};
use protocol::messages::motion::{ExecuteReply, ExecuteRequest};
use protocol::messages::telemetry::Event;
use protocol::messages::twin::TwinState;
use protocol::RobotKind;
use ros2_client::Publisher;
use tokio::sync::mpsc;
use zenoh::Session;

use crate::convert::{self, Source};
use crate::dds::{self, DdsConfig, DdsError, RosNode};
use crate::msgs::{
    DiagnosticArray, DiagnosticStatus, JointState, JointTrajectory, KeyValue, Odometry, StdString,
    TfMessage, TransformStamped, TriggerResponse, Twist,
};
use crate::names::Namespaces;

/// How many updates wait for the gateway before new ones are dropped (and counted).
pub const QUEUE: usize = 16_384;
/// How long a trajectory's execution may take before the gateway stops waiting for it.
const EXECUTE_TIMEOUT: std::time::Duration = std::time::Duration::from_secs(120);

/// The gateway's configuration.
#[derive(Debug, Clone, Default)]
pub struct GatewayConfig {
    /// Domain and interfaces.
    pub dds: DdsConfig,
    /// Take commands from ROS 2 (off by default).
    pub commands: bool,
    /// Who the commands are from (`ros2-gateway/<instance>`), in their headers.
    pub issuer: String,
}

/// What the twin tells the gateway.
#[derive(Debug, Clone)]
pub enum Update {
    /// Telemetry of this robot was mirrored: publish its state.
    Mirrored(String),
    /// A controller event.
    Event(Event),
}

/// The mirror as the gateway reads it.
pub type MirrorView = Arc<dyn Fn(&str) -> Option<TwinState> + Send + Sync>;

/// The gateway's counters.
#[derive(Debug, Default)]
pub struct GatewayStats {
    /// Messages published to ROS 2.
    pub published: AtomicU64,
    /// Publications DDS refused (a full send buffer).
    pub publish_failed: AtomicU64,
    /// Updates lost because the gateway's queue was full.
    pub dropped: AtomicU64,
    /// ROS 2 messages that could not be decoded.
    pub malformed: AtomicU64,
    /// ROS 2 commands refused (bad values, offline, a failed rehearsal, ...).
    pub refused: AtomicU64,
    /// Commands passed to the twin or the robot.
    pub commands: AtomicU64,
    /// Robots refused because their namespace was taken by another id.
    pub name_collisions: AtomicU64,
}

impl GatewayStats {
    /// Counts one publication (or bag write): published when `ok`, failed otherwise.
    pub fn sent(&self, ok: bool) {
        let c = if ok {
            &self.published
        } else {
            &self.publish_failed
        };
        c.fetch_add(1, Ordering::Relaxed);
    }

    /// The counters as the twin's stats report them, under `name`.
    #[must_use]
    pub fn snapshot(&self, name: &str) -> protocol::messages::twin::Ros2Stats {
        let g = |c: &AtomicU64| c.load(Ordering::Relaxed);
        protocol::messages::twin::Ros2Stats {
            name: name.to_owned(),
            published: g(&self.published),
            publish_failed: g(&self.publish_failed),
            dropped: g(&self.dropped),
            malformed: g(&self.malformed),
            refused: g(&self.refused),
            commands: g(&self.commands),
            name_collisions: g(&self.name_collisions),
        }
    }
}

/// Gateway errors.
#[derive(Debug, thiserror::Error)]
pub enum GatewayError {
    /// DDS failed.
    #[error(transparent)]
    Dds(#[from] DdsError),
    /// Zenoh failed.
    #[error(transparent)]
    Link(#[from] meshlink::LinkError),
    /// The rosbag2 recording could not start.
    #[error("{0}")]
    Bag(String),
}

/// Something the twin's updates go to without blocking: the gateway, a rosbag2 recording.
pub trait UpdateSink: Send + Sync + std::fmt::Debug {
    /// Offers an update; false (and counted) when its queue is full.
    fn offer(&self, update: Update) -> bool;
    /// Its counters.
    fn stats(&self) -> &Arc<GatewayStats>;
    /// Stops it, finishing what it writes (nothing by default).
    fn close(&self) {}
}

impl UpdateSink for Gateway {
    fn offer(&self, update: Update) -> bool {
        Gateway::offer(self, update)
    }

    fn stats(&self) -> &Arc<GatewayStats> {
        Gateway::stats(self)
    }
}

/// A running gateway; dropping it stops it.
#[derive(Debug)]
pub struct Gateway {
    tx: mpsc::Sender<Update>,
    stats: Arc<GatewayStats>,
    task: tokio::task::JoinHandle<()>,
    _alarms: zenoh::pubsub::Subscriber<()>,
}

impl Drop for Gateway {
    fn drop(&mut self) {
        self.task.abort();
    }
}

impl Gateway {
    /// Starts the gateway: a DDS participant and node `twinmesh_gateway`, the fleet's topics,
    /// and a subscriber on the twin's alarms on `session`.
    ///
    /// # Errors
    /// DDS or Zenoh could not start.
    pub async fn start(
        session: &Session,
        config: GatewayConfig,
        view: MirrorView,
    ) -> Result<Self, GatewayError> {
        let mut node = RosNode::start(&config.dds, "twinmesh_gateway")?;
        let fleet = Fleet {
            tf: node.publisher("/", "tf", &dds::state_qos())?,
            tf_static: node.publisher("/", "tf_static", &dds::latched_qos())?,
            diagnostics: Arc::new(node.publisher("/", "diagnostics", &dds::state_qos())?),
            statics: Vec::new(),
        };
        let stats = Arc::new(GatewayStats::default());
        let (tx, rx) = mpsc::channel(QUEUE);
        let (alarm_tx, alarm_rx) = mpsc::channel::<Event>(1024);
        let alarms_stats = Arc::clone(&stats);
        let alarms = session
            .declare_subscriber(keys::TWIN_ALARMS_ALL)
            .callback(move |sample| {
                match protocol::decode::<Event>(&sample.payload().to_bytes()) {
                    Ok(e) => {
                        if alarm_tx.try_send(e).is_err() {
                            alarms_stats.dropped.fetch_add(1, Ordering::Relaxed);
                        }
                    }
                    Err(e) => tracing::warn!(key = %sample.key_expr(), "an alarm that does not decode: {e}"),
                }
            })
            .await
            .map_err(|e| meshlink::LinkError::zenoh(format!("declare subscriber {}", keys::TWIN_ALARMS_ALL), &e))?;
        tracing::info!(
            domain = config.dds.domain,
            networks = ?config.dds.networks,
            commands = config.commands,
            "ROS 2 gateway up: node /twinmesh_gateway"
        );
        let run = Run {
            session: session.clone(),
            node,
            config,
            view,
            stats: Arc::clone(&stats),
            fleet,
            robots: HashMap::new(),
            names: Namespaces::default(),
            refused_ids: HashMap::new(),
        };
        let task = tokio::spawn(run.serve(rx, alarm_rx));
        Ok(Self {
            tx,
            stats,
            task,
            _alarms: alarms,
        })
    }

    /// Offers an update without blocking; false (and counted) when the queue is full.
    #[must_use = "a lost update is counted; say why it may be ignored"]
    pub fn offer(&self, update: Update) -> bool {
        if self.tx.try_send(update).is_ok() {
            true
        } else {
            self.stats.dropped.fetch_add(1, Ordering::Relaxed);
            false
        }
    }

    /// The counters.
    #[must_use]
    pub fn stats(&self) -> &Arc<GatewayStats> {
        &self.stats
    }
}

/// The fleet's topics.
struct Fleet {
    tf: Publisher<TfMessage>,
    tf_static: Publisher<TfMessage>,
    diagnostics: Arc<Publisher<DiagnosticArray>>,
    statics: Vec<TransformStamped>,
}

/// One robot's topics.
struct Robot {
    ns: String,
    joint_states: Publisher<JointState>,
    odom: Option<Publisher<Odometry>>,
    _description: Publisher<StdString>,
    commands: Vec<tokio::task::JoinHandle<()>>,
}

impl Drop for Robot {
    fn drop(&mut self) {
        for t in &self.commands {
            t.abort();
        }
    }
}

struct Run {
    session: Session,
    node: RosNode,
    config: GatewayConfig,
    view: MirrorView,
    stats: Arc<GatewayStats>,
    fleet: Fleet,
    robots: HashMap<String, Robot>,
    names: Namespaces,
    /// Robots refused (a namespace collision), with why: said once.
    refused_ids: HashMap<String, String>,
}

impl Run {
    async fn serve(mut self, mut rx: mpsc::Receiver<Update>, mut alarms: mpsc::Receiver<Event>) {
        loop {
            tokio::select! {
                u = rx.recv() => match u {
                    Some(Update::Mirrored(robot)) => self.mirrored(&robot),
                    Some(Update::Event(e)) => self.diagnose(&e, Source::Controller),
                    None => return,
                },
                Some(a) = alarms.recv() => self.diagnose(&a, Source::Twin),
            }
        }
    }

    fn mirrored(&mut self, robot: &str) {
        let Some(state) = (self.view)(robot) else {
            // The robot left the mirror (evicted, or handed to another shard member): its
            // publishers, static transform and namespace go with it.
            if self.robots.remove(robot).is_some() {
                if let Ok(ns) = crate::names::namespace(robot) {
                    let prefix = format!("{ns}/");
                    self.fleet
                        .statics
                        .retain(|t| !t.child_frame_id.starts_with(&prefix));
                    let sent = self.fleet.tf_static.publish(TfMessage {
                        transforms: self.fleet.statics.clone(),
                    });
                    self.stats.sent(sent.is_ok());
                }
                self.names.release(robot);
                tracing::info!(robot, "ROS 2: the robot left the mirror");
            }
            self.refused_ids.remove(robot);
            return;
        };
        if !self.robots.contains_key(robot) {
            if self.refused_ids.contains_key(robot) {
                return;
            }
            match self.add(&state) {
                Ok(r) => {
                    self.robots.insert(robot.to_owned(), r);
                }
                Err(why) => {
                    tracing::error!(robot, "not shown in ROS 2: {why}");
                    self.stats.name_collisions.fetch_add(1, Ordering::Relaxed);
                    publish_status(
                        &self.fleet.diagnostics,
                        &self.stats,
                        convert::status(
                            robot,
                            DiagnosticStatus::ERROR,
                            format!("not shown in ROS 2: {why}"),
                            Source::Gateway,
                            Vec::new(),
                        ),
                    );
                    self.refused_ids.insert(robot.to_owned(), why);
                    return;
                }
            }
        }
        let Some(r) = self.robots.get(robot) else {
            return;
        };
        let snap = convert::snapshot(&r.ns, &state);
        let mut sent = vec![r.joint_states.publish(snap.joint_state).is_ok()];
        if let (Some(p), Some((o, tf))) = (&r.odom, snap.odom) {
            sent.push(p.publish(o).is_ok());
            sent.push(
                self.fleet
                    .tf
                    .publish(TfMessage {
                        transforms: vec![tf],
                    })
                    .is_ok(),
            );
        }
        for ok in sent {
            self.stats.sent(ok);
        }
    }

    /// A robot's topics (and with commands on, its command endpoints).
    fn add(&mut self, state: &TwinState) -> Result<Robot, String> {
        let token = self.names.claim(&state.robot).map_err(|e| e.to_string())?;
        let made = self.make(&format!("/{token}"), state);
        if made.is_err() {
            self.names.release(&state.robot);
        }
        made.map_err(|e| e.to_string())
    }

    fn make(&mut self, ns: &str, state: &TwinState) -> Result<Robot, DdsError> {
        let kind = state.kind;
        let description =
            self.node
                .publisher::<StdString>(ns, "robot_description", &dds::latched_qos())?;
        let sent = description.publish(StdString {
            data: kind.urdf().to_owned(),
        });
        self.stats.sent(sent.is_ok());
        let joint_states = self.node.publisher(ns, "joint_states", &dds::state_qos())?;
        let odom = if kind.description().is_mobile() {
            Some(self.node.publisher(ns, "odom", &dds::state_qos())?)
        } else {
            None
        };
        self.fleet
            .statics
            .push(convert::static_transform(ns, kind, state.last_stamp_ns));
        let sent = self.fleet.tf_static.publish(TfMessage {
            transforms: self.fleet.statics.clone(),
        });
        self.stats.sent(sent.is_ok());
        let commands = if self.config.commands {
            self.command_endpoints(ns, &state.robot, kind)?
        } else {
            Vec::new()
        };
        tracing::info!(robot = %state.robot, namespace = ns, %kind, commands = self.config.commands, "robot shown in ROS 2");
        Ok(Robot {
            ns: ns.to_owned(),
            joint_states,
            odom,
            _description: description,
            commands,
        })
    }

    fn command_endpoints(
        &mut self,
        ns: &str,
        robot: &str,
        kind: RobotKind,
    ) -> Result<Vec<tokio::task::JoinHandle<()>>, DdsError> {
        let ctx = Arc::new(CommandCtx {
            session: self.session.clone(),
            robot: robot.to_owned(),
            ns: ns.to_owned(),
            kind,
            issuer: self.config.issuer.clone(),
            view: Arc::clone(&self.view),
            stats: Arc::clone(&self.stats),
            diagnostics: Arc::clone(&self.fleet.diagnostics),
            trajectories: AtomicU64::new(0),
        });
        let mut tasks = Vec::new();
        if kind.description().is_mobile() {
            let sub = self
                .node
                .subscription::<Twist>(ns, "cmd_vel", &dds::state_qos())?;
            tasks.push(tokio::spawn(cmd_vel(Arc::clone(&ctx), sub)));
        } else {
            let sub = self.node.subscription::<JointTrajectory>(
                ns,
                "joint_trajectory",
                &dds::state_qos(),
            )?;
            tasks.push(tokio::spawn(joint_trajectory(Arc::clone(&ctx), sub)));
        }
        let server = self.node.trigger_server(ns, "estop")?;
        tasks.push(tokio::spawn(estop(ctx, server)));
        Ok(tasks)
    }

    fn diagnose(&mut self, e: &Event, source: Source) {
        publish_status(
            &self.fleet.diagnostics,
            &self.stats,
            convert::event_status(e, source),
        );
    }
}

fn publish_status(p: &Publisher<DiagnosticArray>, stats: &GatewayStats, status: DiagnosticStatus) {
    let r = p.publish(convert::diagnostics(status, protocol::time::now_ns()));
    stats.sent(r.is_ok());
}

/// What a command endpoint of one robot needs.
struct CommandCtx {
    session: Session,
    robot: String,
    ns: String,
    kind: RobotKind,
    issuer: String,
    view: MirrorView,
    stats: Arc<GatewayStats>,
    diagnostics: Arc<Publisher<DiagnosticArray>>,
    trajectories: AtomicU64,
}

impl CommandCtx {
    /// Refuses a command: counted, logged, on `/diagnostics`.
    fn refuse(&self, what: &str, why: &str) {
        self.stats.refused.fetch_add(1, Ordering::Relaxed);
        tracing::warn!(robot = %self.robot, "ROS 2 {what} refused: {why}");
        self.report(
            DiagnosticStatus::WARN,
            format!("{what} refused: {why}"),
            what,
        );
    }

    fn malformed(&self, what: &str, why: &str) {
        self.stats.malformed.fetch_add(1, Ordering::Relaxed);
        tracing::warn!(robot = %self.robot, "ROS 2 {what}: a message that does not decode: {why}");
        self.report(
            DiagnosticStatus::WARN,
            format!("{what}: a message that does not decode: {why}"),
            what,
        );
    }

    fn report(&self, level: u8, message: String, topic: &str) {
        publish_status(
            &self.diagnostics,
            &self.stats,
            convert::status(
                &self.robot,
                level,
                message,
                Source::Gateway,
                vec![KeyValue {
                    key: "topic".into(),
                    value: format!("{}/{topic}", self.ns),
                }],
            ),
        );
    }

    /// The twin's gate for commands: mirrored, online, not a replay.
    fn commandable(&self) -> Result<(), String> {
        match (self.view)(&self.robot) {
            None => Err(format!("`{}` is not mirrored", self.robot)),
            Some(s) if s.replayed => Err(format!(
                "`{}` is a replay of a recording: nothing is sent to it",
                self.robot
            )),
            Some(s) if !s.online => Err(format!("`{}` is offline", self.robot)),
            Some(_) => Ok(()),
        }
    }
}

async fn cmd_vel(ctx: Arc<CommandCtx>, sub: ros2_client::Subscription<Twist>) {
    let mut stream: Option<TwistStream> = None;
    let mut messages = std::pin::pin!(sub.async_stream());
    while let Some(m) = messages.next().await {
        let twist = match m {
            Ok((t, _)) => t,
            Err(e) => {
                ctx.malformed("cmd_vel", &format!("{e:?}"));
                continue;
            }
        };
        let (v, w) = match convert::drive_twist(&twist) {
            Ok(vw) => vw,
            Err(why) => {
                ctx.refuse("cmd_vel", &why);
                continue;
            }
        };
        if let Err(why) = ctx.commandable() {
            ctx.refuse("cmd_vel", &why);
            continue;
        }
        if stream.is_none() {
            match TwistStream::open(
                &ctx.session,
                &ctx.robot,
                ctx.issuer.clone(),
                TELEOP_TWIST_HOLD_S,
                dds::COMMAND_TIMEOUT,
            )
            .await
            {
                Ok(s) => stream = Some(s),
                Err(e) => {
                    ctx.refuse("cmd_vel", &e.to_string());
                    continue;
                }
            }
        }
        if let Some(s) = &stream {
            match s.send(v, w).await {
                Ok(()) => {
                    ctx.stats.commands.fetch_add(1, Ordering::Relaxed);
                }
                Err(e) => {
                    ctx.refuse("cmd_vel", &e.to_string());
                    stream = None;
                }
            }
        }
    }
}

async fn joint_trajectory(ctx: Arc<CommandCtx>, sub: ros2_client::Subscription<JointTrajectory>) {
    let mut messages = std::pin::pin!(sub.async_stream());
    while let Some(m) = messages.next().await {
        let msg = match m {
            Ok((t, _)) => t,
            Err(e) => {
                ctx.malformed("joint_trajectory", &format!("{e:?}"));
                continue;
            }
        };
        let n = ctx.trajectories.fetch_add(1, Ordering::Relaxed);
        let id = format!(
            "ros2-{}-{}-{n}",
            ctx.robot,
            protocol::time::now_ns() / 1_000_000
        );
        let doc = match convert::trajectory(ctx.kind, &msg, id, &ctx.issuer) {
            Ok(d) => d,
            Err(why) => {
                ctx.refuse("joint_trajectory", &why);
                continue;
            }
        };
        if let Err(why) = ctx.commandable() {
            ctx.refuse("joint_trajectory", &why);
            continue;
        }
        // The execution runs on while the next message is read (a newer trajectory is the
        // twin's to accept or refuse).
        tokio::spawn(execute(Arc::clone(&ctx), doc));
    }
}

async fn execute(ctx: Arc<CommandCtx>, doc: protocol::messages::command::JointTrajectory) {
    let id = doc.id.clone();
    let req = ExecuteRequest {
        goal: None,
        trajectory: Some(doc),
        force: false,
        options: protocol::messages::motion::PlanOptionsDoc::default(),
    };
    ctx.stats.commands.fetch_add(1, Ordering::Relaxed);
    let r: Result<ExecuteReply, QueryError> = meshlink::query::call(
        &ctx.session,
        &keys::twin_execute(&ctx.robot),
        &req,
        EXECUTE_TIMEOUT,
    )
    .await;
    match r {
        Ok(reply) if reply.completed => {
            tracing::info!(robot = %ctx.robot, trajectory = %id, "ROS 2 trajectory executed");
            ctx.report(
                DiagnosticStatus::OK,
                format!("trajectory {id} executed (rehearsed first)"),
                "joint_trajectory",
            );
        }
        Ok(reply) => ctx.refuse(
            "joint_trajectory",
            &format!(
                "trajectory {id} did not complete: {}",
                reply.aborted.unwrap_or_else(|| "no reason given".into())
            ),
        ),
        Err(QueryError::Service(e)) if e.code == ErrorCode::RehearsalFailed => {
            ctx.refuse(
                "joint_trajectory",
                &format!("trajectory {id}: {}", e.message),
            );
        }
        Err(e) => ctx.refuse("joint_trajectory", &format!("trajectory {id}: {e}")),
    }
}

async fn estop(
    ctx: Arc<CommandCtx>,
    server: ros2_client::Server<crate::msgs::TriggerRequest, TriggerResponse>,
) {
    let mut requests = std::pin::pin!(server.receive_request_stream());
    while let Some(r) = requests.next().await {
        let id = match r {
            Ok((id, _)) => id,
            Err(e) => {
                ctx.malformed("estop", &format!("{e:?}"));
                continue;
            }
        };
        // An e-stop goes to the robot whatever the twin knows of it (as `twinctl estop`);
        // only a replay is refused.
        let replayed = (ctx.view)(&ctx.robot).is_some_and(|s| s.replayed);
        let response = if replayed {
            ctx.refuse("estop", "a replay of a recording: nothing is sent to it");
            TriggerResponse {
                success: false,
                message: format!("`{}` is a replay: nothing sent", ctx.robot),
            }
        } else {
            let doc = EStop {
                header: CommandHeader::now(&ctx.issuer),
                engage: true,
                reason: "ROS 2 e-stop (std_srvs/Trigger)".into(),
            };
            match send_command(&ctx.session, &ctx.robot, &doc.into(), dds::COMMAND_TIMEOUT).await {
                Ok(()) => {
                    ctx.stats.commands.fetch_add(1, Ordering::Relaxed);
                    tracing::warn!(robot = %ctx.robot, "e-stop from ROS 2 sent");
                    TriggerResponse {
                        success: true,
                        message: format!("e-stop sent to {}", ctx.robot),
                    }
                }
                Err(e) => {
                    ctx.refuse("estop", &e.to_string());
                    TriggerResponse {
                        success: false,
                        message: e.to_string(),
                    }
                }
            }
        };
        if let Err(e) = server.async_send_response(id, response).await {
            tracing::warn!(robot = %ctx.robot, "e-stop response not sent: {e:?}");
        }
    }
}
