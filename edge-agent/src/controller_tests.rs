//! The controller's tests (`controller.rs`).
use super::*;
use protocol::messages::command::{CommandHeader, TrajectoryPoint};

fn goal(id: &str, positions: Vec<f64>, t: f64, kind: RobotKind) -> Command {
    Command::Trajectory(JointTrajectory {
        header: CommandHeader::now("test"),
        id: id.into(),
        joint_names: kind.description().joint_names(),
        points: vec![TrajectoryPoint {
            time_from_start_s: t,
            positions,
            velocities: vec![],
        }],
    })
}

fn joint_fault(joint: &str, kind: protocol::messages::command::JointFaultKind) -> Command {
    Command::Fault(FaultCommand {
        header: CommandHeader::now("test"),
        fault: protocol::messages::command::DriveFault::F0,
        joint: Some(protocol::messages::command::JointFault {
            joint: joint.into(),
            kind,
        }),
        severity: 1.0,
        condition: None,
        episode: None,
    })
}

#[test]
fn a_stalled_joint_holds_and_aborts_the_motion_an_encoder_loss_freezes_its_reading() {
    use protocol::messages::command::JointFaultKind;
    let kind = RobotKind::Jetcobot;
    let mut c = Controller::new("c1", kind, EmulatorParams::default(), 7);
    c.handle(Ok(joint_fault("joint3", JointFaultKind::Stall)));
    assert!(
        c.faults().contains(&"joint.stall:joint3".to_owned()),
        "{:?}",
        c.faults()
    );
    c.handle(Ok(goal(
        "g1",
        vec![0.3, 0.2, -0.4, 0.1, 0.5, -0.6],
        1.0,
        kind,
    )));
    for _ in 0..200 {
        c.step(0.01);
    }
    let p = c.trajectory().unwrap();
    assert_eq!(p.phase, TrajectoryPhase::Aborted);
    assert!(
        p.abort_reason
            .as_deref()
            .unwrap_or_default()
            .contains("joint `joint3` stalled"),
        "{p:?}"
    );
    assert!(
        c.positions()[2].abs() < 1e-9,
        "the stalled joint held: {:?}",
        c.positions()
    );
    // Cleared, the joint moves again; a lost encoder reads its frozen value while it moves.
    c.handle(Ok(joint_fault("joint3", JointFaultKind::Clear)));
    assert!(c.faults().is_empty(), "{:?}", c.faults());
    c.handle(Ok(joint_fault("joint2", JointFaultKind::EncoderLoss)));
    c.handle(Ok(goal(
        "g2",
        vec![0.0, 0.5, 0.0, 0.0, 0.0, 0.0],
        1.0,
        kind,
    )));
    let mut readings = Vec::new();
    for _ in 0..200 {
        readings.push(c.step(0.01).joints.position[1]);
    }
    assert!(
        readings.iter().all(|v| (v - readings[0]).abs() < 1e-12),
        "frozen reading"
    );
    assert!(
        (c.positions()[1] - 0.5).abs() < 0.01,
        "the joint itself moved"
    );
    // An arm joint that is not there, and a joint fault on a jackal, are refused.
    c.take_events();
    c.handle(Ok(joint_fault("joint9", JointFaultKind::Stall)));
    let ev = c.take_events();
    assert_eq!(ev[0].code, EventCode::CommandRejected, "{ev:?}");
    let mut j = Controller::new("j1", RobotKind::Jackal, EmulatorParams::default(), 7);
    j.handle(Ok(joint_fault("front_left_wheel", JointFaultKind::Stall)));
    assert_eq!(j.take_events()[0].code, EventCode::CommandRejected);
}

#[test]
fn executes_a_goal_once_and_reports_completion() {
    let mut c = Controller::new("c1", RobotKind::Jetcobot, EmulatorParams::default(), 7);
    let target = vec![0.3, 0.2, -0.4, 0.1, 0.5, -0.6];
    c.handle(Ok(goal("g1", target.clone(), 1.0, RobotKind::Jetcobot)));
    for _ in 0..200 {
        c.step(0.01);
    }
    let p = c.trajectory().unwrap();
    assert_eq!(p.phase, TrajectoryPhase::Completed);
    for (q, g) in c.positions().iter().zip(&target) {
        assert!((q - g).abs() < GOAL_TOLERANCE);
    }
    c.take_events();
    c.handle(Ok(goal("g1", vec![0.0; 6], 1.0, RobotKind::Jetcobot)));
    let ev = c.take_events();
    assert_eq!(ev[0].code, EventCode::TrajectoryDuplicate);
    c.step(0.01);
    assert_eq!(c.trajectory().unwrap().phase, TrajectoryPhase::Completed);
}

#[test]
fn estop_halts_on_the_next_tick_mid_trajectory() {
    let mut c = Controller::new("w1", RobotKind::Wiring7, EmulatorParams::default(), 7);
    let mut target = RobotKind::Wiring7.description().home();
    target[0] = 3.0;
    c.handle(Ok(goal("g", target, 4.0, RobotKind::Wiring7)));
    for _ in 0..100 {
        c.step(0.01);
    }
    let before = c.positions();
    assert!(c.servo.velocities()[0] > 0.1);
    c.handle(Ok(Command::Estop(EStop {
        header: CommandHeader::now("test"),
        engage: true,
        reason: "test".into(),
    })));
    let out = c.step(0.01);
    assert!(out.joints.velocity.iter().all(|v| v.abs() < 1e-3));
    assert_eq!(c.positions(), before);
    assert_eq!(c.trajectory().unwrap().phase, TrajectoryPhase::Aborted);
    c.handle(Ok(goal(
        "g2",
        RobotKind::Wiring7.description().home(),
        1.0,
        RobotKind::Wiring7,
    )));
    assert!(c
        .take_events()
        .iter()
        .any(|e| e.code == EventCode::CommandRejected));
}

#[test]
fn refuses_what_the_robot_cannot_do() {
    let mut c = Controller::new("j1", RobotKind::Jackal, EmulatorParams::default(), 7);
    c.handle(Ok(Command::Gripper(GripperCommand {
        header: CommandHeader::now("t"),
        opening_pct: 10.0,
        cable_diameter_mm: None,
    })));
    let ev = c.take_events();
    assert!(ev[0].message.contains("no gripper"), "{:?}", ev[0]);
}
