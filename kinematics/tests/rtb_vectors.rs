//! Our FK against test vectors from an independent implementation (Robotics Toolbox for
//! Python, `testdata/gen_rtb_vectors.py`), and IK round trips on the same configurations.
#![allow(clippy::unwrap_used)]

use kinematics::ik::{jetcobot, wiring7};
use kinematics::Chain;
use protocol::RobotKind;

#[test]
fn fk_matches_robotics_toolbox_for_python() {
    let doc: serde_json::Value =
        serde_json::from_str(include_str!("../testdata/rtb_fk_vectors.json")).unwrap();
    let vectors = doc["vectors"].as_array().unwrap();
    assert_eq!(vectors.len(), 100);
    let mut worst: f64 = 0.0;
    for v in vectors {
        let kind: RobotKind = v["kind"].as_str().unwrap().parse().unwrap();
        let q: Vec<f64> = v["joints"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        let m = v["flange"].as_array().unwrap();
        let ours = Chain::of(kind).unwrap().fk(&q).unwrap().to_homogeneous();
        for r in 0..4 {
            for c in 0..4 {
                let theirs = m[r][c].as_f64().unwrap();
                worst = worst.max((ours[(r, c)] - theirs).abs());
            }
        }
        // IK of the toolbox's pose finds the configuration back (with it as the previous one).
        let target = Chain::of(kind).unwrap().fk(&q).unwrap();
        let sol = match kind {
            RobotKind::Jetcobot => jetcobot::solve(&target, Some(&q)).unwrap(),
            _ => wiring7::solve_at_rail(&target, q[0], Some(&q))
                .map(|c| kinematics::ik::IkSolution {
                    joints: c[0].clone(),
                    candidates: c,
                })
                .unwrap(),
        };
        assert!(
            sol.candidates
                .iter()
                .any(|c| c.iter().zip(&q).all(|(a, b)| (a - b).abs() < 1e-6)),
            "{kind} {q:?}"
        );
    }
    assert!(
        worst < 1e-12,
        "largest difference from the toolbox: {worst:e}"
    );
}
