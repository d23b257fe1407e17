//! The wiring task's documents.
#![no_main]
mod common;
use protocol::messages::wiring::{TaskProgress, WireReport, WireRequest};

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    common::round_trip::<WireRequest>(data);
    common::round_trip::<WireReport>(data);
    common::round_trip::<TaskProgress>(data);
});
