//! JSON Schemas (draft 2020-12, by `schemars`) of every Twinmesh document, with the envelope's
//! `schema` and `version` fields: what an MCAP recording declares for its `jsonschema`
//! channels, so that Foxglove and other readers can show the fields.

use schemars::JsonSchema;
use serde_json::{json, Value};

use crate::codec::Document;
use crate::messages::{analytics, command, control, model, telemetry, twin, wiring};

/// The JSON Schema of document type `T`, envelope included.
#[must_use]
pub fn json_schema<T: Document + JsonSchema>() -> Value {
    let mut v = schemars::schema_for!(T).to_value();
    if let Some(o) = v.as_object_mut() {
        o.insert("title".into(), json!(T::SCHEMA));
        let props = o
            .entry("properties")
            .or_insert_with(|| json!({}))
            .as_object_mut()
            .map(std::mem::take)
            .unwrap_or_default();
        let mut with_envelope = serde_json::Map::new();
        with_envelope.insert("schema".into(), json!({"const": T::SCHEMA}));
        with_envelope.insert("version".into(), json!({"const": T::VERSION}));
        with_envelope.extend(props);
        o.insert("properties".into(), Value::Object(with_envelope));
        let required = o.entry("required").or_insert_with(|| json!([]));
        if let Some(r) = required.as_array_mut() {
            r.insert(0, json!("version"));
            r.insert(0, json!("schema"));
        }
    }
    v
}

/// Every document type: (schema name, version, JSON Schema).
#[must_use]
pub fn all() -> Vec<(&'static str, u32, Value)> {
    macro_rules! each {
        ($($t:ty),* $(,)?) => {
            vec![$((<$t as Document>::SCHEMA, <$t as Document>::VERSION, json_schema::<$t>())),*]
        };
    }
    each![
        telemetry::JointState,
        telemetry::GripperState,
        telemetry::DriveState,
        telemetry::ControllerStatus,
        telemetry::Event,
        command::JointTrajectory,
        command::TwistCommand,
        command::GripperCommand,
        command::EStop,
        command::ModeCommand,
        command::FaultCommand,
        control::CommandReply,
        twin::TwinState,
        twin::LatencySummary,
        twin::TwinStats,
        twin::ErrorReply,
        twin::FkRequest,
        twin::FkReply,
        twin::IkRequest,
        twin::IkReply,
        twin::PlanRequest,
        twin::PlanReply,
        twin::RehearseRequest,
        twin::RehearseReply,
        twin::ExecuteRequest,
        twin::ExecuteReply,
        twin::LearnedServoModel,
        twin::DriveRequest,
        twin::DriveReply,
        analytics::ModelAnnouncement,
        analytics::PublishReply,
        analytics::Diagnosis,
        analytics::ClampRequest,
        analytics::ClampReply,
        wiring::WireRequest,
        wiring::WireReport,
        wiring::TaskProgress,
        model::RobotModelIndex,
    ]
}

/// The JSON Schema of the document named `schema`, if it is a Twinmesh document.
#[must_use]
pub fn by_name(schema: &str) -> Option<Value> {
    all()
        .into_iter()
        .find(|(n, _, _)| *n == schema)
        .map(|(_, _, v)| v)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_document_has_a_schema_with_its_envelope() {
        let all = all();
        assert_eq!(all.len(), 38);
        let mut names: Vec<&str> = all.iter().map(|a| a.0).collect();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), all.len(), "schema names are unique");
        let js = by_name("twinmesh.joint_state").unwrap();
        assert_eq!(js["properties"]["schema"]["const"], "twinmesh.joint_state");
        assert!(js["properties"]["position"].is_object(), "{js}");
        assert_eq!(js["required"][0], "schema");
    }
}
