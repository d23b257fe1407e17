//! The injected faults: their presence over time, the extra current of the faulty motor,
//! F4's wind-up, and their sizes at full severity.

use protocol::messages::command::DriveFault;
use rand::Rng;

use super::{DriveEmulator, GRAVITY};

/// The fault's presence over time: its onset and, for the intermittent ones, bursts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Presence {
    pub(super) onset_s: f64,
    pub(super) duty: f64,
    pub(super) on: bool,
}

impl Presence {
    /// Mean length of a burst, s.
    const BURST_S: f64 = 0.25;

    pub(super) fn always() -> Self {
        Self {
            onset_s: 0.0,
            duty: 1.0,
            on: true,
        }
    }

    /// Advances by `dt` at episode time `t`; whether the fault is present now.
    pub(super) fn step(&mut self, t: f64, dt: f64, rng: &mut impl Rng) -> bool {
        if t < self.onset_s {
            return false;
        }
        if self.duty >= 1.0 {
            return true;
        }
        // A two-state Markov chain whose stationary share of "on" is the duty.
        let off_rate = dt / Self::BURST_S;
        let on_rate = off_rate * self.duty / (1.0 - self.duty);
        let flip = if self.on { off_rate } else { on_rate };
        if rng.random::<f64>() < flip.min(1.0) {
            self.on = !self.on;
        }
        self.on
    }
}

/// The motor a fault hits outside the bench (seed 001 Table 1's description).
#[must_use]
pub fn table1_motor(fault: DriveFault) -> usize {
    match fault {
        DriveFault::F0 | DriveFault::F1 | DriveFault::F4 => 0,
        DriveFault::F2 => 2,
        DriveFault::F3 => 3,
        DriveFault::F5 => 1,
    }
}

impl DriveEmulator {
    /// F4's wind-up, per wheel, N: the soft tyre rolls on a smaller radius than its sidemate at
    /// the same wheel speed, so the chassis drags it (its longitudinal slip, shared by the two
    /// tyres of that side, times the tyres' slip stiffness `7 x` their normal load): the soft
    /// wheel's motor brakes, its sidemate's pushes harder.
    pub(super) fn windup(&self, s: f64, mass: f64, grade: f64, wheel_speeds: [f64; 4]) -> [f64; 4] {
        let mut w = [0.0; 4];
        if self.fault != DriveFault::F4 || s <= 0.0 {
            return w;
        }
        let slip = F4_RADIUS_LOSS * s / 2.0;
        let stiffness = F4_SLIP_STIFFNESS * mass * GRAVITY * grade.cos() / 4.0;
        let soft = self.fault_motor;
        let mate = soft ^ 1;
        let force = stiffness * slip * (wheel_speeds[soft] / 0.5).tanh();
        w[soft] = -force;
        w[mate] = force;
        w
    }
}

/// The extra current of the faulty motor at present severity `s`, A (see the module doc).
pub(super) fn fault_current(
    fault: DriveFault,
    s: f64,
    current: f64,
    angle: f64,
    omega_motor: f64,
) -> f64 {
    if s <= 0.0 {
        return 0.0;
    }
    match fault {
        // F1, bearing: friction and the outer-race defect frequency
        // BPFO = n/2 (1 - d/D) f_r = 3.0 f_r (8 balls, d/D = 0.25) in the current.
        DriveFault::F1 => {
            s * (F1_FRICTION_A * omega_motor.signum() + F1_RIPPLE_A * (BPFO_ORDER * angle).sin())
        }
        // F2, reducer: the broken tooth of the 20-tooth pinion hits once per pinion
        // revolution (sidebands f_mesh +- f_r around the gear-mesh frequency).
        DriveFault::F2 => {
            let phase = (angle / std::f64::consts::TAU).rem_euclid(1.0);
            s * F2_IMPULSE_A * (-((phase - 0.5) / 0.04).powi(2) / 2.0).exp() * omega_motor.signum()
        }
        // F3, driver with one phase open: two phases carry the torque (the current rises by
        // half) with a ripple at twice the electrical frequency (4 pole pairs: 8 f_r).
        DriveFault::F3 => {
            s * current.abs().max(0.2)
                * (0.5 + 0.4 * (2.0 * POLE_PAIRS * angle).sin().abs())
                * current.signum()
        }
        DriveFault::F0 | DriveFault::F4 | DriveFault::F5 => 0.0,
    }
}

/// F1: extra bearing friction at full severity, A.
const F1_FRICTION_A: f64 = 0.12;
/// F1: current ripple at the bearing defect frequency at full severity, A.
const F1_RIPPLE_A: f64 = 0.15;
/// F1: the outer-race defect frequency in orders of the motor shaft speed.
const BPFO_ORDER: f64 = 3.0;
/// F2: the broken tooth's current impulse at full severity, A.
const F2_IMPULSE_A: f64 = 0.5;
/// F3: motor pole pairs.
const POLE_PAIRS: f64 = 4.0;
/// F4: the soft tyre's rolling-radius loss at full severity.
pub(super) const F4_RADIUS_LOSS: f64 = 0.04;
/// F4: the soft tyre's extra rolling resistance at full severity (fraction).
pub(super) const F4_ROLLING_GAIN: f64 = 0.8;
/// F4: the tyres' longitudinal slip stiffness per newton of normal load (per unit slip).
const F4_SLIP_STIFFNESS: f64 = 7.0;
