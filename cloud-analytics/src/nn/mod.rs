//! The seeds' models, written here (fast, seeded, no framework): the BP network
//! ([`mlp`]), particle swarm optimisation of its initial weights ([`pso`]), the genetic
//! algorithm of GA-BP ([`ga`]), mini-batch gradient descent with early stopping ([`sgd`]),
//! metrics, scaling and splits ([`metrics`]), the RBF support vector machine of the baselines
//! ([`svm`]) and the random forest ([`forest`]). The network itself is `models::mlp`, shared with
//! the twin that runs the trained models.

// Numeric kernels index several parallel arrays by the same counter; iterator chains would
// hide that.
pub mod forest;
pub mod ga;
pub use models::mlp;
#[allow(clippy::needless_range_loop)]
pub mod logistic;
pub mod metrics;
#[allow(clippy::needless_range_loop)]
pub mod pso;
pub mod sgd;
#[allow(clippy::needless_range_loop)]
pub mod svm;

/// `f` of every item, on `threads` scoped threads (in order; one thread: in place).
pub fn par_map<T: Sync, R: Send>(
    items: &[T],
    threads: usize,
    f: impl Fn(&T) -> R + Sync,
) -> Vec<R> {
    if threads <= 1 || items.len() < 2 {
        return items.iter().map(f).collect();
    }
    let chunk = items.len().div_ceil(threads);
    std::thread::scope(|s| {
        let f = &f;
        let handles: Vec<_> = items
            .chunks(chunk)
            .map(|c| s.spawn(move || c.iter().map(f).collect::<Vec<R>>()))
            .collect();
        handles
            .into_iter()
            .flat_map(|h| match h.join() {
                Ok(v) => v,
                Err(panic) => std::panic::resume_unwind(panic),
            })
            .collect()
    })
}

/// The threads to train on: the machine's cores.
#[must_use]
pub fn cores() -> usize {
    std::thread::available_parallelism().map_or(1, std::num::NonZero::get)
}
