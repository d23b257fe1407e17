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

/// The robots changed since the monitor's last round.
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

    fn take(&self) -> HashSet<String> {
        std::mem::take(&mut *self.robots.lock())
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
        changed.wake.notified().await;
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
