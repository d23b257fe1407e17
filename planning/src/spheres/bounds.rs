//! How closely a link's spheres fit its URDF geometry, measured ([`SphereBounds`]).
//!
//! Three shapes are nested for every link: the **URDF geometry** (boxes, balls, cylinders,
//! the vendor's meshes) ⊆ the **exact world's shapes** (the same, with cylinders as capsules
//! and meshes as their convex hulls, [`crate::collision::ShapeSource`]) ⊆ the **outer
//! spheres**; and the **inner spheres** ⊆ the URDF geometry. Each gap is bounded:
//!
//! * outer spheres beyond the exact shapes: [`SphereBounds::outer_excess_m`], a guaranteed
//!   bound (see [`super::LinkSpheres::outer_excess_m`]);
//! * exact shapes beyond the URDF geometry: [`SphereBounds::shape_excess_m`] (a hull's
//!   surface sampled every [`BOUND_SPACING_M`], the farthest sample from the mesh plus that
//!   spacing; a capsule's radius beyond its cylinder);
//!
//! so no point of an outer sphere is farther from the URDF geometry than their sum. The
//! covering and the inner spheres are checked on samples of the geometry's surface:
//! [`SphereBounds::uncovered_m`] (0 when every sample is in some outer sphere),
//! [`SphereBounds::inner_outside_m`] (0 when every sample of the inner spheres is inside the
//! geometry) and [`SphereBounds::inner_shortfall_m`] (how far the inner spheres fall short of
//! the surface: where the exact check decides).

use nalgebra::{Point3, UnitQuaternion, Vector3};
use parry3d_f64::query::PointQuery;
use parry3d_f64::shape::{Cylinder, TypedShape};

use super::{LinkSpheres, Sphere};
use crate::collision::mesh::triangle_samples;
use crate::collision::{CollisionWorld, LinkShape, ShapeSource};

/// Spacing of the surface samples the bounds are measured on, m.
pub const BOUND_SPACING_M: f64 = 0.004;

/// How closely one link's spheres fit its URDF geometry (module doc), m.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct SphereBounds {
    /// The link.
    pub link: String,
    /// True when its outer spheres are the model's hand-made `collision_sphere`s.
    pub hand_made: bool,
    /// Outer spheres.
    pub outer_spheres: usize,
    /// Inner spheres.
    pub inner_spheres: usize,
    /// No point of an outer sphere is farther than this from the exact world's shapes
    /// (guaranteed: [`super::LinkSpheres::outer_excess_m`]), m.
    pub outer_excess_m: f64,
    /// The same gap found from below: the farthest of 26 points on each outer sphere from
    /// the shapes, m.
    pub outer_excess_sampled_m: f64,
    /// How far the exact world's shapes reach beyond the URDF geometry: convex hulls beyond
    /// their meshes (measured on the hulls' surfaces, plus [`BOUND_SPACING_M`]), capsules
    /// beyond their cylinders (the radius), m; 0 when the shapes are the geometry.
    pub shape_excess_m: f64,
    /// The largest distance of a sample of the URDF geometry's surface outside every outer
    /// sphere, m: 0 when they cover it (generated spheres always do; hand-made ones may not).
    pub uncovered_m: f64,
    /// The largest distance outside the URDF geometry of a sample of the inner spheres (each
    /// one's centre and 52 points at half and full radius), m: 0 when they are inside.
    pub inner_outside_m: f64,
    /// The largest distance of a surface sample from the inner spheres (how far they fall
    /// short of the geometry), m; `None` without inner spheres.
    pub inner_shortfall_m: Option<f64>,
    /// Surface samples measured.
    pub surface_samples: usize,
    /// Meshes of the link whose triangles do not close a solid (inside is then judged by the
    /// winding number, robust to small holes).
    pub open_meshes: usize,
}

/// A URDF cylinder's pose from its capsule's frame: parry's cylinder runs along y.
fn y_to_z() -> UnitQuaternion<f64> {
    UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::FRAC_PI_2)
}

/// Points on the surface of the URDF geometry `s` models, in the link frame, no further than
/// `spacing` from any point of it (curved surfaces: up to their tessellation, whose points
/// are put back on the surface).
#[must_use]
pub fn surface_samples(s: &LinkShape, spacing: f64) -> Vec<Point3<f64>> {
    let on_triangles = |(v, t): (Vec<Point3<f64>>, Vec<[u32; 3]>)| -> Vec<Point3<f64>> {
        t.iter()
            .flat_map(|t| triangle_samples(&t.map(|i| v[i as usize]), spacing))
            .collect()
    };
    let local: Vec<Point3<f64>> = match (&s.source, s.shape.as_typed_shape()) {
        (ShapeSource::Mesh(m), _) => m.samples(spacing),
        (ShapeSource::Cylinder { radius_m, length_m }, _) => {
            let c = Cylinder::new(length_m / 2.0, *radius_m);
            on_triangles(c.to_trimesh(64))
                .into_iter()
                .map(|p| y_to_z() * c.project_local_point(&p, false).point)
                .collect()
        }
        (_, TypedShape::Ball(b)) => on_triangles(b.to_trimesh(64, 32))
            .into_iter()
            .map(|p| b.project_local_point(&p, false).point)
            .collect(),
        (_, TypedShape::Capsule(c)) => on_triangles(c.to_trimesh(64, 32))
            .into_iter()
            .map(|p| c.project_local_point(&p, false).point)
            .collect(),
        (_, TypedShape::Cuboid(c)) => on_triangles(c.to_trimesh()),
        (_, TypedShape::ConvexPolyhedron(c)) => on_triangles(c.to_trimesh()),
        _ => Vec::new(),
    };
    local.into_iter().map(|p| s.local * p).collect()
}

/// The distance from `p` (link frame) to the URDF geometry `s` models as a solid, m (0
/// inside).
#[must_use]
pub fn geometry_distance(s: &LinkShape, p: &Point3<f64>) -> f64 {
    let q = s.local.inverse_transform_point(p);
    match &s.source {
        ShapeSource::Mesh(m) => {
            if m.contains(&q) {
                0.0
            } else {
                m.distance_to_surface(&q)
            }
        }
        ShapeSource::Cylinder { radius_m, length_m } => Cylinder::new(length_m / 2.0, *radius_m)
            .distance_to_local_point(&(y_to_z().inverse() * q), true),
        ShapeSource::Exact => s.shape.distance_to_local_point(&q, true),
    }
}

/// How far `s`'s exact shape reaches beyond its URDF geometry, m (see
/// [`SphereBounds::shape_excess_m`]).
#[must_use]
pub fn shape_excess(s: &LinkShape, spacing: f64) -> f64 {
    match (&s.source, s.shape.as_typed_shape()) {
        (ShapeSource::Mesh(m), TypedShape::ConvexPolyhedron(hull)) => {
            let (v, t) = hull.to_trimesh();
            t.iter()
                .flat_map(|t| triangle_samples(&t.map(|i| v[i as usize]), spacing))
                .map(|p| m.distance_to_surface(&p))
                .fold(0.0, f64::max)
                + spacing
        }
        (ShapeSource::Cylinder { radius_m, .. }, _) => *radius_m,
        _ => 0.0,
    }
}

/// The largest distance of `points` outside the union of `spheres` (0 when all are in;
/// infinite without spheres). A uniform grid of cells as large as the largest sphere finds
/// the spheres that may hold a point; only a point none of them holds is measured against
/// them all.
fn outside(points: &[Point3<f64>], spheres: &[Sphere]) -> f64 {
    use std::collections::HashMap;
    let gap = |p: &Point3<f64>, s: &Sphere| (p - s.centre).norm() - s.radius;
    let cell = spheres
        .iter()
        .map(|s| s.radius)
        .fold(0.0, f64::max)
        .max(1e-3);
    let key = |v: f64| (v / cell).floor() as i64;
    let mut grid: HashMap<[i64; 3], Vec<usize>> = HashMap::new();
    for (k, s) in spheres.iter().enumerate() {
        let lo = (s.centre.coords - Vector3::repeat(s.radius)).map(key);
        let hi = (s.centre.coords + Vector3::repeat(s.radius)).map(key);
        for x in lo.x..=hi.x {
            for y in lo.y..=hi.y {
                for z in lo.z..=hi.z {
                    grid.entry([x, y, z]).or_default().push(k);
                }
            }
        }
    }
    points
        .iter()
        .map(|p| {
            let held = grid
                .get(&[key(p.x), key(p.y), key(p.z)])
                .is_some_and(|c| c.iter().any(|&k| gap(p, &spheres[k]) <= 0.0));
            if held {
                0.0
            } else {
                spheres
                    .iter()
                    .map(|s| gap(p, s))
                    .fold(f64::INFINITY, f64::min)
                    .max(0.0)
            }
        })
        .fold(0.0, f64::max)
}

/// The 26 unit directions to a cube's faces, edges and corners.
pub(super) fn directions() -> Vec<Vector3<f64>> {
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
    dirs
}

/// The largest distance from the link's shapes of 26 points on each of its spheres.
pub(super) fn sampled_excess(shapes: &[&LinkShape], spheres: &[Sphere]) -> f64 {
    let dirs = directions();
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

/// The bounds of every link's spheres (`links` from [`super::link_spheres`] on `world`).
#[must_use]
pub fn measure(world: &CollisionWorld, links: &[LinkSpheres]) -> Vec<SphereBounds> {
    let dirs = directions();
    links
        .iter()
        .map(|l| {
            let shapes: Vec<&LinkShape> =
                world.shapes.iter().filter(|s| s.link == l.link).collect();
            let surface: Vec<Point3<f64>> = shapes
                .iter()
                .flat_map(|s| surface_samples(s, BOUND_SPACING_M))
                .collect();
            let geometry = |p: &Point3<f64>| {
                shapes
                    .iter()
                    .map(|s| geometry_distance(s, p))
                    .fold(f64::INFINITY, f64::min)
            };
            let inner_outside = l
                .inner
                .iter()
                .flat_map(|sp| {
                    std::iter::once(sp.centre).chain(dirs.iter().flat_map(move |d| {
                        [0.5, 1.0].map(|f| sp.centre + d * (sp.radius * f * (1.0 - 1e-9)))
                    }))
                })
                .map(|p| geometry(&p))
                .fold(0.0, f64::max);
            SphereBounds {
                link: world.tree.links[l.link].clone(),
                hand_made: l.hand_made,
                outer_spheres: l.spheres.len(),
                inner_spheres: l.inner.len(),
                outer_excess_m: l.outer_excess_m,
                outer_excess_sampled_m: sampled_excess(&shapes, &l.spheres),
                shape_excess_m: shapes
                    .iter()
                    .map(|s| shape_excess(s, BOUND_SPACING_M))
                    .fold(0.0, f64::max),
                uncovered_m: outside(&surface, &l.spheres),
                inner_outside_m: inner_outside,
                inner_shortfall_m: (!l.inner.is_empty()).then(|| outside(&surface, &l.inner)),
                surface_samples: surface.len(),
                open_meshes: shapes
                    .iter()
                    .filter(|s| matches!(&s.source, ShapeSource::Mesh(m) if !m.is_closed()))
                    .count(),
            }
        })
        .collect()
}
