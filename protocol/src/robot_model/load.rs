//! From a folder's files to a checked [`RobotModel`]: the URDF parsed (`urdf-rs`), its meshes
//! resolved inside the folder, the manifest's fields or their defaults inferred from the URDF,
//! and every mistake refused with the file, element and field it is in.
//!
//! Defaults:
//!
//! * the URDF: the manifest's `urdf`, else the folder's only `*.urdf`;
//! * `base`: the URDF's root link;
//! * `flange`: the child link of the last moving joint of the longest chain of moving joints
//!   from the base (mimic joints do not count; a chain ending in prismatic joints below
//!   revolute ones ends before them: those are a gripper's fingers; ties go to the joint
//!   written first), then on through fixed joints while each link has exactly one child and
//!   it is fixed (a vendor's `flange` link after the last joint), up to where the tree branches;
//! * `tool`: the flange;
//! * `family`: a differential drive when every moving joint is continuous (at least two), an
//!   arm on a rail when the chain starts with a prismatic joint, else a serial arm;
//! * the joints on the wire: the chain's moving joints from base to flange (a differential
//!   drive: its continuous joints, as the URDF writes them);
//! * limits: the manifest's, else the URDF's `<limit>`; acceleration, else URDF 1.2's, else
//!   [`DEFAULT_ACCELERATION_PER_VELOCITY_PER_S`] times the velocity limit; jerk, else
//!   URDF 1.2's, else [`JERK_PER_ACCELERATION_PER_S`] times the acceleration limit; home: 0,
//!   or the middle of the limits when 0 is outside them;
//! * the gripper: the manifest's, else the one non-mimic prismatic joint below the flange
//!   (with its mimic joints: the other jaw);
//! * `rate_hz`: [`DEFAULT_RATE_HZ`].
//!
//! Mesh files (`.stl`, `.obj`, `.dae`, any case): `package://<package>/<path>` resolves to the
//! longest suffix of `<path>` that the folder holds (a ROS description package copied as a
//! folder works unchanged); a relative path resolves against the URDF's directory, then the
//! folder; `file://` and paths leaving the folder are refused. Tags other than links and
//! joints (`ros2_control`, `gazebo`, `transmission`) are ignored.

// A model error names where it is (model, file, element, field): it is large, and rare.
#![allow(clippy::result_large_err)]

mod joints;
mod tree;

use std::collections::BTreeMap;

use joints::{gripper, joint_spec};
use tree::{is_moving, Tree};

use super::manifest::{ModelFamily, ModelManifest, MANIFEST_FILE};
use super::{ModelError, ModelProblem, RobotModel};
use crate::robot_model::files::ModelFiles;
use crate::robots::{DhRow, DhTable, RailSpec, ServoModel};

/// Acceleration limit of a joint whose URDF and manifest give none, as a multiple of its
/// velocity limit, 1/s: full speed in half a second.
pub const DEFAULT_ACCELERATION_PER_VELOCITY_PER_S: f64 = 2.0;

/// Telemetry rate of a model whose manifest gives none, Hz.
pub const DEFAULT_RATE_HZ: f64 = 50.0;

/// Stall current of a gripper whose manifest gives none, mA.
pub const DEFAULT_GRIPPER_MAX_CURRENT_MA: f64 = 1000.0;

/// The mesh formats a model may use.
pub const MESH_EXTENSIONS: [&str; 3] = ["stl", "obj", "dae"];

/// Builds errors for one model.
pub(super) struct Errors<'a> {
    model: &'a str,
}

impl Errors<'_> {
    pub(super) fn at(
        &self,
        file: &str,
        element: impl Into<String>,
        field: impl Into<String>,
        problem: ModelProblem,
    ) -> ModelError {
        ModelError {
            model: self.model.to_owned(),
            file: file.to_owned(),
            element: element.into(),
            field: field.into(),
            problem,
        }
    }
}

/// True when `name` can name a model (and so a key chunk and a folder): 1 to 64 of lower-case
/// ASCII letters, digits, `-` and `_`, starting with a letter or digit.
#[must_use]
pub fn is_model_name(name: &str) -> bool {
    let b = name.as_bytes();
    (1..=64).contains(&b.len())
        && (b[0].is_ascii_lowercase() || b[0].is_ascii_digit())
        && b.iter()
            .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || *c == b'-' || *c == b'_')
}

/// The element and field a TOML error is at: the `[table]` header above its line and the key
/// on it (or the one the message names).
fn toml_place(text: &str, err: &toml::de::Error) -> (String, String, usize) {
    let line = err
        .span()
        .map_or(1, |s| crate::toml_text::line_of(text, s.start));
    let mut element = "(top)".to_owned();
    for l in text.lines().take(line) {
        let t = l.trim();
        if let Some(h) = t.strip_prefix('[') {
            h.trim_matches(|c| c == '[' || c == ']')
                .trim()
                .clone_into(&mut element);
        }
    }
    let place = crate::toml_text::place(text, line);
    let field = crate::toml_text::field_in_message(err.message())
        .map(str::to_owned)
        .or_else(|| place.key.map(str::to_owned))
        .unwrap_or_else(|| "(element)".to_owned());
    (element, field, line)
}

/// Reads the manifest, if the folder has one.
fn manifest(e: &Errors<'_>, files: &ModelFiles) -> Result<ModelManifest, ModelError> {
    let Some(bytes) = files.get(MANIFEST_FILE) else {
        return Ok(ModelManifest::default());
    };
    let text = std::str::from_utf8(bytes).map_err(|_| {
        e.at(
            MANIFEST_FILE,
            "(file)",
            "(file)",
            ModelProblem::Parse("not UTF-8 text".into()),
        )
    })?;
    toml::from_str(text).map_err(|err| {
        let (element, field, line) = toml_place(text, &err);
        e.at(
            MANIFEST_FILE,
            element,
            field,
            ModelProblem::Parse(format!("line {line}: {}", err.message())),
        )
    })
}

/// The URDF's path in the folder.
fn urdf_path(e: &Errors<'_>, files: &ModelFiles, m: &ModelManifest) -> Result<String, ModelError> {
    if let Some(p) = &m.urdf {
        return if files.contains(p) {
            Ok(p.clone())
        } else {
            Err(e.at(
                MANIFEST_FILE,
                "(top)",
                "urdf",
                ModelProblem::MissingFile(p.clone()),
            ))
        };
    }
    let urdfs: Vec<&str> = files
        .paths()
        .filter(|p| p.to_ascii_lowercase().ends_with(".urdf"))
        .collect();
    match urdfs.as_slice() {
        [one] => Ok((*one).to_owned()),
        [] => Err(e.at("(folder)", "(folder)", "urdf", ModelProblem::NoUrdf)),
        several => Err(e.at(
            "(folder)",
            "(folder)",
            "urdf",
            ModelProblem::SeveralUrdfs(several.iter().map(|s| (*s).to_owned()).collect()),
        )),
    }
}

/// The folder path a URDF mesh filename names.
fn resolve_mesh(
    files: &ModelFiles,
    urdf_dir: &str,
    filename: &str,
) -> Result<String, ModelProblem> {
    let ext = filename
        .rsplit_once('.')
        .map(|(_, x)| x.to_ascii_lowercase())
        .unwrap_or_default();
    if !MESH_EXTENSIONS.contains(&ext.as_str()) {
        return Err(ModelProblem::UnsupportedMesh(filename.to_owned()));
    }
    if let Some(rest) = filename.strip_prefix("package://") {
        let (_, path) = rest.split_once('/').unwrap_or(("", rest));
        let chunks: Vec<&str> = path.split('/').filter(|c| !c.is_empty()).collect();
        for start in 0..chunks.len() {
            let candidate = chunks[start..].join("/");
            if files.contains(&candidate) {
                return Ok(candidate);
            }
        }
        return Err(ModelProblem::MissingMesh(filename.to_owned()));
    }
    if filename.starts_with("file://") || filename.starts_with('/') || filename.contains("://") {
        return Err(ModelProblem::MeshOutsideFolder(filename.to_owned()));
    }
    for dir in [urdf_dir, ""] {
        let mut parts: Vec<&str> = dir.split('/').filter(|c| !c.is_empty()).collect();
        let mut inside = true;
        for c in filename.split('/') {
            match c {
                "" | "." => {}
                ".." => inside &= parts.pop().is_some(),
                c => parts.push(c),
            }
        }
        if !inside {
            return Err(ModelProblem::MeshOutsideFolder(filename.to_owned()));
        }
        let candidate = parts.join("/");
        if files.contains(&candidate) {
            return Ok(candidate);
        }
    }
    Err(ModelProblem::MissingMesh(filename.to_owned()))
}

/// Loads a model from its folder's files; `name` is the folder's name.
///
/// # Errors
/// The first mistake found, with the file, element and field it is in.
#[allow(clippy::too_many_lines)] // one pass over the folder, in the order the defaults need
pub fn load(name: &str, files: ModelFiles) -> Result<RobotModel, ModelError> {
    let e = Errors { model: name };
    if !is_model_name(name) {
        return Err(e.at(
            "(folder)",
            "(folder)",
            "name",
            ModelProblem::BadName(name.to_owned()),
        ));
    }
    let m = manifest(&e, &files)?;
    let urdf_path = urdf_path(&e, &files, &m)?;
    let file = urdf_path.as_str();
    let urdf = std::str::from_utf8(files.get(file).unwrap_or_default())
        .map_err(|_| {
            e.at(
                file,
                "(file)",
                "(file)",
                ModelProblem::Parse("not UTF-8 text".into()),
            )
        })?
        .to_owned();
    let robot = urdf_rs::read_from_string(&urdf).map_err(|err| {
        e.at(
            file,
            "(file)",
            "(file)",
            ModelProblem::Parse(err.to_string()),
        )
    })?;
    let tree = Tree::new(&e, file, &robot)?;

    // Meshes.
    let urdf_dir = file.rsplit_once('/').map_or("", |(d, _)| d);
    let mut meshes = BTreeMap::new();
    for l in &robot.links {
        let geometries = l
            .visual
            .iter()
            .map(|v| ("visual", &v.geometry))
            .chain(l.collision.iter().map(|c| ("collision", &c.geometry)));
        for (what, g) in geometries {
            if let urdf_rs::Geometry::Mesh { filename, scale } = g {
                let element = format!("link `{}` {what}", l.name);
                let path = resolve_mesh(&files, urdf_dir, filename)
                    .map_err(|p| e.at(file, element.clone(), "geometry.mesh.filename", p))?;
                if let Some(s) = scale {
                    if s.0.iter().any(|v| !v.is_finite() || *v == 0.0) {
                        return Err(e.at(
                            file,
                            element,
                            "geometry.mesh.scale",
                            ModelProblem::BadValue(format!(
                                "{:?} must be finite and non-zero",
                                s.0
                            )),
                        ));
                    }
                }
                meshes.insert(filename.clone(), path);
            }
        }
    }

    // Frames and family.
    let frame = |field: &str, link: &str| -> Result<(), ModelError> {
        if tree.has_link(link) {
            Ok(())
        } else {
            Err(e.at(
                MANIFEST_FILE,
                "(top)",
                field,
                ModelProblem::UnknownLink(link.to_owned()),
            ))
        }
    };
    let base = m.base.clone().unwrap_or_else(|| tree.root.to_owned());
    frame("base", &base)?;
    let moving: Vec<&urdf_rs::Joint> = robot.joints.iter().filter(|j| is_moving(j)).collect();
    let all_continuous = moving.len() >= 2
        && moving
            .iter()
            .all(|j| j.joint_type == urdf_rs::JointType::Continuous);
    let family_guess = if all_continuous && m.flange.is_none() {
        ModelFamily::DifferentialDrive
    } else {
        ModelFamily::SerialArm
    };
    let family = m.family.unwrap_or(family_guess);
    let (flange, tool, chain) = if family.is_arm() {
        let flange = match &m.flange {
            Some(f) => {
                frame("flange", f)?;
                f.clone()
            }
            None => tree
                .default_flange(&base)
                .ok_or_else(|| {
                    e.at(
                        file,
                        "(robot)",
                        "(joints)",
                        ModelProblem::NoChain(format!("no moving joint below `{base}`")),
                    )
                })?
                .to_owned(),
        };
        let chain = tree.path(&base, &flange).ok_or_else(|| {
            e.at(
                MANIFEST_FILE,
                "(top)",
                "flange",
                ModelProblem::NoChain(format!("`{flange}` is not below the base `{base}`")),
            )
        })?;
        if let Some(j) = chain.iter().find(|j| j.mimic.is_some()) {
            return Err(e.at(
                file,
                format!("joint `{}`", j.name),
                "mimic",
                ModelProblem::UnsupportedJoint("a mimic joint between base and flange".into()),
            ));
        }
        if !chain.iter().any(|j| is_moving(j)) {
            return Err(e.at(
                MANIFEST_FILE,
                "(top)",
                "flange",
                ModelProblem::NoChain(format!("no moving joint between `{base}` and `{flange}`")),
            ));
        }
        let tool = m.tool.clone().unwrap_or_else(|| flange.clone());
        frame("tool", &tool)?;
        if !tree.fixed_below(&flange, &tool) {
            return Err(e.at(
                MANIFEST_FILE,
                "(top)",
                "tool",
                ModelProblem::NoChain(format!(
                    "`{tool}` is not fixed to the flange `{flange}` (it must be the flange or below it through fixed joints)"
                )),
            ));
        }
        (Some(flange), Some(tool), chain)
    } else {
        if !all_continuous {
            return Err(e.at(
                MANIFEST_FILE,
                "(top)",
                "family",
                ModelProblem::BadValue(
                    "a differential drive has only continuous moving joints (at least two)".into(),
                ),
            ));
        }
        (None, None, Vec::new())
    };
    let family = match (m.family, family) {
        (None, ModelFamily::SerialArm)
            if chain
                .iter()
                .find(|j| is_moving(j))
                .is_some_and(|j| j.joint_type == urdf_rs::JointType::Prismatic) =>
        {
            ModelFamily::ArmOnRail
        }
        (_, f) => f,
    };

    // Joints on the wire.
    let wire: Vec<&urdf_rs::Joint> = if family.is_arm() {
        chain.iter().copied().filter(|j| is_moving(j)).collect()
    } else {
        moving.clone()
    };
    let mut joints = Vec::with_capacity(wire.len());
    for j in &wire {
        joints.push(joint_spec(&e, file, j, m.joints.get(&j.name))?);
    }
    let gripper = gripper(&e, &tree, flange.as_deref(), m.gripper.as_ref())?;
    for key in m.joints.keys() {
        let known = wire.iter().any(|j| j.name == *key);
        if !known {
            return Err(e.at(
                MANIFEST_FILE,
                format!("joints.{key}"),
                "(table)",
                ModelProblem::UnknownJoint(key.clone()),
            ));
        }
    }

    // The rail.
    let rail = if family == ModelFamily::ArmOnRail {
        let first = wire.first().copied();
        match (&m.rail, first) {
            (Some(r), Some(f))
                if r.joint == f.name && f.joint_type == urdf_rs::JointType::Prismatic =>
            {
                let n = r.axis.iter().map(|v| v * v).sum::<f64>().sqrt();
                if !(n.is_finite() && (n - 1.0).abs() < 1e-6) {
                    return Err(e.at(
                        MANIFEST_FILE,
                        "rail",
                        "axis",
                        ModelProblem::BadValue(format!("{:?} is not a unit vector", r.axis)),
                    ));
                }
                Some(RailSpec {
                    joint: r.joint.clone(),
                    axis: r.axis,
                })
            }
            (Some(r), _) => {
                return Err(e.at(
                    MANIFEST_FILE,
                    "rail",
                    "joint",
                    ModelProblem::BadValue(format!(
                        "`{}` is not the first moving joint of the chain, a prismatic one",
                        r.joint
                    )),
                ))
            }
            (None, Some(f)) if f.joint_type == urdf_rs::JointType::Prismatic => {
                // The axis in the base frame, when nothing before it turns.
                let path = tree.path(&base, &f.child.link).unwrap_or_default();
                let turned = path
                    .iter()
                    .any(|j| j.origin.rpy.0.iter().any(|v| *v != 0.0));
                if turned {
                    return Err(e.at(
                        MANIFEST_FILE,
                        "rail",
                        "axis",
                        ModelProblem::BadValue(format!(
                            "the rail `{}` is turned against the base: give [rail] joint and axis",
                            f.name
                        )),
                    ));
                }
                Some(RailSpec {
                    joint: f.name.clone(),
                    axis: f.axis.xyz.0,
                })
            }
            _ => {
                return Err(e.at(
                    MANIFEST_FILE,
                    "(top)",
                    "family",
                    ModelProblem::BadValue("an arm on a rail starts with a prismatic joint".into()),
                ))
            }
        }
    } else {
        if m.rail.is_some() {
            return Err(e.at(
                MANIFEST_FILE,
                "rail",
                "(table)",
                ModelProblem::BadValue(format!("a {} has no rail", family.as_str())),
            ));
        }
        None
    };

    // The D-H table.
    let dh = match &m.dh {
        None => None,
        Some(t) => {
            let revolute: Vec<&str> = wire
                .iter()
                .filter(|j| j.joint_type != urdf_rs::JointType::Prismatic)
                .map(|j| j.name.as_str())
                .collect();
            let rows: Vec<&str> = t.rows.iter().map(|r| r.joint.as_str()).collect();
            if rows != revolute {
                return Err(e.at(
                    MANIFEST_FILE,
                    "dh",
                    "rows",
                    ModelProblem::BadValue(format!(
                        "one row per revolute joint of the chain, in order: {revolute:?}, not {rows:?}"
                    )),
                ));
            }
            let deg = std::f64::consts::PI / 180.0;
            Some(DhTable {
                convention: t.convention,
                rows: t
                    .rows
                    .iter()
                    .map(|r| DhRow {
                        joint: r.joint.clone(),
                        alpha: r.alpha_deg * deg,
                        a: r.a_mm / 1000.0,
                        d: r.d_mm / 1000.0,
                        theta_offset: r.offset_deg * deg,
                    })
                    .collect(),
            })
        }
    };

    // The mobile base.
    if m.mobile_base.is_some() != (family == ModelFamily::DifferentialDrive) {
        return Err(e.at(
            MANIFEST_FILE,
            "mobile_base",
            "(table)",
            ModelProblem::BadValue(
                "a differential drive needs [mobile_base], and only it has one".into(),
            ),
        ));
    }

    // Servo responses, spheres, rate.
    let emulator = m.emulator.clone().unwrap_or_default();
    let default_servo = emulator.servo.unwrap_or_default();
    let check_servo = |element: &str, s: &ServoModel| {
        s.validate()
            .map_err(|msg| e.at(MANIFEST_FILE, element, "servo", ModelProblem::BadValue(msg)))
    };
    check_servo("emulator", &default_servo)?;
    for (joint, s) in &emulator.joint_servo {
        if !wire.iter().any(|j| j.name == *joint) {
            return Err(e.at(
                MANIFEST_FILE,
                format!("emulator.joint_servo.{joint}"),
                "(table)",
                ModelProblem::UnknownJoint(joint.clone()),
            ));
        }
        check_servo(&format!("emulator.joint_servo.{joint}"), s)?;
    }
    let servo = wire
        .iter()
        .map(|j| {
            emulator
                .joint_servo
                .get(&j.name)
                .copied()
                .unwrap_or(default_servo)
        })
        .collect();
    for (i, s) in m.collision_sphere.iter().enumerate() {
        let element = format!("collision_sphere[{i}]");
        if !tree.has_link(&s.link) {
            return Err(e.at(
                MANIFEST_FILE,
                element,
                "link",
                ModelProblem::UnknownLink(s.link.clone()),
            ));
        }
        if !(s.radius_m.is_finite() && s.radius_m > 0.0)
            || s.center_m.iter().any(|v| !v.is_finite())
        {
            return Err(e.at(
                MANIFEST_FILE,
                element,
                "radius_m",
                ModelProblem::BadValue("a finite centre and a positive radius".into()),
            ));
        }
    }
    let rate_hz = m.rate_hz.unwrap_or(DEFAULT_RATE_HZ);
    if !(rate_hz.is_finite() && rate_hz > 0.0 && rate_hz <= 1000.0) {
        return Err(e.at(
            MANIFEST_FILE,
            "(top)",
            "rate_hz",
            ModelProblem::BadValue(format!("{rate_hz} must be within (0, 1000] Hz")),
        ));
    }

    Ok(RobotModel {
        name: name.to_owned(),
        hash: files.hash(),
        title: m.title.clone().unwrap_or_else(|| robot.name.clone()),
        source: m.source.clone().unwrap_or_default(),
        urdf_path,
        urdf,
        family,
        base,
        flange,
        tool,
        rate_hz,
        joints,
        gripper,
        rail,
        dh,
        mobile_base: m.mobile_base.clone(),
        servo,
        spheres: m.collision_sphere.clone(),
        meshes,
        manifest: m,
        files,
    })
}
