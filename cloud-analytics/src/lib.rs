//! cloud-analytics: collects data sets from the mesh ([`dataset`], [`collect`]), runs the
//! seeds' model experiments ([`experiment`]: seed 000's PSO-BP; [`diagnosis`]: seed 001's
//! GA-BP and baselines), trains the models the twin runs ([`train`]) and serves them from a
//! registry over Zenoh ([`registry`]). It depends on `protocol`, `meshlink` and `models`
//! (the network and features it shares with the twin), never on `edge-agent` or `twin-core`.

pub mod collect;
pub mod dataset;
pub mod diagnosis;
pub mod experiment;
pub mod nn;
pub mod registry;
pub mod train;
