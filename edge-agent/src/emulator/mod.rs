//! Physics of the emulated robots. Pure: every function takes the time step `dt` (s) it
//! should advance by, and randomness comes from a seeded RNG passed in, so an emulator can be
//! run faster than real time and reproduced exactly.

pub mod drive;
pub mod gripper;
pub mod servo;

pub use drive::{DriveEmulator, DriveParams};
pub use gripper::{GripperEmulator, GripperParams};
pub use servo::{ArmServo, ServoParams};
