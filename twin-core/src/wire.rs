//! `twin/<robot>/wire`: the harness wiring task of seed 000 on a wiring robot.
//!
//! 1. The blueprint is parsed and every segment planned before anything moves
//!    (`planning::wiring`: route, gripper path, coordinated-rail IK, one trajectory per phase;
//!    the naive rail policies' figures next to ours). A bad or unreachable blueprint is refused
//!    naming the segment and the field (`bad_blueprint`).
//! 2. Each phase is rehearsed on the virtual robot against the blueprint's bench and pillars
//!    (the detailed meshes of the last three links and the gripper); the transfer to each
//!    segment's start is a joint move, planned with `RRTConnect` in the same world when the
//!    direct move is not free. A failed rehearsal stops the task before anything moves: the
//!    report (not completed) names the phase and the violation.
//! 3. Unless `rehearse_only`: per segment, the gripper opens, the robot moves to the pick-up,
//!    the gripper closes to the opening the deployed PSO-BP model picks for the cable's
//!    diameter (`twin/<robot>/clamp`: predicted current below the damage level; the
//!    over-current interlock stays armed), the cable is laid, the gripper opens and the robot
//!    rises. The measured motion gives seed 000's 1:1 check: the executed cable position's
//!    distance from the planned path (max, RMS).
//!
//! While it runs the task's progress goes to `twin/<robot>/task` and into the twin's state.

use std::sync::Arc;
use std::time::{Duration, Instant};

use kinematics::Chain;
use meshlink::publish::{put_matched, Traffic};
use parking_lot::Mutex;
use planning::collision::CollisionWorld;
use planning::rehearse::{rehearse, RehearsalOptions};
use planning::wiring::path::{deviation_mm, tcp_of, Phase};
use planning::wiring::timing::PhaseTrajectory;
use planning::wiring::{blueprint, ik::JointPath, plan_segment, SegmentPlan};
use protocol::keys;
use protocol::messages::analytics::ClampReply;
use protocol::messages::command::{CommandHeader, CommandKind, GripperCommand, JointTrajectory};
use protocol::messages::twin::TwinState;
use protocol::messages::wiring::{
    PolicyFigures, SegmentReport, TaskProgress, WireReport, WireRequest,
};
use protocol::RobotKind;
use zenoh::key_expr::KeyExpr;

use crate::execute::Executor;
use crate::services::plan::{arm_robot, request};
use crate::services::rehearse::control_rate;
use crate::services::{encode_reply, error_reply, ServiceReply};

/// Opening of the gripper while it is not holding a cable, %.
const OPEN_PCT: f64 = 100.0;
/// How long the gripper may take to reach a commanded opening, s.
const GRIPPER_TIMEOUT: Duration = Duration::from_secs(5);
/// Progress publication period.
const PROGRESS_PERIOD: Duration = Duration::from_millis(100);

/// The wiring service.
#[derive(Debug, Clone)]
pub struct Wiring {
    /// Dispatch and the twin's mirror.
    pub exec: Executor,
}

fn figures(p: &JointPath) -> PolicyFigures {
    PolicyFigures {
        policy: serde_json::to_value(p.policy)
            .ok()
            .and_then(|v| v.as_str().map(str::to_owned))
            .unwrap_or_default(),
        points: p.q.len(),
        interruptions: p.interruptions,
        interruption_rate: p.interruption_rate(),
        arm_displacement_rad: p.arm_displacement_rad,
        rail_displacement_m: p.rail_displacement_m,
        solve_ms: p.solve_ms,
    }
}

/// A segment's report before execution.
fn planned_report(seg: &blueprint::Segment, plan: &SegmentPlan) -> SegmentReport {
    let mut policies = vec![figures(&plan.ours)];
    policies.extend(plan.naive.iter().map(figures));
    SegmentReport {
        id: seg.id.clone(),
        cable_diameter_mm: seg.cable_diameter_mm,
        pillars: seg.route.len(),
        length_m: plan.path.route.length(),
        policies,
        planning_ms: plan.planning_ms,
        rehearsal_passed: false,
        rehearsal_violation: None,
        min_clearance_mm: None,
        opening_pct: None,
        predicted_current_ma: None,
        max_current_ma: None,
        duration_s: None,
        deviation_max_mm: None,
        deviation_rms_mm: None,
        completed: false,
        aborted: None,
    }
}

/// The transfer from `from` to `to`: `RRTConnect` in the blueprint's world (a direct move
/// when it is free), shortcut and timed within the joints' limits.
fn transfer(
    world: &CollisionWorld,
    id: &str,
    from: &[f64],
    to: &[f64],
) -> Result<JointTrajectory, String> {
    let planned = planning::plan::plan(
        world,
        RobotKind::Wiring7,
        from,
        &planning::plan::Goal::Joints(to.to_vec()),
        &planning::rrt::RrtOptions::default(),
    )
    .map_err(|e| e.to_string())?;
    let mut t = planned.trajectory;
    t.id = id.to_owned();
    Ok(t)
}

struct Progress {
    blueprint: String,
    segments: usize,
    started: Instant,
}

impl Progress {
    fn doc(
        &self,
        state: Option<&TwinState>,
        what: &str,
        index: usize,
        seg: &blueprint::Segment,
        phase: Option<Phase>,
        wraps_done: usize,
        fraction: f64,
        bp: &blueprint::Blueprint,
    ) -> TaskProgress {
        TaskProgress {
            blueprint: self.blueprint.clone(),
            state: what.to_owned(),
            segment: seg.id.clone(),
            segment_index: index,
            segments: self.segments,
            phase: phase.map(|p| {
                match p {
                    Phase::Approach => "approach",
                    Phase::Route => "route",
                    Phase::Retreat => "retreat",
                }
                .to_owned()
            }),
            pillar: seg
                .route
                .get(wraps_done)
                .filter(|_| phase == Some(Phase::Route))
                .map(|(_, p)| bp.pillars[*p].id.clone()),
            pillars_done: wraps_done,
            pillars: seg.route.len(),
            percent: 100.0 * (index as f64 + fraction.clamp(0.0, 1.0)) / self.segments as f64,
            elapsed_s: self.started.elapsed().as_secs_f64(),
            gripper_opening_pct: state
                .and_then(|s| s.gripper.as_ref())
                .map(|g| g.opening_pct),
            gripper_current_ma: state.and_then(|s| s.gripper.as_ref()).map(|g| g.current_ma),
            rail: state.and_then(|s| s.rail),
        }
    }
}

impl Wiring {
    /// Answers one `twin/<robot>/wire` query.
    pub async fn answer(&self, key_expr: &KeyExpr<'_>, payload: Option<&[u8]>) -> ServiceReply {
        match self.run(key_expr, payload).await {
            Ok(r) | Err(r) => r,
        }
    }

    async fn publish(&self, robot: &str, p: TaskProgress) {
        self.exec.mirror.set_task(robot, Some(p.clone()));
        if let Err(e) = put_matched(
            &self.exec.session,
            &keys::twin_task(robot),
            &p,
            Traffic::Event,
            Duration::ZERO,
        )
        .await
        {
            tracing::debug!("task progress: {e}");
        }
    }

    async fn run(
        &self,
        key_expr: &KeyExpr<'_>,
        payload: Option<&[u8]>,
    ) -> Result<ServiceReply, ServiceReply> {
        let t0 = Instant::now();
        let (robot, state) = arm_robot(&self.exec.mirror, key_expr, "wire")?;
        let robot = robot.to_owned();
        if state.kind != RobotKind::Wiring7 {
            return Err(error_reply(
                "not_a_wiring_robot",
                format!(
                    "robot `{robot}` is a {}; the wiring task needs a wiring7",
                    state.kind
                ),
            ));
        }
        let req: WireRequest = request(
            payload,
            "{\"blueprint_toml\":\"...\",\"rehearse_only\":false}",
        )?;
        let bp = blueprint::parse(&req.blueprint_toml)
            .map_err(|e| error_reply("bad_blueprint", e.to_string()))?;
        if !req.rehearse_only {
            if state.replayed {
                return Err(error_reply("replayed", format!("robot `{robot}` is a replay of a recording: nothing is sent to a replayed robot")));
            }
            if !state.online {
                return Err(error_reply(
                    "offline",
                    format!("robot `{robot}` is offline: nothing dispatched"),
                ));
            }
        }
        let progress = Progress {
            blueprint: bp.name.clone(),
            segments: bp.segments.len(),
            started: t0,
        };
        let world = CollisionWorld::new(RobotKind::Wiring7, &bp.scene())
            .map_err(|e| error_reply("internal", format!("collision world: {e}")))?;
        let nonce = protocol::time::now_ns();
        // 1-2: plan and rehearse every segment first.
        let mut plans = Vec::new();
        let mut reports = Vec::new();
        let mut q = state.joints.position.clone();
        let options = RehearsalOptions {
            control_rate_hz: control_rate(&state),
            model: self.exec.models.get(&robot),
            ..RehearsalOptions::default()
        };
        let d = RobotKind::Wiring7.description();
        for (i, seg) in bp.segments.iter().enumerate() {
            self.publish(
                &robot,
                progress.doc(Some(&state), "planning", i, seg, None, 0, 0.0, &bp),
            )
            .await;
            let prefix = format!("wire-{}-{}-{nonce}", bp.name, seg.id);
            let plan = tokio::task::block_in_place(|| plan_segment(&bp, seg, &q, &prefix))
                .map_err(|e| error_reply("bad_blueprint", e.to_string()))?;
            let mut report = planned_report(seg, &plan);
            let first = plan.phases[0].trajectory.points[0].positions.clone();
            let to_start = tokio::task::block_in_place(|| {
                transfer(&world, &format!("{prefix}-transfer"), &q, &first)
            })
            .map_err(|e| {
                error_reply(
                    "rehearsal_failed",
                    format!(
                        "segment {}: no collision-free move to its start: {e}",
                        seg.id
                    ),
                )
            })?;
            let mut trajectories = vec![(None, to_start)];
            trajectories.extend(
                plan.phases
                    .iter()
                    .map(|p: &PhaseTrajectory| (Some(p.phase), p.trajectory.clone())),
            );
            let mut from = q.clone();
            let mut min_clearance: Option<f64> = None;
            for (_, t) in &trajectories {
                let r = tokio::task::block_in_place(|| rehearse(&world, d, t, &from, &options));
                if let Some(c) = r.report.min_clearance_m {
                    min_clearance = Some(min_clearance.map_or(c, |m: f64| m.min(c)));
                }
                if !r.report.passed {
                    report.rehearsal_violation = Some(r.report.violation.as_ref().map_or_else(
                        || "failed".to_owned(),
                        |v| format!("{}: {}", t.id, v.message),
                    ));
                    reports.push(report);
                    let doc = WireReport {
                        robot: robot.clone(),
                        blueprint: bp.name.clone(),
                        rehearse_only: req.rehearse_only,
                        segments: reports,
                        completed: false,
                        duration_s: t0.elapsed().as_secs_f64(),
                    };
                    self.publish(
                        &robot,
                        progress.doc(Some(&state), "failed", i, seg, None, 0, 0.0, &bp),
                    )
                    .await;
                    // Nothing dispatched: the report says which phase and why.
                    return Ok(self.reply(&robot, doc));
                }
                from = t.points.last().map_or(from, |p| p.positions.clone());
            }
            report.rehearsal_passed = true;
            report.min_clearance_mm = min_clearance.map(|c| c * 1000.0);
            q = from;
            plans.push((plan, trajectories));
            reports.push(report);
        }
        if req.rehearse_only {
            let last = bp.segments.last().map(|s| {
                progress.doc(
                    Some(&state),
                    "done",
                    bp.segments.len() - 1,
                    s,
                    None,
                    s.route.len(),
                    1.0,
                    &bp,
                )
            });
            if let Some(p) = last {
                self.publish(&robot, p).await;
            }
            return Ok(self.reply(
                &robot,
                WireReport {
                    robot: robot.clone(),
                    blueprint: bp.name.clone(),
                    rehearse_only: true,
                    completed: true,
                    segments: reports,
                    duration_s: t0.elapsed().as_secs_f64(),
                },
            ));
        }
        // 3: execute.
        let chain =
            Chain::of(RobotKind::Wiring7).map_err(|e| error_reply("internal", e.to_string()))?;
        let mut completed = true;
        for (i, ((plan, trajectories), seg)) in plans.iter().zip(&bp.segments).enumerate() {
            let report = &mut reports[i];
            match self
                .lay(
                    &robot,
                    &bp,
                    i,
                    seg,
                    plan,
                    trajectories,
                    &progress,
                    &chain,
                    req.margin_ma,
                    report,
                )
                .await
            {
                Ok(()) => report.completed = true,
                Err(e) => {
                    report.aborted = Some(e);
                    completed = false;
                    let s = self.exec.mirror.state(&robot);
                    self.publish(
                        &robot,
                        progress.doc(s.as_ref(), "failed", i, seg, None, 0, 0.0, &bp),
                    )
                    .await;
                    break;
                }
            }
        }
        if completed {
            if let Some(seg) = bp.segments.last() {
                let s = self.exec.mirror.state(&robot);
                self.publish(
                    &robot,
                    progress.doc(
                        s.as_ref(),
                        "done",
                        bp.segments.len() - 1,
                        seg,
                        None,
                        seg.route.len(),
                        1.0,
                        &bp,
                    ),
                )
                .await;
            }
        }
        reports.truncate(
            reports
                .iter()
                .position(|r| !r.completed)
                .map_or(reports.len(), |k| k + 1),
        );
        Ok(self.reply(
            &robot,
            WireReport {
                robot: robot.clone(),
                blueprint: bp.name.clone(),
                rehearse_only: false,
                completed,
                segments: reports,
                duration_s: t0.elapsed().as_secs_f64(),
            },
        ))
    }

    fn reply(&self, robot: &str, doc: WireReport) -> ServiceReply {
        encode_reply(&keys::twin_wire(robot), &doc)
    }

    /// The gripper to `opening_pct` (with the cable's diameter when clamping), and wait until
    /// the mirror shows it commanded.
    async fn gripper(
        &self,
        robot: &str,
        opening_pct: f64,
        cable_mm: Option<f64>,
    ) -> Result<(), String> {
        let cmd = GripperCommand {
            header: CommandHeader::now(&self.exec.issuer),
            opening_pct,
            cable_diameter_mm: cable_mm,
        };
        put_matched(
            &self.exec.session,
            &keys::command(robot, CommandKind::Gripper),
            &cmd,
            Traffic::Command,
            Duration::from_secs(1),
        )
        .await
        .map_err(|e| format!("gripper command: {e}"))?;
        let deadline = Instant::now() + GRIPPER_TIMEOUT;
        loop {
            let g = self.exec.mirror.state(robot).and_then(|s| s.gripper);
            if let Some(g) = g {
                let settled = g
                    .commanded_pct
                    .is_some_and(|c| (c - opening_pct).abs() < 1e-6)
                    && (g.opening_pct - opening_pct).abs() < 0.5
                    || (cable_mm.is_some()
                        && g.gripping
                        && g.commanded_pct
                            .is_some_and(|c| (c - opening_pct).abs() < 1e-6));
                if settled {
                    tokio::time::sleep(Duration::from_millis(200)).await;
                    return Ok(());
                }
            }
            if Instant::now() > deadline {
                return Err(format!(
                    "the gripper did not reach {opening_pct} % within {} s",
                    GRIPPER_TIMEOUT.as_secs()
                ));
            }
            tokio::time::sleep(Duration::from_millis(20)).await;
        }
    }

    /// The opening the deployed model picks for `cable_mm` (the twin's clamp service).
    async fn clamp(
        &self,
        robot: &str,
        cable_mm: f64,
        margin_ma: Option<f64>,
    ) -> Result<ClampReply, String> {
        let mut sel = format!("{}?cable_diameter_mm={cable_mm}", keys::twin_clamp(robot));
        if let Some(m) = margin_ma {
            sel.push_str(&format!(";margin_ma={m}"));
        }
        meshlink::query::get_one::<ClampReply>(&self.exec.session, &sel, Duration::from_secs(3))
            .await
            .map_err(|e| format!("adaptive clamping: {e}"))
    }

    /// Lays one segment.
    #[allow(clippy::too_many_arguments)]
    async fn lay(
        &self,
        robot: &str,
        bp: &blueprint::Blueprint,
        index: usize,
        seg: &blueprint::Segment,
        plan: &SegmentPlan,
        trajectories: &[(Option<Phase>, JointTrajectory)],
        progress: &Progress,
        chain: &Chain,
        margin_ma: Option<f64>,
        report: &mut SegmentReport,
    ) -> Result<(), String> {
        let clamp = self.clamp(robot, seg.cable_diameter_mm, margin_ma).await?;
        report.opening_pct = Some(clamp.opening_pct);
        report.predicted_current_ma = Some(clamp.predicted_current_ma);
        let started = Instant::now();
        let max_current = Arc::new(Mutex::new(None::<f64>));
        for (phase, t) in trajectories {
            match phase {
                None => self.gripper(robot, OPEN_PCT, None).await?,
                Some(Phase::Route) => {
                    self.gripper(robot, clamp.opening_pct, Some(seg.cable_diameter_mm))
                        .await?
                }
                Some(Phase::Retreat) => self.gripper(robot, OPEN_PCT, None).await?,
                Some(Phase::Approach) => {}
            }
            // Progress (and the gripper's largest current while laying) while it runs.
            let pt = phase
                .and_then(|ph| plan.phases.iter().find(|p| p.phase == ph))
                .cloned();
            let watcher = {
                let me = self.clone();
                let robot = robot.to_owned();
                let seg = seg.clone();
                let bp = bp.clone();
                let p = Progress {
                    blueprint: progress.blueprint.clone(),
                    segments: progress.segments,
                    started: progress.started,
                };
                let path_len = plan.path.points.len();
                let points = plan.path.points.clone();
                let max_current = Arc::clone(&max_current);
                let phase = *phase;
                tokio::spawn(async move {
                    let t0 = Instant::now();
                    loop {
                        let s = me.exec.mirror.state(&robot);
                        let (done, k) = pt.as_ref().map_or((0, 0), |pt| {
                            let el = t0.elapsed().as_secs_f64() + pt.times_s[0];
                            let k = pt.first
                                + pt.times_s
                                    .iter()
                                    .take_while(|t| **t <= el)
                                    .count()
                                    .saturating_sub(1);
                            (points[k.min(path_len - 1)].wraps_done, k)
                        });
                        if phase == Some(Phase::Route) {
                            if let Some(c) = s
                                .as_ref()
                                .and_then(|s| s.gripper.as_ref())
                                .map(|g| g.current_ma)
                            {
                                let mut m = max_current.lock();
                                *m = Some(m.map_or(c, |x| x.max(c)));
                            }
                        }
                        let frac = k as f64 / path_len.max(1) as f64;
                        me.publish(
                            &robot,
                            p.doc(s.as_ref(), "executing", index, &seg, phase, done, frac, &bp),
                        )
                        .await;
                        tokio::time::sleep(PROGRESS_PERIOD).await;
                    }
                })
            };
            let result = self.exec.dispatch(robot, t.clone()).await;
            watcher.abort();
            let run = result.map_err(|r| match r {
                ServiceReply::Err(b) => {
                    protocol::decode::<protocol::messages::twin::ErrorReply>(&b).map_or_else(
                        |_| "dispatch failed".to_owned(),
                        |e| format!("{}: {}", e.code, e.message),
                    )
                }
                ServiceReply::Ok { .. } => "dispatch failed".to_owned(),
            })?;
            if !run.completed {
                return Err(format!(
                    "{}: {}",
                    t.id,
                    run.aborted.unwrap_or_else(|| "aborted".into())
                ));
            }
            if *phase == Some(Phase::Route) {
                let planned: Vec<[f64; 3]> = plan
                    .path
                    .points
                    .iter()
                    .filter(|p| p.phase == Phase::Route)
                    .map(|p| p.tcp)
                    .collect();
                let executed: Vec<[f64; 3]> = run
                    .joints
                    .iter()
                    .filter_map(|q| chain.fk(q).ok())
                    .map(|f| tcp_of(&f))
                    .collect();
                if let Some((max, rms)) = deviation_mm(&planned, &executed) {
                    report.deviation_max_mm = Some(max);
                    report.deviation_rms_mm = Some(rms);
                }
            }
        }
        report.max_current_ma = *max_current.lock();
        report.duration_s = Some(started.elapsed().as_secs_f64());
        Ok(())
    }
}
