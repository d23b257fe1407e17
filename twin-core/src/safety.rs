//! The twin's safety interlocks (seed 000): the virtual side watches every arm and stops the
//! physical one.
//!
//! * Gripper current above its limit (the robot's damage level, 55 mA for the wiring robot,
//!   unless configured): e-stop, reason `gripper.overcurrent`.
//! * A moving link closer to a scene object than the collision radius: e-stop, reason
//!   `proximity`.
//!
//! The telemetry callback only marks a robot as changed; a task reads the mirror for the
//! changed robots (each robot once per round, however many samples arrived: the work is
//! bounded by the fleet, not by the message rate) and sends the e-stop on the safety traffic
//! class (`RealTime`, express: ahead of all telemetry). Each trip is published as an alarm
//! event on `twin/<robot>/alarms`. A robot whose e-stop is engaged is not tripped again; once
//! it is released, the interlock re-arms.

use std::collections::{HashMap, HashSet};
use std::sync::Arc;
use std::time::Duration;

use meshlink::publish::send_command;
use parking_lot::Mutex;
use protocol::messages::command::{CommandHeader, EStop};
use protocol::messages::telemetry::Severity;
use protocol::messages::twin::TwinState;
use protocol::{Command, EventCode};
use tokio::sync::Notify;
use zenoh::Session;

use crate::mirror::Mirror;
use crate::services::plan::worlds;

/// How long a tripped robot is left alone for its e-stop to show in the mirror.
const TRIP_HOLD: Duration = Duration::from_millis(500);

/// Interlock settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SafetyConfig {
    /// Interlocks on.
    pub enabled: bool,
    /// Gripper current limit, mA; `None`: each robot's damage level from its description.
    pub current_limit_ma: Option<f64>,
    /// A moving link closer than this to a scene object trips the e-stop, m.
    pub collision_radius_m: f64,
}

impl Default for SafetyConfig {
    fn default() -> Self {
        Self {
            enabled: true,
            current_limit_ma: None,
            collision_radius_m: 0.005,
        }
    }
}

/// Why an interlock tripped.
#[derive(Debug, Clone, PartialEq)]
pub struct Trip {
    /// `interlock.gripper.overcurrent` or `interlock.proximity`.
    pub code: EventCode,
    /// Human-readable text.
    pub message: String,
}

/// The interlock decision for one mirrored state (pure).
#[must_use]
pub fn assess(state: &TwinState, config: &SafetyConfig) -> Option<Trip> {
    if state.status.as_ref().is_some_and(|s| s.estop) {
        return None;
    }
    let d = state.kind.description();
    if let (Some(g), Some(spec)) = (&state.gripper, &d.gripper) {
        let limit = config.current_limit_ma.unwrap_or(spec.damage_current_ma);
        if g.current_ma > limit {
            return Some(Trip {
                code: EventCode::InterlockGripperOvercurrent,
                message: format!(
                    "gripper current {:.1} mA above the limit {limit:.1} mA: e-stop to protect the cable",
                    g.current_ma
                ),
            });
        }
    }
    if d.is_mobile() || state.joints.position.len() != d.joints.len() {
        return None;
    }
    let world = &worlds(state.kind).ok()?.exact;
    let c = world.clearance_within(&state.joints.position, config.collision_radius_m)?;
    Some(Trip {
        code: EventCode::InterlockProximity,
        message: format!(
            "link `{}` is {:.1} mm from `{}`, inside the collision radius {:.1} mm: e-stop",
            c.link,
            c.distance_m * 1e3,
            c.object,
            config.collision_radius_m * 1e3
        ),
    })
}

/// The robots changed since a monitor's last round (the interlocks', the OPC UA server's).
#[derive(Debug, Default)]
pub struct Changed {
    robots: Mutex<HashSet<String>>,
    wake: Notify,
}

impl Changed {
    /// Marks `robot` as changed (called from the telemetry callback; allocates only for a
    /// robot not yet marked in this round).
    pub fn mark(&self, robot: &str) {
        let mut set = self.robots.lock();
        if !set.contains(robot) {
            set.insert(robot.to_owned());
        }
        drop(set);
        self.wake.notify_one();
    }

    /// The robots marked since the last call (a round takes the marks).
    pub fn take(&self) -> HashSet<String> {
        std::mem::take(&mut *self.robots.lock())
    }

    /// Waits for a mark (returns at once when one came since the last wait).
    pub async fn wait(&self) {
        self.wake.notified().await;
    }
}

/// The interlocks as a consumer of the twin's intake: a live joints or gripper sample marks
/// its robot for the next round (coalescing: it never drops).
#[derive(Debug)]
pub struct InterlockFeed(pub Arc<Changed>);

impl crate::intake::Consumer for InterlockFeed {
    fn name(&self) -> &'static str {
        "interlocks"
    }

    fn wants(&self, s: &crate::intake::Probe<'_>) -> bool {
        !s.late
            && matches!(
                s.stream(),
                protocol::messages::telemetry::Stream::Joints
                    | protocol::messages::telemetry::Stream::Gripper
            )
    }

    fn offer_probe(&self, s: &crate::intake::Probe<'_>) -> Option<bool> {
        self.0.mark(s.robot);
        Some(true)
    }

    fn offer(&self, s: &Arc<crate::intake::Arrived>) -> bool {
        self.0.mark(&s.robot);
        true
    }
}

/// Runs the interlocks until the task is aborted.
pub async fn monitor(
    session: Session,
    mirror: Arc<Mirror>,
    changed: Arc<Changed>,
    config: SafetyConfig,
    issuer: String,
) {
    let mut alarms = crate::alarms::Alarms::new(session.clone());
    // Until a tripped robot reports its e-stop, its mirrored state still shows the cause: it
    // is not assessed again for a while.
    let mut tripped: HashMap<String, tokio::time::Instant> = HashMap::new();
    loop {
        changed.wait().await;
        tripped.retain(|_, at| at.elapsed() < TRIP_HOLD);
        for robot in changed.take() {
            if tripped.contains_key(&robot)
                || mirror
                    .kind(&robot)
                    .is_none_or(|k| k.description().is_mobile())
            {
                continue;
            }
            // A replay is not a robot: nothing is ever sent to it.
            let Some(state) = mirror.state(&robot).filter(|s| !s.replayed) else {
                continue;
            };
            let Some(trip) = tokio::task::block_in_place(|| assess(&state, &config)) else {
                continue;
            };
            tracing::warn!(robot, code = %trip.code, "{}", trip.message);
            let estop = EStop {
                header: CommandHeader::now(&issuer),
                engage: true,
                reason: format!("{}: {}", trip.code, trip.message),
            };
            if let Err(e) = send_command(
                &session,
                &robot,
                &Command::Estop(estop),
                Duration::from_millis(500),
            )
            .await
            {
                tracing::error!(robot, "interlock e-stop could not be sent: {e}");
            }
            alarms
                .raise(
                    &robot,
                    state.kind,
                    state.status.as_ref().map_or(0, |s| s.tick),
                    Severity::Alarm,
                    trip.code,
                    trip.message,
                )
                .await;
            tripped.insert(robot, tokio::time::Instant::now());
        }
    }
}

#[cfg(test)]
mod tests {
    use protocol::RobotKind;

    use super::*;
    use crate::intake::{Consumer, Probe};
    use crate::testing::{arm_joints, gripper, status};

    fn mirrored(samples: &[(String, Vec<u8>)]) -> TwinState {
        let m = Mirror::new();
        for (k, b) in samples {
            assert!(m.ingest(k, b, protocol::time::now_ns()).is_ok(), "{k}");
        }
        let robot = protocol::keys::parse(&samples[0].0)
            .and_then(|k| k.robot())
            .unwrap_or_default();
        m.state(robot).unwrap_or_else(|| unreachable!("mirrored"))
    }

    fn home(kind: RobotKind) -> Vec<f64> {
        kind.description().home()
    }

    #[test]
    fn gripper_current_above_the_damage_level_trips_and_at_it_does_not() {
        let k = RobotKind::Wiring7;
        let cfg = SafetyConfig::default();
        let at = mirrored(&[arm_joints("w", k, 0, &home(k)), gripper("w", k, 1, 55.0)]);
        assert_eq!(assess(&at, &cfg), None);
        let over = mirrored(&[arm_joints("w", k, 0, &home(k)), gripper("w", k, 1, 55.5)]);
        let trip = assess(&over, &cfg).unwrap_or_else(|| unreachable!("tripped"));
        assert_eq!(trip.code, EventCode::InterlockGripperOvercurrent);
        assert!(
            trip.message.contains("55.5 mA above the limit 55.0 mA"),
            "{}",
            trip.message
        );
        // A configured limit replaces the description's damage level.
        let strict = SafetyConfig {
            current_limit_ma: Some(40.0),
            ..cfg
        };
        assert!(assess(&at, &strict).is_some());
    }

    #[test]
    fn a_link_inside_the_collision_radius_trips_proximity_and_home_does_not() {
        let k = RobotKind::Jetcobot;
        let cfg = SafetyConfig::default();
        assert_eq!(
            assess(&mirrored(&[arm_joints("c", k, 0, &home(k))]), &cfg),
            None
        );
        // Search a configuration touching the cell (the table or the obstacle) with a seeded
        // scan of joint 2: the arm bends down until a link reaches the table.
        let world = &worlds(k).unwrap_or_else(|e| unreachable!("{e}")).exact;
        let touching = (0..=270)
            .map(|i| {
                let mut q = home(k);
                // 0, -1, 1, -2, 2 ... degrees, within joint 2's +-135.
                let deg = f64::from((i + 1) / 2) * if i % 2 == 0 { 1.0 } else { -1.0 };
                q[1] = deg.to_radians();
                q
            })
            .find(|q| world.clearance_within(q, cfg.collision_radius_m).is_some())
            .unwrap_or_else(|| unreachable!("bending joint 2 reaches the table"));
        let trip = assess(&mirrored(&[arm_joints("c", k, 0, &touching)]), &cfg)
            .unwrap_or_else(|| unreachable!("tripped"));
        assert_eq!(trip.code, EventCode::InterlockProximity);
        assert!(
            trip.message.contains("inside the collision radius 5.0 mm"),
            "{}",
            trip.message
        );
    }

    #[test]
    fn an_engaged_estop_or_a_mobile_robot_is_not_tripped() {
        let k = RobotKind::Wiring7;
        let cfg = SafetyConfig::default();
        let stopped = mirrored(&[
            arm_joints("w", k, 0, &home(k)),
            gripper("w", k, 1, 90.0),
            status("w", k, 2, true),
        ]);
        assert_eq!(assess(&stopped, &cfg), None);
        let released = mirrored(&[
            arm_joints("w", k, 0, &home(k)),
            gripper("w", k, 1, 90.0),
            status("w", k, 2, false),
        ]);
        assert!(assess(&released, &cfg).is_some(), "re-armed after release");
        let jackal = mirrored(&[status("j", RobotKind::Jackal, 0, false)]);
        assert_eq!(assess(&jackal, &cfg), None);
    }

    #[test]
    fn the_feed_marks_live_joints_and_gripper_samples_once_per_robot() {
        let changed = Arc::new(Changed::default());
        let feed = InterlockFeed(Arc::clone(&changed));
        let k = RobotKind::Wiring7;
        let check = |(key, bytes): (String, Vec<u8>), late: bool| {
            let doc = protocol::Telemetry::decode(
                protocol::keys::parse(&key)
                    .and_then(|p| match p {
                        protocol::keys::ParsedKey::Telemetry { stream, .. } => stream.ok(),
                        _ => None,
                    })
                    .unwrap_or_else(|| unreachable!("a telemetry key")),
                &bytes,
            )
            .unwrap_or_else(|e| unreachable!("{e}"));
            let robot = doc.header().robot.clone();
            let probe = Probe {
                robot: &robot,
                doc: &doc,
                late,
            };
            if feed.wants(&probe) {
                assert_eq!(feed.offer_probe(&probe), Some(true));
                true
            } else {
                false
            }
        };
        assert!(check(arm_joints("w", k, 0, &home(k)), false));
        assert!(check(arm_joints("w", k, 1, &home(k)), false));
        assert!(check(gripper("w", k, 2, 10.0), false));
        assert!(check(gripper("v", k, 0, 10.0), false));
        assert!(
            !check(status("w", k, 3, false), false),
            "status is not watched"
        );
        assert!(
            !check(arm_joints("w", k, 4, &home(k)), true),
            "a late sample is history"
        );
        let mut marked: Vec<String> = changed.take().into_iter().collect();
        marked.sort();
        assert_eq!(marked, ["v", "w"]);
        assert!(changed.take().is_empty(), "a round takes the marks");
    }
}
