//! cloud-analytics: collects data sets from the mesh (and, in later issues, trains the PSO-BP
//! and GA-BP models and deploys them back to the twin).
//!
//! What exists today is the collection step: [`collect::run`] subscribes to a telemetry
//! stream of one robot or of every robot, checks every document with the protocol codec, and
//! writes the valid ones as JSON lines. It depends on `protocol` and `meshlink` only, never on
//! `edge-agent` or `twin-core`.

pub mod collect;
pub mod dataset;
pub mod diagnosis;
pub mod experiment;
pub mod nn;
