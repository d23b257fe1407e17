//! `SerialChain` from URDFs: FK against the compiled-in arms' URDF and D-H chains, against an
//! independent D-H product for generated chains and Franka's published D-H for the Panda, the
//! Jacobian against finite differences, the limits as the URDF gives them, the errors named,
//! and the closed-form family detected; the numeric IK's round trips (every answer within the
//! limits and the tolerances), its determinism, its choice among solutions, its errors.

// Helpers outside `#[test]` functions unwrap too: a panic is the failure report.
#![allow(clippy::unwrap_used)]
// Limits are read back exactly as written.
#![allow(clippy::float_cmp)]

use std::f64::consts::FRAC_PI_2;
use std::fmt::Write as _;

use kinematics::ik::numeric::{Budget, IkOptions, NumericIk, NumericIkError};
use kinematics::serial::{ChainFamily, JointKind, SerialChain, SerialError};
use kinematics::urdf::UrdfChain;
use kinematics::Chain;
use nalgebra::{Isometry3, Matrix4, Translation3, UnitQuaternion, Vector3};
use protocol::RobotKind;
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

fn vendor_urdf(path: &str) -> String {
    let p = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join(path);
    std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

fn panda(tip: &str) -> SerialChain {
    SerialChain::from_urdf_str(
        &vendor_urdf("robots/panda/urdf/panda.urdf"),
        "panda_link0",
        tip,
    )
    .unwrap()
}

fn ur10(tip: &str) -> SerialChain {
    SerialChain::from_urdf_str(
        &vendor_urdf("robots/ur10/urdf/ur10_robot.urdf"),
        "world",
        tip,
    )
    .unwrap()
}

/// Uniformly random values within the chain's limits (continuous joints in [-pi, pi]).
fn random_q(chain: &SerialChain, rng: &mut StdRng) -> Vec<f64> {
    chain
        .limits()
        .iter()
        .map(|&(lo, hi)| {
            let (lo, hi) = (lo.max(-std::f64::consts::PI), hi.min(std::f64::consts::PI));
            if lo < hi {
                rng.random_range(lo..=hi)
            } else {
                lo
            }
        })
        .collect()
}

fn assert_close(a: &Isometry3<f64>, b: &Isometry3<f64>, tol: f64, what: &str) {
    let dp = (a.translation.vector - b.translation.vector).norm();
    let dr = a.rotation.angle_to(&b.rotation);
    assert!(dp < tol && dr < tol, "{what}: {dp} m, {dr} rad\n{a}\n{b}");
}

#[test]
fn fk_equals_the_compiled_in_arms_urdf_and_dh_chains() {
    let mut rng = StdRng::seed_from_u64(36);
    for kind in [RobotKind::Jetcobot, RobotKind::Ur5, RobotKind::Wiring7] {
        let serial = SerialChain::from_urdf_str(kind.urdf(), "world", "flange").unwrap();
        let urdf = UrdfChain::arm(kind).unwrap();
        let dh = Chain::of(kind).unwrap();
        let names = kind.description().joint_names();
        assert_eq!(serial.joint_names(), names, "{kind}");
        assert_eq!(serial.limits(), kind.description().limits(), "{kind}");
        for _ in 0..2000 {
            let q = random_q(&serial, &mut rng);
            let t = serial.fk(&q);
            assert_close(&t, &urdf.fk(&q), 1e-12, &format!("{kind} vs UrdfChain"));
            assert_close(&t, &dh.fk(&q).unwrap(), 1e-9, &format!("{kind} vs D-H"));
            // frames' last is the tip, and the tip pose is the same through `jacobian`'s pass.
            assert_close(serial.frames(&q).last().unwrap(), &t, 1e-12, "frames");
        }
    }
}

/// Standard D-H `Rot_z(theta) Trans_z(d) Trans_x(a) Rot_x(alpha)` as a 4x4 matrix.
fn dh_standard(theta: f64, d: f64, a: f64, alpha: f64) -> Matrix4<f64> {
    let (st, ct) = theta.sin_cos();
    let (sa, ca) = alpha.sin_cos();
    Matrix4::new(
        ct,
        -st * ca,
        st * sa,
        a * ct,
        st,
        ct * ca,
        -ct * sa,
        a * st,
        0.0,
        sa,
        ca,
        d,
        0.0,
        0.0,
        0.0,
        1.0,
    )
}

/// Modified (Craig) D-H `Rot_x(alpha) Trans_x(a) Rot_z(theta) Trans_z(d)` as a 4x4 matrix.
fn dh_modified(alpha: f64, a: f64, theta: f64, d: f64) -> Matrix4<f64> {
    let (st, ct) = theta.sin_cos();
    let (sa, ca) = alpha.sin_cos();
    Matrix4::new(
        ct,
        -st,
        0.0,
        a,
        st * ca,
        ct * ca,
        -sa,
        -sa * d,
        st * sa,
        ct * sa,
        ca,
        ca * d,
        0.0,
        0.0,
        0.0,
        1.0,
    )
}

/// The URDF of a standard D-H table `(d, a, alpha)`: joint `i` turns about z of its frame,
/// the constant part of row `i` is the next joint's origin, the last row's the flange's.
fn dh_urdf(rows: &[(f64, f64, f64)]) -> String {
    let mut s = String::from("<robot name=\"dh\"><link name=\"base\"/>");
    let mut parent = "base".to_owned();
    let mut origin = "xyz=\"0 0 0\" rpy=\"0 0 0\"".to_owned();
    for (i, (d, a, alpha)) in rows.iter().enumerate() {
        let child = format!("l{i}");
        let _ = write!(
            s,
            "<link name=\"{child}\"/><joint name=\"j{i}\" type=\"revolute\"><parent link=\"{parent}\"/><child link=\"{child}\"/><origin {origin}/><axis xyz=\"0 0 1\"/><limit lower=\"-3\" upper=\"3\" effort=\"1\" velocity=\"1\"/></joint>"
        );
        origin = format!("xyz=\"{a:.17} 0 {d:.17}\" rpy=\"{alpha:.17} 0 0\"");
        parent = child;
    }
    let _ = write!(
        s,
        "<link name=\"flange\"/><joint name=\"flange_mount\" type=\"fixed\"><parent link=\"{parent}\"/><child link=\"flange\"/><origin {origin}/></joint></robot>"
    );
    s
}

fn iso_of(m: &Matrix4<f64>) -> Isometry3<f64> {
    let r = nalgebra::Rotation3::from_matrix_unchecked(m.fixed_view::<3, 3>(0, 0).into_owned());
    Isometry3::from_parts(
        Translation3::new(m[(0, 3)], m[(1, 3)], m[(2, 3)]),
        UnitQuaternion::from_rotation_matrix(&r),
    )
}

#[test]
fn fk_of_a_generated_7_joint_chain_equals_an_independent_dh_product() {
    let mut rng = StdRng::seed_from_u64(7);
    for _ in 0..20 {
        let rows: Vec<(f64, f64, f64)> = (0..7)
            .map(|_| {
                (
                    rng.random_range(-0.4..0.4),
                    rng.random_range(-0.4..0.4),
                    rng.random_range(-3.1..3.1),
                )
            })
            .collect();
        let chain = SerialChain::from_urdf_str(&dh_urdf(&rows), "base", "flange").unwrap();
        assert_eq!(chain.dof(), 7);
        for _ in 0..100 {
            let q = random_q(&chain, &mut rng);
            let m = q
                .iter()
                .zip(&rows)
                .fold(Matrix4::<f64>::identity(), |m, (&t, &(d, a, al))| {
                    m * dh_standard(t, d, a, al)
                });
            assert_close(&chain.fk(&q), &iso_of(&m), 1e-12, "generated D-H chain");
        }
    }
}

/// Franka's published modified D-H parameters of the Panda (flange `d = 0.107` m).
#[test]
fn panda_fk_equals_frankas_published_dh() {
    let rows = [
        (0.0, 0.0, 0.333),
        (-FRAC_PI_2, 0.0, 0.0),
        (FRAC_PI_2, 0.0, 0.316),
        (FRAC_PI_2, 0.0825, 0.0),
        (-FRAC_PI_2, -0.0825, 0.384),
        (FRAC_PI_2, 0.0, 0.0),
        (FRAC_PI_2, 0.088, 0.0),
    ];
    let chain = panda("panda_link8");
    assert_eq!(
        chain.joint_names(),
        (1..=7)
            .map(|i| format!("panda_joint{i}"))
            .collect::<Vec<_>>()
    );
    let mut rng = StdRng::seed_from_u64(8);
    for _ in 0..2000 {
        let q = random_q(&chain, &mut rng);
        let m = q
            .iter()
            .zip(rows)
            .fold(Matrix4::<f64>::identity(), |m, (&t, (al, a, d))| {
                m * dh_modified(al, a, t, d)
            })
            * dh_modified(0.0, 0.0, 0.0, 0.107);
        assert_close(&chain.fk(&q), &iso_of(&m), 1e-12, "Panda vs Franka D-H");
    }
}

/// A chain with arbitrary axes, fixed joints between movable ones, a prismatic and a
/// continuous joint, and a naive reference FK (every URDF origin, then the motion).
#[test]
fn fk_and_frames_of_arbitrary_axes_equal_the_naive_product() {
    let mut rng = StdRng::seed_from_u64(9);
    let mut s = String::from("<robot name=\"odd\"><link name=\"root\"/><link name=\"base\"/><joint name=\"mount\" type=\"fixed\"><parent link=\"root\"/><child link=\"base\"/><origin xyz=\"1 2 3\" rpy=\"0.1 0.2 0.3\"/></joint>");
    let mut parent = "base".to_owned();
    // (type, origin, axis) for the naive product.
    let mut reference: Vec<(&str, Isometry3<f64>, Vector3<f64>)> = Vec::new();
    let types = [
        "revolute",
        "fixed",
        "prismatic",
        "continuous",
        "fixed",
        "fixed",
        "revolute",
        "revolute",
        "prismatic",
        "fixed",
    ];
    for (i, ty) in types.iter().enumerate() {
        let xyz: [f64; 3] = std::array::from_fn(|_| rng.random_range(-0.3..0.3));
        let rpy: [f64; 3] = std::array::from_fn(|_| rng.random_range(-3.1..3.1));
        let mut axis: [f64; 3] = std::array::from_fn(|_| rng.random_range(-1.0..1.0));
        if i == 6 {
            axis = [0.0, 0.0, -2.0]; // antiparallel to z, not normalised
        }
        let child = format!("l{i}");
        let _ = write!(
            s,
            "<link name=\"{child}\"/><joint name=\"j{i}\" type=\"{ty}\"><parent link=\"{parent}\"/><child link=\"{child}\"/><origin xyz=\"{:.17} {:.17} {:.17}\" rpy=\"{:.17} {:.17} {:.17}\"/><axis xyz=\"{:.17} {:.17} {:.17}\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>",
            xyz[0], xyz[1], xyz[2], rpy[0], rpy[1], rpy[2], axis[0], axis[1], axis[2]
        );
        reference.push((
            ty,
            Isometry3::from_parts(
                Translation3::new(xyz[0], xyz[1], xyz[2]),
                UnitQuaternion::from_euler_angles(rpy[0], rpy[1], rpy[2]),
            ),
            Vector3::from(axis).normalize(),
        ));
        parent = child;
    }
    s += "</robot>";
    let chain = SerialChain::from_urdf_str(&s, "base", &parent).unwrap();
    assert_eq!(chain.dof(), 6);
    assert_eq!(
        chain.joints().iter().map(|j| j.kind).collect::<Vec<_>>(),
        [
            JointKind::Revolute,
            JointKind::Prismatic,
            JointKind::Continuous,
            JointKind::Revolute,
            JointKind::Revolute,
            JointKind::Prismatic
        ]
    );
    assert_eq!(chain.limits()[2], (f64::NEG_INFINITY, f64::INFINITY));
    for _ in 0..500 {
        let q = random_q(&chain, &mut rng);
        let mut t = Isometry3::identity();
        let mut frames = Vec::new();
        let mut k = 0;
        for (ty, origin, axis) in &reference {
            t *= origin;
            match *ty {
                "fixed" => continue,
                "prismatic" => t *= Translation3::from(axis * q[k]),
                _ => t *= UnitQuaternion::from_scaled_axis(axis * q[k]),
            }
            frames.push(t);
            k += 1;
        }
        frames.push(t);
        let ours = chain.frames(&q);
        assert_eq!(ours.len(), frames.len());
        for (a, b) in ours.iter().zip(&frames) {
            assert_close(a, b, 1e-12, "frame");
        }
        assert_close(&chain.fk(&q), &t, 1e-12, "fk");
        // The tool offset composes on the tip.
        let tool = Isometry3::from_parts(
            Translation3::new(0.01, -0.02, 0.1),
            UnitQuaternion::from_euler_angles(0.3, -0.2, 0.1),
        );
        assert_close(
            &chain.clone().with_tool(tool).fk(&q),
            &(t * tool),
            1e-12,
            "tool",
        );
    }
}

/// Every column of the Jacobian against central differences of the FK.
fn check_jacobian(chain: &SerialChain, rng: &mut StdRng, what: &str) {
    for _ in 0..50 {
        let q = random_q(chain, rng);
        let j = chain.jacobian(&q);
        assert_eq!(j.dof(), chain.dof());
        let h = 1e-6;
        for c in 0..chain.dof() {
            let (mut qp, mut qm) = (q.clone(), q.clone());
            qp[c] += h;
            qm[c] -= h;
            let (tp, tm) = (chain.fk(&qp), chain.fk(&qm));
            let dp = (tp.translation.vector - tm.translation.vector) / (2.0 * h);
            let dr = (tp.rotation * tm.rotation.inverse()).scaled_axis() / (2.0 * h);
            for r in 0..3 {
                assert!((j[(r, c)] - dp[r]).abs() < 1e-7, "{what}: col {c} row {r}");
                assert!(
                    (j[(r + 3, c)] - dr[r]).abs() < 1e-7,
                    "{what}: col {c} rot {r}"
                );
            }
        }
        assert_eq!(j.matrix().ncols(), chain.dof());
        assert_eq!(j.to_dmatrix(), j.matrix().into_owned());
    }
}

#[test]
fn jacobian_matches_finite_differences() {
    let mut rng = StdRng::seed_from_u64(10);
    check_jacobian(&panda("panda_link8"), &mut rng, "panda link8");
    check_jacobian(&panda("panda_hand_tcp"), &mut rng, "panda hand tcp");
    check_jacobian(&ur10("tool0"), &mut rng, "ur10 tool0");
    let wiring = SerialChain::from_urdf_str(RobotKind::Wiring7.urdf(), "world", "flange").unwrap();
    check_jacobian(&wiring, &mut rng, "wiring7 with its rail");
    let tool = Isometry3::from_parts(
        Translation3::new(0.05, 0.0, 0.2),
        UnitQuaternion::from_euler_angles(0.0, 0.4, 0.0),
    );
    check_jacobian(
        &panda("panda_link8").with_tool(tool),
        &mut rng,
        "panda with a tool",
    );
    // The same as the D-H chain's Jacobian (kinematics::jacobian) for the compiled-in arms.
    for kind in [RobotKind::Jetcobot, RobotKind::Ur5, RobotKind::Wiring7] {
        let serial = SerialChain::from_urdf_str(kind.urdf(), "world", "flange").unwrap();
        let dh = Chain::of(kind).unwrap();
        for _ in 0..50 {
            let q = random_q(&serial, &mut rng);
            let a = serial.jacobian(&q).to_dmatrix();
            let b = kinematics::jacobian::jacobian(&dh, &q).unwrap();
            assert!((a - b).abs().max() < 1e-9, "{kind}");
        }
    }
}

#[test]
fn limits_are_the_urdfs_hard_limits() {
    let p = panda("panda_hand_tcp");
    assert_eq!(p.dof(), 7);
    assert_eq!(p.limits()[3], (-3.0718, -0.0698));
    assert_eq!(p.limits()[5], (-0.0175, 3.7525));
    assert_eq!(p.base(), "panda_link0");
    assert_eq!(p.tip(), "panda_hand_tcp");
    // The TCP is 0.1034 m beyond the flange along its z axis, turned -45 degrees about it.
    let q = [0.1, -0.3, 0.2, -2.0, 0.3, 1.8, 0.4];
    let flange = panda("panda_link8").fk(&q);
    let tcp = flange
        * Isometry3::from_parts(
            Translation3::new(0.0, 0.0, 0.1034),
            UnitQuaternion::from_euler_angles(0.0, 0.0, -std::f64::consts::FRAC_PI_4),
        );
    assert_close(&p.fk(&q), &tcp, 1e-12, "hand tcp");
    let u = ur10("tool0");
    assert_eq!(u.dof(), 6);
    assert!(u
        .limits()
        .iter()
        .all(|&(lo, hi)| lo < -3.1 && hi > 3.1 && lo.is_finite()));
    assert!(!p.within_limits(&[0.0; 7]), "joint 4 excludes 0");
    let mut q0 = vec![0.0; 7];
    p.clamp(&mut q0);
    assert!(p.within_limits(&q0) && (q0[3] + 0.0698).abs() < 1e-15);
}

fn err(urdf: &str, base: &str, tip: &str) -> SerialError {
    SerialChain::from_urdf_str(urdf, base, tip).unwrap_err()
}

#[test]
fn errors_name_the_link_or_joint() {
    let text = vendor_urdf("robots/panda/urdf/panda.urdf");
    let e = err(&text, "panda_link0", "panda_link9");
    assert!(matches!(&e, SerialError::NoSuchLink { link, .. } if link == "panda_link9"));
    assert!(e.to_string().contains("panda_link9") && e.to_string().contains("panda_hand_tcp"));
    let e = err(&text, "panda_link8", "panda_link0");
    assert!(
        matches!(&e, SerialError::NotBelow { base, tip, root, .. }
            if base == "panda_link8" && tip == "panda_link0" && root == "panda_link0"),
        "{e}"
    );
    let e = err(&text, "panda_link0", "panda_rightfinger");
    assert!(
        matches!(&e, SerialError::Mimic { joint, mimicked }
            if joint == "panda_finger_joint2" && mimicked == "panda_finger_joint1"),
        "{e}"
    );
    assert!(e.to_string().contains("panda_finger_joint2"));
    // The left finger's joint is an ordinary prismatic joint: 8 joints to the finger.
    assert_eq!(
        SerialChain::from_urdf_str(&text, "panda_link0", "panda_leftfinger")
            .unwrap()
            .dof(),
        8
    );
    let e = err(&text, "panda_link3", "panda_link3");
    assert!(matches!(e, SerialError::NoJoints { .. }), "{e}");
    let e = err(&text, "panda_link7", "panda_link8");
    assert!(matches!(e, SerialError::NoJoints { .. }), "{e}");

    let one = |ty: &str, limit: &str, axis: &str| {
        format!("<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/><link name=\"c\"/><joint name=\"j0\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint><joint name=\"odd\" type=\"{ty}\"><parent link=\"b\"/><child link=\"c\"/><axis xyz=\"{axis}\"/><limit {limit} effort=\"1\" velocity=\"1\"/></joint></robot>")
    };
    for ty in ["planar", "floating"] {
        let e = err(&one(ty, "lower=\"-1\" upper=\"1\"", "0 0 1"), "a", "c");
        assert!(
            matches!(&e, SerialError::UnsupportedJoint { joint, kind } if joint == "odd" && kind == ty),
            "{e}"
        );
        assert!(e.to_string().contains(&format!("`odd` is {ty}")));
        // The joints above it are a chain.
        assert_eq!(
            SerialChain::from_urdf_str(&one(ty, "", "0 0 1"), "a", "b")
                .unwrap()
                .dof(),
            1
        );
    }
    let e = err(
        &one("revolute", "lower=\"1\" upper=\"-1\"", "0 0 1"),
        "a",
        "c",
    );
    assert!(
        matches!(&e, SerialError::BadLimits { joint, lower, upper } if joint == "odd" && *lower == 1.0 && *upper == -1.0),
        "{e}"
    );
    let e = err(
        &one("prismatic", "lower=\"NaN\" upper=\"1\"", "0 0 1"),
        "a",
        "c",
    );
    assert!(
        matches!(&e, SerialError::BadLimits { joint, .. } if joint == "odd"),
        "{e}"
    );
    // A continuous joint has no limits whatever its <limit> says.
    let c = SerialChain::from_urdf_str(
        &one("continuous", "lower=\"1\" upper=\"-1\"", "0 1 0"),
        "a",
        "c",
    )
    .unwrap();
    assert_eq!(c.limits()[1], (f64::NEG_INFINITY, f64::INFINITY));
    let e = err(
        &one("revolute", "lower=\"-1\" upper=\"1\"", "0 0 0"),
        "a",
        "c",
    );
    assert!(
        matches!(&e, SerialError::BadAxis { joint, .. } if joint == "odd"),
        "{e}"
    );
    assert!(matches!(err("<robot", "a", "b"), SerialError::Parse(_)));
}

#[test]
fn family_detects_the_ur_structure_and_spherical_wrists() {
    assert_eq!(ur10("tool0").family(), ChainFamily::UrType);
    assert_eq!(ur10("wrist_3_link").family(), ChainFamily::UrType);
    assert_eq!(panda("panda_link8").family(), ChainFamily::General);
    for kind in [RobotKind::Ur5, RobotKind::Jetcobot] {
        let c = SerialChain::from_urdf_str(kind.urdf(), "world", "tool0").unwrap();
        assert_eq!(c.family(), ChainFamily::UrType, "{kind}");
    }
    // The wiring robot's arm (without its rail) has a spherical (ZYZ) wrist.
    let arm = SerialChain::from_urdf_str(RobotKind::Wiring7.urdf(), "carriage", "flange").unwrap();
    assert_eq!(arm.dof(), 6);
    assert_eq!(arm.family(), ChainFamily::SphericalWrist);
    // A PUMA-like D-H table: spherical wrist.
    let puma = dh_urdf(&[
        (0.67, 0.0, -FRAC_PI_2),
        (0.0, 0.43, 0.0),
        (0.15, -0.02, FRAC_PI_2),
        (0.43, 0.0, -FRAC_PI_2),
        (0.0, 0.0, FRAC_PI_2),
        (0.1, 0.0, 0.0),
    ]);
    let puma = SerialChain::from_urdf_str(&puma, "base", "flange").unwrap();
    assert_eq!(puma.family(), ChainFamily::SphericalWrist);
}

/// The middle of every joint's range (the benchmark's seed configuration).
fn middle(chain: &SerialChain) -> Vec<f64> {
    chain
        .limits()
        .iter()
        .map(|&(lo, hi)| {
            if lo.is_finite() && hi.is_finite() {
                0.5 * (lo + hi)
            } else {
                0.0
            }
        })
        .collect()
}

/// Solves FK(q) for `n` random in-limit `q` from `seed_of(q)`; asserts every answer is within
/// the limits and the tolerances (measured by the chain's FK); returns the successes.
fn round_trips(
    ik: &NumericIk,
    n: usize,
    rng: &mut StdRng,
    seed_of: impl Fn(&[f64], &mut StdRng) -> Vec<f64>,
) -> usize {
    let chain = ik.chain();
    let o = ik.options();
    let mut ok = 0;
    for _ in 0..n {
        let q = random_q(chain, rng);
        let target = chain.fk(&q);
        let near = seed_of(&q, rng);
        match ik.solve(&target, &near) {
            Ok(a) => {
                assert!(chain.within_limits(&a), "{a:?} outside the limits");
                let t = chain.fk(&a);
                let dp = (t.translation.vector - target.translation.vector).norm();
                let dr = t.rotation.angle_to(&target.rotation);
                assert!(dp <= o.position_tolerance_m, "{dp} m");
                assert!(dr <= o.orientation_tolerance_rad, "{dr} rad");
                ok += 1;
            }
            Err(e) => assert!(matches!(e, NumericIkError::NotFound { .. }), "{e}"),
        }
    }
    ok
}

#[test]
fn numeric_ik_round_trips_on_the_panda_stay_within_limits_and_tolerance() {
    let mut rng = StdRng::seed_from_u64(40);
    for tip in ["panda_link8", "panda_hand_tcp"] {
        let ik = NumericIk::new(panda(tip));
        let mid = middle(ik.chain());
        // From the middle of the limits (far from most targets).
        let ok = round_trips(&ik, 1000, &mut rng, |_, _| mid.clone());
        assert!(ok >= 995, "{tip}: {ok}/1000 from the middle of the limits");
        // From a configuration near the answer (tracking): every one.
        let ok = round_trips(&ik, 1000, &mut rng, |q, rng| {
            q.iter()
                .map(|v| v + rng.random_range(-0.05..0.05))
                .collect()
        });
        assert_eq!(ok, 1000, "{tip} from nearby configurations");
    }
    // A tighter tolerance is met too.
    let tight = NumericIk::new(panda("panda_link8")).with_options(IkOptions {
        position_tolerance_m: 1e-9,
        orientation_tolerance_rad: 1e-9,
        ..IkOptions::default()
    });
    let mid = middle(tight.chain());
    assert!(round_trips(&tight, 200, &mut rng, |_, _| mid.clone()) >= 198);
}

#[test]
fn numeric_ik_solves_the_ur10_and_finds_the_closed_form_solutions_of_the_ur5() {
    let mut rng = StdRng::seed_from_u64(41);
    let ik = NumericIk::new(ur10("tool0"));
    let mid = middle(ik.chain());
    assert!(round_trips(&ik, 1000, &mut rng, |_, _| mid.clone()) >= 995);
    // Every numeric solution of the UR5 is one of its closed-form candidates (solved to
    // 1e-10 so that near-singular poses agree too).
    let ur5 = NumericIk::new(
        SerialChain::from_urdf_str(RobotKind::Ur5.urdf(), "world", "flange").unwrap(),
    )
    .with_options(IkOptions {
        position_tolerance_m: 1e-10,
        orientation_tolerance_rad: 1e-10,
        ..IkOptions::default()
    });
    let budget = Budget {
        solutions: 8,
        attempts: 300,
        ..Budget::default()
    };
    let mut matched = 0;
    for _ in 0..50 {
        let q = random_q(ur5.chain(), &mut rng);
        let target = ur5.chain().fk(&q);
        let closed = kinematics::ik::ur5::solve(&target, None)
            .unwrap()
            .candidates;
        let found = ur5.solutions(&target, &q, &budget).unwrap();
        for f in &found {
            assert!(
                closed
                    .iter()
                    .any(|c| c.iter().zip(f).all(|(a, b)| (a - b).abs() < 1e-6)),
                "{f:?} is not among {closed:?}"
            );
            matched += 1;
        }
    }
    assert!(matched >= 100, "{matched} solutions of 50 poses");
}

#[test]
fn numeric_ik_is_deterministic() {
    let chain = panda("panda_link8");
    let mut rng = StdRng::seed_from_u64(42);
    let a = NumericIk::new(chain.clone());
    let b = NumericIk::new(chain.clone());
    let best_of = |seed| {
        NumericIk::new(chain.clone()).with_options(IkOptions {
            seed,
            budget: Budget {
                solutions: 4,
                ..Budget::default()
            },
            ..IkOptions::default()
        })
    };
    let (c, d) = (best_of(1), best_of(2));
    let mid = middle(&chain);
    let mut differ = 0;
    for _ in 0..200 {
        let target = chain.fk(&random_q(&chain, &mut rng));
        let x = a.solve(&target, &mid);
        assert_eq!(x, a.solve(&target, &mid), "the same solver twice");
        assert_eq!(
            x,
            b.solve(&target, &mid),
            "another solver, the same options"
        );
        let y = c.solve(&target, &mid);
        assert_eq!(y, best_of(1).solve(&target, &mid));
        differ += usize::from(y != d.solve(&target, &mid));
    }
    // Another seed restarts elsewhere, and finds other solutions of the redundant arm.
    assert!(differ > 100, "{differ} of 200 differ with another seed");
}

#[test]
fn the_criterion_resolves_the_redundancy() {
    let chain = panda("panda_link8");
    let budget = Budget {
        solutions: 6,
        attempts: 200,
        ..Budget::default()
    };
    let ik = NumericIk::new(chain.clone()).with_options(IkOptions {
        budget,
        ..IkOptions::default()
    });
    let gamma = ik.options().gamma;
    assert_eq!(gamma, kinematics::ik::wiring7::GAMMA);
    let mut rng = StdRng::seed_from_u64(43);
    for _ in 0..50 {
        let q = random_q(&chain, &mut rng);
        let target = chain.fk(&q);
        let near = middle(&chain);
        let found = ik.solutions(&target, &near, &budget).unwrap();
        assert!(found.len() >= 2, "a 7-joint arm has many solutions");
        // Distinct: each pair differs by more than the tolerance in some joint.
        for (i, a) in found.iter().enumerate() {
            for b in &found[i + 1..] {
                assert!(a
                    .iter()
                    .zip(b)
                    .any(|(x, y)| (x - y).abs() > ik.options().distinct_tolerance));
            }
        }
        // The chosen one has the least kappa + gamma ||q - near||, computed here afresh.
        let cost = |s: &[f64]| {
            let kappa = kinematics::jacobian::condition_number(&chain.jacobian(s).to_dmatrix());
            let dist: f64 = s
                .iter()
                .zip(&near)
                .map(|(a, b)| (a - b) * (a - b))
                .sum::<f64>()
                .sqrt();
            kappa + gamma * dist
        };
        let chosen = ik.solve(&target, &near).unwrap();
        assert!(found.contains(&chosen));
        assert_eq!(found[ik.choose(&found, &near).unwrap()], chosen);
        let c = cost(&chosen);
        assert!((c - ik.cost(&chosen, &near)).abs() < 1e-9);
        assert!(found.iter().all(|f| c <= cost(f) + 1e-12), "{c}");
    }
}

#[test]
fn numeric_ik_errors_and_budgets() {
    let ik = NumericIk::new(panda("panda_link8"));
    let mid = middle(ik.chain());
    let target = ik.chain().fk(&mid);
    // Already there: the previous configuration itself, no step taken.
    let (r, stats) = ik.solve_with_stats(&target, &mid);
    assert_eq!(r.unwrap(), mid);
    assert_eq!((stats.attempts, stats.iterations), (1, 0));
    let e = ik.solve(&target, &[0.0; 6]).unwrap_err();
    assert_eq!(
        e,
        NumericIkError::NearLength {
            expected: 7,
            found: 6
        }
    );
    let mut bad = mid.clone();
    bad[2] = f64::NAN;
    assert_eq!(ik.solve(&target, &bad), Err(NumericIkError::NotFinite));
    // Out of reach: 5 m away, every descent spent, the closest miss reported.
    let far = Isometry3::translation(5.0, 0.0, 0.0);
    let small = ik.clone().with_options(IkOptions {
        budget: Budget {
            attempts: 5,
            ..Budget::default()
        },
        ..IkOptions::default()
    });
    let (r, stats) = small.solve_with_stats(&far, &mid);
    match r.unwrap_err() {
        NumericIkError::NotFound {
            attempts,
            best_position_m,
            ..
        } => {
            assert_eq!(attempts, 5);
            assert!(
                best_position_m > 3.9 && best_position_m < 5.0,
                "{best_position_m}"
            );
        }
        e => panic!("{e}"),
    }
    assert_eq!(stats.attempts, 5);
    let msg = small.solve(&far, &mid).unwrap_err().to_string();
    assert!(
        msg.contains("5 descents") && msg.contains("0.00001 m"),
        "{msg}"
    );
    // A spent time budget stops after the first descent.
    let hurried = ik.clone().with_options(IkOptions {
        budget: Budget {
            time: Some(std::time::Duration::ZERO),
            ..Budget::default()
        },
        ..IkOptions::default()
    });
    let (_, stats) = hurried.solve_with_stats(&far, &mid);
    assert_eq!(stats.attempts, 1);
    // A joint of more than a turn takes the variant nearest to the previous configuration.
    let ur = NumericIk::new(ur10("tool0"));
    let q = [0.5, -1.0, 1.2, -0.4, 0.8, 0.3];
    let mut near = q.to_vec();
    near[0] -= std::f64::consts::TAU;
    near[5] -= std::f64::consts::TAU;
    let a = ur.solve(&ur.chain().fk(&q), &near).unwrap();
    assert!(
        (a[0] - near[0]).abs() < 1e-3 && (a[5] - near[5]).abs() < 1e-3,
        "{a:?}"
    );
}
