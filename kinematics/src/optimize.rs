//! One-dimensional minimisation shared by the rail optimiser of the wiring robot's IK and the
//! twin's servo-model fit.

/// Golden-section search for a minimum of `f` on `[lo, hi]` until the bracket is narrower than
/// `tolerance`; returns the better of the last two probes and its value. `f` should be
/// unimodal on the interval.
pub fn golden_section(f: impl Fn(f64) -> f64, lo: f64, hi: f64, tolerance: f64) -> (f64, f64) {
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let (mut l, mut h) = (lo, hi);
    let (mut x1, mut x2) = (h - g * (h - l), l + g * (h - l));
    let (mut f1, mut f2) = (f(x1), f(x2));
    while h - l > tolerance {
        if f1 <= f2 {
            h = x2;
            x2 = x1;
            f2 = f1;
            x1 = h - g * (h - l);
            f1 = f(x1);
        } else {
            l = x1;
            x1 = x2;
            f1 = f2;
            x2 = l + g * (h - l);
            f2 = f(x2);
        }
    }
    if f1 <= f2 {
        (x1, f1)
    } else {
        (x2, f2)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_the_minimum_of_a_parabola() {
        let (x, fx) = golden_section(|x| (x - 0.3).powi(2) + 1.0, -2.0, 5.0, 1e-9);
        assert!((x - 0.3).abs() < 1e-6 && (fx - 1.0).abs() < 1e-12);
    }
}
