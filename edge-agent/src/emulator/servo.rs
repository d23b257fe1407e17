//! Joint servo emulation: each joint tracks a reference with a first-order lag, within its
//! velocity and acceleration limits; the measurement adds Gaussian noise.

use protocol::robots::{JointSpec, JointType};
use rand::Rng;
use rand_distr::{Distribution, Normal};

/// Imperfections of the emulated servos.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ServoParams {
    /// Time constant of the position loop, s (how far the joint lags the reference).
    pub lag_s: f64,
    /// Standard deviation of the measured position, rad (m for prismatic joints).
    pub position_noise: f64,
    /// Standard deviation of the measured velocity, rad/s (m/s).
    pub velocity_noise: f64,
}

impl Default for ServoParams {
    fn default() -> Self {
        Self {
            lag_s: 0.04,
            position_noise: 2.0e-5,
            velocity_noise: 1.0e-5,
        }
    }
}

/// True state of one joint.
#[derive(Debug, Clone)]
struct Joint {
    spec: JointSpec,
    q: f64,
    v: f64,
    a: f64,
}

/// The servos of all joints of a robot.
#[derive(Debug, Clone)]
pub struct ArmServo {
    joints: Vec<Joint>,
    params: ServoParams,
}

/// One measurement of all joints.
#[derive(Debug, Clone, PartialEq)]
pub struct JointMeasurement {
    /// Positions.
    pub position: Vec<f64>,
    /// Velocities.
    pub velocity: Vec<f64>,
    /// Efforts.
    pub effort: Vec<f64>,
}

impl ArmServo {
    /// Servos at the given start positions.
    #[must_use]
    pub fn new(specs: &[JointSpec], start: &[f64], params: ServoParams) -> Self {
        let joints = specs
            .iter()
            .zip(start)
            .map(|(spec, &q)| Joint {
                spec: spec.clone(),
                q: spec.clamp(q),
                v: 0.0,
                a: 0.0,
            })
            .collect();
        Self { joints, params }
    }

    /// Number of joints.
    #[must_use]
    pub fn len(&self) -> usize {
        self.joints.len()
    }

    /// True if there are no joints.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.joints.is_empty()
    }

    /// True positions (no noise).
    #[must_use]
    pub fn positions(&self) -> Vec<f64> {
        self.joints.iter().map(|j| j.q).collect()
    }

    /// True velocities (no noise).
    #[must_use]
    pub fn velocities(&self) -> Vec<f64> {
        self.joints.iter().map(|j| j.v).collect()
    }

    /// Advances every joint by `dt` towards `reference` with feed-forward `reference_velocity`.
    ///
    /// The commanded velocity is `v_ref + (r - q) / lag`, clamped to the joint's velocity
    /// limit and reached within its acceleration limit; positions stay within limits.
    pub fn step(&mut self, reference: &[f64], reference_velocity: &[f64], dt: f64) {
        let lag = self.params.lag_s.max(dt);
        for (j, (&r, &vr)) in self
            .joints
            .iter_mut()
            .zip(reference.iter().zip(reference_velocity))
        {
            let vmax = j.spec.max_velocity;
            let amax = j.spec.max_acceleration;
            // Track the reference, but never ask for more speed than can be shed before
            // reaching it (v^2 = 2 a d), so the joint does not overshoot its goal.
            let err = r - j.q;
            // 80 % of the deceleration limit leaves margin for the discrete time step.
            let brake = (1.6 * amax * err.abs()).sqrt();
            let mut v_cmd = vr + err / lag;
            v_cmd = v_cmd.clamp(-brake.max(vr.abs()), brake.max(vr.abs()));
            v_cmd = v_cmd.clamp(-vmax, vmax);
            let dv = (v_cmd - j.v).clamp(-amax * dt, amax * dt);
            let v_new = j.v + dv;
            let mut q_new = j.q + 0.5 * (j.v + v_new) * dt;
            let mut v_final = v_new;
            if j.spec.joint_type != JointType::Continuous {
                if q_new <= j.spec.lower || q_new >= j.spec.upper {
                    v_final = 0.0;
                }
                q_new = j.spec.clamp(q_new);
            }
            j.a = (v_final - j.v) / dt;
            j.v = v_final;
            j.q = q_new;
        }
    }

    /// Stops every joint where it is (e-stop: the brakes hold).
    pub fn halt(&mut self) {
        for j in &mut self.joints {
            j.v = 0.0;
            j.a = 0.0;
        }
    }

    /// Overrides the true wheel velocities (mobile robots, whose joints are driven by the
    /// drive emulator) and integrates their positions.
    pub fn set_velocities(&mut self, velocities: &[f64], dt: f64) {
        for (j, &v) in self.joints.iter_mut().zip(velocities) {
            j.a = (v - j.v) / dt;
            j.q += 0.5 * (j.v + v) * dt;
            j.v = v;
        }
    }

    /// A noisy measurement of every joint.
    pub fn measure(&self, rng: &mut impl Rng) -> JointMeasurement {
        let pn = Normal::new(0.0, self.params.position_noise.max(0.0)).ok();
        let vn = Normal::new(0.0, self.params.velocity_noise.max(0.0)).ok();
        let mut noise = |d: Option<Normal<f64>>| d.map_or(0.0, |d| d.sample(rng));
        let mut m = JointMeasurement {
            position: Vec::with_capacity(self.joints.len()),
            velocity: Vec::with_capacity(self.joints.len()),
            effort: Vec::with_capacity(self.joints.len()),
        };
        for j in &self.joints {
            m.position.push(j.q + noise(pn));
            m.velocity.push(j.v + noise(vn));
            // Effort of a geared servo: inertia, viscous and Coulomb friction.
            let inertia = if j.spec.joint_type == JointType::Prismatic {
                40.0
            } else {
                0.5
            };
            let coulomb = if j.v.abs() > 1e-6 {
                0.2 * j.v.signum()
            } else {
                0.0
            };
            m.effort.push(inertia * j.a + 0.8 * j.v + coulomb);
        }
        m
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use protocol::RobotKind;

    #[test]
    fn reaches_a_step_goal_within_limits_and_settles() {
        let d = RobotKind::Jetcobot.description();
        let mut s = ArmServo::new(&d.joints, &d.home(), ServoParams::default());
        let goal = vec![0.5, -0.3, 0.8, 0.1, -0.2, 1.0];
        let zeros = vec![0.0; 6];
        let dt = 0.002;
        let mut vmax_seen: f64 = 0.0;
        for _ in 0..2000 {
            s.step(&goal, &zeros, dt);
            for v in s.velocities() {
                vmax_seen = vmax_seen.max(v.abs());
            }
        }
        for (q, g) in s.positions().iter().zip(&goal) {
            assert!((q - g).abs() < 1e-6, "{q} vs {g}");
        }
        assert!(vmax_seen <= d.joints[0].max_velocity + 1e-9);
    }

    #[test]
    fn never_overshoots() {
        let d = RobotKind::Wiring7.description();
        let mut s = ArmServo::new(&d.joints, &d.home(), ServoParams::default());
        let mut goal = d.home();
        goal[0] = 2.0;
        let zeros = vec![0.0; 7];
        for _ in 0..5000 {
            s.step(&goal, &zeros, 0.002);
            assert!(s.positions()[0] <= 2.0 + 1e-3);
        }
    }

    #[test]
    fn halt_stops_at_once() {
        let d = RobotKind::Jetcobot.description();
        let mut s = ArmServo::new(&d.joints, &d.home(), ServoParams::default());
        let goal = vec![1.0; 6];
        for _ in 0..20 {
            s.step(&goal, &[0.0; 6], 0.01);
        }
        assert!(s.velocities()[0] > 0.1);
        s.halt();
        assert!(s.velocities().iter().all(|v| *v == 0.0));
    }
}
