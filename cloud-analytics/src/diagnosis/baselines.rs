//! The non-network baselines: smartcore's RBF SVM and random forest.

use std::time::Instant;

use rand::SeedableRng;

use super::{Evaluated, ModelRun, Predict, Prepared, Settings};

pub(super) type Matrix = smartcore::linalg::basic::matrix::DenseMatrix<f64>;

pub(super) fn matrix(x: &[f64], n: usize, nf: usize) -> Matrix {
    // Row-major values of an n x nf matrix.
    Matrix::new(n, nf, x.to_vec(), false)
        .unwrap_or_else(|_| unreachable!("{n} x {nf} rows from a buffer of {} values", x.len()))
}

pub(super) fn labels(p: &[f64]) -> Vec<usize> {
    p.iter()
        .map(|v| v.round().clamp(0.0, 5.0) as usize)
        .collect()
}

pub(super) type Eval<'a> = dyn Fn(&Predict<'_>) -> Result<Evaluated, String> + 'a;

/// SVM on a stratified subsample; C by validation accuracy.
pub(super) fn svm_run(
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
pub(super) fn rf_run(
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
