//! What twin-core decodes from the edge: every telemetry document.
#![no_main]
mod common;
use protocol::messages::telemetry::{ControllerStatus, DriveState, Event, GripperState, JointState};

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    common::round_trip::<JointState>(data);
    common::round_trip::<GripperState>(data);
    common::round_trip::<DriveState>(data);
    common::round_trip::<ControllerStatus>(data);
    common::round_trip::<Event>(data);
});
