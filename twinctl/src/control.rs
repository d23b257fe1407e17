//! `estop`, `move`, `twist`, `gripper`, `mode`, `fault`: commanding robots.
//!
//! Every command goes through the twin: the e-stop, twist, gripper, mode and fault commands
//! through its command services (`twin/<robot>/estop`, ...), which check them against the
//! mirrored robot and forward them; a move through `twin/<robot>/execute` with the
//! trajectory (rehearsed, dispatched and watched by the twin). On a secured mesh only
//! twin-core may put on `fleet/*/cmd/**`, so this is the operator's only path. `--direct`
//! puts the command straight on the robot's key instead (the twin's checks, rehearsal and
//! watch bypassed; logged as a warning and issued as `twinctl --direct`): for the
//! `maintenance` identity, the one that may, and for an e-stop when the twin is down.
//!
//! Every command subscribes to the robot's events and status before it is sent, so twinctl can
//! report what the controller did with it (accepted, completed, refused and why).

use std::time::{Duration, Instant};

use anyhow::{bail, Context};
use meshlink::publish::send_command;
use protocol::keys;
use protocol::messages::command::{
    CommandHeader, CommandKind, EStop, GripperCommand, JointTrajectory, ModeCommand, TwistCommand,
};
use protocol::messages::control::CommandReply;
use protocol::messages::telemetry::{ControllerMode, ControllerStatus, Event, Stream};
use protocol::messages::twin::{ExecuteReply, ExecuteRequest, PlanOptionsDoc};
use protocol::robots::JointType;
use protocol::{Command, Document, EventCode};
use zenoh::handlers::FifoChannelHandler;
use zenoh::pubsub::Subscriber;
use zenoh::sample::Sample;

use crate::inspect::one_state;
use crate::Ctx;

const ISSUER: &str = "twinctl";
/// The issuer of a command sent with `--direct`: the controller's events and the recordings
/// show that it bypassed the twin.
const DIRECT_ISSUER: &str = "twinctl --direct";

/// `--direct`, on every command.
#[derive(Debug, Clone, Copy, clap::Args)]
pub struct Direct {
    /// Put the command straight on the robot's key (`fleet/<robot>/cmd/...`) instead of
    /// through the twin: no check, rehearsal or interlock watch by the twin. On a secured mesh
    /// only the `maintenance` identity may (an e-stop with the twin down); logged.
    #[arg(long)]
    pub direct: bool,
}

impl Direct {
    /// The issuer to write in the command, warning that the twin is bypassed.
    fn issuer(self, what: &str, robot: &str) -> &'static str {
        if self.direct {
            Self::warn_direct(what, robot)
        } else {
            ISSUER
        }
    }

    /// Logs that `what` goes to `robot` bypassing the twin; the issuer that says so.
    pub fn warn_direct(what: &str, robot: &str) -> &'static str {
        tracing::warn!(
            robot,
            "direct {what} to {robot}: sent on fleet/{robot}/cmd/..., bypassing the twin's \
             checks, rehearsal and interlock watch"
        );
        DIRECT_ISSUER
    }
}

/// Calls the twin's command service of `robot` for `command` (`twin/<robot>/<command>`), with
/// selector `parameters`.
async fn via_twin<T: Document>(
    ctx: &Ctx,
    robot: &str,
    doc: &T,
    kind: CommandKind,
    parameters: &str,
    timeout: Duration,
) -> anyhow::Result<CommandReply> {
    let key = keys::twin_command(robot, kind);
    meshlink::query::wait_matched(&ctx.session, &key, ctx.timeout)
        .await
        .with_context(|| {
            format!(
                "no twin answers {key}; with the twin down, the maintenance identity sends it \
                 directly (--direct)"
            )
        })?;
    let selector = if parameters.is_empty() {
        key
    } else {
        format!("{key}?{parameters}")
    };
    Ok(meshlink::query::call(&ctx.session, &selector, doc, timeout).await?)
}

/// A subscription to one telemetry stream of one robot, decoded.
struct Watch<T> {
    sub: Subscriber<FifoChannelHandler<Sample>>,
    _doc: std::marker::PhantomData<T>,
}

impl<T: Document> Watch<T> {
    async fn new(ctx: &Ctx, robot: &str, stream: Stream) -> anyhow::Result<Self> {
        let sub = ctx
            .session
            .declare_subscriber(keys::telemetry(robot, stream))
            .await
            .map_err(|e| anyhow::anyhow!("subscribing to {robot}'s {stream}: {e}"))?;
        Ok(Self {
            sub,
            _doc: std::marker::PhantomData,
        })
    }

    /// The next document before `deadline`, or `None`.
    async fn next(&self, deadline: Instant) -> Option<T> {
        loop {
            let left = deadline.checked_duration_since(Instant::now())?;
            match tokio::time::timeout(left, self.sub.recv_async()).await {
                Ok(Ok(sample)) => {
                    if let Ok(doc) = protocol::decode::<T>(&sample.payload().to_bytes()) {
                        return Some(doc);
                    }
                }
                _ => return None,
            }
        }
    }
}

fn new_id() -> String {
    let millis = protocol::time::now_ns() / 1_000_000;
    format!("twinctl-{millis}-{:04x}", rand::random::<u16>())
}

/// `twinctl estop`
#[derive(Debug, clap::Args)]
pub struct EstopArgs {
    /// Robot id.
    robot: String,
    /// Release the e-stop instead of engaging it.
    #[arg(long)]
    release: bool,
    /// Reason, recorded by the controller.
    #[arg(long, default_value = "operator e-stop")]
    reason: String,
    #[command(flatten)]
    direct: Direct,
}

/// The longest confirmation wait the twin's e-stop service takes, ms.
const MAX_CONFIRM_MS: u128 = 60_000;

pub async fn estop(ctx: &Ctx, args: &EstopArgs) -> anyhow::Result<()> {
    keys::validate_robot_id(&args.robot)?;
    let what = if args.release { "release" } else { "e-stop" };
    let doc = EStop {
        header: CommandHeader::now(args.direct.issuer(what, &args.robot)),
        engage: !args.release,
        reason: args.reason.clone(),
    };
    let sent = Instant::now();
    let tick = if args.direct.direct {
        estop_direct(ctx, &args.robot, &doc).await?
    } else {
        // The twin sends it at the highest priority whether or not it knows the robot, and
        // answers when the controller confirms.
        let wait = ctx.timeout.as_millis().clamp(1, MAX_CONFIRM_MS);
        let reply = via_twin(
            ctx,
            &args.robot,
            &doc,
            CommandKind::Estop,
            &format!("timeout_ms={wait}"),
            ctx.timeout + Duration::from_secs(3),
        )
        .await
        .with_context(|| format!("{what} of `{}` through the twin", args.robot))?;
        reply.confirmed_tick.unwrap_or_default()
    };
    let ms = sent.elapsed().as_secs_f64() * 1e3;
    let what = if doc.engage { "engaged" } else { "released" };
    if ctx.json {
        println!(
            "{}",
            serde_json::json!({"robot": args.robot, "estop": doc.engage, "confirmed_tick": tick,
                "confirmed_after_ms": ms, "direct": args.direct.direct})
        );
    } else {
        println!(
            "e-stop {what} on {} (controller tick {tick}, confirmed after {ms:.1} ms)",
            args.robot
        );
    }
    Ok(())
}

/// Puts the e-stop on the robot's key and waits for its controller's confirmation; its tick.
async fn estop_direct(ctx: &Ctx, robot: &str, doc: &EStop) -> anyhow::Result<u64> {
    let status = Watch::<ControllerStatus>::new(ctx, robot, Stream::Status).await?;
    send_command(&ctx.session, robot, &doc.clone().into(), ctx.timeout).await?;
    let deadline = Instant::now() + ctx.timeout;
    while let Some(s) = status.next(deadline).await {
        if s.estop == doc.engage {
            return Ok(s.tick);
        }
    }
    bail!(
        "e-stop sent to `{robot}` but its controller did not confirm within {} ms; is the robot \
         online (and may this identity command it directly: maintenance only)?",
        ctx.timeout.as_millis()
    )
}

/// `twinctl move`
#[derive(Debug, clap::Args)]
pub struct MoveArgs {
    /// Robot id.
    robot: String,
    /// Joint goal, comma-separated, in the robot's joint order (rad, m for the rail).
    #[arg(
        long,
        value_delimiter = ',',
        allow_hyphen_values = true,
        required = true
    )]
    joints: Vec<f64>,
    /// Read revolute joint values in degrees.
    #[arg(long)]
    degrees: bool,
    /// Duration of the move, s (default: the jerk-limited straight move at half the velocity
    /// limits).
    #[arg(long)]
    duration_s: Option<f64>,
    /// Trajectory id (default: generated).
    #[arg(long)]
    id: Option<String>,
    /// Also check that the mirror shows the goal once the motion is over (through the twin
    /// the answer comes when the motion is over; with --direct, wait for it).
    #[arg(long)]
    wait: bool,
    #[command(flatten)]
    direct: Direct,
}

/// The shortest `twinctl move`, s (a move to where the robot is holds it this long).
const MIN_MOVE_S: f64 = 0.2;

pub async fn move_joints(ctx: &Ctx, args: &MoveArgs) -> anyhow::Result<()> {
    let state = one_state(ctx, &args.robot).await?;
    if !state.online {
        return Err(offline(&args.robot));
    }
    let description = state.kind.description();
    if description.is_mobile() {
        bail!(
            "`{}` is a {}: it moves with `twinctl twist`, not joint goals",
            args.robot,
            state.kind
        );
    }
    let goal = goal_from_args(args, &state)?;
    let minimum_duration_s = match args.duration_s {
        Some(d) if d > 0.0 && d.is_finite() => Some(d),
        Some(d) => bail!("--duration-s {d} must be positive"),
        None => None,
    };
    // A straight, jerk-limited move from the mirrored joints, at half the velocity limits
    // unless a duration is asked for.
    let mut limits = planning::jerk::Limits::of(description);
    if minimum_duration_s.is_none() {
        limits.velocity.iter_mut().for_each(|v| *v *= 0.5);
    }
    let timed = planning::jerk::straight_move(
        &state.joints.position,
        &goal,
        &limits,
        Some(minimum_duration_s.unwrap_or(MIN_MOVE_S)),
    )?;
    let duration_s = timed.last().map_or(0.0, |p| p.time_s);
    let id = args.id.clone().unwrap_or_else(new_id);
    let traj = JointTrajectory {
        header: CommandHeader::now(args.direct.issuer("move", &args.robot)),
        id: id.clone(),
        joint_names: description.joint_names(),
        points: planning::post::trajectory_points(&timed),
    };
    if !args.direct.direct {
        return move_via_twin(ctx, args, traj, duration_s, &goal).await;
    }
    let events = Watch::<Event>::new(ctx, &args.robot, Stream::Events).await?;
    send_command(&ctx.session, &args.robot, &traj.clone().into(), ctx.timeout).await?;
    let deadline = Instant::now() + ctx.timeout + Duration::from_secs_f64(duration_s + 10.0);
    let accept_deadline = Instant::now() + ctx.timeout;
    let mut accepted = false;
    loop {
        let limit = if accepted || args.wait {
            deadline
        } else {
            accept_deadline
        };
        let Some(e) = events.next(limit).await else {
            if accepted {
                return Err(crate::exit::TimedOut(format!(
                    "trajectory {id} was accepted but did not finish in time"
                ))
                .into());
            }
            return Err(crate::exit::TimedOut(format!(
                "`{}` did not acknowledge trajectory {id} within {} ms; is it online?",
                args.robot,
                ctx.timeout.as_millis()
            ))
            .into());
        };
        if e.subject.as_deref() != Some(id.as_str()) {
            continue;
        }
        match e.code {
            EventCode::TrajectoryAccepted => {
                accepted = true;
                if !args.wait {
                    report(ctx, &id, "accepted", &e.message);
                    return Ok(());
                }
            }
            EventCode::TrajectoryCompleted => break,
            EventCode::TrajectoryDuplicate => {
                report(ctx, &id, "duplicate", &e.message);
                return Ok(());
            }
            EventCode::TrajectoryAborted | EventCode::CommandRejected => {
                return Err(crate::exit::Refused(e.message).into())
            }
            _ => {}
        }
    }
    confirm_in_mirror(ctx, &args.robot, &id, &goal).await
}

/// `move` through the twin: the trajectory executed by `twin/<robot>/execute` as it is
/// (rehearsed on the virtual robot first, dispatched, watched), answered when it is over.
async fn move_via_twin(
    ctx: &Ctx,
    args: &MoveArgs,
    traj: JointTrajectory,
    duration_s: f64,
    goal: &[f64],
) -> anyhow::Result<()> {
    let id = traj.id.clone();
    let request = ExecuteRequest {
        goal: None,
        trajectory: Some(traj),
        force: false,
        options: PlanOptionsDoc::default(),
    };
    let timeout = ctx.timeout + Duration::from_secs_f64(duration_s + 15.0);
    let reply: anyhow::Result<ExecuteReply> =
        crate::service(ctx, &keys::twin_execute(&args.robot), &request, timeout).await;
    // A trajectory id the robot already executed is acknowledged, not executed again (the
    // dispatch is idempotent): that is the answer to a resent move.
    if let Err(e) = &reply {
        if let Some(meshlink::query::QueryError::Service(r)) =
            e.downcast_ref::<meshlink::query::QueryError>()
        {
            if r.code == protocol::ErrorCode::Duplicate {
                report(ctx, &id, "duplicate", &r.message);
                return Ok(());
            }
        }
    }
    let reply = reply.map_err(|e| match e.downcast_ref::<meshlink::query::QueryError>() {
        // The robot's refusal, as the controller said it.
        Some(meshlink::query::QueryError::Service(r))
            if r.code == protocol::ErrorCode::Rejected =>
        {
            crate::exit::Refused(r.message.clone()).into()
        }
        _ => e.context(format!("moving `{}` through the twin", args.robot)),
    })?;
    if !reply.completed {
        return Err(crate::exit::Refused(format!(
            "trajectory {id} did not complete: {}",
            reply.aborted.as_deref().unwrap_or("no reason given")
        ))
        .into());
    }
    if args.wait {
        return confirm_in_mirror(ctx, &args.robot, &id, goal).await;
    }
    report(
        ctx,
        &id,
        "completed",
        &format!(
            "trajectory {id} completed on {} (rehearsed and watched by the twin)",
            args.robot
        ),
    );
    Ok(())
}

/// The joint goal of `move`, in SI units, checked against the robot's limits.
fn goal_from_args(
    args: &MoveArgs,
    state: &protocol::messages::twin::TwinState,
) -> anyhow::Result<Vec<f64>> {
    let description = state.kind.description();
    let n = description.joints.len();
    if args.joints.len() != n {
        bail!(
            "`{}` is a {} with {n} joints ({}); --joints has {} values",
            args.robot,
            state.kind,
            description.joint_names().join(", "),
            args.joints.len()
        );
    }
    let mut goal = Vec::with_capacity(n);
    for (j, &v) in description.joints.iter().zip(&args.joints) {
        let v = if args.degrees && j.joint_type == JointType::Revolute {
            v.to_radians()
        } else {
            v
        };
        if !j.within_limits(v) {
            let unit = if j.joint_type == JointType::Prismatic {
                "m"
            } else {
                "rad"
            };
            bail!(
                "joint `{}` goal {v:.4} {unit} is outside its limits [{:.4}, {:.4}] {unit}",
                j.name,
                j.lower,
                j.upper
            );
        }
        goal.push(v);
    }
    Ok(goal)
}

/// Waits until the mirror shows `goal`: the twin must show the result, not just take the
/// controller's word for it.
async fn confirm_in_mirror(ctx: &Ctx, robot: &str, id: &str, goal: &[f64]) -> anyhow::Result<()> {
    let mut last_err = f64::INFINITY;
    let mirror_deadline = Instant::now() + ctx.timeout;
    while Instant::now() < mirror_deadline {
        let s = one_state(ctx, robot).await?;
        last_err = goal
            .iter()
            .zip(&s.joints.position)
            .map(|(g, q)| (g - q).abs())
            .fold(0.0, f64::max);
        if last_err < 2.0e-3 {
            if ctx.json {
                println!(
                    "{}",
                    serde_json::json!({"id": id, "result": "completed", "robot": robot,
                        "mirrored_position": s.joints.position, "max_error": last_err})
                );
            } else {
                println!(
                    "trajectory {id} completed; mirror of {robot} is at the goal (max joint error {last_err:.2e})"
                );
            }
            return Ok(());
        }
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
    bail!("trajectory {id} completed but the mirror is {last_err:.4} away from the goal")
}

fn report(ctx: &Ctx, id: &str, result: &str, message: &str) {
    if ctx.json {
        println!(
            "{}",
            serde_json::json!({"id": id, "result": result, "message": message})
        );
    } else {
        println!("{message}");
    }
}

/// The error of a command to a robot the twin mirrors as offline.
fn offline(robot: &str) -> anyhow::Error {
    crate::exit::Unreachable(format!(
        "`{robot}` is offline (its edge agent's liveliness token is gone); nothing was sent"
    ))
    .into()
}

/// Sends a command (through the twin's command service, or directly) and reports a refusal
/// the controller raises within `wait`.
async fn send_checked(
    ctx: &Ctx,
    robot: &str,
    command: Command,
    accepted_code: Option<EventCode>,
    direct: Direct,
) -> anyhow::Result<()> {
    keys::validate_robot_id(robot)?;
    // A recording twin subscribes to every command key, so Zenoh alone would find a
    // subscriber for an offline robot's commands: the twin's mirror says whether anyone
    // serves the robot.
    if !one_state(ctx, robot).await?.online {
        return Err(offline(robot));
    }
    let events = Watch::<Event>::new(ctx, robot, Stream::Events).await?;
    let kind = command.kind();
    if direct.direct {
        send_command(&ctx.session, robot, &command, ctx.timeout)
            .await
            .context("sending the command")?;
    } else {
        let forwarded = match &command {
            Command::Twist(d) => via_twin(ctx, robot, d, kind, "", ctx.timeout).await,
            Command::Gripper(d) => via_twin(ctx, robot, d, kind, "", ctx.timeout).await,
            Command::Mode(d) => via_twin(ctx, robot, d, kind, "", ctx.timeout).await,
            Command::Fault(d) => via_twin(ctx, robot, d, kind, "", ctx.timeout).await,
            Command::Estop(_) | Command::Trajectory(_) => {
                bail!("{kind} goes through `twinctl estop` or `twinctl move`")
            }
        };
        forwarded.with_context(|| format!("{kind} to `{robot}` through the twin"))?;
    }
    let deadline = Instant::now() + Duration::from_millis(300).min(ctx.timeout);
    while let Some(e) = events.next(deadline).await {
        if e.code == EventCode::CommandRejected {
            return Err(crate::exit::Refused(e.message).into());
        }
        if accepted_code.as_ref() == Some(&e.code) {
            report(ctx, "", "ok", &e.message);
            return Ok(());
        }
    }
    report(ctx, "", "sent", &format!("{kind} command sent to {robot}"));
    Ok(())
}

/// `twinctl twist`
#[derive(Debug, clap::Args)]
pub struct TwistArgs {
    /// Robot id.
    robot: String,
    /// Forward speed, m/s.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    linear: f64,
    /// Yaw rate, rad/s.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    angular: f64,
    /// How long the robot keeps this velocity, s.
    #[arg(long, default_value_t = 1.0)]
    duration_s: f64,
    #[command(flatten)]
    direct: Direct,
}

pub async fn twist(ctx: &Ctx, args: &TwistArgs) -> anyhow::Result<()> {
    let doc = TwistCommand {
        header: CommandHeader::now(args.direct.issuer("twist", &args.robot)),
        linear: args.linear,
        angular: args.angular,
        timeout_s: args.duration_s,
    };
    doc.validate().map_err(|e| anyhow::anyhow!(e))?;
    send_checked(ctx, &args.robot, doc.into(), None, args.direct).await
}

/// `twinctl gripper`
#[derive(Debug, clap::Args)]
pub struct GripperArgs {
    /// Robot id.
    robot: String,
    /// Target opening, % of the stroke.
    #[arg(long)]
    opening_pct: f64,
    /// Diameter of the cable between the jaws, mm.
    #[arg(long)]
    cable_mm: Option<f64>,
    #[command(flatten)]
    direct: Direct,
}

pub async fn gripper(ctx: &Ctx, args: &GripperArgs) -> anyhow::Result<()> {
    let doc = GripperCommand {
        header: CommandHeader::now(args.direct.issuer("gripper command", &args.robot)),
        opening_pct: args.opening_pct,
        cable_diameter_mm: args.cable_mm,
    };
    doc.validate().map_err(|e| anyhow::anyhow!(e))?;
    send_checked(ctx, &args.robot, doc.into(), None, args.direct).await
}

/// `twinctl mode`
#[derive(Debug, clap::Args)]
pub struct ModeArgs {
    /// Robot id.
    robot: String,
    /// The controller mode.
    #[arg(value_parser = meshlink::args::choices(["auto", "manual"], parse_mode))]
    mode: ControllerMode,
    #[command(flatten)]
    direct: Direct,
}

fn parse_mode(s: &str) -> Result<ControllerMode, String> {
    match s {
        "auto" => Ok(ControllerMode::Auto),
        "manual" => Ok(ControllerMode::Manual),
        _ => Err(format!("mode `{s}` is not auto or manual")),
    }
}

pub async fn mode(ctx: &Ctx, args: &ModeArgs) -> anyhow::Result<()> {
    let state = one_state(ctx, &args.robot).await?;
    if state.status.as_ref().is_some_and(|s| s.mode == args.mode) {
        report(
            ctx,
            "",
            "unchanged",
            &format!("{} is already in {} mode", args.robot, args.mode),
        );
        return Ok(());
    }
    let doc = ModeCommand {
        header: CommandHeader::now(args.direct.issuer("mode command", &args.robot)),
        mode: args.mode,
    };
    send_checked(
        ctx,
        &args.robot,
        doc.into(),
        Some(EventCode::ModeChanged),
        args.direct,
    )
    .await
}

/// `twinctl fault`
#[derive(Debug, clap::Args)]
pub struct FaultArgs {
    /// Robot id (an emulated jackal, or an emulated arm with --joint).
    robot: String,
    /// Fault: a drive fault of a jackal, F0 (clear), F1 bearing wear, F2 broken gear tooth, F3
    /// open motor phase, F4 tyre pressure loss, F5 encoder signal loss; or, with --joint, a
    /// fault of an arm joint: stall, `encoder_loss`, clear.
    #[arg(value_parser = meshlink::args::choices(
        ["F0", "F1", "F2", "F3", "F4", "F5", "stall", "encoder_loss", "clear"],
        parse_fault
    ))]
    fault: FaultArg,
    /// The arm joint of a joint fault (its name in the robot's description).
    #[arg(long)]
    joint: Option<String>,
    /// Severity, 0..=1 (0.1 incipient, 1 fully developed).
    #[arg(long, default_value_t = 1.0)]
    severity: f64,
    /// Also set the bench condition: payload carried, kg (with `--slope-deg`; default 0).
    #[arg(long)]
    payload_kg: Option<f64>,
    /// Also set the bench condition: ground slope, degrees (with `--payload-kg`; default 0).
    #[arg(long)]
    slope_deg: Option<f64>,
    #[command(flatten)]
    direct: Direct,
}

/// A fault on the command line: a drive fault or a joint fault's kind.
#[derive(Debug, Clone, Copy)]
pub enum FaultArg {
    /// A jackal's drive fault.
    Drive(protocol::messages::command::DriveFault),
    /// An arm joint's fault (with --joint).
    Joint(protocol::messages::command::JointFaultKind),
}

fn parse_fault(s: &str) -> Result<FaultArg, String> {
    use protocol::messages::command::{DriveFault, JointFaultKind};
    DriveFault::ALL
        .into_iter()
        .find(|f| format!("{f:?}").eq_ignore_ascii_case(s))
        .map(FaultArg::Drive)
        .or_else(|| {
            JointFaultKind::ALL
                .into_iter()
                .find(|k| k.as_str() == s)
                .map(FaultArg::Joint)
        })
        .ok_or_else(|| {
            format!(
                "unknown fault `{s}`; known: F0, F1, F2, F3, F4, F5, stall, encoder_loss, clear"
            )
        })
}

pub async fn fault(ctx: &Ctx, args: &FaultArgs) -> anyhow::Result<()> {
    use protocol::messages::command::{DriveFault, JointFault};
    let (fault, joint) = match (args.fault, &args.joint) {
        (FaultArg::Drive(f), None) => (f, None),
        (FaultArg::Joint(kind), Some(j)) => (
            DriveFault::F0,
            Some(JointFault {
                joint: j.clone(),
                kind,
            }),
        ),
        (FaultArg::Joint(k), None) => {
            anyhow::bail!("a joint fault ({}) needs --joint <name>", k.as_str())
        }
        (FaultArg::Drive(f), Some(_)) => {
            anyhow::bail!("{f:?} is a drive fault: --joint goes with stall, encoder_loss or clear")
        }
    };
    let doc = protocol::messages::command::FaultCommand {
        header: CommandHeader::now(args.direct.issuer("fault command", &args.robot)),
        fault,
        joint,
        severity: args.severity,
        condition: (args.payload_kg.is_some() || args.slope_deg.is_some()).then(|| {
            protocol::messages::command::BenchCondition {
                payload_kg: args.payload_kg.unwrap_or(0.0),
                slope_deg: args.slope_deg.unwrap_or(0.0),
            }
        }),
        episode: None,
    };
    doc.validate().map_err(|e| anyhow::anyhow!(e))?;
    send_checked(ctx, &args.robot, doc.into(), None, args.direct).await
}
