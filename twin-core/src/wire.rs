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

use protocol::ErrorCode;
use std::sync::Arc;
use std::time::{Duration, Instant};

use kinematics::Chain;
use meshlink::publish::{send_command, Traffic, TypedPublisher};
use parking_lot::Mutex;
use planning::collision::CollisionWorld;
use planning::rehearse::{rehearse, RehearsalOptions};
use planning::spheres::{SphereParams, SphereWorld};
use planning::wiring::path::{deviation_mm, tcp_of, Phase};
use planning::wiring::timing::PhaseTrajectory;
use planning::wiring::{blueprint, ik::JointPath, plan_segment, SegmentPlan};
use protocol::keys;
use protocol::messages::analytics::ClampReply;
use protocol::messages::command::{CommandHeader, GripperCommand, JointTrajectory};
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

#[cfg(test)]
#[path = "wire_tests.rs"]
mod tests;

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
    /// Whether the twin's interlocks run: a task that clamps cables is only dispatched with
    /// the over-current e-stop armed (`twin-core --no-interlocks` allows rehearsals only).
    pub interlocks: bool,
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
    world: &SphereWorld,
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
    id.clone_into(&mut t.id);
    Ok(t)
}

/// Where a task is, for its progress documents.
#[derive(Debug, Clone, Copy)]
struct At<'a> {
    state: &'a str,
    index: usize,
    phase: Option<Phase>,
    wraps_done: usize,
    fraction: f64,
}

impl<'a> At<'a> {
    /// `state` at segment `index`, outside any phase.
    fn segment(state: &'a str, index: usize) -> Self {
        Self {
            state,
            index,
            phase: None,
            wraps_done: 0,
            fraction: 0.0,
        }
    }
}

/// One running task: its robot, blueprint and start.
#[derive(Debug, Clone)]
struct Task {
    robot: String,
    bp: Arc<blueprint::Blueprint>,
    started: Instant,
}

impl Task {
    fn doc(&self, mirrored: Option<&TwinState>, at: At<'_>) -> TaskProgress {
        let seg = &self.bp.segments[at.index.min(self.bp.segments.len() - 1)];
        let n = self.bp.segments.len();
        TaskProgress {
            blueprint: self.bp.name.clone(),
            state: at.state.to_owned(),
            segment: seg.id.clone(),
            segment_index: at.index,
            segments: n,
            phase: at.phase.map(|p| p.name().to_owned()),
            pillar: seg
                .route
                .get(at.wraps_done)
                .filter(|_| at.phase == Some(Phase::Route))
                .map(|(_, p)| self.bp.pillars[*p].id.clone()),
            pillars_done: at.wraps_done,
            pillars: seg.route.len(),
            percent: 100.0 * (at.index as f64 + at.fraction.clamp(0.0, 1.0)) / n as f64,
            elapsed_s: self.started.elapsed().as_secs_f64(),
            gripper_opening_pct: mirrored
                .and_then(|s| s.gripper.as_ref())
                .map(|g| g.opening_pct),
            gripper_current_ma: mirrored
                .and_then(|s| s.gripper.as_ref())
                .map(|g| g.current_ma),
            rail: mirrored.and_then(|s| s.rail),
        }
    }

    fn report(
        &self,
        rehearse_only: bool,
        completed: bool,
        segments: Vec<SegmentReport>,
    ) -> ServiceReply {
        let doc = WireReport {
            robot: self.robot.clone(),
            blueprint: self.bp.name.clone(),
            rehearse_only,
            segments,
            completed,
            duration_s: self.started.elapsed().as_secs_f64(),
        };
        encode_reply(&keys::twin_wire(&self.robot), &doc)
    }
}

/// A segment ready to lay: its plan and its trajectories (the transfer first, `None`).
type Ready = (SegmentPlan, Vec<(Option<Phase>, JointTrajectory)>);

impl Wiring {
    /// Answers one `twin/<robot>/wire` query.
    pub async fn answer(&self, key_expr: &KeyExpr<'_>, payload: Option<&[u8]>) -> ServiceReply {
        match self.run(key_expr, payload).await {
            Ok(r) | Err(r) => r,
        }
    }

    async fn publish(&self, task: &Task, at: At<'_>) {
        let p = task.doc(self.exec.mirror.state(&task.robot).as_ref(), at);
        self.exec.mirror.set_task(&task.robot, Some(p.clone()));
        self.exec.learned.keep_task(&task.robot, &p).await;
        let publisher = TypedPublisher::declare(
            &self.exec.session,
            keys::twin_task(&task.robot),
            Traffic::Event,
        )
        .await;
        if let Err(e) = match publisher {
            Ok(publisher) => publisher.put(&p).await,
            Err(e) => Err(e),
        } {
            tracing::debug!("task progress: {e}");
        }
    }

    async fn run(
        &self,
        key_expr: &KeyExpr<'_>,
        payload: Option<&[u8]>,
    ) -> Result<ServiceReply, ServiceReply> {
        let started = Instant::now();
        let (robot, state) = arm_robot(&self.exec.mirror, key_expr, "wire")?;
        let robot = robot.to_owned();
        if state.kind != RobotKind::Wiring7 {
            return Err(error_reply(
                ErrorCode::NotAWiringRobot,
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
            .map_err(|e| error_reply(ErrorCode::BadBlueprint, e.to_string()))?;
        if !req.rehearse_only {
            crate::execute::dispatchable(&robot, &state)?;
            if !self.interlocks {
                return Err(error_reply(
                    ErrorCode::InterlocksOff,
                    format!("twin-core runs with --no-interlocks: the wiring task clamps cables and is dispatched only with the over-current e-stop armed; nothing sent to `{robot}` (rehearse_only still works)"),
                ));
            }
        }
        let task = Task {
            robot,
            bp: Arc::new(bp),
            started,
        };
        let (ready, mut reports) = match self.prepare(&task, &state).await? {
            Ok(r) => r,
            Err(reports) => return Ok(task.report(req.rehearse_only, false, reports)),
        };
        let last = task.bp.segments.len() - 1;
        let done = At {
            state: "done",
            index: last,
            phase: None,
            wraps_done: task.bp.segments[last].route.len(),
            fraction: 1.0,
        };
        if req.rehearse_only {
            self.publish(&task, done).await;
            return Ok(task.report(true, true, reports));
        }
        let chain = Chain::of(RobotKind::Wiring7)
            .map_err(|e| error_reply(ErrorCode::Internal, e.to_string()))?;
        for (i, r) in ready.iter().enumerate() {
            match self
                .lay(&task, i, r, &chain, req.margin_ma, &mut reports[i])
                .await
            {
                Ok(()) => reports[i].completed = true,
                Err(e) => {
                    reports[i].aborted = Some(e);
                    reports.truncate(i + 1);
                    self.publish(&task, At::segment("failed", i)).await;
                    return Ok(task.report(false, false, reports));
                }
            }
        }
        self.publish(&task, done).await;
        Ok(task.report(false, true, reports))
    }

    /// Plans every segment and rehearses every phase (and the transfer to each segment's
    /// start) against the blueprint's bench and pillars. `Ok(Err(reports))` when a rehearsal
    /// fails: nothing is dispatched.
    async fn prepare(
        &self,
        task: &Task,
        state: &TwinState,
    ) -> Result<Result<(Vec<Ready>, Vec<SegmentReport>), Vec<SegmentReport>>, ServiceReply> {
        let bp = &task.bp;
        let world = CollisionWorld::new(RobotKind::Wiring7, &bp.scene())
            .map_err(|e| error_reply(ErrorCode::Internal, format!("collision world: {e}")))?;
        let fast = SphereWorld::new(world.clone(), SphereParams::default())
            .map_err(|e| error_reply(ErrorCode::Internal, format!("sphere model: {e}")))?;
        let options = RehearsalOptions {
            control_rate_hz: control_rate(state),
            model: self.exec.models.get(&task.robot),
            ..RehearsalOptions::default()
        };
        let d = RobotKind::Wiring7.description();
        let nonce = protocol::time::now_ns();
        let (mut ready, mut reports) = (Vec::new(), Vec::new());
        let mut q = state.joints.position.clone();
        for (i, seg) in bp.segments.iter().enumerate() {
            self.publish(task, At::segment("planning", i)).await;
            let prefix = format!("wire-{}-{}-{nonce}", bp.name, seg.id);
            let plan = tokio::task::block_in_place(|| plan_segment(bp, seg, &q, &prefix))
                .map_err(|e| error_reply(ErrorCode::BadBlueprint, e.to_string()))?;
            let mut report = planned_report(seg, &plan);
            let first = plan.phases[0].trajectory.points[0].positions.clone();
            let to_start = tokio::task::block_in_place(|| {
                transfer(&fast, &format!("{prefix}-transfer"), &q, &first)
            })
            .map_err(|e| {
                error_reply(
                    ErrorCode::Unreachable,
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
            self.publish(task, At::segment("rehearsing", i)).await;
            let mut from = q.clone();
            let mut min_clearance: Option<f64> = None;
            for (_, t) in &trajectories {
                let r = tokio::task::block_in_place(|| rehearse(&world, d, t, &from, &options));
                if let Some(c) = r.report.min_clearance_m {
                    min_clearance = Some(min_clearance.map_or(c, |m: f64| m.min(c)));
                }
                if !r.report.passed {
                    report.rehearsal_violation = Some(r.report.violation.as_ref().map_or_else(
                        || format!("{}: failed", t.id),
                        |v| format!("{}: {}", t.id, v.message),
                    ));
                    reports.push(report);
                    self.publish(task, At::segment("failed", i)).await;
                    return Ok(Err(reports));
                }
                from = t.points.last().map_or(from, |p| p.positions.clone());
            }
            report.rehearsal_passed = true;
            report.min_clearance_mm = min_clearance.map(|c| c * 1000.0);
            q = from;
            ready.push((plan, trajectories));
            reports.push(report);
        }
        Ok(Ok((ready, reports)))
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
        send_command(
            &self.exec.session,
            robot,
            &cmd.into(),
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
        let sel = match margin_ma {
            Some(m) => format!(
                "{}?cable_diameter_mm={cable_mm};margin_ma={m}",
                keys::twin_clamp(robot)
            ),
            None => format!("{}?cable_diameter_mm={cable_mm}", keys::twin_clamp(robot)),
        };
        meshlink::query::get_one::<ClampReply>(&self.exec.session, &sel, Duration::from_secs(3))
            .await
            .map_err(|e| format!("adaptive clamping: {e}"))
    }

    /// Follows a phase while it runs: progress every [`PROGRESS_PERIOD`], and the gripper's
    /// largest current while the cable is laid.
    fn watch(
        &self,
        task: &Task,
        index: usize,
        plan: &SegmentPlan,
        phase: Option<Phase>,
        max_current: &Arc<Mutex<Option<f64>>>,
    ) -> tokio::task::JoinHandle<()> {
        let me = self.clone();
        let task = task.clone();
        let pt = phase
            .and_then(|ph| plan.phases.iter().find(|p| p.phase == ph))
            .cloned();
        let wraps: Vec<usize> = plan.path.points.iter().map(|p| p.wraps_done).collect();
        let max_current = Arc::clone(max_current);
        tokio::spawn(async move {
            let t0 = Instant::now();
            loop {
                let (wraps_done, k) = pt.as_ref().map_or((0, 0), |pt| {
                    let el = pt.times_s[0] + t0.elapsed().as_secs_f64();
                    let k = pt.first
                        + pt.times_s
                            .iter()
                            .take_while(|t| **t <= el)
                            .count()
                            .saturating_sub(1);
                    let k = k.min(wraps.len() - 1);
                    (wraps[k], k)
                });
                if phase == Some(Phase::Route) {
                    if let Some(c) = me
                        .exec
                        .mirror
                        .state(&task.robot)
                        .and_then(|s| s.gripper)
                        .map(|g| g.current_ma)
                    {
                        let mut m = max_current.lock();
                        *m = Some(m.map_or(c, |x| x.max(c)));
                    }
                }
                let fraction = k as f64 / wraps.len().max(1) as f64;
                me.publish(
                    &task,
                    At {
                        state: "executing",
                        index,
                        phase,
                        wraps_done,
                        fraction,
                    },
                )
                .await;
                tokio::time::sleep(PROGRESS_PERIOD).await;
            }
        })
    }

    /// Lays segment `index`: gripper open, transfer and approach, clamp, lay, release,
    /// retreat; fills the report's execution figures.
    async fn lay(
        &self,
        task: &Task,
        index: usize,
        (plan, trajectories): &Ready,
        chain: &Chain,
        margin_ma: Option<f64>,
        report: &mut SegmentReport,
    ) -> Result<(), String> {
        let seg = &task.bp.segments[index];
        let robot = task.robot.as_str();
        let clamp = self.clamp(robot, seg.cable_diameter_mm, margin_ma).await?;
        report.opening_pct = Some(clamp.opening_pct);
        report.predicted_current_ma = Some(clamp.predicted_current_ma);
        let started = Instant::now();
        let max_current = Arc::new(Mutex::new(None::<f64>));
        for (phase, t) in trajectories {
            match phase {
                None | Some(Phase::Retreat) => self.gripper(robot, OPEN_PCT, None).await?,
                Some(Phase::Route) => {
                    self.gripper(robot, clamp.opening_pct, Some(seg.cable_diameter_mm))
                        .await?;
                }
                Some(Phase::Approach) => {}
            }
            let watcher = self.watch(task, index, plan, *phase, &max_current);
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
