//! The non-network baselines: the RBF SVM and the random forest (both written here,
//! [`crate::nn::svm`], [`crate::nn::forest`]), each tuned over seed 001's grid.

use std::time::Instant;

use crate::nn::metrics::accuracy;

use super::{Evaluated, ModelRun, Predict, Prepared, Settings, CLASSES};

pub(super) type Eval<'a> = dyn Fn(&Predict<'_>) -> Result<Evaluated, String> + 'a;

/// The chosen hyperparameters of a baseline and its grid's cost.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Tuned {
    /// The grid point chosen, e.g. `C 10, gamma 1 x scale (0.0056)`.
    pub chosen: String,
    /// Its validation accuracy.
    pub val_accuracy: f64,
    /// Grid points fitted.
    pub fits: usize,
    /// The whole search, ms.
    pub search_ms: f64,
}

/// The RBF SVM on the whole training set, C and gamma chosen by validation accuracy.
pub(super) fn svm_run(
    prep: &Prepared,
    settings: &Settings,
    eval: &Eval<'_>,
    progress: &mut dyn FnMut(&str, &str, usize, usize),
) -> Result<(ModelRun, Tuned), String> {
    use crate::nn::svm::{Distances, Svm, SvmParams};
    let nf = prep.n_features;
    let threads = crate::nn::cores();
    let t0 = Instant::now();
    let scale = crate::nn::svm::scale_gamma(&prep.train.x, nf);
    let d = Distances::of(&prep.train.x, nf, threads);
    let grid: Vec<(f64, f64)> = settings
        .svm_c
        .iter()
        .flat_map(|c| settings.svm_gamma.iter().map(move |g| (*c, *g)))
        .collect();
    let mut best: Option<(f64, f64, f64, Svm, f64)> = None;
    for (k, (c, g)) in grid.iter().enumerate() {
        progress("svm", "grid", k, grid.len());
        let p = SvmParams {
            c: *c,
            gamma: g * scale,
            eps: 1e-3,
        };
        let t = Instant::now();
        let m = Svm::train(&prep.train.x, &prep.train.class, CLASSES, &d, p, threads);
        let fit_ms = t.elapsed().as_secs_f64() * 1e3;
        let acc = accuracy(&m.predict(&prep.val.x, threads), &prep.val.class);
        tracing::debug!(
            c,
            gamma = g,
            acc,
            fit_ms,
            sv = m.support_vectors(),
            "SVM grid point"
        );
        if best.as_ref().is_none_or(|b| acc > b.0) {
            best = Some((acc, *c, *g, m, fit_ms));
        }
    }
    progress("svm", "grid", grid.len(), grid.len());
    let search_ms = t0.elapsed().as_secs_f64() * 1e3;
    let Some((val_accuracy, c, g, svm, fit_ms)) = best else {
        return Err("the SVM grid is empty".into());
    };
    let predict = |x: &[f64], _n: usize| Ok(svm.predict(x, threads));
    let (test, noise, cond, inf) = eval(&predict)?;
    Ok((
        ModelRun {
            test,
            noise_accuracy: noise,
            condition_accuracy: cond,
            train_ms: fit_ms,
            inference_us: inf,
            hidden: None,
            tuned: None,
        },
        Tuned {
            chosen: format!(
                "C {c}, gamma {g} x scale ({:.5}), {} support vectors",
                g * scale,
                svm.support_vectors()
            ),
            val_accuracy,
            fits: grid.len(),
            search_ms,
        },
    ))
}

/// The random forest, its trees chosen by validation accuracy (depth at most 10).
pub(super) fn rf_run(
    prep: &Prepared,
    settings: &Settings,
    seed: u64,
    eval: &Eval<'_>,
    progress: &mut dyn FnMut(&str, &str, usize, usize),
) -> Result<(ModelRun, Tuned), String> {
    use crate::nn::forest::{Forest, ForestParams};
    let threads = crate::nn::cores();
    let t0 = Instant::now();
    let mut best: Option<(usize, Forest, f64, f64)> = None;
    for (k, &trees) in settings.trees.iter().enumerate() {
        progress("random_forest", "grid", k, settings.trees.len());
        let t = Instant::now();
        let p = ForestParams {
            trees: usize::from(trees),
            max_depth: 10,
            seed,
        };
        let rf = Forest::train(&prep.train.x, &prep.train.class, CLASSES, p, threads);
        let fit_ms = t.elapsed().as_secs_f64() * 1e3;
        let acc = accuracy(&rf.predict(&prep.val.x), &prep.val.class);
        // Ties go to fewer trees.
        if best.as_ref().is_none_or(|b| acc > b.2) {
            best = Some((usize::from(trees), rf, acc, fit_ms));
        }
    }
    progress(
        "random_forest",
        "grid",
        settings.trees.len(),
        settings.trees.len(),
    );
    let search_ms = t0.elapsed().as_secs_f64() * 1e3;
    let Some((trees, rf, val_accuracy, rf_ms)) = best else {
        return Err("the random forest's grid is empty".into());
    };
    let rf_predict = |x: &[f64], _n: usize| Ok(rf.predict(x));
    let (test, noise, cond, inf) = eval(&rf_predict)?;
    Ok((
        ModelRun {
            test,
            noise_accuracy: noise,
            condition_accuracy: cond,
            train_ms: rf_ms,
            inference_us: inf,
            hidden: None,
            tuned: None,
        },
        Tuned {
            chosen: format!("{trees} trees"),
            val_accuracy,
            fits: settings.trees.len(),
            search_ms,
        },
    ))
}
