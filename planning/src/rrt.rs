//! `RRTConnect` (the bidirectional RRT of J. Kuffner and S. `LaValle`, 2000) in joint space, for any number of joints.
//!
//! Two trees grow from the start and the goal; each iteration extends one tree towards a
//! random sample and then greedily connects the other tree to the new node, swapping roles.
//! Every sample and every edge is checked: an edge is checked at intermediate configurations
//! no further apart than `edge_resolution` (rad, or m for the rail) in any joint. The RNG is
//! seeded, so a plan is reproducible; the budget is an iteration count and a wall-clock limit.

use std::time::{Duration, Instant};

use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

use crate::checker::Checker;
use crate::collision::{Collision, CollisionWorld};

/// Planner options.
#[derive(Debug, Clone, PartialEq)]
pub struct RrtOptions {
    /// Largest step a tree grows per extension (joint-space norm).
    pub max_step: f64,
    /// Largest joint change between two checked configurations of an edge.
    pub edge_resolution: f64,
    /// Iteration budget.
    pub max_iterations: usize,
    /// Wall-clock budget.
    pub time_budget: Duration,
    /// RNG seed.
    pub seed: u64,
}

impl Default for RrtOptions {
    fn default() -> Self {
        Self {
            max_step: 0.5,
            edge_resolution: 0.02,
            max_iterations: 20_000,
            time_budget: Duration::from_secs(2),
            seed: 1,
        }
    }
}

/// Why no path was found.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PlanError {
    /// The start configuration collides.
    #[error("start configuration is in collision: {} with {}", .0.link, .0.other)]
    StartInCollision(Collision),
    /// The goal configuration collides.
    #[error("goal configuration is in collision: {} with {}", .0.link, .0.other)]
    GoalInCollision(Collision),
    /// A configuration outside the joint limits.
    #[error("{which} joint {joint} = {value:.4} is outside [{lower:.4}, {upper:.4}]")]
    OutOfLimits {
        /// `start` or `goal`.
        which: &'static str,
        /// Joint index.
        joint: usize,
        /// Value.
        value: f64,
        /// Lower limit.
        lower: f64,
        /// Upper limit.
        upper: f64,
    },
    /// Wrong number of joint values.
    #[error("{which} has {found} joint values, the robot {expected}")]
    Dimension {
        /// `start` or `goal`.
        which: &'static str,
        /// Expected.
        expected: usize,
        /// Found.
        found: usize,
    },
    /// The budget ran out.
    #[error("no path within the budget ({iterations} iterations, {elapsed_ms:.1} ms)")]
    Timeout {
        /// Iterations run.
        iterations: usize,
        /// Time spent, ms.
        elapsed_ms: f64,
    },
}

/// A planned path and how it was found.
#[derive(Debug, Clone, PartialEq)]
pub struct RrtPath {
    /// Waypoints from start to goal.
    pub waypoints: Vec<Vec<f64>>,
    /// Iterations used.
    pub iterations: usize,
    /// Nodes in both trees.
    pub nodes: usize,
}

struct Tree {
    q: Vec<Vec<f64>>,
    parent: Vec<usize>,
}

impl Tree {
    fn new(root: &[f64]) -> Self {
        Self {
            q: vec![root.to_vec()],
            parent: vec![usize::MAX],
        }
    }

    fn nearest(&self, x: &[f64]) -> usize {
        let mut best = (0, f64::INFINITY);
        for (i, q) in self.q.iter().enumerate() {
            let d: f64 = q.iter().zip(x).map(|(a, b)| (a - b) * (a - b)).sum();
            if d < best.1 {
                best = (i, d);
            }
        }
        best.0
    }

    fn path_to_root(&self, mut i: usize) -> Vec<Vec<f64>> {
        let mut out = Vec::new();
        while i != usize::MAX {
            out.push(self.q[i].clone());
            i = self.parent[i];
        }
        out
    }
}

/// Steps of the straight edge from `a` to `b`: no joint moves more than `resolution` per step.
#[must_use]
pub fn edge_steps(a: &[f64], b: &[f64], resolution: f64) -> usize {
    let span = a
        .iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max);
    (span / resolution).ceil() as usize
}

/// True if the straight edge from `a` to `b` is collision-free (both ends excluded: they are
/// checked when added).
#[must_use]
pub fn edge_free(world: &CollisionWorld, a: &[f64], b: &[f64], resolution: f64) -> bool {
    let steps = edge_steps(a, b, resolution);
    let mut q = vec![0.0; a.len()];
    bisection_order(steps).all(|k| {
        let s = k as f64 / steps as f64;
        for (i, v) in q.iter_mut().enumerate() {
            *v = a[i] + s * (b[i] - a[i]);
        }
        world.check(&q).is_none()
    })
}

/// The interior sample indices `1..steps` of an edge, every one of them, in bisection order
/// (the middle first, then the quarters, ...): a blocked edge is usually blocked somewhere in
/// its middle, so it is refused after a few checks instead of after half of them.
pub(crate) fn bisection_order(steps: usize) -> impl Iterator<Item = usize> {
    let top = steps.next_power_of_two();
    std::iter::successors(Some(top), |s| (*s > 1).then_some(s / 2))
        .take_while(|s| *s > 1)
        .flat_map(move |stride| {
            let half = stride / 2;
            (1..)
                .map(move |m| (2 * m - 1) * half)
                .take_while(move |k| *k < steps)
        })
}

fn steer(from: &[f64], to: &[f64], max_step: f64) -> (Vec<f64>, bool) {
    let d: f64 = from
        .iter()
        .zip(to)
        .map(|(a, b)| (a - b) * (a - b))
        .sum::<f64>()
        .sqrt();
    if d <= max_step {
        (to.to_vec(), true)
    } else {
        let s = max_step / d;
        (
            from.iter().zip(to).map(|(a, b)| a + s * (b - a)).collect(),
            false,
        )
    }
}

enum Extend {
    Trapped,
    Advanced(usize),
    Reached(usize),
}

fn extend<C: Checker + ?Sized>(
    world: &C,
    tree: &mut Tree,
    target: &[f64],
    o: &RrtOptions,
) -> Extend {
    let near = tree.nearest(target);
    let (q, reached) = steer(&tree.q[near], target, o.max_step);
    if !world.motion_free(&tree.q[near], &q, o.edge_resolution, true) {
        return Extend::Trapped;
    }
    tree.q.push(q);
    tree.parent.push(near);
    let i = tree.q.len() - 1;
    if reached {
        Extend::Reached(i)
    } else {
        Extend::Advanced(i)
    }
}

fn check_input(which: &'static str, q: &[f64], limits: &[(f64, f64)]) -> Result<(), PlanError> {
    if q.len() != limits.len() {
        return Err(PlanError::Dimension {
            which,
            expected: limits.len(),
            found: q.len(),
        });
    }
    for (joint, (&value, &(lower, upper))) in q.iter().zip(limits).enumerate() {
        if !(lower..=upper).contains(&value) {
            return Err(PlanError::OutOfLimits {
                which,
                joint,
                value,
                lower,
                upper,
            });
        }
    }
    Ok(())
}

/// Plans a collision-free joint-space path from `start` to `goal` within `limits`, on any
/// collision model (the exact world, or its sphere lanes: the same answers).
pub fn rrt_connect<C: Checker + ?Sized>(
    world: &C,
    limits: &[(f64, f64)],
    start: &[f64],
    goal: &[f64],
    o: &RrtOptions,
) -> Result<RrtPath, PlanError> {
    check_input("start", start, limits)?;
    check_input("goal", goal, limits)?;
    if let Some(c) = world.check(start) {
        return Err(PlanError::StartInCollision(c));
    }
    if let Some(c) = world.check(goal) {
        return Err(PlanError::GoalInCollision(c));
    }
    let t0 = Instant::now();
    if world.motion_free(start, goal, o.edge_resolution, false) {
        return Ok(RrtPath {
            waypoints: vec![start.to_vec(), goal.to_vec()],
            iterations: 0,
            nodes: 2,
        });
    }
    let mut rng = StdRng::seed_from_u64(o.seed);
    let mut a = Tree::new(start);
    let mut b = Tree::new(goal);
    let mut a_is_start = true;
    for it in 1..=o.max_iterations {
        if t0.elapsed() > o.time_budget {
            return Err(PlanError::Timeout {
                iterations: it,
                elapsed_ms: t0.elapsed().as_secs_f64() * 1e3,
            });
        }
        let sample: Vec<f64> = limits
            .iter()
            .map(|&(lo, hi)| rng.random_range(lo..hi))
            .collect();
        let new = match extend(world, &mut a, &sample, o) {
            Extend::Trapped => {
                std::mem::swap(&mut a, &mut b);
                a_is_start = !a_is_start;
                continue;
            }
            Extend::Advanced(i) | Extend::Reached(i) => i,
        };
        // Connect: grow `b` towards the new node until it is reached or trapped.
        let target = a.q[new].clone();
        loop {
            match extend(world, &mut b, &target, o) {
                Extend::Advanced(_) => {}
                Extend::Trapped => break,
                Extend::Reached(j) => {
                    let mut from_a = a.path_to_root(new);
                    let from_b = b.path_to_root(j);
                    from_a.reverse();
                    // `from_a` ends at the meeting node, `from_b` starts there.
                    from_a.extend(from_b.into_iter().skip(1));
                    if !a_is_start {
                        from_a.reverse();
                    }
                    return Ok(RrtPath {
                        waypoints: from_a,
                        iterations: it,
                        nodes: a.q.len() + b.q.len(),
                    });
                }
            }
        }
        std::mem::swap(&mut a, &mut b);
        a_is_start = !a_is_start;
    }
    Err(PlanError::Timeout {
        iterations: o.max_iterations,
        elapsed_ms: t0.elapsed().as_secs_f64() * 1e3,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bisection_order_visits_every_interior_sample_once() {
        for steps in [0, 1, 2, 3, 5, 8, 13, 64, 100] {
            let mut seen: Vec<usize> = bisection_order(steps).collect();
            if steps > 2 {
                assert_eq!(seen[0], steps.next_power_of_two() / 2, "middle first");
            }
            seen.sort_unstable();
            let want: Vec<usize> = (1..steps).collect();
            assert_eq!(seen, want, "steps {steps}");
        }
    }
    use protocol::RobotKind;

    fn cell(kind: RobotKind) -> (CollisionWorld, Vec<(f64, f64)>) {
        let world = CollisionWorld::in_default_cell(kind).unwrap();
        let limits = kind.description().limits();
        (world, limits)
    }

    #[test]
    fn plans_around_the_jetcobot_obstacle_reproducibly() {
        let (world, limits) = cell(RobotKind::Jetcobot);
        let o = RrtOptions::default();
        // A seeded start/goal pair, both free, whose straight move is blocked.
        let mut rng = StdRng::seed_from_u64(9);
        let mut sample = || -> Vec<f64> {
            limits
                .iter()
                .map(|&(lo, hi)| rng.random_range(lo..hi))
                .collect()
        };
        let (start, goal) = loop {
            let (a, b) = (sample(), sample());
            if world.check(&a).is_none()
                && world.check(&b).is_none()
                && !edge_free(&world, &a, &b, o.edge_resolution)
            {
                break (a, b);
            }
        };
        let p = rrt_connect(&world, &limits, &start, &goal, &o).unwrap();
        assert!(p.iterations > 0 && p.waypoints.len() > 2);
        assert_eq!(p.waypoints.first().unwrap(), &start);
        assert_eq!(p.waypoints.last().unwrap(), &goal);
        for w in p.waypoints.windows(2) {
            assert!(world.check(&w[1]).is_none());
            assert!(
                edge_free(&world, &w[0], &w[1], o.edge_resolution / 4.0),
                "edge in collision"
            );
        }
        let again = rrt_connect(&world, &limits, &start, &goal, &o).unwrap();
        assert_eq!(p, again, "same seed, same plan");
    }

    #[test]
    fn bad_requests_are_typed() {
        let (world, limits) = cell(RobotKind::Jetcobot);
        let ok = [0.0; 6];
        assert!(matches!(
            rrt_connect(&world, &limits, &[0.0; 5], &ok, &RrtOptions::default()),
            Err(PlanError::Dimension { which: "start", .. })
        ));
        assert!(matches!(
            rrt_connect(
                &world,
                &limits,
                &ok,
                &[0.0, 9.0, 0.0, 0.0, 0.0, 0.0],
                &RrtOptions::default()
            ),
            Err(PlanError::OutOfLimits {
                which: "goal",
                joint: 1,
                ..
            })
        ));
        // The arm swung down into the table.
        let into_table = (0..=20)
            .map(|k| [0.0, -2.3 + 0.23 * f64::from(k), 0.0, 0.0, 0.0, 0.0])
            .find(|q| world.check(q).is_some_and(|c| c.with_scene))
            .expect("some shoulder angle puts the arm into the table");
        assert!(matches!(
            rrt_connect(&world, &limits, &ok, &into_table, &RrtOptions::default()),
            Err(PlanError::GoalInCollision(_))
        ));
    }
}
