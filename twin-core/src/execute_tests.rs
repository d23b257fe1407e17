//! The execute service against a fake mesh: the twin's `Executor` on a Zenoh session of its
//! own, and the test as the robot: it catches the trajectory on `fleet/<robot>/cmd/trajectory`
//! and answers through the twin's intake (events and joints), as a controller would.

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;
use std::time::Duration;

use protocol::messages::command::JointTrajectory;
use protocol::messages::telemetry::{Event, Severity, Stream};
use protocol::messages::twin::{ErrorReply, ExecuteReply, ExecuteRequest, PlanGoal};
use protocol::RobotKind;
use zenoh::key_expr::KeyExpr;

use super::Executor;
use crate::intake::Intake;
use crate::mirror::Mirror;
use crate::shard::Shard;
use crate::taps::{TapFeed, Taps};
use crate::testing::{arm_joints, header, status};

const ROBOT: &str = "c-1";
const KIND: RobotKind = RobotKind::Jetcobot;

/// How the fake robot answers a trajectory.
#[derive(Clone, Copy, PartialEq)]
enum Robot {
    /// Accepts, moves through every point, completes.
    Completes,
    /// Accepts, then aborts half way.
    Aborts,
    /// Accepts, then reports an e-stop before moving.
    StopsAtOnce,
    /// Never answers.
    Silent,
}

struct Fake {
    executor: Executor,
    /// Trajectories the fake robot's queue could not take.
    overflow: Arc<AtomicU64>,
    _robot: zenoh::pubsub::Subscriber<()>,
    _keys: tokio::sync::mpsc::Receiver<String>,
}

fn event(seq: u64, tick: u64, code: protocol::EventCode, subject: &str) -> (String, Vec<u8>) {
    let doc = Event {
        header: header(ROBOT, KIND, seq),
        severity: Severity::Info,
        code,
        message: format!("test {subject}"),
        tick,
        subject: Some(subject.to_owned()),
    };
    (
        protocol::keys::telemetry(ROBOT, Stream::Events),
        protocol::encode(&doc).unwrap_or_default(),
    )
}

async fn fake(robot: Robot) -> Fake {
    let session = crate::testing::lone_session().await;
    let mirror = Arc::new(Mirror::new());
    let taps = Arc::new(Taps::default());
    let (new_keys, keys) = tokio::sync::mpsc::channel(1024);
    let mut intake = Intake::new(
        Arc::clone(&mirror),
        Arc::new(Shard::whole("t")),
        Arc::clone(&taps),
        new_keys,
    );
    intake.add(TapFeed(Arc::clone(&taps)));
    let intake = Arc::new(intake);
    let home = KIND.description().home();
    for (k, b) in [
        arm_joints(ROBOT, KIND, 0, &home),
        status(ROBOT, KIND, 1, false),
    ] {
        intake.receive(&k, &b, None, None, false, false);
    }
    mirror.set_online(ROBOT, true);
    // Bounded, overflow counted (and checked after every execution): the fake robot's
    // subscriber never blocks a Zenoh thread.
    let (tx, rx) = tokio::sync::mpsc::channel::<JointTrajectory>(16);
    let overflow = Arc::new(AtomicU64::new(0));
    let full = Arc::clone(&overflow);
    let sub = session
        .declare_subscriber(protocol::keys::command(
            ROBOT,
            protocol::messages::command::CommandKind::Trajectory,
        ))
        .callback(move |s| {
            if let Ok(t) = protocol::decode::<JointTrajectory>(&s.payload().to_bytes()) {
                if tx.try_send(t).is_err() {
                    full.fetch_add(1, Ordering::Relaxed);
                }
            }
        })
        .await
        .unwrap_or_else(|e| unreachable!("{e}"));
    tokio::spawn(play(robot, Arc::clone(&intake), rx));
    Fake {
        executor: crate::testing::executor(session, mirror, taps),
        overflow,
        _robot: sub,
        _keys: keys,
    }
}

/// The fake controller: answers each trajectory through the intake as `robot` does.
async fn play(
    robot: Robot,
    feed: Arc<Intake>,
    mut rx: tokio::sync::mpsc::Receiver<JointTrajectory>,
) {
    let put = |(k, b): (String, Vec<u8>)| {
        feed.receive(&k, &b, Some(protocol::time::now_ns()), None, false, false);
    };
    let mut seq = 10;
    while let Some(t) = rx.recv().await {
        if robot == Robot::Silent {
            continue;
        }
        seq += 1;
        put(event(
            seq,
            seq,
            protocol::EventCode::TrajectoryAccepted,
            &t.id,
        ));
        if robot == Robot::StopsAtOnce {
            seq += 1;
            put(event(seq, seq, protocol::EventCode::EstopEngaged, "estop"));
            continue;
        }
        // The motion at the control rate: linear from home through the trajectory's
        // points (by time from start).
        let mut points: Vec<(f64, Vec<f64>)> = vec![(0.0, KIND.description().home())];
        points.extend(
            t.points
                .iter()
                .map(|p| (p.time_from_start_s, p.positions.clone())),
        );
        let end = points.last().map_or(0.0, |p| p.0);
        let steps = (end * 50.0).ceil() as usize;
        for k in 1..=steps {
            let time = (k as f64 / 50.0).min(end);
            if robot == Robot::Aborts && time > end / 2.0 {
                break;
            }
            let i = points
                .iter()
                .position(|p| p.0 >= time)
                .unwrap_or(points.len() - 1)
                .max(1);
            let ((ta, qa), (tb, qb)) = (&points[i - 1], &points[i]);
            let u = ((time - ta) / (tb - ta).max(1e-9)).clamp(0.0, 1.0);
            let q: Vec<f64> = qa.iter().zip(qb).map(|(x, y)| x + u * (y - x)).collect();
            seq += 1;
            put(arm_joints(ROBOT, KIND, seq, &q));
            tokio::time::sleep(Duration::from_millis(1)).await;
        }
        let code = if robot == Robot::Aborts {
            protocol::EventCode::TrajectoryAborted
        } else {
            protocol::EventCode::TrajectoryCompleted
        };
        seq += 1;
        put(event(seq, seq, code, &t.id));
    }
}

fn request(goal: &[f64]) -> Vec<u8> {
    protocol::encode(&ExecuteRequest {
        goal: Some(PlanGoal {
            joints: Some(goal.to_vec()),
            pose: None,
        }),
        trajectory: None,
        force: false,
        options: protocol::messages::twin::PlanOptionsDoc::default(),
    })
    .unwrap_or_default()
}

async fn execute(f: &Fake, payload: Option<&[u8]>) -> Result<ExecuteReply, ErrorReply> {
    let key = KeyExpr::new("twin/c-1/execute").unwrap_or_else(|e| unreachable!("{e}"));
    let reply = f.executor.answer(&key, payload).await;
    assert_eq!(
        f.overflow.load(Ordering::Relaxed),
        0,
        "trajectories overflowed the fake robot's queue"
    );
    crate::testing::decoded(reply)
}

const GOAL: [f64; 6] = [0.5, -0.3, 0.4, 0.2, 0.1, 0.3];

#[tokio::test(flavor = "multi_thread")]
async fn a_plan_is_dispatched_followed_and_evaluated_when_the_robot_completes_it() {
    let f = fake(Robot::Completes).await;
    let r = execute(&f, Some(&request(&GOAL)))
        .await
        .unwrap_or_else(|e| panic!("{e:?}"));
    assert!(r.completed && r.rehearsal.passed && !r.forced, "{r:?}");
    assert!(
        r.final_error_rad < 1e-9,
        "the fake robot ends at the goal: {r:?}"
    );
    assert!(r.deviation.samples > 1, "{r:?}");
}

#[tokio::test(flavor = "multi_thread")]
async fn an_abort_is_reported_not_completed() {
    let f = fake(Robot::Aborts).await;
    let r = execute(&f, Some(&request(&GOAL)))
        .await
        .unwrap_or_else(|e| panic!("{e:?}"));
    assert!(!r.completed, "{r:?}");
    assert!(
        r.aborted.as_deref().is_some_and(|m| m.starts_with("test ")),
        "{r:?}"
    );
}

#[tokio::test(flavor = "multi_thread")]
async fn an_estop_before_any_motion_still_gives_a_valid_reply() {
    // The robot accepts and is e-stopped before it sends a joint sample: the reply must stay
    // a valid document (it once carried a NaN final error, which JSON writes as null).
    let f = fake(Robot::StopsAtOnce).await;
    let r = execute(&f, Some(&request(&GOAL)))
        .await
        .unwrap_or_else(|e| panic!("{e:?}"));
    assert!(!r.completed && r.deviation.samples == 0, "{r:?}");
    assert!(
        (r.final_error_rad - 0.5).abs() < 1e-9,
        "still at home, 0.5 rad from the goal: {r:?}"
    );
}

#[tokio::test(flavor = "multi_thread")]
async fn a_silent_robot_is_not_acknowledged_and_bad_requests_move_nothing() {
    let f = fake(Robot::Silent).await;
    let e = execute(&f, Some(&request(&GOAL))).await.unwrap_err();
    assert_eq!(e.code, protocol::ErrorCode::NotAcknowledged, "{e:?}");
    assert!(e.message.contains("did not acknowledge"), "{e:?}");
    let e = execute(&f, None).await.unwrap_err();
    assert_eq!(e.code, protocol::ErrorCode::BadRequest, "{e:?}");
    // Outside joint 2's limits: the planner refuses, nothing is dispatched.
    let e = execute(&f, Some(&request(&[0.0, 2.6, 0.0, 0.0, 0.0, 0.0])))
        .await
        .unwrap_err();
    assert_ne!(e.code, protocol::ErrorCode::NotAcknowledged, "{e:?}");
    f.executor.mirror.set_online(ROBOT, false);
    let e = execute(&f, Some(&request(&GOAL))).await.unwrap_err();
    assert_eq!(e.code, protocol::ErrorCode::Offline, "{e:?}");
}
