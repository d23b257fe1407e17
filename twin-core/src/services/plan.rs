//! `twin/<robot>/plan`: collision-aware motion planning for a robot's arm in its cell.
//!
//! The request is the query payload (`PlanRequest`); the start defaults to the mirrored
//! joints. Errors are replies with the codes `goal_in_collision`, `start_in_collision`,
//! `unreachable`, `timeout`, `bad_request`, `no_arm`, `unknown_robot`.

use std::sync::OnceLock;
use std::time::Duration;

use planning::collision::CollisionWorld;
use planning::plan::{plan, Goal};
use planning::rrt::RrtOptions;
use protocol::keys::{self, ParsedKey};
use protocol::messages::twin::{PlanReply, PlanRequest};
use protocol::RobotKind;
use zenoh::key_expr::KeyExpr;

use super::kinematics::pose_of;
use super::{encode_reply, error_reply, unknown_robot, ServiceReply};
use crate::mirror::Mirror;

/// The collision world of a kind in its default cell, built once.
fn world(kind: RobotKind) -> Result<&'static CollisionWorld, String> {
    static WORLDS: [OnceLock<Result<CollisionWorld, String>>; 3] =
        [OnceLock::new(), OnceLock::new(), OnceLock::new()];
    let i = RobotKind::ALL.iter().position(|k| *k == kind).unwrap_or(0);
    WORLDS[i]
        .get_or_init(|| CollisionWorld::in_default_cell(kind).map_err(|e| e.to_string()))
        .as_ref()
        .map_err(Clone::clone)
}

/// Answers `twin/<robot>/plan`.
#[must_use]
pub fn answer(mirror: &Mirror, key_expr: &KeyExpr<'_>, payload: Option<&[u8]>) -> ServiceReply {
    let robot = match keys::parse(key_expr.as_str()) {
        Some(ParsedKey::TwinService { robot, .. })
            if !robot.contains('*') && !robot.contains('$') =>
        {
            robot
        }
        _ => {
            return error_reply(
                "bad_request",
                format!("`plan` answers for one robot: query twin/<robot>/plan, not {key_expr}"),
            )
        }
    };
    let Some(state) = mirror.state(robot) else {
        return unknown_robot(mirror, robot);
    };
    let kind = state.kind;
    if kind.description().is_mobile() {
        return error_reply(
            "no_arm",
            format!("robot `{robot}` is a {kind}: it has no arm to plan for"),
        );
    }
    let Some(bytes) = payload.filter(|p| !p.is_empty()) else {
        return error_reply("bad_request", "plan needs a twinmesh.plan_request payload: {\"goal\":{\"joints\":[..]}} or {\"goal\":{\"pose\":{..}}}".into());
    };
    let request = match protocol::decode::<PlanRequest>(bytes) {
        Ok(r) => r,
        Err(e) => return error_reply("bad_request", e.to_string()),
    };
    let goal = match (&request.goal.joints, &request.goal.pose) {
        (Some(q), _) => Goal::Joints(q.clone()),
        (None, Some(p)) => match pose_of(p) {
            Ok(t) => Goal::Pose(t),
            Err(e) => return error_reply("bad_request", e),
        },
        (None, None) => return error_reply("bad_request", "goal needs joints or pose".into()),
    };
    let start = request.start.clone().unwrap_or(state.joints.position);
    let world = match world(kind) {
        Ok(w) => w,
        Err(e) => return error_reply("internal", format!("collision world of {kind}: {e}")),
    };
    let mut options = RrtOptions::default();
    if let Some(seed) = request.options.seed {
        options.seed = seed;
    }
    if let Some(ms) = request.options.time_budget_ms {
        if !(ms.is_finite() && ms > 0.0) {
            return error_reply(
                "bad_request",
                format!("options.time_budget_ms {ms} must be positive"),
            );
        }
        options.time_budget = Duration::from_secs_f64(ms / 1000.0);
    }
    // Planning is CPU work of up to the time budget: keep it off the async workers' toes.
    let result = tokio::task::block_in_place(|| plan(world, kind, &start, &goal, &options));
    match result {
        Ok(p) => {
            let mut trajectory = p.trajectory;
            trajectory.id = format!("plan-{robot}-{}", protocol::time::now_ns());
            let doc = PlanReply {
                robot: robot.to_owned(),
                kind,
                trajectory,
                stats: p.stats,
            };
            encode_reply(&keys::twin_plan(robot), &doc)
        }
        Err(e) => error_reply(e.code(), format!("robot `{robot}`: {e}")),
    }
}
