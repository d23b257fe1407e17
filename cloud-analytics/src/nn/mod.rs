//! The seeds' models, written here (fast, seeded, no framework): the BP network
//! ([`mlp`]), particle swarm optimisation of its initial weights ([`pso`]), the genetic
//! algorithm of GA-BP ([`ga`]), metrics, scaling and splits ([`metrics`]).

// Numeric kernels index several parallel arrays by the same counter; iterator chains would
// hide that.
pub mod ga;
pub use models::mlp;
#[allow(clippy::needless_range_loop)]
pub mod logistic;
pub mod metrics;
#[allow(clippy::needless_range_loop)]
pub mod pso;
