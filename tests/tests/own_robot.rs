//! (Integration tests unwrap freely: a panic is the failure report; each test is one scenario.)
#![allow(clippy::unwrap_used, clippy::too_many_lines)]
//! A robot model the code has never seen, through the real binaries and Zenoh: the test writes
//! a 7-joint arm (a standard D-H chain of its own) as a bare vendor folder (a URDF and an STL
//! mesh, no `model.toml`) into a temp dir; `edge-agent --models <dir> --model <name>`
//! emulates it; a twin-core started without it fetches it from the agent; then FK against the
//! test's own D-H computation, an IK round trip, a plan whose every point the test re-checks,
//! an emulated execution and the mirror at the goal.

use std::fmt::Write as _;
use std::time::Duration;

use nalgebra::{Isometry3, Rotation3, Translation3, UnitQuaternion, Vector3};
use protocol::messages::twin::{
    FkReply, FkRequest, IkReply, IkRequest, PlanGoal, PlanOptionsDoc, PlanReply, PlanRequest,
    PoseDoc,
};
use protocol::{keys, RobotKind};
use twinmesh_tests::{scratch_dir, session, wait_mirrored, Mesh};

/// The test's arm: standard D-H rows (a m, alpha rad, d m) of a 7-joint arm with
/// alternating axes, and its joint limits (rad).
const DH: [(f64, f64, f64); 7] = [
    (0.0, -std::f64::consts::FRAC_PI_2, 0.34),
    (0.0, std::f64::consts::FRAC_PI_2, 0.0),
    (0.0, std::f64::consts::FRAC_PI_2, 0.40),
    (0.0, -std::f64::consts::FRAC_PI_2, 0.0),
    (0.0, -std::f64::consts::FRAC_PI_2, 0.40),
    (0.0, std::f64::consts::FRAC_PI_2, 0.0),
    (0.0, 0.0, 0.126),
];
const LIMIT: f64 = 2.9;

/// The flange pose by the D-H product, computed here (not by Twinmesh's code).
fn dh_fk(q: &[f64]) -> Isometry3<f64> {
    let mut t = Isometry3::identity();
    for (&(a, alpha, d), &qi) in DH.iter().zip(q) {
        t *= Isometry3::from_parts(
            Translation3::identity(),
            UnitQuaternion::from_axis_angle(&Vector3::z_axis(), qi),
        ) * Isometry3::translation(a, 0.0, d)
            * Isometry3::from_parts(
                Translation3::identity(),
                UnitQuaternion::from_axis_angle(&Vector3::x_axis(), alpha),
            );
    }
    t
}

/// An ASCII STL box of half-sizes `h` centred at the origin: per axis and side, the face's
/// four corners turned about the outward normal, two triangles each.
fn stl_box(h: [f64; 3]) -> String {
    let mut s = String::from("solid base\n");
    for axis in 0..3 {
        let (u, w) = ((axis + 1) % 3, (axis + 2) % 3);
        for side in [-1.0, 1.0] {
            let corner = |a: f64, b: f64| {
                let mut p = [0.0; 3];
                p[axis] = side * h[axis];
                // Counter-clockwise seen from outside on either side.
                p[u] = a * h[u];
                p[w] = side * b * h[w];
                p
            };
            let quad = [
                corner(-1.0, -1.0),
                corner(1.0, -1.0),
                corner(1.0, 1.0),
                corner(-1.0, 1.0),
            ];
            for tri in [[0, 1, 2], [0, 2, 3]] {
                s.push_str("facet normal 0 0 0\nouter loop\n");
                for i in tri {
                    let p = quad[i];
                    let _ = writeln!(s, "vertex {} {} {}", p[0], p[1], p[2]);
                }
                s.push_str("endloop\nendfacet\n");
            }
        }
    }
    s.push_str("endsolid base\n");
    s
}

/// The URDF of the D-H chain: joint i at D-H frame i-1 about its z, the fixed part of row i
/// in the origin of joint i+1 (or of the flange), a sphere of collision on each link.
fn urdf(name: &str) -> String {
    let mut out = format!("<robot name=\"{name}\">\n  <link name=\"base_link\">\n    <visual><geometry><mesh filename=\"package://{name}_description/meshes/base.stl\"/></geometry></visual>\n    <collision><origin xyz=\"0 0 -0.05\"/><geometry><mesh filename=\"package://{name}_description/meshes/base.stl\"/></geometry></collision>\n  </link>\n");
    let mut parent = "base_link".to_owned();
    let mut origin = (0.0, 0.0, 0.0);
    for (i, &(a, alpha, d)) in DH.iter().enumerate() {
        let link = format!("link{}", i + 1);
        let _ = writeln!(
            out,
            "  <link name=\"{link}\"><collision><geometry><sphere radius=\"0.03\"/></geometry></collision></link>"
        );
        let _ = writeln!(
            out,
            "  <joint name=\"j{}\" type=\"revolute\"><parent link=\"{parent}\"/><child link=\"{link}\"/><origin xyz=\"{} 0 {}\" rpy=\"{} 0 0\"/><axis xyz=\"0 0 1\"/><limit lower=\"{}\" upper=\"{}\" velocity=\"1.5\" effort=\"50\"/></joint>",
            i + 1,
            origin.0,
            origin.2,
            origin.1,
            -LIMIT,
            LIMIT
        );
        parent = link;
        origin = (a, alpha, d);
    }
    let _ = write!(
        out,
        "  <link name=\"flange\"/>\n  <joint name=\"flange_mount\" type=\"fixed\"><parent link=\"{parent}\"/><child link=\"flange\"/><origin xyz=\"{} 0 {}\" rpy=\"{} 0 0\"/></joint>\n</robot>\n",
        origin.0, origin.2, origin.1
    );
    out
}

fn pose_doc(t: &Isometry3<f64>) -> PoseDoc {
    let m = t.rotation.to_rotation_matrix();
    let m = m.matrix();
    PoseDoc {
        position_m: [t.translation.x, t.translation.y, t.translation.z],
        rotation: [
            [m[(0, 0)], m[(0, 1)], m[(0, 2)]],
            [m[(1, 0)], m[(1, 1)], m[(1, 2)]],
            [m[(2, 0)], m[(2, 1)], m[(2, 2)]],
        ],
    }
}

fn pose_of(d: &PoseDoc) -> Isometry3<f64> {
    let r = d.rotation;
    let m = nalgebra::Matrix3::new(
        r[0][0], r[0][1], r[0][2], r[1][0], r[1][1], r[1][2], r[2][0], r[2][1], r[2][2],
    );
    Isometry3::from_parts(
        Translation3::new(d.position_m[0], d.position_m[1], d.position_m[2]),
        UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(m)),
    )
}

fn close(a: &Isometry3<f64>, b: &Isometry3<f64>, m: f64, rad: f64) -> bool {
    (a.translation.vector - b.translation.vector).norm() < m
        && a.rotation.angle_to(&b.rotation) < rad
}

#[tokio::test(flavor = "multi_thread")]
async fn a_model_the_code_never_saw_is_emulated_fetched_solved_planned_and_executed() {
    let _serial = twinmesh_tests::serial().await;
    let name = "gen7";
    let root = scratch_dir("own-robot");
    let folder = root.join(name);
    std::fs::create_dir_all(folder.join("urdf")).unwrap();
    std::fs::create_dir_all(folder.join("meshes")).unwrap();
    std::fs::write(folder.join("urdf").join(format!("{name}.urdf")), urdf(name)).unwrap();
    std::fs::write(folder.join("meshes/base.stl"), stl_box([0.08, 0.08, 0.05])).unwrap();

    // The twin knows only the built-in kinds (and records); the agent runs the folder.
    let recording = root.join("recording");
    let mut mesh = Mesh::twin_with(&["--record", recording.to_str().unwrap()]);
    let models = root.display().to_string();
    mesh.agent(name, "g7-1", &["--models", &models]);
    let s = session(&mesh.endpoint()).await;
    // The test's process decodes the twin's documents once it has the model too: from the
    // mesh (once the agent serves it), checked against the folder's hash.
    let kind = twinmesh_tests::wait_for(Duration::from_secs(60), "the model served", || async {
        robot_models::mesh::ensure(&s, name, None, Duration::from_secs(5))
            .await
            .ok()
    })
    .await;
    let st = wait_mirrored(&s, &["g7-1"], Duration::from_secs(60)).await;
    assert!(!kind.is_built_in());
    let on_disk = robot_models::load_folder(&folder).unwrap();
    assert_eq!(
        kind.model().hash,
        on_disk.hash,
        "the fetched folder is the agent's"
    );
    let st = &st["g7-1"];
    assert_eq!(st.kind, kind);
    let names: Vec<String> = (1..=7).map(|i| format!("j{i}")).collect();
    assert_eq!(st.joints.names, names, "the inferred joints on the wire");

    // FK: the twin's flange pose equals the test's own D-H product.
    let q = [0.3, -0.4, 0.5, -1.1, 0.2, 0.7, -0.3];
    let fk: FkReply = meshlink::query::call(
        &s,
        &keys::twin_fk("g7-1"),
        &FkRequest {
            joints: Some(q.to_vec()),
        },
        Duration::from_secs(10),
    )
    .await
    .unwrap();
    let expected = dh_fk(&q);
    assert!(
        close(&pose_of(&fk.flange), &expected, 1e-9, 1e-9),
        "twin FK {:?} vs D-H {expected}",
        fk.flange
    );

    // IK round trip: the answer's D-H pose is the target, within the limits.
    let target = dh_fk(&[-0.5, 0.6, 0.2, -1.4, -0.3, 0.9, 0.4]);
    let ik: IkReply = meshlink::query::call(
        &s,
        &keys::twin_ik("g7-1"),
        &IkRequest {
            pose: pose_doc(&target),
            near: Some(st.joints.position.clone()),
        },
        Duration::from_secs(10),
    )
    .await
    .unwrap();
    assert!(
        ik.joints.iter().all(|v| v.abs() <= LIMIT),
        "{:?}",
        ik.joints
    );
    assert!(
        close(&dh_fk(&ik.joints), &target, 1e-4, 1e-3),
        "IK {:?} puts the flange at {} not {target}",
        ik.joints,
        dh_fk(&ik.joints)
    );

    // A plan to that configuration: every point within the limits, times increasing, the
    // steps between points within the velocity limit, from the mirrored joints to the goal.
    let goal = ik.joints.clone();
    let plan: PlanReply = meshlink::query::call(
        &s,
        &keys::twin_plan("g7-1"),
        &PlanRequest {
            goal: PlanGoal {
                joints: Some(goal.clone()),
                pose: None,
            },
            start: None,
            options: PlanOptionsDoc {
                seed: Some(5),
                time_budget_ms: None,
            },
        },
        Duration::from_secs(60),
    )
    .await
    .unwrap();
    let points = &plan.trajectory.points;
    assert!(points.len() >= 2, "{points:?}");
    assert_eq!(plan.trajectory.joint_names, names);
    let first = &points[0].positions;
    for (a, b) in first.iter().zip(&st.joints.position) {
        assert!(
            (a - b).abs() < 0.05,
            "starts at {first:?}, mirrored {:?}",
            st.joints.position
        );
    }
    let last = &points[points.len() - 1].positions;
    for (a, b) in last.iter().zip(&goal) {
        assert!((a - b).abs() < 1e-6, "ends at {last:?}, goal {goal:?}");
    }
    let vmax = kind.description().max_velocities();
    for w in points.windows(2) {
        let dt = w[1].time_from_start_s - w[0].time_from_start_s;
        assert!(dt > 0.0, "times increase");
        for (j, (a, b)) in w[0].positions.iter().zip(&w[1].positions).enumerate() {
            assert!(b.abs() <= LIMIT + 1e-9, "point within the limits: {b}");
            assert!(
                (b - a).abs() / dt <= vmax[j] * 1.05,
                "joint {j} moves {} rad/s over {dt} s, limit {}",
                (b - a).abs() / dt,
                vmax[j]
            );
        }
    }

    // Executed on the emulated arm: completed, and the mirror at the goal.
    let goal_arg = goal
        .iter()
        .map(|v| format!("{v:.6}"))
        .collect::<Vec<_>>()
        .join(",");
    let reply = mesh.execute("g7-1", &goal_arg);
    assert!(reply.completed);
    let now = twinmesh_tests::twin_state(&s, "g7-1").await.unwrap();
    for (a, b) in now.joints.position.iter().zip(&goal) {
        assert!(
            (a - b).abs() < 0.02,
            "mirrored {:?}, goal {goal:?}",
            now.joints.position
        );
    }
    println!(
        "gen7: fk ok, ik {:?}, plan {} points, executed: sync error {:.3} deg",
        ik.joints,
        points.len(),
        reply.sync_error_deg
    );
    assert_eq!(RobotKind::find(name), Some(kind));

    // The emulated arm's joint faults, through the twin: a stalled joint aborts the motion
    // that needs it, and cleared, the motion runs.
    let out = mesh.twinctl(&["fault", "g7-1", "stall", "--joint", "j2"]);
    assert!(out.success, "{}{}", out.stdout, out.stderr);
    let home = kind
        .description()
        .home()
        .iter()
        .map(|v| format!("{v:.6}"))
        .collect::<Vec<_>>()
        .join(",");
    let out = mesh.twinctl(&["execute", "g7-1", "--goal-joints", &home, "--seed", "5"]);
    assert!(
        !out.success,
        "a motion through a stalled joint: {}",
        out.stdout
    );
    assert!(
        format!("{}{}", out.stdout, out.stderr).contains("joint `j2` stalled"),
        "{}{}",
        out.stdout,
        out.stderr
    );
    let out = mesh.twinctl(&["fault", "g7-1", "clear", "--joint", "j2"]);
    assert!(out.success, "{}{}", out.stdout, out.stderr);
    let _ = mesh.execute("g7-1", &home);
    let out = mesh.twinctl(&["fault", "g7-1", "stall", "--joint", "j9"]);
    assert!(
        !out.success && out.stderr.contains("no arm joint `j9`"),
        "{}",
        out.stderr
    );

    // The recording carries it: its telemetry, the plan, and the derived Foxglove frames and
    // body (the base's STL mesh), read by the Python `mcap` library.
    let _ = s.close().await;
    assert!(
        mesh.procs[0].terminate(Duration::from_secs(20)),
        "twin-core stops"
    );
    let files = twinmesh_tests::foxglove::mcap_files(&recording);
    assert!(!files.is_empty(), "no recording in {}", recording.display());
    let counts = twinmesh_tests::foxglove::mcap_count(&files, false);
    let topic = |t: &str| counts["topics"][t].as_u64().unwrap_or(0);
    assert!(
        topic("fleet/g7-1/telemetry/joints") > 10,
        "{}",
        counts["topics"]
    );
    assert!(topic("twin/g7-1/plans") >= 1, "{}", counts["topics"]);
    assert!(topic("derived/g7-1/frames") > 10, "{}", counts["topics"]);
    let entities = counts["entities"]["derived/g7-1/scene"].to_string();
    assert!(
        entities.contains("base_link"),
        "the body's entities: {entities}"
    );
    let _ = std::fs::remove_dir_all(&root);
}
