//! Kinematics of the Twinmesh robots. **No I/O**: pure functions of the robot descriptions in
//! `protocol` and of joint values.
//!
//! * [`chain`]: the arms as D-H chains (standard for `wiring7`, modified/Craig for `jetcobot`,
//!   see the module doc for the two traps of the seeds), forward kinematics of every link frame;
//! * [`jacobian`]: geometric Jacobian, condition number, manipulability;
//! * [`ik`]: the closed-form inverse kinematics of the built-in arms (all branches), the wiring
//!   robot's rail optimisation, the choice among candidates, and [`ik::numeric`], the numeric
//!   IK of any serial chain;
//! * [`serial`]: any URDF's serial chain (FK, frames, Jacobian) from a base link to a tip;
//! * [`arm`]: an arm model's chain from its base to its flange and its numeric IK;
//! * [`diff_drive`]: seed 001 eq. 6, forward and inverse, odometry;
//! * [`localisation`]: the twin's pose estimate of a mobile base, odometry re-anchored by the
//!   robot's absolute fixes (an extended Kalman filter);
//! * [`optimize`]: golden-section search;
//! * [`servo`]: the joint servo model the edge emulates and the twin rehearses with;
//! * [`spline`]: the cubic Hermite segment of every timed trajectory;
//! * [`trajectory`]: a commanded trajectory checked against a robot and sampled.
//!
//! Units: metres and radians; poses are `nalgebra::Isometry3<f64>` in the world frame.

// Every public item is documented (the API reference is read by users of the crate).
#![warn(missing_docs)]

pub mod arm;
pub mod chain;
pub mod diff_drive;
pub mod ik;
pub mod jacobian;
pub mod localisation;
pub mod optimize;
pub mod serial;
pub mod servo;
pub mod spline;
pub mod trajectory;
pub mod urdf;

pub use chain::{Chain, ChainError};
pub use nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, UnitQuaternion, Vector3};
