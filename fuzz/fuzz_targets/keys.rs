//! Key parsing and robot-id validation: never a panic; a key that parses as a robot's
//! telemetry rebuilds to itself.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let Ok(key) = std::str::from_utf8(data) else {
        return;
    };
    let _ = protocol::keys::validate_robot_id(key);
    if let Some(protocol::keys::ParsedKey::Telemetry {
        robot,
        stream: Some(stream),
    }) = protocol::keys::parse(key)
    {
        assert_eq!(protocol::keys::telemetry(robot, stream), key);
    }
});
