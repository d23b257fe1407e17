#![allow(
    clippy::unwrap_used,
    clippy::float_cmp,
    clippy::too_many_lines,
    clippy::type_complexity,
    clippy::doc_markdown
)]

use super::*;

/// A small arm: world -> base_link -> j1 (revolute z) -> j2 (revolute y) -> j3 (revolute y)
/// -> flange (fixed) -> two fingers (prismatic, one mimic); meshes by package:// and relative
/// paths.
fn arm_urdf() -> String {
    r#"<robot name="toy">
  <link name="world"/>
  <link name="base_link">
    <visual><geometry><mesh filename="package://toy_description/meshes/visual/base.dae"/></geometry></visual>
    <collision><geometry><mesh filename="../meshes/collision/base.stl"/></geometry></collision>
  </link>
  <link name="l1"/><link name="l2"/><link name="l3"/><link name="flange"/><link name="tcp"/>
  <link name="finger_a"/><link name="finger_b"/>
  <joint name="fix" type="fixed"><parent link="world"/><child link="base_link"/></joint>
  <joint name="j1" type="revolute"><parent link="base_link"/><child link="l1"/><origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" velocity="2" effort="10"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0 0 0.2" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" velocity="2" effort="10"/></joint>
  <joint name="j3" type="revolute"><parent link="l2"/><child link="l3"/><origin xyz="0 0 0.2" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="0.5" upper="2" velocity="3" effort="10"/></joint>
  <joint name="flange_fix" type="fixed"><parent link="l3"/><child link="flange"/><origin xyz="0 0 0.1"/></joint>
  <joint name="tcp_fix" type="fixed"><parent link="flange"/><child link="tcp"/><origin xyz="0 0 0.05"/></joint>
  <joint name="fa" type="prismatic"><parent link="flange"/><child link="finger_a"/><axis xyz="0 1 0"/><limit lower="0" upper="0.02" velocity="0.1" effort="10"/></joint>
  <joint name="fb" type="prismatic"><parent link="flange"/><child link="finger_b"/><axis xyz="0 -1 0"/><limit lower="0" upper="0.02" velocity="0.1" effort="10"/><mimic joint="fa"/></joint>
  <transmission name="t1"><type>SimpleTransmission</type></transmission>
  <gazebo reference="l1"><material>Gazebo/Grey</material></gazebo>
</robot>"#
        .to_owned()
}

fn folder(urdf: &str, manifest: Option<&str>) -> ModelFiles {
    let mut f = ModelFiles::new();
    f.insert("urdf/toy.urdf", urdf.as_bytes().to_vec()).unwrap();
    f.insert("meshes/visual/base.dae", b"<COLLADA/>".to_vec())
        .unwrap();
    f.insert("meshes/collision/base.stl", b"solid x".to_vec())
        .unwrap();
    if let Some(m) = manifest {
        f.insert(MANIFEST_FILE, m.as_bytes().to_vec()).unwrap();
    }
    f
}

fn err(urdf: &str, manifest: Option<&str>) -> ModelError {
    load("toy", folder(urdf, manifest)).unwrap_err()
}

#[test]
fn a_bare_vendor_folder_is_a_model_with_inferred_defaults() {
    let m = load("toy", folder(&arm_urdf(), None)).unwrap();
    assert_eq!(m.family, ModelFamily::SerialArm);
    assert_eq!(m.base, "world");
    // The fingers are not the arm: the flange is past the last arm joint, on through its one
    // fixed child, up to where the tree branches (the TCP and the two fingers).
    assert_eq!(m.flange.as_deref(), Some("flange"));
    assert_eq!(m.tool.as_deref(), Some("flange"));
    let names: Vec<&str> = m.joints.iter().map(|j| j.name.as_str()).collect();
    assert_eq!(names, ["j1", "j2", "j3"]);
    let j3 = &m.joints[2];
    assert_eq!((j3.lower, j3.upper, j3.max_velocity), (0.5, 2.0, 3.0));
    assert!((j3.max_acceleration - 3.0 * DEFAULT_ACCELERATION_PER_VELOCITY_PER_S).abs() < 1e-12);
    assert!((j3.max_jerk - j3.max_acceleration * 10.0).abs() < 1e-9);
    // 0 is outside j3's limits: home is their middle.
    assert!((j3.home - 1.25).abs() < 1e-12);
    let g = m.gripper.as_ref().unwrap();
    assert_eq!(g.joint.as_deref(), Some("fa"));
    assert!((g.stroke_mm - 40.0).abs() < 1e-9, "two jaws of 20 mm");
    assert_eq!(
        m.mesh("package://toy_description/meshes/visual/base.dae"),
        Some(&b"<COLLADA/>"[..])
    );
    assert_eq!(
        m.mesh("../meshes/collision/base.stl"),
        Some(&b"solid x"[..])
    );
    assert_eq!(m.rate_hz, DEFAULT_RATE_HZ);
    assert_eq!(m.title, "toy");
    assert!(m.hash.starts_with("sha256:"));
}

#[test]
fn the_manifest_names_frames_limits_and_the_gripper() {
    let m = load(
        "toy",
        folder(
            &arm_urdf(),
            Some(
                r#"
title = "Toy arm"
flange = "flange"
tool = "tcp"
rate_hz = 100
[joints.j1]
unit = "deg"
max_velocity = 90
max_acceleration = 180
max_jerk = 1800
home = 10
[gripper]
max_current_ma = 500
damage_current_ma = 300
[emulator.servo]
lag_s = 0.05
feedforward = 0.9
dead_time_s = 0.01
"#,
            ),
        ),
    )
    .unwrap();
    assert_eq!(m.flange.as_deref(), Some("flange"));
    assert_eq!(m.tool.as_deref(), Some("tcp"));
    let j1 = &m.joints[0];
    let deg = std::f64::consts::PI / 180.0;
    assert!((j1.max_velocity - 90.0 * deg).abs() < 1e-12);
    assert!((j1.max_jerk - 1800.0 * deg).abs() < 1e-12);
    assert!((j1.home - 10.0 * deg).abs() < 1e-12);
    // Not given: the URDF's.
    assert_eq!(j1.lower, -3.0);
    let g = m.gripper.unwrap();
    assert_eq!((g.max_current_ma, g.damage_current_ma), (500.0, 300.0));
    assert!((m.servo[2].lag_s - 0.05).abs() < 1e-12);
    assert_eq!(m.rate_hz, 100.0);
}

#[test]
fn the_hash_changes_with_any_file() {
    let a = load("toy", folder(&arm_urdf(), None)).unwrap();
    let b = load("toy", folder(&arm_urdf(), Some("rate_hz = 50\n"))).unwrap();
    assert_ne!(a.hash, b.hash);
    assert_eq!(a.joints, b.joints);
}

/// Each mistake: (what it is, the URDF, the manifest, the file, element and field named, a
/// word of the message).
#[test]
fn every_mistake_names_its_file_element_and_field() {
    let base = arm_urdf();
    let cases: Vec<(&str, String, Option<&str>, &str, &str, &str, &str)> = vec![
        (
            "unknown frame",
            base.clone(),
            Some("flange = \"nowhere\"\n"),
            "model.toml",
            "(top)",
            "flange",
            "no link `nowhere`",
        ),
        (
            "tool not on the flange",
            base.clone(),
            Some("flange = \"l2\"\ntool = \"tcp\"\n"),
            "model.toml",
            "(top)",
            "tool",
            "not fixed to the flange",
        ),
        (
            "flange not below the base",
            base.clone(),
            Some("base = \"l2\"\nflange = \"l1\"\n"),
            "model.toml",
            "(top)",
            "flange",
            "not below the base",
        ),
        (
            "missing mesh",
            base.replace("visual/base.dae", "visual/gone.dae"),
            None,
            "urdf/toy.urdf",
            "link `base_link` visual",
            "geometry.mesh.filename",
            "not in the folder",
        ),
        (
            "mesh format",
            base.replace("collision/base.stl", "collision/base.ply"),
            None,
            "urdf/toy.urdf",
            "link `base_link` collision",
            "geometry.mesh.filename",
            "only .stl, .obj and .dae",
        ),
        (
            "mesh outside",
            base.replace("../meshes/collision/base.stl", "../../etc/base.stl"),
            None,
            "urdf/toy.urdf",
            "link `base_link` collision",
            "geometry.mesh.filename",
            "outside the model folder",
        ),
        (
            "NaN limit",
            base.replace("lower=\"-2\"", "lower=\"NaN\""),
            None,
            "urdf/toy.urdf",
            "joint `j2`",
            "limit.lower",
            "not a finite limit",
        ),
        (
            "inverted limits",
            base.replace("lower=\"0.5\" upper=\"2\"", "lower=\"2\" upper=\"0.5\""),
            None,
            "urdf/toy.urdf",
            "joint `j3`",
            "limit.lower",
            "inverted",
        ),
        (
            "inverted manifest limits",
            base.clone(),
            Some("[joints.j1]\nlower = 1\nupper = -1\n"),
            "model.toml",
            "joints.j1",
            "lower",
            "inverted",
        ),
        (
            "zero velocity",
            base.replace("velocity=\"3\"", "velocity=\"0\""),
            None,
            "urdf/toy.urdf",
            "joint `j3`",
            "limit.velocity",
            "positive",
        ),
        (
            "loop",
            base.replace(
                "<joint name=\"fix\"",
                "<joint name=\"back\" type=\"fixed\"><parent link=\"l3\"/><child link=\"l1\"/></joint><joint name=\"fix\"",
            ),
            None,
            "urdf/toy.urdf",
            "joint `j1`",
            "child",
            "loop",
        ),
        (
            "several roots",
            base.replace("<link name=\"tcp\"/>", "<link name=\"tcp\"/><link name=\"stray\"/>"),
            None,
            "urdf/toy.urdf",
            "(robot)",
            "(joints)",
            "several root links",
        ),
        (
            "floating joint",
            base.replace("name=\"j2\" type=\"revolute\"", "name=\"j2\" type=\"floating\""),
            None,
            "urdf/toy.urdf",
            "joint `j2`",
            "type",
            "floating",
        ),
        (
            "mimic in the chain",
            base.replace(
                "<limit lower=\"-2\" upper=\"2\" velocity=\"2\" effort=\"10\"/></joint>",
                "<limit lower=\"-2\" upper=\"2\" velocity=\"2\" effort=\"10\"/><mimic joint=\"j1\"/></joint>",
            ),
            Some("flange = \"l3\"\n"),
            "urdf/toy.urdf",
            "joint `j2`",
            "mimic",
            "mimic",
        ),
        (
            "unknown joint in the manifest",
            base.clone(),
            Some("[joints.j9]\nmax_velocity = 1\n"),
            "model.toml",
            "joints.j9",
            "(table)",
            "no joint `j9`",
        ),
        (
            "unknown manifest field",
            base.clone(),
            Some("rate_hz = 50\n[joints.j1]\nmax_speed = 1\n"),
            "model.toml",
            "joints.j1",
            "max_speed",
            "unknown field",
        ),
        (
            "home outside the limits",
            base.clone(),
            Some("[joints.j3]\nhome = 3\n"),
            "model.toml",
            "joints.j3",
            "home",
            "outside the limits",
        ),
        (
            "wrong unit",
            base.clone(),
            Some("[joints.j1]\nunit = \"mm\"\n"),
            "model.toml",
            "joints.j1",
            "unit",
            "rad or deg",
        ),
        (
            "rail on a serial arm",
            base.clone(),
            Some("[rail]\njoint = \"j1\"\naxis = [1.0, 0.0, 0.0]\n"),
            "model.toml",
            "rail",
            "(table)",
            "a serial_arm has no rail",
        ),
        (
            "a D-H table that is not the chain",
            base.clone(),
            Some("[dh]\nconvention = \"standard\"\nrows = [{ joint = \"j1\", alpha_deg = 0, a_mm = 0, d_mm = 0, offset_deg = 0 }]\n"),
            "model.toml",
            "dh",
            "rows",
            "one row per revolute joint",
        ),
        (
            "a sphere on no link",
            base.clone(),
            Some("[[collision_sphere]]\nlink = \"l9\"\ncenter_m = [0.0, 0.0, 0.0]\nradius_m = 0.1\n"),
            "model.toml",
            "collision_sphere[0]",
            "link",
            "no link `l9`",
        ),
        (
            "a bad servo",
            base.clone(),
            Some("[emulator.servo]\nlag_s = -1\nfeedforward = 1\ndead_time_s = 0\n"),
            "model.toml",
            "emulator",
            "servo",
            "lag_s",
        ),
        (
            "URDF that does not parse",
            "<robot name=\"x\"><link name=\"a\"></robot>".to_owned(),
            None,
            "urdf/toy.urdf",
            "(file)",
            "(file)",
            "",
        ),
    ];
    for (what, urdf, manifest, file, element, field, words) in cases {
        let e = err(&urdf, manifest);
        assert_eq!(
            (e.file.as_str(), e.element.as_str(), e.field.as_str()),
            (file, element, field),
            "{what}: {e}"
        );
        assert!(e.to_string().contains(words), "{what}: {e}");
        assert!(e.to_string().starts_with("model `toy`: "), "{what}: {e}");
    }
}

#[test]
fn folder_level_mistakes() {
    let e = load("Toy Arm", folder(&arm_urdf(), None)).unwrap_err();
    assert!(matches!(e.problem, ModelProblem::BadName(_)), "{e}");
    let e = load("toy", ModelFiles::new()).unwrap_err();
    assert_eq!(e.problem, ModelProblem::NoUrdf);
    let mut two = folder(&arm_urdf(), None);
    two.insert("urdf/other.urdf", arm_urdf().into_bytes())
        .unwrap();
    let e = load("toy", two.clone()).unwrap_err();
    assert!(matches!(e.problem, ModelProblem::SeveralUrdfs(_)), "{e}");
    two.insert(MANIFEST_FILE, b"urdf = \"urdf/other.urdf\"\n".to_vec())
        .unwrap();
    assert_eq!(load("toy", two).unwrap().urdf_path, "urdf/other.urdf");
    let e = err(&arm_urdf(), Some("urdf = \"urdf/gone.urdf\"\n"));
    assert_eq!((e.file.as_str(), e.field.as_str()), ("model.toml", "urdf"));
}

#[test]
fn package_paths_resolve_to_the_longest_suffix_in_the_folder() {
    let urdf = arm_urdf().replace(
        "package://toy_description/meshes/visual/base.dae",
        "package://example-robot-data/robots/toy_description/meshes/visual/base.dae",
    );
    let m = load("toy", folder(&urdf, None)).unwrap();
    assert_eq!(
        m.meshes
            .get("package://example-robot-data/robots/toy_description/meshes/visual/base.dae")
            .map(String::as_str),
        Some("meshes/visual/base.dae")
    );
}

#[test]
fn a_differential_drive_and_an_arm_on_a_rail_are_inferred() {
    let drive = r#"<robot name="cart"><link name="base"/><link name="wl"/><link name="wr"/>
      <joint name="left" type="continuous"><parent link="base"/><child link="wl"/><axis xyz="0 1 0"/><limit velocity="10" effort="1"/></joint>
      <joint name="right" type="continuous"><parent link="base"/><child link="wr"/><axis xyz="0 1 0"/><limit velocity="10" effort="1"/></joint>
    </robot>"#;
    let base = "[mobile_base]\nlength_mm = 500\nwidth_mm = 400\nheight_mm = 200\nmass_kg = 10\nmax_payload_kg = 5\nmotor_count = 2\nmotor_power_w = 50\ngear_ratio = 10\nmax_speed_m_s = 1\nmax_yaw_rate_rad_s = 2\nmax_acceleration_m_s2 = 1\nwheel_radius_m = 0.1\ntrack_m = 0.4\nbody_radius_m = 0.3\nmotors = [\"left\", \"right\"]\n";
    let mut f = ModelFiles::new();
    f.insert("cart.urdf", drive.as_bytes().to_vec()).unwrap();
    let e = load("cart", f.clone()).unwrap_err();
    assert_eq!(
        (e.element.as_str(), e.field.as_str()),
        ("mobile_base", "(table)")
    );
    f.insert(MANIFEST_FILE, base.as_bytes().to_vec()).unwrap();
    let m = load("cart", f).unwrap();
    assert_eq!(m.family, ModelFamily::DifferentialDrive);
    assert_eq!(m.joints.len(), 2);
    assert!(m.flange.is_none());

    let rail = arm_urdf().replace(
        "<joint name=\"fix\" type=\"fixed\"><parent link=\"world\"/><child link=\"base_link\"/></joint>",
        "<joint name=\"rail\" type=\"prismatic\"><parent link=\"world\"/><child link=\"base_link\"/><axis xyz=\"0 1 0\"/><limit lower=\"0\" upper=\"4\" velocity=\"1\" effort=\"1\"/></joint>",
    );
    let m = load("toy", folder(&rail, None)).unwrap();
    assert_eq!(m.family, ModelFamily::ArmOnRail);
    assert_eq!(m.rail.as_ref().unwrap().axis, [0.0, 1.0, 0.0]);
    assert_eq!(m.joints[0].name, "rail");
}
