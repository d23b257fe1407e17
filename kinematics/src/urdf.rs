//! The robots' URDF descriptions, parsed with `urdf-rs`, and forward kinematics along their
//! joint tree (seed 002's validation step: the URDF FK must equal the D-H FK).

use std::collections::HashMap;

use nalgebra::{Isometry3, Translation3, Unit, UnitQuaternion, Vector3};
use protocol::RobotKind;

/// Why a URDF cannot be used.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum UrdfError {
    /// The parser refused the document.
    #[error("URDF of {kind} does not parse: {message}")]
    Parse {
        /// Kind.
        kind: RobotKind,
        /// Parser message.
        message: String,
    },
    /// No chain of joints leads from the root to the link.
    #[error("URDF of {kind}: no joint chain from `{root}` to `{tip}`")]
    NoChain {
        /// Kind.
        kind: RobotKind,
        /// Root link.
        root: String,
        /// Tip link.
        tip: String,
    },
    /// A movable joint of the chain is not a joint of the description.
    #[error("URDF of {kind}: joint `{joint}` is not in the robot description")]
    UnknownJoint {
        /// Kind.
        kind: RobotKind,
        /// Joint name.
        joint: String,
    },
}

/// One joint of a URDF chain.
#[derive(Debug, Clone, PartialEq)]
pub struct UrdfJoint {
    /// Joint name.
    pub name: String,
    /// Fixed transform from the parent link to the joint frame.
    pub origin: Isometry3<f64>,
    /// Motion: `None` for fixed joints.
    pub motion: Option<Motion>,
    /// Child link name.
    pub child: String,
    /// Index of the joint's value in the robot's joint order (movable joints).
    pub index: Option<usize>,
    /// Position limits (lower, upper) for movable joints.
    pub limits: Option<(f64, f64)>,
}

/// How a joint moves.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Motion {
    /// Rotation about a unit axis.
    Revolute(Unit<Vector3<f64>>),
    /// Translation along a unit axis.
    Prismatic(Unit<Vector3<f64>>),
}

/// A URDF joint's motion and the index of its value in the robot's joint order.
fn joint_motion(
    kind: RobotKind,
    names: &[String],
    j: &urdf_rs::Joint,
) -> Result<(Option<Motion>, Option<usize>), UrdfError> {
    let axis = Unit::new_normalize(Vector3::new(j.axis.xyz[0], j.axis.xyz[1], j.axis.xyz[2]));
    let motion = match j.joint_type {
        urdf_rs::JointType::Revolute | urdf_rs::JointType::Continuous => {
            Some(Motion::Revolute(axis))
        }
        urdf_rs::JointType::Prismatic => Some(Motion::Prismatic(axis)),
        _ => None,
    };
    let index = match motion {
        Some(_) => Some(names.iter().position(|n| *n == j.name).ok_or_else(|| {
            UrdfError::UnknownJoint {
                kind,
                joint: j.name.clone(),
            }
        })?),
        None => None,
    };
    Ok((motion, index))
}

/// True when `j` is fixed or one of the joints the robot reports (`names`).
fn is_reported(names: &[String], j: &urdf_rs::Joint) -> bool {
    matches!(
        j.joint_type,
        urdf_rs::JointType::Fixed | urdf_rs::JointType::Floating | urdf_rs::JointType::Planar
    ) || names.contains(&j.name)
}

/// The chain of joints from `world` to a tip link of a robot's URDF.
#[derive(Debug, Clone, PartialEq)]
pub struct UrdfChain {
    /// Kind.
    pub kind: RobotKind,
    /// Joints from the root to the tip.
    pub joints: Vec<UrdfJoint>,
}

/// The pose of a URDF `<origin>`.
#[must_use]
pub fn pose(p: &urdf_rs::Pose) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::new(p.xyz[0], p.xyz[1], p.xyz[2]),
        UnitQuaternion::from_euler_angles(p.rpy[0], p.rpy[1], p.rpy[2]),
    )
}

impl UrdfChain {
    /// The chain from `root` to `tip` of `kind`'s URDF.
    pub fn of(kind: RobotKind, root: &str, tip: &str) -> Result<Self, UrdfError> {
        let robot = urdf_rs::read_from_string(kind.urdf()).map_err(|e| UrdfError::Parse {
            kind,
            message: e.to_string(),
        })?;
        let by_child: HashMap<&str, &urdf_rs::Joint> = robot
            .joints
            .iter()
            .map(|j| (j.child.link.as_str(), j))
            .collect();
        let names = kind.description().joint_names();
        let mut chain = Vec::new();
        let mut link = tip.to_owned();
        while link != root {
            let Some(j) = by_child.get(link.as_str()) else {
                return Err(UrdfError::NoChain {
                    kind,
                    root: root.into(),
                    tip: tip.into(),
                });
            };
            let (motion, index) = joint_motion(kind, &names, j)?;
            let limits = (j.joint_type == urdf_rs::JointType::Revolute
                || j.joint_type == urdf_rs::JointType::Prismatic)
                .then_some((j.limit.lower, j.limit.upper));
            chain.push(UrdfJoint {
                name: j.name.clone(),
                origin: pose(&j.origin),
                motion,
                child: j.child.link.clone(),
                index,
                limits,
            });
            link.clone_from(&j.parent.link);
        }
        chain.reverse();
        Ok(Self {
            kind,
            joints: chain,
        })
    }

    /// The arm chain of `kind` from `world` to `flange`.
    pub fn arm(kind: RobotKind) -> Result<Self, UrdfError> {
        Self::of(kind, "world", "flange")
    }

    /// The tip pose for joint values `q` (robot joint order).
    #[must_use]
    pub fn fk(&self, q: &[f64]) -> Isometry3<f64> {
        let mut t = Isometry3::identity();
        for j in &self.joints {
            t *= j.origin;
            let v = j.index.and_then(|i| q.get(i)).copied().unwrap_or(0.0);
            match j.motion {
                Some(Motion::Revolute(axis)) => t *= UnitQuaternion::from_axis_angle(&axis, v),
                Some(Motion::Prismatic(axis)) => t *= Translation3::from(axis.into_inner() * v),
                None => {}
            }
        }
        t
    }
}

/// One joint of a [`UrdfTree`].
#[derive(Debug, Clone, PartialEq)]
pub struct TreeJoint {
    /// Joint name.
    pub name: String,
    /// Index of the parent link.
    pub parent: usize,
    /// Index of the child link.
    pub child: usize,
    /// Fixed transform from the parent link to the joint frame.
    pub origin: Isometry3<f64>,
    /// Motion, `None` for fixed joints.
    pub motion: Option<Motion>,
    /// Index of the joint's value in the robot's joint order.
    pub index: Option<usize>,
}

/// Every link of a robot's URDF and the joints between them, parents before children. Moving
/// joints the robot does not report (a gripper's fingers, mimic joints) are fixed at zero.
#[derive(Debug, Clone, PartialEq)]
pub struct UrdfTree {
    /// Kind.
    pub kind: RobotKind,
    /// Link names; link 0 is the root.
    pub links: Vec<String>,
    /// Joints in topological order.
    pub joints: Vec<TreeJoint>,
}

impl UrdfTree {
    /// The tree of `kind`'s URDF.
    pub fn of(kind: RobotKind) -> Result<Self, UrdfError> {
        let robot = urdf_rs::read_from_string(kind.urdf()).map_err(|e| UrdfError::Parse {
            kind,
            message: e.to_string(),
        })?;
        let names = kind.description().joint_names();
        let children: std::collections::HashSet<&str> =
            robot.joints.iter().map(|j| j.child.link.as_str()).collect();
        let root = robot
            .links
            .iter()
            .find(|l| !children.contains(l.name.as_str()))
            .map(|l| l.name.clone())
            .ok_or_else(|| UrdfError::NoChain {
                kind,
                root: "?".into(),
                tip: "?".into(),
            })?;
        let mut links = vec![root];
        let mut joints = Vec::new();
        let mut frontier = 0;
        while frontier < links.len() {
            let parent = links[frontier].clone();
            for j in robot.joints.iter().filter(|j| j.parent.link == parent) {
                // A moving joint the robot does not report (a gripper's fingers, a mimic
                // joint) is held at its zero position.
                let (motion, index) = if is_reported(&names, j) {
                    joint_motion(kind, &names, j)?
                } else {
                    (None, None)
                };
                links.push(j.child.link.clone());
                joints.push(TreeJoint {
                    name: j.name.clone(),
                    parent: frontier,
                    child: links.len() - 1,
                    origin: pose(&j.origin),
                    motion,
                    index,
                });
            }
            frontier += 1;
        }
        Ok(Self {
            kind,
            links,
            joints,
        })
    }

    /// The pose of every link (indexed like [`UrdfTree::links`]) for joint values `q`.
    #[must_use]
    pub fn link_poses(&self, q: &[f64]) -> Vec<Isometry3<f64>> {
        let mut poses = vec![Isometry3::identity(); self.links.len()];
        for j in &self.joints {
            let mut t = poses[j.parent] * j.origin;
            let v = j.index.and_then(|i| q.get(i)).copied().unwrap_or(0.0);
            match j.motion {
                Some(Motion::Revolute(axis)) => t *= UnitQuaternion::from_axis_angle(&axis, v),
                Some(Motion::Prismatic(axis)) => t *= Translation3::from(axis.into_inner() * v),
                None => {}
            }
            poses[j.child] = t;
        }
        poses
    }
}

/// A shape viewers draw for a link, in the link frame (cylinders and capsules along local z,
/// URDF's convention). Serialised for the web page as `{"type": "box", "size": [..]}` etc.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum VisualShape {
    /// Full edge lengths, m.
    Box {
        /// Size.
        size: [f64; 3],
    },
    /// A cylinder.
    Cylinder {
        /// Radius, m.
        radius: f64,
        /// Length, m.
        length: f64,
    },
    /// A capsule.
    Capsule {
        /// Radius, m.
        radius: f64,
        /// Length of the straight part, m.
        length: f64,
    },
    /// A sphere.
    Sphere {
        /// Radius, m.
        radius: f64,
    },
    /// A mesh of the robot's model folder; the web page serves it at `/meshes/<path>`.
    Mesh {
        /// `<model>/<path in the model folder>` ([`protocol::robots::mesh_path`], e.g.
        /// `wiring7/meshes/link5_motor.stl`).
        path: String,
        /// Scale per axis.
        scale: [f64; 3],
    },
}

/// One visual element of a link.
#[derive(Debug, Clone, PartialEq)]
pub struct Visual {
    /// Pose in the link frame.
    pub origin: Isometry3<f64>,
    /// Shape.
    pub shape: VisualShape,
    /// Colour `[r, g, b, a]`, 0..1, where the URDF gives one.
    pub rgba: Option<[f64; 4]>,
}

/// The visual elements of every link of `tree` (indexed like [`UrdfTree::links`]): the URDF's
/// `<visual>` elements, or its collision elements for a link that has none. The web page and
/// the recordings' Foxglove scenes draw the robots from these.
pub fn link_visuals(tree: &UrdfTree) -> Result<Vec<Vec<Visual>>, UrdfError> {
    let kind = tree.kind;
    let robot = urdf_rs::read_from_string(kind.urdf()).map_err(|e| UrdfError::Parse {
        kind,
        message: e.to_string(),
    })?;
    tree.links
        .iter()
        .map(|name| {
            let Some(link) = robot.links.iter().find(|l| &l.name == name) else {
                return Ok(Vec::new());
            };
            let elements: Vec<(&urdf_rs::Pose, &urdf_rs::Geometry, Option<[f64; 4]>)> =
                if link.visual.is_empty() {
                    link.collision
                        .iter()
                        .map(|c| (&c.origin, &c.geometry, None))
                        .collect()
                } else {
                    link.visual
                        .iter()
                        .map(|v| {
                            let rgba = v
                                .material
                                .as_ref()
                                .and_then(|m| m.color.as_ref())
                                .map(|c| c.rgba.0);
                            (&v.origin, &v.geometry, rgba)
                        })
                        .collect()
                };
            elements
                .into_iter()
                .map(|(origin, g, rgba)| {
                    Ok(Visual {
                        origin: pose(origin),
                        shape: visual_shape(kind, g)?,
                        rgba,
                    })
                })
                .collect()
        })
        .collect()
}

fn visual_shape(kind: RobotKind, g: &urdf_rs::Geometry) -> Result<VisualShape, UrdfError> {
    Ok(match g {
        urdf_rs::Geometry::Box { size } => VisualShape::Box { size: size.0 },
        urdf_rs::Geometry::Cylinder { radius, length } => VisualShape::Cylinder {
            radius: *radius,
            length: *length,
        },
        urdf_rs::Geometry::Capsule { radius, length } => VisualShape::Capsule {
            radius: *radius,
            length: *length,
        },
        urdf_rs::Geometry::Sphere { radius } => VisualShape::Sphere { radius: *radius },
        urdf_rs::Geometry::Mesh { filename, scale } => VisualShape::Mesh {
            path: protocol::robots::mesh_path(kind, filename).ok_or_else(|| UrdfError::Parse {
                kind,
                message: format!("mesh `{filename}` is not in the {kind} model folder"),
            })?,
            scale: scale.map_or([1.0; 3], |s| s.0),
        },
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chain::Chain;
    use rand::{Rng, SeedableRng};

    /// Seed 002's validation step for both arms: URDF FK equals D-H FK within 0.01 mm and
    /// 0.001 degrees over 10,000 random configurations.
    #[test]
    fn urdf_fk_equals_dh_fk_on_10000_random_configurations() {
        for kind in [RobotKind::Wiring7, RobotKind::Jetcobot, RobotKind::Ur5] {
            let urdf = UrdfChain::arm(kind).unwrap();
            let dh = Chain::of(kind).unwrap();
            let d = kind.description();
            let mut rng = rand::rngs::StdRng::seed_from_u64(42);
            let (mut max_mm, mut max_deg): (f64, f64) = (0.0, 0.0);
            for _ in 0..10_000 {
                let q: Vec<f64> = d
                    .joints
                    .iter()
                    .map(|j| rng.random_range(j.lower..j.upper))
                    .collect();
                let a = urdf.fk(&q);
                let b = dh.fk(&q).unwrap();
                max_mm = max_mm.max((a.translation.vector - b.translation.vector).norm() * 1000.0);
                max_deg = max_deg.max(a.rotation.angle_to(&b.rotation).to_degrees());
            }
            assert!(
                max_mm < 0.01 && max_deg < 0.001,
                "{kind}: {max_mm} mm, {max_deg} deg"
            );
        }
    }

    #[test]
    fn tree_poses_agree_with_the_chain() {
        for kind in [RobotKind::Wiring7, RobotKind::Jetcobot, RobotKind::Ur5] {
            let tree = UrdfTree::of(kind).unwrap();
            let chain = UrdfChain::arm(kind).unwrap();
            let q: Vec<f64> = (0..kind.description().joints.len())
                .map(|i| 0.1 * i as f64 + 0.2)
                .collect();
            let poses = tree.link_poses(&q);
            let flange = tree.links.iter().position(|l| l == "flange").unwrap();
            let a = poses[flange];
            let b = chain.fk(&q);
            assert!((a.translation.vector - b.translation.vector).norm() < 1e-12);
        }
        assert_eq!(UrdfTree::of(RobotKind::Jackal).unwrap().links.len(), 5);
    }

    #[test]
    fn urdf_limits_match_the_description() {
        for kind in RobotKind::ALL {
            let robot = urdf_rs::read_from_string(kind.urdf()).unwrap();
            for spec in &kind.description().joints {
                let j = robot.joints.iter().find(|j| j.name == spec.name).unwrap();
                if spec.lower.is_finite() {
                    assert!(
                        (j.limit.lower - spec.lower).abs() < 1e-9
                            && (j.limit.upper - spec.upper).abs() < 1e-9
                    );
                }
                assert!(
                    (j.limit.velocity - spec.max_velocity).abs() < 1e-6,
                    "{kind} {}",
                    spec.name
                );
            }
            // Every link but the frames has simplified collision geometry.
            let with_geometry = robot
                .links
                .iter()
                .filter(|l| !l.collision.is_empty())
                .count();
            assert!(
                with_geometry >= 4,
                "{kind}: {with_geometry} links with collision geometry"
            );
        }
    }
}
