//! twin-core: the virtual side of Twinmesh. It mirrors every robot from its telemetry and
//! liveliness, and serves the twin's queries over Zenoh.
//!
//! * [`mirror`]: the latest state of every robot (no I/O);
//! * [`services`]: the answers of `twin/<robot>/state` and `twin/@core/<instance>/stats`
//!   (pure functions of the mirror);
//! * [`taps`]: per-robot telemetry taps for tasks that follow a robot live;
//! * [`execute`]: the virtual-physical loop of one motion (plan, rehearse, dispatch, watch,
//!   compare, re-estimate the servo model);
//! * [`safety`]: the interlocks (gripper over-current, proximity) that e-stop a robot;
//! * [`learned`]: learned per-robot state (servo models, task progress) kept in a Zenoh
//!   storage for the robot's next owner;
//! * [`shard`]: the sharded twin (`--shard`): which robots this instance owns;
//! * [`hmi`]: the web page (`--http`): 3D view, charts, alarms and controls;
//! * [`limits`]: what the listeners (HMI, Foxglove, OPC UA) defend: caps, timeouts, the
//!   open-file budget, log lines limited;
//! * [`node`]: the Zenoh wiring; [`run`] is what the `twin-core` binary calls.

pub mod alarms;
pub mod analytics;
pub mod config;
pub mod execute;
pub mod foxglove_live;
pub mod hmi;
pub mod housekeeping;
pub mod intake;
pub mod learned;
pub mod limits;
pub mod mirror;
pub mod node;
pub mod opcua_robotics;
pub mod owned;
pub mod ros2;
pub mod safety;
pub mod services;
mod serving;
pub mod shard;
pub mod taps;
#[cfg(test)]
mod testing;
pub mod wire;

pub use config::TwinConfig;
pub use node::{run, TwinCore, TwinError};
