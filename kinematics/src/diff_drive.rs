//! Differential (skid) drive kinematics of the jackal, seed 001 eq. 6:
//! `v = r/2 (wL + wR)`, `omega = r/H (wR - wL)`, no slip, no lateral drift.

use protocol::messages::telemetry::{Pose2D, Twist};
use protocol::robots::MobileBaseSpec;
use protocol::RobotKind;

/// A differential drive.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DiffDrive {
    /// Wheel radius `r`, m.
    pub wheel_radius_m: f64,
    /// Track `H` (distance between the left and right wheels), m.
    pub track_m: f64,
    /// Wheel speed limit, rad/s (from the wheel joints' velocity limit).
    pub max_wheel_speed_rad_s: f64,
}

impl DiffDrive {
    /// The jackal's drive, from its description.
    #[must_use]
    pub fn jackal() -> Self {
        let d = RobotKind::Jackal.description();
        let base = d.mobile_base.as_ref().unwrap_or_else(|| {
            unreachable!("the jackal description has a mobile base (tested in protocol)")
        });
        let max = d
            .joints
            .iter()
            .map(|j| j.max_velocity)
            .fold(f64::INFINITY, f64::min);
        Self::new(base, max)
    }

    /// A drive of a base with a wheel speed limit.
    #[must_use]
    pub fn new(base: &MobileBaseSpec, max_wheel_speed_rad_s: f64) -> Self {
        Self {
            wheel_radius_m: base.wheel_radius_m,
            track_m: base.track_m,
            max_wheel_speed_rad_s,
        }
    }

    /// Body twist of wheel speeds (left, right), rad/s.
    #[must_use]
    pub fn forward(&self, left: f64, right: f64) -> Twist {
        Twist {
            linear: self.wheel_radius_m / 2.0 * (left + right),
            angular: self.wheel_radius_m / self.track_m * (right - left),
        }
    }

    /// Wheel speeds (left, right), rad/s, of a body twist.
    ///
    /// # Example
    /// ```
    /// let d = kinematics::diff_drive::DiffDrive::jackal();
    /// let (l, r) = d.inverse(protocol::messages::telemetry::Twist { linear: 0.5, angular: 0.2 });
    /// let back = d.forward(l, r);
    /// assert!((back.linear - 0.5).abs() < 1e-12 && (back.angular - 0.2).abs() < 1e-12);
    /// ```
    #[must_use]
    pub fn inverse(&self, twist: Twist) -> (f64, f64) {
        let half = twist.angular * self.track_m / 2.0;
        (
            (twist.linear - half) / self.wheel_radius_m,
            (twist.linear + half) / self.wheel_radius_m,
        )
    }

    /// Wheel speeds of a twist, both scaled down by the same factor when one would exceed the
    /// wheel speed limit (the path's curvature is kept); returns (left, right, factor <= 1).
    #[must_use]
    pub fn inverse_limited(&self, twist: Twist) -> (f64, f64, f64) {
        let (l, r) = self.inverse(twist);
        let peak = l.abs().max(r.abs());
        let k = if peak > self.max_wheel_speed_rad_s {
            self.max_wheel_speed_rad_s / peak
        } else {
            1.0
        };
        (l * k, r * k, k)
    }
}

/// Wraps an angle into (-pi, pi].
#[must_use]
pub fn wrap_angle(a: f64) -> f64 {
    crate::ik::wrap(a)
}

/// Odometry: the pose after moving with a constant `twist` for `dt` seconds (exact arc).
///
/// # Example
/// ```
/// use protocol::messages::telemetry::{Pose2D, Twist};
/// let quarter = kinematics::diff_drive::integrate(
///     Pose2D::default(),
///     Twist { linear: std::f64::consts::FRAC_PI_2, angular: std::f64::consts::FRAC_PI_2 },
///     1.0,
/// );
/// // A quarter circle of radius 1: from (0, 0) heading +x to (1, 1) heading +y.
/// assert!((quarter.x - 1.0).abs() < 1e-12 && (quarter.y - 1.0).abs() < 1e-12);
/// ```
#[must_use]
pub fn integrate(pose: Pose2D, twist: Twist, dt: f64) -> Pose2D {
    let dh = twist.angular * dt;
    let (x, y) = if dh.abs() < 1e-9 {
        let h = pose.heading + dh / 2.0;
        (
            pose.x + twist.linear * dt * h.cos(),
            pose.y + twist.linear * dt * h.sin(),
        )
    } else {
        let radius = twist.linear / twist.angular;
        (
            pose.x + radius * ((pose.heading + dh).sin() - pose.heading.sin()),
            pose.y - radius * ((pose.heading + dh).cos() - pose.heading.cos()),
        )
    };
    Pose2D {
        x,
        y,
        heading: wrap_angle(pose.heading + dh),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn forward_inverse_and_limits() {
        let d = DiffDrive::jackal();
        let (l, r) = d.inverse(Twist {
            linear: 0.0,
            angular: 1.0,
        });
        assert!((l + r).abs() < 1e-12 && r > 0.0, "turns on the spot");
        // 2 m/s is the jackal's top speed: 2 / 0.098 = 20.4 rad/s.
        let (l, r, k) = d.inverse_limited(Twist {
            linear: 2.0,
            angular: 1.0,
        });
        assert!(k < 1.0 && l.abs().max(r.abs()) <= d.max_wheel_speed_rad_s + 1e-12);
        let t = d.forward(l, r);
        assert!((t.angular / t.linear - 0.5).abs() < 1e-12, "curvature kept");
    }

    #[test]
    fn integration_of_small_steps_matches_one_big_arc() {
        let tw = Twist {
            linear: 0.5,
            angular: 0.3,
        };
        let mut p = Pose2D::default();
        for _ in 0..1000 {
            p = integrate(p, tw, 0.01);
        }
        let q = integrate(Pose2D::default(), tw, 10.0);
        assert!((p.x - q.x).abs() < 1e-9 && (p.y - q.y).abs() < 1e-9);
    }
}
