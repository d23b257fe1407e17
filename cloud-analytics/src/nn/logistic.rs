//! Multinomial logistic regression (softmax of a linear map), trained by full-batch Adam: the
//! simple baseline that shows how much headroom the drive-fault data leaves for the seeds'
//! networks.

/// A trained model: `weights` is `n_classes x (n_features + 1)` (the last column is the bias).
#[derive(Debug, Clone, PartialEq)]
pub struct Logistic {
    /// Features.
    pub n_features: usize,
    /// Classes.
    pub n_classes: usize,
    /// Row-major weights with the bias last.
    pub weights: Vec<f64>,
}

impl Logistic {
    /// Class probabilities of one row.
    #[must_use]
    pub fn predict_proba(&self, x: &[f64]) -> Vec<f64> {
        let d = self.n_features + 1;
        let mut z: Vec<f64> = (0..self.n_classes)
            .map(|c| {
                let w = &self.weights[c * d..(c + 1) * d];
                w[..self.n_features]
                    .iter()
                    .zip(x)
                    .map(|(a, b)| a * b)
                    .sum::<f64>()
                    + w[self.n_features]
            })
            .collect();
        let m = z.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let mut s = 0.0;
        for v in &mut z {
            *v = (*v - m).exp();
            s += *v;
        }
        for v in &mut z {
            *v /= s;
        }
        z
    }

    /// The most probable class.
    #[must_use]
    pub fn predict(&self, x: &[f64]) -> usize {
        let p = self.predict_proba(x);
        (0..p.len())
            .max_by(|a, b| p[*a].total_cmp(&p[*b]))
            .unwrap_or(0)
    }

    /// Trains on rows `x` (`n x n_features`, row-major) with labels `y` by Adam with an L2
    /// penalty `l2`.
    #[must_use]
    pub fn train(
        x: &[f64],
        y: &[usize],
        n_features: usize,
        n_classes: usize,
        lr: f64,
        epochs: usize,
        l2: f64,
    ) -> Self {
        let d = n_features + 1;
        let n = y.len().max(1);
        let mut model = Self {
            n_features,
            n_classes,
            weights: vec![0.0; n_classes * d],
        };
        let len = model.weights.len();
        let (mut m, mut v, mut g) = (vec![0.0; len], vec![0.0; len], vec![0.0; len]);
        for epoch in 1..=epochs {
            g.fill(0.0);
            for (r, &label) in y.iter().enumerate() {
                let row = &x[r * n_features..(r + 1) * n_features];
                let p = model.predict_proba(row);
                for c in 0..n_classes {
                    let err = p[c] - f64::from(u8::from(c == label));
                    let gw = &mut g[c * d..(c + 1) * d];
                    for (gi, xi) in gw[..n_features].iter_mut().zip(row) {
                        *gi += err * xi;
                    }
                    gw[n_features] += err;
                }
            }
            let (b1, b2) = (0.9_f64, 0.999_f64);
            let (c1, c2) = (1.0 - b1.powi(epoch as i32), 1.0 - b2.powi(epoch as i32));
            for i in 0..len {
                let gi = g[i] / n as f64 + l2 * model.weights[i];
                m[i] = b1 * m[i] + (1.0 - b1) * gi;
                v[i] = b2 * v[i] + (1.0 - b2) * gi * gi;
                model.weights[i] -= lr * (m[i] / c1) / ((v[i] / c2).sqrt() + 1e-8);
            }
        }
        model
    }
}

/// Accuracy, macro precision, recall and F1, and the confusion matrix (rows: truth).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Classification {
    /// Fraction correct.
    pub accuracy: f64,
    /// Mean over classes of precision.
    pub macro_precision: f64,
    /// Mean over classes of recall.
    pub macro_recall: f64,
    /// Mean over classes of F1.
    pub macro_f1: f64,
    /// `confusion[truth][predicted]`.
    pub confusion: Vec<Vec<usize>>,
}

/// Classification metrics of `pred` against `truth` over `k` classes.
#[must_use]
pub fn classification(truth: &[usize], pred: &[usize], k: usize) -> Classification {
    let mut confusion = vec![vec![0usize; k]; k];
    for (t, p) in truth.iter().zip(pred) {
        confusion[*t][*p] += 1;
    }
    let correct: usize = (0..k).map(|c| confusion[c][c]).sum();
    let (mut ps, mut rs, mut fs) = (0.0, 0.0, 0.0);
    for c in 0..k {
        let tp = confusion[c][c] as f64;
        let predicted: usize = (0..k).map(|t| confusion[t][c]).sum();
        let actual: usize = confusion[c].iter().sum();
        let p = if predicted > 0 {
            tp / predicted as f64
        } else {
            0.0
        };
        let r = if actual > 0 { tp / actual as f64 } else { 0.0 };
        ps += p;
        rs += r;
        fs += if p + r > 0.0 {
            2.0 * p * r / (p + r)
        } else {
            0.0
        };
    }
    let kf = k.max(1) as f64;
    Classification {
        accuracy: correct as f64 / truth.len().max(1) as f64,
        macro_precision: ps / kf,
        macro_recall: rs / kf,
        macro_f1: fs / kf,
        confusion,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn separates_three_linear_classes_and_scores_them() {
        let (mut x, mut y) = (Vec::new(), Vec::new());
        for i in 0..300 {
            let c = i % 3;
            let t = i as f64 * 0.01;
            x.extend([c as f64 + 0.2 * t.sin(), -(c as f64) + 0.2 * t.cos()]);
            y.push(c);
        }
        let m = Logistic::train(&x, &y, 2, 3, 0.1, 300, 0.0);
        let pred: Vec<usize> = (0..300).map(|r| m.predict(&x[2 * r..2 * r + 2])).collect();
        let s = classification(&y, &pred, 3);
        assert!(s.accuracy > 0.95, "{s:?}");
        let perfect = classification(&[0, 1, 1], &[0, 1, 1], 2);
        assert!((perfect.macro_f1 - 1.0).abs() < 1e-12);
        let half = classification(&[0, 0, 1, 1], &[0, 1, 1, 1], 2);
        assert!((half.accuracy - 0.75).abs() < 1e-12);
        assert_eq!(half.confusion, vec![vec![1, 1], vec![0, 2]]);
    }
}
