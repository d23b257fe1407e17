//! The twin's service requests and the replies its clients decode.
#![no_main]
mod common;
use protocol::messages::analytics::{ClampReply, ClampRequest};
use protocol::messages::twin::{
    ErrorReply, ExecuteReply, ExecuteRequest, FkReply, FkRequest, IkReply, IkRequest,
    LatencySummary, PlanReply, PlanRequest, RehearseReply, RehearseRequest, TwinState, TwinStats,
};

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    common::round_trip::<FkRequest>(data);
    common::round_trip::<IkRequest>(data);
    common::round_trip::<PlanRequest>(data);
    common::round_trip::<RehearseRequest>(data);
    common::round_trip::<ExecuteRequest>(data);
    common::round_trip::<ClampRequest>(data);
    common::round_trip::<TwinState>(data);
    common::round_trip::<TwinStats>(data);
    common::round_trip::<LatencySummary>(data);
    common::round_trip::<FkReply>(data);
    common::round_trip::<IkReply>(data);
    common::round_trip::<PlanReply>(data);
    common::round_trip::<RehearseReply>(data);
    common::round_trip::<ExecuteReply>(data);
    common::round_trip::<ClampReply>(data);
    common::round_trip::<ErrorReply>(data);
});
