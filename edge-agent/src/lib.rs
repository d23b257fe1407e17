//! The Twinmesh edge agent: emulated robot controllers and their PLC, next to each robot.
//!
//! * [`emulator`]: the physics (servos, gripper, 4-motor drive), pure and seeded;
//! * [`controller`]: one robot's controller logic (modes, e-stop, trajectories, events);
//! * [`node`]: the Zenoh side: telemetry publishers, command subscribers, liveliness, the
//!   control loop; [`run`] is what the `edge-agent` binary calls.

pub mod bridge;
pub mod config;
pub mod controller;
pub mod emulator;
pub mod node;

pub use config::AgentConfig;
pub use node::{run, AgentError};
