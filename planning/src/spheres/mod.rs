//! Each link of a robot as spheres, and the planner's fast collision check on them
//! ([`SphereWorld`]).
//!
//! The spheres are generated from the collision geometry of any model's URDF, as
//! [`crate::collision::CollisionWorld`] models it: boxes, balls, capsules (URDF cylinders)
//! and convex hulls of the meshes (STL binary or ASCII, OBJ, COLLADA, scaled as the URDF
//! says). **A vendor mesh that is not convex is covered through its convex hull**, which
//! fills its concavities: the exact world and the spheres then see more robot than there is.
//! What the hull adds is measured ([`SphereBounds::shape_excess_m`], which includes its 4 mm
//! sampling step): 4.1-4.4 mm on the Panda's links (nearly convex meshes), 15-20 mm on the
//! UR10's shoulder and wrists, 48 mm on its forearm and 60 mm on its upper arm (the housings
//! at the ends of a tube). On the UR10 this is most of the model's conservatism: of 4000
//! random configurations the hulls call 1670 colliding, coal on the meshes 568.
//!
//! Every link with collision shapes gets two sets of spheres:
//!
//! * **outer** spheres, conservative: their union covers the link's shapes (every point of a
//!   shape is inside some sphere), so a configuration whose outer spheres touch nothing is
//!   free for the exact shapes too. What they add beyond the shapes is bounded per link
//!   ([`LinkSpheres::outer_excess_m`], guaranteed) and by construction:
//!   - a ball is itself;
//!   - a capsule of radius `r` along a segment is covered by balls centred on the segment,
//!     both ends included, at most `s` apart, of radius `sqrt(r² + (s/2)²)`: a point of the
//!     capsule's side is within `r` of the segment, perpendicular to it, and that foot is
//!     within `s/2` of a centre along it; a point of an end cap is within `r` of the end's
//!     centre. They reach at most `sqrt(r² + (s/2)²) - r` beyond it
//!     ([`SphereParams::capsule_excess_m`]);
//!   - a box or a convex mesh is cut into a grid of cells no larger than `cell` (a box: no
//!     smaller than its thickness); each cell that meets the shape gets a ball around the
//!     shape's part in it (a box's cell: its circumscribed ball; a mesh's: the ball about the
//!     part's bounding box centre through its farthest vertex), so the balls cover the shape
//!     and reach at most `√3·cell` beyond it ([`SphereParams::cell_excess_m`]).
//!
//!   Measured on the Panda and the UR10 (`tests/tests/collision_model.rs` prints every
//!   link): at the default 3 cm cells no outer sphere reaches more than 27 mm beyond the
//!   link's shapes (18-27 mm on their mesh links), at 1.5 cm cells 16 mm; add
//!   [`SphereBounds::shape_excess_m`] for the distance to the vendor's own mesh.
//!
//!   A model's hand-made `collision_sphere`s (its `model.toml`), when it gives some for a
//!   link, replace the generated outer spheres of that link: the check is then only as
//!   conservative as they cover the link ([`SphereBounds::uncovered_m`] measures it).
//! * **inner** spheres, inside the URDF geometry: a configuration whose inner spheres touch
//!   an obstacle or another link's inner spheres is in collision for the exact shapes and
//!   the vendor's geometry too (a capsule's balls of its own radius on its segment, kept a
//!   radius from a URDF cylinder's flat ends; a box's largest balls along its long axes; a
//!   ball itself; up to six balls at a convex mesh's grid centres inside both the hull and
//!   the vendor's mesh (its winding number), each of radius its distance to the nearer
//!   surface).
//!
//! [`bounds`] measures every gap on samples of the geometry ([`SphereBounds`]).
//!
//! The check ([`SphereWorld`]) answers from the spheres when they decide (outer free, or
//! inner hit) and asks the exact parry world only for the configurations between the two,
//! so its answers are the exact world's. Radii are padded (outer) and shrunk (inner) by
//! [`F32_PAD_M`] for the single-precision lanes.

mod bounds;
mod cover;
mod lanes;
mod model;
mod world;

pub use bounds::{
    geometry_distance, measure, shape_excess, surface_samples, SphereBounds, BOUND_SPACING_M,
};
pub use world::{EdgeStats, SphereWorld};

use nalgebra::{Point3, Vector3};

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
    /// 2 cm spacing, 3 cm cells: at most 1 mm of excess along a capsule of 4.5 cm radius,
    /// 52 mm (`√3·cell`) on a box or mesh by construction, 27 mm measured on the Panda's and
    /// the UR10's links (where the exact check decides what the spheres cannot).
    fn default() -> Self {
        Self {
            spacing_m: 0.02,
            cell_m: 0.03,
        }
    }
}

impl SphereParams {
    /// The most an outer sphere of a capsule of radius `radius_m` can reach beyond it, m.
    #[must_use]
    pub fn capsule_excess_m(&self, radius_m: f64) -> f64 {
        (radius_m * radius_m + self.spacing_m * self.spacing_m / 4.0).sqrt() - radius_m
    }

    /// The most an outer sphere of a box or convex mesh cut into cells no larger than
    /// [`Self::cell_m`] can reach beyond it (twice a cell's circumscribed radius), m.
    #[must_use]
    pub fn cell_excess_m(&self) -> f64 {
        3f64.sqrt() * self.cell_m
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
    /// No point of an outer sphere is farther than this from the link's shapes, m: for each
    /// sphere of radius `r` whose centre is at signed distance `d` from the shapes (negative
    /// inside), `max(0, r + d)` (a ball of radius `-d` about an inside centre is in the
    /// shapes, so a point of the sphere is within `r + d` of it; an outside centre is `d`
    /// from them), the largest over the spheres.
    pub outer_excess_m: f64,
    /// True when the outer spheres are the model's hand-made `collision_sphere`s.
    pub hand_made: bool,
}

/// The signed distance of `p` (link frame) from the union of `shapes`, m: negative inside.
fn signed_distance(shapes: &[&LinkShape], p: &Point3<f64>) -> f64 {
    shapes
        .iter()
        .map(|s| {
            let proj = s.shape.project_point(&s.local, p, false);
            let d = (proj.point - p).norm();
            if proj.is_inside {
                -d
            } else {
                d
            }
        })
        .fold(f64::INFINITY, f64::min)
}

/// The guaranteed excess of `spheres` over `shapes` ([`LinkSpheres::outer_excess_m`]).
fn outer_excess(shapes: &[&LinkShape], spheres: &[Sphere]) -> f64 {
    spheres
        .iter()
        .map(|s| s.radius + signed_distance(shapes, &s.centre))
        .fold(0.0, f64::max)
}

/// The spheres of every link of `world` that has shapes; a link the model gives hand-made
/// `collision_sphere`s for takes them as its outer spheres.
///
/// # Errors
/// A link shape of a kind with no covering (a triangle mesh that is not convex, ...), named.
pub fn link_spheres(world: &CollisionWorld, p: SphereParams) -> Result<Vec<LinkSpheres>, String> {
    let hand_made = &world.tree.kind.model().spheres;
    let mut out: Vec<LinkSpheres> = Vec::new();
    for link in 0..world.tree.links.len() {
        let shapes: Vec<&LinkShape> = world.shapes.iter().filter(|s| s.link == link).collect();
        let name = &world.tree.links[link];
        let hand: Vec<Sphere> = hand_made
            .iter()
            .filter(|s| s.link == *name)
            .map(|s| Sphere {
                centre: Point3::from(s.center_m),
                radius: s.radius_m,
            })
            .collect();
        if shapes.is_empty() && hand.is_empty() {
            continue;
        }
        let (mut spheres, mut inner) = (Vec::new(), Vec::new());
        for s in &shapes {
            let (o, i) = cover::cover(s, p)
                .ok_or_else(|| format!("link `{name}`: a shape with no sphere covering"))?;
            spheres.extend(o);
            inner.extend(i);
        }
        let is_hand_made = !hand.is_empty();
        if is_hand_made {
            spheres = hand;
        }
        let outer_excess_m = if shapes.is_empty() {
            0.0
        } else {
            outer_excess(&shapes, &spheres)
        };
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
            outer_excess_m,
            hand_made: is_hand_made,
        });
    }
    Ok(out)
}

/// The bounds of `world`'s spheres made with `p` ([`SphereBounds`], one per link with
/// spheres).
///
/// # Errors
/// As [`link_spheres`].
pub fn bounds(world: &CollisionWorld, p: SphereParams) -> Result<Vec<SphereBounds>, String> {
    Ok(measure(world, &link_spheres(world, p)?))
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
                assert!(
                    l.outer_excess_m < 0.05,
                    "{kind}: excess {}",
                    l.outer_excess_m
                );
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
            local: nalgebra::Isometry3::identity(),
            shape: parry3d_f64::shape::SharedShape::capsule_z(0.1, 0.025),
            source: crate::collision::ShapeSource::Exact,
        };
        let p = SphereParams::default();
        let (spheres, inner) = cover::cover(&shape, p).unwrap();
        assert_eq!(inner.len(), spheres.len());
        assert_eq!(spheres.len(), 11, "0.2 m at 2 cm: 10 steps, 11 centres");
        let bound = (0.025f64.powi(2) + 0.01f64.powi(2)).sqrt() - 0.025;
        let o = bounds::sampled_excess(&[&shape], &spheres);
        assert!(o <= bound + 1e-9, "{o} > {bound}");
        let guaranteed = outer_excess(&[&shape], &spheres);
        assert!(
            (guaranteed - bound).abs() < 1e-9 && guaranteed <= p.capsule_excess_m(0.025) + 1e-12,
            "{guaranteed} vs {bound}"
        );
    }

    /// The Panda's and the UR10's spheres, from their vendor meshes (binary STL, not convex):
    /// every sample of the meshes' surfaces is in an outer sphere, every sample of the inner
    /// spheres is inside the meshes' solids, and the outer spheres reach beyond the hulls by
    /// at most the guaranteed excess, itself within the construction's bound.
    #[test]
    fn vendor_meshes_are_covered_within_the_stated_bounds() {
        for name in ["panda", "ur10"] {
            let kind = crate::collision::testing::vendor(name);
            let world = CollisionWorld::new(kind, &[]).unwrap();
            for p in [
                SphereParams::default(),
                SphereParams {
                    spacing_m: 0.01,
                    cell_m: 0.015,
                },
            ] {
                let links = link_spheres(&world, p).unwrap();
                let bounds = measure(&world, &links);
                assert!(bounds.len() >= 7, "{name}: {} links", bounds.len());
                // The bounds the module doc states for these arms.
                let stated = if p == SphereParams::default() {
                    0.027
                } else {
                    0.016
                };
                for b in &bounds {
                    let at = format!("{name} cell {} {}", p.cell_m, b.link);
                    assert!(!b.hand_made, "{at}");
                    assert!(
                        b.uncovered_m <= 1e-9,
                        "{at}: a surface sample outside by {}",
                        b.uncovered_m
                    );
                    assert!(
                        b.inner_outside_m <= 1e-9,
                        "{at}: an inner sphere outside by {}",
                        b.inner_outside_m
                    );
                    assert!(b.inner_spheres > 0, "{at}");
                    assert!(
                        b.outer_excess_m + 1e-9 >= b.outer_excess_sampled_m,
                        "{at}: {b:?}"
                    );
                    assert!(
                        b.outer_excess_m <= p.cell_excess_m().min(stated),
                        "{at}: {b:?}"
                    );
                    // The Panda's meshes are nearly convex; the UR10's upper arm and forearm are not.
                    let hull = if name == "panda" { 0.005 } else { 0.065 };
                    assert!(b.shape_excess_m <= hull, "{at}: {b:?}");
                    println!(
                        "{name} cell {:.0} mm {:<18} outer {:>3} inner {} excess {:5.1} mm (sampled {:5.1}) hull {:5.1} mm uncovered {:.3} inner outside {:.3} shortfall {:5.1} mm, {} samples, {} open",
                        p.cell_m * 1e3,
                        b.link,
                        b.outer_spheres,
                        b.inner_spheres,
                        b.outer_excess_m * 1e3,
                        b.outer_excess_sampled_m * 1e3,
                        b.shape_excess_m * 1e3,
                        b.uncovered_m * 1e3,
                        b.inner_outside_m * 1e3,
                        b.inner_shortfall_m.unwrap_or(f64::NAN) * 1e3,
                        b.surface_samples,
                        b.open_meshes,
                    );
                }
            }
        }
    }

    /// The test arm of every mesh format: its generated spheres cover its meshes, its inner
    /// spheres are inside them (and inside the cylinder, short of its flat ends), and the
    /// hand-made sphere of `l4` replaces that link's outer spheres, leaving the ends of its
    /// cylinder uncovered (measured).
    #[test]
    fn hand_made_spheres_replace_a_links_outer_spheres_and_are_measured() {
        let kind = crate::collision::testing::formats_arm();
        let world = CollisionWorld::new(kind, &[]).unwrap();
        let links = link_spheres(&world, SphereParams::default()).unwrap();
        let bounds = measure(&world, &links);
        let l4 = world.tree.links.iter().position(|l| l == "l4").unwrap();
        let spheres = links.iter().find(|l| l.link == l4).unwrap();
        assert!(spheres.hand_made);
        assert_eq!(
            spheres.spheres,
            vec![Sphere {
                centre: Point3::new(0.0, 0.0, 0.05),
                radius: 0.03
            }]
        );
        assert!(!spheres.inner.is_empty());
        for b in &bounds {
            assert!(b.inner_outside_m <= 1e-9, "{b:?}");
            if b.link == "l4" {
                // The cylinder's rim, (0.02, 0, 0) and (0.02, 0, 0.1), is 0.054 m from the
                // sphere's centre: 0.024 m outside it.
                let rim = (0.02f64.powi(2) + 0.05f64.powi(2)).sqrt() - 0.03;
                assert!((b.uncovered_m - rim).abs() < 1e-3, "{b:?}");
                assert!(
                    b.hand_made && (b.shape_excess_m - 0.02).abs() < 1e-12,
                    "{b:?}"
                );
            } else {
                assert!(b.uncovered_m <= 1e-9, "{b:?}");
                assert!(!b.hand_made, "{b:?}");
            }
        }
        // The cubes are convex: their hulls add nothing but the sampling step.
        for name in ["l1", "l2", "l3"] {
            let b = bounds.iter().find(|b| b.link == name).unwrap();
            assert!(b.shape_excess_m <= BOUND_SPACING_M + 1e-9, "{b:?}");
        }
    }
}
