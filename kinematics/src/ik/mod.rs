//! Inverse kinematics: the closed forms of the three built-in arms and, for any other arm
//! model, the numeric solver ([`numeric`], through [`crate::arm`]); [`solve`] picks a kind's.
//!
//! The arms have three parallel axes after a vertical joint 1, with a lateral offset `d4`
//! along those axes, so joint 1 has two closed-form branches (the seeds' "simple formulas",
//! which ignore `d4`, do not hold). [`wiring7`] adds a spherical wrist (ZYZ) and the rail;
//! [`jetcobot`] and [`ur5`] have the Universal Robots structure (wrist offsets `d5`, `d6`,
//! solved by `ur`). Each returns every valid candidate and the chosen one.

pub mod jetcobot;
pub mod numeric;
mod ur;
pub mod ur5;
pub mod wiring7;

use nalgebra::{Isometry3, Vector3};

use crate::chain::{Chain, ChainError};
use crate::jacobian;

/// Why no joint solution is returned.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum IkError {
    /// The pose is out of the arm's reach.
    #[error("pose is unreachable: {0}")]
    Unreachable(String),
    /// The pose is at a singularity where the closed form has no unique answer.
    #[error("pose is singular: {0}")]
    Singular(String),
    /// Solutions exist but none within the joint limits.
    #[error("{found} closed-form solutions, none within the joint limits")]
    OutOfLimits {
        /// Solutions found before the limit check.
        found: usize,
    },
    /// The chain could not be evaluated.
    #[error(transparent)]
    Chain(#[from] ChainError),
    /// The robot has no arm.
    #[error("a {0} has no arm")]
    NotAnArm(protocol::RobotKind),
    /// The arm's chain could not be built from its model.
    #[error(transparent)]
    Arm(Box<crate::arm::ArmError>),
    /// `near` has the wrong number of joints.
    #[error("the previous configuration has {found} joints, the arm {expected}")]
    NearLength {
        /// Expected.
        expected: usize,
        /// Found.
        found: usize,
    },
}

/// The IK of an arm kind: the built-in kinds' closed forms (every solution for the flange pose
/// `target`, world frame, within the joint limits, and the one nearest to `near`), any other
/// arm model's numeric IK on its URDF chain ([`crate::arm::Arm::ik`]).
///
/// # Errors
/// [`IkError::NotAnArm`] for a mobile robot; otherwise the solver's error.
pub fn solve(
    kind: protocol::RobotKind,
    target: &Isometry3<f64>,
    near: Option<&[f64]>,
) -> Result<IkSolution, IkError> {
    use protocol::RobotKind;
    match kind {
        RobotKind::Wiring7 => wiring7::solve(target, near),
        RobotKind::Jetcobot => jetcobot::solve(target, near),
        RobotKind::Ur5 => ur5::solve(target, near),
        // Any other arm model: the numeric IK on its URDF chain.
        _ => match crate::arm::Arm::of(kind) {
            Ok(arm) => arm.ik(target, near),
            Err(crate::arm::ArmError::NotAnArm(k)) => Err(IkError::NotAnArm(k)),
            Err(e) => Err(IkError::Arm(Box::new(e))),
        },
    }
}

/// An IK answer: the chosen configuration and every valid candidate (the chosen one included).
#[derive(Debug, Clone, PartialEq)]
pub struct IkSolution {
    /// The chosen configuration, in the robot's joint order.
    pub joints: Vec<f64>,
    /// Every closed-form solution within the joint limits.
    pub candidates: Vec<Vec<f64>>,
}

/// Wraps an angle into (-pi, pi].
#[must_use]
pub fn wrap(a: f64) -> f64 {
    let mut x = a % std::f64::consts::TAU;
    if x > std::f64::consts::PI {
        x -= std::f64::consts::TAU;
    } else if x <= -std::f64::consts::PI {
        x += std::f64::consts::TAU;
    }
    x
}

/// The variants of a revolute joint value within `[lower, upper]` (joints with a range over
/// 360 degrees admit `q` and `q +- 2 pi`).
pub(crate) fn within(q: f64, lower: f64, upper: f64) -> Vec<f64> {
    let mut out = Vec::new();
    for k in -2..=2 {
        let v = q + f64::from(k) * std::f64::consts::TAU;
        if v >= lower - 1e-12 && v <= upper + 1e-12 {
            out.push(v.clamp(lower, upper));
        }
    }
    out
}

/// Expands one solution (one value per joint) into every combination of its joints' in-limit
/// variants.
pub(crate) fn expand(
    values: &[f64],
    chain_joints: &[protocol::robots::JointSpec],
) -> Vec<Vec<f64>> {
    let mut out: Vec<Vec<f64>> = vec![Vec::with_capacity(values.len())];
    for (v, spec) in values.iter().zip(chain_joints) {
        let options = if spec.joint_type == protocol::robots::JointType::Revolute {
            within(*v, spec.lower, spec.upper)
        } else if spec.within_limits(*v) {
            vec![*v]
        } else {
            vec![]
        };
        let mut next = Vec::with_capacity(out.len() * options.len());
        for partial in &out {
            for o in &options {
                let mut p = partial.clone();
                p.push(*o);
                next.push(p);
            }
        }
        out = next;
    }
    out
}

/// The selection rule of seed 000: `argmin kappa(J(q)) + gamma ||q - q_prev||`; with no
/// previous configuration, the best-conditioned candidate.
#[must_use]
pub fn choose(
    chain: &Chain,
    candidates: &[Vec<f64>],
    near: Option<&[f64]>,
    gamma: f64,
) -> Option<usize> {
    let mut best: Option<(usize, f64)> = None;
    // Candidates 360 degrees apart are one posture with one Jacobian: one SVD per posture.
    let mut postures = Postures::new(chain);
    for (i, q) in candidates.iter().enumerate() {
        let kappa = postures
            .get_or_insert_with(q, || {
                Some(
                    jacobian::jacobian(chain, q)
                        .map_or(f64::INFINITY, |j| jacobian::condition_number(&j)),
                )
            })
            .unwrap_or(f64::INFINITY);
        let dist = near.map_or(0.0, |p| {
            q.iter()
                .zip(p)
                .map(|(a, b)| (a - b) * (a - b))
                .sum::<f64>()
                .sqrt()
        });
        let kappa = if kappa.is_finite() { kappa } else { 1e12 };
        // A tiny weight on the distance breaks ties when gamma is 0.
        let cost = kappa + gamma.max(1e-9) * dist;
        if best.is_none_or(|(_, c)| cost < c) {
            best = Some((i, cost));
        }
    }
    best.map(|(i, _)| i)
}

/// A value per arm posture of a chain: candidates whose revolute joints differ by whole turns
/// only (the same posture, the same Jacobian) share it.
pub(crate) struct Postures {
    rail: usize,
    known: Vec<(Vec<f64>, Option<f64>)>,
}

impl Postures {
    pub(crate) fn new(chain: &Chain) -> Self {
        Self {
            rail: usize::from(chain.rail_axis.is_some()),
            known: Vec::new(),
        }
    }

    /// The value of `q`'s posture, computed by `f` the first time (`None`: no value).
    pub(crate) fn get_or_insert_with(
        &mut self,
        q: &[f64],
        f: impl FnOnce() -> Option<f64>,
    ) -> Option<f64> {
        let key: Vec<f64> = q
            .iter()
            .enumerate()
            .map(|(j, v)| if j < self.rail { *v } else { wrap(*v) })
            .collect();
        if let Some((_, v)) = self
            .known
            .iter()
            .find(|(k, _)| k.iter().zip(&key).all(|(a, b)| (a - b).abs() < 1e-9))
        {
            return *v;
        }
        let v = f();
        self.known.push((key, v));
        v
    }
}

/// Joint 1 of an arm whose point `p` (in the arm's base frame) lies at the signed distance
/// `d4` from the vertical plane through the base axis spanned by the arm: both branches.
pub(crate) fn shoulder_branches(p: &Vector3<f64>, d4: f64) -> Result<[f64; 2], IkError> {
    let r = p.x.hypot(p.y);
    if r < d4.abs() + 1e-12 {
        return Err(IkError::Unreachable(format!(
            "the wrist is {:.4} m from the base axis, inside the {:.4} m shoulder offset",
            r,
            d4.abs()
        )));
    }
    let phi = p.y.atan2(p.x);
    let s = (d4 / r).asin();
    Ok([wrap(phi + s), wrap(phi + std::f64::consts::PI - s)])
}

/// Planar 2R: angles `(t2, t3)` with `x = a2 c2 + a3 c23`, `y = a2 s2 + a3 s23`, both elbows.
pub(crate) fn planar_2r(x: f64, y: f64, a2: f64, a3: f64) -> Result<[(f64, f64); 2], IkError> {
    let c3 = (x * x + y * y - a2 * a2 - a3 * a3) / (2.0 * a2 * a3);
    if !(-1.0 - 1e-9..=1.0 + 1e-9).contains(&c3) {
        return Err(IkError::Unreachable(format!(
            "the wrist is {:.4} m from the shoulder; the arm reaches {:.4} to {:.4} m",
            x.hypot(y),
            (a2.abs() - a3.abs()).abs(),
            a2.abs() + a3.abs()
        )));
    }
    let c3 = c3.clamp(-1.0, 1.0);
    let mut out = [(0.0, 0.0); 2];
    for (k, sign) in [1.0, -1.0].into_iter().enumerate() {
        let t3 = sign * c3.acos();
        let t2 = y.atan2(x) - (a3 * t3.sin()).atan2(a2 + a3 * t3.cos());
        out[k] = (wrap(t2), t3);
    }
    Ok(out)
}

/// Round-trip check used by the solvers: drops candidates whose FK misses the target (a
/// numerical safety net, never expected to trigger).
pub(crate) fn verified(chain: &Chain, target: &Isometry3<f64>, q: &[f64]) -> bool {
    chain.fk(q).is_ok_and(|t| {
        (t.translation.vector - target.translation.vector).norm() < 1e-7
            && t.rotation.angle_to(&target.rotation) < 1e-7
    })
}

/// Every in-limit variant of the closed-form solutions `raw` whose FK reaches `target`,
/// without duplicates; with none, the most useful error (`last_err` from the branches, a
/// skipped singular posture, or the limits).
pub(crate) fn candidates(
    chain: &Chain,
    joints: &[protocol::robots::JointSpec],
    target: &Isometry3<f64>,
    raw: &[Vec<f64>],
    last_err: Option<IkError>,
) -> Result<Vec<Vec<f64>>, IkError> {
    if raw.is_empty() {
        return Err(
            last_err.unwrap_or_else(|| IkError::Unreachable("no branch reaches the pose".into()))
        );
    }
    let mut out: Vec<Vec<f64>> = Vec::new();
    for q in raw {
        // Variants 360 degrees apart have the same FK: verify the closed-form value once.
        if !verified(chain, target, q) {
            continue;
        }
        for v in expand(q, joints) {
            if !out
                .iter()
                .any(|c| c.iter().zip(&v).all(|(x, y)| (x - y).abs() < 1e-9))
            {
                out.push(v);
            }
        }
    }
    if out.is_empty() {
        // A skipped singular posture is the more useful explanation.
        return Err(match last_err {
            Some(e @ IkError::Singular(_)) => e,
            _ => IkError::OutOfLimits { found: raw.len() },
        });
    }
    Ok(out)
}
