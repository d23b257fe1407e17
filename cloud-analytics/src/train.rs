//! Training the models the twin runs, as [`ModelDocument`]s ready for the registry:
//! * `drive-faults`: GA-BP ([`crate::diagnosis`]) on the drive-fault windows, the inputs
//!   z-scored and limited to 3 sigma as in the experiment, tested on 15 % of the windows;
//! * `gripper-current`: PSO-BP ([`crate::experiment::fit_pso_bp`]) on every usable gripper run
//!   (inputs and target min-max scaled), tested on a stratified 20 % held out first and
//!   then refitted on all rows.

use std::collections::BTreeMap;

use models::{ModelDocument, Scaler, Task};
use protocol::ModelName;
use rand::SeedableRng;

use crate::dataset::DriveSet;
use crate::diagnosis::{self, Settings};
use crate::experiment::{fit_pso_bp, Row};
use crate::nn::logistic::classification;
use crate::nn::metrics::{regression, stratified_split, MinMax};
use crate::nn::mlp::Batch;

/// Trains the drive-fault classifier (GA-BP) on `set` with `settings` (its first seed).
pub fn drive_faults(
    set: &DriveSet,
    settings: &Settings,
    progress: impl FnMut(&str, usize, usize),
) -> ModelDocument {
    let seed = settings.seeds.first().copied().unwrap_or(1);
    let prep = diagnosis::prepare(set, seed);
    let t = diagnosis::train_ga_bp(&prep, settings, seed, progress);
    let nf = prep.n_features;
    let pred: Vec<usize> = (0..prep.test.class.len())
        .map(|r| {
            let p = t.net.predict(&prep.test.x[r * nf..(r + 1) * nf]);
            p.iter()
                .enumerate()
                .max_by(|a, b| a.1.total_cmp(b.1))
                .map_or(0, |(k, _)| k)
        })
        .collect();
    let c = classification(&prep.test.class, &pred, diagnosis::CLASSES);
    let metrics = BTreeMap::from([
        ("accuracy".to_owned(), c.accuracy),
        ("macro_precision".to_owned(), c.macro_precision),
        ("macro_recall".to_owned(), c.macro_recall),
        ("macro_f1".to_owned(), c.macro_f1),
        ("train_ms".to_owned(), t.train_ms),
        ("hidden".to_owned(), t.net.n_hidden as f64),
    ]);
    ModelDocument {
        name: ModelName::DriveFaults.to_string(),
        model_version: 0,
        algorithm: "ga-bp".into(),
        trained_ns: protocol::time::now_ns(),
        metrics,
        dataset_sha256: set.meta.sha256.clone(),
        inputs: set.feature_names.clone(),
        input_scaler: prep.scaler,
        task: Task::Classification {
            classes: (0..diagnosis::CLASSES).map(|c| format!("F{c}")).collect(),
        },
        network: t.net,
    }
}

/// Trains the gripper-current regressor (PSO-BP) on the usable runs `rows`;
/// `progress(iteration)` during the deployed model's PSO search.
pub fn gripper_current(
    rows: &[Row],
    dataset_sha256: &str,
    seed: u64,
    mut progress: impl FnMut(usize),
) -> ModelDocument {
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    let scalers = |idx: &[usize]| {
        (
            MinMax::fit(idx.iter().map(|i| rows[*i].0)),
            MinMax::fit(idx.iter().map(|i| rows[*i].1)),
            MinMax::fit(idx.iter().map(|i| rows[*i].2)),
        )
    };
    let fit = |idx: &[usize], rng: &mut rand::rngs::StdRng, progress: &mut dyn FnMut(usize)| {
        let (sd, so, sc) = scalers(idx);
        let x: Vec<f64> = idx
            .iter()
            .flat_map(|i| [sd.apply(rows[*i].0), so.apply(rows[*i].1)])
            .collect();
        let y: Vec<f64> = idx.iter().map(|i| sc.apply(rows[*i].2)).collect();
        let (m, _) = fit_pso_bp(
            &Batch {
                x: &x,
                y: &y,
                n: idx.len(),
            },
            rng,
            progress,
        );
        (m, sd, so, sc)
    };
    // Held-out metrics first, then the deployed model on every row.
    let strata: Vec<i64> = rows.iter().map(|r| (r.0 * 10.0).round() as i64).collect();
    let (train, test) = stratified_split(&strata, 20.0 / 98.0, &mut rng);
    let (m, sd, so, sc) = fit(&train, &mut rng, &mut |_| {});
    let truth: Vec<f64> = test.iter().map(|i| rows[*i].2).collect();
    let pred: Vec<f64> = test
        .iter()
        .map(|i| sc.invert(m.predict(&[sd.apply(rows[*i].0), so.apply(rows[*i].1)])[0]))
        .collect();
    let r = regression(&truth, &pred);
    let all: Vec<usize> = (0..rows.len()).collect();
    let (m, sd, so, sc) = fit(&all, &mut rng, &mut progress);
    let span = |s: &MinMax| (s.max - s.min).max(1e-12);
    ModelDocument {
        name: ModelName::GripperCurrent.to_string(),
        model_version: 0,
        algorithm: "pso-bp".into(),
        trained_ns: protocol::time::now_ns(),
        metrics: BTreeMap::from([
            ("r2".to_owned(), r.r2),
            ("rmse".to_owned(), r.rmse),
            ("mae".to_owned(), r.mae),
            ("mape".to_owned(), r.mape),
            ("max_error".to_owned(), r.max_error),
        ]),
        dataset_sha256: dataset_sha256.to_owned(),
        inputs: vec!["cable_diameter_mm".into(), "opening_pct".into()],
        input_scaler: Scaler {
            offset: vec![sd.min, so.min],
            scale: vec![span(&sd), span(&so)],
            clip: None,
        },
        task: Task::Regression {
            outputs: vec!["current_ma".into()],
            output_scaler: Scaler {
                offset: vec![sc.min],
                scale: vec![span(&sc)],
                clip: None,
            },
        },
        network: m,
    }
}
