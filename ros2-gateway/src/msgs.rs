//! The ROS 2 messages of the gateway, as serde structs whose fields follow the `.msg`
//! definitions in order (CDR encodes a struct as its fields in order, so the order is the
//! wire format). Units by REP-103 (SI, radians).

use serde::{Deserialize, Serialize};

/// `builtin_interfaces/Time`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Time {
    /// Seconds since the Unix epoch.
    pub sec: i32,
    /// Nanoseconds within the second.
    pub nanosec: u32,
}

impl Time {
    /// The time of `ns` nanoseconds since the Unix epoch (seconds saturate at `i32::MAX`,
    /// in 2038, as ROS 2's own `Time` does).
    #[must_use]
    pub fn from_ns(ns: u64) -> Self {
        Self {
            sec: i32::try_from(ns / 1_000_000_000).unwrap_or(i32::MAX),
            nanosec: (ns % 1_000_000_000) as u32,
        }
    }
}

/// `std_msgs/Header`.
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Header {
    /// When the data was taken.
    pub stamp: Time,
    /// The frame the data is in.
    pub frame_id: String,
}

/// `sensor_msgs/JointState`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct JointState {
    /// Stamp and frame.
    pub header: Header,
    /// Joint names, as in the URDF.
    pub name: Vec<String>,
    /// Positions, rad or m.
    pub position: Vec<f64>,
    /// Velocities, rad/s or m/s.
    pub velocity: Vec<f64>,
    /// Efforts, N m or N.
    pub effort: Vec<f64>,
}

/// A message's ROS 2 type: package and name (`sensor_msgs`, `JointState`).
pub trait RosType {
    /// The package.
    const PACKAGE: &'static str;
    /// The type's name.
    const NAME: &'static str;
}

impl RosType for JointState {
    const PACKAGE: &'static str = "sensor_msgs";
    const NAME: &'static str = "JointState";
}

impl RosType for String {
    const PACKAGE: &'static str = "std_msgs";
    const NAME: &'static str = "String";
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stamps_split_into_seconds_and_nanoseconds() {
        assert_eq!(
            Time::from_ns(1_797_000_000_123_456_789),
            Time {
                sec: 1_797_000_000,
                nanosec: 123_456_789
            }
        );
        // After 2038 the seconds saturate.
        assert_eq!(Time::from_ns(3_000_000_000_000_000_000).sec, i32::MAX);
        assert_eq!(
            Time::from_ns(1_700_000_000_000_000_005),
            Time {
                sec: 1_700_000_000,
                nanosec: 5
            }
        );
    }
}
