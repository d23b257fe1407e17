//! One wire joint's limits and home, and the gripper, from the URDF and the manifest.

use super::tree::{is_moving, joint_type_name, Tree};
use super::{Errors, DEFAULT_ACCELERATION_PER_VELOCITY_PER_S, DEFAULT_GRIPPER_MAX_CURRENT_MA};
use crate::robot_model::manifest::{GripperManifest, JointManifest, JointUnit, MANIFEST_FILE};
use crate::robot_model::{ModelError, ModelProblem};
use crate::robots::{GripperSpec, JointSpec, JointType, JERK_PER_ACCELERATION_PER_S};

/// One wire joint's spec from the URDF and the manifest.
#[allow(clippy::too_many_lines)] // one check per limit, each naming where its value came from
pub(super) fn joint_spec(
    e: &Errors<'_>,
    file: &str,
    j: &urdf_rs::Joint,
    m: Option<&JointManifest>,
) -> Result<JointSpec, ModelError> {
    let element = format!("joint `{}`", j.name);
    let mfile = MANIFEST_FILE;
    let melement = format!("joints.{}", j.name);
    let joint_type = match j.joint_type {
        urdf_rs::JointType::Revolute => JointType::Revolute,
        urdf_rs::JointType::Continuous => JointType::Continuous,
        urdf_rs::JointType::Prismatic => JointType::Prismatic,
        _ => {
            return Err(e.at(
                file,
                element,
                "type",
                ModelProblem::UnsupportedJoint(joint_type_name(&j.joint_type).into()),
            ))
        }
    };
    let m = m.cloned().unwrap_or_default();
    let angle = joint_type != JointType::Prismatic;
    let unit = m
        .unit
        .unwrap_or(if angle { JointUnit::Rad } else { JointUnit::M });
    if unit.is_angle() != angle {
        return Err(e.at(
            mfile,
            melement,
            "unit",
            ModelProblem::BadValue(format!(
                "a {} joint takes {}",
                joint_type_name(&j.joint_type),
                if angle { "rad or deg" } else { "m or mm" }
            )),
        ));
    }
    let s = unit.to_si();
    let from_manifest = |v: Option<f64>| v.map(|v| v * s);
    // Which file a value came from, for its error.
    let place = |field: &str, manifest: bool| -> (&str, String, String) {
        if manifest {
            (mfile, melement.clone(), field.to_owned())
        } else {
            (file, element.clone(), format!("limit.{field}"))
        }
    };
    let (lower, upper) = if joint_type == JointType::Continuous {
        if m.lower.is_some() || m.upper.is_some() {
            return Err(e.at(
                mfile,
                melement,
                "lower",
                ModelProblem::BadValue("a continuous joint has no position limits".into()),
            ));
        }
        (f64::NEG_INFINITY, f64::INFINITY)
    } else {
        let lower = from_manifest(m.lower).unwrap_or(j.limit.lower);
        let upper = from_manifest(m.upper).unwrap_or(j.limit.upper);
        for (field, v, given) in [
            ("lower", lower, m.lower.is_some()),
            ("upper", upper, m.upper.is_some()),
        ] {
            if !v.is_finite() {
                let (f, el, fi) = place(field, given);
                return Err(e.at(
                    f,
                    el,
                    fi,
                    ModelProblem::BadValue(format!("{v} is not a finite limit")),
                ));
            }
        }
        if lower >= upper {
            let (f, el, fi) = place("lower", m.lower.is_some());
            return Err(e.at(
                f,
                el,
                fi,
                ModelProblem::BadValue(format!(
                    "lower {lower} is not below upper {upper} (inverted limits)"
                )),
            ));
        }
        (lower, upper)
    };
    let positive = |field: &str, v: f64, given: bool| -> Result<f64, ModelError> {
        if v.is_finite() && v > 0.0 {
            Ok(v)
        } else {
            let (f, el, fi) = place(field, given);
            Err(e.at(
                f,
                el,
                fi,
                ModelProblem::BadValue(format!("{v} must be a positive number")),
            ))
        }
    };
    let max_velocity = positive(
        "velocity",
        from_manifest(m.max_velocity).unwrap_or(j.limit.velocity),
        m.max_velocity.is_some(),
    )?;
    let urdf_acc = (j.limit.acceleration.is_finite() && j.limit.acceleration > 0.0)
        .then_some(j.limit.acceleration);
    let max_acceleration = positive(
        "acceleration",
        from_manifest(m.max_acceleration)
            .or(urdf_acc)
            .unwrap_or(max_velocity * DEFAULT_ACCELERATION_PER_VELOCITY_PER_S),
        m.max_acceleration.is_some(),
    )?;
    let urdf_jerk = (j.limit.jerk.is_finite() && j.limit.jerk > 0.0).then_some(j.limit.jerk);
    let max_jerk = positive(
        "jerk",
        from_manifest(m.max_jerk)
            .or(urdf_jerk)
            .unwrap_or(max_acceleration * JERK_PER_ACCELERATION_PER_S),
        m.max_jerk.is_some(),
    )?;
    let home = match from_manifest(m.home) {
        Some(h) if h.is_finite() && (lower..=upper).contains(&h) => h,
        Some(h) => {
            return Err(e.at(
                mfile,
                melement,
                "home",
                ModelProblem::BadValue(format!("home {h} is outside the limits {lower}..{upper}")),
            ))
        }
        None if (lower..=upper).contains(&0.0) => 0.0,
        None => 0.5 * (lower + upper),
    };
    Ok(JointSpec {
        name: j.name.clone(),
        joint_type,
        lower,
        upper,
        max_velocity,
        max_acceleration,
        max_jerk,
        home,
    })
}

/// The gripper: the manifest's, else the one non-mimic prismatic joint below the flange.
pub(super) fn gripper(
    e: &Errors<'_>,
    tree: &Tree<'_>,
    flange: Option<&str>,
    m: Option<&GripperManifest>,
) -> Result<Option<GripperSpec>, ModelError> {
    let below_flange =
        |j: &urdf_rs::Joint| flange.is_some_and(|f| tree.path(f, &j.child.link).is_some());
    let joint = if let Some(name) = m.and_then(|g| g.joint.as_deref()) {
        let Some(j) = tree.robot.joints.iter().find(|j| j.name == name) else {
            return Err(e.at(
                MANIFEST_FILE,
                "gripper",
                "joint",
                ModelProblem::UnknownJoint(name.to_owned()),
            ));
        };
        if !is_moving(j) || j.mimic.is_some() || !below_flange(j) {
            return Err(e.at(
                MANIFEST_FILE,
                "gripper",
                "joint",
                ModelProblem::BadValue(format!(
                    "`{name}` must be a moving, non-mimic joint below the flange"
                )),
            ));
        }
        Some(j)
    } else {
        let fingers: Vec<&urdf_rs::Joint> = tree
            .robot
            .joints
            .iter()
            .filter(|j| {
                j.joint_type == urdf_rs::JointType::Prismatic
                    && j.mimic.is_none()
                    && below_flange(j)
            })
            .collect();
        match fingers.as_slice() {
            [one] => Some(*one),
            _ => None,
        }
    };
    if m.is_none() && joint.is_none() {
        return Ok(None);
    }
    let stroke_from_joint = joint.map(|j| {
        let mimics = tree
            .robot
            .joints
            .iter()
            .filter(|o| o.mimic.as_ref().is_some_and(|mm| mm.joint == j.name))
            .count();
        let travel = (j.limit.upper - j.limit.lower).abs();
        let per_m = if j.joint_type == urdf_rs::JointType::Prismatic {
            1000.0
        } else {
            0.0
        };
        travel * per_m * (1 + mimics) as f64
    });
    let stroke_mm = m
        .and_then(|g| g.stroke_mm)
        .or(stroke_from_joint.filter(|s| *s > 0.0));
    let Some(stroke_mm) = stroke_mm.filter(|s| s.is_finite() && *s > 0.0) else {
        return Err(e.at(
            MANIFEST_FILE,
            "gripper",
            "stroke_mm",
            ModelProblem::BadValue(
                "a positive stroke is needed (no prismatic finger joint gives it)".into(),
            ),
        ));
    };
    let max_current_ma = m
        .and_then(|g| g.max_current_ma)
        .unwrap_or(DEFAULT_GRIPPER_MAX_CURRENT_MA);
    let damage_current_ma = m
        .and_then(|g| g.damage_current_ma)
        .unwrap_or(max_current_ma);
    for (field, v) in [
        ("max_current_ma", max_current_ma),
        ("damage_current_ma", damage_current_ma),
    ] {
        if !(v.is_finite() && v > 0.0) {
            return Err(e.at(
                MANIFEST_FILE,
                "gripper",
                field,
                ModelProblem::BadValue(format!("{v} must be a positive number")),
            ));
        }
    }
    Ok(Some(GripperSpec {
        stroke_mm,
        damage_current_ma,
        max_current_ma,
        joint: joint.map(|j| j.name.clone()),
    }))
}
