//! (Integration tests unwrap freely: a panic is the failure report; each test is one scenario.)
#![allow(clippy::unwrap_used, clippy::too_many_lines)]
//! The harness wiring task end to end: the example blueprint (`deploy/blueprints/harness-a.toml`,
//! 3 segments around 12 pillars) laid by `twinctl wire` on an emulated wiring robot through a
//! real twin-core, with the committed PSO-BP gripper model served by a real registry.

use std::sync::Arc;
use std::time::Duration;

use parking_lot::Mutex;
use protocol::keys;
use protocol::messages::wiring::{TaskProgress, WireReport};
use twinmesh_tests::{registry_copy, session, twin_state, wait_for, workspace_root, Mesh};

#[tokio::test(flavor = "multi_thread")]
async fn the_example_blueprint_is_laid_end_to_end_and_a_bad_one_is_refused() {
    let _g = twinmesh_tests::serial().await;
    let dir = registry_copy("wire");
    let mut mesh = Mesh::twin();
    mesh.agent("wiring7", "w1", &[]);
    let _reg = mesh.registry(&dir);
    let s = session(&mesh.endpoint()).await;
    wait_for(Duration::from_secs(20), "w1 mirrored online", || async {
        twin_state(&s, "w1").await.filter(|st| st.online)
    })
    .await;
    wait_for(
        Duration::from_secs(20),
        "the gripper model deployed",
        || async {
            meshlink::query::get_one::<protocol::messages::analytics::ClampReply>(
                &s,
                &format!("{}?cable_diameter_mm=2.0", keys::twin_clamp("w1")),
                Duration::from_secs(1),
            )
            .await
            .ok()
        },
    )
    .await;
    let example = workspace_root().join("deploy/blueprints/harness-a.toml");

    // A bad blueprint: the error names the segment and the field; nothing moves.
    let bad = dir.join("bad.toml");
    let text = std::fs::read_to_string(&example).unwrap();
    std::fs::write(&bad, text.replace("pillar = \"A13\"", "pillar = \"Z99\"")).unwrap();
    let out = mesh.twinctl(&["wire", "w1", "--blueprint", &bad.display().to_string()]);
    assert!(!out.success);
    assert!(
        out.stderr
            .contains("bad_blueprint: segment W3: route[2].pillar: no pillar `Z99`"),
        "{}",
        out.stderr
    );

    // Progress as it runs.
    let seen: Arc<Mutex<Vec<TaskProgress>>> = Arc::default();
    let sink = Arc::clone(&seen);
    let _sub = s
        .declare_subscriber(keys::twin_task("w1"))
        .callback(move |sample| {
            if let Ok(p) = protocol::decode::<TaskProgress>(&sample.payload().to_bytes()) {
                sink.lock().push(p);
            }
        })
        .await
        .unwrap();
    let out = mesh.tool(
        "twinctl",
        &[
            "--json",
            "wire",
            "w1",
            "--blueprint",
            &example.display().to_string(),
            // Each grip's contact differs from the model's by a seeded draw (8 % spread of
            // the contact current, about 3 mA per sigma on the thickest cable): the default
            // 5 mA margin below the damage level let one grip in about five trip the
            // over-current interlock. 10 mA covers three sigma.
            "--margin-ma",
            "10",
        ],
        Duration::from_secs(600),
    );
    assert!(out.success, "{}{}", out.stdout, out.stderr);
    let r: WireReport = serde_json::from_str(out.stdout.trim()).unwrap();
    assert!(r.completed && !r.rehearse_only, "{r:?}");
    assert_eq!(r.segments.len(), 3);
    let pillars: usize = r.segments.iter().map(|s| s.pillars).sum();
    assert!(pillars >= 12, "{pillars}");
    for seg in &r.segments {
        let (ours, fixed) = (&seg.policies[0], &seg.policies[1]);
        assert_eq!(
            (ours.policy.as_str(), fixed.policy.as_str()),
            ("coordinated", "fixed_rail")
        );
        assert_eq!(ours.interruptions, 0, "{seg:?}");
        assert!(fixed.interruptions > ours.interruptions, "{seg:?}");
        assert!(seg.rehearsal_passed && seg.completed, "{seg:?}");
        assert!(seg.min_clearance_mm.unwrap() > 5.0, "{seg:?}");
        // Adaptive clamping: the model's opening, its prediction below the damage level.
        assert!(
            seg.opening_pct.is_some() && seg.predicted_current_ma.unwrap() < 55.0,
            "{seg:?}"
        );
        assert!(
            seg.max_current_ma.unwrap() > 10.0,
            "the gripper held the cable: {seg:?}"
        );
        // Seed 000's 1:1 check: the laid cable follows the planned path.
        let (max, rms) = (seg.deviation_max_mm.unwrap(), seg.deviation_rms_mm.unwrap());
        assert!(max < 15.0 && rms < max, "{seg:?}");
        assert!(seg.duration_s.unwrap() > 0.0);
    }
    // The task's progress went out while it ran, and the twin's state keeps the last.
    let seen = seen.lock().clone();
    assert!(
        seen.iter().any(|p| p.state == "executing"
            && p.phase.as_deref() == Some("route")
            && p.pillar.is_some()
            && p.rail.is_some()),
        "{} progress documents",
        seen.len()
    );
    let st = twin_state(&s, "w1").await.unwrap();
    let task = st.task.unwrap();
    assert_eq!((task.state.as_str(), task.segment.as_str()), ("done", "W3"));
    assert!((task.percent - 100.0).abs() < 1e-9);
    let rail = st.rail.unwrap();
    assert!((rail.position_m - st.joints.position[0]).abs() < 1e-12);
    let _ = std::fs::remove_dir_all(&dir);
}
