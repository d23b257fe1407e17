//! The planner checked by a third party: coal (Pinocchio's collision library, FCL's successor)
//! is given the same robot shapes, cell and allowed pairs (`planning::peers`,
//! `tests/python/planning_peers.py`); it agrees with our exact check on seeded random
//! configurations, and every trajectory the planner answers on its sphere lanes is free under
//! coal along its whole timed spline.

use planning::collision::CollisionWorld;
use planning::plan::{plan, Goal};
use planning::rrt::RrtOptions;
use planning::spheres::{SphereParams, SphereWorld};
use protocol::RobotKind;
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

#[test]
fn planned_trajectories_are_collision_free_under_coal() {
    let dir = std::env::temp_dir().join(format!("twinmesh-{}-peers", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // The URDFs' `package://<model>/...` meshes: each model folder is a package.
    let pkg = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots");
    let script = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("python/planning_peers.py");
    for kind in [RobotKind::Jetcobot, RobotKind::Ur5, RobotKind::Wiring7] {
        let scene = planning::scene::default_placed(kind).unwrap();
        let world = CollisionWorld::new(kind, &scene).unwrap();
        let fast = SphereWorld::new(world.clone(), SphereParams::default()).unwrap();
        let limits = kind.description().limits();
        let mut rng = StdRng::seed_from_u64(2024);
        let mut sample = || -> Vec<f64> {
            limits
                .iter()
                .map(|&(lo, hi)| rng.random_range(lo..hi))
                .collect()
        };
        let mut problems = Vec::new();
        while problems.len() < 12 {
            let (a, b) = (sample(), sample());
            if world.check(&a).is_none() && world.check(&b).is_none() {
                problems.push((a, b));
            }
        }
        let samples: Vec<Vec<Vec<f64>>> = problems
            .iter()
            .enumerate()
            .map(|(i, (a, b))| {
                let o = RrtOptions {
                    seed: i as u64 + 1,
                    ..RrtOptions::default()
                };
                let p = plan(&fast, kind, a, &Goal::Joints(b.clone()), &o)
                    .unwrap_or_else(|e| panic!("{kind}: problem {i}: {e}"));
                planning::peers::trajectory_samples(a, &p.trajectory)
            })
            .collect();
        let doc = planning::peers::problem(kind, &scene, &world, &problems, &samples, &pkg);
        let (input, output) = (
            dir.join(format!("{kind}.json")),
            dir.join(format!("{kind}-answer.json")),
        );
        std::fs::write(&input, doc.to_string()).unwrap();
        twinmesh_tests::run_ok(
            std::process::Command::new("python3")
                .arg(&script)
                .arg("--check-only")
                .arg(&input)
                .arg(&output),
        );
        let answer: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&output).unwrap()).unwrap();
        assert_eq!(
            answer["probe_agree"], answer["probe"],
            "{kind}: coal and our exact check disagree on some configurations: {answer}"
        );
        let ours = answer["ours_under_coal"].as_array().unwrap();
        assert_eq!(ours.len(), problems.len());
        for (i, o) in ours.iter().enumerate() {
            assert!(
                o["samples"].as_u64().unwrap() > 10,
                "{kind}: problem {i}: {o}"
            );
            assert_eq!(
                o["colliding"], 0,
                "{kind}: problem {i}: our trajectory collides under coal: {o}"
            );
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}
