//! `twin/<robot>/drive`: seed 001's "virtual controls real" as a twin service. The twin plans
//! the mobile robot's path on its floor (`planning::mobile::plan_floor`, around the floor's
//! obstacles inflated by the body radius), then tracks it by pure pursuit on the twin's own
//! pose estimate (`TwinState::twin_pose`: odometry re-anchored by the robot's localisation
//! fixes), sending a twist command every 50 ms (each holds 0.3 s: if the twin stops, the robot
//! stops), and answers with the path, completion, and, measured on the robot's reference pose
//! (`TwinState::pose`, the emulator's ground truth), the lateral deviation from the path, the
//! clearance, the mean speed and the estimate's largest error.
//!
//! Errors: `bad_request`, `unknown_robot`, `not_mobile`, `offline`, `replayed`,
//! `unreachable` (the start or goal is blocked, or no path), `link` (a command could not be
//! sent).

use std::time::{Duration, Instant};

use kinematics::diff_drive::DiffDrive;
use meshlink::publish::TwistStream;
use planning::mobile::{closest_on_segment, plan_floor, Floor, PurePursuit};
use protocol::keys::{self, ParsedKey};
use protocol::messages::twin::{DriveReply, DriveRequest};
use protocol::{ErrorCode, RobotKind};
use zenoh::key_expr::KeyExpr;
use zenoh::Session;

use super::{encode_reply, error_reply, unknown_robot, ServiceReply};
use crate::mirror::Mirror;
use crate::services::plan::request;

/// The tracking loop's period.
const PERIOD: Duration = Duration::from_millis(50);
/// How long each twist holds on the robot.
const HOLD_S: f64 = 0.3;
/// The planner's grid, m.
const CELL_M: f64 = 0.05;
/// Margin added to the body radius when inflating the obstacles, m.
const MARGIN_M: f64 = 0.05;

/// A planned drive.
struct Route<'a> {
    robot: &'a str,
    floor: Floor,
    radius: f64,
    goal: (f64, f64),
    path: Vec<(f64, f64)>,
    tracker: PurePursuit,
    start: protocol::messages::telemetry::Pose2D,
    timeout_s: f64,
}

/// The drive service: the twin's session and mirror, the issuer of its commands.
#[derive(Debug, Clone)]
pub struct Driver {
    /// The twin's session (commands).
    pub session: Session,
    /// The mirror (the tracked pose).
    pub mirror: std::sync::Arc<Mirror>,
    /// Issuer in the command headers.
    pub issuer: String,
}

impl Driver {
    /// Answers one `twin/<robot>/drive` query (as long as the drive takes).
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
        let route = self.prepare(key_expr, payload)?;
        let robot = route.robot;
        let doc = self.track(route).await?;
        Ok(encode_reply(&keys::twin_drive(robot), &doc))
    }

    /// Checks the request and the robot, plans the path.
    fn prepare<'k>(
        &self,
        key_expr: &'k KeyExpr<'_>,
        payload: Option<&[u8]>,
    ) -> Result<Route<'k>, ServiceReply> {
        let robot = match keys::parse(key_expr.as_str()) {
            Some(ParsedKey::TwinService { robot, .. }) if !robot.contains('*') => robot,
            _ => {
                return Err(error_reply(
                    ErrorCode::BadRequest,
                    format!(
                        "`drive` answers for one robot: query twin/<robot>/drive, not {key_expr}"
                    ),
                ))
            }
        };
        let req: DriveRequest = request(payload, "{\"goal_m\":[8,8]}")?;
        let state = self
            .mirror
            .state(robot)
            .ok_or_else(|| unknown_robot(&self.mirror, robot))?;
        let Some(base) = state.kind.description().mobile_base.as_ref() else {
            return Err(error_reply(
                ErrorCode::NotMobile,
                format!(
                    "robot `{robot}` is a {}: it has no mobile base to drive",
                    state.kind
                ),
            ));
        };
        crate::execute::dispatchable(robot, &state)?;
        let (Some(p0), Some(_)) = (state.twin_pose, state.pose) else {
            return Err(error_reply(
                ErrorCode::Offline,
                format!("robot `{robot}` has no mirrored pose yet"),
            ));
        };
        let scene = planning::scene::default_placed(RobotKind::Jackal)
            .map_err(|e| error_reply(ErrorCode::Internal, e.to_string()))?;
        let floor = Floor::from_scene(&scene);
        let radius = base.body_radius_m;
        let goal = (req.goal_m[0], req.goal_m[1]);
        let path = plan_floor(&floor, (p0.x, p0.y), goal, radius + MARGIN_M, CELL_M)
            .map_err(|e| error_reply(ErrorCode::Unreachable, format!("robot `{robot}`: {e}")))?;
        let tracker = PurePursuit {
            lookahead_m: 0.5,
            speed_m_s: req.speed_m_s.unwrap_or(0.5),
            goal_tolerance_m: 0.05,
            drive: DiffDrive::jackal(),
        };
        Ok(Route {
            robot,
            floor,
            radius,
            goal,
            path,
            tracker,
            start: p0,
            timeout_s: req.timeout_s.unwrap_or(120.0),
        })
    }

    /// Tracks the route until the goal or the timeout: the reply.
    async fn track(&self, route: Route<'_>) -> Result<DriveReply, ServiceReply> {
        let Route {
            robot,
            floor,
            radius,
            goal,
            path,
            tracker,
            start: p0,
            timeout_s,
        } = route;
        // Opening the stream checks that the robot's controller listens (its first twist
        // stops the robot); each twist holds `HOLD_S`.
        let link =
            |e: meshlink::LinkError| error_reply(ErrorCode::Link, format!("robot `{robot}`: {e}"));
        let twists = TwistStream::open(
            &self.session,
            robot,
            &self.issuer,
            HOLD_S,
            Duration::from_secs(1),
        )
        .await
        .map_err(link)?;
        let start = Instant::now();
        let mut next = tokio::time::Instant::now();
        let (mut deviations, mut clearance, mut travelled) = (Vec::new(), f64::INFINITY, 0.0);
        let (mut last, mut completed, mut localisation_error) = (None, false, 0.0_f64);
        while start.elapsed().as_secs_f64() < timeout_s {
            // Steered on what the twin knows; measured on the robot's reference pose.
            let Some((pose, estimate)) = self
                .mirror
                .state(robot)
                .and_then(|s| s.pose.zip(s.twin_pose))
            else {
                break;
            };
            localisation_error =
                localisation_error.max((pose.x - estimate.x).hypot(pose.y - estimate.y));
            let prev = last.replace(pose).unwrap_or(pose);
            travelled += (pose.x - prev.x).hypot(pose.y - prev.y);
            let dev = path
                .windows(2)
                .map(|w| closest_on_segment((pose.x, pose.y), w[0], w[1]).1)
                .fold(f64::INFINITY, f64::min);
            deviations.push(dev);
            clearance = clearance.min(floor.clearance(pose.x, pose.y));
            let Some(t) = tracker.command(&path, estimate) else {
                completed = true;
                break;
            };
            twists.send(t.linear, t.angular).await.map_err(link)?;
            next += PERIOD;
            tokio::time::sleep_until(next).await;
        }
        twists.send(0.0, 0.0).await.map_err(link)?;
        let elapsed = start.elapsed().as_secs_f64().max(1e-9);
        let mean = deviations.iter().sum::<f64>() / deviations.len().max(1) as f64;
        let max = deviations.iter().copied().fold(0.0, f64::max);
        let doc = DriveReply {
            robot: robot.to_owned(),
            completed,
            path_m: path.iter().map(|p| [p.0, p.1]).collect(),
            duration_s: elapsed,
            final_distance_m: {
                let end = last.unwrap_or(p0);
                (end.x - goal.0).hypot(end.y - goal.1)
            },
            mean_lateral_deviation_m: mean,
            max_lateral_deviation_m: max,
            min_clearance_m: if clearance.is_finite() {
                clearance
            } else {
                0.0
            },
            robot_radius_m: radius,
            mean_speed_m_s: travelled / elapsed,
            max_localisation_error_m: localisation_error,
        };
        Ok(doc)
    }
}
