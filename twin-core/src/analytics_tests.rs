//! The analytics consumer below the process level: model installation, the vote, the moving
//! test, the diagnosis service.

use protocol::messages::twin::ErrorReply;

use super::*;

fn committed(name: &str) -> ModelDocument {
    let text = match name {
        "drive-faults" => include_str!("../../data/models/drive-faults/v1.json"),
        _ => include_str!("../../data/models/gripper-current/v1.json"),
    };
    protocol::decode(text.as_bytes()).unwrap_or_else(|e| unreachable!("{name}: {e}"))
}

fn error_of(r: &ServiceReply) -> ErrorReply {
    match r {
        ServiceReply::Err(bytes) => protocol::decode(bytes).unwrap_or_else(|e| unreachable!("{e}")),
        ServiceReply::Ok { key, .. } => unreachable!("an answer on {key}, not an error"),
    }
}

#[test]
fn the_committed_models_install_once_and_a_misfit_is_refused() {
    let d = Deployed::default();
    assert_eq!(d.version("drive-faults"), None);
    assert_eq!(d.predict_gripper_current(2.0, 40.0), None);
    assert_eq!(d.install(committed("drive-faults")), Ok(true));
    assert_eq!(d.install(committed("gripper-current")), Ok(true));
    assert_eq!(d.version("drive-faults"), Some(1));
    assert!(d.has_drive.load(Ordering::Acquire) && d.has_gripper.load(Ordering::Acquire));
    // The same version again changes nothing.
    assert_eq!(d.install(committed("drive-faults")), Ok(false));
    let (ma, v) = d
        .predict_gripper_current(2.0, 40.0)
        .unwrap_or_else(|| unreachable!("a prediction"));
    assert!(ma.is_finite() && ma > 0.0 && v == 1, "{ma} mA v{v}");
    // The gripper network under the drive model's name has the wrong shape.
    let mut misfit = committed("gripper-current");
    misfit.name = "drive-faults".into();
    misfit.model_version = 9;
    let e = d.install(misfit).unwrap_err();
    assert!(e.contains("wrong shape"), "{e}");
    assert_eq!(
        d.version("drive-faults"),
        Some(1),
        "the misfit is not installed"
    );
    let mut unknown = committed("gripper-current");
    unknown.name = "arm-wear".into();
    assert_eq!(
        d.install(unknown).unwrap_err(),
        "the twin runs no model named `arm-wear`"
    );
}

#[test]
fn the_reported_fault_is_the_strict_majority_of_the_last_windows() {
    let mut w = DriveWindow::default();
    assert_eq!(w.vote(3), [0, 0, 0, 1, 0, 0]);
    assert_eq!(w.reported, 3, "one window of one is a majority");
    w.vote(0);
    assert_eq!(w.reported, 3, "a tie keeps what is reported");
    w.vote(0);
    assert_eq!(w.reported, 0, "two of three");
    for _ in 0..3 {
        w.vote(2);
    }
    // The last five: 0, 0, 2, 2, 2.
    assert_eq!(w.votes.len(), VOTE_WINDOWS);
    assert_eq!(w.reported, 2);
    assert_eq!(w.windows, 6);
    // An out-of-range class counts as the last one.
    assert_eq!(w.vote(17)[5], 1);
}

#[test]
fn a_window_at_rest_is_not_moving_and_a_driving_one_is() {
    let base = RobotKind::Jackal.description();
    let radius = base
        .mobile_base
        .as_ref()
        .map_or(0.098, |b| b.wheel_radius_m);
    let window = |wheel_rad_s: f64| {
        let mut w = DriveWindow::default();
        for seq in 0..4 {
            w.samples.push_back(DriveState {
                header: crate::testing::header("j", RobotKind::Jackal, seq),
                motors: (0..4)
                    .map(|i| protocol::messages::telemetry::MotorState {
                        name: format!("m{i}"),
                        current_a: 1.0,
                        voltage_v: 24.0,
                        wheel_speed_rad_s: if i % 2 == 0 {
                            wheel_rad_s
                        } else {
                            -wheel_rad_s
                        },
                        encoder_count: 0,
                    })
                    .collect(),
                pose: protocol::messages::telemetry::Pose2D::default(),
                twist: protocol::messages::telemetry::Twist::default(),
                command_stamp_ns: None,
                fix: None,
                bench: None,
            });
        }
        w
    };
    assert!(window(0.0).surface_speed_m_s() < MOVING_M_S);
    let driving = window(0.5 / radius);
    assert!((driving.surface_speed_m_s() - 0.5).abs() < 1e-9);
}

#[test]
fn the_diagnosis_service_says_why_it_has_none_and_answers_owned_robots() {
    let deployed = Deployed::default();
    let latest = Latest::default();
    let shard = Shard::whole("t1");
    let one =
        zenoh::key_expr::KeyExpr::new("twin/j-1/diagnosis").unwrap_or_else(|e| unreachable!("{e}"));
    let all = zenoh::key_expr::KeyExpr::new(keys::TWIN_DIAGNOSIS_ALL)
        .unwrap_or_else(|e| unreachable!("{e}"));
    let r = diagnosis(&one, &latest, &deployed, &shard);
    assert_eq!(r.len(), 1);
    let e = error_of(&r[0]);
    assert_eq!(e.code, ErrorCode::NoDiagnosis);
    assert!(
        e.message.contains("no drive-faults model is deployed"),
        "{}",
        e.message
    );
    assert!(diagnosis(&all, &latest, &deployed, &shard).is_empty());
    assert_eq!(deployed.install(committed("drive-faults")), Ok(true));
    let e = error_of(&diagnosis(&one, &latest, &deployed, &shard)[0]);
    assert!(e.message.contains("no diagnosis yet"), "{}", e.message);
    latest.lock().insert("j-1".into(), b"{\"doc\":1}".to_vec());
    latest.lock().insert("j-2".into(), b"{\"doc\":2}".to_vec());
    let r = diagnosis(&one, &latest, &deployed, &shard);
    assert!(
        matches!(&r[..], [ServiceReply::Ok { key, payload }] if key == "twin/j-1/diagnosis" && payload == b"{\"doc\":1}"),
        "{r:?}"
    );
    assert_eq!(diagnosis(&all, &latest, &deployed, &shard).len(), 2);
}
