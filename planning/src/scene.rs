//! Scene documents: the fixed objects of a cell, as typed data (`deploy/scenes/*.json`).
//!
//! ```json
//! {"name": "jetcobot-cell",
//!  "objects": [{"name": "obstacle", "shape": {"box": {"size_m": [0.06, 0.06, 0.3]}},
//!               "position_m": [0.18, 0.0, 0.15], "rpy": [0, 0, 0]}],
//!  "grids": [{"name": "pillar", "shape": {"cylinder": {"radius_m": 0.01, "length_m": 0.08}},
//!             "origin_m": [0.3, 0.2, 0.04], "step_m": [0.1, 0.1], "count": [5, 40]}]}
//! ```
//! Cylinders stand along their local z axis; `rpy` is roll, pitch, yaw in radians.

use nalgebra::{Isometry3, Translation3, UnitQuaternion};
use serde::{Deserialize, Serialize};

/// The cell scene of a robot kind (`deploy/scenes/`, embedded at compile time): the wiring
/// bench with its grid of guiding pillars, the `JetCobot` cell with its fixed obstacle, the
/// jackal's 10 x 10 m floor with two cylinders, the UR5 cell with a fixture and a guard; any
/// other model stands in the open (`open.json`: nothing but itself).
#[must_use]
pub fn default_scene(kind: protocol::RobotKind) -> &'static str {
    match kind {
        protocol::RobotKind::Wiring7 => include_str!("../../deploy/scenes/wiring-bench.json"),
        protocol::RobotKind::Jetcobot => include_str!("../../deploy/scenes/jetcobot-cell.json"),
        protocol::RobotKind::Jackal => include_str!("../../deploy/scenes/jackal-floor.json"),
        protocol::RobotKind::Ur5 => include_str!("../../deploy/scenes/ur5-cell.json"),
        _ => include_str!("../../deploy/scenes/open.json"),
    }
}

/// The placed objects of [`default_scene`].
pub fn default_placed(kind: protocol::RobotKind) -> Result<Vec<Placed>, SceneError> {
    SceneDoc::parse(default_scene(kind))?.placed()
}

/// A primitive shape.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum ShapeDoc {
    /// A box with its full edge lengths.
    Box {
        /// Edge lengths, m.
        size_m: [f64; 3],
    },
    /// A cylinder along local z.
    Cylinder {
        /// Radius, m.
        radius_m: f64,
        /// Length, m.
        length_m: f64,
    },
    /// A sphere.
    Sphere {
        /// Radius, m.
        radius_m: f64,
    },
}

impl ShapeDoc {
    /// The shape as viewers draw it (the web page, the recordings' Foxglove scene).
    #[must_use]
    pub fn visual(&self) -> kinematics::urdf::VisualShape {
        use kinematics::urdf::VisualShape;
        match *self {
            Self::Box { size_m } => VisualShape::Box { size: size_m },
            Self::Cylinder { radius_m, length_m } => VisualShape::Cylinder {
                radius: radius_m,
                length: length_m,
            },
            Self::Sphere { radius_m } => VisualShape::Sphere { radius: radius_m },
        }
    }
}

/// One object.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObjectDoc {
    /// Name, unique in the scene.
    pub name: String,
    /// Shape.
    pub shape: ShapeDoc,
    /// Position of the shape's centre, m.
    pub position_m: [f64; 3],
    /// Orientation, roll-pitch-yaw, rad.
    #[serde(default)]
    pub rpy: [f64; 3],
}

/// A rectangular grid of identical objects (the guiding pillars of a wiring bench).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GridDoc {
    /// Name prefix: objects are `<name>-<i>-<j>`.
    pub name: String,
    /// Shape of every object.
    pub shape: ShapeDoc,
    /// Centre of object (0, 0), m.
    pub origin_m: [f64; 3],
    /// Spacing along x and y, m.
    pub step_m: [f64; 2],
    /// Number of objects along x and y.
    pub count: [u32; 2],
}

/// A scene document.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneDoc {
    /// Scene name.
    pub name: String,
    /// Objects.
    #[serde(default)]
    pub objects: Vec<ObjectDoc>,
    /// Grids of objects.
    #[serde(default)]
    pub grids: Vec<GridDoc>,
}

/// Why a scene document is refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SceneError {
    /// Not valid JSON for the schema.
    #[error("scene document is invalid: {0}")]
    Parse(String),
    /// A dimension that is not positive and finite.
    #[error("object `{object}`: {field} must be positive, got {value}")]
    BadDimension {
        /// Object name.
        object: String,
        /// Field.
        field: &'static str,
        /// Value.
        value: f64,
    },
    /// Two objects with one name.
    #[error("object name `{0}` is used twice")]
    DuplicateName(String),
}

/// A placed object of a scene.
#[derive(Debug, Clone, PartialEq)]
pub struct Placed {
    /// Name.
    pub name: String,
    /// Shape.
    pub shape: ShapeDoc,
    /// Pose of the shape's centre.
    pub pose: Isometry3<f64>,
}

fn check_shape(object: &str, s: &ShapeDoc) -> Result<(), SceneError> {
    let bad = |field: &'static str, value: f64| {
        (!(value.is_finite() && value > 0.0)).then(|| SceneError::BadDimension {
            object: object.to_owned(),
            field,
            value,
        })
    };
    let err = match s {
        ShapeDoc::Box { size_m } => size_m.iter().find_map(|v| bad("size_m", *v)),
        ShapeDoc::Cylinder { radius_m, length_m } => {
            bad("radius_m", *radius_m).or_else(|| bad("length_m", *length_m))
        }
        ShapeDoc::Sphere { radius_m } => bad("radius_m", *radius_m),
    };
    err.map_or(Ok(()), Err)
}

impl SceneDoc {
    /// Parses and checks a scene document.
    pub fn parse(text: &str) -> Result<Self, SceneError> {
        let doc: SceneDoc =
            serde_json::from_str(text).map_err(|e| SceneError::Parse(e.to_string()))?;
        doc.placed()?;
        Ok(doc)
    }

    /// Every object, grids expanded, with its pose.
    pub fn placed(&self) -> Result<Vec<Placed>, SceneError> {
        let mut out = Vec::new();
        for o in &self.objects {
            check_shape(&o.name, &o.shape)?;
            let p = o.position_m;
            out.push(Placed {
                name: o.name.clone(),
                shape: o.shape.clone(),
                pose: Isometry3::from_parts(
                    Translation3::new(p[0], p[1], p[2]),
                    UnitQuaternion::from_euler_angles(o.rpy[0], o.rpy[1], o.rpy[2]),
                ),
            });
        }
        for g in &self.grids {
            check_shape(&g.name, &g.shape)?;
            for i in 0..g.count[0] {
                for j in 0..g.count[1] {
                    out.push(Placed {
                        name: format!("{}-{i}-{j}", g.name),
                        shape: g.shape.clone(),
                        pose: Isometry3::translation(
                            g.origin_m[0] + f64::from(i) * g.step_m[0],
                            g.origin_m[1] + f64::from(j) * g.step_m[1],
                            g.origin_m[2],
                        ),
                    });
                }
            }
        }
        let mut names: Vec<&str> = out.iter().map(|p| p.name.as_str()).collect();
        names.sort_unstable();
        if let Some(w) = names.windows(2).find(|w| w[0] == w[1]) {
            return Err(SceneError::DuplicateName(w[0].to_owned()));
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_scenes_parse() {
        for kind in protocol::RobotKind::ALL {
            let doc = SceneDoc::parse(default_scene(kind)).unwrap();
            assert!(!doc.placed().unwrap().is_empty(), "{kind}");
        }
        let bench = SceneDoc::parse(default_scene(protocol::RobotKind::Wiring7)).unwrap();
        assert_eq!(
            bench
                .placed()
                .unwrap()
                .iter()
                .filter(|p| p.name.starts_with("pillar"))
                .count(),
            63
        );
    }

    #[test]
    fn grids_expand_and_bad_input_is_named() {
        let doc = SceneDoc::parse(
            r#"{"name":"t","grids":[{"name":"p","shape":{"cylinder":{"radius_m":0.01,"length_m":0.1}},
               "origin_m":[0,0,0.05],"step_m":[0.1,0.2],"count":[3,2]}]}"#,
        )
        .unwrap();
        let placed = doc.placed().unwrap();
        assert_eq!(placed.len(), 6);
        assert!((placed[5].pose.translation.vector.y - 0.2).abs() < 1e-12);
        let err = SceneDoc::parse(r#"{"name":"t","objects":[{"name":"b","shape":{"box":{"size_m":[1,0,1]}},"position_m":[0,0,0]}]}"#)
            .unwrap_err();
        assert!(
            err.to_string()
                .contains("object `b`: size_m must be positive"),
            "{err}"
        );
        assert!(SceneDoc::parse(r#"{"name":"t","things":[]}"#).is_err());
    }
}
