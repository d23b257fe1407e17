//! The robot's unit tolerances, each episode's environment (run-to-run variation) and the
//! sensors' converters.

use rand::Rng;
use rand_distr::{Distribution, Normal};

use super::DriveParams;

/// One motor of this robot unit: its constants relative to the nominal ones.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct MotorUnit {
    pub(super) k_t: f64,
    pub(super) winding: f64,
    pub(super) no_load: f64,
    pub(super) efficiency: f64,
}

impl MotorUnit {
    pub(super) const NOMINAL: Self = Self {
        k_t: 1.0,
        winding: 1.0,
        no_load: 1.0,
        efficiency: 1.0,
    };
}

/// What a bench episode (or, outside the bench, the robot's start) draws: the floor, the
/// motors' temperature, the battery, an extra payload and the sensors' offsets and gains.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Environment {
    pub(super) rolling_resistance: f64,
    pub(super) temperature_c: f64,
    pub(super) supply_v: f64,
    pub(super) extra_payload_kg: f64,
    pub(super) current_offset_a: [f64; 4],
    pub(super) current_gain: [f64; 4],
    pub(super) voltage_offset_v: [f64; 4],
    /// Aliased PWM ripple: frequency (fraction of the sampling rate) and phase per motor.
    pub(super) ripple: [(f64, f64); 4],
}

impl Environment {
    pub(super) fn nominal(p: &DriveParams) -> Self {
        Self {
            rolling_resistance: p.rolling_resistance,
            temperature_c: 25.0,
            supply_v: p.supply_v,
            extra_payload_kg: 0.0,
            current_offset_a: [0.0; 4],
            current_gain: [1.0; 4],
            voltage_offset_v: [0.0; 4],
            ripple: [(0.23, 0.0), (0.31, 1.0), (0.37, 2.0), (0.41, 3.0)],
        }
    }

    pub(super) fn draw(p: &DriveParams, rng: &mut impl Rng) -> Self {
        let mut e = Self::nominal(p);
        if !p.variation {
            return e;
        }
        let normal = |rng: &mut dyn rand::RngCore, sd: f64| {
            Normal::new(0.0, sd).map_or(0.0, |n| n.sample(rng))
        };
        e.rolling_resistance = rng.random_range(0.015..0.05);
        e.temperature_c = rng.random_range(5.0..45.0);
        e.supply_v = rng.random_range(21.5..26.5);
        e.extra_payload_kg = rng.random_range(0.0..3.0);
        for m in 0..4 {
            e.current_offset_a[m] = normal(rng, 0.03);
            e.current_gain[m] = 1.0 + normal(rng, 0.02);
            e.voltage_offset_v[m] = normal(rng, 0.08);
            e.ripple[m] = (
                rng.random_range(0.05..0.5),
                rng.random_range(0.0..std::f64::consts::TAU),
            );
        }
        e
    }
}

/// A reading through a converter of step `lsb` saturating at `+-full`.
pub(super) fn quantise(x: f64, lsb: f64, full: f64) -> f64 {
    if lsb <= 0.0 {
        return x.clamp(-full, full);
    }
    ((x.clamp(-full, full) / lsb).round() * lsb).clamp(-full, full)
}
