//! Closed-form inverse kinematics of the two arms.

pub mod jetcobot;
pub mod wiring7;
