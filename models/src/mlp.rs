//! A one-hidden-layer perceptron (the seeds' BP neural network), written for speed: flat
//! parameter vectors (so PSO and GA search the same vector that back-propagation trains),
//! full-batch gradients, no allocation in the training loop.

use serde::{Deserialize, Serialize};

/// Hidden-layer activation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Hidden {
    /// `max(0, x)` (seed 000's regressor).
    Relu,
    /// `1 / (1 + e^-x)` (seed 001's classifier).
    Sigmoid,
}

/// Output layer and loss.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Output {
    /// Linear outputs, mean squared error.
    Linear,
    /// Softmax over the classes, cross-entropy.
    Softmax,
}

/// The network: `n_in -> n_hidden -> n_out`. Parameters, flat: `w1` (hidden x in, row-major),
/// `b1` (hidden), `w2` (out x hidden), `b2` (out).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Mlp {
    /// Inputs.
    pub n_in: usize,
    /// Hidden nodes.
    pub n_hidden: usize,
    /// Outputs.
    pub n_out: usize,
    /// Hidden activation.
    pub hidden: Hidden,
    /// Output layer.
    pub output: Output,
    /// The parameters.
    pub params: Vec<f64>,
}

/// A data set in row-major form: `x` is `n x n_in`, `y` is `n x n_out` (one-hot for classes).
#[derive(Debug, Clone, PartialEq)]
pub struct Batch<'a> {
    /// Inputs.
    pub x: &'a [f64],
    /// Targets.
    pub y: &'a [f64],
    /// Rows.
    pub n: usize,
}

impl Mlp {
    /// Number of parameters of a `n_in -> n_hidden -> n_out` network.
    #[must_use]
    pub fn param_count(n_in: usize, n_hidden: usize, n_out: usize) -> usize {
        n_hidden * n_in + n_hidden + n_out * n_hidden + n_out
    }

    /// A network with the given parameters (`params.len()` must be [`Mlp::param_count`]).
    #[must_use]
    pub fn new(
        n_in: usize,
        n_hidden: usize,
        n_out: usize,
        hidden: Hidden,
        output: Output,
        params: Vec<f64>,
    ) -> Self {
        debug_assert_eq!(params.len(), Self::param_count(n_in, n_hidden, n_out));
        Self {
            n_in,
            n_hidden,
            n_out,
            hidden,
            output,
            params,
        }
    }

    /// Where `b1`, `w2` and `b2` start in the flat parameters.
    fn split(&self) -> (usize, usize, usize) {
        let w1 = self.n_hidden * self.n_in;
        let b1 = w1 + self.n_hidden;
        let w2 = b1 + self.n_out * self.n_hidden;
        (w1, b1, w2)
    }

    /// Hidden activations of one input row into `h`, outputs into `out`.
    pub fn forward_into(&self, x: &[f64], h: &mut [f64], out: &mut [f64]) {
        forward(self, &self.params, x, h, out);
    }

    /// Outputs of one input row.
    #[must_use]
    pub fn predict(&self, x: &[f64]) -> Vec<f64> {
        let mut h = vec![0.0; self.n_hidden];
        let mut out = vec![0.0; self.n_out];
        self.forward_into(x, &mut h, &mut out);
        out
    }

    /// Mean loss over a batch with parameters `p` (MSE, or cross-entropy for softmax).
    #[must_use]
    pub fn loss_with(&self, p: &[f64], b: &Batch<'_>) -> f64 {
        let mut h = vec![0.0; self.n_hidden];
        let mut out = vec![0.0; self.n_out];
        let mut total = 0.0;
        for r in 0..b.n {
            let x = &b.x[r * self.n_in..(r + 1) * self.n_in];
            let y = &b.y[r * self.n_out..(r + 1) * self.n_out];
            forward(self, p, x, &mut h, &mut out);
            total += row_loss(self.output, &out, y);
        }
        total / b.n.max(1) as f64
    }

    /// Seed 001's error `E`: half the mean (over rows) squared distance between the outputs
    /// (probabilities for softmax) and the targets, with parameters `p`.
    #[must_use]
    pub fn half_mse_with(&self, p: &[f64], b: &Batch<'_>) -> f64 {
        let mut h = vec![0.0; self.n_hidden];
        let mut out = vec![0.0; self.n_out];
        let mut total = 0.0;
        for r in 0..b.n {
            let x = &b.x[r * self.n_in..(r + 1) * self.n_in];
            let y = &b.y[r * self.n_out..(r + 1) * self.n_out];
            forward(self, p, x, &mut h, &mut out);
            total += out
                .iter()
                .zip(y)
                .map(|(o, t)| (o - t) * (o - t))
                .sum::<f64>();
        }
        0.5 * total / b.n.max(1) as f64
    }

    /// Mean loss with the network's own parameters.
    #[must_use]
    pub fn loss(&self, b: &Batch<'_>) -> f64 {
        self.loss_with(&self.params, b)
    }

    /// Mean loss and its gradient (into `grad`) over a batch, by back-propagation.
    pub fn loss_and_grad(&self, b: &Batch<'_>, grad: &mut [f64], scratch: &mut Scratch) -> f64 {
        let (b1_at, w2_at, b2_at) = self.split();
        grad.fill(0.0);
        let p = &self.params;
        let mut total = 0.0;
        for r in 0..b.n {
            let x = &b.x[r * self.n_in..(r + 1) * self.n_in];
            let y = &b.y[r * self.n_out..(r + 1) * self.n_out];
            forward(self, p, x, &mut scratch.h, &mut scratch.out);
            total += row_loss(self.output, &scratch.out, y);
            // dL/dz2: (out - y) for both MSE (halved, times 2 below) and softmax cross-entropy.
            let scale = match self.output {
                Output::Linear => 2.0 / self.n_out as f64,
                Output::Softmax => 1.0,
            };
            for k in 0..self.n_out {
                scratch.d_out[k] = scale * (scratch.out[k] - y[k]);
            }
            for j in 0..self.n_hidden {
                let mut s = 0.0;
                for k in 0..self.n_out {
                    s += p[w2_at + k * self.n_hidden + j] * scratch.d_out[k];
                    grad[w2_at + k * self.n_hidden + j] += scratch.d_out[k] * scratch.h[j];
                }
                let hj = scratch.h[j];
                let dact = match self.hidden {
                    Hidden::Relu => f64::from(u8::from(hj > 0.0)),
                    Hidden::Sigmoid => hj * (1.0 - hj),
                };
                let dz = s * dact;
                for i in 0..self.n_in {
                    grad[j * self.n_in + i] += dz * x[i];
                }
                grad[b1_at + j] += dz;
            }
            for k in 0..self.n_out {
                grad[b2_at + k] += scratch.d_out[k];
            }
        }
        let inv = 1.0 / b.n.max(1) as f64;
        for g in grad.iter_mut() {
            *g *= inv;
        }
        total * inv
    }
}

/// Buffers of one forward/backward pass.
#[derive(Debug, Clone)]
pub struct Scratch {
    h: Vec<f64>,
    out: Vec<f64>,
    d_out: Vec<f64>,
}

impl Scratch {
    /// Buffers for `net`.
    #[must_use]
    pub fn for_net(net: &Mlp) -> Self {
        Self {
            h: vec![0.0; net.n_hidden],
            out: vec![0.0; net.n_out],
            d_out: vec![0.0; net.n_out],
        }
    }
}

/// `a . b` with four independent accumulators, so the compiler can keep them in SIMD lanes
/// (a single running sum is a dependency chain it may not reorder).
#[inline]
#[must_use]
pub fn dot(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    let (a, b) = (&a[..n], &b[..n]);
    let mut acc = [0.0_f64; 4];
    let chunks = n / 4;
    for c in 0..chunks {
        let i = 4 * c;
        acc[0] += a[i] * b[i];
        acc[1] += a[i + 1] * b[i + 1];
        acc[2] += a[i + 2] * b[i + 2];
        acc[3] += a[i + 3] * b[i + 3];
    }
    let mut tail = 0.0;
    for i in 4 * chunks..n {
        tail += a[i] * b[i];
    }
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
}

fn forward(net: &Mlp, p: &[f64], x: &[f64], h: &mut [f64], out: &mut [f64]) {
    let (b1_at, w2_at, b2_at) = net.split();
    for j in 0..net.n_hidden {
        let z = p[b1_at + j] + dot(&p[j * net.n_in..(j + 1) * net.n_in], x);
        h[j] = match net.hidden {
            Hidden::Relu => z.max(0.0),
            Hidden::Sigmoid => 1.0 / (1.0 + (-z).exp()),
        };
    }
    for k in 0..net.n_out {
        let w = &p[w2_at + k * net.n_hidden..w2_at + (k + 1) * net.n_hidden];
        let mut z = p[b2_at + k];
        for (wj, hj) in w.iter().zip(h.iter()) {
            z += wj * hj;
        }
        out[k] = z;
    }
    if net.output == Output::Softmax {
        let m = out.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let mut sum = 0.0;
        for o in out.iter_mut() {
            *o = (*o - m).exp();
            sum += *o;
        }
        for o in out.iter_mut() {
            *o /= sum;
        }
    }
}

fn row_loss(output: Output, out: &[f64], y: &[f64]) -> f64 {
    match output {
        Output::Linear => {
            out.iter()
                .zip(y)
                .map(|(o, t)| (o - t) * (o - t))
                .sum::<f64>()
                / out.len() as f64
        }
        Output::Softmax => -out
            .iter()
            .zip(y)
            .map(|(o, t)| if *t > 0.0 { t * o.max(1e-12).ln() } else { 0.0 })
            .sum::<f64>(),
    }
}

/// Adam (Kingma and Ba), full batch.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Adam {
    /// Learning rate.
    pub lr: f64,
    /// Epochs.
    pub epochs: usize,
}

/// Plain gradient descent, full batch.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gd {
    /// Learning rate.
    pub lr: f64,
    /// Epochs.
    pub epochs: usize,
}

impl Adam {
    /// Trains `net` on `b`; `progress` is called after every epoch with the loss.
    ///
    /// # Example
    ///
    /// A 1-8-1 sigmoid network learns `y = x²` on [-1, 1]:
    ///
    /// ```
    /// use models::mlp::{Adam, Batch, Hidden, Mlp, Output};
    ///
    /// let x: Vec<f64> = (0..41).map(|i| f64::from(i) / 20.0 - 1.0).collect();
    /// let y: Vec<f64> = x.iter().map(|v| v * v).collect();
    /// let batch = Batch { x: &x, y: &y, n: x.len() };
    /// // Small deterministic starting weights (the seeds' trainers draw them from a seeded RNG).
    /// let n = Mlp::param_count(1, 8, 1);
    /// let params = (0..n).map(|i| 0.5 * (f64::from(i as u32) * 0.7).sin()).collect();
    /// let mut net = Mlp::new(1, 8, 1, Hidden::Sigmoid, Output::Linear, params);
    /// let before = net.loss(&batch);
    /// let after = Adam { lr: 0.05, epochs: 2000 }.train(&mut net, &batch, |_, _| {});
    /// assert!(after < before / 20.0, "{before} -> {after}");
    /// assert!((net.predict(&[0.5])[0] - 0.25).abs() < 0.05);
    /// ```
    pub fn train(&self, net: &mut Mlp, b: &Batch<'_>, mut progress: impl FnMut(usize, f64)) -> f64 {
        let n = net.params.len();
        let (mut m, mut v, mut g) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        let mut scratch = Scratch::for_net(net);
        let (b1, b2, eps) = (0.9_f64, 0.999_f64, 1e-8);
        let mut loss = f64::NAN;
        for epoch in 1..=self.epochs {
            loss = net.loss_and_grad(b, &mut g, &mut scratch);
            let (c1, c2) = (1.0 - b1.powi(epoch as i32), 1.0 - b2.powi(epoch as i32));
            for i in 0..n {
                m[i] = b1 * m[i] + (1.0 - b1) * g[i];
                v[i] = b2 * v[i] + (1.0 - b2) * g[i] * g[i];
                net.params[i] -= self.lr * (m[i] / c1) / ((v[i] / c2).sqrt() + eps);
            }
            progress(epoch, loss);
        }
        loss
    }
}

impl Gd {
    /// Trains `net` on `b`; `progress` is called after every epoch with the loss.
    pub fn train(&self, net: &mut Mlp, b: &Batch<'_>, mut progress: impl FnMut(usize, f64)) -> f64 {
        let mut g = vec![0.0; net.params.len()];
        let mut scratch = Scratch::for_net(net);
        let mut loss = f64::NAN;
        for epoch in 1..=self.epochs {
            loss = net.loss_and_grad(b, &mut g, &mut scratch);
            for (p, gi) in net.params.iter_mut().zip(&g) {
                *p -= self.lr * gi;
            }
            progress(epoch, loss);
        }
        loss
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    fn random_params(n: usize, seed: u64) -> Vec<f64> {
        let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
        (0..n).map(|_| rng.random_range(-0.5..0.5)).collect()
    }

    #[test]
    fn gradients_match_finite_differences() {
        for (hidden, output, n_out) in [
            (Hidden::Relu, Output::Linear, 1),
            (Hidden::Sigmoid, Output::Softmax, 3),
        ] {
            let n = Mlp::param_count(2, 5, n_out);
            let net = Mlp::new(2, 5, n_out, hidden, output, random_params(n, 1));
            let x = [0.3, -0.7, 0.9, 0.1, -0.2, 0.5];
            let y: Vec<f64> = if n_out == 1 {
                vec![0.4, -0.1, 0.8]
            } else {
                vec![1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
            };
            let b = Batch { x: &x, y: &y, n: 3 };
            let mut g = vec![0.0; n];
            net.loss_and_grad(&b, &mut g, &mut Scratch::for_net(&net));
            for i in 0..n {
                let mut p = net.params.clone();
                p[i] += 1e-6;
                let up = net.loss_with(&p, &b);
                p[i] -= 2e-6;
                let down = net.loss_with(&p, &b);
                let fd = (up - down) / 2e-6;
                assert!((fd - g[i]).abs() < 1e-5, "param {i}: {fd} vs {}", g[i]);
            }
        }
    }

    #[test]
    fn adam_fits_a_smooth_function() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(2);
        let (mut x, mut y) = (Vec::new(), Vec::new());
        for _ in 0..200 {
            let (a, c): (f64, f64) = (rng.random_range(0.0..1.0), rng.random_range(0.0..1.0));
            x.extend([a, c]);
            y.push(0.5 * a * a + 0.3 * c);
        }
        let b = Batch {
            x: &x,
            y: &y,
            n: 200,
        };
        let n = Mlp::param_count(2, 10, 1);
        let mut net = Mlp::new(2, 10, 1, Hidden::Relu, Output::Linear, random_params(n, 3));
        let before = net.loss(&b);
        let after = Adam {
            lr: 0.01,
            epochs: 500,
        }
        .train(&mut net, &b, |_, _| {});
        assert!(after < before / 20.0 && after < 1e-3, "{before} -> {after}");
    }
}
