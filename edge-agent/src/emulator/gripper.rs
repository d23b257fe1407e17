//! Servo-electric gripper emulation: the motor current as the jaws close on a cable.
//!
//! The jaw gap is `opening_pct / 100 * stroke_mm`. With nothing between the jaws, or a cable
//! thinner than the gap, the motor only holds the jaws open against their return spring:
//! `I = idle_ma + spring_ma_per_pct * opening`. When the commanded gap is smaller than the
//! cable, the jaws stop on the cable and the position loop pushes with a force that grows with
//! the interference `delta = d - gap` like a Hertzian line contact, `k * delta^1.5`, so the
//! current is `I = idle + spring * opening + contact_ma * delta^1.5`, up to the motor's stall
//! current. With the seed 000 defaults, 12 of the 110 full-factorial runs (11 diameters x 10
//! openings) exceed the 55 mA damage level before noise. The controller reports the current
//! through a sliding-average filter, as seed 000 processes it. Each grip draws its contact
//! coefficient's factor from `N(1, contact_spread)` (cables and jaws differ from run to run),
//! so repeated runs scatter as a real experiment's do.

use std::collections::VecDeque;

use protocol::robots::GripperSpec;
use rand::Rng;
use rand_distr::{Distribution, Normal};

/// Physics parameters of the emulated gripper.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GripperParams {
    /// Current with the jaws at rest and closed, mA.
    pub idle_ma: f64,
    /// Extra holding current per percent of opening (return spring), mA/%.
    pub spring_ma_per_pct: f64,
    /// Contact coefficient, mA per mm^1.5 of interference.
    pub contact_ma: f64,
    /// Jaw speed, % per second.
    pub speed_pct_s: f64,
    /// Standard deviation of the raw current reading, mA.
    pub current_noise_ma: f64,
    /// Length of the sliding-average filter, samples.
    pub filter_len: usize,
    /// Run-to-run spread of the contact (cable stiffness, insulation, jaw wear): each grip
    /// draws the contact coefficient's factor from `N(1, spread)`.
    pub contact_spread: f64,
}

impl Default for GripperParams {
    fn default() -> Self {
        Self {
            idle_ma: 10.0,
            spring_ma_per_pct: 0.08,
            contact_ma: 18.0,
            speed_pct_s: 200.0,
            current_noise_ma: 0.3,
            filter_len: 8,
            contact_spread: 0.08,
        }
    }
}

/// One gripper reading.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GripperReading {
    /// Measured opening, %.
    pub opening_pct: f64,
    /// Filtered motor current, mA.
    pub current_ma: f64,
    /// Jaws in contact with the cable.
    pub gripping: bool,
    /// Cable between the jaws.
    pub cable_diameter_mm: Option<f64>,
    /// Commanded opening, %.
    pub commanded_pct: f64,
}

/// The emulated gripper.
#[derive(Debug, Clone)]
pub struct GripperEmulator {
    spec: GripperSpec,
    params: GripperParams,
    target_pct: f64,
    opening_pct: f64,
    cable_mm: Option<f64>,
    window: VecDeque<f64>,
    contact_factor: f64,
    draw_contact: bool,
}

impl GripperEmulator {
    /// A fully open gripper with nothing between its jaws.
    #[must_use]
    pub fn new(spec: GripperSpec, params: GripperParams) -> Self {
        Self {
            spec,
            params,
            target_pct: 100.0,
            opening_pct: 100.0,
            cable_mm: None,
            window: VecDeque::new(),
            contact_factor: 1.0,
            draw_contact: false,
        }
    }

    /// Commands an opening, with the cable now between the jaws (if any).
    pub fn command(&mut self, opening_pct: f64, cable_mm: Option<f64>) {
        self.target_pct = opening_pct.clamp(0.0, 100.0);
        self.cable_mm = cable_mm;
        // A new grip: this cable's contact differs a little from the last one's.
        self.draw_contact = cable_mm.is_some();
    }

    /// The steady current for a commanded opening on a cable (no noise, no filter), mA.
    #[must_use]
    pub fn steady_current_ma(&self, opening_pct: f64, cable_mm: Option<f64>) -> f64 {
        let p = &self.params;
        let gap = opening_pct / 100.0 * self.spec.stroke_mm;
        let delta = cable_mm.map_or(0.0, |d| (d - gap).max(0.0));
        (p.idle_ma + p.spring_ma_per_pct * opening_pct + p.contact_ma * delta.powf(1.5))
            .min(self.spec.max_current_ma)
    }

    /// Stops the jaws where they are (e-stop).
    pub fn halt(&mut self) {
        self.target_pct = self.opening_pct;
    }

    /// Advances by `dt` and returns a reading.
    pub fn step(&mut self, dt: f64, rng: &mut impl Rng) -> GripperReading {
        let max_step = self.params.speed_pct_s * dt;
        self.opening_pct += (self.target_pct - self.opening_pct).clamp(-max_step, max_step);
        // The jaws cannot close further than the cable lets them.
        let cable_pct = self
            .cable_mm
            .map(|d| (d / self.spec.stroke_mm * 100.0).min(100.0));
        let measured_opening = match cable_pct {
            Some(c) => self.opening_pct.max(c.min(100.0)),
            None => self.opening_pct,
        };
        let gripping = cable_pct.is_some_and(|c| self.opening_pct < c);
        if self.draw_contact {
            self.draw_contact = false;
            self.contact_factor = Normal::new(1.0, self.params.contact_spread.max(0.0))
                .map_or(1.0, |n| n.sample(rng))
                .max(0.5);
        }
        let idle = self.steady_current_ma(self.opening_pct, None);
        let contact = self.steady_current_ma(self.opening_pct, self.cable_mm) - idle;
        let raw = (idle + self.contact_factor * contact).min(self.spec.max_current_ma)
            + Normal::new(0.0, self.params.current_noise_ma.max(0.0))
                .map_or(0.0, |n| n.sample(rng));
        self.window.push_back(raw);
        while self.window.len() > self.params.filter_len.max(1) {
            self.window.pop_front();
        }
        let filtered = self.window.iter().sum::<f64>() / self.window.len() as f64;
        GripperReading {
            opening_pct: measured_opening.clamp(0.0, 100.0),
            current_ma: filtered.max(0.0),
            gripping,
            cable_diameter_mm: self.cable_mm,
            commanded_pct: self.target_pct,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use protocol::RobotKind;
    use rand::SeedableRng;

    fn gripper() -> GripperEmulator {
        let spec = RobotKind::Wiring7.description().gripper.clone().unwrap();
        GripperEmulator::new(spec, GripperParams::default())
    }

    #[test]
    fn current_rises_with_interference_and_reaches_the_damage_level() {
        let g = gripper();
        let open = g.steady_current_ma(100.0, Some(3.5));
        let tight = g.steady_current_ma(10.0, Some(3.5));
        assert!(tight > 55.0, "{tight}");
        assert!(open < 20.0, "{open}");
        let mut over = 0;
        for i in 0..11 {
            for o in 1..=10 {
                if g.steady_current_ma(f64::from(o) * 10.0, Some(0.5 + 0.3 * f64::from(i))) > 55.0 {
                    over += 1;
                }
            }
        }
        assert_eq!(over, 12, "seed 000 removes 12 of 110 runs as cable damage");
    }

    #[test]
    fn repeated_grips_scatter_around_the_nominal_current() {
        let mut g = gripper();
        let mut rng = rand::rngs::StdRng::seed_from_u64(4);
        let nominal = g.steady_current_ma(30.0, Some(2.5));
        let mut seen = Vec::new();
        for _ in 0..40 {
            g.command(30.0, Some(2.5));
            let mut r = g.step(0.01, &mut rng);
            for _ in 0..100 {
                r = g.step(0.01, &mut rng);
            }
            seen.push(r.current_ma);
        }
        let mean = seen.iter().sum::<f64>() / 40.0;
        let spread = seen.iter().map(|c| (c - mean).abs()).fold(0.0, f64::max);
        assert!(
            (mean - nominal).abs() < 0.05 * nominal,
            "{mean} vs {nominal}"
        );
        assert!(spread > 0.02 * nominal, "grips should differ: {seen:?}");
    }

    #[test]
    fn jaws_move_and_the_filter_settles() {
        let mut g = gripper();
        let mut rng = rand::rngs::StdRng::seed_from_u64(1);
        g.command(20.0, Some(2.0));
        let mut r = g.step(0.01, &mut rng);
        for _ in 0..200 {
            r = g.step(0.01, &mut rng);
        }
        assert!(r.gripping);
        assert!(
            (r.opening_pct - 50.0).abs() < 1e-9,
            "jaws rest on the 2 mm cable"
        );
        // The nominal steady current, within this grip's contact spread (8 %, 3 sigma).
        let expected = g.steady_current_ma(20.0, Some(2.0));
        assert!(
            (r.current_ma - expected).abs() < 0.25 * expected,
            "{} vs {expected}",
            r.current_ma
        );
    }
}
