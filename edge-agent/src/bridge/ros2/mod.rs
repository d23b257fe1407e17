//! A ROS 2 robot joins the mesh (`edge-agent --source ros2 --mapping <file>`): its
//! `joint_states` (and a mobile robot's `odom`) become the telemetry an emulated robot of its
//! kind publishes, on the same keys; its liveliness token is held only while those topics
//! are alive (each heard within the mapping's `stale_s`); the twin's commands go out to its
//! topics: twists to `cmd_vel` (sent again every 100 ms while the twist holds, as ROS 2
//! bases expect a stream; when its hold time runs out the bridge sends a zero twist), trajectories to `joint_trajectory`. An e-stop is latched by the bridge:
//! it sends a zero twist and refuses motion until released (a ROS 2 robot has no standard
//! e-stop topic; the robot's own e-stop stays its own). A bridged robot reports no motor
//! currents or voltages (ROS 2 has no standard message for them: they are 0). A topic reports
//! no result (`FollowJointTrajectory`'s action is not bridged), so the bridge judges a
//! trajectory by the robot's `joint_states`: `trajectory.completed` once every joint is
//! within [`GOAL_TOLERANCE_RAD`] of the last point, `trajectory.aborted` when that has not
//! happened [`GOAL_GRACE`] after the trajectory's duration.

pub mod mapping;

use std::future::Future;
use std::time::{Duration, Instant};

use futures::StreamExt;
use meshlink::{LinkError, TypedPublisher};
use protocol::keys;
use protocol::messages::telemetry::{
    ControllerMode, ControllerStatus, DriveState, Event, Header, JointState, MotorState, Pose2D,
    Severity, Stream, Twist,
};
use protocol::{Command, EventCode, PerStream};
use ros2_gateway::dds::{self, RosNode};
use ros2_gateway::msgs;
use tokio::sync::mpsc;
use zenoh::Session;

pub use mapping::{parse, Ros2Mapping};

use super::run::BridgeError;

/// How often the bridge publishes the robot's status and checks its topics.
const STATUS_PERIOD: Duration = Duration::from_millis(100);
/// A bridged robot's control tick is a millisecond of its `joint_states` stamps (the
/// bridge's clock for unstamped ones) since the first: the twin integrates wheel speeds
/// over ticks at this rate.
const TICK_HZ: f64 = 1000.0;
/// A bridged trajectory is complete when every joint is this close to its last point, rad
/// (m for a prismatic joint).
pub const GOAL_TOLERANCE_RAD: f64 = 0.01;
/// How long after its duration a bridged trajectory may take to reach its goal.
pub const GOAL_GRACE: Duration = Duration::from_secs(5);

/// Runs the bridge of `m` until `shutdown` resolves.
///
/// # Errors
/// DDS could not start, or Zenoh declarations failed.
pub async fn run(
    m: Ros2Mapping,
    zenoh: &meshlink::ZenohArgs,
    shutdown: impl Future<Output = ()>,
) -> Result<(), BridgeError> {
    let session = meshlink::open_session(zenoh).await?;
    let result = run_on(&session, m, shutdown).await;
    if let Err(e) = session.close().await {
        tracing::warn!("closing the zenoh session: {e}");
    }
    result
}

/// The robot's Zenoh side.
struct Out {
    joints: TypedPublisher<JointState>,
    drive: Option<TypedPublisher<DriveState>>,
    status: TypedPublisher<ControllerStatus>,
    events: TypedPublisher<Event>,
    seqs: PerStream<u64>,
}

/// What the bridge knows of the robot.
struct Robot {
    m: Ros2Mapping,
    names: Vec<String>,
    joints_heard: Option<Instant>,
    odom_heard: Option<Instant>,
    /// The newest wheel joints (mobile robots: speeds and positions by motor).
    wheels: Vec<(f64, f64)>,
    estop: Option<String>,
    mode: ControllerMode,
    tick: u64,
    /// The first `joint_states` stamp, ns (ticks count from it).
    first_stamp_ns: Option<u64>,
    /// The twist in effect and until when: ROS 2 bases expect `cmd_vel` as a stream (their
    /// own timeouts are a fraction of a second), so it is sent again every status period.
    twist: Option<(msgs::Twist, Instant)>,
    malformed: u64,
    missing_joints_said: bool,
    /// The trajectory sent and not yet judged: id, goal (the description's joint order),
    /// deadline.
    active: Option<(String, Vec<f64>, Instant)>,
}

impl Robot {
    fn header(&self, out: &mut Out, stream: Stream) -> Header {
        let seq = out.seqs[stream];
        out.seqs[stream] += 1;
        Header {
            robot: self.m.robot.clone(),
            kind: self.m.kind,
            seq,
            tick: self.tick,
            stamp_ns: protocol::time::now_ns(),
        }
    }

    fn alive(&self, now: Instant) -> bool {
        let fresh = |t: Option<Instant>| {
            t.is_some_and(|t| now.duration_since(t).as_secs_f64() <= self.m.stale_s)
        };
        fresh(self.joints_heard) && (self.m.topics.odom.is_none() || fresh(self.odom_heard))
    }
}

/// The robot's ROS 2 side: the node and its subscriptions and publishers.
struct Endpoints {
    _node: RosNode,
    js_sub: ros2_client::Subscription<msgs::JointState>,
    odom_sub: Option<ros2_client::Subscription<msgs::Odometry>>,
    cmd_vel: Option<ros2_client::Publisher<msgs::Twist>>,
    trajectory: Option<ros2_client::Publisher<msgs::JointTrajectory>>,
}

fn endpoints(m: &Ros2Mapping) -> Result<Endpoints, BridgeError> {
    let token = ros2_gateway::names::namespace(&m.robot).unwrap_or_else(|_| "robot".into());
    let mut node = RosNode::start(&m.dds, &format!("twinmesh_edge_{token}"))
        .map_err(|e| BridgeError::Ros2(e.to_string()))?;
    let t = &m.topics;
    let dds_err = |e: ros2_gateway::dds::DdsError| BridgeError::Ros2(e.to_string());
    let js_sub = node
        .subscription::<msgs::JointState>(&t.joint_states.0, &t.joint_states.1, &dds::state_qos())
        .map_err(dds_err)?;
    let odom_sub = match &t.odom {
        Some((ns, n)) => Some(
            node.subscription::<msgs::Odometry>(ns, n, &dds::state_qos())
                .map_err(dds_err)?,
        ),
        None => None,
    };
    let cmd_vel = match &t.cmd_vel {
        Some((ns, n)) => Some(
            node.publisher::<msgs::Twist>(ns, n, &dds::state_qos())
                .map_err(dds_err)?,
        ),
        None => None,
    };
    let trajectory = match &t.joint_trajectory {
        Some((ns, n)) => Some(
            node.publisher::<msgs::JointTrajectory>(ns, n, &dds::state_qos())
                .map_err(dds_err)?,
        ),
        None => None,
    };
    Ok(Endpoints {
        _node: node,
        js_sub,
        odom_sub,
        cmd_vel,
        trajectory,
    })
}

async fn publishers(session: &Session, m: &Ros2Mapping) -> Result<Out, BridgeError> {
    Ok(Out {
        joints: TypedPublisher::telemetry(session, &m.robot, 0).await?,
        drive: if m.kind.description().is_mobile() {
            Some(TypedPublisher::telemetry(session, &m.robot, 0).await?)
        } else {
            None
        },
        status: TypedPublisher::telemetry(session, &m.robot, 0).await?,
        events: TypedPublisher::telemetry(session, &m.robot, 0).await?,
        seqs: PerStream::default(),
    })
}

/// Runs the bridge of `m` on `session` until `shutdown` resolves.
///
/// # Errors
/// DDS could not start, or Zenoh declarations failed.
pub async fn run_on(
    session: &Session,
    m: Ros2Mapping,
    shutdown: impl Future<Output = ()>,
) -> Result<(), BridgeError> {
    let Endpoints {
        _node,
        js_sub,
        odom_sub,
        cmd_vel,
        trajectory,
    } = endpoints(&m)?;
    let mut out = publishers(session, &m).await?;
    let (tx, mut commands) = mpsc::channel::<Result<Command, String>>(256);
    let commands_key = keys::commands_of(&m.robot);
    let _subscriber = session
        .declare_subscriber(commands_key.clone())
        .callback(move |s| {
            let c = Command::decode_sample(s.key_expr().as_str(), &s.payload().to_bytes())
                .map_err(|e| e.rejection());
            if tx.try_send(c).is_err() {
                tracing::warn!(key = %s.key_expr(), "ros2 bridge: command queue full, command dropped");
            }
        })
        .await
        .map_err(|e| LinkError::zenoh(format!("declare subscriber {commands_key}"), &e))?;
    let names = m.kind.description().joint_names();
    let motors = m
        .kind
        .description()
        .mobile_base
        .as_ref()
        .map_or(0, |b| b.motors.len());
    let mut robot = Robot {
        names,
        joints_heard: None,
        odom_heard: None,
        wheels: vec![(0.0, 0.0); motors],
        estop: None,
        mode: ControllerMode::Auto,
        tick: 0,
        first_stamp_ns: None,
        twist: None,
        malformed: 0,
        missing_joints_said: false,
        active: None,
        m,
    };
    tracing::info!(robot = %robot.m.robot, kind = %robot.m.kind, domain = robot.m.dds.domain, "ros2 bridge: waiting for the robot's topics");
    let mut js_stream = std::pin::pin!(js_sub.async_stream());
    let mut odom_stream = odom_sub.as_ref().map(|s| Box::pin(s.async_stream()));
    let mut ticker = tokio::time::interval(STATUS_PERIOD);
    ticker.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Skip);
    let mut alive: Option<zenoh::liveliness::LivelinessToken> = None;
    let mut shutdown = std::pin::pin!(shutdown);
    let zero = msgs::Twist::default();
    loop {
        tokio::select! {
            () = &mut shutdown => break,
            m = js_stream.next() => match m {
                Some(Ok((js, _))) => joint_states(&mut robot, &mut out, &js).await?,
                Some(Err(e)) => malformed(&mut robot, &mut out, "joint_states", &format!("{e:?}")).await?,
                None => break,
            },
            m = next_odom(&mut odom_stream) => match m {
                Some(Ok((o, _))) => odom(&mut robot, &mut out, &o).await?,
                Some(Err(e)) => malformed(&mut robot, &mut out, "odom", &format!("{e:?}")).await?,
                None => break,
            },
            c = commands.recv() => {
                let Some(c) = c else { break };
                command(&mut robot, &mut out, c, cmd_vel.as_ref(), trajectory.as_ref()).await?;
            },
            _ = ticker.tick() => on_tick(session, &mut robot, &mut out, &mut alive, cmd_vel.as_ref()).await?,
        }
    }
    if let Some(p) = &cmd_vel {
        let _ = p.publish(zero);
    }
    tracing::info!(robot = %robot.m.robot, malformed = robot.malformed, "ros2 bridge stopped");
    Ok(())
}

/// Every status period: the twist stream (or the zero twist when its hold ran out), the
/// robot's liveliness by its topics, its status while alive.
async fn on_tick(
    session: &Session,
    robot: &mut Robot,
    out: &mut Out,
    alive: &mut Option<zenoh::liveliness::LivelinessToken>,
    cmd_vel: Option<&ros2_client::Publisher<msgs::Twist>>,
) -> Result<(), BridgeError> {
    let now = Instant::now();
    match robot.twist {
        Some((_, until)) if now >= until => {
            robot.twist = None;
            if let Some(p) = cmd_vel {
                let _ = p.publish(msgs::Twist::default());
            }
        }
        Some((t, _)) => {
            if let Some(p) = cmd_vel {
                let _ = p.publish(t);
            }
        }
        None => {}
    }
    if robot
        .active
        .as_ref()
        .is_some_and(|(_, _, deadline)| now >= *deadline)
    {
        if let Some((id, _, _)) = robot.active.take() {
            let message = format!(
                "trajectory {id} aborted: the robot's joint_states did not reach its goal within \
                 {} s of its end",
                GOAL_GRACE.as_secs()
            );
            event(
                robot,
                out,
                Severity::Warning,
                EventCode::TrajectoryAborted,
                message,
                Some(id),
            )
            .await?;
        }
    }
    let is_alive = robot.alive(now);
    if is_alive && alive.is_none() {
        let key = keys::alive(&robot.m.robot);
        *alive = Some(
            session
                .liveliness()
                .declare_token(key.clone())
                .await
                .map_err(|e| LinkError::zenoh(format!("declare liveliness token {key}"), &e))?,
        );
        tracing::info!(robot = %robot.m.robot, "ros2 bridge: topics alive, robot online");
    } else if !is_alive && alive.is_some() {
        *alive = None;
        tracing::warn!(robot = %robot.m.robot, stale_s = robot.m.stale_s, "ros2 bridge: topics silent, robot offline");
    }
    if is_alive {
        status(robot, out).await?;
    }
    Ok(())
}

async fn next_odom(
    s: &mut Option<
        impl futures::Stream<
                Item = ros2_client::ReadResult<(msgs::Odometry, ros2_client::MessageInfo)>,
            > + Unpin,
    >,
) -> Option<ros2_client::ReadResult<(msgs::Odometry, ros2_client::MessageInfo)>> {
    match s {
        Some(s) => s.next().await,
        None => std::future::pending().await,
    }
}

async fn event(
    robot: &Robot,
    out: &mut Out,
    severity: Severity,
    code: EventCode,
    message: String,
    subject: Option<String>,
) -> Result<(), BridgeError> {
    let doc = Event {
        header: robot.header(out, Stream::Events),
        severity,
        code,
        message,
        tick: robot.tick,
        subject,
    };
    Ok(out.events.put(&doc).await?)
}

async fn malformed(
    robot: &mut Robot,
    out: &mut Out,
    topic: &str,
    why: &str,
) -> Result<(), BridgeError> {
    robot.malformed += 1;
    tracing::warn!(robot = %robot.m.robot, topic, "ros2 bridge: a message that does not decode: {why}");
    event(
        robot,
        out,
        Severity::Warning,
        EventCode::CommandRejected,
        format!("ROS 2 {topic}: a message that does not decode: {why}"),
        None,
    )
    .await
}

async fn joint_states(
    robot: &mut Robot,
    out: &mut Out,
    js: &msgs::JointState,
) -> Result<(), BridgeError> {
    let n = robot.names.len();
    let (mut position, mut velocity, mut effort) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let mut missing = Vec::new();
    for (i, name) in robot.names.iter().enumerate() {
        match js.name.iter().position(|x| x == name) {
            Some(k) => {
                position[i] = js.position.get(k).copied().unwrap_or(0.0);
                velocity[i] = js.velocity.get(k).copied().unwrap_or(0.0);
                effort[i] = js.effort.get(k).copied().unwrap_or(0.0);
            }
            None => missing.push(name.clone()),
        }
    }
    if !missing.is_empty() {
        if !robot.missing_joints_said {
            robot.missing_joints_said = true;
            let why = format!(
                "joint_states names no {} (it names {}): the sample is not used",
                missing.join(", "),
                js.name.join(", ")
            );
            malformed(robot, out, "joint_states", &why).await?;
        }
        return Ok(());
    }
    robot.joints_heard = Some(Instant::now());
    let stamp = u64::try_from(js.header.stamp.sec).unwrap_or(0) * 1_000_000_000
        + u64::from(js.header.stamp.nanosec);
    let stamp = if stamp == 0 {
        protocol::time::now_ns()
    } else {
        stamp
    };
    let first = *robot.first_stamp_ns.get_or_insert(stamp);
    // Ticks never go back (a stamp older than the first, a clock step).
    robot.tick = robot.tick.max(stamp.saturating_sub(first) / 1_000_000);
    if !robot.wheels.is_empty() {
        robot.wheels = position
            .iter()
            .copied()
            .zip(velocity.iter().copied())
            .collect();
    }
    let reached = robot.active.as_ref().is_some_and(|(_, goal, _)| {
        goal.iter()
            .zip(&position)
            .all(|(g, q)| (g - q).abs() <= GOAL_TOLERANCE_RAD)
    });
    let doc = JointState {
        header: robot.header(out, Stream::Joints),
        names: robot.names.clone(),
        position,
        velocity,
        effort,
    };
    out.joints.put(&doc).await?;
    if reached {
        if let Some((id, _, _)) = robot.active.take() {
            tracing::info!(robot = %robot.m.robot, trajectory = %id, "ros2 bridge: trajectory completed");
            let message =
                format!("trajectory {id} completed: the robot's joint_states reached its goal");
            event(
                robot,
                out,
                Severity::Info,
                EventCode::TrajectoryCompleted,
                message,
                Some(id),
            )
            .await?;
        }
    }
    Ok(())
}

async fn odom(robot: &mut Robot, out: &mut Out, o: &msgs::Odometry) -> Result<(), BridgeError> {
    robot.odom_heard = Some(Instant::now());
    let Some(drive) = &out.drive else {
        return Ok(());
    };
    let q = o.pose.pose.orientation;
    let heading = (2.0 * (q.w * q.z + q.x * q.y)).atan2(1.0 - 2.0 * (q.y * q.y + q.z * q.z));
    let base = robot.m.kind.description().mobile_base.clone();
    let motors = base
        .as_ref()
        .map(|b| {
            b.motors
                .iter()
                .zip(&robot.wheels)
                .map(|(name, (q, w))| MotorState {
                    name: name.clone(),
                    current_a: 0.0,
                    voltage_v: 0.0,
                    wheel_speed_rad_s: *w,
                    encoder_count: (q * 1000.0 / std::f64::consts::TAU).round() as i64,
                })
                .collect()
        })
        .unwrap_or_default();
    let seq = out.seqs[Stream::Drive];
    out.seqs[Stream::Drive] += 1;
    let doc = DriveState {
        header: Header {
            robot: robot.m.robot.clone(),
            kind: robot.m.kind,
            seq,
            tick: robot.tick,
            stamp_ns: protocol::time::now_ns(),
        },
        motors,
        pose: Pose2D {
            x: o.pose.pose.position.x,
            y: o.pose.pose.position.y,
            heading,
        },
        twist: Twist {
            linear: o.twist.twist.linear.x,
            angular: o.twist.twist.angular.z,
        },
        fix: None,
        command_stamp_ns: None,
        bench: None,
    };
    Ok(drive.put(&doc).await?)
}

async fn status(robot: &mut Robot, out: &mut Out) -> Result<(), BridgeError> {
    let doc = ControllerStatus {
        header: robot.header(out, Stream::Status),
        mode: robot.mode,
        estop: robot.estop.is_some(),
        estop_reason: robot.estop.clone(),
        tick: robot.tick,
        control_rate_hz: TICK_HZ,
        trajectory: None,
        faults: Vec::new(),
    };
    Ok(out.status.put(&doc).await?)
}

async fn command(
    robot: &mut Robot,
    out: &mut Out,
    c: Result<Command, String>,
    cmd_vel: Option<&ros2_client::Publisher<msgs::Twist>>,
    trajectory: Option<&ros2_client::Publisher<msgs::JointTrajectory>>,
) -> Result<(), BridgeError> {
    let reject = |why: String| (Severity::Warning, EventCode::CommandRejected, why, None);
    let (severity, code, message, subject) = match c {
        Err(why) => reject(why),
        Ok(Command::Estop(e)) if e.engage => {
            robot.estop = Some(e.reason.clone());
            robot.twist = None;
            // The e-stop event ends a running execution on the twin's side.
            robot.active = None;
            if let Some(p) = cmd_vel {
                let _ = p.publish(msgs::Twist::default());
            }
            (
                Severity::Alarm,
                EventCode::EstopEngaged,
                format!("e-stop engaged: {}", e.reason),
                None,
            )
        }
        Ok(Command::Estop(_)) => {
            robot.estop = None;
            (
                Severity::Info,
                EventCode::EstopReleased,
                "e-stop released".into(),
                None,
            )
        }
        Ok(Command::Mode(m)) => {
            robot.mode = m.mode;
            (
                Severity::Info,
                EventCode::ModeChanged,
                format!("mode {:?}", m.mode),
                None,
            )
        }
        Ok(Command::Twist(t)) => match (cmd_vel, &robot.estop) {
            (None, _) => reject(format!("a bridged {} takes no twist", robot.m.kind)),
            (_, Some(r)) => reject(format!("twist rejected: the e-stop is engaged ({r})")),
            (Some(p), None) => {
                let msg = msgs::Twist {
                    linear: msgs::Vector3 {
                        x: t.linear,
                        ..msgs::Vector3::default()
                    },
                    angular: msgs::Vector3 {
                        z: t.angular,
                        ..msgs::Vector3::default()
                    },
                };
                let _ = p.publish(msg);
                let hold = Duration::from_secs_f64(t.timeout_s.clamp(0.0, 60.0));
                robot.twist = Some((msg, Instant::now() + hold));
                return Ok(());
            }
        },
        Ok(Command::Trajectory(j)) => match (trajectory, &robot.estop) {
            (None, _) => reject(format!("a bridged {} takes no trajectory", robot.m.kind)),
            (_, Some(r)) => reject(format!(
                "trajectory {} rejected: the e-stop is engaged ({r})",
                j.id
            )),
            (Some(p), None) => send_trajectory(robot, p, &j),
        },
        Ok(other) => reject(format!(
            "`{}` command rejected: a bridged ROS 2 {} takes no {} commands",
            other.kind(),
            robot.m.kind,
            other.kind()
        )),
    };
    event(robot, out, severity, code, message, subject).await?;
    status(robot, out).await
}

/// Sends `j` to the robot's `joint_trajectory` and starts judging it.
fn send_trajectory(
    robot: &mut Robot,
    p: &ros2_client::Publisher<msgs::JointTrajectory>,
    j: &protocol::messages::command::JointTrajectory,
) -> (Severity, EventCode, String, Option<String>) {
    let msg = msgs::JointTrajectory {
        header: msgs::Header::default(),
        joint_names: j.joint_names.clone(),
        points: j
            .points
            .iter()
            .map(|pt| msgs::JointTrajectoryPoint {
                positions: pt.positions.clone(),
                velocities: pt.velocities.clone(),
                time_from_start: duration(pt.time_from_start_s),
                ..msgs::JointTrajectoryPoint::default()
            })
            .collect(),
    };
    let _ = p.publish(msg);
    let goal: Vec<f64> = robot
        .names
        .iter()
        .map(|n| {
            j.joint_names
                .iter()
                .position(|x| x == n)
                .and_then(|k| j.points.last().and_then(|pt| pt.positions.get(k)))
                .copied()
                .unwrap_or(f64::NAN)
        })
        .collect();
    let duration_s = j.points.last().map_or(0.0, |pt| pt.time_from_start_s);
    let deadline =
        Instant::now() + Duration::from_secs_f64(duration_s.clamp(0.0, 3600.0)) + GOAL_GRACE;
    robot.active = Some((j.id.clone(), goal, deadline));
    tracing::info!(robot = %robot.m.robot, trajectory = %j.id, "ros2 bridge: trajectory sent");
    (
        Severity::Info,
        EventCode::TrajectoryAccepted,
        format!("trajectory {} sent to ROS 2", j.id),
        Some(j.id.clone()),
    )
}

fn duration(s: f64) -> msgs::Time {
    let s = s.max(0.0);
    msgs::Time {
        sec: s.trunc().min(f64::from(i32::MAX)) as i32,
        nanosec: ((s.fract() * 1e9) as u32).min(999_999_999),
    }
}
