//! Twinmesh's trained models, shared by the side that trains them (`cloud-analytics`) and the
//! side that runs them online (`twin-core`), so that both compute the same features and the
//! same network:
//!
//! * [`mlp`]: the seeds' one-hidden-layer BP network (forward pass, back-propagation, Adam
//!   and gradient descent);
//! * [`features`]: time and frequency features of a window of drive telemetry;
//! * [`document`]: [`ModelDocument`], a trained model with its scalers, version, metrics and
//!   the hash of its data set, as it travels through the registry.
//!
//! No I/O.

// Every public item is documented (the API reference is read by users of the crate).
#![warn(missing_docs)]

pub mod document;
pub mod features;
#[allow(clippy::needless_range_loop)]
pub mod mlp;

pub use document::{ModelDocument, ModelError, Scaler, Task};
