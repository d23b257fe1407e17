//! Joint servo emulation: a geared joint driven by a position loop, simulated at 1 kHz, with
//! the physics the twin's first-order servo model (`kinematics::servo`) leaves out, so that
//! the twin's estimate of it is an approximation, never the emulator's own equations:
//!
//! * a second-order response: a PID position loop (bandwidth `bandwidth_hz`, damping
//!   `damping`) with velocity feed-forward drives the joint's inertia, acting `dead_time_s`
//!   late on the reference;
//! * a current (torque) limit: the loop's output saturates at `torque_margin` times the
//!   joint's acceleration limit;
//! * viscous friction, Coulomb friction and stiction: a joint at rest stays put until the
//!   drive overcomes the static friction, so small corrections stall and then jump;
//! * backlash: the link follows the motor through a dead band of `backlash_rad` (m for the
//!   rail), so a reversal first takes up the play.
//!
//! Units: the loop's torques are in the joint's acceleration units (rad/s², m/s² for the rail:
//! torque over inertia). Positions and velocities are measured on the link, with Gaussian
//! noise; the effort is the drive torque times a nominal inertia.

use protocol::robots::{JointSpec, JointType};
use rand::Rng;
use rand_distr::{Distribution, Normal};

/// The physics step, s: the servo loop runs at 1 kHz whatever the control rate.
const PHYSICS_DT: f64 = 0.001;
/// Below this speed a joint counts as at rest (stiction holds it), rad/s or m/s.
const REST_SPEED: f64 = 1.0e-4;

/// The emulated servos' true physics (hidden from the twin, which estimates a first-order
/// model of it) and measurement noise.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ServoParams {
    /// Position-loop bandwidth (natural frequency), Hz.
    pub bandwidth_hz: f64,
    /// Position-loop damping ratio.
    pub damping: f64,
    /// Fraction of the reference velocity fed forward, 0..=1.
    pub feedforward: f64,
    /// Actuation dead time, s.
    pub dead_time_s: f64,
    /// The drive's torque limit as a multiple of the joint's acceleration limit.
    pub torque_margin: f64,
    /// Viscous friction, 1/s (deceleration per unit of speed).
    pub viscous_per_s: f64,
    /// Coulomb friction as a fraction of the joint's acceleration limit.
    pub coulomb_frac: f64,
    /// Static friction as a fraction of the joint's acceleration limit (at least Coulomb).
    pub stiction_frac: f64,
    /// Backlash of revolute joints' gears, rad.
    pub backlash_rad: f64,
    /// Backlash of prismatic joints' drives, m.
    pub backlash_m: f64,
    /// Standard deviation of the measured position, rad (m for prismatic joints).
    pub position_noise: f64,
    /// Standard deviation of the measured velocity, rad/s (m/s).
    pub velocity_noise: f64,
}

impl Default for ServoParams {
    fn default() -> Self {
        Self {
            // A geared servo with a moderately stiff loop that trails a moving reference and
            // acts 8 ms late; the twin starts from its ideal model and learns an approximation.
            bandwidth_hz: 4.0,
            damping: 0.9,
            feedforward: 0.7,
            dead_time_s: 0.008,
            torque_margin: 1.2,
            viscous_per_s: 2.0,
            coulomb_frac: 0.03,
            stiction_frac: 0.06,
            backlash_rad: 4.0e-4,
            backlash_m: 2.0e-5,
            position_noise: 2.0e-5,
            velocity_noise: 1.0e-5,
        }
    }
}

impl ServoParams {
    /// Checks the parameters, naming the edge agent's flag of a wrong one.
    ///
    /// # Errors
    /// A value out of its range.
    pub fn validate(&self) -> Result<(), String> {
        let positive = [
            ("--servo-bandwidth-hz", self.bandwidth_hz),
            ("servo damping", self.damping),
            ("servo torque margin", self.torque_margin),
        ];
        for (name, v) in positive {
            if v.is_nan() || v <= 0.0 {
                return Err(format!("{name} {v} must be positive"));
            }
        }
        if self.feedforward.is_nan() || !(0.0..=1.0).contains(&self.feedforward) {
            return Err(format!(
                "--servo-feedforward {} must be in [0, 1]",
                self.feedforward
            ));
        }
        let non_negative = [
            ("--servo-dead-time-s", self.dead_time_s),
            ("--servo-backlash-rad", self.backlash_rad),
            ("servo backlash (m)", self.backlash_m),
            ("servo viscous friction", self.viscous_per_s),
            ("servo Coulomb friction", self.coulomb_frac),
            ("servo stiction", self.stiction_frac),
            ("--position-noise", self.position_noise),
            ("servo velocity noise", self.velocity_noise),
        ];
        for (name, v) in non_negative {
            if v.is_nan() || v < 0.0 {
                return Err(format!("{name} {v} must not be negative"));
            }
        }
        Ok(())
    }
}

/// One joint: motor side, link side and the loop's integral.
#[derive(Debug, Clone)]
struct Joint {
    spec: JointSpec,
    /// Motor-side position and velocity (after the gear).
    qm: f64,
    vm: f64,
    /// Link position (behind the backlash) and its velocity over the last step.
    q: f64,
    v: f64,
    /// Link acceleration over the last step.
    a: f64,
    /// Drive torque of the last physics step (acceleration units).
    torque: f64,
    /// Integral of the position error, rad·s.
    integral: f64,
    /// The drive cannot move the joint (a stall fault).
    stalled: bool,
    /// The encoder's frozen reading, while its signal is lost (an encoder-loss fault).
    encoder_frozen: Option<f64>,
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

impl Joint {
    fn backlash(&self, p: &ServoParams) -> f64 {
        if self.spec.joint_type == JointType::Prismatic {
            p.backlash_m
        } else {
            p.backlash_rad
        }
    }

    /// One physics step towards `r` (moving at `vr`).
    fn physics(&mut self, r: f64, vr: f64, h: f64, p: &ServoParams) {
        let w = std::f64::consts::TAU * p.bandwidth_hz;
        let (kp, kd, ki) = (w * w, 2.0 * p.damping * w, w * w * w / 10.0);
        let amax = self.spec.max_acceleration;
        let (coulomb, stiction) = (
            p.coulomb_frac * amax,
            p.stiction_frac.max(p.coulomb_frac) * amax,
        );
        let limit = p.torque_margin * amax;
        let err = r - self.qm;
        // Integral action against friction, clamped (anti-windup) to what stiction needs.
        let i_max = 2.0 * stiction / ki;
        self.integral = (self.integral + err * h).clamp(-i_max, i_max);
        // PID on the motor position; the velocity term damps towards the fed-forward share
        // of the reference velocity, so a moving reference is trailed.
        let torque = (kp * err + kd * (p.feedforward * vr - self.vm) + ki * self.integral)
            .clamp(-limit, limit);
        self.torque = torque;
        let vm = if self.vm.abs() < REST_SPEED {
            0.0
        } else {
            self.vm
        };
        let acc = if vm == 0.0 {
            // At rest, static friction holds the joint until the drive overcomes it.
            if torque.abs() <= stiction {
                0.0
            } else {
                torque - coulomb * torque.signum()
            }
        } else {
            torque - p.viscous_per_s * vm - coulomb * vm.signum()
        };
        let mut vm_new = vm + acc * h;
        // Friction stops the joint; it does not reverse it.
        if vm != 0.0 && vm_new.signum() != vm.signum() && torque.abs() <= stiction {
            vm_new = 0.0;
        }
        let vmax = self.spec.max_velocity;
        vm_new = vm_new.clamp(-vmax, vmax);
        self.qm += 0.5 * (vm + vm_new) * h;
        self.vm = vm_new;
        if self.spec.joint_type != JointType::Continuous
            && (self.qm <= self.spec.lower || self.qm >= self.spec.upper)
        {
            self.qm = self.spec.clamp(self.qm);
            self.vm = 0.0;
        }
        // The link follows the motor through the backlash's dead band.
        let half = 0.5 * self.backlash(p);
        if self.qm - self.q > half {
            self.q = self.qm - half;
        } else if self.q - self.qm > half {
            self.q = self.qm + half;
        }
    }
}

impl ArmServo {
    /// Servos at rest at the given start positions (clamped into the limits).
    #[must_use]
    pub fn new(specs: &[JointSpec], start: &[f64], params: ServoParams) -> Self {
        let joints = specs
            .iter()
            .zip(start)
            .map(|(spec, &q0)| {
                let q = if spec.joint_type == JointType::Continuous {
                    q0
                } else {
                    spec.clamp(q0)
                };
                Joint {
                    spec: spec.clone(),
                    qm: q,
                    vm: 0.0,
                    q,
                    v: 0.0,
                    a: 0.0,
                    torque: 0.0,
                    integral: 0.0,
                    stalled: false,
                    encoder_frozen: None,
                }
            })
            .collect();
        Self { joints, params }
    }

    /// Sets or clears a fault of joint `i` (a stall: the drive cannot move it; an encoder
    /// loss: its reading freezes at its current position); false when there is no such joint.
    pub fn set_fault(
        &mut self,
        i: usize,
        fault: protocol::messages::command::JointFaultKind,
    ) -> bool {
        use protocol::messages::command::JointFaultKind;
        let Some(j) = self.joints.get_mut(i) else {
            return false;
        };
        match fault {
            JointFaultKind::Stall => j.stalled = true,
            JointFaultKind::EncoderLoss => j.encoder_frozen = Some(j.q),
            JointFaultKind::Clear => {
                j.stalled = false;
                j.encoder_frozen = None;
            }
        }
        true
    }

    /// The stalled joints, by index.
    #[must_use]
    pub fn stalled(&self) -> Vec<usize> {
        self.joints
            .iter()
            .enumerate()
            .filter_map(|(i, j)| j.stalled.then_some(i))
            .collect()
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

    /// True link positions (no noise).
    #[must_use]
    pub fn positions(&self) -> Vec<f64> {
        self.joints.iter().map(|j| j.q).collect()
    }

    /// True link velocities (no noise).
    #[must_use]
    pub fn velocities(&self) -> Vec<f64> {
        self.joints.iter().map(|j| j.v).collect()
    }

    /// The reference time the servo acts on at `t` s into a trajectory (its dead time).
    #[must_use]
    pub fn reference_time(&self, t: f64) -> f64 {
        (t - self.params.dead_time_s).max(0.0)
    }

    /// Advances every joint by the control period `dt` towards `reference` (the reference at
    /// the end of the period, moving at `reference_velocity`), in 1 kHz physics steps.
    pub fn step(&mut self, reference: &[f64], reference_velocity: &[f64], dt: f64) {
        let n = (dt / PHYSICS_DT).ceil().max(1.0);
        let h = dt / n;
        let p = self.params;
        for (j, (&r, &vr)) in self
            .joints
            .iter_mut()
            .zip(reference.iter().zip(reference_velocity))
        {
            let (q0, v0) = (j.q, j.v);
            if j.stalled {
                // The jammed joint holds where it is; its drive pushes at its torque limit.
                j.vm = 0.0;
                j.v = 0.0;
                j.a = 0.0;
                j.integral = 0.0;
                let limit = p.torque_margin * j.spec.max_acceleration;
                j.torque = if (r - j.q).abs() > 1e-6 {
                    limit * (r - j.q).signum()
                } else {
                    0.0
                };
                continue;
            }
            for k in 1..=n as usize {
                // The reference along the period, back from its end along its velocity.
                let rk = r - vr * (dt - k as f64 * h);
                j.physics(rk, vr, h, &p);
            }
            j.v = (j.q - q0) / dt;
            j.a = (j.v - v0) / dt;
        }
    }

    /// Stops every joint where it is (e-stop: the brakes hold).
    pub fn halt(&mut self) {
        for j in &mut self.joints {
            j.vm = 0.0;
            j.v = 0.0;
            j.a = 0.0;
            j.torque = 0.0;
            j.integral = 0.0;
        }
    }

    /// Overrides the true wheel velocities (mobile robots, whose joints are driven by the
    /// drive emulator) and integrates their positions.
    pub fn set_velocities(&mut self, velocities: &[f64], dt: f64) {
        for (j, &v) in self.joints.iter_mut().zip(velocities) {
            j.a = (v - j.v) / dt;
            j.q += 0.5 * (j.v + v) * dt;
            j.qm = j.q;
            j.v = v;
            j.vm = v;
        }
    }

    /// A noisy measurement of every joint.
    pub fn measure(&self, rng: &mut impl Rng) -> JointMeasurement {
        let pn = Normal::new(0.0, self.params.position_noise.max(0.0)).ok();
        let vn = Normal::new(0.0, self.params.velocity_noise.max(0.0)).ok();
        let mut noise = |d: Option<Normal<f64>>| d.map_or(0.0, |d| d.sample(rng));
        let n = self.joints.len();
        let mut m = JointMeasurement {
            position: Vec::with_capacity(n),
            velocity: Vec::with_capacity(n),
            effort: Vec::with_capacity(n),
        };
        for j in &self.joints {
            // A lost encoder reports its frozen reading and no motion.
            if let Some(frozen) = j.encoder_frozen {
                m.position.push(frozen);
                m.velocity.push(0.0);
            } else {
                m.position.push(j.q + noise(pn));
                m.velocity.push(j.v + noise(vn));
            }
            // The drive torque times a nominal inertia (N·m; N for the rail); for wheels
            // driven by the drive emulator, inertia times acceleration.
            let inertia = if j.spec.joint_type == JointType::Prismatic {
                40.0
            } else {
                0.5
            };
            let torque = if j.torque == 0.0 { j.a } else { j.torque };
            m.effort.push(inertia * torque);
        }
        m
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use protocol::RobotKind;
    use rand::SeedableRng;

    fn settle(s: &mut ArmServo, goal: &[f64], secs: f64) {
        let n = goal.len();
        for _ in 0..(secs / 0.02) as usize {
            s.step(goal, &vec![0.0; n], 0.02);
        }
    }

    #[test]
    fn measurements_are_the_true_state_plus_seeded_noise() {
        let d = RobotKind::Jetcobot.description();
        let mut s = ArmServo::new(&d.joints, &d.home(), ServoParams::default());
        settle(&mut s, &[0.5; 6], 1.0);
        let mut rng = rand::rngs::StdRng::seed_from_u64(1);
        let m = s.measure(&mut rng);
        for (mq, q) in m.position.iter().zip(s.positions()) {
            assert!((mq - q).abs() < 1e-3 && (mq - q).abs() > 0.0);
        }
        let mut rng = rand::rngs::StdRng::seed_from_u64(1);
        assert_eq!(s.measure(&mut rng), m, "seeded");
    }

    #[test]
    fn a_step_settles_within_the_goal_tolerance_despite_friction_and_backlash() {
        let d = RobotKind::Jetcobot.description();
        let mut s = ArmServo::new(&d.joints, &d.home(), ServoParams::default());
        let goal = [0.3, -0.2, 0.4, 0.1, -0.3, 0.2];
        settle(&mut s, &goal, 3.0);
        for (q, g) in s.positions().iter().zip(goal) {
            assert!(
                (q - g).abs() < crate::controller::GOAL_TOLERANCE,
                "{q} vs {g}"
            );
        }
        // Within the joints' limits on the way.
        assert!(s.velocities().iter().all(|v| v.abs() < 1e-3));
    }

    #[test]
    fn stiction_holds_a_small_correction_and_backlash_takes_up_a_reversal() {
        let d = RobotKind::Jetcobot.description();
        let p = ServoParams {
            position_noise: 0.0,
            ..ServoParams::default()
        };
        let mut s = ArmServo::new(&d.joints[..1], &[0.0], p);
        // A reversal: the motor moves first, the link waits for the play.
        s.step(&[0.01], &[0.0], 0.02);
        let forward = s.positions()[0];
        settle(&mut s, &[0.01], 1.0);
        let there = s.positions()[0];
        assert!(
            forward > 0.0 && (there - 0.01).abs() < 1e-3,
            "{forward} {there}"
        );
        s.step(&[0.0095], &[0.0], 0.02);
        let j = &s.joints[0];
        // The motor turned back; the link has not (yet) moved through the dead band.
        assert!(j.qm < there, "{} {there}", j.qm);
        assert!(
            (j.q - there).abs() <= 0.5 * p.backlash_rad + 1e-12,
            "{} {there}",
            j.q
        );
    }

    #[test]
    fn a_moving_reference_is_trailed_second_order_not_first() {
        // A ramp: the twin's first-order model trails it by a constant; the emulated loop
        // (inertia, feed-forward, integral) has a transient whose shape differs.
        let d = RobotKind::Jetcobot.description();
        let mut s = ArmServo::new(&d.joints[..1], &[0.0], ServoParams::default());
        let (v, dt) = (0.5, 0.02);
        let mut lags = Vec::new();
        for k in 1..=50 {
            let t = f64::from(k) * dt;
            s.step(&[v * t], &[v], dt);
            lags.push(v * t - s.positions()[0]);
        }
        let peak = lags.iter().copied().fold(0.0, f64::max);
        let end = lags[lags.len() - 1];
        assert!(peak > 0.0 && end < peak, "lags {lags:?}");
    }
}
