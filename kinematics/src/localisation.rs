//! The twin's pose estimate of a mobile base: an extended Kalman filter over `(x, y, heading)`
//! that predicts with the wheel odometry of seed 001 eq. 6 ([`crate::diff_drive::integrate`])
//! and corrects with the robot's own absolute pose fixes (an AMCL- or motion-capture-like
//! localisation at a few hertz), so dead reckoning's drift is re-anchored instead of growing
//! without bound.
//!
//! The odometry's noise grows with what the base does: `sigma_v = k_v |v| dt` along the path
//! and `sigma_w = k_w |w| dt + k_vw |v| dt` in heading (skid-steer bases slip most in turns).
//! A fix's noise is the one the robot states with it.

use nalgebra::{Matrix3, Vector3};
use protocol::messages::telemetry::{Pose2D, PoseFix, Twist};

use crate::diff_drive::{integrate, wrap_angle};

/// The odometry's noise per unit of motion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OdometryNoise {
    /// Along-path standard deviation per metre travelled.
    pub k_v: f64,
    /// Heading standard deviation per radian turned.
    pub k_w: f64,
    /// Heading standard deviation per metre travelled.
    pub k_vw: f64,
}

impl Default for OdometryNoise {
    /// A skid-steer base on a hard floor: 2 % of the distance, 10 % of the turn, 0.02 rad
    /// per metre.
    fn default() -> Self {
        Self {
            k_v: 0.02,
            k_w: 0.10,
            k_vw: 0.02,
        }
    }
}

/// The filter: the estimate and its covariance.
#[derive(Debug, Clone, PartialEq)]
pub struct PoseFilter {
    pose: Pose2D,
    cov: Matrix3<f64>,
    noise: OdometryNoise,
}

impl PoseFilter {
    /// Starts at `pose` with standard deviations `sigma_xy_m` and `sigma_heading_rad`.
    #[must_use]
    pub fn new(
        pose: Pose2D,
        sigma_xy_m: f64,
        sigma_heading_rad: f64,
        noise: OdometryNoise,
    ) -> Self {
        Self {
            pose,
            cov: Matrix3::from_diagonal(&Vector3::new(
                sigma_xy_m.powi(2),
                sigma_xy_m.powi(2),
                sigma_heading_rad.powi(2),
            )),
            noise,
        }
    }

    /// Starts at a fix, with its uncertainty.
    #[must_use]
    pub fn at(fix: PoseFix, noise: OdometryNoise) -> Self {
        Self::new(fix.pose, fix.sigma_xy_m, fix.sigma_heading_rad, noise)
    }

    /// The estimate.
    #[must_use]
    pub fn pose(&self) -> Pose2D {
        self.pose
    }

    /// Standard deviations of the estimate: position (the larger axis), m, and heading, rad.
    #[must_use]
    pub fn sigma(&self) -> (f64, f64) {
        (
            self.cov[(0, 0)].max(self.cov[(1, 1)]).max(0.0).sqrt(),
            self.cov[(2, 2)].max(0.0).sqrt(),
        )
    }

    /// Moves the estimate by the odometry's `twist` over `dt` seconds.
    pub fn predict(&mut self, twist: Twist, dt: f64) {
        if dt.is_nan() || dt <= 0.0 {
            return;
        }
        // The heading at the middle of the step, as `integrate` uses it.
        let mid = self.pose.heading + 0.5 * twist.angular * dt;
        let (s, c) = mid.sin_cos();
        let ds = twist.linear * dt;
        let f = Matrix3::new(1.0, 0.0, -ds * s, 0.0, 1.0, ds * c, 0.0, 0.0, 1.0);
        // The noise of the step, in the body's path frame, mapped to the world.
        let n = self.noise;
        let sv = n.k_v * ds.abs();
        let sw = n.k_w * (twist.angular * dt).abs() + n.k_vw * ds.abs();
        let g = Matrix3::new(c, 0.0, 0.0, s, 0.0, 0.0, 0.0, 0.0, 1.0);
        let q = Matrix3::from_diagonal(&Vector3::new(sv * sv, 0.0, sw * sw));
        self.cov = f * self.cov * f.transpose() + g * q * g.transpose();
        self.pose = integrate(self.pose, twist, dt);
    }

    /// Corrects the estimate with an absolute fix; returns the innovation's position norm, m.
    pub fn correct(&mut self, fix: PoseFix) -> f64 {
        let r = Matrix3::from_diagonal(&Vector3::new(
            fix.sigma_xy_m.powi(2),
            fix.sigma_xy_m.powi(2),
            fix.sigma_heading_rad.powi(2),
        ));
        let innovation = Vector3::new(
            fix.pose.x - self.pose.x,
            fix.pose.y - self.pose.y,
            wrap_angle(fix.pose.heading - self.pose.heading),
        );
        let s = self.cov + r;
        let Some(s_inv) = s.try_inverse() else {
            return innovation.xy().norm();
        };
        let k = self.cov * s_inv;
        let dx = k * innovation;
        self.pose = Pose2D {
            x: self.pose.x + dx[0],
            y: self.pose.y + dx[1],
            heading: wrap_angle(self.pose.heading + dx[2]),
        };
        // Joseph form: the covariance stays symmetric and positive.
        let i_k = Matrix3::identity() - k;
        self.cov = i_k * self.cov * i_k.transpose() + k * r * k.transpose();
        innovation.xy().norm()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_distr::{Distribution, Normal};

    /// A base driving a circle whose odometry reads 3 % short and turns 5 % too little: dead
    /// reckoning drifts away, the filter with noisy fixes at 5 Hz stays near the truth.
    #[test]
    fn fixes_re_anchor_drifting_odometry() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(7);
        let (dt, fix_every) = (0.02, 10);
        let truth_twist = Twist {
            linear: 0.5,
            angular: 0.3,
        };
        let odo_twist = Twist {
            linear: 0.5 * 1.03,
            angular: 0.3 * 0.95,
        };
        let start = Pose2D::default();
        let (mut truth, mut dead) = (start, start);
        let mut filter = PoseFilter::new(start, 0.01, 0.01, OdometryNoise::default());
        let (nxy, nh) = (
            Normal::new(0.0, 0.02).unwrap_or_else(|e| panic!("{e}")),
            Normal::new(0.0, 0.01).unwrap_or_else(|e| panic!("{e}")),
        );
        let (mut worst_filter, mut worst_dead) = (0.0_f64, 0.0_f64);
        for i in 1..=10_000 {
            truth = integrate(truth, truth_twist, dt);
            dead = integrate(dead, odo_twist, dt);
            filter.predict(odo_twist, dt);
            if i % fix_every == 0 {
                let pose = Pose2D {
                    x: truth.x + nxy.sample(&mut rng),
                    y: truth.y + nxy.sample(&mut rng),
                    heading: wrap_angle(truth.heading + nh.sample(&mut rng)),
                };
                // A fix now and then is lost.
                if rng.random::<f64>() > 0.1 {
                    filter.correct(PoseFix {
                        pose,
                        sigma_xy_m: 0.02,
                        sigma_heading_rad: 0.01,
                    });
                }
            }
            let p = filter.pose();
            if i > 500 {
                worst_filter = worst_filter.max((p.x - truth.x).hypot(p.y - truth.y));
            }
            worst_dead = worst_dead.max((dead.x - truth.x).hypot(dead.y - truth.y));
        }
        assert!(worst_dead > 1.0, "the odometry drifts: {worst_dead}");
        assert!(
            worst_filter < 0.08,
            "the filter stays anchored: {worst_filter}"
        );
        let (sxy, sh) = filter.sigma();
        assert!(sxy < 0.03 && sh < 0.02, "{sxy} {sh}");
    }

    #[test]
    fn a_fix_across_the_heading_wrap_takes_the_short_way() {
        let mut f = PoseFilter::new(
            Pose2D {
                x: 0.0,
                y: 0.0,
                heading: 3.1,
            },
            0.1,
            0.1,
            OdometryNoise::default(),
        );
        f.correct(PoseFix {
            pose: Pose2D {
                x: 0.0,
                y: 0.0,
                heading: -3.1,
            },
            sigma_xy_m: 0.1,
            sigma_heading_rad: 0.1,
        });
        // Halfway between 3.1 and -3.1 the short way is pi, not 0.
        assert!(f.pose().heading.abs() > 3.0, "{}", f.pose().heading);
    }
}
