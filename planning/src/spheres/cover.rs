//! The spheres of one collision shape: outer spheres whose union covers it, inner spheres
//! inside it (and inside the URDF geometry it models: a URDF cylinder, a vendor's mesh).

use nalgebra::{Isometry3, Point3, Vector3};
use parry3d_f64::shape::{Shape, TypedShape};

use super::{Sphere, SphereParams};
use crate::collision::{LinkShape, MeshSurface, ShapeSource};

/// Most inner spheres of a convex mesh.
const MESH_INNER: usize = 6;

/// Outer and inner spheres of `s` (in the link frame), or `None` for a shape kind not handled.
pub(super) fn cover(s: &LinkShape, p: SphereParams) -> Option<(Vec<Sphere>, Vec<Sphere>)> {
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
            let outer = (0..=n)
                .map(|i| Sphere {
                    centre: at(a + (b - a) * (i as f64 / n as f64)),
                    radius,
                })
                .collect();
            let inner = match s.source {
                // Inside the URDF cylinder too: centres at least a radius from its flat ends.
                ShapeSource::Cylinder { .. } => cylinder_inner(a, b, c.radius),
                _ => (0..=n)
                    .map(|i| Sphere {
                        centre: a + (b - a) * (i as f64 / n as f64),
                        radius: c.radius,
                    })
                    .collect(),
            };
            Some((outer, at_all(&s.local, inner)))
        }
        TypedShape::Cuboid(c) => Some((
            box_cells(c.half_extents, &s.local, p.cell_m),
            box_inner(c.half_extents, &s.local),
        )),
        TypedShape::ConvexPolyhedron(poly) => {
            let cells = clipped_cells(poly, p.cell_m);
            let surface = match &s.source {
                ShapeSource::Mesh(m) => Some(m.as_ref()),
                _ => None,
            };
            let inner = convex_inner(s.shape.as_ref(), surface, &cells, MESH_INNER);
            Some((at_all(&s.local, cells), at_all(&s.local, inner)))
        }
        _ => None,
    }
}

fn at_all(local: &Isometry3<f64>, v: Vec<Sphere>) -> Vec<Sphere> {
    v.into_iter()
        .map(|sp| Sphere {
            centre: local * sp.centre,
            radius: sp.radius,
        })
        .collect()
}

/// Balls inside the cylinder of radius `r` whose axis runs from `a` to `b`: of radius `r`
/// (or half the length for a short one) at most a radius apart, none nearer an end than its
/// radius.
fn cylinder_inner(a: Point3<f64>, b: Point3<f64>, r: f64) -> Vec<Sphere> {
    let len = (b - a).norm();
    if len <= 0.0 {
        return Vec::new();
    }
    let radius = r.min(len / 2.0);
    let u = (b - a) / len;
    let room = len - 2.0 * radius;
    let n = (room / radius).ceil() as usize;
    (0..=n)
        .map(|i| Sphere {
            centre: a + u
                * (radius
                    + if n == 0 {
                        0.0
                    } else {
                        room * i as f64 / n as f64
                    }),
            radius,
        })
        .collect()
}

/// The largest balls inside a box of half extents `h` (posed by `local`): radius the smallest
/// half extent, centres along the other axes at most one diameter apart.
pub(super) fn box_inner(h: Vector3<f64>, local: &Isometry3<f64>) -> Vec<Sphere> {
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
pub(super) fn box_cells(h: Vector3<f64>, local: &Isometry3<f64>, cell: f64) -> Vec<Sphere> {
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
pub(super) fn clipped_cells(poly: &parry3d_f64::shape::ConvexPolyhedron, cell: f64) -> Vec<Sphere> {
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

/// Up to `most` balls inside a convex shape (in its own frame) and, when it is the hull of a
/// vendor mesh, inside that mesh's solid too: at the cell centres inside both, each of radius
/// its distance to the nearer surface, the largest first, none centred in one taken.
pub(super) fn convex_inner(
    shape: &dyn Shape,
    surface: Option<&MeshSurface>,
    cells: &[Sphere],
    most: usize,
) -> Vec<Sphere> {
    // A mesh of points only bounds no solid: the hull's then.
    let surface = surface.filter(|m| !m.triangles.is_empty());
    let mut candidates: Vec<Sphere> = cells
        .iter()
        .filter(|c| shape.contains_local_point(&c.centre))
        .filter(|c| surface.is_none_or(|m| m.contains(&c.centre)))
        .map(|c| {
            let hull = (shape.project_local_point(&c.centre, false).point - c.centre).norm();
            let mesh = surface.map_or(f64::INFINITY, |m| m.distance_to_surface(&c.centre));
            Sphere {
                centre: c.centre,
                radius: hull.min(mesh),
            }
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
