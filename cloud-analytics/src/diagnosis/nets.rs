//! The three networks of the experiment: BPNN, GA-BP and PSO-BP (training and prediction).

use std::time::Instant;

use models::mlp::{Hidden, Mlp, Output};
use rand::{Rng, SeedableRng};

use crate::nn::ga::decode;
use crate::nn::sgd::Sgd;

use super::{Prepared, Settings, CLASSES};

pub(super) fn net_predict(net: &Mlp) -> impl Fn(&[f64], usize) -> Result<Vec<usize>, String> + '_ {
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

pub(super) fn initial(nf: usize, hidden: usize, rng: &mut impl Rng) -> Vec<f64> {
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

pub(super) fn classifier(nf: usize, hidden: usize, params: Vec<f64>) -> Mlp {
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
