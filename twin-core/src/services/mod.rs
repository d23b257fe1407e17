//! The twin's Zenoh services. Each service is a pure function from a request (key expression,
//! parameters) and the mirror to replies; [`crate::node`] wires them to queryables.

use protocol::ErrorCode;

pub mod command;
pub mod drive;
pub mod kinematics;
pub mod plan;
pub mod rehearse;
pub mod state;
pub mod stats;

/// One reply of a service.
#[derive(Debug, Clone, PartialEq)]
pub enum ServiceReply {
    /// A document on a key.
    Ok {
        /// Key of the reply.
        key: String,
        /// Encoded document.
        payload: Vec<u8>,
    },
    /// An error reply (an encoded `ErrorReply`).
    Err(Vec<u8>),
}

/// Builds an encoded error reply.
#[must_use]
pub fn error_reply(code: ErrorCode, message: String) -> ServiceReply {
    let doc = protocol::messages::twin::ErrorReply { code, message };
    ServiceReply::Err(protocol::encode(&doc).unwrap_or_else(|_| b"{}".to_vec()))
}

/// Encodes a document as the reply on `key`.
#[must_use]
pub fn encode_reply<T: protocol::Document>(key: &str, doc: &T) -> ServiceReply {
    match protocol::encode(doc) {
        Ok(payload) => ServiceReply::Ok {
            key: key.to_owned(),
            payload,
        },
        Err(e) => error_reply(ErrorCode::Internal, e.to_string()),
    }
}

/// The error reply for a robot the mirror does not know, listing the known ones.
#[must_use]
pub fn unknown_robot(mirror: &crate::mirror::Mirror, robot: &str) -> ServiceReply {
    let known = mirror.robot_ids();
    let known = if known.is_empty() {
        "none yet".to_owned()
    } else {
        known.join(", ")
    };
    error_reply(
        ErrorCode::UnknownRobot,
        format!("robot `{robot}` is unknown; known: {known}"),
    )
}

/// Parses `k=v;k=v` selector parameters, refusing names not in `allowed`.
pub fn parse_parameters<'a>(
    parameters: &'a str,
    allowed: &[&str],
) -> Result<Vec<(&'a str, &'a str)>, String> {
    let mut out = Vec::new();
    for part in parameters.split(';').filter(|p| !p.is_empty()) {
        let (k, v) = part.split_once('=').unwrap_or((part, ""));
        if !allowed.contains(&k) {
            return Err(format!(
                "unknown parameter `{k}`; supported: {}",
                if allowed.is_empty() {
                    "none".to_owned()
                } else {
                    allowed.join(", ")
                }
            ));
        }
        out.push((k, v));
    }
    Ok(out)
}
