//! `twin/<robot>/plan`: collision-aware motion planning for a robot's arm in its cell.
//!
//! The request is the query payload (`PlanRequest`); the start defaults to the mirrored
//! joints. Errors are replies with the codes `goal_in_collision`, `start_in_collision`,
//! `unreachable`, `timeout`, `bad_request`, `no_arm`, `unknown_robot`.

use protocol::ErrorCode;
use std::sync::OnceLock;
use std::time::Duration;

use planning::collision::CollisionWorld;
use planning::plan::{plan, Goal};
use planning::rrt::RrtOptions;
use planning::spheres::{SphereParams, SphereWorld};
use protocol::keys::{self, ParsedKey};
use protocol::messages::command::JointTrajectory;
use protocol::messages::twin::{
    PlanGoal, PlanOptionsDoc, PlanReply, PlanRequest, PlanStats, TwinState,
};
use protocol::RobotKind;
use zenoh::key_expr::KeyExpr;

use super::kinematics::pose_of;
use super::{encode_reply, error_reply, unknown_robot, ServiceReply};
use crate::mirror::Mirror;

/// The planner's safety margin: a plan keeps every moving link at least this far from the
/// scene, m (the rehearsal's collision radius is smaller, so a plan passes its rehearsal).
pub const PLAN_MARGIN_M: f64 = 0.01;

/// The collision worlds of a kind in its default cell.
#[derive(Debug)]
pub struct Worlds {
    /// With the planner's safety margin.
    pub planning: CollisionWorld,
    /// The same, as the sphere lanes the planner runs on (the same answers, most of them
    /// without parry).
    pub fast: SphereWorld,
    /// Contact only (rehearsal and the safety monitor measure distances themselves).
    pub exact: CollisionWorld,
}

/// The worlds of a kind, built once.
pub fn worlds(kind: RobotKind) -> Result<&'static Worlds, String> {
    static WORLDS: [OnceLock<Result<Worlds, String>>; protocol::robots::MAX_MODELS] =
        [const { OnceLock::new() }; protocol::robots::MAX_MODELS];
    WORLDS[kind.index()]
        .get_or_init(|| {
            let exact = CollisionWorld::in_default_cell(kind).map_err(|e| e.to_string())?;
            let planning = exact.clone().with_margin(PLAN_MARGIN_M);
            let fast = SphereWorld::new(planning.clone(), SphereParams::default())
                .map_err(|e| format!("sphere model: {e}"))?;
            Ok(Worlds {
                planning,
                fast,
                exact,
            })
        })
        .as_ref()
        .map_err(Clone::clone)
}

/// The robot of a concrete `twin/<robot>/<service>` key and its mirrored state, if it has an
/// arm; otherwise the error reply.
pub(crate) fn arm_robot<'a>(
    mirror: &Mirror,
    key_expr: &'a KeyExpr<'_>,
    service: &str,
) -> Result<(&'a str, TwinState), ServiceReply> {
    let robot = match keys::parse(key_expr.as_str()) {
        Some(ParsedKey::TwinService { robot, .. })
            if !robot.contains('*') && !robot.contains('$') =>
        {
            robot
        }
        _ => {
            return Err(error_reply(
                ErrorCode::BadRequest,
                format!(
                "`{service}` answers for one robot: query twin/<robot>/{service}, not {key_expr}"
            ),
            ))
        }
    };
    let Some(state) = mirror.state(robot) else {
        return Err(unknown_robot(mirror, robot));
    };
    let kind = state.kind;
    if kind.description().is_mobile() {
        return Err(error_reply(
            ErrorCode::NoArm,
            format!("robot `{robot}` is a {kind}: it has no arm to plan for"),
        ));
    }
    Ok((robot, state))
}

/// Decodes a request payload, or the error reply.
pub(crate) fn request<T: protocol::Document>(
    payload: Option<&[u8]>,
    example: &str,
) -> Result<T, ServiceReply> {
    let Some(bytes) = payload.filter(|p| !p.is_empty()) else {
        return Err(error_reply(
            ErrorCode::BadRequest,
            format!("needs a {} payload: {example}", T::SCHEMA),
        ));
    };
    protocol::decode::<T>(bytes).map_err(|e| error_reply(ErrorCode::BadRequest, e.to_string()))
}

/// Plans for `robot` (mirrored as `state`) to `goal` from `start` (default: the mirrored
/// joints): the trajectory with a fresh id, and its statistics.
pub(crate) fn plan_to(
    robot: &str,
    state: &TwinState,
    goal: &PlanGoal,
    start: Option<Vec<f64>>,
    options: &PlanOptionsDoc,
) -> Result<(JointTrajectory, PlanStats), ServiceReply> {
    let kind = state.kind;
    let goal = match (&goal.joints, &goal.pose) {
        (Some(q), _) => Goal::Joints(q.clone()),
        (None, Some(p)) => {
            Goal::Pose(pose_of(p).map_err(|e| error_reply(ErrorCode::BadRequest, e))?)
        }
        (None, None) => {
            return Err(error_reply(
                ErrorCode::BadRequest,
                "goal needs joints or pose".into(),
            ))
        }
    };
    let start = start.unwrap_or_else(|| state.joints.position.clone());
    let world = &worlds(kind)
        .map_err(|e| {
            error_reply(
                ErrorCode::Internal,
                format!("collision world of {kind}: {e}"),
            )
        })?
        .fast;
    let mut o = RrtOptions::default();
    if let Some(seed) = options.seed {
        o.seed = seed;
    }
    if let Some(ms) = options.time_budget_ms {
        if !(ms.is_finite() && ms > 0.0) {
            return Err(error_reply(
                ErrorCode::BadRequest,
                format!("options.time_budget_ms {ms} must be positive"),
            ));
        }
        o.time_budget = Duration::from_secs_f64(ms / 1000.0);
    }
    // Planning is CPU work of up to the time budget: keep it off the async workers' toes.
    let p = tokio::task::block_in_place(|| plan(world, kind, &start, &goal, &o))
        .map_err(|e| error_reply(e.code(), format!("robot `{robot}`: {e}")))?;
    let mut trajectory = p.trajectory;
    trajectory.id = format!("plan-{robot}-{}", protocol::time::now_ns());
    Ok((trajectory, p.stats))
}

/// Answers `twin/<robot>/plan`.
#[must_use]
pub fn answer(mirror: &Mirror, key_expr: &KeyExpr<'_>, payload: Option<&[u8]>) -> ServiceReply {
    let run = || -> Result<ServiceReply, ServiceReply> {
        let (robot, state) = arm_robot(mirror, key_expr, "plan")?;
        let req: PlanRequest = request(
            payload,
            "{\"goal\":{\"joints\":[..]}} or {\"goal\":{\"pose\":{..}}}",
        )?;
        let (trajectory, stats) = plan_to(robot, &state, &req.goal, req.start, &req.options)?;
        let doc = PlanReply {
            robot: robot.to_owned(),
            kind: state.kind,
            trajectory,
            stats,
        };
        Ok(encode_reply(&keys::twin_plan(robot), &doc))
    };
    run().unwrap_or_else(|e| e)
}
