//! The robot and its cell as the lanes read them, built once per [`super::SphereWorld`]:
//! the moving links' spheres in single precision with their groups, and the fixed obstacles
//! (scene objects and the shapes of links that never move) in a bounding volume hierarchy.

use nalgebra::{Isometry3, Point3, Vector3};
use parry3d_f64::query;
use parry3d_f64::shape::TypedShape;

use super::lanes::Shape8;
use super::{LinkSpheres, F32_PAD_M};
use crate::collision::CollisionWorld;

/// A moving link's spheres, single precision, in its frame.
#[derive(Debug, Clone)]
pub(super) struct Body {
    pub(super) link: usize,
    pub(super) outer: Vec<([f32; 3], f32)>,
    pub(super) inner: Vec<([f32; 3], f32)>,
    pub(super) bound: ([f32; 3], f32),
    /// Runs of up to [`GROUP`] consecutive outer spheres: a bound and the run's range.
    pub(super) groups: Vec<(([f32; 3], f32), usize, usize)>,
}

/// Outer spheres per group.
const GROUP: usize = 4;

/// Bounds of runs of `GROUP` consecutive spheres.
fn groups(outer: &[([f32; 3], f32)]) -> Vec<(([f32; 3], f32), usize, usize)> {
    (0..outer.len())
        .step_by(GROUP)
        .map(|start| {
            let end = (start + GROUP).min(outer.len());
            let run = &outer[start..end];
            let mut c = [0.0f32; 3];
            for (p, _) in run {
                for i in 0..3 {
                    c[i] += p[i] / run.len() as f32;
                }
            }
            let r = run
                .iter()
                .map(|(p, r)| {
                    let d: f32 = (0..3).map(|i| (p[i] - c[i]).powi(2)).sum();
                    d.sqrt() + r
                })
                .fold(0.0f32, f32::max)
                * (1.0 + 1e-6);
            ((c, r), start, end)
        })
        .collect()
}

/// A fixed obstacle: a scene object, or a shape of a link that never moves.
#[derive(Debug, Clone)]
pub(super) struct Obstacle {
    pub(super) shape: Shape8,
    /// Distance under which a body collides with it, m (the world's margin for scene objects,
    /// 0 for a fixed link's shapes).
    pub(super) margin: f32,
    /// True when `shape` is the object itself (an inner sphere reaching it proves a
    /// collision); false when it is a box around it (only its freedom is proved).
    pub(super) exact: bool,
    /// Which bodies it is tested against (bit per body index).
    pub(super) mask: u128,
}

/// A node of the obstacles' bounding volume hierarchy.
#[derive(Debug, Clone)]
pub(super) struct Node {
    pub(super) lo: [f32; 3],
    pub(super) hi: [f32; 3],
    /// Largest margin of the obstacles below.
    pub(super) margin: f32,
    /// Bodies tested by some obstacle below.
    pub(super) mask: u128,
    /// Leaf: obstacles `start..end`; inner node: children `start` and `end`.
    pub(super) start: usize,
    pub(super) end: usize,
    pub(super) leaf: bool,
}

fn v3(v: &Vector3<f64>) -> [f32; 3] {
    [v.x as f32, v.y as f32, v.z as f32]
}

fn p3(v: &Point3<f64>) -> [f32; 3] {
    v3(&v.coords)
}

/// A posed parry shape as a lane obstacle, and whether it is exact (else a box around it).
fn obstacle_shape(shape: &dyn parry3d_f64::shape::Shape, pose: &Isometry3<f64>) -> (Shape8, bool) {
    let boxed = |half: Vector3<f64>, centre: Isometry3<f64>| {
        let m = centre.rotation.to_rotation_matrix().into_inner();
        let mut inv = [[0.0f32; 3]; 3];
        for (i, row) in inv.iter_mut().enumerate() {
            for (j, v) in row.iter_mut().enumerate() {
                *v = m[(j, i)] as f32;
            }
        }
        Shape8::Box {
            c: v3(&centre.translation.vector),
            inv,
            h: v3(&half),
        }
    };
    match shape.as_typed_shape() {
        TypedShape::Cuboid(c) => (boxed(c.half_extents, *pose), true),
        TypedShape::Ball(b) => (
            Shape8::Ball {
                c: v3(&pose.translation.vector),
                r: b.radius as f32,
            },
            true,
        ),
        TypedShape::Cylinder(c) => (
            Shape8::Cylinder {
                c: v3(&pose.translation.vector),
                u: v3(&(pose.rotation * Vector3::y())),
                half: c.half_height as f32,
                r: c.radius as f32,
            },
            true,
        ),
        TypedShape::Capsule(c) => {
            let a = pose * c.segment.a;
            let e = pose * c.segment.b - a;
            (
                Shape8::Capsule {
                    a: p3(&a),
                    e: v3(&e),
                    e2: (e.norm_squared() as f32).max(f32::MIN_POSITIVE),
                    r: c.radius as f32,
                },
                true,
            )
        }
        _ => {
            let aabb = shape.compute_local_aabb();
            let centre =
                pose * Isometry3::translation(aabb.center().x, aabb.center().y, aabb.center().z);
            (boxed(aabb.half_extents(), centre), false)
        }
    }
}

/// Builds the hierarchy over `obs` (reordered in place) and returns its nodes, root first.
pub(super) fn build_bvh(obs: &mut [Obstacle]) -> Vec<Node> {
    fn node(obs: &mut [Obstacle], offset: usize, nodes: &mut Vec<Node>) -> usize {
        let mut lo = [f32::INFINITY; 3];
        let mut hi = [f32::NEG_INFINITY; 3];
        let (mut margin, mut mask) = (0.0f32, 0u128);
        for o in obs.iter() {
            let (l, h) = o.shape.aabb();
            for i in 0..3 {
                lo[i] = lo[i].min(l[i]);
                hi[i] = hi[i].max(h[i]);
            }
            margin = margin.max(o.margin);
            mask |= o.mask;
        }
        let at = nodes.len();
        nodes.push(Node {
            lo,
            hi,
            margin,
            mask,
            start: offset,
            end: offset + obs.len(),
            leaf: true,
        });
        if obs.len() > 2 {
            let axis = (0..3)
                .max_by(|&a, &b| (hi[a] - lo[a]).total_cmp(&(hi[b] - lo[b])))
                .unwrap_or(0);
            let centre = |o: &Obstacle| {
                let (l, h) = o.shape.aabb();
                l[axis] + h[axis]
            };
            obs.sort_by(|a, b| centre(a).total_cmp(&centre(b)));
            let half = obs.len() / 2;
            let (left, right) = obs.split_at_mut(half);
            let l = node(left, offset, nodes);
            let r = node(right, offset + half, nodes);
            let n = &mut nodes[at];
            n.leaf = false;
            n.start = l;
            n.end = r;
        }
        at
    }
    let mut nodes = Vec::new();
    if !obs.is_empty() {
        node(obs, 0, &mut nodes);
    }
    nodes
}

/// The moving links with spheres, single precision, radii padded for the lanes.
pub(super) fn bodies_of(world: &CollisionWorld, links: &[LinkSpheres]) -> Vec<Body> {
    let pad = F32_PAD_M;
    let f = |s: &super::Sphere, grow: f64| (p3(&s.centre), (s.radius + grow) as f32);
    links
        .iter()
        .filter(|l| world.moves[l.link])
        .map(|l| {
            let outer: Vec<([f32; 3], f32)> = l.spheres.iter().map(|s| f(s, pad)).collect();
            Body {
                link: l.link,
                groups: groups(&outer),
                outer,
                inner: l
                    .inner
                    .iter()
                    .filter(|s| s.radius > pad)
                    .map(|s| f(s, -pad))
                    .collect(),
                bound: f(&l.bound, pad),
            }
        })
        .collect()
}

/// The scene objects and the fixed links' shapes as obstacles of the bodies; and whether the
/// fixed links collide with each other.
pub(super) fn obstacles_of(
    world: &CollisionWorld,
    bodies: &[Body],
    dof: usize,
) -> (Vec<Obstacle>, bool) {
    let all: u128 = if bodies.len() == 128 {
        u128::MAX
    } else {
        (1u128 << bodies.len()) - 1
    };
    let mut obstacles: Vec<Obstacle> = world
        .scene
        .iter()
        .map(|o| {
            let (shape, exact) = obstacle_shape(o.shape.as_ref(), &o.pose);
            Obstacle {
                shape,
                margin: world.margin_m as f32,
                exact,
                mask: all,
            }
        })
        .collect();
    // The links that never move: their shapes are obstacles of the moving links they may
    // not touch.
    let rest = world.tree.link_poses(&vec![0.0; dof]);
    let mut fixed_collide = false;
    for (i, s) in world.shapes.iter().enumerate() {
        if world.moves[s.link] {
            continue;
        }
        let pose = rest[s.link] * s.local;
        let mask = bodies
            .iter()
            .enumerate()
            .filter(|(_, b)| !world.allowed[s.link][b.link])
            .fold(0u128, |m, (k, _)| m | (1u128 << k));
        for t in world.shapes.iter().skip(i + 1) {
            if !world.moves[t.link]
                && !world.allowed[s.link][t.link]
                && query::intersection_test(
                    &pose,
                    s.shape.as_ref(),
                    &(rest[t.link] * t.local),
                    t.shape.as_ref(),
                )
                .unwrap_or(true)
            {
                fixed_collide = true;
            }
        }
        if mask != 0 {
            let (shape, exact) = obstacle_shape(s.shape.as_ref(), &pose);
            obstacles.push(Obstacle {
                shape,
                margin: 0.0,
                exact,
                mask,
            });
        }
    }
    (obstacles, fixed_collide)
}
