//! Twinmesh's ROS 2 gateway, being built (issue 22); nothing starts it yet. What is here:
//!
//! * [`names`]: how a robot id becomes a ROS 2 namespace (`jetcobot-1` -> `/jetcobot_1`), and
//!   the refusal of two ids that map to one namespace;
//! * [`msgs`]: the ROS 2 messages the gateway speaks, as serde structs in their CDR field
//!   order. A scratch check outside the tree (`ros2-client` 0.12 publishing these structs,
//!   rclpy on Fast DDS subscribing, in one network namespace) received `sensor_msgs/JointState`
//!   and `std_msgs/String`; the gateway's own interop test is still to come.

pub mod msgs;
pub mod names;
