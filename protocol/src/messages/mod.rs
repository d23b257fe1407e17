//! Every document type that travels on a Twinmesh key, one file per direction of traffic:
//!
//! * [`telemetry`]: robot -> mesh, on `fleet/<robot>/telemetry/<stream>`;
//! * [`command`]: twin or operator -> robot, on `fleet/<robot>/cmd/<command>`;
//! * [`control`]: the twin's command services' replies (`twin/<robot>/estop`, `twist`, ...);
//! * [`twin`]: what twin-core answers on `twin/<robot>/...` and `twin/@core/...`;
//! * [`motion`]: the motion services' requests and replies (fk, ik, plan, rehearse, execute,
//!   drive), re-exported by [`twin`];
//! * [`analytics`]: the model registry's announcements and the twin's model-based results;
//! * [`wiring`]: the harness wiring task (`twin/<robot>/wire`, `twin/<robot>/task`);
//! * [`model`]: robot models over the mesh (`robots/<model>/index`).
//!
//! Units are SI unless the field name says otherwise (`current_ma`, `opening_pct`,
//! `cable_diameter_mm`, `stamp_ns`).

pub mod analytics;
pub mod command;
pub mod control;
pub mod model;
pub mod motion;
pub mod telemetry;
pub mod twin;
pub mod wiring;
