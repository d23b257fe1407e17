//! twin-core: the virtual side of Twinmesh. It mirrors every robot from its telemetry and
//! liveliness, and serves the twin's queries over Zenoh.
//!
//! * [`mirror`]: the latest state of every robot (no I/O);
//! * [`services`]: the answers of `twin/<robot>/state` and `twin/@core/<instance>/stats`
//!   (pure functions of the mirror);
//! * [`node`]: the Zenoh wiring; [`run`] is what the `twin-core` binary calls.

pub mod config;
pub mod mirror;
pub mod node;
pub mod services;

pub use config::TwinConfig;
pub use node::{run, TwinCore, TwinError};
