//! Seed 000's Table 2 on our data: the BP network and the PSO-BP network predicting the gripper
//! current from the cable diameter and the opening, over several seeds.
//!
//! Per seed: a stratified 78/20 split by cable diameter, min-max scaling of inputs and target
//! to `[0, 1]` (fitted on the training rows), then
//! * BPNN: 2-10-1, `ReLU`, uniform initial weights in `[-1, 1]`, Adam lr 0.01, 500 epochs;
//! * PSO-BP: PSO (50 particles, 200 iterations, c1 1.5, c2 1.7, inertia 0.9 -> 0.4) over the
//!   same network's weights minimising the training MSE, then the same Adam training from the
//!   swarm's best.
//!
//! Metrics on the test rows in mA: R2, RMSE, MAE, MAPE, max error; mean and standard deviation
//! over the seeds.

use std::time::Instant;

use rand::{Rng, SeedableRng};
use serde::Serialize;

use crate::nn::metrics::{regression, stratified_split, MinMax, Regression};
use crate::nn::mlp::{Adam, Batch, Hidden, Mlp, Output};
use crate::nn::pso::Pso;

/// One data row: diameter (mm), opening (%), current (mA).
pub type Row = (f64, f64, f64);

/// Mean and standard deviation of a metric.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MeanStd {
    /// Mean over the seeds.
    pub mean: f64,
    /// Sample standard deviation.
    pub std: f64,
}

/// Mean and sample standard deviation of `v`.
#[must_use]
pub fn mean_std(v: &[f64]) -> MeanStd {
    let n = v.len().max(1) as f64;
    let mean = v.iter().sum::<f64>() / n;
    let std = if v.len() > 1 {
        (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt()
    } else {
        0.0
    };
    MeanStd { mean, std }
}

/// A model's results over the seeds.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModelReport {
    /// Per seed.
    pub per_seed: Vec<Regression>,
    /// R2.
    pub r2: MeanStd,
    /// RMSE, mA.
    pub rmse: MeanStd,
    /// MAE, mA.
    pub mae: MeanStd,
    /// MAPE, %.
    pub mape: MeanStd,
    /// Max error, mA.
    pub max_error: MeanStd,
    /// Training time per seed, ms.
    pub train_ms: MeanStd,
    /// Inference time per sample, µs.
    pub inference_us: f64,
}

fn report(per_seed: Vec<Regression>, train_ms: &[f64], inference_us: f64) -> ModelReport {
    let col = |f: fn(&Regression) -> f64| mean_std(&per_seed.iter().map(f).collect::<Vec<_>>());
    ModelReport {
        r2: col(|m| m.r2),
        rmse: col(|m| m.rmse),
        mae: col(|m| m.mae),
        mape: col(|m| m.mape),
        max_error: col(|m| m.max_error),
        train_ms: mean_std(train_ms),
        inference_us,
        per_seed,
    }
}

/// The whole experiment.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PsoBpReport {
    /// Rows used (damage runs already left out).
    pub rows: usize,
    /// Training rows per seed.
    pub train_rows: usize,
    /// Test rows per seed.
    pub test_rows: usize,
    /// Seeds.
    pub seeds: Vec<u64>,
    /// BPNN.
    pub bpnn: ModelReport,
    /// PSO-BP.
    pub pso_bp: ModelReport,
    /// PSO's best training MSE per iteration (first seed).
    pub pso_curve: Vec<f64>,
}

const HIDDEN: usize = 10;
const ADAM: Adam = Adam {
    lr: 0.01,
    epochs: 500,
};

fn net(params: Vec<f64>) -> Mlp {
    Mlp::new(2, HIDDEN, 1, Hidden::Relu, Output::Linear, params)
}

/// Seed 000's PSO-BP on scaled rows: PSO over the 2-10-1 network's weights minimising the
/// training MSE, then Adam from the swarm's best; `progress(iteration)` during the search.
/// Returns the network and PSO's best MSE per iteration.
pub fn fit_pso_bp(
    batch: &Batch<'_>,
    rng: &mut impl Rng,
    progress: impl FnMut(usize),
) -> (Mlp, Vec<f64>) {
    let n_params = Mlp::param_count(2, HIDDEN, 1);
    let probe = net(vec![0.0; n_params]);
    let found = Pso::default().minimize(n_params, |p| probe.loss_with(p, batch), rng, progress);
    let mut m = net(found.best);
    ADAM.train(&mut m, batch, |_, _| {});
    (m, found.curve)
}

/// Runs the experiment; `progress(seed_index, stage)` reports each finished stage.
#[must_use]
pub fn pso_bp(rows: &[Row], seeds: &[u64], mut progress: impl FnMut(usize, &str)) -> PsoBpReport {
    let strata: Vec<i64> = rows.iter().map(|r| (r.0 * 10.0).round() as i64).collect();
    let n_params = Mlp::param_count(2, HIDDEN, 1);
    let (mut bp, mut ps) = (Vec::new(), Vec::new());
    let (mut bp_ms, mut ps_ms) = (Vec::new(), Vec::new());
    let (mut bp_inf, mut ps_inf) = (0.0, 0.0);
    let mut curve = Vec::new();
    let (mut n_train, mut n_test) = (0, 0);
    for (si, &seed) in seeds.iter().enumerate() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
        let (train, test) = stratified_split(&strata, 20.0 / 98.0, &mut rng);
        n_train = train.len();
        n_test = test.len();
        let sd = MinMax::fit(train.iter().map(|i| rows[*i].0));
        let so = MinMax::fit(train.iter().map(|i| rows[*i].1));
        let sc = MinMax::fit(train.iter().map(|i| rows[*i].2));
        let x_of = |idx: &[usize]| -> Vec<f64> {
            idx.iter()
                .flat_map(|i| [sd.apply(rows[*i].0), so.apply(rows[*i].1)])
                .collect()
        };
        let (xt, yt): (Vec<f64>, Vec<f64>) = (
            x_of(&train),
            train.iter().map(|i| sc.apply(rows[*i].2)).collect(),
        );
        let xs = x_of(&test);
        let truth: Vec<f64> = test.iter().map(|i| rows[*i].2).collect();
        let batch = Batch {
            x: &xt,
            y: &yt,
            n: train.len(),
        };
        let evaluate = |m: &Mlp| -> (Regression, f64) {
            let t0 = Instant::now();
            let pred: Vec<f64> = (0..test.len())
                .map(|k| sc.invert(m.predict(&xs[2 * k..2 * k + 2])[0]))
                .collect();
            let us = t0.elapsed().as_secs_f64() * 1e6 / test.len().max(1) as f64;
            (regression(&truth, &pred), us)
        };
        // BPNN from random weights.
        let t0 = Instant::now();
        let init: Vec<f64> = (0..n_params).map(|_| rng.random_range(-1.0..1.0)).collect();
        let mut m = net(init);
        ADAM.train(&mut m, &batch, |_, _| {});
        bp_ms.push(t0.elapsed().as_secs_f64() * 1e3);
        let (metrics, us) = evaluate(&m);
        bp.push(metrics);
        bp_inf += us;
        progress(si, "bpnn");
        // PSO-BP.
        let t0 = Instant::now();
        let (m, pso_curve) = fit_pso_bp(&batch, &mut rng, |_| {});
        if si == 0 {
            curve = pso_curve;
        }
        ps_ms.push(t0.elapsed().as_secs_f64() * 1e3);
        let (metrics, us) = evaluate(&m);
        ps.push(metrics);
        ps_inf += us;
        progress(si, "pso-bp");
    }
    let k = seeds.len().max(1) as f64;
    PsoBpReport {
        rows: rows.len(),
        train_rows: n_train,
        test_rows: n_test,
        seeds: seeds.to_vec(),
        bpnn: report(bp, &bp_ms, bp_inf / k),
        pso_bp: report(ps, &ps_ms, ps_inf / k),
        pso_curve: curve,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pso_bp_learns_a_gripper_like_surface() {
        // The shape of seed 000's data: current rises with interference (d - gap)^1.5.
        let mut rows = Vec::new();
        for i in 0..11 {
            for j in 1..=10 {
                let d = 0.5 + 0.3 * f64::from(i);
                let o = 10.0 * f64::from(j);
                let gap = o / 100.0 * 4.0;
                let c = 10.0 + 0.08 * o + 18.0 * (d - gap).max(0.0).powf(1.5);
                if c <= 55.0 {
                    rows.push((d, o, c));
                }
            }
        }
        let r = pso_bp(&rows, &[1, 2], |_, _| {});
        assert_eq!(r.train_rows + r.test_rows, rows.len());
        assert!(r.pso_bp.r2.mean > 0.9, "{:?}", r.pso_bp.r2);
        assert!(r.pso_curve.windows(2).all(|w| w[1] <= w[0]));
    }
}

/// The drive-fault baseline: multinomial logistic regression on the z-scored features.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BaselineReport {
    /// Windows.
    pub rows: usize,
    /// Training / test windows.
    pub train_rows: usize,
    /// Test windows.
    pub test_rows: usize,
    /// Test metrics.
    pub test: crate::nn::logistic::Classification,
    /// Test accuracy on incipient faults (severity below 0.3, F0 excluded).
    pub incipient_accuracy: f64,
    /// Test accuracy on developed faults (severity 0.3 and above).
    pub developed_accuracy: f64,
    /// Training time, ms.
    pub train_ms: f64,
}

/// One drive-fault window: features, class, severity.
pub type Window = (Vec<f64>, usize, f64);

/// Trains and tests the baseline on the drive-fault set: split by episode as the diagnosis
/// experiment's seed `seed` (its training and validation windows train, its test windows test).
#[must_use]
pub fn drive_baseline(set: &crate::dataset::DriveSet, seed: u64) -> BaselineReport {
    let all: Vec<usize> = (0..set.features.len()).collect();
    let [mut train, val, test] = crate::diagnosis::episode_split(set, &all, seed);
    train.extend(val);
    train.sort_unstable();
    let windows: Vec<Window> = (0..set.features.len())
        .map(|i| (set.features[i].clone(), set.class[i], set.severity[i]))
        .collect();
    baseline_on(&windows, &train, &test)
}

fn baseline_on(windows: &[Window], train: &[usize], test: &[usize]) -> BaselineReport {
    use crate::nn::logistic::{classification, Logistic};
    let (train, test) = (train.to_vec(), test.to_vec());
    let nf = windows.first().map_or(0, |w| w.0.len());
    // z-score on the training rows.
    let mut mean = vec![0.0; nf];
    let mut sd = vec![0.0; nf];
    for i in &train {
        for (m, v) in mean.iter_mut().zip(&windows[*i].0) {
            *m += v;
        }
    }
    for m in &mut mean {
        *m /= train.len().max(1) as f64;
    }
    for i in &train {
        for (k, v) in windows[*i].0.iter().enumerate() {
            sd[k] += (v - mean[k]).powi(2);
        }
    }
    for s in &mut sd {
        *s = (*s / train.len().max(1) as f64).sqrt().max(1e-12);
    }
    let z = |idx: &[usize]| -> Vec<f64> {
        idx.iter()
            .flat_map(|i| {
                windows[*i]
                    .0
                    .iter()
                    .enumerate()
                    .map(|(k, v)| (v - mean[k]) / sd[k])
                    .collect::<Vec<_>>()
            })
            .collect()
    };
    let (xt, xs) = (z(&train), z(&test));
    let yt: Vec<usize> = train.iter().map(|i| windows[*i].1).collect();
    let t0 = Instant::now();
    let model = Logistic::train(&xt, &yt, nf, 6, 0.05, 300, 1e-4);
    let train_ms = t0.elapsed().as_secs_f64() * 1e3;
    let pred: Vec<usize> = (0..test.len())
        .map(|r| model.predict(&xs[r * nf..(r + 1) * nf]))
        .collect();
    let truth: Vec<usize> = test.iter().map(|i| windows[*i].1).collect();
    let acc = |keep: &dyn Fn(usize) -> bool| {
        let sel: Vec<usize> = (0..test.len()).filter(|r| keep(*r)).collect();
        sel.iter().filter(|r| pred[**r] == truth[**r]).count() as f64 / sel.len().max(1) as f64
    };
    let sev = |r: usize| windows[test[r]].2;
    BaselineReport {
        rows: windows.len(),
        train_rows: train.len(),
        test_rows: test.len(),
        test: classification(&truth, &pred, 6),
        incipient_accuracy: acc(&|r| truth[r] != 0 && sev(r) < 0.3),
        developed_accuracy: acc(&|r| truth[r] != 0 && sev(r) >= 0.3),
        train_ms,
    }
}

mod report;
pub use report::write_report;
