//! The mirror's ingest below the process level: order, duplicates, gaps, wrong schemas,
//! replays, online state.

use protocol::messages::telemetry::{
    ControllerMode, ControllerStatus, DriveState, Header, JointState, MotorState, Pose2D, Stream,
    Twist,
};
use protocol::RobotKind;

use super::Mirror;
use crate::testing::{header, joints};

fn now() -> u64 {
    protocol::time::now_ns()
}

#[test]
fn samples_in_order_are_applied_and_counted() {
    let m = Mirror::new();
    for seq in 0..10 {
        let (k, b) = joints("c-1", seq, seq as f64 * 0.1);
        let first = m.ingest(&k, &b, now()).unwrap_or(false);
        assert_eq!(first, seq == 0, "only the first sample on a key is first");
    }
    let s = m.state("c-1").unwrap_or_else(|| unreachable!("mirrored"));
    assert!((s.joints.position[0] - 0.9).abs() < 1e-12);
    assert_eq!(
        (s.counters.received, s.counters.lost, s.counters.rejected),
        (10, 0, 0)
    );
    let sum = m.summary();
    assert_eq!((sum.robots, sum.received, sum.lost), (1, 10, 0));
    assert_eq!(sum.latency.count, 10);
}

#[test]
fn a_gap_in_seq_is_counted_lost_and_a_restart_is_not() {
    let m = Mirror::new();
    for seq in [0, 1, 5, 6] {
        let (k, b) = joints("c-1", seq, 0.0);
        assert!(m.ingest(&k, &b, now()).is_ok());
    }
    assert_eq!(m.state("c-1").map(|s| s.counters.lost), Some(3));
    // The agent restarted: seq starts again at 0; nothing more is lost.
    let (k, b) = joints("c-1", 0, 0.0);
    assert!(m.ingest(&k, &b, now()).is_ok());
    let (k, b) = joints("c-1", 1, 0.0);
    assert!(m.ingest(&k, &b, now()).is_ok());
    assert_eq!(m.summary().lost, 3);
}

#[test]
fn a_duplicate_is_applied_without_counting_a_loss() {
    let m = Mirror::new();
    let (k, b) = joints("c-1", 4, 0.2);
    assert!(m.ingest(&k, &b, now()).is_ok());
    assert!(m.ingest(&k, &b, now()).is_ok());
    let s = m.state("c-1").unwrap_or_else(|| unreachable!("mirrored"));
    assert_eq!((s.counters.received, s.counters.lost), (2, 0));
}

#[test]
fn wrong_schema_version_kind_and_joints_are_rejected_by_reason() {
    let m = Mirror::new();
    let (k, good) = joints("c-1", 0, 0.0);
    assert!(m.ingest(&k, &good, now()).is_ok());
    let text = String::from_utf8(good).unwrap_or_default();
    let cases = [
        (
            text.replace("twinmesh.joint_state", "twinmesh.gripper_state"),
            "wrong_schema",
        ),
        (
            text.replace("\"version\":1", "\"version\":9"),
            "unsupported_version",
        ),
        (text.replace("\"joint1\"", "\"jointX\""), "joint_mismatch"),
        ("{}".to_owned(), "missing_schema"),
    ];
    for (doc, reason) in &cases {
        let r = m.ingest(&k, doc.as_bytes(), now());
        assert_eq!(r.err().map(|e| e.reason()), Some(*reason), "{doc}");
    }
    // The same robot id as another kind.
    let status = ControllerStatus {
        header: header("c-1", RobotKind::Jackal, 1),
        mode: ControllerMode::Auto,
        estop: false,
        estop_reason: None,
        tick: 1,
        control_rate_hz: 50.0,
        trajectory: None,
        faults: vec![],
    };
    let bytes = protocol::encode(&status).unwrap_or_default();
    let r = m.ingest(
        &protocol::keys::telemetry("c-1", Stream::Status),
        &bytes,
        now(),
    );
    assert_eq!(r.err().map(|e| e.reason()), Some("kind_mismatch"));
    let s = m.state("c-1").unwrap_or_else(|| unreachable!("mirrored"));
    assert_eq!(s.counters.rejected, cases.len() as u64 + 1);
    assert_eq!(s.counters.received, 1, "nothing bad was applied");
    let rejected = m.summary().rejected;
    for (_, reason) in &cases {
        assert_eq!(rejected.get(*reason), Some(&1), "{reason}");
    }
}

#[test]
fn the_state_says_whether_it_is_a_replay_and_whether_the_robot_is_online() {
    let m = Mirror::new();
    m.set_online("c-1", true);
    let (k, b) = joints("c-1", 0, 0.0);
    assert!(m.ingest_marked(&k, &b, now(), true).is_ok());
    let s = m.state("c-1").unwrap_or_else(|| unreachable!("mirrored"));
    assert!(
        s.replayed && s.online,
        "online before the first sample counts"
    );
    let (k, b) = joints("c-1", 1, 0.0);
    assert!(m.ingest(&k, &b, now()).is_ok());
    assert!(m.state("c-1").is_some_and(|s| !s.replayed));
    m.set_online("c-1", false);
    assert!(m.state("c-1").is_some_and(|s| !s.online));
    assert_eq!(m.summary().online, 0);
}

#[test]
fn a_mobile_robot_is_dead_reckoned_from_its_wheels() {
    let m = Mirror::new();
    let d = RobotKind::Jackal.description();
    let drive = DriveState {
        header: header("j-1", RobotKind::Jackal, 0),
        motors: ["front_left", "rear_left", "front_right", "rear_right"]
            .map(|n| MotorState {
                name: n.into(),
                current_a: 0.0,
                voltage_v: 0.0,
                wheel_speed_rad_s: 0.0,
                encoder_count: 0,
            })
            .to_vec(),
        pose: Pose2D::default(),
        twist: Twist::default(),
        command_stamp_ns: None,
        fix: None,
        bench: None,
    };
    let key = protocol::keys::telemetry("j-1", Stream::Drive);
    assert!(m
        .ingest(&key, &protocol::encode(&drive).unwrap_or_default(), now())
        .is_ok());
    // Both sides at the same wheel speed for 1 s: straight ahead along x.
    let w = 4.0;
    let t0 = protocol::time::now_ns();
    for (i, stamp) in [t0, t0 + 500_000_000, t0 + 1_000_000_000]
        .into_iter()
        .enumerate()
    {
        let j = JointState {
            header: Header {
                stamp_ns: stamp,
                ..header("j-1", RobotKind::Jackal, i as u64)
            },
            names: d.joint_names(),
            position: vec![0.0; 4],
            velocity: vec![w; 4],
            effort: vec![0.0; 4],
        };
        let key = protocol::keys::telemetry("j-1", Stream::Joints);
        assert!(m
            .ingest(&key, &protocol::encode(&j).unwrap_or_default(), now())
            .is_ok());
    }
    let pose = m
        .state("j-1")
        .and_then(|s| s.twin_pose)
        .unwrap_or_else(|| unreachable!("reckoned"));
    let r = d.mobile_base.as_ref().map_or(0.0, |b| b.wheel_radius_m);
    assert!((pose.x - w * r).abs() < 1e-6, "{pose:?} vs {}", w * r);
    assert!(pose.y.abs() < 1e-9 && pose.heading.abs() < 1e-9, "{pose:?}");
}

#[test]
fn the_robots_localisation_fixes_re_anchor_the_twins_pose() {
    let m = Mirror::new();
    let drive = |seq, fix: Option<Pose2D>| DriveState {
        header: header("j-2", RobotKind::Jackal, seq),
        motors: Vec::new(),
        pose: Pose2D::default(),
        twist: Twist::default(),
        command_stamp_ns: None,
        fix: fix.map(|pose| protocol::messages::telemetry::PoseFix {
            pose,
            sigma_xy_m: 0.02,
            sigma_heading_rad: 0.01,
        }),
        bench: None,
    };
    let key = protocol::keys::telemetry("j-2", Stream::Drive);
    let ingest = |d: &DriveState| {
        assert!(m
            .ingest(&key, &protocol::encode(d).unwrap_or_default(), now())
            .is_ok());
    };
    // The estimate starts at the first fix, not at the reported (reference) pose.
    let start = Pose2D {
        x: 1.0,
        y: 2.0,
        heading: 0.5,
    };
    ingest(&drive(0, Some(start)));
    let st = m.state("j-2").unwrap_or_else(|| unreachable!("mirrored"));
    assert_eq!(st.twin_pose, Some(start));
    // Fixes 10 cm away pull it there, each by its weight against the estimate's own
    // uncertainty, and the estimate grows surer.
    let moved = Pose2D { x: 1.1, ..start };
    let mut last = 1.0;
    for seq in 1..=20 {
        ingest(&drive(seq, Some(moved)));
        let st = m.state("j-2").unwrap_or_else(|| unreachable!("mirrored"));
        let p = st.twin_pose.unwrap_or_default();
        let gap = (p.x - moved.x).abs();
        assert!(gap < last, "seq {seq}: {p:?}");
        last = gap;
    }
    let st = m.state("j-2").unwrap_or_else(|| unreachable!("mirrored"));
    let loc = st.localisation.unwrap_or_default();
    assert_eq!(loc.fixes, 21);
    assert!(last < 0.01, "{last}");
    assert!(loc.sigma_xy_m < 0.02, "{loc:?}");
    // A sample without a fix leaves the estimate where it is, and so does a fix delivered
    // twice.
    ingest(&drive(21, None));
    let again = m.state("j-2").and_then(|s| s.twin_pose);
    assert_eq!(again, st.twin_pose);
    ingest(&drive(20, Some(start)));
    let again = m.state("j-2").unwrap_or_else(|| unreachable!("mirrored"));
    assert_eq!(again.twin_pose, st.twin_pose);
    assert_eq!(again.localisation.map(|l| l.fixes), Some(21));
}

#[test]
fn robots_another_member_took_are_forgotten() {
    let m = Mirror::new();
    for r in ["a-1", "a-2", "b-1"] {
        let (k, b) = joints(r, 0, 0.0);
        assert!(m.ingest(&k, &b, now()).is_ok());
    }
    assert_eq!(m.retain_robots(|r| r.starts_with("a-")), 1);
    assert_eq!(m.robot_ids(), ["a-1", "a-2"]);
}

#[test]
fn history_recovered_before_the_first_live_sample_starts_the_mirrored_range() {
    // A take-over: the caches' history of a robot can arrive before its first live sample.
    let m = Mirror::new();
    for seq in [59, 60, 61] {
        let (_, b) = joints("h-1", seq, 0.0);
        let doc =
            protocol::Telemetry::decode(Stream::Joints, &b).unwrap_or_else(|e| unreachable!("{e}"));
        m.note_late("h-1", &doc, None).expect("admitted");
    }
    let (k, b) = joints("h-1", 63, 0.0);
    assert!(m.ingest(&k, &b, now()).is_ok());
    let seqs = m
        .state("h-1")
        .and_then(|s| s.counters.joints_seq)
        .unwrap_or_else(|| unreachable!("mirrored"));
    assert_eq!((seqs.first, seqs.last), (59, 63));
    // A robot given away forgets what was recovered for it.
    let (_, b) = joints("h-2", 5, 0.0);
    let doc =
        protocol::Telemetry::decode(Stream::Joints, &b).unwrap_or_else(|e| unreachable!("{e}"));
    m.note_late("h-2", &doc, None).expect("admitted");
    m.retain_robots(|r| r != "h-2");
    let (k, b) = joints("h-2", 9, 0.0);
    assert!(m.ingest(&k, &b, now()).is_ok());
    assert_eq!(
        m.state("h-2")
            .and_then(|s| s.counters.joints_seq)
            .map(|r| r.first),
        Some(9)
    );
}

/// A mirror with the production admission (announcement required).
fn strict() -> Mirror {
    Mirror::with_admission(super::Admission::default())
}

/// A joints sample of a jetcobot stamped `stamp_ns`.
fn joints_stamped(robot: &str, seq: u64, q0: f64, stamp_ns: u64) -> protocol::Telemetry {
    let (_, b) = joints(robot, seq, q0);
    let mut doc =
        protocol::Telemetry::decode(Stream::Joints, &b).unwrap_or_else(|e| unreachable!("{e}"));
    if let protocol::Telemetry::Joints(j) = &mut doc {
        j.header.stamp_ns = stamp_ns;
    }
    doc
}

fn sample(robot: &str, seq: u64, q0: f64) -> protocol::Telemetry {
    joints_stamped(robot, seq, q0, now())
}

const AGENT: super::Source = Some(0xa9e7);
const INTRUDER: super::Source = Some(0xbad);

#[test]
fn a_robot_enters_the_mirror_only_when_announced_named_and_within_the_bound() {
    let m = strict();
    let doc = sample("ghost-1", 0, 0.0);
    let r = m.apply("ghost-1", &doc, now(), false, AGENT);
    assert!(matches!(r, Err(super::Rejection::Unannounced(_))), "{r:?}");
    assert!(m.state("ghost-1").is_none());
    assert_eq!(m.summary().rejected.get("unannounced"), Some(&1));
    m.set_online("real-1", true);
    assert!(m
        .apply("real-1", &sample("real-1", 0, 0.0), now(), false, AGENT)
        .is_ok());
    // Known robots stay taken while offline (a partition's recovered samples).
    m.set_online("real-1", false);
    assert!(m
        .apply("real-1", &sample("real-1", 1, 0.0), now(), false, AGENT)
        .is_ok());

    let named = Mirror::with_admission(super::Admission {
        robots: Some(["a-1".to_owned()].into_iter().collect()),
        max_robots: 2,
        ..super::Admission::default()
    });
    for r in ["a-1", "b-1", "c-1", "d-1"] {
        named.set_online(r, true);
    }
    assert!(named
        .apply("a-1", &sample("a-1", 0, 0.0), now(), false, AGENT)
        .is_ok());
    let r = named.apply("b-1", &sample("b-1", 0, 0.0), now(), false, AGENT);
    assert!(
        matches!(r, Err(super::Rejection::NotConfigured(_))),
        "{r:?}"
    );
    let bounded = Mirror::with_admission(super::Admission {
        max_robots: 2,
        ..super::Admission::default()
    });
    for r in ["a-1", "b-1", "c-1"] {
        bounded.set_online(r, true);
    }
    assert!(bounded
        .apply("a-1", &sample("a-1", 0, 0.0), now(), false, AGENT)
        .is_ok());
    assert!(bounded
        .apply("b-1", &sample("b-1", 0, 0.0), now(), false, AGENT)
        .is_ok());
    let r = bounded.apply("c-1", &sample("c-1", 0, 0.0), now(), false, AGENT);
    assert!(
        matches!(r, Err(super::Rejection::RobotLimit { max: 2, .. })),
        "{r:?}"
    );
    assert_eq!(bounded.summary().robots, 2);
    assert_eq!(bounded.summary().admission.max_robots, 2);
}

#[test]
fn another_session_cannot_feed_a_bound_robot_until_its_agent_is_gone_and_it_is_announced_again() {
    let m = strict();
    m.set_online("j-1", true);
    let t0 = now();
    assert!(m
        .apply("j-1", &sample("j-1", 0, 0.1), t0, false, AGENT)
        .is_ok());
    let r = m.apply("j-1", &sample("j-1", 1, 0.5), t0 + 1_000, false, INTRUDER);
    assert!(
        matches!(r, Err(super::Rejection::ForeignSource { .. })),
        "{r:?}"
    );
    let s = m.state("j-1").unwrap_or_else(|| unreachable!("mirrored"));
    assert!(
        (s.joints.position[0] - 0.1).abs() < 1e-12,
        "the forged reading is not mirrored"
    );
    // Quiet for long enough, but not announced again: still refused.
    let later = t0 + 3 * super::admission::REBIND_QUIET_NS;
    let r = m.apply("j-1", &sample("j-1", 2, 0.5), later, false, INTRUDER);
    assert!(
        matches!(r, Err(super::Rejection::ForeignSource { .. })),
        "{r:?}"
    );
    // The agent restarted: its token went and came back; its new session takes over.
    m.set_online("j-1", false);
    m.set_online("j-1", true);
    let restarted = Some(0x5e55);
    let at = now() + 3 * super::admission::REBIND_QUIET_NS;
    assert!(m
        .apply("j-1", &sample("j-1", 0, 0.2), at, false, restarted)
        .is_ok());
    let r = m.apply("j-1", &sample("j-1", 1, 0.3), at + 1, false, AGENT);
    assert!(
        matches!(r, Err(super::Rejection::ForeignSource { .. })),
        "{r:?}"
    );
}

#[test]
fn impossible_readings_are_refused_and_a_robot_that_keeps_sending_them_has_a_sensor_fault() {
    let m = strict();
    m.set_online("j-1", true);
    assert!(m
        .apply("j-1", &sample("j-1", 0, 0.1), now(), false, AGENT)
        .is_ok());
    let after = m.admission().sensor_fault_after;
    for (i, q) in [100.0, 1e308, -7.0]
        .iter()
        .cycle()
        .take(after as usize)
        .enumerate()
    {
        let r = m.apply("j-1", &sample("j-1", 1 + i as u64, *q), now(), false, AGENT);
        assert!(
            matches!(r, Err(super::Rejection::Implausible { .. })),
            "{r:?}"
        );
        let faulted = m.state("j-1").and_then(|s| s.sensor_fault).is_some();
        assert_eq!(faulted, i as u64 + 1 >= after, "after {} readings", i + 1);
    }
    let s = m.state("j-1").unwrap_or_else(|| unreachable!("mirrored"));
    assert!(
        (s.joints.position[0] - 0.1).abs() < 1e-12,
        "the last plausible state stays"
    );
    assert_eq!(s.counters.implausible, after);
    assert_eq!(m.summary().admission.sensor_faults, 1);
    let events = m.take_sensor_events();
    assert_eq!(events.len(), 1);
    assert_eq!(events[0].robot, "j-1");
    assert!(events[0]
        .fault
        .as_ref()
        .is_some_and(|f| f.stream == "joints"));
    // A plausible reading clears it.
    assert!(m
        .apply("j-1", &sample("j-1", 20, 0.2), now(), false, AGENT)
        .is_ok());
    assert!(m.state("j-1").is_some_and(|s| s.sensor_fault.is_none()));
    let events = m.take_sensor_events();
    assert_eq!(events.len(), 1);
    assert!(events[0].fault.is_none());
}

#[test]
fn a_seq_jump_beyond_the_window_restarts_the_sequence_instead_of_counting_it_lost() {
    let m = strict();
    m.set_online("j-1", true);
    let t = now();
    for (i, seq) in [0, 1, u64::MAX / 2 + 1, u64::MAX / 2 + 2, 5, 8]
        .into_iter()
        .enumerate()
    {
        let r = m.apply("j-1", &sample("j-1", seq, 0.0), t + i as u64, false, AGENT);
        assert!(r.is_ok(), "{r:?}");
    }
    let s = m.state("j-1").unwrap_or_else(|| unreachable!("mirrored"));
    // 2^63 is a restart, so is the way back to 5; only 6 and 7 are lost.
    assert_eq!(s.counters.lost, 2);
    assert_eq!(s.counters.seq_resets, 2);
    assert_eq!(m.summary().lost, 2);
    assert_eq!(m.summary().admission.seq_resets, 2);
    let seqs = s
        .counters
        .joints_seq
        .unwrap_or_else(|| unreachable!("joints"));
    assert_eq!(
        (seqs.first, seqs.last),
        (5, 8),
        "the range restarts with the sequence"
    );
    // The window grows with the time since the stream's last sample: 10 s at 50 Hz is loss.
    let later = t + 10_000_000_000;
    assert!(m
        .apply("j-1", &sample("j-1", 508, 0.0), later, false, AGENT)
        .is_ok());
    let s = m.state("j-1").unwrap_or_else(|| unreachable!("mirrored"));
    assert_eq!((s.counters.lost, s.counters.seq_resets), (2 + 499, 2));
}

#[test]
fn a_stamp_from_the_future_is_refused_and_a_stale_one_stays_out_of_the_latency() {
    let m = strict();
    m.set_online("j-1", true);
    let t = now();
    let r = m.apply(
        "j-1",
        &joints_stamped("j-1", 0, 0.0, 1 << 63),
        t,
        false,
        AGENT,
    );
    assert!(
        matches!(r, Err(super::Rejection::FutureStamp { .. })),
        "{r:?}"
    );
    let r = m.apply(
        "j-1",
        &joints_stamped("j-1", 1, 0.0, t - 60_000_000_000),
        t,
        false,
        AGENT,
    );
    assert!(r.is_ok(), "{r:?}");
    let sum = m.summary();
    assert_eq!(
        sum.latency.count, 0,
        "a minute-old stamp is no latency figure"
    );
    assert_eq!(sum.admission.stale_stamps, 1);
    assert_eq!(sum.rejected.get("future_stamp"), Some(&1));
}

#[test]
fn robots_gone_longer_than_the_eviction_time_are_forgotten() {
    let m = Mirror::with_admission(super::Admission {
        evict_after: Some(std::time::Duration::from_secs(60)),
        ..super::Admission::default()
    });
    for r in ["a-1", "b-1"] {
        m.set_online(r, true);
        assert!(m.apply(r, &sample(r, 0, 0.0), now(), false, AGENT).is_ok());
    }
    m.set_online("b-1", false);
    assert!(m.evict_gone(now() + 59_000_000_000).is_empty());
    assert_eq!(m.evict_gone(now() + 61_000_000_000), vec!["b-1".to_owned()]);
    assert_eq!(m.robot_ids(), vec!["a-1".to_owned()]);
    assert_eq!(m.summary().admission.evicted, 1);
    // Gone, its telemetry no longer creates it without a new announcement.
    let r = m.apply("b-1", &sample("b-1", 1, 0.0), now(), false, AGENT);
    assert!(matches!(r, Err(super::Rejection::Unannounced(_))), "{r:?}");
}
