//! Twinmesh's ROS 2 side, in pure Rust (`ros2-client` on `RustDDS`; no ROS installation is
//! needed to build or run it):
//!
//! * [`gateway`]: twin-core's `--ros2` role: every mirrored robot as ROS 2 topics under its
//!   namespace, and with `--ros2-commands` ROS 2 commands into the twin's gates;
//! * [`names`]: how a robot id becomes a ROS 2 namespace (`jetcobot-1` -> `/jetcobot_1`), and
//!   the refusal of two ids that map to one namespace;
//! * [`msgs`]: the ROS 2 messages spoken, as serde structs in their CDR field order, with
//!   their `.msg` definitions (the rosbag2 recording profile's schemas);
//! * [`bag`]: twin-core's `--record-profile ros2`: the recording as a rosbag2 bag;
//! * [`convert`]: the twin's documents to ROS 2 messages and back, frames by REP-105;
//! * [`dds`]: the participant (domain, interfaces), node and `QoS` profiles shared with the
//!   edge agent's ROS 2 source.

pub mod bag;
pub mod convert;
pub mod dds;
pub mod gateway;
pub mod msgs;
pub mod names;

pub use bag::{BagConfig, BagRecorder};
pub use dds::DdsConfig;
pub use gateway::{Gateway, GatewayConfig, GatewayStats, MirrorView, Update, UpdateSink};
