//! Joint servo emulation: the shared servo model (`kinematics::servo`) run with the robot's
//! true parameters, plus Gaussian measurement noise and the joints' efforts.

use kinematics::servo::{ServoArm, ServoModel};
use protocol::robots::{JointSpec, JointType};
use rand::Rng;
use rand_distr::{Distribution, Normal};

/// Imperfections of the emulated servos: the model's true parameters (hidden from the twin,
/// which estimates them) and the measurement noise.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ServoParams {
    /// The true servo behaviour: position-loop lag, velocity feed-forward, dead time.
    pub model: ServoModel,
    /// Standard deviation of the measured position, rad (m for prismatic joints).
    pub position_noise: f64,
    /// Standard deviation of the measured velocity, rad/s (m/s).
    pub velocity_noise: f64,
}

impl Default for ServoParams {
    fn default() -> Self {
        Self {
            // A real geared servo: it trails a moving reference (70 % feed-forward) and acts
            // 8 ms late; the twin starts from the ideal model and learns these.
            model: ServoModel {
                lag_s: 0.04,
                feedforward: 0.7,
                dead_time_s: 0.008,
            },
            position_noise: 2.0e-5,
            velocity_noise: 1.0e-5,
        }
    }
}

/// The servos of all joints of a robot.
#[derive(Debug, Clone)]
pub struct ArmServo {
    arm: ServoArm,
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
        Self {
            arm: ServoArm::new(specs, start, params.model),
            params,
        }
    }

    /// Number of joints.
    #[must_use]
    pub fn len(&self) -> usize {
        self.arm.len()
    }

    /// True if there are no joints.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.arm.is_empty()
    }

    /// True positions (no noise).
    #[must_use]
    pub fn positions(&self) -> Vec<f64> {
        self.arm.positions()
    }

    /// True velocities (no noise).
    #[must_use]
    pub fn velocities(&self) -> Vec<f64> {
        self.arm.velocities()
    }

    /// The reference time the servo acts on at `t` s into a trajectory (its dead time).
    #[must_use]
    pub fn reference_time(&self, t: f64) -> f64 {
        self.arm.reference_time(t)
    }

    /// Advances every joint by `dt` towards `reference`.
    pub fn step(&mut self, reference: &[f64], reference_velocity: &[f64], dt: f64) {
        self.arm.step(reference, reference_velocity, dt);
    }

    /// Stops every joint where it is (e-stop: the brakes hold).
    pub fn halt(&mut self) {
        self.arm.halt();
    }

    /// Overrides the true wheel velocities (mobile robots, whose joints are driven by the
    /// drive emulator) and integrates their positions.
    pub fn set_velocities(&mut self, velocities: &[f64], dt: f64) {
        self.arm.set_velocities(velocities, dt);
    }

    /// A noisy measurement of every joint.
    pub fn measure(&self, rng: &mut impl Rng) -> JointMeasurement {
        let pn = Normal::new(0.0, self.params.position_noise.max(0.0)).ok();
        let vn = Normal::new(0.0, self.params.velocity_noise.max(0.0)).ok();
        let mut noise = |d: Option<Normal<f64>>| d.map_or(0.0, |d| d.sample(rng));
        let n = self.arm.len();
        let mut m = JointMeasurement {
            position: Vec::with_capacity(n),
            velocity: Vec::with_capacity(n),
            effort: Vec::with_capacity(n),
        };
        let (q, v, a) = (
            self.arm.positions(),
            self.arm.velocities(),
            self.arm.accelerations(),
        );
        for (i, spec) in self.arm.specs().enumerate() {
            let (qi, vi, ai) = (q[i], v[i], a[i]);
            m.position.push(qi + noise(pn));
            m.velocity.push(vi + noise(vn));
            // Effort of a geared servo: inertia, viscous and Coulomb friction.
            let inertia = if spec.joint_type == JointType::Prismatic {
                40.0
            } else {
                0.5
            };
            let coulomb = if vi.abs() > 1e-6 {
                0.2 * vi.signum()
            } else {
                0.0
            };
            m.effort.push(inertia * ai + 0.8 * vi + coulomb);
        }
        m
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use protocol::RobotKind;
    use rand::SeedableRng;

    #[test]
    fn measurements_are_the_true_state_plus_seeded_noise() {
        let d = RobotKind::Jetcobot.description();
        let mut s = ArmServo::new(&d.joints, &d.home(), ServoParams::default());
        for _ in 0..50 {
            s.step(&[0.5; 6], &[0.0; 6], 0.01);
        }
        let mut rng = rand::rngs::StdRng::seed_from_u64(1);
        let m = s.measure(&mut rng);
        for (mq, q) in m.position.iter().zip(s.positions()) {
            assert!((mq - q).abs() < 1e-3 && (mq - q).abs() > 0.0);
        }
        let mut rng = rand::rngs::StdRng::seed_from_u64(1);
        assert_eq!(s.measure(&mut rng), m, "seeded");
    }
}
