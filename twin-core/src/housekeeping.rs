//! The mirror's housekeeping tasks: the sensor-fault alarms of robots whose own readings are
//! impossible, the eviction of robots gone too long (from the mirror and every view), and the
//! robot models telemetry names that the twin lacks, fetched from the mesh.

use std::sync::Arc;
use std::time::Duration;

use protocol::messages::telemetry::Severity;
use protocol::EventCode;
use zenoh::Session;

use crate::intake::Intake;
use crate::mirror::Mirror;

/// Starts every housekeeping task of the mirror.
pub fn spawn(
    session: &Session,
    mirror: &Arc<Mirror>,
    intake: &Arc<Intake>,
) -> Vec<tokio::task::JoinHandle<()>> {
    vec![
        tokio::spawn(sensor_alarms(session.clone(), Arc::clone(mirror))),
        tokio::spawn(models(session.clone(), Arc::clone(mirror))),
        tokio::spawn(evict(Arc::clone(mirror), Arc::clone(intake))),
    ]
}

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

/// How long a model fetch may take (index and every file).
const FETCH_TIMEOUT: Duration = Duration::from_secs(10);
/// How long a model that could not be fetched is not asked for again.
const FETCH_RETRY: Duration = Duration::from_secs(5);

/// Serves the models this twin knows, then fetches every model that telemetry names and the
/// twin lacks (from the agent that runs it, or any node serving it), registers and serves it,
/// until aborted. A model whose name the twin knows with other files is refused (its
/// telemetry stays refused as `bad_document`), with a warning.
pub async fn models(session: Session, mirror: Arc<Mirror>) {
    let mut served = Vec::new();
    match robot_models::mesh::serve(&session, &protocol::RobotKind::registered()).await {
        Ok(s) => served.push(s),
        Err(e) => tracing::warn!("serving the robot models: {e}"),
    }
    let mut failed: std::collections::HashMap<String, std::time::Instant> =
        std::collections::HashMap::new();
    loop {
        for name in mirror.wanted_models().await {
            if failed.get(&name).is_some_and(|t| t.elapsed() < FETCH_RETRY) {
                continue;
            }
            match robot_models::mesh::ensure(&session, &name, None, FETCH_TIMEOUT).await {
                Ok(kind) => {
                    failed.remove(&name);
                    match robot_models::mesh::serve(&session, &[kind]).await {
                        Ok(s) => served.push(s),
                        Err(e) => tracing::warn!(model = %name, "serving a fetched model: {e}"),
                    }
                }
                Err(e) => {
                    tracing::warn!(model = %name, "telemetry names a robot model the twin lacks: {e}");
                    failed.insert(name, std::time::Instant::now());
                }
            }
        }
    }
}
