//! The bridge loop (`edge-agent --source modbus`): connect to the device (retried with
//! backoff), poll the mapped registers at the mapping's rate and publish the robot's telemetry
//! on its usual keys, hold the robot's liveliness token only while the device answers, and
//! write the twin's commands to the mapped command registers.

use std::collections::HashMap;
use std::future::Future;
use std::time::Duration;

use meshlink::{LinkError, Traffic, TypedPublisher};
use protocol::keys::{self, ParsedKey};
use protocol::messages::command::{
    CommandKind, EStop, GripperCommand, JointTrajectory, ModeCommand,
};
use protocol::messages::telemetry::{
    ControllerMode, ControllerStatus, GripperState, JointState, Stream,
};
use tokio::sync::mpsc;
use zenoh::Session;

use super::mapping::{Mapping, Point, WriteField};
use super::modbus::{self, ModbusError};
use super::sample::{self, Seqs};

/// Why the bridge stopped.
#[derive(Debug, thiserror::Error)]
pub enum BridgeError {
    /// Zenoh failed.
    #[error(transparent)]
    Link(#[from] LinkError),
    /// The mapping's source has no bridge here.
    #[error(transparent)]
    Unsupported(#[from] UnsupportedSource),
}

/// Backoff between connection attempts: from `FIRST` doubling up to `MAX`.
const FIRST: Duration = Duration::from_millis(100);
const MAX: Duration = Duration::from_secs(5);

/// A command for the device: the writes it becomes, in order.
type Writes = Vec<(WriteField, f64)>;

/// Turns a command document on `key` into the writes of the mapped command fields; `None` for
/// a command the mapping cannot carry (logged).
fn writes_of(m: &Mapping, key: &str, bytes: &[u8]) -> Option<Writes> {
    let Some(ParsedKey::Command {
        command: Some(kind),
        ..
    }) = keys::parse(key)
    else {
        return None;
    };
    let names = m.kind.description().joint_names();
    let out = match kind {
        CommandKind::Estop => {
            let c: EStop = protocol::decode(bytes).ok()?;
            vec![(WriteField::Estop, f64::from(u8::from(c.engage)))]
        }
        CommandKind::Mode => {
            let c: ModeCommand = protocol::decode(bytes).ok()?;
            vec![(
                WriteField::Manual,
                f64::from(u8::from(c.mode == ControllerMode::Manual)),
            )]
        }
        CommandKind::Gripper => {
            let c: GripperCommand = protocol::decode(bytes).ok()?;
            vec![(WriteField::GripperOpening, c.opening_pct)]
        }
        CommandKind::Trajectory => {
            // A device takes a goal, not a timed path: the last point, then the start.
            let c: JointTrajectory = protocol::decode(bytes).ok()?;
            let last = c.points.last()?;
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
        _ => return None,
    };
    Some(out)
}

/// The robot's command subscriber: each command becomes its writes, queued for the loop.
async fn command_subscriber(
    session: &Session,
    m: &Mapping,
    tx: mpsc::Sender<Writes>,
) -> Result<zenoh::pubsub::Subscriber<()>, BridgeError> {
    let cm = m.clone();
    let commands = keys::commands_of(&m.robot);
    Ok(session
        .declare_subscriber(commands.clone())
        .callback(move |s| {
            let bytes = s.payload().to_bytes();
            if let Some(w) = writes_of(&cm, s.key_expr().as_str(), &bytes) {
                if tx.try_send(w).is_err() {
                    tracing::warn!(key = %s.key_expr(), "bridge: command queue full, command dropped");
                }
            } else {
                tracing::warn!(key = %s.key_expr(), "bridge: command not carried by the mapping or not decodable");
            }
        })
        .await
        .map_err(|e| LinkError::zenoh(format!("declare subscriber {commands}"), &e))?)
}

/// Connects to the device, retrying with `backoff` (doubled after each failure, up to `MAX`).
async fn connect(
    addr: std::net::SocketAddr,
    m: &Mapping,
    backoff: &mut Duration,
) -> tokio_modbus::client::Context {
    loop {
        let attempt = tokio::time::timeout(
            Duration::from_secs(2),
            tokio_modbus::client::tcp::connect_slave(addr, tokio_modbus::Slave(m.unit_id)),
        )
        .await;
        match attempt {
            Ok(Ok(ctx)) => return ctx,
            Ok(Err(e)) => {
                tracing::warn!(device = %m.address, "bridge: cannot connect: {e}; retrying in {backoff:?}");
            }
            Err(_) => {
                tracing::warn!(device = %m.address, "bridge: connect timed out; retrying in {backoff:?}");
            }
        }
        tokio::time::sleep(*backoff).await;
        *backoff = (*backoff * 2).min(MAX);
    }
}

/// Why the bridge cannot run this mapping.
#[derive(Debug, thiserror::Error)]
#[error("source `opcua` is not supported by this build yet; use source = \"modbus\"")]
pub struct UnsupportedSource;

/// The bridge process: one Zenoh session, the bridge of `m` until `shutdown` resolves.
///
/// # Errors
/// The session or a declaration failed, or the mapping's source is not supported.
pub async fn run(
    m: Mapping,
    zenoh: &meshlink::ZenohArgs,
    shutdown: impl Future<Output = ()>,
) -> Result<(), BridgeError> {
    if m.source != super::mapping::Source::Modbus {
        return Err(BridgeError::Unsupported(UnsupportedSource));
    }
    let session = meshlink::open_session(zenoh).await?;
    let result = run_modbus(&session, m, shutdown).await;
    if let Err(e) = session.close().await {
        tracing::warn!("closing the zenoh session: {e}");
    }
    result
}

/// Runs the bridge of `m` (a Modbus mapping) on `session` until `shutdown` resolves.
///
/// # Errors
/// Zenoh declarations failed (device failures are retried, never fatal).
pub async fn run_modbus(
    session: &Session,
    m: Mapping,
    shutdown: impl Future<Output = ()>,
) -> Result<(), BridgeError> {
    let id = m.robot.clone();
    let joints = TypedPublisher::<JointState>::declare(
        session,
        keys::telemetry(&id, Stream::Joints),
        Traffic::Telemetry,
    )
    .await?;
    let gripper = TypedPublisher::<GripperState>::declare(
        session,
        keys::telemetry(&id, Stream::Gripper),
        Traffic::Telemetry,
    )
    .await?;
    let status = TypedPublisher::<ControllerStatus>::declare(
        session,
        keys::telemetry(&id, Stream::Status),
        Traffic::Event,
    )
    .await?;
    let (tx, mut rx) = mpsc::channel::<Writes>(64);
    let _subscriber = command_subscriber(session, &m, tx).await?;
    let by_field: HashMap<WriteField, Point<WriteField>> =
        m.writes.iter().map(|p| (p.field, p.clone())).collect();
    let plan = modbus::read_plan(&m.reads);
    let addr: std::net::SocketAddr = m
        .address
        .parse()
        .map_err(|_| LinkError::Config(format!("modbus address `{}`", m.address)))?;
    let period = Duration::from_secs_f64(1.0 / m.poll_hz);
    let mut seqs = Seqs::default();
    let mut tick = 0u64;
    let mut backoff = FIRST;
    tokio::pin!(shutdown);
    loop {
        let mut ctx = tokio::select! {
            () = &mut shutdown => return Ok(()),
            ctx = connect(addr, &m, &mut backoff) => ctx,
        };
        let mut token = None;
        let mut interval = tokio::time::interval(period);
        interval.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Skip);
        let failure: ModbusError = loop {
            tokio::select! {
                () = &mut shutdown => return Ok(()),
                Some(writes) = rx.recv() => {
                    for (field, value) in writes {
                        let Some(p) = by_field.get(&field) else {
                            tracing::warn!(?field, "bridge: the mapping has no register for this command field");
                            continue;
                        };
                        if let Err(e) = modbus::write_point(&mut ctx, &m.address, p, value).await {
                            tracing::warn!("bridge: {e}");
                        }
                    }
                }
                _ = interval.tick() => {
                    let values = match modbus::read_all(&mut ctx, &m, &plan).await {
                        Ok(v) => v,
                        Err(e) => break e,
                    };
                    if token.is_none() {
                        let alive = keys::alive(&id);
                        token = Some(session.liveliness().declare_token(alive.clone()).await.map_err(|e| LinkError::zenoh(format!("declare liveliness token {alive}"), &e))?);
                        backoff = FIRST;
                        tracing::info!(device = %m.address, robot = %id, "bridge: device answering, robot online");
                    }
                    tick += 1;
                    let docs = sample::documents(&m, &values, tick, protocol::time::now_ns(), &mut seqs);
                    if let Some(d) = docs.joints { joints.put(&d).await?; }
                    if let Some(d) = docs.gripper { gripper.put(&d).await?; }
                    if let Some(d) = docs.status { status.put(&d).await?; }
                }
            }
        };
        drop(token);
        tracing::warn!(robot = %id, "bridge: {failure}; robot offline, reconnecting in {backoff:?}");
        tokio::time::sleep(backoff).await;
        backoff = (backoff * 2).min(MAX);
    }
}

#[cfg(test)]
mod tests {
    use super::super::mapping::parse;
    use super::super::modbus::RegisterBank;
    use super::*;

    #[tokio::test(flavor = "multi_thread")]
    async fn the_bridge_publishes_the_device_and_writes_commands_to_it() {
        let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
        let addr = listener.local_addr().unwrap();
        let bank = RegisterBank::new(256);
        bank.set(0, &[1500]); // rail 1500 mm
        let server = tokio::spawn(bank.clone().serve(listener, std::future::pending()));
        let m = parse(&format!(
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
register = 10
type = "bool"
"#
        ));
        // The same register read and written: refused as an overlap.
        assert!(m.unwrap_err().message.contains("register 10 is also used"));
        let m = parse(&format!(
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
register = 20
type = "bool"
"#
        ))
        .unwrap();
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
            run_modbus(&s2, m, async {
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
        while bank.get(20, 1).unwrap()[0] != 1 {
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
