//! Each link of a robot as spheres, and a collision check on them ([`SphereWorld`]), for
//! the planner's fast path (being built: nothing plans with it yet).
//!
//! The spheres are conservative: their union covers the link's collision shape (every point
//! of the shape is inside some sphere), so a configuration the spheres find free is free
//! for the exact shapes too; what the spheres add beyond the shape is the approximation
//! error, measured per link ([`LinkSpheres::overshoot_m`]) and bounded by construction:
//!
//! * a ball is itself;
//! * a capsule (URDF cylinders are modelled as capsules by [`crate::collision`]) of radius
//!   `r` along a segment is covered by balls centred on the segment, both ends included, at
//!   most `s` apart, of radius `sqrt(r² + (s/2)²)`: a point of the capsule's side is within
//!   `r` of the segment, perpendicular to it, and that foot is within `s/2` of a centre along
//!   it; a point of an end cap is within `r` of the end's centre;
//! * a box or a convex mesh is cut into a grid of cells no larger than `cell`; each cell
//!   that meets the shape gets the ball that circumscribes the cell (centre at the cell's
//!   centre, radius half its diagonal), which covers the cell and so the shape's part in it.
//!
//! The overshoot of the whole union is estimated by sampling points on each sphere and
//! taking the largest distance from the shape (an estimate from below of the true bound,
//! stated as measured).

use nalgebra::{Isometry3, Point3, Vector3};
use parry3d_f64::shape::{Shape, TypedShape};

use crate::collision::{CollisionWorld, LinkShape};

/// A sphere in a link's frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sphere {
    /// Centre in the link frame, m.
    pub centre: Point3<f64>,
    /// Radius, m.
    pub radius: f64,
}

/// How finely shapes are cut.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SphereParams {
    /// Largest spacing of a capsule's centres, m.
    pub spacing_m: f64,
    /// Largest edge of a box's or mesh's grid cell, m.
    pub cell_m: f64,
}

impl Default for SphereParams {
    /// 2 cm spacing, 3 cm cells: at most 1 cm of overshoot along a 2.5 cm capsule, 2.6 cm
    /// at a box's corner.
    fn default() -> Self {
        Self {
            spacing_m: 0.02,
            cell_m: 0.015,
        }
    }
}

/// The spheres of one link.
#[derive(Debug, Clone, PartialEq)]
pub struct LinkSpheres {
    /// Index of the link in the URDF tree.
    pub link: usize,
    /// The spheres, in the link frame.
    pub spheres: Vec<Sphere>,
    /// One sphere around all of them (the check's first test), in the link frame.
    pub bound: Sphere,
    /// The largest distance from the link's shapes of any point of the spheres found by
    /// sampling, m.
    pub overshoot_m: f64,
}

/// Spheres covering `s` (in the link frame), or `None` for a shape kind not handled.
fn cover(s: &LinkShape, p: SphereParams) -> Option<Vec<Sphere>> {
    let at = |v: Point3<f64>| s.local * v;
    match s.shape.as_typed_shape() {
        TypedShape::Ball(b) => Some(vec![Sphere {
            centre: at(Point3::origin()),
            radius: b.radius,
        }]),
        TypedShape::Capsule(c) => {
            let (a, b) = (c.segment.a, c.segment.b);
            let len = (b - a).norm();
            let n = (len / p.spacing_m).ceil().max(1.0) as usize;
            let step = len / n as f64;
            let radius = (c.radius * c.radius + step * step / 4.0).sqrt();
            Some(
                (0..=n)
                    .map(|i| Sphere {
                        centre: at(a + (b - a) * (i as f64 / n as f64)),
                        radius,
                    })
                    .collect(),
            )
        }
        TypedShape::Cuboid(_) | TypedShape::ConvexPolyhedron(_) => {
            Some(grid(s.shape.as_ref(), &s.local, p.cell_m))
        }
        _ => None,
    }
}

/// Circumscribed balls of the grid cells that meet `shape` (posed by `local`).
fn grid(shape: &dyn Shape, local: &Isometry3<f64>, cell: f64) -> Vec<Sphere> {
    let aabb = shape.compute_local_aabb();
    let extent = aabb.maxs - aabb.mins;
    let counts = extent.map(|e| (e / cell).ceil().max(1.0) as usize);
    let size = Vector3::new(
        extent.x / counts.x as f64,
        extent.y / counts.y as f64,
        extent.z / counts.z as f64,
    );
    let radius = size.norm() / 2.0;
    let mut out = Vec::new();
    for i in 0..counts.x {
        for j in 0..counts.y {
            for k in 0..counts.z {
                let lo =
                    aabb.mins + Vector3::new(i as f64, j as f64, k as f64).component_mul(&size);
                let cell_shape = parry3d_f64::shape::Cuboid::new(size / 2.0);
                let cell_pose = Isometry3::translation(
                    lo.x + size.x / 2.0,
                    lo.y + size.y / 2.0,
                    lo.z + size.z / 2.0,
                );
                let meets = parry3d_f64::query::intersection_test(
                    &cell_pose,
                    &cell_shape,
                    &Isometry3::identity(),
                    shape,
                )
                .unwrap_or(true);
                if meets {
                    out.push(Sphere {
                        centre: local * Point3::from(cell_pose.translation.vector),
                        radius,
                    });
                }
            }
        }
    }
    out
}

/// The largest distance from the link's shapes of sampled points on its spheres.
fn overshoot(shapes: &[&LinkShape], spheres: &[Sphere]) -> f64 {
    // 26 directions: the faces, edges and corners of a cube.
    let mut dirs = Vec::with_capacity(26);
    for x in -1i32..=1 {
        for y in -1i32..=1 {
            for z in -1i32..=1 {
                if (x, y, z) != (0, 0, 0) {
                    dirs.push(Vector3::new(f64::from(x), f64::from(y), f64::from(z)).normalize());
                }
            }
        }
    }
    let mut worst = 0.0f64;
    for s in spheres {
        for d in &dirs {
            let p = s.centre + d * s.radius;
            let dist = shapes
                .iter()
                .map(|l| l.shape.distance_to_point(&l.local, &p, true))
                .fold(f64::INFINITY, f64::min);
            worst = worst.max(dist);
        }
    }
    worst
}

/// The spheres of every link of `world` that has shapes.
///
/// # Errors
/// A link shape of a kind with no covering (a triangle mesh that is not convex, ...), named.
pub fn link_spheres(world: &CollisionWorld, p: SphereParams) -> Result<Vec<LinkSpheres>, String> {
    let mut out: Vec<LinkSpheres> = Vec::new();
    for link in 0..world.tree.links.len() {
        let shapes: Vec<&LinkShape> = world.shapes.iter().filter(|s| s.link == link).collect();
        if shapes.is_empty() {
            continue;
        }
        let mut spheres = Vec::new();
        for s in &shapes {
            spheres.extend(cover(s, p).ok_or_else(|| {
                format!(
                    "link `{}`: a shape with no sphere covering",
                    world.tree.links[link]
                )
            })?);
        }
        let overshoot_m = overshoot(&shapes, &spheres);
        let centre = Point3::from(
            spheres
                .iter()
                .map(|s| s.centre.coords)
                .sum::<Vector3<f64>>()
                / spheres.len() as f64,
        );
        let radius = spheres
            .iter()
            .map(|s| (s.centre - centre).norm() + s.radius)
            .fold(0.0, f64::max);
        out.push(LinkSpheres {
            link,
            spheres,
            bound: Sphere { centre, radius },
            overshoot_m,
        });
    }
    Ok(out)
}

/// A scene object as the sphere check sees it, in its own frame.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Obstacle {
    /// Half extents, m.
    Box(Vector3<f64>),
    /// Along the frame's y (parry's convention): half length, radius, m.
    Cylinder(f64, f64),
    /// Radius, m.
    Ball(f64),
}

impl Obstacle {
    /// Distance from `p` (in the obstacle's frame) to the obstacle, 0 inside.
    fn distance(self, p: &Point3<f64>) -> f64 {
        match self {
            Obstacle::Box(h) => {
                let d = p.coords.abs() - h;
                d.map(|v| v.max(0.0)).norm()
            }
            Obstacle::Cylinder(half, r) => {
                let radial = (p.x.hypot(p.z) - r).max(0.0);
                let axial = (p.y.abs() - half).max(0.0);
                radial.hypot(axial)
            }
            Obstacle::Ball(r) => (p.coords.norm() - r).max(0.0),
        }
    }
}

/// What a link's spheres reached.
#[derive(Debug, Clone, Copy)]
enum Hit {
    /// A scene object, by index.
    Object(usize),
    /// Another link, by index in the URDF tree.
    Link(usize),
}

/// A robot's links as spheres in its cell: a conservative collision check (a configuration
/// it finds free is free for [`CollisionWorld::check`] too, with the same margin; the
/// converse does not hold by the spheres' overshoot).
#[derive(Debug, Clone)]
pub struct SphereWorld {
    world: CollisionWorld,
    links: Vec<LinkSpheres>,
    /// Per scene object: its inverse pose and shape (`None`: a shape the sphere check does not
    /// know, tested exactly).
    obstacles: Vec<(Isometry3<f64>, Option<Obstacle>)>,
    /// Pairs of indices into `links` that may collide.
    pairs: Vec<(usize, usize)>,
}

impl SphereWorld {
    /// The sphere model of `world`.
    ///
    /// # Errors
    /// A link shape with no sphere covering.
    pub fn new(world: CollisionWorld, p: SphereParams) -> Result<Self, String> {
        let links = link_spheres(&world, p)?;
        let obstacles = world
            .scene
            .iter()
            .map(|o| {
                let shape = match o.shape.as_typed_shape() {
                    TypedShape::Cuboid(c) => Some(Obstacle::Box(c.half_extents)),
                    TypedShape::Cylinder(c) => Some(Obstacle::Cylinder(c.half_height, c.radius)),
                    TypedShape::Ball(b) => Some(Obstacle::Ball(b.radius)),
                    _ => None,
                };
                (o.pose.inverse(), shape)
            })
            .collect();
        let mut pairs = Vec::new();
        for (i, a) in links.iter().enumerate() {
            for (j, b) in links.iter().enumerate().skip(i + 1) {
                if !world.allowed[a.link][b.link] {
                    pairs.push((i, j));
                }
            }
        }
        Ok(Self {
            world,
            links,
            obstacles,
            pairs,
        })
    }

    /// The exact world it approximates.
    #[must_use]
    pub fn world(&self) -> &CollisionWorld {
        &self.world
    }

    /// The link spheres.
    #[must_use]
    pub fn links(&self) -> &[LinkSpheres] {
        &self.links
    }

    /// True when configuration `q` may collide (self or scene, within the world's margin).
    #[must_use]
    pub fn collides(&self, q: &[f64]) -> bool {
        self.first_hit(q).is_some()
    }

    /// What configuration `q` may collide with by the spheres: the link and the scene object
    /// or other link.
    #[must_use]
    pub fn first_hit(&self, q: &[f64]) -> Option<(String, String)> {
        self.scan(q, |_, _| true)
    }

    /// The exact answer with the spheres as the broad phase: a link whose spheres reach a
    /// scene object or a link is tested exactly against it (parry, as
    /// [`CollisionWorld::check`]), every other pair is free without an exact test. Returns
    /// what collides, as `check` would find it.
    #[must_use]
    pub fn check(&self, q: &[f64]) -> Option<(String, String)> {
        let poses = self.world.tree.link_poses(q);
        let w = &self.world;
        let shapes_of = |link: usize| w.shapes.iter().filter(move |s| s.link == link);
        self.scan(q, |link, other| {
            shapes_of(link).any(|a| {
                let pa = poses[link] * a.local;
                match other {
                    Hit::Object(k) => {
                        let o = &w.scene[k];
                        if w.margin_m > 0.0 {
                            parry3d_f64::query::distance(
                                &pa,
                                a.shape.as_ref(),
                                &o.pose,
                                o.shape.as_ref(),
                            )
                            .map_or(true, |d| d < w.margin_m)
                        } else {
                            parry3d_f64::query::intersection_test(
                                &pa,
                                a.shape.as_ref(),
                                &o.pose,
                                o.shape.as_ref(),
                            )
                            .unwrap_or(true)
                        }
                    }
                    Hit::Link(b) => shapes_of(b).any(|bs| {
                        parry3d_f64::query::intersection_test(
                            &pa,
                            a.shape.as_ref(),
                            &(poses[b] * bs.local),
                            bs.shape.as_ref(),
                        )
                        .unwrap_or(true)
                    }),
                }
            })
        })
    }

    /// The first sphere hit that `confirm(link, other)` confirms.
    fn scan(
        &self,
        q: &[f64],
        mut confirm: impl FnMut(usize, Hit) -> bool,
    ) -> Option<(String, String)> {
        let poses = self.world.tree.link_poses(q);
        let placed: Vec<Vec<Sphere>> = self
            .links
            .iter()
            .map(|l| {
                l.spheres
                    .iter()
                    .map(|s| Sphere {
                        centre: poses[l.link] * s.centre,
                        radius: s.radius,
                    })
                    .collect()
            })
            .collect();
        let margin = self.world.margin_m;
        let name = |link: usize| self.world.tree.links[link].clone();
        let bounds: Vec<Sphere> = self
            .links
            .iter()
            .map(|l| Sphere {
                centre: poses[l.link] * l.bound.centre,
                radius: l.bound.radius,
            })
            .collect();
        let reaches = |s: &Sphere, shape: &Option<Obstacle>, inv: &Isometry3<f64>| {
            shape.is_none_or(|o| o.distance(&(inv * s.centre)) <= s.radius + margin)
        };
        for ((l, spheres), bound) in self.links.iter().zip(&placed).zip(&bounds) {
            if !self.world.moves[l.link] {
                continue;
            }
            for (k, (inv, shape)) in self.obstacles.iter().enumerate() {
                if !reaches(bound, shape, inv) {
                    continue;
                }
                for s in spheres {
                    let local = inv * s.centre;
                    let d = match shape {
                        Some(o) => o.distance(&local),
                        None => 0.0,
                    };
                    if d <= s.radius + margin {
                        if confirm(l.link, Hit::Object(k)) {
                            return Some((name(l.link), self.world.scene[k].name.clone()));
                        }
                        break;
                    }
                }
            }
        }
        for &(i, j) in &self.pairs {
            let (bi, bj) = (&bounds[i], &bounds[j]);
            let r = bi.radius + bj.radius;
            if (bi.centre - bj.centre).norm_squared() > r * r {
                continue;
            }
            let touches = |a: &Sphere, b: &Sphere| {
                let r = a.radius + b.radius;
                (a.centre - b.centre).norm_squared() <= r * r
            };
            // Only the spheres that reach the other link's bound can touch its spheres.
            let near_j: Vec<&Sphere> = placed[j].iter().filter(|b| touches(b, bi)).collect();
            let hit = !near_j.is_empty()
                && placed[i]
                    .iter()
                    .filter(|a| touches(a, bj))
                    .any(|a| near_j.iter().any(|b| touches(a, b)));
            let (li, lj) = (self.links[i].link, self.links[j].link);
            if hit && confirm(li, Hit::Link(lj)) {
                return Some((name(li), name(lj)));
            }
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use protocol::RobotKind;
    use rand::{Rng, SeedableRng};

    /// Points sampled inside each link's shapes are all inside its spheres: the covering is
    /// conservative, for every arm kind.
    #[test]
    fn the_spheres_cover_every_link_of_every_arm() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(23);
        for kind in [RobotKind::Jetcobot, RobotKind::Wiring7, RobotKind::Ur5] {
            let world = CollisionWorld::in_default_cell(kind).unwrap();
            let links = link_spheres(&world, SphereParams::default()).unwrap();
            assert!(!links.is_empty(), "{kind}");
            let mut checked = 0;
            for l in &links {
                for s in world.shapes.iter().filter(|s| s.link == l.link) {
                    let aabb = s.shape.compute_local_aabb();
                    for _ in 0..150 {
                        let local = Point3::new(
                            rng.random_range(aabb.mins.x..=aabb.maxs.x),
                            rng.random_range(aabb.mins.y..=aabb.maxs.y),
                            rng.random_range(aabb.mins.z..=aabb.maxs.z),
                        );
                        if !s.shape.contains_local_point(&local) {
                            continue;
                        }
                        let p = s.local * local;
                        checked += 1;
                        assert!(
                            l.spheres
                                .iter()
                                .any(|sp| (p - sp.centre).norm() <= sp.radius + 1e-12),
                            "{kind} link {}: {p} is in the shape and in no sphere",
                            world.tree.links[l.link]
                        );
                    }
                }
                assert!(l.overshoot_m < 0.05, "{kind}: overshoot {}", l.overshoot_m);
            }
            assert!(checked > 400, "{kind}: {checked} points checked");
        }
    }

    /// On seeded random configurations of every arm, the sphere check never calls free what
    /// the exact check finds in collision.
    #[test]
    fn the_sphere_check_is_conservative_against_the_exact_one() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(2323);
        for kind in [RobotKind::Jetcobot, RobotKind::Wiring7, RobotKind::Ur5] {
            let world = CollisionWorld::in_default_cell(kind).unwrap();
            let spheres = SphereWorld::new(world.clone(), SphereParams::default()).unwrap();
            let joints = &kind.description().joints;
            let (mut free, mut exact_hits, mut agree) = (0, 0, 0);
            for _ in 0..400 {
                let q: Vec<f64> = joints
                    .iter()
                    .map(|j| rng.random_range(j.lower.max(-3.2)..j.upper.min(3.2)))
                    .collect();
                let exact = world.check(&q).is_some();
                let fast = spheres.collides(&q);
                assert!(
                    fast || !exact,
                    "{kind}: {q:?} collides exactly, the spheres say free"
                );
                assert_eq!(
                    spheres.check(&q).is_some(),
                    exact,
                    "{kind}: {q:?}: broad phase + exact"
                );
                free += usize::from(!fast);
                exact_hits += usize::from(exact);
                agree += usize::from(fast == exact);
            }
            assert!(
                free > 0 && exact_hits > 0,
                "{kind}: {free} free, {exact_hits} colliding"
            );
            println!(
                "{kind}: {agree}/400 agree, {free} free by spheres, {exact_hits} colliding exactly"
            );
        }
    }

    #[test]
    fn a_capsules_spheres_overshoot_by_the_bound_at_most() {
        let shape = LinkShape {
            link: 0,
            local: Isometry3::identity(),
            shape: parry3d_f64::shape::SharedShape::capsule_z(0.1, 0.025),
        };
        let p = SphereParams::default();
        let spheres = cover(&shape, p).unwrap();
        assert_eq!(spheres.len(), 11, "0.2 m at 2 cm: 10 steps, 11 centres");
        let bound = (0.025f64.powi(2) + 0.01f64.powi(2)).sqrt() - 0.025;
        let o = overshoot(&[&shape], &spheres);
        assert!(o <= bound + 1e-9, "{o} > {bound}");
    }
}
