//! Numeric inverse kinematics for any [`SerialChain`]: damped least squares with an
//! error-dependent damping after Sugihara's Levenberg-Marquardt (`lambda = w E + lambda_bar`,
//! E the squared pose error; every step taken, none line-searched), joint limits by
//! projection (every iterate, so every answer, is within the limits), restarts from seeded
//! random configurations, and seed 000's choice among the distinct solutions found.
//!
//! **Deterministic**: the restarts come from a generator seeded at every call by
//! [`IkOptions::seed`] mixed with the target and the previous configuration, so the same
//! chain, target, previous configuration and options give the same answer (unless
//! [`Budget::time`] ends the search, which makes the answer depend on the machine's speed; it
//! is off by default). **No heap allocation per iteration**: joint vectors and the Jacobian
//! are fixed-capacity arrays of [`MAX_DOF`].
//!
//! One iteration: FK and Jacobian in one pass, the 6 x 6 system `(J J^T + lambda I) y = e`
//! (Cholesky), `dq = J^T y` (equal to `(J^T J + lambda I)^-1 J^T e` whatever the number of
//! joints), then `q + dq` clamped into the limits. A descent stops when the tip is within
//! both tolerances, when it stalls (the squared error not below half its best for
//! [`STALL_ITERATIONS`] iterations: a joint limit or a local minimum), or after
//! [`Budget::iterations`]. What was measured to choose this (monotone LM with accepted and
//! rejected steps, step caps and a null-space pull towards mid-range all did worse on the
//! Panda) is in `bench-results/ik-any-chain.md`.

use std::time::{Duration, Instant};

use nalgebra::{Isometry3, Matrix3, Matrix6, Vector3, Vector6};

use crate::serial::{Jacobian, JointKind, Rigid, SerialChain, MAX_DOF};

/// Default position tolerance, m.
pub const DEFAULT_POSITION_TOLERANCE_M: f64 = 1e-5;
/// Default orientation tolerance, rad.
pub const DEFAULT_ORIENTATION_TOLERANCE_RAD: f64 = 1e-4;
/// A descent whose error has not halved its best for this many iterations is abandoned.
pub const STALL_ITERATIONS: usize = 6;
/// Weight of the squared error in the damping, `lambda = DAMPING_PER_ERROR E + LAMBDA_BAR`
/// (Sugihara's is 1; on the Panda's benchmark poses 0.02 takes about 40 % fewer steps and
/// 20 % fewer restarts, 0.005 and 0 more: `bench-results/ik-any-chain.md`).
const DAMPING_PER_ERROR: f64 = 0.02;
/// The constant part of the damping, `lambda_bar` (Sugihara's `W_N` bias).
const LAMBDA_BAR: f64 = 1e-6;

/// How much work one IK call may do.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Budget {
    /// Descents in all: the first from the previous configuration, the others from seeded
    /// random configurations within the limits.
    pub attempts: usize,
    /// Iterations per descent.
    pub iterations: usize,
    /// Stop after this many distinct solutions (at least one). The default, 1, returns the
    /// first found: the descent from the previous configuration's when it converges (the
    /// continuation of the motion, about 5 us median on the Panda); more let seed 000's
    /// criterion choose (4: about 70 us, see `bench-results/ik-any-chain.md`).
    pub solutions: usize,
    /// Wall-clock limit, checked between descents (`None`: none; a limit makes the answer
    /// depend on the machine's speed).
    pub time: Option<Duration>,
}

impl Default for Budget {
    /// 100 descents of at most 100 iterations, the first solution, no time limit.
    fn default() -> Self {
        Self {
            attempts: 100,
            iterations: 100,
            solutions: 1,
            time: None,
        }
    }
}

/// Tolerances, budget and choice of the numeric IK.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IkOptions {
    /// Largest accepted distance of the tip from the target, m.
    pub position_tolerance_m: f64,
    /// Largest accepted angle between the tip's and the target's orientations, rad.
    pub orientation_tolerance_rad: f64,
    /// The work [`NumericIk::solve`] may do.
    pub budget: Budget,
    /// Seed of the restarts' generator.
    pub seed: u64,
    /// Weight of the distance to the previous configuration in the choice among solutions
    /// (seed 000's `gamma`, [`crate::ik::wiring7::GAMMA`] by default).
    pub gamma: f64,
    /// Two solutions are distinct when some joint differs by more than this (rad or m).
    pub distinct_tolerance: f64,
}

impl Default for IkOptions {
    fn default() -> Self {
        Self {
            position_tolerance_m: DEFAULT_POSITION_TOLERANCE_M,
            orientation_tolerance_rad: DEFAULT_ORIENTATION_TOLERANCE_RAD,
            budget: Budget::default(),
            seed: 0,
            gamma: crate::ik::wiring7::GAMMA,
            distinct_tolerance: 1e-3,
        }
    }
}

/// Why the numeric IK returns no configuration.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum NumericIkError {
    /// The previous configuration has the wrong number of joints.
    #[error("the previous configuration has {found} joints, the chain {expected}")]
    NearLength {
        /// The chain's joints.
        expected: usize,
        /// Values given.
        found: usize,
    },
    /// The target or the previous configuration has a NaN or infinite value.
    #[error("the target pose or the previous configuration is not finite")]
    NotFinite,
    /// No descent reached the target within the tolerances and the budget.
    #[error("no configuration within {position_tolerance_m} m and {orientation_tolerance_rad} rad of the target in {attempts} descents ({iterations} iterations); the closest was {best_position_m:.3e} m, {best_orientation_rad:.3e} rad away (unreachable within the limits, or the budget is too small)")]
    NotFound {
        /// Descents run.
        attempts: usize,
        /// Iterations run in all.
        iterations: usize,
        /// The position tolerance, m.
        position_tolerance_m: f64,
        /// The orientation tolerance, rad.
        orientation_tolerance_rad: f64,
        /// Distance of the closest iterate, m.
        best_position_m: f64,
        /// Angle of the closest iterate, rad.
        best_orientation_rad: f64,
    },
}

/// What one call did.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct IkStats {
    /// Descents run.
    pub attempts: usize,
    /// Steps taken in all (one FK and Jacobian evaluation each; a descent evaluates once more
    /// at its start).
    pub iterations: usize,
    /// Distinct solutions found.
    pub solutions: usize,
}

/// Numeric IK of a [`SerialChain`].
///
/// # Example
/// ```
/// use kinematics::ik::numeric::NumericIk;
/// use kinematics::serial::SerialChain;
/// let robot = urdf_rs::read_from_string(protocol::RobotKind::Ur5.urdf()).unwrap();
/// let ik = NumericIk::new(SerialChain::new(&robot, "world", "tool0").unwrap());
/// let q = [0.3, -1.2, 1.1, -0.8, 0.6, 1.1];
/// let target = ik.chain().fk(&q);
/// let answer = ik.solve(&target, &[0.0; 6]).unwrap();
/// let reached = ik.chain().fk(&answer);
/// assert!((reached.translation.vector - target.translation.vector).norm() <= 1e-5);
/// assert!(ik.chain().within_limits(&answer));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct NumericIk {
    chain: SerialChain,
    options: IkOptions,
}

/// A joint vector of fixed capacity.
type Joints = [f64; MAX_DOF];

/// How one descent ended.
#[derive(Debug, Clone, Copy)]
struct Descent {
    converged: bool,
    iterations: usize,
    position_m: f64,
    orientation_rad: f64,
}

impl NumericIk {
    /// The IK of `chain` with the default options.
    #[must_use]
    pub fn new(chain: SerialChain) -> Self {
        Self {
            chain,
            options: IkOptions::default(),
        }
    }

    /// The same IK with `options`.
    #[must_use]
    pub fn with_options(mut self, options: IkOptions) -> Self {
        self.options = options;
        self
    }

    /// The chain.
    #[must_use]
    pub fn chain(&self) -> &SerialChain {
        &self.chain
    }

    /// The options.
    #[must_use]
    pub fn options(&self) -> &IkOptions {
        &self.options
    }

    /// A configuration within the limits whose tip is within the tolerances of `target`
    /// (base frame), searched from `near` (the previous configuration, clamped into the
    /// limits) first, then from seeded random configurations, until [`IkOptions::budget`]
    /// has [`Budget::solutions`] distinct solutions or is spent; among those, seed 000's
    /// choice: the least `kappa(J(q)) + gamma ||q - near||` (for a redundant arm, this
    /// resolves the redundancy; with the default budget of one solution, the descent from
    /// `near` resolves it). Joints with more than a turn of range take the variant nearest
    /// to `near`.
    ///
    /// # Errors
    /// [`NumericIkError::NearLength`], [`NumericIkError::NotFinite`], or
    /// [`NumericIkError::NotFound`] with the closest miss.
    pub fn solve(&self, target: &Isometry3<f64>, near: &[f64]) -> Result<Vec<f64>, NumericIkError> {
        self.solve_with_stats(target, near).0
    }

    /// [`NumericIk::solve`] and what it did.
    pub fn solve_with_stats(
        &self,
        target: &Isometry3<f64>,
        near: &[f64],
    ) -> (Result<Vec<f64>, NumericIkError>, IkStats) {
        let mut stats = IkStats::default();
        let found = match self.search(target, near, &self.options.budget, &mut stats) {
            Ok(found) => found,
            Err(e) => return (Err(e), stats),
        };
        let pick = if found.len() > 1 {
            self.choose(&found, near).unwrap_or(0)
        } else {
            0
        };
        let mut found = found;
        (Ok(found.swap_remove(pick)), stats)
    }

    /// Every distinct solution found within `budget` (the first from `near`), in the order
    /// found.
    ///
    /// # Errors
    /// As [`NumericIk::solve`]: none found is [`NumericIkError::NotFound`].
    pub fn solutions(
        &self,
        target: &Isometry3<f64>,
        near: &[f64],
        budget: &Budget,
    ) -> Result<Vec<Vec<f64>>, NumericIkError> {
        self.search(target, near, budget, &mut IkStats::default())
    }

    /// Seed 000's cost of the solution `q` for the previous configuration `near`:
    /// `kappa(J(q)) + gamma ||q - near||` (`kappa` the Jacobian's condition number, `1e12` at a
    /// singularity), the rule of [`crate::ik::choose`] (which takes a D-H chain) on this
    /// chain's Jacobian.
    #[must_use]
    pub fn cost(&self, q: &[f64], near: &[f64]) -> f64 {
        let kappa = crate::jacobian::condition_number(&self.chain.jacobian(q).to_dmatrix());
        let kappa = if kappa.is_finite() { kappa } else { 1e12 };
        let dist = q
            .iter()
            .zip(near)
            .map(|(a, b)| (a - b) * (a - b))
            .sum::<f64>()
            .sqrt();
        // A tiny weight on the distance breaks ties when gamma is 0 (as `ik::choose`).
        kappa + self.options.gamma.max(1e-9) * dist
    }

    /// The index of the least [`NumericIk::cost`] among `candidates` (`None` for none): the
    /// choice [`NumericIk::solve`] makes, for callers that keep every solution of
    /// [`NumericIk::solutions`] (one search instead of two).
    #[must_use]
    pub fn choose(&self, candidates: &[Vec<f64>], near: &[f64]) -> Option<usize> {
        let mut best: Option<(usize, f64)> = None;
        for (i, q) in candidates.iter().enumerate() {
            let cost = self.cost(q, near);
            if best.is_none_or(|(_, c)| cost < c) {
                best = Some((i, cost));
            }
        }
        best.map(|(i, _)| i)
    }

    fn search(
        &self,
        target: &Isometry3<f64>,
        near: &[f64],
        budget: &Budget,
        stats: &mut IkStats,
    ) -> Result<Vec<Vec<f64>>, NumericIkError> {
        let n = self.chain.dof();
        if near.len() != n {
            return Err(NumericIkError::NearLength {
                expected: n,
                found: near.len(),
            });
        }
        if !near.iter().all(|v| v.is_finite())
            || !target.translation.vector.iter().all(|v| v.is_finite())
            || !target.rotation.coords.iter().all(|v| v.is_finite())
        {
            return Err(NumericIkError::NotFinite);
        }
        let goal = Rigid {
            r: target.rotation.to_rotation_matrix().into_inner(),
            t: target.translation.vector,
        };
        let start = Instant::now();
        let mut rng = restart_generator(self.options.seed, target, near);
        let mut found: Vec<Vec<f64>> = Vec::new();
        let (mut best_p, mut best_r) = (f64::INFINITY, f64::INFINITY);
        let mut q: Joints = [0.0; MAX_DOF];
        for attempt in 0..budget.attempts {
            if attempt == 0 {
                q[..n].copy_from_slice(near);
                self.chain.clamp(&mut q[..n]);
            } else {
                if budget.time.is_some_and(|t| start.elapsed() >= t) {
                    break;
                }
                self.random(&mut rng, &mut q);
            }
            let d = self.descend(&goal, &mut q, budget.iterations);
            stats.attempts += 1;
            stats.iterations += d.iterations;
            if d.converged {
                let sol = self.nearest_variant(&q[..n], near);
                if !found.iter().any(|f| {
                    f.iter()
                        .zip(&sol)
                        .all(|(a, b)| (a - b).abs() <= self.options.distinct_tolerance)
                }) {
                    found.push(sol);
                    if found.len() >= budget.solutions {
                        break;
                    }
                }
            } else if d.position_m + d.orientation_rad < best_p + best_r {
                (best_p, best_r) = (d.position_m, d.orientation_rad);
            }
        }
        stats.solutions = found.len();
        if found.is_empty() {
            return Err(NumericIkError::NotFound {
                attempts: stats.attempts,
                iterations: stats.iterations,
                position_tolerance_m: self.options.position_tolerance_m,
                orientation_tolerance_rad: self.options.orientation_tolerance_rad,
                best_position_m: best_p,
                best_orientation_rad: best_r,
            });
        }
        Ok(found)
    }

    /// A uniformly random configuration within the limits (unbounded joints within a turn or
    /// a metre of zero).
    fn random(&self, rng: &mut SplitMix64, q: &mut Joints) {
        for (v, j) in q.iter_mut().zip(self.chain.joints()) {
            let span = match j.kind {
                JointKind::Prismatic => 1.0,
                JointKind::Revolute | JointKind::Continuous => std::f64::consts::PI,
            };
            let (lo, hi) = (j.lower.max(-span), j.upper.min(span));
            *v = lo + (hi - lo).max(0.0) * rng.unit();
        }
    }

    /// `q` with every revolute joint moved by whole turns to the value within its limits
    /// nearest to `near` (the same tip pose).
    fn nearest_variant(&self, q: &[f64], near: &[f64]) -> Vec<f64> {
        use std::f64::consts::TAU;
        q.iter()
            .zip(near)
            .zip(self.chain.joints())
            .map(|((&v, &p), j)| {
                if j.kind == JointKind::Prismatic {
                    return v;
                }
                let turns = ((p - v) / TAU).round();
                let mut best = v;
                for k in [turns - 1.0, turns, turns + 1.0] {
                    let w = v + k * TAU;
                    if (j.lower..=j.upper).contains(&w) && (w - p).abs() < (best - p).abs() {
                        best = w;
                    }
                }
                best
            })
            .collect()
    }

    /// One damped least-squares descent from `q` (within the limits), in place.
    fn descend(&self, goal: &Rigid, q: &mut Joints, iterations: usize) -> Descent {
        let n = self.chain.dof();
        let limits = self.chain.limits();
        let (tol_p, tol_r) = (
            self.options.position_tolerance_m,
            self.options.orientation_tolerance_rad,
        );
        let mut jac = Jacobian::zeros(n);
        let mut best = f64::INFINITY;
        let mut since_best = 0;
        let mut descent = Descent {
            converged: false,
            iterations: 0,
            position_m: f64::INFINITY,
            orientation_rad: f64::INFINITY,
        };
        for it in 0..=iterations {
            let tip = self.chain.fk_jacobian_into(&q[..n], &mut jac);
            let dp = goal.t - tip.t;
            let dr = rotation_error(&goal.r, &tip.r);
            descent.iterations = it;
            descent.position_m = dp.norm();
            descent.orientation_rad = dr.norm();
            if descent.position_m <= tol_p && descent.orientation_rad <= tol_r {
                descent.converged = true;
                return descent;
            }
            if it == iterations {
                break;
            }
            let e = Vector6::new(dp.x, dp.y, dp.z, dr.x, dr.y, dr.z);
            let err2 = e.norm_squared();
            if err2 < 0.5 * best {
                best = err2;
                since_best = 0;
            } else {
                since_best += 1;
                if since_best >= STALL_ITERATIONS {
                    break;
                }
            }
            let j = jac.storage();
            let mut a = Matrix6::from_diagonal_element(DAMPING_PER_ERROR * err2 + LAMBDA_BAR);
            for c in 0..n {
                let col = j.column(c);
                a += col * col.transpose();
            }
            let Some(y) = solve_spd6(&a, &e) else {
                break;
            };
            for (c, (v, &(lo, hi))) in q.iter_mut().zip(limits).enumerate() {
                *v = (*v + j.column(c).dot(&y)).clamp(lo, hi);
            }
        }
        descent
    }
}

/// The restarts' generator for one call: `seed` mixed with the target and the previous
/// configuration (deterministic, and each target gets its own restarts rather than every call
/// the same few).
fn restart_generator(seed: u64, target: &Isometry3<f64>, near: &[f64]) -> SplitMix64 {
    let mut h = SplitMix64(seed);
    for v in target
        .translation
        .vector
        .iter()
        .chain(target.rotation.coords.iter())
        .chain(near)
    {
        h.0 ^= v.to_bits();
        h.next_u64();
    }
    SplitMix64(h.next_u64())
}

/// `a^-1 b` for a symmetric positive definite 6 x 6 `a` by Cholesky (a quarter of the time of
/// nalgebra's generic decomposition at this size); `None` if `a` is not positive definite.
// The textbook's index form reads better than iterator chains over the triangular factor.
#[allow(clippy::needless_range_loop)]
fn solve_spd6(a: &Matrix6<f64>, b: &Vector6<f64>) -> Option<Vector6<f64>> {
    let mut l = [[0.0f64; 6]; 6];
    let mut inv_diag = [0.0f64; 6];
    for i in 0..6 {
        for j in 0..=i {
            let mut s = a[(i, j)];
            for k in 0..j {
                s -= l[i][k] * l[j][k];
            }
            if i == j {
                if s <= 0.0 || !s.is_finite() {
                    return None;
                }
                let d = s.sqrt();
                l[i][i] = d;
                inv_diag[i] = 1.0 / d;
            } else {
                l[i][j] = s * inv_diag[j];
            }
        }
    }
    let mut y = [0.0f64; 6];
    for i in 0..6 {
        let mut s = b[i];
        for k in 0..i {
            s -= l[i][k] * y[k];
        }
        y[i] = s * inv_diag[i];
    }
    let mut x = [0.0f64; 6];
    for i in (0..6).rev() {
        let mut s = y[i];
        for k in i + 1..6 {
            s -= l[k][i] * x[k];
        }
        x[i] = s * inv_diag[i];
    }
    Some(Vector6::from(x))
}

/// The rotation vector `w` (base frame) with `exp(w) r = goal`: `log(goal r^T)`.
fn rotation_error(goal: &Matrix3<f64>, r: &Matrix3<f64>) -> Vector3<f64> {
    let m = goal * r.transpose();
    // 2 sin(theta) axis, and cos(theta).
    let v = Vector3::new(
        m[(2, 1)] - m[(1, 2)],
        m[(0, 2)] - m[(2, 0)],
        m[(1, 0)] - m[(0, 1)],
    );
    let cos = ((m.trace() - 1.0) * 0.5).clamp(-1.0, 1.0);
    let sin2 = v.norm();
    if cos > -0.9 {
        let theta = (0.5 * sin2).atan2(cos);
        if sin2 < 1e-12 {
            return v * 0.5;
        }
        return v * (theta / sin2);
    }
    // Near a half turn the skew part vanishes: the axis from the symmetric part,
    // (m + m^T) / 2 - cos I = (1 - cos) a a^T, its largest column.
    let s = (m + m.transpose()) * 0.5 - Matrix3::from_diagonal_element(cos);
    let k = (0..3)
        .max_by(|&a, &b| s[(a, a)].total_cmp(&s[(b, b)]))
        .unwrap_or(0);
    let mut axis = s.column(k).into_owned();
    let norm = axis.norm();
    if norm < 1e-300 {
        return Vector3::zeros();
    }
    axis /= norm;
    if axis.dot(&v) < 0.0 {
        axis = -axis;
    }
    axis * (0.5 * sin2).atan2(cos)
}

/// Sebastiano Vigna's `SplitMix64`: a small, seedable, portable generator (the same sequence on
/// every platform and crate version, which determinism needs).
#[derive(Debug, Clone)]
struct SplitMix64(u64);

impl SplitMix64 {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Rotation3, UnitQuaternion};

    #[test]
    fn rotation_error_is_the_log_map_everywhere() {
        let mut rng = SplitMix64(5);
        for k in 0..2000 {
            let axis =
                Vector3::new(rng.unit() - 0.5, rng.unit() - 0.5, rng.unit() - 0.5).normalize();
            // Angles up to and at a half turn, and tiny ones.
            let angle = match k % 4 {
                0 => std::f64::consts::PI - 1e-9 * rng.unit(),
                1 => 1e-9 * rng.unit(),
                _ => std::f64::consts::PI * rng.unit(),
            };
            let r = Rotation3::from_euler_angles(rng.unit(), rng.unit(), rng.unit());
            let goal = Rotation3::from_scaled_axis(axis * angle) * r;
            let w = rotation_error(goal.matrix(), r.matrix());
            let back = Rotation3::from_scaled_axis(w) * r;
            // (Matrices compared: nalgebra's angle of a near-identity rotation, an acos, is
            // only good to about 1e-8.)
            assert!(
                (back.matrix() - goal.matrix()).norm() < 1e-9,
                "{k}: {angle}"
            );
            assert!((w.norm() - angle).abs() < 1e-7, "{k}: {angle}");
        }
        let q = UnitQuaternion::identity().to_rotation_matrix();
        assert_eq!(rotation_error(q.matrix(), q.matrix()), Vector3::zeros());
    }

    #[test]
    fn the_6x6_cholesky_solves_like_nalgebras() {
        let mut rng = SplitMix64(3);
        for _ in 0..200 {
            let m = nalgebra::Matrix6x5::from_fn(|_, _| rng.unit() - 0.5);
            let a = m * m.transpose() + Matrix6::identity() * (1e-6 + rng.unit());
            let b = Vector6::from_fn(|_, _| rng.unit() - 0.5);
            let ours = solve_spd6(&a, &b).unwrap();
            let theirs = a.cholesky().unwrap().solve(&b);
            assert!((ours - theirs).norm() < 1e-9 * theirs.norm().max(1.0));
        }
        assert!(solve_spd6(&Matrix6::zeros(), &Vector6::zeros()).is_none());
        assert!(solve_spd6(&(-Matrix6::identity()), &Vector6::zeros()).is_none());
    }

    #[test]
    fn splitmix_is_uniform_enough_and_repeatable() {
        let mut a = SplitMix64(1);
        let mut b = SplitMix64(1);
        // The first output of seed 1 is the reference implementation's.
        assert_eq!(SplitMix64(1).next_u64(), 0x910a_2dec_8902_5cc1);
        let mean = (0..100_000).map(|_| a.unit()).sum::<f64>() / 100_000.0;
        assert!((mean - 0.5).abs() < 0.005, "{mean}");
        let mut a = SplitMix64(1);
        assert!((0..100).all(|_| a.next_u64() == b.next_u64()));
    }
}
