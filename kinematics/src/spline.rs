//! The cubic Hermite segment every timed trajectory is made of. The planner checks and times
//! this spline and the edge agent's servo reference samples it: one definition for both.

/// Position and velocity at `s` in `[0, 1]` of the cubic Hermite segment of duration `h`
/// (s) from `p0` with velocity `v0` to `p1` with velocity `v1`.
///
/// # Example
/// ```
/// let (p, v) = kinematics::spline::hermite(0.0, 1.0, 0.0, 0.0, 2.0, 0.5);
/// assert!((p - 0.5).abs() < 1e-12 && (v - 0.75).abs() < 1e-12);
/// ```
#[must_use]
pub fn hermite(p0: f64, p1: f64, v0: f64, v1: f64, h: f64, s: f64) -> (f64, f64) {
    let (s2, s3) = (s * s, s * s * s);
    let position = (2.0 * s3 - 3.0 * s2 + 1.0) * p0
        + (s3 - 2.0 * s2 + s) * h * v0
        + (-2.0 * s3 + 3.0 * s2) * p1
        + (s3 - s2) * h * v1;
    let velocity = (6.0 * s2 - 6.0 * s) / h * p0
        + (3.0 * s2 - 4.0 * s + 1.0) * v0
        + (-6.0 * s2 + 6.0 * s) / h * p1
        + (3.0 * s2 - 2.0 * s) * v1;
    (position, velocity)
}
