//! `twin/<robot>/execute`: the virtual-physical loop of one motion.
//!
//! 1. Plan (or take the given trajectory) and rehearse it on the virtual robot; a failed
//!    rehearsal is refused (`rehearsal_failed`) unless the request forces it.
//! 2. Dispatch it on `fleet/<robot>/cmd/trajectory` (commands' traffic class: above all
//!    monitoring data, congestion control `Block`; only the e-stop ranks higher) and watch the
//!    robot's telemetry through a tap: the controller's `trajectory.accepted`, the joints while
//!    it moves, and `trajectory.completed`, `trajectory.aborted` or `estop.engaged`.
//! 3. Compare: seed 002 eq. 4's sync error (the virtual robot's motion against the measured
//!    one, aligned at the physical start, i.e. shifted by the measured twin-to-edge latency,
//!    and without that compensation), the deviation, and the latency decomposition (seed 002
//!    eq. 3) from Zenoh timestamps. Then re-estimate the robot's servo model from the measured
//!    motion for the next rehearsal (seed 000's "reality optimising virtuality").
//!
//! Errors: the plan service's codes, `replayed` (the mirrored robot is a replay), `offline`, `rehearsal_failed`, `duplicate` (the robot
//! has executed this trajectory id before: nothing moves), `rejected` (the controller refused
//! it), `not_acknowledged`, `timeout`.

use protocol::{ErrorCode, EventCode};
use std::sync::Arc;
use std::time::Duration;

use meshlink::publish::send_command;
use planning::calibrate::{compare, fit_servo_model, max_error};
use protocol::keys;
use protocol::messages::command::CommandHeader;
use protocol::messages::telemetry::Event;
use protocol::messages::twin::{ExecuteReply, ExecuteRequest, LatencyBreakdown};
use protocol::robots::JointType;
use protocol::Telemetry;
use zenoh::key_expr::KeyExpr;
use zenoh::Session;

use crate::mirror::Mirror;
use crate::services::plan::{arm_robot, request};
use crate::services::rehearse::{control_rate, rehearse_on, trajectory_of, ServoModels};
use crate::services::{encode_reply, error_reply, ServiceReply};
use crate::taps::{TapSample, Taps};

/// How long the controller has to acknowledge a trajectory.
const ACK_TIMEOUT: Duration = Duration::from_secs(2);
/// How long past its nominal duration a trajectory may take.
const COMPLETION_MARGIN: Duration = Duration::from_secs(10);

/// What an execution needs from the twin.
#[derive(Debug, Clone)]
pub struct Executor {
    /// The twin's session (dispatch).
    pub session: Session,
    /// The mirror.
    pub mirror: Arc<Mirror>,
    /// Telemetry taps.
    pub taps: Arc<Taps>,
    /// Servo models per robot.
    pub models: Arc<ServoModels>,
    /// Where the re-estimated servo models are kept for the robot's next owner.
    pub learned: Arc<crate::learned::Learned>,
    /// Issuer name in command headers.
    pub issuer: String,
}

fn ns_of(t: &zenoh::time::Timestamp) -> u64 {
    t.get_time().as_nanos()
}

/// A measured joint sample: controller tick and positions.
struct Measured {
    tick: u64,
    position: Vec<f64>,
}

/// How the edge's part of an execution ended.
struct EdgeRun {
    accepted_tick: u64,
    accepted_ns: u64,
    done_ns: u64,
    done_received_ns: u64,
    completed: bool,
    aborted: Option<String>,
    joints: Vec<Measured>,
}

/// Whether the twin may send a motion to `robot`: not a replay of a recording, and online.
pub(crate) fn dispatchable(
    robot: &str,
    state: &protocol::messages::twin::TwinState,
) -> Result<(), ServiceReply> {
    if state.replayed {
        return Err(error_reply(
            ErrorCode::Replayed,
            format!(
                "robot `{robot}` is a replay of a recording: nothing is sent to a replayed robot"
            ),
        ));
    }
    if !state.online {
        return Err(error_reply(
            ErrorCode::Offline,
            format!("robot `{robot}` is offline: nothing dispatched"),
        ));
    }
    Ok(())
}

impl Executor {
    /// Answers one `twin/<robot>/execute` query.
    pub async fn answer(&self, key_expr: &KeyExpr<'_>, payload: Option<&[u8]>) -> ServiceReply {
        match self.run(key_expr, payload).await {
            Ok(r) | Err(r) => r,
        }
    }

    async fn run(
        &self,
        key_expr: &KeyExpr<'_>,
        payload: Option<&[u8]>,
    ) -> Result<ServiceReply, ServiceReply> {
        let t_request = protocol::time::now_ns();
        let (robot, state) = arm_robot(&self.mirror, key_expr, "execute")?;
        let robot = robot.to_owned();
        let req: ExecuteRequest = request(
            payload,
            "{\"goal\":{\"joints\":[..]},\"force\":false} or {\"trajectory\":{..}}",
        )?;
        dispatchable(&robot, &state)?;
        let (mut trajectory, plan) = trajectory_of(
            &robot,
            &state,
            req.goal.as_ref(),
            req.trajectory.as_ref(),
            &req.options,
        )?;
        let planning_ms = plan
            .as_ref()
            .map_or(0.0, |p| p.planning_time_ms + p.post_time_ms);
        let rehearsed = rehearse_on(&state, &self.models, &trajectory)?;
        if !rehearsed.report.passed && !req.force {
            let why = rehearsed
                .report
                .violation
                .as_ref()
                .map_or_else(|| "failed".to_owned(), |v| v.message.clone());
            return Err(error_reply(
                ErrorCode::RehearsalFailed,
                format!("robot `{robot}`: rehearsal failed, nothing dispatched: {why}"),
            ));
        }
        let start = state.joints.position.clone();
        let rate = control_rate(&state);
        let model_before = self.models.get(&robot);

        let (edge, t_dispatch) = self.send_and_watch(&robot, &mut trajectory).await?;

        let doc = self.evaluate(Evaluation {
            robot: &robot,
            kind: state.kind,
            trajectory: &trajectory,
            plan,
            planning_ms,
            rehearsed: &rehearsed,
            start: &start,
            rate,
            model_before,
            t_request,
            t_dispatch,
            edge,
        });
        self.learned
            .keep_model(&robot, doc.model_after, &doc.trajectory_id)
            .await;
        Ok(encode_reply(&keys::twin_execute(&robot), &doc))
    }
}

/// A trajectory dispatched and followed to its end ([`Executor::dispatch`]).
#[derive(Debug, Clone)]
pub struct Dispatched {
    /// The controller completed it.
    pub completed: bool,
    /// Why not, when it did not.
    pub aborted: Option<String>,
    /// Edge time of the acceptance and of the end, ns (Zenoh timestamps).
    pub accepted_ns: u64,
    /// See `accepted_ns`.
    pub done_ns: u64,
    /// The measured joint positions while it ran.
    pub joints: Vec<Vec<f64>>,
}

impl Executor {
    /// Sends `trajectory` (stamped by this issuer) to `robot` and follows it to its end: the
    /// edge's run and the dispatch time (twin clock, ns). The tap is opened before sending, so
    /// that no acknowledgement can be missed.
    async fn send_and_watch(
        &self,
        robot: &str,
        trajectory: &mut protocol::messages::command::JointTrajectory,
    ) -> Result<(EdgeRun, u64), ServiceReply> {
        let mut tap = self.taps.watch(robot, 65_536);
        trajectory.header = CommandHeader::now(&self.issuer);
        let t_dispatch = ns_of(&self.session.new_timestamp());
        send_command(
            &self.session,
            robot,
            &trajectory.clone().into(),
            Duration::from_secs(1),
        )
        .await
        .map_err(|e| error_reply(ErrorCode::Offline, format!("robot `{robot}`: {e}")))?;
        let nominal = trajectory
            .points
            .last()
            .map_or(0.0, |p| p.time_from_start_s);
        let edge = watch_execution(&mut tap.rx, robot, &trajectory.id, nominal).await?;
        Ok((edge, t_dispatch))
    }

    /// Dispatches `trajectory` to `robot` (already rehearsed by the caller) and follows it to
    /// its end.
    ///
    /// # Errors
    /// The robot is unreachable, refuses it, does not acknowledge it or does not finish it.
    pub async fn dispatch(
        &self,
        robot: &str,
        mut trajectory: protocol::messages::command::JointTrajectory,
    ) -> Result<Dispatched, ServiceReply> {
        let (edge, _) = self.send_and_watch(robot, &mut trajectory).await?;
        Ok(Dispatched {
            completed: edge.completed,
            aborted: edge.aborted,
            accepted_ns: edge.accepted_ns,
            done_ns: edge.done_ns,
            joints: edge.joints.into_iter().map(|m| m.position).collect(),
        })
    }
}

/// Everything the comparison after an execution needs.
struct Evaluation<'a> {
    robot: &'a str,
    kind: protocol::RobotKind,
    trajectory: &'a protocol::messages::command::JointTrajectory,
    plan: Option<protocol::messages::twin::PlanStats>,
    planning_ms: f64,
    rehearsed: &'a planning::rehearse::Rehearsed,
    start: &'a [f64],
    rate: f64,
    model_before: kinematics::servo::ServoModel,
    t_request: u64,
    t_dispatch: u64,
    edge: EdgeRun,
}

impl Executor {
    /// Compares the measured motion with the rehearsed one, re-estimates the servo model.
    fn evaluate(&self, e: Evaluation<'_>) -> ExecuteReply {
        let Evaluation {
            robot,
            trajectory,
            plan,
            planning_ms,
            rehearsed,
            start,
            rate,
            model_before,
            t_request,
            t_dispatch,
            edge,
            ..
        } = e;
        // Compare the measured motion with the rehearsed one, on the robot's own clock
        // (control ticks since acceptance: the physics step after the accepting tick is the
        // first of the motion).
        let dt = 1.0 / rate;
        let measured: Vec<(f64, Vec<f64>)> = edge
            .joints
            .iter()
            .filter(|m| m.tick > edge.accepted_tick)
            .map(|m| {
                (
                    (m.tick - edge.accepted_tick) as f64 * dt,
                    m.position.clone(),
                )
            })
            .collect();
        let twin_to_edge_s = edge.accepted_ns.saturating_sub(t_dispatch) as f64 * 1e-9;
        let deviation = compare(&rehearsed.motion, start, &measured, 0.0);
        let (sync_deg, sync_uncompensated_deg, sync_prismatic_m) =
            sync_errors(e.kind, &rehearsed.motion, start, &measured, twin_to_edge_s);
        let description = e.kind.description();
        let (model_after, deviation_after) = tokio::task::block_in_place(|| {
            fit_servo_model(
                description,
                trajectory,
                start,
                rate,
                &measured,
                model_before,
            )
        });
        self.models.set(robot, model_after);
        // The goal in the robot's joint order (the trajectory may name its joints in any order).
        let goal = kinematics::trajectory::TimedTrajectory::accept(trajectory, description, start)
            .map(|t| t.goal().to_vec())
            .unwrap_or_default();
        // With no joint telemetry during the motion (an e-stop right after the acceptance) the
        // robot is taken to be where it started: the reply stays a valid document (JSON has
        // no NaN).
        let last = edge.joints.last().map_or(start, |m| m.position.as_slice());
        let final_error_rad = last
            .iter()
            .zip(&goal)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        tracing::info!(
            robot,
            id = %trajectory.id,
            completed = edge.completed,
            deviation_rms = deviation.rms,
            "execution finished"
        );
        ExecuteReply {
            robot: robot.to_owned(),
            kind: e.kind,
            trajectory_id: trajectory.id.clone(),
            plan,
            forced: !rehearsed.report.passed,
            rehearsal: rehearsed.report.clone(),
            completed: edge.completed,
            aborted: edge.aborted,
            final_error_rad,
            sync_error_deg: sync_deg,
            sync_error_uncompensated_deg: sync_uncompensated_deg,
            sync_error_prismatic_m: sync_prismatic_m,
            deviation,
            model_after,
            deviation_after,
            latency_ms: LatencyBreakdown {
                planning_ms,
                rehearsal_ms: rehearsed.report.rehearsal_time_ms,
                twin_to_edge_ms: twin_to_edge_s * 1e3,
                edge_execution_ms: edge.done_ns.saturating_sub(edge.accepted_ns) as f64 * 1e-6,
                edge_to_twin_ms: edge.done_received_ns.saturating_sub(edge.done_ns) as f64 * 1e-6,
                total_ms: edge.done_received_ns.saturating_sub(t_request) as f64 * 1e-6,
            },
        }
    }
}

/// Seed 002 eq. 4: over the revolute joints in degrees, compensated (the virtual start aligned
/// with the physical one) and not (shifted by the twin-to-edge latency); over the prismatic
/// joints in metres.
fn sync_errors(
    kind: protocol::RobotKind,
    motion: &[(f64, Vec<f64>)],
    start: &[f64],
    measured: &[(f64, Vec<f64>)],
    twin_to_edge_s: f64,
) -> (f64, f64, Option<f64>) {
    let joints = &kind.description().joints;
    let prismatic = |i: usize| {
        joints
            .get(i)
            .is_some_and(|j| j.joint_type == JointType::Prismatic)
    };
    let revolute = |i: usize| i < joints.len() && !prismatic(i);
    (
        max_error(motion, start, measured, 0.0, revolute).to_degrees(),
        max_error(motion, start, measured, twin_to_edge_s, revolute).to_degrees(),
        (0..joints.len())
            .any(prismatic)
            .then(|| max_error(motion, start, measured, 0.0, prismatic)),
    )
}

#[cfg(test)]
#[path = "execute_tests.rs"]
mod tests;

/// Follows the robot's telemetry from dispatch to the end of the trajectory `id`.
async fn watch_execution(
    rx: &mut tokio::sync::mpsc::Receiver<TapSample>,
    robot: &str,
    id: &str,
    nominal_s: f64,
) -> Result<EdgeRun, ServiceReply> {
    let ack_deadline = tokio::time::Instant::now() + ACK_TIMEOUT;
    let done_deadline =
        ack_deadline + Duration::from_secs_f64(nominal_s.max(0.0)) + COMPLETION_MARGIN;
    let mut run: Option<EdgeRun> = None;
    let mut joints: Vec<Measured> = Vec::new();
    loop {
        let deadline = if run.is_some() {
            done_deadline
        } else {
            ack_deadline
        };
        let sample = match tokio::time::timeout_at(deadline, rx.recv()).await {
            Ok(Some(s)) => s,
            Ok(None) => {
                return Err(error_reply(
                    ErrorCode::Internal,
                    "telemetry tap closed".into(),
                ));
            }
            Err(_) if run.is_none() => {
                return Err(error_reply(
                    ErrorCode::NotAcknowledged,
                    format!(
                        "robot `{robot}` did not acknowledge trajectory {id} within {} ms",
                        ACK_TIMEOUT.as_millis()
                    ),
                ));
            }
            Err(_) => {
                return Err(error_reply(
                    ErrorCode::Timeout,
                    format!(
                        "robot `{robot}` did not finish trajectory {id} within its {nominal_s:.1} s plus {} s",
                        COMPLETION_MARGIN.as_secs()
                    ),
                ));
            }
        };
        let source_ns = sample.source_ns.unwrap_or(sample.received_ns);
        match &sample.doc {
            Telemetry::Joints(j) => joints.push(Measured {
                tick: j.header.tick,
                position: j.position.clone(),
            }),
            Telemetry::Events(e) => {
                if let Some(end) =
                    on_event(e, robot, id, &mut run, &mut joints, source_ns, &sample)?
                {
                    return Ok(end);
                }
            }
            _ => {}
        }
    }
}

/// One event of the robot during an execution: `Some` when the execution is over.
fn on_event(
    e: &Event,
    robot: &str,
    id: &str,
    run: &mut Option<EdgeRun>,
    joints: &mut Vec<Measured>,
    source_ns: u64,
    sample: &TapSample,
) -> Result<Option<EdgeRun>, ServiceReply> {
    let about = e.subject.as_deref() == Some(id);
    match (&e.code, about) {
        (EventCode::TrajectoryAccepted, true) => {
            *run = Some(EdgeRun {
                accepted_tick: e.tick,
                accepted_ns: source_ns,
                done_ns: 0,
                done_received_ns: 0,
                completed: false,
                aborted: None,
                joints: Vec::new(),
            });
            joints.clear();
        }
        (EventCode::TrajectoryDuplicate, true) => {
            return Err(error_reply(
                ErrorCode::Duplicate,
                format!("robot `{robot}` has already executed trajectory {id}; it was not executed again"),
            ));
        }
        (EventCode::CommandRejected, true) => {
            return Err(error_reply(
                ErrorCode::Rejected,
                format!("robot `{robot}` refused trajectory {id}: {}", e.message),
            ));
        }
        (EventCode::TrajectoryCompleted | EventCode::TrajectoryAborted, true)
        | (EventCode::EstopEngaged, _) => {
            if let Some(mut r) = run.take() {
                r.done_ns = source_ns;
                r.done_received_ns = sample.received_ns;
                r.completed = e.code == EventCode::TrajectoryCompleted;
                if !r.completed {
                    r.aborted = Some(e.message.clone());
                }
                r.joints = std::mem::take(joints);
                return Ok(Some(r));
            }
            if e.code == EventCode::EstopEngaged {
                return Err(error_reply(
                    ErrorCode::Rejected,
                    format!("robot `{robot}` is e-stopped: {}", e.message),
                ));
            }
        }
        _ => {}
    }
    Ok(None)
}
