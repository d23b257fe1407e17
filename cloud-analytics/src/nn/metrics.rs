//! Regression and classification metrics, and the data handling around them (min-max
//! scaling, stratified splits).

use rand::seq::SliceRandom;
use rand::Rng;
use serde::{Deserialize, Serialize};

/// Seed 000 Table 2's regression metrics.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Regression {
    /// Coefficient of determination.
    pub r2: f64,
    /// Root mean squared error.
    pub rmse: f64,
    /// Mean absolute error.
    pub mae: f64,
    /// Mean absolute percentage error, %.
    pub mape: f64,
    /// Largest absolute error.
    pub max_error: f64,
}

/// The regression metrics of predictions against truth.
#[must_use]
pub fn regression(truth: &[f64], pred: &[f64]) -> Regression {
    let n = truth.len().max(1) as f64;
    let mean = truth.iter().sum::<f64>() / n;
    let (mut ss_res, mut ss_tot, mut abs, mut pct, mut max) = (0.0, 0.0, 0.0, 0.0, 0.0_f64);
    for (t, p) in truth.iter().zip(pred) {
        let e = t - p;
        ss_res += e * e;
        ss_tot += (t - mean) * (t - mean);
        abs += e.abs();
        if t.abs() > 1e-12 {
            pct += (e / t).abs();
        }
        max = max.max(e.abs());
    }
    Regression {
        r2: if ss_tot > 0.0 {
            1.0 - ss_res / ss_tot
        } else {
            f64::NAN
        },
        rmse: (ss_res / n).sqrt(),
        mae: abs / n,
        mape: 100.0 * pct / n,
        max_error: max,
    }
}

/// Min-max scaling of one column to `[0, 1]`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MinMax {
    /// Smallest value seen.
    pub min: f64,
    /// Largest value seen.
    pub max: f64,
}

impl MinMax {
    /// Fitted on `values`.
    #[must_use]
    pub fn fit(values: impl Iterator<Item = f64>) -> Self {
        let (mut min, mut max) = (f64::INFINITY, f64::NEG_INFINITY);
        for v in values {
            min = min.min(v);
            max = max.max(v);
        }
        Self { min, max }
    }

    /// Scaled value.
    #[must_use]
    pub fn apply(&self, v: f64) -> f64 {
        let span = self.max - self.min;
        if span > 0.0 {
            (v - self.min) / span
        } else {
            0.0
        }
    }

    /// Unscaled value.
    #[must_use]
    pub fn invert(&self, s: f64) -> f64 {
        self.min + s * (self.max - self.min)
    }
}

/// The share of `pred` equal to `truth` (0 for none).
#[must_use]
pub fn accuracy(pred: &[usize], truth: &[usize]) -> f64 {
    pred.iter().zip(truth).filter(|(a, b)| a == b).count() as f64 / truth.len().max(1) as f64
}

/// A stratified split: within each stratum (rows with the same key), `test_fraction` of the
/// rows (rounded, seeded shuffle) go to the test set. Returns (train, test) row indices.
pub fn stratified_split(
    strata: &[i64],
    test_fraction: f64,
    rng: &mut impl Rng,
) -> (Vec<usize>, Vec<usize>) {
    let mut keys: Vec<i64> = strata.to_vec();
    keys.sort_unstable();
    keys.dedup();
    let (mut train, mut test) = (Vec::new(), Vec::new());
    for k in keys {
        let mut rows: Vec<usize> = (0..strata.len()).filter(|i| strata[*i] == k).collect();
        rows.shuffle(rng);
        let n_test = (rows.len() as f64 * test_fraction).round() as usize;
        test.extend_from_slice(&rows[..n_test]);
        train.extend_from_slice(&rows[n_test..]);
    }
    train.sort_unstable();
    test.sort_unstable();
    (train, test)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn metrics_of_known_errors() {
        let m = regression(&[1.0, 2.0, 3.0, 4.0], &[1.0, 2.0, 3.0, 5.0]);
        assert!((m.rmse - 0.5).abs() < 1e-12);
        assert!((m.mae - 0.25).abs() < 1e-12);
        assert!((m.max_error - 1.0).abs() < 1e-12);
        assert!((m.mape - 6.25).abs() < 1e-9);
        assert!((m.r2 - 0.8).abs() < 1e-12);
        let s = MinMax::fit([2.0, 4.0].into_iter());
        assert!((s.apply(3.0) - 0.5).abs() < 1e-12 && (s.invert(0.5) - 3.0).abs() < 1e-12);
    }

    #[test]
    fn stratified_split_keeps_each_strata_share() {
        let strata: Vec<i64> = (0..100).map(|i| i64::from(i % 4 == 0)).collect();
        let mut rng = rand::rngs::StdRng::seed_from_u64(1);
        let (train, test) = stratified_split(&strata, 0.2, &mut rng);
        assert_eq!(train.len() + test.len(), 100);
        assert_eq!(test.iter().filter(|i| strata[**i] == 1).count(), 5);
        assert_eq!(test.iter().filter(|i| strata[**i] == 0).count(), 15);
    }
}
