//! A planning problem as the peer planners read it (`tests/python/planning_peers.py`: OMPL
//! with coal, roboplan): the robot's URDF (for its kinematics), its collision shapes exactly as
//! [`CollisionWorld`] models them (a mesh as its convex hull's points and faces), the cell's
//! objects, the allowed-collision pairs, start/goal pairs, Twinmesh's own paths sampled along
//! their splines, and probe configurations with the exact world's answers (to show both
//! checkers see the same geometry). No I/O: a JSON value.

use nalgebra::Isometry3;
use parry3d_f64::shape::TypedShape;
use protocol::RobotKind;
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use serde_json::{json, Value};

use crate::collision::CollisionWorld;
use crate::post::{segment_samples, TimedPoint};
use crate::rrt::RrtOptions;
use crate::scene::{Placed, ShapeDoc};

/// Twinmesh's paths are sampled this finely for the peers' checker, rad.
pub const SAMPLE_RESOLUTION: f64 = 0.005;

/// A pose as a row-major 4x4 matrix.
fn mat(m: &Isometry3<f64>) -> Value {
    let h = m.to_homogeneous();
    json!((0..4)
        .map(|i| (0..4).map(|j| h[(i, j)]).collect::<Vec<f64>>())
        .collect::<Vec<_>>())
}

/// A scene object as the peers build it (cylinders along their z axis).
#[must_use]
pub fn placed_json(p: &Placed) -> Value {
    match &p.shape {
        ShapeDoc::Box { size_m } => {
            json!({"name": p.name, "type": "box", "size": size_m, "pose": mat(&p.pose)})
        }
        ShapeDoc::Cylinder { radius_m, length_m } => json!({"name": p.name, "type": "cylinder",
            "radius": radius_m, "length": length_m, "pose": mat(&p.pose)}),
        ShapeDoc::Sphere { radius_m } => {
            json!({"name": p.name, "type": "sphere", "radius": radius_m, "pose": mat(&p.pose)})
        }
    }
}

/// The world's link shapes as the peers build them.
///
/// # Panics
/// On a shape kind `CollisionWorld` never builds.
#[must_use]
pub fn shapes_json(w: &CollisionWorld) -> Vec<Value> {
    w.shapes
        .iter()
        .map(|s| {
            let link = &w.tree.links[s.link];
            let pose = mat(&s.local);
            match s.shape.as_typed_shape() {
                TypedShape::Capsule(c) => json!({"link": link, "type": "capsule",
                    "radius": c.radius, "length": c.height(), "pose": pose}),
                TypedShape::Cuboid(c) => json!({"link": link, "type": "box",
                    "size": (c.half_extents * 2.0).as_slice(), "pose": pose}),
                TypedShape::Ball(b) => {
                    json!({"link": link, "type": "sphere", "radius": b.radius, "pose": pose})
                }
                TypedShape::ConvexPolyhedron(c) => {
                    // The hull's faces as triangles over its points: for a peer that takes a
                    // mesh file, not points (roboplan reads its shapes from a URDF).
                    let (points, triangles) = c.to_trimesh();
                    json!({"link": link, "type": "convex",
                        "points": points.iter().map(|p| [p.x, p.y, p.z]).collect::<Vec<_>>(),
                        "triangles": triangles,
                        "pose": pose})
                }
                _ => panic!("{link}: a shape the peers are not given"),
            }
        })
        .collect()
}

/// Samples of a timed trajectory along its splines, every [`SAMPLE_RESOLUTION`] at most and
/// at least two per segment, its first point first.
#[must_use]
pub fn spline_samples(timed: &[TimedPoint]) -> Vec<Vec<f64>> {
    let mut out: Vec<Vec<f64>> = timed
        .first()
        .map(|p| p.positions.clone())
        .into_iter()
        .collect();
    for w in timed.windows(2) {
        out.extend(segment_samples(&w[0], &w[1], SAMPLE_RESOLUTION, 2));
    }
    out
}

/// The problem file the peers read.
///
/// The peers take the robot's shapes from `shapes` ([`shapes_json`]: a mesh as its convex hull's
/// points and faces), never from the URDF's own collision elements, so a vendor URDF whose
/// meshes are named by a package that is not on disk (the Panda's
/// `package://example-robot-data/...`) is planned on exactly the shapes [`CollisionWorld`]
/// checks. `package_dir` holds the model folders (each built-in URDF's `package://<model>/`
/// meshes), given to roboplan's URDF loader as its package path; `samples[k]` are Twinmesh's
/// answered path for problem `k` sampled by [`spline_samples`] (empty: none).
#[must_use]
pub fn problem(
    kind: RobotKind,
    scene: &[Placed],
    w: &CollisionWorld,
    problems: &[(Vec<f64>, Vec<f64>)],
    samples: &[Vec<Vec<f64>>],
    package_dir: &std::path::Path,
) -> Value {
    let d = kind.description();
    let lim = d.limits();
    let probe_rng = &mut StdRng::seed_from_u64(9);
    let probe: Vec<(Vec<f64>, bool)> = (0..2000)
        .map(|_| {
            let q: Vec<f64> = lim
                .iter()
                .map(|&(lo, hi)| probe_rng.random_range(lo..hi))
                .collect();
            let hit = w.check(&q).is_some();
            (q, hit)
        })
        .collect();
    let moving: Vec<&String> = (0..w.tree.links.len())
        .filter(|&l| w.moves[l])
        .map(|l| &w.tree.links[l])
        .collect();
    let mut allowed = Vec::new();
    for a in 0..w.tree.links.len() {
        for b in a + 1..w.tree.links.len() {
            if w.allowed[a][b] {
                allowed.push([&w.tree.links[a], &w.tree.links[b]]);
            }
        }
    }
    json!({
        "urdf": kind.urdf(),
        "package_dir": package_dir,
        "joints": d.joint_names(),
        "limits": lim,
        "links": w.tree.links,
        "moving": moving,
        "allowed": allowed,
        "shapes": shapes_json(w),
        "scene": scene.iter().map(placed_json).collect::<Vec<_>>(),
        "problems": problems,
        "our_paths": samples,
        "probe": probe,
        "resolution": RrtOptions::default().edge_resolution,
        "max_step": RrtOptions::default().max_step,
        "time_budget_s": 5.0,
    })
}

/// A planned trajectory (from `start` at rest) sampled by [`spline_samples`].
#[must_use]
pub fn trajectory_samples(
    start: &[f64],
    t: &protocol::messages::command::JointTrajectory,
) -> Vec<Vec<f64>> {
    let rest = TimedPoint {
        time_s: 0.0,
        positions: start.to_vec(),
        velocities: vec![0.0; start.len()],
    };
    let timed: Vec<TimedPoint> = std::iter::once(rest)
        .chain(t.points.iter().map(|x| TimedPoint {
            time_s: x.time_from_start_s,
            positions: x.positions.clone(),
            velocities: x.velocities.clone(),
        }))
        .collect();
    spline_samples(&timed)
}
