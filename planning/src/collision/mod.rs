//! A robot's collision world: its links as parry shapes (from the URDF's collision geometry)
//! posed by forward kinematics along the URDF tree, an allowed-collision matrix, and the
//! scene's fixed objects.
//!
//! URDF cylinders of the robot become capsules (conservative, cheap distances); boxes stay
//! boxes. Scene cylinders stay exact cylinders. Adjacent links (joined by one joint) may touch.

use kinematics::urdf::{UrdfError, UrdfTree};
use nalgebra::{Isometry3, UnitQuaternion, Vector3};
use parry3d_f64::bounding_volume::{Aabb, BoundingVolume};
use parry3d_f64::query;
use parry3d_f64::shape::SharedShape;
use protocol::RobotKind;

use crate::scene::{Placed, ShapeDoc};

/// Why a collision world cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CollisionError {
    /// The URDF could not be used.
    #[error(transparent)]
    Urdf(#[from] UrdfError),
    /// The cell's scene document is invalid.
    #[error(transparent)]
    Scene(#[from] crate::scene::SceneError),
    /// A collision mesh the URDF references is missing or unusable.
    #[error("{kind}: collision mesh `{file}` of link `{link}`: {message}")]
    Mesh {
        /// The robot kind.
        kind: RobotKind,
        /// The link.
        link: String,
        /// The mesh file as the URDF names it.
        file: String,
        /// What is wrong.
        message: String,
    },
}

/// A URDF mesh as a convex part: the convex hull of its vertices, scaled. Every mesh of our
/// robots is one convex part (see `robots/gen_urdf.py`), so the hull is the mesh.
fn mesh_shape(
    kind: RobotKind,
    link: &str,
    filename: &str,
    scale: Option<[f64; 3]>,
) -> Result<SharedShape, CollisionError> {
    let err = |message: String| CollisionError::Mesh {
        kind,
        link: link.to_owned(),
        file: filename.to_owned(),
        message,
    };
    let bytes = kind
        .mesh(filename)
        .ok_or_else(|| err(format!("not a mesh of the {kind} model folder")))?;
    let mesh = stl_io::read_stl(&mut std::io::Cursor::new(bytes))
        .map_err(|e| err(format!("not a readable STL: {e}")))?;
    let s = scale.unwrap_or([1.0; 3]);
    let points: Vec<nalgebra::Point3<f64>> = mesh
        .vertices
        .iter()
        .map(|v| {
            nalgebra::Point3::new(
                f64::from(v[0]) * s[0],
                f64::from(v[1]) * s[1],
                f64::from(v[2]) * s[2],
            )
        })
        .collect();
    if points.len() < 4 {
        return Err(err(format!("{} vertices, a solid needs 4", points.len())));
    }
    SharedShape::convex_hull(&points).ok_or_else(|| err("its vertices span no volume".to_owned()))
}

/// A shape attached to a link.
#[derive(Debug, Clone)]
pub struct LinkShape {
    /// Index of the link in the URDF tree.
    pub link: usize,
    /// Pose of the shape in the link frame.
    pub local: Isometry3<f64>,
    /// The shape.
    pub shape: SharedShape,
}

/// What a configuration collides with.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Collision {
    /// The robot link.
    pub link: String,
    /// The other link or scene object.
    pub other: String,
    /// True for a scene object, false for another link of the robot.
    pub with_scene: bool,
}

/// The nearest scene object.
#[derive(Debug, Clone, PartialEq)]
pub struct Clearance {
    /// Distance, m (0 when touching or penetrating).
    pub distance_m: f64,
    /// The robot link.
    pub link: String,
    /// The scene object.
    pub object: String,
}

fn z_cylinder_pose(pose: Isometry3<f64>) -> Isometry3<f64> {
    // parry's cylinder runs along y; scene and URDF cylinders along z.
    pose * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::FRAC_PI_2)
}

fn scene_shape(s: &ShapeDoc) -> (SharedShape, bool) {
    match s {
        ShapeDoc::Box { size_m } => (
            SharedShape::cuboid(size_m[0] / 2.0, size_m[1] / 2.0, size_m[2] / 2.0),
            false,
        ),
        ShapeDoc::Cylinder { radius_m, length_m } => {
            (SharedShape::cylinder(length_m / 2.0, *radius_m), true)
        }
        ShapeDoc::Sphere { radius_m } => (SharedShape::ball(*radius_m), false),
    }
}

/// Samples this many seeded configurations to find the always-touching link pairs.
pub const ACM_SAMPLES: usize = 200;

fn always_touching(
    tree: &UrdfTree,
    shapes: &[LinkShape],
    allowed: &[Vec<bool>],
    kind: RobotKind,
) -> Vec<(usize, usize)> {
    use rand::{Rng, SeedableRng};
    let mut rng = rand::rngs::StdRng::seed_from_u64(0x7e1e);
    let joints = &kind.description().joints;
    let n = tree.links.len();
    let mut count = vec![vec![0usize; n]; n];
    for _ in 0..ACM_SAMPLES {
        let q: Vec<f64> = joints
            .iter()
            .map(|j| {
                if j.lower.is_finite() {
                    rng.random_range(j.lower..j.upper)
                } else {
                    rng.random_range(-std::f64::consts::PI..std::f64::consts::PI)
                }
            })
            .collect();
        let links = tree.link_poses(&q);
        for (i, a) in shapes.iter().enumerate() {
            for b in shapes.iter().skip(i + 1) {
                if allowed[a.link][b.link] {
                    continue;
                }
                let pa = links[a.link] * a.local;
                let pb = links[b.link] * b.local;
                if query::intersection_test(&pa, a.shape.as_ref(), &pb, b.shape.as_ref())
                    .unwrap_or(false)
                {
                    count[a.link][b.link] += 1;
                }
            }
        }
    }
    let mut out = Vec::new();
    for (a, row) in count.iter().enumerate() {
        for (b, c) in row.iter().enumerate() {
            if *c == ACM_SAMPLES {
                out.push((a, b));
            }
        }
    }
    out
}

/// A fixed object of the cell.
#[derive(Debug, Clone)]
pub struct SceneObject {
    /// Its name in the scene document.
    pub name: String,
    /// The shape.
    pub shape: SharedShape,
    /// Its pose in the world.
    pub pose: Isometry3<f64>,
    /// Its world bounding box (the broad phase: a link's box that misses it skips the exact test).
    pub aabb: Aabb,
}

/// A robot and its cell.
#[derive(Debug, Clone)]
pub struct CollisionWorld {
    /// The URDF tree that poses the links.
    pub tree: UrdfTree,
    /// Every link shape.
    pub shapes: Vec<LinkShape>,
    /// `allowed[a][b]`: links a and b may touch.
    pub allowed: Vec<Vec<bool>>,
    /// Scene objects.
    pub scene: Vec<SceneObject>,
    /// Per link: true when a joint moves it relative to the world. Links that never move (the
    /// base standing on its table, the rail's bed) are not checked against the scene.
    pub moves: Vec<bool>,
    /// A moving link closer than this to a scene object counts as a collision in [`check`]
    /// (the planner's safety margin), m; 0 is contact.
    ///
    /// [`check`]: CollisionWorld::check
    pub margin_m: f64,
}

impl CollisionWorld {
    /// The world of `kind` in its default cell (`deploy/scenes/`).
    pub fn in_default_cell(kind: RobotKind) -> Result<Self, CollisionError> {
        Self::new(kind, &crate::scene::default_placed(kind)?)
    }

    /// The world of `kind` in a scene.
    pub fn new(kind: RobotKind, scene: &[Placed]) -> Result<Self, CollisionError> {
        let tree = UrdfTree::of(kind)?;
        let robot = urdf_rs::read_from_string(kind.urdf()).map_err(|e| UrdfError::Parse {
            kind,
            message: e.to_string(),
        })?;
        let mut shapes = Vec::new();
        for link in &robot.links {
            let Some(index) = tree.links.iter().position(|l| *l == link.name) else {
                continue;
            };
            for c in &link.collision {
                let local = kinematics::urdf::pose(&c.origin);
                let shape = match &c.geometry {
                    urdf_rs::Geometry::Box { size } => {
                        SharedShape::cuboid(size[0] / 2.0, size[1] / 2.0, size[2] / 2.0)
                    }
                    urdf_rs::Geometry::Cylinder { radius, length }
                    | urdf_rs::Geometry::Capsule { radius, length } => {
                        SharedShape::capsule_z(length / 2.0, *radius)
                    }
                    urdf_rs::Geometry::Sphere { radius } => SharedShape::ball(*radius),
                    urdf_rs::Geometry::Mesh { filename, scale } => {
                        mesh_shape(kind, &link.name, filename, scale.map(|v| v.0))?
                    }
                };
                shapes.push(LinkShape {
                    link: index,
                    local,
                    shape,
                });
            }
        }
        let n = tree.links.len();
        let mut allowed = vec![vec![false; n]; n];
        for (i, row) in allowed.iter_mut().enumerate() {
            row[i] = true;
        }
        for j in &tree.joints {
            allowed[j.parent][j.child] = true;
            allowed[j.child][j.parent] = true;
        }
        // Links joined through shape-less frames (fixed joints to flange/tool0) are adjacent too.
        let has_shape: Vec<bool> = (0..n).map(|l| shapes.iter().any(|s| s.link == l)).collect();
        for j in &tree.joints {
            if !has_shape[j.child] {
                for k in tree.joints.iter().filter(|k| k.parent == j.child) {
                    allowed[j.parent][k.child] = true;
                    allowed[k.child][j.parent] = true;
                }
            }
            if !has_shape[j.parent] {
                for k in tree.joints.iter().filter(|k| k.child == j.parent) {
                    allowed[k.parent][j.child] = true;
                    allowed[j.child][k.parent] = true;
                }
            }
        }
        // As MoveIt's setup assistant does: pairs that touch in every sampled configuration
        // are structural (a base column standing on its carriage), not collisions.
        let always = always_touching(&tree, &shapes, &allowed, kind);
        for (a, b) in always {
            allowed[a][b] = true;
            allowed[b][a] = true;
        }
        let scene = scene
            .iter()
            .map(|p| {
                let (shape, is_cylinder) = scene_shape(&p.shape);
                let pose = if is_cylinder {
                    z_cylinder_pose(p.pose)
                } else {
                    p.pose
                };
                let aabb = shape.compute_aabb(&pose);
                SceneObject {
                    name: p.name.clone(),
                    shape,
                    pose,
                    aabb,
                }
            })
            .collect();
        let mut moves = vec![false; tree.links.len()];
        for j in &tree.joints {
            moves[j.child] = moves[j.parent] || j.motion.is_some();
        }
        Ok(Self {
            tree,
            shapes,
            allowed,
            scene,
            moves,
            margin_m: 0.0,
        })
    }

    /// The same world with a safety margin around the scene objects (see [`Self::margin_m`]).
    #[must_use]
    pub fn with_margin(mut self, margin_m: f64) -> Self {
        self.margin_m = margin_m.max(0.0);
        self
    }

    /// World poses of every link shape for joint values `q`.
    #[must_use]
    pub fn posed(&self, q: &[f64]) -> Vec<Isometry3<f64>> {
        let links = self.tree.link_poses(q);
        self.shapes
            .iter()
            .map(|s| links[s.link] * s.local)
            .collect()
    }

    /// The first collision of configuration `q` (self or scene), if any.
    ///
    /// Broad phase first: the exact (GJK) test runs only for pairs whose world bounding boxes
    /// overlap.
    #[must_use]
    pub fn check(&self, q: &[f64]) -> Option<Collision> {
        let posed = self.posed(q);
        let boxes: Vec<Aabb> = self
            .shapes
            .iter()
            .zip(&posed)
            .map(|(s, p)| s.shape.compute_aabb(p))
            .collect();
        for (i, a) in self.shapes.iter().enumerate() {
            if self.moves[a.link] {
                let reach = boxes[i].loosened(self.margin_m);
                for o in &self.scene {
                    if reach.intersects(&o.aabb) && self.touches_scene(&posed[i], a, o) {
                        return Some(Collision {
                            link: self.tree.links[a.link].clone(),
                            other: o.name.clone(),
                            with_scene: true,
                        });
                    }
                }
            }
            for (j, b) in self.shapes.iter().enumerate().skip(i + 1) {
                if self.allowed[a.link][b.link] || !boxes[i].intersects(&boxes[j]) {
                    continue;
                }
                if query::intersection_test(
                    &posed[i],
                    a.shape.as_ref(),
                    &posed[j],
                    b.shape.as_ref(),
                )
                .unwrap_or(true)
                {
                    return Some(Collision {
                        link: self.tree.links[a.link].clone(),
                        other: self.tree.links[b.link].clone(),
                        with_scene: false,
                    });
                }
            }
        }
        None
    }

    fn touches_scene(&self, pose: &Isometry3<f64>, a: &LinkShape, o: &SceneObject) -> bool {
        if self.margin_m > 0.0 {
            query::distance(pose, a.shape.as_ref(), &o.pose, o.shape.as_ref())
                .map_or(true, |d| d < self.margin_m)
        } else {
            query::intersection_test(pose, a.shape.as_ref(), &o.pose, o.shape.as_ref())
                .unwrap_or(true)
        }
    }

    /// The nearest scene object to any moving link if it is closer than `range` m (exact
    /// distances only for objects whose bounding box is within `range` of the link's).
    #[must_use]
    pub fn clearance_within(&self, q: &[f64], range: f64) -> Option<Clearance> {
        let posed = self.posed(q);
        let mut best: Option<Clearance> = None;
        for (i, a) in self.shapes.iter().enumerate() {
            if !self.moves[a.link] {
                continue;
            }
            let reach = a.shape.compute_aabb(&posed[i]).loosened(range);
            for o in self.scene.iter().filter(|o| reach.intersects(&o.aabb)) {
                let d = query::distance(&posed[i], a.shape.as_ref(), &o.pose, o.shape.as_ref())
                    .unwrap_or(0.0);
                if d < range && best.as_ref().is_none_or(|b| d < b.distance_m) {
                    best = Some(Clearance {
                        distance_m: d,
                        link: self.tree.links[a.link].clone(),
                        object: o.name.clone(),
                    });
                }
            }
        }
        best
    }

    /// The nearest scene object to any link (the safety rule's distance), `None` without scene.
    #[must_use]
    pub fn clearance(&self, q: &[f64]) -> Option<Clearance> {
        let posed = self.posed(q);
        let mut best: Option<Clearance> = None;
        for (i, a) in self.shapes.iter().enumerate() {
            if !self.moves[a.link] {
                continue;
            }
            for o in &self.scene {
                let d = query::distance(&posed[i], a.shape.as_ref(), &o.pose, o.shape.as_ref())
                    .unwrap_or(0.0);
                if best.as_ref().is_none_or(|b| d < b.distance_m) {
                    best = Some(Clearance {
                        distance_m: d,
                        link: self.tree.links[a.link].clone(),
                        object: o.name.clone(),
                    });
                }
            }
        }
        best
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::SceneDoc;
    use rand::{Rng, SeedableRng};

    #[test]
    fn home_is_free_and_folding_the_arm_collides() {
        for kind in [RobotKind::Wiring7, RobotKind::Jetcobot, RobotKind::Ur5] {
            let w = CollisionWorld::new(kind, &[]).unwrap();
            assert!(w.shapes.len() >= 5, "{kind}: {} shapes", w.shapes.len());
            let home = kind.description().home();
            assert_eq!(w.check(&home), None, "{kind} home");
        }
        // Some random configurations of each arm collide with themselves, none with a scene
        // that is empty.
        for kind in [RobotKind::Wiring7, RobotKind::Jetcobot, RobotKind::Ur5] {
            let w = CollisionWorld::new(kind, &[]).unwrap();
            let mut rng = rand::rngs::StdRng::seed_from_u64(5);
            let mut hits = 0;
            for _ in 0..2000 {
                let q: Vec<f64> = kind
                    .description()
                    .joints
                    .iter()
                    .map(|j| rng.random_range(j.lower..j.upper))
                    .collect();
                if let Some(c) = w.check(&q) {
                    assert!(!c.with_scene);
                    hits += 1;
                }
            }
            assert!(
                hits > 20 && hits < 1900,
                "{kind}: {hits} of 2000 in self-collision"
            );
        }
    }

    #[test]
    fn homes_are_free_in_their_cells() {
        for kind in [RobotKind::Wiring7, RobotKind::Jetcobot, RobotKind::Ur5] {
            let w = CollisionWorld::in_default_cell(kind).unwrap();
            let home = kind.description().home();
            assert_eq!(w.check(&home), None, "{kind}");
            let c = w.clearance(&home).unwrap();
            assert!(c.distance_m > 0.01, "{kind}: {c:?}");
        }
    }

    #[test]
    fn the_wiring_wrist_and_gripper_are_detailed_convex_meshes() {
        use crate::scene::{Placed, ShapeDoc};
        let w = CollisionWorld::new(RobotKind::Wiring7, &[]).unwrap();
        for link in ["link4", "link5", "link6", "flange"] {
            let i = w.tree.links.iter().position(|l| l == link).unwrap();
            let parts: Vec<_> = w.shapes.iter().filter(|s| s.link == i).collect();
            assert!(parts.len() >= 2, "{link}: {} parts", parts.len());
            for p in parts {
                assert!(p.shape.as_convex_polyhedron().is_some(), "{link}");
            }
        }
        // The rest stays simple: capsules and boxes.
        let i = w.tree.links.iter().position(|l| l == "link2").unwrap();
        assert!(w
            .shapes
            .iter()
            .any(|s| s.link == i && s.shape.as_capsule().is_some()));

        // A 2 mm wire held between the fingers, 5 cm out along the approach (flange -y) and
        // across the fingers (flange z): free. Moved 8 mm sideways it is inside a finger. One
        // box around the gripper could not tell the two apart.
        let home = RobotKind::Wiring7.description().home();
        let flange =
            w.tree.link_poses(&home)[w.tree.links.iter().position(|l| l == "flange").unwrap()];
        let wire = |x: f64| Placed {
            name: "wire".into(),
            shape: ShapeDoc::Cylinder {
                radius_m: 0.001,
                length_m: 0.015,
            },
            pose: flange * Isometry3::translation(x, -0.055, 0.0),
        };
        let held = CollisionWorld::new(RobotKind::Wiring7, &[wire(0.0)]).unwrap();
        assert_eq!(held.check(&home), None);
        let c = held.clearance(&home).unwrap();
        assert!(c.distance_m > 0.0005 && c.distance_m < 0.004, "{c:?}");
        let hit = CollisionWorld::new(RobotKind::Wiring7, &[wire(0.008)]).unwrap();
        let c = hit.check(&home).expect("the finger touches the wire");
        assert_eq!((c.link.as_str(), c.other.as_str()), ("flange", "wire"));
    }

    #[test]
    fn scene_objects_collide_and_have_distances() {
        let scene = SceneDoc::parse(
            r#"{"name":"t","objects":[{"name":"block","shape":{"box":{"size_m":[0.1,0.1,0.1]}},"position_m":[0.0,-0.6,0.2]}]}"#,
        )
        .unwrap()
        .placed()
        .unwrap();
        let w = CollisionWorld::new(RobotKind::Jetcobot, &scene).unwrap();
        let home = RobotKind::Jetcobot.description().home();
        assert_eq!(w.check(&home), None);
        let c = w.clearance(&home).unwrap();
        assert_eq!(c.object, "block");
        assert!(c.distance_m > 0.2 && c.distance_m < 0.6, "{c:?}");
        // A block through the base column collides.
        let scene = SceneDoc::parse(
            r#"{"name":"t","objects":[{"name":"post","shape":{"cylinder":{"radius_m":0.02,"length_m":0.4}},"position_m":[0.0,0.0,0.2]}]}"#,
        )
        .unwrap()
        .placed()
        .unwrap();
        let w = CollisionWorld::new(RobotKind::Jetcobot, &scene).unwrap();
        let c = w.check(&home).expect("collides with the post");
        assert!(c.with_scene && c.other == "post");
        assert!(w.clearance(&home).unwrap().distance_m < 1e-9);
    }
}
