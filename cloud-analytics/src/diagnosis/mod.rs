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
//! * **SVM**: our one-vs-one RBF C-SVC ([`crate::nn::svm`], LIBSVM's SMO) on the whole training
//!   set, C and gamma searched over seed 001's range `[0.1, 100]` ([`Settings::svm_c`],
//!   [`Settings::svm_gamma`]) by validation accuracy; gamma in units of scikit-learn's `scale`,
//!   `1 / (n_features var(x))`: with 180 z-scored features the squared distance between two
//!   windows is about 360, so a literal gamma of 0.1 makes every kernel value below e^-36;
//! * **RF**: our random forest ([`crate::nn::forest`]), depth at most 10, the trees searched over
//!   [`Settings::trees`] (seed 001: 50-500) by validation accuracy.
//!
//! Noise robustness: Gaussian white noise added to the raw signals of every test window at
//! the given SNR, the features computed again ([`noisy_test_rows`]), as seed 001 does.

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
pub mod rules;

pub use baselines::Tuned;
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
    /// The SVM's C grid.
    pub svm_c: Vec<f64>,
    /// The SVM's gamma grid, in units of `1 / (n_features var(x))` (scikit-learn's `scale`).
    pub svm_gamma: Vec<f64>,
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
    /// The random forest's tree-count grid.
    pub trees: Vec<u16>,
    /// The models to run (names of [`MODELS`]).
    pub models: Vec<String>,
}

impl Default for Settings {
    fn default() -> Self {
        let threads = crate::nn::cores();
        Self {
            seeds: vec![1, 2, 3],
            fitness_rows: 600,
            svm_c: vec![0.1, 1.0, 10.0, 100.0],
            svm_gamma: vec![0.1, 0.3, 1.0, 3.0, 10.0, 100.0],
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
            trees: vec![50, 100, 200, 500],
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
    /// The data-set index of every training row.
    pub train_index: Vec<usize>,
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

/// Splits the windows `rows` by episode for one seed: each class's episodes 70 / 15 / 15 into
/// train / validation / test, so that the windows of one episode (one robot, one run) are
/// never on both sides. Returns the row indices of the three parts.
#[must_use]
pub fn episode_split(set: &DriveSet, rows: &[usize], seed: u64) -> [Vec<usize>; 3] {
    use rand::seq::SliceRandom;
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    let mut episodes = std::collections::BTreeMap::<u64, Vec<usize>>::new();
    for &i in rows {
        episodes.entry(set.episode[i]).or_default().push(i);
    }
    let mut parts: [Vec<usize>; 3] = Default::default();
    for class in 0..CLASSES {
        let mut of_class: Vec<&Vec<usize>> = episodes
            .values()
            .filter(|w| set.class[w[0]] == class)
            .collect();
        of_class.shuffle(&mut rng);
        let n = of_class.len();
        let n_test = (n as f64 * 0.15).round() as usize;
        let n_val = (n as f64 * 0.15).round() as usize;
        for (k, w) in of_class.into_iter().enumerate() {
            let part = match k {
                k if k < n_test => 2,
                k if k < n_test + n_val => 1,
                _ => 0,
            };
            parts[part].extend_from_slice(w);
        }
    }
    for p in &mut parts {
        p.sort_unstable();
    }
    parts
}

/// Scales the rows of a split: z-score fitted on `train`, every value limited to 3 standard
/// deviations (seed 001's 3-sigma outlier treatment; our windows have no missing values).
#[must_use]
pub fn prepare_split(set: &DriveSet, train: &[usize], val: &[usize], test: &[usize]) -> Prepared {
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
        train: rows(train),
        val: rows(val),
        test: rows(test),
        train_index: train.to_vec(),
        test_index: test.to_vec(),
        scaler,
    }
}

/// Splits (by episode, [`episode_split`]) and scales the whole data set for one seed.
#[must_use]
pub fn prepare(set: &DriveSet, seed: u64) -> Prepared {
    let all: Vec<usize> = (0..set.features.len()).collect();
    let [train, val, test] = episode_split(set, &all, seed);
    prepare_split(set, &train, &val, &test)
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
    /// The hyperparameters a baseline's grid search chose.
    pub tuned: Option<Tuned>,
}

fn evaluate(
    prep: &Prepared,
    set: &DriveSet,
    snr_db: &[f64],
    seed: u64,
    predict: &Predict<'_>,
) -> Result<Evaluated, String> {
    let n = prep.test.len();
    let t0 = Instant::now();
    let pred = predict(&prep.test.x, n)?;
    let inference_us = t0.elapsed().as_secs_f64() * 1e6 / n.max(1) as f64;
    let test = classification(&prep.test.class, &pred, CLASSES);
    let condition_accuracy = accuracy_per_condition(prep, set, &pred);
    let noise_accuracy = snr_db
        .iter()
        .map(|snr| {
            let x = noisy_test_rows(prep, set, *snr, seed)?;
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

/// The accuracy of `pred` (one class per test row of `prep`) on each operating condition's
/// test rows, in [`Operating::ALL`] order.
fn accuracy_per_condition(prep: &Prepared, set: &DriveSet, pred: &[usize]) -> Vec<f64> {
    Operating::ALL
        .iter()
        .map(|o| {
            let rows: Vec<usize> = (0..pred.len())
                .filter(|r| set.operating[prep.test_index[*r]] == *o)
                .collect();
            rows.iter()
                .filter(|r| pred[**r] == prep.test.class[**r])
                .count() as f64
                / rows.len().max(1) as f64
        })
        .collect()
}

/// The scaled test rows with Gaussian white noise added to the raw signals at `snr_db`, as
/// seed 001 does: in every test window, each motor's current, voltage and speed series gets
/// noise whose power is the series' mean power over `10^(SNR/10)`; the features are then
/// computed again from the noisy window and scaled as the clean ones.
///
/// # Errors
/// When the data set keeps no raw windows.
pub fn noisy_test_rows(
    prep: &Prepared,
    set: &DriveSet,
    snr_db: f64,
    seed: u64,
) -> Result<Vec<f64>, String> {
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed ^ snr_db.to_bits());
    let samples = set.window_samples;
    let mut x = Vec::with_capacity(prep.test.x.len());
    let mut buf = Vec::with_capacity(prep.n_features);
    for &i in &prep.test_index {
        let raw = set.raw_window(i).ok_or_else(|| {
            "the drive-fault data set keeps no raw windows (collected by an older collector): collect it again".to_owned()
        })?;
        let mut noisy = raw.to_vec();
        for series in noisy.chunks_mut(samples.max(1)) {
            let power =
                series.iter().map(|v| f64::from(*v).powi(2)).sum::<f64>() / samples.max(1) as f64;
            let sigma = (power / 10f64.powf(snr_db / 10.0)).sqrt();
            if let Ok(d) = Normal::new(0.0, sigma) {
                for v in series.iter_mut() {
                    *v += d.sample(&mut rng) as f32;
                }
            }
        }
        let f = models::features::drive_raw_features(&noisy, samples);
        prep.scaler.apply_into(&f, &mut buf);
        x.extend_from_slice(&buf);
    }
    Ok(x)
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
            tuned: None,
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
        let (mut run, tuned) = svm_run(&prep, settings, &eval, progress)?;
        run.tuned = Some(tuned);
        runs.push(("svm", run));
    }
    if wanted("random_forest") {
        let (mut run, tuned) = rf_run(&prep, settings, seed, &eval, progress)?;
        run.tuned = Some(tuned);
        runs.push(("random_forest", run));
    }
    Ok((runs, ga_net))
}

/// Per network, its accuracy per condition; the split's train / validation / test sizes.
pub type ConditionRuns = (Vec<(&'static str, Vec<f64>)>, (usize, usize, usize));

/// Seed 001's Table 4 protocol for one seed: the networks trained on the constant-speed
/// nominal condition only (its episodes split 70 / 15 / 15), then tested on its own test
/// episodes and on every window of each condition they never saw. Returns, per network run
/// (`ga_bp`, `bpnn` when asked for), the accuracy per condition in [`Operating::ALL`] order,
/// and the split's sizes.
pub fn condition_runs(
    set: &DriveSet,
    settings: &Settings,
    seed: u64,
    progress: &mut dyn FnMut(&str, &str, usize, usize),
) -> Result<ConditionRuns, String> {
    let constant: Vec<usize> = (0..set.features.len())
        .filter(|i| set.operating[*i] == Operating::Constant)
        .collect();
    let [train, val, mut test] = episode_split(set, &constant, seed);
    test.extend((0..set.features.len()).filter(|i| set.operating[*i] != Operating::Constant));
    test.sort_unstable();
    let prep = prepare_split(set, &train, &val, &test);
    let sizes = (train.len(), val.len(), test.len());
    let per_condition = |net: &models::mlp::Mlp| -> Result<Vec<f64>, String> {
        let pred = net_predict(net)(&prep.test.x, prep.test.len())?;
        Ok(accuracy_per_condition(&prep, set, &pred))
    };
    let wanted = |m: &str| settings.models.iter().any(|x| x == m);
    let mut out = Vec::new();
    if wanted("ga_bp") {
        let t = train_ga_bp(&prep, settings, seed, |s, d, n| {
            progress("table 4 ga_bp", s, d, n);
        });
        out.push(("ga_bp", per_condition(&t.net)?));
    }
    if wanted("bpnn") {
        let t = train_bpnn(&prep, settings.hidden, &settings.sgd, seed, |s, d, n| {
            progress("table 4 bpnn", s, d, n);
        });
        out.push(("bpnn", per_condition(&t.net)?));
    }
    Ok((out, sizes))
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
    let mut per_condition: Vec<(&str, Vec<Vec<f64>>)> = Vec::new();
    let mut curve = Vec::new();
    let mut deploy = None;
    let mut split = (0, 0, 0);
    let mut table_4_split = (0, 0, 0);
    let mut single_rules = Vec::new();
    for (si, &seed) in settings.seeds.iter().enumerate() {
        let (runs, ga) = run_seed(set, settings, seed, &mut |m, s, d, t| {
            progress(seed, m, s, d, t);
        })?;
        if si == 0 {
            let prep = prepare(set, seed);
            split = (prep.train.len(), prep.val.len(), prep.test.len());
            single_rules = rules::best_rules(set, &prep.train_index, &prep.test_index);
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
        let (cond, sizes) = condition_runs(set, settings, seed, &mut |m, s, d, t| {
            progress(seed, m, s, d, t);
        })?;
        table_4_split = sizes;
        for (name, acc) in cond {
            match per_condition.iter_mut().find(|m| m.0 == name) {
                Some(m) => m.1.push(acc),
                None => per_condition.push((name, vec![acc])),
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
        table_4: per_condition
            .iter()
            .map(|(n, runs)| {
                (
                    (*n).to_owned(),
                    (0..Operating::ALL.len())
                        .map(|c| {
                            crate::experiment::mean_std(
                                &runs.iter().map(|r| r[c]).collect::<Vec<_>>(),
                            )
                        })
                        .collect(),
                )
            })
            .collect(),
        table_4_split,
        rules: single_rules,
        ga_bp_net: deploy,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_split_keeps_every_episode_on_one_side_and_each_class_in_proportion() {
        // 6 classes x 40 episodes x 4 windows.
        let (mut features, mut class, mut episode) = (Vec::new(), Vec::new(), Vec::new());
        for e in 0..240u64 {
            for w in 0..4 {
                features.push(vec![e as f64, f64::from(w)]);
                class.push((e % 6) as usize);
                episode.push(e);
            }
        }
        let mut set = rules::tests::set(features, class);
        set.episode = episode;
        let all: Vec<usize> = (0..set.features.len()).collect();
        let parts = episode_split(&set, &all, 7);
        let side = |i: usize| parts.iter().position(|p| p.contains(&i));
        for e in 0..240 {
            let sides: Vec<_> = (0..4).map(|w| side(e * 4 + w)).collect();
            assert!(
                sides.iter().all(|s| *s == sides[0] && s.is_some()),
                "episode {e}: {sides:?}"
            );
        }
        // 40 episodes per class: 28 / 6 / 6.
        for c in 0..CLASSES {
            let n = |p: &Vec<usize>| p.iter().filter(|i| set.class[**i] == c).count();
            assert_eq!((n(&parts[0]), n(&parts[1]), n(&parts[2])), (112, 24, 24));
        }
        // Another seed, another split.
        assert_ne!(episode_split(&set, &all, 8)[2], parts[2]);
    }
}
