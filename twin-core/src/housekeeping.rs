//! The mirror's housekeeping tasks: the sensor-fault alarms of robots whose own readings are
//! impossible, and the eviction of robots gone too long (from the mirror and every view).

use std::sync::Arc;
use std::time::Duration;

use protocol::messages::telemetry::Severity;
use protocol::EventCode;
use zenoh::Session;

use crate::intake::Intake;
use crate::mirror::Mirror;

/// Raises `sensor.fault` (and `sensor.fault_cleared`) on `twin/<robot>/alarms` for every
/// sensor-fault change the mirror queues, until the task is aborted.
pub async fn sensor_alarms(session: Session, mirror: Arc<Mirror>) {
    let mut alarms = crate::alarms::Alarms::new(session);
    loop {
        mirror.sensor_events_queued().await;
        for e in mirror.take_sensor_events() {
            let tick = mirror
                .state(&e.robot)
                .and_then(|s| s.status.map(|s| s.tick))
                .unwrap_or(0);
            let (severity, code, message) = match &e.fault {
                Some(f) => {
                    tracing::warn!(robot = %e.robot, stream = %f.stream, "sensor fault: {}", f.reason);
                    (
                        Severity::Alarm,
                        EventCode::SensorFault,
                        format!(
                            "{} consecutive impossible {} readings (last: {}); the twin mirrors \
                             the last plausible state and its interlocks act on it",
                            f.refused, f.stream, f.reason
                        ),
                    )
                }
                None => (
                    Severity::Info,
                    EventCode::SensorFaultCleared,
                    "the robot's readings are plausible again".to_owned(),
                ),
            };
            alarms
                .raise(&e.robot, e.kind, tick, severity, code, message)
                .await;
        }
    }
}

/// How often the mirror looks for robots to evict.
const EVICT_EVERY: Duration = Duration::from_secs(1);

/// Evicts the robots gone longer than the admission's `evict_after` from the mirror, and
/// tells every consumer of the intake (the views) to forget them, until aborted.
pub async fn evict(mirror: Arc<Mirror>, intake: Arc<Intake>) {
    if mirror.admission().evict_after.is_none() {
        return;
    }
    let mut every = tokio::time::interval(EVICT_EVERY);
    every.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Delay);
    loop {
        every.tick().await;
        let gone = mirror.evict_gone(protocol::time::now_ns());
        if gone.is_empty() {
            continue;
        }
        tracing::info!(
            robots = gone.len(),
            first = %gone[0],
            "evicted robots gone longer than {:?}",
            mirror.admission().evict_after.unwrap_or_default()
        );
        for robot in &gone {
            intake.forget(robot);
        }
    }
}
