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

use models::mlp::{Batch, Hidden, Mlp, Output};
use models::Scaler;
use rand::{Rng, SeedableRng};
use rand_distr::{Distribution, Normal};
use serde::Serialize;

use crate::dataset::drive::Operating;
use crate::dataset::DriveSet;
use crate::experiment::{mean_std, MeanStd};
use crate::nn::ga::{decode, Ga};
use crate::nn::logistic::{classification, Classification};
use crate::nn::metrics::stratified_split;
use crate::nn::pso::Pso;
use crate::nn::sgd::Sgd;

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

fn net_predict(net: &Mlp) -> impl Fn(&[f64], usize) -> Result<Vec<usize>, String> + '_ {
    move |x, n| {
        let nf = net.n_in;
        Ok((0..n)
            .map(|r| {
                let p = net.predict(&x[r * nf..(r + 1) * nf]);
                p.iter()
                    .enumerate()
                    .max_by(|a, b| a.1.total_cmp(b.1))
                    .map_or(0, |(k, _)| k)
            })
            .collect())
    }
}

fn initial(nf: usize, hidden: usize, rng: &mut impl Rng) -> Vec<f64> {
    let mut p = Vec::with_capacity(Mlp::param_count(nf, hidden, CLASSES));
    let b1 = 1.0 / (nf as f64).sqrt();
    let b2 = 1.0 / (hidden as f64).sqrt();
    p.extend((0..hidden * nf).map(|_| rng.random_range(-b1..b1)));
    p.extend((0..hidden).map(|_| 0.0));
    p.extend((0..CLASSES * hidden).map(|_| rng.random_range(-b2..b2)));
    p.extend((0..CLASSES).map(|_| 0.0));
    p
}

/// The weights a GA chromosome or PSO position in `[-1, 1]` stands for: each layer's genes
/// scaled by `GENE_GAIN / sqrt(fan-in)`, so that a random chromosome is a network whose
/// sigmoids are not saturated (with 180 inputs, unscaled weights of +-1 drive every hidden
/// node to 0 or 1, and neither the search nor BP recovers from there).
#[must_use]
pub fn genes_to_weights(genes: &[f64], nf: usize, hidden: usize) -> Vec<f64> {
    let (s1, s2) = (
        GENE_GAIN / (nf as f64).sqrt(),
        GENE_GAIN / (hidden.max(1) as f64).sqrt(),
    );
    let layer1 = hidden * nf + hidden;
    genes
        .iter()
        .enumerate()
        .map(|(i, g)| g * if i < layer1 { s1 } else { s2 })
        .collect()
}

/// See [`genes_to_weights`].
pub const GENE_GAIN: f64 = 3.0;

fn classifier(nf: usize, hidden: usize, params: Vec<f64>) -> Mlp {
    Mlp::new(
        nf,
        hidden,
        CLASSES,
        Hidden::Sigmoid,
        Output::Softmax,
        params,
    )
}

/// A trained network and how it was found.
#[derive(Debug, Clone)]
pub struct TrainedNet {
    /// The network.
    pub net: Mlp,
    /// Training time, ms.
    pub train_ms: f64,
    /// The GA's best fitness per generation, or PSO's best error per iteration.
    pub curve: Vec<f64>,
}

/// Trains a BPNN with `hidden` nodes.
pub fn train_bpnn(
    prep: &Prepared,
    hidden: usize,
    sgd: &Sgd,
    seed: u64,
    mut progress: impl FnMut(&str, usize, usize),
) -> TrainedNet {
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    let t0 = Instant::now();
    let mut net = classifier(
        prep.n_features,
        hidden,
        initial(prep.n_features, hidden, &mut rng),
    );
    sgd.train(
        &mut net,
        &prep.train.batch(),
        &prep.val.batch(),
        &mut rng,
        |e, _| progress("BP", e, sgd.epochs),
    );
    TrainedNet {
        net,
        train_ms: t0.elapsed().as_secs_f64() * 1e3,
        curve: Vec::new(),
    }
}

/// Trains GA-BP: the GA over hidden count and weights, then BP from the fittest.
pub fn train_ga_bp(
    prep: &Prepared,
    settings: &Settings,
    seed: u64,
    mut progress: impl FnMut(&str, usize, usize),
) -> TrainedNet {
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed ^ 0x6a);
    let t0 = Instant::now();
    let nf = prep.n_features;
    let fit = prep.train.subset(settings.fitness_rows, nf, &mut rng);
    let fb = fit.batch();
    let ga = settings.ga;
    let max_h = ga.hidden.1.max(ga.hidden.0);
    let evolved = ga.evolve(
        nf,
        CLASSES,
        |h, p| {
            let w = genes_to_weights(p, nf, h);
            classifier(nf, h, w.clone()).half_mse_with(&w, &fb)
        },
        &mut rng,
        |g| progress("GA", g, ga.generations),
    );
    let params = genes_to_weights(
        &decode(&evolved.best, nf, max_h, CLASSES),
        nf,
        evolved.best.hidden,
    );
    let mut net = classifier(nf, evolved.best.hidden, params);
    settings.sgd.train(
        &mut net,
        &prep.train.batch(),
        &prep.val.batch(),
        &mut rng,
        |e, _| progress("BP", e, settings.sgd.epochs),
    );
    TrainedNet {
        net,
        train_ms: t0.elapsed().as_secs_f64() * 1e3,
        curve: evolved.fitness_curve,
    }
}

/// Trains PSO-BP: PSO over the weights of the `hidden`-node network, then BP.
pub fn train_pso_bp(
    prep: &Prepared,
    settings: &Settings,
    seed: u64,
    mut progress: impl FnMut(&str, usize, usize),
) -> TrainedNet {
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed ^ 0x50);
    let t0 = Instant::now();
    let nf = prep.n_features;
    let h = settings.hidden;
    let fit = prep.train.subset(settings.fitness_rows, nf, &mut rng);
    let fb = fit.batch();
    let shape = classifier(nf, h, vec![0.0; Mlp::param_count(nf, h, CLASSES)]);
    let pso = settings.pso;
    let found = pso.minimize(
        Mlp::param_count(nf, h, CLASSES),
        |p| shape.half_mse_with(&genes_to_weights(p, nf, h), &fb),
        &mut rng,
        |i| progress("PSO", i, pso.iterations),
    );
    let mut net = classifier(nf, h, genes_to_weights(&found.best, nf, h));
    settings.sgd.train(
        &mut net,
        &prep.train.batch(),
        &prep.val.batch(),
        &mut rng,
        |e, _| progress("BP", e, settings.sgd.epochs),
    );
    TrainedNet {
        net,
        train_ms: t0.elapsed().as_secs_f64() * 1e3,
        curve: found.curve,
    }
}

type Matrix = smartcore::linalg::basic::matrix::DenseMatrix<f64>;

fn matrix(x: &[f64], n: usize, nf: usize) -> Matrix {
    // Row-major values of an n x nf matrix.
    Matrix::new(n, nf, x.to_vec(), false)
        .unwrap_or_else(|_| unreachable!("{n} x {nf} rows from a buffer of {} values", x.len()))
}

fn labels(p: &[f64]) -> Vec<usize> {
    p.iter()
        .map(|v| v.round().clamp(0.0, 5.0) as usize)
        .collect()
}

/// Runs one seed of every model; `progress(model, stage, done, total)`.
#[allow(clippy::too_many_lines)]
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

type Eval<'a> = dyn Fn(&Predict<'_>) -> Result<Evaluated, String> + 'a;

/// SVM on a stratified subsample; C by validation accuracy.
fn svm_run(
    prep: &Prepared,
    settings: &Settings,
    seed: u64,
    eval: &Eval<'_>,
    progress: &mut dyn FnMut(&str, &str, usize, usize),
) -> Result<ModelRun, String> {
    let nf = prep.n_features;
    progress("svm", "fit", 0, 1);
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed ^ 0x5f);
    let sub = prep.train.subset(settings.svm_rows, nf, &mut rng);
    let xs = matrix(&sub.x, sub.len(), nf);
    let ys: Vec<i32> = sub.class.iter().map(|c| *c as i32).collect();
    let val = prep.val.subset(settings.svm_rows / 2, nf, &mut rng);
    let xv = matrix(&val.x, val.len(), nf);
    let t0 = Instant::now();
    let mut best: Option<(f64, f64, f64)> = None;
    for c in [1.0, 10.0, 100.0] {
        // gamma = 1 / (features x variance), scikit-learn's `scale` (the features are z-scored).
        {
            let g = 1.0 / nf as f64;
            let params = smartcore::svm::svc::SVCParameters::default()
                .with_c(c)
                .with_kernel(smartcore::svm::Kernels::rbf().with_gamma(g))
                .with_seed(Some(seed));
            let m = smartcore::svm::svc::MultiClassSVC::fit(&xs, &ys, &params)
                .map_err(|e| format!("SVM (C {c}, gamma {g}): {e}"))?;
            let p = labels(&m.predict(&xv).map_err(|e| format!("SVM predict: {e}"))?);
            let acc = p.iter().zip(&val.class).filter(|(a, b)| a == b).count() as f64
                / val.len().max(1) as f64;
            if best.as_ref().is_none_or(|b| acc > b.0) {
                best = Some((acc, c, g));
            }
        }
    }
    let (_, c, g) = best.unwrap_or((0.0, 10.0, 1.0 / nf as f64));
    let params = smartcore::svm::svc::SVCParameters::default()
        .with_c(c)
        .with_kernel(smartcore::svm::Kernels::rbf().with_gamma(g))
        .with_seed(Some(seed));
    let svm = smartcore::svm::svc::MultiClassSVC::fit(&xs, &ys, &params)
        .map_err(|e| format!("SVM: {e}"))?;
    let svm_ms = t0.elapsed().as_secs_f64() * 1e3;
    let svm_predict = |x: &[f64], n: usize| {
        svm.predict(&matrix(x, n, nf))
            .map(|p| labels(&p))
            .map_err(|e| format!("SVM predict: {e}"))
    };
    let (test, noise, cond, inf) = eval(&svm_predict)?;
    progress("svm", "fit", 1, 1);
    Ok(ModelRun {
        test,
        noise_accuracy: noise,
        condition_accuracy: cond,
        train_ms: svm_ms,
        inference_us: inf,
        hidden: None,
    })
}

/// The random forest.
fn rf_run(
    prep: &Prepared,
    settings: &Settings,
    seed: u64,
    eval: &Eval<'_>,
    progress: &mut dyn FnMut(&str, &str, usize, usize),
) -> Result<ModelRun, String> {
    let nf = prep.n_features;
    progress("random_forest", "fit", 0, 1);
    let t0 = Instant::now();
    let xt = matrix(&prep.train.x, prep.train.len(), nf);
    let yt: Vec<i32> = prep.train.class.iter().map(|c| *c as i32).collect();
    let rf = smartcore::ensemble::random_forest_classifier::RandomForestClassifier::fit(
        &xt,
        &yt,
        smartcore::ensemble::random_forest_classifier::RandomForestClassifierParameters::default()
            .with_n_trees(settings.trees)
            .with_max_depth(10)
            .with_seed(seed),
    )
    .map_err(|e| format!("random forest: {e}"))?;
    let rf_ms = t0.elapsed().as_secs_f64() * 1e3;
    let rf_predict = |x: &[f64], n: usize| {
        rf.predict(&matrix(x, n, nf))
            .map(|p: Vec<i32>| p.iter().map(|v| (*v).clamp(0, 5) as usize).collect())
            .map_err(|e| format!("random forest predict: {e}"))
    };
    let (test, noise, cond, inf) = eval(&rf_predict)?;
    progress("random_forest", "fit", 1, 1);
    Ok(ModelRun {
        test,
        noise_accuracy: noise,
        condition_accuracy: cond,
        train_ms: rf_ms,
        inference_us: inf,
        hidden: None,
    })
}

/// A model's results over the seeds.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModelSummary {
    /// Accuracy.
    pub accuracy: MeanStd,
    /// Macro precision.
    pub macro_precision: MeanStd,
    /// Macro recall.
    pub macro_recall: MeanStd,
    /// Macro F1.
    pub macro_f1: MeanStd,
    /// Accuracy at each SNR.
    pub noise_accuracy: Vec<MeanStd>,
    /// Accuracy per operating condition.
    pub condition_accuracy: Vec<MeanStd>,
    /// Training time, ms.
    pub train_ms: MeanStd,
    /// Inference per sample, µs.
    pub inference_us: MeanStd,
    /// Confusion matrix of the first seed.
    pub confusion: Vec<Vec<usize>>,
    /// Hidden nodes per seed (networks).
    pub hidden: Vec<usize>,
}

/// The whole experiment.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GaBpReport {
    /// Windows.
    pub rows: usize,
    /// Train / validation / test windows per seed.
    pub split: (usize, usize, usize),
    /// Seeds.
    pub seeds: Vec<u64>,
    /// SNR levels.
    pub snr_db: Vec<f64>,
    /// The models run, in [`MODELS`] order.
    pub models: Vec<(String, ModelSummary)>,
    /// GA best fitness per generation (first seed).
    pub ga_fitness_curve: Vec<f64>,
    /// The hidden-node sweep 4-15 (first seed): (hidden nodes, test accuracy of the BP
    /// network trained with that many).
    pub hidden_sweep: Vec<(usize, f64)>,
    /// The GA-BP network of the first seed, to deploy.
    #[serde(skip)]
    pub ga_bp_net: Option<(Mlp, Scaler, Classification)>,
}

fn summarize(runs: &[ModelRun]) -> ModelSummary {
    let col = |f: &dyn Fn(&ModelRun) -> f64| mean_std(&runs.iter().map(f).collect::<Vec<_>>());
    let levels = runs.first().map_or(0, |r| r.noise_accuracy.len());
    ModelSummary {
        accuracy: col(&|r| r.test.accuracy),
        macro_precision: col(&|r| r.test.macro_precision),
        macro_recall: col(&|r| r.test.macro_recall),
        macro_f1: col(&|r| r.test.macro_f1),
        noise_accuracy: (0..levels).map(|i| col(&|r| r.noise_accuracy[i])).collect(),
        condition_accuracy: (0..Operating::ALL.len())
            .map(|i| col(&|r| r.condition_accuracy[i]))
            .collect(),
        train_ms: col(&|r| r.train_ms),
        inference_us: col(&|r| r.inference_us),
        confusion: runs
            .first()
            .map(|r| r.test.confusion.clone())
            .unwrap_or_default(),
        hidden: runs.iter().filter_map(|r| r.hidden).collect(),
    }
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

/// Seed 001's Table 3 (accuracy, macro precision, recall, F1, %), in [`MODELS`] order.
pub const SEED_TABLE_3: [[f64; 4]; 5] = [
    [85.2, 83.5, 82.1, 82.8],
    [94.7, 93.8, 93.0, 93.4],
    [92.1, 90.5, 90.0, 90.2],
    [88.9, 87.0, 85.4, 86.2],
    [90.3, 89.1, 88.3, 88.7],
];

/// Seed 001's accuracy at 5 dB SNR (%): BPNN, GA-BP, SVM (the models it reports).
pub const SEED_NOISE_5DB: [(&str, f64); 3] = [("bpnn", 55.3), ("ga_bp", 77.8), ("svm", 63.9)];

/// Seed 001's Table 4 (GA-BP accuracy per condition, %), in [`Operating::ALL`] order (no
/// figure for our `mixed` condition).
pub const SEED_TABLE_4: [Option<f64>; 6] = [
    Some(94.5),
    Some(91.2),
    Some(89.7),
    Some(88.3),
    Some(86.8),
    None,
];

/// Display names of [`MODELS`].
pub const MODEL_NAMES: [&str; 5] = ["BPNN", "GA-BP", "PSO-BP", "SVM (RBF)", "RF"];

fn index_of(name: &str) -> usize {
    MODELS.iter().position(|m| *m == name).unwrap_or(0)
}

fn display(name: &str) -> &'static str {
    MODEL_NAMES[index_of(name)]
}

impl GaBpReport {
    /// The JSON document: `{"models": {"<name>": {accuracy, macro_precision, ..., *_std}}}`
    /// plus the other tables and the seed's figures.
    #[must_use]
    pub fn to_json(&self) -> serde_json::Value {
        let mut models = serde_json::Map::new();
        for (name, m) in &self.models {
            let mut o = serde_json::Map::new();
            for (k, v) in [
                ("accuracy", m.accuracy),
                ("macro_precision", m.macro_precision),
                ("macro_recall", m.macro_recall),
                ("macro_f1", m.macro_f1),
                ("train_ms", m.train_ms),
                ("inference_us", m.inference_us),
            ] {
                o.insert(k.into(), v.mean.into());
                o.insert(format!("{k}_std"), v.std.into());
            }
            o.insert(
                "noise_accuracy".into(),
                self.snr_db
                    .iter()
                    .zip(&m.noise_accuracy)
                    .map(|(s, a)| serde_json::json!({"snr_db": s, "accuracy": a.mean, "accuracy_std": a.std}))
                    .collect(),
            );
            o.insert(
                "condition_accuracy".into(),
                Operating::ALL
                    .iter()
                    .zip(&m.condition_accuracy)
                    .map(|(c, a)| (c.name().to_owned(), serde_json::json!(a.mean)))
                    .collect::<serde_json::Map<_, _>>()
                    .into(),
            );
            o.insert("confusion".into(), serde_json::json!(m.confusion));
            if !m.hidden.is_empty() {
                o.insert("hidden".into(), serde_json::json!(m.hidden));
            }
            models.insert(name.clone(), o.into());
        }
        let seed3: serde_json::Map<String, serde_json::Value> = MODELS
            .iter()
            .zip(SEED_TABLE_3)
            .map(|(n, t)| {
                (
                    (*n).to_owned(),
                    serde_json::json!({"accuracy": t[0] / 100.0, "macro_precision": t[1] / 100.0,
                        "macro_recall": t[2] / 100.0, "macro_f1": t[3] / 100.0}),
                )
            })
            .collect();
        serde_json::json!({
            "experiment": "ga-bp",
            "rows": self.rows,
            "split": {"train": self.split.0, "validation": self.split.1, "test": self.split.2},
            "seeds": self.seeds,
            "models": models,
            "hidden_sweep": self.hidden_sweep.iter().map(|(h, a)| serde_json::json!({"hidden": h, "accuracy": a})).collect::<Vec<_>>(),
            "ga_fitness_curve": self.ga_fitness_curve,
            "seed_001": {
                "table_3": seed3,
                "noise_5db": SEED_NOISE_5DB.iter().map(|(n, a)| ((*n).to_owned(), serde_json::json!(a / 100.0))).collect::<serde_json::Map<_, _>>(),
                "table_4_ga_bp": Operating::ALL.iter().zip(SEED_TABLE_4).filter_map(|(c, a)| a.map(|a| (c.name().to_owned(), serde_json::json!(a / 100.0)))).collect::<serde_json::Map<_, _>>(),
                "training_s": 1500.0, "inference_ms": 1.2,
            },
        })
    }

    /// The markdown tables, each next to the seed's figures.
    #[must_use]
    #[allow(clippy::too_many_lines)]
    pub fn to_markdown(&self) -> String {
        use std::fmt::Write as _;
        let pct = |m: MeanStd| format!("{:.1} +- {:.1}", 100.0 * m.mean, 100.0 * m.std);
        let mut md = String::new();
        let n = self.seeds.len();
        let _ = writeln!(
            md,
            "{} windows; per seed {} train / {} validation / {} test (stratified); {n} seeds; mean +- std over the seeds.\n",
            self.rows, self.split.0, self.split.1, self.split.2
        );
        let _ = writeln!(md, "## Table 3: diagnosis on the test windows (%)\n");
        let _ = writeln!(
            md,
            "| model | accuracy | macro P | macro R | macro F1 | seed 001 (acc / P / R / F1) | training ms | inference us/sample |"
        );
        let _ = writeln!(md, "|---|---:|---:|---:|---:|---|---:|---:|");
        for (name, m) in &self.models {
            let s = SEED_TABLE_3[index_of(name)];
            let _ = writeln!(
                md,
                "| {} | {} | {} | {} | {} | {} / {} / {} / {} | {:.0} | {:.2} |",
                display(name),
                pct(m.accuracy),
                pct(m.macro_precision),
                pct(m.macro_recall),
                pct(m.macro_f1),
                s[0],
                s[1],
                s[2],
                s[3],
                m.train_ms.mean,
                m.inference_us.mean
            );
        }
        let _ = writeln!(
            md,
            "\nSeed 001: training 25 minutes, inference 1.2 ms per sample. Hidden nodes chosen by the GA per seed: {:?} (seed 001: 6).\n",
            self.models
                .iter()
                .find(|m| m.0 == "ga_bp")
                .map(|m| m.1.hidden.clone())
                .unwrap_or_default()
        );
        let _ = writeln!(
            md,
            "## Noise robustness: test accuracy with Gaussian noise (%)\n"
        );
        let mut head = String::from("| model |");
        let mut rule = String::from("|---|");
        for s in &self.snr_db {
            let _ = write!(head, " {s} dB |");
            rule.push_str("---:|");
        }
        let _ = writeln!(md, "{head} seed 001 at 5 dB |\n{rule}---:|");
        for (name, m) in &self.models {
            let seed = SEED_NOISE_5DB
                .iter()
                .find(|(n, _)| n == name)
                .map_or("-".to_owned(), |(_, a)| format!("{a}"));
            let cells: Vec<String> = m.noise_accuracy.iter().map(|a| pct(*a)).collect();
            let _ = writeln!(md, "| {} | {} | {seed} |", display(name), cells.join(" | "));
        }
        let _ = writeln!(md, "\n## Table 4: accuracy per operating condition (%)\n");
        let mut head = String::from("| model |");
        let mut rule = String::from("|---|");
        for c in Operating::ALL {
            let _ = write!(head, " {} |", c.name());
            rule.push_str("---:|");
        }
        let _ = writeln!(md, "{head}\n{rule}");
        for (name, m) in &self.models {
            let cells: Vec<String> = m
                .condition_accuracy
                .iter()
                .map(|a| format!("{:.1}", 100.0 * a.mean))
                .collect();
            let _ = writeln!(md, "| {} | {} |", display(name), cells.join(" | "));
        }
        let seed4: Vec<String> = SEED_TABLE_4
            .iter()
            .map(|a| a.map_or("-".into(), |a| format!("{a}")))
            .collect();
        let _ = writeln!(md, "| GA-BP (seed 001) | {} |", seed4.join(" | "));
        let _ = writeln!(
            md,
            "\n## Confusion matrices (first seed; rows: truth F0..F5, columns: predicted)\n"
        );
        for (name, m) in &self.models {
            let _ = writeln!(md, "{}:\n```", display(name));
            for (c, row) in m.confusion.iter().enumerate() {
                let cells: Vec<String> = row.iter().map(|v| format!("{v:4}")).collect();
                let _ = writeln!(md, "F{c} {}", cells.join(" "));
            }
            let _ = writeln!(md, "```");
        }
        if !self.hidden_sweep.is_empty() {
            let _ = writeln!(md, "\n## Hidden-node sweep (BP network, first seed)\n");
            let _ = writeln!(md, "| hidden | test accuracy % |\n|---:|---:|");
            for (h, a) in &self.hidden_sweep {
                let _ = writeln!(md, "| {h} | {:.1} |", 100.0 * a);
            }
        }
        md
    }

    /// Writes the PNG plots into `dir`: the GA fitness curve, the hidden-node sweep and the
    /// noise robustness; returns their paths.
    pub fn plots(
        &self,
        dir: &std::path::Path,
    ) -> Result<Vec<std::path::PathBuf>, plots::PlotError> {
        let mut out = Vec::new();
        let fitness: Vec<(f64, f64)> = self
            .ga_fitness_curve
            .iter()
            .enumerate()
            .map(|(g, f)| ((g + 1) as f64, *f))
            .collect();
        let p = dir.join("ga-bp-fitness.png");
        plots::lines(
            &p,
            "GA-BP: best fitness 1/(E + delta) per generation (first seed)",
            "generation",
            "fitness",
            &[("best fitness", &fitness)],
        )?;
        out.push(p);
        if !self.hidden_sweep.is_empty() {
            let sweep: Vec<(f64, f64)> = self
                .hidden_sweep
                .iter()
                .map(|(h, a)| (*h as f64, 100.0 * a))
                .collect();
            let p = dir.join("ga-bp-hidden-sweep.png");
            plots::lines(
                &p,
                "BP network: test accuracy vs hidden nodes (first seed)",
                "hidden nodes",
                "accuracy, %",
                &[("test accuracy", &sweep)],
            )?;
            out.push(p);
        }
        let curves: Vec<(String, Vec<(f64, f64)>)> = self
            .models
            .iter()
            .map(|(name, m)| {
                (
                    display(name).to_owned(),
                    self.snr_db
                        .iter()
                        .zip(&m.noise_accuracy)
                        .map(|(s, a)| (*s, 100.0 * a.mean))
                        .collect(),
                )
            })
            .collect();
        let series: Vec<(&str, &[(f64, f64)])> = curves
            .iter()
            .map(|(n, c)| (n.as_str(), c.as_slice()))
            .collect();
        let p = dir.join("ga-bp-noise.png");
        plots::lines(
            &p,
            "Test accuracy vs SNR of added Gaussian noise",
            "SNR, dB",
            "accuracy, %",
            &series,
        )?;
        out.push(p);
        Ok(out)
    }
}
