//! A robot's collision world: its links as parry shapes (from the URDF's collision geometry)
//! posed by forward kinematics along the URDF tree, an allowed-collision matrix, and the
//! scene's fixed objects.
//!
//! Any model's URDF collision geometry is read: boxes and spheres stay what they are, URDF
//! cylinders become capsules (conservative, cheap distances), meshes (STL binary or ASCII,
//! OBJ, COLLADA: [`mesh`]) become the convex hulls of their vertices, scaled as the URDF says.
//! A non-convex vendor mesh is so covered by its hull, which fills its concavities; the
//! sphere model measures by how much ([`crate::spheres::SphereBounds::shape_excess_m`]).
//! Scene cylinders stay exact cylinders.
//!
//! The self-collision check skips the pairs of the allowed-collision matrix ([`acm`]:
//! adjacent links, links joined through shape-less frames, pairs colliding in the default
//! configuration or in every sampled one), listed with their reasons by [`allowed_pairs`].

pub mod acm;
pub mod mesh;

pub use acm::{allowed_pairs, default_configuration, AllowedPair, Reason, ACM_SAMPLES};
pub use mesh::MeshSurface;

use std::sync::Arc;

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

/// A URDF mesh as the convex hull of its vertices (scaled), and its triangles.
fn mesh_shape(
    kind: RobotKind,
    link: &str,
    filename: &str,
    scale: Option<[f64; 3]>,
) -> Result<(SharedShape, MeshSurface), CollisionError> {
    let err = |message: String| CollisionError::Mesh {
        kind,
        link: link.to_owned(),
        file: filename.to_owned(),
        message,
    };
    let bytes = kind
        .mesh(filename)
        .ok_or_else(|| err(format!("not a mesh of the {kind} model folder")))?;
    let surface = MeshSurface::read(filename, bytes, scale.unwrap_or([1.0; 3])).map_err(err)?;
    if surface.vertices.len() < 4 {
        return Err(err(format!(
            "{} vertices, a solid needs 4",
            surface.vertices.len()
        )));
    }
    let hull = SharedShape::convex_hull(&surface.vertices)
        .ok_or_else(|| err("its vertices span no volume".to_owned()))?;
    Ok((hull, surface))
}

/// What URDF geometry a [`LinkShape`] models, and so how it differs from it.
#[derive(Debug, Clone)]
pub enum ShapeSource {
    /// A URDF box, sphere or capsule: the shape is the geometry.
    Exact,
    /// A URDF cylinder, modelled by the capsule around it: the capsule's end caps reach
    /// `radius_m` beyond the cylinder's flat ends.
    Cylinder {
        /// Radius, m.
        radius_m: f64,
        /// Length, m.
        length_m: f64,
    },
    /// A URDF mesh, modelled by the convex hull of its vertices: the hull fills the mesh's
    /// concavities (what it adds is measured by the sphere model,
    /// `spheres::SphereBounds::shape_excess_m`).
    Mesh(Arc<MeshSurface>),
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
    /// The URDF geometry it models.
    pub source: ShapeSource,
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
    /// `allowed[a][b]`: links a and b may touch (the self-collision check skips them).
    pub allowed: Vec<Vec<bool>>,
    /// The allowed pairs of links with shapes, with their reasons ([`acm`]).
    pub allowed_pairs: Vec<AllowedPair>,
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
                let (shape, source) = match &c.geometry {
                    urdf_rs::Geometry::Box { size } => (
                        SharedShape::cuboid(size[0] / 2.0, size[1] / 2.0, size[2] / 2.0),
                        ShapeSource::Exact,
                    ),
                    urdf_rs::Geometry::Cylinder { radius, length } => (
                        SharedShape::capsule_z(length / 2.0, *radius),
                        ShapeSource::Cylinder {
                            radius_m: *radius,
                            length_m: *length,
                        },
                    ),
                    urdf_rs::Geometry::Capsule { radius, length } => (
                        SharedShape::capsule_z(length / 2.0, *radius),
                        ShapeSource::Exact,
                    ),
                    urdf_rs::Geometry::Sphere { radius } => {
                        (SharedShape::ball(*radius), ShapeSource::Exact)
                    }
                    urdf_rs::Geometry::Mesh { filename, scale } => {
                        let (hull, surface) =
                            mesh_shape(kind, &link.name, filename, scale.map(|v| v.0))?;
                        (hull, ShapeSource::Mesh(Arc::new(surface)))
                    }
                };
                shapes.push(LinkShape {
                    link: index,
                    local,
                    shape,
                    source,
                });
            }
        }
        let (allowed, allowed_pairs) = acm::build(&tree, &shapes, kind);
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
            allowed_pairs,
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

    /// Whether shapes `i` and `j` (posed at `posed`) of two links that may not touch
    /// intersect (an undecidable GJK answer counts as a collision).
    fn shapes_collide(&self, posed: &[Isometry3<f64>], i: usize, j: usize) -> bool {
        let (a, b) = (&self.shapes[i], &self.shapes[j]);
        !self.allowed[a.link][b.link]
            && query::intersection_test(&posed[i], a.shape.as_ref(), &posed[j], b.shape.as_ref())
                .unwrap_or(true)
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
                if !boxes[i].intersects(&boxes[j]) {
                    continue;
                }
                if self.shapes_collide(&posed, i, j) {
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

    /// Every pair of links of the robot that collide at `q` (not allowed, shapes
    /// intersecting), once each, in the URDF tree's link order: what [`Self::check`] stops at
    /// the first of.
    #[must_use]
    pub fn self_collisions(&self, q: &[f64]) -> Vec<Collision> {
        let posed = self.posed(q);
        let mut pairs: Vec<(usize, usize)> = Vec::new();
        for (i, a) in self.shapes.iter().enumerate() {
            for (j, b) in self.shapes.iter().enumerate().skip(i + 1) {
                let key = (a.link.min(b.link), a.link.max(b.link));
                if pairs.contains(&key) {
                    continue;
                }
                if self.shapes_collide(&posed, i, j) {
                    pairs.push(key);
                }
            }
        }
        pairs.sort_unstable();
        pairs
            .into_iter()
            .map(|(a, b)| Collision {
                link: self.tree.links[a].clone(),
                other: self.tree.links[b].clone(),
                with_scene: false,
            })
            .collect()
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

/// Models the tests build: the vendor folders of `robots/`, and a small arm whose meshes are
/// in every format.
#[cfg(test)]
pub(crate) mod testing {
    use protocol::robot_model::ModelFiles;
    use protocol::RobotKind;

    /// A vendor model folder of `robots/` (`panda`, `ur10`), registered.
    pub(crate) fn vendor(name: &str) -> RobotKind {
        let folder = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../robots")
            .join(name);
        RobotKind::register(robot_models::load_folder(&folder).unwrap()).unwrap()
    }

    /// A four-joint arm whose links are an OBJ, a COLLADA (in millimetres) and an ASCII STL
    /// cube scaled by the URDF, a cylinder with a hand-made collision sphere, and a ball on a
    /// tool frame; `l3` carries a plate that touches `l1` at the zero configuration.
    pub(crate) fn formats_arm() -> RobotKind {
        let cube = super::mesh::tests::cube_files();
        let text = |name: &str| {
            cube.iter()
                .find(|(n, _)| *n == name)
                .map(|(_, t)| t.clone().into_bytes())
                .unwrap()
        };
        let mesh = |f: &str, s: &str| {
            format!(
                r#"<geometry><mesh filename="package://fmt/meshes/{f}" scale="{s}"/></geometry>"#
            )
        };
        let joint = |n: &str, p: &str, c: &str, z: f64, axis: &str| {
            format!(
                r#"<joint name="{n}" type="revolute"><parent link="{p}"/><child link="{c}"/><origin xyz="0 0 {z}"/><axis xyz="{axis}"/><limit lower="-2.9" upper="2.9" velocity="1" effort="1"/></joint>"#
            )
        };
        let urdf = format!(
            r#"<robot name="fmt">
<link name="base"><collision><geometry><box size="0.2 0.2 0.1"/></geometry></collision></link>
<link name="l1"><collision><origin xyz="0 0 0.15"/>{m1}</collision></link>
<link name="l2"><collision><origin xyz="0 0 0.1"/>{m2}</collision></link>
<link name="l3"><collision><origin xyz="0 0 0.1"/>{m3}</collision>
  <collision><origin xyz="0 0 -0.35"/><geometry><box size="0.3 0.3 0.02"/></geometry></collision></link>
<link name="l4"><collision><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.02" length="0.1"/></geometry></collision></link>
<link name="flange"/>
<link name="tool"><collision><geometry><sphere radius="0.01"/></geometry></collision></link>
{j1}
{j2}
{j3}
{j4}
<joint name="flange_mount" type="fixed"><parent link="l4"/><child link="flange"/><origin xyz="0 0 0.1"/></joint>
<joint name="tool_mount" type="fixed"><parent link="flange"/><child link="tool"/><origin xyz="0 0 0.02"/></joint>
</robot>
"#,
            m1 = mesh("l1.obj", "0.1 0.1 0.2"),
            m2 = mesh("l2.dae", "0.08 0.08 0.2"),
            m3 = mesh("l3.stl", "0.06 0.06 0.2"),
            j1 = joint("j1", "base", "l1", 0.05, "0 0 1"),
            j2 = joint("j2", "l1", "l2", 0.3, "0 1 0"),
            j3 = joint("j3", "l2", "l3", 0.25, "0 1 0"),
            j4 = joint("j4", "l3", "l4", 0.2, "0 0 1"),
        );
        let toml = "flange = \"flange\"\ntool = \"tool\"\n\n[[collision_sphere]]\nlink = \"l4\"\ncenter_m = [0.0, 0.0, 0.05]\nradius_m = 0.03\n";
        let mut files = ModelFiles::new();
        for (path, bytes) in [
            ("urdf/fmt.urdf", urdf.into_bytes()),
            ("model.toml", toml.as_bytes().to_vec()),
            ("meshes/l1.obj", text("cube.obj")),
            ("meshes/l2.dae", text("cube.dae")),
            ("meshes/l3.stl", text("cube.stl")),
        ] {
            files.insert(path, bytes).unwrap();
        }
        RobotKind::register(protocol::robot_model::load("fmt", files).unwrap()).unwrap()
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

    /// Meshes in OBJ, COLLADA (its unit applied) and ASCII STL become hulls of the URDF's
    /// scaled size; a cylinder a capsule; the allowed pairs carry their reasons.
    #[test]
    fn every_mesh_format_is_read_scaled_and_the_allowed_pairs_are_listed() {
        let kind = testing::formats_arm();
        let w = CollisionWorld::new(kind, &[]).unwrap();
        let link = |n: &str| w.tree.links.iter().position(|l| l == n).unwrap();
        for (name, size) in [
            ("l1", [0.1, 0.1, 0.2]),
            ("l2", [0.08, 0.08, 0.2]),
            ("l3", [0.06, 0.06, 0.2]),
        ] {
            let s = w
                .shapes
                .iter()
                .find(|s| s.link == link(name) && matches!(s.source, ShapeSource::Mesh(_)))
                .unwrap();
            assert!(s.shape.as_convex_polyhedron().is_some(), "{name}");
            let e = s.shape.compute_local_aabb().extents();
            for (got, want) in e.iter().zip(size) {
                assert!((got - want).abs() < 1e-6, "{name}: {e:?}");
            }
        }
        let l4 = w.shapes.iter().find(|s| s.link == link("l4")).unwrap();
        assert!(l4.shape.as_capsule().is_some());
        assert!(
            matches!(l4.source, ShapeSource::Cylinder { radius_m, .. } if (radius_m - 0.02).abs() < 1e-12)
        );

        let pairs = allowed_pairs(kind).unwrap();
        let reason = |a: &str, b: &str| {
            pairs
                .iter()
                .find(|p| (p.a == a && p.b == b) || (p.a == b && p.b == a))
                .map(|p| p.reason)
        };
        assert_eq!(reason("base", "l1"), Some(Reason::Adjacent));
        assert_eq!(reason("l3", "l4"), Some(Reason::Adjacent));
        assert_eq!(reason("l4", "tool"), Some(Reason::ThroughFrames));
        assert_eq!(reason("l1", "l3"), Some(Reason::Default), "{pairs:#?}");
        assert_eq!(reason("base", "l4"), None);
        assert_eq!(pairs, w.allowed_pairs);
        for p in &pairs {
            assert!(w.allowed[link(&p.a)][link(&p.b)] && w.allowed[link(&p.b)][link(&p.a)]);
        }
        // The plate is not checked against l1; other pairs are, and collide at times.
        let zero = default_configuration(kind);
        assert_eq!(zero, vec![0.0; 4]);
        assert_eq!(w.check(&zero), None);
        let mut rng = rand::rngs::StdRng::seed_from_u64(3);
        let hits = (0..500)
            .filter(|_| {
                let q: Vec<f64> = (0..4).map(|_| rng.random_range(-2.9..2.9)).collect();
                w.check(&q).is_some()
            })
            .count();
        assert!(hits > 10 && hits < 490, "{hits} of 500 collide");
    }

    /// `MoveIt`'s own allowed pairs of the Panda (its SRDF, `robots/panda/srdf`): each pair it
    /// disables as adjacent or colliding by default is allowed here too; and every model's
    /// pairs are listed.
    #[test]
    fn the_pandas_srdf_adjacent_and_default_pairs_are_found() {
        let panda = testing::vendor("panda");
        let srdf = std::fs::read_to_string(
            std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("../robots/panda/srdf/panda.srdf"),
        )
        .unwrap();
        let w = CollisionWorld::new(panda, &[]).unwrap();
        let link = |n: &str| w.tree.links.iter().position(|l| l == n).unwrap();
        let mut srdf_pairs = 0;
        for line in srdf.lines().filter(|l| l.contains("<disable_collisions")) {
            let attr = |k: &str| {
                let at = line.find(&format!("{k}=\"")).unwrap() + k.len() + 2;
                line[at..].split('"').next().unwrap().to_owned()
            };
            let (a, b, why) = (attr("link1"), attr("link2"), attr("reason"));
            if why == "Adjacent" || why == "Default" {
                srdf_pairs += 1;
                assert!(w.allowed[link(&a)][link(&b)], "{a} {b} ({why})");
            }
        }
        assert!(srdf_pairs >= 10, "{srdf_pairs}");
        let ur10 = testing::vendor("ur10");
        for kind in [
            RobotKind::Wiring7,
            RobotKind::Jetcobot,
            RobotKind::Ur5,
            RobotKind::Jackal,
            panda,
            ur10,
        ] {
            let pairs = allowed_pairs(kind).unwrap();
            assert!(!pairs.is_empty(), "{kind}");
            for p in &pairs {
                println!("{kind}: {} {} {}", p.a, p.b, p.reason);
            }
        }
    }
}
