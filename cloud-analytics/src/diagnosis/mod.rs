//! Seed 001's fault-diagnosis experiment on our drive-fault windows: BPNN, GA-BP, PSO-BP, SVM
//! and random forest (Table 3), confusion matrices, the hidden-node sweep, the GA fitness
//! curve, noise robustness and the multi-condition accuracy of Table 4.
//!
//! Per seed: a stratified 70 / 15 / 15 split (train / validation / test, by class); z-score
//! on the training rows with every value limited to 3 standard deviations (seed 001's 3-sigma
//! outlier treatment; our windows have no missing values to impute). Then
//! * **BPNN**: `n_features -> 6 -> 6`, sigmoid hidden, softmax outputs, uniform initial weights
//!   in `+-1/sqrt(fan-in)`, gradient descent lr 0.05 on mini-batches of 32, early stopping on
//!   the validation loss;
//! * **GA-BP**: the GA of [`crate::nn::ga`] (population 50, 300 generations, crossover 0.9,
//!   mutation 0.1, fitness `1 / (E + delta)` with `E` half the mean squared output error, the
//!   hidden count 4-15 in the chromosome) evaluating `E` on a stratified subset of the training
//!   rows ([`Settings::fitness_rows`]), then the same BP training from the fittest chromosome;
//! * **PSO-BP**: PSO (50 particles, 200 iterations, c1 1.5, c2 1.7, inertia 0.9 -> 0.4) over the
//!   6-hidden network's weights minimising the same `E`, then the same BP training;
//! * **SVM**: smartcore's one-vs-one RBF SVC on a stratified subsample of the training rows
//!   ([`Settings::svm_rows`]: its solver takes about a minute per fit at 2400 rows and its
//!   prediction milliseconds per sample), C chosen from {1, 10, 100} (within seed 001's
//!   `[0.1, 100]`) on validation rows, gamma `1 / n_features` (scikit-learn's `scale` for
//!   z-scored features);
//! * **RF**: smartcore's random forest, 100 trees, depth at most 10.
//!
//! Noise robustness: Gaussian noise added to every test feature at the given SNR (the noise
//! power of a feature is its power over the test rows divided by `10^(SNR/10)`). This is noise
//! in feature space, not in the raw signals (the data set keeps features only).

use std::time::Instant;

use models::mlp::Batch;
use models::Scaler;
use rand::{Rng, SeedableRng};
use rand_distr::{Distribution, Normal};
use serde::Serialize;

use crate::dataset::drive::Operating;
use crate::dataset::DriveSet;
use crate::nn::ga::Ga;
use crate::nn::logistic::{classification, Classification};
use crate::nn::metrics::stratified_split;
use crate::nn::pso::Pso;
use crate::nn::sgd::Sgd;

mod baselines;
mod nets;
mod report;

use baselines::{rf_run, svm_run};
use nets::net_predict;
pub use nets::{genes_to_weights, train_bpnn, train_ga_bp, train_pso_bp, TrainedNet, GENE_GAIN};
use report::summarize;
pub use report::{
    GaBpReport, ModelSummary, MODEL_NAMES, SEED_NOISE_5DB, SEED_TABLE_3, SEED_TABLE_4,
};

/// Classes.
pub const CLASSES: usize = 6;

/// The experiment's settings.
#[derive(Debug, Clone, PartialEq)]
pub struct Settings {
    /// Seeds (one run of every model per seed).
    pub seeds: Vec<u64>,
    /// Training rows the GA and PSO evaluate their error on (stratified).
    pub fitness_rows: usize,
    /// Training rows of the SVM (stratified).
    pub svm_rows: usize,
    /// Hidden nodes of BPNN and PSO-BP (seed 001's best count).
    pub hidden: usize,
    /// SNR levels of the noise test, dB.
    pub snr_db: Vec<f64>,
    /// Run the hidden-node sweep 4-15 (first seed; only with `bpnn` among the models).
    pub sweep: bool,
    /// GA settings.
    pub ga: Ga,
    /// PSO settings.
    pub pso: Pso,
    /// BP training.
    pub sgd: Sgd,
    /// Random-forest trees.
    pub trees: u16,
    /// The models to run (names of [`MODELS`]).
    pub models: Vec<String>,
}

impl Default for Settings {
    fn default() -> Self {
        let threads = crate::nn::cores();
        Self {
            seeds: vec![1, 2, 3],
            fitness_rows: 600,
            svm_rows: 1200,
            hidden: 6,
            snr_db: vec![20.0, 15.0, 10.0, 5.0],
            sweep: true,
            ga: Ga {
                threads,
                ..Ga::default()
            },
            pso: Pso {
                threads,
                ..Pso::default()
            },
            sgd: Sgd::default(),
            trees: 100,
            models: MODELS.iter().map(|m| (*m).to_owned()).collect(),
        }
    }
}

/// The models of Table 3.
pub const MODELS: [&str; 5] = ["bpnn", "ga_bp", "pso_bp", "svm", "random_forest"];

/// The rows of one seed, scaled.
#[derive(Debug, Clone)]
pub struct Prepared {
    /// Features per row.
    pub n_features: usize,
    /// The scaling fitted on the training rows.
    pub scaler: Scaler,
    /// Scaled training rows (flat), one-hot targets and classes.
    pub train: Rows,
    /// Validation rows.
    pub val: Rows,
    /// Test rows.
    pub test: Rows,
    /// The data-set index of every test row.
    pub test_index: Vec<usize>,
}

/// Scaled rows.
#[derive(Debug, Clone, Default)]
pub struct Rows {
    /// Features, row-major.
    pub x: Vec<f64>,
    /// One-hot targets, row-major.
    pub y: Vec<f64>,
    /// Classes.
    pub class: Vec<usize>,
}

impl Rows {
    fn len(&self) -> usize {
        self.class.len()
    }

    fn batch(&self) -> Batch<'_> {
        Batch {
            x: &self.x,
            y: &self.y,
            n: self.len(),
        }
    }

    /// A stratified subset of about `n` rows (all of them if fewer).
    fn subset(&self, n: usize, nf: usize, rng: &mut impl Rng) -> Rows {
        if n >= self.len() {
            return self.clone();
        }
        let strata: Vec<i64> = self.class.iter().map(|c| *c as i64).collect();
        let (_, keep) = stratified_split(&strata, n as f64 / self.len() as f64, rng);
        let mut out = Rows::default();
        for i in keep {
            out.x.extend_from_slice(&self.x[i * nf..(i + 1) * nf]);
            out.y
                .extend_from_slice(&self.y[i * CLASSES..(i + 1) * CLASSES]);
            out.class.push(self.class[i]);
        }
        out
    }
}

/// Splits and scales the data set for one seed.
#[must_use]
pub fn prepare(set: &DriveSet, seed: u64) -> Prepared {
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    let strata: Vec<i64> = set.class.iter().map(|c| *c as i64).collect();
    let (rest, test) = stratified_split(&strata, 0.15, &mut rng);
    let rest_strata: Vec<i64> = rest.iter().map(|i| strata[*i]).collect();
    let (train_r, val_r) = stratified_split(&rest_strata, 0.15 / 0.85, &mut rng);
    let train: Vec<usize> = train_r.iter().map(|i| rest[*i]).collect();
    let val: Vec<usize> = val_r.iter().map(|i| rest[*i]).collect();
    let nf = set.feature_names.len();
    let mut scaler = Scaler::z_score(train.iter().map(|i| set.features[*i].as_slice()), nf);
    scaler.clip = Some(3.0);
    let rows = |idx: &[usize]| {
        let mut r = Rows::default();
        let mut buf = Vec::with_capacity(nf);
        for &i in idx {
            scaler.apply_into(&set.features[i], &mut buf);
            r.x.extend_from_slice(&buf);
            let mut onehot = [0.0; CLASSES];
            onehot[set.class[i]] = 1.0;
            r.y.extend_from_slice(&onehot);
            r.class.push(set.class[i]);
        }
        r
    };
    Prepared {
        n_features: nf,
        train: rows(&train),
        val: rows(&val),
        test: rows(&test),
        test_index: test,
        scaler,
    }
}

/// One model's run on one seed.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModelRun {
    /// Test metrics.
    pub test: Classification,
    /// Test accuracy with noise at each SNR (same order as the settings).
    pub noise_accuracy: Vec<f64>,
    /// Test accuracy per operating condition ([`Operating::ALL`] order).
    pub condition_accuracy: Vec<f64>,
    /// Training time, ms.
    pub train_ms: f64,
    /// Inference time per sample, µs.
    pub inference_us: f64,
    /// Hidden nodes (networks).
    pub hidden: Option<usize>,
}

fn evaluate(
    prep: &Prepared,
    set: &DriveSet,
    snr_db: &[f64],
    seed: u64,
    predict: &Predict<'_>,
) -> Result<Evaluated, String> {
    let nf = prep.n_features;
    let n = prep.test.len();
    let t0 = Instant::now();
    let pred = predict(&prep.test.x, n)?;
    let inference_us = t0.elapsed().as_secs_f64() * 1e6 / n.max(1) as f64;
    let test = classification(&prep.test.class, &pred, CLASSES);
    let condition_accuracy = Operating::ALL
        .iter()
        .map(|o| {
            let rows: Vec<usize> = (0..n)
                .filter(|r| set.operating[prep.test_index[*r]] == *o)
                .collect();
            rows.iter()
                .filter(|r| pred[**r] == prep.test.class[**r])
                .count() as f64
                / rows.len().max(1) as f64
        })
        .collect();
    // Feature power over the test rows.
    let mut power = vec![0.0; nf];
    for row in prep.test.x.chunks(nf.max(1)) {
        for (p, v) in power.iter_mut().zip(row) {
            *p += v * v;
        }
    }
    let noise_accuracy = snr_db
        .iter()
        .map(|snr| {
            let mut rng = rand::rngs::StdRng::seed_from_u64(seed ^ snr.to_bits());
            let sigma: Vec<f64> = power
                .iter()
                .map(|p| (p / n.max(1) as f64 / 10f64.powf(snr / 10.0)).sqrt())
                .collect();
            let mut x = prep.test.x.clone();
            for r in 0..n {
                for k in 0..nf {
                    if let Ok(d) = Normal::new(0.0, sigma[k]) {
                        x[r * nf + k] += d.sample(&mut rng);
                    }
                }
            }
            let p = predict(&x, n)?;
            Ok(p.iter()
                .zip(&prep.test.class)
                .filter(|(a, b)| a == b)
                .count() as f64
                / n.max(1) as f64)
        })
        .collect::<Result<Vec<f64>, String>>()?;
    Ok((test, noise_accuracy, condition_accuracy, inference_us))
}

/// A model's predicted classes of `n` scaled rows.
type Predict<'a> = dyn Fn(&[f64], usize) -> Result<Vec<usize>, String> + 'a;

/// Test metrics, noise accuracies, condition accuracies, inference µs per sample.
type Evaluated = (Classification, Vec<f64>, Vec<f64>, f64);

/// The runs of one seed (model name, run) and the GA-BP network if it ran.
type SeedRuns = (Vec<(&'static str, ModelRun)>, Option<TrainedNet>);

/// Runs one seed of every model; `progress(model, stage, done, total)`.
pub fn run_seed(
    set: &DriveSet,
    settings: &Settings,
    seed: u64,
    progress: &mut dyn FnMut(&str, &str, usize, usize),
) -> Result<SeedRuns, String> {
    let prep = prepare(set, seed);
    let mut runs = Vec::new();
    let eval = |p: &Predict<'_>| evaluate(&prep, set, &settings.snr_db, seed, p);
    let net_run = |t: &TrainedNet| -> Result<ModelRun, String> {
        let (test, noise, cond, inf) = eval(&net_predict(&t.net))?;
        Ok(ModelRun {
            test,
            noise_accuracy: noise,
            condition_accuracy: cond,
            train_ms: t.train_ms,
            inference_us: inf,
            hidden: Some(t.net.n_hidden),
        })
    };
    let wanted = |m: &str| settings.models.iter().any(|x| x == m);
    let mut ga_net = None;
    if wanted("bpnn") {
        let bp = train_bpnn(&prep, settings.hidden, &settings.sgd, seed, |s, d, t| {
            progress("bpnn", s, d, t);
        });
        runs.push(("bpnn", net_run(&bp)?));
    }
    if wanted("ga_bp") {
        let ga = train_ga_bp(&prep, settings, seed, |s, d, t| progress("ga_bp", s, d, t));
        runs.push(("ga_bp", net_run(&ga)?));
        ga_net = Some(ga);
    }
    if wanted("pso_bp") {
        let pso = train_pso_bp(&prep, settings, seed, |s, d, t| progress("pso_bp", s, d, t));
        runs.push(("pso_bp", net_run(&pso)?));
    }
    if wanted("svm") {
        runs.push(("svm", svm_run(&prep, settings, seed, &eval, progress)?));
    }
    if wanted("random_forest") {
        runs.push((
            "random_forest",
            rf_run(&prep, settings, seed, &eval, progress)?,
        ));
    }
    Ok((runs, ga_net))
}

/// Runs the experiment; `progress(seed, model, stage, done, total)`.
pub fn ga_bp(
    set: &DriveSet,
    settings: &Settings,
    mut progress: impl FnMut(u64, &str, &str, usize, usize),
) -> Result<GaBpReport, String> {
    if set.features.len() < 60 {
        return Err(format!(
            "the drive-fault data set has {} windows; collect more (seed 001 uses 12,000)",
            set.features.len()
        ));
    }
    let mut per_model: Vec<(&str, Vec<ModelRun>)> = Vec::new();
    let mut curve = Vec::new();
    let mut deploy = None;
    let mut split = (0, 0, 0);
    for (si, &seed) in settings.seeds.iter().enumerate() {
        let (runs, ga) = run_seed(set, settings, seed, &mut |m, s, d, t| {
            progress(seed, m, s, d, t);
        })?;
        if si == 0 {
            let prep = prepare(set, seed);
            split = (prep.train.len(), prep.val.len(), prep.test.len());
            if let (Some(ga), Some((_, run))) = (ga, runs.iter().find(|r| r.0 == "ga_bp")) {
                curve.clone_from(&ga.curve);
                deploy = Some((ga.net, prep.scaler.clone(), run.test.clone()));
            }
        }
        for (name, r) in runs {
            match per_model.iter_mut().find(|m| m.0 == name) {
                Some(m) => m.1.push(r),
                None => per_model.push((name, vec![r])),
            }
        }
    }
    let mut sweep = Vec::new();
    if settings.sweep && settings.models.iter().any(|m| m == "bpnn") {
        let seed = settings.seeds.first().copied().unwrap_or(1);
        let prep = prepare(set, seed);
        for h in 4..=15 {
            let t = train_bpnn(&prep, h, &settings.sgd, seed, |s, d, tot| {
                progress(seed, &format!("sweep h={h}"), s, d, tot);
            });
            let pred = net_predict(&t.net)(&prep.test.x, prep.test.len())?;
            sweep.push((h, classification(&prep.test.class, &pred, CLASSES).accuracy));
        }
    }
    Ok(GaBpReport {
        rows: set.features.len(),
        split,
        seeds: settings.seeds.clone(),
        snr_db: settings.snr_db.clone(),
        models: per_model
            .iter()
            .map(|(n, r)| ((*n).to_owned(), summarize(r)))
            .collect(),
        ga_fitness_curve: curve,
        hidden_sweep: sweep,
        ga_bp_net: deploy,
    })
}
