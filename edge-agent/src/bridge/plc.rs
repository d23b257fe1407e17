//! The emulated controller's PLC (`edge-agent --plc-listen ADDR --plc-mapping FILE`), as a
//! Modbus TCP device (holding registers) or an OPC UA server (variables), by the mapping's
//! `source`: every tick the controller's state goes into the read points, and what a client
//! writes into the command points becomes the controller's commands. The mapping is the same
//! file with which `edge-agent --source modbus|opcua --mapping` bridges the device
//! (`deploy/mappings/wiring7-plc.toml`, `deploy/mappings/wiring7-opcua.toml`).

use std::collections::HashMap;

use protocol::messages::command::{
    CommandHeader, EStop, GripperCommand, JointTrajectory, ModeCommand, TrajectoryPoint,
};
use protocol::messages::telemetry::ControllerMode;
use protocol::Command;

use super::mapping::{Location, Mapping, Point, ReadField, Source, WriteField};
use super::modbus::RegisterBank;
use super::opcua_server::NodeStore;
use super::values;
use crate::controller::Incoming;

/// The controller state a tick exposes.
#[derive(Debug, Clone, PartialEq)]
pub struct PlcState<'a> {
    /// Joint positions (the kind's joint order).
    pub position: &'a [f64],
    /// Joint velocities.
    pub velocity: &'a [f64],
    /// Gripper opening, % (when the robot has one).
    pub opening_pct: Option<f64>,
    /// Gripper current, mA.
    pub current_ma: Option<f64>,
    /// E-stop engaged.
    pub estop: bool,
    /// Manual mode.
    pub manual: bool,
    /// A trajectory is being executed.
    pub moving: bool,
}

/// Where the PLC keeps its points.
#[derive(Debug, Clone)]
pub enum Store {
    /// Modbus holding registers.
    Registers(RegisterBank),
    /// OPC UA variables.
    Nodes(NodeStore),
}

impl Store {
    fn get<F>(&self, p: &Point<F>) -> Option<f64> {
        match self {
            Self::Registers(bank) => {
                let Location::Register(table, r) = p.location else {
                    return None;
                };
                values::decode(p, &bank.get(table, r, p.value_type.registers())?).ok()
            }
            Self::Nodes(nodes) => nodes.get(p),
        }
    }

    fn set_all<F>(&self, values: &[(&Point<F>, f64)]) {
        match self {
            Self::Registers(bank) => {
                for (p, v) in values {
                    if let (Location::Register(table, r), Ok(words)) =
                        (&p.location, values::encode(p, *v))
                    {
                        bank.set(*table, *r, &words);
                    }
                }
            }
            Self::Nodes(nodes) => nodes.set_all(values),
        }
    }
}

/// Duration of a move the PLC starts from its goal registers, per unit of the largest joint
/// displacement (rad or m), s: a slow, safe jog.
const SECONDS_PER_UNIT: f64 = 2.0;

/// The PLC: its points and their mapping.
#[derive(Debug)]
pub struct Plc {
    store: Store,
    map: Mapping,
    last: HashMap<WriteField, f64>,
    moves: u64,
}

impl Plc {
    /// A PLC over `store` with the points of `map`.
    #[must_use]
    pub fn new(store: Store, map: Mapping) -> Self {
        let last = map
            .writes
            .iter()
            .filter_map(|p| Some((p.field, store.get(p)?)))
            .collect();
        Self {
            store,
            map,
            last,
            moves: 0,
        }
    }

    /// Writes the controller's state into the points of the mapping's reads.
    pub fn publish(&self, s: &PlcState<'_>) {
        let mut out = Vec::with_capacity(self.map.reads.len());
        for p in &self.map.reads {
            let v = match p.field {
                ReadField::JointPosition(i) => s.position.get(i).copied(),
                ReadField::JointVelocity(i) => s.velocity.get(i).copied(),
                ReadField::GripperOpening => s.opening_pct,
                ReadField::GripperCurrent => s.current_ma,
                ReadField::Estop => Some(f64::from(u8::from(s.estop))),
                ReadField::Manual => Some(f64::from(u8::from(s.manual))),
                ReadField::Moving => Some(f64::from(u8::from(s.moving))),
            };
            if let Some(v) = v {
                out.push((p, v));
            }
        }
        self.store.set_all(&out);
    }

    /// The commands written into the command registers since the last call: a changed e-stop,
    /// mode or gripper register, and a move register going non-zero (a timed move from
    /// `position` to the goal registers; the PLC clears the register when it takes the move).
    pub fn commands(&mut self, position: &[f64], names: &[String]) -> Vec<Incoming> {
        let mut out = Vec::new();
        let now: HashMap<WriteField, f64> = self
            .map
            .writes
            .iter()
            .filter_map(|p| Some((p.field, self.store.get(p)?)))
            .collect();
        let changed = |f: WriteField| {
            now.get(&f)
                .copied()
                .filter(|v| self.last.get(&f).is_none_or(|old| (old - v).abs() > 1e-9))
        };
        let header = || CommandHeader::now("plc");
        if let Some(v) = changed(WriteField::Estop) {
            out.push(Ok(Command::Estop(EStop {
                header: header(),
                engage: v != 0.0,
                reason: "PLC e-stop register".into(),
            })));
        }
        if let Some(v) = changed(WriteField::Manual) {
            out.push(Ok(Command::Mode(ModeCommand {
                header: header(),
                mode: if v == 0.0 {
                    ControllerMode::Auto
                } else {
                    ControllerMode::Manual
                },
            })));
        }
        if let Some(v) = changed(WriteField::GripperOpening) {
            out.push(Ok(Command::Gripper(GripperCommand {
                header: header(),
                opening_pct: v,
                cable_diameter_mm: None,
            })));
        }
        if now.get(&WriteField::Move).is_some_and(|v| *v != 0.0) {
            let goal: Vec<f64> = (0..names.len())
                .map(|i| {
                    now.get(&WriteField::Goal(i))
                        .copied()
                        .unwrap_or_else(|| position.get(i).copied().unwrap_or(0.0))
                })
                .collect();
            let largest = goal
                .iter()
                .zip(position)
                .map(|(g, q)| (g - q).abs())
                .fold(0.0, f64::max);
            self.moves += 1;
            out.push(Ok(Command::Trajectory(JointTrajectory {
                header: header(),
                id: format!("plc-move-{}", self.moves),
                joint_names: names.to_vec(),
                points: vec![TrajectoryPoint {
                    time_from_start_s: (largest * SECONDS_PER_UNIT).max(0.5),
                    positions: goal,
                    velocities: vec![0.0; names.len()],
                }],
            })));
            if let Some(p) = self.map.writes.iter().find(|p| p.field == WriteField::Move) {
                self.store.set_all(&[(p, 0.0)]);
            }
        }
        self.last = now;
        self.last.insert(WriteField::Move, 0.0);
        out
    }
}

/// A PLC's server: stops serving when dropped.
#[derive(Debug)]
pub enum PlcServer {
    /// The Modbus TCP server task.
    Modbus(tokio::task::JoinHandle<()>),
    /// The OPC UA server.
    Opcua(super::opcua_server::OpcuaPlc),
}

impl Drop for PlcServer {
    fn drop(&mut self) {
        if let Self::Modbus(task) = self {
            task.abort();
        }
    }
}

/// Why a PLC could not be served.
#[derive(Debug, thiserror::Error)]
pub enum PlcError {
    /// The address could not be bound.
    #[error("cannot listen: {0}")]
    Listen(#[from] std::io::Error),
    /// The OPC UA server did not start.
    #[error(transparent)]
    Opcua(#[from] super::opcua_server::ServerError),
}

/// Serves a PLC with the points of `map` on `addr`: Modbus TCP holding registers or an OPC UA
/// address space, by the mapping's `source`.
///
/// # Errors
/// The address cannot be bound, or the OPC UA server cannot be built from the mapping.
pub async fn serve(
    addr: std::net::SocketAddr,
    map: &Mapping,
) -> Result<(Plc, PlcServer), PlcError> {
    let listener = tokio::net::TcpListener::bind(addr).await?;
    // The bound address (port 0 in `addr`: the port the listener got), logged for whoever
    // started the agent.
    let addr = listener.local_addr()?;
    match map.source {
        Source::Modbus => {
            let bank = RegisterBank::new(u16::MAX);
            let plc = Plc::new(Store::Registers(bank.clone()), map.clone());
            tracing::info!("PLC serving Modbus TCP on {addr}");
            let task = tokio::spawn(async move {
                if let Err(e) = bank.serve(listener, std::future::pending()).await {
                    tracing::warn!("PLC Modbus server: {e}");
                }
            });
            Ok((plc, PlcServer::Modbus(task)))
        }
        Source::Opcua => {
            let server = super::opcua_server::serve(listener, map)?;
            let plc = Plc::new(Store::Nodes(server.store.clone()), map.clone());
            tracing::info!(%addr, "PLC serving OPC UA on opc.tcp://{addr}/");
            Ok((plc, PlcServer::Opcua(server)))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::mapping::{parse, Mapping, ReadField, WriteField};
    use super::super::{modbus, opcua};
    use super::*;

    const MODBUS: &str = include_str!("../../../deploy/mappings/wiring7-plc.toml");
    const OPCUA: &str = include_str!("../../../deploy/mappings/wiring7-opcua.toml");

    fn with_address(text: &str, address: &str) -> Mapping {
        let mut m = parse(text).unwrap();
        m.address = address.to_owned();
        m
    }

    fn state() -> (Vec<f64>, Vec<f64>) {
        let position = vec![1.25, 0.1, -0.2, 0.3, -0.4, 0.5, -0.6];
        (position, vec![0.0; 7])
    }

    /// What the PLC publishes reads back through the bridge's client, and what the client
    /// writes becomes controller commands: e-stop, then a move to the goals.
    fn round_trip(read: &HashMap<ReadField, f64>, plc: &mut Plc, position: &[f64]) {
        assert!(
            (read[&ReadField::JointPosition(0)] - 1.25).abs() < 1e-4,
            "{read:?}"
        );
        assert!(
            (read[&ReadField::JointPosition(6)] + 0.6).abs() < 1e-4,
            "{read:?}"
        );
        assert!(
            (read[&ReadField::GripperCurrent] - 123.4).abs() < 0.06,
            "{read:?}"
        );
        assert!(read[&ReadField::Moving] > 0.5, "{read:?}");
        assert!(read[&ReadField::Estop] < 0.5, "{read:?}");
        let names = protocol::RobotKind::Wiring7.description().joint_names();
        let cmds = plc.commands(position, &names);
        assert!(
            cmds.iter()
                .any(|c| matches!(c, Ok(Command::Estop(e)) if e.engage)),
            "{cmds:?}"
        );
        let goal = cmds
            .iter()
            .find_map(|c| match c {
                Ok(Command::Trajectory(t)) => Some(t.points[0].positions.clone()),
                _ => None,
            })
            .expect("a move");
        assert!(
            (goal[0] - 2.0).abs() < 1e-4 && (goal[3] - 0.7).abs() < 1e-4,
            "{goal:?}"
        );
        // The move register was cleared: no second move.
        assert!(plc
            .commands(position, &names)
            .iter()
            .all(|c| !matches!(c, Ok(Command::Trajectory(_)))));
    }

    fn publish(plc: &Plc, position: &[f64], velocity: &[f64]) {
        plc.publish(&PlcState {
            position,
            velocity,
            opening_pct: Some(40.0),
            current_ma: Some(123.4),
            estop: false,
            manual: false,
            moving: true,
        });
    }

    fn command_writes(m: &Mapping) -> Vec<(Point<WriteField>, f64)> {
        let by = |f: WriteField| m.writes.iter().find(|p| p.field == f).unwrap().clone();
        vec![
            (by(WriteField::Estop), 1.0),
            (by(WriteField::Goal(0)), 2.0),
            (by(WriteField::Goal(3)), 0.7),
            (by(WriteField::Move), 1.0),
        ]
    }

    #[tokio::test(flavor = "multi_thread")]
    async fn the_modbus_plc_serves_the_shipped_register_map() {
        let probe = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
        let addr = probe.local_addr().unwrap();
        drop(probe);
        let m = with_address(MODBUS, &addr.to_string());
        let (mut plc, _server) = serve(addr, &m).await.unwrap();
        let (position, velocity) = state();
        publish(&plc, &position, &velocity);
        let mut ctx = tokio_modbus::client::tcp::connect(addr).await.unwrap();
        let read = modbus::read_all(&mut ctx, &m, &modbus::read_plan(&m.reads))
            .await
            .unwrap();
        for (p, v) in command_writes(&m) {
            modbus::write_point(&mut ctx, &m.address, &p, v)
                .await
                .unwrap();
        }
        round_trip(&read, &mut plc, &position);
    }

    #[tokio::test(flavor = "multi_thread")]
    async fn the_opcua_plc_serves_the_shipped_address_space() {
        let probe = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
        let addr = probe.local_addr().unwrap();
        drop(probe);
        let m = with_address(OPCUA, &format!("opc.tcp://{addr}/"));
        let (mut plc, _server) = serve(addr, &m).await.unwrap();
        let (position, velocity) = state();
        publish(&plc, &position, &velocity);
        let (session, event_loop) = opcua::connect(&m).await.unwrap();
        let read = opcua::read_all(&session, &m).await.unwrap();
        for (p, v) in command_writes(&m) {
            opcua::write_point(&session, &m.address, &p, v)
                .await
                .unwrap();
        }
        round_trip(&read, &mut plc, &position);
        event_loop.abort();
    }

    #[tokio::test(flavor = "multi_thread")]
    async fn an_opcua_plc_refuses_registers_and_foreign_namespaces() {
        let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
        let m = parse(&OPCUA.replace("ns=2;s=Robot.Rail", "ns=5;s=Robot.Rail")).unwrap();
        let e = super::super::opcua_server::serve(listener, &m).unwrap_err();
        assert!(e.to_string().contains("namespace 5"), "{e}");
    }
}
