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

/// Brent's minimisation of `f` on `[lo, hi]` (golden-section steps where a parabola through
/// the three best points is not trusted, parabolic steps where it is: R. P. Brent, 1973) to
/// `tolerance` in x; returns the best point and its value. Converges superlinearly on smooth
/// minima, in a handful of evaluations where golden-section search needs a dozen or more.
#[expect(
    clippy::float_cmp,
    reason = "Brent's algorithm asks whether two of its points are the same point"
)]
pub fn brent(f: impl Fn(f64) -> f64, lo: f64, hi: f64, tolerance: f64) -> (f64, f64) {
    let c = 0.5 * (3.0 - 5f64.sqrt());
    let (mut a, mut b) = (lo.min(hi), lo.max(hi));
    let mut x = a + c * (b - a);
    let (mut w, mut v) = (x, x);
    let mut fx = f(x);
    let (mut fw, mut fv) = (fx, fx);
    let (mut d, mut e) = (0.0f64, 0.0f64);
    for _ in 0..100 {
        let m = 0.5 * (a + b);
        let tol1 = tolerance * 0.5 + 1e-12 * x.abs();
        let tol2 = 2.0 * tol1;
        if (x - m).abs() <= tol2 - 0.5 * (b - a) {
            break;
        }
        let mut golden = true;
        if e.abs() > tol1 {
            // A parabola through x, w, v.
            let r = (x - w) * (fx - fv);
            let mut q = (x - v) * (fx - fw);
            let mut p = (x - v) * q - (x - w) * r;
            q = 2.0 * (q - r);
            if q > 0.0 {
                p = -p;
            }
            q = q.abs();
            if p.abs() < (0.5 * q * e).abs() && p > q * (a - x) && p < q * (b - x) {
                e = d;
                d = p / q;
                let u = x + d;
                if u - a < tol2 || b - u < tol2 {
                    d = if x < m { tol1 } else { -tol1 };
                }
                golden = false;
            }
        }
        if golden {
            e = if x < m { b - x } else { a - x };
            d = c * e;
        }
        let u = if d.abs() >= tol1 {
            x + d
        } else if d > 0.0 {
            x + tol1
        } else {
            x - tol1
        };
        let fu = f(u);
        if fu <= fx {
            if u < x {
                b = x;
            } else {
                a = x;
            }
            (v, fv, w, fw, x, fx) = (w, fw, x, fx, u, fu);
        } else {
            if u < x {
                a = u;
            } else {
                b = u;
            }
            if fu <= fw || w == x {
                (v, fv, w, fw) = (w, fw, u, fu);
            } else if fu <= fv || v == x || v == w {
                (v, fv) = (u, fu);
            }
        }
    }
    (x, fx)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn brent_finds_smooth_minima_in_few_evaluations() {
        let calls = std::cell::Cell::new(0);
        let f = |x: f64| {
            calls.set(calls.get() + 1);
            (x - 0.3).powi(2) + 0.1 * (x - 0.3).powi(4) + 1.0
        };
        let (x, fx) = brent(f, -2.0, 5.0, 1e-6);
        assert!(
            (x - 0.3).abs() < 1e-5 && (fx - 1.0).abs() < 1e-9,
            "{x} {fx}"
        );
        let golden = std::cell::Cell::new(0);
        let g = |x: f64| {
            golden.set(golden.get() + 1);
            (x - 0.3).powi(2) + 0.1 * (x - 0.3).powi(4) + 1.0
        };
        let _ = golden_section(g, -2.0, 5.0, 1e-6);
        assert!(
            calls.get() < golden.get(),
            "{} vs {}",
            calls.get(),
            golden.get()
        );
        // A minimum at the edge of the interval is approached, not missed.
        let (x, _) = brent(|x| x, 0.0, 1.0, 1e-6);
        assert!(x < 1e-5, "{x}");
    }

    #[test]
    fn finds_the_minimum_of_a_parabola() {
        let (x, fx) = golden_section(|x| (x - 0.3).powi(2) + 1.0, -2.0, 5.0, 1e-9);
        assert!((x - 0.3).abs() < 1e-6 && (fx - 1.0).abs() < 1e-12);
    }
}
