//! The registry's and the models' documents.
#![no_main]
mod common;
use protocol::messages::analytics::{Diagnosis, ModelAnnouncement, PublishReply};

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    common::round_trip::<ModelAnnouncement>(data);
    common::round_trip::<PublishReply>(data);
    common::round_trip::<Diagnosis>(data);
});
