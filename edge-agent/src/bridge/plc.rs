//! The emulated controller's PLC as a Modbus TCP device (`edge-agent --plc-listen`): every
//! tick the controller's state goes into holding registers, and what a client writes into the
//! command registers becomes the controller's commands, both by a mapping file: the same file
//! with which `edge-agent --mapping` bridges the device (`deploy/mappings/wiring7-plc.toml`).

use std::collections::HashMap;

use protocol::messages::command::{
    CommandHeader, EStop, GripperCommand, JointTrajectory, ModeCommand, TrajectoryPoint,
};
use protocol::messages::telemetry::ControllerMode;

use super::mapping::{Location, Mapping, Point, ReadField, WriteField};
use super::modbus::RegisterBank;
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
}

/// Duration of a move the PLC starts from its goal registers, per unit of the largest joint
/// displacement (rad or m), s: a slow, safe jog.
const SECONDS_PER_UNIT: f64 = 2.0;

/// The PLC: its register bank and the mapping of its registers.
#[derive(Debug)]
pub struct Plc {
    bank: RegisterBank,
    map: Mapping,
    last: HashMap<WriteField, f64>,
    moves: u64,
}

fn read<F>(bank: &RegisterBank, p: &Point<F>) -> Option<f64> {
    let Location::Register(r) = p.location else {
        return None;
    };
    values::decode(p, &bank.get(r, p.value_type.registers())?).ok()
}

impl Plc {
    /// A PLC over `bank` with the registers of `map`.
    #[must_use]
    pub fn new(bank: RegisterBank, map: Mapping) -> Self {
        let last = map
            .writes
            .iter()
            .filter_map(|p| Some((p.field, read(&bank, p)?)))
            .collect();
        Self {
            bank,
            map,
            last,
            moves: 0,
        }
    }

    /// Writes the controller's state into the registers of the mapping's reads.
    pub fn publish(&self, s: &PlcState<'_>) {
        for p in &self.map.reads {
            let v = match p.field {
                ReadField::JointPosition(i) => s.position.get(i).copied(),
                ReadField::JointVelocity(i) => s.velocity.get(i).copied(),
                ReadField::GripperOpening => s.opening_pct,
                ReadField::GripperCurrent => s.current_ma,
                ReadField::Estop => Some(f64::from(u8::from(s.estop))),
                ReadField::Manual => Some(f64::from(u8::from(s.manual))),
            };
            if let (Some(v), Location::Register(r)) = (v, &p.location) {
                if let Ok(words) = values::encode(p, v) {
                    self.bank.set(*r, &words);
                }
            }
        }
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
            .filter_map(|p| Some((p.field, read(&self.bank, p)?)))
            .collect();
        let changed = |f: WriteField| {
            now.get(&f)
                .copied()
                .filter(|v| self.last.get(&f).is_none_or(|old| (old - v).abs() > 1e-9))
        };
        let header = || CommandHeader::now("plc");
        if let Some(v) = changed(WriteField::Estop) {
            out.push(Incoming::EStop(EStop {
                header: header(),
                engage: v != 0.0,
                reason: "PLC e-stop register".into(),
            }));
        }
        if let Some(v) = changed(WriteField::Manual) {
            out.push(Incoming::Mode(ModeCommand {
                header: header(),
                mode: if v == 0.0 {
                    ControllerMode::Auto
                } else {
                    ControllerMode::Manual
                },
            }));
        }
        if let Some(v) = changed(WriteField::GripperOpening) {
            out.push(Incoming::Gripper(GripperCommand {
                header: header(),
                opening_pct: v,
                cable_diameter_mm: None,
            }));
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
            out.push(Incoming::Trajectory(JointTrajectory {
                header: header(),
                id: format!("plc-move-{}", self.moves),
                joint_names: names.to_vec(),
                points: vec![TrajectoryPoint {
                    time_from_start_s: (largest * SECONDS_PER_UNIT).max(0.5),
                    positions: goal,
                    velocities: vec![0.0; names.len()],
                }],
            }));
            if let Some(p) = self.map.writes.iter().find(|p| p.field == WriteField::Move) {
                if let (Location::Register(r), Ok(w)) = (&p.location, values::encode(p, 0.0)) {
                    self.bank.set(*r, &w);
                }
            }
        }
        self.last = now;
        self.last.insert(WriteField::Move, 0.0);
        out
    }
}
