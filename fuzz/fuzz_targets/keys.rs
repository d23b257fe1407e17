//! Key parsing and robot-id validation: never a panic; a key that parses into a layout with
//! known parts rebuilds to itself.
#![no_main]
use protocol::keys::{self, ParsedKey};

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let Ok(key) = std::str::from_utf8(data) else {
        return;
    };
    let _ = keys::validate_robot_id(key);
    let rebuilt = match keys::parse(key) {
        Some(ParsedKey::Telemetry {
            robot,
            stream: Ok(stream),
        }) => keys::telemetry(robot, stream),
        Some(ParsedKey::Command {
            robot,
            command: Ok(command),
        }) => keys::command(robot, command),
        Some(ParsedKey::History {
            robot,
            stream: Ok(stream),
        }) => keys::twin_history(robot, stream),
        Some(ParsedKey::Alive { robot }) => keys::alive(robot),
        Some(ParsedKey::TwinState { robot }) => keys::twin_state(robot),
        Some(ParsedKey::Model { name, version }) if version.is_none_or(|v| key.ends_with(&format!("/v{v}"))) => keys::model(name, version),
        Some(ParsedKey::ModelPublish { name }) => keys::model_publish(name),
        Some(ParsedKey::ModelAnnounce { name }) => keys::model_announce(name),
        Some(ParsedKey::Stats { instance }) => keys::twin_stats(instance),
        Some(ParsedKey::StatsReset { instance }) => keys::twin_stats_reset(instance),
        Some(ParsedKey::Member { instance }) => keys::twin_member(instance),
        _ => return,
    };
    assert_eq!(rebuilt, key);
});
