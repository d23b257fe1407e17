//! Twinmesh's ROS 2 gateway, being built (issue 22); nothing starts it yet. What is here:
//!
//! * [`names`]: how a robot id becomes a ROS 2 namespace (`jetcobot-1` -> `/jetcobot_1`), and
//!   the refusal of two ids that map to one namespace;
//! * [`msgs`]: the ROS 2 messages the gateway speaks, as serde structs in their CDR field
//!   order (checked against rclpy on Fast DDS with `ros2-client` 0.12: `sensor_msgs/JointState`
//!   and `std_msgs/String` arrive).

pub mod msgs;
pub mod names;
