//! [`SphereWorld`]: the planner's collision check, eight configurations at a time.

use std::cell::RefCell;
use std::sync::atomic::{AtomicU64, Ordering};

use nalgebra::{Isometry3, Point3};

use super::lanes::{balls_overlap, reaches_aabb, Fk8, Pose8, F, LANES, P3};
use super::model::{bodies_of, build_bvh, obstacles_of, Body, Node, Obstacle};
use super::{link_spheres, LinkSpheres, SphereParams};
use crate::collision::{Collision, CollisionWorld};

/// Most joints a robot may have for the lanes.
const MAX_JOINTS: usize = 16;

/// How the check's configurations were decided, counted since the world was built.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct EdgeStats {
    /// Batches of eight configurations run through the lanes.
    pub batches: u64,
    /// Configurations the spheres could not decide, sent to the exact parry check.
    pub exact: u64,
}

/// Per lane, accumulated over the tests: proved hits, outer spheres touching.
struct Lanes {
    hit: F,
    maybe: F,
}

/// What the spheres say about eight configurations (bit per lane).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Verdict {
    /// Lanes whose inner spheres collide: in collision.
    hit: u32,
    /// Lanes whose outer spheres touch something: undecided unless `hit`.
    maybe: u32,
}

#[derive(Default)]
struct Scratch {
    /// The world the buffers are sized for ([`SphereWorld::id`]; 0: none).
    owner: u64,
    poses: Vec<Pose8>,
    spheres: Placed,
}

/// Spheres put in the world frame, per batch, when first needed.
#[derive(Default)]
struct Placed {
    groups: Vec<P3>,
    centres: Vec<P3>,
    inner: Vec<P3>,
    /// Per body: outer spheres and groups placed, inner spheres placed.
    outer_done: Vec<bool>,
    inner_done: Vec<bool>,
}

thread_local! {
    static SCRATCH: RefCell<Scratch> = RefCell::new(Scratch::default());
}

/// A robot's moving links as spheres against its cell: the planner's fast collision check.
///
/// Its answers are the exact world's ([`CollisionWorld::check`], same margin): eight
/// configurations are posed at once in single-precision lanes; a lane whose outer spheres
/// touch nothing is free, a lane whose inner spheres reach an obstacle or another link's
/// inner spheres is in collision, and only the lanes in between are handed to parry.
#[derive(Debug)]
pub struct SphereWorld {
    world: CollisionWorld,
    links: Vec<LinkSpheres>,
    fk: Fk8,
    dof: usize,
    bodies: Vec<Body>,
    /// Offsets of each body's spheres and groups in the scratch buffers.
    outer_at: Vec<usize>,
    inner_at: Vec<usize>,
    group_at: Vec<usize>,
    obstacles: Vec<Obstacle>,
    nodes: Vec<Node>,
    /// Body pairs that may collide.
    pairs: Vec<(usize, usize)>,
    /// The fixed links collide with each other: every configuration collides, the exact
    /// world answers everything.
    fixed_collide: bool,
    batches: AtomicU64,
    exact_calls: AtomicU64,
    /// Unique per instance: the thread's scratch buffers are sized for one world at a time.
    id: u64,
}

/// Ids of the sphere worlds.
static NEXT_ID: AtomicU64 = AtomicU64::new(1);

impl Clone for SphereWorld {
    fn clone(&self) -> Self {
        Self {
            world: self.world.clone(),
            links: self.links.clone(),
            fk: self.fk.clone(),
            dof: self.dof,
            bodies: self.bodies.clone(),
            outer_at: self.outer_at.clone(),
            inner_at: self.inner_at.clone(),
            group_at: self.group_at.clone(),
            obstacles: self.obstacles.clone(),
            nodes: self.nodes.clone(),
            pairs: self.pairs.clone(),
            fixed_collide: self.fixed_collide,
            batches: AtomicU64::new(0),
            exact_calls: AtomicU64::new(0),
            id: NEXT_ID.fetch_add(1, Ordering::Relaxed),
        }
    }
}

fn lane_mask(m: F) -> u32 {
    m.move_mask() as u32
}

impl SphereWorld {
    /// The sphere model of `world`.
    ///
    /// # Errors
    /// A link shape with no sphere covering, or a robot beyond the lanes' sizes (more than 16
    /// joints or 128 moving links), named.
    pub fn new(world: CollisionWorld, p: SphereParams) -> Result<Self, String> {
        let links = link_spheres(&world, p)?;
        let dof = world
            .tree
            .joints
            .iter()
            .filter_map(|j| j.index)
            .max()
            .map_or(0, |m| m + 1);
        if dof > MAX_JOINTS {
            return Err(format!(
                "{dof} joints: the sphere check handles up to {MAX_JOINTS}"
            ));
        }
        let bodies = bodies_of(&world, &links);
        if bodies.len() > 128 {
            return Err(format!(
                "{} moving links: the sphere check handles up to 128",
                bodies.len()
            ));
        }
        let (mut obstacles, fixed_collide) = obstacles_of(&world, &bodies, dof);
        let nodes = build_bvh(&mut obstacles);
        let mut pairs = Vec::new();
        for (i, a) in bodies.iter().enumerate() {
            for (j, b) in bodies.iter().enumerate().skip(i + 1) {
                if !world.allowed[a.link][b.link] {
                    pairs.push((i, j));
                }
            }
        }
        let mut needed = vec![false; world.tree.links.len()];
        for b in &bodies {
            needed[b.link] = true;
        }
        let fk = Fk8::new(&world.tree, &needed);
        let (mut outer_at, mut inner_at, mut group_at) = (vec![0], vec![0], vec![0]);
        for b in &bodies {
            outer_at.push(outer_at.last().copied().unwrap_or(0) + b.outer.len());
            inner_at.push(inner_at.last().copied().unwrap_or(0) + b.inner.len());
            group_at.push(group_at.last().copied().unwrap_or(0) + b.groups.len());
        }
        Ok(Self {
            world,
            links,
            fk,
            dof,
            bodies,
            outer_at,
            inner_at,
            group_at,
            obstacles,
            nodes,
            pairs,
            fixed_collide,
            batches: AtomicU64::new(0),
            exact_calls: AtomicU64::new(0),
            id: NEXT_ID.fetch_add(1, Ordering::Relaxed),
        })
    }

    /// The exact world it answers for.
    #[must_use]
    pub fn world(&self) -> &CollisionWorld {
        &self.world
    }

    /// The link spheres (every link with shapes, moving or not).
    #[must_use]
    pub fn links(&self) -> &[LinkSpheres] {
        &self.links
    }

    /// How closely the spheres fit the URDF geometry, measured per link (see
    /// [`super::SphereBounds`]; samples the surfaces, so it takes a moment).
    #[must_use]
    pub fn bounds(&self) -> Vec<super::SphereBounds> {
        super::measure(&self.world, &self.links)
    }

    /// Outer spheres over all moving links.
    #[must_use]
    pub fn sphere_count(&self) -> usize {
        self.bodies.iter().map(|b| b.outer.len()).sum()
    }

    /// How many batches ran and how many configurations went to the exact check.
    #[must_use]
    pub fn stats(&self) -> EdgeStats {
        EdgeStats {
            batches: self.batches.load(Ordering::Relaxed),
            exact: self.exact_calls.load(Ordering::Relaxed),
        }
    }

    /// What the spheres say about the configurations `q[joint]` (one per lane); stops early
    /// (with `hit` set) at the first proved collision when `first_hit`.
    fn classify(&self, q: &[F], first_hit: bool, sc: &mut Scratch) -> Verdict {
        self.batches.fetch_add(1, Ordering::Relaxed);
        let nl = self.fk.links();
        let nb = self.bodies.len();
        if sc.owner != self.id {
            sc.owner = self.id;
            let zero = P3::splat(&Point3::origin());
            sc.poses = vec![Pose8::constant(&Isometry3::identity()); nl];
            sc.spheres = Placed {
                groups: vec![zero; self.group_at[nb]],
                centres: vec![zero; self.outer_at[nb]],
                inner: vec![zero; self.inner_at[nb]],
                outer_done: vec![false; nb],
                inner_done: vec![false; nb],
            };
        }
        self.fk.run(q, &mut sc.poses);
        let (poses, placed) = (&sc.poses, &mut sc.spheres);
        placed.outer_done.iter_mut().for_each(|p| *p = false);
        placed.inner_done.iter_mut().for_each(|p| *p = false);
        let mut lanes = Lanes {
            hit: F::ZERO,
            maybe: F::ZERO,
        };
        if !self.against_obstacles(poses, placed, first_hit, &mut lanes) {
            self.against_pairs(poses, placed, first_hit, &mut lanes);
        }
        Self::verdict(lanes.hit, lanes.maybe)
    }

    /// The bodies against the obstacles; true when stopped at a proved hit.
    fn against_obstacles(
        &self,
        poses: &[Pose8],
        placed: &mut Placed,
        first_hit: bool,
        lanes: &mut Lanes,
    ) -> bool {
        let (hit, maybe) = (&mut lanes.hit, &mut lanes.maybe);
        let mut stack = [0usize; 64];
        for (bi, body) in self.bodies.iter().enumerate() {
            if self.nodes.is_empty() {
                break;
            }
            let pose = &poses[body.link];
            let bound = pose.apply(&body.bound.0);
            let bit = 1u128 << bi;
            let mut top = 1;
            stack[0] = 0;
            while top > 0 {
                top -= 1;
                let n = &self.nodes[stack[top]];
                if n.mask & bit == 0
                    || lane_mask(reaches_aabb(&bound, body.bound.1, n.margin, &n.lo, &n.hi)) == 0
                {
                    continue;
                }
                if !n.leaf {
                    stack[top] = n.start;
                    stack[top + 1] = n.end;
                    top += 2;
                    continue;
                }
                for o in &self.obstacles[n.start..n.end] {
                    if o.mask & bit == 0
                        || lane_mask(o.shape.reached(&bound, body.bound.1, o.margin)) == 0
                    {
                        continue;
                    }
                    self.place_outer(bi, pose, placed);
                    let gs = &placed.groups[self.group_at[bi]..self.group_at[bi + 1]];
                    let cs = &placed.centres[self.outer_at[bi]..self.outer_at[bi + 1]];
                    let mut reached = F::ZERO;
                    for (g, &((_, gr), start, end)) in gs.iter().zip(&body.groups) {
                        if lane_mask(o.shape.reached(g, gr, o.margin)) == 0 {
                            continue;
                        }
                        for (c, s) in cs[start..end].iter().zip(&body.outer[start..end]) {
                            reached |= o.shape.reached(c, s.1, o.margin);
                        }
                    }
                    if lane_mask(reached) == 0 {
                        continue;
                    }
                    *maybe |= reached;
                    if o.exact {
                        self.place_inner(bi, pose, placed);
                        let inner = &placed.inner[self.inner_at[bi]..self.inner_at[bi + 1]];
                        for (c, s) in inner.iter().zip(&body.inner) {
                            *hit |= o.shape.reached(c, s.1, o.margin);
                        }
                        if first_hit && lane_mask(*hit) != 0 {
                            return true;
                        }
                    }
                }
            }
        }
        false
    }

    /// The body pairs that may collide.
    fn against_pairs(
        &self,
        poses: &[Pose8],
        placed: &mut Placed,
        first_hit: bool,
        lanes: &mut Lanes,
    ) {
        let (hit, maybe) = (&mut lanes.hit, &mut lanes.maybe);
        for &(i, j) in &self.pairs {
            let (a, b) = (&self.bodies[i], &self.bodies[j]);
            let (pa, pb) = (&poses[a.link], &poses[b.link]);
            let (ba, bb) = (pa.apply(&a.bound.0), pb.apply(&b.bound.0));
            if lane_mask(balls_overlap(&ba, &bb, a.bound.1 + b.bound.1)) == 0 {
                continue;
            }
            self.place_outer(i, pa, placed);
            self.place_outer(j, pb, placed);
            let (ga, gb) = (
                &placed.groups[self.group_at[i]..self.group_at[i + 1]],
                &placed.groups[self.group_at[j]..self.group_at[j + 1]],
            );
            let (ca, cb) = (
                &placed.centres[self.outer_at[i]..self.outer_at[i + 1]],
                &placed.centres[self.outer_at[j]..self.outer_at[j + 1]],
            );
            let mut reached = F::ZERO;
            for (g, &((_, gr), sa, ea)) in ga.iter().zip(&a.groups) {
                if lane_mask(balls_overlap(g, &bb, gr + b.bound.1)) == 0 {
                    continue;
                }
                for (h, &((_, hr), sb, eb)) in gb.iter().zip(&b.groups) {
                    if lane_mask(balls_overlap(g, h, gr + hr)) == 0 {
                        continue;
                    }
                    for (c, s) in ca[sa..ea].iter().zip(&a.outer[sa..ea]) {
                        for (d, t) in cb[sb..eb].iter().zip(&b.outer[sb..eb]) {
                            reached |= balls_overlap(c, d, s.1 + t.1);
                        }
                    }
                }
            }
            if lane_mask(reached) == 0 {
                continue;
            }
            *maybe |= reached;
            self.place_inner(i, pa, placed);
            self.place_inner(j, pb, placed);
            let ia = &placed.inner[self.inner_at[i]..self.inner_at[i + 1]];
            let ib = &placed.inner[self.inner_at[j]..self.inner_at[j + 1]];
            for (c, s) in ia.iter().zip(&a.inner) {
                for (d, t) in ib.iter().zip(&b.inner) {
                    *hit |= balls_overlap(c, d, s.1 + t.1);
                }
            }
            if first_hit && lane_mask(*hit) != 0 {
                return;
            }
        }
    }

    fn verdict(hit: F, maybe: F) -> Verdict {
        let hit = lane_mask(hit);
        Verdict {
            hit,
            maybe: lane_mask(maybe) | hit,
        }
    }

    /// Puts body `bi`'s outer spheres and their groups in the world frame (once per batch).
    fn place_outer(&self, bi: usize, pose: &Pose8, placed: &mut Placed) {
        if placed.outer_done[bi] {
            return;
        }
        placed.outer_done[bi] = true;
        let b = &self.bodies[bi];
        for (c, s) in placed.centres[self.outer_at[bi]..self.outer_at[bi + 1]]
            .iter_mut()
            .zip(&b.outer)
        {
            *c = pose.apply(&s.0);
        }
        for (c, g) in placed.groups[self.group_at[bi]..self.group_at[bi + 1]]
            .iter_mut()
            .zip(&b.groups)
        {
            *c = pose.apply(&g.0 .0);
        }
    }

    /// Puts body `bi`'s inner spheres in the world frame (once per batch).
    fn place_inner(&self, bi: usize, pose: &Pose8, placed: &mut Placed) {
        if placed.inner_done[bi] {
            return;
        }
        placed.inner_done[bi] = true;
        for (c, s) in placed.inner[self.inner_at[bi]..self.inner_at[bi + 1]]
            .iter_mut()
            .zip(&self.bodies[bi].inner)
        {
            *c = pose.apply(&s.0);
        }
    }

    fn lanes_of(&self, qs: &[&[f64]]) -> [F; MAX_JOINTS] {
        let mut out = [F::ZERO; MAX_JOINTS];
        for (j, lane) in out.iter_mut().enumerate().take(self.dof) {
            let v: [f32; LANES] = std::array::from_fn(|k| {
                let q = qs[k.min(qs.len() - 1)];
                q.get(j).copied().unwrap_or(0.0) as f32
            });
            *lane = F::from(v);
        }
        out
    }

    fn with_scratch<R>(f: impl FnOnce(&mut Scratch) -> R) -> R {
        SCRATCH.with(|s| f(&mut s.borrow_mut()))
    }

    /// True when configuration `q` may collide by the spheres alone (conservative: a
    /// configuration it calls free is free exactly; it may call a free one colliding).
    #[must_use]
    pub fn collides_conservative(&self, q: &[f64]) -> bool {
        if self.fixed_collide {
            return true;
        }
        let lanes = self.lanes_of(&[q]);
        Self::with_scratch(|sc| self.classify(&lanes, true, sc).maybe != 0)
    }

    /// True when the inner spheres alone prove that configuration `q` collides: they are
    /// inside the URDF geometry (the vendor's meshes too), so it collides as well. False
    /// proves nothing.
    #[must_use]
    pub fn collision_proved(&self, q: &[f64]) -> bool {
        if self.fixed_collide || q.len() != self.dof {
            return false;
        }
        let lanes = self.lanes_of(&[q]);
        Self::with_scratch(|sc| self.classify(&lanes, true, sc).hit) != 0
    }

    /// True when configuration `q` collides: the exact answer, from the spheres when they
    /// decide.
    #[must_use]
    pub fn collides(&self, q: &[f64]) -> bool {
        if self.fixed_collide || q.len() != self.dof {
            return self.world.check(q).is_some();
        }
        let lanes = self.lanes_of(&[q]);
        let v = Self::with_scratch(|sc| self.classify(&lanes, true, sc));
        if v.hit != 0 {
            return true;
        }
        if v.maybe == 0 {
            return false;
        }
        self.exact_calls.fetch_add(1, Ordering::Relaxed);
        self.world.check(q).is_some()
    }

    /// What configuration `q` collides with, exactly as [`CollisionWorld::check`] finds it
    /// (the spheres only skip the configurations they prove free).
    #[must_use]
    pub fn check(&self, q: &[f64]) -> Option<Collision> {
        if !self.fixed_collide && q.len() == self.dof {
            let lanes = self.lanes_of(&[q]);
            if Self::with_scratch(|sc| self.classify(&lanes, true, sc).maybe) == 0 {
                return None;
            }
        }
        self.exact_calls.fetch_add(1, Ordering::Relaxed);
        self.world.check(q)
    }

    /// True when every configuration of the straight motion from `a` to `b` is free, sampled
    /// no further apart than `resolution` in any joint: the interior samples, and `b` itself
    /// when `with_end` (`a` is not checked). The samples are those of
    /// [`crate::rrt::edge_free`], taken eight at a time spread over the whole edge.
    #[must_use]
    pub fn motion_free(&self, a: &[f64], b: &[f64], resolution: f64, with_end: bool) -> bool {
        let steps = crate::rrt::edge_steps(a, b, resolution);
        // Sample k of 0..n is at k+1 steps (the last one is `b` when `with_end`).
        let n = steps.saturating_sub(1) + usize::from(with_end);
        if n == 0 {
            return true;
        }
        let at = |k: usize| {
            if k + 1 >= steps.max(1) {
                1.0
            } else {
                (k + 1) as f64 / steps as f64
            }
        };
        let fallback =
            |s: f64| -> Vec<f64> { a.iter().zip(b).map(|(x, y)| x + s * (y - x)).collect() };
        if self.fixed_collide || a.len() != self.dof || b.len() != self.dof {
            return (0..n).all(|k| self.world.check(&fallback(at(k))).is_none());
        }
        let batches = n.div_ceil(LANES);
        Self::with_scratch(|sc| {
            let mut lanes = [F::ZERO; MAX_JOINTS];
            for batch in 0..batches {
                let s: [f64; LANES] = std::array::from_fn(|k| {
                    let i = k * batches + batch;
                    at(if i < n { i } else { batch })
                });
                let s32 = F::from(s.map(|v| v as f32));
                for (j, lane) in lanes.iter_mut().enumerate().take(self.dof) {
                    let (x, y) = (a[j] as f32, b[j] as f32);
                    *lane = s32.mul_add(F::splat(y - x), F::splat(x));
                }
                let v = self.classify(&lanes, true, sc);
                if v.hit != 0 {
                    return false;
                }
                let mut open = v.maybe;
                while open != 0 {
                    let k = open.trailing_zeros() as usize;
                    open &= open - 1;
                    self.exact_calls.fetch_add(1, Ordering::Relaxed);
                    if self.world.check(&fallback(s[k])).is_some() {
                        return false;
                    }
                }
            }
            true
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use protocol::RobotKind;
    use rand::{Rng, SeedableRng};

    fn random(kind: RobotKind, rng: &mut impl Rng) -> Vec<f64> {
        kind.description()
            .joints
            .iter()
            .map(|j| rng.random_range(j.lower.max(-3.2)..j.upper.min(3.2)))
            .collect()
    }

    /// The spheres' verdicts are sound on seeded configurations of every arm: what they call
    /// free is free exactly, what they call hit collides exactly; and `collides`, `check`
    /// answer exactly.
    #[test]
    fn the_lanes_decide_soundly_and_the_answers_are_exact() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(2323);
        for kind in [RobotKind::Jetcobot, RobotKind::Wiring7, RobotKind::Ur5] {
            for margin in [0.0, 0.02] {
                let world = CollisionWorld::in_default_cell(kind)
                    .unwrap()
                    .with_margin(margin);
                let fast = SphereWorld::new(world.clone(), SphereParams::default()).unwrap();
                let (mut free, mut hit, mut exact_hits) = (0, 0, 0);
                for _ in 0..100 {
                    let qs: Vec<Vec<f64>> = (0..LANES).map(|_| random(kind, &mut rng)).collect();
                    let refs: Vec<&[f64]> = qs.iter().map(Vec::as_slice).collect();
                    let lanes = fast.lanes_of(&refs);
                    let v = SphereWorld::with_scratch(|sc| fast.classify(&lanes, false, sc));
                    for (k, q) in qs.iter().enumerate() {
                        let exact = world.check(q).is_some();
                        let bit = 1u32 << k;
                        if v.maybe & bit == 0 {
                            assert!(
                                !exact,
                                "{kind}: {q:?} collides exactly, the spheres say free"
                            );
                            free += 1;
                        }
                        if v.hit & bit != 0 {
                            assert!(
                                exact,
                                "{kind}: {q:?} is free exactly, the inner spheres hit"
                            );
                            hit += 1;
                        }
                        exact_hits += usize::from(exact);
                        assert_eq!(fast.collides(q), exact, "{kind}: {q:?}");
                        assert_eq!(fast.check(q), world.check(q), "{kind}: {q:?}");
                    }
                }
                // The wiring robot's wrist links pass within a centimetre of each other in most
                // free configurations, closer than its 3 cm cells decide: its free lanes go to
                // the exact check, its colliding ones are mostly proved by the inner spheres.
                assert!(
                    hit > 50 && (free > 50 || kind == RobotKind::Wiring7),
                    "{kind} margin {margin}: {free} free, {hit} hit, {exact_hits} colliding"
                );
            }
        }
    }

    /// Worlds of different robots used in turn on one thread (the twin serves every kind)
    /// each answer exactly: the thread's buffers follow the world.
    #[test]
    fn worlds_used_in_turn_on_one_thread_stay_exact() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(31);
        let kinds = [RobotKind::Jetcobot, RobotKind::Ur5, RobotKind::Wiring7];
        let worlds: Vec<(CollisionWorld, SphereWorld)> = kinds
            .iter()
            .map(|&k| {
                let w = CollisionWorld::in_default_cell(k).unwrap();
                let f = SphereWorld::new(w.clone(), SphereParams::default()).unwrap();
                (w, f)
            })
            .collect();
        for i in 0..300 {
            let k = i % kinds.len();
            let q = random(kinds[k], &mut rng);
            assert_eq!(
                worlds[k].1.collides(&q),
                worlds[k].0.check(&q).is_some(),
                "{}: {q:?}",
                kinds[k]
            );
        }
    }

    /// Edges checked in lanes give the exact edge check's answer.
    #[test]
    fn lane_edges_equal_exact_edges() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(77);
        for kind in [RobotKind::Jetcobot, RobotKind::Wiring7, RobotKind::Ur5] {
            let world = CollisionWorld::in_default_cell(kind).unwrap();
            let fast = SphereWorld::new(world.clone(), SphereParams::default()).unwrap();
            let (mut free, mut blocked) = (0, 0);
            for _ in 0..150 {
                let a = random(kind, &mut rng);
                let mut b = random(kind, &mut rng);
                // Short edges too, as the planner's extensions are.
                if rng.random_bool(0.5) {
                    for (x, y) in b.iter_mut().zip(&a) {
                        *x = y + (*x - y) * 0.15;
                    }
                }
                let exact = crate::rrt::edge_free(&world, &a, &b, 0.02);
                assert_eq!(
                    fast.motion_free(&a, &b, 0.02, false),
                    exact,
                    "{kind}: {a:?} -> {b:?}"
                );
                let with_end = exact && world.check(&b).is_none();
                assert_eq!(
                    fast.motion_free(&a, &b, 0.02, true),
                    with_end,
                    "{kind}: {a:?} -> {b:?} with its end"
                );
                free += usize::from(exact);
                blocked += usize::from(!exact);
            }
            assert!(
                free > 10 && blocked > 10,
                "{kind}: {free} free, {blocked} blocked"
            );
        }
    }
}
