//! The allowed-collision matrix: the link pairs a robot's self-collision check skips, found
//! the way `MoveIt`'s setup assistant finds them, each with its reason, listed
//! ([`allowed_pairs`]) so that an operator can see what is never checked.
//!
//! In this order (a pair takes the first reason that holds):
//!
//! 1. [`Reason::Adjacent`]: the two links are joined by one joint.
//! 2. [`Reason::ThroughFrames`]: they are joined through links that have no collision shape
//!    (a flange or tool frame between an arm's last link and its hand).
//! 3. [`Reason::Default`]: they collide in the default configuration
//!    ([`default_configuration`]: every joint at zero, or mid-range where zero is outside
//!    its limits, as `MoveIt` takes a robot's default state).
//! 4. [`Reason::Always`]: they collide in every one of [`ACM_SAMPLES`] seeded random
//!    configurations (structural contact, such as a column standing on its carriage).
//!
//! Pairs of a link with itself, and pairs with a link that has no shape, are allowed in the
//! matrix and not listed (they can never collide).

use kinematics::urdf::UrdfTree;
use parry3d_f64::query;
use protocol::RobotKind;

use super::{CollisionError, CollisionWorld, LinkShape};

/// Samples this many seeded configurations to find the always-touching link pairs.
pub const ACM_SAMPLES: usize = 200;

/// Why a pair of links is not checked for self-collision.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Reason {
    /// Joined by one joint.
    Adjacent,
    /// Joined through links without collision shapes.
    ThroughFrames,
    /// In collision in the default configuration ([`default_configuration`]).
    Default,
    /// In collision in all [`ACM_SAMPLES`] seeded configurations.
    Always,
}

impl Reason {
    /// The reason as a word: `adjacent`, `through_frames`, `default`, `always` (`MoveIt`'s
    /// SRDF writes `Adjacent`, `Default`, `Always`).
    #[must_use]
    pub fn as_str(self) -> &'static str {
        match self {
            Reason::Adjacent => "adjacent",
            Reason::ThroughFrames => "through_frames",
            Reason::Default => "default",
            Reason::Always => "always",
        }
    }
}

impl std::fmt::Display for Reason {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// A link pair the self-collision check skips, and why.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize)]
pub struct AllowedPair {
    /// The first link (the one nearer the root in the URDF tree's order).
    pub a: String,
    /// The second link.
    pub b: String,
    /// Why the pair is skipped.
    pub reason: Reason,
}

/// The link pairs `kind`'s self-collision check skips, with their reasons, in the URDF
/// tree's link order: what `CollisionWorld::new(kind, ..)` computes, for an operator or the
/// documentation to show.
///
/// # Errors
/// The model's URDF or a collision mesh cannot be used.
pub fn allowed_pairs(kind: RobotKind) -> Result<Vec<AllowedPair>, CollisionError> {
    Ok(CollisionWorld::new(kind, &[])?.allowed_pairs)
}

/// The default configuration of `kind` (`MoveIt`'s default state): each joint at zero, or at
/// the middle of its limits where zero is outside them.
#[must_use]
pub fn default_configuration(kind: RobotKind) -> Vec<f64> {
    kind.description()
        .joints
        .iter()
        .map(|j| {
            if !(j.lower.is_finite() && j.upper.is_finite()) || (j.lower <= 0.0 && 0.0 <= j.upper) {
                0.0
            } else {
                0.5 * (j.lower + j.upper)
            }
        })
        .collect()
}

/// Every link pair of `shapes` that is not yet allowed and collides at the link poses
/// `links`.
fn colliding_pairs(
    links: &[nalgebra::Isometry3<f64>],
    shapes: &[LinkShape],
    allowed: &[Vec<bool>],
    out: &mut [Vec<usize>],
) {
    for (i, a) in shapes.iter().enumerate() {
        for b in shapes.iter().skip(i + 1) {
            if allowed[a.link][b.link] {
                continue;
            }
            let pa = links[a.link] * a.local;
            let pb = links[b.link] * b.local;
            if query::intersection_test(&pa, a.shape.as_ref(), &pb, b.shape.as_ref())
                .unwrap_or(false)
            {
                let (x, y) = (a.link.min(b.link), a.link.max(b.link));
                out[x][y] += 1;
            }
        }
    }
}

/// Seeded random configurations of `kind` within its limits (±π for an unlimited joint).
fn samples(kind: RobotKind) -> Vec<Vec<f64>> {
    use rand::{Rng, SeedableRng};
    let mut rng = rand::rngs::StdRng::seed_from_u64(0x7e1e);
    let joints = &kind.description().joints;
    (0..ACM_SAMPLES)
        .map(|_| {
            joints
                .iter()
                .map(|j| {
                    if j.lower.is_finite() {
                        rng.random_range(j.lower..j.upper)
                    } else {
                        rng.random_range(-std::f64::consts::PI..std::f64::consts::PI)
                    }
                })
                .collect()
        })
        .collect()
}

/// The allowed-collision matrix of a robot (`allowed[a][b]`, symmetric) and its listed
/// pairs.
pub(super) fn build(
    tree: &UrdfTree,
    shapes: &[LinkShape],
    kind: RobotKind,
) -> (Vec<Vec<bool>>, Vec<AllowedPair>) {
    let n = tree.links.len();
    let has_shape: Vec<bool> = (0..n).map(|l| shapes.iter().any(|s| s.link == l)).collect();
    let mut allowed = vec![vec![false; n]; n];
    let mut listed: Vec<(usize, usize, Reason)> = Vec::new();
    let mut allow = |allowed: &mut Vec<Vec<bool>>, a: usize, b: usize, reason: Reason| {
        if allowed[a][b] {
            return;
        }
        allowed[a][b] = true;
        allowed[b][a] = true;
        if a != b && has_shape[a] && has_shape[b] {
            listed.push((a.min(b), a.max(b), reason));
        }
    };
    for i in 0..n {
        allow(&mut allowed, i, i, Reason::Adjacent);
    }
    for j in &tree.joints {
        allow(&mut allowed, j.parent, j.child, Reason::Adjacent);
    }
    // A link and its nearest ancestor with shapes, when only shape-less links lie between.
    let parent: Vec<Option<usize>> = (0..n)
        .map(|l| tree.joints.iter().find(|j| j.child == l).map(|j| j.parent))
        .collect();
    for l in (0..n).filter(|&l| has_shape[l]) {
        let mut up = parent[l];
        let mut between = 0;
        while let Some(p) = up {
            if has_shape[p] {
                if between > 0 {
                    allow(&mut allowed, p, l, Reason::ThroughFrames);
                }
                break;
            }
            between += 1;
            up = parent[p];
        }
    }
    let mut count = vec![vec![0usize; n]; n];
    colliding_pairs(
        &tree.link_poses(&default_configuration(kind)),
        shapes,
        &allowed,
        &mut count,
    );
    for (a, row) in count.iter().enumerate() {
        for (b, &c) in row.iter().enumerate() {
            if c > 0 {
                allow(&mut allowed, a, b, Reason::Default);
            }
        }
    }
    let mut count = vec![vec![0usize; n]; n];
    for q in samples(kind) {
        let mut hits = vec![vec![0usize; n]; n];
        colliding_pairs(&tree.link_poses(&q), shapes, &allowed, &mut hits);
        // A pair with several shapes counts once per configuration.
        for (row, h) in count.iter_mut().zip(&hits) {
            for (c, &x) in row.iter_mut().zip(h) {
                *c += usize::from(x > 0);
            }
        }
    }
    for (a, row) in count.iter().enumerate() {
        for (b, &c) in row.iter().enumerate() {
            if c == ACM_SAMPLES {
                allow(&mut allowed, a, b, Reason::Always);
            }
        }
    }
    listed.sort_by_key(|&(a, b, r)| (a, b, r));
    let pairs = listed
        .into_iter()
        .map(|(a, b, reason)| AllowedPair {
            a: tree.links[a].clone(),
            b: tree.links[b].clone(),
            reason,
        })
        .collect();
    (allowed, pairs)
}
