//! What the planner asks of a collision model ([`Checker`]): the exact parry world
//! ([`CollisionWorld`]) and the sphere lanes ([`SphereWorld`]) answer the same questions with
//! the same answers; the second answers most of them without parry.

use crate::collision::{Collision, CollisionWorld};
use crate::rrt::edge_free;
use crate::spheres::SphereWorld;

/// A collision model the planner, the shortcutting and the timing run on.
pub trait Checker {
    /// The exact world: names in replies, and the final re-check of every answered path.
    fn exact(&self) -> &CollisionWorld;

    /// The first collision of configuration `q`, as the exact world reports it.
    fn check(&self, q: &[f64]) -> Option<Collision>;

    /// True when configuration `q` collides.
    fn collides(&self, q: &[f64]) -> bool {
        self.check(q).is_some()
    }

    /// True when the straight motion from `a` to `b` is free at `resolution` (the interior
    /// samples of [`edge_free`]; `b` too when `with_end`).
    fn motion_free(&self, a: &[f64], b: &[f64], resolution: f64, with_end: bool) -> bool;
}

impl Checker for CollisionWorld {
    fn exact(&self) -> &CollisionWorld {
        self
    }

    fn check(&self, q: &[f64]) -> Option<Collision> {
        CollisionWorld::check(self, q)
    }

    fn motion_free(&self, a: &[f64], b: &[f64], resolution: f64, with_end: bool) -> bool {
        (!with_end || CollisionWorld::check(self, b).is_none()) && edge_free(self, a, b, resolution)
    }
}

impl Checker for SphereWorld {
    fn exact(&self) -> &CollisionWorld {
        self.world()
    }

    fn check(&self, q: &[f64]) -> Option<Collision> {
        SphereWorld::check(self, q)
    }

    fn collides(&self, q: &[f64]) -> bool {
        SphereWorld::collides(self, q)
    }

    fn motion_free(&self, a: &[f64], b: &[f64], resolution: f64, with_end: bool) -> bool {
        SphereWorld::motion_free(self, a, b, resolution, with_end)
    }
}
