//! The agent's Zenoh side: per robot, telemetry publishers, a command subscriber and a
//! liveliness token; one control loop ticks every robot of the process.

use std::future::Future;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::Arc;
use std::time::Duration;

use meshlink::{LinkError, TypedPublisher};
use protocol::keys;
use protocol::messages::command::{CommandHeader, EStop};
use protocol::messages::telemetry::{
    ControllerStatus, DriveState, Event, GripperState, Header, JointState, Stream,
};
use protocol::{Command, PerStream, RobotKind};
use tokio::sync::mpsc;
use zenoh::sample::{Sample, SampleKind};
use zenoh::Session;

use crate::config::AgentConfig;
use crate::controller::{Controller, Incoming, TickOutput};
use crate::emulator::drive::DriveReading;

/// Physics steps a robot may take in one loop iteration to catch up with wall time.
pub const MAX_CATCH_UP: u64 = 10;

/// Robots declared before a pause at start (see [`DECLARE_PAUSE`]).
pub const DECLARE_BATCH: usize = 50;

/// The pause between two batches of robot declarations at start.
pub const DECLARE_PAUSE: Duration = Duration::from_millis(10);

/// Commands a robot can have queued between two ticks before new ones are refused.
pub const INBOX_CAPACITY: usize = 1024;

/// Errors of an edge-agent process.
#[derive(Debug, thiserror::Error)]
pub enum AgentError {
    /// Bad configuration.
    #[error("invalid configuration: {0}")]
    Config(String),
    /// Zenoh failed.
    #[error(transparent)]
    Link(#[from] LinkError),
}

/// What the command subscriber shares with the control loop.
#[derive(Debug)]
struct Inbox {
    tx: mpsc::Sender<Incoming>,
    /// Set when an e-stop could not be queued: the loop engages it anyway.
    estop_overflow: AtomicBool,
    dropped: AtomicU64,
    /// Set when a command arrived; the loop handles it at once (not at the next tick).
    pending: AtomicBool,
    /// Wakes the control loop of the process.
    wake: Arc<tokio::sync::Notify>,
}

impl Inbox {
    fn receive(&self, sample: &Sample) {
        if sample.kind() != SampleKind::Put {
            return;
        }
        let key = sample.key_expr().as_str();
        let incoming = Command::decode_sample(key, &sample.payload().to_bytes());
        let is_estop = incoming.as_ref().is_ok_and(Command::is_estop_engage);
        let queued = self.tx.try_send(incoming);
        self.pending.store(true, Ordering::SeqCst);
        self.wake.notify_one();
        if queued.is_err() {
            let n = self.dropped.fetch_add(1, Ordering::Relaxed) + 1;
            if is_estop {
                self.estop_overflow.store(true, Ordering::SeqCst);
            }
            if n <= 10 || n.is_multiple_of(1000) {
                tracing::warn!(
                    key,
                    refused = n,
                    "command queue full: command refused{}",
                    if is_estop {
                        " (the e-stop is engaged on the next tick anyway)"
                    } else {
                        ""
                    }
                );
            }
        }
    }
}

/// The header of the next document of a stream whose counter is `seq`, stamped now.
fn next_header(controller: &Controller, kind: RobotKind, seq: &mut u64) -> Header {
    let h = Header {
        robot: controller.robot().to_owned(),
        kind,
        seq: *seq,
        tick: controller.tick(),
        stamp_ns: protocol::time::now_ns(),
    };
    *seq += 1;
    h
}

/// One robot of the process: its controller and its Zenoh declarations.
struct RobotNode {
    controller: Controller,
    kind: RobotKind,
    names: Vec<String>,
    rx: mpsc::Receiver<Incoming>,
    inbox: Arc<Inbox>,
    joints: TypedPublisher<JointState>,
    gripper: Option<TypedPublisher<GripperState>>,
    drive: Option<TypedPublisher<DriveState>>,
    status: TypedPublisher<ControllerStatus>,
    events: TypedPublisher<Event>,
    seqs: PerStream<u64>,
    plcs: Vec<crate::bridge::plc::Plc>,
    _subscriber: zenoh::pubsub::Subscriber<()>,
    _token: zenoh::liveliness::LivelinessToken,
}

impl RobotNode {
    async fn declare(
        session: &Session,
        id: &str,
        config: &AgentConfig,
        index: u64,
        wake: &Arc<tokio::sync::Notify>,
    ) -> Result<Self, AgentError> {
        let kind = config.kind;
        let description = kind.description();
        let (tx, rx) = mpsc::channel(INBOX_CAPACITY);
        let inbox = Arc::new(Inbox {
            tx,
            estop_overflow: AtomicBool::new(false),
            dropped: AtomicU64::new(0),
            pending: AtomicBool::new(false),
            wake: Arc::clone(wake),
        });
        let cb_inbox = Arc::clone(&inbox);
        let commands = keys::commands_of(id);
        let subscriber = session
            .declare_subscriber(commands.clone())
            .callback(move |sample| cb_inbox.receive(&sample))
            .await
            .map_err(|e| LinkError::zenoh(format!("declare subscriber {commands}"), &e))?;
        let joints =
            TypedPublisher::telemetry(session, id, config.cache_samples(config.rate_hz)).await?;
        let gripper = match description.gripper {
            Some(_) => Some(
                TypedPublisher::telemetry(session, id, config.cache_samples(config.rate_hz))
                    .await?,
            ),
            None => None,
        };
        let drive = match description.mobile_base {
            Some(_) => Some(
                TypedPublisher::telemetry(session, id, config.cache_samples(config.rate_hz))
                    .await?,
            ),
            None => None,
        };
        // Status changes and events must not be lost: their class blocks under congestion.
        // Every status and event of the window (a status per change and `status_rate_hz`; events
        // are rare: the same depth as the status).
        let status_cache = config.cache_samples(config.status_rate_hz.max(10.0) * 2.0);
        let status = TypedPublisher::telemetry(session, id, status_cache).await?;
        let events = TypedPublisher::telemetry(session, id, status_cache).await?;
        let alive = keys::alive(id);
        let token = session
            .liveliness()
            .declare_token(alive.clone())
            .await
            .map_err(|e| LinkError::zenoh(format!("declare liveliness token {alive}"), &e))?;
        Ok(Self {
            controller: Controller::new(id, kind, config.params, config.seed.wrapping_add(index)),
            kind,
            names: description.joint_names(),
            rx,
            inbox,
            joints,
            gripper,
            drive,
            status,
            events,
            seqs: PerStream::default(),
            plcs: Vec::new(),
            _subscriber: subscriber,
            _token: token,
        })
    }

    /// One control period: commands, `steps` physics steps of `dt` (more than one only when
    /// the loop fell behind), then one set of telemetry documents.
    async fn tick(&mut self, dt: f64, steps: u64, status_due: bool) -> Result<(), LinkError> {
        for plc in &mut self.plcs {
            for cmd in plc.commands(&self.controller.positions(), &self.names) {
                self.controller.handle(cmd);
            }
        }
        self.handle_commands();
        let mut out = self.controller.step(dt);
        for _ in 1..steps {
            // A localisation fix of a step caught up on is published with the last one; a
            // bench episode's sample is published for every step (a data set is made of them).
            let caught_up = out.drive.take();
            let fix = caught_up.as_ref().and_then(|d| d.fix);
            if let Some(r) = caught_up.filter(|r| r.bench.is_some()) {
                self.publish_drive(DriveReading { fix: None, ..r }).await?;
            }
            out = self.controller.step(dt);
            if let Some(d) = &mut out.drive {
                d.fix = d.fix.or(fix);
            }
        }
        let TickOutput {
            joints,
            gripper,
            drive,
        } = out;
        let doc = JointState {
            header: next_header(&self.controller, self.kind, &mut self.seqs[Stream::Joints]),
            names: self.names.clone(),
            position: joints.position,
            velocity: joints.velocity,
            effort: joints.effort,
        };
        for plc in &self.plcs {
            plc.publish(&crate::bridge::plc::PlcState {
                position: &doc.position,
                velocity: &doc.velocity,
                opening_pct: gripper.as_ref().map(|g| g.opening_pct),
                current_ma: gripper.as_ref().map(|g| g.current_ma),
                estop: self.controller.estop().0,
                manual: self.controller.mode()
                    == protocol::messages::telemetry::ControllerMode::Manual,
                moving: self.controller.trajectory().is_some_and(|t| {
                    t.phase == protocol::messages::telemetry::TrajectoryPhase::Executing
                }),
            });
        }
        self.joints.put(&doc).await?;
        if let (Some(p), Some(r)) = (&self.gripper, gripper) {
            let doc = GripperState {
                header: next_header(&self.controller, self.kind, &mut self.seqs[Stream::Gripper]),
                opening_pct: r.opening_pct,
                current_ma: r.current_ma,
                gripping: r.gripping,
                cable_diameter_mm: r.cable_diameter_mm,
                commanded_pct: Some(r.commanded_pct),
            };
            p.put(&doc).await?;
        }
        if let Some(r) = drive {
            self.publish_drive(r).await?;
        }
        self.publish_events(dt, status_due).await
    }

    async fn publish_drive(&mut self, r: DriveReading) -> Result<(), LinkError> {
        let Some(p) = &self.drive else {
            return Ok(());
        };
        let doc = DriveState {
            header: next_header(&self.controller, self.kind, &mut self.seqs[Stream::Drive]),
            motors: r.motors,
            pose: r.pose,
            twist: r.twist,
            command_stamp_ns: r.command_stamp_ns,
            fix: r.fix,
            bench: r.bench,
        };
        p.put(&doc).await
    }

    /// Hands every queued command to the controller (commands are handled as they arrive,
    /// between two physics steps).
    fn handle_commands(&mut self) {
        self.inbox.pending.store(false, Ordering::SeqCst);
        if self.inbox.estop_overflow.swap(false, Ordering::SeqCst) {
            self.controller.handle(Ok(Command::Estop(EStop {
                header: CommandHeader::now("edge-agent"),
                engage: true,
                reason: "an e-stop arrived while the command queue was full".into(),
            })));
        }
        while let Ok(cmd) = self.rx.try_recv() {
            self.controller.handle(cmd);
        }
    }

    /// Commands that arrived since the last tick: handled now, their events and the changed
    /// status published at once (an acknowledgement does not wait for the next tick).
    async fn on_commands(&mut self, dt: f64) -> Result<(), LinkError> {
        if !self.inbox.pending.load(Ordering::SeqCst) {
            return Ok(());
        }
        self.handle_commands();
        self.publish_events(dt, false).await
    }

    /// Publishes the controller's pending events, and its status when it changed or is due.
    async fn publish_events(&mut self, dt: f64, status_due: bool) -> Result<(), LinkError> {
        for e in self.controller.take_events() {
            let doc = Event {
                header: next_header(&self.controller, self.kind, &mut self.seqs[Stream::Events]),
                severity: e.severity,
                code: e.code,
                message: e.message,
                tick: e.tick,
                subject: e.subject,
            };
            tracing::info!(robot = %doc.header.robot, code = %doc.code, "{}", doc.message);
            self.events.put(&doc).await?;
        }
        if self.controller.take_status_changed() || status_due {
            let (estop, reason) = self.controller.estop();
            let doc = ControllerStatus {
                header: next_header(&self.controller, self.kind, &mut self.seqs[Stream::Status]),
                mode: self.controller.mode(),
                estop,
                estop_reason: reason.map(str::to_owned),
                tick: self.controller.tick(),
                control_rate_hz: 1.0 / dt,
                trajectory: self.controller.trajectory(),
                faults: self.controller.faults().to_vec(),
            };
            self.status.put(&doc).await?;
        }
        Ok(())
    }
}

/// Runs an edge-agent process until `shutdown` resolves.
pub async fn run(
    config: AgentConfig,
    shutdown: impl Future<Output = ()>,
) -> Result<(), AgentError> {
    config.validate().map_err(AgentError::Config)?;
    let session = meshlink::open_session(&config.zenoh).await?;
    let result = serve(&session, &config, shutdown).await;
    if let Err(e) = session.close().await {
        tracing::warn!("closing the zenoh session: {e}");
    }
    result
}

/// Runs the agent's robots on an open session until `shutdown` resolves.
pub async fn serve(
    session: &Session,
    config: &AgentConfig,
    shutdown: impl Future<Output = ()>,
) -> Result<(), AgentError> {
    config.validate().map_err(AgentError::Config)?;
    // The model this agent runs, for a twin (or any node) that lacks it.
    let _model = robot_models::mesh::serve(session, &[config.kind])
        .await
        .map_err(|e| AgentError::Config(format!("serving the robot model: {e}")))?;
    let mut robots = Vec::with_capacity(config.count);
    let wake = Arc::new(tokio::sync::Notify::new());
    // Each robot declares its publishers, command subscriber and liveliness token (5-6
    // declarations, more with caches); a fleet's thousands at once filled the links' queues
    // ("Unable to push non droppable network message"): they go in paced batches.
    let declaring = std::time::Instant::now();
    for (i, id) in config.robot_ids().iter().enumerate() {
        robots.push(RobotNode::declare(session, id, config, i as u64, &wake).await?);
        if (i + 1) % DECLARE_BATCH == 0 {
            tokio::time::sleep(DECLARE_PAUSE).await;
        }
    }
    tracing::info!(
        robots = robots.len(),
        "declared {} robots in {} ms",
        robots.len(),
        declaring.elapsed().as_millis()
    );
    let mut plc_servers = Vec::new();
    if let Some(robot) = robots.first_mut() {
        for (addr, map) in &config.plc {
            let (plc, server) = crate::bridge::plc::serve(*addr, map)
                .await
                .map_err(|e| AgentError::Config(format!("--plc-listen {addr}: {e}")))?;
            robot.plcs.push(plc);
            plc_servers.push(server);
        }
    }
    // Telemetry published before the mesh's subscriptions have reached this process reaches
    // nobody: the first robot waits (up to 3 s) for a subscriber of its joints before the
    // control loop starts; with no twin in reach the agent starts anyway.
    // A peer's declarations arrive one after another: once the first matches, a short
    // settle lets the others (the recorder's next to the mirror's) arrive too.
    if let Some(first) = robots.first() {
        if first.joints.wait_matched(Duration::from_secs(3)).await {
            tokio::time::sleep(Duration::from_millis(250)).await;
        } else {
            tracing::info!("no subscriber of the telemetry yet: publishing anyway");
        }
    }
    tracing::info!(
        kind = %config.kind,
        robots = robots.len(),
        rate_hz = config.rate_hz,
        "edge agent running: {}",
        summarize(&config.robot_ids())
    );
    let dt = 1.0 / config.rate_hz;
    let status_every = (config.rate_hz / config.status_rate_hz).round().max(1.0) as u64;
    let mut interval = tokio::time::interval(Duration::from_secs_f64(dt));
    // A controller never bursts: when the loop falls behind (an overloaded machine), the
    // physics catches up with several fixed steps (at most MAX_CATCH_UP) and the robot
    // publishes once; telemetry then comes at a lower rate, with `tick` jumping.
    interval.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Skip);
    tokio::pin!(shutdown);
    let started = tokio::time::Instant::now();
    let mut loops: u64 = 0;
    let mut steps_done: u64 = 0;
    let mut skipped: u64 = 0;
    loop {
        tokio::select! {
            biased;
            () = &mut shutdown => break,
            () = wake.notified() => {
                for r in &mut robots {
                    if let Err(e) = r.on_commands(dt).await {
                        tracing::warn!(robot = r.controller.robot(), "publishing events: {e}");
                    }
                }
            }
            _ = interval.tick() => {
                loops += 1;
                let due = (started.elapsed().as_secs_f64() / dt).floor() as u64 + 1;
                let behind = due.saturating_sub(steps_done).max(1);
                let steps = behind.min(MAX_CATCH_UP);
                skipped += behind - steps;
                steps_done += behind;
                let status_due = loops.is_multiple_of(status_every);
                for r in &mut robots {
                    if let Err(e) = r.tick(dt, steps, status_due).await {
                        tracing::warn!(robot = r.controller.robot(), "publishing telemetry: {e}");
                    }
                }
            }
        }
    }
    if skipped > 0 {
        tracing::warn!(skipped, "the control loop fell behind by more than {MAX_CATCH_UP} periods; physics steps were skipped");
    }
    for r in &robots {
        let dropped = r.inbox.dropped.load(Ordering::Relaxed);
        if dropped > 0 {
            tracing::warn!(
                robot = r.controller.robot(),
                dropped,
                "commands refused because the queue was full"
            );
        }
    }
    tracing::info!("edge agent stopped");
    drop(robots);
    Ok(())
}

fn summarize(ids: &[String]) -> String {
    match ids {
        [] => String::new(),
        [one] => one.clone(),
        [first, .., last] => format!("{first} .. {last}"),
    }
}
