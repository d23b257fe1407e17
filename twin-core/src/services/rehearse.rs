//! `twin/<robot>/rehearse`: simulation mode. A goal is planned first (or a given trajectory
//! taken as it is) and stepped on the virtual robot at the robot's control rate with the servo
//! model the twin has estimated for it; the reply says pass or fail with the first violation.
//! Errors: the plan service's codes, and `bad_request`.

use protocol::ErrorCode;
use std::collections::HashMap;

use kinematics::servo::ServoModel;
use parking_lot::Mutex;
use planning::rehearse::{rehearse, RehearsalOptions, Rehearsed};
use protocol::keys;
use protocol::messages::command::JointTrajectory;
use protocol::messages::twin::{PlanStats, RehearseReply, RehearseRequest, TwinState};
use zenoh::key_expr::KeyExpr;

use super::plan::{arm_robot, plan_to, request, worlds};
use super::{encode_reply, error_reply, ServiceReply};
use crate::mirror::Mirror;

/// The control rate assumed before a robot's first status, Hz.
pub const DEFAULT_CONTROL_RATE_HZ: f64 = 50.0;

/// The servo model the twin rehearses each robot with; re-estimated after every execution.
#[derive(Debug, Default)]
pub struct ServoModels {
    models: Mutex<HashMap<String, ServoModel>>,
}

impl ServoModels {
    /// The model of `robot` (the nominal one until the robot has executed something).
    #[must_use]
    pub fn get(&self, robot: &str) -> ServoModel {
        self.models
            .lock()
            .get(robot)
            .copied()
            .unwrap_or(ServoModel::NOMINAL)
    }

    /// Replaces the model of `robot`.
    pub fn set(&self, robot: &str, model: ServoModel) {
        self.models.lock().insert(robot.to_owned(), model);
    }

    /// Takes back a model of `robot` learned elsewhere (the storage's), unless this twin has
    /// estimated one itself since; true when taken.
    pub fn restore(&self, robot: &str, model: ServoModel) -> bool {
        let mut models = self.models.lock();
        if models.contains_key(robot) {
            return false;
        }
        models.insert(robot.to_owned(), model);
        true
    }

    /// Forgets the model of `robot` (handed over to another instance).
    pub fn forget(&self, robot: &str) {
        self.models.lock().remove(robot);
    }
}

/// The control rate of a mirrored robot.
#[must_use]
pub fn control_rate(state: &TwinState) -> f64 {
    state
        .status
        .as_ref()
        .map(|s| s.control_rate_hz)
        .filter(|r| r.is_finite() && *r > 0.0)
        .unwrap_or(DEFAULT_CONTROL_RATE_HZ)
}

/// The trajectory of a rehearse or execute request: planned to its goal, or given.
pub(crate) fn trajectory_of(
    robot: &str,
    state: &TwinState,
    goal: Option<&protocol::messages::twin::PlanGoal>,
    given: Option<&JointTrajectory>,
    options: &protocol::messages::twin::PlanOptionsDoc,
) -> Result<(JointTrajectory, Option<PlanStats>), ServiceReply> {
    match (goal, given) {
        (Some(g), _) => plan_to(robot, state, g, None, options).map(|(t, s)| (t, Some(s))),
        (None, Some(t)) => Ok((t.clone(), None)),
        (None, None) => Err(error_reply(
            ErrorCode::BadRequest,
            "give a goal or a trajectory".into(),
        )),
    }
}

/// Rehearses `trajectory` on the virtual `robot` from its mirrored joints.
pub(crate) fn rehearse_on(
    state: &TwinState,
    models: &ServoModels,
    trajectory: &JointTrajectory,
) -> Result<Rehearsed, ServiceReply> {
    let kind = state.kind;
    let world = &worlds(kind)
        .map_err(|e| {
            error_reply(
                ErrorCode::Internal,
                format!("collision world of {kind}: {e}"),
            )
        })?
        .exact;
    let options = RehearsalOptions {
        control_rate_hz: control_rate(state),
        model: models.get(&state.robot),
        ..RehearsalOptions::default()
    };
    Ok(tokio::task::block_in_place(|| {
        rehearse(
            world,
            kind.description(),
            trajectory,
            &state.joints.position,
            &options,
        )
    }))
}

/// Answers `twin/<robot>/rehearse`.
#[must_use]
pub fn answer(
    mirror: &Mirror,
    models: &ServoModels,
    key_expr: &KeyExpr<'_>,
    payload: Option<&[u8]>,
) -> ServiceReply {
    let run = || -> Result<ServiceReply, ServiceReply> {
        let (robot, state) = arm_robot(mirror, key_expr, "rehearse")?;
        let req: RehearseRequest = request(
            payload,
            "{\"goal\":{\"joints\":[..]}} or {\"trajectory\":{..}}",
        )?;
        let (trajectory, plan) = trajectory_of(
            robot,
            &state,
            req.goal.as_ref(),
            req.trajectory.as_ref(),
            &req.options,
        )?;
        let r = rehearse_on(&state, models, &trajectory)?;
        let doc = RehearseReply {
            robot: robot.to_owned(),
            kind: state.kind,
            trajectory,
            plan,
            rehearsal: r.report,
        };
        Ok(encode_reply(&keys::twin_rehearse(robot), &doc))
    };
    run().unwrap_or_else(|e| e)
}
