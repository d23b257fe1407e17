//! Mini-batch gradient descent (seed 001's BP training: plain gradient descent, learning rate
//! 0.05) with early stopping on a validation set (seed 001 keeps 15 % of the data for it).

use rand::seq::SliceRandom;
use rand::Rng;

use super::mlp::{Batch, Mlp, Scratch};

/// Settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sgd {
    /// Learning rate.
    pub lr: f64,
    /// Rows per gradient step.
    pub batch: usize,
    /// Most epochs.
    pub epochs: usize,
    /// Stop after this many epochs without a better validation loss.
    pub patience: usize,
}

impl Default for Sgd {
    fn default() -> Self {
        Self {
            lr: 0.05,
            batch: 32,
            epochs: 150,
            patience: 12,
        }
    }
}

/// How a training run went.
#[derive(Debug, Clone, PartialEq)]
pub struct Trained {
    /// Epochs run.
    pub epochs: usize,
    /// The epoch whose parameters were kept (the best validation loss).
    pub best_epoch: usize,
    /// Validation loss per epoch.
    pub val_curve: Vec<f64>,
}

impl Sgd {
    /// Trains `net` on `train` (rows shuffled every epoch by `rng`), keeps the parameters of
    /// the epoch with the lowest loss on `val`; `progress(epoch, val_loss)` after each epoch.
    pub fn train(
        &self,
        net: &mut Mlp,
        train: &Batch<'_>,
        val: &Batch<'_>,
        rng: &mut impl Rng,
        mut progress: impl FnMut(usize, f64),
    ) -> Trained {
        let (n_in, n_out) = (net.n_in, net.n_out);
        let bs = self.batch.max(1);
        let mut order: Vec<usize> = (0..train.n).collect();
        let mut g = vec![0.0; net.params.len()];
        let mut scratch = Scratch::for_net(net);
        let (mut bx, mut by) = (
            Vec::with_capacity(bs * n_in),
            Vec::with_capacity(bs * n_out),
        );
        let mut best = (net.loss(val), net.params.clone(), 0);
        let mut curve = Vec::new();
        let mut epochs = 0;
        for epoch in 1..=self.epochs {
            epochs = epoch;
            order.shuffle(rng);
            for rows in order.chunks(bs) {
                bx.clear();
                by.clear();
                for &r in rows {
                    bx.extend_from_slice(&train.x[r * n_in..(r + 1) * n_in]);
                    by.extend_from_slice(&train.y[r * n_out..(r + 1) * n_out]);
                }
                let b = Batch {
                    x: &bx,
                    y: &by,
                    n: rows.len(),
                };
                net.loss_and_grad(&b, &mut g, &mut scratch);
                for (p, gi) in net.params.iter_mut().zip(&g) {
                    *p -= self.lr * gi;
                }
            }
            let v = net.loss(val);
            curve.push(v);
            progress(epoch, v);
            if v < best.0 {
                best = (v, net.params.clone(), epoch);
            } else if epoch - best.2 >= self.patience {
                break;
            }
        }
        net.params = best.1;
        Trained {
            epochs,
            best_epoch: best.2,
            val_curve: curve,
        }
    }
}
