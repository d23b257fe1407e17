//! What an edge agent decodes from the mesh: every command.
#![no_main]
mod common;
use protocol::messages::command::{
    EStop, FaultCommand, GripperCommand, JointTrajectory, ModeCommand, TwistCommand,
};

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    common::round_trip::<JointTrajectory>(data);
    common::round_trip::<TwistCommand>(data);
    common::round_trip::<GripperCommand>(data);
    common::round_trip::<EStop>(data);
    common::round_trip::<ModeCommand>(data);
    common::round_trip::<FaultCommand>(data);
});
