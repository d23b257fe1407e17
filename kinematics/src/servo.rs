//! The joint servo model: how a joint follows a timed reference, as the twin models it.
//! twin-core's rehearsal runs it with the parameters it has estimated from past executions
//! (seed 000's "reality optimising virtuality"). The edge agent's emulator does not run it:
//! its joints have physics of their own (inertia, friction with stiction, backlash, a torque
//! limit, `edge-agent`'s `emulator::servo`), which this first-order model only approximates.
//!
//! Each joint is commanded the velocity `ff * v_ref + (r - q) / lag`, where `r` and `v_ref`
//! are the reference sampled `dead_time_s` late, clamped so that it never closes in on the
//! reference faster than it could stop relative to it (no overshoot), to its velocity limit,
//! and reached within its acceleration limit; positions stay within the joint limits.

pub use protocol::robots::ServoModel;
use protocol::robots::{JointSpec, JointType};

/// State of one joint.
#[derive(Debug, Clone)]
struct Joint {
    spec: JointSpec,
    q: f64,
    v: f64,
    a: f64,
}

/// The servos of all joints of a robot, stepped at the control rate.
#[derive(Debug, Clone)]
pub struct ServoArm {
    joints: Vec<Joint>,
    model: ServoModel,
}

impl ServoArm {
    /// Servos at rest at `start` (clamped into the limits).
    #[must_use]
    pub fn new(specs: &[JointSpec], start: &[f64], model: ServoModel) -> Self {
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
        Self { joints, model }
    }

    /// The model's parameters.
    #[must_use]
    pub fn model(&self) -> ServoModel {
        self.model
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

    /// The joint specifications.
    pub fn specs(&self) -> impl Iterator<Item = &JointSpec> {
        self.joints.iter().map(|j| &j.spec)
    }

    /// Positions.
    #[must_use]
    pub fn positions(&self) -> Vec<f64> {
        self.joints.iter().map(|j| j.q).collect()
    }

    /// Velocities.
    #[must_use]
    pub fn velocities(&self) -> Vec<f64> {
        self.joints.iter().map(|j| j.v).collect()
    }

    /// Accelerations of the last step.
    #[must_use]
    pub fn accelerations(&self) -> Vec<f64> {
        self.joints.iter().map(|j| j.a).collect()
    }

    /// Advances every joint by `dt` towards `reference` (already sampled `dead_time_s` late by
    /// the caller, see [`ServoArm::reference_time`]) with reference velocity
    /// `reference_velocity`.
    pub fn step(&mut self, reference: &[f64], reference_velocity: &[f64], dt: f64) {
        let lag = self.model.lag_s.max(dt);
        let ff = self.model.feedforward;
        for (j, (&r, &vr)) in self
            .joints
            .iter_mut()
            .zip(reference.iter().zip(reference_velocity))
        {
            let vmax = j.spec.max_velocity;
            let amax = j.spec.max_acceleration;
            // Track the reference, but never close in on it faster than that speed can be
            // shed before reaching it (relative speed^2 = 2 a d), so the joint does not
            // overshoot a goal and catches up with a moving reference smoothly.
            let err = r - j.q;
            // 80 % of the deceleration limit leaves margin for the discrete time step.
            let brake = (1.6 * amax * err.abs()).sqrt();
            let mut v_cmd = ff * vr + err / lag;
            v_cmd = v_cmd.clamp(vr - brake, vr + brake);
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

    /// The reference time the servo acts on at `t` s after a trajectory starts: `t` minus the
    /// dead time, never before the start.
    #[must_use]
    pub fn reference_time(&self, t: f64) -> f64 {
        (t - self.model.dead_time_s).max(0.0)
    }

    /// Stops every joint where it is (e-stop: the brakes hold).
    pub fn halt(&mut self) {
        for j in &mut self.joints {
            j.v = 0.0;
            j.a = 0.0;
        }
    }

    /// Overrides the velocities (mobile robots, whose wheel joints are driven by the drive
    /// model) and integrates the positions.
    pub fn set_velocities(&mut self, velocities: &[f64], dt: f64) {
        for (j, &v) in self.joints.iter_mut().zip(velocities) {
            j.a = (v - j.v) / dt;
            j.q += 0.5 * (j.v + v) * dt;
            j.v = v;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use protocol::RobotKind;

    #[test]
    fn reaches_a_step_goal_within_limits_and_settles() {
        let d = RobotKind::Jetcobot.description();
        let mut s = ServoArm::new(&d.joints, &d.home(), ServoModel::NOMINAL);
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
        let mut s = ServoArm::new(&d.joints, &d.home(), ServoModel::NOMINAL);
        let mut goal = d.home();
        goal[0] = 2.0;
        let zeros = vec![0.0; 7];
        for _ in 0..5000 {
            s.step(&goal, &zeros, 0.002);
            assert!(s.positions()[0] <= 2.0 + 1e-3);
        }
    }

    #[test]
    fn less_feedforward_trails_a_ramp_by_the_predicted_lag() {
        let d = RobotKind::Jetcobot.description();
        let model = ServoModel {
            lag_s: 0.05,
            feedforward: 0.6,
            dead_time_s: 0.0,
        };
        let mut s = ServoArm::new(&d.joints, &[0.0; 6], model);
        let v = 0.5;
        let dt = 0.001;
        for k in 1..=2000 {
            let t = f64::from(k) * dt;
            s.step(&[v * t; 6], &[v; 6], dt);
        }
        let trail = v * 2.0 - s.positions()[0];
        let predicted = (1.0 - model.feedforward) * v * model.lag_s;
        assert!((trail - predicted).abs() < 1e-3, "{trail} vs {predicted}");
    }

    #[test]
    fn halt_stops_at_once_and_bad_parameters_are_named() {
        let d = RobotKind::Jetcobot.description();
        let mut s = ServoArm::new(&d.joints, &d.home(), ServoModel::NOMINAL);
        let goal = vec![1.0; 6];
        for _ in 0..20 {
            s.step(&goal, &[0.0; 6], 0.01);
        }
        assert!(s.velocities()[0] > 0.1);
        s.halt();
        assert!(s.velocities().iter().all(|v| *v == 0.0));
        let bad = ServoModel {
            feedforward: 1.5,
            ..ServoModel::NOMINAL
        };
        assert!(bad.validate().unwrap_err().contains("feedforward"));
    }
}
