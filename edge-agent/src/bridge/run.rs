//! The bridge loop (`edge-agent --source modbus`): connect to the device (retried with
//! backoff), poll the mapped registers at the mapping's rate and publish the robot's telemetry
//! on its usual keys, hold the robot's liveliness token only while the device answers, and
//! write the twin's commands to the mapped command registers.

use std::collections::HashMap;
use std::future::Future;
use std::time::Duration;

use meshlink::{LinkError, TypedPublisher};
use protocol::keys;
use protocol::messages::command::CommandKind;
use protocol::messages::telemetry::{
    ControllerMode, ControllerStatus, Event, GripperState, JointState, Severity,
};
use protocol::{Command, EventCode};
use tokio::sync::mpsc;
use zenoh::Session;

use super::mapping::{Mapping, Point, ReadField, WriteField};
use super::mapping::{Mode, Source};
use super::sample::{self, Note, Seqs, Tracker};
use super::{modbus, opcua};

/// Why the bridge stopped.
#[derive(Debug, thiserror::Error)]
pub enum BridgeError {
    /// Zenoh failed.
    #[error(transparent)]
    Link(#[from] LinkError),
    /// ROS 2 (DDS) could not start.
    #[error("{0}")]
    Ros2(String),
}

/// Backoff between connection attempts: from `FIRST` doubling up to `MAX`.
const FIRST: Duration = Duration::from_millis(100);
const MAX: Duration = Duration::from_secs(5);

/// A command for the device: the writes it becomes, in order.
type Writes = Vec<(WriteField, f64)>;

/// A twin command as the device gets it.
#[derive(Debug, Clone, PartialEq)]
struct DeviceCommand {
    /// The writes, in order.
    writes: Writes,
    /// The trajectory id, for a move.
    trajectory: Option<String>,
    /// An e-stop (queued apart, written first).
    estop: bool,
}

/// What the command subscriber queues for the loop: a command's writes, or the text of the
/// `command.rejected` event for one that does not decode or that the mapping cannot carry
/// (the same report an emulated controller gives).
type Inbound = Result<DeviceCommand, String>;

/// Turns a command document on `key` into the writes of the mapped command fields.
fn command_of(m: &Mapping, key: &str, bytes: &[u8]) -> Inbound {
    let command = Command::decode_sample(key, bytes).map_err(|e| e.rejection())?;
    let names = m.kind.description().joint_names();
    let mut trajectory = None;
    let out = match &command {
        Command::Estop(c) => vec![(WriteField::Estop, f64::from(u8::from(c.engage)))],
        Command::Mode(c) => vec![(
            WriteField::Manual,
            f64::from(u8::from(c.mode == ControllerMode::Manual)),
        )],
        Command::Gripper(c) => vec![(WriteField::GripperOpening, c.opening_pct)],
        Command::Trajectory(c) => {
            // A device takes a goal, not a timed path: the last point, then the start.
            trajectory = Some(c.id.clone());
            let Some(last) = c.points.last() else {
                return Err(format!("trajectory {} rejected: it has no points", c.id));
            };
            let mut w: Writes = c
                .joint_names
                .iter()
                .zip(&last.positions)
                .filter_map(|(n, q)| {
                    names
                        .iter()
                        .position(|x| x == n)
                        .map(|i| (WriteField::Goal(i), *q))
                })
                .collect();
            w.push((WriteField::Move, 1.0));
            w
        }
        Command::Twist(_) | Command::Fault(_) => {
            return Err(format!(
                "`{}` command rejected: a bridged {} device takes no {} commands",
                command.kind(),
                m.kind,
                command.kind()
            ))
        }
    };
    Ok(DeviceCommand {
        writes: out,
        trajectory,
        estop: command.kind() == CommandKind::Estop,
    })
}

/// The robot's command subscriber: each command becomes its writes, queued for the loop
/// (e-stops in a queue of their own, which the loop serves first).
async fn command_subscriber(
    session: &Session,
    m: &Mapping,
    estops: mpsc::Sender<DeviceCommand>,
    tx: mpsc::Sender<Inbound>,
) -> Result<zenoh::pubsub::Subscriber<()>, BridgeError> {
    let cm = m.clone();
    let commands = keys::commands_of(&m.robot);
    Ok(session
        .declare_subscriber(commands.clone())
        .callback(move |s| {
            let bytes = s.payload().to_bytes();
            let inbound = command_of(&cm, s.key_expr().as_str(), &bytes);
            let queued = match inbound {
                Ok(c) if c.estop => estops.try_send(c).is_ok(),
                other => tx.try_send(other).is_ok(),
            };
            if !queued {
                tracing::warn!(key = %s.key_expr(), "bridge: command queue full, command dropped");
            }
        })
        .await
        .map_err(|e| LinkError::zenoh(format!("declare subscriber {commands}"), &e))?)
}

/// A connected device.
enum Device {
    Modbus {
        ctx: tokio_modbus::client::Context,
        plan: Vec<(super::mapping::Table, u16, u16)>,
    },
    Opcua {
        session: std::sync::Arc<::opcua::client::Session>,
        event_loop: tokio::task::JoinHandle<::opcua::types::StatusCode>,
        /// With `mode = "subscribe"`: the subscription's latest values.
        subscribed: Option<opcua::Subscribed>,
    },
}

impl Drop for Device {
    fn drop(&mut self) {
        if let Self::Opcua { event_loop, .. } = self {
            event_loop.abort();
        }
    }
}

impl Device {
    /// Connects to the device of `m`, retrying with `backoff` (doubled after each failure, up
    /// to `MAX`).
    async fn connect(m: &Mapping, backoff: &mut Duration) -> Self {
        loop {
            let attempt = match m.source {
                Source::Modbus => match m.address.parse() {
                    Ok(addr) => tokio::time::timeout(
                        Duration::from_secs(2),
                        tokio_modbus::client::tcp::connect_slave(
                            addr,
                            tokio_modbus::Slave(m.unit_id),
                        ),
                    )
                    .await
                    .map_err(|_| "connect timed out".to_owned())
                    .and_then(|r| r.map_err(|e| e.to_string()))
                    .map(|ctx| Self::Modbus {
                        ctx,
                        plan: modbus::read_plan(&m.reads),
                    }),
                    Err(_) => Err(format!("`{}` is not host:port", m.address)),
                },
                Source::Opcua => match opcua::connect(m).await {
                    Ok((session, event_loop)) => {
                        let subscribed = match m.mode {
                            Mode::Poll => Ok(None),
                            Mode::Subscribe => {
                                opcua::subscribe(&session, m).await.map(|sub| {
                                    tracing::info!(device = %m.address, "bridge: subscribed to {} nodes, published every {:.0} ms", m.reads.len(), 1000.0 / m.poll_hz);
                                    Some(sub)
                                })
                            }
                        };
                        match subscribed {
                            Ok(subscribed) => Ok(Self::Opcua {
                                session,
                                event_loop,
                                subscribed,
                            }),
                            Err(e) => {
                                event_loop.abort();
                                Err(e.to_string())
                            }
                        }
                    }
                    Err(e) => Err(e.to_string()),
                },
            };
            match attempt {
                Ok(d) => return d,
                Err(e) => {
                    tracing::warn!(device = %m.address, "bridge: cannot connect: {e}; retrying in {backoff:?}");
                }
            }
            tokio::time::sleep(*backoff).await;
            *backoff = (*backoff * 2).min(MAX);
        }
    }

    /// The subscription's wake-up, when the device is subscribed to.
    fn changed(&self) -> Option<std::sync::Arc<tokio::sync::Notify>> {
        match self {
            Self::Opcua {
                subscribed: Some(s),
                ..
            } => Some(std::sync::Arc::clone(&s.changed)),
            _ => None,
        }
    }

    /// A subscribed device's values after a notification: `Ok(None)` until every point has
    /// had its first value; the error of a bad value or a closed session.
    fn latest(&self, m: &Mapping) -> Result<Option<HashMap<ReadField, f64>>, String> {
        let Self::Opcua {
            subscribed: Some(s),
            event_loop,
            ..
        } = self
        else {
            return Ok(None);
        };
        if event_loop.is_finished() {
            return Err(format!("opc ua {}: session closed", m.address));
        }
        let l = s.latest.lock();
        if let Some(e) = &l.error {
            return Err(format!("opc ua {}: {e}", m.address));
        }
        Ok((l.values.len() == m.reads.len()).then(|| l.values.clone()))
    }

    /// A subscribed device still answers: its session runs, no bad value came, and a read of
    /// every point succeeds (its values).
    async fn check(&mut self, m: &Mapping) -> Result<HashMap<ReadField, f64>, String> {
        self.latest(m)?;
        self.read(m).await
    }

    async fn read(&mut self, m: &Mapping) -> Result<HashMap<ReadField, f64>, String> {
        match self {
            Self::Modbus { ctx, plan } => modbus::read_all(ctx, m, plan)
                .await
                .map_err(|e| e.to_string()),
            Self::Opcua { session, .. } => {
                opcua::read_all(session, m).await.map_err(|e| e.to_string())
            }
        }
    }

    async fn write(
        &mut self,
        m: &Mapping,
        p: &Point<WriteField>,
        value: f64,
    ) -> Result<(), String> {
        match self {
            Self::Modbus { ctx, .. } => modbus::write_point(ctx, &m.address, p, value)
                .await
                .map_err(|e| e.to_string()),
            Self::Opcua { session, .. } => opcua::write_point(session, &m.address, p, value)
                .await
                .map_err(|e| e.to_string()),
        }
    }
}

/// The bridge process: one Zenoh session, the bridge of `m` until `shutdown` resolves.
///
/// # Errors
/// The session or a declaration failed.
pub async fn run(
    m: Mapping,
    zenoh: &meshlink::ZenohArgs,
    shutdown: impl Future<Output = ()>,
) -> Result<(), BridgeError> {
    let session = meshlink::open_session(zenoh).await?;
    let result = run_device(&session, m, shutdown).await;
    if let Err(e) = session.close().await {
        tracing::warn!("closing the zenoh session: {e}");
    }
    result
}

/// Runs the bridge of `m` (Modbus or OPC UA) on `session` until `shutdown` resolves.
///
/// # Errors
/// Zenoh declarations failed (device failures are retried, never fatal).
pub async fn run_device(
    session: &Session,
    m: Mapping,
    shutdown: impl Future<Output = ()>,
) -> Result<(), BridgeError> {
    let id = m.robot.clone();
    let mut out = Outputs::declare(session, &m).await?;
    let (etx, mut estops) = mpsc::channel::<DeviceCommand>(16);
    let (tx, mut rx) = mpsc::channel::<Inbound>(64);
    let _subscriber = command_subscriber(session, &m, etx, tx).await?;
    let by_field: HashMap<WriteField, Point<WriteField>> =
        m.writes.iter().map(|p| (p.field, p.clone())).collect();
    let period = Duration::from_secs_f64(1.0 / m.poll_hz);
    let started = tokio::time::Instant::now();
    let now_s = || started.elapsed().as_secs_f64();
    let mut tracker = Tracker::default();
    let mut tick = 0u64;
    let mut backoff = FIRST;
    // The last e-stop received while the device was unreachable: written first on reconnect.
    let mut held_estop: Option<DeviceCommand> = None;
    tokio::pin!(shutdown);
    loop {
        let mut device = loop {
            tokio::select! {
                biased;
                () = &mut shutdown => return Ok(()),
                Some(c) = estops.recv() => held_estop = Some(c),
                Some(c) = rx.recv() => {
                    if let Some(note) = refused_offline(&m, c) {
                        out.event(&m, note, tick, protocol::time::now_ns()).await?;
                    }
                }
                d = Device::connect(&m, &mut backoff) => break d,
            }
        };
        if let Some(c) = held_estop.take() {
            // A failure here is the device failing again: the poll below finds it.
            let _ = apply(&mut device, &m, &by_field, &c).await;
        }
        let mut token = None;
        let mut interval = tokio::time::interval(period);
        interval.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Skip);
        // Subscribed: the device sends its changes; a read of every point each
        // `HEALTH_PERIOD` checks that it still answers (and is published too).
        let changed = device.changed();
        let mut health = tokio::time::interval(HEALTH_PERIOD);
        let failure: String = loop {
            let values = tokio::select! {
                biased;
                () = &mut shutdown => return Ok(()),
                Some(c) = estops.recv() => {
                    if let Err(e) = apply(&mut device, &m, &by_field, &c).await {
                        let note = Note { severity: Severity::Alarm, code: EventCode::CommandRejected, message: format!("e-stop not written to the device: {e}"), subject: None };
                        out.event(&m, note, tick, protocol::time::now_ns()).await?;
                    }
                    continue;
                }
                Some(c) = rx.recv() => {
                    if let Some(note) = write(&mut device, &m, &by_field, &mut tracker, now_s(), c).await {
                        out.event(&m, note, tick, protocol::time::now_ns()).await?;
                    }
                    continue;
                }
                _ = interval.tick(), if changed.is_none() => match device.read(&m).await {
                    Ok(v) => v,
                    Err(e) => break e,
                },
                () = notified(changed.as_deref()), if changed.is_some() => match device.latest(&m) {
                    Ok(Some(v)) => v,
                    Ok(None) => continue,
                    Err(e) => break e,
                },
                // Also published: a device at rest sends no notification, and the tracker's
                // timeouts need a value now and then.
                _ = health.tick(), if changed.is_some() => match device.check(&m).await {
                    Ok(v) => v,
                    Err(e) => break e,
                },
            };
            if token.is_none() {
                token = Some(online(session, &m).await?);
                backoff = FIRST;
            }
            tick += 1;
            let stamp = protocol::time::now_ns();
            out.poll(&m, &values, tick, stamp).await?;
            for note in tracker.poll(&values, now_s()) {
                out.event(&m, note, tick, stamp).await?;
            }
        };
        if let Some(note) = tracker.lost() {
            out.event(&m, note, tick, protocol::time::now_ns()).await?;
        }
        drop(token);
        drop(device);
        tracing::warn!(robot = %id, "bridge: {failure}; robot offline, reconnecting in {backoff:?}");
        tokio::time::sleep(backoff).await;
        backoff = (backoff * 2).min(MAX);
    }
}

/// Writes a command to an answering device; the event it makes, if any (a trajectory accepted
/// or refused, a command that did not decode).
async fn write(
    device: &mut Device,
    m: &Mapping,
    by_field: &HashMap<WriteField, Point<WriteField>>,
    tracker: &mut Tracker,
    now_s: f64,
    c: Inbound,
) -> Option<Note> {
    let c = match c {
        Ok(c) => c,
        Err(why) => return Some(rejected(why, None)),
    };
    let result = apply(device, m, by_field, &c).await;
    let tid = c.trajectory?;
    Some(match result {
        Ok(()) => tracker.accepted(m, &tid, now_s),
        Err(e) => rejected(format!("trajectory {tid} rejected: {e}"), Some(tid)),
    })
}

/// What a command gets while the device does not answer: nothing but an e-stop waits for it;
/// a trajectory is refused with an event, other commands are dropped (logged).
fn refused_offline(m: &Mapping, c: Inbound) -> Option<Note> {
    match c {
        Ok(DeviceCommand {
            trajectory: Some(tid),
            ..
        }) => Some(rejected(
            format!(
                "trajectory {tid} rejected: the device at {} does not answer",
                m.address
            ),
            Some(tid),
        )),
        Ok(_) => {
            tracing::warn!(device = %m.address, "bridge: command dropped, the device does not answer");
            None
        }
        Err(why) => Some(rejected(why, None)),
    }
}

/// The `command.rejected` warning of a command the bridge did not write.
fn rejected(message: String, subject: Option<String>) -> Note {
    Note {
        severity: Severity::Warning,
        code: EventCode::CommandRejected,
        message,
        subject,
    }
}

/// The robot's liveliness token, declared when its device answers.
async fn online(
    session: &Session,
    m: &Mapping,
) -> Result<zenoh::liveliness::LivelinessToken, BridgeError> {
    let alive = keys::alive(&m.robot);
    let token = session
        .liveliness()
        .declare_token(alive.clone())
        .await
        .map_err(|e| LinkError::zenoh(format!("declare liveliness token {alive}"), &e))?;
    tracing::info!(device = %m.address, robot = %m.robot, "bridge: device answering, robot online");
    Ok(token)
}

/// How often a subscribed device is read to check that it still answers.
const HEALTH_PERIOD: Duration = Duration::from_secs(1);

/// Waits for the subscription's next notification (never, without one).
async fn notified(changed: Option<&tokio::sync::Notify>) {
    match changed {
        Some(n) => n.notified().await,
        None => std::future::pending().await,
    }
}

/// The bridged robot's publishers and their sequence numbers.
struct Outputs {
    joints: TypedPublisher<JointState>,
    gripper: TypedPublisher<GripperState>,
    status: TypedPublisher<ControllerStatus>,
    events: TypedPublisher<Event>,
    seqs: Seqs,
}

impl Outputs {
    async fn declare(session: &Session, m: &Mapping) -> Result<Self, BridgeError> {
        let robot = &m.robot;
        Ok(Self {
            joints: TypedPublisher::telemetry(session, robot, 0).await?,
            gripper: TypedPublisher::telemetry(session, robot, 0).await?,
            status: TypedPublisher::telemetry(session, robot, 0).await?,
            events: TypedPublisher::telemetry(session, robot, 0).await?,
            seqs: Seqs::default(),
        })
    }

    /// Publishes the documents of one poll.
    async fn poll(
        &mut self,
        m: &Mapping,
        values: &HashMap<ReadField, f64>,
        tick: u64,
        stamp_ns: u64,
    ) -> Result<(), BridgeError> {
        let docs = sample::documents(m, values, tick, stamp_ns, &mut self.seqs);
        if let Some(d) = docs.joints {
            self.joints.put(&d).await?;
        }
        if let Some(d) = docs.gripper {
            self.gripper.put(&d).await?;
        }
        if let Some(d) = docs.status {
            self.status.put(&d).await?;
        }
        Ok(())
    }

    /// Publishes an event.
    async fn event(
        &mut self,
        m: &Mapping,
        note: Note,
        tick: u64,
        stamp_ns: u64,
    ) -> Result<(), BridgeError> {
        let doc = sample::event(m, note, tick, stamp_ns, &mut self.seqs);
        Ok(self.events.put(&doc).await?)
    }
}

/// Writes a command's points to the device, in order; the first failure ends it.
async fn apply(
    device: &mut Device,
    m: &Mapping,
    by_field: &HashMap<WriteField, Point<WriteField>>,
    c: &DeviceCommand,
) -> Result<(), String> {
    for (field, value) in &c.writes {
        let Some(p) = by_field.get(field) else {
            let e = format!("the mapping has no point for {field:?}");
            tracing::warn!("bridge: {e}");
            return Err(e);
        };
        if let Err(e) = device.write(m, p, *value).await {
            tracing::warn!("bridge: {e}");
            return Err(e);
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::super::mapping::parse;
    use super::super::mapping::Table;
    use super::super::modbus::RegisterBank;
    use super::*;
    use protocol::messages::command::EStop;
    use protocol::messages::telemetry::Stream;

    /// The test device's mapping at `addr`: the rail and the e-stop read, the e-stop command
    /// written to `write_register`.
    fn mapping(addr: &str, write_register: u16) -> String {
        format!(
            r#"robot = "bridged-1"
kind = "wiring7"
source = "modbus"
address = "{addr}"
poll_hz = 100
[[read]]
field = "joints.position.rail"
register = 0
unit = "mm"
[[read]]
field = "status.estop"
register = 10
type = "bool"
[[write]]
field = "cmd.estop"
register = {write_register}
type = "bool"
"#
        )
    }

    #[test]
    fn a_bad_command_is_reported_as_an_emulated_controller_reports_it() {
        let m = parse(&mapping("127.0.0.1:1502", 20)).unwrap();
        let mut controller = crate::controller::Controller::new(
            "bridged-1",
            protocol::RobotKind::Wiring7,
            crate::controller::EmulatorParams::default(),
            1,
        );
        for (key, bytes) in [
            ("fleet/bridged-1/cmd/estop", &b"not json"[..]),
            (
                "fleet/bridged-1/cmd/estop",
                br#"{"schema":"twinmesh.mode","version":1}"#,
            ),
            ("fleet/bridged-1/cmd/jump", b"{}"),
        ] {
            let bridged = command_of(&m, key, bytes).unwrap_err();
            controller.handle(Command::decode_sample(key, bytes));
            let events = controller.take_events();
            assert_eq!(events.len(), 1, "{key}");
            assert_eq!(events[0].code, EventCode::CommandRejected);
            assert_eq!(events[0].message, bridged, "{key}");
        }
        // What the mapping cannot carry is refused with a reason, not dropped.
        let twist = protocol::encode(&protocol::messages::command::TwistCommand {
            header: protocol::messages::command::CommandHeader::now("t"),
            linear: 0.1,
            angular: 0.0,
            timeout_s: 1.0,
        })
        .unwrap();
        let why = command_of(&m, "fleet/bridged-1/cmd/twist", &twist).unwrap_err();
        assert!(why.contains("takes no twist commands"), "{why}");
    }

    #[tokio::test(flavor = "multi_thread")]
    async fn the_bridge_publishes_the_device_and_writes_commands_to_it() {
        let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
        let addr = listener.local_addr().unwrap();
        let bank = RegisterBank::new(256);
        bank.set(Table::Holding, 0, &[1500]); // rail 1500 mm
        let server = tokio::spawn(bank.clone().serve(listener, std::future::pending()));
        // The same register read and written: refused as an overlap.
        assert!(parse(&mapping(&addr.to_string(), 10))
            .unwrap_err()
            .message
            .contains("register 10 is also used"));
        let m = parse(&mapping(&addr.to_string(), 20)).unwrap();
        let mut c = zenoh::Config::default();
        c.insert_json5("scouting/multicast/enabled", "false")
            .unwrap();
        c.insert_json5("listen/endpoints", r#"["tcp/127.0.0.1:0"]"#)
            .unwrap();
        let session = zenoh::open(c).await.unwrap();
        let sub = session
            .declare_subscriber(keys::telemetry("bridged-1", Stream::Joints))
            .await
            .unwrap();
        let (stop, stopped) = tokio::sync::oneshot::channel::<()>();
        let s2 = session.clone();
        let bridge = tokio::spawn(async move {
            run_device(&s2, m, async {
                let _ = stopped.await;
            })
            .await
        });
        let sample = tokio::time::timeout(Duration::from_secs(10), sub.recv_async())
            .await
            .unwrap()
            .unwrap();
        let j: JointState = protocol::decode(&sample.payload().to_bytes()).unwrap();
        assert!((j.position[0] - 1.5).abs() < 1e-12, "{j:?}");
        // An e-stop from the twin lands in the device's command register.
        let estop = EStop {
            header: protocol::messages::command::CommandHeader::now("test"),
            engage: true,
            reason: "test".into(),
        };
        let key = keys::command("bridged-1", CommandKind::Estop);
        let deadline = tokio::time::Instant::now() + Duration::from_secs(10);
        while bank.get(Table::Holding, 20, 1).unwrap()[0] != 1 {
            session
                .put(&key, protocol::encode(&estop).unwrap())
                .await
                .unwrap();
            assert!(
                tokio::time::Instant::now() < deadline,
                "the e-stop never reached register 20"
            );
            tokio::time::sleep(Duration::from_millis(50)).await;
        }
        let _ = stop.send(());
        bridge.await.unwrap().unwrap();
        server.abort();
        session.close().await.unwrap();
    }
}
