//! What the mirror takes: which robots (announced, named, within the bound), from which
//! source, and which readings (plausible for the robot's model, stamped within the clock-skew
//! window, `seq` within its window).
//!
//! A robot enters the mirror only when it is announced (its liveliness token
//! `fleet/<robot>/alive` is present), named by the configuration when that names robots, and
//! while the mirror holds fewer than `max_robots`. Once mirrored, its telemetry is taken while
//! it is offline too (a partition's recovered samples), until it has been gone `evict_after`:
//! then the mirror and every view forget it.
//!
//! Each mirrored robot is bound to the source of its first accepted sample (the Zenoh
//! timestamp's id, i.e. the publishing session: the robot's own agent). Samples from another
//! source are refused (`foreign_source`); the binding moves only when the bound source has
//! been silent for [`REBIND_QUIET_NS`] and the robot announced itself again since (an agent
//! restarted with a new session). The interlocks thus act only on the robot's own readings.

use std::collections::BTreeSet;
use std::time::Duration;

use protocol::messages::telemetry::{DriveState, GripperState, JointState};
use protocol::robots::JointType;
use protocol::{RobotDescription, Telemetry};

/// The publishing session of a sample: the id of its Zenoh timestamp (the publisher's
/// hybrid logical clock is built on its session id), little-endian; `None` when the sample
/// carried no timestamp.
pub type Source = Option<u128>;

/// A bound source silent this long, with a new announcement of its robot since, gives the
/// binding to the next source (an agent restarted with a new Zenoh session).
pub const REBIND_QUIET_NS: u64 = 1_000_000_000;

/// A forward `seq` jump of up to this many documents, plus [`SEQ_MAX_RATE_HZ`] per second
/// since the stream's previous sample, is loss; beyond it the sequence restarted.
pub const SEQ_WINDOW: u64 = 1024;

/// The fastest stream rate the `seq` window allows for, documents per second.
pub const SEQ_MAX_RATE_HZ: u64 = 2000;

/// The mirror's admission rules.
#[derive(Debug, Clone, PartialEq)]
pub struct Admission {
    /// Telemetry of a robot without a liveliness token does not create it (`unannounced`).
    pub require_announcement: bool,
    /// Only these robot ids are mirrored (`--robot-id`); `None`: any announced robot.
    pub robots: Option<BTreeSet<String>>,
    /// The most robots mirrored at once (`--max-robots`; further ones: `robot_limit`).
    pub max_robots: usize,
    /// Robots gone (no token) this long are evicted (`--evict-after-s`); `None`: never.
    pub evict_after: Option<Duration>,
    /// Stamps further ahead of the twin's clock are refused (`future_stamp`); older live
    /// stamps are mirrored but kept out of the latency figures (`--max-clock-skew-ms`).
    pub clock_skew: Duration,
    /// Margin beyond a revolute joint's limits that is still a plausible reading, rad.
    pub margin_rad: f64,
    /// Margin beyond a prismatic joint's limits, m.
    pub margin_m: f64,
    /// A reported velocity above this multiple of the joint's limit (plus the margin per
    /// second) is impossible.
    pub velocity_factor: f64,
    /// Consecutive impossible readings of a robot that raise its sensor-fault alarm.
    pub sensor_fault_after: u64,
}

impl Default for Admission {
    fn default() -> Self {
        Self {
            require_announcement: true,
            robots: None,
            max_robots: 10_000,
            evict_after: Some(Duration::from_secs(600)),
            clock_skew: Duration::from_secs(10),
            margin_rad: 0.1,
            margin_m: 0.05,
            velocity_factor: 2.0,
            sensor_fault_after: 10,
        }
    }
}

impl Admission {
    /// Any robot, any source, no bound (unit tests that feed the mirror directly).
    #[must_use]
    pub fn open() -> Self {
        Self {
            require_announcement: false,
            ..Self::default()
        }
    }

    /// Checks the settings.
    pub fn validate(&self) -> Result<(), String> {
        if self.max_robots == 0 {
            return Err("--max-robots must be at least 1".into());
        }
        let distance = |m: f64| m.is_finite() && m >= 0.0;
        if !(distance(self.margin_rad) && distance(self.margin_m)) {
            return Err("the plausibility margins must be finite and >= 0".into());
        }
        if !(self.velocity_factor.is_finite() && self.velocity_factor >= 1.0) {
            return Err(format!(
                "the velocity factor {} must be at least 1",
                self.velocity_factor
            ));
        }
        if self.sensor_fault_after == 0 {
            return Err("--sensor-fault-after must be at least 1".into());
        }
        if let Some(ids) = &self.robots {
            for id in ids {
                protocol::keys::validate_robot_id(id).map_err(|e| format!("--robot-id: {e}"))?;
            }
        }
        Ok(())
    }

    /// Why `doc` is impossible for a robot of `description`, or `None` when it is plausible.
    #[must_use]
    pub fn implausible(&self, description: &RobotDescription, doc: &Telemetry) -> Option<String> {
        match doc {
            Telemetry::Joints(j) => self.joints(description, j),
            Telemetry::Gripper(g) => gripper(description, g),
            Telemetry::Drive(d) => self.drive(description, d),
            Telemetry::Status(_) | Telemetry::Events(_) => None,
        }
    }

    fn joints(&self, d: &RobotDescription, j: &JointState) -> Option<String> {
        if j.position.len() != d.joints.len()
            || j.velocity.len() != d.joints.len()
            || (!j.effort.is_empty() && j.effort.len() != d.joints.len())
        {
            return Some(format!(
                "{} positions, {} velocities and {} efforts for {} joints",
                j.position.len(),
                j.velocity.len(),
                j.effort.len(),
                d.joints.len()
            ));
        }
        for (i, spec) in d.joints.iter().enumerate() {
            let (p, v) = (j.position[i], j.velocity[i]);
            if !p.is_finite() || !v.is_finite() {
                return Some(format!("joint `{}` reads a non-finite value", spec.name));
            }
            let margin = match spec.joint_type {
                JointType::Prismatic => self.margin_m,
                _ => self.margin_rad,
            };
            if p < spec.lower - margin || p > spec.upper + margin {
                return Some(format!(
                    "joint `{}` at {p} is outside its limits [{}, {}] by more than {margin}",
                    spec.name, spec.lower, spec.upper
                ));
            }
            let vmax = self.velocity_factor * spec.max_velocity + margin;
            if v.abs() > vmax {
                return Some(format!(
                    "joint `{}` moving at {v} is faster than {vmax} ({} x its limit {})",
                    spec.name, self.velocity_factor, spec.max_velocity
                ));
            }
        }
        None
    }

    fn drive(&self, d: &RobotDescription, s: &DriveState) -> Option<String> {
        let base = d.mobile_base.as_ref()?;
        // Speed or yaw rate beyond the factor times the base's top one (plus 0.5 per second).
        let beyond = |rate: &str, value: f64, top: f64, unit: &str| {
            let max = self.velocity_factor * top + 0.5;
            (!value.is_finite() || value.abs() > max).then(|| {
                format!(
                    "base {rate} {value} {unit} is beyond {max} {unit} ({} x its top {rate} {top} {unit})",
                    self.velocity_factor
                )
            })
        };
        let too_fast = beyond("speed", s.twist.linear, base.max_speed_m_s, "m/s").or_else(|| {
            beyond(
                "yaw rate",
                s.twist.angular,
                base.max_yaw_rate_rad_s,
                "rad/s",
            )
        });
        if too_fast.is_some() {
            return too_fast;
        }
        // No motors at all: a base that does not measure them (a bridged ROS 2 robot).
        if !s.motors.is_empty() && s.motors.len() != base.motor_count as usize {
            return Some(format!(
                "{} motors reported, the base has {}",
                s.motors.len(),
                base.motor_count
            ));
        }
        None
    }
}

/// A gripper's opening may read a few percent outside 0-100 % (calibration), its current up to
/// this multiple of the stall current (a measured spike).
const GRIPPER_OPENING_MARGIN_PCT: f64 = 5.0;
const GRIPPER_CURRENT_FACTOR: f64 = 1.5;

fn gripper(d: &RobotDescription, g: &GripperState) -> Option<String> {
    let Some(spec) = &d.gripper else {
        return Some("the robot's model has no gripper".into());
    };
    let (lo, hi) = (
        -GRIPPER_OPENING_MARGIN_PCT,
        100.0 + GRIPPER_OPENING_MARGIN_PCT,
    );
    if !(lo..=hi).contains(&g.opening_pct) {
        return Some(format!(
            "gripper opening {} % is outside [{lo}, {hi}] %",
            g.opening_pct
        ));
    }
    let imax = GRIPPER_CURRENT_FACTOR * spec.max_current_ma;
    if !(-imax..=imax).contains(&g.current_ma) {
        return Some(format!(
            "gripper current {} mA is beyond {imax} mA ({GRIPPER_CURRENT_FACTOR} x its stall current {} mA)",
            g.current_ma, spec.max_current_ma
        ));
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use protocol::RobotKind;

    #[test]
    fn readings_inside_the_limits_are_plausible_and_outside_them_are_not() {
        let a = Admission::default();
        let d = RobotKind::Jetcobot.description();
        let (_, bytes) = crate::testing::joints("j", 0, 0.1);
        let Ok(Telemetry::Joints(mut j)) =
            Telemetry::decode(protocol::messages::telemetry::Stream::Joints, &bytes)
        else {
            unreachable!("a joints document")
        };
        assert_eq!(a.implausible(d, &Telemetry::Joints(j.clone())), None);
        j.position[0] = 100.0;
        let why = a.implausible(d, &Telemetry::Joints(j.clone()));
        assert!(
            why.as_deref()
                .is_some_and(|w| w.contains("outside its limits")),
            "{why:?}"
        );
        j.position[0] = 1e308;
        assert!(a.implausible(d, &Telemetry::Joints(j.clone())).is_some());
        j.position[0] = d.joints[0].upper + 0.05;
        assert_eq!(
            a.implausible(d, &Telemetry::Joints(j.clone())),
            None,
            "within the margin"
        );
        j.velocity[1] = 3.0 * d.joints[1].max_velocity + 1.0;
        let why = a.implausible(d, &Telemetry::Joints(j));
        assert!(
            why.as_deref().is_some_and(|w| w.contains("faster")),
            "{why:?}"
        );
    }
}
