//! Servo-electric gripper emulation: the motor current as the jaws close on a cable.
//!
//! The jaws carry V-grooved compliant pads (a wiring gripper's cable jaws): two facing grooves
//! of half-angle `groove_half_angle_deg` leave an aperture whose inscribed circle has the
//! diameter `D = gap sin(half angle)`, the gap being `opening_pct / 100 * stroke_mm`. A cable of
//! diameter `d > D` is squeezed by `delta = d - D`, shared by two springs in series: the cable's
//! insulation, stiffening like a Hertzian contact (`F = k_c sqrt(d / 2 mm) delta_c^1.5`, thicker
//! cables stiffer), and the pads (`F = k_p delta_p`). The motor holds the jaws against their
//! return spring and pushes that force through the screw: `I = idle + spring * opening +
//! F / force_per_ma`, up to its stall current, where the jaws stop short. So the current
//! depends on the diameter, the opening, the cable's stiffness and the pads' compliance over the
//! whole grid: with seed 000's grid (0.5-3.5 mm x 10-100 %) the jaws touch the cable in 86 of
//! 110 runs. Each grip draws the cable's stiffness factor from `N(1, contact_spread)`
//! (insulation batches, temperature) and the pads' from `N(1, contact_spread / 2)` (wear), and
//! the raw current has noise; the controller reports it through a sliding-average filter, as
//! seed 000 processes it.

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
    /// Half-angle of the jaws' V-grooves, degrees.
    pub groove_half_angle_deg: f64,
    /// The insulation's contact stiffness for a 2 mm cable, N/mm^1.5.
    pub cable_stiffness: f64,
    /// The pads' stiffness, N/mm.
    pub pad_stiffness_n_mm: f64,
    /// Jaw force per mA of motor current (screw and motor constant), N/mA.
    pub force_per_ma: f64,
    /// Jaw speed, % per second.
    pub speed_pct_s: f64,
    /// Standard deviation of the raw current reading, mA.
    pub current_noise_ma: f64,
    /// Length of the sliding-average filter, samples.
    pub filter_len: usize,
    /// Run-to-run spread of the cable's stiffness (its standard deviation as a fraction); the
    /// pads' spread is half of it.
    pub contact_spread: f64,
}

impl Default for GripperParams {
    fn default() -> Self {
        Self {
            idle_ma: 10.0,
            spring_ma_per_pct: 0.08,
            groove_half_angle_deg: 30.0,
            cable_stiffness: 20.0,
            pad_stiffness_n_mm: 15.0,
            force_per_ma: 0.5,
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
    /// This grip's stiffness factors: cable, pads.
    factors: (f64, f64),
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
            factors: (1.0, 1.0),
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

    /// The diameter of the largest cable the jaws at `opening_pct` hold without squeezing, mm.
    #[must_use]
    pub fn aperture_mm(&self, opening_pct: f64) -> f64 {
        opening_pct / 100.0
            * self.spec.stroke_mm
            * self.params.groove_half_angle_deg.to_radians().sin()
    }

    /// The jaw force squeezing a cable of `d` mm by `delta` mm through the insulation and the
    /// pads in series (stiffness factors `factors`), N.
    fn force_n(&self, d: f64, delta: f64, factors: (f64, f64)) -> f64 {
        if delta <= 0.0 {
            return 0.0;
        }
        let p = &self.params;
        let k_c = p.cable_stiffness * (d / 2.0).sqrt() * factors.0;
        let k_p = p.pad_stiffness_n_mm * factors.1;
        // delta_c(F) + delta_p(F) = delta, monotone in F: bisection.
        let squeeze = |f: f64| (f / k_c).powf(2.0 / 3.0) + f / k_p;
        let (mut lo, mut hi) = (0.0, k_p * delta);
        for _ in 0..60 {
            let mid = f64::midpoint(lo, hi);
            if squeeze(mid) < delta {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        f64::midpoint(lo, hi)
    }

    fn current_with(&self, opening_pct: f64, cable_mm: Option<f64>, factors: (f64, f64)) -> f64 {
        let p = &self.params;
        let force = cable_mm.map_or(0.0, |d| {
            self.force_n(d, d - self.aperture_mm(opening_pct), factors)
        });
        (p.idle_ma + p.spring_ma_per_pct * opening_pct + force / p.force_per_ma)
            .min(self.spec.max_current_ma)
    }

    /// The steady current for a commanded opening on a cable of nominal stiffness (no noise,
    /// no filter), mA.
    #[must_use]
    pub fn steady_current_ma(&self, opening_pct: f64, cable_mm: Option<f64>) -> f64 {
        self.current_with(opening_pct, cable_mm, (1.0, 1.0))
    }

    /// Stops the jaws where they are (e-stop).
    pub fn halt(&mut self) {
        self.target_pct = self.opening_pct;
    }

    /// Advances by `dt` and returns a reading.
    pub fn step(&mut self, dt: f64, rng: &mut impl Rng) -> GripperReading {
        if self.draw_contact {
            self.draw_contact = false;
            let spread = self.params.contact_spread.max(0.0);
            let mut draw = |sd: f64| {
                Normal::new(1.0, sd)
                    .map_or(1.0, |n| n.sample(&mut *rng))
                    .max(0.5)
            };
            self.factors = (draw(spread), draw(spread / 2.0));
        }
        let max_step = self.params.speed_pct_s * dt;
        let next =
            self.opening_pct + (self.target_pct - self.opening_pct).clamp(-max_step, max_step);
        // Closing further than the motor's stall force allows: the jaws stop short.
        let stalled = next < self.opening_pct
            && self.current_with(next, self.cable_mm, self.factors) >= self.spec.max_current_ma;
        if !stalled {
            self.opening_pct = next;
        }
        let gripping = self
            .cable_mm
            .is_some_and(|d| d > self.aperture_mm(self.opening_pct));
        let raw = self.current_with(self.opening_pct, self.cable_mm, self.factors)
            + Normal::new(0.0, self.params.current_noise_ma.max(0.0))
                .map_or(0.0, |n| n.sample(rng));
        self.window.push_back(raw);
        while self.window.len() > self.params.filter_len.max(1) {
            self.window.pop_front();
        }
        let filtered = self.window.iter().sum::<f64>() / self.window.len() as f64;
        GripperReading {
            opening_pct: self.opening_pct.clamp(0.0, 100.0),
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
    fn current_depends_on_diameter_and_opening_over_most_of_the_grid() {
        let g = gripper();
        let open = g.steady_current_ma(100.0, Some(0.5));
        let tight = g.steady_current_ma(10.0, Some(3.5));
        assert!(tight > 55.0, "{tight}");
        assert!(open < 20.0, "{open}");
        let (mut touching, mut over) = (0, 0);
        for i in 0..11 {
            let d = 0.5 + 0.3 * f64::from(i);
            let mut last = f64::INFINITY;
            for o in 1..=10 {
                let o = f64::from(o) * 10.0;
                let c = g.steady_current_ma(o, Some(d));
                if d > g.aperture_mm(o) {
                    touching += 1;
                    // Opening the jaws eases the squeeze (until the return spring dominates).
                    assert!(c <= last + 0.8 + 1e-9, "{d} mm at {o} %: {c} after {last}");
                }
                if c > 55.0 {
                    over += 1;
                }
                last = c;
            }
        }
        assert_eq!(
            touching, 86,
            "the jaws touch the cable in most of seed 000's grid"
        );
        assert!(
            (8..=25).contains(&over),
            "{over} runs above the damage level"
        );
        // Thicker cables draw more at the same opening.
        for o in [30.0, 60.0, 100.0] {
            assert!(g.steady_current_ma(o, Some(3.5)) > g.steady_current_ma(o, Some(2.0)) + 5.0);
        }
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
            (r.opening_pct - 20.0).abs() < 1e-9,
            "the jaws reach the commanded gap, squeezing the compliant cable and pads"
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
