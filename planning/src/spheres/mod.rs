//! Each link of a robot as spheres, and the planner's fast collision check on them
//! ([`SphereWorld`]).
//!
//! Every link with collision shapes gets two sets of spheres:
//!
//! * **outer** spheres, conservative: their union covers the link's shapes (every point of a
//!   shape is inside some sphere), so a configuration whose outer spheres touch nothing is
//!   free for the exact shapes too. What they add beyond the shapes is the approximation
//!   error, measured per link ([`LinkSpheres::overshoot_m`]) and bounded by construction:
//!   - a ball is itself;
//!   - a capsule (URDF cylinders are modelled as capsules by [`crate::collision`]) of radius
//!     `r` along a segment is covered by balls centred on the segment, both ends included, at
//!     most `s` apart, of radius `sqrt(r² + (s/2)²)`: a point of the capsule's side is within
//!     `r` of the segment, perpendicular to it, and that foot is within `s/2` of a centre
//!     along it; a point of an end cap is within `r` of the end's centre;
//!   - a box or a convex mesh is cut into a grid of cells no larger than `cell`; each cell
//!     that meets the shape gets the ball that circumscribes the cell (centre at the cell's
//!     centre, radius half its diagonal), which covers the cell and so the shape's part in it.
//! * **inner** spheres, contained in the shapes: a configuration whose inner spheres touch an
//!   obstacle or another link's inner spheres is in collision for the exact shapes too
//!   (a capsule's balls of its own radius on its segment, a box's largest balls along its
//!   long axes, a ball itself, a convex mesh's inscribed ball at its vertices' centroid).
//!
//! The check ([`SphereWorld`]) answers from the spheres when they decide (outer free, or
//! inner hit) and asks the exact parry world only for the configurations between the two,
//! so its answers are the exact world's. Radii are padded (outer) and shrunk (inner) by
//! [`F32_PAD_M`] for the single-precision lanes.
//!
//! The overshoot of the outer union is estimated by sampling points on each sphere and
//! taking the largest distance from the shape (an estimate from below of the true bound,
//! stated as measured).

mod lanes;
mod model;
mod world;

pub use world::{EdgeStats, SphereWorld};

use nalgebra::{Isometry3, Point3, Vector3};
use parry3d_f64::shape::{Shape, TypedShape};

use crate::collision::{CollisionWorld, LinkShape};

/// How much the outer spheres are grown and the inner ones shrunk to absorb the rounding of
/// the single-precision lanes (positions of a few metres through a chain of 7-9 joints round
/// by ~1e-6 m), m.
pub const F32_PAD_M: f64 = 1e-4;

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
    /// 2 cm spacing, 3 cm cells: at most 1 mm of overshoot along a 4.5 cm capsule, 2.6 cm at
    /// a box's corner (where the exact check decides what the spheres cannot).
    fn default() -> Self {
        Self {
            spacing_m: 0.02,
            cell_m: 0.03,
        }
    }
}

/// The spheres of one link.
#[derive(Debug, Clone, PartialEq)]
pub struct LinkSpheres {
    /// Index of the link in the URDF tree.
    pub link: usize,
    /// The outer spheres (covering the shapes), in the link frame.
    pub spheres: Vec<Sphere>,
    /// The inner spheres (inside the shapes), in the link frame.
    pub inner: Vec<Sphere>,
    /// One sphere around all the outer ones (the check's first test), in the link frame.
    pub bound: Sphere,
    /// The largest distance from the link's shapes of any point of the outer spheres found by
    /// sampling, m.
    pub overshoot_m: f64,
}

/// Outer and inner spheres of `s` (in the link frame), or `None` for a shape kind not handled.
fn cover(s: &LinkShape, p: SphereParams) -> Option<(Vec<Sphere>, Vec<Sphere>)> {
    let at = |v: Point3<f64>| s.local * v;
    match s.shape.as_typed_shape() {
        TypedShape::Ball(b) => {
            let one = Sphere {
                centre: at(Point3::origin()),
                radius: b.radius,
            };
            Some((vec![one], vec![one]))
        }
        TypedShape::Capsule(c) => {
            let (a, b) = (c.segment.a, c.segment.b);
            let len = (b - a).norm();
            let n = (len / p.spacing_m).ceil().max(1.0) as usize;
            let step = len / n as f64;
            let radius = (c.radius * c.radius + step * step / 4.0).sqrt();
            let centres: Vec<Point3<f64>> = (0..=n)
                .map(|i| at(a + (b - a) * (i as f64 / n as f64)))
                .collect();
            let spheres = |radius: f64| {
                centres
                    .iter()
                    .map(|&centre| Sphere { centre, radius })
                    .collect()
            };
            Some((spheres(radius), spheres(c.radius)))
        }
        TypedShape::Cuboid(c) => Some((
            box_cells(c.half_extents, &s.local, p.cell_m),
            box_inner(c.half_extents, &s.local),
        )),
        TypedShape::ConvexPolyhedron(poly) => {
            let cells = clipped_cells(poly, p.cell_m);
            let inner = convex_inner(s.shape.as_ref(), &cells, 6);
            let at_all = |v: Vec<Sphere>| {
                v.into_iter()
                    .map(|sp| Sphere {
                        centre: at(sp.centre),
                        radius: sp.radius,
                    })
                    .collect()
            };
            Some((at_all(cells), at_all(inner)))
        }
        _ => None,
    }
}

/// The largest balls inside a box of half extents `h` (posed by `local`): radius the smallest
/// half extent, centres along the other axes at most one diameter apart.
fn box_inner(h: Vector3<f64>, local: &Isometry3<f64>) -> Vec<Sphere> {
    let r = h.min();
    if r <= 0.0 {
        return Vec::new();
    }
    let axis = |half: f64| -> Vec<f64> {
        let room = half - r;
        let n = (2.0 * room / (2.0 * r)).ceil() as usize;
        if n == 0 {
            vec![0.0]
        } else {
            (0..=n)
                .map(|i| -room + 2.0 * room * i as f64 / n as f64)
                .collect()
        }
    };
    let mut out = Vec::new();
    for x in axis(h.x) {
        for y in axis(h.y) {
            for z in axis(h.z) {
                out.push(Sphere {
                    centre: local * Point3::new(x, y, z),
                    radius: r,
                });
            }
        }
    }
    out
}

/// A box (half extents `h`, posed by `local`) cut into equal cells no smaller than its
/// thickness nor than `cell` (a flat plate becomes one layer of cells), each covered by its
/// circumscribed ball: the cells partition the box, so the balls cover it.
fn box_cells(h: Vector3<f64>, local: &Isometry3<f64>, cell: f64) -> Vec<Sphere> {
    let c = cell.max(2.0 * h.min());
    let counts = h.map(|v| (2.0 * v / c).ceil().max(1.0) as usize);
    let size = Vector3::new(
        2.0 * h.x / counts.x as f64,
        2.0 * h.y / counts.y as f64,
        2.0 * h.z / counts.z as f64,
    );
    let radius = size.norm() / 2.0;
    let mut out = Vec::new();
    for i in 0..counts.x {
        for j in 0..counts.y {
            for k in 0..counts.z {
                let centre = Point3::from(
                    -h + Vector3::new(i as f64 + 0.5, j as f64 + 0.5, k as f64 + 0.5)
                        .component_mul(&size),
                );
                out.push(Sphere {
                    centre: local * centre,
                    radius,
                });
            }
        }
    }
    out
}

/// A convex polyhedron (in its own frame) cut by a grid of cells no larger than `cell`; each
/// cell that meets it gets the smallest ball about the centre of the part's bounding box that
/// holds every vertex of the part (the cell clipped by the polyhedron). The part is convex,
/// so the ball holds all of it; the balls of all cells cover the polyhedron.
///
/// The part's vertices are the polyhedron's vertices inside the cell, the cell's corners
/// inside the polyhedron, the polyhedron's edges crossing the cell's faces and the cell's
/// edges crossing the polyhedron's faces.
fn clipped_cells(poly: &parry3d_f64::shape::ConvexPolyhedron, cell: f64) -> Vec<Sphere> {
    use parry3d_f64::query::{PointQuery, Ray, RayCast};
    const EPS: f64 = 1e-9;
    let aabb = poly.compute_local_aabb();
    let extent = aabb.maxs - aabb.mins;
    let counts = extent.map(|e| (e / cell).ceil().max(1.0) as usize);
    let size = Vector3::new(
        extent.x / counts.x as f64,
        extent.y / counts.y as f64,
        extent.z / counts.z as f64,
    );
    let points = poly.points();
    let edges: Vec<(Point3<f64>, Point3<f64>)> = poly
        .edges()
        .iter()
        .map(|e| (points[e.vertices.x as usize], points[e.vertices.y as usize]))
        .collect();
    let mut out = Vec::new();
    for i in 0..counts.x {
        for j in 0..counts.y {
            for k in 0..counts.z {
                let lo =
                    aabb.mins + Vector3::new(i as f64, j as f64, k as f64).component_mul(&size);
                let hi = lo + size;
                let inside =
                    |p: &Point3<f64>| (0..3).all(|a| p[a] >= lo[a] - EPS && p[a] <= hi[a] + EPS);
                let mut part: Vec<Point3<f64>> =
                    points.iter().filter(|p| inside(p)).copied().collect();
                let corner = |m: usize| {
                    Point3::new(
                        if m & 1 == 0 { lo.x } else { hi.x },
                        if m & 2 == 0 { lo.y } else { hi.y },
                        if m & 4 == 0 { lo.z } else { hi.z },
                    )
                };
                for m in 0..8 {
                    let c = corner(m);
                    if poly.contains_local_point(&c) {
                        part.push(c);
                    }
                }
                for (a, b) in &edges {
                    for axis in 0..3 {
                        for plane in [lo[axis], hi[axis]] {
                            let d = b[axis] - a[axis];
                            if d.abs() < EPS {
                                continue;
                            }
                            let t = (plane - a[axis]) / d;
                            if (0.0..=1.0).contains(&t) {
                                let p = a + (b - a) * t;
                                if inside(&p) {
                                    part.push(p);
                                }
                            }
                        }
                    }
                }
                for m in 0..8 {
                    for bit in [1, 2, 4] {
                        if m & bit != 0 {
                            continue;
                        }
                        let (u, v) = (corner(m), corner(m | bit));
                        let len = (v - u).norm();
                        for (from, to) in [(u, v), (v, u)] {
                            let ray = Ray::new(from, (to - from) / len);
                            if let Some(t) = poly.cast_local_ray(&ray, len, false) {
                                part.push(ray.point_at(t));
                            }
                        }
                    }
                }
                if part.is_empty() {
                    continue;
                }
                let (mut plo, mut phi) = (part[0], part[0]);
                for p in &part {
                    plo = plo.inf(p);
                    phi = phi.sup(p);
                }
                let centre = nalgebra::center(&plo, &phi);
                let radius = part.iter().map(|p| (p - centre).norm()).fold(0.0, f64::max) + EPS;
                out.push(Sphere { centre, radius });
            }
        }
    }
    out
}

/// Up to `most` balls inside a convex shape (in its own frame): at the cell centres inside it,
/// each of radius its distance to the surface, the largest first, none centred in one taken.
fn convex_inner(shape: &dyn Shape, cells: &[Sphere], most: usize) -> Vec<Sphere> {
    let mut candidates: Vec<Sphere> = cells
        .iter()
        .filter(|c| shape.contains_local_point(&c.centre))
        .map(|c| Sphere {
            centre: c.centre,
            radius: (shape.project_local_point(&c.centre, false).point - c.centre).norm(),
        })
        .filter(|c| c.radius > 0.0)
        .collect();
    candidates.sort_by(|a, b| b.radius.total_cmp(&a.radius));
    let mut out: Vec<Sphere> = Vec::new();
    for c in candidates {
        if out.len() == most {
            break;
        }
        if out.iter().all(|o| (o.centre - c.centre).norm() > o.radius) {
            out.push(c);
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
        let (mut spheres, mut inner) = (Vec::new(), Vec::new());
        for s in &shapes {
            let (o, i) = cover(s, p).ok_or_else(|| {
                format!(
                    "link `{}`: a shape with no sphere covering",
                    world.tree.links[link]
                )
            })?;
            spheres.extend(o);
            inner.extend(i);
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
            inner,
            bound: Sphere { centre, radius },
            overshoot_m,
        });
    }
    Ok(out)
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

    /// Points sampled in each link's inner spheres are all inside its shapes.
    #[test]
    fn the_inner_spheres_are_inside_the_shapes() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(24);
        for kind in [RobotKind::Jetcobot, RobotKind::Wiring7, RobotKind::Ur5] {
            let world = CollisionWorld::in_default_cell(kind).unwrap();
            let links = link_spheres(&world, SphereParams::default()).unwrap();
            for l in &links {
                assert!(
                    !l.inner.is_empty(),
                    "{kind} link {}: no inner sphere",
                    l.link
                );
                let shapes: Vec<&LinkShape> =
                    world.shapes.iter().filter(|s| s.link == l.link).collect();
                for sp in &l.inner {
                    for _ in 0..40 {
                        let d = Vector3::new(
                            rng.random_range(-1.0..1.0),
                            rng.random_range(-1.0..1.0),
                            rng.random_range(-1.0..1.0),
                        );
                        if d.norm() > 1.0 || d.norm() < 1e-6 {
                            continue;
                        }
                        let p = sp.centre + d * sp.radius * 0.999_999;
                        assert!(
                            shapes
                                .iter()
                                .any(|s| s.shape.distance_to_point(&s.local, &p, true) < 1e-9),
                            "{kind} link {}: {p} is in an inner sphere and outside the shapes",
                            world.tree.links[l.link]
                        );
                    }
                }
            }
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
        let (spheres, inner) = cover(&shape, p).unwrap();
        assert_eq!(inner.len(), spheres.len());
        assert_eq!(spheres.len(), 11, "0.2 m at 2 cm: 10 steps, 11 centres");
        let bound = (0.025f64.powi(2) + 0.01f64.powi(2)).sqrt() - 0.025;
        let o = overshoot(&[&shape], &spheres);
        assert!(o <= bound + 1e-9, "{o} > {bound}");
    }
}
