//! (Integration tests unwrap freely: a panic is the failure report; each test is one scenario.)
#![allow(clippy::unwrap_used, clippy::too_many_lines)]
//! The deployed models online: the committed GA-BP drive-fault classifier and PSO-BP gripper
//! model served by a real `cloud-analytics registry`, run by twin-core on live telemetry.

use std::sync::Arc;
use std::time::{Duration, Instant};

use meshlink::publish::TypedPublisher;
use models::ModelDocument;
use parking_lot::Mutex;
use protocol::keys;
use protocol::messages::analytics::{ClampReply, ClampRequest, Diagnosis};
use protocol::messages::command::{CommandHeader, DriveFault, TwistCommand};
use protocol::messages::telemetry::Event;
use protocol::messages::twin::TwinState;
use twinmesh_tests::{registry_copy, session, wait_for, Mesh};

async fn diagnosis(s: &zenoh::Session, robot: &str) -> Option<Diagnosis> {
    meshlink::query::get_one::<Diagnosis>(s, &keys::twin_diagnosis(robot), Duration::from_secs(1))
        .await
        .ok()
}

/// Collects the alarm events of `robot`.
async fn alarms(
    s: &zenoh::Session,
    robot: &str,
) -> (Arc<Mutex<Vec<Event>>>, zenoh::pubsub::Subscriber<()>) {
    let seen = Arc::new(Mutex::new(Vec::new()));
    let sink = Arc::clone(&seen);
    let sub = s
        .declare_subscriber(keys::twin_alarms(robot))
        .callback(move |sample| {
            if let Ok(e) = protocol::decode::<Event>(&sample.payload().to_bytes()) {
                sink.lock().push(e);
            }
        })
        .await
        .unwrap();
    (seen, sub)
}

#[tokio::test(flavor = "multi_thread")]
async fn an_injected_f3_is_diagnosed_within_seconds_and_a_new_model_version_is_picked_up() {
    let _g = twinmesh_tests::serial().await;
    let dir = registry_copy("diag");
    let mut mesh = Mesh::twin();
    mesh.agent("jackal", "jd", &[]);
    let mut reg = mesh.registry(&dir);
    let s = session(&mesh.endpoint()).await;
    wait_for(Duration::from_secs(15), "jd mirrored", || async {
        meshlink::query::get_one::<TwinState>(&s, &keys::twin_state("jd"), Duration::from_secs(1))
            .await
            .ok()
    })
    .await;
    // Keep the jackal driving straight at 0.5 m/s (the diagnosis is of a moving drive).
    let twist = TypedPublisher::<TwistCommand>::command(&s, "jd")
        .await
        .unwrap();
    let driver = tokio::spawn(async move {
        loop {
            let _ = twist
                .put(&TwistCommand {
                    header: CommandHeader::now("test"),
                    linear: 0.5,
                    angular: 0.0,
                    timeout_s: 1.0,
                })
                .await;
            tokio::time::sleep(Duration::from_millis(200)).await;
        }
    });
    let (seen, _sub) = alarms(&s, "jd").await;
    let normal = wait_for(
        Duration::from_secs(30),
        "a normal diagnosis of jd",
        || async {
            diagnosis(&s, "jd")
                .await
                .filter(|d| d.fault == DriveFault::F0 && d.windows >= 8)
        },
    )
    .await;
    assert_eq!(normal.model, "drive-faults");
    assert_eq!(normal.model_version, 1);
    assert!(reg.is_running(), "{}", reg.log());

    let out = mesh.twinctl(&["fault", "jd", "F3", "--severity", "0.6"]);
    assert!(out.success, "{}{}", out.stdout, out.stderr);
    let injected = Instant::now();
    let f3 = wait_for(Duration::from_secs(10), "jd diagnosed F3", || async {
        diagnosis(&s, "jd")
            .await
            .filter(|d| d.fault == DriveFault::F3)
    })
    .await;
    let after = injected.elapsed();
    assert!(f3.probabilities[3] > 0.5, "{f3:?}");
    wait_for(
        Duration::from_secs(5),
        "the diagnosis.fault alarm",
        || async {
            seen.lock()
                .iter()
                .find(|e| e.code == "diagnosis.fault" && e.message.contains("F3"))
                .cloned()
        },
    )
    .await;
    eprintln!(
        "F3 diagnosed {:.1} s after the injection",
        after.as_secs_f64()
    );

    // A new version (the same network, re-published) is announced and the twin switches.
    let v1 = dir.join("drive-faults/v1.json");
    let out = mesh.tool(
        "cloud-analytics",
        &["model", "publish", v1.to_str().unwrap()],
        Duration::from_secs(60),
    );
    assert!(
        out.success && out.stdout.contains("drive-faults v2"),
        "{}{}",
        out.stdout,
        out.stderr
    );
    assert!(dir.join("drive-faults/v2.json").exists());
    wait_for(
        Duration::from_secs(10),
        "the twin on drive-faults v2",
        || async { diagnosis(&s, "jd").await.filter(|d| d.model_version == 2) },
    )
    .await;
    // A broken document is refused with the reason and the registry keeps serving.
    let bad = dir.join("broken.json");
    std::fs::write(
        &bad,
        br#"{"schema":"twinmesh.model","version":1,"name":"drive-faults"}"#,
    )
    .unwrap();
    let out = mesh.tool(
        "cloud-analytics",
        &["model", "publish", bad.to_str().unwrap()],
        Duration::from_secs(60),
    );
    assert!(
        !out.success && out.stderr.contains("not a model document"),
        "{}",
        out.stderr
    );
    let out = mesh.tool(
        "cloud-analytics",
        &["model", "get", "drive-faults"],
        Duration::from_secs(60),
    );
    assert!(
        out.success && out.stdout.contains("drive-faults v2"),
        "{}{}",
        out.stdout,
        out.stderr
    );
    driver.abort();
    let _ = std::fs::remove_dir_all(&dir);
}

#[tokio::test(flavor = "multi_thread")]
async fn adaptive_clamping_stays_below_the_damage_level_and_a_current_mismatch_raises_an_alarm() {
    let _g = twinmesh_tests::serial().await;
    let dir = registry_copy("clamp");
    let mut mesh = Mesh::twin();
    mesh.agent("wiring7", "wc", &[]);
    let _reg = mesh.registry(&dir);
    let s = session(&mesh.endpoint()).await;
    let request = ClampRequest {
        cable_diameter_mm: 2.0,
        margin_ma: Some(5.0),
    };
    let clamp: ClampReply = wait_for(Duration::from_secs(20), "a clamping answer", || async {
        meshlink::query::call::<_, ClampReply>(
            &s,
            &keys::twin_clamp("wc"),
            &request,
            Duration::from_secs(1),
        )
        .await
        .ok()
    })
    .await;
    assert!(clamp.predicted_current_ma <= 50.0 + 1e-9, "{clamp:?}");
    let out = mesh.twinctl(&["clamp", "wc", "--cable-mm", "2.0"]);
    assert!(
        out.success && out.stdout.contains("gripper-current v1"),
        "{}{}",
        out.stdout,
        out.stderr
    );
    assert!((10.0..=100.0).contains(&clamp.opening_pct), "{clamp:?}");
    // The gripper closes at that opening on the 2 mm cable: the measured current stays below
    // the 55 mA damage level and near the prediction.
    let out = mesh.twinctl(&[
        "gripper",
        "wc",
        "--opening-pct",
        &format!("{}", clamp.opening_pct),
        "--cable-mm",
        "2.0",
    ]);
    assert!(out.success, "{}{}", out.stdout, out.stderr);
    let g = wait_for(
        Duration::from_secs(10),
        "the gripper at the clamping opening",
        || async {
            meshlink::query::get_one::<TwinState>(
                &s,
                &keys::twin_state("wc"),
                Duration::from_secs(1),
            )
            .await
            .ok()
            .and_then(|st| st.gripper)
            .filter(|g| {
                g.gripping
                    && g.commanded_pct
                        .is_some_and(|c| (c - clamp.opening_pct).abs() < 1e-6)
            })
        },
    )
    .await;
    tokio::time::sleep(Duration::from_millis(500)).await;
    let g =
        meshlink::query::get_one::<TwinState>(&s, &keys::twin_state("wc"), Duration::from_secs(1))
            .await
            .ok()
            .and_then(|st| st.gripper)
            .unwrap_or(g);
    assert!(g.current_ma < 55.0, "{g:?}");
    // The emulator draws each grip's contact stiffness from N(1, 8 %) (cables differ): the
    // measured current may differ from the prediction by 3 standard deviations of the contact
    // part (above the 10 mA idle and 0.08 mA/% spring currents), plus 1 mA of noise.
    let contact_ma = clamp.predicted_current_ma - 10.0 - 0.08 * clamp.opening_pct;
    let tolerance = 3.0 * 0.08 * contact_ma.max(0.0) + 1.0;
    assert!(
        (g.current_ma - clamp.predicted_current_ma).abs() < tolerance,
        "{g:?} vs {clamp:?} (tolerance {tolerance:.1} mA)"
    );
    // A bad request names the problem.
    let err = meshlink::query::get_one::<ClampReply>(
        &s,
        &format!("{}?cable_diameter_mm=-1", keys::twin_clamp("wc")),
        Duration::from_secs(2),
    )
    .await
    .unwrap_err();
    assert!(
        err.to_string()
            .contains("cable_diameter_mm -1 must be positive"),
        "{err}"
    );

    // A model whose predictions are 20 mA off (a miscalibrated deployment) is published: the
    // measured current no longer matches and the twin raises the mismatch alarm.
    let (seen, _sub) = alarms(&s, "wc").await;
    let mut doc: ModelDocument =
        protocol::decode(&std::fs::read(dir.join("gripper-current/v1.json")).unwrap()).unwrap();
    if let models::Task::Regression { output_scaler, .. } = &mut doc.task {
        output_scaler.offset[0] += 20.0;
    }
    let shifted = dir.join("shifted.json");
    std::fs::write(&shifted, protocol::encode(&doc).unwrap()).unwrap();
    let out = mesh.tool(
        "cloud-analytics",
        &["model", "publish", shifted.to_str().unwrap()],
        Duration::from_secs(60),
    );
    assert!(
        out.success && out.stdout.contains("gripper-current v2"),
        "{}{}",
        out.stdout,
        out.stderr
    );
    let alarm = wait_for(
        Duration::from_secs(15),
        "the current mismatch alarm",
        || async {
            seen.lock()
                .iter()
                .find(|e| e.code == "gripper.current_mismatch")
                .cloned()
        },
    )
    .await;
    assert!(
        alarm.message.contains("gripper-current v2"),
        "{}",
        alarm.message
    );
    let _ = std::fs::remove_dir_all(&dir);
}
