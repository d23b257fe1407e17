//! The values of a robot's variables, from its mirrored state: which part of the state each
//! variable shows, in the specification's units, and the status of what the robot does not
//! measure.

use opcua::types::{DataValue, DateTime, NodeId, StatusCode, UAString, Variant};
use protocol::messages::telemetry::{ControllerMode, TrajectoryPhase};
use protocol::messages::twin::TwinState;

use super::tree::RobotNodes;

/// Where a variable's value comes from in the mirrored state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Source {
    /// Joint position, in degrees (rotary) or millimetres (linear).
    Position {
        joint: usize,
        linear: bool,
    },
    /// Joint velocity, in degrees or millimetres per second.
    Speed {
        joint: usize,
        linear: bool,
    },
    /// Joint effort, N·m or N.
    Effort {
        joint: usize,
    },
    /// A drive motor's current, A.
    MotorCurrent {
        motor: usize,
    },
    /// Not measured by the robot's telemetry.
    Unmeasured,
    /// Always 1: the controllers run every trajectory at its planned speed.
    SpeedOverride,
    GripperOpening,
    GripperCommanded,
    Gripping,
    GripperCurrent,
    /// Online and not e-stopped: the drives are powered and in control.
    InControl,
    Online,
    Mode,
    ControlRate,
    Faults,
    EStopReason,
    TaskName,
    TaskLoaded,
    EmergencyStop,
    ProtectiveStop,
    OperationalMode,
}

/// An e-stop reason that one of the twin's interlocks gave (`interlock.*` codes): a
/// protective stop in OPC 40010-1's terms, not an emergency stop.
fn by_interlock(reason: Option<&str>) -> bool {
    reason.is_some_and(|r| r.starts_with("interlock."))
}

/// Every variable of `nodes` with its value in `state`, stamped with the telemetry's
/// emission time.
#[must_use]
pub fn values(nodes: &RobotNodes, state: &TwinState) -> Vec<(NodeId, DataValue)> {
    let ticks = i64::try_from(state.last_stamp_ns / 100).unwrap_or(i64::MAX - EPOCH_TICKS);
    let stamp = DateTime::from(ticks + EPOCH_TICKS);
    let now = DateTime::now();
    nodes
        .variables
        .iter()
        .map(|(id, source)| {
            let value = match value(*source, state) {
                Ok(v) => DataValue {
                    value: Some(v),
                    status: Some(StatusCode::Good),
                    source_timestamp: Some(stamp),
                    server_timestamp: Some(now),
                    ..Default::default()
                },
                Err(status) => DataValue {
                    value: None,
                    status: Some(status),
                    source_timestamp: None,
                    server_timestamp: Some(now),
                    ..Default::default()
                },
            };
            (id.clone(), value)
        })
        .collect()
}

/// 100 ns ticks from 1601-01-01 (OPC UA's epoch) to 1970-01-01.
const EPOCH_TICKS: i64 = 116_444_736_000_000_000;

fn value(source: Source, s: &TwinState) -> Result<Variant, StatusCode> {
    let waiting = StatusCode::BadWaitingForInitialData;
    let status = s.status.as_ref();
    let gripper = s.gripper.as_ref();
    let joint = |v: &[f64], j: usize| v.get(j).copied().ok_or(waiting);
    let scaled = |x: f64, linear: bool| {
        if linear {
            x * 1000.0
        } else {
            x.to_degrees()
        }
    };
    let estop = status.map(|st| (st.estop, by_interlock(st.estop_reason.as_deref())));
    Ok(match source {
        Source::Position { joint: j, linear } => {
            Variant::Double(scaled(joint(&s.joints.position, j)?, linear))
        }
        Source::Speed { joint: j, linear } => {
            Variant::Double(scaled(joint(&s.joints.velocity, j)?, linear))
        }
        Source::Effort { joint: j } => Variant::Double(joint(&s.joints.effort, j)?),
        Source::MotorCurrent { motor } => Variant::Double(
            s.motors
                .as_ref()
                .and_then(|m| m.get(motor))
                .ok_or(waiting)?
                .current_a,
        ),
        Source::Unmeasured => return Err(StatusCode::BadNoDataAvailable),
        Source::SpeedOverride => Variant::Double(1.0),
        Source::GripperOpening => Variant::Double(gripper.ok_or(waiting)?.opening_pct),
        Source::GripperCommanded => Variant::Double(
            gripper
                .and_then(|g| g.commanded_pct)
                .ok_or(StatusCode::BadNoDataAvailable)?,
        ),
        Source::Gripping => Variant::Boolean(gripper.ok_or(waiting)?.gripping),
        Source::GripperCurrent => Variant::Double(gripper.ok_or(waiting)?.current_ma / 1000.0),
        Source::InControl => Variant::Boolean(s.online && status.is_some_and(|st| !st.estop)),
        Source::Online => Variant::Boolean(s.online),
        Source::Mode => UAString::from(status.ok_or(waiting)?.mode.to_string()).into(),
        Source::ControlRate => Variant::Double(status.ok_or(waiting)?.control_rate_hz),
        Source::Faults => status
            .ok_or(waiting)?
            .faults
            .iter()
            .map(|f| UAString::from(f.as_str()))
            .collect::<Vec<_>>()
            .into(),
        Source::EStopReason => UAString::from(
            status
                .ok_or(waiting)?
                .estop_reason
                .clone()
                .filter(|_| status.is_some_and(|st| st.estop))
                .unwrap_or_default(),
        )
        .into(),
        Source::TaskName => UAString::from(
            status
                .ok_or(waiting)?
                .trajectory
                .as_ref()
                .map(|t| t.id.clone())
                .unwrap_or_default(),
        )
        .into(),
        Source::TaskLoaded => Variant::Boolean(
            status
                .ok_or(waiting)?
                .trajectory
                .as_ref()
                .is_some_and(|t| t.phase == TrajectoryPhase::Executing),
        ),
        Source::EmergencyStop => {
            let (on, interlock) = estop.ok_or(waiting)?;
            Variant::Boolean(on && !interlock)
        }
        Source::ProtectiveStop => {
            let (on, interlock) = estop.ok_or(waiting)?;
            Variant::Boolean(on && interlock)
        }
        Source::OperationalMode => Variant::Int32(match status.ok_or(waiting)?.mode {
            ControllerMode::Auto => 4,
            ControllerMode::Manual => 1,
        }),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_interlock_stop_is_a_protective_stop_and_any_other_an_emergency_stop() {
        assert!(by_interlock(Some(
            "interlock.gripper.overcurrent: 61 mA (from twin-core/twin-core/safety)"
        )));
        assert!(by_interlock(Some("interlock.proximity: 2 mm (from x)")));
        assert!(!by_interlock(Some("operator (from twinctl)")));
        assert!(!by_interlock(None));
    }
}
